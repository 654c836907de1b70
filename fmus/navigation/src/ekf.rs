//! The vision navigation EKF (paper §4.1): state v = [x, ẋ, δq, δω_C] (eq. 25, 13 numbers) with a
//! **multiplicative attitude error**: the filter carries δq as a unit quaternion and a 13-dimensional error
//! covariance over e = [δx, δẋ, θ, δ(δω), δk], where the true relative attitude is `δq = δq̂ ⊗ exp(θ/2)` (θ a small
//! rotation in chaser axes). After each update θ is folded into δq̂ (so δq̂ stays unit) and reset to zero.
//! k is the **thrust scale factor** (readme §Thrust scale factor), an addition to the paper's state: the chaser's
//! acceleration is `(1 + k) a_C` for the commanded a_C, k a random walk. With `P_kk = 0` and no k process noise
//! the filter is the paper's 13-state filter (k stays at its initial value, 0).
//!
//! - Prediction: eq. (13) without perturbations, `ẍ = Ξ(t) x` with Ξ from eq. (14) (held over a filter step:
//!   the target's position relative to Earth and Moon is an onboard input), propagated exactly by the matrix
//!   exponential series, forced by the commanded acceleration scaled by (1 + k) (eq. 15); the relative attitude by
//!   `δq̇ = ½ δq ⊗ δω_C` and eq. (12) with the chaser's known control torque `n_C = I_C α_C` (α_C the commanded
//!   angular acceleration, as the plant applies it) and no disturbance torques, RK4, with the target rate
//!   `ω_T = R_TCᵀ (ω_C − δω_C)` from the onboard gyro rate ω_C.
//! - Measurement: eqs. (26)–(30) through [`cislunar_vision::StereoRig`] with `ρ_C = R_TC P − ᶜAᴵ x`.
//! - Update: per-marker χ² gate on the 4-dof innovation, then one batch update of the accepted markers in
//!   information form (13×13 Cholesky, no 4m×4m inverse).

use cislunar_vision::StereoRig;
use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Dimension of the error state e = [δx, δẋ, θ, δ(δω), δk].
pub const N: usize = 13;
pub type MatN = SMatrix<f64, N, N>;
pub type VecN = SVector<f64, N>;
type Mat6 = SMatrix<f64, 6, 6>;

/// Error-state index blocks, and the index of the thrust scale factor k.
pub const IX: usize = 0;
pub const IV: usize = 3;
pub const ITH: usize = 6;
pub const IW: usize = 9;
pub const IK: usize = 12;

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

/// Eq. (14): `Ξ = −(μ_E/r_TE³ + μ_M/r_TM³) I + 3 μ_E/r_TE³ r̂_TE r̂_TEᵀ + 3 μ_M/r_TM³ r̂_TM r̂_TMᵀ`, from the target
/// position relative to the Moon (`r_t`) and the Earth position relative to the Moon (`earth_r`).
pub fn xi(r_t: &Vector3<f64>, earth_r: &Vector3<f64>) -> Matrix3<f64> {
    use cislunar::constants::{GM_EARTH, GM_MOON};
    let term = |mu: f64, r: Vector3<f64>| {
        let n = r.norm();
        let k = mu / (n * n * n);
        let u = r / n;
        (u * u.transpose()) * (3.0 * k) - Matrix3::identity() * k
    };
    term(GM_EARTH, r_t - earth_r) + term(GM_MOON, *r_t)
}

/// Eq. (12): relative angular acceleration in chaser axes, written term by term as printed, with `r` = R_TC and
/// the torques n_C (chaser axes) and n_T (target axes).
#[allow(clippy::too_many_arguments)]
pub fn eq12(
    r: &Matrix3<f64>,
    dw: &Vector3<f64>,
    w_t: &Vector3<f64>,
    i_c: &Matrix3<f64>,
    i_c_inv: &Matrix3<f64>,
    i_t: &Matrix3<f64>,
    i_t_inv: &Matrix3<f64>,
    n_c: &Vector3<f64>,
    n_t: &Vector3<f64>,
) -> Vector3<f64> {
    let rw = r * w_t;
    let d = r.transpose() * i_c * r - i_t;
    let brace = -dw.cross(&(i_c * dw)) - dw.cross(&(i_c * rw)) + i_c * dw.cross(&rw) - rw.cross(&(i_c * dw)) + n_c
        - r * (d * i_t_inv * (n_t - w_t.cross(&(i_t * w_t))) + w_t.cross(&(d * w_t)))
        - r * n_t;
    i_c_inv * brace
}

/// The filter's fixed model: camera rig, markers, inertias, noise.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FilterModel {
    pub rig: StereoRig,
    pub markers: Vec<Vector3<f64>>,
    pub i_c: Matrix3<f64>,
    pub i_t: Matrix3<f64>,
    pub i_c_inv: Matrix3<f64>,
    pub i_t_inv: Matrix3<f64>,
    /// Pixel noise σ (px) of the measurement model, R = σ² I.
    pub sigma_pix: f64,
    /// White-noise acceleration PSD (m²/s³) and angular-acceleration PSD (rad²/s³).
    pub q_acc: f64,
    pub q_alpha: f64,
    /// Random-walk PSD of the thrust scale factor k (1/s).
    pub q_thrust_scale: f64,
    /// χ²₄ gate on a marker's normalised innovation squared.
    pub gate: f64,
}

/// Onboard knowledge held over a filter step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Onboard {
    /// Chaser attitude q_IC (attitude determination).
    pub q_c: UnitQuaternion<f64>,
    /// Chaser body rate (gyro), chaser axes.
    pub w_c: Vector3<f64>,
    /// Eq. (14) at the target position.
    pub xi: Matrix3<f64>,
    /// Commanded chaser acceleration, MCI, held over the step (eq. 15: ẍ = Ξ x + a_C, here with a_C scaled by
    /// the estimated 1 + k).
    pub a_c: Vector3<f64>,
    /// Known commanded chaser angular acceleration α_C, chaser axes, held over the step: the plant adds it to
    /// ω̇_C, i.e. eq. (12) with the control torque n_C = I_C α_C.
    pub alpha_c: Vector3<f64>,
}

/// Estimate and error covariance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    pub x: Vector3<f64>,
    pub v: Vector3<f64>,
    pub dq: UnitQuaternion<f64>,
    pub dw: Vector3<f64>,
    /// Thrust scale factor: the chaser's acceleration is (1 + k) times the commanded one.
    pub k: f64,
    pub p: MatN,
}

/// What an update did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct UpdateReport {
    pub used: usize,
    pub gated: usize,
    pub invalid: usize,
    /// Normalised innovation squared of the accepted batch and its degrees of freedom (4 × used).
    pub nis: f64,
    pub dof: usize,
}

impl FilterModel {
    /// δω̇_C from eq. (12) with the chaser control torque n_C = I_C α_C and no target torque, with
    /// ω_T = R_TCᵀ (ω_C − δω_C).
    pub fn dw_rate(
        &self,
        dq: &UnitQuaternion<f64>,
        dw: &Vector3<f64>,
        w_c: &Vector3<f64>,
        alpha_c: &Vector3<f64>,
    ) -> Vector3<f64> {
        let r = cislunar::relative::target_to_chaser(dq);
        let w_t = r.transpose() * (w_c - dw);
        let n_c = self.i_c * alpha_c;
        eq12(&r, dw, &w_t, &self.i_c, &self.i_c_inv, &self.i_t, &self.i_t_inv, &n_c, &Vector3::zeros())
    }

    /// Continuous-time error-state Jacobian of the rotational block (θ, δω), 6×6 (the known α_C of
    /// [`Self::dw_rate`] adds a state-independent term, so it does not appear here).
    ///
    /// With u = ω_C − δω = R ω_T and J = R I_T Rᵀ (target inertia in chaser axes), eq. (12) torque-free equals
    /// `δω̇ = ω̇_C + δω × u + J⁻¹ (u × J u)`; with R = (I − [θ×]) R̂ this gives
    /// `∂/∂θ = J⁻¹(−[(Ĵh)×] + Ĵ[h×] + [u×]([(Ĵu)×] − Ĵ[u×]))`, h = J⁻¹(u × J u), and
    /// `∂/∂δω = −[u×] − [δω×] − J⁻¹([u×]J − [(Ju)×])`; kinematics `θ̇ = −[δω×]θ + Δδω`.
    pub fn rot_jacobian(&self, dq: &UnitQuaternion<f64>, dw: &Vector3<f64>, w_c: &Vector3<f64>) -> Mat6 {
        let r = cislunar::relative::target_to_chaser(dq);
        let j = r * self.i_t * r.transpose();
        let j_inv = r * self.i_t_inv * r.transpose();
        let u = w_c - dw;
        let h = j_inv * u.cross(&(j * u));
        let g_th = j_inv * (-skew(&(j * h)) + j * skew(&h) + skew(&u) * (skew(&(j * u)) - j * skew(&u)));
        let g_w = -skew(&u) - skew(dw) - j_inv * (skew(&u) * j - skew(&(j * u)));
        let mut f = Mat6::zeros();
        f.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-skew(dw)));
        f.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
        f.fixed_view_mut::<3, 3>(3, 0).copy_from(&g_th);
        f.fixed_view_mut::<3, 3>(3, 3).copy_from(&g_w);
        f
    }

    /// One RK4 step of the rotational state (δq, δω) together with its 6×6 error-state transition matrix
    /// (Φ̇ = F Φ, F from [`Self::rot_jacobian`] at each stage).
    fn rot_step(
        &self,
        dq: &UnitQuaternion<f64>,
        dw: &Vector3<f64>,
        w_c: &Vector3<f64>,
        alpha_c: &Vector3<f64>,
        dt: f64,
    ) -> (UnitQuaternion<f64>, Vector3<f64>, Mat6) {
        let rhs = |q: &Vector4<f64>, w: &Vector3<f64>, phi: &Mat6| {
            let uq = cislunar::attitude::from_xyzw(q);
            let dw_dot = self.dw_rate(&uq, w, w_c, alpha_c);
            (cislunar::attitude::quaternion_rate(q, w), dw_dot, self.rot_jacobian(&uq, w, w_c) * phi)
        };
        let (q0, w0, p0) = (cislunar::attitude::to_xyzw(dq), *dw, Mat6::identity());
        let (k1q, k1w, k1p) = rhs(&q0, &w0, &p0);
        let (k2q, k2w, k2p) = rhs(&(q0 + k1q * (dt / 2.0)), &(w0 + k1w * (dt / 2.0)), &(p0 + k1p * (dt / 2.0)));
        let (k3q, k3w, k3p) = rhs(&(q0 + k2q * (dt / 2.0)), &(w0 + k2w * (dt / 2.0)), &(p0 + k2p * (dt / 2.0)));
        let (k4q, k4w, k4p) = rhs(&(q0 + k3q * dt), &(w0 + k3w * dt), &(p0 + k3p * dt));
        let q1 = q0 + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (dt / 6.0);
        let w1 = w0 + (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (dt / 6.0);
        let p1 = p0 + (k1p + k2p * 2.0 + k3p * 2.0 + k4p) * (dt / 6.0);
        (cislunar::attitude::from_xyzw(&q1), w1, p1)
    }

    /// Propagates the estimate over `dt` and returns the error-state transition matrix: translation by the
    /// exact linear flow `exp(A dt)` of eq. (13), A = [[0, I], [Ξ, 0]] (‖Ξ‖dt² ≪ 1: five series terms are exact
    /// to round-off), forced by (1 + k) a_C, so that Φ's k column is the forced response Γ a_C of the commanded
    /// acceleration; rotation by RK4 on (δq, δω, Φ); k is constant over the step.
    pub fn propagate(&self, e: &mut Estimate, ob: &Onboard, dt: f64) -> MatN {
        let mut a = Mat6::zeros();
        a.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
        a.fixed_view_mut::<3, 3>(3, 0).copy_from(&ob.xi);
        // Φ = Σ (A dt)^k/k! and the forced response Γ = Σ (A dt)^k/k! · dt/(k+1) of the constant a_C.
        let mut phi_t = Mat6::identity();
        let mut gamma = Mat6::identity() * dt;
        let mut term = Mat6::identity();
        for k in 1..=5 {
            term = term * a * (dt / k as f64);
            phi_t += term;
            gamma += term * (dt / (k + 1) as f64);
        }
        let (dq, dw, phi_r) = self.rot_step(&e.dq, &e.dw, &ob.w_c, &ob.alpha_c, dt);
        let forced_per_k = gamma.fixed_view::<6, 3>(0, 3) * ob.a_c;
        let xv =
            phi_t * SVector::<f64, 6>::new(e.x[0], e.x[1], e.x[2], e.v[0], e.v[1], e.v[2]) + forced_per_k * (1.0 + e.k);
        e.x = xv.fixed_rows::<3>(0).into_owned();
        e.v = xv.fixed_rows::<3>(3).into_owned();
        e.dq = dq;
        e.dw = dw;
        let mut phi = MatN::zeros();
        phi.fixed_view_mut::<6, 6>(0, 0).copy_from(&phi_t);
        phi.fixed_view_mut::<6, 1>(0, IK).copy_from(&forced_per_k);
        phi.fixed_view_mut::<6, 6>(6, 6).copy_from(&phi_r);
        phi[(IK, IK)] = 1.0;
        phi
    }

    /// Propagates estimate and covariance over `dt`: [`Self::propagate`], then `P = Φ P Φᵀ + Q` with white-noise
    /// (velocity, rate and thrust-scale random walk) Q, then [`bound_attitude_variance`].
    pub fn predict(&self, e: &mut Estimate, ob: &Onboard, dt: f64) {
        let phi = self.propagate(e, ob, dt);
        let mut q = MatN::zeros();
        for (i0, psd) in [(IX, self.q_acc), (ITH, self.q_alpha)] {
            for k in 0..3 {
                q[(i0 + k, i0 + k)] = psd * dt * dt * dt / 3.0;
                q[(i0 + k, i0 + 3 + k)] = psd * dt * dt / 2.0;
                q[(i0 + 3 + k, i0 + k)] = psd * dt * dt / 2.0;
                q[(i0 + 3 + k, i0 + 3 + k)] = psd * dt;
            }
        }
        q[(IK, IK)] = self.q_thrust_scale * dt;
        let p = phi * e.p * phi.transpose() + q;
        e.p = bound_attitude_variance((p + p.transpose()) * 0.5);
    }

    /// Predicted measurement of marker `i` and its 4×13 Jacobian, or `None` if the marker is predicted behind
    /// the camera.
    pub fn predict_marker(
        &self,
        e: &Estimate,
        a_ci: &Matrix3<f64>,
        i: usize,
    ) -> Option<([f64; 4], SMatrix<f64, 4, N>)> {
        let r_tc = cislunar::relative::target_to_chaser(&e.dq);
        let rp = r_tc * self.markers[i];
        let rho = rp - a_ci * e.x;
        let k = self.rig.to_camera(&rho);
        if !(k[2] > 0.0) {
            return None;
        }
        let dz = self.rig.d_pixels_d_rho(&rho);
        let mut h = SMatrix::<f64, 4, N>::zeros();
        h.fixed_view_mut::<4, 3>(0, IX).copy_from(&(dz * -a_ci));
        h.fixed_view_mut::<4, 3>(0, ITH).copy_from(&(dz * skew(&rp)));
        Some((self.rig.pixels(&k), h))
    }

    /// Measurement update with the stereo pixels of each marker (`None` or non-finite = not valid). If no
    /// marker is accepted, or the update would not be finite, the estimate is left as predicted. A thrust scale
    /// factor with zero variance (the paper filter: `P0.var_thrust_scale` and `Q.thrust_scale` 0) is known
    /// exactly: it is left out of the information form and stays as it is.
    pub fn update(&self, e: &mut Estimate, q_c: &UnitQuaternion<f64>, z: &[Option<[f64; 4]>]) -> UpdateReport {
        let a_ci = q_c.inverse().to_rotation_matrix().into_inner();
        let r_inv = 1.0 / (self.sigma_pix * self.sigma_pix);
        let mut rep = UpdateReport::default();
        // H = [H_x, 0, H_θ, 0]: only the x and θ columns are non-zero, so gate and accumulate on those six.
        const SEL: [usize; 6] = [IX, IX + 1, IX + 2, ITH, ITH + 1, ITH + 2];
        let p_r = SMatrix::<f64, 6, 6>::from_fn(|i, j| e.p[(SEL[i], SEL[j])]);
        let mut info_r = SMatrix::<f64, 6, 6>::zeros();
        let mut b_r = SVector::<f64, 6>::zeros();
        let mut nu2 = 0.0;
        for (i, zi) in z.iter().enumerate().take(self.markers.len()) {
            let Some(zm) = zi.filter(|p| p.iter().all(|c| c.is_finite())) else {
                rep.invalid += 1;
                continue;
            };
            let Some((zp, h)) = self.predict_marker(e, &a_ci, i) else {
                rep.gated += 1;
                continue;
            };
            let h_r = SMatrix::<f64, 4, 6>::from_fn(|r, c| h[(r, SEL[c])]);
            let nu = Vector4::from(zm) - Vector4::from(zp);
            let s = h_r * p_r * h_r.transpose() + nalgebra::Matrix4::identity() * (self.sigma_pix * self.sigma_pix);
            let d2 = match s.cholesky() {
                Some(c) => nu.dot(&c.solve(&nu)),
                None => f64::INFINITY,
            };
            if !(d2 <= self.gate) {
                rep.gated += 1;
                continue;
            }
            info_r += h_r.transpose() * h_r * r_inv;
            b_r += h_r.transpose() * nu * r_inv;
            nu2 += nu.norm_squared() * r_inv;
            rep.used += 1;
        }
        if rep.used == 0 {
            return rep;
        }
        let mut info = MatN::zeros();
        let mut b = VecN::zeros();
        for i in 0..6 {
            b[SEL[i]] = b_r[i];
            for j in 0..6 {
                info[(SEL[i], SEL[j])] = info_r[(i, j)];
            }
        }
        // A k known exactly has no row or column in P (its H column is zero too): a unit placeholder makes P
        // invertible without touching the other states' blocks, and is removed again below.
        let k_known = e.p[(IK, IK)] == 0.0;
        let mut p = e.p;
        if k_known {
            p[(IK, IK)] = 1.0;
        }
        let Some(p_inv) = p.cholesky().map(|c| c.inverse()) else {
            return UpdateReport { gated: rep.gated + rep.used, used: 0, ..rep };
        };
        let Some(mut p_new) = (p_inv + info).cholesky().map(|c| c.inverse()) else {
            return UpdateReport { gated: rep.gated + rep.used, used: 0, ..rep };
        };
        if k_known {
            p_new.row_mut(IK).fill(0.0);
            p_new.column_mut(IK).fill(0.0);
        }
        let dx = p_new * b;
        // Woodbury: νᵀ S⁻¹ ν = νᵀR⁻¹ν − bᵀ P⁺ b.
        let nis = nu2 - b.dot(&dx);
        if !(dx.iter().all(|c| c.is_finite()) && p_new.iter().all(|c| c.is_finite())) {
            return UpdateReport { gated: rep.gated + rep.used, used: 0, ..rep };
        }
        e.x += dx.fixed_rows::<3>(IX);
        e.v += dx.fixed_rows::<3>(IV);
        e.dq *= UnitQuaternion::from_scaled_axis(dx.fixed_rows::<3>(ITH).into_owned());
        e.dw += dx.fixed_rows::<3>(IW);
        e.k += dx[IK];
        e.p = (p_new + p_new.transpose()) * 0.5;
        rep.nis = nis;
        rep.dof = 4 * rep.used;
        rep
    }
}

/// Caps the variance of each attitude-error angle θ_i at π² (an attitude error is at most π about any axis, so a
/// larger variance means nothing and, grown without bound over a long coast, overflows): row and column i are
/// scaled by π/σ_i, a congruence D P D with a positive diagonal D, so P stays symmetric positive semi-definite
/// and the correlations are kept. A P within the bound is returned unchanged, bit for bit.
pub fn bound_attitude_variance(mut p: MatN) -> MatN {
    const MAX: f64 = std::f64::consts::PI * std::f64::consts::PI;
    for i in ITH..ITH + 3 {
        let var = p[(i, i)];
        if var > MAX {
            let s = (MAX / var).sqrt();
            p.row_mut(i).scale_mut(s);
            p.column_mut(i).scale_mut(s);
        }
    }
    p
}

impl Estimate {
    /// Error state e = truth ⊖ estimate: [x − x̂, ẋ − ẋ̂, θ with δq = δq̂ ⊗ exp(θ/2), δω − δω̂, k − k̂].
    pub fn error(
        &self,
        x: &Vector3<f64>,
        v: &Vector3<f64>,
        dq: &UnitQuaternion<f64>,
        dw: &Vector3<f64>,
        k: f64,
    ) -> VecN {
        let mut e = VecN::zeros();
        e.fixed_rows_mut::<3>(IX).copy_from(&(x - self.x));
        e.fixed_rows_mut::<3>(IV).copy_from(&(v - self.v));
        e.fixed_rows_mut::<3>(ITH).copy_from(&(self.dq.inverse() * dq).scaled_axis());
        e.fixed_rows_mut::<3>(IW).copy_from(&(dw - self.dw));
        e[IK] = k - self.k;
        e
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use cislunar::attitude::{euler_rate, from_xyzw, quaternion_rate, to_xyzw};
    use cislunar::constants::{GM_EARTH, GM_MOON};

    pub(crate) fn model() -> FilterModel {
        let i_c = Matrix3::new(3.75e4, 120.0, -80.0, 120.0, 3.2e4, 40.0, -80.0, 40.0, 1.5e4);
        let i_t = Matrix3::from_diagonal(&Vector3::new(1.39e6, 1.2e6, 1.07e5));
        FilterModel {
            rig: StereoRig {
                f_px: 0.03 / 5.5e-6,
                c: [1024.0, 1024.0],
                size: [2048.0, 2048.0],
                baseline: 1.0,
                mount_q: UnitQuaternion::from_euler_angles(0.02, -0.03, 0.1),
                mount_r: Vector3::new(0.1, 0.0, 0.2),
                fov_limit: true,
            },
            markers: cislunar_vision::random_markers(25, 3, cislunar_vision::PAPER_BOX.0, cislunar_vision::PAPER_BOX.1),
            i_c_inv: i_c.try_inverse().unwrap(),
            i_t_inv: i_t.try_inverse().unwrap(),
            i_c,
            i_t,
            sigma_pix: 1.0,
            q_acc: 1e-12,
            q_alpha: 1e-14,
            q_thrust_scale: 1e-6,
            gate: 18.47,
        }
    }

    /// A generic estimate: chaser 30 m from the target along its boresight, rotating relative to it.
    fn estimate(q_c: &UnitQuaternion<f64>) -> Estimate {
        let dq = UnitQuaternion::from_euler_angles(0.2, -0.1, 0.4);
        let x = -(q_c * Vector3::new(0.4, -0.2, 30.0));
        Estimate {
            x,
            v: Vector3::new(0.01, -0.02, 0.05),
            dq,
            dw: Vector3::new(0.02, -0.015, 0.01),
            k: 0.05,
            p: MatN::identity() * 1e-3,
        }
    }

    fn onboard() -> Onboard {
        let r_t = Vector3::new(3.0e6, -1.0e7, -6.9e7);
        let earth = Vector3::new(-3.2e8, -2.0e8, -0.5e8);
        Onboard {
            q_c: UnitQuaternion::from_euler_angles(-0.3, 0.6, 1.1),
            w_c: Vector3::new(0.03, -0.01, 0.02),
            xi: xi(&r_t, &earth),
            a_c: Vector3::zeros(),
            alpha_c: Vector3::new(1e-5, -2e-5, 4e-6),
        }
    }

    /// Applies an error-state perturbation to an estimate (the inverse of [`Estimate::error`]).
    fn perturb(e: &Estimate, d: &VecN) -> Estimate {
        let mut p = e.clone();
        p.x += d.fixed_rows::<3>(IX);
        p.v += d.fixed_rows::<3>(IV);
        p.dq = e.dq * UnitQuaternion::from_scaled_axis(d.fixed_rows::<3>(ITH).into_owned());
        p.dw += d.fixed_rows::<3>(IW);
        p.k += d[IK];
        p
    }

    #[test]
    fn known_control_adds_its_forced_response() {
        let m = model();
        let ob0 = onboard();
        let ob = Onboard { a_c: Vector3::new(2e-4, -1e-4, 3e-4), ..ob0 };
        let e0 = estimate(&ob0.q_c);
        let (mut e1, mut e2) = (e0.clone(), e0.clone());
        let dt = 2.0;
        m.propagate(&mut e1, &ob0, dt);
        m.propagate(&mut e2, &ob, dt);
        // |Ξ| dt² ~ 1e-11: the forced response of the executed (1 + k) a is ½ (1 + k) a dt² and (1 + k) a dt to
        // that order.
        let a = ob.a_c * (1.0 + e0.k);
        assert!((e2.x - e1.x - a * (0.5 * dt * dt)).norm() < 1e-12);
        assert!((e2.v - e1.v - a * dt).norm() < 1e-12);
    }

    /// A known α_C changes the predicted δω by α_C dt and δq by the rotation ½ α_C dt² to first order (its
    /// coupling through eq. (12)'s gyroscopic terms is O(|ω| dt) smaller).
    #[test]
    fn known_angular_control_adds_its_forced_response() {
        let m = model();
        let ob0 = Onboard { alpha_c: Vector3::zeros(), w_c: Vector3::new(1e-4, -2e-4, 5e-5), ..onboard() };
        let ob = Onboard { alpha_c: Vector3::new(2e-5, -1e-5, 3e-5), ..ob0 };
        let mut e0 = estimate(&ob0.q_c);
        e0.dw = Vector3::new(1e-5, 2e-5, -1e-5);
        let (mut e1, mut e2) = (e0.clone(), e0.clone());
        let dt = 1.0;
        m.propagate(&mut e1, &ob0, dt);
        m.propagate(&mut e2, &ob, dt);
        let a = ob.alpha_c;
        assert!((e2.dw - e1.dw - a * dt).norm() < 1e-3 * (a * dt).norm(), "{:?}", e2.dw - e1.dw);
        let turn = (e1.dq.inverse() * e2.dq).scaled_axis();
        assert!((turn - a * (0.5 * dt * dt)).norm() < 1e-3 * (a * 0.5 * dt * dt).norm(), "{turn:?}");
    }

    #[test]
    fn xi_is_the_gradient_of_earth_and_moon_gravity() {
        let r_t = Vector3::new(3.0e6, -1.0e7, -6.9e7);
        let earth = Vector3::new(-3.2e8, -2.0e8, -0.5e8);
        let acc = |r: &Vector3<f64>| {
            let re = r - earth;
            -re * (GM_EARTH / re.norm().powi(3)) - r * (GM_MOON / r.norm().powi(3))
        };
        let m = xi(&r_t, &earth);
        for c in 0..3 {
            let h = 10.0;
            let mut d = Vector3::zeros();
            d[c] = h;
            let fd = (acc(&(r_t + d)) - acc(&(r_t - d))) / (2.0 * h);
            assert!((fd - m.column(c)).amax() < 1e-6 * m.amax(), "column {c}: {fd:?} vs {:?}", m.column(c));
        }
    }

    /// Eq. (12) against two independently propagated rigid bodies (eqs. 3–4; the chaser with a commanded angular
    /// acceleration α_C added to ω̇_C as the plant applies it, `cislunar::plant`) and eq. (11): the numerical
    /// derivative of δω_C = ω_C − R ω_T, torque-free and with α_C.
    #[test]
    fn eq12_matches_the_derivative_of_eq11_along_absolute_motion() {
        let m = model();
        let z = Vector3::zeros();
        for alpha in [z, Vector3::new(2e-4, -5e-4, 3e-4)] {
            let mut q_t = to_xyzw(&UnitQuaternion::from_euler_angles(0.3, 0.2, -0.5));
            let mut q_c = to_xyzw(&UnitQuaternion::from_euler_angles(-0.4, 0.1, 0.9));
            let mut w_t = Vector3::new(0.01, -0.03, 0.02);
            let mut w_c = Vector3::new(-0.02, 0.04, 0.015);
            let dw_of = |q_t: &Vector4<f64>, q_c: &Vector4<f64>, w_t: &Vector3<f64>, w_c: &Vector3<f64>| {
                let dq = cislunar::relative::delta_q(&from_xyzw(q_t), &from_xyzw(q_c));
                cislunar::relative::delta_omega(&dq, w_t, w_c)
            };
            // RK4 of both bodies with a tiny step, recording δω at t = 0, h, 2h.
            let h = 1e-3;
            let mut samples = vec![dw_of(&q_t, &q_c, &w_t, &w_c)];
            let mut at_mid = None;
            for step in 0..2 {
                for (q, w, j, ji, a) in
                    [(&mut q_t, &mut w_t, m.i_t, m.i_t_inv, z), (&mut q_c, &mut w_c, m.i_c, m.i_c_inv, alpha)]
                {
                    let f =
                        |q: &Vector4<f64>, w: &Vector3<f64>| (quaternion_rate(q, w), euler_rate(&j, &ji, w, &z) + a);
                    let (a1, b1) = f(q, w);
                    let (a2, b2) = f(&(*q + a1 * h / 2.0), &(*w + b1 * h / 2.0));
                    let (a3, b3) = f(&(*q + a2 * h / 2.0), &(*w + b2 * h / 2.0));
                    let (a4, b4) = f(&(*q + a3 * h), &(*w + b3 * h));
                    *q += (a1 + a2 * 2.0 + a3 * 2.0 + a4) * (h / 6.0);
                    *w += (b1 + b2 * 2.0 + b3 * 2.0 + b4) * (h / 6.0);
                }
                if step == 0 {
                    at_mid = Some((q_t, q_c, w_t, w_c));
                }
                samples.push(dw_of(&q_t, &q_c, &w_t, &w_c));
            }
            let fd = (samples[2] - samples[0]) / (2.0 * h);
            let (qt, qc, wt, wc) = at_mid.unwrap();
            let dq = cislunar::relative::delta_q(&from_xyzw(&qt), &from_xyzw(&qc));
            let r = cislunar::relative::target_to_chaser(&dq);
            let n_c = m.i_c * alpha;
            let got = eq12(&r, &samples[1], &wt, &m.i_c, &m.i_c_inv, &m.i_t, &m.i_t_inv, &n_c, &z);
            assert!((got - fd).amax() < 1e-8 * fd.amax().max(1e-6), "α {alpha:?}: eq12 {got:?} vs fd {fd:?}");
            // And the filter's form with ω_T recovered from the gyro rate.
            assert!((m.dw_rate(&dq, &samples[1], &wc, &alpha) - got).amax() < 1e-15);
        }
    }

    #[test]
    fn rotational_jacobian_matches_finite_differences_of_eq12() {
        let m = model();
        let ob = onboard();
        let e = estimate(&ob.q_c);
        let f = m.rot_jacobian(&e.dq, &e.dw, &ob.w_c);
        let g = |d: &VecN| {
            let p = perturb(&e, d);
            m.dw_rate(&p.dq, &p.dw, &ob.w_c, &ob.alpha_c)
        };
        for j in 0..6 {
            let h = 1e-6;
            let mut d = VecN::zeros();
            d[ITH + j] = h;
            let fd = (g(&d) - g(&-d)) / (2.0 * h);
            let an = f.fixed_view::<3, 1>(3, j).into_owned();
            assert!((fd - an).amax() < 1e-7 * (1e-6 + an.amax()), "column {j}: fd {fd:?} vs analytic {an:?}");
        }
    }

    /// Φ against the propagated difference of a perturbed and the nominal estimate (all 13 columns, with a
    /// commanded acceleration so that the thrust scale factor's column Γ a_C is non-zero); without one, k is
    /// decoupled: its column is the unit vector.
    #[test]
    fn transition_matrix_matches_finite_differences_of_the_prediction() {
        let m = model();
        let ob = Onboard { a_c: Vector3::new(2e-4, -1e-4, 3e-4), ..onboard() };
        let e = estimate(&ob.q_c);
        let dt = 1.0;
        let mut nominal = e.clone();
        let phi = m.propagate(&mut nominal, &ob, dt);
        assert!(phi.fixed_view::<6, 1>(0, IK).amax() > 1e-4, "k column {:?}", phi.column(IK));
        for j in 0..N {
            let h = if j < 6 || j == IK { 1e-3 } else { 1e-6 };
            let col = |s: f64| {
                let mut d = VecN::zeros();
                d[j] = s * h;
                let mut p = perturb(&e, &d);
                m.propagate(&mut p, &ob, dt);
                p.error(&nominal.x, &nominal.v, &nominal.dq, &nominal.dw, nominal.k) * -1.0
            };
            let fd = (col(1.0) - col(-1.0)) / (2.0 * h);
            let an = phi.column(j).into_owned();
            // Φ comes from RK4 on Φ̇ = FΦ alongside the state: it agrees to the O(h²) of the differences.
            assert!((fd - an).amax() < 1e-7 * an.amax(), "column {j}: fd {fd:?} vs {an:?}");
        }
        let phi0 = m.propagate(&mut e.clone(), &onboard(), dt);
        assert_eq!(phi0.column(IK).into_owned(), VecN::from_fn(|i, _| if i == IK { 1.0 } else { 0.0 }));
    }

    #[test]
    fn measurement_jacobian_matches_finite_differences() {
        let m = model();
        let ob = onboard();
        let e = estimate(&ob.q_c);
        let a_ci = ob.q_c.inverse().to_rotation_matrix().into_inner();
        for i in [0, 7, 24] {
            let (_, h) = m.predict_marker(&e, &a_ci, i).unwrap();
            for j in 0..N {
                let step = if j < 6 { 1e-4 } else { 1e-7 };
                let z = |s: f64| {
                    let mut d = VecN::zeros();
                    d[j] = s * step;
                    Vector4::from(m.predict_marker(&perturb(&e, &d), &a_ci, i).unwrap().0)
                };
                let fd = (z(1.0) - z(-1.0)) / (2.0 * step);
                let an = h.column(j).into_owned();
                assert!((fd - an).amax() < 1e-5 * (1.0 + an.amax()), "marker {i} column {j}: fd {fd:?} vs {an:?}");
            }
        }
    }

    #[test]
    fn nis_from_the_information_form_equals_the_direct_innovation_form() {
        let m = model();
        let ob = onboard();
        let mut e = estimate(&ob.q_c);
        let a_ci = ob.q_c.inverse().to_rotation_matrix().into_inner();
        // Measurements of a slightly different truth.
        let mut d = VecN::zeros();
        d[IX] = 0.05;
        d[ITH + 1] = 1e-3;
        let truth = perturb(&e, &d);
        let z: Vec<Option<[f64; 4]>> = (0..25).map(|i| m.predict_marker(&truth, &a_ci, i).map(|p| p.0)).collect();
        let (mut hs, mut nus) = (Vec::new(), Vec::new());
        for (i, zi) in z.iter().enumerate() {
            let (zp, h) = m.predict_marker(&e, &a_ci, i).unwrap();
            hs.push(h);
            nus.push(Vector4::from(zi.unwrap()) - Vector4::from(zp));
        }
        let n = 4 * hs.len();
        let big_h = nalgebra::DMatrix::from_fn(n, N, |r, c| hs[r / 4][(r % 4, c)]);
        let nu = nalgebra::DVector::from_fn(n, |r, _| nus[r / 4][r % 4]);
        let p = nalgebra::DMatrix::from_fn(N, N, |r, c| e.p[(r, c)]);
        let s = &big_h * &p * big_h.transpose() + nalgebra::DMatrix::identity(n, n);
        let direct = nu.dot(&s.clone().cholesky().unwrap().solve(&nu));
        let k = &p * big_h.transpose() * s.cholesky().unwrap().inverse();
        let dx_direct = &k * &nu;
        let e0 = e.clone();
        let rep = m.update(&mut e, &ob.q_c, &z);
        assert_eq!(rep.used, 25);
        assert!((rep.nis - direct).abs() < 1e-6 * direct, "{} vs {direct}", rep.nis);
        let dx = e0.error(&e.x, &e.v, &e.dq, &e.dw, e.k);
        for r in 0..N {
            assert!(
                (dx[r] - dx_direct[r]).abs() < 1e-9 * (1.0 + dx_direct.amax()),
                "row {r}: {} vs {}",
                dx[r],
                dx_direct[r]
            );
        }
    }
}
