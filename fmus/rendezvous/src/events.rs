//! Phase events of the sequencer (FMU outputs `event.*`, readme §Events): each phase change — to the next phase
//! of the sequence, into and out of the HP3 hold, to the CAM, into the safe hold, to a retry, to done — and each
//! safe-hold decision (no retry any more), with its time, reason and the estimate the guidance used at the switch.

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
    /// The retreat after a CAM reached the safe hold point (phase 9).
    SafeHold = 6,
    /// A precise estimate and the retry budget allow it: the final translation starts again from the safe hold.
    Retry = 7,
    /// The retry budget (`retry.max` attempts, `retry.dv_max` ΔV) is spent: the safe hold is kept for good.
    RetryExhausted = 8,
    /// Inside `dock.gate` the estimate's covariance cannot meet the docking tolerances: CAM.
    DockGate = 9,
    /// The safety monitor on the estimate tripped ([`crate::monitor`]; the log names the check and its values): CAM.
    Monitor = 10,
}

impl Reason {
    pub fn describe(self) -> &'static str {
        match self {
            Self::TofElapsed => "TOF elapsed",
            Self::PreciseEstimate => "precise estimate",
            Self::Cam => "CAM",
            Self::HoldTimeout => "hold timeout",
            Self::SequenceDone => "sequence done",
            Self::SafeHold => "safe hold reached",
            Self::Retry => "retry",
            Self::RetryExhausted => "retry budget exhausted",
            Self::DockGate => "docking gate",
            Self::Monitor => "safety monitor",
        }
    }

    /// Something went wrong (a CAM, no retry left): the event is logged as a warning.
    pub fn is_warning(self) -> bool {
        matches!(self, Self::Cam | Self::HoldTimeout | Self::RetryExhausted | Self::DockGate | Self::Monitor)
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
