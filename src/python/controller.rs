//! `prescribed.Controller`: any registered controller, built by name from
//! keywords (the TOML keys of its table) over its defaults, or from a TOML
//! file; `prescribed.Itsmc` and `prescribed.PpItsmc` are its subclasses for
//! the paper's pair (Table I defaults), PP-ITSMC with its extra methods.

use std::path::PathBuf;

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::PyClassInitializer;

use super::arm::Arm;
use super::arrays::{check_finite, number, read_into, read_vec, rows_to_py, vec_to_py, with_out};
use super::errors::{input_error, parameter_error, BuildErr, IntoPy};
use super::kwargs::controller_params;
use crate::control::registry::{self, params_from_toml};
use crate::control::{AnyController, Controller, PpItsmc};

/// Per-call scratch for the six inputs, so a call allocates nothing.
#[derive(Clone, Default)]
pub(crate) struct Inputs {
    /// q, qd, q_ref, qd_ref, qdd_ref, as [`Inputs::read`] names them.
    x: [Vec<f64>; 5],
    tau: Vec<f64>,
}

impl Inputs {
    /// The inputs' names, in the order they are read and errors name them.
    const NAMES: [&'static str; 5] = ["q", "qd", "q_ref", "qd_ref", "qdd_ref"];

    fn new(n: usize) -> Self {
        Inputs {
            x: std::array::from_fn(|_| vec![0.0; n]),
            tau: vec![0.0; n],
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn read(
        &mut self,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
        q_ref: &Bound<'_, PyAny>,
        qd_ref: &Bound<'_, PyAny>,
        qdd_ref: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let given = [q, qd, q_ref, qd_ref, qdd_ref];
        for ((name, obj), buf) in Self::NAMES.into_iter().zip(given).zip(&mut self.x) {
            read_into(name, obj, buf)?;
        }
        Ok(())
    }

    fn step(&mut self, c: &mut dyn Controller, t: f64) -> crate::Result<()> {
        let [q, qd, q_ref, qd_ref, qdd_ref] = &self.x;
        c.torque_into(t, q, qd, q_ref, qd_ref, qdd_ref, &mut self.tau)
    }
}

/// The signals as a dict of arrays, one per block.
pub(crate) fn signals_dict<'py>(
    py: Python<'py>,
    c: &dyn Controller,
) -> PyResult<Bound<'py, PyDict>> {
    let n = c.dof();
    let blocks = c.signal_blocks();
    let mut flat = vec![0.0; blocks.len() * n];
    c.signals_into(&mut flat);
    let d = PyDict::new(py);
    for (k, name) in blocks.iter().enumerate() {
        d.set_item(*name, vec_to_py(py, &flat[k * n..(k + 1) * n]))?;
    }
    Ok(d)
}

/// Controller `name` from a TOML file: its `[name]` table, or the file's
/// top-level keys; a validation error is placed in the file (line, key).
fn from_file(py: Python<'_>, name: &str, path: &PathBuf, arm: &Arm) -> PyResult<AnyController> {
    let source = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| crate::Error::Io {
            path: source.clone(),
            message: e.to_string(),
        })
        .py_err(py)?;
    let params = params_from_toml(name, &text, &source).py_err(py)?;
    let has_table = text
        .parse::<toml::Table>()
        .map(|t| t.contains_key(name))
        .unwrap_or(false);
    let table = if has_table { name } else { "" };
    params
        .build(arm.chain.clone())
        .map_err(|e| {
            let key = crate::error::qualify(table, e.param_name().unwrap_or_default());
            e.in_file(&text, &source, &key)
        })
        .param_err(py)
}

/// The Python object for a controller: the `Itsmc` / `PpItsmc` subclass for
/// the paper's pair, `Controller` otherwise.
pub(crate) fn controller_object(py: Python<'_>, inner: AnyController) -> PyResult<Py<PyAny>> {
    let kind = inner.kind();
    let base = PyController::wrap(inner);
    Ok(match kind {
        "itsmc" => Py::new(py, PyClassInitializer::from(base).add_subclass(PyItsmc))?.into_any(),
        "pp_itsmc" => {
            Py::new(py, PyClassInitializer::from(base).add_subclass(PyPpItsmc))?.into_any()
        }
        "pp_itsmc_robust" => Py::new(
            py,
            PyClassInitializer::from(base).add_subclass(PyPpItsmcRobust),
        )?
        .into_any(),
        _ => Py::new(py, base)?.into_any(),
    })
}

/// A joint-space controller on a nominal arm model: any registered
/// controller, by name (`prescribed.controller_names()`).
#[pyclass(module = "prescribed._core", name = "Controller", subclass)]
#[derive(Clone)]
pub struct PyController {
    pub(crate) inner: AnyController,
    io: Inputs,
}

impl PyController {
    pub(crate) fn wrap(inner: AnyController) -> Self {
        PyController {
            io: Inputs::new(inner.dof()),
            inner,
        }
    }

    pub(crate) fn build(
        py: Python<'_>,
        name: &str,
        arm: &Arm,
        kwargs: Option<&Bound<'_, PyDict>>,
        label: &str,
    ) -> PyResult<Self> {
        let params = controller_params(name, kwargs, label)?;
        let inner = params.build(arm.chain.clone()).param_err(py)?;
        Ok(Self::wrap(inner))
    }

    /// The PP-ITSMC inside, for the methods only PP-ITSMC has.
    pub(crate) fn pp(&self) -> PyResult<&PpItsmc> {
        match &self.inner {
            AnyController::PpItsmc(c) => Ok(c),
            other => Err(input_error(format!(
                "this method needs a pp_itsmc controller, got `{}`",
                other.kind()
            ))),
        }
    }
}

#[pymethods]
impl PyController {
    /// Registered controller `name` on the nominal `arm`; keywords are the
    /// keys of its TOML table and override its defaults.
    #[new]
    #[pyo3(signature = (name, arm, **kwargs))]
    fn new(
        py: Python<'_>,
        name: &str,
        arm: PyRef<'_, Arm>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        Self::build(py, name, &arm, kwargs, name)
    }

    /// Controller `name` from its `[name]` table of a TOML file (or the
    /// file's top-level keys), on `arm` (default: the built-in arm).
    #[staticmethod]
    #[pyo3(signature = (name, path, arm = None))]
    pub(crate) fn from_toml(
        py: Python<'_>,
        name: &str,
        path: PathBuf,
        arm: Option<PyRef<'_, Arm>>,
    ) -> PyResult<Py<PyAny>> {
        let arm = arm.map(|a| a.clone()).unwrap_or_else(Arm::default_arm);
        let inner = from_file(py, name, &path, &arm)?;
        controller_object(py, inner)
    }

    /// One control step: the torque at time `t`, (n,).
    #[allow(clippy::too_many_arguments)]
    fn torque<'py>(
        &mut self,
        py: Python<'py>,
        t: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        q_ref: &Bound<'py, PyAny>,
        qd_ref: &Bound<'py, PyAny>,
        qdd_ref: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let t = number("t", t)?;
        self.io.read(q, qd, q_ref, qd_ref, qdd_ref)?;
        self.io.step(&mut self.inner, t).py_err(py)?;
        Ok(vec_to_py(py, &self.io.tau))
    }

    /// One control step written into `out` (e.g. MuJoCo's `d.ctrl`), no allocation.
    #[allow(clippy::too_many_arguments)]
    fn torque_into(
        &mut self,
        py: Python<'_>,
        t: &Bound<'_, PyAny>,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
        q_ref: &Bound<'_, PyAny>,
        qd_ref: &Bound<'_, PyAny>,
        qdd_ref: &Bound<'_, PyAny>,
        out: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let n = self.inner.dof();
        let t = number("t", t)?;
        self.io.read(q, qd, q_ref, qd_ref, qdd_ref)?;
        with_out("out", out, n, |o| {
            self.io.step(&mut self.inner, t).py_err(py)?;
            o.copy_from_slice(&self.io.tau);
            Ok(())
        })
    }

    /// Back to the initial state.
    fn reset(&mut self) {
        self.inner.reset();
    }

    /// The internal state as a flat array (see the Rust docs for the layout).
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec_to_py(py, &self.inner.state())
    }

    /// Restores a state returned by `state()`.
    fn set_state(&mut self, py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = read_vec("state", state)?;
        self.inner.set_state(&v).py_err(py)
    }

    /// The latest internal signals, a dict of (n,) arrays.
    fn signals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        signals_dict(py, &self.inner)
    }

    /// `(name, unit)` of each value of `state()`, e.g. `("phi_2", "1")`
    /// (`has_prev`, `t_prev`, then each declared field per joint, 1-based).
    fn state_names(&self) -> Vec<(String, &'static str)> {
        self.inner.state_names()
    }

    /// Flat signal names (CSV column names), e.g. `s1`, `pi1_2`.
    #[getter]
    fn signal_names(&self) -> Vec<String> {
        self.inner.signal_names()
    }

    /// The parameters, as a dict of the TOML keys.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = self.params_toml()?;
        py.import("tomllib")?.call_method1("loads", (text,))
    }

    /// The parameters as TOML text.
    fn params_toml(&self) -> PyResult<String> {
        let p = self
            .inner
            .params()
            .ok_or_else(|| parameter_error("this controller has no parameters".into()))?;
        toml::to_string(&p).map_err(|e| parameter_error(e.to_string()))
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// The registered name: `itsmc`, `pp_itsmc`, ...
    #[getter]
    fn kind(&self) -> &'static str {
        self.inner.kind()
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller({:?}, dof={})",
            self.inner.kind(),
            self.inner.dof()
        )
    }
}

/// The ITSMC baseline (eq. 5, 9): `Controller("itsmc", arm, **kw)`.
#[pyclass(module = "prescribed._core", name = "Itsmc", extends = PyController)]
pub struct PyItsmc;

/// PP-ITSMC with the robust fixes (`Controller("pp_itsmc_robust", arm, **kw)`);
/// its methods are in `robust.rs`.
#[pyclass(module = "prescribed._core", name = "PpItsmcRobust", extends = PyController)]
pub struct PyPpItsmcRobust;

/// PP-ITSMC with the adaptive super-twisting reaching law (eq. 20-24):
/// `Controller("pp_itsmc", arm, **kw)` with its own methods.
#[pyclass(module = "prescribed._core", name = "PpItsmc", extends = PyController)]
pub struct PyPpItsmc;

/// A controller subclass's constructor, `Controller(kind, arm, **kw)` under
/// its own name, and its `from_toml` (the `[kind]` table): one `#[pymethods]`
/// block per subclass, the same code for each.
macro_rules! subclass_constructors {
    ($ty:ident, $kind:literal, $name:literal, $new_doc:literal, $toml_doc:literal) => {
        #[pymethods]
        impl $ty {
            #[doc = $new_doc]
            #[new]
            #[pyo3(signature = (arm, **kwargs))]
            fn new(
                py: Python<'_>,
                arm: PyRef<'_, Arm>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<PyClassInitializer<Self>> {
                let base = PyController::build(py, $kind, &arm, kwargs, $name)?;
                Ok(PyClassInitializer::from(base).add_subclass($ty))
            }

            #[doc = $toml_doc]
            #[staticmethod]
            #[pyo3(signature = (path, arm = None))]
            fn from_toml(
                py: Python<'_>,
                path: PathBuf,
                arm: Option<PyRef<'_, Arm>>,
            ) -> PyResult<Py<PyAny>> {
                PyController::from_toml(py, $kind, path, arm)
            }
        }
    };
}
pub(crate) use subclass_constructors;

subclass_constructors!(
    PyItsmc,
    "itsmc",
    "Itsmc",
    " ITSMC on the nominal `arm`; keywords `kp, ki1, ki2, w, delta, gamma` override Table I.",
    " From the `[itsmc]` table of a TOML file (or its top-level keys)."
);

subclass_constructors!(
    PyPpItsmc,
    "pp_itsmc",
    "PpItsmc",
    " PP-ITSMC on the nominal `arm`; keywords `kp, ki1, ki2, w, delta_l, delta_u, mu, psi0, psi_inf, eta, delta_s, alpha10, alpha20, alpha30, alpha40, phi0` override Table I.",
    " From the `[pp_itsmc]` table of a TOML file (or its top-level keys)."
);

#[pymethods]
impl PyItsmc {
    fn __repr__(slf: PyRef<'_, Self>) -> String {
        format!("Itsmc(dof={})", slf.as_super().inner.dof())
    }
}

#[pymethods]
impl PyPpItsmc {
    /// psi_i(t) for every time in `times`, (N, n) (eq. 13).
    fn psi<'py>(
        slf: PyRef<'py, Self>,
        py: Python<'py>,
        times: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let ts = read_vec("times", times)?;
        check_finite("times", &ts)?;
        let base = slf.as_super();
        let c = base.pp()?;
        let n = c.dof();
        let mut out = Vec::with_capacity(ts.len() * n);
        for &t in &ts {
            for i in 0..n {
                out.push(c.performance(i).eval(t).psi);
            }
        }
        check_finite("psi(times) (a time too far before 0 overflows)", &out)?;
        rows_to_py(py, out, ts.len(), n)
    }

    fn __repr__(slf: PyRef<'_, Self>) -> String {
        format!("PpItsmc(dof={})", slf.as_super().inner.dof())
    }
}

/// Names of the registered controllers, in registration order.
#[pyfunction]
pub fn controller_names() -> Vec<&'static str> {
    registry::names().to_vec()
}

/// `(name, unit)` of each value of controller `name`'s flat state for `n`
/// joints (as `Controller.state_names()`), to decode a state by name.
#[pyfunction]
pub fn controller_state_names(name: &str, n: usize) -> PyResult<Vec<(String, &'static str)>> {
    registry::state_names_of(name, n).map_err(|e| Python::attach(|py| super::errors::to_py(py, e)))
}

/// What controller `name` declares for generic code: `{"tuning": [(key,
/// "bandwidth" | "robustness", power)], "ablations": [(name, toml, doc)],
/// "told": [key]}` (`compare`'s tuning rule, a sweep's
/// `CONTROLLER.ablation`, the keys a `[design]` tells).
#[pyfunction]
pub fn controller_declared<'py>(
    py: Python<'py>,
    name: &str,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use crate::control::declared::Scale;
    let d = registry::declared_of(name).map_err(|e| super::errors::to_py(py, e))?;
    let out = pyo3::types::PyDict::new(py);
    let tuning: Vec<(&str, &str, f64)> = d
        .tuning
        .iter()
        .map(|t| {
            let scale = match t.scale {
                Scale::Bandwidth => "bandwidth",
                Scale::Robustness => "robustness",
            };
            (t.key, scale, t.power)
        })
        .collect();
    let ablations: Vec<(&str, &str, &str)> = d
        .ablations
        .iter()
        .map(|a| (a.name, a.keys, a.doc))
        .collect();
    out.set_item("tuning", tuning)?;
    out.set_item("ablations", ablations)?;
    out.set_item("told", d.told.to_vec())?;
    Ok(out)
}

/// Name -> one-line summary of every registered controller.
#[pyfunction]
pub fn controller_summaries() -> Vec<(&'static str, &'static str)> {
    registry::summaries()
}

impl Arm {
    pub(crate) fn default_arm() -> Arm {
        Arm {
            chain: std::sync::Arc::new(crate::model::SerialChain::default_arm()),
        }
    }
}
