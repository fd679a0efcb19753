//! Loading OBJ, STL (binary and ASCII), PLY (ASCII and binary) and MuJoCo MSH meshes, with the
//! checks every mesh passes whatever its format.

use super::error::ObjectError;
use super::mesh::TriangleMesh;
use super::parse;
use crate::numbers::Quantity;
use std::path::Path;

/// Largest accepted mesh file (a 2-million-triangle binary STL is 100 MB).
pub const MAX_MESH_FILE_BYTES: u64 = 512 * 1024 * 1024;

/// Largest accepted coordinate magnitude after scaling (m): [`crate::numbers::MAX_LENGTH`].
/// Beyond it, the products a mesh's volume and inertia are made of (up to the fifth power of a
/// coordinate) lose every digit or overflow, and no graspable object is a thousand kilometres
/// across.
pub const MAX_COORDINATE: f64 = crate::numbers::MAX_LENGTH;

/// Smallest accepted mesh (m, the bounding box's diagonal after scaling): a micrometre. A
/// smaller mesh is no graspable object (is the scale right?), and its own precision reaches
/// the subnormal numbers parry cannot bin.
pub const MIN_EXTENT: f64 = 1e-6;

/// A mesh as read from a file, scaled to metres, before repair, with warnings for the user.
#[derive(Debug, Clone)]
pub struct LoadedMesh {
    /// The mesh.
    pub mesh: TriangleMesh,
    /// Things the user should know (e.g. units that look like millimetres).
    pub warnings: Vec<String>,
}

/// The advice ending the warning for a mesh over 2 m across (`object`'s flag; other commands
/// replace it with their own setting).
pub const MILLIMETRE_ADVICE: &str = "pass --scale 0.001";

/// Loads the mesh at `path` (format from the extension: `.obj`, `.stl`, `.ply`, or MuJoCo's
/// binary `.msh`) and multiplies every coordinate by `scale` (1 for a file in metres, 0.001 for
/// millimetres). See [`load_mesh_scaled`].
pub fn load_mesh(path: &Path, scale: f64) -> Result<LoadedMesh, ObjectError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(ObjectError::BadScale(scale));
    }
    load_mesh_scaled(path, [scale; 3])
}

/// Loads the mesh at `path` and multiplies its x, y and z coordinates by `scale` (non-zero,
/// finite; a negative entry mirrors the mesh, which [`super::repair`] then turns outward).
///
/// Errors name the file and the line or element: an unreadable file or one larger than
/// [`MAX_MESH_FILE_BYTES`], malformed content, NaN or infinite coordinates, coordinates beyond
/// ±[`MAX_COORDINATE`] m after scaling, a mesh less than [`MIN_EXTENT`] across, indices out of
/// range, and a mesh with no triangle left
/// once degenerate ones are dropped (all vertices equal, zero-area faces).
pub fn load_mesh_scaled(path: &Path, scale: [f64; 3]) -> Result<LoadedMesh, ObjectError> {
    if let Some(&s) = scale.iter().find(|s| !(s.is_finite() && **s != 0.0)) {
        return Err(ObjectError::BadScale(s));
    }
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let parser = match extension.as_deref() {
        Some("obj") => parse::obj,
        Some("stl") => parse::stl,
        Some("ply") => parse::ply,
        Some("msh") => parse::msh,
        _ => {
            return Err(ObjectError::UnknownFormat {
                path: path.to_path_buf(),
            })
        }
    };
    let bytes = crate::format::read_bytes(path, MAX_MESH_FILE_BYTES, "a mesh")?;
    let malformed = |at: String, message: String| ObjectError::Malformed {
        path: path.to_path_buf(),
        at,
        message,
    };
    let mut mesh = parser(&bytes).map_err(|(at, message)| malformed(at, message))?;
    // Where vertex i is, for messages: its line in an OBJ file.
    let vertex_at = |i: usize| match extension.as_deref() {
        Some("obj") => parse::obj_vertex_line(&bytes, i).map_or(format!("vertex {i}"), |n| {
            format!("line {} (vertex {i})", n + 1)
        }),
        _ => format!("vertex {i}"),
    };
    for (i, v) in mesh.vertices.iter_mut().enumerate() {
        for k in 0..3 {
            v[k] *= scale[k];
        }
        if let Err(reason) = crate::numbers::check_all(v.coords.as_slice(), Quantity::Length) {
            return Err(malformed(
                vertex_at(i),
                format!("a coordinate: {reason} (after scaling: is the scale right?)"),
            ));
        }
    }
    let n = mesh.vertices.len() as u64;
    if let Some(t) = mesh
        .triangles
        .iter()
        .position(|t| t.iter().any(|&i| u64::from(i) >= n))
    {
        return Err(malformed(
            format!("triangle {t}"),
            format!("refers to a vertex beyond the {n} vertices of the file"),
        ));
    }
    if !super::repair::keeps_a_triangle(&mesh) {
        return Err(ObjectError::Empty {
            path: path.to_path_buf(),
        });
    }
    let diagonal = mesh.diagonal();
    if diagonal < MIN_EXTENT {
        return Err(malformed(
            "bounds".into(),
            format!(
                "the mesh is {diagonal:.3e} m across, less than {MIN_EXTENT:.0e} m: is the scale right?"
            ),
        ));
    }
    let mut warnings = Vec::new();
    let [lo, hi] = mesh.bounds();
    let extent = (hi - lo).amax();
    if extent > 2.0 {
        warnings.push(format!(
            "{}: the mesh is {extent:.1} m across; if the file is in millimetres, {MILLIMETRE_ADVICE}",
            path.display()
        ));
    }
    Ok(LoadedMesh { mesh, warnings })
}
