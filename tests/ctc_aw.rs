//! `ctc_aw`, computed-torque PID with anti-windup by conditional
//! integration (`src/control/ctc_aw.rs`, `docs/baselines.md`): without a
//! limit it is `ctc` bit for bit; with one, the applied torque stays inside
//! it and the integrator is held exactly when its joint is saturated in the
//! direction its error drives (so it does not wind up, where `ctc` behind
//! the same clamp does); the sign the hold rests on, `d u / d z = -Ki M^`,
//! by central differences; `[design] torque_limit` is told to it; bad
//! limits are refused naming the key.

#![allow(clippy::needless_range_loop)] // per-joint formulas read as indexed

use crate::common;

use std::sync::Arc;

use common::assert_close;
use prescribed::closed_loop::TorqueLimit;
use prescribed::config::ExperimentConfig;
use prescribed::control::ctc_aw::{CtcAw, CtcAwParams};
use prescribed::control::registry::AnyParams;
use prescribed::control::{AnyController, Controller, Ctc, CtcParams, Registered};
use prescribed::model::{SerialChain, Workspace};
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};

const DT: f64 = 0.001;

fn arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn exact() -> PlantEffects {
    let cfg = EffectsConfig {
        friction: false,
        disturbance: false,
        ..EffectsConfig::default()
    };
    PlantEffects::new(cfg, 3).unwrap()
}

/// The paper's plant: the model's inertia x 1.3, friction and disturbance.
fn uncertain_plant(arm: &SerialChain, q0: &[f64]) -> RigidPlant {
    let effects = PlantEffects::new(EffectsConfig::default(), 3).unwrap();
    RigidPlant::new(arm.scaled(1.3).unwrap(), effects, q0, &[0.0; 3]).unwrap()
}

/// A smooth reference (a few sines per joint) and its derivatives.
fn reference(t: f64) -> [[f64; 3]; 3] {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        let (a, w, c) = (0.3 + 0.1 * i as f64, 1.0 + 0.7 * i as f64, 0.2 * i as f64);
        r[0][i] = c + a * (w * t).sin();
        r[1][i] = a * w * (w * t).cos();
        r[2][i] = -a * w * w * (w * t).sin();
    }
    r
}

fn ctc_aw(limit: Option<TorqueLimit>) -> CtcAw {
    let p = CtcAwParams {
        torque_limit: limit,
        ..CtcAwParams::default()
    };
    CtcAw::new(arm(), p).unwrap()
}

/// Runs `ctc` and `ctc_aw` side by side on the plant `ctc` drives (so both
/// see the same states) and asserts every torque, state and integral equal,
/// bit for bit.
fn assert_equal_to_ctc(mut aw: CtcAw, what: &str) {
    let arm = arm();
    let mut ctc = Ctc::new(arm.clone(), CtcParams::default()).unwrap();
    let r0 = reference(0.0);
    let q0: Vec<f64> = (0..3).map(|i| r0[0][i] + [0.2, -0.1, 0.15][i]).collect();
    let mut plant = uncertain_plant(&arm, &q0);
    let (mut a, mut b) = ([0.0; 3], [0.0; 3]);
    for k in 0..3000 {
        let t = k as f64 * DT;
        let r = reference(t);
        ctc.torque_into(t, &plant.q, &plant.qd, &r[0], &r[1], &r[2], &mut a)
            .unwrap();
        aw.torque_into(t, &plant.q, &plant.qd, &r[0], &r[1], &r[2], &mut b)
            .unwrap();
        for i in 0..3 {
            assert_eq!(a[i].to_bits(), b[i].to_bits(), "{what}: tau{i} at step {k}");
        }
        let (sa, sb) = (ctc.state(), aw.state());
        assert!(
            sa.iter().zip(&sb).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{what}: state at step {k}: {sa:?} vs {sb:?}"
        );
        assert_eq!(aw.held(), vec![false; 3], "{what}: held at step {k}");
        plant.step(&a, DT).unwrap();
    }
}

#[test]
fn without_a_limit_it_is_ctc_bit_for_bit() {
    assert_equal_to_ctc(ctc_aw(None), "no limit");
    assert_equal_to_ctc(ctc_aw(Some(TorqueLimit::All(f64::INFINITY))), "inf");
    assert_equal_to_ctc(
        ctc_aw(Some(TorqueLimit::PerJoint(vec![f64::INFINITY; 3]))),
        "inf per joint",
    );
    // A limit the run never reaches changes nothing either.
    assert_equal_to_ctc(ctc_aw(Some(TorqueLimit::All(1e6))), "unreached limit");
    // By name, with its defaults: the same law.
    let c = AnyController::build("ctc_aw", arm(), &toml::Table::new()).unwrap();
    match c {
        AnyController::CtcAw(c) => assert_equal_to_ctc(c, "by name"),
        other => panic!("not ctc_aw: {}", other.kind()),
    }
}

/// Gravity at `q`, per joint.
fn gravity(arm: &SerialChain, q: &[f64]) -> Vec<f64> {
    let mut g = vec![0.0; 3];
    arm.rnea_into(&mut Workspace::new(3), q, None, None, true, &mut g);
    g
}

/// One run to a fixed target from a large initial error, behind a torque
/// limit `limit` (per joint). `aw`: ctc_aw told the limit; else ctc with
/// its torque clamped outside (the loop's limit, ctc unaware of it). Checks
/// the integrator's bookkeeping of ctc_aw at every step; returns the
/// largest |z| per joint, the number of held joint-steps and the final |e|.
fn saturated_run(limit: &[f64], aw: bool) -> ([f64; 3], usize, f64) {
    let arm = arm();
    let target = [0.4, 0.6, -0.5];
    let q0 = [target[0] - 1.0, target[1] + 0.8, target[2] - 0.9];
    let mut plant = RigidPlant::new((*arm).clone(), exact(), &q0, &[0.0; 3]).unwrap();
    let mut c: Box<dyn Controller> = if aw {
        Box::new(ctc_aw(Some(TorqueLimit::PerJoint(limit.to_vec()))))
    } else {
        Box::new(Ctc::new(arm.clone(), CtcParams::default()).unwrap())
    };
    let (zero, mut tau) = ([0.0; 3], [0.0; 3]);
    let (mut zmax, mut held) = ([0.0f64; 3], 0);
    // [has_prev, t_prev, z (3), integrand (3)] of the previous call.
    let mut before: Option<Vec<f64>> = None;
    for k in 0..6000 {
        let t = k as f64 * DT;
        let q = plant.q.clone();
        c.torque_into(t, &q, &plant.qd, &target, &zero, &zero, &mut tau)
            .unwrap();
        if !aw {
            for i in 0..3 {
                tau[i] = tau[i].clamp(-limit[i], limit[i]);
            }
        }
        let s = c.state();
        for i in 0..3 {
            zmax[i] = zmax[i].max(s[2 + i].abs());
            assert!(tau[i].abs() <= limit[i], "tau{i} = {} at step {k}", tau[i]);
            if !aw {
                continue;
            }
            // z advanced by exactly the previous call's integrand, which
            // is that call's error, or 0 when it held.
            if let Some(b) = &before {
                let dt = s[1] - b[1];
                assert_eq!(s[2 + i], b[2 + i] + b[5 + i] * dt, "z{i} at step {k}");
            }
            let e = q[i] - target[i];
            if s[5 + i] == 0.0 && e != 0.0 {
                held += 1;
                // Held: saturated (the clamp is active) with the error
                // driving the torque further out (u e < 0: tau = -sgn(e) L).
                assert_eq!(
                    tau[i].abs(),
                    limit[i],
                    "held unsaturated, joint {i}, step {k}"
                );
                assert!(
                    tau[i] * e < 0.0,
                    "held while driving back, joint {i}, step {k}"
                );
            } else {
                assert_eq!(s[5 + i], e, "integrand{i} at step {k}");
            }
        }
        if aw {
            before = Some(s);
        }
        plant.step(&tau, DT).unwrap();
    }
    let e_end = (0..3)
        .map(|i| (plant.q[i] - target[i]).abs())
        .fold(0.0, f64::max);
    (zmax, held, e_end)
}

#[test]
fn behind_a_low_limit_the_integrator_is_held_and_does_not_wind_up() {
    let arm = arm();
    // Twice the gravity torque at the target (enough to hold it, far too
    // little for the transient CTC asks for), at least 5 N m.
    let g = gravity(&arm, &[0.4, 0.6, -0.5]);
    let limit: Vec<f64> = g.iter().map(|x| (2.0 * x.abs()).max(5.0)).collect();
    let (z_aw, held, e_aw) = saturated_run(&limit, true);
    let (z_ctc, _, e_ctc) = saturated_run(&limit, false);
    assert!(
        held > 100,
        "the run must saturate and hold: {held} held joint-steps"
    );
    for i in 0..3 {
        assert!(
            z_aw[i] < 0.5 * z_ctc[i],
            "joint {i}: max |z| {} with anti-windup vs {} without",
            z_aw[i],
            z_ctc[i]
        );
    }
    // Measured: max |z| 0.006, 0.04, 0.10 rad s against 6.2, 0.35, 0.66;
    // after 6 s the largest |e| is 0.54 rad against 0.77 (the 5 N m yaw
    // joint has not settled in either run).
    assert!(
        e_aw < e_ctc,
        "final |e|: {e_aw} with anti-windup vs {e_ctc} without"
    );
}

#[test]
fn the_integrator_lowers_its_own_joints_torque_by_ki_m_ii() {
    // u is affine in z: d u / d z_j = -Ki M^(q) e_j (central differences of
    // the controller's torque in its restored state), so d u_i / d z_i =
    // -Ki M^_ii < 0, the sign the hold condition u_i e_i < 0 rests on.
    let arm = arm();
    let ki = CtcAwParams::default().ki;
    let (q, qd) = ([0.3, -0.7, 1.1], [0.2, -0.4, 0.5]);
    let (q_ref, qd_ref, qdd_ref) = ([0.1, -0.5, 0.9], [0.0, 0.1, -0.2], [0.3, 0.0, 0.1]);
    let m = arm.mass_matrix(&q);
    let z0 = [0.01, -0.02, 0.03];
    let torque = |z: &[f64]| {
        let mut c = ctc_aw(None);
        // No previous call: the first call uses the restored z as it is.
        let mut s = vec![0.0, 0.0];
        s.extend_from_slice(z);
        s.extend_from_slice(&[0.0; 3]);
        c.set_state(&s).unwrap();
        c.torque(0.0, &q, &qd, &q_ref, &qd_ref, &qdd_ref).unwrap()
    };
    let h = 1e-4;
    for j in 0..3 {
        let d = common::diff_vec(
            |x| {
                let mut z = z0;
                z[j] += x;
                torque(&z)
            },
            0.0,
            h,
        );
        for i in 0..3 {
            assert_close(d[i], -ki * m[(i, j)], 1e-7, &format!("d u{i} / d z{j}"));
        }
        assert!(d[j] < 0.0);
    }
}

#[test]
fn a_saturating_call_holds_only_the_joint_its_error_drives_out() {
    // Joint 1 far below its reference (e < 0: u_1 up against +L), joint 2
    // far above (u_2 against -L), joint 3 on it.
    let mut c = ctc_aw(Some(TorqueLimit::All(5.0)));
    let (q_ref, zero) = ([0.0, 0.5, 0.0], [0.0; 3]);
    let q = [-1.0, 1.5, 0.0];
    let tau = c.torque(0.0, &q, &zero, &q_ref, &zero, &zero).unwrap();
    assert_eq!(c.held(), vec![true, true, false], "tau = {tau:?}");
    assert_eq!(&tau[..2], &[5.0, -5.0]);
    let mut signals = vec![0.0; c.signal_names().len()];
    c.signals_into(&mut signals);
    assert_eq!(c.signal_names()[3..], ["held1", "held2", "held3"]);
    assert_eq!(&signals[3..], &[1.0, 1.0, 0.0], "the held signal");
    // The next call has integrated nothing for the held joints.
    c.torque(DT, &q, &zero, &q_ref, &zero, &zero).unwrap();
    assert_eq!(c.error_integral()[..2], [0.0, 0.0]);
    // A saturated joint whose error drives it back in integrates.
    let mut c = ctc_aw(Some(TorqueLimit::All(5.0)));
    let qd = [0.0, 0.0, 0.0];
    // Large velocity error makes u_1 < -L while e_1 < 0 (u e > 0: not held).
    let tau = c
        .torque(
            0.0,
            &[-0.01, 0.5, 0.0],
            &[50.0, 0.0, 0.0],
            &q_ref,
            &qd,
            &zero,
        )
        .unwrap();
    assert_eq!(tau[0], -5.0);
    assert!(!c.held()[0]);
}

fn told(text: &str) -> prescribed::Result<Option<TorqueLimit>> {
    let cfg = ExperimentConfig::from_toml_str(text, "exp.toml", 3)?;
    match cfg.told_params("ctc_aw", 3)? {
        AnyParams::CtcAw(p) => Ok(p.torque_limit),
        other => panic!("not ctc_aw's parameters: {other:?}"),
    }
}

#[test]
fn it_is_told_the_designs_torque_limit() {
    assert_eq!(told("").unwrap(), None, "the ideal design: no limit");
    assert_eq!(
        told("[design]\ntorque_limit = 80.0\n").unwrap(),
        Some(TorqueLimit::All(80.0))
    );
    assert_eq!(
        told("[design]\ntorque_limit = [87.0, 87.0, 12.0]\n").unwrap(),
        Some(TorqueLimit::PerJoint(vec![87.0, 87.0, 12.0]))
    );
    // The loop's limit is not told.
    assert_eq!(told("[loop]\ntorque_limit = 80.0\n").unwrap(), None);
    // design = "loop" tells the loop's.
    assert_eq!(
        told("design = \"loop\"\n\n[loop]\ntorque_limit = 40.0\n").unwrap(),
        Some(TorqueLimit::All(40.0))
    );
    // The file's own table wins.
    assert_eq!(
        told("[design]\ntorque_limit = 80.0\n\n[ctc_aw]\ntorque_limit = 30.0\n").unwrap(),
        Some(TorqueLimit::All(30.0))
    );
    // "model" unresolved, and a list for another arm, are refused.
    let e = told("[design]\ntorque_limit = \"model\"\n").unwrap_err();
    assert_eq!(e.param_name(), Some("design.torque_limit"), "{e}");
    let e = told("[design]\ntorque_limit = [80.0, 80.0]\n").unwrap_err();
    assert_eq!(e.param_name(), Some("design.torque_limit"), "{e}");
    let cfg =
        ExperimentConfig::from_toml_str("[design]\ntorque_limit = \"model\"\n", "exp.toml", 3)
            .unwrap()
            .with_model_limits(&[50.0, f64::INFINITY, 20.0])
            .unwrap();
    match cfg.told_params("ctc_aw", 3).unwrap() {
        AnyParams::CtcAw(p) => assert_eq!(
            p.torque_limit,
            Some(TorqueLimit::PerJoint(vec![50.0, f64::INFINITY, 20.0]))
        ),
        other => panic!("{other:?}"),
    }
    // Told, it is built and saturates there.
    let mut c = cfg.controller("ctc_aw", arm()).unwrap();
    let tau = c
        .torque(
            0.0,
            &[-2.0, -2.0, -2.0],
            &[0.0; 3],
            &[0.0; 3],
            &[0.0; 3],
            &[0.0; 3],
        )
        .unwrap();
    assert_eq!((tau[0], tau[2]), (50.0, 20.0), "{tau:?}");
}

#[test]
fn bad_limits_and_gains_are_refused_naming_the_key() {
    let refused = |t: &str, key: &str| {
        let table: toml::Table = t.parse().unwrap();
        let e = AnyController::build("ctc_aw", arm(), &table).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains(key), "no `{key}` in: {msg}");
        e
    };
    refused("torque_limit = -1.0", "torque_limit");
    refused("torque_limit = 0.0", "torque_limit");
    refused("torque_limit = nan", "torque_limit");
    refused("torque_limit = [10.0, -1.0, 10.0]", "torque_limit[1]");
    refused("torque_limit = [10.0, nan, 10.0]", "torque_limit[1]");
    refused("torque_limit = [10.0, 10.0]", "torque_limit");
    refused("torque_limit = \"model\"", "torque_limit");
    refused("ki = 9000.0", "ki");
    refused("kp = 0.0", "kp");
    refused("kd = nan", "kd");
    refused("tt = 1.0", "tt");
    // The same rules through the parameters.
    let p = CtcAwParams {
        torque_limit: Some(TorqueLimit::All(f64::NAN)),
        ..CtcAwParams::default()
    };
    let e = <CtcAw as Registered>::validate(&p, 3).unwrap_err();
    assert_eq!(e.param_name(), Some("torque_limit"));
    assert!(CtcAw::new(arm(), p).is_err());
    let ok = CtcAwParams {
        torque_limit: Some(TorqueLimit::PerJoint(vec![10.0, f64::INFINITY, 3.0])),
        ..CtcAwParams::default()
    };
    assert!(CtcAw::new(arm(), ok).is_ok());
}

#[test]
fn a_state_saved_while_saturated_continues_bit_for_bit() {
    let target = [0.4, 0.6, -0.5];
    let limit = Some(TorqueLimit::All(8.0));
    let mut plant = RigidPlant::new(
        SerialChain::default_arm(),
        exact(),
        &[-0.6, 1.4, -1.4],
        &[0.0; 3],
    )
    .unwrap();
    let mut a = ctc_aw(limit.clone());
    let zero = [0.0; 3];
    let mut tau = [0.0; 3];
    for k in 0..400 {
        a.torque_into(
            k as f64 * DT,
            &plant.q,
            &plant.qd,
            &target,
            &zero,
            &zero,
            &mut tau,
        )
        .unwrap();
        plant.step(&tau, DT).unwrap();
    }
    assert!(
        a.held().iter().any(|&h| h),
        "saved while holding: {:?}",
        a.held()
    );
    let mut b = ctc_aw(limit);
    b.set_state(&a.state()).unwrap();
    let (mut ta, mut tb) = ([0.0; 3], [0.0; 3]);
    for k in 400..1400 {
        let t = k as f64 * DT;
        a.torque_into(t, &plant.q, &plant.qd, &target, &zero, &zero, &mut ta)
            .unwrap();
        b.torque_into(t, &plant.q, &plant.qd, &target, &zero, &zero, &mut tb)
            .unwrap();
        assert_eq!(ta.map(f64::to_bits), tb.map(f64::to_bits), "step {k}");
        plant.step(&ta, DT).unwrap();
    }
}
