//! The main job's figure: Moon-centred J2000 projections and the LVLH relative trajectory.

use super::{bounds, chart, equal_scales, legend, COLORS};
use plotters::prelude::*;
use std::path::Path;

/// A named 3-D trajectory, one Vec per axis.
pub struct Series<'a> {
    pub name: &'a str,
    pub xyz: &'a [Vec<f64>; 3],
}

impl<'a> Series<'a> {
    /// A series called `name` with coordinates `xyz`.
    pub fn new(name: &'a str, xyz: &'a [Vec<f64>; 3]) -> Self {
        Self { name, xyz }
    }
}

/// Pixels of a panel outside its plot area, per axis (label areas and margins).
const PANEL_FRAME_PX: f64 = 94.0;

type Panel<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

/// One projection panel: axes `i` (horizontal) and `j` (vertical) of every series, equal scales, with an optional
/// circle of radius `body` at the origin (the Moon).
fn projection(
    area: &Panel,
    series: &[Series],
    i: usize,
    j: usize,
    labels: (&str, &str),
    caption: &str,
    body: Option<f64>,
) -> Result<(), Box<dyn std::error::Error>> {
    let (mut x, mut y) =
        (bounds(series.iter().flat_map(|s| s.xyz[i].iter())), bounds(series.iter().flat_map(|s| s.xyz[j].iter())));
    if let Some(r) = body {
        (x, y) = ((x.0.min(-r), x.1.max(r)), (y.0.min(-r), y.1.max(r)));
    }
    let (pw, ph) = area.dim_in_pixel();
    let (pw, ph) = ((pw as f64 - PANEL_FRAME_PX).max(1.0), (ph as f64 - PANEL_FRAME_PX).max(1.0));
    let ((x0, x1), (y0, y1)) = equal_scales(x, y, pw, ph);
    let mut chart = chart(area, caption, 22, 70, x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    if let Some(r) = body {
        let ring = (0..=90).map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 90.0;
            (r * a.cos(), r * a.sin())
        });
        chart
            .draw_series(std::iter::once(Polygon::new(ring.collect::<Vec<_>>(), RGBColor(160, 160, 160).filled())))?
            .label("Moon");
    }
    for (k, s) in series.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        // Later series drawn thinner, so coincident trajectories stay visible.
        let width = 4u32.saturating_sub(k as u32 * 2).max(1);
        chart
            .draw_series(LineSeries::new(
                s.xyz[i].iter().zip(&s.xyz[j]).map(|(a, b)| (*a, *b)),
                color.stroke_width(width),
            ))?
            .label(s.name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(width)));
        if let (Some(a), Some(b)) = (s.xyz[i].first(), s.xyz[j].first()) {
            chart.draw_series(std::iter::once(Circle::new((*a, *b), 5, color.filled())))?;
        }
    }
    legend(&mut chart)?;
    Ok(())
}

/// Moon-centred J2000 projections (km) of `absolute` and the LVLH relative trajectory (m) on one PNG.
pub fn orbit_figure(
    path: &Path,
    absolute: &[Series],
    lvlh: &Series,
    title: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = BitMapBackend::new(path, (1600, 1300)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(50);
    top.titled(title, ("sans-serif", 28))?;
    let panels = body.split_evenly((2, 2));
    let moon = Some(cislunar::constants::R_MOON / 1e3);
    projection(&panels[0], absolute, 0, 1, ("X (km)", "Y (km)"), "Moon-centred J2000, X-Y", moon)?;
    projection(&panels[1], absolute, 0, 2, ("X (km)", "Z (km)"), "Moon-centred J2000, X-Z", moon)?;
    projection(&panels[2], absolute, 1, 2, ("Y (km)", "Z (km)"), "Moon-centred J2000, Y-Z", moon)?;
    projection(
        &panels[3],
        std::slice::from_ref(lvlh),
        0,
        2,
        ("V-bar x (m)", "R-bar z (m)"),
        "Chaser in target LVLH (x-z)",
        None,
    )?;
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}
