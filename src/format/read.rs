//! The one way every input file is read: at most a limit of bytes, whatever the file is.
//!
//! A size taken from the file's metadata is no bound: `/dev/zero`, a pipe or a file that grows
//! while it is read report 0 bytes or a wrong size. So the reader asks for at most `limit + 1`
//! bytes and fails once it has more than `limit`: memory stays at most the limit whatever the
//! path names. Text files must be UTF-8; the error names the line of the first byte that is not.
//! A named pipe is refused before it is opened (opening one waits for a writer), and every file
//! read is remembered, so that no output is written over it.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use thiserror::Error;

/// Every file this process has read, as canonical paths: outputs are never written over them
/// (see [`super::output::write_atomic`]), whichever input named them (an include, a mesh asset,
/// a sidecar, a grasp file's hand).
static READ: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Whether this process has read the file at `path` (compared as canonical paths).
pub fn was_read(path: &Path) -> bool {
    path.canonicalize().is_ok_and(|p| {
        READ.lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
            .contains(&p)
    })
}

/// Whether `path` names a named pipe or a socket: opening one waits for a writer.
#[cfg(unix)]
fn is_pipe(path: &Path) -> bool {
    use std::os::unix::fs::FileTypeExt;
    std::fs::metadata(path).is_ok_and(|m| m.file_type().is_fifo() || m.file_type().is_socket())
}

#[cfg(not(unix))]
fn is_pipe(_: &Path) -> bool {
    false
}

/// A file could not be read, is larger than its kind's limit, or is not text.
#[derive(Debug, Error)]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("{path}: cannot read the file: {cause}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// The file holds more bytes than any valid file of its kind.
    #[error("{path}: the file is larger than {limit} bytes, the limit for {kind}")]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// The limit (bytes).
        limit: u64,
        /// What kind of file it was read as ("a task file", "a mesh", ...).
        kind: &'static str,
    },
    /// A text file with bytes that are not UTF-8.
    #[error("{path}: line {line}: not UTF-8 text: is this {kind}?")]
    NotText {
        /// The file.
        path: PathBuf,
        /// 1-based line of the first byte that is not UTF-8.
        line: usize,
        /// What kind of file it was read as.
        kind: &'static str,
    },
}

/// Reads the whole file at `path`, at most `limit` bytes; `kind` names the kind of file in the
/// error ("a task file").
pub fn read_bytes(path: &Path, limit: u64, kind: &'static str) -> Result<Vec<u8>, ReadError> {
    let io = |cause| ReadError::Io {
        path: path.to_path_buf(),
        cause,
    };
    if is_pipe(path) {
        return Err(io(std::io::Error::other(
            "a named pipe or socket, not a file: save its content to a file and pass that",
        )));
    }
    let file = std::fs::File::open(path).map_err(io)?;
    if let Ok(canonical) = path.canonicalize() {
        let mut read = READ.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        if !read.contains(&canonical) {
            read.push(canonical);
        }
    }
    let mut bytes = Vec::new();
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > limit {
        return Err(ReadError::TooLarge {
            path: path.to_path_buf(),
            limit,
            kind,
        });
    }
    Ok(bytes)
}

/// Reads a UTF-8 text file of at most `limit` bytes (see [`read_bytes`]).
pub fn read_text(path: &Path, limit: u64, kind: &'static str) -> Result<String, ReadError> {
    let bytes = read_bytes(path, limit, kind)?;
    String::from_utf8(bytes).map_err(|e| {
        let valid = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..valid]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        ReadError::NotText {
            path: path.to_path_buf(),
            line,
            kind,
        }
    })
}

/// Line and column of byte offsets in a text, from the line starts found once: each lookup is
/// a binary search, so locating every element of a file costs `O(n log n)`, not `O(n²)`.
#[derive(Debug, Clone)]
pub struct LineIndex {
    /// Byte offset of the start of each line.
    starts: Vec<usize>,
}

impl LineIndex {
    /// The index of `text`.
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i + 1),
        );
        LineIndex { starts }
    }

    /// The 1-based line of byte `offset`.
    pub fn line(&self, offset: usize) -> usize {
        self.starts.partition_point(|&s| s <= offset).max(1)
    }

    /// The 1-based line and byte column of `offset`.
    pub fn line_column(&self, offset: usize) -> (usize, usize) {
        let line = self.line(offset);
        (line, offset - self.starts[line - 1] + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns_are_found_by_offset() {
        let text = "ab\ncd\n\nef";
        let index = LineIndex::new(text);
        assert_eq!(index.line_column(0), (1, 1));
        assert_eq!(index.line_column(2), (1, 3));
        assert_eq!(index.line_column(3), (2, 1));
        assert_eq!(index.line_column(6), (3, 1));
        assert_eq!(index.line_column(8), (4, 2));
    }

    #[cfg(unix)]
    #[test]
    fn endless_files_stop_at_the_limit() {
        let e = read_bytes(Path::new("/dev/zero"), 1000, "a test file").unwrap_err();
        assert!(matches!(e, ReadError::TooLarge { limit: 1000, .. }), "{e}");
        assert!(e.to_string().contains("/dev/zero"), "{e}");
    }

    #[test]
    fn text_that_is_not_utf8_names_its_line() {
        let dir = std::env::temp_dir().join(format!("tendongrasp-read-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("latin1.txt");
        std::fs::write(&path, b"one\ntwo\nth\xe9e\n").unwrap();
        let e = read_text(&path, 1000, "a test file")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("latin1.txt"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
