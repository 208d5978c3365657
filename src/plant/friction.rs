//! Joint friction of section V: `f_r,i(q') = coulomb_i [q'_i]^0 + viscous_i q'_i`
//! (the paper: 0.01 sgn(q') + 2 q' on every joint).

use serde::{Deserialize, Serialize};

use crate::control::sgn;
use crate::error::{check_len, rule, Result};

/// Coulomb plus viscous friction per joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Friction {
    /// Coulomb level per joint, N m.
    pub coulomb: Vec<f64>,
    /// Viscous coefficient per joint, N m s/rad.
    pub viscous: Vec<f64>,
}

impl Friction {
    /// The paper's friction for `n` joints.
    pub fn paper(n: usize) -> Self {
        Friction {
            coulomb: vec![0.01; n],
            viscous: vec![2.0; n],
        }
    }

    /// Checks lengths and signs for `n` joints.
    pub fn validate(&self, n: usize) -> Result<()> {
        check_len("friction.coulomb", &self.coulomb, n)?;
        check_len("friction.viscous", &self.viscous, n)?;
        for i in 0..n {
            rule::non_negative(&format!("friction.coulomb[{i}]"), self.coulomb[i])?;
            rule::non_negative(&format!("friction.viscous[{i}]"), self.viscous[i])?;
        }
        Ok(())
    }

    /// `f_r,i(q'_i)`.
    #[inline]
    pub fn torque(&self, i: usize, qd: f64) -> f64 {
        self.coulomb[i] * sgn(qd) + self.viscous[i] * qd
    }
}
