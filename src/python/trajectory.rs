//! `prescribed.IkTrajectory`: the paper's path (eq. 27) through the elbow arm's IK.

use std::sync::Arc;

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::arm::Arm;
use super::arrays::{check_finite, finite_number, read_vec, rows_to_py, vec_to_py};
use super::errors::{BuildErr, IntoPy};
use super::kwargs::merge;
use crate::trajectory::{IkTrajectory, JointTrajectory, PaperPath, Tabulated};

/// Joint-space reference from a Cartesian path; keywords `x0, vx, y0, ay,
/// wy, z0, az, wz` override eq. 27.
#[pyclass(module = "prescribed._core", name = "IkTrajectory", frozen)]
#[derive(Clone)]
pub struct PyIkTrajectory {
    pub(crate) inner: Arc<IkTrajectory>,
    /// Set by `tabulated()`: the same trajectory precomputed on a time grid.
    pub(crate) table: Option<Arc<Tabulated>>,
}

impl PyIkTrajectory {
    /// The trajectory closed loops run on: the table when there is one.
    pub(crate) fn joint_trajectory(&self) -> Arc<dyn JointTrajectory> {
        match &self.table {
            Some(t) => t.clone(),
            None => self.inner.clone(),
        }
    }

    pub(crate) fn from_inner(inner: IkTrajectory) -> Self {
        PyIkTrajectory {
            inner: Arc::new(inner),
            table: None,
        }
    }
}

pub(crate) type Triple<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
);
type Triple2<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
);

#[pymethods]
impl PyIkTrajectory {
    #[new]
    #[pyo3(signature = (arm, **kwargs))]
    fn new(
        py: Python<'_>,
        arm: PyRef<'_, Arm>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let path = merge(&PaperPath::default(), kwargs, "IkTrajectory")?;
        Ok(PyIkTrajectory::from_inner(
            IkTrajectory::new(&arm.chain, path).param_err(py)?,
        ))
    }

    /// The same trajectory tabulated at `steps + 1` times of the grid
    /// `t_0 = 0, t_{k+1} = t_k + dt` (MuJoCo's accumulated `d.time`), shared
    /// by every closed loop built on it; values are bit-identical to the
    /// untabulated ones at every time.
    fn tabulated(
        &self,
        py: Python<'_>,
        dt: &Bound<'_, PyAny>,
        steps: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let dt = super::arrays::number("dt", dt)?;
        let steps = super::arrays::count("steps", steps, crate::time_grid::MAX_STEPS)?;
        let table = py
            .detach(|| Tabulated::new(self.inner.clone(), dt, steps))
            .param_err(py)?;
        Ok(PyIkTrajectory {
            inner: self.inner.clone(),
            table: Some(Arc::new(table)),
        })
    }

    /// Whether this trajectory is tabulated.
    #[getter]
    fn is_tabulated(&self) -> bool {
        self.table.is_some()
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// (q_d, q_d', q_d'') at time `t`, each (n,).
    fn reference<'py>(&self, py: Python<'py>, t: &Bound<'py, PyAny>) -> PyResult<Triple<'py>> {
        let t = finite_number("t", t)?;
        let r = self.inner.eval(t).py_err(py)?;
        Ok((
            vec_to_py(py, &r.q),
            vec_to_py(py, &r.qd),
            vec_to_py(py, &r.qdd),
        ))
    }

    /// (q_d, q_d', q_d'') at every time of `times`, each (N, n).
    fn sample<'py>(&self, py: Python<'py>, times: &Bound<'py, PyAny>) -> PyResult<Triple2<'py>> {
        let ts = read_vec("times", times)?;
        check_finite("times", &ts)?;
        let n = self.inner.dof();
        let (mut q, mut qd, mut qdd) = (
            vec![0.0; ts.len() * n],
            vec![0.0; ts.len() * n],
            vec![0.0; ts.len() * n],
        );
        for (k, &t) in ts.iter().enumerate() {
            let s = k * n..(k + 1) * n;
            self.inner
                .eval_into(t, &mut q[s.clone()], &mut qd[s.clone()], &mut qdd[s])
                .py_err(py)?;
        }
        Ok((
            rows_to_py(py, q, ts.len(), n)?,
            rows_to_py(py, qd, ts.len(), n)?,
            rows_to_py(py, qdd, ts.len(), n)?,
        ))
    }

    /// Desired end-effector positions p(t) of eq. 27 at every time, (N, 3).
    fn cartesian<'py>(
        &self,
        py: Python<'py>,
        times: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let ts = read_vec("times", times)?;
        check_finite("times", &ts)?;
        let mut out = Vec::with_capacity(ts.len() * 3);
        for &t in &ts {
            out.extend_from_slice(self.inner.path().eval(t).p.as_slice());
        }
        check_finite("cartesian path (times too large)", &out)?;
        rows_to_py(py, out, ts.len(), 3)
    }

    fn __repr__(&self) -> String {
        format!("IkTrajectory({:?})", self.inner.path())
    }
}
