//! Small PNG chart helpers for the design figures (plotters).

use plotters::prelude::*;
use std::path::Path;

const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// How a [`Line`] is drawn.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Style {
    Polyline,
    /// Consecutive point pairs as separate segments (arrows without heads).
    Segments,
    Markers,
}

/// A named set of points.
pub struct Line {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

impl Line {
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Polyline }
    }
    pub fn segments(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Segments }
    }
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Markers }
    }
}

fn bounds(lines: &[Line], equal: bool, w: f64, h: f64) -> (f64, f64, f64, f64) {
    let pts = lines.iter().flat_map(|l| l.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let (px, py) = (((x1 - x0) * 0.05).max(1e-9), ((y1 - y0) * 0.05).max(1e-9));
    (x0, x1, y0, y1) = (x0 - px, x1 + px, y0 - py, y1 + py);
    if equal {
        let s = ((x1 - x0) / w).max((y1 - y0) / h);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        (x0, x1, y0, y1) = (cx - s * w / 2.0, cx + s * w / 2.0, cy - s * h / 2.0, cy + s * h / 2.0);
    }
    (x0, x1, y0, y1)
}

/// Draws `panels` (title, x label, y label, lines, equal axes) side by side into one PNG.
pub fn panels(
    path: &Path,
    title: &str,
    panels: &[(&str, &str, &str, Vec<Line>, bool)],
) -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
    let width = 800 * panels.len() as u32;
    let root = BitMapBackend::new(path, (width, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, body) = root.split_vertically(44);
    top.titled(title, ("sans-serif", 26)).map_err(|e| e.to_string())?;
    for (area, (caption, xl, yl, lines, equal)) in body.split_evenly((1, panels.len())).iter().zip(panels) {
        let (x0, x1, y0, y1) = bounds(lines, *equal, 700.0, 620.0);
        let mut chart = ChartBuilder::on(area)
            .caption(*caption, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart.configure_mesh().x_desc(*xl).y_desc(*yl).draw().map_err(|e| e.to_string())?;
        for (k, l) in lines.iter().enumerate() {
            let c = COLORS[k % COLORS.len()];
            if l.style == Style::Segments {
                chart
                    .draw_series(
                        l.points
                            .chunks(2)
                            .filter(|p| p.len() == 2)
                            .map(|p| PathElement::new(vec![p[0], p[1]], c.stroke_width(2))),
                    )
                    .map_err(|e| e.to_string())?
                    .label(l.name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            } else if l.style == Style::Markers {
                chart
                    .draw_series(l.points.iter().map(|p| Circle::new(*p, 2, c.filled())))
                    .map_err(|e| e.to_string())?
                    .label(l.name.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 5, c.filled()));
            } else {
                chart
                    .draw_series(LineSeries::new(l.points.iter().copied(), c.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(l.name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            }
        }
        chart
            .configure_series_labels()
            .border_style(BLACK)
            .background_style(WHITE.mix(0.8))
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// Histogram of `values` with `bins` bins as a step line.
pub fn histogram_line(values: &[f64], bins: usize) -> (Vec<(f64, f64)>, Vec<(f64, usize)>) {
    let (lo, hi) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let w = ((hi - lo) / bins as f64).max(1e-12);
    let mut counts = vec![0usize; bins];
    for v in values {
        counts[(((v - lo) / w) as usize).min(bins - 1)] += 1;
    }
    let mut pts = vec![(lo, 0.0)];
    for (i, c) in counts.iter().enumerate() {
        let (a, b) = (lo + i as f64 * w, lo + (i + 1) as f64 * w);
        pts.extend([(a, *c as f64), (b, *c as f64)]);
    }
    pts.push((hi, 0.0));
    (pts, counts.iter().enumerate().map(|(i, c)| (lo + (i as f64 + 0.5) * w, *c)).collect())
}
