//! The baselines (`ctc`, `itsmc_sta`, `bl_smc`, `ppc`, `asta_stp`): (a) the
//! closed-loop identity each promises, by central differences of its
//! surface along the closed-loop motion (independent of the controller's
//! closed forms); `ppc`'s transformation, its inverse and slope, and its
//! law; `itsmc_sta` matched to PP-ITSMC in e-units against PP-ITSMC itself;
//! (b) the discrete-time convention and the adaptive gains, computed by
//! hand; (c) parameter and state refusals, each naming what was wrong; (d) a
//! failed step changes nothing; (e) a property test: finite inputs never
//! panic and never give a NaN torque.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use crate::common;
use std::sync::Arc;

use common::{add, assert_close, asymmetric_chain, Sampler};
use nalgebra::DVector;
use prescribed::control::bl_smc::sat;
use prescribed::control::itsmc_sta::Matching;
use prescribed::control::ppc::{transformed, transformed_slope};
use prescribed::control::{
    sgn, sig, AstaStp, AstaStpParams, BlSmc, BlSmcParams, Controller, Ctc, CtcParams, ItsmcSta,
    ItsmcStaParams, PpItsmc, PpItsmcParams, Ppc, PpcParams,
};
use prescribed::model::SerialChain;
use prescribed::performance::PerformanceFunction;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{
    IkTrajectory, JointReference, JointTrajectory, PaperPath, SinusoidalTrajectory,
};
use prescribed::Error;
use proptest::prelude::*;

// ---------------------------------------------------------------- set-up

fn default_arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn paper_reference() -> IkTrajectory {
    IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap()
}

fn four_joint_reference() -> SinusoidalTrajectory {
    SinusoidalTrajectory::new(
        vec![0.3, -0.5, 0.8, 0.1],
        vec![0.4, 0.3, -0.5, 0.7],
        vec![0.5, 1.1, 0.7, 1.9],
        vec![0.0, 0.4, -1.0, 2.0],
    )
    .unwrap()
}

/// The two test cases of every identity: the default arm on the paper's path
/// and the asymmetric 4-joint chain on sines.
fn arms() -> Vec<(Arc<SerialChain>, Box<dyn JointTrajectory>)> {
    vec![
        (default_arm(), Box::new(paper_reference())),
        (
            Arc::new(asymmetric_chain()),
            Box::new(four_joint_reference()),
        ),
    ]
}

/// The plant's acceleration with the nominal model exact: `M^-1 (tau - bias) + d`.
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

/// One sampled closed-loop instant: the state, the reference, the torque the
/// controller gave, and the acceleration it causes (with disturbance `d`).
struct Instant {
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    d: Vec<f64>,
}

fn instant(
    chain: &SerialChain,
    ctrl: &mut dyn Controller,
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    r: &JointReference,
    d: Vec<f64>,
) -> Instant {
    let tau = ctrl.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
    assert!(tau.iter().all(|x| x.is_finite()));
    let qdd = plant_acceleration(chain, &q, &qd, &tau, &d);
    Instant { t, q, qd, qdd, d }
}

/// The central difference in time of `f(t, q, q', reference, dt)` along the
/// motion through `x` (q and q' advanced with the plant's acceleration to
/// second order; `dt` = +-h, for the integrals).
fn along_motion(
    x: &Instant,
    reference: &dyn JointTrajectory,
    f: impl Fn(f64, &[f64], &[f64], &JointReference, f64) -> Vec<f64>,
) -> Vec<f64> {
    along_motion_h(x, reference, 1e-6, f)
}

/// [`along_motion`] with step `h`.
fn along_motion_h(
    x: &Instant,
    reference: &dyn JointTrajectory,
    h: f64,
    f: impl Fn(f64, &[f64], &[f64], &JointReference, f64) -> Vec<f64>,
) -> Vec<f64> {
    let at = |sign: f64| {
        let tt = x.t + sign * h;
        let rr = reference.eval(tt).unwrap();
        let qq = add(&add(&x.q, &x.qd, sign * h), &x.qdd, 0.5 * h * h);
        let vv = add(&x.qd, &x.qdd, sign * h);
        f(tt, &qq, &vv, &rr, sign * h)
    };
    let (p, m) = (at(1.0), at(-1.0));
    p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect()
}

fn errors(q: &[f64], qd: &[f64], r: &JointReference) -> (Vec<f64>, Vec<f64>) {
    (
        q.iter().zip(&r.q).map(|(a, b)| a - b).collect(),
        qd.iter().zip(&r.qd).map(|(a, b)| a - b).collect(),
    )
}

/// A state near the reference: errors up to `spread` rad and `3 spread` rad/s.
fn near(rng: &mut Sampler, r: &JointReference, spread: f64) -> (Vec<f64>, Vec<f64>) {
    let n = r.q.len();
    (
        add(&r.q, &rng.vec(n, -spread, spread), 1.0),
        add(&r.qd, &rng.vec(n, -3.0 * spread, 3.0 * spread), 1.0),
    )
}

fn header(has_prev: bool, t_prev: f64, blocks: &[&[f64]]) -> Vec<f64> {
    let mut s = vec![if has_prev { 1.0 } else { 0.0 }, t_prev];
    for b in blocks {
        s.extend_from_slice(b);
    }
    s
}

// ------------------------------------------------- (a) closed-loop identities

/// CTC: with the model exact, `y = e' + Kd e + Kp integral(e) + Ki
/// integral(integral(e))` is constant along the motion, i.e. `e'' + Kd e' +
/// Kp e + Ki integral(e) = 0`.
#[test]
fn ctc_error_obeys_the_linear_pid_ode_with_the_exact_model() {
    let params = [
        CtcParams::default(),
        CtcParams {
            kp: 55.0,
            kd: 9.0,
            ki: 30.0,
        },
        CtcParams {
            kp: 80.0,
            kd: 12.0,
            ki: 0.0,
        },
    ];
    for (case, (chain, reference)) in arms().into_iter().enumerate() {
        let n = chain.dof();
        for (pk, p) in params.iter().enumerate() {
            let mut ctrl = Ctc::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(100 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                let (q, qd) = near(&mut rng, &r, 0.3);
                let integral = rng.vec(n, -0.2, 0.2);
                ctrl.set_state(&header(false, 0.0, &[&integral, &vec![0.0; n]]))
                    .unwrap();
                let x = instant(&chain, &mut ctrl, t, q, qd, &r, vec![0.0; n]);
                assert_eq!(ctrl.error_integral(), &integral[..]);
                let (e, _) = errors(&x.q, &x.qd, &r);
                let second = vec![0.0; n]; // integral(integral(e)) at t, any value
                let dy = along_motion(&x, reference.as_ref(), |_, qq, vv, rr, dt| {
                    let (ee, dee) = errors(qq, vv, rr);
                    (0..n)
                        .map(|i| {
                            let int_e = integral[i] + e[i] * dt;
                            let int_int_e = second[i] + integral[i] * dt;
                            dee[i] + p.kd * ee[i] + p.kp * int_e + p.ki * int_int_e
                        })
                        .collect()
                });
                for i in 0..n {
                    assert_close(
                        dy[i],
                        0.0,
                        1e-6,
                        &format!("case {case} params {pk} state {k} joint {i}: CTC y'"),
                    );
                }
            }
        }
    }
}

fn other_sta(n: usize) -> ItsmcStaParams {
    ItsmcStaParams {
        kp: 7.0,
        ki1: 0.5,
        ki2: 0.3,
        w: 0.7,
        eta: 4.0,
        delta_s: 0.05,
        alpha10: 3.0,
        alpha20: 2.0,
        alpha30: 5.0,
        alpha40: 8.0,
        phi0: vec![0.7; n],
        matched: Matching::None,
        psi_inf: vec![0.01; n],
        delta_l: 1.0,
        delta_u: 1.0,
    }
}

/// ITSMC-STA's gains in e-units `(ki2, alpha10, alpha30, delta_s)` of joint
/// `i`, by hand from the matching's definition (`xi_c = 2 / ((delta_l +
/// delta_u) psi_inf)`).
fn sta_effective(p: &ItsmcStaParams, i: usize) -> (f64, f64, f64, f64) {
    let xi = 2.0 / ((p.delta_l + p.delta_u) * p.psi_inf[i]);
    match p.matched {
        Matching::None => (p.ki2, p.alpha10, p.alpha30, p.delta_s),
        Matching::DeadBand => (p.ki2, p.alpha10, p.alpha30, p.delta_s / xi),
        Matching::All => (
            p.ki2 * xi.powf(p.w - 1.0),
            p.alpha10 / xi.sqrt(),
            p.alpha30 / xi,
            p.delta_s / xi,
        ),
    }
}

/// ITSMC-STA: `s' = d - u_ar` (PP-ITSMC's eq. 25 with pi1 = e, xi = 1).
#[test]
fn itsmc_sta_closed_loop_gives_s_dot_equal_d_minus_u_ar() {
    for (case, (chain, reference)) in arms().into_iter().enumerate() {
        let n = chain.dof();
        let mut cases = vec![other_sta(n)];
        if n == 3 {
            cases.push(ItsmcStaParams::default());
        }
        for (pk, p) in cases.into_iter().enumerate() {
            let mut ctrl = ItsmcSta::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(200 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                let (q, qd) = near(&mut rng, &r, 0.3);
                let i_s = rng.vec(n, -0.5, 0.5);
                let i_r = rng.vec(n, -5.0, 5.0);
                let phi = rng.vec(n, 0.2, 3.0);
                let z = vec![0.0; n];
                ctrl.set_state(&header(false, 0.0, &[&i_s, &i_r, &phi, &z, &z, &z]))
                    .unwrap();
                let d = rng.vec(n, -3.0, 3.0);
                let x = instant(&chain, &mut ctrl, t, q, qd, &r, d);
                let (e, de) = errors(&x.q, &x.qd, &r);
                let f: Vec<f64> = (0..n)
                    .map(|i| p.ki1 * e[i] + sta_effective(&p, i).0 * sig(de[i], p.w))
                    .collect();
                let s: Vec<f64> = (0..n).map(|i| p.kp * e[i] + i_s[i] + de[i]).collect();
                assert_eq!(ctrl.signal(0), &s[..], "state {k}: logged s");
                assert_eq!(ctrl.signal(1), &phi[..], "state {k}: logged phi");
                let ds = along_motion(&x, reference.as_ref(), |_, qq, vv, rr, dt| {
                    let (ee, dee) = errors(qq, vv, rr);
                    (0..n)
                        .map(|i| p.kp * ee[i] + i_s[i] + f[i] * dt + dee[i])
                        .collect()
                });
                for i in 0..n {
                    let u_ar = sta_effective(&p, i).1 * phi[i].sqrt() * sig(s[i], 0.5)
                        + p.alpha20 * phi[i] * s[i]
                        + i_r[i];
                    assert_close(
                        ds[i],
                        x.d[i] - u_ar,
                        1e-7,
                        &format!("case {case} params {pk} state {k} joint {i}: s' vs d - u_ar"),
                    );
                }
            }
        }
    }
}

/// ITSMC-STA matched to PP-ITSMC (`matched = "all"`, Table I's numbers in
/// both) is PP-ITSMC's law at the band's centre once psi has settled:
/// driven with the same inputs (a closed loop on the nominal RK4 arm under
/// PP-ITSMC from t = 10 s, where psi'/psi ~ 1e-41, from errors of 1e-5 rad,
/// |v| <= 2e-3, so that |s_pp| starts above delta_s and phi adapts),
/// `s_pp = xi_c s_e` with `xi_c = 200`, phi is the same at every step (the
/// same dead-band decisions), and the commanded accelerations agree once
/// the `[s]^(1/2)` term's amplification of the difference of s is taken
/// out, to O(v^2) relative (v, and e'/(Kp psi), are the neglected orders);
/// with nothing matched (`matched = "none"`, delta_s read in e-units) phi
/// stays where PP-ITSMC's grows.
///
/// Measured (this commit): |v| <= 2e-3, |u| <= 1.66e-3; s to 1.33e-6 of its
/// terms, the accelerations to 3.78e-6; PP-ITSMC's phi (and the matched
/// one) adapts from 1 to 1.42.
#[test]
fn itsmc_sta_matched_in_e_units_is_pp_itsmc_at_the_band_centre() {
    let arm = default_arm();
    let reference = paper_reference();
    let pp_p = PpItsmcParams::default();
    let sta_p = ItsmcStaParams::default();
    assert_eq!(
        (
            sta_p.kp,
            sta_p.ki1,
            sta_p.ki2,
            sta_p.w,
            sta_p.eta,
            sta_p.delta_s
        ),
        (pp_p.kp, pp_p.ki1, pp_p.ki2, pp_p.w, pp_p.eta, pp_p.delta_s)
    );
    assert_eq!(
        (sta_p.alpha10, sta_p.alpha20, sta_p.alpha30, sta_p.alpha40),
        (pp_p.alpha10, pp_p.alpha20, pp_p.alpha30, pp_p.alpha40)
    );
    assert_eq!((&sta_p.psi_inf, &sta_p.phi0), (&pp_p.psi_inf, &pp_p.phi0));
    let xi_c = 2.0 / ((pp_p.delta_l + pp_p.delta_u) * pp_p.psi_inf[0]);
    assert_eq!(xi_c, 200.0);
    let mut pp = PpItsmc::new(arm.clone(), pp_p).unwrap();
    let mut sta = ItsmcSta::new(arm.clone(), sta_p.clone()).unwrap();
    let mut own = ItsmcSta::new(
        arm.clone(),
        ItsmcStaParams {
            matched: Matching::None,
            ..sta_p
        },
    )
    .unwrap();
    let (t0, dt) = (10.0, 0.001);
    let r0 = reference.eval(t0).unwrap();
    let q0 = add(&r0.q, &[1e-5, -1e-5, 5e-6], 1.0);
    let mut plant = RigidPlant::new(
        (*arm).clone(),
        PlantEffects::new(EffectsConfig::none(), 3).unwrap(),
        &q0,
        &r0.qd,
    )
    .unwrap();
    let (mut worst_s, mut worst_tau, mut moved, mut lags_own) = (0.0f64, 0.0f64, 0, false);
    let (mut v_max, mut u_max) = (0.0f64, 0.0f64);
    let (mut seen_s, mut seen_a) = ([0.0f64; 3], [0.0f64; 3]);
    for k in 0..2000 {
        let t = t0 + k as f64 * dt;
        let r = reference.eval(t).unwrap();
        let (q, qd) = (plant.q.clone(), plant.qd.clone());
        let tau_pp = pp.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let tau_sta = sta.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        own.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let (s_pp, s_e) = (pp.signal(0), sta.signal(0));
        let (phi_pp, phi_e) = (pp.signal(5), sta.signal(1));
        // The commanded accelerations (the model is exact).
        let z = [0.0; 3];
        let a_pp = plant_acceleration(&arm, &q, &qd, &tau_pp, &z);
        let a_sta = plant_acceleration(&arm, &q, &qd, &tau_sta, &z);

        let i_s = pp.state()[2..5].to_vec();
        for i in 0..3 {
            let v = pp.signal(2)[i];
            assert!(
                v.abs() < 5e-3,
                "step {k} joint {i}: v = {v} (not near the centre)"
            );
            v_max = v_max.max(v.abs());
            // The velocity on the same scale: e' / (Kp psi_inf).
            u_max = u_max.max((qd[i] - r.qd[i]).abs() / (20.0 * 0.005));
            // s is a sum of terms that cancel as it slides, and its integral
            // keeps what it integrated: relative to the largest terms so far.
            let terms = pp.signal(4)[i] * (20.0 * (q[i] - r.q[i]).abs() + (qd[i] - r.qd[i]).abs())
                + i_s[i].abs();
            seen_s[i] = seen_s[i].max(terms);
            worst_s = worst_s.max((s_pp[i] - xi_c * s_e[i]).abs() / seen_s[i]);
            assert_eq!(phi_pp[i], phi_e[i], "step {k} joint {i}: phi");
            if phi_pp[i] > 1.0 {
                moved += 1;
            }
            // The one difference not O(v^2): u_ar's [s]^(1/2) term, whose
            // slope 1/(2 sqrt|s|) amplifies the O(v^2) difference of s as s
            // slides near 0; it is computed here and taken out.
            let d_sqrt = sta.signal(2)[i] * (sig(s_pp[i] / xi_c, 0.5) - sig(s_e[i], 0.5));
            // Relative to the size of the terms of ITSMC-STA's feedback
            // (which cancel as s slides).
            let (e, de) = (q[i] - r.q[i], qd[i] - r.qd[i]);
            let g = (sta.signal(2)[i], sta.signal(3)[i]);
            let terms = 20.0 * de.abs()
                + 0.02 * e.abs()
                + sta.surface(i).ki2 * de.abs().sqrt()
                + g.0 * s_e[i].abs().sqrt()
                + g.1 * s_e[i].abs()
                + sta.state()[5 + i].abs();
            // The integrals keep what they integrated: relative to the
            // largest terms so far.
            seen_a[i] = seen_a[i].max(terms);
            worst_tau = worst_tau.max((a_pp[i] - a_sta[i] + d_sqrt).abs() / seen_a[i]);
            lags_own |= own.signal(1)[i] < phi_pp[i];
        }
        plant.step(&tau_pp, dt).unwrap();
    }
    println!(
        "matched ITSMC-STA vs PP-ITSMC: max |v| {v_max:.2e}, |u| {u_max:.2e}; max rel. |s_pp - xi_c s_e| \
         {worst_s:.2e}, feedback acceleration (its sqrt term's part taken out) {worst_tau:.2e}"
    );
    // The linearisation's first neglected terms: pi1 = artanh(v) = v (1 +
    // v^2/3 + ...), xi = (1/psi) / (1 - v^2), sqrt(xi), xi' theta1 / xi ~ 2 v
    // u: each O(v^2 + u^2) relative.
    let bound = 4.0 * (v_max * v_max + u_max * u_max);
    assert!(
        worst_s < bound,
        "s_pp vs xi_c s_e: {worst_s:e} (bound {bound:e})"
    );
    assert!(
        worst_tau < bound,
        "feedback accelerations: {worst_tau:e} (bound {bound:e})"
    );
    assert!(
        moved > 0,
        "phi adapted somewhere in the run (the dead band was tested)"
    );
    assert!(
        lags_own,
        "with delta_s read in e-units (200 times wider) phi stays where PP-ITSMC's grows"
    );
}

/// BL-SMC: `s' = d - k sat(s / Phi)`, inside and outside the layer.
#[test]
fn bl_smc_closed_loop_gives_s_dot_equal_d_minus_k_sat() {
    let params = [
        BlSmcParams::default(),
        BlSmcParams {
            lambda: 6.0,
            k: 4.0,
            boundary_layer: 0.8,
        },
    ];
    let (mut inside, mut outside) = (0, 0);
    for (case, (chain, reference)) in arms().into_iter().enumerate() {
        let n = chain.dof();
        for (pk, p) in params.iter().enumerate() {
            let mut ctrl = BlSmc::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(300 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                // Half the states near the surface, so that the layer is visited.
                let spread = if k % 2 == 0 { 0.3 } else { 0.01 };
                let (q, qd) = near(&mut rng, &r, spread);
                let d = rng.vec(n, -3.0, 3.0);
                let x = instant(&chain, &mut ctrl, t, q, qd, &r, d);
                let (e, de) = errors(&x.q, &x.qd, &r);
                let s: Vec<f64> = (0..n).map(|i| de[i] + p.lambda * e[i]).collect();
                assert_eq!(ctrl.sliding_variable(), &s[..]);
                let ds = along_motion(&x, reference.as_ref(), |_, qq, vv, rr, _| {
                    let (ee, dee) = errors(qq, vv, rr);
                    (0..n).map(|i| dee[i] + p.lambda * ee[i]).collect()
                });
                for i in 0..n {
                    let ratio = s[i] / p.boundary_layer;
                    if ratio.abs() <= 1.0 {
                        inside += 1;
                    } else {
                        outside += 1;
                    }
                    let expected = x.d[i] - p.k * ratio.clamp(-1.0, 1.0);
                    assert_close(
                        ds[i],
                        expected,
                        1e-7,
                        &format!("case {case} params {pk} state {k} joint {i}: BL-SMC s'"),
                    );
                }
            }
        }
    }
    assert!(
        inside > 20 && outside > 20,
        "both regimes visited: {inside} inside, {outside} outside the layer"
    );
}

#[test]
fn sat_is_the_identity_inside_the_layer_and_the_sign_outside() {
    for x in [-0.999, -0.3, 0.0, 0.25, 1.0, -1.0] {
        assert_eq!(sat(x), x);
    }
    for x in [1.0001, 3.0, 1e9] {
        assert_eq!(sat(x), 1.0);
        assert_eq!(sat(-x), -1.0);
    }
}

fn other_ppc(n: usize) -> PpcParams {
    PpcParams {
        k1: 3.0,
        k2: 25.0,
        delta_l: 0.5,
        delta_u: 2.0,
        mu: 3.0,
        psi0: (0..n).map(|i| 0.4 + 0.05 * i as f64).collect(),
        psi_inf: (0..n).map(|i| 0.01 + 0.002 * i as f64).collect(),
        rho2_0: (0..n).map(|i| 6.0 + i as f64).collect(),
        rho2_inf: (0..n).map(|i| 0.3 + 0.1 * i as f64).collect(),
        mu2: 2.0,
    }
}

/// `T(eps) = (hi e^eps - lo) / (1 + e^eps)`, the source's smooth strictly
/// increasing bijection `R -> (-lo, hi)` whose inverse `ppc` applies.
fn t_forward(eps: f64, lo: f64, hi: f64) -> f64 {
    (hi * eps.exp() - lo) / (1.0 + eps.exp())
}

/// The transformation is the inverse of `T`, its slope is its derivative
/// (central differences), it is strictly increasing and unbounded at both
/// ends, and it is undefined (`None`) outside and at the band's edges.
#[test]
fn ppc_transformation_inverts_t_and_its_slope_is_its_derivative() {
    for (lo, hi) in [(1.0, 1.0), (0.5, 2.0), (3.0, 0.25)] {
        for k in -40..=40 {
            let eps = 0.25 * k as f64;
            let x = t_forward(eps, lo, hi);
            assert!(x > -lo && x < hi);
            assert_close(
                transformed(x, lo, hi).unwrap(),
                eps,
                1e-9,
                &format!("T^-1(T({eps}))"),
            );
        }
        let mut last = f64::NEG_INFINITY;
        for k in 1..200 {
            let x = -lo + (lo + hi) * k as f64 / 200.0;
            let y = transformed(x, lo, hi).unwrap();
            assert!(y > last, "increasing at {x}");
            last = y;
            let h = 1e-6 * (lo + hi);
            let fd = common::diff(|z| transformed(z, lo, hi).unwrap(), x, h);
            assert_close(
                fd,
                transformed_slope(x, lo, hi),
                1e-6,
                &format!("slope at {x}"),
            );
        }
        assert!(transformed(hi * (1.0 - 1e-12), lo, hi).unwrap() > 20.0);
        assert!(transformed(-lo * (1.0 - 1e-12), lo, hi).unwrap() < -20.0);
        for x in [-lo, hi, -lo - 1e-9, hi + 1.0, f64::NAN] {
            assert_eq!(transformed(x, lo, hi), None, "{x}");
        }
    }
    // Table I's band: 2 artanh.
    for x in [-0.9, -0.3, 0.0, 0.5, 0.99] {
        assert_close(
            transformed(x, 1.0, 1.0).unwrap(),
            2.0 * f64::atanh(x),
            1e-14,
            "2 artanh",
        );
    }
}

/// One AF-PPC step by hand: `(xi1, eps1, alpha1, xi2, eps2, rho2)` and `a`.
fn ppc_by_hand(p: &PpcParams, i: usize, t: f64, e: f64, qd: f64) -> ([f64; 6], f64) {
    let psi = PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu)
        .unwrap()
        .eval(t)
        .psi;
    let rho2 = PerformanceFunction::new(p.rho2_0[i], p.rho2_inf[i], p.mu2)
        .unwrap()
        .eval(t)
        .psi;
    let xi1 = e / psi;
    let eps1 = ((p.delta_l + xi1) / (p.delta_u - xi1)).ln();
    let alpha1 = -p.k1 * eps1;
    let xi2 = (qd - alpha1) / rho2;
    let eps2 = ((1.0 + xi2) / (1.0 - xi2)).ln();
    ([xi1, eps1, alpha1, xi2, eps2, rho2], -p.k2 * eps2)
}

/// AF-PPC with the model exact and any disturbance d: the logged signals are
/// the law's, `q'' = -k2 eps2 + d` (the command is the transformed velocity
/// error times k2, nothing divided by the transformation's slope), and
/// along the motion `eps1' = slope(xi1) (e' psi - e psi') / psi^2` and
/// `eps2' = slope(xi2) ((q'' - alpha1') rho2 - (q' - alpha1) rho2') / rho2^2`
/// with `alpha1' = -k1 eps1'` (the derivatives the source's proof uses), by
/// central differences of eps1, eps2 formed from q, q', q_d.
#[test]
fn ppc_closed_loop_identities_hold_along_the_motion() {
    for (case, (chain, reference)) in arms().into_iter().enumerate() {
        let n = chain.dof();
        let mut cases = vec![other_ppc(n)];
        if n == 3 {
            cases.push(PpcParams::default());
        }
        for (pk, p) in cases.into_iter().enumerate() {
            let mut ctrl = Ppc::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(400 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                // xi1 and xi2 inside 90 % of their bands.
                let (mut q, mut qd) = (r.q.clone(), vec![0.0; n]);
                for i in 0..n {
                    let x = PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu)
                        .unwrap()
                        .eval(t);
                    let rho2 = PerformanceFunction::new(p.rho2_0[i], p.rho2_inf[i], p.mu2)
                        .unwrap()
                        .eval(t)
                        .psi;
                    let xi1 = rng.uniform(-0.9 * p.delta_l, 0.9 * p.delta_u);
                    q[i] += xi1 * x.psi;
                    let alpha1 = -p.k1 * transformed(xi1, p.delta_l, p.delta_u).unwrap();
                    qd[i] = alpha1 + rho2 * rng.uniform(-0.9, 0.9);
                }
                let d = if k % 2 == 1 {
                    rng.vec(n, -3.0, 3.0)
                } else {
                    vec![0.0; n]
                };
                let x = instant(&chain, &mut ctrl, t, q, qd, &r, d);
                let mut eps = (vec![0.0; n], vec![0.0; n]);
                for i in 0..n {
                    let (want, a) = ppc_by_hand(&p, i, t, x.q[i] - r.q[i], x.qd[i]);
                    let what = format!("case {case} params {pk} state {k} joint {i}");
                    for (b, w) in want.iter().enumerate() {
                        assert_close(ctrl.signal(b)[i], *w, 1e-12, &format!("{what}: signal {b}"));
                    }
                    assert_close(x.qdd[i], a + x.d[i], 1e-9, &format!("{what}: q''"));
                    eps.0[i] = want[1];
                    eps.1[i] = want[4];
                }
                // eps2 is steep along these states (rates up to ~3e4 /s, third
                // derivatives ~1e13): the central difference's h^2 error is
                // removed by Richardson's extrapolation, (4 D(h/2) - D(h)) / 3.
                let along = |sel: usize| {
                    let d = |h: f64| {
                        along_motion_h(&x, reference.as_ref(), h, |tt, qq, vv, rf, _| {
                            (0..n)
                                .map(|i| ppc_by_hand(&p, i, tt, qq[i] - rf.q[i], vv[i]).0[sel])
                                .collect()
                        })
                    };
                    let (coarse, fine) = (d(1e-6), d(5e-7));
                    (0..n)
                        .map(|i| (4.0 * fine[i] - coarse[i]) / 3.0)
                        .collect::<Vec<f64>>()
                };
                let (deps1, deps2) = (along(1), along(4));
                for i in 0..n {
                    let psi = PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu)
                        .unwrap()
                        .eval(t);
                    let rho = PerformanceFunction::new(p.rho2_0[i], p.rho2_inf[i], p.mu2)
                        .unwrap()
                        .eval(t);
                    let (e, de) = (x.q[i] - r.q[i], x.qd[i] - r.qd[i]);
                    let xi1 = e / psi.psi;
                    let want1 = transformed_slope(xi1, p.delta_l, p.delta_u)
                        * (de * psi.psi - e * psi.dpsi)
                        / (psi.psi * psi.psi);
                    let what = format!("case {case} params {pk} state {k} joint {i}");
                    assert_close(deps1[i], want1, 1e-6, &format!("{what}: eps1'"));
                    let alpha1 = -p.k1 * eps.0[i];
                    let dalpha1 = -p.k1 * want1;
                    let e2 = x.qd[i] - alpha1;
                    let xi2 = e2 / rho.psi;
                    let want2 = transformed_slope(xi2, 1.0, 1.0)
                        * ((x.qdd[i] - dalpha1) * rho.psi - e2 * rho.dpsi)
                        / (rho.psi * rho.psi);
                    assert_close(deps2[i], want2, 1e-6, &format!("{what}: eps2'"));
                }
            }
        }
    }
}

/// The command grows without bound as the velocity error nears its
/// envelope's edge (the approximation-free scheme's robustness), and its
/// sign opposes the error: `a = -k2 ln((1 + xi2)/(1 - xi2))`.
#[test]
fn ppc_command_is_unbounded_at_the_velocity_envelopes_edge() {
    let p = PpcParams::default();
    let mut c = Ppc::new(default_arm(), p.clone()).unwrap();
    let t = 3.0;
    let r = paper_reference().eval(t).unwrap();
    let rho2 = c.velocity_envelope(0).eval(t).psi;
    let mut last = 0.0;
    for k in 1..=12 {
        let xi2 = 1.0 - 10f64.powi(-k);
        // e = 0: alpha1 = -k1 ln(1) = 0, so q' = xi2 rho2.
        let qd = [xi2 * rho2, 0.0, 0.0];
        c.torque(t, &r.q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let eps2 = c.signal(4)[0];
        assert_close(eps2, 2.0 * xi2.atanh(), 1e-9, "eps2");
        assert!(eps2 > last, "grows");
        last = eps2;
    }
    assert!(last > 25.0, "unbounded: eps2 = {last} at 1 - 1e-12");
}

fn other_asta() -> AstaStpParams {
    AstaStpParams {
        lambda: 6.0,
        alpha0: 3.0,
        alpha_m: 0.5,
        omega: 7.0,
        gamma: 3.0,
        mu: 0.05,
        eps: 0.8,
        eta: 0.3,
    }
}

/// ASTA-STP: `s' = d - alpha [s]^(1/2) - nu`.
#[test]
fn asta_stp_closed_loop_is_the_super_twisting_algorithm_in_s() {
    for (case, (chain, reference)) in arms().into_iter().enumerate() {
        let n = chain.dof();
        for (pk, p) in [AstaStpParams::default(), other_asta()]
            .into_iter()
            .enumerate()
        {
            let mut ctrl = AstaStp::new(chain.clone(), p.clone()).unwrap();
            let mut rng = Sampler::new(500 + 10 * case as u64 + pk as u64);
            for k in 0..50 {
                let t = rng.uniform(0.0, 1.0);
                let r = reference.eval(t).unwrap();
                let (q, qd) = near(&mut rng, &r, 0.3);
                let alpha = rng.vec(n, 0.2, 20.0);
                let nu = rng.vec(n, -5.0, 5.0);
                let z = vec![0.0; n];
                ctrl.set_state(&header(false, 0.0, &[&alpha, &nu, &z, &z]))
                    .unwrap();
                let d = rng.vec(n, -3.0, 3.0);
                let x = instant(&chain, &mut ctrl, t, q, qd, &r, d);
                let (e, de) = errors(&x.q, &x.qd, &r);
                let s: Vec<f64> = (0..n).map(|i| de[i] + p.lambda * e[i]).collect();
                assert_eq!(ctrl.signal(0), &s[..]);
                assert_eq!(ctrl.signal(1), &alpha[..]);
                let ds = along_motion(&x, reference.as_ref(), |_, qq, vv, rr, _| {
                    let (ee, dee) = errors(qq, vv, rr);
                    (0..n).map(|i| dee[i] + p.lambda * ee[i]).collect()
                });
                for i in 0..n {
                    let expected = x.d[i] - alpha[i] * sig(s[i], 0.5) - nu[i];
                    assert_close(
                        ds[i],
                        expected,
                        1e-7,
                        &format!("case {case} params {pk} state {k} joint {i}: ASTA s'"),
                    );
                }
            }
        }
    }
}

// ------------------------------ (b) discrete-time convention, adaptive gains

struct Call {
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    r: JointReference,
}

fn calls(times: &[f64], spread: f64, seed: u64) -> Vec<Call> {
    let reference = paper_reference();
    let mut rng = Sampler::new(seed);
    times
        .iter()
        .map(|&t| {
            let r = reference.eval(t).unwrap();
            let (q, qd) = near(&mut rng, &r, spread);
            Call { t, q, qd, r }
        })
        .collect()
}

fn step(c: &mut dyn Controller, x: &Call) -> prescribed::Result<Vec<f64>> {
    c.torque(x.t, &x.q, &x.qd, &x.r.q, &x.r.qd, &x.r.qdd)
}

fn assert_state(got: &[f64], expected: &[f64], what: &str) {
    assert_eq!(got.len(), expected.len(), "{what}: state length");
    for (j, (a, b)) in got.iter().zip(expected).enumerate() {
        assert_close(*a, *b, 1e-13, &format!("{what}: state[{j}]"));
    }
}

/// The CTC integral after each call, by hand: forward Euler with the
/// previous call's error; the first call uses the initial integral.
#[test]
fn ctc_integral_follows_forward_euler_with_the_previous_error() {
    let times = [0.2, 0.213, 0.25, 0.2501, 0.31];
    let cs = calls(&times, 0.1, 61);
    let mut ctrl = Ctc::new(default_arm(), CtcParams::default()).unwrap();
    let i0 = vec![0.03, -0.02, 0.01];
    ctrl.set_state(&header(false, 0.0, &[&i0, &[0.0; 3]]))
        .unwrap();
    let (mut integral, mut e_prev) = (i0.clone(), vec![0.0; 3]);
    let mut t_prev: Option<f64> = None;
    for (k, c) in cs.iter().enumerate() {
        let dt = t_prev.map_or(0.0, |tp| c.t - tp);
        for i in 0..3 {
            integral[i] += e_prev[i] * dt;
        }
        step(&mut ctrl, c).unwrap();
        e_prev = errors(&c.q, &c.qd, &c.r).0;
        assert_state(
            &ctrl.state(),
            &header(true, c.t, &[&integral, &e_prev]),
            &format!("call {k}"),
        );
        t_prev = Some(c.t);
    }
}

/// ITSMC-STA's state after each call, by hand (PP-ITSMC's convention).
#[test]
fn itsmc_sta_state_follows_forward_euler_with_the_previous_integrands() {
    let p = other_sta(3);
    let times = [0.2, 0.213, 0.25, 0.2501, 0.31];
    let cs = calls(&times, 0.05, 62);
    let mut ctrl = ItsmcSta::new(default_arm(), p.clone()).unwrap();
    assert_eq!(
        ctrl.state(),
        header(
            false,
            0.0,
            &[&[0.0; 3], &[0.0; 3], &p.phi0, &[0.0; 3], &[0.0; 3], &[0.0; 3]]
        ),
        "initial state"
    );
    let n = 3;
    let (mut i_s, mut i_r, mut phi) = (vec![0.0; n], vec![0.0; n], p.phi0.clone());
    let (mut f_s, mut f_r, mut phi_rate) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut t_prev: Option<f64> = None;
    for (k, c) in cs.iter().enumerate() {
        let dt = t_prev.map_or(0.0, |tp| c.t - tp);
        for i in 0..n {
            i_s[i] += f_s[i] * dt;
            i_r[i] += f_r[i] * dt;
            phi[i] += phi_rate[i] * dt;
        }
        step(&mut ctrl, c).unwrap();
        let (e, de) = errors(&c.q, &c.qd, &c.r);
        for i in 0..n {
            let s = p.kp * e[i] + i_s[i] + de[i];
            f_s[i] = p.ki1 * e[i] + p.ki2 * sig(de[i], p.w);
            f_r[i] = p.alpha30 * phi[i] * sgn(s) + p.alpha40 * phi[i] * phi[i] * s;
            phi_rate[i] = if s.abs() >= p.delta_s { p.eta } else { 0.0 };
        }
        assert_state(
            &ctrl.state(),
            &header(true, c.t, &[&i_s, &i_r, &phi, &f_s, &f_r, &phi_rate]),
            &format!("call {k}"),
        );
        let g2: Vec<f64> = phi.iter().map(|x| p.alpha20 * x).collect();
        assert_eq!(ctrl.signal(3), &g2[..], "call {k}: alpha2");
        t_prev = Some(c.t);
    }
}

/// ASTA-STP's alpha and nu after each call, by hand; alpha falls inside the
/// band mu, grows outside it, and grows at eta at or below alpha_m.
#[test]
fn asta_stp_gains_follow_eq_10_and_decrease_inside_the_band() {
    let p = other_asta();
    let law_rate = p.omega * (0.5 * p.gamma).sqrt();
    assert_eq!(p.alpha_rate(2.0 * p.mu, 1.0), law_rate);
    assert_eq!(p.alpha_rate(-2.0 * p.mu, 1.0), law_rate);
    assert_eq!(p.alpha_rate(0.5 * p.mu, 1.0), -law_rate);
    assert_eq!(p.alpha_rate(p.mu, 1.0), 0.0, "sgn(0) = 0 at |s| = mu");
    assert_eq!(p.alpha_rate(0.0, p.alpha_m), p.eta, "at alpha_m: eta");
    assert_eq!(
        p.alpha_rate(5.0, 0.5 * p.alpha_m),
        p.eta,
        "below alpha_m: eta"
    );
    assert_eq!(p.beta(2.0), 2.0 * p.eps * 2.0);

    let times = [0.2, 0.213, 0.25, 0.2501, 0.31, 0.4, 0.42];
    // Alternate far from and on the surface: both signs of alpha' appear.
    let mut cs = calls(&times, 0.2, 63);
    for (k, c) in cs.iter_mut().enumerate() {
        if k % 2 == 1 {
            c.q = c.r.q.clone();
            c.qd = c.r.qd.clone();
        }
    }
    let mut ctrl = AstaStp::new(default_arm(), p.clone()).unwrap();
    let n = 3;
    let (mut alpha, mut nu) = (vec![p.alpha0; n], vec![0.0; n]);
    let (mut a_rate, mut nu_rate) = (vec![0.0; n], vec![0.0; n]);
    let (mut rose, mut fell) = (false, false);
    let mut t_prev: Option<f64> = None;
    for (k, c) in cs.iter().enumerate() {
        let dt = t_prev.map_or(0.0, |tp| c.t - tp);
        for i in 0..n {
            let before = alpha[i];
            alpha[i] += a_rate[i] * dt;
            nu[i] += nu_rate[i] * dt;
            rose |= alpha[i] > before;
            fell |= alpha[i] < before;
        }
        step(&mut ctrl, c).unwrap();
        let (e, de) = errors(&c.q, &c.qd, &c.r);
        for i in 0..n {
            let s = de[i] + p.lambda * e[i];
            a_rate[i] = if alpha[i] > p.alpha_m {
                law_rate * sgn(s.abs() - p.mu)
            } else {
                p.eta
            };
            nu_rate[i] = 2.0 * p.eps * alpha[i] * sgn(s);
        }
        assert_state(
            &ctrl.state(),
            &header(true, c.t, &[&alpha, &nu, &a_rate, &nu_rate]),
            &format!("call {k}"),
        );
        let beta: Vec<f64> = alpha.iter().map(|a| 2.0 * p.eps * a).collect();
        assert_eq!(ctrl.signal(2), &beta[..], "call {k}: beta");
        t_prev = Some(c.t);
    }
    assert!(rose && fell, "alpha both rose and fell: {rose} {fell}");
}

/// A decrease of alpha past zero in one step is refused, naming the gains.
#[test]
fn asta_stp_refuses_a_step_that_takes_alpha_below_zero() {
    let p = AstaStpParams {
        alpha0: 0.6,
        alpha_m: 0.5,
        omega: 100.0,
        ..AstaStpParams::default()
    };
    let mut ctrl = AstaStp::new(default_arm(), p).unwrap();
    let reference = paper_reference();
    let r0 = reference.eval(0.0).unwrap();
    ctrl.torque(0.0, &r0.q, &r0.qd, &r0.q, &r0.qd, &r0.qdd)
        .unwrap();
    let before = ctrl.state();
    let r1 = reference.eval(0.1).unwrap();
    let err = ctrl
        .torque(0.1, &r1.q, &r1.qd, &r1.q, &r1.qd, &r1.qdd)
        .unwrap_err();
    let msg = err.to_string();
    assert!(msg.contains("alpha") && msg.contains("alpha_m"), "{msg}");
    assert_eq!(ctrl.state(), before, "a refused step changes nothing");
}

// ------------------------------------------------------------ (c) refusals

fn refused(r: prescribed::Result<impl std::fmt::Debug>, name: &str) {
    match r {
        Err(e) => assert_eq!(
            e.param_name(),
            Some(name),
            "refusal names the parameter: {e}"
        ),
        Ok(c) => panic!("{name}: accepted {c:?}"),
    }
}

#[test]
fn invalid_parameters_are_refused_naming_the_parameter() {
    let arm = default_arm();
    let ctc = |f: fn(&mut CtcParams)| {
        let mut p = CtcParams::default();
        f(&mut p);
        Ctc::new(arm.clone(), p).map(|_| ())
    };
    refused(ctc(|p| p.kp = 0.0), "kp");
    refused(ctc(|p| p.kd = -1.0), "kd");
    refused(ctc(|p| p.ki = -1.0), "ki");
    refused(ctc(|p| p.ki = f64::NAN), "ki");
    refused(ctc(|p| p.ki = 9000.0), "ki"); // kd kp = 9000: not Hurwitz
    assert!(ctc(|p| p.ki = 0.0).is_ok(), "PD computed torque is allowed");
    let msg = ctc(|p| p.ki = 9000.0).unwrap_err().to_string();
    assert!(msg.contains("Hurwitz"), "{msg}");

    let sta = |f: fn(&mut ItsmcStaParams)| {
        let mut p = ItsmcStaParams::default();
        f(&mut p);
        ItsmcSta::new(arm.clone(), p).map(|_| ())
    };
    refused(sta(|p| p.kp = 0.0), "kp");
    refused(sta(|p| p.w = 1.0), "w");
    refused(sta(|p| p.alpha40 = -2.0), "alpha40");
    refused(sta(|p| p.delta_s = 0.0), "delta_s");
    refused(sta(|p| p.eta = f64::INFINITY), "eta");
    refused(sta(|p| p.phi0 = vec![1.0, 1.0]), "phi0");
    refused(sta(|p| p.phi0[2] = 0.0), "phi0[2]");
    refused(sta(|p| p.psi_inf = vec![0.005; 2]), "psi_inf");
    refused(sta(|p| p.psi_inf[0] = -0.005), "psi_inf[0]");
    refused(sta(|p| p.delta_l = 0.0), "delta_l");
    refused(sta(|p| p.delta_u = f64::NAN), "delta_u");
    // psi_inf so small that xi_c overflows.
    refused(sta(|p| p.psi_inf[1] = 1e-320), "psi_inf[1]");
    refused(
        sta(|p| {
            p.matched = Matching::None;
            p.psi_inf[1] = -1.0;
        }),
        "psi_inf[1]",
    );

    let bl = |f: fn(&mut BlSmcParams)| {
        let mut p = BlSmcParams::default();
        f(&mut p);
        BlSmc::new(arm.clone(), p).map(|_| ())
    };
    refused(bl(|p| p.lambda = 0.0), "lambda");
    refused(bl(|p| p.k = -3.0), "k");
    refused(bl(|p| p.boundary_layer = 0.0), "boundary_layer");

    let ppc = |f: fn(&mut PpcParams)| {
        let mut p = PpcParams::default();
        f(&mut p);
        Ppc::new(arm.clone(), p).map(|_| ())
    };
    refused(ppc(|p| p.k1 = -1.0), "k1");
    refused(ppc(|p| p.k2 = 0.0), "k2");
    refused(ppc(|p| p.k2 = f64::NAN), "k2");
    refused(ppc(|p| p.delta_l = 0.0), "delta_l");
    refused(ppc(|p| p.delta_u = f64::INFINITY), "delta_u");
    refused(ppc(|p| p.mu = 0.0), "mu");
    refused(ppc(|p| p.psi0 = vec![0.3; 4]), "psi0");
    refused(ppc(|p| p.psi_inf[1] = 0.0), "psi_inf[1]");
    refused(ppc(|p| p.psi0[0] = 0.004), "psi0[0]");
    refused(ppc(|p| p.rho2_0 = vec![1.0; 2]), "rho2_0");
    refused(ppc(|p| p.rho2_inf = vec![0.1; 4]), "rho2_inf");
    refused(ppc(|p| p.rho2_inf[2] = 0.0), "rho2_inf[2]");
    refused(ppc(|p| p.rho2_0[1] = 0.2), "rho2_0[1]"); // = rho2_inf[1]
    refused(ppc(|p| p.mu2 = -1.0), "mu2");

    let asta = |f: fn(&mut AstaStpParams)| {
        let mut p = AstaStpParams::default();
        f(&mut p);
        AstaStp::new(arm.clone(), p).map(|_| ())
    };
    refused(asta(|p| p.lambda = 0.0), "lambda");
    refused(asta(|p| p.alpha0 = 0.0), "alpha0");
    refused(asta(|p| p.alpha_m = -1.0), "alpha_m");
    refused(asta(|p| p.omega = 0.0), "omega");
    refused(asta(|p| p.gamma = f64::NAN), "gamma");
    refused(asta(|p| p.mu = 0.0), "mu");
    refused(asta(|p| p.eps = 0.0), "eps");
    refused(asta(|p| p.eta = 0.0), "eta");
}

#[test]
fn unknown_and_mistyped_toml_keys_are_refused_and_missing_ones_default() {
    assert!(toml::from_str::<CtcParams>("kq = 1.0").is_err());
    assert!(toml::from_str::<BlSmcParams>("phi = 0.1").is_err());
    assert!(toml::from_str::<PpcParams>("psi0 = 0.3").is_err());
    assert!(toml::from_str::<AstaStpParams>("alpha = 1.0").is_err());
    assert!(toml::from_str::<ItsmcStaParams>("delta = 16.0").is_err());
    assert!(toml::from_str::<ItsmcStaParams>("matched = \"gains\"").is_err());
    assert!(
        toml::from_str::<PpcParams>("lambda = 20.0").is_err(),
        "the old PPC's key"
    );
    let p: ItsmcStaParams = toml::from_str("matched = \"dead_band\"").unwrap();
    assert_eq!(p.matched, Matching::DeadBand);
    assert_eq!(ItsmcStaParams::default().matched, Matching::All);
    let p: CtcParams = toml::from_str("kd = 12.0").unwrap();
    assert_eq!(
        p,
        CtcParams {
            kd: 12.0,
            ..CtcParams::default()
        }
    );
    let p: AstaStpParams = toml::from_str("").unwrap();
    assert_eq!(p, AstaStpParams::default());
    // Every default round-trips through TOML.
    fn round_trip<T>(p: T)
    where
        T: serde::Serialize + serde::de::DeserializeOwned + PartialEq + std::fmt::Debug,
    {
        let text = toml::to_string(&p).unwrap();
        assert_eq!(toml::from_str::<T>(&text).unwrap(), p, "{text}");
    }
    round_trip(CtcParams::default());
    round_trip(ItsmcStaParams::default());
    round_trip(BlSmcParams::default());
    round_trip(PpcParams::default());
    round_trip(AstaStpParams::default());
}

/// AF-PPC with a velocity envelope wide enough for the generic states of
/// `calls` (q' is not near its virtual velocity there).
fn wide_ppc() -> PpcParams {
    PpcParams {
        rho2_0: vec![50.0; 3],
        rho2_inf: vec![5.0; 3],
        ..PpcParams::default()
    }
}

fn all_controllers(arm: &Arc<SerialChain>) -> Vec<Box<dyn Controller>> {
    vec![
        Box::new(Ctc::new(arm.clone(), CtcParams::default()).unwrap()),
        Box::new(ItsmcSta::new(arm.clone(), ItsmcStaParams::default()).unwrap()),
        Box::new(BlSmc::new(arm.clone(), BlSmcParams::default()).unwrap()),
        Box::new(Ppc::new(arm.clone(), wide_ppc()).unwrap()),
        Box::new(AstaStp::new(arm.clone(), AstaStpParams::default()).unwrap()),
    ]
}

/// Before any call, and after reset, the signals show the initial state.
#[test]
fn signals_before_the_first_call_and_after_reset_show_the_initial_state() {
    let arm = default_arm();
    let cs = calls(&[0.3, 0.31], 0.005, 66);
    let sta = ItsmcStaParams::default();
    let asta = AstaStpParams::default();
    let ppc = wide_ppc();
    // Table I's gains read in PP-ITSMC's units (matched = "all"): alpha10
    // and alpha30 mapped by xi_c = 200.
    let (_, a10, a30, _) = sta_effective(&sta, 0);
    assert_close(a10, 10.0 / 200f64.sqrt(), 1e-15, "mapped alpha10");
    assert_close(a30, 30.0 / 200.0, 1e-15, "mapped alpha30");
    let g = |phi: f64| {
        [
            a10 * phi.sqrt(),
            sta.alpha20 * phi,
            a30 * phi,
            sta.alpha40 * phi * phi,
        ]
    };
    let mut expected_sta = vec![0.0; 3];
    expected_sta.extend_from_slice(&sta.phi0);
    for k in 0..4 {
        expected_sta.extend(sta.phi0.iter().map(|&p| g(p)[k]));
    }
    let mut expected_ppc = vec![0.0; 18];
    expected_ppc[15..18].copy_from_slice(&ppc.rho2_0);
    let expected: Vec<Vec<f64>> = vec![
        vec![0.0; 3],
        expected_sta,
        vec![0.0; 3],
        expected_ppc,
        [
            vec![0.0; 3],
            vec![asta.alpha0; 3],
            vec![asta.beta(asta.alpha0); 3],
        ]
        .concat(),
    ];
    for (mut c, want) in all_controllers(&arm).into_iter().zip(expected) {
        let mut got = vec![f64::NAN; want.len()];
        c.signals_into(&mut got);
        assert_eq!(got, want, "{:?}: fresh", c.signal_blocks());
        step(c.as_mut(), &cs[0]).unwrap();
        step(c.as_mut(), &cs[1]).unwrap();
        c.reset();
        c.signals_into(&mut got);
        assert_eq!(got, want, "{:?}: after reset", c.signal_blocks());
    }
}

#[test]
fn bad_states_are_refused_and_good_ones_round_trip() {
    let arm = default_arm();
    let cs = calls(&[0.3, 0.31, 0.32], 0.005, 64);
    for mut c in all_controllers(&arm) {
        let len = c.state_len();
        let names = c.signal_names();
        assert_eq!(names.len(), c.signal_blocks().len() * 3, "{names:?}");
        assert!(len <= 2 + 6 * 3, "fits the userdata layout");
        assert!(matches!(
            c.set_state(&vec![0.0; len + 1]),
            Err(Error::StateLength { .. })
        ));
        if len > 0 {
            let mut bad = c.state();
            bad[0] = 0.5;
            assert!(c.set_state(&bad).is_err(), "has_prev must be 0 or 1");
            let mut bad = c.state();
            bad[len - 1] = f64::NAN;
            assert!(c.set_state(&bad).is_err(), "non-finite state");
        }
        // Round trip: the state after two calls, restored into a fresh copy,
        // gives the same third torque bit for bit.
        step(c.as_mut(), &cs[0]).unwrap();
        step(c.as_mut(), &cs[1]).unwrap();
        let saved = c.state();
        let tau = step(c.as_mut(), &cs[2]).unwrap();
        c.reset();
        c.set_state(&saved).unwrap();
        assert_eq!(step(c.as_mut(), &cs[2]).unwrap(), tau);
    }
    // The adaptive gains must be positive.
    let mut sta = ItsmcSta::new(arm.clone(), ItsmcStaParams::default()).unwrap();
    let mut s = sta.state();
    s[2 + 2 * 3 + 1] = 0.0;
    refused(sta.set_state(&s), "state phi[1]");
    let mut asta = AstaStp::new(arm, AstaStpParams::default()).unwrap();
    let mut s = asta.state();
    s[2] = -1.0;
    refused(asta.set_state(&s), "state alpha[0]");
}

// --------------------------------------------- (d) a failed step changes nothing

#[test]
fn bad_inputs_are_refused_and_leave_the_controller_unchanged() {
    let arm = default_arm();
    let cs = calls(&[0.3, 0.31], 0.005, 65);
    for mut c in all_controllers(&arm) {
        step(c.as_mut(), &cs[0]).unwrap();
        let (state, mut signals) = (c.state(), vec![0.0; c.signal_names().len()]);
        c.signals_into(&mut signals);
        let x = &cs[1];
        let mut nan_q = x.q.clone();
        nan_q[1] = f64::NAN;
        let mut tau = [7.0; 3];
        for bad in [
            c.torque_into(x.t, &nan_q, &x.qd, &x.r.q, &x.r.qd, &x.r.qdd, &mut tau),
            c.torque_into(x.t, &x.q[..2], &x.qd, &x.r.q, &x.r.qd, &x.r.qdd, &mut tau),
            c.torque_into(f64::NAN, &x.q, &x.qd, &x.r.q, &x.r.qd, &x.r.qdd, &mut tau),
        ] {
            assert!(bad.is_err());
        }
        if c.state_len() > 0 {
            // Time must advance for a controller with memory.
            assert!(matches!(
                c.torque_into(0.2, &x.q, &x.qd, &x.r.q, &x.r.qd, &x.r.qdd, &mut tau),
                Err(Error::TimeNotIncreasing { .. })
            ));
        }
        assert_eq!(tau, [7.0; 3], "tau not written");
        assert_eq!(c.state(), state, "state unchanged");
        let mut after = vec![0.0; signals.len()];
        c.signals_into(&mut after);
        assert_eq!(after, signals, "signals unchanged");
    }
}

#[test]
fn ppc_refuses_an_error_outside_either_envelope() {
    let p = PpcParams::default();
    let mut c = Ppc::new(default_arm(), p.clone()).unwrap();
    let r = paper_reference().eval(0.0).unwrap();
    let mut q = r.q.clone();
    q[1] += 0.16; // psi0[1] = 0.15
    match c.torque(0.0, &q, &r.qd, &r.q, &r.qd, &r.qdd) {
        Err(Error::EnvelopeExit { joint, v, .. }) => {
            assert_eq!(joint, 2);
            assert_close(v, 0.16 / 0.15, 1e-9, "v = xi1");
        }
        other => panic!("expected an envelope exit, got {other:?}"),
    }
    // The velocity envelope: e = 0, so alpha1 = 0 and xi2 = q' / rho2(0).
    let mut qd = [0.0; 3];
    qd[2] = -1.01 * p.rho2_0[2];
    match c.torque(0.0, &r.q, &qd, &r.q, &r.qd, &r.qdd) {
        Err(Error::EnvelopeExit {
            joint,
            e,
            psi,
            v,
            delta_l,
            delta_u,
            ..
        }) => {
            assert_eq!((joint, delta_l, delta_u), (3, 1.0, 1.0));
            assert_eq!((e, psi), (qd[2], p.rho2_0[2]));
            assert_close(v, -1.01, 1e-12, "v = xi2");
        }
        other => panic!("expected the velocity envelope's exit, got {other:?}"),
    }
}

// -------------------------------------------------------- (e) property test

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn finite_inputs_never_panic_nor_give_a_nan_torque(
        t in 0.0f64..20.0,
        e in proptest::collection::vec(-3.0f64..3.0, 3),
        de in proptest::collection::vec(-50.0f64..50.0, 3),
        scale in 0.01f64..100.0,
    ) {
        let arm = default_arm();
        let r = paper_reference().eval(t).unwrap();
        let q = add(&r.q, &e, 1.0);
        let qd = add(&r.qd, &de, 1.0);
        let controllers: Vec<Box<dyn Controller>> = vec![
            Box::new(Ctc::new(arm.clone(), CtcParams { kp: 300.0 * scale, kd: 30.0 * scale, ki: 0.0 }).unwrap()),
            Box::new(ItsmcSta::new(arm.clone(), ItsmcStaParams { alpha40: 200.0 * scale, ..Default::default() }).unwrap()),
            Box::new(BlSmc::new(arm.clone(), BlSmcParams { k: 16.0 * scale, ..Default::default() }).unwrap()),
            Box::new(Ppc::new(arm.clone(), PpcParams { k2: 100.0 * scale, ..Default::default() }).unwrap()),
            Box::new(AstaStp::new(arm.clone(), AstaStpParams { alpha0: 10.0 * scale, ..Default::default() }).unwrap()),
        ];
        for mut c in controllers {
            match c.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd) {
                Ok(tau) => prop_assert!(tau.iter().all(|x| x.is_finite())),
                Err(err) => prop_assert!(matches!(err, Error::EnvelopeExit { .. }), "{err}"),
            }
        }
    }
}
