//! The batched required friction and `analyze` with its `GraspAnalysis` result class.

use crate::closure::batch_of;
use crate::error::IntoPyResult;
use crate::geometry::{array_of, finite, points_of, PyPolygon};
use fcgrasp::{batch, grasp::contacts_at_points, quality, Analysis, QualityOptions};
use numpy::{PyArray1, PyArray2, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Required friction of each grasp in a `(B, k, 2)` batch.
#[pyfunction]
pub fn required_friction<'py>(
    py: Python<'py>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray3<'_, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (points, fingers) = batch_of(&contacts)?;
    if fingers == 0 {
        return Ok(PyArray1::from_vec(py, Vec::new()));
    }
    let inner = &polygon.inner;
    let values = py
        .detach(|| {
            batch::evaluate_contacts(inner, &points, fingers, |c| {
                quality::required_friction(inner, c).0
            })
        })
        .py(py)?;
    Ok(PyArray1::from_vec(py, values))
}

/// Full analysis of one grasp.
#[pyfunction]
#[pyo3(signature = (polygon, contacts, mu, static_penalty, dynamic_penalty, margin_threshold, finger_extension=None, finger_length=None, finger_width=0.0))]
#[allow(clippy::too_many_arguments)]
pub fn analyze(
    py: Python<'_>,
    polygon: &PyPolygon,
    contacts: PyReadonlyArray2<'_, f64>,
    mu: f64,
    static_penalty: f64,
    dynamic_penalty: f64,
    margin_threshold: f64,
    finger_extension: Option<f64>,
    finger_length: Option<f64>,
    finger_width: f64,
) -> PyResult<PyGraspAnalysis> {
    let points = points_of(&contacts)?;
    let options = quality_options(
        static_penalty,
        dynamic_penalty,
        margin_threshold,
        finger_extension,
        finger_length,
        finger_width,
    );
    let inner = &polygon.inner;
    let analysis = py
        .detach(|| {
            fcgrasp::quality::check_finger_count(points.len())?;
            let cs = contacts_at_points(inner, &points)?;
            fcgrasp::analyze(inner, &cs, mu, &options)
        })
        .py(py)?;
    Ok(PyGraspAnalysis::new(analysis, inner))
}

/// The quality settings shared by `analyze` and `SolveSettings`.
pub fn quality_options(
    static_penalty: f64,
    dynamic_penalty: f64,
    margin_threshold: f64,
    finger_extension: Option<f64>,
    finger_length: Option<f64>,
    finger_width: f64,
) -> QualityOptions {
    QualityOptions {
        static_penalty,
        dynamic_penalty,
        margin_threshold,
        finger_extension,
        finger: fcgrasp::approach::Finger {
            length: finger_length,
            width: finger_width,
        },
    }
}

/// The analysis of one grasp (immutable).
#[pyclass(name = "GraspAnalysis", module = "fcgrasp._core", frozen)]
pub struct PyGraspAnalysis {
    pub inner: Analysis,
    pub(crate) vertices: Vec<[f64; 2]>,
    pub(crate) centroid: [f64; 2],
    pub(crate) rho: f64,
}

impl PyGraspAnalysis {
    /// Wraps an analysis of a grasp on `polygon`.
    pub fn new(inner: Analysis, polygon: &fcgrasp::Polygon) -> Self {
        let c = polygon.centroid();
        PyGraspAnalysis {
            inner,
            vertices: polygon.vertices().iter().map(|p| [p.x, p.y]).collect(),
            centroid: [c.x, c.y],
            rho: polygon.rho(),
        }
    }

    fn forces_rows(&self) -> Vec<[f64; 2]> {
        match &self.inner.forces {
            Some(f) => f.iter().map(|v| [v.x, v.y]).collect(),
            None => vec![[f64::NAN, f64::NAN]; self.inner.contacts.len()],
        }
    }
}

#[pymethods]
impl PyGraspAnalysis {
    #[getter]
    fn vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(py, self.vertices.iter().copied())
    }
    #[getter]
    fn centroid<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.centroid.to_vec())
    }
    #[getter]
    fn rho(&self) -> f64 {
        self.rho
    }
    #[getter]
    fn contacts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(
            py,
            self.inner.contacts.iter().map(|c| [c.point.x, c.point.y]),
        )
    }
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        PyArray1::from_vec(
            py,
            self.inner.contacts.iter().map(|c| c.edge as i64).collect(),
        )
    }
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.contacts.iter().map(|c| c.t).collect())
    }
    #[getter]
    fn s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.contacts.iter().map(|c| c.s).collect())
    }
    #[getter]
    fn normals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(
            py,
            self.inner.contacts.iter().map(|c| [c.normal.x, c.normal.y]),
        )
    }
    #[getter]
    fn forces<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array_of(py, self.forces_rows().into_iter())
    }
    #[getter]
    fn n_fingers(&self) -> usize {
        self.inner.contacts.len()
    }
    #[getter]
    fn mu(&self) -> f64 {
        self.inner.mu
    }
    #[getter]
    fn force_closure(&self) -> bool {
        self.inner.force_closure
    }
    #[getter]
    fn equilibrium(&self) -> bool {
        self.inner.equilibrium
    }
    #[getter]
    fn epsilon(&self) -> f64 {
        self.inner.epsilon
    }
    #[getter]
    fn signed_epsilon(&self) -> f64 {
        self.inner.signed_epsilon
    }
    #[getter]
    fn required_friction(&self) -> f64 {
        self.inner.required_friction
    }
    #[getter]
    fn force_arrangement_fit(&self) -> bool {
        self.inner.force_arrangement_fit
    }
    #[getter]
    fn grasping_margin(&self) -> f64 {
        self.inner.grasping_margin
    }
    #[getter]
    fn margins<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.margins.clone())
    }
    #[getter]
    fn approachable<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_vec(py, self.inner.approachable.clone())
    }
    #[getter]
    fn real_focus_fit(&self) -> bool {
        self.inner.real_focus_fit
    }
    #[getter]
    fn fitness(&self) -> f64 {
        self.inner.paper_fitness
    }
    #[getter]
    fn q1(&self) -> f64 {
        self.inner.q1
    }
    #[getter]
    fn q2(&self) -> f64 {
        self.inner.q2
    }
    #[getter]
    fn q3(&self) -> f64 {
        self.inner.q3
    }
    #[getter]
    fn focus<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner
            .focus
            .map(|f| PyArray1::from_vec(py, vec![f.x, f.y]))
    }
    #[getter]
    fn focus_offset(&self) -> f64 {
        self.inner.focus_offset
    }

    /// A JSON-serialisable dict of every field; values that are not finite
    /// (no focus, no equilibrium at any friction) become `None`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let a = &self.inner;
        let d = PyDict::new(py);
        let rows = |v: Vec<[f64; 2]>| -> Vec<Vec<Option<f64>>> {
            v.into_iter()
                .map(|r| vec![finite(r[0]), finite(r[1])])
                .collect()
        };
        d.set_item("n_fingers", a.contacts.len())?;
        d.set_item(
            "vertices",
            self.vertices.iter().map(|v| v.to_vec()).collect::<Vec<_>>(),
        )?;
        d.set_item("centroid", self.centroid.to_vec())?;
        d.set_item("rho", self.rho)?;
        d.set_item("mu", a.mu)?;
        d.set_item(
            "contacts",
            rows(a.contacts.iter().map(|c| [c.point.x, c.point.y]).collect()),
        )?;
        d.set_item(
            "edges",
            a.contacts.iter().map(|c| c.edge).collect::<Vec<_>>(),
        )?;
        d.set_item("t", a.contacts.iter().map(|c| c.t).collect::<Vec<_>>())?;
        d.set_item("s", a.contacts.iter().map(|c| c.s).collect::<Vec<_>>())?;
        d.set_item(
            "normals",
            rows(
                a.contacts
                    .iter()
                    .map(|c| [c.normal.x, c.normal.y])
                    .collect(),
            ),
        )?;
        d.set_item(
            "forces",
            a.forces.as_ref().map(|_| rows(self.forces_rows())),
        )?;
        d.set_item("force_closure", a.force_closure)?;
        d.set_item("equilibrium", a.equilibrium)?;
        d.set_item("epsilon", a.epsilon)?;
        d.set_item("signed_epsilon", finite(a.signed_epsilon))?;
        d.set_item("required_friction", finite(a.required_friction))?;
        d.set_item("force_arrangement_fit", a.force_arrangement_fit)?;
        d.set_item("grasping_margin", a.grasping_margin)?;
        d.set_item("margins", a.margins.clone())?;
        d.set_item("approachable", a.approachable.clone())?;
        d.set_item("real_focus_fit", a.real_focus_fit)?;
        d.set_item("fitness", a.paper_fitness)?;
        d.set_item("q1", finite(a.q1))?;
        d.set_item("q2", finite(a.q2))?;
        d.set_item("q3", finite(a.q3))?;
        d.set_item("focus", a.focus.map(|f| vec![f.x, f.y]))?;
        d.set_item("focus_offset", finite(a.focus_offset))?;
        Ok(d)
    }

    /// Pickle support (see `pickle.rs`).
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        crate::pickle::reduce_analysis(py, self)
    }

    fn __repr__(&self) -> String {
        let a = &self.inner;
        format!(
            "GraspAnalysis(fingers={}, mu={}, force_closure={}, equilibrium={}, epsilon={}, required_friction={}, fitness={})",
            a.contacts.len(),
            a.mu,
            if a.force_closure { "True" } else { "False" },
            if a.equilibrium { "True" } else { "False" },
            fcgrasp::error::short(a.epsilon),
            fcgrasp::error::short(a.required_friction),
            fcgrasp::error::short(a.paper_fitness)
        )
    }
}
