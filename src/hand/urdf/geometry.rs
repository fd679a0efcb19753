//! A URDF link's collision and visual geometry, sizes and origins checked.

use super::super::model::{Geom, GeomShape, HandModel};
use super::super::HandError;
use super::{pose, Locator};
use crate::numbers::{check_all, check_positive, Quantity};
use nalgebra::Vector3;
use std::path::Path;
use std::sync::Arc;

/// Adds `link`'s collision geoms (then its visual ones) to body `body`.
pub(super) fn add_geoms(
    model: &mut HandModel,
    link: &urdf_rs::Link,
    body: usize,
    path: &Path,
    at: &Locator,
) -> Result<(), HandError> {
    let fail = |message: String| at.error("link", &link.name, message);
    let shapes = link
        .collision
        .iter()
        .map(|c| (&c.name, &c.origin, &c.geometry, true))
        .chain(
            link.visual
                .iter()
                .map(|v| (&v.name, &v.origin, &v.geometry, false)),
        );
    for (name, origin, geometry, collision) in shapes {
        let what = if collision { "collision" } else { "visual" };
        let size = |field: &str, x: f64| {
            check_positive(x, Quantity::Length)
                .map_err(|m| fail(format!("{what} geometry {field}: {m}")))
        };
        let shape = match geometry {
            urdf_rs::Geometry::Box { size: s } => {
                let [x, y, z] = **s;
                GeomShape::Box {
                    half_extents: Vector3::new(
                        size("box size", x)?,
                        size("box size", y)?,
                        size("box size", z)?,
                    ) / 2.0,
                }
            }
            urdf_rs::Geometry::Cylinder { radius, length } => GeomShape::Cylinder {
                radius: size("cylinder radius", *radius)?,
                half_length: size("cylinder length", *length)? / 2.0,
            },
            urdf_rs::Geometry::Capsule { radius, length } => GeomShape::Capsule {
                radius: size("capsule radius", *radius)?,
                half_length: size("capsule length", *length)? / 2.0,
            },
            urdf_rs::Geometry::Sphere { radius } => GeomShape::Sphere {
                radius: size("sphere radius", *radius)?,
            },
            urdf_rs::Geometry::Mesh { filename, scale } => {
                if filename.starts_with("package://") {
                    return Err(fail(format!("mesh `{filename}`: package:// paths cannot be resolved here; give a path relative to the URDF")));
                }
                let file = path
                    .parent()
                    .unwrap_or(Path::new("."))
                    .join(filename.trim_start_matches("file://"));
                let s = scale.as_ref().map_or([1.0; 3], |v| **v);
                check_all(&s, Quantity::Factor).map_err(|m| fail(format!("mesh scale: {m}")))?;
                let loaded =
                    crate::object::load_mesh_scaled(&file, s).map_err(|e| fail(e.to_string()))?;
                GeomShape::Mesh(Arc::new(crate::object::repair(&loaded.mesh).0))
            }
        };
        let (pos, quat) = pose(origin).map_err(|m| fail(format!("{what} {m}")))?;
        model.geoms.push(Geom {
            name: name.clone(),
            body,
            shape,
            pos,
            quat,
            collision,
            contype: u32::from(collision),
            conaffinity: u32::from(collision),
        });
    }
    Ok(())
}
