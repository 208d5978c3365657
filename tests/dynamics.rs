//! The nominal model (RNEA, CRBA, kinematics) against independent facts:
//! the structure of the Lagrangian equations, energies computed from the
//! world frames, and central differences. Every check runs on the default arm
//! and on an asymmetric 4-joint chain (also after a TOML round trip).

// Per-joint loops index several arrays in step, as the equations do.
#![allow(clippy::needless_range_loop)]

use crate::common;
use common::{add, assert_close, asymmetric_chain, diff, diff_vec, Sampler};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use prescribed::model::{SerialChain, Workspace};
use prescribed::Error;

const STATES: usize = 120;

fn chains() -> Vec<(&'static str, SerialChain)> {
    let asym = asymmetric_chain();
    let round_tripped = SerialChain::from_toml_str(&asym.to_toml(), "<asym>").unwrap();
    vec![
        ("default arm", SerialChain::default_arm()),
        ("asymmetric chain", asym),
        ("asymmetric chain via TOML", round_tripped),
        // Real arms read from their MJCF (link quaternions, composite links).
        ("panda", bench_arm("panda")),
        ("ur5e", bench_arm("ur5e")),
    ]
}

/// A chain of `benches/data/` (generated from the MJCFs by `generate.py`).
fn bench_arm(name: &str) -> SerialChain {
    SerialChain::from_toml_file(format!(
        "{}/benches/data/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

fn states(n: usize, seed: u64) -> Vec<State> {
    let mut rng = Sampler::new(seed);
    (0..STATES)
        .map(|_| State {
            q: rng.vec(n, -std::f64::consts::PI, std::f64::consts::PI),
            qd: rng.vec(n, -2.0, 2.0),
            qdd: rng.vec(n, -5.0, 5.0),
        })
        .collect()
}

fn mat_vec(m: &DMatrix<f64>, v: &[f64]) -> Vec<f64> {
    (m * DVector::from_column_slice(v))
        .iter()
        .copied()
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Potential energy `V = -sum m_i gravity . c_i` from the world frames.
fn potential(chain: &SerialChain, q: &[f64]) -> f64 {
    let f = chain.world_frames(q);
    chain
        .links()
        .iter()
        .enumerate()
        .map(|(i, l)| {
            let c = f.origin[i] + f.rot[i] * Vector3::from(l.com);
            -l.mass * chain.gravity().dot(&c)
        })
        .sum()
}

/// Kinetic energy from the world frames alone (no CRBA, no RNEA): the COM
/// velocities and the angular velocities by central differences along qd.
fn kinetic_from_frames(chain: &SerialChain, q: &[f64], qd: &[f64]) -> f64 {
    let h = 1e-6;
    let fp = chain.world_frames(&add(q, qd, h));
    let fm = chain.world_frames(&add(q, qd, -h));
    let mut t = 0.0;
    for (i, l) in chain.links().iter().enumerate() {
        let com = Vector3::from(l.com);
        let cp = fp.origin[i] + fp.rot[i] * com;
        let cm = fm.origin[i] + fm.rot[i] * com;
        let v = (cp - cm) / (2.0 * h);
        // R(t+h) R(t-h)^T = I + 2h [w]x + O(h^2), in world coordinates.
        let w_skew =
            (fp.rot[i] * fm.rot[i].transpose() - fm.rot[i] * fp.rot[i].transpose()) / (4.0 * h);
        let w = Vector3::new(w_skew[(2, 1)], w_skew[(0, 2)], w_skew[(1, 0)]);
        let r = (fp.rot[i] + fm.rot[i]) * 0.5;
        let i_world: Matrix3<f64> = r * l.inertia_matrix() * r.transpose();
        t += 0.5 * l.mass * v.dot(&v) + 0.5 * w.dot(&(i_world * w));
    }
    t
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for (name, chain) in chains() {
        for (k, s) in states(chain.dof(), 1).iter().enumerate() {
            let m = chain.mass_matrix(&s.q);
            let n = chain.dof();
            for i in 0..n {
                for j in 0..n {
                    assert_eq!(m[(i, j)], m[(j, i)], "{name} state {k}: M not symmetric");
                }
            }
            let eig = m.clone().symmetric_eigen().eigenvalues;
            let min = eig.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(
                min > 0.0,
                "{name} state {k}: M not positive definite: {eig}"
            );
            assert!(
                m.cholesky().is_some(),
                "{name} state {k}: no Cholesky factor"
            );
        }
    }
}

#[test]
fn rnea_equals_mass_matrix_times_qdd_plus_coriolis_plus_gravity() {
    for (name, chain) in chains() {
        let n = chain.dof();
        let mut ws = Workspace::new(n);
        for (k, s) in states(n, 2).iter().enumerate() {
            let tau = chain.inverse_dynamics(&s.q, &s.qd, &s.qdd);
            let m = chain.mass_matrix(&s.q);
            let mq = mat_vec(&m, &s.qdd);
            let c = chain.coriolis(&s.q, &s.qd);
            let g = chain.gravity_torque(&s.q);
            let b = chain.bias(&s.q, &s.qd);
            let mut tau_ws = vec![0.0; n];
            chain.rnea_into(&mut ws, &s.q, Some(&s.qd), Some(&s.qdd), true, &mut tau_ws);
            for i in 0..n {
                let what = format!("{name} state {k} joint {i}");
                assert_close(tau[i], mq[i] + c[i] + g[i], 1e-11, &format!("{what}: RNEA"));
                assert_close(b[i], c[i] + g[i], 1e-11, &format!("{what}: bias"));
                assert_eq!(tau[i], tau_ws[i], "{what}: rnea_into differs");
            }
            // C qd is quadratic in qd, g does not depend on qd.
            let c2 = chain.coriolis(&s.q, &s.qd.iter().map(|x| 2.0 * x).collect::<Vec<_>>());
            for i in 0..n {
                assert_close(c2[i], 4.0 * c[i], 1e-11, &format!("{name}: C(q, 2qd) 2qd"));
            }
        }
    }
}

#[test]
fn gravity_torque_is_the_gradient_of_the_potential_energy() {
    for (name, chain) in chains() {
        let n = chain.dof();
        for (k, s) in states(n, 3).iter().enumerate() {
            let g = chain.gravity_torque(&s.q);
            for i in 0..n {
                let dv = diff(
                    |x| {
                        let mut q = s.q.clone();
                        q[i] = x;
                        potential(&chain, &q)
                    },
                    s.q[i],
                    1e-5,
                );
                assert_close(
                    g[i],
                    dv,
                    1e-7,
                    &format!("{name} state {k}: g[{i}] vs dV/dq"),
                );
            }
        }
    }
}

#[test]
fn mass_matrix_gives_the_kinetic_energy_of_the_links() {
    for (name, chain) in chains() {
        for (k, s) in states(chain.dof(), 4).iter().enumerate() {
            let m = chain.mass_matrix(&s.q);
            let t = 0.5 * dot(&s.qd, &mat_vec(&m, &s.qd));
            assert_close(
                t,
                kinetic_from_frames(&chain, &s.q, &s.qd),
                1e-7,
                &format!("{name} state {k}: 1/2 qd' M qd vs link energies"),
            );
        }
    }
}

/// `C qd = Mdot qd - d/dq (1/2 qd' M qd)` (Lagrange), hence `qd'(Mdot - 2C) qd = 0`.
#[test]
fn coriolis_satisfies_lagrange_and_the_skew_identity() {
    let h = 1e-5;
    for (name, chain) in chains() {
        let n = chain.dof();
        for (k, s) in states(n, 5).iter().enumerate() {
            let c = chain.coriolis(&s.q, &s.qd);
            // Mdot by a central difference along qd.
            let mp = chain.mass_matrix(&add(&s.q, &s.qd, h));
            let mm = chain.mass_matrix(&add(&s.q, &s.qd, -h));
            let mdot = (mp - mm) / (2.0 * h);
            let mdot_qd = mat_vec(&mdot, &s.qd);
            assert_close(
                dot(&s.qd, &mdot_qd),
                2.0 * dot(&s.qd, &c),
                1e-7,
                &format!("{name} state {k}: qd' Mdot qd vs 2 qd' C qd"),
            );
            for i in 0..n {
                let dt_dqi = diff(
                    |x| {
                        let mut q = s.q.clone();
                        q[i] = x;
                        0.5 * dot(&s.qd, &mat_vec(&chain.mass_matrix(&q), &s.qd))
                    },
                    s.q[i],
                    h,
                );
                assert_close(
                    c[i],
                    mdot_qd[i] - dt_dqi,
                    1e-7,
                    &format!("{name} state {k}: (C qd)[{i}] vs Lagrange"),
                );
            }
        }
    }
}

/// Along the free motion `qdd = M^-1 (tau - C qd - g)`, `d/dt (T + V) = qd' tau`.
#[test]
fn power_balance_along_the_motion() {
    // The light last link of the asymmetric chain gives |qdd| ~ 1e3, so the
    // O(h^2) error of the difference needs a small step.
    let h = 1e-6;
    for (name, chain) in chains() {
        let n = chain.dof();
        let mut rng = Sampler::new(6);
        for (k, s) in states(n, 6).iter().enumerate() {
            // A torque, and the acceleration it gives: qdd = M^-1 (tau - C qd - g),
            // solved by Cholesky (tau random, so qdd comes from CRBA, not RNEA).
            let tau = rng.vec(n, -5.0, 5.0);
            let b = chain.bias(&s.q, &s.qd);
            let rhs = DVector::from_iterator(n, (0..n).map(|i| tau[i] - b[i]));
            let qdd: Vec<f64> = chain
                .mass_matrix(&s.q)
                .cholesky()
                .unwrap()
                .solve(&rhs)
                .iter()
                .copied()
                .collect();
            let energy = |sign: f64| {
                let q = add(&add(&s.q, &s.qd, sign * h), &qdd, 0.5 * h * h);
                let qd = add(&s.qd, &qdd, sign * h);
                0.5 * dot(&qd, &mat_vec(&chain.mass_matrix(&q), &qd)) + potential(&chain, &q)
            };
            let de = (energy(1.0) - energy(-1.0)) / (2.0 * h);
            assert_close(
                de,
                dot(&s.qd, &tau),
                1e-6,
                &format!("{name} state {k}: power"),
            );
        }
    }
}

#[test]
fn jacobian_matches_central_differences_of_the_end_effector() {
    for (name, chain) in chains() {
        let n = chain.dof();
        for (k, s) in states(n, 7).iter().enumerate() {
            let j = chain.jacobian(&s.q);
            assert_eq!(j.shape(), (3, n));
            for i in 0..n {
                let col = diff_vec(
                    |x| {
                        let mut q = s.q.clone();
                        q[i] = x;
                        chain.end_effector(&q).iter().copied().collect()
                    },
                    s.q[i],
                    1e-6,
                );
                for r in 0..3 {
                    assert_close(
                        j[(r, i)],
                        col[r],
                        1e-8,
                        &format!("{name} state {k}: J[{r},{i}]"),
                    );
                }
            }
            let v = chain.end_effector_velocity(&s.q, &s.qd);
            let jv = mat_vec(&j, &s.qd);
            for r in 0..3 {
                assert_close(v[r], jv[r], 1e-13, &format!("{name}: J qd"));
            }
        }
    }
}

#[test]
fn jdot_qdot_matches_central_differences_of_the_jacobian_along_qd() {
    let h = 1e-6;
    for (name, chain) in chains() {
        for (k, s) in states(chain.dof(), 8).iter().enumerate() {
            let a = chain.jdot_qdot(&s.q, &s.qd);
            let fd = diff_vec(
                |x| mat_vec(&chain.jacobian(&add(&s.q, &s.qd, x)), &s.qd),
                0.0,
                h,
            );
            for r in 0..3 {
                assert_close(
                    a[r],
                    fd[r],
                    1e-7,
                    &format!("{name} state {k}: (J' qd)[{r}]"),
                );
            }
            // And it is the end effector's acceleration at qdd = 0: second
            // central difference of p(q + t qd).
            let p = |x: f64| chain.end_effector(&add(&s.q, &s.qd, x));
            let hh = 1e-4;
            let acc = (p(hh) - p(0.0) * 2.0 + p(-hh)) / (hh * hh);
            for r in 0..3 {
                assert_close(a[r], acc[r], 1e-5, &format!("{name} state {k}: p''[{r}]"));
            }
        }
    }
}

#[test]
fn default_arm_geometry() {
    let arm = SerialChain::default_arm();
    assert_eq!(arm.dof(), 3);
    let p = arm.end_effector(&[0.0; 3]);
    assert_close(p.x, 1.2, 1e-15, "x at q = 0");
    assert_close(p.y, 0.0, 1e-15, "y at q = 0");
    assert_close(p.z, 0.45, 1e-15, "z at q = 0");
    for q2 in [0.1, 0.5, 1.0] {
        let p = arm.end_effector(&[0.0, q2, 0.0]);
        assert!(
            p.z > 0.45,
            "positive q2 must lift the end effector: z = {}",
            p.z
        );
        assert_close(p.z, 0.45 + 1.2 * q2.sin(), 1e-14, "z(q2)");
    }
    // Positive q3 lifts the forearm too (both pitch axes are -y).
    assert!(arm.end_effector(&[0.0, 0.0, 0.3]).z > 0.45);
    // q1 turns about +z.
    let p = arm.end_effector(&[std::f64::consts::FRAC_PI_2, 0.0, 0.0]);
    assert_close(p.x, 0.0, 1e-15, "x at q1 = pi/2");
    assert_close(p.y, 1.2, 1e-15, "y at q1 = pi/2");
    // Gravity pulls the stretched arm down: positive torque is needed at joint 2.
    assert!(arm.gravity_torque(&[0.0; 3])[1] > 0.0);
}

#[test]
fn scaled_chain_scales_inertia_and_bias() {
    for (name, chain) in chains() {
        let big = chain.scaled(1.3).unwrap();
        for s in states(chain.dof(), 9).iter().take(30) {
            let (m, mb) = (chain.mass_matrix(&s.q), big.mass_matrix(&s.q));
            for (a, b) in m.iter().zip(mb.iter()) {
                assert_close(*b, 1.3 * a, 1e-14, &format!("{name}: scaled M"));
            }
            let (b0, b1) = (chain.bias(&s.q, &s.qd), big.bias(&s.q, &s.qd));
            for (a, b) in b0.iter().zip(&b1) {
                assert_close(*b, 1.3 * a, 1e-14, &format!("{name}: scaled bias"));
            }
            // Kinematics unchanged.
            assert_eq!(chain.end_effector(&s.q), big.end_effector(&s.q));
        }
    }
    for bad in [0.0, -1.0, f64::NAN] {
        let err = SerialChain::default_arm().scaled(bad).unwrap_err();
        assert!(err.to_string().contains("scale"), "{err}");
    }
}

#[test]
fn chains_round_trip_through_toml() {
    for (name, chain) in chains() {
        let text = chain.to_toml();
        let back = SerialChain::from_toml_str(&text, "<round trip>").unwrap();
        assert_eq!(back, chain, "{name} did not round-trip:\n{text}");
        assert_eq!(back.to_toml(), text);
    }
    // The file loader reads the same text.
    let dir = std::env::temp_dir().join(format!("prescribed-dyn-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("asym.toml");
    std::fs::write(&path, asymmetric_chain().to_toml()).unwrap();
    assert_eq!(
        SerialChain::from_toml_file(&path).unwrap(),
        asymmetric_chain()
    );
    std::fs::remove_dir_all(&dir).unwrap();
    let missing = SerialChain::from_toml_file(dir.join("nope.toml")).unwrap_err();
    assert!(matches!(missing, Error::Io { .. }), "{missing:?}");
}

const TWO_LINKS: &str = r#"
name = "two"
gravity = [0.0, 0.0, -9.81]
end_effector = [0.3, 0.0, 0.0]

[[links]]
name = "first"
origin = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
mass = 2.0
com = [0.0, 0.0, 0.1]
inertia = [0.02, 0.02, 0.01, 0.0, 0.0, 0.0]

[[links]]
name = "second"
origin = [0.0, 0.0, 0.2]
rpy = [0.0, 0.0, 0.0]
axis = [0.0, 1.0, 0.0]
mass = 1.0
com = [0.15, 0.0, 0.0]
inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]
"#;

#[test]
fn toml_template_is_valid() {
    let c = SerialChain::from_toml_str(TWO_LINKS, "<two>").unwrap();
    assert_eq!(c.dof(), 2);
    assert_eq!(c.name(), "two");
    // rpy and gravity default when absent.
    let no_gravity = TWO_LINKS.replace("gravity = [0.0, 0.0, -9.81]\n", "");
    let d = SerialChain::from_toml_str(&no_gravity, "<two>").unwrap();
    assert_eq!(d.gravity(), Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(d, c);
}

#[test]
fn toml_refuses_bad_chains_naming_the_field() {
    let second = |from: &str, to: &str| {
        // Replace inside the second link only.
        let at = TWO_LINKS.find("name = \"second\"").unwrap();
        let (head, tail) = TWO_LINKS.split_at(at);
        assert!(tail.contains(from), "template has no `{from}`");
        format!("{head}{}", tail.replacen(from, to, 1))
    };
    let top = |from: &str, to: &str| {
        assert!(TWO_LINKS.contains(from), "template has no `{from}`");
        TWO_LINKS.replacen(from, to, 1)
    };
    let cases: Vec<(String, &[&str])> = vec![
        // unknown keys
        (
            top("name = \"two\"", "name = \"two\"\ncolour = \"red\""),
            &["colour"],
        ),
        (
            second("mass = 1.0", "mass = 1.0\nstiffness = 3.0"),
            &["stiffness"],
        ),
        // missing fields
        (second("mass = 1.0\n", ""), &["mass"]),
        (second("com = [0.15, 0.0, 0.0]\n", ""), &["com"]),
        (
            top("end_effector = [0.3, 0.0, 0.0]\n", ""),
            &["end_effector"],
        ),
        // wrong types and shapes
        (second("mass = 1.0", "mass = \"heavy\""), &["mass", "line"]),
        (
            second("axis = [0.0, 1.0, 0.0]", "axis = \"y\""),
            &["axis", "line"],
        ),
        (
            second("origin = [0.0, 0.0, 0.2]", "origin = [0.0, 0.2]"),
            &["origin", "line"],
        ),
        (
            top("gravity = [0.0, 0.0, -9.81]", "gravity = -9.81"),
            &["gravity", "line"],
        ),
        // structural rules
        (
            second("axis = [0.0, 1.0, 0.0]", "axis = [0.0, 0.0, 0.0]"),
            &["links[1].axis", "non-zero"],
        ),
        (
            second("mass = 1.0", "mass = 0.0"),
            &["links[1].mass", "> 0"],
        ),
        (
            second("mass = 1.0", "mass = -1.0"),
            &["links[1].mass", "> 0"],
        ),
        (
            second(
                "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]",
                "inertia = [0.001, 0.01, -0.01, 0.0, 0.0, 0.0]",
            ),
            &["links[1].inertia", "positive definite"],
        ),
        (
            second(
                "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]",
                "inertia = [0.01, 0.01, 0.01, 0.02, 0.0, 0.0]",
            ),
            &["links[1].inertia", "positive definite"],
        ),
        (
            second(
                "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]",
                "inertia = [0.001, 0.001, 0.01, 0.0, 0.0, 0.0]",
            ),
            &["links[1].inertia", "triangle"],
        ),
        (
            // Positive definite, diagonal entries fine, but the principal moments break the triangle inequality.
            second(
                "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]",
                "inertia = [0.0055, 0.0055, 0.001, 0.0045, 0.0, 0.0]",
            ),
            &["links[1].inertia", "triangle"],
        ),
        // non-finite numbers
        (
            second("mass = 1.0", "mass = nan"),
            &["links[1].mass", "finite"],
        ),
        (
            second("mass = 1.0", "mass = inf"),
            &["links[1].mass", "finite"],
        ),
        (
            second("origin = [0.0, 0.0, 0.2]", "origin = [inf, 0.0, 0.2]"),
            &["links[1].origin", "finite"],
        ),
        (
            second("rpy = [0.0, 0.0, 0.0]", "rpy = [0.0, nan, 0.0]"),
            &["links[1].rpy", "finite"],
        ),
        (
            second("axis = [0.0, 1.0, 0.0]", "axis = [0.0, nan, 0.0]"),
            &["links[1].axis", "finite"],
        ),
        (
            second("com = [0.15, 0.0, 0.0]", "com = [0.15, 0.0, -inf]"),
            &["links[1].com", "finite"],
        ),
        (
            second(
                "inertia = [0.001, 0.01, 0.01, 0.0, 0.0, 0.0]",
                "inertia = [0.001, 0.01, 0.01, nan, 0.0, 0.0]",
            ),
            &["links[1].inertia", "finite"],
        ),
        (
            top("gravity = [0.0, 0.0, -9.81]", "gravity = [0.0, 0.0, -inf]"),
            &["gravity", "finite"],
        ),
        (
            top(
                "end_effector = [0.3, 0.0, 0.0]",
                "end_effector = [nan, 0.0, 0.0]",
            ),
            &["end_effector", "finite"],
        ),
    ];
    for (text, needles) in &cases {
        let err = match SerialChain::from_toml_str(text, "<bad.toml>") {
            Ok(_) => panic!("accepted a bad chain (expected {needles:?}):\n{text}"),
            Err(e) => e,
        };
        let msg = err.to_string();
        for needle in *needles {
            assert!(
                msg.contains(needle),
                "message should contain `{needle}`: {msg}"
            );
        }
        if matches!(err, Error::Toml { .. }) {
            assert!(msg.contains("<bad.toml>"), "the source is named: {msg}");
        }
    }
    // No links at all.
    let err = SerialChain::new("empty", vec![], [0.0, 0.0, -9.81], [0.0; 3]).unwrap_err();
    assert!(err.to_string().contains("links"), "{err}");
    let err = SerialChain::from_toml_str("end_effector = [0.0, 0.0, 0.0]\nlinks = []\n", "<e>")
        .unwrap_err();
    assert!(err.to_string().contains("links"), "{err}");
}

#[test]
fn default_arm_equals_the_arm_read_from_its_mjcf() {
    // benches/data/arm3dof.toml is Arm.from_mjcf(arm3dof.xml).to_toml()
    // (checked in tests/python/test_from_mjcf.py).
    let from_mjcf = bench_arm("arm3dof");
    let default = SerialChain::default_arm();
    assert_eq!(from_mjcf.gravity(), default.gravity());
    assert_eq!(
        from_mjcf.end_effector_offset(),
        default.end_effector_offset()
    );
    let mut ws = Workspace::new(3);
    for s in states(3, 21) {
        assert_eq!(from_mjcf.mass_matrix(&s.q), default.mass_matrix(&s.q));
        let (mut a, mut b) = (vec![0.0; 3], vec![0.0; 3]);
        from_mjcf.rnea_into(&mut ws, &s.q, Some(&s.qd), Some(&s.qdd), true, &mut a);
        default.rnea_into(&mut ws, &s.q, Some(&s.qd), Some(&s.qdd), true, &mut b);
        assert_eq!(a, b);
        assert_eq!(from_mjcf.end_effector(&s.q), default.end_effector(&s.q));
    }
}

#[test]
fn armature_adds_to_the_diagonal_and_to_rnea() {
    let bare = asymmetric_chain();
    let armature = [0.3, 0.0, 0.05, 0.12];
    let links = bare
        .links()
        .iter()
        .zip(armature)
        .map(|(l, a)| prescribed::model::Link {
            armature: a,
            ..l.clone()
        })
        .collect();
    let with = SerialChain::new(
        "with armature",
        links,
        bare.gravity().into(),
        bare.end_effector_offset().into(),
    )
    .unwrap();
    let n = bare.dof();
    for s in states(n, 22) {
        let d = with.mass_matrix(&s.q) - bare.mass_matrix(&s.q);
        let expected_m = DMatrix::from_diagonal(&DVector::from_row_slice(&armature));
        assert_close(
            (d - expected_m).abs().max(),
            0.0,
            1e-12,
            "M difference is diag(armature)",
        );
        let a = with.inverse_dynamics(&s.q, &s.qd, &s.qdd);
        let b = bare.inverse_dynamics(&s.q, &s.qd, &s.qdd);
        let t: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x - y).collect();
        let expected: Vec<f64> = (0..n).map(|i| armature[i] * s.qdd[i]).collect();
        for i in 0..n {
            assert_close(
                t[i],
                expected[i],
                1e-12,
                "RNEA difference is armature * qdd",
            );
        }
        // Bias (qdd = 0) does not see the armature.
        assert_eq!(with.bias(&s.q, &s.qd), bare.bias(&s.q, &s.qd));
    }
}

/// The joint friction a nominal model may know (`Link::damping`,
/// `Link::frictionloss`): RNEA and the bias gain `d qd + f sign(qd)` per
/// joint, `M(q)` and gravity are unchanged, and a joint at rest gets no dry
/// friction (sign(0) = 0).
#[test]
fn known_joint_friction_adds_to_rnea_and_the_bias_only() {
    let bare = asymmetric_chain();
    let damping = [0.5, 0.0, 2.0, 0.1];
    let frictionloss = [0.0, 0.3, 0.2, 1.5];
    let links = bare
        .links()
        .iter()
        .enumerate()
        .map(|(i, l)| prescribed::model::Link {
            damping: damping[i],
            frictionloss: frictionloss[i],
            ..l.clone()
        })
        .collect();
    let with = SerialChain::new(
        "with friction",
        links,
        bare.gravity().into(),
        bare.end_effector_offset().into(),
    )
    .unwrap();
    let n = bare.dof();
    for s in states(n, 31) {
        assert_eq!(with.mass_matrix(&s.q), bare.mass_matrix(&s.q));
        assert_eq!(with.gravity_torque(&s.q), bare.gravity_torque(&s.q));
        let a = with.inverse_dynamics(&s.q, &s.qd, &s.qdd);
        let b = bare.inverse_dynamics(&s.q, &s.qd, &s.qdd);
        let hb = with.bias(&s.q, &s.qd);
        let hb0 = bare.bias(&s.q, &s.qd);
        for i in 0..n {
            let f = damping[i] * s.qd[i] + frictionloss[i] * s.qd[i].signum();
            assert_close(
                a[i] - b[i],
                f,
                1e-12,
                "RNEA difference is d qd + f sign(qd)",
            );
            assert_close(
                hb[i] - hb0[i],
                f,
                1e-12,
                "bias difference is d qd + f sign(qd)",
            );
        }
        let rest = vec![0.0; n];
        assert_eq!(with.bias(&s.q, &rest), bare.bias(&s.q, &rest));
    }
    // The TOML form round-trips the new fields, and leaves them out when zero.
    let text = with.to_toml();
    assert!(text.contains("damping = 0.5") && text.contains("frictionloss = 1.5"));
    assert_eq!(SerialChain::from_toml_str(&text, "t").unwrap(), with);
    assert!(!bare.to_toml().contains("damping"));
}

#[test]
fn negative_or_non_finite_joint_friction_is_refused_by_name() {
    let bare = asymmetric_chain();
    for (field, v) in [
        ("damping", -1.0),
        ("frictionloss", -0.1),
        ("damping", f64::NAN),
        ("frictionloss", f64::INFINITY),
    ] {
        let mut links: Vec<_> = bare.links().to_vec();
        if field == "damping" {
            links[2].damping = v;
        } else {
            links[2].frictionloss = v;
        }
        let err = SerialChain::new("bad", links, bare.gravity().into(), [0.0; 3]).unwrap_err();
        assert!(
            err.to_string().contains(&format!("links[2].{field}")),
            "{field} = {v}: {err}"
        );
    }
}

#[test]
fn quat_and_rpy_give_the_same_chain() {
    let rpy = asymmetric_chain();
    let links = rpy
        .links()
        .iter()
        .map(|l| {
            let r = nalgebra::Rotation3::from_euler_angles(l.rpy[0], l.rpy[1], l.rpy[2]);
            let q = nalgebra::UnitQuaternion::from_rotation_matrix(&r);
            prescribed::model::Link {
                rpy: [0.0; 3],
                quat: Some([q.w, q.i, q.j, q.k]),
                ..l.clone()
            }
        })
        .collect();
    let quat = SerialChain::new(
        "quat",
        links,
        rpy.gravity().into(),
        rpy.end_effector_offset().into(),
    )
    .unwrap();
    for s in states(rpy.dof(), 23) {
        assert_close(
            (quat.mass_matrix(&s.q) - rpy.mass_matrix(&s.q)).abs().max(),
            0.0,
            1e-12,
            "M",
        );
        assert_close(
            (quat.end_effector(&s.q) - rpy.end_effector(&s.q)).norm(),
            0.0,
            1e-12,
            "end effector",
        );
    }
}

#[test]
fn mass_matrix_into_reuses_one_workspace_across_chains() {
    let mut ws = Workspace::new(1);
    for (name, chain) in chains() {
        let n = chain.dof();
        let mut out = vec![f64::NAN; n * n];
        for s in states(n, 24).iter().take(5) {
            chain.mass_matrix_into(&mut ws, &s.q, &mut out);
            let m = chain.mass_matrix(&s.q);
            assert_eq!(out.as_slice(), m.as_slice(), "{name}");
        }
    }
}
