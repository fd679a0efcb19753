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

use super::model::{
    Actuator, ActuatorTarget, Body, FixedTendon, Geom, GeomShape, HandModel, Joint, JointKind,
};
use super::HandError;
use nalgebra::{UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// The 1-based line of the first `<tag ... name="name"` in `text`, for error messages.
fn line_of(text: &str, tag: &str, name: &str) -> u32 {
    let needle = format!("name=\"{name}\"");
    text.lines()
        .position(|l| l.contains(&format!("<{tag}")) && l.contains(&needle))
        .map_or(0, |i| i as u32 + 1)
}

/// Loads a URDF file as a hand model (its pads found as for MJCF).
pub fn load_urdf(path: &Path) -> Result<HandModel, HandError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|cause| HandError::Io {
        path: file.clone(),
        cause,
    })?;
    let robot = urdf_rs::read_from_string(&text).map_err(|e| HandError::Xml {
        path: file.clone(),
        message: e.to_string(),
    })?;
    let element = |tag: &str, name: &str, message: String| HandError::Element {
        path: file.clone(),
        line: line_of(&text, tag, name),
        element: tag.to_string(),
        message,
    };
    let links: HashMap<&str, usize> = robot
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.as_str(), i))
        .collect();
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    for (j, joint) in robot.joints.iter().enumerate() {
        let Some(&p) = links.get(joint.parent.link.as_str()) else {
            return Err(element(
                "joint",
                &joint.name,
                format!("its parent link `{}` does not exist", joint.parent.link),
            ));
        };
        let Some(&c) = links.get(joint.child.link.as_str()) else {
            return Err(element(
                "joint",
                &joint.name,
                format!("its child link `{}` does not exist", joint.child.link),
            ));
        };
        if parent_joint[c].is_some() {
            return Err(element(
                "joint",
                &joint.name,
                format!("link `{}` is the child of two joints", joint.child.link),
            ));
        }
        if p == c {
            return Err(element(
                "joint",
                &joint.name,
                "a joint cannot connect a link to itself".into(),
            ));
        }
        parent_joint[c] = Some(j);
    }
    let roots: Vec<usize> = (0..robot.links.len())
        .filter(|&l| parent_joint[l].is_none())
        .collect();
    let [root] = roots[..] else {
        return Err(HandError::Xml {
            path: file.clone(),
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
        let (pos, quat, joint) = match parent_joint[link] {
            None => (Vector3::zeros(), UnitQuaternion::identity(), None),
            Some(j) => {
                let o = &robot.joints[j].origin;
                let [r, p, y] = *o.rpy;
                (
                    Vector3::from(*o.xyz),
                    UnitQuaternion::from_euler_angles(r, p, y),
                    Some(j),
                )
            }
        };
        model.bodies.push(Body {
            name: Some(robot.links[link].name.clone()),
            parent: Some(parent_body),
            pos,
            quat,
            joints: Vec::new(),
        });
        if let Some(j) = joint {
            let urdf = &robot.joints[j];
            let kind = match &urdf.joint_type {
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                    Some(JointKind::Hinge)
                }
                urdf_rs::JointType::Prismatic => Some(JointKind::Slide),
                urdf_rs::JointType::Floating => Some(JointKind::Free),
                urdf_rs::JointType::Fixed => None,
                other => {
                    return Err(element(
                        "joint",
                        &urdf.name,
                        format!("{other:?} joints are not supported"),
                    ))
                }
            };
            if let Some(kind) = kind {
                let axis = Vector3::from(*urdf.axis.xyz)
                    .try_normalize(0.0)
                    .ok_or_else(|| {
                        element("joint", &urdf.name, "its axis must not be zero".into())
                    })?;
                let limited = matches!(
                    urdf.joint_type,
                    urdf_rs::JointType::Revolute | urdf_rs::JointType::Prismatic
                );
                let range =
                    (limited && urdf.limit.lower.is_finite() && urdf.limit.upper.is_finite())
                        .then_some([urdf.limit.lower, urdf.limit.upper]);
                let index = model.joints.len();
                model.joints.push(Joint {
                    name: Some(urdf.name.clone()),
                    kind,
                    body: id,
                    pos: Vector3::zeros(),
                    axis,
                    reference: 0.0,
                    range,
                    qpos_address: model.nq,
                    dof_address: model.nv,
                });
                model.nq += kind.nq();
                model.nv += kind.nv();
                model.bodies[id].joints.push(index);
                joint_of.insert(urdf.name.as_str(), index);
            }
        }
        add_geoms(&mut model, &robot.links[link], id, path, &element)?;
        for joint in robot.joints.iter().rev() {
            if joint.parent.link == robot.links[link].name {
                stack.push((links[joint.child.link.as_str()], id));
            }
        }
    }
    if let Some(l) = body_of.iter().position(|&b| b == usize::MAX) {
        let name = &robot.links[l].name;
        return Err(element(
            "link",
            name,
            format!(
                "link `{name}` cannot be reached from the root link `{}`: the joints form a cycle",
                robot.links[root].name
            ),
        ));
    }
    // Motors and mimic couplings.
    let mut followers: HashMap<usize, Vec<(usize, f64)>> = HashMap::new();
    for urdf in &robot.joints {
        if let (Some(m), Some(&me)) = (&urdf.mimic, joint_of.get(urdf.name.as_str())) {
            let master = *joint_of.get(m.joint.as_str()).ok_or_else(|| {
                element(
                    "joint",
                    &urdf.name,
                    format!("mimics unknown joint `{}`", m.joint),
                )
            })?;
            followers
                .entry(master)
                .or_default()
                .push((me, m.multiplier.unwrap_or(1.0)));
        }
    }
    for urdf in &robot.joints {
        let Some(&j) = joint_of.get(urdf.name.as_str()) else {
            continue;
        };
        if urdf.mimic.is_some() || model.joints[j].kind.nv() != 1 || urdf.limit.effort <= 0.0 {
            continue;
        }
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
            force_range: Some([-urdf.limit.effort, urdf.limit.effort]),
            muscle_force: None,
        });
    }
    super::finish_model(&mut model, path)?;
    Ok(model)
}

fn add_geoms(
    model: &mut HandModel,
    link: &urdf_rs::Link,
    body: usize,
    path: &Path,
    element: &dyn Fn(&str, &str, String) -> HandError,
) -> Result<(), HandError> {
    let shapes = link
        .collision
        .iter()
        .map(|c| (&c.name, &c.origin, &c.geometry, true))
        .chain(
            link.visual
                .iter()
                .map(|v| (&v.name, &v.origin, &v.geometry, false)),
        );
    for (name, origin, geometry, collision) in shapes {
        let shape = match geometry {
            urdf_rs::Geometry::Box { size } => GeomShape::Box {
                half_extents: Vector3::from(**size) / 2.0,
            },
            urdf_rs::Geometry::Cylinder { radius, length } => GeomShape::Cylinder {
                radius: *radius,
                half_length: length / 2.0,
            },
            urdf_rs::Geometry::Capsule { radius, length } => GeomShape::Capsule {
                radius: *radius,
                half_length: length / 2.0,
            },
            urdf_rs::Geometry::Sphere { radius } => GeomShape::Sphere { radius: *radius },
            urdf_rs::Geometry::Mesh { filename, scale } => {
                if filename.starts_with("package://") {
                    return Err(element(
                        "link",
                        &link.name,
                        format!("mesh `{filename}`: package:// paths cannot be resolved here; give a path relative to the URDF"),
                    ));
                }
                let file = path
                    .parent()
                    .unwrap_or(Path::new("."))
                    .join(filename.trim_start_matches("file://"));
                let loaded = crate::object::load_mesh(&file, 1.0)
                    .map_err(|e| element("link", &link.name, e.to_string()))?;
                let s = scale.as_ref().map_or([1.0; 3], |v| **v);
                let mut mesh = loaded.mesh;
                for v in &mut mesh.vertices {
                    for k in 0..3 {
                        v[k] *= s[k];
                    }
                }
                GeomShape::Mesh(Arc::new(crate::object::repair(&mesh).0))
            }
        };
        let [r, p, y] = *origin.rpy;
        model.geoms.push(Geom {
            name: name.clone(),
            body,
            shape,
            pos: Vector3::from(*origin.xyz),
            quat: UnitQuaternion::from_euler_angles(r, p, y),
            collision,
            contype: collision as u32,
            conaffinity: collision as u32,
        });
    }
    Ok(())
}
