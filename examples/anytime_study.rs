//! The anytime table of synthesis: the best Q against candidates evaluated for the bundled
//! Shadow hand on the bundled bottle, mug and spray bottle (the `support` task, seeds 0–4),
//! for the annealing chains (`patience` 40) and for a random search (`patience` 0: every
//! candidate a fresh proposal), from each run's anytime curve.
//!
//! `cargo run --release --example anytime_study [BUDGET]` (default 1600; prints Markdown).

use std::path::PathBuf;
use std::sync::Arc;
use tendongrasp::grasp::{EvaluationSettings, MetricSettings, World};
use tendongrasp::search::{search, Diversity, SearchSettings, Silent, DEFAULT_PATIENCE};
use tendongrasp::task::Task;

fn main() -> anyhow::Result<()> {
    let budget: u64 = std::env::args()
        .nth(1)
        .map(|b| b.parse())
        .transpose()?
        .unwrap_or(1600);
    let project = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let task = Task::load("support")?;
    let checkpoints = [16u64, 64, 256, 1024, budget];
    println!(
        "| object | search | seed | {} |",
        checkpoints.map(|c| format!("best Q after {c}")).join(" | ")
    );
    println!("|---|---|---|{}", "---|".repeat(checkpoints.len()));
    for object in ["bottle", "mug", "spray_bottle"] {
        let world = Arc::new(World::from_files(
            &project.join("hands/shadow_hand.xml"),
            &project.join(format!("objects/{object}.obj")),
            1.0,
            nalgebra::Isometry3::identity(),
        )?);
        for (name, patience) in [("annealing", DEFAULT_PATIENCE), ("random", 0)] {
            for seed in 0..5 {
                let settings = SearchSettings {
                    budget,
                    chains: 16,
                    top: 10,
                    seed,
                    grasp_types: None,
                    evaluation: EvaluationSettings::search(
                        MetricSettings::default(),
                        1e-3,
                        world.hand.passive.inequalities.clone(),
                    ),
                    diversity: Diversity::default(),
                    time_limit: None,
                    patience,
                };
                let result = search(Arc::clone(&world), &task, &settings, &Silent)?;
                let at = |n: u64| {
                    result
                        .anytime
                        .iter()
                        .filter(|(c, _)| *c <= n)
                        .map(|(_, q)| *q)
                        .fold(0.0f64, f64::max)
                };
                let cells: Vec<String> = checkpoints
                    .iter()
                    .map(|&c| format!("{:.3}", at(c)))
                    .collect();
                println!("| {object} | {name} | {seed} | {} |", cells.join(" | "));
            }
        }
    }
    Ok(())
}
