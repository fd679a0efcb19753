//! The paper's two-contact bottle poses (Fu & Pollard 2006, Figs. 1, 2 and 5), each fitted by
//! inverse kinematics from its pad assignment, and the thumb twist of Figs. 4 and 7.
//!
//! The bottle's frame is the paper's: y up along the bottle, z toward the hand, x away from the
//! thumb. Contact **b** (the finger) is at `(+r, y_c, 0)` with inward normal `−x`, contact
//! **a** (the thumb) at `(−r, y_c, 0)` with inward normal `+x`, `r` the bottle's radius and
//! `y_c` the height of its centre of mass: two contacts across the diameter, on a line through
//! the centre of mass (two point contacts apply no torque about that line).

use crate::grasp::{
    ContactSpec, GraspError, GraspFile, MetricSettings, Scene, SceneContact, TargetSpec,
    TargetsFile, World,
};
use crate::hand::{Pad, PadSource, PassiveSpec};
use crate::ik::{fit, IkError};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The bottle's radius (m): the bundled bottle is 65 mm across (`objects/bottle.json`).
pub const BOTTLE_RADIUS: f64 = 0.0325;
/// The height of the bundled bottle's centre of mass above its base (m, `objects/bottle.json`).
pub const BOTTLE_CENTRE_HEIGHT: f64 = 0.098285450898;

/// The two hands of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PaperHand {
    /// The bundled human hand (`hands/human_hand.xml`).
    Human,
    /// The bundled Shadow hand (`hands/shadow_hand.xml`) with the paper's rigid distal joints.
    Shadow,
}

impl PaperHand {
    /// The hand's name in tables.
    pub fn name(self) -> &'static str {
        match self {
            PaperHand::Human => "human",
            PaperHand::Shadow => "Shadow",
        }
    }

    /// The bundled hand file, relative to the project.
    pub fn file(self) -> &'static str {
        match self {
            PaperHand::Human => "hands/human_hand.xml",
            PaperHand::Shadow => "hands/shadow_hand.xml",
        }
    }

    /// The metric settings of the paper: μ = 0.8, point contacts, an 8-sided pyramid; the
    /// Shadow hand's distal joints rigid (its Appendix B: "the distal link and the middle link
    /// are considered as a rigid body with a small angle at the distal joint").
    pub fn settings(self) -> MetricSettings {
        let passive = match self {
            PaperHand::Human => PassiveSpec::default(),
            PaperHand::Shadow => PassiveSpec {
                rigid: ["rh_FFJ1", "rh_MFJ1", "rh_RFJ1", "rh_LFJ1"]
                    .map(String::from)
                    .to_vec(),
                ..PassiveSpec::default()
            },
        };
        MetricSettings {
            passive,
            ..MetricSettings::default()
        }
    }

    /// The abstract contact model's normal-force limit the paper fitted for this hand (N).
    pub fn paper_normal_force(self) -> f64 {
        match self {
            PaperHand::Human => 13.94,
            PaperHand::Shadow => 12.42,
        }
    }

    /// The thumb's distal pad.
    pub fn thumb_pad(self) -> &'static str {
        match self {
            PaperHand::Human => "thumb_distal_pad",
            PaperHand::Shadow => "th_distal_pad",
        }
    }
}

/// One pose: the pads on contacts **b** and **a**, and the fit's start.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseSpec {
    /// "A" … "D".
    pub key: &'static str,
    /// What touches the bottle, in words.
    pub description: &'static str,
    /// The pad on contact **b** (`+x`) and the pad on contact **a** (`−x`).
    pub pads: [&'static str; 2],
    /// The fit's starting base position (m) and quaternion `[w, x, y, z]`.
    pub base: ([f64; 3], [f64; 4]),
    /// The fit's starting joint values (rad).
    pub joints: &'static [(&'static str, f64)],
    /// Joints held at their start (the Shadow hand's rigid distal joints, at a small angle).
    pub locked: &'static [&'static str],
}

/// A pose fitted to the bottle.
#[derive(Clone)]
pub struct FittedPose {
    /// The posed scene.
    pub scene: Scene,
    /// The two contacts, exactly at the targets (the fit puts the pads there to 0.1 mm, 2°).
    pub contacts: Vec<SceneContact>,
    /// The grasp file of the pose (paths relative to where it is written).
    pub grasp: GraspFile,
    /// The fit's largest pad-to-target distance (m).
    pub position_error: f64,
    /// The fit's largest angle between a pad's normal and its target's (rad).
    pub normal_error: f64,
    /// Bodies other than the two pads' within the contact tolerance of the bottle (they are not
    /// contacts of the paper's two-contact grasps).
    pub touching: Vec<String>,
}

/// The largest distance (m) of a fitted pad from its target that a paper pose accepts: the fit
/// aims at 0.1 mm; where a hand cannot reach that, the pose is kept if its pads are within the
/// contact tolerance (1 mm) of their targets.
pub const PAPER_POSITION_TOLERANCE: f64 = crate::grasp::DEFAULT_CONTACT_TOLERANCE;

/// The largest angle (rad) between a fitted pad's normal and its target's that a paper pose
/// accepts (30°): the paper aligned its captured poses to the bottle's axes ("removing the twist
/// of the fingers"), and so do we: the contacts are placed exactly at the targets with the
/// normals ±x, on the pads' bodies, whatever the residual angle of the pad.
pub const PAPER_NORMAL_TOLERANCE: f64 = 30.0 * std::f64::consts::PI / 180.0;

/// The world of a paper experiment: the hand and the bottle at the origin of the paper's frame.
pub fn paper_world(
    hand: PaperHand,
    root: &Path,
    extra_pads: Vec<Pad>,
) -> Result<World, GraspError> {
    let hand_path = root.join(hand.file());
    let mut model = crate::hand::load_hand(&hand_path)?;
    model.pads.extend(extra_pads);
    World::from_hand(
        model,
        hand_path,
        &root.join("objects/bottle.obj"),
        1.0,
        Isometry3::identity(),
    )
}

/// The targets file of a pose: pad `pads[0]` on contact **b**, `pads[1]` on contact **a**.
pub fn targets(
    pads: [&str; 2],
    base: &Isometry3<f64>,
    joints: BTreeMap<String, f64>,
    locked: &[&str],
) -> TargetsFile {
    let y = BOTTLE_CENTRE_HEIGHT;
    let target = |pad: &str, x: f64| TargetSpec {
        pad: pad.to_string(),
        point: [x, y, 0.0],
        normal: Some([-x.signum(), 0.0, 0.0]),
    };
    TargetsFile {
        object_scale: 1.0,
        object_pose: Default::default(),
        frame: Default::default(),
        targets: vec![
            target(pads[0], BOTTLE_RADIUS),
            target(pads[1], -BOTTLE_RADIUS),
        ],
        base_pose: Some(crate::grasp::Pose::from_isometry(base)),
        joints,
        fixed_base: false,
        locked: locked.iter().map(|s| s.to_string()).collect(),
        max_iterations: 1000,
        metric: None,
    }
}

/// The start of a pose spec as an isometry and joint map.
pub fn start(spec: &PoseSpec) -> (Isometry3<f64>, BTreeMap<String, f64>) {
    let (p, q) = spec.base;
    let rotation =
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q[0], q[1], q[2], q[3]));
    let base = Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), rotation);
    let joints = spec
        .joints
        .iter()
        .map(|(j, v)| (j.to_string(), *v))
        .collect();
    (base, joints)
}

/// Fits `targets` in `world` and checks the fitted pose: the result, or why it failed (the
/// fit's own message, or bodies other than the two pads touching the bottle).
pub fn fit_targets(
    world: Arc<World>,
    spec: &TargetsFile,
    settings: &MetricSettings,
    out: &Path,
) -> Result<FittedPose, String> {
    let mut scene = Scene::new(world);
    let targets = spec.scene_targets(&scene).map_err(|e| e.to_string())?;
    let (base, qpos) = spec
        .start(&mut scene, &targets)
        .map_err(|e| e.to_string())?;
    let options = spec.options(&scene, settings).map_err(|e| e.to_string())?;
    let obstacle = scene.world.obstacle();
    let result = match fit(
        &scene.world.hand,
        &targets,
        base,
        &qpos,
        Some(obstacle),
        &options,
    ) {
        Ok(f) => f,
        Err(IkError::Unreachable { fit, reason }) => {
            let accepted = fit.position_residual() <= PAPER_POSITION_TOLERANCE
                && fit.normal_residual() <= PAPER_NORMAL_TOLERANCE
                && fit.penetration <= options.penetration_tolerance;
            if !accepted {
                return Err(format!("the fit failed: {reason}"));
            }
            *fit
        }
        Err(e) => return Err(format!("the fit failed: {e}")),
    };
    scene.set_pose(result.base_pose, &result.qpos);
    let pad_bodies: Vec<usize> = targets
        .iter()
        .map(|t| scene.world.hand.pads[t.pad].body)
        .collect();
    let touching = crate::grasp::detect_contacts(&scene, crate::grasp::DEFAULT_CONTACT_TOLERANCE);
    let mut extra: Vec<String> = touching
        .iter()
        .filter(|c| !pad_bodies.contains(&c.body))
        .filter_map(|c| scene.world.hand.bodies[c.body].name.clone())
        .collect();
    extra.sort();
    extra.dedup();
    let contacts: Vec<SceneContact> = targets
        .iter()
        .map(|t| SceneContact {
            body: scene.world.hand.pads[t.pad].body,
            geom: None,
            pad: Some(scene.world.hand.pads[t.pad].name.clone()),
            point: t.point,
            normal: t.normal,
            depth: 0.0,
        })
        .collect();
    let mut grasp = spec.grasp_file(
        &scene,
        out,
        settings,
        result.position_residual(),
        result.penetration,
    );
    grasp.contacts = Some(
        contacts
            .iter()
            .map(|c| ContactSpec {
                body: scene.world.hand.bodies[c.body]
                    .name
                    .clone()
                    .unwrap_or_default(),
                pad: c.pad.clone(),
                point: c.point.into(),
                normal: c.normal.into(),
            })
            .collect(),
    );
    Ok(FittedPose {
        scene,
        contacts,
        grasp,
        position_error: result.position_residual(),
        normal_error: result.normal_residual(),
        touching: extra,
    })
}

/// The thumb's distal pad turned by `degrees` about its phalanx's long axis (the body's z axis,
/// the axis of the bundled hands' distal capsules), named `NAME_twist_DEG`: the contact on the
/// thumb moves from the pad (0°) to its side (90°), so that pushing along the contact normal
/// comes from the flexors at 0° and from the ab/adductors at 90° (the paper's Figs. 4 and 7).
/// `sign` picks the side (±1).
pub fn twisted_pad(pad: &Pad, degrees: f64, sign: f64) -> Pad {
    let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), sign * degrees.to_radians());
    Pad {
        name: format!("{}_twist_{}", pad.name, degrees.round()),
        body: pad.body,
        position: turn * pad.position,
        normal: turn * pad.normal,
        source: PadSource::Site,
    }
}

/// Poses A–D of a hand (the paper's Figs. 1, 2 and 5): human A thumb distal pad + index middle
/// pad, B thumb distal + middle-finger middle pad, C thumb distal + middle-finger proximal pad;
/// Shadow A–C the thumb's distal pad with the index finger's distal, middle and proximal pads;
/// D for both the index finger's middle phalanx side (on contact **a**) and the middle finger's
/// distal side (on **b**). The starts were found by a random search over starts (joints at
/// 15–70 % of their ranges, the base by Kabsch on the pads' points and normals, a random roll
/// about the contact line); the fit from each start is deterministic.
pub fn pose_table(hand: PaperHand) -> Vec<PoseSpec> {
    match hand {
        PaperHand::Human => vec![
            PoseSpec {
                key: "A",
                description: "thumb distal pad and index middle pad",
                pads: ["index_middle_pad", "thumb_distal_pad"],
                base: (
                    [0.00901585, 0.0410113, -0.121179],
                    [0.0874065, 0.287116, 0.0612415, 0.951932],
                ),
                joints: &[
                    ("index_mcp_abduction", -0.0749366),
                    ("index_mcp_flexion", 0.45467),
                    ("index_pip_flexion", 0.603747),
                    ("index_dip_flexion", 0.396217),
                    ("thumb_cmc_flexion", -0.475677),
                    ("thumb_cmc_abduction", 0.200607),
                    ("thumb_mp_abduction", -0.102276),
                    ("thumb_mp_flexion", -0.275723),
                    ("thumb_ip_flexion", 0.115194),
                ],
                locked: &[],
            },
            PoseSpec {
                key: "B",
                description: "thumb distal pad and middle-finger middle pad",
                pads: ["middle_middle_pad", "thumb_distal_pad"],
                base: (
                    [0.0266703, -0.00580896, 0.0507459],
                    [0.236188, -0.13272, 0.698472, 0.662373],
                ),
                joints: &[
                    ("middle_mcp_abduction", -0.0444552),
                    ("middle_mcp_flexion", 0.997431),
                    ("middle_pip_flexion", 0.574903),
                    ("middle_dip_flexion", 0.421902),
                    ("thumb_cmc_flexion", -0.252351),
                    ("thumb_cmc_abduction", -0.165726),
                    ("thumb_mp_abduction", -0.0212906),
                    ("thumb_mp_flexion", -0.18432),
                    ("thumb_ip_flexion", 0.546452),
                ],
                locked: &[],
            },
            PoseSpec {
                key: "C",
                description: "thumb distal pad and middle-finger proximal pad",
                pads: ["middle_proximal_pad", "thumb_distal_pad"],
                base: (
                    [0.0549015, 0.171435, -0.0861689],
                    [0.0143211, 0.019122, -0.454188, 0.890585],
                ),
                joints: &[
                    ("middle_mcp_abduction", 0.00840686),
                    ("middle_mcp_flexion", 0.599158),
                    ("middle_pip_flexion", 0.77449),
                    ("middle_dip_flexion", 0.904916),
                    ("thumb_cmc_flexion", 0.0405521),
                    ("thumb_cmc_abduction", 0.19964),
                    ("thumb_mp_abduction", -0.175305),
                    ("thumb_mp_flexion", -0.345033),
                    ("thumb_ip_flexion", 0.248862),
                ],
                locked: &[],
            },
            PoseSpec {
                key: "D",
                description: "index middle side and middle-finger distal side",
                pads: ["middle_distal_radial_side", "index_middle_ulnar_side"],
                base: (
                    [-0.150894, 0.122166, -0.0168234],
                    [0.74017, 0.332632, 0.38507, 0.439575],
                ),
                joints: &[
                    ("index_mcp_abduction", -0.01894),
                    ("index_mcp_flexion", 0.840737),
                    ("index_pip_flexion", 0.312909),
                    ("index_dip_flexion", 0.285319),
                    ("middle_mcp_abduction", 0.0149294),
                    ("middle_mcp_flexion", 0.603067),
                    ("middle_pip_flexion", 0.298181),
                    ("middle_dip_flexion", 1.0463),
                ],
                locked: &[],
            },
        ],
        PaperHand::Shadow => vec![
            PoseSpec {
                key: "A",
                description: "thumb distal pad and index distal pad",
                pads: ["ff_distal_pad", "th_distal_pad"],
                base: (
                    [-0.0527416, 0.121236, 0.0381208],
                    [0.531298, 0.540906, 0.558393, 0.336662],
                ),
                joints: &[
                    ("rh_WRJ2", -0.232845),
                    ("rh_WRJ1", 0.123185),
                    ("rh_FFJ4", -0.154251),
                    ("rh_FFJ3", 0.744306),
                    ("rh_FFJ2", 0.308778),
                    ("rh_FFJ1", 0.2),
                    ("rh_THJ5", 0.316344),
                    ("rh_THJ4", 0.326364),
                    ("rh_THJ3", 0.0282802),
                    ("rh_THJ2", -0.0277649),
                    ("rh_THJ1", 0.86089),
                ],
                locked: &["rh_FFJ1"],
            },
            PoseSpec {
                key: "B",
                description: "thumb distal pad and index middle pad",
                pads: ["ff_middle_pad", "th_distal_pad"],
                base: (
                    [-9.75983e-05, 0.0625003, 0.146582],
                    [0.166262, -0.0745876, 0.970664, 0.156858],
                ),
                joints: &[
                    ("rh_WRJ2", -0.119691),
                    ("rh_WRJ1", -0.242068),
                    ("rh_FFJ4", 0.119084),
                    ("rh_FFJ3", 0.786421),
                    ("rh_FFJ2", 0.943038),
                    ("rh_FFJ1", 0.2),
                    ("rh_THJ5", -0.440456),
                    ("rh_THJ4", 0.208707),
                    ("rh_THJ3", -0.100303),
                    ("rh_THJ2", -0.349897),
                    ("rh_THJ1", 0.0974095),
                ],
                locked: &["rh_FFJ1"],
            },
            PoseSpec {
                key: "C",
                description: "thumb distal pad and index proximal pad",
                pads: ["ff_proximal_pad", "th_distal_pad"],
                base: (
                    [-0.0032407, -0.0215229, 0.0677086],
                    [0.139636, -0.397768, -0.677703, -0.602495],
                ),
                joints: &[
                    ("rh_WRJ2", -0.394237),
                    ("rh_WRJ1", 0.0183062),
                    ("rh_FFJ4", -0.099369),
                    ("rh_FFJ3", 0.735248),
                    ("rh_FFJ2", 0.609472),
                    ("rh_FFJ1", 0.2),
                    ("rh_THJ5", -0.088506),
                    ("rh_THJ4", 0.838912),
                    ("rh_THJ3", 0.0629567),
                    ("rh_THJ2", -0.138676),
                    ("rh_THJ1", 0.50375),
                ],
                locked: &["rh_FFJ1"],
            },
            PoseSpec {
                key: "D",
                description: "index middle side and middle-finger distal side",
                pads: ["mf_distal_radial_side", "ff_middle_ulnar_side"],
                base: (
                    [-0.175509, 0.0641704, 0.0442574],
                    [0.500035, -0.578195, 0.578112, -0.28538],
                ),
                joints: &[
                    ("rh_WRJ2", -0.0883926),
                    ("rh_WRJ1", -0.239493),
                    ("rh_FFJ4", -0.0362177),
                    ("rh_FFJ3", 0.905411),
                    ("rh_FFJ2", 0.351134),
                    ("rh_FFJ1", 0.2),
                    ("rh_MFJ4", -0.0816335),
                    ("rh_MFJ3", 0.656603),
                    ("rh_MFJ2", 0.430383),
                    ("rh_MFJ1", 0.2),
                ],
                locked: &["rh_FFJ1", "rh_MFJ1"],
            },
        ],
    }
}

/// The grasp file's name for a pose.
pub fn grasp_name(hand: PaperHand, key: &str) -> PathBuf {
    PathBuf::from(format!(
        "{}_pose_{}.json",
        hand.name().to_lowercase(),
        key.to_lowercase()
    ))
}
