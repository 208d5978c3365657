//! An adaptive super-twisting controller whose gains also decrease, after
//! Shtessel, Taleb and Plestan (Y. Shtessel, M. Taleb, F. Plestan, "A novel
//! adaptive-gain supertwisting sliding mode controller: methodology and
//! application", Automatica 48(5), 759-769, 2012, eq. 9-11), on a linear
//! sliding surface and the nominal model:
//!
//! ```text
//! e = q - q_d,   s = e' + lambda e
//! u     = M^ (q_d'' - lambda e' - u_sta) + C^ q' + g^
//! u_sta = alpha [s]^(1/2) + nu,   nu' = beta sgn(s)              (eq. 9)
//! alpha' = omega sqrt(gamma / 2) sgn(|s| - mu)   if alpha > alpha_m
//!        = eta                                    if alpha <= alpha_m   (eq. 10)
//! beta   = 2 eps alpha                                           (eq. 11)
//! ```
//!
//! The gain grows while `|s|` is outside the band `mu` and shrinks inside
//! it, down to `alpha_m`; PP-ITSMC's phi (eq. 24) only ever grows. `sgn(0) =
//! 0`, so `|s| = mu` exactly holds alpha.
//!
//! **What it promises.** With the nominal model exact,
//! `s' = e'' + lambda e' = -u_sta`: the closed loop in `s` is the
//! super-twisting algorithm `s' = -alpha [s]^(1/2) - nu`, `nu' = beta sgn(s)`
//! with the gains above. alpha, beta and nu follow the discrete-time
//! convention of [`super`] (forward Euler with the previous call's rates). A
//! step that would take alpha to zero or below (possible only when one step's
//! decrease `omega sqrt(gamma/2) dt` exceeds `alpha_m`) is refused with an
//! error naming the gains, not clamped.

use super::declared::Tuning;
use super::params::controller_params;

use super::step::{Buffers, Inputs, Law, LawParams, Shell};
use super::{sgn, sig};
use crate::error::{Error, Result};
use crate::model::SerialChain;

controller_params! {
    /// Parameters of the gain-decreasing adaptive super-twisting controller;
    /// by default `lambda = 20` (the paper's Kp), `alpha0 = 10`, `beta(0) =
    /// 30` (PP-ITSMC's alpha10 and alpha30 at phi = 1: `eps = 1.5`),
    /// `alpha_m = 1`, `omega = 20, gamma = 2` (alpha moves at 20 per s), `mu
    /// = 0.01` (PP-ITSMC's delta_s), `eta = 1`.
    pub struct AstaStpParams {
        /// Surface slope lambda, 1/s.
        lambda: f64 = 20.0 => positive,
        /// alpha(0), the same for every joint.
        alpha0: f64 = 10.0 => positive,
        /// Floor alpha_m below which alpha grows at the rate eta (eq. 10).
        alpha_m: f64 = 1.0 => positive,
        /// omega of eq. 10 (alpha changes at omega sqrt(gamma / 2)).
        omega: f64 = 20.0 => positive,
        /// gamma of eq. 10.
        gamma: f64 = 2.0 => positive,
        /// Band mu of eq. 10: alpha grows while `|s| > mu`, shrinks while `|s| < mu`.
        mu: f64 = 0.01 => positive,
        /// eps of eq. 11 (`beta = 2 eps alpha`).
        eps: f64 = 1.5 => positive,
        /// Growth rate eta of alpha at or below alpha_m (eq. 10).
        eta: f64 = 1.0 => positive,
    }
}

/// Valid when the rules declared on its keys hold.
impl LawParams for AstaStpParams {}

impl AstaStpParams {
    /// `alpha'` for sliding variable `s` at gain `alpha` (eq. 10).
    #[inline]
    pub fn alpha_rate(&self, s: f64, alpha: f64) -> f64 {
        if alpha > self.alpha_m {
            self.omega * (0.5 * self.gamma).sqrt() * sgn(s.abs() - self.mu)
        } else {
            self.eta
        }
    }

    /// `beta = 2 eps alpha` (eq. 11).
    #[inline]
    pub fn beta(&self, alpha: f64) -> f64 {
        2.0 * self.eps * alpha
    }
}

crate::joint_state! {
    /// One joint's ASTA-STP state: alpha and nu used by the latest call, and
    /// that call's rates.
    pub struct AstaStpJoint {
        /// The gain alpha (eq. 10).
        alpha: f64 = "rad^(1/2)/s^(3/2)", Positive;
        /// The integral term nu (eq. 9).
        nu: f64 = "rad/s^2";
        /// alpha' of the latest call.
        alpha_rate: f64 = "rad^(1/2)/s^(5/2)";
        /// nu' = beta sgn(s) of the latest call.
        nu_rate: f64 = "rad/s^3";
    }
}

/// The gain-decreasing adaptive super-twisting controller with its state.
pub type AstaStp = Shell<AstaStpParams>;

/// The law's design is its parameters (the gains).
impl Law for AstaStpParams {
    const NAME: &'static str = "asta_stp";
    const SUMMARY: &'static str =
        "adaptive super-twisting whose gains also decrease (Shtessel, Taleb and Plestan 2012)";
    const LABEL: &'static str = "ASTA-STP";
    /// The logged signal blocks, one value per joint each.
    const SIGNAL_BLOCKS: &'static [&'static str] = &["s", "alpha", "beta"];
    const TUNING: &'static [Tuning] = &[
        Tuning::bandwidth("lambda", 1.0),
        Tuning::robustness("alpha0", 0.5),
        Tuning::robustness("alpha_m", 0.5),
        Tuning::robustness("eps", 0.5),
    ];
    type Params = AstaStpParams;
    type Joint = AstaStpJoint;
    /// The signals `[s, alpha, beta]`.
    type Step = [f64; 3];
    type Work = ();

    fn design(_model: &SerialChain, params: AstaStpParams) -> Result<Self> {
        Ok(params)
    }

    fn initial(&self, _i: usize) -> AstaStpJoint {
        AstaStpJoint {
            alpha: self.alpha0,
            ..Default::default()
        }
    }

    /// The signals of a fresh controller show the initial state: s = 0,
    /// alpha = alpha0, beta = 2 eps alpha0.
    fn initial_step(&self, _i: usize) -> [f64; 3] {
        let p = self;
        [0.0, p.alpha0, p.beta(p.alpha0)]
    }

    /// `a = q_d'' - lambda e' - u_sta` (eq. 9-11).
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next, steps, acc) = (b.prev, b.next, b.steps, b.acc);
        let (p, dt) = (self, x.dt);
        for i in 0..acc.len() {
            let alpha = prev[i].alpha + prev[i].alpha_rate * dt;
            let nu = prev[i].nu + prev[i].nu_rate * dt;
            if alpha <= 0.0 {
                return Err(Error::invalid(
                    &format!("asta_stp alpha (joint {})", i + 1),
                    alpha,
                    &format!(
                        "fell to <= 0 in one step of {dt} s: the decrease omega*sqrt(gamma/2)*dt = {} \
                         exceeds alpha_m = {}; lower omega or gamma, or raise alpha_m",
                        p.omega * (0.5 * p.gamma).sqrt() * dt,
                        p.alpha_m
                    ),
                ));
            }
            let e = x.q[i] - x.q_ref[i];
            let de = x.qd[i] - x.qd_ref[i];
            let s = de + p.lambda * e;
            let beta = p.beta(alpha);
            let u_sta = alpha * sig(s, 0.5) + nu;
            acc[i] = x.qdd_ref[i] - p.lambda * de - u_sta;
            next[i] = AstaStpJoint {
                alpha,
                nu,
                alpha_rate: p.alpha_rate(s, alpha),
                nu_rate: beta * sgn(s),
            };
            steps[i] = [s, alpha, beta];
        }
        Ok(())
    }
}
