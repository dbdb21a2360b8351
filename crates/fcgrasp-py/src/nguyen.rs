//! Nguyen's frictionless 4-finger construction: the `NguyenGrasp` class, `nguyen_grasp` and `nguyen_grasps`.

use crate::error::{to_py_err, IntoPyResult};
use crate::geometry::{array_of, finite, py_bool, PyPolygon};
use fcgrasp::nguyen::{self, NguyenGrasp, Sector};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The result of Nguyen's construction on four edges (immutable).
#[pyclass(name = "NguyenGrasp", module = "fcgrasp._core", frozen)]
pub struct PyNguyenGrasp {
    inner: NguyenGrasp,
    normals: Vec<[f64; 2]>,
}

impl PyNguyenGrasp {
    fn new(inner: NguyenGrasp, polygon: &fcgrasp::Polygon) -> Self {
        let normals = inner
            .edges
            .iter()
            .map(|&e| {
                let n = polygon.inward_normal(e);
                [n.x, n.y]
            })
            .collect();
        PyNguyenGrasp { inner, normals }
    }
}

fn sector_angles(s: &Option<Sector>) -> Option<[f64; 2]> {
    s.map(|s| [s.start, s.end()])
}

fn sector_rays(s: &Option<Sector>) -> Option<Vec<[f64; 2]>> {
    s.map(|s| s.directions().iter().map(|d| [d.x, d.y]).collect())
}

fn rows_of(points: &[nalgebra::Point2<f64>]) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p.x, p.y]).collect()
}

#[pymethods]
impl PyNguyenGrasp {
    #[getter]
    fn ok(&self) -> bool {
        self.inner.ok()
    }
    fn __bool__(&self) -> bool {
        self.inner.ok()
    }
    #[getter]
    fn failed_step(&self) -> Option<u8> {
        self.inner.failure.as_ref().map(|f| f.0)
    }
    #[getter]
    fn reason(&self) -> Option<String> {
        self.inner.failure.as_ref().map(|f| f.1.clone())
    }
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(py, self.inner.edges.iter().map(|&e| e as i64).collect())
    }
    #[getter]
    fn pairing(&self) -> ((usize, usize), (usize, usize)) {
        let e = self.inner.edges;
        ((e[0], e[1]), (e[2], e[3]))
    }
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(py, self.normals.iter().copied())
    }
    #[getter]
    fn sector12<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        sector_angles(&self.inner.sector12).map(|a| PyArray1::from_vec(py, a.to_vec()))
    }
    #[getter]
    fn sector34<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        sector_angles(&self.inner.sector34).map(|a| PyArray1::from_vec(py, a.to_vec()))
    }
    #[getter]
    fn sector<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        sector_angles(&self.inner.sector).map(|a| PyArray1::from_vec(py, a.to_vec()))
    }
    #[getter]
    fn sector12_directions<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        sector_rays(&self.inner.sector12)
            .map(|r| array_of(py, r.into_iter()))
            .transpose()
    }
    #[getter]
    fn sector34_directions<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        sector_rays(&self.inner.sector34)
            .map(|r| array_of(py, r.into_iter()))
            .transpose()
    }
    #[getter]
    fn sector_directions<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        sector_rays(&self.inner.sector)
            .map(|r| array_of(py, r.into_iter()))
            .transpose()
    }
    #[getter]
    fn parallelogram12<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .parallelogram12
            .map(|p| array_of(py, rows_of(&p).into_iter()))
            .transpose()
    }
    #[getter]
    fn parallelogram34<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .parallelogram34
            .map(|p| array_of(py, rows_of(&p).into_iter()))
            .transpose()
    }
    #[getter]
    fn p12<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .p12
            .map(|p| PyArray1::from_vec(py, vec![p.x, p.y]))
    }
    #[getter]
    fn p34<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .p34
            .map(|p| PyArray1::from_vec(py, vec![p.x, p.y]))
    }
    #[getter]
    fn depth(&self) -> f64 {
        self.inner.depth
    }
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .contacts
            .as_ref()
            .map(|cs| array_of(py, cs.iter().map(|c| [c.point.x, c.point.y])))
            .transpose()
    }
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .contacts
            .as_ref()
            .map(|cs| PyArray1::from_vec(py, cs.iter().map(|c| c.t).collect()))
    }
    #[getter]
    fn magnitudes<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .magnitudes
            .map(|m| PyArray1::from_vec(py, m.to_vec()))
    }
    #[getter]
    fn force_closure(&self) -> bool {
        self.inner.force_closure
    }
    #[getter]
    fn epsilon(&self) -> f64 {
        self.inner.epsilon
    }

    /// A JSON-serialisable dict of every field (missing parts and NaN become None).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let g = &self.inner;
        let d = PyDict::new(py);
        let e = g.edges;
        d.set_item("ok", g.ok())?;
        d.set_item("failed_step", g.failure.as_ref().map(|f| f.0))?;
        d.set_item("reason", g.failure.as_ref().map(|f| f.1.clone()))?;
        d.set_item("edges", e.to_vec())?;
        d.set_item("pairing", vec![vec![e[0], e[1]], vec![e[2], e[3]]])?;
        d.set_item(
            "normals",
            self.normals.iter().map(|n| n.to_vec()).collect::<Vec<_>>(),
        )?;
        for (name, s) in [
            ("sector12", &g.sector12),
            ("sector34", &g.sector34),
            ("sector", &g.sector),
        ] {
            d.set_item(name, sector_angles(s).map(|a| a.to_vec()))?;
            d.set_item(
                format!("{name}_directions"),
                sector_rays(s).map(|r| r.iter().map(|v| v.to_vec()).collect::<Vec<_>>()),
            )?;
        }
        let para = |p: &Option<[nalgebra::Point2<f64>; 4]>| {
            p.map(|p| rows_of(&p).iter().map(|v| v.to_vec()).collect::<Vec<_>>())
        };
        d.set_item("parallelogram12", para(&g.parallelogram12))?;
        d.set_item("parallelogram34", para(&g.parallelogram34))?;
        d.set_item("p12", g.p12.map(|p| vec![p.x, p.y]))?;
        d.set_item("p34", g.p34.map(|p| vec![p.x, p.y]))?;
        d.set_item("depth", finite(g.depth))?;
        d.set_item(
            "contacts",
            g.contacts.as_ref().map(|cs| {
                cs.iter()
                    .map(|c| vec![c.point.x, c.point.y])
                    .collect::<Vec<_>>()
            }),
        )?;
        d.set_item(
            "t",
            g.contacts
                .as_ref()
                .map(|cs| cs.iter().map(|c| c.t).collect::<Vec<_>>()),
        )?;
        d.set_item("magnitudes", g.magnitudes.map(|m| m.to_vec()))?;
        d.set_item("force_closure", g.force_closure)?;
        d.set_item("epsilon", g.epsilon)?;
        Ok(d)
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
    Ok(PyNguyenGrasp::new(grasp, inner))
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
    grasps
        .into_iter()
        .map(|g| PyNguyenGrasp::new(g, inner))
        .collect()
}
