//! Sets of grasps read from one file, and their scores under several metrics, in parallel.
//!
//! A set file is one of:
//! - a synthesis output (an object with `grasps`: grasp objects, paths relative to the file);
//! - a JSON array whose elements are grasp objects or paths of grasp files (relative to it);
//! - a single grasp file;
//! - JSON lines (`.jsonl`): one grasp object per line, blank lines skipped.
//!
//! An element that is not a valid grasp is an entry with its error, so that a batch reports it
//! on its own line; a file that cannot be read or parsed as a whole is an error.
//!
//! [`score_set`] scores every entry with each requested metric: the worlds (hand and object)
//! the entries name are loaded once each, then the entries are scored on rayon's threads, the
//! results in input order.

use super::classic::{metric_values, ClassicSettings, MetricName, MetricValue, ObjectRadii};
use super::contacts::{detect_contacts, explicit_contacts};
use super::file::{resolve, GraspFile};
use super::scene::Scene;
use super::world::World;
use super::GraspError;
use crate::format::{read_text, FormatError};
use crate::task::Task;
use rayon::prelude::*;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Largest accepted set file.
pub const MAX_SET_FILE_BYTES: u64 = 1 << 30;

/// One grasp of a set.
#[derive(Debug, Clone)]
pub struct GraspEntry {
    /// Where it comes from: `FILE:LINE` for JSON lines, `FILE[i]` for an array or synthesis
    /// output, the path for a grasp file.
    pub label: String,
    /// The file its relative paths are relative to.
    pub base: PathBuf,
    /// The grasp, or why the element is not one.
    pub grasp: Result<GraspFile, String>,
}

fn entry_of(label: String, base: &Path, value: &Value) -> GraspEntry {
    match value {
        Value::String(p) => {
            let path = resolve(base, p);
            GraspEntry {
                label,
                grasp: GraspFile::read(&path).map_err(|e| e.to_string()),
                base: path,
            }
        }
        v => GraspEntry {
            label,
            base: base.to_path_buf(),
            grasp: GraspFile::parse(&v.to_string()).map_err(|e| e.to_string()),
        },
    }
}

/// Reads a set file (see the module's documentation).
pub fn read_grasp_set(path: &Path) -> Result<Vec<GraspEntry>, GraspError> {
    let text = read_text(path, MAX_SET_FILE_BYTES, "grasp set").map_err(FormatError::from)?;
    let name = path.display().to_string();
    let is_lines = path.extension().is_some_and(|e| e == "jsonl");
    if is_lines {
        return Ok(text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| {
                let label = format!("{name}:{}", i + 1);
                match serde_json::from_str::<Value>(l) {
                    Ok(v) => entry_of(label, path, &v),
                    Err(e) => GraspEntry {
                        label,
                        base: path.to_path_buf(),
                        grasp: Err(format!("not JSON: {e}")),
                    },
                }
            })
            .collect());
    }
    let value: Value = serde_json::from_str(&text).map_err(|e| {
        GraspError::invalid(
            "(top level)",
            format!("not JSON ({e}): a set is a synthesis output, an array of grasps or grasp-file paths, a grasp file, or JSON lines (.jsonl)"),
        )
        .in_file(path)
    })?;
    let elements = match &value {
        Value::Array(items) => items.as_slice(),
        Value::Object(o) => match o.get("grasps") {
            Some(Value::Array(items)) => items.as_slice(),
            Some(_) => {
                return Err(
                    GraspError::invalid("grasps", "must be an array of grasp objects")
                        .in_file(path),
                )
            }
            None => return Ok(vec![entry_of(name, path, &value)]),
        },
        _ => {
            return Err(GraspError::invalid(
                "(top level)",
                "a set is an object (synthesis output, grasp file) or an array",
            )
            .in_file(path))
        }
    };
    Ok(elements
        .iter()
        .enumerate()
        .map(|(i, v)| entry_of(format!("{name}[{i}]"), path, v))
        .collect())
}

/// What [`score_set`] computes.
#[derive(Debug, Clone)]
pub struct SetOptions {
    /// The metrics.
    pub metrics: Vec<MetricName>,
    /// The classic metrics' settings.
    pub classic: ClassicSettings,
    /// The task for every grasp; `None`: each grasp's own `task` (relative to its file).
    pub task: Option<Task>,
    /// Contact detection tolerance (m), for grasps without explicit contacts.
    pub tolerance: f64,
    /// The hand file for every grasp, instead of the grasps' own.
    pub hand: Option<PathBuf>,
    /// The object file for every grasp, instead of the grasps' own.
    pub object: Option<PathBuf>,
}

/// One entry's scores.
#[derive(Debug, Clone)]
pub struct SetScore {
    /// The metrics' values, in the options' order.
    pub values: Vec<MetricValue>,
    /// Number of contacts.
    pub contacts: usize,
    /// The deepest penetration (m).
    pub penetration: f64,
}

/// The key of a world: hand file, object file, scale and object pose.
type WorldKey = (PathBuf, PathBuf, u64, [u64; 7]);

/// A loaded world with its object's radii, or why it could not be loaded.
type LoadedWorld = Result<(Arc<World>, ObjectRadii), String>;

fn world_key(
    entry: &GraspEntry,
    grasp: &GraspFile,
    options: &SetOptions,
) -> Result<WorldKey, String> {
    let path = |field: &str, value: &str| {
        let p = resolve(&entry.base, value);
        if p.is_file() {
            Ok(p)
        } else {
            Err(format!(
                "{field}: `{value}` ({}) is not a file: paths are relative to the grasp's file",
                p.display()
            ))
        }
    };
    let hand = match &options.hand {
        Some(h) => h.clone(),
        None => path("hand", &grasp.hand)?,
    };
    let object = match &options.object {
        Some(o) => o.clone(),
        None => path("object", &grasp.object)?,
    };
    let pose = grasp.object_pose;
    let bits: Vec<u64> = pose
        .position
        .iter()
        .chain(&pose.quaternion)
        .map(|x| x.to_bits())
        .collect();
    Ok((
        hand,
        object,
        grasp.object_scale.to_bits(),
        bits.try_into().expect("seven numbers"),
    ))
}

/// Scores every entry (see the module's documentation); `done` is called after each entry
/// (for a progress bar). Entries whose world cannot be loaded, or whose grasp cannot be posed
/// or scored, get their error.
pub fn score_set(
    entries: &[GraspEntry],
    options: &SetOptions,
    done: &(dyn Fn() + Sync),
) -> Vec<Result<SetScore, String>> {
    // The worlds, each loaded once, before the parallel part.
    let mut worlds: Vec<(WorldKey, LoadedWorld)> = Vec::new();
    let keys: Vec<Option<Result<WorldKey, String>>> = entries
        .iter()
        .map(|e| e.grasp.as_ref().ok().map(|g| world_key(e, g, options)))
        .collect();
    for key in keys.iter().flatten().flatten() {
        if worlds.iter().any(|(k, _)| k == key) {
            continue;
        }
        let entry = entries
            .iter()
            .zip(&keys)
            .find(|(_, k)| matches!(k, Some(Ok(x)) if x == key))
            .map(|(e, _)| e)
            .expect("the key came from an entry");
        let grasp = entry.grasp.as_ref().expect("keyed entries parsed");
        let loaded = grasp
            .object_pose
            .isometry("object_pose")
            .and_then(|pose| World::from_files(&key.0, &key.1, grasp.object_scale, pose))
            .map(|w| {
                let radii = ObjectRadii::of(&w);
                (Arc::new(w), radii)
            })
            .map_err(|e| e.to_string());
        worlds.push((key.clone(), loaded));
    }
    entries
        .par_iter()
        .zip(keys.par_iter())
        .map(|(entry, key)| {
            let result = (|| {
                let grasp = entry.grasp.as_ref().map_err(Clone::clone)?;
                let key = key
                    .as_ref()
                    .expect("parsed")
                    .as_ref()
                    .map_err(Clone::clone)?;
                let (world, radii) = worlds
                    .iter()
                    .find(|(k, _)| k == key)
                    .expect("every key was loaded")
                    .1
                    .as_ref()
                    .map_err(Clone::clone)?;
                score_one(entry, grasp, world, radii, options).map_err(|e| e.to_string())
            })();
            done();
            result
        })
        .collect()
}

fn score_one(
    entry: &GraspEntry,
    grasp: &GraspFile,
    world: &Arc<World>,
    radii: &ObjectRadii,
    options: &SetOptions,
) -> Result<SetScore, GraspError> {
    let mut scene = Scene::new(Arc::clone(world));
    scene.base_pose = grasp.base_pose.isometry("base_pose")?;
    scene.set_joints(&grasp.joints)?;
    let contacts = match &grasp.contacts {
        Some(specs) => explicit_contacts(&scene, specs)?,
        None => detect_contacts(&scene, options.tolerance),
    };
    let own_task;
    let task = match (&options.task, &grasp.task) {
        (Some(t), _) => t,
        (None, Some(t)) => {
            let resolved = resolve(&entry.base, t);
            let spec = if resolved.is_file() {
                resolved.display().to_string()
            } else {
                t.clone()
            };
            own_task = Task::load(&spec).map_err(|e| GraspError::invalid("task", e.to_string()))?;
            &own_task
        }
        (None, None) => {
            return Err(GraspError::invalid(
                "task",
                "no task: pass --task FILE.toml or a preset, or set `task` in the grasp",
            ))
        }
    };
    let settings = grasp.metric.clone().unwrap_or_default();
    let score = super::assemble::score(&scene, contacts, &settings, task)?;
    let values = metric_values(
        &scene,
        &score,
        &settings,
        radii,
        &options.classic,
        &options.metrics,
    );
    Ok(SetScore {
        values,
        contacts: score.contacts.len(),
        penetration: score.penetration,
    })
}
