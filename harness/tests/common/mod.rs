//! Shared by the harness's integration tests (each includes it as `mod common;`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The product's FMUs, by modelIdentifier.
const FMUS: [&str; 8] = [
    "AttitudeSensors",
    "CislunarDynamics",
    "FaultInjection",
    "GroundStations",
    "RadiometricNavigation",
    "RendezvousGuidance",
    "StereoCamera",
    "VisionNavigation",
];

/// The packed FMUs: `cargo xtask fmus` writes them to `<workspace>/target/fmu`. Panics with that command when one
/// of them is missing, rather than letting a test fail on a missing file deep inside a run.
pub fn fmu_dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    for id in FMUS {
        assert!(d.join(format!("{id}.fmu")).is_file(), "{} lacks {id}.fmu: run `cargo xtask fmus`", d.display());
    }
    d
}

/// `harness <args> --runs-dir <runs> --fmu-dir <the built FMUs>`, as a user runs the CLI. Not every test binary
/// that includes this module runs the CLI.
#[allow(dead_code)]
pub fn harness(args: &[&str], runs: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(args)
        .arg("--runs-dir")
        .arg(runs)
        .arg("--fmu-dir")
        .arg(fmu_dir())
        .output()
        .unwrap()
}

/// nav.json (`harness::campaign::default_system_file`) up to `stop`, with the camera and the filter joining at
/// `start` s, as mission.json's and approach.json's join late.
#[allow(dead_code)]
pub fn late_nav(stop: f64, start: f64) -> serde_json::Value {
    let text = std::fs::read_to_string(harness::campaign::default_system_file()).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    json["stop"] = stop.into();
    for f in ["camera", "navigation"] {
        json["fmus"][f]["start"] = start.into();
    }
    json
}
