//! The FMI variable-table declarations that several FMUs share, so that the same parameter has one name, default
//! and check in every FMU (interfaces in docs/fmi.md and each FMU's readme.md). Not an FMU itself: the physics
//! is in [`cislunar`] and the camera geometry in [`cislunar_vision`]; this crate only maps them to variables.
//!
//! - [`craft`]: the spacecraft parameter block (mass, inertia, SRP) of CislunarDynamics and RendezvousGuidance.
//! - [`imu`]: the accelerometer-sample inputs of RendezvousGuidance and RadiometricNavigation.
//! - [`rig`]: the stereo-rig and marker parameters of StereoCamera and VisionNavigation.
//! - [`stations`]: the ground-station list and tracking noise of GroundStations and RadiometricNavigation.
//! - [`ephemeris_path`]: the ephemeris kernel an FMU loads (its `ephemeris_file` or its resources).

pub mod craft;
pub mod imu;
pub mod rig;
pub mod stations;

use cislunar::ephemeris::{bundled_path, DEFAULT_FILE_NAME};
use std::path::{Path, PathBuf};

/// The ephemeris kernel: the user's `ephemeris_file`, else the copy in the FMU's resources, else (linked
/// in-process without a resources folder: tests, tools) the crate's own copy.
pub fn ephemeris_path(user: &str, resources: Option<&Path>) -> PathBuf {
    if !user.is_empty() {
        return PathBuf::from(user);
    }
    match resources {
        Some(dir) => dir.join(DEFAULT_FILE_NAME),
        None => bundled_path(),
    }
}
