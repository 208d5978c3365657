//! Fixes 1b and 1c of `pp_itsmc_robust` (`docs/pp_itsmc_robust.md`,
//! section 3, fix 1): bounds on the adaptive gain phi of the reaching law
//! (eq. 23-24).
//!
//! ```text
//! 1b  phi <= c_phi x* / h        x* = phi* h of the sampled loop for `cap_delay`
//!                                (super::super::sampled_data), h the call's period
//! 1c  phi >= phi_f,i = max(phi0,i, lower edge of the stable band of the
//!                      delay-free sampled surface loop for b_min at h_d)
//!                      (I17, `floor_both_laws`: and of the loop the implicit
//!                      law runs, its told delay predicted, horizon, estimate)
//! ```
//!
//! The cap is off with `phi_cap = 0` (`x* = inf`); the floor with
//! `plant_gain_min = 1` (`phi_f = phi0`). The floor is where phi starts and
//! where leakage returns it ([`super::leakage`]).

use super::super::implicit_sta;
use super::super::pp_itsmc_robust_params::PpItsmcRobustParams;
use super::super::reaching_law::ReachingDiscretisation;
use super::super::sampled_data;
use super::super::surface_loop::{stable_intervals, SurfaceLoop};
use crate::error::{Error, Result};

/// The bounds of phi, fixed when the law is designed.
#[derive(Debug, Clone, PartialEq)]
pub struct PhiBounds {
    /// c_phi (0: no cap).
    cap: f64,
    /// x* = phi* h of the sampled loop for `cap_delay` (fix 1b; infinite
    /// with the cap off).
    critical_x: f64,
    /// phi's lower bound per joint: phi0, raised to the floor of
    /// `plant_gain_min` (fix 1c).
    low: Vec<f64>,
}

impl PhiBounds {
    /// The bounds of these parameters; an `Err` naming `plant_gain_min` when
    /// no phi keeps the surface loop stable ([`phi_floor`]).
    pub fn design(p: &PpItsmcRobustParams) -> Result<Self> {
        let critical_x = if p.phi_cap > 0.0 {
            sampled_data::critical_x(p.alpha20, p.alpha40, p.cap_delay)
        } else {
            f64::INFINITY
        };
        Ok(PhiBounds {
            cap: p.phi_cap,
            critical_x,
            low: phi_floor(p)?,
        })
    }

    /// `x* = phi* h` (infinite with the cap off).
    pub fn critical_x(&self) -> f64 {
        self.critical_x
    }

    /// phi's lower bound per joint (fix 1c).
    pub fn low(&self) -> &[f64] {
        &self.low
    }

    /// The cap `c_phi x* / h` for a call `h` after the previous one
    /// (infinite at the first call, `h = 0`, and with the cap off).
    #[inline]
    pub fn phi_max(&self, h: f64) -> f64 {
        if h > 0.0 && self.cap > 0.0 {
            self.cap * self.critical_x / h
        } else {
            f64::INFINITY
        }
    }
}

/// phi's lower bound per joint (fix 1c): with `plant_gain_min` b_min < 1,
/// phi0 raised to the lower edge of the stable band of the delay-free
/// sampled surface loop for b_min at `design_period` (with the reaching
/// law's discretisation: [`implicit_sta::implicit_stable_phi`] for the
/// implicit one, over its horizon), searched between the
/// smallest phi0 and the delay-free fast loop's limit (times `phi_cap` when
/// the cap is on); an `Err` naming `plant_gain_min` when no phi there is
/// stable. A cap lowered by a delay below the floor wins at run time.
///
/// With the implicit law and `floor_both_laws` (I17) the floor is the larger
/// of two edges: the explicit law's delay-free one (the capped design's
/// floor, so the implicit law starts from the same gain) and the edge of
/// the loop the implicit law runs (`delay_prediction` periods predicted by
/// fix 6, its horizon and, with `estimate_bandwidth > 0`, the estimate:
/// [`implicit_sta::implicit_surface_loop_matrix_estimate`]).
pub fn phi_floor(p: &PpItsmcRobustParams) -> Result<Vec<f64>> {
    if p.plant_gain_min >= 1.0 {
        return Ok(p.phi0.clone());
    }
    let h = p.design_period;
    let lo = p.phi0.iter().copied().fold(f64::INFINITY, f64::min);
    let free = sampled_data::critical_x(p.alpha20, p.alpha40, 0) / h;
    let hi = if p.phi_cap > 0.0 {
        p.phi_cap * free
    } else {
        free
    };
    let implicit = p.reaching_discretisation == ReachingDiscretisation::Implicit;
    let floor = if implicit && p.floor_both_laws {
        lower_edge(p, lo, hi, false, false)?.max(lower_edge(p, lo, hi, true, true)?)
    } else {
        lower_edge(p, lo, hi, implicit, false)?
    };
    Ok(p.phi0.iter().map(|&x| x.max(floor)).collect())
}

/// The lower edge of the first stable band in `[lo, hi]` of the sampled
/// surface loop for b_min at `design_period`, with the `implicit` law or the
/// explicit one, delay-free or (`as_run`, I17) with the told delay predicted,
/// the horizon and the estimate.
fn lower_edge(
    p: &PpItsmcRobustParams,
    lo: f64,
    hi: f64,
    implicit: bool,
    as_run: bool,
) -> Result<f64> {
    let h = p.design_period;
    let lp = SurfaceLoop {
        kp: p.kp,
        alpha20: p.alpha20,
        alpha40: p.alpha40,
        h,
        plant_gain: p.plant_gain_min,
        delay: if as_run { p.delay_prediction } else { 0 },
        predicted: as_run && p.delay_prediction > 0,
        bandwidth: if as_run { p.prediction_bandwidth } else { 0.0 },
    };
    // The implicit law's loop has its own band (docs/implicit_sta.md, I14):
    // the same floor from the continuous loop, no upper edge.
    let bands = if hi <= lo {
        Vec::new()
    } else if implicit && as_run && p.estimate_bandwidth > 0.0 {
        // (I17) with the estimate of (I16) in the law's prediction.
        let beta = 1.0 - (-p.estimate_bandwidth * h).exp();
        stable_intervals(lo, hi, 200, |phi| {
            sampled_data::matrix_spectral_radius(
                &implicit_sta::implicit_surface_loop_matrix_estimate(
                    &lp,
                    phi,
                    p.implicit_horizon,
                    lp.delay,
                    beta,
                ),
            ) < 1.0
        })
    } else if implicit {
        implicit_sta::implicit_stable_phi(&lp, lo, hi, 200, p.implicit_horizon)
    } else {
        lp.stable_phi(lo, hi, 200)
    };
    let Some(&(floor, _)) = bands.first() else {
        return Err(Error::invalid(
            "plant_gain_min",
            p.plant_gain_min,
            &format!(
                "leaves no phi in [{lo}, {hi}] at which the sampled surface loop (period {h} s) \
                 is stable: the plant may be too much heavier than the model for these gains"
            ),
        ));
    };
    Ok(floor)
}
