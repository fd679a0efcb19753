//! Ranking with diversity: the best grasps by Q, two grasps closer than a pose distance counting
//! once.
//!
//! Two grasps are **the same** when their palms (the body the digits branch from, in the scene)
//! are within `position` of each other and turned by less than `rotation`, and their hinge and
//! slide values are within `joints` (Euclidean distance over all of them). Ranking sorts by Q
//! (descending), ties by candidate id (ascending), and keeps each grasp that is not the same as
//! one kept before it, up to the number asked for.

use nalgebra::Isometry3;

/// The pose distance under which two grasps are the same (see the module's documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diversity {
    /// Palm positions (m).
    pub position: f64,
    /// Palm orientations (rad).
    pub rotation: f64,
    /// Joint values (Euclidean, rad or m).
    pub joints: f64,
}

impl Default for Diversity {
    /// 1 cm, 15°, 0.5 rad.
    fn default() -> Self {
        Diversity {
            position: 0.01,
            rotation: 15f64.to_radians(),
            joints: 0.5,
        }
    }
}

/// What ranking needs of a grasp.
pub trait Ranked {
    /// Q (higher is better).
    fn quality(&self) -> f64;
    /// The candidate id (unique, deterministic).
    fn id(&self) -> u64;
    /// The palm's pose in the scene.
    fn palm(&self) -> &Isometry3<f64>;
    /// The hinge and slide values.
    fn joints(&self) -> &[f64];
}

impl Diversity {
    /// Whether two grasps are the same.
    pub fn same(&self, a: &impl Ranked, b: &impl Ranked) -> bool {
        let (pa, pb) = (a.palm(), b.palm());
        let near = (pa.translation.vector - pb.translation.vector).norm() < self.position;
        let turned = pa.rotation.angle_to(&pb.rotation) < self.rotation;
        let joints = a
            .joints()
            .iter()
            .zip(b.joints())
            .map(|(x, y)| (x - y) * (x - y))
            .sum::<f64>()
            .sqrt()
            < self.joints;
        near && turned && joints
    }
}

/// The order of ranking: Q descending, then id ascending.
pub fn rank_order(a: &impl Ranked, b: &impl Ranked) -> std::cmp::Ordering {
    b.quality()
        .total_cmp(&a.quality())
        .then(a.id().cmp(&b.id()))
}

/// The best `top` grasps, no two the same (see the module's documentation).
pub fn select<T: Ranked>(mut grasps: Vec<T>, top: usize, diversity: &Diversity) -> Vec<T> {
    grasps.sort_by(rank_order);
    let mut kept: Vec<T> = Vec::with_capacity(top.min(grasps.len()));
    for g in grasps {
        if kept.len() == top {
            break;
        }
        if !kept.iter().any(|k| diversity.same(k, &g)) {
            kept.push(g);
        }
    }
    kept
}
