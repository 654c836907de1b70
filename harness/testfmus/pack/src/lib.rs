//! Builds the test-only FMUs and packs them, for the engine's example (harness/engine/examples/coupled.rs) and
//! the harness tests that run them. A crate of its own, not a feature of the FMU crate: only FMU builders depend on
//! an FMU crate (xtask/tests/crate_boundaries.rs), and this one builds it with `cargo build`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Builds the Dahlquist test FMU's library with its exports (`--features export`) into `target` (a target directory of its own, so
/// the build does not wait for the one running the caller; about 30 s the first time) and packs
/// `target/Dahlquist.fmu`: the checked-in modelDescription.xml (kept current by the crate's own test) and the
/// library. Panics with the reason when a step fails: it serves tests and an example.
pub fn dahlquist(target: &Path) -> PathBuf {
    let crate_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../dahlquist");
    let status = Command::new(env!("CARGO"))
        .args(["build", "--lib", "-p", "dahlquist-testfmu", "--features", "export"])
        .env("CARGO_TARGET_DIR", target)
        .current_dir(&crate_dir)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "building the Dahlquist test FMU failed");
    let read = |p: PathBuf| std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let so = read(target.join("debug/libdahlquist_testfmu.so"));
    let md = read(crate_dir.join("modelDescription.xml"));
    let path = target.join("Dahlquist.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).expect("creates the .fmu"));
    for (name, data) in [("modelDescription.xml", md), ("binaries/linux64/Dahlquist.so", so)] {
        z.start_file(name, zip::write::SimpleFileOptions::default()).expect("zip entry");
        z.write_all(&data).expect("zip write");
    }
    z.finish().expect("zip finish");
    path
}
