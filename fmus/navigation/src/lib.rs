//! VisionNavigation: the 13-state vision-based relative navigation EKF of paper §4 (eqs. 12–14, 25–30) as an
//! FMI 2.0 Co-Simulation model. The filter is [`ekf`]; the camera geometry and the marker set come from
//! [`cislunar_vision`] with the same parameters as the StereoCamera FMU. Interface in this folder's readme.md.

pub mod ekf;

use cislunar::spacecraft::{box_inertia, DEFAULT_CRAFT};
use cislunar_fmu_params::craft::declare_inertia;
use cislunar_fmu_params::rig::{self, RigVars};
use cislunar_vision::{marker_checksum, MAX_MARKERS, PIXEL_NAMES};
use ekf::{Estimate, FilterModel, Mat12, Onboard, UpdateReport, ITH, IV, IW, IX};
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, TableBuilder, Values, Variable};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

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
    gate: Real,
    inertia: [[Real; 6]; 2],
    init_x: [Real; 3],
    init_v: [Real; 3],
    init_dq: [Real; 4],
    init_dw: [Real; 3],
    meas_t: Real,
    meas: Vec<([Real; 4], Bool)>,
    chaser_q: [Real; 4],
    chaser_w: [Real; 3],
    u_a: [Real; 3],
    target_r: [Real; 3],
    earth_r: [Real; 3],
    truth_x: [Real; 3],
    truth_v: [Real; 3],
    truth_dq: [Real; 4],
    truth_dw: [Real; 3],
    est_x: [Real; 3],
    est_v: [Real; 3],
    est_dq: [Real; 4],
    est_dw: [Real; 3],
    sig: [[Real; 3]; 4],
    nis: Real,
    nis_dof: Int,
    used: Int,
    gated: Int,
    invalid: Int,
    update_t: Real,
    err_rho: Real,
    err_theta: Real,
    nees: Real,
    checksum_in: Int,
    checksum_map: Int,
}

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
    let chaser_q =
        t.input_reals("chaser.q", [0.0, 0.0, 0.0, 1.0], None, "onboard chaser attitude q_IC (attitude determination)");
    let chaser_w = t.input_reals("chaser.w", [0.0; 3], Some("rad/s"), "onboard chaser body rate (gyro)");
    let u_a = t.input_reals(
        "u.a",
        [0.0; 3],
        Some("m/s2"),
        "commanded chaser acceleration, MCI: the known control of the prediction (eq. 15)",
    );
    let target_r = t.input_reals(
        "target.r",
        [0.0, 0.0, -7.0e7],
        Some("m"),
        "onboard target position relative to the Moon, MCI (orbit knowledge, eq. 14)",
    );
    let earth_r = t.input_reals(
        "earth.r",
        [-3.844e8, 0.0, 0.0],
        Some("m"),
        "Earth position relative to the Moon, MCI (ephemeris, eq. 14)",
    );
    let truth_x = t.input_reals("truth.x", [0.0; 3], Some("m"), "evaluation only: true x (for err.rho, nees)");
    let truth_v = t.input_reals("truth.xdot", [0.0; 3], Some("m/s"), "evaluation only: true xdot");
    let truth_dq = t.input_reals("truth.dq", [0.0, 0.0, 0.0, 1.0], None, "evaluation only: true dq");
    let truth_dw = t.input_reals("truth.dw", [0.0; 3], Some("rad/s"), "evaluation only: true dw_C");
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
    let nis = t.output_real("nis", None, "normalised innovation squared of the last update");
    let nis_dof = t.output_integer("nis.dof", "degrees of freedom of nis (4 per used marker)");
    let used = t.output_integer("markers.used", "markers used in the last update");
    let gated = t.output_integer("markers.gated", "markers rejected by the chi-square gate in the last update");
    let invalid = t.output_integer("markers.invalid", "markers not valid or not finite in the last measurement");
    let update_t =
        t.output_real("update.t", Some("s"), "time of the last filter step with a measurement (-1 before the first)");
    let err_rho = t.output_real("err.rho", Some("m"), "eq. (31): |truth.x - est.x|");
    let err_theta = t.output_real("err.theta", Some("rad"), "eq. (32): 2 atan2(|q_v|, |q_w|) of truth.dq est.dq^-1");
    let nees =
        t.output_real("nees", None, "normalised estimation error squared (12 dof, multiplicative attitude error)");
    let checksum_in = t.input_integer(
        "markers.checksum",
        0,
        "the camera's marker-map fingerprint (its markers.checksum); must equal markers.checksum_map, 0 = unchecked",
    );
    let checksum_map = t.output_integer(
        "markers.checksum_map",
        "fingerprint of this filter's marker map (FNV-1a 32 of the coordinates, as the camera's markers.checksum)",
    );
    (
        Layout {
            rig,
            sigma_pix,
            rate,
            var,
            q_acc,
            q_alpha,
            gate,
            inertia,
            init_x,
            init_v,
            init_dq,
            init_dw,
            meas_t,
            meas,
            chaser_q,
            chaser_w,
            u_a,
            target_r,
            earth_r,
            truth_x,
            truth_v,
            truth_dq,
            truth_dw,
            est_x,
            est_v,
            est_dq,
            est_dw,
            sig,
            nis,
            nis_dof,
            used,
            gated,
            invalid,
            update_t,
            err_rho,
            err_theta,
            nees,
            checksum_in,
            checksum_map,
        },
        t.finish(),
    )
}

/// The layout and the table, built once per process.
fn table() -> &'static (Layout, Vec<Variable>) {
    static TABLE: std::sync::OnceLock<(Layout, Vec<Variable>)> = std::sync::OnceLock::new();
    TABLE.get_or_init(build_table)
}

fn layout() -> Layout {
    table().0.clone()
}

/// The navigation model: filter configuration, estimate, and the bookkeeping of the filter clock.
#[derive(Clone, Serialize, Deserialize)]
pub struct NavigationModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    model: Option<FilterModel>,
    est: Option<Estimate>,
    rate: f64,
    /// Filter time and step index.
    t: f64,
    k: i64,
    last_tag: Option<f64>,
    report: UpdateReport,
    update_t: f64,
    /// [`marker_checksum`] of the filter's markers.
    checksum: i32,
    /// The "marker map agreement unchecked" warning was logged (input `markers.checksum` = 0).
    unchecked_warned: bool,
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

impl NavigationModel {
    /// The onboard inputs for a prediction.
    fn onboard(&self, v: &Values) -> Result<Onboard, FmuError> {
        let l = &self.layout;
        let q_c = quaternion(v, &l.chaser_q, "chaser.q")?;
        let w_c = Vector3::from(finite(v, &l.chaser_w, "chaser.w")?);
        let r_t = Vector3::from(finite(v, &l.target_r, "target.r")?);
        let e_r = Vector3::from(finite(v, &l.earth_r, "earth.r")?);
        if !(r_t.norm() > cislunar::constants::R_MOON && (r_t - e_r).norm() > cislunar::constants::R_EARTH) {
            return Err(FmuError::Discard(format!(
                "inputs target.r = {r_t:?}, earth.r = {e_r:?}: the target must lie outside the Moon and the Earth"
            )));
        }
        let a_c = Vector3::from(finite(v, &l.u_a, "u.a")?);
        Ok(Onboard { q_c, w_c, xi: ekf::xi(&r_t, &e_r), a_c })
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
        v.set_real(l.nis, self.report.nis);
        v.set_integer(l.nis_dof, self.report.dof as i32);
        v.set_integer(l.used, self.report.used as i32);
        v.set_integer(l.gated, self.report.gated as i32);
        v.set_integer(l.invalid, self.report.invalid as i32);
        v.set_real(l.update_t, self.update_t);
        // Evaluation against the truth inputs (not used by the filter); non-finite truth gives NaN-free zeros.
        let tx = Vector3::from(v.reals(&l.truth_x));
        let tv = Vector3::from(v.reals(&l.truth_v));
        let tq = rig::unit_quaternion(v.reals(&l.truth_dq), "truth.dq").ok();
        let tw = Vector3::from(v.reals(&l.truth_dw));
        let finite = tx.iter().chain(tv.iter()).chain(tw.iter()).all(|c| c.is_finite());
        let (rho, theta, nees) = match tq {
            Some(q) if finite => {
                let (r, th) = e.metrics(&tx, &q);
                (r, th, e.nees(&e.error(&tx, &tv, &q, &tw)))
            }
            _ => (0.0, 0.0, 0.0),
        };
        v.set_real(l.err_rho, rho);
        v.set_real(l.err_theta, theta);
        v.set_real(l.nees, nees);
        v.set_integer(l.checksum_map, self.checksum);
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
}

impl FmuModel for NavigationModel {
    const MODEL_IDENTIFIER: &'static str = "VisionNavigation";
    const MODEL_NAME: &'static str = "VisionNavigation";
    const DESCRIPTION: &'static str = "13-state EKF of the chaser-target relative pose from stereo marker pixels (multiplicative attitude error), Colagrossi et al. 2021 section 4";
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
            last_tag: None,
            report: UpdateReport::default(),
            update_t: -1.0,
            checksum: 0,
            unchecked_warned: false,
        }
    }

    fn initialize(&mut self, v: &mut Values, _ctx: &mut Context) -> Result<(), FmuError> {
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
        let q_alpha = nonneg(l.q_alpha, "Q.alpha")?;
        let (i_c, i_c_inv) = inertia(v, &l.inertia[0], "chaser")?;
        let (i_t, i_t_inv) = inertia(v, &l.inertia[1], "target")?;
        let mut p = Mat12::zeros();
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
        self.est = Some(Estimate {
            x: vec3(&l.init_x, "init.x")?,
            v: vec3(&l.init_v, "init.xdot")?,
            dq,
            dw: vec3(&l.init_dw, "init.dw")?,
            p,
        });
        self.checksum = marker_checksum(&markers);
        self.unchecked_warned = false;
        self.model = Some(FilterModel { rig, markers, i_c, i_t, i_c_inv, i_t_inv, sigma_pix, q_acc, q_alpha, gate });
        self.rate = rate;
        self.t = 0.0;
        self.k = 0;
        self.last_tag = None;
        self.report = UpdateReport::default();
        self.update_t = -1.0;
        l.rig.write_markers(v, &self.model.as_ref().expect("set").markers);
        self.write(v);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        let t1 = t + h;
        let k1 = ((t1 * self.rate) + 1e-9 * (1.0 + t1 * self.rate)).floor() as i64;
        if k1 > self.k {
            let ob = self.onboard(v)?;
            // Update at the last filter instant of this step if a new measurement is tagged within half a filter
            // period of it; its marker map must be this filter's (checked before any state changes).
            let t_last = k1 as f64 / self.rate;
            let tag = v.real(self.layout.meas_t);
            let fresh = tag.is_finite() && self.last_tag != Some(tag) && (tag - t_last).abs() <= 0.5 / self.rate;
            if fresh {
                self.check_markers(v, ctx)?;
            }
            let model = self.model.as_ref().expect("model built at initialisation");
            let mut est = self.est.clone().expect("estimate initialised");
            let mut report = UpdateReport::default();
            // Predict to each filter instant reached in this step (inputs held).
            for k in self.k + 1..=k1 {
                let tk = k as f64 / self.rate;
                model.predict(&mut est, &ob, tk - self.t);
                self.t = tk;
            }
            if fresh {
                let z = self.measurement(v, model.markers.len());
                report = model.update(&mut est, &ob.q_c, &z);
                self.last_tag = Some(tag);
                self.update_t = self.t;
            }
            self.k = k1;
            self.est = Some(est);
            self.report = report;
        }
        self.write(v);
        Ok(())
    }
}
