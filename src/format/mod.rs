//! File formats read and written by the tool: the raw metric problem and the metric result,
//! and the atomic writer every output goes through.

mod error;
mod output;
mod problem_file;
mod result_json;

pub use error::FormatError;
pub use output::{check_output, write_atomic, OutputError};
pub(crate) use problem_file::{deserialize_json, read_limited, ParseFailure};
pub use problem_file::{parse_problem, read_problem, ProblemSpec, MAX_PROBLEM_FILE_BYTES};
pub use result_json::quality_json;
