//! What limits a task direction: the actuators at their force limits, the contacts at their
//! friction or normal-force limits, the passive constraints that carry load, and how much α
//! grows per newton of each binding actuator's maximum force.
//!
//! The direction is solved again with clarabel, whose optimum lies in the relative interior of
//! the optimal face (an actuator reported saturated is saturated in every optimum), and whose
//! duals give `∂α/∂lower_a`, `∂α/∂upper_a` for each activation's bounds
//! ([`ClarabelSolver::activation_bound_sensitivities`]). Actuator `a` has force limits
//! `[lo, hi]` and maximum force `F = max(|lo|, |hi|)`; its activation bounds are `[l, u] =
//! s [lo, hi] / F` and its column `s F m_a` ([`super::assemble`]). Raising `F` to `F + δ`
//! with both limits in proportion (a forcerange scaled by `1 + δ/F`) is the same LP as
//! keeping the column and scaling the bounds by `1 + δ/F`, so
//!
//! ```text
//! dα/dF = (u ∂α/∂u + l ∂α/∂l) / F      (N of α per N of maximum force)
//! ```
//!
//! A contact is at its friction limit when its force lies on a facet of its pyramid
//! (`min_k g_k·f ≤ 1e-6 ‖g_k‖ ‖f‖`), at its normal-force limit when `n·f` is within 1e-6 of
//! its cap, and unloaded when `n·f ≤ 1e-6 α`.

use super::assemble::Score;
use super::results::actuator_names;
use super::scene::Scene;
use super::GraspError;
use crate::metric::{
    pyramid_edges, pyramid_facet_normals, ClarabelSolver, DirectionSolver, DirectionStatus,
    FrictionModel, PyramidForm,
};
use serde::Serialize;

/// Relative tolerance of "at a limit".
const AT_LIMIT: f64 = 1e-6;

/// An actuator at one of its force limits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Saturated {
    /// The actuator's name.
    pub actuator: String,
    /// `upper` or `lower`: which activation bound it sits on.
    pub bound: &'static str,
    /// Its activation.
    pub activation: f64,
}

/// How α grows with one actuator's maximum force.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// The actuator's name.
    pub actuator: String,
    /// Its maximum force `F` (N).
    pub max_force: f64,
    /// `dα/dF` (N of α per N of maximum force).
    pub alpha_per_newton: f64,
}

/// A passive constraint that carries load.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadedConstraint {
    /// The constraint, as the results name it.
    pub constraint: String,
    /// Its reaction (N·m).
    pub reaction: f64,
}

/// What limits one task direction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DirectionLimits {
    /// The direction's label (`+y`, `task wrench 3`).
    pub direction: String,
    /// Its task wrench index.
    pub task: usize,
    /// α along it (N or N·m per unit direction).
    pub alpha: f64,
    /// Actuators at a force limit.
    pub saturated: Vec<Saturated>,
    /// Contacts (indices) whose force lies on their friction pyramid's boundary.
    pub friction_limited: Vec<usize>,
    /// Contacts at their normal-force cap.
    pub normal_limited: Vec<usize>,
    /// Contacts that carry no normal force.
    pub unloaded: Vec<usize>,
    /// Passive constraints carrying load.
    pub passive: Vec<LoadedConstraint>,
    /// Binding actuators, largest effect first.
    pub sensitivities: Vec<Sensitivity>,
}

impl DirectionLimits {
    /// One sentence: "weak along +y (α = 12.300): FDI and APB saturate; contact 1 at its
    /// friction limit; +1 N on APB gives +0.310".
    pub fn sentence(&self) -> String {
        let mut parts = Vec::new();
        let names = |v: Vec<String>| match v.len() {
            0 => String::new(),
            1 => v[0].clone(),
            _ => format!("{} and {}", v[..v.len() - 1].join(", "), v[v.len() - 1]),
        };
        if !self.saturated.is_empty() {
            let verb = if self.saturated.len() == 1 {
                "saturates"
            } else {
                "saturate"
            };
            parts.push(format!(
                "{} {verb}",
                names(self.saturated.iter().map(|s| s.actuator.clone()).collect())
            ));
        } else {
            parts.push("no actuator saturates".to_string());
        }
        let contacts = |v: &[usize], what: &str| {
            (!v.is_empty()).then(|| {
                let plural = if v.len() == 1 { "contact" } else { "contacts" };
                format!(
                    "{plural} {} {what}",
                    names(v.iter().map(|j| j.to_string()).collect())
                )
            })
        };
        parts.extend(contacts(&self.friction_limited, "at the friction limit"));
        parts.extend(contacts(&self.normal_limited, "at the normal-force limit"));
        parts.extend(contacts(&self.unloaded, "unloaded"));
        for p in &self.passive {
            parts.push(format!("{} carries {:.3} N·m", p.constraint, p.reaction));
        }
        if self.sensitivities.is_empty() {
            parts.push("no actuator's maximum force binds".to_string());
        } else {
            let gains: Vec<String> = self
                .sensitivities
                .iter()
                .map(|s| format!("+1 N on {} gives {:+.3}", s.actuator, s.alpha_per_newton))
                .collect();
            parts.push(gains.join(", "));
        }
        format!(
            "weak along {} (α = {:.3}): {}",
            self.direction,
            self.alpha,
            parts.join("; ")
        )
    }
}

/// What limits task wrench `i` of a scored grasp (see the module's documentation), labelled
/// `label`; `None` when its direction has no optimum (unbounded, infeasible, failed). An error
/// for the exact cone (the explanation reads the pyramid's facets).
pub fn direction_limits(
    scene: &Scene,
    score: &Score,
    i: usize,
    label: &str,
) -> Result<Option<DirectionLimits>, GraspError> {
    let problem = &score.problem;
    let FrictionModel::Pyramid { sides } = problem.friction_model() else {
        return Err(GraspError::invalid(
            "metric.friction_model",
            "the explanation needs the friction pyramid (friction_model \"pyramid\")",
        ));
    };
    let t = score.wrenches[i];
    let s = t / t.norm();
    let mut solver = ClarabelSolver::new(problem, PyramidForm::Facets)?;
    let solution = solver.solve_direction(&s);
    let (DirectionStatus::Optimal, Some(alpha)) = (solution.status, solution.alpha) else {
        return Ok(None);
    };
    let duals = solver.activation_bound_sensitivities();
    let world = &scene.world;
    let names = actuator_names(world);
    let nu = world.hand.actuators.len();
    let Some(transmission) = problem.transmission() else {
        return Err(GraspError::invalid(
            "hand",
            "the explanation needs the hand's transmission",
        ));
    };
    let actuation = &transmission.actuation;
    let mut saturated = Vec::new();
    let mut sensitivities = Vec::new();
    for (a, name) in names.iter().enumerate().take(nu) {
        let Some([lo, hi]) = world.hand.actuators[a].force_limits() else {
            continue;
        };
        let max_force = lo.abs().max(hi.abs());
        if max_force == 0.0 {
            continue;
        }
        let (l, u) = (actuation.lower[a], actuation.upper[a]);
        let x = solution.activations[a];
        let tol = AT_LIMIT * (u - l).abs().max(1.0);
        // At a force limit: on a bound that is a non-zero force (a tendon at 0 is slack).
        if u - l > tol {
            if (u - x).abs() <= tol && u != 0.0 {
                saturated.push(Saturated {
                    actuator: name.clone(),
                    bound: "upper",
                    activation: x,
                });
            } else if (x - l).abs() <= tol && l != 0.0 {
                saturated.push(Saturated {
                    actuator: name.clone(),
                    bound: "lower",
                    activation: x,
                });
            }
        }
        let [dl, du] = duals[a];
        let gain = (u * du + l * dl) / max_force;
        if gain.abs() > AT_LIMIT * alpha.abs().max(1.0) / max_force {
            sensitivities.push(Sensitivity {
                actuator: name.clone(),
                max_force,
                alpha_per_newton: gain,
            });
        }
    }
    sensitivities.sort_by(|a, b| {
        b.alpha_per_newton
            .abs()
            .total_cmp(&a.alpha_per_newton.abs())
    });
    let mut friction_limited = Vec::new();
    let mut normal_limited = Vec::new();
    let mut unloaded = Vec::new();
    for (j, (c, f)) in problem
        .contacts()
        .iter()
        .zip(&solution.contact_forces)
        .enumerate()
    {
        let normal = c.normal.dot(f);
        if normal <= AT_LIMIT * alpha.abs().max(1.0) {
            unloaded.push(j);
            continue;
        }
        if c.friction > 0.0 {
            let facets = pyramid_facet_normals(&pyramid_edges(&c.frame(), c.friction, sides));
            if facets
                .iter()
                .any(|g| g.dot(f) <= AT_LIMIT * g.norm() * f.norm())
            {
                friction_limited.push(j);
            }
        }
        if c.max_normal_force
            .is_some_and(|cap| normal >= cap * (1.0 - AT_LIMIT))
        {
            normal_limited.push(j);
        }
    }
    let passive = score
        .reactions
        .iter()
        .zip(&solution.activations[nu..])
        .filter(|(_, r)| r.abs() > 1e-9)
        .map(|(r, &reaction)| LoadedConstraint {
            constraint: r.describe(&world.hand),
            reaction,
        })
        .collect();
    Ok(Some(DirectionLimits {
        direction: label.to_string(),
        task: i,
        alpha,
        saturated,
        friction_limited,
        normal_limited,
        unloaded,
        passive,
        sensitivities,
    }))
}
