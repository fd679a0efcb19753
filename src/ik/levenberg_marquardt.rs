//! A projected Levenberg–Marquardt solver for argmin.
//!
//! For residuals `r(x)` with Jacobian `J`, each iteration solves
//! `(JᵀJ + λ I) δ = −Jᵀ r` over the free variables (a variable at a bound of its box whose
//! descent direction `−(Jᵀ r)_i` points out of the box is held: an active set), projects the
//! trial point onto the feasible set (`x' = P(x + δ)`, the problem's [`Project`]) and accepts it when the cost `½‖r‖²` falls, dividing `λ` by 3;
//! otherwise it multiplies `λ` by 4 and tries again, up to 12 times, after which the iteration
//! stops (a local minimum: no step of any length lowers the cost). `λ I` (rather than
//! Marquardt's `λ diag(JᵀJ)`) keeps variables that no residual sees where they are, which suits
//! a redundant hand.

use argmin::core::{
    Error, IterState, Jacobian, Operator, Problem, Solver, State, TerminationReason,
    TerminationStatus, KV,
};
use nalgebra::{DMatrix, DVector};

/// The feasible set of the variables: a box, and `project` moves a point into the whole set.
pub trait Project {
    /// Moves `x` into the feasible set.
    fn project(&self, x: &mut DVector<f64>);

    /// The box `lower ≤ x ≤ upper` (infinite where unbounded).
    fn bounds(&self) -> (DVector<f64>, DVector<f64>);
}

/// The solver's state type.
pub type LmState = IterState<DVector<f64>, (), DMatrix<f64>, (), DVector<f64>, f64>;

/// Projected Levenberg–Marquardt (see the module's documentation).
#[derive(Debug, Clone)]
pub struct LevenbergMarquardt {
    lambda: f64,
    stalled: bool,
}

impl Default for LevenbergMarquardt {
    fn default() -> Self {
        LevenbergMarquardt {
            lambda: 1e-3,
            stalled: false,
        }
    }
}

fn cost(r: &DVector<f64>) -> f64 {
    0.5 * r.norm_squared()
}

impl<O> Solver<O, LmState> for LevenbergMarquardt
where
    O: Operator<Param = DVector<f64>, Output = DVector<f64>>
        + Jacobian<Param = DVector<f64>, Jacobian = DMatrix<f64>>
        + Project,
{
    fn name(&self) -> &str {
        "projected Levenberg-Marquardt"
    }

    fn init(
        &mut self,
        problem: &mut Problem<O>,
        mut state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let mut x = state
            .take_param()
            .ok_or_else(|| anyhow::anyhow!("Levenberg-Marquardt needs a starting point"))?;
        problem.problem("project", |p| {
            p.project(&mut x);
            Ok(())
        })?;
        let r = problem.apply(&x)?;
        let c = cost(&r);
        Ok((state.param(x).residuals(r).cost(c), None))
    }

    fn next_iter(
        &mut self,
        problem: &mut Problem<O>,
        state: LmState,
    ) -> Result<(LmState, Option<KV>), Error> {
        let x = state
            .get_param()
            .ok_or_else(|| anyhow::anyhow!("no parameter"))?
            .clone();
        let r = state
            .get_residuals()
            .ok_or_else(|| anyhow::anyhow!("no residuals"))?
            .clone();
        let c = cost(&r);
        let j = problem.jacobian(&x)?;
        let jt = j.transpose();
        let mut normal = &jt * &j;
        let mut gradient = &jt * &r;
        let n = x.len();
        let (lower, upper) = problem.problem("bounds", |p| Ok(p.bounds()))?;
        for i in 0..n {
            let held =
                (x[i] <= lower[i] && gradient[i] > 0.0) || (x[i] >= upper[i] && gradient[i] < 0.0);
            if held {
                normal.row_mut(i).fill(0.0);
                normal.column_mut(i).fill(0.0);
                normal[(i, i)] = 1.0;
                gradient[i] = 0.0;
            }
        }
        for _ in 0..12 {
            let damped = &normal + DMatrix::identity(n, n) * self.lambda;
            let Some(cholesky) = damped.cholesky() else {
                self.lambda *= 4.0;
                continue;
            };
            let step = cholesky.solve(&(-&gradient));
            let mut trial = &x + step;
            problem.problem("project", |p| {
                p.project(&mut trial);
                Ok(())
            })?;
            let rt = problem.apply(&trial)?;
            let ct = cost(&rt);
            if ct < c {
                self.lambda = (self.lambda / 3.0).max(1e-12);
                return Ok((state.param(trial).residuals(rt).cost(ct), None));
            }
            self.lambda *= 4.0;
        }
        self.stalled = true;
        Ok((state.param(x).residuals(r).cost(c), None))
    }

    fn terminate(&mut self, _state: &LmState) -> TerminationStatus {
        if self.stalled {
            TerminationStatus::Terminated(TerminationReason::SolverConverged)
        } else {
            TerminationStatus::NotTerminated
        }
    }
}
