//! The direction LP (or SOCP, for exact cones) solved with the interior-point solver clarabel.
//!
//! The problem is assembled once per grasp in clarabel's form `min qᵀx  s.t.  A x + s = b,
//! s ∈ K` with `q = −e_α`; each direction only overwrites the six entries of the α column
//! (`−s` in the wrench rows) through `update_A`, so the sparsity pattern, the equilibration and
//! the symbolic factorisation are reused.
//!
//! Every variable is solved for in its own unit: α, the contact forces and the torsional moments
//! in units of a force scale `S` ([`force_scale`]), activation k in units of its bounds
//! `c_k = max(|lower_k|, |upper_k|)` (finite ones). With `x = u ⊙ x̃` the equality rows are
//! divided by `S` (`Σ W_j f̃_j = α̃ s`, `Jᵀ f̃ = Σ_k (c_k/S) M_k ã_k`), the caps become
//! `n·f̃ ≤ N/S` and the activation bounds `lower_k/c_k ≤ ã_k ≤ upper_k/c_k`; the friction rows are
//! homogeneous in each contact's force and unchanged. The solver then sees numbers near 1
//! whatever the units: without this, clarabel's absolute tolerances let a problem with 1e9 N
//! caps stop "solved" at α = 6.4e6 instead of 1e9. Every optimum is then checked against the
//! original problem ([`constraint_violation`], relative to α) and by its duality gap; one that
//! fails either is reported `failed`, never `optimal`, and so is an "unbounded" answer for a
//! problem whose every contact is capped.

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
    /// Each variable's unit (see the module's documentation): `x = unit ⊙ x̃`.
    units: Vec<f64>,
    /// Whether α is bounded whatever the direction: the abstract model with every contact's
    /// normal force capped (an unbounded answer is then the solver's failure).
    bounded: bool,
    /// Contact forces along an unboundedness certificate.
    ray_forces: Vec<nalgebra::Vector3<f64>>,
    /// The optimum in the problem's units.
    unscaled: Vec<f64>,
    /// The constraint rows of each activation's finite bounds, `[lower, upper]`.
    bound_rows: Vec<[Option<usize>; 2]>,
}

/// Largest relative constraint violation (of α, or of the force scale where α is smaller) and
/// duality gap of an optimum reported `optimal`. Clarabel's own tolerance for an "almost
/// solved" problem, 1e-4, let optima through whose α was 1e-3 off, or twice the exact one on a
/// problem at a knife edge (found by fuzzing against the simplex); at 1e-6 such optima are
/// reported as failed, while the solver's 1e-10 tolerances keep ordinary problems well inside.
const OPTIMUM_TOLERANCE: f64 = 1e-6;

/// The largest finite magnitude of an activation's bounds (0 for a column free both ways, whose
/// reaction is then measured in units of its matrix column).
fn bound_scale(lower: f64, upper: f64) -> f64 {
    [lower, upper]
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// The force scale `S` of a problem: for a hand, the median over the actuators of the largest
/// joint torque each produces divided by the largest lever arm (a force the joints can resist;
/// the median, so that one actuator a billion times stronger than the others does not shrink
/// every other force below the solver's tolerances); for the abstract model, whose forces only
/// the caps bound, the smallest normal-force cap (a weak contact's force stays well above the
/// tolerances; a strong one's may be large, which the relative tolerances handle); 1 when
/// neither gives one.
pub fn force_scale(problem: &Problem) -> f64 {
    let smallest_cap = problem
        .contacts()
        .iter()
        .filter_map(|c| c.max_normal_force)
        .reduce(f64::min);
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
            forces.get(forces.len() / 2).copied().or(smallest_cap)
        }
        None => smallest_cap,
    }
    .unwrap_or(1.0);
    if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        1.0
    }
}

/// Each variable's unit: `S` for α, every contact force and torsional moment, `c_k` (the
/// largest finite magnitude of its bounds, else 1) for activation k.
fn units(problem: &Problem, layout: &VariableLayout) -> Vec<f64> {
    let mut units = vec![force_scale(problem); layout.len];
    if let Some(t) = problem.transmission() {
        let a = &t.actuation;
        for k in 0..a.matrix.ncols() {
            let c = bound_scale(a.lower[k], a.upper[k]);
            units[layout.activation_offset + k] = if c > 0.0 { c } else { 1.0 };
        }
    }
    units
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
        let units = units(problem, &layout);
        let scale = units[ALPHA];
        // Equality rows divided by S, each column times its unit.
        let mut eq = layout.equality_matrix(problem);
        for (c, u) in units.iter().enumerate() {
            eq.column_mut(c).scale_mut(u / scale);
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
                // n·f ≤ N in the contact's unit F: n·z̃ ≤ N/F.
                rows.push(&normal, cap / units[o]);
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
        let mut bound_rows = Vec::new();
        if let Some(t) = problem.transmission() {
            let act = &t.actuation;
            for i in 0..act.matrix.ncols() {
                let col = layout.activation_offset + i;
                let c = units[col];
                let mut pair = [None; 2];
                if act.upper[i].is_finite() {
                    pair[1] = Some(rows.b.len());
                    rows.push(&[(col, 1.0)], act.upper[i] / c);
                }
                if act.lower[i].is_finite() {
                    pair[0] = Some(rows.b.len());
                    rows.push(&[(col, -1.0)], -act.lower[i] / c);
                }
                bound_rows.push(pair);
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
            units,
            bounded: problem.transmission().is_none()
                && problem
                    .contacts()
                    .iter()
                    .all(|c| c.max_normal_force.is_some()),
            ray_forces: Vec::new(),
            unscaled: Vec::new(),
            bound_rows,
        })
    }

    /// The sensitivities of α to each activation's bounds at the last solve's optimum, from
    /// the LP duals: `[∂α/∂lower_i, ∂α/∂upper_i]` per activation column (0 for an infinite
    /// bound or one that does not bind).
    ///
    /// With the LP in clarabel's form `min −α̃  s.t.  A x̃ + s = b, s ≥ 0` (variables in units,
    /// `x = u ⊙ x̃`), the optimum moves by `−z_r` per unit of `b_r`, `z` the duals; the bound
    /// row `ã_i ≤ upper_i / c_i` then gives `∂α/∂upper_i = S z_r / c_i` and the row
    /// `−ã_i ≤ −lower_i / c_i` gives `∂α/∂lower_i = −S z_r / c_i` (`S` the unit of α). Where
    /// the optimum is degenerate the duals are not unique and these are one of the
    /// subgradients (the interior-point method's, near the middle of the optimal dual face).
    /// Meaningful only after a solve that ended optimal.
    pub fn activation_bound_sensitivities(&self) -> Vec<[f64; 2]> {
        let z = &self.solver.solution.z;
        let alpha_unit = self.units[super::layout::ALPHA];
        self.bound_rows
            .iter()
            .enumerate()
            .map(|(i, pair)| {
                let c = self.units[self.layout.activation_offset + i];
                let dual = |row: Option<usize>| row.map_or(0.0, |r| alpha_unit * z[r] / c);
                [-dual(pair[0]), dual(pair[1])]
            })
            .collect()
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
                // Back to the problem's units.
                self.unscaled.clear();
                self.unscaled
                    .extend(sol.x.iter().zip(&self.units).map(|(x, u)| x * u));
                let gap = (sol.obj_val - sol.obj_val_dual).abs();
                self.layout.write_optimum(&self.unscaled, out);
                let violation = constraint_violation(&self.problem, s, out);
                // Relative to α, or to the force scale where α is near 0.
                let alpha = out.alpha.unwrap_or(f64::NAN).abs();
                let scale = alpha.max(self.units[super::layout::ALPHA]).max(1.0);
                let trusted = violation <= OPTIMUM_TOLERANCE * scale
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
            SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible
                if self.bounded =>
            {
                out.set_without_optimum(
                    DirectionStatus::Failed,
                    "clarabel reports α unbounded, but every contact's normal force is capped: its caps span too many orders of magnitude for its tolerances".into(),
                )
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
