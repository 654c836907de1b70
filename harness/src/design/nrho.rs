//! `harness design nrho`: the CR3BP target orbit (corrector, continuation to the period of docs/constants.md §NRHO) and
//! its FER4BP ephemeris transition (paper §2.4): Moon-centred and synodic plots, perilune/apolune table,
//! trajectory files (`fer4bp.csv`, `target.bin` — the patch points in the compact binary of
//! [`cislunar::transition::write_binary`]).

use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::constants::DAY;
use cislunar::cr3bp::{self, PeriodicOrbit, SynodicMap, TU};
use cislunar::eigen::Spectrum;
use cislunar::frames::synodic_axes;
use cislunar::integrate::Dop853;
use cislunar::periodic::{self, Settings};
use cislunar::transition::{self, Apsis, Config};
use nalgebra::Vector6;
use std::path::Path;

/// Settings.
#[derive(Debug, Clone)]
pub struct Nrho {
    pub orbit: PeriodicOrbit,
    /// Period to continue to, days (the tabulated orbit's own period by default).
    pub period_days: f64,
    pub transition: Config,
}

/// Key numbers.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NrhoSummary {
    pub cr3bp: periodic::OrbitSummary,
    pub corrector_iterations: usize,
    pub corrector_residual: f64,
    pub lambda_u: f64,
    pub stability_index: f64,
    pub revolutions: usize,
    pub patch_points: usize,
    pub newton_history_m_mps: Vec<(f64, f64)>,
    pub max_position_defect_m: f64,
    pub max_velocity_defect_mps: f64,
    pub first_node_shift_km: f64,
    pub perilune_km: Vec<f64>,
    pub apolune_km: Vec<f64>,
    pub span_days: f64,
    pub epoch_start_tdb_s: f64,
    pub wall_time_s: f64,
}

/// Runs the subcommand into `runs/<name>/`.
pub fn run(cfg: &Nrho, runs: &Path, name: &str) -> Result<NrhoSummary, Error> {
    let start = std::time::Instant::now();
    let dir = out_dir(runs, name)?;
    // CR3BP: correct a rounded seed, continue in z0 to the requested period.
    let set = Settings::default();
    let o = cfg.orbit;
    let seed = periodic::correct(
        &PeriodicOrbit {
            x0: (o.x0 * 100.0).round() / 100.0,
            z0: (o.z0 * 100.0).round() / 100.0,
            vy0: (o.vy0 * 100.0).round() / 100.0,
            period: o.period,
        },
        &set,
    )?;
    let target_period = cfg.period_days * DAY / TU;
    let dz = if target_period > seed.orbit.period { -0.001 } else { 0.001 };
    let (c, _) = periodic::continue_to_period(&seed, target_period, dz, &set)?;
    let sm = periodic::summary(&c);
    let spec = Spectrum::new(&periodic::monodromy(&c.orbit, 1e-13)?)?;
    // FER4BP transition from the corrected orbit.
    let tcfg = Config { orbit: c.orbit, ..cfg.transition };
    let target = Target::build(&tcfg)?;
    let tr = &target.transition;
    let (samples, apsides) = target.traj.sample(1800.0)?;
    let (pmax, vmax) = tr.final_defects.iter().fold((0.0_f64, 0.0_f64), |a, d| (a.0.max(d.0), a.1.max(d.1)));
    // Files.
    let mut w =
        CsvWriter::create(&dir.join("fer4bp.csv"), &["et_tdb_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"])?;
    for (et, s) in &samples {
        w.row(&[*et, s[0], s[1], s[2], s[3], s[4], s[5]])?;
    }
    w.finish()?;
    let mut w = CsvWriter::create(
        &dir.join("nodes.csv"),
        &["et_tdb_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "guess_dr_km", "defect_m", "defect_mps"],
    )?;
    for (k, n) in tr.nodes.iter().enumerate() {
        let (dp, dv) = if k > 0 { tr.final_defects[k - 1] } else { (0.0, 0.0) };
        let dr = (n.state - tr.guess[k].state).fixed_rows::<3>(0).norm() / 1e3;
        w.row(&[n.et, n.state[0], n.state[1], n.state[2], n.state[3], n.state[4], n.state[5], dr, dp, dv])?;
    }
    w.finish()?;
    let mut w = CsvWriter::create(&dir.join("apsides.csv"), &["et_tdb_s", "radius_km", "perilune"])?;
    for a in &apsides {
        w.row(&[a.et, a.radius / 1e3, a.perilune as u8 as f64])?;
    }
    w.finish()?;
    transition::write_binary(&dir.join("target.bin"), &tr.nodes, tcfg.srp)?;
    // CR3BP orbit over the same span, mapped to MCI with the epoch synodic axes rotating at 1/TU.
    let eph0 = target.eph.states_from_moon(tcfg.epoch)?;
    let map = SynodicMap { c0: synodic_axes(&eph0.earth_r, &eph0.earth_v) };
    let mut cr = Vec::new();
    let mut syn = Vec::new();
    let mut ode = Dop853::new(cislunar::variational::tolerances::<6>(1e-12, [1e-13, 1e-13], 0.0));
    let mut s: Vector6<f64> = c.orbit.state();
    let n = 400;
    let tend = tcfg.revolutions as f64 * c.orbit.period;
    for k in 0..=n {
        let t = tend * k as f64 / n as f64;
        if k > 0 {
            s = ode.propagate(&|_, x: &Vector6<f64>| cr3bp::rhs(x), tend * (k - 1) as f64 / n as f64, s, t)?.0;
        }
        let (r, _) = map.to_mci(t * TU, &s);
        cr.push([r[0] / 1e3, r[1] / 1e3, r[2] / 1e3]);
        syn.push([(s[0] - 1.0 + cr3bp::MU) * cr3bp::LU / 1e3, s[1] * cr3bp::LU / 1e3, s[2] * cr3bp::LU / 1e3]);
    }
    // FER4BP in the instantaneous synodic frame (Moon-centred, km).
    let mut fer_syn = Vec::new();
    for (et, x) in samples.iter().step_by(4) {
        let b = target.eph.states_from_moon(*et)?;
        let m = synodic_axes(&b.earth_r, &b.earth_v).transpose();
        let r = m * x.fixed_rows::<3>(0) / 1e3;
        fer_syn.push([r[0], r[1], r[2]]);
    }
    let fer: Vec<[f64; 3]> = samples.iter().map(|(_, x)| [x[0] / 1e3, x[1] / 1e3, x[2] / 1e3]).collect();
    let proj = |v: &[[f64; 3]], i: usize, j: usize| v.iter().map(|p| (p[i], p[j])).collect::<Vec<_>>();
    plot::panels(
        &dir.join("nrho.png"),
        &format!("Target NRHO: CR3BP {:.4} d and FER4BP transition ({} rev)", sm.period_days, tcfg.revolutions),
        &[
            (
                "Moon-centred J2000 X-Y",
                "X (km)",
                "Y (km)",
                vec![Line::new("CR3BP mapped", proj(&cr, 0, 1)), Line::new("FER4BP", proj(&fer, 0, 1))],
                true,
            ),
            (
                "Moon-centred J2000 X-Z",
                "X (km)",
                "Z (km)",
                vec![Line::new("CR3BP mapped", proj(&cr, 0, 2)), Line::new("FER4BP", proj(&fer, 0, 2))],
                true,
            ),
            (
                "Synodic (Moon-centred) x-z",
                "x (km)",
                "z (km)",
                vec![Line::new("CR3BP", proj(&syn, 0, 2)), Line::new("FER4BP", proj(&fer_syn, 0, 2))],
                true,
            ),
        ],
    )?;
    let radii =
        |p: bool| apsides.iter().filter(|a: &&Apsis| a.perilune == p).map(|a| a.radius / 1e3).collect::<Vec<_>>();
    let summary = NrhoSummary {
        cr3bp: sm,
        corrector_iterations: c.iterations,
        corrector_residual: c.residual,
        lambda_u: spec.lambda_u,
        stability_index: 0.5 * (spec.lambda_u.abs() + 1.0 / spec.lambda_u.abs()),
        revolutions: tcfg.revolutions,
        patch_points: tr.nodes.len(),
        newton_history_m_mps: tr.history.clone(),
        max_position_defect_m: pmax,
        max_velocity_defect_mps: vmax,
        first_node_shift_km: (tr.nodes[0].state - tr.guess[0].state).fixed_rows::<3>(0).norm() / 1e3,
        perilune_km: radii(true),
        apolune_km: radii(false),
        span_days: transition::span_days(&tr.nodes),
        epoch_start_tdb_s: tr.nodes[0].et,
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    write_summary(&dir, &summary)?;
    Ok(summary)
}
