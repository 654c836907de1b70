//! Plant checks against conserved quantities and analytic facts (issue: dynamics plant, acceptance 3).

use cislunar::attitude::{from_xyzw, to_xyzw};
use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::{jacobi, NRHO_9_2, TU};
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, Control, Model, Plant, State, Switches};
use cislunar::spacecraft::default_spacecraft;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::sync::Arc;

fn plant(model: Model, switches: Switches) -> Plant {
    let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
    Plant::new(model, DEFAULT_EPOCH, eph, default_spacecraft(0), default_spacecraft(1), switches).unwrap()
}

fn ode() -> Dop853<26> {
    Dop853::new(tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]))
}

/// Target on the 9:2 NRHO (synodic map at t = 0), chaser 1 km along MCI x, both at rest in attitude.
fn nrho_state(p: &Plant) -> State {
    let (r, v) = p.synodic.to_mci(0.0, &NRHO_9_2.state());
    let mut s = State::zeros();
    s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
    s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
    s[idx::Q_T + 3] = 1.0;
    s[idx::X] = 1000.0;
    s[idx::Q_C + 3] = 1.0;
    s
}

#[test]
fn cr3bp_nrho_closes_after_one_period() {
    let p = plant(Model::Cr3bp, Switches::default());
    let s0 = nrho_state(&p);
    let t1 = NRHO_9_2.period * TU;
    let s1 = p.propagate(&mut ode(), 0.0, &s0, t1, &Control::default(), &Control::default()).unwrap();
    let syn =
        p.synodic.from_mci(t1, &s1.fixed_rows::<3>(idx::R_T).into_owned(), &s1.fixed_rows::<3>(idx::V_T).into_owned());
    let dr = (syn.fixed_rows::<3>(0) - NRHO_9_2.state().fixed_rows::<3>(0)).norm() * cislunar::cr3bp::LU;
    assert!(dr < 1.0, "9:2 NRHO closure error after one period: {dr} m");
}

#[test]
fn cr3bp_jacobi_constant_is_conserved_over_ten_periods() {
    let p = plant(Model::Cr3bp, Switches::default());
    let mut s = nrho_state(&p);
    let c0 = jacobi(&NRHO_9_2.state());
    let mut ode = ode();
    let period = NRHO_9_2.period * TU;
    let mut worst: f64 = 0.0;
    for k in 0..10 {
        let (t0, t1) = (k as f64 * period, (k + 1) as f64 * period);
        s = p.propagate(&mut ode, t0, &s, t1, &Control::default(), &Control::default()).unwrap();
        let syn = p.synodic.from_mci(
            t1,
            &s.fixed_rows::<3>(idx::R_T).into_owned(),
            &s.fixed_rows::<3>(idx::V_T).into_owned(),
        );
        worst = worst.max(((jacobi(&syn) - c0) / c0).abs());
    }
    assert!(worst < 1e-10, "Jacobi constant relative drift {worst:e}");
}

/// Torque-free rigid body with a full (non-diagonal) inertia tensor: inertial angular momentum and rotational
/// energy are conserved.
#[test]
fn torque_free_attitude_conserves_momentum_and_energy() {
    let mut p = plant(Model::Fer4bp, Switches { gravity_gradient: false, srp_torque: false, ..Switches::default() });
    let r = UnitQuaternion::from_euler_angles(0.2, -0.4, 0.7).to_rotation_matrix().into_inner();
    p.target.inertia = r * Matrix3::from_diagonal(&Vector3::new(1.2e6, 1.5e6, 0.4e6)) * r.transpose();
    let p = Plant::new(p.model, p.epoch, p.ephemeris.clone(), p.target, p.chaser, p.switches).unwrap();
    let mut s = nrho_state(&p);
    let q0 = UnitQuaternion::from_euler_angles(1.0, 0.5, -0.3);
    s.fixed_rows_mut::<4>(idx::Q_T).copy_from(&to_xyzw(&q0));
    s.fixed_rows_mut::<3>(idx::W_T).copy_from(&Vector3::new(0.01, -0.02, 0.015));
    let j = p.target.inertia;
    let invariants = |s: &State| {
        let q = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
        let w = s.fixed_rows::<3>(idx::W_T).into_owned();
        (q * (j * w), 0.5 * w.dot(&(j * w)))
    };
    let (h0, e0) = invariants(&s);
    s = p.propagate(&mut ode(), 0.0, &s, 86_400.0, &Control::default(), &Control::default()).unwrap();
    let (h1, e1) = invariants(&s);
    let dh = (h1 - h0).norm() / h0.norm();
    let de = ((e1 - e0) / e0).abs();
    assert!(dh < 1e-10 && de < 1e-10, "angular momentum drift {dh:e}, energy drift {de:e}");
}

/// Eq. (6) as integrated (relative state) agrees with propagating the chaser as an absolute body.
#[test]
fn relative_translation_matches_absolute_chaser_propagation() {
    let p = plant(Model::Fer4bp, Switches::default());
    let s0 = nrho_state(&p);
    let t1 = 2.0 * 86_400.0;
    let s1 = p.propagate(&mut ode(), 0.0, &s0, t1, &Control::default(), &Control::default()).unwrap();
    // Same plant with the chaser's mass properties moved to the target slot, started at the chaser's state.
    let swapped = Plant::new(p.model, p.epoch, p.ephemeris.clone(), p.chaser, p.chaser, p.switches).unwrap();
    let mut c0 = s0;
    let rc = s0.fixed_rows::<3>(idx::R_T) + s0.fixed_rows::<3>(idx::X);
    c0.fixed_rows_mut::<3>(idx::R_T).copy_from(&rc);
    c0.fixed_rows_mut::<3>(idx::X).fill(0.0);
    let c1 = swapped.propagate(&mut ode(), 0.0, &c0, t1, &Control::default(), &Control::default()).unwrap();
    let x_abs = c1.fixed_rows::<3>(idx::R_T) - s1.fixed_rows::<3>(idx::R_T);
    let err = (x_abs - s1.fixed_rows::<3>(idx::X)).norm();
    // The absolute difference carries the absolute propagations' error (rtol 1e-12 of ~7e7 m).
    assert!(err < 0.05, "relative vs absolute chaser after 2 d: {err} m (|x| = {})", s1.fixed_rows::<3>(idx::X).norm());
}

/// A constant control acceleration adds ½ a t² to the relative position over a short arc (to first order in the
/// gravity-gradient coupling).
#[test]
fn control_acceleration_enters_relative_motion() {
    let p = plant(Model::Fer4bp, Switches::default());
    let s0 = nrho_state(&p);
    let u = Control { a: Vector3::new(1e-3, -2e-3, 5e-4), alpha: Vector3::zeros() };
    let t1 = 100.0;
    let free = p.propagate(&mut ode(), 0.0, &s0, t1, &Control::default(), &Control::default()).unwrap();
    let pushed = p.propagate(&mut ode(), 0.0, &s0, t1, &Control::default(), &u).unwrap();
    let dx = pushed.fixed_rows::<3>(idx::X) - free.fixed_rows::<3>(idx::X);
    let expected = u.a * (0.5 * t1 * t1);
    assert!((dx - expected).norm() < 1e-6 * expected.norm(), "{dx} vs {expected}");
}

#[test]
fn epoch_outside_ephemeris_is_reported() {
    let p = plant(Model::Fer4bp, Switches::default());
    let s0 = nrho_state(&p);
    let too_far = 20.0 * 365.25 * 86_400.0;
    let err = p.propagate(&mut ode(), 0.0, &s0, too_far, &Control::default(), &Control::default()).unwrap_err();
    assert!(err.to_string().contains("outside") || err.to_string().contains("range"), "{err}");
}

/// Through the Moon's shadow in a 100 km low lunar orbit: the result must not depend on where the caller's step
/// boundaries fall relative to the shadow boundaries (the integrator restarts at each of them).
#[test]
fn eclipse_crossings_do_not_depend_on_the_callers_steps() {
    let p = plant(Model::Fer4bp, Switches::default());
    let sun = p.bodies(0.0).sun.normalize();
    let pole = sun.cross(&Vector3::z()).normalize();
    let r0 = 1_837_400.0;
    let v0 = (cislunar::constants::GM_MOON / r0).sqrt();
    let mut s0 = State::zeros();
    // Start on the sunlit side, moving so that the shadow is entered within the first quarter orbit.
    s0.fixed_rows_mut::<3>(idx::R_T).copy_from(&(sun * r0));
    s0.fixed_rows_mut::<3>(idx::V_T).copy_from(&(pole.cross(&sun) * v0));
    s0[idx::Q_T + 3] = 1.0;
    s0[idx::X] = 50.0;
    s0[idx::Q_C + 3] = 1.0;
    let t1 = 7200.0;
    let none = Control::default();
    let one = p.propagate(&mut ode(), 0.0, &s0, t1, &none, &none).unwrap();
    let (mut s, mut ode_many, mut min_sun) = (s0, ode(), 1.0f64);
    for k in 0..120 {
        s = p.propagate(&mut ode_many, k as f64 * 60.0, &s, (k + 1) as f64 * 60.0, &none, &none).unwrap();
        let r = s.fixed_rows::<3>(idx::R_T).into_owned();
        min_sun = min_sun.min(p.sunlit(&r, &p.bodies((k + 1) as f64 * 60.0)));
    }
    assert_eq!(min_sun, 0.0, "the orbit must pass through the umbra");
    let d = (one.fixed_rows::<3>(idx::R_T) - s.fixed_rows::<3>(idx::R_T)).norm();
    let dx = (one.fixed_rows::<3>(idx::X) - s.fixed_rows::<3>(idx::X)).norm();
    // Both within the position tolerance atol.r = 1e-6 m (without the restarts: 3e-6 m and 2e-6 m).
    assert!(d < 1e-6 && dx < 1e-6, "one call vs 60 s calls: target {d:e} m, relative {dx:e} m");
}
