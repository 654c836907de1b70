//! Closed-loop approach Monte Carlo (paper §5.1.3, Table 2, Figs. 11–13; issue 5 acceptance 2 and 4; issue 9
//! acceptance 4) through the Gauss-Seidel master, system file `harness/systems/approach.json`: the plant, the
//! sensors (GroundStations, AttitudeSensors, StereoCamera), the estimators (RadiometricNavigation,
//! VisionNavigation) and the guidance. Every flight-software input is a sensor output or an estimate
//! ([`crate::system_lint`] checks the file).
//!
//! Scenario: the chaser starts at rest in LVLH at HP2 (1 km behind the target on V-bar), attitude aligned and
//! synchronised with the target, whose body axes are LVLH turned 180° about V-bar (z_B = −R-bar, as in the
//! navigation campaign). RendezvousGuidance flies the closing (HP2 → HP3 on the 200 m FAS, 1 h), holds HP3 until
//! its relative estimate is precise, and flies the final translation (HP3 → docking along R-bar, 1 h from its
//! start). Its commands reach the dynamics one step later (feedback connection). Seeds per run as the navigation
//! campaign (module `campaign`); σ_pix, the marker count and every other parameter are the system file's (σ_pix =
//! 1 px, 25 markers in approach.json), or the FMUs' defaults. The stop time, 9000 s, leaves room for the longest
//! hold (`hold.max` 1800 s).
//!
//! Navigation in flight (issue 9):
//! - Closing on RadiometricNavigation (ground tracking and the cross-link of GroundStations): `rad.x`, `rad.xdot`,
//!   `rad.valid`, the target's absolute state `target.r/v`; the relative attitude from the target's attitude
//!   telemetry (`target.q/w` ← AttitudeSensors `target.q_tlm/w_tlm`) and the chaser's attitude solution
//!   (`chaser.q/w` ← `chaser.q_est/w_est`). The filter starts at t = 0 from truth + N(0, P0) with approach.json's
//!   P0 (25 m², 1e-8 m²/s² per component of each spacecraft: the order of the converged dispersion `campaign
//!   radionav` reaches at HP2 after 3 days of tracking, 7.3 m and 1.3e-4 m/s 3σ relative).
//! - VisionNavigation from HP3: during the closing the chaser's camera (+z_B, aligned with the target's
//!   z_B = −R-bar) looks 90° away from the target (the line of sight is V-bar at HP2; it comes within ~20° only
//!   near HP3), so the camera and the filter start at 3600 s (`"start"` in the system file; initial estimate =
//!   truth + an eq. (33) P0 draw then, as in the navigation campaign; `epoch` = the plant's + 3600 s for its own
//!   ephemeris). Its chaser attitude and rate come from AttitudeSensors, the target position from
//!   RadiometricNavigation, and every known control from the guidance (`u.a`, `u.alpha`, `u.dv`, `u.dv_count`).
//! - Handover (`nav.source` 3, hysteretic: to vision when `vis.valid` and the *estimated* range |vis.x| <
//!   `nav.range_in` = 250 m, back above 300 m or when vision is not valid; logged and counted, `nav.handovers`).
//!   HP3 is 213 m from the target's centre, so the handover can happen there. approach.json tightens
//!   VisionNavigation's `valid` to the §5.1.3 FAS values (√trace σ ≤ 0.577 m and 5.77e-4 m/s: 1 m and 0.1 cm/s
//!   3σ per axis), and the guidance holds HP3 until it plans on a valid vision estimate (phase 6; about 300 s).
//!
//! The navigation errors (e_ρ, e_θ) and the docking errors are computed by the harness from the plant's outputs
//! ([`crate::metrics`]): port-to-port position |x + A_C p_C − A_T p_T| and velocity
//! |ẋ + ω_C × A_C p_C − ω_T × A_T p_T| (MCI, A = rotation of q_IB, ports and axis the guidance's `dock.*`
//! parameters), attitude = rotation angle of the plant's δq, at contact: the first step at which the guidance
//! reports the final translation done (`status` 3), else at the stop time.

use super::data::ApproachSeries;
use super::shard::{self, Input, Kind, Manifest, Shard};
use super::{
    bundled_system_file, figures, load, pair, progress_bar, start_run, target_attitude, vision_parameters, Recorder,
};
use crate::master::Plan;
use crate::metrics::{read_docking_errors, read_nav_errors};
use cislunar::docking::{Docking, FAS_RADIUS};
use indicatif::ParallelProgressIterator;
use nalgebra::Vector3;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// A success criterion of §5.1.3 / issue 5: key, label, value of a run, upper limit (a value equal to the limit
/// passes; NaN fails).
type Criterion = (&'static str, &'static str, fn(&RunResult) -> f64, f64);
const CRITERIA: [Criterion; 5] = [
    ("dock_pos_m", "docking position error, m", |r| r.dock_pos_m, 0.05),
    ("dock_vel_mps", "docking velocity error, m/s", |r| r.dock_vel_mps, 0.01),
    ("dock_att_deg", "docking attitude error, deg", |r| r.dock_att_deg, 0.5),
    ("max_speed_in_fas_mps", "max |v| inside the FAS, m/s", |r| r.max_speed_in_fas_mps, 0.1),
    ("h_exchanged_nms", "exchanged ang. momentum, N m s", |r| r.h_exchanged_nms, 100.0),
];
/// Whether run `r` breaks criterion `c` (NaN breaks it).
fn fails(c: &Criterion, r: &RunResult) -> bool {
    let v = c.2(r);
    v.is_nan() || v > c.3
}
/// What the paper reports, for `summary.json`.
const PAPER_CRITERIA: &str = concat!(
    "§5.1.3 / Table 2: closing 0.81 m/s, 1 h; final translation 0.16 m/s, 1 h; docking < 5 cm, < 1 cm/s, ",
    "< 0.5 deg; |v| <= 10 cm/s in the FAS; exchanged angular momentum < 100 N m s",
);
/// Table 2: closing and final-translation ΔV (m/s) and TOF (s).
const PAPER: [(&str, f64, f64); 2] = [("closing", 0.81, 3600.0), ("final translation", 0.16, 3600.0)];
/// Guidance outputs recorded for the python replay (with every guidance input).
const GUIDANCE_RECORDED_OUTPUTS: [&str; 10] = [
    "u.a",
    "u.alpha",
    "u.dv",
    "u.dv_count",
    "phase",
    "status",
    "plan.cost",
    "nav.used",
    "solver.solves",
    "solver.iterations",
];

/// The system file of the closed-loop approach.
pub fn default_system_file() -> PathBuf {
    bundled_system_file("approach.json")
}

/// Campaign settings.
#[derive(Debug, Clone)]
pub struct ApproachCampaign {
    pub runs: usize,
    pub seed: u64,
    /// Record run 0's guidance inputs, outputs and parameters into this folder.
    pub record: Option<PathBuf>,
}

/// End-of-run results of one run (a row of `runs.csv`).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct RunResult {
    pub run: usize,
    pub docked: bool,
    pub dock_pos_m: f64,
    pub dock_vel_mps: f64,
    pub dock_att_deg: f64,
    pub max_speed_in_fas_mps: f64,
    pub h_exchanged_nms: f64,
    pub dv_closing_mps: f64,
    pub dv_final_mps: f64,
    /// ΔV ∫|a|dt of the first plan of each phase (at t = 0 and at the phase switch).
    pub planned_dv_closing_mps: f64,
    pub planned_dv_final_mps: f64,
    /// Time of the guidance's switch to phase 3, and the final-translation time to `status` 3 (done).
    pub tof_closing_s: Option<f64>,
    pub tof_final_s: Option<f64>,
    /// Steps with `status` 2 (CAM commanded), failed solves, solves.
    pub cam_steps: usize,
    pub solver_failures: i32,
    pub solver_solves: i32,
    /// Handovers between the navigation sources (`nav.handovers`).
    pub nav_handovers: i32,
    /// First time the guidance plans from the vision estimate, and the navigation errors then and at contact.
    pub nav_switch_s: Option<f64>,
    pub e_rho_at_switch_m: Option<f64>,
    pub e_theta_at_switch_deg: Option<f64>,
    pub final_e_rho_m: f64,
    pub final_e_theta_deg: f64,
    /// Broken criteria with their values, "; "-separated (empty when docked).
    pub failures: String,
}

/// The docking geometry of the guidance in the plan (`dock.port_target`, `dock.port_chaser`, `dock.axis`).
pub(crate) fn docking(plan: &Plan, gui: usize) -> Res<Docking> {
    let v = |name: &str| -> Res<Vector3<f64>> {
        let mut c = [0.0; 3];
        for (k, x) in c.iter_mut().enumerate() {
            *x = plan.real(gui, &format!("{name}[{}]", k + 1))?;
        }
        Ok(c.into())
    };
    Ok(Docking { port_t: v("dock.port_target")?, port_c: v("dock.port_chaser")?, axis_t: v("dock.axis")? })
}

/// One closed-loop run.
fn run_one(
    plan: &Plan,
    q_t0: [f64; 4],
    seed: u64,
    run: usize,
    record: Option<&Path>,
) -> Res<(ApproachSeries, RunResult)> {
    let (dyn_i, nav_i, gui_i) = (plan.index("dynamics")?, plan.index("navigation")?, plan.index("guidance")?);
    let mut sys = start_run(plan, q_t0, seed, run)?;
    let (steps, h) = (sys.steps(), plan.fixed_step()?);
    let mut rec = record.map(|_| Recorder::new(&plan.fmus[gui_i], "guidance", &GUIDANCE_RECORDED_OUTPUTS));
    let mut s = ApproachSeries::default();
    let dyn_vrs = plan.fmus[dyn_i].vrs(&[
        "rel.range",
        "rel.x_lvlh[1]",
        "rel.x_lvlh[2]",
        "rel.x_lvlh[3]",
        "rel.v_lvlh[1]",
        "rel.v_lvlh[2]",
        "rel.v_lvlh[3]",
        "chaser.dv_total",
    ])?;
    let dock = docking(plan, gui_i)?;
    let gui_real = plan.fmus[gui_i].vrs(&["u.a[1]", "u.a[2]", "u.a[3]", "plan.dv"])?;
    let gui_int = plan.fmus[gui_i].vrs(&["phase", "status"])?;
    let used_vr = plan.fmus[gui_i].vrs(&["nav.used"])?;
    let (mut dv_switch, mut planned) = (None, [0.0; 2]);
    let mut docked_at = None;
    let mut nav_switch: Option<(f64, f64, f64)> = None;
    let mut max_speed_fas: f64 = 0.0;
    for k in 0..=steps {
        if k > 0 {
            sys.advance()?;
        }
        let t = sys.t;
        let d = sys.members[dyn_i].inst.get_real(&dyn_vrs)?;
        let e = if sys.is_started(nav_i) {
            let (plant, nav) = pair(&mut sys.members, dyn_i, nav_i);
            let m = read_nav_errors(plant, nav)?;
            [m.e_rho, m.e_theta]
        } else {
            [f64::NAN; 2]
        };
        let g = sys.members[gui_i].inst.get_real(&gui_real)?;
        let gi = sys.members[gui_i].inst.get_integer(&gui_int)?;
        let vision = sys.members[gui_i].inst.get_integer(&used_vr)?[0] == 1;
        let v = [d[4], d[5], d[6]];
        if d[0] < FAS_RADIUS {
            max_speed_fas = max_speed_fas.max(Vector3::from(v).norm());
        }
        if k == 0 {
            planned[0] = g[3];
        }
        // The final translation starts (after the closing and any HP3 hold, phase 6).
        if gi[0] == 3 && s.phase.last().is_some_and(|&p| p != 3) {
            planned[1] = g[3];
            dv_switch = Some(d[7]);
        }
        // Contact: the guidance reports the final translation done (status 3) — the docking errors are read here.
        if gi[1] == 3 && docked_at.is_none() {
            docked_at = Some((read_docking_errors(&mut sys.members[dyn_i], &dock)?, e));
        }
        if vision && nav_switch.is_none() {
            nav_switch = Some((t, e[0], e[1].to_degrees()));
        }
        s.range.push(d[0]);
        s.x_lvlh.push([d[1], d[2], d[3]]);
        s.v_lvlh.push(v);
        s.e_rho.push(e[0]);
        s.e_theta.push(e[1]);
        s.u_a.push(Vector3::new(g[0], g[1], g[2]).norm());
        s.phase.push(gi[0]);
        s.status.push(gi[1]);
        if let Some(r) = rec.as_mut() {
            r.row(t, &mut sys.members[gui_i])?;
        }
    }
    let dm = &mut sys.members[dyn_i];
    let (de, e_end) = match docked_at {
        Some(d) => d,
        None => {
            (read_docking_errors(dm, &dock)?, [*s.e_rho.last().expect("samples"), *s.e_theta.last().expect("samples")])
        }
    };
    let [dv_total, h_ex] = reals_named(dm, ["chaser.dv_total", "chaser.h_ctrl_total"])?;
    let counts = sys.members[gui_i].inst.get_integer(&plan.fmus[gui_i].vrs(&[
        "solver.failures",
        "solver.solves",
        "nav.handovers",
    ])?)?;
    sys.terminate()?;
    if let (Some(r), Some(dir)) = (rec, record) {
        r.write(dir, &sys.parameters[gui_i])?;
    }
    let (pos, vel, att) = (de.pos, de.vel, de.att.to_degrees());
    // No final translation (a CAM, or the stop before it): the whole ΔV is the closing's.
    let dv_closing = dv_switch.unwrap_or(dv_total);
    let time_of = |f: &dyn Fn(usize) -> bool| (0..s.phase.len()).find(|&i| f(i)).map(|i| i as f64 * h);
    let switch = time_of(&|i| s.phase[i] == 3);
    let done = time_of(&|i| s.status[i] == 3);
    let cam_steps = s.status.iter().filter(|&&st| st == 2).count();
    let mut result = RunResult {
        run,
        docked: false,
        dock_pos_m: pos,
        dock_vel_mps: vel,
        dock_att_deg: att,
        max_speed_in_fas_mps: max_speed_fas,
        h_exchanged_nms: h_ex,
        dv_closing_mps: dv_closing,
        dv_final_mps: dv_total - dv_closing,
        planned_dv_closing_mps: planned[0],
        planned_dv_final_mps: planned[1],
        tof_closing_s: switch,
        tof_final_s: done.zip(switch).map(|(a, b)| a - b),
        cam_steps,
        solver_failures: counts[0],
        solver_solves: counts[1],
        nav_handovers: counts[2],
        nav_switch_s: nav_switch.map(|n| n.0),
        e_rho_at_switch_m: nav_switch.map(|n| n.1),
        e_theta_at_switch_deg: nav_switch.map(|n| n.2),
        final_e_rho_m: e_end[0],
        final_e_theta_deg: e_end[1].to_degrees(),
        failures: String::new(),
    };
    let mut failures: Vec<String> = CRITERIA
        .iter()
        .filter(|c| fails(c, &result))
        .map(|c| format!("{} {:.4} > {}", c.1, c.2(&result), c.3))
        .collect();
    if let Some(t_cam) = time_of(&|i| s.status[i] == 2) {
        failures.push(format!("CAM commanded at t = {t_cam} s (phase {})", s.phase[(t_cam / h) as usize]));
    }
    result.docked = failures.is_empty();
    if !result.docked {
        // The guidance docks its estimate: the navigation error at contact is the floor of the docking error.
        failures.push(format!(
            "navigation error at docking: {:.4} m, {:.3} deg",
            result.final_e_rho_m, result.final_e_theta_deg
        ));
    }
    result.failures = failures.join("; ");
    Ok((s, result))
}

/// Scalar reals by name.
fn reals_named<const N: usize>(m: &mut crate::master::Member, names: [&str; N]) -> Res<[f64; N]> {
    let v = m.inst.get_real(&m.fmu.vrs(&names)?)?;
    Ok(std::array::from_fn(|k| v[k]))
}

/// What the summary reads from the system: the file as given, its communication step and the camera's and the
/// navigation's parameters (the same in every shard).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ApproachContext {
    pub system_file: String,
    pub step: f64,
    pub vision: serde_json::Value,
}

/// One run's series and results, the record a shard keeps.
pub type Record = (ApproachSeries, RunResult);

/// The context and the records of runs `tasks` (in parallel, collected in order: bit-identical on any number of
/// threads and in any shard). The system is the system file with no override.
pub fn run(
    system_file: &Path,
    fmu_dir: &Path,
    cfg: &ApproachCampaign,
    tasks: &[usize],
) -> Res<(ApproachContext, Vec<(usize, Record)>)> {
    let (plan, _) = load(system_file, fmu_dir, None)?; // no stop-time option, hence no override
    let q_t0 = target_attitude(&plan)?;
    let pb = progress_bar(tasks.len() as u64);
    let runs = tasks
        .par_iter()
        .progress_with(pb.clone())
        .map(|&r| {
            run_one(&plan, q_t0, cfg.seed, r, if r == 0 { cfg.record.as_deref() } else { None })
                .map(|rec| (r, rec))
                .map_err(|e| format!("run {r}: {e}"))
        })
        .collect::<Result<_, String>>()?;
    pb.finish_and_clear();
    let context = ApproachContext {
        system_file: system_file.display().to_string(),
        step: plan.fixed_step()?,
        vision: vision_parameters(&plan)?,
    };
    Ok((context, runs))
}

/// The shard manifest of the campaign.
fn manifest(system_file: &Path, cfg: &ApproachCampaign) -> Res<Manifest> {
    let parameters = serde_json::json!({ "system_file": system_file.display().to_string() });
    Ok(Manifest::new(Kind::Approach, cfg.seed, cfg.runs, cfg.runs, vec![Input::of(system_file)?], parameters))
}

/// `harness campaign approach --shard k/M`: runs the shard's runs and writes its records and manifest into `out`.
pub fn approach_shard(system_file: &Path, fmu_dir: &Path, out: &Path, cfg: &ApproachCampaign, s: Shard) -> Res<String> {
    let start = std::time::Instant::now();
    let man = manifest(system_file, cfg)?;
    let (context, tasks) = run(system_file, fmu_dir, cfg, &s.tasks(cfg.runs))?;
    Ok(shard::write(out, man, s, start.elapsed().as_secs_f64(), &context, &tasks)?)
}

/// `harness campaign merge` of approach shards: the local run's outputs from the shards' records.
pub fn approach_merge(dirs: &[PathBuf], out: &Path) -> Res<String> {
    let start = std::time::Instant::now();
    let (man, wall, context, records) = shard::merge::<ApproachContext, Record>(dirs)?;
    write_outputs(out, man.seed, &context, records, start, wall)
}

/// Mean and maximum.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Stat {
    pub mean: f64,
    pub max: f64,
}

fn stat(v: impl Iterator<Item = f64> + Clone) -> Stat {
    let n = v.clone().count().max(1) as f64;
    Stat { mean: v.clone().sum::<f64>() / n, max: v.fold(f64::NEG_INFINITY, f64::max) }
}

/// One phase's ΔV and TOF next to Table 2.
#[derive(Debug, Clone, Serialize)]
pub struct PhaseRow {
    pub phase: &'static str,
    pub dv_mps: Stat,
    pub planned_dv_mps: Stat,
    pub tof_s: Stat,
    pub paper_dv_mps: f64,
    pub paper_tof_s: f64,
    pub dv_excess_vs_paper: f64,
    /// Set when the mean ΔV exceeds the paper's by more than 20 %.
    pub explanation: Option<String>,
}

fn phase_rows(results: &[RunResult]) -> Vec<PhaseRow> {
    let measured: [(Stat, Stat, Stat); 2] = [
        (
            stat(results.iter().map(|r| r.dv_closing_mps)),
            stat(results.iter().map(|r| r.planned_dv_closing_mps)),
            stat(results.iter().filter_map(|r| r.tof_closing_s)),
        ),
        (
            stat(results.iter().map(|r| r.dv_final_mps)),
            stat(results.iter().map(|r| r.planned_dv_final_mps)),
            stat(results.iter().filter_map(|r| r.tof_final_s)),
        ),
    ];
    PAPER
        .iter()
        .zip(measured)
        .map(|(&(phase, paper_dv_mps, paper_tof_s), (dv_mps, planned_dv_mps, tof_s))| {
            let excess = dv_mps.mean / paper_dv_mps - 1.0;
            let explanation =
                (excess > 0.2).then(|| explain(phase, dv_mps.mean, planned_dv_mps.mean, paper_dv_mps, excess));
            PhaseRow {
                phase,
                dv_mps,
                planned_dv_mps,
                tof_s,
                paper_dv_mps,
                paper_tof_s,
                dv_excess_vs_paper: excess,
                explanation,
            }
        })
        .collect()
}

/// Why a phase's ΔV is above Table 2, from the measured executed and planned ΔV.
fn explain(phase: &str, dv: f64, planned: f64, paper: f64, excess: f64) -> String {
    let split = if (dv - planned).abs() <= 0.1 * planned {
        format!(
            "the executed ΔV ({dv:.3} m/s) is within 10 % of the first plan's ({planned:.3} m/s), so the excess is in \
             the plan itself, not in closed-loop corrections:"
        )
    } else {
        format!(
            "closed-loop corrections (replans on the navigation estimate, the one-step command delay) change the ΔV \
             from the first plan's {planned:.3} m/s to {dv:.3} m/s; the plan itself:"
        )
    };
    let constraint = if phase == "closing" {
        "the closing must also stay outside the 200 m FAS sphere on its way from V-bar to R-bar"
    } else {
        "under the |v| ≤ 10 cm/s path constraint"
    };
    let why = format!("the guidance minimises the energy ½∫uᵀu dt, not the ΔV ∫|a| dt, and {constraint}");
    format!("{phase}: ΔV {dv:.3} m/s is {:.0} % above Table 2's {paper} m/s; {split} {why}.", 100.0 * excess)
}

/// `harness campaign approach`: runs the campaign (every run as one shard) and writes its outputs into `out`.
pub fn approach_command(system_file: &Path, fmu_dir: &Path, out: &Path, cfg: &ApproachCampaign) -> Res<String> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let (context, tasks) = run(system_file, fmu_dir, cfg, &Shard::WHOLE.tasks(cfg.runs))?;
    write_outputs(out, cfg.seed, &context, tasks.into_iter().map(|t| t.1).collect(), start, 0.0)
}

/// `summary.json`, `runs.csv` and the figures of the runs `records` (in run order) into `out`; the wall time is
/// `start`'s elapsed time plus `shard_wall_s` (the shards' own).
fn write_outputs(
    out: &Path,
    seed: u64,
    context: &ApproachContext,
    records: Vec<Record>,
    start: std::time::Instant,
    shard_wall_s: f64,
) -> Res<String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let vision = &context.vision;
    let (series, results): (Vec<ApproachSeries>, Vec<RunResult>) = records.into_iter().unzip();
    figures::approach(out, context.step, &series)?;
    let mut w = csv::Writer::from_path(out.join("runs.csv"))?;
    for r in &results {
        w.serialize(r)?;
    }
    w.flush()?;
    let wall = shard_wall_s + start.elapsed().as_secs_f64();
    let failed: Vec<_> =
        results.iter().filter(|r| !r.docked).map(|r| serde_json::json!({ "run": r.run, "why": r.failures })).collect();
    let criteria: serde_json::Map<String, serde_json::Value> = CRITERIA
        .iter()
        .map(|c| {
            let runs_over = results.iter().filter(|r| fails(c, r)).count();
            (
                c.0.to_string(),
                serde_json::json!({ "limit": c.3, "stat": stat(results.iter().map(c.2)), "runs_over": runs_over }),
            )
        })
        .collect();
    let phases = phase_rows(&results);
    let nav = [
        stat(results.iter().filter_map(|r| r.nav_switch_s)),
        stat(results.iter().filter_map(|r| r.e_rho_at_switch_m)),
        stat(results.iter().filter_map(|r| r.e_theta_at_switch_deg)),
        stat(results.iter().map(|r| r.final_e_rho_m)),
        stat(results.iter().map(|r| r.final_e_theta_deg)),
    ];
    let (cam_runs, solver_failures, solves) = (
        results.iter().filter(|r| r.cam_steps > 0).count(),
        results.iter().map(|r| r.solver_failures as i64).sum::<i64>(),
        results.iter().map(|r| r.solver_solves as i64).sum::<i64>(),
    );
    let summary = serde_json::json!({
        "system_file": context.system_file,
        "seed": seed,
        "runs": results.len(),
        "vision_parameters": vision,
        "threads": rayon::current_num_threads(),
        "wall_time_s": wall,
        "docked": results.len() - failed.len(),
        "failed": failed.len(),
        "failures": failed,
        "runs_with_cam": cam_runs,
        "solver_failures": solver_failures,
        "solver_solves": solves,
        "criteria": criteria,
        "phases": phases,
        "navigation_at_switch": {
            "switch_s": nav[0], "e_rho_m": nav[1], "e_theta_deg": nav[2],
            "final_e_rho_m": nav[3], "final_e_theta_deg": nav[4],
        },
        "paper": PAPER_CRITERIA,
    });
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    let mut text = format!(
        "{} runs in {wall:.1} s on {} threads: {} docked, {} failed\n",
        results.len(),
        rayon::current_num_threads(),
        results.len() - failed.len(),
        failed.len()
    );
    text += &format!("  camera and navigation parameters (system file or FMU default): {vision}\n");
    text += &format!("  {:<32} {:>10} {:>10} {:>8}\n", "criterion", "mean", "max", "limit");
    for (_, label, f, limit) in CRITERIA {
        let st = stat(results.iter().map(f));
        text += &format!("  {label:<32} {:>10.4} {:>10.4} {limit:>8}\n", st.mean, st.max);
    }
    text += &format!(
        "  {:<18} {:>12} {:>11} {:>8} {:>12} {:>8}\n",
        "phase", "dV mean m/s", "dV max m/s", "Table 2", "TOF mean s", "Table 2"
    );
    for p in &phases {
        text += &format!(
            "  {:<18} {:>12.3} {:>11.3} {:>8} {:>12.0} {:>8}\n",
            p.phase, p.dv_mps.mean, p.dv_mps.max, p.paper_dv_mps, p.tof_s.mean, p.paper_tof_s
        );
        if let Some(e) = &p.explanation {
            text += &format!("    {e}\n");
        }
    }
    text += &format!(
        "  navigation when the guidance switches to it (mean t = {:.0} s): e_rho mean {:.3} m (max {:.3}), \
         e_theta mean {:.3} deg (max {:.3}); final e_rho mean {:.4} m\n",
        nav[0].mean, nav[1].mean, nav[1].max, nav[2].mean, nav[2].max, nav[3].mean
    );
    text += &format!("  CAM in {cam_runs} run(s), {solver_failures} failed solves of {solves}\n");
    for r in results.iter().filter(|r| !r.docked) {
        text += &format!("  run {} failed: {}\n", r.run, r.failures);
    }
    text += &format!(
        "  wrote {}/{{summary.json, runs.csv, fig11_trajectory_lvlh.png, fig12a_range.png, fig12b_speed.png}}",
        out.display()
    );
    Ok(text)
}
