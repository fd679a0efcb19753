//! The convex hull of points in up to six dimensions (quickhull).
//!
//! The points' affine span is found first (the eigenvalues of their scatter matrix): a hull of
//! rank `k < 6` is computed in `k` coordinates of that span, so that flat or lower-dimensional
//! point sets are values, never failures. In `k ≥ 2` dimensions the hull is built by quickhull
//! (Barber, Dobkin & Huhdanpaa 1996) with simplicial facets: an initial simplex of `k + 1`
//! far-apart points, each remaining point assigned to a facet it lies above, and repeatedly
//! the farthest point of a facet added by replacing the facets it sees (found by walking the
//! ridges from that facet) with cones from it to their horizon. A point within
//! `tolerance = 1e-10 · max ‖p − c‖` of a facet's plane counts as on it (not a vertex), so
//! coplanar and repeated points are absorbed.
//!
//! Each facet is `{x : n·x = b}` with `n` the unit outward normal in the span's coordinates;
//! the hull is `{x : n_f·x ≤ b_f ∀f}`. Normals are found by Gram–Schmidt on the facet's edges
//! (the part of `v_0 − c` orthogonal to them, `c` an interior point), which also gives each
//! facet's `(k−1)`-volume as the product of the orthogonalised edge lengths over `(k−1)!`.

use nalgebra::{Matrix6, SymmetricEigen, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::HashMap;

/// Largest dimension of a hull.
pub const MAX_DIMENSION: usize = 6;

/// The relative tolerance of the hull: points within this fraction of the points' extent of a
/// facet's plane are on it.
pub const RELATIVE_TOLERANCE: f64 = 1e-10;

type Coords = [f64; MAX_DIMENSION];

/// One facet of a hull, in the span's coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Facet {
    /// Indices (into the input points) of its `k` vertices, sorted.
    pub vertices: Vec<usize>,
    /// Unit outward normal (span coordinates, `k` entries used).
    pub normal: Vector6<f64>,
    /// Offset `b`: the facet's plane is `n·x = b` (span coordinates, about the span's origin).
    pub offset: f64,
    /// The facet's `(k−1)`-dimensional volume.
    pub area: f64,
}

/// The convex hull of a point set.
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    /// The dimension `k` of the points' affine span (0 for a single point).
    pub rank: usize,
    /// The span's origin: the points' mean (full coordinates).
    pub origin: Vector6<f64>,
    /// An orthonormal basis of the span, `rank` columns used (full coordinates).
    pub basis: Matrix6<f64>,
    /// The facets (empty for `rank < 2`; two end "facets" are not listed for a segment).
    pub facets: Vec<Facet>,
    /// Indices of the hull's vertices (extreme points), sorted.
    pub vertices: Vec<usize>,
    /// The tolerance used (absolute, in the points' units).
    pub tolerance: f64,
}

impl Hull {
    /// The span coordinates of a point given in full coordinates.
    pub fn local(&self, x: &Vector6<f64>) -> Vector6<f64> {
        let d = x - self.origin;
        let mut out = Vector6::zeros();
        for k in 0..self.rank {
            out[k] = self.basis.column(k).dot(&d);
        }
        out
    }

    /// The `rank`-dimensional volume of the hull (0 for `rank < 2`): the sum over facets of the
    /// cones from the points' mean, `Σ_f (b_f − n_f·c) A_f / k`.
    pub fn volume(&self) -> f64 {
        if self.rank < 2 {
            return 0.0;
        }
        self.facets
            .iter()
            .map(|f| f.offset * f.area / self.rank as f64)
            .sum()
    }
}

/// The convex hull of `points` (full 6-D coordinates; fewer dimensions are zero-padded by the
/// caller). See the module's documentation.
pub fn convex_hull(points: &[Vector6<f64>]) -> Result<Hull, HullError> {
    let n = points.len();
    let origin = if n == 0 {
        Vector6::zeros()
    } else {
        points.iter().sum::<Vector6<f64>>() / n as f64
    };
    let extent = points
        .iter()
        .map(|p| (p - origin).norm())
        .fold(0.0, f64::max);
    let tolerance = RELATIVE_TOLERANCE * extent.max(f64::MIN_POSITIVE);
    let mut scatter = Matrix6::zeros();
    for p in points {
        let d = p - origin;
        scatter += d * d.transpose();
    }
    let eigen = SymmetricEigen::new(scatter);
    let mut order: Vec<usize> = (0..MAX_DIMENSION).collect();
    order.sort_by(|&a, &b| eigen.eigenvalues[b].total_cmp(&eigen.eigenvalues[a]));
    // The points' spread along each eigenvector (the largest distance from the mean along
    // it, accurate where the small eigenvalues themselves are rounding noise); an axis whose
    // spread is within the tolerance is not part of the span.
    let spread = |k: usize| {
        let e = eigen.eigenvectors.column(k);
        points
            .iter()
            .map(|p| (p - origin).dot(&e).abs())
            .fold(0.0, f64::max)
    };
    let rank = order.iter().filter(|&&k| spread(k) > tolerance).count();
    let mut basis = Matrix6::zeros();
    for (c, &k) in order.iter().enumerate() {
        basis.set_column(c, &eigen.eigenvectors.column(k));
    }
    let mut hull = Hull {
        rank,
        origin,
        basis,
        facets: Vec::new(),
        vertices: Vec::new(),
        tolerance,
    };
    let local: Vec<Coords> = points
        .iter()
        .map(|p| {
            let l = hull.local(p);
            let mut c = [0.0; MAX_DIMENSION];
            c[..rank].copy_from_slice(&l.as_slice()[..rank]);
            c
        })
        .collect();
    match rank {
        0 => hull.vertices = if n > 0 { vec![0] } else { Vec::new() },
        1 => {
            let (lo, hi) = extremes(&local, 0);
            hull.vertices = if lo == hi { vec![lo] } else { vec![lo, hi] };
            hull.vertices.sort_unstable();
        }
        _ => {
            let (facets, vertices) = joggled_quickhull(&local, rank, tolerance, extent)?;
            hull.facets = facets;
            hull.vertices = vertices;
        }
    }
    Ok(hull)
}

/// Quickhull of the points as they are, else (when rounding broke its ridge structure, as
/// exactly coplanar subsets of symmetric inputs can) of the points moved by a deterministic
/// random joggle of 1e-9, then 1e-7, of their extent (qhull's `QJ`), which puts them in
/// general position; the facets' offsets and volumes then carry that relative error.
fn joggled_quickhull(
    points: &[Coords],
    k: usize,
    tolerance: f64,
    extent: f64,
) -> Result<(Vec<Facet>, Vec<usize>), HullError> {
    if let Ok(out) = quickhull(points, k, tolerance) {
        return Ok(out);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for size in [1e-9, 1e-7] {
        let moved: Vec<Coords> = points
            .iter()
            .map(|p| {
                let mut q = *p;
                for c in q.iter_mut().take(k) {
                    *c += extent * size * rng.random_range(-1.0..1.0);
                }
                q
            })
            .collect();
        if let Ok(out) = quickhull(&moved, k, tolerance) {
            return Ok(out);
        }
    }
    Err(HullError {
        points: points.len(),
        dimension: k,
    })
}

/// A hull that could not be built even with its points joggled (numerically degenerate).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the convex hull of {points} points in {dimension} dimensions could not be built: the points are numerically degenerate even joggled by 1e-7 of their extent")]
pub struct HullError {
    /// Number of points.
    pub points: usize,
    /// Dimension of their span.
    pub dimension: usize,
}

/// The indices of the smallest and largest coordinate `axis`.
fn extremes(points: &[Coords], axis: usize) -> (usize, usize) {
    let (mut lo, mut hi) = (0, 0);
    for (i, p) in points.iter().enumerate() {
        if p[axis] < points[lo][axis] {
            lo = i;
        }
        if p[axis] > points[hi][axis] {
            hi = i;
        }
    }
    (lo, hi)
}

fn sub(a: &Coords, b: &Coords) -> Coords {
    std::array::from_fn(|k| a[k] - b[k])
}

fn dot(a: &Coords, b: &Coords, k: usize) -> f64 {
    (0..k).map(|i| a[i] * b[i]).sum()
}

/// Orthonormalises `vectors` (modified Gram–Schmidt) in place; returns the product of the
/// orthogonalised lengths (the parallelotope's volume).
fn orthonormalise(vectors: &mut [Coords], k: usize) -> f64 {
    let mut volume = 1.0;
    for i in 0..vectors.len() {
        let (done, rest) = vectors.split_at_mut(i);
        let v = &mut rest[0];
        for e in done.iter() {
            let d = dot(v, e, k);
            for (x, y) in v.iter_mut().zip(e).take(k) {
                *x -= d * y;
            }
        }
        let norm = dot(v, v, k).sqrt();
        volume *= norm;
        if norm > 0.0 {
            for x in v.iter_mut().take(k) {
                *x /= norm;
            }
        }
    }
    volume
}

/// A facet under construction.
struct Work {
    vertices: [u32; MAX_DIMENSION],
    normal: Coords,
    offset: f64,
    area: f64,
    outside: Vec<u32>,
    alive: bool,
}

/// A ridge's key: its `k − 1` vertices, sorted, padded with `u32::MAX`.
type Ridge = [u32; MAX_DIMENSION];

fn ridge_of(vertices: &[u32; MAX_DIMENSION], k: usize, skip: usize) -> Ridge {
    let mut r = [u32::MAX; MAX_DIMENSION];
    let mut m = 0;
    for (i, &v) in vertices.iter().take(k).enumerate() {
        if i != skip {
            r[m] = v;
            m += 1;
        }
    }
    r
}

/// The facet through `vertices` (k of them), oriented away from `interior`.
fn make_facet(
    points: &[Coords],
    mut vertices: [u32; MAX_DIMENSION],
    k: usize,
    interior: &Coords,
    factorial: f64,
) -> Result<Work, Broken> {
    vertices[..k].sort_unstable();
    let v0 = &points[vertices[0] as usize];
    let mut edges: Vec<Coords> = (1..k)
        .map(|i| sub(&points[vertices[i] as usize], v0))
        .collect();
    let base = orthonormalise(&mut edges, k);
    let mut normal = sub(v0, interior);
    for e in &edges {
        let d = dot(&normal, e, k);
        for c in 0..k {
            normal[c] -= d * e[c];
        }
    }
    let norm = dot(&normal, &normal, k).sqrt();
    if !(norm > 0.0 && norm.is_finite()) {
        return Err(Broken);
    }
    for c in normal.iter_mut().take(k) {
        *c /= norm;
    }
    Ok(Work {
        vertices,
        offset: dot(&normal, v0, k),
        normal,
        area: base / factorial,
        outside: Vec::new(),
        alive: true,
    })
}

fn distance(f: &Work, p: &Coords, k: usize) -> f64 {
    dot(&f.normal, p, k) - f.offset
}

/// A quickhull whose ridge structure rounding has broken.
struct Broken;

/// Quickhull of full-rank points in `k` dimensions: the facets and the vertex indices.
fn quickhull(
    points: &[Coords],
    k: usize,
    tolerance: f64,
) -> Result<(Vec<Facet>, Vec<usize>), Broken> {
    let factorial: f64 = (1..k).map(|i| i as f64).product();
    // The initial simplex: the farthest point from the first, then repeatedly the point
    // farthest from the affine span of those chosen.
    let mut simplex: Vec<usize> = vec![extremes(points, 0).0];
    let mut directions: Vec<Coords> = Vec::new();
    while simplex.len() < k + 1 {
        let base = &points[simplex[0]];
        let mut best = (0, -1.0);
        for (i, p) in points.iter().enumerate() {
            let mut d = sub(p, base);
            for e in &directions {
                let t = dot(&d, e, k);
                for c in 0..k {
                    d[c] -= t * e[c];
                }
            }
            let norm = dot(&d, &d, k);
            if norm > best.1 {
                best = (i, norm);
            }
        }
        let mut d = sub(&points[best.0], base);
        directions.push(d);
        let m = directions.len();
        orthonormalise(&mut directions[..m], k);
        d = directions[m - 1];
        if dot(&d, &d, k) == 0.0 {
            break;
        }
        simplex.push(best.0);
    }
    if simplex.len() < k + 1 {
        return Err(Broken);
    }
    let mut interior = [0.0; MAX_DIMENSION];
    for &i in &simplex {
        for c in 0..k {
            interior[c] += points[i][c] / simplex.len() as f64;
        }
    }
    let mut facets: Vec<Work> = Vec::new();
    let mut ridges: HashMap<Ridge, [u32; 2]> = HashMap::new();
    // Links facet `f` to ridge `r`; a third facet on one ridge is a topology the rounding
    // broke (a pinched horizon).
    let link = |ridges: &mut HashMap<Ridge, [u32; 2]>, r: Ridge, f: u32| {
        let e = ridges.entry(r).or_insert([u32::MAX; 2]);
        if e[0] == u32::MAX {
            e[0] = f;
            Ok(())
        } else if e[1] == u32::MAX {
            e[1] = f;
            Ok(())
        } else {
            Err(Broken)
        }
    };
    for skip in 0..=k {
        let mut v = [0u32; MAX_DIMENSION];
        let mut m = 0;
        for (i, &p) in simplex.iter().enumerate() {
            if i != skip {
                v[m] = p as u32;
                m += 1;
            }
        }
        let f = make_facet(points, v, k, &interior, factorial)?;
        let id = facets.len() as u32;
        for s in 0..k {
            link(&mut ridges, ridge_of(&f.vertices, k, s), id)?;
        }
        facets.push(f);
    }
    for (i, p) in points.iter().enumerate() {
        if simplex.contains(&i) {
            continue;
        }
        assign(&mut facets, 0..k as u32 + 1, i as u32, p, k, tolerance);
    }
    let mut pending: Vec<u32> = (0..facets.len() as u32).collect();
    let mut visible: Vec<u32> = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    while let Some(start) = pending.pop() {
        let f = &facets[start as usize];
        if !f.alive || f.outside.is_empty() {
            continue;
        }
        let apex = *f
            .outside
            .iter()
            .max_by(|&&a, &&b| {
                distance(f, &points[a as usize], k).total_cmp(&distance(f, &points[b as usize], k))
            })
            .expect("non-empty");
        let p = points[apex as usize];
        visible.clear();
        stack.clear();
        stack.push(start);
        facets[start as usize].alive = false;
        while let Some(g) = stack.pop() {
            visible.push(g);
            for s in 0..k {
                let r = ridge_of(&facets[g as usize].vertices, k, s);
                let pair = *ridges.get(&r).ok_or(Broken)?;
                let other = if pair[0] == g { pair[1] } else { pair[0] };
                let o = facets.get_mut(other as usize).ok_or(Broken)?;
                if o.alive && distance(o, &p, k) > tolerance {
                    o.alive = false;
                    stack.push(other);
                }
            }
        }
        let first_new = facets.len() as u32;
        let mut orphans: Vec<u32> = Vec::new();
        for &g in &visible {
            for s in 0..k {
                let r = ridge_of(&facets[g as usize].vertices, k, s);
                let Some(&pair) = ridges.get(&r) else {
                    continue;
                };
                let other = if pair[0] == g { pair[1] } else { pair[0] };
                if facets.get(other as usize).ok_or(Broken)?.alive {
                    let mut v = r;
                    v[k - 1] = apex;
                    let nf = make_facet(points, v, k, &interior, factorial)?;
                    let id = facets.len() as u32;
                    ridges.insert(r, [other, id]);
                    for s2 in 0..k {
                        let r2 = ridge_of(&nf.vertices, k, s2);
                        if r2 != r {
                            link(&mut ridges, r2, id)?;
                        }
                    }
                    facets.push(nf);
                } else {
                    // Between two visible facets: gone with them.
                    ridges.remove(&r);
                }
            }
            orphans.append(&mut facets[g as usize].outside);
        }
        // The cone's ridges through the apex (no earlier ridge has it) were linked twice,
        // once by each of the two new facets that share them.
        let end = facets.len() as u32;
        for r in orphans {
            if r != apex {
                let q = points[r as usize];
                assign(&mut facets, first_new..end, r, &q, k, tolerance);
            }
        }
        pending.extend(first_new..facets.len() as u32);
    }
    let mut vertices: Vec<usize> = Vec::new();
    let out: Vec<Facet> = facets
        .iter()
        .filter(|f| f.alive)
        .map(|f| {
            let v: Vec<usize> = f.vertices[..k].iter().map(|&i| i as usize).collect();
            vertices.extend(&v);
            let mut normal = Vector6::zeros();
            normal.as_mut_slice()[..k].copy_from_slice(&f.normal[..k]);
            Facet {
                vertices: v,
                normal,
                offset: f.offset,
                area: f.area,
            }
        })
        .collect();
    vertices.sort_unstable();
    vertices.dedup();
    Ok((out, vertices))
}

/// Puts point `i` in the outside set of the facet among `candidates` it lies farthest above
/// (by more than the tolerance); a point above none is inside the hull and dropped.
fn assign(
    facets: &mut [Work],
    candidates: std::ops::Range<u32>,
    i: u32,
    p: &Coords,
    k: usize,
    tolerance: f64,
) {
    let mut best = (u32::MAX, tolerance);
    for f in candidates {
        let d = distance(&facets[f as usize], p, k);
        if d > best.1 {
            best = (f, d);
        }
    }
    if best.0 != u32::MAX {
        facets[best.0 as usize].outside.push(i);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: &[f64]) -> Vector6<f64> {
        let mut out = Vector6::zeros();
        out.as_mut_slice()[..x.len()].copy_from_slice(x);
        out
    }

    #[test]
    fn a_cube_has_its_eight_corners_as_vertices_and_unit_volume() {
        let mut pts = Vec::new();
        for i in 0..8 {
            pts.push(v(&[
                (i & 1) as f64,
                ((i >> 1) & 1) as f64,
                ((i >> 2) & 1) as f64,
            ]));
        }
        pts.push(v(&[0.5, 0.5, 0.5]));
        pts.push(v(&[0.5, 0.5, 1.0]));
        let h = convex_hull(&pts).unwrap();
        assert_eq!(h.rank, 3);
        assert_eq!(h.vertices, (0..8).collect::<Vec<_>>());
        assert!((h.volume() - 1.0).abs() < 1e-12, "{}", h.volume());
        // Triangulated faces: 6 squares of 2 triangles.
        assert_eq!(h.facets.len(), 12);
    }

    #[test]
    fn the_six_dimensional_cross_polytope_has_volume_two_to_the_six_over_six_factorial() {
        let mut pts = Vec::new();
        for k in 0..6 {
            for s in [-1.0, 1.0] {
                let mut p = Vector6::zeros();
                p[k] = s;
                pts.push(p);
            }
        }
        let h = convex_hull(&pts).unwrap();
        assert_eq!(h.rank, 6);
        assert_eq!(h.facets.len(), 64);
        assert!((h.volume() - 64.0 / 720.0).abs() < 1e-12);
        // Every facet is at distance 1/√6 from the centre.
        for f in &h.facets {
            assert!((f.offset - 1.0 / 6f64.sqrt()).abs() < 1e-12);
        }
    }

    #[test]
    fn points_on_a_plane_in_six_dimensions_make_a_rank_two_hull() {
        let pts: Vec<_> = (0..20)
            .map(|i| {
                let t = i as f64 * 0.7;
                v(&[t.cos(), t.sin(), 0.0, 0.0, 2.0 * t.cos(), 0.0])
            })
            .collect();
        let h = convex_hull(&pts).unwrap();
        assert_eq!(h.rank, 2);
        assert!(h.vertices.len() >= 3);
    }

    #[test]
    fn one_repeated_point_has_rank_zero() {
        let h = convex_hull(&[v(&[1.0, 2.0]); 4]).unwrap();
        assert_eq!(h.rank, 0);
        assert_eq!(h.volume(), 0.0);
    }
}
