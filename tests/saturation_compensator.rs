//! The saturation compensator of `pp_itsmc_robust` (fix 5): its exact
//! zero-order-hold discretisation against an RK4 integration of the ODE,
//! the unforced solution and its decay envelope, the envelope's peak time
//! (a zero of its derivative by central differences), and the stated return
//! time (the envelope reaches the tolerance there and stays below it).

use crate::common;

use common::{assert_close, diff, Sampler};
use prescribed::control::saturation_compensator::{
    decay_envelope, envelope_after, envelope_after_exp, envelope_peak_time,
    homogeneous_acceleration, return_time_bound, Discretised,
};

/// RK4 of chi'' = -2 omega chi' - omega^2 chi + da over h in `steps` steps.
fn rk4(omega: f64, chi: f64, chid: f64, da: f64, h: f64, steps: usize) -> (f64, f64) {
    let f = |x: f64, v: f64| (v, homogeneous_acceleration(omega, x, v) + da);
    let (mut x, mut v) = (chi, chid);
    let dt = h / steps as f64;
    for _ in 0..steps {
        let (k1x, k1v) = f(x, v);
        let (k2x, k2v) = f(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v);
        let (k3x, k3v) = f(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v);
        let (k4x, k4v) = f(x + dt * k3x, v + dt * k3v);
        x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    (x, v)
}

#[test]
fn zero_order_hold_discretisation_matches_the_ode() {
    let mut rng = Sampler::new(5);
    for _ in 0..50 {
        let omega = rng.uniform(0.5, 40.0);
        let h = rng.uniform(1e-4, 0.05);
        let (chi, chid, da) = (
            rng.uniform(-1.0, 1.0),
            rng.uniform(-5.0, 5.0),
            rng.uniform(-500.0, 500.0),
        );
        let (x, v) = Discretised::new(omega, h).step(chi, chid, da);
        let (xr, vr) = rk4(omega, chi, chid, da, h, 2000);
        assert_close(x, xr, 1e-10, "chi after h");
        assert_close(v, vr, 1e-10, "chi' after h");
    }
    // h = 0 is the identity.
    assert_eq!(Discretised::new(3.0, 0.0).step(0.3, -2.0, 7.0), (0.3, -2.0));
}

#[test]
fn unforced_solution_stays_under_its_decay_envelope() {
    let mut rng = Sampler::new(6);
    for _ in 0..50 {
        let omega = rng.uniform(0.5, 40.0);
        let (chi, chid) = (rng.uniform(-1.0, 1.0), rng.uniform(-5.0, 5.0));
        let h = 1e-3;
        let d = Discretised::new(omega, h);
        let (mut x, mut v) = (chi, chid);
        for k in 1..=3000 {
            (x, v) = d.step(x, v, 0.0);
            let tau = k as f64 * h;
            let exact = (chi + (chid + omega * chi) * tau) * (-omega * tau).exp();
            assert_close(x, exact, 1e-9, "unforced chi");
            // Rounding of 3000 steps, relative to the initial scale.
            let slack = 1e-12 * (chi.abs() + chid.abs() / omega);
            assert!(x.abs() <= decay_envelope(omega, chi, chid, tau) + slack);
            // The non-increasing bound from the start bounds chi too.
            assert!(x.abs() <= envelope_after(omega, chi, chid, tau) + slack);
        }
    }
}

#[test]
fn envelope_peaks_where_its_derivative_vanishes() {
    let mut rng = Sampler::new(7);
    for _ in 0..50 {
        let omega = rng.uniform(0.5, 40.0);
        let (chi, chid) = (rng.uniform(-0.1, 0.1), rng.uniform(-5.0, 5.0));
        let tp = envelope_peak_time(omega, chi, chid);
        let g = |t: f64| decay_envelope(omega, chi, chid, t);
        if tp > 1e-6 {
            let dg = diff(g, tp, 1e-7);
            assert!(dg.abs() <= 1e-6 * g(tp) * omega, "g'(tau*) = {dg}");
        } else {
            assert!(diff(g, 1e-6, 1e-7) <= 1e-9, "g falls from 0 on");
        }
        // With e^{-omega x} given: the same number.
        for &x in &[0.0, 0.5 * tp, tp, tp + 0.01, 1.0] {
            let e = (-omega * x).exp();
            assert_close(
                envelope_after_exp(omega, chi, chid, x, e),
                envelope_after(omega, chi, chid, x),
                1e-14,
                "envelope_after_exp",
            );
        }
        // envelope_after never increases.
        let mut last = f64::INFINITY;
        for k in 0..200 {
            let e = envelope_after(omega, chi, chid, k as f64 * 0.01);
            assert!(e <= last);
            last = e;
        }
    }
}

#[test]
fn return_time_is_where_the_envelope_reaches_the_tolerance() {
    let mut rng = Sampler::new(8);
    for _ in 0..50 {
        let omega = rng.uniform(0.5, 40.0);
        let (chi, chid) = (rng.uniform(-1.0, 1.0), rng.uniform(-5.0, 5.0));
        let tol = 5e-6;
        let t = return_time_bound(omega, chi, chid, tol);
        let g = |x: f64| decay_envelope(omega, chi, chid, x);
        assert!(
            ((g(t) - tol) / tol).abs() < 1e-9,
            "g(T) = {} vs tol {tol}",
            g(t)
        );
        for k in 1..100 {
            assert!(g(t + k as f64 * 0.05 / omega) <= tol);
        }
        assert!(g(t * (1.0 - 1e-6)) > tol);
    }
    assert_eq!(return_time_bound(2.0, 0.0, 0.0, 1e-6), 0.0);
    assert_eq!(return_time_bound(2.0, 1e-9, 0.0, 1e-6), 0.0);
}
