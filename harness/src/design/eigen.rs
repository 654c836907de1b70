//! `harness design eigen`: paper Fig. 2 — the unstable eigenvector of the monodromy carried along the CR3BP
//! NRHO by the STM, position part and velocity part as arrows in the synodic x-z plane, plus the monodromy
//! eigenvalues; the same for the one-revolution STM of the FER4BP orbit at an apolune (quasi-periodic
//! construction of `cislunar::holding::local_spectrum`).

use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::constants::{DAY, DEFAULT_EPOCH};
use cislunar::cr3bp::{PeriodicOrbit, LU, MU, TU};
use cislunar::eigen::{direction_parts, Spectrum};
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::plant::{Model, Plant, Switches};
use cislunar::transition::{default_target, Config};
use cislunar::variational::{self, Augmented};
use std::path::Path;
use std::sync::Arc;

/// Key numbers.
#[derive(Debug, Clone, serde::Serialize)]
pub struct EigenSummary {
    pub eigenvalues_re_im: Vec<(f64, f64)>,
    pub lambda_u: f64,
    pub lambda_s: f64,
    pub centre_angle_deg: f64,
    pub decomposition_residual: f64,
    /// |δρ|/|δρ̇| (non-dimensional) of the unstable direction at apolune and at perilune.
    pub pos_vel_ratio_apolune: f64,
    pub pos_vel_ratio_perilune: f64,
    pub fer4bp_one_rev_eigenvalues_re_im: Vec<(f64, f64)>,
    pub fer4bp_lambda_u: f64,
}

/// Runs the subcommand with `samples` arrows per period.
pub fn run(
    orbit: &PeriodicOrbit,
    transition: &Config,
    samples: usize,
    runs: &Path,
    name: &str,
) -> Result<EigenSummary, Error> {
    let dir = out_dir(runs, name)?;
    let m = cislunar::periodic::monodromy(orbit, 1e-13)?;
    let spec = Spectrum::new(&m)?;
    let eph = Arc::new(Ephemeris::from_file(&bundled_path())?);
    let sc = default_target();
    let plant = Plant::new(Model::Cr3bp, DEFAULT_EPOCH, eph, sc, sc, Switches::default())?;
    let f = |_t: f64, y: &Augmented| variational::cr3bp_rhs_stm(y);
    let tol = variational::tolerances::<42>(1e-13, [1e-14, 1e-14], 1e-11);
    let mut w = CsvWriter::create(
        &dir.join("unstable_direction.csv"),
        &[
            "t_days",
            "x_km",
            "y_km",
            "z_km",
            "pos_syn_x",
            "pos_syn_y",
            "pos_syn_z",
            "vel_syn_x",
            "vel_syn_y",
            "vel_syn_z",
            "pos_norm_nd",
            "vel_norm_nd",
            "pos_lvlh_x",
            "pos_lvlh_y",
            "pos_lvlh_z",
            "vel_lvlh_x",
            "vel_lvlh_y",
            "vel_lvlh_z",
        ],
    )?;
    let (mut path, mut pos_arrows, mut vel_arrows) = (Vec::new(), Vec::new(), Vec::new());
    let (mut ratio_apo, mut ratio_peri) = (f64::NAN, f64::NAN);
    let arrow = 8000.0; // km
    for k in 0..=samples {
        let t = orbit.period * k as f64 / samples as f64;
        let (s, phi) = variational::propagate_stm(&f, tol, 0.0, &orbit.state(), t)?;
        let dir_t = phi * spec.unstable;
        let (r, _) = plant.synodic.to_mci(t * TU, &s);
        let a = plant.gravity(&r, &plant.bodies(t * TU));
        let (syn, lvlh) = direction_parts(&plant.synodic, t * TU, &s, &dir_t, &a);
        let km = |v: f64| v * LU / 1e3;
        let p = (km(s[0] - 1.0 + MU), km(s[2]));
        path.push(p);
        pos_arrows.extend([p, (p.0 + arrow * syn.pos[0], p.1 + arrow * syn.pos[2])]);
        vel_arrows.extend([p, (p.0 + arrow * syn.vel[0], p.1 + arrow * syn.vel[2])]);
        let ratio = syn.pos_norm / syn.vel_norm;
        if k == 0 {
            ratio_apo = ratio;
        }
        if 2 * k == samples {
            ratio_peri = ratio;
        }
        w.row(&[
            t * TU / DAY,
            km(s[0] - 1.0 + MU),
            km(s[1]),
            km(s[2]),
            syn.pos[0],
            syn.pos[1],
            syn.pos[2],
            syn.vel[0],
            syn.vel[1],
            syn.vel[2],
            syn.pos_norm,
            syn.vel_norm,
            lvlh.pos[0],
            lvlh.pos[1],
            lvlh.pos[2],
            lvlh.vel[0],
            lvlh.vel[1],
            lvlh.vel[2],
        ])?;
    }
    w.finish()?;
    // Ephemeris orbit: one-revolution spectrum at the second apolune.
    let target = Target::build(&Config { orbit: *orbit, ..*transition })?;
    let ls = target.spectrum(target.apolune(1.0)?)?;
    let circle: Vec<(f64, f64)> =
        (0..=120).map(|k| (k as f64 * std::f64::consts::TAU / 120.0).sin_cos()).map(|(s, c)| (c, s)).collect();
    let ev = |s: &Spectrum| s.eigenvalues.iter().map(|z| (z.re, z.im)).collect::<Vec<_>>();
    plot::panels(
        &dir.join("eigen.png"),
        "Unstable eigenvector along the NRHO (paper Fig. 2), synodic x-z, and monodromy eigenvalues",
        &[
            (
                "Position part",
                "x (km, Moon-centred)",
                "z (km)",
                vec![Line::new("orbit", path.clone()), Line::segments("unstable, position", pos_arrows)],
                true,
            ),
            (
                "Velocity part",
                "x (km, Moon-centred)",
                "z (km)",
                vec![Line::new("orbit", path), Line::segments("unstable, velocity", vel_arrows)],
                true,
            ),
            (
                "Eigenvalues",
                "Re",
                "Im",
                vec![
                    Line::new("unit circle", circle),
                    Line::markers("CR3BP monodromy", ev(&spec)),
                    Line::markers("FER4BP one revolution", ev(&ls.spectrum)),
                ],
                true,
            ),
        ],
    )?;
    let mut w = CsvWriter::create(&dir.join("eigenvalues.csv"), &["model", "re", "im", "modulus"])?;
    for (k, s) in [&spec, &ls.spectrum].iter().enumerate() {
        for z in &s.eigenvalues {
            w.row(&[k as f64, z.re, z.im, z.norm()])?;
        }
    }
    w.finish()?;
    let summary = EigenSummary {
        eigenvalues_re_im: ev(&spec),
        lambda_u: spec.lambda_u,
        lambda_s: spec.lambda_s,
        centre_angle_deg: spec.centre_angle().to_degrees(),
        decomposition_residual: spec.residual,
        pos_vel_ratio_apolune: ratio_apo,
        pos_vel_ratio_perilune: ratio_peri,
        fer4bp_one_rev_eigenvalues_re_im: ev(&ls.spectrum),
        fer4bp_lambda_u: ls.spectrum.lambda_u,
    };
    write_summary(&dir, &summary)?;
    Ok(summary)
}
