//! STL: binary when the size matches the triangle count in the header, ASCII otherwise.

use super::{coordinates, line, lines, words, Failure};
use crate::object::mesh::TriangleMesh;
use nalgebra::Point3;

/// Parses an STL file (binary or ASCII).
pub fn stl(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    if bytes.len() >= 84 {
        let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if bytes.len() as u64 == 84 + 50 * count as u64 {
            return Ok(binary(&bytes[84..], count));
        }
    }
    if !bytes.trim_ascii_start().starts_with(b"solid") {
        return Err((
            "header".into(),
            "neither a binary STL (size does not match its triangle count) nor an ASCII STL (no `solid`)".into(),
        ));
    }
    ascii(bytes)
}

/// Binary STL: an 80-byte header, the count, then per triangle a normal, 3 vertices (`f32`)
/// and 2 attribute bytes.
fn binary(body: &[u8], count: usize) -> TriangleMesh {
    let float = |b: &[u8]| f64::from(f32::from_le_bytes([b[0], b[1], b[2], b[3]]));
    let mut vertices = Vec::with_capacity(3 * count);
    for record in body.chunks_exact(50) {
        for k in 0..3 {
            let o = 12 + 12 * k;
            vertices.push(Point3::new(
                float(&record[o..]),
                float(&record[o + 4..]),
                float(&record[o + 8..]),
            ));
        }
    }
    TriangleMesh {
        vertices,
        triangles: soup(count),
    }
}

/// Triangles `[3t, 3t + 1, 3t + 2]`: every triangle with its own three vertices.
fn soup(count: usize) -> Vec<[u32; 3]> {
    (0..count as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect()
}

/// ASCII STL: `facet … outer loop, vertex x y z ×3, endloop, endfacet`.
fn ascii(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let mut vertices = Vec::new();
    let mut in_facet = 0;
    for (n, text) in lines(bytes).enumerate() {
        let first = text
            .split(|b| b.is_ascii_whitespace())
            .find(|w| !w.is_empty());
        match first {
            Some(b"facet") => in_facet = 0,
            Some(b"vertex") => {
                let xyz = coordinates(words(text, n)?.skip(1))
                    .map_err(|m| (line(n), format!("vertex {m}")))?;
                vertices.push(Point3::from(xyz));
                in_facet += 1;
            }
            Some(b"endfacet") if in_facet != 3 => {
                return Err((
                    line(n),
                    format!("a facet has {in_facet} vertices; STL facets are triangles"),
                ))
            }
            _ => {}
        }
    }
    if vertices.len() % 3 != 0 {
        return Err(("end of file".into(), "the last facet is incomplete".into()));
    }
    Ok(TriangleMesh {
        triangles: soup(vertices.len() / 3),
        vertices,
    })
}
