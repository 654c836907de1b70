//! The main job (`harness run`): the default target (9:2 NRHO apolune) and chaser (1 km on −V-bar) propagated over
//! one NRHO period through the CislunarDynamics FMU and the Rust importer, a check of the dynamics FMU on its own;
//! the closed-loop rendezvous from HP2 on sensors and estimators is `harness campaign approach` ([`crate::campaign::approach`]).
//! Writes `trajectory.csv`, `trajectory.png` and `summary.json` into the run directory.

use crate::fmi::{Fmu, Instance};
use crate::plot::{self, Series};
use crate::results::CsvWriter;
use cislunar::cr3bp::{NRHO_9_2, TU};
use std::path::Path;

/// Settings of the orbit run.
#[derive(Debug, Clone)]
pub struct OrbitRun {
    /// Propagated span in NRHO periods.
    pub periods: f64,
    /// Communication step, s.
    pub step: f64,
}

impl Default for OrbitRun {
    fn default() -> Self {
        Self { periods: 1.0, step: 600.0 }
    }
}

/// Outputs recorded at each communication point, in CSV column order.
const COLUMNS: &[&str] = &[
    "target.r[1]",
    "target.r[2]",
    "target.r[3]",
    "target.v[1]",
    "target.v[2]",
    "target.v[3]",
    "chaser.r[1]",
    "chaser.r[2]",
    "chaser.r[3]",
    "rel.x_lvlh[1]",
    "rel.x_lvlh[2]",
    "rel.x_lvlh[3]",
    "rel.v_lvlh[1]",
    "rel.v_lvlh[2]",
    "rel.v_lvlh[3]",
    "rel.range",
    "rel.range_rate",
    "target.q[1]",
    "target.q[2]",
    "target.q[3]",
    "target.q[4]",
    "target.shadow",
    "chaser.shadow",
];

/// Key numbers of the run, written to `summary.json`.
#[derive(Debug, Clone, serde::Serialize)]
pub struct OrbitSummary {
    pub fmu: String,
    pub epoch_tdb_s: f64,
    pub duration_s: f64,
    pub steps: usize,
    pub perilune_radius_km: f64,
    pub apolune_radius_km: f64,
    pub initial_range_m: f64,
    pub final_range_m: f64,
    pub max_range_m: f64,
    pub min_sunlit_fraction: f64,
    pub wall_time_s: f64,
}

fn column(rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = COLUMNS.iter().position(|c| *c == name).expect("recorded column") + 1;
    rows.iter().map(|r| r[i]).collect()
}

/// Runs the job and writes its files into `out`.
pub fn run(fmu_path: &Path, out: &Path, cfg: &OrbitRun) -> Result<OrbitSummary, Box<dyn std::error::Error>> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create run directory {}: {e}", out.display()))?;
    let fmu = Fmu::load(fmu_path)?;
    let vrs = fmu.vrs(COLUMNS)?;
    let mut inst: Instance = fmu.instantiate("orbit", false)?;
    let duration = cfg.periods * NRHO_9_2.period * TU;
    inst.setup_experiment(None, 0.0, Some(duration))?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let epoch = inst.get_real(&[fmu.vr("epoch")?])?[0];
    let steps = (duration / cfg.step).ceil() as usize;
    let mut rows = Vec::with_capacity(steps + 1);
    let mut record = |t: f64, inst: &mut Instance| -> Result<(), Box<dyn std::error::Error>> {
        let mut row = vec![t];
        row.extend(inst.get_real(&vrs)?);
        rows.push(row);
        Ok(())
    };
    record(0.0, &mut inst)?;
    let mut t = 0.0;
    for k in 0..steps {
        let t_next = (duration).min((k + 1) as f64 * cfg.step);
        inst.do_step(t, t_next - t, true)?;
        t = t_next;
        record(t, &mut inst)?;
    }
    inst.terminate()?;

    let mut header = vec!["t"];
    header.extend_from_slice(COLUMNS);
    let mut csv = CsvWriter::create(&out.join("trajectory.csv"), &header)?;
    for row in &rows {
        csv.row(row)?;
    }
    csv.finish()?;

    let radius: Vec<f64> = rows.iter().map(|r| (r[1] * r[1] + r[2] * r[2] + r[3] * r[3]).sqrt()).collect();
    let range = column(&rows, "rel.range");
    let km = |v: Vec<f64>| v.into_iter().map(|x| x / 1e3).collect::<Vec<_>>();
    let target = [km(column(&rows, "target.r[1]")), km(column(&rows, "target.r[2]")), km(column(&rows, "target.r[3]"))];
    let chaser = [km(column(&rows, "chaser.r[1]")), km(column(&rows, "chaser.r[2]")), km(column(&rows, "chaser.r[3]"))];
    let lvlh = [column(&rows, "rel.x_lvlh[1]"), column(&rows, "rel.x_lvlh[2]"), column(&rows, "rel.x_lvlh[3]")];
    plot::orbit_figure(
        &out.join("trajectory.png"),
        &[Series::new("target", &target), Series::new("chaser", &chaser)],
        &Series::new("chaser in target LVLH", &lvlh),
        &format!("Default target (9:2 NRHO) and chaser, {:.2} d from epoch {epoch:.0} s TDB", duration / 86_400.0),
    )?;

    let min_sun = column(&rows, "target.shadow").into_iter().chain(column(&rows, "chaser.shadow")).fold(1.0, f64::min);
    let summary = OrbitSummary {
        fmu: fmu_path.display().to_string(),
        epoch_tdb_s: epoch,
        duration_s: duration,
        steps,
        perilune_radius_km: radius.iter().cloned().fold(f64::INFINITY, f64::min) / 1e3,
        apolune_radius_km: radius.iter().cloned().fold(0.0, f64::max) / 1e3,
        initial_range_m: range[0],
        final_range_m: *range.last().expect("rows"),
        max_range_m: range.iter().cloned().fold(0.0, f64::max),
        min_sunlit_fraction: min_sun,
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    Ok(summary)
}
