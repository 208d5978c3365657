//! Computed-torque control with PID on the nominal model, the field's
//! workhorse (Spong, Hutchinson and Vidyasagar, *Robot Modeling and Control*,
//! 2006, sec. 8.3 "inverse dynamics"; Lewis, Dawson and Abdallah, *Robot
//! Manipulator Control*, 2004, sec. 3.3 "PID computed-torque"):
//!
//! ```text
//! e = q - q_d
//! u = M^(q) (q_d'' - Kd e' - Kp e - Ki integral(e)) + C^(q, q') q' + g^(q)
//! ```
//!
//! evaluated as one inverse-dynamics pass `u = RNEA^(q, q', a)` with
//! `a = q_d'' - Kd e' - Kp e - Ki integral(e)`.
//!
//! **What it promises.** With the nominal model exact, the plant's
//! acceleration is `a`, so every joint's error obeys the linear ODE
//! `e'' + Kd e' + Kp e + Ki integral(e) = 0`; its characteristic polynomial
//! `p^3 + Kd p^2 + Kp p + Ki` is Hurwitz iff `Kd, Kp > 0`, `Ki >= 0` and
//! `Kd Kp > Ki` (Routh), which [`CtcParams::validate`] enforces. The default
//! gains place a triple pole at `-10 rad/s` (`Kd = 30, Kp = 300, Ki = 1000`).
//! The integral follows the discrete-time convention of [`super`].

use super::declared::{Tuning, PID_TUNING};
use super::params::{controller_params, DeclaredRules};
use super::step::{Buffers, Inputs, Law, LawParams, Shell};
use crate::error::{Error, Result};
use crate::model::SerialChain;

controller_params! {
    /// CTC gains, the same for every joint; by default a triple pole at -10
    /// rad/s: `(p + 10)^3 = p^3 + 30 p^2 + 300 p + 1000`.
    pub struct CtcParams {
        /// Proportional gain Kp, 1/s^2.
        kp: f64 = 300.0 => positive,
        /// Derivative gain Kd, 1/s.
        kd: f64 = 30.0 => positive,
        /// Integral gain Ki, 1/s^3 (0 = plain PD computed torque).
        ki: f64 = 1000.0 => non_negative,
    }
}

impl LawParams for CtcParams {
    /// Checks every rule; the error names the parameter.
    fn validate(&self, _n: usize) -> Result<()> {
        self.check_rules()?;
        if self.kd * self.kp <= self.ki {
            return Err(Error::invalid(
                "ki",
                self.ki,
                &format!(
                    "must be < kd * kp = {} (Routh: p^3 + kd p^2 + kp p + ki is Hurwitz only then)",
                    self.kd * self.kp
                ),
            ));
        }
        Ok(())
    }
}

crate::joint_state! {
    /// One joint's CTC state.
    pub struct CtcJoint {
        /// The error integral used by the latest call.
        integral: f64 = "rad s";
        /// The error of the latest call (integrated at the next one).
        e_prev: f64 = "rad";
    }
}

/// The PID of `ctc` and `ctc_aw`, joint by joint: `latest(i)` gives joint
/// `i`'s integral and integrand of the latest call; the integral advanced by
/// the integrand times dt, `a = q_d'' - Kd e' - Kp e - Ki integral` into
/// `acc[i]`, then `next(i, integral, e)` (the next state stores them).
#[inline]
pub(crate) fn pid_into(
    [kp, kd, ki]: [f64; 3],
    x: &Inputs<'_>,
    latest: impl Fn(usize) -> (f64, f64),
    acc: &mut [f64],
    mut next: impl FnMut(usize, f64, f64),
) {
    for i in 0..acc.len() {
        let (integral, integrand) = latest(i);
        let integral = integral + integrand * x.dt;
        let e = x.q[i] - x.q_ref[i];
        let de = x.qd[i] - x.qd_ref[i];
        acc[i] = x.qdd_ref[i] - kd * de - kp * e - ki * integral;
        next(i, integral, e);
    }
}

/// Computed-torque PID with its state: the error integral per joint.
pub type Ctc = Shell<CtcParams>;

impl Ctc {
    /// The error integral used by the latest call, per joint.
    pub fn error_integral(&self) -> Vec<f64> {
        self.joints().iter().map(|j| j.integral).collect()
    }
}

/// The law's design is its parameters (the gains).
impl Law for CtcParams {
    const NAME: &'static str = "ctc";
    const SUMMARY: &'static str =
        "computed-torque control with PID on the nominal model (Spong et al. 2006, sec. 8.3)";
    const LABEL: &'static str = "CTC";
    const SIGNAL_BLOCKS: &'static [&'static str] = &["int_e"];
    const TUNING: &'static [Tuning] = PID_TUNING;
    type Params = CtcParams;
    type Joint = CtcJoint;
    type Step = ();
    type Work = ();

    fn design(_model: &SerialChain, params: CtcParams) -> Result<Self> {
        Ok(params)
    }

    /// `a = q_d'' - Kd e' - Kp e - Ki integral(e)` (`pid_into`).
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next) = (b.prev, b.next);
        let CtcParams { kp, kd, ki } = *self;
        let latest = |i: usize| (prev[i].integral, prev[i].e_prev);
        pid_into([kp, kd, ki], x, latest, b.acc, |i, integral, e_prev| {
            next[i] = CtcJoint { integral, e_prev }
        });
        Ok(())
    }

    fn signals_into(&self, joints: &[CtcJoint], _steps: &[()], out: &mut [f64]) {
        for (o, j) in out.iter_mut().zip(joints) {
            *o = j.integral;
        }
    }
}
