//! The true loop (`[loop]`) and what the controllers are told of it
//! (`[design]`): two tables of one experiment file, kept apart.
//!
//! `[loop]` is the truth the plant runs with: every sensing and actuation
//! option of [`LoopConfig`] (noise, encoder, q' estimator, delay, control
//! period, torque limit and rate limit). Left out, it is the paper's ideal
//! loop.
//!
//! `[design]` is what a designer states before the run: the same keys as
//! `[loop]` (the delay, noise figures, encoder resolution and torque limit
//! the controllers are designed for) and `plant_gain_min`, the bound on the
//! model error (`docs/pp_itsmc_robust.md`, fix 1c). It is never filled from
//! `[loop]`: a file that wants the controllers told the truth says
//! `design = "loop"`. Left out, the controllers are told of the ideal loop
//! (which is what their defaults assume).
//!
//! In both, `torque_limit = "model"` stands for the robot file's own limits
//! (`ctrlrange`, `forcerange`, `actuatorfrcrange`); the Python loader
//! resolves it against the plant before anything runs
//! ([`LoopSpec::with_model_limits`]).

use serde::Serialize;

use crate::closed_loop::{LoopConfig, TorqueLimit};
use crate::control::registry::AnyParams;
use crate::control::telling::DesignFigures;
pub use crate::control::telling::{Telling, Told};
use crate::error::{Error, Result};

/// The word that stands for the robot file's own torque limits.
pub const MODEL_LIMITS: &str = "model";

/// `[loop]`: the true loop, with `torque_limit = "model"` kept apart until
/// the plant's limits are known.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LoopSpec {
    /// The loop options (its `torque_limit` is `None` while it is "model").
    pub config: LoopConfig,
    /// `torque_limit = "model"`: the plant's own limits, not yet resolved.
    pub model_limits: bool,
}

/// `[design]` as a table: what the controllers are told.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Design {
    /// The loop the controllers are designed for (keys as in `[loop]`).
    pub told: LoopSpec,
    /// The stated bound on the model error: the smallest eigenvalue of
    /// `M^-1 M^` along the path, in (0, 1] (`None`: not stated).
    pub plant_gain_min: Option<f64>,
}

/// The `[design]` of an experiment.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignSpec {
    /// A table of stated figures.
    Stated(Design),
    /// `design = "loop"`: the controllers are told the true loop.
    Loop,
}

impl Default for DesignSpec {
    fn default() -> Self {
        DesignSpec::Stated(Design::default())
    }
}

/// The `[loop]` keys a `[design]` cannot state: effects no controller is
/// designed for (the actuator lag, the noise's colour; issue #19's stress
/// cells). A `[design]` may give them only at their defaults (off), and
/// leaves them out when written.
pub const UNTOLD_KEYS: &[&str] = &["actuator_lag", "noise_cutoff_hz"];

/// The keys of a `[loop]` table (those of [`LoopConfig`]).
pub fn loop_keys() -> Vec<String> {
    // Every key, including the optional ones the default leaves out.
    let mut keys: Vec<String> = toml::Table::try_from(LoopConfig::default())
        .expect("serialises")
        .keys()
        .cloned()
        .collect();
    for k in ["torque_limit", "encoder_counts", "torque_rate_limit"] {
        if !keys.iter().any(|x| x == k) {
            keys.push(k.to_string());
        }
    }
    keys
}

/// A key of `table` (named `at` in the file) that failed, as the file's key.
fn keyed(at: &str, key: &str, e: Error) -> (String, Error) {
    (format!("{at}.{key}"), e)
}

impl LoopSpec {
    /// Reads a `[loop]`-shaped table (`at` is its name in the file:
    /// `loop` or `design`). Errors carry the full key of the bad value.
    fn from_table(
        mut table: toml::Table,
        at: &str,
    ) -> std::result::Result<LoopSpec, (String, Error)> {
        let keys = loop_keys();
        if let Some(k) = table.keys().find(|k| !keys.contains(k)) {
            let msg = format!(
                "[{at}] has no key `{k}`; its keys are {}{}",
                keys.join(", "),
                if at == "design" {
                    ", plant_gain_min"
                } else {
                    ""
                }
            );
            return Err(keyed(at, k, Error::invalid(&format!("{at}.{k}"), "", &msg)));
        }
        let model_limits = match table.get("torque_limit") {
            Some(toml::Value::String(s)) if s == MODEL_LIMITS => {
                table.remove("torque_limit");
                true
            }
            Some(toml::Value::String(s)) => {
                return Err(keyed(
                    at,
                    "torque_limit",
                    Error::invalid(
                        &format!("{at}.torque_limit"),
                        s,
                        "must be a number, a list of one per joint, or \"model\" (the robot file's own limits)",
                    ),
                ))
            }
            _ => false,
        };
        let config: LoopConfig =
            toml::Value::Table(table.clone())
                .try_into()
                .map_err(|e: toml::de::Error| {
                    let key = table
                        .keys()
                        .find(|k| {
                            e.message().contains(&format!("`{k}`")) || e.message().contains(*k)
                        })
                        .cloned()
                        .unwrap_or_default();
                    keyed(
                        at,
                        &key,
                        Error::invalid(&format!("{at}.{key}"), "", e.message().trim()),
                    )
                })?;
        config.validate().map_err(|e| {
            let name = e.param_name().unwrap_or_default().to_string();
            keyed(at, name.split('[').next().unwrap_or_default(), e)
        })?;
        Ok(LoopSpec {
            config,
            model_limits,
        })
    }

    /// Reads `[loop]`.
    pub fn from_value(v: toml::Value) -> std::result::Result<LoopSpec, (String, Error)> {
        match v {
            toml::Value::Table(t) => LoopSpec::from_table(t, "loop"),
            other => Err((
                "loop".into(),
                Error::invalid("loop", other, "[loop] must be a table"),
            )),
        }
    }

    /// The same loop with `torque_limit = "model"` replaced by `limits`
    /// (one per joint, `inf` where the file has none). A file with no limit
    /// at all is refused: "model" would silently mean "none".
    pub fn with_model_limits(&self, limits: &[f64], at: &str) -> Result<LoopSpec> {
        if !self.model_limits {
            return Ok(self.clone());
        }
        if limits.is_empty() || limits.iter().all(|l| l.is_infinite()) {
            return Err(Error::invalid(
                &format!("{at}.torque_limit"),
                MODEL_LIMITS,
                "the robot file limits no joint's torque (no ctrlrange, forcerange or actuatorfrcrange): give the limits as numbers",
            ));
        }
        let mut config = self.config.clone();
        config.torque_limit = Some(TorqueLimit::PerJoint(limits.to_vec()));
        config.validate()?;
        Ok(LoopSpec {
            config,
            model_limits: false,
        })
    }

    /// The table as written beside the results (`torque_limit = "model"`
    /// while unresolved).
    pub fn to_table(&self) -> toml::Table {
        let mut t = toml::Table::try_from(&self.config).expect("serialises");
        if self.model_limits {
            t.insert("torque_limit".into(), MODEL_LIMITS.into());
        }
        t
    }
}

impl DesignSpec {
    /// Reads `[design]` (a table) or `design = "loop"`.
    pub fn from_value(v: toml::Value) -> std::result::Result<DesignSpec, (String, Error)> {
        match v {
            toml::Value::String(s) if s == "loop" => Ok(DesignSpec::Loop),
            toml::Value::Table(mut t) => {
                let plant_gain_min = match t.remove("plant_gain_min") {
                    None => None,
                    Some(v) => {
                        let b = v.as_float().or(v.as_integer().map(|i| i as f64));
                        let b = b.ok_or_else(|| {
                            (
                                "design.plant_gain_min".to_string(),
                                Error::invalid("design.plant_gain_min", &v, "must be a number"),
                            )
                        })?;
                        if !(b > 0.0 && b <= 1.0) {
                            return Err((
                                "design.plant_gain_min".into(),
                                Error::invalid(
                                    "design.plant_gain_min",
                                    b,
                                    "must lie in (0, 1]: the smallest eigenvalue of M^-1 M^ (1: the model exact)",
                                ),
                            ));
                        }
                        Some(b)
                    }
                };
                if t.contains_key("seed") {
                    return Err((
                        "design.seed".into(),
                        Error::invalid(
                            "design.seed",
                            "",
                            "[design] states figures a designer knows; the noise seed is the loop's ([loop] seed)",
                        ),
                    ));
                }
                for key in UNTOLD_KEYS {
                    if let Some(v) = t.get(*key) {
                        let default = toml::Table::try_from(LoopConfig::default())
                            .expect("serialises")
                            .remove(*key);
                        let same = match (
                            v.as_float().or(v.as_integer().map(|i| i as f64)),
                            default.as_ref().and_then(|d| d.as_float()),
                        ) {
                            (Some(a), Some(b)) => a == b,
                            _ => false,
                        };
                        if !same {
                            return Err((
                                format!("design.{key}"),
                                Error::invalid(
                                    &format!("design.{key}"),
                                    v,
                                    "no controller is designed for it: it is a key of the true loop ([loop]) only, an effect the design does not know",
                                ),
                            ));
                        }
                    }
                }
                let told = LoopSpec::from_table(t, "design")?;
                Ok(DesignSpec::Stated(Design {
                    told,
                    plant_gain_min,
                }))
            }
            other => Err((
                "design".into(),
                Error::invalid(
                    "design",
                    other,
                    "must be a [design] table, or \"loop\" to tell the controllers the true loop",
                ),
            )),
        }
    }

    /// What the controllers are told, given the true loop.
    pub fn design(&self, true_loop: &LoopSpec) -> Design {
        match self {
            DesignSpec::Stated(d) => d.clone(),
            DesignSpec::Loop => Design {
                told: true_loop.clone(),
                plant_gain_min: None,
            },
        }
    }

    /// As written in a file: the table, or the string "loop".
    pub fn to_value(&self) -> toml::Value {
        match self {
            DesignSpec::Loop => toml::Value::String("loop".into()),
            DesignSpec::Stated(d) => {
                let mut t = d.told.to_table();
                t.remove("seed");
                for key in UNTOLD_KEYS {
                    t.remove(*key);
                }
                if let Some(b) = d.plant_gain_min {
                    t.insert("plant_gain_min".into(), b.into());
                }
                toml::Value::Table(t)
            }
        }
    }
}

/// The figures behind [`Telling::told`]: the told loop's for this arm and
/// step.
impl DesignFigures for Design {
    /// The design's figures for this arm and step. Refused while the told
    /// torque limit is `"model"` (unresolved), or when the told loop is
    /// invalid for `n` joints.
    fn figures(&self, n: usize, dt: f64) -> Result<Told> {
        if self.told.model_limits {
            return Err(Error::invalid(
                "design.torque_limit",
                MODEL_LIMITS,
                "must be resolved against the plant's file before a controller is built",
            ));
        }
        let told = &self.told.config;
        let fig = told.sensor_figures(n, dt)?;
        let period = told.control_period;
        let h = period as f64 * dt;
        let mut lag = told.delay_steps as f64 / period as f64;
        if told.qd_estimator == crate::sensing::QdEstimator::Difference {
            lag += (1.0 / (2.0 * std::f64::consts::PI * told.qd_filter_hz) + 0.5 * h) / h;
        }
        let age = (told.delay_steps as f64 / period as f64).round() as usize;
        let torque_limit = told.torque_limit.as_ref().map(|l| match l {
            TorqueLimit::All(l) => vec![*l; n],
            TorqueLimit::PerJoint(v) => v.clone(),
        });
        Ok(Told {
            n,
            dt,
            sigma_q: fig.sigma_q,
            sigma_qd: fig.sigma_qd,
            delay_steps: told.delay_steps,
            control_period: period,
            period: h,
            lag,
            age,
            torque_limit,
            plant_gain_min: self.plant_gain_min,
        })
    }
}

impl Design {
    /// Tells controller parameters `params` of an `n`-joint arm what this
    /// design states, for simulation step `dt`, s; `given` are the keys the
    /// file's own table of that controller sets, which are left as written
    /// (e.g. `delay_prediction = 0` to switch fix 6 off). What a controller
    /// reads, and how, is its own ([`Law::tell`], declared in its module;
    /// by default nothing): `pp_itsmc_robust` takes the noise figures, the
    /// latency, the torque limit, the model-error bound and the design
    /// period ([`crate::control::PpItsmcRobustParams::tell`]).
    ///
    /// [`Law::tell`]: crate::control::step::Law::tell
    pub fn tell(&self, params: &mut AnyParams, given: &[String], n: usize, dt: f64) -> Result<()> {
        params.tell(&Telling::new(self, given, n, dt))
    }
}

/// Serialises a [`LoopSpec`] as its table.
impl Serialize for LoopSpec {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.to_table().serialize(s)
    }
}

/// Serialises a [`DesignSpec`] as its table or "loop".
impl Serialize for DesignSpec {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.to_value().serialize(s)
    }
}
