//! The direction LP in bounded standard form, `max α  s.t.  A x = b,  l ≤ x ≤ u`, with the
//! pyramid in edge form so that friction is bounds, not rows.
//!
//! Columns: the [`VariableLayout`] variables (α, edge weights λ ≥ 0, soft torsions τ free,
//! activations `lower ≤ a ≤ upper`) followed by one slack `σ ≥ 0` per inequality row. Rows:
//!
//! ```text
//! 6 wrench rows        −α s + Σ_j W_j E_j λ_j + Σ_soft [0; n_j] τ_j = 0
//! dof joint rows       Σ_j J_jᵀ E_j λ_j + J_n,jᵀ τ_j − M a = 0
//! one per cap          1ᵀ λ_j + σ = N_j                     (f_n = 1ᵀ λ since n·e_k = 1)
//! two per soft contact −γ 1ᵀ λ_j ± τ_j + σ = 0              (|τ_j| ≤ γ f_n)
//! ```
//!
//! The first `6 + dof` rows are equalities without a slack; the simplex gives each an implicit
//! artificial variable fixed at 0.

use crate::metric::layout::{VariableLayout, ALPHA};
use crate::metric::parametrisation::PyramidForm;
use crate::metric::problem::Problem;
use nalgebra::Vector6;

/// A bounded LP whose column 0 (α) holds `−s` in the six wrench rows.
///
/// The matrix is stored twice: densely, row-major, for the products `yᵀA` (vectorised sweeps
/// over rows), and by columns with its nonzeros only (CSC) for `B⁻¹ a_j` and `N x_N`.
#[derive(Debug, Clone)]
pub struct StandardLp {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns (layout variables and slacks).
    pub cols: usize,
    /// The matrix, row-major: element (r, j) at `r * cols + j`.
    pub a: Vec<f64>,
    /// CSC column pointers of the nonzeros; column 0 (α) always holds its six wrench rows, in
    /// order, at positions 0..6.
    pub col_start: Vec<usize>,
    /// CSC row indices.
    pub col_rows: Vec<usize>,
    /// CSC values (kept equal to `a`).
    pub col_vals: Vec<f64>,
    /// Right-hand side.
    pub b: Vec<f64>,
    /// Lower bounds (−∞ for free variables).
    pub lower: Vec<f64>,
    /// Upper bounds (+∞ where unbounded).
    pub upper: Vec<f64>,
    /// The first rows without a slack (wrench and joint rows).
    pub equality_rows: usize,
    /// Where the metric's quantities sit among the columns.
    pub layout: VariableLayout,
}

impl StandardLp {
    /// Builds the LP of `problem` (its pyramid must not be a cone) with α column `−e_1`.
    pub fn new(problem: &Problem) -> Self {
        let layout = VariableLayout::new(problem, PyramidForm::Edges);
        let eq = layout.equality_matrix(problem);
        let equality_rows = eq.nrows();
        let n_layout = layout.len;
        // Inequality rows: (entries over layout columns, rhs).
        let mut inequalities: Vec<(Vec<(usize, f64)>, f64)> = Vec::new();
        for (j, c) in problem.contacts().iter().enumerate() {
            let o = layout.force_offset[j];
            let normal: Vec<(usize, f64)> = layout.params[j]
                .normal_row()
                .into_iter()
                .enumerate()
                .map(|(k, v)| (o + k, v))
                .collect();
            if let Some(cap) = c.max_normal_force {
                inequalities.push((normal.clone(), cap));
            }
            if let Some(t) = layout.torsion_index[j] {
                for sign in [1.0, -1.0] {
                    let mut row: Vec<_> = normal
                        .iter()
                        .map(|&(col, v)| (col, -c.torsional_friction * v))
                        .collect();
                    row.push((t, sign));
                    inequalities.push((row, 0.0));
                }
            }
        }
        let rows = equality_rows + inequalities.len();
        let cols = n_layout + inequalities.len();
        let mut a = vec![0.0; rows * cols];
        for r in 0..equality_rows {
            for c in 0..n_layout {
                a[r * cols + c] = eq[(r, c)];
            }
        }
        let mut b = vec![0.0; rows];
        for (k, (entries, rhs)) in inequalities.iter().enumerate() {
            let r = equality_rows + k;
            for &(c, v) in entries {
                a[r * cols + c] = v;
            }
            a[r * cols + n_layout + k] = 1.0;
            b[r] = *rhs;
        }
        let mut lower = vec![0.0; cols];
        let mut upper = vec![f64::INFINITY; cols];
        lower[ALPHA] = f64::NEG_INFINITY;
        for t in layout.torsion_index.iter().flatten() {
            lower[*t] = f64::NEG_INFINITY;
        }
        if let Some(t) = problem.transmission() {
            for i in 0..problem.actuator_count() {
                lower[layout.activation_offset + i] = t.actuation.lower[i];
                upper[layout.activation_offset + i] = t.actuation.upper[i];
            }
        }
        let (mut col_start, mut col_rows, mut col_vals) = (vec![0], Vec::new(), Vec::new());
        for c in 0..cols {
            for r in 0..rows {
                let v = a[r * cols + c];
                if v != 0.0 || (c == ALPHA && r < 6) {
                    col_rows.push(r);
                    col_vals.push(v);
                }
            }
            col_start.push(col_rows.len());
        }
        let mut lp = StandardLp {
            rows,
            cols,
            a,
            col_start,
            col_rows,
            col_vals,
            b,
            lower,
            upper,
            equality_rows,
            layout,
        };
        lp.set_direction(&Vector6::x());
        lp
    }

    /// Sets the α column to `−s`.
    pub fn set_direction(&mut self, s: &Vector6<f64>) {
        for r in 0..6 {
            self.a[r * self.cols + ALPHA] = -s[r];
            self.col_vals[r] = -s[r];
        }
    }

    /// Column `j`'s nonzeros: row indices and values.
    #[inline(always)]
    pub fn column(&self, j: usize) -> (&[usize], &[f64]) {
        let (a, b) = (self.col_start[j], self.col_start[j + 1]);
        (&self.col_rows[a..b], &self.col_vals[a..b])
    }

    /// Row `r` of the matrix.
    #[inline(always)]
    pub fn row(&self, r: usize) -> &[f64] {
        &self.a[r * self.cols..(r + 1) * self.cols]
    }
}
