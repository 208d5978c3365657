//! `pp_itsmc_robust`: every fix off gives the paper's PP-ITSMC bit for bit;
//! the closed-loop identity `s' = -u_ar` with the decaying surface offset and
//! the saturation compensator's unforced chi(t) (its closed forms are tested
//! in `tests/saturation_compensator.rs`); s(0) = 0; the
//! anti-windup; parameter refusals; and 20 s RK4 runs of the paper's case on
//! the analytic arm (ideal loop; a torque limit).

#![allow(clippy::needless_range_loop)]

use crate::common;

use std::sync::Arc;

use common::{add, assert_close, Sampler};
use prescribed::closed_loop::{ClosedLoop, LoopConfig, TorqueLimit};
use prescribed::control::{
    sgn, Controller, LawParams, PpItsmc, PpItsmcParams, PpItsmcRobust, PpItsmcRobustParams,
};
use prescribed::episode::run;
use prescribed::model::SerialChain;
use prescribed::performance::{ErrorTransform, PerformanceFunction};
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath};

const OFFSET: [f64; 3] = [0.2, -0.1, 0.15];

fn arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn reference() -> IkTrajectory {
    IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap()
}

fn paper_plant(reference: &IkTrajectory) -> RigidPlant {
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + OFFSET[i]).collect();
    let effects = PlantEffects::new(EffectsConfig::default(), 3).unwrap();
    RigidPlant::new(
        SerialChain::default_arm().scaled(1.3).unwrap(),
        effects,
        &q0,
        &[0.0; 3],
    )
    .unwrap()
}

#[test]
fn every_fix_off_is_the_paper_controller_bit_for_bit() {
    let reference = reference();
    let mut a = PpItsmc::new(arm(), PpItsmcParams::default()).unwrap();
    let mut b = PpItsmcRobust::new(arm(), PpItsmcRobustParams::default().all_off()).unwrap();
    let (la, _) = run(&mut a, &mut paper_plant(&reference), &reference, 1e-3, 3000).unwrap();
    let (lb, _) = run(&mut b, &mut paper_plant(&reference), &reference, 1e-3, 3000).unwrap();
    assert_eq!(la.tau, lb.tau);
    // The paper's signals are the first ten blocks of the robust one's.
    for (x, y) in la.signals.iter().zip(&lb.signals) {
        assert_eq!(x[..], y[..x.len()]);
    }
}

/// The flat state of the robust controller (layout of `state_len`).
fn state(t_prev: f64, blocks: [&[f64]; 33]) -> Vec<f64> {
    let mut s = vec![1.0, t_prev];
    for b in blocks {
        s.extend_from_slice(b);
    }
    s
}

/// `s' = -u_ar` on the nominal plant along the closed-loop motion, with the
/// surface offset c(t) and the compensator's chi(t) decaying unforced (fixes 4
/// and 5: the surface is built on z = e - chi), by a central difference of s
/// (the state's stored integrands f = 0, so the integrals are i_s, i_r at t).
#[test]
fn nominal_closed_loop_gives_s_dot_equal_minus_u_ar_with_offset_and_compensator() {
    let chain = arm();
    let reference = reference();
    let params = PpItsmcRobustParams {
        torque_limit: Some(1e9),
        ..Default::default()
    };
    let (kappa, omega) = (params.surface_offset_decay, params.widen_recovery);
    let mut ctrl = PpItsmcRobust::new(chain.clone(), params.clone()).unwrap();
    let transform = ErrorTransform::new(params.delta_l, params.delta_u).unwrap();
    let psi: Vec<PerformanceFunction> = (0..3)
        .map(|i| PerformanceFunction::new(params.psi0[i], params.psi_inf[i], params.mu).unwrap())
        .collect();
    let mut rng = Sampler::new(41);
    let (h, gap) = (1e-6, 1e-3);
    for k in 0..60 {
        let t = rng.uniform(0.01, 1.0);
        let r = reference.eval(t).unwrap();
        let i_s = rng.vec(3, -1.0, 1.0);
        let i_r = rng.vec(3, -5.0, 5.0);
        let phi = rng.vec(3, 1.0, 3.0);
        let c_prev = rng.vec(3, -2.0, 2.0);
        let chi0 = rng.vec(3, -0.02, 0.02);
        let chid0 = rng.vec(3, -0.2, 0.2);
        let z = vec![0.0; 3];
        let never = vec![-1.0; 3];
        ctrl.set_state(&state(
            t - gap,
            [
                &i_s, &i_r, &phi, &z, &z, &z, &c_prev, &z, &z, &z, &never, &never, &chi0, &chid0,
                &z, &z, &z, &z, &never, &z, &z, &z, &z, &z, &z, &z, &z, &z, &z, &z, &z, &z, &z,
            ],
        ))
        .unwrap();
        // The offset and chi at time x (their closed forms; chi unforced:
        // (chi0 + (chi0' + omega chi0) tau) e^{-omega tau}).
        let c_at = |x: f64, i: usize| c_prev[i] * (-kappa * (x - t + gap)).exp();
        let chi_at = |x: f64, i: usize| {
            let tau = x - t + gap;
            (chi0[i] + (chid0[i] + omega * chi0[i]) * tau) * (-omega * tau).exp()
        };
        let chid_at = |x: f64, i: usize| {
            let tau = x - t + gap;
            (chid0[i] - omega * (chid0[i] + omega * chi0[i]) * tau) * (-omega * tau).exp()
        };
        let q: Vec<f64> = (0..3)
            .map(|i| r.q[i] + chi_at(t, i) + rng.uniform(-0.8, 0.8) * psi[i].eval(t).psi)
            .collect();
        let qd: Vec<f64> = (0..3).map(|i| r.qd[i] + rng.uniform(-0.3, 0.3)).collect();
        let tau = ctrl.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let m = chain.mass_matrix(&q);
        let b = chain.bias(&q, &qd);
        let rhs = nalgebra::DVector::from_iterator(3, (0..3).map(|i| tau[i] - b[i]));
        let qdd: Vec<f64> = m.cholesky().unwrap().solve(&rhs).iter().copied().collect();
        // The surface integrand at the current point (I' = KI1 pi1 + KI2 [pi1']^w).
        let te_now: Vec<_> = (0..3)
            .map(|i| {
                let (e, de) = (
                    q[i] - r.q[i] - chi_at(t, i),
                    qd[i] - r.qd[i] - chid_at(t, i),
                );
                transform.apply(i, t, e, de, psi[i].eval(t)).unwrap()
            })
            .collect();
        let s_at = |x: f64, qq: &[f64], vv: &[f64]| -> Vec<f64> {
            let rr = reference.eval(x).unwrap();
            (0..3)
                .map(|i| {
                    let (e, de) = (
                        qq[i] - rr.q[i] - chi_at(x, i),
                        vv[i] - rr.qd[i] - chid_at(x, i),
                    );
                    let te = transform.apply(i, x, e, de, psi[i].eval(x)).unwrap();
                    let f = params.ki1 * te_now[i].pi1
                        + params.ki2 * te_now[i].dpi1.abs().powf(params.w) * sgn(te_now[i].dpi1);
                    params.kp * te.pi1 + i_s[i] + f * (x - t) + te.dpi1 + c_at(x, i)
                })
                .collect()
        };
        let s0 = s_at(t, &q, &qd);
        let logged = ctrl.signal_block(0);
        for i in 0..3 {
            assert_close(logged[i], s0[i], 1e-12, &format!("state {k}: logged s"));
        }
        let sp = s_at(
            t + h,
            &add(&add(&q, &qd, h), &qdd, 0.5 * h * h),
            &add(&qd, &qdd, h),
        );
        let sm = s_at(
            t - h,
            &add(&add(&q, &qd, -h), &qdd, 0.5 * h * h),
            &add(&qd, &qdd, -h),
        );
        for i in 0..3 {
            let ds = (sp[i] - sm[i]) / (2.0 * h);
            let u_ar = params.alpha10 * phi[i].sqrt() * s0[i].abs().sqrt() * sgn(s0[i])
                + params.alpha20 * phi[i] * s0[i]
                + i_r[i];
            assert_close(
                ds,
                -u_ar,
                1e-6,
                &format!("state {k} joint {i}: s' vs -u_ar"),
            );
        }
    }
}

#[test]
fn the_surface_starts_at_zero_and_the_offset_decays() {
    let reference = reference();
    let mut ctrl = PpItsmcRobust::new(arm(), PpItsmcRobustParams::default()).unwrap();
    let (log, _) = run(&mut ctrl, &mut paper_plant(&reference), &reference, 1e-3, 2).unwrap();
    assert!(
        log.signals[0][..3].iter().all(|&s| s == 0.0),
        "{:?}",
        &log.signals[0][..3]
    );
    let mut off = PpItsmcRobust::new(
        arm(),
        PpItsmcRobustParams {
            zero_initial_surface: false,
            ..Default::default()
        },
    )
    .unwrap();
    let (log, _) = run(&mut off, &mut paper_plant(&reference), &reference, 1e-3, 1).unwrap();
    assert!(log.signals[0][..3].iter().all(|&s| s.abs() > 1.0));
}

#[test]
fn anti_windup_freezes_the_integrals_and_phi_while_a_torque_saturates() {
    let reference = reference();
    let r = reference.eval(0.0).unwrap();
    let q: Vec<f64> = (0..3).map(|i| r.q[i] + OFFSET[i]).collect();
    for anti_windup in [true, false] {
        let mut ctrl = PpItsmcRobust::new(
            arm(),
            PpItsmcRobustParams {
                torque_limit: Some(1.0),
                anti_windup,
                ..Default::default()
            },
        )
        .unwrap();
        ctrl.torque(0.0, &q, &[0.0; 3], &r.q, &r.qd, &r.qdd)
            .unwrap();
        let st = ctrl.state();
        let block = |b: usize| &st[2 + 3 * b..2 + 3 * (b + 1)];
        // Blocks: 3 f_surface, 4 f_reach, 5 phi_rate, 8 saturated.
        assert!(block(8).contains(&1.0));
        if anti_windup {
            assert!(block(3).iter().chain(block(4)).all(|&x| x == 0.0));
            assert!(block(5).iter().all(|&x| x <= 0.0));
        } else {
            assert!(block(3).iter().chain(block(4)).any(|&x| x != 0.0));
        }
    }
}

#[test]
fn parameters_are_checked_and_unknown_keys_refused() {
    let n = 3;
    let bad = [
        PpItsmcRobustParams {
            phi_cap: 1.0,
            ..Default::default()
        },
        PpItsmcRobustParams {
            leakage: -1.0,
            ..Default::default()
        },
        PpItsmcRobustParams {
            widen_recovery: -1.0,
            ..Default::default()
        },
        PpItsmcRobustParams {
            torque_limit: Some(0.0),
            ..Default::default()
        },
        PpItsmcRobustParams {
            sensor_sigma_q: f64::NAN,
            ..Default::default()
        },
        PpItsmcRobustParams {
            psi0: vec![0.3; 2],
            ..Default::default()
        },
    ];
    for p in bad {
        assert!(PpItsmcRobust::new(arm(), p.clone()).is_err(), "{p:?}");
        assert!(p.validate(n).is_err());
    }
    assert!(toml::from_str::<PpItsmcRobustParams>("leakge = 1.0").is_err());
    let p: PpItsmcRobustParams = toml::from_str("leakage = 2.0\ntorque_limit = 150.0").unwrap();
    assert_eq!((p.leakage, p.torque_limit), (2.0, Some(150.0)));
    // The dead band follows the sensor figures: z r0 sqrt(Kp^2 sq^2 + sqd^2) / psi_inf.
    let c = PpItsmcRobust::new(
        arm(),
        PpItsmcRobustParams {
            sensor_sigma_q: 1e-5,
            ..Default::default()
        },
    )
    .unwrap();
    assert_close(
        c.dead_band()[0],
        3.0 * 20.0 * 1e-5 / 0.005,
        1e-12,
        "dead band",
    );
}

fn rms_and_tv_after(log: &prescribed::episode::EpisodeLog, t0: f64) -> ([f64; 3], [f64; 3]) {
    let mut sum = [0.0; 3];
    let mut tv = [0.0; 3];
    let mut count = 0usize;
    for k in 0..log.t.len() {
        if log.t[k] < t0 {
            continue;
        }
        for i in 0..3 {
            let e = log.q[k][i] - log.q_ref[k][i];
            sum[i] += e * e;
            if k > 0 && log.t[k - 1] >= t0 {
                tv[i] += (log.tau[k][i] - log.tau[k - 1][i]).abs();
            }
        }
        count += 1;
    }
    (sum.map(|s| (s / count as f64).sqrt()), tv)
}

/// The paper's case on the analytic RK4 arm (1.3x heavier links, friction,
/// disturbance), 20 s at 1 ms: the robust controller keeps the envelope,
/// tracks within 2x the paper's controller after the transient, and its
/// torque's total variation is no higher.
#[test]
fn paper_case_on_the_rk4_arm_within_twice_the_paper_controller() {
    let reference = reference();
    let mut a = PpItsmc::new(arm(), PpItsmcParams::default()).unwrap();
    let mut b = PpItsmcRobust::new(arm(), PpItsmcRobustParams::default()).unwrap();
    let (la, oa) = run(
        &mut a,
        &mut paper_plant(&reference),
        &reference,
        1e-3,
        20_000,
    )
    .unwrap();
    let (lb, ob) = run(
        &mut b,
        &mut paper_plant(&reference),
        &reference,
        1e-3,
        20_000,
    )
    .unwrap();
    assert_eq!(oa, prescribed::episode::Outcome::Completed);
    assert_eq!(ob, prescribed::episode::Outcome::Completed);
    let psi: Vec<PerformanceFunction> = (0..3)
        .map(|i| {
            let p = PpItsmcRobustParams::default();
            PerformanceFunction::new(p.psi0[i], p.psi_inf[i], p.mu).unwrap()
        })
        .collect();
    for k in 0..lb.t.len() {
        for i in 0..3 {
            let e = lb.q[k][i] - lb.q_ref[k][i];
            assert!(
                e.abs() < psi[i].eval(lb.t[k]).psi,
                "t {} joint {i}",
                lb.t[k]
            );
        }
    }
    let (rms_a, tv_a) = rms_and_tv_after(&la, 2.0);
    let (rms_b, tv_b) = rms_and_tv_after(&lb, 2.0);
    println!("RMS ss: paper {rms_a:?} robust {rms_b:?}; TV: paper {tv_a:?} robust {tv_b:?}");
    for i in 0..3 {
        assert!(
            rms_b[i] <= 2.0 * rms_a[i],
            "joint {i}: {} vs {}",
            rms_b[i],
            rms_a[i]
        );
        assert!(
            tv_b[i] <= tv_a[i],
            "joint {i}: TV {} vs {}",
            tv_b[i],
            tv_a[i]
        );
    }
}

/// The loop on the RK4 arm: `ClosedLoop::step`, then the plant advances with
/// the applied torque.
fn run_loop(lp: &mut ClosedLoop, plant: &mut RigidPlant, steps: usize) -> Result<(), String> {
    let mut tau = vec![0.0; 3];
    let mut applied = vec![0.0; 3];
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        lp.step(
            t,
            &plant.q.clone(),
            &plant.qd.clone(),
            &mut tau,
            &mut applied,
        )
        .map_err(|e| format!("t = {t}: {e}"))?;
        // RigidPlant adds its own effects: the loop's applied force is for MuJoCo.
        plant.step(&tau, 1e-3).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Under a 150 N m torque limit the paper's controller leaves psi; the
/// robust one widens psi only while a torque saturates and is back at psi
/// by the end of 20 s.
#[test]
fn under_a_torque_limit_the_envelope_widens_only_while_saturated_and_returns() {
    let reference = Arc::new(reference());
    let cfg = LoopConfig {
        torque_limit: Some(TorqueLimit::All(150.0)),
        ..Default::default()
    };
    let none = || PlantEffects::new(EffectsConfig::none(), 3).unwrap();
    let paper = PpItsmc::new(arm(), PpItsmcParams::default()).unwrap();
    let mut lp =
        ClosedLoop::with_config(paper.into(), reference.clone(), none(), cfg.clone()).unwrap();
    let failed = run_loop(&mut lp, &mut paper_plant(&reference), 20_000);
    let robust = PpItsmcRobust::new(
        arm(),
        PpItsmcRobustParams {
            torque_limit: Some(150.0),
            ..Default::default()
        },
    )
    .unwrap();
    let mut lp = ClosedLoop::with_config(robust.into(), reference.clone(), none(), cfg).unwrap();
    run_loop(&mut lp, &mut paper_plant(&reference), 20_000).unwrap();
    let prescribed::control::AnyController::PpItsmcRobust(c) = lp.controller() else {
        unreachable!()
    };
    let w = c.widening();
    println!("paper controller: {failed:?}; widening: {w:?}");
    assert!(
        failed.is_err(),
        "the paper's controller was expected to leave psi"
    );
    assert!(w.iter().any(|j| j.peak > 0.0), "expected a widening");
    for j in &w {
        assert!(j.returned);
        if let (Some(ts), Some(tw)) = (j.last_saturated, j.last_widened) {
            // Back within the stated return time of the last saturated call.
            assert!(
                tw - ts <= j.return_bound + 1e-9,
                "{j:?}: back after {} s > the stated {} s",
                tw - ts,
                j.return_bound
            );
        }
    }
}

/// With `compensator_delay` d, the surface is built on e - chi of d calls
/// ago (the measured e is that old): the logged v is (e - chi_{k-d}) / psi.
#[test]
fn the_compensator_is_aligned_with_the_measurement_delay() {
    let reference = reference();
    let (t, h) = (0.5, 1e-3);
    let r = reference.eval(t).unwrap();
    let omega = PpItsmcRobustParams::default().widen_recovery;
    // chi of calls k-1 (the state's chi), k-2, k-3, k-4 (its history).
    let chi: [f64; 4] = [1e-3, 2e-3, 3e-3, 4e-3];
    for d in 0..=3usize {
        let params = PpItsmcRobustParams {
            torque_limit: Some(1e9),
            compensator_delay: d,
            ..Default::default()
        };
        let psi = PerformanceFunction::new(params.psi0[0], params.psi_inf[0], params.mu).unwrap();
        let mut ctrl = PpItsmcRobust::new(arm(), params).unwrap();
        let z = [0.0; 3];
        let never = [-1.0; 3];
        let one = [1.0; 3];
        let c = |k: usize| [chi[k]; 3];
        // Blocks (docs/pp_itsmc_robust.md, "State layout"): 2 phi, 10
        // t_saturated, 11 t_widened, 12 chi (call k-1), 18 t_a, 20.. chi_hist.
        let (c1, c2, c3) = (c(1), c(2), c(3));
        let c0 = c(0);
        let mut blocks: [&[f64]; 33] = [&z; 33];
        blocks[2] = &one;
        for b in [10, 11, 18] {
            blocks[b] = &never;
        }
        blocks[12] = &c0;
        blocks[20] = &c1;
        blocks[21] = &c2;
        blocks[22] = &c3;
        ctrl.set_state(&state(t - h, blocks)).unwrap();
        let q: Vec<f64> = (0..3).map(|i| r.q[i] + 2e-3).collect();
        ctrl.torque(t, &q, &r.qd, &r.q, &r.qd, &r.qdd).unwrap();
        let chi_now = chi[0] * (-omega * h).exp() * (1.0 + omega * h);
        let used = if d == 0 { chi_now } else { chi[d - 1] };
        let v = ctrl.signal_block(2);
        assert_close(
            v[0],
            (2e-3 - used) / psi.eval(t).psi,
            1e-12,
            &format!("v with d = {d}"),
        );
    }
    let bad = PpItsmcRobustParams {
        compensator_delay: 5,
        ..Default::default()
    };
    assert!(PpItsmcRobust::new(arm(), bad).is_err());
}

/// The nominal arm stepped as MuJoCo steps it (semi-implicit Euler):
/// `qd += h M^-1 (tau - b(q, qd)); q += h qd`.
fn euler_step(chain: &SerialChain, q: &mut [f64], qd: &mut [f64], tau: &[f64], h: f64) {
    let m = chain.mass_matrix(q);
    let b = chain.bias(q, qd);
    let rhs = nalgebra::DVector::from_iterator(q.len(), (0..q.len()).map(|i| tau[i] - b[i]));
    let qdd = m.cholesky().unwrap().solve(&rhs);
    for i in 0..q.len() {
        qd[i] += h * qdd[i];
        q[i] += h * qd[i];
    }
}

/// Fix 6 on the nominal arm (semi-implicit Euler, the model exact, no
/// low-pass): fed measurements d periods old, with `delay_prediction` d it
/// gives the torques of the same controller fed the current state, to
/// rounding (1e-10 relative), for d = 1..4 over the first 0.1 s of the
/// paper's case under a torque limit (the t = 0 kick clamps, so the clamped
/// calls' acceleration is predicted too). Beyond ~0.14 s the two runs part
/// however exact the prediction: near s = 0, [s]^(1/2) and sgn(s) amplify a
/// rounding difference by ~1.4 a step (measured: 1e-13 at 0.1 s, 2e-6 at
/// 0.146 s). One period too few predicted is 1e-3 off or worse. The arm is
/// at rest at q(0) before t = 0, as the delay line holds it.
#[test]
fn the_delay_predictor_sees_the_current_state_on_the_nominal_arm() {
    let chain = arm();
    let reference = reference();
    let (h, steps) = (1e-3, 100);
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + OFFSET[i]).collect();
    let base = PpItsmcRobustParams {
        torque_limit: Some(150.0),
        prediction_bandwidth: 0.0,
        ..Default::default()
    };
    // The largest relative torque difference of a run with a measurement d
    // periods old and `predicted` periods predicted.
    let worst = |d: usize, predicted: usize| -> (f64, usize) {
        let mut now = PpItsmcRobust::new(chain.clone(), base.clone()).unwrap();
        let mut late = PpItsmcRobust::new(
            chain.clone(),
            PpItsmcRobustParams {
                delay_prediction: predicted,
                ..base.clone()
            },
        )
        .unwrap();
        let (mut q, mut qd) = (q0.clone(), vec![0.0; 3]);
        let mut past: Vec<(Vec<f64>, Vec<f64>)> = vec![(q0.clone(), vec![0.0; 3]); d];
        let (mut worst, mut clamped) = (0.0f64, 0);
        for k in 0..steps {
            let t = k as f64 * h;
            let r = reference.eval(t).unwrap();
            past.push((q.clone(), qd.clone()));
            let (qm, qdm) = past.remove(0);
            let a = now.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
            let b = late.torque(t, &qm, &qdm, &r.q, &r.qd, &r.qdd).unwrap();
            for i in 0..3 {
                worst = worst.max((a[i] - b[i]).abs() / (1.0 + a[i].abs()));
            }
            clamped += usize::from(a.iter().any(|x| x.abs() > 150.0));
            let sat: Vec<f64> = a.iter().map(|x| x.clamp(-150.0, 150.0)).collect();
            euler_step(&chain, &mut q, &mut qd, &sat, h);
        }
        (worst, clamped)
    };
    for d in 1..=4usize {
        let (w, clamped) = worst(d, d);
        assert!(clamped > 0, "the case was meant to clamp");
        assert!(w <= 1e-10, "d = {d}: torques differ by {w:e} (relative)");
        let (w, _) = worst(d, d - 1);
        assert!(
            w > 1e-3,
            "d = {d}, one period too few predicted: only {w:e} off"
        );
    }
}

/// Fix 6's low-pass: a constant acceleration the plant does not follow (a
/// bias) is not predicted once the low-pass has settled, and the predictor is
/// refused beyond its history.
#[test]
fn the_delay_predictor_leaves_a_constant_bias_out() {
    use prescribed::control::delay_predictor::predict;
    // The closed form: from rest, a held for d periods moves q by h^2 a d(d+1)/2.
    let (h, a) = (1e-3, 7.0);
    for d in 0..=4usize {
        let (q, qd) = predict(0.1, 0.0, &vec![a; d], h);
        assert_close(qd, h * a * d as f64, 1e-15, "qd");
        assert_close(q, 0.1 + h * h * a * (d * (d + 1)) as f64 / 2.0, 1e-15, "q");
    }
    let bad = PpItsmcRobustParams {
        delay_prediction: 5,
        ..Default::default()
    };
    assert!(PpItsmcRobust::new(arm(), bad).is_err());
    let bad = PpItsmcRobustParams {
        prediction_bandwidth: -1.0,
        ..Default::default()
    };
    assert!(PpItsmcRobust::new(arm(), bad).is_err());
}

/// Fix 1c: with a bound b_min on the model error, phi starts at and never
/// falls below the lower edge of the delay-free sampled surface loop's
/// stable band for b_min (just below it the loop is unstable, just above it
/// stable; at least Routh's continuous floor); b_min = 1 is phi0; a bound
/// no phi up to the cap can meet is refused, naming the parameter.
#[test]
fn the_phi_floor_is_the_surface_loops_stable_edge_for_the_model_error_bound() {
    use prescribed::control::surface_loop::{continuous_gain_limit, SurfaceLoop};
    let b = 0.25;
    let params = PpItsmcRobustParams {
        plant_gain_min: b,
        ..Default::default()
    };
    let ctrl = PpItsmcRobust::new(arm(), params.clone()).unwrap();
    let floor = ctrl.phi_low()[0];
    let lp = SurfaceLoop {
        kp: params.kp,
        alpha20: params.alpha20,
        alpha40: params.alpha40,
        h: params.design_period,
        plant_gain: b,
        delay: 0,
        predicted: false,
        bandwidth: 0.0,
    };
    assert!(floor > 1.0, "{floor}");
    assert!(lp.spectral_radius(floor * (1.0 - 1e-6)) >= 1.0);
    assert!(lp.spectral_radius(floor * (1.0 + 1e-6)) < 1.0);
    assert!(continuous_gain_limit(params.kp, params.alpha20, params.alpha40, floor) < b);
    // A run on the paper's plant: phi never below the floor.
    let reference = reference();
    let mut c = PpItsmcRobust::new(arm(), params).unwrap();
    let (log, _) = run(&mut c, &mut paper_plant(&reference), &reference, 1e-3, 2000).unwrap();
    let phi_block = 5 * 3; // signal block 5 (phi) of n = 3
    for row in &log.signals {
        for i in 0..3 {
            assert!(
                row[phi_block + i] >= floor * (1.0 - 1e-12),
                "{}",
                row[phi_block + i]
            );
        }
    }
    let plain = PpItsmcRobust::new(arm(), PpItsmcRobustParams::default()).unwrap();
    assert_eq!(plain.phi_low(), &PpItsmcRobustParams::default().phi0[..]);
    for bad in [0.01, 0.0, 1.5, f64::NAN] {
        let err = PpItsmcRobust::new(
            arm(),
            PpItsmcRobustParams {
                plant_gain_min: bad,
                ..Default::default()
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("plant_gain_min"), "{err}");
    }
}
