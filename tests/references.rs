//! The n-joint references: minimum-jerk waypoints, sums of sines, the
//! user's samples (quintic Hermite), and a Cartesian path through the
//! numerical IK on any arm. Every q_d' and q_d'' against central
//! differences; the IK's forward kinematics against the path; refusals.

#![allow(clippy::needless_range_loop)]

use crate::common;
use std::f64::consts::FRAC_PI_2;

use common::{assert_close, asymmetric_chain, diff_vec, Sampler};
use prescribed::model::{Link, SerialChain};
use prescribed::trajectory::resolved_rate::jacobian_and_rate;
use prescribed::trajectory::{
    CartesianIkTrajectory, CartesianPath, IkTrajectory, JointTrajectory, PaperPath, ReferenceSpec,
    ResolvedRateParams, SampledTrajectory, SineSum, SinusoidalTrajectory, WaypointTrajectory,
};
use prescribed::Error;

fn q_of(tr: &dyn JointTrajectory, t: f64) -> Vec<f64> {
    tr.eval(t).unwrap().q
}
fn qd_of(tr: &dyn JointTrajectory, t: f64) -> Vec<f64> {
    tr.eval(t).unwrap().qd
}

/// q_d' and q_d'' of `tr` against central differences of q_d and q_d' at `times`.
fn check_derivatives(tr: &dyn JointTrajectory, times: &[f64], h: f64, tol: f64, what: &str) {
    for &t in times {
        let r = tr.eval(t).unwrap();
        let v = diff_vec(|s| q_of(tr, s), t, h);
        let a = diff_vec(|s| qd_of(tr, s), t, h);
        for i in 0..tr.dof() {
            assert_close(r.qd[i], v[i], tol, &format!("{what}: t = {t}: q_d'[{i}]"));
            assert_close(r.qdd[i], a[i], tol, &format!("{what}: t = {t}: q_d''[{i}]"));
        }
    }
}

/// The Franka Panda's kinematics (its URDF joint frames; hand at 0.21 m).
fn panda() -> SerialChain {
    let frames: [([f64; 3], f64); 7] = [
        ([0.0, 0.0, 0.333], 0.0),
        ([0.0, 0.0, 0.0], -FRAC_PI_2),
        ([0.0, -0.316, 0.0], FRAC_PI_2),
        ([0.0825, 0.0, 0.0], FRAC_PI_2),
        ([-0.0825, 0.384, 0.0], -FRAC_PI_2),
        ([0.0, 0.0, 0.0], FRAC_PI_2),
        ([0.088, 0.0, 0.0], FRAC_PI_2),
    ];
    let links = frames
        .iter()
        .enumerate()
        .map(|(i, (o, roll))| Link {
            name: format!("link{}", i + 1),
            origin: *o,
            rpy: [*roll, 0.0, 0.0],
            axis: [0.0, 0.0, 1.0],
            mass: 1.0,
            com: [0.0, 0.0, 0.0],
            inertia: [0.01, 0.01, 0.01, 0.0, 0.0, 0.0],
            ..Link::default()
        })
        .collect();
    SerialChain::new("panda", links, [0.0, 0.0, -9.81], [0.0, 0.0, 0.21]).unwrap()
}

const PANDA_HOME: [f64; 7] = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785];

fn circle_path() -> CartesianPath {
    // A 10 cm circle in the y-z plane at 0.5 rad/s, plus a slow drift in x.
    CartesianPath::Sines(
        SineSum::new(
            vec![0.0, 0.0, 0.0],
            vec![vec![0.05], vec![0.1], vec![0.1]],
            vec![vec![0.3], vec![0.5], vec![0.5]],
            Some(vec![vec![0.0], vec![0.0], vec![FRAC_PI_2]]),
        )
        .unwrap(),
    )
}

fn panda_ik(duration: f64) -> CartesianIkTrajectory {
    let mut p = ResolvedRateParams::new(circle_path(), PANDA_HOME.to_vec());
    p.relative_to_start = true;
    CartesianIkTrajectory::new(&panda(), p, duration).unwrap()
}

#[test]
fn minimum_jerk_waypoints_rest_at_the_waypoints_and_match_central_differences() {
    let w = WaypointTrajectory::new(
        vec![0.5, 2.0, 3.0, 5.5],
        vec![
            vec![0.0, 1.0, -0.5],
            vec![0.4, -0.2, 0.3],
            vec![0.4, 0.6, 0.0],
            vec![-1.0, 0.0, 0.2],
        ],
    )
    .unwrap();
    for (k, &tk) in w.times.iter().enumerate() {
        let r = w.eval(tk).unwrap();
        assert_eq!(r.q, w.points[k]);
        assert!(r.qd.iter().chain(&r.qdd).all(|&x| x.abs() < 1e-12));
    }
    // held before the first and after the last waypoint
    assert_eq!(w.eval(0.0).unwrap().q, w.points[0]);
    assert_eq!(w.eval(9.0).unwrap().q, w.points[3]);
    // midpoint of a segment: s(1/2) = 1/2
    let mid = w.eval(1.25).unwrap().q;
    assert_close(mid[0], 0.2, 1e-15, "midpoint");
    let times: Vec<f64> = (0..600)
        .map(|k| 0.013 + k as f64 * 0.01)
        .filter(|t| w.times.iter().all(|tk| (t - tk).abs() > 1e-3))
        .collect();
    check_derivatives(&w, &times, 1e-6, 1e-7, "waypoints");
}

#[test]
fn bad_waypoints_are_refused_naming_the_value() {
    let p = |v: &[f64]| v.to_vec();
    type Case = (Vec<f64>, Vec<Vec<f64>>, &'static str);
    let cases: Vec<Case> = vec![
        (vec![0.0], vec![p(&[1.0])], "at least two"),
        (vec![0.0, 1.0, 2.0], vec![p(&[1.0]), p(&[2.0])], "times"),
        (vec![0.0, 1.0], vec![p(&[1.0]), p(&[2.0, 3.0])], "points[1]"),
        (vec![0.0, 1.0], vec![p(&[1.0]), p(&[f64::NAN])], "points[1]"),
        (vec![0.0, 1.0, 1.0], vec![p(&[1.0]); 3], "times[2]"),
        (vec![0.0, 2.0, 1.0], vec![p(&[1.0]); 3], "times[2]"),
        (vec![-1.0, 2.0], vec![p(&[1.0]); 2], "times[0]"),
        (vec![0.0, f64::INFINITY], vec![p(&[1.0]); 2], "times[1]"),
        (vec![0.0, 1.0], vec![vec![], vec![]], "points[0]"),
    ];
    for (times, points, key) in cases {
        let e = WaypointTrajectory::new(times.clone(), points).unwrap_err();
        assert!(e.to_string().contains(key), "{times:?}: {e}");
    }
}

#[test]
fn sums_of_sines_match_central_differences_and_one_term_is_the_sinusoid() {
    let s = SineSum::new(
        vec![0.1, -0.2],
        vec![vec![0.3, 0.05, 0.02], vec![0.4]],
        vec![vec![0.5, 2.0, 7.0], vec![1.5]],
        Some(vec![vec![0.0, 1.0, -0.3], vec![0.2]]),
    )
    .unwrap();
    let times: Vec<f64> = (0..400).map(|k| k as f64 * 0.05).collect();
    check_derivatives(&s, &times, 1e-5, 1e-8, "sines");
    let one = SineSum::new(
        vec![0.1, -0.2],
        vec![vec![0.3], vec![0.4]],
        vec![vec![0.5], vec![1.5]],
        Some(vec![vec![0.7], vec![0.2]]),
    )
    .unwrap();
    let sin = SinusoidalTrajectory::new(
        vec![0.1, -0.2],
        vec![0.3, 0.4],
        vec![0.5, 1.5],
        vec![0.7, 0.2],
    )
    .unwrap();
    for &t in &times {
        assert_eq!(one.eval(t).unwrap(), sin.eval(t).unwrap());
    }
    for (args, key) in [
        ((vec![], vec![], vec![], None), "offset"),
        (
            (vec![0.0], vec![vec![1.0]], vec![vec![1.0, 2.0]], None),
            "omega[0]",
        ),
        (
            (vec![0.0, 0.0], vec![vec![1.0]], vec![vec![1.0]], None),
            "amplitude",
        ),
        (
            (
                vec![0.0],
                vec![vec![1.0]],
                vec![vec![1.0]],
                Some(vec![vec![f64::NAN]]),
            ),
            "phase[0]",
        ),
    ] {
        let e = SineSum::new(args.0, args.1, args.2, args.3).unwrap_err();
        assert!(e.to_string().contains(key), "{key}: {e}");
    }
}

#[test]
fn samples_are_returned_at_the_grid_and_interpolated_c2_between() {
    let s = SineSum::new(
        vec![0.1, -0.2, 0.0],
        vec![vec![0.3, 0.05], vec![0.4], vec![1.0]],
        vec![vec![0.5, 2.0], vec![1.5], vec![3.0]],
        None,
    )
    .unwrap();
    let (dt, steps, n) = (0.01, 500, 3);
    let (mut q, mut qd, mut qdd) = (vec![], vec![], vec![]);
    for k in 0..=steps {
        let r = s.eval(k as f64 * dt).unwrap();
        q.extend(r.q);
        qd.extend(r.qd);
        qdd.extend(r.qdd);
    }
    let tab = SampledTrajectory::new(dt, n, &q, &qd, &qdd).unwrap();
    assert_eq!(tab.horizon(), 5.0);
    for k in 0..=steps {
        let r = tab.eval(k as f64 * dt).unwrap();
        assert_eq!(r.q, q[k * n..(k + 1) * n]);
        assert_eq!(r.qd, qd[k * n..(k + 1) * n]);
        assert_eq!(r.qdd, qdd[k * n..(k + 1) * n]);
    }
    // between nodes: the interpolant is within O(dt^6) of the sampled function
    let mut rng = Sampler::new(5);
    for _ in 0..500 {
        let t = rng.uniform(0.0, 5.0);
        let (a, b) = (tab.eval(t).unwrap(), s.eval(t).unwrap());
        for i in 0..n {
            assert_close(a.q[i], b.q[i], 1e-10, "q between nodes");
            assert_close(a.qd[i], b.qd[i], 1e-8, "q' between nodes");
            assert_close(a.qdd[i], b.qdd[i], 1e-5, "q'' between nodes");
        }
    }
    // and its own derivatives are exact: central differences inside segments
    let times: Vec<f64> = (0..300).map(|k| 0.0031 + k as f64 * 0.0163).collect();
    check_derivatives(&tab, &times, 1e-7, 1e-6, "samples");
    // refusals
    assert!(tab.eval(5.0 + 1e-9).is_err());
    assert!(tab.eval(-1e-12).is_err());
    assert!(tab.eval(f64::NAN).is_err());
    let e = SampledTrajectory::new(dt, n, &q, &qd[1..], &qdd).unwrap_err();
    assert!(e.to_string().contains("qd"), "{e}");
    let e = SampledTrajectory::new(dt, n, &q[..3], &qd[..3], &qdd[..3]).unwrap_err();
    assert!(e.to_string().contains("at least 2 rows"), "{e}");
    let e = SampledTrajectory::new(0.0, n, &q, &qd, &qdd).unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
    let e = SampledTrajectory::new(dt, 4, &q, &qd, &qdd).unwrap_err();
    assert!(e.to_string().contains("whole rows"), "{e}");
    let mut bad = qdd.clone();
    bad[40] = f64::NAN;
    let e = SampledTrajectory::new(dt, n, &q, &qd, &bad).unwrap_err();
    assert!(matches!(e, Error::NonFinite { .. }), "{e}");
}

#[test]
fn jacobian_rate_matches_central_differences_of_the_jacobian() {
    let mut rng = Sampler::new(9);
    for chain in [panda(), asymmetric_chain(), SerialChain::default_arm()] {
        let n = chain.dof();
        for _ in 0..50 {
            let q = rng.vec(n, -2.5, 2.5);
            let qd = rng.vec(n, -2.0, 2.0);
            let (j, jd) = jacobian_and_rate(&chain, &q, &qd);
            let h = 1e-6;
            let jp = chain.jacobian(&common::add(&q, &qd, h));
            let jm = chain.jacobian(&common::add(&q, &qd, -h));
            for r in 0..3 {
                for c in 0..n {
                    assert_close(j[(r, c)], chain.jacobian(&q)[(r, c)], 0.0, "J");
                    let fd = (jp[(r, c)] - jm[(r, c)]) / (2.0 * h);
                    assert_close(
                        jd[(r, c)],
                        fd,
                        1e-7,
                        &format!("{}: J'[{r},{c}]", chain.name()),
                    );
                }
            }
            // and J' q' is the chain's velocity-product term
            let b = chain.jdot_qdot(&q, &qd);
            for r in 0..3 {
                let s: f64 = (0..n).map(|c| jd[(r, c)] * qd[c]).sum();
                assert_close(s, b[r], 1e-12, "J' q'");
            }
        }
    }
}

#[test]
fn cartesian_ik_on_a_redundant_arm_follows_the_path_and_is_smooth() {
    let chain = panda();
    let tr = panda_ik(10.0);
    assert_eq!(tr.dof(), 7);
    // relative_to_start: q_d(0) = q_init exactly
    assert_eq!(tr.eval(0.0).unwrap().q, PANDA_HOME.to_vec());
    // forward kinematics of q_d(t) on the path, at nodes and between them
    let mut worst: f64 = 0.0;
    let mut rng = Sampler::new(3);
    let times: Vec<f64> = (0..=10_000)
        .map(|k| k as f64 * 1e-3)
        .chain((0..2000).map(|_| rng.uniform(0.0, 10.0)))
        .collect();
    for &t in &times {
        let r = tr.eval(t).unwrap();
        let p = chain.end_effector(&r.q);
        let target = tr.target(t).unwrap();
        worst = worst.max((p - target).amax());
        // J q_d' = p_d' (the task in velocity) at the nodes
        if (t * 1e3 - (t * 1e3).round()).abs() < 1e-9 {
            let v = chain.end_effector_velocity(&r.q, &r.qd);
            let pv = tr.params().path.point(t).unwrap().v;
            for k in 0..3 {
                assert_close(v[k], pv[k], 1e-10, &format!("t = {t}: J q_d'"));
            }
        }
    }
    assert!(worst <= 1e-9, "fk(q_d) - p_d reaches {worst:e} m");
    let fd_times: Vec<f64> = (0..200).map(|k| 0.00037 + k as f64 * 0.0497).collect();
    check_derivatives(&tr, &fd_times, 1e-6, 1e-6, "panda IK");
    // the posture task acts in the null space: with gain 0 the same path is
    // followed, by a different joint motion
    let mut p = tr.params().clone();
    p.posture_gain = 0.0;
    p.posture = Some(vec![0.5; 7]);
    let free = CartesianIkTrajectory::new(&chain, p.clone(), 10.0).unwrap();
    p.posture_gain = 2.0;
    let pulled = CartesianIkTrajectory::new(&chain, p, 10.0).unwrap();
    let (a, b) = (free.eval(8.0).unwrap(), pulled.eval(8.0).unwrap());
    let dist = |q: &[f64]| q.iter().map(|x| (x - 0.5).powi(2)).sum::<f64>().sqrt();
    assert!(
        dist(&b.q) < dist(&a.q) - 0.1,
        "{} vs {}",
        dist(&b.q),
        dist(&a.q)
    );
    for tr in [&free, &pulled] {
        let q = tr.eval(8.0).unwrap().q;
        assert!((chain.end_effector(&q) - tr.target(8.0).unwrap()).amax() < 1e-9);
    }
}

#[test]
fn cartesian_ik_on_the_elbow_arm_is_the_analytic_ik() {
    let chain = SerialChain::default_arm();
    let analytic = IkTrajectory::new(&chain, PaperPath::default()).unwrap();
    // start away from the solution: the damped least squares finds the
    // elbow-up one from a guess on its side
    let p = ResolvedRateParams::new(
        CartesianPath::Paper(PaperPath::default()),
        vec![0.3, 0.5, -1.5],
    );
    let numeric = CartesianIkTrajectory::new(&chain, p, 20.0).unwrap();
    let mut rng = Sampler::new(11);
    for t in (0..=2000)
        .map(|k| k as f64 * 0.01)
        .chain((0..500).map(|_| rng.uniform(0.0, 20.0)))
    {
        let (a, b) = (analytic.eval(t).unwrap(), numeric.eval(t).unwrap());
        for i in 0..3 {
            assert_close(b.q[i], a.q[i], 1e-10, &format!("t = {t}: q[{i}]"));
            assert_close(b.qd[i], a.qd[i], 1e-9, &format!("t = {t}: q'[{i}]"));
            assert_close(b.qdd[i], a.qdd[i], 1e-6, &format!("t = {t}: q''[{i}]"));
        }
    }
}

#[test]
fn cartesian_ik_refuses_unreachable_singular_and_bad_input() {
    let chain = panda();
    let far = CartesianPath::Waypoints(
        WaypointTrajectory::new(
            vec![0.0, 1.0],
            vec![vec![2.0, 0.0, 0.5], vec![2.0, 0.0, 0.5]],
        )
        .unwrap(),
    );
    let e = CartesianIkTrajectory::new(
        &chain,
        ResolvedRateParams::new(far, PANDA_HOME.to_vec()),
        1.0,
    )
    .unwrap_err();
    assert!(matches!(e, Error::Unreachable { t, .. } if t == 0.0), "{e}");
    // a path that stretches the arm straight: singular on the way, at its time
    let mut p = ResolvedRateParams::new(
        CartesianPath::Waypoints(
            WaypointTrajectory::new(
                vec![0.0, 4.0],
                vec![vec![0.0, 0.0, 0.0], vec![0.8, 0.0, 0.0]],
            )
            .unwrap(),
        ),
        PANDA_HOME.to_vec(),
    );
    p.relative_to_start = true;
    let e = CartesianIkTrajectory::new(&chain, p.clone(), 5.0).unwrap_err();
    match &e {
        Error::Singular { t, what, .. } => {
            assert!(*t > 0.0 && *t < 4.0, "{e}");
            assert!(what.contains("smallest singular value"), "{e}");
        }
        Error::Unreachable { t, .. } => assert!(*t > 0.0 && *t < 4.0, "{e}"),
        _ => panic!("{e}"),
    }
    // bad settings, named
    for (edit, key) in [
        (
            &(|p: &mut ResolvedRateParams| p.q_init.pop().map(|_| ()))
                as &dyn Fn(&mut ResolvedRateParams) -> Option<()>,
            "q_init",
        ),
        (
            &|p: &mut ResolvedRateParams| {
                p.posture = Some(vec![f64::NAN; 7]);
                None
            },
            "posture",
        ),
        (
            &|p: &mut ResolvedRateParams| {
                p.posture_gain = -1.0;
                None
            },
            "posture_gain",
        ),
        (
            &|p: &mut ResolvedRateParams| {
                p.step = 0.0;
                None
            },
            "step",
        ),
        (
            &|p: &mut ResolvedRateParams| {
                p.min_singular_value = f64::NAN;
                None
            },
            "min_singular_value",
        ),
    ] {
        let mut q = p.clone();
        edit(&mut q);
        let e = CartesianIkTrajectory::new(&chain, q, 1.0).unwrap_err();
        assert!(e.to_string().contains(key), "{key}: {e}");
    }
    // two joints cannot follow a 3-D path
    let two = SerialChain::new(
        "two",
        chain.links()[..2].to_vec(),
        [0.0, 0.0, -9.81],
        [0.0, 0.0, 0.2],
    )
    .unwrap();
    let e = CartesianIkTrajectory::new(
        &two,
        ResolvedRateParams::new(circle_path(), vec![0.0; 2]),
        1.0,
    )
    .unwrap_err();
    assert!(matches!(e, Error::Structure(_)), "{e}");
    // beyond the horizon
    let tr = panda_ik(1.0);
    assert!(tr.eval(1.0).is_ok());
    assert!(tr.eval(tr.horizon() + 1e-6).is_err());
}

#[test]
fn reference_table_parses_each_kind_and_refuses_unknown_keys() {
    #[derive(serde::Deserialize)]
    struct Doc {
        reference: ReferenceSpec,
    }
    let parse = |s: &str| toml::from_str::<Doc>(s).map(|d| d.reference);
    let w = parse("[reference]\nkind = \"waypoints\"\ntimes = [0.0, 1.0]\npoints = [[0.0, 1.0], [1.0, 0.0]]\n").unwrap();
    assert_eq!(w.kind(), "waypoints");
    assert!(w.validate(2).is_ok());
    assert!(w
        .validate(3)
        .unwrap_err()
        .to_string()
        .contains("2 joints, the arm 3"));
    let s = parse(
        "[reference]\nkind = \"sines\"\noffset = [0.0]\namplitude = [[0.1]]\nomega = [[1.0]]\n",
    )
    .unwrap();
    assert_eq!(s.kind(), "sines");
    let c = parse(
        "[reference]\nkind = \"cartesian\"\nq_init = [0.0, 0.3, -1.2]\n[reference.path]\nkind = \"paper\"\n",
    )
    .unwrap();
    let built = c
        .build(&SerialChain::default_arm(), PaperPath::default(), 2.0)
        .unwrap();
    assert_eq!(built.dof(), 3);
    assert!(parse("[reference]\nkind = \"sines\"\noffset = [0.0]\namplitude = [[0.1]]\nomega = [[1.0]]\nfoo = 1\n").is_err());
    assert!(parse("[reference]\nkind = \"spline\"\n").is_err());
    assert!(parse("[reference]\nkind = \"cartesian\"\nq_init = [0.0]\nstep = 0.1\nbar = 2\n[reference.path]\nkind = \"paper\"\n").is_err());
    assert_eq!(ReferenceSpec::default().kind(), "paper");
    let paper = ReferenceSpec::default()
        .build(&SerialChain::default_arm(), PaperPath::default(), 20.0)
        .unwrap();
    let direct = IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap();
    assert_eq!(paper.eval(1.0).unwrap(), direct.eval(1.0).unwrap());
    assert!(ReferenceSpec::default()
        .build(&panda(), PaperPath::default(), 1.0)
        .is_err());
}
