//! PP-ITSMC made to survive real sensing and actuation
//! (`docs/pp_itsmc_robust.md`): the paper's surface (eq. 20), control law
//! (eq. 22) and reaching law (eq. 23) unchanged, with six fixes, each a
//! parameter that switches it off ([`PpItsmcRobustParams`]):
//!
//! ```text
//! 1  phi' = eta 1{|s| >= delta_s,i} - lambda (phi - phi0),  phi <= c_phi x*/h,
//!    phi >= the surface loop's floor for the model-error bound b_min
//! 2  delta_s,i = max(delta_s, z sigma_s,i)                 (sensor figures)
//! 3  any |tau_j| > tau_max: f_surface = f_reach = 0, no growth of phi (anti-windup)
//! 4  s = Kp pi1 + integral(...) + pi1' + c,  c(0) = -s_raw(0),  c' = -kappa c
//! 5  saturation compensator: chi'' = -2 omega chi' - omega^2 chi + M^-1 (sat(tau) - tau);
//!    the surface is built on z = e - chi against q_d'' + chi'' (without the
//!    clamp's part), so psi~ = psi + |chi| = (1 + w) psi holds e
//! 6  delay predictor: a measurement d periods old is advanced by the nominal
//!    accelerations of the last d calls, q'' = M^-1 (sat(tau) - h^)
//! ```
//!
//! With the nominal model exact, `s' = -u_ar` holds for z whether or not a
//! torque saturates: u0 gains `c'`, and the clamp's lost acceleration enters
//! chi'' exactly as it enters q'' (`super::saturation_compensator`).

use std::sync::Arc;

use super::delay_predictor::{self as predictor, shifted};
use super::params::GainCondition;
use super::pp_itsmc_robust_params::PpItsmcRobustParams;
use super::reaching_law::AdaptiveSuperTwisting;
use super::sampled_data;
use super::saturation_compensator::{self as compensator, Discretised};
use super::sliding_surface::IntegralTerminalSurface;
use super::surface_loop::SurfaceLoop;
use super::{check_step_inputs, elapsed, indexed, Controller};
use crate::error::{Error, Result};
use crate::model::{SerialChain, Workspace};
use crate::performance::{ErrorTransform, PerformanceFunction, TransformedError};

/// Signal blocks, each one value per joint.
pub const SIGNAL_BLOCKS: [&str; 13] = [
    "s",
    "pi1",
    "v",
    "psi",
    "xi",
    "phi",
    "alpha1",
    "alpha2",
    "alpha3",
    "alpha4",
    "widen",
    "saturated",
    "delta_s",
];

/// Below this widening, psi~ counts as back at psi (0.1 %).
pub const WIDEN_RETURNED: f64 = 1e-3;

/// Number of f64 per joint in the flat state.
const FIELDS: usize = HEAD + 2 * HIST + predictor::MAX_DELAY;

/// chi's history: chi of calls k-2 .. k-MAX_DELAY (k-1's is `chi` itself).
const HIST: usize = compensator::MAX_DELAY - 1;

/// One joint's controller state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct JointState {
    i_surface: f64,
    i_reach: f64,
    phi: f64,
    f_surface: f64,
    f_reach: f64,
    phi_rate: f64,
    /// The surface offset c (fix 4).
    offset: f64,
    /// The widening w (fix 5): psi~ = psi + w psi_inf, w psi_inf >= |chi|,
    /// rising only while a torque saturates.
    widen: f64,
    /// 1 if the latest torque exceeded the limit on this joint.
    saturated: f64,
    /// Largest w so far.
    widen_peak: f64,
    /// Time of the latest saturated call (-1: never).
    t_saturated: f64,
    /// Time of the latest call with w > WIDEN_RETURNED (-1: never).
    t_widened: f64,
    /// The compensator's chi (fix 5), rad.
    chi: f64,
    /// chi', rad/s.
    chid: f64,
    /// The acceleration the latest call's clamp took away, M^-1 (sat(tau) - tau)_i.
    da: f64,
    /// Stated return time: seconds from the latest saturated call within
    /// which w falls below WIDEN_RETURNED for good (0: never saturated).
    return_bound: f64,
    /// chi, chi' and time of the first call after the latest clamp, from
    /// which chi is unforced.
    chi_a: f64,
    chid_a: f64,
    t_a: f64,
    /// The low-passed nominal acceleration (fix 6): the bias the plant does
    /// not follow, removed from the prediction.
    acc_mean: f64,
    /// chi and chi' of the calls before the latest, newest first.
    chi_hist: [f64; HIST],
    chid_hist: [f64; HIST],
    /// The nominal acceleration M^-1 (sat(tau) - h^) of the latest calls,
    /// newest first (fix 6).
    acc_hist: [f64; predictor::MAX_DELAY],
}

impl JointState {
    fn fields(&self) -> [f64; FIELDS] {
        let head = [
            self.i_surface,
            self.i_reach,
            self.phi,
            self.f_surface,
            self.f_reach,
            self.phi_rate,
            self.offset,
            self.widen,
            self.saturated,
            self.widen_peak,
            self.t_saturated,
            self.t_widened,
            self.chi,
            self.chid,
            self.da,
            self.return_bound,
            self.chi_a,
            self.chid_a,
            self.t_a,
            self.acc_mean,
        ];
        let mut out = [0.0; FIELDS];
        out[..HEAD].copy_from_slice(&head);
        out[HEAD..HEAD + HIST].copy_from_slice(&self.chi_hist);
        out[HEAD + HIST..HEAD + 2 * HIST].copy_from_slice(&self.chid_hist);
        out[HEAD + 2 * HIST..].copy_from_slice(&self.acc_hist);
        out
    }

    fn from_fields(f: [f64; FIELDS]) -> Self {
        JointState {
            i_surface: f[0],
            i_reach: f[1],
            phi: f[2],
            f_surface: f[3],
            f_reach: f[4],
            phi_rate: f[5],
            offset: f[6],
            widen: f[7],
            saturated: f[8],
            widen_peak: f[9],
            t_saturated: f[10],
            t_widened: f[11],
            chi: f[12],
            chid: f[13],
            da: f[14],
            return_bound: f[15],
            chi_a: f[16],
            chid_a: f[17],
            t_a: f[18],
            acc_mean: f[19],
            chi_hist: std::array::from_fn(|k| f[HEAD + k]),
            chid_hist: std::array::from_fn(|k| f[HEAD + HIST + k]),
            acc_hist: std::array::from_fn(|k| f[HEAD + 2 * HIST + k]),
        }
    }

    fn initial(phi: f64) -> Self {
        JointState {
            phi,
            t_saturated: -1.0,
            t_widened: -1.0,
            t_a: -1.0,
            ..Default::default()
        }
    }
}

/// The named fields before the history blocks.
const HEAD: usize = 20;

const FIELD_NAMES: [&str; FIELDS] = [
    "i_surface",
    "i_reach",
    "phi",
    "f_surface",
    "f_reach",
    "phi_rate",
    "offset",
    "widen",
    "saturated",
    "widen_peak",
    "t_saturated",
    "t_widened",
    "chi",
    "chid",
    "da",
    "return_bound",
    "chi_a",
    "chid_a",
    "t_a",
    "acc_mean",
    "chi_hist[0]",
    "chi_hist[1]",
    "chi_hist[2]",
    "chid_hist[0]",
    "chid_hist[1]",
    "chid_hist[2]",
    "acc_hist[0]",
    "acc_hist[1]",
    "acc_hist[2]",
    "acc_hist[3]",
];

/// phi's lower bound per joint (fix 1c): with `plant_gain_min` b_min < 1,
/// phi0 raised to the lower edge of the stable band of the delay-free
/// sampled surface loop for b_min at `design_period`, searched between the
/// smallest phi0 and the delay-free fast loop's limit (times `phi_cap` when
/// the cap is on); an `Err` naming `plant_gain_min` when no phi there is
/// stable. A cap lowered by a delay below the floor wins at run time.
fn phi_floor(p: &PpItsmcRobustParams) -> Result<Vec<f64>> {
    if p.plant_gain_min >= 1.0 {
        return Ok(p.phi0.clone());
    }
    let h = p.design_period;
    let lo = p.phi0.iter().copied().fold(f64::INFINITY, f64::min);
    let free = sampled_data::critical_x(p.alpha20, p.alpha40, 0) / h;
    let hi = if p.phi_cap > 0.0 {
        p.phi_cap * free
    } else {
        free
    };
    let lp = SurfaceLoop {
        kp: p.kp,
        alpha20: p.alpha20,
        alpha40: p.alpha40,
        h,
        plant_gain: p.plant_gain_min,
        delay: 0,
        predicted: false,
        bandwidth: 0.0,
    };
    let bands = if hi > lo {
        lp.stable_phi(lo, hi, 200)
    } else {
        Vec::new()
    };
    let Some(&(floor, _)) = bands.first() else {
        return Err(Error::invalid(
            "plant_gain_min",
            p.plant_gain_min,
            &format!(
                "leaves no phi in [{lo}, {hi}] at which the sampled surface loop (period {h} s) \
                 is stable: the plant may be too much heavier than the model for these gains"
            ),
        ));
    };
    Ok(p.phi0.iter().map(|&x| x.max(floor)).collect())
}

/// One joint's values of the latest call, for the logged signals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct JointStep {
    psi: f64,
    s: f64,
    phi: f64,
    gains: [f64; 4],
    tr: TransformedError,
    widen: f64,
    saturated: f64,
    /// chi and chi' used at this call, and the anchor of the unforced decay (fix 5).
    chi: f64,
    chid: f64,
    anchor: (f64, f64, f64),
    return_bound: f64,
    /// q_d'' + the compensator's known chi''.
    qdd_r: f64,
}

/// How the widening of the latest run went, per joint (fix 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WideningReport {
    /// Largest widening w (psi~ = (1 + w) psi).
    pub peak: f64,
    /// Time of the latest saturated call, s (`None`: never saturated).
    pub last_saturated: Option<f64>,
    /// Time of the latest call with w > [`WIDEN_RETURNED`] (`None`: never widened).
    pub last_widened: Option<f64>,
    /// Whether w is back below [`WIDEN_RETURNED`] at the latest call.
    pub returned: bool,
    /// Stated return time, s after `last_saturated`: w stays below
    /// [`WIDEN_RETURNED`] from then on if no torque saturates again
    /// ([`compensator::return_time_bound`] of chi, chi' after the last clamp).
    pub return_bound: f64,
}

/// PP-ITSMC with the robust fixes.
#[derive(Debug, Clone)]
pub struct PpItsmcRobust {
    model: Arc<SerialChain>,
    params: PpItsmcRobustParams,
    surface: IntegralTerminalSurface,
    reaching: AdaptiveSuperTwisting,
    transform: ErrorTransform,
    psi: Vec<PerformanceFunction>,
    /// The dead band of each joint (fix 2).
    delta_s: Vec<f64>,
    /// x* = phi* h of the sampled loop for `cap_delay` (fix 1b).
    critical_x: f64,
    /// phi's lower bound per joint: phi0, raised to the floor of
    /// `plant_gain_min` (fix 1c); also the value leakage returns to.
    phi_low: Vec<f64>,
    // State.
    has_prev: bool,
    t_prev: f64,
    joints: Vec<JointState>,
    last: Vec<JointStep>,
    // Scratch.
    joints_next: Vec<JointState>,
    last_next: Vec<JointStep>,
    acc: Vec<f64>,
    /// The state the law acts on: the measurement, or its prediction (fix 6).
    q_now: Vec<f64>,
    qd_now: Vec<f64>,
    out: Vec<f64>,
    ws: Workspace,
    /// M^(q) and the lost torque / acceleration while a torque saturates.
    mass: nalgebra::DMatrix<f64>,
    lost: nalgebra::DVector<f64>,
    /// The compensator's discretisation for the latest period (fix 5).
    disc_cache: Option<(f64, Discretised)>,
}

impl PpItsmcRobust {
    /// Builds the controller on the nominal `model`, refusing invalid parameters.
    pub fn new(model: Arc<SerialChain>, params: PpItsmcRobustParams) -> Result<Self> {
        let n = model.dof();
        params.validate(n)?;
        let p = &params;
        let surface = IntegralTerminalSurface::new(p.kp, p.ki1, p.ki2, p.w)?;
        let reaching = AdaptiveSuperTwisting::new(
            p.alpha10, p.alpha20, p.alpha30, p.alpha40, p.eta, p.delta_s,
        )?;
        let transform = ErrorTransform::new(p.delta_l, p.delta_u)?;
        let psi = (0..n)
            .map(|i| PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu))
            .collect::<Result<Vec<_>>>()?;
        let r0 = sampled_data::r0(p.delta_l, p.delta_u);
        let delta_s = p
            .psi_inf
            .iter()
            .map(|&pi| {
                let sig = sampled_data::sigma_s(p.kp, r0, pi, p.sensor_sigma_q, p.sensor_sigma_qd);
                p.delta_s.max(p.dead_band_z * sig)
            })
            .collect();
        let critical_x = if p.phi_cap > 0.0 {
            sampled_data::critical_x(p.alpha20, p.alpha40, p.cap_delay)
        } else {
            f64::INFINITY
        };
        let phi_low = phi_floor(p)?;
        let joints = phi_low
            .iter()
            .map(|&phi| JointState::initial(phi))
            .collect();
        Ok(PpItsmcRobust {
            model,
            surface,
            reaching,
            transform,
            psi,
            delta_s,
            critical_x,
            phi_low,
            has_prev: false,
            t_prev: 0.0,
            joints,
            last: vec![JointStep::default(); n],
            joints_next: vec![JointState::default(); n],
            last_next: vec![JointStep::default(); n],
            acc: vec![0.0; n],
            q_now: vec![0.0; n],
            qd_now: vec![0.0; n],
            out: vec![0.0; n],
            ws: Workspace::new(n),
            mass: nalgebra::DMatrix::zeros(n, n),
            lost: nalgebra::DVector::zeros(n),
            disc_cache: None,
            params,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &PpItsmcRobustParams {
        &self.params
    }

    /// The nominal model.
    pub fn model(&self) -> &Arc<SerialChain> {
        &self.model
    }

    /// The performance function psi of joint `i` (0-based), unwidened.
    pub fn performance(&self, i: usize) -> &PerformanceFunction {
        &self.psi[i]
    }

    /// The dead band of each joint (fix 2).
    pub fn dead_band(&self) -> &[f64] {
        &self.delta_s
    }

    /// phi's lower bound per joint (fix 1c): phi0, or the floor of
    /// `plant_gain_min` where that is higher.
    pub fn phi_low(&self) -> &[f64] {
        &self.phi_low
    }

    /// `x* = phi* h` of the sampled loop (infinite with the cap off).
    pub fn critical_x(&self) -> f64 {
        self.critical_x
    }

    /// The paper's super-twisting gain condition of these gains.
    pub fn gain_condition(&self) -> GainCondition {
        self.params.paper().gain_condition()
    }

    /// One block of the latest signals (in [`SIGNAL_BLOCKS`] order), one value per joint.
    pub fn signal_block(&self, block: usize) -> Vec<f64> {
        let n = self.dof();
        let mut all = vec![0.0; SIGNAL_BLOCKS.len() * n];
        self.signals_into(&mut all);
        all[block * n..(block + 1) * n].to_vec()
    }

    /// The widening so far, per joint.
    pub fn widening(&self) -> Vec<WideningReport> {
        self.joints
            .iter()
            .map(|j| WideningReport {
                peak: j.widen_peak,
                last_saturated: (j.t_saturated >= 0.0).then_some(j.t_saturated),
                last_widened: (j.t_widened >= 0.0).then_some(j.t_widened),
                returned: j.widen <= WIDEN_RETURNED,
                return_bound: j.return_bound,
            })
            .collect()
    }
}

impl Controller for PpItsmcRobust {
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
        let p = &self.params;
        let decay = PerformanceFunction::decay(p.mu, t);
        // Fix 5: the compensator runs when it has a clamp to compensate.
        let omega = p.widen_recovery;
        let compensate = omega > 0.0 && p.torque_limit.is_some();
        // The discretisation depends on dt only: computed again when it changes.
        let disc = if !compensate {
            None
        } else if let Some((h, d)) = self.disc_cache.filter(|(h, _)| *h == dt) {
            debug_assert_eq!(h, dt);
            Some(d)
        } else {
            let d = Discretised::new(omega, dt);
            self.disc_cache = Some((dt, d));
            Some(d)
        };
        let kappa = p.surface_offset_decay;
        let offset_decay = if kappa > 0.0 {
            (-kappa * dt).exp()
        } else {
            1.0
        };
        let phi_max = if dt > 0.0 && p.phi_cap > 0.0 {
            p.phi_cap * self.critical_x / dt
        } else {
            f64::INFINITY
        };
        // Fix 6: the measurement advanced over the delay it is told.
        let dp = p.delay_prediction;
        let (q, qd) = if dp > 0 {
            for i in 0..n {
                let acc = &self.joints[i].acc_hist[..dp];
                (self.q_now[i], self.qd_now[i]) = predictor::predict(q[i], qd[i], acc, dt);
            }
            (&self.q_now[..], &self.qd_now[..])
        } else {
            (q, qd)
        };
        // Pass 1: the compensator (fix 5) and the transformation of z = e - chi.
        // The latest call was clamped: chi is unforced from this call on
        // unless this one is clamped too.
        let after_clamp = self.has_prev
            && self
                .joints
                .first()
                .is_some_and(|j| j.t_saturated == self.t_prev);
        // Every joint shares the anchor time: e^{-omega (t - t_a)} once.
        let t_a = self.joints.first().map_or(-1.0, |j| j.t_a);
        let exp_a = if compensate && !after_clamp && t_a >= 0.0 {
            (-omega * (t - t_a)).exp()
        } else {
            1.0
        };
        for i in 0..n {
            let prev = &self.joints[i];
            let p0 = self.psi[i].eval_decay(decay);
            let step = &mut self.last_next[i];
            let (chi, chid, qdd_r) = if let Some(disc) = &disc {
                let (chi, chid) = disc.step(prev.chi, prev.chid, prev.da);
                (
                    chi,
                    chid,
                    qdd_ref[i] + compensator::homogeneous_acceleration(omega, chi, chid),
                )
            } else {
                (0.0, 0.0, qdd_ref[i])
            };
            // The widening bounds |chi| and never rises while nothing clamps.
            let (widen_abs, anchor, bound) = if !compensate {
                (0.0, (0.0, 0.0, -1.0), 0.0)
            } else if after_clamp {
                let tol = WIDEN_RETURNED * p.psi_inf[i];
                let bound =
                    (t - prev.t_saturated) + compensator::return_time_bound(omega, chi, chid, tol);
                (
                    compensator::envelope_after(omega, chi, chid, 0.0),
                    (chi, chid, t),
                    bound,
                )
            } else if prev.t_a >= 0.0 {
                let g = compensator::envelope_after_exp(
                    omega,
                    prev.chi_a,
                    prev.chid_a,
                    t - prev.t_a,
                    exp_a,
                );
                (
                    g.min(prev.widen * p.psi_inf[i]),
                    (prev.chi_a, prev.chid_a, prev.t_a),
                    prev.return_bound,
                )
            } else {
                (chi.abs(), (0.0, 0.0, -1.0), prev.return_bound)
            };
            // The measured e is d periods old: so is the chi it is compensated by.
            let d = p.compensator_delay;
            let (chi_m, chid_m) = match d {
                0 => (chi, chid),
                1 => (prev.chi, prev.chid),
                _ => (prev.chi_hist[d - 2], prev.chid_hist[d - 2]),
            };
            let e = q[i] - q_ref[i] - chi_m;
            let de = qd[i] - qd_ref[i] - chid_m;
            step.psi = p0.psi + widen_abs;
            step.widen = widen_abs / p.psi_inf[i];
            step.chi = chi;
            step.chid = chid;
            step.anchor = anchor;
            step.return_bound = bound;
            step.qdd_r = qdd_r;
            step.tr = self.transform.apply(i, t, e, de, p0)?;
        }
        // Pass 2: surface, reaching law, acceleration command.
        let first = !self.has_prev;
        for i in 0..n {
            let prev = self.joints[i];
            let step = &mut self.last_next[i];
            let te = step.tr;
            let i_s = prev.i_surface + prev.f_surface * dt;
            let i_r = prev.i_reach + prev.f_reach * dt;
            let mut phi = prev.phi + prev.phi_rate * dt;
            if p.leakage > 0.0 {
                phi = phi.max(self.phi_low[i]);
            }
            phi = phi.min(phi_max);
            let raw = self.surface.value(te.pi1, te.dpi1, i_s);
            let c = if first {
                if p.zero_initial_surface {
                    -raw
                } else {
                    0.0
                }
            } else {
                prev.offset * offset_decay
            };
            let s = raw + c;
            let g = self.reaching.gains(phi);
            let u_ar = self.reaching.output(s, &g, i_r);
            let f_s = self.surface.integrand(te.pi1, te.dpi1);
            let num = te.dxi * te.theta1 + self.surface.kp * te.dpi1 + f_s - kappa * c + u_ar;
            self.acc[i] = -(num / te.xi + te.theta2 - step.qdd_r);
            step.s = s;
            step.phi = phi;
            step.gains = g;
            let grow = if s.abs() >= self.delta_s[i] {
                p.eta
            } else {
                0.0
            };
            self.joints_next[i] = JointState {
                i_surface: i_s,
                i_reach: i_r,
                phi,
                f_surface: f_s,
                f_reach: self.reaching.integrand(s, &g),
                phi_rate: grow - p.leakage * (phi - self.phi_low[i]),
                offset: c,
                widen: step.widen,
                saturated: 0.0,
                widen_peak: prev.widen_peak.max(step.widen),
                t_saturated: prev.t_saturated,
                t_widened: if step.widen > WIDEN_RETURNED {
                    t
                } else {
                    prev.t_widened
                },
                chi: step.chi,
                chid: step.chid,
                da: 0.0,
                return_bound: step.return_bound,
                chi_a: step.anchor.0,
                chid_a: step.anchor.1,
                t_a: step.anchor.2,
                chi_hist: shifted(&prev.chi_hist, prev.chi),
                chid_hist: shifted(&prev.chid_hist, prev.chid),
                acc_hist: shifted(&prev.acc_hist, self.acc[i]),
                acc_mean: prev.acc_mean,
            };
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
                name: "tau (PP-ITSMC robust output)".into(),
                index: i,
                value: self.out[i],
            });
        }
        // Saturation (fixes 3 and 5).
        if let Some(lim) = p.torque_limit {
            let any = self.out.iter().any(|x| x.abs() > lim);
            for (i, j) in self.joints_next.iter_mut().enumerate() {
                if self.out[i].abs() > lim {
                    j.saturated = 1.0;
                }
                if any {
                    // Every joint's integrals and phi wait while any torque
                    // is clamped (the clamp acts on all joints through M^).
                    j.t_saturated = t;
                    if p.anti_windup {
                        j.f_surface = 0.0;
                        j.f_reach = 0.0;
                        j.phi_rate = j.phi_rate.min(0.0);
                    }
                }
                self.last_next[i].saturated = j.saturated;
            }
            if any && (compensate || dp > 0) {
                // The acceleration the clamp takes away, through the nominal
                // M^(q): it drives every joint's chi (M^ couples them).
                self.model
                    .mass_matrix_into(&mut self.ws, q, self.mass.as_mut_slice());
                for (l, &x) in self.lost.iter_mut().zip(&self.out) {
                    *l = x.clamp(-lim, lim) - x;
                }
                let chol = self.mass.clone().cholesky().ok_or_else(|| {
                    Error::invalid(
                        "M^(q) (PP-ITSMC robust compensator)",
                        0.0,
                        "is not positive definite",
                    )
                })?;
                chol.solve_mut(&mut self.lost);
                for (j, &da) in self.joints_next.iter_mut().zip(self.lost.iter()) {
                    if compensate {
                        j.da = da;
                    }
                    // The nominal acceleration the clamped torque produces.
                    j.acc_hist[0] += da;
                }
            }
        }
        // Fix 6: the prediction uses the acceleration's part above the bias
        // the plant does not follow (its low-passed value, bandwidth wb).
        if dp > 0 {
            let wb = p.prediction_bandwidth;
            let beta = if wb > 0.0 {
                1.0 - (-wb * dt).exp()
            } else {
                0.0
            };
            for (j, prev) in self.joints_next.iter_mut().zip(&self.joints) {
                let a = j.acc_hist[0];
                j.acc_mean = prev.acc_mean + beta * (a - prev.acc_mean);
                j.acc_hist[0] = a - j.acc_mean;
            }
        }
        for (i, (j, step)) in self.joints_next.iter().zip(&self.last_next).enumerate() {
            let values = j.fields();
            // x * 0 is NaN for an infinite or NaN x, 0 otherwise: one
            // branch-free pass instead of a test per field.
            let poisoned = values.iter().fold(step.s * 0.0, |acc, x| acc + x * 0.0);
            if !poisoned.is_finite() {
                let (name, value) = std::iter::once(("s", step.s))
                    .chain(FIELD_NAMES.into_iter().zip(values))
                    .find(|(_, x)| !x.is_finite())
                    .unwrap_or(("s", step.s));
                return Err(Error::NonFinite {
                    name: format!("PP-ITSMC robust state {name} (joint {})", i + 1),
                    index: i,
                    value,
                });
            }
        }
        tau.copy_from_slice(&self.out);
        std::mem::swap(&mut self.joints, &mut self.joints_next);
        std::mem::swap(&mut self.last, &mut self.last_next);
        self.has_prev = true;
        self.t_prev = t;
        Ok(())
    }

    fn reset(&mut self) {
        self.has_prev = false;
        self.t_prev = 0.0;
        for (j, &phi) in self.joints.iter_mut().zip(&self.phi_low) {
            *j = JointState::initial(phi);
        }
        self.last.fill(JointStep::default());
    }

    /// `[has_prev, t_prev]`, then per field block of n: `i_surface, i_reach,
    /// phi, f_surface, f_reach, phi_rate, offset, widen, saturated,
    /// widen_peak, t_saturated, t_widened`.
    fn state_len(&self) -> usize {
        <Self as super::Registered>::state_len_for(self.dof())
    }

    fn state_into(&self, out: &mut [f64]) {
        let n = self.dof();
        out[0] = if self.has_prev { 1.0 } else { 0.0 };
        out[1] = self.t_prev;
        for (i, j) in self.joints.iter().enumerate() {
            for (k, x) in j.fields().into_iter().enumerate() {
                out[2 + k * n + i] = x;
            }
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
        let at = |k: usize, i: usize| state[2 + k * n + i];
        for i in 0..n {
            if at(2, i) <= 0.0 {
                return Err(Error::invalid(
                    &format!("state phi[{i}]"),
                    at(2, i),
                    "must be > 0",
                ));
            }
            if at(7, i) < 0.0 {
                return Err(Error::invalid(
                    &format!("state widen[{i}]"),
                    at(7, i),
                    "must be >= 0",
                ));
            }
            if at(8, i) != 0.0 && at(8, i) != 1.0 {
                return Err(Error::invalid(
                    &format!("state saturated[{i}]"),
                    at(8, i),
                    "must be 0 or 1",
                ));
            }
        }
        self.has_prev = state[0] == 1.0;
        self.t_prev = state[1];
        for (i, j) in self.joints.iter_mut().enumerate() {
            *j = JointState::from_fields(std::array::from_fn(|k| at(k, i)));
        }
        Ok(())
    }

    fn signal_names(&self) -> Vec<String> {
        let n = self.dof();
        let mut names = Vec::with_capacity(SIGNAL_BLOCKS.len() * n);
        for (b, prefix) in [
            "s",
            "pi1_",
            "v",
            "psi",
            "xi",
            "phi",
            "alpha1_",
            "alpha2_",
            "alpha3_",
            "alpha4_",
            "widen",
            "saturated",
            "delta_s",
        ]
        .into_iter()
        .enumerate()
        {
            debug_assert!(prefix.starts_with(SIGNAL_BLOCKS[b]));
            names.extend(indexed(prefix, n));
        }
        names
    }

    fn signal_blocks(&self) -> &'static [&'static str] {
        <Self as super::Registered>::SIGNAL_BLOCKS
    }

    fn signals_into(&self, out: &mut [f64]) {
        let n = self.dof();
        for (i, j) in self.last.iter().enumerate() {
            let g = j.gains;
            let vals = [
                j.s,
                j.tr.pi1,
                j.tr.v,
                j.psi,
                j.tr.xi,
                j.phi,
                g[0],
                g[1],
                g[2],
                g[3],
                j.widen,
                j.saturated,
                self.delta_s[i],
            ];
            for (block, x) in vals.into_iter().enumerate() {
                out[block * n + i] = x;
            }
        }
    }
}

impl super::Registered for PpItsmcRobust {
    const NAME: &'static str = "pp_itsmc_robust";
    const SUMMARY: &'static str =
        "PP-ITSMC for real sensing and actuation: leaky, capped adaptation, dead band from the sensors, anti-windup, s(0) = 0, envelope widening under saturation, delay prediction";
    type Params = PpItsmcRobustParams;

    fn validate(params: &PpItsmcRobustParams, n: usize) -> Result<()> {
        params.validate(n)
    }

    fn build(model: Arc<SerialChain>, params: PpItsmcRobustParams) -> Result<Self> {
        PpItsmcRobust::new(model, params)
    }

    fn params(&self) -> &PpItsmcRobustParams {
        &self.params
    }

    fn state_len_for(n: usize) -> usize {
        2 + FIELDS * n
    }

    const SIGNAL_BLOCKS: &'static [&'static str] = &SIGNAL_BLOCKS;
}
