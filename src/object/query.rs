//! Geometric queries on an object, through parry's BVH over its triangles.

use super::error::ObjectError;
use super::mesh::TriangleMesh;
use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query::{PointQueryWithLocation, Ray, RayCast};
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Shape, TriMesh, TriMeshFlags};

/// A point on the object's surface with the outward normal of the triangle it lies on (face
/// normals, not interpolated: contact normals then agree with the faces the hand touches).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// The point (m).
    pub point: Point3<f64>,
    /// Outward unit normal of its triangle.
    pub normal: Vector3<f64>,
    /// The triangle's index.
    pub triangle: usize,
    /// Distance from the query point (m, ≥ 0).
    pub distance: f64,
}

/// A hand collider, in its own frame.
#[derive(Debug, Clone)]
pub enum Collider {
    /// A sphere about the origin.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A capsule along z from −half_length to +half_length.
    Capsule {
        /// Half the length of its segment (m).
        half_length: f64,
        /// Radius (m).
        radius: f64,
    },
    /// A box about the origin.
    Box {
        /// Half extents along x, y, z (m).
        half_extents: Vector3<f64>,
    },
    /// The convex hull of points.
    ConvexHull {
        /// The points (m).
        points: Vec<Point3<f64>>,
    },
}

impl Collider {
    fn shape(&self) -> Option<Box<dyn Shape>> {
        Some(match self {
            Collider::Sphere { radius } => Box::new(Ball::new(*radius)),
            Collider::Capsule {
                half_length,
                radius,
            } => Box::new(Capsule::new_z(*half_length, *radius)),
            Collider::Box { half_extents } => Box::new(Cuboid::new(*half_extents)),
            Collider::ConvexHull { points } => {
                Box::new(ConvexPolyhedron::from_convex_hull(points)?)
            }
        })
    }

    /// Points of the collider's core and the radius around them (see
    /// [`ObjectShape::penetration`]).
    fn core(&self) -> (Vec<Point3<f64>>, f64) {
        match self {
            Collider::Sphere { radius } => (vec![Point3::origin()], *radius),
            Collider::Capsule {
                half_length,
                radius,
            } => (
                (0..9)
                    .map(|k| Point3::new(0.0, 0.0, half_length * (k as f64 / 4.0 - 1.0)))
                    .collect(),
                *radius,
            ),
            Collider::Box { half_extents: h } => {
                let mut points = Vec::with_capacity(27);
                for i in -1..=1 {
                    for j in -1..=1 {
                        for k in -1..=1 {
                            if (i, j, k) != (0, 0, 0) {
                                points.push(Point3::new(
                                    h.x * i as f64,
                                    h.y * j as f64,
                                    h.z * k as f64,
                                ));
                            }
                        }
                    }
                }
                (points, 0.0)
            }
            Collider::ConvexHull { points } => (points.clone(), 0.0),
        }
    }
}

/// An object ready for queries: its repaired mesh in parry's BVH.
pub struct ObjectShape {
    mesh: TriangleMesh,
    trimesh: TriMesh,
    watertight: bool,
}

impl ObjectShape {
    /// Builds the BVH of a repaired mesh. `watertight` (from the [`super::RepairReport`]) enables
    /// the inside tests, computed with angle-weighted pseudo-normals (Bærentzen & Aanæs 2005).
    pub fn new(mesh: TriangleMesh, watertight: bool) -> Result<Self, ObjectError> {
        let flags = if watertight {
            TriMeshFlags::ORIENTED
        } else {
            TriMeshFlags::empty()
        };
        let trimesh = TriMesh::with_flags(mesh.vertices.clone(), mesh.triangles.clone(), flags)
            .map_err(|_| ObjectError::NotWatertight("a BVH"))?;
        Ok(ObjectShape {
            mesh,
            trimesh,
            watertight,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &TriangleMesh {
        &self.mesh
    }

    /// Whether inside tests and signed distances are available.
    pub fn is_watertight(&self) -> bool {
        self.watertight
    }

    /// The closest surface point to `p`.
    pub fn closest_point(&self, p: &Point3<f64>) -> SurfacePoint {
        self.project(p).0
    }

    /// The closest surface point and whether `p` is inside (meaningful for watertight meshes,
    /// whose BVH carries pseudo-normals): one BVH descent for both.
    fn project(&self, p: &Point3<f64>) -> (SurfacePoint, bool) {
        let (projection, (triangle, _)) =
            self.trimesh.project_local_point_and_get_location(p, false);
        let triangle = triangle as usize;
        let point = SurfacePoint {
            point: projection.point,
            normal: self.mesh.face_normal(triangle),
            triangle,
            distance: (projection.point - p).norm(),
        };
        (point, projection.is_inside)
    }

    /// Whether `p` is inside the solid (watertight meshes only).
    pub fn contains(&self, p: &Point3<f64>) -> Result<bool, ObjectError> {
        Ok(self.signed_distance(p)? < 0.0)
    }

    /// Signed distance from `p` to the surface: negative inside (watertight meshes only).
    pub fn signed_distance(&self, p: &Point3<f64>) -> Result<f64, ObjectError> {
        if !self.watertight {
            return Err(ObjectError::NotWatertight("an inside test"));
        }
        let (surface, inside) = self.project(p);
        Ok(if inside {
            -surface.distance
        } else {
            surface.distance
        })
    }

    /// The first surface point hit by the ray `origin + t·direction`, `0 ≤ t ≤ max_distance`
    /// (`direction` need not be unit; `t` is then in its units).
    pub fn cast_ray(
        &self,
        origin: &Point3<f64>,
        direction: &Vector3<f64>,
        max_distance: f64,
    ) -> Option<SurfacePoint> {
        let ray = Ray::new(*origin, *direction);
        let hit = self
            .trimesh
            .cast_local_ray_and_get_normal(&ray, max_distance, false)?;
        let triangle = match hit.feature {
            parry3d_f64::shape::FeatureId::Face(f) => (f as usize) % self.mesh.triangles.len(),
            _ => 0,
        };
        Some(SurfacePoint {
            point: ray.point_at(hit.time_of_impact),
            normal: self.mesh.face_normal(triangle),
            triangle,
            distance: hit.time_of_impact * direction.norm(),
        })
    }

    /// How deep a collider at `pose` (collider frame → object frame) penetrates the object
    /// (m, 0 when apart): the depth below the object's surface of the collider's deepest point.
    ///
    /// On a watertight object the collider is a core with a radius (a sphere: its centre and
    /// radius; a capsule: its segment, sampled at 9 points, and radius; a box: the 26
    /// corners, edge midpoints and face centres; a convex hull: its points; radius 0),
    /// and the depth is `max_core (r − signed_distance(x))`: exact for spheres, sampled for the
    /// others. On an open mesh, which has no inside, it is parry's two-sided contact depth with
    /// the triangles.
    pub fn penetration(&self, collider: &Collider, pose: &Isometry3<f64>) -> f64 {
        if !self.watertight {
            let Some(shape) = collider.shape() else {
                return 0.0;
            };
            return parry3d_f64::query::contact(
                pose,
                shape.as_ref(),
                &Isometry3::identity(),
                &self.trimesh,
                0.0,
            )
            .ok()
            .flatten()
            .map_or(0.0, |c| (-c.dist).max(0.0));
        }
        let (core, radius) = collider.core();
        core.iter()
            .map(|x| {
                let (surface, inside) = self.project(&(pose * x));
                radius
                    - if inside {
                        -surface.distance
                    } else {
                        surface.distance
                    }
            })
            .fold(0.0, f64::max)
    }
}
