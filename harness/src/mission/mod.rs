//! `harness run`: the main job, the whole rendezvous of paper §5.1 (HP0 → HP1 → HP2 → HP3 → docking) in one
//! co-simulation of `harness/systems/mission.json` (issue 10): the plant, the sensors (GroundStations,
//! AttitudeSensors, StereoCamera), the estimators (RadiometricNavigation from HP0, VisionNavigation from HP3) and
//! RendezvousGuidance flying phases 7 (far range), 8 (HP1 hold), 4 (impulsive close range), 2 (closing), 3 (final
//! translation). The geometry (epoch, initial states, holding points) is `harness design mission`'s.
//!
//! Per run r of master seed s, the dispersions are those of the campaigns (module [`crate::campaign`]): sensor
//! noise and marker positions seeded per run, RadiometricNavigation's initial estimate = truth + N(0, P0) at HP0
//! (the initial orbit-determination error), VisionNavigation's = truth + an eq. (33) P0 draw when it starts, and the
//! plant's burn-execution errors (`exec.seed` = s, `exec.stream` = r). Runs are independent and collected in run
//! order, so results are bit-identical on any number of threads.
//!
//! Outputs in `runs/<name>/`: `trace.csv` (run 0, every communication point), `events.csv` (run 0's phase
//! events), `runs.csv` (one row per run), `summary.json` and the self-contained `report.html`.

pub mod judge;
pub mod outputs;
pub mod record;
pub mod report;
pub mod soak;

use crate::campaign::{load_plan, progress_bar, start_run, target_attitude};
use crate::master::{Plan, System};
use indicatif::{ParallelProgressIterator, ProgressBar, ProgressStyle};
use judge::{End, RunResult};
use rayon::prelude::*;
use record::{PhaseEvent, Probe, Sample};
use serde::Serialize;
use std::path::{Path, PathBuf};

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// The mission system file.
pub fn default_system_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems").join("mission.json")
}

/// Settings of `harness run`.
#[derive(Debug, Clone)]
pub struct MissionRun {
    pub system_file: PathBuf,
    pub runs: usize,
    pub seed: u64,
    /// Fly only this run of the seed's Monte Carlo (to reproduce it alone, with every sample), instead of runs
    /// 0..`runs`.
    pub only: Option<usize>,
}

/// One run's record: its samples (every point for run 0, decimated for the others), events and result.
#[derive(Debug, Clone)]
pub struct RunRecord {
    pub samples: Vec<Sample>,
    pub events: Vec<PhaseEvent>,
    pub result: RunResult,
}

/// A Monte Carlo run other than run 0 keeps the samples at multiples of this many of its communication steps (600 s
/// while the step is 60 s, 10 s at 1 s): the same times in every run, so that run statistics (the mean NEES) line
/// up, and ~2000 samples a run for the report's thin lines.
const KEEP_EVERY: f64 = 10.0;

/// What a run has recorded up to its current point: the samples (every point), the plant's impulse counter and
/// last applied impulse per sample (for the ΔV split, [`judge::phase_use`]), the guidance's events, and the
/// contact sample. A copy taken at a communication point together with the system's state there
/// ([`crate::master::System::save`]) is everything a run needs to go on from that point ([`crate::faults`]).
#[derive(Debug, Clone, Default)]
pub struct Track {
    pub samples: Vec<Sample>,
    burns: Vec<(i32, f64)>,
    pub events: Vec<PhaseEvent>,
    seen_events: i32,
    /// Index of the sample at which the guidance reported the final translation done (status 3).
    pub contact: Option<usize>,
}

/// How [`Flight::fly`] returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Leg {
    /// Contact, or the stop time: the run is over.
    Over,
    /// At the requested sample, before the step from it.
    Paused,
}

/// The readings of one mission run: the [`Probe`] and the plant and guidance variables it does not cover.
pub struct Flight {
    probe: Probe,
    burns_vrs: Vec<u32>,
    applied_vrs: Vec<u32>,
    fail_vrs: Vec<u32>,
}

impl Flight {
    pub fn new(plan: &Plan, sys: &System) -> Res<Flight> {
        let gui = plan.index("guidance")?;
        let probe = Probe::new(sys, crate::campaign::approach::docking(plan, gui)?)?;
        let dynamics = &plan.fmus[probe.dynamics];
        Ok(Flight {
            burns_vrs: dynamics.vrs(&["chaser.burns"])?,
            applied_vrs: dynamics.vrs(&["chaser.dv_applied[1]", "chaser.dv_applied[2]", "chaser.dv_applied[3]"])?,
            fail_vrs: plan.fmus[gui].vrs(&["solver.failures"])?,
            probe,
        })
    }

    /// Records the system's current point into `track`; `true` at contact.
    fn record(&self, sys: &mut System, track: &mut Track) -> Res<bool> {
        let (s, n_events) = self.probe.sample(sys)?;
        let d = &mut sys.members[self.probe.dynamics].inst;
        let b = d.get_integer(&self.burns_vrs)?[0];
        let a = d.get_real(&self.applied_vrs)?;
        track.burns.push((b, nalgebra::Vector3::new(a[0], a[1], a[2]).norm()));
        if n_events != track.seen_events {
            track.events.push(self.probe.event(sys)?);
            track.seen_events = n_events;
        }
        let done = s.status == 3;
        track.samples.push(s);
        if done {
            track.contact = Some(track.samples.len() - 1);
        }
        Ok(done)
    }

    /// Flies from the system's current point (recorded first unless `track` already ends with it) until contact,
    /// the stop time, or sample index `pause` (then before the step from it); `bar` shows the time and phase.
    pub fn fly(
        &self,
        sys: &mut System,
        track: &mut Track,
        pause: Option<usize>,
        bar: Option<&ProgressBar>,
    ) -> Res<Leg> {
        loop {
            if track.samples.last().map(|s| s.t) != Some(sys.t) && self.record(sys, track)? {
                return Ok(Leg::Over);
            }
            if let Some(bar) = bar {
                let s = track.samples.last().expect("recorded");
                bar.set_position(s.t as u64);
                bar.set_message(judge::phase_name(s.phase));
            }
            if pause == Some(track.samples.len() - 1) {
                return Ok(Leg::Paused);
            }
            if !sys.advance()? {
                return Ok(Leg::Over);
            }
        }
    }

    /// Ends run `run` (terminates the system) and judges it; `wall_s` is its wall time.
    pub fn finish(&self, sys: &mut System, track: Track, run: usize, wall_s: f64) -> Res<RunRecord> {
        let failures = sys.members[self.probe.guidance].inst.get_integer(&self.fail_vrs)?[0];
        sys.terminate()?;
        let Track { samples, burns, events, contact, .. } = track;
        let result = judge::judge(run, &samples, &burns, contact, failures, wall_s);
        Ok(RunRecord { samples, events, result })
    }
}

/// Flies run `run`; `bar` (a single run) shows the simulated time and the current phase. A run flown alone (with
/// `bar`) or run 0 keeps every sample; the others are decimated ([`KEEP_EVERY`]).
pub fn run_one(plan: &Plan, q_t0: [f64; 4], seed: u64, run: usize, bar: Option<&ProgressBar>) -> Res<RunRecord> {
    let wall = std::time::Instant::now();
    let mut sys = start_run(plan, q_t0, seed, run)?;
    let flight = Flight::new(plan, &sys)?;
    let mut track = Track::default();
    flight.fly(&mut sys, &mut track, None, bar)?;
    let mut record = flight.finish(&mut sys, track, run, wall.elapsed().as_secs_f64())?;
    if run != 0 && bar.is_none() {
        let samples = &mut record.samples;
        let last = *samples.last().expect("samples");
        let grid = &plan.grid;
        let mut k = 0;
        samples.retain(|s| {
            let h = grid.t(k.max(1)) - grid.t(k.max(1) - 1);
            k += 1;
            s.t % (KEEP_EVERY * h) == 0.0
        });
        if samples.last() != Some(&last) {
            samples.push(last);
        }
    }
    Ok(record)
}

/// Distribution of a criterion over the runs.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Distribution {
    pub mean: f64,
    pub p50: f64,
    pub p95: f64,
    pub max: f64,
}

impl Distribution {
    fn of(mut v: Vec<f64>) -> Distribution {
        v.retain(|x| x.is_finite());
        if v.is_empty() {
            return Distribution { mean: f64::NAN, p50: f64::NAN, p95: f64::NAN, max: f64::NAN };
        }
        v.sort_by(f64::total_cmp);
        let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
        Distribution { mean: v.iter().sum::<f64>() / v.len() as f64, p50: q(0.5), p95: q(0.95), max: v[v.len() - 1] }
    }
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct MissionSummary {
    pub system_file: String,
    pub runs: usize,
    pub seed: u64,
    pub threads: usize,
    pub docked: usize,
    pub docked_out_of_tolerance: usize,
    pub aborted: usize,
    pub success_rate: f64,
    pub criteria: Vec<(String, f64, Distribution)>,
    pub phases: Vec<(String, Distribution, Distribution)>,
    pub simulated_s: f64,
    pub wall_s: f64,
    pub run_wall_s: Distribution,
    pub speed_up_over_real_time: f64,
    pub not_docked: Vec<(usize, String)>,
    pub paper: &'static str,
}

const PAPER: &str = "§5.1: far range HP0 (10 000 km) → HP1 (100 km), Fig. 6; close range Table 1 impulsive 2.78 m/s, \
                     20 h; final approach Table 2 closing 0.81 m/s, 1 h, final translation 0.16 m/s, 1 h; docking < 5 cm, \
                     < 1 cm/s, < 0.5 deg; |v| ≤ 10 cm/s inside the FAS; exchanged angular momentum < 100 N m s";

fn summarise(cfg: &MissionRun, records: &[RunRecord], wall_s: f64) -> MissionSummary {
    let res: Vec<&RunResult> = records.iter().map(|r| &r.result).collect();
    let count = |e: End| res.iter().filter(|r| r.end == e).count();
    let dist = |f: &dyn Fn(&RunResult) -> f64| Distribution::of(res.iter().map(|r| f(r)).collect());
    // Docking errors exist only where the chaser made contact (an aborted run's is 143 m after a CAM), as in the
    // report's docking table.
    let contact = |f: &dyn Fn(&RunResult) -> f64| {
        Distribution::of(res.iter().filter(|r| r.end.is_contact()).map(|r| f(r)).collect())
    };
    let criteria = vec![
        ("docking position error, m (runs with contact)".to_string(), judge::DOCK_POS_M, contact(&|r| r.dock_pos_m)),
        ("docking velocity error, m/s (runs with contact)".into(), judge::DOCK_VEL_MPS, contact(&|r| r.dock_vel_mps)),
        ("docking attitude error, deg (runs with contact)".into(), judge::DOCK_ATT_DEG, contact(&|r| r.dock_att_deg)),
        ("max |v| inside the FAS, m/s".into(), judge::V_MAX_FAS_MPS, dist(&|r| r.max_speed_in_fas_mps)),
        ("exchanged angular momentum, N m s".into(), judge::H_MAX_NMS, dist(&|r| r.h_exchanged_nms)),
        (
            "closest approach before the final approach, m (≥)".into(),
            cislunar::holding::KOS,
            dist(&|r| r.min_range_before_final_m),
        ),
    ];
    let phases = judge::PHASES
        .iter()
        .filter(|(p, _)| res.iter().any(|r| r.phases.iter().any(|u| u.phase == *p)))
        .map(|&(p, name)| {
            let of = |f: &dyn Fn(&judge::PhaseUse) -> f64| {
                Distribution::of(res.iter().filter_map(|r| r.phases.iter().find(|u| u.phase == p).map(f)).collect())
            };
            (name.to_string(), of(&|u| u.dv_mps), of(&|u| u.tof_s))
        })
        .collect();
    let simulated_s = res.iter().map(|r| r.t_end_s).sum::<f64>();
    MissionSummary {
        system_file: cfg.system_file.display().to_string(),
        runs: cfg.runs,
        seed: cfg.seed,
        threads: rayon::current_num_threads(),
        docked: count(End::Docked),
        docked_out_of_tolerance: count(End::DockedOutOfTolerance),
        aborted: count(End::Aborted),
        success_rate: count(End::Docked) as f64 / res.len() as f64,
        criteria,
        phases,
        simulated_s,
        wall_s,
        run_wall_s: dist(&|r| r.wall_s),
        speed_up_over_real_time: simulated_s / res.iter().map(|r| r.wall_s).sum::<f64>(),
        not_docked: res.iter().filter(|r| r.end != End::Docked).map(|r| (r.run, r.reasons.clone())).collect(),
        paper: PAPER,
    }
}

/// `harness run`: flies the runs and writes the outputs into `out`; returns the printed summary.
pub fn command(cfg: &MissionRun, fmu_dir: &Path, out: &Path) -> Res<String> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let plan = load_plan(&cfg.system_file, fmu_dir)?;
    let q_t0 = target_attitude(&plan)?;
    let alone = match cfg.only {
        Some(r) => Some(r),
        None if cfg.runs == 1 => Some(0),
        None => None,
    };
    let records: Vec<RunRecord> = if let Some(run) = alone {
        let bar = ProgressBar::new(plan.spec.stop as u64).with_style(
            ProgressStyle::with_template("{elapsed_precise} [{bar:40}] t = {pos}/{len} s  {msg}")
                .expect("template")
                .progress_chars("=> "),
        );
        let r = run_one(&plan, q_t0, cfg.seed, run, Some(&bar)).map_err(|e| format!("run {run}: {e}"))?;
        bar.finish_and_clear();
        vec![r]
    } else {
        let pb = progress_bar(cfg.runs as u64);
        let r = (0..cfg.runs)
            .into_par_iter()
            .progress_with(pb.clone())
            .map(|r| run_one(&plan, q_t0, cfg.seed, r, None).map_err(|e| format!("run {r}: {e}")))
            .collect::<Result<Vec<_>, String>>()?;
        pb.finish_and_clear();
        r
    };
    let summary = summarise(cfg, &records, start.elapsed().as_secs_f64());
    outputs::write(out, &records, &summary)?;
    Ok(outputs::text(out, &records[0].result, &summary))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A run that ended as `end`, `dock_pos_m` from the port, with every other figure 1.
    fn record(run: usize, end: End, dock_pos_m: f64) -> RunRecord {
        let result = RunResult {
            run,
            end,
            reasons: String::new(),
            t_end_s: 1.0,
            dock_pos_m,
            dock_vel_mps: 1.0,
            dock_att_deg: 1.0,
            max_speed_in_fas_mps: 1.0,
            h_exchanged_nms: 1.0,
            h_mission_nms: 1.0,
            min_range_before_final_m: 1.0,
            dv_total_mps: 1.0,
            phases: Vec::new(),
            min_range_after_cam_m: None,
            final_range_m: 1.0,
            hp2_nav_pos_err_m: 1.0,
            hp2_nav_vel_err_mps: 1.0,
            solver_failures: 0,
            wall_s: 1.0,
        };
        RunRecord { samples: Vec::new(), events: Vec::new(), result }
    }

    /// summary.json's docking criteria count only the runs that made contact; the others count every run.
    #[test]
    fn the_docking_criteria_leave_out_aborted_runs() {
        let cfg = MissionRun { system_file: PathBuf::from("mission.json"), runs: 3, seed: 1, only: None };
        let records =
            [record(0, End::Docked, 1e-3), record(1, End::Aborted, 143.0), record(2, End::DockedOutOfTolerance, 0.2)];
        let s = summarise(&cfg, &records, 1.0);
        let pos = &s.criteria[0];
        assert!(pos.0.starts_with("docking position error"), "{}", pos.0);
        assert_eq!((pos.2.max, pos.2.mean), (0.2, (1e-3 + 0.2) / 2.0));
        assert_eq!((s.docked, s.docked_out_of_tolerance, s.aborted, s.not_docked.len()), (1, 1, 1, 2));
        assert_eq!(s.criteria[3].2.max, 1.0, "max |v| in the FAS over every run");
    }
}
