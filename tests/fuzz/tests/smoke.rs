//! The CI smoke run of the FMI API fuzzer: a fixed seed, 8 cases per FMU (within 60 s on the 2-core machine), over every packed FMU, each case in a
//! worker child under the oracle. Any crash, hang or state-machine violation fails the test with its shrunk
//! reproducer.

mod common;

use std::time::Duration;

use cislunar_fmi_fuzz::driver::{run, CaseLimit, Plan};

#[test]
fn fixed_seed_smoke_run_over_every_fmu_finds_nothing() {
    let fmus = common::fmus();
    let out_dir = std::env::temp_dir().join(format!("fmi-fuzz-smoke-{}", std::process::id()));
    let plan = Plan {
        exe: env!("CARGO_BIN_EXE_fmi-fuzz").into(),
        fmus: fmus.clone(),
        seed: 20261218,
        budget: Duration::from_secs(50),
        max_cases: Some(8),
        case_limit: CaseLimit::cpu(Duration::from_secs(30)),
        batch: 8,
        out_dir: out_dir.clone(),
    };
    let totals = run(&plan).unwrap();
    let _ = std::fs::remove_dir_all(&out_dir);
    assert_eq!(totals.len(), fmus.len());
    for (id, t) in &totals {
        println!("{id}: {} cases, {} calls, {} failures", t.cases, t.calls, t.failures.len());
        for f in &t.failures {
            println!("  {:?} case {}: {} ({} calls)", f.kind, f.case, f.message, f.calls_after);
        }
    }
    for (id, t) in &totals {
        assert!(t.failures.is_empty(), "{id}: {:?}", t.failures);
        assert!(t.cases >= 1 && t.calls > t.cases * 4, "{id}: {} cases, {} calls", t.cases, t.calls);
    }
}
