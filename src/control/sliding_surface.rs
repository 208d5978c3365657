//! The integral terminal sliding surface shared by both controllers:
//! `s = Kp x + integral(KI1 x + KI2 [x']^w) + x'`, with `x = e` for ITSMC
//! (eq. 5) and `x = pi1` for PP-ITSMC (eq. 20).

use serde::{Deserialize, Serialize};

use super::sig;
use crate::error::{rule, Result};

/// The surface's gains; `0 < w < 1`, the others > 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntegralTerminalSurface {
    /// Proportional gain Kp.
    pub kp: f64,
    /// Integral gain KI1.
    pub ki1: f64,
    /// Terminal integral gain KI2.
    pub ki2: f64,
    /// Exponent w (the paper's varpi), in (0, 1).
    pub w: f64,
}

impl IntegralTerminalSurface {
    /// Validates the gains.
    pub fn new(kp: f64, ki1: f64, ki2: f64, w: f64) -> Result<Self> {
        rule::positive("kp", kp)?;
        rule::positive("ki1", ki1)?;
        rule::positive("ki2", ki2)?;
        rule::open_interval("w", w, 0.0, 1.0)?;
        Ok(IntegralTerminalSurface { kp, ki1, ki2, w })
    }

    /// The integrand `KI1 x + KI2 [x']^w` (eq. 5, 20).
    #[inline]
    pub fn integrand(&self, x: f64, dx: f64) -> f64 {
        self.ki1 * x + self.ki2 * sig(dx, self.w)
    }

    /// `s = Kp x + integral + x'`.
    #[inline]
    pub fn value(&self, x: f64, dx: f64, integral: f64) -> f64 {
        self.kp * x + integral + dx
    }

    /// `s' - x''` = `Kp x' + KI1 x + KI2 [x']^w` (eq. 7).
    #[inline]
    pub fn rate_without_ddx(&self, x: f64, dx: f64) -> f64 {
        self.kp * dx + self.integrand(x, dx)
    }
}
