//! Sums of sines per joint:
//!
//! ```text
//! q_d,i(t)   = offset_i + sum_k a_ik sin(w_ik t + phi_ik)
//! q_d,i'(t)  =            sum_k a_ik w_ik cos(w_ik t + phi_ik)
//! q_d,i''(t) =          - sum_k a_ik w_ik² sin(w_ik t + phi_ik)
//! ```
//!
//! (a multisine excitation, as used for identification and tracking tests;
//! one term per joint is [`super::SinusoidalTrajectory`]).

use serde::{Deserialize, Serialize};

use super::JointTrajectory;
use crate::error::{check_vector, Error, Result};

/// Per joint i: an offset and terms k of amplitude, angular frequency, phase.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SineSum {
    /// Offsets, rad (n).
    pub offset: Vec<f64>,
    /// Amplitudes per joint, rad (n lists).
    pub amplitude: Vec<Vec<f64>>,
    /// Angular frequencies per joint, rad/s (same shape as `amplitude`).
    pub omega: Vec<Vec<f64>>,
    /// Phases per joint, rad (same shape; absent: zeros).
    #[serde(default)]
    pub phase: Option<Vec<Vec<f64>>>,
}

impl SineSum {
    /// Builds and validates.
    pub fn new(
        offset: Vec<f64>,
        amplitude: Vec<Vec<f64>>,
        omega: Vec<Vec<f64>>,
        phase: Option<Vec<Vec<f64>>>,
    ) -> Result<Self> {
        let s = SineSum {
            offset,
            amplitude,
            omega,
            phase,
        };
        s.validate()?;
        Ok(s)
    }

    /// One list of terms per joint, of equal lengths across amplitude,
    /// omega and phase, every value finite. Returns the number of joints.
    pub fn validate(&self) -> Result<usize> {
        let n = self.offset.len();
        if n == 0 {
            return Err(Error::invalid("offset", "[]", "needs at least one joint"));
        }
        check_vector("offset", &self.offset, n)?;
        let shape = |name: &str, v: &Vec<Vec<f64>>| -> Result<()> {
            if v.len() != n {
                return Err(Error::WrongLength {
                    name: name.into(),
                    expected: n,
                    got: v.len(),
                });
            }
            for (i, row) in v.iter().enumerate() {
                check_vector(&format!("{name}[{i}]"), row, self.amplitude[i].len())?;
            }
            Ok(())
        };
        if self.amplitude.len() != n {
            return Err(Error::WrongLength {
                name: "amplitude".into(),
                expected: n,
                got: self.amplitude.len(),
            });
        }
        shape("amplitude", &self.amplitude)?;
        shape("omega", &self.omega)?;
        if let Some(p) = &self.phase {
            shape("phase", p)?;
        }
        Ok(n)
    }
}

impl JointTrajectory for SineSum {
    fn dof(&self) -> usize {
        self.offset.len()
    }

    fn eval_into(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) -> Result<()> {
        crate::error::rule::finite("t", t)?;
        for i in 0..self.dof() {
            let (mut x, mut v, mut a) = (self.offset[i], 0.0, 0.0);
            for k in 0..self.amplitude[i].len() {
                let (amp, w) = (self.amplitude[i][k], self.omega[i][k]);
                let ph = self.phase.as_ref().map_or(0.0, |p| p[i][k]);
                let (s, c) = (w * t + ph).sin_cos();
                x += amp * s;
                v += amp * w * c;
                a -= amp * w * w * s;
            }
            q[i] = x;
            qd[i] = v;
            qdd[i] = a;
        }
        Ok(())
    }
}
