//! The default rendezvous scenario as the FMUs set it up: the guidance's internal model with the default
//! spacecraft of CislunarDynamics, and the target at the 9:2 NRHO aposelene at the epoch with body axes LVLH
//! turned 180° about V-bar (z_B = −R-bar), the convention of `harness campaign`.

use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::NRHO_9_2;
use cislunar::ephemeris::{bundled_path, Ephemeris, EphemerisError};
use cislunar::frames::Lvlh;
use cislunar::plant::{idx, Control, Model, Plant, Spacecraft, State, Switches};
use cislunar_dynamics::{box_inertia, DEFAULT_CRAFT};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use std::sync::Arc;

/// The guidance model's switches: FER4BP with Sun and SRP, gravity gradient; no eclipses, no SRP torque.
pub fn switches() -> Switches {
    Switches { eclipse: false, srp_torque: false, ..Switches::default() }
}

/// Default spacecraft `k` (0 target, 1 chaser) of CislunarDynamics.
pub fn spacecraft(k: usize) -> Spacecraft {
    let (_, m, [a, b, c], area, cp_z) = DEFAULT_CRAFT[k];
    let [xx, yy, zz, ..] = box_inertia(m, a, b, c);
    Spacecraft {
        mass: m,
        inertia: Matrix3::from_diagonal(&Vector3::new(xx, yy, zz)),
        srp_area: area,
        srp_cr: 1.3,
        cp: Vector3::new(0.0, 0.0, cp_z),
    }
}

/// The guidance model at `epoch` with the bundled ephemeris.
pub fn plant(epoch: f64) -> Result<Plant, String> {
    let eph = Ephemeris::from_file(&bundled_path()).map_err(|e: EphemerisError| e.to_string())?;
    Plant::new(Model::Fer4bp, epoch, Arc::new(eph), spacecraft(0), spacecraft(1), switches()).map_err(|e| e.to_string())
}

/// [`plant`] at the default epoch.
pub fn default_plant() -> Plant {
    plant(DEFAULT_EPOCH).expect("bundled ephemeris covers the default epoch")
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

/// Target attitude whose body axes are the LVLH of `s` turned 180° about V-bar ([`lvlh_flipped`]).
pub fn target_attitude(p: &Plant, t: f64, s: &State) -> UnitQuaternion<f64> {
    lvlh_flipped(&p.lvlh(t, s, &Control::default()))
}

/// Target-body components → LVLH components for a target in the [`lvlh_flipped`] attitude: (x, −y, −z).
pub fn body_to_lvlh(v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v[0], -v[1], -v[2])
}

/// 26-state at t = 0: target at the 9:2 NRHO aposelene (not rotating), chaser at LVLH `x_l` with LVLH
/// velocity `v_l`, attitude the target's turned by `tilt` (chaser axes), rate zero.
pub fn state(p: &Plant, x_l: Vector3<f64>, v_l: Vector3<f64>, tilt: UnitQuaternion<f64>) -> State {
    let (r, v) = p.synodic.to_mci(0.0, &NRHO_9_2.state());
    let mut s = State::zeros();
    s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
    s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
    let q_t = target_attitude(p, 0.0, &s);
    s.fixed_rows_mut::<4>(idx::Q_T).copy_from(&q_t.as_ref().coords);
    let (x, xd) = p.lvlh(0.0, &s, &Control::default()).from_lvlh(&x_l, &v_l);
    s.fixed_rows_mut::<3>(idx::X).copy_from(&x);
    s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&xd);
    s.fixed_rows_mut::<4>(idx::Q_C).copy_from(&(q_t * tilt).as_ref().coords);
    s
}
