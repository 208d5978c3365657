//! The RNEA's torques recorded and replayed, or computed by a closed form
//! (feature `instep-floor`; never in a release wheel): the floor tool's
//! `free_rnea` mode times the real in-step callback with the nominal
//! model's inverse dynamics costing nothing but a copy (docs/speed.md, "A
//! free RNEA"), and its `closed_form` mode with the elbow arm's closed form
//! ([`super::elbow`]) in RNEA's place (`tools/instep_floor.py`).
//!
//! [`record`] starts a recording: every later [`SerialChain::rnea_into`]
//! call appends its torques. [`replay`] makes every later call copy the
//! next recorded torques instead of computing them, in the recorded order,
//! and NaN once the recording is used up (so a replay that has drifted
//! from its recording ends the run). [`closed_form`] makes every later call
//! compute the chain's closed form instead (NaN for a chain that has none).
//! [`off`] computes again. The mode is
//! one process-wide atomic, read with a relaxed load on every call, so the
//! real path pays one predicted branch; the floor tool steps one
//! simulation on one thread.
//!
//! [`SerialChain::rnea_into`]: super::SerialChain::rnea_into

use std::cell::Cell;
use std::sync::atomic::{AtomicPtr, AtomicU8, AtomicUsize, Ordering};
use std::sync::Mutex;

use super::elbow::ElbowArm;
use super::SerialChain;

const OFF: u8 = 0;
const RECORD: u8 = 1;
const REPLAY: u8 = 2;
const CLOSED: u8 = 3;

static MODE: AtomicU8 = AtomicU8::new(OFF);
static CURSOR: AtomicUsize = AtomicUsize::new(0);
static TAPE: Mutex<Vec<f64>> = Mutex::new(Vec::new());
/// The tape's values while replaying (its buffer, which nothing changes
/// until the mode leaves `REPLAY`), so a replayed call takes no lock.
static PLAYING: AtomicPtr<f64> = AtomicPtr::new(std::ptr::null_mut());
static PLAYING_LEN: AtomicUsize = AtomicUsize::new(0);

/// Clears the tape and records every later call's torques.
pub fn record() {
    MODE.store(OFF, Ordering::SeqCst);
    TAPE.lock().unwrap_or_else(|e| e.into_inner()).clear();
    MODE.store(RECORD, Ordering::SeqCst);
}

/// Replays the tape from its start; the number of values on it.
pub fn replay() -> usize {
    MODE.store(OFF, Ordering::SeqCst);
    CURSOR.store(0, Ordering::SeqCst);
    let mut tape = TAPE.lock().unwrap_or_else(|e| e.into_inner());
    PLAYING.store(tape.as_mut_ptr(), Ordering::SeqCst);
    PLAYING_LEN.store(tape.len(), Ordering::SeqCst);
    MODE.store(REPLAY, Ordering::SeqCst);
    tape.len()
}

/// Computes every later call by the chain's closed form.
pub fn closed_form() {
    MODE.store(CLOSED, Ordering::SeqCst);
}

/// Computes again (the tape is kept).
pub fn off() {
    MODE.store(OFF, Ordering::SeqCst);
}

thread_local! {
    /// The closed form of the chain last seen, by its address.
    static ELBOW: Cell<Option<(usize, Option<ElbowArm>)>> = const { Cell::new(None) };
}

/// In replay, the next torques copied into `tau`; in the closed-form mode,
/// `chain`'s closed form computed into it (`true`); otherwise `false` and
/// nothing written.
#[inline]
pub(super) fn replaced(
    chain: &SerialChain,
    q: &[f64],
    qd: Option<&[f64]>,
    qdd: Option<&[f64]>,
    with_gravity: bool,
    tau: &mut [f64],
) -> bool {
    match MODE.load(Ordering::Relaxed) {
        REPLAY => {
            replay_into(tau);
            true
        }
        CLOSED => {
            let key = chain as *const SerialChain as usize;
            let arm = ELBOW.with(|c| match c.get() {
                Some((k, arm)) if k == key => arm,
                _ => {
                    let arm = ElbowArm::from_chain(chain);
                    c.set(Some((key, arm)));
                    arm
                }
            });
            match arm {
                Some(arm) => arm.inverse_dynamics_into(q, qd, qdd, with_gravity, tau),
                None => tau.fill(f64::NAN),
            }
            true
        }
        _ => false,
    }
}

/// The next recorded torques into `tau` (NaN once the tape is used up).
#[inline]
fn replay_into(tau: &mut [f64]) {
    let at = CURSOR.load(Ordering::Relaxed);
    if at + tau.len() <= PLAYING_LEN.load(Ordering::Relaxed) {
        // SAFETY: `replay` published the tape's buffer and length, and the
        // tape is changed only by `record`, which first leaves `REPLAY`;
        // the floor tool steps one simulation on one thread, so no call
        // is in flight then.
        let v = unsafe {
            std::slice::from_raw_parts(PLAYING.load(Ordering::Relaxed).add(at), tau.len())
        };
        tau.copy_from_slice(v);
    } else {
        tau.fill(f64::NAN);
    }
    CURSOR.store(at + tau.len(), Ordering::Relaxed);
}

/// In a recording, `tau` appended to the tape.
#[inline]
pub(super) fn recorded(tau: &[f64]) {
    if MODE.load(Ordering::Relaxed) == RECORD {
        TAPE.lock()
            .unwrap_or_else(|e| e.into_inner())
            .extend_from_slice(tau);
    }
}
