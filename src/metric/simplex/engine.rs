//! A dense bounded-variable simplex for small LPs `min cᵀx  s.t.  A x = b,  l ≤ x ≤ u`, with an
//! explicit basis inverse and warm starts: the engine's state, its starts and what its phases
//! share.
//!
//! - Variables: the LP's columns, then one artificial per equality row without a slack (the unit
//!   column `e_r`, fixed at 0). The cold basis is the crash basis of [`super::crash`]: activation
//!   columns in the joint rows, artificials and slacks elsewhere.
//! - Only α (column 0) has a cost: phase 2 minimises `−α`, so the duals are
//!   `y = −(row of B⁻¹ at α's position)` and `d = c − Aᵀy`.
//! - [`Engine::run`]: a start whose reduced costs have the optimal signs (after moving boxed
//!   columns to the bound their sign asks for) runs the dual simplex of [`super::dual`] to
//!   primal feasibility; then, and for every other start, the primal simplex of
//!   [`super::primal`] runs to the end. [`super::certificate`] checks what they found.
//! - After each pivot ([`Engine::pivot`], shared by both) the reduced costs are updated from the
//!   pivot row `α_r = e_rᵀ B⁻¹ A` as `d ← d − (d_q/α_rq) α_r`, with the Devex weights.
//! - Per-column state that the pricing loops read (reduced costs, weights, whether a column may
//!   rise or fall) is kept in flat `f64` arrays and the basic variables' values and bounds by
//!   row, so that the loops are branch-free and vectorise.
//! - `B⁻¹` ([`BasisInverse`]) is updated by an eta step per pivot and recomputed every
//!   [`REFACTOR_INTERVAL`] pivots.
//! - The iteration loops and everything they call are inlined into two builds of [`Engine::run`]:
//!   baseline and AVX2 + FMA, chosen once per engine.

use super::inverse::{BasisColumn, BasisInverse};
use super::kernels::has_avx2_fma;
use super::lp::StandardLp;
use crate::metric::layout::ALPHA;

/// Primal feasibility tolerance (bound violations, relative to `1 + |bound|`).
pub(super) const TOL_PRIMAL: f64 = 1e-9;
/// Dual feasibility tolerance on reduced costs.
pub(super) const TOL_DUAL: f64 = 1e-9;
/// Smallest pivot element accepted in the ratio tests.
pub(super) const TOL_PIVOT: f64 = 1e-9;
/// Pivots between two recomputations of `B⁻¹`.
const REFACTOR_INTERVAL: usize = 128;
/// Devex reference weights are reset when one exceeds this.
const DEVEX_RESET: f64 = 1e6;

/// Where a variable is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum At {
    Basic,
    Lower,
    Upper,
    /// A free nonbasic variable, at 0.
    Zero,
}

/// How a run of the simplex ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EngineOutcome {
    /// Optimal; the values are in [`Engine::values`].
    Optimal,
    /// Unbounded; the ray is in [`Engine::ray`].
    Unbounded,
    /// Phase 1 ended with a positive infeasibility.
    Infeasible,
    /// The iteration limit was reached or the basis became singular.
    Failed,
}

/// Counters of the work done.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EngineCounters {
    /// Basis changes.
    pub pivots: usize,
    /// Basis changes made by the dual simplex (included in `pivots`).
    pub dual_pivots: usize,
    /// Bound flips without a basis change.
    pub flips: usize,
    /// Recomputations of `B⁻¹`.
    pub refactorizations: usize,
    /// Starts from the crash basis.
    pub cold_starts: usize,
}

/// A saved basis: which variable is basic in each row, where the others sit, and their values.
#[derive(Debug, Clone, Default)]
pub struct BasisSnapshot {
    basis: Vec<usize>,
    at: Vec<At>,
    x: Vec<f64>,
    alpha_row: Option<usize>,
}

/// A saved basis with its inverse: valid as a start while the LP's data, α's column aside, is
/// unchanged.
#[derive(Debug, Clone, Default)]
pub struct FactoredBasis {
    snapshot: BasisSnapshot,
    inverse: Vec<f64>,
    since_refactor: usize,
}

/// The simplex's reusable workspace: every buffer is allocated once, for one LP shape.
#[derive(Debug, Clone)]
pub struct Engine {
    pub(super) m: usize,
    pub(super) cols: usize,
    pub(super) inverse: BasisInverse,
    since_refactor: usize,
    pub(super) basis: Vec<usize>,
    /// Row of α in the basis, if basic.
    pub(super) alpha_row: Option<usize>,
    /// Status of every variable (LP columns, then artificials).
    pub(super) at: Vec<At>,
    /// Values of the nonbasic variables; the basic ones' are in `xb` (and copied here by
    /// [`Engine::sync_values`]).
    pub(super) x: Vec<f64>,
    /// Bounds of every variable (artificials: 0 and 0).
    pub(super) lo: Vec<f64>,
    pub(super) up: Vec<f64>,
    /// Value and bounds of the basic variable of each row.
    pub(super) xb: Vec<f64>,
    pub(super) lb: Vec<f64>,
    pub(super) ub: Vec<f64>,
    /// 1 where a nonbasic LP column may rise (at its lower bound, or free), else 0.
    pub(super) rise: Vec<f64>,
    /// 1 where a nonbasic LP column may fall (at its upper bound, or free), else 0.
    pub(super) fall: Vec<f64>,
    /// Reduced costs of the LP's columns (of phase 2 while `d_valid`).
    pub(super) d: Vec<f64>,
    pub(super) d_valid: bool,
    /// Pivot row `e_rᵀ B⁻¹ A` over the LP's columns.
    pub(super) pivot_row: Vec<f64>,
    /// `B⁻¹ a_q` of the entering column.
    pub(super) w: Vec<f64>,
    /// A row of `B⁻¹`, or duals.
    pub(super) rho: Vec<f64>,
    /// Phase-1 costs of the basic variables.
    pub(super) cost: Vec<f64>,
    /// An m-vector of scratch space.
    pub(super) work: Vec<f64>,
    /// Pricing scores (and dual ratios) of the LP's columns.
    pub(super) score: Vec<f64>,
    /// Primal ratios of the rows.
    pub(super) ratios: Vec<f64>,
    pub(super) ray: Vec<f64>,
    /// Devex reference weights of the LP's columns.
    pub(super) devex: Vec<f64>,
    /// Dual Devex weights of the rows.
    pub(super) row_weights: Vec<f64>,
    /// Scratch of a refactorisation: each basic variable's new row, the old basis.
    positions: Vec<usize>,
    spare: Vec<usize>,
    /// The basic values are within their bounds (checked since they were last recomputed).
    pub(super) known_feasible: bool,
    /// Run the AVX2 + FMA build.
    avx2: bool,
    /// The LP's data changed since `B⁻¹` was computed (a new candidate of the same shape).
    stale_inverse: bool,
    has_basis: bool,
    /// The crash basis of the current LP data, once computed.
    crash: Option<FactoredBasis>,
    pub(super) counters: EngineCounters,
}

impl Engine {
    /// A workspace for LPs shaped like `lp`.
    pub fn new(lp: &StandardLp) -> Self {
        let m = lp.rows;
        let n = lp.cols + lp.equality_rows;
        let mut engine = Engine {
            m,
            cols: lp.cols,
            inverse: BasisInverse::new(m),
            since_refactor: 0,
            basis: vec![0; m],
            alpha_row: None,
            at: vec![At::Lower; n],
            x: vec![0.0; n],
            lo: vec![0.0; n],
            up: vec![0.0; n],
            xb: vec![0.0; m],
            lb: vec![0.0; m],
            ub: vec![0.0; m],
            rise: vec![0.0; lp.cols],
            fall: vec![0.0; lp.cols],
            d: vec![0.0; lp.cols],
            d_valid: false,
            pivot_row: vec![0.0; lp.cols],
            w: vec![0.0; m],
            rho: vec![0.0; m],
            cost: vec![0.0; m],
            work: vec![0.0; m],
            score: vec![0.0; lp.cols],
            ratios: vec![0.0; m],
            ray: vec![0.0; n],
            devex: vec![1.0; lp.cols],
            row_weights: vec![1.0; m],
            positions: vec![0; m],
            spare: vec![0; m],
            known_feasible: false,
            avx2: has_avx2_fma(),
            stale_inverse: false,
            has_basis: false,
            crash: None,
            counters: EngineCounters::default(),
        };
        engine.copy_bounds(lp);
        engine
    }

    fn copy_bounds(&mut self, lp: &StandardLp) {
        self.lo[..self.cols].copy_from_slice(&lp.lower);
        self.up[..self.cols].copy_from_slice(&lp.upper);
    }

    /// Keeps the basis for an LP of the same shape whose data changed (a neighbouring grasp):
    /// nonbasic variables move to their (possibly new) bounds and the next warm start
    /// recomputes `B⁻¹`.
    pub fn data_changed(&mut self, lp: &StandardLp) {
        self.copy_bounds(lp);
        self.stale_inverse = true;
        self.crash = None;
        for j in 0..self.cols {
            let (l, u) = (self.lo[j], self.up[j]);
            let (at, v) = match self.at[j] {
                At::Basic => continue,
                At::Upper if u.is_finite() => (At::Upper, u),
                _ if l.is_finite() => (At::Lower, l),
                _ if u.is_finite() => (At::Upper, u),
                _ => (At::Zero, 0.0),
            };
            self.x[j] = v;
            self.set_nonbasic(j, at);
        }
    }

    /// Copies the current basis into `snapshot` (reusing its vectors).
    pub fn save_basis(&self, snapshot: &mut BasisSnapshot) {
        snapshot.basis.clone_from(&self.basis);
        snapshot.at.clone_from(&self.at);
        snapshot.x.clone_from(&self.x);
        snapshot.alpha_row = self.alpha_row;
    }

    /// Copies the current basis and its inverse into `saved` (reusing its vectors).
    pub fn save_factored(&self, saved: &mut FactoredBasis) {
        self.save_basis(&mut saved.snapshot);
        saved.inverse.clear();
        saved.inverse.extend_from_slice(self.inverse.entries());
        saved.since_refactor = self.since_refactor;
    }

    fn load_snapshot(&mut self, snapshot: &BasisSnapshot) {
        self.basis.clone_from(&snapshot.basis);
        self.at.clone_from(&snapshot.at);
        self.x.clone_from(&snapshot.x);
        self.alpha_row = snapshot.alpha_row;
        self.has_basis = true;
        for j in 0..self.cols {
            self.set_nonbasic(j, self.at[j]);
        }
        for r in 0..self.m {
            let j = self.basis[r];
            self.set_basic(r, j, self.x[j]);
        }
        self.devex.iter_mut().for_each(|g| *g = 1.0);
        self.row_weights.iter_mut().for_each(|g| *g = 1.0);
        self.d_valid = false;
        self.known_feasible = false;
    }

    /// Takes up a saved basis (of an LP of this shape, maybe with other data) as the next warm
    /// start; `B⁻¹` is recomputed then.
    pub fn restore_basis(&mut self, snapshot: &BasisSnapshot, lp: &StandardLp) {
        self.load_snapshot(snapshot);
        self.data_changed(lp);
    }

    /// Takes up a basis saved with its inverse for the current LP data as the next warm start.
    pub fn restore_factored(&mut self, saved: &FactoredBasis) {
        self.load_snapshot(&saved.snapshot);
        self.inverse.set_entries(&saved.inverse);
        self.since_refactor = saved.since_refactor;
        self.stale_inverse = false;
    }

    /// Forgets the basis: the next start is cold.
    pub fn forget_basis(&mut self) {
        self.has_basis = false;
    }

    /// Whether a basis is kept from an earlier solve.
    pub fn has_basis(&self) -> bool {
        self.has_basis
    }

    /// Counters since creation.
    pub fn counters(&self) -> EngineCounters {
        self.counters
    }

    /// Values of the LP's columns at the last optimum.
    pub fn values(&self) -> &[f64] {
        &self.x[..self.cols]
    }

    /// The LP columns' part of the last unbounded ray.
    pub fn ray(&self) -> &[f64] {
        &self.ray[..self.cols]
    }

    /// The duals of the six wrench rows, `y_w = −(row of B⁻¹ at α)[0..6]`, when α is basic. At
    /// an optimum for direction `s` they satisfy `y_w·s = 1`.
    pub fn wrench_duals(&self) -> Option<[f64; 6]> {
        let r = self.alpha_row?;
        let m = self.m;
        let entries = self.inverse.entries();
        Some(std::array::from_fn(|c| -entries[c * m + r]))
    }

    /// Marks nonbasic LP column `j` as sitting `at` (its value already set), and what pricing
    /// may do with it.
    #[inline(always)]
    pub(super) fn set_nonbasic(&mut self, j: usize, at: At) {
        self.at[j] = at;
        if j < self.cols {
            let movable = self.lo[j] != self.up[j];
            let (rise, fall) = match at {
                At::Lower => (movable, false),
                At::Upper => (false, movable),
                At::Zero => (true, true),
                At::Basic => (false, false),
            };
            self.rise[j] = f64::from(u8::from(rise));
            self.fall[j] = f64::from(u8::from(fall));
        }
    }

    /// Makes `j` the basic variable of row `r` with value `value`.
    #[inline(always)]
    pub(super) fn set_basic(&mut self, r: usize, j: usize, value: f64) {
        self.basis[r] = j;
        self.set_nonbasic(j, At::Basic);
        self.xb[r] = value;
        self.lb[r] = self.lo[j];
        self.ub[r] = self.up[j];
        if j == ALPHA {
            self.alpha_row = Some(r);
        }
    }

    /// Copies the basic values into `x`.
    fn sync_values(&mut self) {
        for r in 0..self.m {
            self.x[self.basis[r]] = self.xb[r];
        }
    }

    /// `w = B⁻¹ a_j`.
    #[inline(always)]
    pub(super) fn ftran(&mut self, lp: &StandardLp, j: usize) {
        if j < self.cols {
            let (rows, vals) = lp.column(j);
            self.inverse.ftran(rows, vals, &mut self.w);
        } else {
            self.w.copy_from_slice(self.inverse.column(j - self.cols));
        }
    }

    /// Recomputes `B⁻¹` from the basis, which may reorder the basic variables among the rows
    /// (their values are then stale until [`Engine::compute_basic_values`]). Returns false if the
    /// basis is numerically singular.
    #[inline(always)]
    fn refactor(&mut self, lp: &StandardLp) -> bool {
        self.counters.refactorizations += 1;
        self.since_refactor = 0;
        self.d_valid = false;
        let (basis, cols) = (&self.basis, self.cols);
        let ok = self.inverse.invert(
            |i| {
                let j = basis[i];
                if j < cols {
                    let (rows, vals) = lp.column(j);
                    BasisColumn::Sparse(rows, vals)
                } else {
                    BasisColumn::Unit(j - cols)
                }
            },
            &mut self.positions,
        );
        if !ok {
            return false;
        }
        self.spare.copy_from_slice(&self.basis);
        self.alpha_row = None;
        for i in 0..self.m {
            let (r, j) = (self.positions[i], self.spare[i]);
            self.set_basic(r, j, 0.0);
        }
        self.row_weights.iter_mut().for_each(|g| *g = 1.0);
        true
    }

    /// `x_B = B⁻¹ (b − N x_N)`.
    #[inline(always)]
    pub(super) fn compute_basic_values(&mut self, lp: &StandardLp) {
        self.known_feasible = false;
        self.work.copy_from_slice(&lp.b);
        for j in 0..self.cols {
            let xj = self.x[j];
            if xj != 0.0 && self.at[j] != At::Basic {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    self.work[r] -= v * xj;
                }
            }
        }
        self.inverse.ftran_dense(&self.work, &mut self.xb);
    }

    /// Starts from the crash basis of [`super::crash`] (computed once per LP data), every
    /// nonbasic variable at its bound nearest 0 (free ones at 0).
    pub fn cold_start(&mut self, lp: &StandardLp) {
        self.counters.cold_starts += 1;
        if self.crash.is_none() {
            self.build_crash(lp);
        }
        if let Some(crash) = self.crash.take() {
            self.restore_factored(&crash);
            self.crash = Some(crash);
        }
    }

    /// Where a nonbasic variable starts cold: at its bound nearest 0 (free ones at 0).
    fn cold_place(&self, j: usize) -> (At, f64) {
        let (l, u) = (self.lo[j], self.up[j]);
        if l.is_finite() && (l.abs() <= u.abs() || !u.is_finite()) {
            (At::Lower, l)
        } else if u.is_finite() {
            (At::Upper, u)
        } else {
            (At::Zero, 0.0)
        }
    }

    /// The unit column of row `r`: its artificial (equality rows) or its slack.
    fn unit_column(&self, lp: &StandardLp, r: usize) -> usize {
        if r < lp.equality_rows {
            self.cols + r
        } else {
            lp.cols - (self.m - lp.equality_rows) + (r - lp.equality_rows)
        }
    }

    /// Sets up the crash basis and keeps it (with its inverse and basic values) in `crash`.
    fn build_crash(&mut self, lp: &StandardLp) {
        for j in 0..self.cols + lp.equality_rows {
            let (at, v) = self.cold_place(j);
            self.x[j] = v;
            self.set_nonbasic(j, at);
        }
        self.alpha_row = None;
        for r in 0..self.m {
            self.set_basic(r, self.unit_column(lp, r), 0.0);
        }
        let crashed = super::crash::activation_columns(lp, &self.lo, &self.up);
        for &(r, j) in &crashed {
            self.set_nonbasic(self.basis[r], At::Lower);
            self.set_basic(r, j, 0.0);
        }
        self.inverse.set_identity();
        if !crashed.is_empty() && !self.refactor(lp) {
            // A singular crash (not expected: its pivots are chosen by size) falls back to the
            // basis of unit columns.
            for &(r, j) in &crashed {
                let (at, _) = self.cold_place(j);
                self.set_nonbasic(j, at);
                self.set_basic(r, self.unit_column(lp, r), 0.0);
            }
            self.inverse.set_identity();
        }
        self.since_refactor = 0;
        self.has_basis = true;
        self.compute_basic_values(lp);
        self.sync_values();
        let mut crash = FactoredBasis::default();
        self.save_factored(&mut crash);
        self.crash = Some(crash);
    }

    /// Prepares a warm start after the α column of `lp` changed: the basis is kept, `B⁻¹` is
    /// updated for the new column (or recomputed, or the start is cold if that fails), and the
    /// basic values are recomputed.
    pub fn warm_start(&mut self, lp: &StandardLp) {
        if !self.has_basis {
            return self.cold_start(lp);
        }
        self.d_valid = false;
        if self.stale_inverse {
            self.stale_inverse = false;
            if !self.refactor(lp) {
                return self.cold_start(lp);
            }
        } else if let Some(r) = self.alpha_row {
            self.ftran(lp, ALPHA);
            let wmax = self.w.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            if self.w[r].abs() > 1e-7 * wmax.max(1.0) {
                self.inverse.eta_update(r, &self.w);
                self.since_refactor += 1;
            } else if !self.refactor(lp) {
                return self.cold_start(lp);
            }
        }
        self.compute_basic_values(lp);
    }

    /// Recomputes the reduced costs `d = c − Aᵀ y` from the duals of the current phase.
    #[inline(always)]
    pub(super) fn price_from_scratch(&mut self, lp: &StandardLp, phase1: bool) {
        if phase1 {
            self.inverse.btran(&self.cost, &mut self.rho);
        } else if let Some(r) = self.alpha_row {
            self.inverse.row(r, &mut self.rho);
            self.rho.iter_mut().for_each(|v| *v = -*v);
        } else {
            self.rho.iter_mut().for_each(|v| *v = 0.0);
        }
        lp.transposed_product(&self.rho, &mut self.d);
        self.d.iter_mut().for_each(|v| *v = -*v);
        if !phase1 {
            self.d[ALPHA] -= 1.0;
        }
        self.d_valid = !phase1;
    }

    /// Runs the simplex from the current basis (after [`Engine::cold_start`] or
    /// [`Engine::warm_start`]) to the end, at most `max_iterations` steps.
    pub fn run(&mut self, lp: &StandardLp, max_iterations: usize) -> EngineOutcome {
        #[cfg(target_arch = "x86_64")]
        if self.avx2 {
            // SAFETY: `avx2` is set only where the processor has AVX2 and FMA.
            return unsafe { self.run_avx2(lp, max_iterations) };
        }
        self.run_body(lp, max_iterations)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn run_avx2(&mut self, lp: &StandardLp, max_iterations: usize) -> EngineOutcome {
        self.run_body(lp, max_iterations)
    }

    #[inline(always)]
    fn run_body(&mut self, lp: &StandardLp, max_iterations: usize) -> EngineOutcome {
        let mut iterations = 0;
        if self.dual_feasible_start(lp) {
            let limit = max_iterations.min(4 * self.m + 50);
            self.dual_phase(lp, limit, &mut iterations);
        }
        let outcome = self.primal(lp, max_iterations, &mut iterations);
        self.end(outcome)
    }

    fn end(&mut self, outcome: EngineOutcome) -> EngineOutcome {
        self.sync_values();
        outcome
    }

    /// Recomputes `B⁻¹` and the basic values when due; false if the basis became singular.
    #[inline(always)]
    pub(super) fn refactor_if_due(&mut self, lp: &StandardLp) -> bool {
        if self.since_refactor < REFACTOR_INTERVAL {
            return true;
        }
        if !self.refactor(lp) {
            return false;
        }
        self.compute_basic_values(lp);
        true
    }

    /// The pivot row `α_r = e_rᵀ B⁻¹ A` over the LP's columns, into `pivot_row`.
    #[inline(always)]
    pub(super) fn compute_pivot_row(&mut self, lp: &StandardLp, r: usize) {
        self.inverse.row(r, &mut self.rho);
        lp.transposed_product(&self.rho, &mut self.pivot_row);
    }

    /// `q` enters at row `r` with value `entering_value`; the leaving variable goes to `value`,
    /// sitting `at`. Needs the pivot row (in `pivot_row`) and `w = B⁻¹ a_q`, both for the
    /// current basis.
    ///
    /// Devex weights and reduced costs follow from the pivot row (pivot `α_rq = w_r`):
    /// `γ_j ← max(γ_j, (α_rj/α_rq)² γ_q)`, `γ_out = max(γ_q/α_rq², 1)` and
    /// `d ← d − (d_q/α_rq) α_r` (so `d_q = 0` and `d_out = −d_q/α_rq`). The loop runs over every
    /// column: a basic column's entries are never read before it leaves, when they are set.
    #[inline(always)]
    pub(super) fn pivot(&mut self, q: usize, r: usize, entering_value: f64, value: f64, at: At) {
        let out = self.basis[r];
        let pivot = self.w[r];
        let gq = self.devex[q];
        let theta = self.d[q] / pivot;
        let inv_pivot = 1.0 / pivot;
        let mut reset = false;
        let columns = self.pivot_row.iter().zip(&mut self.devex).zip(&mut self.d);
        for ((&arj, g), d) in columns {
            let ratio = arj * inv_pivot;
            let candidate = ratio * ratio * gq;
            *g = if candidate > *g { candidate } else { *g };
            reset |= candidate > DEVEX_RESET;
            *d -= theta * arj;
        }
        if out < self.cols {
            self.devex[out] = (gq / (pivot * pivot)).max(1.0);
            self.d[out] = -theta;
        }
        self.d[q] = 0.0;
        if reset {
            self.devex.iter_mut().for_each(|g| *g = 1.0);
        }
        self.x[out] = value;
        self.set_nonbasic(out, at);
        if out == ALPHA {
            self.alpha_row = None;
        }
        self.set_basic(r, q, entering_value);
        self.inverse.eta_update(r, &self.w);
        self.since_refactor += 1;
        self.counters.pivots += 1;
    }

    /// Recomputes `B⁻¹` and the basic values (after a failed residual check).
    pub fn refresh(&mut self, lp: &StandardLp) -> bool {
        if self.refactor(lp) {
            self.compute_basic_values(lp);
            true
        } else {
            false
        }
    }
}
