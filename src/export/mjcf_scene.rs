//! A grasp as a MuJoCo scene (MJCF) that holds in simulation.
//!
//! The scene includes the hand file unchanged (`<include>` by a path relative to the scene),
//! so its world frame is the hand file's world frame; the grasp's scene frame is `base_pose`
//! of it, and the object, a free body, is placed at `base_pose⁻¹ ∘ object_pose`. The object is
//! the mesh tendongrasp uses (scaled and repaired, written into the file), with an explicit
//! inertial: its mass at its volume centroid with the inertia tensor of a uniform solid
//! ([`crate::object::MassProperties`]). It has contact priority 1, so its contact parameters
//! govern hand–object contacts: sliding friction μ of the grasp's metric, condim 3 (point
//! contacts with friction) or, with torsional friction γ > 0, condim 4 with γ; and stiff
//! contacts (`solref 0.005 1`, `solimp 0.5 0.99 0.0001`, as the Shadow hand's own model has) so
//! that the grip does not sink in. There is no floor, and gravity is switched off
//! (`<option gravity="0 0 0">`, with the `implicitfast` integrator, which treats the servos'
//! damping implicitly so that stiff servos on light fingers stay stable, and elliptic friction
//! cones with `impratio` 10, as MuJoCo Menagerie's Shadow hand and DexGraspBench simulate
//! grasps: MuJoCo's soft friction creeps less).
//!
//! **Servos.** A hand whose actuators are force motors or muscles goes limp in simulation. Every
//! hinge or slide joint that no position servo of the hand file reaches (a `<position>` on the
//! joint or on a fixed tendon through it) gets one: `<position joint kp kv>`, force
//! `kp (ctrl − q) − kv q̇`, with the gains stated in the file. The keyframe `grasp` holds the
//! grasp's qpos (the hand's, then the object's position and quaternion) and every servo's
//! target: the joint values `q + Δq` that move each contact `squeeze` metres along its normal
//! into the object ([`super::squeezed_qpos`]; without a squeeze the servos only hold the pose,
//! and grip with whatever force the contacts' overlap makes), clipped to the joint's range, for
//! an added servo; the actuator's length `gear · L` there (`L` the joint value, or `Σ cᵢ qᵢ` for a
//! fixed tendon) for one of the file's; the file's other actuators get 0.

use super::xml::{escape, numbers};
use super::ExportError;
use crate::grasp::{MetricSettings, Scene, SceneContact};
use crate::hand::{ActuatorTarget, JointKind};
use crate::object::{repair, MassProperties};
use std::fmt::Write;

/// The default stiffness of an added servo: N·m/rad on a hinge, N/m on a slide (5, as
/// DexGraspBench's hands use).
pub const DEFAULT_SERVO_KP: f64 = 5.0;

/// The default damping of an added servo: N·m·s/rad on a hinge, N·s/m on a slide (a time
/// constant `kv / kp` of 20 ms).
pub const DEFAULT_SERVO_KV: f64 = 0.1;

/// The default density of the object (kg/m³) when no mass is given.
pub const DEFAULT_DENSITY: f64 = 500.0;

/// The object's contact `solref` (time constant s, damping ratio).
const OBJECT_SOLREF: [f64; 2] = [0.005, 1.0];

/// The object's contact `solimp` (d0, d_width, width m).
const OBJECT_SOLIMP: [f64; 3] = [0.5, 0.99, 0.0001];

/// MuJoCo's default torsional and rolling friction coefficients (m), written where the
/// contact's dimension does not use them.
const MUJOCO_DEFAULT_TORSION: f64 = 0.005;
const MUJOCO_DEFAULT_ROLLING: f64 = 0.0001;

/// Self-overlap (m) at the grasp's pose worth a warning.
const SELF_OVERLAP_WARNING: f64 = 1e-4;

/// The name of the object's body (and, with suffixes, of its joint, mesh and geom).
pub const OBJECT_NAME: &str = "tendongrasp_object";

/// Gains of the position servos added to joints that no servo holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoGains {
    /// Stiffness `kp` (N·m/rad or N/m).
    pub kp: f64,
    /// Damping `kv` (N·m·s/rad or N·s/m).
    pub kv: f64,
}

impl Default for ServoGains {
    fn default() -> Self {
        ServoGains {
            kp: DEFAULT_SERVO_KP,
            kv: DEFAULT_SERVO_KV,
        }
    }
}

/// The object's mass: given, or from a uniform density and the mesh's volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObjectMass {
    /// The mass (kg).
    Mass(f64),
    /// The density (kg/m³).
    Density(f64),
}

/// How to write the scene.
#[derive(Debug, Clone)]
pub struct SceneOptions {
    /// The hand file as the scene's `<include>` names it (relative to the scene's folder).
    pub hand_file: String,
    /// Where the scene will be written (the hand's asset folders are written relative to it).
    pub scene_file: std::path::PathBuf,
    /// The added servos' gains.
    pub gains: ServoGains,
    /// The object's mass.
    pub mass: ObjectMass,
    /// How far (m) the servo targets move each contact into the object.
    pub squeeze: f64,
}

/// The default squeeze (m).
pub const DEFAULT_SQUEEZE: f64 = 0.0;

/// A written scene and what it holds the grasp with.
#[derive(Debug, Clone)]
pub struct MjcfScene {
    /// The MJCF text.
    pub xml: String,
    /// The joints that got a servo of their own.
    pub added_servos: Vec<String>,
    /// The hand file's position servos, set to hold the grasp.
    pub file_servos: Vec<String>,
    /// The object's mass (kg).
    pub object_mass: f64,
    /// What does not hold (joints without a name, ball joints).
    pub warnings: Vec<String>,
}

/// The MJCF scene of a posed grasp whose hand is an MJCF file (see the module documentation);
/// `contacts` are the grasp's (the squeeze moves them), `settings` gives their friction.
pub fn mjcf_scene(
    scene: &Scene,
    contacts: &[SceneContact],
    settings: &MetricSettings,
    options: &SceneOptions,
) -> Result<MjcfScene, ExportError> {
    let world = &scene.world;
    let hand = &world.hand;
    let qpos = &scene.state.qpos;
    let mut warnings = Vec::new();
    let squeezed = super::squeezed_qpos(scene, contacts, options.squeeze);
    let target = |j: usize| squeezed[hand.joints[j].qpos_address];
    let (overlap, pair) = scene
        .state
        .self_penetration(hand, &hand.self_collision_pairs());
    if let Some([a, b]) = pair.filter(|_| overlap > SELF_OVERLAP_WARNING) {
        let body = |g: usize| {
            hand.bodies[hand.geoms[g].body]
                .name
                .clone()
                .unwrap_or_else(|| format!("body {}", hand.geoms[g].body))
        };
        warnings.push(format!(
            "{}: at the grasp's pose the hand's geoms on {} and {} overlap by {:.2} mm: MuJoCo will push them apart, and the fingers may push the object",
            world.hand_path.display(),
            body(a),
            body(b),
            overlap * 1e3
        ));
    }

    // The file's servos, and the joints they hold.
    let mut held = vec![false; hand.joints.len()];
    let mut ctrl = vec![0.0; hand.actuators.len()];
    let mut file_servos = Vec::new();
    for (a, actuator) in hand.actuators.iter().enumerate() {
        if !actuator.position_servo {
            continue;
        }
        let length = match actuator.target {
            ActuatorTarget::Joint(j) => {
                held[j] = true;
                target(j)
            }
            ActuatorTarget::FixedTendon(t) => {
                let mut length = 0.0;
                for &(j, c) in &hand.tendons[t].coefficients {
                    held[j] |= c != 0.0;
                    length += c * target(j);
                }
                length
            }
            ActuatorTarget::SpatialTendon(_) => {
                return Err(ExportError::Unsupported(format!(
                    "{}: actuator {} is a position servo on a spatial tendon, whose target length the scene cannot set",
                    world.hand_path.display(),
                    actuator_label(actuator.name.as_deref(), a)
                )))
            }
        };
        ctrl[a] = actuator.gear * length;
        file_servos.push(actuator_label(actuator.name.as_deref(), a));
    }
    let mut added = Vec::new();
    for (j, joint) in hand.joints.iter().enumerate() {
        if held[j] {
            continue;
        }
        match (joint.kind, &joint.name) {
            (JointKind::Hinge | JointKind::Slide, Some(name)) => {
                added.push((name.clone(), target(j)))
            }
            (JointKind::Hinge | JointKind::Slide, None) => warnings.push(format!(
                "{}: joint {j} has no name, so no servo can be added to it: it will not hold",
                world.hand_path.display()
            )),
            (JointKind::Ball, _) => warnings.push(format!(
                "{}: ball joint {} gets no servo (MuJoCo's position servos act on one degree of freedom): it will not hold",
                world.hand_path.display(),
                joint.name.as_deref().unwrap_or("(unnamed)")
            )),
            // A free joint is the hand's floating base: it stays where the keyframe puts it.
            (JointKind::Free, _) => {}
        }
    }

    // The object: mesh, mass properties, pose in the hand file's frame.
    let mesh = world.object.mesh();
    let (_, report) = repair(mesh);
    if !report.watertight() {
        return Err(ExportError::Unsupported(format!(
            "{}: the object mesh is not watertight, so its mass and inertia (which the scene's free body needs) are undefined: close the mesh",
            world.object_path.display()
        )));
    }
    let mass = match options.mass {
        ObjectMass::Mass(m) => MassProperties::with_mass(mesh, &report, m)?,
        ObjectMass::Density(d) => MassProperties::with_density(mesh, &report, d)?,
    };
    let pose = scene.base_pose.inverse() * world.object_pose;
    let position: [f64; 3] = pose.translation.vector.into();
    let rotation = pose.rotation;
    let quaternion = [rotation.w, rotation.i, rotation.j, rotation.k];
    let i = mass.inertia;
    let inertia = [
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)],
    ];
    let (condim, torsion) = match (settings.friction, settings.torsional_friction) {
        (0.0, _) => (1, MUJOCO_DEFAULT_TORSION),
        (_, gamma) if gamma > 0.0 => (4, gamma),
        _ => (3, MUJOCO_DEFAULT_TORSION),
    };

    let mut x = String::new();
    let base = crate::grasp::Pose::from_isometry(&scene.base_pose);
    let _ = writeln!(
        x,
        "<!-- A grasp as a MuJoCo scene, written by tendongrasp.
  World frame: the hand file's. The grasp's scene frame is the custom numeric
  tendongrasp_base_pose (position, quaternion w x y z) in it; the object is at
  base_pose^-1 * object_pose. No floor, no gravity.
  Object: mass {} kg (explicit inertial: its volume centroid, the uniform solid's inertia),
  friction {} (condim {condim}), contact priority 1.
  Servos added to the {} joints that no position servo of the hand file holds:
  kp = {} (N m/rad or N/m), kv = {} (N m s/rad or N s/m); force kp (ctrl - q) - kv qdot.
  Servo targets squeeze each of the grasp's {} contacts {} mm into the object.
  The keyframe `grasp` sets the grasp's qpos and every servo's target: load it
  (mujoco.mj_resetDataKeyframe(model, data, 0), or the viewer's Simulation > Key > Load). -->",
        mass.mass,
        settings.friction,
        added.len(),
        options.gains.kp,
        options.gains.kv,
        contacts.len(),
        options.squeeze * 1e3
    );
    let _ = writeln!(x, "<mujoco model=\"tendongrasp grasp scene\">");
    let _ = writeln!(x, "  <include file=\"{}\"/>", escape(&options.hand_file));
    // The hand file's asset folders, restated relative to the scene (MuJoCo resolves them
    // against the main file's folder).
    if !hand.asset_dirs.is_empty() {
        // A later `<compiler>` overrides an earlier one's setting, as in MuJoCo.
        let mut settings: Vec<(&str, &std::path::Path)> = Vec::new();
        for (a, d) in &hand.asset_dirs {
            settings.retain(|(b, _)| b != a);
            settings.push((a, d));
        }
        let dirs: Vec<String> = settings
            .iter()
            .map(|(a, d)| {
                let mut relative = crate::grasp::relative_path(&d.join("."), &options.scene_file);
                if relative.is_empty() {
                    relative = ".".into();
                }
                format!(" {a}=\"{}\"", escape(&relative))
            })
            .collect();
        let _ = writeln!(x, "  <compiler{}/>", dirs.concat());
    }
    let _ = writeln!(x, "  <option gravity=\"0 0 0\" integrator=\"implicitfast\" cone=\"elliptic\" impratio=\"10\"/>");
    let _ = writeln!(x, "  <custom>");
    let _ = writeln!(
        x,
        "    <numeric name=\"tendongrasp_base_pose\" data=\"{}\"/>",
        numbers(base.position.iter().chain(&base.quaternion))
    );
    let _ = writeln!(x, "  </custom>");
    let _ = writeln!(x, "  <asset>");
    let vertices: Vec<f64> = mesh.vertices.iter().flat_map(|v| [v.x, v.y, v.z]).collect();
    let faces: Vec<String> = mesh
        .triangles
        .iter()
        .flat_map(|t| t.map(|k| k.to_string()))
        .collect();
    let _ = writeln!(
        x,
        "    <mesh name=\"{OBJECT_NAME}\" vertex=\"{}\" face=\"{}\"/>",
        numbers(&vertices),
        faces.join(" ")
    );
    let _ = writeln!(x, "  </asset>");
    let _ = writeln!(x, "  <worldbody>");
    let _ = writeln!(
        x,
        "    <body name=\"{OBJECT_NAME}\" pos=\"{}\" quat=\"{}\">",
        numbers(&position),
        numbers(&quaternion)
    );
    let _ = writeln!(x, "      <freejoint name=\"{OBJECT_NAME}_free\"/>");
    let _ = writeln!(
        x,
        "      <inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{}\"/>",
        numbers(mass.center_of_mass.coords.iter()),
        mass.mass,
        numbers(&inertia)
    );
    let _ = writeln!(
        x,
        "      <geom name=\"{OBJECT_NAME}\" type=\"mesh\" mesh=\"{OBJECT_NAME}\" density=\"0\" contype=\"1\" conaffinity=\"1\" priority=\"1\" condim=\"{condim}\" friction=\"{}\" solref=\"{}\" solimp=\"{}\" rgba=\"0.85 0.55 0.3 1\"/>",
        numbers(&[settings.friction, torsion, MUJOCO_DEFAULT_ROLLING]),
        numbers(&OBJECT_SOLREF),
        numbers(&OBJECT_SOLIMP)
    );
    let _ = writeln!(x, "    </body>");
    let _ = writeln!(x, "  </worldbody>");
    if !added.is_empty() {
        let _ = writeln!(x, "  <actuator>");
        for (name, _) in &added {
            let _ = writeln!(
                x,
                "    <position name=\"tendongrasp_hold_{}\" joint=\"{}\" kp=\"{}\" kv=\"{}\"/>",
                escape(name),
                escape(name),
                options.gains.kp,
                options.gains.kv
            );
        }
        let _ = writeln!(x, "  </actuator>");
    }
    let key_qpos: Vec<f64> = qpos
        .iter()
        .copied()
        .chain(position)
        .chain(quaternion)
        .collect();
    let key_ctrl: Vec<f64> = ctrl
        .iter()
        .copied()
        .chain(added.iter().map(|(_, q)| *q))
        .collect();
    let _ = writeln!(x, "  <keyframe>");
    let ctrl_attribute = if key_ctrl.is_empty() {
        String::new()
    } else {
        format!(" ctrl=\"{}\"", numbers(&key_ctrl))
    };
    let _ = writeln!(
        x,
        "    <key name=\"grasp\" qpos=\"{}\"{ctrl_attribute}/>",
        numbers(&key_qpos)
    );
    let _ = writeln!(x, "  </keyframe>");
    let _ = writeln!(x, "</mujoco>");
    Ok(MjcfScene {
        xml: x,
        added_servos: added.into_iter().map(|(n, _)| n).collect(),
        file_servos,
        object_mass: mass.mass,
        warnings,
    })
}

/// An actuator's name, or its index when it has none.
fn actuator_label(name: Option<&str>, index: usize) -> String {
    name.map_or_else(|| format!("#{index}"), str::to_string)
}
