//! Pictures and exported scenes of results, which consume results and never feed back: SVG
//! charts ([`bar_chart_svg`]); pictures of posed grasps ([`PosedGrasp`] seen through a
//! [`Camera`], drawn as a [`Picture`] of depth-shaded triangles and overlays, then as PNG
//! through a z-buffer rasteriser or as SVG through the painter's algorithm); binary glTF
//! files of posed grasps ([`glb_bytes`]).

mod bars;
mod camera;
mod gltf;
mod grasp_view;
mod picture;
mod png_file;
mod posed;
mod raster;
mod sheet;
mod svg;

pub use bars::{bar_chart_svg, BarSeries, ChartTitles};
pub use camera::{Camera, View};
pub use gltf::{glb_bytes, GltfError, CONTACT_SPHERE};
pub use grasp_view::{
    draw_view, ARROW_LENGTH, CONE_COLOUR, CONE_LENGTH, CONTACT_COLOUR, FORCE_COLOUR, HAND_COLOUR,
    OBJECT_COLOUR,
};
pub use picture::{Anchor, Colour, Facet, Overlay, Picture, Pixel, Rect, TextSize};
pub use png_file::png_bytes;
pub use posed::{ContactForces, ContactMark, Part, PartKind, PosedGrasp};
pub use raster::{
    rasterise, supersampling, visible_facets, RgbImage, MAX_SAMPLES, MAX_SUPERSAMPLING,
};
pub use sheet::{contact_sheet, grasp_picture};
pub use svg::{escape, svg_document};
