//! Loading OBJ (with tobj), STL (binary and ASCII) and PLY (ASCII and binary) meshes.

use super::error::ObjectError;
use super::mesh::TriangleMesh;
use nalgebra::Point3;
use std::path::Path;

/// Largest accepted mesh file (a 2-million-triangle binary STL is 100 MB).
pub const MAX_MESH_FILE_BYTES: u64 = 512 * 1024 * 1024;

/// A mesh as read from a file, scaled to metres, before repair, with warnings for the user.
#[derive(Debug, Clone)]
pub struct LoadedMesh {
    /// The mesh.
    pub mesh: TriangleMesh,
    /// Things the user should know (e.g. units that look like millimetres).
    pub warnings: Vec<String>,
}

/// Loads the mesh at `path` (format from the extension: `.obj`, `.stl`, `.ply`, or MuJoCo's
/// binary `.msh`) and multiplies
/// every coordinate by `scale` (1 for a file in metres, 0.001 for millimetres).
///
/// Errors name the file and the line or element: unreadable or oversized files, malformed
/// content, NaN or infinite coordinates, indices out of range, no triangles.
pub fn load_mesh(path: &Path, scale: f64) -> Result<LoadedMesh, ObjectError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(ObjectError::BadScale(scale));
    }
    let io = |cause| ObjectError::Io {
        path: path.to_path_buf(),
        cause,
    };
    let size = std::fs::metadata(path).map_err(io)?.len();
    if size > MAX_MESH_FILE_BYTES {
        return Err(ObjectError::TooLarge {
            path: path.to_path_buf(),
            size,
            limit: MAX_MESH_FILE_BYTES,
        });
    }
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let bytes = std::fs::read(path).map_err(io)?;
    let malformed = |at: String, message: String| ObjectError::Malformed {
        path: path.to_path_buf(),
        at,
        message,
    };
    let mut mesh = match extension.as_deref() {
        Some("obj") => obj(&bytes),
        Some("stl") => stl(&bytes),
        Some("ply") => ply(&bytes),
        Some("msh") => msh(&bytes),
        _ => {
            return Err(ObjectError::UnknownFormat {
                path: path.to_path_buf(),
            })
        }
    }
    .map_err(|(at, message)| malformed(at, message))?;
    if let Some(i) = mesh
        .vertices
        .iter()
        .position(|v| v.iter().any(|x| !x.is_finite()))
    {
        return Err(malformed(
            format!("vertex {i}"),
            "has a NaN or infinite coordinate".into(),
        ));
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
    if mesh.triangles.is_empty() {
        return Err(ObjectError::Empty {
            path: path.to_path_buf(),
        });
    }
    for v in &mut mesh.vertices {
        *v *= scale;
    }
    let mut warnings = Vec::new();
    let [lo, hi] = mesh.bounds();
    let extent = (hi - lo).amax();
    if extent > 2.0 {
        warnings.push(format!(
            "{}: the mesh is {extent:.1} m across; if the file is in millimetres, pass --scale 0.001",
            path.display()
        ));
    }
    Ok(LoadedMesh { mesh, warnings })
}

type Failure = (String, String);

/// OBJ through tobj (polygons triangulated, all groups merged). tobj reports no line numbers,
/// so a failure is located by a scan of the `v` and `f` lines.
fn obj(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ..Default::default()
    };
    let loaded = tobj::load_obj_buf(&mut std::io::Cursor::new(bytes), &options, |_| {
        Err(tobj::LoadError::GenericFailure)
    });
    let models = match loaded {
        Ok((models, _materials)) => models,
        Err(e) => return Err(locate_obj_failure(bytes).unwrap_or(("file".into(), e.to_string()))),
    };
    let mut mesh = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for m in models {
        let base = mesh.vertices.len() as u32;
        mesh.vertices.extend(
            m.mesh
                .positions
                .chunks_exact(3)
                .map(|p| Point3::new(p[0], p[1], p[2])),
        );
        mesh.triangles.extend(
            m.mesh
                .indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    if mesh
        .vertices
        .iter()
        .any(|v| v.iter().any(|x| !x.is_finite()))
    {
        if let Some(f) = locate_obj_failure(bytes) {
            return Err(f);
        }
    }
    Ok(mesh)
}

/// The first `v` line with a non-finite or missing coordinate, or `f` line with an index out
/// of range, as `("line N", message)`.
fn locate_obj_failure(bytes: &[u8]) -> Option<Failure> {
    let text = String::from_utf8_lossy(bytes);
    let mut vertices: i64 = 0;
    for (n, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        let at = || format!("line {}", n + 1);
        match words.next() {
            Some("v") => {
                let coords: Vec<Option<f64>> = words.take(3).map(|w| w.parse().ok()).collect();
                if coords.len() < 3 || coords.iter().any(|c| c.is_none_or(|x| !x.is_finite())) {
                    return Some((
                        at(),
                        format!("vertex `{}` needs 3 finite numbers", line.trim()),
                    ));
                }
                vertices += 1;
            }
            Some("f") => {
                for w in words {
                    let index = w.split('/').next().and_then(|i| i.parse::<i64>().ok());
                    let resolved = index.map(|i| if i < 0 { vertices + i + 1 } else { i });
                    if resolved.is_none_or(|i| i < 1 || i > vertices) {
                        return Some((
                            at(),
                            format!("face index `{w}` is not one of the {vertices} vertices defined so far"),
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    None
}

/// MuJoCo's binary MSH: four little-endian `i32` counts (vertices, normals, texture
/// coordinates, faces), then the vertices, normals and texture coordinates as `f32` and the faces
/// as `i32` triples; the file's size must match.
fn msh(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let int = |k: usize| {
        bytes
            .get(4 * k..4 * k + 4)
            .map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    };
    let counts: Vec<i64> = (0..4)
        .map(|k| int(k).map(i64::from).unwrap_or(-1))
        .collect();
    if counts.iter().any(|&c| c < 0) {
        return Err((
            "header".into(),
            "an MSH file starts with four non-negative counts".into(),
        ));
    }
    let (nv, nn, nt, nf) = (
        counts[0] as usize,
        counts[1] as usize,
        counts[2] as usize,
        counts[3] as usize,
    );
    let expected = 16 + 4 * (3 * nv + 3 * nn + 2 * nt + 3 * nf);
    if bytes.len() != expected {
        return Err((
            "header".into(),
            format!(
                "the counts need {expected} bytes, the file has {}",
                bytes.len()
            ),
        ));
    }
    let float = |k: usize| {
        f64::from(f32::from_le_bytes([
            bytes[k],
            bytes[k + 1],
            bytes[k + 2],
            bytes[k + 3],
        ]))
    };
    let vertices = (0..nv)
        .map(|i| {
            let o = 16 + 12 * i;
            Point3::new(float(o), float(o + 4), float(o + 8))
        })
        .collect();
    let faces = 16 + 4 * (3 * nv + 3 * nn + 2 * nt);
    let mut triangles = Vec::with_capacity(nf);
    for t in 0..nf {
        let mut tri = [0u32; 3];
        for (k, corner) in tri.iter_mut().enumerate() {
            let o = faces + 12 * t + 4 * k;
            let i = i32::from_le_bytes([bytes[o], bytes[o + 1], bytes[o + 2], bytes[o + 3]]);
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

/// STL: binary when the size matches the triangle count in the header, ASCII otherwise.
fn stl(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    if bytes.len() >= 84 {
        let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if bytes.len() == 84 + 50 * count {
            return Ok(stl_binary(&bytes[84..], count));
        }
    }
    if !bytes.trim_ascii_start().starts_with(b"solid") {
        return Err((
            "header".into(),
            "neither a binary STL (size does not match its triangle count) nor an ASCII STL (no `solid`)".into(),
        ));
    }
    stl_ascii(&String::from_utf8_lossy(bytes))
}

fn stl_binary(body: &[u8], count: usize) -> TriangleMesh {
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
    let triangles = (0..count as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    TriangleMesh {
        vertices,
        triangles,
    }
}

fn stl_ascii(text: &str) -> Result<TriangleMesh, Failure> {
    let mut vertices = Vec::new();
    let mut in_facet = 0;
    for (n, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("facet") => in_facet = 0,
            Some("vertex") => {
                let c: Vec<Option<f64>> = words.take(3).map(|w| w.parse().ok()).collect();
                match c[..] {
                    [Some(x), Some(y), Some(z)] if [x, y, z].iter().all(|v| v.is_finite()) => {
                        vertices.push(Point3::new(x, y, z));
                        in_facet += 1;
                    }
                    _ => {
                        return Err((
                            format!("line {}", n + 1),
                            format!("`{}` needs 3 finite numbers", line.trim()),
                        ))
                    }
                }
            }
            Some("endfacet") if in_facet != 3 => {
                return Err((
                    format!("line {}", n + 1),
                    format!("a facet has {in_facet} vertices; STL facets are triangles"),
                ))
            }
            _ => {}
        }
    }
    if vertices.len() % 3 != 0 {
        return Err(("end of file".into(), "the last facet is incomplete".into()));
    }
    let triangles = (0..(vertices.len() / 3) as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    Ok(TriangleMesh {
        vertices,
        triangles,
    })
}

/// A PLY scalar type.
#[derive(Debug, Clone, Copy)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn read(self, b: &[u8], big: bool) -> f64 {
        macro_rules! num {
            ($t:ty, $n:expr) => {{
                let mut a = [0u8; $n];
                a.copy_from_slice(&b[..$n]);
                f64::from(if big {
                    <$t>::from_be_bytes(a)
                } else {
                    <$t>::from_le_bytes(a)
                })
            }};
        }
        match self {
            Scalar::I8 => f64::from(b[0] as i8),
            Scalar::U8 => f64::from(b[0]),
            Scalar::I16 => num!(i16, 2),
            Scalar::U16 => num!(u16, 2),
            Scalar::I32 => num!(i32, 4),
            Scalar::U32 => num!(u32, 4),
            Scalar::F32 => num!(f32, 4),
            Scalar::F64 => num!(f64, 8),
        }
    }
}

#[derive(Debug)]
enum Property {
    Scalar(String, Scalar),
    List(String, Scalar, Scalar),
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

/// PLY, ASCII or binary (either byte order): the `vertex` element's `x`, `y`, `z` and the `face`
/// element's `vertex_indices` (or `vertex_index`) lists; polygons are fan-triangulated and other
/// elements and properties skipped.
fn ply(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let header_end = bytes
        .windows(10)
        .position(|w| w == b"end_header")
        .ok_or(("header".to_string(), "no `end_header` line".to_string()))?;
    let header = String::from_utf8_lossy(&bytes[..header_end]);
    let mut body_start = header_end + 10;
    while body_start < bytes.len() && bytes[body_start] != b'\n' {
        body_start += 1;
    }
    body_start += 1;
    let mut lines = header.lines().enumerate();
    if lines.next().map(|l| l.1.trim()) != Some("ply") {
        return Err(("line 1".into(), "a PLY file starts with `ply`".into()));
    }
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    for (n, line) in lines {
        let at = || format!("line {}", n + 1);
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.as_slice() {
            ["format", f, _] => format = Some(f.to_string()),
            ["element", name, count] => {
                let count: usize = count
                    .parse()
                    .map_err(|_| (at(), format!("bad element count `{count}`")))?;
                // Every element takes at least one byte: larger counts cannot be in the file.
                if count > bytes.len() {
                    return Err((
                        at(),
                        format!("{count} {name} elements cannot fit in the file"),
                    ));
                }
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                });
            }
            ["property", "list", count, item, name] => {
                let (Some(c), Some(i)) = (Scalar::parse(count), Scalar::parse(item)) else {
                    return Err((at(), format!("unknown property type in `{}`", line.trim())));
                };
                let e = elements
                    .last_mut()
                    .ok_or((at(), "property before any element".to_string()))?;
                e.properties.push(Property::List(name.to_string(), c, i));
            }
            ["property", ty, name] => {
                let t = Scalar::parse(ty).ok_or((at(), format!("unknown property type `{ty}`")))?;
                let e = elements
                    .last_mut()
                    .ok_or((at(), "property before any element".to_string()))?;
                e.properties.push(Property::Scalar(name.to_string(), t));
            }
            ["comment", ..] | ["obj_info", ..] | [] => {}
            _ => return Err((at(), format!("unexpected header line `{}`", line.trim()))),
        }
    }
    let (binary, big) = match format.as_deref() {
        Some("ascii") => (false, false),
        Some("binary_little_endian") => (true, false),
        Some("binary_big_endian") => (true, true),
        other => return Err(("header".into(), format!("unsupported format {other:?}"))),
    };
    let body = bytes.get(body_start..).unwrap_or(&[]);
    let mut reader = PlyReader {
        binary,
        big,
        body,
        pos: 0,
        words: String::from_utf8_lossy(if binary { &[] } else { body }).into_owned(),
        word_pos: 0,
    };
    let mut mesh = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for e in &elements {
        for i in 0..e.count {
            let at = || format!("{} {i}", e.name);
            let mut xyz = [f64::NAN; 3];
            let mut polygon: Vec<u32> = Vec::new();
            for p in &e.properties {
                match p {
                    Property::Scalar(name, t) => {
                        let v = reader
                            .scalar(*t)
                            .ok_or((at(), "the file ends early".to_string()))?;
                        if let Some(k) = ["x", "y", "z"].iter().position(|c| c == name) {
                            xyz[k] = v;
                        }
                    }
                    Property::List(name, c, t) => {
                        let n = reader
                            .scalar(*c)
                            .ok_or((at(), "the file ends early".to_string()))?;
                        if !(0.0..=1e6).contains(&n) {
                            return Err((at(), format!("a list of {n} entries")));
                        }
                        for _ in 0..n as usize {
                            let v = reader
                                .scalar(*t)
                                .ok_or((at(), "the file ends early".to_string()))?;
                            if name == "vertex_indices" || name == "vertex_index" {
                                if !(v >= 0.0 && v <= f64::from(u32::MAX)) {
                                    return Err((
                                        at(),
                                        format!("vertex index {v} is out of range"),
                                    ));
                                }
                                polygon.push(v as u32);
                            }
                        }
                    }
                }
            }
            match e.name.as_str() {
                "vertex" => mesh.vertices.push(Point3::from(xyz)),
                "face" => {
                    if polygon.len() < 3 {
                        return Err((
                            at(),
                            format!("has {} vertices; a face needs at least 3", polygon.len()),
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
    }
    Ok(mesh)
}

/// Reads PLY scalars from a binary body or from ASCII words.
struct PlyReader<'a> {
    binary: bool,
    big: bool,
    body: &'a [u8],
    pos: usize,
    words: String,
    word_pos: usize,
}

impl PlyReader<'_> {
    fn scalar(&mut self, t: Scalar) -> Option<f64> {
        if self.binary {
            let b = self.body.get(self.pos..self.pos + t.size())?;
            self.pos += t.size();
            Some(t.read(b, self.big))
        } else {
            let rest = &self.words[self.word_pos..];
            let start = rest.find(|c: char| !c.is_whitespace())?;
            let len = rest[start..]
                .find(char::is_whitespace)
                .unwrap_or(rest.len() - start);
            self.word_pos += start + len;
            rest[start..start + len].parse().ok()
        }
    }
}
