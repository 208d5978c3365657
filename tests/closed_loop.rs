//! Closed-loop runs of the paper's experiment on the analytic RK4 plant:
//! 20 s at 1 ms, q(0) = q_d(0) + [0.2, -0.1, 0.15], q'(0) = 0, Table I gains,
//! (i) on the nominal plant and (ii) on the paper's uncertain plant (links
//! 1.3 times heavier, friction and disturbance). PP-ITSMC must keep every
//! joint error strictly inside its envelope at every step and, after the 2 s
//! transient, track better than ITSMC on every joint.
//!
//! `cargo test --test closed_loop -- --nocapture` prints the RMS errors.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use std::sync::Arc;

use prescribed::control::{Controller, Itsmc, ItsmcParams, PpItsmc, PpItsmcParams};
use prescribed::episode::{run, EpisodeLog, Outcome};
use prescribed::model::SerialChain;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath};

const DT: f64 = 0.001;
const STEPS: usize = 20_000;
const TRANSIENT: f64 = 2.0;
const OFFSET: [f64; 3] = [0.2, -0.1, 0.15];

struct Case {
    name: &'static str,
    plant_chain: SerialChain,
    effects: EffectsConfig,
}

fn cases() -> Vec<Case> {
    let arm = SerialChain::default_arm();
    vec![
        Case {
            name: "nominal plant",
            plant_chain: arm.clone(),
            effects: EffectsConfig::none(),
        },
        Case {
            name: "paper's uncertain plant",
            plant_chain: arm.scaled(1.3).unwrap(),
            effects: EffectsConfig::default(),
        },
    ]
}

fn episode(case: &Case, controller: &mut dyn Controller) -> (EpisodeLog, Outcome) {
    let arm = SerialChain::default_arm();
    let reference = IkTrajectory::new(&arm, PaperPath::default()).unwrap();
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + OFFSET[i]).collect();
    let effects = PlantEffects::new(case.effects.clone(), 3).unwrap();
    let mut plant = RigidPlant::new(case.plant_chain.clone(), effects, &q0, &[0.0; 3]).unwrap();
    run(controller, &mut plant, &reference, DT, STEPS).unwrap()
}

/// Per-joint RMS of q - q_d over t >= TRANSIENT.
fn rms_after_transient(log: &EpisodeLog) -> [f64; 3] {
    let mut sum = [0.0; 3];
    let mut count = 0usize;
    for (k, &t) in log.t.iter().enumerate() {
        if t < TRANSIENT - 1e-9 {
            continue;
        }
        for i in 0..3 {
            let e = log.q[k][i] - log.q_ref[k][i];
            sum[i] += e * e;
        }
        count += 1;
    }
    sum.map(|s| (s / count as f64).sqrt())
}

fn max_abs_after_transient(log: &EpisodeLog) -> [f64; 3] {
    let mut m = [0.0f64; 3];
    for (k, &t) in log.t.iter().enumerate() {
        if t >= TRANSIENT - 1e-9 {
            for i in 0..3 {
                m[i] = m[i].max((log.q[k][i] - log.q_ref[k][i]).abs());
            }
        }
    }
    m
}

fn sci(v: &[f64; 3]) -> String {
    format!("[{:.3e}, {:.3e}, {:.3e}]", v[0], v[1], v[2])
}

#[test]
fn pp_itsmc_keeps_the_envelope_and_beats_itsmc() {
    let nominal = Arc::new(SerialChain::default_arm());
    let pp_params = PpItsmcParams::default();
    for case in cases() {
        // PP-ITSMC.
        let mut pp = PpItsmc::new(nominal.clone(), pp_params.clone()).unwrap();
        let names = pp.signal_names();
        let psi_col: Vec<usize> = (1..=3)
            .map(|i| names.iter().position(|n| *n == format!("psi{i}")).unwrap())
            .collect();
        let (pp_log, pp_outcome) = episode(&case, &mut pp);
        assert_eq!(
            pp_outcome,
            Outcome::Completed,
            "{}: PP-ITSMC stopped at t = {:?}",
            case.name,
            pp_log.t.last()
        );
        assert_eq!(pp_log.t.len(), STEPS);
        let mut worst_v = [0.0f64; 3];
        for (k, &t) in pp_log.t.iter().enumerate() {
            for i in 0..3 {
                let psi_logged = pp_log.signals[k][psi_col[i]];
                let psi = pp.performance(i).eval(t).psi;
                assert_eq!(
                    psi_logged,
                    psi,
                    "{}: logged psi{} at t = {t}",
                    case.name,
                    i + 1
                );
                let e = pp_log.q[k][i] - pp_log.q_ref[k][i];
                assert!(
                    -pp_params.delta_l * psi < e && e < pp_params.delta_u * psi,
                    "{}: joint {} left the envelope at t = {t}: e = {e}, psi = {psi}",
                    case.name,
                    i + 1
                );
                worst_v[i] = worst_v[i].max((e / psi).abs());
            }
        }
        assert!(pp_log.tau.iter().flatten().all(|x| x.is_finite()));

        // ITSMC.
        let mut it = Itsmc::new(nominal.clone(), ItsmcParams::default()).unwrap();
        let (it_log, it_outcome) = episode(&case, &mut it);
        assert_eq!(
            it_outcome,
            Outcome::Completed,
            "{}: ITSMC stopped",
            case.name
        );

        let (rms_pp, rms_it) = (rms_after_transient(&pp_log), rms_after_transient(&it_log));
        let (max_pp, max_it) = (
            max_abs_after_transient(&pp_log),
            max_abs_after_transient(&it_log),
        );
        println!("{}:", case.name);
        println!(
            "  RMS error for t >= {TRANSIENT} s, rad:  PP-ITSMC {}  ITSMC {}",
            sci(&rms_pp),
            sci(&rms_it)
        );
        println!(
            "  max |e|   for t >= {TRANSIENT} s, rad:  PP-ITSMC {}  ITSMC {}",
            sci(&max_pp),
            sci(&max_it)
        );
        println!("  PP-ITSMC max |e|/psi over the run: {worst_v:.3?}");
        println!("  PP-ITSMC final phi: {:.3?}", &pp.signal(5));
        for i in 0..3 {
            assert!(
                rms_pp[i] < rms_it[i],
                "{}: joint {}: PP-ITSMC RMS {} is not below ITSMC's {}",
                case.name,
                i + 1,
                rms_pp[i],
                rms_it[i]
            );
        }
    }
}
