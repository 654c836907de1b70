//! The files of `harness campaign faults` in `runs/<name>/`: `cases.csv` (a row per case, with its reasons),
//! `summary.json`, `matrix.png` (the matrix: a row per fault kind, a cell per fault time and severity, green when
//! the case passes, red when it fails, CAM cells marked), `cases/<id>/trace.csv` and `events.csv` (the case's
//! samples from [`TRACE_BEFORE`] before its fault on, the mission's trace columns, and all its events), and the
//! printed summary.

use super::{FaultSummary, Res};
use crate::mission::RunRecord;
use plotters::prelude::*;
use std::path::Path;

#[derive(serde::Serialize)]
struct Row<'a> {
    id: &'a str,
    fault: &'a str,
    severity: &'a str,
    trigger: &'a str,
    fault_t_s: f64,
    pass: bool,
    docked: bool,
    end: String,
    cam_t_s: Option<f64>,
    cam_reason: Option<&'a str>,
    contact_outside_tolerance: bool,
    min_centre_range_m: f64,
    min_range_before_final_m: f64,
    max_speed_in_fas_mps: f64,
    final_range_m: f64,
    final_range_rate_mps: f64,
    final_speed_mps: f64,
    dock_pos_m: f64,
    branch_wall_s: f64,
    from_start_wall_s: Option<f64>,
    bit_identical: Option<bool>,
    reasons: &'a str,
}

/// A case's trace starts this long before its fault, s.
pub const TRACE_BEFORE: f64 = 600.0;

pub fn write(out: &Path, s: &FaultSummary, records: &[RunRecord]) -> Res<()> {
    for (r, rec) in s.results.iter().zip(records) {
        let dir = out.join("cases").join(&r.id);
        std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        crate::mission::outputs::write_trace(&dir, rec, r.fault_t_s - TRACE_BEFORE)?;
    }
    let path = out.join("cases.csv");
    let mut w = csv::Writer::from_path(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    for r in &s.results {
        let v = &r.verdict;
        w.serialize(Row {
            id: &r.id,
            fault: r.what,
            severity: &r.severity,
            trigger: &r.trigger,
            fault_t_s: r.fault_t_s,
            pass: v.pass,
            docked: v.docked,
            end: format!("{:?}", v.end),
            cam_t_s: v.cam_t_s,
            cam_reason: v.cam_reason.as_deref(),
            contact_outside_tolerance: v.contact_outside_tolerance,
            min_centre_range_m: v.min_centre_range_m,
            min_range_before_final_m: v.min_range_before_final_m,
            max_speed_in_fas_mps: v.max_speed_in_fas_mps,
            final_range_m: v.final_range_m,
            final_range_rate_mps: v.final_range_rate_mps,
            final_speed_mps: v.final_speed_mps,
            dock_pos_m: v.dock_pos_m,
            branch_wall_s: r.branch_wall_s,
            from_start_wall_s: r.from_start_wall_s,
            bit_identical: r.bit_identical,
            reasons: &v.reasons,
        })?;
    }
    w.flush()?;
    let json = serde_json::to_string_pretty(s)?;
    std::fs::write(out.join("summary.json"), json).map_err(|e| format!("{}: {e}", out.display()))?;
    matrix(&out.join("matrix.png"), s)?;
    Ok(())
}

/// The matrix figure.
fn matrix(path: &Path, s: &FaultSummary) -> Res<()> {
    let mut rows: Vec<&str> = Vec::new();
    for r in &s.results {
        if !rows.contains(&r.what) {
            rows.push(r.what);
        }
    }
    let cols = rows.iter().map(|w| s.results.iter().filter(|r| r.what == *w).count()).max().unwrap_or(1);
    let (label_w, cell_w, cell_h, top) = (330i32, 300i32, 64i32, 40i32);
    let size = ((label_w + cell_w * cols as i32 + 10) as u32, (top + cell_h * rows.len() as i32 + 10) as u32);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    let caption = format!(
        "Fault campaign, seed {}: {}/{} cases pass, {} CAMs, {} contacts outside the docking tolerance",
        s.seed, s.passed, s.cases, s.cams, s.contacts_outside_tolerance
    );
    root.draw(&Text::new(caption, (10, 10), ("sans-serif", 18)))?;
    for (i, what) in rows.iter().enumerate() {
        let y = top + cell_h * i as i32;
        root.draw(&Text::new(what.to_string(), (10, y + cell_h / 2 - 8), ("sans-serif", 15)))?;
        for (j, r) in s.results.iter().filter(|r| r.what == *what).enumerate() {
            let x = label_w + cell_w * j as i32;
            let colour = if r.verdict.pass { RGBColor(170, 220, 170) } else { RGBColor(240, 150, 150) };
            root.draw(&Rectangle::new([(x, y), (x + cell_w - 4, y + cell_h - 4)], colour.filled()))?;
            let docked = r.verdict.docked;
            let status = match (r.verdict.pass, r.verdict.cam_t_s, docked) {
                (true, Some(_), true) => "pass: CAM, then docked".to_string(),
                (true, Some(_), false) => "pass: CAM, ends safe".to_string(),
                (true, None, _) => "pass: docked".to_string(),
                (false, ..) => {
                    let first = r.verdict.reasons.split(';').next().unwrap_or_default();
                    format!("FAIL: {}", first.chars().take(36).collect::<String>())
                }
            };
            root.draw(&Text::new(r.severity.clone(), (x + 6, y + 6), ("sans-serif", 13)))?;
            root.draw(&Text::new(format!("at {}", r.trigger), (x + 6, y + 24), ("sans-serif", 13)))?;
            root.draw(&Text::new(status, (x + 6, y + 42), ("sans-serif", 13).into_font().style(FontStyle::Bold)))?;
        }
    }
    root.present()?;
    Ok(())
}

/// The printed summary.
pub fn text(out: &Path, s: &FaultSummary) -> String {
    let mut t = format!(
        "{} fault case(s) over the mission, seed {}: {} pass, {} with a CAM, {} contact(s) outside the docking \
         tolerance; nominal {}\n",
        s.cases, s.seed, s.passed, s.cams, s.contacts_outside_tolerance, s.nominal
    );
    for r in &s.results {
        let same = match r.bit_identical {
            Some(true) => ", = from t = 0",
            Some(false) => ", DIFFERS from t = 0",
            None => "",
        };
        let mark = if r.verdict.pass { "pass" } else { "FAIL" };
        t += &format!("  {mark} {:<32} at {:>9.0} s: {}{same}\n", r.id, r.fault_t_s, r.verdict.reasons);
    }
    t += &format!("branching: {:.1} s of runs", s.branched_cost_s);
    if let (Some(f), Some(x)) = (s.from_start_cost_s, s.speed_up) {
        t += &format!(" against {f:.1} s from t = 0: {x:.2}x");
    }
    t += &format!(" ({:.1} s wall on {} threads)\noutputs in {}\n", s.wall_s, s.threads, out.display());
    t
}
