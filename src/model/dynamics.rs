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

/// Scratch space for the recursions, sized for one chain.
#[derive(Debug, Clone)]
pub struct Workspace {
    rot: Vec<Matrix3<f64>>,
    force: Vec<Vector3<f64>>,
    moment: Vec<Vector3<f64>>,
}

impl Workspace {
    /// A workspace for chains of `n` joints.
    pub fn new(n: usize) -> Self {
        Workspace {
            rot: vec![Matrix3::identity(); n],
            force: vec![Vector3::zeros(); n],
            moment: vec![Vector3::zeros(); n],
        }
    }

    fn ensure(&mut self, n: usize) {
        if self.rot.len() != n {
            *self = Workspace::new(n);
        }
    }
}

impl SerialChain {
    /// Recursive Newton-Euler inverse dynamics:
    /// `tau = M(q) qdd + C(q, qd) qd + g(q)` when `with_gravity`, else without `g`.
    /// `qd` or `qdd` set to `None` means zero. Slices must have length `dof()`.
    pub fn rnea_into(
        &self,
        ws: &mut Workspace,
        q: &[f64],
        qd: Option<&[f64]>,
        qdd: Option<&[f64]>,
        with_gravity: bool,
        tau: &mut [f64],
    ) {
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
        for ((l, r), &qi) in data.iter().zip(rot.iter_mut()).zip(q) {
            let turn = rotation::axis_angle(&l.axis, qi);
            *r = if l.fixed_is_identity {
                turn
            } else {
                l.fixed * turn
            };
        }
        // Forward: velocities and accelerations of each link in its frame, and
        // the force and moment about its joint that its own motion needs.
        for i in 0..n {
            let l = &data[i];
            let r = &rot[i];
            let qdi = qd.map_or(0.0, |v| v[i]);
            let qddi = qdd.map_or(0.0, |v| v[i]);
            // Parent quantities in this link's frame: R^T v without forming R^T.
            let wp = r.tr_mul(&omega_prev);
            let spin = l.axis * qdi;
            let omega = wp + spin;
            let alpha = r.tr_mul(&alpha_prev) + l.axis * qddi + wp.cross(&spin);
            let accel = r.tr_mul(
                &(accel_prev
                    + alpha_prev.cross(&l.origin)
                    + omega_prev.cross(&omega_prev.cross(&l.origin))),
            );
            let acom = accel + alpha.cross(&l.com) + omega.cross(&omega.cross(&l.com));
            let f = acom * l.mass;
            force[i] = f;
            moment[i] = l.inertia * alpha + omega.cross(&(l.inertia * omega)) + l.com.cross(&f);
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
                let rc = &rot[i + 1];
                let fc = rc * f_child;
                (fc, rc * n_child + data[i + 1].origin.cross(&fc))
            } else {
                (Vector3::zeros(), Vector3::zeros())
            };
            let f = force[i] + f_c;
            let m = moment[i] + n_c;
            tau[i] = l.axis.dot(&m);
            f_child = f;
            n_child = m;
        }
    }

    /// Inverse dynamics `M(q) qdd + C(q, qd) qd + g(q)`.
    pub fn inverse_dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, Some(qd), Some(qdd), true, &mut tau);
        tau
    }

    /// The bias `C(q, qd) qd + g(q)` (RNEA with zero acceleration).
    pub fn bias(&self, q: &[f64], qd: &[f64]) -> Vec<f64> {
        let mut tau = vec![0.0; self.dof()];
        let mut ws = Workspace::new(self.dof());
        self.rnea_into(&mut ws, q, Some(qd), None, true, &mut tau);
        tau
    }

    /// Coriolis and centrifugal torques `C(q, qd) qd` alone.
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

    /// Joint-space inertia matrix `M(q)` by the composite-rigid-body algorithm.
    ///
    /// For joints `i <= j`, a unit acceleration of joint `i` turns the
    /// composite body `j..n` about axis `z_i` through `o_i`; the torque it needs
    /// at joint `j` is `M_ji = z_j . (I_j z_i + (c_j - o_j) x (m_j z_i x (c_j - o_i)))`
    /// with `m_j`, `c_j`, `I_j` the composite's mass, centre of mass and
    /// inertia about that centre.
    pub fn mass_matrix(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let frames = self.world_frames(q);
        // Composite mass, first moment and inertia about the world origin, from the tip.
        let mut comp_mass = vec![0.0; n];
        let mut comp_com = vec![Vector3::zeros(); n];
        let mut comp_inertia = vec![Matrix3::zeros(); n];
        let mut m_acc = 0.0;
        let mut h_acc = Vector3::zeros();
        let mut i_acc = Matrix3::zeros();
        for k in (0..n).rev() {
            let l = &self.data[k];
            let r = frames.rot[k];
            let c = frames.origin[k] + r * l.com;
            let i_world = r * l.inertia * r.transpose();
            m_acc += l.mass;
            h_acc += c * l.mass;
            i_acc += i_world + (Matrix3::identity() * c.dot(&c) - c * c.transpose()) * l.mass;
            let cc = h_acc / m_acc;
            comp_mass[k] = m_acc;
            comp_com[k] = cc;
            comp_inertia[k] =
                i_acc - (Matrix3::identity() * cc.dot(&cc) - cc * cc.transpose()) * m_acc;
        }
        let mut m = DMatrix::zeros(n, n);
        for j in 0..n {
            let zj = frames.axis[j];
            let oj = frames.origin[j];
            for i in 0..=j {
                let zi = frames.axis[i];
                let oi = frames.origin[i];
                let cj = comp_com[j];
                let force = zi.cross(&(cj - oi)) * comp_mass[j];
                let moment = comp_inertia[j] * zi + (cj - oj).cross(&force);
                let v = zj.dot(&moment);
                m[(j, i)] = v;
                m[(i, j)] = v;
            }
        }
        m
    }
}
