//! The time part of the disturbance, `sum_k A_ik sin(w_ik s_w t)` per joint,
//! tabulated once on the simulation's [`TimeGrid`] and shared.
//!
//! The sines depend on t alone, so a batch of simulations on one grid needs
//! them once per time, not once per simulation and step. A lookup hits only
//! at a grid time (bit for bit), where the table holds exactly what
//! [`Disturbance::time_part_into`] computes; anything else is computed.
//! Tables are memoised process-wide by (disturbance, frequency scale, grid):
//! plants that differ only in masses, amplitudes or friction share one.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, Weak};

use super::disturbance::Disturbance;
use crate::error::Result;
use crate::time_grid::TimeGrid;

/// `sum_k A_ik sin(w_ik s_w t_j)` for every grid time `t_j` and joint `i`.
#[derive(Debug)]
pub struct DisturbanceTable {
    disturbance: Disturbance,
    freq_scale: f64,
    grid: TimeGrid,
    n: usize,
    sums: Vec<f64>,
}

/// What identifies a table: the bits of every number of the disturbance (row
/// lengths included), of the frequency scale and of dt, and the steps.
type Key = Vec<u64>;

fn key(d: &Disturbance, freq_scale: f64, dt: f64, steps: usize) -> Key {
    let mut k = vec![d.amplitudes.len() as u64];
    for (a, w) in d.amplitudes.iter().zip(&d.frequencies) {
        k.push(a.len() as u64);
        k.extend(a.iter().chain(w).map(|x| x.to_bits()));
    }
    k.extend(d.state_gain.iter().map(|x| x.to_bits()));
    k.extend([d.state_exponent, freq_scale, dt].map(f64::to_bits));
    k.push(steps as u64);
    k
}

static SHARED: Mutex<Option<HashMap<Key, Weak<DisturbanceTable>>>> = Mutex::new(None);

impl DisturbanceTable {
    /// Tabulates `disturbance` (already validated for its joints) with
    /// frequency scale `freq_scale` at `steps + 1` grid times of step `dt`.
    pub fn new(disturbance: &Disturbance, freq_scale: f64, dt: f64, steps: usize) -> Result<Self> {
        let grid = TimeGrid::new(dt, steps)?;
        let n = disturbance.state_gain.len();
        let mut sums = vec![0.0; grid.times().len() * n];
        for (row, &t) in sums.chunks_exact_mut(n).zip(grid.times()) {
            disturbance.time_part_into(t, freq_scale, row);
        }
        Ok(DisturbanceTable {
            disturbance: disturbance.clone(),
            freq_scale,
            grid,
            n,
            sums,
        })
    }

    /// The table for these arguments, shared with every live table built
    /// from equal ones (see the module documentation).
    pub fn shared(
        disturbance: &Disturbance,
        freq_scale: f64,
        dt: f64,
        steps: usize,
    ) -> Result<Arc<Self>> {
        let key = key(disturbance, freq_scale, dt, steps);
        let mut guard = SHARED.lock().unwrap_or_else(|e| e.into_inner());
        let map = guard.get_or_insert_with(HashMap::new);
        if let Some(table) = map.get(&key).and_then(Weak::upgrade) {
            return Ok(table);
        }
        let table = Arc::new(Self::new(disturbance, freq_scale, dt, steps)?);
        map.retain(|_, w| w.strong_count() > 0);
        map.insert(key, Arc::downgrade(&table));
        Ok(table)
    }

    /// Whether this table holds the time part of `disturbance` at `freq_scale`.
    pub fn tabulates(&self, disturbance: &Disturbance, freq_scale: f64) -> bool {
        let (a, b) = (&self.disturbance, disturbance);
        let rows = |x: &[Vec<f64>], y: &[Vec<f64>]| {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| bits_equal(p, q))
        };
        self.freq_scale.to_bits() == freq_scale.to_bits()
            && rows(&a.amplitudes, &b.amplitudes)
            && rows(&a.frequencies, &b.frequencies)
            && bits_equal(&a.state_gain, &b.state_gain)
            && a.state_exponent.to_bits() == b.state_exponent.to_bits()
    }

    /// The grid step.
    pub fn dt(&self) -> f64 {
        self.grid.dt()
    }

    /// The time part at `t` if `t` is a grid time.
    #[inline]
    pub fn at(&self, t: f64) -> Option<&[f64]> {
        self.grid
            .index(t)
            .map(|k| &self.sums[k * self.n..(k + 1) * self.n])
    }
}

fn bits_equal(x: &[f64], y: &[f64]) -> bool {
    x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hits_equal_the_computed_time_part_bit_for_bit_and_misses_are_none() {
        let d = Disturbance::paper();
        for freq in [1.0, 0.37, 2.5] {
            let table = DisturbanceTable::new(&d, freq, 0.001, 3000).unwrap();
            let mut t = 0.0f64;
            let mut direct = [0.0; 3];
            for _ in 0..=3000 {
                d.time_part_into(t, freq, &mut direct);
                let row = table.at(t).expect("a grid time");
                for i in 0..3 {
                    assert_eq!(row[i].to_bits(), direct[i].to_bits(), "t = {t}");
                }
                assert!(table.at(t + 1e-9).is_none());
                t += 0.001;
            }
            assert!(table.at(t).is_none(), "past the end");
        }
    }

    #[test]
    fn equal_arguments_share_one_table_and_others_do_not() {
        let d = Disturbance::paper();
        let a = DisturbanceTable::shared(&d, 1.25, 0.001, 100).unwrap();
        let b = DisturbanceTable::shared(&d, 1.25, 0.001, 100).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        let c = DisturbanceTable::shared(&d, 1.5, 0.001, 100).unwrap();
        assert!(!Arc::ptr_eq(&a, &c));
        let mut other = d.clone();
        other.amplitudes[0][0] = 6.5;
        let e = DisturbanceTable::shared(&other, 1.25, 0.001, 100).unwrap();
        assert!(!Arc::ptr_eq(&a, &e));
        assert!(a.tabulates(&d, 1.25) && !a.tabulates(&other, 1.25) && !a.tabulates(&d, 1.5));
        // -0.0 and 0.0 give sums of different signs of zero: not the same table
        let mut signed = d.clone();
        signed.frequencies[2][2] = 0.0;
        let mut negative = signed.clone();
        negative.frequencies[2][2] = -0.0;
        let f = DisturbanceTable::shared(&signed, 1.0, 0.001, 10).unwrap();
        let g = DisturbanceTable::shared(&negative, 1.0, 0.001, 10).unwrap();
        assert!(!Arc::ptr_eq(&f, &g) && !f.tabulates(&negative, 1.0));
        assert!(DisturbanceTable::shared(&d, 1.0, 0.0, 10).is_err());
    }
}
