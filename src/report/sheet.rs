//! Pictures of grasps laid out on a page: one grasp in one or more views (a 2 × 2 sheet for
//! all four), and a contact sheet of many grasps, each captioned.

use super::camera::View;
use super::grasp_view::{
    draw_view, CONE_COLOUR, CONTACT_COLOUR, FORCE_COLOUR, HAND_COLOUR, OBJECT_COLOUR,
};
use super::picture::{Anchor, Colour, Overlay, Picture, Rect, TextSize};
use super::posed::PosedGrasp;

/// The thin lines between the cells of a sheet.
const RULE: Colour = Colour([200, 200, 200]);

/// Outlines `cell` with a 1-pixel rule (cells that share an edge share the rule).
fn rule(picture: &mut Picture, cell: Rect) {
    let (x0, y0) = (cell.x.round(), cell.y.round());
    let (x1, y1) = (
        (cell.x + cell.width).round(),
        (cell.y + cell.height).round(),
    );
    picture.overlays.push(Overlay::Line {
        points: vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
        width: 1.0,
        colour: RULE,
        closed: true,
    });
}

/// Height of a band that holds one line of text of `size` (pixels).
fn band(size: TextSize) -> f64 {
    f64::from(size.cell().1) + 8.0
}

/// The grid of `count` equal cells filling `area`: as many columns as the square root of
/// the count, rounded up, and the rows they need, left to right and top to bottom.
fn grid(area: Rect, count: usize) -> Vec<Rect> {
    let columns = (count as f64).sqrt().ceil().max(1.0) as usize;
    let rows = count.div_ceil(columns).max(1);
    let (w, h) = (area.width / columns as f64, area.height / rows as f64);
    (0..count)
        .map(|k| Rect {
            x: area.x + w * (k % columns) as f64,
            y: area.y + h * (k / columns) as f64,
            width: w,
            height: h,
        })
        .collect()
}

/// The colour key of a grasp's picture: a swatch and a name for the object, the hand, the
/// contacts and, with forces, the arrows and cones.
fn legend_items(grasp: &PosedGrasp, forces: bool) -> Vec<(Colour, String)> {
    let mut items = vec![
        (OBJECT_COLOUR, "object".to_string()),
        (HAND_COLOUR, "hand collision geometry".to_string()),
        (CONTACT_COLOUR, "contact (numbered)".to_string()),
    ];
    if let Some(f) = grasp.forces.as_ref().filter(|_| forces) {
        items.push((
            FORCE_COLOUR,
            format!(
                "force on the object at task wrench {} (limits Q), longest {:.3} N",
                f.task,
                f.largest()
            ),
        ));
        items.push((CONE_COLOUR, format!("friction cone, μ = {}", f.friction)));
    }
    items
}

/// The legend's text size, and the width of one item: swatch, gap, name, spacing.
const LEGEND: TextSize = TextSize::Small;

fn item_width(name: &str) -> f64 {
    let (cell, height) = LEGEND.cell();
    f64::from(height) + 2.0 + f64::from(cell) * (name.chars().count() + 2) as f64
}

/// The legend's items in rows that fit `width` (greedily; an item wider than a row has a
/// row of its own, its name cut to fit).
fn legend_rows(items: Vec<(Colour, String)>, width: f64) -> Vec<Vec<(Colour, String)>> {
    let mut rows: Vec<Vec<(Colour, String)>> = Vec::new();
    let mut used = 0.0;
    for item in items {
        let w = item_width(&item.1);
        match rows.last_mut() {
            Some(row) if used + w <= width => {
                row.push(item);
                used += w;
            }
            _ => {
                rows.push(vec![item]);
                used = w;
            }
        }
    }
    rows
}

/// Draws legend rows from `(x, y)`, one [`band`] apart.
fn draw_legend(picture: &mut Picture, rows: &[Vec<(Colour, String)>], at: [f64; 2], width: f64) {
    let swatch = f64::from(LEGEND.cell().1) - 2.0;
    for (r, row) in rows.iter().enumerate() {
        let y = at[1] + band(LEGEND) * r as f64;
        let mut x = at[0];
        for (colour, name) in row {
            picture.overlays.push(Overlay::Fill {
                points: vec![
                    [x, y + 1.0],
                    [x + swatch, y + 1.0],
                    [x + swatch, y + 1.0 + swatch],
                    [x, y + 1.0 + swatch],
                ],
                colour: *colour,
            });
            picture.text(
                name,
                [x + swatch + 4.0, y],
                Anchor::Start,
                LEGEND,
                at[0] + width - x - swatch - 4.0,
                Colour::INK,
            );
            x += item_width(name);
        }
    }
}

/// A picture of `grasp` of `width` × `height` pixels: `title` on the top line, the `views`
/// in a grid (one view fills the picture, four make a 2 × 2 sheet, ruled apart), each
/// captioned with its name and direction, and a colour key on the bottom lines. With `forces`, the contact
/// forces of the grasp (if it has them) are drawn in each view and named in the key.
pub fn grasp_picture(
    grasp: &PosedGrasp,
    views: &[View],
    width: u32,
    height: u32,
    forces: bool,
    title: &str,
) -> Picture {
    let mut picture = Picture::new(width, height, Colour::WHITE);
    let page = Rect {
        x: 0.0,
        y: 0.0,
        width: f64::from(width),
        height: f64::from(height),
    };
    let rows = legend_rows(legend_items(grasp, forces), page.width - 16.0);
    let top = band(TextSize::Normal);
    let bottom = band(LEGEND) * rows.len() as f64;
    picture.text(
        title,
        [8.0, 6.0],
        Anchor::Start,
        TextSize::Normal,
        page.width - 16.0,
        Colour::INK,
    );
    let caption = band(TextSize::Small);
    for (view, cell) in views.iter().zip(grid(page.inset(top, bottom), views.len())) {
        draw_view(&mut picture, grasp, *view, cell.inset(0.0, caption), forces);
        if views.len() > 1 {
            rule(&mut picture, cell);
        }
        picture.text(
            &format!("{} ({})", view.name(), view.direction()),
            [
                cell.x + cell.width / 2.0,
                cell.y + cell.height - caption + 2.0,
            ],
            Anchor::Middle,
            TextSize::Small,
            cell.width - 8.0,
            Colour::INK,
        );
    }
    draw_legend(
        &mut picture,
        &rows,
        [8.0, page.height - bottom + 4.0],
        page.width - 16.0,
    );
    picture
}

/// A contact sheet: `title` on the top line, then each grasp in the `view` in a cell of
/// `cell` pixels (width, height), `columns` to a row, ruled apart, with its caption (such as
/// its rank and Q) under it.
pub fn contact_sheet(
    grasps: &[(PosedGrasp, String)],
    view: View,
    cell: (u32, u32),
    columns: usize,
    title: &str,
) -> Picture {
    let columns = columns.clamp(1, grasps.len().max(1));
    let rows = grasps.len().div_ceil(columns).max(1);
    let top = band(TextSize::Normal);
    let (w, h) = (f64::from(cell.0), f64::from(cell.1));
    let width = cell.0 * columns as u32;
    let height = (top + h * rows as f64).ceil() as u32;
    let mut picture = Picture::new(width, height, Colour::WHITE);
    picture.text(
        title,
        [8.0, 6.0],
        Anchor::Start,
        TextSize::Normal,
        f64::from(width) - 16.0,
        Colour::INK,
    );
    let caption = band(TextSize::Normal);
    for (k, (grasp, text)) in grasps.iter().enumerate() {
        let area = Rect {
            x: w * (k % columns) as f64,
            y: top + h * (k / columns) as f64,
            width: w,
            height: h,
        };
        draw_view(&mut picture, grasp, view, area.inset(0.0, caption), false);
        rule(&mut picture, area);
        picture.text(
            text,
            [area.x + w / 2.0, area.y + h - caption + 2.0],
            Anchor::Middle,
            TextSize::Normal,
            w - 8.0,
            Colour::INK,
        );
    }
    picture
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legends_wrap_to_their_width() {
        let item = |n: &str| (Colour::INK, n.to_string());
        // Each item of 8 characters takes 12 + 10 · 6 = 72 pixels.
        let rows = legend_rows(
            vec![item("aaaaaaaa"), item("bbbbbbbb"), item("cccccccc")],
            150.0,
        );
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0].len(), 2);
        assert_eq!(legend_rows(vec![item("aaaaaaaa")], 10.0).len(), 1);
    }

    #[test]
    fn grids_are_as_square_as_the_count_allows() {
        let area = Rect {
            x: 0.0,
            y: 10.0,
            width: 100.0,
            height: 50.0,
        };
        let one = grid(area, 1);
        assert_eq!(one, vec![area]);
        let four = grid(area, 4);
        assert_eq!(four[3].x, 50.0);
        assert_eq!(four[3].y, 35.0);
        assert_eq!(grid(area, 5).len(), 5);
        assert_eq!(grid(area, 5)[4].x, 33.333333333333336);
    }
}
