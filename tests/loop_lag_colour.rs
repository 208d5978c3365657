//! The two loop effects no controller's design states (issue #19, point 2):
//! the first-order actuator lag (`[loop] actuator_lag`) and low-pass
//! coloured measurement noise (`[loop] noise_cutoff_hz`), in the closed
//! loop: the lag is the exact zero-order-hold recursion on the held,
//! limited command (`src/sensing/lag.rs`), a vanishing lag is the unlagged
//! loop bit for bit, the loop's noise is the AR(1) recursion of
//! `src/sensing/coloured.rs` on the white noise's streams, their state
//! round-trips through `state()`/`set_state()` (the in-step userdata's
//! form), and bad figures are refused with their key.

#![allow(clippy::needless_range_loop)]

use std::sync::Arc;

use prescribed::closed_loop::{gaussian, ClosedLoop, LoopConfig, TorqueLimit};
use prescribed::config::ExperimentConfig;
use prescribed::control::{PpItsmc, PpItsmcParams};
use prescribed::model::SerialChain;
use prescribed::plant::{EffectsConfig, PlantEffects};
use prescribed::sensing::{ActuatorLag, ColouredNoise};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath};

const DT: f64 = 1e-3;

fn loop_with(cfg: LoopConfig, dt: Option<f64>) -> prescribed::Result<ClosedLoop> {
    let arm = SerialChain::default_arm();
    let reference = Arc::new(IkTrajectory::new(&arm, PaperPath::default()).unwrap());
    let c = PpItsmc::new(Arc::new(arm), PpItsmcParams::default()).unwrap();
    let effects = PlantEffects::new(EffectsConfig::none(), 3).unwrap();
    ClosedLoop::with_step(c.into(), reference, effects, cfg, dt)
}

/// Steps `from..to` on a state that does not depend on the torque (inside
/// psi, moving), pushing each step's torque and the loop state after it.
fn drive(
    lp: &mut ClosedLoop,
    from: usize,
    to: usize,
    taus: &mut Vec<Vec<f64>>,
    states: &mut Vec<Vec<f64>>,
) {
    let r = IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap();
    let (mut tau, mut app) = (vec![0.0; 3], vec![0.0; 3]);
    for k in from..to {
        let t = k as f64 * DT;
        let x = r.eval(t).unwrap();
        let q: Vec<f64> = (0..3)
            .map(|i| x.q[i] + 1e-3 * (1.0 + (i as f64 + 1.0) * (3.0 * t).sin()))
            .collect();
        let qd: Vec<f64> = (0..3)
            .map(|i| x.qd[i] + 3e-3 * (i as f64 + 1.0) * (3.0 * t).cos())
            .collect();
        lp.step(t, &q, &qd, &mut tau, &mut app).unwrap();
        taus.push(tau.clone());
        states.push(lp.state());
    }
}

fn run(cfg: LoopConfig, steps: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut lp = loop_with(cfg, Some(DT)).unwrap();
    let (mut t, mut s) = (Vec::new(), Vec::new());
    drive(&mut lp, 0, steps, &mut t, &mut s);
    (t, s)
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

fn base() -> LoopConfig {
    LoopConfig {
        noise_q: 1e-5,
        noise_qd: 1e-4,
        delay_steps: 2,
        torque_limit: Some(TorqueLimit::All(150.0)),
        control_period: 2,
        seed: 1971,
        ..Default::default()
    }
}

#[test]
fn the_lagged_torque_is_the_exact_recursion_on_the_held_limited_command() {
    let steps = 600;
    let (commands, _) = run(base(), steps);
    for t_lag in [1e-3, 2e-3, 5e-3] {
        let (lagged, _) = run(
            LoopConfig {
                actuator_lag: t_lag,
                ..base()
            },
            steps,
        );
        let keep = (-DT / t_lag).exp();
        let lag = ActuatorLag::new("actuator_lag", t_lag, DT).unwrap();
        assert_eq!(lag.keep(), keep);
        let mut a = [0.0f64; 3];
        for k in 0..steps {
            for i in 0..3 {
                // tau_a[k+1] = tau_c[k] + e^{-dt/T} (tau_a[k] - tau_c[k]), from 0.
                a[i] = commands[k][i] + keep * (a[i] - commands[k][i]);
                assert_eq!(
                    lagged[k][i].to_bits(),
                    a[i].to_bits(),
                    "T {t_lag}, step {k}, joint {i}"
                );
                assert!(
                    lagged[k][i].abs() <= 150.0,
                    "the lag never leaves the limit"
                );
            }
        }
        // The controller sees the same measurements: its commands are unchanged
        // (the loop is open here: the state does not depend on the torque).
        assert_ne!(bits(&lagged), bits(&commands));
    }
}

#[test]
fn a_vanishing_lag_is_the_unlagged_loop_bit_for_bit() {
    let steps = 400;
    for cfg in [
        base(),
        LoopConfig {
            torque_rate_limit: Some(5e4),
            ..base()
        },
    ] {
        let (plain, plain_states) = run(cfg.clone(), steps);
        let (lagged, lagged_states) = run(
            LoopConfig {
                actuator_lag: 1e-9, // e^{-dt/T} = e^{-1e6} = 0 exactly
                ..cfg
            },
            steps,
        );
        assert_eq!(bits(&plain), bits(&lagged));
        // The state: the same, and the lag's n values (the last command) after it.
        for (p, l) in plain_states.iter().zip(&lagged_states) {
            assert_eq!(l.len(), p.len() + 3);
            let b: Vec<u64> = l[..p.len()].iter().map(|x| x.to_bits()).collect();
            assert_eq!(b, p.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        }
    }
}

#[test]
fn the_loops_coloured_noise_is_the_ar1_recursion_on_the_white_streams() {
    let steps = 300;
    for f_c in [20.0, 100.0, 500.0] {
        let cfg = LoopConfig {
            noise_cutoff_hz: f_c,
            ..base()
        };
        let lp = loop_with(cfg.clone(), Some(DT)).unwrap();
        let (_, states) = run(cfg.clone(), steps);
        let g = ColouredNoise::new("noise_cutoff_hz", f_c, DT).unwrap();
        let len = lp.state_len();
        let mut n = [0.0f64; 6];
        for k in 0..steps {
            for j in 0..6 {
                let sigma = if j % 2 == 0 {
                    cfg.noise_q
                } else {
                    cfg.noise_qd
                };
                let w = gaussian(cfg.seed, k as u64, j as u64);
                n[j] = if k == 0 {
                    sigma * w
                } else {
                    g.next(n[j], sigma * g.innovation(), w)
                };
                assert_eq!(
                    states[k][len - 6 + j].to_bits(),
                    n[j].to_bits(),
                    "f_c {f_c}, k {k}, channel {j}"
                );
            }
        }
        // Step 0 is the white loop's (the stationary draw sigma w[0]); later
        // steps differ.
        let (white, _) = run(base(), steps);
        let (col, _) = run(cfg, steps);
        assert_eq!(bits(&white[..1]), bits(&col[..1]));
        assert_ne!(bits(&white), bits(&col));
    }
}

#[test]
fn lag_and_colour_state_round_trips_and_fits_the_userdata_bound() {
    let cfg = LoopConfig {
        actuator_lag: 2e-3,
        noise_cutoff_hz: 20.0,
        torque_rate_limit: Some(5e4),
        ..base()
    };
    let mut a = loop_with(cfg.clone(), Some(DT)).unwrap();
    // controller, step and time, delay line, held torque, rate limit, lag, noise.
    assert_eq!(a.state_len(), (2 + 6 * 3) + 2 + 2 * 6 + 3 + 3 + 3 + 6);
    assert!(a.state_len() <= ClosedLoop::state_len_for(2 + 6 * 3, 3, 2));
    let (mut ta, mut sa) = (Vec::new(), Vec::new());
    drive(&mut a, 0, 150, &mut ta, &mut sa);
    let saved = a.state();
    let mut b = loop_with(cfg.clone(), Some(DT)).unwrap();
    b.set_state(&saved).unwrap();
    assert_eq!(b.state(), saved);
    let (mut tb, mut sb) = (Vec::new(), Vec::new());
    drive(&mut a, 150, 300, &mut ta, &mut sa);
    drive(&mut b, 150, 300, &mut tb, &mut sb);
    assert_eq!(bits(&ta[150..]), bits(&tb));
    assert_eq!(bits(&sa[150..]), bits(&sb));
    // A non-finite lag or noise state is refused and changes nothing.
    for at in [saved.len() - 1, saved.len() - 7] {
        let mut bad = saved.clone();
        bad[at] = f64::NAN;
        assert!(b.set_state(&bad).is_err());
    }
    // reset: back to rest (the lag from 0, the noise from its stationary draw).
    b.reset();
    let mut fresh = loop_with(cfg, Some(DT)).unwrap();
    assert_eq!(b.state(), fresh.state());
    let (mut t1, mut s1, mut t2, mut s2) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    drive(&mut b, 0, 50, &mut t1, &mut s1);
    drive(&mut fresh, 0, 50, &mut t2, &mut s2);
    assert_eq!(bits(&t1), bits(&t2));
}

#[test]
fn off_the_effects_change_nothing() {
    // Defaults: no state added, the same numbers with or without a step.
    let cfg = base();
    assert!(!cfg.needs_step());
    let with = loop_with(cfg.clone(), Some(DT)).unwrap();
    let without = loop_with(cfg.clone(), None).unwrap();
    assert_eq!(with.state_len(), without.state_len());
    // No noise: a cut-off has nothing to colour (no state either).
    let quiet = LoopConfig {
        noise_q: 0.0,
        noise_qd: 0.0,
        noise_cutoff_hz: 20.0,
        ..base()
    };
    let q = loop_with(quiet.clone(), Some(DT)).unwrap();
    let w = loop_with(
        LoopConfig {
            noise_cutoff_hz: f64::INFINITY,
            ..quiet.clone()
        },
        Some(DT),
    )
    .unwrap();
    assert_eq!(q.state_len(), w.state_len());
    let (a, _) = run(quiet.clone(), 100);
    let (b, _) = run(
        LoopConfig {
            noise_cutoff_hz: f64::INFINITY,
            ..quiet
        },
        100,
    );
    assert_eq!(bits(&a), bits(&b));
}

#[test]
fn bad_lag_and_cutoff_are_refused_with_their_key() {
    let err = |cfg: LoopConfig, dt: Option<f64>| loop_with(cfg, dt).unwrap_err();
    for (cfg, key) in [
        (
            LoopConfig {
                actuator_lag: -1e-3,
                ..base()
            },
            "actuator_lag",
        ),
        (
            LoopConfig {
                actuator_lag: f64::NAN,
                ..base()
            },
            "actuator_lag",
        ),
        (
            LoopConfig {
                actuator_lag: f64::INFINITY,
                ..base()
            },
            "actuator_lag",
        ),
        (
            LoopConfig {
                noise_cutoff_hz: 0.0,
                ..base()
            },
            "noise_cutoff_hz",
        ),
        (
            LoopConfig {
                noise_cutoff_hz: -5.0,
                ..base()
            },
            "noise_cutoff_hz",
        ),
        (
            LoopConfig {
                noise_cutoff_hz: f64::NAN,
                ..base()
            },
            "noise_cutoff_hz",
        ),
        (
            LoopConfig {
                noise_cutoff_hz: 501.0,
                ..base()
            },
            "noise_cutoff_hz",
        ),
    ] {
        let e = err(cfg, Some(DT));
        assert_eq!(e.param_name(), Some(key), "{e}");
    }
    // Either effect without the simulation step: refused, never guessed.
    for (cfg, key) in [
        (
            LoopConfig {
                actuator_lag: 1e-3,
                ..base()
            },
            "actuator_lag",
        ),
        (
            LoopConfig {
                noise_cutoff_hz: 50.0,
                ..base()
            },
            "noise_cutoff_hz",
        ),
    ] {
        let e = err(cfg, None);
        assert_eq!(e.param_name(), Some(key));
        assert!(e.to_string().contains("simulation step"), "{e}");
    }
}

/// The error of an experiment `text`, which must name `key` and its line.
fn refused(text: &str, key: &str, line: usize) -> String {
    let e = ExperimentConfig::from_toml_str(text, "exp.toml", 3)
        .unwrap_err()
        .to_string();
    assert!(e.contains(key), "{key} not in: {e}");
    assert!(
        e.contains(&format!("line {line}")),
        "no line {line} in: {e}"
    );
    e
}

#[test]
fn the_experiment_schema_reads_the_keys_and_refuses_bad_ones() {
    let ok = ExperimentConfig::from_toml_str(
        "[loop]\nnoise_q = 1e-5\nactuator_lag = 0.002\nnoise_cutoff_hz = 20.0\n",
        "exp.toml",
        3,
    )
    .unwrap();
    assert_eq!(ok.true_loop.config.actuator_lag, 0.002);
    assert_eq!(ok.true_loop.config.noise_cutoff_hz, 20.0);
    // Written beside results: [loop] spells both keys out; [design] never.
    let text = ok.resolved(3).to_toml();
    assert!(
        text.contains("actuator_lag = 0.002") && text.contains("noise_cutoff_hz = 20.0"),
        "{text}"
    );
    let design = text.split("[design]").nth(1).unwrap_or_default();
    assert!(
        !design.contains("actuator_lag") && !design.contains("noise_cutoff_hz"),
        "{design}"
    );
    // The default loop: off (0 s, inf Hz).
    let d = LoopConfig::default();
    assert_eq!((d.actuator_lag, d.noise_cutoff_hz), (0.0, f64::INFINITY));

    refused(
        "[loop]\nnoise_q = 1e-5\nactuator_lag = -0.001\n",
        "loop.actuator_lag",
        3,
    );
    refused("[loop]\nactuator_lag = nan\n", "loop.actuator_lag", 2);
    refused("[loop]\nnoise_cutoff_hz = 0.0\n", "loop.noise_cutoff_hz", 2);
    refused(
        "[loop]\nnoise_cutoff_hz = -3.0\n",
        "loop.noise_cutoff_hz",
        2,
    );
    // Nyquist of run.dt = 1 ms is 500 Hz; of 2 ms, 250 Hz.
    refused(
        "[loop]\nnoise_q = 1e-5\nnoise_cutoff_hz = 600.0\n",
        "loop.noise_cutoff_hz",
        3,
    );
    refused(
        "[run]\ndt = 0.002\n\n[loop]\nnoise_cutoff_hz = 300.0\n",
        "loop.noise_cutoff_hz",
        5,
    );
    // A design cannot state either: no controller is designed for them.
    let e = refused("[design]\nactuator_lag = 0.002\n", "design.actuator_lag", 2);
    assert!(e.contains("no controller is designed for it"), "{e}");
    refused(
        "[design]\nnoise_cutoff_hz = 20.0\n",
        "design.noise_cutoff_hz",
        2,
    );
    // At their defaults (as a written design would hold them) they are accepted.
    assert!(ExperimentConfig::from_toml_str(
        "[design]\nactuator_lag = 0.0\nnoise_cutoff_hz = inf\n",
        "exp.toml",
        3
    )
    .is_ok());
}
