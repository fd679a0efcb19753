//! Helpers shared by the integration tests.
#![allow(dead_code)]

use nalgebra::Vector6;
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolution, Problem, PyramidForm, Quality,
};

/// A pure force as a 6-D wrench.
pub fn force(x: f64, y: f64, z: f64) -> Vector6<f64> {
    Vector6::new(x, y, z, 0.0, 0.0, 0.0)
}

/// Solves one direction (normalised here) with clarabel in the given pyramid form.
pub fn solve(problem: &Problem, direction: &Vector6<f64>, form: PyramidForm) -> DirectionSolution {
    use tendongrasp::metric::DirectionSolver;
    let mut solver = ClarabelSolver::new(problem, form).expect("solver setup");
    solver.solve_direction(&direction.normalize())
}

/// The maximal α along a direction (panics unless optimal).
pub fn alpha(problem: &Problem, direction: &Vector6<f64>) -> f64 {
    let s = solve(problem, direction, PyramidForm::Facets);
    s.alpha
        .unwrap_or_else(|| panic!("expected an optimal direction, got {:?}", s))
}

/// Q of a task with clarabel.
pub fn quality(problem: &Problem, task: &[Vector6<f64>]) -> Quality {
    let mut solver = ClarabelSolver::new(problem, PyramidForm::Facets).expect("solver setup");
    evaluate_quality(&mut solver, task).expect("valid task")
}

/// `|a − b| ≤ tol · max(1, |a|, |b|)`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}
