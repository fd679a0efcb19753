//! A grouped bar chart as a self-contained SVG document.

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

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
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

/// Bars grouped by category, values from 0 up, with a labelled y axis (`unit`), a legend and
/// each bar's value printed above it.
pub fn bar_chart_svg(
    title: &str,
    unit: &str,
    categories: &[String],
    series: &[BarSeries],
) -> String {
    let (width, height) = (720.0, 420.0);
    // Legend entries 220 px apart, three to a row; rows past the first add to the height.
    let legend_rows = series.len().max(1).div_ceil(3);
    let total_height = height + 18.0 * (legend_rows - 1) as f64;
    let (left, right, top, bottom) = (70.0, 20.0, 50.0, 60.0);
    let plot_w = width - left - right;
    let plot_h = height - top - bottom;
    let max = series
        .iter()
        .flat_map(|s| s.values.iter().flatten())
        .fold(0.0f64, |m, v| m.max(*v));
    let top_value = nice_ceiling(max);
    let y = |v: f64| top + plot_h * (1.0 - v.max(0.0) / top_value);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{total_height}\" viewBox=\"0 0 {width} {total_height}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"{}\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n",
        width / 2.0,
        escape(title)
    );
    for k in 0..=5 {
        let v = top_value * k as f64 / 5.0;
        svg += &format!(
            "<line x1=\"{left}\" x2=\"{}\" y1=\"{y:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/>\n<text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
            left + plot_w,
            left - 6.0,
            y(v) + 4.0,
            format_value(v),
            y = y(v)
        );
    }
    svg += &format!(
        "<text x=\"18\" y=\"{:.1}\" transform=\"rotate(-90 18 {:.1})\" text-anchor=\"middle\">{}</text>\n",
        top + plot_h / 2.0,
        top + plot_h / 2.0,
        escape(unit)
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
                        "<rect x=\"{x:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{}\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" font-size=\"10\">{}</text>\n",
                        y(v),
                        bar * 0.95,
                        (top + plot_h - y(v)).max(0.0),
                        escape(&ser.colour),
                        x + bar * 0.475,
                        y(v) - 3.0,
                        format_value(v)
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

fn format_value(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}
