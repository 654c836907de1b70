//! `harness guidance nlp`: one phase NLP of the energy-optimal guidance (paper §3.1) solved cold from the
//! default scenario, written as `problem.json` (problem and solution, for the independent SLSQP check of
//! python-check/test_guidance_nlp.py) and `summary.json` (ΔV, TOF, solver figures next to Tables 1–2).
//!
//! Scenarios: closing starts at HP2 (1 km on −V-bar, at rest in LVLH) with the chaser attitude `tilt_deg` off
//! the target's; the final translation starts at HP3; the close-range continuous phase (Table 1) runs from the
//! mission-design HP1 to HP2 (`harness design close-range`: HP1 100 km on the centre direction, HP2 on the 1 km
//! KOS on the unstable direction, arrival at the aposelene of revolution 2) over 10 h.

use crate::design::{close_range, Error, Target};
use cislunar::frames::body_to_lvlh;
use cislunar::plant::{idx, Control, State};
use cislunar::transition::Config as TransitionConfig;
use cislunar_rendezvous::guidance::{Config, Phase};
use cislunar_rendezvous::nlp::{self, PhaseProblem, SolveOptions};
use cislunar_rendezvous::scenario;
use nalgebra::{UnitQuaternion, Vector3};
use serde_json::json;
use std::path::Path;

/// Which phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum NlpPhase {
    /// Phase 1: HP1 → HP2, continuous thrust, 10 h (Table 1: 8.74 m/s).
    CloseRange,
    /// Phase 2: HP2 → HP3 on the FAS, attitude aligned (Table 2: 0.81 m/s, 1 h).
    Closing,
    /// Phase 3: HP3 → docking along the docking axis, |v| ≤ 10 cm/s (Table 2: 0.16 m/s, 1 h).
    Final,
}

/// Settings of one solve.
#[derive(Debug, Clone)]
pub struct NlpArgs {
    pub phase: NlpPhase,
    pub poly_degree: usize,
    pub fourier_order: usize,
    /// Initial chaser attitude error about each chaser axis (closing and final), deg.
    pub tilt_deg: f64,
}

/// Key numbers of a solve.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NlpSummary {
    pub phase: String,
    pub tof_s: f64,
    pub dv_mps: f64,
    pub paper_dv_mps: f64,
    pub dv_above_paper_percent: f64,
    pub cost: f64,
    pub converged: bool,
    pub feasible: bool,
    pub status: String,
    pub iterations: usize,
    pub propagations: usize,
    pub starts: usize,
    pub defects: nlp::Defects,
    pub wall_time_s: f64,
    pub note: String,
}

/// The phase problem and the guidance model of the scenario.
fn problem(args: &NlpArgs, cfg: &mut Config) -> Result<(cislunar::plant::Plant, PhaseProblem), Error> {
    cfg.par.poly_degree = args.poly_degree;
    cfg.par.fourier_order = args.fourier_order;
    let t = args.tilt_deg.to_radians();
    let tilt = UnitQuaternion::from_euler_angles(t, -t, t);
    let (plant, phase, t0, s0) = match args.phase {
        NlpPhase::Closing | NlpPhase::Final => {
            let plant = scenario::default_plant();
            let (x_l, phase) = match args.phase {
                NlpPhase::Closing => (Vector3::new(-1000.0, 0.0, 0.0), Phase::Closing),
                _ => (body_to_lvlh(&cfg.docking.on_axis(cfg.fas)), Phase::Final),
            };
            let s0 = scenario::state(&plant, x_l, Vector3::zeros(), tilt);
            (plant, phase, 0.0, s0)
        }
        NlpPhase::CloseRange => {
            let target = Target::build(&TransitionConfig::default())?;
            let tof = cfg.tof[Phase::CloseRange as usize - 1];
            let design = close_range::plan(&target, 2.0, tof)?;
            let plant = scenario::plant(target.traj.plant.epoch)?;
            let mut s0 = State::zeros();
            s0.fixed_rows_mut::<6>(idx::R_T).copy_from(&design.target1);
            let q_t = scenario::target_attitude(&plant, design.t1, &s0);
            s0.fixed_rows_mut::<4>(idx::Q_T).copy_from(&q_t.as_ref().coords);
            s0.fixed_rows_mut::<6>(idx::X).copy_from(&design.hp1.rel());
            s0.fixed_rows_mut::<4>(idx::Q_C).copy_from(&q_t.as_ref().coords);
            // HP2 as constant LVLH components at the arrival (the trajectory's target state there).
            let mut s2 = State::zeros();
            s2.fixed_rows_mut::<6>(idx::R_T).copy_from(&target.traj.state_at(design.t2 + target.traj.plant.epoch)?);
            let hp2 = design.hp2.rel();
            let (x2, v2) = plant
                .lvlh(design.t2, &s2, &Control::default())
                .to_lvlh(&Vector3::new(hp2[0], hp2[1], hp2[2]), &Vector3::new(hp2[3], hp2[4], hp2[5]));
            cfg.hp2_x = x2;
            cfg.hp2_v = v2;
            (plant, Phase::CloseRange, design.t1, s0)
        }
    };
    let tof = cfg.tof[phase as usize - 1];
    let prob = cfg.phase_problem(phase, t0, &s0, tof);
    Ok((plant, prob))
}

/// `notes` of `problem.json`: units, frames and the constraint definitions for an independent solver.
const PROBLEM_NOTES: &str = concat!(
    "SI, MCI = Moon-centred J2000; FMU time t = TDB seconds from epoch_tdb_s. terminal.x_d/xdot_d are MCI at ",
    "t0 + tf (from the target propagated by the guidance model; the target does not depend on p). Path constraints ",
    "at the interior nodes i/(nodes+1), i = 1..nodes: speed in target body axes |A_T^T (xdot - w_T,I x x)| <= ",
    "speed_max, corridor |(I - a a^T)(A_T^T x - origin)| <= radius, keep_out |x| >= keep_out. dv = int |a_C| dt. ",
    "Attitude constraint H = 1 - dq_e4^2 (scalar) or dq_e,v = 0 (vector), see form.",
);

/// A spacecraft's mass properties and SRP model as JSON.
fn craft(sc: &cislunar::plant::Spacecraft) -> serde_json::Value {
    let j = sc.inertia;
    let row = |i: usize| [j[(i, 0)], j[(i, 1)], j[(i, 2)]];
    json!({ "mass": sc.mass, "inertia": [row(0), row(1), row(2)],
            "srp_area": sc.srp_area, "srp_cr": sc.srp_cr, "cp": sc.cp.as_slice() })
}

/// Runs the subcommand: solves, writes `problem.json` and `summary.json` into `runs/<name>/`.
pub fn run(args: &NlpArgs, runs: &Path, name: &str) -> Result<NlpSummary, Error> {
    let dir = crate::design::out_dir(runs, name)?;
    let mut cfg = Config::default();
    let (plant, prob) = problem(args, &mut cfg)?;
    let start = std::time::Instant::now();
    let sol = nlp::solve(
        &plant,
        &prob,
        None,
        &SolveOptions { starts: cfg.starts, seed: cfg.seed, ..SolveOptions::default() },
    )?;
    let wall = start.elapsed().as_secs_f64();
    let status = format!("{} ({:?} attitude constraint)", sol.status, sol.form);
    let s_f = State::from_column_slice(&sol.s_f);
    let (x_d, v_d) = nlp::desired(&plant, prob.t0 + prob.tof, &s_f, &prob.terminal);
    let sw = plant.switches;
    let path = &prob.path;
    let problem = json!({
        "notes": PROBLEM_NOTES,
        "epoch_tdb_s": plant.epoch, "t0": prob.t0, "tf": prob.tof, "tf_free": prob.tof_free,
        "state0": prob.s0.as_slice(),
        "target": craft(&plant.target), "chaser": craft(&plant.chaser),
        "switches": {
            "sun_gravity": sw.sun_gravity, "srp": sw.srp, "eclipse": sw.eclipse,
            "gravity_gradient": sw.gravity_gradient, "srp_torque": sw.srp_torque,
        },
        "ephemeris": cislunar::ephemeris::bundled_path(),
        "parametrisation": {
            "poly_degree": prob.par.poly_degree, "fourier_order": prob.par.fourier_order,
            "a_max": prob.par.a_max, "alpha_max": prob.par.alpha_max,
        },
        "terminal": {
            "x_d": x_d.as_slice(), "xdot_d": v_d.as_slice(),
            "dq_d": prob.terminal.attitude.map(|(q, _)| q.as_ref().coords.as_slice().to_vec()),
            "dw_d": prob.terminal.attitude.map(|(_, w)| w.as_slice().to_vec()),
            "form": format!("{:?}", prob.terminal.form),
        },
        "bound_nodes": prob.bound_nodes,
        "path": {
            "speed_max": path.speed_max,
            "corridor": path
                .corridor
                .map(|c| json!({ "origin": c.origin.as_slice(), "axis": c.axis.as_slice(), "radius": c.radius })),
            "keep_out": path.keep_out,
            "nodes": path.nodes,
        },
        "result": {
            "p": sol.p, "cost": sol.cost, "dv": sol.dv, "iterations": sol.iterations, "status": status,
            "con_violation": sol.defects.path.max(0.0), "converged": sol.converged, "feasible": sol.feasible,
        },
    });
    let p = dir.join("problem.json");
    std::fs::write(&p, serde_json::to_string_pretty(&problem)?)
        .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    let (label, paper, note) = match args.phase {
        NlpPhase::CloseRange => (
            "close range, continuous (Table 1)",
            8.74,
            "energy-optimal (½∫|u|²dt) rather than ΔV-optimal; HP1/HP2 from this project's mission design",
        ),
        NlpPhase::Closing => (
            "closing (Table 2)",
            0.81,
            concat!(
                "energy-optimal rest-to-rest transfer from 1 km to HP3 (213 m centre-of-mass range) with the ",
                "attitude aligned; the path stays outside the 200 m FAS"
            ),
        ),
        NlpPhase::Final => (
            "final translation (Table 2)",
            0.16,
            concat!(
                "rest-to-rest along the docking axis; the energy optimum of a straight rest-to-rest translation ",
                "of d in T is ΔV = 3d/T (0.156 m/s here)"
            ),
        ),
    };
    let above = 100.0 * (sol.dv / paper - 1.0);
    let s = NlpSummary {
        phase: label.into(),
        tof_s: prob.tof,
        dv_mps: sol.dv,
        paper_dv_mps: paper,
        dv_above_paper_percent: above,
        cost: sol.cost,
        converged: sol.converged,
        feasible: sol.feasible,
        status,
        iterations: sol.iterations,
        propagations: sol.propagations,
        starts: sol.starts,
        defects: sol.defects,
        wall_time_s: wall,
        note: if above > 20.0 { format!("ΔV {above:.0} % above the paper: {note}") } else { note.into() },
    };
    crate::design::write_summary(&dir, &s)?;
    Ok(s)
}

/// `harness guidance …`.
#[derive(clap::Subcommand, Debug)]
pub enum GuidanceCmd {
    /// Solve one phase NLP cold from the default scenario; writes problem.json and summary.json.
    Nlp {
        #[arg(long, value_enum, default_value = "closing")]
        phase: NlpPhase,
        /// Run name (default: nlp-<phase>).
        #[arg(long)]
        name: Option<String>,
        #[arg(long, default_value_t = 2)]
        poly_degree: usize,
        #[arg(long, default_value_t = 4)]
        fourier_order: usize,
        /// Initial chaser attitude error about each axis (closing, final), deg.
        #[arg(long, default_value_t = 1.0)]
        tilt_deg: f64,
    },
}

/// Dispatch of `harness guidance`.
pub fn main(cmd: GuidanceCmd, runs: &Path) -> std::process::ExitCode {
    let GuidanceCmd::Nlp { phase, name, poly_degree, fourier_order, tilt_deg } = cmd;
    let name = name.unwrap_or_else(|| {
        format!(
            "nlp-{}",
            clap::ValueEnum::to_possible_value(&phase).map(|v| v.get_name().to_string()).unwrap_or_default()
        )
    });
    match run(&NlpArgs { phase, poly_degree, fourier_order, tilt_deg }, runs, &name) {
        Ok(s) => {
            println!(
                "{}: ΔV {:.4} m/s (paper {:.2} m/s, {:+.1} %), TOF {:.1} h; converged {} feasible {}, {} iterations, \
                 {} propagations, {} starts, {:.2} s",
                s.phase,
                s.dv_mps,
                s.paper_dv_mps,
                s.dv_above_paper_percent,
                s.tof_s / 3600.0,
                s.converged,
                s.feasible,
                s.iterations,
                s.propagations,
                s.starts,
                s.wall_time_s
            );
            println!(
                "  defects: |x| {:.2e} m, |xdot| {:.2e} m/s, attitude {:.2e}, rate {:.2e} rad/s; {}",
                s.defects.pos, s.defects.vel, s.defects.att, s.defects.rate, s.note
            );
            println!("  wrote {}/{{problem.json, summary.json}}", runs.join(&name).display());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: guidance nlp: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
