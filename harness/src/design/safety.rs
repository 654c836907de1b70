//! `harness design safety`: paper §5.1.2, Fig. 8 — passive safety in FER4BP over one orbital period:
//! (a) the chaser left at HP2 with no departure burn; (b) the HP1 → HP2 arc with the braking burn at HP2
//! missed. Reports the minimum distance (KOS 1 km) and the drift after one period next to the paper's
//! "~10 km per 7 d" (an order of magnitude, docs/conventions.md §Paper readings).

use super::close_range::{arc_lvlh, plan, SAFETY_DT};
use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::holding::KOS;
use cislunar::transition::Config;
use std::path::Path;

/// Key numbers.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SafetySummary {
    pub kos_m: f64,
    pub hp2_min_distance_m: f64,
    pub hp2_distance_after_one_period_m: f64,
    pub missed_burn_min_distance_m: f64,
    pub missed_burn_distance_after_one_period_m: f64,
    pub kos_entered: bool,
    pub period_days: f64,
}

/// Runs the subcommand.
pub fn run(transition: &Config, tof_h: f64, runs: &Path, name: &str) -> Result<SafetySummary, Error> {
    let dir = out_dir(runs, name)?;
    let target = Target::build(transition)?;
    let plan = plan(&target, 2.0, tof_h * 3600.0)?;
    // (a) free drift from HP2.
    let m = target.relative();
    let t2 = plan.t2;
    let tgt2 = target.traj.state_at(t2 + target.traj.plant.epoch)?;
    let (_, _, drift) = cislunar::holding::drift(&m, t2, &tgt2, &plan.hp2.rel(), target.period, SAFETY_DT)?;
    let hp2_min = drift.iter().map(|p| p.1.fixed_rows::<3>(0).norm()).fold(f64::INFINITY, f64::min);
    let hp2_fin = drift[drift.len() - 1].1.fixed_rows::<3>(0).norm();
    // (b) missed braking burn: continue the transfer arc one period past the HP2 arrival.
    let missed = arc_lvlh(&target, &plan, t2 + target.period, SAFETY_DT)?;
    let after: Vec<_> = missed.iter().filter(|p| p.0 >= t2).collect();
    let mb_min = after.iter().map(|p| p.1.norm()).fold(f64::INFINITY, f64::min);
    let mb_fin = missed[missed.len() - 1].1.norm();
    let mut w =
        CsvWriter::create(&dir.join("missed_burn.csv"), &["t_h", "x_vbar_m", "y_hbar_m", "z_rbar_m", "range_m"])?;
    for (t, x) in &missed {
        w.row(&[(t - plan.t1) / 3600.0, x[0], x[1], x[2], x.norm()])?;
    }
    w.finish()?;
    let mut w = CsvWriter::create(&dir.join("hp2_drift.csv"), &["t_h", "range_m"])?;
    for (t, x) in &drift {
        w.row(&[(t - t2) / 3600.0, x.fixed_rows::<3>(0).norm()])?;
    }
    w.finish()?;
    let kos: Vec<(f64, f64)> =
        (0..=90).map(|k| (k as f64 * std::f64::consts::TAU / 90.0).sin_cos()).map(|(s, c)| (c, s)).collect();
    plot::panels(
        &dir.join("safety.png"),
        "Passive safety over one period (paper Fig. 8), KOS 1 km",
        &[
            (
                "Range from the target",
                "t after HP2 epoch (h)",
                "range (km)",
                vec![
                    Line::new(
                        "HP2, no departure burn",
                        drift.iter().map(|p| ((p.0 - t2) / 3600.0, p.1.fixed_rows::<3>(0).norm() / 1e3)).collect(),
                    ),
                    Line::new(
                        "missed braking burn",
                        after.iter().map(|p| ((p.0 - t2) / 3600.0, p.1.norm() / 1e3)).collect(),
                    ),
                    Line::new("KOS", vec![(0.0, KOS / 1e3), (target.period / 3600.0, KOS / 1e3)]),
                ],
                false,
            ),
            (
                "Missed burn, LVLH V-bar / R-bar",
                "x V-bar (km)",
                "z R-bar (km)",
                vec![
                    Line::new("arc", missed.iter().map(|p| (p.1[0] / 1e3, p.1[2] / 1e3)).collect()),
                    Line::new("KOS", kos),
                ],
                true,
            ),
        ],
    )?;
    let s = SafetySummary {
        kos_m: KOS,
        hp2_min_distance_m: hp2_min,
        hp2_distance_after_one_period_m: hp2_fin,
        missed_burn_min_distance_m: mb_min,
        missed_burn_distance_after_one_period_m: mb_fin,
        kos_entered: hp2_min < KOS * (1.0 - 1e-9) || mb_min < KOS * (1.0 - 1e-9),
        period_days: target.period / 86_400.0,
    };
    write_summary(&dir, &s)?;
    Ok(s)
}
