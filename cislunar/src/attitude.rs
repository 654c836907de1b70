//! Rigid-body attitude: quaternion kinematics (eq. 4), Euler equations (eq. 3) with a full inertia tensor, and
//! gravity-gradient torques. Quaternions are Hamilton `q_IB` (body → inertial), stored scalar-last `[x, y, z, w]`;
//! these are numerically the paper's `^I q^T`, so eq. (4) holds unchanged (docs/conventions.md §Quaternions).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};

/// Unit quaternion from scalar-last components (normalised).
pub fn from_xyzw(q: &Vector4<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q[3], q[0], q[1], q[2]))
}

/// Scalar-last components of a unit quaternion.
pub fn to_xyzw(q: &UnitQuaternion<f64>) -> Vector4<f64> {
    q.as_ref().coords
}

/// Eq. (4): `q̇ = ½ q ⊗ (ω, 0)` with ω in body axes, on raw scalar-last components.
pub fn quaternion_rate(q: &Vector4<f64>, w: &Vector3<f64>) -> Vector4<f64> {
    let v = q.xyz();
    let s = q[3];
    let dv = (w * s + v.cross(w)) * 0.5;
    Vector4::new(dv[0], dv[1], dv[2], -0.5 * v.dot(w))
}

/// Eq. (3), full tensor form: `ω̇ = J⁻¹ (τ − ω × J ω)`.
pub fn euler_rate(j: &Matrix3<f64>, j_inv: &Matrix3<f64>, w: &Vector3<f64>, torque: &Vector3<f64>) -> Vector3<f64> {
    j_inv * (torque - w.cross(&(j * w)))
}

/// Gravity-gradient torque of a point mass `mu`, with `rho_b` the body-frame vector from the attracting body to
/// the spacecraft: `τ = 3μ/|ρ|⁵ ρ × J ρ` (the direction-cosine terms of eq. 3 for principal axes).
pub fn gravity_gradient(mu: f64, rho_b: &Vector3<f64>, j: &Matrix3<f64>) -> Vector3<f64> {
    let r2 = rho_b.norm_squared();
    rho_b.cross(&(j * rho_b)) * (3.0 * mu / (r2 * r2 * r2.sqrt()))
}

/// Rotation angle of a quaternion, `2·atan2(|q_v|, |q_w|)` ∈ [0, π] (eq. 32, round-off and sign safe).
pub fn angle(q: &UnitQuaternion<f64>) -> f64 {
    let c = q.as_ref().coords;
    2.0 * c.xyz().norm().atan2(c[3].abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quaternion_rate_is_hamilton_right_product() {
        let q = from_xyzw(&Vector4::new(0.1, -0.3, 0.2, 0.9));
        let w = Vector3::new(0.01, -0.02, 0.03);
        let expected = (q.into_inner() * Quaternion::from_imag(w)) * 0.5;
        let got = quaternion_rate(&to_xyzw(&q), &w);
        assert!((got - expected.coords).amax() < 1e-17);
        // Eq. (4) written out component-wise.
        let c = to_xyzw(&q);
        let eq4 = Vector4::new(
            0.5 * (w[0] * c[3] - w[1] * c[2] + w[2] * c[1]),
            0.5 * (w[0] * c[2] + w[1] * c[3] - w[2] * c[0]),
            0.5 * (-w[0] * c[1] + w[1] * c[0] + w[2] * c[3]),
            -0.5 * (w[0] * c[0] + w[1] * c[1] + w[2] * c[2]),
        );
        assert!((got - eq4).amax() < 1e-17);
    }

    #[test]
    fn gravity_gradient_matches_principal_axis_form_of_eq3() {
        // Eq. (3): τ1 = (I3 − I2) 3μ/r³ l2 l3, with l the direction cosines of r̂ in body axes.
        let j = Matrix3::from_diagonal(&Vector3::new(3.0, 5.0, 7.0));
        let rho = Vector3::new(1.0e7, -2.0e7, 0.5e7);
        let mu = 4.9e12;
        let t = gravity_gradient(mu, &rho, &j);
        let r = rho.norm();
        let l = rho / r;
        let k = 3.0 * mu / r.powi(3);
        let eq3 =
            Vector3::new((7.0 - 5.0) * k * l[1] * l[2], (3.0 - 7.0) * k * l[0] * l[2], (5.0 - 3.0) * k * l[0] * l[1]);
        assert!((t - eq3).amax() < 1e-12 * eq3.amax());
    }

    #[test]
    fn angle_of_known_rotation() {
        let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.3);
        assert!((angle(&q) - 0.3).abs() < 1e-15);
        let neg = UnitQuaternion::new_unchecked(-q.into_inner());
        assert!((angle(&neg) - 0.3).abs() < 1e-15);
    }
}
