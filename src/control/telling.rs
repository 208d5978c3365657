//! What a controller is told of an experiment's `[design]`: the figures
//! ([`Told`]) and the handle a law's `tell` reads them through
//! ([`Telling`]). Below the laws and the registry: the design itself
//! (`crate::design::Design`) computes the figures behind
//! [`DesignFigures`], so no law depends on the experiment's tables.

use crate::error::Result;

/// The figures of a design a controller can be told, computed once from
/// `[design]` by [`Telling::told`] (each controller's [`Law::tell`] takes
/// what it needs; `docs/experiment.md`).
///
/// [`Law::tell`]: super::step::Law::tell
#[derive(Debug, Clone, PartialEq)]
pub struct Told {
    /// Number of joints.
    pub n: usize,
    /// The simulation step, s.
    pub dt: f64,
    /// Noise figure of the measured q per joint, rad
    /// ([`LoopConfig::sensor_figures`]: noise and quantisation).
    ///
    /// [`LoopConfig::sensor_figures`]: crate::closed_loop::LoopConfig::sensor_figures
    pub sigma_q: Vec<f64>,
    /// Noise figure of the q' the controller sees per joint, rad/s (the
    /// estimator's figure).
    pub sigma_qd: Vec<f64>,
    /// The measurement delay, simulation steps.
    pub delay_steps: usize,
    /// The control period, simulation steps.
    pub control_period: usize,
    /// The control period h, s: the period the controller is designed for.
    pub period: f64,
    /// The latency in control periods: the delay plus, with the difference
    /// estimator, its lag `1/(2 pi f_c) + h/2` (not rounded).
    pub lag: f64,
    /// The measurement's age, the delay in whole control periods (rounded).
    pub age: usize,
    /// The torque limit per joint as told (`inf`: that joint unlimited; a
    /// single number is given to every joint; a list is as written, its
    /// length checked by the loop); `None`: no limit told.
    pub torque_limit: Option<Vec<f64>>,
    /// The stated bound on the model error (`None`: not stated).
    pub plant_gain_min: Option<f64>,
}

/// What a design states, as figures for an arm: implemented by
/// `crate::design::Design`, asked on demand by [`Telling::told`].
pub trait DesignFigures: std::fmt::Debug {
    /// The design's figures for an `n`-joint arm and simulation step `dt`,
    /// s (refused as [`Telling::told`] says).
    fn figures(&self, n: usize, dt: f64) -> Result<Told>;
}

/// What one controller is told: the design, the arm's joint count, the
/// simulation step and the keys the file's own table of that controller
/// sets (those are left as written). The figures ([`Told`]) are computed
/// on demand, so a controller that reads no design is never refused for
/// one.
#[derive(Debug, Clone, Copy)]
pub struct Telling<'a> {
    design: &'a dyn DesignFigures,
    given: &'a [String],
    n: usize,
    dt: f64,
}

impl<'a> Telling<'a> {
    /// What `design` tells a controller of an `n`-joint arm at simulation
    /// step `dt`, s, whose table sets the keys `given`.
    pub(crate) fn new(
        design: &'a dyn DesignFigures,
        given: &'a [String],
        n: usize,
        dt: f64,
    ) -> Self {
        Telling {
            design,
            given,
            n,
            dt,
        }
    }

    /// Whether parameter `key` is the design's to set (the file's own table
    /// does not set it).
    pub fn tells(&self, key: &str) -> bool {
        !self.given.iter().any(|g| g == key)
    }

    /// The simulation step, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The design's figures for this arm and step. Refused while the told
    /// torque limit is `"model"` (unresolved), or when the told loop is
    /// invalid for `n` joints.
    pub fn told(&self) -> Result<Told> {
        self.design.figures(self.n, self.dt)
    }
}
