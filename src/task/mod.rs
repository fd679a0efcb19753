//! Tasks: the wrenches a grasp must be able to apply (the vertices of the task polytope), from
//! TOML files or presets.
//!
//! A TOML file holds either explicit wrenches,
//!
//! ```toml
//! wrenches = [[0, 10, 0], [1, 0, 0, 0, 0, 0.05]]   # 3 numbers (a force) or 6 (force, torque)
//! frame = "object"                                   # or "world"; default "object"
//! ```
//!
//! or a preset with its parameters (`preset = "support"`, `"push"`, `"axes"`, `"sphere"`, see
//! [`Preset`]). `--task` also takes a preset's name alone, with its default parameters
//! (`support`, `push_down`, `axes`, `sphere`).

mod presets;

pub use presets::Preset;

use crate::format::{redact, LineIndex};
use nalgebra::Vector6;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;
use thiserror::Error;
use toml::Spanned;

/// Largest accepted task file.
pub const MAX_TASK_FILE_BYTES: u64 = 1024 * 1024;

/// The frame task wrenches are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// The object's frame (rotated into the scene with the object's pose); torques about its
    /// centre of mass.
    #[default]
    Object,
    /// The scene's frame.
    World,
}

/// A task: wrenches `t_i = [f; τ]` (N, N·m), each finite and non-zero.
#[derive(Debug, Clone, PartialEq)]
pub struct Task {
    /// The task wrenches.
    pub wrenches: Vec<Vector6<f64>>,
    /// Their frame.
    pub frame: Frame,
}

/// Why a task could not be read. Messages name the file, the line and the key, and never
/// quote the file's content: a path given as a task may name any readable file.
#[derive(Debug, Error)]
pub enum TaskError {
    /// The file could not be read, is larger than [`MAX_TASK_FILE_BYTES`] or is not text.
    #[error(transparent)]
    Read(#[from] crate::format::ReadError),
    /// Malformed TOML, an unknown key or a wrong type.
    #[error("{path}: line {line}, column {column}: {message}")]
    Syntax {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong, without the file's content.
        message: String,
    },
    /// A value out of its domain.
    #[error("{path}: {at}{field}: {reason}")]
    Invalid {
        /// The file (or preset name).
        path: String,
        /// `line N: ` when the field's line is known, else empty.
        at: String,
        /// The field.
        field: String,
        /// What to fix.
        reason: String,
    },
    /// Neither a file nor a preset.
    #[error("`{0}` is neither a task file nor a preset (support, push_down, axes, sphere)")]
    Unknown(String),
}

/// Every key a task file may have: `frame`, `wrenches`, `preset` and the presets' parameters.
const KEYS: [&str; 13] = [
    "frame",
    "wrenches",
    "preset",
    "mass",
    "force",
    "gravity",
    "disturbance",
    "direction",
    "torque",
    "count",
    "magnitude",
    "dimension",
    "length",
];

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ExplicitTask {
    wrenches: Vec<Vec<f64>>,
}

impl Task {
    /// A task from a TOML file, or from a preset's name with its default parameters.
    pub fn load(spec: &str) -> Result<Task, TaskError> {
        let path = Path::new(spec);
        if path.is_file() {
            return Self::read(path);
        }
        match Preset::named(spec) {
            Some(preset) => preset.task(spec),
            None if path.extension().is_some() => Self::read(path),
            None => Err(TaskError::Unknown(spec.to_string())),
        }
    }

    /// A task from a TOML file of at most [`MAX_TASK_FILE_BYTES`].
    pub fn read(path: &Path) -> Result<Task, TaskError> {
        let text = crate::format::read_text(path, MAX_TASK_FILE_BYTES, "a task file")?;
        Self::parse(&text, &path.display().to_string())
    }

    /// A task from TOML text; `name` names the source in errors.
    pub fn parse(text: &str, name: &str) -> Result<Task, TaskError> {
        let lines = LineIndex::new(text);
        let syntax = |offset: usize, message: &str| {
            let (line, column) = lines.line_column(offset);
            TaskError::Syntax {
                path: name.to_string(),
                line,
                column,
                message: redact(message),
            }
        };
        let document: BTreeMap<Spanned<String>, Spanned<toml::Value>> = toml::from_str(text)
            .map_err(|e| syntax(e.span().map_or(0, |s| s.start), e.message()))?;
        // Where each key is written, for messages about it.
        let offsets: BTreeMap<String, usize> = document
            .keys()
            .map(|k| (k.get_ref().clone(), k.span().start))
            .collect();
        // An invalid field, at its key's line.
        let invalid = |field: &str, reason: String| {
            let key = field.split(['[', '.']).next().unwrap_or("");
            TaskError::Invalid {
                path: name.to_string(),
                at: offsets
                    .get(key)
                    .map_or(String::new(), |&o| format!("line {}: ", lines.line(o))),
                field: field.to_string(),
                reason,
            }
        };
        if let Some((key, &at)) = offsets.iter().find(|(k, _)| !KEYS.contains(&k.as_str())) {
            let key = redact(&format!("`{key}`"));
            return Err(syntax(
                at,
                &format!(
                    "unknown key {key}: a task file has `wrenches` (and `frame`), or a `preset` and its parameters"
                ),
            ));
        }
        let mut table: toml::Table = document
            .into_iter()
            .map(|(k, v)| (k.into_inner(), v.into_inner()))
            .collect();
        // A failure to read a key's value, at the key's line.
        let wrong = |e: serde_path_to_error::Error<toml::de::Error>, preset: bool| {
            let mut path = e.path().to_string();
            if preset {
                // The preset's name holds its parameters: `axes.force` is the key `force`.
                path = path
                    .split_once('.')
                    .map_or(String::new(), |p| p.1.to_string());
            }
            let key = path.split(['[', '.']).next().unwrap_or("");
            let at = offsets.get(key).copied().unwrap_or(0);
            let field = if path.is_empty() || path == "." {
                String::new()
            } else {
                format!("{path}: ")
            };
            syntax(at, &format!("{field}{}", e.into_inner().message()))
        };
        let frame = match table.remove("frame") {
            None => Frame::default(),
            Some(v) => v.try_into().map_err(|_| {
                let at = offsets.get("frame").copied().unwrap_or(0);
                syntax(at, "frame: must be \"object\" or \"world\"")
            })?,
        };
        let task = if let Some(preset) = table.remove("preset") {
            let at = offsets.get("preset").copied().unwrap_or(0);
            let toml::Value::String(preset) = preset else {
                return Err(syntax(at, "preset: must be a preset's name (a string)"));
            };
            let wrapped = toml::Table::from_iter([(preset, toml::Value::Table(table))]);
            let preset: Preset = serde_path_to_error::deserialize(toml::Value::Table(wrapped))
                .map_err(|e| wrong(e, true))?;
            let task = preset.task(name).map_err(|e| match e {
                TaskError::Invalid { field, reason, .. } => invalid(&field, reason),
                other => other,
            })?;
            Task { frame, ..task }
        } else {
            if !table.contains_key("wrenches") {
                return Err(invalid(
                    "wrenches",
                    "give `wrenches = [[fx, fy, fz], ...]` or a `preset`".into(),
                ));
            }
            let explicit: ExplicitTask =
                serde_path_to_error::deserialize(toml::Value::Table(table))
                    .map_err(|e| wrong(e, false))?;
            let wrenches = explicit
                .wrenches
                .iter()
                .enumerate()
                .map(|(i, w)| match w.len() {
                    3 => Ok(Vector6::new(w[0], w[1], w[2], 0.0, 0.0, 0.0)),
                    6 => Ok(Vector6::from_column_slice(w)),
                    n => Err(invalid(
                        &format!("wrenches[{i}]"),
                        format!("has {n} numbers: give 3 (a force) or 6 (force and torque)"),
                    )),
                })
                .collect::<Result<_, _>>()?;
            Task { wrenches, frame }
        };
        let most = crate::metric::MAX_TASK_WRENCHES;
        if task.wrenches.is_empty() || task.wrenches.len() > most {
            return Err(invalid(
                "wrenches",
                format!(
                    "give between 1 and {most} wrenches, got {}",
                    task.wrenches.len()
                ),
            ));
        }
        for (i, w) in task.wrenches.iter().enumerate() {
            crate::metric::check_wrench(w)
                .map_err(|reason| invalid(&format!("wrenches[{i}]"), reason))?;
        }
        Ok(task)
    }
}
