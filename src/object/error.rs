//! Errors of the object module.

use std::path::PathBuf;
use thiserror::Error;

/// Why a mesh could not be loaded or used. Each names the file and, where there is one, the line
/// or element.
#[derive(Debug, Error)]
pub enum ObjectError {
    /// A file could not be written.
    #[error("{path}: cannot write the file: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// The file could not be read, or is larger than the limit.
    #[error(transparent)]
    Read(#[from] crate::format::ReadError),
    /// The file's extension names no supported format.
    #[error("{path}: unknown mesh format (use .obj, .stl, .ply or .msh)")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The content is malformed; `at` names the line or element.
    #[error("{path}: {at}: {message}")]
    Malformed {
        /// The file.
        path: PathBuf,
        /// Where: `line 12`, `triangle 40`, `header`.
        at: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// The mesh has no triangles (after dropping degenerate ones).
    #[error("{path}: the mesh has no triangles left once degenerate ones (zero area, repeated vertices) are dropped")]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// A scale that is not a finite positive number.
    #[error(
        "a scale must be a finite number > 0 (per axis: non-zero, negative to mirror), got {0}"
    )]
    BadScale(f64),
    /// A mesh that cannot serve a computation (no triangles, no enclosed volume).
    #[error("{0}")]
    Unusable(&'static str),
    /// A query that needs a watertight mesh was asked of an open one.
    #[error("{0} needs a watertight mesh, and this one has open or non-manifold edges")]
    NotWatertight(&'static str),
}
