//! `harness campaign faults`: the safety campaign of issue 12 (items 2–3; docs/faults.md). A matrix of fault
//! kind × fault time × severity ([`cases::matrix`]) over the whole mission (harness/systems/mission.json with
//! FaultInjection instances in its connections, [`system::with_fault_instances`]), judged on the truth
//! ([`verdict`]).
//!
//! **Branching on FMU states.** Every case equals the nominal run up to its fault, so the nominal is flown once
//! (to find the fault times on its truth, [`cases::Trigger`]) and once more, saving the whole system's state
//! ([`crate::master::System::save`], every FMU's serialized FMU state and the master's) at the point before each
//! fault. Each case then starts from its saved state in a fresh system of the same plan: the fault is scheduled
//! by setting FaultInjection's tunable slot parameters (fmus/faults/readme.md §Tuning), and the run goes on to
//! the end. With `--verify` every case is also flown from t = 0 with the fault set at initialisation: the two
//! records must be equal bit for bit, and the costs of both ways are reported (the speed-up).

pub mod cases;
pub mod system;
pub mod verdict;

use crate::campaign::{progress_bar, start_run, target_attitude, vec_params};
use crate::master::{Plan, Snapshot, SystemSpec, Value};
use crate::mission::{Flight, Leg, RunRecord, Track};
use cases::{Case, Inject};
use indicatif::ParallelProgressIterator;
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;
use verdict::Verdict;

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// Settings of `harness campaign faults`.
#[derive(Debug, Clone)]
pub struct FaultCampaign {
    pub system_file: PathBuf,
    pub seed: u64,
    /// Only the cases whose id contains one of these (all when empty).
    pub only: Vec<String>,
    /// Also fly every case from t = 0 and check it against its branch.
    pub verify: bool,
    /// Seconds added to the system file's stop time, so that a retry after a CAM can end.
    pub extend_s: f64,
}

/// The parameters of `inject` set on its FMU for a fault acting from `start` (s): the slot-1 parameters with
/// axis `axis` (MCI), or the chaser's initial attitude (the target's, `q_t0`) and rate.
fn parameters(inject: &Inject, start: f64, axis: [f64; 3], q_t0: [f64; 4]) -> Vec<(String, Value)> {
    match *inject {
        Inject::Fault { kind, duration, magnitude, select, .. } => {
            let mut p = vec![
                ("fault[1].kind".to_string(), Value::Integer(kind)),
                ("fault[1].start".into(), Value::Real(start)),
                ("fault[1].duration".into(), Value::Real(duration)),
                ("fault[1].magnitude".into(), Value::Real(magnitude)),
                ("fault[1].select".into(), Value::Real(select)),
            ];
            p.extend(vec_params("fault[1].axis", &axis));
            p
        }
        Inject::InitialRate(w) => {
            let mut p = vec![("chaser.att_init".to_string(), Value::Integer(1))];
            p.extend(vec_params("chaser.q0", &q_t0));
            p.extend(vec_params("chaser.w0", &[w; 3]));
            p
        }
    }
}

/// A case placed on the nominal run: the sample index at which it acts first, the FMU it sets and the
/// parameters.
#[derive(Debug, Clone)]
struct Placed {
    case: Case,
    /// The case acts from sample `at`; its branch starts from the state at sample `at − 1` (at 0: from t = 0).
    at: usize,
    fmu: usize,
    parameters: Vec<(String, Value)>,
}

/// One case's outcome.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    pub id: String,
    pub what: &'static str,
    pub severity: String,
    pub trigger: String,
    pub fault_t_s: f64,
    pub verdict: Verdict,
    /// Wall time of the branch (from the saved state), s, and of the run from t = 0 (`--verify`; for a case at
    /// t = 0, its one run), s.
    pub branch_wall_s: f64,
    pub from_start_wall_s: Option<f64>,
    /// `--verify`: the branch's record equals the run from t = 0 bit for bit (none for a case at t = 0).
    pub bit_identical: Option<bool>,
}

/// `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct FaultSummary {
    pub system_file: String,
    pub seed: u64,
    /// The stop time flown (the system file's, extended), s.
    pub stop_s: f64,
    pub cases: usize,
    pub passed: usize,
    pub cams: usize,
    pub contacts_outside_tolerance: usize,
    /// Nominal run: docked, and its wall time, s (flown twice: to place the faults, then to save the states).
    pub nominal: String,
    pub nominal_wall_s: [f64; 2],
    /// Cost of the campaign by branching (both nominal flights and every branch) and of flying every case from
    /// t = 0, summed run wall times (s; independent of the thread count), and their ratio.
    pub branched_cost_s: f64,
    pub from_start_cost_s: Option<f64>,
    pub speed_up: Option<f64>,
    /// `--verify`: the branched cases equal to their runs from t = 0, of `branched` cases.
    pub bit_identical: Option<usize>,
    pub branched: usize,
    pub wall_s: f64,
    pub threads: usize,
    pub results: Vec<CaseResult>,
}

/// The bytes of a record, for the bit-for-bit comparison (every float by its bits, NaNs included).
pub fn record_bytes(r: &RunRecord) -> Res<Vec<u8>> {
    let mut out = Vec::new();
    let mut result = r.result.clone();
    result.wall_s = 0.0;
    ciborium::into_writer(&(&r.samples, &r.events, &result), &mut out)?;
    Ok(out)
}

/// Sets `parameters` on the instance of FMU `d` (tunable parameters, in the step-complete state).
fn tune(sys: &mut crate::master::System, d: usize, parameters: &[(String, Value)]) -> Res<()> {
    let m = &mut sys.members[d];
    for (name, v) in parameters {
        crate::master::set_value(&mut m.inst, m.fmu.vr(name)?, v)?;
    }
    Ok(())
}

/// Loads the mission system with its fault instances, its stop time `extend_s` later.
pub fn fault_plan(system_file: &Path, fmu_dir: &Path, extend_s: f64) -> Res<Plan> {
    let mut spec = system::with_fault_instances(SystemSpec::load(system_file)?)
        .map_err(|e| format!("{}: {e}", system_file.display()))?;
    if !(extend_s >= 0.0 && extend_s.is_finite()) {
        return Err(format!("--extend {extend_s}: must be finite and >= 0").into());
    }
    spec.stop += extend_s;
    let base = system_file.parent().unwrap_or(Path::new("."));
    Ok(Plan::new(spec, &system_file.display().to_string(), base, fmu_dir)?)
}

/// A case flown: the branch's record and wall time, and with `--verify` the run from t = 0 and its wall time.
type Flown = (RunRecord, f64, Option<(RunRecord, f64)>);

/// `harness campaign faults`: flies the matrix and writes `out`; returns the printed summary.
pub fn command(cfg: &FaultCampaign, fmu_dir: &Path, out: &Path) -> Res<String> {
    let start = Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let plan = fault_plan(&cfg.system_file, fmu_dir, cfg.extend_s)?;
    let q_t0 = target_attitude(&plan)?;
    let seed = cfg.seed;
    let cases: Vec<Case> = cases::matrix()
        .into_iter()
        .filter(|c| cfg.only.is_empty() || cfg.only.iter().any(|o| c.id.contains(o)))
        .collect();
    if cases.is_empty() {
        return Err(format!("--case {:?}: no case of the matrix matches", cfg.only).into());
    }

    // Nominal, to place the faults.
    let t0 = Instant::now();
    let nominal = crate::mission::run_one(&plan, q_t0, seed, 0, None)?;
    let nominal_wall = t0.elapsed().as_secs_f64();
    let contact = nominal.samples.iter().position(|s| s.status == 3);
    let docked_centre = match contact {
        Some(k) if nominal.result.end == crate::mission::judge::End::Docked => {
            nalgebra::Vector3::from(nominal.samples[k].x_lvlh).norm()
        }
        _ => return Err(format!("the nominal run does not dock: {}", nominal.result.reasons).into()),
    };
    let placed: Vec<Placed> = cases
        .into_iter()
        .map(|case| {
            let at = case.trigger.find(&nominal.samples).ok_or_else(|| {
                format!("case {}: its fault time ({}) is not reached in the nominal run", case.id, case.trigger.label())
            })?;
            let (fmu, axis) = match case.inject {
                Inject::Fault { path, axis, .. } => {
                    (plan.index(path.instance())?, axis.at(&nominal.samples[at.saturating_sub(1)]))
                }
                Inject::InitialRate(_) => (plan.index("dynamics")?, [0.0; 3]),
            };
            let parameters = parameters(&case.inject, nominal.samples[at].t, axis, q_t0);
            Ok(Placed { case, at, fmu, parameters })
        })
        .collect::<Result<_, Box<dyn std::error::Error + Send + Sync>>>()?;

    // Nominal again, saving the state before each fault.
    let t1 = Instant::now();
    let mut points: Vec<usize> = placed.iter().filter(|p| p.at > 0).map(|p| p.at - 1).collect();
    points.sort_unstable();
    points.dedup();
    let mut sys = start_run(&plan, q_t0, seed, 0)?;
    let flight = Flight::new(&plan, &sys)?;
    let mut track = Track::default();
    let mut saved: Vec<(usize, Track, Snapshot)> = Vec::new();
    for &k in &points {
        if flight.fly(&mut sys, &mut track, Some(k), None)? != Leg::Paused {
            return Err(format!("the nominal run ended before sample {k}, where a fault was placed").into());
        }
        saved.push((k, track.clone(), sys.save()?));
    }
    flight.fly(&mut sys, &mut track, None, None)?;
    flight.finish(&mut sys, track, 0, 0.0)?;
    drop(sys);
    let nominal_wall_2 = t1.elapsed().as_secs_f64();

    // The branches.
    let pb = progress_bar(placed.len() as u64);
    let from_start = |p: &Placed| -> Res<(RunRecord, f64)> {
        let wall = Instant::now();
        let mut plan = plan.clone();
        for (name, v) in &p.parameters {
            plan.set_parameter(p.fmu, name, v.clone())?;
        }
        let r = crate::mission::run_one(&plan, q_t0, seed, 0, None)?;
        Ok((r, wall.elapsed().as_secs_f64()))
    };
    let branch = |p: &Placed| -> Res<(RunRecord, f64)> {
        if p.at == 0 {
            return from_start(p);
        }
        let wall = Instant::now();
        let (_, track, snap) = saved.iter().find(|(k, ..)| *k == p.at - 1).expect("a state saved per fault point");
        let mut sys = start_run(&plan, q_t0, seed, 0)?;
        sys.restore(snap)?;
        tune(&mut sys, p.fmu, &p.parameters)?;
        let flight = Flight::new(&plan, &sys)?;
        let mut track = track.clone();
        flight.fly(&mut sys, &mut track, None, None)?;
        let r = flight.finish(&mut sys, track, 0, wall.elapsed().as_secs_f64())?;
        Ok((r, wall.elapsed().as_secs_f64()))
    };
    let flown: Vec<Flown> = placed
        .par_iter()
        .progress_with(pb.clone())
        .map(|p| {
            let (b, wb) = branch(p).map_err(|e| format!("case {} (branch): {e}", p.case.id))?;
            // A case at t = 0 is flown from the start anyway: nothing to verify.
            let full = if cfg.verify && p.at > 0 {
                Some(from_start(p).map_err(|e| format!("case {} (from t = 0): {e}", p.case.id))?)
            } else {
                None
            };
            Ok((b, wb, full))
        })
        .collect::<Result<_, String>>()?;
    pb.finish_and_clear();

    let mut results = Vec::new();
    for (p, (b, wb, full)) in placed.iter().zip(&flown) {
        let identical = match full {
            Some((f, _)) => Some(record_bytes(b)? == record_bytes(f)?),
            None => None,
        };
        results.push(CaseResult {
            id: p.case.id.clone(),
            what: p.case.what,
            severity: p.case.severity.clone(),
            trigger: p.case.trigger.label(),
            fault_t_s: nominal.samples[p.at].t,
            verdict: verdict::judge(b, docked_centre, p.case.thrust_left()),
            branch_wall_s: *wb,
            // A case at t = 0 is its own run from the start.
            from_start_wall_s: full.as_ref().map(|f| f.1).or((cfg.verify && p.at == 0).then_some(*wb)),
            bit_identical: identical,
        });
    }
    let branched_cost = nominal_wall + nominal_wall_2 + results.iter().map(|r| r.branch_wall_s).sum::<f64>();
    let from_start_cost: Option<f64> = results.iter().map(|r| r.from_start_wall_s).sum();
    let summary = FaultSummary {
        system_file: cfg.system_file.display().to_string(),
        seed,
        stop_s: plan.spec.stop,
        cases: results.len(),
        passed: results.iter().filter(|r| r.verdict.pass).count(),
        cams: results.iter().filter(|r| r.verdict.cam_t_s.is_some()).count(),
        contacts_outside_tolerance: results.iter().filter(|r| r.verdict.contact_outside_tolerance).count(),
        nominal: format!("docked, {:.1} mm at {} s", nominal.result.dock_pos_m * 1e3, nominal.result.t_end_s),
        nominal_wall_s: [nominal_wall, nominal_wall_2],
        branched_cost_s: branched_cost,
        from_start_cost_s: from_start_cost,
        speed_up: from_start_cost.map(|c| c / branched_cost),
        bit_identical: cfg.verify.then(|| results.iter().filter(|r| r.bit_identical == Some(true)).count()),
        branched: placed.iter().filter(|p| p.at > 0).count(),
        wall_s: start.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
        results,
    };
    let records: Vec<RunRecord> = flown.into_iter().map(|f| f.0).collect();
    outputs::write(out, &summary, &records)?;
    Ok(outputs::text(out, &summary))
}

mod outputs;
