//! PyO3 bindings of the fcgrasp core: conversions and error mapping only.
//!
//! Every entry point follows the same pattern: copy the numpy input into owned Rust
//! data, run the core with the GIL released (`Python::detach`), convert back.

mod analysis;
mod classic;
mod error;
mod outline;
mod pickle;
mod polygon;
mod solve;

use pyo3::prelude::*;

/// The compiled core of fcgrasp (use the `fcgrasp` package, not this module).
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<polygon::PyPolygon>()?;
    m.add_class::<analysis::PyGraspAnalysis>()?;
    m.add_function(wrap_pyfunction!(polygon::contacts_at, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::wrenches, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::is_force_closure, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::is_equilibrium, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::epsilon, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::required_friction, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::analyze, m)?)?;
    m.add_class::<solve::PySolution>()?;
    m.add_class::<solve::PySolveSettings>()?;
    m.add_function(wrap_pyfunction!(solve::solve, m)?)?;
    m.add_function(wrap_pyfunction!(solve::solve_many, m)?)?;
    m.add_function(wrap_pyfunction!(solve::derive_seed, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_restore_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(pickle::_restore_solution, m)?)?;
    m.add_function(wrap_pyfunction!(outline::decode_image, m)?)?;
    m.add_function(wrap_pyfunction!(outline::outline, m)?)?;
    m.add_class::<classic::PyNguyenGrasp>()?;
    m.add_class::<classic::PyThreeForceEquilibrium>()?;
    m.add_function(wrap_pyfunction!(classic::nguyen_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(classic::nguyen_grasps, m)?)?;
    m.add_function(wrap_pyfunction!(classic::three_force_equilibrium, m)?)?;
    m.add_function(wrap_pyfunction!(classic::approachable, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
