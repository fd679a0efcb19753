//! A [`Picture`] as pixels: a software rasteriser with a z-buffer, supersampled for smooth
//! edges, and bitmap text.
//!
//! Surfaces and overlays are drawn at [`supersampling`] × the picture's resolution, each
//! sample taking the colour of the nearest facet that covers its centre (barycentric depth,
//! z-buffer) and then of the overlays that cover it, in order; a pixel is the mean of its
//! samples. Text is drawn last at the picture's resolution, from the X11 bitmap fonts of
//! `embedded-graphics` (ISO 8859-7: ASCII and Greek).

use super::picture::{Anchor, Colour, Overlay, Picture, Pixel, TextSize};
use embedded_graphics::mono_font::{iso_8859_7, MonoFont, MonoTextStyle};
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::{
    DrawTarget, Drawable, OriginDimensions, Point as TextPoint, RgbColor, Size,
};
use embedded_graphics::text::{Baseline, Text};
use embedded_graphics::Pixel as FontPixel;

/// Most samples per pixel along each axis.
pub const MAX_SUPERSAMPLING: usize = 3;

/// Most samples of a picture (each a colour and a depth: 11 bytes): larger pictures take
/// fewer samples per pixel.
pub const MAX_SAMPLES: usize = 24_000_000;

/// Samples per pixel along each axis for a picture of `width` × `height`: the most, up to
/// [`MAX_SUPERSAMPLING`], that keeps the samples within [`MAX_SAMPLES`] (at least 1).
pub fn supersampling(width: u32, height: u32) -> usize {
    let pixels = width as usize * height as usize;
    (1..=MAX_SUPERSAMPLING)
        .rev()
        .find(|s| s * s * pixels <= MAX_SAMPLES)
        .unwrap_or(1)
}

/// An 8-bit RGB image, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbImage {
    /// Width (pixels).
    pub width: u32,
    /// Height (pixels).
    pub height: u32,
    /// `3 · width · height` bytes, R G B per pixel, row by row.
    pub pixels: Vec<u8>,
}

impl RgbImage {
    /// The colour at column `x`, row `y`.
    pub fn at(&self, x: u32, y: u32) -> Colour {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        Colour([self.pixels[i], self.pixels[i + 1], self.pixels[i + 2]])
    }
}

/// A supersampled buffer of values, row by row.
struct Samples<T> {
    width: usize,
    height: usize,
    value: Vec<T>,
}

impl<T> Samples<T> {
    /// For each sample whose centre is inside the convex polygon `points` (sample
    /// coordinates, either winding) or on its edge, sets it to `paint(sample index, x, y)`
    /// unless that is `None`.
    fn cover(&mut self, points: &[Pixel], mut paint: impl FnMut(usize, f64, f64) -> Option<T>) {
        if points.len() < 3 {
            return;
        }
        let (lo, hi) = bounds(points, self.width, self.height);
        let area: f64 = (0..points.len())
            .map(|k| cross(points[k], points[(k + 1) % points.len()], [0.0, 0.0]))
            .sum();
        if area == 0.0 || !area.is_finite() {
            return;
        }
        let sign = area.signum();
        for y in lo[1]..hi[1] {
            for x in lo[0]..hi[0] {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = (0..points.len())
                    .all(|k| sign * cross(points[k], points[(k + 1) % points.len()], p) >= 0.0);
                let i = y * self.width + x;
                if let Some(v) = inside.then(|| paint(i, p[0], p[1])).flatten() {
                    self.value[i] = v;
                }
            }
        }
    }
}

impl Samples<Colour> {
    /// Paints the samples inside a convex polygon.
    fn fill(&mut self, points: &[Pixel], colour: Colour) {
        self.cover(points, |_, _, _| Some(colour));
    }

    /// Paints the samples within `radius` of `centre`.
    fn disc(&mut self, centre: Pixel, radius: f64, colour: Colour) {
        let r = radius.max(0.0);
        let square = [
            [centre[0] - r, centre[1] - r],
            [centre[0] + r, centre[1] - r],
            [centre[0] + r, centre[1] + r],
            [centre[0] - r, centre[1] + r],
        ];
        self.cover(&square, |_, x, y| {
            ((x - centre[0]).hypot(y - centre[1]) <= r).then_some(colour)
        });
    }

    /// A line segment of a width, with round ends.
    fn segment(&mut self, a: Pixel, b: Pixel, width: f64, colour: Colour) {
        let half = width / 2.0;
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let length = dx.hypot(dy);
        if length > 0.0 {
            let (nx, ny) = (-dy / length * half, dx / length * half);
            self.fill(
                &[
                    [a[0] + nx, a[1] + ny],
                    [b[0] + nx, b[1] + ny],
                    [b[0] - nx, b[1] - ny],
                    [a[0] - nx, a[1] - ny],
                ],
                colour,
            );
        }
        self.disc(a, half, colour);
        self.disc(b, half, colour);
    }
}

/// `(b − a) × (p − a)`, the z of the 2-D cross product.
fn cross(a: Pixel, b: Pixel, p: Pixel) -> f64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

/// The sample rows and columns (half-open) a polygon's bounding box covers, clipped.
fn bounds(points: &[Pixel], width: usize, height: usize) -> ([usize; 2], [usize; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let clip = |v: f64, max: usize| (v.max(0.0).min(max as f64)) as usize;
    (
        [clip(lo[0].floor(), width), clip(lo[1].floor(), height)],
        [
            clip(hi[0].ceil() + 1.0, width),
            clip(hi[1].ceil() + 1.0, height),
        ],
    )
}

/// The z-buffer pass at `s` samples per pixel along each axis: for each sample, the index
/// of the nearest facet that covers its centre (`u32::MAX` for none).
fn nearest_facets(picture: &Picture, s: usize) -> Samples<u32> {
    let (width, height) = (picture.width as usize * s, picture.height as usize * s);
    let mut owner = Samples {
        width,
        height,
        value: vec![u32::MAX; width * height],
    };
    let mut depth = vec![f64::INFINITY; width * height];
    for (k, facet) in picture.facets.iter().enumerate() {
        let corners = facet.corners.map(|c| [c[0] * s as f64, c[1] * s as f64]);
        let depths = facet.corners.map(|c| c[2]);
        let area = cross(corners[0], corners[1], corners[2]);
        owner.cover(&corners, |i, x, y| {
            // Barycentric weights of the corners at the sample.
            let w0 = cross(corners[1], corners[2], [x, y]) / area;
            let w1 = cross(corners[2], corners[0], [x, y]) / area;
            let d = w0 * depths[0] + w1 * depths[1] + (1.0 - w0 - w1) * depths[2];
            if d < depth[i] {
                depth[i] = d;
                Some(k as u32)
            } else {
                None
            }
        });
    }
    owner
}

/// Which facets of `picture` show in at least one sample of its rasterisation (the others
/// are hidden behind nearer ones, or smaller than a sample).
pub fn visible_facets(picture: &Picture) -> Vec<bool> {
    let owner = nearest_facets(picture, supersampling(picture.width, picture.height));
    let mut visible = vec![false; picture.facets.len()];
    for &k in &owner.value {
        if let Some(v) = visible.get_mut(k as usize) {
            *v = true;
        }
    }
    visible
}

/// The pixels of `picture` (see the module's documentation).
pub fn rasterise(picture: &Picture) -> RgbImage {
    let s = supersampling(picture.width, picture.height);
    let owner = nearest_facets(picture, s);
    let (width, height) = (owner.width, owner.height);
    let mut samples = Samples {
        width,
        height,
        value: owner
            .value
            .iter()
            .map(|&k| {
                picture
                    .facets
                    .get(k as usize)
                    .map_or(picture.background, |f| f.colour)
            })
            .collect(),
    };
    let up = |p: Pixel| [p[0] * s as f64, p[1] * s as f64];
    for overlay in &picture.overlays {
        match overlay {
            Overlay::Line {
                points,
                width,
                colour,
                closed,
            } => {
                let scaled: Vec<Pixel> = points.iter().map(|p| up(*p)).collect();
                let w = width * s as f64;
                for pair in scaled.windows(2) {
                    samples.segment(pair[0], pair[1], w, *colour);
                }
                if *closed && scaled.len() > 2 {
                    samples.segment(scaled[scaled.len() - 1], scaled[0], w, *colour);
                }
            }
            Overlay::Fill { points, colour } => {
                let scaled: Vec<Pixel> = points.iter().map(|p| up(*p)).collect();
                samples.fill(&scaled, *colour);
            }
            Overlay::Disc {
                centre,
                radius,
                fill,
                ring,
                ring_width,
            } => {
                samples.disc(up(*centre), (radius + ring_width) * s as f64, *ring);
                samples.disc(up(*centre), radius * s as f64, *fill);
            }
            Overlay::Text { .. } => {}
        }
    }
    let mut image = RgbImage {
        width: picture.width,
        height: picture.height,
        pixels: Vec::with_capacity(3 * picture.width as usize * picture.height as usize),
    };
    for y in 0..picture.height as usize {
        for x in 0..picture.width as usize {
            let mut sum = [0u32; 3];
            for sy in 0..s {
                for sx in 0..s {
                    let c = samples.value[(y * s + sy) * width + x * s + sx];
                    for (total, channel) in sum.iter_mut().zip(c.0) {
                        *total += u32::from(channel);
                    }
                }
            }
            let n = (s * s) as u32;
            image.pixels.extend(sum.map(|v| ((v + n / 2) / n) as u8));
        }
    }
    for overlay in &picture.overlays {
        if let Overlay::Text {
            text,
            at,
            anchor,
            size,
            colour,
        } = overlay
        {
            draw_text(&mut image, text, *at, *anchor, *size, *colour);
        }
    }
    image
}

/// The bitmap font of a text size.
fn font(size: TextSize) -> &'static MonoFont<'static> {
    match size {
        TextSize::Small => &iso_8859_7::FONT_6X10,
        TextSize::Normal => &iso_8859_7::FONT_9X15,
    }
}

/// `text` in the characters the fonts have: the micro sign as μ, typographic minus and dashes
/// as `-`, the multiplication sign as `x`.
fn in_font(text: &str) -> String {
    text.chars()
        .map(|c| match c {
            'µ' => 'μ',
            '−' | '–' | '—' => '-',
            '×' => 'x',
            c => c,
        })
        .collect()
}

fn draw_text(
    image: &mut RgbImage,
    text: &str,
    at: Pixel,
    anchor: Anchor,
    size: TextSize,
    colour: Colour,
) {
    let text = in_font(text);
    let (cell, _) = size.cell();
    let width = f64::from(cell) * text.chars().count() as f64;
    let left = match anchor {
        Anchor::Start => at[0],
        Anchor::Middle => at[0] - width / 2.0,
    };
    let [r, g, b] = colour.0;
    let style = MonoTextStyle::new(font(size), Rgb888::new(r, g, b));
    let origin = TextPoint::new(left.round() as i32, at[1].round() as i32);
    // Drawing into an image cannot fail.
    let Ok(_) = Text::with_baseline(&text, origin, style, Baseline::Top).draw(image);
}

impl OriginDimensions for RgbImage {
    fn size(&self) -> Size {
        Size::new(self.width, self.height)
    }
}

impl DrawTarget for RgbImage {
    type Color = Rgb888;
    type Error = std::convert::Infallible;

    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Self::Error>
    where
        I: IntoIterator<Item = FontPixel<Self::Color>>,
    {
        for FontPixel(p, c) in pixels {
            if p.x >= 0 && p.y >= 0 && (p.x as u32) < self.width && (p.y as u32) < self.height {
                let i = 3 * (p.y as usize * self.width as usize + p.x as usize);
                self.pixels[i..i + 3].copy_from_slice(&[c.r(), c.g(), c.b()]);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::picture::Facet;

    fn facet(corners: [[f64; 3]; 3], colour: Colour) -> Facet {
        Facet { corners, colour }
    }

    #[test]
    fn the_nearer_facet_wins_whatever_the_order() {
        let red = Colour([255, 0, 0]);
        let blue = Colour([0, 0, 255]);
        let near = facet([[0.0, 0.0, 1.0], [10.0, 0.0, 1.0], [0.0, 10.0, 1.0]], red);
        let far = facet([[0.0, 0.0, 2.0], [10.0, 0.0, 2.0], [0.0, 10.0, 2.0]], blue);
        for facets in [vec![near.clone(), far.clone()], vec![far, near]] {
            let mut picture = Picture::new(10, 10, Colour::WHITE);
            picture.facets = facets;
            let image = rasterise(&picture);
            assert_eq!(image.at(1, 1), red);
            assert_eq!(image.at(9, 9), Colour::WHITE);
        }
    }

    #[test]
    fn facets_that_cross_hide_each_other_by_depth() {
        // Two squares' worth of triangles tilted against each other: left of x = 5 the red one is
        // nearer, right of it the blue one.
        let red = Colour([255, 0, 0]);
        let blue = Colour([0, 0, 255]);
        let mut picture = Picture::new(10, 10, Colour::WHITE);
        picture.facets = vec![
            facet([[0.0, 0.0, 0.0], [10.0, 0.0, 2.0], [0.0, 10.0, 0.0]], red),
            facet([[10.0, 0.0, 2.0], [10.0, 10.0, 2.0], [0.0, 10.0, 0.0]], red),
            facet([[0.0, 0.0, 2.0], [10.0, 0.0, 0.0], [0.0, 10.0, 2.0]], blue),
            facet(
                [[10.0, 0.0, 0.0], [10.0, 10.0, 0.0], [0.0, 10.0, 2.0]],
                blue,
            ),
        ];
        let image = rasterise(&picture);
        assert_eq!(image.at(2, 5), red);
        assert_eq!(image.at(7, 5), blue);
    }

    #[test]
    fn edges_are_smoothed_and_overlays_cover_surfaces() {
        let mut picture = Picture::new(4, 4, Colour::WHITE);
        // An edge through column 1: a third of its samples are covered.
        picture.overlays.push(Overlay::Fill {
            points: vec![[0.0, 0.0], [1.4, 0.0], [1.4, 4.0], [0.0, 4.0]],
            colour: Colour([0, 0, 0]),
        });
        let image = rasterise(&picture);
        assert_eq!(image.at(0, 0), Colour([0, 0, 0]));
        let half = image.at(1, 0).0[0];
        assert!((100..=200).contains(&half), "{half}");
        assert_eq!(image.at(3, 0), Colour::WHITE);
    }

    #[test]
    fn large_pictures_take_fewer_samples() {
        assert_eq!(supersampling(800, 600), 3);
        assert_eq!(supersampling(2000, 2000), 2);
        assert_eq!(supersampling(4096, 4096), 1);
    }

    #[test]
    fn text_is_drawn_in_its_colour() {
        let mut picture = Picture::new(40, 20, Colour::WHITE);
        picture.text(
            "Q μ",
            [2.0, 2.0],
            Anchor::Start,
            TextSize::Normal,
            100.0,
            Colour::INK,
        );
        let image = rasterise(&picture);
        let inked = image
            .pixels
            .chunks(3)
            .filter(|p| p == &[34, 34, 34])
            .count();
        assert!(inked > 20, "{inked} pixels of text");
    }
}
