//! The grasp file (JSON): a hand in a pose around an object, optional explicit contacts,
//! metric settings and scores.
//!
//! ```json
//! {
//!   "hand": "../hands/shadow_hand.xml",
//!   "object": "../objects/bottle.obj",
//!   "object_scale": 1.0,
//!   "object_pose": { "position": [0, 0, 0], "quaternion": [1, 0, 0, 0] },
//!   "base_pose":   { "position": [0.0, -0.09, 0.02], "quaternion": [0.7071068, 0.7071068, 0, 0] },
//!   "joints": { "rh_FFJ3": 0.6, "rh_THJ4": 1.1 },
//!   "contacts": [
//!     { "body": "rh_ffdistal", "pad": "ff_distal_pad", "point": [0.03, 0, 0], "normal": [-1, 0, 0] }
//!   ],
//!   "metric": { "friction": 0.8, "friction_model": "pyramid", "pyramid_sides": 8, "torsional_friction": 0.0 },
//!   "task": "../tasks/support.toml",
//!   "scores": { "quality": 1.23, "limiting_task": 0, "directions": [], "penetration": 0.0004, "ik_residual": 0.0001 }
//! }
//! ```
//!
//! Paths are absolute or relative to the grasp file's folder. `object_pose` maps the object's
//! frame into the scene, `base_pose` the hand file's world frame into the scene (every body's
//! scene pose is `base_pose ∘` its pose in the hand file). Quaternions are `[w, x, y, z]` and
//! must be unit length within 1e-6. `joints` are MuJoCo qpos values by name; a joint not named
//! keeps its reference value. `contacts`, when given, are used as they are (points and inward
//! normals in the scene frame); absent, contacts are detected from the geometry. `metric`,
//! `task` and `scores` are optional; `scores` is written by the tools.

use super::GraspError;
use crate::format::{deserialize_json, read_limited, ParseFailure};
use crate::hand::PassiveSpec;
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Largest accepted grasp or targets file.
pub const MAX_GRASP_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Tolerance on a quaternion's length: `| ‖q‖ − 1 | ≤ 1e-6`.
pub const UNIT_QUATERNION_TOLERANCE: f64 = 1e-6;

/// A rigid transform: position and unit quaternion `[w, x, y, z]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// Translation (m).
    pub position: [f64; 3],
    /// Rotation `[w, x, y, z]`.
    pub quaternion: [f64; 4],
}

impl Default for Pose {
    fn default() -> Self {
        Pose {
            position: [0.0; 3],
            quaternion: [1.0, 0.0, 0.0, 0.0],
        }
    }
}

impl Pose {
    /// The isometry, after checking the numbers (`field` names the pose in errors).
    pub fn isometry(&self, field: &str) -> Result<Isometry3<f64>, GraspError> {
        if self
            .position
            .iter()
            .chain(&self.quaternion)
            .any(|x| !x.is_finite())
        {
            return Err(GraspError::invalid(field, "all numbers must be finite"));
        }
        let [w, x, y, z] = self.quaternion;
        let q = Quaternion::new(w, x, y, z);
        if (q.norm() - 1.0).abs() > UNIT_QUATERNION_TOLERANCE {
            return Err(GraspError::invalid(
                &format!("{field}.quaternion"),
                format!(
                    "must be a unit quaternion [w, x, y, z] (its length is {}); normalise it",
                    q.norm()
                ),
            ));
        }
        Ok(Isometry3::from_parts(
            Translation3::from(Vector3::from(self.position)),
            UnitQuaternion::new_unchecked(q),
        ))
    }

    /// The pose of an isometry.
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        let q = iso.rotation;
        let s = if q.w < 0.0 { -1.0 } else { 1.0 };
        Pose {
            position: iso.translation.vector.into(),
            quaternion: [s * q.w, s * q.i, s * q.j, s * q.k],
        }
    }
}

/// An explicit contact: a point on a hand body with the inward normal of the object's surface,
/// both in the scene frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// The hand body the contact is on.
    pub body: String,
    /// The pad it is on, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pad: Option<String>,
    /// The contact point (m, scene frame).
    pub point: [f64; 3],
    /// The unit normal into the object (scene frame).
    pub normal: [f64; 3],
}

/// Friction set of the metric.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum FrictionModelName {
    /// The friction pyramid with `pyramid_sides` sides.
    #[default]
    Pyramid,
    /// The exact cone.
    Cone,
}

fn default_friction() -> f64 {
    0.8
}

fn default_sides() -> usize {
    8
}

impl MetricSettings {
    /// Checks the settings (errors name `metric.FIELD`): μ = 0 or within the metric's bounds,
    /// γ ≥ 0.
    pub fn check(&self) -> Result<(), GraspError> {
        let (low, high) = (crate::metric::MIN_FRICTION, crate::metric::MAX_FRICTION);
        if !(self.friction == 0.0 || (low..=high).contains(&self.friction)) {
            return Err(GraspError::invalid(
                "metric.friction",
                format!(
                    "must be 0 or between {low:.0e} and {high:.0e}, got {}",
                    self.friction
                ),
            ));
        }
        if !(self.torsional_friction.is_finite() && self.torsional_friction >= 0.0) {
            return Err(GraspError::invalid(
                "metric.torsional_friction",
                "must be ≥ 0 (metres)",
            ));
        }
        Ok(())
    }
}

/// The metric's settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricSettings {
    /// Friction coefficient μ (the paper's 0.8 by default).
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// Pyramid or exact cone.
    #[serde(default)]
    pub friction_model: FrictionModelName,
    /// Sides of the pyramid.
    #[serde(default = "default_sides")]
    pub pyramid_sides: usize,
    /// Soft contacts: torsional friction γ (m), `|τ_n| ≤ γ f_n`; 0 for point contacts.
    #[serde(default)]
    pub torsional_friction: f64,
    /// Passive constraints beyond the hand file's own mechanics ([`crate::hand::passive`]);
    /// empty: the hand file's mechanics only.
    #[serde(default, skip_serializing_if = "PassiveSpec::is_empty")]
    pub passive: PassiveSpec,
}

impl Default for MetricSettings {
    fn default() -> Self {
        MetricSettings {
            friction: default_friction(),
            friction_model: FrictionModelName::default(),
            pyramid_sides: default_sides(),
            torsional_friction: 0.0,
            passive: PassiveSpec::default(),
        }
    }
}

fn default_scale() -> f64 {
    1.0
}

/// A grasp file's content, as written (paths unresolved).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspFile {
    /// The hand file (MJCF or URDF).
    pub hand: String,
    /// The object mesh.
    pub object: String,
    /// Multiplies the mesh's coordinates.
    #[serde(default = "default_scale")]
    pub object_scale: f64,
    /// Object frame → scene.
    #[serde(default)]
    pub object_pose: Pose,
    /// Hand file's world frame → scene.
    #[serde(default)]
    pub base_pose: Pose,
    /// Joint values by name (qpos).
    #[serde(default)]
    pub joints: BTreeMap<String, f64>,
    /// Explicit contacts (absent: detected).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts: Option<Vec<ContactSpec>>,
    /// Metric settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub metric: Option<MetricSettings>,
    /// The task file or preset the scores were computed for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<String>,
    /// Scores written by the tools (the `solve` result fields plus `penetration` and
    /// `ik_residual`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scores: Option<serde_json::Value>,
    /// The grasp's rank in a synthesis output.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rank: Option<usize>,
    /// The grasp type a synthesis fitted it as (`pinch-index`, `tripod`, ...).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasp_type: Option<String>,
}

impl GraspFile {
    /// Reads and checks a grasp file (types, unknown fields, finite numbers).
    pub fn read(path: &Path) -> Result<Self, GraspError> {
        let text = read_limited(path, MAX_GRASP_FILE_BYTES)?;
        Self::parse(&text).map_err(|e| e.in_file(path))
    }

    /// Parses grasp JSON.
    pub fn parse(text: &str) -> Result<Self, GraspError> {
        let grasp: GraspFile = parse_json(text)?;
        grasp.check()?;
        Ok(grasp)
    }

    fn check(&self) -> Result<(), GraspError> {
        if !(self.object_scale.is_finite() && self.object_scale > 0.0) {
            return Err(GraspError::invalid(
                "object_scale",
                "must be a positive number",
            ));
        }
        self.object_pose.isometry("object_pose")?;
        self.base_pose.isometry("base_pose")?;
        for (name, v) in &self.joints {
            if !v.is_finite() {
                return Err(GraspError::invalid(
                    &format!("joints.{name}"),
                    "must be a finite number",
                ));
            }
        }
        for (k, c) in self.contacts.iter().flatten().enumerate() {
            if c.point.iter().chain(&c.normal).any(|x| !x.is_finite()) {
                return Err(GraspError::invalid(
                    &format!("contacts[{k}]"),
                    "point and normal must be finite numbers",
                ));
            }
            let n = Vector3::from(c.normal).norm();
            if (n - 1.0).abs() > 1e-6 {
                return Err(GraspError::invalid(
                    &format!("contacts[{k}].normal"),
                    format!("must be a unit vector (its length is {n})"),
                ));
            }
        }
        if let Some(scores) = &self.scores {
            check_scores(scores)?;
        }
        if let Some(m) = &self.metric {
            m.check()?;
        }
        Ok(())
    }

    /// Writes the grasp as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a grasp file serialises") + "\n"
    }
}

/// Checks a grasp file's `scores` (written by the tools, read back for `ik_residual` and by
/// other tools): an object whose `quality`, `penetration` and `ik_residual`, where present, are
/// numbers (`quality` may be null: the task was not possible), and whose `directions` and
/// `contacts` are lists.
fn check_scores(scores: &serde_json::Value) -> Result<(), GraspError> {
    let Some(fields) = scores.as_object() else {
        return Err(GraspError::invalid(
            "scores",
            "must be an object (the scores a tool recorded; remove it to re-score)",
        ));
    };
    for (key, nullable) in [
        ("quality", true),
        ("penetration", false),
        ("ik_residual", false),
    ] {
        match fields.get(key) {
            None => {}
            Some(v) if v.is_number() || (nullable && v.is_null()) => {}
            Some(_) => {
                return Err(GraspError::invalid(
                    &format!("scores.{key}"),
                    "must be a number",
                ))
            }
        }
    }
    for key in ["directions", "contacts"] {
        if fields.get(key).is_some_and(|v| !v.is_array()) {
            return Err(GraspError::invalid(
                &format!("scores.{key}"),
                "must be a list",
            ));
        }
    }
    Ok(())
}

/// Deserialises JSON text of this module's formats; a failure names the field (`file` for the
/// whole document), with the line and column.
pub(super) fn parse_json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, GraspError> {
    deserialize_json(text).map_err(|failure| match failure {
        ParseFailure::Syntax {
            field,
            message,
            line,
            column,
        } => GraspError::invalid(
            if field == "." || field == "?" {
                "file"
            } else {
                &field
            },
            format!("{message} (line {line}, column {column})"),
        ),
        ParseFailure::Invalid(cause) => GraspError::Metric(cause),
    })
}

/// A path in a grasp file resolved against the file's folder.
pub fn resolve(grasp_path: &Path, path: &str) -> PathBuf {
    let p = Path::new(path);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        grasp_path.parent().unwrap_or(Path::new(".")).join(p)
    }
}
