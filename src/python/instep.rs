//! Bindings of the in-step controller ([`crate::mujoco`]): install the
//! configured closed loops, the callback's address for
//! `mujoco.set_mjcb_control`, userdata rows, and finished online metrics.
//! `prescribed.instep` (Python) wraps these in a scoped context manager.

use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use super::arrays::{contiguous_f64, rows_to_py, vec_to_py};
use super::closed_loop::PyClosedLoop;
use super::controller::PyController;
use super::errors::{input_error, ConfigError};
use super::mujoco_version::running_version;
use crate::control::Controller;
use crate::mujoco::callback::{self, Registry, Slot};
use crate::mujoco::layout;
use crate::mujoco::online::{self, MetricSettings};
use crate::mujoco::userdata::{slot, Layout, MAGIC};

/// Raises ConfigError unless a struct layout for the running MuJoCo
/// (`mj_version()`) is compiled in.
#[pyfunction]
pub fn instep_check_version(running: i32) -> PyResult<()> {
    layout::table(running)
        .map(|_| ())
        .map_err(ConfigError::new_err)
}

/// `mujoco.mjtIntegrator.mjINT_RK4` as an int (a pybind11 enum, no int subclass).
fn rk4_of(mujoco: &Bound<'_, PyModule>) -> PyResult<i32> {
    mujoco
        .getattr("mjtIntegrator")?
        .getattr("mjINT_RK4")?
        .call_method0("__int__")?
        .extract()
}

/// The `mujoco` module, refusing (with `message`) anything but a
/// `mujoco.MjModel` and a `mujoco.MjData`.
fn check_model_data<'py>(
    model: &Bound<'py, PyAny>,
    data: &Bound<'py, PyAny>,
    message: &str,
) -> PyResult<Bound<'py, PyModule>> {
    let mujoco = model.py().import("mujoco")?;
    if !model.is_instance(&mujoco.getattr("MjModel")?)?
        || !data.is_instance(&mujoco.getattr("MjData")?)?
    {
        return Err(input_error(message.into()));
    }
    Ok(mujoco)
}

/// Checks the running release's table against `model` and `data` (a
/// `mujoco.MjModel` and an `MjData` of it): every field read through the
/// offsets must equal what the bindings report (model sizes, integrator and
/// timestep; `data.time`; the qpos, qvel, ctrl, qfrc_applied and userdata
/// buffers numpy views). Raises ConfigError saying what differs.
#[pyfunction]
pub fn instep_verify_layout(model: &Bound<'_, PyAny>, data: &Bound<'_, PyAny>) -> PyResult<()> {
    let py = model.py();
    let mujoco = check_model_data(
        model,
        data,
        "instep_verify_layout takes a mujoco.MjModel and an MjData",
    )?;
    let running = running_version(py)?;
    let table = layout::table(running).map_err(ConfigError::new_err)?;
    let release = layout::version_string(running);
    let wrong = |what: &str| {
        ConfigError::new_err(format!(
            "the compiled struct layout of MuJoCo {release} does not match the running              library: {what}; the controller cannot run inside MuJoCo's step"
        ))
    };
    let m_addr = super::closed_loop::struct_address(model, "MjModel")?;
    let d_addr = super::closed_loop::struct_address(data, "MjData")?;
    // SAFETY: live mjModel/mjData of the running release (isinstance above);
    // only fields inside the structs are read, and they are compared below
    // before anything is written through them.
    let (mv, dv) = unsafe {
        (
            layout::model_view(table, m_addr as *const u8),
            layout::data_view(table, d_addr as *mut u8),
        )
    };
    let opt = model.getattr("opt")?;
    let want = layout::ModelView {
        nq: model.getattr("nq")?.extract()?,
        nv: model.getattr("nv")?.extract()?,
        nu: model.getattr("nu")?.extract()?,
        nuserdata: model.getattr("nuserdata")?.extract()?,
        integrator: opt.getattr("integrator")?.extract()?,
        timestep: opt.getattr("timestep")?.extract()?,
    };
    if mv != want {
        return Err(wrong(&format!(
            "mjModel read through it {mv:?}, the bindings say {want:?}"
        )));
    }
    let rk4 = rk4_of(&mujoco)?;
    if rk4 != table.int_rk4 {
        return Err(wrong(&format!(
            "mjINT_RK4 is {rk4}, the headers say {}",
            table.int_rk4
        )));
    }
    let t: f64 = data.getattr("time")?.extract()?;
    // SAFETY: as above.
    if unsafe { *dv.time }.to_bits() != t.to_bits() {
        return Err(wrong("mjData.time is elsewhere"));
    }
    for (name, ptr) in [
        ("qpos", dv.qpos),
        ("qvel", dv.qvel),
        ("ctrl", dv.ctrl),
        ("qfrc_applied", dv.qfrc_applied),
        ("userdata", dv.userdata),
    ] {
        let arr = data.getattr(name)?;
        if !matches!(contiguous_f64(&arr), Some((p, _, _)) if p == ptr) {
            return Err(wrong(&format!("mjData.{name} is elsewhere")));
        }
    }
    Ok(())
}

/// The in-step controller's work for one `mujoco.MjData`, called from
/// Python before each `mj_step` (no callback installed): the fallback on a
/// MuJoCo release whose struct layout is not compiled in. The buffers come
/// from numpy's views of `data`, never from struct offsets; the configured
/// registry, userdata and counters are those of the callback, so the
/// results are the same bit for bit.
#[pyclass(module = "prescribed._core", name = "InStepDriver")]
pub struct PyInStepDriver {
    model: Py<PyAny>,
    data: Py<PyAny>,
    io: callback::StepIo,
}

// SAFETY: the pointers are only dereferenced with the GIL held, in
// `control`; the MjData they point into is kept alive by `data`.
unsafe impl Send for PyInStepDriver {}
unsafe impl Sync for PyInStepDriver {}

#[pymethods]
impl PyInStepDriver {
    #[new]
    fn new(model: &Bound<'_, PyAny>, data: &Bound<'_, PyAny>) -> PyResult<Self> {
        let mujoco = check_model_data(
            model,
            data,
            "InStepDriver takes a mujoco.MjModel and an MjData of it",
        )?;
        let size = |name: &str| -> PyResult<i64> { model.getattr(name)?.extract() };
        let (nq, nv, nu, nuserdata) = (size("nq")?, size("nv")?, size("nu")?, size("nuserdata")?);
        let buffer = |name: &str, len: i64, output: bool| -> PyResult<*mut f64> {
            let arr = data.getattr(name)?;
            match contiguous_f64(&arr) {
                Some((p, l, w)) if l as i64 == len && (w || !output) => Ok(p),
                _ => Err(input_error(format!(
                    "`data.{name}` is not a C-contiguous{} float64 array of {len} entries:                      `data` must be an MjData of `model`",
                    if output { ", writeable" } else { "" }
                ))),
            }
        };
        let io = callback::StepIo {
            nq,
            nv,
            nu,
            nuserdata,
            integrator: model.getattr("opt")?.getattr("integrator")?.extract()?,
            rk4: rk4_of(&mujoco)?,
            time: 0.0,
            qpos: buffer("qpos", nq, false)?,
            qvel: buffer("qvel", nv, false)?,
            ctrl: buffer("ctrl", nu, true)?,
            qfrc_applied: buffer("qfrc_applied", nv, true)?,
            userdata: buffer("userdata", nuserdata, true)?,
        };
        Ok(PyInStepDriver {
            model: model.clone().unbind(),
            data: data.clone().unbind(),
            io,
        })
    }

    /// One control call on the data's current state (what the callback does
    /// inside `mj_step`); then call `mujoco.mj_step(model, data)`.
    fn control(&self, py: Python<'_>) -> PyResult<()> {
        let time: f64 = self.data.bind(py).getattr("time")?.extract()?;
        // SAFETY: the buffers were checked at construction to be the data's
        // arrays of these lengths; `data` is alive (held) and the GIL is held.
        unsafe { callback::step_arrays(callback::StepIo { time, ..self.io }) };
        Ok(())
    }

    /// The model and data driven.
    #[getter]
    fn model(&self, py: Python<'_>) -> Py<PyAny> {
        self.model.clone_ref(py)
    }

    /// The data driven.
    #[getter]
    fn data(&self, py: Python<'_>) -> Py<PyAny> {
        self.data.clone_ref(py)
    }
}

/// Address of the C callback, for a ctypes function pointer.
#[pyfunction]
pub fn instep_callback_address() -> usize {
    callback::control_callback as *const () as usize
}

/// The userdata layout for `n` joints: dict with total, magic and blocks.
#[pyfunction]
#[pyo3(signature = (n, max_delay = 0))]
pub fn instep_layout(py: Python<'_>, n: usize, max_delay: usize) -> PyResult<Bound<'_, PyDict>> {
    let lay = Layout::new(n, max_delay);
    let d = PyDict::new(py);
    d.set_item("total", lay.total)?;
    d.set_item("magic", MAGIC)?;
    let blocks = PyDict::new(py);
    for (name, off, len) in lay.blocks() {
        blocks.set_item(name, (off, len))?;
    }
    d.set_item("blocks", blocks)?;
    let header = PyDict::new(py);
    for (name, k) in [
        ("magic", slot::MAGIC),
        ("slot", slot::SLOT),
        ("status", slot::STATUS),
        ("exit_t", slot::EXIT_T),
        ("exit_joint", slot::EXIT_JOINT),
        ("exit_e", slot::EXIT_E),
        ("exit_psi", slot::EXIT_PSI),
        ("exit_v", slot::EXIT_V),
        ("t_last", slot::T_LAST),
        ("calls", slot::CALLS),
    ] {
        header.set_item(name, k)?;
    }
    d.set_item("header", header)?;
    Ok(d)
}

/// Installs `loops` (one slot each). `envelopes` gives, per slot or once for
/// all, the PP-ITSMC whose psi and band the metrics use. `signals`: write
/// the controller's signals into userdata at every step (for logs).
/// `native`: for the callback (raises ConfigError when the running MuJoCo's
/// struct layout is not compiled in); otherwise for `InStepDriver` only.
/// Raises if one is installed already.
#[pyfunction]
#[pyo3(signature = (loops, envelopes, transient, signals = true, native = true))]
pub fn instep_install(
    loops: &Bound<'_, PyList>,
    envelopes: &Bound<'_, PyList>,
    transient: f64,
    signals: bool,
    native: bool,
) -> PyResult<u64> {
    // The callback reads the structs at the running release's offsets; the
    // Python-driven fallback (InStepDriver) needs none.
    let table = if native {
        Some(layout::table(running_version(loops.py())?).map_err(ConfigError::new_err)?)
    } else {
        None
    };
    if !(transient.is_finite() && transient >= 0.0) {
        return Err(input_error(format!(
            "transient must be finite and >= 0, got {transient}"
        )));
    }
    if envelopes.len() != 1 && envelopes.len() != loops.len() {
        return Err(input_error(format!(
            "envelopes must have 1 or {} entries, got {}",
            loops.len(),
            envelopes.len()
        )));
    }
    let mut slots = Vec::with_capacity(loops.len());
    let mut n = None;
    let mut deltas = None;
    for (k, item) in loops.iter().enumerate() {
        let cl = item
            .cast::<PyClosedLoop>()
            .map_err(|_| input_error(format!("loops[{k}] is not a prescribed.ClosedLoop")))?;
        if cl.borrow().python_reference {
            return Err(input_error(format!(
                "loops[{k}] follows a Python callable reference: it runs only in the \
                 Python-driven loop (ClosedLoop.step), not inside MuJoCo's step"
            )));
        }
        let cl = cl.borrow().inner.clone();
        if !cl.controller().is_native() {
            return Err(input_error(format!(
                "loops[{k}] runs a controller written in Python: the in-step fast path runs \
                 inside MuJoCo's step without the interpreter and needs a Rust controller \
                 (prescribed.Controller); run it in the Python-driven loop \
                 (prescribed.episode.run_episode, or loop=\"python\")"
            )));
        }
        let env_obj = envelopes.get_item(if envelopes.len() == 1 { 0 } else { k })?;
        let env = env_obj
            .cast::<PyController>()
            .map_err(|_| input_error(format!("envelopes[{k}] is not a prescribed.PpItsmc")))?;
        let env = env.borrow();
        let crate::control::AnyController::PpItsmc(env) = &env.inner else {
            return Err(input_error(format!(
                "envelopes[{k}] is not a prescribed.PpItsmc"
            )));
        };
        let dof = cl.dof();
        let lay = Layout::new(dof, cl.config().delay_steps);
        if cl.state_len() > lay.state_len {
            return Err(input_error(format!(
                "loops[{k}]: its state of {} values does not fit the userdata layout's {}",
                cl.state_len(),
                lay.state_len
            )));
        }
        if *n.get_or_insert(dof) != dof || env.dof() != dof {
            return Err(input_error(
                "every loop and envelope must have the same number of joints".into(),
            ));
        }
        let tr = env.transform();
        let d = (tr.delta_l(), tr.delta_u());
        if *deltas.get_or_insert(d) != d {
            return Err(input_error(
                "every envelope must share delta_l and delta_u".into(),
            ));
        }
        let psi: Vec<_> = (0..dof).map(|i| *env.performance(i)).collect();
        let band = psi.iter().map(|p| p.psi_inf()).collect();
        slots.push(Slot {
            closed_loop: cl,
            psi,
            band,
        });
    }
    let n = n.ok_or_else(|| input_error("no loops given".into()))?;
    let (delta_l, delta_u) = deltas.unwrap_or((1.0, 1.0));
    let max_delay = slots
        .iter()
        .map(|s| s.closed_loop.config().delay_steps)
        .max()
        .unwrap_or(0);
    let registry = Registry {
        n,
        layout: Layout::new(n, max_delay),
        slots,
        signals,
        settings: MetricSettings {
            transient,
            delta_l,
            delta_u,
        },
        table,
    };
    callback::install(registry).map_err(ConfigError::new_err)
}

/// Withdraws the configuration; False if none was installed.
#[pyfunction]
pub fn instep_uninstall() -> bool {
    callback::uninstall()
}

/// Whether a configuration is installed.
#[pyfunction]
pub fn instep_installed() -> bool {
    callback::installed().is_some()
}

/// Callback calls refused since the last install (foreign models, bad userdata, RK4).
#[pyfunction]
pub fn instep_refused_calls() -> u64 {
    callback::refused_calls()
}

/// Callback calls on uninitialised userdata since the last install.
#[pyfunction]
pub fn instep_uninitialised_calls() -> u64 {
    callback::uninitialised_calls()
}

/// Initial userdata rows, (len(slots), total), for simulations running these slots.
#[pyfunction]
pub fn instep_initial_userdata<'py>(
    py: Python<'py>,
    slots: Vec<usize>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let reg = callback::installed()
        .ok_or_else(|| ConfigError::new_err("the in-step controller is not installed"))?;
    let total = reg.layout.total;
    let mut data = Vec::with_capacity(slots.len() * total);
    for &k in &slots {
        data.extend(callback::initial_userdata(&reg, k).map_err(input_error)?);
    }
    rows_to_py(py, data, slots.len(), total)
}

/// Finished online metrics of the metrics blocks of userdata rows
/// (nsim, >= metrics length) for `n` joints: dict of (nsim, n) arrays plus
/// `samples` (nsim,).
#[pyfunction]
pub fn instep_metrics<'py>(
    py: Python<'py>,
    userdata: &Bound<'py, PyAny>,
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let len = online::len(n);
    let (data, nsim, ncols) = super::arrays::read_rows("userdata", userdata, None)?;
    if ncols < len {
        return Err(input_error(format!(
            "metrics rows have {ncols} columns, {n} joints need {len}"
        )));
    }
    let names = [
        "rmse",
        "rmse_ss",
        "max_abs_error",
        "max_abs_error_ss",
        "iae",
        "settling_time",
        "envelope_margin",
        "chattering_ss",
        "control_energy",
        "peak_torque",
        "widened_envelope_margin",
        "t_outside",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::with_capacity(nsim * n); names.len()];
    let mut samples = Vec::with_capacity(nsim);
    let mut acc = vec![0.0; online::len(n)];
    for row in data.chunks_exact(ncols.max(1)).take(nsim) {
        for (j, x) in acc.iter_mut().enumerate() {
            *x = row[j];
        }
        let f = online::finish(&acc, n);
        samples.push(f.samples as f64);
        for (c, v) in cols.iter_mut().zip([
            &f.rmse,
            &f.rmse_ss,
            &f.max_abs_error,
            &f.max_abs_error_ss,
            &f.iae,
            &f.settling_time,
            &f.envelope_margin,
            &f.chattering_ss,
            &f.control_energy,
            &f.peak_torque,
            &f.widened.margin,
            &f.widened.t_outside,
        ]) {
            c.extend_from_slice(v);
        }
    }
    let d = PyDict::new(py);
    for (name, c) in names.iter().zip(cols) {
        d.set_item(*name, rows_to_py(py, c, nsim, n)?)?;
    }
    d.set_item("samples", vec_to_py(py, &samples))?;
    Ok(d)
}

/// The signal names of a loop kind's userdata signal block (PP-ITSMC order).
#[pyfunction]
pub fn instep_signal_names(cl: PyRef<'_, PyClosedLoop>) -> Vec<String> {
    cl.inner.controller().signal_names()
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add(
        "MUJOCO_LAYOUTS",
        pyo3::types::PyTuple::new(m.py(), layout::versions())?,
    )?;
    m.add_class::<PyInStepDriver>()?;
    m.add_function(wrap_pyfunction!(instep_check_version, m)?)?;
    m.add_function(wrap_pyfunction!(instep_verify_layout, m)?)?;
    m.add_function(wrap_pyfunction!(instep_callback_address, m)?)?;
    m.add_function(wrap_pyfunction!(instep_layout, m)?)?;
    m.add_function(wrap_pyfunction!(instep_install, m)?)?;
    m.add_function(wrap_pyfunction!(instep_uninstall, m)?)?;
    m.add_function(wrap_pyfunction!(instep_installed, m)?)?;
    m.add_function(wrap_pyfunction!(instep_refused_calls, m)?)?;
    m.add_function(wrap_pyfunction!(instep_uninitialised_calls, m)?)?;
    m.add_function(wrap_pyfunction!(instep_initial_userdata, m)?)?;
    m.add_function(wrap_pyfunction!(instep_metrics, m)?)?;
    m.add_function(wrap_pyfunction!(instep_signal_names, m)?)?;
    Ok(())
}
