//! Criterion: one 1 s step of the camera model with 25 markers (noise on), in process through its value table.

use cislunar_camera::CameraModel;
use criterion::{criterion_group, criterion_main, Criterion};
use fmi2::testing::Sim;
use fmi2::{Context, FmuModel};

fn bench(c: &mut Criterion) {
    let mut s = Sim::<CameraModel>::default();
    s.set("rel.x[3]", -50.0);
    s.init().unwrap();
    assert_eq!(s.int("meas.count"), 25);
    let Sim { mut v, mut m, .. } = s;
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
