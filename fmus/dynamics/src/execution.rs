//! Burn execution errors of the chaser's impulses (readme.md §Burn execution errors; paper §5.1.1: a 0.5 %
//! magnitude error on the HP0 manoeuvre).
//!
//! Impulse k is applied as `Δv_applied = (1 + σ_m ξ₀) · Rot(σ_p (ξ₁ ê₁ + ξ₂ ê₂)) · Δv_cmd`, with ξ₀, ξ₁, ξ₂
//! independent standard normal draws, ê₁, ê₂ unit vectors perpendicular to Δv_cmd and Rot(θ) the rotation by the
//! rotation vector θ: the magnitude error is σ_m relative (1σ), and the pointing error is σ_p per perpendicular
//! axis (1σ), so the angle between applied and commanded directions is |θ| (Rayleigh-distributed with scale σ_p).

use nalgebra::{UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// The execution-error model and its generator (part of the FMU state, so a restored state replays the draws).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Execution {
    /// Relative magnitude error, 1σ.
    pub sigma_mag: f64,
    /// Pointing error per axis perpendicular to the impulse, 1σ, rad.
    pub sigma_point: f64,
    rng: ChaCha8Rng,
}

impl Execution {
    /// The model with generator ChaCha8 `seed_from_u64(seed)`, `set_stream(stream)`.
    pub fn new(sigma_mag: f64, sigma_point: f64, seed: u64, stream: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(stream);
        Self { sigma_mag, sigma_point, rng }
    }

    /// The impulse applied for the commanded `dv`. Every call draws exactly three normals, whatever σ and `dv`,
    /// so the errors of impulse k depend only on the seed, the stream and k. With σ = 0 the result is `dv` itself.
    pub fn apply(&mut self, dv: &Vector3<f64>) -> Vector3<f64> {
        let xi: [f64; 3] = std::array::from_fn(|_| self.rng.sample(StandardNormal));
        let mut out = *dv;
        let norm = dv.norm();
        if self.sigma_point > 0.0 && norm > 0.0 {
            let u = dv / norm;
            let e1 = u.cross(&Vector3::ith(u.iamin(), 1.0)).normalize();
            let e2 = u.cross(&e1);
            out = UnitQuaternion::from_scaled_axis((e1 * xi[1] + e2 * xi[2]) * self.sigma_point) * out;
        }
        if self.sigma_mag > 0.0 {
            out *= 1.0 + self.sigma_mag * xi[0];
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The commanded impulses of the statistics: unit-scale vectors in varied directions.
    fn commanded(k: usize) -> Vector3<f64> {
        let a = k as f64;
        Vector3::new((0.7 * a).sin(), (1.3 * a).cos(), 0.2 + (0.4 * a).sin()) * (0.01 + 0.1 * (k % 7) as f64)
    }

    /// |Δv_applied| / |Δv_cmd| = 1 + σ_m ξ₀: over n draws the sample mean is 1 within 5 σ_m/√n and the sample
    /// standard deviation is σ_m within 5 σ_m/√(2n) (the standard errors of a normal sample's mean and sd).
    #[test]
    fn magnitude_ratio_has_the_configured_mean_and_sigma() {
        let (sigma, n) = (0.005, 20_000);
        let mut ex = Execution::new(sigma, 0.0, 7, 3);
        let ratios: Vec<f64> = (0..n)
            .map(|k| {
                let dv = commanded(k);
                let out = ex.apply(&dv);
                assert!(out.normalize().dot(&dv.normalize()) > 1.0 - 1e-15, "σ_point = 0 keeps the direction");
                out.norm() / dv.norm()
            })
            .collect();
        let mean = ratios.iter().sum::<f64>() / n as f64;
        let sd = (ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        let nf = n as f64;
        assert!((mean - 1.0).abs() < 5.0 * sigma / nf.sqrt(), "mean ratio {mean}");
        assert!((sd - sigma).abs() < 5.0 * sigma / (2.0 * nf).sqrt(), "sd {sd} vs {sigma}");
    }

    /// The pointing error θ (angle applied ↔ commanded) is |σ_p (ξ₁ ê₁ + ξ₂ ê₂)|: θ²/σ_p² is χ² with 2 degrees
    /// of freedom (mean 2, sd 2), and θ is Rayleigh with median σ_p √(2 ln 2). The magnitude is kept.
    #[test]
    fn pointing_angle_follows_the_rayleigh_distribution() {
        let (sigma, n) = (0.01, 20_000);
        let mut ex = Execution::new(0.0, sigma, 11, 0);
        let mut theta: Vec<f64> = (0..n)
            .map(|k| {
                let dv = commanded(k);
                let out = ex.apply(&dv);
                assert!((out.norm() - dv.norm()).abs() < 1e-15, "σ_mag = 0 keeps |Δv|");
                dv.angle(&out)
            })
            .collect();
        let nf = n as f64;
        let chi2 = theta.iter().map(|t| (t / sigma).powi(2)).sum::<f64>() / nf;
        assert!((chi2 - 2.0).abs() < 5.0 * 2.0 / nf.sqrt(), "mean θ²/σ² = {chi2}");
        theta.sort_by(f64::total_cmp);
        // The sample median's standard error: 1 / (2 f(m) √n), f(m) = (m/σ²) e^{−m²/2σ²} = √(2 ln 2)/(2σ).
        let median = theta[n / 2];
        let expected = sigma * (2.0 * 2f64.ln()).sqrt();
        let se = sigma / ((2.0 * 2f64.ln()).sqrt() * nf.sqrt());
        assert!((median - expected).abs() < 5.0 * se, "median {median} vs {expected}");
    }

    /// σ = 0: the applied impulse is the commanded one, bit for bit, and the stream still advances by three draws.
    #[test]
    fn zero_sigma_applies_the_command_exactly() {
        let mut ex = Execution::new(0.0, 0.0, 1, 0);
        for k in 0..100 {
            let dv = commanded(k);
            assert_eq!(ex.apply(&dv).map(f64::to_bits), dv.map(f64::to_bits));
        }
        let (mut a, mut b) = (Execution::new(0.0, 0.0, 1, 0), Execution::new(0.01, 0.01, 1, 0));
        a.apply(&commanded(0));
        b.apply(&commanded(0));
        a.sigma_mag = 0.01;
        a.sigma_point = 0.01;
        assert_eq!(a.apply(&commanded(1)), b.apply(&commanded(1)), "draws do not depend on σ");
    }

    /// Different streams (Monte Carlo runs) draw different errors; the same seed and stream the same ones.
    #[test]
    fn draws_depend_on_seed_and_stream() {
        let draw = |seed, stream| Execution::new(0.005, 0.01, seed, stream).apply(&commanded(3));
        assert_eq!(draw(5, 2), draw(5, 2));
        assert_ne!(draw(5, 2), draw(5, 3));
        assert_ne!(draw(5, 2), draw(6, 2));
    }
}
