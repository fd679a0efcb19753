//! Surface sampling: area-weighted random points, and an even-coverage subset of them.

use super::mesh::TriangleMesh;
use nalgebra::{Point3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A sampled surface point with its triangle's outward normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceSample {
    /// The point (m).
    pub point: Point3<f64>,
    /// Outward unit normal of its triangle.
    pub normal: Vector3<f64>,
    /// The triangle's index.
    pub triangle: usize,
}

/// `count` points uniformly distributed over the surface area, deterministic for a seed.
///
/// A triangle is drawn with probability proportional to its area (binary search in the
/// cumulative areas), then a point in it uniformly: with `u, v ~ U(0, 1)`,
/// `p = (1 − √u) a + √u (1 − v) b + √u v c`.
pub fn sample_surface(mesh: &TriangleMesh, count: usize, seed: u64) -> Vec<SurfaceSample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cumulative = Vec::with_capacity(mesh.triangles.len());
    let mut total = 0.0;
    for t in 0..mesh.triangles.len() {
        total += mesh.triangle_area(t);
        cumulative.push(total);
    }
    if total <= 0.0 {
        return Vec::new();
    }
    (0..count)
        .map(|_| {
            let target = rng.random_range(0.0..total);
            let t = cumulative
                .partition_point(|&c| c <= target)
                .min(cumulative.len() - 1);
            let [a, b, c] = mesh.corners(t);
            let (u, v): (f64, f64) = (rng.random_range(0.0..1.0), rng.random_range(0.0..1.0));
            let su = u.sqrt();
            let point = Point3::from(
                a.coords * (1.0 - su) + b.coords * (su * (1.0 - v)) + c.coords * (su * v),
            );
            SurfaceSample {
                point,
                normal: mesh.face_normal(t),
                triangle: t,
            }
        })
        .collect()
}

/// `count` points that cover the surface evenly: farthest-point selection from a pool of
/// `20 · count` area-weighted samples (each new point is the pool point farthest from those
/// chosen so far, the first one being the pool's first), deterministic for a seed.
pub fn sample_even(mesh: &TriangleMesh, count: usize, seed: u64) -> Vec<SurfaceSample> {
    let pool = sample_surface(mesh, 20 * count, seed);
    if pool.is_empty() || count == 0 {
        return Vec::new();
    }
    let mut nearest = vec![f64::INFINITY; pool.len()];
    let mut chosen = Vec::with_capacity(count);
    let mut next = 0;
    for _ in 0..count.min(pool.len()) {
        chosen.push(pool[next]);
        let p = pool[next].point;
        let mut farthest = (0, -1.0);
        for (i, s) in pool.iter().enumerate() {
            let d = (s.point - p).norm_squared();
            if d < nearest[i] {
                nearest[i] = d;
            }
            if nearest[i] > farthest.1 {
                farthest = (i, nearest[i]);
            }
        }
        next = farthest.0;
    }
    chosen
}
