//! Which entries of a link's constants are exactly zero, and products that
//! skip them.
//!
//! Robot files put most joint origins and centres of mass on one coordinate
//! axis, most axes on a coordinate axis and most inertia tensors in their
//! principal frame. The recursions of [`super::dynamics`] then multiply many
//! exact zeros. Each product here computes the same non-zero terms as
//! nalgebra's full product, in the same order, and leaves out the terms
//! whose factor is an exact zero: `x + (±0) = x` for every `x != 0`, so the
//! results are the full products' bit for bit. Only the sign of an exact
//! zero result may differ (`-0` for `+0`), which no later sum, product or
//! comparison can see. The tests in this file check every product bit for
//! bit against the full one.

use nalgebra::{Matrix3, Vector3};

use super::rotation::BasisAxis;

/// A constant vector with at most one non-zero entry (on coordinate axis
/// `index`), or any vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Along {
    Axis(usize),
    General,
}

impl Along {
    /// The shape of `v`: [`Along::Axis`] when at most one entry is non-zero.
    pub fn of(v: &Vector3<f64>) -> Self {
        let nonzero: Vec<usize> = (0..3).filter(|&k| v[k] != 0.0).collect();
        match nonzero.as_slice() {
            [] => Along::Axis(2),
            [k] => Along::Axis(*k),
            _ => Along::General,
        }
    }
}

/// `a x b` where `b` has the shape `along`. Each axis has its own arm with
/// constant indices, so that the entries stay in registers.
#[inline]
pub fn cross_along(a: &Vector3<f64>, b: &Vector3<f64>, along: Along) -> Vector3<f64> {
    match along {
        Along::Axis(0) => Vector3::new(0.0, a[2] * b[0], -(a[1] * b[0])),
        Along::Axis(1) => Vector3::new(-(a[2] * b[1]), 0.0, a[0] * b[1]),
        Along::Axis(_) => Vector3::new(a[1] * b[2], -(a[0] * b[2]), 0.0),
        Along::General => a.cross(b),
    }
}

/// `b x f` where `b` has the shape `along`.
#[inline]
pub fn along_cross(b: &Vector3<f64>, along: Along, f: &Vector3<f64>) -> Vector3<f64> {
    match along {
        Along::Axis(0) => Vector3::new(0.0, -(b[0] * f[2]), b[0] * f[1]),
        Along::Axis(1) => Vector3::new(b[1] * f[2], 0.0, -(b[1] * f[0])),
        Along::Axis(_) => Vector3::new(-(b[2] * f[1]), b[2] * f[0], 0.0),
        Along::General => b.cross(f),
    }
}

/// `I v` for an inertia tensor, diagonal or not.
#[inline]
pub fn inertia_mul(inertia: &Matrix3<f64>, diagonal: bool, v: &Vector3<f64>) -> Vector3<f64> {
    if diagonal {
        Vector3::new(
            inertia[(0, 0)] * v[0],
            inertia[(1, 1)] * v[1],
            inertia[(2, 2)] * v[2],
        )
    } else {
        inertia * v
    }
}

/// A joint's rotation `rot(axis, q)` when the joint frame is its parent's
/// (no fixed rotation) and `axis` is a coordinate axis: the rotation leaves
/// that axis alone, so row and column `k` are zero but for `R_kk`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turn(pub BasisAxis);

impl Turn {
    /// `rot(axis, q)`: the entries [`Self::tr_mul`] and [`Self::mul`] read,
    /// as Rodrigues' formula ([`super::rotation::axis_angle`]) gives them
    /// (`c + (1 - c)` on the axis, `c` beside it, `∓ s sign` off it); the
    /// others are zero.
    #[inline]
    pub fn rotation(self, q: f64) -> Matrix3<f64> {
        let (s, c) = q.sin_cos();
        let (kk, ss) = (c + (1.0 - c), s * self.0.sign);
        match self.0.index {
            0 => Matrix3::new(kk, 0.0, 0.0, 0.0, c, -ss, 0.0, ss, c),
            1 => Matrix3::new(c, 0.0, ss, 0.0, kk, 0.0, -ss, 0.0, c),
            _ => Matrix3::new(c, -ss, 0.0, ss, c, 0.0, 0.0, 0.0, kk),
        }
    }

    /// `E v` for the matrix with entries `e(i, j)`, zero in row and column
    /// `k` but for `E_kk`: [`Self::mul`] with `R`, [`Self::tr_mul`] with `R^T`.
    #[inline]
    fn product(self, e: impl Fn(usize, usize) -> f64, v: &Vector3<f64>) -> Vector3<f64> {
        match self.0.index {
            0 => Vector3::new(
                e(0, 0) * v[0],
                e(1, 1) * v[1] + e(1, 2) * v[2],
                e(2, 1) * v[1] + e(2, 2) * v[2],
            ),
            1 => Vector3::new(
                e(0, 0) * v[0] + e(0, 2) * v[2],
                e(1, 1) * v[1],
                e(2, 0) * v[0] + e(2, 2) * v[2],
            ),
            _ => Vector3::new(
                e(0, 0) * v[0] + e(0, 1) * v[1],
                e(1, 0) * v[0] + e(1, 1) * v[1],
                e(2, 2) * v[2],
            ),
        }
    }

    /// `R^T v`.
    #[inline]
    pub fn tr_mul(self, r: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
        self.product(|i, j| r[(j, i)], v)
    }

    /// `R v`.
    #[inline]
    pub fn mul(self, r: &Matrix3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
        self.product(|i, j| r[(i, j)], v)
    }

    /// `axis * x`: the joint's axis scaled.
    #[inline]
    pub fn axis_times(self, x: f64) -> Vector3<f64> {
        let y = self.0.sign * x;
        match self.0.index {
            0 => Vector3::new(y, 0.0, 0.0),
            1 => Vector3::new(0.0, y, 0.0),
            _ => Vector3::new(0.0, 0.0, y),
        }
    }

    /// `w x (axis * x)`, with `spin = axis * x` from [`Self::axis_times`].
    #[inline]
    pub fn cross_axis(self, w: &Vector3<f64>, spin: &Vector3<f64>) -> Vector3<f64> {
        cross_along(w, spin, Along::Axis(self.0.index))
    }

    /// `axis . m`.
    #[inline]
    pub fn axis_dot(self, m: &Vector3<f64>) -> f64 {
        self.0.sign * m[self.0.index]
    }
}

/// The zero pattern of one link's constants, found once when the chain is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkShape {
    /// `Some` when the link has no fixed rotation and turns about a coordinate axis.
    pub turn: Option<Turn>,
    pub origin: Along,
    pub com: Along,
    /// The inertia about the centre of mass has no products of inertia.
    pub diagonal_inertia: bool,
}

impl LinkShape {
    /// The shape that skips nothing: the full products everywhere (the
    /// tests' reference).
    #[cfg(test)]
    pub const GENERAL: LinkShape = LinkShape {
        turn: None,
        origin: Along::General,
        com: Along::General,
        diagonal_inertia: false,
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::rotation::axis_angle;
    use proptest::prelude::*;

    /// Equal bit for bit, but for the sign of an exact zero.
    fn same(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
        (0..3).all(|k| a[k].to_bits() == b[k].to_bits() || (a[k] == 0.0 && b[k] == 0.0))
    }

    fn entry() -> impl Strategy<Value = f64> {
        prop_oneof![Just(0.0), -1e3..1e3f64, -1e-3..1e-3f64]
    }

    fn vector() -> impl Strategy<Value = Vector3<f64>> {
        [entry(), entry(), entry()].prop_map(Vector3::from)
    }

    /// A vector with at most one non-zero entry, on axis `m`.
    fn axial() -> impl Strategy<Value = (Vector3<f64>, usize)> {
        (0..3usize, -2.0..2.0f64).prop_map(|(m, x)| {
            let mut v = Vector3::zeros();
            v[m] = x;
            (v, m)
        })
    }

    fn basis() -> impl Strategy<Value = BasisAxis> {
        (0..3usize, prop::bool::ANY).prop_map(|(index, neg)| BasisAxis {
            index,
            sign: if neg { -1.0 } else { 1.0 },
        })
    }

    proptest! {
        #[test]
        fn the_along_shape_is_found(v in vector()) {
            let nonzero = (0..3).filter(|&k| v[k] != 0.0).count();
            prop_assert_eq!(Along::of(&v) == Along::General, nonzero > 1);
        }

        #[test]
        fn cross_products_along_an_axis_are_the_full_ones(a in vector(), (b, m) in axial()) {
            prop_assert!(same(&cross_along(&a, &b, Along::Axis(m)), &a.cross(&b)));
            prop_assert!(same(&along_cross(&b, Along::Axis(m), &a), &b.cross(&a)));
            prop_assert_eq!(Along::of(&b) == Along::General, false);
        }

        #[test]
        fn a_diagonal_inertia_product_is_the_full_one(d in vector(), v in vector()) {
            let i = Matrix3::from_diagonal(&d);
            prop_assert!(same(&inertia_mul(&i, true, &v), &(i * v)));
        }

        #[test]
        fn turn_products_are_the_full_ones(b in basis(), q in -7.0..7.0f64, v in vector(), x in entry()) {
            let axis = {
                let mut a = Vector3::zeros();
                a[b.index] = b.sign;
                a
            };
            let r = axis_angle(&axis, q);
            let t = Turn(b);
            let mine = t.rotation(q);
            prop_assert!((0..9).all(|e| mine[e].to_bits() == r[e].to_bits() || (mine[e] == 0.0 && r[e] == 0.0)));
            prop_assert!(same(&t.tr_mul(&r, &v), &r.tr_mul(&v)));
            prop_assert!(same(&t.mul(&r, &v), &(r * v)));
            let spin = t.axis_times(x);
            prop_assert!(same(&spin, &(axis * x)));
            prop_assert!(same(&t.cross_axis(&v, &spin), &v.cross(&(axis * x))));
            let (d, full) = (t.axis_dot(&v), axis.dot(&v));
            prop_assert!(d.to_bits() == full.to_bits() || (d == 0.0 && full == 0.0));
        }
    }

    #[test]
    fn turns_at_the_angles_where_entries_vanish_are_the_full_ones() {
        let v = Vector3::new(0.3, -1.7, 2.9);
        for index in 0..3 {
            for sign in [1.0, -1.0] {
                let b = BasisAxis { index, sign };
                let mut axis = Vector3::zeros();
                axis[index] = sign;
                for q in [0.0, -0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI] {
                    let r = axis_angle(&axis, q);
                    assert!(same(&Turn(b).tr_mul(&r, &v), &r.tr_mul(&v)));
                    assert!(same(&Turn(b).mul(&r, &v), &(r * v)));
                }
            }
        }
    }
}
