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

/// Draws area-weighted surface points of one mesh: its cumulative triangle areas, built once.
///
/// A triangle is drawn with probability proportional to its area (binary search in the
/// cumulative areas), then a point in it uniformly: with `u, v ~ U(0, 1)`,
/// `p = (1 − √u) a + √u (1 − v) b + √u v c`.
#[derive(Debug, Clone)]
pub struct SurfaceSampler {
    cumulative: Vec<f64>,
    total: f64,
}

impl SurfaceSampler {
    /// The sampler of `mesh`.
    pub fn new(mesh: &TriangleMesh) -> Self {
        let mut cumulative = Vec::with_capacity(mesh.triangles.len());
        let mut total = 0.0;
        for t in 0..mesh.triangles.len() {
            total += mesh.triangle_area(t);
            cumulative.push(total);
        }
        SurfaceSampler { cumulative, total }
    }

    /// One point of `mesh` (the mesh the sampler was built for), `None` for a mesh of no area.
    pub fn sample<R: rand::Rng + ?Sized>(
        &self,
        mesh: &TriangleMesh,
        rng: &mut R,
    ) -> Option<SurfaceSample> {
        if self.total <= 0.0 {
            return None;
        }
        let target = rng.random_range(0.0..self.total);
        let t = self
            .cumulative
            .partition_point(|&c| c <= target)
            .min(self.cumulative.len() - 1);
        let [a, b, c] = mesh.corners(t);
        let (u, v): (f64, f64) = (rng.random_range(0.0..1.0), rng.random_range(0.0..1.0));
        let su = u.sqrt();
        let point =
            Point3::from(a.coords * (1.0 - su) + b.coords * (su * (1.0 - v)) + c.coords * (su * v));
        Some(SurfaceSample {
            point,
            normal: mesh.face_normal(t),
            triangle: t,
        })
    }
}

/// `count` points uniformly distributed over the surface area ([`SurfaceSampler`]),
/// deterministic for a seed.
pub fn sample_surface(mesh: &TriangleMesh, count: usize, seed: u64) -> Vec<SurfaceSample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let sampler = SurfaceSampler::new(mesh);
    (0..count)
        .map_while(|_| sampler.sample(mesh, &mut rng))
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
