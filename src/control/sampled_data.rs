//! Sampled-data checks of the adaptive super-twisting loop (derivation in
//! `docs/pp_itsmc_robust.md`, section "The sampled-data limit").
//!
//! With the nominal model exact, the closed loop is `s' = -u_ar` (eq. 25,
//! d = 0). The controller runs every `h` seconds and integrates by forward
//! Euler ([`super`]); on the linear part of the reaching law
//! (`u_ar ~ a2 s + z`, `z' = a4 s`, the terms that dominate once
//! `|s| >> (a1 / a2)^2`) this is, with the controller seeing `s` delayed by
//! `d` samples and `zt = h z`, `x = phi h`:
//!
//! ```text
//! s_{k+1}  = s_k - a20 x s_{k-d} - zt_k
//! zt_{k+1} = zt_k + a40 x^2 s_{k-d}
//! ```
//!
//! Its eigenvalues depend on `x = phi h` alone, so the loop loses stability
//! at `phi* = x* / h`. For `d = 0` the characteristic polynomial is
//! `lambda^2 - (2 - a20 x) lambda + (1 - a20 x + a40 x^2)` and Jury's
//! conditions give `x* = min(a20 / a40, roots of a40 x^2 - 2 a20 x + 4 and
//! a40 x^2 - a20 x + 2)`: Table I at 1 ms, `phi* = 10 / (200 * 0.001) = 50`.
//!
//! The noise the sliding variable sees: near `v = 0`, `pi1 ~ r0 v` and
//! `pi1' ~ r0 e' / psi` (`r0 = r(0) = (1/dl + 1/du) / 2`), so errors of
//! deviation `sigma_q`, `sigma_qd` on the measured q, q' give
//! `sigma_s = r0 sqrt(Kp^2 sigma_q^2 + sigma_qd^2) / psi_inf` after the
//! transient (at least: the reaching law's feedback adds to it).

use nalgebra::DMatrix;

/// The critical `x* = phi* h` of the delay-free loop, by Jury's conditions.
pub fn critical_x_closed_form(alpha20: f64, alpha40: f64) -> f64 {
    let mut x = alpha20 / alpha40;
    // Smallest positive root of a x^2 - b x + c (none if the discriminant < 0).
    let root = |a: f64, b: f64, c: f64| -> Option<f64> {
        let disc = b * b - 4.0 * a * c;
        (disc >= 0.0).then(|| (b - disc.sqrt()) / (2.0 * a))
    };
    for r in [
        root(alpha40, 2.0 * alpha20, 4.0),
        root(alpha40, alpha20, 2.0),
    ]
    .into_iter()
    .flatten()
    {
        if r > 0.0 {
            x = x.min(r);
        }
    }
    x
}

/// The matrix of the linear sampled loop above at `x = phi h`, delay `d`:
/// state `[s_k, s_{k-1}, ..., s_{k-d}, zt_k]`.
pub fn loop_matrix(alpha20: f64, alpha40: f64, x: f64, delay: usize) -> DMatrix<f64> {
    let m = delay + 2;
    let z = delay + 1;
    let mut a = DMatrix::zeros(m, m);
    a[(0, 0)] = 1.0;
    a[(0, delay)] -= alpha20 * x;
    a[(0, z)] = -1.0;
    for j in 1..=delay {
        a[(j, j - 1)] = 1.0;
    }
    a[(z, delay)] = alpha40 * x * x;
    a[(z, z)] = 1.0;
    a
}

/// The spectral radius of `m`: its eigenvalues' largest modulus.
pub fn matrix_spectral_radius(m: &DMatrix<f64>) -> f64 {
    m.complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max)
}

/// Spectral radius of [`loop_matrix`].
pub fn spectral_radius(alpha20: f64, alpha40: f64, x: f64, delay: usize) -> f64 {
    matrix_spectral_radius(&loop_matrix(alpha20, alpha40, x, delay))
}

/// The critical `x* = phi* h` for a delay of `delay` samples: the smallest
/// `x > 0` at which the spectral radius reaches 1, found by a geometric scan
/// from `1e-4 a20 / a40` and bisection (relative accuracy 1e-12).
pub fn critical_x(alpha20: f64, alpha40: f64, delay: usize) -> f64 {
    let unstable = |x: f64| spectral_radius(alpha20, alpha40, x, delay) >= 1.0;
    let scale = alpha20 / alpha40;
    let mut lo = 1e-4 * scale;
    if unstable(lo) {
        return lo;
    }
    let mut hi = lo;
    while !unstable(hi) {
        lo = hi;
        hi *= 1.1;
        if hi > 1e6 * scale {
            return f64::INFINITY;
        }
    }
    while (hi - lo) > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if unstable(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

/// `r0 = r(0) = (1/dl + 1/du) / 2`, the slope of `pi1(v)` at `v = 0`.
pub fn r0(delta_l: f64, delta_u: f64) -> f64 {
    0.5 * (1.0 / delta_l + 1.0 / delta_u)
}

/// `sigma_s = r0 sqrt(Kp^2 sigma_q^2 + sigma_qd^2) / psi_inf`.
pub fn sigma_s(kp: f64, r0: f64, psi_inf: f64, sigma_q: f64, sigma_qd: f64) -> f64 {
    r0 * (kp * kp * sigma_q * sigma_q + sigma_qd * sigma_qd).sqrt() / psi_inf
}

/// Noise levels at which `z sigma_s` reaches the dead band `delta_s`: on q
/// alone, `delta_s psi_inf / (z r0 Kp)`; on q' alone, `delta_s psi_inf / (z r0)`.
pub fn dead_band_noise(kp: f64, r0: f64, psi_inf: f64, delta_s: f64, z: f64) -> (f64, f64) {
    let qd = delta_s * psi_inf / (z * r0);
    (qd / kp, qd)
}
