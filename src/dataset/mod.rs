//! Grasp datasets in and out: DexGraspNet ([`dexgraspnet`]), BODex ([`bodex`]) and
//! DexGraspBench ([`dexgraspbench`]), all NumPy `.npy` files of pickled objects ([`npy`],
//! [`pickle`]).
//!
//! A dataset grasp is a hand pose (its root's pose and joint values) and the object's scale and
//! pose; [`DatasetGrasp`] holds it for a hand file: `base_pose` maps the hand file's world
//! frame into the scene (the grasp file's `base_pose`), `joints` are the hand file's joint
//! values by name.

pub mod bodex;
pub mod dexgraspbench;
pub mod dexgraspnet;
pub mod npy;
pub mod pickle;
pub mod shadow;

use crate::grasp::{relative_path, GraspFile, Pose};
use crate::hand::{HandModel, JointKind};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use pickle::{ArrayData, PyValue};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One grasp of a dataset, for a hand file.
#[derive(Debug, Clone, PartialEq)]
pub struct DatasetGrasp {
    /// The hand file's world frame → scene.
    pub base_pose: Isometry3<f64>,
    /// The hand file's joint values by name (qpos).
    pub joints: BTreeMap<String, f64>,
    /// The object mesh's scale.
    pub object_scale: f64,
    /// The object's frame → scene.
    pub object_pose: Isometry3<f64>,
}

impl DatasetGrasp {
    /// The hand's qpos of this grasp: its joint values, the others at their reference (an
    /// error names a joint the hand does not have).
    pub fn qpos(&self, hand: &HandModel) -> Result<Vec<f64>, String> {
        let mut qpos = hand.reference_qpos();
        for (name, &v) in &self.joints {
            let j = hand
                .joint(name)
                .ok_or_else(|| format!("the hand has no joint `{name}`"))?;
            qpos[hand.joints[j].qpos_address] = v;
        }
        Ok(qpos)
    }

    /// The grasp file of this grasp for `hand` and `object`, its paths relative to `out`.
    pub fn grasp_file(&self, hand: &Path, object: &Path, out: &Path) -> GraspFile {
        GraspFile {
            hand: relative_path(hand, out),
            object: relative_path(object, out),
            object_scale: self.object_scale,
            object_pose: Pose::from_isometry(&self.object_pose),
            base_pose: Pose::from_isometry(&self.base_pose),
            joints: self.joints.clone(),
            contacts: None,
            metric: None,
            task: None,
            scores: None,
            rank: None,
            grasp_type: None,
        }
    }
}

/// The three dataset formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// DexGraspNet: a list of dicts with `qpos` by joint name and `scale`.
    DexGraspNet,
    /// BODex: a dict with `robot_pose` `[..., 7 + n]`, `obj_scale`, `obj_pose`.
    Bodex,
    /// DexGraspBench: a dict with `grasp_qpos` `[7 + n]`, `obj_scale`, `obj_pose`.
    DexGraspBench,
}

/// Reads the grasps of a dataset file for `hand`.
pub fn read(
    format: Format,
    path: &Path,
    hand: &HandModel,
) -> Result<Vec<DatasetGrasp>, DatasetError> {
    match format {
        Format::DexGraspNet => dexgraspnet::read(path, hand),
        Format::Bodex => bodex::read(path, hand),
        Format::DexGraspBench => dexgraspbench::read(path, hand).map(|g| vec![g]),
    }
}

/// Why a dataset file cannot be read or written.
#[derive(Debug, thiserror::Error)]
#[error("{}: {}{message}", file.display(), at.as_ref().map(|a| format!("{a}: ")).unwrap_or_default())]
pub struct DatasetError {
    /// The file.
    pub file: PathBuf,
    /// Where in it (`grasp 3`, `robot_pose`, ...), when known.
    pub at: Option<String>,
    /// What is wrong and what to do.
    pub message: String,
}

impl DatasetError {
    /// An error about the whole file.
    pub fn file(path: &Path, message: impl Into<String>) -> Self {
        DatasetError {
            file: path.to_path_buf(),
            at: None,
            message: message.into(),
        }
    }

    /// An error at a place in the file.
    pub fn at(path: &Path, at: impl Into<String>, message: impl Into<String>) -> Self {
        DatasetError {
            file: path.to_path_buf(),
            at: Some(at.into()),
            message: message.into(),
        }
    }
}

/// A numeric value: a NumPy array, a list of numbers or one number, as its shape and its
/// values (C order); every value must be finite (the error names the first that is not, by
/// its index).
pub(crate) fn numbers(value: &PyValue) -> Result<(Vec<usize>, Vec<f64>), String> {
    let (shape, values) = match value {
        PyValue::Array(a) => match &a.data {
            ArrayData::Numbers(v) => (a.shape.clone(), v.clone()),
            ArrayData::Objects(_) => {
                return Err(format!("is an array of dtype {}, not of numbers", a.dtype))
            }
        },
        PyValue::Float(x) => (Vec::new(), vec![*x]),
        PyValue::Int(i) => (Vec::new(), vec![*i as f64]),
        PyValue::List(items) => {
            let v = items
                .iter()
                .map(|i| match i {
                    PyValue::Float(x) => Ok(*x),
                    PyValue::Int(n) => Ok(*n as f64),
                    other => Err(format!("is a list holding {}, not numbers", other.kind())),
                })
                .collect::<Result<Vec<_>, _>>()?;
            (vec![v.len()], v)
        }
        other => return Err(format!("is {}, not numbers", other.kind())),
    };
    if let Some(k) = values.iter().position(|x| !x.is_finite()) {
        return Err(format!(
            "element {} is {}: every number must be finite",
            multi_index(&shape, k),
            values[k]
        ));
    }
    Ok((shape, values))
}

/// Flat index `k` of an array of `shape` as `[i, j, ...]`.
pub(crate) fn multi_index(shape: &[usize], mut k: usize) -> String {
    if shape.is_empty() {
        return "[]".into();
    }
    let mut index = vec![0; shape.len()];
    for (i, &d) in shape.iter().enumerate().rev() {
        index[i] = k % d.max(1);
        k /= d.max(1);
    }
    format!("{index:?}")
}

/// A dict's field `key`, or an error naming it.
pub(crate) fn field<'a>(value: &'a PyValue, key: &str) -> Result<&'a PyValue, String> {
    match value {
        PyValue::Dict(_) => value
            .get(key)
            .ok_or_else(|| format!("has no field `{key}`")),
        other => Err(format!("is {}, not a dict", other.kind())),
    }
}

/// The hand's hinge and slide joints in qpos order, by name: the `n` joint values of a
/// `[7 + n]` pose vector (BODex, DexGraspBench). A hand with a ball or free joint, or an
/// unnamed joint, has no such vector.
pub fn pose_vector_joints(hand: &HandModel) -> Result<Vec<String>, String> {
    let mut joints: Vec<&crate::hand::Joint> = hand.joints.iter().collect();
    joints.sort_by_key(|j| j.qpos_address);
    joints
        .into_iter()
        .map(|j| match (j.kind, &j.name) {
            (JointKind::Hinge | JointKind::Slide, Some(n)) => Ok(n.clone()),
            (JointKind::Hinge | JointKind::Slide, None) => {
                Err("the hand has an unnamed joint: a pose vector's joint values are matched by name".into())
            }
            _ => Err(format!(
                "the hand has a {:?} joint `{}`: a [7 + n] pose vector holds hinge and slide values only",
                j.kind,
                j.name.as_deref().unwrap_or("")
            )),
        })
        .collect()
}

/// The pose of 7 numbers `[x, y, z, qw, qx, qy, qz]`; the quaternion must be unit length
/// within 1e-6 (after the f32 rounding some datasets store, 1e-6 holds for a unit quaternion).
pub(crate) fn pose7(v: &[f64]) -> Result<Isometry3<f64>, String> {
    let q = Quaternion::new(v[3], v[4], v[5], v[6]);
    if (q.norm() - 1.0).abs() > 1e-6 {
        return Err(format!(
            "the quaternion [{}, {}, {}, {}] (w, x, y, z) has length {}, not 1",
            v[3],
            v[4],
            v[5],
            v[6],
            q.norm()
        ));
    }
    Ok(Isometry3::from_parts(
        Translation3::from(Vector3::new(v[0], v[1], v[2])),
        UnitQuaternion::from_quaternion(q),
    ))
}

/// `[x, y, z, qw, qx, qy, qz]` of a pose (w ≥ 0).
pub(crate) fn pose7_of(pose: &Isometry3<f64>) -> [f64; 7] {
    let p = Pose::from_isometry(pose);
    [
        p.position[0],
        p.position[1],
        p.position[2],
        p.quaternion[0],
        p.quaternion[1],
        p.quaternion[2],
        p.quaternion[3],
    ]
}

/// A float64 NumPy array of `shape`.
pub(crate) fn array(shape: Vec<usize>, values: Vec<f64>) -> PyValue {
    PyValue::Array(pickle::NdArray {
        shape,
        dtype: "<f8".into(),
        data: ArrayData::Numbers(values),
    })
}

/// A str key.
pub(crate) fn key(k: &str) -> PyValue {
    PyValue::Str(k.into())
}
