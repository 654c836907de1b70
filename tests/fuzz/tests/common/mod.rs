//! Where the tests find the packed FMUs: `target/fmu/` of the workspace, written by `cargo xtask fmus` (stage 3
//! of `cargo xtask test`).

use std::path::PathBuf;

pub fn fmu_dir() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu")
}

/// Every packed FMU; panics with what to run when there are none.
pub fn fmus() -> Vec<PathBuf> {
    cislunar_fmi_fuzz::target::fmu_files(&fmu_dir(), None).unwrap_or_else(|e| panic!("{e}"))
}
