//! The error transformation of eq. 15-18 (MATH.md's corrected form).
//!
//! With `v = e / psi` the normalised error, the transformed error is
//! `pi1 = 0.5 ln((v + dl) / (du - v))` (eq. 17), finite exactly while
//! `-dl < v < du` (eq. 14). Its derivatives (eq. 18, corrected):
//!
//! ```text
//! r(v)   = 0.5 (1/(v + dl) - 1/(v - du))          = d pi1 / dv
//! r'(v)  = 0.5 (1/(v - du)^2 - 1/(v + dl)^2)
//! xi     = r / psi
//! theta1 = e' - e psi'/psi                         (v' = theta1 / psi)
//! pi1'   = xi theta1
//! theta2 = -e' psi'/psi - e psi''/psi + e psi'^2/psi^2
//! xi'    = -(psi'/psi^2) r + (theta1/psi^2) r'
//! pi1''  = xi' theta1 + xi (e'' + theta2)
//! ```

use super::psi::PsiValue;
use crate::error::{rule, Error, Result};

/// The band factors of eq. 14: `-delta_l psi < e < delta_u psi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorTransform {
    delta_l: f64,
    delta_u: f64,
}

/// Every quantity of the transformation at one instant, for one joint.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TransformedError {
    /// Normalised error v = e / psi.
    pub v: f64,
    /// Transformed error pi1 (eq. 17).
    pub pi1: f64,
    /// r(v) = d pi1 / dv.
    pub r: f64,
    /// r'(v).
    pub dr: f64,
    /// xi = r / psi (eq. 18).
    pub xi: f64,
    /// xi' (eq. 18, corrected).
    pub dxi: f64,
    /// theta1 = e' - e psi'/psi.
    pub theta1: f64,
    /// theta2 = -e' psi'/psi - e psi''/psi + e psi'^2/psi^2 (corrected).
    pub theta2: f64,
    /// pi1' = xi theta1.
    pub dpi1: f64,
}

impl TransformedError {
    /// pi1'' = xi' theta1 + xi (e'' + theta2) for a given error acceleration.
    #[inline]
    pub fn ddpi1(&self, dde: f64) -> f64 {
        self.dxi * self.theta1 + self.xi * (dde + self.theta2)
    }
}

impl ErrorTransform {
    /// Builds the transform; both factors must be finite and > 0.
    pub fn new(delta_l: f64, delta_u: f64) -> Result<Self> {
        rule::positive("delta_l", delta_l)?;
        rule::positive("delta_u", delta_u)?;
        Ok(ErrorTransform { delta_l, delta_u })
    }

    /// Lower band factor.
    pub fn delta_l(&self) -> f64 {
        self.delta_l
    }

    /// Upper band factor.
    pub fn delta_u(&self) -> f64 {
        self.delta_u
    }

    /// The transformation of error `e`, `de` under bound `psi` for joint
    /// `joint` (0-based) at time `t`; an [`Error::EnvelopeExit`] if `v` is
    /// outside `(-delta_l, delta_u)`. Nothing is clamped.
    #[inline]
    pub fn apply(
        &self,
        joint: usize,
        t: f64,
        e: f64,
        de: f64,
        psi: PsiValue,
    ) -> Result<TransformedError> {
        let (dl, du) = (self.delta_l, self.delta_u);
        let v = e / psi.psi;
        // `!(a && b)` also catches a NaN `v`.
        if !(v > -dl && v < du) {
            return Err(Error::EnvelopeExit {
                joint: joint + 1,
                t,
                e,
                psi: psi.psi,
                v,
                delta_l: dl,
                delta_u: du,
            });
        }
        let a = 1.0 / (v + dl);
        let b = 1.0 / (v - du);
        let pi1 = 0.5 * ((v + dl) / (du - v)).ln();
        let r = 0.5 * (a - b);
        let dr = 0.5 * (b * b - a * a);
        let inv_psi = 1.0 / psi.psi;
        let ratio = psi.dpsi * inv_psi;
        let xi = r * inv_psi;
        let theta1 = de - e * ratio;
        let theta2 = -de * ratio - e * psi.ddpsi * inv_psi + e * ratio * ratio;
        let dxi = (-ratio * r + theta1 * inv_psi * dr) * inv_psi;
        Ok(TransformedError {
            v,
            pi1,
            r,
            dr,
            xi,
            dxi,
            theta1,
            theta2,
            dpi1: xi * theta1,
        })
    }
}
