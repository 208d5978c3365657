//! Joint-space controllers behind one [`Controller`] trait, registered by
//! name in [`registry`]: the paper's [`Itsmc`] (eq. 5, 9) and [`PpItsmc`]
//! (eq. 20-24), built from the [`sliding_surface`] and the adaptive
//! super-twisting [`reaching_law`], and the baselines.
//!
//! Discrete-time convention (shared by every implementation): each call
//! first advances the integral states and phi by forward Euler over the time
//! since the previous call, with the integrands and switching condition of
//! that previous call, then computes the torque. The value used at call k is
//! the initial value plus `sum_{j<k} f_j (t_{j+1} - t_j)`; the first call uses
//! the initial values. `sgn(0) = 0`.

pub mod declared;
pub mod delay_predictor;
pub mod external;
pub mod feasibility;
pub mod implicit_sta;
pub mod itsmc;
pub mod params;
pub mod pp_itsmc;
pub mod pp_itsmc_robust;
pub mod pp_itsmc_robust_params;
pub mod reaching_law;
pub mod registered;
pub mod registry;
pub mod sampled_data;
pub mod saturation_compensator;
pub mod sliding_surface;
pub mod state;
pub mod surface_loop;
pub mod telling;
pub mod torque_limit;

// Baselines (issue #10).
pub mod asta_stp;
pub mod bl_smc;
pub mod ctc;
pub mod ctc_aw;
pub mod funnel;
pub mod itsmc_sta;
pub mod ppc;
pub mod step;

pub use external::External;
pub use itsmc::Itsmc;
pub use params::{GainCondition, ItsmcParams, LawParams, PpItsmcParams};
pub use pp_itsmc::PpItsmc;
pub use pp_itsmc_robust::PpItsmcRobust;
pub use pp_itsmc_robust_params::PpItsmcRobustParams;
pub use reaching_law::{AdaptiveSuperTwisting, ReachingDiscretisation};
pub use registered::Registered;
pub use registry::{AnyController, AnyParams};
pub use sliding_surface::IntegralTerminalSurface;

pub use asta_stp::{AstaStp, AstaStpParams};
pub use bl_smc::{BlSmc, BlSmcParams};
pub use ctc::{Ctc, CtcParams};
pub use itsmc_sta::{ItsmcSta, ItsmcStaParams};
pub use ppc::{Ppc, PpcParams};

use crate::error::{check_vector, Error, Result};

/// `sgn(x)` with `sgn(0) = 0` (the paper's definition below eq. 5).
#[inline]
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `[x]^a = |x|^a sgn(x)`, with `[x]^0 = sgn(x)`.
#[inline]
pub fn sig(x: f64, a: f64) -> f64 {
    if a == 0.0 {
        sgn(x)
    } else if a == 0.5 {
        x.abs().sqrt() * sgn(x)
    } else {
        x.abs().powf(a) * sgn(x)
    }
}

/// A joint-space tracking controller.
pub trait Controller: Send {
    /// Number of joints.
    fn dof(&self) -> usize;

    /// One control step: the torque at time `t` from the measured state and
    /// the reference, written into `tau`. On error the controller's state is
    /// unchanged and `tau` is not written.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn torque_into(
        &mut self,
        t: f64,
        q: &[f64],
        qd: &[f64],
        q_ref: &[f64],
        qd_ref: &[f64],
        qdd_ref: &[f64],
        tau: &mut [f64],
    ) -> Result<()> {
        let x = StepInputs {
            t,
            q,
            qd,
            q_ref,
            qd_ref,
            qdd_ref,
        };
        self.step_into(&x, tau)
    }

    /// [`Self::torque_into`] with its inputs in one bundle: what an
    /// implementation writes, checking them first ([`StepInputs::check`]).
    fn step_into(&mut self, x: &StepInputs<'_>, tau: &mut [f64]) -> Result<()>;

    /// One control step returning a new vector.
    fn torque(
        &mut self,
        t: f64,
        q: &[f64],
        qd: &[f64],
        q_ref: &[f64],
        qd_ref: &[f64],
        qdd_ref: &[f64],
    ) -> Result<Vec<f64>> {
        let mut tau = vec![0.0; self.dof()];
        self.torque_into(t, q, qd, q_ref, qd_ref, qdd_ref, &mut tau)?;
        Ok(tau)
    }

    /// Back to the initial state (integrals zero, phi = phi0, no previous call).
    fn reset(&mut self);

    /// Length of the flat state array.
    fn state_len(&self) -> usize;

    /// Writes the internal state into `out` (length [`Self::state_len`]).
    fn state_into(&self, out: &mut [f64]);

    /// Restores a state written by [`Self::state_into`].
    fn set_state(&mut self, state: &[f64]) -> Result<()>;

    /// The internal state as a new vector.
    fn state(&self) -> Vec<f64> {
        let mut s = vec![0.0; self.state_len()];
        self.state_into(&mut s);
        s
    }

    /// `(name, unit)` of each value of the flat state, e.g. `("phi_2",
    /// "1")` (a registered controller's from its declared fields, see
    /// [`state`]); by default `state1..` without units.
    fn state_names(&self) -> Vec<(String, &'static str)> {
        (1..=self.state_len())
            .map(|k| (format!("state{k}"), ""))
            .collect()
    }

    /// Names of the logged signals, e.g. `s1`, `pi1_1`, `phi3`.
    fn signal_names(&self) -> Vec<String>;

    /// The widening W_i (rad) of the envelope the latest call states,
    /// ψ̃ = ψ + W (fix 5 of `pp_itsmc_robust`: the true error stays inside
    /// ψ̃ while the compensated one stays inside ψ), into `out` (n values);
    /// `false`, `out` untouched, for a law that never widens its envelope.
    fn widening_into(&self, _out: &mut [f64]) -> bool {
        false
    }

    /// The signal blocks, each one value per joint, in the order of
    /// [`Self::signal_names`]: `["s"]` for ITSMC, `["s", "pi1", "v", "psi",
    /// "xi", "phi", "alpha1", "alpha2", "alpha3", "alpha4"]` for PP-ITSMC.
    fn signal_blocks(&self) -> &'static [&'static str];

    /// Writes the latest signals (zeros before the first call), in the order of
    /// [`Self::signal_names`].
    fn signals_into(&self, out: &mut [f64]);
}

/// One control step's inputs: the time, the measured state and the reference.
#[derive(Debug, Clone, Copy)]
pub struct StepInputs<'a> {
    /// Time of this call, s.
    pub t: f64,
    /// Measured q.
    pub q: &'a [f64],
    /// Measured q'.
    pub qd: &'a [f64],
    /// Reference q_d.
    pub q_ref: &'a [f64],
    /// Reference q_d'.
    pub qd_ref: &'a [f64],
    /// Reference q_d''.
    pub qdd_ref: &'a [f64],
}

impl StepInputs<'_> {
    /// Checks the inputs for `n` joints and a torque output of `tau_len`:
    /// `t` finite, then each array's length and finiteness, then `tau_len`.
    #[inline]
    pub fn check(&self, n: usize, tau_len: usize) -> Result<()> {
        // The common case in one branch-free pass: every length right and
        // every value finite. Anything else takes the checks below, in their
        // order, for the same error.
        let arrays = [self.q, self.qd, self.q_ref, self.qd_ref, self.qdd_ref];
        if tau_len == n && arrays.iter().all(|a| a.len() == n) {
            let mut finite = self.t.is_finite();
            for a in arrays {
                for x in a {
                    finite &= x.is_finite();
                }
            }
            if finite {
                return Ok(());
            }
        }
        self.check_each(n, tau_len)
    }

    /// [`Self::check`] one input after the other, naming the first bad one.
    #[cold]
    #[inline(never)]
    fn check_each(&self, n: usize, tau_len: usize) -> Result<()> {
        if !self.t.is_finite() {
            return Err(Error::NonFinite {
                name: "t".into(),
                index: 0,
                value: self.t,
            });
        }
        let arrays = [
            ("q", self.q),
            ("qd", self.qd),
            ("q_ref", self.q_ref),
            ("qd_ref", self.qd_ref),
            ("qdd_ref", self.qdd_ref),
        ];
        for (name, a) in arrays {
            check_vector(name, a, n)?;
        }
        if tau_len != n {
            return Err(Error::WrongLength {
                name: "tau".into(),
                expected: n,
                got: tau_len,
            });
        }
        Ok(())
    }
}

/// Elapsed time since the previous call, or an error if time did not advance.
pub(crate) fn elapsed(has_prev: bool, t_prev: f64, t: f64) -> Result<f64> {
    if !has_prev {
        return Ok(0.0);
    }
    let dt = t - t_prev;
    if dt > 0.0 {
        Ok(dt)
    } else {
        Err(Error::TimeNotIncreasing {
            t,
            previous: t_prev,
        })
    }
}

/// Flat signal names of `blocks` for `n` joints: `s` gives `s1..sn`; a block
/// whose name ends in a digit gets an underscore (`pi1` gives `pi1_1..`).
pub fn indexed_blocks(blocks: &[&str], n: usize) -> Vec<String> {
    let mut out = Vec::with_capacity(blocks.len() * n);
    for b in blocks {
        let sep = if b.ends_with(|c: char| c.is_ascii_digit()) {
            "_"
        } else {
            ""
        };
        out.extend((1..=n).map(|i| format!("{b}{sep}{i}")));
    }
    out
}
