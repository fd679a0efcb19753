//! MuJoCo's binary MSH: four little-endian `i32` counts (vertices, normals, texture
//! coordinates, faces), then the vertices, normals and texture coordinates as `f32` and the
//! faces as `i32` triples; the file's size must match the counts.

use super::Failure;
use crate::object::mesh::TriangleMesh;
use nalgebra::Point3;

/// Parses an MSH file.
pub fn msh(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let word = |k: usize| -> [u8; 4] {
        let b = &bytes[4 * k..4 * k + 4];
        [b[0], b[1], b[2], b[3]]
    };
    if bytes.len() < 16 {
        return Err((
            "header".into(),
            "an MSH file starts with four counts".into(),
        ));
    }
    let counts: Vec<i32> = (0..4).map(|k| i32::from_le_bytes(word(k))).collect();
    if counts.iter().any(|&c| c < 0) {
        return Err((
            "header".into(),
            "an MSH file starts with four non-negative counts".into(),
        ));
    }
    let [nv, nn, nt, nf] = [0, 1, 2, 3].map(|k| counts[k] as u64);
    let expected = 16 + 4 * (3 * nv + 3 * nn + 2 * nt + 3 * nf);
    if bytes.len() as u64 != expected {
        return Err((
            "header".into(),
            format!(
                "the counts need {expected} bytes, the file has {}",
                bytes.len()
            ),
        ));
    }
    let float = |k: usize| f64::from(f32::from_le_bytes(word(k)));
    let vertices = (0..nv as usize)
        .map(|i| {
            let w = 4 + 3 * i;
            Point3::new(float(w), float(w + 1), float(w + 2))
        })
        .collect();
    let faces = 4 + (3 * nv + 3 * nn + 2 * nt) as usize;
    let mut triangles = Vec::with_capacity(nf as usize);
    for t in 0..nf as usize {
        let mut tri = [0u32; 3];
        for (k, corner) in tri.iter_mut().enumerate() {
            let i = i32::from_le_bytes(word(faces + 3 * t + k));
            *corner = u32::try_from(i).map_err(|_| {
                (
                    format!("triangle {t}"),
                    format!("negative vertex index {i}"),
                )
            })?;
        }
        triangles.push(tri);
    }
    Ok(TriangleMesh {
        vertices,
        triangles,
    })
}
