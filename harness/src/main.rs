//! `harness`: the cislunar-gnc command line. `harness run` is the main job (README).

use clap::{Parser, Subcommand};
use harness::orbit_run::{self, OrbitRun};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "harness", version, about = "cislunar-gnc: run the GNC FMUs through the Rust FMI 2.0 master")]
struct Cli {
    /// Folder holding the built .fmu files (`cargo xtask fmus`).
    #[arg(long, global = true, default_value_os_t = default_fmu_dir())]
    fmu_dir: PathBuf,
    /// Folder that receives `runs/<name>/`.
    #[arg(long, global = true, default_value = "runs")]
    runs_dir: PathBuf,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Main job: propagate the default target and chaser over one NRHO period through the dynamics FMU.
    Run {
        /// Run name: results go to `<runs-dir>/<name>/`.
        #[arg(long, default_value = "default")]
        name: String,
        /// Propagated span in 9:2 NRHO periods.
        #[arg(long, default_value_t = 1.0)]
        periods: f64,
        /// Communication step, s.
        #[arg(long, default_value_t = 600.0)]
        step: f64,
    },
    /// Mission design (paper §2.3–2.4, §5.1.1–5.1.2): NRHO, eigen-structure, model comparison, transfers.
    Design {
        #[command(subcommand)]
        what: harness::design::cli::Design,
    },
    /// Guidance NLPs of paper §3.1 / §5.1 solved on their own (problem and solution files).
    Guidance {
        #[command(subcommand)]
        what: harness::guidance_nlp::GuidanceCmd,
    },
    /// Monte Carlo campaigns through the Gauss-Seidel master (paper §5.2.6–5.2.8).
    Campaign {
        #[command(subcommand)]
        what: harness::campaign::cli::Campaign,
    },
}

fn default_fmu_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu")
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Design { what } => harness::design::cli::main(what, &cli.runs_dir),
        Command::Guidance { what } => harness::guidance_nlp::main(what, &cli.runs_dir),
        Command::Campaign { what } => harness::campaign::cli::main(what, &cli.fmu_dir, &cli.runs_dir),
        Command::Run { name, periods, step } => {
            if !(periods > 0.0 && step > 0.0) {
                eprintln!("error: --periods and --step must be > 0 (got {periods}, {step})");
                return ExitCode::FAILURE;
            }
            let fmu = cli.fmu_dir.join("CislunarDynamics.fmu");
            let out = cli.runs_dir.join(&name);
            match orbit_run::run(&fmu, &out, &OrbitRun { periods, step }) {
                Ok(s) => {
                    println!(
                        "run '{name}': {} steps over {:.3} d in {:.2} s",
                        s.steps,
                        s.duration_s / 86_400.0,
                        s.wall_time_s
                    );
                    println!(
                        "  target perilune radius {:.1} km, apolune radius {:.1} km",
                        s.perilune_radius_km, s.apolune_radius_km
                    );
                    println!(
                        "  chaser range {:.1} m -> {:.1} m (max {:.1} m)",
                        s.initial_range_m, s.final_range_m, s.max_range_m
                    );
                    println!("  wrote {}/{{trajectory.csv, trajectory.png, summary.json}}", out.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: run '{name}' ({}): {e}", fmu.display());
                    ExitCode::FAILURE
                }
            }
        }
    }
}
