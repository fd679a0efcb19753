//! BODex's grasps: an `.npy` dict (one file per object) whose `robot_pose` is an array
//! `[..., 7 + n]`: the hand file's root pose (position, quaternion `w, x, y, z`) and its `n`
//! hinge and slide values in the hand file's qpos order ([`super::pose_vector_joints`]). BODex
//! writes `[batch, grasps, stages, 7 + n]` with the stages pregrasp, grasp, squeeze: with three
//! or more axes the second-last one is the stage and the grasp is stage 1; a 2-D array is one
//! grasp per row. `obj_scale` and `obj_pose` (7 numbers) are the object's, the first of each
//! when they are arrays (as DexGraspBench's converter reads them).

use super::{array, field, key, npy, numbers, pose7, pose7_of, pose_vector_joints};
use super::{DatasetError, DatasetGrasp};
use crate::hand::HandModel;
use std::path::Path;

/// The stage of BODex's stage axis that is the grasp.
pub const GRASP_STAGE: usize = 1;

/// Reads a BODex file's grasps for `hand`.
pub fn read(path: &Path, hand: &HandModel) -> Result<Vec<DatasetGrasp>, DatasetError> {
    let names = pose_vector_joints(hand).map_err(|e| DatasetError::file(path, e))?;
    let item = npy::read_npy_item(path)?;
    let at = |f: &str, e: String| DatasetError::at(path, f, e);
    let (shape, values) = field(&item, "robot_pose")
        .and_then(numbers)
        .map_err(|e| at("robot_pose", e))?;
    let width = 7 + names.len();
    if shape.last() != Some(&width) || shape.len() < 2 {
        return Err(at(
            "robot_pose",
            format!(
                "has shape {shape:?}: it must be [..., {width}] with at least 2 axes: 7 pose numbers (x, y, z, qw, qx, qy, qz) and the hand's {} joints ({}, ...)",
                names.len(),
                names.first().map(String::as_str).unwrap_or("")
            ),
        ));
    }
    let rows: Vec<usize> = if shape.len() == 2 {
        (0..shape[0]).collect()
    } else {
        let stages = shape[shape.len() - 2];
        if stages <= GRASP_STAGE {
            return Err(at(
                "robot_pose",
                format!("has shape {shape:?}: its stage axis (second-last) has {stages} stages, without the grasp (stage {GRASP_STAGE})"),
            ));
        }
        let outer: usize = shape[..shape.len() - 2].iter().product();
        (0..outer).map(|o| o * stages + GRASP_STAGE).collect()
    };
    let (_, scales) = field(&item, "obj_scale")
        .and_then(numbers)
        .map_err(|e| at("obj_scale", e))?;
    let scale = *scales
        .first()
        .ok_or_else(|| at("obj_scale", "is empty".into()))?;
    if scale <= 0.0 {
        return Err(at("obj_scale", format!("is {scale}: a scale must be > 0")));
    }
    let (pose_shape, poses) = field(&item, "obj_pose")
        .and_then(numbers)
        .map_err(|e| at("obj_pose", e))?;
    if pose_shape.last() != Some(&7) {
        return Err(at(
            "obj_pose",
            format!("has shape {pose_shape:?}: it must be [..., 7] (x, y, z, qw, qx, qy, qz)"),
        ));
    }
    let object_pose = pose7(&poses[..7]).map_err(|e| at("obj_pose", e))?;
    rows.into_iter()
        .map(|r| {
            let row = &values[r * width..(r + 1) * width];
            let base_pose = pose7(row).map_err(|e| at(&format!("robot_pose row {r}"), e))?;
            Ok(DatasetGrasp {
                base_pose,
                joints: names
                    .iter()
                    .cloned()
                    .zip(row[7..].iter().copied())
                    .collect(),
                object_scale: scale,
                object_pose,
            })
        })
        .collect()
}

/// The `.npy` bytes of `grasps` of `hand`, all of one object (the same scale and pose), in
/// BODex's format, `robot_pose` `[grasps, 7 + n]`.
pub fn write(hand: &HandModel, grasps: &[DatasetGrasp]) -> Result<Vec<u8>, String> {
    let names = pose_vector_joints(hand)?;
    let first = grasps.first().ok_or("no grasps to write")?;
    let (object_scale, object_pose) = (first.object_scale, &first.object_pose);
    let mut values = Vec::new();
    for (k, grasp) in grasps.iter().enumerate() {
        if grasp.object_scale != object_scale || grasp.object_pose != *object_pose {
            return Err(format!(
                "grasp {k} holds the object at another scale or pose than grasp 0: a BODex file is one object's"
            ));
        }
        let qpos = grasp.qpos(hand).map_err(|e| format!("grasp {k}: {e}"))?;
        values.extend(pose7_of(&grasp.base_pose));
        values.extend(
            names
                .iter()
                .map(|n| qpos[hand.joints[hand.joint(n).expect("a hand joint")].qpos_address]),
        );
    }
    let item = super::pickle::PyValue::Dict(vec![
        (
            key("robot_pose"),
            array(vec![grasps.len(), 7 + names.len()], values),
        ),
        (key("obj_scale"), array(vec![1], vec![object_scale])),
        (
            key("obj_pose"),
            array(vec![1, 7], pose7_of(object_pose).to_vec()),
        ),
    ]);
    Ok(npy::npy_bytes(&[], vec![item]))
}
