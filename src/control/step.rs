//! The step shell every registered controller runs in: [`Shell`] holds a
//! control law ([`Law`]: its design, immutable after construction) and owns
//! what every law shares,
//!
//! - the time bookkeeping `[has_prev, t_prev]` and the elapsed time of the
//!   discrete-time convention of [`super`];
//! - the input checks;
//! - the per-joint state ([`JointState`], declared with
//!   [`crate::joint_state!`]) double-buffered: a call fills the next state
//!   and commits it only on success, so a failed call changes nothing;
//! - the nominal-model computed torque `tau = RNEA^(q, q', a)` with its
//!   workspace, and the finiteness checks of the torque and the next state
//!   (a law may then bound what it applies, [`Law::bound_output`]);
//! - the flat state (`state_into`, a checked `set_state` naming the bad
//!   field), the signals and the registration;
//! - a copy of the parameters ([`Shell::params`]).
//!
//! A law's file then holds its law: the acceleration command `a` and the
//! next state of each joint ([`Law::command`], which gets what the shell
//! lends it as [`Buffers`]). What most laws would write the same way has a
//! default: no scratch ([`Law::work`]), a zero initial state
//! ([`Law::initial`]), the step's values ([`StepValues`]) logged one block
//! each and the first of them checked finite ([`Law::signals_into`],
//! [`Law::step_checked`]); the parameters' rules are theirs
//! ([`LawParams::validate`]).

use std::fmt::Debug;
use std::sync::Arc;

use super::declared::{Ablation, Tuning};
pub use super::params::LawParams;
use super::state::{self, JointState};
use super::telling::Telling;
use super::{elapsed, indexed_blocks, Controller, Registered, StepInputs};
use crate::error::{check_finite, Error, Result};
use crate::model::{SerialChain, Workspace};
use crate::performance::PerformanceFunction;

/// One call's inputs, as the shell hands them to the law: the checked
/// [`StepInputs`] (`x.t`, `x.q`, ... through `Deref`) and the time since
/// the previous call.
#[derive(Debug, Clone, Copy)]
pub struct Inputs<'a> {
    /// This call's time, measured state and reference.
    pub step: StepInputs<'a>,
    /// Time since the previous call (0 at the first), s.
    pub dt: f64,
    /// Whether a previous call exists.
    pub has_prev: bool,
    /// Time of the previous call (0 without one), s.
    pub t_prev: f64,
}

impl<'a> std::ops::Deref for Inputs<'a> {
    type Target = StepInputs<'a>;

    fn deref(&self) -> &StepInputs<'a> {
        &self.step
    }
}

/// A control law on the nominal model, run by [`Shell`].
pub trait Law: Clone + Debug + Send + Sync + Sized + 'static {
    /// The registered name ([`Registered::NAME`]).
    const NAME: &'static str;
    /// One line for listings ([`Registered::SUMMARY`]).
    const SUMMARY: &'static str;
    /// Its name in error messages (`PP-ITSMC`).
    const LABEL: &'static str;
    /// The signal blocks, each one value per joint.
    const SIGNAL_BLOCKS: &'static [&'static str];
    /// Its tuning rule's scales ([`Registered::TUNING`]).
    const TUNING: &'static [Tuning] = &[];
    /// Its named ablations ([`Registered::ABLATIONS`]).
    const ABLATIONS: &'static [Ablation] = &[];
    /// The keys of its table a `[design]` tells ([`Registered::TOLD`]).
    const TOLD: &'static [&'static str] = &[];
    /// Its parameters ([`Registered::Params`]), with their rules.
    type Params: LawParams;
    /// The saved state of one joint (empty for a law without memory: then
    /// the flat state is empty and time is not checked).
    type Joint: JointState;
    /// One joint's values of the latest call that are not state (the
    /// logged signals' sources), double-buffered like the state.
    type Step: StepValues;
    /// Scratch the law needs besides the shell's (`()` for none).
    type Work: Clone + Debug + Default + Send + Sync;

    /// Takes what the experiment's `[design]` tells into the parameters
    /// ([`Registered::tell`]); by default the law reads no design.
    fn tell(_params: &mut Self::Params, _telling: &Telling<'_>) -> Result<()> {
        Ok(())
    }
    /// The design: the parameters and what is derived from them (the
    /// shell keeps a copy of the parameters for [`Shell::params`]).
    fn design(model: &SerialChain, params: Self::Params) -> Result<Self>;
    /// Its scratch for `n` joints; by default the empty one.
    fn work(&self, _n: usize) -> Self::Work {
        Self::Work::default()
    }
    /// Joint `i`'s state before the first call; by default every field 0.
    fn initial(&self, _i: usize) -> Self::Joint {
        Self::Joint::default()
    }
    /// Joint `i`'s values before the first call (the signals of a fresh
    /// controller).
    fn initial_step(&self, _i: usize) -> Self::Step {
        Self::Step::default()
    }

    /// The law: from the previous state `b.prev`, this call's acceleration
    /// command `b.acc` (the torque is `RNEA^(q, q', acc)`), next state
    /// `b.next` and values `b.steps`.
    fn command(&self, x: &Inputs<'_>, b: Buffers<'_, Self>) -> Result<()>;

    /// The state the torque is computed at, when not the measured one
    /// (a prediction written by [`Law::command`] into `work`).
    fn evaluated_at(_work: &Self::Work) -> Option<(&[f64], &[f64])> {
        None
    }

    /// After the torque `tau` is computed (finite): adjusts the next state
    /// (saturation bookkeeping).
    fn after_torque(&self, _x: &Inputs<'_>, _tau: &[f64], _b: Buffers<'_, Self>) -> Result<()> {
        Ok(())
    }

    /// The torque the law applies, from the computed torque `tau` (finite,
    /// the call otherwise accepted): a law told its actuators' limits
    /// saturates it here. By default the computed torque is applied.
    #[inline(always)]
    fn bound_output(&self, _tau: &mut [f64]) {}

    /// A value of `step` that must be finite for the call to succeed
    /// (NaN-poisoned sum, see [`JointState::poison`]), and its name; by
    /// default its first value ([`StepValues`]) under the first signal
    /// block's name (`s` for the sliding-mode laws), none without values.
    #[inline]
    fn step_checked(step: &Self::Step) -> Option<(&'static str, f64)> {
        let values = step.values();
        values
            .as_ref()
            .first()
            .map(|&x| (Self::SIGNAL_BLOCKS[0], x))
    }

    /// Writes the latest signals, blocks of n in [`Law::SIGNAL_BLOCKS`]
    /// order; by default each joint's [`StepValues`], one block each.
    fn signals_into(&self, _joints: &[Self::Joint], steps: &[Self::Step], out: &mut [f64]) {
        values_into(steps, out);
    }

    /// The envelope widening W_i (rad) the latest call's state `joints`
    /// states ([`Controller::widening_into`]); by default none.
    fn widening_into(&self, _joints: &[Self::Joint], _out: &mut [f64]) -> bool {
        false
    }
}

/// One joint's values of a call ([`Law::Step`]) as numbers, one per signal
/// block: what a law logs and checks by default.
pub trait StepValues: Copy + Default + Debug + PartialEq + Send + Sync {
    /// The values (an array, one per block; empty for none).
    type Values: AsRef<[f64]>;
    /// This step's values.
    fn values(&self) -> Self::Values;
}

/// No values.
impl StepValues for () {
    type Values = [f64; 0];
    #[inline]
    fn values(&self) -> [f64; 0] {
        []
    }
}

/// One value (one block).
impl StepValues for f64 {
    type Values = [f64; 1];
    #[inline]
    fn values(&self) -> [f64; 1] {
        [*self]
    }
}

/// `B` values (`B` blocks).
impl<const B: usize> StepValues for [f64; B]
where
    [f64; B]: Default,
{
    type Values = [f64; B];
    #[inline]
    fn values(&self) -> [f64; B] {
        *self
    }
}

/// Writes each joint's [`StepValues`] as blocks of n (block-major:
/// value `b` of joint `i` at `b n + i`).
#[inline]
pub fn values_into<S: StepValues>(steps: &[S], out: &mut [f64]) {
    let n = steps.len();
    for (i, step) in steps.iter().enumerate() {
        for (b, &x) in step.values().as_ref().iter().enumerate() {
            out[b * n + i] = x;
        }
    }
}

/// What a call lends the law ([`Law::command`], [`Law::after_torque`]):
/// the nominal model with the shell's workspace, the previous state, and the
/// buffers it fills (committed by the shell only when the call succeeds).
pub struct Buffers<'a, L: Law> {
    /// The nominal model.
    pub model: &'a SerialChain,
    /// The shell's scratch for the model's algorithms.
    pub ws: &'a mut Workspace,
    /// The state per joint before this call.
    pub prev: &'a [L::Joint],
    /// The next state per joint.
    pub next: &'a mut [L::Joint],
    /// This call's values per joint.
    pub steps: &'a mut [L::Step],
    /// The acceleration command (the torque is `RNEA^(q, q', acc)`).
    pub acc: &'a mut [f64],
    /// The law's scratch.
    pub work: &'a mut L::Work,
}

/// A call's scratch: the state and values it fills, committed only on
/// success, the acceleration command and the law's scratch.
#[derive(Debug, Clone)]
struct Scratch<L: Law> {
    joints: Vec<L::Joint>,
    steps: Vec<L::Step>,
    acc: Vec<f64>,
    work: L::Work,
}

impl<L: Law> Scratch<L> {
    /// The buffers of one call on `model` with workspace `ws`, after the
    /// state `prev`.
    #[inline]
    fn lend<'a>(
        &'a mut self,
        model: &'a SerialChain,
        ws: &'a mut Workspace,
        prev: &'a [L::Joint],
    ) -> Buffers<'a, L> {
        Buffers {
            model,
            ws,
            prev,
            next: &mut self.joints,
            steps: &mut self.steps,
            acc: &mut self.acc,
            work: &mut self.work,
        }
    }
}

/// A law with an envelope psi per joint (`pp_itsmc`, `pp_itsmc_robust`,
/// `ppc`, `funnel`): its shell gives [`Shell::performance`].
pub trait Enveloped: Law {
    /// psi of each joint.
    fn psi(&self) -> &[PerformanceFunction];
}

/// `enveloped!(XLaw);`: [`Enveloped`] for a law whose field `psi` holds
/// psi per joint.
macro_rules! enveloped {
    ($law:ty) => {
        impl $crate::control::step::Enveloped for $law {
            fn psi(&self) -> &[$crate::performance::PerformanceFunction] {
                &self.psi
            }
        }
    };
}
pub(crate) use enveloped;

/// A controller: a [`Law`] in the step shell.
#[derive(Debug, Clone)]
pub struct Shell<L: Law> {
    model: Arc<SerialChain>,
    params: L::Params,
    law: L,
    has_prev: bool,
    t_prev: f64,
    joints: Vec<L::Joint>,
    steps: Vec<L::Step>,
    next: Scratch<L>,
    out: Vec<f64>,
    ws: Workspace,
}

impl<L: Enveloped> Shell<L> {
    /// The performance function psi of joint `i` (0-based);
    /// `pp_itsmc_robust`'s unwidened, `ppc`'s of the position.
    pub fn performance(&self, i: usize) -> &PerformanceFunction {
        &self.law().psi()[i]
    }
}

impl<L: Law> Shell<L> {
    /// Whether the law has a state (then the flat state has the header).
    const STATEFUL: bool = <L::Joint as JointState>::WIDTH > 0;

    /// Builds the controller on the nominal `model`, refusing invalid parameters.
    pub fn new(model: Arc<SerialChain>, params: L::Params) -> Result<Self> {
        let n = model.dof();
        params.validate(n)?;
        let law = L::design(&model, params.clone())?;
        let next = Scratch {
            joints: vec![L::Joint::default(); n],
            steps: vec![L::Step::default(); n],
            acc: vec![0.0; n],
            work: law.work(n),
        };
        let mut c = Shell {
            joints: vec![L::Joint::default(); n],
            steps: vec![L::Step::default(); n],
            next,
            out: vec![0.0; n],
            ws: Workspace::new(n),
            has_prev: false,
            t_prev: 0.0,
            model,
            params,
            law,
        };
        c.reset();
        Ok(c)
    }

    /// The law's design (parameters and derived quantities).
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The parameters.
    pub fn params(&self) -> &L::Params {
        &self.params
    }

    /// The nominal model.
    pub fn model(&self) -> &Arc<SerialChain> {
        &self.model
    }

    /// The per-joint state of the latest call.
    pub fn joints(&self) -> &[L::Joint] {
        &self.joints
    }

    /// The per-joint values of the latest call.
    pub fn steps(&self) -> &[L::Step] {
        &self.steps
    }

    /// One block of the latest signals (in [`Law::SIGNAL_BLOCKS`] order),
    /// one value per joint.
    pub fn signal(&self, block: usize) -> Vec<f64> {
        let n = self.dof();
        let mut all = vec![0.0; L::SIGNAL_BLOCKS.len() * n];
        self.signals_into(&mut all);
        all[block * n..(block + 1) * n].to_vec()
    }

    /// The first non-finite value of the next state of joint `i`, named.
    #[cold]
    fn non_finite(&self, i: usize) -> Error {
        let (name, value) = L::step_checked(&self.next.steps[i])
            .filter(|(_, x)| !x.is_finite())
            .map(|(name, x)| (name.to_string(), x))
            .or_else(|| {
                let j = &self.next.joints[i];
                (0..<L::Joint as JointState>::WIDTH)
                    .find(|&k| !j.slot(k).is_finite())
                    .map(|k| (state::slot_name(L::Joint::FIELDS, k), j.slot(k)))
            })
            .unwrap_or_else(|| ("?".to_string(), f64::NAN));
        Error::NonFinite {
            name: format!("{} state {name} (joint {})", L::LABEL, i + 1),
            index: i,
            value,
        }
    }
}

/// `(name, unit)` of each value of law `L`'s flat state for `n` joints.
pub fn state_names<L: Law>(n: usize) -> Vec<(String, &'static str)> {
    state::flat_names(L::Joint::FIELDS, n, Shell::<L>::STATEFUL)
}

impl<L: Law> Controller for Shell<L> {
    fn dof(&self) -> usize {
        self.model.dof()
    }

    #[inline]
    fn step_into(&mut self, step: &StepInputs<'_>, tau: &mut [f64]) -> Result<()> {
        let n = self.dof();
        step.check(n, tau.len())?;
        let (t, q, qd) = (step.t, step.q, step.qd);
        let dt = if Self::STATEFUL {
            elapsed(self.has_prev, self.t_prev, t)?
        } else {
            0.0
        };
        let x = Inputs {
            step: *step,
            dt,
            has_prev: self.has_prev,
            t_prev: self.t_prev,
        };
        let b = self.next.lend(&self.model, &mut self.ws, &self.joints);
        self.law.command(&x, b)?;
        let (qa, qda) = L::evaluated_at(&self.next.work).unwrap_or((q, qd));
        self.model.rnea_into(
            &mut self.ws,
            qa,
            Some(qda),
            Some(&self.next.acc),
            true,
            &mut self.out,
        );
        if let Some(i) = self.out.iter().position(|x| !x.is_finite()) {
            return Err(Error::NonFinite {
                name: format!("tau ({} output)", L::LABEL),
                index: i,
                value: self.out[i],
            });
        }
        let b = self.next.lend(&self.model, &mut self.ws, &self.joints);
        self.law.after_torque(&x, &self.out, b)?;
        // The new state must be finite too (set_state refuses anything else):
        // x * 0 is NaN for an infinite or NaN x, 0 otherwise, one pass.
        for i in 0..n {
            let s = L::step_checked(&self.next.steps[i]).map_or(0.0, |(_, x)| x * 0.0);
            if !(s + self.next.joints[i].poison()).is_finite() {
                return Err(self.non_finite(i));
            }
        }
        self.law.bound_output(&mut self.out);
        tau.copy_from_slice(&self.out);
        std::mem::swap(&mut self.joints, &mut self.next.joints);
        std::mem::swap(&mut self.steps, &mut self.next.steps);
        self.has_prev = true;
        self.t_prev = t;
        Ok(())
    }

    fn reset(&mut self) {
        self.has_prev = false;
        self.t_prev = 0.0;
        for i in 0..self.joints.len() {
            self.joints[i] = self.law.initial(i);
            self.steps[i] = self.law.initial_step(i);
        }
    }

    fn state_len(&self) -> usize {
        <Self as Registered>::state_len_for(self.dof())
    }

    /// `[has_prev, t_prev]`, then one block of n per field slot
    /// ([`Shell::state_names`]); empty for a law without state.
    fn state_into(&self, out: &mut [f64]) {
        if !Self::STATEFUL {
            return;
        }
        let n = self.dof();
        out[0] = if self.has_prev { 1.0 } else { 0.0 };
        out[1] = self.t_prev;
        let blocks = &mut out[2..];
        for (i, j) in self.joints.iter().enumerate() {
            j.put(blocks, n, i);
        }
    }

    fn set_state(&mut self, state: &[f64]) -> Result<()> {
        let n = self.dof();
        let expected = self.state_len();
        if state.len() != expected {
            return Err(Error::StateLength {
                expected,
                got: state.len(),
            });
        }
        if !Self::STATEFUL {
            return Ok(());
        }
        check_finite("state", state)?;
        if state[0] != 0.0 && state[0] != 1.0 {
            return Err(Error::invalid(
                "state[0] (has_prev)",
                state[0],
                "must be 0 or 1",
            ));
        }
        let blocks = &state[2..];
        state::check_blocks(L::Joint::FIELDS, blocks, n)?;
        self.has_prev = state[0] == 1.0;
        self.t_prev = state[1];
        for (i, j) in self.joints.iter_mut().enumerate() {
            *j = L::Joint::get(blocks, n, i);
        }
        Ok(())
    }

    fn state_names(&self) -> Vec<(String, &'static str)> {
        state_names::<L>(self.dof())
    }

    fn signal_names(&self) -> Vec<String> {
        indexed_blocks(L::SIGNAL_BLOCKS, self.dof())
    }

    fn signal_blocks(&self) -> &'static [&'static str] {
        L::SIGNAL_BLOCKS
    }

    fn signals_into(&self, out: &mut [f64]) {
        self.law.signals_into(&self.joints, &self.steps, out);
    }

    fn widening_into(&self, out: &mut [f64]) -> bool {
        self.law.widening_into(&self.joints, out)
    }
}

impl<L: Law> Registered for Shell<L> {
    const NAME: &'static str = L::NAME;
    const SUMMARY: &'static str = L::SUMMARY;
    const TUNING: &'static [Tuning] = L::TUNING;
    const ABLATIONS: &'static [Ablation] = L::ABLATIONS;
    const TOLD: &'static [&'static str] = L::TOLD;
    type Params = L::Params;

    fn validate(params: &L::Params, n: usize) -> Result<()> {
        params.validate(n)
    }

    fn tell(params: &mut L::Params, telling: &Telling<'_>) -> Result<()> {
        L::tell(params, telling)
    }

    fn build(model: Arc<SerialChain>, params: L::Params) -> Result<Self> {
        Shell::new(model, params)
    }

    fn params(&self) -> &L::Params {
        &self.params
    }

    fn state_len_for(n: usize) -> usize {
        if Self::STATEFUL {
            2 + <L::Joint as JointState>::WIDTH * n
        } else {
            0
        }
    }

    fn state_names_for(n: usize) -> Vec<(String, &'static str)> {
        state_names::<L>(n)
    }

    const SIGNAL_BLOCKS: &'static [&'static str] = L::SIGNAL_BLOCKS;
}

/// The first non-finite of a step's `values`, named by `names`, else value
/// `otherwise`: a [`Law::step_checked`] that requires every value finite.
#[inline]
pub fn first_non_finite(
    values: &[f64],
    names: &[&'static str],
    otherwise: usize,
) -> Option<(&'static str, f64)> {
    let bad = values
        .iter()
        .position(|x| !x.is_finite())
        .unwrap_or(otherwise);
    Some((names[bad], values[bad]))
}
