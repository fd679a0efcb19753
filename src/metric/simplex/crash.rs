//! The crash basis of a cold start: activation columns in the joint rows.
//!
//! The cold basis of artificials costs one degenerate pivot per equality row before any force
//! moves: every joint row's artificial sits at 0 and blocks the first columns to enter. The
//! joint rows `Jᵀ E λ − M a = 0` have the activation columns `−M` in them and nothing else of the
//! wrench rows, so a nonsingular square choice `M_B` of them replaces those artificials at once:
//! `B = [I 0 0; 0 −M_B 0; 0 0 I]` (wrench rows' artificials, joint rows, cap and soft rows'
//! slacks). With the other columns at their cold bounds the basic activations are
//! `a_B = −M_B⁻¹ M_N a_N` (0 for tendons that start slack), so the start is feasible whenever the
//! bounds allow it, and phase 1 repairs it otherwise.
//!
//! `M_B` is chosen by Gaussian elimination with complete pivoting on the joint rows' activation
//! entries (each step takes the largest remaining entry), which keeps it well conditioned; rows
//! without a usable entry (a joint no actuator drives) keep their artificial. The elimination
//! skips zero multipliers, so a hand whose fingers have their own joints and tendons (a block
//! diagonal `M`) costs only its blocks.

use super::lp::StandardLp;

/// Entries below this fraction of the largest one are not used as pivots.
const CRASH_PIVOT: f64 = 1e-9;

/// The `(row, column)` pairs of the crash: activation columns that can move (`lower < upper`)
/// for as many joint rows as `M` has independent rows.
pub fn activation_columns(lp: &StandardLp, lower: &[f64], upper: &[f64]) -> Vec<(usize, usize)> {
    let first_row = 6;
    let rows = lp.equality_rows.saturating_sub(first_row);
    let candidates: Vec<usize> = (lp.layout.activation_offset..lp.layout.len)
        .filter(|&j| lower[j] < upper[j])
        .collect();
    let width = candidates.len();
    if rows == 0 || width == 0 {
        return Vec::new();
    }
    // The joint rows × candidate columns block, row-major.
    let mut a = vec![0.0; rows * width];
    for (c, &j) in candidates.iter().enumerate() {
        let (rs, vals) = lp.column(j);
        for (&r, &v) in rs.iter().zip(vals) {
            if (first_row..first_row + rows).contains(&r) {
                a[(r - first_row) * width + c] = v;
            }
        }
    }
    let scale = a.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    let (mut row_used, mut col_used) = (vec![false; rows], vec![false; width]);
    let mut chosen = Vec::new();
    loop {
        let mut best = (CRASH_PIVOT * scale, None);
        for r in (0..rows).filter(|&r| !row_used[r]) {
            for c in (0..width).filter(|&c| !col_used[c]) {
                if a[r * width + c].abs() > best.0 {
                    best = (a[r * width + c].abs(), Some((r, c)));
                }
            }
        }
        let Some((pr, pc)) = best.1 else {
            break;
        };
        row_used[pr] = true;
        col_used[pc] = true;
        chosen.push((first_row + pr, candidates[pc]));
        let pivot = a[pr * width + pc];
        for r in (0..rows).filter(|&r| !row_used[r]) {
            let f = a[r * width + pc] / pivot;
            if f != 0.0 {
                for c in 0..width {
                    a[r * width + c] -= f * a[pr * width + c];
                }
            }
        }
    }
    chosen
}
