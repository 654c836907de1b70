//! `harness campaign …` subcommands.

use super::{default_system_file, nav_command, NavCampaign, Sweep};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Subcommand)]
pub enum Campaign {
    /// Vision navigation Monte Carlo (paper §5.2.6; --sweep sigma: §5.2.7 Fig. 15; --sweep markers: §5.2.8
    /// Fig. 16). Results in `<runs-dir>/<name>/`.
    Nav {
        /// Run name (default: nav, nav_sigma or nav_markers).
        #[arg(long)]
        name: Option<String>,
        /// Monte Carlo runs per point.
        #[arg(long, default_value_t = 50)]
        runs: usize,
        /// Master seed (markers, pixel noise and initial errors of run r derive from it and r).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, value_enum)]
        sweep: Option<Sweep>,
        /// Worker threads (default: all cores). Results do not depend on it.
        #[arg(long)]
        threads: Option<usize>,
        /// Simulated time, s (default: the system file's stop time, 3800 s = 200 m → 10 m at 5 cm/s).
        #[arg(long)]
        duration: Option<f64>,
        /// System file (JSON).
        #[arg(long, default_value_os_t = default_system_file())]
        system: PathBuf,
        /// Also write run 0's navigation inputs/outputs (navigation_io.csv) and parameters into this folder.
        #[arg(long)]
        record: Option<PathBuf>,
    },
}

pub fn main(what: Campaign, fmu_dir: &Path, runs_dir: &Path) -> ExitCode {
    let Campaign::Nav { name, runs, seed, sweep, threads, duration, system, record } = what;
    if runs == 0 || duration.is_some_and(|d| !(d > 0.0)) {
        eprintln!("error: --runs must be >= 1 and --duration > 0");
        return ExitCode::FAILURE;
    }
    if let Some(n) = threads {
        if let Err(e) = rayon::ThreadPoolBuilder::new().num_threads(n).build_global() {
            eprintln!("error: --threads {n}: {e}");
            return ExitCode::FAILURE;
        }
    }
    let name = name.unwrap_or_else(|| match sweep {
        None => "nav".into(),
        Some(Sweep::Sigma) => "nav_sigma".into(),
        Some(Sweep::Markers) => "nav_markers".into(),
    });
    let out = runs_dir.join(&name);
    match nav_command(&system, fmu_dir, &out, &NavCampaign { runs, seed, duration, record }, sweep) {
        Ok(text) => {
            println!("campaign '{name}': {text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: campaign '{name}': {e}");
            ExitCode::FAILURE
        }
    }
}
