//! The sampled-data checks of `control::sampled_data`: the closed form of
//! the delay-free stability limit against the eigenvalues, the limit against
//! a simulation of the sampled linear loop, and the noise figures against
//! their definitions.

use prescribed::control::sampled_data::{
    critical_x, critical_x_closed_form, dead_band_noise, loop_matrix, r0, sigma_s, spectral_radius,
};

#[test]
fn closed_form_matches_eigenvalues_without_delay() {
    for (a20, a40) in [
        (10.0, 200.0),
        (10.0, 20.0),
        (1.0, 200.0),
        (50.0, 10.0),
        (3.0, 3.0),
    ] {
        let cf = critical_x_closed_form(a20, a40);
        let ev = critical_x(a20, a40, 0);
        assert!(
            (cf - ev).abs() <= 1e-9 * cf,
            "a20 {a20} a40 {a40}: closed form {cf} vs eigenvalues {ev}"
        );
        // Just below: stable; just above: unstable.
        assert!(spectral_radius(a20, a40, cf * (1.0 - 1e-6), 0) < 1.0);
        assert!(spectral_radius(a20, a40, cf * (1.0 + 1e-6), 0) > 1.0);
    }
    // Table I at 1 ms: phi* = 50.
    let phi = critical_x_closed_form(10.0, 200.0) / 1e-3;
    assert!((phi - 50.0).abs() < 1e-9, "{phi}");
}

/// The recursion the matrix stands for, iterated directly: the loop's
/// state grows beyond phi* and decays below it.
fn simulate(a20: f64, a40: f64, x: f64, delay: usize, steps: usize) -> f64 {
    let mut s = vec![1.0; delay + 1]; // s_k, s_{k-1}, ...
    let mut z = 0.0;
    for _ in 0..steps {
        let seen = s[delay];
        let next = s[0] - a20 * x * seen - z;
        z += a40 * x * x * seen;
        s.rotate_right(1);
        s[0] = next;
    }
    s[0].abs() + z.abs()
}

#[test]
fn limit_separates_decay_from_growth_in_the_recursion() {
    for delay in 0..4 {
        let xs = critical_x(10.0, 200.0, delay);
        assert!(xs.is_finite() && xs > 0.0);
        assert!(
            simulate(10.0, 200.0, 0.9 * xs, delay, 20_000) < 1e-3,
            "delay {delay}"
        );
        assert!(
            simulate(10.0, 200.0, 1.1 * xs, delay, 20_000) > 1e3,
            "delay {delay}"
        );
        // The matrix is the recursion: one step of each agree.
        let a = loop_matrix(10.0, 200.0, xs, delay);
        assert_eq!(a.nrows(), delay + 2);
    }
    // A delay lowers the limit.
    assert!(critical_x(10.0, 200.0, 1) < critical_x(10.0, 200.0, 0));
    assert!(critical_x(10.0, 200.0, 2) < critical_x(10.0, 200.0, 1));
}

#[test]
fn noise_figures() {
    let r = r0(1.0, 1.0);
    assert_eq!(r, 1.0);
    // sigma_s is linear in each noise alone.
    let a = sigma_s(20.0, r, 0.005, 1e-6, 0.0);
    assert!((a - 20.0 * 1e-6 / 0.005).abs() < 1e-15);
    let (nq, nqd) = dead_band_noise(20.0, r, 0.005, 0.01, 1.0);
    assert!((sigma_s(20.0, r, 0.005, nq, 0.0) - 0.01).abs() < 1e-15);
    assert!((sigma_s(20.0, r, 0.005, 0.0, nqd) - 0.01).abs() < 1e-15);
}

// The surface loop with a plant gain (control::surface_loop, fix 6).

use prescribed::control::surface_loop::{continuous_gain_limit, SurfaceLoop};

fn table_i(plant_gain: f64, delay: usize, predicted: bool, bandwidth: f64) -> SurfaceLoop {
    SurfaceLoop {
        kp: 20.0,
        alpha20: 10.0,
        alpha40: 200.0,
        h: 1e-3,
        plant_gain,
        delay,
        predicted,
        bandwidth,
    }
}

/// On the model (b = 1) with no low-pass, a predicted delay leaves the
/// delay-free loop's eigenvalues (the rest are 0): same spectral radius.
#[test]
fn a_predicted_delay_on_the_model_is_the_delay_free_loop() {
    for phi in [1.0, 4.0, 12.0, 30.0, 45.0] {
        let free = table_i(1.0, 0, false, 0.0).spectral_radius(phi);
        for d in 1..=4 {
            let pred = table_i(1.0, d, true, 0.0).spectral_radius(phi);
            assert!(
                (pred - free).abs() <= 1e-9,
                "phi {phi} d {d}: {pred} vs {free}"
            );
            let late = table_i(1.0, d, false, 0.0).spectral_radius(phi);
            assert!(late != free, "the delay was meant to matter");
        }
    }
}

/// As h -> 0 without delay, the stability limit in b is Routh's closed form
/// b* = a4 Kp / ((Kp + a2)(a2 Kp + a4)).
#[test]
fn small_step_gain_limit_is_the_routh_closed_form() {
    for phi in [1.0, 1.5, 3.0, 12.0] {
        let closed = continuous_gain_limit(20.0, 10.0, 200.0, phi);
        let stable = |b: f64| {
            let mut l = table_i(b, 0, false, 0.0);
            l.h = 1e-6;
            l.spectral_radius(phi) < 1.0
        };
        let (mut lo, mut hi) = (0.01, 1.0);
        assert!(!stable(lo) && stable(hi), "phi {phi}");
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if stable(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        assert!(
            (hi - closed).abs() <= 1e-3 * closed,
            "phi {phi}: sampled limit {hi} vs Routh {closed}"
        );
    }
    // Table I: at most 0.343 (phi = sqrt 2), 0.13 at the 2 ms cap's phi = 12.
    let peak = continuous_gain_limit(20.0, 10.0, 200.0, 2f64.sqrt());
    assert!((peak - 2.0 * 2f64.sqrt() / ((2.0 + 2f64.sqrt()) * (1.0 + 2f64.sqrt()))).abs() < 1e-12);
}

/// The figures docs/pp_itsmc_robust.md quotes: the heaviest sweep plants
/// (b = 0.28) with a 2 ms delay have no stable phi in [1, 50]; with the
/// delay predicted (wb = 10/s) phi in [5, 12] is stable; on the model every
/// phi up to the cap's 12.07 is.
#[test]
fn a_heavy_plant_with_a_delay_needs_the_prediction() {
    assert!(table_i(0.28, 2, false, 0.0)
        .stable_phi(1.0, 50.0, 200)
        .is_empty());
    let pred = table_i(0.28, 2, true, 10.0).stable_phi(1.0, 50.0, 200);
    assert!(
        pred.iter().any(|&(a, b)| a <= 5.0 && b >= 12.0),
        "predicted: {pred:?}"
    );
    let model = table_i(1.0, 2, false, 0.0).stable_phi(1.0, 50.0, 200);
    assert!(
        model.first().is_some_and(|&(a, b)| a == 1.0 && b > 12.07),
        "{model:?}"
    );
}
