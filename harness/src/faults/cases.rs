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

/// One row of the matrix: a fault (slot 1 of the path's instance) at a trigger with a severity.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Case {
    /// Short unique id, e.g. `stuck_on_final_2e-3`.
    pub id: String,
    /// What the row is, for the report.
    pub what: &'static str,
    pub path: FaultPath,
    pub kind: i32,
    pub trigger: Trigger,
    /// Window length, s.
    pub duration: f64,
    /// `fault[1].magnitude` (kind units: m/s², px, relative error).
    pub magnitude: f64,
    pub axis: Axis,
    /// `fault[1].select` (fraction of markers).
    pub select: f64,
    /// The severity in words, e.g. "2e-3 m/s² for 60 s".
    pub severity: String,
}

/// Until the end of the mission (longer than any mission), s.
const FOREVER: f64 = 1e7;

/// The matrix (issue 12 acceptance 2): each fault kind at its fault times and severities.
pub fn matrix() -> Vec<Case> {
    let mut cases = Vec::new();
    let mut add = |id: String, what, path, kind, trigger, duration, magnitude, axis, select, severity: String| {
        cases.push(Case { id, what, path, kind, trigger, duration, magnitude, axis, select, severity })
    };
    use FaultPath::{Actuator, Camera};
    // Missed HP2 braking burn: the impulse commanded at the HP2 arrival is not applied (paper Fig. 8).
    add(
        "missed_hp2_braking".into(),
        "missed HP2 braking burn",
        Actuator,
        kind::MISSED_BURN,
        Trigger::Hp2Arrival,
        1.0,
        0.0,
        Axis::None,
        1.0,
        "the arrival impulse".into(),
    );
    // Thrusters dead (the commanded acceleration never reaches the plant) in the final translation.
    for (t, dur, sev) in [(600.0, FOREVER, "dead to the end"), (600.0, 300.0, "dead for 300 s")] {
        add(
            format!("thrusters_dead_final_{}", if dur == FOREVER { "end".to_string() } else { format!("{dur}s") }),
            "thrusters dead in the final translation",
            Actuator,
            kind::STUCK_OFF,
            Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: t },
            dur,
            0.0,
            Axis::None,
            1.0,
            format!("{sev}, from {t} s into the phase"),
        );
    }
    // A thruster stuck on towards the target, in the closing and in the final translation, 60 s.
    for (phase_id, trigger) in [
        ("closing", Trigger::IntoPhase { phase: CLOSING, after: 1800.0 }),
        ("final", Trigger::PortRangeBelow { phase: FINAL_TRANSLATION, m: 100.0 }),
    ] {
        for a in [1e-3, 2e-3] {
            add(
                format!("stuck_on_{phase_id}_{a:e}"),
                "thruster stuck on towards the target",
                Actuator,
                kind::STUCK_ON,
                trigger,
                60.0,
                a,
                Axis::TowardsTarget,
                1.0,
                format!("{a:e} m/s² for 60 s"),
            );
        }
    }
    // A camera dropout at 50 m, 60 s (the acceptance's) and 300 s.
    for dur in [60.0, 300.0] {
        add(
            format!("camera_dropout_50m_{dur}s"),
            "camera dropout",
            Camera,
            kind::CAMERA_DROPOUT,
            Trigger::PortRangeBelow { phase: FINAL_TRANSLATION, m: 50.0 },
            dur,
            0.0,
            Axis::None,
            1.0,
            format!("{dur} s"),
        );
    }
    // 20 % of the markers outliers, over the final translation.
    for px in [10.0, 50.0] {
        add(
            format!("marker_outliers_20pc_{px}px"),
            "20 % marker outliers",
            Camera,
            kind::MARKER_OUTLIERS,
            Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: 0.0 },
            FOREVER,
            px,
            Axis::None,
            0.2,
            format!("{px} px shift, to the end"),
        );
    }
    // A 10 % overburn over the final translation (and 30 %).
    for e in [0.1, 0.3] {
        add(
            format!("overburn_final_{}pc", (e * 100.0f64).round()),
            "overburn in the final translation",
            Actuator,
            kind::BURN_MAGNITUDE,
            Trigger::IntoPhase { phase: FINAL_TRANSLATION, after: 0.0 },
            FOREVER,
            e,
            Axis::None,
            1.0,
            format!("{} %, to the end", (e * 100.0f64).round()),
        );
    }
    cases
}
