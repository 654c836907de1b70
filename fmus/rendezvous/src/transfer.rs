//! Impulsive transfers of the sequencer: phase 7 (far range HP0 → HP1, paper §5.1.1) and phase 4 (impulsive close
//! range HP1 → HP2, §5.1.2), two-impulse FER4BP transfers ([`cislunar::targeting`]) planned on board from the
//! current estimate, with trajectory-correction manoeuvres (TCMs).
//!
//! At the phase start the transfer to the LVLH aim point at the arrival time t₁ = t₀ + TOF is solved; its first
//! impulse fires now, the second is pending at t₁ ([`Leg`]). At each TCM time t₀ + f·TOF (f from `tcm.far` /
//! `tcm.close`) the transfer is solved again from the current estimate to the same arrival time and MCI aim
//! point: its first impulse fires as the TCM and its second replaces the pending arrival impulse.

use crate::error::{GuidanceError, Value};
use cislunar::plant::{idx, Control, Plant, State};
use cislunar::targeting::{self, straight_line_guess, two_impulse_from, Relative, Transfer};
use nalgebra::{Vector3, Vector6};
use serde::{Deserialize, Serialize};

/// An impulsive transfer in flight.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Leg {
    /// Arrival time, s, and the aim point there (relative state x, ẋ, MCI).
    pub t1: f64,
    pub aim: Vector6<f64>,
    /// The pending arrival impulse, MCI, m/s.
    pub dv2: Vector3<f64>,
    /// Times of the TCMs still to fly, s, ascending.
    pub tcm: Vec<f64>,
}

/// Initial guess of the first impulse for the Newton iteration of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Guess {
    /// Zero: the linearisation about the natural drift from the current state (phase 4, and every TCM, which
    /// starts on the planned arc).
    Zero,
    /// The straight inertial line to the aim point ([`straight_line_guess`]): the long far-range arcs have
    /// several solutions and the zero guess can land on a far branch (`harness design far-range`).
    StraightLine,
}

/// Parses a TCM list (`tcm.far`, `tcm.close`): comma-separated fractions of the phase TOF, empty for none.
/// The error names the parameter `name`, the entry and the reason; see [`check_fractions`].
pub fn parse_fractions(name: &str, text: &str) -> Result<Vec<f64>, GuidanceError> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let f = text
        .split(',')
        .enumerate()
        .map(|(k, e)| {
            e.trim().parse::<f64>().map_err(|err| {
                GuidanceError::parameter(
                    name,
                    Value::Text(text.into()),
                    format!("entry {} '{}': {err}", k + 1, e.trim()),
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    check_fractions(name, &f)?;
    Ok(f)
}

/// Checks a TCM list: each fraction finite and in (0, 1), strictly ascending.
pub fn check_fractions(name: &str, f: &[f64]) -> Result<(), GuidanceError> {
    let value = || Value::Vector(f.to_vec());
    for (k, x) in f.iter().enumerate() {
        if !(*x > 0.0 && *x < 1.0) {
            return Err(GuidanceError::parameter(
                name,
                value(),
                format!("entry {} = {x}: a TCM time is a fraction of the phase TOF, finite and in (0, 1)", k + 1),
            ));
        }
        if k > 0 && !(*x > f[k - 1]) {
            return Err(GuidanceError::parameter(
                name,
                value(),
                format!("entry {} = {x} after {}: the fractions must be strictly ascending", k + 1, f[k - 1]),
            ));
        }
    }
    Ok(())
}

/// The chaser's plant of [`Relative`]: the guidance model with the chaser spacecraft in the target's place.
fn chaser_plant(plant: &Plant) -> Result<Plant, String> {
    Plant::new(plant.model, plant.epoch, plant.ephemeris.clone(), plant.chaser, plant.chaser, plant.switches)
        .map_err(|e| e.to_string())
}

/// The aim point at `t1`: the LVLH position `x_l` and velocity `v_l` (seen in LVLH) in MCI, about the target
/// of the 26-state `s` (at `t`) propagated to `t1`; an arrival outside the ephemeris coverage is refused.
pub fn aim(
    plant: &Plant,
    t: f64,
    s: &State,
    t1: f64,
    x_l: &Vector3<f64>,
    v_l: &Vector3<f64>,
) -> Result<Vector6<f64>, String> {
    plant.check_span(t, t1).map_err(|e| format!("arrival at t = {t1} s: {e}"))?;
    let chaser = chaser_plant(plant)?;
    let m = Relative { target: plant, chaser: &chaser };
    let target0 = Vector6::from_iterator(s.rows(idx::R_T, 6).iter().copied());
    let end =
        targeting::propagate(&m, t, &targeting::pack(&target0, &Vector6::zeros()), t1).map_err(|e| e.to_string())?;
    let mut s_end = *s;
    s_end.rows_mut(idx::R_T, 6).copy_from(&end.fixed_rows::<6>(0));
    let (x1, v1) = plant.lvlh(t1, &s_end, &Control::default()).from_lvlh(x_l, v_l);
    Ok(Vector6::new(x1[0], x1[1], x1[2], v1[0], v1[1], v1[2]))
}

/// The two-impulse transfer from the 26-state `s` at `t` to the relative state `aim` at `t1` (position miss < 1
/// m).
pub fn solve(plant: &Plant, t: f64, s: &State, t1: f64, aim: &Vector6<f64>, guess: Guess) -> Result<Transfer, String> {
    let chaser = chaser_plant(plant)?;
    let m = Relative { target: plant, chaser: &chaser };
    let target0 = Vector6::from_iterator(s.rows(idx::R_T, 6).iter().copied());
    let rel0 = Vector6::from_iterator(s.rows(idx::X, 6).iter().copied());
    let guess = match guess {
        Guess::Zero => Vector3::zeros(),
        Guess::StraightLine => straight_line_guess(t, &rel0, t1, aim),
    };
    two_impulse_from(&m, t, &target0, &rel0, t1, aim, 1.0, &guess).map_err(|e| e.to_string())
}
