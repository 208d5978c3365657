//! The running MuJoCo release, as the bindings ask it: a leaf that both the
//! in-step bindings ([`super::instep`]) and `ClosedLoop.bind`
//! ([`super::closed_loop`]) use to pick the compiled struct layout.

use pyo3::prelude::*;

/// The running MuJoCo's `mj_version()` (through the `mujoco` module, so a
/// test may stand another release in).
pub(crate) fn running_version(py: Python<'_>) -> PyResult<i32> {
    py.import("mujoco")?
        .getattr("mj_version")?
        .call0()?
        .extract()
}
