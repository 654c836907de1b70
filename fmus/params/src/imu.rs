//! The accelerometer-sample inputs `imu.f`, `imu.t`, `imu.dt` (AttitudeSensors' outputs of the same names) of the
//! FMUs that compare the chaser's measured velocity change with the commanded one: RendezvousGuidance's thrust
//! check (its readme §Safety monitor, check 7) and RadiometricNavigation's burn check (its readme §Burn check).

use fmi2::{Real, TableBuilder, Values};
use nalgebra::Vector3;

/// Names of the inputs, in the order `imu.f`, `imu.t`, `imu.dt`.
const NAMES: [&str; 3] = ["imu.f", "imu.t", "imu.dt"];

/// One accelerometer sample: the mean specific force over the interval (t − dt, t].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Measured specific force, mean over the interval, chaser body axes, m/s².
    pub f: Vector3<f64>,
    /// End and length of the interval, s (FMU time).
    pub t: f64,
    pub dt: f64,
}

/// Value references of the accelerometer inputs.
#[derive(Debug, Clone)]
pub struct ImuVars {
    f: [Real; 3],
    times: [Real; 2],
}

impl ImuVars {
    /// Declares the three inputs; `without` says what the consumer does while `imu.t` < 0 (no sample yet, or the
    /// inputs not connected).
    pub fn declare(t: &mut TableBuilder, without: &str) -> Self {
        let f = t.input_reals(
            NAMES[0],
            [0.0; 3],
            Some("m/s2"),
            "measured specific force, mean over imu.t - imu.dt .. imu.t, chaser axes (AttitudeSensors imu.f)",
        );
        let times = [
            t.input_real(
                NAMES[1],
                -1.0,
                Some("s"),
                &format!("end of the interval of imu.f (AttitudeSensors imu.t; -1: none, {without})"),
            ),
            t.input_real(NAMES[2], 0.0, Some("s"), "length of the interval of imu.f (AttitudeSensors imu.dt)"),
        ];
        Self { f, times }
    }

    /// The sample, none while `imu.t` < 0. A non-finite input is an error naming it and its value.
    pub fn read(&self, v: &Values) -> Result<Option<Sample>, String> {
        let f = v.reals(&self.f);
        if let Some(k) = f.iter().position(|c| !c.is_finite()) {
            return Err(format!("input {}[{}] = {}: must be finite", NAMES[0], k + 1, f[k]));
        }
        let [t, dt] = v.reals(&self.times);
        for (x, name) in [t, dt].into_iter().zip(&NAMES[1..]) {
            if !x.is_finite() {
                return Err(format!("input {name} = {x}: must be finite"));
            }
        }
        Ok((t >= 0.0).then(|| Sample { f: Vector3::from(f), t, dt }))
    }
}
