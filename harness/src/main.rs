//! `harness`: the cislunar-gnc command line. `harness run` is the main job (README).

use clap::{Parser, Subcommand};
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
    /// Main job: the whole rendezvous of paper §5.1, HP0 (10 000 km) → docking, in one co-simulation of
    /// harness/systems/mission.json; writes report.html, summary.json and CSV time series into <runs-dir>/<name>/.
    Run(RunArgs),
    /// Soak: runs 0, 1, … of the mission system flown back to back in this one process on one thread, each record
    /// dropped once judged; writes soak.csv (per run: end, wall time, resident memory) and soak.json (memory growth
    /// after the warm-up, wall-time trend) into <runs-dir>/<name>/.
    Soak(SoakArgs),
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
    /// SSP 1.0 system files (docs/ssp.md): write them from JSON, run any system file recording every output.
    Ssp {
        #[command(subcommand)]
        what: harness::ssp_cli::Ssp,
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
        Command::Run(args) => run(args, &cli.fmu_dir, &cli.runs_dir),
        Command::Soak(args) => soak(args, &cli.fmu_dir, &cli.runs_dir),
        Command::Ssp { what } => harness::ssp_cli::main(what, &cli.fmu_dir),
    }
}

/// Options of `harness run`.
#[derive(clap::Args)]
struct RunArgs {
    /// Run name: results go to `<runs-dir>/<name>/`.
    #[arg(long, default_value = "mission")]
    name: String,
    /// System file to fly (default: the bundled harness/systems/mission.json).
    #[arg(long, default_value_os_t = harness::mission::default_system_file())]
    system: PathBuf,
    /// Monte Carlo runs (run r of seed s: sensor noise, marker positions, initial estimates and burn-execution
    /// errors drawn from streams r of seed s); 1 flies run 0 alone, with a progress bar of its phases.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    runs: u64,
    /// Master seed of the dispersions.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Fly only run K of the seed's Monte Carlo, alone and with every sample (to reproduce one run of a
    /// `--runs N` campaign: the same run K gives the same result).
    #[arg(long, value_name = "K", conflicts_with = "runs")]
    only_run: Option<u64>,
    /// Worker threads for the Monte Carlo (default: one per core); results are the same on any number.
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    threads: Option<u64>,
}

fn run(a: RunArgs, fmu_dir: &std::path::Path, runs_dir: &std::path::Path) -> ExitCode {
    if let Some(n) = a.threads {
        if let Err(e) = rayon::ThreadPoolBuilder::new().num_threads(n as usize).build_global() {
            eprintln!("error: run: --threads {n}: {e}");
            return ExitCode::FAILURE;
        }
    }
    let cfg = harness::mission::MissionRun {
        system_file: a.system.clone(),
        runs: a.runs as usize,
        seed: a.seed,
        only: a.only_run.map(|k| k as usize),
    };
    let out = runs_dir.join(&a.name);
    report("run", &a.name, &a.system, harness::mission::command(&cfg, fmu_dir, &out))
}

/// Prints a command's summary, or its error with the command, run name and system file.
fn report<E: std::fmt::Display>(cmd: &str, name: &str, system: &std::path::Path, r: Result<String, E>) -> ExitCode {
    match r {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {cmd} '{name}' ({}): {e}", system.display());
            ExitCode::FAILURE
        }
    }
}

/// Options of `harness soak`.
#[derive(clap::Args)]
struct SoakArgs {
    /// Run name: results go to `<runs-dir>/<name>/`.
    #[arg(long, default_value = "soak")]
    name: String,
    /// System file to fly (default: the bundled harness/systems/mission.json).
    #[arg(long, default_value_os_t = harness::mission::default_system_file())]
    system: PathBuf,
    /// Runs flown back to back (runs 0..N of the seed, as `harness run --runs N` draws them).
    #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(2..))]
    runs: u64,
    /// Master seed of the dispersions.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Runs before the memory reference point (at least 1, below --runs).
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u64).range(1..))]
    warmup: u64,
    /// Wall-time budget in hours: no run is started after it (e.g. `--hours 24 --runs 1000000` for a 24 h soak);
    /// --runs still caps the count.
    #[arg(long)]
    hours: Option<f64>,
}

fn soak(a: SoakArgs, fmu_dir: &std::path::Path, runs_dir: &std::path::Path) -> ExitCode {
    let cfg = harness::mission::soak::SoakRun {
        system_file: a.system.clone(),
        runs: a.runs as usize,
        seed: a.seed,
        warmup: a.warmup as usize,
        budget_s: a.hours.map(|h| h * 3600.0),
    };
    let out = runs_dir.join(&a.name);
    let progress = |r: &harness::mission::soak::SoakRow| {
        eprintln!(
            "soak: run {} {:?} in {:.2} s ({:.2} CPU-s), resident {:.1} MiB",
            r.run,
            r.end,
            r.wall_s,
            r.cpu_s,
            r.rss_bytes as f64 / 1048576.0
        )
    };
    report("soak", &a.name, &a.system, harness::mission::soak::command(&cfg, fmu_dir, &out, progress))
}
