//! Cartesian position paths p(t) with analytic p'(t), p''(t), for the
//! inverse-kinematics reference ([`super::resolved_rate`]): the paper's
//! path (eq. 27), minimum-jerk segments through Cartesian waypoints
//! ([`super::waypoints`] on the three coordinates), or sums of sines per
//! coordinate ([`super::sines`]).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::path::{CartesianPoint, PaperPath};
use super::{JointTrajectory, SineSum, WaypointTrajectory};
use crate::error::{Error, Result};

/// One Cartesian path, chosen by `kind` in TOML.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CartesianPath {
    /// Eq. 27 (its keys as in `[path]`).
    Paper(PaperPath),
    /// Minimum-jerk segments through points (x, y, z), m.
    Waypoints(WaypointTrajectory),
    /// x, y, z as sums of sines, m.
    Sines(SineSum),
}

impl CartesianPath {
    /// Checks the path's parameters (three coordinates for the joint-space
    /// kinds reused here).
    pub fn validate(&self) -> Result<()> {
        let dof = match self {
            CartesianPath::Paper(p) => return p.validate(),
            CartesianPath::Waypoints(w) => w.validate()?,
            CartesianPath::Sines(s) => s.validate()?,
        };
        if dof != 3 {
            return Err(Error::invalid(
                "path",
                dof,
                "a Cartesian path has 3 coordinates (x, y, z)",
            ));
        }
        Ok(())
    }

    /// p(t), p'(t), p''(t).
    pub fn point(&self, t: f64) -> Result<CartesianPoint> {
        let three = |tr: &dyn JointTrajectory| -> Result<CartesianPoint> {
            let (mut p, mut v, mut a) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            tr.eval_into(t, &mut p, &mut v, &mut a)?;
            Ok(CartesianPoint {
                p: Vector3::from(p),
                v: Vector3::from(v),
                a: Vector3::from(a),
            })
        };
        match self {
            CartesianPath::Paper(p) => Ok(p.eval(t)),
            CartesianPath::Waypoints(w) => three(w),
            CartesianPath::Sines(s) => three(s),
        }
    }
}
