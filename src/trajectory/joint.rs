//! A trajectory given directly in joint space:
//! `q_d,i(t) = offset_i + amplitude_i sin(omega_i t + phase_i)`.

use serde::{Deserialize, Serialize};

use super::JointTrajectory;
use crate::error::{check_vector, Error, Result};

/// Per-joint sinusoids, for arms without a Cartesian task.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SinusoidalTrajectory {
    /// Offsets, rad.
    pub offset: Vec<f64>,
    /// Amplitudes, rad.
    pub amplitude: Vec<f64>,
    /// Angular frequencies, rad/s.
    pub omega: Vec<f64>,
    /// Phases, rad.
    pub phase: Vec<f64>,
}

impl SinusoidalTrajectory {
    /// Builds and validates (equal lengths, finite values).
    pub fn new(
        offset: Vec<f64>,
        amplitude: Vec<f64>,
        omega: Vec<f64>,
        phase: Vec<f64>,
    ) -> Result<Self> {
        let n = offset.len();
        if n == 0 {
            return Err(Error::invalid("offset", "[]", "needs at least one joint"));
        }
        check_vector("offset", &offset, n)?;
        check_vector("amplitude", &amplitude, n)?;
        check_vector("omega", &omega, n)?;
        check_vector("phase", &phase, n)?;
        Ok(SinusoidalTrajectory {
            offset,
            amplitude,
            omega,
            phase,
        })
    }
}

impl JointTrajectory for SinusoidalTrajectory {
    fn dof(&self) -> usize {
        self.offset.len()
    }

    fn eval_into(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) -> Result<()> {
        for i in 0..self.dof() {
            let (s, c) = (self.omega[i] * t + self.phase[i]).sin_cos();
            let (a, w) = (self.amplitude[i], self.omega[i]);
            q[i] = self.offset[i] + a * s;
            qd[i] = a * w * c;
            qdd[i] = -a * w * w * s;
        }
        Ok(())
    }
}
