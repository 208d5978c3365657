//! The open set of controllers: every controller the crate ships is listed
//! once, in [`controllers!`] below, by the type that implements
//! [`Registered`]. The list generates
//!
//! - [`AnyController`], one concrete type (an enum, dispatched statically, so
//!   closed loops and the in-step path store controllers by value and pay no
//!   virtual call), with its forwarding of [`Controller`];
//! - [`AnyParams`], the parameters of any registered controller, read from the
//!   `[name]` table of a TOML file (with the file's line and column on error);
//! - the name lookup (`AnyController::build("pp_itsmc", ...)`, [`names`]) and
//!   its one "unknown controller" error, which lists what exists.
//!
//! Adding a controller touches its own module (a [`super::step::Law`]: its
//! `Params` with serde and their rules, [`super::step::LawParams`], its
//! declared state, what it reads of an experiment's `[design]`,
//! [`Registered::tell`]; the step shell [`super::step::Shell`] gives it
//! `impl Controller` and `impl Registered`), its `pub mod` line in
//! `control/mod.rs` and one line of the list; the bindings, the batch
//! runner, the userdata layout and the telling of `[design]` follow from
//! [`Controller::state_len`], [`Controller::signal_blocks`] and
//! [`AnyParams::tell`].
//!
//! After pydantic-core's validator list and tiktoken's registry (refuses
//! unknown names with the list of known ones).

use std::sync::Arc;

use serde::Serialize;

use super::declared::Declared;
use super::external::External;
use super::registered::Registered;
use super::telling::Telling;
use super::{Controller, StepInputs};
use crate::error::{Error, Result};
use crate::model::SerialChain;

/// The "unknown controller" error (one place, lists the known names).
pub fn unknown(name: &str) -> Error {
    Error::invalid(
        "controller",
        format!("`{name}`"),
        &format!("unknown controller; known: {}", names().join(", ")),
    )
}

/// Generates [`AnyController`] and [`AnyParams`] from the list of
/// registered controllers (`Variant(Type)`), and forwards [`Controller`]
/// (each method through `@forward`, one `match` over the variants).
/// A controller that is not built by name (one defined outside the crate,
/// see [`External`]) is the boxed variant `AnyController::External`.
macro_rules! controllers {
    // One `Controller` method forwarded to the controller a variant holds
    // (`c`), registered or external: one `match` arm per variant.
    (@forward [$($variant:ident),+] $self:expr, $c:ident => $call:expr) => {
        match $self {
            $(AnyController::$variant($c) => $call,)+
            AnyController::External($c) => $call,
        }
    };
    ( $( $variant:ident($ty:ty) ),+ $(,)? ) => {
        /// Any controller, by value (one per simulation in a batch).
        #[allow(clippy::large_enum_variant)]
        #[derive(Debug, Clone)]
        pub enum AnyController {
            $(
                #[doc = concat!("`", stringify!($ty), "`.")]
                $variant($ty),
            )+
            /// A controller defined outside the registry ([`External`]).
            External(Box<dyn External>),
        }

        /// The parameters of any registered controller.
        #[derive(Debug, Clone, PartialEq)]
        pub enum AnyParams {
            $(
                #[doc = concat!("Of `", stringify!($ty), "`.")]
                $variant(<$ty as Registered>::Params),
            )+
        }

        /// Names of the registered controllers, in registration order.
        pub fn names() -> &'static [&'static str] {
            &[$(<$ty as Registered>::NAME),+]
        }

        /// The largest controller state over the registry, for `n` joints.
        pub fn max_state_len(n: usize) -> usize {
            [$(<$ty as Registered>::state_len_for(n)),+].into_iter().max().unwrap_or(0)
        }

        /// The largest signal count over the registry, for `n` joints.
        pub fn max_signals_len(n: usize) -> usize {
            [$(<$ty as Registered>::SIGNAL_BLOCKS.len() * n),+].into_iter().max().unwrap_or(0)
        }

        /// Controller `name`'s state length and signal blocks for `n` joints.
        pub fn shape_of(name: &str, n: usize) -> Result<(usize, &'static [&'static str])> {
            $(
                if name == <$ty as Registered>::NAME {
                    return Ok((<$ty as Registered>::state_len_for(n), <$ty as Registered>::SIGNAL_BLOCKS));
                }
            )+
            Err(unknown(name))
        }

        /// `(name, unit)` of each value of controller `name`'s flat state
        /// for `n` joints.
        pub fn state_names_of(name: &str, n: usize) -> Result<Vec<(String, &'static str)>> {
            $(
                if name == <$ty as Registered>::NAME {
                    return Ok(<$ty as Registered>::state_names_for(n));
                }
            )+
            Err(unknown(name))
        }

        /// What controller `name` declares for generic code (its tuning
        /// rule's scales, named ablations, told keys).
        pub fn declared_of(name: &str) -> Result<Declared> {
            $(
                if name == <$ty as Registered>::NAME {
                    return Ok(Declared {
                        tuning: <$ty as Registered>::TUNING,
                        ablations: <$ty as Registered>::ABLATIONS,
                        told: <$ty as Registered>::TOLD,
                    });
                }
            )+
            Err(unknown(name))
        }

        /// Name and one-line summary of every registered controller.
        pub fn summaries() -> Vec<(&'static str, &'static str)> {
            vec![$((<$ty as Registered>::NAME, <$ty as Registered>::SUMMARY)),+]
        }

        impl AnyParams {
            /// The default (reference) parameters of controller `name`.
            pub fn default_for(name: &str) -> Result<Self> {
                $(
                    if name == <$ty as Registered>::NAME {
                        return Ok(AnyParams::$variant(Default::default()));
                    }
                )+
                Err(unknown(name))
            }

            /// Deserializes the parameters of controller `name` (serde's
            /// errors, with the position of the source, pass through).
            pub fn deserialize_named<'de, D: serde::Deserializer<'de>>(
                name: &str,
                d: D,
            ) -> std::result::Result<Self, D::Error> {
                $(
                    if name == <$ty as Registered>::NAME {
                        return <<$ty as Registered>::Params as serde::Deserialize>::deserialize(d)
                            .map(AnyParams::$variant);
                    }
                )+
                Err(<D::Error as serde::de::Error>::custom(unknown(name).to_string()))
            }

            /// The controller these parameters belong to.
            pub fn name(&self) -> &'static str {
                match self {
                    $(AnyParams::$variant(_) => <$ty as Registered>::NAME,)+
                }
            }

            /// Checks every rule for an arm of `n` joints.
            pub fn validate(&self, n: usize) -> Result<()> {
                match self {
                    $(AnyParams::$variant(p) => <$ty as Registered>::validate(p, n),)+
                }
            }

            /// Takes what `[design]` tells into the parameters (each
            /// controller's [`Registered::tell`]).
            pub fn tell(&mut self, telling: &Telling<'_>) -> Result<()> {
                match self {
                    $(AnyParams::$variant(p) => <$ty as Registered>::tell(p, telling),)+
                }
            }

            /// Builds the controller on the nominal `model`.
            pub fn build(&self, model: Arc<SerialChain>) -> Result<AnyController> {
                match self {
                    $(AnyParams::$variant(p) => {
                        <$ty as Registered>::build(model, p.clone()).map(AnyController::$variant)
                    })+
                }
            }

            /// As a TOML table (every key spelled out).
            pub fn to_table(&self) -> toml::Table {
                let r = match self {
                    $(AnyParams::$variant(p) => toml::Table::try_from(p),)+
                };
                r.expect("controller parameters serialise to a TOML table")
            }
        }

        impl Serialize for AnyParams {
            fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                match self {
                    $(AnyParams::$variant(p) => p.serialize(s),)+
                }
            }
        }

        impl AnyController {
            /// The registered name (`itsmc`, `pp_itsmc`, ...), or an
            /// external controller's kind ([`External::kind`]).
            pub fn kind(&self) -> &'static str {
                match self {
                    $(AnyController::$variant(_) => <$ty as Registered>::NAME,)+
                    AnyController::External(c) => c.kind(),
                }
            }

            /// Builds controller `name` on `model` from a TOML table of its
            /// parameters laid over its defaults (unknown keys refused).
            pub fn build(name: &str, model: Arc<SerialChain>, table: &toml::Table) -> Result<Self> {
                let params = params_from_table(name, table)?;
                params.build(model)
            }

            /// The parameters, for a registered controller.
            pub fn params(&self) -> Option<AnyParams> {
                match self {
                    $(AnyController::$variant(c) => Some(AnyParams::$variant(c.params().clone())),)+
                    AnyController::External(_) => None,
                }
            }

            /// Whether the controller is a registered Rust one (runs without
            /// any foreign runtime: the in-step fast path needs this).
            pub fn is_native(&self) -> bool {
                match self {
                    $(AnyController::$variant(_) => true,)+
                    AnyController::External(_) => false,
                }
            }
        }

        impl Controller for AnyController {
            fn dof(&self) -> usize {
                controllers!(@forward [$($variant),+] self, c => c.dof())
            }

            #[inline]
            fn step_into(&mut self, x: &StepInputs<'_>, tau: &mut [f64]) -> Result<()> {
                controllers!(@forward [$($variant),+] self, c => c.step_into(x, tau))
            }

            fn reset(&mut self) {
                controllers!(@forward [$($variant),+] self, c => c.reset())
            }

            fn state_len(&self) -> usize {
                controllers!(@forward [$($variant),+] self, c => c.state_len())
            }

            fn state_into(&self, out: &mut [f64]) {
                controllers!(@forward [$($variant),+] self, c => c.state_into(out))
            }

            fn set_state(&mut self, state: &[f64]) -> Result<()> {
                controllers!(@forward [$($variant),+] self, c => c.set_state(state))
            }

            fn state_names(&self) -> Vec<(String, &'static str)> {
                controllers!(@forward [$($variant),+] self, c => c.state_names())
            }

            fn signal_names(&self) -> Vec<String> {
                controllers!(@forward [$($variant),+] self, c => c.signal_names())
            }

            fn widening_into(&self, out: &mut [f64]) -> bool {
                controllers!(@forward [$($variant),+] self, c => c.widening_into(out))
            }

            fn signal_blocks(&self) -> &'static [&'static str] {
                controllers!(@forward [$($variant),+] self, c => c.signal_blocks())
            }

            fn signals_into(&self, out: &mut [f64]) {
                controllers!(@forward [$($variant),+] self, c => c.signals_into(out))
            }
        }

        $(
            impl From<$ty> for AnyController {
                fn from(c: $ty) -> Self {
                    AnyController::$variant(c)
                }
            }
        )+
    };
}

/// Parameters of controller `name` from a TOML table laid over its defaults
/// (unknown keys and wrong types refused by serde, the key named), validated
/// only when the controller is built.
pub fn params_from_table(name: &str, table: &toml::Table) -> Result<AnyParams> {
    let mut merged = AnyParams::default_for(name)?.to_table();
    for (k, v) in table {
        merged.insert(k.clone(), v.clone());
    }
    let text = toml::to_string(&merged).map_err(|e| Error::Toml {
        source_name: format!("[{name}]"),
        message: e.to_string(),
    })?;
    params_from_toml(name, &text, &format!("[{name}] table"))
}

/// The parameters of controller `name` from TOML text: its `[name]` table
/// if the file has one (other tables, such as an experiment's, are ignored
/// here), else the file's top-level keys. Parse errors keep the file's line
/// and column; the result is not validated yet.
pub fn params_from_toml(name: &str, text: &str, source_name: &str) -> Result<AnyParams> {
    AnyParams::default_for(name)?;
    let top: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| Error::toml(&e, text, source_name))?;
    let tables: Vec<&str> = names()
        .iter()
        .copied()
        .filter(|n| top.contains_key(*n))
        .collect();
    let de = toml::Deserializer::parse(text).map_err(|e| Error::toml(&e, text, source_name))?;
    if tables.is_empty() {
        return AnyParams::deserialize_named(name, de)
            .map_err(|e| Error::toml(&e, text, source_name));
    }
    if !tables.contains(&name) {
        // A wrong choice of table, not an unreadable file: a parameter error.
        return Err(Error::InFile {
            source_name: source_name.to_string(),
            line: None,
            key: String::new(),
            inner: Box::new(Error::invalid(
                "controller",
                format!("`{name}`"),
                &format!(
                    "no [{name}] table for this controller (the file has [{}])",
                    tables.join("], [")
                ),
            )),
        });
    }
    serde::de::Deserializer::deserialize_map(de, OneTable(name))
        .map_err(|e| Error::toml(&e, text, source_name))
}

/// Every registered controller's table of a TOML document (other tables,
/// such as an experiment's, are ignored), by name; parse errors keep the
/// document's line and column. Not validated yet.
pub fn tables_from_toml(
    text: &str,
    source_name: &str,
) -> Result<std::collections::BTreeMap<String, AnyParams>> {
    let de = toml::Deserializer::parse(text).map_err(|e| Error::toml(&e, text, source_name))?;
    serde::de::Deserializer::deserialize_map(de, AllTables)
        .map_err(|e| Error::toml(&e, text, source_name))
}

struct AllTables;

impl<'de> serde::de::Visitor<'de> for AllTables {
    type Value = std::collections::BTreeMap<String, AnyParams>;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a TOML document of controller tables")
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(
        self,
        mut map: A,
    ) -> std::result::Result<Self::Value, A::Error> {
        let mut out = std::collections::BTreeMap::new();
        while let Some(key) = map.next_key::<String>()? {
            if names().contains(&key.as_str()) {
                let p = map.next_value_seed(NamedSeed(&key))?;
                out.insert(key, p);
            } else {
                map.next_value::<serde::de::IgnoredAny>()?;
            }
        }
        Ok(out)
    }
}

/// Deserializes the parameters of one named controller.
pub struct NamedSeed<'a>(pub &'a str);

impl<'de> serde::de::DeserializeSeed<'de> for NamedSeed<'_> {
    type Value = AnyParams;
    fn deserialize<D: serde::Deserializer<'de>>(
        self,
        d: D,
    ) -> std::result::Result<AnyParams, D::Error> {
        AnyParams::deserialize_named(self.0, d)
    }
}

/// Visits a document's top-level tables, deserializing only `[name]`.
struct OneTable<'a>(&'a str);

impl<'de> serde::de::Visitor<'de> for OneTable<'_> {
    type Value = AnyParams;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "a TOML document with a [{}] table", self.0)
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(
        self,
        mut map: A,
    ) -> std::result::Result<AnyParams, A::Error> {
        let mut found = None;
        while let Some(key) = map.next_key::<String>()? {
            if key == self.0 {
                found = Some(map.next_value_seed(NamedSeed(self.0))?);
            } else {
                map.next_value::<serde::de::IgnoredAny>()?;
            }
        }
        found.ok_or_else(|| serde::de::Error::custom(format!("no [{}] table", self.0)))
    }
}

// ---------------------------------------------------------------------------
// The list. One line per controller.
// ---------------------------------------------------------------------------

controllers! {
    Itsmc(super::Itsmc),
    PpItsmc(super::PpItsmc),
    PpItsmcRobust(super::PpItsmcRobust),
    Ctc(super::Ctc),
    ItsmcSta(super::ItsmcSta),
    BlSmc(super::BlSmc),
    Ppc(super::Ppc),
    AstaStp(super::AstaStp),
    CtcAw(super::ctc_aw::CtcAw),
    Funnel(super::funnel::Funnel),
}
