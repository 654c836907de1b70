//! Criterion: one 1 s step of the camera model with 25 markers (noise on), in process through its value table.

use cislunar_camera::CameraModel;
use criterion::{criterion_group, criterion_main, Criterion};
use fmi2::{Context, FmuModel, Values};

fn bench(c: &mut Criterion) {
    let vars = CameraModel::variables();
    let vr = |n: &str| vars.iter().position(|v| v.name == n).unwrap();
    let mut v = Values::start::<CameraModel>();
    v.set_real(vr("rel.x[3]"), -50.0);
    let mut m = CameraModel::new(None);
    m.initialize(&mut v, &mut Context::new(None)).unwrap();
    assert_eq!(v.integer(vr("meas.count")), 25);
    let mut t = 0.0;
    c.bench_function("camera doStep 1 s, 25 markers", |b| {
        b.iter(|| {
            m.do_step(&mut v, t, 1.0, &mut Context::new(None)).unwrap();
            t += 1.0;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
