//! A torque bound, the actuators' limit: what the closed loop clamps the
//! applied torque to (`[loop] torque_limit`, [`crate::closed_loop`]) and
//! what a law may be told (`ctc_aw`, the design's `torque_limit`). A leaf
//! of `control/`, so that the laws and the loop both read it without the
//! loop's module.

use serde::{Deserialize, Serialize};

use crate::error::{rule, Error, Result};

/// A torque bound: one for every joint, or one per joint (N m, > 0; `inf`
/// allowed for an unlimited joint).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TorqueLimit {
    All(f64),
    PerJoint(Vec<f64>),
}

impl TorqueLimit {
    /// Refuses a limit that is not > 0 (NaN, 0, negative), naming it.
    pub(crate) fn validate(&self) -> Result<()> {
        match self {
            TorqueLimit::All(l) => rule::positive("torque_limit", *l),
            TorqueLimit::PerJoint(v) => match v.iter().position(|l| l.is_nan() || *l <= 0.0) {
                Some(i) => Err(Error::invalid(
                    &format!("torque_limit[{i}]"),
                    v[i],
                    "must be > 0 (inf: no limit on that joint)",
                )),
                None => Ok(()),
            },
        }
    }

    /// `tau_i` clamped to `[-l_i, l_i]` (lengths checked by `ClosedLoop::new`).
    pub(crate) fn clamp(&self, tau: &mut [f64]) {
        match self {
            TorqueLimit::All(l) => tau.iter_mut().for_each(|x| *x = x.clamp(-l, *l)),
            TorqueLimit::PerJoint(v) => tau
                .iter_mut()
                .zip(v)
                .for_each(|(x, l)| *x = x.clamp(-l, *l)),
        }
    }
}
