//! The approach check: whether a finger can reach each contact along its outward normal.

use crate::error::IntoPyResult;
use crate::geometry::{points_of, PyPolygon};
use fcgrasp::approach::Finger;
use fcgrasp::grasp::contacts_at_points;
use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// Whether a finger of the given size can reach each contact along its outward normal.
#[pyfunction]
#[pyo3(signature = (polygon, contacts, finger_length=None, finger_width=0.0))]
pub fn approachable<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    finger_length: Option<f64>,
    finger_width: f64,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    let finger = Finger {
        length: finger_length,
        width: finger_width,
    };
    let flags = py
        .detach(|| {
            finger.validate()?;
            let cs = contacts_at_points(inner, &points)?;
            Ok(fcgrasp::approach::approachable(inner, &cs, &finger))
        })
        .py(py)?;
    Ok(PyArray1::from_vec(py, flags))
}
