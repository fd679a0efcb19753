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
#[derive(Debug, Clone, PartialEq, Default)]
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
    let mut quality = Quality::default();
    evaluate_quality_into(solver, tasks, &mut quality)?;
    Ok(quality)
}

/// [`evaluate_quality`] into `out`, reusing its directions' vectors: a search that evaluates
/// many candidates with one solver (moved between them by
/// [`crate::metric::SimplexSolver::update_problem`]) and one `Quality` allocates nothing per
/// direction once the vectors have grown, except the message of a direction that is not
/// optimal. On an error (an empty task, a zero or non-finite wrench) `out` is left unchanged.
///
/// Each task wrench `t_i` is solved along `s_i = t_i/‖t_i‖` with
/// [`DirectionSolver::solve_task_direction`]; `Q = min_i α_i/‖t_i‖` over the optimal
/// directions, and no `Q` if any direction is infeasible or failed.
pub fn evaluate_quality_into(
    solver: &mut dyn DirectionSolver,
    tasks: &[Vector6<f64>],
    out: &mut Quality,
) -> Result<(), MetricError> {
    if tasks.is_empty() {
        return Err(MetricError::invalid(
            "task",
            "at least one task wrench is required",
        ));
    }
    for (i, t) in tasks.iter().enumerate() {
        check_task_wrench(i, t)?;
    }
    out.directions.truncate(tasks.len());
    for (i, t) in tasks.iter().enumerate() {
        if i == out.directions.len() {
            out.directions.push(DirectionOutcome {
                task: *t,
                ratio: None,
                solution: DirectionSolution::default(),
            });
        }
        let norm = t.norm();
        let d = &mut out.directions[i];
        solver.solve_task_direction(i, &(t / norm), &mut d.solution);
        d.task = *t;
        d.ratio = d.solution.alpha.map(|a| a / norm);
    }
    let directions = &out.directions;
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
    (out.quality, out.limiting_task) = match limiting {
        Some((i, r)) if !blocked => (Some(r), Some(i)),
        _ => (None, None),
    };
    Ok(())
}
