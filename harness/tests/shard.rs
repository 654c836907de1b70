//! Sharded campaigns (issue 13), through the `harness` binary on the built FMUs (target/fmu, `cargo xtask fmus`):
//! `--shard k/4` of `campaign approach`, `campaign nav`, `campaign radionav` and `design far-range` merged by `campaign merge` give
//! the same files as the local run, byte for byte — runs.csv, the CSV files, the figures and summary.json, whose
//! only excluded field is the wall time `wall_time_s` — and `campaign merge` refuses missing, duplicate,
//! mismatched and corrupt shards with an error naming the shard. Slow (minutes in release: 20 approach runs
//! twice, on approach.json cut at 3700 s).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `harness --runs-dir runs <args>`; its stdout, or its stderr as the error.
fn harness(runs: &Path, args: &[&str]) -> Result<String, String> {
    let out = Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("--fmu-dir")
        .arg(common::fmu_dir())
        .arg("--runs-dir")
        .arg(runs)
        .args(args)
        .output()
        .expect("harness runs");
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    if out.status.success() {
        Ok(text(&out.stdout))
    } else {
        Err(text(&out.stderr))
    }
}

/// The local run `<runs>/local` and the merge of `m` shards `<runs>/s<k>` into `<runs>/merged` of `campaign`.
fn local_and_merged(runs: &Path, campaign: &[&str], m: usize) {
    let mut local = campaign.to_vec();
    local.extend(["--name", "local"]);
    harness(runs, &local).unwrap();
    let mut dirs = Vec::new();
    for k in 1..=m {
        let (shard, name) = (format!("{k}/{m}"), format!("s{k}"));
        let mut a = campaign.to_vec();
        a.extend(["--shard", &shard, "--name", &name]);
        harness(runs, &a).unwrap();
        dirs.push(runs.join(name).display().to_string());
    }
    let mut a = vec!["campaign", "merge", "--name", "merged"];
    a.extend(dirs.iter().map(String::as_str));
    harness(runs, &a).unwrap();
}

/// Every file of the local run is in the merged folder with the same bytes; in summary.json the line of the wall
/// time (`wall_time_s`, pretty JSON: one line) is left out. Returns the compared file names.
fn assert_same_files(runs: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(runs.join("local"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    for name in &names {
        let read = |dir: &str| std::fs::read(runs.join(dir).join(name)).unwrap();
        let (a, b) = (read("local"), read("merged"));
        if name == "summary.json" {
            let strip = |b: &[u8]| -> String {
                let t = String::from_utf8(b.to_vec()).unwrap();
                t.lines().filter(|l| !l.trim_start().starts_with("\"wall_time_s\"")).collect::<Vec<_>>().join("\n")
            };
            assert_eq!(strip(&a), strip(&b), "{name}");
            assert!(strip(&a).len() + 20 < a.len(), "summary.json has a wall time line");
        } else {
            assert!(a == b, "{name}: merged differs from local");
        }
    }
    names
}

/// approach.json cut at 3700 s (`stop`): the closing on the radiometric estimate, the vision filter's start at
/// 3600 s and the start of the HP3 hold — every FMU and the campaign's whole output path, at ~4 CPU-s a run
/// instead of ~22 for the full approach. Written into `dir`.
fn approach_to_3700_s(dir: &Path) -> PathBuf {
    let full = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/approach.json");
    let text = std::fs::read_to_string(full).unwrap();
    let (stop, cut) = ("\"stop\": 9000.0", "\"stop\": 3700.0");
    assert!(text.contains(stop), "approach.json no longer has {stop}");
    let f = dir.join("approach_to_3700_s.json");
    std::fs::write(&f, text.replace(stop, cut)).unwrap();
    f
}

#[test]
fn approach_20_runs_as_4_shards_merge_to_the_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    let sys_dir = tmp.path().join("system");
    std::fs::create_dir_all(&sys_dir).unwrap();
    let sys = approach_to_3700_s(&sys_dir).display().to_string();
    local_and_merged(tmp.path(), &["campaign", "approach", "--runs", "20", "--seed", "1", "--system", &sys], 4);
    let names = assert_same_files(tmp.path());
    for f in ["runs.csv", "summary.json", "fig11_trajectory_lvlh.png"] {
        assert!(names.iter().any(|n| n == f), "{names:?}");
    }
    let rows = std::fs::read_to_string(tmp.path().join("merged/runs.csv")).unwrap().lines().count();
    assert_eq!(rows, 21, "header + 20 runs");
}

#[test]
fn nav_sweep_as_4_shards_merges_to_the_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    // 20 runs of each of the 5 points of the σ_pix sweep: shards mix points (task i = point i / 20, run i % 20).
    let nav = ["campaign", "nav", "--runs", "20", "--seed", "3", "--duration", "40", "--sweep", "sigma"];
    local_and_merged(tmp.path(), &nav, 4);
    let names = assert_same_files(tmp.path());
    assert!(names.iter().any(|n| n == "mean_errors.csv"), "{names:?}");
}

#[test]
fn radionav_as_4_shards_merges_to_the_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    // 8 runs of each geometry over 2 h: shards mix the geometries (task i = geometry i / 8, run i % 8).
    local_and_merged(tmp.path(), &["campaign", "radionav", "--runs", "8", "--seed", "2", "--duration", "7200"], 4);
    let names = assert_same_files(tmp.path());
    for f in ["runs.csv", "nees.csv", "summary.json"] {
        assert!(names.iter().any(|n| n == f), "{names:?}");
    }
}

#[test]
fn far_range_20_runs_as_4_shards_merge_to_the_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    let far =
        ["design", "far-range", "--revs", "6", "--runs", "20", "--seed", "7", "--days-before", "1.5", "--tofs", "2.5"];
    local_and_merged(tmp.path(), &far, 4);
    let names = assert_same_files(tmp.path());
    for f in ["monte_carlo.csv", "dv_grid.csv", "summary.json", "far_range.png"] {
        assert!(names.iter().any(|n| n == f), "{names:?}");
    }
}

/// A 2-shard navigation campaign of 4 runs of 5 s into `<runs>/<prefix>1`, `<prefix>2`, with `extra` options.
fn nav_shards(runs: &Path, prefix: &str, seeds: [&str; 2], system: [&Path; 2]) -> [PathBuf; 2] {
    std::array::from_fn(|i| {
        let (shard, name) = (format!("{}/2", i + 1), format!("{prefix}{}", i + 1));
        let sys = system[i].display().to_string();
        let a = ["campaign", "nav", "--runs", "4", "--duration", "5", "--seed", seeds[i], "--system", &sys];
        let mut a = a.to_vec();
        a.extend(["--shard", &shard, "--name", &name]);
        harness(runs, &a).unwrap();
        runs.join(name)
    })
}

fn merge_err(runs: &Path, dirs: &[&Path]) -> String {
    let d: Vec<String> = dirs.iter().map(|d| d.display().to_string()).collect();
    let mut a = vec!["campaign", "merge", "--name", "bad"];
    a.extend(d.iter().map(String::as_str));
    harness(runs, &a).expect_err("merge must refuse")
}

#[test]
fn merge_refuses_missing_duplicate_mismatched_and_corrupt_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let r = tmp.path();
    let nav = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/nav.json");
    let [a1, a2] = nav_shards(r, "a", ["1", "1"], [&nav, &nav]);
    // The good pair merges.
    harness(r, &["campaign", "merge", "--name", "ok", &a1.display().to_string(), &a2.display().to_string()]).unwrap();

    let e = merge_err(r, &[&a1]);
    assert!(e.contains("missing shard(s) 2/2 of 2"), "{e}");

    let dup = r.join("dup");
    std::fs::create_dir_all(&dup).unwrap();
    for f in ["manifest.json", "records.cbor"] {
        std::fs::copy(a1.join(f), dup.join(f)).unwrap();
    }
    let e = merge_err(r, &[&a1, &dup, &a2]);
    assert!(e.contains("duplicate shard 1/2") && e.contains(&*dup.display().to_string()), "{e}");

    // Shard 2 of another seed.
    let [_, b2] = nav_shards(r, "b", ["1", "2"], [&nav, &nav]);
    let e = merge_err(r, &[&a1, &b2]);
    assert!(e.contains(&format!("shard {} has seed 2", b2.display())), "{e}");

    // Shard 2 of a system file with other content (one more blank line: same numbers, another hash).
    let edited = r.join("nav.json");
    std::fs::write(&edited, std::fs::read_to_string(&nav).unwrap() + "\n").unwrap();
    let [_, c2] = nav_shards(r, "c", ["1", "1"], [&nav, &edited]);
    let e = merge_err(r, &[&a1, &c2]);
    assert!(e.contains(&format!("shard {} has system file hashes", c2.display())), "{e}");

    // Shard 2 of another harness version.
    let v2 = r.join("v2");
    std::fs::create_dir_all(&v2).unwrap();
    std::fs::copy(a2.join("records.cbor"), v2.join("records.cbor")).unwrap();
    let m = std::fs::read_to_string(a2.join("manifest.json")).unwrap();
    let version = format!("\"harness_version\": \"{}\"", env!("CARGO_PKG_VERSION"));
    assert!(m.contains(&version));
    std::fs::write(v2.join("manifest.json"), m.replace(&version, "\"harness_version\": \"0.0.0-other\"")).unwrap();
    let e = merge_err(r, &[&a1, &v2]);
    assert!(e.contains(&format!("shard {} has harness version 0.0.0-other", v2.display())), "{e}");

    // A flipped byte in a record file: its hash is not the manifest's.
    let rec = a2.join("records.cbor");
    let mut bytes = std::fs::read(&rec).unwrap();
    let good = bytes.clone();
    let mid = bytes.len() / 2;
    bytes[mid] ^= 0x40;
    std::fs::write(&rec, &bytes).unwrap();
    let e = merge_err(r, &[&a1, &a2]);
    assert!(e.contains(&format!("corrupt shard file {}: sha256", rec.display())), "{e}");

    // A truncated record file whose manifest carries its hash: it does not decode.
    let cut = &good[..good.len() / 2];
    std::fs::write(&rec, cut).unwrap();
    let hash = sha256_hex(cut);
    let old = serde_json::from_str::<serde_json::Value>(&m).unwrap()["records_sha256"].as_str().unwrap().to_string();
    std::fs::write(a2.join("manifest.json"), m.replace(&old, &hash)).unwrap();
    let e = merge_err(r, &[&a1, &a2]);
    assert!(e.contains(&format!("corrupt shard file {}", rec.display())) && !e.contains("sha256"), "{e}");

    // A manifest that is not JSON.
    std::fs::write(a2.join("manifest.json"), "{ not json").unwrap();
    let e = merge_err(r, &[&a1, &a2]);
    assert!(e.contains(&format!("corrupt shard file {}", a2.join("manifest.json").display())), "{e}");
}

/// sha256 of `b` in lowercase hex, as the manifest writes it (`sha256sum` of the same bytes; a second
/// implementation: the coreutils tool).
fn sha256_hex(b: &[u8]) -> String {
    let f = tempfile::NamedTempFile::new().unwrap();
    std::fs::write(f.path(), b).unwrap();
    let out = Command::new("sha256sum").arg(f.path()).output().expect("sha256sum");
    String::from_utf8(out.stdout).unwrap().split_whitespace().next().unwrap().to_string()
}
