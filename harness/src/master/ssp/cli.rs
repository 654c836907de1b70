//! `harness ssp`: writes SSP files from JSON system files, and runs any system file, recording every output
//! (docs/ssp.md §Command line).

use super::export;
use crate::fmi::{Causality, VarType};
use crate::master::{load_system, Algorithm, MasterError, Plan, System};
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
    },
    /// Runs a system file (.ssp, .ssd or .json) and writes every output of every component, after
    /// initialisation and after each communication step, as CSV (Reals in shortest round-trip form).
    Run {
        /// The system file.
        system: PathBuf,
        /// CSV file to write.
        #[arg(long)]
        csv: PathBuf,
        /// Master algorithm, replacing the file's.
        #[arg(long, value_parser = ["gauss-seidel", "jacobi"])]
        algorithm: Option<String>,
        /// Stop time (s), replacing the file's.
        #[arg(long)]
        stop: Option<f64>,
    },
}

pub fn main(what: Ssp, fmu_dir: &Path) -> ExitCode {
    let result = match what {
        Ssp::Write { systems, out } => systems.iter().try_for_each(|json| {
            let dir = export(json, fmu_dir, &out)?;
            println!("{} -> {}", json.display(), dir.display());
            Ok(())
        }),
        Ssp::Run { system, csv, algorithm, stop } => run(&system, fmu_dir, &csv, algorithm.as_deref(), stop),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: ssp: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(
    system: &Path,
    fmu_dir: &Path,
    csv: &Path,
    algorithm: Option<&str>,
    stop: Option<f64>,
) -> Result<(), Box<dyn std::error::Error>> {
    let (mut ssd, fmus) = load_system(system, fmu_dir)?;
    match algorithm {
        Some("jacobi") => ssd.algorithm = Algorithm::Jacobi,
        Some(_) => ssd.algorithm = Algorithm::GaussSeidel,
        None => {}
    }
    if let Some(s) = stop {
        ssd.stop = s;
    }
    let plan = Plan::build(ssd, fmus)?;
    let file = std::fs::File::create(csv).map_err(|e| format!("{}: {e}", csv.display()))?;
    let mut out = std::io::BufWriter::new(file);
    record(&plan, &mut out)?;
    out.flush().map_err(|e| format!("{}: {e}", csv.display()))?;
    Ok(())
}

/// Runs `plan` to its stop and writes `time` and every output (`<component>.<variable>`, Real, Integer and
/// Boolean) after initialisation and after each step.
pub fn record(plan: &Plan, out: &mut impl Write) -> Result<(), Box<dyn std::error::Error>> {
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
    writeln!(out, "{}", header.join(","))?;
    let mut sys = System::instantiate(plan, "ssp")?;
    sys.initialize(|_, _| Ok(Vec::new()))?;
    loop {
        let mut row = vec![format!("{:?}", sys.t)];
        for (m, vars) in sys.members.iter_mut().zip(&outputs) {
            let fmi = |source| MasterError::Fmu { fmu: m.name.clone(), t: None, source };
            for (_, ty, vr) in vars {
                row.push(match ty {
                    VarType::Real => format!("{:?}", m.inst.get_real(&[*vr]).map_err(fmi)?[0]),
                    VarType::Integer => m.inst.get_integer(&[*vr]).map_err(fmi)?[0].to_string(),
                    _ => (m.inst.get_boolean(&[*vr]).map_err(fmi)?[0] as i32).to_string(),
                });
            }
        }
        writeln!(out, "{}", row.join(","))?;
        if !sys.advance()? {
            break;
        }
    }
    sys.terminate()?;
    Ok(())
}
