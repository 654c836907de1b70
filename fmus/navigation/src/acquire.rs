//! Acquisition from one stereo frame (readme §Acquisition and re-acquisition): the relative pose (x, δq) from the
//! pixels of the valid markers alone, with no prior estimate.
//!
//! 1. Each marker is triangulated in chaser axes ([`cislunar_vision::StereoRig::triangulate`], the inverse of
//!    eqs. 26–29).
//! 2. The absolute-orientation problem `ρ_i = R_TC P_i + t` between the marker map P_i (target axes) and the
//!    triangulated ρ_i is solved in closed form by SVD (Kabsch/Horn): `R_TC = V diag(1, 1, d) Uᵀ` from the
//!    cross-covariance `Σ (P_i − P̄)(ρ_i − ρ̄)ᵀ = U S Vᵀ`, d = sign det(V Uᵀ), and `t = ρ̄ − R_TC P̄`. With the
//!    feature vector of docs/conventions.md, ρ_C = R_TC P − ᶜAᴵ x, this gives x = −ᶜAᴵᵀ t and
//!    δq = (R_TC as a rotation)⁻¹ (`cislunar::relative::target_to_chaser` inverted).
//! 3. The triangulation weighs all directions alike although depth is far less certain, so the closed form is
//!    refined by Gauss–Newton on the pixels with the filter's own measurement model
//!    ([`FilterModel::predict_marker`]); the fix's covariance is the Gauss–Newton one, σ_pix² (Σ Hᵢᵀ Hᵢ)⁻¹ over
//!    (x, θ). While the worst marker's residual |ν|²/σ² at the fix exceeds the filter's χ² gate, that marker is
//!    dropped and the fix refined again without it (at most 1 marker per pass; a fix needs 3 non-collinear).

use crate::ekf::{Estimate, FilterModel, MatN, ITH, IX};
use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3, Vector4};

/// Fewest markers a fix uses (the pose has 6 dof; three non-collinear points fix it).
pub const MIN_MARKERS: usize = 3;

/// Gauss–Newton iterations after the closed form (it converges quadratically from the Kabsch pose).
const GN_ITERATIONS: usize = 4;

/// A pose fix from one stereo frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Fix {
    /// x = r_C − r_T, inertial axes (m).
    pub x: Vector3<f64>,
    /// δq = q_T⁻¹ ⊗ q_C.
    pub dq: UnitQuaternion<f64>,
    /// Covariance of the error [δx, θ] (m, rad) of the fix, 6×6.
    pub p: SMatrix<f64, 6, 6>,
    /// Markers used, and markers valid but left out (not triangulable or residual beyond the gate).
    pub used: usize,
    pub rejected: usize,
    /// Σ |ν|²/σ² of the used markers at the fix (4 × used − 6 degrees of freedom).
    pub chi2: f64,
}

/// The fix from the stereo pixels `z` (index = marker; `None` or non-finite = not valid) with the onboard chaser
/// attitude `q_c`, or `None` with fewer than [`MIN_MARKERS`] usable markers, collinear markers, or a
/// numerically singular geometry.
pub fn fix(model: &FilterModel, q_c: &UnitQuaternion<f64>, z: &[Option<[f64; 4]>]) -> Option<Fix> {
    let valid: Vec<(usize, [f64; 4])> = z
        .iter()
        .take(model.markers.len())
        .enumerate()
        .filter_map(|(i, zi)| zi.filter(|p| p.iter().all(|c| c.is_finite())).map(|p| (i, p)))
        .collect();
    let seen: Vec<(usize, Vector3<f64>)> =
        valid.iter().filter_map(|(i, p)| model.rig.triangulate(p).map(|rho| (*i, rho))).collect();
    let ids: Vec<usize> = seen.iter().map(|(i, _)| *i).collect();
    if !spread(model, &ids) {
        return None;
    }
    let (r_tc, t) = kabsch(&seen.iter().map(|(i, rho)| (model.markers[*i], *rho)).collect::<Vec<_>>())?;
    let a_ci = q_c.inverse().to_rotation_matrix().into_inner();
    let mut est = Estimate {
        x: -(a_ci.transpose() * t),
        v: Vector3::zeros(),
        dq: UnitQuaternion::from_matrix(&r_tc).inverse(),
        dw: Vector3::zeros(),
        k: 0.0,
        p: MatN::zeros(),
    };
    let mut used = ids;
    let info = loop {
        let info = refine(model, &a_ci, &mut est, &valid, &used)?;
        let worst = used
            .iter()
            .enumerate()
            .map(|(k, &i)| (k, residual(model, &a_ci, &est, &valid, i).unwrap_or(f64::INFINITY)))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("at least MIN_MARKERS used");
        if worst.1 <= model.gate {
            break info;
        }
        used.remove(worst.0);
        if !spread(model, &used) {
            return None;
        }
    };
    let p = info.cholesky()?.inverse() * (model.sigma_pix * model.sigma_pix);
    let chi2 = used.iter().filter_map(|&i| residual(model, &a_ci, &est, &valid, i)).sum();
    Some(Fix {
        x: est.x,
        dq: est.dq,
        p: (p + p.transpose()) * 0.5,
        used: used.len(),
        rejected: valid.len() - used.len(),
        chi2,
    })
}

/// At least [`MIN_MARKERS`] of the map points `ids`, not collinear: the second singular value of their centred
/// coordinates is above 1e-3 of the first (a rotation about the line through collinear points is not
/// observable).
fn spread(model: &FilterModel, ids: &[usize]) -> bool {
    if ids.len() < MIN_MARKERS {
        return false;
    }
    let mean = ids.iter().map(|&i| model.markers[i]).sum::<Vector3<f64>>() / ids.len() as f64;
    let c: Matrix3<f64> = ids.iter().map(|&i| (model.markers[i] - mean) * (model.markers[i] - mean).transpose()).sum();
    let mut s = c.symmetric_eigenvalues();
    s.as_mut_slice().sort_by(|a, b| b.total_cmp(a));
    s[0] > 0.0 && s[1] > 1e-6 * s[0]
}

/// Closed-form absolute orientation (Kabsch): the rotation R and translation t minimising Σ |ρ_i − (R P_i + t)|²
/// over the pairs (P_i, ρ_i).
fn kabsch(pairs: &[(Vector3<f64>, Vector3<f64>)]) -> Option<(Matrix3<f64>, Vector3<f64>)> {
    let n = pairs.len() as f64;
    let p_bar = pairs.iter().map(|(p, _)| p).sum::<Vector3<f64>>() / n;
    let r_bar = pairs.iter().map(|(_, r)| r).sum::<Vector3<f64>>() / n;
    let h: Matrix3<f64> = pairs.iter().map(|(p, r)| (p - p_bar) * (r - r_bar).transpose()).sum();
    let svd = h.svd(true, true);
    let (u, v) = (svd.u?, svd.v_t?.transpose());
    let d = (v * u.transpose()).determinant().signum();
    let r = v * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * u.transpose();
    r.iter().all(|c| c.is_finite()).then(|| (r, r_bar - r * p_bar))
}

/// Gauss–Newton on the pixel residuals of the markers `used` from the pose in `est`; returns the information
/// Σ Hᵢᵀ Hᵢ (over x, θ) at the final pose, or `None` if a marker falls behind the camera or the step is singular.
fn refine(
    model: &FilterModel,
    a_ci: &Matrix3<f64>,
    est: &mut Estimate,
    valid: &[(usize, [f64; 4])],
    used: &[usize],
) -> Option<SMatrix<f64, 6, 6>> {
    const SEL: [usize; 6] = [IX, IX + 1, IX + 2, ITH, ITH + 1, ITH + 2];
    let mut info = SMatrix::<f64, 6, 6>::zeros();
    for pass in 0..=GN_ITERATIONS {
        info = SMatrix::zeros();
        let mut b = SVector::<f64, 6>::zeros();
        for &i in used {
            let (zp, h) = model.predict_marker(est, a_ci, i)?;
            let h_r = SMatrix::<f64, 4, 6>::from_fn(|r, c| h[(r, SEL[c])]);
            info += h_r.transpose() * h_r;
            b += h_r.transpose() * (Vector4::from(pixels(valid, i)) - Vector4::from(zp));
        }
        if pass == GN_ITERATIONS {
            break;
        }
        let dx = info.cholesky()?.solve(&b);
        if !dx.iter().all(|c| c.is_finite()) {
            return None;
        }
        est.x += dx.fixed_rows::<3>(0);
        est.dq *= UnitQuaternion::from_scaled_axis(dx.fixed_rows::<3>(3).into_owned());
    }
    Some(info)
}

/// The measured pixels of marker `i` (a member of `valid`).
fn pixels(valid: &[(usize, [f64; 4])], i: usize) -> [f64; 4] {
    valid.iter().find(|(j, _)| *j == i).expect("used markers are valid").1
}

/// |ν|²/σ² of marker `i` at the pose in `est` (`None` if it falls behind the camera).
fn residual(
    model: &FilterModel,
    a_ci: &Matrix3<f64>,
    est: &Estimate,
    valid: &[(usize, [f64; 4])],
    i: usize,
) -> Option<f64> {
    let (zp, _) = model.predict_marker(est, a_ci, i)?;
    Some((Vector4::from(pixels(valid, i)) - Vector4::from(zp)).norm_squared() / (model.sigma_pix * model.sigma_pix))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// A relative pose: chaser 45 m from the target, off the boresight, turned 40° about a generic axis, and the
    /// onboard chaser attitude.
    fn pose() -> (Estimate, UnitQuaternion<f64>) {
        let q_c = UnitQuaternion::from_euler_angles(-0.3, 0.6, 1.1);
        let e = Estimate {
            x: -(q_c * Vector3::new(0.8, -0.5, 45.0)),
            v: Vector3::zeros(),
            dq: UnitQuaternion::from_euler_angles(0.4, -0.5, 0.3),
            dw: Vector3::zeros(),
            k: 0.0,
            p: MatN::zeros(),
        };
        (e, q_c)
    }

    /// The stereo frame of `truth` through the camera model (`StereoRig::measure`, field of view applied), plus
    /// pixel noise of σ `sigma` from `rng`.
    fn frame(
        m: &FilterModel,
        truth: &Estimate,
        q_c: &UnitQuaternion<f64>,
        sigma: f64,
        rng: &mut ChaCha8Rng,
    ) -> Vec<Option<[f64; 4]>> {
        let r_tc = cislunar::relative::target_to_chaser(&truth.dq);
        let a_ci = q_c.inverse().to_rotation_matrix().into_inner();
        m.markers
            .iter()
            .map(|p| {
                let n: [f64; 4] = std::array::from_fn(|_| sigma * Distribution::<f64>::sample(&StandardNormal, rng));
                m.rig
                    .measure(&cislunar_vision::StereoRig::rho_body(&r_tc, &a_ci, &truth.x, p))
                    .map(|z| std::array::from_fn(|k| z[k] + n[k]))
            })
            .collect()
    }

    /// The fix's error [x − x̂, θ] against the truth (θ with δq = δq̂ ⊗ exp(θ/2), as the filter's error state).
    fn error(f: &Fix, truth: &Estimate) -> SVector<f64, 6> {
        let th = (f.dq.inverse() * truth.dq).scaled_axis();
        let dx = truth.x - f.x;
        SVector::<f64, 6>::new(dx[0], dx[1], dx[2], th[0], th[1], th[2])
    }

    #[test]
    fn fix_recovers_the_pose_of_a_noiseless_frame_to_round_off() {
        let m = crate::ekf::tests::model();
        let (truth, q_c) = pose();
        let z = frame(&m, &truth, &q_c, 0.0, &mut ChaCha8Rng::seed_from_u64(0));
        let f = fix(&m, &q_c, &z).expect("a fix from 25 markers");
        assert_eq!((f.used, f.rejected), (25, 0));
        let e = error(&f, &truth);
        assert!(e.fixed_rows::<3>(0).norm() < 1e-9, "position error {e:?}");
        assert!(e.fixed_rows::<3>(3).norm() < 1e-11, "attitude error {e:?}");
        assert!(f.chi2 < 1e-12, "residual {}", f.chi2);
        // Three markers are enough.
        let three: Vec<_> = z.iter().enumerate().map(|(i, zi)| if i < 3 { *zi } else { None }).collect();
        let e3 = error(&fix(&m, &q_c, &three).expect("a fix from 3 markers"), &truth);
        assert!(e3.fixed_rows::<3>(0).norm() < 1e-8 && e3.fixed_rows::<3>(3).norm() < 1e-10, "{e3:?}");
    }

    /// With σ = 1 px noise the fix errors follow its covariance: the mean NEES of 400 independent frames lies in
    /// the two-sided 99.9 % band of χ²₆ averaged over 400 (mean 6, σ √(12/400) = 0.17: [5.43, 6.57]); and every
    /// fix is within 0.5 m and 1° at 45 m.
    #[test]
    fn fix_errors_with_pixel_noise_match_its_covariance() {
        let m = crate::ekf::tests::model();
        let (truth, q_c) = pose();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let n = 400;
        let mut nees = 0.0;
        for _ in 0..n {
            let f = fix(&m, &q_c, &frame(&m, &truth, &q_c, 1.0, &mut rng)).expect("a fix");
            let e = error(&f, &truth);
            assert!(e.fixed_rows::<3>(0).norm() < 0.5 && e.fixed_rows::<3>(3).norm() < 1f64.to_radians(), "{e:?}");
            nees += e.dot(&f.p.cholesky().unwrap().solve(&e));
        }
        let mean = nees / n as f64;
        assert!(
            (6.0 - 3.29 * (12.0f64 / n as f64).sqrt()..6.0 + 3.29 * (12.0f64 / n as f64).sqrt()).contains(&mean),
            "mean NEES {mean}"
        );
    }

    #[test]
    fn an_outlying_marker_is_left_out_of_the_fix() {
        let m = crate::ekf::tests::model();
        let (truth, q_c) = pose();
        let mut z = frame(&m, &truth, &q_c, 0.0, &mut ChaCha8Rng::seed_from_u64(0));
        z[4] = z[4].map(|p| [p[0] + 40.0, p[1] - 30.0, p[2] + 40.0, p[3] - 30.0]);
        let f = fix(&m, &q_c, &z).expect("a fix");
        assert_eq!((f.used, f.rejected), (24, 1));
        assert!(error(&f, &truth).norm() < 1e-8);
    }

    #[test]
    fn too_few_or_collinear_markers_give_no_fix() {
        let mut m = crate::ekf::tests::model();
        let (truth, q_c) = pose();
        let z = frame(&m, &truth, &q_c, 0.0, &mut ChaCha8Rng::seed_from_u64(0));
        let two: Vec<_> = z.iter().enumerate().map(|(i, zi)| if i < 2 { *zi } else { None }).collect();
        assert!(fix(&m, &q_c, &two).is_none());
        // Three markers on one line.
        m.markers[2] = m.markers[0] + (m.markers[1] - m.markers[0]) * 0.4;
        let line = frame(&m, &truth, &q_c, 0.0, &mut ChaCha8Rng::seed_from_u64(0));
        let three: Vec<_> = line.iter().enumerate().map(|(i, zi)| if i < 3 { *zi } else { None }).collect();
        assert!(fix(&m, &q_c, &three).is_none());
    }
}
