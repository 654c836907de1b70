//! A report figure (PNG bytes or "no data", its id and caption) and what the figure modules share: phase names
//! and colours, time units, and picking a trace's samples.

use super::data::Trace;
use crate::plot::memory::{self, Area};
use plotters::style::RGBColor;

/// The plotted ranges of one panel and the size of its plot area, px.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelGeometry {
    /// Horizontal axis range, in the panel's unit.
    pub x: (f64, f64),
    /// Vertical axis range, in the panel's unit.
    pub y: (f64, f64),
    /// Plot area (inside the axes), px, as plotters laid it out.
    pub px: (u32, u32),
}

impl PanelGeometry {
    /// Data units per pixel along x and along y.
    pub fn units_per_px(&self) -> (f64, f64) {
        ((self.x.1 - self.x.0) / self.px.0 as f64, (self.y.1 - self.y.0) / self.px.1 as f64)
    }
}

/// What a figure shows.
#[derive(Clone, Debug)]
pub enum Content {
    /// An embedded PNG of `width` × `height` px.
    Png { bytes: Vec<u8>, width: u32, height: u32 },
    /// No finite sample to draw; the text says which.
    NoData(String),
}

/// One figure of the report.
#[derive(Clone, Debug)]
pub struct Figure {
    /// HTML id, e.g. `fig12-range`.
    pub id: String,
    /// Caption naming the paper figure or section it corresponds to.
    pub caption: String,
    pub content: Content,
    /// The equal-scale panels of a trajectory figure (empty for other figures).
    pub panels: Vec<PanelGeometry>,
}

impl Figure {
    /// A figure drawn by `draw` on a `size` px bitmap; `draw` returns the equal-scale panel geometries.
    pub fn render(
        id: impl Into<String>,
        caption: impl Into<String>,
        size: (u32, u32),
        draw: impl FnOnce(&Area) -> Result<Vec<PanelGeometry>, String>,
    ) -> Result<Self, super::ReportError> {
        let id = id.into();
        match memory::png(size, draw) {
            Ok((bytes, panels)) => Ok(Self {
                id,
                caption: caption.into(),
                content: Content::Png { bytes, width: size.0, height: size.1 },
                panels,
            }),
            Err(reason) => Err(super::ReportError::Figure { id, reason }),
        }
    }

    /// A figure with nothing to draw: `what` has no finite sample.
    pub fn no_data(id: impl Into<String>, caption: impl Into<String>, what: &str) -> Self {
        Self {
            id: id.into(),
            caption: caption.into(),
            content: Content::NoData(format!("no data: {what} has no finite sample")),
            panels: Vec::new(),
        }
    }
}

/// Points of the nominal trace drawn at most (min/max decimation for time series, a stride for paths).
pub const NOMINAL_POINTS: usize = 4000;
/// Points of each Monte Carlo run drawn at most.
pub const RUN_POINTS: usize = 800;

/// Phases of the final approach (§5.1.3): closing, HP3 hold, final translation, CAM and retreat, safe hold, done.
pub const FINAL_APPROACH: &[i32] = &[2, 6, 3, 5, 9, 0];

/// Guidance phase name of id `p` (the ids of [`Trace::phase`]).
pub fn phase_name(p: i32) -> String {
    match p {
        7 => "far range".into(),
        8 => "HP1 hold".into(),
        4 => "close range".into(),
        2 => "closing".into(),
        6 => "HP3 hold".into(),
        3 => "final translation".into(),
        5 => "CAM".into(),
        9 => "safe hold".into(),
        0 => "done".into(),
        _ => format!("phase {p}"),
    }
}

/// Colour of phase `p` in the timeline.
pub fn phase_color(p: i32) -> RGBColor {
    match p {
        7 => RGBColor(31, 119, 180),
        8 => RGBColor(174, 199, 232),
        4 => RGBColor(44, 160, 44),
        2 => RGBColor(255, 127, 14),
        6 => RGBColor(255, 187, 120),
        3 => RGBColor(214, 39, 40),
        5 => RGBColor(148, 103, 189),
        9 => RGBColor(197, 176, 213),
        0 => RGBColor(127, 127, 127),
        _ => RGBColor(0, 0, 0),
    }
}

/// Seconds per unit and the unit's name for a time axis spanning `span` s: s up to 2 h, h up to 2 days, then days.
pub fn time_unit(span: f64) -> (f64, &'static str) {
    if span <= 7200.0 {
        (1.0, "s")
    } else if span <= 2.0 * 86400.0 {
        (3600.0, "h")
    } else {
        (86400.0, "days")
    }
}

/// Indices of the samples of `trace` in one of `phases` (every sample when `phases` is empty).
pub fn samples(trace: &Trace, phases: &[i32]) -> Vec<usize> {
    (0..trace.t.len()).filter(|&i| phases.is_empty() || phases.contains(&trace.phase[i])).collect()
}

/// A tick label: scientific beyond 1e5 and below 1e-3, whole numbers from 100, else up to three decimals.
pub fn tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.0e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// Whether `points` holds a finite point.
pub fn any_finite(points: &[(f64, f64)]) -> bool {
    points.iter().any(|p| p.0.is_finite() && p.1.is_finite())
}

/// `n` runs as the legend and caption say it ("1 Monte Carlo run", "12 Monte Carlo runs").
pub fn runs_text(n: usize) -> String {
    format!("{n} Monte Carlo run{}", if n == 1 { "" } else { "s" })
}
