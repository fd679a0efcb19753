//! Kendall's τ_b with ties, by Knight's algorithm.
//!
//! For `n` pairs `(x_i, y_i)` with `n_0 = n(n−1)/2`, `n_1` pairs tied in x, `n_2` tied in y,
//! `n_3` tied in both, and `S` = concordant − discordant pairs,
//!
//! ```text
//! τ_b = S / √((n_0 − n_1)(n_0 − n_2))
//! ```
//!
//! Sorting by (x, y) and counting the swaps a merge sort of y makes gives the discordant
//! pairs `d`, and `S = n_0 − n_1 − n_2 + n_3 − 2d`.

/// Kendall's τ_b of `x` and `y` (equal lengths); `None` for fewer than two pairs or when either
/// is constant (τ undefined). NaN values are not accepted: callers rank missing values first.
pub fn kendall_tau(x: &[f64], y: &[f64]) -> Option<f64> {
    assert_eq!(x.len(), y.len(), "paired values");
    let n = x.len();
    if n < 2 {
        return None;
    }
    let mut pairs: Vec<(f64, f64)> = x.iter().copied().zip(y.iter().copied()).collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let tied_pairs = |runs: &mut dyn Iterator<Item = usize>| -> u64 {
        runs.map(|t| (t as u64) * (t as u64 - 1) / 2).sum()
    };
    let runs = |same: &dyn Fn(usize) -> bool| {
        let mut out = Vec::new();
        let mut start = 0;
        for i in 1..=n {
            if i == n || !same(i) {
                out.push(i - start);
                start = i;
            }
        }
        out
    };
    let n1 = tied_pairs(&mut runs(&|i| pairs[i].0 == pairs[i - 1].0).into_iter());
    let n3 = tied_pairs(&mut runs(&|i| pairs[i] == pairs[i - 1]).into_iter());
    let mut ys: Vec<f64> = pairs.iter().map(|p| p.1).collect();
    let mut buffer = vec![0.0; n];
    let swaps = merge_count(&mut ys, &mut buffer);
    let n2 = tied_pairs(&mut runs(&|i| ys[i] == ys[i - 1]).into_iter());
    let n0 = (n as u64) * (n as u64 - 1) / 2;
    let s = n0 as f64 - n1 as f64 - n2 as f64 + n3 as f64 - 2.0 * swaps as f64;
    let denominator = ((n0 - n1) as f64 * (n0 - n2) as f64).sqrt();
    (denominator > 0.0).then(|| s / denominator)
}

/// Sorts `v` (merge sort), returning the number of strictly inverted pairs.
fn merge_count(v: &mut [f64], buffer: &mut [f64]) -> u64 {
    let n = v.len();
    if n < 2 {
        return 0;
    }
    let mid = n / 2;
    let (left, right) = v.split_at_mut(mid);
    let mut swaps = merge_count(left, &mut buffer[..mid]) + merge_count(right, &mut buffer[mid..]);
    let (mut i, mut j, mut k) = (0, 0, 0);
    while i < left.len() && j < right.len() {
        if right[j] < left[i] {
            buffer[k] = right[j];
            swaps += (left.len() - i) as u64;
            j += 1;
        } else {
            buffer[k] = left[i];
            i += 1;
        }
        k += 1;
    }
    buffer[k..k + left.len() - i].copy_from_slice(&left[i..]);
    let k2 = k + left.len() - i;
    buffer[k2..k2 + right.len() - j].copy_from_slice(&right[j..]);
    v.copy_from_slice(&buffer[..n]);
    swaps
}
