//! Criterion benchmarks of the plant (BENCHMARKS.md): FER4BP 6-DOF right-hand side, one 9:2 NRHO period
//! (translational and 6-DOF) at rtol 1e-12, and the CR3BP period that `bench/heyoka_cr3bp.py` times with heyoka.

use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::{self, NRHO_9_2, TU};
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::integrate::{Dop853, Tolerances};
use cislunar::plant::{idx, tolerances, Control, Model, Plant, Spacecraft, State, Switches};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Matrix3, Vector3, Vector6};
use std::hint::black_box;
use std::sync::Arc;

fn plant() -> Plant {
    let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
    let sc = |m: f64, j: [f64; 3], area: f64| Spacecraft {
        mass: m,
        inertia: Matrix3::from_diagonal(&Vector3::from(j)),
        srp_area: area,
        srp_cr: 1.3,
        cp: Vector3::new(0.0, 0.0, 0.1),
    };
    Plant::new(
        Model::Fer4bp,
        DEFAULT_EPOCH,
        eph,
        sc(40_000.0, [1.3867e6, 1.3867e6, 1.0667e5], 400.0),
        sc(10_000.0, [3.75e4, 3.75e4, 1.5e4], 50.0),
        Switches::default(),
    )
    .unwrap()
}

fn initial(p: &Plant) -> State {
    let (r, v) = p.synodic.to_mci(0.0, &NRHO_9_2.state());
    let mut s = State::zeros();
    s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
    s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
    s[idx::Q_T + 3] = 1.0;
    s[idx::Q_C + 3] = 1.0;
    s[idx::X] = -1000.0;
    s
}

fn benches(c: &mut Criterion) {
    let p = plant();
    let s0 = initial(&p);
    let u = Control::default();
    let period = NRHO_9_2.period * TU;
    c.bench_function("fer4bp_rhs_6dof_two_spacecraft", |b| {
        b.iter(|| p.derivative(black_box(3600.0), black_box(&s0), &u, &u))
    });
    c.bench_function("nrho_period_fer4bp_translational_rtol1e-12", |b| {
        let f = |t: f64, s: &Vector6<f64>| {
            let r = s.fixed_rows::<3>(0).into_owned();
            let a = p.acceleration(&r, &p.target, &p.bodies(t));
            Vector6::new(s[3], s[4], s[5], a[0], a[1], a[2])
        };
        let y0 = s0.fixed_rows::<6>(0).into_owned();
        let tol = Tolerances { rtol: 1e-12, atol: Vector6::new(1e-6, 1e-6, 1e-6, 1e-9, 1e-9, 1e-9) };
        b.iter(|| Dop853::new(tol).propagate(&f, 0.0, black_box(y0), period).unwrap())
    });
    // FMU defaults: attitudes start inertially fixed and evolve under gravity-gradient and SRP torques.
    let tol = tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]);
    c.bench_function("nrho_period_fer4bp_6dof_rtol1e-12", |b| {
        b.iter(|| p.propagate(&mut Dop853::new(tol), 0.0, black_box(&s0), period, &u, &u).unwrap())
    });
    // Both bodies spinning at ~0.02 deg/s: the attitude then sets the step size.
    let mut spinning = s0;
    for wi in [idx::W_T, idx::W_C] {
        spinning.fixed_rows_mut::<3>(wi).copy_from(&Vector3::new(1e-4, -2e-4, 3e-4));
    }
    c.bench_function("nrho_period_fer4bp_6dof_spinning_rtol1e-12", |b| {
        b.iter(|| p.propagate(&mut Dop853::new(tol), 0.0, black_box(&spinning), period, &u, &u).unwrap())
    });
    c.bench_function("cr3bp_nrho_period_rtol1e-12", |b| {
        let f = |_t: f64, s: &Vector6<f64>| cr3bp::rhs(s);
        let tol = Tolerances { rtol: 1e-12, atol: Vector6::repeat(1e-12) };
        b.iter(|| Dop853::new(tol).propagate(&f, 0.0, black_box(NRHO_9_2.state()), NRHO_9_2.period).unwrap())
    });
}

criterion_group!(name = propagation; config = Criterion::default().sample_size(30); targets = benches);
criterion_main!(propagation);
