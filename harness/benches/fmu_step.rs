//! Criterion benchmark of one `fmi2DoStep` of 1 s of the CislunarDynamics FMU near apolune, through the
//! harness importer (the full FMI call path a master pays). Build the FMU first with `cargo xtask fmus`.

use criterion::{criterion_group, criterion_main, Criterion};
use harness::fmi::Fmu;
use std::path::PathBuf;
use std::time::{Duration, Instant};

fn benches(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/CislunarDynamics.fmu");
    let fmu = Fmu::load(&path).unwrap_or_else(|e| panic!("{e} (run `cargo xtask fmus` first)"));
    let mut inst = fmu.instantiate("bench", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // The default target starts at apolune; rewind every simulated hour so the steps stay near it.
    let apolune = inst.get_fmu_state().unwrap();
    c.bench_function("fmu_do_step_1s_near_apolune", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            let mut t = 0.0;
            for k in 0..iters {
                if k % 3600 == 0 {
                    inst.set_fmu_state(&apolune).unwrap();
                    t = 0.0;
                }
                let start = Instant::now();
                inst.do_step(t, 1.0, true).unwrap();
                total += start.elapsed();
                t += 1.0;
            }
            total
        })
    });
}

criterion_group!(name = fmu_step; config = Criterion::default().sample_size(30); targets = benches);
criterion_main!(fmu_step);
