//! `harness soak` (issue 12 acceptance 6): systems flown back to back in one process keep a flat resident memory.
//! The approach system (HP2 → docking, the mission's final approach) is flown 4 times: after the warm-up the
//! process must grow by less than 1 MiB (the bound of the per-FMU soak of the same acceptance), every run must
//! dock, and soak.csv / soak.json must agree with each other. The 100-run mission soak is recorded in
//! docs/mission.md §Soak and BENCHMARKS.md (wall times are measured there, not asserted here).

use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn four_approaches_back_to_back_keep_memory_flat() {
    let fmus = root().join("../target/fmu");
    assert!(fmus.join("RendezvousGuidance.fmu").is_file(), "{} lacks the FMUs: run `cargo xtask fmus`", fmus.display());
    let runs = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["soak", "--runs", "4", "--warmup", "2", "--name", "s", "--system"])
        .arg(root().join("systems/approach.json"))
        .arg("--runs-dir")
        .arg(runs.path())
        .arg("--fmu-dir")
        .arg(&fmus)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "harness soak failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    let dir = runs.path().join("s");
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("soak.json")).unwrap()).unwrap();
    let csv = std::fs::read_to_string(dir.join("soak.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no {name} in {csv}"));
    let rows: Vec<Vec<&str>> = csv.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 4, "{csv}");
    assert!(rows.iter().all(|r| r[col("end")] == "Docked"), "{csv}");
    assert_eq!(s["docked"], 4, "{s}");
    let rss = |i: usize| rows[i][col("rss_bytes")].parse::<i64>().unwrap();
    // One thread flies the runs: each run's CPU time is positive and at most its wall time (plus the 10 ms tick).
    let num = |i: usize, name: &str| rows[i][col(name)].parse::<f64>().unwrap();
    for i in 0..4 {
        assert!(num(i, "cpu_s") > 0.0 && num(i, "cpu_s") <= num(i, "wall_s") + 0.02, "run {i}:\n{csv}");
    }
    let cpu_mean = (num(2, "cpu_s") + num(3, "cpu_s")) / 2.0;
    assert!((s["cpu_mean_s"].as_f64().unwrap() - cpu_mean).abs() < 1e-9, "{s}\n{csv}");
    assert_eq!(s["rss_after_warmup_bytes"].as_i64().unwrap(), rss(1), "{s}\n{csv}");
    assert_eq!(s["rss_last_bytes"].as_i64().unwrap(), rss(3), "{s}\n{csv}");
    let growth = rss(3) - rss(1);
    assert_eq!(s["rss_growth_bytes"].as_i64().unwrap(), growth);
    assert!(growth < 1 << 20, "resident memory grew by {growth} bytes over runs 2–3:\n{csv}");
    // The heap in use (mallinfo2), to the byte: what a leak would add, without the allocator's caching.
    let heap = |i: usize| rows[i][col("heap_bytes")].parse::<i64>().unwrap();
    assert_eq!(s["heap_last_bytes"].as_i64().unwrap(), heap(3), "{s}\n{csv}");
    assert!(heap(1) > 0 && heap(3) - heap(1) < 1 << 20, "heap in use grew over runs 2–3:\n{csv}");
}

#[test]
fn a_warmup_that_leaves_no_run_is_refused_by_name() {
    let out =
        Command::new(env!("CARGO_BIN_EXE_harness")).args(["soak", "--runs", "3", "--warmup", "3"]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--warmup 3") && err.contains("--runs 3"), "{err}");
}
