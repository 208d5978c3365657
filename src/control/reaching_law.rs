//! The adaptive super-twisting reaching law of eq. 22-24:
//!
//! ```text
//! u_ar = a1 [s]^(1/2) + a2 s + integral(a3 sgn(s) + a4 s)
//! a1 = a10 sqrt(phi), a2 = a20 phi, a3 = a30 phi, a4 = a40 phi^2   (eq. 23)
//! phi' = eta if |s| >= delta_s, else 0                             (eq. 24)
//! ```
//!
//! The law is discretised by forward Euler (the convention of [`super`]) or,
//! with [`ReachingDiscretisation::Implicit`], by the implicit step of
//! [`super::implicit_sta`] (`docs/implicit_sta.md`).

use serde::{Deserialize, Serialize};

use super::implicit_sta::implicit_step_horizon;
use super::{sgn, sig};
use crate::error::{rule, Result};

/// How the reaching law of eq. 22 is discretised over a control period
/// (the key `reaching_discretisation` of `pp_itsmc` and `pp_itsmc_robust`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", try_from = "String")]
pub enum ReachingDiscretisation {
    /// Forward Euler (the project's convention, [`super`]): `u_ar` from the
    /// measured s and the integral advanced with the latest call's
    /// integrand; stable on the linear loop only below
    /// `phi* = alpha20 / (alpha40 h)` ([`super::sampled_data`]).
    #[default]
    Explicit,
    /// The implicit step of [`super::implicit_sta::implicit_step`]
    /// (`docs/implicit_sta.md`, I3-I6): the terms of the law and the
    /// set-valued sign taken at the end of the period, solved in closed
    /// form; no `phi*` on the delay-free (or delay-predicted) linear loop
    /// (I8, I9, I14). The period ahead is taken as the latest period (the
    /// time since the previous call); the first call, with none, gives the
    /// explicit output (the implicit step's limit h -> 0).
    Implicit,
}

impl TryFrom<String> for ReachingDiscretisation {
    type Error = String;

    /// `"explicit"` or `"implicit"` (read as a string first, so that a value
    /// of another type is refused by the TOML reader at its key).
    fn try_from(name: String) -> std::result::Result<Self, String> {
        match name.as_str() {
            "explicit" => Ok(ReachingDiscretisation::Explicit),
            "implicit" => Ok(ReachingDiscretisation::Implicit),
            other => Err(format!(
                "unknown variant `{other}`, expected `explicit` or `implicit`"
            )),
        }
    }
}

impl ReachingDiscretisation {
    /// Whether this is the forward-Euler default (its key is then not
    /// written out, so the default leaves every file as it was).
    pub fn is_explicit(&self) -> bool {
        *self == ReachingDiscretisation::Explicit
    }
}

/// Gains of the reaching law, all > 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveSuperTwisting {
    /// a10.
    pub alpha10: f64,
    /// a20.
    pub alpha20: f64,
    /// a30.
    pub alpha30: f64,
    /// a40.
    pub alpha40: f64,
    /// Adaptation rate eta.
    pub eta: f64,
    /// Dead band delta_s of the adaptation.
    pub delta_s: f64,
}

impl AdaptiveSuperTwisting {
    /// Validates the gains.
    pub fn new(
        alpha10: f64,
        alpha20: f64,
        alpha30: f64,
        alpha40: f64,
        eta: f64,
        delta_s: f64,
    ) -> Result<Self> {
        rule::positive("alpha10", alpha10)?;
        rule::positive("alpha20", alpha20)?;
        rule::positive("alpha30", alpha30)?;
        rule::positive("alpha40", alpha40)?;
        rule::positive("eta", eta)?;
        rule::positive("delta_s", delta_s)?;
        Ok(AdaptiveSuperTwisting {
            alpha10,
            alpha20,
            alpha30,
            alpha40,
            eta,
            delta_s,
        })
    }

    /// `[a1, a2, a3, a4]` for adaptive coefficient `phi` (eq. 23).
    #[inline]
    pub fn gains(&self, phi: f64) -> [f64; 4] {
        [
            self.alpha10 * phi.sqrt(),
            self.alpha20 * phi,
            self.alpha30 * phi,
            self.alpha40 * phi * phi,
        ]
    }

    /// `u_ar` given the gains and the current value of its integral (eq. 22).
    #[inline]
    pub fn output(&self, s: f64, gains: &[f64; 4], integral: f64) -> f64 {
        gains[0] * sig(s, 0.5) + gains[1] * s + integral
    }

    /// The integrand `a3 sgn(s) + a4 s` (eq. 22).
    #[inline]
    pub fn integrand(&self, s: f64, gains: &[f64; 4]) -> f64 {
        gains[2] * sgn(s) + gains[3] * s
    }

    /// `phi'` (eq. 24).
    #[inline]
    pub fn phi_rate(&self, s: f64) -> f64 {
        if s.abs() >= self.delta_s {
            self.eta
        } else {
            0.0
        }
    }

    /// One implicit period (`docs/implicit_sta.md`, I3-I6) from `s`, the
    /// gains `g`, the integral `z` this call starts from, the period `h`,
    /// the horizon `horizon` (in periods, >= 1; 1 is I3-I6, more is I15's
    /// horizon `H = horizon h`) and a disturbance estimate `w_hat` in the
    /// prediction (0: none; I13, I16): `(u_ar, z_{k+1})`. `h = 0` (the first
    /// call) gives the explicit output and leaves the integral, the step's
    /// limit h -> 0 exactly.
    #[inline]
    pub fn implicit_output(
        &self,
        s: f64,
        gains: &[f64; 4],
        z: f64,
        h: f64,
        horizon: f64,
        w_hat: f64,
    ) -> (f64, f64) {
        if h > 0.0 {
            let st = implicit_step_horizon(s, z, h, horizon * h, gains, w_hat);
            (st.u, st.z_next)
        } else {
            (self.output(s, gains, z), z)
        }
    }
}

crate::joint_state! {
    /// One joint's state of an integral terminal surface driven by this
    /// reaching law (ITSMC-STA, PP-ITSMC): the integrals and phi used by the
    /// latest call, and that call's integrands and phi rate (the
    /// forward-Euler convention of [`super`]). `[s]` is the sliding
    /// variable's unit.
    pub struct SurfaceStaJoint {
        /// The surface integral, `integral(KI1 x + KI2 [x']^w)` (eq. 5, 20).
        i_surface: f64 = "[s]";
        /// The reaching law's integral, `integral(a3 sgn(s) + a4 s)` (eq. 22);
        /// with the implicit discretisation the value already advanced over
        /// the period ahead, `z_{k+1}` (`docs/implicit_sta.md`, I6).
        i_reach: f64 = "[s]/s";
        /// The adaptive gain phi (eq. 24).
        phi: f64 = "1", Positive;
        /// The surface integrand of the latest call.
        f_surface: f64 = "[s]/s";
        /// The reaching-law integrand of the latest call (0 with the
        /// implicit discretisation, whose integral is advanced in the call).
        f_reach: f64 = "[s]/s^2";
        /// phi' of the latest call.
        phi_rate: f64 = "1/s";
    }
}

/// One call of an integral terminal surface driven by this reaching law, on
/// the (possibly transformed) error `x, x'`: what ITSMC-STA and PP-ITSMC
/// compute alike.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceStaCall {
    /// The sliding variable s (eq. 20).
    pub s: f64,
    /// The adaptive gain phi used (eq. 24).
    pub phi: f64,
    /// The reaching-law gains of phi (eq. 23).
    pub gains: [f64; 4],
    /// The reaching law's output u_ar (eq. 22).
    pub u_ar: f64,
    /// The surface integrand `KI1 x + KI2 [x']^w`.
    pub f_surface: f64,
    /// The state the next call starts from.
    pub next: SurfaceStaJoint,
}

impl SurfaceStaJoint {
    /// The state before the first call: phi = `phi0`, integrals, integrands
    /// and phi rate 0.
    pub fn starting(phi0: f64) -> Self {
        SurfaceStaJoint {
            phi: phi0,
            ..Default::default()
        }
    }

    /// The surface integral, the reaching law's integral and phi advanced
    /// from the latest call by one forward-Euler step of `dt` (the
    /// convention of [`super`]).
    #[inline]
    pub fn advanced(&self, dt: f64) -> (f64, f64, f64) {
        (
            self.i_surface + self.f_surface * dt,
            self.i_reach + self.f_reach * dt,
            self.phi + self.phi_rate * dt,
        )
    }

    /// This call from the latest call's state `self`: the integrals and phi
    /// advanced by one forward-Euler step of `dt`, then the surface at
    /// `(x, x')`, the gains, u_ar and the next state's integrands and phi rate.
    /// With `how` implicit ([`AdaptiveSuperTwisting::implicit_output`]) the
    /// reaching law's integral `z_k` (stored already advanced, its integrand
    /// 0) is taken through the implicit step with the period `dt`, which
    /// gives `u_ar` and `z_{k+1}`.
    #[inline]
    pub fn call(
        &self,
        surface: &super::IntegralTerminalSurface,
        reaching: &AdaptiveSuperTwisting,
        x: f64,
        dx: f64,
        dt: f64,
        how: ReachingDiscretisation,
    ) -> SurfaceStaCall {
        let (i_s, i_r, phi) = self.advanced(dt);
        let s = surface.value(x, dx, i_s);
        let g = reaching.gains(phi);
        let (u_ar, i_reach, f_reach) = match how {
            ReachingDiscretisation::Explicit => {
                (reaching.output(s, &g, i_r), i_r, reaching.integrand(s, &g))
            }
            ReachingDiscretisation::Implicit => {
                let (u_ar, z_next) = reaching.implicit_output(s, &g, i_r, dt, 1.0, 0.0);
                (u_ar, z_next, 0.0)
            }
        };
        let f_s = surface.integrand(x, dx);
        SurfaceStaCall {
            s,
            phi,
            gains: g,
            u_ar,
            f_surface: f_s,
            next: SurfaceStaJoint {
                i_surface: i_s,
                i_reach,
                phi,
                f_surface: f_s,
                f_reach,
                phi_rate: reaching.phi_rate(s),
            },
        }
    }
}
