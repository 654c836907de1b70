//! Shared by the harness's integration tests (each includes it as `mod common;`).

use std::path::PathBuf;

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
