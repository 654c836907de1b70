//! `harness campaign …` subcommands.

use super::approach::{self, approach_command, approach_merge, approach_shard, ApproachCampaign};
use super::radionav::{self, radionav_command, radionav_merge, radionav_shard, RadionavCampaign};
use super::shard::{self, Kind, Shard};
use super::{default_system_file, nav_command, nav_merge, nav_shard, NavCampaign, Sweep};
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
        /// System file (JSON): every FMU parameter is its own (or the FMU's default); --sweep points and
        /// --duration replace the file's value, printed and recorded in summary.json.
        #[arg(long, default_value_os_t = default_system_file())]
        system: PathBuf,
        /// Also write run 0's navigation inputs/outputs (navigation_io.csv) and parameters into this folder.
        #[arg(long)]
        record: Option<PathBuf>,
        /// Run only shard k of M (run indices i with i % M == k - 1) and write its records and manifest into
        /// `<runs-dir>/<name>/` for `harness campaign merge`.
        #[arg(long)]
        shard: Option<Shard>,
    },
    /// Closed-loop closing, HP3 hold and final translation on sensors and estimators (paper §5.1.3, Table 2, Figs. 11–12;
    /// issue 5): docking errors, |v| inside the FAS, exchanged angular momentum, per-phase ΔV. Results in
    /// `<runs-dir>/<name>/`.
    Approach {
        /// Run name (alias --out).
        #[arg(long, alias = "out", default_value = "approach")]
        name: String,
        /// Monte Carlo runs.
        #[arg(long, default_value_t = 50)]
        runs: usize,
        /// Master seed (markers, pixel noise and initial estimate errors of run r derive from it and r).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads (default: all cores). Results do not depend on it.
        #[arg(long)]
        threads: Option<usize>,
        /// System file (JSON): every FMU parameter is its own (or the FMU's default).
        #[arg(long, default_value_os_t = approach::default_system_file())]
        system: PathBuf,
        /// Also write run 0's guidance inputs/outputs (guidance_io.csv) and parameters into this folder.
        #[arg(long)]
        record: Option<PathBuf>,
        /// Run only shard k of M (run indices i with i % M == k - 1) and write its records and manifest into
        /// `<runs-dir>/<name>/` for `harness campaign merge`.
        #[arg(long)]
        shard: Option<Shard>,
    },
    /// Radiometric navigation Monte Carlo (paper §5.2.1; issue 9): dynamics → ground stations → radiometric
    /// navigation at 100 km and at HP2 (1 km), NEES consistency and relative errors next to the §5.1.2–5.1.3
    /// design values. Results in `<runs-dir>/<name>/`.
    Radionav {
        /// Run name.
        #[arg(long, default_value = "radionav")]
        name: String,
        /// Monte Carlo runs per geometry.
        #[arg(long, default_value_t = 50)]
        runs: usize,
        /// Master seed (measurement noise and initial estimate errors of run r derive from it and r).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Worker threads (default: all cores). Results do not depend on it.
        #[arg(long)]
        threads: Option<usize>,
        /// Simulated time, s (default: the system file's stop time, 3 days).
        #[arg(long)]
        duration: Option<f64>,
        /// System file (JSON).
        #[arg(long, default_value_os_t = radionav::default_system_file())]
        system: PathBuf,
        /// Run only shard k of M (run indices i with i % M == k - 1) and write its records and manifest into
        /// `<runs-dir>/<name>/` for `harness campaign merge`.
        #[arg(long)]
        shard: Option<Shard>,
    },
    /// Safety campaign (issue 12; docs/faults.md): the fault matrix (missed HP2 braking, dead and stuck-on
    /// thrusters, camera dropout, marker outliers, overburn) over the whole mission, each case branched from the
    /// nominal run's saved FMU states and judged on the truth (contact, KOS, FAS, CAM). Results in
    /// `<runs-dir>/<name>/`: cases.csv, summary.json, matrix.png.
    Faults {
        #[arg(long, default_value = "faults")]
        name: String,
        /// Master seed of the mission run the faults are injected into (run 0 of `harness run --seed`).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Only the cases whose id contains this text (repeatable; default: the whole matrix).
        #[arg(long = "case")]
        cases: Vec<String>,
        /// Also fly every case from t = 0 and check it equals its branch bit for bit (measures the speed-up).
        #[arg(long)]
        verify: bool,
        /// Seconds added to the system file's stop time, so that a retry of the final translation after a CAM
        /// (its retreat, hold and a new 1 h translation) can end before the stop.
        #[arg(long, default_value_t = 10_800.0)]
        extend: f64,
        /// Worker threads (default: all cores). Results do not depend on it.
        #[arg(long)]
        threads: Option<usize>,
        /// The mission system file (JSON); the FaultInjection instances are inserted into its connections.
        #[arg(long, default_value_os_t = crate::mission::default_system_file())]
        system: PathBuf,
    },
    /// Merges the shard folders of one campaign (`--shard k/M` of `campaign approach|nav|radionav` or `design
    /// far-range`) into the outputs the local run writes: the same runs.csv, summary.json and figures, bit for
    /// bit (the wall time aside). Refuses missing or duplicate shards, shards of different seeds, runs, system
    /// files or harness versions, and corrupt record files. Results in `<runs-dir>/<name>/`.
    Merge {
        /// Shard folders (each with manifest.json and records.cbor).
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Run name of the merged results.
        #[arg(long, default_value = "merged")]
        name: String,
    },
}

/// Builds the global thread pool of `--threads`.
fn threads(n: Option<usize>) -> Result<(), String> {
    match n {
        Some(n) => {
            rayon::ThreadPoolBuilder::new().num_threads(n).build_global().map_err(|e| format!("--threads {n}: {e}"))
        }
        None => Ok(()),
    }
}

/// Prints a campaign's text or error.
fn report(name: &str, r: Result<String, Box<dyn std::error::Error + Send + Sync>>) -> ExitCode {
    match r {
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

/// Merges shard folders with the merge of the first shard's campaign kind.
fn merge(dirs: &[PathBuf], runs_dir: &Path, name: &str) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    let first = dirs.first().ok_or(shard::ShardError::NoShards)?;
    let out = runs_dir.join(name);
    match shard::read_manifest(first)?.kind {
        Kind::Approach => approach_merge(dirs, &out),
        Kind::Nav => nav_merge(dirs, &out),
        Kind::Radionav => radionav_merge(dirs, &out),
        Kind::FarRange => crate::design::far_range::merge(dirs, &out),
    }
}

pub fn main(what: Campaign, fmu_dir: &Path, runs_dir: &Path) -> ExitCode {
    match what {
        Campaign::Nav { name, runs, seed, sweep, threads: n, duration, system, record, shard } => {
            if runs == 0 || duration.is_some_and(|d| d.is_nan() || d <= 0.0) {
                eprintln!("error: --runs must be >= 1 and --duration > 0");
                return ExitCode::FAILURE;
            }
            if let Err(e) = threads(n) {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
            let name = name.unwrap_or_else(|| match sweep {
                None => "nav".into(),
                Some(Sweep::Sigma) => "nav_sigma".into(),
                Some(Sweep::Markers) => "nav_markers".into(),
            });
            let (out, cfg) = (runs_dir.join(&name), NavCampaign { runs, seed, duration, record });
            let r = match shard {
                Some(s) => nav_shard(&system, fmu_dir, &out, &cfg, sweep, s),
                None => nav_command(&system, fmu_dir, &out, &cfg, sweep),
            };
            report(&name, r)
        }
        Campaign::Approach { name, runs, seed, threads: n, system, record, shard } => {
            if runs == 0 {
                eprintln!("error: --runs must be >= 1");
                return ExitCode::FAILURE;
            }
            if let Err(e) = threads(n) {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
            let (out, cfg) = (runs_dir.join(&name), ApproachCampaign { runs, seed, record });
            let r = match shard {
                Some(s) => approach_shard(&system, fmu_dir, &out, &cfg, s),
                None => approach_command(&system, fmu_dir, &out, &cfg),
            };
            report(&name, r)
        }
        Campaign::Radionav { name, runs, seed, threads: n, duration, system, shard } => {
            if runs == 0 || duration.is_some_and(|d| d.is_nan() || d <= 0.0) {
                eprintln!("error: --runs must be >= 1 and --duration > 0");
                return ExitCode::FAILURE;
            }
            if let Err(e) = threads(n) {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
            let (out, cfg) = (runs_dir.join(&name), RadionavCampaign { runs, seed, duration });
            let r = match shard {
                Some(s) => radionav_shard(&system, fmu_dir, &out, &cfg, s),
                None => radionav_command(&system, fmu_dir, &out, &cfg),
            };
            report(&name, r)
        }
        Campaign::Faults { name, seed, cases, verify, extend, threads: n, system } => {
            if let Err(e) = threads(n) {
                return report(&name, Err(e.into()));
            }
            let cfg = crate::faults::FaultCampaign { system_file: system, seed, only: cases, verify, extend_s: extend };
            report(&name, crate::faults::command(&cfg, fmu_dir, &runs_dir.join(&name)))
        }
        Campaign::Merge { dirs, name } => report(&name, merge(&dirs, runs_dir, &name)),
    }
}
