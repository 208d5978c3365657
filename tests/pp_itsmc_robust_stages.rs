//! `pp_itsmc_robust`'s fixes one stage at a time (src/control/pp_itsmc_robust.rs
//! lists them; docs/pp_itsmc_robust.md, section 3): each stage's closed
//! form, identity or finite difference, and, switched off, the identity bit
//! for bit (so the law without it is the law). Then the law: each fix
//! switched on alone where nothing triggers it leaves the paper's PP-ITSMC
//! unchanged bit for bit, and where it acts it changes the run.

#![allow(clippy::needless_range_loop)]

use crate::common;

use std::sync::Arc;

use common::{assert_close, Sampler};
use nalgebra::{DMatrix, DVector};
use prescribed::control::delay_predictor::{predict, split_bias, Predictor, MAX_DELAY};
use prescribed::control::pp_itsmc_robust::anti_windup::{clamps, AntiWindup};
use prescribed::control::pp_itsmc_robust::dead_band::DeadBand;
use prescribed::control::pp_itsmc_robust::leakage::Leakage;
use prescribed::control::pp_itsmc_robust::phi_bounds::{phi_floor, PhiBounds};
use prescribed::control::pp_itsmc_robust::surface_offset::SurfaceOffset;
use prescribed::control::reaching_law::SurfaceStaJoint;
use prescribed::control::saturation_compensator::{
    aligned, envelope_after, lost_acceleration, Anchor, Compensated, Compensator, Discretised,
    Latest,
};
use prescribed::control::{
    sampled_data, AdaptiveSuperTwisting, PpItsmc, PpItsmcRobust, PpItsmcRobustParams,
};
use prescribed::episode::run;
use prescribed::model::{SerialChain, Workspace};
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath};

fn bits(x: f64) -> u64 {
    x.to_bits()
}

/// Random finite values over several decades, both signs, and the zeros.
fn samples(seed: u64, count: usize) -> Vec<f64> {
    let mut r = Sampler::new(seed);
    let mut v = vec![0.0, -0.0, 1.0, -1.0, 1e-300, -1e300];
    for _ in 0..count {
        let m = r.uniform(-1.0, 1.0);
        v.push(m * 10f64.powf(r.uniform(-8.0, 4.0)));
    }
    v
}

// ----- fix 1a: leakage -------------------------------------------------------

/// Forward Euler of `phi' = g - lambda (phi - phi_f)` with g constant is
/// `phi_k = phi_inf + (phi_0 - phi_inf) (1 - lambda h)^k`, `phi_inf = phi_f + g / lambda`.
#[test]
fn leakage_follows_its_first_order_filter() {
    let leak = Leakage { lambda: 0.5 };
    let (low, h) = (4.0, 1e-3);
    for (g, phi0) in [(30.0, 4.0), (0.0, 9.0)] {
        let inf = low + g / 0.5;
        let mut phi = phi0;
        for k in 1..=20_000 {
            phi = leak.floored(phi + leak.rate(g, phi, low) * h, low);
            if k % 1000 == 0 {
                let exact = inf + (phi0 - inf) * (1.0 - 0.5 * h).powi(k);
                assert_close(phi, exact, 1e-11, &format!("phi_{k}, g = {g}"));
            }
        }
    }
    // Held at the floor while on.
    assert_eq!(leak.floored(3.0, 4.0), 4.0);
}

#[test]
fn leakage_off_is_the_identity() {
    let off = Leakage { lambda: 0.0 };
    for &phi in &samples(1, 200) {
        for &low in &[1.0, 4.06, phi] {
            assert_eq!(bits(off.floored(phi, low)), bits(phi));
            for g in [0.0, 30.0] {
                assert_eq!(
                    bits(off.rate(g, phi, low)),
                    bits(g),
                    "rate({g}, {phi}, {low})"
                );
            }
        }
    }
}

// ----- fixes 1b, 1c: phi's cap and floor --------------------------------------

#[test]
fn the_cap_is_c_times_x_star_over_h() {
    for d in [0, 1, 3] {
        let p = PpItsmcRobustParams {
            cap_delay: d,
            ..Default::default()
        };
        let b = PhiBounds::design(&p).unwrap();
        let x = sampled_data::critical_x(p.alpha20, p.alpha40, d);
        assert_eq!(bits(b.critical_x()), bits(x));
        for h in [1e-4, 1e-3, 2e-3] {
            assert_eq!(bits(b.phi_max(h)), bits(p.phi_cap * x / h));
        }
        // At the first call (no period yet) nothing caps phi.
        assert_eq!(b.phi_max(0.0), f64::INFINITY);
    }
    // Table I at 1 ms without delay: phi* = 50 (sampled_data's docs).
    let b = PhiBounds::design(&PpItsmcRobustParams::default()).unwrap();
    assert_close(b.phi_max(1e-3), 0.8 * 50.0, 1e-9, "c phi*");
}

#[test]
fn the_cap_and_the_floor_off_are_the_identity() {
    let p = PpItsmcRobustParams {
        phi_cap: 0.0,
        plant_gain_min: 1.0,
        phi0: vec![1.0, 2.5, 0.7],
        ..Default::default()
    };
    let b = PhiBounds::design(&p).unwrap();
    assert_eq!(b.critical_x(), f64::INFINITY);
    for &phi in &samples(2, 100) {
        for h in [0.0, 1e-4, 1e-3, 4e-3] {
            assert_eq!(bits(phi.min(b.phi_max(h))), bits(phi));
        }
    }
    assert_eq!(b.low(), &p.phi0[..]);
}

/// The floor of b_min = 0.28 at 1 ms with Table I is phi_f = 4.06
/// (docs/pp_itsmc_robust.md, fix 1c); 0.35 and above leave phi0; each
/// joint's floor is max(phi0_i, phi_f). (That phi_f is the stable band's
/// edge is tested in tests/pp_itsmc_robust.rs.)
#[test]
fn the_floor_raises_phi0_to_the_stable_edge() {
    let low = |b: f64, phi0: Vec<f64>| {
        let p = PpItsmcRobustParams {
            plant_gain_min: b,
            phi0,
            ..Default::default()
        };
        let bounds = PhiBounds::design(&p).unwrap();
        assert_eq!(bounds.low(), &phi_floor(&p).unwrap()[..]);
        bounds.low().to_vec()
    };
    let f = low(0.28, vec![1.0; 3]);
    assert!((f[0] - 4.06).abs() < 0.01, "{f:?}");
    assert_eq!(low(0.28, vec![1.0, 5.0, 1.0]), vec![f[0], 5.0, f[0]]);
    assert_eq!(low(0.35, vec![1.0; 3]), vec![1.0; 3]);
}

// ----- fix 2: the dead band --------------------------------------------------

#[test]
fn the_dead_band_is_z_sigma_s_from_the_sensor_figures() {
    let p = PpItsmcRobustParams {
        sensor_sigma_q: 2e-5,
        sensor_sigma_qd: 3e-3,
        dead_band_z: 3.0,
        psi_inf: vec![0.005, 0.01, 5.0],
        ..Default::default()
    };
    let band = DeadBand::design(&p);
    let r0 = (1.0 / p.delta_l + 1.0 / p.delta_u) / 2.0;
    for i in 0..3 {
        let sigma = r0 * (p.kp * p.kp * 2e-5 * 2e-5 + 3e-3 * 3e-3).sqrt() / p.psi_inf[i];
        let expected = p.delta_s.max(3.0 * sigma);
        assert_close(band.delta_s()[i], expected, 1e-14, &format!("delta_s[{i}]"));
        // Growth at and outside the band, none inside.
        let d = band.delta_s()[i];
        assert_eq!(band.growth(i, d), p.eta);
        assert_eq!(band.growth(i, -d), p.eta);
        assert_eq!(band.growth(i, d * (1.0 - 1e-15)), 0.0);
    }
    // psi_inf = 5: the noise's sigma_s is below the paper's delta_s.
    assert_eq!(band.delta_s()[2], p.delta_s);
}

#[test]
fn the_dead_band_off_is_eq_24() {
    let p = PpItsmcRobustParams {
        sensor_sigma_q: 2e-5,
        sensor_sigma_qd: 3e-3,
        dead_band_z: 0.0,
        ..Default::default()
    };
    let band = DeadBand::design(&p);
    assert_eq!(band.delta_s(), &[p.delta_s; 3]);
    let paper =
        AdaptiveSuperTwisting::new(p.alpha10, p.alpha20, p.alpha30, p.alpha40, p.eta, p.delta_s)
            .unwrap();
    for &s in &samples(3, 300) {
        for i in 0..3 {
            assert_eq!(bits(band.growth(i, s)), bits(paper.phi_rate(s)), "s = {s}");
        }
    }
}

// ----- fix 3: anti-windup ----------------------------------------------------

fn sta(phi_rate: f64) -> SurfaceStaJoint {
    SurfaceStaJoint {
        i_surface: 0.3,
        i_reach: -0.2,
        phi: 4.0,
        f_surface: 1.5,
        f_reach: -7.0,
        phi_rate,
    }
}

#[test]
fn anti_windup_holds_the_integrals_and_phi_while_clamped() {
    let on = AntiWindup { on: true };
    for rate in [30.0, -0.5, 0.0] {
        let mut j = sta(rate);
        on.hold(&mut j);
        assert_eq!(
            j,
            SurfaceStaJoint {
                f_surface: 0.0,
                f_reach: 0.0,
                phi_rate: rate.min(0.0),
                ..sta(rate)
            }
        );
    }
    assert!(clamps(&[10.0, -151.0, 0.0], 150.0));
    assert!(!clamps(&[150.0, -150.0, 0.0], 150.0));
}

#[test]
fn anti_windup_off_is_the_identity() {
    let off = AntiWindup { on: false };
    for rate in [30.0, -0.5, 0.0, -0.0] {
        let mut j = sta(rate);
        off.hold(&mut j);
        assert_eq!(bits(j.phi_rate), bits(rate));
        assert_eq!(j, sta(rate));
    }
}

// ----- fix 4: s(0) = 0 -------------------------------------------------------

/// `c_k = -s_raw(0) e^{-kappa t_k}`, and `(c_{k+1} - c_{k-1}) / 2h = -kappa c_k`
/// (what u0 gains, [`SurfaceOffset::rate`]) by central differences.
#[test]
fn the_offset_starts_at_minus_s_raw_and_decays_at_kappa() {
    let off = SurfaceOffset {
        zero_initial: true,
        kappa: 10.0,
    };
    let (h, raw0) = (1e-3, 0.37);
    let decay = off.decay(h);
    assert_eq!(bits(decay), bits((-10.0 * h).exp()));
    let mut c = vec![off.offset(true, raw0, f64::NAN, decay)];
    assert_eq!(c[0], -raw0);
    for k in 1..=2000 {
        // The raw surface does not enter after the first call.
        c.push(off.offset(false, 123.0, c[k - 1], decay));
        assert_close(c[k], -raw0 * (-10.0 * h * k as f64).exp(), 1e-12, "c_k");
    }
    for k in 1..2000 {
        let dc = (c[k + 1] - c[k - 1]) / (2.0 * h);
        assert_close(dc, -off.rate(c[k]), 2e-5, "c'");
    }
    // kappa = 0: a constant offset (an initial value of the integral).
    let constant = SurfaceOffset {
        zero_initial: true,
        kappa: 0.0,
    };
    assert_eq!(constant.decay(h), 1.0);
    assert_eq!(constant.offset(false, 0.0, -raw0, constant.decay(h)), -raw0);
    assert_eq!(constant.rate(-raw0), 0.0);
}

#[test]
fn the_offset_off_is_the_identity() {
    let off = SurfaceOffset {
        zero_initial: false,
        kappa: 10.0,
    };
    let decay = off.decay(1e-3);
    for &raw in &samples(4, 200) {
        let mut c = off.offset(true, raw, f64::NAN, decay);
        for _ in 0..3 {
            assert_eq!(bits(raw + c), bits(raw + 0.0));
            assert_eq!(bits(off.rate(c)), bits(0.0));
            c = off.offset(false, raw, c, decay);
        }
    }
}

// ----- fix 5: the saturation compensator ---------------------------------------

fn never() -> Latest {
    Latest {
        chi: 0.0,
        chid: 0.0,
        da: 0.0,
        widen: 0.0,
        anchor: Anchor::NONE,
        return_bound: 0.0,
        t_saturated: -1.0,
    }
}

#[test]
fn the_compensator_is_off_without_omega_or_a_limit() {
    assert!(Compensator::new(0.0, Some(150.0)).is_none());
    assert!(Compensator::new(20.0, None).is_none());
    for &a in &samples(5, 100) {
        let c = Compensated::off(a);
        assert_eq!(bits(c.qdd_r), bits(a));
        assert_eq!((c.chi, c.chid, c.widen), (0.0, 0.0, 0.0));
    }
}

/// Never clamped, chi stays 0 and the compensator changes nothing: the
/// reference acceleration bit for bit, no widening.
#[test]
fn the_compensator_without_a_clamp_is_inert() {
    let c = Compensator::new(20.0, Some(150.0)).unwrap();
    let mut cache = None;
    let disc = c.discretised(1e-3, &mut cache);
    for &a in &samples(6, 100) {
        let out = c.call(&disc, &never(), false, 1.0, 0.5, a, 5e-6);
        assert_eq!(bits(out.qdd_r), bits(a));
        assert_eq!((out.chi, out.chid, out.widen), (0.0, 0.0, 0.0));
        assert_eq!(out.anchor, Anchor::NONE);
    }
}

/// After a clamp chi follows the exact ZOH step; the widening W starts at
/// the envelope of the unforced decay and, while nothing clamps, never
/// rises and bounds |chi| at every call.
#[test]
fn the_widening_bounds_chi_and_never_rises_while_unclamped() {
    let c = Compensator::new(20.0, Some(150.0)).unwrap();
    let h = 1e-3;
    let mut cache = None;
    let disc = c.discretised(h, &mut cache);
    assert_eq!(disc, Discretised::new(20.0, h));
    assert_eq!(cache, Some((h, disc)));
    // The clamped call at t = 0.1 took da = -300 rad/s^2 away.
    let (t_s, tol) = (0.1, 5e-6);
    let mut latest = Latest {
        chi: 1e-4,
        chid: -2e-3,
        da: -300.0,
        t_saturated: t_s,
        ..never()
    };
    let mut t = t_s + h;
    let first = c.call(
        &disc,
        &latest,
        true,
        c.anchor_decay(true, -1.0, t),
        t,
        0.0,
        tol,
    );
    assert_eq!(
        (first.chi, first.chid),
        disc.step(latest.chi, latest.chid, latest.da)
    );
    assert_eq!(first.anchor.t, t);
    assert_eq!(
        bits(first.widen),
        bits(envelope_after(20.0, first.chi, first.chid, 0.0))
    );
    let mut w = first.widen;
    latest = Latest {
        chi: first.chi,
        chid: first.chid,
        da: 0.0,
        widen: first.widen,
        anchor: first.anchor,
        return_bound: first.return_bound,
        t_saturated: t_s,
    };
    for _ in 0..2000 {
        t += h;
        let exp_a = c.anchor_decay(false, latest.anchor.t, t);
        let out = c.call(&disc, &latest, false, exp_a, t, 0.0, tol);
        assert!(out.widen <= w, "W rose: {} > {w}", out.widen);
        assert!(
            out.widen >= out.chi.abs(),
            "W = {} < |chi| = {}",
            out.widen,
            out.chi.abs()
        );
        assert_eq!(out.anchor, first.anchor);
        assert_eq!(out.return_bound, first.return_bound);
        w = out.widen;
        latest = Latest {
            chi: out.chi,
            chid: out.chid,
            widen: out.widen,
            ..latest
        };
    }
    // Back below tol within the stated return time.
    assert!(w <= tol && t - t_s >= first.return_bound);
}

#[test]
fn chi_is_aligned_with_the_measurement_delay() {
    let (hist, hist_d) = ([3.0, 4.0, 5.0], [-3.0, -4.0, -5.0]);
    let expected = [
        (1.0, -1.0),
        (2.0, -2.0),
        (3.0, -3.0),
        (4.0, -4.0),
        (5.0, -5.0),
    ];
    for (d, e) in expected.iter().enumerate() {
        assert_eq!(aligned(d, (1.0, -1.0), (2.0, -2.0), &hist, &hist_d), *e);
    }
}

/// `M^(q)^-1 (sat(tau) - tau)` against a dense solve; 0 without a clamp.
#[test]
fn the_lost_acceleration_is_m_inverse_times_the_clamped_torque() {
    let arm = SerialChain::default_arm();
    let mut ws = Workspace::new(3);
    let q = [0.3, -0.7, 1.1];
    let tau = [200.0, -20.0, -170.0];
    let (mut mass, mut lost) = (DMatrix::zeros(3, 3), DVector::zeros(3));
    lost_acceleration(&arm, &mut ws, &q, &tau, 150.0, &mut mass, &mut lost).unwrap();
    let m = arm.mass_matrix(&q);
    let expected = m
        .lu()
        .solve(&DVector::from_vec(vec![-50.0, 0.0, 20.0]))
        .unwrap();
    for i in 0..3 {
        assert_close(lost[i], expected[i], 1e-12, &format!("da[{i}]"));
    }
    lost_acceleration(
        &arm,
        &mut ws,
        &q,
        &[10.0, -5.0, 0.0],
        150.0,
        &mut mass,
        &mut lost,
    )
    .unwrap();
    assert!(lost.iter().all(|&x| x == 0.0), "{lost:?}");
}

// ----- fix 6: the delay predictor ----------------------------------------------

/// With a constant acceleration a over d periods: `q' + d h a` and
/// `q + d h q' + h^2 a d (d + 1) / 2` (semi-implicit Euler).
#[test]
fn the_predictor_advances_over_its_delay() {
    assert!(Predictor::new(0, 10.0).is_none());
    let (q, qd, a, h) = (0.4, -1.5, 30.0, 1e-3);
    let hist = [a; MAX_DELAY];
    for d in 1..=MAX_DELAY {
        let pr = Predictor::new(d, 10.0).unwrap();
        assert_eq!(pr.delay(), d);
        let (pq, pqd) = pr.advance(q, qd, &hist, h);
        assert_eq!((pq, pqd), predict(q, qd, &hist[..d], h));
        let df = d as f64;
        assert_close(pqd, qd + df * h * a, 1e-14, "q'");
        assert_close(
            pq,
            q + df * h * qd + h * h * a * df * (df + 1.0) / 2.0,
            1e-14,
            "q",
        );
    }
    // Newest first: the latest period's acceleration is applied last.
    let pr = Predictor::new(2, 0.0).unwrap();
    let (pq, _) = pr.advance(0.0, 0.0, &[1.0, 0.0, 9.0, 9.0], 1.0);
    assert_eq!(pq, 1.0);
}

/// The bias is a first-order low-pass of gain `1 - e^{-wb h}`; for a
/// constant a it reaches `a (1 - (1 - beta)^k)`, and the predicted part
/// `a - bias` decays to 0. wb = 0: no bias, the whole acceleration kept.
#[test]
fn the_predictor_leaves_the_low_passed_bias_out() {
    let (h, a) = (1e-3, 50.0);
    let pr = Predictor::new(2, 10.0).unwrap();
    let beta = pr.bias_gain(h);
    assert_eq!(bits(beta), bits(1.0 - (-10.0 * h).exp()));
    let mut mean = 0.0;
    for k in 1..=3000 {
        let (m, part) = split_bias(a, mean, beta);
        mean = m;
        assert_close(mean, a * (1.0 - (1.0 - beta).powi(k)), 1e-11, "bias");
        assert_eq!(bits(part), bits(a - mean));
    }
    assert!((a - mean).abs() < 1e-10 * a + a * (-30.0f64).exp() * 2.0);
    let whole = Predictor::new(2, 0.0).unwrap();
    assert_eq!(whole.bias_gain(h), 0.0);
    for &x in &samples(7, 100) {
        assert_eq!(split_bias(x, 0.0, 0.0), (0.0, x - 0.0));
    }
}

// ----- the law: each fix alone -------------------------------------------------

fn arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn reference() -> IkTrajectory {
    IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap()
}

/// The paper's plant (mass x 1.3, friction, disturbance), starting `offset`
/// away from the reference at rest.
fn plant(reference: &IkTrajectory, offset: [f64; 3], on_reference: bool) -> RigidPlant {
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + offset[i]).collect();
    let qd0 = if on_reference {
        r0.qd.clone()
    } else {
        vec![0.0; 3]
    };
    RigidPlant::new(
        SerialChain::default_arm().scaled(1.3).unwrap(),
        PlantEffects::new(EffectsConfig::default(), 3).unwrap(),
        &q0,
        &qd0,
    )
    .unwrap()
}

type Run = (Vec<Vec<u64>>, Vec<Vec<u64>>);

fn run_bits(c: &mut dyn prescribed::control::Controller, plant: &mut RigidPlant) -> Run {
    let (log, _) = run(c, plant, &reference(), 1e-3, 1500).unwrap();
    let b = |v: &[Vec<f64>]| -> Vec<Vec<u64>> {
        v.iter()
            .map(|r| r.iter().map(|x| x.to_bits()).collect())
            .collect()
    };
    // The paper's ten signal blocks only.
    let sig: Vec<Vec<f64>> = log.signals.iter().map(|r| r[..30].to_vec()).collect();
    (b(&log.tau), b(&sig))
}

/// The paper's PP-ITSMC with robust's paper part, and robust with `p`.
fn paper_and_robust(p: PpItsmcRobustParams, offset: [f64; 3], on_reference: bool) -> (Run, Run) {
    let reference = reference();
    let mut paper = PpItsmc::new(arm(), p.paper()).unwrap();
    let mut robust = PpItsmcRobust::new(arm(), p).unwrap();
    (
        run_bits(&mut paper, &mut plant(&reference, offset, on_reference)),
        run_bits(&mut robust, &mut plant(&reference, offset, on_reference)),
    )
}

const OFFSET: [f64; 3] = [0.2, -0.1, 0.15];

/// Each fix on alone, where nothing triggers it, is the paper's law bit for
/// bit: the compensator and anti-windup without a clamp (a limit never
/// reached), the dead band with exact sensors, the floor of a bound that
/// leaves phi0, the cap above the run's phi, leakage with phi at its floor
/// (a dead band so wide phi never grows), s(0) = 0 with the arm starting on
/// the reference (s_raw(0) = 0).
#[test]
fn each_fix_alone_where_nothing_triggers_it_is_the_paper_law() {
    let off = PpItsmcRobustParams::default().all_off();
    let cases: Vec<(&str, PpItsmcRobustParams, bool)> = vec![
        (
            "compensator",
            PpItsmcRobustParams {
                widen_recovery: 20.0,
                torque_limit: Some(1e9),
                ..off.clone()
            },
            false,
        ),
        (
            "anti-windup",
            PpItsmcRobustParams {
                anti_windup: true,
                torque_limit: Some(1e9),
                ..off.clone()
            },
            false,
        ),
        (
            "dead band",
            PpItsmcRobustParams {
                dead_band_z: 3.0,
                ..off.clone()
            },
            false,
        ),
        (
            "floor",
            PpItsmcRobustParams {
                plant_gain_min: 0.5,
                ..off.clone()
            },
            false,
        ),
        (
            "cap",
            PpItsmcRobustParams {
                phi_cap: 0.99,
                ..off.clone()
            },
            false,
        ),
        (
            "leakage",
            PpItsmcRobustParams {
                leakage: 0.5,
                delta_s: 1e9,
                ..off.clone()
            },
            false,
        ),
        (
            "s(0) = 0",
            PpItsmcRobustParams {
                zero_initial_surface: true,
                ..off.clone()
            },
            true,
        ),
    ];
    for (name, p, on_reference) in cases {
        let offset = if on_reference { [0.0; 3] } else { OFFSET };
        let (a, b) = paper_and_robust(p, offset, on_reference);
        assert!(a.0 == b.0, "{name}: the torques differ");
        assert!(a.1 == b.1, "{name}: the paper's signals differ");
    }
}

/// Each fix on alone where it acts changes the run (its switch is live).
#[test]
fn each_fix_alone_where_it_acts_changes_the_run() {
    let off = PpItsmcRobustParams::default().all_off();
    let cases: Vec<(&str, PpItsmcRobustParams)> = vec![
        (
            "compensator",
            PpItsmcRobustParams {
                widen_recovery: 20.0,
                torque_limit: Some(150.0),
                ..off.clone()
            },
        ),
        (
            "anti-windup",
            PpItsmcRobustParams {
                anti_windup: true,
                torque_limit: Some(150.0),
                ..off.clone()
            },
        ),
        (
            "dead band",
            PpItsmcRobustParams {
                dead_band_z: 3.0,
                sensor_sigma_qd: 1e-2,
                ..off.clone()
            },
        ),
        (
            "floor",
            PpItsmcRobustParams {
                plant_gain_min: 0.28,
                ..off.clone()
            },
        ),
        (
            "cap",
            PpItsmcRobustParams {
                phi_cap: 0.05,
                ..off.clone()
            },
        ),
        (
            "leakage",
            PpItsmcRobustParams {
                leakage: 0.5,
                ..off.clone()
            },
        ),
        (
            "s(0) = 0",
            PpItsmcRobustParams {
                zero_initial_surface: true,
                ..off.clone()
            },
        ),
        (
            "predictor",
            PpItsmcRobustParams {
                delay_prediction: 1,
                ..off.clone()
            },
        ),
    ];
    for (name, p) in cases {
        let (a, b) = paper_and_robust(p, OFFSET, false);
        assert!(a.0 != b.0, "{name}: the torques are the paper law's");
    }
}
