//! Low-pass (coloured) measurement noise: a first-order Gauss-Markov
//! process per channel (`[loop] noise_cutoff_hz`, `docs/experiment.md`,
//! "Coloured noise").
//!
//! The continuous model is the Ornstein-Uhlenbeck process
//! `dn = -w_c n dt + sigma sqrt(2 w_c) dW`, `w_c = 2 pi f_c`: white noise
//! through a first-order low-pass of cut-off `f_c`, scaled so that its
//! stationary variance is `sigma^2` (its power spectrum is
//! `2 sigma^2 w_c / (w_c^2 + w^2)`, flat below `f_c`). Its exact sampling
//! at a step `h` (the transition density of the OU process, e.g. Gardiner,
//! *Stochastic Methods*, 4th ed., §3.8.4) is the AR(1) recursion
//!
//! ```text
//! n[k+1] = a n[k] + sigma sqrt(1 - a^2) w[k+1],   a = exp(-2 pi f_c h),   w ~ N(0, 1) i.i.d.
//! ```
//!
//! Its stationary variance solves `v = a^2 v + sigma^2 (1 - a^2)`, so
//! `v = sigma^2` whatever `f_c`: the configured `noise_q`/`noise_qd` stay the
//! standard deviations, and only the spectrum changes. The lag-1
//! autocorrelation is `E[n[k+1] n[k]] / v = a`, and at lag m it is `a^m`.
//! Started from `n[0] = sigma w[0]` (a stationary draw), the process is
//! stationary from the first step. `f_c -> inf` gives `a = 0`: the white
//! noise `sigma w[k]` of the default loop.
//!
//! `f_c` must lie in (0, 1/(2h)]: above the Nyquist frequency of the
//! simulation step the low-pass does not act within the sampled band, and
//! such a figure is refused rather than clamped.

use crate::error::{Error, Result};

/// The AR(1) recursion of one cut-off at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColouredNoise {
    /// `a = exp(-2 pi f_c h)`.
    a: f64,
    /// `sqrt(1 - a^2)`, from `-expm1(-4 pi f_c h)` (exact for small `f_c h`).
    b: f64,
}

impl ColouredNoise {
    /// The recursion for cut-off `cutoff_hz` (Hz) at simulation step `dt`
    /// (s); `name` is the key for errors. Refuses a cut-off that is not a
    /// number > 0, or above the Nyquist frequency `1 / (2 dt)`.
    pub fn new(name: &str, cutoff_hz: f64, dt: f64) -> Result<Self> {
        crate::error::rule::positive("dt", dt)?;
        validate_cutoff(name, cutoff_hz)?;
        let nyquist = 0.5 / dt;
        if cutoff_hz > nyquist {
            return Err(Error::invalid(
                name,
                cutoff_hz,
                &format!(
                    "must not exceed the Nyquist frequency 1/(2 dt) = {nyquist} Hz of the simulation step dt = {dt} s \
                     (inf: white noise)"
                ),
            ));
        }
        let x = std::f64::consts::TAU * cutoff_hz * dt;
        Ok(ColouredNoise {
            a: (-x).exp(),
            b: (-(-2.0 * x).exp_m1()).sqrt(),
        })
    }

    /// The lag-1 autocorrelation `a = exp(-2 pi f_c dt)`.
    pub fn coefficient(&self) -> f64 {
        self.a
    }

    /// `sqrt(1 - a^2)`, the innovation's scale per unit sigma.
    pub fn innovation(&self) -> f64 {
        self.b
    }

    /// `n[k+1] = a n[k] + (sigma sqrt(1 - a^2)) w` for a channel whose
    /// innovation scale `scale = sigma sqrt(1 - a^2)` is precomputed.
    #[inline]
    pub fn next(&self, previous: f64, scale: f64, w: f64) -> f64 {
        self.a * previous + scale * w
    }
}

/// A cut-off read from a file: a number > 0, or inf (white noise).
pub fn validate_cutoff(name: &str, cutoff_hz: f64) -> Result<()> {
    if cutoff_hz.is_nan() || cutoff_hz <= 0.0 {
        return Err(Error::invalid(
            name,
            cutoff_hz,
            "must be > 0 Hz (inf: white noise, the default)",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closed_loop::gaussian;

    /// The sample variance and lag-1 autocorrelation of a long seeded run
    /// against sigma^2 and a. Tolerances from the sample size N: for an
    /// AR(1) with coefficient a, Var(s^2) = (2 sigma^4 / N)(1 + a^2)/(1 - a^2)
    /// and Var(r_1) = (1 - a^2)/N (Bartlett's formula, Box, Jenkins and
    /// Reinsel, *Time Series Analysis*, §2.1.6); 5 standard errors each.
    #[test]
    fn stationary_variance_and_lag_one_autocorrelation_match_the_closed_forms() {
        let dt = 1e-3;
        let sigma = 2.5e-5;
        let n = 400_000usize;
        for (f_c, seed) in [(20.0, 11u64), (100.0, 12), (500.0, 13)] {
            let g = ColouredNoise::new("noise_cutoff_hz", f_c, dt).unwrap();
            let a = g.coefficient();
            assert!((a - (-std::f64::consts::TAU * f_c * dt).exp()).abs() < 1e-15);
            assert!((a * a + g.innovation().powi(2) - 1.0).abs() < 1e-15);
            let scale = sigma * g.innovation();
            let mut x = vec![0.0; n];
            x[0] = sigma * gaussian(seed, 0, 0);
            for k in 1..n {
                x[k] = g.next(x[k - 1], scale, gaussian(seed, k as u64, 0));
            }
            let mean = x.iter().sum::<f64>() / n as f64;
            let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
            let c1 = x
                .windows(2)
                .map(|w| (w[0] - mean) * (w[1] - mean))
                .sum::<f64>()
                / n as f64;
            let r1 = c1 / var;
            let nf = n as f64;
            let se_var = sigma * sigma * (2.0 / nf * (1.0 + a * a) / (1.0 - a * a)).sqrt();
            let se_r1 = ((1.0 - a * a) / nf).sqrt();
            println!(
                "f_c {f_c} Hz: a = {a:.6}, r1 = {r1:.6} (se {se_r1:.1e}); var/sigma^2 = {:.5} (se {:.1e})",
                var / (sigma * sigma),
                se_var / (sigma * sigma)
            );
            assert!(
                (var - sigma * sigma).abs() < 5.0 * se_var,
                "f_c {f_c}: var {var}"
            );
            assert!((r1 - a).abs() < 5.0 * se_r1, "f_c {f_c}: r1 {r1} vs a {a}");
        }
    }

    #[test]
    fn refuses_a_cutoff_that_is_not_positive_or_above_nyquist() {
        for bad in [0.0, -1.0, f64::NAN, 500.000001, 1e4] {
            let e = ColouredNoise::new("loop.noise_cutoff_hz", bad, 1e-3).unwrap_err();
            assert_eq!(e.param_name(), Some("loop.noise_cutoff_hz"), "{bad}: {e}");
        }
        assert!(ColouredNoise::new("x", 500.0, 1e-3).is_ok());
        assert!(validate_cutoff("x", f64::INFINITY).is_ok());
    }
}
