//! A dense bounded-variable primal simplex for small LPs `min cᵀx  s.t.  A x = b,  l ≤ x ≤ u`,
//! with an explicit basis inverse, a composite phase 1 that starts from any basis, and warm
//! starts.
//!
//! - Variables: the LP's columns, then one artificial per equality row without a slack (the unit
//!   column `e_r`, fixed at 0). The cold basis is those artificials and the slacks.
//! - Phase 1 minimises the sum of bound violations of the basic variables (each iteration
//!   prices with cost −1 for a variable below its lower bound, +1 above its upper bound), so a
//!   warm basis that is infeasible for a new direction is repaired where it stands.
//! - Phase 2 minimises `−α` (column 0). Only α has a cost, so the duals are `y = −(row of B⁻¹ at
//!   α's position)`.
//! - Dantzig pricing; Harris' two-pass ratio test with bound flips; after 30 consecutive
//!   degenerate pivots, Bland's smallest-index rule until progress resumes (anti-cycling).
//! - `B⁻¹` (column-major) is updated by an eta step per pivot and recomputed by Gauss–Jordan
//!   elimination with partial pivoting every [`REFACTOR_INTERVAL`] pivots.

use super::lp::StandardLp;
use crate::metric::layout::ALPHA;

/// Primal feasibility tolerance (bound violations, in the variables' units: N, activation).
pub const TOL_PRIMAL: f64 = 1e-9;
/// Dual feasibility tolerance on reduced costs.
const TOL_DUAL: f64 = 1e-9;
/// Smallest pivot element accepted in the ratio test.
const TOL_PIVOT: f64 = 1e-9;
/// Pivots between two recomputations of `B⁻¹`.
pub const REFACTOR_INTERVAL: usize = 64;
/// Consecutive degenerate pivots before Bland's rule takes over.
const DEGENERATE_RUN: usize = 30;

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

/// The simplex's reusable workspace: every buffer is allocated once, for one LP shape.
#[derive(Debug, Clone)]
pub struct Engine {
    m: usize,
    cols: usize,
    /// `B⁻¹`, column-major: element (i, c) at `c * m + i`.
    binv: Vec<f64>,
    basis: Vec<usize>,
    at: Vec<At>,
    x: Vec<f64>,
    w: Vec<f64>,
    y: Vec<f64>,
    cost: Vec<f64>,
    work: Vec<f64>,
    ray: Vec<f64>,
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
            at: vec![At::Lower; n],
            x: vec![0.0; n],
            w: vec![0.0; m],
            y: vec![0.0; m],
            cost: vec![0.0; m],
            work: vec![0.0; 2 * m * m],
            ray: vec![0.0; n],
            since_refactor: 0,
            has_basis: false,
            counters: EngineCounters::default(),
        }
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

    #[inline]
    fn bounds(&self, lp: &StandardLp, j: usize) -> (f64, f64) {
        if j < self.cols {
            (lp.lower[j], lp.upper[j])
        } else {
            (0.0, 0.0)
        }
    }

    /// `w = B⁻¹ a_j`.
    fn ftran(&mut self, lp: &StandardLp, j: usize) {
        let m = self.m;
        self.w.iter_mut().for_each(|v| *v = 0.0);
        if j < self.cols {
            let (rows, vals) = lp.column(j);
            for (&r, &v) in rows.iter().zip(vals) {
                let col = &self.binv[r * m..(r + 1) * m];
                for (wi, &bi) in self.w.iter_mut().zip(col) {
                    *wi += bi * v;
                }
            }
        } else {
            let r = j - self.cols;
            self.w.copy_from_slice(&self.binv[r * m..(r + 1) * m]);
        }
    }

    /// Replaces the basis column at row `r` by the column whose `B⁻¹`-image is in `w`:
    /// `B⁻¹ ← E B⁻¹` with `E` the identity whose column r is `(−w_i / w_r, …, 1 / w_r, …)`.
    fn eta_update(&mut self, r: usize) {
        let m = self.m;
        let inv = 1.0 / self.w[r];
        for col in self.binv.chunks_exact_mut(m) {
            let f = col[r] * inv;
            if f != 0.0 {
                for (ci, &wi) in col.iter_mut().zip(&self.w) {
                    *ci -= wi * f;
                }
            }
            col[r] = f;
        }
        self.since_refactor += 1;
    }

    /// Recomputes `B⁻¹` from the basis by Gauss–Jordan elimination with partial pivoting.
    /// Returns false if the basis is numerically singular.
    fn refactor(&mut self, lp: &StandardLp) -> bool {
        let m = self.m;
        self.counters.refactorizations += 1;
        self.since_refactor = 0;
        // work[..m*m]: B row-major; work[m*m..]: the inverse being built, row-major.
        let (b, inv) = self.work.split_at_mut(m * m);
        b.iter_mut().for_each(|v| *v = 0.0);
        inv.iter_mut().for_each(|v| *v = 0.0);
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
            for c in 0..m {
                b[k * m + c] *= d;
                inv[k * m + c] *= d;
            }
            for r in 0..m {
                let f = b[r * m + k];
                if r != k && f != 0.0 {
                    for c in 0..m {
                        b[r * m + c] -= f * b[k * m + c];
                        inv[r * m + c] -= f * inv[k * m + c];
                    }
                }
            }
        }
        // inv is B⁻¹ row-major; store column-major.
        for i in 0..m {
            for c in 0..m {
                self.binv[c * m + i] = inv[i * m + c];
            }
        }
        true
    }

    /// `x_B = B⁻¹ (b − N x_N)`.
    fn compute_basic_values(&mut self, lp: &StandardLp) {
        let m = self.m;
        self.work[..m].copy_from_slice(&lp.b);
        for j in 0..self.cols {
            let xj = self.x[j];
            if self.at[j] != At::Basic && xj != 0.0 {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    self.work[r] -= v * xj;
                }
            }
        }
        for i in 0..m {
            let mut s = 0.0;
            for c in 0..m {
                s += self.binv[c * m + i] * self.work[c];
            }
            self.x[self.basis[i]] = s;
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
        let slack0 = lp.cols - (m - lp.equality_rows);
        for r in 0..m {
            let j = if r < lp.equality_rows {
                self.cols + r
            } else {
                slack0 + r - lp.equality_rows
            };
            self.basis[r] = j;
            self.at[j] = At::Basic;
        }
        for j in self.cols..self.cols + lp.equality_rows {
            if self.at[j] != At::Basic {
                self.at[j] = At::Lower;
            }
        }
        self.binv.iter_mut().for_each(|v| *v = 0.0);
        for r in 0..m {
            self.binv[r * m + r] = 1.0;
        }
        self.since_refactor = 0;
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
        if self.at[ALPHA] == At::Basic {
            let r = self.basis.iter().position(|&j| j == ALPHA).unwrap_or(0);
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

    /// Runs the simplex from the current basis (after [`Engine::cold_start`] or
    /// [`Engine::warm_start`]) to the end, at most `max_iterations` steps.
    pub fn run(&mut self, lp: &StandardLp, max_iterations: usize) -> EngineOutcome {
        let m = self.m;
        let mut degenerate = 0;
        for _ in 0..max_iterations {
            if self.since_refactor >= REFACTOR_INTERVAL {
                if !self.refactor(lp) {
                    return EngineOutcome::Failed;
                }
                self.compute_basic_values(lp);
            }
            let phase1 = self.phase_one_costs(lp);
            // Duals y = c_Bᵀ B⁻¹.
            if phase1 {
                for c in 0..m {
                    let col = &self.binv[c * m..(c + 1) * m];
                    self.y[c] = col.iter().zip(&self.cost).map(|(b, k)| b * k).sum();
                }
            } else if self.at[ALPHA] == At::Basic {
                let r = self.basis.iter().position(|&j| j == ALPHA).unwrap_or(0);
                for c in 0..m {
                    self.y[c] = -self.binv[c * m + r];
                }
            } else {
                self.y.iter_mut().for_each(|v| *v = 0.0);
            }
            // Pricing over the LP's columns (artificials are fixed and never enter).
            let bland = degenerate >= DEGENERATE_RUN;
            let mut entering: Option<(usize, f64)> = None;
            let mut best = 0.0;
            for j in 0..self.cols {
                let at = self.at[j];
                if at == At::Basic || lp.lower[j] == lp.upper[j] {
                    continue;
                }
                let (rows, vals) = lp.column(j);
                let mut d = if !phase1 && j == ALPHA { -1.0 } else { 0.0 };
                for (&r, &v) in rows.iter().zip(vals) {
                    d -= self.y[r] * v;
                }
                let dir = match at {
                    At::Lower if d < -TOL_DUAL => 1.0,
                    At::Upper if d > TOL_DUAL => -1.0,
                    At::Zero if d.abs() > TOL_DUAL => -d.signum(),
                    _ => continue,
                };
                if bland {
                    entering = Some((j, dir));
                    break;
                }
                if d.abs() > best {
                    best = d.abs();
                    entering = Some((j, dir));
                }
            }
            let Some((q, dir)) = entering else {
                return if phase1 {
                    EngineOutcome::Infeasible
                } else {
                    EngineOutcome::Optimal
                };
            };
            self.ftran(lp, q);
            // Harris' ratio test, pass 1: the largest step with bounds relaxed by the tolerance.
            let mut theta_max = f64::INFINITY;
            for i in 0..m {
                if let Some((slack, rate, _)) = self.blocking(lp, i, dir, phase1) {
                    let tol = TOL_PRIMAL * (1.0 + self.x[self.basis[i]].abs());
                    theta_max = theta_max.min((slack + tol) / rate);
                }
            }
            let (lq, uq) = self.bounds(lp, q);
            let flip = uq - lq; // +∞ unless both bounds are finite
            // Pass 2: among rows within that step, the largest pivot (Bland: smallest index).
            let mut leave: Option<(usize, f64, f64, bool)> = None; // (row, step, rate, to upper)
            if flip > theta_max || !flip.is_finite() {
                for i in 0..m {
                    if let Some((slack, rate, to_upper)) = self.blocking(lp, i, dir, phase1) {
                        let step = slack / rate;
                        if step <= theta_max {
                            let better = match leave {
                                None => true,
                                Some((k, _, best_rate, _)) => {
                                    if bland {
                                        self.basis[i] < self.basis[k]
                                    } else {
                                        rate > best_rate
                                    }
                                }
                            };
                            if better {
                                leave = Some((i, step, rate, to_upper));
                            }
                        }
                    }
                }
            }
            match leave {
                None if flip.is_finite() => {
                    // The entering variable reaches its other bound first.
                    self.step(q, dir, flip);
                    let (target, at) = if dir > 0.0 { (uq, At::Upper) } else { (lq, At::Lower) };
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
                Some((r, step, _, to_upper)) => {
                    let step = step.max(0.0);
                    degenerate = if step <= TOL_PRIMAL { degenerate + 1 } else { 0 };
                    self.step(q, dir, step);
                    let out = self.basis[r];
                    let (lo, uo) = self.bounds(lp, out);
                    if to_upper && lo != uo {
                        self.x[out] = uo;
                        self.at[out] = At::Upper;
                    } else {
                        self.x[out] = if to_upper { uo } else { lo };
                        self.at[out] = At::Lower;
                    }
                    self.basis[r] = q;
                    self.at[q] = At::Basic;
                    self.eta_update(r);
                    self.counters.pivots += 1;
                }
            }
        }
        EngineOutcome::Failed
    }

    /// Moves the entering variable `q` by `dir · t` and the basic variables accordingly.
    #[inline]
    fn step(&mut self, q: usize, dir: f64, t: f64) {
        if t == 0.0 {
            return;
        }
        self.x[q] += dir * t;
        for i in 0..self.m {
            self.x[self.basis[i]] -= dir * t * self.w[i];
        }
    }

    /// Whether basic row `i` limits a move of the entering variable in direction `dir`: its
    /// distance to the bound it would reach, the rate at which it approaches it, and whether
    /// that bound is the upper one.
    ///
    /// In phase 1 a variable outside its bounds is limited by the bound it violates (reaching
    /// it makes the variable feasible) and unlimited when moving away from it.
    #[inline]
    fn blocking(
        &self,
        lp: &StandardLp,
        i: usize,
        dir: f64,
        phase1: bool,
    ) -> Option<(f64, f64, bool)> {
        let delta = -dir * self.w[i];
        if delta.abs() <= TOL_PIVOT {
            return None;
        }
        let j = self.basis[i];
        let (l, u) = self.bounds(lp, j);
        let xj = self.x[j];
        if phase1 && xj < l - TOL_PRIMAL * (1.0 + l.abs()) {
            return (delta > 0.0).then_some((l - xj, delta, false));
        }
        if phase1 && xj > u + TOL_PRIMAL * (1.0 + u.abs()) {
            return (delta < 0.0).then_some((xj - u, -delta, true));
        }
        if delta < 0.0 {
            l.is_finite().then_some((xj - l, -delta, false))
        } else {
            u.is_finite().then_some((u - xj, delta, true))
        }
    }

    /// The largest violation of `A x = b` and of the bounds at the current values, each relative
    /// to `1 +` the magnitude of the terms involved.
    pub fn residual(&mut self, lp: &StandardLp) -> f64 {
        let m = self.m;
        let (row, mag) = self.work.split_at_mut(m);
        row.iter_mut().for_each(|v| *v = 0.0);
        mag[..m].iter_mut().for_each(|v| *v = 1.0);
        for j in 0..self.cols {
            let (rows, vals) = lp.column(j);
            for (&r, &v) in rows.iter().zip(vals) {
                row[r] += v * self.x[j];
                mag[r] += (v * self.x[j]).abs();
            }
        }
        let mut worst: f64 = 0.0;
        for r in 0..m {
            worst = worst.max((row[r] - lp.b[r]).abs() / (mag[r] + lp.b[r].abs()));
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
