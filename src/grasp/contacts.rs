//! Contacts between the posed hand and the object.
//!
//! A contact exists where a hand collision geom is within the tolerance (1 mm by default) of
//! the object's surface or overlaps it: one per geom, at the object's surface point nearest the
//! geom, with the inward normal of the object's face there (the direction the finger pushes),
//! on the geom's body (whose Jacobian at that point carries the contact force to the joints).
//! Geoms are used as their colliders ([`crate::hand::GeomShape::collider`]); planes are
//! skipped.

use super::file::ContactSpec;
use super::scene::Scene;
use super::GraspError;
use crate::hand::HandModel;
use nalgebra::{Isometry3, Point3, Vector3};

/// The default detection tolerance (m).
pub const DEFAULT_CONTACT_TOLERANCE: f64 = 1e-3;

/// A contact in the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneContact {
    /// The hand body.
    pub body: usize,
    /// The geom it was found on (`None` for an explicit contact).
    pub geom: Option<usize>,
    /// The nearest pad of the body (within 1 cm), or the explicit contact's pad.
    pub pad: Option<String>,
    /// The point (m, scene frame), on the object's surface.
    pub point: Vector3<f64>,
    /// The unit normal into the object (scene frame).
    pub normal: Vector3<f64>,
    /// How far the geom penetrates the object (m; negative: the gap to it).
    pub depth: f64,
}

/// A geom's pose in the object's frame.
fn geom_in_object(scene: &Scene, g: usize) -> Isometry3<f64> {
    scene.world.object_pose.inverse()
        * scene.base_pose
        * scene.state.geom_pose(&scene.world.hand, g)
}

/// The nearest pad of `body` to a scene point, within 1 cm.
fn nearest_pad(scene: &Scene, body: usize, point: &Vector3<f64>) -> Option<String> {
    let local = body_local(scene, body, point);
    scene
        .world
        .hand
        .pads
        .iter()
        .filter(|p| p.body == body)
        .map(|p| ((p.position - local).norm(), &p.name))
        .filter(|(d, _)| *d < 0.01)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, n)| n.clone())
}

/// A scene point in a body's frame.
fn body_local(scene: &Scene, body: usize, point: &Vector3<f64>) -> Vector3<f64> {
    let in_hand = scene
        .base_pose
        .inverse_transform_point(&Point3::from(*point));
    scene.state.body_quat[body]
        .inverse_transform_vector(&(in_hand.coords - scene.state.body_pos[body]))
}

/// The contacts of the posed hand with the object (see the module's documentation).
pub fn detect_contacts(scene: &Scene, tolerance: f64) -> Vec<SceneContact> {
    let model: &HandModel = &scene.world.hand;
    (0..model.geoms.len())
        .filter(|&g| model.geoms[g].collision)
        .filter_map(|g| {
            let collider = model.colliders[g].as_ref()?;
            let found = scene.world.object.nearest_contact(
                collider,
                &geom_in_object(scene, g),
                tolerance,
            )?;
            if found.distance > tolerance {
                return None;
            }
            let point = (scene.world.object_pose * found.point).coords;
            let normal = -(scene.world.object_pose.rotation * found.normal);
            let body = model.geoms[g].body;
            Some(SceneContact {
                body,
                geom: Some(g),
                pad: nearest_pad(scene, body, &point),
                point,
                normal,
                depth: -found.distance,
            })
        })
        .collect()
}

/// Whether one of `contacts` is on pad `pad` of the model (a detected contact is on the nearest
/// pad of its body within 1 cm).
pub fn pad_touches(model: &HandModel, pad: usize, contacts: &[SceneContact]) -> bool {
    let name = &model.pads[pad].name;
    contacts.iter().any(|c| c.pad.as_ref() == Some(name))
}

/// The deepest penetration of any hand collision geom into the object (m, 0 when none).
pub fn max_penetration(scene: &Scene) -> f64 {
    scene.state.penetration(
        &scene.world.hand,
        &scene.base_pose,
        &scene.world.object,
        &scene.world.object_pose,
    )
}

/// Warnings about explicit contacts (`contacts[k]` of a grasp file) that are not where a
/// contact can be: a point farther than `tolerance` from the object's surface, or from every
/// collision geom of its body.
pub fn explicit_contact_warnings(
    scene: &Scene,
    contacts: &[SceneContact],
    tolerance: f64,
) -> Vec<String> {
    let model = &scene.world.hand;
    let mut warnings = Vec::new();
    for (k, c) in contacts.iter().enumerate() {
        let in_object = scene
            .world
            .object_pose
            .inverse_transform_point(&Point3::from(c.point));
        let off_surface = scene.world.object.closest_point(&in_object).distance;
        if off_surface > tolerance {
            warnings.push(format!(
                "contacts[{k}]: the point is {:.3} mm from the object's surface (tolerance {:.3} mm)",
                off_surface * 1e3,
                tolerance * 1e3
            ));
        }
        let point = crate::object::Collider::Sphere { radius: 0.0 };
        let at = Isometry3::translation(c.point.x, c.point.y, c.point.z);
        let off_body = (0..model.geoms.len())
            .filter(|&g| model.geoms[g].body == c.body && model.geoms[g].collision)
            .filter_map(|g| {
                let collider = model.colliders[g].as_ref()?;
                let pose = scene.base_pose * scene.state.geom_pose(model, g);
                Some(
                    point
                        .contact_with(&at, collider, &pose, f64::INFINITY)
                        .map_or(f64::INFINITY, |c| c.distance.max(0.0)),
                )
            })
            .fold(None, |m: Option<f64>, d| Some(m.map_or(d, |m| m.min(d))));
        if let Some(d) = off_body.filter(|d| *d > tolerance) {
            warnings.push(format!(
                "contacts[{k}]: the point is {:.3} mm from every collision geom of body `{}`",
                d * 1e3,
                model.bodies[c.body].name.as_deref().unwrap_or("(unnamed)")
            ));
        }
    }
    warnings
}

/// Explicit contacts from a grasp file, their bodies looked up by name (the hand's fixed root
/// included, `world` for the hand file's world body).
pub fn explicit_contacts(
    scene: &Scene,
    specs: &[ContactSpec],
) -> Result<Vec<SceneContact>, GraspError> {
    specs
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let body = scene.world.hand.body(&c.body).ok_or_else(|| {
                GraspError::invalid(
                    &format!("contacts[{k}].body"),
                    format!(
                        "{} has no body `{}`",
                        scene.world.hand_path.display(),
                        c.body
                    ),
                )
            })?;
            if let Some(pad) = &c.pad {
                let hand = &scene.world.hand;
                let Some(found) = hand.pads.iter().find(|p| &p.name == pad) else {
                    return Err(GraspError::invalid(
                        &format!("contacts[{k}].pad"),
                        format!(
                            "{} has no pad `{pad}` (see `hand info`)",
                            scene.world.hand_path.display()
                        ),
                    ));
                };
                if found.body != body {
                    return Err(GraspError::invalid(
                        &format!("contacts[{k}].pad"),
                        format!(
                            "pad `{pad}` is on body `{}`, not on the contact's body `{}`",
                            hand.bodies[found.body]
                                .name
                                .as_deref()
                                .unwrap_or("(unnamed)"),
                            c.body
                        ),
                    ));
                }
            }
            Ok(SceneContact {
                body,
                geom: None,
                pad: c.pad.clone(),
                point: Vector3::from(c.point),
                normal: Vector3::from(c.normal),
                depth: 0.0,
            })
        })
        .collect()
}
