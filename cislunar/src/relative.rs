//! Relative attitude of the chaser C with respect to the target T (paper §2.2, eqs. 7–11).
//! Conventions (docs/conventions.md §Relative attitude): eq. (7) is `q_T⁻¹ ⊗ q_C` in nalgebra's Hamilton product;
//! the T→C matrix that eqs. (11), (12) and (26–30) use is the transpose of eq. (9) as printed, i.e. `R(q_C)ᵀ R(q_T)`.

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

/// Eq. (7): relative quaternion δq of C with respect to T.
pub fn delta_q(q_t: &UnitQuaternion<f64>, q_c: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    q_t.inverse() * q_c
}

/// Rotation matrix mapping target-body components to chaser-body components, from δq.
pub fn target_to_chaser(dq: &UnitQuaternion<f64>) -> Matrix3<f64> {
    dq.inverse().to_rotation_matrix().into_inner()
}

/// Eq. (11): relative angular velocity in chaser axes, `δω_C = ω_C − R ω_T`.
pub fn delta_omega(dq: &UnitQuaternion<f64>, w_t: &Vector3<f64>, w_c: &Vector3<f64>) -> Vector3<f64> {
    w_c - target_to_chaser(dq) * w_t
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn attitudes() -> (UnitQuaternion<f64>, UnitQuaternion<f64>) {
        let q_t = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.9);
        let q_c = UnitQuaternion::from_euler_angles(-1.1, 0.4, 0.25);
        (q_t, q_c)
    }

    #[test]
    fn delta_q_composes_absolute_attitudes() {
        let (q_t, q_c) = attitudes();
        let dq = delta_q(&q_t, &q_c);
        // C = T ∘ δq: a chaser-body vector reaches inertial through δq then q_T.
        let v = Vector3::new(0.2, -1.0, 0.7);
        assert!(((q_t * (dq * v)) - q_c * v).amax() < 1e-15);
    }

    #[test]
    fn eq7_shuster_form_equals_nalgebra_product() {
        // δq = [χ(q_T) q_C; q_Tᵀ q_C], χ = [q_T4 I − [q_T123×], −q_T123] (eqs. 7–8), scalar-last numbers.
        let (q_t, q_c) = attitudes();
        let t = q_t.as_ref().coords;
        let c = q_c.as_ref().coords;
        let tv = t.xyz();
        let chi = Matrix3::identity() * t[3] - tv.cross_matrix();
        let vec = chi * c.xyz() - tv * c[3];
        let scalar = t.dot(&c);
        let dq = delta_q(&q_t, &q_c).as_ref().coords;
        assert!((dq.xyz() - vec).amax() < 1e-15 && (dq[3] - scalar).abs() < 1e-15);
    }

    #[test]
    fn target_to_chaser_is_transpose_of_printed_eq9() {
        let (q_t, q_c) = attitudes();
        let dq = delta_q(&q_t, &q_c);
        let expected = q_c.to_rotation_matrix().into_inner().transpose() * q_t.to_rotation_matrix().into_inner();
        assert!((target_to_chaser(&dq) - expected).amax() < 1e-15);
        let d = dq.as_ref().coords;
        let (q1, q2, q3, q4) = (d[0], d[1], d[2], d[3]);
        let eq9 = Matrix3::new(
            q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4,
            2.0 * (q1 * q2 - q3 * q4),
            2.0 * (q1 * q3 + q2 * q4),
            2.0 * (q1 * q2 + q3 * q4),
            -q1 * q1 + q2 * q2 - q3 * q3 + q4 * q4,
            2.0 * (q2 * q3 - q1 * q4),
            2.0 * (q1 * q3 - q2 * q4),
            2.0 * (q2 * q3 + q1 * q4),
            -q1 * q1 - q2 * q2 + q3 * q3 + q4 * q4,
        );
        assert!((target_to_chaser(&dq) - eq9.transpose()).amax() < 1e-15);
    }

    #[test]
    fn delta_omega_is_inertial_difference_in_chaser_axes() {
        let (q_t, q_c) = attitudes();
        let w_t = Vector3::new(0.01, 0.02, -0.03);
        let w_c = Vector3::new(-0.02, 0.005, 0.01);
        let dw = delta_omega(&delta_q(&q_t, &q_c), &w_t, &w_c);
        // Eq. (10): δω_I = ω_C,I − ω_T,I, then to chaser axes.
        let dw_i = q_c * w_c - q_t * w_t;
        assert!((dw - q_c.inverse() * dw_i).amax() < 1e-16);
    }
}
