//! psi(t) (eq. 13) and the error transformation (eq. 15-18) against finite differences.

use crate::common;
use common::{assert_close, diff, Sampler};
use prescribed::performance::{ErrorTransform, PerformanceFunction, PsiValue};
use prescribed::Error;

fn psi() -> PerformanceFunction {
    PerformanceFunction::new(0.34, 0.005, 10.0).unwrap()
}

#[test]
fn psi_matches_eq13_and_its_derivatives_match_finite_differences() {
    let p = psi();
    assert_close(p.eval(0.0).psi, 0.34, 1e-15, "psi(0)");
    assert_close(p.eval(50.0).psi, 0.005, 1e-15, "psi(inf)");
    for &t in &[0.0, 0.01, 0.1, 0.37, 1.0, 3.0] {
        let h = 1e-5;
        assert_close(p.eval(t).dpsi, diff(|x| p.eval(x).psi, t, h), 1e-8, "psi'");
        assert_close(
            p.eval(t).ddpsi,
            diff(|x| p.eval(x).dpsi, t, h),
            1e-7,
            "psi''",
        );
    }
}

#[test]
fn psi_refuses_invalid_parameters_by_name() {
    for (args, name) in [
        ((0.005, 0.005, 10.0), "psi0"),
        ((0.004, 0.005, 10.0), "psi0"),
        ((0.3, 0.0, 10.0), "psi_inf"),
        ((0.3, -0.1, 10.0), "psi_inf"),
        ((0.3, 0.005, 0.0), "mu"),
        ((f64::NAN, 0.005, 10.0), "psi0"),
        ((0.3, 0.005, f64::INFINITY), "mu"),
    ] {
        let err = PerformanceFunction::new(args.0, args.1, args.2).unwrap_err();
        assert!(err.to_string().contains(name), "{err} should name {name}");
    }
}

/// A smooth error e(t) = psi(t) g(t) that stays inside the band, with its
/// first two derivatives; g = m + 0.3 a sin(3t) around the band's centre m.
fn error_signal(p: &PerformanceFunction, dl: f64, du: f64, t: f64) -> (f64, f64, f64) {
    let m = 0.5 * (du - dl);
    let a = 0.3 * (du + dl) * 0.5;
    let (g, dg, ddg) = (
        m + a * (3.0 * t).sin(),
        3.0 * a * (3.0 * t).cos(),
        -9.0 * a * (3.0 * t).sin(),
    );
    let x = p.eval(t);
    (
        x.psi * g,
        x.dpsi * g + x.psi * dg,
        x.ddpsi * g + 2.0 * x.dpsi * dg + x.psi * ddg,
    )
}

#[test]
fn transform_derivatives_match_finite_differences() {
    let p = psi();
    let mut rng = Sampler::new(7);
    for &(dl, du) in &[(1.0, 1.0), (0.5, 2.0), (2.0, 0.7)] {
        let tr = ErrorTransform::new(dl, du).unwrap();
        let at = |t: f64| {
            let (e, de, _) = error_signal(&p, dl, du, t);
            tr.apply(0, t, e, de, p.eval(t)).unwrap()
        };
        for _ in 0..40 {
            let t = rng.uniform(0.0, 0.4);
            let h = 1e-6;
            let x = at(t);
            let (_, _, dde) = error_signal(&p, dl, du, t);
            // v, pi1 per eq. 17
            let (e, _, _) = error_signal(&p, dl, du, t);
            assert_close(x.v, e / p.eval(t).psi, 1e-15, "v");
            assert_close(x.pi1, 0.5 * ((x.v + dl) / (du - x.v)).ln(), 1e-14, "pi1");
            // r = d pi1 / dv and r' = d r / dv
            let pi1_of_v = |v: f64| 0.5 * ((v + dl) / (du - v)).ln();
            assert_close(x.r, diff(pi1_of_v, x.v, 1e-7), 1e-6, "r");
            let r_of_v = |v: f64| 0.5 * (1.0 / (v + dl) - 1.0 / (v - du));
            assert_close(x.dr, diff(r_of_v, x.v, 1e-7), 1e-5, "r'");
            // time derivatives
            assert_close(x.dpi1, diff(|s| at(s).pi1, t, h), 1e-6, "pi1'");
            assert_close(
                x.theta1 / p.eval(t).psi,
                diff(|s| at(s).v, t, h),
                1e-6,
                "v' = theta1/psi",
            );
            assert_close(x.dxi, diff(|s| at(s).xi, t, h), 1e-5, "xi'");
            assert_close(x.ddpi1(dde), diff(|s| at(s).dpi1, t, h), 1e-5, "pi1''");
            // theta2 enters pi1'' as xi (e'' + theta2): check it alone via d theta1/dt = e'' + theta2.
            assert_close(
                dde + x.theta2,
                diff(|s| at(s).theta1, t, h),
                1e-5,
                "theta1' = e'' + theta2",
            );
        }
    }
}

#[test]
fn transform_refuses_errors_outside_the_band_without_clamping() {
    let tr = ErrorTransform::new(1.0, 0.5).unwrap();
    let p = PsiValue {
        psi: 0.1,
        dpsi: 0.0,
        ddpsi: 0.0,
    };
    assert!(tr.apply(0, 0.0, 0.0499, 0.0, p).is_ok());
    for (e, joint) in [(0.05, 2), (0.2, 3), (-0.1, 1), (-0.5, 1), (f64::NAN, 2)] {
        match tr.apply(joint - 1, 1.5, e, 0.0, p) {
            Err(Error::EnvelopeExit {
                joint: j, t, psi, ..
            }) => {
                assert_eq!(j, joint);
                assert_eq!(t, 1.5);
                assert_eq!(psi, 0.1);
            }
            other => panic!("e = {e}: expected an envelope exit, got {other:?}"),
        }
    }
    let msg = tr.apply(1, 2.0, 0.06, 0.0, p).unwrap_err().to_string();
    assert!(msg.contains("joint 2") && msg.contains("t = 2"), "{msg}");
}

#[test]
fn transform_refuses_non_positive_band_factors() {
    assert!(ErrorTransform::new(0.0, 1.0)
        .unwrap_err()
        .to_string()
        .contains("delta_l"));
    assert!(ErrorTransform::new(1.0, -1.0)
        .unwrap_err()
        .to_string()
        .contains("delta_u"));
    assert!(ErrorTransform::new(1.0, f64::NAN)
        .unwrap_err()
        .to_string()
        .contains("delta_u"));
}
