//! Every antipodal (parallel-jaw) grasp: the `AntipodalGrasps` and `AntipodalRegion`
//! classes and `antipodal_grasps`.

use crate::geometry::PyPolygon;
use crate::interrupt::run_interruptible;
use crate::record::{self, settings_over_defaults, RecordClass};
use fcgrasp::antipodal::{self, AntipodalGrasps, AntipodalRegion, AntipodalSettings};
use fcgrasp::error::short;
use fcgrasp::record::{Field, Record, Value};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::borrow::Cow;
use std::sync::OnceLock;

/// One region of antipodal grasps on a pair of edges, with its best grasp
/// (immutable): one read-only property per column of
/// `fcgrasp.record.fields_of("AntipodalRegion")`, and `to_dict()`.
#[pyclass(name = "AntipodalRegion", module = "fcgrasp._core", frozen)]
pub struct PyAntipodalRegion {
    inner: AntipodalRegion,
}

impl RecordClass for PyAntipodalRegion {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(AntipodalRegion::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.inner.values())
    }
    fn rows(&self) -> usize {
        2
    }
}

#[pymethods]
impl PyAntipodalRegion {
    /// A JSON-serialisable dict of every column.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: the region, field by field.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let py = slf.py();
        let restore = py
            .import("fcgrasp._core")?
            .getattr("_restore_antipodal_region")?;
        Ok((restore, (record::state(py, &slf.get().inner)?,)))
    }

    fn __repr__(&self) -> String {
        region_repr(&self.inner)
    }
}

fn region_repr(r: &AntipodalRegion) -> String {
    let edges = match r.edges.as_slice() {
        [i, j] => format!("({i}, {j})"),
        other => format!("{other:?}"),
    };
    format!(
        "AntipodalRegion(edges={edges}, direction={:?}, area={}, angle={}, opening={}, epsilon={})",
        r.direction,
        short(r.area),
        short(r.angle),
        short(r.opening),
        short(r.epsilon)
    )
}

/// Every antipodal grasp region of a part, best first (immutable): a sequence of
/// `AntipodalRegion`, with the settings used as properties (one per column of
/// `fcgrasp.record.fields_of("AntipodalSettings")`) and `to_dict()`.
#[pyclass(name = "AntipodalGrasps", module = "fcgrasp._core", frozen, sequence)]
pub struct PyAntipodalGrasps {
    inner: AntipodalGrasps,
}

impl RecordClass for PyAntipodalGrasps {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(AntipodalSettings::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.inner.settings.values())
    }
}

impl PyAntipodalGrasps {
    fn region(&self, index: usize) -> PyAntipodalRegion {
        PyAntipodalRegion {
            inner: self.inner.regions[index].clone(),
        }
    }
}

#[pymethods]
impl PyAntipodalGrasps {
    fn __len__(&self) -> usize {
        self.inner.regions.len()
    }

    fn __getitem__(&self, index: isize) -> PyResult<PyAntipodalRegion> {
        let n = self.inner.regions.len() as isize;
        let k = if index < 0 { index + n } else { index };
        if k < 0 || k >= n {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "region index {index} out of range for {n} regions"
            )));
        }
        Ok(self.region(k as usize))
    }

    /// The regions, best first.
    #[getter]
    fn regions(&self) -> Vec<PyAntipodalRegion> {
        (0..self.inner.regions.len())
            .map(|k| self.region(k))
            .collect()
    }

    /// A JSON-serialisable dict: the settings' columns, then `regions` (one dict each).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.record_dict(py)?;
        let fields = PyAntipodalRegion::fields();
        let regions = self
            .inner
            .regions
            .iter()
            .map(|r| record::dict(py, fields, &r.values()))
            .collect::<PyResult<Vec<_>>>()?;
        d.set_item("regions", PyList::new(py, regions)?)?;
        Ok(d)
    }

    /// Pickle support: the settings and the regions, field by field.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let py = slf.py();
        let restore = py.import("fcgrasp._core")?.getattr("_restore_antipodal")?;
        Ok((restore, (record::state(py, &slf.get().inner)?,)))
    }

    fn __repr__(&self) -> String {
        let s = &self.inner.settings;
        let max = s.max_opening.map_or("None".to_string(), short);
        let best = self
            .inner
            .regions
            .first()
            .map_or("None".to_string(), region_repr);
        format!(
            "AntipodalGrasps(regions={}, mu={}, max_opening={max}, min_opening={}, jaw_width={}, direction={:?}, best={best})",
            self.inner.regions.len(),
            short(s.mu),
            short(s.min_opening),
            short(s.jaw_width),
            s.direction
        )
    }
}

/// Every antipodal grasp region of `polygon`; the settings by keyword over the
/// core's defaults.
#[pyfunction]
#[pyo3(signature = (polygon, **settings))]
pub fn antipodal_grasps(
    py: Python<'_>,
    polygon: &PyPolygon,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyAntipodalGrasps> {
    let settings: AntipodalSettings = settings_over_defaults(py, settings)?;
    let inner = &polygon.inner;
    let result = run_interruptible(py, |cancel| {
        antipodal::antipodal_grasps(inner, &settings, Some(cancel))
    })?;
    Ok(PyAntipodalGrasps { inner: result })
}

/// Rebuilds an `AntipodalGrasps` from its pickled state.
#[pyfunction]
pub fn _restore_antipodal(state: &Bound<'_, PyAny>) -> PyResult<PyAntipodalGrasps> {
    Ok(PyAntipodalGrasps {
        inner: record::from_state(state)?,
    })
}

/// Rebuilds an `AntipodalRegion` from its pickled state.
#[pyfunction]
pub fn _restore_antipodal_region(state: &Bound<'_, PyAny>) -> PyResult<PyAntipodalRegion> {
    Ok(PyAntipodalRegion {
        inner: record::from_state(state)?,
    })
}
