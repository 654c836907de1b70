//! The default rendezvous scenario as the FMUs set it up: the guidance's internal model with the default
//! spacecraft of [`cislunar::spacecraft`] (those of CislunarDynamics), and the target at the 9:2 NRHO aposelene
//! at the epoch with body axes LVLH turned 180° about V-bar (z_B = −R-bar), the convention of `harness campaign`.

use crate::error::GuidanceError;
use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::NRHO_9_2;
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::frames::lvlh_flipped;
use cislunar::plant::{idx, Control, Model, Plant, State, Switches};
use cislunar::spacecraft::default_spacecraft;
use nalgebra::{UnitQuaternion, Vector3};
use std::sync::Arc;

/// The guidance model's switches: FER4BP with Sun and SRP, gravity gradient; no eclipses, no SRP torque.
pub fn switches() -> Switches {
    Switches { eclipse: false, srp_torque: false, ..Switches::default() }
}

/// The guidance model at `epoch` with the bundled ephemeris.
pub fn plant(epoch: f64) -> Result<Plant, GuidanceError> {
    let eph = Ephemeris::from_file(&bundled_path())?;
    Ok(Plant::new(Model::Fer4bp, epoch, Arc::new(eph), default_spacecraft(0), default_spacecraft(1), switches())?)
}

/// [`plant`] at the default epoch.
pub fn default_plant() -> Plant {
    plant(DEFAULT_EPOCH).expect("bundled ephemeris covers the default epoch")
}

/// Target attitude whose body axes are the LVLH of `s` turned 180° about V-bar ([`lvlh_flipped`]).
pub fn target_attitude(p: &Plant, t: f64, s: &State) -> UnitQuaternion<f64> {
    lvlh_flipped(&p.lvlh(t, s, &Control::default()))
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
