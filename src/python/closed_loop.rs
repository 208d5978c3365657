//! `prescribed.ClosedLoop`: controller + reference + plant effects in one call
//! per step, for a user's own MuJoCo loop (the same [`crate::closed_loop`]
//! step that runs inside MuJoCo's step on the fast path).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::arrays::{number, overlap, read_into, read_vec, vec_to_py, with_out};
use super::controller::{signals_dict, PyItsmc, PyPpItsmc};
use super::effects::PyPlantEffects;
use super::errors::{input_error, BuildErr, IntoPy};
use super::trajectory::{PyIkTrajectory, Triple};
use crate::closed_loop::ClosedLoop;
use crate::control::{AnyController, Controller};

/// One simulation's control loop. The controller is copied in (with its
/// current state); the copy's state lives here.
#[pyclass(module = "prescribed._core", name = "ClosedLoop")]
pub struct PyClosedLoop {
    pub(crate) inner: ClosedLoop,
    q: Vec<f64>,
    qd: Vec<f64>,
    tau: Vec<f64>,
    applied: Vec<f64>,
}

pub(crate) fn any_controller(obj: &Bound<'_, PyAny>) -> PyResult<AnyController> {
    if let Ok(c) = obj.cast::<PyPpItsmc>() {
        return Ok(c.borrow().inner.clone().into());
    }
    if let Ok(c) = obj.cast::<PyItsmc>() {
        return Ok(c.borrow().inner.clone().into());
    }
    Err(input_error(format!(
        "controller must be prescribed.Itsmc or prescribed.PpItsmc, got {}",
        obj.get_type().name()?
    )))
}

#[pymethods]
impl PyClosedLoop {
    #[new]
    #[pyo3(signature = (controller, reference, effects, **kwargs))]
    fn new(
        py: Python<'_>,
        controller: &Bound<'_, PyAny>,
        reference: PyRef<'_, PyIkTrajectory>,
        effects: PyRef<'_, PyPlantEffects>,
        kwargs: Option<&Bound<'_, pyo3::types::PyDict>>,
    ) -> PyResult<Self> {
        let c = any_controller(controller)?;
        let n = c.dof();
        let config = super::kwargs::merge(
            &crate::closed_loop::LoopConfig::default(),
            kwargs,
            "ClosedLoop",
        )?;
        let inner = ClosedLoop::with_config(
            c,
            reference.joint_trajectory(),
            effects.inner.clone(),
            config,
        )
        .param_err(py)?;
        Ok(PyClosedLoop {
            inner,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            tau: vec![0.0; n],
            applied: vec![0.0; n],
        })
    }

    /// One step at time `t`: torque into `tau_out` (e.g. `d.ctrl`), applied
    /// force -(f_r + tau_d) into `applied_out` (e.g. `d.qfrc_applied`).
    /// On error neither output is written.
    fn step(
        &mut self,
        py: Python<'_>,
        t: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
        tau_out: &Bound<'_, PyAny>,
        applied_out: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let t = number("t", t)?;
        if overlap(tau_out, applied_out) {
            return Err(input_error(
                "`tau_out` and `applied_out` share memory: they must be two separate arrays".into(),
            ));
        }
        read_into("q", q, &mut self.q)?;
        read_into("qd", qd, &mut self.qd)?;
        let n = self.inner.dof();
        with_out("tau_out", tau_out, n, |tau| {
            with_out("applied_out", applied_out, n, |applied| {
                self.inner
                    .step(t, &self.q, &self.qd, &mut self.tau, &mut self.applied)
                    .py_err(py)?;
                tau.copy_from_slice(&self.tau);
                applied.copy_from_slice(&self.applied);
                Ok(())
            })
        })
    }

    /// The reference of the latest step: (q_d, q_d', q_d'').
    fn reference<'py>(&self, py: Python<'py>) -> Triple<'py> {
        let (a, b, c) = self.inner.reference();
        (vec_to_py(py, a), vec_to_py(py, b), vec_to_py(py, c))
    }

    /// The latest controller signals.
    fn signals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        signals_dict(py, self.inner.controller())
    }

    /// Flat signal names.
    #[getter]
    fn signal_names(&self) -> Vec<String> {
        self.inner.controller().signal_names()
    }

    /// The latest signals as a flat array, in `signal_names` order.
    fn signals_flat<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let c = self.inner.controller();
        let mut v = vec![0.0; c.signal_names().len()];
        c.signals_into(&mut v);
        vec_to_py(py, &v)
    }

    /// The loop's flat state: the controller's, then step index, delay
    /// history and held torque.
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_to_py(py, &self.inner.state())
    }

    /// Restores a state returned by `state()`.
    fn set_state(&mut self, py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = read_vec("state", state)?;
        self.inner.set_state(&v).py_err(py)
    }

    /// Back to the initial state (controller reset, no history).
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// Measurement delay in steps.
    #[getter]
    fn delay_steps(&self) -> usize {
        self.inner.config().delay_steps
    }

    /// The sensing/actuation configuration as TOML text.
    fn config_toml(&self) -> String {
        toml::to_string(self.inner.config()).expect("serialises")
    }

    /// `itsmc` or `pp_itsmc`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.controller().kind()
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }
}
