//! The idea of the paper's Fig. 9: multi-contact grasps of the spray bottle picked by the
//! metric, one without the thumb (the palm opposing the fingers, the thumb's phalanges touching
//! nothing) and two with the thumb in different hand orientations (palm up, palm down), each
//! with its Q for task (a). They come from the synthesis library ([`crate::search::search`])
//! with a small budget and a fixed seed.
//!
//! The Shadow hand's thumb base (`rh_thbase`, a sphere of 26 mm about the THJ5 axis that
//! stands 10.6 mm out of the palm's face: the drawing's 34 mm thumb-base thickness against the
//! palm's 22 mm) lies beside the palm where a power grasp's object rests, so it touches in
//! every power grasp of the bottle. It counts as palm here, the Shadow hand's thenar eminence:
//! a normal force on a sphere passes through its centre, on the axis of the body's only joint,
//! so it loads no thumb joint (see [`loads_its_joints`]).

use super::report::Finding;
use crate::grasp::{
    passive_constraints, EvaluationSettings, GraspFile, MetricSettings, Scene, World,
};
use crate::hand::digits::{body_digits, digits};
use crate::hand::{GeomShape, HandModel, JointKind};
use crate::search::{
    grasp_types, search, Diversity, FoundGrasp, Layout, SearchSettings, Silent, DEFAULT_PATIENCE,
};
use crate::task::Task;
use nalgebra::{Isometry3, Vector3};
use std::path::Path;
use std::sync::Arc;

/// Candidates per search (one search without the thumb, one with it).
pub const SYNTHESIS_BUDGET: u64 = 600;
/// The searches' seed.
pub const SYNTHESIS_SEED: u64 = 1;

/// One grasp of the figure.
#[derive(Debug, Clone)]
pub struct SynthesisGrasp {
    /// What the grasp is meant to show.
    pub label: &'static str,
    /// Its grasp type.
    pub grasp_type: String,
    /// Q for task (a).
    pub quality: f64,
    /// The palm's facing in the bottle's frame (the Shadow palm's −y).
    pub palm_normal: Vector3<f64>,
    /// The pads in contact.
    pub pads: Vec<String>,
    /// The grasp file.
    pub grasp: GraspFile,
}

/// The figure's three grasps (each `Err` with the reason when the search found none).
#[derive(Debug, Clone)]
pub struct SynthesisFigure {
    /// No thumb, palm up, palm down.
    pub grasps: Vec<Result<SynthesisGrasp, String>>,
}

impl SynthesisFigure {
    /// The paper's two findings on its Fig. 9, on our grasps: the grasp without thumb contacts
    /// is the weakest (1.55 against 24.3 and 13.2), and palm up beats palm down (its y forces
    /// come from the stronger flexors).
    pub fn findings(&self) -> Vec<Finding> {
        let q: Vec<Option<f64>> = self
            .grasps
            .iter()
            .map(|g| g.as_ref().ok().map(|g| g.quality))
            .collect();
        let numbers = |q: &[Option<f64>]| {
            q.iter()
                .map(|q| q.map_or("not found".to_string(), |q| format!("{q:.3}")))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let (none, up, down) = (q[0], q[1], q[2]);
        vec![
            Finding {
                claim: "Fig. 9: the grasp without thumb contacts is the weakest",
                holds: none.zip(up.zip(down)).map(|(n, (u, d))| n < u.min(d)),
                detail: format!(
                    "Q (a) without the thumb, palm up, palm down: {}",
                    numbers(&q)
                ),
            },
            Finding {
                claim: "Fig. 9: with the thumb, palm up beats palm down (the flexors carry ±y)",
                holds: up.zip(down).map(|(u, d)| u > d),
                detail: format!("Q (a) palm up, palm down: {}", numbers(&q[1..])),
            },
        ]
    }
}

/// Which of a search's grasps a figure's grasp may be: the grasp and its palm's facing.
type GraspFilter<'a> = dyn Fn(&FoundGrasp, &Vector3<f64>) -> bool + 'a;

/// The grasp files' names.
pub const SYNTHESIS_FILES: [&str; 3] = [
    "spray_no_thumb.json",
    "spray_thumb_palm_up.json",
    "spray_thumb_palm_down.json",
];

/// Whether a contact's normal force on `body` can load one of its joints: false for a body whose
/// collision geoms are all spheres centred on the axis of each of its hinges (a normal force on
/// a sphere passes through its centre, so its moment about such an axis is 0), and which has no
/// other kind of joint. A body without joints of its own loads its parent's: true.
pub fn loads_its_joints(hand: &HandModel, body: usize) -> bool {
    let joints: Vec<_> = hand.joints.iter().filter(|j| j.body == body).collect();
    if joints.is_empty() {
        return true;
    }
    let on_every_axis = |centre: &Vector3<f64>| {
        joints.iter().all(|j| {
            matches!(j.kind, JointKind::Hinge) && (centre - j.pos).cross(&j.axis).norm() <= 1e-9
        })
    };
    !hand
        .geoms
        .iter()
        .filter(|g| g.body == body && g.collision)
        .all(|g| matches!(g.shape, GeomShape::Sphere { .. }) && on_every_axis(&g.pos))
}

/// Runs the searches on the bundled Shadow hand and spray bottle (under `root`), the grasp
/// files' paths relative to `out`.
pub fn figure9(root: &Path, out: &Path) -> Result<SynthesisFigure, String> {
    let world = Arc::new(
        World::from_files(
            &root.join("hands/shadow_hand.xml"),
            &root.join("objects/spray_bottle.obj"),
            1.0,
            Isometry3::identity(),
        )
        .map_err(|e| e.to_string())?,
    );
    let task = Task::load("support").map_err(|e| e.to_string())?;
    let metric = MetricSettings::default();
    let scene = Scene::new(Arc::clone(&world));
    let passive = passive_constraints(&scene, &metric).map_err(|e| e.to_string())?;
    let run = |types: &str| {
        let settings = SearchSettings {
            budget: SYNTHESIS_BUDGET,
            chains: 16,
            top: 100,
            seed: SYNTHESIS_SEED,
            grasp_types: Some(vec![types.to_string()]),
            evaluation: EvaluationSettings::search(
                metric.clone(),
                1e-3,
                passive.inequalities.clone(),
            ),
            diversity: Diversity::default(),
            time_limit: None,
            patience: DEFAULT_PATIENCE,
        };
        search(Arc::clone(&world), &task, &settings, &Silent).map_err(|e| e.to_string())
    };
    let pick = |result: &crate::search::SearchResult,
                label: &'static str,
                file: &str,
                (wanted, keep): (&str, &GraspFilter<'_>)|
     -> Result<SynthesisGrasp, String> {
        result
            .grasps
            .iter()
            .map(|g| (g, g.palm.rotation * -Vector3::y()))
            .find(|(g, n)| keep(g, n))
            .map(|(g, n)| {
                let mut pads: Vec<String> = g
                    .evaluation
                    .contacts
                    .iter()
                    .filter_map(|c| c.pad.clone())
                    .collect();
                pads.sort();
                pads.dedup();
                SynthesisGrasp {
                    label,
                    grasp_type: result.types[g.grasp_type].name.clone(),
                    quality: g.evaluation.valid_quality().unwrap_or(0.0),
                    palm_normal: n,
                    pads,
                    grasp: g
                        .evaluation
                        .grasp_file(&world, &metric, "support", &out.join(file)),
                }
            })
            .ok_or_else(|| {
                format!(
                    "none {wanted} among the {} valid grasps of {} candidates",
                    result.grasps.len(),
                    result.counts.candidates
                )
            })
    };
    // The thumb's bodies: the digit of the opposed types' anchor, the thumb's tip pad, less its
    // palm-borne base (see `loads_its_joints`).
    let hand = &world.hand;
    let hand_digits = digits(hand);
    let thumb: Vec<usize> = grasp_types(hand)
        .iter()
        .find(|t| t.layout == Layout::Opposed)
        .and_then(|t| body_digits(hand, &hand_digits)[hand.pads[t.pads[0]].body])
        .map(|d| hand_digits[d].bodies.clone())
        .unwrap_or_default()
        .into_iter()
        .filter(|&b| loads_its_joints(hand, b))
        .collect();
    let thumbless = |g: &FoundGrasp, _: &Vector3<f64>| {
        g.evaluation
            .contacts
            .iter()
            .all(|c| !thumb.contains(&c.body))
    };
    let power = run("power")?;
    let with_thumb = run("thumb+4")?;
    Ok(SynthesisFigure {
        grasps: vec![
            pick(
                &power,
                "without the thumb (palm and fingers)",
                SYNTHESIS_FILES[0],
                ("without a thumb contact", &thumbless),
            ),
            pick(
                &with_thumb,
                "thumb and fingers, palm up",
                SYNTHESIS_FILES[1],
                ("with the palm up", &|_, n| n.y >= 0.0),
            ),
            pick(
                &with_thumb,
                "thumb and fingers, palm down",
                SYNTHESIS_FILES[2],
                ("with the palm down", &|_, n| n.y < 0.0),
            ),
        ],
    })
}
