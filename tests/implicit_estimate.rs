//! The linear sampled surface loop with the implicit law over a horizon and
//! the low-passed disturbance estimate in its prediction
//! (`control::implicit_sta::implicit_surface_loop_matrix_estimate`,
//! `docs/implicit_sta.md`, I16), and its phi -> inf limit of the reaching
//! loop alone (`horizon_estimate_limit_matrix`): against the loop stepped
//! one period at a time with the functions the controller calls, at
//! `beta = 0` against the horizon's matrices without the estimate, the
//! limit's characteristic equation at its eigenvalues, and the table of
//! `tools/horizon_estimate_limit.py` (an independent numpy model of the
//! same loops) reproduced from its JSON.

use crate::common;

use std::collections::VecDeque;

use nalgebra::{Complex, DMatrix, DVector};

use prescribed::control::delay_predictor::{predict, split_bias};
use prescribed::control::implicit_sta::{
    estimated_spectral_radius, filtered_estimate, horizon_estimate_limit_matrix,
    horizon_limit_matrix, implicit_step_horizon, implicit_surface_loop_matrix_estimate,
    implicit_surface_loop_matrix_horizon,
};
use prescribed::control::sampled_data::matrix_spectral_radius;
use prescribed::control::surface_loop::SurfaceLoop;

const H: f64 = 1e-3;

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

/// The linear loop stepped one period at a time with the scalar functions
/// `pp_itsmc_robust` calls: the plant `v += h b u`, `p += h v`; the
/// measurement `true_delay` periods old advanced by the predictor
/// (`delay_predictor::predict` over the stored high-passed accelerations,
/// when predicted); the estimate `filtered_estimate(w, s, s_prev, u_prev, h,
/// beta)` of the surface seen and the previous call's `s` and `u_ar`; the
/// law `implicit_step_horizon(s, z, h, H, [0, a2, 0, a4], w)` (its linear
/// part: a1 = a3 = 0); the command `u = -Kp v - u_ar`; the predictor's
/// bias `split_bias`.
struct IteratedLoop {
    sl: SurfaceLoop,
    true_delay: usize,
    big_h: f64,
    phi: f64,
    beta: f64,
    p: VecDeque<f64>,
    v: VecDeque<f64>,
    z: f64,
    /// The stored high-passed accelerations, newest first.
    a: VecDeque<f64>,
    abar: f64,
    s_prev: f64,
    u_prev: f64,
    w: f64,
}

impl IteratedLoop {
    fn step(&mut self) {
        let sl = self.sl;
        let (h, kp) = (sl.h, sl.kp);
        let gains = [
            0.0,
            sl.alpha20 * self.phi,
            0.0,
            sl.alpha40 * self.phi * self.phi,
        ];
        let (p_m, v_m) = (self.p[self.true_delay], self.v[self.true_delay]);
        let (p_seen, v_seen) = if sl.predicted {
            let hist: Vec<f64> = self.a.iter().copied().collect();
            predict(p_m, v_m, &hist, h)
        } else {
            (p_m, v_m)
        };
        let s = kp * p_seen + v_seen;
        self.w = filtered_estimate(self.w, s, self.s_prev, self.u_prev, h, self.beta);
        let st = implicit_step_horizon(s, self.z, h, self.big_h, &gains, self.w);
        let u = -kp * v_seen - st.u;
        self.z = st.z_next;
        self.s_prev = s;
        self.u_prev = st.u;
        let v_new = self.v[0] + h * sl.plant_gain * u;
        let p_new = self.p[0] + h * v_new;
        self.v.push_front(v_new);
        self.p.push_front(p_new);
        self.v.pop_back();
        self.p.pop_back();
        if sl.delay > 0 {
            let beta = if sl.predicted && sl.bandwidth > 0.0 {
                1.0 - (-sl.bandwidth * h).exp()
            } else {
                0.0
            };
            let (mean, high) = split_bias(u, self.abar, beta);
            self.abar = mean;
            self.a.push_front(high);
            self.a.pop_back();
        }
    }

    /// The state in the matrix's order, with `h u_ar` and `e = h w`.
    fn state(&self) -> DVector<f64> {
        let mut x: Vec<f64> = self.p.iter().chain(self.v.iter()).copied().collect();
        x.push(self.z);
        x.extend(self.a.iter().copied());
        x.push(self.abar);
        x.extend([self.s_prev, self.sl.h * self.u_prev, self.sl.h * self.w]);
        DVector::from_vec(x)
    }
}

/// (a) The matrix is the loop stepped one period at a time from random
/// states, for horizons 1 and 3, true delays under-, over- and correctly
/// stated (and one loop without prediction), beta 0, 0.05 and 0.2.
#[test]
fn the_estimate_matrix_is_the_iterated_loop() {
    let mut rng = common::Sampler::new(0x16_e5);
    for (told, true_delay, predicted) in [
        (2, 0, true),
        (2, 1, true),
        (2, 2, true),
        (2, 3, true),
        (1, 2, false),
    ] {
        for horizon in [1.0, 3.0] {
            for beta in [0.0, 0.05, 0.2] {
                for (b, phi) in [(0.28, 7.0), (1.0, 60.0), (1.7, 500.0)] {
                    let sl = surface(b, told, predicted);
                    let m =
                        implicit_surface_loop_matrix_estimate(&sl, phi, horizon, true_delay, beta);
                    let dm = told.max(true_delay);
                    let mut it = IteratedLoop {
                        sl,
                        true_delay,
                        big_h: horizon * H,
                        phi,
                        beta,
                        p: rng.vec(dm + 1, -0.05, 0.05).into(),
                        v: rng.vec(dm + 1, -0.5, 0.5).into(),
                        z: rng.uniform(-1.0, 1.0),
                        a: rng.vec(told, -1.0, 1.0).into(),
                        abar: if predicted {
                            rng.uniform(-0.5, 0.5)
                        } else {
                            0.0
                        },
                        s_prev: rng.uniform(-0.5, 0.5),
                        u_prev: rng.uniform(-20.0, 20.0),
                        w: rng.uniform(-10.0, 10.0),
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
                            "told {told} true {true_delay} N {horizon} beta {beta} b {b} \
                             phi {phi} step {k}: {err}"
                        );
                    }
                }
            }
        }
    }
}

/// `det(l I - a) = l^zeros (l - 1) det(l I - b)` at 24 points `l` on the
/// circles of radius 1.5, 2 and 3 (more than the degree: the characteristic
/// polynomials are equal, so are the spectra), each to a relative 1e-12.
/// Away from the spectrum the determinant is well conditioned, unlike the
/// eigenvalues of the loops' near-double pairs, which a solver finds only to
/// about 1e-8.
fn same_spectrum_and(a: &DMatrix<f64>, b: &DMatrix<f64>, zeros: i32, what: &str) {
    assert_eq!(a.nrows(), b.nrows() + zeros as usize + 1, "{what}");
    let char_poly = |m: &DMatrix<f64>, l: Complex<f64>| {
        let n = m.nrows();
        (DMatrix::from_diagonal_element(n, n, l) - m.map(|x| Complex::new(x, 0.0))).determinant()
    };
    for radius in [1.5, 2.0, 3.0] {
        for k in 0..8 {
            let l = Complex::from_polar(radius, 0.3 + k as f64 * std::f64::consts::PI / 4.0);
            let got = char_poly(a, l);
            let want = char_poly(b, l) * l.powi(zeros) * (l - 1.0);
            assert!(
                (got - want).norm() <= 1e-12 * want.norm(),
                "{what}: at {l}: {got} vs {want}"
            );
        }
    }
}

/// (b) beta = 0 holds the estimate: the leading block is the horizon's
/// matrix entry for entry, the stored `s_{k-1}` and `h u_ar` feed nothing,
/// and the spectrum is the horizon's with 0, 0 and 1 (the characteristic
/// polynomials to a relative 1e-12).
#[test]
fn beta_zero_is_the_horizons_loop_and_the_held_estimate() {
    for (told, true_delay) in [(2, 0), (2, 1), (2, 2), (2, 3), (1, 0)] {
        for horizon in [1.0, 3.0] {
            for b in [0.25, 0.28, 1.0, 2.0] {
                for phi in [5.0, 60.0, 1e3, 1e6] {
                    let sl = surface(b, told, true);
                    let m =
                        implicit_surface_loop_matrix_estimate(&sl, phi, horizon, true_delay, 0.0);
                    let base = implicit_surface_loop_matrix_horizon(&sl, phi, horizon, true_delay);
                    let n = base.nrows();
                    assert_eq!(m.nrows(), n + 3);
                    assert_eq!(m.view((0, 0), (n, n)), base.view((0, 0), (n, n)));
                    // s_{k-1} and h u_ar,k-1 enter only through beta.
                    assert!(m
                        .column(n)
                        .iter()
                        .chain(m.column(n + 1).iter())
                        .all(|&x| x == 0.0));
                    // The estimate is held.
                    let mut e_row = vec![0.0; n + 3];
                    e_row[n + 2] = 1.0;
                    assert!(m.row(n + 2).iter().eq(e_row.iter()));
                    let what = format!("told {told} true {true_delay} N {horizon} b {b} phi {phi}");
                    same_spectrum_and(&m, &base, 2, &what);
                    // The radii as the solver finds them: to about 1e-9 where the
                    // largest eigenvalue is one of a near-double pair.
                    let r = matrix_spectral_radius(&m);
                    let rb = matrix_spectral_radius(&base).max(1.0);
                    assert!((r - rb).abs() <= 1e-7, "{what}: {r} vs {rb}");
                }
            }
        }
    }
}

/// The limit loop with beta = 0: `horizon_limit_matrix`'s spectrum with the
/// held estimate's 1 and the stored `s^_{k-1}`'s 0 (and `x_{k-1}`'s for d = 0).
#[test]
fn beta_zero_limit_is_the_horizon_limit_and_the_held_estimate() {
    for n in [1.0, 2.0, 3.0] {
        for b in [0.28, 1.3, 2.0] {
            for d in 0..=3usize {
                for d_true in 0..=3usize {
                    let m = horizon_estimate_limit_matrix(n, b, d, d_true, 0.0);
                    let base = horizon_limit_matrix(n, b, d, d_true);
                    let what = format!("N {n} b {b} d {d} d' {d_true}");
                    if d > 0 {
                        let k = base.nrows();
                        assert_eq!(m.view((0, 0), (k, k)), base.view((0, 0), (k, k)), "{what}");
                    }
                    same_spectrum_and(&m, &base, if d == 0 { 2 } else { 1 }, &what);
                }
            }
        }
    }
}

/// The limit's characteristic equation,
/// `N (l - 1)^2 + (b l^-d' + (l - 1) sum_{j=1..d} l^-j) ((1 + N beta)(l - 1) + beta) = 0`
/// (times `l^(dim - 2)`, a polynomial of the matrix's degree), holds at
/// every eigenvalue.
#[test]
fn the_estimate_limit_loops_characteristic_equation() {
    for n in [1.0, 2.0, 3.0, 6.0] {
        for b in [0.28, 1.0, 2.0] {
            for beta in [0.0, 0.05, 0.2, 1.0] {
                for d in 0..=3usize {
                    for d_true in 0..=3usize {
                        let m = horizon_estimate_limit_matrix(n, b, d, d_true, beta);
                        let dim = m.nrows();
                        // Times l^(d + d') the equation is a polynomial of degree d + d' + 2.
                        let extra = (dim - 2 - d - d_true) as i32;
                        for l in m.complex_eigenvalues().iter() {
                            let mut sum = Complex::new(0.0, 0.0);
                            for j in 1..=d {
                                sum += l.powi((d - j) as i32) * l.powi(d_true as i32);
                            }
                            let left = (l - 1.0) * (l - 1.0) * n * l.powi((d + d_true) as i32);
                            let mid = l.powi(d as i32) * b + (l - 1.0) * sum;
                            let right = (l - 1.0) * (1.0 + n * beta) + beta;
                            let p = (left + mid * right) * l.powi(extra);
                            let scale =
                                (1.0 + l.norm()).powi(dim as i32) * (n + b + 1.0) * (1.0 + n);
                            assert!(
                                p.norm() < 1e-9 * scale,
                                "N {n} b {b} beta {beta} d {d} d' {d_true}: p({l}) = {p}"
                            );
                        }
                    }
                }
            }
        }
    }
}

/// beta = 1, N = 1, no delay: the raw estimate of (I13), whose limit loop
/// `h u_k = s_k + (1 - b) h u_{k-1}` has `l^2 - 2 (1 - b) l + (1 - b) = 0`
/// and is the phi -> inf limit of `estimated_spectral_radius`; stable iff
/// 0 < b < 4/3.
#[test]
fn beta_one_without_delay_is_the_raw_estimates_limit() {
    // (b = 1 has all four eigenvalues at 0, found only to about eps^(1/4).)
    assert!(matrix_spectral_radius(&horizon_estimate_limit_matrix(1.0, 1.0, 0, 0, 1.0)) < 1e-3);
    for b in [0.28, 0.5, 1.3, 1.4, 2.0] {
        let m = horizon_estimate_limit_matrix(1.0, b, 0, 0, 1.0);
        // The roots of l^2 - 2 (1 - b) l + (1 - b).
        let (q, c) = (1.0 - b, 1.0 - b);
        let disc = Complex::new(q * q - c, 0.0).sqrt();
        let want = (Complex::new(q, 0.0) + disc)
            .norm()
            .max((Complex::new(q, 0.0) - disc).norm());
        let r = matrix_spectral_radius(&m);
        assert!((r - want).abs() < 1e-7, "b {b}: {r} vs {want}");
        let far = estimated_spectral_radius(10.0, 200.0, 1e6 * H, b);
        assert!((r - far).abs() < 1e-3, "b {b}: {r} vs phi = 1e6: {far}");
    }
    let r = |b: f64| matrix_spectral_radius(&horizon_estimate_limit_matrix(1.0, b, 0, 0, 1.0));
    assert!(r(4.0 / 3.0 - 1e-3) < 1.0 && r(4.0 / 3.0 + 1e-3) > 1.0);
}

// ------------------------------------------------ the numpy tool's table

/// The scalar `"key": value` lines of the tool's JSON (written by
/// `json.dumps(indent=1)`: one key per line), in order.
fn json_scalars(text: &str) -> Vec<(String, f64)> {
    text.lines()
        .filter_map(|l| {
            let (k, v) = l.trim().trim_end_matches(',').split_once("\": ")?;
            let k = k.trim_start_matches('"').to_string();
            v.parse::<f64>().ok().map(|v| (k, v))
        })
        .collect()
}

fn geomspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64))
        .collect()
}

fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

/// (c) `results/analysis/horizon_estimate_limit.json`, every row recomputed
/// with the crate's matrices on the tool's grids: the limit loop (told 2,
/// N in {1, 2, 3, 4, 6}, 15 plant gains from 0.25 to 2, true delays 0..3
/// and 0..2) and the surface loop (told 2 ms, fix 6, N = 3, plant gains
/// {0.25, 0.28, 0.5, 1, 1.5, 2}, true delays 0..3 ms, 25 values of phi from
/// 5 to 1e6), each radius to the JSON's 4 decimals and, where the worst
/// case is unique, at the same (b, true delay, phi).
#[test]
fn the_numpy_tools_table_is_the_crates() {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("results/analysis/horizon_estimate_limit.json"),
    )
    .unwrap();
    let kv = json_scalars(&text);
    let half = 0.5e-4 * (1.0 + 1e-9);
    // The limit rows: N, beta, worst over d' 0..3, worst over d' 0..2.
    let gains = linspace(0.25, 2.0, 15);
    let mut limit_rows = 0;
    for w in kv.windows(4) {
        if w[0].0 != "N" || w[2].0 != "worst_radius_true_delay_0_to_3" {
            continue;
        }
        let (n, beta) = (w[0].1, w[1].1);
        for (upto, printed) in [(3usize, w[2].1), (2, w[3].1)] {
            let mut worst: f64 = 0.0;
            for &b in &gains {
                for dt in 0..=upto {
                    worst = worst.max(matrix_spectral_radius(&horizon_estimate_limit_matrix(
                        n, b, 2, dt, beta,
                    )));
                }
            }
            assert!(
                (worst - printed).abs() <= half,
                "limit N {n} beta {beta} d' 0..{upto}: crate {worst}, JSON {printed}"
            );
        }
        limit_rows += 1;
    }
    assert_eq!(limit_rows, 30);
    // The surface rows: N, bandwidth, beta, worst_radius, b, true_delay, phi.
    let phis = geomspace(5.0, 1e6, 25);
    let box_b = [0.25, 0.28, 0.5, 1.0, 1.5, 2.0];
    let mut surface_rows = 0;
    for w in kv.windows(7) {
        if w[1].0 != "bandwidth" || w[3].0 != "worst_radius" {
            continue;
        }
        let (n, wb, printed) = (w[0].1, w[1].1, w[3].1);
        let beta = 1.0 - (-wb * H).exp();
        assert!((beta - w[2].1).abs() <= 0.5e-5, "beta {beta} vs {}", w[2].1);
        let mut radii = Vec::new();
        for &b in &box_b {
            let sl = surface(b, 2, true);
            for dt in 0..=3usize {
                for &phi in &phis {
                    let r = matrix_spectral_radius(&implicit_surface_loop_matrix_estimate(
                        &sl, phi, n, dt, beta,
                    ));
                    radii.push((r, b, dt, phi));
                }
            }
        }
        let worst = radii.iter().map(|x| x.0).fold(0.0, f64::max);
        assert!(
            (worst - printed).abs() <= half,
            "surface wb {wb}: crate {worst}, JSON {printed}"
        );
        // Where: the JSON's worst case is one of the crate's (the worst is
        // flat in phi near 1e6, and with wb = 0 the held estimate's 1 is
        // everywhere, so only the value there is compared).
        let (b, dt, phi) = (w[4].1, w[5].1 as usize, w[6].1);
        let there = matrix_spectral_radius(&implicit_surface_loop_matrix_estimate(
            &surface(b, 2, true),
            phi,
            n,
            dt,
            beta,
        ));
        assert!(
            (there - worst).abs() <= 1e-9,
            "surface wb {wb}: {there} at b {b} d' {dt} phi {phi}, worst {worst}"
        );
        surface_rows += 1;
    }
    assert_eq!(surface_rows, 5);
}
