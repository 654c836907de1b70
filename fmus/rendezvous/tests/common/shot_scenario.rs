//! The controlled-shot scenario shared by tests/shooting.rs and benches/shot.rs (included by `#[path]` in both,
//! so the test and the bench measure the same shot): a Gateway-like target on the 9:2 NRHO and a 10 t chaser
//! ~200 m away, both slowly tumbling, and a realistic 1 h parameter vector.

use cislunar::attitude::to_xyzw;
use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::NRHO_9_2;
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::plant::{idx, Model, Plant, Spacecraft, State, Switches};
use cislunar_rendezvous::control::Parametrisation;
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::sync::Arc;

/// Gateway-like target and a 10 t chaser.
pub fn plant(switches: Switches) -> Plant {
    let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
    let target = Spacecraft {
        mass: 4e5,
        inertia: Matrix3::from_diagonal(&Vector3::new(1.2e7, 1.1e7, 0.9e7)),
        srp_area: 1000.0,
        srp_cr: 1.3,
        cp: Vector3::new(0.0, 0.0, 0.1),
    };
    let chaser = Spacecraft {
        mass: 1e4,
        inertia: Matrix3::from_diagonal(&Vector3::new(2.5e4, 2.0e4, 1.5e4)),
        srp_area: 50.0,
        srp_cr: 1.3,
        cp: Vector3::new(0.02, -0.03, 0.05),
    };
    Plant::new(Model::Fer4bp, DEFAULT_EPOCH, eph, target, chaser, switches).unwrap()
}

/// Target on the 9:2 NRHO (as the dynamics FMU's default), chaser ~200 m away, both slowly tumbling.
pub fn start(p: &Plant) -> State {
    let (r, v) = p.synodic.to_mci(0.0, &NRHO_9_2.state());
    let mut s = State::zeros();
    s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
    s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
    s.fixed_rows_mut::<4>(idx::Q_T).copy_from(&to_xyzw(&UnitQuaternion::from_euler_angles(0.3, -0.2, 1.1)));
    s.fixed_rows_mut::<3>(idx::W_T).copy_from(&Vector3::new(1e-4, -2e-4, 3e-4));
    s.fixed_rows_mut::<3>(idx::X).copy_from(&Vector3::new(-150.0, 120.0, 50.0));
    s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&Vector3::new(0.02, -0.01, 0.005));
    s.fixed_rows_mut::<4>(idx::Q_C).copy_from(&to_xyzw(&UnitQuaternion::from_euler_angles(-0.5, 0.4, 2.0)));
    s.fixed_rows_mut::<3>(idx::W_C).copy_from(&Vector3::new(2e-3, -1e-3, 1.5e-3));
    s
}

/// A realistic parameter vector for a 200 m, 1 h manoeuvre: translational u ~ 1e-4, rotational u ~ 1e-6.
pub fn sample_p(par: &Parametrisation) -> Vec<f64> {
    let mut p: Vec<f64> = (0..par.n()).map(|i| (i as f64 * 2.3 + 0.7).sin()).collect();
    let alpha = 3 * (par.poly_degree + 1);
    for (i, x) in p.iter_mut().enumerate() {
        *x *= if i < alpha { 1e-4 } else { 1e-6 };
    }
    let tau = par.tau_index();
    p[tau..tau + 3].copy_from_slice(&[6.0, 3.0, 4.5]);
    p[par.tf_index()] = 3600.0;
    p
}
