//! Nguyen's frictionless 4-finger construction: the `NguyenGrasp` class, `nguyen_grasp` and `nguyen_grasps`.

use crate::error::{to_py_err, IntoPyResult};
use crate::geometry::{py_bool, PyPolygon};
use crate::record::{self, RecordClass};
use fcgrasp::nguyen::{self, NguyenGrasp};
use fcgrasp::record::{Field, Record, Value};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::borrow::Cow;
use std::sync::OnceLock;

/// The result of Nguyen's construction on four edges (immutable): one read-only
/// property per column of `fcgrasp.record.fields_of("NguyenGrasp")`, and `to_dict()`.
#[pyclass(name = "NguyenGrasp", module = "fcgrasp._core", frozen)]
pub struct PyNguyenGrasp {
    inner: NguyenGrasp,
}

impl PyNguyenGrasp {
    fn new(inner: NguyenGrasp) -> Self {
        PyNguyenGrasp { inner }
    }
}

impl RecordClass for PyNguyenGrasp {
    fn fields() -> &'static [Field] {
        static FIELDS: OnceLock<Vec<Field>> = OnceLock::new();
        FIELDS.get_or_init(NguyenGrasp::fields)
    }
    fn values(&self) -> Cow<'_, [Value]> {
        Cow::Owned(self.inner.values())
    }
    fn rows(&self) -> usize {
        4
    }
}

#[pymethods]
impl PyNguyenGrasp {
    fn __bool__(&self) -> bool {
        self.inner.ok()
    }

    /// A JSON-serialisable dict of every column (missing parts and NaN become None).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.record_dict(py)
    }

    /// Pickle support: the construction, field by field.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyAny>,))> {
        let py = slf.py();
        let restore = py.import("fcgrasp._core")?.getattr("_restore_nguyen")?;
        Ok((restore, (record::state(py, &slf.get().inner)?,)))
    }

    fn __repr__(&self) -> String {
        let g = &self.inner;
        let e = g.edges;
        match &g.failure {
            None => format!(
                "NguyenGrasp(ok=True, pairing=(({}, {}), ({}, {})), depth={}, epsilon={})",
                e[0],
                e[1],
                e[2],
                e[3],
                fcgrasp::error::short(g.depth),
                fcgrasp::error::short(g.epsilon)
            ),
            Some((step, _)) => format!(
                "NguyenGrasp(ok=False, pairing=(({}, {}), ({}, {})), failed_step={step}, force_closure={})",
                e[0],
                e[1],
                e[2],
                e[3],
                py_bool(g.force_closure)
            ),
        }
    }
}

fn edge_indices(py: Python<'_>, edges: &[i64]) -> PyResult<Vec<usize>> {
    edges
        .iter()
        .enumerate()
        .map(|(i, &e)| {
            usize::try_from(e).map_err(|_| {
                to_py_err(
                    py,
                    fcgrasp::Error::argument(
                        "edges",
                        format!(
                            "edge index {e} (entry {i}) is negative; edges are numbered from 0"
                        ),
                    ),
                )
            })
        })
        .collect()
}

/// Nguyen's construction on four edges: the best of the three pairings (`best`), or
/// `edges[0], edges[1]` against `edges[2], edges[3]`.
#[pyfunction]
pub fn nguyen_grasp(
    py: Python<'_>,
    polygon: &PyPolygon,
    edges: Vec<i64>,
    best: bool,
) -> PyResult<PyNguyenGrasp> {
    let edges = edge_indices(py, &edges)?;
    let inner = &polygon.inner;
    let grasp = py
        .detach(|| {
            if best {
                nguyen::nguyen_grasp(inner, &edges)
            } else {
                nguyen::check_edges(inner, &edges).map(|e| nguyen::construct(inner, e))
            }
        })
        .py(py)?;
    Ok(PyNguyenGrasp::new(grasp))
}

/// Every edge quadruple and pairing that admits Nguyen's construction.
#[pyfunction]
#[pyo3(signature = (polygon, limit=None))]
pub fn nguyen_grasps(
    py: Python<'_>,
    polygon: &PyPolygon,
    limit: Option<usize>,
) -> Vec<PyNguyenGrasp> {
    let inner = &polygon.inner;
    let grasps = py.detach(|| nguyen::nguyen_grasps(inner, limit));
    grasps.into_iter().map(PyNguyenGrasp::new).collect()
}

/// Rebuilds a `NguyenGrasp` from its pickled state.
#[pyfunction]
pub fn _restore_nguyen(state: &Bound<'_, PyAny>) -> PyResult<PyNguyenGrasp> {
    Ok(PyNguyenGrasp::new(record::from_state(state)?))
}
