//! The variable vector shared by the solver back ends and the equality rows built from it.
//!
//! Variables, in order: `x = [α, z_1, …, z_k, τ_soft…, a]`, where `z_j` parametrises contact j's
//! force (`f_j = B_j z_j`, see [`ForceParametrisation`]), `τ` are the torsional moments of the
//! soft contacts and `a` the activations.

use super::parametrisation::{ForceParametrisation, PyramidForm};
use super::problem::Problem;
use super::solution::{DirectionSolution, DirectionStatus};
use nalgebra::{DMatrix, Vector3};

/// Where each quantity sits in the variable vector.
#[derive(Debug, Clone)]
pub struct VariableLayout {
    /// Each contact's force parametrisation.
    pub params: Vec<ForceParametrisation>,
    /// Index of the first variable of `z_j`.
    pub force_offset: Vec<usize>,
    /// Index of contact j's torsional moment, for soft contacts.
    pub torsion_index: Vec<Option<usize>>,
    /// Index of the first activation.
    pub activation_offset: usize,
    /// Total number of variables (α included, at index 0).
    pub len: usize,
}

/// Index of α in the variable vector.
pub const ALPHA: usize = 0;

impl VariableLayout {
    /// The layout of `problem` with pyramids in `form`.
    pub fn new(problem: &Problem, form: PyramidForm) -> Self {
        let params: Vec<_> = problem
            .contacts()
            .iter()
            .map(|c| ForceParametrisation::new(c, problem.friction_model(), form))
            .collect();
        let mut next = 1;
        let mut force_offset = Vec::with_capacity(params.len());
        for p in &params {
            force_offset.push(next);
            next += p.dim();
        }
        let mut torsion_index = Vec::with_capacity(params.len());
        for c in problem.contacts() {
            torsion_index.push(c.is_soft().then(|| {
                next += 1;
                next - 1
            }));
        }
        let activation_offset = next;
        VariableLayout {
            params,
            force_offset,
            torsion_index,
            activation_offset,
            len: activation_offset + problem.actuator_count(),
        }
    }

    /// The equality rows without the α column (left zero): `6 + dof` rows,
    ///
    /// ```text
    /// [ 0 | W_1 B_1 … W_k B_k | [0; n_j] (soft) |  0 ]   wrench (α column: −s, set per direction)
    /// [ 0 | J_1ᵀ B_1 … J_kᵀ B_k | J_n,jᵀ (soft) | −M ]   joint equilibrium
    /// ```
    pub fn equality_matrix(&self, problem: &Problem) -> DMatrix<f64> {
        let dof = problem.dof();
        let mut a = DMatrix::zeros(6 + dof, self.len);
        let offsets = problem.jacobian_row_offsets();
        for (j, p) in self.params.iter().enumerate() {
            let w = problem.wrench_map(j);
            for (k, b) in p.basis.iter().enumerate() {
                let col = self.force_offset[j] + k;
                a.view_mut((0, col), (6, 1)).copy_from(&(w * b));
                if let Some(t) = problem.transmission() {
                    let jj = t.jacobian.rows(offsets[j], 3);
                    a.view_mut((6, col), (dof, 1))
                        .copy_from(&(jj.transpose() * b));
                }
            }
            if let Some(col) = self.torsion_index[j] {
                a.view_mut((0, col), (6, 1))
                    .copy_from(&problem.torsion_wrench(j));
                if let Some(t) = problem.transmission() {
                    let row = t.jacobian.row(offsets[j] + 3);
                    a.view_mut((6, col), (dof, 1)).copy_from(&row.transpose());
                }
            }
        }
        if let Some(t) = problem.transmission() {
            let m = &t.actuation.matrix;
            a.view_mut((6, self.activation_offset), (dof, m.ncols()))
                .copy_from(&(-m));
        }
        a
    }

    /// Writes the optimum `x` into `out`: α, contact forces `f_j = B_j z_j`, torsional moments
    /// (0 for point contacts) and activations.
    pub fn write_optimum(&self, x: &[f64], out: &mut DirectionSolution) {
        out.status = DirectionStatus::Optimal;
        out.alpha = Some(x[ALPHA]);
        out.message = None;
        self.write_forces(x, &mut out.contact_forces);
        out.torsional_moments.clear();
        out.torsional_moments
            .extend(self.torsion_index.iter().map(|i| i.map_or(0.0, |i| x[i])));
        out.activations.clear();
        out.activations
            .extend_from_slice(&x[self.activation_offset..self.len]);
    }

    /// Contact forces `f_j = B_j z_j` of a variable vector (or of a ray), into `forces`.
    pub fn write_forces(&self, x: &[f64], forces: &mut Vec<Vector3<f64>>) {
        forces.clear();
        forces.extend(
            self.params
                .iter()
                .zip(&self.force_offset)
                .map(|(p, &o)| p.force(&x[o..o + p.dim()])),
        );
    }
}
