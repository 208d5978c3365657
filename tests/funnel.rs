//! `funnel` (Berger, Ilchmann and Ryan 2021, relative degree two, one
//! funnel per joint on PP-ITSMC's psi): (a) the closed forms, by identities
//! and central differences (`alpha`, the funnel variables, `w1' = lambda
//! (w2 - alpha(w1^2) w1) - (psi'/psi) w1` along the closed-loop motion, the
//! plant's acceleration `-k alpha(w2^2) w2 + d` with the model exact); (b)
//! the exits of both funnels, and the paper's start, infeasible with the
//! source's `alpha(s) = 1/(1 - s)` and feasible with the default shape; (c)
//! refusals naming the key; (d) the closed loop on the RK4 arm, the paper's
//! experiment: inside both funnels at every step on the nominal plant, and
//! on the paper's uncertain plant.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use crate::common;
use std::sync::Arc;

use common::{add, assert_close, asymmetric_chain, diff, Sampler};
use nalgebra::DVector;
use prescribed::control::funnel::{alpha, funnel_variables, Funnel, FunnelParams};
use prescribed::control::{Controller, Registered};
use prescribed::episode::{run, EpisodeLog, Outcome};
use prescribed::model::SerialChain;
use prescribed::performance::PerformanceFunction;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{
    IkTrajectory, JointReference, JointTrajectory, PaperPath, SinusoidalTrajectory,
};
use prescribed::Error;

const OFFSET: [f64; 3] = [0.2, -0.1, 0.15];

fn default_arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn paper_reference() -> IkTrajectory {
    IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap()
}

/// An asymmetric band, other gains and envelope, for `n` joints.
fn other(n: usize) -> FunnelParams {
    FunnelParams {
        k: 40.0,
        lambda: 7.0,
        alpha_shape: 1.0,
        delta_l: 0.5,
        delta_u: 2.0,
        mu: 3.0,
        psi0: (0..n).map(|i| 0.4 + 0.05 * i as f64).collect(),
        psi_inf: (0..n).map(|i| 0.01 + 0.002 * i as f64).collect(),
    }
}

fn psi_of(p: &FunnelParams, i: usize) -> PerformanceFunction {
    PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu).unwrap()
}

/// `M^-1 (tau - bias) + d`: the plant's acceleration with the model exact.
fn plant_acceleration(
    chain: &SerialChain,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    d: &[f64],
) -> Vec<f64> {
    let n = chain.dof();
    let b = chain.bias(q, qd);
    let rhs = DVector::from_iterator(n, (0..n).map(|i| tau[i] - b[i]));
    let a = chain.mass_matrix(q).cholesky().unwrap().solve(&rhs);
    (0..n).map(|i| a[i] + d[i]).collect()
}

/// `w1`, `w2` from the definitions (the band as a shifted funnel), written
/// out here apart from the crate's `funnel_variables`.
fn by_hand(p: &FunnelParams, i: usize, t: f64, e: f64, de: f64) -> (f64, f64) {
    let x = psi_of(p, i).eval(t);
    let (c, h) = (0.5 * (p.delta_u - p.delta_l), 0.5 * (p.delta_u + p.delta_l));
    let w1 = (e - c * x.psi) / (h * x.psi);
    let a = 1.0 + p.alpha_shape * w1 * w1 / (1.0 - w1 * w1);
    let w2 = (de - c * x.dpsi) / (h * x.psi * p.lambda) + a * w1;
    (w1, w2)
}

/// A state inside both funnels: `w1` uniform in 90 % of (-1, 1), `w2`
/// likewise, so `e' = lambda h psi (w2 - alpha(w1^2) w1) + c psi'`.
fn inside(rng: &mut Sampler, p: &FunnelParams, t: f64, r: &JointReference) -> (Vec<f64>, Vec<f64>) {
    let n = r.q.len();
    let (c, h) = (0.5 * (p.delta_u - p.delta_l), 0.5 * (p.delta_u + p.delta_l));
    let (mut q, mut qd) = (r.q.clone(), r.qd.clone());
    for i in 0..n {
        let x = psi_of(p, i).eval(t);
        let w1 = rng.uniform(-0.9, 0.9);
        let w2 = rng.uniform(-0.9, 0.9);
        q[i] += c * x.psi + h * x.psi * w1;
        qd[i] += c * x.dpsi + p.lambda * h * x.psi * (w2 - alpha(p.alpha_shape, w1 * w1) * w1);
    }
    (q, qd)
}

// ------------------------------------------------------ (a) closed forms

#[test]
fn alpha_is_a_bijection_onto_one_to_infinity_and_the_sources_at_kappa_one() {
    for kappa in [0.1, 0.25, 1.0, 3.0] {
        assert_eq!(alpha(kappa, 0.0), 1.0);
        let mut last = 1.0;
        for k in 1..1000 {
            let s = k as f64 / 1000.0;
            let a = alpha(kappa, s);
            assert!(a > last, "kappa {kappa}: increasing at {s}");
            // d alpha / ds = kappa / (1 - s)^2, by central differences.
            let h = 1e-7 * (1.0 - s).min(s);
            assert_close(
                diff(|x| alpha(kappa, x), s, h),
                kappa / ((1.0 - s) * (1.0 - s)),
                1e-6,
                &format!("kappa {kappa}: alpha' at {s}"),
            );
            last = a;
        }
        assert!(
            alpha(kappa, 1.0 - 1e-12) > 1e10 * kappa.min(1.0),
            "unbounded at 1"
        );
    }
    for s in [0.0, 0.3, 0.9, 0.999] {
        assert_close(
            alpha(1.0, s),
            1.0 / (1.0 - s),
            1e-14,
            "kappa = 1 is 1/(1 - s)",
        );
    }
}

/// `w1` inside (-1, 1) exactly when e is inside eq. 14's band, for the
/// symmetric and an asymmetric band.
#[test]
fn the_first_funnel_is_the_prescribed_band() {
    for p in [FunnelParams::default(), other(3)] {
        let t = 0.07;
        let psi = psi_of(&p, 1).eval(t).psi;
        for (v, inside) in [
            (-p.delta_l * (1.0 + 1e-9), false),
            (-p.delta_l * (1.0 - 1e-9), true),
            (0.0, true),
            (p.delta_u * (1.0 - 1e-9), true),
            (p.delta_u * (1.0 + 1e-9), false),
        ] {
            let (w1, _) = funnel_variables(
                v * psi,
                0.0,
                psi,
                -1.0,
                (p.delta_l, p.delta_u),
                p.lambda,
                p.alpha_shape,
            );
            assert_eq!(w1.abs() < 1.0, inside, "v = {v}: w1 = {w1}");
        }
    }
}

/// Along the closed-loop motion (model exact, any disturbance d):
/// `q'' = -k alpha(w2^2) w2 + d`, and `w1' = lambda (w2 - alpha(w1^2) w1) -
/// (psi'/psi) w1` by central differences of `w1` formed from q, q', q_d.
#[test]
fn closed_loop_identities_hold_along_the_motion() {
    let four = SinusoidalTrajectory::new(
        vec![0.3, -0.5, 0.8, 0.1],
        vec![0.4, 0.3, -0.5, 0.7],
        vec![0.5, 1.1, 0.7, 1.9],
        vec![0.0, 0.4, -1.0, 2.0],
    )
    .unwrap();
    let cases: Vec<(Arc<SerialChain>, Box<dyn JointTrajectory>)> = vec![
        (default_arm(), Box::new(paper_reference())),
        (Arc::new(asymmetric_chain()), Box::new(four)),
    ];
    for (case, (chain, reference)) in cases.into_iter().enumerate() {
        let n = chain.dof();
        let mut params = vec![other(n)];
        if n == 3 {
            params.push(FunnelParams::default());
        }
        for (pk, p) in params.into_iter().enumerate() {
            let mut ctrl = Funnel::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(900 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                let (q, qd) = inside(&mut rng, &p, t, &r);
                let d = if k % 2 == 1 {
                    rng.vec(n, -3.0, 3.0)
                } else {
                    vec![0.0; n]
                };
                let tau = ctrl.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
                let qdd = plant_acceleration(&chain, &q, &qd, &tau, &d);
                let w: Vec<(f64, f64)> = (0..n)
                    .map(|i| by_hand(&p, i, t, q[i] - r.q[i], qd[i] - r.qd[i]))
                    .collect();
                for i in 0..n {
                    let what = format!("case {case} params {pk} state {k} joint {i}");
                    assert_close(ctrl.signal(0)[i], w[i].0, 1e-12, &format!("{what}: w1"));
                    assert_close(ctrl.signal(1)[i], w[i].1, 1e-12, &format!("{what}: w2"));
                    let gain = alpha(p.alpha_shape, w[i].1 * w[i].1);
                    assert_close(ctrl.signal(2)[i], gain, 1e-12, &format!("{what}: gain"));
                    assert_close(
                        qdd[i],
                        -p.k * gain * w[i].1 + d[i],
                        1e-9,
                        &format!("{what}: q''"),
                    );
                }
                // w1 along the motion through (q, q', q''), by central differences.
                let h = 1e-6;
                let w1_at = |sign: f64| -> Vec<f64> {
                    let tt = t + sign * h;
                    let rr = reference.eval(tt).unwrap();
                    let qq = add(&add(&q, &qd, sign * h), &qdd, 0.5 * h * h);
                    (0..n)
                        .map(|i| by_hand(&p, i, tt, qq[i] - rr.q[i], 0.0).0)
                        .collect()
                };
                let (plus, minus) = (w1_at(1.0), w1_at(-1.0));
                for i in 0..n {
                    let x = psi_of(&p, i).eval(t);
                    let (w1, w2) = w[i];
                    let expected =
                        p.lambda * (w2 - alpha(p.alpha_shape, w1 * w1) * w1) - x.dpsi / x.psi * w1;
                    assert_close(
                        (plus[i] - minus[i]) / (2.0 * h),
                        expected,
                        1e-6,
                        &format!("case {case} params {pk} state {k} joint {i}: w1'"),
                    );
                }
            }
        }
    }
}

// ----------------------------------------------------------------- (b) exits

#[test]
fn either_funnel_left_is_an_envelope_exit_naming_it() {
    let p = FunnelParams::default();
    let mut c = Funnel::new(default_arm(), p.clone()).unwrap();
    let r = paper_reference().eval(0.5).unwrap();
    let psi = psi_of(&p, 1).eval(0.5).psi;
    // The first funnel (the prescribed band): e just past delta_u psi.
    let mut q = r.q.clone();
    q[1] += 1.000001 * psi;
    match c.torque(0.5, &q, &r.qd, &r.q, &r.qd, &r.qdd) {
        Err(Error::EnvelopeExit {
            joint, v, delta_u, ..
        }) => {
            assert_eq!((joint, delta_u), (2, p.delta_u));
            assert!(v > 1.0);
        }
        other => panic!("expected the first funnel's exit, got {other:?}"),
    }
    // The second: e inside, e' so large that w2 > 1.
    let mut qd = r.qd.clone();
    qd[2] += 2.0 * p.lambda * psi_of(&p, 2).eval(0.5).psi;
    match c.torque(0.5, &r.q, &qd, &r.q, &r.qd, &r.qdd) {
        Err(Error::EnvelopeExit {
            joint,
            v,
            e,
            psi,
            delta_l,
            delta_u,
            ..
        }) => {
            assert_eq!((joint, delta_l, delta_u), (3, 1.0, 1.0));
            let (_, w2) = by_hand(&p, 2, 0.5, 0.0, qd[2] - r.qd[2]);
            assert_eq!(v, w2);
            assert_close(e, w2 * psi, 1e-15, "e = w2 psi");
        }
        other => panic!("expected the second funnel's exit, got {other:?}"),
    }
    // A NaN input is refused before the law.
    assert!(c
        .torque(0.5, &[f64::NAN; 3], &r.qd, &r.q, &r.qd, &r.qdd)
        .is_err());
}

/// The paper's start `e(0) = [0.2, -0.1, 0.15]`, `q'(0) = 0`: with the
/// source's `alpha(s) = 1/(1 - s)` joint 2 (`e/psi0 = -2/3`, `alpha w1 =
/// -1.2`) starts outside the second funnel whatever `lambda`'s value near
/// the default; the default shape 0.25 starts inside both.
#[test]
fn the_papers_start_needs_a_flatter_alpha() {
    let r = paper_reference().eval(0.0).unwrap();
    let q: Vec<f64> = (0..3).map(|i| r.q[i] + OFFSET[i]).collect();
    for lambda in [5.0, 20.0, 100.0] {
        let p = FunnelParams {
            alpha_shape: 1.0,
            lambda,
            ..FunnelParams::default()
        };
        let mut c = Funnel::new(default_arm(), p).unwrap();
        match c.torque(0.0, &q, &[0.0; 3], &r.q, &r.qd, &r.qdd) {
            Err(Error::EnvelopeExit { joint, v, .. }) => {
                assert_eq!(joint, 2);
                assert!(v < -1.0, "lambda {lambda}: w2(0) = {v}");
            }
            other => panic!("lambda {lambda}: expected joint 2's second funnel, got {other:?}"),
        }
    }
    // With e'(0) = 0 a start v0 is feasible exactly when |v0| (1 + kappa
    // v0^2 / (1 - v0^2)) < 1: for v0 = -2/3, kappa < 0.625. The reference's
    // own velocity adds phi e'(0) / lambda = 0.0077 on joint 2 at lambda =
    // 20 (alpha(w1^2) w1 = -1.2 with kappa = 1; w2(0) = -0.79 with 0.25).
    let at_rest = |kappa: f64| {
        let p = FunnelParams {
            alpha_shape: kappa,
            ..FunnelParams::default()
        };
        by_hand(&p, 1, 0.0, OFFSET[1], 0.0).1
    };
    assert_close(at_rest(1.0), -1.2, 1e-12, "alpha w1 with 1/(1 - s)");
    assert!(
        at_rest(0.625 - 1e-9) > -1.0 && at_rest(0.625 + 1e-9) < -1.0,
        "kappa < 0.625"
    );
    let p = FunnelParams::default();
    let drift = by_hand(&p, 1, 0.0, OFFSET[1], -r.qd[1]).1 - at_rest(p.alpha_shape);
    assert_close(drift, 0.0077, 5e-5, "phi e'(0) / lambda on joint 2");
    let mut c = Funnel::new(default_arm(), p.clone()).unwrap();
    c.torque(0.0, &q, &[0.0; 3], &r.q, &r.qd, &r.qdd).unwrap();
    assert_close(c.signal(1)[1], -0.79, 0.005, "w2(0) on joint 2");
    for i in 0..3 {
        let (w1, w2) = by_hand(&p, i, 0.0, OFFSET[i], -r.qd[i]);
        assert!(
            w1.abs() < 1.0 && w2.abs() < 1.0,
            "joint {}: ({w1}, {w2})",
            i + 1
        );
        assert_close(c.signal(1)[i], w2, 1e-12, "logged w2(0)");
    }
}

// --------------------------------------------------------------- (c) refusals

fn refused(r: prescribed::Result<()>, key: &str) {
    let e = r.expect_err(&format!("{key}: accepted"));
    assert_eq!(
        e.param_name(),
        Some(key),
        "refusal names the parameter: {e}"
    );
}

#[test]
fn bad_parameters_are_refused_naming_the_key() {
    let arm = default_arm();
    let f = |g: fn(&mut FunnelParams)| {
        let mut p = FunnelParams::default();
        g(&mut p);
        Funnel::new(arm.clone(), p).map(|_| ())
    };
    refused(f(|p| p.k = 0.0), "k");
    refused(f(|p| p.k = f64::NAN), "k");
    refused(f(|p| p.lambda = -1.0), "lambda");
    refused(f(|p| p.alpha_shape = 0.0), "alpha_shape");
    refused(f(|p| p.alpha_shape = f64::INFINITY), "alpha_shape");
    refused(f(|p| p.delta_l = 0.0), "delta_l");
    refused(f(|p| p.delta_u = -1.0), "delta_u");
    refused(f(|p| p.mu = 0.0), "mu");
    refused(f(|p| p.psi0 = vec![0.3; 4]), "psi0");
    refused(f(|p| p.psi_inf[1] = 0.0), "psi_inf[1]");
    refused(f(|p| p.psi0[0] = 0.004), "psi0[0]");
    assert!(
        toml::from_str::<FunnelParams>("gamma = 1.0").is_err(),
        "unknown key"
    );
    assert!(
        toml::from_str::<FunnelParams>("psi0 = 0.3").is_err(),
        "a list key given a number"
    );
    let p: FunnelParams = toml::from_str("k = 7.0").unwrap();
    assert_eq!(
        p,
        FunnelParams {
            k: 7.0,
            ..FunnelParams::default()
        }
    );
    let text = toml::to_string(&FunnelParams::default()).unwrap();
    assert_eq!(
        toml::from_str::<FunnelParams>(&text).unwrap(),
        FunnelParams::default()
    );
    assert_eq!(Funnel::NAME, "funnel");
    let c = Funnel::new(arm.clone(), FunnelParams::default()).unwrap();
    assert!(c.state().is_empty(), "stateless");
    let mut sig = vec![0.0; 9];
    c.signals_into(&mut sig);
    assert_eq!(
        sig,
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0],
        "fresh signals"
    );
}

// ------------------------------------------------------------ (d) closed loop

fn episode(
    plant_chain: SerialChain,
    effects: EffectsConfig,
    c: &mut dyn Controller,
    steps: usize,
) -> (EpisodeLog, Outcome) {
    let reference = paper_reference();
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + OFFSET[i]).collect();
    let mut plant = RigidPlant::new(
        plant_chain,
        PlantEffects::new(effects, 3).unwrap(),
        &q0,
        &[0.0; 3],
    )
    .unwrap();
    run(c, &mut plant, &reference, 0.001, steps).unwrap()
}

/// Measured (this commit): nominal, max |w1| 0.698, |w2| 0.792, |e| after 2
/// s below 3.317e-6, 2.667e-6, 2.430e-6 rad; uncertain, 0.709, 0.792 and
/// 1.872e-4, 2.467e-4, 4.812e-4 rad.
///
/// The paper's experiment on the RK4 arm, 20 s at 1 ms: on the nominal plant
/// and on the paper's uncertain one (links 1.3 times heavier, friction,
/// disturbance) the run completes with `|w1| < 1` (inside psi) and `|w2| <
/// 1` at every step; on the nominal plant the error after the 2 s
/// transient is below psi_inf / 100.
#[test]
fn the_funnel_keeps_psi_on_the_papers_arm() {
    let arm = default_arm();
    let p = FunnelParams::default();
    for (label, chain, effects) in [
        ("nominal", (*arm).clone(), EffectsConfig::none()),
        (
            "uncertain",
            arm.scaled(1.3).unwrap(),
            EffectsConfig::default(),
        ),
    ] {
        let mut c = Funnel::new(arm.clone(), p.clone()).unwrap();
        let (log, outcome) = episode(chain, effects, &mut c, 20_000);
        assert_eq!(outcome, Outcome::Completed, "{label}");
        let (mut w_max, mut late) = ([0.0f64; 2], [0.0f64; 3]);
        for (k, &t) in log.t.iter().enumerate() {
            for i in 0..3 {
                w_max[0] = w_max[0].max(log.signals[k][i].abs());
                w_max[1] = w_max[1].max(log.signals[k][3 + i].abs());
                let e = log.q[k][i] - log.q_ref[k][i];
                let psi = c.performance(i).eval(t).psi;
                assert!(e.abs() < psi, "{label} joint {} left psi at t = {t}", i + 1);
                if t >= 2.0 {
                    late[i] = late[i].max(e.abs());
                }
            }
        }
        println!(
            "funnel, {label}: max |w1|, |w2| = {w_max:.3?}; max |e| after 2 s [{:.3e}, {:.3e}, {:.3e}]",
            late[0], late[1], late[2]
        );
        assert!(w_max[0] < 1.0 && w_max[1] < 1.0, "{label}: {w_max:?}");
        if label == "nominal" {
            for i in 0..3 {
                assert!(
                    late[i] < p.psi_inf[i] / 100.0,
                    "nominal joint {}: {}",
                    i + 1,
                    late[i]
                );
            }
        }
    }
}
