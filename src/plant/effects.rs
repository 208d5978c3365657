//! The plant effects combined: the generalised force applied to the plant is
//! `-(s_f f_r(q') + s_d tau_d(t, q))` (eq. 1), with on/off switches and scales
//! read from TOML (`[plant]` table of an experiment file).

use std::sync::Arc;

use super::disturbance::Disturbance;
use super::disturbance_table::DisturbanceTable;
use super::friction::Friction;
use crate::error::{rule, Error, Result};
use crate::toml_table::toml_table;

toml_table! {
    /// The TOML form; absent models default to the paper's.
    pub struct EffectsConfig {
        /// Inject friction.
        friction: bool = true,
        /// Inject the disturbance.
        disturbance: bool = true,
        /// Multiplies the friction torque.
        friction_scale: f64 = 1.0,
        /// Multiplies the disturbance torque.
        disturbance_scale: f64 = 1.0,
        /// Multiplies every disturbance frequency.
        frequency_scale: f64 = 1.0,
        /// Friction coefficients (default: the paper's).
        friction_model: Option<Friction> = None,
        /// Disturbance terms (default: the paper's).
        disturbance_model: Option<Disturbance> = None,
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
#[derive(Debug, Clone)]
pub struct PlantEffects {
    config: EffectsConfig,
    friction: Friction,
    disturbance: Disturbance,
    n: usize,
    /// The disturbance's time part on a time grid, set by [`Self::tabulated`].
    table: Option<Arc<DisturbanceTable>>,
}

/// Equal configurations for as many joints are equal effects, tabulated or
/// not: the friction and the disturbance are built from them, and the table
/// only caches values they determine.
impl PartialEq for PlantEffects {
    fn eq(&self, other: &Self) -> bool {
        self.config == other.config && self.n == other.n
    }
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
            table: None,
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

    /// The same effects with the disturbance's time part tabulated at
    /// `steps + 1` times of the grid `t_0 = 0, t_{k+1} = t_k + dt` (the simulator's
    /// accumulated `d.time`), shared with every effects tabulated on the same
    /// grid with the same disturbance and frequency scale. Values are
    /// bit-identical to the untabulated ones at every time.
    /// With the disturbance off there is nothing to tabulate: a copy.
    pub fn tabulated(&self, dt: f64, steps: usize) -> Result<PlantEffects> {
        if !self.config.disturbance {
            crate::time_grid::TimeGrid::validate(dt, steps)?;
            return Ok(self.clone());
        }
        let table =
            DisturbanceTable::shared(&self.disturbance, self.config.frequency_scale, dt, steps)?;
        debug_assert!(table.tabulates(&self.disturbance, self.config.frequency_scale));
        Ok(PlantEffects {
            table: Some(table),
            ..self.clone()
        })
    }

    /// Whether the disturbance's time part is tabulated (never when the
    /// disturbance is off).
    pub fn is_tabulated(&self) -> bool {
        self.table.is_some()
    }

    /// The applied generalised force `-(f_r + tau_d)` into `out` (length n).
    #[inline]
    pub fn applied_into(&self, t: f64, q: &[f64], qd: &[f64], out: &mut [f64]) {
        let hit = if self.config.disturbance {
            self.table.as_ref().and_then(|tab| tab.at(t))
        } else {
            None
        };
        if let Some(time_part) = hit {
            out[..self.n].copy_from_slice(time_part);
            self.disturbance.torques_from_time_part(
                &q[..self.n],
                self.config.disturbance_scale,
                &mut out[..self.n],
            );
        } else if self.config.disturbance {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabulated_effects_apply_the_same_force_bit_for_bit() {
        let configs = [
            EffectsConfig::default(),
            EffectsConfig {
                disturbance_scale: 2.5,
                frequency_scale: 0.7,
                friction_scale: 0.3,
                ..Default::default()
            },
            EffectsConfig {
                friction: false,
                ..Default::default()
            },
            EffectsConfig::none(),
        ];
        for config in configs {
            let plain = PlantEffects::new(config.clone(), 3).unwrap();
            let tab = plain.tabulated(0.001, 2000).unwrap();
            assert_eq!(tab.is_tabulated(), config.disturbance);
            assert_eq!(tab, plain);
            let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
            let mut t = 0.0f64;
            for k in 0..2100 {
                let q = [0.4 * (t * 3.0).sin(), -1.2 + 0.01 * t, -0.0];
                let qd = [0.0, 1e-3 * k as f64, -0.5];
                // grid times (hits, then past the end) and off-grid times (misses)
                for time in [t, t + 1e-7] {
                    plain.applied_into(time, &q, &qd, &mut a);
                    tab.applied_into(time, &q, &qd, &mut b);
                    for i in 0..3 {
                        assert_eq!(a[i].to_bits(), b[i].to_bits(), "t = {time}, joint {i}");
                    }
                }
                t += 0.001;
            }
        }
    }

    #[test]
    fn tabulated_refuses_a_bad_grid() {
        for config in [EffectsConfig::default(), EffectsConfig::none()] {
            let e = PlantEffects::new(config, 3).unwrap();
            assert!(e.tabulated(0.0, 10).is_err());
            assert!(e.tabulated(f64::INFINITY, 10).is_err());
            assert!(e.tabulated(0.001, crate::time_grid::MAX_STEPS + 1).is_err());
        }
    }
}
