//! Ferrari–Canny's ε: the radius of the largest ball about the origin inside a grasp wrench
//! space, exactly from its convex hull.
//!
//! - **L1** (the total normal force is at most 1): the space is `conv{w_jk}` of every contact's
//!   primitive wrenches ([`super::contact_wrenches`]).
//! - **L∞** (each contact's normal force is at most 1): the Minkowski sum
//!   `⊕_j conv({0} ∪ {w_jk})`, built contact by contact, keeping only the vertices of each
//!   partial sum's hull (a sum's vertices are sums of vertices).
//!
//! With the hull `{x : n_f·x ≤ b_f}` of rank 6 and the origin strictly inside, `ε = min_f b_f`
//! (the facets' distances from the origin). A hull of rank below 6 (two contacts, coplanar
//! frictionless contacts) or one without the origin inside (no force closure) gives ε = 0 with
//! the reason. Since `L1 ⊆ L∞`, `ε_1 ≤ ε_∞`.

use super::hull::{convex_hull, Hull};
use super::wrench_space::{contact_wrenches, TorqueReference};
use crate::metric::{MetricError, Problem};
use nalgebra::Vector6;

/// Which grasp wrench space.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WrenchNorm {
    /// Total normal force at most 1.
    L1,
    /// Each contact's normal force at most 1.
    LInf,
}

/// Most combinations `Π_j (m_j + 1)` of the contacts' wrenches (each contact's `m_j` edges or
/// none) whose Minkowski sum the L∞ space is built from: beyond it the sum is too large to
/// build exactly. Its facets grow fast with the contacts: measured, 3 contacts with 8-sided
/// pyramids (729 combinations) make 52 000 facets (1.3 s), 4 contacts (6 561 combinations)
/// 367 000 (7 s); so 4 or more contacts with 8-sided pyramids (3 contacts with up to
/// 9-sided ones, 4 with 4-sided ones) are refused before any work, with an error that says so.
pub const MAX_LINF_COMBINATIONS: usize = 1_000;

/// Most points whose hull one L∞ step computes (a partial sum's vertices times a contact's
/// wrenches plus one).
pub const MAX_LINF_CANDIDATES: usize = 6_000;

/// ε of one grasp wrench space.
#[derive(Debug, Clone, PartialEq)]
pub struct Epsilon {
    /// ε (0 when the origin is not strictly inside a 6-D space).
    pub value: f64,
    /// Why ε is 0, when it is.
    pub reason: Option<String>,
    /// The rank of the space (6 for a full-dimensional one).
    pub rank: usize,
    /// The hull's facets.
    pub facets: usize,
    /// The hull's vertices.
    pub vertices: usize,
    /// The unit outward normal `u` of the facet nearest the origin (scaled torques), for a
    /// space of rank 6: when ε > 0 the wrench direction the grasp resists least; when the
    /// origin is outside, a direction along which no contact wrench has a positive component
    /// (`u·w ≤ 0` for every `w` of the space).
    pub weakest_direction: Option<Vector6<f64>>,
    /// The 6-D volume of the space (scaled torques).
    pub volume: f64,
}

fn hull_error(e: super::hull::HullError) -> MetricError {
    MetricError::invalid("contacts", e.to_string())
}

/// The grasp wrench space's hull for `norm` (see the module's documentation).
pub(super) fn wrench_space_hull(
    wrenches: &[Vec<Vector6<f64>>],
    norm: WrenchNorm,
) -> Result<(Hull, Vec<Vector6<f64>>), MetricError> {
    match norm {
        WrenchNorm::L1 => {
            let points: Vec<Vector6<f64>> = wrenches.iter().flatten().copied().collect();
            Ok((convex_hull(&points).map_err(hull_error)?, points))
        }
        WrenchNorm::LInf => {
            let combinations = wrenches
                .iter()
                .map(|w| (w.len() + 1) as f64)
                .product::<f64>();
            if combinations > MAX_LINF_COMBINATIONS as f64 {
                return Err(MetricError::invalid(
                    "contacts",
                    format!(
                        "the L∞ grasp wrench space of {} contacts is the Minkowski sum of {combinations:.3e} combinations of their wrenches, more than {MAX_LINF_COMBINATIONS} (3 contacts with 8-sided pyramids): use epsilon-l1, or fewer pyramid sides (metric.pyramid_sides)",
                        wrenches.len()
                    ),
                ));
            }
            let mut sum = vec![Vector6::zeros()];
            for (j, w) in wrenches.iter().enumerate() {
                let candidates = sum.len() * (w.len() + 1);
                if candidates > MAX_LINF_CANDIDATES {
                    return Err(MetricError::invalid(
                        "contacts",
                        format!(
                            "the L∞ grasp wrench space of {} contacts has more than {MAX_LINF_CANDIDATES} candidate vertices at contact {j}: use epsilon-l1, or fewer pyramid sides (metric.pyramid_sides)",
                            wrenches.len()
                        ),
                    ));
                }
                let mut next = Vec::with_capacity(candidates);
                for v in &sum {
                    next.push(*v);
                    next.extend(w.iter().map(|x| v + x));
                }
                let hull = convex_hull(&next).map_err(hull_error)?;
                sum = hull.vertices.iter().map(|&i| next[i]).collect();
            }
            Ok((convex_hull(&sum).map_err(hull_error)?, sum))
        }
    }
}

/// ε of the grasp wrench space of `problem`'s contacts under `norm`, torques about
/// `reference` (see the module's documentation).
pub fn epsilon(
    problem: &Problem,
    reference: &TorqueReference,
    norm: WrenchNorm,
) -> Result<Epsilon, MetricError> {
    let wrenches = contact_wrenches(problem, reference);
    let (hull, _) = wrench_space_hull(&wrenches, norm)?;
    let mut out = Epsilon {
        value: 0.0,
        reason: None,
        rank: hull.rank,
        facets: hull.facets.len(),
        vertices: hull.vertices.len(),
        weakest_direction: None,
        volume: if hull.rank == 6 { hull.volume() } else { 0.0 },
    };
    if hull.rank < 6 {
        out.reason = Some(format!(
            "the grasp wrench space spans {} of the 6 wrench dimensions: the contacts cannot resist every wrench",
            hull.rank
        ));
        return Ok(out);
    }
    let origin = hull.local(&Vector6::zeros());
    let nearest = hull
        .facets
        .iter()
        .map(|f| (f, f.offset - f.normal.dot(&origin)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((f, _)) = nearest {
        out.weakest_direction = Some(hull.basis * f.normal);
    }
    match nearest {
        Some((_, d)) if d > hull.tolerance => out.value = d,
        _ => {
            out.reason = Some(
                "the origin is not inside the grasp wrench space: the contacts cannot resist every wrench (no force closure)"
                    .to_string(),
            );
        }
    }
    Ok(out)
}
