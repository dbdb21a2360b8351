//! The wrench matrix and the batched tests of force closure, equilibrium and epsilon.

use crate::error::IntoPyResult;
use crate::geometry::{points_of, PyPolygon};
use fcgrasp::{batch, closure, grasp::contacts_at_points};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;

/// `(B, k, 2)` contacts as a flat list of points and the number of fingers `k`.
pub fn batch_of(contacts: &PyReadonlyArray3<'_, f64>) -> PyResult<(Vec<[f64; 2]>, usize)> {
    let view = contacts.as_array();
    let shape = view.shape();
    if shape[2] != 2 {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "expected a (B, k, 2) array of grasps, got shape ({}, {}, {})",
            shape[0], shape[1], shape[2]
        )));
    }
    let fingers = shape[1];
    // The Python layer passes C-contiguous arrays: copy them in one pass.
    let points = match view.as_slice() {
        Some(flat) => flat.as_chunks::<2>().0.to_vec(),
        None => {
            let flat: Vec<f64> = view.iter().copied().collect();
            flat.as_chunks::<2>().0.to_vec()
        }
    };
    Ok((points, fingers))
}

/// Runs a measure over a batch with the GIL released and returns a 1-D array.
fn run_batch<'py, T, F>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
    measure: F,
) -> PyResult<Bound<'py, PyArray1<T>>>
where
    T: numpy::Element + Send,
    F: Fn(&[nalgebra::Vector3<f64>]) -> T + Sync + Send,
{
    batch_values(py, &contacts, |points, fingers| {
        batch::evaluate(&polygon.inner, points, fingers, mu, measure)
    })
}

/// One value per grasp of a `(B, k, 2)` batch, computed by `evaluate(points,
/// fingers)` with the GIL released (an empty array for `k = 0`).
pub fn batch_values<'py, T, E>(
    py: Python<'py>,
    contacts: &PyReadonlyArray3<'_, f64>,
    evaluate: E,
) -> PyResult<Bound<'py, PyArray1<T>>>
where
    T: numpy::Element + Send,
    E: FnOnce(&[[f64; 2]], usize) -> fcgrasp::Result<Vec<T>> + Send,
{
    let (points, fingers) = batch_of(contacts)?;
    if fingers == 0 {
        return Ok(PyArray1::from_vec(py, Vec::new()));
    }
    let values = py.detach(|| evaluate(&points, fingers)).py(py)?;
    Ok(PyArray1::from_vec(py, values))
}

/// The `(3, m)` wrench matrix of one grasp.
#[pyfunction]
pub fn wrenches<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    fcgrasp::error::check_mu(mu).py(py)?;
    let points = points_of(&contacts)?;
    let cs = contacts_at_points(&polygon.inner, &points).py(py)?;
    let w = fcgrasp::primitive_wrenches(&polygon.inner, &cs, mu);
    let m = w.len();
    let mut flat = Vec::with_capacity(3 * m);
    for row in 0..3 {
        flat.extend(w.iter().map(|x| x[row]));
    }
    PyArray1::from_vec(py, flat).reshape([3, m])
}

/// Force closure of each grasp in a `(B, k, 2)` batch.
#[pyfunction]
pub fn is_force_closure<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    run_batch(py, polygon, contacts, mu, closure::is_force_closure)
}

/// Equilibrium of each grasp in a `(B, k, 2)` batch.
#[pyfunction]
pub fn is_equilibrium<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    run_batch(py, polygon, contacts, mu, closure::is_equilibrium)
}

/// Epsilon (or signed epsilon) of each grasp in a `(B, k, 2)` batch.
#[pyfunction]
pub fn epsilon<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
    mu: f64,
    signed: bool,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    if signed {
        run_batch(py, polygon, contacts, mu, closure::signed_epsilon)
    } else {
        run_batch(py, polygon, contacts, mu, closure::epsilon)
    }
}
