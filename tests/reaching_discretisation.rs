//! The implicit reaching law wired into `pp_itsmc` and `pp_itsmc_robust`
//! (`reaching_discretisation`, `docs/implicit_sta.md`): the default is the
//! explicit law bit for bit; the wired controllers' one-step map is
//! `implicit_step`'s; the closed loop on the nominal arm, linearised
//! numerically at phi far above the explicit limit phi* = 50, has the
//! spectrum of `implicit_surface_loop_matrix` (stable) while the explicit
//! law's is `SurfaceLoop`'s (unstable); the floor of fix 1c on the implicit
//! loop's band; and the refusals, naming the key.

#![allow(clippy::needless_range_loop)]

use crate::common;

use std::sync::Arc;

use common::{assert_close, Sampler};
use nalgebra::{DMatrix, DVector};
use prescribed::config::ExperimentConfig;
use prescribed::control::implicit_sta::{
    filtered_estimate, implicit_step_horizon, implicit_surface_loop_matrix,
};
use prescribed::control::sampled_data::matrix_spectral_radius;
use prescribed::control::surface_loop::{continuous_gain_limit, SurfaceLoop};
use prescribed::control::{
    Controller, PpItsmc, PpItsmcParams, PpItsmcRobust, PpItsmcRobustParams, ReachingDiscretisation,
};
use prescribed::episode::run;
use prescribed::model::SerialChain;
use prescribed::performance::PerformanceFunction;
use prescribed::plant::{EffectsConfig, PlantEffects, RigidPlant};
use prescribed::trajectory::{IkTrajectory, JointTrajectory, PaperPath};

const IMPLICIT: ReachingDiscretisation = ReachingDiscretisation::Implicit;
const EXPLICIT: ReachingDiscretisation = ReachingDiscretisation::Explicit;

fn arm() -> Arc<SerialChain> {
    Arc::new(SerialChain::default_arm())
}

fn reference() -> IkTrajectory {
    IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap()
}

/// The paper's uncertain plant (mass x1.3, friction, disturbance) from q_d(0) + offset.
fn paper_plant(reference: &IkTrajectory) -> RigidPlant {
    let r0 = reference.eval(0.0).unwrap();
    let q0: Vec<f64> = (0..3).map(|i| r0.q[i] + [0.2, -0.1, 0.15][i]).collect();
    let effects = PlantEffects::new(EffectsConfig::default(), 3).unwrap();
    RigidPlant::new(
        SerialChain::default_arm().scaled(1.3).unwrap(),
        effects,
        &q0,
        &[0.0; 3],
    )
    .unwrap()
}

/// `ctrl`'s flat state after a call at `t_prev`, with the named per-joint
/// fields set (the rest as after reset).
fn state_with(ctrl: &dyn Controller, t_prev: f64, fields: &[(&str, &[f64])]) -> Vec<f64> {
    let names: Vec<String> = ctrl.state_names().into_iter().map(|(n, _)| n).collect();
    let mut st = ctrl.state();
    st[0] = 1.0;
    st[1] = t_prev;
    for (field, values) in fields {
        for (i, v) in values.iter().enumerate() {
            let name = format!("{field}_{}", i + 1);
            let k = names
                .iter()
                .position(|n| *n == name)
                .unwrap_or_else(|| panic!("no state slot {name}"));
            st[k] = *v;
        }
    }
    st
}

fn named(ctrl: &dyn Controller, name: &str) -> f64 {
    let k = ctrl
        .state_names()
        .iter()
        .position(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no state slot {name}"));
    ctrl.state()[k]
}

/// The signal block `name`.
fn block(ctrl: &dyn Controller, name: &str) -> Vec<f64> {
    let n = ctrl.dof();
    let b = ctrl
        .signal_blocks()
        .iter()
        .position(|x| *x == name)
        .unwrap();
    let mut all = vec![0.0; ctrl.signal_blocks().len() * n];
    ctrl.signals_into(&mut all);
    all[b * n..(b + 1) * n].to_vec()
}

#[test]
fn the_default_is_the_explicit_law_bit_for_bit_and_is_not_written_out() {
    let reference = reference();
    for disc in [None, Some(EXPLICIT)] {
        let mut pa = PpItsmcParams::default();
        let mut ra = PpItsmcRobustParams::default();
        if let Some(d) = disc {
            pa.reaching_discretisation = d;
            ra.reaching_discretisation = d;
        }
        let mut a = PpItsmc::new(arm(), PpItsmcParams::default()).unwrap();
        let mut b = PpItsmc::new(arm(), pa).unwrap();
        let (la, _) = run(&mut a, &mut paper_plant(&reference), &reference, 1e-3, 2000).unwrap();
        let (lb, _) = run(&mut b, &mut paper_plant(&reference), &reference, 1e-3, 2000).unwrap();
        assert_eq!(la.tau, lb.tau);
        assert_eq!(la.signals, lb.signals);
        let mut a = PpItsmcRobust::new(arm(), PpItsmcRobustParams::default()).unwrap();
        let mut b = PpItsmcRobust::new(arm(), ra).unwrap();
        let (la, _) = run(&mut a, &mut paper_plant(&reference), &reference, 1e-3, 2000).unwrap();
        let (lb, _) = run(&mut b, &mut paper_plant(&reference), &reference, 1e-3, 2000).unwrap();
        assert_eq!(la.tau, lb.tau);
        assert_eq!(la.signals, lb.signals);
    }
    // The default is not written out (every file the default writes is as
    // before); the implicit one is, and reads back.
    let text = toml::to_string(&PpItsmcRobustParams::default()).unwrap();
    assert!(!text.contains("reaching_discretisation"), "{text}");
    let p = PpItsmcRobustParams {
        reaching_discretisation: IMPLICIT,
        ..Default::default()
    };
    let text = toml::to_string(&p).unwrap();
    assert!(
        text.contains("reaching_discretisation = \"implicit\""),
        "{text}"
    );
    assert_eq!(toml::from_str::<PpItsmcRobustParams>(&text).unwrap(), p);
    let text = toml::to_string(&PpItsmcParams::default()).unwrap();
    assert!(!text.contains("reaching_discretisation"), "{text}");
}

/// The implicit controller's call from a set state: its next integral is
/// `implicit_step`'s `z_next` exactly, its integrand 0, and its u_ar, read
/// off the torque against the explicit controller's from the same state
/// (`tau_imp - tau_exp = M^ (a_imp - a_exp)`, `a_imp - a_exp = -(u_imp -
/// u_exp) / xi`), is `implicit_step`'s `u`.
fn one_step_map_agrees(
    make: &dyn Fn(ReachingDiscretisation) -> Box<dyn Controller>,
    seed: u64,
    horizon: f64,
    estimate_bandwidth: f64,
) {
    let chain = arm();
    let reference = reference();
    let mut rng = Sampler::new(seed);
    let h = 1e-3;
    for k in 0..40 {
        let t = rng.uniform(0.05, 1.0);
        let r = reference.eval(t).unwrap();
        let i_s = rng.vec(3, -1.0, 1.0);
        let i_r = rng.vec(3, -50.0, 50.0);
        // phi from below the explicit limit to 40 times above it.
        let phi: Vec<f64> = (0..3).map(|_| rng.uniform(0.0, 7.6).exp()).collect();
        let f_s = rng.vec(3, -1.0, 1.0);
        let zero = vec![0.0; 3];
        let pp = PpItsmcParams::default();
        let q: Vec<f64> = (0..3)
            .map(|i| {
                let psi = PerformanceFunction::new(pp.psi0[i], pp.psi_inf[i], pp.mu).unwrap();
                r.q[i] + rng.uniform(-0.8, 0.8) * psi.eval(t).psi
            })
            .collect();
        let qd: Vec<f64> = (0..3).map(|i| r.qd[i] + rng.uniform(-0.3, 0.3)).collect();
        let mut ci = make(IMPLICIT);
        let mut ce = make(EXPLICIT);
        // The estimate's state (I16): the previous call's s and u_ar, and w.
        let s_prev = rng.vec(3, -1.0, 1.0);
        let u_prev = rng.vec(3, -30.0, 30.0);
        let w_prev = rng.vec(3, -20.0, 20.0);
        let mut fields: Vec<(&str, &[f64])> = vec![
            ("i_surface", &i_s),
            ("i_reach", &i_r),
            ("phi", &phi),
            ("f_surface", &f_s),
            ("f_reach", &zero),
            ("phi_rate", &zero),
        ];
        if estimate_bandwidth > 0.0 {
            fields.extend([
                ("s_seen", &s_prev[..]),
                ("u_reach", &u_prev[..]),
                ("w_est", &w_prev[..]),
            ]);
        }
        let st = state_with(&*ci, t - h, &fields);
        ci.set_state(&st).unwrap();
        ce.set_state(&st).unwrap();
        let ti = ci.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let te = ce.torque(t, &q, &qd, &r.q, &r.qd, &r.qdd).unwrap();
        let (s, xi) = (block(&*ci, "s"), block(&*ci, "xi"));
        assert_eq!(s, block(&*ce, "s"), "the same surface");
        let m = chain.mass_matrix(&q);
        let dtau = DVector::from_iterator(3, (0..3).map(|i| ti[i] - te[i]));
        let da = m.lu().solve(&dtau).unwrap();
        for i in 0..3 {
            let g: [f64; 4] = ["alpha1", "alpha2", "alpha3", "alpha4"].map(|b| block(&*ci, b)[i]);
            // The period the controller measures, t - t_prev, to the bit.
            let dt = t - (t - h);
            let w = if estimate_bandwidth > 0.0 {
                let beta = 1.0 - (-estimate_bandwidth * dt).exp();
                filtered_estimate(w_prev[i], s[i], s_prev[i], u_prev[i], dt, beta)
            } else {
                0.0
            };
            let step = implicit_step_horizon(s[i], i_r[i], dt, horizon * dt, &g, w);
            if estimate_bandwidth > 0.0 {
                assert_eq!(named(&*ci, &format!("w_est_{}", i + 1)), w);
                assert_eq!(named(&*ci, &format!("s_seen_{}", i + 1)), s[i]);
            }
            let what = format!("state {k} joint {i} (phi {:.1})", phi[i]);
            assert_eq!(
                named(&*ci, &format!("i_reach_{}", i + 1)),
                step.z_next,
                "{what}: z_next"
            );
            assert_eq!(named(&*ci, &format!("f_reach_{}", i + 1)), 0.0);
            let u_exp = g[0] * s[i].abs().sqrt() * s[i].signum() + g[1] * s[i] + i_r[i];
            let u_imp = u_exp - xi[i] * da[i];
            assert_close(u_imp, step.u, 1e-9, &format!("{what}: u_ar"));
        }
    }
}

#[test]
fn the_wired_one_step_map_is_implicit_step() {
    one_step_map_agrees(
        &|d| {
            let p = PpItsmcParams {
                reaching_discretisation: d,
                ..Default::default()
            };
            Box::new(PpItsmc::new(arm(), p).unwrap())
        },
        71,
        1.0,
        0.0,
    );
    one_step_map_agrees(
        &|d| {
            let p = PpItsmcRobustParams {
                reaching_discretisation: d,
                phi_cap: 0.0,
                leakage: 0.0,
                ..Default::default()
            };
            Box::new(PpItsmcRobust::new(arm(), p).unwrap())
        },
        72,
        1.0,
        0.0,
    );
    // Over I15's horizon: the wired map is implicit_step_horizon's.
    one_step_map_agrees(
        &|d| {
            let p = PpItsmcRobustParams {
                reaching_discretisation: d,
                implicit_horizon: if d == IMPLICIT { 3.0 } else { 1.0 },
                phi_cap: 0.0,
                leakage: 0.0,
                ..Default::default()
            };
            Box::new(PpItsmcRobust::new(arm(), p).unwrap())
        },
        73,
        3.0,
        0.0,
    );
    // With I16's low-passed disturbance estimate in the prediction.
    one_step_map_agrees(
        &|d| {
            let imp = d == IMPLICIT;
            let p = PpItsmcRobustParams {
                reaching_discretisation: d,
                implicit_horizon: if imp { 3.0 } else { 1.0 },
                estimate_bandwidth: if imp { 50.0 } else { 0.0 },
                phi_cap: 0.0,
                leakage: 0.0,
                ..Default::default()
            };
            Box::new(PpItsmcRobust::new(arm(), p).unwrap())
        },
        74,
        3.0,
        50.0,
    );
}

/// The nominal arm stepped as MuJoCo steps it (semi-implicit Euler).
fn euler_step(chain: &SerialChain, q: &mut [f64], qd: &mut [f64], tau: &[f64], h: f64) {
    let m = chain.mass_matrix(q);
    let b = chain.bias(q, qd);
    let rhs = DVector::from_iterator(q.len(), (0..q.len()).map(|i| tau[i] - b[i]));
    let qdd = m.cholesky().unwrap().solve(&rhs);
    for i in 0..q.len() {
        qd[i] += h * qdd[i];
        q[i] += h * qd[i];
    }
}

/// One control period of the wired controller and the nominal arm, from
/// `x = [e (3), e' (3), z (3)]` about a constant reference at time t0 (psi
/// at psi_inf): the controller's state set to z (integrand 0), its call,
/// the arm's step; the next z is the controller's integral advanced over
/// the period (`i_reach + f_reach h`: the explicit law's next integral,
/// the implicit law's itself).
fn period(
    ctrl: &mut dyn Controller,
    q_ref: &[f64],
    phi: f64,
    t0: f64,
    h: f64,
    x: &[f64],
) -> Vec<f64> {
    let chain = arm();
    let zero = [0.0; 3];
    let st = state_with(
        ctrl,
        t0 - h,
        &[
            ("i_surface", &zero),
            ("i_reach", &x[6..9]),
            ("phi", &[phi; 3]),
            ("f_surface", &zero),
            ("f_reach", &zero),
            ("phi_rate", &zero),
        ],
    );
    ctrl.set_state(&st).unwrap();
    let mut q: Vec<f64> = (0..3).map(|i| q_ref[i] + x[i]).collect();
    let mut qd = x[3..6].to_vec();
    let tau = ctrl.torque(t0, &q, &qd, q_ref, &zero, &zero).unwrap();
    euler_step(&chain, &mut q, &mut qd, &tau, h);
    let mut out: Vec<f64> = (0..3).map(|i| q[i] - q_ref[i]).collect();
    out.extend_from_slice(&qd);
    for i in 1..=3 {
        out.push(named(ctrl, &format!("i_reach_{i}")) + named(ctrl, &format!("f_reach_{i}")) * h);
    }
    out
}

/// The Jacobian of [`period`] at 0 by central differences.
fn linearised(ctrl: &mut dyn Controller, q_ref: &[f64], phi: f64, t0: f64, h: f64) -> DMatrix<f64> {
    // z moves e by ~h^2 z / c in one period: a small z step would be lost in
    // the rounding of q ~ 1 (the map is linear in z, the law's nonlinear
    // terms negligible at these gains).
    let scale = [1e-7, 1e-7, 1e-7, 1e-6, 1e-6, 1e-6, 0.1, 0.1, 0.1];
    let mut jac = DMatrix::zeros(9, 9);
    for k in 0..9 {
        let mut xp = vec![0.0; 9];
        let mut xm = vec![0.0; 9];
        xp[k] = scale[k];
        xm[k] = -scale[k];
        let fp = period(ctrl, q_ref, phi, t0, h, &xp);
        let fm = period(ctrl, q_ref, phi, t0, h, &xm);
        for r in 0..9 {
            jac[(r, k)] = (fp[r] - fm[r]) / (2.0 * scale[k]);
        }
    }
    jac
}

fn moduli(m: &DMatrix<f64>) -> Vec<f64> {
    let mut v: Vec<f64> = m.complex_eigenvalues().iter().map(|z| z.norm()).collect();
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v
}

/// The closed loop of the wired controller and the nominal arm, linearised
/// numerically about a constant reference (psi at psi_inf; the sqrt, sign
/// and KI terms made negligible, 1e-15 and 1e-12, so that the linear part
/// the analysis keeps is what is measured): with the implicit law its 9
/// eigenvalues are those of `implicit_surface_loop_matrix` (b = 1, no
/// delay), three per joint, inside the unit circle at phi = 200, 2000 and
/// 20000 (4, 40 and 400 times the explicit limit phi* = 50); with the
/// explicit law, its spectral radius is `SurfaceLoop`'s, above 1.
#[test]
fn the_linearised_wired_loop_has_the_implicit_surface_loops_eigenvalues_far_above_phi_star() {
    let (h, t0) = (1e-3, 40.0);
    let q_ref = reference().eval(0.0).unwrap().q;
    let tiny = |p: &mut PpItsmcParams, phi: f64, d: ReachingDiscretisation| {
        p.alpha10 = 1e-15;
        p.alpha30 = 1e-15;
        p.ki1 = 1e-12;
        p.ki2 = 1e-12;
        p.delta_s = 1e9;
        p.phi0 = vec![phi; 3];
        p.reaching_discretisation = d;
    };
    for phi in [200.0, 2000.0, 20000.0] {
        let base = PpItsmcParams::default();
        let (kp, a20, a40) = (base.kp, base.alpha20, base.alpha40);
        let expect = moduli(&implicit_surface_loop_matrix(kp, a20, a40, h, 1.0, phi));
        let radius =
            matrix_spectral_radius(&implicit_surface_loop_matrix(kp, a20, a40, h, 1.0, phi));
        assert!(radius < 1.0);
        let explicit_radius = SurfaceLoop {
            kp,
            alpha20: a20,
            alpha40: a40,
            h,
            plant_gain: 1.0,
            delay: 0,
            predicted: false,
            bandwidth: 0.0,
        }
        .spectral_radius(phi);
        assert!(explicit_radius > 1.0, "phi {phi}: {explicit_radius}");
        let builders: [&dyn Fn(ReachingDiscretisation) -> Box<dyn Controller>; 2] = [
            &|d| {
                let mut p = PpItsmcParams::default();
                tiny(&mut p, phi, d);
                Box::new(PpItsmc::new(arm(), p).unwrap())
            },
            &|d| {
                let mut pp = PpItsmcParams::default();
                tiny(&mut pp, phi, d);
                let p = PpItsmcRobustParams {
                    alpha10: pp.alpha10,
                    alpha30: pp.alpha30,
                    ki1: pp.ki1,
                    ki2: pp.ki2,
                    delta_s: pp.delta_s,
                    phi0: pp.phi0.clone(),
                    reaching_discretisation: d,
                    phi_cap: 0.0,
                    ..Default::default()
                };
                Box::new(PpItsmcRobust::new(arm(), p).unwrap())
            },
        ];
        for (which, make) in builders.iter().enumerate() {
            let mut ci = make(IMPLICIT);
            let got = moduli(&linearised(&mut *ci, &q_ref, phi, t0, h));
            // Each of the three moduli, once per joint.
            let mut want: Vec<f64> = expect.iter().flat_map(|&x| [x; 3]).collect();
            want.sort_by(|a, b| a.partial_cmp(b).unwrap());
            for (g, w) in got.iter().zip(&want) {
                assert_close(
                    *g,
                    *w,
                    1e-5,
                    &format!("controller {which}, phi {phi}: |lambda|"),
                );
            }
            assert!(got[8] < 1.0, "implicit, phi {phi}: radius {}", got[8]);
            let mut ce = make(EXPLICIT);
            let got = moduli(&linearised(&mut *ce, &q_ref, phi, t0, h));
            // (A radius of 5 to 290, where the finite differences' rounding
            // is amplified by the unstable mode: 1e-3 relative.)
            assert!(got[8] > 1.0);
            assert_close(
                got[8],
                explicit_radius,
                1e-3,
                &format!("controller {which}, phi {phi}: explicit radius"),
            );
        }
    }
}

/// Fix 1c with the implicit law: the floor is the lower edge of the
/// implicit surface loop's band for b_min at the design period (stable just
/// above it, unstable just below), below the explicit law's (backward Euler
/// damps, forward Euler does not) and below Routh's continuous floor.
#[test]
fn the_phi_floor_is_the_implicit_surface_loops_lower_edge() {
    for b in [0.28, 0.31] {
        let p = |d| PpItsmcRobustParams {
            plant_gain_min: b,
            reaching_discretisation: d,
            phi_cap: if d == IMPLICIT { 0.0 } else { 0.8 },
            ..Default::default()
        };
        let ci = PpItsmcRobust::new(arm(), p(IMPLICIT)).unwrap();
        let ce = PpItsmcRobust::new(arm(), p(EXPLICIT)).unwrap();
        let (fi, fe) = (ci.phi_low()[0], ce.phi_low()[0]);
        let q = PpItsmcRobustParams::default();
        let rad = |phi| {
            matrix_spectral_radius(&implicit_surface_loop_matrix(
                q.kp, q.alpha20, q.alpha40, 1e-3, b, phi,
            ))
        };
        assert!(rad(fi * (1.0 + 1e-6)) < 1.0, "b {b}: floor {fi}");
        assert!(rad(fi * (1.0 - 1e-6)) >= 1.0, "b {b}: floor {fi}");
        let routh = (0..=100000)
            .map(|k| 10f64.powf(2.0 * k as f64 / 100000.0))
            .find(|&phi| b > continuous_gain_limit(q.kp, q.alpha20, q.alpha40, phi))
            .unwrap();
        assert!(
            fi > 1.0 && fi < routh && routh < fe,
            "b {b}: {fi} vs {routh} vs {fe}"
        );
        println!("b_min {b}: phi floor implicit {fi:.4}, continuous {routh:.4}, explicit {fe:.4}");
    }
}

fn experiment(table: &str, body: &str) -> Result<ExperimentConfig, String> {
    let text = format!("[{table}]\n{body}\n");
    ExperimentConfig::from_toml_str(&text, "t.toml", 3)
        .and_then(|c| c.validate(3).map(|_| c))
        .map_err(|e| e.to_string())
}

#[test]
fn bad_values_are_refused_naming_the_key() {
    for table in ["pp_itsmc", "pp_itsmc_robust"] {
        let e = experiment(table, "reaching_discretisation = \"backward\"").unwrap_err();
        assert!(
            e.contains("reaching_discretisation") && e.contains("backward"),
            "{e}"
        );
        let e = experiment(table, "reaching_discretisation = 1").unwrap_err();
        assert!(e.contains("reaching_discretisation"), "{e}");
        experiment(table, "reaching_discretisation = \"implicit\"").unwrap();
        experiment(table, "reaching_discretisation = \"explicit\"").unwrap();
    }
    // What the implicit form cannot honour.
    let e = experiment(
        "pp_itsmc_robust",
        "reaching_discretisation = \"implicit\"\nanti_windup = true",
    )
    .unwrap_err();
    assert!(
        e.contains("reaching_discretisation") && e.contains("anti_windup"),
        "{e}"
    );
    let e = experiment(
        "pp_itsmc_robust",
        "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\ncompensator_delay = 2",
    )
    .unwrap_err();
    assert!(
        e.contains("reaching_discretisation") && e.contains("compensator_delay = 2"),
        "{e}"
    );
    // With the cap kept, or the delay predicted, it is accepted.
    experiment(
        "pp_itsmc_robust",
        "reaching_discretisation = \"implicit\"\ncompensator_delay = 2",
    )
    .unwrap();
    experiment(
        "pp_itsmc_robust",
        "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\ndelay_prediction = 2",
    )
    .unwrap();
    // The horizon (I15): at least one period, finite, only with the implicit law.
    for bad in ["0.5", "0.0", "-2.0", "nan", "inf"] {
        let e = experiment(
            "pp_itsmc_robust",
            &format!("reaching_discretisation = \"implicit\"\nimplicit_horizon = {bad}"),
        )
        .unwrap_err();
        assert!(e.contains("implicit_horizon"), "{bad}: {e}");
    }
    let e = experiment("pp_itsmc_robust", "implicit_horizon = 3.0").unwrap_err();
    assert!(
        e.contains("implicit_horizon") && e.contains("reaching_discretisation"),
        "{e}"
    );
    experiment(
        "pp_itsmc_robust",
        "reaching_discretisation = \"implicit\"\nphi_cap = 0.0\nimplicit_horizon = 3.0\ndelay_prediction = 2",
    )
    .unwrap();
    // The estimate's bandwidth: finite, >= 0, only with the implicit law.
    for bad in ["-1.0", "nan", "inf"] {
        let e = experiment(
            "pp_itsmc_robust",
            &format!("reaching_discretisation = \"implicit\"\nestimate_bandwidth = {bad}"),
        )
        .unwrap_err();
        assert!(e.contains("estimate_bandwidth"), "{bad}: {e}");
    }
    let e = experiment("pp_itsmc_robust", "estimate_bandwidth = 50.0").unwrap_err();
    assert!(
        e.contains("estimate_bandwidth") && e.contains("reaching_discretisation"),
        "{e}"
    );
    // The default horizon is not written out; another one is.
    let write = |p: &PpItsmcRobustParams| toml::to_string(p).unwrap();
    let default = PpItsmcRobustParams::default();
    assert!(!write(&default).contains("implicit_horizon"));
    let three = PpItsmcRobustParams {
        reaching_discretisation: IMPLICIT,
        implicit_horizon: 3.0,
        ..PpItsmcRobustParams::default()
    };
    assert!(write(&three).contains("implicit_horizon = 3.0"));
}

/// The implicit controllers run the paper's case (uncertain plant, 20 s on
/// the RK4 arm of `episode::run`) without leaving psi, with no cap.
#[test]
fn the_implicit_controllers_run_the_paper_case() {
    let reference = reference();
    let mut a = PpItsmc::new(
        arm(),
        PpItsmcParams {
            reaching_discretisation: IMPLICIT,
            ..Default::default()
        },
    )
    .unwrap();
    let mut b = PpItsmcRobust::new(
        arm(),
        PpItsmcRobustParams {
            reaching_discretisation: IMPLICIT,
            phi_cap: 0.0,
            ..Default::default()
        },
    )
    .unwrap();
    let q = PpItsmcParams::default();
    let psi: Vec<PerformanceFunction> = (0..3)
        .map(|i| PerformanceFunction::new(q.psi0[i], q.psi_inf[i], q.mu).unwrap())
        .collect();
    for c in [&mut a as &mut dyn Controller, &mut b] {
        let (log, _) = run(c, &mut paper_plant(&reference), &reference, 1e-3, 20000).unwrap();
        let mut worst: f64 = 0.0;
        for (k, &t) in log.t.iter().enumerate() {
            for i in 0..3 {
                worst = worst.max((log.q[k][i] - log.q_ref[k][i]).abs() / psi[i].eval(t).psi);
            }
        }
        assert!(worst < 1.0, "max |e| / psi: {worst}");
        println!("max |e| / psi over 20 s: {worst:.3}");
    }
}
