//! One control step of each controller (nominal model included), and for
//! reference the pieces it is made of: RNEA, the CRBA inertia matrix and one
//! evaluation of the IK reference.
//!
//! The controllers are fed the states of a recorded closed loop (the paper's
//! experiment on the uncertain plant) at advancing t, and start over (reset)
//! when the record runs out, so every step is a realistic one near the path.
//!
//! `cargo bench --bench controller_step -- --warm-up-time 1 --measurement-time 3`

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use std::hint::black_box;
use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use prescribed::closed_loop::ClosedLoop;
use prescribed::control::{Controller, Itsmc, ItsmcParams, PpItsmc, PpItsmcParams};
use prescribed::model::{SerialChain, Workspace};
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath, Tabulated};

const DT: f64 = 0.001;
const RECORD: usize = 5_000;

/// One recorded step: time, measured state and reference.
struct Sample {
    t: f64,
    q: [f64; 3],
    qd: [f64; 3],
    q_ref: [f64; 3],
    qd_ref: [f64; 3],
    qdd_ref: [f64; 3],
}

/// The first `RECORD` steps of the paper's closed loop under `controller`.
fn record(controller: &mut dyn Controller) -> Vec<Sample> {
    let arm = SerialChain::default_arm();
    let reference = IkTrajectory::new(&arm, PaperPath::default()).unwrap();
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + [0.2, -0.1, 0.15][i]).collect();
    let effects = PlantEffects::new(EffectsConfig::default(), 3).unwrap();
    let mut plant = RigidPlant::new(arm.scaled(1.3).unwrap(), effects, &q0, &[0.0; 3]).unwrap();
    let mut out = Vec::with_capacity(RECORD);
    let mut tau = [0.0; 3];
    for k in 0..RECORD {
        let t = k as f64 * DT;
        let r = reference.eval(t).unwrap();
        let s = Sample {
            t,
            q: plant.q.clone().try_into().unwrap(),
            qd: plant.qd.clone().try_into().unwrap(),
            q_ref: r.q.try_into().unwrap(),
            qd_ref: r.qd.try_into().unwrap(),
            qdd_ref: r.qdd.try_into().unwrap(),
        };
        controller
            .torque_into(s.t, &s.q, &s.qd, &s.q_ref, &s.qd_ref, &s.qdd_ref, &mut tau)
            .unwrap();
        plant.step(&tau, DT).unwrap();
        out.push(s);
    }
    controller.reset();
    out
}

fn bench_controller(c: &mut Criterion, name: &str, mut controller: Box<dyn Controller>) {
    let samples = record(controller.as_mut());
    let mut k = 0;
    let mut tau = [0.0; 3];
    c.bench_function(name, |b| {
        b.iter(|| {
            if k == samples.len() {
                controller.reset();
                k = 0;
            }
            let s = &samples[k];
            k += 1;
            controller
                .torque_into(
                    black_box(s.t),
                    black_box(&s.q),
                    black_box(&s.qd),
                    black_box(&s.q_ref),
                    black_box(&s.qd_ref),
                    black_box(&s.qdd_ref),
                    &mut tau,
                )
                .unwrap();
            black_box(&tau);
        })
    });
}

fn controllers(c: &mut Criterion) {
    // The floor build's closed form in the RNEA's place, for every bench of
    // this run (docs/speed.md, "A closed form"; `tools/ab_criterion.py
    // --after-env`).
    #[cfg(feature = "instep-floor")]
    if std::env::var("PRESCRIBED_FLOOR").as_deref() == Ok("closed_form") {
        prescribed::model::tap::closed_form();
    }
    let arm = Arc::new(SerialChain::default_arm());
    bench_controller(
        c,
        "pp_itsmc_step",
        Box::new(PpItsmc::new(arm.clone(), PpItsmcParams::default()).unwrap()),
    );
    bench_controller(
        c,
        "pp_itsmc_robust_step",
        Box::new(
            prescribed::control::PpItsmcRobust::new(
                arm.clone(),
                prescribed::control::PpItsmcRobustParams {
                    torque_limit: Some(200.0),
                    ..Default::default()
                },
            )
            .unwrap(),
        ),
    );
    // Fix 6 on: the measurement advanced over a 2-period delay.
    bench_controller(
        c,
        "pp_itsmc_robust_predicted_step",
        Box::new(
            prescribed::control::PpItsmcRobust::new(
                arm.clone(),
                prescribed::control::PpItsmcRobustParams {
                    torque_limit: Some(200.0),
                    delay_prediction: 2,
                    ..Default::default()
                },
            )
            .unwrap(),
        ),
    );
    bench_controller(
        c,
        "itsmc_step",
        Box::new(Itsmc::new(arm, ItsmcParams::default()).unwrap()),
    );
}

fn model(c: &mut Criterion) {
    let arm = SerialChain::default_arm();
    let reference = IkTrajectory::new(&arm, PaperPath::default()).unwrap();
    let r = reference.eval(3.0).unwrap();
    let mut ws = Workspace::new(3);
    let mut tau = [0.0; 3];
    c.bench_function("rnea_into", |b| {
        b.iter(|| {
            arm.rnea_into(
                &mut ws,
                black_box(&r.q),
                Some(black_box(&r.qd)),
                Some(black_box(&r.qdd)),
                true,
                &mut tau,
            );
            black_box(&tau);
        })
    });
    c.bench_function("mass_matrix", |b| {
        b.iter(|| black_box(arm.mass_matrix(black_box(&r.q))))
    });
    let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    let mut t = 0.0;
    c.bench_function("ik_trajectory_eval_into", |b| {
        b.iter(|| {
            t += DT;
            if t > 20.0 {
                t = 0.0;
            }
            reference
                .eval_into(black_box(t), &mut q, &mut qd, &mut qdd)
                .unwrap();
            black_box((&q, &qd, &qdd));
        })
    });
}

/// One whole closed-loop step as the in-step callback runs it: the
/// reference (IK), PP-ITSMC, the paper's friction and disturbance, and the
/// loop state saved and restored as in a simulation's userdata.
fn closed_loop(c: &mut Criterion) {
    let arm = Arc::new(SerialChain::default_arm());
    let ik: Arc<dyn JointTrajectory> =
        Arc::new(IkTrajectory::new(&arm, PaperPath::default()).unwrap());
    let effects = PlantEffects::new(EffectsConfig::default(), 3).unwrap();
    bench_closed_loop(
        c,
        "closed_loop_step",
        &arm,
        ik.clone(),
        effects.clone(),
        ik.clone(),
    );
    // As the in-step path runs it: the reference and the disturbance's time
    // part tabulated on MuJoCo's grid.
    let tab: Arc<dyn JointTrajectory> = Arc::new(Tabulated::new(ik.clone(), DT, 20_000).unwrap());
    let effects = effects.tabulated(DT, 20_000).unwrap();
    bench_closed_loop(c, "closed_loop_step_tabulated", &arm, tab, effects, ik);
}

fn bench_closed_loop(
    c: &mut Criterion,
    name: &str,
    arm: &Arc<SerialChain>,
    reference: Arc<dyn JointTrajectory>,
    effects: PlantEffects,
    ik: Arc<dyn JointTrajectory>,
) {
    let ctrl = PpItsmc::new(arm.clone(), PpItsmcParams::default()).unwrap();
    let mut cl = ClosedLoop::new(ctrl.into(), reference, effects).unwrap();
    let (mut tau, mut applied) = ([0.0; 3], [0.0; 3]);
    let mut k = 0usize;
    let mut state = cl.state();
    // Measured states near the path (inside psi_inf), precomputed, at the
    // grid times MuJoCo produces (t accumulated by += DT).
    let mut t = 0.0f64;
    let states: Vec<(f64, [f64; 3], [f64; 3])> = (0..19_000)
        .map(|_| {
            let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
            ik.eval_into(t, &mut q, &mut qd, &mut qdd).unwrap();
            let sample = (t, [q[0] + 1e-3, q[1] - 1e-3, q[2] + 5e-4], qd);
            t += DT;
            sample
        })
        .collect();
    c.bench_function(name, |b| {
        b.iter(|| {
            let (t, q, qd) = &states[k];
            cl.set_state(&state).unwrap();
            if cl.step(*t, q, qd, &mut tau, &mut applied).is_err() {
                k = 0;
                cl.reset();
                state = cl.state();
                return;
            }
            cl.state_into(&mut state);
            black_box((&tau, &applied));
            k += 1;
            if k >= states.len() {
                k = 0;
                cl.reset();
                state = cl.state();
            }
        })
    });
}

criterion_group!(benches, controllers, model, closed_loop);
criterion_main!(benches);
