//! `tendongrasp rank GRASPS.json... --by METRIC [--also METRIC...]`: ranks a set of grasps by a
//! metric and reports where the metrics disagree.

use super::flags;
use super::score::MetricArgs;
use clap::Args;
use serde_json::{json, Value};
use std::path::PathBuf;
use tendongrasp::grasp::{
    read_grasp_set, score_set, GraspEntry, MetricName, SetOptions, DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::numbers::Quantity;
use tendongrasp::rank::{kendall_tau, largest_moves, ranks};
use tendongrasp::task::Task;

#[derive(Debug, Args)]
pub struct RankArgs {
    /// Grasp sets: synthesis outputs, arrays of grasps or grasp-file paths, grasp files, or
    /// JSON lines of grasps.
    #[arg(required = true, value_name = "GRASPS")]
    inputs: Vec<PathBuf>,
    /// The metric to rank by (tendon, abstract, epsilon-l1, epsilon-linf, volume, ellipsoid).
    #[arg(long, value_name = "METRIC")]
    by: String,
    /// Further metrics to compare the ranking with (repeatable).
    #[arg(long, value_name = "METRIC")]
    also: Vec<String>,
    /// The task for every grasp (a TOML file or a preset); default: each grasp's own.
    #[arg(long)]
    task: Option<String>,
    /// Use this hand file for every grasp.
    #[arg(long)]
    hand: Option<PathBuf>,
    /// Use this object file for every grasp.
    #[arg(long)]
    object: Option<PathBuf>,
    /// Contact detection tolerance (m).
    #[arg(long, default_value_t = DEFAULT_CONTACT_TOLERANCE)]
    tolerance: f64,
    #[command(flatten)]
    classic: ClassicArgs,
    /// How many of the grasps whose rank moves most to list per pair of metrics.
    #[arg(long, default_value_t = 5)]
    moves: usize,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// `--torque-scaling` and `--normal-force` (the `--metrics` list is `--by` and `--also`).
#[derive(Debug, Args)]
struct ClassicArgs {
    /// How ε, volume and ellipsoid scale torques: graspit, dexnet or q1 (see `score`).
    #[arg(long, default_value = "graspit", value_name = "NAME")]
    torque_scaling: String,
    /// The abstract model's largest normal force per contact (N).
    #[arg(long, default_value_t = 13.94)]
    normal_force: f64,
}

fn metric(flag: &str, name: &str) -> anyhow::Result<MetricName> {
    let list = MetricName::parse_list(name).map_err(|e| anyhow::anyhow!("{flag}: {e}"))?;
    match list.as_slice() {
        [one] => Ok(*one),
        _ => anyhow::bail!("{flag}: give one metric per flag (`{name}`)"),
    }
}

pub fn run(args: RankArgs) -> anyhow::Result<()> {
    flags::non_negative("--tolerance", args.tolerance, Quantity::Length)?;
    let mut metrics = vec![metric("--by", &args.by)?];
    for a in &args.also {
        let m = metric("--also", a)?;
        if !metrics.contains(&m) {
            metrics.push(m);
        }
    }
    let list: Vec<&str> = metrics.iter().map(|m| m.name()).collect();
    let (_, classic) = MetricArgs {
        metrics: Some(list.join(",")),
        torque_scaling: args.classic.torque_scaling.clone(),
        normal_force: args.classic.normal_force,
    }
    .resolve()?;
    let task = args.task.as_deref().map(Task::load).transpose()?;
    let mut entries: Vec<GraspEntry> = Vec::new();
    for input in &args.inputs {
        entries.extend(read_grasp_set(input)?);
    }
    if entries.is_empty() {
        anyhow::bail!("no grasps in {}", args.inputs[0].display());
    }
    let options = SetOptions {
        metrics: metrics.clone(),
        classic,
        task,
        tolerance: args.tolerance,
        hand: args.hand.clone(),
        object: args.object.clone(),
    };
    let bar = super::batch::grasp_progress(entries.len())?;
    let scores = score_set(&entries, &options, &|| bar.inc(1));
    bar.finish_and_clear();
    // values[m][g]: metric m of grasp g.
    let values: Vec<Vec<Option<f64>>> = (0..metrics.len())
        .map(|m| {
            scores
                .iter()
                .map(|s| s.as_ref().ok().and_then(|s| s.values[m].value))
                .collect()
        })
        .collect();
    let rank: Vec<Vec<f64>> = values.iter().map(|v| ranks(v)).collect();
    let mut order: Vec<usize> = (0..entries.len()).collect();
    order.sort_by(|&a, &b| rank[0][a].total_cmp(&rank[0][b]).then(a.cmp(&b)));
    let mut pairs = Vec::new();
    for a in 0..metrics.len() {
        for b in a + 1..metrics.len() {
            pairs.push(agreement(&values[a], &values[b], args.moves));
        }
    }
    let cell = |v: Option<f64>| v.map_or("-".to_string(), |x| format!("{x:.6}"));
    if args.json {
        let grasps: Vec<Value> = order
            .iter()
            .map(|&g| {
                let mut v = json!({ "grasp": entries[g].label, "index": g });
                for (m, name) in metrics.iter().enumerate() {
                    v["values"][name.name()] = json!(values[m][g]);
                    v["ranks"][name.name()] = json!(rank[m][g]);
                }
                if let Err(e) = &scores[g] {
                    v["error"] = json!(e);
                }
                v
            })
            .collect();
        let agreement: Vec<Value> = pair_names(metrics.len())
            .zip(&pairs)
            .map(|((a, b), p)| {
                let moves: Vec<Value> = p
                    .moves
                    .iter()
                    .map(|m| {
                        json!({
                            "grasp": entries[m.index].label,
                            "index": m.index,
                            "ranks": [m.from, m.to],
                            "values": [values[a][m.index], values[b][m.index]],
                        })
                    })
                    .collect();
                json!({ "metrics": [metrics[a].name(), metrics[b].name()], "kendall_tau": p.tau, "grasps": p.grasps, "moves": moves })
            })
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({
                "by": metrics[0].name(),
                "also": metrics[1..].iter().map(|m| m.name()).collect::<Vec<_>>(),
                "torque_scaling": classic.scaling.name(),
                "grasps": grasps,
                "agreement": agreement,
            }))?
        );
        return Ok(());
    }
    println!(
        "{} grasps ranked by {}{}",
        entries.len(),
        metrics[0].name(),
        if metrics.len() > 1 {
            format!(
                " (also {}; torques scaled as {})",
                list[1..].join(", "),
                classic.scaling.name()
            )
        } else {
            String::new()
        }
    );
    let mut header = format!("  {:>6}  {:<40}", "rank", "grasp");
    for m in &metrics {
        header += &format!(" {:>13}", m.name());
    }
    println!("{header}");
    for &g in &order {
        let mut line = format!("  {:>6}  {:<40}", rank[0][g], entries[g].label);
        for v in &values {
            line += &format!(" {:>13}", cell(v[g]));
        }
        if let Err(e) = &scores[g] {
            line += &format!("  error: {e}");
        }
        println!("{line}");
    }
    for ((a, b), p) in pair_names(metrics.len()).zip(&pairs) {
        let tau = p.tau.map_or(
            "undefined (fewer than two grasps with both values, or a constant ranking)".to_string(),
            |t| format!("{t:.3}"),
        );
        println!(
            "\nKendall's τ_b of {} and {} over the {} grasps with both: {tau}",
            metrics[a].name(),
            metrics[b].name(),
            p.grasps
        );
        for m in &p.moves {
            println!(
                "  {}: rank {} → {} among them ({} {}, {} {})",
                entries[m.index].label,
                m.from,
                m.to,
                metrics[a].name(),
                cell(values[a][m.index]),
                metrics[b].name(),
                cell(values[b][m.index])
            );
        }
    }
    Ok(())
}

/// The agreement of two metrics over the grasps that have both values: Kendall's τ_b and the
/// largest rank moves (ranks among those grasps, grasp indices of the whole set).
struct Agreement {
    grasps: usize,
    tau: Option<f64>,
    moves: Vec<tendongrasp::rank::Move>,
}

fn agreement(a: &[Option<f64>], b: &[Option<f64>], count: usize) -> Agreement {
    let both: Vec<usize> = (0..a.len())
        .filter(|&g| a[g].is_some() && b[g].is_some())
        .collect();
    let pick = |v: &[Option<f64>]| both.iter().map(|&g| v[g]).collect::<Vec<_>>();
    let (ra, rb) = (ranks(&pick(a)), ranks(&pick(b)));
    let moves = largest_moves(&ra, &rb, count)
        .into_iter()
        .map(|mut m| {
            m.index = both[m.index];
            m
        })
        .collect();
    Agreement {
        grasps: both.len(),
        tau: kendall_tau(&ra, &rb),
        moves,
    }
}

/// The pairs `(a, b)`, `a < b`, of `n` metrics in order.
fn pair_names(n: usize) -> impl Iterator<Item = (usize, usize)> {
    (0..n).flat_map(move |a| (a + 1..n).map(move |b| (a, b)))
}
