//! Approximation-free prescribed-performance control after Bechlioulis and
//! Rovithakis (C. P. Bechlioulis, G. A. Rovithakis, "A low-complexity global
//! approximation-free control scheme with prescribed performance for unknown
//! pure feedback systems", Automatica 50(4), 1217-1226, 2014), for the arm
//! written as the pure-feedback chain `x1 = q`, `x2 = q'`, one per joint, on
//! the same position envelope psi(t) (eq. 13) and band (eq. 14) as PP-ITSMC.
//! Derivation, assumptions and what could not be read of the source:
//! `docs/baselines.md`, section `ppc`.
//!
//! ```text
//! xi1    = (q - q_d) / psi(t)               in (-delta_l, delta_u)
//! eps1   = ln((delta_l + xi1) / (delta_u - xi1))
//! alpha1 = -k1 eps1                         (the virtual velocity, rad/s)
//! xi2    = (q' - alpha1) / rho2(t)          in (-1, 1)
//! eps2   = ln((1 + xi2) / (1 - xi2))
//! a      = -k2 eps2                         (u = RNEA^(q, q', a))
//! rho2(t) = (rho2_0 - rho2_inf) exp(-mu2 t) + rho2_inf
//! ```
//!
//! Each step only maps a normalised error through the logarithm: no
//! derivative of `alpha1`, no reference velocity or acceleration fed
//! forward, no division by the transformation's Jacobian (the earlier `ppc`
//! of this project divided its feedback by `xi = d pi1 / de`, which made it
//! a feedback linearisation of the transformed error and removed the
//! high-gain robustness the approximation-free scheme has near the band's
//! edge: here the feedback grows without bound as `xi1 -> delta_u` or
//! `xi2 -> 1`, whatever the unknown dynamics).
//!
//! **Departure from the source.** The source's input is the plant's own
//! torque; the project's controllers all command an acceleration `a`
//! through the nominal inverse dynamics `u = RNEA^(q, q', a)`, and so does
//! this one. What the law sees is then the residual system
//! `q'' = B(q) a + d(t, q, q')` with `B = M^-1 M^` (the identity when the
//! model is exact) and `d` everything the nominal model misses; the
//! source's controllability assumption is `B + B^T > 0`. No model of `d` is
//! used (no estimate, no approximator).
//!
//! **Exits.** An error outside either envelope is an
//! [`crate::Error::EnvelopeExit`] and nothing is clamped: the position
//! envelope's with `e = q - q_d`, `psi`, `v = xi1` and the band; the
//! velocity envelope's with `e = q' - alpha1` (rad/s), `psi = rho2`,
//! `v = xi2` and the band `(-1, 1)`. The source's "global" property is that
//! `rho2(0)` may be chosen after the initial state (any `rho2_0 > |q'(0) -
//! alpha1(0)|`); here it is a parameter, and an initial state outside it is
//! refused at the first call. The controller has no state.

use super::declared::Tuning;

use super::params::{controller_params, DeclaredRules};
use super::state::Stateless;
use super::step::{enveloped, Buffers, Inputs, Law, LawParams, Shell};
use crate::error::{check_len, rule, Error, Result};
use crate::model::SerialChain;
use crate::performance::PerformanceFunction;

controller_params! {
    /// AF-PPC parameters. The position envelope's defaults are Table I's
    /// (PP-ITSMC's psi); the velocity envelope is this controller's own:
    /// `k1 = 1 rad/s`, `k2 = 100 rad/s^2`; `rho2` from 4 to 0.2 rad/s at
    /// `mu2 = 10`.
    pub struct PpcParams {
        /// Gain k1 of the virtual velocity `alpha1 = -k1 eps1`, rad/s.
        k1: f64 = 1.0 => positive,
        /// Gain k2 of the command `a = -k2 eps2`, rad/s^2.
        k2: f64 = 100.0 => positive,
        ..envelope,
        /// rho2(0) per joint, the velocity envelope at t = 0, rad/s.
        rho2_0: Vec<f64> = vec![4.0, 4.0, 4.0],
        /// rho2(inf) per joint, rad/s.
        rho2_inf: Vec<f64> = vec![0.2, 0.2, 0.2],
        /// Decay rate of rho2, 1/s.
        mu2: f64 = 10.0,
    }
}

/// Checks one exponential envelope's keys for `n` joints: lengths, every
/// value > 0, `start[i] > limit[i]`, a rate > 0; the error names the key
/// (also `funnel`'s psi).
pub(super) fn check_envelope(
    (start_key, start): (&str, &[f64]),
    (limit_key, limit): (&str, &[f64]),
    (rate_key, rate): (&str, f64),
    n: usize,
) -> Result<()> {
    rule::positive(rate_key, rate)?;
    check_len(start_key, start, n)?;
    check_len(limit_key, limit, n)?;
    for i in 0..n {
        rule::positive(&format!("{limit_key}[{i}]"), limit[i])?;
        rule::positive(&format!("{start_key}[{i}]"), start[i])?;
        if start[i] <= limit[i] {
            return Err(Error::invalid(
                &format!("{start_key}[{i}]"),
                start[i],
                &format!("must be > {limit_key}[{i}] = {}", limit[i]),
            ));
        }
    }
    Ok(())
}

impl LawParams for PpcParams {
    /// Checks every rule for an arm of `n` joints; the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        self.check_rules()?;
        self.transform()?;
        check_envelope(
            ("psi0", &self.psi0),
            ("psi_inf", &self.psi_inf),
            ("mu", self.mu),
            n,
        )?;
        check_envelope(
            ("rho2_0", &self.rho2_0),
            ("rho2_inf", &self.rho2_inf),
            ("mu2", self.mu2),
            n,
        )
    }
}

/// `ln((lo + x) / (hi - x))`, the inverse of the source's transformation
/// `T: R -> (-lo, hi)` (for `lo = hi = 1`, `ln((1 + x) / (1 - x)) = 2
/// artanh(x)`), or `None` outside `(-lo, hi)` (a NaN `x` too).
#[inline]
pub fn transformed(x: f64, lo: f64, hi: f64) -> Option<f64> {
    // `!(a && b)` also catches a NaN `x`.
    if !(x > -lo && x < hi) {
        return None;
    }
    Some(((lo + x) / (hi - x)).ln())
}

/// `d eps / d x = 1 / (lo + x) + 1 / (hi - x)` of [`transformed`] (> 0 in
/// the band: the map is strictly increasing).
#[inline]
pub fn transformed_slope(x: f64, lo: f64, hi: f64) -> f64 {
    1.0 / (lo + x) + 1.0 / (hi - x)
}

/// The AF-PPC law and its design: the gains, psi and rho2 per joint.
#[derive(Debug, Clone)]
pub struct PpcLaw {
    params: PpcParams,
    psi: Vec<PerformanceFunction>,
    rho2: Vec<PerformanceFunction>,
}

enveloped!(PpcLaw);

/// Approximation-free prescribed-performance control (stateless).
pub type Ppc = Shell<PpcLaw>;

impl Ppc {
    /// The velocity envelope rho2 of joint `i` (0-based).
    pub fn velocity_envelope(&self, i: usize) -> &PerformanceFunction {
        &self.law().rho2[i]
    }
}

impl Law for PpcLaw {
    const NAME: &'static str = "ppc";
    const SUMMARY: &'static str =
        "approximation-free prescribed-performance control (Bechlioulis and Rovithakis, Automatica 2014) on PP-ITSMC's psi(t), no sliding mode";
    const LABEL: &'static str = "PPC";
    /// The logged signal blocks, one value per joint each.
    const SIGNAL_BLOCKS: &'static [&'static str] =
        &["xi1", "eps1", "alpha1", "xi2", "eps2", "rho2"];
    /// Both gains times kappa: the linearised loops' poles, `2 k1 / psi`
    /// (outer) and `2 k2 / rho2` (inner), move by kappa.
    const TUNING: &'static [Tuning] = &[Tuning::bandwidth("k1", 1.0), Tuning::bandwidth("k2", 1.0)];
    type Params = PpcParams;
    type Joint = Stateless;
    /// The signals `[xi1, eps1, alpha1, xi2, eps2, rho2]`.
    type Step = [f64; 6];
    type Work = ();

    fn design(model: &SerialChain, params: PpcParams) -> Result<Self> {
        let n = model.dof();
        let psi = params.psi(n)?;
        let rho2 = (0..n)
            .map(|i| PerformanceFunction::new(params.rho2_0[i], params.rho2_inf[i], params.mu2))
            .collect::<Result<Vec<_>>>()?;
        Ok(PpcLaw { params, psi, rho2 })
    }

    /// The signals of a fresh controller: rho2 = rho2(0), the rest 0.
    fn initial_step(&self, i: usize) -> [f64; 6] {
        [0.0, 0.0, 0.0, 0.0, 0.0, self.rho2[i].psi0()]
    }

    /// `a = -k2 ln((1 + xi2)/(1 - xi2))`, `xi2 = (q' + k1 eps1) / rho2`.
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (steps, acc) = (b.steps, b.acc);
        let PpcParams {
            k1,
            k2,
            delta_l: dl,
            delta_u: du,
            ..
        } = self.params;
        let decay = PerformanceFunction::decay(self.params.mu, x.t);
        let decay2 = PerformanceFunction::decay(self.params.mu2, x.t);
        for i in 0..acc.len() {
            let e = x.q[i] - x.q_ref[i];
            let psi = self.psi[i].eval_decay(decay).psi;
            let xi1 = e / psi;
            let eps1 = transformed(xi1, dl, du).ok_or_else(|| Error::EnvelopeExit {
                joint: i + 1,
                t: x.t,
                e,
                psi,
                v: xi1,
                delta_l: dl,
                delta_u: du,
            })?;
            let alpha1 = -k1 * eps1;
            let rho2 = self.rho2[i].eval_decay(decay2).psi;
            let e2 = x.qd[i] - alpha1;
            let xi2 = e2 / rho2;
            let eps2 = transformed(xi2, 1.0, 1.0).ok_or_else(|| Error::EnvelopeExit {
                joint: i + 1,
                t: x.t,
                e: e2,
                psi: rho2,
                v: xi2,
                delta_l: 1.0,
                delta_u: 1.0,
            })?;
            acc[i] = -k2 * eps2;
            steps[i] = [xi1, eps1, alpha1, xi2, eps2, rho2];
        }
        Ok(())
    }

    fn step_checked(step: &[f64; 6]) -> Option<(&'static str, f64)> {
        // The first non-finite signal, else eps2 (finite).
        super::step::first_non_finite(step, Self::SIGNAL_BLOCKS, 4)
    }
}
