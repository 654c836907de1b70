//! `harness campaign approach` on the built FMUs (target/fmu, `cargo xtask fmus`), reduced to 2 runs of the full
//! 7200 s: both dock within the issue-5 tolerances, the summary counts agree with the per-run table, and 1, 2, 3
//! and 8 threads give bit-identical results (the 1-thread run is the reference). Slow (minutes in release).

mod common;

use harness::campaign::approach::{self, ApproachCampaign};
use std::path::Path;

/// summary.json without the fields that depend on the machine (wall time, threads).
fn summary(dir: &Path) -> serde_json::Value {
    let mut s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for k in ["wall_time_s", "threads"] {
        s.as_object_mut().unwrap().remove(k);
    }
    s
}

#[test]
fn two_runs_dock_and_are_bit_identical_on_1_2_3_and_8_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = ApproachCampaign { runs: 2, seed: 1, record: None };
    let go = |threads: usize| {
        let out = tmp.path().join(format!("t{threads}"));
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            approach::approach_command(&approach::default_system_file(), &common::fmu_dir(), &out, &cfg).unwrap()
        });
        out
    };
    let a = go(1);
    let table = |d: &Path| std::fs::read(d.join("runs.csv")).unwrap();
    let s = summary(&a);
    for threads in [2, 3, 8] {
        let b = go(threads);
        assert!(table(&a) == table(&b), "runs.csv differs between 1 and {threads} threads");
        assert_eq!(s, summary(&b), "summary.json differs between 1 and {threads} threads");
    }
    assert_eq!(s["runs"], 2);
    assert_eq!(s["docked"].as_u64().unwrap() + s["failed"].as_u64().unwrap(), 2);
    assert_eq!(s["failures"].as_array().unwrap().len() as u64, s["failed"].as_u64().unwrap());
    assert_eq!(s["failed"], 0, "failures: {}", s["failures"]);
    for (k, limit) in [
        ("dock_pos_m", 0.05),
        ("dock_vel_mps", 0.01),
        ("dock_att_deg", 0.5),
        ("max_speed_in_fas_mps", 0.1),
        ("h_exchanged_nms", 100.0),
    ] {
        let max = s["criteria"][k]["stat"]["max"].as_f64().unwrap();
        assert!(max <= limit, "{k}: max {max} > {limit}");
    }
    let rows = csv::Reader::from_path(a.join("runs.csv")).unwrap().records().count();
    assert_eq!(rows, 2);
}
