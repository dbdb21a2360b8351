//! `solve` and `solve_many`: the GA run with the GIL released, and its raw result class.

use crate::error::IntoPyResult;
use crate::geometry::PyPolygon;
use crate::interrupt::run_interruptible;
use crate::quality::{quality_options, PyGraspAnalysis};
use fcgrasp::synth::{self, Control, Evaluation, GaConfig};
use fcgrasp::{Approach, Objective, Polygon, Solution, SolveOptions};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple, PyType};

/// The GA's outputs for one shape; `fcgrasp.GraspResult` wraps it.
#[pyclass(name = "Solution", module = "fcgrasp._core", frozen)]
pub struct PySolution {
    pub(crate) inner: Solution,
    pub(crate) polygon: Polygon,
}

#[pymethods]
impl PySolution {
    #[getter]
    fn analysis(&self) -> PyGraspAnalysis {
        PyGraspAnalysis::new(self.inner.analysis.clone(), &self.polygon)
    }
    #[getter]
    fn fitness(&self) -> f64 {
        self.inner.fitness
    }
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self
            .inner
            .history
            .iter()
            .flat_map(|r| r.iter().copied())
            .collect();
        PyArray1::from_vec(py, flat).reshape([self.inner.history.len(), 2])
    }
    #[getter]
    fn generations(&self) -> usize {
        self.inner.generations
    }
    #[getter]
    fn evaluations(&self) -> usize {
        self.inner.evaluations
    }
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }
    #[getter]
    fn elapsed_s(&self) -> f64 {
        self.inner.elapsed_s
    }
    #[getter]
    fn objective(&self) -> &'static str {
        self.inner.options.objective.name()
    }
    /// The approach check used on this polygon: `"normal"` or `"none"`.
    #[getter]
    fn approach(&self) -> &'static str {
        self.inner.approach.name()
    }
    /// Pickle support (see `pickle.rs`).
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        crate::pickle::reduce_solution(py, self)
    }
    fn __repr__(&self) -> String {
        format!(
            "Solution(objective={:?}, fitness={}, generations={}, seed={})",
            self.inner.options.objective.name(),
            fcgrasp::error::short(self.inner.fitness),
            self.inner.generations,
            self.inner.seed
        )
    }
}

/// The settings shared by `solve` and `solve_many`, in one Python-visible bundle.
#[pyclass(name = "SolveSettings", module = "fcgrasp._core", frozen)]
#[derive(Clone)]
pub struct PySolveSettings {
    pub(crate) options: SolveOptions,
}

#[pymethods]
impl PySolveSettings {
    #[new]
    #[pyo3(signature = (fingers, mu, objective, population, generations, crossover_rate, mutation_rate,
        mutation_scale, elite, tournament, immigrant_rate, stall_generations, static_penalty, dynamic_penalty,
        margin_threshold, finger_extension, approach=None, finger_length=None, finger_width=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        fingers: usize,
        mu: f64,
        objective: &str,
        population: usize,
        generations: usize,
        crossover_rate: f64,
        mutation_rate: f64,
        mutation_scale: f64,
        elite: usize,
        tournament: usize,
        immigrant_rate: Option<f64>,
        stall_generations: Option<usize>,
        static_penalty: f64,
        dynamic_penalty: f64,
        margin_threshold: f64,
        finger_extension: Option<f64>,
        approach: Option<&str>,
        finger_length: Option<f64>,
        finger_width: f64,
    ) -> PyResult<Self> {
        let objective = Objective::parse(objective).py(py)?;
        let approach = match approach {
            Some(name) => Approach::parse(name).py(py)?,
            None => Approach::Auto,
        };
        // `None` stays `None`: `fcgrasp::solve` resolves it to the objective's default.
        let options = SolveOptions {
            fingers,
            mu,
            objective,
            quality: quality_options(
                static_penalty,
                dynamic_penalty,
                margin_threshold,
                finger_extension,
                finger_length,
                finger_width,
            ),
            approach,
            ga: GaConfig {
                population,
                generations,
                crossover_rate,
                mutation_rate,
                mutation_scale,
                elite,
                tournament,
                immigrant_rate,
                stall_generations,
                seed: 0,
            },
        };
        options.validate().py(py)?;
        Ok(PySolveSettings { options })
    }

    /// The share of random immigrants actually used (the objective's default when
    /// none was given).
    #[getter]
    fn immigrant_rate(&self) -> f64 {
        self.options
            .ga
            .immigrant_rate
            .unwrap_or(self.options.objective.default_immigrant_rate())
    }

    /// Pickle support: `SolveSettings(*args)` with the same arguments.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyType>, Bound<'py, PyTuple>)> {
        let args = crate::pickle::settings_args(slf.py(), &slf.get().options)?;
        Ok((slf.get_type(), args))
    }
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
    Ok(PySolution {
        inner: solution,
        polygon: inner.clone(),
    })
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
        .map(|(inner, polygon)| PySolution { inner, polygon })
        .collect())
}

/// The seed `solve_many` gives shape `index` for base seed `base`.
#[pyfunction]
pub fn derive_seed(base: u64, index: u64) -> u64 {
    synth::derive_seed(base, index)
}
