//! DexGraspBench's input: an `.npy` dict, one grasp per file, with
//!
//! - `obj_path` (str): the object (DexGraspBench expects a folder processed by its MeshProcess
//!   tool; written here as the grasp's object file, to replace where needed),
//! - `obj_scale` (float) and `obj_pose` (7 numbers: position, quaternion `w, x, y, z`),
//! - `pregrasp_qpos`, `grasp_qpos`, `squeeze_qpos`: `[7 + n]` vectors of the hand file's root
//!   pose and its `n` hinge and slide values in qpos order ([`super::pose_vector_joints`]): the
//!   hand opened before the grasp, the grasp, and the grasp squeezed, which the benchmark's
//!   servos track in turn.
//!
//! Older files split the root pose off into `grasp_pose` (7 numbers) with `grasp_qpos` the `n`
//! joint values; both are read.

use super::pickle::PyValue;
use super::{array, field, key, npy, numbers, pose7, pose7_of, pose_vector_joints};
use super::{DatasetError, DatasetGrasp};
use crate::hand::HandModel;
use nalgebra::Isometry3;
use std::path::Path;

/// Reads a DexGraspBench file's grasp (`grasp_qpos`) for `hand`.
pub fn read(path: &Path, hand: &HandModel) -> Result<DatasetGrasp, DatasetError> {
    let names = pose_vector_joints(hand).map_err(|e| DatasetError::file(path, e))?;
    let item = npy::read_npy_item(path)?;
    let at = |f: &str, e: String| DatasetError::at(path, f, e);
    let vector = |name: &str| {
        field(&item, name)
            .and_then(numbers)
            .map_err(|e| at(name, e))
    };
    let (shape, qpos) = vector("grasp_qpos")?;
    let n = names.len();
    let (base, joints) = match (shape.as_slice(), item.get("grasp_pose")) {
        ([len], _) if *len == 7 + n => (qpos[..7].to_vec(), qpos[7..].to_vec()),
        ([len], Some(_)) if *len == n => {
            let (pose_shape, pose) = vector("grasp_pose")?;
            if pose_shape != [7] {
                return Err(at("grasp_pose", format!("has shape {pose_shape:?}, not [7]")));
            }
            (pose, qpos)
        }
        _ => {
            return Err(at(
                "grasp_qpos",
                format!(
                    "has shape {shape:?}: it must be [{}]: 7 pose numbers (x, y, z, qw, qx, qy, qz) and the hand's {n} joints ({}, ...)",
                    7 + n,
                    names.first().map(String::as_str).unwrap_or("")
                ),
            ))
        }
    };
    let base_pose = pose7(&base).map_err(|e| at("grasp_qpos", e))?;
    let (scale_shape, scale) = vector("obj_scale")?;
    if scale.len() != 1 || scale[0] <= 0.0 {
        return Err(at(
            "obj_scale",
            format!("must be one number > 0 (shape {scale_shape:?})"),
        ));
    }
    let (pose_shape, pose) = vector("obj_pose")?;
    if pose.len() != 7 {
        return Err(at("obj_pose", format!("has shape {pose_shape:?}, not [7]")));
    }
    Ok(DatasetGrasp {
        base_pose,
        joints: names.into_iter().zip(joints).collect(),
        object_scale: scale[0],
        object_pose: pose7(&pose).map_err(|e| at("obj_pose", e))?,
    })
}

/// The hand poses of one DexGraspBench grasp: qpos vectors of the hand file (by qpos address).
pub struct BenchPoses<'a> {
    /// Before the grasp.
    pub pregrasp: &'a [f64],
    /// The grasp.
    pub grasp: &'a [f64],
    /// The grasp squeezed.
    pub squeeze: &'a [f64],
}

/// The `.npy` bytes of one grasp in DexGraspBench's format.
pub fn write(
    hand: &HandModel,
    poses: &BenchPoses,
    base_pose: &Isometry3<f64>,
    object_path: &str,
    object_scale: f64,
    object_pose: &Isometry3<f64>,
) -> Result<Vec<u8>, String> {
    let names = pose_vector_joints(hand)?;
    let vector = |qpos: &[f64]| {
        let mut v = pose7_of(base_pose).to_vec();
        v.extend(
            names
                .iter()
                .map(|n| qpos[hand.joints[hand.joint(n).expect("a hand joint")].qpos_address]),
        );
        array(vec![v.len()], v)
    };
    let item = PyValue::Dict(vec![
        (key("obj_path"), PyValue::Str(object_path.into())),
        (key("obj_scale"), PyValue::Float(object_scale)),
        (
            key("obj_pose"),
            array(vec![7], pose7_of(object_pose).to_vec()),
        ),
        (key("pregrasp_qpos"), vector(poses.pregrasp)),
        (key("grasp_qpos"), vector(poses.grasp)),
        (key("squeeze_qpos"), vector(poses.squeeze)),
    ]);
    Ok(npy::npy_bytes(&[], vec![item]))
}
