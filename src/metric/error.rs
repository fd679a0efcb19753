//! Errors of the metric module.

use thiserror::Error;

/// Why a metric problem could not be built or evaluated. Solver outcomes (unbounded, infeasible,
/// failed) are not errors: they are [`crate::metric::DirectionStatus`] values.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MetricError {
    /// A value of the problem is out of its domain; `field` names it as a path such as
    /// `contacts[1].normal`, `reason` says what to fix.
    #[error("{field}: {reason}")]
    Invalid {
        /// Path of the offending field.
        field: String,
        /// What is wrong and what to do.
        reason: String,
    },
    /// The solver refused the problem data (a bug if it happens: the data is validated first).
    #[error("solver setup failed: {0}")]
    Solver(String),
}

impl MetricError {
    /// Shorthand for [`MetricError::Invalid`].
    pub fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        MetricError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }
}
