//! One control step of a closed loop, independent of the simulator: the
//! measurement the controller sees (noise, delay), the reference at t, the
//! controller's torque (held over the control period, saturated at an
//! explicit torque limit), and the plant effects' applied force. The
//! Python-driven loop and the in-step MuJoCo path both call
//! [`ClosedLoop::step`], so they compute the same numbers.
//!
//! Real sensing and actuation ([`crate::sensing`]): encoder quantisation of
//! q, q' estimated from the measured q (backward difference with a low-pass
//! filter, or Levant's differentiator) at the control period, and a torque
//! rate limit (actuator slew per simulation step). Two effects no
//! controller's design states: a first-order actuator lag
//! ([`crate::sensing::lag`]) and low-pass (coloured) measurement noise
//! ([`crate::sensing::coloured`]); both need the simulation step
//! ([`ClosedLoop::with_step`]). Each is off by default, and off it changes
//! no number.
//!
//! The order within one simulation step k: the true (q, q') + noise (white,
//! or the AR(1) process) -> encoder -> delay line -> controller (at the
//! control period) -> torque limit -> zero-order hold (the command
//! tau_c[k]) -> actuator lag -> torque rate limit -> the plant. The
//! controller's own signals and diagnostics (its saturation bookkeeping,
//! the widened envelope W) see only its command; the torque the loop
//! returns, logs and scores (peak torque, TV(tau)) is the lagged one.

use std::sync::Arc;

pub use crate::control::torque_limit::TorqueLimit;
use crate::control::{AnyController, Controller};
use crate::error::{check_finite, check_vector, rule, Error, Result};
use crate::plant::PlantEffects;
use crate::sensing::{
    figures, ActuatorLag, ColouredNoise, Encoder, EncoderCounts, QdEstimator, SensorFigures,
    VelocityEstimator,
};
use crate::toml_table::toml_table;
use crate::trajectory::JointTrajectory;

toml_table! {
    /// How the controller meets the plant: sensing and actuation effects.
    /// The default is the paper's ideal loop (exact, immediate, unlimited).
    pub struct LoopConfig {
        /// Standard deviation of Gaussian noise added to each measured q, rad.
        noise_q: f64 = 0.0,
        /// Standard deviation of Gaussian noise added to each measured q', rad/s.
        noise_qd: f64 = 0.0,
        /// The controller sees the measurement of this many steps ago.
        delay_steps: usize = 0,
        /// |tau_i| is limited to this (N m): one bound for every joint or one
        /// per joint (a plant's actuator ranges); `None`: no limit.
        torque_limit: Option<TorqueLimit> = None,
        /// The controller runs every this many simulation steps; the torque is
        /// held in between (zero-order hold).
        control_period: usize = 1,
        /// Seed of the measurement noise (noise of step k is a function of
        /// (seed, k, joint) only, so a simulation is reproducible from its seed).
        seed: u64 = 0,
        /// Encoder counts per revolution (one for every joint, or one per
        /// joint): the measured q is quantised to `2 pi / counts`. `None`: exact.
        encoder_counts: Option<EncoderCounts> = None,
        /// Where the controller's q' comes from: `measured` (with `noise_qd`),
        /// or estimated from the measured q: `difference` or `levant`.
        qd_estimator: QdEstimator = QdEstimator::Measured,
        /// Cut-off of the low-pass after the backward difference, Hz (`inf`: none).
        qd_filter_hz: f64 = 50.0,
        /// Levant's differentiator: the bound L on |q''|, rad/s^2.
        levant_lipschitz: f64 = 100.0,
        /// Levant's differentiator: lambda0 (the sgn term's gain).
        levant_lambda0: f64 = 1.1,
        /// Levant's differentiator: lambda1 (the square-root term's gain).
        levant_lambda1: f64 = 1.5,
        /// The applied torque changes by at most this per second (N m / s),
        /// from 0 at t = 0, every simulation step; `None`: no limit.
        torque_rate_limit: Option<f64> = None,
        /// Time constant T (s) of a first-order lag between the held, limited
        /// command and the torque reaching the joint,
        /// `d tau_a/dt = (tau_c - tau_a)/T`, from 0 at t = 0 (0: none). No
        /// controller's design states it ([`crate::sensing::lag`]).
        actuator_lag: f64 = 0.0,
        /// Cut-off (Hz) of the first-order low-pass that colours the
        /// measurement noise on q and q' (a Gauss-Markov process per channel
        /// whose standard deviations stay `noise_q`, `noise_qd`); `inf`: white.
        /// At most the Nyquist frequency of the simulation step
        /// ([`crate::sensing::coloured`]).
        noise_cutoff_hz: f64 = f64::INFINITY,
    }
}

impl LoopConfig {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        rule::non_negative("noise_q", self.noise_q)?;
        rule::non_negative("noise_qd", self.noise_qd)?;
        if let Some(l) = &self.torque_limit {
            l.validate()?;
        }
        if let Some(l) = self.torque_rate_limit {
            rule::positive("torque_rate_limit", l)?;
        }
        rule::non_negative("actuator_lag", self.actuator_lag)?;
        crate::sensing::coloured::validate_cutoff("noise_cutoff_hz", self.noise_cutoff_hz)?;
        if self.control_period == 0 {
            return Err(Error::invalid("control_period", 0, "must be >= 1"));
        }
        if self.delay_steps > 10_000 {
            return Err(Error::invalid(
                "delay_steps",
                self.delay_steps,
                "must be <= 10000",
            ));
        }
        self.estimator(1)?;
        Ok(())
    }

    /// The velocity estimator of these options for `n` joints.
    fn estimator(&self, n: usize) -> Result<VelocityEstimator> {
        VelocityEstimator::new(
            self.qd_estimator,
            n,
            self.qd_filter_hz,
            self.levant_lipschitz,
            self.levant_lambda0,
            self.levant_lambda1,
        )
    }

    /// Whether the loop has a step-dependent effect (the actuator lag or
    /// coloured noise), which needs the simulation step.
    pub fn needs_step(&self) -> bool {
        self.actuator_lag > 0.0 || self.noise_cutoff_hz.is_finite()
    }

    /// Checks the options that depend on the simulation step `dt` (s): the
    /// noise cut-off against the Nyquist frequency `1/(2 dt)`.
    pub fn validate_for_step(&self, dt: f64) -> Result<()> {
        self.validate()?;
        self.sensing_for_step(dt).map(|_| ())
    }

    /// The lag and the noise recursion at step `dt`, each if on.
    fn sensing_for_step(&self, dt: f64) -> Result<(Option<ActuatorLag>, Option<ColouredNoise>)> {
        let lag = if self.actuator_lag > 0.0 {
            Some(ActuatorLag::new("actuator_lag", self.actuator_lag, dt)?)
        } else {
            None
        };
        let noise = if self.noise_cutoff_hz.is_finite() {
            Some(ColouredNoise::new(
                "noise_cutoff_hz",
                self.noise_cutoff_hz,
                dt,
            )?)
        } else {
            None
        };
        Ok((lag, noise))
    }

    /// The encoder of these options for `n` joints, if any.
    fn encoder(&self, n: usize) -> Result<Option<Encoder>> {
        self.encoder_counts
            .as_ref()
            .map(|c| Encoder::new(c, n))
            .transpose()
    }

    /// The noise figures of the q and q' the controller sees, per joint,
    /// for `n` joints and a simulation step `dt` (s): Gaussian noise and
    /// quantisation on q; `noise_qd`, or the estimator's figure at the
    /// control period `h = control_period dt` ([`crate::sensing::figures`]).
    pub fn sensor_figures(&self, n: usize, dt: f64) -> Result<SensorFigures> {
        self.validate()?;
        rule::positive("dt", dt)?;
        let steps = match self.encoder(n)? {
            Some(e) => e.step().to_vec(),
            None => vec![0.0; n],
        };
        let h = dt * self.control_period as f64;
        let sigma_q: Vec<f64> = steps
            .iter()
            .map(|&d| figures::sigma_q(self.noise_q, d))
            .collect();
        let sigma_qd = sigma_q
            .iter()
            .map(|&sq| match self.qd_estimator {
                QdEstimator::Measured => self.noise_qd,
                QdEstimator::Difference => {
                    let beta = crate::sensing::differentiator::low_pass_gain(self.qd_filter_hz, h);
                    figures::difference_sigma(sq, beta, h)
                }
                QdEstimator::Levant => {
                    figures::levant_scale(sq, self.levant_lipschitz, self.levant_lambda0, h)
                }
            })
            .collect();
        Ok(SensorFigures { sigma_q, sigma_qd })
    }
}

/// SplitMix64 finaliser.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A standard normal sample that depends on (seed, step, channel) only (Box-Muller).
pub fn gaussian(seed: u64, step: u64, channel: u64) -> f64 {
    let a = mix(seed ^ mix(step.wrapping_mul(0x1000_0000_01B3) ^ mix(channel)));
    let b = mix(a);
    let u1 = ((a >> 11) as f64 + 0.5) / (1u64 << 53) as f64;
    let u2 = (b >> 11) as f64 / (1u64 << 53) as f64;
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A controller, its reference, the plant effects and the loop's sensing
/// and actuation, for one simulation.
#[derive(Clone)]
pub struct ClosedLoop {
    controller: AnyController,
    reference: Arc<dyn JointTrajectory>,
    effects: PlantEffects,
    config: LoopConfig,
    // Loop state (see `state_into`).
    step_index: u64,
    t_last: f64,
    history: Vec<f64>,
    held_tau: Vec<f64>,
    estimator: VelocityEstimator,
    /// The actuator's torque (only with a torque rate limit).
    applied_tau: Vec<f64>,
    encoder: Option<Encoder>,
    /// The simulation step the loop was built for, if given.
    dt: Option<f64>,
    /// The actuator lag, if on, and the lagged torque (n, only then).
    lag: Option<ActuatorLag>,
    lagged_tau: Vec<f64>,
    /// The coloured noise's recursion, if on and some noise is on; its
    /// innovation scales sigma sqrt(1 - a^2) on q and q'; and its state,
    /// the latest noise on (q, q') per joint (2n, only then).
    coloured: Option<ColouredNoise>,
    coloured_scale: [f64; 2],
    noise: Vec<f64>,
    noise_new: Vec<f64>,
    // Scratch.
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
    q_meas: Vec<f64>,
    qd_meas: Vec<f64>,
    q_del: Vec<f64>,
    qd_del: Vec<f64>,
    tau_new: Vec<f64>,
    applied_new: Vec<f64>,
    qd_est: Vec<f64>,
}

impl std::fmt::Debug for ClosedLoop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClosedLoop")
            .field("controller", &self.controller.kind())
            .field("dof", &self.controller.dof())
            .field("config", &self.config)
            .finish()
    }
}

impl ClosedLoop {
    /// The paper's ideal loop.
    pub fn new(
        controller: AnyController,
        reference: Arc<dyn JointTrajectory>,
        effects: PlantEffects,
    ) -> Result<Self> {
        Self::with_config(controller, reference, effects, LoopConfig::default())
    }

    /// A loop with sensing/actuation effects; checks that the parts agree on
    /// the number of joints. An actuator lag or coloured noise needs the
    /// simulation step: [`Self::with_step`].
    pub fn with_config(
        controller: AnyController,
        reference: Arc<dyn JointTrajectory>,
        effects: PlantEffects,
        config: LoopConfig,
    ) -> Result<Self> {
        Self::with_step(controller, reference, effects, config, None)
    }

    /// [`Self::with_config`] for a simulation stepped by `dt` (s) at every
    /// call of [`Self::step`]: the actuator lag and the coloured noise are
    /// discretised exactly for that step (`None`: refused when either is on).
    pub fn with_step(
        controller: AnyController,
        reference: Arc<dyn JointTrajectory>,
        effects: PlantEffects,
        config: LoopConfig,
        dt: Option<f64>,
    ) -> Result<Self> {
        config.validate()?;
        let (lag, coloured) = match dt {
            Some(dt) => config.sensing_for_step(dt)?,
            None if config.needs_step() => {
                let key = if config.actuator_lag > 0.0 {
                    "actuator_lag"
                } else {
                    "noise_cutoff_hz"
                };
                return Err(Error::invalid(
                    key,
                    if key == "actuator_lag" {
                        config.actuator_lag
                    } else {
                        config.noise_cutoff_hz
                    },
                    "needs the simulation step: build the loop with its dt (ClosedLoop(..., dt=...))",
                ));
            }
            None => (None, None),
        };
        let noisy = config.noise_q > 0.0 || config.noise_qd > 0.0;
        let coloured = coloured.filter(|_| noisy);
        let n = controller.dof();
        let limits = match &config.torque_limit {
            Some(TorqueLimit::PerJoint(v)) => v.len(),
            _ => n,
        };
        for (name, m) in [
            ("reference", reference.dof()),
            ("plant effects", effects.dof()),
            ("torque_limit", limits),
        ] {
            if m != n {
                return Err(Error::WrongLength {
                    name: format!("{name} joints"),
                    expected: n,
                    got: m,
                });
            }
        }
        let estimator = config.estimator(n)?;
        let encoder = config.encoder(n)?;
        let rate_len = if config.torque_rate_limit.is_some() {
            n
        } else {
            0
        };
        let n_lag = if lag.is_some() { n } else { 0 };
        let n_noise = if coloured.is_some() { 2 * n } else { 0 };
        let coloured_scale = match &coloured {
            Some(c) => [
                config.noise_q * c.innovation(),
                config.noise_qd * c.innovation(),
            ],
            None => [0.0; 2],
        };
        Ok(ClosedLoop {
            controller,
            reference,
            effects,
            estimator,
            encoder,
            dt,
            lag,
            lagged_tau: vec![0.0; n_lag],
            coloured,
            coloured_scale,
            noise: vec![0.0; n_noise],
            noise_new: vec![0.0; n_noise],
            applied_tau: vec![0.0; rate_len],
            qd_est: vec![0.0; n],
            history: vec![0.0; config.delay_steps * 2 * n],
            config,
            step_index: 0,
            t_last: 0.0,
            held_tau: vec![0.0; n],
            q_ref: vec![0.0; n],
            qd_ref: vec![0.0; n],
            qdd_ref: vec![0.0; n],
            q_meas: vec![0.0; n],
            qd_meas: vec![0.0; n],
            q_del: vec![0.0; n],
            qd_del: vec![0.0; n],
            tau_new: vec![0.0; n],
            applied_new: vec![0.0; n],
        })
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.controller.dof()
    }

    /// The controller.
    pub fn controller(&self) -> &AnyController {
        &self.controller
    }

    /// The plant effects.
    pub fn effects(&self) -> &PlantEffects {
        &self.effects
    }

    /// The sensing and actuation configuration.
    pub fn config(&self) -> &LoopConfig {
        &self.config
    }

    /// The reference at the latest step's time: (q_d, q_d', q_d'').
    pub fn reference(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.q_ref, &self.qd_ref, &self.qdd_ref)
    }

    /// Back to the initial state (controller reset, no history).
    pub fn reset(&mut self) {
        self.controller.reset();
        self.step_index = 0;
        self.t_last = 0.0;
        self.history.iter_mut().for_each(|x| *x = 0.0);
        self.held_tau.iter_mut().for_each(|x| *x = 0.0);
        self.estimator.reset();
        self.applied_tau.fill(0.0);
        self.lagged_tau.fill(0.0);
        self.noise.fill(0.0);
    }

    /// The simulation step the loop was built for ([`Self::with_step`]).
    pub fn step_size(&self) -> Option<f64> {
        self.dt
    }

    /// Length of the flat loop state: the controller's, then
    /// `[step_index, t_last, history (delay_steps * 2n), held_tau (n)]`, then
    /// the velocity estimator's (none for `measured`, see
    /// [`VelocityEstimator::state_len`]), the actuator's torque (n, only
    /// with a torque rate limit), the lagged torque (n, only with an
    /// actuator lag) and the coloured noise's latest value on (q, q') per
    /// joint (2n, only with coloured noise).
    pub fn state_len(&self) -> usize {
        self.base_state_len() + self.sensing_state_len()
    }

    fn base_state_len(&self) -> usize {
        self.controller.state_len() + 2 + self.history.len() + self.dof()
    }

    /// An upper bound of [`Self::state_len`] for a loop around a controller
    /// whose state has `controller_state` values, for `n` joints and a delay
    /// of `delay_steps`, whatever its sensing options (the estimator's
    /// `2 + 2n`, the rate limit's `n`, the lag's `n` and the coloured
    /// noise's `2n` included): the in-step userdata is sized by it before
    /// any loop exists.
    pub fn state_len_for(controller_state: usize, n: usize, delay_steps: usize) -> usize {
        controller_state + 2 + delay_steps * 2 * n + n + (2 + 3 * n) + 3 * n
    }

    fn sensing_state_len(&self) -> usize {
        self.estimator.state_len()
            + self.applied_tau.len()
            + self.lagged_tau.len()
            + self.noise.len()
    }

    /// Writes the estimator's and actuators' state and the noise's after
    /// the base state.
    fn sensing_state_into(&self, out: &mut [f64]) {
        let e = self.estimator.state_len();
        self.estimator.state_into(&mut out[..e]);
        let r = e + self.applied_tau.len();
        out[e..r].copy_from_slice(&self.applied_tau);
        let l = r + self.lagged_tau.len();
        out[r..l].copy_from_slice(&self.lagged_tau);
        out[l..l + self.noise.len()].copy_from_slice(&self.noise);
    }

    /// Writes the loop state (see [`Self::state_len`]).
    pub fn state_into(&self, out: &mut [f64]) {
        let c = self.controller.state_len();
        self.controller.state_into(&mut out[..c]);
        out[c] = self.step_index as f64;
        out[c + 1] = self.t_last;
        let h = self.history.len();
        out[c + 2..c + 2 + h].copy_from_slice(&self.history);
        // `base_state_len()`, the controller's length asked once (held_tau
        // has the loop's n values).
        let b = c + 2 + h + self.held_tau.len();
        out[c + 2 + h..b].copy_from_slice(&self.held_tau);
        self.sensing_state_into(&mut out[b..b + self.sensing_state_len()]);
    }

    /// Restores a state written by [`Self::state_into`].
    pub fn set_state(&mut self, state: &[f64]) -> Result<()> {
        if state.len() != self.state_len() {
            return Err(Error::StateLength {
                expected: self.state_len(),
                got: state.len(),
            });
        }
        let c = self.controller.state_len();
        let k = state[c];
        if !(k >= 0.0 && k.fract() == 0.0 && k < 9.0e15) {
            return Err(Error::invalid(
                "state step_index",
                k,
                "must be a whole number >= 0",
            ));
        }
        let h = self.history.len();
        check_vector(
            "state",
            &state[c + 1..],
            1 + h + self.dof() + self.sensing_state_len(),
        )?;
        let b = self.base_state_len();
        let e = self.estimator.state_len();
        let mut estimator = self.estimator.clone();
        estimator.set_state(&state[b..b + e])?;
        self.controller.set_state(&state[..c])?;
        self.step_index = k as u64;
        self.t_last = state[c + 1];
        self.history.copy_from_slice(&state[c + 2..c + 2 + h]);
        self.held_tau.copy_from_slice(&state[c + 2 + h..b]);
        self.estimator = estimator;
        let r = b + e + self.applied_tau.len();
        let l = r + self.lagged_tau.len();
        self.applied_tau.copy_from_slice(&state[b + e..r]);
        self.lagged_tau.copy_from_slice(&state[r..l]);
        self.noise.copy_from_slice(&state[l..]);
        Ok(())
    }

    /// The loop state as a new vector.
    pub fn state(&self) -> Vec<f64> {
        let mut s = vec![0.0; self.state_len()];
        self.state_into(&mut s);
        s
    }

    /// Its reference, plant effects, controller and reference buffers
    /// (q_r, q'_r, q''_r), for `mujoco::floor` (timing only).
    #[cfg(feature = "instep-floor")]
    #[allow(clippy::type_complexity)]
    pub(crate) fn floor_parts(
        &mut self,
    ) -> (
        &dyn JointTrajectory,
        &PlantEffects,
        &mut AnyController,
        [&mut [f64]; 3],
    ) {
        (
            &*self.reference,
            &self.effects,
            &mut self.controller,
            [&mut self.q_ref, &mut self.qd_ref, &mut self.qdd_ref],
        )
    }

    /// One simulation step at time `t` from the true (q, q'): the torque
    /// into `tau`, the plant effects' applied force `-(f_r + tau_d)` (of the
    /// true state) into `applied`. The controller runs at steps that are
    /// multiples of the control period, on the measurement (noise, delay);
    /// the torque is held in between and limited to the torque limit. On
    /// error neither output is written and the state is unchanged.
    pub fn step(
        &mut self,
        t: f64,
        q: &[f64],
        qd: &[f64],
        tau: &mut [f64],
        applied: &mut [f64],
    ) -> Result<()> {
        let n = self.dof();
        for (name, len) in [("tau", tau.len()), ("applied", applied.len())] {
            if len != n {
                return Err(Error::WrongLength {
                    name: name.into(),
                    expected: n,
                    got: len,
                });
            }
        }
        check_vector("q", q, n)?;
        check_vector("qd", qd, n)?;
        if !t.is_finite() {
            return Err(Error::NonFinite {
                name: "t".into(),
                index: 0,
                value: t,
            });
        }
        // Checked on every step, held ones too (the controller checks only
        // the steps it runs on).
        if self.step_index > 0 && t <= self.t_last {
            return Err(Error::TimeNotIncreasing {
                t,
                previous: self.t_last,
            });
        }
        self.reference
            .eval_into(t, &mut self.q_ref, &mut self.qd_ref, &mut self.qdd_ref)?;
        // The applied force first, and checked: finite inputs can still
        // overflow (a huge q' or friction coefficient), and nothing
        // non-finite may reach the plant; on error nothing is written.
        self.effects.applied_into(t, q, qd, &mut self.applied_new);
        check_finite("applied (plant effects)", &self.applied_new)?;
        let k = self.step_index;
        let cfg = &self.config;
        if let Some(g) = &self.coloured {
            // The AR(1) process of `sensing::coloured` on the same Gaussian
            // streams as the white noise, started from its stationary draw
            // sigma w[0]; committed with the rest of the state below.
            for i in 0..n {
                for (c, sigma) in [(0, cfg.noise_q), (1, cfg.noise_qd)] {
                    let j = 2 * i + c;
                    let w = gaussian(cfg.seed, k, j as u64);
                    self.noise_new[j] = if sigma == 0.0 {
                        0.0
                    } else if k == 0 {
                        sigma * w
                    } else {
                        g.next(self.noise[j], self.coloured_scale[c], w)
                    };
                }
                self.q_meas[i] = q[i] + self.noise_new[2 * i];
                self.qd_meas[i] = qd[i] + self.noise_new[2 * i + 1];
            }
        } else if cfg.noise_q > 0.0 || cfg.noise_qd > 0.0 {
            for i in 0..n {
                let (a, b) = (2 * i as u64, 2 * i as u64 + 1);
                self.q_meas[i] = q[i]
                    + if cfg.noise_q > 0.0 {
                        cfg.noise_q * gaussian(cfg.seed, k, a)
                    } else {
                        0.0
                    };
                self.qd_meas[i] = qd[i]
                    + if cfg.noise_qd > 0.0 {
                        cfg.noise_qd * gaussian(cfg.seed, k, b)
                    } else {
                        0.0
                    };
            }
        } else {
            // The same sums without noise (`+ 0.0` as above: -0.0 becomes 0.0).
            for (m, &x) in self.q_meas.iter_mut().zip(q) {
                *m = x + 0.0;
            }
            for (m, &x) in self.qd_meas.iter_mut().zip(qd) {
                *m = x + 0.0;
            }
        }
        if let Some(enc) = &self.encoder {
            enc.quantise(&mut self.q_meas);
        }
        // Delay: a ring of the last d measurements, slot k % d holding step
        // k - d; before d steps have passed the first measurement is used.
        let d = cfg.delay_steps;
        let slot = if d > 0 {
            (k % d as u64) as usize * 2 * n
        } else {
            0
        };
        if d > 0 {
            let src = if k >= d as u64 {
                Some(slot)
            } else if k > 0 {
                Some(0)
            } else {
                None
            };
            if let Some(at) = src {
                self.q_del.copy_from_slice(&self.history[at..at + n]);
                self.qd_del
                    .copy_from_slice(&self.history[at + n..at + 2 * n]);
            } else {
                self.q_del.copy_from_slice(&self.q_meas);
                self.qd_del.copy_from_slice(&self.qd_meas);
            }
        }
        let (q_ctrl, qd_ctrl) = if d > 0 {
            (&self.q_del, &self.qd_del)
        } else {
            (&self.q_meas, &self.qd_meas)
        };
        if k.is_multiple_of(cfg.control_period as u64) {
            // The estimator's sample, committed below only if the
            // controller succeeds.
            let qd_ctrl = if cfg.qd_estimator == QdEstimator::Measured {
                qd_ctrl
            } else {
                self.estimator.propose(t, q_ctrl, &mut self.qd_est);
                &self.qd_est
            };
            self.controller.torque_into(
                t,
                q_ctrl,
                qd_ctrl,
                &self.q_ref,
                &self.qd_ref,
                &self.qdd_ref,
                &mut self.tau_new,
            )?;
            if let Some(lim) = &cfg.torque_limit {
                lim.clamp(&mut self.tau_new);
            }
            self.held_tau.copy_from_slice(&self.tau_new);
            self.estimator.commit();
        }
        if d > 0 {
            self.history[slot..slot + n].copy_from_slice(&self.q_meas);
            self.history[slot + n..slot + 2 * n].copy_from_slice(&self.qd_meas);
        }
        self.noise.copy_from_slice(&self.noise_new);
        self.actuate(t, tau);
        applied.copy_from_slice(&self.applied_new);
        self.step_index = k + 1;
        self.t_last = t;
        Ok(())
    }

    /// The torque reaching the plant: the held command; with an actuator
    /// lag, the lagged torque at the end of this step,
    /// `tau_a[k+1] = tau_c[k] + e^{-dt/T} (tau_a[k] - tau_c[k])` (from
    /// `tau_a[0] = 0`; [`crate::sensing::lag`]), which MuJoCo holds over the
    /// step; then, with a torque rate limit R, the actuator's torque moved
    /// toward that by at most `R (t - t_last)` (from 0 at the first step).
    fn actuate(&mut self, t: f64, tau: &mut [f64]) {
        let command: &[f64] = match &self.lag {
            None => &self.held_tau,
            Some(lag) => {
                for (a, &c) in self.lagged_tau.iter_mut().zip(&self.held_tau) {
                    *a = lag.step(*a, c);
                }
                &self.lagged_tau
            }
        };
        match self.config.torque_rate_limit {
            None => tau.copy_from_slice(command),
            Some(rate) => {
                let room = if self.step_index > 0 {
                    rate * (t - self.t_last)
                } else {
                    0.0
                };
                for (a, &c) in self.applied_tau.iter_mut().zip(command) {
                    *a += (c - *a).clamp(-room, room);
                }
                tau.copy_from_slice(&self.applied_tau);
            }
        }
    }
}
