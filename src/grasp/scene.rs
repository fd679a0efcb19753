//! A hand posed around an object: a shared [`World`] and the pose of the hand in it (base pose,
//! joint values and their forward kinematics).

use super::file::{resolve, GraspFile};
use super::world::World;
use super::GraspError;
use crate::hand::{load_hand_with, HandError, HandState, JointKind, Packages};
use nalgebra::{Isometry3, Vector3};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

/// A posed grasp's scene: the world (shared, read-only) and the hand's pose. Points and
/// normals are in the scene frame unless named otherwise. Cloning one is cheap (the world is
/// shared), so a search chain owns its own.
#[derive(Clone)]
pub struct Scene {
    /// The hand, the object and its pose.
    pub world: Arc<World>,
    /// The hand's joint values and kinematics (in the hand file's world frame).
    pub state: HandState,
    /// The hand file's world frame → scene.
    pub base_pose: Isometry3<f64>,
    /// Things the user should know about the pose (joint values outside their ranges).
    pub warnings: Vec<String>,
}

impl Scene {
    /// The scene of a grasp file read from `grasp_path`; `hand` and `object` replace the file's.
    /// A URDF hand's `package://` paths are resolved through `ROS_PACKAGE_PATH`.
    pub fn load(
        grasp_path: &Path,
        grasp: &GraspFile,
        hand: Option<&Path>,
        object: Option<&Path>,
    ) -> Result<Scene, GraspError> {
        Scene::load_with(grasp_path, grasp, hand, object, &Packages::from_env())
    }

    /// [`Scene::load`] with a URDF hand's `package://` paths resolved by `packages`.
    pub fn load_with(
        grasp_path: &Path,
        grasp: &GraspFile,
        hand: Option<&Path>,
        object: Option<&Path>,
        packages: &Packages,
    ) -> Result<Scene, GraspError> {
        let in_file = |e: GraspError| e.in_file(grasp_path);
        let named = |field: &str, value: &str| {
            let path = resolve(grasp_path, value);
            if value.is_empty() || !path.is_file() {
                return Err(GraspError::invalid(
                    field,
                    format!(
                        "`{value}` ({}) is not a file: paths are relative to the grasp file",
                        path.display()
                    ),
                )
                .in_file(grasp_path));
            }
            Ok(path)
        };
        let hand_path = match hand {
            Some(h) => h.to_path_buf(),
            None => named("hand", &grasp.hand)?,
        };
        let object_path = match object {
            Some(o) => o.to_path_buf(),
            None => named("object", &grasp.object)?,
        };
        let world = World::from_hand(
            load_hand_with(&hand_path, packages)?,
            hand_path,
            &object_path,
            grasp.object_scale,
            grasp.object_pose.isometry("object_pose").map_err(in_file)?,
        )?;
        let mut scene = Scene::new(Arc::new(world));
        scene.base_pose = grasp.base_pose.isometry("base_pose").map_err(in_file)?;
        scene.set_joints(&grasp.joints).map_err(in_file)?;
        Ok(scene)
    }

    /// The hand at its reference pose in `world`, its base at the scene's origin.
    pub fn new(world: Arc<World>) -> Scene {
        let state = HandState::new(&world.hand);
        Scene {
            world,
            state,
            base_pose: Isometry3::identity(),
            warnings: Vec::new(),
        }
    }

    /// Sets joint values by name (MuJoCo qpos values; the others keep their reference values)
    /// and recomputes the kinematics. Unknown names and ball or free joints are errors; values
    /// outside a joint's range are used with a warning.
    pub fn set_joints(&mut self, joints: &BTreeMap<String, f64>) -> Result<(), GraspError> {
        let hand = &self.world.hand;
        self.state.qpos = hand.reference_qpos();
        for (name, &value) in joints {
            let warning = self.state.set_joint(hand, name, value).map_err(|e| {
                let reason = match e {
                    HandError::JointValue { reason, .. } => reason.to_string(),
                    _ => format!(
                        "{} has no joint of this name",
                        self.world.hand_path.display()
                    ),
                };
                GraspError::invalid(&format!("joints.{name}"), reason)
            })?;
            self.warnings.extend(warning);
        }
        self.state.forward(hand);
        Ok(())
    }

    /// Sets the pose: the base and every position value (after a fit), with the kinematics.
    pub fn set_pose(&mut self, base_pose: Isometry3<f64>, qpos: &[f64]) {
        self.base_pose = base_pose;
        self.state.qpos.copy_from_slice(qpos);
        self.state.forward(&self.world.hand);
    }

    /// The hinge and slide values by name (for writing a grasp file).
    pub fn joint_values(&self) -> BTreeMap<String, f64> {
        self.world
            .hand
            .joints
            .iter()
            .filter(|j| matches!(j.kind, JointKind::Hinge | JointKind::Slide))
            .filter_map(|j| Some((j.name.clone()?, self.state.qpos[j.qpos_address])))
            .collect()
    }

    /// The object's centre of mass in the scene.
    pub fn center_of_mass_in_scene(&self) -> Vector3<f64> {
        self.world.center_of_mass_in_scene()
    }

    /// The warnings of the world and of the pose.
    pub fn all_warnings(&self) -> impl Iterator<Item = &String> {
        self.world.warnings.iter().chain(&self.warnings)
    }
}
