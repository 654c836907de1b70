//! Criterion benchmark of system snapshots and of step rejection's cost when no FMU refuses (docs/fmi.md §System
//! snapshots, §Step rejection), on nav.json (six FMUs, 1 s steps) through the harness master. Build the FMUs
//! first with `cargo xtask fmus`.

use criterion::{criterion_group, criterion_main, Criterion};
use harness::campaign;
use harness::master::{Plan, System, SystemSpec};
use std::path::PathBuf;
use std::time::{Duration, Instant};

fn nav_plan() -> Plan {
    let fmu_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    let file = campaign::default_system_file();
    let spec = SystemSpec::load(&file).unwrap_or_else(|e| panic!("{e}"));
    let base = file.parent().unwrap().to_path_buf();
    Plan::new(spec, "nav.json", &base, &fmu_dir).unwrap_or_else(|e| panic!("{e} (run `cargo xtask fmus` first)"))
}

/// A nav system run to 100 s.
fn at_100_s(plan: &Plan) -> System<'_> {
    let mut sys = System::instantiate(plan, "bench").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    while sys.t < 100.0 {
        sys.advance().unwrap();
    }
    sys
}

/// One `System::advance` of 1 s from 100 s on, rewound to 100 s every 600 steps (restore not timed).
fn advance(c: &mut Criterion, name: &str, plan: &Plan) {
    let mut sys = at_100_s(plan);
    let start = sys.save().unwrap();
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for k in 0..iters {
                if k % 600 == 0 {
                    sys.restore(&start).unwrap();
                }
                let t0 = Instant::now();
                sys.advance().unwrap();
                total += t0.elapsed();
            }
            total
        })
    });
}

fn benches(c: &mut Criterion) {
    let plan = nav_plan();
    let mut sys = at_100_s(&plan);
    let snap = sys.save().unwrap();
    eprintln!("nav.json snapshot at 100 s: {} bytes", snap.to_bytes().len());
    c.bench_function("nav_save", |b| b.iter(|| sys.save().unwrap()));
    c.bench_function("nav_restore", |b| b.iter(|| sys.restore(&snap).unwrap()));
    c.bench_function("nav_snapshot_to_bytes", |b| b.iter(|| snap.to_bytes()));
    advance(c, "nav_advance_rollback_off", &plan);
    let mut with = plan.clone();
    with.set_rollback(Some(0.125)).unwrap();
    advance(c, "nav_advance_rollback_on_no_refusal", &with);
}

criterion_group!(name = snapshot; config = Criterion::default().sample_size(20); targets = benches);
criterion_main!(snapshot);
