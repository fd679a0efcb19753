//! The primal simplex: a composite phase 1 from any basis, then phase 2, for
//! `min cᵀx  s.t.  A x = b,  l ≤ x ≤ u` with `c = −e_α`.
//!
//! Phase 1 minimises the sum of the basic variables' bound violations (cost −1 below the lower
//! bound, +1 above the upper one, recomputed every iteration), so an infeasible start is
//! repaired where it stands. Devex pricing (largest `d_j²/γ_j` over the columns that may move);
//! Harris' two-pass ratio test with the entering column's own bound flip; after a long run of
//! degenerate pivots, Bland's smallest-index rule until progress resumes (anti-cycling).

use super::engine::{At, Engine, EngineOutcome, TOL_DUAL, TOL_PIVOT, TOL_PRIMAL};
use super::kernels::{argmax_positive, axpy};
use super::lp::StandardLp;

impl Engine {
    /// Phase-1 costs of the basic variables (into `cost`); true if any is infeasible.
    #[inline(always)]
    fn phase_one_costs(&mut self) -> bool {
        let mut any = 0.0f64;
        for (((c, &x), &l), &u) in self
            .cost
            .iter_mut()
            .zip(&self.xb)
            .zip(&self.lb)
            .zip(&self.ub)
        {
            let below = x < l - TOL_PRIMAL * (1.0 + l.abs());
            let above = x > u + TOL_PRIMAL * (1.0 + u.abs());
            *c = if below {
                -1.0
            } else if above {
                1.0
            } else {
                0.0
            };
            any += c.abs();
        }
        any > 0.0
    }

    /// The entering column and its direction of motion, by Devex (or, in `bland` mode, the
    /// first eligible column): the largest `v_j²/γ_j` with `v_j = max(−d_j rise_j, d_j fall_j)`
    /// above the dual tolerance.
    #[inline(always)]
    fn choose_entering(&mut self, bland: bool) -> Option<(usize, f64)> {
        let columns = self
            .score
            .iter_mut()
            .zip(&self.d)
            .zip(&self.rise)
            .zip(&self.fall)
            .zip(&self.devex);
        for ((((score, &d), &rise), &fall), &g) in columns {
            let (up, down) = (-d * rise, d * fall);
            let v = if up > down { up } else { down };
            *score = if v > TOL_DUAL { v * v / g } else { 0.0 };
        }
        let q = if bland {
            self.score.iter().position(|&s| s > 0.0)
        } else {
            argmax_positive(&self.score)
        }?;
        let dir = if -self.d[q] * self.rise[q] > self.d[q] * self.fall[q] {
            1.0
        } else {
            -1.0
        };
        Some((q, dir))
    }

    /// The primal simplex (composite phase 1, then phase 2) from the current basis.
    #[inline(always)]
    pub(super) fn primal(
        &mut self,
        lp: &StandardLp,
        max_iterations: usize,
        iterations: &mut usize,
    ) -> EngineOutcome {
        let degenerate_limit = 2 * self.m + 20;
        let mut degenerate = 0;
        while *iterations < max_iterations {
            *iterations += 1;
            if !self.refactor_if_due(lp) {
                return EngineOutcome::Failed;
            }
            let phase1 = !self.known_feasible && self.phase_one_costs();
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
            let (lq, uq) = (self.lo[q], self.up[q]);
            let flip = uq - lq; // +∞ unless both bounds are finite
            match self.primal_ratio_test(dir, phase1, flip, bland) {
                None if flip.is_finite() => {
                    // The entering variable reaches its other bound first.
                    axpy(-dir * flip, &self.w, &mut self.xb);
                    let (target, at) = if dir > 0.0 {
                        (uq, At::Upper)
                    } else {
                        (lq, At::Lower)
                    };
                    self.x[q] = target;
                    self.set_nonbasic(q, at);
                    self.counters.flips += 1;
                    degenerate = 0;
                }
                None => {
                    if phase1 {
                        return EngineOutcome::Failed;
                    }
                    self.ray.iter_mut().for_each(|v| *v = 0.0);
                    self.ray[q] = dir;
                    for i in 0..self.m {
                        self.ray[self.basis[i]] = -dir * self.w[i];
                    }
                    return EngineOutcome::Unbounded;
                }
                Some((r, step, to_upper)) => {
                    let step = step.max(0.0);
                    degenerate = if step <= TOL_PRIMAL {
                        degenerate + 1
                    } else {
                        0
                    };
                    axpy(-dir * step, &self.w, &mut self.xb);
                    let out = self.basis[r];
                    let (lo, uo) = (self.lo[out], self.up[out]);
                    let (value, at) = match (to_upper, lo != uo) {
                        (true, true) => (uo, At::Upper),
                        (true, false) => (uo, At::Lower),
                        (false, _) => (lo, At::Lower),
                    };
                    self.compute_pivot_row(lp, r);
                    let entering_value = self.x[q] + dir * step;
                    self.pivot(q, r, entering_value, value, at);
                    self.d_valid = self.d_valid && !phase1;
                }
            }
        }
        EngineOutcome::Failed
    }

    /// Harris' ratio test: pass 1 finds the largest step with bounds relaxed by the tolerance;
    /// pass 2 takes, among the rows that block within it, the largest pivot (in `bland` mode the
    /// smallest variable index). `None` if nothing blocks before the entering variable's own
    /// bound flip (or at all); else `(row, step, whether it leaves at its upper bound)`.
    ///
    /// Row i's basic variable changes at rate `δ_i = −dir w_i` per unit step. Rising, it meets
    /// its upper bound, or (in phase 1, cost −1) the lower bound it is below; falling, its lower
    /// bound, or the upper bound it is above. A variable outside its bounds moving away from them
    /// never blocks: phase 1 only asks that it not get worse.
    #[inline(always)]
    fn primal_ratio_test(
        &mut self,
        dir: f64,
        phase1: bool,
        flip: f64,
        bland: bool,
    ) -> Option<(usize, f64, bool)> {
        let mut theta_max = f64::INFINITY;
        for i in 0..self.m {
            let delta = -dir * self.w[i];
            let c = if phase1 { self.cost[i] } else { 0.0 };
            let (x, l, u) = (self.xb[i], self.lb[i], self.ub[i]);
            let rising = delta > 0.0;
            let bound = match (rising, c < 0.0, c > 0.0) {
                (true, true, _) => l,
                (true, false, _) => u,
                (false, _, true) => u,
                (false, _, false) => l,
            };
            let slack = if rising { bound - x } else { x - bound };
            let away = (rising && c > 0.0) || (!rising && c < 0.0);
            let rate = delta.abs();
            let blocks = rate > TOL_PIVOT && !away && bound.is_finite();
            self.ratios[i] = if blocks { slack / rate } else { f64::INFINITY };
            let relaxed = (slack + TOL_PRIMAL * (1.0 + x.abs())) / rate;
            theta_max = if blocks && relaxed < theta_max {
                relaxed
            } else {
                theta_max
            };
        }
        if flip <= theta_max {
            return None;
        }
        let mut leave: Option<usize> = None;
        let mut best_rate = 0.0;
        for i in 0..self.m {
            if self.ratios[i] > theta_max {
                continue;
            }
            let rate = self.w[i].abs();
            let better = match leave {
                None => true,
                Some(k) if bland => self.basis[i] < self.basis[k],
                Some(_) => rate > best_rate,
            };
            if better {
                leave = Some(i);
                best_rate = rate;
            }
        }
        let r = leave?;
        let rising = -dir * self.w[r] > 0.0;
        let c = if phase1 { self.cost[r] } else { 0.0 };
        let to_upper = if rising { c >= 0.0 } else { c > 0.0 };
        Some((r, self.ratios[r], to_upper))
    }
}
