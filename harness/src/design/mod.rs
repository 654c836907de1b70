//! `harness design …`: the mission-design chain of paper §2.3–2.4 and §5.1.1–5.1.2 on the `cislunar` library
//! (periodic orbits, ephemeris transition, eigen-structure, holding points, impulsive transfers). Each
//! subcommand writes CSV data, PNG figures and `summary.json` into `runs/<name>/`.

pub mod cli;
pub mod close_range;
pub mod compare_models;
pub mod eigen;
pub mod far_range;
pub mod mission;
pub mod nrho;
pub mod safety;

use cislunar::cr3bp::{PeriodicOrbit, NRHO_7D, NRHO_9_2, TU};
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::holding::{self, LocalSpectrum};
use cislunar::plant::Plant;
use cislunar::targeting::Relative;
use cislunar::transition::{self, default_chaser, fer4bp_plant, Config, NodeTrajectory, Transition};
use std::path::Path;
use std::sync::Arc;

pub type Error = Box<dyn std::error::Error + Send + Sync>;

/// Target orbit choice (docs/constants.md §NRHO): the 9:2 NRHO (default) or the literal-reading 7.0 d member.
pub fn orbit(name: &str) -> Result<PeriodicOrbit, Error> {
    match name {
        "9:2" | "9-2" => Ok(NRHO_9_2),
        "7d" => Ok(NRHO_7D),
        other => Err(format!("unknown orbit '{other}' (use 9:2 or 7d)").into()),
    }
}

/// The FER4BP target: transition, continuous trajectory and the chaser's plant.
pub struct Target {
    pub eph: Arc<Ephemeris>,
    pub transition: Transition,
    pub traj: NodeTrajectory,
    pub chaser: Plant,
    /// CR3BP period, s (length of one revolution).
    pub period: f64,
}

impl Target {
    /// Runs the ephemeris transition of `cfg` and builds the trajectory.
    pub fn build(cfg: &Config) -> Result<Self, Error> {
        let eph = Arc::new(Ephemeris::from_file(&bundled_path())?);
        let tr = transition::transition(cfg, eph.clone())?;
        let traj = NodeTrajectory::new(tr.nodes.clone(), eph.clone(), cfg.srp)?;
        let chaser = fer4bp_plant(eph.clone(), traj.plant.epoch, default_chaser(), cfg.srp)?;
        Ok(Self { eph, period: cfg.orbit.period * TU, transition: tr, traj, chaser })
    }

    pub fn relative(&self) -> Relative<'_> {
        Relative { target: &self.traj.plant, chaser: &self.chaser }
    }

    /// FMU time of the trajectory plant for epoch `et`.
    pub fn t(&self, et: f64) -> f64 {
        et - self.traj.plant.epoch
    }

    /// Apolune epoch nearest to revolution `k` (counted from the start of the trajectory).
    pub fn apolune(&self, k: f64) -> Result<f64, Error> {
        Ok(holding::nearest_apolune(&self.traj, self.traj.span().0 + k * self.period)?)
    }

    /// Eigen-directions at `et`: the one-revolution spectrum at the nearest apolune, carried to `et` by the STM.
    pub fn spectrum(&self, et: f64) -> Result<LocalSpectrum, Error> {
        let apo = holding::nearest_apolune(&self.traj, et)?;
        let ls = holding::local_spectrum(&self.traj, apo, self.period)?;
        Ok(if apo == et { ls } else { holding::carry(&self.traj, &ls, et)? })
    }
}

/// Creates the run directory.
pub fn out_dir(runs: &Path, name: &str) -> Result<std::path::PathBuf, Error> {
    let d = runs.join(name);
    std::fs::create_dir_all(&d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    Ok(d)
}

/// Writes `value` as pretty JSON to `dir/summary.json`.
pub fn write_summary<T: serde::Serialize>(dir: &Path, value: &T) -> Result<(), Error> {
    let p = dir.join("summary.json");
    std::fs::write(&p, serde_json::to_string_pretty(value)?)
        .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    Ok(())
}
