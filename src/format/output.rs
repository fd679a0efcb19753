//! Writing the files a command produces: atomically, never over an input, never over an
//! existing file without leave.
//!
//! A file is written to a temporary file in the same folder (`.NAME.PID.tmp`), flushed to disk
//! (`fsync`) and renamed over the target, so that a reader never sees a partial file and a
//! failed write (a full disk, a file-size limit) leaves the old file as it was.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Why an output cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The file exists and overwriting was not asked for.
    #[error("{0} exists: pass --force to overwrite it")]
    Exists(PathBuf),
    /// The output is one of the command's inputs.
    #[error("{output} is also an input of this command ({role}): write the output elsewhere")]
    IsInput {
        /// The output path.
        output: PathBuf,
        /// Which input it is.
        role: String,
    },
    /// The output path names something other than a regular file (a device, a pipe).
    #[error("{0} is not a regular file: write the output to a file")]
    NotAFile(PathBuf),
    /// The system refused.
    #[error("{path}: cannot write the file: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        cause: std::io::Error,
    },
}

/// Checks that `output` may be written: it is none of `inputs` (`(role, path)` pairs, compared
/// as canonical paths, so links and `./` spellings count) and, unless `force`, does not exist.
pub fn check_output(
    output: &Path,
    inputs: &[(&str, &Path)],
    force: bool,
) -> Result<(), OutputError> {
    if std::fs::metadata(output).is_ok_and(|m| !m.is_file()) {
        return Err(OutputError::NotAFile(output.to_path_buf()));
    }
    if let Some(out) = resolved(output) {
        for (role, input) in inputs {
            if resolved(input).is_some_and(|i| i == out) {
                return Err(OutputError::IsInput {
                    output: output.to_path_buf(),
                    role: role.to_string(),
                });
            }
        }
    }
    if output.exists() && !force {
        return Err(OutputError::Exists(output.to_path_buf()));
    }
    Ok(())
}

/// Where `path` is or would be: its canonical path, or for a file not written yet its
/// folder's canonical path and its name (so two outputs of one command that are not written
/// yet are told apart from each other as surely as from the inputs).
fn resolved(path: &Path) -> Option<std::path::PathBuf> {
    path.canonicalize().ok().or_else(|| {
        let name = path.file_name()?;
        let folder = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        Some(folder.canonicalize().ok()?.join(name))
    })
}

/// Writes `bytes` to `path` atomically (see the module's documentation). Refused when `path`
/// is a file this process has read ([`super::read::was_read`]: whichever input named it) or
/// names something other than a regular file (renaming over a device node would replace it).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    if super::read::was_read(path) {
        return Err(OutputError::IsInput {
            output: path.to_path_buf(),
            role: "a file it read".into(),
        });
    }
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file()) {
        return Err(OutputError::NotAFile(path.to_path_buf()));
    }
    let io = |cause| OutputError::Io {
        path: path.to_path_buf(),
        cause,
    };
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| io(std::io::Error::other("the path names no file")))?;
    let temporary = folder.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let written = (|| {
        let mut file = std::fs::File::create(&temporary)?;
        file.write_all(bytes)?;
        file.sync_all()?;
        std::fs::rename(&temporary, path)
    })();
    if let Err(cause) = written {
        let _ = std::fs::remove_file(&temporary);
        return Err(io(cause));
    }
    Ok(())
}
