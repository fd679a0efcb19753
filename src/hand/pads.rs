//! Pads: named contact regions on link surfaces, each a point with an outward normal on a body.
//!
//! Found, in this order of preference:
//! 1. MJCF sites whose names end in `_pad` or `_side` (the site's z axis is the outward normal);
//! 2. a sidecar file next to the model, `NAME.pads.json` for `NAME.xml`:
//!    `{"pads": [{"name": "ff_distal_pad", "body": "rh_ffdistal", "position": [x, y, z],
//!    "normal": [x, y, z]}]}`, position and normal in the body's frame;
//! 3. derived from the collision geometry: every body with a hinge of its own and a collision
//!    geom (capsule, cylinder, sphere, box or mesh) gets one pad, `BODY_pad`, on its largest
//!    such geom (by bounding volume), on the side its point moves to when the body's last hinge
//!    turns positively (for a flexion joint, the palmar side): with the hinge axis `u` through
//!    `a` and the geom's centre `c` (a mesh's vertex centroid), the direction
//!    `d = u × (c − a)`; the pad is the geom's surface point along `d` from `c` (taken
//!    perpendicular to a capsule's or cylinder's axis; the centre of the box face facing `d`;
//!    where a ray from a mesh's centroid leaves it), its normal that surface's outward normal.

use super::model::{GeomShape, HandModel, JointKind};
use super::HandError;
use crate::object::ObjectShape;
use nalgebra::Vector3;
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

/// The pads of a model loaded from `path` (see the module's documentation for the order).
pub fn find_pads(model: &HandModel, path: &Path) -> Result<Vec<Pad>, HandError> {
    let from_sites: Vec<Pad> = model
        .sites
        .iter()
        .filter_map(|s| {
            let name = s.name.as_ref()?;
            (name.ends_with("_pad") || name.ends_with("_side")).then(|| Pad {
                name: name.clone(),
                body: s.body,
                position: s.pos,
                normal: s.quat * Vector3::z(),
                source: PadSource::Site,
            })
        })
        .collect();
    if !from_sites.is_empty() {
        return Ok(from_sites);
    }
    let sidecar = path.with_extension("pads.json");
    if sidecar.is_file() {
        return read_sidecar(model, &sidecar);
    }
    Ok(derive_pads(model))
}

fn read_sidecar(model: &HandModel, path: &Path) -> Result<Vec<Pad>, HandError> {
    let name = path.display().to_string();
    let text =
        crate::format::read_text(path, crate::format::MAX_PROBLEM_FILE_BYTES, "a pads file")?;
    let file: SidecarFile = serde_json::from_str(&text).map_err(|e| HandError::Xml {
        path: name.clone(),
        message: format!("not a pads file: {e}"),
    })?;
    file.pads
        .into_iter()
        .map(|p| {
            let body = model.body(&p.body).ok_or_else(|| HandError::Xml {
                path: name.clone(),
                message: format!("pad `{}`: unknown body `{}`", p.name, p.body),
            })?;
            let normal = Vector3::from(p.normal);
            let valid = normal.iter().all(|x| x.is_finite())
                && (normal.norm() - 1.0).abs() <= 1e-6
                && p.position.iter().all(|x| x.is_finite());
            if !valid {
                return Err(HandError::Xml {
                    path: name.clone(),
                    message: format!(
                        "pad `{}`: position must be finite and normal a unit vector",
                        p.name
                    ),
                });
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

fn derive_pads(model: &HandModel) -> Vec<Pad> {
    let mut pads = Vec::new();
    for (b, body) in model.bodies.iter().enumerate() {
        let Some(hinge) = body
            .joints
            .iter()
            .rev()
            .map(|&j| &model.joints[j])
            .find(|j| j.kind == JointKind::Hinge)
        else {
            continue;
        };
        let Some(geom) = model
            .geoms
            .iter()
            .filter(|g| g.body == b && g.collision)
            .filter_map(|g| volume(&g.shape).map(|v| (g, v)))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .map(|(g, _)| g)
        else {
            continue;
        };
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
        let Some(d) = hinge.axis.cross(&(c - hinge.pos)).try_normalize(1e-9) else {
            continue;
        };
        let axis = geom.quat * Vector3::z();
        let (position, normal) = match &geom.shape {
            GeomShape::Sphere { radius } => (c + d * *radius, d),
            GeomShape::Capsule { radius, .. } | GeomShape::Cylinder { radius, .. } => {
                let Some(n) = (d - axis * axis.dot(&d)).try_normalize(1e-9) else {
                    continue;
                };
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
                let Ok(shape) = ObjectShape::new((**mesh).clone(), false) else {
                    continue;
                };
                let start = nalgebra::Point3::from(centroid);
                let Some(hit) = shape.cast_ray(&start, &(geom.quat.inverse() * d), 1.0) else {
                    continue;
                };
                (
                    geom.pos + geom.quat * hit.point.coords,
                    geom.quat * hit.normal,
                )
            }
            _ => continue,
        };
        pads.push(Pad {
            name: format!(
                "{}_pad",
                body.name.clone().unwrap_or_else(|| format!("body{b}"))
            ),
            body: b,
            position,
            normal,
            source: PadSource::Derived,
        });
    }
    pads
}
