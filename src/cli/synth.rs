//! `tendongrasp synth`: grasp synthesis, the main job.

use super::packages::PackageArgs;
use super::passive::PassiveArgs;
use super::render;
use super::solve::wrench;
use super::{flags, scale_warning, ScaleSetting};
use anyhow::Context;
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{json, Value};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{
    relative_path, Evaluation, EvaluationSettings, MetricSettings, Rejection, Scene, World,
    DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::hand::load_hand_with;
use tendongrasp::numbers::{Quantity, MAX_LENGTH};
use tendongrasp::search::{
    search, Diversity, Progress, SearchResult, SearchSettings, DEFAULT_PATIENCE, MAX_BUDGET,
    MAX_CHAINS, MAX_TIME_LIMIT, MAX_TOP,
};
use tendongrasp::task::Task;

/// The exit status of a search that found no valid grasp.
pub const NO_GRASP_EXIT: u8 = 3;

/// The default budget: candidates evaluated.
pub const DEFAULT_BUDGET: u64 = 3000;

/// Most worker threads: far beyond the cores of a workstation (more threads than cores, or
/// than chains, only wait), few enough that the operating system starts them.
pub const MAX_THREADS: usize = 256;

/// `--time-limit` in seconds as a duration: finite, > 0, at most [`MAX_TIME_LIMIT`].
fn time_limit(seconds: f64) -> anyhow::Result<Duration> {
    let max = MAX_TIME_LIMIT.as_secs_f64();
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= max) {
        anyhow::bail!(
            "--time-limit: must be a number of seconds > 0 and at most {max}, got {}",
            flags::shown(seconds)
        );
    }
    Ok(Duration::from_secs_f64(seconds))
}

#[derive(Debug, Args)]
pub struct SynthArgs {
    /// The hand (MJCF, or URDF for a .urdf file); default: the bundled Shadow hand.
    #[arg(long)]
    hand: Option<PathBuf>,
    /// The object mesh (OBJ, STL, PLY, MSH; metres); default: the bundled bottle.
    #[arg(long)]
    object: Option<PathBuf>,
    /// Multiplies the mesh's coordinates (0.001 for a mesh in millimetres).
    #[arg(long, default_value_t = 1.0)]
    object_scale: f64,
    /// The task: a TOML file or a preset (support, push_down, axes, sphere).
    #[arg(long, default_value = "support")]
    task: String,
    /// How many grasps to return.
    #[arg(long, default_value_t = 10)]
    top: usize,
    /// Candidates to evaluate.
    #[arg(long, default_value_t = DEFAULT_BUDGET)]
    budget: u64,
    /// Stop after this many seconds (the result then depends on the machine's speed).
    #[arg(long)]
    time_limit: Option<f64>,
    /// The seed: the same seed gives the same grasps, whatever the thread count.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Worker threads (default: one per core).
    #[arg(long)]
    threads: Option<usize>,
    /// Independent search chains the budget is split over.
    #[arg(long, default_value_t = 16)]
    chains: usize,
    /// Grasp types to search, comma-separated names or families (pinch, pinch-index, lateral,
    /// tripod, thumb+3, thumb+4, power); default: all the hand has.
    #[arg(long, value_delimiter = ',')]
    grasp_types: Vec<String>,
    /// The deepest accepted penetration (mm), into the object and between the hand's geoms.
    #[arg(long, default_value_t = 1.0)]
    max_penetration: f64,
    /// Friction coefficient μ of the contacts.
    #[arg(long, default_value_t = 0.8)]
    friction: f64,
    /// Soft contacts: torsional friction γ (m); 0 for point contacts.
    #[arg(long, default_value_t = 0.0)]
    torsional_friction: f64,
    #[command(flatten)]
    passive: PassiveArgs,
    #[command(flatten)]
    packages: PackageArgs,
    /// Write the grasps here (the synthesis output JSON).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Write a picture of each grasp (`grasp-01.png`, ...) and a contact sheet (`top.png`)
    /// into this folder (made if missing).
    #[arg(long)]
    render: Option<PathBuf>,
    /// Overwrite `--out` and the pictures of `--render` if they exist.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// A search that found no valid grasp.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct NoGrasp(String);

/// A bundled file: the project's own when the program runs from its build, else relative to
/// the working folder.
pub(super) fn bundled(relative: &str) -> PathBuf {
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
    if built.is_file() {
        built
    } else {
        PathBuf::from(relative)
    }
}

/// The progress bar: candidates, candidates/s, acceptance rate, best Q so far.
struct Bar {
    bar: ProgressBar,
    seen: AtomicU64,
    accepted: AtomicU64,
    best: AtomicU64,
}

impl Progress for Bar {
    fn candidate(&self, evaluation: &Evaluation, accepted: bool) {
        let seen = self.seen.fetch_add(1, Ordering::Relaxed) + 1;
        let taken = self
            .accepted
            .fetch_add(u64::from(accepted), Ordering::Relaxed)
            + u64::from(accepted);
        if let Some(q) = evaluation.valid_quality() {
            self.best.fetch_max(q.to_bits(), Ordering::Relaxed);
        }
        self.bar.inc(1);
        if seen % 8 == 0 {
            let best = f64::from_bits(self.best.load(Ordering::Relaxed));
            self.bar.set_message(format!(
                "accepted {:.0} %, best Q {}",
                100.0 * taken as f64 / seen as f64,
                if best > 0.0 {
                    format!("{best:.3}")
                } else {
                    "-".into()
                }
            ));
        }
    }
}

fn rejected_json(result: &SearchResult) -> Value {
    let counts: serde_json::Map<String, Value> = Rejection::ALL
        .iter()
        .zip(&result.counts.rejected)
        .map(|(r, n)| (r.name().to_string(), json!(n)))
        .collect();
    Value::Object(counts)
}

fn stats_line(result: &SearchResult, chains: usize, threads: usize) -> String {
    let c = &result.counts;
    let secs = result.wall.as_secs_f64();
    let rejected: Vec<String> = Rejection::ALL
        .iter()
        .zip(&c.rejected)
        .map(|(r, n)| format!("{} {n}", r.name()))
        .collect();
    format!(
        "{} candidates ({} chains, {threads} threads{}): {} valid; rejected {}; {} proposals without opposing surface; {:.1} candidates/s, {:.1} valid/s; {:.1} s",
        c.candidates,
        chains.min(c.candidates as usize),
        if result.timed_out { ", stopped by the time limit" } else { "" },
        c.valid,
        rejected.join(", "),
        c.no_targets,
        c.candidates as f64 / secs.max(1e-9),
        c.valid as f64 / secs.max(1e-9),
        secs
    )
}

/// The ranked table: rank, Q, limiting task wrench, grasp type, pads in contact, penetration.
fn table(result: &SearchResult, world: &World) -> String {
    let mut out = format!(
        "{:<5} {:>8}  {:<44} {:<12} {:>8}  pads in contact\n",
        "rank", "Q", "limiting task wrench", "type", "pen (mm)"
    );
    for (k, g) in result.grasps.iter().enumerate() {
        let e = &g.evaluation;
        let quality = e.quality.as_ref().expect("a valid grasp has a quality");
        let limiting = quality
            .limiting_task
            .map(|i| wrench(&quality.directions[i].task))
            .unwrap_or_default();
        let mut pads: Vec<&str> = e
            .contacts
            .iter()
            .map(|c| {
                c.pad
                    .as_deref()
                    .unwrap_or_else(|| world.hand.bodies[c.body].name.as_deref().unwrap_or("?"))
            })
            .collect();
        pads.sort_unstable();
        pads.dedup();
        out += &format!(
            "{:<5} {:>8.4}  {:<44} {:<12} {:>8.3}  {}\n",
            k + 1,
            quality.quality.unwrap_or(0.0),
            limiting,
            result.types[g.grasp_type].name,
            e.penetration * 1e3,
            pads.join(", ")
        );
    }
    out
}

pub fn run(args: SynthArgs) -> anyhow::Result<()> {
    flags::positive("--object-scale", args.object_scale, Quantity::Factor)?;
    flags::within(
        "--max-penetration",
        args.max_penetration,
        0.0,
        MAX_LENGTH * 1e3,
        "a depth in millimetres",
    )?;
    flags::friction("--friction", args.friction)?;
    flags::non_negative(
        "--torsional-friction",
        args.torsional_friction,
        Quantity::Length,
    )?;
    flags::count("--top", args.top, MAX_TOP)?;
    flags::count("--budget", args.budget, MAX_BUDGET)?;
    flags::count("--chains", args.chains, MAX_CHAINS)?;
    if let Some(threads) = args.threads {
        flags::count("--threads", threads, MAX_THREADS)?;
    }
    let time_limit = args.time_limit.map(time_limit).transpose()?;
    let hand = args
        .hand
        .clone()
        .unwrap_or_else(|| bundled("hands/shadow_hand.xml"));
    let object = args
        .object
        .clone()
        .unwrap_or_else(|| bundled("objects/bottle.obj"));
    let task_path = Path::new(&args.task);
    let mut inputs: Vec<(&str, &Path)> = vec![("--hand", &hand), ("--object", &object)];
    if task_path.is_file() {
        inputs.push(("--task", task_path));
    }
    if let Some(out) = &args.out {
        check_output(out, &inputs, args.force)?;
    }
    if let Some(dir) = &args.render {
        render::check_synthesis_pictures(dir, args.top, &inputs, args.force)?;
    }
    let task = Task::load(&args.task)?;
    let world = Arc::new(World::from_hand(
        load_hand_with(&hand, &args.packages.packages()?)?,
        hand.clone(),
        &object,
        args.object_scale,
        nalgebra::Isometry3::identity(),
    )?);
    for w in &world.warnings {
        eprintln!(
            "warning: {}",
            scale_warning(w, args.object_scale, ScaleSetting::Flag("--object-scale"))
        );
    }
    let mut metric = MetricSettings {
        friction: args.friction,
        torsional_friction: args.torsional_friction,
        ..MetricSettings::default()
    };
    metric.passive = args.passive.spec(&world.hand)?;
    let scene = Scene::new(Arc::clone(&world));
    let passive = tendongrasp::grasp::passive_constraints(&scene, &metric)?;
    let max_penetration = args.max_penetration * 1e-3;
    let evaluation =
        EvaluationSettings::search(metric.clone(), max_penetration, passive.inequalities);
    let settings = SearchSettings {
        budget: args.budget,
        chains: args.chains,
        top: args.top,
        seed: args.seed,
        grasp_types: (!args.grasp_types.is_empty()).then(|| args.grasp_types.clone()),
        evaluation,
        diversity: Diversity::default(),
        time_limit,
        patience: DEFAULT_PATIENCE,
    };
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map_or(1, std::num::NonZeroUsize::get)
            .min(MAX_THREADS)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the worker threads")?;
    let bar = ProgressBar::with_draw_target(
        Some(args.budget),
        if args.quiet || !std::io::stderr().is_terminal() {
            ProgressDrawTarget::hidden()
        } else {
            ProgressDrawTarget::stderr()
        },
    );
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} candidates, {per_sec}, {msg} ({eta})")
            .expect("a valid template"),
    );
    let progress = Bar {
        bar,
        seen: AtomicU64::new(0),
        accepted: AtomicU64::new(0),
        best: AtomicU64::new(0),
    };
    let result = pool.install(|| search(Arc::clone(&world), &task, &settings, &progress))?;
    progress.bar.finish_and_clear();
    let stats = stats_line(&result, args.chains, threads);
    if result.grasps.is_empty() {
        return Err(NoGrasp(format!(
            "no valid grasp of {} on {} for the task: {stats}; try more --budget, other --grasp-types, an --object-scale that fits the hand, or passive constraints (--rigid, --inequality, --joint-limits)",
            hand.display(),
            object.display()
        ))
        .into());
    }
    print!("{}", table(&result, &world));
    println!("{stats}");
    if let Some(dir) = &args.render {
        let title = format!(
            "{} on {}, task {}, seed {}",
            render::stem(&hand),
            render::stem(&object),
            args.task,
            args.seed
        );
        let written =
            render::write_synthesis_pictures(dir, &result, &world, &metric, &title, args.top)?;
        eprintln!("wrote {} pictures to {}", written.len(), dir.display());
    }
    if let Some(out) = &args.out {
        let task_field = if task_path.is_file() {
            relative_path(task_path, out)
        } else {
            args.task.clone()
        };
        let grasps = result
            .grasps
            .iter()
            .enumerate()
            .map(|(k, g)| {
                let mut file = g.evaluation.grasp_file(&world, &metric, &task_field, out);
                file.rank = Some(k + 1);
                file.grasp_type = Some(result.types[g.grasp_type].name.clone());
                serde_json::to_value(file)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let c = &result.counts;
        let secs = result.wall.as_secs_f64();
        let document = json!({
            "hand": relative_path(&hand, out),
            "object": relative_path(&object, out),
            "task": task_field,
            "seed": args.seed,
            "settings": {
                "budget": args.budget,
                "chains": args.chains,
                "top": args.top,
                "time_limit": args.time_limit,
                "object_scale": args.object_scale,
                "grasp_types": result.types.iter().map(|t| t.name.clone()).collect::<Vec<_>>(),
                "max_penetration": max_penetration,
                "contact_tolerance": DEFAULT_CONTACT_TOLERANCE,
                "metric": metric,
                "fit": {
                    "max_target_error": settings.evaluation.max_target_error,
                    "position_tolerance": settings.evaluation.fit.position_tolerance,
                    "normal_tolerance": settings.evaluation.fit.normal_tolerance,
                    "max_iterations": settings.evaluation.fit.max_iterations,
                },
                "diversity": {
                    "position": settings.diversity.position,
                    "rotation": settings.diversity.rotation,
                    "joints": settings.diversity.joints,
                },
            },
            "stats": {
                "candidates": c.candidates,
                "valid": c.valid,
                "rejected": rejected_json(&result),
                "no_targets": c.no_targets,
                "accepted": c.accepted,
                "timed_out": result.timed_out,
                "wall_seconds": secs,
                "candidates_per_second": c.candidates as f64 / secs.max(1e-9),
                "valid_per_second": c.valid as f64 / secs.max(1e-9),
                "anytime": result.anytime.iter().map(|&(n, q)| json!({ "candidates": n, "best_quality": q })).collect::<Vec<_>>(),
            },
            "grasps": grasps,
        });
        write_atomic(
            out,
            (serde_json::to_string_pretty(&document)? + "\n").as_bytes(),
        )?;
        eprintln!("wrote {} grasps to {}", result.grasps.len(), out.display());
    }
    Ok(())
}
