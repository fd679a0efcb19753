//! `tendongrasp score --grasp G.json --task T.toml [--hand H] [--object O] [--json]`.

use super::packages::PackageArgs;
use super::passive::PassiveArgs;
use super::solve::{describe, table};
use super::{flags, scale_warning, ScaleSetting};
use anyhow::Context;
use clap::Args;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use tendongrasp::grasp::{
    actuator_names, detect_contacts, explain_zero, explicit_contact_warnings, explicit_contacts,
    resolve, score, scores_json, GraspFile, MetricSettings, Scene, SceneContact, Score,
    DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::numbers::Quantity;
use tendongrasp::task::Task;

/// The posed grasp a command reads: the grasp file, optional replacements of its hand and
/// object, and the contact detection tolerance (shared by `score` and `forces`).
#[derive(Debug, Args)]
pub struct GraspInput {
    /// The grasp file (JSON).
    #[arg(long)]
    pub grasp: PathBuf,
    /// Use this hand file instead of the grasp's.
    #[arg(long)]
    hand: Option<PathBuf>,
    /// Use this object file instead of the grasp's.
    #[arg(long)]
    object: Option<PathBuf>,
    /// Contact detection tolerance (m): geoms this close to the object touch it.
    #[arg(long, default_value_t = DEFAULT_CONTACT_TOLERANCE)]
    tolerance: f64,
    #[command(flatten)]
    passive: PassiveArgs,
    #[command(flatten)]
    packages: PackageArgs,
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
    /// The grasp file, its scene, its contacts (explicit or detected) and its settings.
    pub fn load(&self) -> anyhow::Result<LoadedGrasp> {
        let path = &self.grasp;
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
pub struct ScoreArgs {
    #[command(flatten)]
    input: GraspInput,
    /// The task: a TOML file or a preset (support, push_down, axes, sphere); default: the grasp
    /// file's `task`.
    #[arg(long)]
    task: Option<String>,
    /// Print JSON (the `solve` result plus `contacts` and `penetration`).
    #[arg(long)]
    json: bool,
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
    let LoadedGrasp {
        grasp,
        scene,
        contacts,
        settings,
    } = args.input.load()?;
    let path = &args.input.grasp;
    let task = grasp_task(args.task.as_deref(), &grasp, path)?;
    let context = || path.display().to_string();
    let result = score(&scene, contacts, &settings, &task).with_context(context)?;
    let explanation = match result.quality.limiting_task {
        Some(i) if result.quality.quality.is_some_and(|q| q <= 1e-9) => {
            explain_zero(&scene, &result, &settings, i).with_context(context)?
        }
        _ => None,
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
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print!("{}", report(path, &scene, &result, ik_residual));
        if let Some(e) = explanation {
            println!("why: {e}");
        }
    }
    Ok(())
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
