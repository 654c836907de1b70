//! RadiometricNavigation: the absolute-state EKF of paper §5.2.1 as an FMI 2.0 Co-Simulation model. It
//! estimates the target's and the chaser's MCI position and velocity from two-way ground tracking of both
//! spacecraft and the chaser–target cross-link (the GroundStations FMU's outputs, measurement model
//! [`cislunar::tracking`]), and from them the relative state in MCI and LVLH. The filter is [`filter`], the
//! measurement models [`measure`]. Interface, equations and noise sources in this folder's readme.md.

pub mod burn;
pub mod filter;
pub mod measure;

use burn::{Pending, Spec};
use cislunar::constants::{DEFAULT_EPOCH, G0};
use cislunar::ephemeris::Ephemeris;
use cislunar::frames::Lvlh;
use cislunar::plant::{Model, Plant, Switches};
use cislunar_fmu_params::craft::CraftParams;
use cislunar_fmu_params::ephemeris_path;
use cislunar_fmu_params::imu::{ImuVars, Sample};
use cislunar_fmu_params::stations::StationVars;
use filter::{update, Dynamics, Estimate, Mat12, Outcome, Vec12};
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, Str, TableBuilder, Values, Variable};
use measure::{Kind, Measurement, Models};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

#[cfg(feature = "export")]
mod fmu;

/// Ground-tracking slots per spacecraft (slot k = station k of the station list).
pub const SLOTS: usize = cislunar_fmu_params::stations::STATION_SLOTS;
/// Names of the two spacecraft, in state order.
pub const CRAFT: [&str; 2] = ["target", "chaser"];

/// Default initial target state: the 9:2 NRHO apolune state of CislunarDynamics' default (`target.orbit = 1`)
/// at the default epoch, rounded to 1 m and 1 mm/s (a test recomputes it from [`cislunar::cr3bp::NRHO_9_2`]).
pub const DEFAULT_TARGET: ([f64; 3], [f64; 3]) =
    ([-7_980_008.0, 27_719_983.0, -65_119_173.0], [-29.232, 57.951, 28.251]);
/// Default initial chaser state: 100 km behind the default target on V-bar (HP0-like), at rest in LVLH,
/// rounded likewise.
pub const DEFAULT_CHASER: ([f64; 3], [f64; 3]) =
    ([-7_938_713.0, 27_638_117.0, -65_159_082.0], [-28.808, 58.193, 28.193]);

/// One ground-tracking input slot.
#[derive(Debug, Clone, Copy)]
struct Slot {
    t: Real,
    station: Option<Int>,
    valid: Bool,
    range: Real,
    rate: Real,
}

#[derive(Debug, Clone)]
struct Layout {
    epoch: Real,
    ephemeris_file: Str,
    crafts: [CraftParams; 2],
    stations: StationVars,
    q_acc: [Real; 2],
    max_dt: Real,
    gate: Real,
    valid_sigma: Real,
    linearity: Real,
    init: [[[Real; 3]; 2]; 2],
    var: [Real; 2],
    dv_sigma: [Real; 2],
    recover_count: Int,
    recover_var: [Real; 2],
    recover_factor: Real,
    burn: [Real; 3],
    ground: [[Slot; SLOTS]; 2],
    xlink: Slot,
    u_a: [Real; 3],
    u_dv: [Real; 3],
    u_dv_count: Int,
    imu: ImuVars,
    chaser_q: [Real; 4],
    out_state: [[[Real; 3]; 2]; 2],
    out_sigma: [[[Real; 3]; 2]; 2],
    est_x: [Real; 3],
    est_xdot: [Real; 3],
    est_x_lvlh: [Real; 3],
    est_v_lvlh: [Real; 3],
    sigma_x: [Real; 3],
    sigma_xdot: [Real; 3],
    cov: Vec<Real>,
    valid: Bool,
    nis: Real,
    nis_dof: Int,
    used: Int,
    rejected: Int,
    rejected_total: Int,
    deferred: Int,
    update_t: Real,
    recoveries: Int,
    burns: [Int; 3],
    time: Real,
}

/// Names of the 12 states, for descriptions.
const STATE_NAMES: [&str; 12] =
    ["r_T,x", "r_T,y", "r_T,z", "v_T,x", "v_T,y", "v_T,z", "r_C,x", "r_C,y", "r_C,z", "v_C,x", "v_C,y", "v_C,z"];

/// Unit of covariance element (i, j) (0-based): m² between positions, m²/s position–velocity, m²/s² velocities.
fn cov_unit(i: usize, j: usize) -> &'static str {
    match ((i % 6) >= 3, (j % 6) >= 3) {
        (false, false) => "m2",
        (true, true) => "m2/s2",
        _ => "m2/s",
    }
}

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let epoch = t.param_real("epoch", DEFAULT_EPOCH, Some("s"), "scenario epoch at t = 0, TDB seconds past J2000");
    let ephemeris_file = t.param_string("ephemeris_file", "", "SPK type-2 kernel path; empty = bundled DE421 excerpt");
    let crafts = [CraftParams::declare(&mut t, 0), CraftParams::declare(&mut t, 1)];
    let stations = StationVars::declare(&mut t);
    let q_acc = CRAFT.map(|who| {
        t.param_real(
            &format!("Q.{who}_acc"),
            1e-18,
            Some("m2/s3"),
            "process noise: white acceleration PSD of this spacecraft (unmodelled forces, readme §Process noise)",
        )
    });
    let max_dt = t.param_real(
        "predict.max_dt",
        600.0,
        Some("s"),
        "longest single prediction interval (the process noise is formed per interval)",
    );
    let gate = t.param_real(
        "gate.chi2",
        10.83,
        None,
        "chi-square gate on a scalar measurement's normalised innovation, 1 dof (10.83 = 99.9 %)",
    );
    let valid_sigma = t.param_real(
        "valid.sigma_x",
        33.3,
        Some("m"),
        "valid when every axis of sigma.x is at most this (33.3 m: the 100 m 3-sigma HP2 dispersion, paper 5.1.2)",
    );
    let linearity = t.param_real(
        "xlink.linearity",
        0.05,
        None,
        "a cross-link range or rate is used only while the 1-sigma of its second-order term is at most this \
         fraction of its sigma.xlink_* (readme: Cross-link linearity)",
    );
    let init = [(DEFAULT_TARGET, 0), (DEFAULT_CHASER, 1)].map(|((r, v), k)| {
        let who = CRAFT[k];
        [
            t.param_reals(&format!("init.{who}.r"), r, Some("m"), "initial estimate of the position, MCI"),
            t.param_reals(&format!("init.{who}.v"), v, Some("m/s"), "initial estimate of the velocity, MCI"),
        ]
    });
    let var = [
        t.param_real("P0.var_r", 1e4, Some("m2"), "initial variance of each position component of both spacecraft"),
        t.param_real("P0.var_v", 1e-6, Some("m2/s2"), "initial variance of each velocity component of both spacecraft"),
    ];
    let dv_sigma = [
        t.param_real(
            "dv.sigma_mag",
            0.005,
            None,
            "1-sigma relative magnitude error of an executed impulse (CislunarDynamics exec.sigma_mag; readme: Impulses)",
        ),
        t.param_real(
            "dv.sigma_point",
            0.0,
            Some("rad"),
            "1-sigma pointing error of an executed impulse per perpendicular axis (CislunarDynamics exec.sigma_point)",
        ),
    ];
    let recover_count = t.param_integer(
        "recover.count",
        5,
        "consecutive chaser ranges (or rates), ground or cross-link, rejected by the gate that re-open the chaser's \
         covariance (readme: Recovery from a gate lock-out); 0 = never",
    );
    let recover_var = [
        t.param_real(
            "recover.var_r",
            1.0,
            Some("m2"),
            "variance added to each chaser position component at the first recovery from a gate lock-out",
        ),
        t.param_real(
            "recover.var_v",
            1e-4,
            Some("m2/s2"),
            "variance added to each chaser velocity component at the first recovery from a gate lock-out",
        ),
    ];
    let recover_factor = t.param_real(
        "recover.factor",
        10.0,
        None,
        "each further recovery with no chaser measurement used since the last one adds this many times more variance",
    );
    let burn = [
        t.param_real(
            "burn.gate",
            30.0,
            None,
            "burn check: chi-square gate (3 degrees of freedom) on the accelerometer's velocity change over an impulse's \
             step minus the commanded one; beyond it the measured impulse replaces the commanded one (0: off)",
        ),
        t.param_real(
            "burn.sigma_f",
            30e-6 * G0,
            Some("m/s2"),
            "burn check: accelerometer bias 1-sigma per axis, its specification (30 ug: AttitudeSensors accel.bias class)",
        ),
        t.param_real(
            "burn.vrw",
            0.03 / 60.0,
            None,
            "burn check: accelerometer velocity random walk, m/s/sqrt(s), its specification (AttitudeSensors accel.vrw)",
        ),
    ];
    let slot = |t: &mut TableBuilder, p: &str, station: bool| Slot {
        t: t.input_real(&format!("{p}.t"), -1.0, Some("s"), "time tag (reception time, FMU time; -1 = none yet)"),
        station: station.then(|| t.input_integer(&format!("{p}.station"), 0, "station id of the measurement")),
        valid: t.input_boolean(&format!("{p}.valid"), false, "the sensor reports the measurement as valid"),
        range: t.input_real(&format!("{p}.range"), 0.0, Some("m"), "range (two-way: half the round trip)"),
        rate: t.input_real(&format!("{p}.rate"), 0.0, Some("m/s"), "range rate"),
    };
    let ground = CRAFT.map(|who| std::array::from_fn(|k| slot(&mut t, &format!("{who}.meas[{}]", k + 1), true)));
    let xlink = slot(&mut t, "xlink", false);
    let u_a = t.input_reals("u.a", [0.0; 3], Some("m/s2"), "commanded chaser acceleration, MCI (known control)");
    let u_dv = t.input_reals("u.dv", [0.0; 3], Some("m/s"), "latest commanded chaser impulse, MCI");
    let u_dv_count =
        t.input_integer("u.dv_count", 0, "impulse counter: each change applies u.dv at the start of the next step");
    let imu = ImuVars::declare(&mut t, "impulses are not checked");
    let chaser_q = t.input_reals(
        "chaser.q",
        [0.0, 0.0, 0.0, 1.0],
        None,
        "estimated chaser attitude q_IB at imu.t, scalar last (AttitudeSensors chaser.q_est): turns imu.f into MCI",
    );
    let out_state = CRAFT.map(|who| {
        [
            t.output_reals(&format!("{who}.r"), Some("m"), "estimated position, MCI"),
            t.output_reals(&format!("{who}.v"), Some("m/s"), "estimated velocity, MCI"),
        ]
    });
    let out_sigma = CRAFT.map(|who| {
        [
            t.output_reals(&format!("sigma.{who}_r"), Some("m"), "1-sigma of the position, per MCI axis"),
            t.output_reals(&format!("sigma.{who}_v"), Some("m/s"), "1-sigma of the velocity, per MCI axis"),
        ]
    });
    let est_x = t.output_reals("est.x", Some("m"), "estimate of x = r_C - r_T, MCI axes");
    let est_xdot = t.output_reals("est.xdot", Some("m/s"), "estimate of xdot = v_C - v_T, MCI axes");
    let est_x_lvlh = t.output_reals("est.x_lvlh", Some("m"), "estimate of x in LVLH (V-bar, H-bar, R-bar)");
    let est_v_lvlh =
        t.output_reals("est.v_lvlh", Some("m/s"), "estimate of the relative velocity seen in the rotating LVLH frame");
    let sigma_x = t.output_reals("sigma.x", Some("m"), "1-sigma of x, per MCI axis");
    let sigma_xdot = t.output_reals("sigma.xdot", Some("m/s"), "1-sigma of xdot, per MCI axis");
    let mut cov = Vec::new();
    for (i, a) in STATE_NAMES.iter().enumerate() {
        for (j, b) in STATE_NAMES.iter().enumerate().skip(i) {
            cov.push(t.output_real(
                &format!("cov[{},{}]", i + 1, j + 1),
                Some(cov_unit(i, j)),
                &format!("covariance of ({a}, {b})"),
            ));
        }
    }
    let valid = t.output_boolean("valid", "at least one measurement used and every axis of sigma.x <= valid.sigma_x");
    let nis = t.output_real("nis", None, "sum of the normalised innovations squared of the updates in the last step");
    let nis_dof = t.output_integer("nis.dof", "degrees of freedom of nis (scalar measurements used in the last step)");
    let used = t.output_integer("meas.used", "scalar measurements used in the last step");
    let rejected = t.output_integer(
        "meas.rejected",
        "scalar measurements rejected in the last step (chi-square gate, non-finite, unknown station, time tag)",
    );
    let rejected_total = t.output_integer("meas.rejected_total", "scalar measurements rejected since initialisation");
    let deferred = t.output_integer(
        "meas.deferred",
        "cross-link ranges and rates of the last step not used because the relative geometry makes them nonlinear",
    );
    let update_t = t.output_real("update.t", Some("s"), "time tag of the last measurement used (-1 before the first)");
    let recoveries = t.output_integer(
        "recoveries",
        "recoveries from a gate lock-out since initialisation (chaser covariance re-opened, recover.*)",
    );
    let burns = [
        t.output_integer("burns.checked", "impulses compared with the accelerometer since initialisation (burn check)"),
        t.output_integer(
            "burns.corrected",
            "impulses whose measured velocity change replaced the commanded one (outside burn.gate)",
        ),
        t.output_integer(
            "burns.unchecked",
            "impulses applied as commanded with no accelerometer sample of their step (logged with the reason)",
        ),
    ];
    let time = t.time();
    (
        Layout {
            epoch,
            ephemeris_file,
            crafts,
            stations,
            q_acc,
            max_dt,
            gate,
            valid_sigma,
            linearity,
            init,
            var,
            dv_sigma,
            recover_count,
            recover_var,
            recover_factor,
            burn,
            ground,
            xlink,
            u_a,
            u_dv,
            u_dv_count,
            imu,
            chaser_q,
            out_state,
            out_sigma,
            est_x,
            est_xdot,
            est_x_lvlh,
            est_v_lvlh,
            sigma_x,
            sigma_xdot,
            cov,
            valid,
            nis,
            nis_dof,
            used,
            rejected,
            rejected_total,
            deferred,
            update_t,
            recoveries,
            burns,
            time,
        },
        t.finish(),
    )
}

fmi2::variable_table!(Layout, build_table);

/// Counts of the last step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct StepReport {
    pub nis: f64,
    pub used: u32,
    pub rejected: u32,
    pub deferred: u32,
}

/// The filter configuration rebuilt from the parameters (holds the loaded ephemeris).
#[derive(Clone)]
struct Config {
    dynamics: Dynamics,
    models: Models,
    gate: f64,
    valid_sigma: f64,
    linearity: f64,
    /// Execution error of an impulse: 1σ relative magnitude and 1σ pointing per perpendicular axis (rad).
    dv_sigma: [f64; 2],
    /// Recovery from a gate lock-out: consecutive fully gated chaser samples (0: never), and the variances
    /// [var_r, var_v] then added ([`filter::reopen`]).
    recover_count: u32,
    recover_var: [f64; 2],
    /// Growth of the added variances per further recovery with no chaser scalar used in between.
    recover_factor: f64,
    /// The burn check's accelerometer specification and gate.
    burn: Spec,
}

/// The radiometric navigation model.
#[derive(Clone, Serialize, Deserialize)]
pub struct RadioNavModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    /// Rebuilt from the parameters after deserialisation.
    #[serde(skip)]
    config: Option<Config>,
    est: Option<Estimate>,
    /// Last time tag seen per input slot (bits; target slots, chaser slots, cross-link), so that each sample is
    /// processed once.
    last_tag: Vec<u64>,
    dv_count: i32,
    /// The cross-link range / rate is being deferred as nonlinear (logged once per change).
    deferring: [bool; 2],
    report: StepReport,
    rejected_total: u64,
    update_t: f64,
    /// Per component (range, rate): consecutive chaser scalars rejected by the gate (the gate lock-out count).
    lockout: [u32; 2],
    /// Recoveries from a gate lock-out since initialisation.
    recoveries: u32,
    /// Recoveries since the last chaser sample with every scalar used (the variance added grows with it).
    escalation: u32,
    /// Since the last recovery, until a cross-link scalar is linear again: the cross-link is not deferred.
    recovering: bool,
    /// The last impulse applied, until the accelerometer sample of its step is seen (burn check).
    pending: Option<Pending>,
    /// The `chaser.q` input of the last step (the attitude at the start of the latest accelerometer interval).
    last_q: [f64; 4],
    /// Impulses checked, corrected and left unchecked (burn check).
    burns: [u32; 3],
}

fn error(msg: String) -> FmuError {
    FmuError::Error(msg)
}

/// A `chaser.q` input as a unit quaternion, or why it is not one.
fn unit([x, y, z, w]: [f64; 4]) -> Result<UnitQuaternion<f64>, String> {
    let q = Quaternion::new(w, x, y, z);
    if q.norm() > 0.5 && q.norm() < 1.5 {
        Ok(UnitQuaternion::from_quaternion(q))
    } else {
        Err(format!("input chaser.q = {:?}: not a unit quaternion (norm {})", [x, y, z, w], q.norm()))
    }
}

impl RadioNavModel {
    fn build_config(v: &Values, l: &Layout, ctx: &Context) -> Result<Config, FmuError> {
        let path = ephemeris_path(v.string(l.ephemeris_file), ctx.resources());
        let eph =
            Ephemeris::from_file(&path).map_err(|e| error(format!("ephemeris_file '{}': {e}", path.display())))?;
        let eph = Arc::new(eph);
        let target = l.crafts[0].read(v, "target")?;
        let chaser = l.crafts[1].read(v, "chaser")?;
        let epoch = v.real(l.epoch);
        let plant = Plant::new(Model::Fer4bp, epoch, eph.clone(), target, chaser, Switches::default())
            .map_err(|e| error(format!("epoch = {epoch} s TDB: {e} (ephemeris_file '{}')", path.display())))?;
        let nonneg = |vr: Real, name: &str| {
            let x = v.real(vr);
            if x >= 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(error(format!("{name} = {x}: must be finite and >= 0")))
            }
        };
        let positive = |vr: Real, name: &str| {
            let x = v.real(vr);
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(error(format!("{name} = {x}: must be finite and > 0")))
            }
        };
        let q_acc = [nonneg(l.q_acc[0], "Q.target_acc")?, nonneg(l.q_acc[1], "Q.chaser_acc")?];
        let max_dt = positive(l.max_dt, "predict.max_dt")?;
        let gate = positive(l.gate, "gate.chi2")?;
        let valid_sigma = positive(l.valid_sigma, "valid.sigma_x")?;
        let linearity = nonneg(l.linearity, "xlink.linearity")?;
        let dv_sigma = [nonneg(l.dv_sigma[0], "dv.sigma_mag")?, nonneg(l.dv_sigma[1], "dv.sigma_point")?];
        let recover_count = v.integer(l.recover_count);
        let recover_count = u32::try_from(recover_count)
            .map_err(|_| error(format!("recover.count = {recover_count}: must be >= 0 (0 = never)")))?;
        let recover_var = [nonneg(l.recover_var[0], "recover.var_r")?, nonneg(l.recover_var[1], "recover.var_v")?];
        let recover_factor = v.real(l.recover_factor);
        if !(recover_factor >= 1.0 && recover_factor.is_finite()) {
            return Err(error(format!("recover.factor = {recover_factor}: must be finite and >= 1")));
        }
        let burn = Spec {
            gate: nonneg(l.burn[0], "burn.gate")?,
            sigma_f: positive(l.burn[1], "burn.sigma_f")?,
            vrw: nonneg(l.burn[2], "burn.vrw")?,
        };
        let stations = l.stations.read(v)?;
        let sigmas = l.stations.sigmas(v)?;
        for (name, x) in [
            ("sigma.range", sigmas.range),
            ("sigma.rate", sigmas.rate),
            ("sigma.xlink_range", sigmas.xlink_range),
            ("sigma.xlink_rate", sigmas.xlink_rate),
        ] {
            if x <= 0.0 {
                return Err(error(format!("{name} = {x}: the filter's measurement noise must be > 0")));
            }
        }
        Ok(Config {
            dynamics: Dynamics::new(&plant, q_acc, max_dt),
            models: Models { ephemeris: eph, epoch, stations, sigmas },
            gate,
            valid_sigma,
            linearity,
            dv_sigma,
            recover_count,
            recover_var,
            recover_factor,
            burn,
        })
    }

    fn initial_estimate(v: &Values, l: &Layout) -> Result<Estimate, FmuError> {
        let mut x = Vec12::zeros();
        for (k, who) in CRAFT.iter().enumerate() {
            for (b, what) in ["r", "v"].iter().enumerate() {
                let c = v.reals(&l.init[k][b]);
                if let Some(i) = c.iter().position(|c| !c.is_finite()) {
                    return Err(error(format!("init.{who}.{what}[{}] = {}: must be finite", i + 1, c[i])));
                }
                x.fixed_rows_mut::<3>(6 * k + 3 * b).copy_from_slice(&c);
            }
            let r = x.fixed_rows::<3>(6 * k).norm();
            if !(r > cislunar::constants::R_MOON) {
                return Err(error(format!(
                    "init.{who}.r = {:?}: must lie outside the Moon (|r| = {r} m <= 1737.4 km)",
                    v.reals(&l.init[k][0])
                )));
            }
        }
        let mut p = Mat12::zeros();
        for (b, name) in ["P0.var_r", "P0.var_v"].iter().enumerate() {
            let s = v.real(l.var[b]);
            if !(s > 0.0 && s.is_finite()) {
                return Err(error(format!("{name} = {s}: must be finite and > 0")));
            }
            for k in 0..2 {
                for a in 0..3 {
                    p[(6 * k + 3 * b + a, 6 * k + 3 * b + a)] = s;
                }
            }
        }
        // The estimate holds at the start time, on the system's time axis (docs/fmi.md §Time axis).
        Ok(Estimate { t: v.real(l.time), x, p })
    }

    /// The input slots in processing order: target ground slots, chaser ground slots, the cross-link.
    fn slots(&self) -> Vec<(Kind, Slot)> {
        let l = &self.layout;
        let mut out = Vec::new();
        for (k, slots) in l.ground.iter().enumerate() {
            out.extend(slots.iter().map(|s| (Kind::Ground { craft: k }, *s)));
        }
        out.push((Kind::Crosslink, l.xlink));
        out
    }

    /// The samples not seen before, marked as seen (a sample is identified by its time tag).
    fn fresh(&mut self, v: &Values) -> Vec<Measurement> {
        let mut out = Vec::new();
        for (i, (kind, s)) in self.slots().into_iter().enumerate() {
            let tag = v.real(s.t);
            if !v.boolean(s.valid) || tag.to_bits() == self.last_tag[i] {
                continue;
            }
            self.last_tag[i] = tag.to_bits();
            let station = s.station.map_or(0, |vr| v.integer(vr));
            out.push(Measurement { kind, slot: i, tag, station, range: v.real(s.range), rate: v.real(s.rate) });
        }
        // Time order; equal tags keep the slot order. Non-finite tags sort last and are rejected there.
        out.sort_by(|a, b| a.tag.total_cmp(&b.tag));
        out
    }

    fn write(&self, v: &mut Values) {
        let l = &self.layout;
        let cfg = self.config.as_ref().expect("configured at initialisation");
        let e = self.est.as_ref().expect("estimate initialised");
        let sd = |i: usize| e.p[(i, i)].max(0.0).sqrt();
        for k in 0..2 {
            let (r, vel) = e.craft(k);
            v.set_reals(&l.out_state[k][0], r.into());
            v.set_reals(&l.out_state[k][1], vel.into());
            for b in 0..2 {
                v.set_reals(&l.out_sigma[k][b], std::array::from_fn(|a| sd(6 * k + 3 * b + a)));
            }
        }
        let (x, xdot) = e.relative();
        let pr = e.relative_covariance();
        let sx: [f64; 3] = std::array::from_fn(|a| pr[(a, a)].max(0.0).sqrt());
        let sv: [f64; 3] = std::array::from_fn(|a| pr[(3 + a, 3 + a)].max(0.0).sqrt());
        v.set_reals(&l.est_x, x.into());
        v.set_reals(&l.est_xdot, xdot.into());
        v.set_reals(&l.sigma_x, sx);
        v.set_reals(&l.sigma_xdot, sv);
        let (rt, vt) = e.craft(0);
        let a_t = cfg.dynamics.acceleration(0, e.t, &rt);
        let (xl, vl) = Lvlh::new(&rt, &vt, &a_t).to_lvlh(&x, &xdot);
        v.set_reals(&l.est_x_lvlh, xl.into());
        v.set_reals(&l.est_v_lvlh, vl.into());
        let mut n = 0;
        for i in 0..12 {
            for j in i..12 {
                v.set_real(l.cov[n], e.p[(i, j)]);
                n += 1;
            }
        }
        let valid = self.update_t >= 0.0 && sx.iter().all(|s| *s <= cfg.valid_sigma);
        v.set_boolean(l.valid, valid);
        v.set_real(l.nis, self.report.nis);
        v.set_integer(l.nis_dof, self.report.used as i32);
        v.set_integer(l.used, self.report.used as i32);
        v.set_integer(l.rejected, self.report.rejected as i32);
        v.set_integer(l.rejected_total, self.rejected_total.min(i32::MAX as u64) as i32);
        v.set_integer(l.deferred, self.report.deferred as i32);
        v.set_real(l.update_t, self.update_t);
        v.set_integer(l.recoveries, self.recoveries.min(i32::MAX as u32) as i32);
        for (vr, n) in l.burns.iter().zip(self.burns) {
            v.set_integer(*vr, n.min(i32::MAX as u32) as i32);
        }
    }

    /// The gate lock-out watch (readme §Recovery from a gate lock-out), after a chaser sample `m` was processed
    /// (`used`, `gated`: its range and its rate): per component, a scalar used ends a lock-out and one gated extends
    /// it; `recover.count` gated in a row re-open the chaser's covariance ([`filter::reopen`]) by `recover.var_*`
    /// times `recover.factor` to the number of recoveries since the last sample with every scalar used, logged.
    fn watch_lockout(
        &mut self,
        e: &mut Estimate,
        m: &Measurement,
        used: [bool; 2],
        gated: [bool; 2],
        cfg: &Config,
        ctx: &mut Context,
    ) {
        for c in 0..2 {
            if used[c] {
                self.lockout[c] = 0;
            } else if gated[c] {
                self.lockout[c] += 1;
            }
        }
        if used.iter().any(|u| *u) && !gated.iter().any(|g| *g) {
            self.escalation = 0;
        }
        let Some(c) = (0..2).find(|&c| cfg.recover_count > 0 && self.lockout[c] >= cfg.recover_count) else {
            return;
        };
        let scale = cfg.recover_factor.powi(self.escalation.min(64) as i32);
        let var = cfg.recover_var.map(|x| x * scale);
        self.lockout = [0; 2];
        self.recoveries += 1;
        self.escalation += 1;
        self.recovering = true;
        filter::reopen(e, var);
        ctx.log_warning(&format!(
            "t = {} s: gate lock-out, {} chaser {}s in a row rejected by gate.chi2 (the last {}): the chaser's \
             covariance re-opened by {} m2 and {} m2/s2 per axis (recover.var_* x recover.factor^{}; recovery {})",
            m.tag,
            cfg.recover_count,
            measure::COMPONENTS[c],
            m.describe(),
            var[0],
            var[1],
            self.escalation - 1,
            self.recoveries
        ));
    }

    /// The accelerometer sample and the attitude that turns it into MCI, the mid-interval one as AttitudeSensors
    /// measures it (half-way from the last step's `chaser.q` to this one's); the reason when there is none.
    fn imu_sample(&self, v: &Values) -> Result<(Sample, UnitQuaternion<f64>), String> {
        let l = &self.layout;
        let s = l.imu.read(v)?.ok_or("no accelerometer sample (imu.t < 0: not connected, or none yet)")?;
        let [q0, q1] = [self.last_q, v.reals(&l.chaser_q)].map(unit);
        let (q0, q1) = (q0?, q1?);
        Ok((s, q0.try_slerp(&q1, 0.5, 1e-12).unwrap_or(q1)))
    }

    /// The burn check of the pending impulse (readme §Burn check), at filter time `t`: with the sample of its
    /// step, the measured velocity change is compared with the commanded one and replaces it outside
    /// `burn.gate`; without it once the step is over, the impulse stays as commanded, counted and logged.
    fn check_burn(
        &mut self,
        e: &mut Estimate,
        imu: &Result<(Sample, UnitQuaternion<f64>), String>,
        t: f64,
        cfg: &Config,
        ctx: &mut Context,
    ) {
        let Some(p) = self.pending else {
            return;
        };
        let why = match imu {
            Ok((s, q)) if p.matches(s.t, s.dt) => {
                let measured = q * s.f * s.dt;
                let c = p.compare(&measured, s.dt, &cfg.burn, cfg.dv_sigma);
                self.burns[0] += 1;
                self.pending = None;
                if c.d2 > cfg.burn.gate {
                    filter::correct_burn(e, &c.delta, e.t - p.t0, c.var_meas);
                    self.burns[1] += 1;
                    let dv = Vector3::from(p.dv);
                    ctx.log_warning(&format!(
                        "t = {} s: burn check: the accelerometer measured a velocity change of {:.4} m/s over the \
                         impulse's step ({} s), the command {:.4} m/s (impulse {:?} m/s and u.a over the step): \
                         difference {:?} m/s, chi-square {:.1} > burn.gate = {}: the measured impulse replaces the \
                         commanded one (burns.corrected = {})",
                        p.t0,
                        measured.norm(),
                        s.dt,
                        (dv + Vector3::from(p.a) * s.dt).norm(),
                        p.dv,
                        <[f64; 3]>::from(c.delta),
                        c.d2,
                        cfg.burn.gate,
                        self.burns[1]
                    ));
                } else {
                    ctx.log_info(&format!(
                        "t = {} s: burn check: impulse {:?} m/s agrees with the accelerometer (chi-square {:.2} <= \
                         burn.gate = {})",
                        p.t0, p.dv, c.d2, cfg.burn.gate
                    ));
                }
                return;
            }
            _ if t < p.t1 - 1e-9 * p.t1.abs().max(1.0) => return,
            Ok((s, _)) => format!(
                "the accelerometer sample covers ({}, {}] s, not the impulse's step ({}, {}] s",
                s.t - s.dt,
                s.t,
                p.t0,
                p.t1
            ),
            Err(why) => why.clone(),
        };
        self.pending = None;
        self.burns[2] += 1;
        ctx.log_warning(&format!(
            "t = {} s: burn check: impulse {:?} m/s applied as commanded, not checked: {why} (burns.unchecked = {})",
            p.t0, p.dv, self.burns[2]
        ));
    }

    /// The filter state (for in-process use and tests).
    pub fn estimate(&self) -> Option<&Estimate> {
        self.est.as_ref()
    }
}

impl FmuModel for RadioNavModel {
    const MODEL_IDENTIFIER: &'static str = "RadiometricNavigation";
    const MODEL_NAME: &'static str = "RadiometricNavigation";
    const DESCRIPTION: &'static str = "12-state EKF of the target's and chaser's absolute states (FER4BP + SRP) from DSN two-way range and range-rate and the cross-link, with the relative state in MCI and LVLH, Colagrossi et al. 2021 section 5.2.1";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 3600.0, 60.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Self {
            layout: layout(),
            config: None,
            est: None,
            last_tag: Vec::new(),
            dv_count: 0,
            deferring: [false; 2],
            report: StepReport::default(),
            rejected_total: 0,
            update_t: -1.0,
            lockout: [0; 2],
            recoveries: 0,
            escalation: 0,
            recovering: false,
            pending: None,
            last_q: [0.0, 0.0, 0.0, 1.0],
            burns: [0; 3],
        }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        self.config = Some(Self::build_config(v, &l, ctx)?);
        self.est = Some(Self::initial_estimate(v, &l)?);
        self.last_tag = vec![(-1.0f64).to_bits(); self.slots().len()];
        self.dv_count = v.integer(l.u_dv_count);
        self.deferring = [false; 2];
        self.report = StepReport::default();
        self.rejected_total = 0;
        self.update_t = -1.0;
        self.lockout = [0; 2];
        self.recoveries = 0;
        self.escalation = 0;
        self.recovering = false;
        self.pending = None;
        self.last_q = v.reals(&l.chaser_q);
        self.burns = [0; 3];
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        if self.config.is_none() {
            self.config = Some(Self::build_config(v, &self.layout, ctx)?);
        }
        let l = self.layout.clone();
        let u_a = Vector3::from(v.reals(&l.u_a));
        let dv = Vector3::from(v.reals(&l.u_dv));
        let count = v.integer(l.u_dv_count);
        if let Some(k) = u_a.iter().chain(dv.iter()).position(|c| !c.is_finite()) {
            let (name, i) = if k < 3 { ("u.a", k) } else { ("u.dv", k - 3) };
            return Err(FmuError::Discard(format!(
                "input {name}[{}] is not finite: the known control of the prediction must be finite",
                i + 1
            )));
        }
        let fresh = self.fresh(v);
        let cfg = self.config.clone().expect("configured");
        // A step past the ephemeris would integrate to its end first, for ever at h = 1e300 (found by the FMI
        // fuzzer, tests/fuzz): refused before any work.
        let (epoch, end) = (cfg.models.epoch, cfg.models.ephemeris.coverage().1);
        if !(epoch + t + h <= end) {
            return Err(FmuError::Discard(format!(
                "step from t = {t} s with h = {h} s ends at {} s TDB past J2000, after the ephemeris coverage (to {end} s)",
                epoch + t + h
            )));
        }
        let mut e = self.est.clone().expect("estimate initialised");
        let predict = |e: &mut Estimate, t1: f64| {
            cfg.dynamics.predict(e, t1, &u_a).map_err(|err| error(format!("RadiometricNavigation: {err}")))
        };
        // The filter clock follows the master's; the plant applies an impulse at the start of the step.
        predict(&mut e, t)?;
        // The burn check (readme §Burn check): the accelerometer sample of an impulse's step arrives in the next
        // step (Jacobi), or in this one when AttitudeSensors stepped first (Gauss-Seidel): the pending impulse is
        // checked before and after a new one is applied.
        let imu = self.imu_sample(v);
        self.check_burn(&mut e, &imu, t, &cfg, ctx);
        if count != self.dv_count {
            filter::impulse(&mut e, &dv, cfg.dv_sigma);
            self.dv_count = count;
            if cfg.burn.gate > 0.0 {
                self.pending = Some(Pending { t0: t, t1: t + h, dv: dv.into(), a: u_a.into() });
                self.check_burn(&mut e, &imu, t, &cfg, ctx);
            }
        }
        let t1 = t + h;
        let mut report = StepReport::default();
        for m in &fresh {
            if !(m.tag >= e.t - 1e-9 && m.tag <= t1 + 1e-9) {
                ctx.log_warning(&format!(
                    "{}: time tag {} s outside the filter step [{}, {t1}] s (filter time {} s): not used",
                    m.describe(),
                    m.tag,
                    t,
                    e.t
                ));
                report.rejected += 2;
                continue;
            }
            let tag = m.tag.max(e.t);
            predict(&mut e, tag)?;
            let (mut used, mut gated) = ([false; 2], [false; 2]);
            for (which, what) in measure::COMPONENTS.iter().enumerate() {
                let s = cfg.models.scalar(m, which);
                let l = match cfg.models.linearize(m, which, &e) {
                    Ok(l) => l,
                    Err(why) => {
                        report.rejected += 1;
                        ctx.log_warning(&format!("{} {what} = {}: {why}: ignored", m.describe(), s.z));
                        continue;
                    }
                };
                let nonlinear = l.curvature_var.sqrt() > cfg.linearity * s.r.sqrt();
                // After a recovery the cross-link is used with its second-order terms until it is linear again
                // (readme §Recovery from a gate lock-out): the DSN alone cannot see every axis for hours.
                if !nonlinear && matches!(m.kind, Kind::Crosslink) {
                    self.recovering = false;
                }
                if nonlinear && !self.recovering {
                    report.deferred += 1;
                    if !self.deferring[which] {
                        ctx.log_info(&format!(
                            "{} {what}: deferred while the across-line uncertainty makes it nonlinear (second-order \
                             1-sigma {:.3} m > xlink.linearity x sigma.xlink_range); counted in meas.deferred until \
                             it is linear again",
                            m.describe(),
                            l.curvature_var.sqrt()
                        ));
                    }
                    self.deferring[which] = true;
                    continue;
                }
                if matches!(m.kind, Kind::Crosslink) && self.deferring[which] {
                    self.deferring[which] = false;
                    ctx.log_info(&format!("{} {what}: linear enough again, used", m.describe()));
                }
                match update(&mut e, &s, &l, cfg.gate) {
                    Outcome::Used { nis } => {
                        used[which] = true;
                        report.used += 1;
                        report.nis += nis;
                        self.update_t = m.tag;
                    }
                    Outcome::Gated { nis } => {
                        gated[which] = true;
                        report.rejected += 1;
                        ctx.log_warning(&format!(
                            "{} {what} = {}: normalised innovation squared {nis:.3} above gate.chi2 = {}: rejected",
                            m.describe(),
                            s.z,
                            cfg.gate
                        ));
                    }
                    Outcome::Invalid => {
                        report.rejected += 1;
                        ctx.log_warning(&format!(
                            "{} {what} = {}: not finite (or its prediction is not): ignored",
                            m.describe(),
                            s.z
                        ));
                    }
                }
            }
            if m.involves_chaser() {
                self.watch_lockout(&mut e, m, used, gated, &cfg, ctx);
            }
        }
        predict(&mut e, t1)?;
        self.last_q = v.reals(&l.chaser_q);
        self.rejected_total += u64::from(report.rejected);
        self.report = report;
        self.est = Some(e);
        self.write(v);
        Ok(())
    }
}
