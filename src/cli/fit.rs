//! `tendongrasp fit --hand H --object O --targets TARGETS.json --out G.json`.

use anyhow::Context;
use clap::Args;
use std::path::PathBuf;
use tendongrasp::grasp::{Scene, TargetsFile};
use tendongrasp::hand::load_hand;
use tendongrasp::ik::{fit, IkError, Obstacle};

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
}

pub fn run(args: FitArgs) -> anyhow::Result<()> {
    if args.out.exists() && !args.force {
        anyhow::bail!(
            "{} exists: pass --force to overwrite it",
            args.out.display()
        );
    }
    let spec = TargetsFile::read(&args.targets)?;
    let model = load_hand(&args.hand)?;
    let object_pose = spec
        .object_pose
        .isometry("object_pose")
        .map_err(|e| e.in_file(&args.targets))?;
    let mut scene = Scene::from_parts(
        model,
        args.hand.clone(),
        &args.object,
        spec.object_scale,
        object_pose,
        Default::default(),
    )?;
    let in_targets = |e: tendongrasp::grasp::GraspError| e.in_file(&args.targets);
    let targets = spec.scene_targets(&scene).map_err(in_targets)?;
    let (base, qpos) = spec.start(&mut scene, &targets).map_err(in_targets)?;
    let obstacle = Obstacle {
        shape: &scene.object,
        pose: scene.object_pose,
    };
    let options = spec.options(&scene).map_err(in_targets)?;
    let result = match fit(&scene.hand, &targets, base, &qpos, Some(obstacle), &options) {
        Ok(f) => f,
        Err(IkError::Unreachable { reason, fit }) => {
            for (t, (d, a)) in spec
                .targets
                .iter()
                .zip(fit.position_errors.iter().zip(&fit.normal_errors))
            {
                eprintln!(
                    "  {:<24} {:8.3} mm  {:6.2}°",
                    t.pad,
                    d * 1e3,
                    a.to_degrees()
                );
            }
            anyhow::bail!(
                "{}: the targets are out of reach after {} iterations: {reason}; nothing written",
                args.targets.display(),
                fit.iterations
            );
        }
        Err(e) => return Err(e).with_context(|| args.targets.display().to_string()),
    };
    scene.base_pose = result.base_pose;
    scene.state.qpos.copy_from_slice(&result.qpos);
    scene.state.forward(&scene.hand);
    let grasp = spec.grasp_file(
        &scene,
        &args.out,
        result.position_residual(),
        result.penetration,
    );
    std::fs::write(&args.out, grasp.to_json())
        .with_context(|| format!("{}: cannot write the grasp", args.out.display()))?;
    for w in &scene.warnings {
        eprintln!("warning: {w}");
    }
    println!(
        "{}: {} pads fitted in {} iterations; largest error {:.4} mm, {:.3}°; penetration {:.4} mm",
        args.out.display(),
        targets.len(),
        result.iterations,
        result.position_residual() * 1e3,
        result.normal_residual().to_degrees(),
        result.penetration * 1e3
    );
    Ok(())
}
