//! The volume of a grasp wrench space (GraspIt!'s "volume" quality): the 6-D volume of the
//! convex hull of the contacts' primitive wrenches ([`super::contact_wrenches`]), torques
//! scaled as for ε; 0 for a space of rank below 6.

use super::epsilon::{wrench_space_hull, WrenchNorm};
use super::wrench_space::{contact_wrenches, TorqueReference};
use crate::metric::{MetricError, Problem};

/// The volume of a grasp wrench space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GwsVolume {
    /// The 6-D volume (N⁶ with scaled torques).
    pub value: f64,
    /// The rank of the space (the volume is 0 below 6).
    pub rank: usize,
}

/// The volume of the L1 or L∞ grasp wrench space of `problem`'s contacts.
pub fn gws_volume(
    problem: &Problem,
    reference: &TorqueReference,
    norm: WrenchNorm,
) -> Result<GwsVolume, MetricError> {
    let (hull, _) = wrench_space_hull(&contact_wrenches(problem, reference), norm)?;
    Ok(GwsVolume {
        value: if hull.rank == 6 { hull.volume() } else { 0.0 },
        rank: hull.rank,
    })
}
