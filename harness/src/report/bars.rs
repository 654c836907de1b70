//! Bar and strip figures: the phase timeline of every run, and the docking errors as shares of their tolerances.

use super::data::{Limit, MissionReport, Trace};
use super::figure::{phase_color, phase_name, runs_text, time_unit, Figure};
use super::ReportError;
use crate::plot;
use plotters::prelude::*;

/// Guidance phase ids in the order the mission flies them (§5.1): far range, HP1 hold, close range, closing,
/// HP3 hold, final translation, CAM, done.
const MISSION_ORDER: [i32; 8] = [7, 8, 4, 2, 6, 3, 5, 0];

/// Consecutive samples of `trace` in one phase: (phase, start s, end s).
fn segments(trace: &Trace) -> Vec<(i32, f64, f64)> {
    let mut out: Vec<(i32, f64, f64)> = Vec::new();
    for (t, p) in trace.t.iter().zip(&trace.phase) {
        match out.last_mut() {
            Some(last) if last.0 == *p => last.2 = *t,
            Some(last) => {
                last.2 = *t;
                out.push((*p, *t, *t));
            }
            None => out.push((*p, *t, *t)),
        }
    }
    out
}

/// The phase timeline: one strip per run (row 0 the nominal), coloured by guidance phase.
pub fn timeline(r: &MissionReport) -> Result<Figure, ReportError> {
    let rows: Vec<&Trace> = std::iter::once(&r.nominal).chain(&r.runs).collect();
    let caption = format!(
        "Phase timeline: the guidance phase against time, row 0 the nominal run{} (paper §5.1: HP0 → HP1 → HP2 → \
         HP3 → docking).",
        if r.runs.is_empty() {
            String::new()
        } else {
            format!(", rows 1–{} the {}", r.runs.len(), runs_text(r.runs.len()))
        }
    );
    if r.nominal.t.is_empty() {
        return Ok(Figure::no_data("fig-timeline", caption, "the nominal phase"));
    }
    let (t0, t1) = plot::bounds(rows.iter().flat_map(|t| t.t.first().into_iter().chain(t.t.last())));
    let (scale, unit) = time_unit(t1 - t0);
    // Legend in mission order (§5.1), then any other phase id.
    let order = |p: &i32| MISSION_ORDER.iter().position(|q| q == p).unwrap_or(MISSION_ORDER.len());
    let mut seen: Vec<i32> = rows.iter().flat_map(|t| t.phase.iter().copied()).collect();
    seen.sort_unstable_by_key(|p| (order(p), *p));
    seen.dedup();
    let height = 260 + 6 * rows.len().min(100) as u32;
    Figure::render("fig-timeline", caption, (1600, height), |root| {
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        let n = rows.len() as f64;
        let mut c = plot::chart(
            root,
            "Guidance phase per run",
            18,
            60,
            t0 / scale..t1 / scale + (t1 - t0) / scale * 0.25,
            n..-1.0,
        )?;
        c.configure_mesh()
            .x_desc(format!("time since the scenario epoch, {unit}"))
            .y_desc("run (0 = nominal)")
            .y_labels(rows.len() + 2)
            .y_label_formatter(&|v| {
                let k = v.round();
                if (v - k).abs() < 1e-6 && k >= 0.0 && k < n {
                    format!("{k:.0}")
                } else {
                    String::new()
                }
            })
            .draw()
            .map_err(e)?;
        for (k, tr) in rows.iter().enumerate() {
            let y = k as f64;
            let bars = segments(tr)
                .into_iter()
                .map(|(p, a, b)| Rectangle::new([(a / scale, y - 0.4), (b / scale, y + 0.4)], phase_color(p).filled()));
            c.draw_series(bars).map_err(e)?;
        }
        for p in seen {
            let color = phase_color(p);
            c.draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                .map_err(e)?
                .label(phase_name(p))
                .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], color.filled()));
        }
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.9))
            .draw()
            .map_err(e)?;
        Ok(Vec::new())
    })
}

/// Each docking error as a share of its tolerance (a bar past 1 is out of tolerance).
pub fn docking(r: &MissionReport) -> Result<Figure, ReportError> {
    let caption = "Docking errors of the nominal run as shares of their tolerances (paper §5.1.3; the table below \
                   gives the values): a bar past 1 is out of tolerance."
        .to_string();
    let finite: Vec<&Limit> = r.docking.iter().filter(|l| (l.value / l.limit).is_finite()).collect();
    if finite.is_empty() {
        return Ok(Figure::no_data("fig-docking", caption, "the docking error"));
    }
    let top = finite.iter().map(|l| (l.value / l.limit).abs()).fold(1.2f64, |m, v| m.max(v * 1.1));
    let n = r.docking.len() as f64;
    Figure::render("fig-docking", caption, (1000, 120 + 70 * r.docking.len() as u32), |root| {
        let e = |e: DrawingAreaErrorKind<_>| e.to_string();
        let mut c = plot::chart(root, "Docking error / tolerance", 18, 20, 0.0..top, n - 0.5..-0.5)?;
        c.configure_mesh().x_desc("error / tolerance (1)").y_labels(0).disable_y_mesh().draw().map_err(e)?;
        for (k, l) in r.docking.iter().enumerate() {
            let (y, share) = (k as f64, (l.value / l.limit).abs());
            let label = format!("{}: {:.4} of {} {}", l.name, l.value, l.limit, l.unit);
            if share.is_finite() {
                let color = if l.met() { plot::COLORS[2] } else { plot::COLORS[1] };
                c.draw_series(std::iter::once(Rectangle::new([(0.0, y - 0.3), (share, y + 0.3)], color.filled())))
                    .map_err(e)?;
            }
            let (text, at) = if share.is_finite() { (label, share) } else { (format!("{label} (no data)"), 0.0) };
            let at = (at + top * 0.01, y - 0.1);
            c.draw_series(std::iter::once(Text::new(text, at, ("sans-serif", 16)))).map_err(e)?;
        }
        c.draw_series(LineSeries::new([(1.0, n - 0.5), (1.0, -0.5)], BLACK.stroke_width(2))).map_err(e)?;
        Ok(Vec::new())
    })
}
