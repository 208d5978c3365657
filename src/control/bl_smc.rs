//! Sliding mode control with a boundary layer, the classic anti-chattering
//! design (Slotine and Li, *Applied Nonlinear Control*, 1991, sec. 7.1.3 and
//! 7.2, eq. 7.18-7.19), on the nominal model:
//!
//! ```text
//! e = q - q_d,   s = e' + lambda e                          (eq. 7.3, n = 2)
//! u = M^ (q_d'' - lambda e' - k sat(s / Phi)) + C^ q' + g^
//! sat(x) = x if |x| <= 1, else sgn(x)                       (eq. 7.18)
//! ```
//!
//! i.e. the equivalent control on the nominal model plus `-k sgn(s)` with the
//! sign smoothed to a line inside the layer `|s| <= Phi`.
//!
//! **What it promises.** With the nominal model exact,
//! `s' = e'' + lambda e' = -k sat(s / Phi)`: outside the layer `|s|` falls at
//! the rate `k`, inside it decays as `s' = -(k / Phi) s`, and once there `|e|`
//! is bounded by `Phi / lambda` (Slotine and Li, eq. 7.20); with a lumped
//! acceleration disturbance `|d| <= D < k` the layer is still attractive and
//! `|s| <= Phi D / k` in steady state. The controller has no state: its flat
//! state is empty, and it does not check that time advances.

use super::declared::Tuning;
use super::params::controller_params;

use super::state::Stateless;
use super::step::{Buffers, Inputs, Law, LawParams, Shell};
use crate::error::Result;
use crate::model::SerialChain;

/// `sat(x) = x` for `|x| <= 1`, else `sgn(x)` (Slotine and Li, eq. 7.18).
#[inline]
pub fn sat(x: f64) -> f64 {
    x.clamp(-1.0, 1.0)
}

controller_params! {
    /// Boundary-layer SMC parameters, the same for every joint; by default
    /// `lambda = 20` (the paper's Kp), `k = 16` (ITSMC's delta of Table I),
    /// `Phi = 0.05 rad/s`.
    pub struct BlSmcParams {
        /// Surface slope lambda, 1/s.
        lambda: f64 = 20.0 => positive,
        /// Switching gain k, rad/s^2.
        k: f64 = 16.0 => positive,
        /// Boundary-layer thickness Phi, rad/s.
        boundary_layer: f64 = 0.05 => positive,
    }
}

/// Valid when the rules declared on its keys hold.
impl LawParams for BlSmcParams {}

/// Boundary-layer SMC (stateless).
pub type BlSmc = Shell<BlSmcParams>;

impl BlSmc {
    /// The latest sliding variable s per joint.
    pub fn sliding_variable(&self) -> Vec<f64> {
        self.steps().to_vec()
    }
}

/// The law's design is its parameters (the gains).
impl Law for BlSmcParams {
    const NAME: &'static str = "bl_smc";
    const SUMMARY: &'static str =
        "sliding mode with a boundary layer, sat(s/Phi) for sgn(s) (Slotine and Li 1991, sec. 7.2)";
    const LABEL: &'static str = "BL-SMC";
    const SIGNAL_BLOCKS: &'static [&'static str] = &["s"];
    const TUNING: &'static [Tuning] = &[
        Tuning::bandwidth("lambda", 1.0),
        Tuning::robustness("k", 1.0),
    ];
    type Params = BlSmcParams;
    type Joint = Stateless;
    /// The sliding variable s.
    type Step = f64;
    type Work = ();

    fn design(_model: &SerialChain, params: BlSmcParams) -> Result<Self> {
        Ok(params)
    }

    /// `a = q_d'' - lambda e' - k sat(s / Phi)`.
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (steps, acc) = (b.steps, b.acc);
        let BlSmcParams {
            lambda,
            k,
            boundary_layer,
        } = *self;
        for i in 0..acc.len() {
            let e = x.q[i] - x.q_ref[i];
            let de = x.qd[i] - x.qd_ref[i];
            let s = de + lambda * e;
            acc[i] = x.qdd_ref[i] - lambda * de - k * sat(s / boundary_layer);
            steps[i] = s;
        }
        Ok(())
    }
}
