//! PyO3 bindings: the `prescribed._core` extension module (feature `python`).
//!
//! Layout after pydantic-core / tiktoken: one file per exposed type, one
//! place ([`errors`]) where the crate's [`crate::Error`] becomes a Python
//! exception, one place ([`arrays`]) where numpy arrays are read and written.

mod arm;
mod arrays;
mod closed_loop;
mod config;
mod controller;
mod diagnostics;
mod effects;
mod errors;
mod external;
mod instep;
mod kwargs;
mod mujoco_version;
mod robust;
mod toml_keys;
mod trajectory;

use pyo3::prelude::*;

/// The compiled core of `prescribed`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ENVELOPE_TABLE", crate::config::ENVELOPE_TABLE)?;
    m.add(
        "WIDEN_RETURNED",
        crate::control::pp_itsmc_robust::WIDEN_RETURNED,
    )?;
    errors::register(m)?;
    m.add_class::<arm::Arm>()?;
    m.add_class::<controller::PyController>()?;
    m.add_class::<controller::PyItsmc>()?;
    m.add_class::<controller::PyPpItsmc>()?;
    m.add_class::<controller::PyPpItsmcRobust>()?;
    m.add_class::<trajectory::PyIkTrajectory>()?;
    m.add_class::<trajectory::PyReference>()?;
    m.add_class::<effects::PyPlantEffects>()?;
    m.add_class::<config::PyExperimentConfig>()?;
    m.add_class::<closed_loop::PyClosedLoop>()?;
    m.add_function(wrap_pyfunction!(controller::controller_names, m)?)?;
    m.add_function(wrap_pyfunction!(controller::controller_summaries, m)?)?;
    m.add_function(wrap_pyfunction!(controller::controller_state_names, m)?)?;
    m.add_function(wrap_pyfunction!(controller::controller_declared, m)?)?;
    instep::register(m)?;
    toml_keys::register(m)?;
    Ok(())
}
