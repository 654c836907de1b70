//! What one mission run records at each communication point, read from the plant (truth), the two estimators and
//! the guidance: the report's time series ([`Sample`]), the guidance's phase events, and the per-phase ΔV split.
//!
//! Navigation errors are the harness's (issue 9): the plant's `rel.x`, `rel.xdot` against
//! - RadiometricNavigation's `est.x`, `est.xdot`, with the relative covariance D P Dᵀ of its 12×12 `cov[i,j]` over
//!   [r_T, v_T, r_C, v_C] (D = [−I, I] per block), NEES over those 6 relative components;
//! - VisionNavigation's `est.*` and its 12×12 error-state covariance ([`crate::metrics`]), once it has started.

use crate::fmi::FmiError;
use crate::master::{Member, System};
use crate::metrics::{self, DockingErrors, RelativeState};
use cislunar::docking::Docking;
use nalgebra::{SMatrix, SVector, Vector3};

type Res<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// One estimator's error at a sample: |position error| and its 3σ (√trace), |velocity error| and its 3σ, NEES.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NavSample {
    pub pos_err: f64,
    pub pos_3sigma: f64,
    pub vel_err: f64,
    pub vel_3sigma: f64,
    pub nees: f64,
}

impl NavSample {
    /// Not running yet.
    pub const NONE: NavSample =
        NavSample { pos_err: f64::NAN, pos_3sigma: f64::NAN, vel_err: f64::NAN, vel_3sigma: f64::NAN, nees: f64::NAN };
}

/// NEES degrees of freedom: the radiometric relative state (6) and the vision error state (12).
pub const NEES_DOF: [usize; 2] = [6, 12];

/// One communication point of a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    pub t: f64,
    /// Guidance `phase` and `status`.
    pub phase: i32,
    pub status: i32,
    /// True relative position and velocity (seen in LVLH), m, m/s.
    pub x_lvlh: [f64; 3],
    pub v_lvlh: [f64; 3],
    /// Target and chaser positions, MCI, m.
    pub r_target: [f64; 3],
    pub r_chaser: [f64; 3],
    /// Port-to-port distance and speed, and the attitude error angle (rad) from the aligned docking attitude.
    pub port: [f64; 3],
    /// The plant's relative attitude δq as a rotation vector (deg) and relative rate δω (rad/s, chaser axes).
    pub dq_deg: [f64; 3],
    pub dw: [f64; 3],
    /// Exchanged angular momentum (N m s) and ΔV (m/s) so far (plant `chaser.h_ctrl_total`, `chaser.dv_total`).
    pub h_exchanged: f64,
    pub dv_total: f64,
    /// RadiometricNavigation and VisionNavigation errors.
    pub nav: [NavSample; 2],
    /// Guidance's navigation source (`nav.used`: 1 vision, 2 radiometric) and impulse counter (`u.dv_count`).
    pub nav_used: i32,
    pub dv_count: i32,
    /// The safety monitor's last tripped check (`monitor.check`, 0 none; fmus/guidance/readme.md §Safety monitor).
    pub monitor_check: i32,
    /// RadiometricNavigation's gate lock-out recoveries and impulses corrected by its burn check so far
    /// (`recoveries`, `burns.corrected`).
    pub rad_recoveries: i32,
    pub rad_burns_corrected: i32,
    /// VisionNavigation's thrust scale factor estimate and its 1σ (`est.thrust_scale`, `sigma.thrust_scale`; NaN
    /// before it starts).
    pub vis_thrust_scale: [f64; 2],
    /// ΔV ∫|a| dt of the guidance's current plan (`plan.dv`), m/s.
    pub plan_dv: f64,
}

/// A guidance phase event (`event.*` outputs).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PhaseEvent {
    pub t: f64,
    pub from: i32,
    pub to: i32,
    pub reason: i32,
    /// The guidance's estimate of x and ẋ (MCI) at the switch, and the truth then.
    pub x_est: [f64; 3],
    pub xdot_est: [f64; 3],
    pub x_true: [f64; 3],
}

/// Value references the sampler reads, resolved once per run.
pub struct Probe {
    pub dynamics: usize,
    pub radionav: usize,
    pub vision: usize,
    pub guidance: usize,
    dyn_real: Vec<u32>,
    rad_real: Vec<u32>,
    rad_cov: Vec<u32>,
    rad_int: Vec<u32>,
    vis_scale: Vec<u32>,
    gui_int: Vec<u32>,
    gui_real: Vec<u32>,
    event_real: Vec<u32>,
    event_int: Vec<u32>,
    dock: Docking,
}

const DYN_REAL: [&str; 17] = [
    "rel.x_lvlh[1]",
    "rel.x_lvlh[2]",
    "rel.x_lvlh[3]",
    "rel.v_lvlh[1]",
    "rel.v_lvlh[2]",
    "rel.v_lvlh[3]",
    "target.r[1]",
    "target.r[2]",
    "target.r[3]",
    "chaser.r[1]",
    "chaser.r[2]",
    "chaser.r[3]",
    "chaser.h_ctrl_total",
    "chaser.dv_total",
    "rel.x[1]",
    "rel.x[2]",
    "rel.x[3]",
];
const GUI_INT: [&str; 6] = ["phase", "status", "nav.used", "u.dv_count", "monitor.check", "event.count"];
const RAD_INT: [&str; 2] = ["recoveries", "burns.corrected"];
const EVENT_REAL: [&str; 7] =
    ["event.t", "event.x[1]", "event.x[2]", "event.x[3]", "event.xdot[1]", "event.xdot[2]", "event.xdot[3]"];
const EVENT_INT: [&str; 3] = ["event.from", "event.to", "event.reason"];

impl Probe {
    pub fn new(sys: &System, dock: Docking) -> Res<Probe> {
        let plan = sys.plan;
        let (d, r, v, g) =
            (plan.index("dynamics")?, plan.index("radionav")?, plan.index("navigation")?, plan.index("guidance")?);
        let names = metrics::covariance_names();
        let cov: Vec<&str> = names.iter().map(String::as_str).collect();
        Ok(Probe {
            dynamics: d,
            radionav: r,
            vision: v,
            guidance: g,
            dyn_real: plan.fmus[d].vrs(&DYN_REAL)?,
            rad_real: plan.fmus[r].vrs(&[
                "est.x[1]",
                "est.x[2]",
                "est.x[3]",
                "est.xdot[1]",
                "est.xdot[2]",
                "est.xdot[3]",
            ])?,
            rad_cov: plan.fmus[r].vrs(&cov)?,
            rad_int: plan.fmus[r].vrs(&RAD_INT)?,
            vis_scale: plan.fmus[v].vrs(&["est.thrust_scale", "sigma.thrust_scale"])?,
            gui_int: plan.fmus[g].vrs(&GUI_INT)?,
            gui_real: plan.fmus[g].vrs(&["plan.dv"])?,
            event_real: plan.fmus[g].vrs(&EVENT_REAL)?,
            event_int: plan.fmus[g].vrs(&EVENT_INT)?,
            dock,
        })
    }

    /// The sample at the system's current time, and the guidance's event counter.
    pub fn sample(&self, sys: &mut System) -> Res<(Sample, i32)> {
        let d = sys.members[self.dynamics].inst.get_real(&self.dyn_real)?;
        let truth = RelativeState::read(&mut sys.members[self.dynamics], "rel")?;
        let de = metrics::docking_errors(&mut sys.members[self.dynamics], &truth, &self.dock)?;
        let rad = self.radiometric(&mut sys.members[self.radionav], &truth)?;
        let (vis, vis_thrust_scale) = if sys.is_started(self.vision) {
            let m = &mut sys.members[self.vision];
            let k = m.inst.get_real(&self.vis_scale)?;
            (vision(m, &truth)?, [k[0], k[1]])
        } else {
            (NavSample::NONE, [f64::NAN; 2])
        };
        let gi = sys.members[self.guidance].inst.get_integer(&self.gui_int)?;
        let ri = sys.members[self.radionav].inst.get_integer(&self.rad_int)?;
        let plan_dv = sys.members[self.guidance].inst.get_real(&self.gui_real)?[0];
        let v3 = |i: usize| [d[i], d[i + 1], d[i + 2]];
        let DockingErrors { pos, vel, att } = de;
        let s = Sample {
            t: sys.t,
            phase: gi[0],
            status: gi[1],
            x_lvlh: v3(0),
            v_lvlh: v3(3),
            r_target: v3(6),
            r_chaser: v3(9),
            port: [pos, vel, att],
            dq_deg: (truth.dq.scaled_axis() * 1f64.to_degrees()).into(),
            dw: truth.dw.into(),
            h_exchanged: d[12],
            dv_total: d[13],
            nav: [rad, vis],
            nav_used: gi[2],
            dv_count: gi[3],
            monitor_check: gi[4],
            rad_recoveries: ri[0],
            rad_burns_corrected: ri[1],
            vis_thrust_scale,
            plan_dv,
        };
        Ok((s, gi[5]))
    }

    /// The guidance's latest event, with the truth at this sample.
    pub fn event(&self, sys: &mut System) -> Res<PhaseEvent> {
        let g = &mut sys.members[self.guidance];
        let r = g.inst.get_real(&self.event_real)?;
        let i = g.inst.get_integer(&self.event_int)?;
        let x = sys.members[self.dynamics].inst.get_real(&self.dyn_real[14..17])?;
        Ok(PhaseEvent {
            t: r[0],
            from: i[0],
            to: i[1],
            reason: i[2],
            x_est: [r[1], r[2], r[3]],
            xdot_est: [r[4], r[5], r[6]],
            x_true: [x[0], x[1], x[2]],
        })
    }

    /// RadiometricNavigation's relative error, its 3σ and its 6-dof NEES.
    fn radiometric(&self, m: &mut Member, truth: &RelativeState) -> Res<NavSample> {
        let est = m.inst.get_real(&self.rad_real)?;
        let pr = metrics::relative_covariance(&metrics::covariance(&m.inst.get_real(&self.rad_cov)?));
        let e = SVector::<f64, 6>::from_fn(|k, _| if k < 3 { truth.x[k] - est[k] } else { truth.xdot[k - 3] - est[k] });
        Ok(nav_sample(
            &e.fixed_rows::<3>(0).into_owned(),
            &e.fixed_rows::<3>(3).into_owned(),
            &pr,
            metrics::nees_or_nan(&e, &pr),
        ))
    }
}

/// Errors and 3σ = 3 √trace of the position and velocity blocks (the first two 3×3 diagonal blocks of `p`).
fn nav_sample<const N: usize>(ex: &Vector3<f64>, ev: &Vector3<f64>, p: &SMatrix<f64, N, N>, nees: f64) -> NavSample {
    let tr = |o: usize| (0..3).map(|k| p[(o + k, o + k)]).sum::<f64>().max(0.0).sqrt() * 3.0;
    NavSample { pos_err: ex.norm(), pos_3sigma: tr(0), vel_err: ev.norm(), vel_3sigma: tr(3), nees }
}

/// VisionNavigation's errors ([`crate::metrics`]: e = [x, ẋ, θ, δω] over its 12×12 covariance).
fn vision(m: &mut Member, truth: &RelativeState) -> Result<NavSample, FmiError> {
    let est = RelativeState::read(m, "est")?;
    let p = metrics::read_covariance(m)?;
    let e = metrics::error_state(truth, &est);
    Ok(nav_sample(&(truth.x - est.x), &(truth.xdot - est.xdot), &p, metrics::nees(&e, &p)))
}
