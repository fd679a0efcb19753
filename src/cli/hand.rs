//! `tendongrasp hand fk`.

use super::doing::doing;
use super::packages::PackageArgs;
use super::reach::Reach;
use anyhow::Context;
use clap::{Args, Subcommand};
use nalgebra::UnitQuaternion;
use serde_json::{json, Value};
use std::collections::{BTreeMap, HashMap};
use std::path::PathBuf;
use tendongrasp::hand::{load_hand_with, ActuatorTarget, HandState, JointKind, PadSource};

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
    #[command(flatten)]
    packages: PackageArgs,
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
    #[command(flatten)]
    packages: PackageArgs,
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
    let _doing = doing(format!("loading the hand {}", args.file.display()));
    let model = load_hand_with(&args.file, &args.packages.packages()?)?;
    let mut state = HandState::new(&model);
    if let Some(path) = &args.joints {
        let _doing = doing(format!("reading the joint values {}", path.display()));
        let values = read_joint_values(path)?;
        for (name, value) in &values {
            let warning = state
                .set_joint(&model, name, *value)
                .with_context(|| format!("{}: for {}", path.display(), args.file.display()))?;
            if let Some(w) = warning {
                eprintln!("warning: {}: {w}", path.display());
            }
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

/// A JSON object of joint names to numbers, read through the size-limited reader.
fn read_joint_values(path: &std::path::Path) -> anyhow::Result<BTreeMap<String, f64>> {
    let text = tendongrasp::format::read_text(
        path,
        tendongrasp::format::MAX_PROBLEM_FILE_BYTES,
        "a joint-values file",
    )?;
    serde_json::from_str(&text).map_err(|e| {
        anyhow::anyhow!(
            "{}: line {}, column {}: expected a JSON object of joint names to numbers ({})",
            path.display(),
            e.line(),
            e.column(),
            tendongrasp::format::redact(e.to_string().split(" at line ").next().unwrap_or(""))
        )
    })
}

fn kind(k: JointKind) -> &'static str {
    match k {
        JointKind::Hinge => "hinge",
        JointKind::Slide => "slide",
        JointKind::Ball => "ball",
        JointKind::Free => "free",
    }
}

fn digits_text(v: &Value) -> String {
    let names: Vec<&str> = v
        .as_array()
        .map(|d| d.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    names.join("+")
}

fn info(args: InfoArgs) -> anyhow::Result<()> {
    let _doing = doing(format!("loading the hand {}", args.file.display()));
    let model = load_hand_with(&args.file, &args.packages.packages()?)?;
    let _doing = doing("computing what its actuators reach");
    let state = HandState::new(&model);
    let Reach {
        digits,
        torque_ranges,
    } = Reach::new(&model, &state);
    // Actuators per digit combination, in order of first appearance.
    let mut per_digit: Vec<(String, usize)> = Vec::new();
    let mut slot: HashMap<String, usize> = HashMap::new();
    for d in &digits {
        let key = d.join("+");
        let k = *slot.entry(key.clone()).or_insert_with(|| {
            per_digit.push((key, 0));
            per_digit.len() - 1
        });
        per_digit[k].1 += 1;
    }
    let name = |n: &Option<String>| n.clone().unwrap_or_else(|| "(unnamed)".into());
    let joints: Vec<Value> = model
        .joints
        .iter()
        .map(|j| json!({ "name": name(&j.name), "type": kind(j.kind), "range": j.range }))
        .collect();
    let actuators: Vec<Value> = model
        .actuators
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let target = match a.target {
                ActuatorTarget::Joint(j) => format!("joint {}", name(&model.joints[j].name)),
                ActuatorTarget::FixedTendon(t) => format!("fixed tendon {}", name(&model.tendons[t].name)),
                ActuatorTarget::SpatialTendon(t) => format!("spatial tendon {}", name(&model.spatial_tendons[t].name)),
            };
            json!({ "name": name(&a.name), "target": target, "gear": a.gear, "force_range": a.force_range, "force_limits": a.force_limits(), "digits": digits[i] })
        })
        .collect();
    let mut warnings = model.warnings.clone();
    let unlimited: Vec<String> = model
        .actuators
        .iter()
        .filter(|a| a.force_limits().is_none())
        .map(|a| name(&a.name))
        .collect();
    if !unlimited.is_empty() {
        warnings.push(format!(
            "{} actuators have no force limits ({}...): the metric needs a maximum force per actuator; add forcerange (and forcelimited=\"true\") from the hand's data sheet",
            unlimited.len(),
            unlimited.iter().take(3).cloned().collect::<Vec<_>>().join(", ")
        ));
    }
    let torque: Vec<Value> = model
        .joints
        .iter()
        .zip(torque_ranges)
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
        let inequalities: Vec<[String; 2]> = model
            .passive
            .inequalities
            .iter()
            .map(|i| {
                [
                    name(&model.joints[i.lesser].name),
                    name(&model.joints[i.greater].name),
                ]
            })
            .collect();
        let counts: serde_json::Map<String, Value> = per_digit
            .iter()
            .map(|(k, n)| (k.clone(), json!(n)))
            .collect();
        let notes: serde_json::Map<String, Value> = model
            .notes
            .iter()
            .map(|(k, v)| (k.clone(), json!(v)))
            .collect();
        let v = json!({ "joints": joints, "actuators": actuators, "dof": model.nv, "pads": pads, "torque_ranges": torque, "actuators_per_digit": counts, "notes": notes, "joint_inequalities": inequalities, "passive": model.passive.spec(&model), "warnings": warnings });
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
    let interval = |v: &Value| match v.as_array() {
        Some(r) if r.len() == 2 => format!(
            "[{:.4}, {:.4}]",
            r[0].as_f64().unwrap_or(f64::NAN),
            r[1].as_f64().unwrap_or(f64::NAN)
        ),
        _ => "none".to_string(),
    };
    for (j, t) in joints.iter().zip(&torque) {
        println!(
            "  joint {:<20} {:<6} range {:<20} torque range {} N·m",
            j["name"].as_str().unwrap_or(""),
            j["type"].as_str().unwrap_or(""),
            interval(&j["range"]),
            interval(&t["torque_range"])
        );
    }
    for (a, actuator) in actuators.iter().zip(&model.actuators) {
        let source = match (actuator.force_range, actuator.muscle_force) {
            (Some(_), _) => "forcerange",
            (None, Some(_)) => "muscle, pulls only",
            (None, None) => "unlimited",
        };
        println!(
            "  actuator {:<16} {:<32} force {} ({source}) on {}",
            a["name"].as_str().unwrap_or(""),
            a["target"].as_str().unwrap_or(""),
            interval(&a["force_limits"]),
            digits_text(&a["digits"])
        );
    }
    let counts: Vec<String> = per_digit.iter().map(|(k, n)| format!("{k} {n}")).collect();
    println!("  actuators per digit: {}", counts.join(", "));
    for p in &pads {
        println!(
            "  pad {:<24} on {:<16} ({})",
            p["name"].as_str().unwrap_or(""),
            p["body"].as_str().unwrap_or(""),
            p["source"].as_str().unwrap_or("")
        );
    }
    let passive = model.passive.spec(&model);
    for i in &passive.inequalities {
        println!("  passive: stop {i} (acts where the pose is on it)");
    }
    for j in &passive.rigid {
        println!("  passive: {j} rigid");
    }
    if passive.joint_limits {
        println!("  passive: joints react at their range limits");
    }
    for (k, v) in &model.notes {
        println!("note ({k}): {v}");
    }
    for w in &warnings {
        println!("warning: {w}");
    }
    Ok(())
}
