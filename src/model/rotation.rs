//! Small rotation helpers on nalgebra fixed-size types.

use nalgebra::{Matrix3, Vector3};

/// Skew-symmetric matrix `[a]x` such that `[a]x b = a x b`.
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rotation by angle `theta` about the unit `axis` (Rodrigues' formula).
pub fn axis_angle(axis: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    let k = skew(axis);
    Matrix3::identity() + k * s + k * k * (1.0 - c)
}

/// Rotation from roll-pitch-yaw angles (extrinsic x, then y, then z; URDF's convention).
pub fn rpy(r: f64, p: f64, y: f64) -> Matrix3<f64> {
    axis_angle(&Vector3::z(), y) * axis_angle(&Vector3::y(), p) * axis_angle(&Vector3::x(), r)
}
