//! A grouped bar chart as a self-contained SVG document.

use super::svg::escape;

/// One series of bars: a name (for the legend), a fill colour and one value per category
/// (`None`: no bar, marked "n/a").
#[derive(Debug, Clone, PartialEq)]
pub struct BarSeries {
    /// Legend text.
    pub name: String,
    /// SVG fill colour.
    pub colour: String,
    /// One value per category.
    pub values: Vec<Option<f64>>,
}

/// A "nice" axis maximum ≥ `v`: 1, 2 or 5 times a power of ten.
fn nice_ceiling(v: f64) -> f64 {
    if v <= 0.0 || !v.is_finite() {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * p)
        .find(|&c| c >= v)
        .unwrap_or(10.0 * p)
}

/// The titles of a chart: the title (one line per `\n`, the first larger) and the axes'.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChartTitles<'a> {
    /// What the chart shows.
    pub title: &'a str,
    /// What the categories along the x axis are.
    pub x_axis: &'a str,
    /// What the values along the y axis are, with their unit.
    pub y_axis: &'a str,
}

/// Decimals that show a tick step (1, 2 or 5 × 10^k): `max(0, −k)`.
fn tick_decimals(step: f64) -> usize {
    (-(step.log10().floor())).max(0.0) as usize
}

/// Bars grouped by category, values from 0 up to a "nice" maximum in five ticks, all ticks
/// printed with the decimals of the tick step and each bar's value with one more; the
/// titles, a legend, and "n/a" where a value is missing.
pub fn bar_chart_svg(titles: ChartTitles, categories: &[String], series: &[BarSeries]) -> String {
    let lines: Vec<&str> = titles.title.lines().collect();
    let (width, height) = (720.0, 440.0);
    // Legend entries 220 px apart, three to a row; rows past the first add to the height.
    let legend_rows = series.len().max(1).div_ceil(3);
    let total_height = height + 18.0 * (legend_rows - 1) as f64;
    let top = 34.0 + 18.0 * lines.len().saturating_sub(1) as f64 + 16.0;
    let (left, right, bottom) = (70.0, 20.0, 80.0);
    let plot_w = width - left - right;
    let plot_h = height - top - bottom;
    let max = series
        .iter()
        .flat_map(|s| s.values.iter().flatten())
        .fold(0.0f64, |m, v| m.max(*v));
    let top_value = nice_ceiling(max);
    let decimals = tick_decimals(top_value / 5.0);
    let y = |v: f64| top + plot_h * (1.0 - v.max(0.0) / top_value);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{total_height}\" viewBox=\"0 0 {width} {total_height}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    for (k, line) in lines.iter().enumerate() {
        svg += &format!(
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"{}\">{}</text>\n",
            width / 2.0,
            24.0 + 18.0 * k as f64,
            if k == 0 { 15 } else { 12 },
            escape(line)
        );
    }
    for k in 0..=5 {
        let v = top_value * k as f64 / 5.0;
        svg += &format!(
            "<line x1=\"{left}\" x2=\"{}\" y1=\"{y:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/>\n<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{v:.decimals$}</text>\n",
            left + plot_w,
            left - 6.0,
            y(v) + 4.0,
            y = y(v)
        );
    }
    svg += &format!(
        "<text x=\"18\" y=\"{:.1}\" transform=\"rotate(-90 18 {:.1})\" text-anchor=\"middle\">{}</text>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n",
        top + plot_h / 2.0,
        top + plot_h / 2.0,
        escape(titles.y_axis),
        left + plot_w / 2.0,
        top + plot_h + 38.0,
        escape(titles.x_axis)
    );
    let group = plot_w / categories.len().max(1) as f64;
    let bar = group * 0.8 / series.len().max(1) as f64;
    for (c, name) in categories.iter().enumerate() {
        let x0 = left + group * c as f64 + group * 0.1;
        for (s, ser) in series.iter().enumerate() {
            let x = x0 + bar * s as f64;
            match ser.values.get(c).copied().flatten() {
                Some(v) => {
                    svg += &format!(
                        "<rect x=\"{x:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\">{v:.value_decimals$}</text>\n",
                        y(v),
                        bar * 0.95,
                        (top + plot_h - y(v)).max(0.0),
                        escape(&ser.colour),
                        x + bar * 0.475,
                        y(v) - 3.0,
                        value_decimals = decimals + 1
                    );
                }
                None => {
                    svg += &format!(
                        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\">n/a</text>\n",
                        x + bar * 0.475,
                        top + plot_h - 3.0
                    );
                }
            }
        }
        svg += &format!(
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>\n",
            x0 + group * 0.4,
            top + plot_h + 18.0,
            escape(name)
        );
    }
    svg += &format!(
        "<line x1=\"{left}\" x2=\"{left}\" y1=\"{top}\" y2=\"{:.1}\" stroke=\"black\"/>\n<line x1=\"{left}\" x2=\"{:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"black\"/>\n",
        top + plot_h,
        left + plot_w,
        top + plot_h,
        top + plot_h
    );
    for (s, ser) in series.iter().enumerate() {
        let x = left + 10.0 + 220.0 * (s % 3) as f64;
        let yl = height - 18.0 + 18.0 * (s / 3) as f64;
        svg += &format!(
            "<rect x=\"{x:.1}\" y=\"{:.1}\" width=\"12\" height=\"12\" fill=\"{}\"/>\n<text x=\"{:.1}\" y=\"{yl:.1}\">{}</text>\n",
            yl - 10.0,
            escape(&ser.colour),
            x + 18.0,
            escape(&ser.name)
        );
    }
    svg + "</svg>\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_share_the_decimals_of_their_step() {
        assert_eq!(tick_decimals(10.0), 0);
        assert_eq!(tick_decimals(2.0), 0);
        assert_eq!(tick_decimals(0.5), 1);
        assert_eq!(tick_decimals(0.02), 2);
        let svg = bar_chart_svg(
            ChartTitles {
                title: "T\nsub",
                x_axis: "x",
                y_axis: "y (N)",
            },
            &["a".to_string(), "b".to_string()],
            &[BarSeries {
                name: "s".into(),
                colour: "#000".into(),
                values: vec![Some(7.26), None],
            }],
        );
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .collect();
        // Ticks 0, 2, ..., 10 with no decimals; the bar's value with one.
        for tick in ["0", "2", "4", "6", "8", "10"] {
            assert!(texts.contains(&tick), "{tick}: {texts:?}");
        }
        for text in ["7.3", "n/a", "T", "sub", "x", "y (N)"] {
            assert!(texts.contains(&text), "{text}: {texts:?}");
        }
    }
}
