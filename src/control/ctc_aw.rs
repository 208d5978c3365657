//! Computed-torque PID on the nominal model with anti-windup against the
//! actuators' torque limit, the textbook baseline for a loop whose torque
//! saturates (issue #19; derivation and assumptions in `docs/baselines.md`,
//! section `ctc_aw`). The law is [`super::ctc`]'s (Spong, Hutchinson and
//! Vidyasagar, *Robot Modeling and Control*, 2006, sec. 8.3):
//!
//! ```text
//! e = q - q_d
//! a = q_d'' - Kd e' - Kp e - Ki z                      z = integral(e)
//! u = RNEA^(q, q', a) = M^(q) a + C^(q, q') q' + g^(q)
//! tau_i = sat(u_i) = min(max(u_i, -tau_max_i), tau_max_i)   (the torque applied)
//! ```
//!
//! with the integrator held by **conditional integration** (clamping;
//! Åström and Hägglund, *Advanced PID Control*, ISA 2006, sec. 3.5
//! "Integrator windup"; Visioli, *Practical PID Control*, Springer 2006,
//! ch. 3): per joint,
//!
//! ```text
//! z_i' = 0     while |u_i| > tau_max_i and u_i e_i < 0   (held)
//! z_i' = e_i   otherwise
//! ```
//!
//! The condition is the sign of the integrator's own effect on its joint's
//! torque: `d u_i / d z_i = -Ki M^_ii < 0` (`M^` is positive definite), so
//! `z_i` growing by `e_i dt` raises `u_i` iff `e_i < 0`; while `u_i` is above
//! `+tau_max_i` (below `-tau_max_i`) the integration that would drive it
//! further out, `e_i < 0` (`e_i > 0`), is held, and the integration that
//! drives it back in goes on. Hence `|z_i|` never grows while joint `i` is
//! saturated in the direction its error pushes (the windup bound tested in
//! `tests/ctc_aw.rs`).
//!
//! Discrete time: the convention of [`super`], with the hold part of the
//! integrand: the call at `t_k` first advances `z` by
//! `integrand_{k-1} (t_k - t_{k-1})`, where `integrand_{k-1}` is the previous
//! call's `e` (or 0, when that call held), then computes `a`, `u` and
//! `tau`, and decides this call's hold from `u` and `e`. Without a limit
//! (`torque_limit` unset, or `inf` for every joint) nothing saturates or is
//! held, and every number is [`super::Ctc`]'s, bit for bit.
//!
//! The limit is the experiment's `[design] torque_limit` (a number for every
//! joint, or one per joint; [`CtcAwLaw::tell`]), unless its own table sets
//! `torque_limit`.

use super::declared::{Tuning, PID_TUNING};
use super::params::controller_params;

use super::ctc::{pid_into, CtcParams};
use super::step::{Buffers, Inputs, Law, LawParams, Shell};
use super::telling::Telling;
use super::torque_limit::TorqueLimit;
use crate::error::{Error, Result};
use crate::model::SerialChain;

controller_params! {
    /// The gains of [`super::ctc`] and the torque limit the integrator is held
    /// against; by default `ctc`'s gains (a triple pole at -10 rad/s), no limit.
    pub struct CtcAwParams {
        /// Proportional gain Kp, 1/s^2.
        kp: f64 = CtcParams::default().kp,
        /// Derivative gain Kd, 1/s.
        kd: f64 = CtcParams::default().kd,
        /// Integral gain Ki, 1/s^3 (0 = plain PD computed torque).
        ki: f64 = CtcParams::default().ki,
        /// The actuators' torque limit tau_max, N m: one number for every joint,
        /// or one per joint (`inf`: that joint unlimited). Unset: no limit (the
        /// law is then `ctc`'s). Told by `[design] torque_limit`.
        torque_limit: Option<TorqueLimit> = None,
    }
}

impl LawParams for CtcAwParams {
    /// Checks every rule for an arm of `n` joints: `ctc`'s on the gains
    /// (Routh), and a limit that is > 0 (or `inf`) for each of `n` joints;
    /// the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        CtcParams {
            kp: self.kp,
            kd: self.kd,
            ki: self.ki,
        }
        .validate(n)?;
        let bad = |name: &str, l: f64| {
            (l.is_nan() || l <= 0.0)
                .then(|| Error::invalid(name, l, "must be > 0 (inf: no limit on that joint)"))
        };
        match &self.torque_limit {
            None => Ok(()),
            Some(TorqueLimit::All(l)) => bad("torque_limit", *l).map_or(Ok(()), Err),
            Some(TorqueLimit::PerJoint(v)) => {
                if v.len() != n {
                    return Err(Error::invalid(
                        "torque_limit",
                        format!("{v:?}"),
                        &format!("must be one number, or a list of {n} (one per joint)"),
                    ));
                }
                v.iter()
                    .enumerate()
                    .find_map(|(i, &l)| bad(&format!("torque_limit[{i}]"), l))
                    .map_or(Ok(()), Err)
            }
        }
    }
}

impl CtcAwParams {
    /// The limit of each of `n` joints (`inf` where none); `None` without one.
    fn limits(&self, n: usize) -> Option<Vec<f64>> {
        match &self.torque_limit {
            None => None,
            Some(TorqueLimit::All(l)) => Some(vec![*l; n]),
            Some(TorqueLimit::PerJoint(v)) => Some(v.clone()),
        }
        .filter(|v| v.iter().any(|l| l.is_finite()))
    }
}

crate::joint_state! {
    /// One joint's state.
    pub struct CtcAwJoint {
        /// The error integral z used by the latest call.
        integral: f64 = "rad s";
        /// The integrand of the latest call, integrated at the next one:
        /// its error, or 0 when it held the integrator.
        integrand: f64 = "rad";
    }
}

/// The law and its design: the gains and the limit per joint.
#[derive(Debug, Clone)]
pub struct CtcAwLaw {
    params: CtcAwParams,
    /// tau_max per joint (`inf` where none); `None`: no joint limited.
    limits: Option<Vec<f64>>,
}

/// Computed-torque PID with anti-windup, with its state: the error integral
/// per joint.
pub type CtcAw = Shell<CtcAwLaw>;

impl CtcAw {
    /// The error integral used by the latest call, per joint.
    pub fn error_integral(&self) -> Vec<f64> {
        self.joints().iter().map(|j| j.integral).collect()
    }

    /// Whether the latest call held each joint's integrator.
    pub fn held(&self) -> Vec<bool> {
        self.steps().iter().map(|&h| h == 1.0).collect()
    }
}

impl Law for CtcAwLaw {
    const NAME: &'static str = "ctc_aw";
    const SUMMARY: &'static str = "computed-torque PID on the nominal model with anti-windup (conditional integration) against the told torque limit (Åström and Hägglund 2006, sec. 3.5)";
    const LABEL: &'static str = "CTC-AW";
    const SIGNAL_BLOCKS: &'static [&'static str] = &["int_e", "held"];
    const TUNING: &'static [Tuning] = PID_TUNING;
    const TOLD: &'static [&'static str] = &["torque_limit"];
    type Params = CtcAwParams;
    type Joint = CtcAwJoint;
    /// 1 when the call held the joint's integrator, else 0.
    type Step = f64;
    type Work = ();

    /// `[design] torque_limit` (per joint; a design without one: no limit),
    /// unless the file's own `[ctc_aw]` sets `torque_limit`.
    fn tell(params: &mut CtcAwParams, telling: &Telling<'_>) -> Result<()> {
        if !telling.tells("torque_limit") {
            return Ok(());
        }
        let told = telling.told()?;
        params.torque_limit = match told.torque_limit {
            None => None,
            Some(v) if v.len() != told.n => {
                return Err(Error::invalid(
                    "design.torque_limit",
                    format!("{v:?}"),
                    &format!(
                        "must be one number, or a list of {} (one per joint)",
                        told.n
                    ),
                ))
            }
            Some(v) if v.iter().all(|l| l.is_infinite()) => None,
            Some(v) if v.iter().all(|l| *l == v[0]) => Some(TorqueLimit::All(v[0])),
            Some(v) => Some(TorqueLimit::PerJoint(v)),
        };
        Ok(())
    }

    fn design(model: &SerialChain, params: CtcAwParams) -> Result<Self> {
        let limits = params.limits(model.dof());
        Ok(CtcAwLaw { params, limits })
    }

    /// `a = q_d'' - Kd e' - Kp e - Ki z`, `z` advanced by the previous
    /// call's integrand (`ctc`'s PID, `ctc::pid_into`).
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next, steps) = (b.prev, b.next, b.steps);
        let CtcAwParams { kp, kd, ki, .. } = self.params;
        let latest = |i: usize| (prev[i].integral, prev[i].integrand);
        pid_into([kp, kd, ki], x, latest, b.acc, |i, integral, integrand| {
            next[i] = CtcAwJoint {
                integral,
                integrand,
            };
            steps[i] = 0.0;
        });
        Ok(())
    }

    /// The hold: joint `i` saturated (`|u_i| > tau_max_i`) with its error
    /// driving `u_i` further out (`u_i e_i < 0`) integrates 0 next.
    fn after_torque(&self, _x: &Inputs<'_>, tau: &[f64], b: Buffers<'_, Self>) -> Result<()> {
        let (next, steps) = (b.next, b.steps);
        if let Some(limits) = &self.limits {
            for i in 0..tau.len() {
                let (u, e) = (tau[i], next[i].integrand);
                if u.abs() > limits[i] && u * e < 0.0 {
                    next[i].integrand = 0.0;
                    steps[i] = 1.0;
                }
            }
        }
        Ok(())
    }

    /// `tau_i = sat(u_i)` to `[-tau_max_i, tau_max_i]`.
    #[inline]
    fn bound_output(&self, tau: &mut [f64]) {
        if let Some(limits) = &self.limits {
            for (t, &l) in tau.iter_mut().zip(limits) {
                *t = t.clamp(-l, l);
            }
        }
    }

    /// Nothing of a step to check: `held` is 0 or 1 (its signal blocks are
    /// not its values alone, [`Law::signals_into`] below).
    fn step_checked(_held: &f64) -> Option<(&'static str, f64)> {
        None
    }

    fn signals_into(&self, joints: &[CtcAwJoint], steps: &[f64], out: &mut [f64]) {
        let n = joints.len();
        for i in 0..n {
            out[i] = joints[i].integral;
            out[n + i] = steps[i];
        }
    }
}
