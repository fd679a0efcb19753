//! Building a [`super::DistanceGrid`]: the nodes near the surface by rasterising each triangle's
//! grown bounding box, then the distance transform and flood fill of [`super::transform`].

use super::transform::{distance_transform, flood_outside};
use super::triangle::closest_point;
use super::UNKNOWN;
use crate::object::mesh::TriangleMesh;
use nalgebra::{Point3, Vector3};

/// A regular lattice of nodes `origin + spacing·(i, j, k)`, `i < dims[0]` etc., x fastest.
pub(super) struct Lattice {
    pub origin: Point3<f64>,
    pub spacing: f64,
    pub dims: [usize; 3],
}

impl Lattice {
    /// The index of node `(i, j, k)`.
    pub fn index(&self, i: usize, j: usize, k: usize) -> usize {
        i + self.dims[0] * (j + self.dims[1] * k)
    }

    /// The position of node `(i, j, k)`.
    pub fn node(&self, i: usize, j: usize, k: usize) -> Point3<f64> {
        self.origin + Vector3::new(i as f64, j as f64, k as f64) * self.spacing
    }

    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// The node range along axis `k` whose coordinates lie in `[lo, hi]`.
    fn range(&self, k: usize, lo: f64, hi: f64) -> std::ops::Range<usize> {
        let first = ((lo - self.origin[k]) / self.spacing).ceil().max(0.0) as usize;
        let last = ((hi - self.origin[k]) / self.spacing).floor() + 1.0;
        first..(last.max(0.0) as usize).min(self.dims[k])
    }
}

/// The grid's values `g` (see [`super`]) as `f32` bits: [`UNKNOWN`] at the nodes to be
/// computed exactly (those within `near` of a triangle, and those outside whose distance
/// transform to them is at most `shell`), `±(near/2 + e)` elsewhere.
pub(super) fn values(lattice: &Lattice, near: f64, shell: f64, mesh: &TriangleMesh) -> Vec<u32> {
    let band = rasterise(lattice, near, mesh);
    let transform = distance_transform(lattice, &band);
    let outside = flood_outside(lattice, &band);
    let half = 0.5 * near;
    let shell = (shell / lattice.spacing).powi(2) as f32;
    (0..lattice.len())
        .map(|n| {
            if band[n] || (outside[n] && transform[n] <= shell) {
                UNKNOWN
            } else {
                let far = half + lattice.spacing * (transform[n] as f64).sqrt();
                ((if outside[n] { far } else { -far }) as f32).to_bits()
            }
        })
        .collect()
}

/// How many node tests [`rasterise`] makes at most: the nodes in the triangles' bounding boxes
/// grown by `near`.
pub(super) fn raster_work(lattice: &Lattice, near: f64, mesh: &TriangleMesh) -> usize {
    (0..mesh.triangles.len())
        .map(|t| {
            grown_box(lattice, near, &mesh.corners(t))
                .map(|r| r.len())
                .iter()
                .product::<usize>()
        })
        .fold(0usize, usize::saturating_add)
}

/// The node ranges along x, y, z in the bounding box of a triangle's corners grown by `near`
/// (a little wider, so that rounding loses none of the nodes).
fn grown_box(
    lattice: &Lattice,
    near: f64,
    corners: &[Point3<f64>; 3],
) -> [std::ops::Range<usize>; 3] {
    let reach = near * (1.0 + 1e-9);
    let [a, b, c] = corners;
    [0, 1, 2].map(|k| {
        let lo = a[k].min(b[k]).min(c[k]) - reach;
        let hi = a[k].max(b[k]).max(c[k]) + reach;
        lattice.range(k, lo, hi)
    })
}

/// Which nodes lie within `near` of a triangle: each triangle tests the nodes of its bounding
/// box grown by `near` not yet found, first against its plane.
fn rasterise(lattice: &Lattice, near: f64, mesh: &TriangleMesh) -> Vec<bool> {
    // A little wider, so that rounding loses none of the nodes.
    let reach = near * (1.0 + 1e-9);
    let mut found = vec![false; lattice.len()];
    for t in 0..mesh.triangles.len() {
        let corners = mesh.corners(t);
        let [a, b, c] = corners;
        let normal = (b - a).cross(&(c - a)).normalize();
        let [rx, ry, rz] = grown_box(lattice, near, &corners);
        for k in rz {
            for j in ry.clone() {
                for i in rx.clone() {
                    let n = lattice.index(i, j, k);
                    if found[n] {
                        continue;
                    }
                    let v = lattice.node(i, j, k);
                    // (A degenerate triangle has no plane to test: NaN.)
                    let off_plane = normal.dot(&(v - a)).abs();
                    if (off_plane.is_nan() || off_plane <= reach)
                        && (v - closest_point(&v, &a, &b, &c)).norm_squared() <= reach * reach
                    {
                        found[n] = true;
                    }
                }
            }
        }
    }
    found
}
