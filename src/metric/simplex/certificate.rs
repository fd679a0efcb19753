//! Certificates computed afresh from the LP's data: the residual of a point, the duality gap of
//! an optimum and the violation of an unbounded ray. They do not trust the engine's updated
//! quantities, so a solve they accept is right whatever path led to it.

use super::engine::{Engine, TOL_DUAL, TOL_PRIMAL};
use super::lp::StandardLp;
use crate::metric::layout::ALPHA;

impl Engine {
    /// The relative duality gap of the current point, a certificate of optimality computed
    /// afresh from the LP's data.
    ///
    /// For any duals `y`, weak duality bounds the optimum of `min cᵀx, Ax = b, l ≤ x ≤ u` from
    /// below by `D(y) = bᵀy + Σ_j min(d_j l_j, d_j u_j)` with `d = c − Aᵀy` (−∞ if some `d_j`
    /// needs an infinite bound). With the basis' duals `y = c_Bᵀ B⁻¹` (here `−` the row of `B⁻¹`
    /// at α) and the primal value `P = −α`, the gap `(P − D) / (1 + |P| + |D|)` is 0 at an exact
    /// optimum; a rounding-level gap proves the point optimal whatever path led to it.
    pub fn duality_gap(&mut self, lp: &StandardLp) -> f64 {
        match self.alpha_row {
            Some(r) => {
                self.inverse.row(r, &mut self.rho);
                self.rho.iter_mut().for_each(|v| *v = -*v);
            }
            None => self.rho.iter_mut().for_each(|v| *v = 0.0),
        }
        let y = &self.rho;
        lp.transposed_product(y, &mut self.score);
        let primal = -self.x[ALPHA];
        let mut dual: f64 = lp.b.iter().zip(y).map(|(b, y)| b * y).sum();
        let scale = 1.0 + y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        // d = c − Aᵀy: the LP's columns, then the artificials' unit columns.
        let d = self.score.iter().map(|v| -v).chain(y.iter().map(|v| -v));
        for (j, mut d) in d.take(self.cols + lp.equality_rows).enumerate() {
            if j == ALPHA {
                d -= 1.0;
            }
            if d.abs() <= TOL_DUAL * scale {
                continue;
            }
            let bound = if d > 0.0 { self.lo[j] } else { self.up[j] };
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
        let sum = &mut self.work;
        let mag = &mut self.rho;
        sum.iter_mut().for_each(|v| *v = 0.0);
        for (r, v) in mag.iter_mut().enumerate() {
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
            let (l, u) = (self.lo[j], self.up[j]);
            let xj = self.x[j];
            worst = worst
                .max((l - xj) / (1.0 + l.abs()))
                .max((xj - u) / (1.0 + u.abs()));
        }
        worst
    }

    /// How far the last unbounded ray `r` is from a certificate of unboundedness, with `r`
    /// scaled to `max |r_j| = 1`: the largest of `|(A r)_i| / (1 + Σ_j |a_ij r_j|)`, the rise of
    /// any variable with a finite upper bound and the fall of any with a finite lower bound; +∞
    /// unless α rises along it. With the current point feasible, a rounding-level value proves
    /// that `x + t r` stays feasible for every `t ≥ 0` while α grows without limit.
    pub fn ray_violation(&mut self, lp: &StandardLp) -> f64 {
        let scale = self.ray.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        let finite = self.ray.iter().all(|v| v.is_finite());
        if !finite || self.ray[ALPHA] <= TOL_PRIMAL * scale {
            return f64::INFINITY;
        }
        self.ray.iter_mut().for_each(|v| *v /= scale);
        let (sum, mag) = (&mut self.work, &mut self.rho);
        for (r, (s, m)) in sum.iter_mut().zip(mag.iter_mut()).enumerate() {
            let artificial = if r < lp.equality_rows {
                self.ray[self.cols + r]
            } else {
                0.0
            };
            (*s, *m) = (artificial, 1.0 + artificial.abs());
        }
        for j in 0..self.cols {
            let rj = self.ray[j];
            if rj != 0.0 {
                let (rows, vals) = lp.column(j);
                for (&r, &v) in rows.iter().zip(vals) {
                    sum[r] += v * rj;
                    mag[r] += (v * rj).abs();
                }
            }
        }
        let mut worst = sum
            .iter()
            .zip(mag.iter())
            .fold(0.0f64, |w, (s, m)| w.max(s.abs() / m));
        for j in 0..self.cols + lp.equality_rows {
            let rj = self.ray[j];
            if rj > 0.0 && self.up[j].is_finite() {
                worst = worst.max(rj);
            } else if rj < 0.0 && self.lo[j].is_finite() {
                worst = worst.max(-rj);
            }
        }
        worst
    }
}
