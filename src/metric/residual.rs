//! An independent check of an optimum: how far it is from satisfying every constraint.

use super::friction::{pyramid_edges, pyramid_facet_normals, FrictionModel};
use super::problem::Problem;
use super::solution::DirectionSolution;
use nalgebra::{DVector, Vector6};

/// The largest violation of any constraint of `problem` along direction `s` by an optimal
/// `solution`, in the constraint's own units (N, N·m):
///
/// - wrench balance `‖Σ W_j f_j + Σ τ_j [0; n_j] − α s‖∞`;
/// - joint equilibrium `‖Jᵀ [f; τ] − M a‖∞`;
/// - friction: `−ĝ_k·f_j` per unit facet normal of the pyramid, `‖f_t‖ − μ f_n` for the cone,
///   `‖f_t‖` and `−f_n` for μ = 0;
/// - `|τ_j| − γ_j f_n,j`, `f_n,j − N_j`;
/// - `(lower_i − a_i) m_i` and `(a_i − upper_i) m_i`, `m_i = max_r |M_ri|`: the torque an
///   actuator is made to apply beyond its bounds (an activation a little past the bound of a
///   strong actuator is a large torque).
///
/// It uses only the forces, moments and activations, not the back end's variables, so it checks
/// any back end. Returns +∞ for a solution that is not optimal.
pub fn constraint_violation(
    problem: &Problem,
    s: &Vector6<f64>,
    solution: &DirectionSolution,
) -> f64 {
    let Some(alpha) = solution.alpha else {
        return f64::INFINITY;
    };
    let f = &solution.contact_forces;
    let tau = &solution.torsional_moments;
    let mut worst: f64 = 0.0;
    let mut wrench = -s * alpha;
    for (j, c) in problem.contacts().iter().enumerate() {
        wrench += problem.wrench_map(j) * f[j] + problem.torsion_wrench(j) * tau[j];
        let frame = c.frame();
        let fn_ = frame.normal.dot(&f[j]);
        let ft = (f[j] - frame.normal * fn_).norm();
        if c.friction == 0.0 {
            worst = worst.max(ft).max(-fn_);
        } else {
            match problem.friction_model() {
                FrictionModel::Pyramid { sides } => {
                    let edges = pyramid_edges(&frame, c.friction, sides);
                    for g in pyramid_facet_normals(&edges) {
                        worst = worst.max(-g.normalize().dot(&f[j]));
                    }
                }
                FrictionModel::Cone => worst = worst.max(ft - c.friction * fn_),
            }
        }
        worst = worst.max(tau[j].abs() - c.torsional_friction * fn_);
        if let Some(cap) = c.max_normal_force {
            worst = worst.max(fn_ - cap);
        }
    }
    worst = worst.max(wrench.amax());
    if let Some(t) = problem.transmission() {
        let offsets = problem.jacobian_row_offsets();
        let mut load = DVector::zeros(t.jacobian.nrows());
        for (j, c) in problem.contacts().iter().enumerate() {
            load.rows_mut(offsets[j], 3).copy_from(&f[j]);
            if c.is_soft() {
                load[offsets[j] + 3] = tau[j];
            }
        }
        let a = DVector::from_column_slice(&solution.activations);
        let joint = t.jacobian.transpose() * load - &t.actuation.matrix * &a;
        worst = worst.max(joint.amax());
        for i in 0..a.len() {
            // In torque: how much beyond its bounds the actuator is made to act.
            let reach = t.actuation.matrix.column(i).amax();
            worst = worst
                .max((t.actuation.lower[i] - a[i]) * reach)
                .max((a[i] - t.actuation.upper[i]) * reach);
        }
    }
    worst
}
