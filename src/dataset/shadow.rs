//! DexGraspNet's Shadow hand (OpenAI's model: joints `robot0:FFJ3` … `robot0:THJ0`, root body
//! `robot0:palm`) on a hand file.
//!
//! A hand file with the dataset's own joint names takes its values as they are. Otherwise the
//! Shadow Robot names of the Menagerie and bundled hands are used, each finger's joints counted
//! from 1 instead of 0:
//!
//! | DexGraspNet | hand file |
//! |---|---|
//! | `robot0:FFJ3`, `FFJ2`, `FFJ1`, `FFJ0` (and MF, RF) | `rh_FFJ4`, `rh_FFJ3`, `rh_FFJ2`, `rh_FFJ1` |
//! | `robot0:LFJ4` … `robot0:LFJ0` | `rh_LFJ5` … `rh_LFJ1` |
//! | `robot0:THJ4` … `robot0:THJ0` | `rh_THJ5` … `rh_THJ1` |
//! | root body `robot0:palm` (the pose `WRJT`, `WRJR`) | body `rh_palm` |
//!
//! A joint's value keeps its sign where the two models turn it about the same axis and changes
//! sign where they turn it about opposite ones (the OpenAI model's `FFJ3` and `MFJ3` turn about
//! +y of the palm, Shadow's `FFJ4` and `MFJ4` about −y): the sign is computed from the axes,
//! both in their palm's frame at the zero pose, and axes more than 8° from parallel are an error
//! (the models differ there). The hand file's other joints (the wrist, which DexGraspNet's model
//! does not have) keep their reference values, and `base_pose` puts `rh_palm` where the dataset
//! puts its palm.

use crate::hand::{HandModel, HandState};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// DexGraspNet's joints in its order, each with its axis in the palm frame at the zero pose
/// (from its `shadow_hand_wrist_free.xml`: the thumb base is turned 45° about +y).
pub const DEXGRASPNET_JOINTS: [(&str, [f64; 3]); 22] = {
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const X: [f64; 3] = [1.0, 0.0, 0.0];
    const S: f64 = std::f64::consts::FRAC_1_SQRT_2;
    [
        ("robot0:FFJ3", Y),
        ("robot0:FFJ2", X),
        ("robot0:FFJ1", X),
        ("robot0:FFJ0", X),
        ("robot0:MFJ3", Y),
        ("robot0:MFJ2", X),
        ("robot0:MFJ1", X),
        ("robot0:MFJ0", X),
        ("robot0:RFJ3", Y),
        ("robot0:RFJ2", X),
        ("robot0:RFJ1", X),
        ("robot0:RFJ0", X),
        ("robot0:LFJ4", [0.570977, 0.0, 0.820966]),
        ("robot0:LFJ3", Y),
        ("robot0:LFJ2", X),
        ("robot0:LFJ1", X),
        ("robot0:LFJ0", X),
        ("robot0:THJ4", [-S, 0.0, -S]),
        ("robot0:THJ3", [S, 0.0, -S]),
        ("robot0:THJ2", [S, 0.0, -S]),
        ("robot0:THJ1", Y),
        ("robot0:THJ0", Y),
    ]
};

/// Axes closer to parallel than this (cos 8°) match.
const PARALLEL: f64 = 0.99;

/// The Shadow Robot name of a DexGraspNet joint (`robot0:FFJ3` → `rh_FFJ4`).
pub fn shadow_name(dataset: &str) -> String {
    let short = dataset.trim_start_matches("robot0:");
    let (finger, number) = short.split_at(short.len() - 1);
    let n: u32 = number
        .parse()
        .expect("DexGraspNet joint names end in a digit");
    format!("rh_{finger}{}", n + 1)
}

/// How DexGraspNet's joints map onto a hand file.
#[derive(Debug, Clone)]
pub struct ShadowMapping {
    /// `(hand joint index, sign)` per DexGraspNet joint, in its order.
    pub joints: Vec<(usize, f64)>,
    /// The hand body whose frame is DexGraspNet's root frame (its palm).
    pub root: usize,
}

impl ShadowMapping {
    /// The mapping onto `hand`: the dataset's names, or the Shadow Robot names (module docs).
    pub fn new(hand: &HandModel) -> Result<ShadowMapping, String> {
        let own = DEXGRASPNET_JOINTS
            .iter()
            .all(|(n, _)| hand.joint(n).is_some());
        let (name, root_name): (fn(&str) -> String, &str) = if own {
            (str::to_string, "robot0:palm")
        } else {
            (shadow_name, "rh_palm")
        };
        let missing: Vec<String> = DEXGRASPNET_JOINTS
            .iter()
            .map(|(n, _)| name(n))
            .filter(|n| hand.joint(n).is_none())
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "the hand has neither DexGraspNet's Shadow joints (robot0:FFJ3, ...) nor the Shadow Robot names they map to: {} missing",
                missing.join(", ")
            ));
        }
        let root = hand
            .body(root_name)
            .ok_or_else(|| format!("the hand has no body `{root_name}`, DexGraspNet's root"))?;
        let state = HandState::new(hand);
        let palm = state.body_quat[root];
        let mut joints = Vec::new();
        for (dataset, axis) in DEXGRASPNET_JOINTS {
            let target = name(dataset);
            let j = hand.joint(&target).expect("checked above");
            let joint = &hand.joints[j];
            let ours = palm.inverse() * (state.body_quat[joint.body] * joint.axis);
            let dot = ours.dot(&Vector3::from(axis));
            if dot.abs() < PARALLEL {
                return Err(format!(
                    "joint {target} turns about [{:.3}, {:.3}, {:.3}] in {root_name}'s frame, DexGraspNet's {dataset} about {axis:?}: the models differ there",
                    ours.x, ours.y, ours.z
                ));
            }
            joints.push((j, dot.signum()));
        }
        Ok(ShadowMapping { joints, root })
    }

    /// The root's pose in the hand file's frame with these joint values set.
    fn root_in_file(&self, hand: &HandModel, values: &[f64]) -> Isometry3<f64> {
        let mut state = HandState::new(hand);
        for (&(j, sign), &v) in self.joints.iter().zip(values) {
            state.qpos[hand.joints[j].qpos_address] = sign * v;
        }
        state.forward(hand);
        Isometry3::from_parts(
            Translation3::from(state.body_pos[self.root]),
            state.body_quat[self.root],
        )
    }

    /// The hand file's joint values and base pose of DexGraspNet joint values (in its order)
    /// and root pose.
    pub fn to_hand(
        &self,
        hand: &HandModel,
        values: &[f64],
        root: Isometry3<f64>,
    ) -> (Vec<(String, f64)>, Isometry3<f64>) {
        let joints = self
            .joints
            .iter()
            .zip(values)
            .map(|(&(j, sign), &v)| {
                (
                    hand.joints[j]
                        .name
                        .clone()
                        .expect("mapped joints are named"),
                    sign * v,
                )
            })
            .collect();
        (joints, root * self.root_in_file(hand, values).inverse())
    }

    /// DexGraspNet joint values (its order) and root pose of the hand file's joint values
    /// (by qpos address) and base pose.
    pub fn from_hand(
        &self,
        hand: &HandModel,
        qpos: &[f64],
        base_pose: Isometry3<f64>,
    ) -> (Vec<f64>, Isometry3<f64>) {
        let values: Vec<f64> = self
            .joints
            .iter()
            .map(|&(j, sign)| sign * qpos[hand.joints[j].qpos_address])
            .collect();
        let mut state = HandState::new(hand);
        state.qpos.copy_from_slice(qpos);
        state.forward(hand);
        let root = Isometry3::from_parts(
            Translation3::from(state.body_pos[self.root]),
            state.body_quat[self.root],
        );
        (values, base_pose * root)
    }
}

/// DexGraspNet's rotation of `WRJRx`, `WRJRy`, `WRJRz`: Euler angles about the fixed x, y, z
/// axes, `R = Rz(rz) Ry(ry) Rx(rx)` (transforms3d's `euler2mat`, axes `sxyz`).
pub fn euler_xyz(rx: f64, ry: f64, rz: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(rx, ry, rz)
}
