//! Funnel control for systems of relative degree two after Berger, Ilchmann
//! and Ryan (T. Berger, A. Ilchmann, E. P. Ryan, "Funnel control of
//! nonlinear systems", Math. Control Signals Syst. 33, 151-194, 2021; their
//! survey: arXiv 2310.03449), one funnel per joint, on the same envelope
//! psi(t) (eq. 13) and band (eq. 14) as PP-ITSMC. Derivation, assumptions
//! and what could not be read of the sources: `docs/baselines.md`, section
//! `funnel`.
//!
//! The band `-delta_l psi < e < delta_u psi` is the funnel `|e - c psi| <
//! h psi` about the shifted reference `q_d + c psi(t)`, `c = (delta_u -
//! delta_l)/2`, `h = (delta_u + delta_l)/2` (`c = 0, h = 1` for Table I's
//! symmetric band), with funnel function `phi = 1 / (h psi)`:
//!
//! ```text
//! e~  = e - c psi,           e~' = e' - c psi'
//! w1  = phi e~                                       in (-1, 1)
//! w2  = phi e~' / lambda + alpha(w1^2) w1            in (-1, 1)
//! a   = -k alpha(w2^2) w2                            (u = RNEA^(q, q', a))
//! alpha(s) = 1 + kappa s / (1 - s)                  (kappa = 1: 1 / (1 - s))
//! ```
//!
//! i.e. the source's relative-degree-two controller `u = (N o alpha)(w2^2)
//! w2` with `N(s) = -k s` (the control direction is known: `M^-1 > 0`),
//! only the error and its first derivative fed back, no derivative of an
//! intermediate signal and no model of the plant beyond the nominal inverse
//! dynamics every controller of the project uses. `lambda` (1/s) carries
//! the source's implicit unit of time: `phi e'` is in 1/s, `alpha(w1^2) w1`
//! is a number, and measuring time in units of `1/lambda` is the source's
//! law on the time-scaled system, which is in the same class.
//!
//! **Exits.** Either variable reaching `+-1` is an
//! [`crate::Error::EnvelopeExit`], nothing is clamped: `w1`'s with `e`,
//! `psi` and the band of eq. 14 (the prescribed envelope); `w2`'s with
//! `v = w2`, `psi` and `e = w2 psi`, band `(-1, 1)`. The source proves that
//! neither happens in continuous time from a feasible start, `|w1(0)| < 1`
//! and `|w2(0)| < 1`; a start outside is refused at the first call. The
//! controller has no state.

use super::params::{controller_params, DeclaredRules};

use super::declared::Tuning;

use super::state::Stateless;
use super::step::{enveloped, Buffers, Inputs, Law, LawParams, Shell};
use crate::error::{Error, Result};
use crate::model::SerialChain;
use crate::performance::PerformanceFunction;

controller_params! {
    /// Funnel-control parameters; the envelope's defaults are Table I's
    /// (PP-ITSMC's psi): `k = 100 rad/s^2`, `lambda = 20 1/s`, `alpha_shape
    /// = 0.25` (with the source's `1 / (1 - s)` the paper's start is
    /// infeasible on joint 2: `docs/baselines.md`).
    pub struct FunnelParams {
        /// Input gain k of `a = -k alpha(w2^2) w2`, rad/s^2.
        k: f64 = 100.0 => positive,
        /// Time scale lambda of the derivative term `phi e~' / lambda`, 1/s.
        lambda: f64 = 20.0 => positive,
        /// Shape kappa of `alpha(s) = 1 + kappa s / (1 - s)` (`kappa = 1`: the
        /// source's standard `1 / (1 - s)`).
        alpha_shape: f64 = 0.25 => positive,
        ..envelope,
    }
}

impl LawParams for FunnelParams {
    /// Checks every rule for an arm of `n` joints; the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        self.check_rules()?;
        self.transform()?;
        super::ppc::check_envelope(
            ("psi0", &self.psi0),
            ("psi_inf", &self.psi_inf),
            ("mu", self.mu),
            n,
        )
    }
}

/// `alpha(s) = 1 + kappa s / (1 - s)`, a bijection `[0, 1) -> [1, inf)`
/// for every `kappa > 0` (the source's class); `kappa = 1` is its standard
/// `1 / (1 - s)`.
#[inline]
pub fn alpha(kappa: f64, s: f64) -> f64 {
    1.0 + kappa * s / (1.0 - s)
}

/// The funnel variables `(w1, w2)` of one joint from `e = q - q_d`, `de =
/// e'`, psi and its derivative, the band and `lambda` (no band check).
#[inline]
pub fn funnel_variables(
    e: f64,
    de: f64,
    psi: f64,
    dpsi: f64,
    (delta_l, delta_u): (f64, f64),
    lambda: f64,
    kappa: f64,
) -> (f64, f64) {
    let c = 0.5 * (delta_u - delta_l);
    let phi = 1.0 / (0.5 * (delta_u + delta_l) * psi);
    let w1 = phi * (e - c * psi);
    let w2 = phi * (de - c * dpsi) / lambda + alpha(kappa, w1 * w1) * w1;
    (w1, w2)
}

/// The funnel law and its design: the gains, psi per joint, the band.
#[derive(Debug, Clone)]
pub struct FunnelLaw {
    params: FunnelParams,
    psi: Vec<PerformanceFunction>,
}

enveloped!(FunnelLaw);

/// Funnel control of relative degree two (stateless).
pub type Funnel = Shell<FunnelLaw>;

impl Law for FunnelLaw {
    const NAME: &'static str = "funnel";
    const SUMMARY: &'static str =
        "funnel control of relative degree two (Berger, Ilchmann and Ryan 2021) on PP-ITSMC's psi(t)";
    const LABEL: &'static str = "Funnel";
    /// The logged signal blocks, one value per joint each: the two funnel
    /// variables and the gain `alpha(w2^2)`.
    const SIGNAL_BLOCKS: &'static [&'static str] = &["w1", "w2", "gain"];
    /// Near 0 the law is the PD `a = -(k phi / lambda) e' - k phi e`:
    /// `k` times kappa^2 and `lambda` times kappa move both its poles by
    /// kappa (the envelope and `alpha`'s shape are specification).
    const TUNING: &'static [Tuning] = &[
        Tuning::bandwidth("k", 2.0),
        Tuning::bandwidth("lambda", 1.0),
    ];
    type Params = FunnelParams;
    type Joint = Stateless;
    /// The signals `[w1, w2, gain]`.
    type Step = [f64; 3];
    type Work = ();

    fn design(model: &SerialChain, params: FunnelParams) -> Result<Self> {
        let psi = params.psi(model.dof())?;
        Ok(FunnelLaw { params, psi })
    }

    /// The signals of a fresh controller: w1 = w2 = 0, gain alpha(0) = 1.
    fn initial_step(&self, _i: usize) -> [f64; 3] {
        [0.0, 0.0, 1.0]
    }

    /// `a = -k alpha(w2^2) w2`.
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (steps, acc) = (b.steps, b.acc);
        let FunnelParams {
            k,
            lambda,
            alpha_shape: kappa,
            delta_l: dl,
            delta_u: du,
            ..
        } = self.params;
        let decay = PerformanceFunction::decay(self.params.mu, x.t);
        for i in 0..acc.len() {
            let e = x.q[i] - x.q_ref[i];
            let p = self.psi[i].eval_decay(decay);
            let (w1, w2) = funnel_variables(
                e,
                x.qd[i] - x.qd_ref[i],
                p.psi,
                p.dpsi,
                (dl, du),
                lambda,
                kappa,
            );
            // `!(a && b)` also catches NaN.
            if !(w1 > -1.0 && w1 < 1.0) {
                return Err(Error::EnvelopeExit {
                    joint: i + 1,
                    t: x.t,
                    e,
                    psi: p.psi,
                    v: e / p.psi,
                    delta_l: dl,
                    delta_u: du,
                });
            }
            if !(w2 > -1.0 && w2 < 1.0) {
                return Err(Error::EnvelopeExit {
                    joint: i + 1,
                    t: x.t,
                    e: w2 * p.psi,
                    psi: p.psi,
                    v: w2,
                    delta_l: 1.0,
                    delta_u: 1.0,
                });
            }
            let gain = alpha(kappa, w2 * w2);
            acc[i] = -k * gain * w2;
            steps[i] = [w1, w2, gain];
        }
        Ok(())
    }

    fn step_checked(step: &[f64; 3]) -> Option<(&'static str, f64)> {
        // The first non-finite signal, else the gain (finite).
        super::step::first_non_finite(step, Self::SIGNAL_BLOCKS, 2)
    }
}
