//! First-order actuator lag (`[loop] actuator_lag`, `docs/experiment.md`,
//! "Actuator lag"): the torque reaching the joint, `tau_a`, follows the
//! commanded torque `tau_c` through
//!
//! ```text
//! d tau_a / dt = (tau_c - tau_a) / T.
//! ```
//!
//! Over one simulation step `h` the command is held (zero-order hold:
//! `tau_c(t) = tau_c[k]` on `[t_k, t_k + h)`), so the ODE is linear with a
//! constant input and its solution is exact:
//! `tau_a(t_k + s) = tau_c[k] + (tau_a[k] - tau_c[k]) e^{-s/T}`. At `s = h`,
//!
//! ```text
//! tau_a[k+1] = tau_a[k] + (1 - e^{-h/T}) (tau_c[k] - tau_a[k])
//!            = tau_c[k] + e^{-h/T} (tau_a[k] - tau_c[k]),
//! ```
//!
//! the zero-order-hold equivalent of the lag (Franklin, Powell and Workman,
//! *Digital Control of Dynamic Systems*, 3rd ed., §6.3, hold equivalents), with no error
//! from the step size. The second form is the one computed: when
//! `e^{-h/T}` underflows to 0 (`T < h / 745`) it is `tau_c[k]` exactly, so
//! the lag going to 0 is the unlagged loop bit for bit.

use crate::error::{rule, Result};

/// The lag of one time constant at one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorLag {
    /// `e^{-h/T}`: the part of the previous torque's distance from the
    /// command that is left after one step.
    keep: f64,
}

impl ActuatorLag {
    /// The lag of time constant `t_lag` > 0 (s) at step `dt` (s); `name` is
    /// the key for errors.
    pub fn new(name: &str, t_lag: f64, dt: f64) -> Result<Self> {
        rule::positive(name, t_lag)?;
        rule::positive("dt", dt)?;
        Ok(ActuatorLag {
            keep: (-dt / t_lag).exp(),
        })
    }

    /// `e^{-h/T}`.
    pub fn keep(&self) -> f64 {
        self.keep
    }

    /// The torque after one step: `tau_c + e^{-h/T} (tau_a - tau_c)`.
    #[inline]
    pub fn step(&self, actual: f64, command: f64) -> f64 {
        command + self.keep * (actual - command)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The recursion against the ODE's closed-form step response
    /// `tau_a(t) = c + (a0 - c) e^{-t/T}` at every step (an identity: only
    /// rounding separates `keep^k` from `e^{-k h/T}`).
    #[test]
    fn the_recursion_is_the_closed_form_step_response() {
        let h = 1e-3;
        for t_lag in [1e-3, 2e-3, 5e-3, 0.3e-3, 20e-3] {
            let lag = ActuatorLag::new("actuator_lag", t_lag, h).unwrap();
            for (a0, c) in [(0.0, 150.0), (-40.0, 12.5), (200.0, -200.0)] {
                let mut a = a0;
                for k in 1..=2000 {
                    a = lag.step(a, c);
                    let exact = c + (a0 - c) * (-(k as f64) * h / t_lag).exp();
                    let scale = (a0 - c).abs();
                    assert!(
                        (a - exact).abs() <= 1e-12 * scale,
                        "T {t_lag}, k {k}: {a} vs {exact}"
                    );
                }
            }
        }
    }

    #[test]
    fn a_vanishing_lag_is_the_command_exactly() {
        let lag = ActuatorLag::new("actuator_lag", 1e-9, 1e-3).unwrap();
        assert_eq!(lag.keep(), 0.0);
        for (a, c) in [(3.0, 1.0 / 3.0), (-7.25, 1e-300), (0.1, -123.456)] {
            assert_eq!(lag.step(a, c).to_bits(), c.to_bits());
        }
    }

    #[test]
    fn refuses_a_time_constant_that_is_not_a_number_above_zero() {
        for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let e = ActuatorLag::new("loop.actuator_lag", bad, 1e-3).unwrap_err();
            assert_eq!(e.param_name(), Some("loop.actuator_lag"));
        }
    }
}
