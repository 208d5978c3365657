//! `prescribed.PpItsmcRobust`: the registered `pp_itsmc_robust` controller
//! as a subclass of `Controller`, with its dead band and widening report
//! (`docs/pp_itsmc_robust.md`).

use std::path::PathBuf;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::PyClassInitializer;

use super::arm::Arm;
use super::arrays::vec_to_py;
use super::controller::{subclass_constructors, PyController, PyPpItsmcRobust};
use super::errors::input_error;
use crate::control::{AnyController, PpItsmcRobust};

/// The robust PP-ITSMC inside a `Controller`.
pub(crate) fn robust(c: &PyController) -> PyResult<&PpItsmcRobust> {
    match &c.inner {
        AnyController::PpItsmcRobust(r) => Ok(r),
        other => Err(input_error(format!(
            "this method needs a pp_itsmc_robust controller, got `{}`",
            other.kind()
        ))),
    }
}

subclass_constructors!(
    PyPpItsmcRobust,
    "pp_itsmc_robust",
    "PpItsmcRobust",
    " Robust PP-ITSMC on the nominal `arm`; keywords: PpItsmc's, and `leakage, phi_cap, cap_delay, dead_band_z, sensor_sigma_q, sensor_sigma_qd, anti_windup, torque_limit, zero_initial_surface, surface_offset_decay, widen_recovery, compensator_delay`.",
    " From the `[pp_itsmc_robust]` table of a TOML file (or its top-level keys)."
);

#[pymethods]
impl PyPpItsmcRobust {
    /// The dead band delta_s of each joint (fix 2), (n,).
    #[getter]
    fn dead_band<'py>(
        slf: PyRef<'py, Self>,
        py: Python<'py>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(vec_to_py(py, robust(slf.as_super())?.dead_band()))
    }

    /// phi's lower bound per joint (fix 1c): phi0, raised to the floor of
    /// `plant_gain_min`, (n,).
    #[getter]
    fn phi_low<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(vec_to_py(py, robust(slf.as_super())?.phi_low()))
    }

    /// The widening so far, per joint: a list of dicts with `peak`,
    /// `last_saturated`, `last_widened` (s, or None), `returned` and
    /// `return_bound` (the stated return time, s after `last_saturated`).
    fn widening<'py>(slf: PyRef<'py, Self>, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        robust(slf.as_super())?
            .widening()
            .into_iter()
            .map(|w| {
                let d = PyDict::new(py);
                d.set_item("peak", w.peak)?;
                d.set_item("last_saturated", w.last_saturated)?;
                d.set_item("last_widened", w.last_widened)?;
                d.set_item("returned", w.returned)?;
                d.set_item("return_bound", w.return_bound)?;
                Ok(d)
            })
            .collect()
    }

    fn __repr__(slf: PyRef<'_, Self>) -> String {
        use crate::control::Controller;
        format!("PpItsmcRobust(dof={})", slf.as_super().inner.dof())
    }
}
