//! The three-force equilibrium analysis: the `ThreeForceEquilibrium` class and `three_force_equilibrium`.

use crate::error::IntoPyResult;
use crate::geometry::{points_of, py_bool, PyPolygon};
use crate::record::RecordClass;
use fcgrasp::equilibrium::{self, ThreeForceEquilibrium};
use fcgrasp::grasp::contacts_at_points;
use fcgrasp::record::{Field, Record, Value};
use numpy::PyReadonlyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;
use std::sync::OnceLock;

/// The equilibrium analysis of three forces (immutable).
#[pyclass(name = "ThreeForceEquilibrium", module = "fcgrasp._core", frozen)]
pub struct PyThreeForceEquilibrium {
    inner: ThreeForceEquilibrium,
}

impl RecordClass for PyThreeForceEquilibrium {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(ThreeForceEquilibrium::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.inner.values())
    }
    fn rows(&self) -> usize {
        3
    }
}

#[pymethods]
impl PyThreeForceEquilibrium {
    /// A JSON-serialisable dict of every column.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    fn __repr__(&self) -> String {
        let r = &self.inner;
        let magnitudes = match r.magnitudes {
            Some(m) => format!(
                "[{}, {}, {}]",
                fcgrasp::error::short(m[0]),
                fcgrasp::error::short(m[1]),
                fcgrasp::error::short(m[2])
            ),
            None => "None".to_string(),
        };
        format!(
            "ThreeForceEquilibrium(rank={}, conv_meets_lin={}, origin_in_interior={}, magnitudes={magnitudes})",
            r.rank,
            py_bool(r.conv_meets_lin),
            py_bool(r.origin_in_interior)
        )
    }
}

/// The three-force equilibrium analysis of unit forces along `directions` at `contacts`.
#[pyfunction]
pub fn three_force_equilibrium(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    directions: PyReadonlyArray2<'_, f64>,
) -> PyResult<PyThreeForceEquilibrium> {
    let points = points_of(&contacts)?;
    let dirs = points_of(&directions)?;
    let inner = &polygon.inner;
    let result = py
        .detach(|| {
            if points.len() != 3 {
                return Err(fcgrasp::Error::argument(
                    "contacts",
                    format!(
                        "the three-force analysis needs exactly 3 contacts, got {}",
                        points.len()
                    ),
                ));
            }
            let cs = contacts_at_points(inner, &points)?;
            equilibrium::three_force_equilibrium(inner, &cs, &dirs)
        })
        .py(py)?;
    Ok(PyThreeForceEquilibrium { inner: result })
}
