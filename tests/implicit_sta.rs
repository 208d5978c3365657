//! The implicit discretisation of the adaptive super-twisting reaching law
//! (`control::implicit_sta`, `docs/implicit_sta.md`): the closed form
//! against the inclusion it solves, finite differences, the limit h -> 0,
//! exact convergence, the sampled loop's eigenvalues far above the explicit
//! limit phi* = 50, and the conditioned variant under a bound on |u|.

use nalgebra::DMatrix;
use proptest::prelude::*;

use prescribed::control::implicit_sta::{
    conditioned_step, disturbance_estimate, estimated_loop_matrix, estimated_spectral_radius,
    explicit_step, implicit_loop_matrix, implicit_step, solve_inclusion, ImplicitSta, ImplicitStep,
};
use prescribed::control::sampled_data::{
    critical_x_closed_form, matrix_spectral_radius, spectral_radius,
};
use prescribed::control::AdaptiveSuperTwisting;

/// Table I: a10, a20, a30, a40 = 10, 10, 30, 200.
fn table_i() -> AdaptiveSuperTwisting {
    AdaptiveSuperTwisting::new(10.0, 10.0, 30.0, 200.0, 30.0, 0.01).unwrap()
}

const H: f64 = 1e-3;

fn sig_half(y: f64) -> f64 {
    y.abs().sqrt() * y.signum() * if y == 0.0 { 0.0 } else { 1.0 }
}

/// The residual of `c y + p [y]^(1/2) + q sigma = b` and whether sigma is a
/// selection of Sgn(y).
fn inclusion_check(b: f64, c: f64, p: f64, q: f64) -> (f64, bool) {
    let (y, sigma) = solve_inclusion(b, c, p, q);
    let residual = c * y + p * sig_half(y) + q * sigma - b;
    let selection = if y > 0.0 {
        sigma == 1.0
    } else if y < 0.0 {
        sigma == -1.0
    } else {
        (-1.0..=1.0).contains(&sigma)
    };
    (residual, selection)
}

#[test]
fn inclusion_cases_by_hand() {
    // Inside the dead zone |b| <= q: y = 0, sigma = b / q.
    assert_eq!(solve_inclusion(0.5, 2.0, 1.0, 1.0), (0.0, 0.5));
    assert_eq!(solve_inclusion(-1.0, 2.0, 1.0, 1.0), (0.0, -1.0));
    // c r^2 + p r = |b| - q with c = 1, p = 1, |b| - q = 2: r = 1, y = +-1.
    assert_eq!(solve_inclusion(3.0, 1.0, 1.0, 1.0), (1.0, 1.0));
    assert_eq!(solve_inclusion(-3.0, 1.0, 1.0, 1.0), (-1.0, -1.0));
    // p = 0, q = 0: the linear equation c y = b.
    let (y, _) = solve_inclusion(6.0, 4.0, 0.0, 0.0);
    assert!((y - 1.5).abs() < 1e-15, "{y}");
    // q = 0, b = 0: y = 0 with sigma = 0.
    assert_eq!(solve_inclusion(0.0, 1.0, 1.0, 0.0), (0.0, 0.0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// The closed form satisfies the inclusion to 1e-12 (relative to |b|,
    /// at least 1) with a valid selection of Sgn.
    #[test]
    fn inclusion_solution_satisfies_the_inclusion(
        b in -1e3f64..1e3,
        c in 1.0f64..1e6,
        p in 0.0f64..1e3,
        q in 0.0f64..10.0,
    ) {
        let (res, sel) = inclusion_check(b, c, p, q);
        prop_assert!(res.abs() <= 1e-12 * b.abs().max(1.0), "residual {res}");
        prop_assert!(sel);
    }

    /// The solution is monotone in b (the inclusion's operator is
    /// maximal monotone, its inverse single-valued and non-decreasing).
    #[test]
    fn inclusion_solution_is_monotone(
        b in -10.0f64..10.0,
        db in 0.0f64..1.0,
        c in 1.0f64..100.0,
        p in 0.0f64..10.0,
        q in 0.0f64..2.0,
    ) {
        let (y0, _) = solve_inclusion(b, c, p, q);
        let (y1, _) = solve_inclusion(b + db, c, p, q);
        prop_assert!(y1 >= y0);
    }

    /// The implicit step is the implicit law (I3): y = s - h u,
    /// u = a1 [y]^(1/2) + a2 y + z_{k+1}, z_{k+1} = z + h (a3 sigma + a4 y),
    /// sigma in Sgn(y); for phi from 1 to 1e4 (far above phi* = 50).
    #[test]
    fn implicit_step_satisfies_the_implicit_law(
        s in -100.0f64..100.0,
        z in -1e4f64..1e4,
        log_phi in 0.0f64..4.0,
        h in 1e-4f64..1e-2,
    ) {
        let g = table_i().gains(10f64.powf(log_phi));
        let st = implicit_step(s, z, h, &g);
        let y = st.s_next;
        let scale = (s.abs() + h * z.abs()).max(1e-3);
        // The nominal ZOH map.
        prop_assert!((y - (s - h * st.u)).abs() <= 1e-12 * scale, "{} vs {}", y, s - h * st.u);
        // The law at the end of the period.
        let law = g[0] * sig_half(y) + g[1] * y + st.z_next;
        prop_assert!((st.u - law).abs() <= 1e-12 * st.u.abs().max(1.0));
        prop_assert!((st.z_next - z - h * (g[2] * st.sigma + g[3] * y)).abs() <= 1e-12 * z.abs().max(1.0));
        let sel = if y > 0.0 { st.sigma == 1.0 } else if y < 0.0 { st.sigma == -1.0 } else { st.sigma.abs() <= 1.0 };
        prop_assert!(sel);
    }

    /// Conditioned step: under saturation |u| = limit, z_{k+1} between z_k
    /// and u (no windup, I11), and the unsaturated law at the realisable
    /// y~ returns the applied u (I10).
    #[test]
    fn conditioned_step_properties(
        s in -100.0f64..100.0,
        z in -1e3f64..1e3,
        log_phi in 0.0f64..3.0,
        limit in 0.1f64..500.0,
    ) {
        let g = table_i().gains(10f64.powf(log_phi));
        let free = implicit_step(s, z, H, &g);
        let st = conditioned_step(s, z, H, &g, limit);
        if free.u.abs() <= limit {
            prop_assert_eq!(st, free);
        } else {
            prop_assert!(st.saturated);
            prop_assert_eq!(st.u.abs(), limit);
            prop_assert_eq!(st.u.signum(), free.u.signum());
            let (lo, hi) = if z <= st.u { (z, st.u) } else { (st.u, z) };
            prop_assert!(st.z_next >= lo - 1e-12 * hi.abs().max(1.0) && st.z_next <= hi + 1e-12 * hi.abs().max(1.0),
                "z {} -> {} with u {}", z, st.z_next, st.u);
            let law = g[0] * sig_half(st.s_driving) + g[1] * st.s_driving + st.z_next;
            prop_assert!((law - st.u).abs() <= 1e-9 * limit.max(z.abs()), "{} vs {}", law, st.u);
            prop_assert!((st.s_next - (s - H * st.u)).abs() <= 1e-12 * s.abs().max(1.0));
        }
    }
}

/// dy/db = 1 / (c + p / (2 sqrt|y|)) off the dead zone, by central
/// differences; 0 inside it.
#[test]
fn inclusion_derivative_matches_finite_differences() {
    let (c, p, q) = (1.3, 0.7, 0.2);
    for b in [-5.0, -1.0, -0.3, 0.25, 0.6, 2.0, 40.0] {
        let (y, _) = solve_inclusion(b, c, p, q);
        let analytic = 1.0 / (c + p / (2.0 * y.abs().sqrt()));
        let e = 1e-6;
        let fd =
            (solve_inclusion(b + e, c, p, q).0 - solve_inclusion(b - e, c, p, q).0) / (2.0 * e);
        assert!(
            (fd - analytic).abs() <= 1e-6 * analytic.max(1e-3),
            "b {b}: fd {fd} vs {analytic}"
        );
    }
    for b in [-0.15, 0.0, 0.19] {
        let e = 1e-6;
        let fd =
            (solve_inclusion(b + e, c, p, q).0 - solve_inclusion(b - e, c, p, q).0) / (2.0 * e);
        assert_eq!(fd, 0.0, "b {b}");
    }
}

/// `(s - y) / h` equals the law's form of u up to rounding (the two
/// expressions of I6).
#[test]
fn output_two_forms_agree() {
    let law = table_i();
    for phi in [1.0, 20.0, 500.0] {
        for (s, z) in [(3.0, 0.0), (-0.2, 5.0), (1e-6, -1e-3), (40.0, -900.0)] {
            let st = implicit_step(s, z, H, &law.gains(phi));
            let other = (s - st.s_next) / H;
            assert!(
                (st.u - other).abs() <= 1e-9 * st.u.abs().max(1.0),
                "phi {phi} s {s} z {z}: {} vs {other}",
                st.u
            );
        }
    }
}

/// Consistency with the explicit form: the outputs differ by O(h) (the
/// difference halves with h) and the integrals' increments by O(h^2).
#[test]
fn implicit_tends_to_explicit_as_h_to_0() {
    let g = table_i().gains(2.0);
    for (s, z) in [(0.8, 0.0), (-2.0, 3.0), (0.05, -1.0)] {
        let mut prev: Option<(f64, f64)> = None;
        for k in 0..6 {
            let h = 1e-4 / 2f64.powi(k);
            let i = implicit_step(s, z, h, &g);
            let e = explicit_step(s, z, h, &g);
            let du = (i.u - e.u).abs();
            let dz = (i.z_next - e.z_next).abs();
            assert!(du <= 50.0 * h * e.u.abs().max(1.0), "s {s} h {h}: du {du}");
            if let Some((du0, dz0)) = prev {
                let ru = du0 / du;
                let rz = dz0 / dz;
                assert!((1.8..2.2).contains(&ru), "s {s} h {h}: u ratio {ru}");
                assert!((3.6..4.4).contains(&rz), "s {s} h {h}: z ratio {rz}");
            }
            prev = Some((du, dz));
        }
    }
}

/// The nominal sampled loop s_{k+1} = s_k - h u_k (d = 0) under the
/// implicit or the explicit step, with the full law (sqrt and sign terms).
/// `exact`: the map's value `s_next` (the nominal map in exact arithmetic)
/// instead of `s - h u` in floating point.
fn run_map(
    step: fn(f64, f64, f64, &[f64; 4]) -> ImplicitStep,
    g: &[f64; 4],
    s0: f64,
    steps: usize,
    exact: bool,
) -> Vec<(f64, f64)> {
    let (mut s, mut z) = (s0, 0.0);
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        let st = step(s, z, H, g);
        s = if exact { st.s_next } else { s - H * st.u };
        z = st.z_next;
        out.push((s, z));
        if !(s.is_finite() && z.is_finite()) || s.abs() > 1e12 {
            break;
        }
    }
    out
}

fn run(
    step: fn(f64, f64, f64, &[f64; 4]) -> ImplicitStep,
    g: &[f64; 4],
    s0: f64,
    steps: usize,
) -> Vec<(f64, f64)> {
    run_map(step, g, s0, steps, false)
}

/// I12: if |s_k - h z_k| <= h^2 a3 and |s_k| <= h^2 a3, the implicit loop
/// is at (s, z) = (0, 0) exactly two steps later and stays there; from a
/// large s it gets there in finitely many steps. The explicit loop never
/// reaches s = 0 (it chatters at O(h^2 a3)).
#[test]
fn unperturbed_loop_reaches_zero_exactly() {
    let law = table_i();
    for phi in [1.0, 10.0, 100.0, 1e4] {
        let g = law.gains(phi);
        let q = H * H * g[2];
        // The predicted case.
        let (s, z) = (0.9 * q, 0.3 * q / H);
        assert!((s - H * z).abs() <= q && s.abs() <= q);
        let a = implicit_step(s, z, H, &g);
        assert_eq!(a.s_next, 0.0);
        assert!((a.z_next - s / H).abs() <= 1e-12 * (s / H).abs());
        let b = implicit_step(a.s_next, a.z_next, H, &g);
        assert_eq!((b.s_next, b.z_next), (0.0, 0.0), "phi {phi}");
        // From s = 1, on the nominal map in exact arithmetic (s_{k+1} = y).
        let traj = run_map(implicit_step, &g, 1.0, 20_000, true);
        let first = traj
            .iter()
            .position(|&(s, z)| s == 0.0 && z == 0.0)
            .unwrap_or_else(|| panic!("phi {phi}: never exactly 0, last {:?}", traj.last()));
        assert!(
            traj[first..].iter().all(|&(s, z)| s == 0.0 && z == 0.0),
            "phi {phi}: left 0"
        );
        assert!(first < 5_000, "phi {phi}: {first} steps");
    }
    // Explicit, below phi* (stable): no step lands on s = 0.
    let g = law.gains(10.0);
    let traj = run(explicit_step, &g, 1.0, 20_000);
    assert_eq!(traj.len(), 20_000);
    assert!(traj.iter().all(|&(s, _)| s != 0.0));
    let tail = traj[15_000..].iter().map(|p| p.0.abs()).fold(0.0, f64::max);
    assert!(tail > 1e-3 * H * H * g[2], "explicit tail {tail}");
}

/// The continuous linear loop's matrix in (s, z): s' = -a2 s - z, z' = a4 s.
fn continuous(a2: f64, a4: f64) -> DMatrix<f64> {
    DMatrix::from_row_slice(2, 2, &[-a2, -1.0, a4, 0.0])
}

/// I8: on the model without delay the implicit linear loop is the backward
/// Euler step of the continuous loop: its eigenvalues are 1 / (1 - h mu).
/// And the matrix is what implicit_step does with a1 = a3 = 0.
#[test]
fn linear_loop_is_backward_euler() {
    for phi in [1.0, 50.0, 1e3, 1e5] {
        let (a2, a4) = (10.0 * phi, 200.0 * phi * phi);
        let m = implicit_loop_matrix(10.0, 200.0, phi * H, 1.0, 0, false);
        let mu = continuous(a2, a4).complex_eigenvalues();
        let mut want: Vec<_> = mu
            .iter()
            .map(|&l| nalgebra::Complex::new(1.0, 0.0) / (nalgebra::Complex::new(1.0, 0.0) - l * H))
            .collect();
        let mut got: Vec<_> = m.complex_eigenvalues().iter().copied().collect();
        let key = |c: &nalgebra::Complex<f64>| (c.re, c.im);
        want.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        got.sort_by(|a, b| key(a).partial_cmp(&key(b)).unwrap());
        for (w, g) in want.iter().zip(&got) {
            assert!((w - g).norm() <= 1e-9, "phi {phi}: {w} vs {g}");
        }
        // The step function on the linear law, in (s, zt = h z).
        let g = [0.0, a2, 0.0, a4];
        for (s, zt) in [(1.0, 0.0), (0.0, 1.0), (0.3, -0.7)] {
            let st = implicit_step(s, zt / H, H, &g);
            let s1 = s - H * st.u;
            let zt1 = H * st.z_next;
            let e0 = m[(0, 0)] * s + m[(0, 1)] * zt;
            let e1 = m[(1, 0)] * s + m[(1, 1)] * zt;
            assert!(
                (s1 - e0).abs() <= 1e-12 && (zt1 - e1).abs() <= 1e-12,
                "phi {phi}"
            );
        }
    }
}

/// The sampled loop far above phi* = 50 (1 ms, Table I): the explicit
/// form's spectral radius exceeds 1, the implicit form's stays below 1
/// (also as phi -> infinity), on the model and on plants of gain b in
/// (0, 2); b > 2 (a plant less than half as heavy as the model) loses it at
/// large phi.
#[test]
fn eigenvalues_far_above_the_explicit_limit() {
    let phi_star = critical_x_closed_form(10.0, 200.0) / H;
    assert!((phi_star - 50.0).abs() < 1e-9);
    for phi in [1.0, 10.0, 49.0, 51.0, 100.0, 1e3, 1e4, 1e6] {
        let x = phi * H;
        let ex = spectral_radius(10.0, 200.0, x, 0);
        assert_eq!(ex < 1.0, phi < phi_star, "explicit at phi {phi}: {ex}");
        for b in [0.2, 0.28, 0.5, 1.0, 1.5, 1.9] {
            let im = matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, x, b, 0, false));
            assert!(im < 1.0, "implicit, phi {phi}, b {b}: {im}");
        }
    }
    // The limit phi -> infinity is the dead-beat s_{k+1} = (1 - b) s_k.
    let r = matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, 1e6 * H, 0.5, 0, false));
    assert!((r - 0.5).abs() < 1e-3, "{r}");
    for phi in [1e3, 1e4, 1e6] {
        assert!(
            matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 2.5, 0, false))
                > 1.0
        );
    }
}

/// A measurement delay the controller does not predict brings a limit
/// back: on the model (b = 1) with 2 or 3 periods of delay the implicit
/// loop is unstable at large phi, and with 1 period it is only marginal.
/// With the ideal nominal predictor it is stable for every phi again on
/// plants of gain b in (0, 1.8] (d <= 3), and as phi -> infinity its
/// spectral radius tends to |1 - b|^(1/(d+1)).
#[test]
fn delay_needs_the_prediction() {
    for d in [2, 3] {
        for phi in [100.0, 1e3, 1e4] {
            let r =
                matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 1.0, d, false));
            assert!(r > 1.0, "d {d} phi {phi}: {r}");
        }
    }
    // The stated edges (docs/implicit_sta.md): stable 1 % below, not 1 % above.
    for (b, d, edge) in [
        (1.0, 2, 31.1),
        (1.0, 3, 17.8),
        (0.5, 3, 38.3),
        (1.5, 1, 52.9),
        (1.5, 2, 22.2),
        (1.5, 3, 14.1),
    ] {
        let below = matrix_spectral_radius(&implicit_loop_matrix(
            10.0,
            200.0,
            0.99 * edge * H,
            b,
            d,
            false,
        ));
        let above = matrix_spectral_radius(&implicit_loop_matrix(
            10.0,
            200.0,
            1.01 * edge * H,
            b,
            d,
            false,
        ));
        assert!(below < 1.0 && above > 1.0, "b {b} d {d}: {below} {above}");
    }
    // b = 0.5 without prediction: stable at every phi up to 2 periods.
    for d in 0..=2 {
        for phi in [1.0, 10.0, 50.0, 100.0, 1e3, 1e4, 1e6] {
            let r =
                matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 0.5, d, false));
            assert!(r < 1.0, "b 0.5 d {d} phi {phi}: {r}");
        }
    }
    let r = matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, 1e4 * H, 1.0, 1, false));
    assert!((r - 1.0).abs() < 1e-3, "{r}");
    // A lighter-than-model gain below 1 with one period: stable (|l|^2 -> b).
    let r = matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, 1e6 * H, 0.5, 1, false));
    assert!((r - 0.5f64.sqrt()).abs() < 1e-3, "{r}");
    // Not for every b < 2 at every phi: b = 1.9 with 3 periods loses it
    // near phi = 50 (the limit phi -> infinity alone is stable for b < 2).
    assert!(
        matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, 50.0 * H, 1.9, 3, true)) > 1.0
    );
    for d in 1..=3 {
        for b in [0.2, 0.28, 0.5, 1.0, 1.5, 1.8] {
            for phi in [1.0, 10.0, 50.0, 100.0, 1e3, 1e4, 1e6] {
                let r =
                    matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, b, d, true));
                assert!(r < 1.0, "predicted d {d} b {b} phi {phi}: {r}");
            }
            if b != 1.0 {
                let r =
                    matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, 1e6 * H, b, d, true));
                let want = (1.0f64 - b).abs().powf(1.0 / (d as f64 + 1.0));
                assert!((r - want).abs() < 1e-2, "d {d} b {b}: {r} vs {want}");
            }
        }
        // On the model the prediction is exact: the delay-free radius.
        for phi in [1.0, 10.0, 50.0, 100.0] {
            let r0 =
                matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 1.0, 0, false));
            let r =
                matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 1.0, d, true));
            assert!((r - r0).abs() < 1e-6, "d {d} phi {phi}: {r} vs {r0}");
        }
    }
}

/// The predicted, delayed matrix is the loop iterated with implicit_step
/// (a1 = a3 = 0) on a plant of gain b.
#[test]
fn delayed_matrix_matches_the_iterated_step() {
    let (phi, b, d) = (300.0, 0.6, 2usize);
    let g = [0.0, 10.0 * phi, 0.0, 200.0 * phi * phi];
    let m = implicit_loop_matrix(10.0, 200.0, phi * H, b, d, true);
    // Histories: s_k..s_{k-d}, z, h u_{k-1}..h u_{k-d}.
    let mut s = [1.0, 0.4, -0.2];
    let mut z = 3.0;
    let mut hu = [0.1, -0.05];
    let mut x = DMatrix::from_column_slice(2 * d + 2, 1, &[1.0, 0.4, -0.2, H * 3.0, 0.1, -0.05]);
    for step in 0..50 {
        let s_hat = s[d] - hu.iter().sum::<f64>();
        let st = implicit_step(s_hat, z, H, &g);
        let s_new = s[0] - b * H * st.u;
        s.rotate_right(1);
        s[0] = s_new;
        z = st.z_next;
        hu.rotate_right(1);
        hu[0] = H * st.u;
        x = &m * x;
        let want = [s[0], s[1], s[2], H * z, hu[0], hu[1]];
        for (k, w) in want.iter().enumerate() {
            assert!(
                (x[k] - w).abs() <= 1e-9 * (1.0 + w.abs()),
                "step {step} k {k}: {} vs {w}",
                x[k]
            );
        }
    }
}

/// The same, iterated with the full nonlinear law: the explicit form with
/// phi above phi* diverges, the implicit form with the same gains converges
/// (and the explicit form below phi* stays bounded, so the divergence is the
/// limit's, not the simulation's).
#[test]
fn nonlinear_loop_explicit_diverges_implicit_converges() {
    let law = table_i();
    for phi in [60.0, 100.0, 500.0, 5e3] {
        let g = law.gains(phi);
        let ex = run(explicit_step, &g, 1.0, 20_000);
        let last = ex.last().unwrap().0;
        assert!(
            !last.is_finite() || last.abs() > 1e6,
            "explicit phi {phi}: last s {last}"
        );
        let im = run(implicit_step, &g, 1.0, 20_000);
        assert_eq!(im.len(), 20_000);
        let tail = im[10_000..].iter().map(|p| p.0.abs()).fold(0.0, f64::max);
        assert!(tail < 1e-12, "implicit phi {phi}: tail {tail}");
    }
    for phi in [10.0, 40.0] {
        let ex = run(explicit_step, &law.gains(phi), 1.0, 20_000);
        assert_eq!(ex.len(), 20_000);
        let tail = ex[10_000..].iter().map(|p| p.0.abs()).fold(0.0, f64::max);
        assert!(tail < 1e-2, "explicit phi {phi}: tail {tail}");
    }
}

/// The price: with a disturbance the controller's prediction does not
/// know of, s' = -u + w, the implicit form settles at an offset of order
/// h w. A constant w gives the equilibrium s* = h w, z* = w exactly; a sine
/// (exactly integrated over each held period) gives a steady |s| of about
/// h max|w| that halves with h (first order), where the explicit form with
/// the same gains (phi = 20 < phi*) is second order and smaller.
#[test]
fn disturbance_offset_is_first_order() {
    let g = table_i().gains(20.0);
    for w in [3.0, -0.7] {
        let (mut s, mut z) = (0.5, 0.0);
        for _ in 0..20_000 {
            let st = implicit_step(s, z, H, &g);
            s = s - H * st.u + H * w;
            z = st.z_next;
        }
        assert!((s - H * w).abs() <= 1e-12, "w {w}: s {s}");
        assert!((z - w).abs() <= 1e-9, "w {w}: z {z}");
    }
    let (amp, om) = (5.0f64, 7.0f64);
    let worst = |step: fn(f64, f64, f64, &[f64; 4]) -> ImplicitStep, h: f64| {
        let (mut s, mut z, mut t) = (0.5f64, 0.0f64, 0.0f64);
        let mut worst: f64 = 0.0;
        let n = (4.0 / h) as usize;
        for k in 0..n {
            let st = step(s, z, h, &g);
            let w_int = amp * ((om * t).cos() - (om * (t + h)).cos()) / om;
            s = s - h * st.u + w_int;
            z = st.z_next;
            t += h;
            if k > n / 2 {
                worst = worst.max(s.abs());
            }
        }
        worst
    };
    let (i1, i2) = (worst(implicit_step, 1e-3), worst(implicit_step, 5e-4));
    assert!(
        (i1 - amp * 1e-3).abs() <= 0.05 * amp * 1e-3,
        "implicit {i1}"
    );
    assert!(
        (1.9..2.1).contains(&(i1 / i2)),
        "implicit ratio {}",
        i1 / i2
    );
    let (e1, e2) = (worst(explicit_step, 1e-3), worst(explicit_step, 5e-4));
    assert!(
        (3.5..4.5).contains(&(e1 / e2)),
        "explicit ratio {}",
        e1 / e2
    );
    assert!(e1 < 0.5 * i1, "explicit {e1} vs implicit {i1}");
}

/// Under a bound on |u| from a large s: the naive clamp (explicit or
/// implicit law, output clamped, integral left running) winds the integral
/// up far beyond the limit; the conditioned step keeps it within the limit
/// and reaches s = 0 without the windup's overshoot.
#[test]
fn conditioned_step_prevents_windup() {
    let g = table_i().gains(5.0);
    let limit = 20.0;
    let s0 = 5.0;
    // Naive: implicit law, output clamped, integral as computed.
    let (mut s, mut z) = (s0, 0.0);
    let mut z_max: f64 = 0.0;
    let mut undershoot: f64 = 0.0;
    for _ in 0..5_000 {
        let st = implicit_step(s, z, H, &g);
        let u = st.u.clamp(-limit, limit);
        s -= H * u;
        z = st.z_next;
        z_max = z_max.max(z.abs());
        undershoot = undershoot.min(s);
    }
    assert!(z_max > 5.0 * limit, "naive z_max {z_max}");
    assert!(undershoot < -0.5, "naive undershoot {undershoot}");
    // Conditioned.
    let mut state = ImplicitSta::default();
    let mut s = s0;
    let mut z_max: f64 = 0.0;
    let mut undershoot: f64 = 0.0;
    for _ in 0..5_000 {
        let st = state.step(s, H, &g, Some(limit)).unwrap();
        assert!(st.u.abs() <= limit);
        s -= H * st.u;
        z_max = z_max.max(state.z.abs());
        undershoot = undershoot.min(s);
    }
    assert!(z_max <= limit, "conditioned z_max {z_max}");
    assert!(undershoot > -0.25, "conditioned undershoot {undershoot}");
    assert!(
        s.abs() < 1e-12 && state.z.abs() < 1e-9,
        "end s {s} z {}",
        state.z
    );
}

/// At the limit the conditioned step is continuous: just below and just
/// above |u_free| it returns nearly the same z_{k+1}.
#[test]
fn conditioned_step_is_continuous_at_the_limit() {
    let g = table_i().gains(3.0);
    for (s, z) in [(0.7, 1.0), (-2.0, -4.0), (0.01, 30.0)] {
        let free = implicit_step(s, z, H, &g);
        let lim = free.u.abs();
        let a = conditioned_step(s, z, H, &g, lim * (1.0 + 1e-9));
        let b = conditioned_step(s, z, H, &g, lim * (1.0 - 1e-9));
        assert!(!a.saturated && b.saturated);
        assert!(
            (a.z_next - b.z_next).abs() <= 1e-6 * (1.0 + z.abs()),
            "{a:?} {b:?}"
        );
        assert!(
            (a.s_driving - b.s_driving).abs() <= 1e-6 * (1.0 + s.abs()),
            "{a:?} {b:?}"
        );
    }
}

/// The state struct: refuses bad inputs and leaves z unchanged; otherwise
/// it advances z as implicit_step does.
#[test]
fn state_step_validates_and_advances() {
    let g = table_i().gains(2.0);
    let mut st = ImplicitSta::new(0.5);
    assert!(st.step(f64::NAN, H, &g, None).is_err());
    assert!(st.step(1.0, 0.0, &g, None).is_err());
    assert!(st.step(1.0, H, &[1.0, 0.0, 1.0, 1.0], None).is_err());
    assert!(st.step(1.0, H, &[1.0, 1.0, -1.0, 1.0], None).is_err());
    assert!(st.step(1.0, H, &g, Some(0.0)).is_err());
    assert_eq!(st.z, 0.5);
    let want = implicit_step(1.0, 0.5, H, &g);
    assert_eq!(st.step(1.0, H, &g, None).unwrap(), want);
    assert_eq!(st.z, want.z_next);
}

/// I13: with the previous period's disturbance estimate in the prediction,
/// a constant disturbance is rejected exactly (s -> 0, z -> w), and a sine
/// leaves a steady |s| within L h^2 (L = max |w'|) that quarters when h
/// halves: second order, as the explicit form, where the plain implicit
/// form is first order.
#[test]
fn estimate_makes_the_offset_second_order() {
    let g = table_i().gains(20.0);
    for w in [3.0, -0.7] {
        let mut st = ImplicitSta::with_estimate(0.0);
        let mut s = 0.5;
        for _ in 0..20_000 {
            let out = st.step(s, H, &g, None).unwrap();
            s = s - H * out.u + H * w;
        }
        assert!(s.abs() <= 1e-12, "w {w}: s {s}");
        assert!((st.z - w).abs() <= 1e-9, "w {w}: z {}", st.z);
    }
    let (amp, om) = (5.0f64, 7.0f64);
    let worst = |h: f64| {
        let mut st = ImplicitSta::with_estimate(0.0);
        let (mut s, mut t) = (0.5f64, 0.0f64);
        let mut worst: f64 = 0.0;
        let n = (4.0 / h) as usize;
        for k in 0..n {
            let out = st.step(s, h, &g, None).unwrap();
            let w_int = amp * ((om * t).cos() - (om * (t + h)).cos()) / om;
            s = s - h * out.u + w_int;
            t += h;
            if k > n / 2 {
                worst = worst.max(s.abs());
            }
        }
        worst
    };
    let (e1, e2) = (worst(1e-3), worst(5e-4));
    let l = amp * om;
    assert!(e1 <= l * 1e-6, "h = 1 ms: {e1} > L h^2 = {}", l * 1e-6);
    assert!((3.5..4.5).contains(&(e1 / e2)), "ratio {}", e1 / e2);
    // The estimate itself is the mean of w over the previous period.
    let (s0, u0, h0, w) = (0.3, 2.0, 1e-3, 1.7);
    let s1 = s0 - h0 * u0 + h0 * w;
    let w_hat = disturbance_estimate(s1, s0, u0, h0);
    assert!((w_hat - w).abs() <= 1e-9, "{w_hat}");
}

/// The estimated loop's eigenvalues: on the model it is the plain loop
/// (the estimate is 0); stable for every phi when 0 < b < 4/3, unstable at
/// large phi above (b = 1.5): the price of the estimate on a plant lighter
/// than the model. And the matrix is the iterated step.
#[test]
fn estimated_loop_eigenvalues() {
    for phi in [1.0, 10.0, 50.0, 100.0] {
        let r0 = matrix_spectral_radius(&implicit_loop_matrix(10.0, 200.0, phi * H, 1.0, 0, false));
        let r = estimated_spectral_radius(10.0, 200.0, phi * H, 1.0);
        assert!((r - r0).abs() < 1e-6, "phi {phi}: {r} vs {r0}");
    }
    for b in [0.2, 0.28, 0.5, 1.0, 1.2, 1.3] {
        for phi in [1.0, 10.0, 50.0, 100.0, 1e3, 1e4, 1e6] {
            let r = estimated_spectral_radius(10.0, 200.0, phi * H, b);
            assert!(r < 1.0, "b {b} phi {phi}: {r}");
        }
    }
    for phi in [1e3, 1e4, 1e6] {
        assert!(estimated_spectral_radius(10.0, 200.0, phi * H, 1.5) > 1.0);
    }
    // The matrix against the state struct on a plant of gain b.
    let (phi, b) = (300.0, 0.6);
    let g = [0.0, 10.0 * phi, 0.0, 200.0 * phi * phi];
    let m = estimated_loop_matrix(10.0, 200.0, phi * H, b);
    let mut st = ImplicitSta::with_estimate(0.0);
    let mut s = 1.0;
    // First call: no estimate yet; start the matrix from the state after it.
    let out = st.step(s, H, &g, None).unwrap();
    let s_prev = s;
    s -= b * H * out.u;
    let mut x = DMatrix::from_column_slice(4, 1, &[s, H * st.z, s_prev, H * out.u]);
    for k in 0..50 {
        let s_before = s;
        let out = st.step(s, H, &g, None).unwrap();
        s -= b * H * out.u;
        x = &m * x;
        let want = [s, H * st.z, s_before, H * out.u];
        for (i, w) in want.iter().enumerate() {
            assert!(
                (x[i] - w).abs() <= 1e-9 * (1.0 + w.abs()),
                "step {k} i {i}: {} vs {w}",
                x[i]
            );
        }
    }
}

/// I14: the surface loop of `control/surface_loop.rs` (Kp = 20, Table I,
/// 1 ms, no delay) with the implicit law. The explicit law (SurfaceLoop)
/// loses it above phi ~ 50 on every plant gain; the implicit one keeps
/// it from the continuous loop's floor (Routh's b > b*(phi)) up to
/// phi = 1e4 for b in [0.1, 1.5]. Below the floor (b = 0.28 at phi = 1,
/// b* = 0.33) it is unstable as the continuous loop is: the floor of fix 1c
/// is still needed. b = 2 loses it at large phi.
#[test]
fn surface_loop_with_the_implicit_law() {
    use prescribed::control::implicit_sta::implicit_surface_loop_matrix;
    use prescribed::control::surface_loop::{continuous_gain_limit, SurfaceLoop};
    let kp = 20.0;
    let explicit = |b: f64, phi: f64| {
        SurfaceLoop {
            kp,
            alpha20: 10.0,
            alpha40: 200.0,
            h: H,
            plant_gain: b,
            delay: 0,
            predicted: false,
            bandwidth: 0.0,
        }
        .spectral_radius(phi)
    };
    let implicit = |b: f64, phi: f64| {
        matrix_spectral_radius(&implicit_surface_loop_matrix(kp, 10.0, 200.0, H, b, phi))
    };
    for b in [0.1, 0.2, 0.28, 0.35, 0.5, 1.0, 1.5] {
        for phi in [10.0, 50.0, 100.0, 1e3, 1e4] {
            let r = implicit(b, phi);
            assert!(r < 1.0, "implicit b {b} phi {phi}: {r}");
            if phi >= 100.0 {
                assert!(explicit(b, phi) > 1.0, "explicit b {b} phi {phi}");
            }
        }
        // From b = 0.2 up the slowest mode at large phi is the surface's own,
        // exp(-Kp h) (at b = 0.1 the modes mix and the radius is 0.9745).
        if b >= 0.2 {
            let r = implicit(b, 1e4);
            assert!((r - (-kp * H).exp()).abs() < 2e-3, "b {b}: {r}");
        }
    }
    assert!(continuous_gain_limit(kp, 10.0, 200.0, 1.0) > 0.28);
    assert!(implicit(0.28, 1.0) > 1.0);
    assert!(implicit(0.28, 5.0) < 1.0);
    assert!(implicit(2.0, 1e3) > 1.0);
}

/// The implicit surface matrix is the loop iterated with implicit_step
/// (a1 = a3 = 0) and the semi-implicit Euler plant.
#[test]
fn surface_matrix_matches_the_iterated_step() {
    use prescribed::control::implicit_sta::implicit_surface_loop_matrix;
    let (kp, phi, b) = (20.0, 200.0, 0.4);
    let g = [0.0, 10.0 * phi, 0.0, 200.0 * phi * phi];
    let m = implicit_surface_loop_matrix(kp, 10.0, 200.0, H, b, phi);
    let (mut p, mut v, mut z) = (0.3, -1.0, 2.0);
    let mut x = DMatrix::from_column_slice(3, 1, &[p, v, H * z]);
    for k in 0..100 {
        let st = implicit_step(kp * p + v, z, H, &g);
        let u = -kp * v - st.u;
        v += H * b * u;
        p += H * v;
        z = st.z_next;
        x = &m * x;
        for (i, w) in [p, v, H * z].iter().enumerate() {
            assert!(
                (x[i] - w).abs() <= 1e-9 * (1.0 + w.abs()),
                "step {k} i {i}: {} vs {w}",
                x[i]
            );
        }
    }
}

/// The table of docs/implicit_sta.md (I14), to its printed digits.
#[test]
fn surface_table_of_the_docs() {
    use prescribed::control::implicit_sta::implicit_surface_loop_matrix;
    use prescribed::control::surface_loop::SurfaceLoop;
    let explicit = |b: f64, phi: f64| {
        SurfaceLoop {
            kp: 20.0,
            alpha20: 10.0,
            alpha40: 200.0,
            h: H,
            plant_gain: b,
            delay: 0,
            predicted: false,
            bandwidth: 0.0,
        }
        .spectral_radius(phi)
    };
    let phis = [1.0, 5.0, 10.0, 50.0, 100.0];
    let rows: [(f64, bool, [f64; 5]); 5] = [
        (0.28, false, [1.0005, 0.9993, 0.9953, 1.0071, 1.1401]),
        (0.28, true, [1.0004, 0.9968, 0.9852, 0.9794, 0.9793]),
        (1.0, false, [0.9950, 0.9804, 0.9804, 0.9998, 1.4211]),
        (1.0, true, [0.9948, 0.9804, 0.9804, 0.9804, 0.9804]),
        (2.0, true, [0.9932, 0.9796, 0.9804, 0.9806, 0.9806]),
    ];
    for (b, imp, want) in rows {
        for (phi, w) in phis.iter().zip(want) {
            let r = if imp {
                matrix_spectral_radius(&implicit_surface_loop_matrix(20.0, 10.0, 200.0, H, b, *phi))
            } else {
                explicit(b, *phi)
            };
            assert!(
                (r - w).abs() <= 6e-5,
                "b {b} implicit {imp} phi {phi}: {r} vs {w}"
            );
        }
    }
    let r = matrix_spectral_radius(&implicit_surface_loop_matrix(
        20.0, 10.0, 200.0, H, 2.0, 1e3,
    ));
    assert!((r - 1.0425).abs() <= 6e-5, "{r}");
}

/// The delayed surface loop with the implicit law: with d = 0 it has the
/// spectrum of the 3-state matrix; with the delay and fix 6's predictor
/// (bandwidth 10/s), the stable range of phi (printed for the docs and
/// checked where the docs state it).
#[test]
fn delayed_surface_loop_with_the_implicit_law() {
    use prescribed::control::implicit_sta::{
        implicit_surface_loop_matrix, implicit_surface_spectral_radius_delayed,
    };
    use prescribed::control::surface_loop::SurfaceLoop;
    let sl = |b: f64, d: usize, predicted: bool| SurfaceLoop {
        kp: 20.0,
        alpha20: 10.0,
        alpha40: 200.0,
        h: H,
        plant_gain: b,
        delay: d,
        predicted,
        bandwidth: 10.0,
    };
    for b in [0.28, 1.0, 2.0] {
        for phi in [1.0, 10.0, 100.0, 1e3] {
            let r0 =
                matrix_spectral_radius(&implicit_surface_loop_matrix(20.0, 10.0, 200.0, H, b, phi));
            let r = implicit_surface_spectral_radius_delayed(&sl(b, 0, false), phi);
            assert!((r - r0).abs() < 1e-9, "b {b} phi {phi}: {r} vs {r0}");
        }
    }
    let imp = |b: f64, d: usize, pr: bool, phi: f64| {
        implicit_surface_spectral_radius_delayed(&sl(b, d, pr), phi)
    };
    for b in [0.28, 1.0] {
        for d in [1, 2] {
            for phi in [5.0, 10.0, 20.0, 50.0, 100.0, 1e3, 1e4] {
                // Fix 6's predictor: stable for every phi from 5 up.
                let r = imp(b, d, true, phi);
                assert!(r < 1.0, "predicted b {b} d {d} phi {phi}: {r}");
                if phi >= 20.0 {
                    // The slowest mode is the predictor's low-pass, exp(-wb h).
                    assert!(
                        (r - (-10.0 * H).exp()).abs() < 1e-3,
                        "b {b} d {d} phi {phi}: {r}"
                    );
                }
                // The explicit law with the same predictor leaves at phi ~ 50.
                if phi >= 100.0 {
                    assert!(
                        sl(b, d, true).spectral_radius(phi) > 1.0,
                        "b {b} d {d} phi {phi}"
                    );
                }
                // The heavy plant without prediction: stable too.
                if b < 1.0 {
                    let r = imp(b, d, false, phi);
                    assert!(r < 1.0, "unpredicted b {b} d {d} phi {phi}: {r}");
                }
            }
        }
    }
    // On the model without prediction the limit comes back.
    assert!(imp(1.0, 1, false, 100.0) < 1.0);
    assert!(imp(1.0, 1, false, 1e3) > 1.0);
    assert!(imp(1.0, 2, false, 20.0) < 1.0);
    assert!(imp(1.0, 2, false, 50.0) > 1.0);
}
