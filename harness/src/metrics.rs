//! Navigation-error metrics, computed by the harness from the plant's truth outputs and an estimator's outputs,
//! so that no flight FMU needs a truth input to report them (issue 9; paper §5.2.6):
//!
//! - e_ρ = |x − x̂| (eq. 31) and e_θ = 2 atan2(|q_v|, |q_w|) of q_e = δq ⊗ δq̂⁻¹ (eq. 32);
//! - NEES = eᵀ P⁻¹ e over the full 12×12 covariance of VisionNavigation's `cov[i,j]` outputs, with e the error
//!   state as the filter defines it (fmus/navigation/src/ekf.rs): e = [x − x̂, ẋ − ẋ̂, θ, δω − δω̂] with the
//!   multiplicative attitude error δq = δq̂ ⊗ exp(θ/2), i.e. θ = rotation vector of δq̂⁻¹ ⊗ δq (chaser axes);
//! - the docking errors of [`cislunar::docking::Docking::error`] (port-to-port position and velocity) and the
//!   attitude error angle of the plant's δq, from the plant's outputs.
//!
//! The readers take the CislunarDynamics outputs `rel.x`, `rel.xdot`, `rel.dq`, `rel.dw`, `chaser.q/w`,
//! `target.q/w` and the VisionNavigation outputs `est.x`, `est.xdot`, `est.dq`, `est.dw`, `cov[i,j]`.

use crate::campaign::reals;
use crate::fmi::FmiError;
use crate::master::Member;
use cislunar::attitude::{angle, from_xyzw};
use cislunar::docking::Docking;
use nalgebra::{SMatrix, SVector, UnitQuaternion, Vector3};

/// 12×12 error-state covariance and a 12-vector error state.
pub type Mat12 = SMatrix<f64, 12, 12>;
pub type Vec12 = SVector<f64, 12>;

/// A relative state x = r_C − r_T, ẋ (MCI), δq = q_T⁻¹ ⊗ q_C, δω_C (chaser axes): the plant's `rel.*` or an
/// estimator's `est.*`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeState {
    pub x: Vector3<f64>,
    pub xdot: Vector3<f64>,
    pub dq: UnitQuaternion<f64>,
    pub dw: Vector3<f64>,
}

impl RelativeState {
    /// The four arrays `<prefix>.x`, `<prefix>.xdot`, `<prefix>.dq`, `<prefix>.dw` of a member.
    pub fn read(m: &mut Member, prefix: &str) -> Result<RelativeState, FmiError> {
        Ok(RelativeState {
            x: reals::<3>(m, &format!("{prefix}.x"))?.into(),
            xdot: reals::<3>(m, &format!("{prefix}.xdot"))?.into(),
            dq: from_xyzw(&reals::<4>(m, &format!("{prefix}.dq"))?.into()),
            dw: reals::<3>(m, &format!("{prefix}.dw"))?.into(),
        })
    }
}

/// Eq. (31): e_ρ = |x − x̂|.
pub fn e_rho(truth: &RelativeState, est: &RelativeState) -> f64 {
    (truth.x - est.x).norm()
}

/// Eq. (32): e_θ = 2 atan2(|q_v|, |q_w|) of q_e = δq ⊗ δq̂⁻¹.
pub fn e_theta(truth: &RelativeState, est: &RelativeState) -> f64 {
    angle(&(truth.dq * est.dq.inverse()))
}

/// The error state e = truth ⊖ estimate of VisionNavigation (module doc).
pub fn error_state(truth: &RelativeState, est: &RelativeState) -> Vec12 {
    let mut e = Vec12::zeros();
    e.fixed_rows_mut::<3>(0).copy_from(&(truth.x - est.x));
    e.fixed_rows_mut::<3>(3).copy_from(&(truth.xdot - est.xdot));
    e.fixed_rows_mut::<3>(6).copy_from(&(est.dq.inverse() * truth.dq).scaled_axis());
    e.fixed_rows_mut::<3>(9).copy_from(&(truth.dw - est.dw));
    e
}

/// eᵀ P⁻¹ e, or +∞ (never NaN) when P is not positive definite or e not finite.
pub fn nees(e: &Vec12, p: &Mat12) -> f64 {
    match p.cholesky() {
        Some(c) if e.iter().all(|x| x.is_finite()) => e.dot(&c.solve(e)),
        _ => f64::INFINITY,
    }
}

/// The names `cov[i,j]`, 1 ≤ i ≤ j ≤ 12, row by row (the order [`covariance`] reads).
pub fn covariance_names() -> Vec<String> {
    (1..=12).flat_map(|i| (i..=12).map(move |j| format!("cov[{i},{j}]"))).collect()
}

/// The symmetric covariance from its upper triangle, row by row (78 values in [`covariance_names`] order).
pub fn covariance(upper: &[f64]) -> Mat12 {
    assert_eq!(upper.len(), 78, "the upper triangle of a 12x12 matrix has 78 entries");
    let mut p = Mat12::zeros();
    let mut k = 0;
    for i in 0..12 {
        for j in i..12 {
            p[(i, j)] = upper[k];
            p[(j, i)] = upper[k];
            k += 1;
        }
    }
    p
}

/// The `cov[i,j]` outputs of a member as the full covariance.
pub fn read_covariance(m: &mut Member) -> Result<Mat12, FmiError> {
    let names = covariance_names();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let vrs = m.fmu.vrs(&refs)?;
    Ok(covariance(&m.inst.get_real(&vrs)?))
}

/// The covariance D P Dᵀ of the relative state (r_C − r_T, v_C − v_T) from a 12×12 covariance over
/// [r_T, v_T, r_C, v_C] (RadiometricNavigation's `cov[i,j]`), D = [−I, I].
pub fn relative_covariance(p: &Mat12) -> SMatrix<f64, 6, 6> {
    let mut d = SMatrix::<f64, 6, 12>::zeros();
    for k in 0..6 {
        d[(k, k)] = -1.0;
        d[(k, k + 6)] = 1.0;
    }
    d * p * d.transpose()
}

/// eᵀ P⁻¹ e by Cholesky, NaN when P is not positive definite.
pub fn nees_or_nan<const N: usize>(e: &SVector<f64, N>, p: &SMatrix<f64, N, N>) -> f64 {
    p.cholesky().map_or(f64::NAN, |c| e.dot(&c.solve(e)))
}

/// e_ρ (m), e_θ (rad) and NEES of one sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NavErrors {
    pub e_rho: f64,
    pub e_theta: f64,
    pub nees: f64,
}

/// The metrics of an estimate and its covariance against the truth.
pub fn nav_errors(truth: &RelativeState, est: &RelativeState, p: &Mat12) -> NavErrors {
    NavErrors { e_rho: e_rho(truth, est), e_theta: e_theta(truth, est), nees: nees(&error_state(truth, est), p) }
}

/// The metrics of a CislunarDynamics member (`rel.*`) against a VisionNavigation member (`est.*`, `cov[i,j]`).
pub fn read_nav_errors(plant: &mut Member, nav: &mut Member) -> Result<NavErrors, FmiError> {
    let truth = RelativeState::read(plant, "rel")?;
    let est = RelativeState::read(nav, "est")?;
    Ok(nav_errors(&truth, &est, &read_covariance(nav)?))
}

/// Docking errors from the plant: port-to-port position (m) and velocity (m/s), attitude error angle (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockingErrors {
    pub pos: f64,
    pub vel: f64,
    pub att: f64,
}

/// The true docking errors of a CislunarDynamics member for the docking geometry `dock`: [`Docking::error`] of
/// `rel.x`, `rel.xdot`, `target.q/w`, `chaser.q/w`, and the rotation angle of `rel.dq` (aligned docking).
pub fn read_docking_errors(plant: &mut Member, dock: &Docking) -> Result<DockingErrors, FmiError> {
    let rel = RelativeState::read(plant, "rel")?;
    docking_errors(plant, &rel, dock)
}

/// [`read_docking_errors`] with the plant's `rel.*` already read as `rel`.
pub fn docking_errors(plant: &mut Member, rel: &RelativeState, dock: &Docking) -> Result<DockingErrors, FmiError> {
    let q = |m: &mut Member, n: &str| reals::<4>(m, n).map(|c| from_xyzw(&c.into()));
    let (q_t, q_c) = (q(plant, "target.q")?, q(plant, "chaser.q")?);
    let (w_t, w_c) = (reals::<3>(plant, "target.w")?.into(), reals::<3>(plant, "chaser.w")?.into());
    let (pos, vel) = dock.error(&rel.x, &rel.xdot, &q_t, &w_t, &q_c, &w_c);
    Ok(DockingErrors { pos, vel, att: angle(&rel.dq) })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(dq: UnitQuaternion<f64>) -> RelativeState {
        RelativeState {
            x: Vector3::new(10.0, -20.0, 150.0),
            xdot: Vector3::new(0.01, 0.02, -0.05),
            dq,
            dw: Vector3::new(1e-4, -2e-4, 3e-4),
        }
    }

    #[test]
    fn eq31_and_eq32_of_known_offsets() {
        let est = state(UnitQuaternion::from_euler_angles(0.4, -0.2, 1.1));
        let mut truth = est;
        truth.x += Vector3::new(0.3, 0.0, -0.4);
        truth.dq = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.01) * est.dq;
        assert!((e_rho(&truth, &est) - 0.5).abs() < 1e-12);
        assert!((e_theta(&truth, &est) - 0.01).abs() < 1e-12);
    }

    /// The attitude error is the filter's right (chaser-axes) multiplicative one: δq = δq̂ ⊗ exp(θ/2) gives θ back,
    /// while the same rotation applied on the left gives a different vector (the estimate is far from identity).
    #[test]
    fn error_state_uses_the_multiplicative_chaser_axes_attitude_error() {
        let est = state(UnitQuaternion::from_euler_angles(0.4, -0.2, 1.1));
        let th = Vector3::new(2e-3, -1e-3, 4e-3);
        let mut truth = est;
        truth.dq = est.dq * UnitQuaternion::from_scaled_axis(th);
        truth.dw += Vector3::new(1e-5, 0.0, 0.0);
        let e = error_state(&truth, &est);
        assert!((e.fixed_rows::<3>(6) - th).amax() < 1e-15);
        assert!((e[9] - 1e-5).abs() < 1e-18 && e[10] == 0.0);
        let mut left = est;
        left.dq = UnitQuaternion::from_scaled_axis(th) * est.dq;
        assert!((error_state(&left, &est).fixed_rows::<3>(6) - th).amax() > 1e-3);
    }

    /// NEES against an independent construction: e = L u with P = L Lᵀ gives |u|²; the off-diagonal terms count
    /// (the diagonal-only value differs).
    #[test]
    fn nees_uses_the_full_covariance() {
        let a = Mat12::from_fn(|i, j| ((i * 7 + j * 3) % 5) as f64 * 0.1 + if i == j { 1.0 } else { 0.0 });
        let p = a * a.transpose();
        let l = p.cholesky().unwrap().l();
        let u = Vec12::from_fn(|i, _| (i as f64 - 5.5) * 0.2);
        let e = l * u;
        assert!((nees(&e, &p) - u.norm_squared()).abs() < 1e-10 * u.norm_squared());
        let diag = Mat12::from_diagonal(&p.diagonal());
        assert!((nees(&e, &diag) - u.norm_squared()).abs() > 0.1);
        assert_eq!(nees(&e, &Mat12::zeros()), f64::INFINITY);
    }

    #[test]
    fn covariance_is_read_row_by_row_from_the_upper_triangle() {
        let names = covariance_names();
        assert_eq!(
            (names.len(), names[1].as_str(), names[12].as_str(), names[77].as_str()),
            (78, "cov[1,2]", "cov[2,2]", "cov[12,12]")
        );
        let upper: Vec<f64> = (0..78).map(|k| k as f64).collect();
        let p = covariance(&upper);
        assert_eq!((p[(0, 1)], p[(1, 0)], p[(1, 1)], p[(2, 2)], p[(11, 11)]), (1.0, 1.0, 12.0, 23.0, 77.0));
        assert_eq!(p, p.transpose());
    }
}
