//! The dual simplex with a bound-flipping ratio test, for starts whose reduced costs already
//! have the optimal signs.
//!
//! Between the directions of one grasp only α's column changes. If α is basic at row r, the new
//! column's image `w = B⁻¹ a_α` gives the new basis inverse by one eta step, whose row r is the
//! old one divided by `w_r`: the duals `y = −(row r of B⁻¹)` and every reduced cost
//! `d_j = −a_jᵀ y` scale by `1/w_r`. With `w_r = y_w·s' > 0` (`y_w` the old wrench-row duals,
//! `s'` the new direction) the old optimal basis stays dual feasible, and only primal
//! feasibility is lost: the dual simplex's natural start.
//!
//! One iteration, for min `cᵀx`, `A x = b`, `l ≤ x ≤ u`, with `x_B = B⁻¹ (b − N x_N)`:
//!
//! 1. Leaving row `r`: the basic variable with the largest `δ_r² / β_r` (`δ_r` its bound
//!    violation, `β_r` a dual Devex weight). None: the basis is optimal.
//! 2. Pivot row `α_r = e_rᵀ B⁻¹ A`. If `x_Br` is below its bound it rises to it (`σ = −1`), else
//!    falls (`σ = +1`); along the dual step `t ≥ 0` the reduced costs move as
//!    `d_j(t) = d_j − t σ α_rj`, and nonbasic `j` loses its sign at `t_j = d_j / (σ α_rj)` (a
//!    column at its lower bound when `σ α_rj > 0`, at its upper bound when `σ α_rj < 0`, a free
//!    one either way).
//! 3. Bound flipping: the dual objective rises with slope `|δ_r|`; passing `t_j` of a boxed
//!    column moves it to its other bound and lowers the slope by `|α_rj| (u_j − l_j)`. The
//!    breakpoints are passed in Harris groups (all `t_j` within the tolerance-relaxed minimum)
//!    while the slope stays positive; in the group where it would not, the entering column `q`
//!    is the one with the largest `|α_rj|`. No breakpoint left: the dual is unbounded, i.e. the
//!    LP infeasible.
//! 4. Update: the flipped columns change `x_B` by `−B⁻¹ Σ a_j Δx_j`; `q` enters with the primal
//!    step that brings `x_Br` to its bound; the reduced costs and `B⁻¹` are updated as in the
//!    primal simplex ([`Engine::pivot`]); the dual weights as
//!    `β_i ← max(β_i, (w_i/w_r)² β_r)`, `β_r ← max(β_r/w_r², 1)`.

use super::engine::{At, Engine, TOL_DUAL, TOL_PIVOT, TOL_PRIMAL};
use super::kernels::{axpy, min};
use super::lp::StandardLp;

impl Engine {
    /// Computes the phase-2 reduced costs and moves every boxed nonbasic column whose reduced
    /// cost has the wrong sign to its other bound. True if the basis is then dual feasible (no
    /// other column has a wrong sign beyond the tolerance), i.e. the dual phase can start. A
    /// basis without α (a cold start) never is: α is free with `d_α = −1`.
    #[inline(always)]
    pub(super) fn dual_feasible_start(&mut self, lp: &StandardLp) -> bool {
        if self.alpha_row.is_none() {
            return false;
        }
        self.price_from_scratch(lp, false);
        let wrong = |e: &Engine, j: usize| {
            let d = e.d[j];
            (
                e.rise[j] > 0.0 && d < -TOL_DUAL,
                e.fall[j] > 0.0 && d > TOL_DUAL,
            )
        };
        let boxed = |e: &Engine, j: usize| (e.up[j] - e.lo[j]).is_finite();
        for j in 0..self.cols {
            let (low, high) = wrong(self, j);
            if (low || high) && !boxed(self, j) {
                return false;
            }
        }
        let mut flipped = false;
        for j in 0..self.cols {
            match wrong(self, j) {
                (true, _) => self.move_to(j, At::Upper),
                (_, true) => self.move_to(j, At::Lower),
                _ => continue,
            }
            flipped = true;
        }
        if flipped {
            self.compute_basic_values(lp);
        }
        true
    }

    /// Moves nonbasic column `j` to its bound `at`.
    #[inline(always)]
    fn move_to(&mut self, j: usize, at: At) {
        self.x[j] = if at == At::Upper {
            self.up[j]
        } else {
            self.lo[j]
        };
        self.set_nonbasic(j, at);
        self.counters.flips += 1;
    }

    /// The row with the largest squared bound violation over its dual weight, and whether its
    /// basic variable is below its lower bound.
    #[inline(always)]
    fn choose_leaving(&mut self) -> Option<(usize, bool)> {
        let mut best = (0.0, None);
        for r in 0..self.m {
            let (x, l, u) = (self.xb[r], self.lb[r], self.ub[r]);
            let below = l - x;
            let above = x - u;
            let (v, is_below) = if below > above {
                (below, true)
            } else {
                (above, false)
            };
            let bound = if is_below { l } else { u };
            if v > TOL_PRIMAL * (1.0 + bound.abs()) {
                let score = v * v / self.row_weights[r];
                if score > best.0 {
                    best = (score, Some((r, is_below)));
                }
            }
        }
        best.1
    }

    /// Runs the dual simplex until the basis is primal feasible or it stops: after
    /// `max_iterations` iterations in all, at a numerical difficulty, or where the dual is
    /// unbounded. The primal simplex then takes over from the basis reached and decides.
    #[inline(always)]
    pub(super) fn dual_phase(
        &mut self,
        lp: &StandardLp,
        max_iterations: usize,
        iterations: &mut usize,
    ) {
        while *iterations < max_iterations {
            *iterations += 1;
            if !self.refactor_if_due(lp) {
                break;
            }
            if !self.d_valid {
                self.price_from_scratch(lp, false);
            }
            let Some((r, below)) = self.choose_leaving() else {
                break;
            };
            let bound = if below { self.lb[r] } else { self.ub[r] };
            let sigma = if below { -1.0 } else { 1.0 };
            self.compute_pivot_row(lp, r);
            self.dual_ratios(sigma);
            let Some(q) = self.bound_flipping(sigma, (self.xb[r] - bound).abs(), lp) else {
                break;
            };
            self.ftran(lp, q);
            let pivot = self.w[r];
            if pivot.abs() <= TOL_PIVOT {
                break;
            }
            let step = (self.xb[r] - bound) / pivot;
            axpy(-step, &self.w, &mut self.xb);
            let entering_value = self.x[q] + step;
            let wr = self.row_weights[r];
            for (i, (b, &wi)) in self.row_weights.iter_mut().zip(&self.w).enumerate() {
                let ratio = wi / pivot;
                let candidate = ratio * ratio * wr;
                if i != r && candidate > *b {
                    *b = candidate;
                }
            }
            self.row_weights[r] = (wr / (pivot * pivot)).max(1.0);
            let out = self.basis[r];
            let at = if below || self.lo[out] == self.up[out] {
                At::Lower
            } else {
                At::Upper
            };
            self.pivot(q, r, entering_value, bound, at);
            self.counters.dual_pivots += 1;
            self.known_feasible = false;
        }
    }

    /// The Harris-relaxed dual ratio `(d_j + sign(a_j) ε)/a_j` of every column that blocks the
    /// dual step (`a_j = σ α_rj`: at its lower bound with `a_j > 0`, at its upper bound with
    /// `a_j < 0`, free with `a_j ≠ 0`), +∞ for the others, into `score`.
    #[inline(always)]
    fn dual_ratios(&mut self, sigma: f64) {
        let columns = self
            .score
            .iter_mut()
            .zip(&self.pivot_row)
            .zip(&self.d)
            .zip(&self.rise)
            .zip(&self.fall);
        for ((((ratio, &alpha), &d), &rise), &fall) in columns {
            let a = sigma * alpha;
            let blocks = (rise > 0.0 && a > TOL_PIVOT) || (fall > 0.0 && a < -TOL_PIVOT);
            let relaxed = (d + if a > 0.0 { TOL_DUAL } else { -TOL_DUAL }) / a;
            *ratio = if blocks { relaxed } else { f64::INFINITY };
        }
    }

    /// Step 3 of the iteration: passes breakpoints (ratios in `score`) in Harris groups,
    /// flipping boxed columns, while the slope (starting at `slope`) stays positive; returns the
    /// entering column, or `None` if the breakpoints run out. The flips' effect on `x_B` is
    /// applied here.
    ///
    /// A group holds the breakpoints whose exact ratio `d_j/a_j` is at most the least relaxed
    /// ratio θ. The breakpoint that attains θ is always among them (its exact ratio is below its
    /// relaxed one, also when its reduced cost has the wrong sign and both are negative), so
    /// every pass enters a column or flips at least one: the loop ends.
    #[inline(always)]
    fn bound_flipping(&mut self, sigma: f64, mut slope: f64, lp: &StandardLp) -> Option<usize> {
        let mut flipped = false;
        let entering = loop {
            let theta = min(&self.score);
            if !theta.is_finite() {
                break None;
            }
            // The group: breakpoints whose exact ratio is within θ.
            let mut reduction = 0.0;
            let mut choice: Option<(usize, f64)> = None;
            for j in 0..self.cols {
                if self.score[j] == f64::INFINITY {
                    continue;
                }
                let a = sigma * self.pivot_row[j];
                if self.d[j] / a > theta {
                    continue;
                }
                reduction += a.abs() * (self.up[j] - self.lo[j]);
                if choice.is_none_or(|(_, m)| a.abs() > m) {
                    choice = Some((j, a.abs()));
                }
            }
            if reduction >= slope {
                break choice.map(|(j, _)| j);
            }
            slope -= reduction;
            if !flipped {
                self.work.iter_mut().for_each(|v| *v = 0.0);
                flipped = true;
            }
            for j in 0..self.cols {
                if self.score[j] == f64::INFINITY || self.d[j] / (sigma * self.pivot_row[j]) > theta
                {
                    continue;
                }
                let (at, delta) = if self.at[j] == At::Lower {
                    (At::Upper, self.up[j] - self.lo[j])
                } else {
                    (At::Lower, self.lo[j] - self.up[j])
                };
                let (rows, vals) = lp.column(j);
                for (&i, &v) in rows.iter().zip(vals) {
                    self.work[i] += v * delta;
                }
                self.move_to(j, at);
                self.score[j] = f64::INFINITY;
            }
        };
        if flipped {
            self.inverse.ftran_dense(&self.work, &mut self.rho);
            axpy(-1.0, &self.rho, &mut self.xb);
        }
        entering
    }
}

#[cfg(test)]
mod tests {
    use super::super::engine::{At, Engine, TOL_DUAL};
    use super::super::lp::StandardLp;
    use crate::metric::instances::{random_hand_problem, InstanceSize};
    use crate::metric::FrictionModel;

    /// An engine at its cold start, a pivot row and reduced costs written by hand over two
    /// nonbasic activation columns (boxed, at 0) and one edge column (unboxed).
    fn setup(d: [f64; 3]) -> (StandardLp, Engine, [usize; 3]) {
        let p = random_hand_problem(InstanceSize::FOUR_FINGERS, FrictionModel::default(), 1);
        let lp = StandardLp::new(&p);
        let mut e = Engine::new(&lp);
        e.cold_start(&lp);
        let mut free =
            (lp.layout.activation_offset..lp.layout.len).filter(|&j| e.at[j] == At::Lower);
        let columns = [free.next().unwrap(), free.next().unwrap(), 1];
        e.pivot_row.iter_mut().for_each(|v| *v = 0.0);
        e.d.iter_mut().for_each(|v| *v = 0.0);
        for ((&j, a), d) in columns.iter().zip([1.0, 2.0, 1.0]).zip(d) {
            e.pivot_row[j] = a;
            e.d[j] = d;
        }
        (lp, e, columns)
    }

    #[test]
    fn bound_flipping_passes_boxed_breakpoints_while_the_slope_lasts() {
        // A reduced cost of the wrong sign beyond the tolerance makes the least relaxed ratio
        // negative; the ratio test must still move on.
        let wrong = -1e3 * TOL_DUAL;
        let (lp, mut e, [a, b, edge]) = setup([wrong, 0.5, 1.0]);
        e.dual_ratios(1.0);
        // Slope 0.5: passing column a (|α| 1, range 1) would take 1 > 0.5, so a enters.
        assert_eq!(e.bound_flipping(1.0, 0.5, &lp), Some(a));
        // Slope 10: a and then b (|α| 2, range 1) are flipped, the edge column enters.
        let (lp, mut e, _) = setup([wrong, 0.5, 1.0]);
        e.dual_ratios(1.0);
        assert_eq!(e.bound_flipping(1.0, 10.0, &lp), Some(edge));
        assert_eq!((e.at[a], e.at[b]), (At::Upper, At::Upper));
        assert_eq!((e.x[a], e.x[b]), (e.up[a], e.up[b]));
    }
}
