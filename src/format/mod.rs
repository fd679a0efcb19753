//! File formats read and written by the tool: the raw metric problem and the metric result, the
//! size-limited reader and content-free messages every input file goes through, and the atomic
//! writer every output goes through.

mod error;
mod magnitudes;
mod output;
mod problem_file;
mod read;
mod redact;
mod result_json;

pub use error::FormatError;
pub use output::{check_output, write_atomic, OutputError};
pub(crate) use problem_file::{deserialize_json, read_limited, ParseFailure};
pub use problem_file::{parse_problem, read_problem, ProblemSpec, MAX_PROBLEM_FILE_BYTES};
pub use read::{read_bytes, read_text, LineIndex, ReadError};
pub use redact::redact;
pub use result_json::quality_json;
