//! A hand posed around an object: the loaded models, their poses in the scene, the hand's joint
//! values and forward kinematics.

use super::file::{resolve, GraspFile};
use super::GraspError;
use crate::hand::{load_hand, HandError, HandModel, HandState, JointKind};
use crate::object::{load_mesh, repair, MassProperties, ObjectShape};
use nalgebra::{Isometry3, Point3, Vector3};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A posed grasp's scene. Points and normals are in the scene frame unless named otherwise.
pub struct Scene {
    /// The hand.
    pub hand: HandModel,
    /// Its file.
    pub hand_path: PathBuf,
    /// The hand's joint values and kinematics (in the hand file's world frame).
    pub state: HandState,
    /// The hand file's world frame → scene.
    pub base_pose: Isometry3<f64>,
    /// The object, in its own frame.
    pub object: ObjectShape,
    /// Its file.
    pub object_path: PathBuf,
    /// The object's centre of mass in its own frame (uniform density; the area centroid of an
    /// open mesh), the origin of task torques.
    pub center_of_mass: Point3<f64>,
    /// The object's frame → scene.
    pub object_pose: Isometry3<f64>,
    /// Things the user should know (joint values outside their ranges, an open mesh).
    pub warnings: Vec<String>,
}

impl Scene {
    /// The scene of a grasp file read from `grasp_path`; `hand` and `object` replace the file's.
    pub fn load(
        grasp_path: &Path,
        grasp: &GraspFile,
        hand: Option<&Path>,
        object: Option<&Path>,
    ) -> Result<Scene, GraspError> {
        let in_file = |e: GraspError| e.in_file(grasp_path);
        let hand_path = hand.map_or_else(|| resolve(grasp_path, &grasp.hand), Path::to_path_buf);
        let object_path =
            object.map_or_else(|| resolve(grasp_path, &grasp.object), Path::to_path_buf);
        let model = load_hand(&hand_path)?;
        let mut scene = Self::from_parts(
            model,
            hand_path,
            &object_path,
            grasp.object_scale,
            grasp.object_pose.isometry("object_pose").map_err(in_file)?,
            grasp.base_pose.isometry("base_pose").map_err(in_file)?,
        )?;
        scene.set_joints(&grasp.joints).map_err(in_file)?;
        Ok(scene)
    }

    /// A scene from a loaded hand and an object file, the hand at its reference pose.
    pub fn from_parts(
        hand: HandModel,
        hand_path: PathBuf,
        object_path: &Path,
        object_scale: f64,
        object_pose: Isometry3<f64>,
        base_pose: Isometry3<f64>,
    ) -> Result<Scene, GraspError> {
        let loaded = load_mesh(object_path, object_scale)?;
        let (mesh, report) = repair(&loaded.mesh);
        let mut warnings = loaded.warnings;
        let center_of_mass = if report.watertight() {
            MassProperties::with_density(&mesh, &report, 1.0)?.center_of_mass
        } else {
            warnings.push(format!(
                "{}: the mesh is not watertight: penetration is measured against its surface only, and torques are about its area centroid",
                object_path.display()
            ));
            area_centroid(&mesh)
        };
        let object = ObjectShape::new(mesh, report.watertight())?;
        let state = HandState::new(&hand);
        Ok(Scene {
            hand,
            hand_path,
            state,
            base_pose,
            object,
            object_path: object_path.to_path_buf(),
            center_of_mass,
            object_pose,
            warnings,
        })
    }

    /// Sets joint values by name (MuJoCo qpos values; the others keep their reference values)
    /// and recomputes the kinematics. Unknown names and ball or free joints are errors; values
    /// outside a joint's range are used with a warning.
    pub fn set_joints(&mut self, joints: &BTreeMap<String, f64>) -> Result<(), GraspError> {
        self.state.qpos = self.hand.reference_qpos();
        for (name, &value) in joints {
            let warning = self.state.set_joint(&self.hand, name, value).map_err(|e| {
                let reason = match e {
                    HandError::JointValue { reason, .. } => reason.to_string(),
                    _ => format!("{} has no joint of this name", self.hand_path.display()),
                };
                GraspError::invalid(&format!("joints.{name}"), reason)
            })?;
            self.warnings.extend(warning);
        }
        self.state.forward(&self.hand);
        Ok(())
    }

    /// The hinge and slide values by name (for writing a grasp file).
    pub fn joint_values(&self) -> BTreeMap<String, f64> {
        self.hand
            .joints
            .iter()
            .filter(|j| matches!(j.kind, JointKind::Hinge | JointKind::Slide))
            .filter_map(|j| Some((j.name.clone()?, self.state.qpos[j.qpos_address])))
            .collect()
    }

    /// The object's centre of mass in the scene.
    pub fn center_of_mass_in_scene(&self) -> Vector3<f64> {
        (self.object_pose * self.center_of_mass).coords
    }
}

/// The area-weighted centroid of a mesh's triangles.
fn area_centroid(mesh: &crate::object::TriangleMesh) -> Point3<f64> {
    let mut sum = Vector3::zeros();
    let mut area = 0.0;
    for t in 0..mesh.triangles.len() {
        let a = mesh.triangle_area(t);
        let [p, q, r] = mesh.corners(t);
        sum += (p.coords + q.coords + r.coords) * (a / 3.0);
        area += a;
    }
    Point3::from(if area > 0.0 { sum / area } else { sum })
}
