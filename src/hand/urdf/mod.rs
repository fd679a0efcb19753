//! URDF (through urdf-rs): links, revolute / continuous / prismatic / fixed / floating joints,
//! limits, `effort` as a bidirectional joint motor, `mimic` as a coupling, collision and visual
//! geometry.
//!
//! The root link (the one that is no joint's child) hangs from the world. A joint's origin
//! (`xyz`, and `rpy`: roll, pitch, yaw about the fixed x, y, z axes, `R = Rz(y) Ry(p) Rx(r)`)
//! places its child link's frame in its parent's; the joint's axis is in the child's frame. A
//! joint with `effort > 0` gets a motor with force range `[−effort, effort]`; a joint that
//! mimics another (`q = multiplier · q_master + offset`) gets no motor of its own: the master's
//! motor drives a fixed tendon with coefficients 1 on the master and `multiplier` on every
//! mimicking joint, as MJCF couples the Shadow hand's J1 and J2.
//!
//! Every number is checked as in MJCF ([`crate::numbers`]): NaN or infinite origins, axes and
//! sizes, sizes that are not positive, limits with `lower > upper`, a negative `effort`, a
//! repeated link or joint name, a mimic of itself or of a joint that mimics another (which
//! includes every mimic cycle) are errors naming the file, the line and the element. A moving
//! joint without an effort limit gets no motor and a warning in [`HandModel::warnings`].

mod actuation;
mod geometry;
mod outline;

use super::model::{Body, HandModel, Joint, JointKind};
use super::packages::Packages;
use super::HandError;
use crate::numbers::{check_all, check_range, Quantity};
use nalgebra::{UnitQuaternion, Vector3};
use outline::Outline;
use std::collections::HashMap;
use std::path::Path;

pub use outline::MAX_URDF_DEPTH;

/// Longest urdf-rs message kept (its messages may carry a whole attribute value).
const MAX_MESSAGE: usize = 300;

/// Makes errors about one URDF file's elements, with their lines.
pub(super) struct Locator<'a> {
    file: String,
    outline: &'a Outline,
}

impl Locator<'_> {
    /// An error about `<tag name="name">`.
    pub fn error(&self, tag: &str, name: &str, message: impl Into<String>) -> HandError {
        HandError::Element {
            path: self.file.clone(),
            line: self.outline.line(tag, name),
            element: tag.to_string(),
            message: message.into(),
        }
    }

    /// Where `<tag name="name">` is, for warnings.
    pub fn place(&self, tag: &str, name: &str) -> String {
        format!("{}:{}", self.file, self.outline.line(tag, name))
    }
}

/// A pose's translation and rotation, checked: `xyz` lengths, `rpy` angles.
pub(super) fn pose(o: &urdf_rs::Pose) -> Result<(Vector3<f64>, UnitQuaternion<f64>), String> {
    check_all(&*o.xyz, Quantity::Length).map_err(|m| format!("origin xyz: {m}"))?;
    check_all(&*o.rpy, Quantity::Angle).map_err(|m| format!("origin rpy: {m}"))?;
    let [r, p, y] = *o.rpy;
    Ok((
        Vector3::from(*o.xyz),
        UnitQuaternion::from_euler_angles(r, p, y),
    ))
}

/// Reads a URDF's text (`path` names it and locates its mesh files; `packages` resolves
/// `package://` mesh paths).
pub(super) fn from_text(
    path: &Path,
    text: &str,
    packages: &Packages,
) -> Result<HandModel, HandError> {
    let outline = Outline::read(path, text)?;
    let file = path.display().to_string();
    let robot = urdf_rs::read_from_string(text).map_err(|e| HandError::Xml {
        path: file.clone(),
        message: e.to_string().chars().take(MAX_MESSAGE).collect(),
    })?;
    let at = Locator {
        file: file.clone(),
        outline: &outline,
    };
    if robot.links.is_empty() {
        return Err(HandError::Xml {
            path: file,
            message: "the robot has no links: a hand is links joined by joints".into(),
        });
    }
    let mut links: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if links.insert(l.name.as_str(), i).is_some() {
            return Err(at.error(
                "link",
                &l.name,
                format!("repeated link name `{}`: names must be unique", l.name),
            ));
        }
    }
    let mut joint_names = std::collections::HashSet::new();
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    for (j, joint) in robot.joints.iter().enumerate() {
        let fail = |message: String| at.error("joint", &joint.name, message);
        if !joint_names.insert(joint.name.as_str()) {
            return Err(fail(format!(
                "repeated joint name `{}`: names must be unique",
                joint.name
            )));
        }
        let Some(&p) = links.get(joint.parent.link.as_str()) else {
            return Err(fail(format!(
                "its parent link `{}` does not exist",
                joint.parent.link
            )));
        };
        let Some(&c) = links.get(joint.child.link.as_str()) else {
            return Err(fail(format!(
                "its child link `{}` does not exist",
                joint.child.link
            )));
        };
        if parent_joint[c].is_some() {
            return Err(fail(format!(
                "link `{}` is the child of two joints",
                joint.child.link
            )));
        }
        if p == c {
            return Err(fail("a joint cannot connect a link to itself".into()));
        }
        parent_joint[c] = Some(j);
        child_joints[p].push(j);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    let [root] = roots[..] else {
        return Err(HandError::Xml {
            path: file,
            message: format!(
                "the links must form one tree: found {} root links (links that are no joint's child){}",
                roots.len(),
                if roots.is_empty() { ", so the joints form a cycle" } else { "" }
            ),
        });
    };
    let mut model = HandModel::world_only();

    // Depth-first from the root, so that every parent precedes its children.
    let mut body_of = vec![usize::MAX; robot.links.len()];
    let mut joint_of: HashMap<&str, usize> = HashMap::new();
    let mut stack = vec![(root, 0usize)];
    while let Some((link, parent_body)) = stack.pop() {
        let id = model.bodies.len();
        body_of[link] = id;
        let (pos, quat) = match parent_joint[link] {
            None => (Vector3::zeros(), UnitQuaternion::identity()),
            Some(j) => pose(&robot.joints[j].origin)
                .map_err(|m| at.error("joint", &robot.joints[j].name, m))?,
        };
        model.bodies.push(Body {
            name: Some(robot.links[link].name.clone()),
            parent: Some(parent_body),
            pos,
            quat,
            joints: Vec::new(),
        });
        if let Some(j) = parent_joint[link] {
            let urdf = &robot.joints[j];
            if let Some(joint) =
                joint(urdf, id, &model).map_err(|m| at.error("joint", &urdf.name, m))?
            {
                let index = model.joints.len();
                model.nq += joint.kind.nq();
                model.nv += joint.kind.nv();
                model.joints.push(joint);
                model.bodies[id].joints.push(index);
                joint_of.insert(urdf.name.as_str(), index);
            }
        }
        geometry::add_geoms(&mut model, &robot.links[link], id, path, packages, &at)?;
        for &j in child_joints[link].iter().rev() {
            stack.push((links[robot.joints[j].child.link.as_str()], id));
        }
    }
    if let Some(l) = body_of.iter().position(|&b| b == usize::MAX) {
        let name = &robot.links[l].name;
        return Err(at.error(
            "link",
            name,
            format!(
                "link `{name}` cannot be reached from the root link `{}`: the joints form a cycle",
                robot.links[root].name
            ),
        ));
    }
    actuation::add_motors(&mut model, &robot, &joint_of, &at)?;
    super::finish_model(&mut model, path)?;
    Ok(model)
}

/// The model joint of a URDF joint on body `body` (none for a fixed joint), its axis and
/// limits checked.
fn joint(urdf: &urdf_rs::Joint, body: usize, model: &HandModel) -> Result<Option<Joint>, String> {
    let kind = match &urdf.joint_type {
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Hinge,
        urdf_rs::JointType::Prismatic => JointKind::Slide,
        urdf_rs::JointType::Floating => JointKind::Free,
        urdf_rs::JointType::Fixed => return Ok(None),
        other => return Err(format!("{other:?} joints are not supported")),
    };
    check_all(&*urdf.axis.xyz, Quantity::Factor).map_err(|m| format!("axis: {m}"))?;
    let axis = Vector3::from(*urdf.axis.xyz)
        .try_normalize(0.0)
        .ok_or("its axis must not be zero")?;
    let limited = matches!(
        urdf.joint_type,
        urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic
    );
    let quantity = if kind == JointKind::Slide {
        Quantity::Length
    } else {
        Quantity::Angle
    };
    let (lower, upper) = (urdf.limit.lower, urdf.limit.upper);
    if lower.is_nan() || upper.is_nan() || lower > upper {
        return Err(format!(
            "limit: lower = {lower} and upper = {upper} must be numbers with lower ≤ upper"
        ));
    }
    // URDF 1.2 writes an absent limit as ±inf: no range.
    let range = if limited && lower.is_finite() && upper.is_finite() {
        Some(check_range(lower, upper, quantity).map_err(|m| format!("limit: {m}"))?)
    } else {
        None
    };
    Ok(Some(Joint {
        name: Some(urdf.name.clone()),
        kind,
        body,
        pos: Vector3::zeros(),
        axis,
        reference: 0.0,
        range,
        qpos_address: model.nq,
        dof_address: model.nv,
    }))
}
