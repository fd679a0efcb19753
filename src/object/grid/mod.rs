//! A signed-distance grid over a watertight object: certified bounds of the signed distance
//! everywhere in the grid, tight near the surface and outside it up to [`EXACT_BAND`].
//!
//! The nodes are a regular lattice `o + h·(i, j, k)` over the object's bounding box grown by a
//! margin. Let `φ` be the signed distance to the surface (negative inside) and `δ = h√3/2` half
//! a cell's diagonal. The **near** nodes are those within `2δ` of a triangle (found by testing,
//! for each triangle, the nodes of its bounding box grown by `2δ`); `e(v)` is the Euclidean
//! distance from node `v` to the nearest near node (an exact distance transform of the
//! lattice). The near nodes separate inside from outside (of two neighbouring nodes on either
//! side of the surface one is within `h/2 < 2δ` of it), so a flood fill of the other nodes from
//! the lattice's boundary finds the outside ones. Each node holds `g(v)`:
//!
//! - the near nodes, and the outside nodes with `e(v) ≤ w` ([`EXACT_BAND`]): `g(v) = φ(v)`, the
//!   exact query on the BVH (distance, and the sign from angle-weighted pseudo-normals),
//!   computed the first time a query needs the node (the grid is shared between threads;
//!   a node two threads compute at once gets the same value from both);
//! - the other nodes: `g(v) = ±(δ + e(v))`, signed by the flood fill, computed when the grid is
//!   built. `|φ(v) − g(v)| ≤ δ`: the point `y` with `|φ(y)| = δ` on the segment from `v` to its
//!   nearest surface point is within `δ` of the nearest corner `u` of its cell, which has
//!   `|φ(u)| ≤ 2δ` and is near, so `e(v) ≤ |v − u| ≤ |φ(v)| − δ + δ`; and
//!   `|φ(v)| ≤ |φ(u′)| + |v − u′| ≤ 2δ + e(v)` for the near node `u′` nearest `v`.
//!
//! So each node carries an interval `[g(v) − η(v), g(v) + η(v)] ∋ φ(v)`: `η = 0` for the nodes
//! with `−2δ ≤ g ≤ w + δ` (all exact, as the others have `g > w + δ` or `g < −δ − h`), `η = δ`
//! for the rest. As `φ` is 1-Lipschitz, a point `x` in a cell with corners `v` has
//!
//! `max_v (g(v) − η(v) − |x − v|) ≤ φ(x) ≤ min_v (g(v) + η(v) + |x − v|)`.
//!
//! With exact corners the bounds are within about `0.13 h` of `φ` on average (a plane at a
//! random angle); with far corners, within about `2δ`. The values are stored as `f32`; the
//! bounds are widened by their rounding.

mod build;
mod transform;
mod triangle;

use super::mesh::TriangleMesh;
use nalgebra::{Point3, Vector3};
use std::sync::atomic::{AtomicU32, Ordering};

/// How many nodes a grid aims at: the spacing is chosen so that the grid over the bounding box
/// and margin has about this many (2 MiB).
const TARGET_NODES: f64 = 524_288.0;

/// The width `w` of the band outside the surface where nodes are exact (m): hand colliders'
/// core radii are up to about a centimetre, so the core points of colliders about to touch the
/// object lie within it of the surface.
pub const EXACT_BAND: f64 = 0.012;

/// The finest spacing (m).
const MIN_SPACING: f64 = 2.5e-4;

/// The smallest margin around the bounding box (m): hand colliders' core points within it of
/// the object get bounds from the grid, those farther from the box's own distance.
const MIN_MARGIN: f64 = 0.02;

/// The node tests rasterising may take per node of the grid's target size ([`TARGET_NODES`]).
const RASTER_WORK_PER_NODE: usize = 32;

/// The node tests rasterising may take per triangle, in addition.
const RASTER_WORK_PER_TRIANGLE: usize = 256;

/// The spacing `h`, margin and nodes per axis of the grid over a box of size `extent`: the
/// margin is `max(MIN_MARGIN, 4h)`, and `h ≥ MIN_SPACING` the smallest (to a few per cent) for
/// which the grid has at most `TARGET_NODES` nodes. The node count `Π ((e_k + 2m)/h + 1)`
/// falls as `h` grows; the first guess `h = (V/TARGET_NODES)^⅓` from the box grown by
/// `MIN_MARGIN` is exact for boxes much larger than the margin, and grows by the count's
/// excess for thin or flat ones (whose cross-section keeps at least 9 nodes per axis).
fn lattice_size(extent: &Vector3<f64>) -> (f64, f64, [usize; 3]) {
    let volume = (extent + Vector3::repeat(2.0 * MIN_MARGIN)).product();
    let mut spacing = (volume / TARGET_NODES).cbrt().max(MIN_SPACING);
    loop {
        let margin = MIN_MARGIN.max(4.0 * spacing);
        let dims = [0, 1, 2].map(|k| ((extent[k] + 2.0 * margin) / spacing).ceil() as usize + 1);
        let nodes = dims.iter().map(|&d| d as f64).product::<f64>();
        if nodes <= 1.1 * TARGET_NODES || !spacing.is_finite() {
            return (spacing, margin, dims);
        }
        spacing *= (nodes / TARGET_NODES).cbrt().max(1.02);
    }
}

/// The bits of a node not computed yet (a NaN, which no distance is).
const UNKNOWN: u32 = 0x7fc0_0000;

/// Signed distances of a watertight object on a lattice (see the module's documentation).
#[derive(Debug)]
pub struct DistanceGrid {
    /// The node `(0, 0, 0)`.
    origin: Point3<f64>,
    /// The spacing `h` (m).
    spacing: f64,
    /// Nodes along x, y, z.
    dims: [usize; 3],
    /// The bits of `g(v)` as `f32` ([`UNKNOWN`] until computed), x fastest.
    values: Vec<AtomicU32>,
    /// `δ`.
    half_diagonal: f64,
    /// Added to every bound for the `f32` rounding of the values.
    rounding: f64,
}

impl DistanceGrid {
    /// Builds the grid of a repaired watertight mesh: `None` for a mesh without triangles, and
    /// for one whose triangles would test more than [`RASTER_WORK_PER_NODE`] nodes per node of
    /// the grid on average, plus [`RASTER_WORK_PER_TRIANGLE`] per triangle (long slivers
    /// crossing the grid), whose queries are then all exact.
    pub(crate) fn new(mesh: &TriangleMesh) -> Option<DistanceGrid> {
        if mesh.triangles.is_empty() {
            return None;
        }
        let [lo, hi] = mesh.bounds();
        let extent = hi - lo;
        let (spacing, margin, dims) = lattice_size(&extent);
        let origin = lo - Vector3::repeat(margin);
        let half_diagonal = 0.5 * 3f64.sqrt() * spacing;
        let lattice = build::Lattice {
            origin,
            spacing,
            dims,
        };
        let work_budget = RASTER_WORK_PER_NODE * TARGET_NODES as usize
            + RASTER_WORK_PER_TRIANGLE * mesh.triangles.len();
        if build::raster_work(&lattice, 2.0 * half_diagonal, mesh) > work_budget {
            return None;
        }
        let values = build::values(&lattice, 2.0 * half_diagonal, EXACT_BAND, mesh);
        // The largest |φ| in the grid is below its diagonal.
        let largest = (extent + Vector3::repeat(2.0 * margin)).norm();
        Some(DistanceGrid {
            origin,
            spacing,
            dims,
            values: values.into_iter().map(AtomicU32::new).collect(),
            half_diagonal,
            rounding: largest * f32::EPSILON as f64 + f64::EPSILON,
        })
    }

    /// The spacing `h` between nodes (m).
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// The number of nodes.
    pub fn nodes(&self) -> usize {
        self.values.len()
    }

    /// The number of exact nodes computed so far.
    pub fn computed(&self) -> usize {
        let band = [-2.0 * self.half_diagonal, EXACT_BAND + self.half_diagonal];
        self.values
            .iter()
            .map(|v| f32::from_bits(v.load(Ordering::Relaxed)) as f64)
            .filter(|g| (band[0]..=band[1]).contains(g))
            .count()
    }

    /// The memory the grid holds (bytes).
    pub fn heap_bytes(&self) -> usize {
        self.values.capacity() * std::mem::size_of::<AtomicU32>() + std::mem::size_of::<Self>()
    }

    /// A lower bound of the signed distance at `x` from the node `v` nearest it alone,
    /// `g(v) − η(v) − |x − v|` (valid as `φ` is 1-Lipschitz; within about `2δ` of
    /// [`DistanceGrid::bounds`]' lower bound, at an eighth of its cost): `None` outside the
    /// grid and where that node is not computed yet.
    pub(crate) fn quick_lower(&self, x: &Point3<f64>) -> Option<f64> {
        let mut node = [0usize; 3];
        let mut offset = Vector3::zeros();
        for k in 0..3 {
            let local = (x[k] - self.origin[k]) / self.spacing;
            if !(local >= 0.0 && local < (self.dims[k] - 1) as f64) {
                return None;
            }
            // Truncation is the floor for the coordinates in the grid.
            node[k] = (local + 0.5) as usize;
            offset[k] = local - node[k] as f64;
        }
        let [nx, ny, _] = self.dims;
        let bits = self.values[node[0] + nx * (node[1] + ny * node[2])].load(Ordering::Relaxed);
        if bits == UNKNOWN {
            return None;
        }
        let g = f32::from_bits(bits) as f64;
        let band = -2.0 * self.half_diagonal..=EXACT_BAND + self.half_diagonal;
        let uncertainty = if band.contains(&g) {
            0.0
        } else {
            self.half_diagonal
        };
        Some(g - uncertainty - offset.norm() * self.spacing - self.rounding)
    }

    /// Bounds `[lower, upper]` of the signed distance at `x` (m; see the module's
    /// documentation), `None` outside the grid; `exact` is the signed distance, for the nodes
    /// not computed yet.
    pub(crate) fn bounds(
        &self,
        x: &Point3<f64>,
        exact: impl Fn(&Point3<f64>) -> f64,
    ) -> Option<[f64; 2]> {
        // The cell's first node, and x's offsets from it in units of h.
        let mut cell = [0usize; 3];
        let mut fraction = [0.0; 3];
        for k in 0..3 {
            let local = (x[k] - self.origin[k]) / self.spacing;
            // Truncation is the floor for the coordinates in the grid.
            if !(local >= 0.0 && local < (self.dims[k] - 1) as f64) {
                return None;
            }
            cell[k] = local as usize;
            fraction[k] = local - cell[k] as f64;
        }
        let [nx, ny, _] = self.dims;
        let first = cell[0] + nx * (cell[1] + ny * cell[2]);
        let layer = nx * ny;
        let steps = [
            0,
            1,
            nx,
            nx + 1,
            layer,
            layer + 1,
            layer + nx,
            layer + nx + 1,
        ];
        // The squared offsets along each axis from the near (0) and far (1) node.
        let squares = fraction.map(|f| [f * f, (1.0 - f) * (1.0 - f)]);
        let band = [-2.0 * self.half_diagonal, EXACT_BAND + self.half_diagonal];
        let cube = &self.values[first..=first + steps[7]];
        let mut lower = f64::NEG_INFINITY;
        let mut upper = f64::INFINITY;
        for (corner, &step) in steps.iter().enumerate() {
            let [a, b, c] = [corner & 1, (corner >> 1) & 1, corner >> 2];
            let slot = &cube[step];
            let mut bits = slot.load(Ordering::Relaxed);
            if bits == UNKNOWN {
                let node = Vector3::new(
                    (cell[0] + a) as f64,
                    (cell[1] + b) as f64,
                    (cell[2] + c) as f64,
                );
                bits = (exact(&(self.origin + node * self.spacing)) as f32).to_bits();
                slot.store(bits, Ordering::Relaxed);
            }
            let g = f32::from_bits(bits) as f64;
            let distance = (squares[0][a] + squares[1][b] + squares[2][c]).sqrt() * self.spacing;
            let reach = distance
                + if (band[0]..=band[1]).contains(&g) {
                    0.0
                } else {
                    self.half_diagonal
                };
            lower = lower.max(g - reach);
            upper = upper.min(g + reach);
        }
        Some([lower - self.rounding, upper + self.rounding])
    }
}
