//! VisionNavigation: the 13-state vision-based relative navigation EKF of paper §4 (eqs. 12–14, 25–30), with a
//! thrust scale factor added to the state (readme §Thrust scale factor), as an FMI 2.0 Co-Simulation model. The filter is [`ekf`]; the camera geometry and the marker set come from
//! [`cislunar_vision`] with the same parameters as the StereoCamera FMU; [`acquire`] is the pose fix from one
//! stereo frame that (re-)acquires a filter that is not locked. Interface in this folder's readme.md.

pub mod acquire;
pub mod ekf;

use cislunar::constants::DEFAULT_EPOCH;
use cislunar::ephemeris::Ephemeris;
use cislunar::spacecraft::{box_inertia, DEFAULT_CRAFT};
use cislunar_fmu_params::craft::declare_inertia;
use cislunar_fmu_params::ephemeris_path;
use cislunar_fmu_params::rig::{self, RigVars};
use cislunar_vision::{marker_checksum, MAX_MARKERS, PIXEL_NAMES};
use ekf::{Estimate, FilterModel, MatN, Onboard, UpdateReport, IK, ITH, IV, IW, IX, N};
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, Str, TableBuilder, Values, Variable};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

#[cfg(feature = "export")]
mod fmu;

#[derive(Debug, Clone)]
struct Layout {
    rig: RigVars,
    sigma_pix: Real,
    rate: Real,
    var: [[Real; 3]; 4],
    q_acc: Real,
    q_alpha: Real,
    var_k: Real,
    q_k: Real,
    gate: Real,
    inertia: [[Real; 6]; 2],
    init_x: [Real; 3],
    init_v: [Real; 3],
    init_dq: [Real; 4],
    init_dw: [Real; 3],
    epoch: Real,
    ephemeris_file: Str,
    valid_age: Real,
    valid_sigma: Real,
    valid_sigma_v: Real,
    meas_t: Real,
    meas: Vec<([Real; 4], Bool)>,
    chaser_q: [Real; 4],
    chaser_w: [Real; 3],
    u_a: [Real; 3],
    u_alpha: [Real; 3],
    u_dv: [Real; 3],
    u_dv_count: Int,
    target_r: [Real; 3],
    est_x: [Real; 3],
    est_v: [Real; 3],
    est_dq: [Real; 4],
    est_dw: [Real; 3],
    sig: [[Real; 3]; 4],
    est_k: Real,
    sig_k: Real,
    nis: Real,
    nis_dof: Int,
    used: Int,
    gated: Int,
    invalid: Int,
    update_t: Real,
    valid: Bool,
    /// `cov[i,j]`, 1 ≤ i ≤ j ≤ 13, row by row (see [`cov_index`]).
    cov: Vec<Real>,
    checksum_in: Int,
    checksum_map: Int,
    time: Real,
    max_latency: Real,
    dropped: Int,
    dropped_late: Int,
    dropped_future: Int,
    repeated: Int,
    reacq_frames: Int,
    reacq_fraction: Real,
    reacq_sigma: [Real; 2],
    reacq_count: Int,
}

/// `P0.var_thrust_scale` (σ = 10 % of the thrust magnitude) and `Q.thrust_scale` (1/s) that switch the thrust
/// scale factor on (readme §Thrust scale factor; the defaults 0 switch it off).
pub const THRUST_SCALE_ON: (f64, f64) = (0.01, 1e-6);

/// Eq. (33) as printed, read as variances: σ_ρ² = 1 m², σ_ρ̇² = 0.1 (m/s)², σ_q² = 1e-5, σ_ω² = 0.1 (deg/s)².
pub const P0_PAPER: [f64; 4] = [1.0, 0.1, 1e-5, 0.1 * (std::f64::consts::PI / 180.0) * (std::f64::consts::PI / 180.0)];

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let rig = rig::declare(&mut t);
    let sigma_pix =
        t.param_real("sigma_pix", 1.0, Some("px"), "pixel noise sigma of the measurement model (R = sigma^2 I)");
    let rate = t.param_real("rate", 1.0, Some("Hz"), "filter rate: predict/update at t = k / rate");
    let var = [
        t.param_reals("P0.var_x", [P0_PAPER[0]; 3], Some("m2"), "initial variance of x (eq. 33)"),
        t.param_reals("P0.var_xdot", [P0_PAPER[1]; 3], Some("m2/s2"), "initial variance of xdot (eq. 33)"),
        t.param_reals(
            "P0.var_q",
            [P0_PAPER[2]; 3],
            None,
            "initial variance of the vector part of dq (eq. 33); attitude-error variance is 4x this",
        ),
        t.param_reals(
            "P0.var_w",
            [P0_PAPER[3]; 3],
            Some("rad2/s2"),
            "initial variance of dw_C (eq. 33: 0.1 (deg/s)^2)",
        ),
    ];
    let q_acc = t.param_real("Q.acc", 7e-14, Some("m2/s3"), "process noise: white relative acceleration PSD");
    let q_alpha =
        t.param_real("Q.alpha", 3e-17, Some("rad2/s3"), "process noise: white relative angular acceleration PSD");
    let var_k = t.param_real(
        "P0.var_thrust_scale",
        0.0,
        None,
        "initial variance of the thrust scale factor k (acceleration (1 + k) u.a); 0 with Q.thrust_scale 0 (the \
         default) = the paper's 13-state filter; on: e.g. 0.01 (readme: Thrust scale factor)",
    );
    let q_k = t.param_real(
        "Q.thrust_scale",
        0.0,
        Some("1/s"),
        "process noise: random-walk PSD of the thrust scale factor k; on: e.g. 1e-6",
    );
    let gate = t.param_real(
        "gate.chi2",
        18.47,
        None,
        "chi-square gate on a marker's 4-dof normalised innovation (18.47 = 99.9 %)",
    );
    // Chaser (DEFAULT_CRAFT[1]) first, then target.
    let inertia = [1, 0].map(|k| {
        let (who, m, [a, b, c], ..) = DEFAULT_CRAFT[k];
        declare_inertia(&mut t, who, box_inertia(m, a, b, c), |_| "inertia tensor used by eq. (12), body axes".into())
    });
    let init_x =
        t.param_reals("init.x", [0.0, 0.0, -200.0], Some("m"), "initial estimate of x = r_C - r_T, inertial axes");
    let init_v = t.param_reals("init.xdot", [0.0; 3], Some("m/s"), "initial estimate of xdot");
    let init_dq =
        t.param_reals("init.dq", [0.0, 0.0, 0.0, 1.0], None, "initial estimate of dq = q_T^-1 q_C, scalar last");
    let init_dw = t.param_reals("init.dw", [0.0; 3], Some("rad/s"), "initial estimate of dw_C");
    let epoch = t.param_real("epoch", DEFAULT_EPOCH, Some("s"), "scenario epoch at t = 0, TDB seconds past J2000");
    let ephemeris_file = t.param_string("ephemeris_file", "", "SPK type-2 kernel path; empty = bundled DE421 excerpt");
    let valid_age = t.param_real(
        "valid.age",
        5.0,
        Some("s"),
        "output valid needs a measurement update (at least one marker accepted) no older than this",
    );
    let valid_sigma = t.param_real(
        "valid.sigma_x",
        2.0,
        Some("m"),
        "output valid needs the position 1-sigma sqrt(trace P_xx) at or below this",
    );
    let valid_sigma_v = t.param_real(
        "valid.sigma_xdot",
        0.01,
        Some("m/s"),
        "output valid needs the velocity 1-sigma sqrt(trace P_vv) at or below this",
    );
    let meas_t = t.input_real("meas.t", -1.0, Some("s"), "time tag of the camera measurement");
    let meas = (1..=MAX_MARKERS)
        .map(|i| {
            (
                std::array::from_fn(|k| {
                    t.input_real(
                        &format!("meas[{i}].{}", PIXEL_NAMES[k]),
                        0.0,
                        Some("px"),
                        "camera pixel coordinate of the marker",
                    )
                }),
                t.input_boolean(&format!("meas[{i}].valid"), false, "the camera reports the marker as valid"),
            )
        })
        .collect();
    let chaser_q = t.input_reals(
        "chaser.q",
        [0.0, 0.0, 0.0, 1.0],
        None,
        "onboard chaser attitude q_IC, scalar last (AttitudeSensors chaser.q_est)",
    );
    let chaser_w =
        t.input_reals("chaser.w", [0.0; 3], Some("rad/s"), "onboard chaser body rate (AttitudeSensors chaser.w_est)");
    let u_a = t.input_reals(
        "u.a",
        [0.0; 3],
        Some("m/s2"),
        "commanded chaser acceleration, MCI: the known control of the prediction (eq. 15)",
    );
    let u_alpha = t.input_reals(
        "u.alpha",
        [0.0; 3],
        Some("rad/s2"),
        "commanded chaser angular acceleration, chaser axes: the known control of the rotational prediction \
         (eq. 12 with n_C = I_C u.alpha)",
    );
    let u_dv = t.input_reals(
        "u.dv",
        [0.0; 3],
        Some("m/s"),
        "commanded chaser impulse, MCI: added to the estimated xdot when u.dv_count changes",
    );
    let u_dv_count = t.input_integer(
        "u.dv_count",
        0,
        "impulse counter (RendezvousGuidance u.dv_count): each change applies u.dv at the start of the step",
    );
    let target_r = t.input_reals(
        "target.r",
        [0.0, 0.0, -7.0e7],
        Some("m"),
        "onboard target position relative to the Moon, MCI, for eq. (14) (RadiometricNavigation target.r)",
    );
    let est_x = t.output_reals("est.x", Some("m"), "estimate of x = r_C - r_T, inertial axes");
    let est_v = t.output_reals("est.xdot", Some("m/s"), "estimate of xdot");
    let est_dq = t.output_reals("est.dq", None, "estimate of dq, scalar last");
    let est_dw = t.output_reals("est.dw", Some("rad/s"), "estimate of dw_C, chaser axes");
    let sig = [
        t.output_reals("sigma.x", Some("m"), "1-sigma of x"),
        t.output_reals("sigma.xdot", Some("m/s"), "1-sigma of xdot"),
        t.output_reals(
            "sigma.theta",
            Some("rad"),
            "1-sigma of the attitude error angle about each chaser axis (sigma of dq[i] = half of it)",
        ),
        t.output_reals("sigma.dw", Some("rad/s"), "1-sigma of dw_C"),
    ];
    let est_k = t.output_real(
        "est.thrust_scale",
        None,
        "estimate of the thrust scale factor k: the chaser's acceleration is (1 + k) u.a",
    );
    let sig_k = t.output_real("sigma.thrust_scale", None, "1-sigma of the thrust scale factor k");
    let nis = t.output_real("nis", None, "normalised innovation squared of the last update");
    let nis_dof = t.output_integer(
        "nis.dof",
        "degrees of freedom of nis (4 per used marker; 4 per used marker - 6 on a re-acquisition frame)",
    );
    let used = t.output_integer("markers.used", "markers used in the last update");
    let gated = t.output_integer("markers.gated", "markers rejected by the chi-square gate in the last update");
    let invalid = t.output_integer("markers.invalid", "markers not valid or not finite in the last measurement");
    let update_t =
        t.output_real("update.t", Some("s"), "time of the last filter step with a measurement (-1 before the first)");
    let valid = t.output_boolean(
        "valid",
        "the estimate is usable: an update within valid.age s, position and velocity 1-sigma within valid.sigma_x, \
         valid.sigma_xdot (readme)",
    );
    let cov = (0..N)
        .flat_map(|i| (i..N).map(move |j| (i, j)))
        .map(|(i, j)| {
            t.output_real(
                &format!("cov[{},{}]", i + 1, j + 1),
                cov_unit(i, j),
                "error-state covariance P[i,j], state order [x, xdot, theta, dw, k] (readme: State and attitude handling)",
            )
        })
        .collect();
    let checksum_in = t.input_integer(
        "markers.checksum",
        0,
        "the camera's marker-map fingerprint (its markers.checksum); must equal markers.checksum_map, 0 = unchecked",
    );
    let checksum_map = t.output_integer(
        "markers.checksum_map",
        "fingerprint of this filter's marker map (FNV-1a 32 of the coordinates, as the camera's markers.checksum)",
    );
    let time = t.time();
    let max_latency = t.param_real(
        "meas.max_latency",
        3.0,
        Some("s"),
        "oldest measurement accepted: a sample tagged up to this long before the filter time is processed at its \
         tag (readme: Time tags and latency)",
    );
    let dropped =
        t.output_integer("meas.dropped", "measurements not used since the start: meas.dropped_late + _future");
    let dropped_late = t.output_integer(
        "meas.dropped_late",
        "measurements dropped since the start because their tag is older than meas.max_latency (or than the last \
         update)",
    );
    let dropped_future = t.output_integer(
        "meas.dropped_future",
        "measurements dropped since the start because their tag is after the filter time",
    );
    let repeated = t.output_integer(
        "meas.repeated",
        "steps since the start whose measurement tag was the one already seen (a held sample, not used again)",
    );
    let reacq_frames = t.param_integer(
        "reacq.frames",
        3,
        "re-acquire from one stereo frame after this many consecutive frames with at least reacq.gated_fraction of \
         the markers gated (readme: Acquisition and re-acquisition)",
    );
    let reacq_fraction = t.param_real(
        "reacq.gated_fraction",
        0.8,
        None,
        "a frame with at least 3 valid markers counts as gated when this fraction or more of them is gated",
    );
    let reacq_sigma = [
        t.param_real(
            "reacq.sigma_x",
            20.0,
            Some("m"),
            "covariance bound: with the position 1-sigma sqrt(trace P_xx) above it, the next frame of at least 3 \
             markers re-acquires instead of updating",
        ),
        t.param_real(
            "reacq.sigma_theta",
            0.35,
            Some("rad"),
            "covariance bound: with the attitude 1-sigma sqrt(trace P_thth) above it, the next frame of at least 3 \
             markers re-acquires instead of updating",
        ),
    ];
    let reacq_count = t.output_integer(
        "reacq.count",
        "pose fixes from one stereo frame (acquisitions and re-acquisitions) since the start",
    );
    (
        Layout {
            rig,
            sigma_pix,
            rate,
            var,
            q_acc,
            q_alpha,
            var_k,
            q_k,
            gate,
            inertia,
            init_x,
            init_v,
            init_dq,
            init_dw,
            epoch,
            ephemeris_file,
            valid_age,
            valid_sigma,
            valid_sigma_v,
            meas_t,
            meas,
            chaser_q,
            chaser_w,
            u_a,
            u_alpha,
            u_dv,
            u_dv_count,
            target_r,
            est_x,
            est_v,
            est_dq,
            est_dw,
            sig,
            est_k,
            sig_k,
            nis,
            nis_dof,
            used,
            gated,
            invalid,
            update_t,
            valid,
            cov,
            checksum_in,
            checksum_map,
            time,
            max_latency,
            dropped,
            dropped_late,
            dropped_future,
            repeated,
            reacq_frames,
            reacq_fraction,
            reacq_sigma,
            reacq_count,
        },
        t.finish(),
    )
}

/// Unit of `cov[i,j]` (0-based error-state indices): the product of the units of the blocks x (m), xdot (m/s),
/// theta (rad), dw (rad/s) and k (dimensionless; `cov[13,13]` has none).
fn cov_unit(i: usize, j: usize) -> Option<&'static str> {
    const UNITS: [[&str; 5]; 5] = [
        ["m2", "m2/s", "m.rad", "m.rad/s", "m"],
        ["m2/s", "m2/s2", "m.rad/s", "m.rad/s2", "m/s"],
        ["m.rad", "m.rad/s", "rad2", "rad2/s", "rad"],
        ["m.rad/s", "m.rad/s2", "rad2/s", "rad2/s2", "rad/s"],
        ["m", "m/s", "rad", "rad/s", ""],
    ];
    Some(UNITS[i / 3][j / 3]).filter(|u| !u.is_empty())
}

/// Position of `cov[i+1,j+1]` (0-based i ≤ j < 13) in the row-by-row upper triangle.
pub fn cov_index(i: usize, j: usize) -> usize {
    let (i, j) = (i.min(j), i.max(j));
    i * N - i * (i + 1) / 2 + j
}

fmi2::variable_table!(Layout, build_table);

/// Most filter instants kept for late measurements (`meas.max_latency` × `rate` is bounded by it).
pub const MAX_KEPT_INSTANTS: usize = 1000;

/// A filter instant kept for measurements that arrive after it (readme §Time tags and latency).
#[derive(Clone, Serialize, Deserialize)]
struct Instant {
    k: i64,
    /// Its time, k / rate (or the start time for the first instant).
    t: f64,
    /// The estimate at `t` after its prediction and its updates, before the impulses applied at `t`.
    est: Estimate,
    /// The onboard chaser attitude an update at this instant uses: that of the step which predicted to it.
    q_c: UnitQuaternion<f64>,
    /// Impulses added to the estimated velocity at `t` (a change of `u.dv_count`).
    dv: Option<Vector3<f64>>,
    /// The onboard inputs of the prediction from this instant to the next one.
    ob: Option<Onboard>,
}

/// Why a measurement was not used ([`NavigationModel::classify`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Unused {
    /// Tagged more than `meas.max_latency` before the filter time, or before the last update.
    Late,
    /// Tagged after the filter time.
    Future,
    /// The tag already seen in an earlier step.
    Repeated,
}

/// The navigation model: filter configuration, estimate, and the bookkeeping of the filter clock.
#[derive(Clone, Serialize, Deserialize)]
pub struct NavigationModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    model: Option<FilterModel>,
    est: Option<Estimate>,
    rate: f64,
    /// Filter time and step index (system time: the filter starts at its FMU start time).
    t: f64,
    k: i64,
    /// The filter instants of the last `meas.max_latency` s, oldest first, the last one at `k`.
    kept: std::collections::VecDeque<Instant>,
    /// `meas.max_latency`, s.
    max_latency: f64,
    /// The last measurement tag seen, and the filter step index of the last update.
    last_tag: Option<f64>,
    last_update_k: Option<i64>,
    /// Measurements dropped (late, future) and repeated tags, since the start; per cause, whether it was logged.
    drops: [u32; 3],
    drop_warned: [bool; 3],
    report: UpdateReport,
    update_t: f64,
    /// Filter time of the last update that accepted at least one marker (−1 before the first).
    accepted_t: f64,
    /// [`marker_checksum`] of the filter's markers.
    checksum: i32,
    /// The "marker map agreement unchecked" warning was logged (input `markers.checksum` = 0).
    unchecked_warned: bool,
    /// The onboard ephemeris (eq. 14's Earth position), rebuilt after a state restore.
    #[serde(skip)]
    eph: Option<Arc<Ephemeris>>,
    /// `epoch` (TDB s past J2000 at t = 0).
    epoch: f64,
    /// The last `u.dv_count` seen (the impulse of a change is applied once).
    dv_count: i32,
    /// `valid.age` (s), `valid.sigma_x` (m), `valid.sigma_xdot` (m/s).
    valid_age: f64,
    valid_sigma: f64,
    valid_sigma_v: f64,
    /// The acquisition rule and its state (readme §Acquisition and re-acquisition).
    reacq: Reacq,
}

/// The acquisition and re-acquisition rule (readme §Acquisition and re-acquisition): when to replace the estimate
/// by a pose fix from one stereo frame ([`acquire::fix`]), and the fixes made.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
struct Reacq {
    /// `reacq.frames`, `reacq.gated_fraction`, `reacq.sigma_x` (m), `reacq.sigma_theta` (rad).
    frames: u32,
    fraction: f64,
    sigma_x: f64,
    sigma_theta: f64,
    /// The P0 variances of ẋ and δω: the least variance a fix leaves on the propagated velocity and rate.
    var0_v: Vector3<f64>,
    var0_w: Vector3<f64>,
    /// Consecutive gated frames, and the fixes made since the start.
    gated_frames: u32,
    count: u32,
}

/// Why the estimate is replaced by a fix.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Cause {
    /// No update has accepted a marker yet and this frame is gated.
    NotLocked,
    /// This many consecutive frames gated.
    Gated(u32),
    /// The position or attitude 1σ beyond its bound.
    Covariance { sigma_x: f64, sigma_theta: f64 },
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Cause::NotLocked => write!(f, "not locked: no marker accepted yet and this frame gated"),
            Cause::Gated(n) => write!(f, "{n} consecutive frames gated (reacq.frames, reacq.gated_fraction)"),
            Cause::Covariance { sigma_x, sigma_theta } => write!(
                f,
                "covariance bound: position 1-sigma {sigma_x:.3e} m, attitude 1-sigma {sigma_theta:.3e} rad \
                 (reacq.sigma_x, reacq.sigma_theta)"
            ),
        }
    }
}

/// Sum of the three diagonal entries of the block starting at `i0`.
fn trace3(p: &MatN, i0: usize) -> f64 {
    (0..3).map(|k| p[(i0 + k, i0 + k)]).sum::<f64>().max(0.0)
}

impl Reacq {
    /// The covariance bound, checked before an update with at least [`acquire::MIN_MARKERS`] valid markers.
    fn beyond_bound(&self, p: &MatN) -> Option<Cause> {
        let (sigma_x, sigma_theta) = (trace3(p, IX).sqrt(), trace3(p, ITH).sqrt());
        (sigma_x > self.sigma_x || sigma_theta > self.sigma_theta).then_some(Cause::Covariance { sigma_x, sigma_theta })
    }

    /// After an update of a frame with `valid` valid markers: counts a gated frame (at least
    /// [`acquire::MIN_MARKERS`] valid and at least `fraction` of those seen gated; any other frame with markers
    /// seen resets the count) and says whether to re-acquire.
    fn after_update(&mut self, rep: &UpdateReport, valid: usize, locked: bool) -> Option<Cause> {
        let seen = rep.used + rep.gated;
        if valid < acquire::MIN_MARKERS || seen == 0 {
            return None;
        }
        if (rep.gated as f64) < self.fraction * seen as f64 {
            self.gated_frames = 0;
            return None;
        }
        self.gated_frames = self.gated_frames.saturating_add(1);
        if !locked {
            Some(Cause::NotLocked)
        } else if self.gated_frames >= self.frames {
            Some(Cause::Gated(self.gated_frames))
        } else {
            None
        }
    }

    /// Replaces the pose of `est` by the fix: x and δq from it, P over (x, θ) its covariance; ẋ and δω stay as
    /// propagated with their variances raised to at least P0 and no correlations; k and its variance stay as
    /// propagated, with no correlations.
    fn reset(&mut self, est: &mut Estimate, f: &acquire::Fix) {
        const SEL: [usize; 6] = [IX, IX + 1, IX + 2, ITH, ITH + 1, ITH + 2];
        let mut p = MatN::zeros();
        for i in 0..6 {
            for j in 0..6 {
                p[(SEL[i], SEL[j])] = f.p[(i, j)];
            }
        }
        p[(IK, IK)] = est.p[(IK, IK)];
        for k in 0..3 {
            p[(IV + k, IV + k)] = est.p[(IV + k, IV + k)].max(self.var0_v[k]);
            p[(IW + k, IW + k)] = est.p[(IW + k, IW + k)].max(self.var0_w[k]);
        }
        est.x = f.x;
        est.dq = f.dq;
        est.p = p;
        self.gated_frames = 0;
        self.count = self.count.saturating_add(1);
    }
}

fn error(msg: String) -> FmuError {
    FmuError::Error(msg)
}

fn finite<const N: usize>(v: &Values, vrs: &[Real; N], name: &str) -> Result<[f64; N], FmuError> {
    let x = v.reals(vrs);
    if let Some(k) = x.iter().position(|c| !c.is_finite()) {
        return Err(FmuError::Discard(format!("input {name}[{}] = {}: must be finite", k + 1, x[k])));
    }
    Ok(x)
}

fn quaternion(v: &Values, vrs: &[Real; 4], name: &str) -> Result<UnitQuaternion<f64>, FmuError> {
    rig::unit_quaternion(finite(v, vrs, name)?, &format!("input {name}")).map_err(FmuError::Discard)
}

fn inertia(v: &Values, vrs: &[Real; 6], who: &str) -> Result<(Matrix3<f64>, Matrix3<f64>), FmuError> {
    let [xx, yy, zz, xy, xz, yz] = v.reals(vrs);
    let j = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
    let ok = j.iter().all(|c| c.is_finite()) && j.cholesky().is_some();
    match (ok, j.try_inverse()) {
        (true, Some(inv)) => Ok((j, inv)),
        _ => Err(error(format!("{who}.inertia = {j:?}: must be finite, symmetric positive definite"))),
    }
}

/// The onboard ephemeris: `ephemeris_file`, else the FMU's resources (docs/fmi.md).
fn load_ephemeris(v: &Values, l: &Layout, ctx: &Context) -> Result<Arc<Ephemeris>, FmuError> {
    let path = ephemeris_path(v.string(l.ephemeris_file), ctx.resources());
    Ephemeris::from_file(&path).map(Arc::new).map_err(|e| error(format!("ephemeris_file '{}': {e}", path.display())))
}

impl NavigationModel {
    /// Earth position relative to the Moon (MCI) at FMU time `t`, from the onboard ephemeris.
    fn earth(&self, t: f64) -> Result<Vector3<f64>, FmuError> {
        let eph = self.eph.as_ref().expect("ephemeris loaded at initialisation");
        let et = self.epoch + t;
        eph.earth_sun_from_moon(et)
            .map(|[e, _]| e)
            .map_err(|e| error(format!("epoch + t = {et} s TDB (epoch = {} s, t = {t} s): {e}", self.epoch)))
    }

    /// The onboard inputs for a prediction to FMU time `t` (eq. 14 from `target.r` and the ephemeris at `t`).
    fn onboard(&self, v: &Values, t: f64) -> Result<Onboard, FmuError> {
        let l = &self.layout;
        let q_c = quaternion(v, &l.chaser_q, "chaser.q")?;
        let w_c = Vector3::from(finite(v, &l.chaser_w, "chaser.w")?);
        let r_t = Vector3::from(finite(v, &l.target_r, "target.r")?);
        let e_r = self.earth(t)?;
        if !(r_t.norm() > cislunar::constants::R_MOON && (r_t - e_r).norm() > cislunar::constants::R_EARTH) {
            return Err(FmuError::Discard(format!(
                "input target.r = {r_t:?} (Earth at {e_r:?} from the ephemeris): the target must lie outside the \
                 Moon and the Earth"
            )));
        }
        let a_c = Vector3::from(finite(v, &l.u_a, "u.a")?);
        let alpha_c = Vector3::from(finite(v, &l.u_alpha, "u.alpha")?);
        Ok(Onboard { q_c, w_c, xi: ekf::xi(&r_t, &e_r), a_c, alpha_c })
    }

    /// The camera measurement: per marker in use, the pixels if flagged valid (non-finite values are kept and
    /// rejected by the filter as invalid).
    fn measurement(&self, v: &Values, n: usize) -> Vec<Option<[f64; 4]>> {
        self.layout.meas.iter().take(n).map(|(z, valid)| v.boolean(*valid).then(|| v.reals(z))).collect()
    }

    fn write(&self, v: &mut Values) {
        let l = &self.layout;
        let e = self.est.as_ref().expect("estimate initialised");
        v.set_reals(&l.est_x, e.x.into());
        v.set_reals(&l.est_v, e.v.into());
        v.set_reals(&l.est_dq, cislunar::attitude::to_xyzw(&e.dq).into());
        v.set_reals(&l.est_dw, e.dw.into());
        for (b, i0) in [IX, IV, ITH, IW].iter().enumerate() {
            v.set_reals(&l.sig[b], std::array::from_fn(|k| e.p[(i0 + k, i0 + k)].max(0.0).sqrt()));
        }
        v.set_real(l.est_k, e.k);
        v.set_real(l.sig_k, e.p[(IK, IK)].max(0.0).sqrt());
        v.set_real(l.nis, self.report.nis);
        v.set_integer(l.nis_dof, self.report.dof as i32);
        v.set_integer(l.used, self.report.used as i32);
        v.set_integer(l.gated, self.report.gated as i32);
        v.set_integer(l.invalid, self.report.invalid as i32);
        v.set_real(l.update_t, self.update_t);
        v.set_boolean(l.valid, self.is_valid(&e.p));
        for i in 0..N {
            for j in i..N {
                v.set_real(l.cov[cov_index(i, j)], e.p[(i, j)]);
            }
        }
        v.set_integer(l.checksum_map, self.checksum);
        let [late, future, repeated] = self.drops.map(|n| n.min(i32::MAX as u32) as i32);
        v.set_integer(l.dropped, late.saturating_add(future));
        v.set_integer(l.dropped_late, late);
        v.set_integer(l.dropped_future, future);
        v.set_integer(l.repeated, repeated);
        v.set_integer(l.reacq_count, self.reacq.count.min(i32::MAX as u32) as i32);
    }

    /// The validity rule (readme §Validity and covariance outputs): a measurement update (≥ 1 marker accepted)
    /// no older than `valid.age` at the filter time, position 1σ √(trace P_xx) ≤ `valid.sigma_x` and velocity 1σ
    /// √(trace P_vv) ≤ `valid.sigma_xdot`.
    fn is_valid(&self, p: &MatN) -> bool {
        let sigma = |i0: usize| (p[(i0, i0)] + p[(i0 + 1, i0 + 1)] + p[(i0 + 2, i0 + 2)]).max(0.0).sqrt();
        self.accepted_t >= 0.0
            && self.t - self.accepted_t <= self.valid_age
            && sigma(IX) <= self.valid_sigma
            && sigma(IV) <= self.valid_sigma_v
    }

    /// Marker map agreement (docs/fmi.md §Marker map agreement): the camera's fingerprint (input
    /// `markers.checksum`) must equal this filter's; 0 (not connected) is accepted with one warning.
    fn check_markers(&mut self, v: &Values, ctx: &mut Context) -> Result<(), FmuError> {
        let theirs = v.integer(self.layout.checksum_in);
        if theirs == 0 {
            if !self.unchecked_warned {
                self.unchecked_warned = true;
                ctx.log_warning(&format!(
                    "input markers.checksum is 0 (not connected): the agreement of the camera's marker map with this \
                     filter's (markers.checksum_map = {}) is unchecked; connect the camera's markers.checksum",
                    self.checksum
                ));
            }
            return Ok(());
        }
        if theirs != self.checksum {
            return Err(error(format!(
                "marker map mismatch: input markers.checksum = {theirs} (the camera's marker map) but this filter's \
                 markers.checksum_map = {}: the camera and the navigation must be given the same markers.count, \
                 markers.seed, markers.lo, markers.hi and markers.file (navigation: {})",
                self.checksum,
                self.layout.rig.describe_markers(v)
            )));
        }
        Ok(())
    }

    /// The filter state (for in-process use and tests).
    pub fn estimate(&self) -> Option<&Estimate> {
        self.est.as_ref()
    }

    /// What to do with the measurement tagged `tag` (readme §Time tags and latency): `Ok(Some(k))`, update at
    /// the kept filter instant k nearest the tag; `Ok(None)`, no sample (a negative tag, the input's start value
    /// −1); or why it is not used.
    fn classify(&self, tag: f64) -> Result<Option<i64>, Unused> {
        if tag < 0.0 {
            return Ok(None);
        }
        if self.last_tag == Some(tag) {
            return Err(Unused::Repeated);
        }
        let k = (tag * self.rate).round() as i64;
        if k > self.k {
            return Err(Unused::Future);
        }
        let slack = 1e-9 * (1.0 + self.t.abs());
        let oldest = self.kept.front().expect("the current instant is kept").k;
        if self.t - tag > self.max_latency + slack || k < oldest || self.last_update_k.is_some_and(|u| k < u) {
            return Err(Unused::Late);
        }
        Ok(Some(k))
    }

    /// Updates the kept instant `k` with the measurement `z` — or replaces its pose by a fix from `z` when the
    /// acquisition rule says so (readme §Acquisition and re-acquisition) — and predicts again from it to the
    /// filter time with the kept onboard inputs and impulses; returns the current estimate.
    fn update_at(&mut self, model: &FilterModel, k: i64, z: &[Option<[f64; 4]>], ctx: &mut Context) -> Estimate {
        let first = (k - self.kept[0].k) as usize;
        let mut est = self.kept[first].est.clone();
        let q_c = self.kept[first].q_c;
        let considered = z.len().min(model.markers.len());
        let valid = z[..considered].iter().filter(|zi| zi.is_some_and(|p| p.iter().all(|c| c.is_finite()))).count();
        let bound = if valid >= acquire::MIN_MARKERS { self.reacq.beyond_bound(&est.p) } else { None };
        if bound.is_none() {
            self.report = model.update(&mut est, &q_c, z);
        }
        let cause = bound.or_else(|| self.reacq.after_update(&self.report, valid, self.accepted_t >= 0.0));
        if let Some(cause) = cause {
            match acquire::fix(model, &q_c, z) {
                Some(f) => {
                    self.reacq.reset(&mut est, &f);
                    self.report = UpdateReport {
                        used: f.used,
                        gated: f.rejected,
                        invalid: considered - valid,
                        nis: f.chi2,
                        dof: 4 * f.used - 6,
                    };
                    ctx.log_warning(&format!(
                        "re-acquisition {} at t = {} s ({cause}): estimate replaced by the pose fix of this stereo \
                         frame from {} markers ({} left out), 1-sigma {:.3e} m, {:.3e} rad; xdot and dw kept as \
                         propagated; counted in reacq.count",
                        self.reacq.count,
                        self.kept[first].t,
                        f.used,
                        f.rejected,
                        trace3(&est.p, IX).sqrt(),
                        trace3(&est.p, ITH).sqrt()
                    ));
                }
                // No fix (too few or collinear markers): the covariance-bound case updates as usual, the others
                // coast on the update just made.
                None if bound.is_some() => self.report = model.update(&mut est, &q_c, z),
                None => {}
            }
        }
        self.kept[first].est = est.clone();
        for j in first + 1..self.kept.len() {
            let prev = &self.kept[j - 1];
            if let Some(dv) = prev.dv {
                est.v += dv;
            }
            let ob = prev.ob.expect("an instant followed by another has its prediction inputs");
            model.predict(&mut est, &ob, self.kept[j].t - prev.t);
            self.kept[j].est = est.clone();
        }
        if let Some(dv) = self.kept.back().expect("kept").dv {
            est.v += dv;
        }
        self.update_t = self.kept[first].t;
        if self.report.used > 0 {
            self.accepted_t = self.update_t;
        }
        self.last_update_k = Some(k);
        est
    }

    /// Counts a measurement not used, and logs a warning the first time for each cause.
    fn count_drop(&mut self, why: Unused, tag: f64, ctx: &mut Context) {
        let i = why as usize;
        self.drops[i] = self.drops[i].saturating_add(1);
        if !std::mem::replace(&mut self.drop_warned[i], true) {
            let reason = match why {
                Unused::Late => format!(
                    "older than meas.max_latency = {} s (or than the last update at {} s)",
                    self.max_latency, self.update_t
                ),
                Unused::Future => "after the filter time".to_string(),
                Unused::Repeated => "the tag of the previous step (a held sample)".to_string(),
            };
            ctx.log_warning(&format!(
                "measurement tagged meas.t = {tag} s at filter time {} s not used: {reason}; counted in meas.{} \
                 (warned once)",
                self.t,
                ["dropped_late", "dropped_future", "repeated"][i]
            ));
        }
    }
}

/// The index of the last filter instant k / rate at or before `t` (a small tolerance absorbs round-off of
/// accumulated times).
fn instant_index(t: f64, rate: f64) -> i64 {
    ((t * rate) + 1e-9 * (1.0 + t * rate)).floor() as i64
}

impl FmuModel for NavigationModel {
    const MODEL_IDENTIFIER: &'static str = "VisionNavigation";
    const MODEL_NAME: &'static str = "VisionNavigation";
    const DESCRIPTION: &'static str = "13-state EKF of the chaser-target relative pose from stereo marker pixels (multiplicative attitude error), Colagrossi et al. 2021 section 4, with a thrust scale factor state";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 100.0, 1.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Self {
            layout: layout(),
            model: None,
            est: None,
            rate: 1.0,
            t: 0.0,
            k: 0,
            kept: Default::default(),
            max_latency: 3.0,
            last_tag: None,
            last_update_k: None,
            drops: [0; 3],
            drop_warned: [false; 3],
            report: UpdateReport::default(),
            update_t: -1.0,
            accepted_t: -1.0,
            checksum: 0,
            unchecked_warned: false,
            eph: None,
            epoch: DEFAULT_EPOCH,
            dv_count: 0,
            valid_age: 5.0,
            valid_sigma: 2.0,
            valid_sigma_v: 0.01,
            reacq: Reacq::default(),
        }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        let rig = l.rig.rig(v)?;
        let markers = l.rig.markers(v)?;
        let positive = |vr: Real, name: &str| {
            let x = v.real(vr);
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(error(format!("{name} = {x}: must be finite and > 0")))
            }
        };
        let sigma_pix = positive(l.sigma_pix, "sigma_pix")?;
        let rate = positive(l.rate, "rate")?;
        let gate = positive(l.gate, "gate.chi2")?;
        let nonneg = |vr: Real, name: &str| {
            let x = v.real(vr);
            if x >= 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(error(format!("{name} = {x}: must be finite and >= 0")))
            }
        };
        let q_acc = nonneg(l.q_acc, "Q.acc")?;
        let valid_age = nonneg(l.valid_age, "valid.age")?;
        let valid_sigma = positive(l.valid_sigma, "valid.sigma_x")?;
        let valid_sigma_v = positive(l.valid_sigma_v, "valid.sigma_xdot")?;
        let epoch = v.real(l.epoch);
        if !epoch.is_finite() {
            return Err(error(format!("epoch = {epoch}: must be finite (TDB seconds past J2000)")));
        }
        let eph = load_ephemeris(v, &l, ctx)?;
        if let Err(e) = eph.earth_sun_from_moon(epoch) {
            return Err(error(format!("epoch = {epoch} s TDB: {e}")));
        }
        let q_alpha = nonneg(l.q_alpha, "Q.alpha")?;
        let q_thrust_scale = nonneg(l.q_k, "Q.thrust_scale")?;
        let var_thrust_scale = nonneg(l.var_k, "P0.var_thrust_scale")?;
        let max_latency = nonneg(l.max_latency, "meas.max_latency")?;
        if max_latency * rate >= MAX_KEPT_INSTANTS as f64 {
            return Err(error(format!(
                "meas.max_latency = {max_latency} s at rate = {rate} Hz: keeps more than {MAX_KEPT_INSTANTS} filter \
                 instants; must be < {MAX_KEPT_INSTANTS} / rate"
            )));
        }
        let reacq_frames = v.integer(l.reacq_frames);
        if reacq_frames < 1 {
            return Err(error(format!("reacq.frames = {reacq_frames}: must be >= 1")));
        }
        let reacq_fraction = v.real(l.reacq_fraction);
        if !(reacq_fraction > 0.0 && reacq_fraction <= 1.0) {
            return Err(error(format!("reacq.gated_fraction = {reacq_fraction}: must be in (0, 1]")));
        }
        let reacq_sigma_x = positive(l.reacq_sigma[0], "reacq.sigma_x")?;
        let reacq_sigma_theta = positive(l.reacq_sigma[1], "reacq.sigma_theta")?;
        let t0 = v.real(l.time);
        let q_c0 = quaternion(v, &l.chaser_q, "chaser.q").map_err(|e| match e {
            FmuError::Discard(m) | FmuError::Error(m) => error(m),
        })?;
        let (i_c, i_c_inv) = inertia(v, &l.inertia[0], "chaser")?;
        let (i_t, i_t_inv) = inertia(v, &l.inertia[1], "target")?;
        let mut p = MatN::zeros();
        p[(IK, IK)] = var_thrust_scale;
        for (b, name) in ["P0.var_x", "P0.var_xdot", "P0.var_q", "P0.var_w"].iter().enumerate() {
            for (k, x) in v.reals(&l.var[b]).into_iter().enumerate() {
                if !(x > 0.0 && x.is_finite()) {
                    return Err(error(format!("{name}[{}] = {x}: must be finite and > 0", k + 1)));
                }
                // δq ≈ [θ/2, 1]: var(θ_i) = 4 var(q_i).
                p[(3 * b + k, 3 * b + k)] = if b == 2 { 4.0 * x } else { x };
            }
        }
        let vec3 = |vrs: &[Real; 3], name: &str| {
            let x = v.reals(vrs);
            if x.iter().all(|c| c.is_finite()) {
                Ok(Vector3::from(x))
            } else {
                Err(error(format!("{name} = {x:?}: must be finite")))
            }
        };
        let dq = rig::unit_quaternion(v.reals(&l.init_dq), "init.dq").map_err(error)?;
        let est = Estimate {
            x: vec3(&l.init_x, "init.x")?,
            v: vec3(&l.init_v, "init.xdot")?,
            dq,
            dw: vec3(&l.init_dw, "init.dw")?,
            k: 0.0,
            p,
        };
        self.checksum = marker_checksum(&markers);
        self.unchecked_warned = false;
        self.model = Some(FilterModel {
            rig,
            markers,
            i_c,
            i_t,
            i_c_inv,
            i_t_inv,
            sigma_pix,
            q_acc,
            q_alpha,
            q_thrust_scale,
            gate,
        });
        self.rate = rate;
        // The filter starts at the FMU's start time, on the system's time axis (docs/fmi.md §Time axis).
        self.t = t0;
        self.k = instant_index(t0, rate);
        self.kept = [Instant { k: self.k, t: t0, est: est.clone(), q_c: q_c0, dv: None, ob: None }].into();
        self.est = Some(est);
        self.max_latency = max_latency;
        self.last_tag = None;
        self.last_update_k = None;
        self.drops = [0; 3];
        self.drop_warned = [false; 3];
        self.report = UpdateReport::default();
        self.update_t = -1.0;
        self.accepted_t = -1.0;
        self.eph = Some(eph);
        self.epoch = epoch;
        self.dv_count = v.integer(l.u_dv_count);
        self.valid_age = valid_age;
        self.valid_sigma = valid_sigma;
        self.valid_sigma_v = valid_sigma_v;
        let diag = |i0: usize| Vector3::from_fn(|k, _| p[(i0 + k, i0 + k)]);
        self.reacq = Reacq {
            frames: reacq_frames as u32,
            fraction: reacq_fraction,
            sigma_x: reacq_sigma_x,
            sigma_theta: reacq_sigma_theta,
            var0_v: diag(IV),
            var0_w: diag(IW),
            gated_frames: 0,
            count: 0,
        };
        l.rig.write_markers(v, &self.model.as_ref().expect("set").markers);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        let k1 = instant_index(t + h, self.rate);
        let mut est = self.est.clone().expect("estimate initialised");
        // A new impulse counter: u.dv is added to the estimated velocity at the start of the step, as the plant
        // applies it (its execution is taken as known: P is unchanged).
        let count = v.integer(self.layout.u_dv_count);
        if count != self.dv_count {
            let dv = Vector3::from(finite(v, &self.layout.u_dv, "u.dv")?);
            est.v += dv;
            let last = self.kept.back_mut().expect("the current instant is kept");
            last.dv = Some(last.dv.unwrap_or_default() + dv);
        }
        let model = self.model.clone().expect("model built at initialisation");
        if k1 > self.k {
            self.report = UpdateReport::default();
            // Predict to each filter instant reached in this step (inputs held).
            let ob = self.onboard(v, t + h)?;
            for k in self.k + 1..=k1 {
                let tk = k as f64 / self.rate;
                model.predict(&mut est, &ob, tk - self.t);
                self.kept.back_mut().expect("the current instant is kept").ob = Some(ob);
                self.kept.push_back(Instant { k, t: tk, est: est.clone(), q_c: ob.q_c, dv: None, ob: None });
                self.t = tk;
            }
            self.k = k1;
            let oldest = self.k - (self.max_latency * self.rate).ceil() as i64 - 1;
            while self.kept.front().is_some_and(|i| i.k < oldest) {
                self.kept.pop_front();
            }
        }
        let tag = v.real(self.layout.meas_t);
        match self.classify(tag) {
            Ok(Some(k)) => {
                self.check_markers(v, ctx)?;
                let z = self.measurement(v, model.markers.len());
                est = self.update_at(&model, k, &z, ctx);
            }
            Ok(None) => {}
            Err(why) => self.count_drop(why, tag, ctx),
        }
        if tag >= 0.0 {
            self.last_tag = Some(tag);
        }
        self.dv_count = count;
        self.est = Some(est);
        self.write(v);
        Ok(())
    }

    fn restored(&mut self, v: &Values, ctx: &mut Context) -> Result<(), FmuError> {
        if self.eph.is_none() && self.est.is_some() {
            self.eph = Some(load_ephemeris(v, &self.layout, ctx)?);
        }
        Ok(())
    }
}
