//! Tendon wrapping around spheres and cylinders, after MuJoCo's `mju_wrap`.
//!
//! A tendon segment from `x0` to `x1` that passes a wrapping geom (radius `r`) is replaced by
//! the shortest path that stays outside it: straight to a tangent point `t0`, along the
//! surface to `t1`, straight to `x1`. The problem is solved in a plane: for a sphere the plane
//! through its centre, `x0` and `x1`; for a cylinder the plane across its axis, the height
//! along the axis then interpolated by arc length (a helix). With a side site `s` the path
//! goes round the side facing `s`, and a segment that misses the circle still wraps when it
//! lies on the other side; without one, only a segment that cuts the circle wraps. A side
//! site inside the circle selects the "inside" wrap: the path touches the circle at one point
//! where the two straight pieces make equal angles with the radius.

use nalgebra::{Matrix3, Vector2, Vector3};

/// Values below this are treated as zero (MuJoCo's `mjMINVAL`).
const TINY: f64 = 1e-15;

/// The wrapping surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WrapKind {
    /// A sphere about the geom's centre.
    Sphere,
    /// An infinite cylinder along the geom's z axis.
    Cylinder,
}

/// A wrapped path's two surface points (world frame) and the length along the surface
/// between them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrapped {
    /// Where the path meets the surface, coming from `x0`.
    pub first: Vector3<f64>,
    /// Where it leaves the surface, towards `x1`.
    pub second: Vector3<f64>,
    /// The path length between them on the surface.
    pub length: f64,
}

/// The path from `x0` to `x1` around a geom at `centre` with orientation `frame` and radius
/// `radius`, or `None` where the straight segment is the path.
pub fn wrap(
    x0: &Vector3<f64>,
    x1: &Vector3<f64>,
    centre: &Vector3<f64>,
    frame: &Matrix3<f64>,
    radius: f64,
    kind: WrapKind,
    side: Option<&Vector3<f64>>,
) -> Option<Wrapped> {
    let local = |x: &Vector3<f64>| frame.transpose() * (x - centre);
    let (p0, p1) = (local(x0), local(x1));
    if p0.norm() < TINY || p1.norm() < TINY {
        return None;
    }
    let (u, v) = match kind {
        WrapKind::Sphere => plane_axes(&p0, &p1),
        WrapKind::Cylinder => (Vector3::x(), Vector3::y()),
    };
    let flat = |p: &Vector3<f64>| Vector2::new(p.dot(&u), p.dot(&v));
    let (d0, d1) = (flat(&p0), flat(&p1));
    let side_local = side.map(local);
    let (t0, t1, mut length) = match side_local {
        Some(s) if s.norm() < radius => inside_wrap(&d0, &d1, radius)?,
        Some(s) => {
            let sd = flat(&s).try_normalize(0.0).unwrap_or_else(Vector2::zeros) * radius;
            circle_wrap(&d0, &d1, Some(&sd), radius)?
        }
        None => circle_wrap(&d0, &d1, None, radius)?,
    };
    let mut r0 = u * t0.x + v * t0.y;
    let mut r1 = u * t1.x + v * t1.y;
    if kind == WrapKind::Cylinder {
        let l0 = (d0 - t0).norm();
        let l1 = (d1 - t1).norm();
        let total = l0 + length + l1;
        r0.z = p0.z + (p1.z - p0.z) * l0 / total;
        r1.z = p0.z + (p1.z - p0.z) * (l0 + length) / total;
        length = length.hypot(r1.z - r0.z);
    }
    Some(Wrapped {
        first: frame * r0 + centre,
        second: frame * r1 + centre,
        length,
    })
}

/// An orthonormal pair spanning the plane of `p0`, `p1` and the origin, the first along `p0`
/// (a fixed perpendicular when they are parallel).
fn plane_axes(p0: &Vector3<f64>, p1: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let u = p0.normalize();
    let normal = p0.cross(p1);
    let normal = if normal.norm() < TINY {
        let largest = u.iamax();
        let mut w = Vector3::repeat(1.0);
        w[largest] = 0.0;
        u.cross(&w).normalize()
    } else {
        normal.normalize()
    };
    (u, normal.cross(&u).normalize())
}

/// Whether the segments `a0–a1` and `b0–b1` cross.
fn segments_cross(
    a0: &Vector2<f64>,
    a1: &Vector2<f64>,
    b0: &Vector2<f64>,
    b1: &Vector2<f64>,
) -> bool {
    let (da, db) = (a1 - a0, b1 - b0);
    let det = db.y * da.x - db.x * da.y;
    if det.abs() < TINY {
        return false;
    }
    let s = (db.x * (a0.y - b0.y) - db.y * (a0.x - b0.x)) / det;
    let t = (da.x * (a0.y - b0.y) - da.y * (a0.x - b0.x)) / det;
    (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t)
}

/// The arc length from `t0` to `t1` on the circle of `radius`, going the way solution
/// `index` of [`circle_wrap`] turns.
fn arc_length(t0: &Vector2<f64>, t1: &Vector2<f64>, index: usize, radius: f64) -> f64 {
    let cos = t0.normalize().dot(&t1.normalize()).clamp(-1.0, 1.0);
    let mut angle = cos.acos();
    let cross = t0.y * t1.x - t0.x * t1.y;
    if (cross > 0.0 && index == 1) || (cross < 0.0 && index == 0) {
        angle = 2.0 * std::f64::consts::PI - angle;
    }
    radius * angle
}

/// The 2-D wrap of `d0 → d1` around the circle of `radius` at the origin: the tangent points
/// and the arc between them, or `None` for no wrap.
fn circle_wrap(
    d0: &Vector2<f64>,
    d1: &Vector2<f64>,
    side: Option<&Vector2<f64>>,
    radius: f64,
) -> Option<(Vector2<f64>, Vector2<f64>, f64)> {
    let (sq0, sq1, sqr) = (d0.norm_squared(), d1.norm_squared(), radius * radius);
    if sq0 < sqr || sq1 < sqr || radius < TINY {
        return None;
    }
    let dif = d1 - d0;
    let dd = dif.norm_squared();
    if dd < TINY {
        return None;
    }
    let nearest = d0 + dif * (-dif.dot(d0) / dd).clamp(0.0, 1.0);
    if nearest.norm_squared() > sqr && side.is_none_or(|s| s.dot(&nearest) >= 0.0) {
        return None;
    }
    let (root0, root1) = ((sq0 - sqr).sqrt(), (sq1 - sqr).sqrt());
    let solution = |sign: f64| {
        (
            Vector2::new(
                (d0.x * sqr + sign * radius * d0.y * root0) / sq0,
                (d0.y * sqr - sign * radius * d0.x * root0) / sq0,
            ),
            Vector2::new(
                (d1.x * sqr - sign * radius * d1.y * root1) / sq1,
                (d1.y * sqr + sign * radius * d1.x * root1) / sq1,
            ),
        )
    };
    let solutions = [solution(1.0), solution(-1.0)];
    let goodness = solutions.map(|(t0, t1)| {
        if segments_cross(d0, &t0, d1, &t1) {
            return -10000.0;
        }
        match side {
            Some(s) => (t0 + t1)
                .try_normalize(0.0)
                .unwrap_or_else(Vector2::zeros)
                .dot(s),
            None => -(t0 - t1).norm_squared(),
        }
    });
    let index = if goodness[0] > goodness[1] { 0 } else { 1 };
    let (t0, t1) = solutions[index];
    if segments_cross(d0, &t0, d1, &t1) {
        return None;
    }
    Some((t0, t1, arc_length(&t0, &t1, index, radius)))
}

/// The 2-D wrap of `d0 → d1` touching the circle from inside the angle it subtends: one
/// point `t` on the circle with `asin(A z) + asin(B z) − 2 asin(z) + G = 0` (`A = r/|d0|`,
/// `B = r/|d1|`, `G` the angle between `d0` and `d1`), solved by Newton's method from
/// `z = 1`; the arc length is 0. `None` where the segment cuts the circle.
fn inside_wrap(
    d0: &Vector2<f64>,
    d1: &Vector2<f64>,
    radius: f64,
) -> Option<(Vector2<f64>, Vector2<f64>, f64)> {
    let (len0, len1) = (d0.norm(), d1.norm());
    if len0 <= radius || len1 <= radius || radius < TINY || len0 < TINY || len1 < TINY {
        return None;
    }
    let dif = d1 - d0;
    let dd = dif.norm_squared();
    if dd > TINY {
        let a = -dif.dot(d0) / dd;
        if a > 0.0 && a < 1.0 && (d0 + dif * a).norm() <= radius {
            return None;
        }
    }
    // Fallback where the iteration cannot be trusted: the mean direction.
    let mean = ((d0 + d1) / 2.0)
        .try_normalize(0.0)
        .unwrap_or_else(Vector2::zeros)
        * radius;
    let fallback = Some((mean, mean, 0.0));
    let (a, b) = (radius / len0, radius / len1);
    let cos_g = (len0 * len0 + len1 * len1 - dd) / (2.0 * len0 * len1);
    if cos_g < -1.0 + TINY {
        return None;
    }
    if cos_g > 1.0 - TINY {
        return fallback;
    }
    let g = cos_g.acos();
    let f = |z: f64| (a * z).asin() + (b * z).asin() - 2.0 * z.asin() + g;
    let mut z = 1.0 - 1e-7;
    let mut value = f(z);
    if value > 0.0 {
        return fallback;
    }
    let mut converged = false;
    for _ in 0..20 {
        if value.abs() <= 1e-6 {
            converged = true;
            break;
        }
        let slope = a / (1.0 - z * z * a * a).sqrt().max(TINY)
            + b / (1.0 - z * z * b * b).sqrt().max(TINY)
            - 2.0 / (1.0 - z * z).sqrt().max(TINY);
        if slope > -TINY {
            return fallback;
        }
        let next = z - value / slope;
        if next > z {
            return fallback;
        }
        z = next;
        value = f(z);
        if value > 1e-6 {
            return fallback;
        }
    }
    if !converged {
        return fallback;
    }
    let (from, angle) = if d0.x * d1.y - d0.y * d1.x > 0.0 {
        (d0, z.asin() - (a * z).asin())
    } else {
        (d1, z.asin() - (b * z).asin())
    };
    let from = from.normalize();
    let (s, c) = angle.sin_cos();
    let t = Vector2::new(c * from.x - s * from.y, s * from.x + c * from.y) * radius;
    Some((t, t, 0.0))
}
