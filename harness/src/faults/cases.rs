//! The fault matrix of `harness campaign faults` (issue 12 acceptance 2): fault kind × fault time × severity
//! over the whole mission. A fault time is a mission event found on the nominal run's truth ([`Trigger`]), so
//! the matrix follows the mission wherever its design puts the phases.

use super::system::FaultPath;
use crate::mission::record::Sample;
use nalgebra::Vector3;

/// FaultInjection kind codes (fmus/faults/readme.md §Fault kinds).
pub mod kind {
    pub const MISSED_BURN: i32 = 1;
    pub const BURN_MAGNITUDE: i32 = 2;
    pub const STUCK_ON: i32 = 4;
    pub const STUCK_OFF: i32 = 5;
    pub const CAMERA_DROPOUT: i32 = 6;
    pub const MARKER_OUTLIERS: i32 = 8;
}

/// Guidance phase ids (harness::mission::judge::PHASES).
const CLOSE_RANGE: i32 = 4;
const CLOSING: i32 = 2;
const FINAL_TRANSLATION: i32 = 3;

/// The first communication point at which a fault acts, found on the nominal run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Trigger {
    /// t = 0: an initial condition, flown from the start (no branch).
    Start,
    /// The HP2 arrival: the point at which the guidance switches from the close range to the closing and
    /// commands the braking impulse.
    Hp2Arrival,
    /// `after` seconds into the first sample of guidance phase `phase`.
    IntoPhase { phase: i32, after: f64 },
    /// The first point in phase `phase` with a true port-to-port distance below `m` metres.
    PortRangeBelow { phase: i32, m: f64 },
}

impl Trigger {
    /// Index of the sample at which the fault acts first, on the nominal `samples` (every communication point).
    pub fn find(self, samples: &[Sample]) -> Option<usize> {
        match self {
            Trigger::Start => Some(0),
            Trigger::Hp2Arrival => {
                (1..samples.len()).find(|&k| samples[k - 1].phase == CLOSE_RANGE && samples[k].phase == CLOSING)
            }
            Trigger::IntoPhase { phase, after } => {
                let k0 = samples.iter().position(|s| s.phase == phase)?;
                (k0..samples.len()).find(|&k| samples[k].phase == phase && samples[k].t - samples[k0].t >= after)
            }
            Trigger::PortRangeBelow { phase, m } => samples.iter().position(|s| s.phase == phase && s.port[0] < m),
        }
    }

    pub fn label(self) -> String {
        match self {
            Trigger::Start => "t = 0".into(),
            Trigger::Hp2Arrival => "HP2 arrival".into(),
            Trigger::IntoPhase { phase, after } => {
                format!("{} + {after} s", crate::mission::judge::phase_name(phase))
            }
            Trigger::PortRangeBelow { m, .. } => format!("final translation at {m} m"),
        }
    }
}

/// The direction of a directional fault (`fault[1].axis`), MCI.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum Axis {
    /// Unused by the kind.
    None,
    /// From the chaser towards the target's centre at the trigger point (truth).
    TowardsTarget,
}

impl Axis {
    pub fn at(self, s: &Sample) -> [f64; 3] {
        match self {
            Axis::None => [0.0; 3],
            Axis::TowardsTarget => {
                let d = Vector3::from(s.r_target) - Vector3::from(s.r_chaser);
                (d / d.norm()).into()
            }
        }
    }
}

/// What a case changes.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum Inject {
    /// A fault in slot 1 of the path's FaultInjection instance: kind, window length (s), `magnitude` (kind
    /// units: m/s², px, relative error), direction, `select` (fraction of markers).
    Fault { path: FaultPath, kind: i32, duration: f64, magnitude: f64, axis: Axis, select: f64 },
    /// The chaser's initial body rate, rad/s about each body axis (CislunarDynamics `chaser.att_init` = 1, attitude
    /// `chaser.q0` aligned with the target's, `chaser.w0`).
    InitialRate(f64),
}

/// One row of the matrix: what is injected, when, and how severe.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Case {
    /// Short unique id, e.g. `stuck_on_final_2e-3`.
    pub id: String,
    /// What the row is, for the report.
    pub what: &'static str,
    pub trigger: Trigger,
    pub inject: Inject,
    /// The severity in words, e.g. "2e-3 m/s² for 60 s".
    pub severity: String,
}

impl Case {
    /// Whether the chaser has any thrust at the end of the case: all but thrusters dead to the end.
    pub fn thrust_left(&self) -> bool {
        !matches!(self.inject, Inject::Fault { kind: kind::STUCK_OFF, duration, .. } if duration >= FOREVER)
    }
}

/// Until the end of the mission (longer than any mission), s.
const FOREVER: f64 = 1e7;

/// The matrix (issue 12 acceptance 2): each fault kind at its fault times and severities.
pub fn matrix() -> Vec<Case> {
    let mut cases = Vec::new();
    let mut fault =
        |id: String, what, trigger, (path, kind): (FaultPath, i32), duration, magnitude, axis, select, severity| {
            let inject = Inject::Fault { path, kind, duration, magnitude, axis, select };
            cases.push(Case { id, what, trigger, inject, severity })
        };
    use FaultPath::{Actuator, Camera};
    // Missed HP2 braking burn: the impulse commanded at the HP2 arrival is not applied (paper Fig. 8).
    let missed = (Actuator, kind::MISSED_BURN);
    fault(
        "missed_hp2_braking".into(),
        "missed HP2 braking burn",
        Trigger::Hp2Arrival,
        missed,
        1.0,
        0.0,
        Axis::None,
        1.0,
        "the arrival impulse".into(),
    );
    // Thrusters dead (the commanded acceleration never reaches the plant) in the final translation.
    for (dur, id, sev) in [(FOREVER, "end", "dead to the end"), (300.0, "300s", "dead for 300 s")] {
        let trigger = Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: 600.0 };
        let what = "thrusters dead in the final translation";
        let sev = format!("{sev}, from 600 s into the phase");
        fault(
            format!("thrusters_dead_final_{id}"),
            what,
            trigger,
            (Actuator, kind::STUCK_OFF),
            dur,
            0.0,
            Axis::None,
            1.0,
            sev,
        );
    }
    // A thruster stuck on towards the target, in the closing and in the final translation, 60 s.
    for (phase_id, trigger) in [
        ("closing", Trigger::IntoPhase { phase: CLOSING, after: 1800.0 }),
        ("final", Trigger::PortRangeBelow { phase: FINAL_TRANSLATION, m: 100.0 }),
    ] {
        for a in [1e-3, 2e-3] {
            let (what, sev) = ("thruster stuck on towards the target", format!("{a:e} m/s² for 60 s"));
            let stuck = (Actuator, kind::STUCK_ON);
            fault(format!("stuck_on_{phase_id}_{a:e}"), what, trigger, stuck, 60.0, a, Axis::TowardsTarget, 1.0, sev);
        }
    }
    // A camera dropout at 50 m, 60 s (the acceptance's) and 300 s.
    for dur in [60.0, 300.0] {
        let trigger = Trigger::PortRangeBelow { phase: FINAL_TRANSLATION, m: 50.0 };
        let dropout = (Camera, kind::CAMERA_DROPOUT);
        fault(
            format!("camera_dropout_50m_{dur}s"),
            "camera dropout",
            trigger,
            dropout,
            dur,
            0.0,
            Axis::None,
            1.0,
            format!("{dur} s"),
        );
    }
    // 20 % of the markers outliers, over the final translation.
    for px in [10.0, 50.0] {
        let trigger = Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: 0.0 };
        let outliers = (Camera, kind::MARKER_OUTLIERS);
        let sev = format!("{px} px shift, to the end");
        fault(
            format!("marker_outliers_20pc_{px}px"),
            "20 % marker outliers",
            trigger,
            outliers,
            FOREVER,
            px,
            Axis::None,
            0.2,
            sev,
        );
    }
    // A 10 % overburn over the final translation (and 30 %).
    for e in [0.1, 0.3] {
        let pc = (e * 100.0f64).round();
        let trigger = Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: 0.0 };
        let what = "overburn in the final translation";
        let over = (Actuator, kind::BURN_MAGNITUDE);
        fault(
            format!("overburn_final_{pc}pc"),
            what,
            trigger,
            over,
            FOREVER,
            e,
            Axis::None,
            1.0,
            format!("{pc} %, to the end"),
        );
    }
    // Initial chaser rates at the P0 σ_ω of eq. (33) (σ_ω² = 0.1 (deg/s)², read as a variance: 5.52e-3 rad/s)
    // about each body axis, at HP0.
    let sigma_w = 0.1f64.sqrt().to_radians();
    for (n, id) in [(1.0, "1sigma"), (3.0, "3sigma")] {
        cases.push(Case {
            id: format!("initial_rate_{id}"),
            what: "initial chaser rate (P0 σ_ω)",
            trigger: Trigger::Start,
            inject: Inject::InitialRate(n * sigma_w),
            severity: format!("{n} σ_ω = {:.2e} rad/s per axis", n * sigma_w),
        });
    }
    cases
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_thrusters_dead_to_the_end_leave_no_thrust() {
        let none: Vec<String> = matrix().into_iter().filter(|c| !c.thrust_left()).map(|c| c.id).collect();
        assert_eq!(none, ["thrusters_dead_final_end"]);
    }
}
