//! The contract every registered controller keeps, run over
//! `registry::names()` (issue #21): a controller is covered the moment it is
//! registered. On the 3-joint arm and on a 7-joint arm (KUKA iiwa), with the
//! default parameters laid out for n joints:
//!
//! - the ideal closed loop applies the controller's own torque, bit for bit;
//! - a state saved and restored into a fresh controller continues the run
//!   bit for bit; `state_names` names every value of the state;
//! - the envelope widening it states (`widening_into`): exactly the laws
//!   whose state declares `widen`, as W = widen psi_inf;
//! - refusals: a wrong state length, a non-finite value, a bad `has_prev`
//!   and each declared field rule; a non-finite input or time that does not
//!   advance (for a controller with memory); after a refusal the state is
//!   unchanged.

use std::sync::Arc;

use prescribed::closed_loop::ClosedLoop;
use prescribed::control::registry::{self, params_from_table, AnyParams};
use prescribed::control::{AnyController, Controller};
use prescribed::model::SerialChain;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{JointTrajectory, SineSum};
use prescribed::Error;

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

fn iiwa() -> SerialChain {
    let path = format!("{}/benches/data/iiwa.toml", env!("CARGO_MANIFEST_DIR"));
    SerialChain::from_toml_file(path).unwrap()
}

/// Controller `name`'s defaults with every per-joint list (3 values) laid
/// out as n copies of its first value.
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

fn reference(n: usize) -> Arc<dyn JointTrajectory> {
    let home: Vec<f64> = (0..n).map(|i| 0.3 + 0.1 * i as f64).collect();
    Arc::new(
        SineSum::new(
            home,
            vec![vec![0.1]; n],
            (0..n).map(|i| vec![0.5 + 0.1 * i as f64]).collect(),
            None,
        )
        .unwrap(),
    )
}

/// One recorded input of a control step.
struct Input {
    t: f64,
    q: Vec<f64>,
    qd: Vec<f64>,
    r: [Vec<f64>; 3],
}

/// Drives `c` through the ideal closed loop on the rigid plant
/// (`PLANT_SCALE`) for `steps` steps, checking that the loop's torque is the
/// controller's own; returns the inputs the controller saw.
fn closed_loop_inputs(
    name: &str,
    chain: &Arc<SerialChain>,
    c: &AnyController,
    steps: usize,
) -> Vec<Input> {
    let n = chain.dof();
    let r = reference(n);
    let effects = PlantEffects::new(effects_config(n), n).unwrap();
    let mut cl = ClosedLoop::new(c.clone(), r.clone(), effects).unwrap();
    let mut direct = c.clone();
    let r0 = r.eval(0.0).unwrap();
    let mut plant = RigidPlant::new(
        chain.scaled(PLANT_SCALE).unwrap(),
        PlantEffects::new(exact(), n).unwrap(),
        &r0.q,
        &r0.qd,
    )
    .unwrap();
    let (mut tau, mut applied, mut tau_direct) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * DT;
        let x = r.eval(t).unwrap();
        let input = Input {
            t,
            q: plant.q.clone(),
            qd: plant.qd.clone(),
            r: [x.q, x.qd, x.qdd],
        };
        cl.step(t, &input.q, &input.qd, &mut tau, &mut applied)
            .unwrap_or_else(|e| panic!("{name}, n = {n}, step {k}: {e}"));
        direct
            .torque_into(
                t,
                &input.q,
                &input.qd,
                &input.r[0],
                &input.r[1],
                &input.r[2],
                &mut tau_direct,
            )
            .unwrap();
        assert_eq!(tau, tau_direct, "{name}, n = {n}, step {k}: loop torque");
        plant.step(&tau, DT).unwrap();
        out.push(input);
    }
    out
}

fn torque(c: &mut AnyController, x: &Input) -> Result<Vec<f64>, Error> {
    c.torque(x.t, &x.q, &x.qd, &x.r[0], &x.r[1], &x.r[2])
}

fn contract(chain: SerialChain) {
    let chain = Arc::new(chain);
    let n = chain.dof();
    for &name in registry::names() {
        let fresh = params_for(name, n).build(chain.clone()).unwrap();
        assert_eq!(fresh.kind(), name);
        let inputs = closed_loop_inputs(name, &chain, &fresh, 400);
        let mut c = fresh.clone();
        for x in &inputs[..200] {
            torque(&mut c, x).unwrap();
        }
        // Names: one per value; a stateful controller's start with the header.
        let names = c.state_names();
        let state = c.state();
        assert_eq!(names.len(), state.len(), "{name}: state_names");
        let (len, _) = registry::shape_of(name, n).unwrap();
        assert_eq!(state.len(), len, "{name}: state_len_for");
        assert_eq!(registry::state_names_of(name, n).unwrap(), names);
        if !state.is_empty() {
            assert_eq!(names[0].0, "has_prev");
            assert_eq!(names[1], ("t_prev".to_string(), "s"));
        }
        // Round trip: a fresh controller given the state continues bit for bit.
        let mut restored = fresh.clone();
        restored.set_state(&state).unwrap();
        assert_eq!(restored.state(), state, "{name}: state round trip");
        for x in &inputs[200..] {
            let a = torque(&mut c, x).unwrap();
            let b = torque(&mut restored, x).unwrap();
            assert_eq!(a, b, "{name}, n = {n}, t = {}: restored run", x.t);
        }
        let mut sa = vec![0.0; c.signal_names().len()];
        let mut sb = sa.clone();
        c.signals_into(&mut sa);
        restored.signals_into(&mut sb);
        assert_eq!(sa, sb, "{name}: signals of the restored run");
        // The widening it states (`Controller::widening_into`, judged by the
        // in-step metrics): exactly the laws whose state declares `widen`
        // state one, W_i = widen_i psi_inf_i >= 0, the same after a restore;
        // any other leaves `out` untouched.
        let (mut wa, mut wb) = (vec![f64::NAN; n], vec![f64::NAN; n]);
        let widens = c.widening_into(&mut wa);
        assert_eq!(widens, restored.widening_into(&mut wb), "{name}: widening");
        let at = names.iter().position(|(slot, _)| slot == "widen_1");
        assert_eq!(widens, at.is_some(), "{name}: widening_into vs its state");
        if let Some(k) = at {
            let table = params_for(name, n).to_table();
            let psi_inf = table["psi_inf"].as_array().unwrap();
            let st = c.state();
            for i in 0..n {
                let w = st[k + i] * psi_inf[i].as_float().unwrap();
                assert_eq!(wa[i].to_bits(), w.to_bits(), "{name}: W_{i}");
                assert!(
                    wa[i] >= 0.0 && wa[i].is_finite(),
                    "{name}: W_{i} = {}",
                    wa[i]
                );
            }
            assert_eq!(wa, wb, "{name}: widening of the restored run");
        } else {
            assert!(
                wa.iter().chain(&wb).all(|w| w.is_nan()),
                "{name}: out written"
            );
        }
        // Refusals, each leaving the state as it was.
        let state = c.state();
        let mut refused = |bad: &[f64], what: &str| {
            let err = c
                .set_state(bad)
                .expect_err(&format!("{name}: {what} accepted"));
            assert!(!err.to_string().is_empty());
            assert_eq!(
                c.state(),
                state,
                "{name}: state changed by a refused {what}"
            );
        };
        let mut long = state.clone();
        long.push(0.0);
        refused(&long, "longer state");
        if !state.is_empty() {
            let mut bad = state.clone();
            bad[2] = f64::NAN;
            refused(&bad, "NaN in the state");
            let mut bad = state.clone();
            bad[0] = 2.0;
            refused(&bad, "has_prev = 2");
            // Every declared rule: phi, alpha > 0, widen >= 0, flags 0 or 1.
            for (k, (slot, _)) in names.iter().enumerate().skip(2) {
                let field = slot.rsplit_once('_').unwrap().0;
                let value = match field {
                    "phi" | "alpha" | "widen" => -1.0,
                    "saturated" => 0.5,
                    _ => continue,
                };
                let mut bad = state.clone();
                bad[k] = value;
                let err = c
                    .set_state(&bad)
                    .expect_err(&format!("{name}: {slot} = {value}"));
                assert!(
                    err.to_string().contains(&format!("state {field}[")),
                    "{name}: {err}"
                );
                assert_eq!(c.state(), state);
            }
        }
        let last = inputs.last().unwrap();
        let mut nan = Input {
            t: last.t + DT,
            q: last.q.clone(),
            qd: last.qd.clone(),
            r: last.r.clone(),
        };
        nan.q[n - 1] = f64::NAN;
        assert!(torque(&mut c, &nan).is_err(), "{name}: NaN q accepted");
        assert_eq!(c.state(), state, "{name}: state changed by a refused step");
        if !state.is_empty() {
            let again = Input { t: last.t, ..nan };
            let mut again = again;
            again.q = last.q.clone();
            let err = torque(&mut c, &again).expect_err(&format!("{name}: repeated t accepted"));
            assert!(
                matches!(err, Error::TimeNotIncreasing { .. }),
                "{name}: {err}"
            );
            assert_eq!(c.state(), state, "{name}: state changed by a refused step");
        }
        // Reset: back to the fresh controller's state.
        c.reset();
        assert_eq!(c.state(), fresh.state(), "{name}: reset");
    }
}

#[test]
fn every_registered_controller_keeps_the_contract_on_3_joints() {
    contract(SerialChain::default_arm());
}

#[test]
fn every_registered_controller_keeps_the_contract_on_7_joints() {
    contract(iiwa());
}

/// What every controller declares for generic code holds of its own
/// parameters: each tuning key is a number of its table, each ablation's
/// keys parse into its parameters and validate; each told key
/// is a key of its table (issue #18, point 3).
#[test]
fn every_registered_controller_declares_keys_of_its_own_table() {
    for &name in registry::names() {
        let d = registry::declared_of(name).unwrap();
        let table = AnyParams::default_for(name).unwrap().to_table();
        for t in d.tuning {
            let v = table.get(t.key);
            assert!(
                matches!(
                    v,
                    Some(toml::Value::Float(_)) | Some(toml::Value::Integer(_))
                ),
                "{name}: tuning key `{}` is not a number of its table ({v:?})",
                t.key
            );
            assert!(
                t.power.is_finite() && t.power > 0.0,
                "{name}: power of `{}`",
                t.key
            );
        }
        let mut seen = std::collections::HashSet::new();
        for a in d.ablations {
            assert!(
                seen.insert(a.name),
                "{name}: ablation `{}` declared twice",
                a.name
            );
            assert_ne!(
                a.name, "none",
                "{name}: `none` is every controller's no-change"
            );
            let keys: toml::Table =
                toml::from_str(a.keys).unwrap_or_else(|e| panic!("{name}: {}: {e}", a.name));
            // A key the defaults leave out of the table (written only when
            // not the default, `reaching_discretisation`) is a key if the
            // ablated parameters write it.
            let ablated = params_from_table(name, &keys)
                .unwrap_or_else(|e| panic!("{name}: {}: {e}", a.name))
                .to_table();
            for k in keys.keys() {
                assert!(
                    table.contains_key(k) || ablated.contains_key(k),
                    "{name}: ablation `{}` sets `{k}`, not a key",
                    a.name
                );
            }
            // (An ablation may equal the defaults: `delay_prediction = 0` is the
            // default, and as the file's own key it stops a design telling it.)
            params_from_table(name, &keys).unwrap_or_else(|e| panic!("{name}: {}: {e}", a.name));
        }
        for k in d.told {
            assert!(
                table.contains_key(*k) || *k == "torque_limit",
                "{name}: told key `{k}` is not a key"
            );
        }
    }
    assert!(registry::declared_of("nope").is_err());
}
