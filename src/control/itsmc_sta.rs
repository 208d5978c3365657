//! The paper's ITSMC sliding surface (eq. 5) driven by PP-ITSMC's adaptive
//! super-twisting reaching law (eq. 22-24), without the performance envelope:
//! the controller that isolates what the envelope adds.
//!
//! ```text
//! e    = q - q_d
//! s    = Kp e + integral(KI1 e + KI2 [e']^w) + e'                      (eq. 5)
//! u    = M^ (q_d'' - Kp e' - KI1 e - KI2 [e']^w - u_ar) + C^ q' + g^
//! u_ar = a1 [s]^(1/2) + a2 s + integral(a3 sgn(s) + a4 s)              (eq. 22)
//! a1 = a10 sqrt(phi), a2 = a20 phi, a3 = a30 phi, a4 = a40 phi^2       (eq. 23)
//! phi' = eta if |s| >= delta_s, else 0                                 (eq. 24)
//! ```
//!
//! This is eq. 9 with its switching term `(delta + gamma) sgn(s)` replaced by
//! `u_ar`, i.e. PP-ITSMC's eq. 22 with `pi1 = e`, `xi = 1`, `xi' = theta1 =
//! theta2 = 0`. With the nominal model exact the plant's acceleration is the
//! commanded one and `s' = e'' + Kp e' + KI1 e + KI2 [e']^w = -u_ar`
//! (PP-ITSMC's eq. 25 with `d = 0`).
//!
//! **Matched to PP-ITSMC in e-units** (`matched`, issue #19). PP-ITSMC's
//! surface is in transformed-error units: near the band's centre `v_c =
//! (delta_u - delta_l)/2` and once psi has settled (`psi' = 0`), `pi1 =
//! xi_c (e - v_c psi_inf)` to first order with `xi_c = 2 / ((delta_l +
//! delta_u) psi_inf)` (200 /rad for Table I), so `s_pp = xi_c s_e` and
//! PP-ITSMC's dead band `|s_pp| < delta_s` is `|s_e| < delta_s / xi_c` in
//! e-units: 200 times narrower than the same number read in e-units. Its
//! whole law at that point is this one with
//!
//! ```text
//! delta_s -> delta_s / xi_c,  KI2 -> KI2 xi_c^(w - 1),
//! alpha10 -> alpha10 / sqrt(xi_c),  alpha30 -> alpha30 / xi_c     (Kp, KI1, alpha20, alpha40, eta as they are)
//! ```
//!
//! (derivation: `docs/baselines.md`, section `itsmc_sta`). `matched =
//! "all"` (the default) reads `delta_s`, `ki2`, `alpha10`, `alpha30` in
//! PP-ITSMC's units and applies all four, per joint, with PP-ITSMC's
//! envelope figures `psi_inf`, `delta_l`, `delta_u` (Table I's by default);
//! `"dead_band"` maps only `delta_s`; `"none"` reads every value in this
//! controller's own units (the law before the matching). Defaults: Table I's
//! surface and reaching-law gains (`kp, ki1, ki2, w = 20, 0.02, 0.01, 0.5`;
//! `eta, delta_s, alpha10..alpha40 = 30, 0.01, 10, 10, 30, 200`; `phi0 =
//! 1`). Integrals and phi follow the discrete-time convention of [`super`].

use super::declared::{Tuning, SURFACE_STA_TUNING};
use serde::{Deserialize, Serialize};

use super::params::controller_params;
use super::reaching_law::{AdaptiveSuperTwisting, ReachingDiscretisation, SurfaceStaJoint};
use super::sliding_surface::IntegralTerminalSurface;
use super::step::{Buffers, Inputs, Law, LawParams, Shell};
use crate::error::{check_len, rule, Error, Result};
use crate::model::SerialChain;
use crate::performance::ErrorTransform;

/// Which values are read in PP-ITSMC's transformed-error units and mapped
/// to e-units (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Matching {
    /// Every value in this controller's own units (no mapping).
    None,
    /// `delta_s` only: `delta_s / xi_c`.
    DeadBand,
    /// `delta_s`, `ki2`, `alpha10`, `alpha30`: PP-ITSMC's law at the band's
    /// centre once psi has settled.
    All,
}

controller_params! {
    /// ITSMC-STA parameters (Table I's values by default).
    pub struct ItsmcStaParams {
        ..surface,
        ..reaching,
        /// Which values are PP-ITSMC's, mapped to e-units by `xi_c`.
        matched: Matching = Matching::All,
        /// PP-ITSMC's psi(inf) per joint, rad, the matching's `xi_c` (unused
        /// with `matched = "none"`).
        psi_inf: Vec<f64> = vec![0.005, 0.005, 0.005],
        /// PP-ITSMC's lower band factor delta_l (eq. 14), for `xi_c`.
        delta_l: f64 = 1.0,
        /// PP-ITSMC's upper band factor delta_u (eq. 14), for `xi_c`.
        delta_u: f64 = 1.0,
    }
}

impl LawParams for ItsmcStaParams {
    /// Checks every rule for an arm of `n` joints; the error names the parameter.
    fn validate(&self, n: usize) -> Result<()> {
        self.surface_at(1.0)?;
        self.reaching_law_at(1.0)?;
        check_len("phi0", &self.phi0, n)?;
        for (i, &p) in self.phi0.iter().enumerate() {
            rule::positive(&format!("phi0[{i}]"), p)?;
        }
        ErrorTransform::new(self.delta_l, self.delta_u)?;
        check_len("psi_inf", &self.psi_inf, n)?;
        for (i, &p) in self.psi_inf.iter().enumerate() {
            rule::positive(&format!("psi_inf[{i}]"), p)?;
        }
        // The mapped values must stay valid (finite, > 0) too.
        for i in 0..n {
            let xi = self.xi_c(i);
            if !xi.is_finite() {
                return Err(Error::invalid(
                    &format!("psi_inf[{i}]"),
                    self.psi_inf[i],
                    "too small: the matching's xi_c = 2 / ((delta_l + delta_u) psi_inf) overflows",
                ));
            }
            self.surface_at(xi)?;
            self.reaching_law_at(xi)?;
        }
        Ok(())
    }
}

impl ItsmcStaParams {
    /// `xi_c = 2 / ((delta_l + delta_u) psi_inf[i])`, PP-ITSMC's `d pi1 /
    /// de` at the band's centre once psi has settled, for joint `i`; 1 (no
    /// mapping) with `matched = "none"`.
    pub fn xi_c(&self, i: usize) -> f64 {
        match self.matched {
            Matching::None => 1.0,
            _ => 2.0 / ((self.delta_l + self.delta_u) * self.psi_inf[i]),
        }
    }

    /// The surface of a joint whose `xi_c` is `xi`: `KI2 xi^(w - 1)` with
    /// `matched = "all"`.
    fn surface_at(&self, xi: f64) -> Result<IntegralTerminalSurface> {
        let ki2 = match self.matched {
            Matching::All => self.ki2 * xi.powf(self.w - 1.0),
            _ => self.ki2,
        };
        IntegralTerminalSurface::new(self.kp, self.ki1, ki2, self.w)
    }

    /// The reaching law of a joint whose `xi_c` is `xi`: `delta_s / xi`
    /// unless `matched = "none"`; `alpha10 / sqrt(xi)`, `alpha30 / xi` with
    /// `matched = "all"`.
    fn reaching_law_at(&self, xi: f64) -> Result<AdaptiveSuperTwisting> {
        let (alpha10, alpha30) = match self.matched {
            Matching::All => (self.alpha10 / xi.sqrt(), self.alpha30 / xi),
            _ => (self.alpha10, self.alpha30),
        };
        AdaptiveSuperTwisting::new(
            alpha10,
            self.alpha20,
            alpha30,
            self.alpha40,
            self.eta,
            self.delta_s / xi,
        )
    }
}

/// The ITSMC-STA law and its design: the surface and the reaching law of
/// each joint (the same for every joint unless matched to per-joint psi_inf).
#[derive(Debug, Clone)]
pub struct ItsmcStaLaw {
    params: ItsmcStaParams,
    surface: Vec<IntegralTerminalSurface>,
    reaching: Vec<AdaptiveSuperTwisting>,
}

/// ITSMC-STA with its state: surface and reaching-law integrals, phi per
/// joint (PP-ITSMC's layout).
pub type ItsmcSta = Shell<ItsmcStaLaw>;

impl ItsmcSta {
    /// The reaching law of joint `i` (0-based), in e-units (mapped).
    pub fn reaching_law(&self, i: usize) -> &AdaptiveSuperTwisting {
        &self.law().reaching[i]
    }

    /// The sliding surface of joint `i` (0-based), in e-units (mapped).
    pub fn surface(&self, i: usize) -> &IntegralTerminalSurface {
        &self.law().surface[i]
    }
}

impl Law for ItsmcStaLaw {
    const NAME: &'static str = "itsmc_sta";
    const SUMMARY: &'static str =
        "the paper's ITSMC surface (eq. 5) with PP-ITSMC's adaptive super-twisting reaching law, no envelope";
    const LABEL: &'static str = "ITSMC-STA";
    /// The logged signal blocks: s, phi, alpha1..alpha4.
    const SIGNAL_BLOCKS: &'static [&'static str] =
        &["s", "phi", "alpha1", "alpha2", "alpha3", "alpha4"];
    const TUNING: &'static [Tuning] = SURFACE_STA_TUNING;
    type Params = ItsmcStaParams;
    type Joint = SurfaceStaJoint;
    /// The signals `[s, phi, alpha1..alpha4]`.
    type Step = [f64; 6];
    type Work = ();

    fn design(model: &SerialChain, params: ItsmcStaParams) -> Result<Self> {
        let n = model.dof();
        Ok(ItsmcStaLaw {
            surface: (0..n)
                .map(|i| params.surface_at(params.xi_c(i)))
                .collect::<Result<_>>()?,
            reaching: (0..n)
                .map(|i| params.reaching_law_at(params.xi_c(i)))
                .collect::<Result<_>>()?,
            params,
        })
    }

    fn initial(&self, i: usize) -> SurfaceStaJoint {
        SurfaceStaJoint::starting(self.params.phi0[i])
    }

    /// The signals of a fresh controller show the initial state: s = 0,
    /// phi = phi0 and the gains of phi0 (as PP-ITSMC's).
    fn initial_step(&self, i: usize) -> [f64; 6] {
        let phi = self.params.phi0[i];
        let g = self.reaching[i].gains(phi);
        [0.0, phi, g[0], g[1], g[2], g[3]]
    }

    /// `a = q_d'' - Kp e' - KI1 e - KI2 [e']^w - u_ar` (eq. 9 with u_ar of eq. 22).
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next, steps, acc) = (b.prev, b.next, b.steps, b.acc);
        let explicit = ReachingDiscretisation::Explicit;
        for i in 0..acc.len() {
            let e = x.q[i] - x.q_ref[i];
            let de = x.qd[i] - x.qd_ref[i];
            let c = prev[i].call(&self.surface[i], &self.reaching[i], e, de, x.dt, explicit);
            acc[i] = x.qdd_ref[i] - (self.surface[i].kp * de + c.f_surface) - c.u_ar;
            next[i] = c.next;
            let g = c.gains;
            steps[i] = [c.s, c.phi, g[0], g[1], g[2], g[3]];
        }
        Ok(())
    }
}
