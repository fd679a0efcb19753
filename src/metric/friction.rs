//! Friction sets: the linearised pyramid (edge and facet forms) and the exact Coulomb cone.

use super::contact::ContactFrame;
use nalgebra::Vector3;

/// Largest accepted number of pyramid sides: beyond it the pyramid is closer to the cone than the
/// solvers' tolerances, so the exact cone is the better model.
pub const MAX_PYRAMID_SIDES: usize = 1024;

/// The model of each contact's friction set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrictionModel {
    /// The paper's linearised friction pyramid with `sides` ≥ 3 edges, inscribed in the Coulomb
    /// cone (its edges lie on the cone).
    Pyramid {
        /// Number of edges (and facets) m.
        sides: usize,
    },
    /// The exact Coulomb cone `‖f_t‖ ≤ μ f_n`, a second-order cone.
    Cone,
}

impl Default for FrictionModel {
    /// The paper's choice: an 8-sided pyramid.
    fn default() -> Self {
        FrictionModel::Pyramid { sides: 8 }
    }
}

/// The edges of the inscribed friction pyramid,
/// `e_k = n + μ (cos θ_k t1 + sin θ_k t2)`, `θ_k = 2πk/m`, `k = 0..m−1`.
///
/// Every edge has unit normal component (`n·e_k = 1`), so a force written in edge form
/// `f = Σ λ_k e_k` (λ ≥ 0) has normal force `f_n = Σ λ_k`. With μ = 0 all edges coincide with `n`.
pub fn pyramid_edges(frame: &ContactFrame, friction: f64, sides: usize) -> Vec<Vector3<f64>> {
    (0..sides)
        .map(|k| {
            let theta = std::f64::consts::TAU * k as f64 / sides as f64;
            frame.normal + (frame.t1 * theta.cos() + frame.t2 * theta.sin()) * friction
        })
        .collect()
}

/// The inward facet normals of the pyramid with the given edges (in order around the normal):
/// `g_k = e_k × e_{k+1}`, so that `f` is in the pyramid iff `g_k·f ≥ 0` for every k.
///
/// Requires μ > 0 (with μ = 0 the pyramid is the ray along `n` and has no facets).
pub fn pyramid_facet_normals(edges: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    let m = edges.len();
    (0..m)
        .map(|k| edges[k].cross(&edges[(k + 1) % m]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::metric::contact::default_tangent;

    fn frame(n: Vector3<f64>) -> ContactFrame {
        let t1 = default_tangent(&n);
        ContactFrame {
            normal: n,
            t1,
            t2: n.cross(&t1),
        }
    }

    #[test]
    fn edges_lie_on_the_coulomb_cone() {
        let f = frame(Vector3::new(0.0, 0.6, -0.8));
        for e in pyramid_edges(&f, 0.7, 8) {
            let fn_ = e.dot(&f.normal);
            let ft = (e - f.normal * fn_).norm();
            assert!((fn_ - 1.0).abs() < 1e-14);
            assert!((ft - 0.7).abs() < 1e-14);
        }
    }

    #[test]
    fn facets_contain_the_normal_and_touch_neighbouring_edges() {
        let f = frame(Vector3::new(1.0, 0.0, 0.0));
        let edges = pyramid_edges(&f, 0.5, 6);
        let facets = pyramid_facet_normals(&edges);
        for (k, g) in facets.iter().enumerate() {
            assert!(g.dot(&f.normal) > 0.0, "normal must be strictly inside");
            assert!(g.dot(&edges[k]).abs() < 1e-14);
            assert!(g.dot(&edges[(k + 1) % 6]).abs() < 1e-14);
            // The other edges are strictly inside this facet's half-space.
            for (i, e) in edges.iter().enumerate() {
                if i != k && i != (k + 1) % 6 {
                    assert!(g.dot(e) > 0.0);
                }
            }
        }
    }
}
