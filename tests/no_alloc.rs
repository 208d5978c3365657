//! Real-time safety (issue #21): after construction, no registered
//! controller's torque call and no `ClosedLoop::step` allocates on the heap.
//! A counting global allocator counts the allocations of this thread while
//! a step runs, over 10^4 steps of every controller of `registry::names()`
//! (default parameters laid out for the arm's n) on the 3-joint arm and on
//! a 7-joint arm (KUKA iiwa), in the ideal loop and in a loop with a delay,
//! noise, a torque limit and Levant's differentiator; `pp_itsmc_robust` also
//! with its compensator and delay predictor acting (torques that saturate).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::Arc;

use prescribed::closed_loop::{ClosedLoop, LoopConfig, TorqueLimit};
use prescribed::control::registry::{self, params_from_table, AnyParams};
use prescribed::control::{AnyController, Controller};
use prescribed::model::SerialChain;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::sensing::QdEstimator;
use prescribed::trajectory::{JointTrajectory, SineSum};

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    // `try_with`: the thread's locals may be gone while it exits.
    let _ = COUNTING.try_with(|c| {
        if c.get() {
            let _ = COUNT.try_with(|n| n.set(n.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations<T>(f: impl FnOnce() -> T) -> (T, usize) {
    COUNT.with(|n| n.set(0));
    COUNTING.with(|c| c.set(true));
    let out = f();
    COUNTING.with(|c| c.set(false));
    (out, COUNT.with(|n| n.get()))
}

const STEPS: usize = 10_000;
const DT: f64 = 0.001;

/// The plant is the model scaled by this, without friction or disturbance
/// (an exact model: every controller stays inside its envelope, so every
/// step of the run is exercised); the loop still computes the effects'
/// applied force.
const PLANT_SCALE: f64 = 1.0;

fn exact() -> EffectsConfig {
    EffectsConfig {
        friction: false,
        disturbance: false,
        ..EffectsConfig::default()
    }
}

/// The paper's friction, and its disturbance on the 3-joint arm (whose
/// joint count the disturbance's table has).
fn effects_config(n: usize) -> EffectsConfig {
    EffectsConfig {
        disturbance: n == 3,
        ..EffectsConfig::default()
    }
}

/// The 7-joint arm of the benches (KUKA iiwa).
fn iiwa() -> SerialChain {
    let path = format!("{}/benches/data/iiwa.toml", env!("CARGO_MANIFEST_DIR"));
    SerialChain::from_toml_file(path).unwrap()
}

/// Controller `name`'s default parameters for `n` joints: every per-joint
/// list of the defaults (3 joints) becomes n copies of its first value.
fn params_for(name: &str, n: usize) -> AnyParams {
    let mut table = AnyParams::default_for(name).unwrap().to_table();
    for (_, v) in table.iter_mut() {
        if let toml::Value::Array(a) = v {
            if a.len() == 3 {
                *a = vec![a[0].clone(); n];
            }
        }
    }
    params_from_table(name, &table).unwrap()
}

/// A slow sine around `home` per joint.
fn reference(home: &[f64]) -> Arc<dyn JointTrajectory> {
    let n = home.len();
    Arc::new(
        SineSum::new(
            home.to_vec(),
            vec![vec![0.1]; n],
            (0..n).map(|i| vec![0.5 + 0.1 * i as f64]).collect(),
            None,
        )
        .unwrap(),
    )
}

/// Runs `controller` in a loop with `config` on the rigid plant of `chain`
/// (the model itself, `PLANT_SCALE`), counting the allocations of each `ClosedLoop::step` and
/// of each torque call of a copy of the controller fed the same inputs.
/// Returns how many steps ran (a controller may leave its envelope).
fn run(
    label: &str,
    chain: &Arc<SerialChain>,
    controller: AnyController,
    config: LoopConfig,
) -> usize {
    let n = chain.dof();
    let home: Vec<f64> = (0..n).map(|i| 0.3 + 0.1 * i as f64).collect();
    let r = reference(&home);
    let effects = PlantEffects::new(effects_config(n), n).unwrap();
    let mut cl =
        ClosedLoop::with_step(controller.clone(), r.clone(), effects, config, Some(DT)).unwrap();
    let mut alone = controller;
    let r0 = r.eval(0.0).unwrap();
    let mut plant = RigidPlant::new(
        chain.scaled(PLANT_SCALE).unwrap(),
        PlantEffects::new(exact(), n).unwrap(),
        &r0.q,
        &r0.qd,
    )
    .unwrap();
    let (mut tau, mut applied, mut tau_alone) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut q_ref, mut qd_ref, mut qdd_ref) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut t = 0.0;
    for k in 0..STEPS {
        let (res, count) = allocations(|| cl.step(t, &plant.q, &plant.qd, &mut tau, &mut applied));
        if res.is_err() {
            return k;
        }
        assert_eq!(
            count, 0,
            "{label}: ClosedLoop::step {k} allocated {count} times"
        );
        r.eval_into(t, &mut q_ref, &mut qd_ref, &mut qdd_ref)
            .unwrap();
        let (res, count) = allocations(|| {
            alone.torque_into(
                t,
                &plant.q,
                &plant.qd,
                &q_ref,
                &qd_ref,
                &qdd_ref,
                &mut tau_alone,
            )
        });
        assert_eq!(count, 0, "{label}: torque call {k} allocated {count} times");
        if res.is_err() {
            return k;
        }
        if plant.step(&tau, DT).is_err() {
            // The plant left its valid range (a loop that lost the arm).
            return k + 1;
        }
        t += DT;
    }
    STEPS
}

fn harsh() -> LoopConfig {
    LoopConfig {
        noise_q: 1e-5,
        noise_qd: 1e-4,
        delay_steps: 2,
        torque_limit: Some(TorqueLimit::All(500.0)),
        qd_estimator: QdEstimator::Levant,
        torque_rate_limit: Some(1e5),
        actuator_lag: 2e-3,
        noise_cutoff_hz: 20.0,
        ..LoopConfig::default()
    }
}

fn every_controller_on(chain: SerialChain) {
    let chain = Arc::new(chain);
    let n = chain.dof();
    for &name in registry::names() {
        let c = params_for(name, n).build(chain.clone()).unwrap();
        let label = format!("{name}, {n} joints, ideal loop");
        let steps = run(&label, &chain, c.clone(), LoopConfig::default());
        assert!(steps > STEPS / 2, "{label}: only {steps} steps ran");
        let label = format!("{name}, {n} joints, harsh loop");
        run(&label, &chain, c, harsh());
    }
    // The robust controller with its saturation compensator and delay
    // predictor acting: a torque limit low enough to clamp.
    let mut table = params_for("pp_itsmc_robust", n).to_table();
    table.insert("torque_limit".into(), toml::Value::Float(5.0));
    table.insert("delay_prediction".into(), toml::Value::Integer(2));
    let c = params_from_table("pp_itsmc_robust", &table)
        .unwrap()
        .build(chain.clone())
        .unwrap();
    let label = format!("pp_itsmc_robust clamped, {n} joints");
    let steps = run(&label, &chain, c, LoopConfig::default());
    assert!(steps > 100, "{label}: only {steps} steps ran");
}

#[test]
fn no_step_allocates() {
    // The counter counts: a Vec allocates once.
    let (_, count) = allocations(|| vec![1.0f64; 4]);
    assert_eq!(count, 1);
    every_controller_on(SerialChain::default_arm());
    every_controller_on(iiwa());
}
