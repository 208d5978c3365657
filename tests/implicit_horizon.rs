//! The implicit reaching law over a horizon longer than the period
//! (`control::implicit_sta::implicit_step_horizon`, `docs/implicit_sta.md`,
//! I15): the inclusion it solves, the integral it advances, the limit of
//! large phi, the sampled surface loop with a delay told apart from the true
//! one (against an iterated simulation of the same loop), and the stability
//! I15 states.

use std::collections::VecDeque;

use nalgebra::DVector;
use proptest::prelude::*;

use prescribed::control::implicit_sta::{
    horizon_limit_matrix, implicit_step, implicit_step_estimated, implicit_step_horizon,
    implicit_surface_loop_matrix_delayed, implicit_surface_loop_matrix_horizon, solve_inclusion,
};
use prescribed::control::sampled_data::matrix_spectral_radius;
use prescribed::control::surface_loop::SurfaceLoop;
use prescribed::control::AdaptiveSuperTwisting;

const H: f64 = 1e-3;

fn table_i() -> AdaptiveSuperTwisting {
    AdaptiveSuperTwisting::new(10.0, 10.0, 30.0, 200.0, 30.0, 0.01).unwrap()
}

fn sig_half(y: f64) -> f64 {
    if y == 0.0 {
        0.0
    } else {
        y.abs().sqrt() * y.signum()
    }
}

proptest! {
    /// The horizon step solves its inclusion (I15), its output is the
    /// prediction's `(s + H w - y) / H`, and its integral moves by h / H of
    /// the law's move over the horizon.
    #[test]
    fn the_horizon_step_solves_its_inclusion(
        s in -5.0f64..5.0,
        z in -50.0f64..50.0,
        w in -20.0f64..20.0,
        log_phi in 0.0f64..8.0,
        horizon in 1.0f64..8.0,
    ) {
        let g = table_i().gains(10f64.powf(log_phi));
        let big_h = horizon * H;
        let st = implicit_step_horizon(s, z, H, big_h, &g, w);
        let [a1, a2, a3, a4] = g;
        let (c, p, q) = (1.0 + big_h * a2 + big_h * big_h * a4, big_h * a1, big_h * big_h * a3);
        let b = s + big_h * w - big_h * z;
        let scale = 1.0 + b.abs() + c * st.s_next.abs();
        // c y + p [y]^(1/2) + q sigma = b, sigma in Sgn(y).
        let residual = c * st.s_next + p * sig_half(st.s_next) + q * st.sigma - b;
        prop_assert!(residual.abs() <= 1e-12 * scale, "residual {residual}");
        prop_assert!(st.sigma.abs() <= 1.0);
        if st.s_next != 0.0 {
            prop_assert_eq!(st.sigma, st.s_next.signum());
        }
        // u = (s + H w - y) / H, to rounding.
        let u_pred = (s + big_h * w - st.s_next) / big_h;
        let tol = 1e-12 * (st.u.abs() + z.abs() + (s.abs() + big_h * w.abs() + st.s_next.abs()) / big_h);
        prop_assert!((st.u - u_pred).abs() <= tol,
            "u {} vs {}", st.u, u_pred);
        // The integral at the horizon's end is z + H (a3 sigma + a4 y); the
        // stored one moved by h / H of that.
        let z_end = st.u - a1 * sig_half(st.s_next) - a2 * st.s_next;
        let moved = st.z_next - z;
        let want = (H / big_h) * (z_end - z);
        prop_assert!((moved - want).abs() <= 1e-9 * (1.0 + z_end.abs() + z.abs()),
            "moved {moved} want {want}");
    }

    /// A horizon of one period is the plain implicit step (I3-I6), bit for
    /// bit, with and without the disturbance estimate.
    #[test]
    fn a_horizon_of_one_period_is_the_plain_step(
        s in -5.0f64..5.0,
        z in -50.0f64..50.0,
        w in -20.0f64..20.0,
        log_phi in 0.0f64..8.0,
        h in 1e-4f64..1e-2,
    ) {
        let g = table_i().gains(10f64.powf(log_phi));
        prop_assert_eq!(implicit_step_horizon(s, z, h, h, &g, 0.0), implicit_step(s, z, h, &g));
        prop_assert_eq!(implicit_step_horizon(s, z, h, h, &g, w), implicit_step_estimated(s, z, h, &g, w));
    }
}

/// The solution moves with b as the closed form's derivative says: a
/// finite-difference check of dy/db = 1 / (c + p / (2 sqrt|y|)) off the dead
/// zone, at the horizon's c, p, q.
#[test]
fn the_horizon_steps_derivative_by_finite_differences() {
    let g = table_i().gains(40.0);
    let big_h = 3.0 * H;
    let [a1, a2, a3, a4] = g;
    let (c, p, q) = (
        1.0 + big_h * a2 + big_h * big_h * a4,
        big_h * a1,
        big_h * big_h * a3,
    );
    for b in [-2.0, -0.3, 0.05, 0.7, 3.0] {
        let (y, _) = solve_inclusion(b, c, p, q);
        assert!(y != 0.0, "b {b} in the dead zone");
        let eps = 1e-7;
        let fd = (solve_inclusion(b + eps, c, p, q).0 - solve_inclusion(b - eps, c, p, q).0)
            / (2.0 * eps);
        let exact = 1.0 / (c + p / (2.0 * y.abs().sqrt()));
        assert!(
            (fd - exact).abs() < 1e-6 * exact.abs(),
            "b {b}: {fd} vs {exact}"
        );
        // And through the step: du/ds = (1 - dy/db) / H.
        let z = 0.2;
        let s = b + big_h * z;
        let du = (implicit_step_horizon(s + eps, z, H, big_h, &g, 0.0).u
            - implicit_step_horizon(s - eps, z, H, big_h, &g, 0.0).u)
            / (2.0 * eps);
        assert!(
            (du - (1.0 - exact) / big_h).abs() < 1e-5 * (1.0 - exact) / big_h,
            "b {b}: du/ds {du}"
        );
    }
}

/// As phi grows the output tends to s / H (the gain the horizon keeps the
/// loop at, I15); with H = h that is the dead beat of I8.
#[test]
fn large_phi_gives_the_horizons_gain() {
    for horizon in [1.0, 3.0, 5.0] {
        let big_h = horizon * H;
        for s in [-0.4, 1e-3, 2.0] {
            let st = implicit_step_horizon(s, 0.0, H, big_h, &table_i().gains(1e9), 0.0);
            assert!(
                (st.u - s / big_h).abs() < 1e-6 * (s / big_h).abs(),
                "horizon {horizon} s {s}: u {} vs {}",
                st.u,
                s / big_h
            );
        }
    }
}

fn surface(b: f64, told: usize, predicted: bool) -> SurfaceLoop {
    SurfaceLoop {
        kp: 20.0,
        alpha20: 10.0,
        alpha40: 200.0,
        h: H,
        plant_gain: b,
        delay: told,
        predicted,
        bandwidth: 10.0,
    }
}

/// The linear loop of `implicit_surface_loop_matrix_horizon`, stepped one
/// period at a time with its own histories: the plant `v += h b u`,
/// `p += h v`; the controller sees the state `true_delay` periods old,
/// advanced (when predicted) by the last `told` stored high-passed
/// accelerations; the linear implicit law over the horizon; the predictor's
/// low-pass `abar += beta (u - abar)` and the stored `u - abar`.
struct IteratedLoop {
    sl: SurfaceLoop,
    true_delay: usize,
    big_h: f64,
    phi: f64,
    p: VecDeque<f64>,
    v: VecDeque<f64>,
    zeta: f64,
    a: VecDeque<f64>,
    abar: f64,
}

impl IteratedLoop {
    fn step(&mut self) {
        let sl = self.sl;
        let (h, kp) = (sl.h, sl.kp);
        let (a2, a4) = (sl.alpha20 * self.phi, sl.alpha40 * self.phi * self.phi);
        let (mut p_seen, mut v_seen) = (self.p[self.true_delay], self.v[self.true_delay]);
        if sl.predicted {
            for j in (1..=sl.delay).rev() {
                v_seen += h * self.a[j - 1];
                p_seen += h * v_seen;
            }
        }
        let s = kp * p_seen + v_seen;
        let c = 1.0 + self.big_h * a2 + self.big_h * self.big_h * a4;
        let y = (s - self.big_h * self.zeta) / c;
        let u = -kp * v_seen - (s - y) / self.big_h;
        let v_new = self.v[0] + h * sl.plant_gain * u;
        let p_new = self.p[0] + h * v_new;
        self.v.push_front(v_new);
        self.p.push_front(p_new);
        self.v.pop_back();
        self.p.pop_back();
        self.zeta += h * a4 * y;
        let beta = if sl.predicted && sl.delay > 0 && sl.bandwidth > 0.0 {
            1.0 - (-sl.bandwidth * h).exp()
        } else {
            0.0
        };
        self.abar = if beta > 0.0 {
            (1.0 - beta) * self.abar + beta * u
        } else {
            0.0
        };
        if sl.delay > 0 {
            self.a.push_front(u - self.abar);
            self.a.pop_back();
        }
    }

    /// The state in the matrix's order.
    fn state(&self) -> DVector<f64> {
        let mut x: Vec<f64> = self.p.iter().chain(self.v.iter()).copied().collect();
        x.push(self.zeta);
        x.extend(self.a.iter().copied());
        x.push(self.abar);
        DVector::from_vec(x)
    }
}

/// The matrix with the told delay apart from the true one is the loop
/// stepped one period at a time, for delays over- and under-stated and
/// horizons 1 and 3; with equal delays and horizon 1 it is
/// `implicit_surface_loop_matrix_delayed`.
#[test]
fn the_mismatched_loop_matrix_is_the_iterated_loop() {
    for (told, true_delay, predicted) in [
        (2, 0, true),
        (2, 1, true),
        (2, 3, true),
        (1, 2, false),
        (0, 2, false),
        (2, 2, true),
    ] {
        for horizon in [1.0, 3.0] {
            for (b, phi) in [(0.28, 7.0), (1.0, 60.0), (1.7, 500.0)] {
                let sl = surface(b, told, predicted);
                let m = implicit_surface_loop_matrix_horizon(&sl, phi, horizon, true_delay);
                let dm = told.max(true_delay);
                let mut it = IteratedLoop {
                    sl,
                    true_delay,
                    big_h: horizon * H,
                    phi,
                    p: (0..=dm).map(|j| 0.01 * (j as f64 + 1.0)).collect(),
                    v: (0..=dm).map(|j| -0.2 + 0.07 * j as f64).collect(),
                    zeta: 0.3,
                    a: (0..told).map(|j| 0.5 - 0.3 * j as f64).collect(),
                    abar: if predicted && told > 0 { 0.05 } else { 0.0 },
                };
                let mut x = it.state();
                assert_eq!(m.nrows(), x.len());
                for k in 0..40 {
                    it.step();
                    x = &m * x;
                    let want = it.state();
                    let err = (&x - &want).amax();
                    assert!(
                        err <= 1e-12 * (1.0 + want.amax()),
                        "told {told} true {true_delay} H {horizon} b {b} phi {phi} step {k}: {err}"
                    );
                }
            }
        }
    }
    for (b, d, pr) in [(0.28, 2, true), (1.0, 1, false), (2.0, 0, false)] {
        let sl = surface(b, d, pr);
        for phi in [5.0, 50.0, 1e4] {
            assert_eq!(
                implicit_surface_loop_matrix_horizon(&sl, phi, 1.0, d),
                implicit_surface_loop_matrix_delayed(&sl, phi)
            );
        }
    }
}

/// I15's claims on the linear loop, h = 1 ms, Table I, the design told 2 ms
/// and predicting it with fix 6 (bandwidth 10/s): with the plain implicit
/// step a shorter true delay is unstable at large phi; over a horizon of
/// d + 1 = 3 periods the loop is stable for every phi from 5 to 10^6, every
/// plant gain from 0.28 to 2 and every true delay from 0 to 3 periods; it
/// is lost for b = 2.5 with a 3-period delay, and for b = 2 with 4.
#[test]
fn a_horizon_of_d_plus_one_keeps_a_bounded_delay_stable() {
    let radius = |b: f64, true_delay: usize, horizon: f64, phi: f64| {
        matrix_spectral_radius(&implicit_surface_loop_matrix_horizon(
            &surface(b, 2, true),
            phi,
            horizon,
            true_delay,
        ))
    };
    // Plain implicit step, told 2 ms, true 0 or 1: unstable at large phi.
    assert!(radius(1.0, 0, 1.0, 1e3) > 1.1);
    assert!(radius(1.0, 1, 1.0, 1e3) > 1.1);
    assert!(radius(0.28, 0, 1.0, 1e3) > 1.0);
    let phis: Vec<f64> = (0..=60)
        .map(|k| 5.0 * (2e5f64).powf(k as f64 / 60.0))
        .collect();
    let mut worst: f64 = 0.0;
    for kb in 0..=18 {
        let b = 0.28 + (2.0 - 0.28) * kb as f64 / 18.0;
        for true_delay in 0..=3 {
            for &phi in &phis {
                worst = worst.max(radius(b, true_delay, 3.0, phi));
            }
        }
    }
    assert!(worst < 1.0, "worst radius {worst}");
    // The limits of the claim.
    assert!(radius(2.5, 3, 3.0, 1e6) > 1.0);
    assert!(radius(2.0, 4, 3.0, 1e6) > 1.0);
    // Two periods are not enough for b = 2 with a 1 ms true delay.
    assert!(radius(2.0, 1, 2.0, 1e6) > 1.0);
}

/// The explicit law's matrix with the delays apart reduces to
/// `SurfaceLoop::matrix` when they are equal.
#[test]
fn the_explicit_matrix_at_the_told_delay_is_the_matrix() {
    for (b, d, pr) in [(0.28, 2, true), (1.0, 1, false)] {
        let sl = surface(b, d, pr);
        for phi in [5.0, 40.0] {
            assert_eq!(sl.matrix_at_delay(phi, d), sl.matrix(phi));
        }
    }
}

/// I15's characteristic equation, `(N + sum_{j=1..d} l^-j)(l - 1) + b l^-d' = 0`
/// (times `l^(d + d')`), holds at every eigenvalue of the limit recursion, and for
/// `d' = d` its telescoped form `N l^(d+1) - (N - 1) l^d - (1 - b) = 0` too.
#[test]
fn the_limit_loops_characteristic_equation() {
    use nalgebra::Complex;
    for n in [1.0, 2.0, 3.0, 5.0] {
        for b in [0.28, 1.0, 2.0] {
            for d in 0..=3usize {
                for d_true in 0..=3usize {
                    let m = horizon_limit_matrix(n, b, d, d_true);
                    for l in m.complex_eigenvalues().iter() {
                        // Times l^(d + d'): a polynomial of degree d + d' + 1,
                        // the matrix's dimension, so every eigenvalue is a root.
                        let mut lead = l.powi(d as i32) * n;
                        for j in 1..=d {
                            lead += l.powi((d - j) as i32);
                        }
                        let p = lead * (l - 1.0) * l.powi(d_true as i32) + l.powi(d as i32) * b;
                        let scale = (1.0 + l.norm()).powi((d + d_true + 1) as i32) * (n + b);
                        assert!(
                            p.norm() < 1e-9 * scale,
                            "N {n} b {b} d {d} d' {d_true}: p({l}) = {p}"
                        );
                        // With d' = d the polynomial is l^d times the telescoped
                        // one: the other d eigenvalues are 0 (2d of them at b = 1,
                        // found only to about eps^(1/2d)).
                        if d_true == d && l.norm() > 0.05 {
                            let q = l.powi(d as i32 + 1) * n
                                - l.powi(d as i32) * (n - 1.0)
                                - Complex::new(1.0 - b, 0.0);
                            assert!(
                                q.norm() < 1e-9 * (1.0 + l.norm()).powi(d as i32 + 1) * n,
                                "N {n} b {b} d {d}: q({l}) = {q}"
                            );
                        }
                    }
                }
            }
        }
    }
}

/// The low-passed estimate (I16): `beta = 1` is (I13)'s raw estimate,
/// `beta = 0` keeps the previous value, and in between it is the convex
/// combination.
#[test]
fn the_filtered_estimate_is_the_low_pass_of_the_raw_one() {
    use prescribed::control::implicit_sta::{disturbance_estimate, filtered_estimate};
    let (s, s_prev, u_prev, h) = (0.31, 0.27, -4.0, 1e-3);
    let raw = disturbance_estimate(s, s_prev, u_prev, h);
    assert_eq!(filtered_estimate(7.0, s, s_prev, u_prev, h, 1.0), raw);
    assert_eq!(filtered_estimate(7.0, s, s_prev, u_prev, h, 0.0), 7.0);
    let beta = 1.0 - (-50.0f64 * h).exp();
    let w = filtered_estimate(7.0, s, s_prev, u_prev, h, beta);
    assert!((w - (7.0 + beta * (raw - 7.0))).abs() < 1e-12 * raw.abs().max(7.0));
}

/// On the nominal map with a constant disturbance, s' = -u + w held over
/// each period, the horizon's law leaves the offset s* = H w of (I12), and
/// with the low-passed estimate in its prediction (I16) the offset goes:
/// s -> 0 and the integral z -> w.
#[test]
fn the_estimate_removes_the_horizons_offset() {
    use prescribed::control::implicit_sta::filtered_estimate;
    let law = table_i();
    let (h, big_h, w) = (1e-3, 3e-3, 5.0);
    let beta = 1.0 - (-50.0f64 * h).exp();
    for estimate in [false, true] {
        let (mut s, mut z, mut w_est) = (0.2, 0.0, 0.0);
        let mut prev: Option<(f64, f64)> = None;
        let phi = 20.0;
        for _ in 0..20000 {
            if estimate {
                if let Some((sp, up)) = prev {
                    w_est = filtered_estimate(w_est, s, sp, up, h, beta);
                }
            }
            let st = implicit_step_horizon(s, z, h, big_h, &law.gains(phi), w_est);
            prev = Some((s, st.u));
            z = st.z_next;
            s += h * (w - st.u);
        }
        if estimate {
            assert!(s.abs() < 1e-9, "with the estimate: s = {s}");
            assert!((z - w).abs() < 1e-6, "z = {z}");
            assert!((w_est - w).abs() < 1e-6, "w_est = {w_est}");
        } else {
            assert!(
                (s - big_h * w).abs() < 1e-9,
                "without: s = {s}, H w = {}",
                big_h * w
            );
        }
    }
}
