//! Pads: named contact regions on link surfaces, each a point with an outward normal on a body.
//!
//! A sidecar file next to the model, `NAME.pads.json` for `NAME.xml`, always wins:
//! `{"pads": [{"name": "ff_distal_pad", "body": "rh_ffdistal", "position": [x, y, z],
//! "normal": [x, y, z]}]}`, position and normal in the body's frame; its pads are the model's.
//! Without one, the pads are
//! 1. MJCF sites whose names end in `_pad`, and those ending in `_side` on the bodies of a digit
//!    ([`crate::hand::digits`]) with a joint of their own that no spatial tendon routes through
//!    (MyoHand's `*_side` sites are tendon wrapping sides on bones, not contact regions); the
//!    site's z axis is the outward normal;
//! 2. derived from the collision geometry for each body of a digit, and for the palm (the body
//!    the digits branch from, when it has a joint of its own), that has no site pad: one pad,
//!    `BODY_pad`, on the body's largest collision geom (by bounding volume), on the side its
//!    point moves to when the body flexes (the palmar side): with the flexion axis `u` through
//!    `a` (the widest-ranged hinge at or above the body, turned towards the side its range
//!    mostly lies on, see [`flexion_axis`]) and the geom's
//!    centre `c` (a mesh's vertex centroid), the direction `d = u × (c − a)`; the pad is the
//!    geom's surface point along `d` from `c` (taken perpendicular to a capsule's or
//!    cylinder's axis; the centre of the box face facing `d`; where a ray from a mesh's
//!    centroid leaves it), its normal that surface's outward normal. The palm's pad faces the
//!    mean of the digits' pad normals at the reference pose.

use super::digits::{body_digits, digits};
use super::kinematics::HandState;
use super::model::{GeomShape, HandModel, JointKind, PathElement};
use super::HandError;
use crate::object::ObjectShape;
use nalgebra::{Isometry3, Point3, Vector3};
use serde::Deserialize;
use std::path::Path;

/// Where a pad came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PadSource {
    /// An MJCF site named `*_pad` or `*_side`.
    Site,
    /// The sidecar `NAME.pads.json`.
    Sidecar,
    /// Derived from the collision geometry.
    Derived,
}

/// A contact region: a point on a body's surface with its outward normal, in the body's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Pad {
    /// Name.
    pub name: String,
    /// The body.
    pub body: usize,
    /// Point in the body's frame (m).
    pub position: Vector3<f64>,
    /// Outward unit normal in the body's frame.
    pub normal: Vector3<f64>,
    /// Where it came from.
    pub source: PadSource,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SidecarFile {
    pads: Vec<SidecarPad>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SidecarPad {
    name: String,
    body: String,
    position: [f64; 3],
    normal: [f64; 3],
}

/// The pads of a model loaded from `path` (see the module's documentation for the rules).
pub fn find_pads(model: &HandModel, path: &Path) -> Result<Vec<Pad>, HandError> {
    let sidecar = path.with_extension("pads.json");
    if sidecar.is_file() {
        return read_sidecar(model, &sidecar);
    }
    let digits = digits(model);
    let digit_of = body_digits(model, &digits);
    let routing = tendon_sites(model);
    let mut pads: Vec<Pad> = model
        .sites
        .iter()
        .enumerate()
        .filter_map(|(s, site)| {
            let name = site.name.as_ref()?;
            let moving = !model.bodies[site.body].joints.is_empty();
            let side =
                name.ends_with("_side") && digit_of[site.body].is_some() && moving && !routing[s];
            (name.ends_with("_pad") || side).then(|| Pad {
                name: name.clone(),
                body: site.body,
                position: site.pos,
                normal: site.quat * Vector3::z(),
                source: PadSource::Site,
            })
        })
        .collect();
    let palm = digits
        .first()
        .and_then(|d| model.bodies[d.bodies[0]].parent)
        .filter(|&p| p != 0 && !model.bodies[p].joints.is_empty());
    let padded: Vec<usize> = pads.iter().map(|p| p.body).collect();
    let flexing = |b: usize| {
        move |c: &Vector3<f64>| {
            let (u, a) = flexion_axis(model, b)?;
            u.cross(&(c - a)).try_normalize(1e-9)
        }
    };
    let derived: Vec<Pad> = (0..model.bodies.len())
        .filter(|&b| digit_of[b].is_some() && !padded.contains(&b))
        .filter_map(|b| derive_pad(model, b, flexing(b)))
        .collect();
    pads.extend(derived);
    if let Some(palm) = palm.filter(|p| !padded.contains(p)) {
        // The palm faces where the digits' pads face at the reference pose.
        let reference = HandState::new(model);
        let to_palm = reference.body_quat[palm].inverse();
        let facing: Vector3<f64> = pads
            .iter()
            .filter(|p| digit_of[p.body].is_some())
            .map(|p| to_palm * (reference.body_quat[p.body] * p.normal))
            .sum();
        pads.extend(derive_pad(model, palm, |_| facing.try_normalize(1e-9)));
    }
    Ok(pads)
}

/// Which sites a spatial tendon routes through (path sites and wrapping side sites).
fn tendon_sites(model: &HandModel) -> Vec<bool> {
    let mut used = vec![false; model.sites.len()];
    for element in model.spatial_tendons.iter().flat_map(|t| &t.path) {
        match *element {
            PathElement::Site(s) | PathElement::Wrap { side: Some(s), .. } => used[s] = true,
            _ => {}
        }
    }
    used
}

/// The flexion axis and its anchor, in `body`'s frame at the reference pose: of the nearest
/// body at or above `body` with hinges, the hinge with the widest range (flexion moves further
/// than ab/adduction; an unlimited hinge counts as a full turn), its axis turned to the side
/// the range mostly lies on (`sign(lo + hi)`, `+` for a symmetric range), so that a positive
/// turn about it flexes.
fn flexion_axis(model: &HandModel, body: usize) -> Option<(Vector3<f64>, Vector3<f64>)> {
    // `to_body` maps the current body's frame into `body`'s.
    let mut to_body = Isometry3::identity();
    let mut b = body;
    loop {
        let extent =
            |j: &super::model::Joint| j.range.map_or(std::f64::consts::TAU, |[lo, hi]| hi - lo);
        let hinge = model.bodies[b]
            .joints
            .iter()
            .map(|&j| &model.joints[j])
            .filter(|j| j.kind == JointKind::Hinge)
            .max_by(|x, y| extent(x).total_cmp(&extent(y)));
        if let Some(h) = hinge {
            let sense = match h.range {
                Some([lo, hi]) if lo + hi < 0.0 => -1.0,
                _ => 1.0,
            };
            return Some((
                to_body.rotation * h.axis * sense,
                (to_body * Point3::from(h.pos)).coords,
            ));
        }
        let frame = &model.bodies[b];
        to_body *= Isometry3::from_parts(frame.pos.into(), frame.quat).inverse();
        b = frame.parent?;
    }
}

fn read_sidecar(model: &HandModel, path: &Path) -> Result<Vec<Pad>, HandError> {
    let file: SidecarFile = super::read_sidecar(path)?;
    let error = |k: usize, message: String| HandError::Sidecar {
        path: path.display().to_string(),
        message: format!("pads[{k}]: {message}"),
    };
    file.pads
        .into_iter()
        .enumerate()
        .map(|(k, p)| {
            let body = model
                .body(&p.body)
                .ok_or_else(|| error(k, format!("pad `{}`: unknown body `{}`", p.name, p.body)))?;
            let normal = Vector3::from(p.normal);
            let valid = normal.iter().all(|x| x.is_finite())
                && (normal.norm() - 1.0).abs() <= 1e-6
                && p.position.iter().all(|x| x.is_finite());
            if !valid {
                return Err(error(
                    k,
                    format!(
                        "pad `{}`: position must be finite and normal a unit vector",
                        p.name
                    ),
                ));
            }
            Ok(Pad {
                name: p.name,
                body,
                position: Vector3::from(p.position),
                normal,
                source: PadSource::Sidecar,
            })
        })
        .collect()
}

/// The (bounding) volume of a geom, to pick a body's largest.
fn volume(shape: &GeomShape) -> Option<f64> {
    use std::f64::consts::PI;
    Some(match shape {
        GeomShape::Mesh(mesh) => {
            let [lo, hi] = mesh.bounds();
            (hi - lo).product()
        }
        GeomShape::Sphere { radius } => 4.0 / 3.0 * PI * radius.powi(3),
        GeomShape::Capsule {
            radius,
            half_length,
        } => PI * radius * radius * (2.0 * half_length + 4.0 / 3.0 * radius),
        GeomShape::Cylinder {
            radius,
            half_length,
        } => PI * radius * radius * 2.0 * half_length,
        GeomShape::Box { half_extents } => 8.0 * half_extents.product(),
        _ => return None,
    })
}

/// The derived pad of body `b` (see the module's documentation): on its largest collision
/// geom, facing `direction(c)` (a unit vector in the body's frame, given the geom's centre
/// `c`).
fn derive_pad(
    model: &HandModel,
    b: usize,
    direction: impl FnOnce(&Vector3<f64>) -> Option<Vector3<f64>>,
) -> Option<Pad> {
    let geom = model
        .geoms
        .iter()
        .filter(|g| g.body == b && g.collision)
        .filter_map(|g| volume(&g.shape).map(|v| (g, v)))
        .max_by(|x, y| x.1.total_cmp(&y.1))
        .map(|(g, _)| g)?;
    let centroid = match &geom.shape {
        GeomShape::Mesh(mesh) => {
            let sum = mesh
                .vertices
                .iter()
                .fold(Vector3::zeros(), |s, v| s + v.coords);
            sum / mesh.vertices.len().max(1) as f64
        }
        _ => Vector3::zeros(),
    };
    let c = geom.pos + geom.quat * centroid;
    let d = direction(&c)?;
    let axis = geom.quat * Vector3::z();
    let (position, normal) = match &geom.shape {
        GeomShape::Sphere { radius } => (c + d * *radius, d),
        GeomShape::Capsule { radius, .. } | GeomShape::Cylinder { radius, .. } => {
            let n = (d - axis * axis.dot(&d)).try_normalize(1e-9)?;
            (c + n * *radius, n)
        }
        GeomShape::Box { half_extents } => {
            let local = geom.quat.inverse() * d;
            let k = local.iamax();
            let n = geom.quat * (Vector3::ith(k, 1.0) * local[k].signum());
            (c + n * half_extents[k], n)
        }
        GeomShape::Mesh(mesh) => {
            // The ray from the centroid along d, in the mesh's frame.
            let shape = ObjectShape::new((**mesh).clone(), false).ok()?;
            let start = nalgebra::Point3::from(centroid);
            let hit = shape.cast_ray(&start, &(geom.quat.inverse() * d), 1.0)?;
            (
                geom.pos + geom.quat * hit.point.coords,
                geom.quat * hit.normal,
            )
        }
        _ => return None,
    };
    Some(Pad {
        name: format!(
            "{}_pad",
            model.bodies[b]
                .name
                .clone()
                .unwrap_or_else(|| format!("body{b}"))
        ),
        body: b,
        position,
        normal,
        source: PadSource::Derived,
    })
}
