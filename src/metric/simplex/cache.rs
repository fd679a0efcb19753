//! Recent optimal bases of one grasp, kept with their inverses as starts for later directions.
//!
//! The dual LP of a direction `s` is `min g(y, z)  s.t.  (y, z) ∈ K,  y·s = 1`, with `y` the
//! wrench-row duals, `z` the others, `K` the cone of duals whose reduced costs have the optimal
//! signs (independent of `s`) and `g` positively homogeneous (a sum of bound terms). The optimal
//! basis of an earlier direction `s_k`, with duals `(y_k, z_k)` and optimum `α_k = g(y_k, z_k)`,
//! is therefore dual feasible for every `s` with `y_k·s > 0` once scaled by `1/(y_k·s)`, and
//! its dual objective there, `α_k / (y_k·s)`, bounds `α(s)` from above. The best start is the
//! basis whose bound is lowest: the one closest to optimal in the dual, which the dual simplex
//! then finishes.
//!
//! Entries are valid only for the LP data they were saved for (α's column aside); the cache is
//! cleared when the grasp changes. It holds up to [`CAPACITY`] entries, fewer when `B⁻¹` is large
//! (at most [`BUDGET`] stored numbers in all). More entries give closer starts: on the 8-contact
//! benchmark hands a direction after many others takes 19.9, 14.4, 11.1, 9.1, 7.5 and 6.5 pivots
//! with 4, 8, 16, 32, 64 and 128 entries (CPU time 33.7, 26.8, 21.7, 19.1, 17.0, 16.1 µs).

use super::engine::{Engine, FactoredBasis};
use nalgebra::Vector6;

/// Most bases kept.
const CAPACITY: usize = 64;
/// Most numbers kept in the inverses, in all (4 MB).
const BUDGET: usize = 1 << 19;

#[derive(Debug, Clone, Default)]
struct Entry {
    basis: FactoredBasis,
    duals: Vector6<f64>,
    /// `10⁻⁹ ‖y‖`: the least `y·s` for which the entry counts as dual feasible.
    threshold: f64,
    alpha: f64,
}

/// The recent optimal bases of one grasp (a ring).
#[derive(Debug, Clone)]
pub struct OptimumCache {
    /// The first `filled` are valid; the others keep their vectors for reuse.
    entries: Vec<Entry>,
    filled: usize,
    capacity: usize,
    next: usize,
    /// The entry equal to the engine's current basis (saved from it, no pivot since).
    current: Option<usize>,
}

impl OptimumCache {
    /// An empty cache for bases of `rows` rows.
    pub fn new(rows: usize) -> Self {
        OptimumCache {
            entries: Vec::new(),
            filled: 0,
            capacity: CAPACITY.min(BUDGET / (rows * rows).max(1)),
            next: 0,
            current: None,
        }
    }

    /// Forgets every basis (the grasp changed).
    pub fn clear(&mut self) {
        self.filled = 0;
        self.next = 0;
        self.current = None;
    }

    /// Keeps the engine's optimal basis, of optimum `alpha`; it is the engine's current basis.
    pub fn store(&mut self, engine: &Engine, alpha: f64) {
        let Some(duals) = engine.wrench_duals() else {
            return;
        };
        if self.capacity == 0 {
            return;
        }
        let k = self.next;
        if k == self.entries.len() {
            self.entries.push(Entry::default());
        }
        let entry = &mut self.entries[k];
        engine.save_factored(&mut entry.basis);
        entry.duals = Vector6::from(duals);
        entry.threshold = 1e-9 * entry.duals.norm();
        entry.alpha = alpha;
        self.current = Some(k);
        self.next = (k + 1) % self.capacity;
        self.filled = self.filled.max(k + 1);
    }

    /// Sets up the engine to start direction `s` from the kept basis of lowest dual bound
    /// `α_k / (y_k·s)` among those with `y_k·s > 0`; leaves its current basis if that is the
    /// best or no kept basis qualifies. The engine's basis is no longer a kept one afterwards
    /// (the solve moves it).
    pub fn start(&mut self, engine: &mut Engine, s: &Vector6<f64>) {
        let mut best: Option<(usize, f64)> = None;
        for (k, e) in self.entries[..self.filled].iter().enumerate() {
            let ys = e.duals.dot(s);
            if ys <= e.threshold {
                continue;
            }
            let bound = e.alpha / ys;
            if best.is_none_or(|(_, b)| bound < b) {
                best = Some((k, bound));
            }
        }
        if let Some((k, _)) = best {
            if self.current != Some(k) {
                engine.restore_factored(&self.entries[k].basis);
            }
        }
        self.current = None;
    }
}
