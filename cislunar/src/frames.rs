//! Reference frames: the target-centred LVLH of paper §2.2 (Moon-pointing R-bar) and the Earth–Moon synodic
//! frame used to map CR3BP states into the Moon-centred inertial frame (MCI).

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// LVLH frame of a target with Moon-centred inertial position `r`, velocity `v` and total acceleration `a`.
#[derive(Debug, Clone, Copy)]
pub struct Lvlh {
    /// Inertial → LVLH rotation; its rows are x̂ (V-bar), ŷ (H-bar), ẑ (R-bar) in inertial components.
    pub c: Matrix3<f64>,
    /// Angular velocity of LVLH relative to inertial, LVLH components.
    pub omega: Vector3<f64>,
}

impl Lvlh {
    /// ẑ = −r/|r|, ŷ = −h/|h|, x̂ = ŷ × ẑ with h = r × v; `ω = −(|h|/|r|²) ŷ − (|r|/|h|²)(h·a) ẑ`
    /// (docs/conventions.md §LVLH).
    pub fn new(r: &Vector3<f64>, v: &Vector3<f64>, a: &Vector3<f64>) -> Self {
        let h = r.cross(v);
        let (rn, hn) = (r.norm(), h.norm());
        let z = -r / rn;
        let y = -h / hn;
        let x = y.cross(&z);
        let c = Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()]);
        let omega = Vector3::new(0.0, -hn / (rn * rn), -rn / (hn * hn) * h.dot(a));
        Self { c, omega }
    }

    /// Relative position and velocity (inertial axes, inertial derivative) → LVLH components, the velocity as
    /// seen in the rotating LVLH frame: `(C x, C ẋ − ω × C x)`.
    pub fn to_lvlh(&self, x: &Vector3<f64>, xdot: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let xl = self.c * x;
        (xl, self.c * xdot - self.omega.cross(&xl))
    }

    /// Inverse of [`Self::to_lvlh`].
    pub fn from_lvlh(&self, xl: &Vector3<f64>, vl: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let ct = self.c.transpose();
        (ct * xl, ct * (vl + self.omega.cross(xl)))
    }
}

/// Attitude q_IB whose body axes are the LVLH `l` turned 180° about V-bar: x_B = V-bar, z_B = −R-bar.
pub fn lvlh_flipped(l: &Lvlh) -> UnitQuaternion<f64> {
    let (xl, zl) = (l.c.row(0).transpose(), l.c.row(2).transpose());
    let zb = -zl;
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        xl,
        zb.cross(&xl),
        zb,
    ])))
}

/// Target-body components → LVLH components for a target in the [`lvlh_flipped`] attitude: (x, −y, −z).
pub fn body_to_lvlh(v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v[0], -v[1], -v[2])
}

/// Earth–Moon synodic axes at one instant: x̂ Earth → Moon, ẑ along the Earth–Moon angular momentum.
/// `earth_r`, `earth_v` are the Earth's position and velocity relative to the Moon.
pub fn synodic_axes(earth_r: &Vector3<f64>, earth_v: &Vector3<f64>) -> Matrix3<f64> {
    let x = -earth_r.normalize();
    let z = earth_r.cross(earth_v).normalize();
    let y = z.cross(&x);
    Matrix3::from_columns(&[x, y, z])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forces::{point_mass, third_body};
    use crate::integrate::{Dop853, Tolerances};
    use nalgebra::Vector6;

    /// Ċ = −[ω×] C along a perturbed (non-Keplerian) orbit: checks the ω formula including the h·a term.
    #[test]
    fn lvlh_rate_matches_numerical_derivative_of_frame() {
        let mu = 4.9028e12;
        let rb = Vector3::new(-3.8e8, 1.0e8, 0.5e8);
        let acc = |r: &Vector3<f64>| point_mass(mu, r) + third_body(3.986e14, r, &rb);
        let f = |_t: f64, s: &Vector6<f64>| {
            let r = s.fixed_rows::<3>(0).into_owned();
            let a = acc(&r);
            Vector6::new(s[3], s[4], s[5], a[0], a[1], a[2])
        };
        let s0 = Vector6::new(2.0e7, -4.0e7, 6.0e7, 150.0, 90.0, -40.0);
        let mut ode = Dop853::new(Tolerances { rtol: 1e-13, atol: Vector6::repeat(1e-9) });
        let frame_at = |s: &Vector6<f64>| {
            let r = s.fixed_rows::<3>(0).into_owned();
            let v = s.fixed_rows::<3>(3).into_owned();
            Lvlh::new(&r, &v, &acc(&r))
        };
        let dt = 10.0;
        let (sp, _) = ode.propagate(&f, 0.0, s0, dt).unwrap();
        ode.h = 0.0;
        let (sm, _) = ode.propagate(&f, 0.0, s0, -dt).unwrap();
        let cdot = (frame_at(&sp).c - frame_at(&sm).c) / (2.0 * dt);
        let l = frame_at(&s0);
        let expected = -l.omega.cross_matrix() * l.c;
        assert!((cdot - expected).amax() < 1e-6 * l.omega.amax(), "{cdot} vs {expected}");
        assert!(l.omega[2].abs() > 1e-12, "the test must exercise the out-of-plane term");
    }

    #[test]
    fn lvlh_axes_follow_paper_definition() {
        let r = Vector3::new(1.0e7, 2.0e7, -6.0e7);
        let v = Vector3::new(100.0, -50.0, 20.0);
        let l = Lvlh::new(&r, &v, &Vector3::zeros());
        let row = |i: usize| l.c.row(i).transpose();
        assert!((row(2) + r.normalize()).amax() < 1e-15, "R-bar points to the Moon");
        assert!((row(1) + r.cross(&v).normalize()).amax() < 1e-15, "H-bar = −h/|h|");
        assert!(row(0).dot(&v) > 0.0, "V-bar along the motion");
        assert!((l.c * l.c.transpose() - Matrix3::identity()).amax() < 1e-15);
        let (xl, vl) = l.to_lvlh(&Vector3::new(3.0, 4.0, 5.0), &Vector3::new(0.1, 0.2, 0.3));
        let (x, xd) = l.from_lvlh(&xl, &vl);
        assert!((x - Vector3::new(3.0, 4.0, 5.0)).amax() < 1e-14 && (xd - Vector3::new(0.1, 0.2, 0.3)).amax() < 1e-15);
    }
}
