//! Forward kinematics of a [`SerialChain`]: link frames in the world, the
//! end-effector position, its position Jacobian `J(q)` and the
//! velocity-product acceleration `J'(q, qd) qd`.

use nalgebra::{DMatrix, Matrix3, Vector3};

use super::chain::SerialChain;
use super::rotation;

/// World poses of every link frame and joint axis.
#[derive(Debug, Clone)]
pub struct WorldFrames {
    /// Link-to-world rotation per link.
    pub rot: Vec<Matrix3<f64>>,
    /// Joint origin in the world per link.
    pub origin: Vec<Vector3<f64>>,
    /// Joint axis in the world per link (unit).
    pub axis: Vec<Vector3<f64>>,
    /// End-effector position in the world.
    pub end_effector: Vector3<f64>,
}

impl SerialChain {
    /// World frames of every link at configuration `q`.
    pub fn world_frames(&self, q: &[f64]) -> WorldFrames {
        let n = self.dof();
        let mut rot = Vec::with_capacity(n);
        let mut origin = Vec::with_capacity(n);
        let mut axis = Vec::with_capacity(n);
        let mut r_prev = Matrix3::identity();
        let mut o_prev = Vector3::zeros();
        for i in 0..n {
            let l = &self.data[i];
            let o = o_prev + r_prev * l.origin;
            let r_joint = r_prev * l.fixed;
            axis.push(r_joint * l.axis);
            let r = r_joint * rotation::axis_angle(&l.axis, q[i]);
            rot.push(r);
            origin.push(o);
            r_prev = r;
            o_prev = o;
        }
        let end_effector = o_prev + r_prev * self.end_effector_offset();
        WorldFrames {
            rot,
            origin,
            axis,
            end_effector,
        }
    }

    /// End-effector position in the world, metres.
    pub fn end_effector(&self, q: &[f64]) -> Vector3<f64> {
        self.world_frames(q).end_effector
    }

    /// Position Jacobian of the end effector, 3 x n: column i is `z_i x (p - o_i)`.
    pub fn jacobian(&self, q: &[f64]) -> DMatrix<f64> {
        let f = self.world_frames(q);
        let n = self.dof();
        let mut j = DMatrix::zeros(3, n);
        for i in 0..n {
            let col = f.axis[i].cross(&(f.end_effector - f.origin[i]));
            j.set_column(i, &col);
        }
        j
    }

    /// End-effector velocity `J(q) qd`.
    pub fn end_effector_velocity(&self, q: &[f64], qd: &[f64]) -> Vector3<f64> {
        let j = self.jacobian(q);
        let mut v = Vector3::zeros();
        for i in 0..self.dof() {
            v += j.column(i) * qd[i];
        }
        v
    }

    /// `J'(q, qd) qd`: the end effector's acceleration when `qdd = 0`,
    /// by a forward recursion of angular and linear accelerations.
    pub fn jdot_qdot(&self, q: &[f64], qd: &[f64]) -> Vector3<f64> {
        let f = self.world_frames(q);
        let n = self.dof();
        let mut omega = Vector3::zeros();
        let mut alpha = Vector3::zeros();
        let mut accel = Vector3::zeros();
        let mut o_prev = Vector3::zeros();
        for i in 0..n {
            let r = f.origin[i] - o_prev;
            accel += alpha.cross(&r) + omega.cross(&omega.cross(&r));
            let w_joint = f.axis[i] * qd[i];
            alpha += omega.cross(&w_joint);
            omega += w_joint;
            o_prev = f.origin[i];
        }
        let r = f.end_effector - o_prev;
        accel + alpha.cross(&r) + omega.cross(&omega.cross(&r))
    }
}
