//! Independent contact regions and quality under uncertainty: `contact_regions` (one grasp or a `(B, k, 2)` batch in parallel), `robust_quality`, and their result classes `ContactRegions` and `RobustQuality`, whose columns come from the core's declarations.

use crate::closure::batch_of;
use crate::error::IntoPyResult;
use crate::geometry::{points_of, py_bool, PyPolygon};
use crate::interrupt::run_interruptible;
use crate::record::{self, Framed, RecordClass};
use fcgrasp::quality::{self, ContactRegions, RegionMode, RobustQuality};
use fcgrasp::record::{Field, Value};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// The regions of one grasp (immutable): one read-only property per column of
/// `fcgrasp.record.fields_of("ContactRegions")`, `ends` `(k, 2, 2)` and `to_dict()`.
#[pyclass(name = "ContactRegions", module = "fcgrasp._core", frozen)]
pub struct PyContactRegions {
    data: Framed<ContactRegions>,
}

impl PyContactRegions {
    fn new(inner: ContactRegions, polygon: &fcgrasp::Polygon) -> Self {
        PyContactRegions {
            data: Framed::new(inner, polygon),
        }
    }
}

impl RecordClass for PyContactRegions {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(Framed::<ContactRegions>::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Borrowed(self.data.values())
    }
    fn rows(&self) -> usize {
        self.data.inner.contacts.len()
    }
}

#[pymethods]
impl PyContactRegions {
    /// A JSON-serialisable dict of every column; NaN ends (empty regions) become `None`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// The end points of each region, `(k, 2, 2)`: `ends[i, 0]` is `low_points[i]`,
    /// `ends[i, 1]` is `high_points[i]`.
    #[getter]
    fn ends<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let r = &self.data.inner;
        let flat: Vec<f64> = r
            .low_points
            .iter()
            .zip(&r.high_points)
            .flat_map(|(a, b)| [a[0], a[1], b[0], b[1]])
            .collect();
        Ok(PyArray1::from_vec(py, flat)
            .reshape([r.contacts.len(), 2, 2])?
            .into_any())
    }

    /// Pickle support: the polygon's rings and the regions, field by field.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<record::Reduced<'py>> {
        let this = slf.get();
        record::reduce(
            slf.py(),
            "_restore_regions",
            &this.data.frame,
            &this.data.inner,
        )
    }

    fn __repr__(&self) -> String {
        let r = &self.data.inner;
        format!(
            "ContactRegions(n_fingers={}, mu={}, mode={:?}, force_closure={}, radius={}, saturated={})",
            r.contacts.len(),
            r.mu,
            r.mode.name(),
            py_bool(r.force_closure),
            fcgrasp::error::short(r.radius),
            py_bool(r.saturated)
        )
    }
}

/// Rebuilds a `ContactRegions` from its pickled state (the polygon is validated again).
#[pyfunction]
pub fn _restore_regions(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    regions: &Bound<'_, PyAny>,
) -> PyResult<PyContactRegions> {
    let polygon = record::polygon_from_state(py, polygon)?;
    Ok(PyContactRegions::new(
        record::from_state(regions)?,
        &polygon,
    ))
}

/// The independent contact regions of one grasp `(k, 2)`.
#[pyfunction]
pub fn contact_regions(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
    mode: &str,
) -> PyResult<PyContactRegions> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    let regions = py
        .detach(|| {
            let mode = RegionMode::parse(mode)?;
            fcgrasp::error::check_mu(mu)?;
            quality::check_finger_count(points.len())?;
            let cs = fcgrasp::grasp::contacts_at_points(inner, &points)?;
            quality::contact_regions(inner, &cs, mu, mode, None)
        })
        .py(py)?;
    Ok(PyContactRegions::new(regions, inner))
}

/// The regions of each grasp of a `(B, k, 2)` batch, computed in parallel (Ctrl-C
/// stops it between grasps).
#[pyfunction]
pub fn contact_regions_batch(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
    mode: &str,
) -> PyResult<Vec<PyContactRegions>> {
    let (points, fingers) = batch_of(&contacts)?;
    let inner = &polygon.inner;
    let mode = RegionMode::parse(mode).py(py)?;
    fcgrasp::error::check_mu(mu).py(py)?;
    if points.is_empty() {
        return Ok(Vec::new());
    }
    let all = run_interruptible(py, |cancel: &AtomicBool| {
        let each = fcgrasp::batch::evaluate_contacts(inner, &points, fingers, |cs| {
            if cancel.load(Ordering::Relaxed) {
                return Err(fcgrasp::Error::Cancelled);
            }
            quality::contact_regions(inner, cs, mu, mode, Some(cancel))
        })?;
        each.into_iter().collect::<fcgrasp::Result<Vec<_>>>()
    })?;
    Ok(all
        .into_iter()
        .map(|r| PyContactRegions::new(r, inner))
        .collect())
}

/// Quality under uncertainty (immutable): one read-only property per column of
/// `fcgrasp.record.fields_of("RobustQuality")` and `to_dict()`.
#[pyclass(name = "RobustQuality", module = "fcgrasp._core", frozen)]
pub struct PyRobustQuality {
    data: Framed<RobustQuality>,
}

impl RecordClass for PyRobustQuality {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(Framed::<RobustQuality>::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Borrowed(self.data.values())
    }
    fn rows(&self) -> usize {
        self.data.inner.contacts.len()
    }
}

#[pymethods]
impl PyRobustQuality {
    /// A JSON-serialisable dict of every column.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: the polygon's rings and the estimate, field by field.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<record::Reduced<'py>> {
        let this = slf.get();
        record::reduce(
            slf.py(),
            "_restore_robust",
            &this.data.frame,
            &this.data.inner,
        )
    }

    fn __repr__(&self) -> String {
        let q = &self.data.inner;
        format!(
            "RobustQuality(n_fingers={}, mu={}, position_sigma={}, mu_sigma={}, samples={}, p_force_closure={}, epsilon_mean={})",
            q.contacts.len(),
            q.mu,
            q.position_sigma,
            q.mu_sigma,
            q.samples,
            fcgrasp::error::short(q.p_force_closure),
            fcgrasp::error::short(q.epsilon_mean)
        )
    }
}

/// Rebuilds a `RobustQuality` from its pickled state.
#[pyfunction]
pub fn _restore_robust(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    quality: &Bound<'_, PyAny>,
) -> PyResult<PyRobustQuality> {
    let polygon = record::polygon_from_state(py, polygon)?;
    Ok(PyRobustQuality {
        data: Framed::new(record::from_state(quality)?, &polygon),
    })
}

/// Monte Carlo quality of one grasp `(k, 2)` under placement and friction
/// uncertainty (Ctrl-C stops a long run).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn robust_quality(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
    position_sigma: f64,
    mu_sigma: f64,
    samples: usize,
    seed: u64,
) -> PyResult<PyRobustQuality> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    let work = |cancel: Option<&AtomicBool>| {
        fcgrasp::error::check_mu(mu)?;
        quality::check_finger_count(points.len())?;
        quality::check_uncertainty(position_sigma, mu_sigma, samples)?;
        let cs = fcgrasp::grasp::contacts_at_points(inner, &points)?;
        quality::robust_quality(
            inner,
            &cs,
            mu,
            position_sigma,
            mu_sigma,
            samples,
            seed,
            cancel,
        )
    };
    let result = if samples > 100_000 {
        run_interruptible(py, |cancel| work(Some(cancel)))?
    } else {
        py.detach(|| work(None)).py(py)?
    };
    Ok(PyRobustQuality {
        data: Framed::new(result, inner),
    })
}

/// `GraspAnalysis.resistance`: the analysis's contacts at its `mu`, in its frame.
pub fn analysis_resistance(
    py: Python<'_>,
    analysis: &Framed<fcgrasp::Analysis>,
    wrench: &[f64],
    norm: &str,
) -> PyResult<f64> {
    let frame = fcgrasp::WrenchFrame::new(analysis.frame.centroid.into(), analysis.frame.rho);
    let a = &analysis.inner;
    quality::ForceNorm::parse(norm)
        .and_then(|norm| quality::grasp_resistance(&frame, &a.contacts, a.mu, wrench, norm))
        .py(py)
}

/// The resistance of one grasp `(k, 2)` to an external wrench.
#[pyfunction]
pub fn resistance(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
    wrench: Vec<f64>,
    norm: &str,
) -> PyResult<f64> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    py.detach(|| {
        let norm = quality::ForceNorm::parse(norm)?;
        fcgrasp::error::check_mu(mu)?;
        quality::check_wrench(&wrench)?;
        quality::check_finger_count(points.len())?;
        let cs = fcgrasp::grasp::contacts_at_points(inner, &points)?;
        quality::grasp_resistance(&fcgrasp::WrenchFrame::of(inner), &cs, mu, &wrench, norm)
    })
    .py(py)
}
