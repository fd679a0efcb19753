//! Pictures of results: SVG charts that consume results and never feed back.

mod bars;

pub use bars::{bar_chart_svg, BarSeries};
