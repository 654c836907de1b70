//! Marker map agreement (issue 14, item 1): nav.json wires `camera.markers.checksum` → `navigation.markers.checksum`,
//! so a camera and a navigation given different marker parameters stop the run with an error naming both
//! fingerprints and the parameters that must agree, instead of silently producing a wrong estimate. On the built
//! FMUs (target/fmu, `cargo xtask fmus`).

mod common;

use harness::campaign::{self, NavCampaign, Point};
use harness::master::{MasterError, Plan, System, SystemSpec};

/// nav.json's plan with `edit` applied to its text.
fn plan(edit: impl Fn(&str) -> String) -> Plan {
    let text = edit(&std::fs::read_to_string(campaign::default_system_file()).unwrap());
    Plan::new(SystemSpec::parse(&text, "nav.json").unwrap(), "nav.json", &common::fmu_dir(), &common::fmu_dir())
        .unwrap()
}

/// Initialises the system (no campaign hook: the system file's parameters and the FMU defaults) and runs `steps`
/// steps; returns the two fingerprints after initialisation and the first error, if any.
fn run(plan: &Plan, steps: usize) -> (i32, i32, Option<MasterError>) {
    let mut sys = System::instantiate(plan, "m").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let (cam, nav) = (plan.index("camera").unwrap(), plan.index("navigation").unwrap());
    let get = |sys: &mut System, i: usize, name: &str| {
        let vr = sys.members[i].fmu.vr(name).unwrap();
        sys.members[i].inst.get_integer(&[vr]).unwrap()[0]
    };
    let (c, n) = (get(&mut sys, cam, "markers.checksum"), get(&mut sys, nav, "markers.checksum_map"));
    let err = (0..steps).find_map(|_| sys.advance().err());
    (c, n, err)
}

#[test]
fn camera_and_navigation_with_the_same_markers_agree() {
    let (c, n, err) = run(&plan(str::to_string), 5);
    assert!(err.is_none(), "{err:?}");
    assert_eq!(c, n);
    assert_ne!(c, 0);
}

#[test]
fn a_camera_with_another_markers_seed_stops_the_run_with_a_clear_error() {
    // markers.seed = 5 for the camera only (its parameters come first in nav.json); the navigation keeps 1.
    let p = plan(|t| t.replacen("\"rate\": 1.0", "\"rate\": 1.0, \"markers.seed\": 5", 1));
    let (c, n, err) = run(&p, 5);
    assert_ne!(c, n, "different seeds, different maps");
    let e = err.expect("the navigation must fail on a different marker map").to_string();
    assert!(e.contains("FMU 'navigation' at t = 0 s"), "fails at its first measurement: {e}");
    assert!(
        e.contains(&format!("markers.checksum = {c}")) && e.contains(&format!("markers.checksum_map = {n}")),
        "{e}"
    );
    for name in ["markers.count", "markers.seed", "markers.lo", "markers.hi", "markers.file"] {
        assert!(e.contains(name), "{name} not named: {e}");
    }
}

#[test]
fn a_navigation_with_another_markers_count_stops_the_run() {
    // The navigation reading only 24 of the camera's 25 markers would silently drop one; now it is an error.
    let p = plan(|t| {
        t.replace(
            "\"navigation\": { \"path\": \"VisionNavigation.fmu\", \"parameters\": { \"markers.count\": 25",
            "\"navigation\": { \"path\": \"VisionNavigation.fmu\", \"parameters\": { \"markers.count\": 24",
        )
    });
    let (c, n, err) = run(&p, 3);
    assert_ne!(c, n);
    let e = err.expect("an error").to_string();
    assert!(e.contains("marker map mismatch") && e.contains("markers.count = 24"), "{e}");
}

#[test]
fn the_campaign_sets_one_seed_for_both_and_passes_the_check() {
    // The campaign gives camera and navigation the same per-run markers.seed: the check passes on every run.
    let cfg = NavCampaign { runs: 2, seed: 9, duration: Some(5.0), record: None };
    let s = campaign::run(&campaign::default_system_file(), &common::fmu_dir(), &cfg, &[Point::default()]).unwrap();
    assert_eq!(s[0].steps, 5);
}
