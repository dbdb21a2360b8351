//! The approach check: whether a finger can reach each contact along its outward normal.

use crate::error::IntoPyResult;
use crate::geometry::{points_of, PyPolygon};
use crate::record::settings_over_defaults;
use fcgrasp::approach::Finger;
use fcgrasp::grasp::contacts_at_points;
use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Whether a finger of the given size (`finger_length`, `finger_width` by keyword,
/// over the core's default finger) can reach each contact along its outward normal.
#[pyfunction]
#[pyo3(signature = (polygon, contacts, **finger))]
pub fn approachable<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    finger: Option<&Bound<'_, PyDict>>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    let finger: Finger = settings_over_defaults(py, finger)?;
    let flags = py
        .detach(|| {
            finger.validate()?;
            let cs = contacts_at_points(inner, &points)?;
            Ok(fcgrasp::approach::approachable(inner, &cs, &finger))
        })
        .py(py)?;
    Ok(PyArray1::from_vec(py, flags))
}
