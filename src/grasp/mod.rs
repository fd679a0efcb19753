//! Posed grasps: a hand in a pose around an object ([`Scene`], read from a [`GraspFile`]), its
//! contacts (detected from the geometry, [`detect_contacts`], or given), and the metric problem
//! they make ([`metric_problem`]: contact Jacobians from the hand's kinematics, `M` from its
//! actuators, task wrenches rotated into the scene).

mod assemble;
mod classic;
mod contacts;
mod evaluate;
mod explain;
mod file;
mod limits;
mod results;
mod scene;
mod set;
mod targets;
mod world;

pub use assemble::{
    abstract_problem, actuation, contact_jacobian, extreme_forces, force_axes_task, metric_problem,
    passive_constraints, score, score_with, task_in_scene, GraspSolver, Score, FORCE_AXES,
};
pub use classic::{
    metric_values, metrics_json, ClassicSettings, MetricName, MetricValue, ObjectRadii,
};
pub use contacts::{
    detect_contacts, explicit_contact_warnings, explicit_contacts, max_penetration, pad_touches,
    SceneContact, DEFAULT_CONTACT_TOLERANCE,
};
pub use evaluate::{
    Candidate, Evaluation, EvaluationSettings, Rejection, Workspace, SEARCH_TARGET_ERROR,
};
pub use explain::explain_zero;
pub use file::{
    resolve, ContactSpec, FrictionModelName, GraspFile, MetricSettings, Pose, MAX_GRASP_FILE_BYTES,
    UNIT_QUATERNION_TOLERANCE,
};
pub use limits::{direction_limits, DirectionLimits, LoadedConstraint, Saturated, Sensitivity};
pub use results::{actuator_names, contact_json, scores_json};
pub use scene::Scene;
pub use set::{read_grasp_set, score_set, GraspEntry, SetOptions, SetScore, MAX_SET_FILE_BYTES};
pub use targets::{relative_path, TargetSpec, TargetsFile};
pub use world::World;

use thiserror::Error;

/// Why a grasp could not be read, posed or scored.
#[derive(Debug, Error)]
pub enum GraspError {
    /// A file could not be read (missing, unreadable, too large).
    #[error(transparent)]
    File(#[from] crate::format::FormatError),
    /// A field with a wrong value, named with its file when known.
    #[error("{}{field}: {reason}", file.as_ref().map(|f| format!("{f}: ")).unwrap_or_default())]
    Invalid {
        /// The grasp file, when known.
        file: Option<String>,
        /// The field (`base_pose.quaternion`, `joints.rh_FFJ9`, ...).
        field: String,
        /// What is wrong and what to do.
        reason: String,
    },
    /// The hand file could not be loaded.
    #[error(transparent)]
    Hand(#[from] crate::hand::HandError),
    /// The object could not be loaded.
    #[error(transparent)]
    Object(#[from] crate::object::ObjectError),
    /// The metric problem is not valid.
    #[error("the grasp's metric problem: {0}")]
    Metric(#[from] crate::metric::MetricError),
}

impl GraspError {
    /// An invalid field.
    pub fn invalid(field: &str, reason: impl Into<String>) -> Self {
        GraspError::Invalid {
            file: None,
            field: field.to_string(),
            reason: reason.into(),
        }
    }

    /// The same error, naming the grasp file.
    pub fn in_file(self, path: &std::path::Path) -> Self {
        match self {
            GraspError::Invalid { field, reason, .. } => GraspError::Invalid {
                file: Some(path.display().to_string()),
                field,
                reason,
            },
            other => other,
        }
    }
}
