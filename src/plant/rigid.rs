//! An analytic rigid-body plant, integrated by classical RK4 with the torque
//! held over each step: `M q'' + C q' + g = tau - f_r(q') - tau_d(t, q)`.
//! Used by the Rust tests; it shares the RNEA/CRBA code with the nominal
//! model, but its parameters (for instance a scaled chain) are its own.

use super::effects::PlantEffects;
use crate::error::{check_vector, Error, Result};
use crate::model::SerialChain;

/// A chain with plant effects, and its state.
#[derive(Debug, Clone)]
pub struct RigidPlant {
    chain: SerialChain,
    effects: PlantEffects,
    /// Joint positions, rad.
    pub q: Vec<f64>,
    /// Joint velocities, rad/s.
    pub qd: Vec<f64>,
    /// Time, s.
    pub t: f64,
}

impl RigidPlant {
    /// A plant at state (q0, qd0) at t = 0.
    pub fn new(chain: SerialChain, effects: PlantEffects, q0: &[f64], qd0: &[f64]) -> Result<Self> {
        let n = chain.dof();
        if effects.dof() != n {
            return Err(Error::WrongLength {
                name: "plant effects".into(),
                expected: n,
                got: effects.dof(),
            });
        }
        check_vector("q0", q0, n)?;
        check_vector("qd0", qd0, n)?;
        Ok(RigidPlant {
            chain,
            effects,
            q: q0.to_vec(),
            qd: qd0.to_vec(),
            t: 0.0,
        })
    }

    /// The plant's chain.
    pub fn chain(&self) -> &SerialChain {
        &self.chain
    }

    /// Joint accelerations at (t, q, qd) under torque `tau`.
    pub fn acceleration(&self, t: f64, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<Vec<f64>> {
        let n = self.chain.dof();
        let bias = self.chain.bias(q, qd);
        let mut applied = vec![0.0; n];
        self.effects.applied_into(t, q, qd, &mut applied);
        let rhs =
            nalgebra::DVector::from_iterator(n, (0..n).map(|i| tau[i] + applied[i] - bias[i]));
        let m = self.chain.mass_matrix(q);
        let chol = m.cholesky().ok_or_else(|| Error::Singular {
            t,
            what: "plant inertia matrix".into(),
            det: 0.0,
        })?;
        Ok(chol.solve(&rhs).iter().copied().collect())
    }

    /// Advances by `dt` with `tau` held (classical RK4).
    pub fn step(&mut self, tau: &[f64], dt: f64) -> Result<()> {
        let n = self.chain.dof();
        check_vector("tau", tau, n)?;
        let (t, q, v) = (self.t, self.q.clone(), self.qd.clone());
        let add = |x: &[f64], k: &[f64], h: f64| -> Vec<f64> {
            x.iter().zip(k).map(|(a, b)| a + h * b).collect()
        };
        let k1v = self.acceleration(t, &q, &v, tau)?;
        let k1q = v.clone();
        let (q2, v2) = (add(&q, &k1q, dt / 2.0), add(&v, &k1v, dt / 2.0));
        let k2v = self.acceleration(t + dt / 2.0, &q2, &v2, tau)?;
        let (q3, v3) = (add(&q, &v2, dt / 2.0), add(&v, &k2v, dt / 2.0));
        let k3v = self.acceleration(t + dt / 2.0, &q3, &v3, tau)?;
        let (q4, v4) = (add(&q, &v3, dt), add(&v, &k3v, dt));
        let k4v = self.acceleration(t + dt, &q4, &v4, tau)?;
        for i in 0..n {
            self.q[i] = q[i] + dt / 6.0 * (k1q[i] + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]);
            self.qd[i] = v[i] + dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
        }
        self.t = t + dt;
        check_vector("plant state q", &self.q, n)?;
        check_vector("plant state qd", &self.qd, n)
    }
}
