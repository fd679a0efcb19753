//! Wavefront OBJ: `v x y z` vertices and `f` faces (`i`, `i/t`, `i//n`, `i/t/n`; negative
//! indices count back from the last vertex), polygons fan-triangulated, all groups merged;
//! every other statement (normals, texture coordinates, groups, materials) is read past.

use super::{coordinates, line, lines, words, Failure};
use crate::object::mesh::TriangleMesh;
use nalgebra::Point3;

/// Parses an OBJ file.
pub fn obj(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let mut mesh = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    let mut polygon: Vec<u32> = Vec::new();
    for (n, text) in lines(bytes).enumerate() {
        let keyword = text
            .split(|b| b.is_ascii_whitespace())
            .find(|w| !w.is_empty());
        match keyword {
            Some(b"v") => {
                let xyz = coordinates(words(text, n)?.skip(1))
                    .map_err(|m| (line(n), format!("vertex {m}")))?;
                mesh.vertices.push(Point3::from(xyz));
            }
            Some(b"f") => {
                polygon.clear();
                let defined = mesh.vertices.len() as i64;
                for (k, w) in words(text, n)?.skip(1).enumerate() {
                    let index = w.split('/').next().and_then(|i| i.parse::<i64>().ok());
                    let resolved = index.map(|i| if i < 0 { defined + i } else { i - 1 });
                    match resolved {
                        Some(i) if (0..defined).contains(&i) => polygon.push(i as u32),
                        Some(_) => {
                            return Err((
                                line(n),
                                format!(
                                    "face corner {} is not one of the {defined} vertices defined so far",
                                    k + 1
                                ),
                            ))
                        }
                        None => {
                            return Err((
                                line(n),
                                format!(
                                    "face corner {} is not a vertex index (a whole number, `i`, `i/t`, `i//n` or `i/t/n`)",
                                    k + 1
                                ),
                            ))
                        }
                    }
                }
                if polygon.len() < 3 {
                    return Err((
                        line(n),
                        format!(
                            "a face needs at least 3 vertices, this one has {}",
                            polygon.len()
                        ),
                    ));
                }
                for k in 1..polygon.len() - 1 {
                    mesh.triangles
                        .push([polygon[0], polygon[k], polygon[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok(mesh)
}

/// The 0-based line of the OBJ's vertex `index` (for messages about a vertex).
pub fn vertex_line(bytes: &[u8], index: usize) -> Option<usize> {
    lines(bytes)
        .enumerate()
        .filter(|(_, l)| l.split(|b| b.is_ascii_whitespace()).find(|w| !w.is_empty()) == Some(b"v"))
        .nth(index)
        .map(|(n, _)| n)
}
