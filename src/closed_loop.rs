//! One control step of a closed loop, independent of the simulator: the
//! reference at t, the controller's torque, and the plant effects' applied
//! force. The Python-driven loop and the in-step MuJoCo path both call
//! [`ClosedLoop::step`], so they compute the same numbers.

use std::sync::Arc;

use crate::control::{AnyController, Controller};
use crate::error::{Error, Result};
use crate::plant::PlantEffects;
use crate::trajectory::JointTrajectory;

/// A controller, its reference and the plant effects, for one simulation.
#[derive(Clone)]
pub struct ClosedLoop {
    controller: AnyController,
    reference: Arc<dyn JointTrajectory>,
    effects: PlantEffects,
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
}

impl std::fmt::Debug for ClosedLoop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ClosedLoop")
            .field("controller", &self.controller.kind())
            .field("dof", &self.controller.dof())
            .finish()
    }
}

impl ClosedLoop {
    /// Checks that the three parts agree on the number of joints.
    pub fn new(
        controller: AnyController,
        reference: Arc<dyn JointTrajectory>,
        effects: PlantEffects,
    ) -> Result<Self> {
        let n = controller.dof();
        for (name, m) in [
            ("reference", reference.dof()),
            ("plant effects", effects.dof()),
        ] {
            if m != n {
                return Err(Error::WrongLength {
                    name: format!("{name} joints"),
                    expected: n,
                    got: m,
                });
            }
        }
        Ok(ClosedLoop {
            controller,
            reference,
            effects,
            q_ref: vec![0.0; n],
            qd_ref: vec![0.0; n],
            qdd_ref: vec![0.0; n],
        })
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.controller.dof()
    }

    /// The controller.
    pub fn controller(&self) -> &AnyController {
        &self.controller
    }

    /// The controller, mutably (to reset it or restore a state).
    pub fn controller_mut(&mut self) -> &mut AnyController {
        &mut self.controller
    }

    /// The plant effects.
    pub fn effects(&self) -> &PlantEffects {
        &self.effects
    }

    /// The reference of the latest step: (q_d, q_d', q_d'').
    pub fn reference(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.q_ref, &self.qd_ref, &self.qdd_ref)
    }

    /// One step at time `t` from the measured (q, q'): the controller's torque
    /// into `tau`, the plant effects' applied force `-(f_r + tau_d)` into
    /// `applied`. On error neither output is written.
    pub fn step(
        &mut self,
        t: f64,
        q: &[f64],
        qd: &[f64],
        tau: &mut [f64],
        applied: &mut [f64],
    ) -> Result<()> {
        let n = self.dof();
        if applied.len() != n {
            return Err(Error::WrongLength {
                name: "applied".into(),
                expected: n,
                got: applied.len(),
            });
        }
        self.reference
            .eval_into(t, &mut self.q_ref, &mut self.qd_ref, &mut self.qdd_ref)?;
        self.controller
            .torque_into(t, q, qd, &self.q_ref, &self.qd_ref, &self.qdd_ref, tau)?;
        self.effects.applied_into(t, q, qd, applied);
        Ok(())
    }
}
