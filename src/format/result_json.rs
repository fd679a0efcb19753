//! The metric result as JSON: the `solve --json` object and the `scores` of a grasp file.
//!
//! ```json
//! { "quality": 2.23, "limiting_task": 0,
//!   "directions": [ { "task": [0, 10, 0, 0, 0, 0], "alpha": 22.30, "ratio": 2.23, "status": "optimal",
//!                     "contact_forces": [[0, 0, 0], [0, 0, 0]], "torsional_moments": [0, 0],
//!                     "activations": [] } ] }
//! ```
//!
//! `alpha` and `ratio` are null unless the status is optimal; a non-optimal direction has a
//! `message`.

use crate::metric::Quality;
use serde_json::{json, Value};

/// The JSON object of a quality evaluation.
pub fn quality_json(q: &Quality) -> Value {
    let directions: Vec<Value> = q
        .directions
        .iter()
        .map(|d| {
            let s = &d.solution;
            let mut v = json!({
                "task": d.task.as_slice(),
                "alpha": s.alpha,
                "ratio": d.ratio,
                "status": s.status,
                "contact_forces": s.contact_forces.iter().map(|f| [f.x, f.y, f.z]).collect::<Vec<_>>(),
                "torsional_moments": s.torsional_moments,
                "activations": s.activations,
            });
            if let Some(m) = &s.message {
                v["message"] = json!(m);
            }
            v
        })
        .collect();
    json!({
        "quality": q.quality,
        "limiting_task": q.limiting_task,
        "directions": directions,
    })
}
