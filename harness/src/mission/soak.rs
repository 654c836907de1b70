//! `harness soak`: the mission system flown run after run in one process, on one thread (issue 12 acceptance 6,
//! "many runs back to back in one process with flat memory and no slowdown").
//!
//! Runs 0, 1, … of one seed are flown as [`super::run_one`] flies them in `harness run`, and each run's record is
//! dropped once it is judged, so what stays resident from run to run is only what the master, the FMU libraries and
//! the allocator keep. After each run the soak reads the process's resident memory (`VmRSS` of
//! `/proc/self/status`) and the run's wall time. It writes `soak.csv` (one row per run) and `soak.json` (the
//! growth after the warm-up runs and the wall-time trend), docs/mission.md §Soak.

use super::judge::End;
use super::{run_one, Res};
use crate::campaign::{load_plan, target_attitude};
use crate::process::{cpu_time, heap_in_use_bytes, resident_bytes};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Settings of `harness soak`.
#[derive(Debug, Clone)]
pub struct SoakRun {
    pub system_file: PathBuf,
    pub runs: usize,
    pub seed: u64,
    /// Runs flown before the reference point of the memory growth, at least 1 (the allocator's arenas and the FMUs'
    /// first-use caches fill in them); the growth is measured from the end of run `warmup − 1`.
    pub warmup: usize,
    /// Wall-time budget: no run is started after this long (`None`: fly all `runs`), s. A run stopped so is still
    /// flown to its end; the soak needs more than `warmup` runs to report a growth.
    pub budget_s: Option<f64>,
}

/// One row of `soak.csv`.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SoakRow {
    pub run: usize,
    pub end: End,
    pub simulated_s: f64,
    pub wall_s: f64,
    /// CPU time (user + system) of the process over the run, s: the slowdown measure that does not depend on how
    /// much of a core a loaded machine gave the soak.
    pub cpu_s: f64,
    /// Resident memory of the process after the run (its record dropped), bytes.
    pub rss_bytes: u64,
    /// Heap in use after the run (`mallinfo2`, [`heap_in_use_bytes`]), bytes: a leak to the byte.
    pub heap_bytes: u64,
}

/// `soak.json`.
#[derive(Debug, Clone, Serialize)]
pub struct SoakSummary {
    pub system_file: String,
    pub seed: u64,
    pub runs: usize,
    pub warmup: usize,
    pub docked: usize,
    pub simulated_s: f64,
    pub wall_s: f64,
    /// Resident memory after the last warm-up run and after the last run, and the largest after any run, bytes.
    pub rss_after_warmup_bytes: u64,
    pub rss_last_bytes: u64,
    pub rss_max_bytes: u64,
    /// `rss_last_bytes − rss_after_warmup_bytes` (negative when memory was returned).
    pub rss_growth_bytes: i64,
    /// Heap in use after the last warm-up run and after the last run, bytes, and the least-squares slope of the heap
    /// in use against the run index after the warm-up, bytes per run: the leak per run, which times the runs of a day
    /// is what a 24 h soak would grow by.
    pub heap_after_warmup_bytes: u64,
    pub heap_last_bytes: u64,
    pub heap_slope_bytes_per_run: f64,
    /// Least-squares slope of the run wall time against the run index after the warm-up, s per run, and the mean
    /// run wall time over the same runs: no slowdown is a slope that is small against the mean.
    pub wall_slope_s_per_run: f64,
    pub wall_mean_s: f64,
    /// The same of the run CPU time.
    pub cpu_slope_s_per_run: f64,
    pub cpu_mean_s: f64,
}

/// Least-squares slope of `y` against its index.
fn slope(y: &[f64]) -> f64 {
    let n = y.len() as f64;
    if y.len() < 2 {
        return f64::NAN;
    }
    let xm = (n - 1.0) / 2.0;
    let ym = y.iter().sum::<f64>() / n;
    let (sxy, sxx) = y.iter().enumerate().fold((0.0, 0.0), |(sxy, sxx), (i, &v)| {
        let dx = i as f64 - xm;
        (sxy + dx * (v - ym), sxx + dx * dx)
    });
    sxy / sxx
}

/// Flies the soak; `on_run` sees each row as it is made (the CLI prints progress with it).
pub fn soak(cfg: &SoakRun, fmu_dir: &Path, mut on_run: impl FnMut(&SoakRow)) -> Res<(Vec<SoakRow>, SoakSummary)> {
    if cfg.warmup == 0 || cfg.warmup >= cfg.runs {
        return Err(format!("soak: --warmup {} must be at least 1 and below --runs {}", cfg.warmup, cfg.runs).into());
    }
    let start = std::time::Instant::now();
    let plan = load_plan(&cfg.system_file, fmu_dir)?;
    let q_t0 = target_attitude(&plan)?;
    let mut rows = Vec::with_capacity(cfg.runs);
    let me = std::process::id();
    let cpu_now = || cpu_time(me).map(|d| d.as_secs_f64()).ok_or("soak: cannot read /proc/self/stat");
    for run in 0..cfg.runs {
        if cfg.budget_s.is_some_and(|b| start.elapsed().as_secs_f64() >= b) {
            break;
        }
        let cpu0 = cpu_now()?;
        let result = run_one(&plan, q_t0, cfg.seed, run, None).map_err(|e| format!("run {run}: {e}"))?.result;
        let row = SoakRow {
            run,
            end: result.end,
            simulated_s: result.t_end_s,
            wall_s: result.wall_s,
            cpu_s: cpu_now()? - cpu0,
            rss_bytes: resident_bytes()?,
            heap_bytes: heap_in_use_bytes(),
        };
        on_run(&row);
        rows.push(row);
    }
    if rows.len() <= cfg.warmup {
        return Err(format!(
            "soak: the wall-time budget ended after {} runs, not more than --warmup {}",
            rows.len(),
            cfg.warmup
        )
        .into());
    }
    let after = &rows[cfg.warmup..];
    let walls: Vec<f64> = after.iter().map(|r| r.wall_s).collect();
    let cpus: Vec<f64> = after.iter().map(|r| r.cpu_s).collect();
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let reference = rows[cfg.warmup - 1].rss_bytes;
    let last = rows[rows.len() - 1].rss_bytes;
    let summary = SoakSummary {
        system_file: cfg.system_file.display().to_string(),
        seed: cfg.seed,
        runs: rows.len(),
        warmup: cfg.warmup,
        docked: rows.iter().filter(|r| r.end == End::Docked).count(),
        simulated_s: rows.iter().map(|r| r.simulated_s).sum(),
        wall_s: start.elapsed().as_secs_f64(),
        rss_after_warmup_bytes: reference,
        rss_last_bytes: last,
        rss_max_bytes: rows.iter().map(|r| r.rss_bytes).max().unwrap_or(0),
        rss_growth_bytes: last as i64 - reference as i64,
        heap_after_warmup_bytes: rows[cfg.warmup - 1].heap_bytes,
        heap_last_bytes: rows[rows.len() - 1].heap_bytes,
        heap_slope_bytes_per_run: slope(&after.iter().map(|r| r.heap_bytes as f64).collect::<Vec<_>>()),
        wall_slope_s_per_run: slope(&walls),
        wall_mean_s: mean(&walls),
        cpu_slope_s_per_run: slope(&cpus),
        cpu_mean_s: mean(&cpus),
    };
    Ok((rows, summary))
}

/// `harness soak`: flies the soak and writes `soak.csv` and `soak.json` into `out`; returns the printed summary.
pub fn command(cfg: &SoakRun, fmu_dir: &Path, out: &Path, on_run: impl FnMut(&SoakRow)) -> Res<String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let (rows, s) = soak(cfg, fmu_dir, on_run)?;
    let csv_path = out.join("soak.csv");
    let csv_err = |e: csv::Error| format!("cannot write {}: {e}", csv_path.display());
    let mut w = csv::Writer::from_path(&csv_path).map_err(csv_err)?;
    for r in &rows {
        w.serialize(r).map_err(csv_err)?;
    }
    w.flush().map_err(|e| format!("cannot write {}: {e}", csv_path.display()))?;
    let json_path = out.join("soak.json");
    std::fs::write(&json_path, serde_json::to_string_pretty(&s)?)
        .map_err(|e| format!("cannot write {}: {e}", json_path.display()))?;
    let mib = |b: f64| b / 1048576.0;
    Ok(format!(
        "soak of {}: {} runs (seed {}) back to back in one process, {} docked, {:.1} simulated days in {:.0} s\n\
         resident memory after run {}: {:.1} MiB; after the last run: {:.1} MiB (growth {:+.3} MiB); max {:.1} MiB\n\
         heap in use after run {}: {} B; after the last run: {} B; trend {:+.1} B per run\n\
         run wall time after the warm-up: mean {:.2} s, trend {:+.4} s per run; CPU time: mean {:.2} s, trend \
         {:+.4} s per run\n\
         written: {}",
        s.system_file,
        s.runs,
        s.seed,
        s.docked,
        s.simulated_s / 86400.0,
        s.wall_s,
        s.warmup - 1,
        mib(s.rss_after_warmup_bytes as f64),
        mib(s.rss_last_bytes as f64),
        mib(s.rss_growth_bytes as f64),
        mib(s.rss_max_bytes as f64),
        s.warmup - 1,
        s.heap_after_warmup_bytes,
        s.heap_last_bytes,
        s.heap_slope_bytes_per_run,
        s.wall_mean_s,
        s.wall_slope_s_per_run,
        s.cpu_mean_s,
        s.cpu_slope_s_per_run,
        out.display()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slope_of_a_line_is_its_gradient_and_of_a_constant_zero() {
        let line: Vec<f64> = (0..7).map(|i| 2.5 + 0.125 * i as f64).collect();
        assert!((slope(&line) - 0.125).abs() < 1e-15);
        assert_eq!(slope(&[3.0; 5]), 0.0);
        assert!(slope(&[1.0]).is_nan());
    }
}
