//! The reference: the paper's path (eq. 27), the elbow arm's closed forms
//! against the generic chain, analytic IK, and the joint-space derivatives
//! against central differences.

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use crate::common;
use common::{assert_close, asymmetric_chain, diff_vec, Sampler};
use nalgebra::{Matrix3, Vector3};
use prescribed::model::SerialChain;
use prescribed::trajectory::ik::{
    smallest_singular_value, smallest_singular_value_bound, MIN_SINGULAR_VALUE_PER_REACH,
};
use prescribed::trajectory::{
    ElbowArm, IkTrajectory, JointTrajectory, PaperPath, SinusoidalTrajectory,
};
use prescribed::Error;

fn arm() -> ElbowArm {
    ElbowArm::from_chain(&SerialChain::default_arm()).unwrap()
}

fn v3(v: &Vector3<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

/// Times 0, 0.01, ..., 20 s.
fn path_times() -> impl Iterator<Item = f64> {
    (0..=2000).map(|k| k as f64 * 0.01)
}

#[test]
fn paper_path_is_eq27_and_its_derivatives_match_central_differences() {
    let path = PaperPath::default();
    for t in path_times() {
        let c = path.eval(t);
        assert_close(c.p.x, 0.85 - 0.01 * t, 1e-15, "x");
        assert_close(c.p.y, 0.2 + 0.2 * (0.5 * t).sin(), 1e-15, "y");
        assert_close(c.p.z, 0.7 + 0.2 * (0.5 * t).cos(), 1e-15, "z");
        let h = 1e-5;
        let v = diff_vec(|s| v3(&path.eval(s).p), t, h);
        let a = diff_vec(|s| v3(&path.eval(s).v), t, h);
        for k in 0..3 {
            assert_close(c.v[k], v[k], 1e-9, &format!("t = {t}: p'[{k}]"));
            assert_close(c.a[k], a[k], 1e-9, &format!("t = {t}: p''[{k}]"));
        }
    }
    let bad = PaperPath {
        wz: f64::NAN,
        ..PaperPath::default()
    };
    assert!(bad.validate().unwrap_err().to_string().contains("path.wz"));
    assert!(IkTrajectory::new(&SerialChain::default_arm(), bad).is_err());
}

#[test]
fn elbow_geometry_of_the_default_arm() {
    let a = arm();
    assert_eq!((a.d1, a.l2, a.l3), (0.45, 0.6, 0.6));
}

#[test]
fn elbow_closed_forms_equal_the_generic_chain() {
    let chain = SerialChain::default_arm();
    let a = arm();
    let mut rng = Sampler::new(21);
    for k in 0..200 {
        let q: [f64; 3] = rng.vec(3, -3.2, 3.2).try_into().unwrap();
        let qd: [f64; 3] = rng.vec(3, -2.0, 2.0).try_into().unwrap();
        let p = a.forward(&q);
        let pc = chain.end_effector(&q);
        let (j, bias) = a.jacobian_and_bias(&q, &qd);
        let jc = chain.jacobian(&q);
        let bc = chain.jdot_qdot(&q, &qd);
        for r in 0..3 {
            assert_close(p[r], pc[r], 1e-14, &format!("state {k}: FK[{r}]"));
            assert_close(bias[r], bc[r], 1e-12, &format!("state {k}: J' qd [{r}]"));
            for c in 0..3 {
                assert_close(
                    j[(r, c)],
                    jc[(r, c)],
                    1e-14,
                    &format!("state {k}: J[{r},{c}]"),
                );
            }
        }
    }
}

#[test]
fn ik_inverts_fk_on_the_path_and_on_random_elbow_up_configurations() {
    let a = arm();
    let path = PaperPath::default();
    for t in path_times() {
        let p = path.eval(t).p;
        let q = a.inverse(t, &p).unwrap();
        assert!(q[2] < 0.0, "t = {t}: not elbow up: q3 = {}", q[2]);
        let back = a.forward(&q);
        for k in 0..3 {
            assert_close(back[k], p[k], 1e-13, &format!("t = {t}: FK(IK(p))[{k}]"));
        }
    }
    let mut rng = Sampler::new(22);
    let mut checked = 0;
    while checked < 200 {
        let q = [
            rng.uniform(-3.0, 3.0),
            rng.uniform(-1.4, 1.5),
            rng.uniform(-3.0, -0.05),
        ];
        // IK's q1 = atan2(y, x) is the branch with the wrist in front of the base axis.
        let reach = a.l2 * q[1].cos() + a.l3 * (q[1] + q[2]).cos();
        if reach < 0.05 {
            continue;
        }
        let back = a.inverse(0.0, &a.forward(&q)).unwrap();
        for k in 0..3 {
            assert_close(back[k], q[k], 1e-9, &format!("IK(FK({q:?}))[{k}]"));
        }
        checked += 1;
    }
}

#[test]
fn ik_trajectory_derivatives_match_central_differences_along_the_path() {
    let traj = IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap();
    assert_eq!(traj.dof(), 3);
    let h = 1e-5;
    for t in (0..=400).map(|k| k as f64 * 0.05) {
        let r = traj.eval(t).unwrap();
        assert!(r.q[2] < 0.0, "t = {t}: q3 = {} is not elbow up", r.q[2]);
        let qd = diff_vec(|s| traj.eval(s).unwrap().q, t, h);
        let qdd = diff_vec(|s| traj.eval(s).unwrap().qd, t, h);
        for i in 0..3 {
            assert_close(r.qd[i], qd[i], 1e-8, &format!("t = {t}: q_d'[{i}]"));
            assert_close(r.qdd[i], qdd[i], 1e-7, &format!("t = {t}: q_d''[{i}]"));
        }
        // The reference reproduces the path's velocity and acceleration.
        let a = traj.arm();
        let c = traj.path().eval(t);
        let q: [f64; 3] = r.q.clone().try_into().unwrap();
        let qdv: [f64; 3] = r.qd.clone().try_into().unwrap();
        let (j, bias) = a.jacobian_and_bias(&q, &qdv);
        let v = j * Vector3::from(qdv);
        let acc = j * Vector3::from_column_slice(&r.qdd) + bias;
        for k in 0..3 {
            assert_close(v[k], c.v[k], 1e-12, &format!("t = {t}: J q_d' = p'"));
            assert_close(
                acc[k],
                c.a[k],
                1e-11,
                &format!("t = {t}: J q_d'' + J' q_d' = p''"),
            );
        }
        // eval_into agrees with eval.
        let (mut q1, mut q2, mut q3) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        traj.eval_into(t, &mut q1, &mut q2, &mut q3).unwrap();
        assert_eq!((q1.to_vec(), q2.to_vec(), q3.to_vec()), (r.q, r.qd, r.qdd));
    }
}

fn static_path(x: f64, y: f64, z: f64) -> PaperPath {
    PaperPath {
        x0: x,
        vx: 0.0,
        y0: y,
        ay: 0.0,
        wy: 0.5,
        z0: z,
        az: 0.0,
        wz: 0.5,
    }
}

#[test]
fn unreachable_and_singular_points_are_errors_never_nan() {
    let chain = SerialChain::default_arm();
    // Out of reach.
    let far = PaperPath {
        x0: 3.0,
        ..PaperPath::default()
    };
    match IkTrajectory::new(&chain, far) {
        Err(Error::Unreachable { t, x, .. }) => {
            assert_eq!(t, 0.0);
            assert_eq!(x, 3.0);
        }
        other => panic!("x0 = 3 should be refused as unreachable, got {other:?}"),
    }
    // Reachable at the start, out of reach later: the evaluation says so.
    let leaving = PaperPath {
        x0: 1.0,
        vx: 0.1,
        ..PaperPath::default()
    };
    let traj = IkTrajectory::new(&chain, leaving).unwrap();
    assert!(traj.eval(0.0).is_ok());
    assert!(matches!(traj.eval(5.0), Err(Error::Unreachable { t, .. }) if t == 5.0));
    // A point too close to the shoulder is unreachable too only if l2 != l3;
    // the default arm can fold, so check the inner bound with an uneven arm.
    let a = arm();
    let uneven = ElbowArm { l3: 0.3, ..a };
    assert!(matches!(
        uneven.inverse(1.0, &Vector3::new(0.1, 0.0, 0.45)),
        Err(Error::Unreachable { .. })
    ));
    assert!(matches!(
        a.inverse(0.0, &Vector3::new(f64::NAN, 0.0, 0.5)),
        Err(Error::Unreachable { .. })
    ));
    // Singular points: on the base axis (x = y = 0), and the stretched arm.
    for (x, y, z, what) in [
        (0.0, 0.0, 0.7, "on the base axis"),
        (0.0, 0.0, 0.45, "at the shoulder"),
        (1.2, 0.0, 0.45, "stretched"),
        (0.0, 1.2, 0.45, "stretched along y"),
        (0.6, 0.0, 0.45 + 0.6 * 3f64.sqrt(), "stretched upwards"),
    ] {
        match IkTrajectory::new(&chain, static_path(x, y, z)) {
            Err(Error::Singular { .. }) | Err(Error::Unreachable { .. }) => {}
            other => panic!("{what}: expected Singular or Unreachable, got {other:?}"),
        }
    }
    // Approaching the singular sets on a moving path: an error or finite numbers, never NaN.
    for k in 0..=60 {
        let eps = 10f64.powi(-k / 4);
        for p in [
            PaperPath {
                x0: 1.2 - eps,
                z0: 0.45,
                az: 0.0,
                y0: 0.0,
                ..PaperPath::default()
            },
            PaperPath {
                x0: eps,
                vx: 0.0,
                y0: 0.0,
                ay: 0.01,
                ..PaperPath::default()
            },
        ] {
            let traj = match IkTrajectory::new(&chain, p) {
                Ok(traj) => traj,
                Err(Error::Singular { .. }) | Err(Error::Unreachable { .. }) => continue,
                Err(e) => panic!("eps = {eps}: {e}"),
            };
            for t in [0.0, 0.3, 1.0] {
                if let Ok(r) = traj.eval(t) {
                    let all = r.q.iter().chain(&r.qd).chain(&r.qdd);
                    assert!(
                        all.clone().all(|x| x.is_finite()),
                        "eps = {eps}, t = {t}: {r:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_singular_value_bound_is_below_the_smallest_singular_value() {
    // sigma3 >= 2 |det J| / ||J||_F^2 (ik.rs), against nalgebra's SVD, on
    // random matrices, nearly singular ones (a column close to the sum of
    // the other two) and the elbow arm's Jacobians.
    let mut s = Sampler::new(21);
    let a = arm();
    for k in 0..3000 {
        let mut j = Matrix3::from_iterator(s.vec(9, -2.0, 2.0));
        if k % 3 == 1 {
            let eps = 10f64.powf(-s.uniform(0.0, 12.0));
            let c = j.column(0) + j.column(1) + eps * Vector3::from_iterator(s.vec(3, -1.0, 1.0));
            j.set_column(2, &c);
        } else if k % 3 == 2 {
            let q = [
                s.uniform(-3.0, 3.0),
                s.uniform(-3.0, 3.0),
                s.uniform(-3.0, 3.0),
            ];
            j = a.jacobian_and_bias(&q, &[0.0; 3]).0;
        }
        let svd = j.svd(false, false).singular_values;
        let exact = svd.min();
        let bound = smallest_singular_value_bound(&j);
        assert!(
            bound <= exact * (1.0 + 1e-12) + 1e-15,
            "k = {k}: bound {bound} > {exact}"
        );
        let mine = smallest_singular_value(&j);
        // From the eigenvalues of J J^T: exact to rounding relative to sigma1.
        assert!(
            (mine - exact).abs() <= 1e-7 * svd.max(),
            "k = {k}: {mine} vs {exact}"
        );
    }
    assert_eq!(smallest_singular_value_bound(&Matrix3::zeros()), 0.0);
    assert!(smallest_singular_value(&Matrix3::from_element(f64::NAN)).is_nan());
}

#[test]
fn a_point_a_hair_short_of_full_stretch_is_singular_not_a_huge_velocity() {
    let chain = SerialChain::default_arm();
    let a = arm();
    let reach = a.l2 + a.l3;
    // 0.1 mm short of stretch: J^-1 exists (the determinant is far from 0)
    // but its smallest singular value is below 1 % of the reach.
    let near = static_path(reach - 1e-4, 0.0, a.d1);
    match IkTrajectory::new(&chain, near) {
        Err(Error::Singular { t, what, det }) => {
            assert_eq!(t, 0.0);
            assert!(what.contains("smallest singular value"), "{what}");
            assert!(det.abs() > 1e-3, "det {det}");
        }
        other => panic!("expected Singular, got {other:?}"),
    }
    // 1 cm short: conditioned well enough, and evaluated.
    let traj = IkTrajectory::new(&chain, static_path(reach - 1e-2, 0.0, a.d1)).unwrap();
    let r = traj.eval(0.0).unwrap();
    let (j, _) = a.jacobian_and_bias(&[r.q[0], r.q[1], r.q[2]], &[0.0; 3]);
    assert!(smallest_singular_value(&j) >= MIN_SINGULAR_VALUE_PER_REACH * reach);
    // Just either side of the floor, on the stretched line: the refusal
    // happens where the smallest singular value crosses it.
    let mut last_ok = None;
    for k in 0..400 {
        let d = reach * 10f64.powf(-1.0 - 3.0 * k as f64 / 400.0);
        let p = static_path(reach - d, 0.0, a.d1);
        match IkTrajectory::new(&chain, p) {
            Ok(traj) => {
                let r = traj.eval(0.0).unwrap();
                let (j, _) = a.jacobian_and_bias(&[r.q[0], r.q[1], r.q[2]], &[0.0; 3]);
                let sv = smallest_singular_value(&j);
                assert!(sv >= MIN_SINGULAR_VALUE_PER_REACH * reach, "d = {d}: {sv}");
                assert!(
                    last_ok.is_none_or(|k0| k0 + 1 == k),
                    "refused, then accepted closer in"
                );
                last_ok = Some(k);
            }
            Err(Error::Singular { .. }) => {}
            Err(e) => panic!("d = {d}: {e}"),
        }
    }
    assert!(
        matches!(last_ok, Some(k) if k > 0 && k < 399),
        "{last_ok:?}"
    );
}

#[test]
fn the_paper_path_stays_far_from_the_singular_floor() {
    // What keeps every committed result: over its 20 s at 1 ms the paper's
    // path keeps the smallest singular value above 0.3 m/rad, 25 times the
    // floor of 0.012.
    let a = arm();
    let traj = IkTrajectory::new(&SerialChain::default_arm(), PaperPath::default()).unwrap();
    let floor = MIN_SINGULAR_VALUE_PER_REACH * (a.l2 + a.l3);
    let mut lowest = f64::INFINITY;
    for k in 0..=20_000 {
        let r = traj.eval(k as f64 * 1e-3).unwrap();
        let (j, _) = a.jacobian_and_bias(&[r.q[0], r.q[1], r.q[2]], &[0.0; 3]);
        lowest = lowest.min(smallest_singular_value(&j));
        // The cheap bound alone clears every point: no eigenvalues computed.
        assert!(smallest_singular_value_bound(&j) >= floor, "t = {} ms", k);
    }
    assert!(lowest > 0.3, "{lowest}");
    assert!(
        lowest > 25.0 * MIN_SINGULAR_VALUE_PER_REACH * (a.l2 + a.l3),
        "{lowest}"
    );
}

#[test]
fn elbow_arm_refuses_other_structures() {
    let four = asymmetric_chain();
    match ElbowArm::from_chain(&four) {
        Err(Error::Structure(msg)) => assert!(msg.contains("4 joints"), "{msg}"),
        other => panic!("a 4-joint chain is not an elbow arm: {other:?}"),
    }
    assert!(matches!(
        IkTrajectory::new(&four, PaperPath::default()),
        Err(Error::Structure(_))
    ));
    // Three joints, but twisted, or with the wrong axes / offsets.
    let base = SerialChain::default_arm();
    type Change = fn(&mut [prescribed::model::Link]);
    let variants: Vec<(&str, Change)> = vec![
        ("rpy", |l| l[1].rpy = [0.0, 0.0, 0.1]),
        ("joint 1", |l| l[0].axis = [1.0, 0.0, 0.0]),
        ("joint 3 axis", |l| l[2].axis = [0.0, 1.0, 0.0]),
        ("joint 2 must sit", |l| l[1].origin = [0.1, 0.0, 0.45]),
        ("joint 2 must sit", |l| l[2].origin = [0.6, 0.0, 0.1]),
    ];
    for (needle, change) in variants {
        let mut links = base.links().to_vec();
        change(&mut links);
        let chain = SerialChain::new(
            "x",
            links,
            base.gravity().into(),
            base.end_effector_offset().into(),
        )
        .unwrap();
        match ElbowArm::from_chain(&chain) {
            Err(Error::Structure(msg)) => assert!(msg.contains(needle), "{msg}"),
            other => panic!("{needle}: expected a structure error, got {other:?}"),
        }
    }
}

#[test]
fn sinusoidal_trajectory_derivatives_match_central_differences() {
    let traj = SinusoidalTrajectory::new(
        vec![0.1, -0.4, 0.7, 0.0],
        vec![0.5, 0.2, -0.3, 1.0],
        vec![1.0, 2.5, 0.3, 4.0],
        vec![0.0, 1.0, -2.0, 0.5],
    )
    .unwrap();
    assert_eq!(traj.dof(), 4);
    let mut rng = Sampler::new(23);
    for _ in 0..100 {
        let t = rng.uniform(0.0, 20.0);
        let r = traj.eval(t).unwrap();
        let h = 1e-5;
        let qd = diff_vec(|s| traj.eval(s).unwrap().q, t, h);
        let qdd = diff_vec(|s| traj.eval(s).unwrap().qd, t, h);
        for i in 0..4 {
            assert_close(r.qd[i], qd[i], 1e-8, &format!("t = {t}: qd[{i}]"));
            assert_close(r.qdd[i], qdd[i], 1e-8, &format!("t = {t}: qdd[{i}]"));
        }
        // q = offset + amplitude sin(omega t + phase).
        assert_close(r.q[1], -0.4 + 0.2 * (2.5 * t + 1.0).sin(), 1e-15, "q[1]");
    }
    // Lengths and values are checked, by name.
    for (args, name) in [
        (
            (vec![0.0], vec![1.0, 2.0], vec![1.0], vec![0.0]),
            "amplitude",
        ),
        ((vec![0.0], vec![1.0], vec![], vec![0.0]), "omega"),
        ((vec![0.0], vec![1.0], vec![1.0], vec![f64::NAN]), "phase"),
        (
            (vec![f64::INFINITY], vec![1.0], vec![1.0], vec![0.0]),
            "offset",
        ),
        ((vec![], vec![], vec![], vec![]), "offset"),
    ] {
        let err = SinusoidalTrajectory::new(args.0, args.1, args.2, args.3).unwrap_err();
        assert!(err.to_string().contains(name), "{err} should name {name}");
    }
}
