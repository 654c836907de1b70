//! Safety after a collision-avoidance manoeuvre and before contact (paper §5.1.3: the FAS and its 10 cm/s limit
//! exist "so that a CAM can be performed in time if any failure occurs"; fmus/guidance/readme.md §Safe hold and
//! retry, §Docking gate).
//!
//! - [`RetryConfig`]: after a CAM the guidance retreats to a safe hold point on the docking axis outside the FAS,
//!   holds it, and starts the final translation again when the estimate is precise and the retry budget
//!   (attempts, ΔV spent since the first CAM) allows it ([`RetryConfig::decide`]).
//! - [`DockGate`]: inside a distance from the port, the estimate's 1σ must meet the docking tolerances with a
//!   margin of `sigmas` σ, or the guidance backs off ([`DockGate::check`]).

use crate::error::GuidanceError;
use cislunar::docking::FAS_RADIUS;
use serde::{Deserialize, Serialize};

/// The safe hold point and the retry budget (FMU parameters `retry.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RetryConfig {
    /// Port-to-port distance of the safe hold point along the docking axis, m (default the FAS radius: HP3).
    pub dist: f64,
    /// Time of flight of the retreat from the CAM to the safe hold point, s (at least; [`Self::retreat_tof`]).
    pub tof: f64,
    /// Mean speed bound of a retreat, m/s: its time of flight is at least the port-distance change it makes
    /// over this ([`Self::retreat_tof`]).
    pub speed: f64,
    /// Final-translation attempts allowed after the first one.
    pub max: usize,
    /// ΔV (impulses and ∫|a| dt) that may be spent from the first CAM on before a retry is refused, m/s.
    pub dv_max: f64,
    /// The retreat and the safe hold coast (no thrust) while the velocity 1σ of the estimate (√trace P_ẋẋ) is
    /// above this, m/s: a navigation recovering from a gate lock-out is not flown on (readme §Safe hold and retry).
    pub sigma_v: f64,
}

impl Default for RetryConfig {
    fn default() -> Self {
        Self { dist: FAS_RADIUS, tof: 1800.0, speed: 0.2, max: 2, dv_max: 1.0, sigma_v: 0.01 }
    }
}

/// What to do at a step of the safe hold.
#[derive(Debug, Clone, PartialEq)]
pub enum Decision {
    /// Start the final translation again; the text gives the criterion values.
    Retry(String),
    /// Keep holding until the estimate is precise.
    Wait,
    /// Keep holding for good; the text says which budget is spent.
    Never(String),
}

impl RetryConfig {
    /// Checks the settings against the FAS radius `fas`; the error names the parameter.
    pub fn validate(&self, fas: f64) -> Result<(), GuidanceError> {
        if !(self.dist >= fas && self.dist.is_finite()) {
            return Err(GuidanceError::parameter_in(
                "retry.dist",
                self.dist,
                "m",
                format!("must be finite and ≥ fas = {fas} m (the safe hold is outside the FAS)"),
            ));
        }
        if !(self.tof > 0.0 && self.tof.is_finite()) {
            return Err(GuidanceError::parameter_in("retry.tof", self.tof, "s", "must be finite and > 0"));
        }
        if !(self.speed > 0.0 && self.speed.is_finite()) {
            return Err(GuidanceError::parameter_in("retry.speed", self.speed, "m/s", "must be finite and > 0"));
        }
        if !(self.dv_max >= 0.0 && self.dv_max.is_finite()) {
            return Err(GuidanceError::parameter_in("retry.dv_max", self.dv_max, "m/s", "must be finite and ≥ 0"));
        }
        if !(self.sigma_v > 0.0 && self.sigma_v.is_finite()) {
            return Err(GuidanceError::parameter_in("retry.sigma_v", self.sigma_v, "m/s", "must be finite and > 0"));
        }
        Ok(())
    }

    /// The time of flight of a retreat that starts at port distance `port_dist` (m): `retry.tof`, or longer when
    /// the distance to the hold point divided by `retry.speed` is (a CAM in the closing, or the end of a coast that
    /// left the chaser far out: a fixed TOF would fly back at up to 0.5 m/s from 1.5 km, as in the overburn case
    /// of `harness campaign faults`). The port-distance change is a lower bound of the path.
    pub fn retreat_tof(&self, port_dist: f64) -> f64 {
        self.tof.max((port_dist - self.dist).abs() / self.speed)
    }

    /// Whether the retreat and the safe hold coast on an estimate of velocity 1σ `sigma_v` (m/s): above
    /// `retry.sigma_v`. An unknown 1σ (NaN: a source without a covariance) does not coast.
    pub fn coasts(&self, sigma_v: f64) -> bool {
        sigma_v > self.sigma_v
    }

    /// The decision at a step of the safe hold after `attempts` retries, with `spent` m/s of ΔV commanded since
    /// the first CAM, whether the estimate is `precise`, and whether the sequence has a final translation to
    /// retry. The budget is checked first, so that a spent budget is reported even while the estimate is poor.
    pub fn decide(&self, attempts: usize, spent: f64, precise: bool, has_final: bool) -> Decision {
        if !has_final {
            return Decision::Never("phase.sequence has no final translation (3) to retry".into());
        }
        if attempts >= self.max {
            return Decision::Never(format!("{attempts} of retry.max = {} retries made", self.max));
        }
        if !(spent < self.dv_max) {
            return Decision::Never(format!(
                "ΔV since the first CAM {spent:.4} m/s ≥ retry.dv_max = {} m/s",
                self.dv_max
            ));
        }
        if !precise {
            return Decision::Wait;
        }
        Decision::Retry(format!(
            "precise estimate; retry {} of retry.max = {}; ΔV since the first CAM {spent:.4} m/s, {:.4} m/s left of \
             retry.dv_max",
            attempts + 1,
            self.max,
            self.dv_max - spent
        ))
    }
}

/// The recovery after a CAM (FMU state): the retreat to the safe hold point (phase 5), then the hold (phase 9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Recovery {
    /// Time of the CAM.
    pub cam_t: f64,
    /// Start of the retreat, which arrives at `retreat_t0 + retreat_tof`: the CAM, or the end of a coast (the
    /// retreat then starts again from where the coast left the chaser), with [`RetryConfig::retreat_tof`] then.
    pub retreat_t0: f64,
    pub retreat_tof: f64,
    /// The retreat is over: holding the safe hold point.
    pub holding: bool,
    /// No retry will be made ([`Decision::Never`], logged once).
    pub exhausted: bool,
    /// Coasting while the estimate is not precise enough to fly on ([`RetryConfig::coasts`], logged per change).
    pub coasting: bool,
}

/// 1σ of the relative estimate: position √trace P_xx (m), velocity √trace P_ẋẋ (m/s), attitude √trace P_θθ (rad).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Sigma {
    pub pos: f64,
    pub vel: f64,
    pub att: f64,
}

impl Sigma {
    /// An exact estimate (the truth-fed closed loops of the tests).
    pub const EXACT: Sigma = Sigma { pos: 0.0, vel: 0.0, att: 0.0 };
    /// No covariance known (NaN): fails every [`DockGate::check`].
    pub const UNKNOWN: Sigma = Sigma { pos: f64::NAN, vel: f64::NAN, att: f64::NAN };
}

/// The docking gate (FMU parameters `dock.gate`, `dock.sigmas`, `dock.tol_*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DockGate {
    /// Estimated port-to-port distance inside which the check applies, m (0: never).
    pub dist: f64,
    /// The estimate must meet each tolerance with `sigmas` σ.
    pub sigmas: f64,
    /// Docking tolerances: port position m, port velocity m/s, attitude rad (issue 5: 5 cm, 1 cm/s, 0.5°).
    pub tol: [f64; 3],
}

impl Default for DockGate {
    fn default() -> Self {
        Self { dist: 5.0, sigmas: 3.0, tol: [0.05, 0.01, 0.5f64.to_radians()] }
    }
}

/// Parameter names of [`DockGate::tol`].
const TOL_NAMES: [(&str, &str); 3] = [("dock.tol_pos", "m"), ("dock.tol_vel", "m/s"), ("dock.tol_att", "rad")];

impl DockGate {
    /// Checks the settings; the error names the parameter.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        if !(self.dist >= 0.0 && self.dist.is_finite()) {
            return Err(GuidanceError::parameter_in("dock.gate", self.dist, "m", "must be finite and ≥ 0"));
        }
        if !(self.sigmas > 0.0 && self.sigmas.is_finite()) {
            return Err(GuidanceError::parameter("dock.sigmas", self.sigmas, "must be finite and > 0"));
        }
        for ((name, unit), v) in TOL_NAMES.iter().zip(self.tol) {
            if !(v > 0.0 && v.is_finite()) {
                return Err(GuidanceError::parameter_in(*name, v, unit, "must be finite and > 0"));
            }
        }
        Ok(())
    }

    /// At the estimated port-to-port distance `distance` (m) with the estimate's 1σ `sigma`: `None` outside the
    /// gate or when `sigmas`·σ is within every tolerance, else which criterion fails, with the values.
    pub fn check(&self, distance: f64, sigma: &Sigma) -> Option<String> {
        if !(distance < self.dist) {
            return None;
        }
        let failed: Vec<String> = TOL_NAMES
            .iter()
            .zip([sigma.pos, sigma.vel, sigma.att])
            .zip(self.tol)
            .filter(|((_, s), tol)| !(self.sigmas * s <= *tol))
            .map(|(((name, unit), s), tol)| {
                format!("{}σ = {:.4e} {unit} > {name} = {tol} {unit}", self.sigmas, self.sigmas * s)
            })
            .collect();
        (!failed.is_empty()).then(|| {
            format!(
                "estimated port distance {distance:.3} m < dock.gate = {} m and the estimate cannot meet the docking \
                 tolerance: {}",
                self.dist,
                failed.join(", ")
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gate_applies_inside_its_distance_and_names_each_failed_criterion() {
        let gate = DockGate::default();
        let poor = Sigma { pos: 0.02, vel: 1e-4, att: 0.2f64.to_radians() };
        // Outside the gate nothing is checked, even an unknown covariance.
        assert_eq!(gate.check(5.0, &Sigma::UNKNOWN), None);
        // 3σ = 6 cm > 5 cm and 3σ = 0.6° > 0.5°; the velocity (3e-4 m/s) is within 1 cm/s.
        let why = gate.check(4.9, &poor).expect("fails");
        assert!(why.contains("3σ = 6.0000e-2 m > dock.tol_pos = 0.05 m"), "{why}");
        assert!(why.contains("dock.tol_att") && !why.contains("dock.tol_vel"), "{why}");
        // Exactly at the tolerance passes; NaN (no covariance) fails all three.
        let edge = Sigma { pos: 0.05 / 3.0, vel: 0.01 / 3.0, att: 0.5f64.to_radians() / 3.0 };
        assert_eq!(DockGate { sigmas: 3.0, ..gate }.check(1.0, &Sigma { pos: edge.pos * 0.999, ..edge }), None);
        let why = gate.check(0.0, &Sigma::UNKNOWN).expect("fails");
        assert_eq!(why.matches("NaN").count(), 3, "{why}");
        assert_eq!(DockGate { dist: 0.0, ..gate }.check(0.0, &Sigma::UNKNOWN), None, "dock.gate 0 disables it");
    }

    #[test]
    fn a_retry_needs_a_final_translation_attempts_and_dv_left_then_a_precise_estimate() {
        let r = RetryConfig { max: 2, dv_max: 1.0, ..RetryConfig::default() };
        assert_eq!(r.decide(0, 0.5, false, true), Decision::Wait);
        assert!(matches!(r.decide(1, 0.5, true, true), Decision::Retry(w) if w.contains("retry 2 of retry.max = 2")));
        // The budget is reported spent whatever the estimate.
        for precise in [false, true] {
            assert!(matches!(r.decide(2, 0.5, precise, true), Decision::Never(w) if w.contains("2 of retry.max = 2")));
            assert!(matches!(r.decide(0, 1.0, precise, true), Decision::Never(w) if w.contains("≥ retry.dv_max")));
            assert!(matches!(r.decide(0, f64::NAN, precise, true), Decision::Never(_)));
            assert!(matches!(r.decide(0, 0.0, precise, false), Decision::Never(w) if w.contains("no final")));
        }
    }

    #[test]
    fn the_recovery_coasts_above_its_velocity_sigma_only() {
        let r = RetryConfig::default();
        assert!(r.coasts(r.sigma_v * 1.01) && !r.coasts(r.sigma_v) && !r.coasts(0.0));
        // A source without a covariance (NaN) is flown on, as before the rule.
        assert!(!r.coasts(f64::NAN));
    }

    /// A retreat from inside the FAS keeps `retry.tof` (the hold point is at most the FAS radius away); one from
    /// 1.7 km (the overburn case's coast) takes 1500 m / `retry.speed` = 7500 s, a mean 0.2 m/s, not 0.83 m/s.
    #[test]
    fn a_far_retreat_is_flown_at_most_at_its_mean_speed() {
        let r = RetryConfig::default();
        for d in [0.0, 50.0, 200.0, 360.0] {
            assert_eq!(r.retreat_tof(d), r.tof, "port distance {d} m");
        }
        assert_eq!(r.retreat_tof(1700.0), 1500.0 / r.speed);
        assert!((1700.0 - r.dist) / r.retreat_tof(1700.0) <= r.speed);
    }

    #[test]
    fn bad_settings_are_refused_by_name() {
        let e = RetryConfig { dist: 150.0, ..RetryConfig::default() }.validate(200.0).unwrap_err().to_string();
        assert!(e.contains("retry.dist") && e.contains("outside the FAS"), "{e}");
        assert!(RetryConfig { tof: 0.0, ..RetryConfig::default() }.validate(200.0).is_err());
        assert!(RetryConfig { dv_max: f64::INFINITY, ..RetryConfig::default() }.validate(200.0).is_err());
        let e = RetryConfig { sigma_v: 0.0, ..RetryConfig::default() }.validate(200.0).unwrap_err().to_string();
        assert!(e.contains("retry.sigma_v"), "{e}");
        let e = RetryConfig { speed: 0.0, ..RetryConfig::default() }.validate(200.0).unwrap_err().to_string();
        assert!(e.contains("retry.speed"), "{e}");
        let e = DockGate { tol: [0.05, -1.0, 0.01], ..DockGate::default() }.validate().unwrap_err().to_string();
        assert!(e.contains("dock.tol_vel"), "{e}");
        assert!(DockGate { sigmas: 0.0, ..DockGate::default() }.validate().is_err());
        assert!(DockGate { dist: f64::NAN, ..DockGate::default() }.validate().is_err());
    }
}
