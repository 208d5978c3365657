//! `prescribed.ClosedLoop`: controller + reference + plant effects in one call
//! per step, for a user's own MuJoCo loop (the same [`crate::closed_loop`]
//! step that runs inside MuJoCo's step on the fast path).

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::arrays::{contiguous_f64, number, overlap, read_into, read_vec, vec_to_py, with_out};
use super::controller::{signals_dict, PyController};
use super::effects::PyPlantEffects;
use super::errors::{input_error, BuildErr, ConfigError, IntoPy};
use super::external::ExternalController;
use super::trajectory::{trajectory_arg, Triple};
use crate::closed_loop::ClosedLoop;
use crate::control::{AnyController, Controller};
use crate::mujoco::layout::{self, DataView};

/// One simulation's control loop. The controller is copied in (with its
/// current state); the copy's state lives here.
#[pyclass(module = "prescribed._core", name = "ClosedLoop")]
pub struct PyClosedLoop {
    pub(crate) inner: ClosedLoop,
    q: Vec<f64>,
    qd: Vec<f64>,
    binding: Option<Binding>,
    /// The reference calls back into Python (the in-step path refuses it).
    pub(crate) python_reference: bool,
}

/// A `mujoco.MjData` the loop reads and writes in place (see `bind`).
struct Binding {
    /// Keeps the MjData, hence the memory `view` points into, alive.
    _data: Py<PyAny>,
    view: DataView,
}

// SAFETY: the pointers are only dereferenced with the GIL held, by the
// thread that holds `&mut PyClosedLoop`; the MjData they point into is kept
// alive by `_data`.
unsafe impl Send for Binding {}
unsafe impl Sync for Binding {}

/// The `mujoco.MjData` behind `data`, checked: a struct layout compiled in
/// for the running MuJoCo, and every pointer read through those
/// offsets against the array numpy reports for it.
fn bind_data(data: &Bound<'_, PyAny>, n: usize) -> PyResult<DataView> {
    let py = data.py();
    let mujoco = py.import("mujoco")?;
    let is_data = data.is_instance(&mujoco.getattr("MjData")?)?;
    if !is_data {
        return Err(input_error(format!(
            "`data` must be a mujoco.MjData, got {}",
            data.get_type().name()?
        )));
    }
    let running = super::mujoco_version::running_version(py)?;
    let table = layout::table(running).map_err(|e| {
        ConfigError::new_err(format!(
            "ClosedLoop.bind reads mjData at compiled struct offsets: {e}; call \
             ClosedLoop.step with the arrays instead"
        ))
    })?;
    let address = struct_address(data, "MjData")?;
    // SAFETY: `address` is the live mjData of `data`, of the table's release;
    // what is read through it is checked against numpy's views below.
    let view = unsafe { layout::data_view(table, address as *mut u8) };
    for (name, ptr, output) in [
        ("qpos", view.qpos, false),
        ("qvel", view.qvel, false),
        ("ctrl", view.ctrl, true),
        ("qfrc_applied", view.qfrc_applied, true),
    ] {
        let arr = data.getattr(name)?;
        let len = arr.len()?;
        if len != n {
            return Err(input_error(format!(
                "`data.{name}` has {len} entries, the loop has {n} joints"
            )));
        }
        if !same_buffer(&arr, ptr, output) {
            return Err(input_error(format!(
                "`data.{name}` is not where the MuJoCo {} headers put it",
                layout::version_string(running)
            )));
        }
    }
    let t: f64 = data.getattr("time")?.extract()?;
    // SAFETY: as above.
    if unsafe { *view.time }.to_bits() != t.to_bits() {
        return Err(input_error(
            "`data.time` is not where the running MuJoCo's headers put it".into(),
        ));
    }
    Ok(view)
}

/// The address of the `mjData` behind a `mujoco.MjData` (`kind` "MjData"),
/// or of the `mjModel` behind a `mujoco.MjModel` ("MjModel").
///
/// The Python bindings expose no public accessor for it: `_address` is the
/// route MuJoCo's maintainers point to for C/C++ interop
/// (google-deepmind/mujoco#983, #2453), so this is the one place that reads
/// it. Guarded: a missing or non-integer `_address`, or 0, is refused, and
/// the callers check every field read through it against what the bindings
/// report ([`bind_data`]: the arrays numpy gives; `instep_verify_layout`:
/// the model's sizes too), so the address of another live struct (or
/// offsets of another layout) is refused before anything is written. (An
/// address that is no such struct at all could not be detected safely: only
/// MuJoCo's own objects, checked with `isinstance`, are asked for it.)
pub(crate) fn struct_address(obj: &Bound<'_, PyAny>, kind: &str) -> PyResult<usize> {
    let unusable = |why: &str| {
        ConfigError::new_err(format!(
            "cannot bind this mujoco.{kind}: {why} (the in-step path reads MuJoCo's \
             `{kind}._address`; use ClosedLoop.step with the arrays instead)"
        ))
    };
    let attr = obj
        .getattr("_address")
        .map_err(|_| unusable("it has no `_address`"))?;
    let address: usize = attr
        .extract()
        .map_err(|_| unusable("its `_address` is not an address"))?;
    if address == 0 {
        return Err(unusable(&format!(
            "its `_address` is 0, no {} behind it",
            kind.replace("Mj", "mj")
        )));
    }
    Ok(address)
}

/// Whether `arr` is a C-contiguous float64 array starting at `ptr`
/// (and writeable if `output`).
fn same_buffer(arr: &Bound<'_, PyAny>, ptr: *mut f64, output: bool) -> bool {
    matches!(contiguous_f64(arr), Some((p, _, w)) if p == ptr && (w || !output))
}

/// The controller of a loop: a copy of a `prescribed.Controller` (with its
/// current state), or a Python object with `torque(...)` and `reset()`, held
/// by reference, for an arm of `n` joints.
pub(crate) fn any_controller(obj: &Bound<'_, PyAny>, n: usize) -> PyResult<AnyController> {
    if let Ok(c) = obj.cast::<PyController>() {
        return Ok(c.borrow().inner.clone());
    }
    Ok(AnyController::External(Box::new(ExternalController::new(
        obj, n,
    )?)))
}

#[pymethods]
impl PyClosedLoop {
    #[new]
    #[pyo3(signature = (controller, reference, effects, *, dt=None, **kwargs))]
    fn new(
        py: Python<'_>,
        controller: &Bound<'_, PyAny>,
        reference: &Bound<'_, PyAny>,
        effects: PyRef<'_, PyPlantEffects>,
        dt: Option<f64>,
        kwargs: Option<&Bound<'_, pyo3::types::PyDict>>,
    ) -> PyResult<Self> {
        let (trajectory, python_reference) = trajectory_arg(reference)?;
        let c = any_controller(controller, trajectory.dof())?;
        let n = c.dof();
        let config = super::kwargs::merge(
            &crate::closed_loop::LoopConfig::default(),
            kwargs,
            "ClosedLoop",
        )?;
        let inner = ClosedLoop::with_step(c, trajectory, effects.inner.clone(), config, dt)
            .param_err(py)?;
        Ok(PyClosedLoop {
            inner,
            q: vec![0.0; n],
            qd: vec![0.0; n],
            binding: None,
            python_reference,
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
        // Straight into the outputs: ClosedLoop::step writes them only once
        // nothing can fail any more, and q, qd were copied out first.
        with_out("tau_out", tau_out, n, |tau| {
            with_out("applied_out", applied_out, n, |applied| {
                self.inner
                    .step(t, &self.q, &self.qd, tau, applied)
                    .py_err(py)
            })
        })
    }

    /// Binds the loop to `data`, a `mujoco.MjData` of as many joints:
    /// `step_bound()` then reads `data.time`, `data.qpos`, `data.qvel` and
    /// writes `data.ctrl`, `data.qfrc_applied` in place, with no arguments to
    /// convert. The loop keeps `data` alive until `unbind()` or a new `bind`.
    /// Like numpy views of `data`, this is for the thread that steps it:
    /// never call `step_bound` while another thread runs `mj_step` on `data`.
    fn bind(&mut self, data: &Bound<'_, PyAny>) -> PyResult<()> {
        let view = bind_data(data, self.inner.dof())?;
        self.binding = Some(Binding {
            _data: data.clone().unbind(),
            view,
        });
        Ok(())
    }

    /// Forgets the bound MjData.
    fn unbind(&mut self) {
        self.binding = None;
    }

    /// Whether an MjData is bound.
    #[getter]
    fn is_bound(&self) -> bool {
        self.binding.is_some()
    }

    /// `step(data.time, data.qpos, data.qvel, data.ctrl, data.qfrc_applied)`
    /// on the bound MjData, the same numbers bit for bit.
    fn step_bound(&mut self, py: Python<'_>) -> PyResult<()> {
        let Some(b) = &self.binding else {
            return Err(input_error(
                "no MjData is bound: call bind(data) first".into(),
            ));
        };
        let v = b.view;
        let n = self.inner.dof();
        // SAFETY: the MjData is alive (held by the binding) and was checked
        // at bind to have n-long qpos, qvel, ctrl, qfrc_applied at these
        // pointers; the GIL is held and no other Rust reference to them exists.
        let (t, ctrl, applied) = unsafe {
            self.q
                .copy_from_slice(std::slice::from_raw_parts(v.qpos, n));
            self.qd
                .copy_from_slice(std::slice::from_raw_parts(v.qvel, n));
            (
                *v.time,
                std::slice::from_raw_parts_mut(v.ctrl, n),
                std::slice::from_raw_parts_mut(v.qfrc_applied, n),
            )
        };
        self.inner
            .step(t, &self.q, &self.qd, ctrl, applied)
            .py_err(py)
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

    /// The simulation step the loop was built for (`dt=`), or None.
    #[getter]
    fn dt(&self) -> Option<f64> {
        self.inner.step_size()
    }

    /// The noise figures of the q and q' the controller sees, for a
    /// simulation step `dt`: dict of (n,) arrays `sigma_q`, `sigma_qd`
    /// (noise and quantisation; the estimator's figure at the control period).
    fn sensor_figures<'py>(&self, py: Python<'py>, dt: f64) -> PyResult<Bound<'py, PyDict>> {
        let f = self
            .inner
            .config()
            .sensor_figures(self.inner.dof(), dt)
            .param_err(py)?;
        let d = PyDict::new(py);
        d.set_item("sigma_q", vec_to_py(py, &f.sigma_q))?;
        d.set_item("sigma_qd", vec_to_py(py, &f.sigma_qd))?;
        Ok(d)
    }

    /// The sensing/actuation configuration as TOML text.
    fn config_toml(&self) -> String {
        toml::to_string(self.inner.config()).expect("serialises")
    }

    /// The controller's registered name (`itsmc`, `pp_itsmc`, ...), or
    /// `python` for a controller written in Python.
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
