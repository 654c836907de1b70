//! Target-fixed docking geometry (paper §3.1.4: the docking point is displaced from the centre of mass, so the
//! terminal condition of eq. 24 is set on the ports) and the final-approach sphere of §5.1.3.

use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Radius of the final-approach sphere about the target (paper §5.1.3: 200 m), m.
pub const FAS_RADIUS: f64 = 200.0;

/// Target-fixed docking geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Docking {
    /// Docking port on the target, target body axes, m.
    pub port_t: Vector3<f64>,
    /// Docking port on the chaser, chaser body axes, m.
    pub port_c: Vector3<f64>,
    /// Docking axis, target body axes: from the target port towards the approaching chaser (unit).
    pub axis_t: Vector3<f64>,
}

impl Default for Docking {
    /// The ports at the end faces of the default spacecraft boxes ([`crate::spacecraft::DEFAULT_CRAFT`]): the −z_B
    /// face of the target (20 m long) and the +z_B face of the chaser (6 m); docking axis −z_B of the target.
    fn default() -> Self {
        Self {
            port_t: Vector3::new(0.0, 0.0, -10.0),
            port_c: Vector3::new(0.0, 0.0, 3.0),
            axis_t: Vector3::new(0.0, 0.0, -1.0),
        }
    }
}

impl Docking {
    /// Relative position (target body axes) that puts the aligned chaser's port `d` metres out along the axis.
    pub fn on_axis(&self, d: f64) -> Vector3<f64> {
        self.port_t + self.axis_t.normalize() * d - self.port_c
    }

    /// Port-to-port position and velocity errors (m, m/s) of the relative state `x = r_C − r_T`, `ẋ` (inertial
    /// axes) with attitudes `q_IB` and body rates `ω` of target and chaser: `|x + A_C p_C − A_T p_T|` and
    /// `|ẋ + A_C (ω_C × p_C) − A_T (ω_T × p_T)|` (the position and velocity rows of eq. 24 at the ports).
    pub fn error(
        &self,
        x: &Vector3<f64>,
        xdot: &Vector3<f64>,
        q_t: &UnitQuaternion<f64>,
        w_t: &Vector3<f64>,
        q_c: &UnitQuaternion<f64>,
        w_c: &Vector3<f64>,
    ) -> (f64, f64) {
        let pos = x + q_c * self.port_c - q_t * self.port_t;
        let vel = xdot + q_c * w_c.cross(&self.port_c) - q_t * w_t.cross(&self.port_t);
        (pos.norm(), vel.norm())
    }
}
