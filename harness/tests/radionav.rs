//! `harness campaign radionav` on the built FMUs (target/fmu, `cargo xtask fmus`) as the acceptance states it:
//! 50 runs per geometry over 3 days, seed 1 (about 2 minutes on 2 threads; a 10-run version is not a
//! substitute: its HP2 absolute-NEES fraction came out at 68 %, the 50-run one at 88 %): the run-averaged NEES of the filter's 12-state lies inside its 95 % χ² band for
//! at least 80 % of the steps in both geometries (issue 9 acceptance 3), and at HP2 (1 km) the relative errors
//! meet the paper's 100 m / 1 cm/s (3σ) design values (§5.1.2). The relative-state NEES fraction is printed, not
//! asserted: in the 50-run campaign it is 87 % at HP2 but 70 % at 100 km, where the filter turns conservative on
//! the relative state after about two days (an open finding). Slow (minutes in release).

mod common;

use harness::campaign::radionav::{self, RadionavCampaign};

#[test]
fn fifty_runs_over_three_days_are_consistent_and_meet_the_hp2_design_values() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = RadionavCampaign { runs: 50, seed: 1, duration: None };
    let text =
        radionav::radionav_command(&radionav::default_system_file(), &common::fmu_dir(), tmp.path(), &cfg).unwrap();
    println!("{text}");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("summary.json")).unwrap()).unwrap();
    let g = s["geometries"].as_array().unwrap();
    assert_eq!(g.len(), 2);
    for geom in g {
        let key = geom["geometry"]["key"].as_str().unwrap();
        let f = geom["nees_abs_fraction_inside"].as_f64().unwrap();
        assert!(f >= 0.8, "{key}: absolute NEES inside its band for {f} of the steps < 0.8");
        println!("{key}: relative NEES fraction inside {}", geom["nees_rel_fraction_inside"]);
    }
    let hp2 = &g[1];
    assert_eq!(hp2["geometry"]["key"], "hp2_1km");
    let (x, v) = (hp2["final_3sigma_x_m"].as_f64().unwrap(), hp2["final_3sigma_v_mps"].as_f64().unwrap());
    assert!(x <= 100.0 && v <= 0.01, "HP2 3-sigma {x} m, {v} m/s vs 100 m, 0.01 m/s");
    let rows = csv::Reader::from_path(tmp.path().join("runs.csv")).unwrap().records().count();
    assert_eq!(rows, 100);
    for f in ["nees_hp0_100km.png", "nees_hp2_1km.png", "rel_error_hp2_1km.png", "nees.csv"] {
        assert!(tmp.path().join(f).is_file(), "{f} missing");
    }
}
