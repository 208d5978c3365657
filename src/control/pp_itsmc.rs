//! Prescribed-performance integral terminal sliding mode control with the
//! adaptive super-twisting reaching law (eq. 13-24, MATH.md's corrected forms):
//!
//! ```text
//! s    = Kp pi1 + integral(KI1 pi1 + KI2 [pi1']^w) + pi1'                     (eq. 20)
//! u    = -M^ ((u0 + u_ar) / xi)                                               (eq. 22)
//! u0   = xi' theta1 + xi (theta2 - q_d'' + h^) + Kp pi1' + KI1 pi1 + KI2 [pi1']^w
//! u_ar = a1 [s]^(1/2) + a2 s + integral(a3 sgn(s) + a4 s)                     (eq. 22-24)
//! ```
//!
//! Since `-M^ h^ = C^ q' + g^`, eq. 22 is `u = RNEA^(q, q', -a)` with
//! `a = (xi' theta1 + Kp pi1' + KI1 pi1 + KI2 [pi1']^w + u_ar) / xi + theta2 - q_d''`.
//! With the nominal model exact this gives `s' = -u_ar` (eq. 25 with d = 0).
//!
//! `reaching_discretisation = "implicit"` replaces the forward-Euler u_ar and
//! its integral by the implicit step of [`super::implicit_sta`]
//! (`docs/implicit_sta.md`), over the latest period.

use super::declared::{Tuning, SURFACE_STA_TUNING};
use super::params::{GainCondition, PpItsmcParams};
use super::reaching_law::{AdaptiveSuperTwisting, SurfaceStaJoint};
use super::sliding_surface::IntegralTerminalSurface;
use super::step::{enveloped, Buffers, Inputs, Law, Shell, StepValues};
use crate::error::Result;
use crate::model::SerialChain;
use crate::performance::{ErrorTransform, PerformanceFunction, TransformedError};

/// Number of logged signals per joint: s, pi1, v, psi, xi, phi, alpha1..alpha4.
pub const SIGNALS_PER_JOINT: usize = 10;

/// One joint's values of the latest call, for the logged signals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PpStep {
    pub(super) psi: f64,
    pub(super) s: f64,
    pub(super) phi: f64,
    pub(super) gains: [f64; 4],
    pub(super) tr: TransformedError,
}

impl StepValues for PpStep {
    type Values = [f64; SIGNALS_PER_JOINT];

    /// `[s, pi1, v, psi, xi, phi, alpha1..alpha4]`.
    #[inline]
    fn values(&self) -> [f64; SIGNALS_PER_JOINT] {
        let g = self.gains;
        [
            self.s,
            self.tr.pi1,
            self.tr.v,
            self.psi,
            self.tr.xi,
            self.phi,
            g[0],
            g[1],
            g[2],
            g[3],
        ]
    }
}

/// The PP-ITSMC law and its design: surface, reaching law, transformation
/// and psi per joint.
#[derive(Debug, Clone)]
pub struct PpItsmcLaw {
    params: PpItsmcParams,
    surface: IntegralTerminalSurface,
    reaching: AdaptiveSuperTwisting,
    transform: ErrorTransform,
    psi: Vec<PerformanceFunction>,
}

enveloped!(PpItsmcLaw);

/// PP-ITSMC with its state: surface and reaching-law integrals, phi per joint.
pub type PpItsmc = Shell<PpItsmcLaw>;

impl PpItsmc {
    /// The error transformation.
    pub fn transform(&self) -> &ErrorTransform {
        &self.law().transform
    }

    /// The reaching law.
    pub fn reaching_law(&self) -> &AdaptiveSuperTwisting {
        &self.law().reaching
    }

    /// The sliding surface.
    pub fn surface(&self) -> &IntegralTerminalSurface {
        &self.law().surface
    }

    /// The super-twisting gain condition of these gains.
    pub fn gain_condition(&self) -> GainCondition {
        self.params().gain_condition()
    }

    /// The transformation of the latest successful call, per joint.
    pub fn transformed_errors(&self) -> Vec<TransformedError> {
        self.steps().iter().map(|j| j.tr).collect()
    }
}

impl Law for PpItsmcLaw {
    const NAME: &'static str = "pp_itsmc";
    const SUMMARY: &'static str =
        "the paper's PP-ITSMC: prescribed performance psi(t), ITSMC on the transformed error, adaptive super-twisting (eq. 20-24)";
    const LABEL: &'static str = "PP-ITSMC";
    const SIGNAL_BLOCKS: &'static [&'static str] = &[
        "s", "pi1", "v", "psi", "xi", "phi", "alpha1", "alpha2", "alpha3", "alpha4",
    ];
    const TUNING: &'static [Tuning] = SURFACE_STA_TUNING;
    type Params = PpItsmcParams;
    type Joint = SurfaceStaJoint;
    type Step = PpStep;
    type Work = ();

    fn design(model: &SerialChain, params: PpItsmcParams) -> Result<Self> {
        let surface = params.surface()?;
        let reaching = params.reaching_law()?;
        let transform = params.transform()?;
        let psi = params.psi(model.dof())?;
        Ok(PpItsmcLaw {
            params,
            surface,
            reaching,
            transform,
            psi,
        })
    }

    fn initial(&self, i: usize) -> SurfaceStaJoint {
        SurfaceStaJoint::starting(self.params.phi0[i])
    }

    /// The signals before the first call: the initial state, psi = psi0
    /// (eq. 13 at t = 0), phi = phi0 and the reaching-law gains of phi0
    /// (eq. 23); no error has been measured yet, so s, pi1, v and xi (and the
    /// rest of the transformation) are 0.
    fn initial_step(&self, i: usize) -> PpStep {
        let phi0 = self.params.phi0[i];
        PpStep {
            psi: self.params.psi0[i],
            phi: phi0,
            gains: self.reaching.gains(phi0),
            ..Default::default()
        }
    }

    /// `a = -((xi' theta1 + Kp pi1' + KI1 pi1 + KI2 [pi1']^w + u_ar) / xi +
    /// theta2 - q_d'')` (eq. 22).
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next, steps, acc) = (b.prev, b.next, b.steps, b.acc);
        let (n, t, dt) = (acc.len(), x.t, x.dt);
        // Pass 1: the error transformation (the only step that can fail per joint).
        // Every joint's psi shares mu, hence exp(-mu t).
        let decay = PerformanceFunction::decay(self.params.mu, t);
        for i in 0..n {
            let p = self.psi[i].eval_decay(decay);
            let e = x.q[i] - x.q_ref[i];
            let de = x.qd[i] - x.qd_ref[i];
            let step = &mut steps[i];
            step.psi = p.psi;
            step.tr = self.transform.apply(i, t, e, de, p)?;
        }
        // Pass 2: surface, reaching law, acceleration command, next state.
        for i in 0..n {
            let prev = prev[i];
            let step = &mut steps[i];
            let te = step.tr;
            let how = self.params.reaching_discretisation;
            let c = prev.call(&self.surface, &self.reaching, te.pi1, te.dpi1, dt, how);
            // rate_without_ddx = Kp pi1' + integrand, with the integrand computed once.
            let num = te.dxi * te.theta1 + self.surface.kp * te.dpi1 + c.f_surface + c.u_ar;
            acc[i] = -(num / te.xi + te.theta2 - x.qdd_ref[i]);
            step.s = c.s;
            step.phi = c.phi;
            step.gains = c.gains;
            next[i] = c.next;
        }
        Ok(())
    }
}
