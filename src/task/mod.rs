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

use nalgebra::Vector6;
use serde::Deserialize;
use std::path::Path;
use thiserror::Error;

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

/// Why a task could not be read.
#[derive(Debug, Error)]
pub enum TaskError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {cause}")]
    Io {
        /// The file.
        path: String,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// Malformed TOML, an unknown field or a wrong type (the message has line and column).
    #[error("{path}: {message}")]
    Syntax {
        /// The file.
        path: String,
        /// toml's message, with the line, column and key.
        message: String,
    },
    /// A value out of its domain.
    #[error("{path}: {field}: {reason}")]
    Invalid {
        /// The file (or preset name).
        path: String,
        /// The field.
        field: String,
        /// What to fix.
        reason: String,
    },
    /// Neither a file nor a preset.
    #[error("`{0}` is neither a task file nor a preset (support, push_down, axes, sphere)")]
    Unknown(String),
}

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

    /// A task from a TOML file.
    pub fn read(path: &Path) -> Result<Task, TaskError> {
        let name = path.display().to_string();
        let io = |cause| TaskError::Io {
            path: name.clone(),
            cause,
        };
        let size = std::fs::metadata(path).map_err(io)?.len();
        if size > MAX_TASK_FILE_BYTES {
            return Err(TaskError::Invalid {
                path: name,
                field: "file".into(),
                reason: format!("{size} bytes is more than the limit of {MAX_TASK_FILE_BYTES}"),
            });
        }
        let text = std::fs::read_to_string(path).map_err(io)?;
        Self::parse(&text, &name)
    }

    /// A task from TOML text; `name` names the source in errors.
    pub fn parse(text: &str, name: &str) -> Result<Task, TaskError> {
        let syntax = |e: &dyn std::fmt::Display| TaskError::Syntax {
            path: name.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        let invalid = |field: &str, reason: String| TaskError::Invalid {
            path: name.to_string(),
            field: field.to_string(),
            reason,
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| syntax(&e))?;
        let frame = match table.remove("frame") {
            None => Frame::default(),
            Some(v) => v
                .try_into()
                .map_err(|_| invalid("frame", "must be \"object\" or \"world\"".into()))?,
        };
        let task = if table.contains_key("preset") {
            let preset: Preset = toml::Value::Table(table)
                .try_into()
                .map_err(|e| syntax(&e))?;
            Task {
                frame,
                ..preset.task(name)?
            }
        } else {
            if !table.contains_key("wrenches") {
                return Err(invalid(
                    "wrenches",
                    "give `wrenches = [[fx, fy, fz], ...]` or a `preset`".into(),
                ));
            }
            let explicit: ExplicitTask = toml::Value::Table(table)
                .try_into()
                .map_err(|e| syntax(&e))?;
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
        if task.wrenches.is_empty() {
            return Err(invalid(
                "wrenches",
                "at least one wrench is required".into(),
            ));
        }
        for (i, w) in task.wrenches.iter().enumerate() {
            if w.iter().any(|x| !x.is_finite()) {
                return Err(invalid(
                    &format!("wrenches[{i}]"),
                    "all numbers must be finite".into(),
                ));
            }
            if w.norm() == 0.0 {
                return Err(invalid(
                    &format!("wrenches[{i}]"),
                    "a task wrench must not be zero (it has no direction)".into(),
                ));
            }
        }
        Ok(task)
    }
}
