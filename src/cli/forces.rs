//! `tendongrasp forces --grasp G.json [--plot forces.svg] [--explain] [--json]`.

use super::flags;
use super::score::{GraspInput, LoadedGrasp};
use anyhow::Context;
use clap::Args;
use serde_json::json;
use std::path::PathBuf;
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{
    abstract_problem, direction_limits, explain_zero, extreme_forces, force_axes_task, score,
    FORCE_AXES,
};
use tendongrasp::metric::Quality;
use tendongrasp::numbers::Quantity;
use tendongrasp::report::{bar_chart_svg, BarSeries, ChartTitles};

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("grasps").required(true).args(["grasp"])))]
pub struct ForcesArgs {
    #[command(flatten)]
    input: GraspInput,
    /// Write an SVG bar chart of the forces here.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// Overwrite `--plot` if it exists.
    #[arg(long)]
    force: bool,
    /// The abstract model's largest normal force per contact (N; the paper's 13.94 N).
    #[arg(long, default_value_t = 13.94)]
    normal_force: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// For each axis: the saturated actuators, the contacts at their limits, the loaded
    /// passive constraints and dα per newton of each binding actuator's force.
    #[arg(long)]
    explain: bool,
}

fn forces(q: &Quality) -> Vec<Option<f64>> {
    q.directions.iter().map(|d| d.solution.alpha).collect()
}

pub fn run(args: ForcesArgs) -> anyhow::Result<()> {
    flags::positive("--normal-force", args.normal_force, Quantity::Force)?;
    if let Some(plot) = &args.plot {
        check_output(plot, &[("--grasp", args.input.path()?)], args.force)?;
    }
    let LoadedGrasp {
        scene,
        contacts,
        settings,
        ..
    } = args.input.load()?;
    let path = args.input.path()?;
    if contacts.is_empty() {
        anyhow::bail!(
            "{}: the hand does not touch the object: no contacts within the tolerance (--tolerance)",
            path.display()
        );
    }
    let context = || path.display().to_string();
    let abstract_model = extreme_forces(
        &scene,
        &abstract_problem(&scene, &contacts, &settings, args.normal_force).with_context(context)?,
    )
    .with_context(context)?;
    let scored = score(&scene, contacts, &settings, &force_axes_task()).with_context(context)?;
    let mut explanations = Vec::new();
    for i in 0..FORCE_AXES.len() {
        if let Some(e) = explain_zero(&scene, &scored, &settings, i).with_context(context)? {
            explanations.push(e);
        }
    }
    let mut limits = Vec::new();
    if args.explain {
        for (i, (label, _)) in FORCE_AXES.iter().enumerate() {
            if let Some(l) = direction_limits(&scene, &scored, i, label).with_context(context)? {
                limits.push(l);
            }
        }
    }
    let hand = &scored.quality;
    let (h, a) = (forces(hand), forces(&abstract_model));
    let labels: Vec<String> = FORCE_AXES.iter().map(|(n, _)| n.to_string()).collect();
    if args.json {
        let rows: Vec<_> = labels
            .iter()
            .zip(h.iter().zip(&a))
            .map(|(l, (h, a))| json!({ "direction": l, "hand": h, "abstract": a }))
            .collect();
        let mut v = json!({ "frame": "object", "unit": "N", "normal_force": args.normal_force, "friction": settings.friction, "forces": rows, "explanations": explanations });
        if args.explain {
            v["limits"] = json!(limits);
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{}: extreme forces along the object's axes (N), {} contacts, μ = {}",
            path.display(),
            scored.contacts.len(),
            settings.friction
        );
        println!(
            "  direction      hand   abstract (N = {} N)",
            args.normal_force
        );
        let cell = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.3}"));
        for (l, (h, a)) in labels.iter().zip(h.iter().zip(&a)) {
            println!("  {l:>9} {:>9} {:>10}", cell(*h), cell(*a));
        }
        for e in &explanations {
            println!("why: {e}");
        }
        for l in &limits {
            println!("{}", l.sentence());
        }
    }
    if let Some(plot) = &args.plot {
        let name = scene
            .world
            .hand_path
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_default();
        let title = format!(
            "Extreme forces of {name} along the object's axes\npose {}, {} contacts, μ = {}, object frame",
            path.display(),
            scored.contacts.len(),
            settings.friction
        );
        let svg = bar_chart_svg(
            ChartTitles {
                title: &title,
                x_axis: "direction of the force on the object (object frame)",
                y_axis: "largest force (N)",
            },
            &labels,
            &[
                BarSeries {
                    name: format!("hand ({name})"),
                    colour: "#3b6ea8".into(),
                    values: h,
                },
                BarSeries {
                    name: format!("abstract contacts (N = {} N)", args.normal_force),
                    colour: "#d9893b".into(),
                    values: a,
                },
            ],
        );
        write_atomic(plot, svg.as_bytes())?;
        eprintln!("wrote {}", plot.display());
    }
    Ok(())
}
