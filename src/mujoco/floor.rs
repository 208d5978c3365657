//! The floor of the in-step ratio (feature `instep-floor`; never in a
//! release wheel): callbacks that do less than the real one, to time how
//! much of the closed loop's cost each layer is (docs/speed.md, "The floor
//! of the ratio"; `tools/instep_floor.py`).
//!
//! The mode is read from `PRESCRIBED_FLOOR` at each installation:
//!
//! - `empty`: the callback's checks and a copy of `q`, `q'`; nothing sent.
//! - `plant`: and the plant's friction and disturbance into `qfrc_applied`.
//! - `law`: and the reference and the controller's step into `ctrl`: the
//!   law and its nominal model, with no sensing, no hold, no actuator.
//! - `loop`: [`ClosedLoop::step`] whole, without the in-step layer's state
//!   in userdata (save, restore, repeat) or its online metrics.
//! - `state`: the real callback without its online metrics (they stay
//!   zero).
//! - `record_rnea`: the real callback, recording the nominal model's RNEA
//!   torques ([`crate::model::tap`]).
//! - `free_rnea`: the real callback with those torques replayed, not
//!   computed: what the step would cost with an RNEA that cost nothing.
//! - `closed_form`: the real callback with the elbow arm's closed form
//!   ([`crate::model::elbow`]) in the nominal RNEA's place: other roundings,
//!   so another trajectory.
//!
//! Unset (or anything else): the real callback. Each mode keeps one
//! thread's loop for the whole installation, so it is meant for one
//! simulation stepped in a row.

use crate::closed_loop::ClosedLoop;
use crate::control::Controller;

/// What the callback does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Floor {
    /// Checks and the copy of the state only.
    Empty,
    /// And the plant effects.
    Plant,
    /// And the reference and the controller's step.
    Law,
    /// `ClosedLoop::step` whole.
    Loop,
    /// The real callback without its online metrics (not a [`Floor::step`]:
    /// the callback's own path).
    State,
    /// The real callback, recording the RNEA's torques.
    RecordRnea,
    /// The real callback, the RNEA's torques replayed.
    FreeRnea,
    /// The real callback, the RNEA replaced by the elbow arm's closed form.
    ClosedForm,
}

impl Floor {
    /// The mode `PRESCRIBED_FLOOR` names, or `None` (the real callback).
    pub fn from_env() -> Option<Floor> {
        match std::env::var("PRESCRIBED_FLOOR").ok()?.as_str() {
            "empty" => Some(Floor::Empty),
            "plant" => Some(Floor::Plant),
            "law" => Some(Floor::Law),
            "loop" => Some(Floor::Loop),
            "state" => Some(Floor::State),
            "record_rnea" => Some(Floor::RecordRnea),
            "free_rnea" => Some(Floor::FreeRnea),
            "closed_form" => Some(Floor::ClosedForm),
            _ => None,
        }
    }

    /// The mode read at an installation, with the RNEA's tape set for it
    /// (recording, replaying, the closed form, or none of them).
    pub fn installed() -> Option<Floor> {
        let mode = Floor::from_env();
        match mode {
            Some(Floor::RecordRnea) => crate::model::tap::record(),
            Some(Floor::FreeRnea) => {
                crate::model::tap::replay();
            }
            Some(Floor::ClosedForm) => crate::model::tap::closed_form(),
            _ => crate::model::tap::off(),
        }
        mode
    }

    /// Whether the callback takes [`Floor::step`] (a layer below the real
    /// path) rather than its own path.
    pub fn is_layer(self) -> bool {
        matches!(self, Floor::Empty | Floor::Plant | Floor::Law | Floor::Loop)
    }

    /// One call in this mode; `false` if the loop refused the step.
    pub fn step(
        self,
        lp: &mut ClosedLoop,
        t: f64,
        q: &[f64],
        qd: &[f64],
        tau: &mut [f64],
        applied: &mut [f64],
    ) -> bool {
        if !matches!(self, Floor::Empty | Floor::Plant | Floor::Law) {
            return lp.step(t, q, qd, tau, applied).is_ok();
        }
        let (reference, effects, controller, [qr, qdr, qddr]) = lp.floor_parts();
        tau.fill(0.0);
        applied.fill(0.0);
        if self == Floor::Empty {
            return true;
        }
        effects.applied_into(t, q, qd, applied);
        if self == Floor::Plant {
            return true;
        }
        reference.eval_into(t, qr, qdr, qddr).is_ok()
            && controller.torque_into(t, q, qd, qr, qdr, qddr, tau).is_ok()
    }
}
