//! Trajectories per phase group in LVLH (V-bar/R-bar and V-bar/H-bar) and MCI (x/y, x/z, y/z projections), on
//! equal axis scales (a 200 m circle is round), with the KOS and FAS circles where they are in range.

use super::data::{MissionReport, Trace};
use super::figure::{runs_text, samples, tick, Figure, PanelGeometry, FINAL_APPROACH, NOMINAL_POINTS, RUN_POINTS};
use super::ReportError;
use crate::plot::memory::{circle, decimate_stride, Area};
use crate::plot::{self, Line};

/// The phases of one trajectory figure pair and the paper figure it corresponds to.
struct Group {
    id: &'static str,
    phases: &'static [i32],
    title: &'static str,
    paper: &'static str,
}

const GROUPS: [Group; 3] = [
    Group {
        id: "fig7-far",
        phases: &[7, 8],
        title: "Far range HP0 → HP1 and the HP1 hold",
        paper: "paper §5.1.1, Figs. 6–7 (the HP1 arrival dispersion of Fig. 7a is where the runs end)",
    },
    Group { id: "fig9-close", phases: &[4], title: "Close range HP1 → HP2", paper: "paper §5.1.2, Fig. 9" },
    Group {
        id: "fig11-final",
        phases: FINAL_APPROACH,
        title: "Final approach: closing, HP3 hold, final translation (and CAM)",
        paper: "paper §5.1.3, Fig. 11",
    },
];

/// A circle is drawn when its diameter is at least this share of the data span (smaller would be a dot).
const CIRCLE_MIN_SHARE: f64 = 0.01;

/// Width of the y tick-label area of a trajectory panel, px.
const Y_LABELS_PX: u32 = 80;

/// The LVLH and the MCI figure of every phase group.
pub fn figures(r: &MissionReport) -> Result<Vec<Figure>, ReportError> {
    let mut out = Vec::new();
    for g in &GROUPS {
        out.push(lvlh(r, g)?);
        out.push(mci(r, g)?);
        if g.id == "fig7-far" {
            out.push(arrival(r)?);
        }
    }
    Ok(out)
}

/// LVLH position at the last far-range sample of `trace` (the HP1 arrival), if it flies far range.
fn hp1_arrival(trace: &Trace) -> Option<[f64; 3]> {
    let i = *samples(trace, &[7]).last()?;
    Some(trace.x_lvlh[i]).filter(|x| x.iter().all(|v| v.is_finite()))
}

/// The HP1 arrival points of every run, LVLH V-bar/R-bar and V-bar/H-bar (paper Fig. 7a's dispersion cloud).
fn arrival(r: &MissionReport) -> Result<Figure, ReportError> {
    let id = "fig7a-hp1-arrival";
    let runs: Vec<[f64; 3]> = r.runs.iter().filter_map(hp1_arrival).collect();
    let caption = format!(
        "Far-range arrival at HP1 (the last far-range sample) in LVLH, equal axis scales: {}; paper §5.1.1, \
         Fig. 7a (dispersion of the HP1 location).",
        match runs.len() {
            0 => "the nominal run; no Monte Carlo run".to_string(),
            n => format!("the nominal run and {}", runs_text(n)),
        }
    );
    let Some(nominal) = hp1_arrival(&r.nominal) else {
        return Ok(Figure::no_data(id, caption, "the nominal far-range arrival"));
    };
    let panels = [((0, 2), "V-bar x", "R-bar z"), ((0, 1), "V-bar x", "H-bar y")];
    let s = 1e-3;
    Figure::render(id, caption, (1500, 720), |root| {
        let mut out = Vec::new();
        for (area, ((i, j), xl, yl)) in root.split_evenly((1, 2)).iter().zip(panels) {
            let mut lines = vec![Line::markers("nominal", vec![(nominal[i] * s, nominal[j] * s)])];
            if !runs.is_empty() {
                let pts = runs.iter().map(|p| (p[i] * s, p[j] * s)).collect();
                lines.push(Line::markers(runs_text(runs.len()), pts));
            }
            let (xl, yl) = (format!("{xl}, km"), format!("{yl}, km"));
            out.push(equal_panel(area, &format!("HP1 arrival, {xl} / {yl}"), (&xl, &yl), &lines, 0)?);
        }
        Ok(out)
    })
}

/// `field` of the samples of `trace` in the group's phases.
fn pick(trace: &Trace, g: &Group, field: fn(&Trace) -> &[[f64; 3]]) -> Vec<[f64; 3]> {
    samples(trace, g.phases).into_iter().map(|i| field(trace)[i]).filter(|p| p.iter().all(|v| v.is_finite())).collect()
}

/// Projection on axes `i`, `j` of `path`, scaled by `s`, decimated to `max` points.
fn project(path: &[[f64; 3]], (i, j): (usize, usize), s: f64, max: usize) -> Vec<(f64, f64)> {
    decimate_stride(path, max).iter().map(|p| (p[i] * s, p[j] * s)).collect()
}

/// One equal-scale panel on `area`: `caption` above, axes labelled `labels`, background lines for `runs`.
fn equal_panel(
    area: &Area,
    caption: &str,
    labels: (&str, &str),
    lines: &[Line],
    runs: usize,
) -> Result<PanelGeometry, String> {
    let e = |e: plotters::drawing::DrawingAreaErrorKind<_>| e.to_string();
    let body = area.titled(caption, ("sans-serif", 18)).map_err(e)?;
    let px = plot::plain_chart(&body, Y_LABELS_PX, 0.0..1.0, 0.0..1.0)?.plotting_area().dim_in_pixel();
    let (x, y) = plot::axes(lines);
    let (x, y) = plot::equal_scales(x, y, px.0 as f64, px.1 as f64);
    let mut c = plot::plain_chart(&body, Y_LABELS_PX, x.0..x.1, y.0..y.1)?;
    c.configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(e)?;
    plot::draw(&mut c, lines)?;
    if runs > 0 {
        plot::background_label(&mut c, &runs_text(runs))?;
    }
    plot::legend_at(&mut c, plotters::chart::SeriesLabelPosition::UpperRight)?;
    Ok(PanelGeometry { x, y, px: c.plotting_area().dim_in_pixel() })
}

/// The caption's account of what is drawn.
fn drawn(runs: usize) -> String {
    match runs {
        0 => "the nominal run (bold); no Monte Carlo run".into(),
        n => format!("the nominal run (bold) and {} (thin grey)", runs_text(n)),
    }
}

/// V-bar/R-bar and V-bar/H-bar in LVLH, with the KOS and FAS circles where in range.
fn lvlh(r: &MissionReport, g: &Group) -> Result<Figure, ReportError> {
    let id = format!("{}-lvlh", g.id);
    let nominal = pick(&r.nominal, g, |t| &t.x_lvlh);
    let runs: Vec<_> = r.runs.iter().map(|t| pick(t, g, |t| &t.x_lvlh)).filter(|p| !p.is_empty()).collect();
    let caption = format!(
        "{} in the target's LVLH frame (§2.2), equal axis scales: {}; {}.",
        g.title,
        drawn(runs.len()),
        g.paper
    );
    if nominal.is_empty() {
        return Ok(Figure::no_data(id, caption, "the nominal LVLH position in these phases"));
    }
    let extent = nominal.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    let (s, unit) = if extent > 5e3 { (1e-3, "km") } else { (1.0, "m") };
    let panels = [((0, 2), "V-bar x", "R-bar z"), ((0, 1), "V-bar x", "H-bar y")];
    Figure::render(id, caption, (1500, 720), |root| {
        let mut out = Vec::new();
        for (area, (ax, xl, yl)) in root.split_evenly((1, 2)).iter().zip(panels) {
            let mut lines: Vec<Line> = runs.iter().map(|p| Line::background(project(p, ax, s, RUN_POINTS))).collect();
            let path = project(&nominal, ax, s, NOMINAL_POINTS);
            let ((x0, x1), (y0, y1)) = plot::axes(std::slice::from_ref(&Line::new("", path.clone())));
            let span = (x1 - x0).max(y1 - y0);
            lines.push(Line::new("nominal", path));
            for (name, radius) in [("KOS", r.kos_m), ("FAS", r.fas_m)] {
                if 2.0 * radius * s >= CIRCLE_MIN_SHARE * span {
                    lines.push(Line::new(format!("{name}, {radius} m"), circle(radius * s, 180)));
                }
            }
            let (xl, yl) = (format!("{xl}, {unit}"), format!("{yl}, {unit}"));
            out.push(equal_panel(area, &format!("LVLH {xl} / {yl}"), (&xl, &yl), &lines, runs.len())?);
        }
        Ok(out)
    })
}

/// Target and chaser in MCI, x/y, x/z and y/z projections in km, with the Moon's outline.
fn mci(r: &MissionReport, g: &Group) -> Result<Figure, ReportError> {
    let id = format!("{}-mci", g.id);
    let chaser = pick(&r.nominal, g, |t| &t.r_chaser);
    let target = pick(&r.nominal, g, |t| &t.r_target);
    let runs: Vec<_> = r.runs.iter().map(|t| pick(t, g, |t| &t.r_chaser)).filter(|p| !p.is_empty()).collect();
    let caption = format!(
        "{} in Moon-centred inertial axes (MCI), equal axis scales, chaser and target: {}; {}. Inside a few km \
         the two paths overlap at this scale: the LVLH figure resolves them.",
        g.title,
        drawn(runs.len()),
        g.paper
    );
    if chaser.is_empty() || target.is_empty() {
        return Ok(Figure::no_data(id, caption, "the nominal MCI position in these phases"));
    }
    let s = 1e-3;
    let moon = cislunar::constants::R_MOON * s;
    let panels = [((0, 1), "x", "y"), ((0, 2), "x", "z"), ((1, 2), "y", "z")];
    Figure::render(id, caption, (1800, 640), |root| {
        let mut out = Vec::new();
        for (area, (ax, xl, yl)) in root.split_evenly((1, 3)).iter().zip(panels) {
            let mut lines: Vec<Line> = runs.iter().map(|p| Line::background(project(p, ax, s, RUN_POINTS))).collect();
            lines.push(Line::new("chaser (nominal)", project(&chaser, ax, s, NOMINAL_POINTS)));
            lines.push(Line::new("target", project(&target, ax, s, NOMINAL_POINTS)));
            lines.push(Line::new(format!("Moon, {moon:.0} km"), circle(moon, 180)));
            let (xl, yl) = (format!("MCI {xl}, km"), format!("MCI {yl}, km"));
            out.push(equal_panel(area, &format!("{xl} / {yl}"), (&xl, &yl), &lines, runs.len())?);
        }
        Ok(out)
    })
}
