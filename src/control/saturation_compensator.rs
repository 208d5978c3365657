//! The saturation compensator of `pp_itsmc_robust` (fix 5,
//! `docs/pp_itsmc_robust.md`, section "Fix 5"): an auxiliary system per
//! joint driven by the acceleration a torque clamp takes away,
//!
//! ```text
//! chi'' = -2 omega chi' - omega^2 chi + da,    da = M^(q)^-1 (sat(tau) - tau)
//! ```
//!
//! (the auxiliary-system design of Chen, Ge & Ren, "Adaptive tracking control
//! of uncertain MIMO nonlinear systems with input constraints", Automatica
//! 47(3), 2011, with a critically damped second-order filter because the arm
//! is driven at the acceleration level). The controller tracks `q_d + chi`,
//! so the compensated error `z = e - chi` evolves as if nothing saturated
//! and stays inside psi; the true error stays inside the widened envelope
//! `psi + |chi|`, and once no torque saturates chi returns to 0 at the rate
//! omega, within [`return_time_bound`].
//!
//! The filter is discretised exactly with `da` held over the control period
//! (zero-order hold), so between saturations the sampled chi is the
//! continuous solution and the bound holds at every call.

/// Largest measurement delay, in control periods, the compensator keeps chi's
/// history for (`compensator_delay`).
pub const MAX_DELAY: usize = 4;

/// Exact zero-order-hold discretisation of the compensator over a period `h`:
/// `[chi, chi']_{k+1} = phi [chi, chi']_k + gamma da_k`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Discretised {
    /// `e^{A h}`, row-major, `A = [[0, 1], [-omega^2, -2 omega]]`.
    pub phi: [[f64; 2]; 2],
    /// `int_0^h e^{A s} ds [0, 1]^T`.
    pub gamma: [f64; 2],
}

impl Discretised {
    /// The discretisation for natural frequency `omega` (1/s, > 0) and period `h >= 0`:
    /// `e^{Ah} = e^{-omega h} [[1 + omega h, h], [-omega^2 h, 1 - omega h]]`,
    /// `gamma = [(1 - e^{-omega h} (1 + omega h)) / omega^2, h e^{-omega h}]`.
    pub fn new(omega: f64, h: f64) -> Self {
        let e = (-omega * h).exp();
        let wh = omega * h;
        Discretised {
            phi: [
                [e * (1.0 + wh), e * h],
                [-e * omega * omega * h, e * (1.0 - wh)],
            ],
            gamma: [(1.0 - e * (1.0 + wh)) / (omega * omega), h * e],
        }
    }

    /// One period from `(chi, chi')` with `da` held.
    #[inline]
    pub fn step(&self, chi: f64, chid: f64, da: f64) -> (f64, f64) {
        (
            self.phi[0][0] * chi + self.phi[0][1] * chid + self.gamma[0] * da,
            self.phi[1][0] * chi + self.phi[1][1] * chid + self.gamma[1] * da,
        )
    }
}

/// `chi''` of the unforced compensator at `(chi, chi')`: the acceleration the
/// virtual reference `q_d + chi` adds to `q_d''` (the known part of chi'').
#[inline]
pub fn homogeneous_acceleration(omega: f64, chi: f64, chid: f64) -> f64 {
    -2.0 * omega * chid - omega * omega * chi
}

/// `g(tau) = (|chi| + (|chi'| + omega |chi|) tau) e^{-omega tau}`, which bounds
/// `|chi(tau)|` of the unforced compensator started at `(chi, chi')`
/// (its solution is `(chi + (chi' + omega chi) tau) e^{-omega tau}`).
#[inline]
pub fn decay_envelope(omega: f64, chi: f64, chid: f64, tau: f64) -> f64 {
    let a = chi.abs();
    (a + (chid.abs() + omega * a) * tau) * (-omega * tau).exp()
}

/// `tau* = max(0, 1/omega - |chi| / (|chi'| + omega |chi|))`, where
/// [`decay_envelope`] peaks (0 when chi = chi' = 0).
#[inline]
pub fn envelope_peak_time(omega: f64, chi: f64, chid: f64) -> f64 {
    let a = chi.abs();
    let b = chid.abs() + omega * a;
    if b == 0.0 {
        0.0
    } else {
        (1.0 / omega - a / b).max(0.0)
    }
}

/// `sup_{tau >= x} g(tau) = g(max(x, tau*))` ([`decay_envelope`] is unimodal):
/// a bound of `|chi|` from `x` seconds after `(chi, chi')` on, which does
/// not increase with `x`.
#[inline]
pub fn envelope_after(omega: f64, chi: f64, chid: f64, x: f64) -> f64 {
    decay_envelope(
        omega,
        chi,
        chid,
        x.max(envelope_peak_time(omega, chi, chid)),
    )
}

/// [`envelope_after`] with `e^{-omega x}` given (computed once for every
/// joint that shares the anchor time): the same number, one `exp` fewer
/// unless `x` is still before the peak `tau*`.
#[inline]
pub fn envelope_after_exp(omega: f64, chi: f64, chid: f64, x: f64, exp_neg_omega_x: f64) -> f64 {
    let peak = envelope_peak_time(omega, chi, chid);
    if x >= peak {
        let a = chi.abs();
        (a + (chid.abs() + omega * a) * x) * exp_neg_omega_x
    } else {
        decay_envelope(omega, chi, chid, peak)
    }
}

/// The smallest `T >= 0` after which [`decay_envelope`] stays at or below
/// `tol > 0`: an upper bound of the time the unforced compensator started at
/// `(chi, chi')` needs until `|chi| <= tol` for good. `g` rises to its peak at
/// `tau* = 1/omega - |chi| / (|chi'| + omega |chi|)` (if positive) and then
/// falls, so `T` is the root of `g = tol` after `max(tau*, 0)` (bisection to
/// 1e-12 relative).
pub fn return_time_bound(omega: f64, chi: f64, chid: f64, tol: f64) -> f64 {
    let peak = envelope_peak_time(omega, chi, chid);
    let g = |t: f64| decay_envelope(omega, chi, chid, t);
    if g(peak) <= tol {
        return 0.0; // g's maximum is at the peak: below tol throughout
    }
    let (mut lo, mut hi) = (peak, peak + 1.0 / omega);
    while g(hi) > tol {
        lo = hi;
        hi = peak + 2.0 * (hi - peak);
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > tol {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    hi
}
