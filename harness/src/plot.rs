//! PNG figures with plotters.

use plotters::prelude::*;
use std::path::Path;

/// A named 3-D trajectory, one Vec per axis.
pub struct Series<'a> {
    pub name: &'a str,
    pub xyz: &'a [Vec<f64>; 3],
}

impl<'a> Series<'a> {
    pub fn new(name: &'a str, xyz: &'a [Vec<f64>; 3]) -> Self {
        Self { name, xyz }
    }
}

const COLORS: [RGBColor; 4] =
    [RGBColor(31, 119, 180), RGBColor(214, 39, 40), RGBColor(44, 160, 44), RGBColor(148, 103, 189)];

fn range_of<'a>(values: impl Iterator<Item = &'a f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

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
    let (mut x0, mut x1) = range_of(series.iter().flat_map(|s| s.xyz[i].iter()));
    let (mut y0, mut y1) = range_of(series.iter().flat_map(|s| s.xyz[j].iter()));
    if let Some(r) = body {
        (x0, x1, y0, y1) = (x0.min(-r), x1.max(r), y0.min(-r), y1.max(r));
    }
    // Equal scales: the same data units per pixel on both axes of the plotting area.
    let (pw, ph) = area.dim_in_pixel();
    let (pw, ph) = ((pw as f64 - 94.0).max(1.0), (ph as f64 - 94.0).max(1.0));
    let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
    let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
    let (hx, hy) = (scale * pw / 2.0, scale * ph / 2.0);
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(cx - hx..cx + hx, cy - hy..cy + hy)?;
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
    chart.configure_series_labels().border_style(BLACK).background_style(WHITE.mix(0.8)).draw()?;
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
