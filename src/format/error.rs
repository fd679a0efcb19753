//! Errors of reading files: each names the file, the field and what to fix.

use crate::metric::MetricError;
use std::path::PathBuf;
use thiserror::Error;

/// A file could not be read or is not valid.
#[derive(Debug, Error)]
pub enum FormatError {
    /// The file could not be read, is too large or is not text.
    #[error(transparent)]
    Read(#[from] super::read::ReadError),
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
