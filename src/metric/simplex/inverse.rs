//! The explicit inverse of a small dense basis matrix `B` (m × m, column-major) and the
//! products the simplex needs from it.
//!
//! - `ftran`: `w = B⁻¹ a` for a sparse column `a` (a sum of columns of `B⁻¹`);
//! - `row`: `ρ = e_rᵀ B⁻¹`, the pivot row's multipliers and (at α's row) the duals;
//! - `btran`: `y = B⁻ᵀ c`, the duals of basic costs `c`;
//! - `eta_update`: `B⁻¹ ← E B⁻¹` when column r of `B` is replaced by a column with image `w`;
//! - `invert`: from scratch, as a product of eta steps from the identity (below).
//!
//! All of them are `#[inline(always)]` so that they take the instruction set of the caller (see
//! [`super::kernels`]).

use super::kernels::{axpy, dot};

/// `B⁻¹`, column-major: element (i, c) at `c * m + i`.
#[derive(Debug, Clone)]
pub struct BasisInverse {
    m: usize,
    a: Vec<f64>,
    /// Scratch of [`BasisInverse::invert`]: rows taken, columns by sparsity, an image.
    taken: Vec<bool>,
    order: Vec<(usize, usize)>,
    w: Vec<f64>,
}

impl BasisInverse {
    /// The identity of order `m`.
    pub fn new(m: usize) -> Self {
        let mut inverse = BasisInverse {
            m,
            a: vec![0.0; m * m],
            taken: vec![false; m],
            order: Vec::with_capacity(m),
            w: vec![0.0; m],
        };
        inverse.set_identity();
        inverse
    }

    /// `B⁻¹ = I` (the basis of unit columns in their own rows).
    pub fn set_identity(&mut self) {
        let m = self.m;
        self.a.iter_mut().for_each(|v| *v = 0.0);
        for r in 0..m {
            self.a[r * m + r] = 1.0;
        }
    }

    /// The inverse as stored (column-major), to be saved and restored.
    pub fn entries(&self) -> &[f64] {
        &self.a
    }

    /// Takes up saved entries (of an inverse of the same order).
    pub fn set_entries(&mut self, entries: &[f64]) {
        self.a.copy_from_slice(entries);
    }

    /// `out = B⁻¹ a` for the sparse column `a` (`rows`, `vals`).
    #[inline(always)]
    pub fn ftran(&self, rows: &[usize], vals: &[f64], out: &mut [f64]) {
        let m = self.m;
        out.iter_mut().for_each(|v| *v = 0.0);
        for (&r, &v) in rows.iter().zip(vals) {
            axpy(v, &self.a[r * m..(r + 1) * m], out);
        }
    }

    /// `out = B⁻¹ v` for a dense `v`.
    #[inline(always)]
    pub fn ftran_dense(&self, v: &[f64], out: &mut [f64]) {
        let m = self.m;
        out.iter_mut().for_each(|o| *o = 0.0);
        for (c, &vc) in v.iter().enumerate() {
            if vc != 0.0 {
                axpy(vc, &self.a[c * m..(c + 1) * m], out);
            }
        }
    }

    /// Column `c` of `B⁻¹` (the image of the unit column `e_c`).
    #[inline(always)]
    pub fn column(&self, c: usize) -> &[f64] {
        &self.a[c * self.m..(c + 1) * self.m]
    }

    /// `out = e_rᵀ B⁻¹`.
    #[inline(always)]
    pub fn row(&self, r: usize, out: &mut [f64]) {
        let m = self.m;
        for (c, o) in out.iter_mut().enumerate() {
            *o = self.a[c * m + r];
        }
    }

    /// `out = B⁻ᵀ c`: `out_k = (column k of B⁻¹) · c`.
    #[inline(always)]
    pub fn btran(&self, c: &[f64], out: &mut [f64]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = dot(self.column(k), c);
        }
    }

    /// Replaces column `r` of `B` by the column whose image is `w = B⁻¹ a`:
    /// `B⁻¹ ← E B⁻¹`, `E` the identity with column r `(−w_i / w_r, …, 1 / w_r, …)`.
    #[inline(always)]
    pub fn eta_update(&mut self, r: usize, w: &[f64]) {
        let m = self.m;
        let inv = 1.0 / w[r];
        for col in self.a.chunks_exact_mut(m) {
            let f = col[r] * inv;
            if f != 0.0 {
                axpy(-f, w, col);
            }
            col[r] = f;
        }
    }

    /// Inverts the basis whose columns `column(i)` are given, `i < m`, choosing the row of each
    /// (the basis' order is free): `rows[i]` receives column i's row. Returns false if the basis
    /// is numerically singular (the stored inverse and `rows` are then unspecified).
    ///
    /// Product form: from `B⁻¹ = I` (the basis of unit columns), each column in turn replaces the
    /// unit column of a row not yet taken by an eta step, the row being the one with the largest
    /// `|w_r|` of its image `w = B⁻¹ a` (partial pivoting; below `10⁻¹²` of the largest entry of
    /// `B` the basis counts as singular). A unit column `e_r` keeps row r at no cost, and the other
    /// columns go sparsest first: the eta steps skip the columns of `B⁻¹` that are zero in the
    /// pivot row, so while `B⁻¹` is still mostly the identity they cost little. At most `m` eta
    /// steps of `m²`, against `2m³` for Gauss–Jordan on `[B | I]`, and far fewer on the bases here
    /// (activation and unit columns, edge columns with one finger's joint rows).
    #[inline(always)]
    pub fn invert<'a>(
        &mut self,
        mut column: impl FnMut(usize) -> BasisColumn<'a>,
        rows: &mut [usize],
    ) -> bool {
        self.set_identity();
        self.taken.iter_mut().for_each(|t| *t = false);
        self.order.clear();
        let mut scale = 0.0f64;
        for (i, row) in rows.iter_mut().enumerate().take(self.m) {
            match column(i) {
                BasisColumn::Unit(r) if !self.taken[r] => {
                    self.taken[r] = true;
                    *row = r;
                    scale = scale.max(1.0);
                }
                BasisColumn::Unit(_) => return false,
                BasisColumn::Sparse(_, vals) => {
                    scale = vals.iter().fold(scale, |s, v| s.max(v.abs()));
                    self.order.push((vals.len(), i));
                }
            }
        }
        self.order.sort_unstable();
        let tolerance = 1e-12 * scale.max(1e-300);
        for k in 0..self.order.len() {
            let i = self.order[k].1;
            let BasisColumn::Sparse(rs, vals) = column(i) else {
                unreachable!("unit columns are placed first")
            };
            let mut w = std::mem::take(&mut self.w);
            self.ftran(rs, vals, &mut w);
            let mut best = (tolerance, None);
            for (r, &v) in w.iter().enumerate() {
                if !self.taken[r] && v.abs() > best.0 {
                    best = (v.abs(), Some(r));
                }
            }
            let Some(r) = best.1 else {
                self.w = w;
                return false;
            };
            self.eta_update(r, &w);
            self.w = w;
            self.taken[r] = true;
            rows[i] = r;
        }
        true
    }
}

/// A column of a basis, for [`BasisInverse::invert`].
#[derive(Debug, Clone, Copy)]
pub enum BasisColumn<'a> {
    /// The unit column `e_r`.
    Unit(usize),
    /// A sparse column: row indices and values.
    Sparse(&'a [usize], &'a [f64]),
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A well-conditioned 5 × 5 matrix, column-major.
    fn matrix() -> Vec<f64> {
        let m = 5;
        (0..m * m)
            .map(|k| {
                let (i, c) = (k % m, k / m);
                if i == c {
                    4.0 + i as f64
                } else {
                    ((i * 7 + c * 3) % 5) as f64 * 0.3 - 0.6
                }
            })
            .collect()
    }

    const ROWS: [usize; 5] = [0, 1, 2, 3, 4];

    /// The inverse of `b` (column-major, 5 × 5) and the row of each column.
    fn invert(b: &[f64]) -> Option<(BasisInverse, [usize; 5])> {
        let mut inverse = BasisInverse::new(5);
        let mut rows = [0; 5];
        let ok = inverse.invert(
            |i| BasisColumn::Sparse(&ROWS, &b[i * 5..(i + 1) * 5]),
            &mut rows,
        );
        ok.then_some((inverse, rows))
    }

    /// `B⁻¹ B` with the columns at their rows: the identity if `inverse` is right.
    fn check(inverse: &BasisInverse, b: &[f64], rows: &[usize; 5]) {
        let mut w = vec![0.0; 5];
        for c in 0..5 {
            inverse.ftran(&ROWS, &b[c * 5..(c + 1) * 5], &mut w);
            for (i, v) in w.iter().enumerate() {
                assert!(
                    (v - f64::from(u8::from(i == rows[c]))).abs() < 1e-12,
                    "{w:?}"
                );
            }
        }
    }

    #[test]
    fn invert_and_products_agree_with_the_matrix() {
        let b = matrix();
        let (inverse, rows) = invert(&b).unwrap();
        check(&inverse, &b, &rows);
        // (e_rᵀ B⁻¹) B = e_kᵀ for the column k at row r, and btran of e_r is the same row.
        let (mut row, mut y) = (vec![0.0; 5], vec![0.0; 5]);
        inverse.row(rows[2], &mut row);
        let mut unit = [0.0; 5];
        unit[rows[2]] = 1.0;
        inverse.btran(&unit, &mut y);
        for c in 0..5 {
            let v: f64 = (0..5).map(|i| row[i] * b[c * 5 + i]).sum();
            assert!((v - f64::from(u8::from(c == 2))).abs() < 1e-12);
            assert!((row[c] - y[c]).abs() < 1e-15);
        }
    }

    #[test]
    fn unit_columns_keep_their_rows() {
        // Columns: e_3, a dense column, e_0, two more dense ones.
        let b = matrix();
        let mut inverse = BasisInverse::new(5);
        let mut rows = [9; 5];
        let ok = inverse.invert(
            |i| match i {
                0 => BasisColumn::Unit(3),
                2 => BasisColumn::Unit(0),
                _ => BasisColumn::Sparse(&ROWS, &b[i * 5..(i + 1) * 5]),
            },
            &mut rows,
        );
        assert!(ok);
        assert_eq!((rows[0], rows[2]), (3, 0));
        let mut full = b.clone();
        full[..5].copy_from_slice(&[0.0, 0.0, 0.0, 1.0, 0.0]);
        full[10..15].copy_from_slice(&[1.0, 0.0, 0.0, 0.0, 0.0]);
        check(&inverse, &full, &rows);
    }

    #[test]
    fn eta_update_replaces_the_column_at_its_row() {
        let mut b = matrix();
        let (mut inverse, rows) = invert(&b).unwrap();
        let a = [1.0, -2.0, 0.5, 3.0, 0.25];
        let mut w = vec![0.0; 5];
        inverse.ftran_dense(&a, &mut w);
        inverse.eta_update(3, &w);
        // The column that sat at row 3 is now `a`.
        let replaced = rows.iter().position(|&r| r == 3).unwrap();
        b[replaced * 5..(replaced + 1) * 5].copy_from_slice(&a);
        check(&inverse, &b, &rows);
    }

    #[test]
    fn singular_bases_are_reported() {
        let mut inverse = BasisInverse::new(3);
        let vals = [1.0, 2.0, 3.0];
        let mut rows = [0; 3];
        assert!(!inverse.invert(|i| BasisColumn::Sparse(&[0], &vals[i..i + 1]), &mut rows));
        assert!(!inverse.invert(|_| BasisColumn::Unit(1), &mut rows));
    }
}
