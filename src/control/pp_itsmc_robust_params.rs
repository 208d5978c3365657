//! Parameters of [`super::PpItsmcRobust`]: the paper's (Table I defaults,
//! the same keys as [`super::PpItsmcParams`]) and one switch per fix
//! (`docs/pp_itsmc_robust.md`). Each fix is off with its value in brackets.

use super::params::{controller_params, DeclaredRules, PpItsmcParams};
use super::reaching_law::ReachingDiscretisation;
use super::step::LawParams;
use super::telling::Telling;
use crate::error::{rule, Error, Result};

/// The parameter keys [`PpItsmcRobustParams::tell`] fills from `[design]`.
pub const TOLD_KEYS: [&str; 8] = [
    "sensor_sigma_q",
    "sensor_sigma_qd",
    "cap_delay",
    "delay_prediction",
    "compensator_delay",
    "torque_limit",
    "plant_gain_min",
    "design_period",
];

controller_params! {
    /// PP-ITSMC parameters plus the robust fixes: the paper's keys (Table I
    /// defaults, the same keys as [`super::PpItsmcParams`]; `delta_s` is the
    /// smallest dead band, fix 2 widens it per joint; with leakage, phi
    /// returns to `phi0`) and one switch per fix.
    pub struct PpItsmcRobustParams {
        ..surface,
        ..envelope,
        ..reaching,
        /// How the reaching law is discretised: `"explicit"` (forward Euler,
        /// which fix 1b's cap keeps below its gain limit) or `"implicit"`
        /// (`docs/implicit_sta.md`: no gain limit on the delay-free or
        /// delay-predicted loop, so `phi_cap = 0` may go with it). The
        /// implicit form still needs fix 1c's floor (I14: below it the loop
        /// is unstable as the continuous one is) and the measurement delay
        /// predicted by fix 6 (I9: a delay left alone brings a limit back):
        /// with the cap off it refuses `compensator_delay > 0`; it refuses
        /// `anti_windup = true` (that freezes the explicit integrand, and
        /// the implicit integral is advanced within the call) ["explicit"].
        #[serde(skip_serializing_if = "ReachingDiscretisation::is_explicit")]
        reaching_discretisation: ReachingDiscretisation = ReachingDiscretisation::Explicit,
        /// The implicit law's horizon, in control periods (>= 1): the law is
        /// taken at the end of `H = implicit_horizon h` with the output held
        /// over it (`docs/implicit_sta.md`, I15), so that its gain stays at
        /// or below `1 / H` however large phi grows. 1 is the plain implicit
        /// step (I3-I6); with a delay known only up to `d` periods and
        /// predicted for `d`, I15's rule is `d + 1`. Only with
        /// `reaching_discretisation = "implicit"` [1].
        #[serde(skip_serializing_if = "is_one")]
        implicit_horizon: f64 = 1.0,
        /// Bandwidth wb, 1/s, of the low-passed disturbance estimate in the
        /// implicit law's prediction (`docs/implicit_sta.md`, I16): each call
        /// takes `w = w_prev + beta (w^ - w_prev)`, `beta = 1 - exp(-wb h)`,
        /// with `w^ = (s - s_prev) / h + u_ar,prev` the previous period's mean
        /// disturbance on the nominal map (I13), so that the offset `H w` of
        /// (I12) goes. Only with `reaching_discretisation = "implicit"`
        /// [0: off].
        #[serde(skip_serializing_if = "is_zero")]
        estimate_bandwidth: f64 = 0.0,
        /// Fix 1c's floor for the implicit law taken on both laws' loops
        /// (`docs/implicit_sta.md`, I17): the larger of the explicit law's
        /// delay-free edge (the capped design's floor, so that the implicit
        /// law starts from the same gain) and the lower edge of the loop the
        /// implicit law runs: the measurement `delay_prediction` periods old
        /// and predicted by fix 6 (its `prediction_bandwidth`), the law over
        /// `implicit_horizon` and, with `estimate_bandwidth > 0`, the
        /// estimate in its prediction. Only with
        /// `reaching_discretisation = "implicit"` [false: the implicit
        /// law's delay-free edge].
        #[serde(skip_serializing_if = "is_false")]
        floor_both_laws: bool = false,
        /// Fix 1a, leakage (sigma-modification) lambda of the adaptation, 1/s:
        /// `phi' = eta 1{|s| >= delta_s} - lambda (phi - phi0)` [0].
        leakage: f64 = 0.02,
        /// Fix 1b, phi is kept at or below this fraction of the sampled-data
        /// limit `phi* = x* / h` of the period h of each call, in [0, 1) [0].
        phi_cap: f64 = 0.8,
        /// The measurement delay, in control periods, the limit `x*` is computed for.
        cap_delay: usize = 0,
        /// Fix 1c, a floor on phi from a bound on the model error: the plant's
        /// inertia is at most 1 / b_min times the model's (b_min, in (0, 1],
        /// bounds the eigenvalues of `M^-1 M^` from below). phi is kept at or
        /// above the lower edge of the stable band of the sampled surface loop
        /// (`super::surface_loop`) for b_min at `design_period`, without delay;
        /// no stable phi up to the cap is refused [1: the model exact, no floor].
        plant_gain_min: f64 = 1.0,
        /// The control period, s, the floor of `plant_gain_min` is computed for.
        design_period: f64 = 1e-3,
        /// Fix 2, dead band from the sensors: `delta_s,i = max(delta_s,
        /// z sigma_s,i)`, `sigma_s,i = r0 sqrt(Kp^2 sigma_q^2 + sigma_qd^2) /
        /// psi_inf,i`; this is z [0].
        dead_band_z: f64 = 3.0 => non_negative,
        /// Standard deviation of the measured q (noise and quantisation), rad.
        sensor_sigma_q: f64 = 0.0 => non_negative,
        /// Standard deviation of the measured or estimated q', rad/s.
        sensor_sigma_qd: f64 = 0.0 => non_negative,
        /// Fix 3, anti-windup by conditional integration: while any |tau_j|
        /// exceeds `torque_limit`, the integrals and phi's growth are frozen
        /// [false]. Off by default: the compensator of fix 5 is the anti-windup
        /// (the integrals see z, which the clamp does not move), and freezing
        /// them on top breaks `s' = -u_ar` for z (measured in
        /// `docs/pp_itsmc_robust.md`, section 4).
        anti_windup: bool = false,
        /// The torque limit the actuators apply, N m (known to the controller
        /// for fixes 3 and 5); `None`: none.
        torque_limit: Option<f64> = None,
        /// Fix 4, s(0) = 0: an offset `c(t) = -s_raw(0) exp(-kappa t)` added to
        /// the surface [false].
        zero_initial_surface: bool = true,
        /// kappa of the offset, 1/s; 0: a constant offset, i.e. an initial
        /// value of the surface integral.
        surface_offset_decay: f64 = 10.0 => non_negative,
        /// Fix 5, saturation compensator: natural frequency omega, 1/s, of the
        /// critically damped auxiliary system
        /// `chi'' = -2 omega chi' - omega^2 chi + M^-1 (sat(tau) - tau)`, whose chi widens the envelope to
        /// `psi + |chi|` while a torque saturates and returns to 0 at this rate
        /// afterwards (`super::saturation_compensator`); needs `torque_limit`
        /// [0: off].
        widen_recovery: f64 = 20.0 => non_negative,
        /// The measurement delay, in control periods, the compensator aligns chi
        /// with: the surface is built on `e - chi(t - d h)`, as the measured e is
        /// that old; at most [`super::saturation_compensator::MAX_DELAY`].
        compensator_delay: usize = 0,
        /// Fix 6, delay predictor: the measurement is taken as this many control
        /// periods old and advanced to the call by the nominal model's
        /// accelerations of the controller's own torques over those periods
        /// (`super::delay_predictor`); at most
        /// [`super::delay_predictor::MAX_DELAY`] [0: off]. With it, set
        /// `compensator_delay` to the delay it does not predict (0 for all).
        delay_prediction: usize = 0,
        /// Bandwidth wb, 1/s, of the low-pass whose output (the acceleration
        /// bias the plant does not follow: model error, payload) the predictor
        /// leaves out; 0: none (the whole nominal acceleration is predicted).
        prediction_bandwidth: f64 = 10.0 => non_negative,
    }
}

/// Whether `x` is 1 (the default horizon, not written out, so that every
/// file stays as it was).
fn is_one(x: &f64) -> bool {
    *x == 1.0
}

/// Whether `x` is 0 (an option off, not written out).
fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// Whether `x` is false (an option off, not written out).
fn is_false(x: &bool) -> bool {
    !*x
}

impl PpItsmcRobustParams {
    /// The paper's part of these parameters.
    pub fn paper(&self) -> PpItsmcParams {
        PpItsmcParams {
            kp: self.kp,
            ki1: self.ki1,
            ki2: self.ki2,
            w: self.w,
            delta_l: self.delta_l,
            delta_u: self.delta_u,
            mu: self.mu,
            psi0: self.psi0.clone(),
            psi_inf: self.psi_inf.clone(),
            eta: self.eta,
            delta_s: self.delta_s,
            alpha10: self.alpha10,
            alpha20: self.alpha20,
            alpha30: self.alpha30,
            alpha40: self.alpha40,
            phi0: self.phi0.clone(),
            reaching_discretisation: self.reaching_discretisation,
        }
    }

    /// Every fix off: the paper's PP-ITSMC (same numbers as
    /// [`super::PpItsmc`]).
    pub fn all_off(mut self) -> Self {
        self.leakage = 0.0;
        self.phi_cap = 0.0;
        self.dead_band_z = 0.0;
        self.anti_windup = false;
        self.zero_initial_surface = false;
        self.widen_recovery = 0.0;
        self.delay_prediction = 0;
        self.plant_gain_min = 1.0;
        self
    }

    /// What `[design]` tells it ([`crate::design::Design::tell`];
    /// `docs/pp_itsmc_robust.md`, `docs/experiment.md`), each of
    /// [`TOLD_KEYS`] unless the file's own table sets it: the largest noise
    /// figures of q and q' over the joints; the latency in control periods
    /// for the phi cap (the delay, plus the difference estimator's lag
    /// `1/(2 pi f_c) + h/2`), rounded up; the measurement's age in control
    /// periods predicted by fix 6 up to its limit, the rest aligned by the
    /// compensator; the torque limit (one for every joint: limits that
    /// differ are refused); the model-error bound; the control period as
    /// the design period.
    pub fn tell(&mut self, telling: &Telling<'_>) -> Result<()> {
        let told = telling.told()?;
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let predicted = told.age.min(super::delay_predictor::MAX_DELAY);
        if telling.tells("sensor_sigma_q") {
            self.sensor_sigma_q = max(&told.sigma_q);
        }
        if telling.tells("sensor_sigma_qd") {
            self.sensor_sigma_qd = max(&told.sigma_qd);
        }
        if telling.tells("cap_delay") {
            self.cap_delay = (told.lag - 1e-9).ceil().max(0.0) as usize;
        }
        if telling.tells("delay_prediction") {
            self.delay_prediction = predicted;
        }
        if telling.tells("compensator_delay") {
            self.compensator_delay = told.age - self.delay_prediction.min(told.age);
        }
        if telling.tells("torque_limit") {
            self.torque_limit = match &told.torque_limit {
                None => None,
                Some(v) => {
                    let finite: Vec<f64> = v.iter().copied().filter(|l| l.is_finite()).collect();
                    match finite.first() {
                        None => None,
                        Some(&l) if finite.iter().all(|x| *x == l) && finite.len() == v.len() => {
                            Some(l)
                        }
                        _ => {
                            return Err(Error::invalid(
                                "design.torque_limit",
                                format!("{v:?}"),
                                "pp_itsmc_robust is told one torque limit for every joint; these differ",
                            ))
                        }
                    }
                }
            };
        }
        if let (Some(b), true) = (told.plant_gain_min, telling.tells("plant_gain_min")) {
            self.plant_gain_min = b;
        }
        if telling.tells("design_period") {
            rule::positive("run.dt", telling.dt())?;
            self.design_period = told.period;
        }
        Ok(())
    }
}

impl LawParams for PpItsmcRobustParams {
    /// Checks every rule for an arm of `n` joints; the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        self.paper().validate(n)?;
        rule::non_negative("leakage", self.leakage)?;
        rule::finite("leakage", self.leakage)?;
        if !(0.0..1.0).contains(&self.phi_cap) {
            return Err(Error::invalid("phi_cap", self.phi_cap, "must be in [0, 1)"));
        }
        if self.cap_delay > 1000 {
            return Err(Error::invalid(
                "cap_delay",
                self.cap_delay,
                "must be <= 1000",
            ));
        }
        if self.compensator_delay > super::saturation_compensator::MAX_DELAY {
            return Err(Error::invalid(
                "compensator_delay",
                self.compensator_delay,
                &format!("must be <= {}", super::saturation_compensator::MAX_DELAY),
            ));
        }
        if !(self.plant_gain_min > 0.0 && self.plant_gain_min <= 1.0) {
            return Err(Error::invalid(
                "plant_gain_min",
                self.plant_gain_min,
                "must be in (0, 1]",
            ));
        }
        rule::positive("design_period", self.design_period)?;
        rule::finite("design_period", self.design_period)?;
        if self.delay_prediction > super::delay_predictor::MAX_DELAY {
            return Err(Error::invalid(
                "delay_prediction",
                self.delay_prediction,
                &format!("must be <= {}", super::delay_predictor::MAX_DELAY),
            ));
        }
        // dead_band_z, sensor_sigma_q, sensor_sigma_qd, surface_offset_decay,
        // widen_recovery, prediction_bandwidth: finite and >= 0.
        self.check_rules()?;
        if let Some(l) = self.torque_limit {
            rule::positive("torque_limit", l)?;
        }
        rule::finite("implicit_horizon", self.implicit_horizon)?;
        if self.implicit_horizon < 1.0 {
            return Err(Error::invalid(
                "implicit_horizon",
                self.implicit_horizon,
                "must be >= 1 control period: the law cannot look less far ahead than the period \
                 its output is held for (docs/implicit_sta.md, I15)",
            ));
        }
        if self.implicit_horizon != 1.0
            && self.reaching_discretisation != ReachingDiscretisation::Implicit
        {
            return Err(Error::invalid(
                "implicit_horizon",
                self.implicit_horizon,
                "applies only with reaching_discretisation = \"implicit\" (the explicit law has \
                 no horizon)",
            ));
        }
        rule::finite("estimate_bandwidth", self.estimate_bandwidth)?;
        rule::non_negative("estimate_bandwidth", self.estimate_bandwidth)?;
        if self.estimate_bandwidth > 0.0
            && self.reaching_discretisation != ReachingDiscretisation::Implicit
        {
            return Err(Error::invalid(
                "estimate_bandwidth",
                self.estimate_bandwidth,
                "applies only with reaching_discretisation = \"implicit\" (the estimate enters the \
                 implicit law's prediction; docs/implicit_sta.md, I16)",
            ));
        }
        if self.floor_both_laws && self.reaching_discretisation != ReachingDiscretisation::Implicit
        {
            return Err(Error::invalid(
                "floor_both_laws",
                true,
                "applies only with reaching_discretisation = \"implicit\" (the explicit law's floor \
                 and the implicit loop's as run; docs/implicit_sta.md, I17)",
            ));
        }
        if self.reaching_discretisation == ReachingDiscretisation::Implicit {
            if self.anti_windup {
                return Err(Error::invalid(
                    "reaching_discretisation",
                    "\"implicit\"",
                    "cannot go with anti_windup = true: conditional integration freezes the explicit \
                     integrand of the next call, and the implicit step advances its integral within the \
                     call (docs/implicit_sta.md; fix 5's compensator is its anti-windup)",
                ));
            }
            if self.phi_cap == 0.0 && self.compensator_delay > 0 {
                return Err(Error::invalid(
                    "reaching_discretisation",
                    "\"implicit\"",
                    &format!(
                        "with phi_cap = 0 needs the measurement delay predicted (fix 6), but \
                         compensator_delay = {} periods are not: a delay left alone brings a gain \
                         limit back (docs/implicit_sta.md, I9); predict it with delay_prediction or \
                         keep the cap",
                        self.compensator_delay
                    ),
                ));
            }
        }
        Ok(())
    }
}
