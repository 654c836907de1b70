//! PNG figures with plotters: the one palette, chart style, axis-bounds helper and line drawing of every harness
//! figure. Multi-panel charts of named lines are [`panels`] (mission design); the main job's orbit figure is
//! [`orbit`]; the campaign figures (`campaign::figures`) build on [`chart`], [`draw`] and [`legend`]; the mission
//! report's figures are drawn in memory ([`memory`]).

pub mod memory;
pub mod orbit;
pub mod panels;

pub use orbit::{orbit_figure, Series};
pub use panels::{histogram_line, panels};

use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

/// What a figure function returns (plotters' own errors are turned into text: they are not `Send`).
pub type Res = Result<(), Box<dyn std::error::Error + Send + Sync>>;

/// Line colours, in order of the labelled lines of a chart.
pub const COLORS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

/// Colour of unlabelled background lines (e.g. every Monte Carlo run behind the mean).
const GREY: RGBColor = RGBColor(190, 190, 190);

/// Pixels of the x-axis label area (below a chart).
const X_LABEL_AREA: u32 = 40;

/// Smallest and largest finite value, widened by 5 % of the span (at least 1e-9) on each side.
pub fn bounds<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    let (lo, hi) = values
        .into_iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
    let pad = ((hi - lo) * 0.05).max(1e-9);
    (lo - pad, hi + pad)
}

/// Ranges `x` and `y` widened about their centres to the same data units per pixel on a `w` × `h` px plot area.
pub fn equal_scales(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let s = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let (cx, cy) = ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0);
    ((cx - s * w / 2.0, cx + s * w / 2.0), (cy - s * h / 2.0, cy + s * h / 2.0))
}

/// How a [`Line`] is drawn.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Style {
    /// A labelled polyline in the next palette colour.
    Polyline,
    /// Consecutive point pairs as separate segments (arrows without heads), labelled.
    Segments,
    /// Dots, labelled.
    Markers,
    /// A thin grey unlabelled polyline behind the others.
    Background,
}

/// A named set of points.
#[derive(Clone, Debug)]
pub struct Line {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

impl Line {
    /// A labelled polyline.
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Polyline }
    }
    /// Labelled segments between consecutive point pairs.
    pub fn segments(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Segments }
    }
    /// Labelled dots.
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, style: Style::Markers }
    }
    /// An unlabelled grey background line.
    pub fn background(points: Vec<(f64, f64)>) -> Self {
        Self { name: String::new(), points, style: Style::Background }
    }
}

/// The chart [`chart`] builds on axes given as `X` × `Y` (ranges, log-scale ranges, …).
pub type Chart<'a, DB, X, Y> =
    ChartContext<'a, DB, Cartesian2d<<X as AsRangedCoord>::CoordDescType, <Y as AsRangedCoord>::CoordDescType>>;

/// The harness chart layout on `area`: 12 px margin, the x-label area, `y_label_area` px for the y tick labels.
fn builder<'a, 'b, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    y_label_area: u32,
) -> ChartBuilder<'a, 'b, DB> {
    let mut b = ChartBuilder::on(area);
    b.margin(12).x_label_area_size(X_LABEL_AREA).y_label_area_size(y_label_area);
    b
}

/// A chart with the harness style (sans-serif caption of `caption_px`, 12 px margin) on `area`, axes `x` × `y`,
/// `y_label_area` px for the y tick labels.
pub fn chart<'a, DB, X, Y>(
    area: &'a DrawingArea<DB, Shift>,
    caption: &str,
    caption_px: u32,
    y_label_area: u32,
    x: X,
    y: Y,
) -> Result<Chart<'a, DB, X, Y>, String>
where
    DB: DrawingBackend + 'a,
    X: AsRangedCoord,
    Y: AsRangedCoord,
{
    builder(area, y_label_area)
        .caption(caption, ("sans-serif", caption_px))
        .build_cartesian_2d(x, y)
        .map_err(|e| e.to_string())
}

/// [`chart`] without a caption: its plot area depends only on `area` and `y_label_area`, so a first chart can
/// measure it before the axis ranges are chosen (equal scales on the real one).
pub fn plain_chart<'a, DB, X, Y>(
    area: &'a DrawingArea<DB, Shift>,
    y_label_area: u32,
    x: X,
    y: Y,
) -> Result<Chart<'a, DB, X, Y>, String>
where
    DB: DrawingBackend + 'a,
    X: AsRangedCoord,
    Y: AsRangedCoord,
{
    builder(area, y_label_area).build_cartesian_2d(x, y).map_err(|e| e.to_string())
}

/// Draws `lines` on `chart`: background lines first, then the others in palette order (2 px).
pub fn draw<DB, X, Y>(chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>, lines: &[Line]) -> Result<(), String>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    for l in lines.iter().filter(|l| l.style == Style::Background) {
        chart.draw_series(LineSeries::new(l.points.iter().copied(), GREY.stroke_width(1))).map_err(e)?;
    }
    for (k, l) in lines.iter().filter(|l| l.style != Style::Background).enumerate() {
        let c = COLORS[k % COLORS.len()];
        let drawn = match l.style {
            Style::Segments => chart
                .draw_series(
                    l.points
                        .chunks(2)
                        .filter(|p| p.len() == 2)
                        .map(|p| PathElement::new(vec![p[0], p[1]], c.stroke_width(2))),
                )
                .map_err(e)?,
            Style::Markers => chart.draw_series(l.points.iter().map(|p| Circle::new(*p, 2, c.filled()))).map_err(e)?,
            Style::Polyline | Style::Background => {
                chart.draw_series(LineSeries::new(l.points.iter().copied(), c.stroke_width(2))).map_err(e)?
            }
        };
        let drawn = drawn.label(l.name.as_str());
        if l.style == Style::Markers {
            drawn.legend(move |(x, y)| Circle::new((x + 10, y), 5, c.filled()));
        } else {
            drawn.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
    }
    Ok(())
}

/// The legend box of the labelled series.
pub fn legend<'a, DB, X, Y>(chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    legend_at(chart, SeriesLabelPosition::MiddleRight)
}

/// The legend box of the labelled series at `position`.
pub fn legend_at<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_series_labels()
        .position(position)
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()
        .map_err(|e| e.to_string())
}

/// A legend entry, a thin grey line, for the unlabelled background lines (e.g. "12 Monte Carlo runs").
pub fn background_label<DB, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    label: &str,
) -> Result<(), String>
where
    DB: DrawingBackend,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
        .map_err(|e| e.to_string())?
        .label(label)
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY.stroke_width(1)));
    Ok(())
}

/// The x and y [`bounds`] of every point of `lines`.
pub fn axes(lines: &[Line]) -> ((f64, f64), (f64, f64)) {
    let pts = || lines.iter().flat_map(|l| l.points.iter());
    (bounds(pts().map(|p| &p.0)), bounds(pts().map(|p| &p.1)))
}
