//! `prescribed.Arm`: the nominal analytic model ([`crate::model::SerialChain`]).

use std::sync::Arc;

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use super::arrays::{read_into, rows_to_py, vec_to_py};
use super::errors::IntoPy;
use crate::model::SerialChain;

/// A serial arm of revolute joints: the controllers' nominal model.
#[pyclass(module = "prescribed._core", name = "Arm", frozen)]
#[derive(Clone)]
pub struct Arm {
    pub(crate) chain: Arc<SerialChain>,
}

impl Arm {
    fn vector(&self, name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        let mut v = vec![0.0; self.chain.dof()];
        read_into(name, obj, &mut v)?;
        crate::error::check_finite(name, &v).py_err(obj.py())?;
        Ok(v)
    }
}

#[pymethods]
impl Arm {
    /// The built-in nominal arm (models/arm3dof).
    #[staticmethod]
    fn default() -> Self {
        Arm {
            chain: Arc::new(SerialChain::default_arm()),
        }
    }

    /// An arm described in a TOML file.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Arm {
            chain: Arc::new(SerialChain::from_toml_file(path).py_err(py)?),
        })
    }

    /// An arm described in TOML text.
    #[staticmethod]
    fn from_toml_str(py: Python<'_>, text: &str) -> PyResult<Self> {
        Ok(Arm {
            chain: Arc::new(SerialChain::from_toml_str(text, "<string>").py_err(py)?),
        })
    }

    /// The description as TOML text.
    fn to_toml(&self) -> String {
        self.chain.to_toml()
    }

    /// The same arm with every link's mass and inertia times `scale`.
    fn scaled(&self, py: Python<'_>, scale: f64) -> PyResult<Self> {
        Ok(Arm {
            chain: Arc::new(self.chain.scaled(scale).py_err(py)?),
        })
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.chain.dof()
    }

    /// Link names.
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.chain.links().iter().map(|l| l.name.clone()).collect()
    }

    /// M(q), (n, n), by the composite-rigid-body algorithm.
    fn mass_matrix<'py>(&self, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let qv = self.vector("q", q)?;
        let n = self.chain.dof();
        let m = self.chain.mass_matrix(&qv);
        let data: Vec<f64> = (0..n * n).map(|k| m[(k / n, k % n)]).collect();
        rows_to_py(q.py(), data, n, n)
    }

    /// C(q, qd) qd + g(q), (n,).
    fn bias<'py>(&self, q: &Bound<'py, PyAny>, qd: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (qv, qdv) = (self.vector("q", q)?, self.vector("qd", qd)?);
        Ok(vec_to_py(q.py(), &self.chain.bias(&qv, &qdv)))
    }

    /// C(q, qd) qd, (n,).
    fn coriolis<'py>(&self, q: &Bound<'py, PyAny>, qd: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (qv, qdv) = (self.vector("q", q)?, self.vector("qd", qd)?);
        Ok(vec_to_py(q.py(), &self.chain.coriolis(&qv, &qdv)))
    }

    /// g(q), (n,).
    fn gravity<'py>(&self, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let qv = self.vector("q", q)?;
        Ok(vec_to_py(q.py(), &self.chain.gravity_torque(&qv)))
    }

    /// M(q) qdd + C(q, qd) qd + g(q), (n,), by recursive Newton-Euler.
    fn inverse_dynamics<'py>(
        &self,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (qv, qdv, qddv) = (self.vector("q", q)?, self.vector("qd", qd)?, self.vector("qdd", qdd)?);
        Ok(vec_to_py(q.py(), &self.chain.inverse_dynamics(&qv, &qdv, &qddv)))
    }

    /// End-effector position, (3,), metres.
    fn end_effector<'py>(&self, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let qv = self.vector("q", q)?;
        let p = self.chain.end_effector(&qv);
        Ok(vec_to_py(q.py(), p.as_slice()))
    }

    /// End-effector positions for many configurations, (N, n) -> (N, 3).
    fn end_effector_many<'py>(&self, qs: numpy::PyReadonlyArray2<'py, f64>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let py = qs.py();
        let a = qs.as_array();
        let n = self.chain.dof();
        if a.ncols() != n {
            return Err(super::errors::input_error(format!(
                "`qs` must have shape (N, {n}), got {:?}",
                a.shape()
            )));
        }
        let mut out = Vec::with_capacity(a.nrows() * 3);
        let mut q = vec![0.0; n];
        for row in a.rows() {
            for (k, x) in row.iter().enumerate() {
                q[k] = *x;
            }
            out.extend_from_slice(self.chain.end_effector(&q).as_slice());
        }
        rows_to_py(py, out, a.nrows(), 3)
    }

    /// Position Jacobian of the end effector, (3, n).
    fn jacobian<'py>(&self, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let qv = self.vector("q", q)?;
        let n = self.chain.dof();
        let j = self.chain.jacobian(&qv);
        let data: Vec<f64> = (0..3 * n).map(|k| j[(k / n, k % n)]).collect();
        rows_to_py(q.py(), data, 3, n)
    }

    /// J'(q, qd) qd, (3,).
    fn jdot_qdot<'py>(&self, q: &Bound<'py, PyAny>, qd: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (qv, qdv) = (self.vector("q", q)?, self.vector("qd", qd)?);
        Ok(vec_to_py(q.py(), self.chain.jdot_qdot(&qv, &qdv).as_slice()))
    }

    fn __repr__(&self) -> String {
        format!("Arm(name={:?}, dof={})", self.chain.name(), self.chain.dof())
    }
}
