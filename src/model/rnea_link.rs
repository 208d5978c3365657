//! The RNEA's per-link steps, compiled once for every link shape.
//!
//! [`super::dynamics`]'s recursive Newton-Euler algorithm (Featherstone,
//! *Rigid Body Dynamics Algorithms*, 2008, sec. 5.3; Craig's outward and
//! inward iterations) runs the same two steps on every link: outward, the
//! link's velocities and accelerations and the force and moment its own
//! motion needs; inward, what its child carries back into its frame. Which
//! products of [`super::shape`] a step can take depends on the link's zero
//! pattern ([`LinkShape`]). Deciding that at every product, for every link
//! and every call, costs a branch each; here each step is a function
//! generic over the shape (const parameters: the turn's axis, the axes of
//! the joint origin and the centre of mass, a diagonal inertia), so that
//! the compiler removes every decision, and the chain keeps one pointer per
//! link to the step its shape needs ([`Kernel::of`]).
//!
//! The arithmetic is [`super::shape`]'s, term for term and in the same
//! order: the torques are the ones of the general step (every parameter
//! `GENERAL`, the full nalgebra products) bit for bit, but for the sign of
//! an exact zero. The tests in [`super::dynamics`] check this on random
//! chains.

use nalgebra::{Matrix3, Vector3};

use super::chain::LinkData;
use super::rotation::BasisAxis;
use super::shape::{self, Along, LinkShape, Turn};

/// A const parameter's value for "no shortcut": a turn that is not about a
/// coordinate axis (or has a fixed rotation), a vector with more than one
/// non-zero entry.
const GENERAL: usize = 3;

/// The motion of a link in its own frame, carried outward to its child:
/// angular velocity, angular acceleration and the linear acceleration of
/// its joint origin (gravity included as an upward acceleration).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Motion {
    pub omega: Vector3<f64>,
    pub alpha: Vector3<f64>,
    pub accel: Vector3<f64>,
}

/// A force and a moment about a joint, in one frame.
pub(crate) type Wrench = (Vector3<f64>, Vector3<f64>);

/// The outward step of one link: from its parent's [`Motion`] (updated in
/// place to the link's) to the force and moment about its joint that its
/// own motion needs (written to the last argument), given its rotation in
/// the parent and its joint rate and acceleration.
pub(crate) type Forward = fn(&LinkData, &Matrix3<f64>, f64, f64, &mut Motion, &mut Wrench);

/// The inward step through one link: its force and moment `(f, n)` about
/// its joint, in its frame, as the parent sees them, in the parent's frame
/// (about the parent's joint): `(R f, R n + o x R f)`.
pub(crate) type Transmit = fn(&LinkData, &Matrix3<f64>, &Wrench) -> Wrench;

/// The two steps a link's shape needs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kernel {
    pub forward: Forward,
    pub transmit: Transmit,
    /// The shape the steps were chosen for: equal shapes have equal steps.
    shape: LinkShape,
}

impl PartialEq for Kernel {
    fn eq(&self, other: &Self) -> bool {
        self.shape == other.shape
    }
}

impl Kernel {
    /// The steps for `shape`.
    pub fn of(shape: LinkShape) -> Self {
        let t = shape.turn.map_or(GENERAL, |t| t.0.index);
        let o = index(shape.origin);
        let c = index(shape.com);
        let d = usize::from(shape.diagonal_inertia);
        Kernel {
            forward: FORWARD[t][o][c][d],
            transmit: TRANSMIT[t][o],
            shape,
        }
    }
}

fn index(along: Along) -> usize {
    match along {
        Along::Axis(k) => k,
        Along::General => GENERAL,
    }
}

/// The turn of a link whose shape has turn axis `T` (`None` for
/// [`GENERAL`]); its sign is the axis' entry, which is `±1` exactly.
#[inline(always)]
fn turn<const T: usize>(l: &LinkData) -> Option<Turn> {
    (T < GENERAL).then(|| {
        Turn(BasisAxis {
            index: T,
            sign: l.axis[T],
        })
    })
}

#[inline(always)]
fn along<const A: usize>() -> Along {
    if A < GENERAL {
        Along::Axis(A)
    } else {
        Along::General
    }
}

/// The outward step (the loop body of the RNEA's forward pass).
#[inline(always)]
fn forward<const T: usize, const O: usize, const C: usize, const D: bool>(
    l: &LinkData,
    r: &Matrix3<f64>,
    qdi: f64,
    qddi: f64,
    motion: &mut Motion,
    wrench: &mut Wrench,
) {
    let Motion {
        omega: omega_prev,
        alpha: alpha_prev,
        accel: accel_prev,
    } = *motion;
    let turn = turn::<T>(l);
    let (origin, com) = (along::<O>(), along::<C>());
    // Parent quantities in this link's frame: R^T v without forming R^T.
    let tr_mul = |v: &Vector3<f64>| match turn {
        Some(t) => t.tr_mul(r, v),
        None => r.tr_mul(v),
    };
    let wp = tr_mul(&omega_prev);
    let (spin, spin_accel, spin_cross) = match turn {
        Some(t) => {
            let spin = t.axis_times(qdi);
            (spin, t.axis_times(qddi), t.cross_axis(&wp, &spin))
        }
        None => {
            let spin = l.axis * qdi;
            (spin, l.axis * qddi, wp.cross(&spin))
        }
    };
    let omega = wp + spin;
    let alpha = tr_mul(&alpha_prev) + spin_accel + spin_cross;
    let accel = tr_mul(
        &(accel_prev
            + shape::cross_along(&alpha_prev, &l.origin, origin)
            + omega_prev.cross(&shape::cross_along(&omega_prev, &l.origin, origin))),
    );
    let acom = accel
        + shape::cross_along(&alpha, &l.com, com)
        + omega.cross(&shape::cross_along(&omega, &l.com, com));
    let f = acom * l.mass;
    let inertia = |v: &Vector3<f64>| shape::inertia_mul(&l.inertia, D, v);
    let moment =
        inertia(&alpha) + omega.cross(&inertia(&omega)) + shape::along_cross(&l.com, com, &f);
    *motion = Motion {
        omega,
        alpha,
        accel,
    };
    *wrench = (f, moment);
}

/// The inward step (what the RNEA's backward pass takes from a child).
#[inline(always)]
fn transmit<const T: usize, const O: usize>(
    l: &LinkData,
    r: &Matrix3<f64>,
    (f, n): &Wrench,
) -> Wrench {
    let turn = turn::<T>(l);
    let mul = |v: &Vector3<f64>| match turn {
        Some(t) => t.mul(r, v),
        None => r * v,
    };
    let fc = mul(f);
    (
        fc,
        mul(n) + shape::along_cross(&l.origin, along::<O>(), &fc),
    )
}

/// `[f(0), f(1), f(2), f(GENERAL)]`, each `f(k)` a macro call with `k`
/// appended to the literal arguments.
macro_rules! by_index {
    ($m:ident $(, $x:literal)*) => {
        [$m!($($x,)* 0), $m!($($x,)* 1), $m!($($x,)* 2), $m!($($x,)* 3)]
    };
}

macro_rules! forward_fn {
    ($t:literal, $o:literal, $c:literal) => {
        [
            forward::<$t, $o, $c, false> as Forward,
            forward::<$t, $o, $c, true> as Forward,
        ]
    };
}
macro_rules! forward_by_com {
    ($t:literal, $o:literal) => {
        by_index!(forward_fn, $t, $o)
    };
}
macro_rules! forward_by_origin {
    ($t:literal) => {
        by_index!(forward_by_com, $t)
    };
}
macro_rules! transmit_fn {
    ($t:literal, $o:literal) => {
        transmit::<$t, $o> as Transmit
    };
}
macro_rules! transmit_by_origin {
    ($t:literal) => {
        by_index!(transmit_fn, $t)
    };
}

/// Every outward step, by turn axis, origin axis, centre-of-mass axis and
/// diagonal inertia (axes `0..3`, then [`GENERAL`]).
static FORWARD: [[[[Forward; 2]; 4]; 4]; 4] = by_index!(forward_by_origin);

/// Every inward step, by turn axis and origin axis.
static TRANSMIT: [[Transmit; 4]; 4] = by_index!(transmit_by_origin);

#[cfg(test)]
mod tests {
    use super::super::chain::{Link, SerialChain};
    use super::super::dynamics::link_rotation;
    use super::*;

    fn alongs() -> [Along; 4] {
        [
            Along::Axis(0),
            Along::Axis(1),
            Along::Axis(2),
            Along::General,
        ]
    }

    /// Every shape a link can have (the sign of a turn's axis is not part
    /// of it: both occur).
    fn shapes() -> Vec<LinkShape> {
        let turns = [(0, 1.0), (1, -1.0), (2, 1.0)]
            .map(|(index, sign)| Some(Turn(BasisAxis { index, sign })))
            .into_iter()
            .chain([None]);
        let mut out = Vec::new();
        for turn in turns {
            for origin in alongs() {
                for com in alongs() {
                    for diagonal_inertia in [false, true] {
                        out.push(LinkShape {
                            turn,
                            origin,
                            com,
                            diagonal_inertia,
                        });
                    }
                }
            }
        }
        out
    }

    /// A vector of the shape `along` (dense when general).
    fn vector(along: Along, x: [f64; 3]) -> [f64; 3] {
        match along {
            Along::Axis(k) => {
                let mut v = [0.0; 3];
                v[k] = x[k];
                v
            }
            Along::General => x,
        }
    }

    /// A link with exactly the zero pattern of `shape`, or (`dense`) with
    /// no zeros at all, whatever `shape` says.
    fn link_of(shape: LinkShape, dense: bool) -> LinkData {
        let (origin, com) = if dense {
            ([0.31, -0.27, 0.43], [-0.12, 0.21, 0.17])
        } else {
            (
                vector(shape.origin, [0.31, -0.27, 0.43]),
                vector(shape.com, [-0.12, 0.21, 0.17]),
            )
        };
        let (axis, rpy) = match shape.turn {
            Some(Turn(b)) if !dense => {
                let mut a = [0.0; 3];
                a[b.index] = b.sign;
                (a, [0.0; 3])
            }
            _ => ([0.36, -0.48, 0.8], [0.2, -0.1, 0.3]),
        };
        let inertia = if shape.diagonal_inertia && !dense {
            [0.4, 0.5, 0.6, 0.0, 0.0, 0.0]
        } else {
            [0.4, 0.5, 0.6, 0.03, -0.02, 0.01]
        };
        let link = Link {
            name: "l".into(),
            origin,
            rpy,
            axis,
            mass: 2.5,
            com,
            inertia,
            ..Link::default()
        };
        let chain = SerialChain::new("one", vec![link], [0.0, 0.0, -9.81], [0.0; 3]).unwrap();
        let data = chain.data[0].clone();
        assert!(
            dense || data.shape == shape,
            "{shape:?} built as {:?}",
            data.shape
        );
        data
    }

    fn motion() -> Motion {
        Motion {
            omega: Vector3::new(0.7, -1.3, 0.4),
            alpha: Vector3::new(-2.1, 0.6, 1.9),
            accel: Vector3::new(0.3, -0.8, 9.81),
        }
    }

    fn run(k: Kernel, l: &LinkData) -> [f64; 15] {
        let r = link_rotation(l, 0.83);
        let mut m = motion();
        let mut wrench = (Vector3::zeros(), Vector3::zeros());
        (k.forward)(l, &r, -1.1, 2.7, &mut m, &mut wrench);
        let (f, n) = wrench;
        let mut out = [0.0; 15];
        for (k, v) in [m.omega, m.alpha, m.accel, f, n].iter().enumerate() {
            out[3 * k..3 * k + 3].copy_from_slice(v.as_slice());
        }
        out
    }

    fn transmitted(k: Kernel, l: &LinkData) -> [f64; 6] {
        let r = link_rotation(l, 0.83);
        let wrench = (Vector3::new(1.5, -0.4, 2.2), Vector3::new(-0.9, 0.3, 0.8));
        let (fc, nc) = (k.transmit)(l, &r, &wrench);
        [fc[0], fc[1], fc[2], nc[0], nc[1], nc[2]]
    }

    fn same(a: &[f64], b: &[f64]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() || (*x == 0.0 && *y == 0.0))
    }

    /// Whether the outward and the inward steps of `shape` agree with the
    /// general ones (bit for bit, but for the sign of an exact zero) on a
    /// link of that shape, or (`dense`) on one with no zeros.
    fn agrees(shape: LinkShape, dense: bool) -> (bool, bool) {
        let (l, k, general) = (
            link_of(shape, dense),
            Kernel::of(shape),
            Kernel::of(LinkShape::GENERAL),
        );
        (
            same(&run(k, &l), &run(general, &l)),
            same(&transmitted(k, &l), &transmitted(general, &l)),
        )
    }

    /// On a link of its own shape, each shape's steps are the general
    /// steps bit for bit (but for the sign of an exact zero).
    #[test]
    fn each_shape_steps_are_the_general_steps_on_its_links() {
        for shape in shapes() {
            assert_eq!(agrees(shape, false), (true, true), "{shape:?}");
        }
    }

    /// Each shape's steps do skip what its shape says is zero: on a link
    /// with no zeros they differ from the general steps, unless the shape
    /// skips nothing. A table entry given to the wrong shape (the tables
    /// are written by macros) fails this test or the one above.
    #[test]
    fn each_shape_steps_skip_what_the_shape_says_is_zero() {
        for shape in shapes() {
            let forward_skips = shape != LinkShape::GENERAL;
            let transmit_skips = shape.turn.is_some() || shape.origin != Along::General;
            assert_eq!(
                agrees(shape, true),
                (!forward_skips, !transmit_skips),
                "{shape:?}"
            );
        }
    }
}
