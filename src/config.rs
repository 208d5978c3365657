//! The experiment configuration file (`configs/paper.toml`): one schema read
//! by Rust and, through the bindings, by the Python driver. Every table is
//! optional and defaults to the paper's set-up; unknown keys are refused.

use std::path::Path;

use serde::{Deserialize, Serialize};

use std::collections::BTreeMap;

use crate::control::registry::{self, AnyParams};
use crate::control::{AnyController, ItsmcParams, PpItsmcParams};
use crate::design::{Design, DesignSpec, LoopSpec};
use crate::error::{check_vector, qualify, rule, Error, Result};
use crate::model::SerialChain;
use crate::plant::EffectsConfig;
use crate::toml_table::toml_table;
use crate::trajectory::{PaperPath, ReferenceSpec};

toml_table! {
    /// Timing and initial state of a run (the paper leaves them open).
    pub struct RunConfig {
        /// Episode length, s.
        duration: f64 = 20.0,
        /// Simulation (and control) step, s.
        dt: f64 = 0.001,
        /// Transient excluded from the steady-state metrics, s.
        transient: f64 = 2.0,
        /// q(0) - q_d(0), rad.
        q0_offset: Vec<f64> = vec![0.2, -0.1, 0.15],
        /// q'(0), rad/s.
        qd0: Vec<f64> = vec![0.0, 0.0, 0.0],
    }
}

toml_table! {
    /// The plant's model: which MJCF (for MuJoCo) and how its links are scaled.
    pub struct ModelConfig {
        /// MJCF file of the plant, relative to the TOML file's folder or
        /// absolute; `None` is `models/arm3dof/arm3dof.xml` (or `robot`'s).
        mjcf: Option<String> = None,
        /// A shipped robot by name (`prescribed.robots.names()`: `panda`,
        /// `iiwa`, `ur5e`, `arm3dof`); exclusive with `mjcf`.
        robot: Option<String> = None,
        /// Rotor inertia (kg m^2) added to every arm joint's armature in the
        /// MJCF before both the nominal model and the plant are made of it: a
        /// property of the motors the controller knows (`None`: the file's).
        armature: Option<f64> = None,
        /// Nominal-model TOML (`None`: the built-in arm).
        nominal: Option<String> = None,
        /// Every link's mass and inertia times this in the plant (paper: 1.3).
        mass_scale: f64 = 1.3,
        /// The end effector: a site or body of the MJCF (`None`: a site named
        /// `end_effector`, or the shipped robot's own).
        end_effector: Option<String> = None,
        /// The arm's hinges by name, base to tip, in a file with more joints (a
        /// gripper's fingers); `None`: every hinge of the chain to the end
        /// effector.
        joints: Option<Vec<String>> = None,
        /// Which of the MJCF's joint effects the controllers' nominal model
        /// knows (`Link::damping`, `Link::frictionloss`); empty (the default):
        /// neither, both are plant effects only. Not with `nominal`, whose
        /// file states its own.
        #[serde(skip_serializing_if = "Vec::is_empty")]
        nominal_knows: Vec<JointEffect> = Vec::new(),
    }
}

/// A joint effect of the MJCF the nominal model may know
/// (`[model] nominal_knows`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum JointEffect {
    /// Viscous joint damping (`damping`): `d qd`.
    Damping,
    /// Dry joint friction (`frictionloss`): `f sign(qd)`.
    Frictionloss,
}

/// A whole experiment: the tables `run`, `model`, `plant`, `path`, and one
/// table per controller, named as registered (`[itsmc]`, `[pp_itsmc]`, ...;
/// see [`crate::control::registry`]). A controller without a table runs with
/// its defaults. Unknown tables and keys are refused. Two configurations are
/// equal when they run the same: a table that spells out a controller's
/// defaults equals no table.
#[derive(Debug, Clone, Default)]
pub struct ExperimentConfig {
    /// Timing and initial state.
    pub run: RunConfig,
    /// Plant model and uncertainty.
    pub model: ModelConfig,
    /// Friction and disturbance.
    pub plant: EffectsConfig,
    /// The Cartesian path (eq. 27).
    pub path: PaperPath,
    /// The reference (`[reference]`, default: `kind = "paper"`, the path
    /// above through the elbow arm's IK).
    pub reference: ReferenceSpec,
    /// The true loop (`[loop]`; default: the paper's ideal loop).
    pub true_loop: LoopSpec,
    /// What the controllers are told (`[design]` or `design = "loop"`;
    /// default: the ideal loop, no model-error bound).
    pub design: DesignSpec,
    /// The controllers' tables given in the file, by registered name.
    pub controllers: BTreeMap<String, AnyParams>,
    /// The keys each controller table of the file sets (what a design
    /// leaves as written).
    pub given: BTreeMap<String, Vec<String>>,
    /// Write `[loop]` and `[design]` even when they are the defaults (the
    /// configuration written beside results: [`Self::resolved`]).
    spell_out: bool,
}

impl PartialEq for ExperimentConfig {
    fn eq(&self, other: &Self) -> bool {
        self.run == other.run
            && self.model == other.model
            && self.plant == other.plant
            && self.path == other.path
            && self.reference == other.reference
            && self.true_loop == other.true_loop
            && self.design == other.design
            && registry::names()
                .iter()
                .all(|n| self.params(n).ok() == other.params(n).ok())
    }
}

/// The paper's pair, always spelled out in a written configuration.
const PAPER_CONTROLLERS: [&str; 2] = ["itsmc", "pp_itsmc"];

impl Serialize for ExperimentConfig {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let names = self.controller_names();
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("run", &self.run)?;
        m.serialize_entry("model", &self.model)?;
        m.serialize_entry("plant", &self.plant)?;
        m.serialize_entry("path", &self.path)?;
        if self.reference != ReferenceSpec::Paper {
            m.serialize_entry("reference", &self.reference)?;
        }
        if self.spell_out || self.true_loop != LoopSpec::default() {
            m.serialize_entry("loop", &self.true_loop)?;
        }
        if self.spell_out || self.design != DesignSpec::default() {
            m.serialize_entry("design", &self.design)?;
        }
        for name in names {
            let p = self.params(name).map_err(serde::ser::Error::custom)?;
            m.serialize_entry(name, &p)?;
        }
        m.end()
    }
}

impl<'de> Deserialize<'de> for ExperimentConfig {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Tables;
        impl<'de> serde::de::Visitor<'de> for Tables {
            type Value = ExperimentConfig;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an experiment: tables run, model, plant, path and controller tables")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> std::result::Result<ExperimentConfig, A::Error> {
                let mut cfg = ExperimentConfig::default();
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "run" => cfg.run = map.next_value()?,
                        "model" => cfg.model = map.next_value()?,
                        "plant" => cfg.plant = map.next_value()?,
                        "path" => cfg.path = map.next_value()?,
                        "reference" => cfg.reference = map.next_value()?,
                        "loop" => {
                            cfg.true_loop = LoopSpec::from_value(map.next_value()?)
                                .map_err(|(_, e)| serde::de::Error::custom(e.to_string()))?
                        }
                        "design" => {
                            cfg.design = DesignSpec::from_value(map.next_value()?)
                                .map_err(|(_, e)| serde::de::Error::custom(e.to_string()))?
                        }
                        name if registry::names().contains(&name) => {
                            let p = map.next_value_seed(registry::NamedSeed(name))?;
                            // Given (its keys are known only to `from_toml_str`).
                            cfg.given.insert(key.clone(), Vec::new());
                            cfg.controllers.insert(key, p);
                        }
                        other => {
                            return Err(serde::de::Error::custom(format!(
                                "unknown table `{other}`: an experiment has the tables run, model, \
                                 plant, path, reference, loop, design and one per controller ({})",
                                registry::names().join(", ")
                            )))
                        }
                    }
                }
                Ok(cfg)
            }
        }
        d.deserialize_map(Tables)
    }
}

impl ExperimentConfig {
    /// Parses and validates TOML text for an arm of `n` joints.
    ///
    /// Per-joint keys (those whose default is a list: `run.q0_offset`,
    /// `run.qd0`, `psi0`, `psi_inf`, `phi0`, ...) take a scalar for every
    /// joint, or a list of n; a list default that is the same for every
    /// joint stands for any n. On an arm of n != 3 joints a controller
    /// table without `psi0` gets [`psi0_with_margin`] of the initial error
    /// (Table I's psi0 is for the paper's 3 joints).
    pub fn from_toml_str(text: &str, source_name: &str, n: usize) -> Result<Self> {
        let mut doc: toml::Table =
            toml::from_str(text).map_err(|e| Error::toml(&e, text, source_name))?;
        // [loop] and [design] are read apart, each error placed at its key.
        let place = |(key, e): (String, Error)| e.in_file(text, source_name, &key);
        let true_loop = match doc.remove("loop") {
            Some(v) => LoopSpec::from_value(v).map_err(place)?,
            None => LoopSpec::default(),
        };
        let design = match doc.remove("design") {
            Some(v) => DesignSpec::from_value(v).map_err(place)?,
            None => DesignSpec::default(),
        };
        let given: BTreeMap<String, Vec<String>> = registry::names()
            .iter()
            .filter_map(|name| match doc.get(*name) {
                Some(toml::Value::Table(t)) => {
                    Some((name.to_string(), t.keys().cloned().collect()))
                }
                _ => None,
            })
            .collect();
        per_joint_defaults(&mut doc, n);
        let mut cfg: ExperimentConfig =
            toml::Value::Table(doc)
                .try_into()
                .map_err(|e: toml::de::Error| {
                    // Typed errors carry no position in a rebuilt table: place
                    // them through the original text.
                    toml::from_str::<ExperimentConfig>(text)
                        .err()
                        .filter(|orig| orig.message() == e.message())
                        .map(|orig| Error::toml(&orig, text, source_name))
                        .unwrap_or(Error::Toml {
                            source_name: source_name.to_string(),
                            message: e.message().to_string(),
                        })
                })?;
        cfg.true_loop = true_loop;
        cfg.design = design;
        cfg.given = given;
        cfg.check(n)
            .map_err(|(key, e)| e.in_file(text, source_name, &key))?;
        Ok(cfg)
    }

    /// Reads and validates a TOML file.
    pub fn from_toml_file(path: impl AsRef<Path>, n: usize) -> Result<Self> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &path.display().to_string(), n)
    }

    /// Checks every table.
    pub fn validate(&self, n: usize) -> Result<()> {
        self.check(n).map_err(|(_, e)| e)
    }

    /// [`Self::validate`], with the full TOML key of the offending value
    /// (e.g. `pp_itsmc.psi0[1]`) beside the error, to place it in a file.
    fn check(&self, n: usize) -> std::result::Result<(), (String, Error)> {
        // Names are already full keys (`run.dt`, `plant.friction_scale`) or
        // relative to a table (`psi0[1]` in `[pp_itsmc]`).
        let at = |table: &'static str| {
            move |e: Error| {
                let name = e.param_name().unwrap_or_default();
                let key = match table {
                    "plant" if name.starts_with("friction.") => {
                        qualify("plant.friction_model", &name["friction.".len()..])
                    }
                    "plant" if name.starts_with("disturbance.") => {
                        qualify("plant.disturbance_model", &name["disturbance.".len()..])
                    }
                    _ => name.to_string(),
                };
                (key, e)
            }
        };
        let run = at("run");
        rule::positive("run.duration", self.run.duration).map_err(run)?;
        rule::positive("run.dt", self.run.dt).map_err(run)?;
        rule::non_negative("run.transient", self.run.transient).map_err(run)?;
        if self.run.dt > self.run.duration {
            return Err(run(Error::invalid(
                "run.dt",
                self.run.dt,
                "must not exceed run.duration",
            )));
        }
        // The loop's step-dependent keys (the noise cut-off against the
        // Nyquist frequency of run.dt).
        self.true_loop
            .config
            .validate_for_step(self.run.dt)
            .map_err(|e| {
                let name = e.param_name().unwrap_or_default().to_string();
                (qualify("loop", &name), e)
            })?;
        check_vector("run.q0_offset", &self.run.q0_offset, n).map_err(run)?;
        check_vector("run.qd0", &self.run.qd0, n).map_err(run)?;
        rule::positive("model.mass_scale", self.model.mass_scale).map_err(at("model"))?;
        crate::plant::PlantEffects::new(self.plant.clone(), n).map_err(at("plant"))?;
        self.path.validate().map_err(at("path"))?;
        self.reference
            .validate(n)
            .map_err(|e| (qualify("reference", e.param_name().unwrap_or_default()), e))?;
        if let Some(a) = self.model.armature {
            rule::non_negative("model.armature", a).map_err(at("model"))?;
        }
        let knows = &self.model.nominal_knows;
        if (1..knows.len()).any(|k| knows[..k].contains(&knows[k])) {
            return Err(at("model")(Error::invalid(
                "model.nominal_knows",
                format!("{knows:?}"),
                "names an effect twice",
            )));
        }
        if !knows.is_empty() && self.model.nominal.is_some() {
            return Err(at("model")(Error::invalid(
                "model.nominal_knows",
                format!("{knows:?}"),
                "applies to the nominal model read from the MJCF; a `nominal` file states its own damping and frictionloss",
            )));
        }
        if self.model.mjcf.is_some() && self.model.robot.is_some() {
            return Err((
                "model.robot".into(),
                Error::invalid(
                    "model.robot",
                    self.model.robot.as_deref().unwrap_or_default(),
                    "give either model.robot or model.mjcf, not both",
                ),
            ));
        }
        for name in self.controller_names() {
            let p = self.params(name).map_err(|e| (name.to_string(), e))?;
            p.validate(n).map_err(|e| {
                let key = qualify(name, e.param_name().unwrap_or_default());
                (key, e)
            })?;
        }
        let pp = self.pp_itsmc();
        for i in 0..n {
            let e0 = self.run.q0_offset[i];
            let (lo, hi) = (-pp.delta_l * pp.psi0[i], pp.delta_u * pp.psi0[i]);
            if !(e0 > lo && e0 < hi) {
                return Err(run(Error::invalid(
                    &format!("run.q0_offset[{i}]"),
                    e0,
                    &format!("the initial error must lie strictly inside (-delta_l psi0, delta_u psi0) = ({lo}, {hi})"),
                )));
            }
        }
        Ok(())
    }

    /// The same configuration with every default that depends on the arm
    /// spelled out (the paper's friction and disturbance models), as written
    /// beside a run's results.
    pub fn resolved(&self, n: usize) -> ExperimentConfig {
        let mut c = self.clone();
        c.spell_out = true;
        if c.plant.friction_model.is_none() {
            c.plant.friction_model = Some(crate::plant::Friction::paper(n));
        }
        if c.plant.disturbance_model.is_none() && n == 3 {
            c.plant.disturbance_model = Some(crate::plant::Disturbance::paper());
        }
        c
    }

    /// The controllers this configuration describes: the paper's pair, then
    /// every other table the file gives, in registration order (a table
    /// filled in for another arm's joint count is not one the file gives).
    pub fn controller_names(&self) -> Vec<&'static str> {
        registry::names()
            .iter()
            .copied()
            .filter(|n| PAPER_CONTROLLERS.contains(n) || self.given.contains_key(*n))
            .collect()
    }

    /// The parameters of controller `name`: its table, or its defaults.
    pub fn params(&self, name: &str) -> Result<AnyParams> {
        match self.controllers.get(name) {
            Some(p) => Ok(p.clone()),
            None => AnyParams::default_for(name),
        }
    }

    /// Controller `name` of this configuration on the nominal `model`,
    /// told what `[design]` states ([`Design::tell`]).
    pub fn controller(
        &self,
        name: &str,
        model: std::sync::Arc<SerialChain>,
    ) -> Result<AnyController> {
        self.told_params(name, model.dof())?.build(model)
    }

    /// The parameters of controller `name` for an `n`-joint arm as the
    /// controller is built with them: its table (or defaults), told what
    /// `[design]` states.
    pub fn told_params(&self, name: &str, n: usize) -> Result<AnyParams> {
        let mut p = self.params(name)?;
        let given = self.given.get(name).cloned().unwrap_or_default();
        self.design().tell(&mut p, &given, n, self.run.dt)?;
        Ok(p)
    }

    /// What the controllers are told: `[design]`, or the true loop for
    /// `design = "loop"`.
    pub fn design(&self) -> Design {
        self.design.design(&self.true_loop)
    }

    /// The same configuration with `torque_limit = "model"` in `[loop]`
    /// and `[design]` replaced by the plant file's `limits` (one per joint,
    /// `inf` where none).
    pub fn with_model_limits(&self, limits: &[f64]) -> Result<ExperimentConfig> {
        let mut c = self.clone();
        c.true_loop = self.true_loop.with_model_limits(limits, "loop")?;
        if let DesignSpec::Stated(d) = &self.design {
            let mut d = d.clone();
            d.told = d.told.with_model_limits(limits, "design")?;
            c.design = DesignSpec::Stated(d);
        }
        Ok(c)
    }

    /// The ITSMC parameters (its table or Table I).
    pub fn itsmc(&self) -> ItsmcParams {
        match self.controllers.get("itsmc") {
            Some(AnyParams::Itsmc(p)) => p.clone(),
            _ => ItsmcParams::default(),
        }
    }

    /// The PP-ITSMC parameters (its table or Table I).
    ///
    /// Its envelope group is also the experiment's prescribed performance:
    /// see [`ENVELOPE_TABLE`].
    pub fn pp_itsmc(&self) -> PpItsmcParams {
        match self.controllers.get("pp_itsmc") {
            Some(AnyParams::PpItsmc(p)) => p.clone(),
            _ => PpItsmcParams::default(),
        }
    }

    /// The configuration as TOML (written beside every run's results).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a configuration serialises")
    }

    /// Number of control steps in the run: `round(duration / dt)`.
    pub fn steps(&self) -> usize {
        (self.run.duration / self.run.dt).round() as usize
    }
}

/// The controller table whose envelope group (`delta_l`, `delta_u`, `mu`,
/// `psi0`, `psi_inf`) is the experiment's prescribed performance psi(t)
/// (eq. 13): every run of the experiment is judged by it, whatever its
/// controller. The paper's specification is PP-ITSMC's Table I, so it is
/// the `[pp_itsmc]` table (or its defaults). Generic code reads the
/// envelope through this name, never the controller's.
pub const ENVELOPE_TABLE: &str = "pp_itsmc";

/// psi(0) of a joint whose initial error is `e0`: 1.5 |e0| / delta (delta =
/// delta_u for e0 >= 0, delta_l below), so the initial error sits at two
/// thirds of the band, and at least 10 psi_inf (psi decays from above
/// psi_inf, eq. 13).
pub fn psi0_with_margin(e0: f64, delta_l: f64, delta_u: f64, psi_inf: f64) -> f64 {
    let delta = if e0 >= 0.0 { delta_u } else { delta_l };
    (1.5 * e0.abs() / delta).max(10.0 * psi_inf)
}

/// Spreads per-joint keys over `n` joints in the parsed document `doc`
/// (see [`ExperimentConfig::from_toml_str`]): scalars become n copies, list
/// defaults the same for every joint are written for n joints when the
/// file leaves them out, and on n != 3 joints a missing `psi0` of a table
/// with `psi0`, `delta_l`, `delta_u` and `psi_inf` is [`psi0_with_margin`]
/// of `run.q0_offset`.
fn per_joint_defaults(doc: &mut toml::Table, n: usize) {
    use toml::Value;
    let number = |v: &Value| match v {
        Value::Float(x) => Some(*x),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    };
    let spread = |table: &mut toml::Table, defaults: &toml::Table, skip: &[&str]| {
        for (key, default) in defaults {
            let Value::Array(d) = default else { continue };
            if !d.iter().all(|x| number(x).is_some()) {
                continue;
            }
            match table.get(key) {
                Some(v) => {
                    if let Some(x) = number(v) {
                        table.insert(key.clone(), Value::Array(vec![Value::Float(x); n]));
                    }
                }
                None if d.len() != n && !skip.contains(&key.as_str()) => {
                    let first = d.first().and_then(number);
                    if let Some(x) = first.filter(|x| d.iter().all(|y| number(y) == Some(*x))) {
                        table.insert(key.clone(), Value::Array(vec![Value::Float(x); n]));
                    }
                }
                None => {}
            }
        }
    };
    let run_defaults = toml::Table::try_from(RunConfig::default()).expect("serialises");
    if let Some(Value::Table(run)) = doc.get_mut("run") {
        spread(run, &run_defaults, &[]);
    }
    let e0: Option<Vec<f64>> = match doc.get("run").and_then(|r| r.get("q0_offset")) {
        Some(Value::Array(a)) => a.iter().map(number).collect(),
        _ => run_defaults
            .get("q0_offset")
            .and_then(|v| v.as_array())
            .and_then(|a| a.iter().map(number).collect()),
    };
    for name in registry::names() {
        let Ok(defaults) = AnyParams::default_for(name).map(|p| p.to_table()) else {
            continue;
        };
        let has_psi = ["psi0", "psi_inf", "delta_l", "delta_u"]
            .iter()
            .all(|k| defaults.contains_key(*k));
        let given = doc.contains_key(*name);
        if !given && (n == 3 || !has_psi) {
            // No table: the defaults, as before (Table I on 3 joints).
            if n == 3 {
                continue;
            }
        }
        let entry = doc
            .entry(name.to_string())
            .or_insert_with(|| Value::Table(toml::Table::new()));
        let Value::Table(table) = entry else { continue };
        spread(table, &defaults, &["psi0"]);
        if n != 3 && has_psi && !table.contains_key("psi0") {
            let get = |k: &str| table.get(k).or(defaults.get(k)).cloned();
            let (dl, du) = (
                get("delta_l").as_ref().and_then(number),
                get("delta_u").as_ref().and_then(number),
            );
            let pinf: Option<Vec<f64>> = match get("psi_inf") {
                Some(Value::Array(a)) => a.iter().map(number).collect(),
                _ => None,
            };
            if let (Some(dl), Some(du), Some(pinf), Some(e0)) = (dl, du, pinf, e0.as_ref()) {
                if e0.len() == n {
                    // A psi_inf of the wrong length is reported by validation.
                    let floor = |i: usize| if pinf.len() == n { pinf[i] } else { 0.0 };
                    let psi0 = (0..n)
                        .map(|i| Value::Float(psi0_with_margin(e0[i], dl, du, floor(i))))
                        .collect();
                    table.insert("psi0".into(), Value::Array(psi0));
                }
            }
        }
        if !given && table.is_empty() {
            doc.remove(*name);
        }
    }
}
