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

use std::sync::Arc;

use super::params::{GainCondition, PpItsmcParams};
use super::reaching_law::AdaptiveSuperTwisting;
use super::sliding_surface::IntegralTerminalSurface;
use super::{check_step_inputs, elapsed, indexed, Controller};
use crate::error::{Error, Result};
use crate::model::{SerialChain, Workspace};
use crate::performance::{ErrorTransform, PerformanceFunction, TransformedError};

/// Number of logged signals per joint: s, pi1, v, psi, xi, phi, alpha1..alpha4.
pub const SIGNALS_PER_JOINT: usize = 10;

/// Blocks of `PpItsmc::next`.
const NEXT_BLOCKS: usize = 11;

/// PP-ITSMC with its state: surface and reaching-law integrals, phi per joint.
#[derive(Debug, Clone)]
pub struct PpItsmc {
    model: Arc<SerialChain>,
    params: PpItsmcParams,
    surface: IntegralTerminalSurface,
    reaching: AdaptiveSuperTwisting,
    transform: ErrorTransform,
    psi: Vec<PerformanceFunction>,
    // State (see `state_into` for the flat layout).
    has_prev: bool,
    t_prev: f64,
    i_surface: Vec<f64>,
    i_reach: Vec<f64>,
    phi: Vec<f64>,
    f_surface: Vec<f64>,
    f_reach: Vec<f64>,
    phi_rate: Vec<f64>,
    // Latest signals, joint-major blocks: [s.., pi1.., v.., psi.., xi.., phi.., a1.., a2.., a3.., a4..].
    signals: Vec<f64>,
    // Scratch.
    tr: Vec<TransformedError>,
    tr_next: Vec<TransformedError>,
    // This call's values, joint-major blocks:
    // [psi.., s.., phi.., i_s.., i_r.., f_s.., f_r.., a1.., a2.., a3.., a4..].
    next: Vec<f64>,
    acc: Vec<f64>,
    out: Vec<f64>,
    ws: Workspace,
}

impl PpItsmc {
    /// Builds the controller on the nominal `model`, refusing invalid parameters.
    pub fn new(model: Arc<SerialChain>, params: PpItsmcParams) -> Result<Self> {
        let n = model.dof();
        params.validate(n)?;
        let surface = IntegralTerminalSurface::new(params.kp, params.ki1, params.ki2, params.w)?;
        let reaching = AdaptiveSuperTwisting::new(
            params.alpha10,
            params.alpha20,
            params.alpha30,
            params.alpha40,
            params.eta,
            params.delta_s,
        )?;
        let transform = ErrorTransform::new(params.delta_l, params.delta_u)?;
        let psi = (0..n)
            .map(|i| PerformanceFunction::new(params.psi0[i], params.psi_inf[i], params.mu))
            .collect::<Result<Vec<_>>>()?;
        let phi = params.phi0.clone();
        Ok(PpItsmc {
            model,
            surface,
            reaching,
            transform,
            psi,
            has_prev: false,
            t_prev: 0.0,
            i_surface: vec![0.0; n],
            i_reach: vec![0.0; n],
            phi,
            f_surface: vec![0.0; n],
            f_reach: vec![0.0; n],
            phi_rate: vec![0.0; n],
            signals: vec![0.0; SIGNALS_PER_JOINT * n],
            tr: vec![TransformedError::default(); n],
            tr_next: vec![TransformedError::default(); n],
            next: vec![0.0; NEXT_BLOCKS * n],
            acc: vec![0.0; n],
            out: vec![0.0; n],
            ws: Workspace::new(n),
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PpItsmcParams {
        &self.params
    }

    /// The nominal model.
    pub fn model(&self) -> &Arc<SerialChain> {
        &self.model
    }

    /// The performance function of joint `i` (0-based).
    pub fn performance(&self, i: usize) -> &PerformanceFunction {
        &self.psi[i]
    }

    /// The error transformation.
    pub fn transform(&self) -> &ErrorTransform {
        &self.transform
    }

    /// The reaching law.
    pub fn reaching_law(&self) -> &AdaptiveSuperTwisting {
        &self.reaching
    }

    /// The sliding surface.
    pub fn surface(&self) -> &IntegralTerminalSurface {
        &self.surface
    }

    /// The super-twisting gain condition of these gains.
    pub fn gain_condition(&self) -> GainCondition {
        self.params.gain_condition()
    }

    /// The transformation of the latest successful call, per joint.
    pub fn transformed_errors(&self) -> &[TransformedError] {
        &self.tr
    }

    /// One block of the latest signals (0 = s, 1 = pi1, 2 = v, 3 = psi, 4 = xi,
    /// 5 = phi, 6..=9 = alpha1..alpha4), one value per joint.
    pub fn signal(&self, block: usize) -> &[f64] {
        let n = self.dof();
        &self.signals[block * n..(block + 1) * n]
    }
}

impl Controller for PpItsmc {
    fn dof(&self) -> usize {
        self.model.dof()
    }

    fn torque_into(
        &mut self,
        t: f64,
        q: &[f64],
        qd: &[f64],
        q_ref: &[f64],
        qd_ref: &[f64],
        qdd_ref: &[f64],
        tau: &mut [f64],
    ) -> Result<()> {
        let n = self.dof();
        check_step_inputs(
            n,
            t,
            [
                ("q", q),
                ("qd", qd),
                ("q_ref", q_ref),
                ("qd_ref", qd_ref),
                ("qdd_ref", qdd_ref),
            ],
            tau.len(),
        )?;
        let dt = elapsed(self.has_prev, self.t_prev, t)?;
        // Pass 1: the error transformation (the only step that can fail per joint).
        // Every joint's psi shares mu, hence exp(-mu t).
        let decay = PerformanceFunction::decay(self.params.mu, t);
        for i in 0..n {
            let p = self.psi[i].eval_decay(decay);
            let e = q[i] - q_ref[i];
            let de = qd[i] - qd_ref[i];
            self.next[i] = p.psi;
            self.tr_next[i] = self.transform.apply(i, t, e, de, p)?;
        }
        // Pass 2: surface, reaching law, acceleration command.
        for i in 0..n {
            let te = self.tr_next[i];
            let i_s = self.i_surface[i] + self.f_surface[i] * dt;
            let i_r = self.i_reach[i] + self.f_reach[i] * dt;
            let phi = self.phi[i] + self.phi_rate[i] * dt;
            let s = self.surface.value(te.pi1, te.dpi1, i_s);
            let g = self.reaching.gains(phi);
            let u_ar = self.reaching.output(s, &g, i_r);
            // rate_without_ddx = Kp pi1' + integrand, with the integrand computed once.
            let f_s = self.surface.integrand(te.pi1, te.dpi1);
            let num = te.dxi * te.theta1 + self.surface.kp * te.dpi1 + f_s + u_ar;
            self.acc[i] = -(num / te.xi + te.theta2 - qdd_ref[i]);
            let next = &mut self.next;
            next[n + i] = s;
            next[2 * n + i] = phi;
            next[3 * n + i] = i_s;
            next[4 * n + i] = i_r;
            next[5 * n + i] = f_s;
            next[6 * n + i] = self.reaching.integrand(s, &g);
            for (k, gk) in g.into_iter().enumerate() {
                next[(7 + k) * n + i] = gk;
            }
        }
        self.model.rnea_into(
            &mut self.ws,
            q,
            Some(qd),
            Some(&self.acc),
            true,
            &mut self.out,
        );
        if let Some(i) = self.out.iter().position(|x| !x.is_finite()) {
            return Err(Error::NonFinite {
                name: "tau (PP-ITSMC output)".into(),
                index: i,
                value: self.out[i],
            });
        }
        // The new state must be finite too (set_state refuses anything else).
        if let Some(k) = self.next[n..7 * n].iter().position(|x| !x.is_finite()) {
            return Err(Error::NonFinite {
                name: "PP-ITSMC state [s, phi, i_surface, i_reach, f_surface, f_reach]".into(),
                index: k,
                value: self.next[n + k],
            });
        }
        tau.copy_from_slice(&self.out);
        // Commit: integrals and phi advanced, then this call's integrands stored.
        for i in 0..n {
            let te = self.tr_next[i];
            let psi = self.next[i];
            let s = self.next[n + i];
            let phi = self.next[2 * n + i];
            self.i_surface[i] = self.next[3 * n + i];
            self.i_reach[i] = self.next[4 * n + i];
            self.phi[i] = phi;
            let g = [
                self.next[7 * n + i],
                self.next[8 * n + i],
                self.next[9 * n + i],
                self.next[10 * n + i],
            ];
            self.f_surface[i] = self.next[5 * n + i];
            self.f_reach[i] = self.next[6 * n + i];
            self.phi_rate[i] = self.reaching.phi_rate(s);
            let sig = &mut self.signals;
            for (block, value) in [s, te.pi1, te.v, psi, te.xi, phi, g[0], g[1], g[2], g[3]]
                .into_iter()
                .enumerate()
            {
                sig[block * n + i] = value;
            }
            self.tr[i] = te;
        }
        self.has_prev = true;
        self.t_prev = t;
        Ok(())
    }

    fn reset(&mut self) {
        self.has_prev = false;
        self.t_prev = 0.0;
        for v in [
            &mut self.i_surface,
            &mut self.i_reach,
            &mut self.f_surface,
            &mut self.f_reach,
            &mut self.phi_rate,
            &mut self.signals,
        ] {
            v.iter_mut().for_each(|x| *x = 0.0);
        }
        self.phi.copy_from_slice(&self.params.phi0);
        self.tr
            .iter_mut()
            .for_each(|x| *x = TransformedError::default());
    }

    /// `[has_prev, t_prev, i_surface (n), i_reach (n), phi (n), f_surface (n),
    /// f_reach (n), phi_rate (n)]`.
    fn state_len(&self) -> usize {
        2 + 6 * self.dof()
    }

    fn state_into(&self, out: &mut [f64]) {
        let n = self.dof();
        out[0] = if self.has_prev { 1.0 } else { 0.0 };
        out[1] = self.t_prev;
        for (k, v) in [
            &self.i_surface,
            &self.i_reach,
            &self.phi,
            &self.f_surface,
            &self.f_reach,
            &self.phi_rate,
        ]
        .into_iter()
        .enumerate()
        {
            out[2 + k * n..2 + (k + 1) * n].copy_from_slice(v);
        }
    }

    fn set_state(&mut self, state: &[f64]) -> Result<()> {
        let n = self.dof();
        if state.len() != self.state_len() {
            return Err(Error::StateLength {
                expected: self.state_len(),
                got: state.len(),
            });
        }
        crate::error::check_finite("state", state)?;
        if state[0] != 0.0 && state[0] != 1.0 {
            return Err(Error::invalid(
                "state[0] (has_prev)",
                state[0],
                "must be 0 or 1",
            ));
        }
        if let Some(k) = state[2 + 2 * n..2 + 3 * n].iter().position(|&p| p < 0.0) {
            return Err(Error::invalid(
                &format!("state phi[{k}]"),
                state[2 + 2 * n + k],
                "must be >= 0",
            ));
        }
        self.has_prev = state[0] == 1.0;
        self.t_prev = state[1];
        for (k, v) in [
            &mut self.i_surface,
            &mut self.i_reach,
            &mut self.phi,
            &mut self.f_surface,
            &mut self.f_reach,
            &mut self.phi_rate,
        ]
        .into_iter()
        .enumerate()
        {
            v.copy_from_slice(&state[2 + k * n..2 + (k + 1) * n]);
        }
        Ok(())
    }

    fn signal_names(&self) -> Vec<String> {
        let n = self.dof();
        let mut names: Vec<String> = Vec::with_capacity(SIGNALS_PER_JOINT * n);
        names.extend(indexed("s", n));
        names.extend(indexed("pi1_", n));
        names.extend(indexed("v", n));
        names.extend(indexed("psi", n));
        names.extend(indexed("xi", n));
        names.extend(indexed("phi", n));
        for a in ["alpha1_", "alpha2_", "alpha3_", "alpha4_"] {
            names.extend(indexed(a, n));
        }
        names
    }

    fn signal_blocks(&self) -> &'static [&'static str] {
        &[
            "s", "pi1", "v", "psi", "xi", "phi", "alpha1", "alpha2", "alpha3", "alpha4",
        ]
    }

    fn signals_into(&self, out: &mut [f64]) {
        out[..self.signals.len()].copy_from_slice(&self.signals);
    }
}
