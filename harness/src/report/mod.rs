//! The self-contained mission report, `report.html` (issue 10 item 3): the phase timeline, ΔV and TOF per phase
//! against paper Tables 1–2, the trajectories per phase in LVLH and MCI (Figs. 6–7, 9, 11), range and speed
//! (Fig. 12), relative attitude and rate (Fig. 13), the navigation error and NEES per estimator, the exchanged
//! angular momentum, the docking errors against their tolerances and the wall time.
//!
//! Every figure is drawn in memory with plotters and embedded as a PNG `data:` URL; the page refers to nothing
//! outside itself. Long traces are decimated for drawing only: each time series keeps the lowest and highest
//! value of each of [`figure::NOMINAL_POINTS`] / 2 buckets (spikes survive), each path every k-th point; Monte
//! Carlo runs get [`figure::RUN_POINTS`].

mod bars;
pub mod data;
mod error;
pub mod figure;
mod html;
mod series;
mod trajectory;

pub use data::{Event, Limit, MissionReport, NavTrace, PhaseRow, Trace};
pub use error::ReportError;
pub use figure::{Content, Figure, PanelGeometry};
pub use series::H_LIMIT_NMS;

use std::path::{Path, PathBuf};

/// File name of the report in the run directory.
pub const REPORT_FILE: &str = "report.html";

/// Checks that every series of `trace` (called `name`) has one sample per time point and that time is finite
/// and strictly increasing.
fn check_trace(name: &str, t: &Trace) -> Result<(), ReportError> {
    let n = t.t.len();
    let lens = [
        ("phase", t.phase.len()),
        ("x_lvlh", t.x_lvlh.len()),
        ("v_lvlh", t.v_lvlh.len()),
        ("r_target", t.r_target.len()),
        ("r_chaser", t.r_chaser.len()),
        ("port_range", t.port_range.len()),
        ("port_speed", t.port_speed.len()),
        ("dq_deg", t.dq_deg.len()),
        ("dw", t.dw.len()),
        ("h_exchanged", t.h_exchanged.len()),
        ("dv_total", t.dv_total.len()),
    ];
    check_lengths(name, n, &lens)?;
    check_time(name, &t.t)
}

/// Every `(field, len)` of `lens` has `n` samples.
fn check_lengths(name: &str, n: usize, lens: &[(&'static str, usize)]) -> Result<(), ReportError> {
    match lens.iter().find(|(_, len)| *len != n) {
        Some((field, len)) => Err(ReportError::Length { trace: name.into(), field, len: *len, expected: n }),
        None => Ok(()),
    }
}

/// `t` is finite and strictly increasing.
fn check_time(name: &str, t: &[f64]) -> Result<(), ReportError> {
    let bad =
        t.iter().position(|v| !v.is_finite()).or_else(|| t.windows(2).position(|w| !(w[1] > w[0])).map(|i| i + 1));
    match bad {
        Some(index) => Err(ReportError::Time { trace: name.into(), index }),
        None => Ok(()),
    }
}

/// Checks every trace of `r`.
pub fn validate(r: &MissionReport) -> Result<(), ReportError> {
    check_trace("nominal", &r.nominal)?;
    for (k, t) in r.runs.iter().enumerate() {
        check_trace(&format!("runs[{k}]"), t)?;
    }
    for n in &r.nav {
        let name = format!("nav[{}]", n.name);
        let lens = [
            ("pos_err", n.pos_err.len()),
            ("pos_3sigma", n.pos_3sigma.len()),
            ("vel_err", n.vel_err.len()),
            ("vel_3sigma", n.vel_3sigma.len()),
            ("nees", n.nees.len()),
        ];
        check_lengths(&name, n.t.len(), &lens)?;
        check_time(&name, &n.t)?;
    }
    Ok(())
}

/// Every figure of the report, in page order, after [`validate`].
pub fn figures(r: &MissionReport) -> Result<Vec<Figure>, ReportError> {
    validate(r)?;
    let mut out = vec![bars::timeline(r)?];
    out.extend(trajectory::figures(r)?);
    out.extend(series::figures(r)?);
    out.push(bars::docking(r)?);
    Ok(out)
}

/// Writes `dir/report.html` (creating `dir`) and returns its path.
pub fn write_html(dir: &Path, r: &MissionReport) -> Result<PathBuf, ReportError> {
    let page = html::page(r, &figures(r)?);
    let path = dir.join(REPORT_FILE);
    std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(&path, page))
        .map_err(|source| ReportError::Io { path: path.clone(), source })?;
    Ok(path)
}
