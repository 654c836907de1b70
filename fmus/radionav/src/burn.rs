//! The burn check (readme §Burn check): manoeuvre reconstruction from the chaser's accelerometer. The filter
//! applies each impulse as commanded (`u.dv`, [`crate::filter::impulse`]); once the accelerometer sample of the
//! step the plant applied it in arrives, the velocity change it measured is compared with the commanded one. A
//! difference beyond what the accelerometer's error and the impulse's execution error explain (a missed or
//! partial burn: the navigation would otherwise believe an impulse that never happened) replaces the commanded
//! impulse with the measured one ([`crate::filter::correct_burn`]).

use crate::filter::execution_covariance;
use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// An impulse the filter applied from the command, waiting for the accelerometer sample of its step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pending {
    /// The step (t0, t1] at whose start the plant applies the impulse, FMU time, s.
    pub t0: f64,
    pub t1: f64,
    /// The commanded impulse, MCI, m/s.
    pub dv: [f64; 3],
    /// The commanded acceleration held over the step (the filter's known control), MCI, m/s².
    pub a: [f64; 3],
}

/// What the check assumes of the accelerometer (its specification, not the sensor's truth): the 1σ of its bias
/// per axis (m/s²) and its velocity random walk (m/s/√s); and the χ² gate (3 degrees of freedom; 0: off).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    pub gate: f64,
    pub sigma_f: f64,
    pub vrw: f64,
}

/// Measured minus commanded velocity change over the burn's step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// δ = Δv_measured − (Δv_commanded + a_commanded dt), MCI, m/s.
    pub delta: Vector3<f64>,
    /// Variance per axis of the measured velocity change, (σ_f dt)² + vrw² dt, m²/s².
    pub var_meas: f64,
    /// δᵀ S⁻¹ δ with S = var_meas I + the impulse's execution covariance.
    pub d2: f64,
}

impl Pending {
    /// Whether an accelerometer sample over (t − dt, t] is this impulse's step.
    pub fn matches(&self, t: f64, dt: f64) -> bool {
        let tol = 1e-9 * self.t1.abs().max(1.0);
        (t - self.t1).abs() <= tol && (t - dt - self.t0).abs() <= tol
    }

    /// Compares the measured velocity change `measured` (MCI: the attitude applied to the mean specific force
    /// times `dt`) with the commanded one, the impulse's execution error of 1σ `exec` (relative magnitude,
    /// pointing) counted as explained.
    pub fn compare(&self, measured: &Vector3<f64>, dt: f64, spec: &Spec, exec: [f64; 2]) -> Comparison {
        let dv = Vector3::from(self.dv);
        let delta = measured - (dv + Vector3::from(self.a) * dt);
        let var_meas = (spec.sigma_f * dt).powi(2) + spec.vrw.powi(2) * dt;
        let s = Matrix3::identity() * var_meas + execution_covariance(&dv, exec);
        // S is positive definite: var_meas > 0 (sigma_f > 0 is required and dt > 0 for a matched sample).
        let d2 = s.cholesky().map_or(f64::INFINITY, |c| delta.dot(&c.solve(&delta)));
        Comparison { delta, var_meas, d2 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPEC: Spec = Spec { gate: 30.0, sigma_f: 3e-4, vrw: 5e-4 };

    fn pending() -> Pending {
        Pending { t0: 100.0, t1: 101.0, dv: [1.0, -1.0, 0.5], a: [1e-3, 0.0, 0.0] }
    }

    #[test]
    fn a_sample_matches_only_the_burn_step() {
        let p = pending();
        assert!(p.matches(101.0, 1.0));
        assert!(!p.matches(100.0, 1.0), "the step before");
        assert!(!p.matches(102.0, 1.0), "the step after");
        assert!(!p.matches(101.0, 0.5), "a shorter interval");
    }

    /// A burn executed as commanded gives δ = 0; one that never happened gives δ = −Δv, far outside the gate.
    #[test]
    fn the_difference_is_the_unexecuted_part() {
        let p = pending();
        let dt = 1.0;
        let commanded = Vector3::from(p.dv) + Vector3::from(p.a) * dt;
        let ok = p.compare(&commanded, dt, &SPEC, [0.005, 0.0]);
        assert_eq!(ok.delta, Vector3::zeros());
        assert_eq!(ok.d2, 0.0);
        let missed = p.compare(&(Vector3::from(p.a) * dt), dt, &SPEC, [0.005, 0.0]);
        assert!((missed.delta + Vector3::from(p.dv)).norm() < 1e-12);
        assert!(missed.d2 > 1e3 * SPEC.gate, "d2 = {}", missed.d2);
        assert!((ok.var_meas - (9e-8 + 2.5e-7)).abs() < 1e-12 * ok.var_meas);
    }

    /// A magnitude error of k execution σ along Δv has d² ≈ k² (the measurement noise being far smaller): the
    /// execution error the dynamics draws (0.5 %) passes the gate, a 10 % shortfall does not.
    #[test]
    fn the_execution_error_is_explained() {
        let p = pending();
        let dv = Vector3::from(p.dv);
        let a_dt = Vector3::from(p.a);
        for (k, inside) in [(3.0, true), (20.0, false)] {
            let measured = dv * (1.0 + k * 0.005) + a_dt;
            let c = p.compare(&measured, 1.0, &SPEC, [0.005, 0.0]);
            let expected = k * k * (0.005 * dv.norm()).powi(2) / ((0.005 * dv.norm()).powi(2) + c.var_meas);
            assert!((c.d2 - expected).abs() < 1e-9 * expected, "k = {k}: d2 = {} vs {expected}", c.d2);
            assert_eq!(c.d2 <= SPEC.gate, inside, "k = {k}");
        }
    }
}
