//! The grasp quality over a task: `Q = min_i α_i / ‖t_i‖`.

use super::error::MetricError;
use super::problem::check_task_wrench;
use super::solution::{DirectionSolution, DirectionStatus};
use super::DirectionSolver;
use nalgebra::Vector6;

/// One task wrench's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionOutcome {
    /// The task wrench `t_i` (6 numbers: force, torque).
    pub task: Vector6<f64>,
    /// `α_i / ‖t_i‖` when optimal.
    pub ratio: Option<f64>,
    /// The LP's optimum along `s_i = t_i / ‖t_i‖`.
    pub solution: DirectionSolution,
}

/// The quality of a grasp over a task.
#[derive(Debug, Clone, PartialEq)]
pub struct Quality {
    /// `Q = min_i α_i/‖t_i‖` over the optimal directions (unbounded ones never limit it); `None`
    /// when no direction is optimal or any is infeasible or failed.
    pub quality: Option<f64>,
    /// Index of the task wrench that attains `Q`.
    pub limiting_task: Option<usize>,
    /// Every task wrench's outcome, in task order.
    pub directions: Vec<DirectionOutcome>,
}

/// Evaluates `Q` for the task wrenches `tasks` (each finite and non-zero) with one solver that
/// was built once for the grasp and is re-solved per direction.
pub fn evaluate_quality(
    solver: &mut dyn DirectionSolver,
    tasks: &[Vector6<f64>],
) -> Result<Quality, MetricError> {
    if tasks.is_empty() {
        return Err(MetricError::invalid(
            "task",
            "at least one task wrench is required",
        ));
    }
    for (i, t) in tasks.iter().enumerate() {
        check_task_wrench(i, t)?;
    }
    let directions: Vec<DirectionOutcome> = tasks
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let norm = t.norm();
            let mut solution = DirectionSolution::default();
            solver.solve_task_direction(i, &(t / norm), &mut solution);
            DirectionOutcome {
                task: *t,
                ratio: solution.alpha.map(|a| a / norm),
                solution,
            }
        })
        .collect();
    let blocked = directions.iter().any(|d| {
        matches!(
            d.solution.status,
            DirectionStatus::Infeasible | DirectionStatus::Failed
        )
    });
    let limiting = directions
        .iter()
        .enumerate()
        .filter_map(|(i, d)| d.ratio.map(|r| (i, r)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let (quality, limiting_task) = match limiting {
        Some((i, r)) if !blocked => (Some(r), Some(i)),
        _ => (None, None),
    };
    Ok(Quality {
        quality,
        limiting_task,
        directions,
    })
}
