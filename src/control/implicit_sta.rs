//! Implicit (backward Euler in the set-valued sign) discretisation of the
//! adaptive super-twisting reaching law of eq. 22-24; the derivation, its
//! assumptions and the sources are in `docs/implicit_sta.md`, whose equation
//! labels (I1)..(I16) the comments below quote.
//!
//! With the nominal model exact the closed loop is `s' = -u_ar` (eq. 25,
//! d = 0), so under a zero-order hold of period `h` the nominal map of one
//! period is `s_{k+1} = s_k - h u_k` (I2). The implicit law evaluates the
//! reaching law at the *end* of the period, with the sign set-valued (I3):
//!
//! ```text
//! u_k     = a1 [s_{k+1}]^(1/2) + a2 s_{k+1} + z_{k+1}
//! z_{k+1} = z_k + h (a3 sigma_{k+1} + a4 s_{k+1}),   sigma_{k+1} in Sgn(s_{k+1})
//! ```
//!
//! Eliminating `u_k` and `z_{k+1}` leaves one scalar inclusion in
//! `y = s_{k+1}` (I4), `c y + p [y]^(1/2) + q Sgn(y) ∋ b` with
//! `c = 1 + h a2 + h^2 a4`, `p = h a1`, `q = h^2 a3`, `b = s_k - h z_k`,
//! whose unique solution is closed-form ([`solve_inclusion`], I5): no
//! iteration. Its linear part is the backward Euler step of the continuous
//! linear loop, stable for every `h phi` (I8): the explicit limit
//! `phi* = alpha20 / (alpha40 h)` of [`super::sampled_data`] does not exist
//! here. [`conditioned_step`] is the variant under a bound on `|u|` whose
//! integral cannot wind up (I10-I11). The plain prediction ignores the
//! disturbance and leaves an offset of order `h w`;
//! [`ImplicitSta::with_estimate`] predicts with the previous period's
//! measured mean disturbance ([`disturbance_estimate`], I13), which makes it
//! second order, stable at large phi only for plant gains `b < 4/3`.
//!
//! [`implicit_surface_loop_matrix`] and
//! [`implicit_surface_loop_matrix_delayed`] put the law into the surface
//! loop of [`super::surface_loop`] (I14);
//! [`implicit_surface_loop_matrix_horizon`] takes it over a horizon `H = N h`
//! with the true delay apart from the told one (I15), and
//! [`implicit_surface_loop_matrix_estimate`] adds the low-passed disturbance
//! estimate to its prediction (I16). [`horizon_limit_matrix`] and
//! [`horizon_estimate_limit_matrix`] are the phi -> inf limits of the
//! reaching loop alone, without and with the estimate.
//!
//! Wired into [`super::PpItsmc`] and [`super::PpItsmcRobust`] by the key
//! `reaching_discretisation = "implicit"`
//! ([`super::ReachingDiscretisation`], through
//! [`super::AdaptiveSuperTwisting::implicit_output`]: [`implicit_step`] with
//! the integral kept in the controllers' state). A controller of its own
//! may instead call [`ImplicitSta::step`] once per joint and control period
//! with the gains of eq. 23 at the current phi
//! ([`super::AdaptiveSuperTwisting::gains`]).

use nalgebra::DMatrix;

use super::sgn;
use super::surface_loop::axpy;
use crate::error::{rule, Error, Result};

/// The unique solution `(y, sigma)` of `c y + p [y]^(1/2) + q sigma = b`,
/// `sigma in Sgn(y)` (`Sgn(0) = [-1, 1]`), for `c > 0`, `p, q >= 0` (I4-I5):
///
/// ```text
/// |b| <= q:  y = 0,                 sigma = b / q   (0 if q = 0)
/// |b| >  q:  y = sgn(b) r^2,        sigma = sgn(b),
///            r = sqrt|y| = 2 m / (p + sqrt(p^2 + 4 c m)),  m = |b| - q
/// ```
///
/// `r` is the positive root of `c r^2 + p r - m = 0`, written without the
/// cancellation of `(-p + sqrt(p^2 + 4 c m)) / (2 c)`. The left side is
/// strictly increasing in `y` (a maximal monotone operator), hence one
/// solution for every `b`.
#[inline]
pub fn solve_inclusion(b: f64, c: f64, p: f64, q: f64) -> (f64, f64) {
    let m = b.abs() - q;
    if m <= 0.0 {
        let sigma = if q > 0.0 { b / q } else { 0.0 };
        return (0.0, sigma);
    }
    let r = 2.0 * m / (p + (p * p + 4.0 * c * m).sqrt());
    (sgn(b) * r * r, sgn(b))
}

/// One period of the reaching law.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ImplicitStep {
    /// The reaching-law output `u_ar` to apply over the period.
    pub u: f64,
    /// The nominal prediction `s_{k+1} = s_k - h u` (I2).
    pub s_next: f64,
    /// The value the integral was driven by: `s_next` (I3), or under a
    /// saturated output the realisable sliding variable `y~` (I10).
    pub s_driving: f64,
    /// The selection `sigma in Sgn(s_driving)` the integral used.
    pub sigma: f64,
    /// The integral `z_{k+1}`.
    pub z_next: f64,
    /// Whether the output was limited ([`conditioned_step`]).
    pub saturated: bool,
}

/// The implicit step (I3-I6) from the measured `s_k`, the integral `z_k`,
/// the period `h > 0` and the gains `[a1, a2, a3, a4]` (eq. 23):
///
/// ```text
/// (y, sigma) = solve_inclusion(s_k - h z_k, 1 + h a2 + h^2 a4, h a1, h^2 a3)
/// z_{k+1}    = z_k + h (a3 sigma + a4 y)                               (I6)
/// u_k        = a1 [y]^(1/2) + a2 y + z_{k+1}   (= (s_k - y) / h)
/// ```
///
/// `u` is returned in the law's form, which has no cancellation as h -> 0;
/// `(s_k - y) / h` equals it up to rounding (tested).
#[inline]
pub fn implicit_step(s: f64, z: f64, h: f64, gains: &[f64; 4]) -> ImplicitStep {
    implicit_step_estimated(s, z, h, gains, 0.0)
}

/// [`implicit_step`] with a disturbance estimate `w_hat` in the prediction
/// (I13): `s_{k+1} = s_k - h u_k + h w_hat`, so `b = s_k - h z_k + h w_hat`
/// and `u_k = (s_k + h w_hat - y) / h`. `w_hat = 0` is [`implicit_step`].
#[inline]
pub fn implicit_step_estimated(
    s: f64,
    z: f64,
    h: f64,
    gains: &[f64; 4],
    w_hat: f64,
) -> ImplicitStep {
    implicit_step_horizon(s, z, h, h, gains, w_hat)
}

/// The implicit step over a horizon `big_h >= h` (I15): the law is taken at
/// the end of the horizon, `s(t + H) = s_k - H u_k + H w_hat` with the
/// output held over it, and the integral is advanced by the period `h` the
/// output is actually held for:
///
/// ```text
/// (y, sigma) = solve_inclusion(s_k + H w_hat - H z_k, 1 + H a2 + H^2 a4, H a1, H^2 a3)
/// u_k        = a1 [y]^(1/2) + a2 y + z_k + H (a3 sigma + a4 y)   (= (s_k + H w_hat - y) / H)
/// z_{k+1}    = z_k + h (a3 sigma + a4 y)
/// ```
///
/// `H = h` is [`implicit_step_estimated`], bit for bit. As phi -> inf the
/// output tends to `u_k = s_k / H`: the loop's gain stays at or below
/// `1 / H` whatever phi, which is what keeps a loop whose delay is only
/// bounded stable (I15). `s_next` is `y`, the prediction at `t + H`.
#[inline]
pub fn implicit_step_horizon(
    s: f64,
    z: f64,
    h: f64,
    big_h: f64,
    gains: &[f64; 4],
    w_hat: f64,
) -> ImplicitStep {
    let [a1, a2, a3, a4] = *gains;
    let c = 1.0 + big_h * a2 + big_h * big_h * a4;
    let q = big_h * big_h * a3;
    let sp = s + big_h * w_hat;
    let (y, sigma) = solve_inclusion(sp - big_h * z, c, big_h * a1, q);
    let dead = y == 0.0 && q > 0.0;
    // In the dead zone (y = 0, sigma = (sp - H z) / q) the increment over
    // the horizon is (sp - H z) / H exactly: z(t + H) = sp / H, without the
    // rounding of z + (sp - H z) / H (which could leave z at a denormal
    // forever).
    let z_end = if dead {
        sp / big_h
    } else {
        z + big_h * (a3 * sigma + a4 * y)
    };
    let z_next = if big_h == h {
        z_end
    } else if dead {
        z + h * (sp - big_h * z) / (big_h * big_h)
    } else {
        z + h * (a3 * sigma + a4 * y)
    };
    let u = a1 * sig_half(y) + a2 * y + z_end;
    ImplicitStep {
        u,
        s_next: y,
        s_driving: y,
        sigma,
        z_next,
        saturated: false,
    }
}

/// The mean disturbance of the previous period on the nominal map (I13):
/// `w_hat_k = (s_k - s_{k-1}) / h_{k-1} + u_{k-1}`, exact for `s' = -u + w`
/// under a zero-order hold (the mean of w over that period).
#[inline]
pub fn disturbance_estimate(s: f64, s_prev: f64, u_prev: f64, h_prev: f64) -> f64 {
    (s - s_prev) / h_prev + u_prev
}

/// The disturbance estimate of (I13) low-passed (I16): `w_k = w_{k-1} +
/// beta (w^_k - w_{k-1})` with `w^_k` = [`disturbance_estimate`]`(s, s_prev,
/// u_prev, h_prev)`; `beta = 1` is the raw estimate, `beta = 0` keeps
/// `w_prev`. The controllers take `beta = 1 - exp(-wb h)` for a bandwidth wb.
#[inline]
pub fn filtered_estimate(
    w_prev: f64,
    s: f64,
    s_prev: f64,
    u_prev: f64,
    h_prev: f64,
    beta: f64,
) -> f64 {
    w_prev + beta * (disturbance_estimate(s, s_prev, u_prev, h_prev) - w_prev)
}

/// The conditioned implicit step under `|u| <= limit` (I10): the free step
/// of [`implicit_step`] when it respects the limit; otherwise
/// `u = limit sgn(u_free)` and the integral is driven by the realisable
/// sliding variable `y~`, the one for which the unsaturated law returns
/// exactly the applied `u`:
///
/// ```text
/// (y~, sigma) = solve_inclusion(u - z_k, a2 + h a4, a1, h a3)
/// z_{k+1}     = z_k + h (a3 sigma + a4 y~)   (so u = a1 [y~]^(1/2) + a2 y~ + z_{k+1})
/// s_next      = s_k - h u
/// ```
///
/// Under saturation `z_{k+1}` lies between `z_k` and `u` (I11): the
/// integral never runs past the limit it is held at. The free step is the
/// case `y~ = y` of the same equation, so the two agree at the limit.
/// Needs `a2 + h a4 > 0`.
#[inline]
pub fn conditioned_step(s: f64, z: f64, h: f64, gains: &[f64; 4], limit: f64) -> ImplicitStep {
    conditioned_step_estimated(s, z, h, gains, limit, 0.0)
}

/// [`conditioned_step`] with the disturbance estimate of
/// [`implicit_step_estimated`]; the realisable equation (I10) is the same
/// (`w_hat` cancels from it), the prediction is `s_k - h u + h w_hat`.
#[inline]
pub fn conditioned_step_estimated(
    s: f64,
    z: f64,
    h: f64,
    gains: &[f64; 4],
    limit: f64,
    w_hat: f64,
) -> ImplicitStep {
    let free = implicit_step_estimated(s, z, h, gains, w_hat);
    if free.u.abs() <= limit {
        return free;
    }
    let [a1, a2, a3, a4] = *gains;
    let u = limit * sgn(free.u);
    let q = h * a3;
    let (yt, sigma) = solve_inclusion(u - z, a2 + h * a4, a1, q);
    // Dead zone: the increment is u - z exactly, z_{k+1} = u.
    let z_next = if yt == 0.0 && q > 0.0 {
        u
    } else {
        z + h * (a3 * sigma + a4 * yt)
    };
    ImplicitStep {
        u,
        s_next: s - h * u + h * w_hat,
        s_driving: yt,
        sigma,
        z_next,
        saturated: true,
    }
}

/// The explicit (forward Euler) step of the project's convention
/// (`control/mod.rs`), for comparison (I7): `u_k = a1 [s_k]^(1/2) + a2 s_k +
/// z_k`, `z_{k+1} = z_k + h (a3 sgn(s_k) + a4 s_k)`, `s_next = s_k - h u_k`.
#[inline]
pub fn explicit_step(s: f64, z: f64, h: f64, gains: &[f64; 4]) -> ImplicitStep {
    let [a1, a2, a3, a4] = *gains;
    let u = a1 * sig_half(s) + a2 * s + z;
    ImplicitStep {
        u,
        s_next: s - h * u,
        s_driving: s,
        sigma: sgn(s),
        z_next: z + h * (a3 * sgn(s) + a4 * s),
        saturated: false,
    }
}

/// `[y]^(1/2)`.
#[inline]
fn sig_half(y: f64) -> f64 {
    y.abs().sqrt() * sgn(y)
}

/// One joint's state of the implicit reaching law: its integral `z` and,
/// for the disturbance estimate (I13), the previous call's `s`, `u` and `h`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ImplicitSta {
    /// The integral `z_k` of `a3 sgn(s) + a4 s` (eq. 22).
    pub z: f64,
    /// Whether the prediction uses [`disturbance_estimate`] (I13).
    pub estimate: bool,
    /// `(s, u, h)` of the previous successful call; `None` before the first.
    pub prev: Option<(f64, f64, f64)>,
}

impl ImplicitSta {
    /// A state with integral `z`, the plain implicit step (I3-I6).
    pub fn new(z: f64) -> Self {
        ImplicitSta {
            z,
            estimate: false,
            prev: None,
        }
    }

    /// A state with integral `z` whose prediction uses the previous
    /// period's disturbance estimate (I13; none on the first call).
    pub fn with_estimate(z: f64) -> Self {
        ImplicitSta {
            z,
            estimate: true,
            prev: None,
        }
    }

    /// One control period: the reaching-law output for the measured `s`,
    /// the period `h` until the next call (not the time since the previous
    /// one: the step looks ahead), the gains `[a1, a2, a3, a4]` of eq. 23 at
    /// the current phi, and an optional bound on `|u|`
    /// ([`conditioned_step`]). Advances `z` (and records `s`, `u`, `h`).
    /// Refuses a non-finite `s`, `h <= 0`, negative or non-finite gains,
    /// `a2 <= 0`, a limit `<= 0`; the state is unchanged on error.
    pub fn step(
        &mut self,
        s: f64,
        h: f64,
        gains: &[f64; 4],
        limit: Option<f64>,
    ) -> Result<ImplicitStep> {
        rule::finite("s", s)?;
        rule::positive("h", h)?;
        for (name, g) in ["a1", "a2", "a3", "a4"].into_iter().zip(gains) {
            rule::non_negative(name, *g)?;
        }
        rule::positive("a2", gains[1])?;
        let w_hat = match (self.estimate, self.prev) {
            (true, Some((sp, up, hp))) => disturbance_estimate(s, sp, up, hp),
            _ => 0.0,
        };
        let out = match limit {
            None => implicit_step_estimated(s, self.z, h, gains, w_hat),
            Some(l) => {
                rule::positive("limit", l)?;
                conditioned_step_estimated(s, self.z, h, gains, l, w_hat)
            }
        };
        if !(out.u.is_finite() && out.z_next.is_finite()) {
            return Err(Error::NonFinite {
                name: "implicit super-twisting output".into(),
                index: 0,
                value: out.u,
            });
        }
        self.z = out.z_next;
        self.prev = Some((s, out.u, h));
        Ok(out)
    }
}

/// The linear part (a1 = a3 = 0) of the implicit sampled loop at
/// `x = phi h`, for a plant of gain `b` (the realised `s` moves by
/// `-b h u`; `b = 1` on the model) whose `s` the controller sees `delay`
/// periods late, with `zt = h z` (I9). Without prediction the controller
/// uses `s^ = s_{k-d}`; `predicted` subtracts the moves the held outputs
/// still in flight make on the model, `s^ = s_{k-d} - sum_{j=1..d} h u_{k-j}`
/// (an ideal nominal predictor: exact on the model). State
/// `[s_k, .., s_{k-d}, zt_k, h u_{k-1}, .., h u_{k-d}]` (the last `d` only
/// when predicted):
///
/// ```text
/// c        = 1 + a20 x + a40 x^2
/// h u_k    = (1 - 1/c) s^ + zt_k / c
/// s_{k+1}  = s_k - b h u_k
/// zt_{k+1} = zt_k + a40 x^2 (s^ - zt_k) / c
/// ```
///
/// For `b = 1`, `d = 0` it is the backward Euler step of `s' = -a2 s - z`,
/// `z' = a4 s` (I8), with eigenvalues `1 / (1 - h mu)` for the continuous
/// eigenvalues `mu`: inside the unit circle for every `x > 0`.
pub fn implicit_loop_matrix(
    alpha20: f64,
    alpha40: f64,
    x: f64,
    plant_gain: f64,
    delay: usize,
    predicted: bool,
) -> DMatrix<f64> {
    let d = delay;
    let iz = d + 1;
    let nu = if predicted { d } else { 0 };
    let n = d + 2 + nu;
    let iu = |j: usize| iz + j; // h u_{k-j}, j = 1..nu
    let c = 1.0 + alpha20 * x + alpha40 * x * x;
    let g4 = alpha40 * x * x / c;
    // Rows over the state: s^, h u_k.
    let mut s_hat = vec![0.0; n];
    s_hat[d] = 1.0;
    for j in 1..=nu {
        s_hat[iu(j)] -= 1.0;
    }
    let mut hu: Vec<f64> = s_hat.iter().map(|v| (1.0 - 1.0 / c) * v).collect();
    hu[iz] += 1.0 / c;
    let mut m = DMatrix::zeros(n, n);
    for (k, (&huk, &sk)) in hu.iter().zip(&s_hat).enumerate() {
        m[(0, k)] = -plant_gain * huk;
        m[(iz, k)] = g4 * sk;
    }
    m[(0, 0)] += 1.0;
    m[(iz, iz)] += 1.0 - g4;
    for j in 1..=d {
        m[(j, j - 1)] = 1.0;
    }
    if nu > 0 {
        for (k, &huk) in hu.iter().enumerate() {
            m[(iu(1), k)] = huk;
        }
        for j in 2..=nu {
            m[(iu(j), iu(j - 1))] = 1.0;
        }
    }
    m
}

/// The linear part of the loop with the disturbance estimate (I13), no
/// delay, plant gain `b`, at `x = phi h`. State
/// `[s_k, zt_k, s_{k-1}, h u_{k-1}]`:
///
/// ```text
/// h w^     = s_k - s_{k-1} + h u_{k-1}
/// y        = (s_k + h w^ - zt_k) / c
/// h u_k    = s_k + h w^ - y
/// s_{k+1}  = s_k - b h u_k,   zt_{k+1} = zt_k + a40 x^2 y
/// ```
///
/// On the model (b = 1) the estimate is 0 and this is (I8). As phi -> infinity
/// it tends to `h u_k = s_k + (1 - b) h u_{k-1}`, stable iff `0 < b < 4/3`.
pub fn estimated_loop_matrix(alpha20: f64, alpha40: f64, x: f64, plant_gain: f64) -> DMatrix<f64> {
    let c = 1.0 + alpha20 * x + alpha40 * x * x;
    let g4 = alpha40 * x * x;
    let wh = [1.0, 0.0, -1.0, 1.0];
    let sp = [1.0 + wh[0], 0.0, wh[2], wh[3]];
    let y = [sp[0] / c, -1.0 / c, sp[2] / c, sp[3] / c];
    let mut m = DMatrix::zeros(4, 4);
    for (k, (&spk, &yk)) in sp.iter().zip(&y).enumerate() {
        let huk = spk - yk;
        m[(0, k)] = -plant_gain * huk;
        m[(1, k)] = g4 * yk;
        m[(3, k)] = huk;
    }
    m[(0, 0)] += 1.0;
    m[(1, 1)] += 1.0;
    m[(2, 0)] = 1.0;
    m
}

/// Spectral radius of [`estimated_loop_matrix`].
pub fn estimated_spectral_radius(alpha20: f64, alpha40: f64, x: f64, plant_gain: f64) -> f64 {
    super::sampled_data::matrix_spectral_radius(&estimated_loop_matrix(
        alpha20, alpha40, x, plant_gain,
    ))
}

/// The delay-free sampled surface loop of [`super::surface_loop`] with the
/// implicit reaching law in place of the explicit one (I14), at adaptive
/// gain `phi`: per joint, `s = Kp p + v`, the acceleration asked for
/// `u = -Kp v - u_ar`, the plant `v += h b u`, `p += h v` (semi-implicit
/// Euler, as `SurfaceLoop::matrix`), and `u_ar` from the linear part of
/// (I3-I6), `y = (s - h z) / c`, `u_ar = (s - y) / h`, `z += h a4 y`.
/// State `[p, v, zt = h z]`.
pub fn implicit_surface_loop_matrix(
    kp: f64,
    alpha20: f64,
    alpha40: f64,
    h: f64,
    plant_gain: f64,
    phi: f64,
) -> DMatrix<f64> {
    let (a2, a4) = (alpha20 * phi, alpha40 * phi * phi);
    let c = 1.0 + h * a2 + h * h * a4;
    // Rows over [p, v, zt].
    let s = [kp, 1.0, 0.0];
    let y = [s[0] / c, s[1] / c, -1.0 / c];
    let mut m = DMatrix::zeros(3, 3);
    for k in 0..3 {
        let u_ar = (s[k] - y[k]) / h;
        let u = -u_ar - if k == 1 { kp } else { 0.0 };
        let v_next = if k == 1 { 1.0 } else { 0.0 } + h * plant_gain * u;
        m[(1, k)] = v_next;
        m[(0, k)] = if k == 0 { 1.0 } else { 0.0 } + h * v_next;
        m[(2, k)] = if k == 2 { 1.0 } else { 0.0 } + h * h * a4 * y[k];
    }
    m
}

/// [`implicit_surface_loop_matrix`] with the measurement delay and fix 6's
/// predictor of [`super::surface_loop::SurfaceLoop`] (I14): the matrix of
/// `SurfaceLoop::matrix` (same state, same plant, same predictor) with only
/// the reaching law's rows replaced by the linear implicit law,
/// `y = (s - h zeta) / c`, `u_ar = (s - y) / h`, `zeta += h a4 y`, where `s`
/// is the surface of what the controller sees (predicted or not).
/// State `[p_k .. p_{k-d}, v_k .. v_{k-d}, zeta_k, a_{k-1} .. a_{k-d}, abar_k]`.
/// [`implicit_surface_loop_matrix_horizon`] with horizon 1 and the true delay
/// the told one.
pub fn implicit_surface_loop_matrix_delayed(
    sl: &super::surface_loop::SurfaceLoop,
    phi: f64,
) -> DMatrix<f64> {
    implicit_surface_loop_matrix_horizon(sl, phi, 1.0, sl.delay)
}

/// The sampled surface loop of [`implicit_surface_loop_matrix_delayed`] with
/// the implicit law over the horizon `H = horizon h` (I15; `horizon >= 1`
/// periods) on a loop whose measurement is `true_delay` periods old while
/// the controller (its predictor, when `sl.predicted`) is designed for
/// `sl.delay`. The linear law's rows:
///
/// ```text
/// c = 1 + H a2 + H^2 a4,   y = (s - H zeta) / c,   u_ar = (s - y) / H,   zeta += h a4 y
/// ```
///
/// `horizon = 1`, `true_delay = sl.delay` is
/// [`implicit_surface_loop_matrix_delayed`]. State as
/// `SurfaceLoop::matrix_with`.
pub fn implicit_surface_loop_matrix_horizon(
    sl: &super::surface_loop::SurfaceLoop,
    phi: f64,
    horizon: f64,
    true_delay: usize,
) -> DMatrix<f64> {
    let law = HorizonLaw::new(sl, phi, horizon);
    // The implicit law's rows.
    sl.matrix_with(phi, true_delay, |rows| {
        law.rows(rows.s, rows.zeta, rows.v_seen)
    })
}

/// The linear implicit law over the horizon `H = horizon h` at phi (I15):
/// Kp, `c = 1 + H a2 + H^2 a4` and `H`.
struct HorizonLaw {
    kp: f64,
    c: f64,
    big_h: f64,
}

impl HorizonLaw {
    fn new(sl: &super::surface_loop::SurfaceLoop, phi: f64, horizon: f64) -> Self {
        let (a2, a4, h, _) = sl.gains(phi);
        let big_h = horizon * h;
        HorizonLaw {
            kp: sl.kp,
            c: 1.0 + big_h * a2 + big_h * big_h * a4,
            big_h,
        }
    }

    /// Its rows from the predicted surface `sp` (rows over the loop's
    /// state): `y = (sp - H zeta) / c`, `u = -Kp v - (sp - y) / H`; `(u, y)`.
    fn rows(&self, sp: &[f64], zeta: &[f64], v_seen: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (c, big_h) = (self.c, self.big_h);
        let n = sp.len();
        let mut y = vec![0.0; n];
        axpy(&mut y, 1.0 / c, sp);
        axpy(&mut y, -big_h / c, zeta);
        let mut u = vec![0.0; n];
        axpy(&mut u, -self.kp, v_seen);
        axpy(&mut u, -1.0 / big_h, sp);
        axpy(&mut u, 1.0 / big_h, &y);
        (u, y)
    }
}

/// The sampled surface loop of [`implicit_surface_loop_matrix_horizon`] with
/// the low-passed disturbance estimate of (I16) in the law's prediction: the
/// linearisation of what `pp_itsmc_robust` computes with
/// `reaching_discretisation = "implicit"`, `implicit_horizon = horizon` and
/// `estimate_bandwidth = wb > 0` at `beta = 1 - exp(-wb h)` (its
/// [`filtered_estimate`] of the surface it sees, predicted when `sl.predicted`,
/// and of its previous `s_seen` and `u_reach`, then [`implicit_step_horizon`]
/// with `w_hat = w_est`). With `e = h w` (the estimate times the period):
///
/// ```text
/// e_k    = e_{k-1} + beta (s_k - s_{k-1} + h u_ar,k-1 - e_{k-1})       (I13, I16)
/// y      = (s_k + N e_k - H zeta_k) / c,   c = 1 + H a2 + H^2 a4        (s + H w_k = s + N e_k)
/// u_ar,k = (s_k + N e_k - y) / H,   u = -Kp v - u_ar,k,   zeta += h a4 y
/// ```
///
/// where `s` is the surface of what the controller sees and `N = horizon`.
/// State: [`implicit_surface_loop_matrix_horizon`]'s, then
/// `[s_{k-1}, h u_ar,k-1, e_{k-1}]` (`SurfaceLoop::matrix_with_extra`). With
/// `beta = 0` the estimate is held, not fed: the leading block is
/// [`implicit_surface_loop_matrix_horizon`] entry for entry, the columns of
/// `s_{k-1}` and `h u_ar,k-1` are 0 and `e`'s row is its own, so the
/// spectrum is the horizon's and `{0, 0, 1}` (tested). The controller with
/// `estimate_bandwidth = 0` has no estimate at all (`w_est = 0`): its loop is
/// [`implicit_surface_loop_matrix_horizon`].
pub fn implicit_surface_loop_matrix_estimate(
    sl: &super::surface_loop::SurfaceLoop,
    phi: f64,
    horizon: f64,
    true_delay: usize,
    beta: f64,
) -> DMatrix<f64> {
    let law = HorizonLaw::new(sl, phi, horizon);
    sl.matrix_with_extra(phi, true_delay, 3, |rows| {
        let n = rows.s.len();
        let (s_prev, x_prev, e_prev) = (&rows.extra[0], &rows.extra[1], &rows.extra[2]);
        // h w^ = s - s_prev + h u_ar,prev; e = e_prev + beta (h w^ - e_prev).
        let mut hw = rows.s.to_vec();
        axpy(&mut hw, -1.0, s_prev);
        axpy(&mut hw, 1.0, x_prev);
        let mut e = e_prev.clone();
        axpy(&mut e, -beta, e_prev);
        axpy(&mut e, beta, &hw);
        // The prediction at the horizon's end: s + H w = s + N e.
        let mut sp = rows.s.to_vec();
        axpy(&mut sp, horizon, &e);
        let (u, y) = law.rows(&sp, rows.zeta, rows.v_seen);
        // h u_ar = (sp - y) / N.
        let mut x_next = vec![0.0; n];
        axpy(&mut x_next, 1.0 / horizon, &sp);
        axpy(&mut x_next, -1.0 / horizon, &y);
        (u, y, vec![rows.s.to_vec(), x_next, e])
    })
}

/// Spectral radius of [`implicit_surface_loop_matrix_delayed`].
pub fn implicit_surface_spectral_radius_delayed(
    sl: &super::surface_loop::SurfaceLoop,
    phi: f64,
) -> f64 {
    super::sampled_data::matrix_spectral_radius(&implicit_surface_loop_matrix_delayed(sl, phi))
}

/// The intervals of phi in `[lo, hi]` where the sampled surface loop `sl`
/// with the implicit law over `horizon` periods is stable (the spectral
/// radius of [`implicit_surface_loop_matrix_horizon`], true delay the told
/// one, below 1), found as
/// [`super::surface_loop::SurfaceLoop::stable_phi`] finds the explicit
/// law's ([`super::surface_loop::stable_intervals`]). Fix 1c's floor with
/// the implicit law is the lower end of the first.
pub fn implicit_stable_phi(
    sl: &super::surface_loop::SurfaceLoop,
    lo: f64,
    hi: f64,
    points: usize,
    horizon: f64,
) -> Vec<(f64, f64)> {
    super::surface_loop::stable_intervals(lo, hi, points, |phi| {
        super::sampled_data::matrix_spectral_radius(&implicit_surface_loop_matrix_horizon(
            sl, phi, horizon, sl.delay,
        )) < 1.0
    })
}

/// The phi -> inf limit of the reaching loop alone (I15): the ideal nominal
/// predictor told `d`, the true delay `d_true`, horizon `n` periods, plant
/// gain `b`: `x_k = (s_{k-d'} - sum_{j=1..d} x_{k-j}) / N`,
/// `s_{k+1} = s_k - b x_k` with `x = h u`. State
/// `[s_k .. s_{k-d'}, x_{k-1} .. x_{k-d}]`. Its characteristic equation is
/// `(N + sum_{j=1..d} l^-j)(l - 1) + b l^-d' = 0` (tested at its eigenvalues).
pub fn horizon_limit_matrix(n: f64, b: f64, d: usize, d_true: usize) -> DMatrix<f64> {
    let ns = d_true + 1;
    let dim = ns + d;
    // x_k as a row over the state.
    let mut x = vec![0.0; dim];
    x[d_true] += 1.0 / n;
    for j in 1..=d {
        x[ns + j - 1] -= 1.0 / n;
    }
    let mut m = DMatrix::zeros(dim, dim);
    for (k, xk) in x.iter().enumerate() {
        m[(0, k)] = if k == 0 { 1.0 } else { 0.0 } - b * xk;
    }
    for i in 1..ns {
        m[(i, i - 1)] = 1.0;
    }
    if d > 0 {
        for (k, xk) in x.iter().enumerate() {
            m[(ns, k)] = *xk;
        }
        for j in 1..d {
            m[(ns + j, ns + j - 1)] = 1.0;
        }
    }
    m
}

/// [`horizon_limit_matrix`] with the low-passed estimate of (I16) in the
/// prediction: the phi -> inf limit of the reaching loop alone with
/// `x = h u`, the ideal nominal predictor told `d` behind the true delay
/// `d_true`, horizon `n` periods, plant gain `b`:
///
/// ```text
/// s^_k = s_{k-d'} - sum_{j=1..d} x_{k-j}
/// e_k  = e_{k-1} + beta (s^_k - s^_{k-1} + x_{k-1} - e_{k-1})   (e = h w, I13, I16)
/// x_k  = s^_k / N + e_k,   s_{k+1} = s_k - b x_k
/// ```
///
/// State `[s_k .. s_{k-d'}, x_{k-1} .. x_{k-m}, s^_{k-1}, e_{k-1}]`,
/// `m = max(d, 1)` (the estimate needs `x_{k-1}` even without prediction).
/// Its characteristic equation is
///
/// ```text
/// N (l - 1)^2 + (b l^-d' + (l - 1) sum_{j=1..d} l^-j) ((1 + N beta)(l - 1) + beta) = 0
/// ```
///
/// (tested at its eigenvalues): `beta = 0` is [`horizon_limit_matrix`]'s
/// equation times `(l - 1)`, the held estimate (and the stored `s^_{k-1}`,
/// with `x_{k-1}` for `d = 0`, at 0); `beta = 1`, `N = 1`, `d = d' = 0` is
/// (I13)'s `l^2 - 2 (1 - b) l + (1 - b) = 0`, the limit of
/// [`estimated_loop_matrix`].
pub fn horizon_estimate_limit_matrix(
    n: f64,
    b: f64,
    d: usize,
    d_true: usize,
    beta: f64,
) -> DMatrix<f64> {
    let ns = d_true + 1;
    let m = d.max(1);
    let dim = ns + m + 2;
    let ix = |j: usize| ns + j - 1; // x_{k-j}, j = 1..m
    let (i_sh, i_e) = (ns + m, ns + m + 1);
    let unit = |k: usize| {
        let mut r = vec![0.0; dim];
        r[k] = 1.0;
        r
    };
    let mut s_hat = unit(d_true);
    for j in 1..=d {
        s_hat[ix(j)] -= 1.0;
    }
    // h w^ = s^_k - s^_{k-1} + x_{k-1}; e = e_prev + beta (h w^ - e_prev).
    let mut hw = s_hat.clone();
    axpy(&mut hw, -1.0, &unit(i_sh));
    axpy(&mut hw, 1.0, &unit(ix(1)));
    let mut e = unit(i_e);
    axpy(&mut e, -beta, &unit(i_e));
    axpy(&mut e, beta, &hw);
    let mut x = vec![0.0; dim];
    axpy(&mut x, 1.0 / n, &s_hat);
    axpy(&mut x, 1.0, &e);
    let mut out = DMatrix::zeros(dim, dim);
    let mut set = |row: usize, r: &[f64]| {
        for (k, v) in r.iter().enumerate() {
            out[(row, k)] = *v;
        }
    };
    let mut s_next = unit(0);
    axpy(&mut s_next, -b, &x);
    set(0, &s_next);
    for i in 1..ns {
        set(i, &unit(i - 1));
    }
    set(ix(1), &x);
    for j in 2..=m {
        set(ix(j), &unit(ix(j - 1)));
    }
    set(i_sh, &s_hat);
    set(i_e, &e);
    out
}
