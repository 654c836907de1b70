//! Radiometric navigation Monte Carlo (paper §5.2.1; issue 9 acceptance 3) through the Gauss-Seidel master:
//! CislunarDynamics → GroundStations → RadiometricNavigation, system file `harness/systems/radionav.json`. The
//! filter sees only the sensor's outputs; the errors are computed here from the plant's outputs and the filter's.
//!
//! Scenario: the default target (9:2 NRHO apolune at the default epoch) and the chaser at rest in LVLH on V-bar,
//! coasting, in two geometries ([`GEOMETRIES`]): HP0-like at 100 km and HP2 at 1 km (`-1000, 0, 0` LVLH as
//! `approach.json`), each over the system file's stop time (3 days) unless `--duration` replaces it. The system
//! file samples the tracking every 300 s (GroundStations `interval`) and keeps the cross-link up to 150 km
//! (`xlink.max_range`), so the 100 km geometry has it too.
//!
//! Per run r (0-based) with master seed s: the sensor's noise seed `seed = 100000 s + r` (GroundStations'
//! ChaCha8 seed); the filter's initial estimate = truth + N(0, P0) with the filter's `P0.var_r`,
//! `P0.var_v` (system file, else its defaults), from ChaCha8 `seed_from_u64(s ^ INIT_SALT)` stream r — the same
//! draws in both geometries. The campaign sets these and `chaser.x0_lvlh`; a system file that sets one of them is an
//! error. Runs are independent and collected in order: bit-identical results on any number of threads.
//!
//! Consistency: at every communication step the NEES of the absolute 12-state, `eᵀ P⁻¹ e` with P from the filter's
//! `cov[i,j]`, and of the relative 6-state (`D P Dᵀ`, D = [−I, I]), averaged over the runs and compared with the
//! two-sided 95 % band of χ²(dof·N)/N; the fraction of steps inside the band is reported (acceptance ≥ 80 %).
//! Accuracy: relative position and velocity errors in LVLH at the end, 3σ = 3 × RMS over the runs, next to the
//! paper's design values (§5.1.2: 100 m and 1 cm/s 3σ at HP2; §5.1.3: < 1 m and 0.1 cm/s at the 200 m FAS).

use super::shard::{self, Input, Kind, Manifest, Shard};
use super::stats::nees_bounds;
use super::{
    bundled_system_file, load, progress_bar, radionav_init, radionav_sigmas, run_seed, vec_params, Override, INIT_SALT,
};
use crate::master::{Plan, System, Value};
use crate::plot::{self, Line, Res as PlotRes};
use indicatif::ParallelProgressIterator;
use nalgebra::{SMatrix, SVector, Vector3};
use plotters::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// One geometry of the campaign: the chaser's initial LVLH position (at rest in LVLH).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Geometry {
    pub key: &'static str,
    pub label: &'static str,
    pub x_lvlh: [f64; 3],
}

/// HP0-like (100 km) and HP2 (1 km) on V-bar.
pub const GEOMETRIES: [Geometry; 2] = [
    Geometry { key: "hp0_100km", label: "HP0-like, 100 km on V-bar", x_lvlh: [-100_000.0, 0.0, 0.0] },
    Geometry { key: "hp2_1km", label: "HP2, 1 km on V-bar", x_lvlh: [-1000.0, 0.0, 0.0] },
];

/// The paper's navigation design values, 3σ: (where, position m, velocity m/s, section).
pub const DESIGN: [(&str, f64, f64, &str); 2] = [
    ("HP2 (1 km): keeps the 1 km KOS safe", 100.0, 0.01, "§5.1.2"),
    ("200 m FAS (final approach)", 1.0, 0.001, "§5.1.3"),
];

/// The system file of the radiometric navigation chain.
pub fn default_system_file() -> PathBuf {
    bundled_system_file("radionav.json")
}

/// Campaign settings.
#[derive(Debug, Clone)]
pub struct RadionavCampaign {
    pub runs: usize,
    pub seed: u64,
    /// Replaces the system file's stop time (s).
    pub duration: Option<f64>,
}

/// Per-step values of one run (the record a shard keeps).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Series {
    nees_abs: Vec<f64>,
    nees_rel: Vec<f64>,
    /// Relative position and velocity errors, truth − estimate, each in its LVLH frame.
    e_x: Vec<[f64; 3]>,
    e_v: Vec<[f64; 3]>,
    /// Filter 1σ of |x| (√trace of the relative position covariance).
    sigma_x: Vec<f64>,
    used: i64,
    rejected: i64,
    /// The filter's `valid` at the end.
    valid: bool,
}

/// End-of-run results (a row of `runs.csv`).
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    pub geometry: &'static str,
    pub run: usize,
    pub final_e_x_m: f64,
    pub final_e_v_mps: f64,
    pub final_sigma_x_m: f64,
    pub final_nees_abs: f64,
    pub final_nees_rel: f64,
    pub valid_at_end: bool,
    pub meas_used: i64,
    pub meas_rejected: i64,
}

/// Summary of one geometry.
#[derive(Debug, Clone, Serialize)]
pub struct GeometrySummary {
    pub geometry: Geometry,
    pub runs: usize,
    pub steps: usize,
    pub nees_abs_band: (f64, f64),
    pub nees_rel_band: (f64, f64),
    /// Fraction of the steps (t > 0) at which the run-averaged NEES lies inside its band.
    pub nees_abs_fraction_inside: f64,
    pub nees_rel_fraction_inside: f64,
    /// 3 × RMS over the runs at the end, per LVLH axis and of the norm.
    pub final_3sigma_x_lvlh_m: [f64; 3],
    pub final_3sigma_v_lvlh_mps: [f64; 3],
    pub final_3sigma_x_m: f64,
    pub final_3sigma_v_mps: f64,
    /// The filter's own 3σ of |x| at the end, mean over the runs.
    pub final_filter_3sigma_x_m: f64,
    pub meas_used: i64,
    pub meas_rejected: i64,
}

/// The NEES of the absolute error `e` (12) and of the relative error under `p`.
fn nees(e: &SVector<f64, 12>, p: &SMatrix<f64, 12, 12>) -> (f64, f64) {
    let er = SVector::<f64, 6>::from_fn(|k, _| e[k + 6] - e[k]);
    (crate::metrics::nees_or_nan(e, p), crate::metrics::nees_or_nan(&er, &crate::metrics::relative_covariance(p)))
}

/// One run of one geometry.
fn run_one(plan: &Plan, g: &Geometry, seed: u64, run: usize) -> Res<Series> {
    let (dyn_i, gs_i, nav_i) = (plan.index("dynamics")?, plan.index("ground")?, plan.index("radionav")?);
    let sd = radionav_sigmas(plan, nav_i)?;
    let mut sys = System::instantiate(plan, &format!("{}_r{run}", g.key))?;
    let x_lvlh = g.x_lvlh;
    sys.initialize(move |d, done| {
        let mut p: Vec<(String, Value)> = Vec::new();
        if d == dyn_i {
            p.extend(vec_params("chaser.x0_lvlh", &x_lvlh));
        }
        if d == gs_i {
            p.push(("seed".into(), run_seed(seed, run)));
        }
        if d == nav_i {
            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ INIT_SALT);
            rng.set_stream(run as u64);
            p.extend(radionav_init(&mut done[dyn_i], sd, &mut rng)?);
        }
        Ok(p)
    })?;
    let names = crate::metrics::covariance_names();
    let cov_refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let cov_vrs = plan.fmus[nav_i].vrs(&cov_refs)?;
    let state = |who: &str| [format!("{who}.r"), format!("{who}.v")];
    let abs_names: Vec<String> = ["target", "chaser"]
        .iter()
        .flat_map(|w| state(w))
        .flat_map(|n| (1..=3).map(move |k| format!("{n}[{k}]")))
        .collect();
    let abs_refs: Vec<&str> = abs_names.iter().map(String::as_str).collect();
    let (truth_vrs, est_vrs) = (plan.fmus[dyn_i].vrs(&abs_refs)?, plan.fmus[nav_i].vrs(&abs_refs)?);
    let rel = |a: &str, b: &str| -> Vec<String> {
        [a, b].iter().flat_map(|n| (1..=3).map(move |k| format!("{n}[{k}]"))).collect()
    };
    let truth_rel = rel("rel.x_lvlh", "rel.v_lvlh");
    let est_rel = rel("est.x_lvlh", "est.v_lvlh");
    let truth_rel_vrs = plan.fmus[dyn_i].vrs(&truth_rel.iter().map(String::as_str).collect::<Vec<_>>())?;
    let est_rel_vrs = plan.fmus[nav_i].vrs(&est_rel.iter().map(String::as_str).collect::<Vec<_>>())?;
    let count_vrs = plan.fmus[nav_i].vrs(&["meas.used", "meas.rejected"])?;
    let valid_vr = plan.fmus[nav_i].vrs(&["valid"])?;
    let mut s = Series::default();
    let mut sample = |sys: &mut System| -> Res<()> {
        let truth = sys.members[dyn_i].inst.get_real(&truth_vrs)?;
        let est = sys.members[nav_i].inst.get_real(&est_vrs)?;
        let c = sys.members[nav_i].inst.get_real(&cov_vrs)?;
        let p = crate::metrics::covariance(&c);
        let e = SVector::<f64, 12>::from_fn(|i, _| truth[i] - est[i]);
        let (a, r) = nees(&e, &p);
        s.nees_abs.push(a);
        s.nees_rel.push(r);
        let tr = sys.members[dyn_i].inst.get_real(&truth_rel_vrs)?;
        let er = sys.members[nav_i].inst.get_real(&est_rel_vrs)?;
        s.e_x.push(std::array::from_fn(|k| tr[k] - er[k]));
        s.e_v.push(std::array::from_fn(|k| tr[3 + k] - er[3 + k]));
        let trace = (0..3).map(|k| p[(k, k)] + p[(6 + k, 6 + k)] - 2.0 * p[(k, 6 + k)]).sum::<f64>();
        s.sigma_x.push(trace.max(0.0).sqrt());
        let counts = sys.members[nav_i].inst.get_integer(&count_vrs)?;
        s.used += i64::from(counts[0]);
        s.rejected += i64::from(counts[1]);
        s.valid = sys.members[nav_i].inst.get_boolean(&valid_vr)?[0];
        Ok(())
    };
    sample(&mut sys)?;
    while sys.advance()? {
        sample(&mut sys)?;
    }
    sys.terminate()?;
    Ok(s)
}

impl RunResult {
    /// The `runs.csv` row of run `run` of geometry `g`.
    fn of(g: &Geometry, run: usize, s: &Series) -> RunResult {
        let norm = |v: &[f64; 3]| Vector3::from(*v).norm();
        RunResult {
            geometry: g.key,
            run,
            final_e_x_m: norm(s.e_x.last().expect("samples")),
            final_e_v_mps: norm(s.e_v.last().expect("samples")),
            final_sigma_x_m: *s.sigma_x.last().expect("samples"),
            final_nees_abs: *s.nees_abs.last().expect("samples"),
            final_nees_rel: *s.nees_rel.last().expect("samples"),
            valid_at_end: s.valid,
            meas_used: s.used,
            meas_rejected: s.rejected,
        }
    }
}

/// Mean over the runs at each sample.
fn mean(series: &[Series], f: impl Fn(&Series) -> &Vec<f64>) -> Vec<f64> {
    let n = f(&series[0]).len();
    (0..n).map(|i| series.iter().map(|s| f(s)[i]).sum::<f64>() / series.len() as f64).collect()
}

/// 3 × RMS over the runs of the last sample of `f`, per axis, and of the norm.
fn three_sigma(series: &[Series], f: impl Fn(&Series) -> &Vec<[f64; 3]>) -> ([f64; 3], f64) {
    let n = series.len() as f64;
    let last = |s: &Series| *f(s).last().expect("samples");
    let axes = std::array::from_fn(|k| 3.0 * (series.iter().map(|s| last(s)[k].powi(2)).sum::<f64>() / n).sqrt());
    let norm = 3.0 * (series.iter().map(|s| Vector3::from(last(s)).norm_squared()).sum::<f64>() / n).sqrt();
    (axes, norm)
}

fn summarise(g: &Geometry, series: &[Series]) -> (GeometrySummary, [Vec<f64>; 2]) {
    let runs = series.len();
    let (abs, rel) = (mean(series, |s| &s.nees_abs), mean(series, |s| &s.nees_rel));
    let (ba, br) = (nees_bounds(12.0, runs), nees_bounds(6.0, runs));
    let inside = |v: &[f64], b: (f64, f64)| {
        let n = v.len() - 1;
        v[1..].iter().filter(|x| **x >= b.0 && **x <= b.1).count() as f64 / n.max(1) as f64
    };
    let (x3, x3n) = three_sigma(series, |s| &s.e_x);
    let (v3, v3n) = three_sigma(series, |s| &s.e_v);
    let summary = GeometrySummary {
        geometry: *g,
        runs,
        steps: abs.len() - 1,
        nees_abs_band: ba,
        nees_rel_band: br,
        nees_abs_fraction_inside: inside(&abs, ba),
        nees_rel_fraction_inside: inside(&rel, br),
        final_3sigma_x_lvlh_m: x3,
        final_3sigma_v_lvlh_mps: v3,
        final_3sigma_x_m: x3n,
        final_3sigma_v_mps: v3n,
        final_filter_3sigma_x_m: 3.0 * series.iter().map(|s| *s.sigma_x.last().expect("samples")).sum::<f64>()
            / runs as f64,
        meas_used: series.iter().map(|s| s.used).sum(),
        meas_rejected: series.iter().map(|s| s.rejected).sum(),
    };
    (summary, [abs, rel])
}

/// The run-averaged NEES of one geometry against time with its 95 % band, log scale.
fn nees_figure(path: &Path, g: &GeometrySummary, t: &[f64], means: &[Vec<f64>; 2]) -> PlotRes {
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let hours = |v: &[f64]| t.iter().zip(v).skip(1).map(|(a, b)| (a / 3600.0, *b)).collect::<Vec<_>>();
    let band = |b: (f64, f64)| {
        let (t0, t1) = (t[1] / 3600.0, t[t.len() - 1] / 3600.0);
        vec![(t0, b.0), (t1, b.0), (t0, b.1), (t1, b.1)]
    };
    let lines = vec![
        Line::new("absolute NEES (12 dof), run mean", hours(&means[0])),
        Line::segments("95 % band, absolute", band(g.nees_abs_band)),
        Line::new("relative NEES (6 dof), run mean", hours(&means[1])),
        Line::segments("95 % band, relative", band(g.nees_rel_band)),
    ];
    let ((x0, x1), (lo, hi)) = plot::axes(&lines);
    let (lo, hi) = (lo.max(1e-3) * 0.8, hi * 1.2);
    let caption = format!("RadiometricNavigation NEES, {}, {} runs", g.geometry.label, g.runs);
    let mut c = plot::chart(&root, &caption, 22, 70, x0..x1, (lo..hi).log_scale())?;
    c.configure_mesh().x_desc("time, h").y_desc("NEES").draw().map_err(|e| e.to_string())?;
    plot::draw(&mut c, &lines)?;
    plot::legend(&mut c)?;
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// Relative position error norm of every run (grey) and the filter's 3σ (run mean), log scale.
fn error_figure(path: &Path, g: &GeometrySummary, t: &[f64], series: &[Series]) -> PlotRes {
    let root = BitMapBackend::new(path, (1000, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let curve = |v: Vec<f64>| {
        t.iter().zip(v).filter(|(_, y)| *y > 0.0).map(|(a, b)| (a / 3600.0, b)).collect::<Vec<(f64, f64)>>()
    };
    let mut lines: Vec<Line> = series
        .iter()
        .map(|s| Line::background(curve(s.e_x.iter().map(|e| Vector3::from(*e).norm()).collect())))
        .collect();
    let sig = mean(series, |s| &s.sigma_x).into_iter().map(|x| 3.0 * x).collect();
    lines.push(Line::new("filter 3-sigma of |x| (run mean)", curve(sig)));
    lines.push(Line::segments("100 m (HP2 design, 5.1.2)", vec![(0.0, 100.0), (t[t.len() - 1] / 3600.0, 100.0)]));
    let ((x0, x1), (lo, hi)) = plot::axes(&lines);
    let caption = format!("relative position error |x - x_est|, {}, {} runs", g.geometry.label, g.runs);
    let mut c = plot::chart(&root, &caption, 22, 70, x0..x1, (lo.max(hi * 1e-6) * 0.8..hi * 1.2).log_scale())?;
    c.configure_mesh().x_desc("time, h").y_desc("m").draw().map_err(|e| e.to_string())?;
    plot::draw(&mut c, &lines)?;
    plot::legend(&mut c)?;
    root.present().map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// What the summary reads from the system: the file as given, its step and stop time, and the `--duration`
/// override (the same in every shard).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RadionavContext {
    pub system_file: String,
    pub step: f64,
    pub stop: f64,
    pub overrides: Vec<Override>,
}

/// The context and the series of tasks `tasks`: task `i` is run `i % runs` of geometry `i / runs`; in parallel,
/// in task order.
fn run_tasks(
    system_file: &Path,
    fmu_dir: &Path,
    cfg: &RadionavCampaign,
    tasks: &[usize],
) -> Res<(RadionavContext, Vec<(usize, Series)>)> {
    let (plan, stop) = load(system_file, fmu_dir, cfg.duration)?;
    let pb = progress_bar(tasks.len() as u64);
    let series = tasks
        .par_iter()
        .progress_with(pb.clone())
        .map(|&i| {
            let (g, r) = (&GEOMETRIES[i / cfg.runs], i % cfg.runs);
            run_one(&plan, g, cfg.seed, r).map(|s| (i, s)).map_err(|e| format!("{} run {r}: {e}", g.key))
        })
        .collect::<Result<_, String>>()?;
    pb.finish_and_clear();
    let context = RadionavContext {
        system_file: system_file.display().to_string(),
        step: plan.fixed_step()?,
        stop: plan.spec.stop,
        overrides: stop.into_iter().collect(),
    };
    Ok((context, series))
}

/// `harness campaign radionav`: both geometries (every run as one shard), figures, `runs.csv`, `nees.csv` and
/// `summary.json` into `out`.
pub fn radionav_command(system_file: &Path, fmu_dir: &Path, out: &Path, cfg: &RadionavCampaign) -> Res<String> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let tasks = Shard::WHOLE.tasks(cfg.runs * GEOMETRIES.len());
    let (context, series) = run_tasks(system_file, fmu_dir, cfg, &tasks)?;
    radionav_outputs(out, cfg.seed, cfg.runs, &context, series.into_iter().map(|s| s.1).collect(), start, 0.0)
}

/// `harness campaign radionav --shard k/M`: runs the shard's tasks and writes its records and manifest into `out`.
pub fn radionav_shard(system_file: &Path, fmu_dir: &Path, out: &Path, cfg: &RadionavCampaign, s: Shard) -> Res<String> {
    let start = std::time::Instant::now();
    let total = cfg.runs * GEOMETRIES.len();
    let parameters = serde_json::json!({ "system_file": system_file.display().to_string(), "duration": cfg.duration });
    let man = Manifest::new(Kind::Radionav, cfg.seed, cfg.runs, total, vec![Input::of(system_file)?], parameters);
    let (context, tasks) = run_tasks(system_file, fmu_dir, cfg, &s.tasks(total))?;
    Ok(shard::write(out, man, s, start.elapsed().as_secs_f64(), &context, &tasks)?)
}

/// `harness campaign merge` of radionav shards: the local run's outputs from the shards' records.
pub fn radionav_merge(dirs: &[PathBuf], out: &Path) -> Res<String> {
    let start = std::time::Instant::now();
    let (man, wall, context, series) = shard::merge::<RadionavContext, Series>(dirs)?;
    radionav_outputs(out, man.seed, man.runs, &context, series, start, wall)
}

/// The outputs of both geometries from the runs' series in task order; the wall time is `start`'s elapsed time
/// plus `shard_wall_s` (the shards' own).
fn radionav_outputs(
    out: &Path,
    seed: u64,
    runs: usize,
    context: &RadionavContext,
    series: Vec<Series>,
    start: std::time::Instant,
    shard_wall_s: f64,
) -> Res<String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut summaries = Vec::new();
    let mut rows = Vec::new();
    let mut nees_cols: Vec<(String, Vec<f64>)> = Vec::new();
    let mut t = Vec::new();
    let mut it = series.into_iter();
    for g in &GEOMETRIES {
        let series: Vec<Series> = it.by_ref().take(runs).collect();
        rows.extend(series.iter().enumerate().map(|(r, s)| RunResult::of(g, r, s)));
        t = (0..series[0].nees_abs.len()).map(|i| i as f64 * context.step).collect();
        let (summary, means) = summarise(g, &series);
        nees_figure(&out.join(format!("nees_{}.png", g.key)), &summary, &t, &means)?;
        error_figure(&out.join(format!("rel_error_{}.png", g.key)), &summary, &t, &series)?;
        let [abs, rel] = means;
        nees_cols.push((format!("nees_abs_{}", g.key), abs));
        nees_cols.push((format!("nees_rel_{}", g.key), rel));
        summaries.push(summary);
    }
    let mut w = csv::Writer::from_path(out.join("runs.csv"))?;
    for r in &rows {
        w.serialize(r)?;
    }
    w.flush()?;
    let mut w = csv::Writer::from_path(out.join("nees.csv"))?;
    let mut header = vec!["t".to_string()];
    header.extend(nees_cols.iter().map(|c| c.0.clone()));
    w.write_record(&header)?;
    for (i, ti) in t.iter().enumerate() {
        let mut row = vec![format!("{ti}")];
        row.extend(nees_cols.iter().map(|c| format!("{:e}", c.1[i])));
        w.write_record(&row)?;
    }
    w.flush()?;
    let wall = shard_wall_s + start.elapsed().as_secs_f64();
    let hp2 = &summaries[1];
    let hp2_meets = hp2.final_3sigma_x_m <= DESIGN[0].1 && hp2.final_3sigma_v_mps <= DESIGN[0].2;
    let fas_meets = hp2.final_3sigma_x_m < DESIGN[1].1 && hp2.final_3sigma_v_mps < DESIGN[1].2;
    let handover = if fas_meets {
        "the radiometric dispersion at 1 km already meets the FAS values: vision navigation is not needed before docking"
            .to_string()
    } else {
        format!(
            "at 1 km the radiometric dispersion ({:.3} m, {:.3e} m/s 3-sigma) exceeds the FAS values (< 1 m, < 1e-3 m/s): \
             vision navigation must take over between HP2 and the FAS entry at 200 m (HP3), where the camera resolves \
             the target's markers (paper §5.2.2)",
            hp2.final_3sigma_x_m, hp2.final_3sigma_v_mps
        )
    };
    let overrides = &context.overrides;
    let summary = serde_json::json!({
        "system_file": context.system_file,
        "seed": seed,
        "runs": runs,
        "threads": rayon::current_num_threads(),
        "wall_time_s": wall,
        "overrides": overrides,
        "geometries": summaries,
        "design": DESIGN.iter().map(|d| serde_json::json!({
            "where": d.0, "position_3sigma_m": d.1, "velocity_3sigma_mps": d.2, "section": d.3,
        })).collect::<Vec<_>>(),
        "hp2_meets_design": hp2_meets,
        "meets_fas_values_at_hp2": fas_meets,
        "vision_handover": handover,
    });
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    let mut text = format!(
        "{} runs x {} geometries over {:.1} h in {wall:.1} s on {} threads\n",
        runs,
        GEOMETRIES.len(),
        context.stop / 3600.0,
        rayon::current_num_threads()
    );
    for s in &summaries {
        text += &format!(
            "  {}: NEES inside the 95 % band {:.1} % of steps (absolute, band [{:.2}, {:.2}]), {:.1} % (relative, \
             [{:.2}, {:.2}]); final relative error 3-sigma {:.3} m, {:.3e} m/s (LVLH axes {} m, {} m/s; \
             filter 3-sigma {:.3} m); {} measurements used, {} rejected\n",
            s.geometry.label,
            100.0 * s.nees_abs_fraction_inside,
            s.nees_abs_band.0,
            s.nees_abs_band.1,
            100.0 * s.nees_rel_fraction_inside,
            s.nees_rel_band.0,
            s.nees_rel_band.1,
            s.final_3sigma_x_m,
            s.final_3sigma_v_mps,
            s.final_3sigma_x_lvlh_m.map(|x| format!("{x:.3}")).join(" "),
            s.final_3sigma_v_lvlh_mps.map(|x| format!("{x:.2e}")).join(" "),
            s.final_filter_3sigma_x_m,
            s.meas_used,
            s.meas_rejected
        );
    }
    for d in &DESIGN {
        text += &format!("  paper {}: {} — {} m, {} m/s (3-sigma)\n", d.3, d.0, d.1, d.2);
    }
    text += &format!(
        "  HP2 {} the 100 m / 1 cm/s design values; {handover}\n",
        if hp2_meets { "meets" } else { "does NOT meet" }
    );
    for o in overrides {
        text += &format!("  override: {o}\n");
    }
    text += &format!("  wrote {}/{{summary.json, runs.csv, nees.csv, *.png}}", out.display());
    Ok(text)
}
