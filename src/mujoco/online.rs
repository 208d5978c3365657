//! Online episode metrics, accumulated in `userdata` at every control step
//! so a sweep needs no per-step log. Same definitions as
//! `prescribed.metrics` (py/prescribed/metrics.py), over the same samples
//! (one per control step: t_k, e_k = q_k - q_d(t_k), tau_k); the tests check
//! both agree on a logged episode.
//!
//! Two fields judge a controller that widens its envelope (issue #19,
//! point 3) on the *true* error: the margin against the widened envelope
//! ψ̃ = ψ + W it states at each call (−δl ψ − W < e < δu ψ + W, W = 0 for a
//! law that never widens), and the last time the true error stood outside
//! ψ itself by more than the return threshold
//! ([`crate::control::pp_itsmc_robust::WIDEN_RETURNED`] ψ∞).

use crate::control::pp_itsmc_robust::WIDEN_RETURNED;
use crate::performance::PsiValue;

/// Per-joint accumulator fields.
mod f {
    indices! {
        LEN;
        SUM_E2,
        SUM_E2_SS,
        MAX_E,
        MAX_E_SS,
        IAE,
        PREV_ABS_E,
        T_OUT,
        A_OUT,
        T_IN,
        A_IN,
        LAST_OUT,
        EVER_OUT,
        MIN_MARGIN,
        TV_SS,
        ENERGY,
        PEAK_TAU,
        PREV_TAU,
        BAND,
        MIN_MARGIN_WIDENED,
        T_OUTSIDE,
    }
}

/// Global fields, after the joints' blocks.
mod g {
    indices! {
        LEN;
        COUNT,
        COUNT_SS,
        T_FIRST,
        T_PREV,
        T_FIRST_SS,
        T_LAST_SS,
    }
}

/// Accumulator length for `n` joints.
pub fn len(n: usize) -> usize {
    n * f::LEN + g::LEN
}

/// What the metrics need to know besides the samples.
#[derive(Debug, Clone, Copy)]
pub struct MetricSettings {
    /// Start of the steady-state window, s.
    pub transient: f64,
    /// delta_l of the envelope.
    pub delta_l: f64,
    /// delta_u of the envelope.
    pub delta_u: f64,
}

/// The margin of `e` inside (−δl b, δu b) for the bound `b` (1 on the centre
/// line, 0 on the edge, negative outside), with `b = ψ` or `b = ψ + W` on
/// each side.
#[inline]
fn margin(e: f64, lower: f64, upper: f64) -> f64 {
    if e >= 0.0 {
        1.0 - e / upper
    } else {
        1.0 + e / lower
    }
}

/// Adds one control step's sample: the true error `e` (q - q_d), psi(t),
/// the settling band `band` (psi_inf), the widening `widen` (W, rad) the
/// controller states at this call (0 for a law that never widens) and the
/// applied torque, per joint.
#[allow(clippy::too_many_arguments)]
pub fn record(
    acc: &mut [f64],
    settings: &MetricSettings,
    t: f64,
    e: &[f64],
    psi: &[PsiValue],
    band: &[f64],
    widen: &[f64],
    tau: &[f64],
) {
    let n = e.len();
    let gb = n * f::LEN;
    let first = acc[gb + g::COUNT] == 0.0;
    let tr = settings.transient;
    let in_ss = t >= tr - 1e-9 * tr.abs().max(1.0);
    let prev_in_ss = acc[gb + g::COUNT_SS] > 0.0;
    let dt = if first { 0.0 } else { t - acc[gb + g::T_PREV] };
    for i in 0..n {
        let a = &mut acc[i * f::LEN..(i + 1) * f::LEN];
        let ae = e[i].abs();
        a[f::BAND] = band[i];
        a[f::SUM_E2] += e[i] * e[i];
        a[f::MAX_E] = a[f::MAX_E].max(ae);
        if in_ss {
            a[f::SUM_E2_SS] += e[i] * e[i];
            a[f::MAX_E_SS] = a[f::MAX_E_SS].max(ae);
            if prev_in_ss {
                a[f::TV_SS] += (tau[i] - a[f::PREV_TAU]).abs();
            }
        }
        if !first {
            a[f::IAE] += 0.5 * (ae + a[f::PREV_ABS_E]) * dt;
            a[f::ENERGY] += 0.5 * (tau[i] * tau[i] + a[f::PREV_TAU] * a[f::PREV_TAU]) * dt;
        }
        a[f::PREV_ABS_E] = ae;
        a[f::PREV_TAU] = tau[i];
        a[f::PEAK_TAU] = a[f::PEAK_TAU].max(tau[i].abs());
        if ae > band[i] {
            a[f::T_OUT] = t;
            a[f::A_OUT] = ae;
            a[f::LAST_OUT] = 1.0;
            a[f::EVER_OUT] = 1.0;
        } else if a[f::LAST_OUT] == 1.0 {
            a[f::T_IN] = t;
            a[f::A_IN] = ae;
            a[f::LAST_OUT] = 0.0;
        }
        let v = e[i] / psi[i].psi;
        let m = if v >= 0.0 {
            1.0 - v / settings.delta_u
        } else {
            1.0 + v / settings.delta_l
        };
        a[f::MIN_MARGIN] = if first { m } else { a[f::MIN_MARGIN].min(m) };
        // The widened envelope psi~ = psi + W, on each side.
        let (lo, up) = (settings.delta_l * psi[i].psi, settings.delta_u * psi[i].psi);
        let mw = margin(e[i], lo + widen[i], up + widen[i]);
        a[f::MIN_MARGIN_WIDENED] = if first {
            mw
        } else {
            a[f::MIN_MARGIN_WIDENED].min(mw)
        };
        // Outside psi by more than the return threshold: not back yet.
        let back = WIDEN_RETURNED * band[i];
        if first {
            a[f::T_OUTSIDE] = -1.0;
        }
        if margin(e[i], lo + back, up + back) <= 0.0 {
            a[f::T_OUTSIDE] = t;
        }
    }
    if first {
        acc[gb + g::T_FIRST] = t;
    }
    if in_ss {
        if !prev_in_ss {
            acc[gb + g::T_FIRST_SS] = t;
        }
        acc[gb + g::T_LAST_SS] = t;
        acc[gb + g::COUNT_SS] += 1.0;
    }
    acc[gb + g::COUNT] += 1.0;
    acc[gb + g::T_PREV] = t;
}

/// Final metrics of one simulation, per joint, in the names of
/// `prescribed.metrics.EpisodeMetrics`.
#[derive(Debug, Clone, Default)]
pub struct Finished {
    /// Samples seen.
    pub samples: usize,
    /// RMSE over the run.
    pub rmse: Vec<f64>,
    /// RMSE after the transient.
    pub rmse_ss: Vec<f64>,
    /// max |e|.
    pub max_abs_error: Vec<f64>,
    /// max |e| after the transient.
    pub max_abs_error_ss: Vec<f64>,
    /// integral |e| dt (trapezoid).
    pub iae: Vec<f64>,
    /// Settling time into the band (inf if never).
    pub settling_time: Vec<f64>,
    /// min over t of the envelope margin.
    pub envelope_margin: Vec<f64>,
    /// Total variation of tau per second after the transient.
    pub chattering_ss: Vec<f64>,
    /// integral tau^2 dt (trapezoid).
    pub control_energy: Vec<f64>,
    /// max |tau|.
    pub peak_torque: Vec<f64>,
    /// The true error against the widened envelope (issue #19, point 3).
    pub widened: Widened,
}

/// The true error against the widened envelope psi + W, per joint.
#[derive(Debug, Clone, Default)]
pub struct Widened {
    /// min over t of the margin against psi + W (`envelope_margin`, up to
    /// rounding, for a law that never widens).
    pub margin: Vec<f64>,
    /// The last time the true error stood outside psi by more than
    /// WIDEN_RETURNED psi_inf (-1: never).
    pub t_outside: Vec<f64>,
}

/// Finishes the accumulators of `n` joints (NaN where a window is empty).
pub fn finish(acc: &[f64], n: usize) -> Finished {
    let gb = n * f::LEN;
    let count = acc[gb + g::COUNT];
    let count_ss = acc[gb + g::COUNT_SS];
    let dur_ss = acc[gb + g::T_LAST_SS] - acc[gb + g::T_FIRST_SS];
    let mut out = Finished {
        samples: count as usize,
        ..Default::default()
    };
    for i in 0..n {
        let a = &acc[i * f::LEN..(i + 1) * f::LEN];
        let div = |x: f64, c: f64| if c > 0.0 { x / c } else { f64::NAN };
        out.rmse.push(div(a[f::SUM_E2], count).sqrt());
        out.rmse_ss.push(div(a[f::SUM_E2_SS], count_ss).sqrt());
        out.max_abs_error
            .push(if count > 0.0 { a[f::MAX_E] } else { f64::NAN });
        out.max_abs_error_ss.push(if count_ss > 0.0 {
            a[f::MAX_E_SS]
        } else {
            f64::NAN
        });
        out.iae.push(a[f::IAE]);
        let settle = if count == 0.0 {
            f64::NAN
        } else if a[f::EVER_OUT] == 0.0 {
            acc[gb + g::T_FIRST]
        } else if a[f::LAST_OUT] == 1.0 {
            f64::INFINITY
        } else {
            let band_frac = (a[f::A_OUT] - a[f::BAND]) / (a[f::A_OUT] - a[f::A_IN]);
            a[f::T_OUT] + band_frac * (a[f::T_IN] - a[f::T_OUT])
        };
        out.settling_time.push(settle);
        out.envelope_margin.push(if count > 0.0 {
            a[f::MIN_MARGIN]
        } else {
            f64::NAN
        });
        out.chattering_ss.push(if count_ss > 1.0 && dur_ss > 0.0 {
            a[f::TV_SS] / dur_ss
        } else {
            f64::NAN
        });
        out.control_energy.push(a[f::ENERGY]);
        out.peak_torque.push(if count > 0.0 {
            a[f::PEAK_TAU]
        } else {
            f64::NAN
        });
        let seen = |x: f64| if count > 0.0 { x } else { f64::NAN };
        out.widened.margin.push(seen(a[f::MIN_MARGIN_WIDENED]));
        out.widened.t_outside.push(seen(a[f::T_OUTSIDE]));
    }
    out
}
