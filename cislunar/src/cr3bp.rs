//! Circular and elliptic restricted three-body models (docs/constants.md §CR3BP) and their mapping to the Moon-centred
//! inertial frame (MCI) that the plant integrates in.
//!
//! Mapping: the synodic frame at FMU time t has axes `M(t) = C₀ Rz(n t)`, where C₀ are the real Earth–Moon
//! synodic axes at the epoch (from the ephemeris, [`crate::frames::synodic_axes`]) and n = 1/TU. A
//! non-dimensional barycentric synodic state (x, y, z, ẋ, ẏ, ż) maps to MCI as
//! `r = M LU (x − (1 − μ), y, z)`, `v = M (VU (ẋ, ẏ, ż) + n ẑ × LU (x − (1 − μ), y, z))`.

use nalgebra::{Matrix3, Rotation3, Vector3, Vector6};

/// Earth–Moon mass ratio (JPL three-body database value).
pub const MU: f64 = 0.012150585609624;
/// Length unit, m.
pub const LU: f64 = 384_400_000.0;
/// Time unit, s (√(LU³/(GM_E + GM_M)) with GM_E + GM_M = 403 503.235502 km³/s²).
pub const TU: f64 = 375_190.262;
/// Velocity unit, m/s.
pub const VU: f64 = LU / TU;
/// GM_E + GM_M consistent with LU and TU, m³/s².
pub const GM_TOTAL: f64 = LU * LU * LU / (TU * TU);
/// Mean Earth–Moon eccentricity used by the ER3BP.
pub const ER3BP_ECCENTRICITY: f64 = 0.0549;

/// A symmetric periodic orbit started on the xz-plane crossing (y = ẋ = ż = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodicOrbit {
    pub x0: f64,
    pub z0: f64,
    pub vy0: f64,
    /// Period, non-dimensional.
    pub period: f64,
}

impl PeriodicOrbit {
    pub fn state(&self) -> Vector6<f64> {
        Vector6::new(self.x0, 0.0, self.z0, 0.0, self.vy0, 0.0)
    }
}

/// L2 southern 9:2 synodic-resonant NRHO, apolune (docs/constants.md §NRHO).
pub const NRHO_9_2: PeriodicOrbit =
    PeriodicOrbit { x0: 1.022028212292215, z0: -0.182101400516527, vy0: -0.103270948781423, period: 1.511199419270581 };
/// L2 southern NRHO with a 7.000 d period, apolune (the paper's literal reading, docs/constants.md §NRHO).
pub const NRHO_7D: PeriodicOrbit =
    PeriodicOrbit { x0: 1.029653939795376, z0: -0.186897736270031, vy0: -0.119293980376272, period: 1.611982136353091 };

/// CR3BP equations of motion, non-dimensional barycentric synodic frame.
pub fn rhs(s: &Vector6<f64>) -> Vector6<f64> {
    let (x, y, z) = (s[0], s[1], s[2]);
    let r1 = ((x + MU).powi(2) + y * y + z * z).sqrt();
    let r2 = ((x - 1.0 + MU).powi(2) + y * y + z * z).sqrt();
    let (k1, k2) = ((1.0 - MU) / r1.powi(3), MU / r2.powi(3));
    Vector6::new(
        s[3],
        s[4],
        s[5],
        2.0 * s[4] + x - k1 * (x + MU) - k2 * (x - 1.0 + MU),
        -2.0 * s[3] + y - k1 * y - k2 * y,
        -k1 * z - k2 * z,
    )
}

/// Jacobi constant `C = x² + y² + 2(1−μ)/r₁ + 2μ/r₂ − v²`.
pub fn jacobi(s: &Vector6<f64>) -> f64 {
    let (x, y, z) = (s[0], s[1], s[2]);
    let r1 = ((x + MU).powi(2) + y * y + z * z).sqrt();
    let r2 = ((x - 1.0 + MU).powi(2) + y * y + z * z).sqrt();
    x * x + y * y + 2.0 * (1.0 - MU) / r1 + 2.0 * MU / r2 - (s[3] * s[3] + s[4] * s[4] + s[5] * s[5])
}

/// The synodic ↔ MCI mapping of the module doc, anchored at the epoch axes `c0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SynodicMap {
    pub c0: Matrix3<f64>,
}

impl SynodicMap {
    fn axes(&self, t: f64) -> Matrix3<f64> {
        self.c0 * Rotation3::from_axis_angle(&Vector3::z_axis(), t / TU).into_inner()
    }

    /// Non-dimensional synodic state → MCI position (m) and velocity (m/s) at FMU time `t` (s).
    pub fn to_mci(&self, t: f64, s: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let m = self.axes(t);
        let rho = Vector3::new(s[0] - (1.0 - MU), s[1], s[2]) * LU;
        let w = Vector3::new(0.0, 0.0, 1.0 / TU);
        (m * rho, m * (Vector3::new(s[3], s[4], s[5]) * VU + w.cross(&rho)))
    }

    /// Inverse of [`Self::to_mci`].
    pub fn from_mci(&self, t: f64, r: &Vector3<f64>, v: &Vector3<f64>) -> Vector6<f64> {
        let mt = self.axes(t).transpose();
        let rho = mt * r;
        let w = Vector3::new(0.0, 0.0, 1.0 / TU);
        let vr = (mt * v - w.cross(&rho)) / VU;
        Vector6::new(rho[0] / LU + 1.0 - MU, rho[1] / LU, rho[2] / LU, vr[0], vr[1], vr[2])
    }

    /// Earth position relative to the Moon in MCI at FMU time `t`: on the circle of radius LU (CR3BP).
    pub fn earth_circular(&self, t: f64) -> Vector3<f64> {
        self.axes(t) * Vector3::new(-LU, 0.0, 0.0)
    }

    /// Earth position relative to the Moon on a Kepler ellipse of eccentricity `e`, semi-major axis LU and mean
    /// motion 1/TU in the epoch plane, at perigee at t = 0 (ER3BP).
    pub fn earth_elliptic(&self, t: f64, e: f64) -> Vector3<f64> {
        let m = t / TU;
        let mut ea = m;
        for _ in 0..30 {
            let d = (ea - e * ea.sin() - m) / (1.0 - e * ea.cos());
            ea -= d;
            if d.abs() < 1e-16 {
                break;
            }
        }
        let (s, c) = ea.sin_cos();
        // Moon relative to Earth in the orbit plane, perigee along x̂₀.
        let moon = Vector3::new(LU * (c - e), LU * (1.0 - e * e).sqrt() * s, 0.0);
        -(self.c0 * moon)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mapping_round_trips() {
        let map = SynodicMap { c0: Rotation3::from_euler_angles(0.4, -0.2, 1.3).into_inner() };
        let s = NRHO_9_2.state();
        for t in [0.0, 1.0e5, 3.3e5] {
            let (r, v) = map.to_mci(t, &s);
            assert!((map.from_mci(t, &r, &v) - s).amax() < 1e-14);
        }
    }

    #[test]
    fn elliptic_earth_distance_spans_perigee_to_apogee() {
        let map = SynodicMap { c0: Matrix3::identity() };
        let e = ER3BP_ECCENTRICITY;
        assert!((map.earth_elliptic(0.0, e).norm() - LU * (1.0 - e)).abs() < 1e-6);
        let half = std::f64::consts::PI * TU;
        assert!((map.earth_elliptic(half, e).norm() - LU * (1.0 + e)).abs() < 1e-6);
        assert!((map.earth_elliptic(0.0, 0.0) - map.earth_circular(0.0)).amax() < 1e-6);
    }
}
