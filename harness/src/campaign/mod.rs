//! Navigation Monte Carlo campaigns (paper §5.2.6–5.2.8) through the Gauss-Seidel master: dynamics → camera →
//! navigation, system file `harness/systems/nav.json`.
//!
//! Scenario (§5.2.2, §5.1.3): the final translation from 200 m to 10 m along R-bar in FER4BP 6-DOF truth, flown
//! open loop to test the navigation alone (the guided approach is [`approach`]): the chaser starts 200 m on R-bar
//! (towards the Moon) with a 5 cm/s closing velocity in LVLH and coasts (zero control input), attitude aligned and
//! synchronised with the target (`chaser.att_init = 0`); the target's body axes are set at t = 0 to LVLH turned
//! 180° about V-bar, so the chaser's +z boresight (left camera) looks at the target. Differential gravity and SRP
//! bend the line by a measured amount (`max_lateral_m` in the summary).
//!
//! Per run r (0-based) with master seed s: markers drawn with `markers.seed = 100000 s + r` (set on both the camera
//! and the navigation; the system file's `camera.markers.checksum` → `navigation.markers.checksum` connection makes
//! the filter fail a run whose two marker maps differ, docs/fmi.md §Marker map agreement), pixel noise ChaCha8
//! `seed_from_u64(s)` stream r, initial estimate = truth + N(0, P0 of eq. 33) from ChaCha8
//! `seed_from_u64(s ^ INIT_SALT)` stream r, with the navigation's P0 (system file, else its modelDescription
//! start values). Runs are independent and collected in order, so results are bit-identical on any number of
//! threads; sweep points reuse the same seeds. The runs of all points are the campaign's tasks (task i = run
//! i % runs of point i / runs); `--shard k/M` runs a share of them for `campaign merge` ([`shard`]).
//!
//! Systems with the flight-software boundary's sensors and radiometric filter (instances `ground`, `attitude`,
//! `radionav`): GroundStations `seed = 100000 s + r`, AttitudeSensors noise `seed_from_u64(s)` stream r, and
//! RadiometricNavigation's initial estimate = the plant's target and chaser states + N(0, P0) from ChaCha8
//! `seed_from_u64(s ^ RADIONAV_SALT)` stream r.
//!
//! CislunarDynamics' burn-execution errors are drawn from `exec.seed` = s, `exec.stream` = r.
//!
//! The system file rules: the campaign sets only what it draws per run (the seeds above, the target attitude
//! `target.q0`, the filters' `init.*`), and a file that sets one of those is an error. σ_pix, the marker count
//! and every other parameter are the file's; the `--sweep` points and `--duration` replace the file's value
//! explicitly, print each replacement and record it in `summary.json` (`overrides` of each point).

pub mod approach;
pub mod cli;
pub mod data;
pub mod figures;
pub mod radionav;
pub mod shard;
pub mod stats;

pub use data::{Override, Point, PointSummary, RunSeries, Setting};

use serde::{Deserialize, Serialize};
use shard::{Input, Kind, Manifest, Shard};

use crate::fmi::FmiError;
use crate::master::{load_system, MasterError, Member, Plan, System, Value};
use indicatif::{ParallelProgressIterator, ProgressBar, ProgressStyle};
use nalgebra::{UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Salt separating the initial-estimate stream from the pixel-noise stream of the same seed.
pub const INIT_SALT: u64 = 0x9E37_79B9_7F4A_7C15;
/// Salt of RadiometricNavigation's initial-estimate stream in a system that also holds a VisionNavigation (whose
/// draw uses [`INIT_SALT`]), so that the two filters' initial errors are independent.
pub const RADIONAV_SALT: u64 = 0xD1B5_4A32_D192_ED03;

/// The per-run integer seed `100000 s + r` of master seed `s` and run `r` (`markers.seed`, GroundStations' `seed`).
pub(crate) fn run_seed(seed: u64, run: usize) -> Value {
    Value::Integer((seed as i32).wrapping_mul(100_000).wrapping_add(run as i32))
}

/// RadiometricNavigation's initial-estimate standard deviations `[√P0.var_r, √P0.var_v]` (system file, else its
/// modelDescription start values).
pub(crate) fn radionav_sigmas(plan: &Plan, i: usize) -> Result<[f64; 2], MasterError> {
    Ok([plan.real(i, "P0.var_r")?.sqrt(), plan.real(i, "P0.var_v")?.sqrt()])
}

/// RadiometricNavigation's initial estimate `init.{target,chaser}.{r,v}`: the plant's states plus N(0, sd²) per
/// component, drawn from `rng` in the order target r, target v, chaser r, chaser v.
pub(crate) fn radionav_init(
    plant: &mut Member,
    sd: [f64; 2],
    rng: &mut ChaCha8Rng,
) -> Result<Vec<(String, Value)>, FmiError> {
    let mut p = Vec::new();
    for who in ["target", "chaser"] {
        for (b, what) in ["r", "v"].iter().enumerate() {
            let truth = reals::<3>(plant, &format!("{who}.{what}"))?;
            let x: Vec<f64> = truth
                .iter()
                .map(|c| c + sd[b] * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, rng))
                .collect();
            p.extend(vec_params(&format!("init.{who}.{what}"), &x));
        }
    }
    Ok(p)
}

/// The system file of the navigation chain.
pub fn default_system_file() -> PathBuf {
    bundled_system_file("nav.json")
}

/// A system file of `harness/systems/`.
fn bundled_system_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems").join(name)
}

/// The progress bar of a campaign's `total` runs.
pub(crate) fn progress_bar(total: u64) -> ProgressBar {
    ProgressBar::new(total).with_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} runs ({eta} left)")
            .expect("template")
            .progress_chars("=> "),
    )
}

/// Campaign settings.
#[derive(Debug, Clone)]
pub struct NavCampaign {
    pub runs: usize,
    pub seed: u64,
    /// Overrides the system file's stop time (s).
    pub duration: Option<f64>,
    /// Record run 0 of the first point: the navigation FMU's inputs, outputs and parameters.
    pub record: Option<PathBuf>,
}

/// The Real array output `name[1..=N]` of a member.
pub(crate) fn reals<const N: usize>(m: &mut Member, name: &str) -> Result<[f64; N], FmiError> {
    let names: Vec<String> = (1..=N).map(|k| format!("{name}[{k}]")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let vrs = m.fmu.vrs(&refs)?;
    let v = m.inst.get_real(&vrs)?;
    Ok(std::array::from_fn(|k| v[k]))
}

pub(crate) fn vec_params(name: &str, x: &[f64]) -> Vec<(String, Value)> {
    x.iter().enumerate().map(|(k, c)| (format!("{name}[{}]", k + 1), Value::Real(*c))).collect()
}

/// The target attitude at t = 0 whose body axes are LVLH turned 180° about V-bar (z_B = −R-bar, towards zenith),
/// from a probe instance of the dynamics FMU.
pub fn target_attitude(plan: &Plan) -> Result<[f64; 4], Box<dyn std::error::Error + Send + Sync>> {
    let d = plan.index("dynamics")?;
    let mut m =
        Member { name: "probe".into(), fmu: plan.fmus[d].clone(), inst: plan.fmus[d].instantiate("probe", false)? };
    m.inst.setup_experiment(None, 0.0, None)?;
    m.inst.enter_initialization_mode()?;
    m.inst.exit_initialization_mode()?;
    let r = Vector3::from(reals::<3>(&mut m, "target.r")?);
    let v = Vector3::from(reals::<3>(&mut m, "target.v")?);
    m.inst.terminate()?;
    let q = cislunar::frames::lvlh_flipped(&cislunar::frames::Lvlh::new(&r, &v, &Vector3::zeros()));
    Ok(q.as_ref().coords.into())
}

/// The navigation's P0 (eq. 33) as standard deviations of the error state [x, ẋ, θ, δω] per axis (θ: 2 × σ_q),
/// as the FMU `nav` of the plan gets it: `P0.var_*[k]` of the system file, else its modelDescription start values.
fn p0_sigmas(plan: &Plan, nav: usize) -> Result<[[f64; 3]; 4], MasterError> {
    let sd = |name: &str, scale: f64| -> Result<[f64; 3], MasterError> {
        let mut out = [0.0; 3];
        for (k, o) in out.iter_mut().enumerate() {
            *o = scale * plan.real(nav, &format!("{name}[{}]", k + 1))?.sqrt();
        }
        Ok(out)
    };
    Ok([sd("P0.var_x", 1.0)?, sd("P0.var_xdot", 1.0)?, sd("P0.var_q", 2.0)?, sd("P0.var_w", 1.0)?])
}

/// The camera's and the navigation's parameters a campaign point varies.
const POINT_PARAMETERS: [&str; 2] = ["sigma_pix", "markers.count"];

impl Point {
    /// `plan` with this point's overrides of the camera's and the navigation's parameters, and the overrides.
    pub(crate) fn apply(&self, plan: &Plan) -> Result<(Plan, Vec<Override>), MasterError> {
        let mut out = plan.clone();
        let mut made = Vec::new();
        let values = [self.sigma_pix.map(Value::Real), self.markers.map(Value::Integer)];
        for fmu in ["camera", "navigation"] {
            let i = out.index(fmu)?;
            for (name, v) in POINT_PARAMETERS.iter().zip(&values) {
                if let Some(v) = v {
                    let key = format!("fmus.{fmu}.parameters.{name}");
                    let (system_file, value) = (json_of(&out.value(i, name)?), json_of(v));
                    made.push(Override { key, system_file, value });
                    out.set_parameter(i, name, v.clone())?;
                }
            }
        }
        Ok((out, made))
    }
}

impl Setting {
    /// σ_pix and marker count of the plan's camera and navigation, which must agree (one point of the campaign).
    pub(crate) fn of(plan: &Plan) -> Result<Setting, MasterError> {
        let (c, n) = (plan.index("camera")?, plan.index("navigation")?);
        for name in POINT_PARAMETERS {
            let (a, b) = (plan.value(c, name)?, plan.value(n, name)?);
            if a != b {
                return Err(MasterError::Key {
                    file: plan.origin.clone(),
                    key: format!("fmus.navigation.parameters.{name}"),
                    reason: format!(
                        "{} differs from the camera's {}: a navigation campaign point has one value for both",
                        json_of(&b),
                        json_of(&a)
                    ),
                });
            }
        }
        Ok(Setting { sigma_pix: plan.real(c, "sigma_pix")?, markers: plan.integer(c, "markers.count")? })
    }
}

/// `sigma_pix` and `markers.count` of the plan's camera and navigation (`<fmu>.<name>`), for a summary.
pub(crate) fn vision_parameters(plan: &Plan) -> Result<serde_json::Value, MasterError> {
    let mut m = serde_json::Map::new();
    for fmu in ["camera", "navigation"] {
        let i = plan.index(fmu)?;
        for name in POINT_PARAMETERS {
            m.insert(format!("{fmu}.{name}"), json_of(&plan.value(i, name)?));
        }
    }
    Ok(m.into())
}

/// A parameter value as JSON.
fn json_of(v: &Value) -> serde_json::Value {
    match v {
        Value::Real(x) => serde_json::json!(x),
        Value::Integer(x) => serde_json::json!(x),
        Value::Boolean(x) => serde_json::json!(x),
        Value::String(x) => serde_json::json!(x),
    }
}

/// Loads a system file into a plan; `stop` (`--duration`) replaces the file's stop time, returned as an override.
/// The campaigns sample their series at one communication step: a file with a schedule is refused here, before
/// any run.
pub(crate) fn load(
    system_file: &Path,
    fmu_dir: &Path,
    stop: Option<f64>,
) -> Result<(Plan, Vec<Override>), MasterError> {
    let (mut ssd, fmus) = load_system(system_file, fmu_dir)?;
    let mut overrides = Vec::new();
    if let Some(d) = stop {
        overrides.push(Override {
            key: "stop".into(),
            system_file: serde_json::json!(ssd.stop),
            value: serde_json::json!(d),
        });
        ssd.stop = d;
    }
    let plan = Plan::build(ssd, fmus)?;
    plan.fixed_step()?;
    Ok((plan, overrides))
}

/// The plan of a system file (`.json`, `.ssd` or `.ssp`, any communication grid), FMU paths relative to the
/// file's folder.
pub(crate) fn load_plan(system_file: &Path, fmu_dir: &Path) -> Result<Plan, MasterError> {
    let (ssd, fmus) = load_system(system_file, fmu_dir)?;
    Plan::build(ssd, fmus)
}

/// Navigation outputs recorded for the python-check replay (with every navigation input).
const NAV_RECORDED_OUTPUTS: [&str; 4] = ["est.x", "est.xdot", "est.dq", "est.dw"];

/// Records one FMU's inputs and selected outputs for a python replay: `<stem>_io.csv` (`time` and the variable
/// names; one row after initialisation and one after each step; integers and booleans as integers) and
/// `<stem>_parameters.json` (every parameter set on the FMU).
pub(crate) struct Recorder {
    stem: &'static str,
    names: Vec<String>,
    real: Vec<(usize, u32)>,
    integer: Vec<(usize, u32)>,
    boolean: Vec<(usize, u32)>,
    rows: Vec<Vec<String>>,
}

impl Recorder {
    /// Every input of `fmu` and the outputs named in `outputs` (a scalar name, or an array's name for `name[k]`).
    pub(crate) fn new(fmu: &crate::fmi::Fmu, stem: &'static str, outputs: &[&str]) -> Self {
        let md = fmu.model_description();
        let mut names = vec!["time".to_string()];
        let (mut real, mut integer, mut boolean) = (Vec::new(), Vec::new(), Vec::new());
        for v in &md.variables {
            let out = v.causality == crate::fmi::Causality::Output
                && outputs.iter().any(|p| v.name == *p || v.name.starts_with(&format!("{p}[")));
            if v.causality == crate::fmi::Causality::Input || out {
                let col = (names.len(), v.value_reference);
                names.push(v.name.clone());
                match v.ty {
                    crate::fmi::VarType::Boolean => boolean.push(col),
                    crate::fmi::VarType::Integer | crate::fmi::VarType::Enumeration => integer.push(col),
                    _ => real.push(col),
                }
            }
        }
        Self { stem, names, real, integer, boolean, rows: Vec::new() }
    }

    /// Appends the row of time `t`.
    pub(crate) fn row(&mut self, t: f64, m: &mut Member) -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
        let vrs = |cols: &[(usize, u32)]| cols.iter().map(|c| c.1).collect::<Vec<_>>();
        let mut row = vec![String::new(); self.names.len()];
        row[0] = format!("{t:?}");
        for ((col, _), x) in self.real.iter().zip(m.inst.get_real(&vrs(&self.real))?) {
            row[*col] = format!("{x:?}");
        }
        for ((col, _), x) in self.integer.iter().zip(m.inst.get_integer(&vrs(&self.integer))?) {
            row[*col] = x.to_string();
        }
        for ((col, _), x) in self.boolean.iter().zip(m.inst.get_boolean(&vrs(&self.boolean))?) {
            row[*col] = (x as i32).to_string();
        }
        self.rows.push(row);
        Ok(())
    }

    pub(crate) fn write(
        &self,
        dir: &Path,
        params: &[(String, Value)],
    ) -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
        std::fs::create_dir_all(dir)?;
        let mut w = csv::Writer::from_path(dir.join(format!("{}_io.csv", self.stem)))?;
        w.write_record(&self.names)?;
        for r in &self.rows {
            w.write_record(r)?;
        }
        w.flush()?;
        let map: serde_json::Map<String, serde_json::Value> =
            params.iter().map(|(n, v)| (n.clone(), json_of(v))).collect();
        std::fs::write(dir.join(format!("{}_parameters.json", self.stem)), serde_json::to_string_pretty(&map)?)?;
        Ok(())
    }
}

/// Instantiates and initialises run `run` of a system holding `dynamics`, `camera` and `navigation`: the target
/// attitude `q_t0` (unless the file sets `target.att_init = 1`), the plant's burn-execution errors `exec.seed` = `seed`,
/// `exec.stream` = `run`, the seeds of the module doc, the navigation's `epoch` (the dynamics' epoch: both run on
/// system time) and its initial estimate =
/// truth + a draw from its P0 when it starts. Everything else (σ_pix, markers, P0, …) is the plan's: system file, overrides, FMU defaults.
pub fn start_run<'p>(
    plan: &'p Plan,
    q_t0: [f64; 4],
    seed: u64,
    run: usize,
) -> Result<System<'p>, Box<dyn std::error::Error + Send + Sync>> {
    let mut sys = System::instantiate(plan, &format!("r{run}"))?;
    let (dyn_i, cam_i, nav_i) = (plan.index("dynamics")?, plan.index("camera")?, plan.index("navigation")?);
    // The sensors and the radiometric filter of the flight-software boundary, where the system has them.
    let (gs_i, att_i, rad_i) = (plan.index("ground").ok(), plan.index("attitude").ok(), plan.index("radionav").ok());
    let rad_sd = rad_i.map(|i| radionav_sigmas(plan, i)).transpose()?;
    let markers_seed = run_seed(seed, run);
    // A system file whose plant starts the target in its LVLH-flipped attitude itself (`target.att_init = 1`).
    let target_lvlh = plan.integer(dyn_i, "target.att_init")? == 1;
    let s = p0_sigmas(plan, nav_i)?;
    // The navigation runs on system time (docs/fmi.md §Time axis): its epoch is the plant's.
    let nav_epoch = plan.real(dyn_i, "epoch")?;
    sys.initialize(move |d, done| {
        let mut p: Vec<(String, Value)> = Vec::new();
        if d == dyn_i {
            if !target_lvlh {
                p.extend(vec_params("target.q0", &q_t0));
            }
            p.push(("exec.seed".into(), Value::Integer(seed as i32)));
            p.push(("exec.stream".into(), Value::Integer(run as i32)));
        }
        if d == cam_i || d == nav_i {
            p.push(("markers.seed".into(), markers_seed.clone()));
        }
        if d == cam_i || Some(d) == att_i {
            p.push(("noise.seed".into(), Value::Integer(seed as i32)));
            p.push(("noise.stream".into(), Value::Integer(run as i32)));
        }
        if Some(d) == gs_i {
            p.push(("seed".into(), run_seed(seed, run)));
        }
        if let (true, Some(sd)) = (Some(d) == rad_i, rad_sd) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ RADIONAV_SALT);
            rng.set_stream(run as u64);
            p.extend(radionav_init(&mut done[dyn_i], sd, &mut rng)?);
        }
        if d == nav_i {
            p.push(("epoch".into(), Value::Real(nav_epoch)));
            let truth = &mut done[dyn_i];
            let x = Vector3::from(reals::<3>(truth, "rel.x")?);
            let v = Vector3::from(reals::<3>(truth, "rel.xdot")?);
            let q = reals::<4>(truth, "rel.dq")?;
            let w = Vector3::from(reals::<3>(truth, "rel.dw")?);
            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ INIT_SALT);
            rng.set_stream(run as u64);
            let mut draw = |sd: [f64; 3]| {
                Vector3::from_fn(|i, _| {
                    sd[i] * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, &mut rng)
                })
            };
            let (dx, dv, dth, dw) = (draw(s[0]), draw(s[1]), draw(s[2]), draw(s[3]));
            let dq = cislunar::attitude::from_xyzw(&q.into()) * UnitQuaternion::from_scaled_axis(dth);
            p.extend(vec_params("init.x", (x + dx).as_slice()));
            p.extend(vec_params("init.xdot", (v + dv).as_slice()));
            p.extend(vec_params("init.dq", dq.as_ref().coords.as_slice()));
            p.extend(vec_params("init.dw", (w + dw).as_slice()));
        }
        Ok(p)
    })?;
    Ok(sys)
}

/// Two distinct members, mutably.
pub(crate) fn pair(members: &mut [Member], a: usize, b: usize) -> (&mut Member, &mut Member) {
    assert_ne!(a, b, "two distinct members");
    if a < b {
        let (lo, hi) = members.split_at_mut(b);
        (&mut lo[a], &mut hi[0])
    } else {
        let (lo, hi) = members.split_at_mut(a);
        (&mut hi[0], &mut lo[b])
    }
}

/// One Monte Carlo run of a point: e_ρ, e_θ and NEES from the plant's `rel.*` and the navigation's `est.*` and
/// `cov[i,j]` ([`crate::metrics`]).
fn run_one(
    plan: &Plan,
    q_t0: [f64; 4],
    seed: u64,
    run: usize,
    record: Option<&Path>,
) -> Result<RunSeries, Box<dyn std::error::Error + Send + Sync>> {
    let (dyn_i, nav_i) = (plan.index("dynamics")?, plan.index("navigation")?);
    let mut sys = start_run(plan, q_t0, seed, run)?;
    let mut rec = record.map(|_| Recorder::new(&plan.fmus[nav_i], "navigation", &NAV_RECORDED_OUTPUTS));
    let mut out = RunSeries::default();
    let cnt_vrs = plan.fmus[nav_i].vrs(&["markers.used", "markers.gated"])?;
    let dyn_vrs = plan.fmus[dyn_i].vrs(&["rel.range", "rel.x_lvlh[1]", "rel.x_lvlh[2]"])?;
    let sample = |sys: &mut System,
                  out: &mut RunSeries,
                  rec: &mut Option<Recorder>|
     -> Result<(), Box<dyn std::error::Error + Send + Sync>> {
        let (plant, nav) = pair(&mut sys.members, dyn_i, nav_i);
        let e = crate::metrics::read_nav_errors(plant, nav)?;
        let c = sys.members[nav_i].inst.get_integer(&cnt_vrs)?;
        let g = sys.members[dyn_i].inst.get_real(&dyn_vrs)?;
        out.e_rho.push(e.e_rho);
        out.e_theta.push(e.e_theta);
        out.nees.push(e.nees);
        out.used.push(c[0]);
        out.gated.push(c[1]);
        out.range.push(g[0]);
        out.lateral.push(g[1].hypot(g[2]));
        if let Some(r) = rec.as_mut() {
            let t = sys.t;
            r.row(t, &mut sys.members[nav_i])?;
        }
        Ok(())
    };
    sample(&mut sys, &mut out, &mut rec)?;
    while sys.advance()? {
        sample(&mut sys, &mut out, &mut rec)?;
    }
    sys.terminate()?;
    if let (Some(r), Some(dir)) = (rec, record) {
        r.write(dir, &sys.parameters[nav_i])?;
    }
    Ok(out)
}

/// What the navigation summaries read from the system: the file as given, the communication step and each
/// point's setting and overrides (the same in every shard).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NavContext {
    pub system_file: String,
    pub step: f64,
    pub sweep: Option<Sweep>,
    pub points: Vec<(Setting, Vec<Override>)>,
}

/// The context and `(task index, series)` of a navigation campaign's tasks.
pub type NavTasks = (NavContext, Vec<(usize, RunSeries)>);

/// Loads the system (with the optional stop-time override) and runs tasks `tasks` of the points' runs: task
/// `i` is run `i % runs` of point `i / runs` (the system file with the point's overrides). One progress bar for
/// all; results in task order.
pub fn run_tasks(
    system_file: &Path,
    fmu_dir: &Path,
    cfg: &NavCampaign,
    points: &[Point],
    tasks: &[usize],
) -> Result<NavTasks, Box<dyn std::error::Error + Send + Sync>> {
    let (file_plan, stop) = load(system_file, fmu_dir, cfg.duration)?;
    let q_t0 = target_attitude(&file_plan)?;
    let mut plans = Vec::new();
    let mut settings = Vec::new();
    for point in points {
        let (plan, overrides) = point.apply(&file_plan)?;
        settings.push((Setting::of(&plan)?, stop.iter().cloned().chain(overrides).collect()));
        plans.push(plan);
    }
    let pb = progress_bar(tasks.len() as u64);
    let series = tasks
        .par_iter()
        .progress_with(pb.clone())
        .map(|&i| {
            let (p, r) = (i / cfg.runs, i % cfg.runs);
            let rec = if i == 0 { cfg.record.as_deref() } else { None };
            run_one(&plans[p], q_t0, cfg.seed, r, rec)
                .map(|s| (i, s))
                .map_err(|e| format!("point {:?} run {r}: {e}", settings[p].0))
        })
        .collect::<Result<_, String>>()?;
    pb.finish_and_clear();
    let context = NavContext {
        system_file: system_file.display().to_string(),
        step: file_plan.fixed_step()?,
        sweep: None,
        points: settings,
    };
    Ok((context, series))
}

/// The summary of each point of `context` from the runs' series in task order.
fn summaries(context: &NavContext, series: Vec<RunSeries>, runs: usize) -> Vec<PointSummary> {
    let mut it = series.into_iter();
    let chunks: Vec<Vec<RunSeries>> = context.points.iter().map(|_| it.by_ref().take(runs).collect()).collect();
    context
        .points
        .iter()
        .zip(chunks)
        .map(|((setting, overrides), s)| stats::summarise(*setting, overrides.clone(), context.step, s))
        .collect()
}

/// Runs every point (all tasks) and summarises each.
pub fn run(
    system_file: &Path,
    fmu_dir: &Path,
    cfg: &NavCampaign,
    points: &[Point],
) -> Result<Vec<PointSummary>, Box<dyn std::error::Error + Send + Sync>> {
    let tasks = Shard::WHOLE.tasks(cfg.runs * points.len());
    let (context, series) = run_tasks(system_file, fmu_dir, cfg, points, &tasks)?;
    Ok(summaries(&context, series.into_iter().map(|s| s.1).collect(), cfg.runs))
}

/// Which sweep of §5.2.7 / §5.2.8. Its points override the system file's value of the swept parameter of the camera
/// and the navigation (printed and recorded in `summary.json`); the other parameters are the file's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
pub enum Sweep {
    /// σ_pix = 0.5, 1.0, 1.5, 2.0, 2.5 px (Fig. 15; 25 markers in nav.json).
    Sigma,
    /// 10, 15, 20, 25, 30 markers (Fig. 16; σ_pix = 1 px in nav.json).
    Markers,
}

/// The points of the nominal case or of a sweep.
fn sweep_points(sweep: Option<Sweep>) -> Vec<Point> {
    match sweep {
        None => vec![Point::default()],
        Some(Sweep::Sigma) => {
            [0.5, 1.0, 1.5, 2.0, 2.5].iter().map(|&s| Point { sigma_pix: Some(s), markers: None }).collect()
        }
        Some(Sweep::Markers) => {
            [10, 15, 20, 25, 30].iter().map(|&m| Point { sigma_pix: None, markers: Some(m) }).collect()
        }
    }
}

/// The context and the series of tasks `tasks` of the nominal case or a sweep.
fn nav_tasks(
    system_file: &Path,
    fmu_dir: &Path,
    cfg: &NavCampaign,
    sweep: Option<Sweep>,
    tasks: &[usize],
) -> Result<NavTasks, Box<dyn std::error::Error + Send + Sync>> {
    let (context, series) = run_tasks(system_file, fmu_dir, cfg, &sweep_points(sweep), tasks)?;
    Ok((NavContext { sweep, ..context }, series))
}

/// `harness campaign nav`: runs the nominal case or a sweep (every run as one shard) and writes figures and
/// `summary.json` into `out`.
pub fn nav_command(
    system_file: &Path,
    fmu_dir: &Path,
    out: &Path,
    cfg: &NavCampaign,
    sweep: Option<Sweep>,
) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let total = cfg.runs * sweep_points(sweep).len();
    let (context, series) = nav_tasks(system_file, fmu_dir, cfg, sweep, &Shard::WHOLE.tasks(total))?;
    nav_outputs(out, cfg.seed, cfg.runs, &context, series.into_iter().map(|s| s.1).collect(), start, 0.0)
}

/// `harness campaign nav --shard k/M`: runs the shard's tasks and writes its records and manifest into `out`.
pub fn nav_shard(
    system_file: &Path,
    fmu_dir: &Path,
    out: &Path,
    cfg: &NavCampaign,
    sweep: Option<Sweep>,
    s: Shard,
) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    let start = std::time::Instant::now();
    let total = cfg.runs * sweep_points(sweep).len();
    let parameters = serde_json::json!({
        "system_file": system_file.display().to_string(),
        "sweep": sweep,
        "duration": cfg.duration,
    });
    let man = Manifest::new(Kind::Nav, cfg.seed, cfg.runs, total, vec![Input::of(system_file)?], parameters);
    let (context, tasks) = nav_tasks(system_file, fmu_dir, cfg, sweep, &s.tasks(total))?;
    Ok(shard::write(out, man, s, start.elapsed().as_secs_f64(), &context, &tasks)?)
}

/// `harness campaign merge` of navigation shards: the local run's outputs from the shards' records.
pub fn nav_merge(dirs: &[PathBuf], out: &Path) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    let start = std::time::Instant::now();
    let (man, wall, context, series) = shard::merge::<NavContext, RunSeries>(dirs)?;
    nav_outputs(out, man.seed, man.runs, &context, series, start, wall)
}

/// Figures, `mean_errors.csv` and `summary.json` of the points of `context` from the runs' series in task order;
/// the wall time is `start`'s elapsed time plus `shard_wall_s` (the shards' own).
fn nav_outputs(
    out: &Path,
    seed: u64,
    runs: usize,
    context: &NavContext,
    series: Vec<RunSeries>,
    start: std::time::Instant,
    shard_wall_s: f64,
) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let sweep = context.sweep;
    let summaries = summaries(context, series, runs);
    match sweep {
        None => figures::nominal(out, &summaries[0])?,
        Some(Sweep::Sigma) => {
            figures::sweep(out, "fig15_sigma", |p| format!("sigma_pix = {} px", p.point.sigma_pix), &summaries)?
        }
        Some(Sweep::Markers) => {
            figures::sweep(out, "fig16_markers", |p| format!("{} markers", p.point.markers), &summaries)?
        }
    }
    let mut w = csv::Writer::from_path(out.join("mean_errors.csv"))?;
    let mut header = vec!["t".to_string()];
    for p in &summaries {
        let tag = format!("sigma{}_m{}", p.point.sigma_pix, p.point.markers);
        header.extend([format!("e_rho_m_{tag}"), format!("e_theta_deg_{tag}"), format!("nees_{tag}")]);
    }
    w.write_record(&header)?;
    for i in 0..summaries[0].curves.len() {
        let mut row = vec![format!("{}", summaries[0].curves[i][0])];
        for p in &summaries {
            row.extend(p.curves[i][1..].iter().map(|x| format!("{x:e}")));
        }
        w.write_record(&row)?;
    }
    w.flush()?;
    let wall = shard_wall_s + start.elapsed().as_secs_f64();
    // "Up to 40 %" (§5.2.8): improvement of the mean errors after 300 s relative to 10 markers.
    let improvement =
        (sweep == Some(Sweep::Markers)).then(|| {
            let base = &summaries[0];
            summaries
            .iter()
            .map(|p| serde_json::json!({
                "markers": p.point.markers,
                "e_rho_improvement_vs_10": 1.0 - p.mean_e_rho_after_300s_m / base.mean_e_rho_after_300s_m,
                "e_theta_improvement_vs_10": 1.0 - p.mean_e_theta_after_300s_deg / base.mean_e_theta_after_300s_deg,
            }))
            .collect::<Vec<_>>()
        });
    let summary = serde_json::json!({
        "system_file": context.system_file,
        "seed": seed,
        "runs": runs,
        "threads": rayon::current_num_threads(),
        "wall_time_s": wall,
        "points": summaries,
        "improvement_vs_10_markers": improvement,
        "paper": concat!(
            "§5.2.6: after convergence e_rho < 0.1 m, e_theta < 0.2 deg; ",
            "§5.2.8: up to 40 % better with 25-30 markers than 10",
        ),
    });
    std::fs::write(out.join("summary.json"), serde_json::to_string_pretty(&summary)?)?;
    let mut text = format!(
        "{} runs x {} point(s) in {wall:.1} s on {} threads\n",
        runs,
        summaries.len(),
        rayon::current_num_threads()
    );
    for p in &summaries {
        text += &format!(
            "  sigma_pix {:.1} px, {} markers: mean e_rho(t>=300 s) {:.4} m (max {:.4}), mean e_theta {:.4} deg \
             (max {:.4}); final {:.4} m / {:.4} deg; NEES inside 95 % bounds {:.1} % of steps ({:.1} % after 300 s); \
             range {:.1} -> {:.1} m\n",
            p.point.sigma_pix,
            p.point.markers,
            p.mean_e_rho_after_300s_m,
            p.max_mean_e_rho_after_300s_m,
            p.mean_e_theta_after_300s_deg,
            p.max_mean_e_theta_after_300s_deg,
            p.final_mean_e_rho_m,
            p.final_mean_e_theta_deg,
            100.0 * p.nees_fraction_inside,
            100.0 * p.nees_fraction_inside_after_300s,
            p.initial_range_m,
            p.final_range_m
        );
        if p.mean_e_rho_after_300s_m.is_nan() {
            text += "    (NaN: the run is shorter than 300 s, so no sample is at t >= 300 s)\n";
        }
    }
    let mut printed: Vec<&Override> = Vec::new();
    for o in summaries.iter().flat_map(|p| &p.overrides) {
        if !printed.contains(&o) {
            text += &format!("  override: {o}\n");
            printed.push(o);
        }
    }
    text += &format!("  wrote {}/{{summary.json, mean_errors.csv, *.png}}", out.display());
    Ok(text)
}
