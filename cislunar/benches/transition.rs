//! Criterion benchmark of the 12-revolution CR3BP → FER4BP NRHO transition (issue 3; BENCHMARKS.md
//! "Mission design (issue 3)").

use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::transition::{transition, Config};
use criterion::{criterion_group, criterion_main, Criterion};
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
    let mut g = c.benchmark_group("design");
    g.sample_size(10);
    g.bench_function("transition_9_2_12rev", |b| b.iter(|| transition(&Config::default(), eph.clone()).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
