//! One search candidate, evaluated: IK fit → contact detection → checks → Q over the task.
//!
//! A [`Candidate`] is contact targets (pads on object points) and the start of the fit. Its
//! [`Evaluation`] fits the hand ([`crate::ik::fit`]; its tolerances end the iterations, the
//! targets are guides), detects the contacts of the fitted pose, and rejects it, by
//! [`Rejection`] reason, when a pad ends farther than `max_target_error` from its target, the
//! hand penetrates the object deeper than `max_penetration`, two of its collision geoms overlap
//! deeper than that (the pairs MuJoCo collides, [`crate::hand::HandModel::self_collision_pairs`]),
//! or a target's pad is not among the contacts; otherwise Q is computed over the task (a valid
//! pose with Q = 0 is counted as rejected for `zero_quality`, but keeps its shaping value).
//!
//! A [`Workspace`] holds what one search chain reuses: its scene (the shared world and its own
//! hand pose), the fit's workspace and the simplex solver moved from candidate to candidate, the
//! self-collision pairs and the task wrenches in the scene frame. No file is read.

use super::assemble::{score_with, task_in_scene, GraspSolver};
use super::contacts::{detect_contacts, pad_touches, SceneContact, DEFAULT_CONTACT_TOLERANCE};
use super::file::{GraspFile, MetricSettings, Pose};
use super::results::{contact_json, scores_json};
use super::scene::Scene;
use super::targets::relative_path;
use super::world::World;
use crate::hand::Reaction;
use crate::ik::{fit_in, FitOptions, FitWorkspace, IkError, Target};
use crate::metric::Quality;
use crate::task::Task;
use nalgebra::{Isometry3, Vector6};
use std::sync::Arc;

/// A candidate grasp: targets and the fit's start.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// Pad → object point assignments (scene frame).
    pub targets: Vec<Target>,
    /// The hand file's world frame → scene, where the fit starts.
    pub base_pose: Isometry3<f64>,
    /// The starting position values.
    pub qpos: Vec<f64>,
}

/// How candidates are evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct EvaluationSettings {
    /// The fit's options (tolerances, iterations, inequalities kept).
    pub fit: FitOptions,
    /// The metric's settings.
    pub metric: MetricSettings,
    /// Geoms this close to the object (m) touch it.
    pub contact_tolerance: f64,
    /// The deepest accepted penetration (m), into the object or between the hand's geoms.
    pub max_penetration: f64,
    /// The farthest a fitted pad may end from its target (m); whether it touches the object
    /// is checked after.
    pub max_target_error: f64,
}

/// How far (m) a fitted pad may end from its target in a search (it must touch the object).
pub const SEARCH_TARGET_ERROR: f64 = 0.005;

impl EvaluationSettings {
    /// The settings of a search: the fit's tolerances 1 mm and 25° (they end its iterations),
    /// at most 100 iterations, its penetration tolerance 0.2 mm or `max_penetration` if less
    /// (its residual pushes geoms out below half of it, so that a fitted hand rests on the
    /// object rather than in it), the inequalities the fit keeps; rejected past
    /// `max_penetration` (m); pads within [`SEARCH_TARGET_ERROR`] of their targets; contacts
    /// within [`DEFAULT_CONTACT_TOLERANCE`].
    pub fn search(
        metric: MetricSettings,
        max_penetration: f64,
        inequalities: Vec<crate::hand::Inequality>,
    ) -> Self {
        EvaluationSettings {
            fit: FitOptions {
                position_tolerance: 1e-3,
                normal_tolerance: 25f64.to_radians(),
                penetration_tolerance: max_penetration.min(2e-4),
                max_iterations: 100,
                inequalities,
                ..FitOptions::default()
            },
            metric,
            contact_tolerance: DEFAULT_CONTACT_TOLERANCE,
            max_penetration,
            max_target_error: SEARCH_TARGET_ERROR,
        }
    }
}

/// Why a candidate is not a valid grasp.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Rejection {
    /// The fit left a pad farther than `max_target_error` from its target.
    IkFailed,
    /// The hand penetrates the object too deep.
    Penetration,
    /// Two of the hand's collision geoms overlap too deep.
    SelfCollision,
    /// A target's pad does not touch the object.
    PadNotInContact,
    /// The grasp cannot apply some task wrench (Q = 0, or no direction optimal).
    ZeroQuality,
}

impl Rejection {
    /// Every reason, in the order the checks run.
    pub const ALL: [Rejection; 5] = [
        Rejection::IkFailed,
        Rejection::Penetration,
        Rejection::SelfCollision,
        Rejection::PadNotInContact,
        Rejection::ZeroQuality,
    ];

    /// The reason's name in reports (`ik_failed`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Rejection::IkFailed => "ik_failed",
            Rejection::Penetration => "penetration",
            Rejection::SelfCollision => "self_collision",
            Rejection::PadNotInContact => "pad_not_in_contact",
            Rejection::ZeroQuality => "zero_quality",
        }
    }
}

/// A candidate's outcome.
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// The fitted base pose.
    pub base_pose: Isometry3<f64>,
    /// The fitted position values.
    pub qpos: Vec<f64>,
    /// The fit's largest pad-to-target distance (m).
    pub ik_residual: f64,
    /// The deepest penetration into the object (m).
    pub penetration: f64,
    /// The contacts detected at the fitted pose.
    pub contacts: Vec<SceneContact>,
    /// Q over the task, when the pose passed the checks.
    pub quality: Option<Quality>,
    /// The passive constraints acting at the pose (the activations after the actuators').
    pub reactions: Vec<Reaction>,
    /// Why it is not a valid grasp, if it is not.
    pub rejection: Option<Rejection>,
}

impl Evaluation {
    /// Q when the grasp is valid (`Q > 0`).
    pub fn valid_quality(&self) -> Option<f64> {
        match self.rejection {
            None => self.quality.as_ref().and_then(|q| q.quality),
            Some(_) => None,
        }
    }

    /// The value a search maximises: Q for a valid grasp; for a pose that passed the checks but
    /// has Q = 0, `−1 + k/n` with `k` of the `n` task wrenches having α > 0 (in `[−1, 0)`,
    /// below every valid grasp, so that it orders Q = 0 candidates without ever reordering
    /// those with Q > 0); `−2` for a pose that failed a check.
    pub fn objective(&self) -> f64 {
        if let Some(q) = self.valid_quality() {
            return q;
        }
        match (&self.quality, self.rejection) {
            (Some(quality), Some(Rejection::ZeroQuality)) => {
                let n = quality.directions.len().max(1) as f64;
                let k = quality
                    .directions
                    .iter()
                    .filter(|d| d.ratio.is_some_and(|r| r > 1e-9))
                    .count() as f64;
                -1.0 + k / n
            }
            _ => -2.0,
        }
    }
}

impl Evaluation {
    /// The evaluated pose as a grasp file of `world`, its paths relative to `out`: the pose,
    /// the metric settings and task it was scored with, and its scores (the fields of
    /// `score --json` with `ik_residual`; for a pose the metric could not take, its contacts
    /// and penetration only). Contacts are left to detection, which finds these again.
    pub fn grasp_file(
        &self,
        world: &Arc<World>,
        metric: &MetricSettings,
        task: &str,
        out: &std::path::Path,
    ) -> GraspFile {
        let mut scene = Scene::new(Arc::clone(world));
        scene.set_pose(self.base_pose, &self.qpos);
        let mut scores = match &self.quality {
            Some(q) => scores_json(world, q, &self.reactions, &self.contacts, self.penetration),
            None => serde_json::json!({
                "quality": null,
                "contacts": self.contacts.iter().map(|c| contact_json(world, c)).collect::<Vec<_>>(),
                "penetration": self.penetration,
            }),
        };
        scores["ik_residual"] = serde_json::json!(self.ik_residual);
        GraspFile {
            hand: relative_path(&world.hand_path, out),
            object: relative_path(&world.object_path, out),
            object_scale: world.object_scale,
            object_pose: Pose::from_isometry(&world.object_pose),
            base_pose: Pose::from_isometry(&self.base_pose),
            joints: scene.joint_values(),
            contacts: None,
            metric: Some(metric.clone()),
            task: Some(task.to_string()),
            scores: Some(scores),
            rank: None,
            grasp_type: None,
        }
    }
}

/// What one search chain reuses from candidate to candidate (see the module's documentation).
pub struct Workspace {
    /// The chain's scene: the shared world and the hand's current pose.
    pub scene: Scene,
    solver: GraspSolver,
    self_pairs: Vec<[usize; 2]>,
    wrenches: Vec<Vector6<f64>>,
    /// The fit's options: the settings', with the self-collision pairs kept apart.
    fit: FitOptions,
    /// What the fits reuse.
    fitting: FitWorkspace,
}

impl Workspace {
    /// A workspace for `task` in `world`, evaluating with `settings`.
    pub fn new(world: Arc<World>, task: &Task, settings: &EvaluationSettings) -> Workspace {
        let scene = Scene::new(world);
        let wrenches = task_in_scene(&scene, task);
        let self_pairs = scene.world.hand.self_collision_pairs();
        let fit = FitOptions {
            separated_pairs: self_pairs.clone(),
            ..settings.fit.clone()
        };
        Workspace {
            scene,
            solver: GraspSolver::default(),
            self_pairs,
            wrenches,
            fit,
            fitting: FitWorkspace::default(),
        }
    }

    /// Stops every later fit at `deadline` (a search's time limit), wherever it is.
    pub fn set_deadline(&mut self, deadline: Option<std::time::Instant>) {
        self.fit.deadline = deadline;
    }

    /// Evaluates a candidate (see the module's documentation); `settings` must be those the
    /// workspace was made with.
    pub fn evaluate(&mut self, candidate: &Candidate, settings: &EvaluationSettings) -> Evaluation {
        let world = Arc::clone(&self.scene.world);
        let obstacle = world.obstacle();
        let fitted = fit_in(
            &mut self.fitting,
            &world.hand,
            &candidate.targets,
            candidate.base_pose,
            &candidate.qpos,
            Some(obstacle),
            &self.fit,
        );
        let result = match fitted {
            Ok(f) => f,
            Err(IkError::Unreachable { fit, .. }) => *fit,
            Err(_) => {
                return self.rejected(candidate.base_pose, &candidate.qpos, f64::INFINITY);
            }
        };
        let ik_residual = result.position_residual();
        let fit_failed = ik_residual > settings.max_target_error;
        self.scene.set_pose(result.base_pose, &result.qpos);
        let mut evaluation = Evaluation {
            base_pose: result.base_pose,
            qpos: result.qpos,
            ik_residual,
            penetration: result.penetration,
            contacts: Vec::new(),
            quality: None,
            reactions: Vec::new(),
            rejection: Some(Rejection::IkFailed),
        };
        if fit_failed {
            return evaluation;
        }
        let contacts = detect_contacts(&self.scene, settings.contact_tolerance);
        let penetration = contacts.iter().map(|c| c.depth).fold(0.0, f64::max);
        evaluation.penetration = penetration;
        let hand = &world.hand;
        let rejection = if penetration > settings.max_penetration {
            Some(Rejection::Penetration)
        } else if self.scene.state.self_penetration(hand, &self.self_pairs).0
            > settings.max_penetration
        {
            Some(Rejection::SelfCollision)
        } else if !candidate
            .targets
            .iter()
            .all(|t| pad_touches(hand, t.pad, &contacts))
        {
            Some(Rejection::PadNotInContact)
        } else {
            None
        };
        if rejection.is_some() {
            evaluation.contacts = contacts;
            evaluation.rejection = rejection;
            return evaluation;
        }
        match score_with(
            &self.scene,
            contacts,
            &settings.metric,
            self.wrenches.clone(),
            &mut self.solver,
        ) {
            Ok(score) => {
                let valid = score.quality.quality.is_some_and(|q| q > 1e-9);
                evaluation.rejection = (!valid).then_some(Rejection::ZeroQuality);
                evaluation.contacts = score.contacts;
                evaluation.reactions = score.reactions;
                evaluation.quality = Some(score.quality);
            }
            // A pose the metric cannot take (a stop it is past, say): not a grasp.
            Err(_) => evaluation.rejection = Some(Rejection::ZeroQuality),
        }
        evaluation
    }

    fn rejected(&self, base_pose: Isometry3<f64>, qpos: &[f64], residual: f64) -> Evaluation {
        Evaluation {
            base_pose,
            qpos: qpos.to_vec(),
            ik_residual: residual,
            penetration: 0.0,
            contacts: Vec::new(),
            quality: None,
            reactions: Vec::new(),
            rejection: Some(Rejection::IkFailed),
        }
    }
}
