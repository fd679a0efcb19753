//! `tendongrasp score --grasp G.json --task T.toml [--hand H] [--object O] [--metrics LIST]
//! [--torque-scaling graspit|dexnet|q1] [--explain] [--json]`.

use super::batch::{self, BatchArgs};
use super::packages::PackageArgs;
use super::passive::PassiveArgs;
use super::solve::{describe, table};
use super::{flags, scale_warning, ScaleSetting};
use anyhow::Context;
use clap::Args;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use tendongrasp::grasp::{
    actuator_names, detect_contacts, direction_limits, explain_zero, explicit_contact_warnings,
    explicit_contacts, metric_values, metrics_json, resolve, score, scores_json, ClassicSettings,
    GraspFile, MetricName, MetricSettings, MetricValue, ObjectRadii, Scene, SceneContact, Score,
    DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::metric::classic::TorqueScaling;
use tendongrasp::numbers::Quantity;
use tendongrasp::task::Task;

/// The posed grasp a command reads: the grasp file, optional replacements of its hand and
/// object, and the contact detection tolerance (shared by `score` and `forces`).
#[derive(Debug, Args)]
pub struct GraspInput {
    /// The grasp file (JSON).
    #[arg(long)]
    pub grasp: Option<PathBuf>,
    /// Use this hand file instead of the grasp's.
    #[arg(long)]
    pub hand: Option<PathBuf>,
    /// Use this object file instead of the grasp's.
    #[arg(long)]
    pub object: Option<PathBuf>,
    /// Contact detection tolerance (m): geoms this close to the object touch it.
    #[arg(long, default_value_t = DEFAULT_CONTACT_TOLERANCE)]
    pub tolerance: f64,
    #[command(flatten)]
    pub passive: PassiveArgs,
    #[command(flatten)]
    pub packages: PackageArgs,
}

/// A grasp read by a command: the file, its scene, its contacts and the metric settings (the
/// file's, with the command's passive constraints added).
pub struct LoadedGrasp {
    pub grasp: GraspFile,
    pub scene: Scene,
    pub contacts: Vec<SceneContact>,
    pub settings: MetricSettings,
}

impl GraspInput {
    /// The grasp file (`--grasp`; an argument group of each command makes it required where
    /// nothing replaces it).
    pub fn path(&self) -> anyhow::Result<&Path> {
        self.grasp
            .as_deref()
            .ok_or_else(|| anyhow::anyhow!("--grasp FILE is required"))
    }

    /// The grasp file, its scene, its contacts (explicit or detected) and its settings.
    pub fn load(&self) -> anyhow::Result<LoadedGrasp> {
        let path = self.path()?;
        flags::non_negative("--tolerance", self.tolerance, Quantity::Length)?;
        let grasp = GraspFile::read(path)?;
        let scene = Scene::load_with(
            path,
            &grasp,
            self.hand.as_deref(),
            self.object.as_deref(),
            &self.packages.packages()?,
        )?;
        let contacts = match &grasp.contacts {
            Some(specs) => explicit_contacts(&scene, specs).map_err(|e| e.in_file(path))?,
            None => detect_contacts(&scene, self.tolerance),
        };
        let contact_warnings = match &grasp.contacts {
            Some(_) => explicit_contact_warnings(&scene, &contacts, self.tolerance),
            None => Vec::new(),
        };
        for w in scene.all_warnings() {
            let w = scale_warning(w, grasp.object_scale, ScaleSetting::Field("the grasp file"));
            eprintln!("warning: {}: {w}", path.display());
        }
        for w in &contact_warnings {
            eprintln!("warning: {}: {w}", path.display());
        }
        let mut settings = grasp.metric.clone().unwrap_or_default();
        settings
            .passive
            .extend(&self.passive.spec(&scene.world.hand)?);
        Ok(LoadedGrasp {
            grasp,
            scene,
            contacts,
            settings,
        })
    }
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("grasps").required(true).args(["grasp", "batch"])))]
pub struct ScoreArgs {
    #[command(flatten)]
    input: GraspInput,
    #[command(flatten)]
    batch: BatchArgs,
    /// The task: a TOML file or a preset (support, push_down, axes, sphere); default: the grasp
    /// file's `task`.
    #[arg(long)]
    task: Option<String>,
    /// Print JSON (the `solve` result plus `contacts` and `penetration`).
    #[arg(long, conflicts_with = "batch")]
    json: bool,
    #[command(flatten)]
    metrics: MetricArgs,
    /// For each limiting task wrench: the saturated actuators, the contacts at their limits,
    /// the loaded passive constraints and dα per newton of each binding actuator's force.
    #[arg(long, conflicts_with = "batch")]
    explain: bool,
}

/// The metrics a command reports beside Q (shared by `score` and `rank`).
#[derive(Debug, Args)]
pub struct MetricArgs {
    /// Metrics to report, comma-separated: tendon, abstract, epsilon-l1, epsilon-linf, volume,
    /// ellipsoid.
    #[arg(long, value_name = "LIST")]
    pub metrics: Option<String>,
    /// How ε, volume and ellipsoid scale torques: graspit (about the centre of mass, divided
    /// by the object's largest radius), dexnet (divided by the median moment arm) or q1
    /// (about the contacts' centroid, divided by their mean radius).
    #[arg(long, default_value = "graspit", value_name = "NAME")]
    pub torque_scaling: String,
    /// The abstract model's largest normal force per contact (N; the paper's 13.94 N).
    #[arg(long, default_value_t = 13.94)]
    pub normal_force: f64,
}

impl MetricArgs {
    /// The metrics asked for (default `tendon`) and the classic settings.
    pub fn resolve(&self) -> anyhow::Result<(Vec<MetricName>, ClassicSettings)> {
        flags::positive("--normal-force", self.normal_force, Quantity::Force)?;
        let names = MetricName::parse_list(self.metrics.as_deref().unwrap_or("tendon"))
            .map_err(|e| anyhow::anyhow!("--metrics: {e}"))?;
        let scaling = TorqueScaling::from_name(&self.torque_scaling).ok_or_else(|| {
            anyhow::anyhow!(
                "--torque-scaling: unknown scaling `{}`: use graspit, dexnet or q1",
                self.torque_scaling
            )
        })?;
        Ok((
            names,
            ClassicSettings {
                scaling,
                normal_force: self.normal_force,
            },
        ))
    }
}

/// The metrics as text lines, one per metric: name, value and the reason of a 0 or missing one.
pub fn metrics_text(values: &[MetricValue]) -> String {
    let mut out = String::new();
    for v in values {
        let value = v.value.map_or("-".to_string(), |x| format!("{x:.6}"));
        let why = v
            .reason
            .as_ref()
            .map(|r| format!("  ({r})"))
            .unwrap_or_default();
        out += &format!("  {:<13} {value:>12}{why}\n", v.name.name());
    }
    out
}

/// The task of a command on a grasp: `--task` (a TOML file or a preset) when given, else the
/// grasp file's `task` (a path relative to the grasp file, or a preset).
pub fn grasp_task(flag: Option<&str>, grasp: &GraspFile, path: &Path) -> anyhow::Result<Task> {
    match (flag, &grasp.task) {
        (Some(t), _) => Ok(Task::load(t)?),
        (None, Some(t)) => {
            let resolved = resolve(path, t);
            let spec = if resolved.is_file() {
                resolved.display().to_string()
            } else {
                t.clone()
            };
            Task::load(&spec)
                .with_context(|| format!("{}: task (relative to the grasp file)", path.display()))
        }
        (None, None) => anyhow::bail!(
            "{}: no task: pass --task FILE.toml or a preset, or set `task` in the grasp file",
            path.display()
        ),
    }
}

pub fn run(args: ScoreArgs) -> anyhow::Result<()> {
    let (names, classic) = args.metrics.resolve()?;
    if args.batch.batch.is_some() {
        return batch::run(
            &args.batch,
            &args.input,
            args.task.as_deref(),
            names,
            classic,
        );
    }
    let LoadedGrasp {
        grasp,
        scene,
        contacts,
        settings,
    } = args.input.load()?;
    let path = args.input.path()?;
    let task = grasp_task(args.task.as_deref(), &grasp, path)?;
    let context = || path.display().to_string();
    let result = score(&scene, contacts, &settings, &task).with_context(context)?;
    let explanation = match result.quality.limiting_task {
        Some(i) if result.quality.quality.is_some_and(|q| q <= 1e-9) => {
            explain_zero(&scene, &result, &settings, i).with_context(context)?
        }
        _ => None,
    };
    let radii = ObjectRadii::of(&scene.world);
    let values = metric_values(&scene, &result, &settings, &radii, &classic, &names);
    let limits = if args.explain {
        limiting_directions(&result)
            .into_iter()
            .map(|i| direction_limits(&scene, &result, i, &format!("task wrench {i}")))
            .collect::<Result<Vec<_>, _>>()
            .with_context(context)?
            .into_iter()
            .flatten()
            .collect()
    } else {
        Vec::new()
    };
    let ik_residual = grasp
        .scores
        .as_ref()
        .and_then(|s| s.get("ik_residual"))
        .and_then(Value::as_f64);
    if args.json {
        let mut v = scores_json(
            &scene.world,
            &result.quality,
            &result.reactions,
            &result.contacts,
            result.penetration,
        );
        v["ik_residual"] = json!(ik_residual);
        v["explanation"] = json!(explanation);
        v["metrics"] = metrics_json(&scene, &result, &radii, &classic, &values);
        if args.explain {
            v["limits"] = json!(limits);
        }
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print!("{}", report(path, &scene, &result, ik_residual));
        if let Some(e) = explanation {
            println!("why: {e}");
        }
        if args.metrics.metrics.is_some() {
            let reference = radii.reference(&scene, &result, classic.scaling).ok();
            let how = reference.map_or(String::new(), |r| {
                format!(
                    " (torques divided by {:.4} m, {})",
                    r.length,
                    classic.scaling.name()
                )
            });
            println!("\nmetrics{how}:\n{}", metrics_text(&values).trim_end());
        }
        for l in &limits {
            println!("{}", l.sentence());
        }
    }
    Ok(())
}

/// The task wrenches that attain Q (within 1e-9 relative), the limiting one first.
fn limiting_directions(s: &Score) -> Vec<usize> {
    let Some(q) = s.quality.quality else {
        return Vec::new();
    };
    let mut out: Vec<usize> = s.quality.limiting_task.into_iter().collect();
    for (i, d) in s.quality.directions.iter().enumerate() {
        if d.ratio.is_some_and(|r| r <= q + 1e-9 * q.abs().max(1.0)) && !out.contains(&i) {
            out.push(i);
        }
    }
    out
}

fn report(path: &Path, scene: &Scene, s: &Score, ik_residual: Option<f64>) -> String {
    let name = |b: usize| scene.world.hand.bodies[b].name.clone().unwrap_or_default();
    let stops = if s.reactions.is_empty() {
        String::new()
    } else {
        let names: Vec<String> = s
            .reactions
            .iter()
            .map(|r| r.describe(&scene.world.hand))
            .collect();
        format!(
            " (of which {} passive: {})",
            s.reactions.len(),
            names.join(", ")
        )
    };
    let mut out = format!(
        "{}: {} on {}; {}{stops}\n\ncontacts (scene frame):\n",
        path.display(),
        scene.world.hand_path.display(),
        scene.world.object_path.display(),
        describe(&s.problem)
    );
    for (k, c) in s.contacts.iter().enumerate() {
        out += &format!(
            "  {k}: {:<16} {:<24} point [{:8.4} {:8.4} {:8.4}]  normal [{:6.3} {:6.3} {:6.3}]  depth {:7.3} mm\n",
            name(c.body),
            c.pad.as_deref().unwrap_or("-"),
            c.point.x, c.point.y, c.point.z,
            c.normal.x, c.normal.y, c.normal.z,
            c.depth * 1e3
        );
    }
    out += &format!("maximum penetration: {:.3} mm", s.penetration * 1e3);
    if let Some(r) = ik_residual {
        out += &format!("; IK residual: {:.4} mm", r * 1e3);
    }
    out += "\n\n";
    out += &table(&s.quality);
    if let Some(i) = s.quality.limiting_task {
        let d = &s.quality.directions[i].solution;
        out += &format!("\nat the limiting task wrench {i}:\n");
        for (k, f) in d.contact_forces.iter().enumerate() {
            out += &format!(
                "  contact {k} force [{:8.3} {:8.3} {:8.3}] N\n",
                f.x, f.y, f.z
            );
        }
        // The actuators' columns, then the passive reactions' (see `grasp::actuation`).
        let nu = scene.world.hand.actuators.len();
        let listed = |pairs: Vec<(String, f64)>, unit: &str| {
            let active: Vec<String> = pairs
                .into_iter()
                .filter(|(_, a)| a.abs() > 1e-9)
                .map(|(n, a)| format!("{n} {a:.3}{unit}"))
                .collect();
            if active.is_empty() {
                "none".to_string()
            } else {
                active.join(", ")
            }
        };
        let actuators = actuator_names(&scene.world)
            .into_iter()
            .zip(d.activations.iter().copied())
            .collect();
        out += &format!("  activations: {}\n", listed(actuators, ""));
        if !s.reactions.is_empty() {
            let reactions = s
                .reactions
                .iter()
                .map(|r| r.describe(&scene.world.hand))
                .zip(d.activations[nu..].iter().copied())
                .collect();
            out += &format!("  passive reactions: {}\n", listed(reactions, " N·m"));
        }
    }
    out
}
