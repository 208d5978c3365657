//! The disturbance of section V:
//! `tau_d,i(t, q) = sum_k A_ik sin(w_ik t) + c_i [q_i]^p`, the paper's being
//!
//! ```text
//! tau_d1 = 6 sin 2t + 2 sin t + 4 sin(t/2) + 3 [q1]^0.8
//! tau_d2 = 5 sin 2t + 2 sin t + 1 sin(t/2) + 2 [q2]^0.8
//! tau_d3 = 7 sin 2t + 2 sin t + 3 sin(t/3) + 3 [q3]^0.8
//! ```

use serde::{Deserialize, Serialize};

use crate::control::sig;
use crate::error::{check_len, rule, Error, Result};

/// Sums of sinusoids plus a state-dependent term, per joint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disturbance {
    /// Amplitudes A_ik per joint, N m.
    pub amplitudes: Vec<Vec<f64>>,
    /// Angular frequencies w_ik per joint, rad/s.
    pub frequencies: Vec<Vec<f64>>,
    /// Gain c_i of the state term, N m.
    pub state_gain: Vec<f64>,
    /// Exponent p of the state term.
    pub state_exponent: f64,
}

impl Disturbance {
    /// The paper's disturbance (3 joints).
    pub fn paper() -> Self {
        Disturbance {
            amplitudes: vec![
                vec![6.0, 2.0, 4.0],
                vec![5.0, 2.0, 1.0],
                vec![7.0, 2.0, 3.0],
            ],
            frequencies: vec![
                vec![2.0, 1.0, 0.5],
                vec![2.0, 1.0, 0.5],
                vec![2.0, 1.0, 1.0 / 3.0],
            ],
            state_gain: vec![3.0, 2.0, 3.0],
            state_exponent: 0.8,
        }
    }

    /// Checks shapes and values for `n` joints.
    pub fn validate(&self, n: usize) -> Result<()> {
        if self.amplitudes.len() != n || self.frequencies.len() != n {
            return Err(Error::WrongLength {
                name: "disturbance.amplitudes / frequencies (rows)".into(),
                expected: n,
                got: self.amplitudes.len().min(self.frequencies.len()),
            });
        }
        for i in 0..n {
            check_len(
                &format!("disturbance.frequencies[{i}]"),
                &self.frequencies[i],
                self.amplitudes[i].len(),
            )?;
            for (k, (&a, &w)) in self.amplitudes[i]
                .iter()
                .zip(&self.frequencies[i])
                .enumerate()
            {
                rule::finite(&format!("disturbance.amplitudes[{i}][{k}]"), a)?;
                rule::finite(&format!("disturbance.frequencies[{i}][{k}]"), w)?;
            }
        }
        check_len("disturbance.state_gain", &self.state_gain, n)?;
        for (i, &c) in self.state_gain.iter().enumerate() {
            rule::finite(&format!("disturbance.state_gain[{i}]"), c)?;
        }
        rule::non_negative("disturbance.state_exponent", self.state_exponent)?;
        Ok(())
    }

    /// `tau_d,i` multiplied by `amp_scale`, with every frequency multiplied by `freq_scale`.
    #[inline]
    pub fn torque(&self, i: usize, t: f64, q: f64, amp_scale: f64, freq_scale: f64) -> f64 {
        let mut sum = 0.0;
        for (a, w) in self.amplitudes[i].iter().zip(&self.frequencies[i]) {
            sum += a * (w * freq_scale * t).sin();
        }
        amp_scale * (sum + self.state_gain[i] * sig(q, self.state_exponent))
    }

    /// `tau_d` of every joint into `out`, the same numbers as [`Self::torque`]
    /// per joint: [`Self::time_part_into`] then [`Self::torques_from_time_part`].
    pub fn torques_into(
        &self,
        t: f64,
        q: &[f64],
        amp_scale: f64,
        freq_scale: f64,
        out: &mut [f64],
    ) {
        self.time_part_into(t, freq_scale, out);
        self.torques_from_time_part(q, amp_scale, out);
    }

    /// The sums of sinusoids `sum_k A_ik sin(w_ik freq_scale t)` of every
    /// joint into `out`, unscaled; each distinct frequency's sine is computed
    /// once (the paper's twelve terms have four frequencies).
    pub fn time_part_into(&self, t: f64, freq_scale: f64, out: &mut [f64]) {
        const CACHE: usize = 16;
        let mut args = [0.0f64; CACHE];
        let mut sines = [0.0f64; CACHE];
        let mut used = 0;
        for (i, o) in out.iter_mut().enumerate().take(self.state_gain.len()) {
            let mut sum = 0.0;
            for (a, w) in self.amplitudes[i].iter().zip(&self.frequencies[i]) {
                let x = w * freq_scale * t;
                let s = match args[..used]
                    .iter()
                    .position(|&y| y.to_bits() == x.to_bits())
                {
                    Some(k) => sines[k],
                    None => {
                        let s = x.sin();
                        if used < CACHE {
                            args[used] = x;
                            sines[used] = s;
                            used += 1;
                        }
                        s
                    }
                };
                sum += a * s;
            }
            *o = sum;
        }
    }

    /// `tau_d` from the time part in `out` (as [`Self::time_part_into`] wrote
    /// it, or a table of it), in place: `amp_scale (sum_i + c_i [q_i]^p)`.
    #[inline]
    pub fn torques_from_time_part(&self, q: &[f64], amp_scale: f64, out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate().take(q.len()) {
            *o = amp_scale * (*o + self.state_gain[i] * sig(q[i], self.state_exponent));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torques_into_equals_torque_per_joint_bit_for_bit() {
        let d = Disturbance::paper();
        let mut out = [0.0; 3];
        for k in 0..2000 {
            let t = k as f64 * 0.00731;
            let q = [0.3 * (t).sin(), -1.1 + t * 0.01, -0.7 * (2.0 * t).cos()];
            for (amp, freq) in [(1.0, 1.0), (2.5, 0.7), (0.0, 3.0)] {
                d.torques_into(t, &q, amp, freq, &mut out);
                for i in 0..3 {
                    assert_eq!(
                        out[i].to_bits(),
                        d.torque(i, t, q[i], amp, freq).to_bits(),
                        "t={t} i={i}"
                    );
                }
            }
        }
    }
}
