//! Side-by-side panels of named lines in one PNG (the mission-design figures), and a histogram as a step line.

use super::{axes, chart, draw, equal_scales, legend, Line, Res};
use plotters::prelude::*;
use std::path::Path;

/// Plot area of one panel used for equal axis scales, px (panel 800 × 716 less caption and label areas).
const PANEL_PLOT_AREA: (f64, f64) = (700.0, 620.0);

/// Draws `panels` (title, x label, y label, lines, equal axes) side by side into one PNG.
pub fn panels(path: &Path, title: &str, panels: &[(&str, &str, &str, Vec<Line>, bool)]) -> Res {
    let width = 800 * panels.len() as u32;
    let root = BitMapBackend::new(path, (width, 760)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, body) = root.split_vertically(44);
    top.titled(title, ("sans-serif", 26)).map_err(|e| e.to_string())?;
    for (area, (caption, xl, yl, lines, equal)) in body.split_evenly((1, panels.len())).iter().zip(panels) {
        let (mut x, mut y) = axes(lines);
        if *equal {
            (x, y) = equal_scales(x, y, PANEL_PLOT_AREA.0, PANEL_PLOT_AREA.1);
        }
        let mut c = chart(area, caption, 20, 80, x.0..x.1, y.0..y.1)?;
        c.configure_mesh().x_desc(*xl).y_desc(*yl).draw().map_err(|e| e.to_string())?;
        draw(&mut c, lines)?;
        legend(&mut c)?;
    }
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// Histogram of `values` with `bins` bins as a step line.
pub fn histogram_line(values: &[f64], bins: usize) -> Vec<(f64, f64)> {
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
    pts
}
