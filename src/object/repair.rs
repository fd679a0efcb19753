//! Validation and repair: welding, degenerate and duplicate triangles, consistent outward
//! winding, open and non-manifold edges.

use super::mesh::TriangleMesh;
use nalgebra::Point3;
use serde::Serialize;
use std::collections::{HashMap, VecDeque};

/// What [`repair`] found and changed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct RepairReport {
    /// Vertices merged into an equal one (within 1e-9 of the bounding-box diagonal).
    pub merged_vertices: usize,
    /// Vertices no triangle refers to, dropped.
    pub unused_vertices: usize,
    /// Triangles of (near) zero area, dropped.
    pub degenerate_triangles: usize,
    /// Triangles repeating another's vertices, dropped.
    pub duplicate_triangles: usize,
    /// Triangles flipped to agree with their neighbours' winding.
    pub flipped_triangles: usize,
    /// Connected components turned inside out so that their normals face outward.
    pub inverted_components: usize,
    /// Edges with one triangle: the mesh is open there.
    pub open_edges: usize,
    /// Edges with more than two triangles.
    pub non_manifold_edges: usize,
    /// Connected components (through shared edges).
    pub components: usize,
    /// Components whose triangles cannot be oriented consistently (Möbius-like).
    pub non_orientable_components: usize,
}

impl RepairReport {
    /// Closed, manifold and consistently oriented: signed distance and inside tests apply.
    /// A mesh without triangles is not watertight: it encloses nothing.
    pub fn watertight(&self) -> bool {
        self.components > 0
            && self.open_edges == 0
            && self.non_manifold_edges == 0
            && self.non_orientable_components == 0
    }
}

/// The weld grid's cell (1e-9 × the bounding-box diagonal) and the smallest doubled area a
/// kept triangle has (2e-14 × diagonal²), shared by [`repair`] and [`keeps_a_triangle`].
fn tolerances(mesh: &TriangleMesh) -> (f64, f64) {
    let diagonal = mesh.diagonal();
    (
        (1e-9 * diagonal).max(f64::MIN_POSITIVE),
        2e-14 * diagonal.powi(2),
    )
}

/// Whether [`repair`] leaves at least one triangle: some triangle has an area above the
/// threshold and corners that welding keeps apart. Cheap for any usable mesh (the first such
/// triangle answers); only a mesh where no triangle is clearly kept is repaired to decide.
pub fn keeps_a_triangle(mesh: &TriangleMesh) -> bool {
    let (cell, min_doubled_area) = tolerances(mesh);
    // Welding merges points of one grid cell only, so points farther apart than a cell's
    // diagonal are never merged; it moves each point by less than that diagonal, which changes
    // a doubled area by less than `4 · apart · diagonal`.
    let apart = 2.0 * cell * 3f64.sqrt();
    let min_kept = min_doubled_area + 4.0 * apart * mesh.diagonal();
    let clearly_kept = (0..mesh.triangles.len()).any(|t| {
        let [a, b, c] = mesh.corners(t);
        (b - a).norm() > apart
            && (c - b).norm() > apart
            && (a - c).norm() > apart
            && mesh.doubled_area_normal(t).norm() > min_kept
    });
    clearly_kept || !repair(mesh).0.triangles.is_empty()
}

/// Repairs a mesh:
///
/// 1. welds vertices that fall in the same cell of a grid of 1e-9 × the bounding-box diagonal
///    (exact duplicates always do; STL files repeat every vertex per triangle) and drops unused
///    vertices;
/// 2. drops triangles with a repeated vertex or an area below 1e-14 × diagonal², and triangles
///    repeating another's three vertices;
/// 3. orients each connected component consistently by a breadth-first walk across its
///    manifold edges (a neighbour that runs a shared edge in the same direction is flipped);
/// 4. turns a component inside out when its signed volume about its centroid,
///    `Σ (a − c)·((b − c) × (d − c)) / 6`, is negative, so that normals face outward (for an
///    open component this is the best guess: it makes most normals face away from its middle);
/// 5. counts open (one triangle) and non-manifold (more than two) edges.
pub fn repair(mesh: &TriangleMesh) -> (TriangleMesh, RepairReport) {
    let mut report = RepairReport::default();
    let (cell, min_doubled_area) = tolerances(mesh);
    let key = |p: &Point3<f64>| {
        [
            (p.x / cell).round() as i64,
            (p.y / cell).round() as i64,
            (p.z / cell).round() as i64,
        ]
    };
    // 1. Weld: each vertex maps to the first vertex of its cell.
    let mut first: HashMap<[i64; 3], u32> = HashMap::with_capacity(mesh.vertices.len());
    let weld: Vec<u32> = mesh
        .vertices
        .iter()
        .enumerate()
        .map(|(i, p)| *first.entry(key(p)).or_insert(i as u32))
        .collect();
    report.merged_vertices = mesh.vertices.len() - first.len();
    // 2. Degenerate and duplicate triangles.
    let mut seen = HashMap::with_capacity(mesh.triangles.len());
    let mut triangles = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let w = t.map(|i| weld[i as usize]);
        if w[0] == w[1] || w[1] == w[2] || w[0] == w[2] {
            report.degenerate_triangles += 1;
            continue;
        }
        let [a, b, c] = w.map(|i| mesh.vertices[i as usize]);
        if (b - a).cross(&(c - a)).norm() <= min_doubled_area {
            report.degenerate_triangles += 1;
            continue;
        }
        let mut sorted = w;
        sorted.sort_unstable();
        if seen.insert(sorted, ()).is_some() {
            report.duplicate_triangles += 1;
            continue;
        }
        triangles.push(w);
    }
    // Compact the vertices to the used ones.
    let mut index = vec![u32::MAX; mesh.vertices.len()];
    let mut vertices = Vec::new();
    for t in &mut triangles {
        for i in t.iter_mut() {
            if index[*i as usize] == u32::MAX {
                index[*i as usize] = vertices.len() as u32;
                vertices.push(mesh.vertices[*i as usize]);
            }
            *i = index[*i as usize];
        }
    }
    report.unused_vertices = first.len() - vertices.len();
    let mut out = TriangleMesh {
        vertices,
        triangles,
    };
    orient(&mut out, &mut report);
    (out, report)
}

/// Steps 3–5 of [`repair`].
fn orient(mesh: &mut TriangleMesh, report: &mut RepairReport) {
    let n = mesh.triangles.len();
    let mut edges: HashMap<(u32, u32), Vec<usize>> = HashMap::with_capacity(3 * n / 2);
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push(t);
        }
    }
    report.open_edges = edges.values().filter(|f| f.len() == 1).count();
    report.non_manifold_edges = edges.values().filter(|f| f.len() > 2).count();
    // Whether triangle t runs the directed edge a→b.
    let runs =
        |tri: &[u32; 3], a: u32, b: u32| (0..3).any(|k| tri[k] == a && tri[(k + 1) % 3] == b);
    let mut component = vec![usize::MAX; n];
    let mut queue = VecDeque::new();
    for start in 0..n {
        if component[start] != usize::MAX {
            continue;
        }
        let id = report.components;
        report.components += 1;
        component[start] = id;
        queue.push_back(start);
        let mut members = vec![start];
        let mut orientable = true;
        while let Some(t) = queue.pop_front() {
            let tri = mesh.triangles[t];
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let faces = &edges[&(a.min(b), a.max(b))];
                if faces.len() != 2 {
                    continue;
                }
                let u = if faces[0] == t { faces[1] } else { faces[0] };
                // Consistent neighbours run the shared edge the other way.
                let same_direction = runs(&mesh.triangles[u], a, b);
                if component[u] == usize::MAX {
                    if same_direction {
                        mesh.triangles[u].swap(1, 2);
                        report.flipped_triangles += 1;
                    }
                    component[u] = id;
                    members.push(u);
                    queue.push_back(u);
                } else if same_direction {
                    orientable = false;
                }
            }
        }
        if !orientable {
            report.non_orientable_components += 1;
        }
        // Outward: positive signed volume about the component's centroid.
        let mut centroid = nalgebra::Vector3::zeros();
        for &t in &members {
            for &i in &mesh.triangles[t] {
                centroid += mesh.vertices[i as usize].coords;
            }
        }
        let c = Point3::from(centroid / (3 * members.len()) as f64);
        let volume: f64 = members
            .iter()
            .map(|&t| {
                let [a, b, d] = mesh.corners(t);
                (a - c).dot(&(b - c).cross(&(d - c)))
            })
            .sum();
        if volume < 0.0 {
            for &t in &members {
                mesh.triangles[t].swap(1, 2);
            }
            report.inverted_components += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube as 12 triangles, outward.
    pub fn cube() -> TriangleMesh {
        let v = (0..8)
            .map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let triangles = vec![
            [0, 2, 1],
            [1, 2, 3],
            [4, 5, 6],
            [5, 7, 6],
            [0, 1, 4],
            [1, 5, 4],
            [2, 6, 3],
            [3, 6, 7],
            [0, 4, 2],
            [2, 4, 6],
            [1, 3, 5],
            [3, 7, 5],
        ];
        TriangleMesh {
            vertices: v,
            triangles,
        }
    }

    #[test]
    fn clean_cube_needs_no_repair() {
        let (m, r) = repair(&cube());
        assert_eq!(m.triangles.len(), 12);
        assert!(r.watertight());
        assert_eq!(
            (r.flipped_triangles, r.inverted_components, r.components),
            (0, 0, 1)
        );
    }

    #[test]
    fn flipped_faces_and_inside_out_meshes_are_turned_outward() {
        let mut m = cube();
        m.triangles[3].swap(0, 1);
        m.triangles[7].swap(1, 2);
        let (fixed, r) = repair(&m);
        assert_eq!((r.flipped_triangles, r.inverted_components), (2, 0));
        assert!(r.watertight());
        let (again, _) = repair(&cube());
        for t in 0..12 {
            assert!((fixed.face_normal(t) - again.face_normal(t)).norm() < 1e-12);
        }
        // Every triangle inside out: one component inverted.
        let mut inside_out = cube();
        inside_out.triangles.iter_mut().for_each(|t| t.swap(1, 2));
        let (_, r) = repair(&inside_out);
        assert_eq!(r.inverted_components, 1);
    }

    #[test]
    fn open_and_non_manifold_edges_are_counted() {
        let mut open = cube();
        open.triangles.truncate(10);
        let (_, r) = repair(&open);
        assert_eq!(r.open_edges, 4);
        assert!(!r.watertight());
        let mut fin = cube();
        fin.vertices.push(Point3::new(0.5, 0.5, 2.0));
        fin.triangles.push([4, 5, 8]);
        let (_, r) = repair(&fin);
        assert_eq!(r.non_manifold_edges, 1);
    }

    #[test]
    fn duplicates_and_degenerates_are_dropped() {
        let mut m = cube();
        // An STL-like copy of every vertex per triangle, a repeated triangle and a sliver.
        let mut soup = TriangleMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        for t in 0..m.triangles.len() {
            let base = soup.vertices.len() as u32;
            soup.vertices.extend(m.corners(t));
            soup.triangles.push([base, base + 1, base + 2]);
        }
        soup.triangles.push(soup.triangles[0]);
        m = soup;
        m.vertices.push(Point3::new(0.0, 0.5, 0.0));
        m.triangles.push([0, 1, 36]);
        let (fixed, r) = repair(&m);
        assert_eq!(fixed.vertices.len(), 8);
        assert_eq!(fixed.triangles.len(), 12);
        assert_eq!((r.duplicate_triangles, r.degenerate_triangles), (1, 1));
        assert!(r.watertight());
    }
}
