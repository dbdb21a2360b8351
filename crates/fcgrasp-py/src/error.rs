//! Maps core errors onto the Python exception hierarchy of `fcgrasp.errors`.

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyType;

/// Converts a core error into the matching `fcgrasp.errors` exception.
pub fn to_py_err(py: Python<'_>, err: fcgrasp::Error) -> PyErr {
    let class = match err {
        fcgrasp::Error::InvalidPolygon(_) => "InvalidPolygonError",
        fcgrasp::Error::InvalidContact(_) => "InvalidContactError",
        fcgrasp::Error::InvalidArgument { .. } => "InvalidArgumentError",
        fcgrasp::Error::Cancelled => "FcgraspError",
        fcgrasp::Error::InvalidImage(_) => "InvalidImageError",
    };
    exception(py, class, err.to_string())
}

/// An exception of the class `class` of `fcgrasp.errors` with `message`.
pub fn exception(py: Python<'_>, class: &str, message: String) -> PyErr {
    match py
        .import("fcgrasp.errors")
        .and_then(|m| m.getattr(class))
        .and_then(|c| c.cast_into::<PyType>().map_err(PyErr::from))
    {
        Ok(ty) => PyErr::from_type(ty, message),
        Err(_) => PyValueError::new_err(message),
    }
}

/// Extension trait: `result.py(py)?` turns a core `Result` into a `PyResult`.
pub trait IntoPyResult<T> {
    /// Converts the error with [`to_py_err`].
    fn py(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> IntoPyResult<T> for fcgrasp::Result<T> {
    fn py(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|err| to_py_err(py, err))
    }
}
