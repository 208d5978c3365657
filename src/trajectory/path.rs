//! The paper's Cartesian task path (eq. 27), with analytic derivatives:
//!
//! ```text
//! x = x0 + vx t,  y = y0 + ay sin(wy t),  z = z0 + az cos(wz t)
//! ```
//! with the paper's values x0 = 0.85, vx = -0.01, y0 = 0.2, ay = 0.2,
//! wy = 0.5, z0 = 0.7, az = 0.2, wz = 0.5 (metres, seconds).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::{rule, Result};

/// Position, velocity and acceleration of a Cartesian point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartesianPoint {
    /// Position, m.
    pub p: Vector3<f64>,
    /// Velocity, m/s.
    pub v: Vector3<f64>,
    /// Acceleration, m/s^2.
    pub a: Vector3<f64>,
}

/// The path of eq. 27 (defaults are the paper's numbers).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PaperPath {
    /// x at t = 0, m.
    pub x0: f64,
    /// x velocity, m/s.
    pub vx: f64,
    /// y centre, m.
    pub y0: f64,
    /// y amplitude, m.
    pub ay: f64,
    /// y angular frequency, rad/s.
    pub wy: f64,
    /// z centre, m.
    pub z0: f64,
    /// z amplitude, m.
    pub az: f64,
    /// z angular frequency, rad/s.
    pub wz: f64,
}

impl Default for PaperPath {
    fn default() -> Self {
        PaperPath {
            x0: 0.85,
            vx: -0.01,
            y0: 0.2,
            ay: 0.2,
            wy: 0.5,
            z0: 0.7,
            az: 0.2,
            wz: 0.5,
        }
    }
}

impl PaperPath {
    /// Checks that every coefficient is finite.
    pub fn validate(&self) -> Result<()> {
        for (name, x) in [
            ("path.x0", self.x0),
            ("path.vx", self.vx),
            ("path.y0", self.y0),
            ("path.ay", self.ay),
            ("path.wy", self.wy),
            ("path.z0", self.z0),
            ("path.az", self.az),
            ("path.wz", self.wz),
        ] {
            rule::finite(name, x)?;
        }
        Ok(())
    }

    /// The point at time `t` (eq. 27) and its first two derivatives.
    #[inline]
    pub fn eval(&self, t: f64) -> CartesianPoint {
        let (sy, cy) = (self.wy * t).sin_cos();
        let (sz, cz) = (self.wz * t).sin_cos();
        CartesianPoint {
            p: Vector3::new(
                self.x0 + self.vx * t,
                self.y0 + self.ay * sy,
                self.z0 + self.az * cz,
            ),
            v: Vector3::new(self.vx, self.ay * self.wy * cy, -self.az * self.wz * sz),
            a: Vector3::new(
                0.0,
                -self.ay * self.wy * self.wy * sy,
                -self.az * self.wz * self.wz * cz,
            ),
        }
    }
}
