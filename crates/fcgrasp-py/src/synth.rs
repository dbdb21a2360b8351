//! `solve` and `solve_many`: the GA run with the GIL released, its settings and its
//! raw result class, whose columns come from the core's declarations.

use crate::error::IntoPyResult;
use crate::geometry::PyPolygon;
use crate::interrupt::run_interruptible;
use crate::quality::PyGraspAnalysis;
use crate::record::{self, settings_over_defaults, Framed, RecordClass};
use fcgrasp::record::{Field, Record, Value};
use fcgrasp::synth::{self, Alternative, Control, Evaluation};
use fcgrasp::{Polygon, Solution, SolveSettings};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;
use std::sync::OnceLock;

/// The GA's outputs for one shape; `fcgrasp.GraspResult` wraps it.
#[pyclass(name = "Solution", module = "fcgrasp._core", frozen)]
pub struct PySolution {
    data: Framed<Solution>,
    polygon: Polygon,
}

impl PySolution {
    fn new(inner: Solution, polygon: Polygon) -> Self {
        PySolution {
            data: Framed::new(inner, &polygon),
            polygon,
        }
    }
}

/// The columns of a `Solution`: the polygon's frame, then the core's `Solution`
/// (the grasp's analysis in line, the run's own fields and its settings).
impl RecordClass for PySolution {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(Framed::<Solution>::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Borrowed(self.data.values())
    }
    fn rows(&self) -> usize {
        self.data.inner.analysis.contacts.len()
    }
}

#[pymethods]
impl PySolution {
    /// The analysis of the grasp found.
    #[getter]
    fn analysis(&self) -> PyGraspAnalysis {
        PyGraspAnalysis::new(self.data.inner.analysis.clone(), &self.polygon)
    }

    /// The alternatives as `Alternative` objects (the `alternatives` column holds
    /// their dicts).
    fn _alternatives(&self) -> Vec<PyAlternative> {
        self.data
            .inner
            .alternatives
            .iter()
            .map(|a| PyAlternative {
                inner: a.clone(),
                polygon: self.polygon.clone(),
            })
            .collect()
    }

    /// A JSON-serialisable dict of every column (non-finite numbers become `None`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: the polygon's rings and the solution, field by field.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<record::Reduced<'py>> {
        let this = slf.get();
        record::reduce(
            slf.py(),
            "_restore_solution",
            &this.data.frame,
            &this.data.inner,
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "Solution(objective={:?}, fitness={}, generations={}, seed={})",
            self.data.inner.settings.objective.name(),
            fcgrasp::error::short(self.data.inner.fitness),
            self.data.inner.generations,
            self.data.inner.seed
        )
    }
}

/// Another grasp of a run (immutable): one property per column of
/// `fcgrasp.record.fields_of("Alternative")` (its fitness and its analysis's
/// columns), `analysis`, `to_dict()` and pickling.
#[pyclass(name = "Alternative", module = "fcgrasp._core", frozen)]
pub struct PyAlternative {
    inner: Alternative,
    polygon: Polygon,
}

/// The columns of an `Alternative`: its fitness and its analysis's.
impl RecordClass for PyAlternative {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(Alternative::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.inner.values())
    }
    fn rows(&self) -> usize {
        self.inner.analysis.contacts.len()
    }
}

#[pymethods]
impl PyAlternative {
    /// The analysis of the grasp.
    #[getter]
    fn analysis(&self) -> PyGraspAnalysis {
        PyGraspAnalysis::new(self.inner.analysis.clone(), &self.polygon)
    }

    /// A JSON-serialisable dict of every column (non-finite numbers become `None`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: the polygon's rings and the alternative, field by field.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<record::Reduced<'py>> {
        let this = slf.get();
        let frame = fcgrasp::PolygonFrame::of(&this.polygon);
        record::reduce(slf.py(), "_restore_alternative", &frame, &this.inner)
    }

    fn __repr__(&self) -> String {
        let a = &self.inner.analysis;
        let contacts: Vec<String> = a
            .contacts
            .iter()
            .map(|c| {
                format!(
                    "[{}, {}]",
                    fcgrasp::error::short(c.point.x),
                    fcgrasp::error::short(c.point.y)
                )
            })
            .collect();
        format!(
            "Alternative(fitness={}, force_closure={}, epsilon={}, contacts=[{}])",
            fcgrasp::error::short(self.inner.fitness),
            if a.force_closure { "True" } else { "False" },
            fcgrasp::error::short(a.epsilon),
            contacts.join(", ")
        )
    }
}

/// Rebuilds an `Alternative` from its pickled state (the polygon is validated again).
#[pyfunction]
pub fn _restore_alternative(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    alternative: &Bound<'_, PyAny>,
) -> PyResult<PyAlternative> {
    let polygon = record::polygon_from_state(py, polygon)?;
    Ok(PyAlternative {
        inner: record::from_state(alternative)?,
        polygon,
    })
}

/// Installs the properties of `Alternative` (one per column).
pub fn install_alternative(py: Python<'_>) -> PyResult<()> {
    record::install::<PyAlternative>(py, 0)
}

/// Rebuilds a `Solution` from its pickled state (the polygon is validated again).
#[pyfunction]
pub fn _restore_solution(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    solution: &Bound<'_, PyAny>,
) -> PyResult<PySolution> {
    let polygon = record::polygon_from_state(py, polygon)?;
    Ok(PySolution::new(record::from_state(solution)?, polygon))
}

/// The settings of a run, given by keyword over the core's defaults and checked by
/// the core (`SolveSettings(fingers=4, mu=0.5)`); one property per setting.
#[pyclass(name = "SolveSettings", module = "fcgrasp._core", frozen)]
#[derive(Clone)]
pub struct PySolveSettings {
    pub(crate) options: SolveSettings,
}

/// The columns of `SolveSettings`: every setting.
impl RecordClass for PySolveSettings {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(SolveSettings::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.options.values())
    }
}

#[pymethods]
impl PySolveSettings {
    #[new]
    #[pyo3(signature = (**options))]
    fn new(py: Python<'_>, options: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let options: SolveSettings = settings_over_defaults(py, options)?;
        options.validate().py(py)?;
        Ok(PySolveSettings { options })
    }

    /// Every setting as a dict (a setting left to the run, such as the approach on
    /// an unknown polygon, is `None`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: `SolveSettings(**settings)`.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let py = slf.py();
        let restore = py.import("fcgrasp._core")?.getattr("_restore_settings")?;
        Ok((restore, (record::state(py, &slf.get().options)?,)))
    }

    fn __repr__(&self) -> String {
        format!(
            "SolveSettings(fingers={}, mu={}, objective={:?})",
            self.options.fingers,
            self.options.mu,
            self.options.objective.name()
        )
    }
}

/// Rebuilds `SolveSettings` from their pickled state (checked again).
#[pyfunction]
pub fn _restore_settings(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<PySolveSettings> {
    let options: SolveSettings = record::from_state(state)?;
    options.validate().py(py)?;
    Ok(PySolveSettings { options })
}

/// Runs the GA on one polygon; `threads = 1` keeps it on one thread (otherwise a
/// partner thread shares the generations when that pays).
#[pyfunction]
#[pyo3(signature = (polygon, settings, seed, threads=None))]
pub fn solve(
    py: Python<'_>,
    polygon: &PyPolygon,
    settings: &PySolveSettings,
    seed: u64,
    threads: Option<usize>,
) -> PyResult<PySolution> {
    let mut options = settings.options;
    options.ga.seed = seed;
    let evaluation = match threads {
        Some(1) => Evaluation::Sequential,
        _ => Evaluation::Parallel,
    };
    let inner = &polygon.inner;
    let work = options
        .ga
        .population
        .saturating_mul(options.ga.generations + 1);
    let solution = if work > 200_000 {
        run_interruptible(py, |cancel| {
            synth::solve(
                inner,
                &options,
                &Control::cancellable(cancel).with_evaluation(evaluation),
            )
        })?
    } else {
        let control = Control::default().with_evaluation(evaluation);
        py.detach(|| synth::solve(inner, &options, &control))
            .py(py)?
    };
    Ok(PySolution::new(solution, inner.clone()))
}

/// Runs the GA on many polygons in parallel, polygon `i` with `seeds[i]`.
#[pyfunction]
#[pyo3(signature = (polygons, settings, seeds, threads=None))]
pub fn solve_many(
    py: Python<'_>,
    polygons: Vec<PyRef<'_, PyPolygon>>,
    settings: &PySolveSettings,
    seeds: Vec<u64>,
    threads: Option<usize>,
) -> PyResult<Vec<PySolution>> {
    let shapes: Vec<Polygon> = polygons.iter().map(|p| p.inner.clone()).collect();
    let options = settings.options;
    let solutions = run_interruptible(py, |cancel| {
        let run = || synth::solve_many(&shapes, &options, &seeds, &Control::cancellable(cancel));
        match threads {
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| fcgrasp::Error::argument("threads", e.to_string()))
                .and_then(|pool| pool.install(run)),
            None => run(),
        }
    })?;
    Ok(solutions
        .into_iter()
        .zip(shapes)
        .map(|(inner, polygon)| PySolution::new(inner, polygon))
        .collect())
}

/// The seed `solve_many` gives shape `index` for base seed `base`.
#[pyfunction]
pub fn derive_seed(base: u64, index: u64) -> u64 {
    synth::derive_seed(base, index)
}
