//! A URDF link's collision and visual geometry, sizes and origins checked.
//!
//! Mesh files are relative to the URDF (`file://` allowed) or `package://NAME/PATH` in a ROS
//! package ([`Packages`]). A visual mesh that cannot be used (missing, unreadable, a format
//! such as COLLADA `.dae` that the mesh loader does not read) only shows the hand, so it is
//! skipped with a warning naming it, as a viewer would; a collision mesh that cannot be used
//! is an error, since the hand's contacts depend on it.

use super::super::model::{Geom, GeomShape, HandModel};
use super::super::packages::{Packages, PACKAGE_SCHEME};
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
    packages: &Packages,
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
                let s = scale.as_ref().map_or([1.0; 3], |v| **v);
                check_all(&s, Quantity::Factor).map_err(|m| fail(format!("mesh scale: {m}")))?;
                match mesh(filename, s, path, packages) {
                    Ok(shape) => shape,
                    Err(reason) if !collision => {
                        model.warnings.push(format!(
                            "{}: <link name=\"{}\">: visual mesh `{filename}` skipped: {reason}",
                            at.place("link", &link.name),
                            link.name
                        ));
                        continue;
                    }
                    Err(reason) => {
                        return Err(fail(format!("collision mesh `{filename}`: {reason}")))
                    }
                }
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

/// The mesh a URDF names (`filename` as written, `scale` per axis), repaired.
fn mesh(
    filename: &str,
    scale: [f64; 3],
    urdf: &Path,
    packages: &Packages,
) -> Result<GeomShape, String> {
    let file = if filename.starts_with(PACKAGE_SCHEME) {
        packages.resolve(filename)?
    } else {
        urdf.parent()
            .unwrap_or(Path::new("."))
            .join(filename.trim_start_matches("file://"))
    };
    let loaded = crate::object::load_mesh_scaled(&file, scale).map_err(|e| e.to_string())?;
    Ok(GeomShape::Mesh(Arc::new(
        crate::object::repair(&loaded.mesh).0,
    )))
}
