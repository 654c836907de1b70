//! `harness design close-range`: paper §5.1.2, Fig. 9, Table 1 — the two-impulse FER4BP transfer from HP1
//! (100 km, centre direction, −V-bar side) to HP2 (1 km, unstable direction, side that drifts away) with a
//! 20 h TOF, HP2 reached at aposelene; HP1 is the state of the centre plane closest to −V-bar. Reports the ΔV
//! next to the paper's 2.78 m/s and the R-bar overshoot.

use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::holding::{drift, place, Direction, HoldingPoint, KOS};
use cislunar::targeting::{self, two_impulse, Transfer};
use cislunar::transition::Config;
use nalgebra::Vector6;
use std::path::Path;

/// The planned close-range transfer.
pub struct Plan {
    pub t1: f64,
    pub t2: f64,
    pub target1: Vector6<f64>,
    pub hp1: HoldingPoint,
    pub hp2: HoldingPoint,
    pub transfer: Transfer,
    /// Free drift from HP2 over one revolution: (min, final) distance, m.
    pub hp2_drift: (f64, f64),
}

/// Sampling step of the safety checks, s: at ~1.4 m/s past a 1 km sphere a 30 s step misses the true minimum
/// distance by < 0.2 m.
pub const SAFETY_DT: f64 = 30.0;

/// Plans HP1 → HP2 with `tof` seconds, HP2 at the apolune after revolution `rev`.
///
/// HP2 is on the unstable direction, on a side whose free drift over one revolution stays outside the KOS. In the
/// linear regime both sides drift away alike (the free drift is odd in the offset), so that criterion alone does
/// not pick a side; the paper also asks that a missed braking burn at HP2 drifts away without getting closer
/// (§5.1.2). Each admissible side is therefore targeted and the one whose missed-burn arc keeps the larger
/// minimum distance over one revolution after the HP2 epoch is taken.
pub fn plan(target: &Target, rev: f64, tof: f64) -> Result<Plan, Error> {
    let et2 = target.apolune(rev)?;
    let et1 = et2 - tof;
    let m = target.relative();
    let ls2 = target.spectrum(et2)?;
    let hp1 = place(&target.spectrum(et1)?, Direction::Centre, 100e3, 1.0)?;
    let (t1, t2) = (target.t(et1), target.t(et2));
    let target1 = target.traj.state_at(et1)?;
    let target2 = target.traj.state_at(et2)?;
    let mut best: Option<(Plan, f64)> = None;
    let mut rejected = Vec::new();
    for side in [1.0, -1.0] {
        let hp2 = place(&ls2, Direction::Unstable, KOS, side)?;
        let (dmin, dfin, _) = drift(&m, t2, &target2, &hp2.rel(), target.period, SAFETY_DT)?;
        if dmin < KOS * 0.999 {
            rejected.push(format!("side {side}: free drift reaches {dmin:.1} m"));
            continue;
        }
        let transfer = two_impulse(&m, t1, &target1, &hp1.rel(), t2, &hp2.rel(), 1e-3)?;
        let p = Plan { t1, t2, target1, hp1, hp2, transfer, hp2_drift: (dmin, dfin) };
        let missed = arc_lvlh(target, &p, t2 + target.period, SAFETY_DT)?;
        let mb_min = missed.iter().filter(|q| q.0 >= t2).map(|q| q.1.norm()).fold(f64::INFINITY, f64::min);
        if best.as_ref().is_none_or(|b| mb_min > b.1) {
            best = Some((p, mb_min));
        }
    }
    best.map(|b| b.0).ok_or_else(|| format!("no HP2 side drifts away from the KOS: {}", rejected.join("; ")).into())
}

/// Relative path (FMU time, LVLH position m) after the first burn of `plan`, from t1 to `t_end`, every `dt`.
pub fn arc_lvlh(
    target: &Target,
    plan: &Plan,
    t_end: f64,
    dt: f64,
) -> Result<Vec<(f64, nalgebra::Vector3<f64>)>, Error> {
    let m = target.relative();
    let mut rel = plan.hp1.rel();
    for i in 0..3 {
        rel[3 + i] += plan.transfer.dv1[i];
    }
    let mut y = targeting::pack(&plan.target1, &rel);
    let mut t = plan.t1;
    let p = &target.traj.plant;
    let mut out = Vec::new();
    loop {
        let r = y.fixed_rows::<3>(0).into_owned();
        let l = cislunar::frames::Lvlh::new(
            &r,
            &y.fixed_rows::<3>(3).into_owned(),
            &p.acceleration(&r, &p.target, &p.bodies(t)),
        );
        out.push((t, l.c * y.fixed_rows::<3>(6)));
        if t >= t_end {
            break;
        }
        let t1 = (t + dt).min(t_end);
        y = targeting::propagate(&m, t, &y, t1)?;
        t = t1;
    }
    Ok(out)
}

/// Key numbers.
#[derive(Debug, Clone, serde::Serialize)]
pub struct CloseRangeSummary {
    pub tof_h: f64,
    pub transfer: Transfer,
    pub paper_dv_mps: f64,
    /// Largest excursion along −R-bar (away from the Moon) and along +R-bar on the arc, km.
    pub overshoot_minus_rbar_km: f64,
    pub max_plus_rbar_km: f64,
    pub hp1_lvlh_km: [f64; 3],
    pub hp2_lvlh_m: [f64; 3],
}

/// Runs the subcommand.
pub fn run(transition: &Config, tof_h: f64, runs: &Path, name: &str) -> Result<CloseRangeSummary, Error> {
    let dir = out_dir(runs, name)?;
    let target = Target::build(transition)?;
    let tof = tof_h * 3600.0;
    let plan = plan(&target, 2.0, tof)?;
    let path = arc_lvlh(&target, &plan, plan.t2, 600.0)?;
    let mut w = CsvWriter::create(&dir.join("arc.csv"), &["t_h", "x_vbar_m", "y_hbar_m", "z_rbar_m"])?;
    for (t, x) in &path {
        w.row(&[(t - plan.t1) / 3600.0, x[0], x[1], x[2]])?;
    }
    w.finish()?;
    let zmin = path.iter().map(|p| p.1[2]).fold(f64::INFINITY, f64::min);
    let zmax = path.iter().map(|p| p.1[2]).fold(f64::NEG_INFINITY, f64::max);
    let (first, last) = (path[0].1, path[path.len() - 1].1);
    let km = |i: usize, j: usize| path.iter().map(|p| (p.1[i] / 1e3, p.1[j] / 1e3)).collect::<Vec<_>>();
    plot::panels(
        &dir.join("close_range.png"),
        &format!(
            "Close range HP1 (100 km) -> HP2 (1 km), TOF {tof_h} h, ΔV {:.3} m/s (paper: 2.78)",
            plan.transfer.dv_total
        ),
        &[
            (
                "LVLH V-bar / R-bar",
                "x V-bar (km)",
                "z R-bar (km)",
                vec![Line::new("impulsive arc", km(0, 2)), Line::markers("HP2", vec![(last[0] / 1e3, last[2] / 1e3)])],
                true,
            ),
            ("LVLH V-bar / H-bar", "x V-bar (km)", "y H-bar (km)", vec![Line::new("impulsive arc", km(0, 1))], true),
        ],
    )?;
    let s = CloseRangeSummary {
        tof_h,
        transfer: plan.transfer,
        paper_dv_mps: 2.78,
        overshoot_minus_rbar_km: (-zmin / 1e3).max(0.0),
        max_plus_rbar_km: (zmax / 1e3).max(0.0),
        hp1_lvlh_km: (first / 1e3).into(),
        hp2_lvlh_m: last.into(),
    };
    write_summary(&dir, &s)?;
    Ok(s)
}
