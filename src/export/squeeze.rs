//! Moving a grasp's contacts along their normals: the joint step that squeezes the object (or
//! opens the hand away from it).

use crate::grasp::{Scene, SceneContact};
use crate::hand::JointKind;
use nalgebra::{DMatrix, DVector};

/// The hand's qpos with every hinge and slide moved by [`squeeze_step`] (`distance` m into the
/// object, negative: away), each clipped to its joint's range.
pub fn squeezed_qpos(scene: &Scene, contacts: &[SceneContact], distance: f64) -> Vec<f64> {
    let hand = &scene.world.hand;
    let step = squeeze_step(scene, contacts, distance);
    let mut qpos = scene.state.qpos.clone();
    for joint in &hand.joints {
        if matches!(joint.kind, JointKind::Hinge | JointKind::Slide) {
            let q = qpos[joint.qpos_address] + step[joint.dof_address];
            qpos[joint.qpos_address] = joint.range.map_or(q, |[lo, hi]| q.clamp(lo, hi));
        }
    }
    qpos
}

/// The damping λ (m) of the least-squares step: contacts the fingers cannot move along their
/// normals (a singular Jacobian) get no huge joint step.
pub const SQUEEZE_DAMPING: f64 = 1e-3;

/// The joint step (one value per degree of freedom, in the hand's qpos units) that moves every
/// contact `distance` metres along its normal into the object (negative: away from it):
/// `Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ δx`, the damped least-squares solution, with `J` the stacked
/// contact-point Jacobians over the hinge and slide joints (a ball or free joint, such as a
/// floating base, does not move) at the scene's pose, `δx_i = distance · n_i` and
/// λ = [`SQUEEZE_DAMPING`].
pub fn squeeze_step(scene: &Scene, contacts: &[SceneContact], distance: f64) -> Vec<f64> {
    let hand = &scene.world.hand;
    let nv = hand.nv;
    if contacts.is_empty() || distance == 0.0 {
        return vec![0.0; nv];
    }
    let movable: Vec<bool> = {
        let mut m = vec![false; nv];
        for j in &hand.joints {
            if matches!(j.kind, JointKind::Hinge | JointKind::Slide) {
                m[j.dof_address] = true;
            }
        }
        m
    };
    let to_hand = scene.base_pose.inverse();
    let mut jacobian = DMatrix::zeros(3 * contacts.len(), nv);
    let mut target = DVector::zeros(3 * contacts.len());
    let mut rows: [Vec<f64>; 3] = Default::default();
    for (k, c) in contacts.iter().enumerate() {
        let point = (to_hand * nalgebra::Point3::from(c.point)).coords;
        let normal = to_hand.rotation * c.normal;
        scene.state.point_jacobian(hand, c.body, &point, &mut rows);
        for (axis, row) in rows.iter().enumerate() {
            for (dof, &v) in row.iter().enumerate() {
                if movable[dof] {
                    jacobian[(3 * k + axis, dof)] = v;
                }
            }
            target[3 * k + axis] = distance * normal[axis];
        }
    }
    let damped = &jacobian * jacobian.transpose()
        + DMatrix::identity(3 * contacts.len(), 3 * contacts.len())
            * (SQUEEZE_DAMPING * SQUEEZE_DAMPING);
    // J Jᵀ + λ² I is symmetric positive definite.
    let y = damped
        .cholesky()
        .map(|c| c.solve(&target))
        .unwrap_or_else(|| DVector::zeros(3 * contacts.len()));
    (jacobian.transpose() * y).iter().copied().collect()
}
