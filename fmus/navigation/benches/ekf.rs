//! Criterion: one EKF predict (1 s) plus update with 25 markers (issue 4 acceptance 5: median ≤ 20 µs).

use cislunar_navigation::ekf::{xi, Estimate, FilterModel, MatN, Onboard};
use cislunar_vision::{random_markers, StereoRig, PAPER_BOX};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let i_c = Matrix3::from_diagonal(&Vector3::new(3.75e4, 3.75e4, 1.5e4));
    let i_t = Matrix3::from_diagonal(&Vector3::new(1.3867e6, 1.3867e6, 1.0667e5));
    let rig = StereoRig {
        f_px: 0.03 / 5.5e-6,
        c: [1024.0; 2],
        size: [2048.0; 2],
        baseline: 1.0,
        mount_q: UnitQuaternion::identity(),
        mount_r: Vector3::zeros(),
        fov_limit: true,
    };
    let m = FilterModel {
        rig,
        markers: random_markers(25, 1, PAPER_BOX.0, PAPER_BOX.1),
        i_c_inv: i_c.try_inverse().unwrap(),
        i_t_inv: i_t.try_inverse().unwrap(),
        i_c,
        i_t,
        sigma_pix: 1.0,
        q_acc: 7e-14,
        q_alpha: 3e-17,
        q_thrust_scale: 1e-6,
        gate: 18.47,
    };
    let q_c = UnitQuaternion::from_euler_angles(0.3, -0.2, 0.8);
    let ob = Onboard {
        q_c,
        w_c: Vector3::new(1e-4, -2e-4, 5e-5),
        xi: xi(&Vector3::new(3e6, -1e7, -6.9e7), &Vector3::new(-3.2e8, -2e8, -5e7)),
        a_c: Vector3::zeros(),
        alpha_c: Vector3::zeros(),
    };
    let x = -(q_c * Vector3::new(0.2, -0.1, 50.0));
    let e0 = Estimate {
        x,
        v: Vector3::zeros(),
        dq: UnitQuaternion::from_euler_angles(0.01, 0.0, -0.01),
        dw: Vector3::zeros(),
        k: 0.0,
        p: MatN::identity() * 1e-4,
    };
    // Measurements of a truth close to the estimate (all 25 accepted).
    let a_ci = q_c.inverse().to_rotation_matrix().into_inner();
    let mut truth = e0.clone();
    truth.x += Vector3::new(0.01, -0.02, 0.03);
    let z: Vec<Option<[f64; 4]>> = (0..25).map(|i| m.predict_marker(&truth, &a_ci, i).map(|p| p.0)).collect();
    let mut check = e0.clone();
    m.predict(&mut check, &ob, 1.0);
    assert_eq!(m.update(&mut check, &q_c, &z).used, 25);
    c.bench_function("ekf predict 1 s + update 25 markers", |b| {
        b.iter(|| {
            let mut e = e0.clone();
            m.predict(&mut e, &ob, 1.0);
            black_box(m.update(&mut e, &q_c, black_box(&z)))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
