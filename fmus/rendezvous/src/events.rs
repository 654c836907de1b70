//! Phase events of the sequencer (FMU outputs `event.*`, readme §Events): each phase change — to the next phase
//! of the sequence, into and out of the HP3 hold, to the CAM, to done — with its time, reason and the estimate
//! the guidance used at the switch.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Why the phase changed (FMU output `event.reason`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Reason {
    /// The phase's TOF elapsed (also into the HP3 hold, when the closing ends without a precise estimate).
    TofElapsed = 1,
    /// A precise relative estimate ended the HP3 hold: the final translation starts.
    PreciseEstimate = 2,
    /// A CAM trigger (speed, corridor, failed final-translation replan; the log names which).
    Cam = 3,
    /// The HP3 hold lasted longer than `hold.max` without a precise estimate: CAM.
    HoldTimeout = 4,
    /// The last phase of the sequence ended.
    SequenceDone = 5,
}

impl Reason {
    pub fn describe(self) -> &'static str {
        match self {
            Self::TofElapsed => "TOF elapsed",
            Self::PreciseEstimate => "precise estimate",
            Self::Cam => "CAM",
            Self::HoldTimeout => "hold timeout",
            Self::SequenceDone => "sequence done",
        }
    }
}

/// One phase change.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Event {
    pub t: f64,
    /// Phase ids as on the FMU output `phase`.
    pub from: i32,
    pub to: i32,
    pub reason: Reason,
    /// Estimated x = r_C − r_T and ẋ, MCI, the guidance used at the switch.
    pub x: Vector3<f64>,
    pub xdot: Vector3<f64>,
}
