//! The `harness design …` subcommand group (clap) and its dispatch.

use super::far_range::FarRange;
use super::nrho::Nrho;
use super::{orbit, Error};
use crate::campaign::shard::Shard;
use cislunar::transition::Config;
use clap::{Args, Subcommand};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::process::ExitCode;

/// Target-orbit options shared by the design subcommands.
#[derive(Args, Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OrbitArgs {
    /// Run name: results go to `<runs-dir>/<name>/` (default: the subcommand name).
    #[arg(long)]
    #[serde(skip)]
    pub name: Option<String>,
    /// CR3BP seed orbit: 9:2 (default, docs/constants.md §NRHO) or 7d (the literal-reading variant).
    #[arg(long, default_value = "9:2")]
    pub orbit: String,
    /// Revolutions of the ephemeris transition (≥ 6).
    #[arg(long, default_value_t = 12)]
    pub revs: usize,
    /// Epoch of the CR3BP apolune mapped into the ephemeris, TDB seconds past J2000 (default 2027-01-01).
    #[arg(long, default_value_t = cislunar::constants::DEFAULT_EPOCH)]
    pub epoch: f64,
    /// Include cannonball SRP (with eclipses) in the FER4BP model.
    #[arg(long)]
    pub srp: bool,
}

impl OrbitArgs {
    pub fn config(&self) -> Result<Config, Error> {
        if self.revs < 6 {
            return Err(format!("--revs {} : the transition needs at least 6 revolutions", self.revs).into());
        }
        Ok(Config {
            orbit: orbit(&self.orbit)?,
            revolutions: self.revs,
            epoch: self.epoch,
            srp: self.srp,
            ..Config::default()
        })
    }
}

/// Options of `design far-range` (also the context of its shards: the merge rebuilds the run from them).
#[derive(Args, Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FarRangeArgs {
    #[command(flatten)]
    pub o: OrbitArgs,
    #[arg(long, default_value_t = 1000)]
    pub runs: usize,
    #[arg(long, default_value_t = 2021)]
    pub seed: u64,
    /// HP1 locations, days before aposelene (comma separated).
    #[arg(long, value_delimiter = ',', default_value = "0,0.5,1,1.5,2,2.5,3")]
    pub days_before: Vec<f64>,
    /// TOFs, days (comma separated).
    #[arg(long, value_delimiter = ',', default_value = "1.5,2,2.5,3,3.5")]
    pub tofs: Vec<f64>,
    /// Nominal Monte Carlo transfer: HP1 1.5 d before aposelene, TOF 2.5 d (HP0 4 d before aposelene,
    /// 0.7 d before perilune, on the radial phase of the centre plane, `--hp0-phase`; ΔV ≈ 133 m/s).
    /// Paper §5.1.1 / Fig. 6 place the rendezvous relative to the aposelene and Fig. 7a finds the HP1
    /// dispersion "clustered along the relative velocity direction".
    ///
    /// Measured (12 revolutions): the dispersion axis of a magnitude error of Δv₁ is, to first order,
    /// −(natural drift of HP0 over the TOF), and the arrival velocity ≈ −Φ_rv⁻ᵀ x₀, so they align when the
    /// natural HP0 motion stays along the line of sight. With HP0 on the −V-bar phase (the HP1 rule) the
    /// natural speed at 10 000 km (30–70 m/s away from perilune) is mostly across the line of sight and no
    /// transfer with TOF ≥ 1 d and ΔV < 300 m/s comes within 17° (sweep HP1 −1.5…3.5 d before aposelene ×
    /// TOF 0.5…5 d, both signs at HP0 and HP1); ≤ 10° needs TOF ≤ 0.6 d (ΔV 390–490 m/s). With the radial
    /// phase (only available within ~1 d of perilune, where the centre plane holds a state moving along its
    /// position) HP1 1.5–2 d before aposelene with TOF 2.5–3 d gives 3–9°; this nominal 3.2° (the other
    /// sign of HP0 gives 78°). The former default (2 d, 3 d, −V-bar phase) gave 70°.
    #[arg(long, default_value_t = 1.5)]
    pub nominal_days_before: f64,
    #[arg(long, default_value_t = 2.5)]
    pub nominal_tof: f64,
    /// Phase of HP0 in the centre plane.
    #[arg(long, value_enum, default_value = "radial")]
    pub hp0_phase: super::far_range::Hp0Phase,
    /// Run only the Monte Carlo runs of shard k of M (runs i with i % M == k - 1) and write their records and
    /// manifest into `<runs-dir>/<name>/` for `harness campaign merge` (which computes the ΔV grid).
    #[arg(long)]
    #[serde(skip)]
    pub shard: Option<Shard>,
}

impl FarRangeArgs {
    /// The run's settings.
    pub fn far_range(&self) -> Result<FarRange, Error> {
        Ok(FarRange {
            hp0_phase: self.hp0_phase,
            transition: self.o.config()?,
            days_before: self.days_before.clone(),
            tofs: self.tofs.clone(),
            nominal_days_before: self.nominal_days_before,
            nominal_tof: self.nominal_tof,
            runs: self.runs,
            seed: self.seed,
            sigma: 0.005,
        })
    }
}

/// Options of `design mission`.
#[derive(Args, Debug, Clone)]
pub struct MissionArgs {
    /// Run name: results go to `<runs-dir>/<name>/` (default: mission).
    #[arg(long)]
    pub name: Option<String>,
    /// CR3BP seed orbit: 9:2 (default) or 7d.
    #[arg(long, default_value = "9:2")]
    pub orbit: String,
    /// Revolutions of the ephemeris transition (≥ 6).
    #[arg(long, default_value_t = 12)]
    pub revs: usize,
    /// Epoch of the CR3BP apolune mapped into the ephemeris, TDB seconds past J2000 (default 2027-01-01).
    #[arg(long, default_value_t = cislunar::constants::DEFAULT_EPOCH)]
    pub epoch: f64,
    /// Leave SRP out of the transition (the mission's FMUs model it, so the design includes it by default).
    #[arg(long)]
    pub no_srp: bool,
    /// Revolution of the transition whose aposelene is the HP2 epoch.
    #[arg(long, default_value_t = 2.0)]
    pub rev: f64,
    /// HP1 arrival, days before that aposelene (§5.1.1, Fig. 6).
    #[arg(long, default_value_t = 1.5)]
    pub days_before: f64,
    /// Far-range TOF HP0 → HP1, days.
    #[arg(long, default_value_t = 2.5)]
    pub tof_far_days: f64,
    /// Close-range TOF HP1 → HP2, hours (Table 1: 20 h impulsive).
    #[arg(long, default_value_t = 20.0)]
    pub tof_close_h: f64,
    /// Also write the geometry into this mission system file (e.g. harness/systems/mission.json), keeping its
    /// connections and other parameters.
    #[arg(long)]
    pub write_system: Option<std::path::PathBuf>,
}

impl MissionArgs {
    pub fn design(&self) -> Result<super::mission::MissionDesign, Error> {
        let o =
            OrbitArgs { name: None, orbit: self.orbit.clone(), revs: self.revs, epoch: self.epoch, srp: !self.no_srp };
        for (flag, v) in [
            ("--days-before", self.days_before),
            ("--tof-far-days", self.tof_far_days),
            ("--tof-close-h", self.tof_close_h),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{flag} {v}: must be finite and > 0").into());
            }
        }
        if self.days_before * 24.0 <= self.tof_close_h {
            return Err(format!(
                "--days-before {} d: HP1 must be reached before the close range starts ({} h before the aposelene)",
                self.days_before, self.tof_close_h
            )
            .into());
        }
        Ok(super::mission::MissionDesign {
            transition: o.config()?,
            rev: self.rev,
            days_before: self.days_before,
            tof_far_days: self.tof_far_days,
            tof_close_h: self.tof_close_h,
            hp0_phase: super::far_range::Hp0Phase::Radial,
        })
    }
}

#[derive(Subcommand, Debug)]
pub enum Design {
    /// CR3BP and FER4BP target orbits (corrector, continuation, ephemeris transition).
    Nrho {
        #[command(flatten)]
        o: OrbitArgs,
        /// Period to continue the CR3BP family to, days (default: the chosen orbit's period).
        #[arg(long)]
        period_days: Option<f64>,
    },
    /// Paper Fig. 2: unstable eigenvector along the orbit and monodromy eigenvalues.
    Eigen {
        #[command(flatten)]
        o: OrbitArgs,
        #[arg(long, default_value_t = 36)]
        samples: usize,
    },
    /// Paper Fig. 3: CR3BP / ER3BP / FER4BP relative and absolute differences over 1 h, the gravity models with
    /// SRP off in every leg and SRP's share (FER4BP with − without SRP) as its own line; the summary states how
    /// the one initial MCI state enters each model. `--srp` designs the target orbit with SRP.
    CompareModels {
        #[command(flatten)]
        o: OrbitArgs,
    },
    /// Paper Fig. 6–7: HP0 → HP1 ΔV map and HP0-burn Monte Carlo.
    FarRange(FarRangeArgs),
    /// Paper Fig. 9 / Table 1: HP1 → HP2 two-impulse transfer.
    CloseRange {
        #[command(flatten)]
        o: OrbitArgs,
        #[arg(long, default_value_t = 20.0)]
        tof_h: f64,
    },
    /// Paper §5.1: the whole rendezvous geometry (HP0, HP1, HP2, epochs, phase durations) that
    /// `harness/systems/mission.json` flies.
    Mission(MissionArgs),
    /// Paper Fig. 8: passive safety from HP2 and along HP1 → HP2 with a missed braking burn.
    Safety {
        #[command(flatten)]
        o: OrbitArgs,
        #[arg(long, default_value_t = 20.0)]
        tof_h: f64,
    },
}

fn dispatch(d: Design, runs: &Path) -> Result<String, Error> {
    let start = std::time::Instant::now();
    let name = |o: &OrbitArgs, default: &str| o.name.clone().unwrap_or_else(|| default.to_string());
    let json = |v: &dyn erased::Json| v.json();
    let (n, text) = match d {
        Design::Nrho { o, period_days } => {
            let orbit = orbit(&o.orbit)?;
            let p = period_days.unwrap_or(orbit.period * cislunar::cr3bp::TU / 86_400.0);
            let n = name(&o, "nrho");
            (n.clone(), json(&super::nrho::run(&Nrho { orbit, period_days: p, transition: o.config()? }, runs, &n)?))
        }
        Design::Eigen { o, samples } => {
            if samples < 2 || samples % 2 == 1 {
                return Err(format!("--samples {samples}: must be even and ≥ 2 (perilune at the middle sample)").into());
            }
            let n = name(&o, "eigen");
            let cfg = o.config()?;
            (n.clone(), json(&super::eigen::run(&cfg.orbit, &cfg, samples, runs, &n)?))
        }
        Design::CompareModels { o } => {
            let n = name(&o, "compare-models");
            (n.clone(), json(&super::compare_models::run(&o.config()?, runs, &n)?))
        }
        Design::FarRange(args) => {
            let n = name(&args.o, "far-range");
            let cfg = args.far_range()?;
            match args.shard {
                Some(s) => (n.clone(), super::far_range::shard(&args, &cfg, runs, &n, s)?),
                None => (n.clone(), json(&super::far_range::run(&cfg, runs, &n)?)),
            }
        }
        Design::CloseRange { o, tof_h } => {
            let n = name(&o, "close-range");
            (n.clone(), json(&super::close_range::run(&o.config()?, tof_h, runs, &n)?))
        }
        Design::Mission(args) => {
            let n = args.name.clone().unwrap_or_else(|| "mission".to_string());
            let g = super::mission::run(&args.design()?, runs, &n)?;
            if let Some(p) = &args.write_system {
                super::mission::write_system(&g, p)?;
            }
            (n.clone(), json(&g))
        }
        Design::Safety { o, tof_h } => {
            let n = name(&o, "safety");
            (n.clone(), json(&super::safety::run(&o.config()?, tof_h, runs, &n)?))
        }
    };
    Ok(format!("{text}\nwrote {}/ in {:.2} s", runs.join(n).display(), start.elapsed().as_secs_f64()))
}

mod erased {
    /// Object-safe JSON rendering of the summaries.
    pub trait Json {
        fn json(&self) -> String;
    }
    impl<T: serde::Serialize> Json for T {
        fn json(&self) -> String {
            serde_json::to_string_pretty(self).unwrap_or_default()
        }
    }
}

/// Runs one design subcommand; errors are printed with their cause and give a failure exit code.
pub fn main(d: Design, runs: &Path) -> ExitCode {
    match dispatch(d, runs) {
        Ok(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: design: {e}");
            ExitCode::FAILURE
        }
    }
}
