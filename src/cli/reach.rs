//! What each actuator reaches at the reference pose, for `hand info`: the digits it acts on
//! and every joint's torque range, from each actuator's non-zero moments (time and memory
//! linear in the model for joint motors and fixed tendons: a hand of 20,000 joints and
//! actuators needs no 20,000² table).

use std::collections::HashSet;
use tendongrasp::hand::digits::branch_names;
use tendongrasp::hand::{constant_moment, HandModel, HandState};

/// The digits of each actuator and the torque range of each degree of freedom.
pub struct Reach {
    /// Per actuator, the digits (by name) its moment vector reaches, in joint order.
    pub digits: Vec<Vec<String>>,
    /// Per degree of freedom, `Σ_a moment_a · [lo_a, hi_a]` (interval sums) over the actuators
    /// with force limits ([`tendongrasp::hand::Actuator::force_limits`]).
    pub torque_ranges: Vec<[f64; 2]>,
}

impl Reach {
    /// The reach of `model`'s actuators at `state`'s pose.
    pub fn new(model: &HandModel, state: &HandState) -> Self {
        let joint_digit = joint_digits(model);
        let mut dof_joint = vec![0; model.nv];
        for (j, joint) in model.joints.iter().enumerate() {
            dof_joint[joint.dof_address..joint.dof_address + joint.kind.nv()].fill(j);
        }
        let mut dense = vec![0.0; model.nv];
        let mut torque_ranges = vec![[0.0, 0.0]; model.nv];
        let digits = model
            .actuators
            .iter()
            .enumerate()
            .map(|(a, actuator)| {
                let mut entries = constant_moment(model, a).unwrap_or_else(|| {
                    state.actuator_moment(model, a, &mut dense);
                    dense.iter().copied().enumerate().collect()
                });
                // One entry per degree of freedom, in order.
                entries.sort_by_key(|e| e.0);
                entries.dedup_by(|next, kept| {
                    let same = next.0 == kept.0;
                    if same {
                        kept.1 += next.1;
                    }
                    same
                });
                entries.retain(|e| e.1 != 0.0);
                if let Some([lo, hi]) = actuator.force_limits() {
                    for &(dof, m) in &entries {
                        let (x, y) = (m * lo, m * hi);
                        torque_ranges[dof][0] += x.min(y);
                        torque_ranges[dof][1] += x.max(y);
                    }
                }
                let mut seen = HashSet::new();
                entries
                    .iter()
                    .map(|&(dof, _)| &joint_digit[dof_joint[dof]])
                    .filter(|d| seen.insert(*d))
                    .cloned()
                    .collect()
            })
            .collect();
        Reach {
            digits,
            torque_ranges,
        }
    }
}

/// Each joint's digit: the chain its body hangs on ([`branch_names`]), `(base chain)` above
/// the first branch.
fn joint_digits(model: &HandModel) -> Vec<String> {
    let names = branch_names(model);
    model
        .joints
        .iter()
        .map(|j| {
            names[j.body]
                .clone()
                .unwrap_or_else(|| "(base chain)".into())
        })
        .collect()
}
