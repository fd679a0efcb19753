//! `tendongrasp hand fk`.

use anyhow::Context;
use clap::{Args, Subcommand};
use nalgebra::UnitQuaternion;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::PathBuf;
use tendongrasp::hand::{load_hand, ActuatorTarget, HandModel, HandState, JointKind, PadSource};

#[derive(Debug, Subcommand)]
pub enum HandCommand {
    /// Joints, actuators, degrees of freedom, joint torque ranges and warnings.
    Info(InfoArgs),
    /// Forward kinematics: every named body's and site's world pose.
    Fk(FkArgs),
}

#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The hand (MJCF, or URDF for a .urdf file).
    file: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
pub struct FkArgs {
    /// The hand (MJCF, or URDF for a .urdf file).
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
        HandCommand::Info(args) => info(args),
        HandCommand::Fk(args) => fk(args),
    }
}

/// `[w, x, y, z]` with w ≥ 0, as MuJoCo's `xquat` up to sign.
fn wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

fn fk(args: FkArgs) -> anyhow::Result<()> {
    let model = load_hand(&args.file)?;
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

fn kind(k: JointKind) -> &'static str {
    match k {
        JointKind::Hinge => "hinge",
        JointKind::Slide => "slide",
        JointKind::Ball => "ball",
        JointKind::Free => "free",
    }
}

/// Each joint's torque range from the actuators: `Σ_a moment_a · [lo_a, hi_a]` (interval sums),
/// over the actuators with force limits.
fn torque_ranges(model: &HandModel) -> Vec<[f64; 2]> {
    let mut ranges = vec![[0.0, 0.0]; model.nv];
    for (a, actuator) in model.actuators.iter().enumerate() {
        let (Some([lo, hi]), Some(moment)) = (actuator.force_range, model.actuator_moment(a))
        else {
            continue;
        };
        for (dof, m) in moment.iter().enumerate() {
            let (x, y) = (m * lo, m * hi);
            ranges[dof][0] += x.min(y);
            ranges[dof][1] += x.max(y);
        }
    }
    ranges
}

fn info(args: InfoArgs) -> anyhow::Result<()> {
    let model = load_hand(&args.file)?;
    let name = |n: &Option<String>| n.clone().unwrap_or_else(|| "(unnamed)".into());
    let joints: Vec<Value> = model
        .joints
        .iter()
        .map(|j| json!({ "name": name(&j.name), "type": kind(j.kind), "range": j.range }))
        .collect();
    let actuators: Vec<Value> = model
        .actuators
        .iter()
        .map(|a| {
            let target = match a.target {
                ActuatorTarget::Joint(j) => format!("joint {}", name(&model.joints[j].name)),
                ActuatorTarget::FixedTendon(t) => format!("fixed tendon {}", name(&model.tendons[t].name)),
                ActuatorTarget::SpatialTendon => "spatial tendon".to_string(),
            };
            json!({ "name": name(&a.name), "target": target, "gear": a.gear, "force_range": a.force_range })
        })
        .collect();
    let mut warnings = Vec::new();
    let unlimited: Vec<String> = model
        .actuators
        .iter()
        .filter(|a| a.force_range.is_none())
        .map(|a| name(&a.name))
        .collect();
    if !unlimited.is_empty() {
        warnings.push(format!(
            "{} actuators have no force limits ({}...): the metric needs a maximum force per actuator; add forcerange (and forcelimited=\"true\") from the hand's data sheet",
            unlimited.len(),
            unlimited.iter().take(3).cloned().collect::<Vec<_>>().join(", ")
        ));
    }
    let spatial = model
        .actuators
        .iter()
        .filter(|a| a.target == ActuatorTarget::SpatialTendon)
        .count();
    if spatial > 0 {
        warnings.push(format!("{spatial} actuators act through spatial tendons, whose pose-dependent moment arms are not modelled yet"));
    }
    let torque: Vec<Value> = model
        .joints
        .iter()
        .zip(torque_ranges(&model))
        .filter(|(j, _)| j.kind.nv() == 1)
        .map(|(j, r)| json!({ "joint": name(&j.name), "torque_range": r }))
        .collect();
    let pads: Vec<Value> = model
        .pads
        .iter()
        .map(|p| {
            let source = match p.source {
                PadSource::Site => "site",
                PadSource::Sidecar => "sidecar",
                PadSource::Derived => "derived",
            };
            json!({ "name": p.name, "body": name(&model.bodies[p.body].name), "position": p.position.as_slice(), "normal": p.normal.as_slice(), "source": source })
        })
        .collect();
    if args.json {
        let v = json!({ "joints": joints, "actuators": actuators, "dof": model.nv, "pads": pads, "torque_ranges": torque, "warnings": warnings });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "{}: {} bodies, {} joints, {} dof, {} actuators, {} fixed tendons",
        args.file.display(),
        model.bodies.len() - 1,
        model.joints.len(),
        model.nv,
        model.actuators.len(),
        model.tendons.len()
    );
    for (j, t) in joints.iter().zip(&torque) {
        println!(
            "  joint {:<14} {:<6} range {:<32} torque range {}",
            j["name"].as_str().unwrap_or(""),
            j["type"].as_str().unwrap_or(""),
            j["range"].to_string(),
            t["torque_range"]
        );
    }
    for a in &actuators {
        println!(
            "  actuator {:<14} {:<28} force range {}",
            a["name"].as_str().unwrap_or(""),
            a["target"].as_str().unwrap_or(""),
            a["force_range"]
        );
    }
    for p in &pads {
        println!(
            "  pad {:<24} on {:<16} ({})",
            p["name"].as_str().unwrap_or(""),
            p["body"].as_str().unwrap_or(""),
            p["source"].as_str().unwrap_or("")
        );
    }
    for w in &warnings {
        println!("warning: {w}");
    }
    Ok(())
}
