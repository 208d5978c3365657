//! The plant effects combined: the generalised force applied to the plant is
//! `-(s_f f_r(q') + s_d tau_d(t, q))` (eq. 1), with on/off switches and scales
//! read from TOML (`[plant]` table of an experiment file).

use serde::{Deserialize, Serialize};

use super::disturbance::Disturbance;
use super::friction::Friction;
use crate::error::{rule, Error, Result};

/// The TOML form; absent models default to the paper's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EffectsConfig {
    /// Inject friction.
    pub friction: bool,
    /// Inject the disturbance.
    pub disturbance: bool,
    /// Multiplies the friction torque.
    pub friction_scale: f64,
    /// Multiplies the disturbance torque.
    pub disturbance_scale: f64,
    /// Multiplies every disturbance frequency.
    pub frequency_scale: f64,
    /// Friction coefficients (default: the paper's).
    pub friction_model: Option<Friction>,
    /// Disturbance terms (default: the paper's).
    pub disturbance_model: Option<Disturbance>,
}

impl Default for EffectsConfig {
    fn default() -> Self {
        EffectsConfig {
            friction: true,
            disturbance: true,
            friction_scale: 1.0,
            disturbance_scale: 1.0,
            frequency_scale: 1.0,
            friction_model: None,
            disturbance_model: None,
        }
    }
}

impl EffectsConfig {
    /// No friction, no disturbance.
    pub fn none() -> Self {
        EffectsConfig {
            friction: false,
            disturbance: false,
            ..Default::default()
        }
    }
}

/// Validated plant effects for an arm of `n` joints.
#[derive(Debug, Clone, PartialEq)]
pub struct PlantEffects {
    config: EffectsConfig,
    friction: Friction,
    disturbance: Disturbance,
    n: usize,
}

impl PlantEffects {
    /// Validates `config` for `n` joints.
    pub fn new(config: EffectsConfig, n: usize) -> Result<Self> {
        if n == 0 {
            return Err(Error::invalid(
                "dof",
                n,
                "must be >= 1 (the number of joints)",
            ));
        }
        rule::non_negative("plant.friction_scale", config.friction_scale)?;
        rule::non_negative("plant.disturbance_scale", config.disturbance_scale)?;
        rule::non_negative("plant.frequency_scale", config.frequency_scale)?;
        let friction = config
            .friction_model
            .clone()
            .unwrap_or_else(|| Friction::paper(n));
        friction.validate(n)?;
        let disturbance = config
            .disturbance_model
            .clone()
            .unwrap_or_else(Disturbance::paper);
        if config.disturbance || config.disturbance_model.is_some() {
            disturbance.validate(n)?;
        }
        Ok(PlantEffects {
            config,
            friction,
            disturbance,
            n,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &EffectsConfig {
        &self.config
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// Friction torque `f_r,i` as injected (scaled; 0 when off).
    #[inline]
    pub fn friction_torque(&self, i: usize, qd: f64) -> f64 {
        if self.config.friction {
            self.config.friction_scale * self.friction.torque(i, qd)
        } else {
            0.0
        }
    }

    /// Disturbance torque `tau_d,i` as injected (scaled; 0 when off).
    #[inline]
    pub fn disturbance_torque(&self, i: usize, t: f64, q: f64) -> f64 {
        if self.config.disturbance {
            self.disturbance.torque(
                i,
                t,
                q,
                self.config.disturbance_scale,
                self.config.frequency_scale,
            )
        } else {
            0.0
        }
    }

    /// The applied generalised force `-(f_r + tau_d)` into `out` (length n).
    #[inline]
    pub fn applied_into(&self, t: f64, q: &[f64], qd: &[f64], out: &mut [f64]) {
        if self.config.disturbance {
            self.disturbance.torques_into(
                t,
                &q[..self.n],
                self.config.disturbance_scale,
                self.config.frequency_scale,
                &mut out[..self.n],
            );
        } else {
            out[..self.n].iter_mut().for_each(|x| *x = 0.0);
        }
        for i in 0..self.n {
            out[i] = -(self.friction_torque(i, qd[i]) + out[i]);
        }
    }
}
