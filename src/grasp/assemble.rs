//! The metric problem of a posed grasp.
//!
//! In the scene frame: each contact `j` at `p_j` with inward normal `n_j` is a metric
//! [`Contact`] (the friction pyramid's tangents by the problem format's default rule applied
//! to `n_j`), task torques are about the object's centre of mass, and the task wrenches given in
//! the object's frame are rotated into the scene, `[R f; R τ]`. The transmission is
//! `Jᵀ [f; τ] = M a`:
//!
//! - `J`: per contact, the 3 rows `R_b J_p(p_j)` (the base rotation `R_b` times the hand-frame
//!   Jacobian of the point fixed to the contact's body), and for a soft contact the row
//!   `n_jᵀ R_b J_ω` (the body's angular velocity along the normal);
//! - `M`: one column per actuator, its moment vector `m_a` at the pose
//!   ([`crate::hand::HandState::actuator_moment`]) scaled to its largest force: with force
//!   limits `[lo, hi]` and `F = max(|lo|, |hi|)`, the column is `s F m_a` with activation bounds
//!   `s [lo, hi] / F` (sorted), `s = −1` for an actuator that can only pull (`hi ≤ 0`, MuJoCo's
//!   sign for tendon tension) so that its activation runs over `[0, 1]`, else `s = 1`: one
//!   column per actuator of the hand file, in file order;
//! - then one column per passive constraint acting at the pose ([`crate::hand::passive`]: rigid
//!   joints, stops the pose is on, range limits with `joint_limits`), its reaction in N·m
//!   (free for a rigid joint, `≥ 0` otherwise). The constraints are the hand file's own (its
//!   `joint_inequalities` note, a `NAME.passive.json` sidecar) and the grasp's
//!   `metric.passive`; nothing is inferred from the file's structure. A pose past a declared
//!   inequality is an error.

use super::contacts::SceneContact;
use super::file::{FrictionModelName, MetricSettings};
use super::scene::Scene;
use super::GraspError;
use crate::hand::{PassiveConstraints, Reaction};
use crate::metric::{
    direction_solver, evaluate_quality, Actuation, Backend, Contact, FrictionModel, MetricError,
    Problem, Quality, SimplexSolver, Transmission,
};
use crate::task::{Frame, Task};
use nalgebra::{DMatrix, DVector, Vector6};

fn friction_model(settings: &MetricSettings) -> FrictionModel {
    match settings.friction_model {
        FrictionModelName::Pyramid => FrictionModel::Pyramid {
            sides: settings.pyramid_sides,
        },
        FrictionModelName::Cone => FrictionModel::Cone,
    }
}

fn metric_contacts(contacts: &[SceneContact], settings: &MetricSettings) -> Vec<Contact> {
    contacts
        .iter()
        .map(|c| {
            let mut contact = Contact::point(c.point, c.normal, settings.friction);
            contact.torsional_friction = settings.torsional_friction;
            contact
        })
        .collect()
}

/// The passive constraints in effect: the hand file's own and the settings' `passive`.
pub fn passive_constraints(
    scene: &Scene,
    settings: &MetricSettings,
) -> Result<PassiveConstraints, GraspError> {
    let declared = settings.passive.resolve(&scene.world.hand).map_err(|e| {
        GraspError::invalid(
            &format!("metric.passive.{}", e.field),
            format!("{} ({})", e.reason, scene.world.hand_path.display()),
        )
    })?;
    Ok(scene.world.hand.passive.union(&declared))
}

/// The hand's actuation at the scene's pose: one column per actuator, then the reactions of
/// the passive constraints acting there (see the module's documentation), which are returned.
pub fn actuation(
    scene: &Scene,
    passive: &PassiveConstraints,
) -> Result<(Actuation, Vec<Reaction>), GraspError> {
    let model = &scene.world.hand;
    let (nv, nu) = (model.nv, model.actuators.len());
    let reactions = passive
        .reactions(model, &scene.state.qpos)
        .map_err(|v| GraspError::invalid("joints", v.describe(model)))?;
    let columns = nu + reactions.len();
    let mut matrix = DMatrix::zeros(nv, columns);
    let mut lower = DVector::zeros(columns);
    let mut upper = DVector::zeros(columns);
    let mut moment = vec![0.0; nv];
    for (a, actuator) in model.actuators.iter().enumerate() {
        let [lo, hi] = actuator.force_limits().ok_or_else(|| {
            GraspError::invalid(
                &format!(
                    "actuator `{}`",
                    actuator.name.as_deref().unwrap_or("(unnamed)")
                ),
                format!(
                    "{} gives it no force limits: the metric needs each actuator's largest force (add forcerange, or effort in URDF)",
                    scene.world.hand_path.display()
                ),
            )
        })?;
        let scale = lo.abs().max(hi.abs());
        if scale == 0.0 {
            continue;
        }
        let sign = if hi <= 0.0 { -1.0 } else { 1.0 };
        scene.state.actuator_moment(model, a, &mut moment);
        for (dof, m) in moment.iter().enumerate() {
            matrix[(dof, a)] = sign * scale * m;
        }
        let (x, y) = (sign * lo / scale, sign * hi / scale);
        lower[a] = x.min(y);
        upper[a] = x.max(y);
    }
    for (k, reaction) in reactions.iter().enumerate() {
        for (dof, coefficient) in reaction.column(model) {
            matrix[(dof, nu + k)] = coefficient;
        }
        (lower[nu + k], upper[nu + k]) = reaction.bounds();
    }
    Ok((
        Actuation {
            matrix,
            lower,
            upper,
        },
        reactions,
    ))
}

/// The contact Jacobian in the scene frame (see the module's documentation).
pub fn contact_jacobian(
    scene: &Scene,
    contacts: &[SceneContact],
    settings: &MetricSettings,
) -> DMatrix<f64> {
    let model = &scene.world.hand;
    let soft = settings.torsional_friction > 0.0;
    let rows = contacts.len() * if soft { 4 } else { 3 };
    let mut jacobian = DMatrix::zeros(rows, model.nv);
    let rotation = scene.base_pose.rotation;
    let mut row = 0;
    for c in contacts {
        let p = scene
            .base_pose
            .inverse_transform_point(&c.point.into())
            .coords;
        scene
            .state
            .for_each_jacobian_column(model, c.body, &p, |dof, v| {
                let w = rotation * v;
                for k in 0..3 {
                    jacobian[(row + k, dof)] = w[k];
                }
            });
        row += 3;
        if soft {
            scene
                .state
                .for_each_angular_column(model, c.body, |dof, v| {
                    jacobian[(row, dof)] = c.normal.dot(&(rotation * v));
                });
            row += 1;
        }
    }
    jacobian
}

/// The metric problem of the hand at these contacts, with the reactions of the passive
/// constraints acting at the pose (the columns after the actuators', in this order).
pub fn metric_problem(
    scene: &Scene,
    contacts: &[SceneContact],
    settings: &MetricSettings,
) -> Result<(Problem, Vec<Reaction>), GraspError> {
    let passive = passive_constraints(scene, settings)?;
    let (actuation, reactions) = actuation(scene, &passive)?;
    let transmission = Transmission {
        jacobian: contact_jacobian(scene, contacts, settings),
        actuation,
    };
    let problem = Problem::new(
        metric_contacts(contacts, settings),
        scene.center_of_mass_in_scene(),
        friction_model(settings),
        Some(transmission),
    )?;
    Ok((problem, reactions))
}

/// The abstract contact model at the same contacts: identical, independent contacts with
/// normal force at most `max_normal_force` (N).
pub fn abstract_problem(
    scene: &Scene,
    contacts: &[SceneContact],
    settings: &MetricSettings,
    max_normal_force: f64,
) -> Result<Problem, GraspError> {
    let contacts = metric_contacts(contacts, settings)
        .into_iter()
        .map(|c| c.with_max_normal_force(max_normal_force))
        .collect();
    Ok(Problem::new(
        contacts,
        scene.center_of_mass_in_scene(),
        friction_model(settings),
        None,
    )?)
}

/// The task's wrenches in the scene frame: object-frame wrenches rotated by the object's pose.
pub fn task_in_scene(scene: &Scene, task: &Task) -> Vec<Vector6<f64>> {
    let r = scene.world.object_pose.rotation;
    task.wrenches
        .iter()
        .map(|w| match task.frame {
            Frame::World => *w,
            Frame::Object => {
                let f = r * w.fixed_rows::<3>(0).into_owned();
                let t = r * w.fixed_rows::<3>(3).into_owned();
                Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z)
            }
        })
        .collect()
}

/// A scored grasp.
#[derive(Debug, Clone)]
pub struct Score {
    /// The contacts used.
    pub contacts: Vec<SceneContact>,
    /// The hand's deepest penetration into the object (m).
    pub penetration: f64,
    /// The metric problem.
    pub problem: Problem,
    /// The passive constraints acting at the pose: the problem's activation columns after the
    /// hand's actuators.
    pub reactions: Vec<Reaction>,
    /// The task wrenches in the scene frame.
    pub wrenches: Vec<Vector6<f64>>,
    /// The metric's result.
    pub quality: Quality,
}

/// The direction solver a sequence of grasps reuses: for friction pyramids one simplex, moved
/// from grasp to grasp with [`SimplexSolver::update_problem`] (each task wrench warm-starts
/// from its basis for the previous grasp); for exact cones a solver per grasp.
#[derive(Default)]
pub struct GraspSolver {
    simplex: Option<SimplexSolver>,
}

impl GraspSolver {
    /// Q of `problem` over the scene-frame task wrenches `wrenches`.
    pub fn quality(
        &mut self,
        problem: &Problem,
        wrenches: &[Vector6<f64>],
    ) -> Result<Quality, MetricError> {
        if problem.friction_model() == FrictionModel::Cone {
            let mut solver = direction_solver(problem, Backend::Auto)?;
            return evaluate_quality(solver.as_mut(), wrenches);
        }
        let simplex = match self.simplex.as_mut() {
            Some(s) => {
                s.update_problem(problem)?;
                s
            }
            None => self.simplex.insert(SimplexSolver::new(problem)?),
        };
        evaluate_quality(simplex, wrenches)
    }
}

/// Scores the scene's grasp at `contacts` for `task`.
pub fn score(
    scene: &Scene,
    contacts: Vec<SceneContact>,
    settings: &MetricSettings,
    task: &Task,
) -> Result<Score, GraspError> {
    let wrenches = task_in_scene(scene, task);
    score_with(
        scene,
        contacts,
        settings,
        wrenches,
        &mut GraspSolver::default(),
    )
}

/// Scores the scene's grasp at `contacts` for scene-frame task wrenches, with a reused solver.
pub fn score_with(
    scene: &Scene,
    contacts: Vec<SceneContact>,
    settings: &MetricSettings,
    wrenches: Vec<Vector6<f64>>,
    solver: &mut GraspSolver,
) -> Result<Score, GraspError> {
    if contacts.is_empty() {
        return Err(GraspError::invalid(
            "contacts",
            "the hand does not touch the object (no collision geom within the contact tolerance): move it closer, raise --tolerance, or give contacts explicitly",
        ));
    }
    let (problem, reactions) = metric_problem(scene, &contacts, settings)?;
    let quality = solver.quality(&problem, &wrenches)?;
    // Every geom that penetrates the object is a detected contact, with its depth; explicit
    // contacts say nothing of the geometry, which is then measured.
    let penetration = if contacts.iter().all(|c| c.geom.is_some()) {
        contacts.iter().map(|c| c.depth).fold(0.0, f64::max)
    } else {
        super::contacts::max_penetration(scene)
    };
    Ok(Score {
        penetration,
        contacts,
        problem,
        reactions,
        wrenches,
        quality,
    })
}

/// The six directions of `forces`: ±x, ±y, ±z of the object's frame, as pure forces.
pub const FORCE_AXES: [(&str, [f64; 3]); 6] = [
    ("+x", [1.0, 0.0, 0.0]),
    ("-x", [-1.0, 0.0, 0.0]),
    ("+y", [0.0, 1.0, 0.0]),
    ("-y", [0.0, -1.0, 0.0]),
    ("+z", [0.0, 0.0, 1.0]),
    ("-z", [0.0, 0.0, -1.0]),
];

/// The task of [`FORCE_AXES`]: a unit pure force along each, in the object's frame.
pub fn force_axes_task() -> Task {
    Task {
        wrenches: FORCE_AXES
            .iter()
            .map(|(_, d)| Vector6::new(d[0], d[1], d[2], 0.0, 0.0, 0.0))
            .collect(),
        frame: Frame::Object,
    }
}

/// The largest pure force (no torque about the centre of mass) the problem's contacts can apply
/// along each of [`FORCE_AXES`] (the paper's Figures 3 and 6), as a [`Quality`] over those
/// six unit forces: each direction's `alpha` is the force in newtons.
pub fn extreme_forces(scene: &Scene, problem: &Problem) -> Result<Quality, GraspError> {
    let task = force_axes_task();
    let mut solver = direction_solver(problem, Backend::Auto)?;
    Ok(evaluate_quality(
        solver.as_mut(),
        &task_in_scene(scene, &task),
    )?)
}
