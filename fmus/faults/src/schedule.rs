//! The fault schedule: the kinds (an Integer enumeration), one validated fault per slot, its activity window,
//! and the parameter errors. Meaning of each kind: this folder's readme.md §Fault kinds.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Number of fault slots `fault[1..=SLOTS]`.
pub const SLOTS: usize = 8;

/// What a fault does; the parameter `fault[j].kind` is the code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// 0: the slot is unused.
    None,
    /// 1: an impulse whose counter changes inside the window is not applied (u.dv zeroed, counter passed).
    MissedBurn,
    /// 2: u.dv and u.a scaled by 1 + magnitude.
    BurnMagnitude,
    /// 3: u.dv and u.a rotated by magnitude rad about the part of axis perpendicular to them.
    BurnPointing,
    /// 4: magnitude · axis/|axis| (m/s², MCI) added to u.a.
    StuckOn,
    /// 5: u.a zeroed.
    StuckOff,
    /// 6: every marker invalid.
    CameraDropout,
    /// 7: the last pre-fault pixels and valid flags repeated; the time tag passes (advances).
    FrozenFrame,
    /// 8: magnitude px added, in a seeded direction, to a seeded fraction `select` of the valid markers.
    MarkerOutliers,
    /// 9: magnitude px along (axis[1], axis[2]) added to the (u, v) of every valid marker in both images.
    PixelBias,
    /// 10: a seeded fraction `select` of the valid markers invalid.
    MarkersOccluded,
    /// 11: the ground measurements of a seeded fraction `select` of the stations invalid; cross-link kept.
    GroundLoss,
    /// 12: as 11, and the cross-link lost too.
    GroundAndCrosslinkLoss,
}

impl Kind {
    /// Every kind in code order (the code of `ALL[c]` is `c`).
    pub const ALL: [Kind; 13] = [
        Kind::None,
        Kind::MissedBurn,
        Kind::BurnMagnitude,
        Kind::BurnPointing,
        Kind::StuckOn,
        Kind::StuckOff,
        Kind::CameraDropout,
        Kind::FrozenFrame,
        Kind::MarkerOutliers,
        Kind::PixelBias,
        Kind::MarkersOccluded,
        Kind::GroundLoss,
        Kind::GroundAndCrosslinkLoss,
    ];

    /// The kind of code `c`, if there is one.
    pub fn from_code(c: i32) -> Option<Kind> {
        usize::try_from(c).ok().and_then(|i| Self::ALL.get(i).copied())
    }

    /// The parameter value `fault[j].kind` of this kind.
    pub fn code(self) -> i32 {
        Self::ALL.iter().position(|k| *k == self).expect("every kind is in ALL") as i32
    }

    /// Name used in log messages and the readme.
    pub fn name(self) -> &'static str {
        match self {
            Kind::None => "none",
            Kind::MissedBurn => "missed_burn",
            Kind::BurnMagnitude => "burn_magnitude",
            Kind::BurnPointing => "burn_pointing",
            Kind::StuckOn => "thruster_stuck_on",
            Kind::StuckOff => "thruster_stuck_off",
            Kind::CameraDropout => "camera_dropout",
            Kind::FrozenFrame => "frozen_frame",
            Kind::MarkerOutliers => "marker_outliers",
            Kind::PixelBias => "pixel_bias",
            Kind::MarkersOccluded => "markers_occluded",
            Kind::GroundLoss => "ground_loss",
            Kind::GroundAndCrosslinkLoss => "ground_and_crosslink_loss",
        }
    }

    /// Does this kind act on the impulse u.dv (decided when the counter changes, see [`crate::actuator`])?
    pub fn acts_on_impulse(self) -> bool {
        matches!(self, Kind::MissedBurn | Kind::BurnMagnitude | Kind::BurnPointing)
    }

    /// Does this kind pick a seeded subset of the markers with `select`?
    pub fn picks_markers(self) -> bool {
        matches!(self, Kind::MarkerOutliers | Kind::MarkersOccluded)
    }

    /// Does this kind pick a seeded subset of the stations with `select`?
    pub fn picks_stations(self) -> bool {
        matches!(self, Kind::GroundLoss | Kind::GroundAndCrosslinkLoss)
    }
}

/// The raw parameters of one slot, as set by the master.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlotParams {
    pub kind: i32,
    pub start: f64,
    pub duration: f64,
    pub magnitude: f64,
    pub axis: [f64; 3],
    pub select: f64,
}

/// One validated scheduled fault.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fault {
    /// Slot number j (1-based, as in `fault[j]`).
    pub slot: usize,
    pub kind: Kind,
    /// Window [start, start + duration), s of FMU time.
    pub start: f64,
    pub end: f64,
    pub magnitude: f64,
    /// Unit direction for the kinds that need one ([`Kind::BurnPointing`], [`Kind::StuckOn`]; for
    /// [`Kind::PixelBias`] the unit (u, v) direction with a zero third component); zero otherwise.
    pub axis: Vector3<f64>,
    /// Fraction of the markers or stations picked, in [0, 1].
    pub select: f64,
}

impl Fault {
    /// Is the fault active at time `t` (start ≤ t < start + duration)?
    pub fn active_at(&self, t: f64) -> bool {
        self.start <= t && t < self.end
    }

    /// Bit of this slot in `faults.active`.
    pub fn bit(&self) -> u8 {
        1 << (self.slot - 1)
    }
}

/// A bad fault parameter.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// `seed` < 0.
    Seed(i32),
    /// `fault[slot].kind` is no kind code.
    UnknownKind { slot: usize, value: i32 },
    /// `fault[slot].<field>` = value is unusable for the slot's kind.
    Invalid { slot: usize, field: &'static str, value: String, reason: String },
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamError::Seed(s) => write!(f, "seed = {s}: must be >= 0"),
            ParamError::UnknownKind { slot, value } => write!(
                f,
                "fault[{slot}].kind = {value}: unknown fault kind (0..={} are defined, see the readme)",
                Kind::ALL.len() - 1
            ),
            ParamError::Invalid { slot, field, value, reason } => {
                write!(f, "fault[{slot}].{field} = {value}: {reason}")
            }
        }
    }
}

impl std::error::Error for ParamError {}

fn invalid(slot: usize, field: &'static str, value: impl std::fmt::Display, reason: &str) -> ParamError {
    ParamError::Invalid { slot, field, value: value.to_string(), reason: reason.to_string() }
}

/// Unit vector of `axis`, or the error naming `fault[slot].axis` when it is zero or not finite.
fn direction(slot: usize, axis: Vector3<f64>, kind: Kind) -> Result<Vector3<f64>, ParamError> {
    let n = axis.norm();
    if n > 0.0 && n.is_finite() {
        Ok(axis / n)
    } else {
        let v = format!("[{}, {}, {}]", axis[0], axis[1], axis[2]);
        Err(invalid(slot, "axis", v, &format!("{} needs a finite non-zero direction", kind.name())))
    }
}

/// Validates slot `slot` (1-based); `Ok(None)` for an unused slot (kind 0).
pub fn validate(slot: usize, p: &SlotParams) -> Result<Option<Fault>, ParamError> {
    let kind = Kind::from_code(p.kind).ok_or(ParamError::UnknownKind { slot, value: p.kind })?;
    if kind == Kind::None {
        return Ok(None);
    }
    if !p.start.is_finite() {
        return Err(invalid(slot, "start", p.start, "must be finite"));
    }
    if !(p.duration >= 0.0 && p.duration.is_finite()) {
        return Err(invalid(slot, "duration", p.duration, "must be finite and >= 0"));
    }
    let m = p.magnitude;
    if !m.is_finite() {
        return Err(invalid(slot, "magnitude", m, "must be finite"));
    }
    let range_error = match kind {
        Kind::BurnMagnitude if m < -1.0 => Some("the scale factor 1 + magnitude must be >= 0"),
        Kind::BurnPointing if !(0.0..=std::f64::consts::PI).contains(&m) => Some("the angle must be in [0, pi] rad"),
        Kind::StuckOn | Kind::MarkerOutliers | Kind::PixelBias if m < 0.0 => Some("must be >= 0"),
        _ => None,
    };
    if let Some(r) = range_error {
        return Err(invalid(slot, "magnitude", m, &format!("{} {r}", kind.name())));
    }
    let raw = Vector3::from(p.axis);
    let axis = match kind {
        Kind::BurnPointing | Kind::StuckOn => direction(slot, raw, kind)?,
        Kind::PixelBias => {
            if raw[2] != 0.0 {
                return Err(invalid(slot, "axis[3]", raw[2], "pixel_bias is a (u, v) direction: must be 0"));
            }
            direction(slot, raw, kind)?
        }
        _ => Vector3::zeros(),
    };
    if (kind.picks_markers() || kind.picks_stations()) && !(0.0..=1.0).contains(&p.select) {
        return Err(invalid(slot, "select", p.select, &format!("{} needs a fraction in [0, 1]", kind.name())));
    }
    Ok(Some(Fault { slot, kind, start: p.start, end: p.start + p.duration, magnitude: m, axis, select: p.select }))
}
