//! The safety monitor on the estimate (paper §5.1.2–5.1.3: the 1 km keep-out sphere, the 200 m FAS and its
//! 10 cm/s limit exist "so that a CAM can be performed in time if any failure occurs"; fmus/guidance/readme.md
//! §Safety monitor).
//!
//! It sees only what the guidance sees — the estimate it plans from and the navigation filter's own health
//! ([`Health`]) — never the truth. It is armed from the KOS (`kos`, estimated range) inwards, in the closing,
//! the HP3 hold and the final translation. Besides the trajectory checks of the CAM (speed and corridor,
//! `crate::guidance`), it applies a predicted trajectory check and four estimate-trust checks, each reported
//! with its criterion values ([`Check`], [`Trip`]):
//!
//! - [`Check::Predicted`]: the current estimated relative velocity, held for `horizon` s, enters the FAS sphere
//!   faster than `cam_factor · v_max` (the CAM's own speed rule, applied before the FAS instead of inside it);
//! - [`Check::Blind`]: once the vision filter has seen the target (an armed step's update saw it, see below;
//!   a filter that runs but has never seen it — the camera still pointed away — is not blind but not yet
//!   acquired; whichever estimate is planned from), no update that saw the target — used a marker, and had fewer gated by the χ² test than used (a chaser off
//!   its estimate has most markers gated, the rest pulling the estimate little) — for longer than `blind_max` s;
//! - [`Check::Nis`]: likewise, the vision NIS per degree of freedom above `nis_max` for `nis_count`
//!   consecutive updates;
//! - [`Check::Ranging`]: with the radiometric estimate planned from, the radiometric filter's measurements are not
//!   consistent with it in `rad_count` consecutive steps that had measurements: a measurement rejected by its χ²
//!   gate, or the NIS per degree of freedom of those used above `nis_max`. The cross-link range measures the
//!   relative range directly (fmus/radionav/readme.md), so an estimate off by many σ — e.g. after a thrust the
//!   navigation does not know of — is gated there at every sample. The tracking is sampled every 60 s
//!   (GroundStations `interval`), hence a count of its own (3 samples, 2–3 min after the estimate goes off;
//!   a consistent filter rejects a scalar measurement at its 99.9 % gate once in a thousand);
//! - [`Check::Covariance`]: `sigmas` × the estimate's position 1σ (√trace P_xx) larger than `sigma_frac` × the
//!   estimated range, or than the corridor radius, whichever is larger (the estimate could no longer tell the
//!   side of the target the chaser is on, or whether it is in the corridor);
//! - [`Check::Thrust`]: the chaser's accelerometer ([`ImuSample`], AttitudeSensors `imu.f`) disagrees with the
//!   commanded acceleration: the residual r = f − C_BI a (measured minus the `u.a` held over the step, turned
//!   into chaser axes with the estimated attitude: the axes in which the bias, and a stuck thruster, are
//!   constant while the chaser turns with its LVLH attitude), averaged over the last `thrust_count` usable steps, differs from its
//!   baseline — the mean residual of the earlier armed steps, at least `thrust_base` s of them, which absorbs
//!   the accelerometer's constant bias — by more than `thrust_tol` (thruster FDIR as on ATV; a thruster stuck on
//!   shows in seconds, long before the camera sees the unplanned motion along its line of sight). A step is
//!   usable when the sample's interval is that step, (last step, t], and the plant applied no impulse in it (the
//!   guidance's impulse counter held over it differs from the one held over the step before: the arrival
//!   impulse, a TCM; after a CAM the monitor starts afresh, so the step after is not used either);
//! - [`Check::Scale`]: the thrust scale factor the vision filter estimates (the plant executes (1 + k) `u.a`;
//!   [`ThrustScale`]), which the guidance corrects its command by, is beyond `thrust.scale_max`: a thruster
//!   that far off its command (dead: k → −1) is a fault, not a calibration;
//! - [`Check::Jump`]: the estimate's change over one step differs from the propagation of the last estimate
//!   with the known controls (the commanded `u.a` held over the step) by more
//!   than `jump_sigmas` × its 1σ plus the floor `jump_floor` (position m, velocity m/s). The 1σ is the larger of
//!   the last step's and this step's: a filter update moves the estimate by up to the prior uncertainty, which
//!   the update itself then shrinks. With this step's σ alone, the radiometric filter's first tracking sample
//!   after the HP2 arrival impulse — whose 0.5 % execution error the filter had added to its covariance, 7 mm/s
//!   1σ — tripped the check on a legitimate correction of the 8 mm/s velocity error against a post-update 1σ of
//!   1.2 mm/s (the mission's run 6 of seed 1: a CAM 60 s after HP2; it docks with the larger σ). The propagation is
//!   ballistic, x + ẋ Δt + ½ a Δt²: the differential gravity neglected (≈ 2 μ/r³ |x| ≈ 3e-7 m/s² at 1 km from
//!   the target on the NRHO) moves the estimate by far less than the floor over a 1 s step. The guidance's
//!   impulses in the armed phases are the arrival impulse at HP2, already in the state the monitor records, and
//!   the CAM, after which the monitor starts afresh.
//!
//! A trust failure of the vision estimate makes the guidance fly its CAM on the fallback estimate (the
//! radiometric one) when there is one; see `Guidance::step_monitored`.

use crate::error::GuidanceError;
use crate::recovery::Sigma;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Keep-out sphere radius of the paper (§5.1.2), m.
pub const KOS_RADIUS: f64 = 1000.0;

/// The monitor's settings (FMU parameters `monitor.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MonitorConfig {
    /// Armed when the estimated range |x| is below this, m (0: never).
    pub kos: f64,
    /// Look-ahead of [`Check::Predicted`], s.
    pub horizon: f64,
    /// Longest time without a used marker on the vision estimate, s.
    pub blind_max: f64,
    /// NIS per degree of freedom above which an update counts as inconsistent.
    pub nis_max: f64,
    /// Consecutive inconsistent updates that trip [`Check::Nis`].
    pub nis_count: usize,
    /// Consecutive inconsistent radiometric steps that trip [`Check::Ranging`].
    pub rad_count: usize,
    /// σ multiple of [`Check::Covariance`] and [`Check::Jump`].
    pub sigmas: f64,
    /// Fraction of the estimated range the `sigmas`-σ position may reach ([`Check::Covariance`]).
    pub sigma_frac: f64,
    /// Floors of [`Check::Jump`]: position m, velocity m/s.
    pub jump_floor: [f64; 2],
    /// [`Check::Thrust`]: tolerance on the window mean of the accelerometer residual against its baseline, m/s².
    pub thrust_tol: f64,
    /// [`Check::Thrust`]: usable steps averaged in the window.
    pub thrust_count: usize,
    /// [`Check::Thrust`]: the baseline must cover at least this long before the check applies, s.
    pub thrust_base: f64,
}

impl Default for MonitorConfig {
    fn default() -> Self {
        Self {
            kos: KOS_RADIUS,
            horizon: 120.0,
            blind_max: 10.0,
            nis_max: 4.0,
            nis_count: 10,
            rad_count: 3,
            sigmas: 3.0,
            sigma_frac: 0.5,
            jump_floor: [0.05, 5e-3],
            // Set from a false-alarm budget on the AttitudeSensors defaults (docs/mission.md §Thruster FDIR false
            // alarms): a 15 s window mean has 5e-4/√15 = 1.3e-4 m/s² noise per axis, a 300 s baseline 2.9e-5, so
            // 7.6e-4 m/s² is 5.8σ of their difference; over the ~7500 armed steps of a mission, noise alone trips
            // it in 7e-4 of missions (budget 1e-3), and a thruster stuck at 1e-3 m/s² in 12 s (median).
            thrust_tol: 7.6e-4,
            thrust_count: 15,
            thrust_base: 300.0,
        }
    }
}

/// Parameter names and units of the real settings, in the order of [`MonitorConfig::reals`].
pub const REAL_NAMES: [(&str, &str); 10] = [
    ("monitor.kos", "m"),
    ("monitor.horizon", "s"),
    ("monitor.blind_max", "s"),
    ("monitor.nis_max", ""),
    ("monitor.sigmas", ""),
    ("monitor.sigma_frac", ""),
    ("monitor.jump_x", "m"),
    ("monitor.jump_xdot", "m/s"),
    ("monitor.thrust_tol", "m/s2"),
    ("monitor.thrust_base", "s"),
];

/// Names of the count settings, in the order of [`MonitorConfig::counts`].
pub const COUNT_NAMES: [&str; 3] = ["monitor.nis_count", "monitor.rad_count", "monitor.thrust_count"];

impl MonitorConfig {
    /// The real settings, in the order of [`REAL_NAMES`].
    pub fn reals(&self) -> [f64; 10] {
        let [jx, jv] = self.jump_floor;
        let (tol, base) = (self.thrust_tol, self.thrust_base);
        [self.kos, self.horizon, self.blind_max, self.nis_max, self.sigmas, self.sigma_frac, jx, jv, tol, base]
    }

    /// The counts, in the order of [`COUNT_NAMES`].
    pub fn counts(&self) -> [usize; 3] {
        [self.nis_count, self.rad_count, self.thrust_count]
    }

    /// The settings from the reals in the order of [`REAL_NAMES`] and the counts in that of [`COUNT_NAMES`].
    pub fn from_reals(
        [kos, horizon, blind_max, nis_max, sigmas, sigma_frac, jx, jv, thrust_tol, thrust_base]: [f64; 10],
        [nis_count, rad_count, thrust_count]: [usize; 3],
    ) -> Self {
        Self {
            kos,
            horizon,
            blind_max,
            nis_max,
            nis_count,
            rad_count,
            sigmas,
            sigma_frac,
            jump_floor: [jx, jv],
            thrust_tol,
            thrust_count,
            thrust_base,
        }
    }

    /// Checks the settings; the error names the parameter.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        for ((name, unit), v) in REAL_NAMES.iter().zip(self.reals()) {
            let positive = !matches!(*name, "monitor.kos" | "monitor.jump_x" | "monitor.jump_xdot");
            let ok = v.is_finite() && if positive { v > 0.0 } else { v >= 0.0 };
            if !ok {
                let rule = if positive { "must be finite and > 0" } else { "must be finite and ≥ 0" };
                return Err(if unit.is_empty() {
                    GuidanceError::parameter(*name, v, rule)
                } else {
                    GuidanceError::parameter_in(*name, v, unit, rule)
                });
            }
        }
        for (name, n) in COUNT_NAMES.into_iter().zip(self.counts()) {
            if n == 0 {
                return Err(GuidanceError::parameter(name, n, "must be ≥ 1"));
            }
        }
        Ok(())
    }
}

/// The vision filter's last update as the guidance sees it (VisionNavigation outputs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VisionHealth {
    /// `markers.used`, `markers.gated` of the last update.
    pub used: i32,
    pub gated: i32,
    /// `nis` and `nis.dof` of the last update.
    pub nis: f64,
    pub nis_dof: i32,
    /// `update.t`: time of the last filter step with a measurement (−1 before the first), s.
    pub update_t: f64,
}

impl VisionHealth {
    /// The update saw the target: it used markers and the χ² gate rejected fewer than it used (a chaser off its
    /// estimate has most markers gated, the rest pulling the estimate little).
    pub fn sees(&self) -> bool {
        self.used > 0 && self.gated < self.used
    }
}

/// The radiometric filter's last step as the guidance sees it (RadiometricNavigation outputs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RadioHealth {
    /// `nis` and `nis.dof` of the measurements used in the last step.
    pub nis: f64,
    pub nis_dof: i32,
    /// `meas.rejected`: measurements rejected in the last step.
    pub rejected: i32,
}

impl RadioHealth {
    /// The step had measurements (used or rejected).
    fn measured(&self) -> bool {
        self.nis_dof > 0 || self.rejected > 0
    }

    /// The step's measurements are not consistent with the estimate.
    fn inconsistent(&self, nis_max: f64) -> bool {
        self.rejected > 0 || (self.nis_dof > 0 && self.nis / self.nis_dof as f64 > nis_max)
    }
}

/// The chaser accelerometer's last sample as the guidance sees it (AttitudeSensors `imu.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImuSample {
    /// Measured specific force, mean over the interval (t − dt, t], chaser body axes, m/s².
    pub f: Vector3<f64>,
    /// The estimated chaser attitude q_IB at `t` (AttitudeSensors `chaser.q_est`), which turns the commanded
    /// acceleration (MCI) into body axes.
    pub q: UnitQuaternion<f64>,
    /// End and length of the interval, s.
    pub t: f64,
    pub dt: f64,
}

/// What the navigation says about the estimate the guidance plans from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Health {
    /// Navigation source of the estimate (the jump check restarts when it changes): 1 vision, 2 radiometric.
    pub source: i32,
    /// The vision filter's last update, once it has run (with either source).
    pub vision: Option<VisionHealth>,
    /// The radiometric filter's last step, when the radiometric estimate is planned from.
    pub radio: Option<RadioHealth>,
    /// 1σ of the estimate (position √trace P_xx is what [`Check::Covariance`] reads; NaN: not known).
    pub sigma: Sigma,
    /// The accelerometer's last sample, when its inputs are connected ([`Check::Thrust`]).
    pub imu: Option<ImuSample>,
    /// The vision filter's thrust scale factor and its bound, when the guidance corrects its command by it
    /// ([`Check::Scale`]).
    pub thrust_scale: Option<ThrustScale>,
}

/// The thrust scale factor k̂ the vision filter estimates (the plant executes (1 + k) `u.a`) and the bound
/// `thrust.scale_max` beyond which it is a thruster fault, not a calibration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ThrustScale {
    pub k: f64,
    pub max: f64,
}

impl Health {
    /// No navigation health known: only the trajectory checks apply (the truth-fed loops of the tests).
    pub const UNKNOWN: Health =
        Health { source: 0, vision: None, radio: None, sigma: Sigma::UNKNOWN, imu: None, thrust_scale: None };
}

/// A monitor check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Check {
    Predicted,
    Blind,
    Nis,
    Ranging,
    Covariance,
    Jump,
    Thrust,
    Scale,
}

impl Check {
    pub fn name(self) -> &'static str {
        match self {
            Self::Predicted => "predicted FAS entry speed",
            Self::Blind => "markers not seen",
            Self::Nis => "NIS persistently high",
            Self::Ranging => "radiometric measurements inconsistent",
            Self::Covariance => "covariance over its bound",
            Self::Jump => "estimate inconsistent with the known controls",
            Self::Thrust => "measured acceleration off the commanded one",
            Self::Scale => "thrust scale factor beyond its bound",
        }
    }

    /// The check is on the estimate's trustworthiness (not on the trajectory or the actuators: a thrust fault
    /// leaves the estimate the CAM flies on as good as it was).
    pub fn is_trust(self) -> bool {
        !matches!(self, Self::Predicted | Self::Thrust | Self::Scale)
    }
}

/// A tripped check with its criterion values.
#[derive(Debug, Clone, PartialEq)]
pub struct Trip {
    pub check: Check,
    pub detail: String,
}

/// The last estimate seen, for [`Check::Jump`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Last {
    t: f64,
    source: i32,
    x: Vector3<f64>,
    xdot: Vector3<f64>,
    /// 1σ of that estimate (position, velocity).
    sigma: [f64; 2],
}

/// The accelerometer residuals of [`Check::Thrust`]: the window of the last usable steps and the baseline of the
/// earlier ones, each as (∫ r dt, ∫ dt).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Residuals {
    window: VecDeque<(Vector3<f64>, f64)>,
    base: (Vector3<f64>, f64),
    /// The guidance's impulse counter held over the last armed step.
    impulses: Option<i32>,
}

impl Residuals {
    /// Adds the residual `r` of a usable step of length `dt`; the oldest leaves the window of `count` steps for
    /// the baseline.
    fn push(&mut self, r: Vector3<f64>, dt: f64, count: usize) {
        self.window.push_back((r * dt, dt));
        while self.window.len() > count {
            let (dv, dt) = self.window.pop_front().expect("not empty");
            self.base = (self.base.0 + dv, self.base.1 + dt);
        }
    }

    /// The window mean minus the baseline mean, m/s², once the window holds `count` steps and the baseline
    /// `base_min` s.
    fn offset(&self, count: usize, base_min: f64) -> Option<Vector3<f64>> {
        let (dv, dt) = self.window.iter().fold((Vector3::zeros(), 0.0), |(v, t), (dv, dt)| (v + dv, t + dt));
        (self.window.len() == count && self.base.1 >= base_min && self.base.1 > 0.0)
            .then(|| dv / dt - self.base.0 / self.base.1)
    }
}

/// The monitor's memory of the armed steps (restarted when it disarms and after a CAM).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct History {
    last: Option<Last>,
    /// Time of the last vision update that saw the target (or of the first armed step), s.
    seen: Option<f64>,
    /// Consecutive vision updates with NIS/dof > `nis_max`, and the time of the last one counted.
    nis_high: usize,
    nis_t: f64,
    /// Consecutive radiometric steps with measurements inconsistent with the estimate.
    rad_bad: usize,
    thrust: Residuals,
}

/// The monitor (part of the guidance state): its history, whether it is armed, and its trips.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Monitor {
    history: History,
    /// Armed at the last step (logged when it arms and disarms).
    pub armed: bool,
    /// Checks tripped so far, and the last one.
    pub trips: usize,
    pub tripped: Option<Check>,
    /// The vision filter has seen the target at an armed step ([`VisionHealth::sees`]); [`Check::Blind`] applies
    /// from then on. Kept over [`Monitor::reset`].
    pub acquired: bool,
}

/// The estimate at `t`, the acceleration `a` commanded over the step that led to it (MCI) and the guidance's
/// impulse counter `impulses` held over that step.
#[derive(Debug, Clone, Copy)]
pub struct Step<'a> {
    pub t: f64,
    pub x: &'a Vector3<f64>,
    pub xdot: &'a Vector3<f64>,
    pub a: Vector3<f64>,
    pub impulses: i32,
    pub health: &'a Health,
}

impl Monitor {
    /// Forgets the history (after a CAM, and whenever the monitor is disarmed).
    pub fn reset(&mut self) {
        self.history = History::default();
    }

    /// The checks that apply with `health` (besides the guidance's own speed and corridor rules).
    pub fn applies(health: &Health) -> Vec<Check> {
        let mut c = vec![Check::Predicted];
        if health.source != 0 {
            c.extend([Check::Covariance, Check::Jump]);
        }
        if health.vision.is_some() {
            c.extend([Check::Blind, Check::Nis]);
        }
        if health.radio.is_some() {
            c.push(Check::Ranging);
        }
        if health.imu.is_some() {
            c.push(Check::Thrust);
        }
        if health.thrust_scale.is_some() {
            c.push(Check::Scale);
        }
        c
    }

    /// Whether the monitor applies at estimated range `range`.
    pub fn arms(cfg: &MonitorConfig, range: f64) -> bool {
        range < cfg.kos
    }

    /// Applies the checks at one armed step; the first tripped one, with its values. `fas`, `corridor` and the
    /// speed limit `v_limit` (cam_factor · v_max) are the guidance's.
    pub fn check(&mut self, cfg: &MonitorConfig, fas: f64, corridor: f64, v_limit: f64, s: &Step) -> Option<Trip> {
        self.acquired |= s.health.vision.is_some_and(|v| v.sees());
        let trip = self.history.check(cfg, fas, corridor, v_limit, self.acquired, s);
        if let Some(t) = &trip {
            self.trips += 1;
            self.tripped = Some(t.check);
        }
        trip
    }
}

impl History {
    /// `acquired`: [`Monitor::acquired`].
    fn check(
        &mut self,
        cfg: &MonitorConfig,
        fas: f64,
        corridor: f64,
        v_limit: f64,
        acquired: bool,
        s: &Step,
    ) -> Option<Trip> {
        let range = s.x.norm();
        let thrust = self.thrust(cfg, self.last.map(|l| l.t), s);
        let sigma = s.health.sigma;
        let last = self.last.replace(Last {
            t: s.t,
            source: s.health.source,
            x: *s.x,
            xdot: *s.xdot,
            sigma: [sigma.pos, sigma.vel],
        });
        let seen = *self.seen.get_or_insert(s.t);
        // Predicted: the velocity held for `horizon` s; closest approach to the target within it.
        let tc = (-s.x.dot(s.xdot) / s.xdot.norm_squared().max(f64::MIN_POSITIVE)).clamp(0.0, cfg.horizon);
        let closest = (s.x + s.xdot * tc).norm();
        let speed = s.xdot.norm();
        if range > fas && closest < fas && speed > v_limit {
            return Some(Trip {
                check: Check::Predicted,
                detail: format!(
                    "range {range:.3} m, relative speed {speed:.4} m/s > {v_limit} m/s held for {tc:.1} s reaches \
                     {closest:.3} m < fas = {fas} m (monitor.horizon = {} s)",
                    cfg.horizon
                ),
            });
        }
        // Covariance: the 1σ position against the room the estimate has.
        let room = (cfg.sigma_frac * range).max(corridor);
        if s.health.source != 0 && !(cfg.sigmas * sigma.pos <= room) {
            return Some(Trip {
                check: Check::Covariance,
                detail: format!(
                    "{}σ position = {:.4} m > {room:.3} m (monitor.sigma_frac = {} of the range {range:.3} m, at \
                     least the corridor {corridor} m)",
                    cfg.sigmas,
                    cfg.sigmas * sigma.pos,
                    cfg.sigma_frac
                ),
            });
        }
        if let Some(v) = s.health.vision {
            let seen = if v.sees() { seen.max(v.update_t) } else { seen };
            self.seen = Some(seen);
            if acquired && s.t - seen > cfg.blind_max {
                return Some(Trip {
                    check: Check::Blind,
                    detail: format!(
                        "no update with markers used and fewer gated for {:.1} s > monitor.blind_max = {} s (last \
                         update: {} used, {} gated by the χ² test)",
                        s.t - seen,
                        cfg.blind_max,
                        v.used,
                        v.gated
                    ),
                });
            }
            if v.update_t > self.nis_t && v.nis_dof > 0 {
                self.nis_t = v.update_t;
                let per_dof = v.nis / v.nis_dof as f64;
                self.nis_high = if per_dof > cfg.nis_max { self.nis_high + 1 } else { 0 };
                if self.nis_high >= cfg.nis_count {
                    return Some(Trip {
                        check: Check::Nis,
                        detail: format!(
                            "NIS/dof > monitor.nis_max = {} in {} consecutive updates (last {per_dof:.3}, nis {:.3} \
                             on {} dof)",
                            cfg.nis_max, self.nis_high, v.nis, v.nis_dof
                        ),
                    });
                }
            }
        }
        if let Some(r) = s.health.radio.filter(RadioHealth::measured) {
            self.rad_bad = if r.inconsistent(cfg.nis_max) { self.rad_bad + 1 } else { 0 };
            if self.rad_bad >= cfg.rad_count {
                return Some(Trip {
                    check: Check::Ranging,
                    detail: format!(
                        "radiometric measurements rejected or NIS/dof > monitor.nis_max = {} in {} consecutive steps \
                         (last: {} rejected, nis {:.3} on {} dof)",
                        cfg.nis_max, self.rad_bad, r.rejected, r.nis, r.nis_dof
                    ),
                });
            }
        }
        if thrust.is_some() {
            return thrust;
        }
        if let Some(ThrustScale { k, max }) = s.health.thrust_scale.filter(|s| !(s.k.abs() <= s.max)) {
            return Some(Trip {
                check: Check::Scale,
                detail: format!(
                    "the vision filter's thrust scale factor {k:.4} (the plant executes (1 + k) u.a) is beyond \
                     thrust.scale_max = ±{max}: the thrusters are far off their command"
                ),
            });
        }
        let last = last.filter(|l| l.source == s.health.source && s.health.source != 0 && s.t > l.t)?;
        let dt = s.t - last.t;
        let x_pred = last.x + last.xdot * dt + s.a * (0.5 * dt * dt);
        let v_pred = last.xdot + s.a * dt;
        let (ex, ev) = ((s.x - x_pred).norm(), (s.xdot - v_pred).norm());
        let (sp, sv) = (sigma.pos.max(last.sigma[0]), sigma.vel.max(last.sigma[1]));
        let (bx, bv) = (cfg.sigmas * sp + cfg.jump_floor[0], cfg.sigmas * sv + cfg.jump_floor[1]);
        (!(ex <= bx && ev <= bv)).then(|| Trip {
            check: Check::Jump,
            detail: format!(
                "over {dt} s the estimate moved {ex:.4} m, {ev:.5} m/s off the propagation with the known controls; \
                 bounds {bx:.4} m, {bv:.5} m/s ({}σ + monitor.jump_x/_xdot)",
                cfg.sigmas
            ),
        })
    }

    /// [`Check::Thrust`] at step `s`, the last armed step at `last_t`: adds the step's residual when it is usable,
    /// then compares the window with the baseline.
    fn thrust(&mut self, cfg: &MonitorConfig, last_t: Option<f64>, s: &Step) -> Option<Trip> {
        let impulse = self.thrust.impulses.replace(s.impulses) != Some(s.impulses);
        let imu = s.health.imu?;
        let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs());
        let interval = last_t.is_some_and(|t0| same(imu.t, s.t) && same(imu.t - imu.dt, t0));
        if impulse || !interval {
            return None;
        }
        let commanded = imu.q.inverse() * s.a;
        self.thrust.push(imu.f - commanded, imu.dt, cfg.thrust_count);
        let d = self.thrust.offset(cfg.thrust_count, cfg.thrust_base)?;
        (!(d.norm() <= cfg.thrust_tol)).then(|| Trip {
            check: Check::Thrust,
            detail: format!(
                "measured minus commanded acceleration, mean over the last {} steps, is {:.3e} m/s² off its \
                 baseline over {:.0} s (offset [{:.3e}, {:.3e}, {:.3e}] m/s²; last step: measured [{:.3e}, \
                 {:.3e}, {:.3e}], commanded [{:.3e}, {:.3e}, {:.3e}] m/s²; chaser axes) > monitor.thrust_tol = {} \
                 m/s²",
                cfg.thrust_count,
                d.norm(),
                self.thrust.base.1,
                d[0],
                d[1],
                d[2],
                imu.f[0],
                imu.f[1],
                imu.f[2],
                commanded[0],
                commanded[1],
                commanded[2],
                cfg.thrust_tol
            ),
        })
    }
}
