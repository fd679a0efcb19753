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
}
