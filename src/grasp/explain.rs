//! Why a task wrench's α is 0, in one line, and which declaration would change it.
//!
//! Two causes are told apart:
//!
//! 1. **The contacts' wrench space.** Point contacts at `p_j` apply wrenches `[f; (p_j − o) × f]`
//!    only: two of them can apply no torque about the line through them (their grasp matrix has
//!    rank 5). A task wrench `s` with a component outside the span of the grasp matrix `G`
//!    (`‖s − P s‖ > 1e-9`, `P` the projection on the range of `G`) has α = 0 whatever the hand
//!    does. For two contacts the message gives the distance of the torque origin (the object's
//!    centre of mass) from their line: a pure force on an object held between two point
//!    contacts is balanced only when its line of action meets theirs. Soft contacts
//!    (`metric.torsional_friction`) or a further contact change it.
//! 2. **The hand's mechanics.** Otherwise each joint of the contacts' chains is made rigid in
//!    turn ([`crate::hand::passive`]) and the direction solved again: a joint whose rigidity
//!    gives α > 0 is one the file's actuators (and the declared constraints) cannot balance. The
//!    message names it with the fixed tendon that couples it, and the α each candidate
//!    declaration gives: the joint rigid, a stop between the coupled joints where the pose is
//!    on it, the joint limits where a chain joint rests on one.

use super::assemble::{metric_problem, Score};
use super::contacts::SceneContact;
use super::file::MetricSettings;
use super::scene::Scene;
use super::GraspError;
use crate::hand::passive::PASSIVE_TOLERANCE;
use crate::hand::{HandModel, JointKind, PassiveSpec};
use crate::metric::{direction_solver, Backend, DirectionStatus, Problem};
use nalgebra::{DMatrix, Vector6};

/// α below which a direction counts as zero (N or N·m per unit).
const ZERO: f64 = 1e-9;

/// The part of the unit wrench `s` that no combination of the contacts' wrenches gives
/// (`s − P s`, `P` the projection on the range of the grasp matrix, torsion included).
fn outside_wrench_space(problem: &Problem, s: &Vector6<f64>) -> Vector6<f64> {
    let contacts = problem.contacts();
    let mut columns: Vec<Vector6<f64>> = Vec::new();
    for (j, contact) in contacts.iter().enumerate() {
        let w = problem.wrench_map(j);
        columns.extend((0..3).map(|k| w.column(k).into_owned()));
        if contact.is_soft() {
            columns.push(problem.torsion_wrench(j));
        }
    }
    let mut g = DMatrix::zeros(6, columns.len());
    for (k, c) in columns.iter().enumerate() {
        g.set_column(k, c);
    }
    let svd = g.svd(true, false);
    let Some(u) = svd.u else {
        return Vector6::zeros();
    };
    let largest = svd.singular_values.max();
    let mut projected = Vector6::zeros();
    for (k, &sigma) in svd.singular_values.iter().enumerate() {
        if sigma > 1e-9 * largest.max(1e-300) {
            let uk = u.column(k);
            projected += uk * uk.dot(s);
        }
    }
    s - projected
}

fn name(model: &HandModel, j: usize) -> String {
    model.joints[j].name.clone().unwrap_or_default()
}

/// The hinges and slides on the chains of the contacts' bodies, each contact's from its body
/// to the root (the joint nearest a contact first).
fn chain_joints(model: &HandModel, contacts: &[SceneContact]) -> Vec<usize> {
    let mut joints = Vec::new();
    for c in contacts {
        let mut b = Some(c.body);
        while let Some(id) = b {
            for &j in &model.bodies[id].joints {
                let movable = matches!(model.joints[j].kind, JointKind::Hinge | JointKind::Slide);
                if movable && model.joints[j].name.is_some() && !joints.contains(&j) {
                    joints.push(j);
                }
            }
            b = model.bodies[id].parent;
        }
    }
    joints
}

/// α along `s` with `extra` passive constraints added to the settings' (`None` when the
/// declaration cannot be used at this pose, e.g. a stop the pose is past).
fn alpha_with(
    scene: &Scene,
    contacts: &[SceneContact],
    settings: &MetricSettings,
    extra: &PassiveSpec,
    s: &Vector6<f64>,
) -> Option<f64> {
    let mut settings = settings.clone();
    settings.passive.extend(extra);
    let (problem, _) = metric_problem(scene, contacts, &settings).ok()?;
    let mut solver = direction_solver(&problem, Backend::Auto).ok()?;
    let solution = solver.solve_direction(s);
    match solution.status {
        DirectionStatus::Optimal => solution.alpha,
        DirectionStatus::Unbounded => Some(f64::INFINITY),
        _ => None,
    }
}

fn newtons(alpha: f64) -> String {
    if alpha.is_infinite() {
        "an unbounded α".to_string()
    } else {
        format!("α = {alpha:.3}")
    }
}

/// Why task wrench `i` of a scored grasp has α = 0 (see the module's documentation); `None`
/// when its α is not 0.
pub fn explain_zero(
    scene: &Scene,
    score: &Score,
    settings: &MetricSettings,
    i: usize,
) -> Result<Option<String>, GraspError> {
    let direction = &score.quality.directions[i];
    if direction.solution.status != DirectionStatus::Optimal
        || direction.solution.alpha.is_none_or(|a| a > ZERO)
    {
        return Ok(None);
    }
    let s = score.wrenches[i] / score.wrenches[i].norm();
    let outside = outside_wrench_space(&score.problem, &s);
    if outside.norm() > 1e-9 {
        let contacts = score.problem.contacts();
        let line = if contacts.len() == 2 {
            let (p, q) = (contacts[0].position, contacts[1].position);
            let o = score.problem.wrench_origin();
            let e = (q - p).normalize();
            let d = (o - p).cross(&e).norm();
            format!(
                ": two point contacts apply no torque about the line through them, which passes {d:.2e} m from the centre of mass"
            )
        } else {
            String::new()
        };
        return Ok(Some(format!(
            "task wrench {i} is outside the wrench space of {} point contacts{line}; soft contacts (metric.torsional_friction, e.g. 0.005 m) or another contact change it",
            contacts.len()
        )));
    }
    let model = &scene.world.hand;
    let declared = super::assemble::passive_constraints(scene, settings)?;
    let contacts = &score.contacts;
    let q = |j: usize| scene.state.qpos[model.joints[j].qpos_address];
    for j in chain_joints(model, contacts) {
        if declared.rigid.contains(&j) {
            continue;
        }
        let rigid = PassiveSpec {
            rigid: vec![name(model, j)],
            ..Default::default()
        };
        let Some(alpha) = alpha_with(scene, contacts, settings, &rigid, &s) else {
            continue;
        };
        if alpha <= ZERO {
            continue;
        }
        let mut options = vec![format!(
            "--rigid {} gives {}",
            name(model, j),
            newtons(alpha)
        )];
        let mut coupling = String::new();
        for tendon in &model.tendons {
            let [(a, _), (b, _)] = tendon.coefficients.as_slice() else {
                continue;
            };
            let other = match (*a == j, *b == j) {
                (true, _) => *b,
                (_, true) => *a,
                _ => continue,
            };
            coupling = format!(
                " (the fixed tendon {} couples it to {})",
                tendon.name.as_deref().unwrap_or("(unnamed)"),
                name(model, other)
            );
            let (nj, no) = (name(model, j), name(model, other));
            if (q(j) - q(other)).abs() > PASSIVE_TOLERANCE {
                options.push(format!(
                    "a stop --inequality '{nj} <= {no}' (or '{no} <= {nj}') acts only where {nj} = {no}, and here {nj} = {:.4}, {no} = {:.4}",
                    q(j),
                    q(other)
                ));
                continue;
            }
            for text in [format!("{nj} <= {no}"), format!("{no} <= {nj}")] {
                let stop = PassiveSpec {
                    inequalities: vec![text.clone()],
                    ..Default::default()
                };
                if let Some(a) = alpha_with(scene, contacts, settings, &stop, &s) {
                    if a > ZERO {
                        options.push(format!("--inequality '{text}' gives {}", newtons(a)));
                    }
                }
            }
        }
        if !declared.joint_limits {
            let limits = PassiveSpec {
                joint_limits: true,
                ..Default::default()
            };
            if let Some(a) = alpha_with(scene, contacts, settings, &limits, &s) {
                if a > ZERO {
                    options.push(format!("--joint-limits gives {}", newtons(a)));
                }
            }
        }
        return Ok(Some(format!(
            "task wrench {i} is 0: the file's actuators cannot balance joint {}{coupling} against the contact forces; {}",
            name(model, j),
            options.join("; ")
        )));
    }
    Ok(Some(format!(
        "task wrench {i} is 0: no contact forces within the friction cones balance it with the joints' torque limits, and no single rigid joint changes that"
    )))
}
