//! `harness ssp`: writes SSP files from JSON system files, and runs any system file, recording every output
//! (docs/ssp.md §Command line).

use crate::campaign;
use crate::fmi::{Causality, VarType};
use crate::master::ssp::{export, write_files};
use crate::master::{load_system, Algorithm, MasterError, Plan, System};
use std::error::Error;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Subcommand)]
pub enum Ssp {
    /// Writes SystemStructure.ssd and the .ssv files of each JSON system file into <out>/<name>/ (`cargo xtask
    /// ssp` runs it on harness/systems/*.json).
    Write {
        /// JSON system files.
        #[arg(required = true)]
        systems: Vec<PathBuf>,
        /// Folder that receives <name>/SystemStructure.ssd.
        #[arg(long)]
        out: PathBuf,
        /// Write the parameters run RUN of seed SEED of a campaign sets at initialisation (`SEED:RUN`: seeds,
        /// target attitude, initial estimate drawn from truth, the system file's own), so that any master runs
        /// that run; components that start later keep the file's parameters.
        #[arg(long, value_name = "SEED:RUN", value_parser = seed_run)]
        campaign_run: Option<(u64, usize)>,
    },
    /// Runs a system file (.ssp, .ssd or .json) and writes every output of every component, after
    /// initialisation and after each communication step, as CSV (Reals in shortest round-trip form); without
    /// `--csv`, records nothing and prints the wall time of the steps alone (for BENCHMARKS.md).
    Run {
        /// The system file.
        system: PathBuf,
        /// CSV file to write.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Master algorithm, replacing the file's.
        #[arg(long, value_parser = ["gauss-seidel", "jacobi"])]
        algorithm: Option<String>,
        /// Stop time (s), replacing the file's.
        #[arg(long)]
        stop: Option<f64>,
        /// Step rejection (docs/fmi.md §Step rejection): a step an FMU discards is retried from every FMU's saved
        /// state in halved sub-steps, down to this floor (s).
        #[arg(long, value_name = "MIN_STEP")]
        rollback: Option<f64>,
        /// Print, per connection, whether the destination sees the source's value from t or from t + h under the
        /// system's algorithm and order (docs/fmi.md §Connection delays), then run.
        #[arg(long)]
        delay_report: bool,
    },
}

pub fn main(what: Ssp, fmu_dir: &Path) -> ExitCode {
    let result = match what {
        Ssp::Write { systems, out, campaign_run } => systems.iter().try_for_each(|json| {
            let dir = match campaign_run {
                None => export(json, fmu_dir, &out)?,
                Some((seed, run)) => export_run(json, fmu_dir, &out, seed, run)?,
            };
            println!("{} -> {}", json.display(), dir.display());
            Ok(())
        }),
        Ssp::Run { system, csv, algorithm, stop, rollback, delay_report } => {
            let opts = RunOptions { algorithm: algorithm.as_deref(), stop, rollback, delay_report };
            run(&system, fmu_dir, csv.as_deref(), &opts)
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: ssp: {e}");
            ExitCode::FAILURE
        }
    }
}

fn seed_run(s: &str) -> Result<(u64, usize), String> {
    let (a, b) = s.split_once(':').ok_or("give SEED:RUN, e.g. 1:0")?;
    Ok((a.parse().map_err(|e| format!("SEED '{a}': {e}"))?, b.parse().map_err(|e| format!("RUN '{b}': {e}"))?))
}

/// The SSP files of `json` with the parameters campaign run `run` of `seed` sets ([`campaign::start_run`]) in
/// its `.ssv` files, written into `out/<stem>/`.
fn export_run(json: &Path, fmu_dir: &Path, out: &Path, seed: u64, run: usize) -> Result<PathBuf, Box<dyn Error>> {
    let (mut ssd, fmus) = load_system(json, fmu_dir)?;
    let plan = Plan::build(ssd.clone(), fmus.clone())?;
    let q_t0 = campaign::target_attitude(&plan).map_err(|e| e.to_string())?;
    let mut sys = campaign::start_run(&plan, q_t0, seed, run).map_err(|e| e.to_string())?;
    sys.terminate()?;
    // A component that joins later gets the run's parameters at its start: it keeps the file's.
    let sets: Vec<_> = (0..plan.names.len())
        .map(|d| if sys.is_started(d) { sys.parameters[d].clone() } else { plan.parameters(d) })
        .collect();
    ssd.set_parameters(&fmus, &sets, &format!("run {run} of seed {seed}"));
    let dir = out.join(json.file_stem().ok_or_else(|| format!("{}: no file name", json.display()))?);
    write_files(&ssd, &dir)?;
    Ok(dir)
}

/// What `harness ssp run` replaces or adds to the system file.
struct RunOptions<'a> {
    algorithm: Option<&'a str>,
    stop: Option<f64>,
    rollback: Option<f64>,
    delay_report: bool,
}

fn run(system: &Path, fmu_dir: &Path, csv: Option<&Path>, o: &RunOptions) -> Result<(), Box<dyn std::error::Error>> {
    let (mut ssd, fmus) = load_system(system, fmu_dir)?;
    match o.algorithm {
        Some("jacobi") => ssd.algorithm = Algorithm::Jacobi,
        Some(_) => ssd.algorithm = Algorithm::GaussSeidel,
        None => {}
    }
    if let Some(s) = o.stop {
        ssd.stop = s;
    }
    let mut plan = Plan::build(ssd, fmus)?;
    plan.set_rollback(o.rollback)?;
    if o.delay_report {
        for c in plan.delay_report() {
            println!("{c}");
        }
    }
    let Some(csv) = csv else {
        return time_steps(&plan);
    };
    let mut out = csv::Writer::from_path(csv).map_err(|e| format!("{}: {e}", csv.display()))?;
    record(&plan, &mut out)?;
    out.flush().map_err(|e| format!("{}: {e}", csv.display()))?;
    Ok(())
}

/// Runs `plan` to its stop, recording nothing, and prints `steps <n> wall_s <s>`: the wall time of the
/// communication steps alone (instantiation and initialisation excluded).
fn time_steps(plan: &Plan) -> Result<(), Box<dyn std::error::Error>> {
    let mut sys = System::instantiate(plan, "ssp")?;
    sys.initialize(|_, _| Ok(Vec::new()))?;
    let start = std::time::Instant::now();
    while sys.advance()? {}
    let wall = start.elapsed().as_secs_f64();
    sys.terminate()?;
    println!("steps {} wall_s {wall:.6}", sys.steps());
    Ok(())
}

/// Runs `plan` to its stop and writes `time` and every output (`<component>.<variable>`, Real, Integer and
/// Boolean, booleans as 0 or 1) after initialisation and after each step, as CSV rows (names with commas quoted);
/// a component that has not started yet (a start time later than the row's) has empty cells.
pub fn record<W: Write>(plan: &Plan, out: &mut csv::Writer<W>) -> Result<(), Box<dyn std::error::Error>> {
    let outputs: Vec<Vec<(String, VarType, u32)>> = plan
        .fmus
        .iter()
        .map(|f| {
            f.model_description()
                .variables
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .filter(|v| matches!(v.ty, VarType::Real | VarType::Integer | VarType::Boolean))
                .map(|v| (v.name.clone(), v.ty, v.value_reference))
                .collect()
        })
        .collect();
    let mut header = vec!["time".to_string()];
    for (name, vars) in plan.names.iter().zip(&outputs) {
        header.extend(vars.iter().map(|v| format!("{name}.{}", v.0)));
    }
    out.write_record(&header)?;
    let mut sys = System::instantiate(plan, "ssp")?;
    sys.initialize(|_, _| Ok(Vec::new()))?;
    loop {
        let mut row = vec![format!("{:?}", sys.t)];
        let started: Vec<bool> = (0..outputs.len()).map(|d| sys.is_started(d)).collect();
        for ((m, vars), started) in sys.members.iter_mut().zip(&outputs).zip(started) {
            if !started {
                row.extend(vars.iter().map(|_| String::new()));
                continue;
            }
            let fmi = |source| MasterError::Fmu { fmu: m.name.clone(), t: None, source };
            for (_, ty, vr) in vars {
                row.push(match ty {
                    VarType::Real => format!("{:?}", m.inst.get_real(&[*vr]).map_err(fmi)?[0]),
                    VarType::Integer => m.inst.get_integer(&[*vr]).map_err(fmi)?[0].to_string(),
                    _ => (m.inst.get_boolean(&[*vr]).map_err(fmi)?[0] as i32).to_string(),
                });
            }
        }
        out.write_record(&row)?;
        if !sys.advance()? {
            break;
        }
    }
    sys.terminate()?;
    Ok(())
}
