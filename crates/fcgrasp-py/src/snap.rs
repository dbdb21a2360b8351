//! Projection of points onto a polygon's boundary and the snapping of measured contacts (`fcgrasp.grasp::snap`).

use crate::error::IntoPyResult;
use crate::geometry::{array_of, points_of, PyPolygon};
use numpy::{PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;

/// Points, edges, parameters and distances, as numpy arrays.
type Projected<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
);

/// The nearest boundary point of each point: (points, edges, t, distances).
#[pyfunction]
pub fn project_points<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    points: PyReadonlyArray2<'_, f64>,
) -> PyResult<Projected<'py>> {
    let points = points_of(&points)?;
    let projections: Vec<_> = points
        .iter()
        .map(|&[x, y]| polygon.inner.project(nalgebra::Point2::new(x, y)))
        .collect();
    Ok((
        array_of(py, projections.iter().map(|p| [p.point.x, p.point.y]))?,
        PyArray1::from_vec(py, projections.iter().map(|p| p.edge as i64).collect()),
        PyArray1::from_vec(py, projections.iter().map(|p| p.t).collect()),
        PyArray1::from_vec(py, projections.iter().map(|p| p.distance).collect()),
    ))
}

/// The contacts for measured points within `snap` of the boundary: (points, edges,
/// t, distances moved).
#[pyfunction]
pub fn snap_contacts<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    points: PyReadonlyArray2<'_, f64>,
    snap: f64,
) -> PyResult<Projected<'py>> {
    let points = points_of(&points)?;
    let snapped = fcgrasp::grasp::snap_points(&polygon.inner, &points, snap).py(py)?;
    Ok((
        array_of(
            py,
            snapped
                .iter()
                .map(|s| [s.contact.point.x, s.contact.point.y]),
        )?,
        PyArray1::from_vec(py, snapped.iter().map(|s| s.contact.edge as i64).collect()),
        PyArray1::from_vec(py, snapped.iter().map(|s| s.contact.t).collect()),
        PyArray1::from_vec(py, snapped.iter().map(|s| s.distance).collect()),
    ))
}
