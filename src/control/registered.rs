//! What a controller implements to be listed in [`super::registry`]: its
//! name, its parameters and how it is built from them. Kept apart from the
//! list itself, so that a controller's module depends on this trait and the
//! list on the controllers, never the other way round.

use std::fmt::Debug;
use std::sync::Arc;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::declared::{Ablation, Tuning};
use super::telling::Telling;
use super::Controller;
use crate::error::Result;
use crate::model::SerialChain;

/// A controller that can be built by name from a TOML table.
pub trait Registered: Controller + Clone + Debug + Sized + 'static {
    /// The name used in TOML tables (`[pp_itsmc]`), sweeps and the CLI.
    const NAME: &'static str;
    /// One line for listings (the `compare --list` command).
    const SUMMARY: &'static str;
    /// The tuning rule's scales of its gains (`compare`; empty: not tuned).
    const TUNING: &'static [Tuning] = &[];
    /// Its named ablations (a sweep's `CONTROLLER.ablation`).
    const ABLATIONS: &'static [Ablation] = &[];
    /// The keys of its table that [`Registered::tell`] may set.
    const TOLD: &'static [&'static str] = &[];
    /// Its parameters (`#[serde(deny_unknown_fields, default)]`; the default
    /// is the controller's reference tuning).
    type Params: Serialize + DeserializeOwned + Default + Clone + PartialEq + Debug + Send + Sync;

    /// Checks the parameters for an arm of `n` joints, naming the offending
    /// parameter (the same rules [`Registered::build`] applies).
    fn validate(params: &Self::Params, n: usize) -> Result<()>;

    /// Takes what the experiment's `[design]` tells (the told loop's
    /// figures, [`Telling::told`]) into the parameters, leaving the keys
    /// the file's own table sets ([`Telling::tells`]) as written. Declared
    /// in the controller's own module; by default it reads no design.
    fn tell(_params: &mut Self::Params, _telling: &Telling<'_>) -> Result<()> {
        Ok(())
    }

    /// Builds the controller on the nominal `model`, refusing invalid
    /// parameters with a reason.
    fn build(model: Arc<SerialChain>, params: Self::Params) -> Result<Self>;

    /// The parameters it was built with.
    fn params(&self) -> &Self::Params;

    /// Length of the flat state ([`Controller::state_len`]) for `n` joints,
    /// known before any instance exists (the in-step userdata is sized from
    /// the largest over the registry).
    fn state_len_for(n: usize) -> usize;

    /// `(name, unit)` of each value of the flat state for `n` joints
    /// ([`Controller::state_names`]), known before any instance exists.
    fn state_names_for(n: usize) -> Vec<(String, &'static str)>;

    /// The signal blocks ([`Controller::signal_blocks`]), each `n` values.
    const SIGNAL_BLOCKS: &'static [&'static str];
}
