//! The files of `harness run` and its printed summary.

use super::judge::{self, End, RunResult};
use super::{MissionSummary, RunRecord};
use crate::results::CsvWriter;
use std::path::Path;

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// Column names of `trace.csv`, in the order of [`trace_row`].
const TRACE: [&str; 43] = [
    "t_s",
    "phase",
    "status",
    "x_vbar_m",
    "y_hbar_m",
    "z_rbar_m",
    "vx_lvlh_mps",
    "vy_lvlh_mps",
    "vz_lvlh_mps",
    "target_x_mci_m",
    "target_y_mci_m",
    "target_z_mci_m",
    "chaser_x_mci_m",
    "chaser_y_mci_m",
    "chaser_z_mci_m",
    "port_range_m",
    "port_speed_mps",
    "dock_att_err_deg",
    "dq_x_deg",
    "dq_y_deg",
    "dq_z_deg",
    "dw_x_radps",
    "dw_y_radps",
    "dw_z_radps",
    "h_exchanged_nms",
    "dv_total_mps",
    "rad_pos_err_m",
    "rad_pos_3sigma_m",
    "rad_vel_err_mps",
    "rad_vel_3sigma_mps",
    "rad_nees",
    "vis_pos_err_m",
    "vis_pos_3sigma_m",
    "vis_vel_err_mps",
    "vis_vel_3sigma_mps",
    "vis_nees",
    "nav_used",
    "dv_count",
    "monitor_check",
    "rad_recoveries",
    "rad_burns_corrected",
    "vis_thrust_scale",
    "vis_thrust_scale_sigma",
];

fn trace_row(s: &super::record::Sample) -> Vec<f64> {
    let mut r = vec![s.t, s.phase as f64, s.status as f64];
    r.extend(s.x_lvlh);
    r.extend(s.v_lvlh);
    r.extend(s.r_target);
    r.extend(s.r_chaser);
    r.extend([s.port[0], s.port[1], s.port[2].to_degrees()]);
    r.extend(s.dq_deg);
    r.extend(s.dw);
    r.extend([s.h_exchanged, s.dv_total]);
    for n in s.nav {
        r.extend([n.pos_err, n.pos_3sigma, n.vel_err, n.vel_3sigma, n.nees]);
    }
    r.extend([s.nav_used, s.dv_count, s.monitor_check, s.rad_recoveries, s.rad_burns_corrected].map(f64::from));
    r.extend(s.vis_thrust_scale);
    r
}

/// Writes `trace.csv` and `events.csv` of `r` into `out`, the samples from time `from` (s) on.
pub fn write_trace(out: &Path, r: &RunRecord, from: f64) -> Res<()> {
    let mut w = CsvWriter::create(&out.join("trace.csv"), &TRACE)?;
    for s in r.samples.iter().filter(|s| s.t >= from) {
        w.row(&trace_row(s))?;
    }
    w.finish()?;
    let mut w = csv::Writer::from_path(out.join("events.csv"))?;
    w.write_record(["t_s", "from", "to", "reason", "x_est_mci_m", "xdot_est_mci_mps", "x_true_mci_m"])?;
    for e in &r.events {
        let v = |x: [f64; 3]| format!("{:?} {:?} {:?}", x[0], x[1], x[2]);
        w.write_record([
            format!("{:?}", e.t),
            judge::phase_name(e.from).into(),
            judge::phase_name(e.to).into(),
            event_reason(e.reason),
            v(e.x_est),
            v(e.xdot_est),
            v(e.x_true),
        ])?;
    }
    w.flush()?;
    Ok(())
}

/// Writes `trace.csv`, `events.csv` (run 0), `runs.csv`, `summary.json` and `report.html`.
pub fn write(out: &Path, records: &[RunRecord], summary: &MissionSummary) -> Res<()> {
    write_trace(out, &records[0], f64::NEG_INFINITY)?;
    let mut w = csv::Writer::from_path(out.join("runs.csv"))?;
    w.write_record([
        "run",
        "end",
        "dock_pos_m",
        "dock_vel_mps",
        "dock_att_deg",
        "max_speed_in_fas_mps",
        "h_exchanged_nms",
        "min_range_before_final_m",
        "dv_total_mps",
        "t_end_s",
        "wall_s",
        "reasons",
    ])?;
    for RunRecord { result: r, .. } in records {
        w.write_record([
            r.run.to_string(),
            format!("{:?}", r.end),
            format!("{:?}", r.dock_pos_m),
            format!("{:?}", r.dock_vel_mps),
            format!("{:?}", r.dock_att_deg),
            format!("{:?}", r.max_speed_in_fas_mps),
            format!("{:?}", r.h_exchanged_nms),
            format!("{:?}", r.min_range_before_final_m),
            format!("{:?}", r.dv_total_mps),
            format!("{:?}", r.t_end_s),
            format!("{:.3}", r.wall_s),
            r.reasons.clone(),
        ])?;
    }
    w.flush()?;
    let json = serde_json::json!({ "summary": summary, "runs": records.iter().map(|r| &r.result).collect::<Vec<_>>() });
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&json)?)?;
    crate::report::write_html(out, &super::report::of(records, summary, event_reason))?;
    Ok(())
}

/// Text of a guidance `event.reason` code (fmus/guidance/readme.md §Events).
pub fn event_reason(code: i32) -> String {
    match code {
        1 => "TOF elapsed".into(),
        2 => "precise relative estimate (HP3 hold ends)".into(),
        3 => "collision-avoidance manoeuvre".into(),
        4 => "HP3 hold timeout".into(),
        5 => "sequence done".into(),
        6 => "retreat over: safe hold reached".into(),
        7 => "retry of the final translation".into(),
        8 => "retry budget exhausted (safe hold kept)".into(),
        9 => "docking gate: estimate cannot meet the tolerance (CAM)".into(),
        10 => "safety monitor on the estimate (CAM)".into(),
        c => format!("reason {c}"),
    }
}

/// The printed summary.
pub fn text(out: &Path, first: &RunResult, s: &MissionSummary) -> String {
    let mut t = format!(
        "{} run(s), seed {}: {} docked, {} docked out of tolerance, {} aborted ({:.1} % success) in {:.1} s wall on {} \
         threads ({:.0}x real time)\n",
        s.runs,
        s.seed,
        s.docked,
        s.docked_out_of_tolerance,
        s.aborted,
        100.0 * s.success_rate,
        s.wall_s,
        s.threads,
        s.speed_up_over_real_time
    );
    t += &format!(
        "  run {}: {:?} at t = {:.0} s ({:.2} d)\n",
        first.run,
        first.end,
        first.t_end_s,
        first.t_end_s / 86_400.0
    );
    for u in &first.phases {
        t += &format!(
            "    {:<36} ΔV {:>9.4} m/s  TOF {:>8.2} h\n",
            judge::phase_name(u.phase),
            u.dv_mps,
            u.tof_s / 3600.0
        );
    }
    t += &format!(
        "    docking errors {:.4} m, {:.5} m/s, {:.4} deg; max |v| in FAS {:.4} m/s; h {:.2} N m s; closest before the \
         final approach {:.1} m\n",
        first.dock_pos_m,
        first.dock_vel_mps,
        first.dock_att_deg,
        first.max_speed_in_fas_mps,
        first.h_exchanged_nms,
        first.min_range_before_final_m
    );
    if first.end != End::Docked {
        t += &format!("    {}\n", first.reasons);
    }
    for (run, why) in s.not_docked.iter().take(10) {
        t += &format!("  run {run} did not dock: {why}\n");
    }
    t += &format!("  wrote {}/{{report.html, summary.json, trace.csv, events.csv, runs.csv}}", out.display());
    t
}
