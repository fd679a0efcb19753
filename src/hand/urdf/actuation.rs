//! URDF efforts as joint motors and mimics as couplings.

use super::super::model::{Actuator, ActuatorTarget, FixedTendon, HandModel};
use super::super::HandError;
use super::Locator;
use crate::numbers::{check, Quantity};
use std::collections::HashMap;

/// Adds a motor for every moving joint with an effort limit (driving a fixed tendon over the
/// joints that mimic it, if any), and a warning for each moving joint without one.
pub(super) fn add_motors(
    model: &mut HandModel,
    robot: &urdf_rs::Robot,
    joint_of: &HashMap<&str, usize>,
    at: &Locator,
) -> Result<(), HandError> {
    let mimics: HashMap<&str, &str> = robot
        .joints
        .iter()
        .filter_map(|j| Some((j.name.as_str(), j.mimic.as_ref()?.joint.as_str())))
        .collect();
    let mut followers: HashMap<usize, Vec<(usize, f64)>> = HashMap::new();
    for urdf in &robot.joints {
        let (Some(m), Some(&me)) = (&urdf.mimic, joint_of.get(urdf.name.as_str())) else {
            continue;
        };
        let fail = |message: String| at.error("joint", &urdf.name, message);
        if m.joint == urdf.name {
            return Err(fail(
                "mimics itself: a mimic names the joint that drives it".into(),
            ));
        }
        let master = *joint_of.get(m.joint.as_str()).ok_or_else(|| {
            fail(format!(
                "mimics `{}`, which is not a moving joint of the robot",
                m.joint
            ))
        })?;
        if let Some(next) = mimics.get(m.joint.as_str()) {
            return Err(fail(format!(
                "mimics `{}`, which itself mimics `{next}`: mimic the joint that drives them directly (a chain of mimics may close into a cycle)",
                m.joint
            )));
        }
        if model.joints[me].kind.nv() != 1 || model.joints[master].kind.nv() != 1 {
            return Err(fail(
                "only revolute, continuous and prismatic joints can mimic or be mimicked".into(),
            ));
        }
        let multiplier = check(m.multiplier.unwrap_or(1.0), Quantity::Factor)
            .map_err(|e| fail(format!("mimic multiplier: {e}")))?;
        check(m.offset.unwrap_or(0.0), Quantity::Angle)
            .map_err(|e| fail(format!("mimic offset: {e}")))?;
        followers.entry(master).or_default().push((me, multiplier));
    }
    for urdf in &robot.joints {
        let Some(&j) = joint_of.get(urdf.name.as_str()) else {
            continue;
        };
        if urdf.mimic.is_some() || model.joints[j].kind.nv() != 1 {
            continue;
        }
        let effort = urdf.limit.effort;
        if effort.is_nan() || effort < 0.0 {
            return Err(at.error(
                "joint",
                &urdf.name,
                format!("limit effort = {effort}: an effort limit is a force or torque ≥ 0"),
            ));
        }
        // URDF 1.0 writes an absent effort as 0, URDF 1.2 as +inf: neither is a motor.
        if effort == 0.0 || effort.is_infinite() {
            model.warnings.push(format!(
                "{}: joint `{}` has no effort limit, so no motor drives it: give <limit effort=\"…\"> (N·m or N) for the metric",
                at.place("joint", &urdf.name),
                urdf.name
            ));
            continue;
        }
        check(effort, Quantity::Force)
            .map_err(|m| at.error("joint", &urdf.name, format!("limit effort: {m}")))?;
        let target = match followers.get(&j) {
            None => ActuatorTarget::Joint(j),
            Some(f) => {
                let mut coefficients = vec![(j, 1.0)];
                coefficients.extend(f.iter().copied());
                model.tendons.push(FixedTendon {
                    name: Some(format!("{}_coupling", urdf.name)),
                    coefficients,
                });
                ActuatorTarget::FixedTendon(model.tendons.len() - 1)
            }
        };
        model.actuators.push(Actuator {
            name: Some(urdf.name.clone()),
            target,
            gear: 1.0,
            force_range: Some([-effort, effort]),
            muscle_force: None,
            position_servo: false,
        });
    }
    Ok(())
}
