//! Errors of the object module.

use std::path::PathBuf;
use thiserror::Error;

/// Why a mesh could not be loaded or used. Each names the file and, where there is one, the line
/// or element.
#[derive(Debug, Error)]
pub enum ObjectError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read the file: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// The file's extension names no supported format.
    #[error("{path}: unknown mesh format (use .obj, .stl, .ply or .msh)")]
    UnknownFormat {
        /// The file.
        path: PathBuf,
    },
    /// The file is larger than the limit.
    #[error("{path}: the file is {size} bytes, more than the limit of {limit} bytes")]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size.
        size: u64,
        /// The limit.
        limit: u64,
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
    #[error("{path}: the mesh has no (non-degenerate) triangles")]
    Empty {
        /// The file.
        path: PathBuf,
    },
    /// A scale that is not a finite positive number.
    #[error("scale must be a finite number > 0, got {0}")]
    BadScale(f64),
    /// A query that needs a watertight mesh was asked of an open one.
    #[error("{0} needs a watertight mesh, and this one has open or non-manifold edges")]
    NotWatertight(&'static str),
}
