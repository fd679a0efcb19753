//! Ranks under one metric and the grasps whose rank moves most between two.

/// The rank of each value: 1 for the largest, ties sharing the mean of their positions, and
/// `None` values after all others (tied among themselves).
pub fn ranks(values: &[Option<f64>]) -> Vec<f64> {
    let n = values.len();
    let mut order: Vec<usize> = (0..n).collect();
    // Best first: larger values, then missing ones.
    let key = |i: usize| values[i].unwrap_or(f64::NEG_INFINITY);
    order.sort_by(|&a, &b| {
        values[b]
            .is_some()
            .cmp(&values[a].is_some())
            .then(key(b).total_cmp(&key(a)))
    });
    let mut out = vec![0.0; n];
    let mut start = 0;
    for i in 1..=n {
        if i == n || values[order[i]] != values[order[start]] {
            // Positions start+1 ..= i share their mean.
            let mean = (start + 1 + i) as f64 / 2.0;
            for &k in &order[start..i] {
                out[k] = mean;
            }
            start = i;
        }
    }
    out
}

/// A grasp whose rank differs between two metrics.
#[derive(Debug, Clone, PartialEq)]
pub struct Move {
    /// The grasp's index.
    pub index: usize,
    /// Its rank under the first metric.
    pub from: f64,
    /// Its rank under the second.
    pub to: f64,
}

/// The `count` grasps whose ranks differ most (largest `|from − to|` first, then by index).
pub fn largest_moves(first: &[f64], second: &[f64], count: usize) -> Vec<Move> {
    let mut moves: Vec<Move> = first
        .iter()
        .zip(second)
        .enumerate()
        .map(|(index, (&from, &to))| Move { index, from, to })
        .filter(|m| m.from != m.to)
        .collect();
    moves.sort_by(|a, b| {
        (b.from - b.to)
            .abs()
            .total_cmp(&(a.from - a.to).abs())
            .then(a.index.cmp(&b.index))
    });
    moves.truncate(count);
    moves
}
