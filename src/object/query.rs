//! Geometric queries on an object, through parry's BVH over its triangles.

use super::error::ObjectError;
use super::mesh::TriangleMesh;
use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query::{PointQueryWithLocation, Ray, RayCast};
use parry3d_f64::shape::{Ball, Capsule, ConvexPolyhedron, Cuboid, Shape, TriMesh, TriMeshFlags};
use std::sync::Arc;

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
    /// Distance from the query point (m, ≥ 0); for [`ObjectShape::nearest_contact`] the signed
    /// distance between the shapes, negative when they overlap.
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
    /// The convex hull of points ([`Collider::convex_hull`]).
    ConvexHull {
        /// The points (m).
        points: Vec<Point3<f64>>,
        /// Their hull, computed once (`None` for degenerate points).
        hull: Option<Arc<ConvexPolyhedron>>,
        /// The points its penetration is measured at: the hull's vertices, at most
        /// [`MAX_HULL_CORE_POINTS`] of them chosen by farthest-point selection.
        core: Arc<Vec<Point3<f64>>>,
        /// A sphere that holds the points: the centre of their bounding box and the radius.
        sphere: (Point3<f64>, f64),
    },
}

impl PartialEq for Collider {
    /// The same kind and numbers (a hull is its points').
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Collider::Sphere { radius: a }, Collider::Sphere { radius: b }) => a == b,
            (
                Collider::Capsule {
                    half_length: a,
                    radius: r,
                },
                Collider::Capsule {
                    half_length: b,
                    radius: s,
                },
            ) => a == b && r == s,
            (Collider::Box { half_extents: a }, Collider::Box { half_extents: b }) => a == b,
            (Collider::ConvexHull { points: a, .. }, Collider::ConvexHull { points: b, .. }) => {
                a == b
            }
            _ => false,
        }
    }
}

/// The most points a hull's penetration is measured at.
pub const MAX_HULL_CORE_POINTS: usize = 64;

/// Up to `count` of `points` spread over them: farthest-point selection from the point farthest
/// from their centroid (each next one the farthest from those chosen).
fn spread_subset(points: &[Point3<f64>], count: usize) -> Vec<Point3<f64>> {
    if points.len() <= count {
        return points.to_vec();
    }
    let centroid = points.iter().map(|p| p.coords).sum::<Vector3<f64>>() / points.len() as f64;
    let first = (0..points.len())
        .max_by(|&a, &b| {
            (points[a].coords - centroid)
                .norm()
                .total_cmp(&(points[b].coords - centroid).norm())
        })
        .unwrap_or(0);
    let mut nearest: Vec<f64> = points.iter().map(|p| (p - points[first]).norm()).collect();
    let mut chosen = vec![points[first]];
    while chosen.len() < count {
        let next = (0..points.len())
            .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]))
            .unwrap_or(0);
        chosen.push(points[next]);
        for (d, p) in nearest.iter_mut().zip(points) {
            *d = d.min((p - points[next]).norm());
        }
    }
    chosen
}

/// Query points farther than this from an object's bounding box centre (m) are moved towards
/// it onto a sphere of this radius before parry sees them: parry squares distances, which
/// overflow for points beyond ~1e154 m. Objects are at most a few thousand kilometres across
/// ([`crate::numbers::MAX_LENGTH`]), so the nearest face seen from there is the nearest face
/// seen from the point itself to within that sphere's angular resolution.
const FAR: f64 = 1e9;

impl Collider {
    /// The convex hull of `points`, computed once here, with the points its penetration is
    /// measured at.
    pub fn convex_hull(points: Vec<Point3<f64>>) -> Collider {
        let hull = ConvexPolyhedron::from_convex_hull(&points).map(Arc::new);
        let vertices = hull.as_ref().map_or(&points[..], |h| h.points());
        let core = Arc::new(spread_subset(vertices, MAX_HULL_CORE_POINTS));
        let (lo, hi) = points.iter().fold(
            (
                Vector3::repeat(f64::INFINITY),
                Vector3::repeat(f64::NEG_INFINITY),
            ),
            |(lo, hi), p| (lo.inf(&p.coords), hi.sup(&p.coords)),
        );
        let centre = Point3::from(if points.is_empty() {
            Vector3::zeros()
        } else {
            (lo + hi) / 2.0
        });
        let radius = points
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.0, f64::max);
        Collider::ConvexHull {
            points,
            hull,
            core,
            sphere: (centre, radius),
        }
    }

    /// Whether every size and point is a finite number (a collider that is not is never
    /// handed to parry).
    fn is_finite(&self) -> bool {
        match self {
            Collider::Sphere { radius } => radius.is_finite(),
            Collider::Capsule {
                half_length,
                radius,
            } => half_length.is_finite() && radius.is_finite(),
            Collider::Box { half_extents } => half_extents.iter().all(|x| x.is_finite()),
            Collider::ConvexHull { points, .. } => {
                points.iter().all(|p| p.iter().all(|x| x.is_finite()))
            }
        }
    }

    /// Calls `f` with the collider as a parry shape (`None` for a degenerate hull, and for a
    /// collider that is not a number).
    fn with_shape<R>(&self, f: impl FnOnce(&dyn Shape) -> R) -> Option<R> {
        if !self.is_finite() {
            return None;
        }
        Some(match self {
            Collider::Sphere { radius } => f(&Ball::new(*radius)),
            Collider::Capsule {
                half_length,
                radius,
            } => f(&Capsule::new_z(*half_length, *radius)),
            Collider::Box { half_extents } => f(&Cuboid::new(*half_extents)),
            Collider::ConvexHull { hull, .. } => f(hull.as_deref()?),
        })
    }

    /// A sphere that holds the collider: its centre (collider frame) and radius.
    fn bounding_sphere(&self) -> (Point3<f64>, f64) {
        match self {
            Collider::Sphere { radius } => (Point3::origin(), *radius),
            Collider::Capsule {
                half_length,
                radius,
            } => (Point3::origin(), half_length + radius),
            Collider::Box { half_extents } => (Point3::origin(), half_extents.norm()),
            Collider::ConvexHull { sphere, .. } => *sphere,
        }
    }

    /// How deep two colliders at their poses (each collider frame → a common frame) overlap
    /// (m, 0 when apart): parry's contact depth, after a bounding-sphere test.
    pub fn overlap(
        &self,
        pose: &Isometry3<f64>,
        other: &Collider,
        other_pose: &Isometry3<f64>,
    ) -> f64 {
        let ((a, ra), (b, rb)) = (self.bounding_sphere(), other.bounding_sphere());
        // Also apart for poses that are not numbers.
        let gap = (pose * a - other_pose * b).norm() - (ra + rb);
        if gap > 0.0 || gap.is_nan() {
            return 0.0;
        }
        self.with_shape(|a| {
            other.with_shape(|b| parry3d_f64::query::contact(pose, a, other_pose, b, 0.0))
        })
        .flatten()
        .and_then(|c| c.ok().flatten())
        .map_or(0.0, |c| (-c.dist).max(0.0))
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
            Collider::ConvexHull { core, .. } => (core.to_vec(), 0.0),
        }
    }
}

/// The mesh's vertices rounded to the nearest multiple of `q = 2^(⌊log₂ d⌋ − 52)`, `d` its
/// bounding-box diagonal: at most half an ulp at the mesh's own scale, so no coordinate of the
/// size of the mesh changes, while coordinates much smaller than it (1e-320 next to 0.1) become
/// multiples of `q`. parry's BVH bins triangles by `8 / (extent of their centres)`, which
/// overflows (and indexes out of bounds) when two centres differ by a subnormal amount; on the
/// grid, centres are equal or at least `q/2` apart.
fn snapped(mesh: &TriangleMesh) -> Vec<Point3<f64>> {
    let q = 2f64.powi(mesh.diagonal().log2().floor() as i32 - 52);
    mesh.vertices
        .iter()
        .map(|v| v.map(|x| (x / q).round() * q))
        .collect()
}

/// An object ready for queries: its repaired mesh in parry's BVH.
pub struct ObjectShape {
    mesh: TriangleMesh,
    trimesh: TriMesh,
    watertight: bool,
    /// The mesh's bounding box.
    bounds: [Point3<f64>; 2],
}

impl ObjectShape {
    /// Builds the BVH of a repaired mesh. `watertight` (from the [`super::RepairReport`]) enables
    /// the inside tests, computed with angle-weighted pseudo-normals (Bærentzen & Aanæs 2005).
    /// A mesh without triangles, or with a coordinate that is not finite, is an error.
    pub fn new(mesh: TriangleMesh, watertight: bool) -> Result<Self, ObjectError> {
        if mesh.triangles.is_empty() {
            return Err(ObjectError::Unusable(
                "an object needs at least one triangle",
            ));
        }
        if mesh
            .vertices
            .iter()
            .any(|v| v.iter().any(|x| !x.is_finite()))
        {
            return Err(ObjectError::Unusable(
                "an object's vertices must be finite numbers",
            ));
        }
        if mesh.diagonal() < super::MIN_EXTENT {
            return Err(ObjectError::Unusable(
                "an object must be at least a micrometre across",
            ));
        }
        let flags = if watertight {
            TriMeshFlags::ORIENTED
        } else {
            TriMeshFlags::empty()
        };
        let trimesh = TriMesh::with_flags(snapped(&mesh), mesh.triangles.clone(), flags)
            .map_err(|_| ObjectError::NotWatertight("a BVH"))?;
        Ok(ObjectShape {
            bounds: mesh.bounds(),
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
        let (projection, (triangle, _)) = self
            .trimesh
            .project_local_point_and_get_location(&self.within_reach(p), false);
        let triangle = triangle as usize;
        let point = SurfacePoint {
            point: projection.point,
            normal: self.mesh.face_normal(triangle),
            triangle,
            distance: (projection.point - p).norm(),
        };
        (point, projection.is_inside)
    }

    /// `p`, or for a point farther than [`FAR`] from the bounding box's centre the point at that
    /// distance in its direction (the centre's +x side for a point that is not a number).
    fn within_reach(&self, p: &Point3<f64>) -> Point3<f64> {
        let [lo, hi] = self.bounds;
        let centre = nalgebra::center(&lo, &hi);
        let d = p - centre;
        if d.norm() <= FAR {
            return *p;
        }
        // Divide by the largest entry first: the norm of a point at 1e200 overflows.
        let direction = (d / d.amax())
            .try_normalize(0.0)
            .filter(|u| u.iter().all(|x| x.is_finite()))
            .unwrap_or_else(Vector3::x);
        centre + direction * FAR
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
        // Rays from beyond reach, or that are not numbers, are not handed to parry.
        let [lo, hi] = self.bounds;
        let reachable = (origin - nalgebra::center(&lo, &hi)).norm() <= FAR
            && direction.norm().is_finite()
            && max_distance.is_finite();
        if !reachable {
            return None;
        }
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

    /// The nearest point of the object's surface to a collider at `pose` (collider frame →
    /// object frame), when the two are within `prediction` of each other or overlap: the
    /// surface point with its triangle's outward normal and the signed distance between the
    /// shapes (negative when they overlap; on a watertight object the overlap is also measured
    /// as in [`ObjectShape::penetration`], which sees colliders deep inside).
    pub fn nearest_contact(
        &self,
        collider: &Collider,
        pose: &Isometry3<f64>,
        prediction: f64,
    ) -> Option<SurfacePoint> {
        let clearance = self.box_clearance(collider, pose);
        if clearance > prediction || prediction.is_nan() {
            return None;
        }
        let found = collider
            .with_shape(|shape| {
                parry3d_f64::query::contact(
                    pose,
                    shape,
                    &Isometry3::identity(),
                    &self.trimesh,
                    prediction,
                )
            })?
            .ok()
            .flatten();
        let depth = if self.watertight {
            self.penetration(collider, pose)
        } else {
            0.0
        };
        let (point, distance) = match found {
            Some(c) => (c.point2, c.dist.min(-depth)),
            None if depth > 0.0 => {
                // Deep inside: the surface point nearest the collider's centre.
                (self.closest_point(&(pose * Point3::origin())).point, -depth)
            }
            None => return None,
        };
        let surface = self.closest_point(&point);
        Some(SurfacePoint {
            point: surface.point,
            normal: surface.normal,
            triangle: surface.triangle,
            distance,
        })
    }

    /// A lower bound of the gap between a collider at `pose` and the object: the distance from
    /// the centre of the collider's bounding sphere to the object's bounding box, less the
    /// sphere's radius (≤ 0 when they may touch). A pose or collider that is not a number is
    /// infinitely far.
    fn box_clearance(&self, collider: &Collider, pose: &Isometry3<f64>) -> f64 {
        let finite = pose.translation.vector.iter().all(|x| x.is_finite())
            && pose.rotation.coords.iter().all(|x| x.is_finite())
            && collider.is_finite();
        if !finite {
            return f64::INFINITY;
        }
        let [lo, hi] = self.bounds;
        let (centre, radius) = collider.bounding_sphere();
        let c = (pose * centre).coords;
        let outside = c.zip_zip_map(&lo.coords, &hi.coords, |c, l, h| {
            (l - c).max(c - h).max(0.0)
        });
        outside.norm() - radius
    }

    /// How deep a collider at `pose` (collider frame → object frame) penetrates the object
    /// (m, 0 when apart): the depth below the object's surface of the collider's deepest point.
    ///
    /// On a watertight object the collider is a core with a radius (a sphere: its centre and
    /// radius; a capsule: its segment, sampled at 9 points, and radius; a box: the 26
    /// corners, edge midpoints and face centres; a convex hull: up to 64 of its vertices, spread over it; radius 0),
    /// and the depth is `max_core (r − signed_distance(x))`: exact for spheres, sampled for the
    /// others. On an open mesh, which has no inside, it is parry's two-sided contact depth with
    /// the triangles.
    pub fn penetration(&self, collider: &Collider, pose: &Isometry3<f64>) -> f64 {
        if self.box_clearance(collider, pose) > 0.0 {
            return 0.0;
        }
        if !self.watertight {
            return collider
                .with_shape(|shape| {
                    parry3d_f64::query::contact(
                        pose,
                        shape,
                        &Isometry3::identity(),
                        &self.trimesh,
                        0.0,
                    )
                })
                .and_then(|c| c.ok().flatten())
                .map_or(0.0, |c| (-c.dist).max(0.0));
        }
        self.deepest_point(collider, pose)
            .map_or(0.0, |d| d.depth.max(0.0))
    }

    /// The collider's deepest point relative to a watertight object's surface (`None` on an
    /// open mesh): over the collider's core points `x` (see [`ObjectShape::penetration`]),
    /// the one with the largest `r − signed_distance(x)`. Its depth is negative when the
    /// collider is clear of the object (the clearance; for a collider whose bounding sphere
    /// (radius `ρ`) has its centre outside the object farther than `ρ`, the lower bound
    /// `distance − ρ`, with the sphere's centre as the point). The depth's
    /// gradient with respect to
    /// the core point is `−n`, `n` the outward normal of the nearest face.
    pub fn deepest_point(&self, collider: &Collider, pose: &Isometry3<f64>) -> Option<Deepest> {
        if !self.watertight {
            return None;
        }
        // Far from the object's bounding box: clear, without querying the mesh.
        let (sphere_centre, reach) = collider.bounding_sphere();
        let centre = pose * sphere_centre;
        let clearance = self.box_clearance(collider, pose);
        if clearance > 0.0 {
            return Some(Deepest {
                core_point: centre,
                depth: -clearance,
                normal: Vector3::zeros(),
            });
        }
        // The bounding sphere's centre outside the object and farther from it than the radius:
        // clear, by one query instead of one per core point.
        let (surface, inside) = self.project(&centre);
        if !inside && surface.distance > reach {
            return Some(Deepest {
                core_point: centre,
                depth: reach - surface.distance,
                normal: surface.normal,
            });
        }
        let (core, radius) = collider.core();
        core.iter()
            .map(|x| {
                let x = pose * x;
                let (surface, inside) = self.project(&x);
                let sd = if inside {
                    -surface.distance
                } else {
                    surface.distance
                };
                Deepest {
                    core_point: x,
                    depth: radius - sd,
                    normal: surface.normal,
                }
            })
            .max_by(|a, b| a.depth.total_cmp(&b.depth))
    }
}

/// A collider's deepest point in an object (see [`ObjectShape::deepest_point`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deepest {
    /// The core point (object frame).
    pub core_point: Point3<f64>,
    /// Its depth below the surface (m; negative: clearance).
    pub depth: f64,
    /// The outward normal of the nearest face (object frame).
    pub normal: Vector3<f64>,
}
