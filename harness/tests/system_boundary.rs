//! The flight-software boundary of the shipped system files (issue 9 item 4): no output of the plant
//! (CislunarDynamics) reaches an input of VisionNavigation, RadiometricNavigation or RendezvousGuidance, in any
//! system file under harness/systems. The FMUs are identified by the modelIdentifier of the built `.fmu` each
//! entry loads (target/fmu, `cargo xtask fmus`). The check is shown not to be blind on a copy of approach.json
//! with one connection put back on the plant, and `nav.json` (the vision chain on AttitudeSensors and
//! RadiometricNavigation) is checked against the paper's navigation bounds.

mod common;

use harness::campaign::{self, NavCampaign, Point};

use harness::system_lint::check_file;
use std::path::PathBuf;

#[test]
fn no_system_file_connects_a_plant_output_to_flight_software() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "system files in {}: {files:?}", dir.display());
    let mut broken = Vec::new();
    for f in &files {
        let found = check_file(f, &common::fmu_dir()).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        broken.extend(found.into_iter().map(|v| format!("{}: {v}", f.display())));
    }
    assert!(broken.is_empty(), "flight software wired to the plant:\n{}", broken.join("\n"));
}

#[test]
fn the_check_finds_a_plant_connection_put_back_into_approach_json() {
    // The check is not blind on a real file: approach.json with the guidance's radiometric relative position taken
    // from the plant instead of RadiometricNavigation is reported, by connection.
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("systems/approach.json")).unwrap();
    let wired = r#"{ "from": "radionav.est.x", "to": "guidance.rad.x" }"#;
    assert!(text.contains(wired), "approach.json no longer has {wired}");
    let tmp = std::env::temp_dir().join(format!("cislunar-boundary-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let f = tmp.join("approach_on_truth.json");
    std::fs::write(&f, text.replace(wired, r#"{ "from": "dynamics.rel.x", "to": "guidance.rad.x" }"#)).unwrap();
    let found = check_file(&f, &common::fmu_dir()).unwrap();
    std::fs::remove_dir_all(&tmp).unwrap();
    assert!(
        found.len() == 1 && found[0].from == "dynamics.rel.x" && found[0].to == "guidance.rad.x",
        "expected exactly the plant's rel.x into the guidance's rad.x: {found:?}"
    );
}

#[test]
fn vision_navigation_on_the_sensor_chain_meets_the_paper_bounds() {
    // Paper §5.2.6: after convergence e_ρ < 0.1 m and e_θ < 0.2°, here with the chaser attitude from
    // AttitudeSensors and the target position from RadiometricNavigation instead of the plant (4 runs, 200 m → 10 m).
    let f = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("systems/nav.json");
    let cfg = NavCampaign { runs: 4, seed: 1, duration: None, record: None };
    let s = campaign::run(&f, &common::fmu_dir(), &cfg, &[Point::default()]).unwrap();
    let p = &s[0];
    eprintln!(
        "nav on sensors: mean e_rho(t >= 300 s) {:.4} m (max {:.4}), mean e_theta {:.4} deg (max {:.4}), NEES in band {:.3}",
        p.mean_e_rho_after_300s_m,
        p.max_mean_e_rho_after_300s_m,
        p.mean_e_theta_after_300s_deg,
        p.max_mean_e_theta_after_300s_deg,
        p.nees_fraction_inside_after_300s
    );
    assert!(p.max_mean_e_rho_after_300s_m < 0.1, "e_rho {} m", p.max_mean_e_rho_after_300s_m);
    assert!(p.max_mean_e_theta_after_300s_deg < 0.2, "e_theta {} deg", p.max_mean_e_theta_after_300s_deg);
}
