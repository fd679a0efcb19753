//! `tendongrasp paper [--out DIR]`: the experiments of Fu & Pollard (IROS 2006) on the bundled
//! hands, written as SVG figures, grasp files and a README.

use clap::Args;
use std::path::{Path, PathBuf};
use std::time::Instant;
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::paper::poses::PaperHand;
use tendongrasp::paper::{poses, report, run_hand, synthesis};

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// The folder to write the report to (created if missing).
    #[arg(long, default_value = "report/paper")]
    out: PathBuf,
    /// Overwrite the report's files if they exist.
    #[arg(long)]
    force: bool,
}

/// The project folder holding the bundled hands and objects.
fn project_root() -> PathBuf {
    let hand = super::synth::bundled(PaperHand::Human.file());
    hand.parent()
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

pub fn run(args: PaperArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let root = project_root();
    let hands = [PaperHand::Human, PaperHand::Shadow];
    let mut names: Vec<PathBuf> = vec!["README.md".into()];
    for hand in hands {
        let (forces, twist) = report::figure_files(hand);
        names.extend([forces.into(), twist.into()]);
        for spec in poses::pose_table(hand) {
            names.push(poses::grasp_name(hand, spec.key));
        }
    }
    names.extend(synthesis::SYNTHESIS_FILES.map(PathBuf::from));
    if std::fs::metadata(&args.out).is_ok_and(|m| !m.is_dir()) {
        anyhow::bail!("--out {}: is not a folder", args.out.display());
    }
    for name in &names {
        check_output(&args.out.join(name), &[], args.force)?;
    }
    let mut results = Vec::new();
    for hand in hands {
        results.push(run_hand(hand, &root, &args.out).map_err(anyhow::Error::msg)?);
    }
    let figure9 = synthesis::figure9(&root, &args.out).map_err(anyhow::Error::msg)?;
    std::fs::create_dir_all(&args.out).map_err(|e| {
        anyhow::anyhow!(
            "--out {}: cannot create the folder: {e}",
            args.out.display()
        )
    })?;
    for e in &results {
        let (forces, twist) = report::figure_files(e.hand);
        write_atomic(&args.out.join(forces), report::forces_svg(e).as_bytes())?;
        write_atomic(&args.out.join(twist), report::twist_svg(e).as_bytes())?;
        for p in &e.poses {
            if let Ok(f) = &p.outcome {
                write_atomic(
                    &args.out.join(poses::grasp_name(e.hand, p.spec.key)),
                    f.grasp.to_json().as_bytes(),
                )?;
            }
        }
    }
    for (g, file) in figure9.grasps.iter().zip(synthesis::SYNTHESIS_FILES) {
        if let Ok(g) = g {
            write_atomic(&args.out.join(file), g.grasp.to_json().as_bytes())?;
        }
    }
    write_atomic(
        &args.out.join("README.md"),
        report::readme(&results, &figure9).as_bytes(),
    )?;
    eprintln!(
        "wrote {} ({:.1} s)",
        args.out.join("README.md").display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
