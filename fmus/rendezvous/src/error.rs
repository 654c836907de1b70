//! The guidance library's error: what was wrong (a named quantity, its value and the rule it breaks), or which
//! lower layer failed (plant, ephemeris, integrator).
//!
//! `Display` is self-contained (it includes the message of a wrapped cause), so that one-line boundaries such as
//! the FMI log need not walk the chain; `source()` exposes the wrapped error for programmatic inspection.
//! The type is serialisable because a plan ([`crate::nlp::Solution`], part of the FMU state) carries the SQP
//! status, whose `EvalFailed` holds one; the wrapped `cislunar` errors are mirrored field by field for that.

use cislunar::ephemeris::EphemerisError;
use cislunar::integrate::IntegrationError;
use cislunar::plant::PlantError;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Value of a rejected quantity, as it is shown in the message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i64),
    Vector(Vec<f64>),
    Text(String),
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Real(v) => write!(f, "{v}"),
            Self::Integer(v) => write!(f, "{v}"),
            Self::Vector(v) => {
                write!(f, "[")?;
                for (k, x) in v.iter().enumerate() {
                    write!(f, "{}{x}", if k > 0 { ", " } else { "" })?;
                }
                write!(f, "]")
            }
            Self::Text(s) => write!(f, "'{s}'"),
        }
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Self::Real(v)
    }
}

impl From<usize> for Value {
    fn from(v: usize) -> Self {
        Self::Integer(v as i64)
    }
}

impl From<i64> for Value {
    fn from(v: i64) -> Self {
        Self::Integer(v)
    }
}

impl From<nalgebra::Vector3<f64>> for Value {
    fn from(v: nalgebra::Vector3<f64>) -> Self {
        Self::Vector(v.as_slice().to_vec())
    }
}

/// Errors of the guidance library.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum GuidanceError {
    /// A setting (a guidance or parametrisation parameter, named as on the FMU) outside its domain:
    /// `name = value unit: reason`.
    InvalidParameter { name: String, value: Value, unit: Option<String>, reason: String },
    /// Problem data that are not a user setting (sizes, states, the plant model, a shot's t_f) are inconsistent.
    InvalidProblem { name: String, value: Value, unit: Option<String>, reason: String },
    /// A phase id that is not one of [`crate::guidance::Phase::ALL`].
    UnknownPhase { id: i64 },
    /// The plant could not be built or used (its ephemeris span, its spacecraft).
    Plant(#[serde(with = "PlantErrorDef")] PlantError),
    /// The ephemeris could not be loaded.
    Ephemeris(#[serde(with = "EphemerisErrorDef")] EphemerisError),
    /// The controlled propagation of a shot failed.
    Propagation(#[serde(with = "IntegrationErrorDef")] IntegrationError),
    /// No solver attempt ended at a point that could be propagated; `last` is the last attempt's error.
    NoEvaluableAttempt { attempts: usize, last: Box<GuidanceError> },
    /// A phase solve spent its integrator step budget ([`crate::nlp::SolveOptions::max_steps`]) before any attempt
    /// gave a plan: `steps` taken of `budget`.
    StepBudget { steps: usize, budget: usize },
}

impl GuidanceError {
    /// [`GuidanceError::InvalidParameter`] without a unit.
    pub fn parameter(name: impl Into<String>, value: impl Into<Value>, reason: impl Into<String>) -> Self {
        Self::InvalidParameter { name: name.into(), value: value.into(), unit: None, reason: reason.into() }
    }

    /// [`GuidanceError::InvalidParameter`] with a unit.
    pub fn parameter_in(
        name: impl Into<String>,
        value: impl Into<Value>,
        unit: &str,
        reason: impl Into<String>,
    ) -> Self {
        Self::InvalidParameter {
            name: name.into(),
            value: value.into(),
            unit: Some(unit.into()),
            reason: reason.into(),
        }
    }

    /// [`GuidanceError::InvalidProblem`] without a unit.
    pub fn problem(name: impl Into<String>, value: impl Into<Value>, reason: impl Into<String>) -> Self {
        Self::InvalidProblem { name: name.into(), value: value.into(), unit: None, reason: reason.into() }
    }

    /// [`GuidanceError::InvalidProblem`] with a unit.
    pub fn problem_in(name: impl Into<String>, value: impl Into<Value>, unit: &str, reason: impl Into<String>) -> Self {
        Self::InvalidProblem { name: name.into(), value: value.into(), unit: Some(unit.into()), reason: reason.into() }
    }
}

impl fmt::Display for GuidanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter { name, value, unit, reason }
            | Self::InvalidProblem { name, value, unit, reason } => {
                write!(f, "{name} = {value}")?;
                if let Some(u) = unit {
                    write!(f, " {u}")?;
                }
                write!(f, ": {reason}")
            }
            Self::UnknownPhase { id } => {
                write!(
                    f,
                    "phase id {id}: must be 1 (close range), 2 (closing), 3 (final), 4 (impulsive), 7 (far range), 8 (HP1 hold)"
                )
            }
            Self::Plant(e) => write!(f, "{e}"),
            Self::Ephemeris(e) => write!(f, "{e}"),
            Self::Propagation(e) => write!(f, "controlled propagation: {e}"),
            Self::NoEvaluableAttempt { attempts, last } => write!(
                f,
                "no attempt could be evaluated (propagation failed at every solver point; {attempts} attempts, \
                 the last: {last})"
            ),
            Self::StepBudget { steps, budget } => {
                write!(f, "integrator step budget of the solve spent: {steps} steps of {budget} (max_steps)")
            }
        }
    }
}

impl std::error::Error for GuidanceError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Plant(e) => Some(e),
            Self::Ephemeris(e) => Some(e),
            Self::Propagation(e) => Some(e),
            Self::NoEvaluableAttempt { last, .. } => Some(last.as_ref()),
            Self::InvalidParameter { .. }
            | Self::InvalidProblem { .. }
            | Self::UnknownPhase { .. }
            | Self::StepBudget { .. } => None,
        }
    }
}

impl From<PlantError> for GuidanceError {
    fn from(e: PlantError) -> Self {
        Self::Plant(e)
    }
}

impl From<EphemerisError> for GuidanceError {
    fn from(e: EphemerisError) -> Self {
        Self::Ephemeris(e)
    }
}

impl From<IntegrationError> for GuidanceError {
    fn from(e: IntegrationError) -> Self {
        Self::Propagation(e)
    }
}

// serde mirrors of the wrapped `cislunar` errors (serde's remote derive: a change of those types fails to
// compile here rather than serialising wrongly).

#[derive(Serialize, Deserialize)]
#[serde(remote = "PlantError")]
enum PlantErrorDef {
    Ephemeris(#[serde(with = "EphemerisErrorDef")] EphemerisError),
    Integration(#[serde(with = "IntegrationErrorDef")] IntegrationError),
}

#[derive(Serialize, Deserialize)]
#[serde(remote = "EphemerisError")]
enum EphemerisErrorDef {
    Io { path: String, reason: String },
    Format(String),
    MissingSegment { target: i32, center: i32 },
    OutOfRange { et: f64, start: f64, end: f64 },
}

#[derive(Serialize, Deserialize)]
#[serde(remote = "IntegrationError")]
enum IntegrationErrorDef {
    NonFinite { t: f64 },
    StepTooSmall { t: f64, h: f64 },
    TooManySteps { t: f64, max: usize },
    Stopped { t: f64, reason: String },
}
