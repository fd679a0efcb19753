//! The bundled objects, built from rings of points (lofts), so that every one is watertight by
//! construction; `examples/generate_objects.rs` writes them to `objects/`.
//!
//! Frames: y up (the paper's bottle frame: "the y-axis points upward along the body of the
//! object"), the base on y = 0 for standing objects; metres.

use super::mesh::TriangleMesh;
use super::repair::repair;
use nalgebra::Point3;
use std::f64::consts::{PI, TAU};

/// A bundled object: its mesh and metadata.
#[derive(Debug, Clone)]
pub struct BundledObject {
    /// File stem in `objects/`.
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
    /// Mass (kg).
    pub mass: f64,
    /// The mesh, welded and outward-oriented.
    pub mesh: TriangleMesh,
}

/// Rings of points joined by quads (two triangles each), closed by a fan to each pole.
/// `holes` lists quads `(ring, segment)` to leave out (where a handle is stitched on).
struct Loft {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[u32; 3]>,
    /// `ring_start[i]`: index of ring i's first vertex.
    ring_start: Vec<u32>,
    segments: u32,
}

impl Loft {
    fn new(
        rings: &[Vec<Point3<f64>>],
        bottom: Option<Point3<f64>>,
        top: Option<Point3<f64>>,
        holes: &[(usize, usize)],
    ) -> Self {
        let segments = rings[0].len() as u32;
        let mut vertices = Vec::new();
        let mut ring_start = Vec::new();
        for ring in rings {
            ring_start.push(vertices.len() as u32);
            vertices.extend_from_slice(ring);
        }
        let mut triangles = Vec::new();
        let at = |i: usize, j: u32| ring_start[i] + j % segments;
        for i in 0..rings.len() - 1 {
            for j in 0..segments {
                if holes.contains(&(i, j as usize)) {
                    continue;
                }
                let (a, b, c, d) = (at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
        if let Some(p) = bottom {
            let pole = vertices.len() as u32;
            vertices.push(p);
            for j in 0..segments {
                triangles.push([pole, at(0, j + 1), at(0, j)]);
            }
        }
        if let Some(p) = top {
            let pole = vertices.len() as u32;
            vertices.push(p);
            let last = rings.len() - 1;
            for j in 0..segments {
                triangles.push([pole, at(last, j), at(last, j + 1)]);
            }
        }
        Loft {
            vertices,
            triangles,
            ring_start,
            segments,
        }
    }

    /// Joins two rings of vertex indices of equal length, corner k to corner k, by quads.
    fn join(&mut self, from: &[u32], to: &[u32]) {
        let n = from.len();
        for k in 0..n {
            let (p0, p1, q0, q1) = (from[k], from[(k + 1) % n], to[k], to[(k + 1) % n]);
            self.triangles.push([p0, q0, q1]);
            self.triangles.push([p0, q1, p1]);
        }
    }

    fn vertex(&self, ring: usize, segment: usize) -> u32 {
        self.ring_start[ring] + (segment as u32) % self.segments
    }

    fn mesh(self) -> TriangleMesh {
        repair(&TriangleMesh {
            vertices: self.vertices,
            triangles: self.triangles,
        })
        .0
    }
}

/// A ring of `n` points of radius `r` about the y axis at height `y`.
fn circle(r: f64, y: f64, n: usize) -> Vec<Point3<f64>> {
    (0..n)
        .map(|j| {
            let a = TAU * j as f64 / n as f64;
            Point3::new(r * a.cos(), y, -r * a.sin())
        })
        .collect()
}

/// A solid of revolution about y from a profile `(r, y)` bottom to top, closed by poles on the
/// axis at the first and last heights.
fn revolve(profile: &[(f64, f64)], n: usize) -> TriangleMesh {
    let rings: Vec<_> = profile.iter().map(|&(r, y)| circle(r, y, n)).collect();
    let bottom = Point3::new(0.0, profile[0].1, 0.0);
    let top = Point3::new(0.0, profile[profile.len() - 1].1, 0.0);
    Loft::new(&rings, Some(bottom), Some(top), &[]).mesh()
}

/// The paper's bottle: 65 mm diameter, 160 mm body, a rounded shoulder to a 25 mm neck, 230 mm
/// tall, 48 segments around.
pub fn bottle() -> TriangleMesh {
    bottle_with_segments(48)
}

/// The bottle of [`bottle`] with `n` segments around: its facets' normals are up to `180°/n`
/// from the smooth surface's (a vertex on +x, so a point there lies on an edge).
pub fn bottle_with_segments(n: usize) -> TriangleMesh {
    let mut profile = vec![(0.0315, 0.0), (0.0325, 0.001), (0.0325, 0.16)];
    for k in 1..=8 {
        let a = PI / 2.0 * k as f64 / 8.0;
        profile.push((0.0125 + 0.02 * a.cos(), 0.16 + 0.04 * a.sin()));
    }
    profile.extend([(0.0125, 0.225), (0.0115, 0.23)]);
    revolve(&profile, n)
}

/// A ring of `n` points of radius `r` about `centre` in the plane normal to the unit `axis`
/// (which lies in the x–y plane), phased like [`circle`] (`axis = y` gives the same ring).
fn ring_about(
    centre: Point3<f64>,
    axis: nalgebra::Vector3<f64>,
    r: f64,
    n: usize,
) -> Vec<Point3<f64>> {
    let e2 = -nalgebra::Vector3::z();
    let e1 = e2.cross(&axis);
    (0..n)
        .map(|j| {
            let a = TAU * j as f64 / n as f64;
            centre + (e1 * a.cos() + e2 * a.sin()) * r
        })
        .collect()
}

/// A spray bottle: an 80 mm body 150 mm tall, a shoulder and neck, and a trigger head that
/// rises and turns forward (+x) into a nozzle.
pub fn spray_bottle() -> TriangleMesh {
    let n = 32;
    let mut rings: Vec<Vec<Point3<f64>>> = [
        (0.039, 0.0),
        (0.04, 0.002),
        (0.04, 0.15),
        (0.03, 0.17),
        (0.015, 0.18),
        (0.015, 0.2),
    ]
    .iter()
    .map(|&(r, y)| circle(r, y, n))
    .collect();
    let y = nalgebra::Vector3::y();
    let x = nalgebra::Vector3::x();
    let bend = (x + y).normalize();
    for (c, axis, r) in [
        (Point3::new(0.0, 0.205, 0.0), y, 0.02),
        (Point3::new(0.0, 0.235, 0.0), y, 0.02),
        (Point3::new(0.014, 0.252, 0.0), bend, 0.014),
        (Point3::new(0.035, 0.258, 0.0), x, 0.008),
        (Point3::new(0.06, 0.258, 0.0), x, 0.006),
    ] {
        rings.push(ring_about(c, axis, r, n));
    }
    Loft::new(
        &rings,
        Some(Point3::origin()),
        Some(Point3::new(0.062, 0.258, 0.0)),
        &[],
    )
    .mesh()
}

/// A mug: an 80 mm cup, 95 mm tall with 5 mm walls, and a handle stitched into its wall (the
/// surface has genus one).
pub fn mug() -> TriangleMesh {
    let n = 32;
    let (outer, inner, height, floor) = (0.04, 0.035, 0.095, 0.008);
    let wall_rows = 10;
    let mut rings = vec![circle(outer - 0.002, 0.0, n)];
    for k in 0..=wall_rows {
        rings.push(circle(
            outer,
            0.002 + (height - 0.002) * k as f64 / wall_rows as f64,
            n,
        ));
    }
    rings.push(circle(inner, height, n));
    rings.push(circle(inner, floor, n));
    // Holes for the handle in the outer wall (rings 1..=11), at segment 0 (the +x side).
    let (upper, lower) = (8, 3);
    let mut loft = Loft::new(
        &rings,
        Some(Point3::origin()),
        Some(Point3::new(0.0, floor, 0.0)),
        &[(upper, 0), (lower, 0)],
    );
    // The hole corners: ring i and i+1, segments 0 and 1, in the order that walks the boundary.
    let corners = |ring: usize| {
        [
            loft.vertex(ring, 0),
            loft.vertex(ring, 1),
            loft.vertex(ring + 1, 1),
            loft.vertex(ring + 1, 0),
        ]
    };
    let (a, b) = (corners(upper), corners(lower));
    let centre = |c: &[u32; 4]| {
        let s = c.iter().fold(nalgebra::Vector3::zeros(), |s, &i| {
            s + loft.vertices[i as usize].coords
        });
        Point3::from(s / 4.0)
    };
    let (ca, cb) = (centre(&a), centre(&b));
    let offsets: Vec<_> = a.iter().map(|&i| loft.vertices[i as usize] - ca).collect();
    // The handle's centre line: a half-ellipse from the upper hole out 35 mm and back.
    let (yc, rho) = ((ca.y + cb.y) / 2.0, (ca.y - cb.y) / 2.0);
    let steps = 16;
    let mut previous = a;
    for s in 1..=steps {
        let ring: [u32; 4] = if s == steps {
            // Corner k at the top hole meets the corner with the opposite height at the bottom.
            [b[3], b[2], b[1], b[0]]
        } else {
            let t = PI * s as f64 / steps as f64;
            let reach = 0.035;
            let c = Point3::new(ca.x + reach * t.sin(), yc + rho * t.cos(), ca.z);
            // The in-plane normal of the centre line (its tangent turned by +90° about z):
            // +y at the top hole, −y at the bottom one.
            let nu = nalgebra::Vector3::new(rho * t.sin(), reach * t.cos(), 0.0).normalize();
            let start = loft.vertices.len() as u32;
            for o in &offsets {
                loft.vertices
                    .push(c + nu * o.y + nalgebra::Vector3::new(0.0, 0.0, o.z));
            }
            [start, start + 1, start + 2, start + 3]
        };
        loft.join(&previous, &ring);
        previous = ring;
    }
    loft.mesh()
}

/// An axis-aligned box with half extents `(hx, hy, hz)`, its base on y = 0.
pub fn cuboid(hx: f64, hy: f64, hz: f64) -> TriangleMesh {
    let rings = vec![
        vec![
            Point3::new(hx, 0.0, hz),
            Point3::new(hx, 0.0, -hz),
            Point3::new(-hx, 0.0, -hz),
            Point3::new(-hx, 0.0, hz),
        ],
        vec![
            Point3::new(hx, 2.0 * hy, hz),
            Point3::new(hx, 2.0 * hy, -hz),
            Point3::new(-hx, 2.0 * hy, -hz),
            Point3::new(-hx, 2.0 * hy, hz),
        ],
    ];
    Loft::new(
        &rings,
        Some(Point3::new(0.0, 0.0, 0.0)),
        Some(Point3::new(0.0, 2.0 * hy, 0.0)),
        &[],
    )
    .mesh()
}

/// A sphere of radius `r` about `(0, r, 0)` from `rings` latitude rings of `2 rings` points.
pub fn sphere(r: f64, rings: usize) -> TriangleMesh {
    let profile: Vec<_> = (0..=rings + 1)
        .map(|k| {
            let a = PI * k as f64 / (rings + 1) as f64;
            (r * a.sin(), r - r * a.cos())
        })
        .collect();
    let inner: Vec<_> = profile[1..=rings]
        .iter()
        .map(|&(rr, y)| circle(rr, y, 2 * rings))
        .collect();
    Loft::new(
        &inner,
        Some(Point3::new(0.0, 0.0, 0.0)),
        Some(Point3::new(0.0, 2.0 * r, 0.0)),
        &[],
    )
    .mesh()
}

/// A cylinder of radius `r` and height `h` standing on y = 0.
pub fn cylinder(r: f64, h: f64, n: usize) -> TriangleMesh {
    revolve(&[(r, 0.0), (r, h)], n)
}

/// A hammer: a 25 mm square head 110 mm long across the top of a 280 mm handle of 24 × 16 mm
/// section, one closed surface (the handle is stitched into the head's underside).
pub fn hammer() -> TriangleMesh {
    let (hl, hs, handle) = (0.055, 0.0125, 0.28);
    let (wx, wz) = (0.012, 0.008);
    // The head as a loft along x of square rings, the underside's centre quad left open.
    let xs = [-hl, -wx, wx, hl];
    let square = |x: f64| {
        vec![
            Point3::new(x, handle, -hs),
            Point3::new(x, handle, -wz),
            Point3::new(x, handle, wz),
            Point3::new(x, handle, hs),
            Point3::new(x, handle + 2.0 * hs, hs),
            Point3::new(x, handle + 2.0 * hs, -hs),
        ]
    };
    let rings: Vec<_> = xs.iter().map(|&x| square(x)).collect();
    let mut loft = Loft::new(
        &rings,
        Some(Point3::new(-hl, handle + hs, 0.0)),
        Some(Point3::new(hl, handle + hs, 0.0)),
        &[(1, 1)],
    );
    let hole = [
        loft.vertex(1, 1),
        loft.vertex(1, 2),
        loft.vertex(2, 2),
        loft.vertex(2, 1),
    ];
    // The handle: the hole's outline carried down to y = 0 and closed.
    let start = loft.vertices.len() as u32;
    for &i in &hole {
        let p = loft.vertices[i as usize];
        loft.vertices.push(Point3::new(p.x, 0.0, p.z));
    }
    let bottom = [start, start + 1, start + 2, start + 3];
    loft.join(&hole, &bottom);
    loft.triangles.push([bottom[0], bottom[2], bottom[1]]);
    loft.triangles.push([bottom[0], bottom[3], bottom[2]]);
    loft.mesh()
}

/// Every bundled object.
pub fn bundled() -> Vec<BundledObject> {
    vec![
        BundledObject {
            name: "bottle",
            description: "the paper's bottle: 65 mm body, shoulder and neck",
            mass: 0.35,
            mesh: bottle(),
        },
        BundledObject {
            name: "spray_bottle",
            description: "spray bottle: body, neck, trigger head",
            mass: 0.45,
            mesh: spray_bottle(),
        },
        BundledObject {
            name: "mug",
            description: "mug with a handle (genus one)",
            mass: 0.33,
            mesh: mug(),
        },
        BundledObject {
            name: "box",
            description: "box 100 × 60 × 40 mm",
            mass: 0.2,
            mesh: cuboid(0.05, 0.03, 0.02),
        },
        BundledObject {
            name: "sphere",
            description: "ball of 70 mm diameter",
            mass: 0.15,
            mesh: sphere(0.035, 24),
        },
        BundledObject {
            name: "cylinder",
            description: "tool handle: cylinder 30 mm × 200 mm",
            mass: 0.12,
            mesh: cylinder(0.015, 0.2, 32),
        },
        BundledObject {
            name: "plate",
            description: "thin plate 200 × 150 × 5 mm",
            mass: 0.4,
            mesh: cuboid(0.1, 0.0025, 0.075),
        },
        BundledObject {
            name: "hammer",
            description: "hammer: 110 mm head on a 280 mm handle",
            mass: 0.55,
            mesh: hammer(),
        },
    ]
}

/// The OBJ text of a mesh (6 significant decimals in metres: micrometre resolution).
pub fn obj_text(mesh: &TriangleMesh, comment: &str) -> String {
    let mut out =
        format!("# {comment}\n# generated by tendongrasp::object::shapes; units: metres\n");
    for v in &mesh.vertices {
        out += &format!("v {:.6} {:.6} {:.6}\n", v.x, v.y, v.z);
    }
    for t in &mesh.triangles {
        out += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    out
}

/// The committed files of a bundled object: its OBJ text (read back through the loader and
/// repaired, so that the file itself needs no repair) and its metadata JSON.
pub fn files(object: &BundledObject) -> Result<(String, String), super::ObjectError> {
    let text = obj_text(&object.mesh, object.description);
    let mesh = reread(&text)?;
    let (_, report) = repair(&mesh);
    let mass = super::MassProperties::with_mass(&mesh, &report, object.mass)?;
    let [lo, hi] = mesh.bounds();
    let c = mass.center_of_mass;
    let json = serde_json::json!({
        "name": object.name,
        "description": object.description,
        "mesh": format!("{}.obj", object.name),
        "mass": object.mass,
        "size": [hi.x - lo.x, hi.y - lo.y, hi.z - lo.z],
        "center_of_mass": [c.x, c.y, c.z],
        "nominal_pose": { "position": [0.0, 0.0, 0.0], "quaternion": [1.0, 0.0, 0.0, 0.0] },
    });
    Ok((
        text,
        serde_json::to_string_pretty(&json).expect("plain JSON") + "\n",
    ))
}

/// The mesh an OBJ text reads back as (the loader's parser, in memory).
fn reread(text: &str) -> Result<TriangleMesh, super::ObjectError> {
    super::parse::obj(text.as_bytes()).map_err(|(at, message)| super::ObjectError::Malformed {
        path: "generated OBJ text".into(),
        at,
        message,
    })
}

/// A Markdown table row for `objects/README.md`: name, description, size (mm), triangles,
/// mass.
pub fn readme_row(object: &BundledObject) -> Result<String, super::ObjectError> {
    let [lo, hi] = object.mesh.bounds();
    let mm = (hi - lo) * 1000.0;
    Ok(format!(
        "| `{}.obj` | {} | {:.0} × {:.0} × {:.0} | {} | {} |",
        object.name,
        object.description,
        mm.x,
        mm.y,
        mm.z,
        object.mesh.triangles.len(),
        object.mass
    ))
}
