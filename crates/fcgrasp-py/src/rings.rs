//! Polygons with holes: `polygon_with_holes` and the accessors of the rings.

use crate::error::IntoPyResult;
use crate::geometry::{array_of, points_of, PyPolygon};
use fcgrasp::Polygon;
use numpy::{PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;

/// The polygon with exterior ring `exterior` and hole rings `holes` (validated).
#[pyfunction]
pub fn polygon_with_holes(
    py: Python<'_>,
    exterior: PyReadonlyArray2<'_, f64>,
    holes: Vec<PyReadonlyArray2<'_, f64>>,
) -> PyResult<PyPolygon> {
    let exterior = points_of(&exterior)?;
    let holes = holes.iter().map(points_of).collect::<PyResult<Vec<_>>>()?;
    let inner = py
        .detach(|| Polygon::with_holes(&exterior, &holes))
        .py(py)?;
    Ok(PyPolygon { inner })
}

/// The hole rings of `polygon`, each an `(m, 2)` array in the caller's order.
#[pyfunction]
pub fn polygon_holes<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
    (0..polygon.inner.n_holes())
        .map(|k| array_of(py, polygon.inner.hole(k).iter().map(|p| [p.x, p.y])))
        .collect()
}

/// The ring of each edge of `polygon`: 0 for the exterior, `k + 1` for hole `k`.
#[pyfunction]
pub fn edge_rings<'py>(py: Python<'py>, polygon: &PyPolygon) -> Bound<'py, PyArray1<i64>> {
    let p = &polygon.inner;
    PyArray1::from_vec(py, (0..p.n_edges()).map(|e| p.ring_of(e) as i64).collect())
}

/// Whether a finger lowered from above, a disc of diameter `finger_width`, can touch
/// each contact (the core's `approach::is_reachable_from_above`).
#[pyfunction]
pub fn reachable_from_above<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    finger_width: f64,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let points = points_of(&contacts)?;
    let inner = &polygon.inner;
    let finger = fcgrasp::approach::Finger {
        length: None,
        width: finger_width,
    };
    let flags = py
        .detach(|| {
            finger.validate()?;
            let cs = fcgrasp::grasp::contacts_at_points(inner, &points)?;
            Ok(fcgrasp::approach::reachable_from_above(inner, &cs, &finger))
        })
        .py(py)?;
    Ok(PyArray1::from_vec(py, flags))
}
