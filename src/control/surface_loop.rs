//! The linear sampled loop of the sliding surface, the reaching law and a
//! plant whose inertia differs from the model's (`docs/pp_itsmc_robust.md`,
//! section "Fix 6"): why a heavy plant with a measurement delay loses psi
//! for every phi, and why the delay predictor restores a stable band.
//!
//! Near `v = 0` the transformed error is linear (`pi1 ~ r0 e / psi_inf`),
//! and per joint (an eigen-direction of `M^-1 M^`, of gain `b`) the law and
//! the plant are, with the terms that decide stability,
//!
//! ```text
//! s = Kp p + v                      (eq. 20; the KI terms are 1e-3 of Kp)
//! u = -Kp v - a2 s - zeta           (eq. 22: the acceleration asked for)
//! zeta' = a4 s                      (the reaching law's integral)
//! p'' = b u                         (true plant: b = 1 on the model)
//! ```
//!
//! `a2 = a20 phi`, `a4 = a40 phi^2`; the sqrt and sign terms of eq. 22 are
//! left out (the linear part dominates once `|s| >> (a1 / a2)^2`). Without
//! sampling, Routh's condition on `l^3 + b (Kp + a2) l^2 + b (a2 Kp + a4) l
//! + b a4 Kp` is `b (Kp + a2) (a2 Kp + a4) > a4 Kp`: the loop needs
//! `b > b*(phi)` ([`continuous_gain_limit`]), which with Table I is at most
//! 0.34 (at phi ~ 1.4) and falls as phi grows. Sampled at `h` with the
//! plant's semi-implicit Euler step, a measurement `d` periods old and, for
//! fix 6, the prediction with the nominal accelerations high-passed at
//! `wb` ([`super::delay_predictor`]), the loop is the matrix of
//! [`SurfaceLoop::matrix`]; its spectral radius decides.

use nalgebra::DMatrix;

/// The sampled loop's figures (all per joint).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceLoop {
    /// Kp of the surface.
    pub kp: f64,
    /// alpha20, alpha40 of the reaching law.
    pub alpha20: f64,
    /// alpha40.
    pub alpha40: f64,
    /// Control period h, s.
    pub h: f64,
    /// The plant's gain b: the model's inertia over the plant's (an
    /// eigenvalue of `M^-1 M^`; 1 on the model, < 1 on a heavier plant).
    pub plant_gain: f64,
    /// Measurement delay, control periods.
    pub delay: usize,
    /// Whether the delay is predicted (fix 6).
    pub predicted: bool,
    /// The predictor's low-pass bandwidth wb, 1/s (0: none).
    pub bandwidth: f64,
}

impl SurfaceLoop {
    /// The matrix of one control period at adaptive gain `phi`. State:
    /// `[p_k .. p_{k-d}, v_k .. v_{k-d}, zeta_k, a_{k-1} .. a_{k-d}, abar_k]`
    /// (positions, velocities, the reaching integral, the predictor's stored
    /// high-passed accelerations and its low-pass).
    pub fn matrix(&self, phi: f64) -> DMatrix<f64> {
        self.matrix_at_delay(phi, self.delay)
    }

    /// [`Self::matrix`] on a loop whose measurement is `true_delay` periods
    /// old while the controller is designed (and, when `predicted`, predicts)
    /// for `self.delay`: what a delay that is only bounded does to the told
    /// design (`docs/implicit_sta.md`, I15).
    pub fn matrix_at_delay(&self, phi: f64, true_delay: usize) -> DMatrix<f64> {
        let (a2, _, _, kp) = self.gains(phi);
        // u = -Kp v - a2 s - zeta; zeta' = a4 s.
        self.matrix_with(phi, true_delay, |rows| {
            let mut u = vec![0.0; rows.s.len()];
            axpy(&mut u, -kp, rows.v_seen);
            axpy(&mut u, -a2, rows.s);
            axpy(&mut u, -1.0, rows.zeta);
            (u, rows.s.to_vec())
        })
    }

    /// `(a2, a4, h, Kp)` at `phi`: `a2 = alpha20 phi`, `a4 = alpha40 phi^2`.
    pub(crate) fn gains(&self, phi: f64) -> (f64, f64, f64, f64) {
        (
            self.alpha20 * phi,
            self.alpha40 * phi * phi,
            self.h,
            self.kp,
        )
    }

    /// The matrix of [`Self::matrix`] with the reaching law's rows given by
    /// `law`: from the rows of what the controller sees ([`LawRows`]) it
    /// returns `(u, x)`, the acceleration asked for and what the reaching
    /// integral takes in (`zeta' = a4 x`). The plant, the delay line and the
    /// predictor's rows are the same for every law.
    /// The measurement is `true_delay` periods old while the controller is
    /// designed for `self.delay` (its predictor, when `predicted`, adds the
    /// last `self.delay` outputs): the told delay and the true one apart
    /// (`docs/implicit_sta.md`, I15; [`Self::matrix`] has them equal).
    /// State `[p_k .. p_{k-D}, v_k .. v_{k-D}, zeta_k, a_{k-1} .. a_{k-d},
    /// abar_k]` with `D = max(d, true_delay)`.
    pub(crate) fn matrix_with(
        &self,
        phi: f64,
        true_delay: usize,
        law: impl FnOnce(LawRows<'_>) -> (Vec<f64>, Vec<f64>),
    ) -> DMatrix<f64> {
        self.matrix_with_extra(phi, true_delay, 0, |rows| {
            let (u, x) = law(rows);
            (u, x, Vec::new())
        })
    }

    /// [`Self::matrix_with`] with `extra` states of the law's own appended
    /// after `abar_k` (a disturbance estimate and what it differences,
    /// `docs/implicit_sta.md`, I16): `law` sees their unit rows in
    /// [`LawRows::extra`] and returns, besides `(u, x)`, the `extra` rows of
    /// their next values over the state. `extra = 0` is
    /// [`Self::matrix_with`], entry for entry; the other rows do not depend
    /// on `extra`.
    pub(crate) fn matrix_with_extra(
        &self,
        phi: f64,
        true_delay: usize,
        extra: usize,
        law: impl FnOnce(LawRows<'_>) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>),
    ) -> DMatrix<f64> {
        let d = self.delay;
        let dm = d.max(true_delay);
        let (_, a4, h, kp) = self.gains(phi);
        let n = 2 * (dm + 1) + 1 + d + 1 + extra;
        let ip = |j: usize| j;
        let iv = |j: usize| dm + 1 + j;
        let iz = 2 * (dm + 1);
        let ia = |j: usize| iz + j; // a_{k-j}, j = 1..d
        let ibar = iz + d + 1;
        let ix = |j: usize| ibar + 1 + j; // the law's extra states, j = 0..extra
        let unit = |k: usize| {
            let mut r = vec![0.0; n];
            r[k] = 1.0;
            r
        };
        // What the controller sees, as rows over the state.
        let (mut p_seen, mut v_seen) = (unit(ip(true_delay)), unit(iv(true_delay)));
        if self.predicted {
            for j in (1..=d).rev() {
                axpy(&mut v_seen, h, &unit(ia(j)));
                let v = v_seen.clone();
                axpy(&mut p_seen, h, &v);
            }
        }
        let mut s = vec![0.0; n];
        axpy(&mut s, kp, &p_seen);
        axpy(&mut s, 1.0, &v_seen);
        let extra_units: Vec<Vec<f64>> = (0..extra).map(|j| unit(ix(j))).collect();
        let (u, x, extra_next) = law(LawRows {
            s: &s,
            v_seen: &v_seen,
            zeta: &unit(iz),
            extra: &extra_units,
        });
        assert_eq!(extra_next.len(), extra, "one next row per extra state");
        let mut m = DMatrix::zeros(n, n);
        let mut set = |row: usize, r: &[f64]| {
            for (k, x) in r.iter().enumerate() {
                m[(row, k)] = *x;
            }
        };
        // The plant: v += h b u; p += h v (new).
        let mut v_next = unit(iv(0));
        axpy(&mut v_next, h * self.plant_gain, &u);
        let mut p_next = unit(ip(0));
        axpy(&mut p_next, h, &v_next);
        set(iv(0), &v_next);
        set(ip(0), &p_next);
        for j in 1..=dm {
            set(ip(j), &unit(ip(j - 1)));
            set(iv(j), &unit(iv(j - 1)));
        }
        let mut z_next = unit(iz);
        axpy(&mut z_next, h * a4, &x);
        set(iz, &z_next);
        // The predictor's low-pass and history: abar' = abar + beta (u - abar),
        // a_{k} stored as u - abar'.
        // Without a low-pass in use abar stays 0 (its row is 0, eigenvalue 0).
        let beta = if self.predicted && d > 0 && self.bandwidth > 0.0 {
            1.0 - (-self.bandwidth * h).exp()
        } else {
            0.0
        };
        let mut bar_next = vec![0.0; n];
        if beta > 0.0 {
            axpy(&mut bar_next, 1.0 - beta, &unit(ibar));
            axpy(&mut bar_next, beta, &u);
        }
        set(ibar, &bar_next);
        if d > 0 {
            let mut a_new = u.clone();
            axpy(&mut a_new, -1.0, &bar_next);
            set(ia(1), &a_new);
            for j in 2..=d {
                set(ia(j), &unit(ia(j - 1)));
            }
        }
        for (j, r) in extra_next.iter().enumerate() {
            set(ix(j), r);
        }
        m
    }

    /// Spectral radius of [`Self::matrix`].
    pub fn spectral_radius(&self, phi: f64) -> f64 {
        super::sampled_data::matrix_spectral_radius(&self.matrix(phi))
    }

    /// The intervals of phi in `[lo, hi]` where the loop is stable (spectral
    /// radius < 1), on a geometric grid of `points` values, each end refined
    /// by bisection to a relative 1e-9. Empty: no phi there is stable.
    pub fn stable_phi(&self, lo: f64, hi: f64, points: usize) -> Vec<(f64, f64)> {
        stable_intervals(lo, hi, points, |phi| self.spectral_radius(phi) < 1.0)
    }
}

/// The intervals of phi in `[lo, hi]` where `stable(phi)`, on a geometric
/// grid of `points` values, each end refined by bisection to a relative
/// 1e-9 ([`SurfaceLoop::stable_phi`]; with the implicit law
/// [`super::implicit_sta::implicit_stable_phi`]).
pub fn stable_intervals(
    lo: f64,
    hi: f64,
    points: usize,
    stable: impl Fn(f64) -> bool,
) -> Vec<(f64, f64)> {
    let points = points.max(2);
    let grid: Vec<f64> = (0..points)
        .map(|k| lo * (hi / lo).powf(k as f64 / (points - 1) as f64))
        .collect();
    let edge = |mut a: f64, mut b: f64| {
        // stable(a) != stable(b); returns the point where it changes.
        let sa = stable(a);
        while (b - a).abs() > 1e-9 * b.abs() {
            let mid = 0.5 * (a + b);
            if stable(mid) == sa {
                a = mid;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
    };
    let mut out = Vec::new();
    let mut start = stable(grid[0]).then_some(grid[0]);
    for w in grid.windows(2) {
        let (a, b) = (w[0], w[1]);
        match (stable(a), stable(b), start) {
            (false, true, _) => start = Some(edge(a, b)),
            (true, false, Some(s0)) => {
                out.push((s0, edge(a, b)));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s0) = start {
        out.push((s0, hi));
    }
    out
}

/// The rows a reaching law of [`SurfaceLoop::matrix_with`] is built from,
/// each over the loop's state.
pub(crate) struct LawRows<'a> {
    /// The surface of what the controller sees, `s = Kp p + v`.
    pub s: &'a [f64],
    /// The velocity the controller sees.
    pub v_seen: &'a [f64],
    /// The reaching integral zeta.
    pub zeta: &'a [f64],
    /// The unit rows of the law's extra states
    /// ([`SurfaceLoop::matrix_with_extra`]; empty for
    /// [`SurfaceLoop::matrix_with`]).
    pub extra: &'a [Vec<f64>],
}

/// `y += a x`.
pub(crate) fn axpy(y: &mut [f64], a: f64, x: &[f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// `b*(phi) = a4 Kp / ((Kp + a2)(a2 Kp + a4))`: the continuous loop (h -> 0,
/// no delay) is stable for plant gains `b > b*` (Routh).
pub fn continuous_gain_limit(kp: f64, alpha20: f64, alpha40: f64, phi: f64) -> f64 {
    let (a2, a4) = (alpha20 * phi, alpha40 * phi * phi);
    a4 * kp / ((kp + a2) * (a2 * kp + a4))
}
