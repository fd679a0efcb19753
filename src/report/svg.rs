//! A [`Picture`] as an SVG document: the facets that show in the picture's rasterisation
//! ([`super::raster::visible_facets`]) as polygons painted far to near (the painter's
//! algorithm, by the depth of their centroids), overlays over them in order.
//!
//! Unlike the z-buffer of [`super::raster`], the painter's order can misdraw facets that
//! cross each other (a fingertip pressed into the object) along the crossing.

use super::picture::{Anchor, Overlay, Picture, Pixel, TextSize};
use super::raster::visible_facets;
use std::fmt::Write;

/// The font of the SVG's text: a monospace face, so that text takes the room it takes in
/// the PNG's bitmap fonts.
const FONT_FAMILY: &str = "DejaVu Sans Mono, Menlo, Consolas, monospace";

/// Text with `&`, `<`, `>` and `"` escaped for XML.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn points(points: &[Pixel]) -> String {
    points
        .iter()
        .map(|p| format!("{:.1},{:.1}", p[0], p[1]))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The SVG document of `picture`.
pub fn svg_document(picture: &Picture) -> String {
    let (w, h) = (picture.width, picture.height);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"100%\" height=\"100%\" fill=\"{}\"/>\n<g stroke-width=\"0.5\" stroke-linejoin=\"round\">\n",
        picture.background.hex()
    );
    let visible = visible_facets(picture);
    let mut order: Vec<(f64, usize)> = picture
        .facets
        .iter()
        .enumerate()
        .filter(|(k, _)| visible[*k])
        .map(|(k, f)| (f.corners.iter().map(|c| c[2]).sum::<f64>(), k))
        .collect();
    order.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    for (_, k) in order {
        let f = &picture.facets[k];
        let corners: Vec<Pixel> = f.corners.iter().map(|c| [c[0], c[1]]).collect();
        let colour = f.colour.hex();
        // A stroke of the fill's colour closes the hairline seams between neighbours.
        let _ = writeln!(
            svg,
            "<polygon points=\"{}\" fill=\"{colour}\" stroke=\"{colour}\"/>",
            points(&corners)
        );
    }
    svg += "</g>\n";
    for overlay in &picture.overlays {
        let _ = match overlay {
            Overlay::Line {
                points: p,
                width,
                colour,
                closed,
            } => writeln!(
                svg,
                "<{} points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{width:.2}\" stroke-linecap=\"round\" stroke-linejoin=\"round\"/>",
                if *closed { "polygon" } else { "polyline" },
                points(p),
                colour.hex()
            ),
            Overlay::Fill { points: p, colour } => writeln!(
                svg,
                "<polygon points=\"{}\" fill=\"{}\"/>",
                points(p),
                colour.hex()
            ),
            Overlay::Disc {
                centre,
                radius,
                fill,
                ring,
                ring_width,
            } => writeln!(
                svg,
                "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.2}\" fill=\"{}\"/><circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{radius:.2}\" fill=\"{}\"/>",
                centre[0],
                centre[1],
                radius + ring_width,
                ring.hex(),
                centre[0],
                centre[1],
                fill.hex()
            ),
            Overlay::Text {
                text,
                at,
                anchor,
                size,
                colour,
            } => {
                let (_, height) = size.cell();
                let font_size = match size {
                    TextSize::Small => 10,
                    TextSize::Normal => 15,
                };
                writeln!(
                    svg,
                    "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"{FONT_FAMILY}\" font-size=\"{font_size}\" text-anchor=\"{}\" fill=\"{}\">{}</text>",
                    at[0],
                    at[1] + 0.8 * f64::from(height),
                    match anchor {
                        Anchor::Start => "start",
                        Anchor::Middle => "middle",
                    },
                    colour.hex(),
                    escape(text)
                )
            }
        };
    }
    svg + "</svg>\n"
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::picture::{Colour, Facet};

    #[test]
    fn facets_are_painted_far_to_near() {
        let mut picture = Picture::new(10, 10, Colour::WHITE);
        // Three triangles, each nearer one leaving a corner of the one behind it to show, and
        // a fourth hidden behind the nearest.
        let facet = |depth: f64, size: f64, colour: Colour| Facet {
            corners: [[0.0, 0.0, depth], [size, 0.0, depth], [0.0, size, depth]],
            colour,
        };
        picture.facets = vec![
            facet(1.0, 7.0, Colour([1, 1, 1])),
            facet(3.0, 10.0, Colour([3, 3, 3])),
            facet(2.0, 9.0, Colour([2, 2, 2])),
            facet(1.5, 5.0, Colour([4, 4, 4])),
        ];
        picture.text(
            "a<b",
            [0.0, 0.0],
            Anchor::Start,
            TextSize::Small,
            100.0,
            Colour::INK,
        );
        let svg = svg_document(&picture);
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        let fills: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("polygon"))
            .filter_map(|n| n.attribute("fill"))
            .collect();
        assert_eq!(fills, ["#030303", "#020202", "#010101"]);
        let text = doc.descendants().find(|n| n.has_tag_name("text")).unwrap();
        assert_eq!(text.text(), Some("a<b"));
    }
}
