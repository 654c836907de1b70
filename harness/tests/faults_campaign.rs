//! `harness campaign faults` (issue 12 acceptance 2–3; docs/faults.md): the mission with FaultInjection
//! instances and no fault is the mission, bit for bit; a branched case equals the same case flown from t = 0, bit
//! for bit; and three cases of the matrix are judged as the guidance's safety design says (paper §5.1.3: a CAM "in
//! time if any failure occurs"). Slow (about two minutes in release on 2 cores; needs `cargo xtask fmus`).

mod common;

use harness::master::{Plan, SystemSpec};
use serde_json::Value;
use std::path::Path;

/// `harness campaign faults <args>`; its printed summary, after asserting that it succeeded.
fn campaign(args: &[&str], runs: &Path) -> String {
    let out = common::harness(&[&["campaign", "faults"], args].concat(), runs);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(out.status.success(), "campaign failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    text
}

#[test]
fn the_mission_with_fault_instances_and_no_fault_is_the_mission_bit_for_bit() {
    let file = harness::mission::default_system_file();
    let plain = Plan::new(SystemSpec::load(&file).unwrap(), "mission.json", file.parent().unwrap(), &common::fmu_dir())
        .unwrap();
    let faulted = harness::faults::fault_plan(&file, &common::fmu_dir(), 0.0).unwrap();
    assert_eq!(faulted.names.len(), plain.names.len() + 3, "{:?}", faulted.names);
    let fly = |plan: &Plan| {
        let q = harness::campaign::target_attitude(plan).unwrap();
        harness::mission::run_one(plan, q, 1, 0, None).unwrap()
    };
    let (a, b) = (fly(&plain), fly(&faulted));
    assert_eq!(a.result.end, harness::mission::judge::End::Docked);
    assert_eq!(a.samples.len(), b.samples.len());
    assert!(
        harness::faults::record_bytes(&a).unwrap() == harness::faults::record_bytes(&b).unwrap(),
        "the records differ (first sample: {:?})",
        a.samples.iter().zip(&b.samples).find(|(x, y)| format!("{x:?}") != format!("{y:?}"))
    );
}

#[test]
fn branched_cases_equal_the_cases_from_t0_and_are_judged_safe() {
    let tmp = tempfile::tempdir().unwrap();
    let text = campaign(
        &["--name", "f", "--verify", "--case", "camera_dropout_50m_60s", "--case", "thrusters_dead_final_300s"],
        tmp.path(),
    );
    let dir: &Path = &tmp.path().join("f");
    for f in ["cases.csv", "summary.json", "matrix.png"] {
        assert!(dir.join(f).is_file(), "{f} missing:\n{text}");
    }
    let s: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["cases"], 2, "{text}");
    assert_eq!(s["bit_identical"], 2, "a branch differs from its run from t = 0:\n{text}");
    // Branching flies the nominal twice and each case only from its fault on: cheaper than two runs from t = 0
    // would be only with more cases, so only its accounting is checked here (BENCHMARKS.md has the figure).
    let (b, f) = (s["branched_cost_s"].as_f64().unwrap(), s["from_start_cost_s"].as_f64().unwrap());
    assert!(b > 0.0 && f > 0.0 && (s["speed_up"].as_f64().unwrap() - f / b).abs() < 1e-9, "{s}");
    let results = s["results"].as_array().unwrap();
    let case = |id: &str| results.iter().find(|r| r["id"] == id).unwrap_or_else(|| panic!("{id}: {text}"));
    // The dropout at 50 m: the monitor's blind check (no marker for `monitor.blind_max` = 10 s) fires a CAM
    // within seconds, the chaser retreats to the safe hold, and its retry of the final translation docks.
    let d = &case("camera_dropout_50m_60s");
    let v = &d["verdict"];
    assert_eq!((&v["pass"], &v["docked"]), (&Value::Bool(true), &Value::Bool(true)), "{text}");
    assert_eq!(v["cam_reason"], "safety monitor on the estimate (CAM)", "{text}");
    let after = v["cam_t_s"].as_f64().unwrap() - d["fault_t_s"].as_f64().unwrap();
    assert!((0.0..=12.0).contains(&after), "CAM {after} s after the dropout:\n{text}");
    // Thrusters dead for 300 s in the final translation: the chaser coasts at its guided speed (< 10 cm/s), the
    // guidance's replanning takes it in once they work again, and it docks without a CAM.
    let v = &case("thrusters_dead_final_300s")["verdict"];
    assert_eq!(
        (&v["pass"], &v["end"], &v["cam_t_s"]),
        (&Value::Bool(true), &Value::from("Docked"), &Value::Null),
        "{text}"
    );
    for r in results {
        assert_eq!(r["verdict"]["contact_outside_tolerance"], false, "{text}");
    }
}

/// The missed HP2 braking (1.4 m/s; issue 12 acceptance 2): the accelerometer shows that the impulse did not
/// happen, RadiometricNavigation's burn check corrects its estimate (fmus/radionav/readme.md §Burn check), the
/// monitor's consistency check (check 5: the estimate moved 1.4 m/s off its propagation with the commanded
/// impulse) fires the CAM within 2 s, and the chaser ends held: outside the FAS at ≤ 1 cm/s. Before the burn check
/// the estimate never re-converged and the chaser drifted 25.7 km out (docs/faults.md §Results).
#[test]
fn the_missed_hp2_braking_is_seen_by_the_burn_check_and_held() {
    let tmp = tempfile::tempdir().unwrap();
    let text = campaign(&["--name", "m", "--case", "missed_hp2_braking"], tmp.path());
    let dir = tmp.path().join("m");
    let s: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let r = &s["results"][0];
    let v = &r["verdict"];
    assert_eq!(v["pass"], true, "{text}");
    assert_eq!(v["cam_reason"], "safety monitor on the estimate (CAM)", "{text}");
    let after = v["cam_t_s"].as_f64().unwrap() - r["fault_t_s"].as_f64().unwrap();
    assert!((0.0..=2.0).contains(&after), "CAM {after} s after the missed burn:\n{text}");
    let f = |k: &str| v[k].as_f64().unwrap();
    assert!(f("final_speed_mps") <= 0.01 && f("final_range_m") > 200.0, "{v}");

    let trace = std::fs::read_to_string(dir.join("cases/missed_hp2_braking/trace.csv")).unwrap();
    let mut lines = trace.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let last: Vec<f64> = lines.last().unwrap().split(',').map(|x| x.parse().unwrap_or(f64::NAN)).collect();
    assert_eq!(last[col("rad_burns_corrected")], 1.0, "one impulse corrected by the burn check");
    assert_eq!(last[col("monitor_check")], 5.0, "the CAM's check");
}
