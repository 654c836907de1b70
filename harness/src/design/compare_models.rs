//! `harness design compare-models`: paper Fig. 3 (§2.4) — a chaser 1 km from the target along the synodic x̂,
//! same inertial velocity, propagated 1 h in CR3BP, ER3BP and FER4BP (the 26-state plant of each model), near
//! aposelene and near periselene of the FER4BP target orbit.
//!
//! Initial-state mapping (the paper gives none, docs/conventions.md §Paper readings): every model starts from
//! the same dimensional MCI state — the FER4BP target at the apse epoch, the chaser displaced by 1 km along the
//! Earth→Moon direction of the ephemeris at that epoch (the synodic x̂, docs/conventions.md §Synodic) with
//! ẋ = 0 — and integrates it in MCI as it is. The models differ only in their primaries ([`MAPPING`]):
//! CR3BP puts the Earth on a circle of radius LU turning at 1/TU from its ephemeris direction at the epoch, in
//! the ephemeris Earth–Moon plane of that epoch (the synodic → MCI map of docs/conventions.md §Synodic, so the
//! CR3BP synodic state of the run is `SynodicMap::from_mci(0, r, v)`), ER3BP on the Kepler ellipse e = 0.0549
//! with perigee at the epoch (plant convention), both with the CR3BP split of GM; FER4BP takes Earth and Sun
//! from the ephemeris with the DE421 GMs.
//!
//! Reported, each as the max over the hour: the gravity-model difference — every leg with SRP off — of the
//! relative trajectories x_model − x_FER4BP and of the absolute target trajectories r_T,model − r_T,FER4BP; and,
//! as a separate line, SRP's share: FER4BP with cannonball SRP (with eclipses; target and chaser of
//! `cislunar::spacecraft` have different area-to-mass ratios) minus FER4BP without. With SRP left on in the
//! FER4BP leg alone, the differential SRP drift (≈ ½ Δa t², about 0.19 m) would hide the millimetre gravity
//! difference. The `--srp` option chooses, as in the other design subcommands, whether the target orbit of the
//! ephemeris transition is designed with SRP; it does not change the legs.

use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::frames::synodic_axes;
use cislunar::plant::{self, idx, Control, Model, Plant, State, Switches};
use cislunar::spacecraft::default_spacecraft;
use cislunar::transition::Config;
use nalgebra::Vector3;
use std::path::Path;

/// Sample interval and number of samples of the hour.
const DT: f64 = 60.0;
const STEPS: usize = 60;

/// How the common initial MCI state enters each model (written into summary.json).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Mapping {
    pub initial_state: &'static str,
    pub cr3bp: &'static str,
    pub er3bp: &'static str,
    pub fer4bp: &'static str,
}

/// The mapping of the module doc.
pub const MAPPING: Mapping = Mapping {
    initial_state: "one MCI state for every model: target r_T, v_T of the FER4BP target orbit at the apse epoch; \
        chaser x = 1000 m along the synodic x̂ (ephemeris Earth→Moon direction at that epoch), ẋ = 0 (same \
        inertial velocity); attitudes identity, at rest",
    cr3bp: "MCI state used as is; Earth on a circle of radius LU at rate 1/TU in the ephemeris Earth–Moon plane of \
        the epoch, starting on the ephemeris Earth direction (synodic → MCI map of docs/conventions.md §Synodic, \
        CR3BP synodic state = SynodicMap::from_mci(0, r, v)); GM_E, GM_M = (1 − μ, μ)·GM_total; no Sun, no SRP",
    er3bp: "MCI state used as is; Earth on a Kepler ellipse (e = 0.0549, a = LU, mean motion 1/TU) in the same \
        plane, at perigee at the epoch; CR3BP GMs; no Sun, no SRP",
    fer4bp: "MCI state used as is; Earth and Sun from the DE421 ephemeris, DE421 GMs; SRP off in the gravity \
        comparison, cannonball SRP with eclipses only in the SRP leg",
};

/// A value for each simplified model, as the difference to FER4BP.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PerModel {
    pub cr3bp: f64,
    pub er3bp: f64,
}

/// One case (apse) of the comparison.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Case {
    pub apse: String,
    /// Start of the hour, TDB seconds past J2000.
    pub epoch_tdb_s: f64,
    pub moon_distance_km: f64,
    /// Gravity models alone (SRP off in every leg): max over 1 h of |x_model − x_FER4BP|, m.
    pub gravity_relative_difference_m: PerModel,
    /// Gravity models alone: max over 1 h of |r_T,model − r_T,FER4BP|, m.
    pub gravity_absolute_divergence_m: PerModel,
    /// SRP's share: max over 1 h of |x_FER4BP+SRP − x_FER4BP|, m.
    pub srp_relative_difference_m: f64,
    /// SRP's share on the target path: max over 1 h of |r_T,FER4BP+SRP − r_T,FER4BP|, m.
    pub srp_absolute_divergence_m: f64,
    /// Chaser displacement from its start after 1 h in FER4BP without SRP (m), for scale.
    pub fer4bp_relative_drift_m: f64,
}

/// summary.json of the run.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Summary {
    pub mapping: Mapping,
    pub duration_s: f64,
    pub cases: Vec<Case>,
}

/// The common initial state at epoch `et`: the target on its FER4BP orbit, the chaser 1 km along the synodic x̂
/// with the target's inertial velocity.
pub fn initial_state(target: &Target, et: f64) -> Result<State, Error> {
    let x_t = target.traj.state_at(et)?;
    let b = target.eph.states_from_moon(et)?;
    let xhat: Vector3<f64> = synodic_axes(&b.earth_r, &b.earth_v).column(0).into_owned();
    let mut s0 = State::zeros();
    s0.fixed_rows_mut::<6>(idx::R_T).copy_from(&x_t);
    s0.fixed_rows_mut::<3>(idx::X).copy_from(&(xhat * 1000.0));
    s0[idx::Q_T + 3] = 1.0;
    s0[idx::Q_C + 3] = 1.0;
    Ok(s0)
}

/// Propagates `s0` from epoch `et` for the hour in `model` (SRP and eclipses as `srp`; they act in FER4BP only)
/// with the default spacecraft; returns the state at every sample, the start included.
pub fn propagate(model: Model, srp: bool, et: f64, target: &Target, s0: &State) -> Result<Vec<State>, Error> {
    let switches = Switches { srp, ..Switches::default() };
    let p = Plant::new(model, et, target.eph.clone(), default_spacecraft(0), default_spacecraft(1), switches)?;
    let mut ode = cislunar::integrate::Dop853::new(plant::tolerances(1e-12, [1e-4, 1e-9, 1e-12, 1e-12]));
    let mut s = *s0;
    let mut out = vec![s];
    for k in 0..STEPS {
        let (t0, t1) = (k as f64 * DT, (k + 1) as f64 * DT);
        s = p.propagate(&mut ode, t0, &s, t1, &Control::default(), &Control::default())?;
        out.push(s);
    }
    Ok(out)
}

/// |block of a − block of b| at every sample, for the 3-vector starting at `offset`.
pub fn differences(a: &[State], b: &[State], offset: usize) -> Vec<f64> {
    a.iter().zip(b).map(|(a, b)| (a.fixed_rows::<3>(offset) - b.fixed_rows::<3>(offset)).norm()).collect()
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

/// Difference curves of one case: CR3BP, ER3BP (gravity, SRP off) and SRP (FER4BP with − without), relative
/// (`x`) and absolute (`r_T`).
struct Curves {
    relative: [Vec<f64>; 3],
    absolute: [Vec<f64>; 3],
}

/// Runs the comparison (1 h, 60 s samples).
pub fn run(transition: &Config, runs: &Path, name: &str) -> Result<Summary, Error> {
    let dir = out_dir(runs, name)?;
    let target = Target::build(transition)?;
    let (_, apsides) = target.traj.sample(86_400.0)?;
    let find = |peri: bool| {
        apsides.iter().find(|a| a.perilune == peri && a.et > target.traj.span().0 + target.period).copied()
    };
    let mut cases = Vec::new();
    let mut curves = Vec::new();
    for (label, peri) in [("aposelene", false), ("periselene", true)] {
        let apse = find(peri).ok_or("no apse on the trajectory")?;
        let s0 = initial_state(&target, apse.et)?;
        let leg = |model, srp| propagate(model, srp, apse.et, &target, &s0);
        let (cr3bp, er3bp) = (leg(Model::Cr3bp, false)?, leg(Model::Er3bp, false)?);
        let (fer4bp, with_srp) = (leg(Model::Fer4bp, false)?, leg(Model::Fer4bp, true)?);
        let diff = |offset| [&cr3bp, &er3bp, &with_srp].map(|m| differences(m, &fer4bp, offset));
        let c = Curves { relative: diff(idx::X), absolute: diff(idx::R_T) };
        write_csv(&dir.join(format!("{label}.csv")), &c)?;
        cases.push(Case {
            apse: label.into(),
            epoch_tdb_s: apse.et,
            moon_distance_km: apse.radius / 1e3,
            gravity_relative_difference_m: PerModel { cr3bp: max(&c.relative[0]), er3bp: max(&c.relative[1]) },
            gravity_absolute_divergence_m: PerModel { cr3bp: max(&c.absolute[0]), er3bp: max(&c.absolute[1]) },
            srp_relative_difference_m: max(&c.relative[2]),
            srp_absolute_divergence_m: max(&c.absolute[2]),
            fer4bp_relative_drift_m: (fer4bp[STEPS].fixed_rows::<3>(idx::X) - s0.fixed_rows::<3>(idx::X)).norm(),
        });
        curves.push((format!("near {label}, {:.0} km from the Moon", apse.radius / 1e3), c));
    }
    plot_curves(&dir, &curves)?;
    let summary = Summary { mapping: MAPPING, duration_s: STEPS as f64 * DT, cases };
    write_summary(&dir, &summary)?;
    Ok(summary)
}

fn write_csv(path: &Path, c: &Curves) -> Result<(), Error> {
    let mut w = CsvWriter::create(
        path,
        &[
            "t_s",
            "gravity_rel_diff_cr3bp_m",
            "gravity_rel_diff_er3bp_m",
            "srp_rel_diff_fer4bp_m",
            "gravity_abs_div_cr3bp_m",
            "gravity_abs_div_er3bp_m",
            "srp_abs_div_fer4bp_m",
        ],
    )?;
    for k in 0..=STEPS {
        let mut row = vec![k as f64 * DT];
        row.extend(c.relative.iter().chain(&c.absolute).map(|v| v[k]));
        w.row(&row)?;
    }
    w.finish()?;
    Ok(())
}

/// compare_models.png: the relative-trajectory differences (Fig. 3's quantity) in mm; absolute_divergence.png:
/// the target-path divergences in m. One panel per apse, SRP's share as its own labelled curve.
fn plot_curves(dir: &Path, curves: &[(String, Curves)]) -> Result<(), Error> {
    let names = ["gravity: CR3BP − FER4BP", "gravity: ER3BP − FER4BP", "SRP: FER4BP with − without SRP"];
    let lines = |v: &[Vec<f64>; 3], scale: f64| {
        names
            .iter()
            .zip(v)
            .map(|(n, d)| Line::new(*n, d.iter().enumerate().map(|(k, y)| (k as f64 * DT / 60.0, y * scale)).collect()))
            .collect::<Vec<_>>()
    };
    let panels = |absolute: bool| {
        curves
            .iter()
            .map(|(label, c)| {
                let (v, y, scale) = if absolute {
                    (&c.absolute, "|Δr_T| target position (m)", 1.0)
                } else {
                    (&c.relative, "|Δx| relative position (mm)", 1e3)
                };
                (label.as_str(), "t (min)", y, lines(v, scale), false)
            })
            .collect::<Vec<_>>()
    };
    plot::panels(
        &dir.join("compare_models.png"),
        "Relative motion, chaser 1 km along synodic x, 1 h: difference to FER4BP (paper Fig. 3)",
        &panels(false),
    )?;
    plot::panels(
        &dir.join("absolute_divergence.png"),
        "Target path, 1 h: divergence from FER4BP (paper §2.4)",
        &panels(true),
    )?;
    Ok(())
}
