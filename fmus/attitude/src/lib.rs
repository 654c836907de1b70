//! AttitudeSensors: the chaser's star tracker and gyro with a multiplicative EKF, and the target's attitude
//! telemetry over the cross-link, as an FMI 2.0 Co-Simulation model (issue 9, item 3). A sensor: it sees the
//! truth (CislunarDynamics `chaser.q`, `chaser.w`, `chaser.f_ng`, `target.q`, `target.w`) and gives the flight
//! software measurements and estimates only. Models in [`gyro`], [`accel`], [`star_tracker`], [`mekf`],
//! [`telemetry`]; equations, noise sources and sampling rules in this folder's readme.md.

pub mod accel;
pub mod gyro;
pub mod mekf;
pub mod star_tracker;
pub mod telemetry;

use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, TableBuilder, ValueRef, Values, Variable};
use nalgebra::{Matrix6, Quaternion, UnitQuaternion, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use accel::{Accelerometer, G0};
use gyro::{Gyro, GyroNoise};
use mekf::{rotation_vector, Mekf};
use star_tracker::StarTracker;
use telemetry::TelemetryNoise;

#[cfg(feature = "export")]
mod fmu;

/// One arc-second, rad.
pub const ARCSEC: f64 = std::f64::consts::PI / (180.0 * 3600.0);
/// One degree per hour, rad/s.
pub const DEG_PER_HOUR: f64 = std::f64::consts::PI / (180.0 * 3600.0);
/// An input quaternion whose norm differs from 1 by more than this is not an attitude (the plant renormalises
/// its quaternions after every propagation, `cislunar::plant`).
pub const QUAT_NORM_TOL: f64 = 1e-6;
/// `sigma.theta` while the filter holds no estimate (no star-tracker sample yet), rad.
pub const NO_ESTIMATE_SIGMA: f64 = std::f64::consts::PI;

#[derive(Debug, Clone)]
struct Layout {
    noise_seed: Int,
    noise_stream: Int,
    st_boresight: [Real; 3],
    st_sigma_cross: Real,
    st_sigma_about: Real,
    st_rate: Real,
    st_max_rate: Real,
    gyro_arw: Real,
    gyro_rrw: Real,
    gyro_bias0: [Real; 3],
    accel_bias: [Real; 3],
    accel_vrw: Real,
    sigma_bias0: Real,
    max_sigma: Real,
    tlm_rate: Real,
    tlm_sigma_q: Real,
    tlm_sigma_w: Real,
    chaser_q: [Real; 4],
    chaser_w: [Real; 3],
    target_q: [Real; 4],
    target_w: [Real; 3],
    f_ng: [Real; 3],
    q_est: [Real; 4],
    w_est: [Real; 3],
    chaser_valid: Bool,
    sigma_theta: [Real; 3],
    bias_est: [Real; 3],
    sigma_bias: [Real; 3],
    gyro_w: [Real; 3],
    imu_f: [Real; 3],
    imu_t: Real,
    imu_dt: Real,
    st_t: Real,
    st_q: [Real; 4],
    st_valid: Bool,
    chaser_bad: Int,
    q_tlm: [Real; 4],
    w_tlm: [Real; 3],
    target_valid: Bool,
    tlm_t: Real,
    target_bad: Int,
}

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let noise_seed = t.param_integer("noise.seed", 1, "seed of the ChaCha8 generators of all sensor noise");
    let noise_stream = t.param_integer(
        "noise.stream",
        0,
        "ChaCha8 stream (one per Monte Carlo run); gyro, star tracker, telemetry and accelerometer use 4 stream + 0, 1, \
         2, 3",
    );
    let st_boresight =
        t.param_reals("st.boresight", [0.0, 0.0, -1.0], Some("1"), "star tracker boresight, chaser body axes");
    let st_sigma_cross =
        t.param_real("st.sigma_cross", 5.0 * ARCSEC, Some("rad"), "star tracker 1 sigma noise across the boresight");
    let st_sigma_about =
        t.param_real("st.sigma_about", 30.0 * ARCSEC, Some("rad"), "star tracker 1 sigma noise about the boresight");
    let st_rate = t.param_real("st.rate", 1.0, Some("Hz"), "star tracker rate: samples at t = k / rate");
    let st_max_rate = t.param_real(
        "st.max_rate",
        0.035,
        Some("rad/s"),
        "star tracker tracking limit: no valid solution above this body rate",
    );
    let gyro_arw =
        t.param_real("gyro.arw", 0.1 * DEG_PER_HOUR * 60.0, None, "gyro angle random walk sigma_v, rad/sqrt(s)");
    let gyro_rrw = t.param_real(
        "gyro.rrw",
        DEG_PER_HOUR / 60.0,
        None,
        "gyro bias rate random walk sigma_u, rad/s^(3/2) (bias instability model)",
    );
    let gyro_bias0 = t.param_reals(
        "gyro.bias0",
        [DEG_PER_HOUR, -DEG_PER_HOUR, 0.5 * DEG_PER_HOUR],
        Some("rad/s"),
        "true gyro bias at t = 0, chaser body axes",
    );
    let accel_bias = t.param_reals(
        "accel.bias",
        [30e-6 * G0, -30e-6 * G0, 15e-6 * G0],
        Some("m/s2"),
        "accelerometer constant bias, chaser body axes (30 ug class: navigation grade, Groves 2013 section 4.4)",
    );
    let accel_vrw = t.param_real(
        "accel.vrw",
        0.03 / 60.0,
        None,
        "accelerometer velocity random walk, m/s/sqrt(s) (0.03 m/s/sqrt(h): navigation grade, Groves 2013 section 4.4)",
    );
    let sigma_bias0 = t.param_real(
        "filter.sigma_bias0",
        3.0 * DEG_PER_HOUR,
        Some("rad/s"),
        "filter: 1 sigma of the initial gyro bias (estimate starts at 0)",
    );
    let max_sigma = t.param_real(
        "filter.max_sigma",
        1e-3,
        Some("rad"),
        "chaser.valid only while every sigma.theta is at most this",
    );
    let tlm_rate = t.param_real("tlm.rate", 1.0, Some("Hz"), "target telemetry rate: frames at t = k / rate");
    let tlm_sigma_q = t.param_real(
        "tlm.sigma_q",
        10.0 * ARCSEC,
        Some("rad"),
        "target telemetry 1 sigma attitude error per target axis",
    );
    let tlm_sigma_w =
        t.param_real("tlm.sigma_w", 3e-6, Some("rad/s"), "target telemetry 1 sigma rate error per target axis");
    let chaser_q = t.input_reals("chaser.q", [0.0, 0.0, 0.0, 1.0], None, "truth chaser attitude q_IC, scalar last");
    let chaser_w = t.input_reals("chaser.w", [0.0; 3], Some("rad/s"), "truth chaser body rate, chaser axes");
    let target_q = t.input_reals("target.q", [0.0, 0.0, 0.0, 1.0], None, "truth target attitude q_IT, scalar last");
    let target_w = t.input_reals("target.w", [0.0; 3], Some("rad/s"), "truth target body rate, target axes");
    let f_ng = t.input_reals(
        "chaser.f_ng",
        [0.0; 3],
        Some("m/s2"),
        "truth chaser non-gravitational acceleration, mean over the step, MCI (CislunarDynamics chaser.f_ng)",
    );
    let q_est = t.output_reals("chaser.q_est", None, "MEKF chaser attitude q_IC, scalar last");
    let w_est =
        t.output_reals("chaser.w_est", Some("rad/s"), "bias-corrected gyro rate, mean over the last step, chaser axes");
    let chaser_valid =
        t.output_boolean("chaser.valid", "chaser estimate usable: input valid, filter initialised, sigma within max");
    let sigma_theta = t.output_reals("sigma.theta", Some("rad"), "MEKF 1 sigma attitude error per chaser axis");
    let bias_est = t.output_reals("gyro.bias_est", Some("rad/s"), "MEKF gyro bias estimate, chaser axes");
    let sigma_bias = t.output_reals("sigma.bias", Some("rad/s"), "MEKF 1 sigma gyro bias error per chaser axis");
    let gyro_w = t.output_reals("gyro.w", Some("rad/s"), "raw gyro mean rate over the last step, chaser axes");
    let imu_f = t.output_reals(
        "imu.f",
        Some("m/s2"),
        "accelerometer: measured specific force, mean over the interval imu.t - imu.dt .. imu.t, chaser axes",
    );
    let imu_t = t.output_real("imu.t", Some("s"), "end of the interval of imu.f (-1 before the first)");
    let imu_dt = t.output_real("imu.dt", Some("s"), "length of the interval of imu.f (0 before the first)");
    let st_t = t.output_real("st.t", Some("s"), "time tag of the last star tracker sample (-1 before the first)");
    let st_q = t.output_reals("st.q", None, "raw star tracker attitude q_IC of the last valid sample, scalar last");
    let st_valid = t.output_boolean("st.valid", "the last star tracker sample gave an attitude");
    let chaser_bad =
        t.output_integer("chaser.bad_inputs", "steps whose chaser.q/chaser.w sample was rejected (logged)");
    let q_tlm = t.output_reals("target.q_tlm", None, "target attitude q_IT received over the cross-link, scalar last");
    let w_tlm = t.output_reals("target.w_tlm", Some("rad/s"), "target body rate received over the cross-link");
    let target_valid = t.output_boolean("target.valid", "the last telemetry frame holds a valid target attitude");
    let tlm_t = t.output_real("tlm.t", Some("s"), "time tag of the last telemetry frame (-1 before the first)");
    let target_bad =
        t.output_integer("target.bad_inputs", "telemetry frames whose target.q/target.w sample was rejected (logged)");
    let chaser_in: Vec<ValueRef> = chaser_q.iter().chain(&chaser_w).map(|h| h.vr()).collect();
    let target_in: Vec<ValueRef> = target_q.iter().chain(&target_w).map(|h| h.vr()).collect();
    for &o in q_est.iter().chain(&w_est).chain(&sigma_theta).chain(&bias_est).chain(&sigma_bias).chain(&gyro_w) {
        t.feedthrough(o, &chaser_in);
    }
    for &o in st_q.iter().chain([&st_t]) {
        t.feedthrough(o, &chaser_in);
    }
    let imu_in: Vec<ValueRef> = chaser_in.iter().copied().chain(f_ng.iter().map(|h| h.vr())).collect();
    for &o in imu_f.iter().chain([&imu_t, &imu_dt]) {
        t.feedthrough(o, &imu_in);
    }
    t.feedthrough(chaser_valid, &chaser_in).feedthrough(st_valid, &chaser_in).feedthrough(chaser_bad, &chaser_in);
    for &o in q_tlm.iter().chain(&w_tlm).chain([&tlm_t]) {
        t.feedthrough(o, &target_in);
    }
    t.feedthrough(target_valid, &target_in).feedthrough(target_bad, &target_in);
    (
        Layout {
            noise_seed,
            noise_stream,
            st_boresight,
            st_sigma_cross,
            st_sigma_about,
            st_rate,
            st_max_rate,
            gyro_arw,
            gyro_rrw,
            gyro_bias0,
            accel_bias,
            accel_vrw,
            sigma_bias0,
            max_sigma,
            tlm_rate,
            tlm_sigma_q,
            tlm_sigma_w,
            chaser_q,
            chaser_w,
            target_q,
            target_w,
            f_ng,
            q_est,
            w_est,
            chaser_valid,
            sigma_theta,
            bias_est,
            sigma_bias,
            gyro_w,
            imu_f,
            imu_t,
            imu_dt,
            st_t,
            st_q,
            st_valid,
            chaser_bad,
            q_tlm,
            w_tlm,
            target_valid,
            tlm_t,
            target_bad,
        },
        t.finish(),
    )
}

fmi2::variable_table!(Layout, build_table);

/// Why an input sample cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    NotFinite { name: &'static str, index: usize, value: f64 },
    NotUnit { name: &'static str, value: [f64; 4], norm: f64 },
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotFinite { name, index, value } => write!(f, "input {name}[{index}] = {value}: must be finite"),
            Self::NotUnit { name, value, norm } => write!(
                f,
                "input {name} = {value:?} has norm {norm}: an attitude quaternion has norm 1 (within {QUAT_NORM_TOL})"
            ),
        }
    }
}

fn finite<const N: usize>(v: &Values, hs: &[Real; N], name: &'static str) -> Result<[f64; N], InputError> {
    let x = v.reals(hs);
    match x.iter().position(|c| !c.is_finite()) {
        Some(k) => Err(InputError::NotFinite { name, index: k + 1, value: x[k] }),
        None => Ok(x),
    }
}

/// A truth attitude and body rate from the inputs `q`, `w`.
fn attitude_input(
    v: &Values,
    q: &[Real; 4],
    w: &[Real; 3],
    names: [&'static str; 2],
) -> Result<(UnitQuaternion<f64>, Vector3<f64>), InputError> {
    let c = finite(v, q, names[0])?;
    let w = Vector3::from(finite(v, w, names[1])?);
    let q = Quaternion::new(c[3], c[0], c[1], c[2]);
    let norm = q.norm();
    if (norm - 1.0).abs() > QUAT_NORM_TOL {
        return Err(InputError::NotUnit { name: names[0], value: c, norm });
    }
    Ok((UnitQuaternion::from_quaternion(q), w))
}

/// Sample index rule of every sensor here: a sample is due at the end of a step if an instant k / rate, with k
/// above the last sample index, lies in the step (a small tolerance absorbs round-off of accumulated times).
fn sample_due(t1: f64, rate: f64, last_k: &mut i64) -> bool {
    let k = ((t1 * rate) + 1e-9 * (1.0 + t1 * rate)).floor() as i64;
    let due = k > *last_k;
    *last_k = (*last_k).max(k);
    due
}

fn real_param(v: &Values, h: Real, name: &str, positive: bool) -> Result<f64, FmuError> {
    let x = v.real(h);
    let ok = x.is_finite() && if positive { x > 0.0 } else { x >= 0.0 };
    if ok {
        Ok(x)
    } else {
        Err(FmuError::Error(format!("{name} = {x}: must be finite and {}", if positive { "> 0" } else { ">= 0" })))
    }
}

/// Validated parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Config {
    st: StarTracker,
    st_rate: f64,
    st_max_rate: f64,
    noise: GyroNoise,
    accel: Accelerometer,
    sigma_bias0: f64,
    max_sigma: f64,
    tlm_rate: f64,
    tlm: TelemetryNoise,
}

impl Config {
    fn read(l: &Layout, v: &Values) -> Result<(Self, Vector3<f64>), FmuError> {
        let b = Vector3::from(v.reals(&l.st_boresight));
        if !(b.iter().all(|c| c.is_finite()) && b.norm() > 0.0) {
            return Err(FmuError::Error(format!("st.boresight = {:?}: must be finite and non-zero", b.as_slice())));
        }
        let bias0 = Vector3::from(v.reals(&l.gyro_bias0));
        if let Some(k) = bias0.iter().position(|c| !c.is_finite()) {
            return Err(FmuError::Error(format!("gyro.bias0[{}] = {}: must be finite", k + 1, bias0[k])));
        }
        let accel_bias = Vector3::from(v.reals(&l.accel_bias));
        if let Some(k) = accel_bias.iter().position(|c| !c.is_finite()) {
            return Err(FmuError::Error(format!("accel.bias[{}] = {} m/s2: must be finite", k + 1, accel_bias[k])));
        }
        let st = StarTracker::new(
            &b,
            real_param(v, l.st_sigma_cross, "st.sigma_cross", true)?,
            real_param(v, l.st_sigma_about, "st.sigma_about", true)?,
        );
        let cfg = Self {
            st,
            st_rate: real_param(v, l.st_rate, "st.rate", true)?,
            st_max_rate: real_param(v, l.st_max_rate, "st.max_rate", true)?,
            noise: GyroNoise {
                arw: real_param(v, l.gyro_arw, "gyro.arw", false)?,
                rrw: real_param(v, l.gyro_rrw, "gyro.rrw", false)?,
            },
            accel: Accelerometer { bias: accel_bias, vrw: real_param(v, l.accel_vrw, "accel.vrw", false)? },
            sigma_bias0: real_param(v, l.sigma_bias0, "filter.sigma_bias0", false)?,
            max_sigma: real_param(v, l.max_sigma, "filter.max_sigma", true)?,
            tlm_rate: real_param(v, l.tlm_rate, "tlm.rate", true)?,
            tlm: TelemetryNoise {
                sigma_q: real_param(v, l.tlm_sigma_q, "tlm.sigma_q", false)?,
                sigma_w: real_param(v, l.tlm_sigma_w, "tlm.sigma_w", false)?,
            },
        };
        Ok((cfg, bias0))
    }
}

/// Last star-tracker sample.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct StSample {
    t: f64,
    /// Last valid measured attitude (identity before the first).
    q: UnitQuaternion<f64>,
    valid: bool,
}

/// Last accelerometer sample: the mean specific force over (t − dt, t], chaser axes.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct ImuSample {
    t: f64,
    dt: f64,
    f: Vector3<f64>,
}

/// Last telemetry frame.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Frame {
    t: f64,
    q: UnitQuaternion<f64>,
    w: Vector3<f64>,
    valid: bool,
}

/// The sensor model. Its generators, true gyro bias and filter are part of the (serialised) FMU state, so a
/// restored state replays bit-identically.
#[derive(Clone, Serialize, Deserialize)]
pub struct AttitudeModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    cfg: Option<Config>,
    rng_gyro: ChaCha8Rng,
    rng_st: ChaCha8Rng,
    rng_tlm: ChaCha8Rng,
    rng_acc: ChaCha8Rng,
    gyro: Gyro,
    filter: Option<Mekf>,
    /// Time and truth attitude of the last valid chaser input sample (the gyro integrates from there).
    truth: Option<(f64, UnitQuaternion<f64>)>,
    /// Last raw gyro mean rate.
    w_meas: Vector3<f64>,
    imu: ImuSample,
    /// Whether the chaser input of the last step was usable.
    chaser_ok: bool,
    st_k: i64,
    st: StSample,
    tlm_k: i64,
    tlm: Frame,
    chaser_bad: i32,
    target_bad: i32,
}

impl AttitudeModel {
    fn cfg(&self) -> &Config {
        self.cfg.as_ref().expect("configured at initialisation")
    }

    /// The filter (None before the first valid star-tracker sample).
    pub fn filter(&self) -> Option<&Mekf> {
        self.filter.as_ref()
    }

    /// The true gyro bias now (truth, for checks; not an FMU output).
    pub fn true_bias(&self) -> Vector3<f64> {
        self.gyro.bias
    }

    /// Gyro, filter and star tracker at the end of a step at `t1`.
    fn chaser_sample(&mut self, v: &Values, t1: f64, ctx: &mut Context) {
        let l = &self.layout;
        let cfg = self.cfg.clone().expect("configured at initialisation");
        let st_due = sample_due(t1, cfg.st_rate, &mut self.st_k);
        // Three draws per due sample, usable or not, so the stream does not depend on validity.
        let st_err = st_due.then(|| cfg.st.draw_error(&mut self.rng_st));
        // Likewise three accelerometer draws per step.
        let acc_noise = accel::draw(&mut self.rng_acc);
        let (q, w) = match attitude_input(v, &l.chaser_q, &l.chaser_w, ["chaser.q", "chaser.w"]) {
            Ok(x) => x,
            Err(e) => {
                self.chaser_bad += 1;
                self.chaser_ok = false;
                if st_due {
                    self.st.t = t1;
                    self.st.valid = false;
                }
                ctx.log_warning(&format!("t = {t1} s: {e}; gyro, accelerometer and star tracker sample ignored"));
                return;
            }
        };
        self.chaser_ok = true;
        match self.truth {
            Some((t0, q0)) => {
                let dt = t1 - t0;
                self.w_meas = self.gyro.sample(&rotation_vector(&(q0.inverse() * q)), dt, &mut self.rng_gyro);
                // The mean force in body axes at the mid-interval attitude.
                match finite(v, &l.f_ng, "chaser.f_ng") {
                    Ok(f) => {
                        let f = cfg.accel.measure(&f.into(), &q0.slerp(&q, 0.5), dt, &acc_noise);
                        self.imu = ImuSample { t: t1, dt, f };
                    }
                    Err(e) => {
                        ctx.log_warning(&format!("t = {t1} s: {e}; accelerometer sample ignored"));
                    }
                }
                if let Some(f) = self.filter.as_mut() {
                    f.propagate(&self.w_meas, dt, &cfg.noise);
                }
            }
            // No interval integrated yet: the rate input plus the bias.
            None => self.w_meas = w + self.gyro.bias,
        }
        self.truth = Some((t1, q));
        if let Some(e) = st_err {
            self.st.t = t1;
            self.st.valid = w.norm() <= cfg.st_max_rate;
            if self.st.valid {
                self.st.q = StarTracker::measure(&q, &e);
                let r = cfg.st.covariance();
                match self.filter.as_mut() {
                    None => self.filter = Some(Mekf::new(self.st.q, &r, cfg.sigma_bias0)),
                    Some(f) => {
                        if f.update(&self.st.q, &r).is_none() {
                            ctx.log_warning(&format!("t = {t1} s: innovation covariance not positive definite"));
                        }
                    }
                }
            } else {
                ctx.log_info(&format!(
                    "t = {t1} s: body rate {} rad/s above st.max_rate = {}: no star tracker solution",
                    w.norm(),
                    cfg.st_max_rate
                ));
            }
        }
    }

    /// Target telemetry at the end of a step at `t1`.
    fn target_sample(&mut self, v: &Values, t1: f64, ctx: &mut Context) {
        let l = &self.layout;
        let cfg = self.cfg.clone().expect("configured at initialisation");
        if !sample_due(t1, cfg.tlm_rate, &mut self.tlm_k) {
            return;
        }
        self.tlm.t = t1;
        match attitude_input(v, &l.target_q, &l.target_w, ["target.q", "target.w"]) {
            Ok((q, w)) => {
                let (q, w) = cfg.tlm.frame(&q, &w, &mut self.rng_tlm);
                self.tlm = Frame { t: t1, q, w, valid: true };
            }
            Err(e) => {
                // The same six draws, discarded.
                cfg.tlm.frame(&UnitQuaternion::identity(), &Vector3::zeros(), &mut self.rng_tlm);
                self.tlm.valid = false;
                self.target_bad += 1;
                ctx.log_warning(&format!("t = {t1} s: {e}; telemetry frame ignored"));
            }
        }
    }

    fn write(&self, v: &mut Values, t1: f64) {
        let l = &self.layout;
        let cfg = self.cfg();
        // With a rejected chaser input the estimate is predicted from the last valid sample on the held rate.
        let predicted = match (&self.filter, self.truth) {
            (Some(f), Some((t0, _))) if !self.chaser_ok && t1 > t0 => {
                let mut f = f.clone();
                f.propagate(&self.w_meas, t1 - t0, &cfg.noise);
                Some(f)
            }
            _ => self.filter.clone(),
        };
        let (q, bias, sig, sig_b) = match &predicted {
            Some(f) => (f.q, f.bias, f.sigma_theta(), f.sigma_bias()),
            None => (
                UnitQuaternion::identity(),
                Vector3::zeros(),
                Vector3::repeat(NO_ESTIMATE_SIGMA),
                Vector3::repeat(cfg.sigma_bias0),
            ),
        };
        v.set_reals(&l.q_est, cislunar::attitude::to_xyzw(&q).into());
        v.set_reals(&l.w_est, (self.w_meas - bias).into());
        v.set_boolean(l.chaser_valid, self.chaser_ok && predicted.is_some() && sig.max() <= cfg.max_sigma);
        v.set_reals(&l.sigma_theta, sig.into());
        v.set_reals(&l.bias_est, bias.into());
        v.set_reals(&l.sigma_bias, sig_b.into());
        v.set_reals(&l.gyro_w, self.w_meas.into());
        v.set_reals(&l.imu_f, self.imu.f.into());
        v.set_real(l.imu_t, self.imu.t);
        v.set_real(l.imu_dt, self.imu.dt);
        v.set_real(l.st_t, self.st.t);
        v.set_reals(&l.st_q, cislunar::attitude::to_xyzw(&self.st.q).into());
        v.set_boolean(l.st_valid, self.st.valid);
        v.set_integer(l.chaser_bad, self.chaser_bad);
        v.set_reals(&l.q_tlm, cislunar::attitude::to_xyzw(&self.tlm.q).into());
        v.set_reals(&l.w_tlm, self.tlm.w.into());
        v.set_boolean(l.target_valid, self.tlm.valid);
        v.set_real(l.tlm_t, self.tlm.t);
        v.set_integer(l.target_bad, self.target_bad);
    }

    /// Full covariance of the filter's error state (δθ, Δβ), if it holds an estimate.
    pub fn covariance(&self) -> Option<Matrix6<f64>> {
        self.filter.as_ref().map(|f| f.p)
    }
}

fn generator(seed: u64, stream: u64, channel: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream(4 * stream + channel);
    r
}

impl FmuModel for AttitudeModel {
    const MODEL_IDENTIFIER: &'static str = "AttitudeSensors";
    const MODEL_NAME: &'static str = "AttitudeSensors";
    const DESCRIPTION: &'static str = "Chaser star tracker and gyro with a multiplicative EKF, and the target's attitude telemetry over the cross-link (issue 9)";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 100.0, 1.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        let none = StSample { t: -1.0, q: UnitQuaternion::identity(), valid: false };
        Self {
            layout: layout(),
            cfg: None,
            rng_gyro: generator(0, 0, 0),
            rng_st: generator(0, 0, 1),
            rng_tlm: generator(0, 0, 2),
            rng_acc: generator(0, 0, 3),
            gyro: Gyro { noise: GyroNoise { arw: 0.0, rrw: 0.0 }, bias: Vector3::zeros() },
            filter: None,
            truth: None,
            w_meas: Vector3::zeros(),
            imu: ImuSample { t: -1.0, dt: 0.0, f: Vector3::zeros() },
            chaser_ok: false,
            st_k: -1,
            st: none.clone(),
            tlm_k: -1,
            tlm: Frame { t: -1.0, q: none.q, w: Vector3::zeros(), valid: false },
            chaser_bad: 0,
            target_bad: 0,
        }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let fresh = Self::new(None);
        let l = fresh.layout.clone();
        let (cfg, bias0) = Config::read(&l, v)?;
        let (seed, stream) = (v.integer(l.noise_seed), v.integer(l.noise_stream));
        if seed < 0 || stream < 0 {
            return Err(FmuError::Error(format!("noise.seed = {seed}, noise.stream = {stream}: must be >= 0")));
        }
        let (seed, stream) = (seed as u64, stream as u64);
        *self = Self {
            rng_gyro: generator(seed, stream, 0),
            rng_st: generator(seed, stream, 1),
            rng_tlm: generator(seed, stream, 2),
            rng_acc: generator(seed, stream, 3),
            gyro: Gyro { noise: cfg.noise, bias: bias0 },
            cfg: Some(cfg),
            ..fresh
        };
        self.chaser_sample(v, 0.0, ctx);
        self.target_sample(v, 0.0, ctx);
        self.write(v, 0.0);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        let t1 = t + h;
        self.chaser_sample(v, t1, ctx);
        self.target_sample(v, t1, ctx);
        self.write(v, t1);
        Ok(())
    }
}
