//! The explicit inverse of a small dense basis matrix `B` (m × m, column-major) and the
//! products the simplex needs from it.
//!
//! - `ftran`: `w = B⁻¹ a` for a sparse column `a` (a sum of columns of `B⁻¹`);
//! - `row`: `ρ = e_rᵀ B⁻¹`, the pivot row's multipliers and (at α's row) the duals;
//! - `btran`: `y = B⁻ᵀ c`, the duals of basic costs `c`;
//! - `eta_update`: `B⁻¹ ← E B⁻¹` when column r of `B` is replaced by a column with image `w`;
//! - `invert`: Gauss–Jordan elimination with partial pivoting, from scratch.
//!
//! All of them are `#[inline(always)]` so that they take the instruction set of the caller (see
//! [`super::kernels`]).

use super::kernels::{axpy, dot};

/// `B⁻¹`, column-major: element (i, c) at `c * m + i`.
#[derive(Debug, Clone)]
pub struct BasisInverse {
    m: usize,
    a: Vec<f64>,
    /// `[B | I]` during [`BasisInverse::invert`].
    work: Vec<f64>,
}

impl BasisInverse {
    /// The identity of order `m`.
    pub fn new(m: usize) -> Self {
        let mut inverse = BasisInverse {
            m,
            a: vec![0.0; m * m],
            work: vec![0.0; 2 * m * m],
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

    /// Inverts the basis whose column `i` is written into `column(i, out)` (a dense m-vector,
    /// zeroed before the call). Returns false if it is numerically singular (the stored inverse
    /// is then unspecified).
    #[inline(always)]
    pub fn invert(&mut self, mut column: impl FnMut(usize, &mut [f64])) -> bool {
        let m = self.m;
        // work: [B | I] row-major, B in the first block, eliminated in place.
        let (b, inv) = self.work.split_at_mut(m * m);
        inv.iter_mut().for_each(|v| *v = 0.0);
        let col = &mut self.a[..m];
        for i in 0..m {
            col.iter_mut().for_each(|v| *v = 0.0);
            column(i, col);
            for (r, &v) in col.iter().enumerate() {
                b[r * m + i] = v;
            }
            inv[i * m + i] = 1.0;
        }
        let scale = b.iter().fold(0.0f64, |s, v| s.max(v.abs())).max(1e-300);
        for k in 0..m {
            let mut p = k;
            for r in k + 1..m {
                if b[r * m + k].abs() > b[p * m + k].abs() {
                    p = r;
                }
            }
            let pivot = b[p * m + k];
            if pivot.abs() <= 1e-12 * scale {
                return false;
            }
            if p != k {
                for c in 0..m {
                    b.swap(k * m + c, p * m + c);
                    inv.swap(k * m + c, p * m + c);
                }
            }
            let d = 1.0 / pivot;
            b[k * m..(k + 1) * m].iter_mut().for_each(|v| *v *= d);
            inv[k * m..(k + 1) * m].iter_mut().for_each(|v| *v *= d);
            for r in 0..m {
                let f = b[r * m + k];
                if r == k || f == 0.0 {
                    continue;
                }
                for block in [&mut *b, &mut *inv] {
                    let (lo, hi) = (r.min(k), r.max(k));
                    let (head, tail) = block.split_at_mut(hi * m);
                    let (target, source) = if r < k {
                        (&mut head[lo * m..(lo + 1) * m], &tail[..m])
                    } else {
                        (&mut tail[..m], &head[lo * m..(lo + 1) * m])
                    };
                    axpy(-f, source, target);
                }
            }
        }
        // inv is B⁻¹ row-major; store it column-major.
        for i in 0..m {
            for c in 0..m {
                self.a[c * m + i] = inv[i * m + c];
            }
        }
        true
    }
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

    fn inverted() -> BasisInverse {
        let b = matrix();
        let mut inverse = BasisInverse::new(5);
        assert!(inverse.invert(|i, col| col.copy_from_slice(&b[i * 5..(i + 1) * 5])));
        inverse
    }

    #[test]
    fn invert_and_products_agree_with_the_matrix() {
        let (b, inverse) = (matrix(), inverted());
        let mut w = vec![0.0; 5];
        for c in 0..5 {
            // B⁻¹ (B e_c) = e_c.
            let rows: Vec<usize> = (0..5).collect();
            inverse.ftran(&rows, &b[c * 5..(c + 1) * 5], &mut w);
            for (i, v) in w.iter().enumerate() {
                assert!((v - f64::from(u8::from(i == c))).abs() < 1e-12);
            }
        }
        // (e_2ᵀ B⁻¹) B = e_2ᵀ, and btran of e_2 is the same row.
        let (mut row, mut y) = (vec![0.0; 5], vec![0.0; 5]);
        inverse.row(2, &mut row);
        inverse.btran(&[0.0, 0.0, 1.0, 0.0, 0.0], &mut y);
        for c in 0..5 {
            let v: f64 = (0..5).map(|i| row[i] * b[c * 5 + i]).sum();
            assert!((v - f64::from(u8::from(c == 2))).abs() < 1e-12);
            assert!((row[c] - y[c]).abs() < 1e-15);
        }
    }

    #[test]
    fn eta_update_matches_a_fresh_inverse() {
        let mut b = matrix();
        let mut inverse = inverted();
        let a = [1.0, -2.0, 0.5, 3.0, 0.25];
        let mut w = vec![0.0; 5];
        inverse.ftran_dense(&a, &mut w);
        inverse.eta_update(3, &w);
        b[15..20].copy_from_slice(&a);
        let mut fresh = BasisInverse::new(5);
        assert!(fresh.invert(|i, col| col.copy_from_slice(&b[i * 5..(i + 1) * 5])));
        for (x, y) in inverse.entries().iter().zip(fresh.entries()) {
            assert!((x - y).abs() < 1e-12);
        }
    }

    #[test]
    fn singular_bases_are_reported() {
        let mut inverse = BasisInverse::new(3);
        assert!(!inverse.invert(|i, col| col[0] = 1.0 + i as f64));
    }
}
