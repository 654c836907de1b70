//! Monodromy eigen-spectrum and the stable, unstable and centre directions carried along the orbit by the STM
//! (paper §2.3, Fig. 2).
//!
//! For a periodic CR3BP orbit the monodromy M = Φ(T, 0) has the reciprocal pairs (λ_u, 1/λ_u), the trivial pair
//! at 1 and a centre pair e^{±iθ}. The directions at t = 0 are eigenvectors (null vectors of M − λI from an SVD);
//! at time t they are `v(t) = Φ(t, 0) v(0)` — for the unstable one this is the monodromy eigenvector of the orbit
//! started at t (Floquet). For the ephemeris orbit (quasi-periodic) the same construction is applied to the
//! one-revolution STM, expressed in the instantaneous synodic frame ([`synodic_to_mci`]; see
//! [`crate::holding::local_spectrum`]): its eigenvalues are then close to the CR3BP ones.

use crate::cr3bp::SynodicMap;
use crate::frames::Lvlh;
use nalgebra::{Complex, Matrix6, Vector3, Vector6};

/// Eigen-decomposition of a monodromy matrix.
#[derive(Debug, Clone)]
pub struct Spectrum {
    /// All six eigenvalues (Schur), sorted by decreasing modulus.
    pub eigenvalues: Vec<Complex<f64>>,
    /// Real eigenvalue of largest modulus and its eigenvector (unit norm, in the matrix's variables).
    pub lambda_u: f64,
    pub unstable: Vector6<f64>,
    /// Real eigenvalue of smallest modulus and its eigenvector.
    pub lambda_s: f64,
    pub stable: Vector6<f64>,
    /// Complex eigenvalue on the unit circle with the largest angle (the centre pair, not the trivial pair) and
    /// the real and imaginary parts of its eigenvector, phased so that the real part has the largest position
    /// norm. Holding points take another state of the same plane, see [`crate::holding::centre_towards`].
    pub lambda_c: Complex<f64>,
    pub centre_re: Vector6<f64>,
    pub centre_im: Vector6<f64>,
    /// Largest |M v − λ v| over the three eigenvectors (a check of the decomposition).
    pub residual: f64,
}

/// Why the decomposition failed.
#[derive(Debug, Clone, PartialEq)]
pub enum EigenError {
    NoUnstablePair { moduli: Vec<f64> },
    NoCentrePair { moduli: Vec<f64> },
}

impl std::fmt::Display for EigenError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoUnstablePair { moduli } => {
                write!(f, "monodromy has no real unstable eigenvalue (moduli {moduli:?})")
            }
            Self::NoCentrePair { moduli } => write!(f, "monodromy has no complex centre pair (moduli {moduli:?})"),
        }
    }
}

impl std::error::Error for EigenError {}

fn null_vector_real(m: &Matrix6<f64>, lambda: f64) -> Vector6<f64> {
    let a = m - Matrix6::identity() * lambda;
    let svd = a.svd(false, true);
    let vt = svd.v_t.expect("v_t requested");
    let k = (0..6).min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j])).unwrap();
    let v: Vector6<f64> = vt.row(k).transpose();
    // Deterministic sign: largest component positive.
    let imax = v.iamax();
    if v[imax] < 0.0 {
        -v
    } else {
        v
    }
}

fn null_vector_complex(m: &Matrix6<f64>, lambda: Complex<f64>) -> Vector6<Complex<f64>> {
    let a = m.map(|x| Complex::new(x, 0.0)) - Matrix6::<Complex<f64>>::identity() * lambda;
    let svd = a.svd(false, true);
    let vt = svd.v_t.expect("v_t requested");
    let k = (0..6).min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j])).unwrap();
    vt.row(k).adjoint()
}

impl Spectrum {
    /// Decomposes `m` (variables of comparable scale, e.g. non-dimensional).
    pub fn new(m: &Matrix6<f64>) -> Result<Self, EigenError> {
        let mut ev: Vec<Complex<f64>> = m.complex_eigenvalues().iter().copied().collect();
        ev.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
        let moduli: Vec<f64> = ev.iter().map(|z| z.norm()).collect();
        let is_real = |z: &Complex<f64>| z.im.abs() <= 1e-9 * z.norm().max(1.0);
        let u = ev
            .iter()
            .find(|z| is_real(z) && z.norm() > 1.0 + 1e-3)
            .ok_or(EigenError::NoUnstablePair { moduli: moduli.clone() })?;
        let s = ev
            .iter()
            .rev()
            .find(|z| is_real(z) && z.norm() < 1.0 - 1e-3)
            .ok_or(EigenError::NoUnstablePair { moduli: moduli.clone() })?;
        let c = ev
            .iter()
            .filter(|z| !is_real(z) && (z.norm() - 1.0).abs() < 1e-3 && z.im > 0.0)
            .max_by(|a, b| a.arg().total_cmp(&b.arg()))
            .ok_or(EigenError::NoCentrePair { moduli })?;
        let (lambda_u, lambda_s, lambda_c) = (u.re, s.re, *c);
        let unstable = null_vector_real(m, lambda_u);
        let stable = null_vector_real(m, lambda_s);
        let vc = null_vector_complex(m, lambda_c);
        // Phase e^{iφ} maximising |Re(e^{iφ} v)_pos|² = a cos²φ + b sin²φ − 2c sinφ cosφ (closed form).
        let (re, im) = (vc.map(|z| z.re), vc.map(|z| z.im));
        let (pr, pi) = (re.fixed_rows::<3>(0).into_owned(), im.fixed_rows::<3>(0).into_owned());
        let (a, b, cc) = (pr.norm_squared(), pi.norm_squared(), pr.dot(&pi));
        let phi = 0.5 * (-2.0 * cc).atan2(a - b);
        let (sp, cp) = phi.sin_cos();
        let mut centre_re = re * cp - im * sp;
        let mut centre_im = re * sp + im * cp;
        let norm = centre_re.norm();
        centre_re /= norm;
        centre_im /= norm;
        let cres = {
            let v = vc.map(|z| z);
            (m.map(|x| Complex::new(x, 0.0)) * v - v * lambda_c).norm() / v.norm()
        };
        let residual =
            ((m * unstable - unstable * lambda_u).norm()).max((m * stable - stable * lambda_s).norm()).max(cres);
        Ok(Self { eigenvalues: ev, lambda_u, unstable, lambda_s, stable, lambda_c, centre_re, centre_im, residual })
    }

    /// Angle of the centre pair, rad per period.
    pub fn centre_angle(&self) -> f64 {
        self.lambda_c.arg()
    }
}

/// Jacobian of the synodic → MCI map of [`SynodicMap`] with axes `c` at the instant considered:
/// `δr = c LU δρ`, `δv = c (VU δρ̇ + ω × LU δρ)`, ω = ẑ/TU. Used to express the one-revolution STM of the
/// ephemeris orbit in the instantaneous Earth–Moon synodic frame, `Φ_syn = D(t₁)⁻¹ Φ_MCI D(t₀)`: in the inertial
/// frame the STM also carries the frame rotation over one revolution (≈ 87°), which moves the eigenvalues.
pub fn synodic_to_mci(c: &nalgebra::Matrix3<f64>) -> Matrix6<f64> {
    use crate::cr3bp::{LU, TU, VU};
    let w = Vector3::new(0.0, 0.0, 1.0 / TU).cross_matrix();
    let mut d = Matrix6::zeros();
    d.fixed_view_mut::<3, 3>(0, 0).copy_from(&(c * LU));
    d.fixed_view_mut::<3, 3>(3, 0).copy_from(&(c * w * LU));
    d.fixed_view_mut::<3, 3>(3, 3).copy_from(&(c * VU));
    d
}

/// Position and velocity parts of a direction, each as a unit vector with its magnitude, in one set of axes.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Parts {
    pub pos: [f64; 3],
    pub vel: [f64; 3],
    pub pos_norm: f64,
    pub vel_norm: f64,
}

impl Parts {
    fn of(p: Vector3<f64>, v: Vector3<f64>) -> Self {
        let (pn, vn) = (p.norm(), v.norm());
        let unit = |x: Vector3<f64>, n: f64| if n > 0.0 { (x / n).into() } else { [0.0; 3] };
        Self { pos: unit(p, pn), vel: unit(v, vn), pos_norm: pn, vel_norm: vn }
    }
}

/// A synodic-frame direction `dir` (non-dimensional) of the orbit state `s` (non-dimensional, synodic) at FMU
/// time `t`, split into position and velocity parts in synodic axes (non-dimensional) and in the target's
/// LVLH (SI, relative velocity as seen in LVLH), through the rotating ↔ MCI map `map`. `accel` is the target's
/// MCI acceleration (for the LVLH rate).
pub fn direction_parts(
    map: &SynodicMap,
    t: f64,
    s: &Vector6<f64>,
    dir: &Vector6<f64>,
    accel: &Vector3<f64>,
) -> (Parts, Parts) {
    let syn = Parts::of(dir.fixed_rows::<3>(0).into_owned(), dir.fixed_rows::<3>(3).into_owned());
    let (r, v) = map.to_mci(t, s);
    // The map is affine in the state, so the difference of images is the exact linear image of `dir`.
    let (r2, v2) = map.to_mci(t, &(s + dir));
    let lvlh = Lvlh::new(&r, &v, accel);
    let (xl, vl) = lvlh.to_lvlh(&(r2 - r), &(v2 - v));
    (syn, Parts::of(xl, vl))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cr3bp::{NRHO_7D, NRHO_9_2};
    use crate::periodic::monodromy;

    #[test]
    fn nrho_monodromy_spectrum_matches_astro_table() {
        for (o, lu, theta_deg) in [(NRHO_9_2, -2.189246, 46.9), (NRHO_7D, -2.641828, 53.4)] {
            let m = monodromy(&o, 1e-13).unwrap();
            let s = Spectrum::new(&m).unwrap();
            assert!((s.lambda_u - lu).abs() < 5e-6, "λ_u = {}", s.lambda_u);
            assert!((s.lambda_u * s.lambda_s - 1.0).abs() < 1e-6, "reciprocal pair {} {}", s.lambda_u, s.lambda_s);
            assert!((s.lambda_c.norm() - 1.0).abs() < 1e-6);
            assert!((s.centre_angle().to_degrees() - theta_deg).abs() < 0.05, "θ = {}", s.centre_angle().to_degrees());
            assert!(s.residual < 1e-8, "eigen residual {}", s.residual);
            // Symplectic structure: det M = 1.
            assert!((m.determinant() - 1.0).abs() < 1e-7);
        }
    }
}
