//! `joint_state!` with a nested declaration: the nested state's fields stand
//! where it is declared, under their own names, units and rules, so the flat
//! layout is the one of the same fields declared flat; and
//! `pp_itsmc_robust`'s state (which nests `SurfaceStaJoint`) keeps the
//! layout of docs/pp_itsmc_robust.md, section 7.

use prescribed::control::registry;
use prescribed::control::state::{Check, JointState};

prescribed::joint_state! {
    /// The inner state.
    pub struct Inner {
        a: f64 = "rad";
        phi: f64 = "1", Positive;
        hist: [f64; 2] = "rad/s";
    }
}

prescribed::joint_state! {
    /// Inner nested first, then its own fields.
    pub struct Outer {
        inner: Inner;
        flag: f64 = "1", Flag;
        tail: [f64; 3] = "s";
    }
}

prescribed::joint_state! {
    /// The same fields declared flat.
    pub struct Flat {
        a: f64 = "rad";
        phi: f64 = "1", Positive;
        hist: [f64; 2] = "rad/s";
        flag: f64 = "1", Flag;
        tail: [f64; 3] = "s";
    }
}

fn outer(x: f64) -> Outer {
    Outer {
        inner: Inner {
            a: x,
            phi: x + 1.0,
            hist: [x + 2.0, x + 3.0],
        },
        flag: 1.0,
        tail: [x + 4.0, x + 5.0, x + 6.0],
    }
}

fn flat(x: f64) -> Flat {
    Flat {
        a: x,
        phi: x + 1.0,
        hist: [x + 2.0, x + 3.0],
        flag: 1.0,
        tail: [x + 4.0, x + 5.0, x + 6.0],
    }
}

#[test]
fn a_nested_state_has_the_layout_of_its_fields_declared_flat() {
    assert_eq!(Outer::FIELDS, Flat::FIELDS);
    assert_eq!(<Outer as JointState>::WIDTH, 8);
    assert_eq!(<Outer as JointState>::WIDTH, <Flat as JointState>::WIDTH);
    assert_eq!(Outer::FIELDS[1].check, Check::Positive);
    let n = 3;
    let (mut a, mut b) = (vec![0.0; 8 * n], vec![0.0; 8 * n]);
    for i in 0..n {
        outer(10.0 * i as f64).put(&mut a, n, i);
        flat(10.0 * i as f64).put(&mut b, n, i);
    }
    assert_eq!(a, b);
    for i in 0..n {
        let o = Outer::get(&a, n, i);
        assert_eq!(o, outer(10.0 * i as f64));
        for k in 0..8 {
            assert_eq!(o.slot(k).to_bits(), flat(10.0 * i as f64).slot(k).to_bits());
        }
    }
    assert_eq!(outer(1.0).poison(), 0.0);
    let mut bad = outer(1.0);
    bad.inner.hist[1] = f64::INFINITY;
    assert!(bad.poison().is_nan());
}

#[test]
fn a_nested_field_is_checked_and_named_by_its_own_declaration() {
    let n = 2;
    let mut blocks = vec![0.0; 8 * n];
    for i in 0..n {
        outer(1.0).put(&mut blocks, n, i);
    }
    prescribed::control::state::check_blocks(Outer::FIELDS, &blocks, n).unwrap();
    blocks[n + 1] = 0.0; // phi of joint 1
    let e = prescribed::control::state::check_blocks(Outer::FIELDS, &blocks, n).unwrap_err();
    assert!(e.to_string().contains("state phi[1]"), "{e}");
}

#[test]
fn the_robust_state_keeps_its_documented_layout() {
    // docs/pp_itsmc_robust.md, section 7: the order the sweep runner and
    // the in-step userdata read.
    let fields = [
        ("i_surface", "[s]"),
        ("i_reach", "[s]/s"),
        ("phi", "1"),
        ("f_surface", "[s]/s"),
        ("f_reach", "[s]/s^2"),
        ("phi_rate", "1/s"),
        ("offset", "[s]"),
        ("widen", "1"),
        ("saturated", "1"),
        ("widen_peak", "1"),
        ("t_saturated", "s"),
        ("t_widened", "s"),
        ("chi", "rad"),
        ("chid", "rad/s"),
        ("da", "rad/s^2"),
        ("return_bound", "s"),
        ("chi_a", "rad"),
        ("chid_a", "rad/s"),
        ("t_a", "s"),
        ("acc_mean", "rad/s^2"),
    ];
    let n = 2;
    let mut expected = vec![("has_prev".to_string(), "1"), ("t_prev".to_string(), "s")];
    let mut push = |name: String, unit: &'static str| {
        for i in 1..=n {
            expected.push((format!("{name}_{i}"), unit));
        }
    };
    for (name, unit) in fields {
        push(name.to_string(), unit);
    }
    for (name, unit, width) in [
        ("chi_hist", "rad", 3),
        ("chid_hist", "rad/s", 3),
        ("acc_hist", "rad/s^2", 4),
    ] {
        for j in 0..width {
            push(format!("{name}[{j}]"), unit);
        }
    }
    // The implicit law's disturbance estimate (I16), after the histories.
    for (name, unit) in [("s_seen", "[s]"), ("u_reach", "[s]/s"), ("w_est", "[s]/s")] {
        push(name.to_string(), unit);
    }
    let names = registry::state_names_of("pp_itsmc_robust", n).unwrap();
    assert_eq!(names, expected);
    assert_eq!(names.len(), 2 + 33 * n);
}

/// `poison` is NaN iff one value is not finite, whichever of its four
/// lanes the value falls in: each slot of an 8-wide state and of the
/// robust state (33 wide) in turn, with +inf, -inf and NaN.
#[test]
fn poison_finds_a_non_finite_value_in_every_slot() {
    use prescribed::control::pp_itsmc_robust::RobustJoint;
    fn each_slot<J: JointState>() {
        let w = <J as JointState>::WIDTH;
        assert_eq!(<J as JointState>::get(&vec![0.5; w], 1, 0).poison(), 0.0);
        for k in 0..w {
            for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                let mut flat = vec![0.5; w];
                flat[k] = bad;
                let j = <J as JointState>::get(&flat, 1, 0);
                assert!(
                    j.poison().is_nan(),
                    "slot {k} = {bad}: poison {}",
                    j.poison()
                );
            }
        }
    }
    each_slot::<Outer>();
    each_slot::<RobustJoint>();
    assert_eq!(<RobustJoint as JointState>::WIDTH, 33);
}
