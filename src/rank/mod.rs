//! Rankings of grasps by a metric and how far two rankings agree.
//!
//! [`ranks`] gives each grasp its rank under a metric (1 = the best, larger values better;
//! ties share the mean of their positions; grasps without a value rank after all others, tied).
//! [`kendall_tau`] is Kendall's τ_b between two metrics' values, computed in `O(n log n)`
//! (Knight 1966); [`largest_moves`] lists the grasps whose rank differs most.

mod kendall;
mod ranking;

pub use kendall::kendall_tau;
pub use ranking::{largest_moves, ranks, Move};
