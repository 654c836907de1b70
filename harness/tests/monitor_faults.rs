//! The safety monitor of RendezvousGuidance in closed loop (issue 12 item 2; fmus/guidance/readme.md §Safety
//! monitor): harness/systems/approach.json with a FaultInjection instance between the camera and the vision
//! navigation, and a 60 s camera dropout (fault kind 6) when the chaser is 50 m from the port in the final
//! translation. The guidance sees only the estimates: the monitor finds no marker used for longer than
//! `monitor.blind_max`, fires a CAM (event reason 10), the retreat reaches the safe hold point at HP3 (200 m
//! port to port) and, with `retry.max` = 0, the chaser ends there in the safe hold, never having come close to the
//! target. Slow (about a minute of wall time in release; needs `cargo xtask fmus`).

mod common;

use serde_json::{json, Value};
use std::process::Command;

/// Start of the dropout: the nominal approach (approach.json, seed 1) passes 50 m of port range at 6312 s; the
/// test checks that premise on its own trace, which equals the nominal one up to the fault.
const DROPOUT_T: f64 = 6312.0;
const DROPOUT_S: f64 = 60.0;
/// `monitor.blind_max` default, s.
const BLIND_MAX: f64 = 10.0;

/// approach.json with the camera → navigation connections routed through a FaultInjection `cam_faults`.
fn dropout_system() -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/systems/approach.json");
    let mut s: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    s["fmus"]["cam_faults"] = json!({
        "path": "FaultInjection.fmu",
        "parameters": {"fault[1].kind": 6, "fault[1].start": DROPOUT_T, "fault[1].duration": DROPOUT_S}
    });
    s["fmus"]["guidance"]["parameters"]["retry.max"] = json!(0);
    let order = s["order"].as_array_mut().unwrap();
    let k = order.iter().position(|n| n == "camera").unwrap();
    order.insert(k + 1, json!("cam_faults"));
    let mut routed = Vec::new();
    for c in s["connections"].as_array().unwrap() {
        let (from, to) = (c["from"].as_str().unwrap(), c["to"].as_str().unwrap());
        match from.strip_prefix("camera.") {
            Some(var) if to.starts_with("navigation.") => {
                routed.push(json!({"from": from, "to": format!("cam_faults.cam.{var}")}));
                routed.push(json!({"from": format!("cam_faults.{var}"), "to": to}));
            }
            _ => routed.push(c.clone()),
        }
    }
    assert_eq!(routed.len(), s["connections"].as_array().unwrap().len() + 3, "meas.t, meas[*, markers.checksum");
    s["connections"] = Value::Array(routed);
    s
}

#[test]
fn a_camera_dropout_at_50_m_is_a_monitor_cam_and_the_chaser_ends_in_the_safe_hold() {
    let tmp = tempfile::tempdir().unwrap();
    let system = tmp.path().join("dropout.json");
    std::fs::write(&system, serde_json::to_string_pretty(&dropout_system()).unwrap()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["run", "--name", "dropout", "--system"])
        .arg(&system)
        .arg("--runs-dir")
        .arg(tmp.path())
        .arg("--fmu-dir")
        .arg(common::fmu_dir())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "harness run failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    let dir = tmp.path().join("dropout");

    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let mut lines = trace.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t_col, phase_col, range_col) = (col("t_s"), col("phase"), col("port_range_m"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    let at_fault = rows.iter().find(|r| r[t_col] == DROPOUT_T).unwrap();
    assert!((at_fault[range_col] - 50.0).abs() < 1.0, "port range {} m at the dropout", at_fault[range_col]);
    assert_eq!(at_fault[phase_col], 3.0, "the dropout is in the final translation");

    // Events: the first CAM is the monitor's, blind_max (+ 1 step) after the last frame with markers.
    let events = std::fs::read_to_string(dir.join("events.csv")).unwrap();
    let events: Vec<(f64, String)> = events
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[0].parse().unwrap(), f[3].to_string())
        })
        .collect();
    let cam = events.iter().position(|(_, r)| r.contains("CAM")).unwrap_or_else(|| panic!("no CAM: {events:?}"));
    let (t_cam, reason) = &events[cam];
    assert_eq!(reason, "safety monitor on the estimate (CAM)", "{events:?}");
    assert_eq!(*t_cam, DROPOUT_T - 1.0 + BLIND_MAX + 1.0, "last frame with markers at {} s", DROPOUT_T - 1.0);
    assert_eq!(events.iter().filter(|(_, r)| r.contains("CAM")).count(), 1, "{events:?}");
    assert!(events[cam + 1..].iter().any(|(_, r)| r.contains("retry budget exhausted")), "{events:?}");

    // The chaser ends at the safe hold point (HP3, 200 m port to port) at rest, in phase 9, and came no closer to
    // the target after the CAM than the retreat's keep-out radius (the range at the CAM, ≈ 50 m) allows.
    let last = rows.last().unwrap();
    assert_eq!(last[phase_col], 9.0);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let run = &s["runs"][0];
    let f = |k: &str| run[k].as_f64().unwrap_or(f64::NAN);
    assert!((f("dock_pos_m") - 200.0).abs() < 2.0 && f("dock_vel_mps") < 1e-3, "{run}");
    assert!(f("min_range_after_cam_m") > 45.0, "{run}");
    let closest = rows.iter().filter(|r| r[t_col] >= *t_cam).map(|r| r[range_col]).fold(f64::INFINITY, f64::min);
    assert!(closest > 45.0, "port range {closest} m after the CAM");
}
