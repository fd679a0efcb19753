//! `tendongrasp fit --hand H --object O --targets TARGETS.json --out G.json`.

use super::packages::PackageArgs;
use super::passive::PassiveArgs;
use super::{flags, scale_warning, ScaleSetting};
use anyhow::Context;
use clap::Args;
use serde_json::json;
use std::path::PathBuf;
use std::sync::Arc;
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{
    contact_json, detect_contacts, pad_touches, Scene, SceneContact, TargetsFile, World,
    DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::hand::load_hand_with;
use tendongrasp::ik::{fit, Fit, IkError};
use tendongrasp::numbers::Quantity;

#[derive(Debug, Args)]
pub struct FitArgs {
    /// The hand (MJCF, or URDF for a .urdf file).
    #[arg(long)]
    hand: PathBuf,
    /// The object mesh.
    #[arg(long)]
    object: PathBuf,
    /// Pad → target assignments and the start (JSON; see the README).
    #[arg(long)]
    targets: PathBuf,
    /// The grasp file to write.
    #[arg(long)]
    out: PathBuf,
    /// Overwrite `--out` if it exists.
    #[arg(long)]
    force: bool,
    /// Contact tolerance (m): targets must lie this close to the surface, and the fitted hand's
    /// geoms this close to the object touch it.
    #[arg(long, default_value_t = DEFAULT_CONTACT_TOLERANCE)]
    tolerance: f64,
    /// Warn, instead of failing, when bodies other than the targets' pads touch the object.
    #[arg(long)]
    allow_extra_contacts: bool,
    /// Print the result as JSON (residuals per pad, iterations, detected contacts).
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    passive: PassiveArgs,
    #[command(flatten)]
    packages: PackageArgs,
}

/// Each target's pad error as text lines.
fn pad_errors(spec: &TargetsFile, fit: &Fit) -> String {
    spec.targets
        .iter()
        .zip(fit.position_errors.iter().zip(&fit.normal_errors))
        .map(|(t, (d, a))| {
            format!(
                "  {:<24} {:8.3} mm  {:6.2}°\n",
                t.pad,
                d * 1e3,
                a.to_degrees()
            )
        })
        .collect()
}

/// The fitted pose's contacts, checked against the targets: every target's pad must touch the
/// object, and no other body (a warning with `allow_extra`).
fn check_contacts(
    scene: &Scene,
    spec: &TargetsFile,
    contacts: &[SceneContact],
    allow_extra: bool,
) -> anyhow::Result<Vec<String>> {
    let hand = &scene.world.hand;
    let missing: Vec<&str> = spec
        .targets
        .iter()
        .map(|t| t.pad.as_str())
        .filter(|&name| {
            let pad = hand.pads.iter().position(|p| p.name == name);
            !pad.is_some_and(|p| pad_touches(hand, p, contacts))
        })
        .collect();
    if !missing.is_empty() {
        anyhow::bail!(
            "the fitted hand does not touch the object with {} (no geom of the pad's body within the contact tolerance at the pad): the grasp would not score as fitted; nothing written",
            missing.join(", ")
        );
    }
    let pad_bodies: Vec<usize> = spec
        .targets
        .iter()
        .filter_map(|t| scene.world.hand.pads.iter().find(|p| p.name == t.pad))
        .map(|p| p.body)
        .collect();
    let mut extra: Vec<String> = contacts
        .iter()
        .filter(|c| !pad_bodies.contains(&c.body))
        .map(|c| {
            scene.world.hand.bodies[c.body]
                .name
                .clone()
                .unwrap_or_default()
        })
        .collect();
    extra.dedup();
    if extra.is_empty() {
        return Ok(Vec::new());
    }
    let message = format!(
        "bodies other than the targets' pads touch the object: {}",
        extra.join(", ")
    );
    if !allow_extra {
        anyhow::bail!("{message}; they would take part in the grasp's score (pass --allow-extra-contacts to accept them); nothing written");
    }
    Ok(vec![message])
}

pub fn run(args: FitArgs) -> anyhow::Result<()> {
    flags::non_negative("--tolerance", args.tolerance, Quantity::Length)?;
    check_output(
        &args.out,
        &[
            ("--hand", &args.hand),
            ("--object", &args.object),
            ("--targets", &args.targets),
        ],
        args.force,
    )?;
    let spec = TargetsFile::read(&args.targets)?;
    let model = load_hand_with(&args.hand, &args.packages.packages()?)?;
    let in_targets = |e: tendongrasp::grasp::GraspError| e.in_file(&args.targets);
    let object_pose = spec
        .object_pose
        .isometry("object_pose")
        .map_err(in_targets)?;
    let world = World::from_hand(
        model,
        args.hand.clone(),
        &args.object,
        spec.object_scale,
        object_pose,
    )?;
    let mut scene = Scene::new(Arc::new(world));
    let mut settings = spec.metric.clone().unwrap_or_default();
    settings
        .passive
        .extend(&args.passive.spec(&scene.world.hand)?);
    let targets = spec.scene_targets(&scene).map_err(in_targets)?;
    spec.check_on_surface(&scene, &targets, args.tolerance)
        .map_err(in_targets)?;
    let (base, qpos) = spec.start(&mut scene, &targets).map_err(in_targets)?;
    let obstacle = scene.world.obstacle();
    let options = spec.options(&scene, &settings).map_err(in_targets)?;
    let result = match fit(
        &scene.world.hand,
        &targets,
        base,
        &qpos,
        Some(obstacle),
        &options,
    ) {
        Ok(f) => f,
        Err(IkError::Unreachable { reason, fit }) => {
            eprint!("{}", pad_errors(&spec, &fit));
            let cap = if fit.iterations >= options.max_iterations {
                format!(
                    " (stopped at the iteration cap, max_iterations = {})",
                    options.max_iterations
                )
            } else {
                String::new()
            };
            anyhow::bail!(
                "{}: the targets are out of reach after {} iterations{cap}: {reason}; nothing written",
                args.targets.display(),
                fit.iterations
            );
        }
        Err(e) => return Err(e).with_context(|| args.targets.display().to_string()),
    };
    scene.set_pose(result.base_pose, &result.qpos);
    let contacts = detect_contacts(&scene, args.tolerance);
    let mut warnings: Vec<String> = scene
        .all_warnings()
        .map(|w| {
            scale_warning(
                w,
                spec.object_scale,
                ScaleSetting::Field("the targets file"),
            )
        })
        .collect();
    warnings.extend(
        check_contacts(&scene, &spec, &contacts, args.allow_extra_contacts)
            .with_context(|| args.targets.display().to_string())?,
    );
    let grasp = spec.grasp_file(
        &scene,
        &args.out,
        &settings,
        result.position_residual(),
        result.penetration,
    );
    write_atomic(&args.out, grasp.to_json().as_bytes())?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    if args.json {
        let pads: Vec<_> = spec
            .targets
            .iter()
            .zip(result.position_errors.iter().zip(&result.normal_errors))
            .map(|(t, (d, a))| json!({ "pad": t.pad, "position_error": d, "normal_error": a }))
            .collect();
        let v = json!({
            "grasp": args.out.display().to_string(),
            "iterations": result.iterations,
            "max_iterations": options.max_iterations,
            "pads": pads,
            "penetration": result.penetration,
            "contacts": contacts.iter().map(|c| contact_json(&scene.world, c)).collect::<Vec<_>>(),
            "warnings": warnings,
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
        return Ok(());
    }
    println!(
        "{}: {} pads fitted in {} iterations; largest error {:.4} mm, {:.3}°; penetration {:.4} mm; {} contacts detected",
        args.out.display(),
        targets.len(),
        result.iterations,
        result.position_residual() * 1e3,
        result.normal_residual().to_degrees(),
        result.penetration * 1e3,
        contacts.len()
    );
    Ok(())
}
