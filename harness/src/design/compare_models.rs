//! `harness design compare-models`: paper Fig. 3 — a chaser 1 km from the target along the synodic x̂, same
//! inertial velocity, propagated 1 h in CR3BP, ER3BP and FER4BP (the 26-state plant of each model), near
//! aposelene and near periselene of the FER4BP target orbit.
//!
//! Mapping: every model starts from the same dimensional MCI state (the FER4BP target at the apse epoch, the
//! chaser displaced by 1 km along the instantaneous Earth→Moon direction); the CR3BP/ER3BP primaries are
//! anchored on the real Earth–Moon axes at that epoch (ER3BP: Earth at perigee at that epoch, plant
//! convention). Reported: (a) the difference of the relative trajectories x_model − x_FER4BP and (b) the
//! divergence of the absolute target trajectories r_T,model − r_T,FER4BP, both max over the hour.

use super::{out_dir, write_summary, Error, Target};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::frames::synodic_axes;
use cislunar::plant::{self, idx, Control, Model, Plant, State, Switches};
use cislunar::transition::{default_chaser, default_target, Config};
use nalgebra::Vector3;
use std::path::Path;

/// One case (apse) of the comparison.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Case {
    pub apse: String,
    pub moon_distance_km: f64,
    /// Max over 1 h of |x_model − x_FER4BP| (m): CR3BP, ER3BP.
    pub relative_difference_m: [f64; 2],
    /// Max over 1 h of |r_T,model − r_T,FER4BP| (m): CR3BP, ER3BP.
    pub absolute_divergence_m: [f64; 2],
    /// Chaser displacement from its start after 1 h in FER4BP (m), for scale.
    pub fer4bp_relative_drift_m: f64,
}

fn propagate(model: Model, et: f64, t: &Target, x0: &State, dt: f64, steps: usize) -> Result<Vec<State>, Error> {
    let p = Plant::new(model, et, t.eph.clone(), default_target(), default_chaser(), Switches::default())?;
    let mut ode = cislunar::integrate::Dop853::new(plant::tolerances(1e-12, [1e-4, 1e-9, 1e-12, 1e-12]));
    let mut s = *x0;
    let mut out = vec![s];
    for k in 0..steps {
        s = p.propagate(&mut ode, k as f64 * dt, &s, (k + 1) as f64 * dt, &Control::default(), &Control::default())?;
        out.push(s);
    }
    Ok(out)
}

/// Runs the comparison (1 h, 60 s samples).
pub fn run(transition: &Config, runs: &Path, name: &str) -> Result<Vec<Case>, Error> {
    let dir = out_dir(runs, name)?;
    let target = Target::build(transition)?;
    let (_, apsides) = target.traj.sample(86_400.0)?;
    let find = |peri: bool| {
        apsides.iter().find(|a| a.perilune == peri && a.et > target.traj.span().0 + target.period).copied()
    };
    let mut cases = Vec::new();
    let mut panels = Vec::new();
    let (dt, steps) = (60.0, 60);
    for (label, peri) in [("aposelene", false), ("periselene", true)] {
        let apse = find(peri).ok_or("no apse on the trajectory")?;
        let x_t = target.traj.state_at(apse.et)?;
        let b = target.eph.states_from_moon(apse.et)?;
        let xhat: Vector3<f64> = synodic_axes(&b.earth_r, &b.earth_v).column(0).into_owned();
        let mut s0 = State::zeros();
        s0.fixed_rows_mut::<6>(idx::R_T).copy_from(&x_t);
        s0.fixed_rows_mut::<3>(idx::X).copy_from(&(xhat * 1000.0));
        s0[idx::Q_T + 3] = 1.0;
        s0[idx::Q_C + 3] = 1.0;
        let runs_: Vec<Vec<State>> = [Model::Cr3bp, Model::Er3bp, Model::Fer4bp]
            .iter()
            .map(|m| propagate(*m, apse.et, &target, &s0, dt, steps))
            .collect::<Result<_, _>>()?;
        let mut w = CsvWriter::create(
            &dir.join(format!("{label}.csv")),
            &["t_s", "rel_diff_cr3bp_m", "rel_diff_er3bp_m", "abs_div_cr3bp_m", "abs_div_er3bp_m"],
        )?;
        let (mut rel, mut abs) = ([0.0_f64; 2], [0.0_f64; 2]);
        let (mut rel_lines, mut abs_lines) = (vec![Vec::new(), Vec::new()], vec![Vec::new(), Vec::new()]);
        for (k, f) in runs_[2].iter().enumerate().take(steps + 1) {
            let mut row = vec![k as f64 * dt];
            let mut ab = Vec::new();
            for m in 0..2 {
                let s = &runs_[m][k];
                let dr = (s.fixed_rows::<3>(idx::X) - f.fixed_rows::<3>(idx::X)).norm();
                let da = (s.fixed_rows::<3>(idx::R_T) - f.fixed_rows::<3>(idx::R_T)).norm();
                rel[m] = rel[m].max(dr);
                abs[m] = abs[m].max(da);
                rel_lines[m].push((k as f64, dr));
                abs_lines[m].push((k as f64, da));
                row.push(dr);
                ab.push(da);
            }
            row.extend(ab);
            w.row(&row)?;
        }
        w.finish()?;
        let drift = (runs_[2][steps].fixed_rows::<3>(idx::X) - s0.fixed_rows::<3>(idx::X)).norm();
        cases.push(Case {
            apse: label.into(),
            moon_distance_km: apse.radius / 1e3,
            relative_difference_m: rel,
            absolute_divergence_m: abs,
            fer4bp_relative_drift_m: drift,
        });
        let [r0, r1] = [std::mem::take(&mut rel_lines[0]), std::mem::take(&mut rel_lines[1])];
        let [a0, a1] = [std::mem::take(&mut abs_lines[0]), std::mem::take(&mut abs_lines[1])];
        panels.push((label, r0, r1, a0, a1));
    }
    let mut p = Vec::new();
    let titles = ["near aposelene", "near periselene"];
    for (k, (_, r0, r1, a0, a1)) in panels.into_iter().enumerate() {
        p.push((
            titles[k],
            "t (min)",
            "difference to FER4BP (m)",
            vec![
                Line::new("relative, CR3BP", r0),
                Line::new("relative, ER3BP", r1),
                Line::new("absolute, CR3BP", a0),
                Line::new("absolute, ER3BP", a1),
            ],
            false,
        ));
    }
    plot::panels(
        &dir.join("compare_models.png"),
        "Model comparison, chaser 1 km along synodic x, 1 h (paper Fig. 3)",
        &p,
    )?;
    write_summary(&dir, &cases)?;
    Ok(cases)
}
