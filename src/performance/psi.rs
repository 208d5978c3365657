//! The performance function of eq. 13:
//! `psi(t) = (psi0 - psi_inf) exp(-mu t) + psi_inf`.

use crate::error::{rule, Error, Result};

/// psi and its first two time derivatives at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PsiValue {
    /// psi(t).
    pub psi: f64,
    /// psi'(t) = -mu (psi0 - psi_inf) exp(-mu t).
    pub dpsi: f64,
    /// psi''(t) = mu^2 (psi0 - psi_inf) exp(-mu t).
    pub ddpsi: f64,
}

/// One joint's performance function (eq. 13), validated: `psi0 > psi_inf > 0`, `mu > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerformanceFunction {
    psi0: f64,
    psi_inf: f64,
    mu: f64,
}

impl PerformanceFunction {
    /// Builds psi(t); refuses `psi0 <= psi_inf`, `psi_inf <= 0`, `mu <= 0`, non-finite values.
    pub fn new(psi0: f64, psi_inf: f64, mu: f64) -> Result<Self> {
        rule::positive("psi_inf", psi_inf)?;
        rule::positive("psi0", psi0)?;
        rule::positive("mu", mu)?;
        if psi0 <= psi_inf {
            return Err(Error::invalid(
                "psi0",
                psi0,
                &format!("must be > psi_inf = {psi_inf}"),
            ));
        }
        Ok(PerformanceFunction { psi0, psi_inf, mu })
    }

    /// psi(0).
    pub fn psi0(&self) -> f64 {
        self.psi0
    }

    /// The limit of psi as t grows.
    pub fn psi_inf(&self) -> f64 {
        self.psi_inf
    }

    /// The decay rate.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// psi, psi' and psi'' at time `t` (eq. 13 and its derivatives).
    #[inline]
    pub fn eval(&self, t: f64) -> PsiValue {
        self.eval_decay(Self::decay(self.mu, t))
    }

    /// The decay factor `exp(-mu t)` of eq. 13, shared by every performance
    /// function of rate `mu` (see [`Self::eval_decay`]).
    #[inline]
    pub fn decay(mu: f64, t: f64) -> f64 {
        (-mu * t).exp()
    }

    /// psi, psi' and psi'' given `decay = exp(-mu t)` ([`Self::decay`] with
    /// this function's `mu`); equal to [`Self::eval`] at that `t`.
    #[inline]
    pub fn eval_decay(&self, decay: f64) -> PsiValue {
        let a = (self.psi0 - self.psi_inf) * decay;
        PsiValue {
            psi: a + self.psi_inf,
            dpsi: -self.mu * a,
            ddpsi: self.mu * self.mu * a,
        }
    }
}
