//! The three-force equilibrium analysis: the `ThreeForceEquilibrium` class and `three_force_equilibrium`.

use crate::error::IntoPyResult;
use crate::geometry::{array_of, points_of, py_bool, PyPolygon};
use fcgrasp::equilibrium::{self, ThreeForceEquilibrium};
use fcgrasp::grasp::contacts_at_points;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The equilibrium analysis of three forces (immutable).
#[pyclass(name = "ThreeForceEquilibrium", module = "fcgrasp._core", frozen)]
pub struct PyThreeForceEquilibrium {
    inner: ThreeForceEquilibrium,
}

#[pymethods]
impl PyThreeForceEquilibrium {
    #[getter]
    fn rank(&self) -> usize {
        self.inner.rank
    }
    #[getter]
    fn conv_meets_lin(&self) -> bool {
        self.inner.conv_meets_lin
    }
    #[getter]
    fn origin_in_interior(&self) -> bool {
        self.inner.origin_in_interior
    }
    #[getter]
    fn equilibrium(&self) -> bool {
        self.inner.magnitudes.is_some()
    }
    #[getter]
    fn magnitudes<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .magnitudes
            .map(|m| PyArray1::from_vec(py, m.to_vec()))
    }
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(
            py,
            self.inner.contacts.iter().map(|c| [c.point.x, c.point.y]),
        )
    }
    #[getter]
    fn directions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(py, self.inner.directions.iter().map(|d| [d.x, d.y]))
    }
    #[getter]
    fn wrenches<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let w = &self.inner.wrenches;
        let flat: Vec<f64> = (0..3)
            .flat_map(|row| w.iter().map(move |x| x[row]))
            .collect();
        PyArray1::from_vec(py, flat).reshape([3, 3])
    }

    /// A JSON-serialisable dict of every field.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = &self.inner;
        let d = PyDict::new(py);
        d.set_item("rank", r.rank)?;
        d.set_item("conv_meets_lin", r.conv_meets_lin)?;
        d.set_item("origin_in_interior", r.origin_in_interior)?;
        d.set_item("equilibrium", r.magnitudes.is_some())?;
        d.set_item("magnitudes", r.magnitudes.map(|m| m.to_vec()))?;
        d.set_item(
            "contacts",
            r.contacts
                .iter()
                .map(|c| vec![c.point.x, c.point.y])
                .collect::<Vec<_>>(),
        )?;
        d.set_item(
            "directions",
            r.directions
                .iter()
                .map(|v| vec![v.x, v.y])
                .collect::<Vec<_>>(),
        )?;
        d.set_item(
            "wrenches",
            (0..3)
                .map(|row| r.wrenches.iter().map(|w| w[row]).collect::<Vec<_>>())
                .collect::<Vec<_>>(),
        )?;
        Ok(d)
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
