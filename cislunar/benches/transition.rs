//! Criterion benchmark of the 12-revolution CR3BP → FER4BP NRHO transition (issue 3; BENCHMARKS.md
//! "Mission design (issue 3)").

use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::transition::{transition, Config};
use criterion::{criterion_group, criterion_main, Criterion};
use std::sync::Arc;

fn bench(c: &mut Criterion) {
    let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
    // The figures BENCHMARKS.md quotes next to the time: patch points, Newton iterations and the continuity of
    // the converged solution re-propagated without STMs (max position and velocity defect over the patch points).
    let t = transition(&Config::default(), eph.clone()).unwrap();
    let (dp, dv) = t.final_defects.iter().fold((0.0f64, 0.0f64), |(p, v), &(a, b)| (p.max(a), v.max(b)));
    eprintln!(
        "transition_9_2_12rev: {} patch points, {} Newton iterations, continuity {:.2e} m / {:.2e} m/s",
        t.nodes.len(),
        t.history.len() - 1,
        dp,
        dv
    );
    let mut g = c.benchmark_group("design");
    g.sample_size(10);
    g.bench_function("transition_9_2_12rev", |b| b.iter(|| transition(&Config::default(), eph.clone()).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
