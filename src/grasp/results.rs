//! A scored grasp as JSON: the `scores` of a grasp file and the output of `score --json`.
//!
//! ```json
//! { "quality": 5.08, "limiting_task": 0,
//!   "actuators": ["rh_A_WRJ2_pos", "..."],
//!   "passive": ["rh_FFJ1 <= rh_FFJ2"],
//!   "directions": [ { "task": [0, 10, 0, 0, 0, 0], "alpha": 50.8, "ratio": 5.08, "status": "optimal",
//!                     "contact_forces": [[-35.5, 28.4, 0], [35.5, 28.4, 0]], "torsional_moments": [0, 0],
//!                     "activations": [0.74, "... one per actuator, in the hand file's order"],
//!                     "passive_reactions": [ { "constraint": "rh_FFJ1 <= rh_FFJ2", "reaction": 0.18 } ] } ],
//!   "contacts": [ { "body": "rh_ffdistal", "pad": "ff_distal_pad", "geom": 31, "point": [0.0325, 0.098, 0],
//!                   "normal": [-1, 0, 0], "depth": 0.0 } ],
//!   "penetration": 0.0 }
//! ```
//!
//! The metric's result fields (`quality`, `limiting_task`, `directions`) are those of
//! [`crate::format::quality_json`], except that each direction's `activations` holds one value
//! per actuator of the hand file, in file order (named by `actuators`), and the reactions of
//! the passive constraints acting at the pose (named by `passive`) are in `passive_reactions`
//! (N·m; for a rigid joint its torque, for a stop or a limit the push it gives, ≥ 0).

use super::contacts::SceneContact;
use super::world::World;
use crate::format::quality_json;
use crate::hand::Reaction;
use crate::metric::Quality;
use serde_json::{json, Value};

/// A contact as JSON.
pub fn contact_json(world: &World, c: &SceneContact) -> Value {
    json!({
        "body": world.hand.bodies[c.body].name,
        "pad": c.pad,
        "geom": c.geom,
        "point": c.point.as_slice(),
        "normal": c.normal.as_slice(),
        "depth": c.depth,
    })
}

/// The names of the hand's actuators, in file order (`actuatorK` for an unnamed one).
pub fn actuator_names(world: &World) -> Vec<String> {
    world
        .hand
        .actuators
        .iter()
        .enumerate()
        .map(|(k, a)| a.name.clone().unwrap_or_else(|| format!("actuator{k}")))
        .collect()
}

/// The scores of a grasp (see the module's documentation): its quality, the passive
/// constraints acting at its pose, its contacts and its deepest penetration (m).
pub fn scores_json(
    world: &World,
    quality: &Quality,
    reactions: &[Reaction],
    contacts: &[SceneContact],
    penetration: f64,
) -> Value {
    let nu = world.hand.actuators.len();
    let passive: Vec<String> = reactions.iter().map(|r| r.describe(&world.hand)).collect();
    let mut v = quality_json(quality);
    for (d, out) in quality
        .directions
        .iter()
        .zip(v["directions"].as_array_mut().into_iter().flatten())
    {
        let a = &d.solution.activations;
        let (actuators, reactions) = a.split_at(nu.min(a.len()));
        out["activations"] = json!(actuators);
        out["passive_reactions"] = passive
            .iter()
            .zip(reactions)
            .map(|(c, r)| json!({ "constraint": c, "reaction": r }))
            .collect();
    }
    v["actuators"] = json!(actuator_names(world));
    v["passive"] = json!(passive);
    v["contacts"] = contacts.iter().map(|c| contact_json(world, c)).collect();
    v["penetration"] = json!(penetration);
    v
}
