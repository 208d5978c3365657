//! Analytic inverse kinematics of the anthropomorphic RRR ("elbow") arm and
//! the joint-space reference it makes of a Cartesian path.
//!
//! The arm: joint 1 about the base z axis, joints 2 and 3 parallel, about the
//! -y axis of the frame after joint 1 (positive q2 lifts), shoulder at height
//! `d1`, links of length `l2`, `l3`. With `r = l2 cos q2 + l3 cos(q2 + q3)`
//! and `h = l2 sin q2 + l3 sin(q2 + q3)`, the end effector is at
//! `(r cos q1, r sin q1, d1 + h)`. The elbow-up branch is `q3 < 0`.
//! Velocities and accelerations follow the Jacobian:
//! `q_d' = J^-1 x_d'`, `q_d'' = J^-1 (x_d'' - J' q_d')`. A point where the
//! smallest singular value of J is below [`MIN_SINGULAR_VALUE_PER_REACH`]
//! of the arm's reach `l2 + l3` is an [`Error::Singular`]: near the
//! stretched arm or the base axis `J^-1` exists but `q_d'` grows without
//! bound, so a finite determinant is not enough.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use super::path::PaperPath;
use super::JointTrajectory;
use crate::error::{Error, Result};
use crate::model::SerialChain;

/// Geometry of the elbow arm, read off a [`SerialChain`] of that structure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElbowArm {
    /// Shoulder height above the base, m.
    pub d1: f64,
    /// Upper-arm length, m.
    pub l2: f64,
    /// Forearm length (to the end effector), m.
    pub l3: f64,
}

/// Smallest singular value of the position Jacobian allowed on the path, as
/// a fraction of the arm's reach `l2 + l3` (m/rad per m): 0.012 m/rad on the
/// paper's arm, whose 20 s path keeps it above 0.3 m/rad.
pub const MIN_SINGULAR_VALUE_PER_REACH: f64 = 1e-2;

/// A lower bound on the smallest singular value of a 3x3 matrix:
/// `sigma3 >= 2 |det J| / ||J||_F^2`, since `sigma1 sigma2 sigma3 = |det J|`
/// and `sigma1 sigma2 <= (sigma1^2 + sigma2^2) / 2 <= ||J||_F^2 / 2`
/// (0 for the zero matrix, NaN for a non-finite one).
pub fn smallest_singular_value_bound(j: &Matrix3<f64>) -> f64 {
    let f2 = j.norm_squared();
    if f2 == 0.0 {
        return 0.0;
    }
    2.0 * j.determinant().abs() / f2
}

/// The smallest singular value of a 3x3 matrix (from the eigenvalues of
/// `J J^T`; NaN for a non-finite matrix).
pub fn smallest_singular_value(j: &Matrix3<f64>) -> f64 {
    if !j.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    SymmetricEigen::new(j * j.transpose())
        .eigenvalues
        .min()
        .max(0.0)
        .sqrt()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12
}

fn is_axis(v: &[f64; 3], e: [f64; 3]) -> bool {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    n > 0.0 && (0..3).all(|k| close(v[k] / n, e[k]))
}

impl ElbowArm {
    /// Extracts the geometry, or an [`Error::Structure`] saying which part of
    /// the chain is not that of the elbow arm.
    pub fn from_chain(chain: &SerialChain) -> Result<Self> {
        let links = chain.links();
        let fail = |m: &str| Err(Error::Structure(format!("not an elbow (RRR) arm: {m}")));
        if links.len() != 3 {
            return fail(&format!("has {} joints, needs 3", links.len()));
        }
        if links.iter().any(|l| l.rpy.iter().any(|&x| x != 0.0)) {
            return fail("fixed joint rotations (rpy) must be zero");
        }
        if !is_axis(&links[0].axis, [0.0, 0.0, 1.0]) || links[0].origin != [0.0, 0.0, 0.0] {
            return fail("joint 1 must turn about z at the origin");
        }
        for (k, l) in links.iter().enumerate().skip(1) {
            if !is_axis(&l.axis, [0.0, -1.0, 0.0]) {
                return fail(&format!("joint {} axis must be -y", k + 1));
            }
        }
        let o2 = links[1].origin;
        let o3 = links[2].origin;
        let ee = chain.end_effector_offset();
        if o2[0] != 0.0
            || o2[1] != 0.0
            || o3[1] != 0.0
            || o3[2] != 0.0
            || ee.y != 0.0
            || ee.z != 0.0
        {
            return fail(
                "joint 2 must sit on the z axis, joint 3 and the end effector on the link x axes",
            );
        }
        if o3[0] <= 0.0 || ee.x <= 0.0 {
            return fail("link lengths must be > 0");
        }
        Ok(ElbowArm {
            d1: o2[2],
            l2: o3[0],
            l3: ee.x,
        })
    }

    /// End-effector position (closed form; matches [`SerialChain::end_effector`]).
    pub fn forward(&self, q: &[f64; 3]) -> Vector3<f64> {
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let (s23, c23) = (q[1] + q[2]).sin_cos();
        let r = self.l2 * c2 + self.l3 * c23;
        let h = self.l2 * s2 + self.l3 * s23;
        Vector3::new(r * c1, r * s1, self.d1 + h)
    }

    /// Position Jacobian and `J' qd` (closed form).
    pub fn jacobian_and_bias(&self, q: &[f64; 3], qd: &[f64; 3]) -> (Matrix3<f64>, Vector3<f64>) {
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let (s23, c23) = (q[1] + q[2]).sin_cos();
        let (l2, l3) = (self.l2, self.l3);
        let r = l2 * c2 + l3 * c23;
        let h = l2 * s2 + l3 * s23;
        // d r / d q2, d r / d q3, d h / d q2, d h / d q3.
        let (r2, r3, h2, h3) = (-h, -l3 * s23, r, l3 * c23);
        let j = Matrix3::new(
            -r * s1,
            r2 * c1,
            r3 * c1,
            r * c1,
            r2 * s1,
            r3 * s1,
            0.0,
            h2,
            h3,
        );
        let w23 = qd[1] + qd[2];
        let rdot = r2 * qd[1] - l3 * s23 * qd[2];
        let rdd = -l2 * c2 * qd[1] * qd[1] - l3 * c23 * w23 * w23;
        let hdd = -l2 * s2 * qd[1] * qd[1] - l3 * s23 * w23 * w23;
        let w1 = qd[0];
        let bias = Vector3::new(
            rdd * c1 - 2.0 * rdot * s1 * w1 - r * c1 * w1 * w1,
            rdd * s1 + 2.0 * rdot * c1 * w1 - r * s1 * w1 * w1,
            hdd,
        );
        (j, bias)
    }

    /// Elbow-up (`q3 < 0`) inverse kinematics of point `p` at time `t`
    /// (`t` only names the point in errors).
    pub fn inverse(&self, t: f64, p: &Vector3<f64>) -> Result<[f64; 3]> {
        let unreachable = |reason: String| Error::Unreachable {
            t,
            x: p.x,
            y: p.y,
            z: p.z,
            reason,
        };
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return Err(unreachable("not finite".into()));
        }
        let r = p.x.hypot(p.y);
        let h = p.z - self.d1;
        let (l2, l3) = (self.l2, self.l3);
        let c3 = (r * r + h * h - l2 * l2 - l3 * l3) / (2.0 * l2 * l3);
        if !(-1.0..=1.0).contains(&c3) {
            return Err(unreachable(format!(
                "distance {:.6} m from the shoulder is outside [{:.6}, {:.6}]",
                r.hypot(h),
                (l2 - l3).abs(),
                l2 + l3
            )));
        }
        let q3 = -c3.acos();
        let q2 = h.atan2(r) - (l3 * q3.sin()).atan2(l2 + l3 * q3.cos());
        let q1 = p.y.atan2(p.x);
        Ok([q1, q2, q3])
    }
}

/// A Cartesian path turned into joint space by the elbow arm's IK.
#[derive(Debug, Clone, PartialEq)]
pub struct IkTrajectory {
    arm: ElbowArm,
    path: PaperPath,
}

impl IkTrajectory {
    /// The path of eq. 27 (or another [`PaperPath`]) on the elbow arm `chain`.
    /// A path whose start (t = 0) is out of reach or singular (the smallest
    /// singular value of J below [`MIN_SINGULAR_VALUE_PER_REACH`] of the
    /// reach) is refused
    /// here; later points are checked at each evaluation (the path of eq. 27
    /// drifts along x, so no finite check covers every t).
    pub fn new(chain: &SerialChain, path: PaperPath) -> Result<Self> {
        path.validate()?;
        let traj = IkTrajectory {
            arm: ElbowArm::from_chain(chain)?,
            path,
        };
        let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        traj.eval_into(0.0, &mut q, &mut qd, &mut qdd)?;
        Ok(traj)
    }

    /// The Cartesian path.
    pub fn path(&self) -> &PaperPath {
        &self.path
    }

    /// The arm's geometry.
    pub fn arm(&self) -> &ElbowArm {
        &self.arm
    }
}

impl JointTrajectory for IkTrajectory {
    fn dof(&self) -> usize {
        3
    }

    fn eval_into(&self, t: f64, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64]) -> Result<()> {
        let c = self.path.eval(t);
        let qq = self.arm.inverse(t, &c.p)?;
        let (j0, _) = self.arm.jacobian_and_bias(&qq, &[0.0; 3]);
        let det = j0.determinant();
        // The cheap bound clears every point not near a singularity; only
        // the others pay for the eigenvalues.
        let floor = MIN_SINGULAR_VALUE_PER_REACH * (self.arm.l2 + self.arm.l3);
        let bound = smallest_singular_value_bound(&j0);
        if bound.is_nan() || bound < floor {
            let smallest = smallest_singular_value(&j0);
            if smallest.is_nan() || smallest < floor {
                return Err(Error::Singular {
                    t,
                    what: format!(
                        "end-effector Jacobian on the path (smallest singular value \
                         {smallest:.3e} m/rad < {floor:.3e}, {MIN_SINGULAR_VALUE_PER_REACH} \
                         of the arm's reach)"
                    ),
                    det,
                });
            }
        }
        let jinv = j0.try_inverse().ok_or_else(|| Error::Singular {
            t,
            what: "end-effector Jacobian on the path".into(),
            det,
        })?;
        let v = jinv * c.v;
        let vq = [v.x, v.y, v.z];
        let (_, bias) = self.arm.jacobian_and_bias(&qq, &vq);
        let a = jinv * (c.a - bias);
        q[..3].copy_from_slice(&qq);
        qd[..3].copy_from_slice(&vq);
        qdd[..3].copy_from_slice(&[a.x, a.y, a.z]);
        Ok(())
    }

    fn cartesian_target(&self, t: f64) -> Option<Result<Vector3<f64>>> {
        Some(Ok(self.path.eval(t).p))
    }
}
