//! The mission system file holds `harness design mission`'s geometry (issue 10 item 2): the design recomputed
//! from the ephemeris transition, written into a copy of harness/systems/mission.json, leaves the file unchanged;
//! and the geometry is the paper's §5.1 sequence: HP0 at 10 000 km, HP1 at 100 km, HP2 on the 1 km KOS, the close
//! range taking Table 1's 20 h and reaching HP2 at the aposelene, every phase boundary on the 60 s grid.

use harness::design::mission::{self, MissionDesign};
use nalgebra::Vector3;
use std::path::PathBuf;

fn system_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/mission.json")
}

#[test]
fn the_mission_system_file_holds_the_design_geometry() {
    let g = mission::geometry(&MissionDesign::default()).unwrap();
    let text = std::fs::read_to_string(system_file()).unwrap();
    let file: serde_json::Value = serde_json::from_str(&text).unwrap();
    let mut redesigned = file.clone();
    mission::apply(&g, &mut redesigned).unwrap();
    assert_eq!(
        redesigned, file,
        "harness/systems/mission.json is stale: run `harness design mission --write-system harness/systems/mission.json`"
    );
}

#[test]
fn the_geometry_is_the_papers_sequence() {
    let g = mission::geometry(&MissionDesign::default()).unwrap();
    let d = |p: &mission::LvlhPoint| Vector3::from(p.x_lvlh).norm();
    assert!((d(&g.hp0) / 10_000e3 - 1.0).abs() < 1e-9, "HP0 {} m", d(&g.hp0));
    assert!((d(&g.hp1) / 100e3 - 1.0).abs() < 1e-9, "HP1 {} m", d(&g.hp1));
    assert!((d(&g.hp2) / cislunar::holding::KOS - 1.0).abs() < 1e-9, "HP2 {} m", d(&g.hp2));
    // HP1 is on the −V-bar side (§5.1.2: the chaser approaches from −V-bar).
    assert!(g.hp1.x_lvlh[0] < 0.0, "{:?}", g.hp1.x_lvlh);
    assert_eq!((g.hp0.t, g.hp1.t, g.tof_far), (0.0, g.tof_far, 216_000.0));
    assert_eq!((g.tof_close, g.hp2.t), (72_000.0, g.tof_far + g.tof_hold + g.tof_close));
    for t in [g.tof_far, g.tof_hold, g.tof_close] {
        assert_eq!(t % 60.0, 0.0, "phase boundary off the 60 s grid: {t}");
    }
    // The chaser starts 10 000 km from the target (MCI states of the file).
    let rel = Vector3::from(g.chaser_r0) - Vector3::from(g.target_r0);
    assert!((rel.norm() / 10_000e3 - 1.0).abs() < 1e-9);
    // Table 1: the close-range impulsive transfer, 2.78 m/s in 20 h; within 20 %.
    assert!((g.dv_close_mps / 2.78 - 1.0).abs() < 0.2, "close range {} m/s", g.dv_close_mps);
}
