pub mod format;
pub mod metric;
pub mod object;
