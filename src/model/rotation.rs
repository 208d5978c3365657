//! Small rotation helpers on nalgebra fixed-size types.

use nalgebra::{Matrix3, Vector3};

/// Rotation by angle `theta` about the unit `axis` (Rodrigues' formula,
/// `I + s [a]x + (1 - c) [a]x^2 = c I + s [a]x + (1 - c) a a^T` for unit `a`).
#[inline]
pub fn axis_angle(axis: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    let k = 1.0 - c;
    let (x, y, z) = (axis.x, axis.y, axis.z);
    let (kxy, kxz, kyz) = (k * x * y, k * x * z, k * y * z);
    Matrix3::new(
        c + k * x * x,
        kxy - s * z,
        kxz + s * y,
        kxy + s * z,
        c + k * y * y,
        kyz - s * x,
        kxz - s * y,
        kyz + s * x,
        c + k * z * z,
    )
}

/// Rotation from roll-pitch-yaw angles (extrinsic x, then y, then z; URDF's convention).
pub fn rpy(r: f64, p: f64, y: f64) -> Matrix3<f64> {
    axis_angle(&Vector3::z(), y) * axis_angle(&Vector3::y(), p) * axis_angle(&Vector3::x(), r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn axis_angle_matches_nalgebra() {
        let axes = [
            Vector3::new(0.0, 0.0, 1.0),
            Vector3::new(0.0, -1.0, 0.0),
            Vector3::new(0.3, -0.5, 0.8).normalize(),
        ];
        for a in axes {
            for theta in [-2.5, -0.3, 0.0, 0.7, 3.0] {
                let r = axis_angle(&a, theta);
                let expected = Rotation3::from_axis_angle(&Unit::new_normalize(a), theta);
                assert!((r - expected.matrix()).abs().max() < 1e-15, "{a} {theta}");
            }
        }
    }

    #[test]
    fn rpy_is_extrinsic_x_then_y_then_z() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let expected = Rotation3::from_euler_angles(r, p, y);
        assert!((rpy(r, p, y) - expected.matrix()).abs().max() < 1e-15);
    }
}
