//! One view of a posed grasp drawn into a rectangle of a picture: the surfaces shaded by a
//! light and by depth, the contacts as numbered discs, and optionally the contact forces as
//! arrows inside their friction cones' outlines.

use super::camera::{Camera, View};
use super::picture::{Anchor, Colour, Facet, Overlay, Picture, Pixel, Rect, TextSize};
use super::posed::{ContactForces, PartKind, PosedGrasp};
use nalgebra::{Point3, Vector3};

/// The object's colour before shading.
pub const OBJECT_COLOUR: Colour = Colour([214, 178, 128]);
/// The hand's colour before shading.
pub const HAND_COLOUR: Colour = Colour([112, 142, 184]);
/// The contacts' discs.
pub const CONTACT_COLOUR: Colour = Colour([214, 39, 40]);
/// The force arrows.
pub const FORCE_COLOUR: Colour = Colour([150, 20, 120]);
/// The friction cones' outlines.
pub const CONE_COLOUR: Colour = Colour([34, 139, 62]);

/// The longest force arrow, as a fraction of the object's bounding-box diagonal.
pub const ARROW_LENGTH: f64 = 0.3;

/// Each friction cone's slant length, as a fraction of the object's bounding-box diagonal.
pub const CONE_LENGTH: f64 = 0.12;

/// The view is fitted to the object, its contacts and marks, and the hand's surface within
/// this many object sizes (bounding-box diagonals) of the object's centre, or
/// [`MIN_FOCUS_RADIUS`] if more; the hand beyond (a forearm) is cut at the rectangle's edge.
pub const FOCUS_RADIUS: f64 = 1.0;

/// The least radius of the region a view is fitted to (m): about a hand's length.
pub const MIN_FOCUS_RADIUS: f64 = 0.1;

/// Blank pixels kept between the drawing and the rectangle's edges.
const MARGIN: f64 = 12.0;

/// Segments of a friction cone's base circle.
const CONE_SEGMENTS: usize = 48;

/// How far back a facet fades towards the background: the farthest facet takes this much of
/// the background's colour (depth cueing).
const DEPTH_FADE: f64 = 0.35;

/// Light falling on a surface facing the viewer: ambient `AMBIENT`, plus
/// `(1 − AMBIENT) max(0, n · l)` from a light above, left and in front of the viewer.
const AMBIENT: f64 = 0.3;

/// The light's direction in the camera frame (right, up, towards the viewer), unit.
fn light() -> Vector3<f64> {
    Vector3::new(-0.35, 0.55, 0.75).normalize()
}

/// Scene-frame segments of one force arrow and of one friction cone.
struct Marks {
    /// Each contact's arrow: tail and head (scene frame, the head at the contact), `None` for
    /// a zero force.
    arrows: Vec<Option<[Point3<f64>; 2]>>,
    /// Each contact's cone: apex and the base circle's points (scene frame).
    cones: Vec<(Point3<f64>, Vec<Point3<f64>>)>,
}

/// The arrows and cones of `forces` at the contacts of `grasp`, drawn outside the object: a
/// force `f` on the object as an arrow from `p − f a/|f|ₘₐₓ` to its contact point `p`
/// (`a = arrow`), and the cone of the forces the contact can apply (half-angle
/// `θ = atan μ` about the inward normal `n`) as the mirror cone about `−n` that the arrows
/// point along, its slant `c = cone`: height `c cos θ`, base radius `c sin θ`.
fn marks(grasp: &PosedGrasp, forces: &ContactForces, arrow: f64, cone: f64) -> Marks {
    let largest = forces.largest();
    let theta = forces.friction.atan();
    let arrows = grasp
        .contacts
        .iter()
        .zip(&forces.forces)
        .map(|(c, f)| {
            (largest > 0.0 && f.norm() > 1e-9 * largest)
                .then(|| [c.point - f * (arrow / largest), c.point])
        })
        .collect();
    let cones = grasp
        .contacts
        .iter()
        .map(|c| {
            let n = c.normal.normalize();
            let u = n.cross(&Vector3::x());
            let u = if u.norm() > 0.1 {
                u
            } else {
                n.cross(&Vector3::y())
            }
            .normalize();
            let v = n.cross(&u);
            let centre = c.point - n * (cone * theta.cos());
            let radius = cone * theta.sin();
            let rim = (0..CONE_SEGMENTS)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / CONE_SEGMENTS as f64;
                    centre + (u * a.cos() + v * a.sin()) * radius
                })
                .collect();
            (c.point, rim)
        })
        .collect();
    Marks { arrows, cones }
}

/// The sizes of marks in a rectangle: a contact disc's radius, line widths and an arrow
/// head's length (pixels), in proportion to the rectangle's smaller side.
struct Sizes {
    disc: f64,
    line: f64,
    head: f64,
}

impl Sizes {
    fn of(viewport: Rect) -> Sizes {
        let side = viewport.width.min(viewport.height);
        Sizes {
            disc: (side / 110.0).clamp(2.5, 8.0),
            line: (side / 300.0).clamp(1.0, 3.0),
            head: (side / 40.0).clamp(6.0, 18.0),
        }
    }
}

/// Draws `grasp` seen along `view` into `viewport` of `picture` and returns the camera. The
/// camera fits the object, its contacts and marks, and the hand within [`FOCUS_RADIUS`]
/// object sizes of the object's centre (at least [`MIN_FOCUS_RADIUS`]); facets are cut at
/// the viewport's edges. Facets of closed parts that face away are left out; the others are
/// shaded `colour · (AMBIENT + (1 − AMBIENT) max(0, n · l))`, `n` the facet's normal turned
/// towards the viewer, then faded towards the background by `DEPTH_FADE · t`, `t` ∈ [0, 1]
/// the facet's depth across the view. Contacts are numbered discs over everything; with
/// `forces` (and forces in the grasp), each contact's force on the object is an arrow that
/// ends at the contact (the longest [`ARROW_LENGTH`] object sizes long), along the outline
/// of its friction cone mirrored out of the object ([`CONE_LENGTH`] object sizes long).
pub fn draw_view(
    picture: &mut Picture,
    grasp: &PosedGrasp,
    view: View,
    viewport: Rect,
    forces: bool,
) -> Camera {
    let posed: Vec<(PartKind, bool, Vec<Point3<f64>>)> = grasp
        .parts
        .iter()
        .map(|part| {
            let points = part.mesh.vertices.iter().map(|v| part.pose * v).collect();
            (part.kind, part.closed, points)
        })
        .collect();
    let size = grasp.object_size();
    let marks = grasp
        .forces
        .as_ref()
        .filter(|_| forces)
        .map(|f| marks(grasp, f, ARROW_LENGTH * size, CONE_LENGTH * size));
    let object = grasp.object();
    let [lo, hi] = object.mesh.bounds();
    let focus = object.pose * Point3::from((lo.coords + hi.coords) / 2.0);
    let reach = (FOCUS_RADIUS * grasp.object_size()).max(MIN_FOCUS_RADIUS);
    let mut extent: Vec<Point3<f64>> = posed
        .iter()
        .flat_map(|(kind, _, points)| {
            points
                .iter()
                .filter(move |p| *kind == PartKind::Object || (*p - focus).norm() <= reach)
        })
        .copied()
        .collect();
    extent.extend(grasp.contacts.iter().map(|c| c.point));
    if let Some(m) = &marks {
        extent.extend(m.arrows.iter().flatten().map(|a| a[0]));
        extent.extend(m.cones.iter().flat_map(|(_, rim)| rim.iter().copied()));
    }
    let camera = Camera::fit(view, &grasp.object_pose, extent, viewport, MARGIN);
    let light = light();
    let first = picture.facets.len();
    for (part, (kind, closed, points)) in grasp.parts.iter().zip(&posed) {
        let base = match kind {
            PartKind::Object => OBJECT_COLOUR,
            PartKind::Hand => HAND_COLOUR,
        };
        for t in &part.mesh.triangles {
            let [a, b, c] = t.map(|i| points[i as usize]);
            let normal = (b - a).cross(&(c - a));
            if normal.norm() == 0.0 {
                continue;
            }
            let mut n = camera.direction(&normal.normalize());
            if n.z <= 0.0 {
                if *closed {
                    continue;
                }
                n = -n;
            }
            let shade = AMBIENT + (1.0 - AMBIENT) * n.dot(&light).max(0.0);
            let colour = base.scaled(shade);
            for corners in clip([a, b, c].map(|p| camera.project(&p)), viewport) {
                picture.facets.push(Facet { corners, colour });
            }
        }
    }
    let centroid_depth = |f: &Facet| f.corners.iter().map(|c| c[2]).sum::<f64>() / 3.0;
    let (near, far) = picture.facets[first..]
        .iter()
        .map(centroid_depth)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| {
            (lo.min(d), hi.max(d))
        });
    let span = (far - near).max(1e-12);
    let background = picture.background;
    for facet in &mut picture.facets[first..] {
        let t = (centroid_depth(facet) - near) / span;
        facet.colour = facet.colour.mix(background, DEPTH_FADE * t);
    }
    let sizes = Sizes::of(viewport);
    let at = |p: &Point3<f64>| -> Pixel {
        let [x, y, _] = camera.project(p);
        [x, y]
    };
    if let Some(m) = &marks {
        for (apex, rim) in &m.cones {
            draw_cone(
                picture,
                at(apex),
                rim.iter().map(at).collect(),
                0.75 * sizes.line,
            );
        }
        for [tail, head] in m.arrows.iter().flatten() {
            draw_arrow(picture, at(tail), at(head), sizes.disc + sizes.line, &sizes);
        }
    }
    for (k, c) in grasp.contacts.iter().enumerate() {
        let [x, y] = at(&c.point);
        picture.overlays.push(Overlay::Disc {
            centre: [x, y],
            radius: sizes.disc,
            fill: CONTACT_COLOUR,
            ring: Colour::WHITE,
            ring_width: sizes.line,
        });
        let gap = sizes.disc + sizes.line + 1.0;
        picture.text(
            &k.to_string(),
            [x + gap, y - gap - 8.0],
            Anchor::Start,
            TextSize::Small,
            f64::INFINITY,
            Colour::INK,
        );
    }
    camera
}

/// The part of a triangle (corners `[x, y, depth]`) inside `rect`, as a fan of triangles:
/// the Sutherland–Hodgman clip against each edge in turn (depth is affine in `x` and `y`
/// under an orthographic camera, so it is interpolated linearly along the cut edges).
fn clip(corners: [[f64; 3]; 3], rect: Rect) -> Vec<[[f64; 3]; 3]> {
    // Each edge as (axis, bound, +1 to keep above the bound or −1 to keep below).
    let edges = [
        (0, rect.x, 1.0),
        (0, rect.x + rect.width, -1.0),
        (1, rect.y, 1.0),
        (1, rect.y + rect.height, -1.0),
    ];
    let inside =
        |p: &[f64; 3], (axis, bound, side): (usize, f64, f64)| side * (p[axis] - bound) >= 0.0;
    if corners.iter().all(|p| edges.iter().all(|&e| inside(p, e))) {
        return vec![corners];
    }
    let mut polygon = corners.to_vec();
    for edge in edges {
        let (axis, bound, _) = edge;
        let mut kept = Vec::with_capacity(polygon.len() + 1);
        for (k, p) in polygon.iter().enumerate() {
            let q = &polygon[(k + 1) % polygon.len()];
            if inside(p, edge) {
                kept.push(*p);
            }
            if inside(p, edge) != inside(q, edge) {
                let t = (bound - p[axis]) / (q[axis] - p[axis]);
                kept.push(std::array::from_fn(|i| p[i] + t * (q[i] - p[i])));
            }
        }
        polygon = kept;
        if polygon.len() < 3 {
            return Vec::new();
        }
    }
    (1..polygon.len() - 1)
        .map(|k| [polygon[0], polygon[k], polygon[k + 1]])
        .collect()
}

/// A cone's outline: its base circle (`rim`) and, unless the apex is inside the circle's
/// outline (looking along the axis), the two lines from the apex that touch it, found as the
/// rim points of the least and greatest angle about the apex from the axis's direction.
fn draw_cone(picture: &mut Picture, apex: Pixel, rim: Vec<Pixel>, width: f64) {
    let n = rim.len() as f64;
    let centre = rim
        .iter()
        .fold([0.0, 0.0], |s, p| [s[0] + p[0] / n, s[1] + p[1] / n]);
    let axis = [centre[0] - apex[0], centre[1] - apex[1]];
    let angle = |p: &Pixel| {
        let d = [p[0] - apex[0], p[1] - apex[1]];
        (axis[0] * d[1] - axis[1] * d[0]).atan2(axis[0] * d[0] + axis[1] * d[1])
    };
    let by_angle = |a: &&Pixel, b: &&Pixel| angle(a).total_cmp(&angle(b));
    if let (Some(lo), Some(hi)) = (rim.iter().min_by(by_angle), rim.iter().max_by(by_angle)) {
        if angle(hi) - angle(lo) < std::f64::consts::PI * 0.98 {
            for side in [lo, hi] {
                picture.overlays.push(Overlay::Line {
                    points: vec![apex, *side],
                    width,
                    colour: CONE_COLOUR,
                    closed: false,
                });
            }
        }
    }
    picture.overlays.push(Overlay::Line {
        points: rim,
        width,
        colour: CONE_COLOUR,
        closed: true,
    });
}

/// An arrow from `tail` towards `head` that stops `stop` pixels short of it (outside a
/// contact's disc): a shaft and a filled head (at most 40 % of the arrow).
fn draw_arrow(picture: &mut Picture, tail: Pixel, head: Pixel, stop: f64, sizes: &Sizes) {
    let d = [head[0] - tail[0], head[1] - tail[1]];
    let length = d[0].hypot(d[1]) - stop;
    if length < 1.0 {
        return;
    }
    let (ux, uy) = (d[0] / (length + stop), d[1] / (length + stop));
    let head = [tail[0] + ux * length, tail[1] + uy * length];
    let h = sizes.head.min(0.4 * length);
    let base = [head[0] - ux * h, head[1] - uy * h];
    let half = 0.4 * h;
    picture.overlays.push(Overlay::Line {
        points: vec![tail, base],
        width: 1.5 * sizes.line,
        colour: FORCE_COLOUR,
        closed: false,
    });
    picture.overlays.push(Overlay::Fill {
        points: vec![
            head,
            [base[0] - uy * half, base[1] + ux * half],
            [base[0] + uy * half, base[1] - ux * half],
        ],
        colour: FORCE_COLOUR,
    });
}
