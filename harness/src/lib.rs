//! harness: the Rust FMI 2.0 master of cislunar-gnc and its command line.
//!
//! - [`fmi`] and [`master`] are the co-simulation engine, the crate `cosim` (harness/engine, its README.md),
//!   re-exported here:
//! - [`fmi`]: a thin FMI 2.0 Co-Simulation importer (load an `.fmu`, instantiate, step,
//!   get/set values and FMU states, collect the FMU's log).
//! - [`master`]: the co-simulation master (Gauss-Seidel or Jacobi, multi-rate, communication-step schedule,
//!   system snapshots, step rejection with rollback), running SSP 1.0 system files (JSON only as a converter input).
//! - [`campaign`]: Monte Carlo campaigns through the master (navigation §5.2.6–5.2.8, closed-loop approach §5.1.3).
//! - [`design`]: the mission-design chain (§2.3–2.4, §5.1.1–5.1.2) on the `cislunar` library.
//! - [`guidance_nlp`]: one guidance NLP (§3.1) solved on its own.
//! - [`metrics`]: navigation-error and docking metrics from the plant's truth and the estimators' outputs.
//! - [`ssp_cli`]: `harness ssp write|run` (SSP files from JSON systems, with a campaign run's parameters).
//! - [`system_lint`]: the flight-software boundary check of a system file (no plant output into navigation or
//!   guidance inputs).
//! - [`faults`]: the safety campaign, `harness campaign faults`: faults branched from the nominal mission's saved
//!   FMU states.
//! - [`mission`]: the main job, `harness run`: the whole rendezvous HP0 → docking in one co-simulation.
//! - [`plot`], [`results`]: PNG figures and CSV result files.
//! - [`report`]: the self-contained mission report, `report.html`.

pub mod campaign;
pub mod design;
pub mod faults;
pub mod guidance_nlp;
pub mod metrics;
pub mod mission;
pub mod plot;
pub mod process;
pub mod report;
pub mod results;
pub mod ssp_cli;
pub mod system_lint;

pub use cosim::{fmi, master};
