//! PLY, ASCII or binary (either byte order): the `vertex` element's `x`, `y`, `z` and the
//! `face` element's `vertex_indices` (or `vertex_index`) lists; polygons are fan-triangulated,
//! other elements and properties read past.

use super::Failure;
use crate::object::mesh::TriangleMesh;
use nalgebra::Point3;

/// Longest face list accepted (a polygon of more corners is no mesh face).
const MAX_FACE_CORNERS: f64 = 1e6;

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

/// What a property is used for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Role {
    /// A vertex coordinate (0, 1, 2 for x, y, z).
    Coordinate(usize),
    /// A face's vertex indices.
    Corners,
    /// Read past.
    Skip,
}

#[derive(Debug)]
enum Property {
    Scalar(Scalar, Role),
    List(Scalar, Scalar, Role),
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    properties: Vec<Property>,
}

/// Parses a PLY file.
pub fn ply(bytes: &[u8]) -> Result<TriangleMesh, Failure> {
    let Header {
        elements,
        binary,
        big,
        body,
    } = header(bytes)?;
    let mut reader = Reader {
        binary,
        big,
        body,
        pos: 0,
    };
    let mut mesh = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    let mut polygon: Vec<u32> = Vec::new();
    for e in elements.iter().filter(|e| !e.properties.is_empty()) {
        let vertex = e.name == "vertex";
        let face = e.name == "face";
        for i in 0..e.count {
            let at = || format!("{} {i}", e.name);
            let fail = |m: &str| (at(), m.to_string());
            let mut xyz = [0.0; 3];
            polygon.clear();
            for p in &e.properties {
                match *p {
                    Property::Scalar(t, role) => {
                        let v = reader.scalar(t).map_err(fail)?;
                        if let Role::Coordinate(k) = role {
                            xyz[k] = v;
                        }
                    }
                    Property::List(c, t, role) => {
                        let n = reader.scalar(c).map_err(fail)?;
                        if !(0.0..=MAX_FACE_CORNERS).contains(&n) {
                            return Err((at(), format!("a list of {n} entries")));
                        }
                        for _ in 0..n as usize {
                            let v = reader.scalar(t).map_err(fail)?;
                            if role == Role::Corners {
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
            if vertex {
                mesh.vertices.push(Point3::from(xyz));
            } else if face {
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
        }
    }
    Ok(mesh)
}

/// A parsed header: elements with their properties' roles, the encoding, and the body.
struct Header<'a> {
    elements: Vec<Element>,
    binary: bool,
    big: bool,
    body: &'a [u8],
}

/// The header of a PLY file.
fn header(bytes: &[u8]) -> Result<Header<'_>, Failure> {
    let header_end = bytes
        .windows(10)
        .position(|w| w == b"end_header")
        .ok_or(("header".to_string(), "no `end_header` line".to_string()))?;
    let text = std::str::from_utf8(&bytes[..header_end])
        .map_err(|_| ("header".to_string(), "not UTF-8 text".to_string()))?;
    let body_start = bytes[header_end..]
        .iter()
        .position(|&b| b == b'\n')
        .map_or(bytes.len(), |p| header_end + p + 1);
    let mut lines = text.lines().enumerate();
    if lines.next().map(|l| l.1.trim()) != Some("ply") {
        return Err(("line 1".into(), "a PLY file starts with `ply`".into()));
    }
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    for (n, line) in lines {
        let at = || format!("line {}", n + 1);
        let w: Vec<&str> = line.split_whitespace().collect();
        let role = |name: &str| match (elements.last().map(|e| e.name.as_str()), name) {
            (Some("vertex"), "x") => Role::Coordinate(0),
            (Some("vertex"), "y") => Role::Coordinate(1),
            (Some("vertex"), "z") => Role::Coordinate(2),
            (Some("face"), "vertex_indices" | "vertex_index") => Role::Corners,
            _ => Role::Skip,
        };
        let property = match w.as_slice() {
            ["format", f, _] => {
                format = Some(f.to_string());
                None
            }
            ["element", name, count] => {
                let count: usize = count
                    .parse()
                    .map_err(|_| (at(), "the element count is not a number".to_string()))?;
                // Every element takes at least one byte: larger counts cannot be in the file.
                if count > bytes.len() {
                    return Err((at(), format!("{count} elements cannot fit in the file")));
                }
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                });
                None
            }
            ["property", "list", count, item, name] => {
                let (Some(c), Some(i)) = (Scalar::parse(count), Scalar::parse(item)) else {
                    return Err((at(), "unknown list property type".to_string()));
                };
                Some(Property::List(c, i, role(name)))
            }
            ["property", ty, name] => {
                let t = Scalar::parse(ty).ok_or((at(), "unknown property type".to_string()))?;
                match role(name) {
                    Role::Corners => {
                        return Err((at(), "a face's vertex indices must be a list".into()))
                    }
                    r => Some(Property::Scalar(t, r)),
                }
            }
            ["comment", ..] | ["obj_info", ..] | [] => None,
            _ => {
                return Err((
                    at(),
                    "not a PLY header line (format, element, property, comment)".to_string(),
                ))
            }
        };
        if let Some(p) = property {
            elements
                .last_mut()
                .ok_or((at(), "property before any element".to_string()))?
                .properties
                .push(p);
        }
    }
    let (binary, big) = match format.as_deref() {
        Some("ascii") => (false, false),
        Some("binary_little_endian") => (true, false),
        Some("binary_big_endian") => (true, true),
        _ => {
            return Err((
                "header".into(),
                "needs `format ascii`, `binary_little_endian` or `binary_big_endian`".into(),
            ))
        }
    };
    check_roles(&elements)?;
    Ok(Header {
        elements,
        binary,
        big,
        body: bytes.get(body_start..).unwrap_or(&[]),
    })
}

/// The vertex element has x, y and z; a face element has its vertex index list.
fn check_roles(elements: &[Element]) -> Result<(), Failure> {
    let has = |e: &Element, role: Role| {
        e.properties.iter().any(|p| match p {
            Property::Scalar(_, r) => *r == role && role != Role::Corners,
            Property::List(_, _, r) => *r == role && role == Role::Corners,
        })
    };
    let vertex = elements
        .iter()
        .find(|e| e.name == "vertex")
        .ok_or(("header".to_string(), "no `element vertex`".to_string()))?;
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        if !has(vertex, Role::Coordinate(k)) {
            return Err((
                "header".into(),
                format!("the vertex element has no `{axis}` property"),
            ));
        }
    }
    if let Some(face) = elements.iter().find(|e| e.name == "face") {
        if face.count > 0 && !has(face, Role::Corners) {
            return Err((
                "header".into(),
                "the face element has no `vertex_indices` list".into(),
            ));
        }
    }
    Ok(())
}

/// Reads PLY scalars from a binary body or from ASCII words.
struct Reader<'a> {
    binary: bool,
    big: bool,
    body: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    /// The next scalar, or why there is none.
    fn scalar(&mut self, t: Scalar) -> Result<f64, &'static str> {
        const ENDS: &str = "the file ends early";
        if self.binary {
            let b = self.body.get(self.pos..self.pos + t.size()).ok_or(ENDS)?;
            self.pos += t.size();
            Ok(t.read(b, self.big))
        } else {
            let rest = &self.body[self.pos..];
            let start = rest
                .iter()
                .position(|b| !b.is_ascii_whitespace())
                .ok_or(ENDS)?;
            let len = rest[start..]
                .iter()
                .position(|b| b.is_ascii_whitespace())
                .unwrap_or(rest.len() - start);
            self.pos += start + len;
            std::str::from_utf8(&rest[start..start + len])
                .ok()
                .and_then(|w| w.parse().ok())
                .ok_or("a value is not a number")
        }
    }
}
