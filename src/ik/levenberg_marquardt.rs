//! A projected Levenberg–Marquardt solver for argmin that allocates nothing per iteration.
//!
//! For residuals `r(x)` with Jacobian `J`, gradient `g = Jᵀ r` and normal matrix `N = JᵀJ`,
//! each iteration solves `(N + λ I) δ = −g` over the free variables (a variable at a bound of
//! its box whose descent direction `−g_i` points out of the box is held: an active set),
//! projects the trial point onto the feasible set (`x' = P(x + δ)`, the problem's
//! [`LeastSquares::project`]), evaluates the residuals there, and accepts the point when the
//! cost `½‖r‖²` falls, dividing `λ` by 3, and only then evaluates the Jacobian (a rejected
//! trial costs its residuals alone); otherwise it multiplies `λ` by 4 and tries again. After
//! [`MAX_REJECTIONS`] rejections in a row the iteration stops (a local minimum: no step of
//! any length lowers the cost), and so it does on a plateau
//! ([`PLATEAU_DECREASE`]). `λ I` (rather than Marquardt's `λ diag(N)`) keeps variables that
//! no residual sees where they are, which suits a redundant hand.
//!
//! Every vector and matrix lives in [`LmBuffers`], sized once per problem and reused across
//! fits; the linear system is factored in place by a Cholesky decomposition. The solver keeps
//! the current point itself (argmin's state carries the cost only, so it copies nothing);
//! [`LevenbergMarquardt::into_buffers`] returns it with the buffers after the run.

use argmin::core::{Error, IterState, Problem, Solver, TerminationReason, TerminationStatus, KV};
use nalgebra::{DMatrix, DVector};

/// Rejected steps in a row after which the iteration stops.
pub const MAX_REJECTIONS: usize = 12;

/// The accepted steps over which a stall is judged ([`Plateau`]).
pub const PLATEAU_WINDOW: usize = 10;

/// The least relative decrease of the cost over [`PLATEAU_WINDOW`] accepted steps.
pub const PLATEAU_DECREASE: f64 = 0.01;

/// A least-squares problem over a feasible set.
pub trait LeastSquares {
    /// The number of residuals and of variables.
    fn size(&self) -> (usize, usize);

    /// Writes the residuals `r(x)`.
    fn residuals(&self, x: &DVector<f64>, residuals: &mut DVector<f64>);

    /// Writes the Jacobian `∂r/∂x` at `x`, the point of the last [`LeastSquares::residuals`]
    /// call (whose work it may reuse): every entry of its first
    /// [`LeastSquares::rows_in_use`] rows, zeros included (the solver reads no other row).
    fn jacobian(&self, x: &DVector<f64>, jacobian: &mut DMatrix<f64>);

    /// How many leading rows the last [`LeastSquares::residuals`] call may have made non-zero:
    /// the residuals past them are 0, and so are their Jacobian rows. All rows by default.
    fn rows_in_use(&self) -> usize {
        self.size().0
    }

    /// Moves `x` into the feasible set.
    fn project(&self, x: &mut DVector<f64>);

    /// Writes the box `lower ≤ x ≤ upper` (infinite where unbounded).
    fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>);
}

/// The solver's state type: argmin's iteration state, with the cost only.
pub type LmState = IterState<DVector<f64>, (), (), (), (), f64>;

/// The vectors and matrices of a solve, for `m` residuals and `n` variables.
#[derive(Debug, Clone)]
pub struct LmBuffers {
    /// The current point (`n`).
    x: DVector<f64>,
    /// Its residuals (`m`) and Jacobian (`m × n`).
    r: DVector<f64>,
    j: DMatrix<f64>,
    /// The trial point and its residuals.
    trial: DVector<f64>,
    r_trial: DVector<f64>,
    /// `N = JᵀJ`, and the damped system of the free variables, factored in place.
    normal: DMatrix<f64>,
    factor: DMatrix<f64>,
    /// `g = Jᵀ r`, and the free variables' step.
    gradient: DVector<f64>,
    step: DVector<f64>,
    /// The variables' box.
    lower: DVector<f64>,
    upper: DVector<f64>,
    /// The columns of `J` that are not all zero, and those of them not held at a bound.
    seen: Vec<usize>,
    free: Vec<usize>,
    /// The rows from each seen column's first entry that is not zero to its last.
    spans: Vec<std::ops::Range<usize>>,
    /// The rows of `J` in use at the current point (the others are zero and not read).
    rows_in_use: usize,
}

impl Default for LmBuffers {
    fn default() -> Self {
        LmBuffers::new(0, 0)
    }
}

impl LmBuffers {
    /// Buffers for `m` residuals and `n` variables.
    pub fn new(m: usize, n: usize) -> Self {
        LmBuffers {
            x: DVector::zeros(n),
            r: DVector::zeros(m),
            j: DMatrix::zeros(m, n),
            trial: DVector::zeros(n),
            r_trial: DVector::zeros(m),
            normal: DMatrix::zeros(n, n),
            factor: DMatrix::zeros(n, n),
            gradient: DVector::zeros(n),
            step: DVector::zeros(n),
            lower: DVector::zeros(n),
            upper: DVector::zeros(n),
            seen: Vec::with_capacity(n),
            free: Vec::with_capacity(n),
            spans: Vec::with_capacity(n),
            rows_in_use: m,
        }
    }

    /// Resizes for `m` residuals and `n` variables (allocating only when a size changes).
    pub fn resize(&mut self, m: usize, n: usize) {
        if self.r.len() != m || self.x.len() != n {
            *self = LmBuffers::new(m, n);
        }
    }

    /// The current point.
    pub fn point(&self) -> &DVector<f64> {
        &self.x
    }

    /// The current point, to write the start into.
    pub fn point_mut(&mut self) -> &mut DVector<f64> {
        &mut self.x
    }

    /// `N = JᵀJ` and `g = Jᵀ r` at the current point, from the dot products of the columns
    /// of `J` that are not all zero (a fit's Jacobian has whole columns of zeros: the joints
    /// of the digits without a target), each pair once (`N` is symmetric), over the rows where
    /// both columns have entries (a digit's joints move its own pad's rows only) among the
    /// rows in use.
    fn normal_equations(&mut self) {
        let rows = self.j.nrows();
        let entries = self.j.as_slice();
        self.seen.clear();
        self.spans.clear();
        for c in 0..self.j.ncols() {
            let column = &entries[c * rows..c * rows + self.rows_in_use];
            if let Some(first) = column.iter().position(|&v| v != 0.0) {
                let last = column.iter().rposition(|&v| v != 0.0).unwrap_or(first);
                self.seen.push(c);
                self.spans.push(first..last + 1);
            }
        }
        self.normal.fill(0.0);
        self.gradient.fill(0.0);
        let column = |c: usize| &entries[c * rows..(c + 1) * rows];
        for (k, &a) in self.seen.iter().enumerate() {
            let span_a = &self.spans[k];
            for (&b, span_b) in self.seen[k..].iter().zip(&self.spans[k..]) {
                let rows = span_a.start.max(span_b.start)..span_a.end.min(span_b.end);
                if rows.is_empty() {
                    continue;
                }
                let v = dot(&column(a)[rows.clone()], &column(b)[rows]);
                self.normal[(a, b)] = v;
                self.normal[(b, a)] = v;
            }
            self.gradient[a] = dot(
                &column(a)[span_a.clone()],
                &self.r.as_slice()[span_a.clone()],
            );
        }
    }
}

/// Projected Levenberg–Marquardt (see the module's documentation).
#[derive(Debug, Clone)]
pub struct LevenbergMarquardt {
    lambda: f64,
    plateau: Plateau,
    stalled: bool,
    buffers: LmBuffers,
}

impl LevenbergMarquardt {
    /// A solver starting at the buffers' point, with `λ = 10⁻³`.
    pub fn new(buffers: LmBuffers) -> Self {
        LevenbergMarquardt {
            lambda: 1e-3,
            plateau: Plateau::default(),
            stalled: false,
            buffers,
        }
    }

    /// The buffers, holding the best point found.
    pub fn into_buffers(self) -> LmBuffers {
        self.buffers
    }
}

fn cost(r: &DVector<f64>) -> f64 {
    0.5 * r.norm_squared()
}

/// `Σ x_k y_k`, in four running sums (which the compiler can keep in vector registers).
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut sums = [0.0; 4];
    let (xs, ys) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = xs
        .remainder()
        .iter()
        .zip(ys.remainder())
        .map(|(a, b)| a * b)
        .sum();
    for (a, b) in xs.zip(ys) {
        for k in 0..4 {
            sums[k] += a[k] * b[k];
        }
    }
    sums.iter().sum::<f64>() + tail
}

/// Solves `A y = b` for a symmetric positive definite `A` (column-major, `n × n`) in place:
/// `A`'s upper triangle becomes the Cholesky factor `U` (`A = UᵀU`, computed column by
/// column, `U_ic = (A_ic − Σ_{k<i} U_ki U_kc) / U_ii`, so every sum runs down two contiguous
/// columns) and `b` becomes `y` (`Uᵀ z = b` forward, then `U y = z` backward). `false` (and
/// `A`, `b` spoiled) when a pivot is not positive.
fn cholesky_solve(u: &mut [f64], n: usize, y: &mut [f64]) -> bool {
    for c in 0..n {
        let (before, from_c) = u.split_at_mut(c * n);
        let column_c = &mut from_c[..n];
        for i in 0..c {
            let column_i = &before[i * n..i * n + n];
            column_c[i] = (column_c[i] - dot(&column_i[..i], &column_c[..i])) / column_i[i];
        }
        let pivot = column_c[c] - dot(&column_c[..c], &column_c[..c]);
        // Not positive, or not a number.
        if pivot.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return false;
        }
        column_c[c] = pivot.sqrt();
    }
    for i in 0..n {
        let column = &u[i * n..i * n + n];
        y[i] = (y[i] - dot(&column[..i], &y[..i])) / column[i];
    }
    for i in (0..n).rev() {
        let column = &u[i * n..i * n + n];
        y[i] /= column[i];
        let yi = y[i];
        for (yk, uk) in y[..i].iter_mut().zip(&column[..i]) {
            *yk -= uk * yi;
        }
    }
    true
}

/// The costs of the last [`PLATEAU_WINDOW`] accepted steps: a fit whose cost falls by less
/// than [`PLATEAU_DECREASE`] of itself over that many steps has stalled (it crawls along a
/// valley it will not leave within its iterations; a fit converging to its targets loses
/// orders of magnitude instead).
#[derive(Debug, Clone, Default)]
struct Plateau {
    costs: [f64; PLATEAU_WINDOW],
    accepted: usize,
    reached: bool,
}

impl Plateau {
    fn record(&mut self, cost: f64) {
        let slot = self.accepted % PLATEAU_WINDOW;
        let earlier = self.costs[slot];
        self.reached =
            self.accepted >= PLATEAU_WINDOW && earlier - cost < PLATEAU_DECREASE * earlier;
        self.costs[slot] = cost;
        self.accepted += 1;
    }

    fn reached(&self) -> bool {
        self.reached
    }
}

impl<O: LeastSquares> Solver<O, LmState> for LevenbergMarquardt {
    fn name(&self) -> &str {
        "projected Levenberg-Marquardt"
    }

    fn init(
        &mut self,
        problem: &mut Problem<O>,
        state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let b = &mut self.buffers;
        problem.problem("evaluate", |p| {
            let (m, n) = p.size();
            if (b.r.len(), b.x.len()) != (m, n) {
                return Err(anyhow::anyhow!(
                    "the buffers are for {} residuals and {} variables; the problem has {m} and {n}",
                    b.r.len(),
                    b.x.len()
                ));
            }
            p.bounds(&mut b.lower, &mut b.upper);
            p.project(&mut b.x);
            p.residuals(&b.x, &mut b.r);
            p.jacobian(&b.x, &mut b.j);
            b.rows_in_use = p.rows_in_use();
            Ok(())
        })?;
        let c = cost(&b.r);
        Ok((state.cost(c), None))
    }

    fn next_iter(
        &mut self,
        problem: &mut Problem<O>,
        state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let b = &mut self.buffers;
        let c = cost(&b.r);
        b.normal_equations();
        // The free variables: seen by a residual, and not held at a bound of the box.
        b.free.clear();
        for &i in &b.seen {
            let g = b.gradient[i];
            let held = (b.x[i] <= b.lower[i] && g > 0.0) || (b.x[i] >= b.upper[i] && g < 0.0);
            if !held {
                b.free.push(i);
            }
        }
        let k = b.free.len();
        for _ in 0..MAX_REJECTIONS {
            let factor = &mut b.factor.as_mut_slice()[..k * k];
            let step = &mut b.step.as_mut_slice()[..k];
            for (column, &q) in b.free.iter().enumerate() {
                for (row, &p) in b.free.iter().enumerate() {
                    factor[row + k * column] = b.normal[(p, q)];
                }
                factor[column + k * column] += self.lambda;
                step[column] = -b.gradient[q];
            }
            if !cholesky_solve(factor, k, step) {
                self.lambda *= 4.0;
                continue;
            }
            b.trial.copy_from(&b.x);
            for (row, &p) in b.free.iter().enumerate() {
                b.trial[p] += step[row];
            }
            let ct = problem.problem("evaluate", |p| {
                p.project(&mut b.trial);
                p.residuals(&b.trial, &mut b.r_trial);
                let ct = cost(&b.r_trial);
                if ct < c {
                    p.jacobian(&b.trial, &mut b.j);
                    b.rows_in_use = p.rows_in_use();
                }
                Ok(ct)
            })?;
            if ct < c {
                self.lambda = (self.lambda / 3.0).max(1e-12);
                std::mem::swap(&mut b.x, &mut b.trial);
                std::mem::swap(&mut b.r, &mut b.r_trial);
                self.plateau.record(ct);
                self.stalled = self.plateau.reached();
                return Ok((state.cost(ct), None));
            }
            self.lambda *= 4.0;
        }
        self.stalled = true;
        Ok((state.cost(c), None))
    }

    fn terminate(&mut self, _state: &LmState) -> TerminationStatus {
        if self.stalled {
            TerminationStatus::Terminated(TerminationReason::SolverConverged)
        } else {
            TerminationStatus::NotTerminated
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use argmin::core::{Executor, State};

    /// Rosenbrock's function as residuals `(10 (y − x²), 1 − x)`, with `x ≤ bound`.
    struct Rosenbrock {
        bound: f64,
    }

    impl LeastSquares for Rosenbrock {
        fn size(&self) -> (usize, usize) {
            (2, 2)
        }
        fn residuals(&self, v: &DVector<f64>, r: &mut DVector<f64>) {
            let (x, y) = (v[0], v[1]);
            r[0] = 10.0 * (y - x * x);
            r[1] = 1.0 - x;
        }
        fn jacobian(&self, v: &DVector<f64>, j: &mut DMatrix<f64>) {
            let x = v[0];
            j[(0, 0)] = -20.0 * x;
            j[(0, 1)] = 10.0;
            j[(1, 0)] = -1.0;
            j[(1, 1)] = 0.0;
        }
        fn project(&self, v: &mut DVector<f64>) {
            v[0] = v[0].min(self.bound);
        }
        fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
            lower.fill(f64::NEG_INFINITY);
            upper.fill(f64::INFINITY);
            upper[0] = self.bound;
        }
    }

    fn solve(bound: f64) -> (DVector<f64>, u64) {
        let mut buffers = LmBuffers::new(2, 2);
        buffers.point_mut().copy_from_slice(&[-1.2, 1.0]);
        let result = Executor::new(Rosenbrock { bound }, LevenbergMarquardt::new(buffers))
            .configure(|s| s.max_iters(200))
            .run()
            .unwrap();
        let iterations = result.state().get_iter();
        (result.solver.into_buffers().point().clone(), iterations)
    }

    #[test]
    fn finds_rosenbrocks_minimum() {
        let (x, iterations) = solve(f64::INFINITY);
        assert!(
            (x[0] - 1.0).abs() < 1e-8 && (x[1] - 1.0).abs() < 1e-8,
            "{x}"
        );
        assert!(iterations < 50, "{iterations} iterations");
    }

    /// With `x ≤ 0.5` the constrained minimum of `100 (y − x²)² + (1 − x)²` is at `x = 0.5`,
    /// `y = 0.25`.
    #[test]
    fn keeps_the_bound() {
        let (x, _) = solve(0.5);
        assert!(
            (x[0] - 0.5).abs() < 1e-12 && (x[1] - 0.25).abs() < 1e-8,
            "{x}"
        );
    }

    #[test]
    fn solves_a_positive_definite_system_in_place() {
        // A = BᵀB + I for a random-looking 7 × 7 B: positive definite, with full columns.
        let bm = DMatrix::from_fn(7, 7, |i, j| ((3 * i + 5 * j) % 11) as f64 - 5.0);
        let original = bm.transpose() * &bm + DMatrix::identity(7, 7);
        let want = DVector::from_fn(7, |i, _| i as f64 - 2.5);
        let mut y = &original * &want;
        let mut a = original.clone();
        assert!(cholesky_solve(a.as_mut_slice(), 7, y.as_mut_slice()));
        assert!((y - want).norm() < 1e-10);
        let mut singular = [1.0, 1.0, 1.0, 1.0];
        assert!(!cholesky_solve(&mut singular, 2, &mut [0.0, 0.0]));
    }
}
