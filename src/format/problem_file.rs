//! The raw metric problem file (JSON, SI units, world frame) read by `tendongrasp solve`.
//!
//! ```json
//! {
//!   "wrench_origin": [0, 0, 0],
//!   "friction_model": "pyramid",
//!   "pyramid_sides": 8,
//!   "contacts": [
//!     { "position": [0.03, 0, 0], "normal": [-1, 0, 0], "friction": 0.8,
//!       "tangent": [0, 0, 1], "torsional_friction": 0.0, "max_normal_force": 13.94 }
//!   ],
//!   "jacobian": [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]],
//!   "actuation": { "matrix": [[1.0], [0.5]], "lower": [0], "upper": [1] },
//!   "task": [[0, 10, 0], [1, 0, 0, 0, 0, 0]]
//! }
//! ```
//!
//! Unknown fields are errors; sizes are checked before anything is allocated from them.

use super::error::FormatError;
use crate::metric::{Actuation, Contact, FrictionModel, MetricError, Problem, Transmission};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};
use serde::Deserialize;
use std::path::Path;

/// Largest accepted problem file: far beyond any hand (8 contacts × 30 joints is ~10 kB).
pub const MAX_PROBLEM_FILE_BYTES: u64 = 16 * 1024 * 1024;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProblem {
    #[serde(default)]
    wrench_origin: Option<[f64; 3]>,
    #[serde(default)]
    friction_model: Option<RawFrictionModel>,
    #[serde(default)]
    pyramid_sides: Option<u64>,
    contacts: Vec<RawContact>,
    #[serde(default)]
    jacobian: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    actuation: Option<RawActuation>,
    task: Vec<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
enum RawFrictionModel {
    Pyramid,
    Cone,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawContact {
    position: [f64; 3],
    normal: [f64; 3],
    friction: f64,
    #[serde(default)]
    tangent: Option<[f64; 3]>,
    #[serde(default)]
    torsional_friction: Option<f64>,
    #[serde(default)]
    max_normal_force: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawActuation {
    matrix: Vec<Vec<f64>>,
    #[serde(default)]
    lower: Option<Vec<f64>>,
    #[serde(default)]
    upper: Option<Vec<f64>>,
}

/// A problem file's content: the grasp's problem and the task wrenches.
#[derive(Debug, Clone)]
pub struct ProblemSpec {
    /// The validated problem.
    pub problem: Problem,
    /// The task wrenches, 6 numbers each (a 3-number entry is a pure force).
    pub task: Vec<Vector6<f64>>,
}

/// Reads and validates a problem file.
pub fn read_problem(path: &Path) -> Result<ProblemSpec, FormatError> {
    let text = read_limited(path, MAX_PROBLEM_FILE_BYTES)?;
    parse_problem(&text).map_err(|e| e.at(path))
}

/// Reads a JSON file of this crate's formats (problem, grasp, targets) of at most `limit` bytes.
pub(crate) fn read_limited(path: &Path, limit: u64) -> Result<String, FormatError> {
    Ok(super::read_text(path, limit, "a JSON file")?)
}

/// A parse failure before the file's name is known.
#[derive(Debug)]
pub enum ParseFailure {
    /// JSON syntax or structure.
    Syntax {
        /// Field path.
        field: String,
        /// Message.
        message: String,
        /// Line.
        line: usize,
        /// Column.
        column: usize,
    },
    /// A value out of its domain.
    Invalid(MetricError),
}

impl ParseFailure {
    fn at(self, path: &Path) -> FormatError {
        match self {
            ParseFailure::Syntax {
                field,
                message,
                line,
                column,
            } => FormatError::Syntax {
                path: path.to_path_buf(),
                field,
                message,
                line,
                column,
            },
            ParseFailure::Invalid(cause) => FormatError::Invalid {
                path: path.to_path_buf(),
                cause,
            },
        }
    }
}

impl std::fmt::Display for ParseFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParseFailure::Syntax {
                field,
                message,
                line,
                column,
            } => write!(f, "{field}: {message} (line {line}, column {column})"),
            ParseFailure::Invalid(e) => write!(f, "{e}"),
        }
    }
}

/// Deserialises JSON text, reporting the path of the field where it failed; a number beyond
/// ±[`crate::numbers::MAX_FORCE`] is an error at its line and column.
pub(crate) fn deserialize_json<T: serde::de::DeserializeOwned>(
    text: &str,
) -> Result<T, ParseFailure> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let field = e.path().to_string();
        let inner = e.into_inner();
        let message = inner.to_string();
        // serde_json appends " at line L column C"; keep the message itself.
        let mut message = super::redact(match message.rfind(" at line ") {
            Some(i) => &message[..i],
            None => &message,
        });
        if message == "expected value" {
            message += " (JSON has no NaN or Infinity: write a finite number)";
        }
        ParseFailure::Syntax {
            field,
            message,
            line: inner.line(),
            column: inner.column(),
        }
    })?;
    de.end().map_err(|e| ParseFailure::Syntax {
        field: ".".into(),
        message: "trailing characters after the JSON value".into(),
        line: e.line(),
        column: e.column(),
    })?;
    super::magnitudes::check_magnitudes(text)?;
    Ok(value)
}

/// Parses and validates problem-file text.
pub fn parse_problem(text: &str) -> Result<ProblemSpec, ParseFailure> {
    let raw: RawProblem = deserialize_json(text)?;
    convert(raw).map_err(ParseFailure::Invalid)
}

/// A dense matrix from rows, all of the same length.
fn matrix(field: &str, rows: &[Vec<f64>]) -> Result<DMatrix<f64>, MetricError> {
    let width = rows.first().map_or(0, Vec::len);
    if let Some(i) = rows.iter().position(|r| r.len() != width) {
        return Err(MetricError::invalid(
            format!("{field}[{i}]"),
            format!(
                "has {} numbers but row 0 has {width}: every row must have the same length",
                rows[i].len()
            ),
        ));
    }
    Ok(DMatrix::from_fn(rows.len(), width, |r, c| rows[r][c]))
}

fn convert(raw: RawProblem) -> Result<ProblemSpec, MetricError> {
    let friction_model = match raw.friction_model {
        Some(RawFrictionModel::Cone) => FrictionModel::Cone,
        None | Some(RawFrictionModel::Pyramid) => {
            // Problem::new checks the range; a value beyond usize saturates and fails there.
            let sides = raw.pyramid_sides.unwrap_or(8);
            FrictionModel::Pyramid {
                sides: usize::try_from(sides).unwrap_or(usize::MAX),
            }
        }
    };
    let contacts = raw
        .contacts
        .iter()
        .map(|c| Contact {
            position: Vector3::from(c.position),
            normal: Vector3::from(c.normal),
            friction: c.friction,
            tangent: c.tangent.map(Vector3::from),
            torsional_friction: c.torsional_friction.unwrap_or(0.0),
            max_normal_force: c.max_normal_force,
        })
        .collect();
    let transmission = match (raw.jacobian, raw.actuation) {
        (None, None) => None,
        (Some(_), None) => {
            return Err(MetricError::invalid(
                "actuation",
                "is required with a jacobian: give the joints × actuators matrix M",
            ))
        }
        (None, Some(_)) => {
            return Err(MetricError::invalid(
                "jacobian",
                "is required with actuation: give the contact Jacobian J",
            ))
        }
        (Some(j), Some(a)) => {
            let jacobian = matrix("jacobian", &j)?;
            let m = matrix("actuation.matrix", &a.matrix)?;
            let n = m.ncols();
            let bound = |v: Option<Vec<f64>>, default: f64| {
                v.map_or_else(|| DVector::from_element(n, default), DVector::from_vec)
            };
            Some(Transmission {
                jacobian,
                actuation: Actuation {
                    matrix: m,
                    lower: bound(a.lower, 0.0),
                    upper: bound(a.upper, 1.0),
                },
            })
        }
    };
    let origin = Vector3::from(raw.wrench_origin.unwrap_or([0.0; 3]));
    let problem = Problem::new(contacts, origin, friction_model, transmission)?;
    if raw.task.is_empty() || raw.task.len() > crate::metric::MAX_TASK_WRENCHES {
        return Err(MetricError::invalid(
            "task",
            format!(
                "give between 1 and {} task wrenches, got {}",
                crate::metric::MAX_TASK_WRENCHES,
                raw.task.len()
            ),
        ));
    }
    let task = raw
        .task
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let w = match t.len() {
                3 => Vector6::new(t[0], t[1], t[2], 0.0, 0.0, 0.0),
                6 => Vector6::from_column_slice(t),
                n => {
                    return Err(MetricError::invalid(
                        format!("task[{i}]"),
                        format!("has {n} numbers: give 3 (a force) or 6 (force and torque)"),
                    ))
                }
            };
            crate::metric::check_task_wrench(i, &w)?;
            Ok(w)
        })
        .collect::<Result<_, _>>()?;
    Ok(ProblemSpec { problem, task })
}
