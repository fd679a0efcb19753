//! `tendongrasp hand fk`.

use anyhow::Context;
use clap::{Args, Subcommand};
use nalgebra::UnitQuaternion;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::PathBuf;
use tendongrasp::hand::{load_mjcf, HandState, JointKind};

#[derive(Debug, Subcommand)]
pub enum HandCommand {
    /// Forward kinematics: every named body's and site's world pose.
    Fk(FkArgs),
}

#[derive(Debug, Args)]
pub struct FkArgs {
    /// The hand (MJCF).
    file: PathBuf,
    /// JSON object of joint values by name (MuJoCo qpos values; unnamed joints keep their
    /// reference value).
    #[arg(long)]
    joints: Option<PathBuf>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn run(command: HandCommand) -> anyhow::Result<()> {
    match command {
        HandCommand::Fk(args) => fk(args),
    }
}

/// `[w, x, y, z]` with w ≥ 0, as MuJoCo's `xquat` up to sign.
fn wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

fn fk(args: FkArgs) -> anyhow::Result<()> {
    let model = load_mjcf(&args.file)?;
    let mut state = HandState::new(&model);
    if let Some(path) = &args.joints {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("{}: cannot read the file", path.display()))?;
        let values: BTreeMap<String, f64> = serde_json::from_str(&text).with_context(|| {
            format!(
                "{}: expected a JSON object of joint names to numbers",
                path.display()
            )
        })?;
        for (name, value) in &values {
            let j = model.joint(name).with_context(|| {
                format!(
                    "{}: unknown joint `{name}` in {}",
                    path.display(),
                    args.file.display()
                )
            })?;
            let joint = &model.joints[j];
            if !matches!(joint.kind, JointKind::Hinge | JointKind::Slide) {
                anyhow::bail!(
                    "{}: joint `{name}` is a ball or free joint; give hinge and slide values only",
                    path.display()
                );
            }
            if !value.is_finite() {
                anyhow::bail!(
                    "{}: joint `{name}`: the value must be a finite number",
                    path.display()
                );
            }
            if let Some([lo, hi]) = joint.range {
                if *value < lo || *value > hi {
                    eprintln!("warning: {}: joint `{name}` = {value} is outside its range [{lo}, {hi}]; used as given", path.display());
                }
            }
            state.set_joint(&model, name, *value)?;
        }
        state.forward(&model);
    }
    let named = |name: &Option<String>,
                 pos: &nalgebra::Vector3<f64>,
                 q: &UnitQuaternion<f64>|
     -> Option<Value> {
        name.as_ref()
            .map(|n| json!({ "name": n, "position": [pos.x, pos.y, pos.z], "quaternion": wxyz(q) }))
    };
    let bodies: Vec<Value> = (0..model.bodies.len())
        .filter_map(|b| {
            named(
                &model.bodies[b].name,
                &state.body_pos[b],
                &state.body_quat[b],
            )
        })
        .collect();
    let sites: Vec<Value> = (0..model.sites.len())
        .filter_map(|s| {
            named(
                &model.sites[s].name,
                &state.site_pos[s],
                &state.site_quat[s],
            )
        })
        .collect();
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({ "bodies": bodies, "sites": sites }))?
        );
        return Ok(());
    }
    for (kind, list) in [("body", &bodies), ("site", &sites)] {
        for v in list {
            let p: Vec<String> = v["position"]
                .as_array()
                .unwrap_or(&Vec::new())
                .iter()
                .map(|x| format!("{:9.5}", x.as_f64().unwrap_or(0.0)))
                .collect();
            let q: Vec<String> = v["quaternion"]
                .as_array()
                .unwrap_or(&Vec::new())
                .iter()
                .map(|x| format!("{:8.5}", x.as_f64().unwrap_or(0.0)))
                .collect();
            println!(
                "{kind} {:<24} position [{}] quaternion [{}]",
                v["name"].as_str().unwrap_or(""),
                p.join(" "),
                q.join(" ")
            );
        }
    }
    Ok(())
}
