//! `harness design far-range`: paper §5.1.1 — HP0 (10 000 km) → HP1 (100 km), both on the centre direction.
//! Fig. 6: ΔV of the two-impulse FER4BP transfer against the HP1 location (days before aposelene) and the TOF.
//! Fig. 7: Monte Carlo of the nominal transfer with a 0.5 % (1σ) magnitude error on the HP0 burn: dispersion
//! at the nominal arrival time, angle of its principal axis to the relative velocity, signed along-track
//! histogram. Seeded per run (ChaCha8, `seed_from_u64(seed)` + `set_stream(run)`), parallel (rayon),
//! reduced in run order, so one or N threads give identical results.
//! Each ΔV cell also records |Δv₁|, the natural HP0 speed, the first-order dispersion axis `Φ_rv Δv₁` against
//! the arrival velocity and whether the arc crosses perilune (`dv_grid.csv`, `cells`, `perilune_cells`).
//! HP0 sits by default on the radial phase of the centre plane ([`Hp0Phase`]); the default nominal and the
//! measurement behind it are documented on the CLI option `nominal_days_before`.
//! Transfers start from the straight-line guess (see [`solve`]); the zero guess reached a far branch on some
//! arcs across perilune (1385 m/s instead of 162 m/s for HP1 3 d before aposelene, TOF 3.5 d).

use super::cli::FarRangeArgs;
use super::{out_dir, write_summary, Error, Target};
use crate::campaign::shard::{self, Kind, Manifest, Shard};
use crate::plot::{self, Line};
use crate::results::CsvWriter;
use cislunar::constants::DAY;
use cislunar::holding::{place, place_centre_radial, Direction};
use cislunar::targeting::{self, two_impulse_from, Transfer};
use cislunar::transition::Config;
use nalgebra::{Matrix3, SymmetricEigen, Vector3, Vector6};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Phase of HP0 in the centre plane (the paper fixes only its distance, §5.1.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
pub enum Hp0Phase {
    /// The state whose natural relative velocity is along the line of sight ([`place_centre_radial`]): the
    /// natural drift over the TOF then stays along the HP0 direction, and so does the dispersion of a
    /// magnitude error of Δv₁ (≈ −(natural drift of HP0 to t₁)).
    Radial,
    /// The state with the largest −V-bar position (as HP1, [`place`]).
    MinusVbar,
}

/// Settings.
#[derive(Debug, Clone)]
pub struct FarRange {
    pub hp0_phase: Hp0Phase,
    pub transition: Config,
    /// Grid of HP1 locations (days before aposelene) and TOFs (days).
    pub days_before: Vec<f64>,
    pub tofs: Vec<f64>,
    /// Nominal transfer of the Monte Carlo.
    pub nominal_days_before: f64,
    pub nominal_tof: f64,
    pub runs: usize,
    pub seed: u64,
    /// 1σ relative magnitude error of the HP0 burn.
    pub sigma: f64,
}

/// One cell of the ΔV map with the quantities that explain it.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Cell {
    pub days_before: f64,
    pub tof: f64,
    /// Total ΔV, m/s (NaN if the transfer did not converge, see `failed_cells`).
    pub dv_mps: f64,
    /// |Δv₁| and the natural relative speed at HP0 (MCI), m/s.
    pub dv1_mps: f64,
    pub hp0_speed_mps: f64,
    /// First-order axis of a magnitude error on Δv₁, `Φ_rv Δv₁`, against the arrival relative velocity
    /// (LVLH), deg: what the Monte Carlo angle would be with this cell as the nominal.
    pub linear_axis_to_velocity_deg: f64,
    /// The target passes perilune between HP0 and HP1.
    pub crosses_perilune: bool,
}

/// Key numbers.
#[derive(Debug, Clone, serde::Serialize)]
pub struct FarRangeSummary {
    pub hp0_phase: Hp0Phase,
    pub grid: Vec<(f64, f64, f64)>,
    /// The grid cells with their diagnostics (also in `dv_grid.csv`).
    pub cells: Vec<Cell>,
    /// Cells whose transfer crosses perilune (ΔV there is set by the perilune passage, not by the phasing).
    pub perilune_cells: Vec<(f64, f64)>,
    pub failed_cells: Vec<String>,
    /// The nominal transfer crosses perilune.
    pub nominal_crosses_perilune: bool,
    pub nominal: Transfer,
    pub runs: usize,
    pub seed: u64,
    /// Standard deviations along the principal axes of the arrival dispersion (m), largest first.
    pub dispersion_sigmas_m: [f64; 3],
    /// Angle between the principal axis and the nominal relative velocity at arrival (LVLH), deg.
    pub principal_axis_to_velocity_deg: f64,
    /// The same angle with the inertial-derivative relative velocity ẋ (LVLH axes), deg.
    pub principal_axis_to_inertial_velocity_deg: f64,
    /// First-order prediction of the principal axis, `Φ_rv(t₁, t₀) Δv₁` (a magnitude error only scales Δv₁),
    /// and its angle to the nominal relative velocity at arrival (LVLH), deg: an independent check of the cloud.
    pub linear_axis_to_velocity_deg: f64,
    /// Angle between the Monte Carlo principal axis and the first-order prediction, deg.
    pub principal_axis_to_linear_deg: f64,
    /// HP0 relative speed (MCI) and |Δv₁|, m/s: the cloud follows the arrival velocity only when the burn
    /// dominates the natural relative motion over the TOF (drift-dominated transfer).
    pub hp0_speed_mps: f64,
    pub dv1_mps: f64,
    pub along_track_mean_m: f64,
    pub along_track_std_m: f64,
    /// First-order along-track 1σ, `σ |v̂ · Φ_rv Δv₁|`, m.
    pub linear_along_track_std_m: f64,
    pub wall_time_s: f64,
}

/// One far-range transfer problem: FMU times of HP0 and HP1, the target at HP0 and the holding states (MCI).
pub(crate) struct Case {
    pub t0: f64,
    pub t1: f64,
    pub target0: Vector6<f64>,
    pub hp0: Vector6<f64>,
    pub hp1: Vector6<f64>,
}

/// HP1 `days_before` the aposelene `apo` (TDB) and HP0 `tof` days earlier.
pub(crate) fn case(target: &Target, apo: f64, days_before: f64, tof: f64, phase: Hp0Phase) -> Result<Case, Error> {
    let et1 = apo - days_before * DAY;
    let et0 = et1 - tof * DAY;
    let ls0 = target.spectrum(et0)?;
    let hp0 = match phase {
        Hp0Phase::Radial => place_centre_radial(&ls0, 10_000e3, 1.0)?,
        Hp0Phase::MinusVbar => place(&ls0, Direction::Centre, 10_000e3, 1.0)?,
    }
    .rel();
    let hp1 = place(&target.spectrum(et1)?, Direction::Centre, 100e3, 1.0)?.rel();
    Ok(Case { t0: target.t(et0), t1: target.t(et1), target0: target.traj.state_at(et0)?, hp0, hp1 })
}

/// First-order image at the arrival of a unit relative magnitude error of Δv₁, `C Φ_rv(t₁, t₀) Δv₁` (m, LVLH
/// axes), and the nominal arrival relative velocity seen in the rotating LVLH (m/s), from one STM propagation.
fn first_order(target: &Target, c: &Case, tr: &Transfer) -> Result<(Vector3<f64>, Vector3<f64>), Error> {
    let mut post = c.hp0;
    for i in 0..3 {
        post[3 + i] += tr.dv1[i];
    }
    let (y1, phi) = targeting::propagate_stm(&target.relative(), c.t0, &targeting::pack(&c.target0, &post), c.t1)?;
    let lvlh = lvlh_at(target, c.t1, &y1.fixed_rows::<6>(0).into_owned());
    let x1 = y1.fixed_rows::<3>(6).into_owned();
    let v1 = y1.fixed_rows::<3>(9).into_owned();
    let lin = lvlh.c * (phi.fixed_view::<3, 3>(0, 3) * Vector3::from(tr.dv1));
    Ok((lin, lvlh.to_lvlh(&x1, &v1).1))
}

fn lvlh_at(target: &Target, t: f64, tgt: &Vector6<f64>) -> cislunar::frames::Lvlh {
    let p = &target.traj.plant;
    let r = tgt.fixed_rows::<3>(0).into_owned();
    cislunar::frames::Lvlh::new(&r, &tgt.fixed_rows::<3>(3).into_owned(), &p.acceleration(&r, &p.target, &p.bodies(t)))
}

fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a.dot(b).abs() / (a.norm() * b.norm())).min(1.0).acos().to_degrees()
}

/// The two-impulse transfer of `c`.
pub(crate) fn solve(target: &Target, c: &Case) -> Result<Transfer, Error> {
    // Started on the straight line HP0 → HP1: the zero guess (linearised natural drift) lands, on arcs across
    // perilune, on a far branch whose chaser misses the target's perilune passage (e.g. 1385 m/s for HP1 3 d
    // before aposelene, TOF 3.5 d, against 162 m/s on the branch that follows the target).
    let guess = targeting::straight_line_guess(c.t0, &c.hp0, c.t1, &c.hp1);
    Ok(two_impulse_from(&target.relative(), c.t0, &c.target0, &c.hp0, c.t1, &c.hp1, 1e-2, &guess)?)
}

/// The target trajectory, the apolune the grid and the Monte Carlo are placed relative to, and the nominal
/// transfer of the Monte Carlo.
struct Nominal {
    target: Target,
    apo: f64,
    c: Case,
    transfer: Transfer,
}

impl Nominal {
    fn of(cfg: &FarRange) -> Result<Nominal, Error> {
        let target = Target::build(&cfg.transition)?;
        let longest = cfg.tofs.iter().chain([&cfg.nominal_tof]).fold(0.0_f64, |a, b| a.max(*b))
            + cfg.days_before.iter().chain([&cfg.nominal_days_before]).fold(0.0_f64, |a, b| a.max(*b));
        // The first apolune late enough for the longest transfer to start on the trajectory.
        let apo = target.apolune((longest * DAY / target.period).ceil() + 1.0)?;
        let c = case(&target, apo, cfg.nominal_days_before, cfg.nominal_tof, cfg.hp0_phase)?;
        let transfer = solve(&target, &c)?;
        Ok(Nominal { target, apo, c, transfer })
    }

    /// The relative state at t₁ (MCI) after the nominal HP0 burn scaled by `scale`.
    fn arrive(&self, scale: f64) -> Result<Vector6<f64>, String> {
        let mut rel = self.c.hp0;
        for i in 0..3 {
            rel[3 + i] += self.transfer.dv1[i] * scale;
        }
        let (m, c) = (self.target.relative(), &self.c);
        let y = targeting::propagate(&m, c.t0, &targeting::pack(&c.target0, &rel), c.t1).map_err(|e| e.to_string())?;
        Ok(y.fixed_rows::<6>(6).into_owned())
    }
}

/// The arrivals of Monte Carlo runs `tasks` (the record a shard keeps): run `run` scales the burn by
/// 1 + σ ξ, ξ from ChaCha8 `seed_from_u64(seed)` stream `run`; in parallel, in task order.
fn arrivals(cfg: &FarRange, nom: &Nominal, tasks: &[usize]) -> Result<Vec<(usize, [f64; 6])>, Error> {
    let bar = indicatif::ProgressBar::new(tasks.len() as u64);
    let arrivals = tasks
        .par_iter()
        .map(|&run| {
            let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
            rng.set_stream(run as u64);
            let xi: f64 = StandardNormal.sample(&mut rng);
            let r = nom.arrive(1.0 + cfg.sigma * xi).map(|a| (run, a.into()));
            bar.inc(1);
            r
        })
        .collect::<Result<_, _>>()?;
    bar.finish_and_clear();
    Ok(arrivals)
}

/// Runs the subcommand (every Monte Carlo run as one shard).
pub fn run(cfg: &FarRange, runs_dir: &Path, name: &str) -> Result<FarRangeSummary, Error> {
    let start = std::time::Instant::now();
    let dir = out_dir(runs_dir, name)?;
    let nom = Nominal::of(cfg)?;
    let tasks = arrivals(cfg, &nom, &Shard::WHOLE.tasks(cfg.runs))?;
    summarise(cfg, &nom, &dir, tasks.into_iter().map(|t| Vector6::from(t.1)).collect(), start, 0.0)
}

/// `harness design far-range --shard k/M`: the shard's Monte Carlo runs, records and manifest into
/// `<runs_dir>/<name>/`. The ΔV grid is computed by the merge.
pub fn shard(args: &FarRangeArgs, cfg: &FarRange, runs_dir: &Path, name: &str, s: Shard) -> Result<String, Error> {
    let start = std::time::Instant::now();
    let dir = out_dir(runs_dir, name)?;
    let parameters = serde_json::to_value(args)?;
    let man = Manifest::new(Kind::FarRange, cfg.seed, cfg.runs, cfg.runs, Vec::new(), parameters);
    let nom = Nominal::of(cfg)?;
    let tasks = arrivals(cfg, &nom, &s.tasks(cfg.runs))?;
    Ok(shard::write(&dir, man, s, start.elapsed().as_secs_f64(), args, &tasks)?)
}

/// `harness campaign merge` of far-range shards: the ΔV grid and the nominal transfer recomputed from the shards'
/// parameters, the Monte Carlo from their records; the local run's outputs into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<String, Error> {
    let start = std::time::Instant::now();
    let (_, wall, args, tasks) = shard::merge::<FarRangeArgs, [f64; 6]>(dirs)?;
    let cfg = args.far_range()?;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let nom = Nominal::of(&cfg)?;
    let s = summarise(&cfg, &nom, out, tasks.into_iter().map(Vector6::from).collect(), start, wall)?;
    Ok(serde_json::to_string_pretty(&s)?)
}

/// The ΔV grid, the Monte Carlo statistics of the arrivals (in run order), the figures, the CSV files and
/// `summary.json` into `dir`; the wall time is `start`'s elapsed time plus `shard_wall_s` (the shards' own).
fn summarise(
    cfg: &FarRange,
    nom: &Nominal,
    dir: &Path,
    arrivals: Vec<Vector6<f64>>,
    start: std::time::Instant,
    shard_wall_s: f64,
) -> Result<FarRangeSummary, Error> {
    let (target, apo) = (&nom.target, nom.apo);
    let (_, apsides) = target.traj.sample(3600.0)?;
    let crosses = |d: f64, tof: f64| {
        let et1 = apo - d * DAY;
        apsides.iter().any(|a| a.perilune && a.et > et1 - tof * DAY && a.et < et1)
    };
    let pairs: Vec<(f64, f64)> = cfg.days_before.iter().flat_map(|d| cfg.tofs.iter().map(move |t| (*d, *t))).collect();
    // A cell whose transfer does not converge is kept as NaN with its reason (never a silent value).
    let solved: Vec<(Cell, Option<String>)> = pairs
        .par_iter()
        .map(|&(d, tof)| {
            let mut cell = Cell {
                days_before: d,
                tof,
                dv_mps: f64::NAN,
                dv1_mps: f64::NAN,
                hp0_speed_mps: f64::NAN,
                linear_axis_to_velocity_deg: f64::NAN,
                crosses_perilune: crosses(d, tof),
            };
            let r = case(target, apo, d, tof, cfg.hp0_phase).and_then(|c| {
                cell.hp0_speed_mps = c.hp0.fixed_rows::<3>(3).norm();
                let t = solve(target, &c)?;
                let (lin, v) = first_order(target, &c, &t)?;
                Ok((t, angle(&lin, &v)))
            });
            match r {
                Ok((t, a)) => {
                    (cell.dv_mps, cell.dv1_mps, cell.linear_axis_to_velocity_deg) =
                        (t.dv_total, Vector3::from(t.dv1).norm(), a);
                    (cell, None)
                }
                Err(e) => (cell, Some(format!("HP1 {d} d before aposelene, TOF {tof} d: {e}"))),
            }
        })
        .collect();
    let cells: Vec<Cell> = solved.iter().map(|s| s.0).collect();
    let grid: Vec<(f64, f64, f64)> = cells.iter().map(|c| (c.days_before, c.tof, c.dv_mps)).collect();
    let perilune_cells: Vec<(f64, f64)> =
        cells.iter().filter(|c| c.crosses_perilune).map(|c| (c.days_before, c.tof)).collect();
    let failed_cells: Vec<String> = solved.into_iter().filter_map(|s| s.1).collect();
    let mut w = CsvWriter::create(
        &dir.join("dv_grid.csv"),
        &[
            "days_before_aposelene",
            "tof_days",
            "dv_mps",
            "dv1_mps",
            "hp0_speed_mps",
            "linear_axis_to_velocity_deg",
            "crosses_perilune",
        ],
    )?;
    for c in &cells {
        w.row(&[
            c.days_before,
            c.tof,
            c.dv_mps,
            c.dv1_mps,
            c.hp0_speed_mps,
            c.linear_axis_to_velocity_deg,
            c.crosses_perilune as u8 as f64,
        ])?;
    }
    w.finish()?;
    // Monte Carlo.
    let (c, nominal) = (&nom.c, nom.transfer);
    let nominal_arrival = nom.arrive(1.0)?;
    // LVLH at the nominal arrival.
    let et1 = c.t1 + target.traj.plant.epoch;
    let lvlh = lvlh_at(target, c.t1, &target.traj.state_at(et1)?);
    let to_l = |x: &Vector6<f64>| lvlh.to_lvlh(&x.fixed_rows::<3>(0).into_owned(), &x.fixed_rows::<3>(3).into_owned());
    let (x_nom, v_nom) = to_l(&nominal_arrival);
    let devs: Vec<Vector3<f64>> = arrivals.iter().map(|a| to_l(a).0 - x_nom).collect();
    let n = devs.len() as f64;
    let mean = devs.iter().fold(Vector3::zeros(), |a, d| a + d) / n;
    let cov = devs.iter().fold(Matrix3::zeros(), |a, d| a + (d - mean) * (d - mean).transpose()) / (n - 1.0);
    let eig = SymmetricEigen::new(cov);
    let mut order = [0usize, 1, 2];
    order.sort_by(|a, b| eig.eigenvalues[*b].total_cmp(&eig.eigenvalues[*a]));
    let axis: Vector3<f64> = eig.eigenvectors.column(order[0]).into_owned();
    let vhat = v_nom.normalize();
    let angle_mc = angle(&axis, &vhat);
    // The same with the inertial relative velocity ẋ (MCI derivative) in LVLH axes.
    let v_inertial = lvlh.c * nominal_arrival.fixed_rows::<3>(3);
    let angle_inertial = angle(&axis, &v_inertial);
    let (lin_full, _) = first_order(target, c, &nominal)?;
    let angle_linear = angle(&lin_full, &vhat);
    let axis_to_linear = angle(&lin_full, &axis);
    let along: Vec<f64> = devs.iter().map(|d| d.dot(&vhat)).collect();
    let am = along.iter().sum::<f64>() / n;
    let asd = (along.iter().map(|a| (a - am).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let mut w = CsvWriter::create(
        &dir.join("monte_carlo.csv"),
        &["run", "dx_vbar_m", "dy_hbar_m", "dz_rbar_m", "along_track_m"],
    )?;
    for (k, d) in devs.iter().enumerate() {
        w.row(&[k as f64, d[0], d[1], d[2], along[k]])?;
    }
    w.finish()?;
    let sig = |k: usize| eig.eigenvalues[order[k]].max(0.0).sqrt();
    // Figures.
    let lines: Vec<Line> = cfg
        .tofs
        .iter()
        .map(|tof| {
            Line::new(
                format!("TOF {tof} d"),
                grid.iter().filter(|g| g.1 == *tof).filter(|g| g.2.is_finite()).map(|g| (g.0, g.2)).collect(),
            )
        })
        .collect();
    let hist = plot::histogram_line(&along, 30);
    let scale = 3.0 * sig(0);
    plot::panels(
        &dir.join("far_range.png"),
        "Far range HP0 (10 000 km) -> HP1 (100 km): ΔV map (Fig. 6) and HP0-burn Monte Carlo (Fig. 7)",
        &[
            ("Two-impulse ΔV", "HP1 location: days before aposelene", "ΔV (m/s)", lines, false),
            (
                "Arrival dispersion, LVLH V-bar/R-bar",
                "x V-bar (m)",
                "z R-bar (m)",
                vec![
                    Line::markers("runs", devs.iter().map(|d| (d[0], d[2])).collect()),
                    Line::segments("relative velocity", vec![(0.0, 0.0), (scale * vhat[0], scale * vhat[2])]),
                ],
                true,
            ),
            ("Signed along-track distance", "along-track (m)", "runs", vec![Line::new("histogram", hist)], false),
        ],
    )?;
    let summary = FarRangeSummary {
        hp0_phase: cfg.hp0_phase,
        grid,
        cells,
        perilune_cells,
        failed_cells,
        nominal_crosses_perilune: crosses(cfg.nominal_days_before, cfg.nominal_tof),
        nominal,
        runs: cfg.runs,
        seed: cfg.seed,
        dispersion_sigmas_m: [sig(0), sig(1), sig(2)],
        principal_axis_to_velocity_deg: angle_mc,
        principal_axis_to_inertial_velocity_deg: angle_inertial,
        linear_axis_to_velocity_deg: angle_linear,
        principal_axis_to_linear_deg: axis_to_linear,
        hp0_speed_mps: c.hp0.fixed_rows::<3>(3).norm(),
        dv1_mps: Vector3::from(nominal.dv1).norm(),
        along_track_mean_m: am,
        along_track_std_m: asd,
        linear_along_track_std_m: cfg.sigma * lin_full.dot(&vhat).abs(),
        wall_time_s: shard_wall_s + start.elapsed().as_secs_f64(),
    };
    write_summary(dir, &summary)?;
    Ok(summary)
}
