//! The direction LP (or SOCP, for exact cones) solved with the interior-point solver clarabel.
//!
//! The problem is assembled once per grasp in clarabel's form `min qᵀx  s.t.  A x + s = b,
//! s ∈ K` with `q = −e_α`; each direction only overwrites the six entries of the α column
//! (`−s` in the wrench rows) through `update_A`, so the sparsity pattern, the equilibration and
//! the symbolic factorisation are reused.
//!
//! Forces are solved for in units of a force scale `S` (see [`force_scale`]) and activations in
//! units of their bounds: with `f = S f̃`, `α = S α̃`, `τ = S τ̃` and `a_k = c_k ã_k`
//! (`c_k = max(|lower_k|, |upper_k|)`), the wrench and friction rows are unchanged (they are
//! homogeneous in the forces), the caps become `n·f̃ ≤ N/S`, the joint rows
//! `Jᵀ f̃ = Σ_k (c_k/S) M_k ã_k` and the activation bounds `lower_k/c_k ≤ ã_k ≤ upper_k/c_k`
//! (within [−1, 1]). The solver then sees numbers near 1 whatever the units: without this, clarabel's absolute tolerances let a
//! problem with 1e9 N caps stop "solved" at α = 6.4e6 instead of 1e9. Every optimum is then
//! checked against the original problem ([`constraint_violation`]) and by its duality gap; one
//! that fails either is reported `failed`, never `optimal`.

use super::error::MetricError;
use super::layout::{VariableLayout, ALPHA};
use super::parametrisation::{ForceSet, PyramidForm};
use super::problem::Problem;
use super::residual::constraint_violation;
use super::solution::{unbounded_message, DirectionSolution, DirectionStatus, INFEASIBLE_MESSAGE};
use super::DirectionSolver;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::Vector6;

/// Interior-point back end: exact pyramids, cones and soft contacts.
pub struct ClarabelSolver {
    solver: DefaultSolver<f64>,
    layout: VariableLayout,
    /// The problem, to check each optimum against.
    problem: Problem,
    /// The force scale `S` of the module's documentation.
    scale: f64,
    /// The activation scales `c_k`.
    activation_scales: Vec<f64>,
    /// Contact forces along an unboundedness certificate.
    ray_forces: Vec<nalgebra::Vector3<f64>>,
    /// The optimum in the problem's units.
    unscaled: Vec<f64>,
}

/// Largest relative constraint violation and duality gap of an optimum reported `optimal`:
/// clarabel's own tolerances for an "almost solved" problem (1e-4 on feasibility, 5e-5 on the
/// gap), so that the check rejects what is wrong, not what is merely less precise.
const OPTIMUM_TOLERANCE: f64 = 1e-4;

/// The largest finite magnitude of an activation's bounds (0 for a column free both ways, whose
/// reaction is then measured in units of its matrix column).
fn bound_scale(lower: f64, upper: f64) -> f64 {
    [lower, upper]
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The force scale of a problem: for a hand, the median over the actuators of the largest
/// joint torque each produces divided by the largest lever arm (a force the joints can resist;
/// the median, so that one actuator a billion times stronger than the others does not shrink
/// every other force below the solver's tolerances); for the abstract model, whose forces only
/// the caps bound, the largest normal-force cap; 1 when neither gives one.
pub fn force_scale(problem: &Problem) -> f64 {
    let caps = problem
        .contacts()
        .iter()
        .filter_map(|c| c.max_normal_force)
        .fold(0.0, f64::max);
    let scale = match problem.transmission() {
        Some(t) => {
            let a = &t.actuation;
            let lever = t.jacobian.amax();
            let mut forces: Vec<f64> = (0..a.matrix.ncols())
                .map(|k| a.matrix.column(k).amax() * bound_scale(a.lower[k], a.upper[k]))
                .filter(|f| *f > 0.0)
                .map(|f| f / lever)
                .collect();
            forces.sort_by(f64::total_cmp);
            forces.get(forces.len() / 2).copied().unwrap_or(caps)
        }
        None => caps,
    };
    if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        1.0
    }
}

/// Clarabel settings chosen for these small, dense, well-scaled problems:
/// - presolve off and structural zeros kept: `update_A` is refused after presolve has reduced the
///   problem or zeros were dropped, and the α column can hold exact zeros for some directions;
/// - iterative refinement off: it roughly halves the time per solve on these sizes and the
///   direct LDLᵀ solve is accurate enough here (measured: no loss of agreement with a simplex);
/// - tolerances 1e-10 instead of 1e-8: α then agrees with an exact simplex to about 1e-8
///   relative (default tolerances give ~1e-6) for about 10 % more time, which the metric's
///   comparisons (pyramid vs cone, backend vs backend) need;
/// - equilibration on (defaults): moment arms (mm), forces (N) and lever arms differ by orders
///   of magnitude;
/// - single thread and no output: the metric runs inside a parallel search loop.
fn settings() -> DefaultSettings<f64> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .iterative_refinement_enable(false)
        .tol_gap_abs(1e-10)
        .tol_gap_rel(1e-10)
        .tol_feas(1e-10)
        .tol_ktratio(1e-8)
        .max_iter(200)
        .max_threads(1)
        .build()
        .expect("static clarabel settings are valid")
}

/// Sparse triplets collected row by row; the rows of each cone are contiguous.
struct Rows {
    entries: Vec<(usize, usize, f64)>,
    b: Vec<f64>,
}

impl Rows {
    fn push(&mut self, row: &[(usize, f64)], b: f64) {
        let r = self.b.len();
        self.entries
            .extend(row.iter().filter(|e| e.1 != 0.0).map(|&(c, v)| (r, c, v)));
        self.b.push(b);
    }
}

impl ClarabelSolver {
    /// Assembles `problem` (pyramids in `form`) for repeated direction solves.
    pub fn new(problem: &Problem, form: PyramidForm) -> Result<Self, MetricError> {
        let layout = VariableLayout::new(problem, form);
        let n = layout.len;
        let scale = force_scale(problem);
        let activation_scales: Vec<f64> = problem.transmission().map_or(Vec::new(), |t| {
            let a = &t.actuation;
            (0..a.matrix.ncols())
                .map(|k| {
                    Some(a.lower[k].abs().max(a.upper[k].abs()))
                        .filter(|c| *c > 0.0)
                        .unwrap_or(1.0)
                })
                .collect()
        });
        let mut eq = layout.equality_matrix(problem);
        // Joint rows: Jᵀ f̃ − Σ_k (c_k/S) M_k ã_k = 0.
        for (k, c) in activation_scales.iter().enumerate() {
            eq.column_mut(layout.activation_offset + k)
                .scale_mut(c / scale);
        }
        let mut rows = Rows {
            entries: Vec::new(),
            b: Vec::new(),
        };
        // Zero cone: wrench and joint rows. The α column's wrench entries are kept explicitly
        // (six of them, in rows 0..6) and set to a generic direction so that the equilibration
        // sees a dense column; each solve overwrites them.
        let generic = -1.0 / 6f64.sqrt();
        for r in 0..eq.nrows() {
            let mut row: Vec<(usize, f64)> = (1..n).map(|c| (c, eq[(r, c)])).collect();
            if r < 6 {
                rows.entries.push((r, ALPHA, generic));
            }
            row.retain(|e| e.1 != 0.0);
            rows.push(&row, 0.0);
        }
        let zero_rows = rows.b.len();
        // Nonnegative cone (b − A x ≥ 0).
        for (j, p) in layout.params.iter().enumerate() {
            let o = layout.force_offset[j];
            let contact = &problem.contacts()[j];
            match &p.set {
                ForceSet::Nonnegative => {
                    for k in 0..p.dim() {
                        rows.push(&[(o + k, -1.0)], 0.0);
                    }
                }
                ForceSet::Facets(g) => {
                    for gk in g {
                        rows.push(&[(o, -gk.x), (o + 1, -gk.y), (o + 2, -gk.z)], 0.0);
                    }
                }
                ForceSet::Cone { .. } => {}
            }
            let normal: Vec<(usize, f64)> = p
                .normal_row()
                .iter()
                .enumerate()
                .map(|(k, &v)| (o + k, v))
                .collect();
            if let Some(cap) = contact.max_normal_force {
                rows.push(&normal, cap / scale);
            }
            if let Some(t) = layout.torsion_index[j] {
                let gamma = contact.torsional_friction;
                for sign in [1.0, -1.0] {
                    let mut row: Vec<_> = normal.iter().map(|&(c, v)| (c, -gamma * v)).collect();
                    row.push((t, sign));
                    rows.push(&row, 0.0);
                }
            }
        }
        if let Some(t) = problem.transmission() {
            let act = &t.actuation;
            for (i, c) in activation_scales.iter().enumerate() {
                let col = layout.activation_offset + i;
                if act.upper[i].is_finite() {
                    rows.push(&[(col, 1.0)], act.upper[i] / c);
                }
                if act.lower[i].is_finite() {
                    rows.push(&[(col, -1.0)], -act.lower[i] / c);
                }
            }
        }
        let nonneg_rows = rows.b.len() - zero_rows;
        // Second-order cones: (μ n·f, t1·f, t2·f) ∈ SOC for exact-cone contacts.
        let mut soc = 0;
        for (j, p) in layout.params.iter().enumerate() {
            if let ForceSet::Cone { friction, frame } = &p.set {
                let o = layout.force_offset[j];
                for (scale, axis) in [(*friction, frame.normal), (1.0, frame.t1), (1.0, frame.t2)] {
                    let v = axis * -scale;
                    rows.push(&[(o, v.x), (o + 1, v.y), (o + 2, v.z)], 0.0);
                }
                soc += 1;
            }
        }

        let m = rows.b.len();
        let a = to_csc(m, n, rows.entries);
        let mut cones = vec![SupportedConeT::ZeroConeT(zero_rows)];
        if nonneg_rows > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(nonneg_rows));
        }
        cones.extend((0..soc).map(|_| SupportedConeT::SecondOrderConeT(3)));
        let p = CscMatrix::zeros((n, n));
        let mut q = vec![0.0; n];
        q[ALPHA] = -1.0;
        let solver = DefaultSolver::new(&p, &q, &a, &rows.b, &cones, settings())
            .map_err(|e| MetricError::Solver(e.to_string()))?;
        Ok(ClarabelSolver {
            solver,
            layout,
            problem: problem.clone(),
            scale,
            activation_scales,
            ray_forces: Vec::new(),
            unscaled: Vec::new(),
        })
    }
}

/// Indices in `A.nzval` of the α column's six wrench-row entries: column 0 comes first and holds
/// exactly those entries, sorted by row.
const ALPHA_ENTRIES: [usize; 6] = [0, 1, 2, 3, 4, 5];

/// Builds a CSC matrix from triplets at distinct positions.
fn to_csc(m: usize, n: usize, mut entries: Vec<(usize, usize, f64)>) -> CscMatrix<f64> {
    entries.sort_by_key(|&(r, c, _)| (c, r));
    let mut colptr = vec![0; n + 1];
    for &(_, c, _) in &entries {
        colptr[c + 1] += 1;
    }
    for c in 0..n {
        colptr[c + 1] += colptr[c];
    }
    let rowval = entries.iter().map(|e| e.0).collect();
    let nzval = entries.iter().map(|e| e.2).collect();
    CscMatrix::new(m, n, colptr, rowval, nzval)
}

impl DirectionSolver for ClarabelSolver {
    fn solve_direction_into(&mut self, s: &Vector6<f64>, out: &mut DirectionSolution) {
        let values = [-s[0], -s[1], -s[2], -s[3], -s[4], -s[5]];
        if let Err(e) = self
            .solver
            .update_A(&std::iter::zip(ALPHA_ENTRIES.iter(), values.iter()))
        {
            return out.set_without_optimum(
                DirectionStatus::Failed,
                format!("clarabel refused the direction update: {e}"),
            );
        }
        self.solver.solve();
        let sol = &self.solver.solution;
        match sol.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                // Back to the problem's units: α, forces and moments times S, activations
                // times c_k.
                self.unscaled.clear();
                self.unscaled.extend_from_slice(&sol.x);
                let (forces, activations) =
                    self.unscaled.split_at_mut(self.layout.activation_offset);
                forces.iter_mut().for_each(|x| *x *= self.scale);
                activations
                    .iter_mut()
                    .zip(&self.activation_scales)
                    .for_each(|(x, c)| *x *= c);
                let gap = (sol.obj_val - sol.obj_val_dual).abs();
                self.layout.write_optimum(&self.unscaled, out);
                let violation = constraint_violation(&self.problem, s, out);
                let alpha = out.alpha.unwrap_or(f64::NAN).abs();
                let trusted = violation <= OPTIMUM_TOLERANCE * self.scale.max(alpha).max(1.0)
                    && gap <= OPTIMUM_TOLERANCE * sol.obj_val.abs().max(1.0);
                if !trusted {
                    out.set_without_optimum(
                        DirectionStatus::Failed,
                        format!(
                            "clarabel's optimum fails the check (constraint violation {violation:.3e}, relative duality gap {:.3e})",
                            gap / sol.obj_val.abs().max(1.0)
                        ),
                    );
                }
            }
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
                self.layout.write_forces(&sol.x, &mut self.ray_forces);
                out.set_without_optimum(
                    DirectionStatus::Unbounded,
                    unbounded_message(&self.ray_forces, self.problem.transmission().is_some()),
                )
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                out.set_without_optimum(DirectionStatus::Infeasible, INFEASIBLE_MESSAGE.into())
            }
            other => out.set_without_optimum(
                DirectionStatus::Failed,
                format!("clarabel stopped without a solution: {other:?}"),
            ),
        }
    }
}
