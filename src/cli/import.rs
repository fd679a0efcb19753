//! `tendongrasp import --from dexgraspnet|bodex|dexgraspbench FILE --hand H --object O --out
//! grasps.json`: a dataset's grasps as grasp files.

use super::packages::PackageArgs;
use clap::{Args, ValueEnum};
use serde_json::{json, Value};
use std::path::PathBuf;
use tendongrasp::dataset::{self, Format};
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::relative_path;
use tendongrasp::hand::load_hand_with;

/// The dataset formats `import` reads.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum DatasetFormat {
    /// DexGraspNet: an .npy list of dicts with `qpos` by joint name and `scale`.
    Dexgraspnet,
    /// BODex: an .npy dict with `robot_pose` [..., 7 + n], `obj_scale`, `obj_pose`.
    Bodex,
    /// DexGraspBench: an .npy dict with `grasp_qpos` [7 + n], `obj_scale`, `obj_pose`.
    Dexgraspbench,
}

impl DatasetFormat {
    fn format(self) -> Format {
        match self {
            DatasetFormat::Dexgraspnet => Format::DexGraspNet,
            DatasetFormat::Bodex => Format::Bodex,
            DatasetFormat::Dexgraspbench => Format::DexGraspBench,
        }
    }

    fn name(self) -> &'static str {
        match self {
            DatasetFormat::Dexgraspnet => "dexgraspnet",
            DatasetFormat::Bodex => "bodex",
            DatasetFormat::Dexgraspbench => "dexgraspbench",
        }
    }
}

#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The dataset's format.
    #[arg(long = "from", value_enum)]
    from: DatasetFormat,
    /// The dataset file (.npy).
    file: PathBuf,
    /// The hand the grasps are for (MJCF, or URDF).
    #[arg(long)]
    hand: PathBuf,
    /// The object mesh the grasps hold.
    #[arg(long)]
    object: PathBuf,
    /// The grasps file to write (JSON: `grasps`, a list of grasp files).
    #[arg(long)]
    out: PathBuf,
    /// Overwrite `--out` if it exists.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    packages: PackageArgs,
}

pub fn run(args: ImportArgs) -> anyhow::Result<()> {
    check_output(
        &args.out,
        &[
            ("the dataset file", &args.file),
            ("--hand", &args.hand),
            ("--object", &args.object),
        ],
        args.force,
    )?;
    if !args.object.is_file() {
        anyhow::bail!("--object: {} is not a file", args.object.display());
    }
    let hand = load_hand_with(&args.hand, &args.packages.packages()?)?;
    let grasps = dataset::read(args.from.format(), &args.file, &hand)?;
    if grasps.is_empty() {
        anyhow::bail!(
            "{}: the file holds no grasps; nothing written",
            args.file.display()
        );
    }
    // Joint values outside the hand's ranges are kept (the dataset's), and counted.
    let mut outside = 0;
    let mut first = None;
    for (k, g) in grasps.iter().enumerate() {
        let beyond = g.joints.iter().find(|(name, &v)| {
            hand.joint(name)
                .and_then(|j| hand.joints[j].range)
                .is_some_and(|[lo, hi]| v < lo - 1e-9 || v > hi + 1e-9)
        });
        if let Some((name, v)) = beyond {
            outside += 1;
            first.get_or_insert(format!("grasp {k}: {name} = {v}"));
        }
    }
    let files: Vec<Value> = grasps
        .iter()
        .map(|g| serde_json::to_value(g.grasp_file(&args.hand, &args.object, &args.out)))
        .collect::<Result<_, _>>()?;
    let out = json!({
        "hand": relative_path(&args.hand, &args.out),
        "object": relative_path(&args.object, &args.out),
        "imported_from": { "format": args.from.name(), "file": relative_path(&args.file, &args.out) },
        "grasps": files,
    });
    write_atomic(
        &args.out,
        (serde_json::to_string_pretty(&out)? + "\n").as_bytes(),
    )?;
    if let Some(first) = first {
        eprintln!(
            "warning: {}: {outside} of {} grasps have joint values outside the hand's ranges (first: {first}); they are kept as the dataset gives them",
            args.file.display(),
            grasps.len()
        );
    }
    println!(
        "{}: {} grasps imported from {} ({})",
        args.out.display(),
        grasps.len(),
        args.file.display(),
        args.from.name()
    );
    Ok(())
}
