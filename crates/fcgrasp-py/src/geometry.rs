//! The `Polygon` class, `contacts_at` and the conversions of points and numbers shared by the bindings.

use crate::error::IntoPyResult;
use fcgrasp::Polygon;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// Copies an `(n, 2)` float array into points.
///
/// # Errors
/// `ValueError` when the array does not have 2 columns.
pub fn points_of(array: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<[f64; 2]>> {
    let view = array.as_array();
    if view.ncols() != 2 {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "expected an (n, 2) array of points, got shape ({}, {})",
            view.nrows(),
            view.ncols()
        )));
    }
    // The Python layer passes C-contiguous arrays: copy them in one pass.
    Ok(match array.as_slice() {
        Ok(flat) => flat.as_chunks::<2>().0.to_vec(),
        Err(_) => view.rows().into_iter().map(|r| [r[0], r[1]]).collect(),
    })
}

/// A `(k, 2)` numpy array from points.
pub fn array_of<'py>(
    py: Python<'py>,
    points: impl Iterator<Item = [f64; 2]>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = points.flat_map(|p| p.into_iter()).collect();
    let rows = flat.len() / 2;
    PyArray1::from_vec(py, flat).reshape([rows, 2])
}

/// Python's spelling of a flag, for `__repr__`.
pub fn py_bool(b: bool) -> &'static str {
    if b {
        "True"
    } else {
        "False"
    }
}

/// A validated simple polygon (the core's `Polygon`).
#[pyclass(name = "Polygon", module = "fcgrasp._core", frozen)]
pub struct PyPolygon {
    pub inner: Polygon,
}

#[pymethods]
impl PyPolygon {
    #[new]
    fn new(py: Python<'_>, vertices: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        let points = points_of(&vertices)?;
        let inner = py.detach(|| Polygon::new(&points)).py(py)?;
        Ok(PyPolygon { inner })
    }
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(py, self.inner.exterior().iter().map(|p| [p.x, p.y]))
    }
    #[getter]
    fn centroid<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = self.inner.centroid();
        PyArray1::from_vec(py, vec![c.x, c.y])
    }
    #[getter]
    fn area(&self) -> f64 {
        self.inner.area()
    }
    #[getter]
    fn perimeter(&self) -> f64 {
        self.inner.perimeter()
    }
    #[getter]
    fn rho(&self) -> f64 {
        self.inner.rho()
    }
    #[getter]
    fn n_edges(&self) -> usize {
        self.inner.n_edges()
    }
    #[getter]
    fn is_convex(&self) -> bool {
        self.inner.is_convex()
    }
    #[getter]
    fn is_ccw(&self) -> bool {
        self.inner.is_ccw()
    }
    /// Pickle support: `Polygon(vertices)`, or `polygon_with_holes(vertices, holes)`
    /// (validated again; the same polygon).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let vertices = slf.get().vertices(py)?;
        if slf.get().inner.n_holes() == 0 {
            return Ok((
                slf.get_type().into_any(),
                (vertices,).into_pyobject(py)?.into_any(),
            ));
        }
        let holes = crate::rings::polygon_holes(py, slf.get())?;
        let rebuild = py.import("fcgrasp._core")?.getattr("polygon_with_holes")?;
        Ok((rebuild, (vertices, holes).into_pyobject(py)?.into_any()))
    }
    fn __repr__(&self) -> String {
        let holes = match self.inner.n_holes() {
            0 => String::new(),
            k => format!(", holes={k}"),
        };
        format!(
            "Polygon(n_edges={}{holes}, area={}, convex={})",
            self.inner.n_edges(),
            fcgrasp::error::short(self.inner.area()),
            if self.inner.is_convex() {
                "True"
            } else {
                "False"
            }
        )
    }
}

/// Boundary points at perimeter coordinates `s`.
#[pyfunction]
pub fn contacts_at<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    s: PyReadonlyArray1<'_, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let s: Vec<f64> = s.as_array().to_vec();
    if let Some(i) = s.iter().position(|x| !x.is_finite()) {
        return Err(crate::error::to_py_err(
            py,
            fcgrasp::Error::argument(
                "s",
                format!("perimeter coordinate {i} is {}; it must be finite", s[i]),
            ),
        ));
    }
    let points: Vec<[f64; 2]> = s
        .iter()
        .map(|&si| {
            let p = polygon.inner.point_at(si);
            [p.x, p.y]
        })
        .collect();
    array_of(py, points.into_iter())
}
