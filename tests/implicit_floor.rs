//! Fix 1c's floor for the implicit law on both laws' loops
//! (`floor_both_laws`, `docs/implicit_sta.md`, I17): the larger of the
//! capped explicit design's floor and the lower edge of the stable band of
//! the loop the implicit law runs (the told delay predicted by fix 6, the
//! horizon, the estimate), where the implicit law's delay-free floor leaves
//! that loop unstable; refused with the explicit law.

use std::sync::Arc;

use prescribed::control::implicit_sta::{
    implicit_surface_loop_matrix_estimate, implicit_surface_loop_matrix_horizon,
};
use prescribed::control::sampled_data::{critical_x, matrix_spectral_radius};
use prescribed::control::surface_loop::{stable_intervals, SurfaceLoop};
use prescribed::control::{PpItsmcRobust, PpItsmcRobustParams, ReachingDiscretisation};
use prescribed::model::SerialChain;

fn arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

/// The shipped evaluation's implicit variant (ablation
/// `implicit_estimate_no_cap` under eval_harsh's frozen design: b_min 0.28,
/// told 2 ms, predicted), with the floor delay-free or as run.
fn design(horizon: f64, bandwidth: f64, as_run: bool) -> PpItsmcRobustParams {
    PpItsmcRobustParams {
        reaching_discretisation: ReachingDiscretisation::Implicit,
        phi_cap: 0.0,
        implicit_horizon: horizon,
        estimate_bandwidth: bandwidth,
        floor_both_laws: as_run,
        plant_gain_min: 0.28,
        delay_prediction: 2,
        ..Default::default()
    }
}

fn floor(p: PpItsmcRobustParams) -> f64 {
    PpItsmcRobust::new(arm(), p).unwrap().phi_low()[0]
}

/// The loop the controller runs, told `d` periods and predicted.
fn as_run(p: &PpItsmcRobustParams) -> SurfaceLoop {
    SurfaceLoop {
        kp: p.kp,
        alpha20: p.alpha20,
        alpha40: p.alpha40,
        h: p.design_period,
        plant_gain: p.plant_gain_min,
        delay: p.delay_prediction,
        predicted: p.delay_prediction > 0,
        bandwidth: p.prediction_bandwidth,
    }
}

fn radius(p: &PpItsmcRobustParams, phi: f64) -> f64 {
    let sl = as_run(p);
    let m = if p.estimate_bandwidth > 0.0 {
        let beta = 1.0 - (-p.estimate_bandwidth * p.design_period).exp();
        implicit_surface_loop_matrix_estimate(&sl, phi, p.implicit_horizon, sl.delay, beta)
    } else {
        implicit_surface_loop_matrix_horizon(&sl, phi, p.implicit_horizon, sl.delay)
    };
    matrix_spectral_radius(&m)
}

/// The edge of the loop the implicit law runs, found as the floor finds its
/// bands (the lower edge of the first stable band on a geometric grid).
fn as_run_edge(p: &PpItsmcRobustParams) -> f64 {
    let hi = critical_x(p.alpha20, p.alpha40, 0) / p.design_period;
    let lo = p.phi0.iter().copied().fold(f64::INFINITY, f64::min);
    stable_intervals(lo, hi, 200, |phi| radius(p, phi) < 1.0)[0].0
}

/// With the estimate (I16) and without it (I15): the implicit law's
/// delay-free floor leaves the loop it runs unstable; the edge of that loop
/// lies below the capped explicit design's floor, so the floor of both laws
/// is the explicit one (to the bisection's 1e-9), and the loop run is
/// stable from there up to 1e4.
#[test]
fn the_floor_of_both_laws_is_the_larger_edge() {
    let explicit = floor(PpItsmcRobustParams {
        plant_gain_min: 0.28,
        delay_prediction: 2,
        ..Default::default()
    });
    for (horizon, bandwidth) in [(3.0, 50.0), (3.0, 0.0)] {
        let p = design(horizon, bandwidth, true);
        let f = floor(p.clone());
        let free = floor(design(horizon, bandwidth, false));
        let edge = as_run_edge(&p);
        let tag = format!("N {horizon} wb {bandwidth}");
        assert!(radius(&p, edge * (1.0 + 1e-6)) < 1.0, "{tag}: edge {edge}");
        assert!(radius(&p, edge * (1.0 - 1e-6)) >= 1.0, "{tag}: edge {edge}");
        assert!(
            free < edge && edge < explicit,
            "{tag}: {free} {edge} {explicit}"
        );
        assert!(radius(&p, free) > 1.0, "{tag}: {}", radius(&p, free));
        assert!(
            (f - explicit.max(edge)).abs() < 1e-8 * f,
            "{tag}: {f} vs {explicit}"
        );
        for k in 0..=40 {
            let phi = f * (1e4 / f).powf(k as f64 / 40.0);
            assert!(radius(&p, phi) < 1.0, "{tag}: phi {phi}");
        }
        println!(
            "{tag}/s: implicit delay-free floor {free:.4} (radius of the loop run there {:.5}), \
             edge of the loop run {edge:.4}, explicit floor {explicit:.4}, floor of both {f:.4}",
            radius(&p, free)
        );
    }
}

/// Over told delays 1, 2 and 4 periods, bounds 0.15, 0.28 and 0.5 and the
/// estimate off or at 50/s, the floor is the larger edge. With Table I's
/// gains the explicit law's is the larger in every case of this box (the
/// loop run's edge is a guard that does not bind; printed).
#[test]
fn the_floor_is_the_larger_edge_over_a_box() {
    let mut cases = 0;
    for d in [1, 2, 4] {
        for b in [0.15, 0.28, 0.5] {
            for wb in [0.0, 50.0] {
                let mut p = design(3.0, wb, true);
                p.delay_prediction = d;
                p.plant_gain_min = b;
                let f = floor(p.clone());
                let edge = as_run_edge(&p);
                let explicit = floor(PpItsmcRobustParams {
                    plant_gain_min: b,
                    ..Default::default()
                });
                let tag = format!("d {d} b {b} wb {wb}");
                assert!(
                    (f - explicit.max(edge)).abs() < 1e-8 * f,
                    "{tag}: {f} {edge} {explicit}"
                );
                assert!(edge <= explicit, "{tag}: {edge} {explicit}");
                println!("{tag}: edge of the loop run {edge:.4}, explicit {explicit:.4}");
                cases += 1;
            }
        }
    }
    assert_eq!(cases, 18);
}

#[test]
fn the_floor_of_both_laws_is_refused_with_the_explicit_law() {
    let p = PpItsmcRobustParams {
        floor_both_laws: true,
        plant_gain_min: 0.28,
        ..Default::default()
    };
    let e = PpItsmcRobust::new(arm(), p).unwrap_err().to_string();
    assert!(
        e.contains("floor_both_laws") && e.contains("implicit"),
        "{e}"
    );
}
