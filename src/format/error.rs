//! Errors of reading files: each names the file, the field and what to fix.

use crate::metric::MetricError;
use std::path::PathBuf;
use thiserror::Error;

/// A file could not be read or is not valid.
#[derive(Debug, Error)]
pub enum FormatError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read the file: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// The file is larger than any valid file of its kind.
    #[error("{path}: the file is {size} bytes, more than the limit of {limit} bytes for this kind of file")]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size in bytes (at least this many).
        size: u64,
        /// The limit.
        limit: u64,
    },
    /// The file is not valid JSON or does not have the expected fields and types.
    #[error("{path}: {field}: {message} (line {line}, column {column})")]
    Syntax {
        /// The file.
        path: PathBuf,
        /// Path of the field where parsing stopped (`.` for the top level).
        field: String,
        /// What is wrong.
        message: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
    },
    /// The values are well formed but out of their domain.
    #[error("{path}: {cause}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Which field and why.
        cause: MetricError,
    },
}
