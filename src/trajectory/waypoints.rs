//! A joint-space point-to-point profile through waypoints: minimum-jerk
//! (quintic) segments that start and end at rest (Flash & Hogan, *The
//! coordination of arm movements*, J. Neurosci. 5(7), 1985, eq. 2).
//! Between waypoints `q_k` at `t_k` and `q_{k+1}` at `t_{k+1}`, with
//! `T = t_{k+1} - t_k`, `tau = (t - t_k)/T`, `D = q_{k+1} - q_k`:
//!
//! ```text
//! s(tau)   = 10 tau³ - 15 tau⁴ + 6 tau⁵
//! q_d      = q_k + D s(tau)
//! q_d'     = D (30 tau² - 60 tau³ + 30 tau⁴) / T
//! q_d''    = D (60 tau - 180 tau² + 120 tau³) / T²
//! ```
//!
//! Velocity and acceleration are zero at every waypoint, so the profile is
//! C² (the jerk jumps at the waypoints): the arm stops at each waypoint.
//! Before the first time it holds the first waypoint, after the last the
//! last one.

use serde::{Deserialize, Serialize};

use super::JointTrajectory;
use crate::error::{check_vector, rule, Error, Result};

/// Waypoints and the times the arm is at them (at rest).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointTrajectory {
    /// Times of the waypoints, s: finite, >= 0, strictly increasing.
    pub times: Vec<f64>,
    /// Waypoints, one per time, each of n joint positions (rad).
    pub points: Vec<Vec<f64>>,
}

impl WaypointTrajectory {
    /// Builds and validates.
    pub fn new(times: Vec<f64>, points: Vec<Vec<f64>>) -> Result<Self> {
        let w = WaypointTrajectory { times, points };
        w.validate()?;
        Ok(w)
    }

    /// At least two waypoints, one per time, of equal finite lengths;
    /// times finite, >= 0 and strictly increasing. Returns the number of
    /// joints (the waypoints' length).
    pub fn validate(&self) -> Result<usize> {
        if self.points.len() < 2 {
            return Err(Error::invalid(
                "points",
                self.points.len(),
                "needs at least two waypoints",
            ));
        }
        if self.times.len() != self.points.len() {
            return Err(Error::WrongLength {
                name: "times".into(),
                expected: self.points.len(),
                got: self.times.len(),
            });
        }
        let n = self.points[0].len();
        if n == 0 {
            return Err(Error::invalid(
                "points[0]",
                "[]",
                "needs at least one joint",
            ));
        }
        for (k, p) in self.points.iter().enumerate() {
            check_vector(&format!("points[{k}]"), p, n)?;
        }
        rule::non_negative("times[0]", self.times[0])?;
        for k in 1..self.times.len() {
            rule::finite(&format!("times[{k}]"), self.times[k])?;
            if self.times[k] <= self.times[k - 1] {
                return Err(Error::invalid(
                    &format!("times[{k}]"),
                    self.times[k],
                    &format!("must be > times[{}] = {}", k - 1, self.times[k - 1]),
                ));
            }
        }
        Ok(n)
    }
}

impl JointTrajectory for WaypointTrajectory {
    fn dof(&self) -> usize {
        self.points[0].len()
    }

    fn eval_into(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) -> Result<()> {
        rule::finite("t", t)?;
        let n = self.dof();
        let last = self.times.len() - 1;
        let hold = |p: &[f64], q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]| {
            q[..n].copy_from_slice(p);
            qd[..n].fill(0.0);
            qdd[..n].fill(0.0);
        };
        if t <= self.times[0] {
            hold(&self.points[0], q, qd, qdd);
            return Ok(());
        }
        if t >= self.times[last] {
            hold(&self.points[last], q, qd, qdd);
            return Ok(());
        }
        // The segment [t_k, t_{k+1}) holding t.
        let k = self.times.partition_point(|&tk| tk <= t) - 1;
        let dur = self.times[k + 1] - self.times[k];
        let tau = (t - self.times[k]) / dur;
        let t2 = tau * tau;
        let s = t2 * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
        let ds = t2 * (30.0 + tau * (-60.0 + 30.0 * tau)) / dur;
        let dds = tau * (60.0 + tau * (-180.0 + 120.0 * tau)) / (dur * dur);
        let (a, b) = (&self.points[k], &self.points[k + 1]);
        for i in 0..n {
            let d = b[i] - a[i];
            q[i] = a[i] + d * s;
            qd[i] = d * ds;
            qdd[i] = d * dds;
        }
        Ok(())
    }
}
