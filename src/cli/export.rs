//! `tendongrasp export --grasp G.json --mjcf scene.xml | --dexgraspbench OUT.npy | --gltf G.glb`:
//! a posed grasp written for other tools.
//!
//! The grasp is loaded once; each output flag names a file written by its own writer, all of
//! them checked before any is written (none over an input or over each other, none over an
//! existing file without `--force`).

use super::packages::PackageArgs;
use super::{flags, scale_warning, ScaleSetting};
use anyhow::Context;
use clap::{ArgGroup, Args};
use std::path::{Path, PathBuf};
use tendongrasp::export::{
    dexgraspbench_npy, mjcf_scene, ObjectMass, SceneOptions, ServoGains, DEFAULT_BENCH_SQUEEZE,
    DEFAULT_DENSITY, DEFAULT_PREGRASP, DEFAULT_SERVO_KP, DEFAULT_SERVO_KV, DEFAULT_SQUEEZE,
};
use tendongrasp::format::{check_output, write_atomic};
use tendongrasp::grasp::{
    detect_contacts, explicit_contacts, relative_path, GraspFile, Scene, DEFAULT_CONTACT_TOLERANCE,
};
use tendongrasp::hand::{hand_format, HandFormat};
use tendongrasp::numbers::Quantity;

#[derive(Debug, Args)]
#[command(group(ArgGroup::new("outputs").required(true).multiple(true)))]
pub struct ExportArgs {
    /// The grasp file (JSON).
    #[arg(long)]
    grasp: PathBuf,
    /// Use this hand file instead of the grasp's.
    #[arg(long)]
    hand: Option<PathBuf>,
    /// Use this object file instead of the grasp's.
    #[arg(long)]
    object: Option<PathBuf>,
    /// Write a MuJoCo scene (MJCF): the hand file included, the object as a free body, no
    /// floor, no gravity, servos that hold the grasp and the keyframe `grasp`.
    #[arg(long, group = "outputs", value_name = "SCENE.xml")]
    mjcf: Option<PathBuf>,
    /// Stiffness of the servos added to joints that no position servo of the hand holds
    /// (N·m/rad on hinges, N/m on slides).
    #[arg(long, default_value_t = DEFAULT_SERVO_KP)]
    servo_kp: f64,
    /// Damping of the added servos (N·m·s/rad on hinges, N·s/m on slides).
    #[arg(long, default_value_t = DEFAULT_SERVO_KV)]
    servo_kv: f64,
    /// Write DexGraspBench's input (.npy): obj_path, obj_scale, obj_pose, pregrasp_qpos,
    /// grasp_qpos, squeeze_qpos.
    #[arg(long, group = "outputs", value_name = "OUT.npy")]
    dexgraspbench: Option<PathBuf>,
    /// Write the hand's collision geometry, the object and the contacts (small spheres) as
    /// one binary glTF 2.0 file (.glb).
    #[arg(long, group = "outputs", value_name = "GRASP.glb")]
    gltf: Option<PathBuf>,
    /// How far (mm) the squeeze moves each contact into the object: the MuJoCo scene's servo
    /// targets (default 0: the servos hold the grasp's pose, gripping with the contacts' own
    /// overlap) and DexGraspBench's squeeze_qpos (default 5).
    #[arg(long)]
    squeeze: Option<f64>,
    /// How far (mm) DexGraspBench's pregrasp_qpos opens each contact away from the object.
    #[arg(long, default_value_t = DEFAULT_PREGRASP * 1e3)]
    pregrasp: f64,
    /// Contact detection tolerance (m), for a grasp file without explicit contacts.
    #[arg(long, default_value_t = DEFAULT_CONTACT_TOLERANCE)]
    tolerance: f64,
    /// The object's mass (kg); default: from --object-density.
    #[arg(long)]
    object_mass: Option<f64>,
    /// The object's uniform density (kg/m³), for its mass when --object-mass is not given.
    #[arg(long, default_value_t = DEFAULT_DENSITY, conflicts_with = "object_mass")]
    object_density: f64,
    /// Overwrite the outputs if they exist.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    packages: PackageArgs,
}

/// The formats `export` writes, one flag each.
#[derive(Debug, Clone, Copy)]
enum Format {
    /// `--mjcf`: a MuJoCo scene.
    Mjcf,
    /// `--dexgraspbench`: DexGraspBench's input.
    DexGraspBench,
    /// `--gltf`: a binary glTF scene.
    Gltf,
}

impl Format {
    fn flag(self) -> &'static str {
        match self {
            Format::Mjcf => "--mjcf",
            Format::DexGraspBench => "--dexgraspbench",
            Format::Gltf => "--gltf",
        }
    }
}

/// One requested output: its format and file.
struct Output<'a> {
    format: Format,
    path: &'a Path,
}

impl ExportArgs {
    /// The requested outputs, in flag order.
    fn outputs(&self) -> Vec<Output<'_>> {
        [
            (Format::Mjcf, &self.mjcf),
            (Format::DexGraspBench, &self.dexgraspbench),
            (Format::Gltf, &self.gltf),
        ]
        .into_iter()
        .filter_map(|(format, path)| path.as_deref().map(|path| Output { format, path }))
        .collect()
    }
}

/// The longest squeeze or pregrasp opening (mm): far beyond a finger's reach.
const MAX_SQUEEZE_MM: f64 = 1000.0;

pub fn run(args: ExportArgs) -> anyhow::Result<()> {
    let gains = ServoGains {
        kp: flags::positive("--servo-kp", args.servo_kp, Quantity::Force)?,
        kv: flags::non_negative("--servo-kv", args.servo_kv, Quantity::Force)?,
    };
    let mass = match args.object_mass {
        Some(m) => ObjectMass::Mass(flags::positive("--object-mass", m, Quantity::Factor)?),
        None => ObjectMass::Density(flags::positive(
            "--object-density",
            args.object_density,
            Quantity::Factor,
        )?),
    };
    let millimetres = |flag: &str, value: f64| {
        flags::within(
            flag,
            value,
            0.0,
            MAX_SQUEEZE_MM,
            "a distance in millimetres",
        )
        .map(|v| v * 1e-3)
    };
    let squeeze = args
        .squeeze
        .map(|s| millimetres("--squeeze", s))
        .transpose()?;
    let pregrasp = millimetres("--pregrasp", args.pregrasp)?;
    flags::non_negative("--tolerance", args.tolerance, Quantity::Length)?;
    let grasp = GraspFile::read(&args.grasp)?;
    let scene = Scene::load_with(
        &args.grasp,
        &grasp,
        args.hand.as_deref(),
        args.object.as_deref(),
        &args.packages.packages()?,
    )?;
    let contacts = match &grasp.contacts {
        Some(specs) => explicit_contacts(&scene, specs).map_err(|e| e.in_file(&args.grasp))?,
        None => detect_contacts(&scene, args.tolerance),
    };
    let outputs = args.outputs();
    let hand_path = scene.world.hand_path.clone();
    let object_path = scene.world.object_path.clone();
    let inputs = [
        ("--grasp", args.grasp.as_path()),
        ("the grasp's hand", hand_path.as_path()),
        ("the grasp's object", object_path.as_path()),
    ];
    for (k, output) in outputs.iter().enumerate() {
        let earlier: Vec<(&str, &Path)> = outputs[..k]
            .iter()
            .map(|o| (o.format.flag(), o.path))
            .collect();
        let mut taken = inputs.to_vec();
        taken.extend(earlier);
        check_output(output.path, &taken, args.force)?;
    }
    for w in scene.all_warnings() {
        let w = scale_warning(w, grasp.object_scale, ScaleSetting::Field("the grasp file"));
        eprintln!("warning: {}: {w}", args.grasp.display());
    }
    let settings = grasp.metric.clone().unwrap_or_default();
    for output in &outputs {
        match output.format {
            Format::Mjcf => {
                if hand_format(&hand_path)? != HandFormat::Mjcf {
                    anyhow::bail!(
                        "--mjcf: {} is a URDF: the scene includes an MJCF hand file; convert the URDF with MuJoCo (`python -c \"import mujoco; m = mujoco.MjModel.from_xml_path('hand.urdf'); mujoco.mj_saveLastXML('hand.xml', m)\"`), point the grasp at it with --hand hand.xml, and export again",
                        hand_path.display()
                    );
                }
                let options = SceneOptions {
                    hand_file: relative_path(&hand_path, output.path),
                    scene_file: output.path.to_path_buf(),
                    gains,
                    mass,
                    squeeze: squeeze.unwrap_or(DEFAULT_SQUEEZE),
                };
                let written = mjcf_scene(&scene, &contacts, &settings, &options)
                    .with_context(|| args.grasp.display().to_string())?;
                write_atomic(output.path, written.xml.as_bytes())?;
                for w in &written.warnings {
                    eprintln!("warning: {w}");
                }
                let held = match (written.added_servos.len(), written.file_servos.len()) {
                    (0, n) => format!("held by the hand's {n} position servos"),
                    (a, 0) => format!(
                        "{a} joint servos added (kp {}, kv {})",
                        gains.kp, gains.kv
                    ),
                    (a, n) => format!(
                        "held by the hand's {n} position servos and {a} added joint servos (kp {}, kv {})",
                        gains.kp, gains.kv
                    ),
                };
                println!(
                    "{}: MuJoCo scene of {}: {held}, squeezing {} contacts {} mm; object {:.4} kg; keyframe `grasp`",
                    output.path.display(),
                    args.grasp.display(),
                    contacts.len(),
                    options.squeeze * 1e3,
                    written.object_mass
                );
            }
            Format::DexGraspBench => {
                let squeeze = squeeze.unwrap_or(DEFAULT_BENCH_SQUEEZE);
                let bytes = dexgraspbench_npy(&scene, &contacts, pregrasp, squeeze)
                    .with_context(|| args.grasp.display().to_string())?;
                write_atomic(output.path, &bytes)?;
                println!(
                    "{}: DexGraspBench input of {}: pregrasp {} mm open, squeeze {} mm, from {} contacts",
                    output.path.display(),
                    args.grasp.display(),
                    pregrasp * 1e3,
                    squeeze * 1e3,
                    contacts.len()
                );
            }
            Format::Gltf => {
                let posed = tendongrasp::report::PosedGrasp::new(&scene, &contacts);
                let bytes = tendongrasp::report::glb_bytes(&posed)
                    .with_context(|| args.grasp.display().to_string())?;
                write_atomic(output.path, &bytes)?;
                println!(
                    "{}: glTF of {}: the object, {} collision geoms and {} contacts",
                    output.path.display(),
                    args.grasp.display(),
                    posed.parts.len().saturating_sub(1),
                    contacts.len()
                );
            }
        }
    }
    Ok(())
}
