//! Attitude hold of the impulsive and hold phases (7 far range, 8 HP1 hold, 4 impulsive close range): a PD law on
//! the relative attitude that keeps the chaser at a fixed *close-range attitude* relative to the target,
//! synchronised with it, so that gravity-gradient torques over days do not tumble it. The closing phase then
//! acquires the docking attitude (paper §5.1.3: "during the closing sub-phase, the attitude of the chaser is
//! aligned and synchronized with the one of the target", Fig. 13).
//!
//! The held relative attitude is δq_ref (parameter `att.hold.dq`, scalar last; the identity holds the chaser
//! aligned). With δq = q_T⁻¹ ⊗ q_C (eq. 7), the error quaternion q_e = δq_ref⁻¹ ⊗ δq (the chaser body relative to
//! the held attitude, whose vector part is in chaser axes), δω = ω_C − R_TC ω_T (eq. 11, chaser axes; a body fixed
//! in the target frame turns with ω_T, so the reference rate is the target's for every δq_ref) and the rotation
//! vector θ = 2 sgn(q_e₄) q_e,v (small-angle, chaser axes; θ̇ ≈ δω), the commanded angular acceleration (eq. 16's
//! α, chaser body axes) is
//!
//!   α = −ω_n² θ − 2 ζ ω_n δω,  scaled down to |α| ≤ α_max,
//!
//! the second-order closed loop θ̈ + 2ζω_n θ̇ + ω_n² θ = 0 (the target's own angular acceleration and the
//! gravity-gradient torque are disturbances; the steady-state error is their difference over ω_n²). Under a
//! zero-order hold of step h the loop is the discrete double integrator with PD feedback, stable while the
//! eigenvalues of `[[1 − k_p h²/2, h − k_d h²/2], [−k_p h, 1 − k_d h]]` (k_p = ω_n², k_d = 2ζω_n) lie in the unit
//! disc ([`AttitudeHold::zoh_spectral_radius`]; 0.71 per step for the defaults at h = 60 s).

use crate::error::GuidanceError;
use cislunar::attitude::from_xyzw;
use cislunar::plant::{idx, State};
use cislunar::relative::{delta_omega, delta_q};
use nalgebra::{Matrix2, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// The attitude hold: PD gains and the held relative attitude (FMU parameters `att.hold.omega`, `att.hold.zeta`,
/// `att.hold.dq`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttitudeHold {
    /// Natural frequency ω_n, rad/s.
    pub omega: f64,
    /// Damping ratio ζ.
    pub zeta: f64,
    /// Held relative attitude δq_ref = q_T⁻¹ ⊗ q_C, scalar last `[x, y, z, w]`, unit norm.
    pub dq: [f64; 4],
}

/// Largest |‖δq_ref‖ − 1| [`AttitudeHold::validate`] accepts (a quaternion written to 6 decimals passes).
pub const DQ_NORM_TOLERANCE: f64 = 1e-6;

impl Default for AttitudeHold {
    /// ω_n = 5 mrad/s, ζ = 0.9: a time constant of ≈ 3 min, stable with a 60 s zero-order hold; aligned with the
    /// target (δq_ref the identity).
    fn default() -> Self {
        Self { omega: 5e-3, zeta: 0.9, dq: [0.0, 0.0, 0.0, 1.0] }
    }
}

/// Longest communication step the defaults are checked for (the mission's far-range step), s.
pub const CHECKED_STEP: f64 = 60.0;

impl AttitudeHold {
    /// Checks the settings (the error names the parameter): finite gains, ω_n > 0, ζ > 0, stable under a
    /// zero-order hold of [`CHECKED_STEP`], and a finite unit δq_ref.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        let norm = self.dq.iter().map(|c| c * c).sum::<f64>().sqrt();
        if !((norm - 1.0).abs() <= DQ_NORM_TOLERANCE) {
            return Err(GuidanceError::parameter(
                "att.hold.dq",
                crate::error::Value::Vector(self.dq.to_vec()),
                format!("must be a finite unit quaternion [x, y, z, w] (norm {norm}, tolerance {DQ_NORM_TOLERANCE})"),
            ));
        }
        if !(self.omega > 0.0 && self.omega.is_finite()) {
            return Err(GuidanceError::parameter_in("att.hold.omega", self.omega, "rad/s", "must be finite and > 0"));
        }
        if !(self.zeta > 0.0 && self.zeta.is_finite()) {
            return Err(GuidanceError::parameter("att.hold.zeta", self.zeta, "must be finite and > 0"));
        }
        let rho = self.zoh_spectral_radius(CHECKED_STEP);
        if !(rho < 1.0) {
            return Err(GuidanceError::parameter_in(
                "att.hold.omega",
                self.omega,
                "rad/s",
                format!(
                    "with att.hold.zeta = {} the hold is unstable under a {CHECKED_STEP} s zero-order hold \
                     (spectral radius {rho:.3} ≥ 1)",
                    self.zeta
                ),
            ));
        }
        Ok(())
    }

    /// Spectral radius of the closed loop sampled with a zero-order hold of `h` s (module docs).
    pub fn zoh_spectral_radius(&self, h: f64) -> f64 {
        let (kp, kd) = (self.omega * self.omega, 2.0 * self.zeta * self.omega);
        let m = Matrix2::new(1.0 - kp * h * h / 2.0, h - kd * h * h / 2.0, -kp * h, 1.0 - kd * h);
        m.complex_eigenvalues().iter().map(|l| l.norm()).fold(0.0, f64::max)
    }

    /// δq_ref as a unit quaternion (normalised; [`AttitudeHold::validate`] bounds how far it may be from unit).
    pub fn reference(&self) -> UnitQuaternion<f64> {
        from_xyzw(&Vector4::from(self.dq))
    }

    /// The commanded angular acceleration (chaser body axes, rad/s²) for the 26-state `s`, at most `alpha_max`.
    pub fn command(&self, s: &State, alpha_max: f64) -> Vector3<f64> {
        let q_t = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
        let q_c = from_xyzw(&s.fixed_rows::<4>(idx::Q_C).into_owned());
        let dq = delta_q(&q_t, &q_c);
        let dw = delta_omega(&dq, &s.fixed_rows::<3>(idx::W_T).into_owned(), &s.fixed_rows::<3>(idx::W_C).into_owned());
        let e = self.reference().inverse() * dq;
        let theta = e.as_ref().vector() * (2.0 * e.as_ref().w.signum());
        let alpha = -(theta * self.omega.powi(2) + dw * (2.0 * self.zeta * self.omega));
        let n = alpha.norm();
        if n > alpha_max {
            alpha * (alpha_max / n)
        } else {
            alpha
        }
    }
}
