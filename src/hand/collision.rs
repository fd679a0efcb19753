//! The hand's collision geometry against an object: geom colliders, their poses and the
//! hand's penetration depth.

use super::kinematics::HandState;
use super::model::{GeomShape, HandModel};
use crate::object::{Collider, ObjectShape};
use nalgebra::{Isometry3, Point3, Vector3};

impl GeomShape {
    /// The collider of this shape in the geom's frame: spheres, capsules and boxes as they are,
    /// meshes as their convex hulls, cylinders and ellipsoids as the hulls of 64 and 66 surface
    /// points; `None` for a plane.
    pub fn collider(&self) -> Option<Collider> {
        let ring = |half: f64, scale: Vector3<f64>| {
            (0..32).flat_map(move |k| {
                let a = std::f64::consts::TAU * k as f64 / 32.0;
                [-half, half]
                    .map(|z| Point3::new(a.cos() * scale.x, a.sin() * scale.y, z * scale.z))
            })
        };
        Some(match self {
            GeomShape::Sphere { radius } => Collider::Sphere { radius: *radius },
            GeomShape::Capsule {
                radius,
                half_length,
            } => Collider::Capsule {
                half_length: *half_length,
                radius: *radius,
            },
            GeomShape::Box { half_extents } => Collider::Box {
                half_extents: *half_extents,
            },
            GeomShape::Cylinder {
                radius,
                half_length,
            } => Collider::ConvexHull {
                points: ring(*half_length, Vector3::new(*radius, *radius, 1.0)).collect(),
            },
            GeomShape::Ellipsoid { radii } => {
                // Rings at z = ±r_z/2 (radius √3/2 of the equator's) and the poles.
                let mut points: Vec<Point3<f64>> =
                    ring(0.5, Vector3::new(radii.x * 0.866, radii.y * 0.866, radii.z)).collect();
                points.push(Point3::new(0.0, 0.0, radii.z));
                points.push(Point3::new(0.0, 0.0, -radii.z));
                Collider::ConvexHull { points }
            }
            GeomShape::Mesh(mesh) => Collider::ConvexHull {
                points: mesh.vertices.clone(),
            },
            GeomShape::Plane { .. } => return None,
        })
    }
}

impl HandState {
    /// Geom `g`'s pose in the hand file's world frame.
    pub fn geom_pose(&self, model: &HandModel, g: usize) -> Isometry3<f64> {
        let geom = &model.geoms[g];
        Isometry3::from_parts(self.body_pos[geom.body].into(), self.body_quat[geom.body])
            * Isometry3::from_parts(geom.pos.into(), geom.quat)
    }

    /// The deepest penetration of any collision geom into `object` (m, 0 when none), with the
    /// hand's world frame at `base` and the object's frame at `object_pose` in the scene
    /// ([`ObjectShape::penetration`]).
    pub fn penetration(
        &self,
        model: &HandModel,
        base: &Isometry3<f64>,
        object: &ObjectShape,
        object_pose: &Isometry3<f64>,
    ) -> f64 {
        let to_object = object_pose.inverse() * base;
        (0..model.geoms.len())
            .filter(|&g| model.geoms[g].collision)
            .filter_map(|g| {
                let collider = model.geoms[g].shape.collider()?;
                Some(object.penetration(&collider, &(to_object * self.geom_pose(model, g))))
            })
            .fold(0.0, f64::max)
    }
}
