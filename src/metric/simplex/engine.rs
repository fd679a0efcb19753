//! A dense bounded-variable primal simplex for small LPs `min cᵀx  s.t.  A x = b,  l ≤ x ≤ u`,
//! with an explicit basis inverse, a composite phase 1 that starts from any basis, and warm
//! starts.
//!
//! - Variables: the LP's columns, then one artificial per equality row without a slack (the unit
//!   column `e_r`, fixed at 0). The cold basis is those artificials and the slacks.
//! - Phase 1 minimises the sum of bound violations of the basic variables (cost −1 for a
//!   variable below its lower bound, +1 above its upper bound, recomputed every iteration), so a
//!   warm basis that is infeasible for a new direction is repaired where it stands.
//! - Phase 2 minimises `−α` (column 0). Only α has a cost, so the duals are `y = −(row of B⁻¹ at
//!   α's position)`; reduced costs `d = c − Aᵀy` are then updated from the pivot row
//!   `α_r = e_rᵀ B⁻¹ A` as `d ← d − (d_q/α_rq) α_r`, which the Devex weights need anyway.
//! - Devex pricing (largest `d_j²/γ_j`); Harris' two-pass ratio test with bound flips; after a
//!   long run of degenerate pivots, Bland's smallest-index rule until progress resumes
//!   (anti-cycling).
//! - `B⁻¹` (column-major) is updated by an eta step per pivot and recomputed by Gauss–Jordan
//!   elimination with partial pivoting every [`REFACTOR_INTERVAL`] pivots.
//! - The iteration loop and everything it calls are inlined into two builds of [`Engine::run`]:
//!   baseline and AVX2 + FMA, chosen once per engine.

use super::kernels::{axpy, dot, has_avx2_fma};
use super::lp::StandardLp;
use crate::metric::layout::ALPHA;

/// Primal feasibility tolerance (bound violations, relative to `1 + |bound|`).
const TOL_PRIMAL: f64 = 1e-9;
/// Dual feasibility tolerance on reduced costs.
const TOL_DUAL: f64 = 1e-9;
/// Smallest pivot element accepted in the ratio test.
const TOL_PIVOT: f64 = 1e-9;
/// Pivots between two recomputations of `B⁻¹`.
const REFACTOR_INTERVAL: usize = 128;
/// Devex reference weights are reset when one exceeds this.
const DEVEX_RESET: f64 = 1e6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum At {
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
    /// Bound flips of the entering variable (no basis change).
    pub flips: usize,
    /// Recomputations of `B⁻¹`.
    pub refactorizations: usize,
    /// Starts from the slack/artificial basis.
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

/// A blocking basic variable found by the ratio test.
#[derive(Debug, Clone, Copy)]
struct Block {
    row: usize,
    step: f64,
    rate: f64,
    to_upper: bool,
}

/// The simplex's reusable workspace: every buffer is allocated once, for one LP shape.
#[derive(Debug, Clone)]
pub struct Engine {
    m: usize,
    cols: usize,
    /// `B⁻¹`, column-major: element (i, c) at `c * m + i`.
    binv: Vec<f64>,
    basis: Vec<usize>,
    /// Row of α in the basis, if basic.
    alpha_row: Option<usize>,
    at: Vec<At>,
    x: Vec<f64>,
    /// Reduced costs of the LP's columns (valid in phase 2 while `d_valid`).
    d: Vec<f64>,
    d_valid: bool,
    /// Pivot row `e_rᵀ B⁻¹ A` over the LP's columns.
    pivot_row: Vec<f64>,
    w: Vec<f64>,
    y: Vec<f64>,
    cost: Vec<f64>,
    work: Vec<f64>,
    ray: Vec<f64>,
    /// Devex reference weights of the LP's columns.
    devex: Vec<f64>,
    /// Whether each LP column can move (its bounds differ).
    movable: Vec<bool>,
    /// Ratio-test candidates of the current iteration.
    blocks: Vec<Block>,
    /// The basic values are within their bounds (checked since they were last recomputed).
    known_feasible: bool,
    /// Run the AVX2 + FMA build.
    avx2: bool,
    /// The LP's data changed since `B⁻¹` was computed (a new candidate of the same shape).
    stale_inverse: bool,
    since_refactor: usize,
    has_basis: bool,
    counters: EngineCounters,
}

impl Engine {
    /// A workspace for LPs shaped like `lp`.
    pub fn new(lp: &StandardLp) -> Self {
        let m = lp.rows;
        let n = lp.cols + lp.equality_rows;
        Engine {
            m,
            cols: lp.cols,
            binv: vec![0.0; m * m],
            basis: vec![0; m],
            alpha_row: None,
            at: vec![At::Lower; n],
            x: vec![0.0; n],
            d: vec![0.0; lp.cols],
            d_valid: false,
            pivot_row: vec![0.0; lp.cols],
            w: vec![0.0; m],
            y: vec![0.0; m],
            cost: vec![0.0; m],
            work: vec![0.0; 2 * m * m],
            ray: vec![0.0; n],
            devex: vec![1.0; lp.cols],
            movable: (0..lp.cols).map(|j| lp.lower[j] != lp.upper[j]).collect(),
            blocks: Vec::with_capacity(m),
            known_feasible: false,
            avx2: has_avx2_fma(),
            stale_inverse: false,
            since_refactor: 0,
            has_basis: false,
            counters: EngineCounters::default(),
        }
    }

    /// Keeps the basis for an LP of the same shape whose data changed (a neighbouring grasp):
    /// nonbasic variables move to their (possibly new) bounds and the next warm start
    /// recomputes `B⁻¹`.
    pub fn data_changed(&mut self, lp: &StandardLp) {
        self.stale_inverse = true;
        for j in 0..self.cols {
            let (l, u) = (lp.lower[j], lp.upper[j]);
            let (at, v) = match self.at[j] {
                At::Basic => continue,
                At::Upper if u.is_finite() => (At::Upper, u),
                _ if l.is_finite() => (At::Lower, l),
                _ if u.is_finite() => (At::Upper, u),
                _ => (At::Zero, 0.0),
            };
            self.at[j] = at;
            self.x[j] = v;
        }
        self.movable = (0..lp.cols).map(|j| lp.lower[j] != lp.upper[j]).collect();
    }

    /// Copies the current basis into `snapshot` (reusing its vectors).
    pub fn save_basis(&self, snapshot: &mut BasisSnapshot) {
        snapshot.basis.clone_from(&self.basis);
        snapshot.at.clone_from(&self.at);
        snapshot.x.clone_from(&self.x);
        snapshot.alpha_row = self.alpha_row;
    }

    /// Takes up a saved basis (of an LP of this shape, maybe with other data) as the next warm
    /// start; `B⁻¹` is recomputed then.
    pub fn restore_basis(&mut self, snapshot: &BasisSnapshot, lp: &StandardLp) {
        self.basis.clone_from(&snapshot.basis);
        self.at.clone_from(&snapshot.at);
        self.x.clone_from(&snapshot.x);
        self.alpha_row = snapshot.alpha_row;
        self.has_basis = true;
        self.data_changed(lp);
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

    #[inline(always)]
    fn bounds(&self, lp: &StandardLp, j: usize) -> (f64, f64) {
        if j < self.cols {
            (lp.lower[j], lp.upper[j])
        } else {
            (0.0, 0.0)
        }
    }

    #[inline(always)]
    fn set_basic(&mut self, row: usize, j: usize) {
        self.basis[row] = j;
        self.at[j] = At::Basic;
        if j == ALPHA {
            self.alpha_row = Some(row);
        }
    }

    /// `w = B⁻¹ a_j`.
    #[inline(always)]
    fn ftran(&mut self, lp: &StandardLp, j: usize) {
        let m = self.m;
        self.w.iter_mut().for_each(|v| *v = 0.0);
        if j < self.cols {
            let (rows, vals) = lp.column(j);
            for (&r, &v) in rows.iter().zip(vals) {
                axpy(v, &self.binv[r * m..(r + 1) * m], &mut self.w);
            }
        } else {
            let r = j - self.cols;
            self.w.copy_from_slice(&self.binv[r * m..(r + 1) * m]);
        }
    }

    /// Replaces the basis column at row `r` by the column whose `B⁻¹`-image is in `w`:
    /// `B⁻¹ ← E B⁻¹` with `E` the identity whose column r is `(−w_i / w_r, …, 1 / w_r, …)`.
    #[inline(always)]
    fn eta_update(&mut self, r: usize) {
        let m = self.m;
        let inv = 1.0 / self.w[r];
        for col in self.binv.chunks_exact_mut(m) {
            let f = col[r] * inv;
            if f != 0.0 {
                axpy(-f, &self.w, col);
            }
            col[r] = f;
        }
        self.since_refactor += 1;
    }

    /// Recomputes `B⁻¹` from the basis by Gauss–Jordan elimination with partial pivoting.
    /// Returns false if the basis is numerically singular.
    #[inline(always)]
    fn refactor(&mut self, lp: &StandardLp) -> bool {
        let m = self.m;
        self.counters.refactorizations += 1;
        self.since_refactor = 0;
        self.d_valid = false;
        // work[..m*m]: [B | I] eliminated in place, row-major, B in the first block.
        let (b, inv) = self.work.split_at_mut(m * m);
        inv.iter_mut().for_each(|v| *v = 0.0);
        b.iter_mut().for_each(|v| *v = 0.0);
        for (i, &j) in self.basis.iter().enumerate() {
            if j < self.cols {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    b[r * m + i] = v;
                }
            } else {
                b[(j - self.cols) * m + i] = 1.0;
            }
            inv[i * m + i] = 1.0;
        }
        let scale = b.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
        for k in 0..m {
            let p = (k..m)
                .max_by(|&a, &c| b[a * m + k].abs().total_cmp(&b[c * m + k].abs()))
                .unwrap_or(k);
            let pivot = b[p * m + k];
            if pivot.abs() <= 1e-12 * scale {
                return false;
            }
            if p != k {
                for c in 0..m {
                    b.swap(k * m + c, p * m + c);
                    inv.swap(k * m + c, p * m + c);
                }
            }
            let d = 1.0 / pivot;
            b[k * m..(k + 1) * m].iter_mut().for_each(|v| *v *= d);
            inv[k * m..(k + 1) * m].iter_mut().for_each(|v| *v *= d);
            for r in 0..m {
                let f = b[r * m + k];
                if r == k || f == 0.0 {
                    continue;
                }
                let (lo, hi) = (r.min(k), r.max(k));
                for block in [&mut *b, &mut *inv] {
                    let (head, tail) = block.split_at_mut(hi * m);
                    let (target, source) = if r < k {
                        (&mut head[lo * m..(lo + 1) * m], &tail[..m])
                    } else {
                        (&mut tail[..m], &head[lo * m..(lo + 1) * m])
                    };
                    axpy(-f, source, target);
                }
            }
        }
        // inv is B⁻¹ row-major; store it column-major.
        for i in 0..m {
            for c in 0..m {
                self.binv[c * m + i] = inv[i * m + c];
            }
        }
        true
    }

    /// `x_B = B⁻¹ (b − N x_N)`.
    #[inline(always)]
    fn compute_basic_values(&mut self, lp: &StandardLp) {
        let m = self.m;
        self.known_feasible = false;
        self.work[..m].copy_from_slice(&lp.b);
        for j in 0..self.cols {
            let xj = self.x[j];
            if xj != 0.0 && self.at[j] != At::Basic {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    self.work[r] -= v * xj;
                }
            }
        }
        for i in 0..m {
            self.x[self.basis[i]] = 0.0;
        }
        for c in 0..m {
            let v = self.work[c];
            if v != 0.0 {
                for i in 0..m {
                    self.x[self.basis[i]] += self.binv[c * m + i] * v;
                }
            }
        }
    }

    /// Starts from the basis of artificials (equality rows) and slacks (inequality rows), every
    /// other variable at its bound nearest 0 (free ones at 0).
    pub fn cold_start(&mut self, lp: &StandardLp) {
        self.counters.cold_starts += 1;
        let m = self.m;
        for j in 0..self.cols {
            let (l, u) = (lp.lower[j], lp.upper[j]);
            let (at, v) = if l.is_finite() && (l.abs() <= u.abs() || !u.is_finite()) {
                (At::Lower, l)
            } else if u.is_finite() {
                (At::Upper, u)
            } else {
                (At::Zero, 0.0)
            };
            self.at[j] = at;
            self.x[j] = v;
        }
        for j in self.cols..self.cols + lp.equality_rows {
            self.at[j] = At::Lower;
            self.x[j] = 0.0;
        }
        self.alpha_row = None;
        let slack0 = lp.cols - (m - lp.equality_rows);
        for r in 0..m {
            let j = if r < lp.equality_rows {
                self.cols + r
            } else {
                slack0 + r - lp.equality_rows
            };
            self.set_basic(r, j);
        }
        self.binv.iter_mut().for_each(|v| *v = 0.0);
        for r in 0..m {
            self.binv[r * m + r] = 1.0;
        }
        self.devex.iter_mut().for_each(|g| *g = 1.0);
        self.since_refactor = 0;
        self.d_valid = false;
        self.has_basis = true;
        self.compute_basic_values(lp);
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
                self.eta_update(r);
            } else if !self.refactor(lp) {
                return self.cold_start(lp);
            }
        }
        self.compute_basic_values(lp);
    }

    /// Phase-1 costs of the basic variables (into `self.cost`); true if any is infeasible.
    #[inline(always)]
    fn phase_one_costs(&mut self, lp: &StandardLp) -> bool {
        let mut any = false;
        for i in 0..self.m {
            let j = self.basis[i];
            let (l, u) = self.bounds(lp, j);
            let xj = self.x[j];
            self.cost[i] = if xj < l - TOL_PRIMAL * (1.0 + l.abs()) {
                any = true;
                -1.0
            } else if xj > u + TOL_PRIMAL * (1.0 + u.abs()) {
                any = true;
                1.0
            } else {
                0.0
            };
        }
        any
    }

    /// Recomputes the reduced costs `d = c − Aᵀ y` from the duals of the current phase.
    #[inline(always)]
    fn price_from_scratch(&mut self, lp: &StandardLp, phase1: bool) {
        let m = self.m;
        if phase1 {
            for c in 0..m {
                self.y[c] = dot(&self.binv[c * m..(c + 1) * m], &self.cost);
            }
        } else if let Some(r) = self.alpha_row {
            for c in 0..m {
                self.y[c] = -self.binv[c * m + r];
            }
        } else {
            self.y.iter_mut().for_each(|v| *v = 0.0);
        }
        lp.transposed_product(&self.y, &mut self.d);
        self.d.iter_mut().for_each(|v| *v = -*v);
        if !phase1 {
            self.d[ALPHA] -= 1.0;
        }
        self.d_valid = !phase1;
    }

    /// The entering column and its direction of motion, by Devex (or, in `bland` mode, the
    /// first eligible column).
    #[inline(always)]
    fn choose_entering(&self, bland: bool) -> Option<(usize, f64)> {
        let mut entering = None;
        let mut best = 0.0;
        let columns = self.at[..self.cols]
            .iter()
            .zip(&self.movable)
            .zip(&self.d)
            .zip(&self.devex);
        for (j, (((&at, &movable), &d), &g)) in columns.enumerate() {
            let dir = match at {
                At::Lower if d < -TOL_DUAL => 1.0,
                At::Upper if d > TOL_DUAL => -1.0,
                At::Zero if d.abs() > TOL_DUAL => -d.signum(),
                _ => continue,
            };
            if !movable {
                continue;
            }
            if bland {
                return Some((j, dir));
            }
            let score = d * d / g;
            if score > best {
                best = score;
                entering = Some((j, dir));
            }
        }
        entering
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
        let m = self.m;
        let degenerate_limit = 2 * m + 20;
        let mut degenerate = 0;
        for _ in 0..max_iterations {
            if self.since_refactor >= REFACTOR_INTERVAL {
                if !self.refactor(lp) {
                    return EngineOutcome::Failed;
                }
                self.compute_basic_values(lp);
            }
            let phase1 = !self.known_feasible && self.phase_one_costs(lp);
            self.known_feasible = !phase1;
            if phase1 || !self.d_valid {
                self.price_from_scratch(lp, phase1);
            }
            let bland = degenerate >= degenerate_limit;
            let Some((q, dir)) = self.choose_entering(bland) else {
                return if phase1 {
                    EngineOutcome::Infeasible
                } else {
                    EngineOutcome::Optimal
                };
            };
            self.ftran(lp, q);
            let (lq, uq) = self.bounds(lp, q);
            let flip = uq - lq; // +∞ unless both bounds are finite
            match self.ratio_test(lp, dir, phase1, flip, bland) {
                None if flip.is_finite() => {
                    // The entering variable reaches its other bound first.
                    self.step(q, dir, flip);
                    let (target, at) = if dir > 0.0 {
                        (uq, At::Upper)
                    } else {
                        (lq, At::Lower)
                    };
                    self.x[q] = target;
                    self.at[q] = at;
                    self.counters.flips += 1;
                    degenerate = 0;
                }
                None => {
                    if phase1 {
                        return EngineOutcome::Failed;
                    }
                    self.ray.iter_mut().for_each(|v| *v = 0.0);
                    self.ray[q] = dir;
                    for i in 0..m {
                        self.ray[self.basis[i]] = -dir * self.w[i];
                    }
                    return EngineOutcome::Unbounded;
                }
                Some(block) => {
                    let step = block.step.max(0.0);
                    degenerate = if step <= TOL_PRIMAL {
                        degenerate + 1
                    } else {
                        0
                    };
                    self.step(q, dir, step);
                    let r = block.row;
                    let out = self.basis[r];
                    let (lo, uo) = self.bounds(lp, out);
                    if block.to_upper && lo != uo {
                        self.x[out] = uo;
                        self.at[out] = At::Upper;
                    } else {
                        self.x[out] = if block.to_upper { uo } else { lo };
                        self.at[out] = At::Lower;
                    }
                    if out == ALPHA {
                        self.alpha_row = None;
                    }
                    self.compute_pivot_row(lp, r);
                    self.apply_pivot_row(q, out, r);
                    self.d_valid = self.d_valid && !phase1;
                    self.set_basic(r, q);
                    self.eta_update(r);
                    self.counters.pivots += 1;
                }
            }
        }
        EngineOutcome::Failed
    }

    /// Harris' ratio test: pass 1 finds the largest step with bounds relaxed by the tolerance;
    /// pass 2 takes, among the rows that block within it, the largest pivot (in `bland` mode the
    /// smallest variable index). `None` if nothing blocks before the entering variable's own
    /// bound flip (or at all).
    #[inline(always)]
    fn ratio_test(
        &mut self,
        lp: &StandardLp,
        dir: f64,
        phase1: bool,
        flip: f64,
        bland: bool,
    ) -> Option<Block> {
        let mut theta_max = f64::INFINITY;
        let mut blocks = std::mem::take(&mut self.blocks);
        blocks.clear();
        for i in 0..self.m {
            if let Some(b) = self.blocking(lp, i, dir, phase1) {
                let tol = TOL_PRIMAL * (1.0 + self.x[self.basis[i]].abs());
                theta_max = theta_max.min(b.step + tol / b.rate);
                blocks.push(b);
            }
        }
        let mut leave: Option<Block> = None;
        if flip > theta_max {
            for &b in blocks.iter().filter(|b| b.step <= theta_max) {
                let better = match leave {
                    None => true,
                    Some(k) if bland => self.basis[b.row] < self.basis[k.row],
                    Some(k) => b.rate > k.rate,
                };
                if better {
                    leave = Some(b);
                }
            }
        }
        self.blocks = blocks;
        leave
    }

    /// The pivot row `α_r = e_rᵀ B⁻¹ A` over the LP's columns, into `pivot_row`.
    #[inline(always)]
    fn compute_pivot_row(&mut self, lp: &StandardLp, r: usize) {
        let m = self.m;
        for c in 0..m {
            self.y[c] = self.binv[c * m + r];
        }
        lp.transposed_product(&self.y, &mut self.pivot_row);
    }

    /// Devex weights and reduced costs after `q` enters at row `r` and `out` leaves, from the
    /// pivot row `α_r` (in `pivot_row`, pivot `α_rq = w_r`):
    /// `γ_j ← max(γ_j, (α_rj/α_rq)² γ_q)`, `γ_out = max(γ_q/α_rq², 1)` and
    /// `d ← d − (d_q/α_rq) α_r` (so `d_q = 0` and `d_out = −d_q/α_rq`).
    #[inline(always)]
    fn apply_pivot_row(&mut self, q: usize, out: usize, r: usize) {
        let pivot = self.w[r];
        let gq = self.devex[q];
        let theta = self.d[q] / pivot;
        let inv_pivot = 1.0 / pivot;
        let mut reset = false;
        let columns = self
            .pivot_row
            .iter()
            .zip(&self.at)
            .zip(&mut self.devex)
            .zip(&mut self.d);
        for (((&arj, &at), g), d) in columns {
            if arj == 0.0 || at == At::Basic {
                continue;
            }
            let ratio = arj * inv_pivot;
            let candidate = ratio * ratio * gq;
            if candidate > *g {
                *g = candidate;
                reset |= candidate > DEVEX_RESET;
            }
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
    }

    /// Moves the entering variable `q` by `dir · t` and the basic variables accordingly.
    #[inline(always)]
    fn step(&mut self, q: usize, dir: f64, t: f64) {
        if t == 0.0 {
            return;
        }
        self.x[q] += dir * t;
        for i in 0..self.m {
            self.x[self.basis[i]] -= dir * t * self.w[i];
        }
    }

    /// Whether basic row `i` limits a move of the entering variable in direction `dir`: the
    /// step to the bound it would reach, the rate at which it approaches it, and whether that
    /// bound is the upper one.
    ///
    /// In phase 1 a variable outside its bounds is limited by the bound it violates (reaching
    /// it makes the variable feasible) and unlimited when moving away from it.
    #[inline(always)]
    fn blocking(&self, lp: &StandardLp, i: usize, dir: f64, phase1: bool) -> Option<Block> {
        let delta = -dir * self.w[i];
        if delta.abs() <= TOL_PIVOT {
            return None;
        }
        let j = self.basis[i];
        let (l, u) = self.bounds(lp, j);
        let xj = self.x[j];
        let (slack, to_upper) = if phase1 && xj < l - TOL_PRIMAL * (1.0 + l.abs()) {
            if delta < 0.0 {
                return None;
            }
            (l - xj, false)
        } else if phase1 && xj > u + TOL_PRIMAL * (1.0 + u.abs()) {
            if delta > 0.0 {
                return None;
            }
            (xj - u, true)
        } else if delta < 0.0 {
            if !l.is_finite() {
                return None;
            }
            (xj - l, false)
        } else {
            if !u.is_finite() {
                return None;
            }
            (u - xj, true)
        };
        let rate = delta.abs();
        Some(Block {
            row: i,
            step: slack / rate,
            rate,
            to_upper,
        })
    }

    /// The relative duality gap of the current point, a certificate of optimality computed
    /// afresh from the LP's data.
    ///
    /// For any duals `y`, weak duality bounds the optimum of `min cᵀx, Ax = b, l ≤ x ≤ u` from
    /// below by `D(y) = bᵀy + Σ_j min(d_j l_j, d_j u_j)` with `d = c − Aᵀy` (−∞ if some `d_j`
    /// needs an infinite bound). With the basis' duals `y = c_Bᵀ B⁻¹` (here `−` the row of `B⁻¹`
    /// at α) and the primal value `P = −α`, the gap `(P − D) / (1 + |P| + |D|)` is 0 at an exact
    /// optimum; a rounding-level gap proves the point optimal whatever path led to it.
    pub fn duality_gap(&mut self, lp: &StandardLp) -> f64 {
        let m = self.m;
        match self.alpha_row {
            Some(r) => {
                for c in 0..m {
                    self.y[c] = -self.binv[c * m + r];
                }
            }
            None => self.y.iter_mut().for_each(|v| *v = 0.0),
        }
        let primal = -self.x[ALPHA];
        let mut dual: f64 = lp.b.iter().zip(&self.y).map(|(b, y)| b * y).sum();
        let scale = 1.0 + self.y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for j in 0..self.cols + lp.equality_rows {
            let mut d = if j == ALPHA { -1.0 } else { 0.0 };
            if j < self.cols {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    d -= self.y[r] * v;
                }
            } else {
                d -= self.y[j - self.cols];
            }
            if d.abs() <= TOL_DUAL * scale {
                continue;
            }
            let (l, u) = self.bounds(lp, j);
            let bound = if d > 0.0 { l } else { u };
            if !bound.is_finite() {
                return f64::INFINITY;
            }
            dual += d * bound;
        }
        (primal - dual).abs() / (1.0 + primal.abs() + dual.abs())
    }

    /// The largest violation of `A x = b` and of the bounds at the current values, each relative
    /// to `1 +` the magnitude of the terms involved.
    pub fn residual(&mut self, lp: &StandardLp) -> f64 {
        let m = self.m;
        let (sum, mag) = self.work.split_at_mut(m);
        sum.iter_mut().for_each(|v| *v = 0.0);
        for (r, v) in mag[..m].iter_mut().enumerate() {
            *v = 1.0 + lp.b[r].abs();
        }
        for j in 0..self.cols {
            let xj = self.x[j];
            if xj != 0.0 {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    sum[r] += v * xj;
                    mag[r] += (v * xj).abs();
                }
            }
        }
        let mut worst: f64 = 0.0;
        for r in 0..m {
            let artificial = if r < lp.equality_rows {
                self.x[self.cols + r]
            } else {
                0.0
            };
            worst = worst.max((sum[r] + artificial - lp.b[r]).abs() / mag[r]);
        }
        for j in 0..self.cols + lp.equality_rows {
            let (l, u) = self.bounds(lp, j);
            let xj = self.x[j];
            worst = worst
                .max((l - xj) / (1.0 + l.abs()))
                .max((xj - u) / (1.0 + u.abs()));
        }
        worst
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
