//! Closed-loop episodes on the analytic [`RigidPlant`]: the Rust-only check
//! of the controllers (the MuJoCo plant is driven from Python).

use crate::control::Controller;
use crate::error::{Error, Result};
use crate::plant::RigidPlant;
use crate::trajectory::JointTrajectory;

/// One row per control step.
#[derive(Debug, Clone, Default)]
pub struct EpisodeLog {
    /// Time of each step, s.
    pub t: Vec<f64>,
    /// Measured q per step.
    pub q: Vec<Vec<f64>>,
    /// Reference q_d per step.
    pub q_ref: Vec<Vec<f64>>,
    /// Torque per step.
    pub tau: Vec<Vec<f64>>,
    /// Controller signals per step (names from [`Controller::signal_names`]).
    pub signals: Vec<Vec<f64>>,
}

/// How an episode ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Ran to the end.
    Completed,
    /// Stopped at the step that raised this error (an envelope exit, say).
    Stopped(Error),
}

/// Runs `steps` control steps of `dt`: at each, the controller sees the
/// plant's state and the reference, and the plant advances with that torque
/// held. The log holds every completed step.
pub fn run(
    controller: &mut dyn Controller,
    plant: &mut RigidPlant,
    reference: &dyn JointTrajectory,
    dt: f64,
    steps: usize,
) -> Result<(EpisodeLog, Outcome)> {
    let n = controller.dof();
    let mut log = EpisodeLog::default();
    let mut tau = vec![0.0; n];
    let mut sig = vec![0.0; controller.signal_names().len()];
    for k in 0..steps {
        let t = k as f64 * dt;
        let r = reference.eval(t)?;
        if let Err(e) =
            controller.torque_into(t, &plant.q, &plant.qd, &r.q, &r.qd, &r.qdd, &mut tau)
        {
            return Ok((log, Outcome::Stopped(e)));
        }
        controller.signals_into(&mut sig);
        log.t.push(t);
        log.q.push(plant.q.clone());
        log.q_ref.push(r.q);
        log.tau.push(tau.clone());
        log.signals.push(sig.clone());
        if let Err(e) = plant.step(&tau, dt) {
            return Ok((log, Outcome::Stopped(e)));
        }
    }
    Ok((log, Outcome::Completed))
}
