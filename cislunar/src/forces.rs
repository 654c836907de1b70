//! Force models of eqs. (1)–(2) in the Moon-centred inertial frame: point-mass gravity, third bodies with the
//! indirect term, cannonball solar radiation pressure and the conical shadow of the Earth and the Moon.

use crate::constants::{AU, R_SUN, SRP_P0};
use nalgebra::Vector3;

/// Central point-mass acceleration `−μ r/|r|³` at `r` relative to the body.
pub fn point_mass(mu: f64, r: &Vector3<f64>) -> Vector3<f64> {
    let r2 = r.norm_squared();
    -r * (mu / (r2 * r2.sqrt()))
}

/// Third-body acceleration in a frame centred on another body: direct term at `r − r_b` plus the indirect term
/// (minus the acceleration the third body gives the frame's centre), `−μ [(r − r_b)/|r − r_b|³ + r_b/|r_b|³]`.
pub fn third_body(mu: f64, r: &Vector3<f64>, r_b: &Vector3<f64>) -> Vector3<f64> {
    point_mass(mu, &(r - r_b)) - point_mass(mu, &(-r_b))
}

/// Apparent geometry of the Sun and an occulting sphere seen from a spacecraft (Montenbruck & Gill §3.4.2).
struct Occultation {
    /// cos of the apparent separation c of the two centres.
    cos_c: f64,
    /// sin of the apparent radii: a (Sun) and b (occulting body).
    sin_a: f64,
    sin_b: f64,
    /// The spacecraft is inside the occulting body.
    inside: bool,
}

impl Occultation {
    fn new(r: &Vector3<f64>, r_sun: &Vector3<f64>, r_body: &Vector3<f64>, radius: f64) -> Self {
        let s = r_sun - r;
        let b = r_body - r;
        let (ds, db) = (s.norm(), b.norm());
        let cos_c = (s.dot(&b) / (ds * db)).clamp(-1.0, 1.0);
        Self { cos_c, sin_a: R_SUN / ds, sin_b: (radius / db).min(1.0), inside: db <= radius }
    }

    fn cos_a_cos_b(&self) -> (f64, f64) {
        ((1.0 - self.sin_a * self.sin_a).sqrt(), (1.0 - self.sin_b * self.sin_b).sqrt())
    }

    /// Smooth functions that change sign at the shadow boundaries: [cos c − cos(a + b), cos c − cos(b − a)];
    /// the first is positive inside the penumbra (partial or deeper), the second inside the umbra or the
    /// annular region. Trigonometry-free, so cheap enough for event location in the right-hand side.
    fn boundaries(&self) -> [f64; 2] {
        let (ca, cb) = self.cos_a_cos_b();
        let sab = self.sin_a * self.sin_b;
        [self.cos_c - (ca * cb - sab), self.cos_c - (ca * cb + sab)]
    }
}

/// Shadow-boundary functions of a spacecraft at `r` for an occulting sphere (see [`sunlit_fraction`]): each
/// changes sign where the sunlit fraction stops being smooth (entering or leaving the penumbra, the umbra).
pub fn shadow_boundaries(r: &Vector3<f64>, r_sun: &Vector3<f64>, r_body: &Vector3<f64>, radius: f64) -> [f64; 2] {
    Occultation::new(r, r_sun, r_body, radius).boundaries()
}

/// Sunlit fraction ν ∈ [0, 1] of a spacecraft at `r` behind an occulting sphere of radius `radius` centred at
/// `r_body`, with the Sun at `r_sun` (conical model, Montenbruck & Gill, *Satellite Orbits*, §3.4.2).
pub fn sunlit_fraction(r: &Vector3<f64>, r_sun: &Vector3<f64>, r_body: &Vector3<f64>, radius: f64) -> f64 {
    let o = Occultation::new(r, r_sun, r_body, radius);
    if o.inside {
        return 0.0; // inside the body: no sunlight (only reached by a trajectory that crashed)
    }
    // Fast exit without trigonometry (this sits in the right-hand side): no overlap when c > a + b.
    if o.boundaries()[0] < 0.0 {
        return 1.0;
    }
    let a = o.sin_a.asin(); // apparent radius of the Sun
    let bb = o.sin_b.asin(); // apparent radius of the occulting body
    let c = o.cos_c.acos(); // apparent separation
    if c >= a + bb {
        1.0
    } else if c <= bb - a {
        0.0
    } else if c <= a - bb {
        1.0 - (bb * bb) / (a * a)
    } else {
        let x = (c * c + a * a - bb * bb) / (2.0 * c);
        let y = (a * a - x * x).max(0.0).sqrt();
        let area = a * a * (x / a).clamp(-1.0, 1.0).acos() + bb * bb * ((c - x) / bb).clamp(-1.0, 1.0).acos() - c * y;
        1.0 - area / (std::f64::consts::PI * a * a)
    }
}

/// Cannonball SRP acceleration at `r` with the Sun at `r_sun` (same origin), pointing away from the Sun:
/// `ν P₀ (AU/d)² C_R A/m ŝ`, ŝ = unit vector Sun → spacecraft.
pub fn srp(r: &Vector3<f64>, r_sun: &Vector3<f64>, cr: f64, area_over_mass: f64, nu: f64) -> Vector3<f64> {
    let d = r - r_sun;
    let dist = d.norm();
    d * (nu * SRP_P0 * (AU / dist).powi(2) * cr * area_over_mass / dist)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::{GM_SUN, R_EARTH};

    #[test]
    fn third_body_vanishes_at_centre_and_is_tidal_nearby() {
        let r_b = Vector3::new(1.5e11, 0.0, 0.0);
        assert_eq!(third_body(GM_SUN, &Vector3::zeros(), &r_b), Vector3::zeros());
        // Along the line to the body the tidal term is 2μ x/|r_b|³ to first order.
        let x = Vector3::new(7.0e7, 0.0, 0.0);
        let a = third_body(GM_SUN, &x, &r_b);
        let tidal = 2.0 * GM_SUN * 7.0e7 / 1.5e11f64.powi(3);
        assert!((a[0] - tidal).abs() < 2e-3 * tidal, "{} vs {}", a[0], tidal);
    }

    #[test]
    fn shadow_regimes() {
        let sun = Vector3::new(AU, 0.0, 0.0);
        let earth = Vector3::zeros();
        // Sunlit: beside the Earth.
        assert_eq!(sunlit_fraction(&Vector3::new(0.0, 3.0e7, 0.0), &sun, &earth, R_EARTH), 1.0);
        // Umbra: straight behind the Earth, close in.
        assert_eq!(sunlit_fraction(&Vector3::new(-1.0e7, 0.0, 0.0), &sun, &earth, R_EARTH), 0.0);
        // Penumbra: across the shadow edge the fraction is strictly between 0 and 1 and monotone.
        let mut last = 0.0;
        for i in 0..200 {
            let y = 6.0e6 + i as f64 * 1.0e4;
            let nu = sunlit_fraction(&Vector3::new(-1.0e8, y, 0.0), &sun, &earth, R_EARTH);
            assert!(nu >= last - 1e-12 && (0.0..=1.0).contains(&nu));
            last = nu;
        }
        assert!(last == 1.0);
    }

    #[test]
    fn boundary_functions_change_sign_where_the_fraction_stops_being_one_or_zero() {
        let sun = Vector3::new(AU, 0.0, 0.0);
        let earth = Vector3::zeros();
        for i in 0..400 {
            let r = Vector3::new(-1.0e8, 5.0e6 + i as f64 * 1.0e4, 0.0);
            let nu = sunlit_fraction(&r, &sun, &earth, R_EARTH);
            let [pen, umb] = shadow_boundaries(&r, &sun, &earth, R_EARTH);
            assert_eq!(pen < 0.0, nu == 1.0, "penumbra boundary at y = {}", r[1]);
            assert_eq!(umb > 0.0, nu == 0.0, "umbra boundary at y = {}", r[1]);
        }
    }

    #[test]
    fn srp_magnitude_at_one_au() {
        let sun = Vector3::new(-AU, 0.0, 0.0);
        let a = srp(&Vector3::zeros(), &sun, 1.3, 0.01, 1.0);
        assert!((a.norm() - SRP_P0 * 1.3 * 0.01).abs() < 1e-20 && a[0] > 0.0);
    }
}
