//! `prescribed.PlantEffects`: friction and disturbance injected into the plant.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::arrays::{read_into, vec_to_py, with_out};
use super::errors::BuildErr;
use super::kwargs::merge;
use crate::plant::{EffectsConfig, PlantEffects};

/// The paper's friction and disturbance (keywords: the `[plant]` TOML keys
/// `friction, disturbance, friction_scale, disturbance_scale,
/// frequency_scale, friction_model, disturbance_model`).
#[pyclass(module = "prescribed._core", name = "PlantEffects")]
#[derive(Clone)]
pub struct PyPlantEffects {
    pub(crate) inner: PlantEffects,
    q: Vec<f64>,
    qd: Vec<f64>,
}

impl PyPlantEffects {
    pub(crate) fn from_config(py: Python<'_>, cfg: EffectsConfig, dof: usize) -> PyResult<Self> {
        Ok(PyPlantEffects {
            inner: PlantEffects::new(cfg, dof).param_err(py)?,
            q: vec![0.0; dof],
            qd: vec![0.0; dof],
        })
    }
}

#[pymethods]
impl PyPlantEffects {
    #[new]
    #[pyo3(signature = (dof = 3, **kwargs))]
    fn new(py: Python<'_>, dof: usize, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let cfg = merge(&EffectsConfig::default(), kwargs, "PlantEffects")?;
        Self::from_config(py, cfg, dof)
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// The applied generalised force -(f_r(qd) + tau_d(t, q)), (n,).
    fn applied<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_into("q", q, &mut self.q)?;
        read_into("qd", qd, &mut self.qd)?;
        let mut out = vec![0.0; self.inner.dof()];
        self.inner.applied_into(t, &self.q, &self.qd, &mut out);
        Ok(vec_to_py(py, &out))
    }

    /// The applied force written into `out` (e.g. MuJoCo's `d.qfrc_applied`).
    fn applied_into(
        &mut self,
        t: f64,
        q: &Bound<'_, PyAny>,
        qd: &Bound<'_, PyAny>,
        out: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        read_into("q", q, &mut self.q)?;
        read_into("qd", qd, &mut self.qd)?;
        let n = self.inner.dof();
        with_out("out", out, n, |o| {
            self.inner.applied_into(t, &self.q, &self.qd, o);
            Ok(())
        })
    }

    /// The friction torque f_r(qd) as injected, (n,).
    fn friction<'py>(&mut self, py: Python<'py>, qd: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_into("qd", qd, &mut self.qd)?;
        let v: Vec<f64> = (0..self.inner.dof())
            .map(|i| self.inner.friction_torque(i, self.qd[i]))
            .collect();
        Ok(vec_to_py(py, &v))
    }

    /// The disturbance tau_d(t, q) as injected, (n,).
    fn disturbance<'py>(&mut self, py: Python<'py>, t: f64, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        read_into("q", q, &mut self.q)?;
        let v: Vec<f64> = (0..self.inner.dof())
            .map(|i| self.inner.disturbance_torque(i, t, self.q[i]))
            .collect();
        Ok(vec_to_py(py, &v))
    }

    /// The configuration as TOML text.
    fn to_toml(&self) -> String {
        toml::to_string(self.inner.config()).expect("serialises")
    }
}
