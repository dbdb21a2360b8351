//! PyO3 bindings of the fcgrasp core: conversions and error mapping only.
//!
//! Every entry point follows the same pattern: copy the numpy input into owned Rust
//! data, run the core with the GIL released (`Python::detach`), convert back.

mod antipodal;
mod approach;
mod closure;
mod equilibrium;
mod error;
mod geometry;
mod imaging;
mod interrupt;
mod nguyen;
mod quality;
mod record;
mod regions;
mod rings;
mod snap;
mod synth;

use fcgrasp::record::Record;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use record::RecordClass;

/// The columns of one of the core's records, as `(name, kind, optional, null_means,
/// doc, missing_as_rows)` tuples: what every Python list of fields (the result records, the batch
/// columns, the settings keywords and CLI flags) is derived from.
#[pyfunction]
fn record_fields<'py>(py: Python<'py>, record: &str) -> PyResult<Bound<'py, PyTuple>> {
    let fields = match record {
        "GraspAnalysis" => quality::PyGraspAnalysis::fields().to_vec(),
        "Solution" => synth::PySolution::fields().to_vec(),
        "SolveSettings" => synth::PySolveSettings::fields().to_vec(),
        "QualitySettings" => fcgrasp::QualitySettings::fields(),
        "ThreeForceEquilibrium" => equilibrium::PyThreeForceEquilibrium::fields().to_vec(),
        "NguyenGrasp" => nguyen::PyNguyenGrasp::fields().to_vec(),
        "Alternative" => synth::PyAlternative::fields().to_vec(),
        "ContactRegions" => regions::PyContactRegions::fields().to_vec(),
        "RobustQuality" => regions::PyRobustQuality::fields().to_vec(),
        "AntipodalRegion" => antipodal::PyAntipodalRegion::fields().to_vec(),
        "AntipodalSettings" => antipodal::PyAntipodalGrasps::fields().to_vec(),
        other => {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "no record {other:?}; expected \"GraspAnalysis\", \"Solution\", \"SolveSettings\", \"QualitySettings\", \"ThreeForceEquilibrium\", \"NguyenGrasp\", \"Alternative\", \"ContactRegions\", \"RobustQuality\", \"AntipodalRegion\" or \"AntipodalSettings\""
            )))
        }
    };
    record::field_table(py, &fields)
}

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
    m.add_function(wrap_pyfunction!(quality::_restore_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(synth::_restore_solution, m)?)?;
    m.add_function(wrap_pyfunction!(synth::_restore_settings, m)?)?;
    m.add_function(wrap_pyfunction!(nguyen::_restore_nguyen, m)?)?;
    m.add_function(wrap_pyfunction!(record_fields, m)?)?;
    m.add_function(wrap_pyfunction!(imaging::decode_image, m)?)?;
    m.add_function(wrap_pyfunction!(imaging::outline, m)?)?;
    m.add_function(wrap_pyfunction!(imaging::outlines, m)?)?;
    m.add_class::<nguyen::PyNguyenGrasp>()?;
    m.add_class::<equilibrium::PyThreeForceEquilibrium>()?;
    m.add_function(wrap_pyfunction!(nguyen::nguyen_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(nguyen::nguyen_grasps, m)?)?;
    m.add_function(wrap_pyfunction!(equilibrium::three_force_equilibrium, m)?)?;
    m.add_function(wrap_pyfunction!(approach::approachable, m)?)?;
    m.add_function(wrap_pyfunction!(snap::project_points, m)?)?;
    m.add_function(wrap_pyfunction!(snap::snap_contacts, m)?)?;
    m.add(
        "DEFAULT_SNAP_FRACTION",
        fcgrasp::grasp::DEFAULT_SNAP_FRACTION,
    )?;
    m.add("CORNER_OFFSET", fcgrasp::grasp::CORNER_OFFSET)?;
    m.add_class::<regions::PyContactRegions>()?;
    m.add_function(wrap_pyfunction!(regions::contact_regions, m)?)?;
    m.add_function(wrap_pyfunction!(regions::contact_regions_batch, m)?)?;
    m.add_function(wrap_pyfunction!(regions::_restore_regions, m)?)?;
    m.add_class::<regions::PyRobustQuality>()?;
    m.add_function(wrap_pyfunction!(regions::robust_quality, m)?)?;
    m.add_function(wrap_pyfunction!(regions::_restore_robust, m)?)?;
    m.add_function(wrap_pyfunction!(regions::resistance, m)?)?;
    m.add_class::<antipodal::PyAntipodalGrasps>()?;
    m.add_class::<antipodal::PyAntipodalRegion>()?;
    m.add_function(wrap_pyfunction!(antipodal::antipodal_grasps, m)?)?;
    m.add_function(wrap_pyfunction!(antipodal::_restore_antipodal, m)?)?;
    m.add_function(wrap_pyfunction!(antipodal::_restore_antipodal_region, m)?)?;
    m.add_function(wrap_pyfunction!(closure::_is_force_closure_direct, m)?)?;
    m.add_function(wrap_pyfunction!(closure::_is_equilibrium_direct, m)?)?;
    m.add_function(wrap_pyfunction!(closure::_epsilon_direct, m)?)?;

    m.add_function(wrap_pyfunction!(rings::polygon_with_holes, m)?)?;
    m.add_function(wrap_pyfunction!(rings::polygon_holes, m)?)?;
    m.add_function(wrap_pyfunction!(rings::edge_rings, m)?)?;
    m.add_function(wrap_pyfunction!(rings::reachable_from_above, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    let py = m.py();
    record::install::<quality::PyGraspAnalysis>(py, 0)?;
    // A solution's grasp columns are the analysis's (`Solution.analysis`); its own follow.
    let own = fcgrasp::PolygonFrame::fields().len() + fcgrasp::Analysis::fields().len();
    record::install::<synth::PySolution>(py, own)?;
    record::install::<synth::PySolveSettings>(py, 0)?;
    record::install::<equilibrium::PyThreeForceEquilibrium>(py, 0)?;
    record::install::<nguyen::PyNguyenGrasp>(py, 0)?;
    m.add_class::<synth::PyAlternative>()?;
    m.add_function(wrap_pyfunction!(synth::_restore_alternative, m)?)?;
    synth::install_alternative(py)?;
    record::install::<regions::PyContactRegions>(py, 0)?;
    record::install::<regions::PyRobustQuality>(py, 0)?;
    record::install::<antipodal::PyAntipodalRegion>(py, 0)?;
    record::install::<antipodal::PyAntipodalGrasps>(py, 0)?;
    // The numpy crate reads numpy's version (Python code) the first time it touches
    // an array, and panics if that fails (a Ctrl-C there). Doing it now keeps such a
    // panic out of a process's first call; during the import it becomes an ImportError.
    py.import("numpy")?;
    let warm_up = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        numpy::PyArray1::<f64>::zeros(py, 0, false);
    }));
    if warm_up.is_err() {
        return Err(pyo3::exceptions::PyImportError::new_err(
            "fcgrasp: numpy's C API could not be initialised (interrupted?); import fcgrasp again",
        ));
    }
    Ok(())
}
