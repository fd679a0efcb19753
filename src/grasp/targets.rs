//! The targets file of `tendongrasp fit` (JSON): pad → object point assignments and a start.
//!
//! ```json
//! {
//!   "object_scale": 1.0,
//!   "object_pose": { "position": [0, 0, 0], "quaternion": [1, 0, 0, 0] },
//!   "frame": "object",
//!   "targets": [
//!     { "pad": "ff_distal_pad", "point": [0.0325, 0.1, 0.0], "normal": [-1, 0, 0] },
//!     { "pad": "th_distal_pad", "point": [-0.0325, 0.1, 0.0] }
//!   ],
//!   "base_pose": { "position": [0, 0, 0], "quaternion": [1, 0, 0, 0] },
//!   "joints": { "rh_THJ4": 1.0 },
//!   "fixed_base": false,
//!   "locked": ["rh_FFJ1"],
//!   "max_iterations": 200,
//!   "metric": { "friction": 0.8, "passive": { "rigid": ["rh_FFJ1"] } }
//! }
//! ```
//!
//! Points and normals are in the object's frame (`"frame": "object"`, the default) or the
//! scene's (`"world"`). A normal is the object's inward normal at the point (the pad's outward
//! normal should equal it); without one, the inward normal of the object's face nearest the
//! point is used. `base_pose` and `joints` are the start (warm start); without a `base_pose`
//! the hand starts unrotated, moved so that its pads' centroid sits on the targets' centroid.
//! With `fixed_base` only the fingers move; `locked` joints keep their starting values.
//! `metric` (optional) is the fitted grasp's metric settings, written into its grasp file; its
//! `passive.inequalities` are kept by the fit as hard constraints, as the hand's own are.
//! Every target must lie on the object's surface, within the contact tolerance.

use super::file::{parse_json, GraspFile, MetricSettings, Pose, MAX_GRASP_FILE_BYTES};
use super::scene::Scene;
use super::GraspError;
use crate::format::read_limited;
use crate::ik::{FitOptions, Target};
use crate::task::Frame;
use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// One pad's target as written.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    /// The pad's name.
    pub pad: String,
    /// The point.
    pub point: [f64; 3],
    /// The inward normal, or the surface's.
    #[serde(default)]
    pub normal: Option<[f64; 3]>,
}

fn default_scale() -> f64 {
    1.0
}

fn default_iterations() -> u64 {
    FitOptions::default().max_iterations
}

/// A targets file (see the module's documentation).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetsFile {
    /// Multiplies the mesh's coordinates.
    #[serde(default = "default_scale")]
    pub object_scale: f64,
    /// Object frame → scene.
    #[serde(default)]
    pub object_pose: Pose,
    /// The frame of the points and normals.
    #[serde(default)]
    pub frame: Frame,
    /// The targets.
    pub targets: Vec<TargetSpec>,
    /// Starting base pose.
    #[serde(default)]
    pub base_pose: Option<Pose>,
    /// Starting joint values.
    #[serde(default)]
    pub joints: BTreeMap<String, f64>,
    /// Keep the base where it starts.
    #[serde(default)]
    pub fixed_base: bool,
    /// Joints held at their starting values.
    #[serde(default)]
    pub locked: Vec<String>,
    /// Largest number of iterations.
    #[serde(default = "default_iterations")]
    pub max_iterations: u64,
    /// The fitted grasp's metric settings.
    #[serde(default)]
    pub metric: Option<MetricSettings>,
}

impl TargetsFile {
    /// Reads a targets file.
    pub fn read(path: &Path) -> Result<Self, GraspError> {
        let text = read_limited(path, MAX_GRASP_FILE_BYTES)?;
        let file: TargetsFile = parse_json(&text).map_err(|e| e.in_file(path))?;
        if file.targets.is_empty() {
            return Err(
                GraspError::invalid("targets", "give at least one pad target").in_file(path),
            );
        }
        if let Some(m) = &file.metric {
            m.check().map_err(|e| e.in_file(path))?;
        }
        Ok(file)
    }

    /// The targets in the scene frame, pads looked up in the scene's hand.
    pub fn scene_targets(&self, scene: &Scene) -> Result<Vec<Target>, GraspError> {
        let to_scene = match self.frame {
            Frame::Object => scene.world.object_pose,
            Frame::World => Isometry3::identity(),
        };
        self.targets
            .iter()
            .enumerate()
            .map(|(k, t)| {
                let field = |name: &str| format!("targets[{k}].{name}");
                let pad = scene
                    .world
                    .hand
                    .pads
                    .iter()
                    .position(|p| p.name == t.pad)
                    .ok_or_else(|| {
                        GraspError::invalid(
                            &field("pad"),
                            format!(
                                "{} has no pad `{}` (`hand info` lists them)",
                                scene.world.hand_path.display(),
                                t.pad
                            ),
                        )
                    })?;
                if t.point.iter().any(|x| !x.is_finite()) {
                    return Err(GraspError::invalid(
                        &field("point"),
                        "must be 3 finite numbers",
                    ));
                }
                let point = to_scene * Point3::from(t.point);
                let normal = match t.normal {
                    Some(n) => {
                        let n = Vector3::from(n);
                        if !n.iter().all(|x| x.is_finite()) || (n.norm() - 1.0).abs() > 1e-6 {
                            return Err(GraspError::invalid(
                                &field("normal"),
                                format!("must be a unit vector (its length is {})", n.norm()),
                            ));
                        }
                        to_scene.rotation * n
                    }
                    None => {
                        let local = scene.world.object_pose.inverse() * point;
                        -(scene.world.object_pose.rotation
                            * scene.world.object.closest_point(&local).normal)
                    }
                };
                Ok(Target {
                    pad,
                    point: point.coords,
                    normal,
                })
            })
            .collect()
    }

    /// The start: the scene's joints (set from `joints`, clamped into their ranges) and the
    /// base pose (given, or the centroid rule of the module's documentation).
    pub fn start(
        &self,
        scene: &mut Scene,
        targets: &[Target],
    ) -> Result<(Isometry3<f64>, Vec<f64>), GraspError> {
        scene.set_joints(&self.joints)?;
        let mut qpos = scene.state.qpos.clone();
        for j in &scene.world.hand.joints {
            if let Some([lo, hi]) = j.range {
                qpos[j.qpos_address] = qpos[j.qpos_address].clamp(lo, hi);
            }
        }
        scene.state.qpos.copy_from_slice(&qpos);
        scene.state.forward(&scene.world.hand);
        let base = match &self.base_pose {
            Some(p) => p.isometry("base_pose")?,
            None => {
                let n = targets.len() as f64;
                let pads: Vector3<f64> = targets
                    .iter()
                    .map(|t| {
                        let pad = &scene.world.hand.pads[t.pad];
                        scene.state.body_pos[pad.body]
                            + scene.state.body_quat[pad.body] * pad.position
                    })
                    .sum::<Vector3<f64>>()
                    / n;
                let goal: Vector3<f64> = targets.iter().map(|t| t.point).sum::<Vector3<f64>>() / n;
                Isometry3::from_parts(Translation3::from(goal - pads), Default::default())
            }
        };
        Ok((base, qpos))
    }

    /// The fit's options: locked joints looked up in the scene's hand, and the inequalities of
    /// the hand and of `settings.passive` as hard constraints.
    pub fn options(
        &self,
        scene: &Scene,
        settings: &MetricSettings,
    ) -> Result<FitOptions, GraspError> {
        let locked = self
            .locked
            .iter()
            .enumerate()
            .map(|(k, name)| {
                scene.world.hand.joint(name).ok_or_else(|| {
                    GraspError::invalid(
                        &format!("locked[{k}]"),
                        format!("{} has no joint `{name}`", scene.world.hand_path.display()),
                    )
                })
            })
            .collect::<Result<_, _>>()?;
        let passive = super::assemble::passive_constraints(scene, settings)?;
        Ok(FitOptions {
            fixed_base: self.fixed_base,
            locked,
            inequalities: passive.inequalities,
            max_iterations: self.max_iterations,
            ..FitOptions::default()
        })
    }

    /// Checks that every target lies on the object's surface, within `tolerance` (m): a pad
    /// fitted to a point off the surface would not touch the object there.
    pub fn check_on_surface(
        &self,
        scene: &Scene,
        targets: &[Target],
        tolerance: f64,
    ) -> Result<(), GraspError> {
        for (k, t) in targets.iter().enumerate() {
            let local = scene.world.object_pose.inverse() * Point3::from(t.point);
            let distance = (scene.world.object.closest_point(&local).point - local).norm();
            if distance > tolerance {
                return Err(GraspError::invalid(
                    &format!("targets[{k}].point"),
                    format!(
                        "is {:.3} mm from the surface of {} (the contact tolerance is {:.3} mm): put the target on the surface",
                        distance * 1e3,
                        scene.world.object_path.display(),
                        tolerance * 1e3
                    ),
                ));
            }
        }
        Ok(())
    }

    /// A grasp file of the fitted scene, its paths relative to `out`'s folder when possible.
    pub fn grasp_file(
        &self,
        scene: &Scene,
        out: &Path,
        settings: &MetricSettings,
        ik_residual: f64,
        penetration: f64,
    ) -> GraspFile {
        GraspFile {
            hand: relative_path(&scene.world.hand_path, out),
            object: relative_path(&scene.world.object_path, out),
            object_scale: self.object_scale,
            object_pose: Pose::from_isometry(&scene.world.object_pose),
            base_pose: Pose::from_isometry(&scene.base_pose),
            joints: scene.joint_values(),
            contacts: None,
            metric: (*settings != MetricSettings::default()).then(|| settings.clone()),
            task: None,
            scores: Some(
                serde_json::json!({ "ik_residual": ik_residual, "penetration": penetration }),
            ),
            rank: None,
            grasp_type: None,
        }
    }
}

/// `path` written relative to the folder of `file` (both made absolute), or absolute when they
/// share no folder below the root.
pub fn relative_path(path: &Path, file: &Path) -> String {
    let absolute = |p: &Path| {
        p.canonicalize()
            .or_else(|_| std::path::absolute(p))
            .unwrap_or_else(|_| p.to_path_buf())
    };
    let target = absolute(path);
    let base = absolute(file.parent().unwrap_or(Path::new(".")));
    let (t, b): (Vec<_>, Vec<_>) = (target.components().collect(), base.components().collect());
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    // Only the root (or a drive prefix) in common: an absolute path reads better.
    let roots = t
        .iter()
        .take_while(|c| {
            matches!(
                c,
                std::path::Component::RootDir | std::path::Component::Prefix(_)
            )
        })
        .count();
    if common <= roots {
        return target.display().to_string();
    }
    let mut rel = std::path::PathBuf::new();
    for _ in common..b.len() {
        rel.push("..");
    }
    for c in &t[common..] {
        rel.push(c);
    }
    rel.display().to_string()
}
