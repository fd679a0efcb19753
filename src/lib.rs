pub mod format;
pub mod metric;
