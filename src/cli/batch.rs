//! `tendongrasp score --batch grasps.json|grasps.jsonl [--metrics LIST] --out scores.jsonl`:
//! many grasps scored in parallel, one JSON line per grasp in input order.
//!
//! Each line is `{"index", "grasp", "error", "contacts", "penetration", "metrics": {NAME:
//! {"value", "reason", ...}}}`; a grasp that cannot be read, posed or scored has its `error`
//! (and no metrics) and the batch goes on. The worlds the grasps name are loaded once each.

use super::score::GraspInput;
use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Value};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{
    read_grasp_set, score_set, ClassicSettings, MetricName, SetOptions, SetScore,
};
use tendongrasp::task::Task;

/// `--batch`, `--out`, `--force`.
#[derive(Debug, Args)]
pub struct BatchArgs {
    /// Score every grasp of this set (a synthesis output, an array of grasps or grasp-file
    /// paths, or JSON lines of grasps) instead of one `--grasp`.
    #[arg(
        long,
        value_name = "GRASPS",
        conflicts_with = "grasp",
        requires = "out"
    )]
    pub batch: Option<PathBuf>,
    /// Where `--batch` writes its JSON lines.
    #[arg(long, value_name = "SCORES.jsonl")]
    pub out: Option<PathBuf>,
    /// Overwrite `--out` if it exists.
    #[arg(long)]
    pub force: bool,
}

fn line(index: usize, label: &str, score: &Result<SetScore, String>) -> Value {
    match score {
        Ok(s) => {
            let mut metrics = serde_json::Map::new();
            for v in &s.values {
                let mut entry = json!({ "value": v.value, "reason": v.reason });
                if let Value::Object(details) = &v.details {
                    for (k, x) in details {
                        entry[k] = x.clone();
                    }
                }
                metrics.insert(v.name.name().to_string(), entry);
            }
            json!({
                "index": index, "grasp": label, "error": null, "contacts": s.contacts,
                "penetration": s.penetration, "metrics": Value::Object(metrics),
            })
        }
        Err(e) => json!({ "index": index, "grasp": label, "error": e }),
    }
}

pub fn run(
    args: &BatchArgs,
    input: &GraspInput,
    task: Option<&str>,
    metrics: Vec<MetricName>,
    classic: ClassicSettings,
) -> anyhow::Result<()> {
    let (Some(set), Some(out)) = (&args.batch, &args.out) else {
        anyhow::bail!("--batch needs --out SCORES.jsonl");
    };
    let passive = &input.passive;
    if !passive.rigid.is_empty() || !passive.inequalities.is_empty() || passive.joint_limits {
        anyhow::bail!(
            "--batch scores each grasp with its own `metric` settings: declare passive constraints in the grasps' `metric.passive`, not with --rigid, --inequality or --joint-limits"
        );
    }
    super::flags::non_negative(
        "--tolerance",
        input.tolerance,
        tendongrasp::numbers::Quantity::Length,
    )?;
    let mut inputs: Vec<(&str, &std::path::Path)> = vec![("--batch", set)];
    inputs.extend(input.hand.as_deref().map(|h| ("--hand", h)));
    inputs.extend(input.object.as_deref().map(|o| ("--object", o)));
    check_output(out, &inputs, args.force)?;
    let task = task.map(Task::load).transpose()?;
    let entries = read_grasp_set(set)?;
    let options = SetOptions {
        metrics,
        classic,
        task,
        tolerance: input.tolerance,
        hand: input.hand.clone(),
        object: input.object.clone(),
    };
    let bar = grasp_progress(entries.len())?;
    let start = Instant::now();
    let scores = score_set(&entries, &options, &|| bar.inc(1));
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let mut text = String::new();
    for (i, (entry, score)) in entries.iter().zip(&scores).enumerate() {
        text += &line(i, &entry.label, score).to_string();
        text.push('\n');
    }
    write_atomic(out, text.as_bytes())?;
    let failed = scores.iter().filter(|s| s.is_err()).count();
    eprintln!(
        "wrote {}: {} grasps ({failed} failed) in {seconds:.2} s, {:.1} grasps/s",
        out.display(),
        entries.len(),
        entries.len() as f64 / seconds.max(1e-9)
    );
    Ok(())
}

/// A progress bar over `count` grasps on stderr (hidden where stderr is not a terminal),
/// shared by the commands that score grasp sets.
pub(super) fn grasp_progress(count: usize) -> anyhow::Result<ProgressBar> {
    let bar = ProgressBar::with_draw_target(
        Some(count as u64),
        if std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} grasps, {per_sec} ({eta})")
            .context("progress bar")?,
    );
    Ok(bar)
}
