//! `tendongrasp score --grasp G.json --task T.toml [--hand H] [--object O] [--json]`.

use super::solve::{describe, table};
use anyhow::Context;
use clap::Args;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use tendongrasp::format::quality_json;
use tendongrasp::grasp::{
    detect_contacts, explicit_contacts, resolve, score, GraspFile, Scene, SceneContact, Score,
    DEFAULT_CONTACT_TOLERANCE,
};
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
}

impl GraspInput {
    /// The grasp file, its scene and its contacts (explicit or detected).
    pub fn load(&self) -> anyhow::Result<(GraspFile, Scene, Vec<SceneContact>)> {
        let path = &self.grasp;
        if !(self.tolerance.is_finite() && self.tolerance >= 0.0) {
            anyhow::bail!("--tolerance must be a distance ≥ 0 (metres)");
        }
        let grasp = GraspFile::read(path)?;
        let scene = Scene::load(path, &grasp, self.hand.as_deref(), self.object.as_deref())?;
        let contacts = match &grasp.contacts {
            Some(specs) => explicit_contacts(&scene, specs).map_err(|e| e.in_file(path))?,
            None => detect_contacts(&scene, self.tolerance),
        };
        for w in &scene.warnings {
            eprintln!("warning: {}: {w}", path.display());
        }
        Ok((grasp, scene, contacts))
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

/// A contact as JSON.
pub fn contact_json(scene: &Scene, c: &SceneContact) -> Value {
    json!({
        "body": scene.hand.bodies[c.body].name,
        "pad": c.pad,
        "geom": c.geom,
        "point": c.point.as_slice(),
        "normal": c.normal.as_slice(),
        "depth": c.depth,
    })
}

pub fn run(args: ScoreArgs) -> anyhow::Result<()> {
    let (grasp, scene, contacts) = args.input.load()?;
    let path = &args.input.grasp;
    let task_spec = match (&args.task, &grasp.task) {
        (Some(t), _) => t.clone(),
        (None, Some(t)) => {
            let resolved = resolve(path, t);
            if resolved.is_file() {
                resolved.display().to_string()
            } else {
                t.clone()
            }
        }
        (None, None) => anyhow::bail!(
            "{}: no task: pass --task FILE.toml or a preset, or set `task` in the grasp file",
            path.display()
        ),
    };
    let task = Task::load(&task_spec)?;
    let settings = grasp.metric.unwrap_or_default();
    let result =
        score(&scene, contacts, &settings, &task).with_context(|| path.display().to_string())?;
    let ik_residual = grasp
        .scores
        .as_ref()
        .and_then(|s| s.get("ik_residual"))
        .and_then(Value::as_f64);
    if args.json {
        let mut v = quality_json(&result.quality);
        v["contacts"] = result
            .contacts
            .iter()
            .map(|c| contact_json(&scene, c))
            .collect();
        v["penetration"] = json!(result.penetration);
        v["ik_residual"] = json!(ik_residual);
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        print!("{}", report(path, &scene, &result, ik_residual));
    }
    Ok(())
}

fn report(path: &Path, scene: &Scene, s: &Score, ik_residual: Option<f64>) -> String {
    let name = |b: usize| scene.hand.bodies[b].name.clone().unwrap_or_default();
    let reactions = s.problem.actuator_count() - scene.hand.actuators.len();
    let stops = if reactions > 0 {
        format!(" (of which {reactions} the reactions of active joint inequalities)")
    } else {
        String::new()
    };
    let mut out = format!(
        "{}: {} on {}; {}{stops}\n\ncontacts (scene frame):\n",
        path.display(),
        scene.hand_path.display(),
        scene.object_path.display(),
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
        // Actuators, then the reactions of active joint inequalities (see `grasp::actuation`).
        let names: Vec<String> = scene
            .hand
            .actuators
            .iter()
            .map(|a| a.name.clone().unwrap_or_default())
            .chain((0..).map(|k| format!("joint-inequality reaction {k}")))
            .take(d.activations.len())
            .collect();
        let active: Vec<String> = d
            .activations
            .iter()
            .zip(&names)
            .filter(|(a, _)| a.abs() > 1e-9)
            .map(|(a, n)| format!("{n} {a:.3}"))
            .collect();
        out += &format!(
            "  activations: {}\n",
            if active.is_empty() {
                "none".to_string()
            } else {
                active.join(", ")
            }
        );
    }
    out
}
