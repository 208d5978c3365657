//! The controllers: (a) closed-loop identities of the sliding variable, by
//! central differences along the closed-loop motion (independent of the
//! controllers' closed forms); (b) the discrete-time convention, computed by
//! hand; (c) a catalogue of invalid parameters and TOML files; (d) a property
//! test: finite inputs never panic and never give a NaN torque.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use crate::common;
use std::sync::Arc;

use common::{add, assert_close, asymmetric_chain, Sampler};
use nalgebra::DVector;
use prescribed::config::ExperimentConfig;
use prescribed::control::registry::{self, tables_from_toml, AnyParams};
use prescribed::control::{
    sgn, sig, AdaptiveSuperTwisting, Controller, Itsmc, ItsmcParams, PpItsmc, PpItsmcParams,
};
use prescribed::model::SerialChain;
use prescribed::performance::{ErrorTransform, PerformanceFunction};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath, SinusoidalTrajectory};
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

/// Parameters for `n` joints other than Table I's: an asymmetric band and
/// different gains everywhere.
fn other_params(n: usize) -> PpItsmcParams {
    PpItsmcParams {
        kp: 7.0,
        ki1: 0.5,
        ki2: 0.3,
        w: 0.7,
        delta_l: 0.5,
        delta_u: 2.0,
        mu: 3.0,
        psi0: (0..n).map(|i| 0.2 + 0.05 * i as f64).collect(),
        psi_inf: (0..n).map(|i| 0.01 + 0.002 * i as f64).collect(),
        eta: 4.0,
        delta_s: 0.05,
        alpha10: 3.0,
        alpha20: 2.0,
        alpha30: 5.0,
        alpha40: 8.0,
        phi0: vec![0.7; n],
        reaching_discretisation: Default::default(),
    }
}

fn other_itsmc() -> ItsmcParams {
    ItsmcParams {
        kp: 6.0,
        ki1: 0.4,
        ki2: 0.2,
        w: 0.6,
        delta: 3.0,
        gamma: 0.5,
    }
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

fn psi_functions(p: &PpItsmcParams) -> Vec<PerformanceFunction> {
    (0..p.psi0.len())
        .map(|i| PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu).unwrap())
        .collect()
}

/// A state whose errors lie inside the band: `e = v psi` with `v` in 90 % of
/// the band and `theta1 = e' - e psi'/psi = psi w`, so pi1' stays moderate.
fn state_in_band(
    rng: &mut Sampler,
    p: &PpItsmcParams,
    t: f64,
    q_ref: &[f64],
    qd_ref: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let psi = psi_functions(p);
    let n = q_ref.len();
    let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let x = psi[i].eval(t);
        let v = rng.uniform(-0.9 * p.delta_l, 0.9 * p.delta_u);
        let w = rng.uniform(-2.0, 2.0);
        let e = v * x.psi;
        q[i] = q_ref[i] + e;
        qd[i] = qd_ref[i] + e * x.dpsi / x.psi + x.psi * w;
    }
    (q, qd)
}

/// The flat PP-ITSMC state `[has_prev, t_prev, i_s, i_r, phi, f_s, f_r, phi_rate]`.
fn pp_state(has_prev: bool, t_prev: f64, blocks: [&[f64]; 6]) -> Vec<f64> {
    let mut s = vec![if has_prev { 1.0 } else { 0.0 }, t_prev];
    for b in blocks {
        s.extend_from_slice(b);
    }
    s
}

/// PP-ITSMC's sliding variable (eq. 20) from the public pieces, given the integral.
fn pp_sliding_variable(
    p: &PpItsmcParams,
    t: f64,
    q: &[f64],
    qd: &[f64],
    q_ref: &[f64],
    qd_ref: &[f64],
    integral: &[f64],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let tr = ErrorTransform::new(p.delta_l, p.delta_u).unwrap();
    let psi = psi_functions(p);
    let n = q.len();
    let (mut s, mut f, mut xi) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let x = tr
            .apply(i, t, q[i] - q_ref[i], qd[i] - qd_ref[i], psi[i].eval(t))
            .unwrap();
        s[i] = p.kp * x.pi1 + integral[i] + x.dpi1;
        f[i] = p.ki1 * x.pi1 + p.ki2 * x.dpi1.abs().powf(p.w) * sgn(x.dpi1);
        xi[i] = x.xi;
    }
    (s, f, xi)
}

// ------------------------------------------------- (a) closed-loop identities

/// `s' = xi d - u_ar` (eq. 25; `d = 0` gives `s' = -u_ar`) by a central
/// difference of `s` along the closed-loop motion.
fn check_pp_identity(
    chain: Arc<SerialChain>,
    reference: &dyn JointTrajectory,
    params: PpItsmcParams,
    with_disturbance: bool,
    seed: u64,
) {
    let n = chain.dof();
    let mut ctrl = PpItsmc::new(chain.clone(), params.clone()).unwrap();
    let mut rng = Sampler::new(seed);
    let h = 1e-6;
    for k in 0..100 {
        let t = rng.uniform(0.0, 1.0);
        let r = reference.eval(t).unwrap();
        let (q, qd) = state_in_band(&mut rng, &params, t, &r.q, &r.qd);
        let i_s = rng.vec(n, -1.0, 1.0);
        let i_r = rng.vec(n, -5.0, 5.0);
        let phi = rng.vec(n, 0.2, 3.0);
        let zeros = vec![0.0; n];
        ctrl.set_state(&pp_state(
            false,
            0.0,
            [&i_s, &i_r, &phi, &zeros, &zeros, &zeros],
        ))
        .unwrap();
        let tau = ctrl.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let d = if with_disturbance {
            rng.vec(n, -3.0, 3.0)
        } else {
            zeros.clone()
        };
        let qdd = plant_acceleration(&chain, &q, &qd, &tau, &d);
        let (s, f, xi) = pp_sliding_variable(&params, t, &q, &qd, &r.q, &r.qd, &i_s);
        assert_eq!(ctrl.signal(0), &s[..], "state {k}: logged s");
        assert_eq!(ctrl.signal(5), &phi[..], "state {k}: logged phi");
        let s_at = |sign: f64| {
            let tt = t + sign * h;
            let rr = reference.eval(tt).unwrap();
            let qq = add(&add(&q, &qd, sign * h), &qdd, 0.5 * h * h);
            let vv = add(&qd, &qdd, sign * h);
            let integral = add(&i_s, &f, sign * h);
            pp_sliding_variable(&params, tt, &qq, &vv, &rr.q, &rr.qd, &integral).0
        };
        let (sp, sm) = (s_at(1.0), s_at(-1.0));
        for i in 0..n {
            let ds = (sp[i] - sm[i]) / (2.0 * h);
            let (a1, a2) = (params.alpha10 * phi[i].sqrt(), params.alpha20 * phi[i]);
            let u_ar = a1 * s[i].abs().sqrt() * sgn(s[i]) + a2 * s[i] + i_r[i];
            let expected = xi[i] * d[i] - u_ar;
            assert_close(
                ds,
                expected,
                1e-7,
                &format!(
                    "state {k} (t = {t:.3}) joint {i}: s' vs xi d - u_ar (xi = {:.1})",
                    xi[i]
                ),
            );
        }
    }
}

#[test]
fn pp_itsmc_nominal_closed_loop_gives_s_dot_equal_minus_u_ar() {
    let arm = default_arm();
    let reference = paper_reference();
    check_pp_identity(arm.clone(), &reference, PpItsmcParams::default(), false, 31);
    check_pp_identity(arm, &reference, other_params(3), false, 32);
    check_pp_identity(
        Arc::new(asymmetric_chain()),
        &four_joint_reference(),
        other_params(4),
        false,
        33,
    );
}

#[test]
fn pp_itsmc_with_a_lumped_disturbance_gives_s_dot_equal_xi_d_minus_u_ar() {
    let arm = default_arm();
    let reference = paper_reference();
    check_pp_identity(arm.clone(), &reference, PpItsmcParams::default(), true, 34);
    check_pp_identity(arm, &reference, other_params(3), true, 35);
    check_pp_identity(
        Arc::new(asymmetric_chain()),
        &four_joint_reference(),
        other_params(4),
        true,
        36,
    );
}

/// ITSMC: `s' = d - (delta + gamma) sgn(s)` (eq. 10).
fn check_itsmc_identity(
    chain: Arc<SerialChain>,
    reference: &dyn JointTrajectory,
    params: ItsmcParams,
    seed: u64,
) {
    let n = chain.dof();
    let mut ctrl = Itsmc::new(chain.clone(), params.clone()).unwrap();
    let mut rng = Sampler::new(seed);
    let h = 1e-6;
    let s_of = |q: &[f64], qd: &[f64], q_ref: &[f64], qd_ref: &[f64], integral: &[f64]| {
        (0..n)
            .map(|i| params.kp * (q[i] - q_ref[i]) + integral[i] + (qd[i] - qd_ref[i]))
            .collect::<Vec<_>>()
    };
    for k in 0..100 {
        let t = rng.uniform(0.0, 1.0);
        let r = reference.eval(t).unwrap();
        let q = add(&r.q, &rng.vec(n, -0.3, 0.3), 1.0);
        let qd = add(&r.qd, &rng.vec(n, -1.0, 1.0), 1.0);
        let integral = rng.vec(n, -0.5, 0.5);
        let mut state = vec![0.0, 0.0];
        state.extend_from_slice(&integral);
        state.resize(2 + 2 * n, 0.0);
        ctrl.set_state(&state).unwrap();
        let tau = ctrl.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let d = rng.vec(n, -3.0, 3.0);
        let qdd = plant_acceleration(&chain, &q, &qd, &tau, &d);
        let s = s_of(&q, &qd, &r.q, &r.qd, &integral);
        assert_eq!(ctrl.sliding_variable(), &s[..], "state {k}: logged s");
        let f: Vec<f64> = (0..n)
            .map(|i| {
                let (e, de) = (q[i] - r.q[i], qd[i] - r.qd[i]);
                params.ki1 * e + params.ki2 * de.abs().powf(params.w) * sgn(de)
            })
            .collect();
        let s_at = |sign: f64| {
            let rr = reference.eval(t + sign * h).unwrap();
            let qq = add(&add(&q, &qd, sign * h), &qdd, 0.5 * h * h);
            let vv = add(&qd, &qdd, sign * h);
            s_of(&qq, &vv, &rr.q, &rr.qd, &add(&integral, &f, sign * h))
        };
        let (sp, sm) = (s_at(1.0), s_at(-1.0));
        for i in 0..n {
            let ds = (sp[i] - sm[i]) / (2.0 * h);
            let expected = d[i] - (params.delta + params.gamma) * sgn(s[i]);
            assert_close(
                ds,
                expected,
                1e-8,
                &format!("state {k} joint {i}: ITSMC s'"),
            );
        }
    }
}

#[test]
fn itsmc_closed_loop_gives_s_dot_equal_d_minus_switching_gain() {
    check_itsmc_identity(
        default_arm(),
        &paper_reference(),
        ItsmcParams::default(),
        41,
    );
    check_itsmc_identity(default_arm(), &paper_reference(), other_itsmc(), 42);
    check_itsmc_identity(
        Arc::new(asymmetric_chain()),
        &four_joint_reference(),
        other_itsmc(),
        43,
    );
}

// ---------------------------------------------- (b) discrete-time convention

struct Call {
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
}

fn calls_near_the_path(p: &PpItsmcParams, times: &[f64], seed: u64) -> Vec<Call> {
    let reference = paper_reference();
    let mut rng = Sampler::new(seed);
    times
        .iter()
        .map(|&t| {
            let r = reference.eval(t).unwrap();
            let (q, qd) = state_in_band(&mut rng, p, t, &r.q, &r.qd);
            Call {
                t,
                q,
                qd,
                q_ref: r.q,
                qd_ref: r.qd,
                qdd_ref: r.qdd,
            }
        })
        .collect()
}

fn step(c: &mut dyn Controller, call: &Call) -> prescribed::Result<Vec<f64>> {
    c.torque(
        call.t,
        &call.q,
        &call.qd,
        &call.q_ref,
        &call.qd_ref,
        &call.qdd_ref,
    )
}

/// The PP-ITSMC state after each call, by hand: forward Euler with the
/// integrands of the previous call, the first call using the initial values.
#[test]
fn pp_itsmc_state_follows_forward_euler_with_the_previous_integrands() {
    let arm = default_arm();
    let p = other_params(3);
    let n = 3;
    let times = [0.2, 0.213, 0.25, 0.2501, 0.31];
    let calls = calls_near_the_path(&p, &times, 51);
    let mut ctrl = PpItsmc::new(arm.clone(), p.clone()).unwrap();
    // Non-zero initial integrals and phi.
    let (is0, ir0, phi0) = (
        vec![0.3, -0.2, 0.1],
        vec![1.0, -2.0, 0.5],
        vec![0.5, 1.5, 2.5],
    );
    let zeros = vec![0.0; n];
    let initial = pp_state(false, 0.0, [&is0, &ir0, &phi0, &zeros, &zeros, &zeros]);
    ctrl.set_state(&initial).unwrap();
    let (mut i_s, mut i_r, mut phi) = (is0.clone(), ir0.clone(), phi0.clone());
    let (mut f_s, mut f_r, mut phi_rate) = (zeros.clone(), zeros.clone(), zeros.clone());
    let mut t_prev: Option<f64> = None;
    for (k, call) in calls.iter().enumerate() {
        let dt = t_prev.map_or(0.0, |tp| call.t - tp);
        for i in 0..n {
            i_s[i] += f_s[i] * dt;
            i_r[i] += f_r[i] * dt;
            phi[i] += phi_rate[i] * dt;
        }
        let tau = step(&mut ctrl, call).unwrap();
        // This call's integrands, by hand.
        let (s, f, _) = pp_sliding_variable(
            &p,
            call.t,
            &call.q,
            &call.qd,
            &call.q_ref,
            &call.qd_ref,
            &i_s,
        );
        for i in 0..n {
            f_s[i] = f[i];
            f_r[i] = p.alpha30 * phi[i] * sgn(s[i]) + p.alpha40 * phi[i] * phi[i] * s[i];
            phi_rate[i] = if s[i].abs() >= p.delta_s { p.eta } else { 0.0 };
        }
        let expected = pp_state(true, call.t, [&i_s, &i_r, &phi, &f_s, &f_r, &phi_rate]);
        let got = ctrl.state();
        assert_eq!(got.len(), expected.len());
        for (j, (a, b)) in got.iter().zip(&expected).enumerate() {
            assert_close(*a, *b, 1e-13, &format!("call {k}: state[{j}]"));
        }
        assert_eq!(ctrl.signal(0), &s[..], "call {k}: s");
        assert_eq!(ctrl.signal(5), &phi[..], "call {k}: phi");
        let g2: Vec<f64> = phi.iter().map(|x| p.alpha20 * x).collect();
        assert_eq!(ctrl.signal(7), &g2[..], "call {k}: alpha2");
        // The torque depends on the history only through (i_s, i_r, phi): a
        // fresh controller placed there with no previous call gives the same.
        let mut fresh = PpItsmc::new(arm.clone(), p.clone()).unwrap();
        fresh
            .set_state(&pp_state(
                false,
                0.0,
                [&i_s, &i_r, &phi, &zeros, &zeros, &zeros],
            ))
            .unwrap();
        let tau_fresh = step(&mut fresh, call).unwrap();
        for i in 0..n {
            assert_close(tau[i], tau_fresh[i], 1e-12, &format!("call {k}: tau[{i}]"));
        }
        t_prev = Some(call.t);
    }
}

#[test]
fn pp_itsmc_first_call_uses_the_initial_values() {
    let p = PpItsmcParams {
        phi0: vec![0.4, 0.9, 1.7],
        ..PpItsmcParams::default()
    };
    let mut ctrl = PpItsmc::new(default_arm(), p.clone()).unwrap();
    assert_eq!(
        ctrl.state(),
        pp_state(
            false,
            0.0,
            [&[0.0; 3], &[0.0; 3], &p.phi0, &[0.0; 3], &[0.0; 3], &[0.0; 3]]
        )
    );
    // Before any call the signals show the initial state: psi = psi0, phi =
    // phi0, the gains of phi0 (eq. 23); s, pi1, v, xi are 0 (no error yet).
    let initial = |ctrl: &PpItsmc| {
        let mut sig_out = vec![f64::NAN; 30];
        ctrl.signals_into(&mut sig_out);
        let block = |b: usize| sig_out[3 * b..3 * b + 3].to_vec();
        for b in [0, 1, 2, 4] {
            assert_eq!(block(b), [0.0; 3], "signal block {b} before the first call");
        }
        assert_eq!(block(3), p.psi0, "psi before the first call is psi0");
        assert_eq!(block(5), p.phi0, "phi before the first call is phi0");
        for (k, b) in (6..10).enumerate() {
            let want: Vec<f64> = p
                .phi0
                .iter()
                .map(|&f| ctrl.reaching_law().gains(f)[k])
                .collect();
            assert_eq!(block(b), want, "alpha{} before the first call", k + 1);
        }
        assert_eq!(ctrl.signal(6)[2], p.alpha10 * 1.7f64.sqrt());
    };
    initial(&ctrl);
    let call = &calls_near_the_path(&p, &[0.7], 52)[0];
    step(&mut ctrl, call).unwrap();
    assert_eq!(ctrl.signal(5), &p.phi0[..], "phi at the first call is phi0");
    let (s, _, _) = pp_sliding_variable(
        &p,
        call.t,
        &call.q,
        &call.qd,
        &call.q_ref,
        &call.qd_ref,
        &[0.0; 3],
    );
    assert_eq!(
        ctrl.signal(0),
        &s[..],
        "s at the first call has zero integral"
    );
    let st = ctrl.state();
    assert_eq!(
        &st[2..8],
        &[0.0; 6],
        "integrals still zero after the first call"
    );
    assert_eq!(&st[8..11], &p.phi0[..]);
    assert_eq!(
        ctrl.signal(3)[0],
        ctrl.performance(0).eval(0.7).psi,
        "psi logged"
    );
    // reset() goes back to the same initial signals.
    assert_ne!(ctrl.signal(0), vec![0.0; 3]);
    ctrl.reset();
    initial(&ctrl);
}

#[test]
fn phi_grows_by_eta_dt_only_while_s_is_outside_the_dead_band() {
    let law = AdaptiveSuperTwisting::new(10.0, 10.0, 30.0, 200.0, 30.0, 0.01).unwrap();
    assert_eq!(law.phi_rate(0.01), 30.0);
    assert_eq!(law.phi_rate(-0.01), 30.0);
    assert_eq!(law.phi_rate(0.5), 30.0);
    assert_eq!(law.phi_rate(0.009_999), 0.0);
    assert_eq!(law.phi_rate(-0.009_999), 0.0);
    assert_eq!(law.phi_rate(0.0), 0.0);

    // Through the controller: call 0 with |s| large, call 1 with |s| < delta_s
    // (chosen by hand), call 2, call 3.
    let p = PpItsmcParams::default();
    let arm = default_arm();
    let mut ctrl = PpItsmc::new(arm, p.clone()).unwrap();
    let reference = paper_reference();
    let at = |t: f64| reference.eval(t).unwrap();
    // Call 0: e = 0.5 psi, e' = 0 -> s = Kp pi1 + pi1' is large.
    let (t0, t1, t2, t3) = (0.1, 0.104, 0.11, 0.125);
    let r0 = at(t0);
    let psi = psi_functions(&p);
    let e0: Vec<f64> = (0..3).map(|i| 0.5 * psi[i].eval(t0).psi).collect();
    ctrl.torque(t0, &add(&r0.q, &e0, 1.0), &r0.qd, &r0.q, &r0.qd, &r0.qdd)
        .unwrap();
    assert!(ctrl.signal(0).iter().all(|s| s.abs() >= p.delta_s));
    let integral_1: Vec<f64> = {
        let st = ctrl.state();
        (0..3).map(|i| st[2 + i] + st[11 + i] * (t1 - t0)).collect()
    };
    // Call 1: e = 0 (pi1 = 0, xi = 1/psi) and e' chosen so that s = target.
    let targets = [0.005, -0.003, 0.0];
    let r1 = at(t1);
    let de1: Vec<f64> = (0..3)
        .map(|i| (targets[i] - integral_1[i]) * psi[i].eval(t1).psi)
        .collect();
    ctrl.torque(t1, &r1.q, &add(&r1.qd, &de1, 1.0), &r1.q, &r1.qd, &r1.qdd)
        .unwrap();
    for i in 0..3 {
        assert_close(ctrl.signal(0)[i], targets[i], 1e-12, "s at call 1");
        assert_close(
            ctrl.signal(5)[i],
            1.0 + 30.0 * (t1 - t0),
            1e-13,
            "phi grew at call 1",
        );
    }
    let phi1 = ctrl.signal(5).to_vec();
    // Call 2: phi did not grow over [t1, t2] because |s(t1)| < delta_s.
    let r2 = at(t2);
    ctrl.torque(t2, &add(&r2.q, &e0, 0.5), &r2.qd, &r2.q, &r2.qd, &r2.qdd)
        .unwrap();
    assert_eq!(ctrl.signal(5), &phi1[..], "phi frozen while |s| < delta_s");
    assert!(ctrl.signal(0).iter().all(|s| s.abs() >= p.delta_s));
    // Call 3: it grows again.
    let r3 = at(t3);
    ctrl.torque(t3, &r3.q, &r3.qd, &r3.q, &r3.qd, &r3.qdd)
        .unwrap();
    for i in 0..3 {
        assert_close(
            ctrl.signal(5)[i],
            phi1[i] + 30.0 * (t3 - t2),
            1e-13,
            "phi grew at call 3",
        );
    }
}

#[test]
fn sgn_of_zero_is_zero_and_a_zero_error_gives_the_nominal_inverse_dynamics() {
    assert_eq!(sgn(0.0), 0.0);
    assert_eq!(sgn(-0.0), 0.0);
    assert_eq!(sgn(1e-300), 1.0);
    assert_eq!(sgn(-1e-300), -1.0);
    assert_eq!(sig(0.0, 0.5), 0.0);
    assert_eq!(sig(0.0, 0.0), 0.0);
    assert_eq!(sig(-4.0, 0.5), -2.0);
    assert_eq!(sig(-8.0, 1.0 / 3.0), -2.0);
    assert_eq!(sig(-3.0, 0.0), -1.0);
    let arm = default_arm();
    let r = paper_reference().eval(0.4).unwrap();
    let nominal = arm.inverse_dynamics(&r.q, &r.qd, &r.qdd);
    // PP-ITSMC: e = e' = 0 with a symmetric band gives pi1 = pi1' = 0, s = 0.
    let mut pp = PpItsmc::new(arm.clone(), PpItsmcParams::default()).unwrap();
    let tau = pp.torque(0.4, &r.q, &r.qd, &r.q, &r.qd, &r.qdd).unwrap();
    assert_eq!(pp.signal(0), &[0.0; 3], "s");
    assert_eq!(pp.signal(1), &[0.0; 3], "pi1");
    for i in 0..3 {
        assert_close(tau[i], nominal[i], 1e-13, "PP-ITSMC tau at zero error");
    }
    let st = pp.state();
    assert_eq!(
        &st[11..20],
        &[0.0; 9],
        "f_surface, f_reach and phi_rate are zero at s = 0"
    );
    // ITSMC likewise.
    let mut it = Itsmc::new(arm, ItsmcParams::default()).unwrap();
    let tau = it.torque(0.4, &r.q, &r.qd, &r.q, &r.qd, &r.qdd).unwrap();
    assert_eq!(it.sliding_variable(), &[0.0; 3]);
    for i in 0..3 {
        assert_close(tau[i], nominal[i], 1e-13, "ITSMC tau at zero error");
    }
    assert_eq!(it.state(), vec![1.0, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
}

#[test]
fn itsmc_state_follows_forward_euler_with_the_previous_integrands() {
    let arm = default_arm();
    let p = other_itsmc();
    let times = [0.0, 0.013, 0.05, 0.0501];
    let calls = calls_near_the_path(&PpItsmcParams::default(), &times, 53);
    let mut ctrl = Itsmc::new(arm, p.clone()).unwrap();
    let i0 = [0.2, -0.1, 0.05];
    ctrl.set_state(&[0.0, 0.0, i0[0], i0[1], i0[2], 0.0, 0.0, 0.0])
        .unwrap();
    let mut integral = i0.to_vec();
    let mut f = vec![0.0; 3];
    let mut t_prev: Option<f64> = None;
    for (k, c) in calls.iter().enumerate() {
        let dt = t_prev.map_or(0.0, |tp| c.t - tp);
        for i in 0..3 {
            integral[i] += f[i] * dt;
        }
        step(&mut ctrl, c).unwrap();
        for i in 0..3 {
            let (e, de) = (c.q[i] - c.q_ref[i], c.qd[i] - c.qd_ref[i]);
            assert_close(
                ctrl.sliding_variable()[i],
                p.kp * e + integral[i] + de,
                1e-13,
                &format!("call {k}: s[{i}]"),
            );
            f[i] = p.ki1 * e + p.ki2 * de.abs().powf(p.w) * sgn(de);
        }
        let mut expected = vec![1.0, c.t];
        expected.extend_from_slice(&integral);
        expected.extend_from_slice(&f);
        for (j, (a, b)) in ctrl.state().iter().zip(&expected).enumerate() {
            assert_close(*a, *b, 1e-13, &format!("call {k}: state[{j}]"));
        }
        t_prev = Some(c.t);
    }
}

fn controllers() -> Vec<(&'static str, Box<dyn Controller>)> {
    vec![
        (
            "PP-ITSMC",
            Box::new(PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap()),
        ),
        (
            "ITSMC",
            Box::new(Itsmc::new(default_arm(), ItsmcParams::default()).unwrap()),
        ),
    ]
}

fn signals(c: &dyn Controller) -> Vec<f64> {
    let mut out = vec![0.0; c.signal_names().len()];
    c.signals_into(&mut out);
    out
}

#[test]
fn a_call_not_after_the_previous_is_refused_and_changes_nothing() {
    let calls = calls_near_the_path(&PpItsmcParams::default(), &[0.1, 0.2], 54);
    for (name, mut c) in controllers() {
        step(c.as_mut(), &calls[0]).unwrap();
        step(c.as_mut(), &calls[1]).unwrap();
        let (state, sig_before) = (c.state(), signals(c.as_ref()));
        for t in [0.2, 0.15, -1.0] {
            let mut tau = vec![7.0; 3];
            let call = &calls[1];
            let err = c
                .torque_into(
                    t,
                    &call.q,
                    &call.qd,
                    &call.q_ref,
                    &call.qd_ref,
                    &call.qdd_ref,
                    &mut tau,
                )
                .unwrap_err();
            assert_eq!(err, Error::TimeNotIncreasing { t, previous: 0.2 }, "{name}");
            assert!(err.to_string().contains("0.2"), "{name}: {err}");
            assert_eq!(tau, vec![7.0; 3], "{name}: tau written");
            assert_eq!(c.state(), state, "{name}: state changed");
            assert_eq!(signals(c.as_ref()), sig_before, "{name}: signals changed");
        }
        // Still usable afterwards.
        let later = calls_near_the_path(&PpItsmcParams::default(), &[0.3], 55);
        step(c.as_mut(), &later[0]).unwrap();
    }
}

#[test]
fn an_envelope_exit_names_joint_and_time_and_changes_nothing() {
    let p = PpItsmcParams::default();
    let calls = calls_near_the_path(&p, &[0.1, 0.2, 0.3], 56);
    let mut ctrl = PpItsmc::new(default_arm(), p.clone()).unwrap();
    step(&mut ctrl, &calls[0]).unwrap();
    step(&mut ctrl, &calls[1]).unwrap();
    let (state, sig_before) = (ctrl.state(), signals(&ctrl));
    let psi = psi_functions(&p);
    for (joint, factor) in [(1usize, 1.001), (2, -1.001), (3, 1.5), (2, -3.0)] {
        let c = &calls[2];
        let mut q = c.q.clone();
        let bound = if factor > 0.0 { p.delta_u } else { p.delta_l };
        q[joint - 1] = c.q_ref[joint - 1] + factor * bound * psi[joint - 1].eval(c.t).psi;
        let mut tau = vec![-3.0; 3];
        let err = ctrl
            .torque_into(c.t, &q, &c.qd, &c.q_ref, &c.qd_ref, &c.qdd_ref, &mut tau)
            .unwrap_err();
        match &err {
            Error::EnvelopeExit { joint: j, t, .. } => {
                assert_eq!(*j, joint);
                assert_eq!(*t, c.t);
            }
            other => panic!("expected an envelope exit, got {other:?}"),
        }
        let msg = err.to_string();
        assert!(
            msg.contains(&format!("joint {joint}")) && msg.contains("t = 0.3"),
            "{msg}"
        );
        assert_eq!(tau, vec![-3.0; 3], "tau written on an envelope exit");
        assert_eq!(ctrl.state(), state, "state changed on an envelope exit");
        assert_eq!(
            signals(&ctrl),
            sig_before,
            "signals changed on an envelope exit"
        );
    }
    // The same call inside the band goes through.
    step(&mut ctrl, &calls[2]).unwrap();
}

#[test]
fn state_round_trip_reproduces_the_torque_sequence_and_reset_restarts() {
    let times: Vec<f64> = (0..12).map(|k| 0.05 + 0.011 * k as f64).collect();
    let calls = calls_near_the_path(&PpItsmcParams::default(), &times, 57);
    for ((name, mut a), (_, mut b)) in controllers().into_iter().zip(controllers()) {
        let fresh_state = a.state();
        let fresh_signals = signals(a.as_ref());
        let first: Vec<Vec<f64>> = calls[..6]
            .iter()
            .map(|c| step(a.as_mut(), c).unwrap())
            .collect();
        let saved = a.state();
        assert_eq!(saved.len(), a.state_len());
        b.set_state(&saved).unwrap();
        assert_eq!(b.state(), saved, "{name}: set_state then state");
        for (k, c) in calls[6..].iter().enumerate() {
            let ta = step(a.as_mut(), c).unwrap();
            let tb = step(b.as_mut(), c).unwrap();
            assert_eq!(ta, tb, "{name}: call {k} after the round trip");
        }
        assert_eq!(a.state(), b.state());
        // reset() is the initial state, and the sequence starts over.
        a.reset();
        assert_eq!(a.state(), fresh_state, "{name}: reset state");
        // The signals are a fresh controller's again (PP-ITSMC: psi0, phi0
        // and the gains of phi0; zeros for the rest and for ITSMC).
        assert_eq!(signals(a.as_ref()), fresh_signals, "{name}: reset signals");
        let again: Vec<Vec<f64>> = calls[..6]
            .iter()
            .map(|c| step(a.as_mut(), c).unwrap())
            .collect();
        assert_eq!(again, first, "{name}: torques after reset");
        // Bad states are refused and change nothing.
        let before = b.state();
        let n = b.state_len();
        let mut nan = before.clone();
        nan[3] = f64::NAN;
        let mut flag = before.clone();
        flag[0] = 0.5;
        assert!(matches!(
            b.set_state(&before[..n - 1]),
            Err(Error::StateLength { .. })
        ));
        assert!(matches!(b.set_state(&nan), Err(Error::NonFinite { .. })));
        assert!(b
            .set_state(&flag)
            .unwrap_err()
            .to_string()
            .contains("has_prev"));
        assert_eq!(
            b.state(),
            before,
            "{name}: refused set_state changed the state"
        );
    }
    let mut pp = PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap();
    let mut st = pp.state();
    for phi in [-0.1, 0.0, -0.0] {
        st[2 + 2 * 3 + 1] = phi;
        let err = pp.set_state(&st).unwrap_err().to_string();
        assert!(
            err.contains("phi[1]") && err.contains("must be > 0"),
            "{err}"
        );
    }
}

#[test]
fn signal_names_match_the_csv_columns() {
    let pp = PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap();
    let names = pp.signal_names();
    assert_eq!(names.len(), 30);
    assert_eq!(&names[..3], &["s1", "s2", "s3"]);
    assert_eq!(&names[3..6], &["pi1_1", "pi1_2", "pi1_3"]);
    assert_eq!(&names[15..18], &["phi1", "phi2", "phi3"]);
    assert_eq!(&names[27..], &["alpha4_1", "alpha4_2", "alpha4_3"]);
    let it = Itsmc::new(default_arm(), ItsmcParams::default()).unwrap();
    assert_eq!(it.signal_names(), vec!["s1", "s2", "s3"]);
}

// ---------------------------------------------------- (c) parameter catalogue

type PpCase = (&'static str, fn(&mut PpItsmcParams));

#[test]
fn invalid_pp_itsmc_parameters_are_refused_by_name() {
    let cases: Vec<PpCase> = vec![
        ("psi0", |p| p.psi0[0] = 0.005),
        ("psi0", |p| p.psi0[1] = 0.001),
        ("psi0", |p| p.psi0[2] = -0.3),
        ("psi0", |p| p.psi0[1] = f64::NAN),
        ("psi0", |p| p.psi0 = vec![0.3, 0.3]),
        ("psi_inf", |p| p.psi_inf[2] = 0.0),
        ("psi_inf", |p| p.psi_inf[0] = -0.01),
        ("psi_inf", |p| p.psi_inf[1] = f64::INFINITY),
        ("psi_inf", |p| p.psi_inf = vec![0.005; 4]),
        ("phi0", |p| p.phi0 = vec![1.0]),
        ("phi0", |p| p.phi0[2] = -1.0),
        ("phi0", |p| p.phi0[0] = f64::NAN),
        ("w", |p| p.w = 0.0),
        ("w", |p| p.w = 1.0),
        ("w", |p| p.w = 1.5),
        ("w", |p| p.w = -0.5),
        ("w", |p| p.w = f64::NAN),
        ("kp", |p| p.kp = 0.0),
        ("kp", |p| p.kp = -20.0),
        ("kp", |p| p.kp = f64::NAN),
        ("ki1", |p| p.ki1 = 0.0),
        ("ki1", |p| p.ki1 = f64::NEG_INFINITY),
        ("ki2", |p| p.ki2 = -0.01),
        ("eta", |p| p.eta = 0.0),
        ("eta", |p| p.eta = f64::NAN),
        ("delta_s", |p| p.delta_s = 0.0),
        ("delta_s", |p| p.delta_s = -0.01),
        ("alpha10", |p| p.alpha10 = 0.0),
        ("alpha20", |p| p.alpha20 = -10.0),
        ("alpha20", |p| p.alpha20 = f64::INFINITY),
        ("alpha30", |p| p.alpha30 = 0.0),
        ("alpha40", |p| p.alpha40 = -200.0),
        ("delta_l", |p| p.delta_l = 0.0),
        ("delta_l", |p| p.delta_l = -1.0),
        ("delta_u", |p| p.delta_u = 0.0),
        ("delta_u", |p| p.delta_u = f64::NAN),
        ("mu", |p| p.mu = 0.0),
        ("mu", |p| p.mu = -10.0),
        ("mu", |p| p.mu = f64::INFINITY),
    ];
    assert!(cases.len() >= 25);
    for (name, change) in cases {
        let mut p = PpItsmcParams::default();
        change(&mut p);
        let err = match PpItsmc::new(default_arm(), p.clone()) {
            Ok(_) => panic!("accepted an invalid `{name}`: {p:?}"),
            Err(e) => e,
        };
        let msg = err.to_string();
        assert!(
            msg.contains(&format!("`{name}")),
            "message should name `{name}`: {msg}"
        );
        // The same rule applies when an experiment file is validated.
        let mut cfg = ExperimentConfig::default();
        cfg.controllers
            .insert("pp_itsmc".into(), AnyParams::PpItsmc(p));
        assert!(
            cfg.validate(3).is_err(),
            "experiment accepted an invalid `{name}`"
        );
    }
    // Table I is valid.
    PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap();
    PpItsmc::new(Arc::new(asymmetric_chain()), other_params(4)).unwrap();
    // Lengths follow the chain: Table I's 3-vectors do not fit 4 joints.
    let err = PpItsmc::new(Arc::new(asymmetric_chain()), PpItsmcParams::default()).unwrap_err();
    assert!(
        matches!(
            err,
            Error::WrongLength {
                expected: 4,
                got: 3,
                ..
            }
        ),
        "{err:?}"
    );
}

type ItCase = (&'static str, fn(&mut ItsmcParams));

#[test]
fn invalid_itsmc_parameters_are_refused_by_name() {
    let cases: Vec<ItCase> = vec![
        ("kp", |p| p.kp = 0.0),
        ("kp", |p| p.kp = f64::INFINITY),
        ("ki1", |p| p.ki1 = -0.02),
        ("ki2", |p| p.ki2 = 0.0),
        ("w", |p| p.w = 0.0),
        ("w", |p| p.w = 1.0),
        ("w", |p| p.w = f64::NAN),
        ("delta", |p| p.delta = 0.0),
        ("delta", |p| p.delta = f64::NAN),
        ("gamma", |p| p.gamma = 0.0),
        ("gamma", |p| p.gamma = -0.1),
    ];
    for (name, change) in cases {
        let mut p = ItsmcParams::default();
        change(&mut p);
        let err = match Itsmc::new(default_arm(), p.clone()) {
            Ok(_) => panic!("accepted an invalid `{name}`: {p:?}"),
            Err(e) => e,
        };
        let msg = err.to_string();
        assert!(
            msg.contains(&format!("`{name}`")),
            "message should name `{name}`: {msg}"
        );
    }
    Itsmc::new(default_arm(), ItsmcParams::default()).unwrap();
}

#[test]
fn toml_loaders_refuse_unknown_keys_and_wrong_types_naming_the_line() {
    // ControllerFile.
    let ok = tables_from_toml("[itsmc]\nkp = 5.0\n", "<c>").unwrap();
    let Some(AnyParams::Itsmc(it)) = ok.get("itsmc") else {
        panic!("no [itsmc] table read: {ok:?}")
    };
    assert_eq!(it.kp, 5.0);
    assert_eq!(it.delta, 16.0, "absent keys default to Table I");
    assert!(!ok.contains_key("pp_itsmc"));
    for (text, needles) in [
        (
            "[pp_itsmc]\nkp = 20.0\nbogus = 1.0\n",
            &["bogus", "line 3", "<c.toml>"][..],
        ),
        (
            "[itsmc]\nkp = \"fast\"\n",
            &["line 2", "kp", "<c.toml>"][..],
        ),
        ("[pp_itsmc]\n\npsi0 = 0.3\n", &["line 3", "psi0"][..]),
        (
            "[itsmc]\ndelta = 16.0\ngama = 0.1\n",
            &["gama", "line 3"][..],
        ),
        ("[pp_itsmc\nkp = 1.0\n", &["line 1"][..]),
    ] {
        let msg = tables_from_toml(text, "<c.toml>").unwrap_err().to_string();
        for n in needles {
            assert!(
                msg.contains(n),
                "`{text}`: message should contain `{n}`: {msg}"
            );
        }
    }
    // ExperimentConfig.
    let cfg = ExperimentConfig::from_toml_str("[run]\nduration = 5.0\n", "<e>", 3).unwrap();
    assert_eq!(cfg.run.duration, 5.0);
    assert_eq!(cfg.steps(), 5000);
    for (text, needles) in [
        (
            "[run]\nduraton = 5.0\n",
            &["duraton", "line 2", "<e.toml>"][..],
        ),
        ("[runs]\nduration = 5.0\n", &["runs", "line 1"][..]),
        ("seed = 3\n", &["seed", "line 1"][..]),
        ("[run]\ndt = \"1ms\"\n", &["dt", "line 2"][..]),
        (
            "[plant]\n\nfriction = \"yes\"\n",
            &["friction", "line 3"][..],
        ),
        (
            "[pp_itsmc]\nkp = 20.0\nalpha5 = 1.0\n",
            &["alpha5", "line 3"][..],
        ),
        ("[path]\nx0 = [0.85]\n", &["x0", "line 2"][..]),
        // Parsed, then refused by validation (named, not by line).
        ("[run]\ndt = -0.001\n", &["run.dt"][..]),
        (
            "[run]\nq0_offset = [0.5, 0.0, 0.0]\n",
            &["run.q0_offset[0]"][..],
        ),
        ("[run]\nqd0 = [0.0, 0.0]\n", &["run.qd0"][..]),
        ("[model]\nmass_scale = 0.0\n", &["model.mass_scale"][..]),
        ("[path]\nx0 = nan\n", &["path.x0"][..]),
        ("[pp_itsmc]\nw = 2.0\n", &["`w`"][..]),
        ("[itsmc]\ngamma = -1.0\n", &["`gamma`"][..]),
        (
            "[plant]\nfriction_scale = -1.0\n",
            &["plant.friction_scale"][..],
        ),
    ] {
        let msg = ExperimentConfig::from_toml_str(text, "<e.toml>", 3)
            .unwrap_err()
            .to_string();
        for n in needles {
            assert!(
                msg.contains(n),
                "`{text}`: message should contain `{n}`: {msg}"
            );
        }
    }
}

#[test]
fn default_experiment_validates_and_table_one_violates_the_gain_condition() {
    let cfg = ExperimentConfig::default();
    cfg.validate(3).unwrap();
    assert_eq!(cfg.steps(), 20_000);
    let back = ExperimentConfig::from_toml_str(&cfg.to_toml(), "<default>", 3).unwrap();
    assert_eq!(back, cfg, "the default configuration round-trips");
    assert!(
        cfg.validate(4).is_err(),
        "Table I's vectors are for 3 joints"
    );

    let g = PpItsmcParams::default().gain_condition();
    assert_eq!(g.lhs, 24_000.0);
    assert_eq!(g.rhs, 114_000.0);
    assert!(!g.holds());
    let msg = g.message();
    assert!(
        msg.contains("VIOLATED") && msg.contains("24000") && msg.contains("114000"),
        "{msg}"
    );
    let ctrl = PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap();
    assert_eq!(ctrl.gain_condition(), g, "the controller reports it too");
    // Gains that satisfy it: 4 * 30 * 950 = 114000.
    let ok = PpItsmcParams {
        alpha40: 950.0,
        ..PpItsmcParams::default()
    }
    .gain_condition();
    assert!(ok.holds());
    assert!(ok.message().contains("holds"), "{}", ok.message());
}

// ------------------------------------------------------- (d) property test

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1.0..1.0f64,
        -1e3..1e3f64,
        prop::num::f64::NORMAL | prop::num::f64::ZERO | prop::num::f64::SUBNORMAL,
    ]
}

fn vec3() -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(finite(), 3)
}

#[derive(Debug, Clone)]
struct Input {
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    q_ref: Vec<f64>,
    qd_ref: Vec<f64>,
    qdd_ref: Vec<f64>,
}

fn input() -> impl Strategy<Value = Input> {
    (finite(), vec3(), vec3(), vec3(), vec3(), vec3()).prop_map(
        |(t, q, qd, q_ref, qd_ref, qdd_ref)| Input {
            t,
            q,
            qd,
            q_ref,
            qd_ref,
            qdd_ref,
        },
    )
}

/// Inputs near the reference (errors of the order of psi), where Ok is common.
fn near_input() -> impl Strategy<Value = Input> {
    (
        0.0..30.0f64,
        prop::collection::vec(-1.2..1.2f64, 3),
        prop::collection::vec(-50.0..50.0f64, 3),
        vec3(),
        prop::collection::vec(-3.0..3.0f64, 3),
        prop::collection::vec(-10.0..10.0f64, 3),
    )
        .prop_map(|(t, v, w, q_ref, qd_ref, qdd_ref)| {
            let p = PpItsmcParams::default();
            let psi = psi_functions(&p);
            let x: Vec<_> = psi.iter().map(|f| f.eval(t)).collect();
            let q = (0..3).map(|i| q_ref[i] + v[i] * x[i].psi).collect();
            let qd = (0..3).map(|i| qd_ref[i] + w[i] * x[i].psi).collect();
            Input {
                t,
                q,
                qd,
                q_ref,
                qd_ref,
                qdd_ref,
            }
        })
}

fn check_calls(c: &mut dyn Controller, inputs: &[Input]) -> Result<usize, TestCaseError> {
    let mut oks = 0;
    for x in inputs {
        let before = c.state();
        let signals_before = signals(c);
        let mut tau = vec![123.0; 3];
        match c.torque_into(x.t, &x.q, &x.qd, &x.q_ref, &x.qd_ref, &x.qdd_ref, &mut tau) {
            Ok(()) => {
                prop_assert!(
                    tau.iter().all(|v| v.is_finite()),
                    "non-finite tau {:?} for {:?}",
                    tau,
                    x
                );
                prop_assert!(
                    c.state().iter().all(|v| v.is_finite()),
                    "non-finite state after {:?}",
                    x
                );
                oks += 1;
            }
            Err(_) => {
                prop_assert_eq!(&tau, &vec![123.0; 3], "tau written on error");
                prop_assert_eq!(c.state(), before, "state changed on error");
                prop_assert_eq!(signals(c), signals_before, "signals changed on error");
            }
        }
    }
    Ok(oks)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 300,
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn arbitrary_finite_inputs_never_panic_or_give_nan(
        inputs in prop::collection::vec(input(), 1..6),
        phi in prop::collection::vec(0.0..1e3f64, 3),
        integrals in prop::collection::vec(finite(), 6),
    ) {
        for (_, mut c) in controllers() {
            check_calls(c.as_mut(), &inputs)?;
        }
        // From an arbitrary (finite, phi >= 0) state too.
        let mut pp = PpItsmc::new(default_arm(), PpItsmcParams::default()).unwrap();
        let st = pp_state(false, 0.0, [&integrals[..3], &integrals[3..], &phi, &[0.0; 3], &[0.0; 3], &[0.0; 3]]);
        pp.set_state(&st).unwrap();
        check_calls(&mut pp, &inputs)?;
    }

    #[test]
    fn inputs_near_the_reference_give_finite_torques(
        mut inputs in prop::collection::vec(near_input(), 1..8),
    ) {
        inputs.sort_by(|a, b| a.t.partial_cmp(&b.t).unwrap());
        for (_, mut c) in controllers() {
            check_calls(c.as_mut(), &inputs)?;
        }
    }
}

// ---------------------------------------------------------------------------
// The registry: every controller by name, one layout for all.
// ---------------------------------------------------------------------------

#[test]
fn every_registered_controller_builds_by_name_and_matches_its_declared_shape() {
    let arm = default_arm();
    let names = registry::names();
    assert!(
        names.contains(&"itsmc") && names.contains(&"pp_itsmc"),
        "{names:?}"
    );
    for name in names {
        let c = prescribed::control::AnyController::build(name, arm.clone(), &toml::Table::new())
            .unwrap_or_else(|e| panic!("`{name}` with its defaults: {e}"));
        assert_eq!(c.kind(), *name);
        let (len, blocks) = registry::shape_of(name, 3).unwrap();
        assert_eq!(
            c.state_len(),
            len,
            "`{name}`: state_len_for disagrees with state_len"
        );
        assert_eq!(
            c.signal_blocks(),
            blocks,
            "`{name}`: SIGNAL_BLOCKS disagree"
        );
        assert_eq!(c.signal_names().len(), blocks.len() * 3);
        assert!(registry::max_state_len(3) >= len);
        assert!(registry::max_signals_len(3) >= blocks.len() * 3);
        // Its parameters round-trip through TOML.
        let p = c.params().unwrap();
        assert_eq!(p.name(), *name);
        let again = registry::params_from_table(name, &p.to_table()).unwrap();
        assert_eq!(again, p);
    }
}

#[test]
fn an_unknown_controller_name_is_refused_with_the_known_ones() {
    let msg =
        prescribed::control::AnyController::build("pid_magic", default_arm(), &toml::Table::new())
            .unwrap_err()
            .to_string();
    assert!(msg.contains("pid_magic"), "{msg}");
    for name in registry::names() {
        assert!(
            msg.contains(name),
            "the message should list `{name}`: {msg}"
        );
    }
}

#[test]
fn a_table_overrides_the_defaults_and_unknown_keys_are_refused() {
    let mut t = toml::Table::new();
    t.insert("kp".into(), toml::Value::Float(7.0));
    let c = prescribed::control::AnyController::build("itsmc", default_arm(), &t).unwrap();
    match c.params().unwrap() {
        AnyParams::Itsmc(p) => {
            assert_eq!(p.kp, 7.0);
            assert_eq!(p.delta, 16.0);
        }
        other => panic!("{other:?}"),
    }
    t.insert("kpp".into(), toml::Value::Float(7.0));
    let msg = prescribed::control::AnyController::build("itsmc", default_arm(), &t)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("kpp"), "{msg}");
    // Built, so validated: a rule broken by a table is refused with its name.
    let mut bad = toml::Table::new();
    bad.insert("w".into(), toml::Value::Float(1.5));
    let msg = prescribed::control::AnyController::build("pp_itsmc", default_arm(), &bad)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("`w`"), "{msg}");
}

#[test]
fn a_file_without_the_asked_table_says_which_tables_it_has() {
    let msg = registry::params_from_toml("itsmc", "[pp_itsmc]\nkp = 3.0\n", "<f.toml>")
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("no [itsmc] table") && msg.contains("[pp_itsmc]"),
        "{msg}"
    );
    // Top-level keys are the controller's own.
    match registry::params_from_toml("itsmc", "kp = 3.0\n", "<f.toml>").unwrap() {
        AnyParams::Itsmc(p) => assert_eq!(p.kp, 3.0),
        other => panic!("{other:?}"),
    }
    // A wrong type in the table keeps its line.
    let msg =
        registry::params_from_toml("itsmc", "[run]\nx = 1\n[itsmc]\nkp = \"no\"\n", "<f.toml>")
            .unwrap_err()
            .to_string();
    assert!(msg.contains("line 4"), "{msg}");
}

#[test]
fn an_experiment_reads_one_table_per_controller_and_refuses_unknown_tables() {
    let cfg = ExperimentConfig::from_toml_str("[itsmc]\nkp = 9.0\n", "<e>", 3).unwrap();
    assert_eq!(cfg.itsmc().kp, 9.0);
    assert_eq!(cfg.pp_itsmc(), PpItsmcParams::default());
    assert_eq!(cfg.controller_names(), vec!["itsmc", "pp_itsmc"]);
    // Written with both paper tables spelled out, and read back equal.
    let text = cfg.to_toml();
    assert!(
        text.contains("[itsmc]") && text.contains("[pp_itsmc]"),
        "{text}"
    );
    let back = ExperimentConfig::from_toml_str(&text, "<e2>", 3).unwrap();
    assert_eq!(back.itsmc(), cfg.itsmc());
    assert_eq!(back.pp_itsmc(), cfg.pp_itsmc());
    let msg =
        ExperimentConfig::from_toml_str("[run]\nduration = 1.0\n\n[itsmcc]\nkp = 1.0\n", "<e>", 3)
            .unwrap_err()
            .to_string();
    assert!(msg.contains("unknown table `itsmcc`"), "{msg}");
    assert!(
        msg.contains("pp_itsmc"),
        "the known controllers are listed: {msg}"
    );
    // A controller table's rule is placed in the file with its full key.
    let msg = ExperimentConfig::from_toml_str("[itsmc]\n\nw = 2.0\n", "<e>", 3)
        .unwrap_err()
        .to_string();
    assert!(msg.contains("line 3") && msg.contains("itsmc.w"), "{msg}");
}
