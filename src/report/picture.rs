//! A picture as a list of drawing primitives in pixel coordinates, before it becomes pixels
//! ([`super::raster`]) or SVG ([`super::svg`]): depth-shaded triangles that hide each other
//! by depth, and overlays (lines, filled polygons, discs, text) drawn over them in order.

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Colour(pub [u8; 3]);

impl Colour {
    /// White.
    pub const WHITE: Colour = Colour([255, 255, 255]);
    /// Near-black, for text.
    pub const INK: Colour = Colour([34, 34, 34]);

    /// `self` moved towards `other` by `t` ∈ [0, 1] (0: `self`, 1: `other`), per channel.
    pub fn mix(self, other: Colour, t: f64) -> Colour {
        let t = t.clamp(0.0, 1.0);
        Colour(std::array::from_fn(|k| {
            (f64::from(self.0[k]) * (1.0 - t) + f64::from(other.0[k]) * t).round() as u8
        }))
    }

    /// Each channel times `factor` (clamped to 0..=255).
    pub fn scaled(self, factor: f64) -> Colour {
        Colour(
            self.0
                .map(|c| (f64::from(c) * factor).round().clamp(0.0, 255.0) as u8),
        )
    }

    /// `#rrggbb`.
    pub fn hex(self) -> String {
        let [r, g, b] = self.0;
        format!("#{r:02x}{g:02x}{b:02x}")
    }
}

/// A point in the picture: `x` right and `y` down in pixels from the top-left corner.
pub type Pixel = [f64; 2];

/// A triangle of a surface: its corners `[x, y, depth]` (pixels; depth in metres, larger is
/// farther from the viewer) and its flat colour.
#[derive(Debug, Clone, PartialEq)]
pub struct Facet {
    /// The corners.
    pub corners: [[f64; 3]; 3],
    /// Its colour, shading included.
    pub colour: Colour,
}

/// The two text sizes, as monospace cells of a bitmap font (see [`TextSize::cell`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextSize {
    /// Labels beside marks: 6 × 10 pixel cells.
    Small,
    /// Captions and titles: 9 × 15 pixel cells.
    Normal,
}

impl TextSize {
    /// The width and height of one character (pixels).
    pub fn cell(self) -> (u32, u32) {
        match self {
            TextSize::Small => (6, 10),
            TextSize::Normal => (9, 15),
        }
    }

    /// How many characters fit in `width` pixels.
    pub fn fits(self, width: f64) -> usize {
        (width / f64::from(self.cell().0)).floor().max(0.0) as usize
    }
}

/// Where a text's anchor point is along its line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// The anchor is the left end.
    Start,
    /// The anchor is the middle.
    Middle,
}

/// Something drawn over the surfaces, in the order given.
#[derive(Debug, Clone, PartialEq)]
pub enum Overlay {
    /// A polyline of a constant width (pixels), closed back to its start if `closed`.
    Line {
        /// Its points.
        points: Vec<Pixel>,
        /// Stroke width (pixels).
        width: f64,
        /// Colour.
        colour: Colour,
        /// Whether the last point joins the first.
        closed: bool,
    },
    /// A filled convex polygon.
    Fill {
        /// Its corners, in order.
        points: Vec<Pixel>,
        /// Colour.
        colour: Colour,
    },
    /// A filled disc with a ring around it.
    Disc {
        /// Centre.
        centre: Pixel,
        /// Radius of the fill (pixels).
        radius: f64,
        /// Fill colour.
        fill: Colour,
        /// Ring colour.
        ring: Colour,
        /// Ring width (pixels), outside the fill.
        ring_width: f64,
    },
    /// One line of text; `at` is the top of its line at the anchor.
    Text {
        /// The text (characters the font lacks are drawn as `?`).
        text: String,
        /// Anchor point: the top of the line.
        at: Pixel,
        /// Where the anchor is along the line.
        anchor: Anchor,
        /// Size.
        size: TextSize,
        /// Colour.
        colour: Colour,
    },
}

/// A picture: its size, background, surfaces and overlays.
#[derive(Debug, Clone, PartialEq)]
pub struct Picture {
    /// Width (pixels).
    pub width: u32,
    /// Height (pixels).
    pub height: u32,
    /// Background colour.
    pub background: Colour,
    /// Surface triangles, hidden by depth.
    pub facets: Vec<Facet>,
    /// Drawn over the surfaces, first to last.
    pub overlays: Vec<Overlay>,
}

impl Picture {
    /// An empty picture of a size.
    pub fn new(width: u32, height: u32, background: Colour) -> Picture {
        Picture {
            width,
            height,
            background,
            facets: Vec::new(),
            overlays: Vec::new(),
        }
    }

    /// Adds one line of text, cut (ending in `...`) to fit `width` pixels.
    pub fn text(
        &mut self,
        text: &str,
        at: Pixel,
        anchor: Anchor,
        size: TextSize,
        width: f64,
        colour: Colour,
    ) {
        self.overlays.push(Overlay::Text {
            text: fitted(text, size.fits(width)),
            at,
            anchor,
            size,
            colour,
        });
    }
}

/// `text` cut to at most `characters`, ending in `...` when cut.
fn fitted(text: &str, characters: usize) -> String {
    if text.chars().count() <= characters {
        return text.to_string();
    }
    let kept: String = text.chars().take(characters.saturating_sub(3)).collect();
    kept + &"...".chars().take(characters).collect::<String>()
}

/// A rectangle of the picture: left, top, width and height (pixels).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
}

impl Rect {
    /// The rectangle without a band of `top` pixels above and `bottom` below.
    pub fn inset(self, top: f64, bottom: f64) -> Rect {
        Rect {
            y: self.y + top,
            height: (self.height - top - bottom).max(0.0),
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_text_is_cut_with_an_ellipsis() {
        assert_eq!(fitted("abcdef", 6), "abcdef");
        assert_eq!(fitted("abcdefg", 6), "abc...");
        assert_eq!(fitted("abcdefg", 2), "..");
    }

    #[test]
    fn colours_mix_and_scale() {
        let c = Colour([100, 200, 0]).mix(Colour::WHITE, 0.5);
        assert_eq!(c, Colour([178, 228, 128]));
        assert_eq!(Colour([100, 200, 0]).scaled(2.0), Colour([200, 255, 0]));
        assert_eq!(Colour([1, 171, 255]).hex(), "#01abff");
    }
}
