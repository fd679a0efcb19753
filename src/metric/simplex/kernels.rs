//! The simplex's inner loops. They are `#[inline(always)]` so that they take the instruction set
//! of the function they are inlined into: [`super::engine::Engine::run`] is compiled twice, for
//! the baseline target and (chosen at run time where the processor has them) with AVX2 and FMA,
//! which run these short dense loops about twice as fast.

/// `y += a · x` (over the shorter of the two).
#[inline(always)]
pub fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, &xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// `Σ x_i y_i` (over the shorter of the two), with four partial sums so that the loop
/// vectorises.
#[inline(always)]
pub fn dot(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    let (x, y) = (&x[..n], &y[..n]);
    let mut s = [0.0; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let (xr, yr) = (xc.remainder(), yc.remainder());
    for (a, b) in xc.zip(yc) {
        for k in 0..4 {
            s[k] += a[k] * b[k];
        }
    }
    let tail: f64 = xr.iter().zip(yr).map(|(a, b)| a * b).sum();
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

/// The index of the first largest element of `x`, if that element is positive. The maximum is
/// taken over four lanes so that the loop vectorises; the index is then found by a scan.
#[inline(always)]
pub fn argmax_positive(x: &[f64]) -> Option<usize> {
    let mut lanes = [0.0f64; 4];
    let chunks = x.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            lanes[k] = if c[k] > lanes[k] { c[k] } else { lanes[k] };
        }
    }
    let mut best = lanes[0].max(lanes[1]).max(lanes[2].max(lanes[3]));
    for &v in rest {
        best = if v > best { v } else { best };
    }
    if best > 0.0 {
        x.iter().position(|&v| v == best)
    } else {
        None
    }
}

/// The smallest element of `x` (+∞ for none), over four lanes so that the loop vectorises.
#[inline(always)]
pub fn min(x: &[f64]) -> f64 {
    let mut lanes = [f64::INFINITY; 4];
    let chunks = x.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            lanes[k] = if c[k] < lanes[k] { c[k] } else { lanes[k] };
        }
    }
    let mut least = lanes[0].min(lanes[1]).min(lanes[2].min(lanes[3]));
    for &v in rest {
        least = if v < least { v } else { least };
    }
    least
}

/// Whether this processor runs the AVX2 + FMA build of the simplex.
pub fn has_avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_match_plain_loops() {
        let x: Vec<f64> = (0..37).map(|i| (i as f64 * 0.37).sin()).collect();
        let mut y: Vec<f64> = (0..37).map(|i| (i as f64 * 0.11).cos()).collect();
        let expected_dot: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
        assert!((dot(&x, &y) - expected_dot).abs() < 1e-12);
        let expected: Vec<f64> = x.iter().zip(&y).map(|(a, b)| b + 2.5 * a).collect();
        axpy(2.5, &x, &mut y);
        for (a, b) in y.iter().zip(&expected) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn argmax_finds_the_first_largest_positive_element() {
        assert_eq!(argmax_positive(&[]), None);
        assert_eq!(argmax_positive(&[0.0, -1.0, 0.0]), None);
        let x = [0.5, 3.0, 1.0, 3.0, 0.0, 2.0, 7.0, 7.0, 1.0];
        assert_eq!(argmax_positive(&x), Some(6));
        assert_eq!(argmax_positive(&x[..6]), Some(1));
        assert_eq!(argmax_positive(&x[..1]), Some(0));
    }

    #[test]
    fn min_is_the_smallest_element() {
        assert_eq!(min(&[]), f64::INFINITY);
        assert_eq!(min(&[3.0, 2.0, 5.0, 4.0, 1.5, 9.0]), 1.5);
        assert_eq!(min(&[3.0, -2.0, 5.0, 4.0, 1.5]), -2.0);
    }
}
