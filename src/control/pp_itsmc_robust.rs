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
//!
//! The law comes in three parts, as a model and its data do in Pinocchio:
//!
//! - the design [`RobustLaw`] (immutable, shared by every copy: the
//!   parameters, the paper's surface, reaching law, transformation and psi,
//!   and one stage per fix with what it derives from the parameters);
//! - the state [`RobustJoint`] per joint (what `state()`/`set_state()` and
//!   the in-step callback save and restore);
//! - the workspace [`RobustWork`] (scratch: the prediction, M^ and the lost
//!   torque, the compensator's discretisation for the latest period).
//!
//! Each fix is one stage, switched by one parameter and the identity when
//! off (`tests/pp_itsmc_robust_stages.rs`):
//!
//! | fix | stage | off |
//! |---|---|---|
//! | 1a leakage | [`leakage::Leakage`] | `leakage = 0` |
//! | 1b cap, 1c floor | [`phi_bounds::PhiBounds`] | `phi_cap = 0`, `plant_gain_min = 1` |
//! | 2 dead band | [`dead_band::DeadBand`] | `dead_band_z = 0` |
//! | 3 anti-windup | [`anti_windup::AntiWindup`] | `anti_windup = false` |
//! | 4 s(0) = 0 | [`surface_offset::SurfaceOffset`] | `zero_initial_surface = false` |
//! | 5 compensator | [`compensator::Compensator`] | `widen_recovery = 0` or no `torque_limit` |
//! | 6 predictor | [`predictor::Predictor`] | `delay_prediction = 0` |
//!
//! `reaching_discretisation = "implicit"` takes the reaching law through
//! the implicit step of [`super::implicit_sta`] instead of forward Euler
//! (`docs/implicit_sta.md`); it needs no cap (`phi_cap = 0`), keeps the
//! floor of fix 1c (computed on the implicit surface loop) and needs the
//! delay predicted (fix 6).

pub mod anti_windup;
pub mod dead_band;
pub mod leakage;
pub mod phi_bounds;
pub mod surface_offset;

use nalgebra::{DMatrix, DVector};

use self::anti_windup::AntiWindup;
use self::dead_band::DeadBand;
use self::leakage::Leakage;
use self::phi_bounds::PhiBounds;
use self::surface_offset::SurfaceOffset;
use super::declared::Ablation;
use super::delay_predictor::{self as predictor, shifted, Predictor};
use super::implicit_sta;
use super::params::GainCondition;
use super::pp_itsmc::{PpStep, SIGNALS_PER_JOINT};
use super::pp_itsmc_robust_params::{PpItsmcRobustParams, TOLD_KEYS};
use super::reaching_law::{AdaptiveSuperTwisting, ReachingDiscretisation, SurfaceStaJoint};
use super::saturation_compensator::{
    self as compensator, Anchor, Compensated, Compensator, Discretised,
};
use super::sliding_surface::IntegralTerminalSurface;
use super::step::{enveloped, Buffers, Inputs, Law, Shell, StepValues};
use crate::error::Result;
use crate::model::SerialChain;
use crate::performance::{ErrorTransform, PerformanceFunction, TransformedError};

/// Signal blocks, each one value per joint.
/// The named ablations: each changes one fix from its default
/// (docs/pp_itsmc_robust.md; `results/sweeps/sweep_ablation`). Conditional
/// integration is off by default, so its ablation switches it on.
pub const ABLATIONS: [Ablation; 12] = [
    Ablation {
        name: "leakage_off",
        keys: "leakage = 0.0",
        doc: "no leakage of the adaptive gain (fix 2)",
    },
    Ablation {
        name: "phi_cap_off",
        keys: "phi_cap = 0.0",
        doc: "no cap of phi below the sampled-data limit (fix 1b)",
    },
    Ablation {
        name: "sensor_dead_band_off",
        keys: "dead_band_z = 0.0",
        doc: "the dead band not widened from the sensors' noise figures (fix 3)",
    },
    Ablation {
        name: "anti_windup_on",
        keys: "anti_windup = true",
        doc: "conditional integration of the surface under saturation",
    },
    Ablation {
        name: "initial_surface_off",
        keys: "zero_initial_surface = false",
        doc: "the surface's integral not offset to s(0) = 0 (fix 5)",
    },
    Ablation {
        name: "compensator_off",
        keys: "widen_recovery = 0.0",
        doc: "no saturation compensator, the envelope not widened (fix 6)",
    },
    Ablation {
        name: "delay_predictor_off",
        keys: "delay_prediction = 0",
        doc: "no delay predictor; the compensator's chi aligned with the delay instead (fix 7)",
    },
    Ablation {
        name: "phi_floor_off",
        keys: "plant_gain_min = 1.0",
        doc: "no floor of phi from the model-error bound (fix 1c)",
    },
    Ablation {
        name: "implicit_no_cap",
        keys: "reaching_discretisation = \"implicit\"\nphi_cap = 0.0",
        doc: "the implicit reaching law (docs/implicit_sta.md) in place of forward Euler, with no phi cap (fix 1b off)",
    },
    Ablation {
        name: "implicit_estimate_no_cap",
        keys: "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\nimplicit_horizon = 3.0\nestimate_bandwidth = 50.0",
        doc: "the implicit reaching law over a horizon of 3 periods with the disturbance estimate low-passed at 50/s in its prediction (docs/implicit_sta.md, I16), with no phi cap (fix 1b off)",
    },
    Ablation {
        name: "implicit_estimate_floor_no_cap",
        keys: "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\nimplicit_horizon = 3.0\nestimate_bandwidth = 50.0\nfloor_both_laws = true",
        doc: "implicit_estimate_no_cap with fix 1c's floor the larger of the explicit law's and the edge of the loop the implicit law runs (the told delay predicted, the horizon, the estimate; docs/implicit_sta.md, I17), with no phi cap (fix 1b off)",
    },
    Ablation {
        name: "implicit_horizon_no_cap",
        keys: "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\nimplicit_horizon = 3.0",
        doc: "the implicit reaching law over a horizon of 3 periods (docs/implicit_sta.md, I15: d + 1 for a design told 2 periods of delay), with no phi cap (fix 1b off)",
    },
];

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

/// chi's history: chi of calls k-2 .. k-MAX_DELAY (k-1's is `chi` itself).
const HIST: usize = compensator::MAX_DELAY - 1;

crate::joint_state! {
    /// One joint's controller state (what the in-step callback saves and
    /// restores); `[s]` is the sliding variable's unit (1/s).
    pub struct RobustJoint {
        /// The surface and reaching-law state PP-ITSMC has (eq. 20-24:
        /// `i_surface`, `i_reach`, `phi`, `f_surface`, `f_reach`,
        /// `phi_rate`), phi bounded by fix 1.
        sta: SurfaceStaJoint;
        /// The surface offset c (fix 4).
        offset: f64 = "[s]";
        /// The widening w (fix 5): psi~ = psi + w psi_inf, w psi_inf >= |chi|,
        /// rising only while a torque saturates.
        widen: f64 = "1", NonNegative;
        /// 1 if the latest torque exceeded the limit on this joint.
        saturated: f64 = "1", Flag;
        /// Largest w so far.
        widen_peak: f64 = "1";
        /// Time of the latest saturated call (-1: never).
        t_saturated: f64 = "s";
        /// Time of the latest call with w > WIDEN_RETURNED (-1: never).
        t_widened: f64 = "s";
        /// The compensator's chi (fix 5).
        chi: f64 = "rad";
        /// chi'.
        chid: f64 = "rad/s";
        /// The acceleration the latest call's clamp took away, M^-1 (sat(tau) - tau)_i.
        da: f64 = "rad/s^2";
        /// Stated return time: seconds from the latest saturated call within
        /// which w falls below WIDEN_RETURNED for good (0: never saturated).
        return_bound: f64 = "s";
        /// chi of the first call after the latest clamp, from which chi is unforced.
        chi_a: f64 = "rad";
        /// chi' of that call.
        chid_a: f64 = "rad/s";
        /// Time of that call (-1: none).
        t_a: f64 = "s";
        /// The low-passed nominal acceleration (fix 6): the bias the plant does
        /// not follow, removed from the prediction.
        acc_mean: f64 = "rad/s^2";
        /// chi of the calls before the latest, newest first.
        chi_hist: [f64; HIST] = "rad";
        /// chi' of the calls before the latest, newest first.
        chid_hist: [f64; HIST] = "rad/s";
        /// The nominal acceleration M^-1 (sat(tau) - h^) of the latest calls,
        /// newest first (fix 6).
        acc_hist: [f64; predictor::MAX_DELAY] = "rad/s^2";
        /// The sliding variable s of the latest call (the implicit law's
        /// disturbance estimate, I16).
        s_seen: f64 = "[s]";
        /// The reaching law's output u_ar of the latest call.
        u_reach: f64 = "[s]/s";
        /// The low-passed disturbance estimate w of the latest call (I16;
        /// 0 with `estimate_bandwidth = 0`).
        w_est: f64 = "[s]/s";
    }
}

impl RobustJoint {
    fn initial(phi: f64) -> Self {
        RobustJoint {
            sta: SurfaceStaJoint::starting(phi),
            t_saturated: -1.0,
            t_widened: -1.0,
            t_a: -1.0,
            ..Default::default()
        }
    }

    /// What the compensator (fix 5) keeps of this call, with `psi_inf` of
    /// the joint (the widening is kept relative to it).
    #[inline]
    fn latest(&self, psi_inf: f64) -> compensator::Latest {
        compensator::Latest {
            chi: self.chi,
            chid: self.chid,
            da: self.da,
            widen: self.widen * psi_inf,
            anchor: Anchor {
                chi: self.chi_a,
                chid: self.chid_a,
                t: self.t_a,
            },
            return_bound: self.return_bound,
            t_saturated: self.t_saturated,
        }
    }
}

/// One joint's values of the latest call, for the logged signals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct JointStep {
    psi: f64,
    s: f64,
    phi: f64,
    gains: [f64; 4],
    tr: TransformedError,
    widen: f64,
    saturated: f64,
    /// The compensator's chi, chi', virtual reference acceleration,
    /// widening and anchor at this call (fix 5).
    comp: Compensated,
}

impl StepValues for JointStep {
    /// Every signal block but the last (`delta_s`, the design's).
    type Values = [f64; SIGNALS_PER_JOINT + 2];

    /// PP-ITSMC's `[s, pi1, v, psi, xi, phi, alpha1..alpha4]`, then
    /// `widen, saturated`.
    #[inline]
    fn values(&self) -> [f64; SIGNALS_PER_JOINT + 2] {
        let paper = PpStep {
            psi: self.psi,
            s: self.s,
            phi: self.phi,
            gains: self.gains,
            tr: self.tr,
        };
        let mut v = [0.0; SIGNALS_PER_JOINT + 2];
        v[..SIGNALS_PER_JOINT].copy_from_slice(&paper.values());
        v[SIGNALS_PER_JOINT] = self.widen;
        v[SIGNALS_PER_JOINT + 1] = self.saturated;
        v
    }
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

/// The robust law's design, fixed when built: the parameters, the paper's
/// law and one stage per fix, with what each derives from the parameters.
#[derive(Debug, Clone)]
pub struct RobustLaw {
    params: PpItsmcRobustParams,
    surface: IntegralTerminalSurface,
    reaching: AdaptiveSuperTwisting,
    transform: ErrorTransform,
    psi: Vec<PerformanceFunction>,
    /// Fix 1a.
    leakage: Leakage,
    /// Fixes 1b and 1c: x* of the cap, phi's floor per joint (also the
    /// value leakage returns to).
    bounds: PhiBounds,
    /// Fix 2: the dead band of each joint.
    dead_band: DeadBand,
    /// Fix 3.
    anti_windup: AntiWindup,
    /// Fix 4.
    offset: SurfaceOffset,
    /// Fix 5 (`None`: off).
    compensator: Option<Compensator>,
    /// Fix 6 (`None`: off).
    predictor: Option<Predictor>,
}

enveloped!(RobustLaw);

/// The robust law's scratch.
#[derive(Debug, Clone, Default)]
pub struct RobustWork {
    /// The state the law acts on: the measurement's prediction (fix 6).
    q_now: Vec<f64>,
    qd_now: Vec<f64>,
    /// Whether this call's law acts on the prediction.
    predicted: bool,
    /// M^(q) and the lost torque / acceleration while a torque saturates.
    mass: DMatrix<f64>,
    lost: DVector<f64>,
    /// The compensator's discretisation for the latest period (fix 5).
    disc_cache: Option<(f64, Discretised)>,
}

/// PP-ITSMC with the robust fixes.
pub type PpItsmcRobust = Shell<RobustLaw>;

impl PpItsmcRobust {
    /// The dead band of each joint (fix 2).
    pub fn dead_band(&self) -> &[f64] {
        self.law().dead_band.delta_s()
    }

    /// phi's lower bound per joint (fix 1c): phi0, or the floor of
    /// `plant_gain_min` where that is higher.
    pub fn phi_low(&self) -> &[f64] {
        self.law().bounds.low()
    }

    /// `x* = phi* h` of the sampled loop (infinite with the cap off).
    pub fn critical_x(&self) -> f64 {
        self.law().bounds.critical_x()
    }

    /// The paper's super-twisting gain condition of these gains.
    pub fn gain_condition(&self) -> GainCondition {
        self.params().paper().gain_condition()
    }

    /// One block of the latest signals (in [`SIGNAL_BLOCKS`] order), one value per joint.
    pub fn signal_block(&self, block: usize) -> Vec<f64> {
        self.signal(block)
    }

    /// The widening so far, per joint.
    pub fn widening(&self) -> Vec<WideningReport> {
        self.joints()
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

impl Law for RobustLaw {
    const NAME: &'static str = "pp_itsmc_robust";
    const SUMMARY: &'static str =
        "PP-ITSMC for real sensing and actuation: leaky, capped adaptation, dead band from the sensors, anti-windup, s(0) = 0, envelope widening under saturation, delay prediction";
    const LABEL: &'static str = "PP-ITSMC robust";
    const SIGNAL_BLOCKS: &'static [&'static str] = &SIGNAL_BLOCKS;
    const ABLATIONS: &'static [Ablation] = &ABLATIONS;
    const TOLD: &'static [&'static str] = &TOLD_KEYS;
    type Params = PpItsmcRobustParams;
    type Joint = RobustJoint;
    type Step = JointStep;
    type Work = RobustWork;

    fn tell(params: &mut PpItsmcRobustParams, telling: &super::telling::Telling<'_>) -> Result<()> {
        params.tell(telling)
    }

    fn design(model: &SerialChain, params: PpItsmcRobustParams) -> Result<Self> {
        let n = model.dof();
        let p = &params;
        let surface = p.surface()?;
        let reaching = p.reaching_law()?;
        let transform = p.transform()?;
        let psi = p.psi(n)?;
        let dead_band = DeadBand::design(p);
        let bounds = PhiBounds::design(p)?;
        Ok(RobustLaw {
            surface,
            reaching,
            transform,
            psi,
            leakage: Leakage { lambda: p.leakage },
            bounds,
            dead_band,
            anti_windup: AntiWindup { on: p.anti_windup },
            offset: SurfaceOffset {
                zero_initial: p.zero_initial_surface,
                kappa: p.surface_offset_decay,
            },
            compensator: Compensator::new(p.widen_recovery, p.torque_limit),
            predictor: Predictor::new(p.delay_prediction, p.prediction_bandwidth),
            params,
        })
    }

    fn work(&self, n: usize) -> RobustWork {
        RobustWork {
            q_now: vec![0.0; n],
            qd_now: vec![0.0; n],
            predicted: false,
            mass: DMatrix::zeros(n, n),
            lost: DVector::zeros(n),
            disc_cache: None,
        }
    }

    fn initial(&self, i: usize) -> RobustJoint {
        RobustJoint::initial(self.bounds.low()[i])
    }

    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()> {
        let (prev, next) = (b.prev, b.next);
        let (steps, acc, work) = (b.steps, b.acc, b.work);
        let (n, t, dt) = (acc.len(), x.t, x.dt);
        let (q_ref, qd_ref, qdd_ref) = (x.q_ref, x.qd_ref, x.qdd_ref);
        let p = &self.params;
        let decay = PerformanceFunction::decay(p.mu, t);
        // What the stages take of this call's period.
        let comp = self
            .compensator
            .map(|c| (c, c.discretised(dt, &mut work.disc_cache)));
        let offset_decay = self.offset.decay(dt);
        let phi_max = self.bounds.phi_max(dt);
        // Fix 6: the measurement advanced over the delay it is told.
        work.predicted = self.predictor.is_some();
        let (q, qd) = if let Some(pr) = &self.predictor {
            for i in 0..n {
                (work.q_now[i], work.qd_now[i]) =
                    pr.advance(x.q[i], x.qd[i], &prev[i].acc_hist, dt);
            }
            (&work.q_now[..], &work.qd_now[..])
        } else {
            (x.q, x.qd)
        };
        // Pass 1: the compensator (fix 5) and the transformation of z = e - chi.
        // The latest call was clamped: chi is unforced from this call on
        // unless this one is clamped too.
        let after_clamp = x.has_prev && prev.first().is_some_and(|j| j.t_saturated == x.t_prev);
        // Every joint shares the anchor time: e^{-omega (t - t_a)} once.
        let t_a = prev.first().map_or(-1.0, |j| j.t_a);
        let exp_a = comp.map_or(1.0, |(c, _)| c.anchor_decay(after_clamp, t_a, t));
        for i in 0..n {
            let prev = &prev[i];
            let psi_inf = p.psi_inf[i];
            let p0 = self.psi[i].eval_decay(decay);
            let c = match &comp {
                Some((c, disc)) => c.call(
                    disc,
                    &prev.latest(psi_inf),
                    after_clamp,
                    exp_a,
                    t,
                    qdd_ref[i],
                    WIDEN_RETURNED * psi_inf,
                ),
                None => Compensated::off(qdd_ref[i]),
            };
            // The measured e is d periods old: so is the chi it is compensated by.
            let (chi_m, chid_m) = compensator::aligned(
                p.compensator_delay,
                (c.chi, c.chid),
                (prev.chi, prev.chid),
                &prev.chi_hist,
                &prev.chid_hist,
            );
            let e = q[i] - q_ref[i] - chi_m;
            let de = qd[i] - qd_ref[i] - chid_m;
            let step = &mut steps[i];
            step.psi = p0.psi + c.widen;
            step.widen = c.widen / psi_inf;
            step.comp = c;
            step.tr = self.transform.apply(i, t, e, de, p0)?;
        }
        // Pass 2: surface (with the offset of fix 4), reaching law with phi
        // bounded (fix 1) and grown outside the dead band (fix 2),
        // acceleration command.
        let first = !x.has_prev;
        for i in 0..n {
            let prev = prev[i];
            let step = &mut steps[i];
            let te = step.tr;
            let low = self.bounds.low()[i];
            let (i_s, i_r, phi) = prev.sta.advanced(dt);
            let phi = self.leakage.floored(phi, low).min(phi_max);
            let raw = self.surface.value(te.pi1, te.dpi1, i_s);
            let c = self.offset.offset(first, raw, prev.offset, offset_decay);
            let s = raw + c;
            let g = self.reaching.gains(phi);
            // The reaching law (eq. 22): forward Euler, or the implicit step
            // over the latest period (its integral advanced here, integrand 0).
            let (u_ar, i_r, f_reach, w_est) = match p.reaching_discretisation {
                ReachingDiscretisation::Explicit => (
                    self.reaching.output(s, &g, i_r),
                    i_r,
                    self.reaching.integrand(s, &g),
                    0.0,
                ),
                ReachingDiscretisation::Implicit => {
                    // I16: the previous period's mean disturbance, low-passed.
                    let w = if p.estimate_bandwidth > 0.0 && !first && dt > 0.0 {
                        let beta = 1.0 - (-p.estimate_bandwidth * dt).exp();
                        implicit_sta::filtered_estimate(
                            prev.w_est,
                            s,
                            prev.s_seen,
                            prev.u_reach,
                            dt,
                            beta,
                        )
                    } else {
                        0.0
                    };
                    let (u, z_next) =
                        self.reaching
                            .implicit_output(s, &g, i_r, dt, p.implicit_horizon, w);
                    (u, z_next, 0.0, w)
                }
            };
            let f_s = self.surface.integrand(te.pi1, te.dpi1);
            let num =
                te.dxi * te.theta1 + self.surface.kp * te.dpi1 + f_s - self.offset.rate(c) + u_ar;
            acc[i] = -(num / te.xi + te.theta2 - step.comp.qdd_r);
            step.s = s;
            step.phi = phi;
            step.gains = g;
            let comp = step.comp;
            next[i] = RobustJoint {
                sta: SurfaceStaJoint {
                    i_surface: i_s,
                    i_reach: i_r,
                    phi,
                    f_surface: f_s,
                    f_reach,
                    phi_rate: self.leakage.rate(self.dead_band.growth(i, s), phi, low),
                },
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
                chi: comp.chi,
                chid: comp.chid,
                da: 0.0,
                return_bound: comp.return_bound,
                chi_a: comp.anchor.chi,
                chid_a: comp.anchor.chid,
                t_a: comp.anchor.t,
                chi_hist: shifted(&prev.chi_hist, prev.chi),
                chid_hist: shifted(&prev.chid_hist, prev.chid),
                acc_hist: shifted(&prev.acc_hist, acc[i]),
                acc_mean: prev.acc_mean,
                s_seen: s,
                u_reach: u_ar,
                w_est,
            };
        }
        Ok(())
    }

    fn evaluated_at(work: &RobustWork) -> Option<(&[f64], &[f64])> {
        work.predicted
            .then_some((&work.q_now[..], &work.qd_now[..]))
    }

    fn after_torque(&self, x: &Inputs<'_>, out: &[f64], b: Buffers<'_, Self>) -> Result<()> {
        let (model, ws) = (b.model, b.ws);
        let (prev, next, steps, work) = (b.prev, b.next, b.steps, b.work);
        let t = x.t;
        let RobustWork {
            q_now,
            mass,
            lost,
            predicted,
            ..
        } = work;
        let q = if *predicted { &q_now[..] } else { x.q };
        // The clamp (fixes 3 and 5; its lost acceleration feeds fix 6 too).
        if let Some(lim) = self.params.torque_limit {
            let any = anti_windup::clamps(out, lim);
            for (i, j) in next.iter_mut().enumerate() {
                if out[i].abs() > lim {
                    j.saturated = 1.0;
                }
                if any {
                    // Every joint's integrals and phi wait while any torque
                    // is clamped (the clamp acts on all joints through M^).
                    j.t_saturated = t;
                    self.anti_windup.hold(&mut j.sta);
                }
                steps[i].saturated = j.saturated;
            }
            if any && (self.compensator.is_some() || self.predictor.is_some()) {
                compensator::lost_acceleration(model, ws, q, out, lim, mass, lost)?;
                for (j, &da) in next.iter_mut().zip(lost.iter()) {
                    if self.compensator.is_some() {
                        j.da = da;
                    }
                    // The nominal acceleration the clamped torque produces.
                    j.acc_hist[0] += da;
                }
            }
        }
        // Fix 6: the prediction uses the acceleration's part above the bias
        // the plant does not follow (its low-passed value, bandwidth wb).
        if let Some(pr) = &self.predictor {
            let beta = pr.bias_gain(x.dt);
            for (j, prev) in next.iter_mut().zip(prev) {
                (j.acc_mean, j.acc_hist[0]) =
                    predictor::split_bias(j.acc_hist[0], prev.acc_mean, beta);
            }
        }
        Ok(())
    }

    /// The step's values ([`JointStep`]'s [`StepValues`]), then the dead
    /// band of each joint.
    fn signals_into(&self, _joints: &[RobustJoint], steps: &[JointStep], out: &mut [f64]) {
        let n = steps.len();
        super::step::values_into(steps, out);
        let k = SIGNAL_BLOCKS.len() - 1;
        out[k * n..(k + 1) * n].copy_from_slice(self.dead_band.delta_s());
    }

    /// W_i = w_i ψ∞,i (fix 5): the state keeps the widening relative to ψ∞.
    fn widening_into(&self, joints: &[RobustJoint], out: &mut [f64]) -> bool {
        for ((w, j), psi_inf) in out.iter_mut().zip(joints).zip(&self.params.psi_inf) {
            *w = j.widen * psi_inf;
        }
        true
    }
}
