//! The wrench matrix and the batched tests of force closure, equilibrium and epsilon.

use crate::error::IntoPyResult;
use crate::geometry::{points_of, PyPolygon};
use fcgrasp::batch::{Placements, SEQUENTIAL_GRASPS};
use fcgrasp::{batch, closure, grasp::contacts_at_points, Polygon};
use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyTuple};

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

/// Runs a measure over a batch of contact points (`(B, k, 2)`), or of perimeter
/// coordinates `s` or `(edges, t)` (each `(B, k)`) when `contacts` is `None`, with the
/// GIL released for all but small batches, and returns a 1-D array.
#[allow(clippy::too_many_arguments)]
fn run_batch<'py, T, F>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: Option<PyReadonlyArray3<'_, f64>>,
    s: Option<PyReadonlyArray2<'_, f64>>,
    edges: Option<PyReadonlyArray2<'_, i64>>,
    t: Option<PyReadonlyArray2<'_, f64>>,
    mu: f64,
    measure: F,
) -> PyResult<Bound<'py, PyArray1<T>>>
where
    T: numpy::Element + Send,
    F: Fn(&[nalgebra::Vector3<f64>]) -> T + Sync + Send,
{
    let polygon = &polygon.inner;
    let run = |placements: Placements<'_>, fingers: usize| -> PyResult<Bound<'py, PyArray1<T>>> {
        if fingers == 0 {
            return Ok(PyArray1::from_vec(py, Vec::new()));
        }
        let evaluate = || batch::evaluate_placed(polygon, placements, fingers, mu, &measure);
        let values = if placements.len() / fingers < SEQUENTIAL_GRASPS {
            evaluate()
        } else {
            py.detach(evaluate)
        };
        Ok(PyArray1::from_vec(py, values.py(py)?))
    };
    match (contacts, s, edges, t) {
        (Some(contacts), None, None, None) => {
            let (points, fingers) = batch_of(&contacts)?;
            run(Placements::Points(&points), fingers)
        }
        (None, Some(s), None, None) => {
            let fingers = s.shape()[1];
            let s = owned(&s);
            run(Placements::Perimeter(&s), fingers)
        }
        (None, None, Some(edges), Some(t)) => {
            if edges.shape() != t.shape() {
                return Err(crate::error::to_py_err(
                    py,
                    fcgrasp::Error::argument(
                        "t",
                        format!(
                            "edges has shape {:?} and t {:?}; they must have the same shape",
                            edges.shape(),
                            t.shape()
                        ),
                    ),
                ));
            }
            let fingers = t.shape()[1];
            let t = owned(&t);
            let edges = edge_indices(py, polygon, &edges, &t, fingers)?;
            run(
                Placements::Edges {
                    edges: &edges,
                    t: &t,
                },
                fingers,
            )
        }
        _ => Err(crate::error::to_py_err(
            py,
            fcgrasp::Error::argument(
                "contacts",
                "give the contacts as exactly one of: contacts (points), s, or edges with t",
            ),
        )),
    }
}

/// A `(B, k)` array's entries in row-major order, copied once.
fn owned<T: numpy::Element + Copy>(array: &PyReadonlyArray2<'_, T>) -> Vec<T> {
    match array.as_slice() {
        Ok(flat) => flat.to_vec(),
        Err(_) => array.as_array().iter().copied().collect(),
    }
}

/// The edge indices as `usize`, read once from the array; a negative one is named
/// like the core names an edge out of range.
fn edge_indices(
    py: Python<'_>,
    polygon: &Polygon,
    edges: &PyReadonlyArray2<'_, i64>,
    t: &[f64],
    fingers: usize,
) -> PyResult<Vec<usize>> {
    let index = |(i, &edge): (usize, &i64)| {
        usize::try_from(edge).map_err(|_| {
            crate::error::to_py_err(
                py,
                fcgrasp::Error::InvalidContact(format!(
                    "grasp {}: contact {} (edges = {edge}, t = {}): edge {edge} does not exist; the polygon has {} edges",
                    i / fingers,
                    i % fingers,
                    t[i],
                    polygon.n_edges()
                )),
            )
        })
    };
    match edges.as_slice() {
        Ok(flat) => flat.iter().enumerate().map(index).collect(),
        Err(_) => edges.as_array().iter().enumerate().map(index).collect(),
    }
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

/// Force closure of each grasp of a batch: contact points `(B, k, 2)`, or perimeter
/// coordinates `s` or `(edges, t)` (each `(B, k)`).
#[pyfunction]
#[pyo3(signature = (polygon, contacts, mu, *, s=None, edges=None, t=None))]
pub fn is_force_closure<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: Option<PyReadonlyArray3<'_, f64>>,
    mu: f64,
    s: Option<PyReadonlyArray2<'_, f64>>,
    edges: Option<PyReadonlyArray2<'_, i64>>,
    t: Option<PyReadonlyArray2<'_, f64>>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    run_batch(
        py,
        polygon,
        contacts,
        s,
        edges,
        t,
        mu,
        closure::is_force_closure,
    )
}

/// Equilibrium of each grasp of a batch (contacts as in [`is_force_closure`]).
#[pyfunction]
#[pyo3(signature = (polygon, contacts, mu, *, s=None, edges=None, t=None))]
pub fn is_equilibrium<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: Option<PyReadonlyArray3<'_, f64>>,
    mu: f64,
    s: Option<PyReadonlyArray2<'_, f64>>,
    edges: Option<PyReadonlyArray2<'_, i64>>,
    t: Option<PyReadonlyArray2<'_, f64>>,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    run_batch(
        py,
        polygon,
        contacts,
        s,
        edges,
        t,
        mu,
        closure::is_equilibrium,
    )
}

/// Epsilon (or signed epsilon) of each grasp of a batch (contacts as in
/// [`is_force_closure`]).
#[pyfunction]
#[pyo3(signature = (polygon, contacts, mu, signed, *, s=None, edges=None, t=None))]
#[allow(clippy::too_many_arguments)]
pub fn epsilon<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: Option<PyReadonlyArray3<'_, f64>>,
    mu: f64,
    signed: bool,
    s: Option<PyReadonlyArray2<'_, f64>>,
    edges: Option<PyReadonlyArray2<'_, i64>>,
    t: Option<PyReadonlyArray2<'_, f64>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    if signed {
        run_batch(
            py,
            polygon,
            contacts,
            s,
            edges,
            t,
            mu,
            closure::signed_epsilon,
        )
    } else {
        run_batch(py, polygon, contacts, s, edges, t, mu, closure::epsilon)
    }
}

// ------------------------------------------------------------ one grasp, directly

/// A number given as a Python `float` or `int` (not `bool`, not a numpy scalar):
/// the types that need no coercion; `None` for anything else.
fn plain_number(item: &Bound<'_, PyAny>) -> Option<f64> {
    if let Ok(x) = item.cast_exact::<PyFloat>() {
        return Some(x.value());
    }
    // i64 -> f64 rounds to nearest, as numpy's int64 -> float64 does.
    item.cast_exact::<PyInt>()
        .ok()
        .and_then(|i| i.extract::<i64>().ok())
        .map(|i| i as f64)
}

/// A pair `[x, y]` / `(x, y)` of plain numbers.
fn plain_pair(item: &Bound<'_, PyAny>) -> Option<[f64; 2]> {
    let pair =
        |a: Bound<'_, PyAny>, b: Bound<'_, PyAny>| Some([plain_number(&a)?, plain_number(&b)?]);
    if let Ok(list) = item.cast_exact::<PyList>() {
        if list.len() == 2 {
            return pair(list.get_item(0).ok()?, list.get_item(1).ok()?);
        }
    } else if let Ok(tuple) = item.cast_exact::<PyTuple>() {
        if tuple.len() == 2 {
            return pair(tuple.get_item(0).ok()?, tuple.get_item(1).ok()?);
        }
    }
    None
}

/// At least one point, given as a C-contiguous `(m, 2)` float64 array or a list or
/// tuple of plain number pairs; `None` for any other form (empty, other dtypes,
/// nested deeper, numpy scalars, ...), which the Python layer coerces and checks.
fn plain_points(obj: &Bound<'_, PyAny>) -> Option<Vec<[f64; 2]>> {
    if let Ok(array) = obj.cast::<PyArray2<f64>>() {
        let array = array.try_readonly().ok()?;
        if array.shape()[1] != 2 || array.shape()[0] == 0 {
            return None;
        }
        return Some(array.as_slice().ok()?.as_chunks::<2>().0.to_vec());
    }
    let points: Option<Vec<[f64; 2]>> = if let Ok(list) = obj.cast_exact::<PyList>() {
        list.iter().map(|item| plain_pair(&item)).collect()
    } else if let Ok(tuple) = obj.cast_exact::<PyTuple>() {
        tuple.iter().map(|item| plain_pair(&item)).collect()
    } else {
        None
    };
    points.filter(|p| !p.is_empty())
}

/// Polygons of more vertices than this are validated with the GIL released.
const DETACHED_VERTICES: usize = 256;

/// Runs `measure` on one grasp when `vertices`, `contacts` and `mu` come in the
/// common forms (a compiled `Polygon` or a `fcgrasp.Polygon` or plain vertex pairs;
/// plain contact pairs or a `(k, 2)` float64 array; a `float` or `int`): the result,
/// or `None` to let the Python layer coerce the input. A polygon already built is
/// never validated again; errors are the core's, as on the general path.
fn direct<'py, T, F>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    contacts: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    measure: F,
) -> PyResult<Option<T>>
where
    F: Fn(&[nalgebra::Vector3<f64>]) -> T + Sync,
    T: Send,
{
    let Some(mu) = plain_number(mu) else {
        return Ok(None);
    };
    let Some(points) = plain_points(contacts) else {
        return Ok(None);
    };
    let built: Polygon;
    let compiled;
    let polygon = if let Ok(p) = vertices.cast_exact::<PyPolygon>() {
        &p.get().inner
    } else if vertices.is_instance_of::<PyList>()
        || vertices.is_instance_of::<PyTuple>()
        || vertices.is_instance_of::<numpy::PyUntypedArray>()
    {
        let Some(v) = plain_points(vertices) else {
            return Ok(None);
        };
        built = if v.len() > DETACHED_VERTICES {
            py.detach(|| Polygon::new(&v))
        } else {
            Polygon::new(&v)
        }
        .py(py)?;
        &built
    } else {
        // A `fcgrasp.Polygon` carries its compiled polygon as `_core`.
        match vertices.getattr(pyo3::intern!(py, "_core")) {
            Ok(inner) => match inner.cast_into_exact::<PyPolygon>() {
                Ok(p) => {
                    compiled = p;
                    &compiled.get().inner
                }
                Err(_) => return Ok(None),
            },
            Err(_) => return Ok(None),
        }
    };
    let fingers = points.len();
    let mut values =
        batch::evaluate_placed(polygon, Placements::Points(&points), fingers, mu, measure)
            .py(py)?;
    Ok(values.pop())
}

/// [`is_force_closure`] of one grasp given in common forms, or `None` (see [`direct`]).
#[pyfunction]
pub fn _is_force_closure_direct<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    contacts: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
) -> PyResult<Option<bool>> {
    direct(py, vertices, contacts, mu, closure::is_force_closure)
}

/// [`is_equilibrium`] of one grasp given in common forms, or `None` (see [`direct`]).
#[pyfunction]
pub fn _is_equilibrium_direct<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    contacts: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
) -> PyResult<Option<bool>> {
    direct(py, vertices, contacts, mu, closure::is_equilibrium)
}

/// [`epsilon`] of one grasp given in common forms (and `signed` a `bool`), or `None`
/// (see [`direct`]).
#[pyfunction]
pub fn _epsilon_direct<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    contacts: &Bound<'py, PyAny>,
    mu: &Bound<'py, PyAny>,
    signed: &Bound<'py, PyAny>,
) -> PyResult<Option<f64>> {
    let Ok(signed) = signed.cast_exact::<PyBool>() else {
        return Ok(None);
    };
    if signed.is_true() {
        direct(py, vertices, contacts, mu, closure::signed_epsilon)
    } else {
        direct(py, vertices, contacts, mu, closure::epsilon)
    }
}
