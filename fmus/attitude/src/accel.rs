//! The chaser IMU's accelerometer: the non-gravitational specific force in chaser body axes, as the mean over
//! each FMU step, with a constant bias and white noise (velocity random walk). readme.md §Accelerometer gives the
//! equations and the source of the default noise figures (Groves 2013 §4.4).

use nalgebra::{UnitQuaternion, Vector3};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

pub use cislunar::constants::G0;

/// The accelerometer's error model.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Accelerometer {
    /// Constant bias b, chaser body axes, m/s².
    pub bias: Vector3<f64>,
    /// Velocity random walk σ_a (white specific-force noise density), m/s/√s.
    pub vrw: f64,
}

/// The three standard normal draws of one sample (drawn every step, usable or not, so the stream position
/// depends on the step count only).
pub fn draw(rng: &mut ChaCha8Rng) -> Vector3<f64> {
    Vector3::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal))
}

impl Accelerometer {
    /// Mean measured specific force over an interval `dt` in which the true mean non-gravitational acceleration
    /// was `f_i` (inertial axes) and the body attitude `q_ib` (body to inertial, at mid-interval):
    /// `f_m = C_BI f_i + b + σ_a/√Δt · n`, n the draws of [`draw`] (the mean over Δt of white noise of density
    /// σ_a has standard deviation σ_a/√Δt per axis).
    pub fn measure(&self, f_i: &Vector3<f64>, q_ib: &UnitQuaternion<f64>, dt: f64, n: &Vector3<f64>) -> Vector3<f64> {
        q_ib.inverse() * f_i + self.bias + n * (self.vrw / dt.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// Without noise the measurement is the inertial force rotated into body axes plus the bias, exactly: a force
    /// along inertial x seen by a body turned +90° about z lies along body −y.
    #[test]
    fn noise_free_measurement_is_the_rotated_force_plus_bias() {
        let acc = Accelerometer { bias: Vector3::new(1e-4, -2e-4, 3e-4), vrw: 0.0 };
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
        let f = acc.measure(&Vector3::new(2e-3, 0.0, 0.0), &q, 1.0, &Vector3::new(5.0, 5.0, 5.0));
        let expected = Vector3::new(1e-4, -2e-4 - 2e-3, 3e-4);
        assert!((f - expected).norm() < 1e-18, "{f} vs {expected}");
    }

    /// The noise of a Δt-mean has per-axis standard deviation σ_a/√Δt: over n samples of a zero force the sample
    /// mean is the bias within 5 σ/√n and the sample variance σ² within 5 σ² √(2/n) (standard errors of a normal
    /// sample's mean and variance), for two step lengths.
    #[test]
    fn noise_has_the_specified_velocity_random_walk() {
        let vrw = 0.03 / 60.0;
        let acc = Accelerometer { bias: Vector3::new(30e-6, -30e-6, 15e-6) * G0, vrw };
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let n = 20_000;
        for dt in [1.0, 60.0] {
            let sigma = vrw / f64::sqrt(dt);
            let samples: Vec<Vector3<f64>> = (0..n)
                .map(|_| acc.measure(&Vector3::zeros(), &UnitQuaternion::identity(), dt, &draw(&mut rng)))
                .collect();
            let nf = n as f64;
            let mean = samples.iter().sum::<Vector3<f64>>() / nf;
            for k in 0..3 {
                let var = samples.iter().map(|s| (s[k] - mean[k]).powi(2)).sum::<f64>() / (nf - 1.0);
                assert!((mean[k] - acc.bias[k]).abs() < 5.0 * sigma / nf.sqrt(), "dt {dt}: mean {mean}");
                assert!((var - sigma * sigma).abs() < 5.0 * sigma * sigma * (2.0 / nf).sqrt(), "dt {dt}: var {var}");
            }
        }
    }
}
