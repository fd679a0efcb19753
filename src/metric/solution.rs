//! The outcome of one direction LP.

use nalgebra::Vector3;
use serde::Serialize;

/// How one direction LP ended. Statuses are values: no outcome of a solve is an error or a panic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum DirectionStatus {
    /// A maximal α was found.
    Optimal,
    /// α is unbounded (+∞): some contact force is resisted by no joint (or uncapped in the
    /// abstract model). Never limits the quality.
    Unbounded,
    /// No feasible point: the activation bounds force torques that no contact force can balance.
    Infeasible,
    /// The solver stopped without an answer (iteration limit, numerical trouble).
    Failed,
}

/// The optimum of one direction LP: α and the forces and activations that achieve it.
///
/// A solver writes into one of these with `solve_direction_into`, reusing its vectors, so that a
/// loop over directions allocates nothing once they have grown.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionSolution {
    /// How the solve ended.
    pub status: DirectionStatus,
    /// The maximal α (`Some` only when optimal).
    pub alpha: Option<f64>,
    /// Optimal contact forces (force each finger applies to the object), world frame; empty
    /// unless optimal.
    pub contact_forces: Vec<Vector3<f64>>,
    /// Optimal torsional moments about each contact normal (0 for point contacts); empty unless
    /// optimal.
    pub torsional_moments: Vec<f64>,
    /// Optimal activations, one per actuator; empty unless optimal.
    pub activations: Vec<f64>,
    /// A human-readable explanation for a status other than optimal.
    pub message: Option<String>,
}

impl Default for DirectionSolution {
    /// An empty solution (status failed, nothing solved yet).
    fn default() -> Self {
        DirectionSolution {
            status: DirectionStatus::Failed,
            alpha: None,
            contact_forces: Vec::new(),
            torsional_moments: Vec::new(),
            activations: Vec::new(),
            message: None,
        }
    }
}

impl DirectionSolution {
    /// Sets a non-optimal outcome with its explanation.
    pub fn set_without_optimum(&mut self, status: DirectionStatus, message: String) {
        self.status = status;
        self.alpha = None;
        self.contact_forces.clear();
        self.torsional_moments.clear();
        self.activations.clear();
        self.message = Some(message);
    }
}

/// The explanation of an infeasible direction.
pub const INFEASIBLE_MESSAGE: &str =
    "infeasible: the activation bounds force joint torques that no contact force can balance";

/// The explanation of an unbounded direction, naming the contacts whose forces grow without
/// limit along the solver's certificate ray (`ray_forces[j]` is contact j's force on the ray).
pub fn unbounded_message(ray_forces: &[Vector3<f64>], has_transmission: bool) -> String {
    let largest = ray_forces.iter().map(|f| f.norm()).fold(0.0, f64::max);
    let named: Vec<String> = ray_forces
        .iter()
        .enumerate()
        .filter(|(_, f)| largest > 0.0 && f.norm() > 1e-6 * largest)
        .map(|(j, _)| format!("contact {j}"))
        .collect();
    let who = if named.is_empty() {
        "a contact".to_string()
    } else {
        named.join(", ")
    };
    if has_transmission {
        format!("unbounded: the force at {who} is resisted by no joint (it passes through every joint axis, or no joint is behind the contact)")
    } else {
        format!("unbounded: the force at {who} has no max_normal_force cap in the abstract contact model")
    }
}
