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
            } => Collider::convex_hull(
                ring(*half_length, Vector3::new(*radius, *radius, 1.0)).collect(),
            ),
            GeomShape::Ellipsoid { radii } => {
                // Rings at z = ±r_z/2 (radius √3/2 of the equator's) and the poles.
                let mut points: Vec<Point3<f64>> =
                    ring(0.5, Vector3::new(radii.x * 0.866, radii.y * 0.866, radii.z)).collect();
                points.push(Point3::new(0.0, 0.0, radii.z));
                points.push(Point3::new(0.0, 0.0, -radii.z));
                Collider::convex_hull(points)
            }
            GeomShape::Mesh(mesh) => Collider::convex_hull(mesh.vertices.clone()),
            GeomShape::Plane { .. } => return None,
        })
    }
}

impl HandModel {
    /// The pairs of collision geoms that MuJoCo collides within the hand, as its collision
    /// filter decides: with `weld(b)` the body a body is rigidly fixed to (itself if it has a
    /// joint, else its parent's weld; the world's is 0), geoms on bodies of one weld never
    /// collide, nor those whose welds are parent and child (MuJoCo's parent filter, both welds
    /// other than the world), nor those of body pairs the file's `<contact><exclude>` lists;
    /// the others collide when their bits match (`contype₁ & conaffinity₂ ≠ 0` or
    /// `contype₂ & conaffinity₁ ≠ 0`).
    pub fn self_collision_pairs(&self) -> Vec<[usize; 2]> {
        let mut weld = vec![0usize; self.bodies.len()];
        for (b, body) in self.bodies.iter().enumerate() {
            weld[b] = match body.parent {
                Some(p) if body.joints.is_empty() => weld[p],
                _ => b,
            };
        }
        let parent_weld = |w: usize| self.bodies[w].parent.map_or(0, |p| weld[p]);
        let excluded = |a: usize, b: usize| {
            self.contact_exclusions
                .iter()
                .any(|&[x, y]| (x, y) == (a, b) || (x, y) == (b, a))
        };
        let mut pairs = Vec::new();
        for g1 in 0..self.geoms.len() {
            for g2 in g1 + 1..self.geoms.len() {
                let (x, y) = (&self.geoms[g1], &self.geoms[g2]);
                let (a, b) = (x.body, y.body);
                let compatible =
                    (x.contype & y.conaffinity) != 0 || (y.contype & x.conaffinity) != 0;
                let (wa, wb) = (weld[a], weld[b]);
                let family = wa == wb
                    || (wa != 0 && wb != 0 && (wa == parent_weld(wb) || wb == parent_weld(wa)));
                if self.colliders[g1].is_some()
                    && self.colliders[g2].is_some()
                    && compatible
                    && !family
                    && !excluded(a, b)
                {
                    pairs.push([g1, g2]);
                }
            }
        }
        pairs
    }
}

impl HandState {
    /// The deepest overlap (m, 0 when none) of the geom pairs `pairs` (from
    /// [`HandModel::self_collision_pairs`]) at the current pose, with the pair.
    pub fn self_penetration(
        &self,
        model: &HandModel,
        pairs: &[[usize; 2]],
    ) -> (f64, Option<[usize; 2]>) {
        let mut deepest = (0.0, None);
        for &[a, b] in pairs {
            let (Some(ca), Some(cb)) = (&model.colliders[a], &model.colliders[b]) else {
                continue;
            };
            let depth = ca.overlap(&self.geom_pose(model, a), cb, &self.geom_pose(model, b));
            if depth > deepest.0 {
                deepest = (depth, Some([a, b]));
            }
        }
        deepest
    }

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
                let collider = model.colliders[g].as_ref()?;
                Some(object.penetration(collider, &(to_object * self.geom_pose(model, g))))
            })
            .fold(0.0, f64::max)
    }
}
