//! The mission's records as the report's data ([`crate::report`]): run 0 bold, the other runs thin, the estimators'
//! errors (run 0's, and the mean NEES over the runs on the times every run keeps), the phase events, ΔV and TOF
//! per phase next to paper Tables 1–2, and the criteria.

use super::judge::{self, RunResult};
use super::record::{Sample, NEES_DOF};
use super::{MissionSummary, RunRecord};
use crate::campaign::stats::nees_bounds;
use crate::report::{Event, Limit, MissionReport, NavTrace, PhaseRow, Trace};
use std::collections::BTreeMap;

/// Paper values per phase id: ΔV (m/s), TOF (s), and where they come from.
fn paper(phase: i32) -> (Option<f64>, Option<f64>, &'static str) {
    match phase {
        7 => (None, None, "Fig. 6 maps the far-range ΔV over the HP1 location and the TOF (no table value)"),
        4 => (Some(2.78), Some(20.0 * 3600.0), "Table 1, impulsive"),
        1 => (Some(8.74), Some(10.0 * 3600.0), "Table 1, continuous"),
        2 => (Some(0.81), Some(3600.0), "Table 2, closing"),
        3 => (Some(0.16), Some(3600.0), "Table 2, final translation"),
        _ => (None, None, ""),
    }
}

/// The report's series of samples `s`. The exchanged angular momentum counts from the HP2 arrival (the final
/// approach, where §5.1.3 limits it to 100 N m s; the far- and close-range attitude hold is reported apart in
/// `summary.json`, `h_mission_nms`), NaN before.
/// Why phase `u`'s ΔV is more than 20 % above the paper's `paper`, from its first plan and the HP2 the chaser
/// reached (`hp2`, LVLH m).
fn explain(u: &judge::PhaseUse, paper: f64, hp2: [f64; 3]) -> String {
    let excess = 100.0 * (u.dv_mps / paper - 1.0);
    let plan = if (u.dv_mps - u.planned_dv_mps).abs() <= 0.1 * u.planned_dv_mps {
        format!(
            "the executed ΔV is within 10 % of the phase's first plan ({:.3} m/s), so the excess is in the plan, not in \
             the closed-loop corrections",
            u.planned_dv_mps
        )
    } else {
        format!(
            "closed-loop corrections on the estimates took the ΔV from the first plan's {:.3} m/s to {:.3} m/s",
            u.planned_dv_mps, u.dv_mps
        )
    };
    format!(
        "{excess:.0} % above the paper: {plan}; the closing starts from HP2 at LVLH ({:.0}, {:.0}, {:.0}) m on the \
         unstable direction (§5.1.2, `harness design mission`), and the energy-optimal guidance minimises ½∫uᵀu dt, \
         not ∫|a| dt",
        hp2[0], hp2[1], hp2[2]
    )
}

fn trace(s: &[Sample]) -> Trace {
    let h0 = s.iter().find(|x| judge::FINAL_APPROACH.contains(&x.phase)).map_or(f64::NAN, |x| x.h_exchanged);
    let mut started = false;
    let h = s
        .iter()
        .map(|x| {
            started |= judge::FINAL_APPROACH.contains(&x.phase);
            if started {
                x.h_exchanged - h0
            } else {
                f64::NAN
            }
        })
        .collect();
    Trace {
        t: s.iter().map(|x| x.t).collect(),
        phase: s.iter().map(|x| x.phase).collect(),
        x_lvlh: s.iter().map(|x| x.x_lvlh).collect(),
        v_lvlh: s.iter().map(|x| x.v_lvlh).collect(),
        r_target: s.iter().map(|x| x.r_target).collect(),
        r_chaser: s.iter().map(|x| x.r_chaser).collect(),
        port_range: s.iter().map(|x| x.port[0]).collect(),
        port_speed: s.iter().map(|x| x.port[1]).collect(),
        dq_deg: s.iter().map(|x| x.dq_deg).collect(),
        dw: s.iter().map(|x| x.dw).collect(),
        h_exchanged: h,
        dv_total: s.iter().map(|x| x.dv_total).collect(),
    }
}

/// Estimator `k`'s errors of run 0, with the NEES averaged over the runs at the times the kept samples share (run
/// 0 alone when there is one run).
fn nav_trace(records: &[RunRecord], k: usize, name: &str) -> NavTrace {
    let s = &records[0].samples;
    let mut sums: BTreeMap<u64, (f64, usize)> = BTreeMap::new();
    for r in records {
        for x in &r.samples {
            let n = x.nav[k].nees;
            if n.is_finite() {
                let e = sums.entry(x.t.to_bits()).or_insert((0.0, 0));
                e.0 += n;
                e.1 += 1;
            }
        }
    }
    let runs = records.len();
    // The mean over all runs where every run has a value; run 0's own value elsewhere (single run: the same).
    let nees = s
        .iter()
        .map(|x| match sums.get(&x.t.to_bits()) {
            Some(&(sum, n)) if runs > 1 && n == runs => sum / n as f64,
            _ if runs > 1 => f64::NAN,
            _ => x.nav[k].nees,
        })
        .collect();
    NavTrace {
        name: name.into(),
        t: s.iter().map(|x| x.t).collect(),
        pos_err: s.iter().map(|x| x.nav[k].pos_err).collect(),
        pos_3sigma: s.iter().map(|x| x.nav[k].pos_3sigma).collect(),
        vel_err: s.iter().map(|x| x.nav[k].vel_err).collect(),
        vel_3sigma: s.iter().map(|x| x.nav[k].vel_3sigma).collect(),
        nees,
        nees_dof: NEES_DOF[k],
        nees_bounds: nees_bounds(NEES_DOF[k] as f64, runs),
        runs,
    }
}

fn limit(name: &str, value: f64, limit: f64, unit: &str) -> Limit {
    Limit { name: name.into(), value, limit, unit: unit.into() }
}

/// The report of the mission's records.
pub fn of(records: &[RunRecord], summary: &MissionSummary, event_reason: impl Fn(i32) -> String) -> MissionReport {
    let first: &RunResult = &records[0].result;
    let phases = first
        .phases
        .iter()
        .map(|u| {
            let (dv, tof, source) = paper(u.phase);
            let hp2 = records[0].samples.iter().find(|x| x.phase == 2).map(|x| x.x_lvlh);
            let note = match (dv, hp2) {
                (Some(p), Some(x)) if u.dv_mps > 1.2 * p => format!("{source}; {}", explain(u, p, x)),
                _ => source.to_string(),
            };
            PhaseRow {
                name: judge::phase_name(u.phase).into(),
                dv_mps: u.dv_mps,
                tof_s: u.tof_s,
                paper_dv_mps: dv,
                paper_tof_s: tof,
                note,
            }
        })
        .collect();
    let worst = |f: &dyn Fn(&RunResult) -> f64| records.iter().map(|r| f(&r.result)).fold(f64::NEG_INFINITY, f64::max);
    // Docking errors exist only where there was contact (`End::is_contact`).
    let worst_contact = |f: &dyn Fn(&RunResult) -> f64| {
        records.iter().filter(|r| r.result.end.is_contact()).map(|r| f(&r.result)).fold(f64::NAN, f64::max)
    };
    let many = records.len() > 1;
    let tag = |s: &str| if many { format!("{s} (worst of {} runs)", records.len()) } else { s.to_string() };
    MissionReport {
        title: format!(
            "cislunar-gnc mission: HP0 → docking, {} run(s), seed {} — {} docked, {} docked out of tolerance, {} aborted",
            summary.runs, summary.seed, summary.docked, summary.docked_out_of_tolerance, summary.aborted
        ),
        nominal: trace(&records[0].samples),
        runs: records[1..].iter().map(|r| trace(&r.samples)).collect(),
        nav: vec![nav_trace(records, 0, "RadiometricNavigation"), nav_trace(records, 1, "VisionNavigation")],
        events: records[0]
            .events
            .iter()
            .map(|e| Event { t: e.t, from: e.from, to: e.to, reason: event_reason(e.reason) })
            .collect(),
        phases,
        docking: vec![
            limit(&tag("port-to-port position error"), worst_contact(&|r| r.dock_pos_m), judge::DOCK_POS_M, "m"),
            limit(&tag("port-to-port velocity error"), worst_contact(&|r| r.dock_vel_mps), judge::DOCK_VEL_MPS, "m/s"),
            limit(&tag("attitude error"), worst_contact(&|r| r.dock_att_deg), judge::DOCK_ATT_DEG, "deg"),
        ],
        criteria: vec![
            limit(&tag("max |v| inside the FAS"), worst(&|r| r.max_speed_in_fas_mps), judge::V_MAX_FAS_MPS, "m/s"),
            limit(&tag("exchanged angular momentum"), worst(&|r| r.h_exchanged_nms), judge::H_MAX_NMS, "N m s"),
            limit(
                &tag("depth inside the KOS before the final approach (KOS − closest approach)"),
                worst(&|r| cislunar::holding::KOS - r.min_range_before_final_m),
                0.0,
                "m",
            ),
        ],
        kos_m: cislunar::holding::KOS,
        fas_m: cislunar::holding::FAS,
        v_max_fas: judge::V_MAX_FAS_MPS,
        wall_s: summary.wall_s,
        sim_s: summary.simulated_s,
        summary: serde_json::to_value(summary).unwrap_or_default(),
    }
}
