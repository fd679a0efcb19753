//! A collider's surface as triangles, for pictures and exported scenes: the geometry the
//! collision queries use, not the hand file's visual meshes.

use super::mesh::TriangleMesh;
use super::query::Collider;
use parry3d_f64::shape::{Ball, Capsule, Cuboid};

/// Segments around a sphere's or capsule's axis in its surface mesh.
pub const ROUND_SEGMENTS: u32 = 24;

/// Segments from pole to pole of a sphere's or capsule's surface mesh.
pub const POLE_SEGMENTS: u32 = 12;

impl Collider {
    /// The collider's surface in its own frame, counter-clockwise seen from outside: spheres
    /// and capsules as [`ROUND_SEGMENTS`] × [`POLE_SEGMENTS`] latitude–longitude meshes
    /// (their vertices on the exact surface), boxes as 12 triangles, hulls as their faces.
    /// `None` for a hull that could not be built (too few points) and a collider whose sizes
    /// are not finite.
    pub fn surface(&self) -> Option<TriangleMesh> {
        let (vertices, triangles) = match self {
            Collider::Sphere { radius } if radius.is_finite() => {
                Ball::new(*radius).to_trimesh(ROUND_SEGMENTS, POLE_SEGMENTS)
            }
            Collider::Capsule {
                half_length,
                radius,
            } if half_length.is_finite() && radius.is_finite() => {
                Capsule::new_z(*half_length, *radius).to_trimesh(ROUND_SEGMENTS, POLE_SEGMENTS)
            }
            Collider::Box { half_extents } if half_extents.iter().all(|x| x.is_finite()) => {
                Cuboid::new(*half_extents).to_trimesh()
            }
            Collider::ConvexHull {
                hull: Some(hull), ..
            } => hull.to_trimesh(),
            _ => return None,
        };
        Some(TriangleMesh {
            vertices,
            triangles,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Point3, Vector3};

    /// The enclosed volume by the divergence theorem, `Σ (a · (b × c)) / 6`: positive for an
    /// outward, closed surface.
    fn volume(mesh: &TriangleMesh) -> f64 {
        (0..mesh.triangles.len())
            .map(|t| {
                let [a, b, c] = mesh.corners(t);
                a.coords.dot(&b.coords.cross(&c.coords)) / 6.0
            })
            .sum()
    }

    #[test]
    fn surfaces_enclose_the_colliders_volumes() {
        let r = 0.01;
        let sphere = Collider::Sphere { radius: r }.surface().unwrap();
        let exact = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        // An inscribed polyhedron: a little less than the sphere, and every vertex on it.
        let v = volume(&sphere);
        assert!(v < exact && v > 0.95 * exact, "{v} against {exact}");
        assert!(sphere
            .vertices
            .iter()
            .all(|p| (p.coords.norm() - r).abs() < 1e-12));
        let capsule = Collider::Capsule {
            half_length: 0.02,
            radius: r,
        }
        .surface()
        .unwrap();
        let exact = exact + std::f64::consts::PI * r * r * 0.04;
        let v = volume(&capsule);
        assert!(v < exact && v > 0.95 * exact, "{v} against {exact}");
        let z = capsule.vertices.iter().map(|p| p.z).fold(0.0, f64::max);
        assert!((z - 0.03).abs() < 1e-12, "the capsule runs along z: {z}");
        let cuboid = Collider::Box {
            half_extents: Vector3::new(0.01, 0.02, 0.03),
        }
        .surface()
        .unwrap();
        assert_eq!(cuboid.triangles.len(), 12);
        assert!((volume(&cuboid) - 0.02 * 0.04 * 0.06).abs() < 1e-15);
        let corners: Vec<Point3<f64>> = (0..8)
            .map(|k| Point3::new((k & 1) as f64, (k >> 1 & 1) as f64, (k >> 2) as f64))
            .collect();
        let hull = Collider::convex_hull(corners).surface().unwrap();
        assert!((volume(&hull) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn degenerate_colliders_have_no_surface() {
        let two = vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0)];
        assert!(Collider::convex_hull(two).surface().is_none());
        assert!(Collider::Sphere { radius: f64::NAN }.surface().is_none());
    }
}
