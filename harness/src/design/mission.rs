//! `harness design mission`: the geometry of the whole rendezvous of paper §5.1 on one FER4BP target trajectory,
//! as the mission system (`harness/systems/mission.json`) flies it:
//!
//! - **t = 0, HP0**: 10 000 km from the target on the centre direction ([`Hp0Phase`] of the far-range design),
//!   `days_before + tof_far` before the reference aposelene;
//! - **far range** (§5.1.1): two-impulse transfer to **HP1** (100 km, centre direction, −V-bar side) arriving
//!   `days_before` before the aposelene (the far-range design's nominal: 1.5 d before, TOF 2.5 d);
//! - **HP1 hold** until `tof_close` before the aposelene;
//! - **close range** (§5.1.2, Table 1): two-impulse transfer to **HP2** (1 km on the unstable direction, the side
//!   chosen by [`close_range::plan`]) reached at the aposelene;
//! - the final approach (§5.1.3) from there, as `harness campaign approach`.
//!
//! The reference aposelene is the one after revolution `rev` of the transition. Everything is computed from the
//! ephemeris transition of `transition` (with SRP, as the FMUs' models have it); the system file holds the
//! resulting numbers, and `harness/tests/mission_design.rs` recomputes them and compares.

use super::close_range;
use super::far_range::{self, Hp0Phase};
use super::{out_dir, write_summary, Error, Target};
use cislunar::constants::DAY;
use cislunar::frames::Lvlh;
use cislunar::transition::Config;
use nalgebra::{Vector3, Vector6};
use std::path::Path;

/// Settings of the mission geometry.
#[derive(Debug, Clone)]
pub struct MissionDesign {
    pub transition: Config,
    /// Revolution of the transition whose aposelene is the HP2 epoch.
    pub rev: f64,
    /// HP1 arrival, days before the aposelene, and the far-range TOF, days (§5.1.1, Fig. 6).
    pub days_before: f64,
    pub tof_far_days: f64,
    /// Close-range TOF, hours (Table 1: 20 h impulsive).
    pub tof_close_h: f64,
    pub hp0_phase: Hp0Phase,
}

impl Default for MissionDesign {
    fn default() -> Self {
        Self {
            transition: Config { srp: true, ..Config::default() },
            rev: 2.0,
            days_before: 1.5,
            tof_far_days: 2.5,
            tof_close_h: 20.0,
            hp0_phase: Hp0Phase::Radial,
        }
    }
}

/// A holding point in the target's LVLH: position, velocity seen in LVLH (the guidance's `hp*.x_lvlh`,
/// `hp*.v_lvlh`), and its FMU time.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LvlhPoint {
    pub t: f64,
    pub x_lvlh: [f64; 3],
    pub v_lvlh: [f64; 3],
}

/// The mission geometry: what the mission system file sets.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Geometry {
    /// Scenario epoch (t = 0, HP0), TDB seconds past J2000: every FMU's `epoch`.
    pub epoch: f64,
    /// Target and chaser at t = 0, MCI (CislunarDynamics `target.r0/v0`, `chaser.r0/v0`).
    pub target_r0: [f64; 3],
    pub target_v0: [f64; 3],
    pub chaser_r0: [f64; 3],
    pub chaser_v0: [f64; 3],
    pub hp0: LvlhPoint,
    pub hp1: LvlhPoint,
    pub hp2: LvlhPoint,
    /// Phase durations, s: far range (7), HP1 hold (8), close range (4).
    pub tof_far: f64,
    pub tof_hold: f64,
    pub tof_close: f64,
    /// ΔV of the design's nominal transfers (from the exact holding states), m/s.
    pub dv_far_mps: f64,
    pub dv_close_mps: f64,
}

/// Relative state `rel` (MCI) at FMU time `t` in the LVLH of the target state `tgt`.
fn lvlh_point(target: &Target, t: f64, tgt: &Vector6<f64>, rel: &Vector6<f64>) -> LvlhPoint {
    let p = &target.traj.plant;
    let r = tgt.fixed_rows::<3>(0).into_owned();
    let l = Lvlh::new(&r, &tgt.fixed_rows::<3>(3).into_owned(), &p.acceleration(&r, &p.target, &p.bodies(t)));
    let (x, v) = l.to_lvlh(&rel.fixed_rows::<3>(0).into_owned(), &rel.fixed_rows::<3>(3).into_owned());
    LvlhPoint { t, x_lvlh: x.into(), v_lvlh: v.into() }
}

/// Whole seconds, so that every phase boundary falls on the mission's 60 s communication grid.
fn on_grid(s: f64) -> f64 {
    (s / 60.0).round() * 60.0
}

/// Computes the geometry.
pub fn geometry(d: &MissionDesign) -> Result<Geometry, Error> {
    let target = Target::build(&d.transition)?;
    let tof_close = on_grid(d.tof_close_h * 3600.0);
    let close = close_range::plan(&target, d.rev, tof_close)?;
    let apo = close.t2 + target.traj.plant.epoch;
    let tof_far = on_grid(d.tof_far_days * DAY);
    let before = on_grid(d.days_before * DAY);
    let far = far_range::case(&target, apo, before / DAY, tof_far / DAY, d.hp0_phase)?;
    let transfer = far_range::solve(&target, &far)?;
    // FMU time 0 is HP0.
    let t0 = far.t0;
    let epoch = target.traj.plant.epoch + t0;
    let at = |t: f64| target.traj.state_at(target.traj.plant.epoch + t);
    let tgt0 = at(t0)?;
    let shift = |mut p: LvlhPoint| {
        p.t -= t0;
        p
    };
    let chaser0 = tgt0 + far.hp0;
    let v3 = |x: &Vector6<f64>, i: usize| -> [f64; 3] { Vector3::from(x.fixed_rows::<3>(i)).into() };
    Ok(Geometry {
        epoch,
        target_r0: v3(&tgt0, 0),
        target_v0: v3(&tgt0, 3),
        chaser_r0: v3(&chaser0, 0),
        chaser_v0: v3(&chaser0, 3),
        hp0: shift(lvlh_point(&target, t0, &tgt0, &far.hp0)),
        hp1: shift(lvlh_point(&target, far.t1, &at(far.t1)?, &far.hp1)),
        hp2: shift(lvlh_point(&target, close.t2, &at(close.t2)?, &close.hp2.rel())),
        tof_far,
        tof_hold: close.t1 - far.t1,
        tof_close,
        dv_far_mps: transfer.dv_total,
        dv_close_mps: close.transfer.dv_total,
    })
}

/// Runs the subcommand: `summary.json` (the [`Geometry`]) into `runs/<name>/`.
pub fn run(d: &MissionDesign, runs: &Path, name: &str) -> Result<Geometry, Error> {
    let dir = out_dir(runs, name)?;
    let g = geometry(d)?;
    write_summary(&dir, &g)?;
    Ok(g)
}

/// Closing TOF the mission system gives the guidance (`tof.phase2`, Table 2: 1 h); the camera and the vision
/// filter join at its end, at HP3 (as in `harness campaign approach`).
pub const TOF_CLOSING: f64 = 3600.0;
/// Time after the HP2 arrival the mission system runs: the closing, the longest HP3 hold (`hold.max`, 1800 s)
/// and the final translation with margin (as `harness/systems/approach.json`'s stop).
pub const AFTER_HP2: f64 = 9000.0;
/// Communication steps: 60 s until this long before the HP2 arrival, 1 s from there (issue 10 item 2: 1 s inside
/// 2 km; the close-range arc is inside ~2 km for its last hour).
pub const FINE_BEFORE_HP2: f64 = 3600.0;

/// Writes `g` into a mission system file `system` (JSON): the epochs, the initial states, the guidance's holding
/// points and phase durations, the late starts of the camera and the vision filter, the stop time and the
/// communication-step schedule. The rest of the file (connections, other parameters) is kept.
pub fn apply(g: &Geometry, system: &mut serde_json::Value) -> Result<(), Error> {
    use serde_json::json;
    let fmus = system.get_mut("fmus").and_then(|f| f.as_object_mut()).ok_or("system file: no \"fmus\" object")?;
    let mut set = |fmu: &str, key: &str, v: serde_json::Value| -> Result<(), Error> {
        let f = fmus.get_mut(fmu).and_then(|f| f.as_object_mut()).ok_or(format!("system file: no fmus.{fmu}"))?;
        let p = f.entry("parameters").or_insert_with(|| json!({}));
        p.as_object_mut().ok_or(format!("system file: fmus.{fmu}.parameters is not an object"))?.insert(key.into(), v);
        Ok(())
    };
    for fmu in ["dynamics", "ground", "radionav", "guidance"] {
        set(fmu, "epoch", json!(g.epoch))?;
    }
    set("dynamics", "target.orbit", json!(0))?;
    set("dynamics", "target.r0", json!(g.target_r0))?;
    set("dynamics", "target.v0", json!(g.target_v0))?;
    // The target holds LVLH turned 180° about V-bar with its own attitude control (CislunarDynamics §Target
    // attitude control): over the days of the mission, gravity gradient near perilune would tumble it.
    set("dynamics", "target.att_init", json!(1))?;
    set("dynamics", "target.acs.mode", json!(1))?;
    set("dynamics", "chaser.init_frame", json!(1))?;
    set("dynamics", "chaser.r0", json!(g.chaser_r0))?;
    set("dynamics", "chaser.v0", json!(g.chaser_v0))?;
    set("guidance", "tof.phase7", json!(g.tof_far))?;
    set("guidance", "tof.phase8", json!(g.tof_hold))?;
    set("guidance", "tof.phase4", json!(g.tof_close))?;
    set("guidance", "tof.phase2", json!(TOF_CLOSING))?;
    set("guidance", "hp1.x_lvlh", json!(g.hp1.x_lvlh))?;
    set("guidance", "hp1.v_lvlh", json!(g.hp1.v_lvlh))?;
    set("guidance", "hp2.x_lvlh", json!(g.hp2.x_lvlh))?;
    set("guidance", "hp2.v_lvlh", json!(g.hp2.v_lvlh))?;
    let hp3 = g.hp2.t + TOF_CLOSING;
    for fmu in ["camera", "navigation"] {
        fmus.get_mut(fmu)
            .and_then(|f| f.as_object_mut())
            .ok_or(format!("system file: no fmus.{fmu}"))?
            .insert("start".into(), json!(hp3));
    }
    let root = system.as_object_mut().ok_or("system file: not a JSON object")?;
    root.insert("stop".into(), json!(g.hp2.t + AFTER_HP2));
    root.remove("step");
    root.insert(
        "schedule".into(),
        json!([{ "from": 0.0, "step": 60.0 }, { "from": g.hp2.t - FINE_BEFORE_HP2, "step": 1.0 }]),
    );
    Ok(())
}

/// `--write-system`: rewrites the mission system file at `path` with [`apply`].
pub fn write_system(g: &Geometry, path: &Path) -> Result<(), Error> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", path.display()))?;
    apply(g, &mut v)?;
    std::fs::write(path, layout(&v)?).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    Ok(())
}

/// A system file laid out for reading: `step`, `stop`, `schedule` first, one line per FMU and per connection.
fn layout(v: &serde_json::Value) -> Result<String, Error> {
    let root = v.as_object().ok_or("system file: not a JSON object")?;
    let c = |x: &serde_json::Value| serde_json::to_string(x);
    let mut keys: Vec<&String> = root.keys().collect();
    let rank = |k: &str| ["step", "stop", "schedule", "fmus", "order", "connections"].iter().position(|x| *x == k);
    keys.sort_by_key(|k| rank(k).unwrap_or(usize::MAX));
    let mut parts = Vec::new();
    for k in keys {
        let x = &root[k];
        let body = match (k.as_str(), x) {
            ("fmus", serde_json::Value::Object(m)) => {
                let rows: Result<Vec<String>, serde_json::Error> =
                    m.iter().map(|(n, f)| Ok(format!("    {}: {}", c(&n.as_str().into())?, c(f)?))).collect();
                format!("{{\n{}\n  }}", rows?.join(",\n"))
            }
            ("connections", serde_json::Value::Array(a)) => {
                let rows: Result<Vec<String>, _> = a.iter().map(|r| c(r).map(|r| format!("    {r}"))).collect();
                format!("[\n{}\n  ]", rows?.join(",\n"))
            }
            _ => c(x)?,
        };
        parts.push(format!("  {}: {body}", c(&k.as_str().into())?));
    }
    Ok(format!("{{\n{}\n}}\n", parts.join(",\n")))
}
