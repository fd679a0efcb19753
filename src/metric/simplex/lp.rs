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

use super::kernels::axpy;
use crate::metric::layout::{VariableLayout, ALPHA};
use crate::metric::parametrisation::PyramidForm;
use crate::metric::problem::Problem;
use nalgebra::{Matrix3, Vector3, Vector6};

/// A bounded LP whose column 0 (α) holds `−s` in the six wrench rows.
///
/// The matrix is stored by columns with its nonzeros only (CSC), and again in the form that
/// makes the products `Aᵀv` (which dominate the simplex) cheapest, see [`Transpose`].
#[derive(Debug, Clone)]
pub struct StandardLp {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns (layout variables and slacks).
    pub cols: usize,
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
    /// How `Aᵀv` is computed.
    transpose: Transpose,
}

/// Two ways to compute `Aᵀv`, the cheaper one chosen per LP by counting operations:
/// - `Dense`: a vectorised sweep `Σ_r v_r A_r` over the rows (best for small hands, where the
///   matrix is small and fairly dense);
/// - `Structured`: contact j's edges are the columns `C_j e_k` of one small matrix `C_j` (its
///   wrench map, joint rows and cap/soft rows), so `(Aᵀv)_k = (C_jᵀ v)·e_k` costs one `C_jᵀ v`
///   per contact and a 3-vector dot per edge; the other columns are sparse dots.
#[derive(Debug, Clone)]
enum Transpose {
    Dense {
        /// The matrix, row-major.
        rows: Vec<f64>,
    },
    Structured {
        /// The contacts' edge columns, by contact.
        groups: Vec<EdgeGroup>,
        /// Columns not in a group (α, torsions, activations, slacks), in order.
        loose: Vec<usize>,
    },
}

/// The edge columns `first..first + edges.len()` of one contact: column `first + k` is `C e_k`.
#[derive(Debug, Clone)]
struct EdgeGroup {
    first: usize,
    edges: Vec<Vector3<f64>>,
    /// The nonzero rows of `C`: row index and the row (a 3-vector).
    rows: Vec<(usize, Vector3<f64>)>,
}

impl EdgeGroup {
    /// Recovers `C` from the dense matrix `a` (row-major, `cols` wide) through three independent
    /// edges, `C = [a_0 a_1 a_2] [e_0 e_1 e_2]⁻¹`, and checks that it reproduces every edge
    /// column. `None` for fewer than three edges or if the check fails.
    fn recover(
        a: &[f64],
        rows: usize,
        cols: usize,
        first: usize,
        edges: &[Vector3<f64>],
    ) -> Option<Self> {
        if edges.len() < 3 {
            return None;
        }
        let e = Matrix3::from_columns(&[edges[0], edges[1], edges[2]]);
        let e_inv = e.try_inverse()?;
        let mut group_rows = Vec::new();
        for r in 0..rows {
            let at = |k: usize| a[r * cols + first + k];
            let row = Vector3::new(at(0), at(1), at(2)).transpose() * e_inv;
            let row = row.transpose();
            let scale = (0..edges.len()).map(|k| at(k).abs()).fold(0.0, f64::max);
            for (k, edge) in edges.iter().enumerate() {
                if (row.dot(edge) - at(k)).abs() > 1e-12 * (1.0 + scale) {
                    return None;
                }
            }
            if scale > 0.0 {
                group_rows.push((r, row));
            }
        }
        Some(EdgeGroup {
            first,
            edges: edges.to_vec(),
            rows: group_rows,
        })
    }
}

impl StandardLp {
    /// The number of rows of `problem`'s LP: 6 wrench rows, one per joint, one per normal-force
    /// cap and two per soft contact.
    pub fn row_count(problem: &Problem) -> usize {
        let caps = problem
            .contacts()
            .iter()
            .filter(|c| c.max_normal_force.is_some())
            .count();
        6 + problem.dof() + caps + 2 * problem.soft_contact_count()
    }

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
        debug_assert_eq!(rows, Self::row_count(problem));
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
        let mut groups = Vec::new();
        let mut grouped = vec![false; cols];
        for (j, p) in layout.params.iter().enumerate() {
            let first = layout.force_offset[j];
            if let Some(g) = EdgeGroup::recover(&a, rows, cols, first, &p.basis) {
                grouped[first..first + p.dim()]
                    .iter_mut()
                    .for_each(|x| *x = true);
                groups.push(g);
            }
        }
        let loose: Vec<usize> = (0..cols).filter(|&c| !grouped[c]).collect();
        // Operation counts: the dense sweep runs 4 lanes wide; the structured form is scalar.
        let structured_ops: usize = groups
            .iter()
            .map(|g: &EdgeGroup| 3 * (g.rows.len() + g.edges.len()))
            .sum::<usize>()
            + loose
                .iter()
                .map(|&c| col_start[c + 1] - col_start[c])
                .sum::<usize>();
        let transpose = if rows * cols / 4 <= structured_ops {
            Transpose::Dense { rows: a }
        } else {
            Transpose::Structured { groups, loose }
        };
        let mut lp = StandardLp {
            rows,
            cols,
            transpose,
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
            self.col_vals[r] = -s[r];
            if let Transpose::Dense { rows } = &mut self.transpose {
                rows[r * self.cols + ALPHA] = -s[r];
            }
        }
    }

    /// `out = Aᵀ v`.
    #[inline(always)]
    pub fn transposed_product(&self, v: &[f64], out: &mut [f64]) {
        match &self.transpose {
            Transpose::Dense { rows } => {
                out.iter_mut().for_each(|o| *o = 0.0);
                for (row, &vr) in rows.chunks_exact(self.cols).zip(v) {
                    if vr != 0.0 {
                        axpy(vr, row, out);
                    }
                }
            }
            Transpose::Structured { groups, loose } => {
                for g in groups {
                    let mut c = Vector3::zeros();
                    for (r, row) in &g.rows {
                        c += row * v[*r];
                    }
                    for (o, e) in out[g.first..].iter_mut().zip(&g.edges) {
                        *o = c.dot(e);
                    }
                }
                for &j in loose {
                    let (rows, vals) = self.column(j);
                    out[j] = rows.iter().zip(vals).map(|(&r, &a)| v[r] * a).sum();
                }
            }
        }
    }

    /// Column `j`'s nonzeros: row indices and values.
    #[inline(always)]
    pub fn column(&self, j: usize) -> (&[usize], &[f64]) {
        let (a, b) = (self.col_start[j], self.col_start[j + 1]);
        (&self.col_rows[a..b], &self.col_vals[a..b])
    }
}
