//! An indexed triangle mesh.

use nalgebra::{Point3, Vector3};

/// Vertices and triangles (indices into the vertices, counter-clockwise seen from outside once
/// repaired), in metres.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions.
    pub vertices: Vec<Point3<f64>>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// The corners of triangle `t`.
    pub fn corners(&self, t: usize) -> [Point3<f64>; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.vertices[a as usize],
            self.vertices[b as usize],
            self.vertices[c as usize],
        ]
    }

    /// `(b − a) × (c − a)`: twice the area times the unit normal of triangle `t`.
    pub fn doubled_area_normal(&self, t: usize) -> Vector3<f64> {
        let [a, b, c] = self.corners(t);
        (b - a).cross(&(c - a))
    }

    /// The unit normal of triangle `t` (right-hand rule on its corner order).
    pub fn face_normal(&self, t: usize) -> Vector3<f64> {
        self.doubled_area_normal(t).normalize()
    }

    /// Area of triangle `t`.
    pub fn triangle_area(&self, t: usize) -> f64 {
        0.5 * self.doubled_area_normal(t).norm()
    }

    /// Total surface area, `Σ_t ½ ‖(b − a) × (c − a)‖`.
    pub fn surface_area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| self.triangle_area(t))
            .sum()
    }

    /// The axis-aligned bounds `[min, max]` (both the origin for an empty mesh).
    pub fn bounds(&self) -> [Point3<f64>; 2] {
        let mut lo = Point3::from([f64::INFINITY; 3]);
        let mut hi = Point3::from([f64::NEG_INFINITY; 3]);
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        if self.vertices.is_empty() {
            return [Point3::origin(); 2];
        }
        [lo, hi]
    }

    /// The length of the bounding box's diagonal.
    pub fn diagonal(&self) -> f64 {
        let [lo, hi] = self.bounds();
        (hi - lo).norm()
    }
}
