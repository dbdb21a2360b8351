//! PyO3 bindings of the fcgrasp core: conversions and error mapping only.
//!
//! Every entry point follows the same pattern: copy the numpy input into owned Rust
//! data, run the core with the GIL released (`Python::detach`), convert back.

mod approach;
mod closure;
mod equilibrium;
mod error;
mod geometry;
mod imaging;
mod interrupt;
mod nguyen;
mod pickle;
mod quality;
mod synth;

use pyo3::prelude::*;

/// The compiled core of fcgrasp (use the `fcgrasp` package, not this module).
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<geometry::PyPolygon>()?;
    m.add_class::<quality::PyGraspAnalysis>()?;
    m.add_function(wrap_pyfunction!(geometry::contacts_at, m)?)?;
    m.add_function(wrap_pyfunction!(closure::wrenches, m)?)?;
    m.add_function(wrap_pyfunction!(closure::is_force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(closure::is_equilibrium, m)?)?;
    m.add_function(wrap_pyfunction!(closure::epsilon, m)?)?;
    m.add_function(wrap_pyfunction!(quality::required_friction, m)?)?;
    m.add_function(wrap_pyfunction!(quality::analyze, m)?)?;
    m.add_class::<synth::PySolution>()?;
    m.add_class::<synth::PySolveSettings>()?;
    m.add_function(wrap_pyfunction!(synth::solve, m)?)?;
    m.add_function(wrap_pyfunction!(synth::solve_many, m)?)?;
    m.add_function(wrap_pyfunction!(synth::derive_seed, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_restore_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_restore_solution, m)?)?;
    m.add_function(wrap_pyfunction!(imaging::decode_image, m)?)?;
    m.add_function(wrap_pyfunction!(imaging::outline, m)?)?;
    m.add_class::<nguyen::PyNguyenGrasp>()?;
    m.add_class::<equilibrium::PyThreeForceEquilibrium>()?;
    m.add_function(wrap_pyfunction!(nguyen::nguyen_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(nguyen::nguyen_grasps, m)?)?;
    m.add_function(wrap_pyfunction!(equilibrium::three_force_equilibrium, m)?)?;
    m.add_function(wrap_pyfunction!(approach::approachable, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
