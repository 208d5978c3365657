//! The simulation's time grid, for tables computed once and looked up by time.
//!
//! MuJoCo advances `d.time` by `t_{k+1} = t_k + dt` in f64, so after many
//! steps `t_k` is not `k dt`. A [`TimeGrid`] accumulates its times the same
//! way, and [`TimeGrid::index`] finds `k` only when `t` equals `t_k` bit for
//! bit: a table built on the grid then gives, at a hit, exactly the value the
//! wrapped computation gives at `t`, and a miss falls back to computing it.

use crate::error::{rule, Error, Result};

/// Upper bound on a grid's length (a 3-joint reference table of this many
/// steps is about 240 MB).
pub const MAX_STEPS: usize = 10_000_000;

/// The times `t_0 = 0`, `t_{k+1} = t_k + dt`, `k = 0..=steps`.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeGrid {
    dt: f64,
    times: Vec<f64>,
}

impl TimeGrid {
    /// `steps + 1` times of step `dt` (> 0, finite); at most [`MAX_STEPS`] steps.
    pub fn new(dt: f64, steps: usize) -> Result<Self> {
        Self::validate(dt, steps)?;
        let mut times = Vec::with_capacity(steps + 1);
        let mut t = 0.0f64;
        for _ in 0..=steps {
            times.push(t);
            t += dt;
        }
        Ok(TimeGrid { dt, times })
    }

    /// Checks the arguments of [`Self::new`] without building the grid.
    pub fn validate(dt: f64, steps: usize) -> Result<()> {
        rule::positive("dt", dt)?;
        if steps > MAX_STEPS {
            return Err(Error::invalid(
                "steps",
                steps,
                &format!("must be <= {MAX_STEPS}"),
            ));
        }
        Ok(())
    }

    /// The step.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// The grid times.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// `k` such that `t` is `t_k` bit for bit, if any.
    #[inline]
    pub fn index(&self, t: f64) -> Option<usize> {
        // The nearest k by truncating t/dt + 1/2 (no libm `round` call); a
        // negative or NaN t saturates to 0 and then fails the bit comparison
        // unless it is t_0 itself. A k off by one would only cost a miss.
        let k = (t / self.dt + 0.5) as usize;
        match self.times.get(k) {
            Some(tk) if tk.to_bits() == t.to_bits() => Some(k),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_hits_accumulated_times_only() {
        let g = TimeGrid::new(0.001, 5000).unwrap();
        let mut t = 0.0f64;
        for k in 0..=5000 {
            assert_eq!(g.index(t), Some(k));
            assert_eq!(g.index(t + 1e-9), None);
            t += 0.001;
        }
        // past the end, negative, NaN
        assert_eq!(g.index(t), None);
        assert_eq!(g.index(-0.001), None);
        assert_eq!(g.index(f64::NAN), None);
        // k dt need not equal the accumulated t_k: a hit exactly when it does
        let k = 2900;
        let product = k as f64 * 0.001;
        assert_eq!(g.index(product).is_some(), g.times()[k] == product);
    }

    #[test]
    fn refuses_bad_steps_and_dt() {
        assert!(TimeGrid::new(0.0, 10).is_err());
        assert!(TimeGrid::new(f64::NAN, 10).is_err());
        assert!(TimeGrid::new(-1e-3, 10).is_err());
        assert!(TimeGrid::new(1e-3, MAX_STEPS + 1).is_err());
    }
}
