//! Rigid-body dynamics of a [`SerialChain`]: recursive Newton-Euler (RNEA)
//! for inverse dynamics and the composite-rigid-body algorithm (CRBA) for
//! the inertia matrix. Plant equation (paper eq. 1, nominal part):
//! `M(q) q'' + C(q, q') q' + g(q) = tau`.
//!
//! The hot path passes a preallocated [`Workspace`]; the convenience methods
//! allocate one per call.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::chain::SerialChain;
use super::rotation;
use super::shape;

/// Scratch space for the recursions, sized for one chain.
#[derive(Debug, Clone)]
pub struct Workspace {
    rot: Vec<Matrix3<f64>>,
    force: Vec<Vector3<f64>>,
    moment: Vec<Vector3<f64>>,
    /// CRBA: joint origins, axes and axis moments `z x o` in the world.
    origin: Vec<Vector3<f64>>,
    axis: Vec<Vector3<f64>>,
    axis_moment: Vec<Vector3<f64>>,
    /// CRBA: composite (link `i` and all after it) mass, first moment and
    /// inertia about the world origin, world coordinates.
    comp_mass: Vec<f64>,
    comp_moment: Vec<Vector3<f64>>,
    comp_inertia: Vec<Matrix3<f64>>,
}

impl Workspace {
    /// A workspace for chains of `n` joints.
    pub fn new(n: usize) -> Self {
        Workspace {
            rot: vec![Matrix3::identity(); n],
            force: vec![Vector3::zeros(); n],
            moment: vec![Vector3::zeros(); n],
            origin: vec![Vector3::zeros(); n],
            axis: vec![Vector3::zeros(); n],
            axis_moment: vec![Vector3::zeros(); n],
            comp_mass: vec![0.0; n],
            comp_moment: vec![Vector3::zeros(); n],
            comp_inertia: vec![Matrix3::zeros(); n],
        }
    }

    fn ensure(&mut self, n: usize) {
        if self.rot.len() < n {
            *self = Workspace::new(n);
        }
    }
}

/// The joint friction torque the nominal model knows (`Link::damping`,
/// `Link::frictionloss`): `d qd + f sign(qd)`, with `sign(0) = 0`.
#[inline]
fn joint_friction(damping: f64, frictionloss: f64, qd: f64) -> f64 {
    let sign = if qd > 0.0 {
        1.0
    } else if qd < 0.0 {
        -1.0
    } else {
        0.0
    };
    damping * qd + frictionloss * sign
}

impl SerialChain {
    /// Recursive Newton-Euler inverse dynamics:
    /// `tau = M(q) qdd + C(q, qd) qd + g(q) + D qd + F sign(qd)` when
    /// `with_gravity`, else without `g`; `D` and `F` are the joint damping
    /// and dry friction the nominal model knows (`Link::damping`,
    /// `Link::frictionloss`; zero unless the model says so).
    /// `qd` or `qdd` set to `None` means zero. Slices must have length `dof()`.
    ///
    /// On an x86-64 CPU with AVX2 the same code runs compiled for it
    /// (`src/model/vector.rs`): the same operations in the same order,
    /// so the same torques bit for bit.
    pub fn rnea_into(
        &self,
        ws: &mut Workspace,
        q: &[f64],
        qd: Option<&[f64]>,
        qdd: Option<&[f64]>,
        with_gravity: bool,
        tau: &mut [f64],
    ) {
        #[cfg(feature = "instep-floor")]
        if super::tap::replaced(self, q, qd, qdd, with_gravity, tau) {
            return;
        }
        // The body is a closure so that `fastest` compiles it twice.
        super::vector::fastest(
            #[inline(always)]
            || {
                let n = self.dof();
                assert!(
                    q.len() == n && tau.len() == n,
                    "rnea_into: slices of length dof()"
                );
                let qd = qd.map(|v| &v[..n]);
                let qdd = qdd.map(|v| &v[..n]);
                ws.ensure(n);
                let data = &self.data[..n];
                let rot = &mut ws.rot[..n];
                let force = &mut ws.force[..n];
                let moment = &mut ws.moment[..n];
                let mut omega_prev = Vector3::zeros();
                let mut alpha_prev = Vector3::zeros();
                let mut accel_prev = if with_gravity {
                    -self.gravity()
                } else {
                    Vector3::zeros()
                };
                // The rotations first: they depend on q alone, so their sines and
                // cosines need not wait for the recursion.
                link_rotations(data, q, rot);
                // Forward: velocities and accelerations of each link in its frame, and
                // the force and moment about its joint that its own motion needs.
                for i in 0..n {
                    let l = &data[i];
                    let r = &rot[i];
                    let sh = l.shape;
                    let qdi = qd.map_or(0.0, |v| v[i]);
                    let qddi = qdd.map_or(0.0, |v| v[i]);
                    // Parent quantities in this link's frame: R^T v without forming R^T.
                    let tr_mul = |v: &Vector3<f64>| match sh.turn {
                        Some(t) => t.tr_mul(r, v),
                        None => r.tr_mul(v),
                    };
                    let wp = tr_mul(&omega_prev);
                    let (spin, spin_accel, spin_cross) = match sh.turn {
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
                            + shape::cross_along(&alpha_prev, &l.origin, sh.origin)
                            + omega_prev.cross(&shape::cross_along(
                                &omega_prev,
                                &l.origin,
                                sh.origin,
                            ))),
                    );
                    let acom = accel
                        + shape::cross_along(&alpha, &l.com, sh.com)
                        + omega.cross(&shape::cross_along(&omega, &l.com, sh.com));
                    let f = acom * l.mass;
                    force[i] = f;
                    let inertia =
                        |v: &Vector3<f64>| shape::inertia_mul(&l.inertia, sh.diagonal_inertia, v);
                    moment[i] = inertia(&alpha)
                        + omega.cross(&inertia(&omega))
                        + shape::along_cross(&l.com, sh.com, &f);
                    omega_prev = omega;
                    alpha_prev = alpha;
                    accel_prev = accel;
                }
                // Backward: each link carries what its children need.
                let mut f_child = Vector3::zeros();
                let mut n_child = Vector3::zeros();
                for i in (0..n).rev() {
                    let l = &data[i];
                    let (f_c, n_c) = if i + 1 < n {
                        let (rc, child) = (&rot[i + 1], &data[i + 1]);
                        let mul = |v: &Vector3<f64>| match child.shape.turn {
                            Some(t) => t.mul(rc, v),
                            None => rc * v,
                        };
                        let fc = mul(&f_child);
                        (
                            fc,
                            mul(&n_child)
                                + shape::along_cross(&child.origin, child.shape.origin, &fc),
                        )
                    } else {
                        (Vector3::zeros(), Vector3::zeros())
                    };
                    let f = force[i] + f_c;
                    let m = moment[i] + n_c;
                    let axis_m = match l.shape.turn {
                        Some(t) => t.axis_dot(&m),
                        None => l.axis.dot(&m),
                    };
                    tau[i] = axis_m + qdd.map_or(0.0, |v| l.armature * v[i]);
                    if l.damping != 0.0 || l.frictionloss != 0.0 {
                        tau[i] +=
                            qd.map_or(0.0, |v| joint_friction(l.damping, l.frictionloss, v[i]));
                    }
                    f_child = f;
                    n_child = m;
                }
            },
        );
        #[cfg(feature = "instep-floor")]
        super::tap::recorded(tau);
    }

    /// Inverse dynamics `M(q) qdd + C(q, qd) qd + g(q)`.
    pub fn inverse_dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, Some(qd), Some(qdd), true, &mut tau);
        tau
    }

    /// The bias `C(q, qd) qd + g(q)` (RNEA with zero acceleration; plus the
    /// known joint friction `D qd + F sign(qd)`, when the model has any).
    pub fn bias(&self, q: &[f64], qd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, Some(qd), None, true, &mut tau);
        tau
    }

    /// Coriolis and centrifugal torques `C(q, qd) qd` alone (plus the known
    /// joint friction `D qd + F sign(qd)`, when the model has any).
    pub fn coriolis(&self, q: &[f64], qd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, Some(qd), None, false, &mut tau);
        tau
    }

    /// Gravity torques `g(q)`.
    pub fn gravity_torque(&self, q: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, None, None, true, &mut tau);
        tau
    }

    /// Joint-space inertia matrix `M(q)` by the composite-rigid-body
    /// algorithm (allocates; see [`Self::mass_matrix_into`]).
    pub fn mass_matrix(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let mut m = DMatrix::zeros(n, n);
        self.mass_matrix_into(&mut Workspace::new(n), q, m.as_mut_slice());
        m
    }

    /// Joint-space inertia matrix `M(q)` into `out` (`n * n`, symmetric, so
    /// row- and column-major alike) by the composite-rigid-body algorithm
    /// (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, sec. 6.2) in
    /// world (Plücker) coordinates, without allocating.
    ///
    /// Forward: joint `i`'s axis `z_i` through `o_i`, and its moment
    /// `w_i = z_i x o_i`, in the world. Backward: the composite body `i..n`
    /// has mass `m_i`, first moment `h_i` and inertia `I_i` about the world
    /// origin, sums over its links (`I = R I_o R^T + 2 (h'.o) E - h' o^T -
    /// o h'^T + m (|o|^2 E - o o^T)` for a link with inertia `I_o` and first
    /// moment `h' = R h` about its joint origin `o`). A unit acceleration of
    /// joint `i` turns the composite about the line `(z_i, o_i)`: its momentum
    /// rate is the force `f = z_i x (h_i - m_i o_i)` and the moment
    /// `n = I_i z_i - h_i x (z_i x o_i)` about the origin, so joint `j <= i`
    /// carries `M_ji = z_j . (n - o_j x f) = z_j . n - w_j . f`. The armature
    /// `A_i` adds to `M_ii`.
    pub fn mass_matrix_into(&self, ws: &mut Workspace, q: &[f64], out: &mut [f64]) {
        let n = self.dof();
        assert!(
            q.len() == n && out.len() == n * n,
            "mass_matrix_into: q of length dof() and out of length dof()^2"
        );
        ws.ensure(n);
        let data = &self.data[..n];
        let rot = &mut ws.rot[..n];
        let origin = &mut ws.origin[..n];
        let axis = &mut ws.axis[..n];
        let wm = &mut ws.axis_moment[..n];
        let cm = &mut ws.comp_mass[..n];
        let ch = &mut ws.comp_moment[..n];
        let ci = &mut ws.comp_inertia[..n];
        // World frames of the joints and of the links.
        let mut r_prev = Matrix3::identity();
        let mut o_prev = Vector3::zeros();
        for i in 0..n {
            let l = &data[i];
            let o = o_prev + r_prev * l.origin;
            let r_joint = if l.fixed_is_identity {
                r_prev
            } else {
                r_prev * l.fixed
            };
            let z = r_joint * l.axis;
            let r = l.turn(&r_joint, q[i]);
            origin[i] = o;
            axis[i] = z;
            wm[i] = z.cross(&o);
            rot[i] = r;
            r_prev = r;
            o_prev = o;
        }
        // Composites about the world origin, from the tip.
        let mut m_acc = 0.0;
        let mut h_acc = Vector3::zeros();
        let mut i_acc = Matrix3::zeros();
        for i in (0..n).rev() {
            let l = &data[i];
            let r = &rot[i];
            let o = &origin[i];
            let h = r * l.first_moment;
            let rir = sym_congruence(r, &l.inertia_origin);
            let ho = h.dot(o);
            let oo = o.dot(o);
            let ho_t = h * o.transpose();
            m_acc += l.mass;
            h_acc += h + o * l.mass;
            i_acc += rir + Matrix3::from_diagonal_element(2.0 * ho + l.mass * oo)
                - ho_t
                - ho_t.transpose()
                - o * o.transpose() * l.mass;
            cm[i] = m_acc;
            ch[i] = h_acc;
            ci[i] = i_acc;
        }
        for i in 0..n {
            let z = &axis[i];
            let o = &origin[i];
            let hm = ch[i] - o * cm[i];
            let f = z.cross(&hm);
            let mo = ci[i] * z - ch[i].cross(&z.cross(o));
            out[i * n + i] = z.dot(&mo) - wm[i].dot(&f) + data[i].armature;
            for j in 0..i {
                let v = axis[j].dot(&mo) - wm[j].dot(&f);
                out[i * n + j] = v;
                out[j * n + i] = v;
            }
        }
    }
}

impl super::chain::LinkData {
    /// `r * rot(axis, q)`, by two columns when the axis is a coordinate axis.
    #[inline]
    fn turn(&self, r: &Matrix3<f64>, q: f64) -> Matrix3<f64> {
        match self.basis_axis {
            Some(b) => rotation::mul_basis_turn(r, b, q),
            None => r * rotation::axis_angle(&self.axis, q),
        }
    }
}

/// `R A R^T` for a symmetric `A`, computing the upper triangle once.
#[inline]
fn sym_congruence(r: &Matrix3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let t = r * a;
    let e =
        |i: usize, j: usize| t[(i, 0)] * r[(j, 0)] + t[(i, 1)] * r[(j, 1)] + t[(i, 2)] * r[(j, 2)];
    let (xx, xy, xz, yy, yz, zz) = (e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2));
    Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz)
}

/// Rotation of each link frame in its parent's: `fixed * rot(axis, q)`.
#[inline]
fn link_rotations(data: &[super::chain::LinkData], q: &[f64], rot: &mut [Matrix3<f64>]) {
    for ((l, r), &qi) in data.iter().zip(rot.iter_mut()).zip(q) {
        *r = match (l.shape.turn, l.fixed_is_identity) {
            (Some(t), _) => t.rotation(qi),
            (None, true) => rotation::axis_angle(&l.axis, qi),
            (None, false) => l.turn(&l.fixed, qi),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::super::chain::Link;
    use super::super::shape::LinkShape;
    use super::*;
    use proptest::prelude::*;

    /// The same chain with every shortcut of [`shape`] turned off.
    fn general(chain: &SerialChain) -> SerialChain {
        let mut c = chain.clone();
        for l in &mut c.data {
            l.shape = LinkShape::GENERAL;
        }
        c
    }

    /// A vector that is zero, on one axis, or anywhere.
    fn vector(scale: f64) -> impl Strategy<Value = [f64; 3]> {
        let x = move || -scale..scale;
        prop_oneof![
            Just([0.0; 3]),
            (0..3usize, x()).prop_map(|(k, v)| {
                let mut a = [0.0; 3];
                a[k] = v;
                a
            }),
            [x(), x(), x()],
        ]
    }

    fn link() -> impl Strategy<Value = Link> {
        let axis = prop_oneof![
            (0..3usize, prop::bool::ANY).prop_map(|(k, neg)| {
                let mut a = [0.0; 3];
                a[k] = if neg { -1.0 } else { 1.0 };
                a
            }),
            [0.1..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
        ];
        let rpy = prop_oneof![Just([0.0; 3]), [-3.0..3.0f64, -1.5..1.5f64, -3.0..3.0f64]];
        let products = prop_oneof![
            Just([0.0; 3]),
            [-0.01..0.01f64, -0.01..0.01f64, -0.01..0.01f64]
        ];
        (
            vector(0.5),
            rpy,
            axis,
            0.5..20.0f64,
            vector(0.3),
            [0.3..0.5f64, 0.3..0.5f64, 0.3..0.5f64],
            products,
            prop_oneof![Just(0.0), 0.0..0.5f64],
        )
            .prop_map(|(origin, rpy, axis, mass, com, diag, p, armature)| Link {
                origin,
                rpy,
                axis,
                mass,
                com,
                inertia: [diag[0], diag[1], diag[2], p[0], p[1], p[2]],
                armature,
                ..Link::default()
            })
    }

    fn rnea(chain: &SerialChain, q: &[f64], qd: &[f64], qdd: &[f64], gravity: bool) -> Vec<f64> {
        let mut tau = vec![0.0; chain.dof()];
        let mut ws = Workspace::new(chain.dof());
        chain.rnea_into(&mut ws, q, Some(qd), Some(qdd), gravity, &mut tau);
        tau
    }

    fn same(a: &[f64], b: &[f64]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() || (*x == 0.0 && *y == 0.0))
    }

    fn joints(n: usize) -> impl Strategy<Value = Vec<f64>> {
        prop::collection::vec(prop_oneof![Just(0.0), -4.0..4.0f64], n)
    }

    proptest! {
        /// The shortcuts skip exact zeros only: RNEA gives the full
        /// products' torques bit for bit, on chains with and without zeros.
        #[test]
        fn rnea_with_the_shortcuts_is_the_full_rnea_bit_for_bit(
            (links, q, qd, qdd) in prop::collection::vec(link(), 1..8).prop_flat_map(|links| {
                let n = links.len();
                (Just(links), joints(n), joints(n), joints(n))
            }),
            gravity in prop::bool::ANY,
        ) {
            let chain = SerialChain::new("random", links, [0.0, 0.0, -9.81], [0.0; 3]).unwrap();
            let full = general(&chain);
            prop_assert!(same(&rnea(&chain, &q, &qd, &qdd, gravity), &rnea(&full, &q, &qd, &qdd, gravity)));
        }

        /// The AVX2 build of the RNEA runs the same operations in the same
        /// order: the same torques bit for bit (the sign of a zero too), with
        /// or without rates, accelerations and gravity. Needs a CPU with
        /// AVX2 (the project's machines have it); says so and passes
        /// without one.
        #[test]
        #[cfg(target_arch = "x86_64")]
        fn the_avx2_build_of_the_rnea_is_the_baseline_build_bit_for_bit(
            (links, q, qd, qdd) in prop::collection::vec(link(), 1..8).prop_flat_map(|links| {
                let n = links.len();
                (Just(links), joints(n), joints(n), joints(n))
            }),
            gravity in prop::bool::ANY,
            rates in prop::bool::ANY,
            accelerations in prop::bool::ANY,
        ) {
            if !crate::model::vector::has_avx2() {
                eprintln!("no AVX2 on this CPU: the AVX2 build is never run here");
                return Ok(());
            }
            let chain = SerialChain::new("random", links, [0.0, 0.0, -9.81], [0.0; 3]).unwrap();
            let n = chain.dof();
            let (qd, qdd) = (rates.then_some(&qd[..]), accelerations.then_some(&qdd[..]));
            let (mut base, mut avx2) = (vec![0.0; n], vec![0.0; n]);
            let mut ws = Workspace::new(n);
            crate::model::vector::use_avx2(false);
            chain.rnea_into(&mut ws, &q, qd, qdd, gravity, &mut base);
            crate::model::vector::use_avx2(true);
            chain.rnea_into(&mut ws, &q, qd, qdd, gravity, &mut avx2);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            prop_assert_eq!(bits(&base), bits(&avx2));
        }

        #[test]
        fn the_default_arm_with_the_shortcuts_is_the_full_rnea_bit_for_bit(
            q in joints(3), qd in joints(3), qdd in joints(3),
        ) {
            let chain = SerialChain::default_arm();
            let full = general(&chain);
            prop_assert!(same(&rnea(&chain, &q, &qd, &qdd, true), &rnea(&full, &q, &qd, &qdd, true)));
        }
    }

    #[test]
    fn the_default_arm_uses_every_shortcut() {
        let arm = SerialChain::default_arm();
        for l in &arm.data {
            assert!(l.shape.turn.is_some() && l.shape.diagonal_inertia);
            assert_ne!(l.shape.origin, super::super::shape::Along::General);
            assert_ne!(l.shape.com, super::super::shape::Along::General);
        }
    }
}
