//! DexGraspNet's grasps: an `.npy` list of dicts (one file per object), each with `qpos`, a dict
//! of the hand's pose by name, and `scale`, the object mesh's scale:
//!
//! - `WRJTx`, `WRJTy`, `WRJTz`: the root's (palm's) position (m) in the object's frame;
//! - `WRJRx`, `WRJRy`, `WRJRz`: its rotation as Euler angles about the fixed x, y, z axes
//!   ([`super::shadow::euler_xyz`]);
//! - `robot0:FFJ3` … `robot0:THJ0`: the 22 joint values (rad), mapped onto the hand file as
//!   [`super::shadow`] says.
//!
//! The object sits at the scene's origin, unrotated, scaled by `scale`. Other fields (`energy`,
//! ...) are read past.

use super::shadow::{euler_xyz, ShadowMapping, DEXGRASPNET_JOINTS};
use super::{field, key, npy, numbers, DatasetError, DatasetGrasp};
use crate::hand::HandModel;
use nalgebra::{Isometry3, Translation3, Vector3};
use std::path::Path;

use super::pickle::{ArrayData, PyValue};

/// The root pose's names: translation, then rotation.
pub const POSE_NAMES: [&str; 6] = ["WRJTx", "WRJTy", "WRJTz", "WRJRx", "WRJRy", "WRJRz"];

/// Reads a DexGraspNet file's grasps for `hand`.
pub fn read(path: &Path, hand: &HandModel) -> Result<Vec<DatasetGrasp>, DatasetError> {
    let mapping = ShadowMapping::new(hand).map_err(|e| DatasetError::file(path, e))?;
    let array = npy::read_npy(path)?;
    if array.shape.len() != 1 {
        return Err(DatasetError::file(
            path,
            format!(
                "holds an array of shape {:?}: DexGraspNet's is a list (1-D) of dicts",
                array.shape
            ),
        ));
    }
    let ArrayData::Objects(items) = array.data else {
        unreachable!("read_npy returns object arrays")
    };
    items
        .iter()
        .enumerate()
        .map(|(k, item)| {
            let at = |what: &str| format!("grasp {k}{what}");
            let number = |value: &PyValue, name: &str| -> Result<f64, DatasetError> {
                match numbers(value) {
                    Ok((shape, v)) if shape.is_empty() => Ok(v[0]),
                    Ok((shape, _)) => Err(DatasetError::at(
                        path,
                        at(&format!(": {name}")),
                        format!("is an array of shape {shape:?}, not one number"),
                    )),
                    Err(e) => Err(DatasetError::at(path, at(&format!(": {name}")), e)),
                }
            };
            let qpos = field(item, "qpos").map_err(|e| DatasetError::at(path, at(""), e))?;
            let value = |name: &str| -> Result<f64, DatasetError> {
                let v = field(qpos, name).map_err(|e| DatasetError::at(path, at(": qpos"), e))?;
                number(v, &format!("qpos.{name}"))
            };
            let pose: Vec<f64> = POSE_NAMES
                .iter()
                .map(|n| value(n))
                .collect::<Result<_, _>>()?;
            let joints: Vec<f64> = DEXGRASPNET_JOINTS
                .iter()
                .map(|(n, _)| value(n))
                .collect::<Result<_, _>>()?;
            let scale_value =
                field(item, "scale").map_err(|e| DatasetError::at(path, at(""), e))?;
            let scale = number(scale_value, "scale")?;
            if scale <= 0.0 {
                return Err(DatasetError::at(
                    path,
                    at(": scale"),
                    format!("is {scale}: an object scale must be > 0"),
                ));
            }
            let root = Isometry3::from_parts(
                Translation3::from(Vector3::new(pose[0], pose[1], pose[2])),
                euler_xyz(pose[3], pose[4], pose[5]),
            );
            let (named, base_pose) = mapping.to_hand(hand, &joints, root);
            Ok(DatasetGrasp {
                base_pose,
                joints: named.into_iter().collect(),
                object_scale: scale,
                object_pose: Isometry3::identity(),
            })
        })
        .collect()
}

/// The `.npy` bytes of `grasps` of `hand` in DexGraspNet's format; the object must sit at the
/// origin, unrotated, as DexGraspNet places it.
pub fn write(hand: &HandModel, grasps: &[DatasetGrasp]) -> Result<Vec<u8>, String> {
    let mapping = ShadowMapping::new(hand)?;
    let mut items = Vec::new();
    for (k, grasp) in grasps.iter().enumerate() {
        let object_pose = &grasp.object_pose;
        if object_pose.translation.vector.norm() > 0.0 || object_pose.rotation.angle() > 0.0 {
            return Err(format!(
                "grasp {k}: DexGraspNet's object sits at the origin, unrotated; this grasp's object_pose is not the identity"
            ));
        }
        let qpos = grasp.qpos(hand).map_err(|e| format!("grasp {k}: {e}"))?;
        let (values, root) = mapping.from_hand(hand, &qpos, grasp.base_pose);
        let (rx, ry, rz) = root.rotation.euler_angles();
        let t = root.translation.vector;
        let mut q = Vec::new();
        for (name, v) in POSE_NAMES.iter().zip([t.x, t.y, t.z, rx, ry, rz]) {
            q.push((key(name), PyValue::Float(v)));
        }
        for ((name, _), v) in DEXGRASPNET_JOINTS.iter().zip(values) {
            q.push((key(name), PyValue::Float(v)));
        }
        items.push(PyValue::Dict(vec![
            (key("qpos"), PyValue::Dict(q)),
            (key("scale"), PyValue::Float(grasp.object_scale)),
        ]));
    }
    let n = items.len();
    Ok(npy::npy_bytes(&[n], items))
}
