//! Pickle support for the result and settings classes: each reduces to plain Python
//! values (numbers, tuples, lists, dicts) and is rebuilt from them field by field, so
//! an unpickled object equals the original exactly (floats round-trip bit for bit).
//!
//! `Polygon` and `SolveSettings` reduce to their constructor's arguments (the
//! constructor validates again); `GraspAnalysis` and `Solution` reduce to a state dict
//! read back by `_core._restore_analysis` / `_core._restore_solution`.

use crate::error::IntoPyResult;
use crate::quality::PyGraspAnalysis;
use crate::synth::{PySolution, PySolveSettings};
use fcgrasp::grasp::Contact;
use fcgrasp::{Analysis, Approach, Polygon, Solution, SolveOptions};
use nalgebra::{Point2, Vector2};
use pyo3::conversion::FromPyObjectOwned;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use pyo3::IntoPyObjectExt;

/// One contact: edge, t, s, point x, y, normal x, y, tangent x, y.
type ContactState = (usize, f64, f64, f64, f64, f64, f64, f64, f64);

/// `state[key]`, with an error naming the key when it is missing or of the wrong type.
fn field<'py, T: FromPyObjectOwned<'py>>(state: &Bound<'py, PyDict>, key: &str) -> PyResult<T> {
    let item = state.get_item(key)?.ok_or_else(|| {
        PyValueError::new_err(format!("not a pickled fcgrasp object: missing {key:?}"))
    })?;
    item.extract::<T>().map_err(|err| {
        PyValueError::new_err(format!(
            "not a pickled fcgrasp object: bad {key:?} ({})",
            Into::<PyErr>::into(err)
        ))
    })
}

fn pair(x: f64, y: f64) -> (f64, f64) {
    (x, y)
}

/// The arguments of `SolveSettings(...)` that rebuild `options` (the seed aside).
pub fn settings_args<'py>(
    py: Python<'py>,
    options: &SolveOptions,
) -> PyResult<Bound<'py, PyTuple>> {
    let q = &options.quality;
    let ga = &options.ga;
    let approach = match options.approach {
        Approach::Auto => None,
        other => Some(other.name()),
    };
    PyTuple::new(
        py,
        [
            options.fingers.into_bound_py_any(py)?,
            options.mu.into_bound_py_any(py)?,
            options.objective.name().into_bound_py_any(py)?,
            ga.population.into_bound_py_any(py)?,
            ga.generations.into_bound_py_any(py)?,
            ga.crossover_rate.into_bound_py_any(py)?,
            ga.mutation_rate.into_bound_py_any(py)?,
            ga.mutation_scale.into_bound_py_any(py)?,
            ga.elite.into_bound_py_any(py)?,
            ga.tournament.into_bound_py_any(py)?,
            ga.immigrant_rate.into_bound_py_any(py)?,
            ga.stall_generations.into_bound_py_any(py)?,
            q.static_penalty.into_bound_py_any(py)?,
            q.dynamic_penalty.into_bound_py_any(py)?,
            q.margin_threshold.into_bound_py_any(py)?,
            q.finger_extension.into_bound_py_any(py)?,
            approach.into_bound_py_any(py)?,
            q.finger.length.into_bound_py_any(py)?,
            q.finger.width.into_bound_py_any(py)?,
        ],
    )
}

/// The options rebuilt by `SolveSettings(*args)` (validated again), with `seed`.
fn options_from_args(
    py: Python<'_>,
    args: &Bound<'_, PyTuple>,
    seed: u64,
) -> PyResult<SolveOptions> {
    let settings = py.get_type::<PySolveSettings>().call1(args)?;
    let mut options = settings.cast::<PySolveSettings>()?.get().options;
    options.ga.seed = seed;
    Ok(options)
}

/// The core analysis as a dict of plain values.
fn analysis_state<'py>(py: Python<'py>, a: &Analysis) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let contacts: Vec<ContactState> = a
        .contacts
        .iter()
        .map(|c| {
            (
                c.edge,
                c.t,
                c.s,
                c.point.x,
                c.point.y,
                c.normal.x,
                c.normal.y,
                c.tangent.x,
                c.tangent.y,
            )
        })
        .collect();
    d.set_item("contacts", contacts)?;
    d.set_item("mu", a.mu)?;
    d.set_item("force_closure", a.force_closure)?;
    d.set_item("equilibrium", a.equilibrium)?;
    d.set_item("epsilon", a.epsilon)?;
    d.set_item("signed_epsilon", a.signed_epsilon)?;
    d.set_item("required_friction", a.required_friction)?;
    d.set_item(
        "forces",
        a.forces
            .as_ref()
            .map(|f| f.iter().map(|v| pair(v.x, v.y)).collect::<Vec<_>>()),
    )?;
    d.set_item("focus", a.focus.map(|p| pair(p.x, p.y)))?;
    d.set_item("focus_offset", a.focus_offset)?;
    d.set_item("margins", a.margins.clone())?;
    d.set_item("approachable", a.approachable.clone())?;
    d.set_item("force_arrangement_fit", a.force_arrangement_fit)?;
    d.set_item("grasping_margin", a.grasping_margin)?;
    d.set_item("real_focus_fit", a.real_focus_fit)?;
    d.set_item("paper_fitness", a.paper_fitness)?;
    d.set_item("q1", a.q1)?;
    d.set_item("q2", a.q2)?;
    d.set_item("q3", a.q3)?;
    Ok(d)
}

/// The core analysis from [`analysis_state`]'s dict.
fn analysis_from_state(state: &Bound<'_, PyDict>) -> PyResult<Analysis> {
    let contacts: Vec<ContactState> = field(state, "contacts")?;
    let forces: Option<Vec<(f64, f64)>> = field(state, "forces")?;
    let focus: Option<(f64, f64)> = field(state, "focus")?;
    Ok(Analysis {
        contacts: contacts
            .into_iter()
            .map(|(edge, t, s, px, py, nx, ny, tx, ty)| Contact {
                edge,
                t,
                s,
                point: Point2::new(px, py),
                normal: Vector2::new(nx, ny),
                tangent: Vector2::new(tx, ty),
            })
            .collect(),
        mu: field(state, "mu")?,
        force_closure: field(state, "force_closure")?,
        equilibrium: field(state, "equilibrium")?,
        epsilon: field(state, "epsilon")?,
        signed_epsilon: field(state, "signed_epsilon")?,
        required_friction: field(state, "required_friction")?,
        forces: forces.map(|f| f.into_iter().map(|(x, y)| Vector2::new(x, y)).collect()),
        focus: focus.map(|(x, y)| Point2::new(x, y)),
        focus_offset: field(state, "focus_offset")?,
        margins: field(state, "margins")?,
        approachable: field(state, "approachable")?,
        force_arrangement_fit: field(state, "force_arrangement_fit")?,
        grasping_margin: field(state, "grasping_margin")?,
        real_focus_fit: field(state, "real_focus_fit")?,
        paper_fitness: field(state, "paper_fitness")?,
        q1: field(state, "q1")?,
        q2: field(state, "q2")?,
        q3: field(state, "q3")?,
    })
}

fn restorer<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("fcgrasp._core")?.getattr(name)
}

/// `GraspAnalysis.__reduce__`: `(_restore_analysis, (state,))`.
pub fn reduce_analysis<'py>(
    py: Python<'py>,
    analysis: &PyGraspAnalysis,
) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
    let state = analysis_state(py, &analysis.inner)?;
    state.set_item(
        "vertices",
        analysis
            .vertices
            .iter()
            .map(|v| pair(v[0], v[1]))
            .collect::<Vec<_>>(),
    )?;
    state.set_item("centroid", pair(analysis.centroid[0], analysis.centroid[1]))?;
    state.set_item("rho", analysis.rho)?;
    Ok((restorer(py, "_restore_analysis")?, (state,)))
}

/// Rebuilds a `GraspAnalysis` from its pickled state.
#[pyfunction]
pub fn _restore_analysis(state: &Bound<'_, PyDict>) -> PyResult<PyGraspAnalysis> {
    let vertices: Vec<(f64, f64)> = field(state, "vertices")?;
    let centroid: (f64, f64) = field(state, "centroid")?;
    Ok(PyGraspAnalysis {
        inner: analysis_from_state(state)?,
        vertices: vertices.into_iter().map(|(x, y)| [x, y]).collect(),
        centroid: [centroid.0, centroid.1],
        rho: field(state, "rho")?,
    })
}

/// `Solution.__reduce__`: `(_restore_solution, (state,))`.
pub fn reduce_solution<'py>(
    py: Python<'py>,
    solution: &PySolution,
) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
    let s: &Solution = &solution.inner;
    let state = PyDict::new(py);
    state.set_item(
        "vertices",
        solution
            .polygon
            .vertices()
            .iter()
            .map(|p| pair(p.x, p.y))
            .collect::<Vec<_>>(),
    )?;
    state.set_item("analysis", analysis_state(py, &s.analysis)?)?;
    state.set_item("fitness", s.fitness)?;
    state.set_item(
        "history",
        s.history
            .iter()
            .map(|r| pair(r[0], r[1]))
            .collect::<Vec<_>>(),
    )?;
    state.set_item("generations", s.generations)?;
    state.set_item("evaluations", s.evaluations)?;
    state.set_item("seed", s.seed)?;
    state.set_item("elapsed_s", s.elapsed_s)?;
    state.set_item("settings", settings_args(py, &s.options)?)?;
    state.set_item("options_seed", s.options.ga.seed)?;
    state.set_item("approach", s.approach.name())?;
    Ok((restorer(py, "_restore_solution")?, (state,)))
}

/// Rebuilds a `Solution` from its pickled state (the polygon is validated again).
#[pyfunction]
pub fn _restore_solution(py: Python<'_>, state: &Bound<'_, PyDict>) -> PyResult<PySolution> {
    let vertices: Vec<[f64; 2]> = field::<Vec<(f64, f64)>>(state, "vertices")?
        .into_iter()
        .map(|(x, y)| [x, y])
        .collect();
    let polygon = Polygon::new(&vertices).py(py)?;
    let analysis = state.get_item("analysis")?.ok_or_else(|| {
        PyValueError::new_err("not a pickled fcgrasp object: missing \"analysis\"")
    })?;
    let settings = state.get_item("settings")?.ok_or_else(|| {
        PyValueError::new_err("not a pickled fcgrasp object: missing \"settings\"")
    })?;
    let history: Vec<(f64, f64)> = field(state, "history")?;
    let approach: String = field(state, "approach")?;
    let inner = Solution {
        analysis: analysis_from_state(analysis.cast::<PyDict>()?)?,
        fitness: field(state, "fitness")?,
        history: history.into_iter().map(|(b, m)| [b, m]).collect(),
        generations: field(state, "generations")?,
        evaluations: field(state, "evaluations")?,
        seed: field(state, "seed")?,
        elapsed_s: field(state, "elapsed_s")?,
        options: options_from_args(
            py,
            settings.cast::<PyTuple>()?,
            field(state, "options_seed")?,
        )?,
        approach: Approach::parse(&approach).py(py)?,
    };
    Ok(PySolution { inner, polygon })
}
