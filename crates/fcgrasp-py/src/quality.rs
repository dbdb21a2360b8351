//! The batched required friction, and `analyze` with its `GraspAnalysis` result
//! class, whose columns come from the core's `Analysis` declaration.

use crate::closure::batch_values;
use crate::error::IntoPyResult;
use crate::geometry::PyPolygon;
use crate::record::{self, settings_over_defaults, Framed, RecordClass};
use fcgrasp::record::{Field, Value};
use fcgrasp::{batch, quality, Analysis, QualitySettings};
use numpy::{PyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;
use std::sync::OnceLock;

/// Required friction of each grasp in a `(B, k, 2)` batch; `mu` is checked like
/// every friction coefficient, though the answer does not depend on it.
#[pyfunction]
pub fn required_friction<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    fcgrasp::error::check_mu(mu).py(py)?;
    let inner = &polygon.inner;
    batch_values(py, &contacts, |points, fingers| {
        batch::evaluate_contacts(inner, points, fingers, |c| {
            quality::required_friction(inner, c).0
        })
    })
}

/// Full analysis of one grasp given as points, snapped within `snap` (in the
/// polygon's units) when given; `options` are the quality settings over the core's
/// defaults.
#[pyfunction]
#[pyo3(signature = (polygon, contacts, mu, snap=None, **options))]
pub fn analyze(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
    snap: Option<f64>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyGraspAnalysis> {
    let points = crate::geometry::points_of(&contacts)?;
    let options: QualitySettings = settings_over_defaults(py, options)?;
    let inner = &polygon.inner;
    let analysis = py
        .detach(|| {
            options.validate()?;
            fcgrasp::quality::analyze_points(inner, &points, mu, &options, snap)
        })
        .py(py)?;
    Ok(PyGraspAnalysis::new(analysis, inner))
}

/// The analysis of one grasp (immutable): one read-only property per column of
/// `fcgrasp.record.fields_of("GraspAnalysis")`, each with its doc line, and `to_dict()`.
#[pyclass(name = "GraspAnalysis", module = "fcgrasp._core", frozen)]
pub struct PyGraspAnalysis {
    pub(crate) data: Framed<Analysis>,
}

impl PyGraspAnalysis {
    /// Wraps an analysis of a grasp on `polygon`.
    pub fn new(inner: Analysis, polygon: &fcgrasp::Polygon) -> Self {
        PyGraspAnalysis {
            data: Framed::new(inner, polygon),
        }
    }
}

/// The columns of a `GraspAnalysis`: the polygon's frame, then the analysis.
impl RecordClass for PyGraspAnalysis {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(Framed::<Analysis>::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Borrowed(self.data.values())
    }
    fn rows(&self) -> usize {
        self.data.inner.contacts.len()
    }
}

#[pymethods]
impl PyGraspAnalysis {
    /// A JSON-serialisable dict of every column; values that are not finite (no
    /// focus, no equilibrium at any friction) become `None`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// The largest multiple of the external `wrench` (f_x, f_y, torque / rho) the
    /// contact forces can balance, normal forces summing to at most 1 (`norm="l1"`) or
    /// each at most 1 (`"inf"`); 0 when they cannot.
    #[pyo3(signature = (wrench, norm = "l1"))]
    fn resistance(&self, py: Python<'_>, wrench: Vec<f64>, norm: &str) -> PyResult<f64> {
        crate::regions::analysis_resistance(py, &self.data, &wrench, norm)
    }

    /// Deprecated name of `paper_fitness`.
    #[getter]
    fn fitness(&self, py: Python<'_>) -> PyResult<f64> {
        record::deprecated(py, "GraspAnalysis.fitness is deprecated; use paper_fitness")?;
        Ok(self.data.inner.paper_fitness)
    }

    /// Pickle support: the polygon's rings and the analysis, field by field.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<record::Reduced<'py>> {
        let this = slf.get();
        record::reduce(
            slf.py(),
            "_restore_analysis",
            &this.data.frame,
            &this.data.inner,
        )
    }

    fn __repr__(&self) -> String {
        let a = &self.data.inner;
        format!(
            "GraspAnalysis(n_fingers={}, mu={}, force_closure={}, equilibrium={}, epsilon={}, required_friction={}, paper_fitness={})",
            a.contacts.len(),
            a.mu,
            if a.force_closure { "True" } else { "False" },
            if a.equilibrium { "True" } else { "False" },
            fcgrasp::error::short(a.epsilon),
            fcgrasp::error::short(a.required_friction),
            fcgrasp::error::short(a.paper_fitness)
        )
    }
}

/// Rebuilds a `GraspAnalysis` from its pickled state (the polygon is validated again).
#[pyfunction]
pub fn _restore_analysis(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    analysis: &Bound<'_, PyAny>,
) -> PyResult<PyGraspAnalysis> {
    let polygon = record::polygon_from_state(py, polygon)?;
    Ok(PyGraspAnalysis::new(
        record::from_state(analysis)?,
        &polygon,
    ))
}
