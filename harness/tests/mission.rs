//! The main job (issue 10 acceptance 1–2): `harness run` flies harness/systems/mission.json, HP0 → docking, and
//! writes report.html, summary.json and the CSVs. Asserted against the paper: the docking tolerances and the
//! §5.1.3 limits (|v| ≤ 10 cm/s inside the FAS, exchanged angular momentum < 100 N m s), the KOS not entered before
//! the final approach (§5.1.2), the per-phase ΔV within +20 % of Tables 1–2 (close range impulsive 2.78 m/s in 20 h,
//! closing 0.81 m/s, final translation 0.16 m/s) or an explanation in the phase table, and every report figure and
//! table present.

mod common;

use std::path::PathBuf;
use std::process::Command;

/// `harness run <args>` with the results in `runs` and the built FMUs.
fn harness_run(args: &[&str], runs: &std::path::Path) -> std::process::Output {
    common::harness(&[&["run"], args].concat(), runs)
}

#[test]
fn the_main_job_flies_hp0_to_docking_and_writes_the_report() {
    let runs = tempfile::tempdir().unwrap();
    let out = harness_run(&["--name", "mission"], runs.path());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "harness run failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    let dir = runs.path().join("mission");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let run = &s["runs"][0];
    assert_eq!(run["end"], "Docked", "{text}");
    let f = |k: &str| run[k].as_f64().unwrap_or(f64::NAN);
    assert!(f("dock_pos_m") <= 0.05 && f("dock_vel_mps") <= 0.01 && f("dock_att_deg") <= 0.5, "{run}");
    assert!(f("max_speed_in_fas_mps") <= 0.1, "{run}");
    assert!(f("h_exchanged_nms") < 100.0, "{run}");
    assert!(f("min_range_before_final_m") >= 1000.0, "KOS entered before the final approach: {run}");
    // Per-phase ΔV (impulsive close range, closing, final translation) against Tables 1–2.
    let phases = run["phases"].as_array().unwrap();
    let phase = |id: i64| phases.iter().find(|p| p["phase"] == id);
    assert!(phases.iter().all(|p| p["dv_mps"].as_f64().unwrap() >= 0.0), "a phase with negative ΔV: {run}");
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    for (id, paper) in [(4, 2.78), (2, 0.81), (3, 0.16)] {
        let p = phase(id).unwrap_or_else(|| panic!("phase {id} not flown: {run}"));
        let (v, planned) = (p["dv_mps"].as_f64().unwrap(), p["planned_dv_mps"].as_f64().unwrap_or(f64::NAN));
        if v > 1.2 * paper {
            // The explanation the report gives must hold: the excess is in the first plan itself (a continuous
            // phase whose executed ΔV stays within 10 % of its plan), and the phase table says so.
            assert!((v - planned).abs() <= 0.1 * planned, "phase {id}: ΔV {v} m/s > 1.2 × {paper}, plan {planned}");
            assert!(html.contains("above the paper: the executed ΔV is within 10 % of the phase"), "phase {id}");
        }
    }
    assert!(phase(7).is_some() && phase(8).is_some(), "far range and HP1 hold flown: {run}");
    // Attitude acquisition (issue 10 item 6, paper §5.1.3 and Fig. 13): the chaser reaches HP2 in the close-range
    // attitude the system file holds (`att.hold.dq`), and the closing aligns it before the final translation.
    let system: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/systems/mission.json")).unwrap(),
    )
    .unwrap();
    let dq = &system["fmus"]["guidance"]["parameters"]["att.hold.dq"];
    let held_deg = 2.0 * dq[3].as_f64().expect("mission.json sets att.hold.dq").abs().min(1.0).acos().to_degrees();
    assert!(held_deg > 30.0, "the close-range attitude is {held_deg}° from the docking attitude");
    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let mut rows = trace.lines();
    let header: Vec<&str> = rows.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t_col, phase_col, att_col) = (col("t_s"), col("phase"), col("dock_att_err_deg"));
    let rows: Vec<Vec<f64>> = rows.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    let first_in = |id: f64| rows.iter().find(|r| r[phase_col] == id).unwrap_or_else(|| panic!("no phase {id}"));
    let at_hp2 = first_in(2.0);
    assert!(
        (at_hp2[att_col] - held_deg).abs() < 1.0,
        "at HP2 (t = {} s) the chaser is {}° from the docking attitude, not the close-range {held_deg}°",
        at_hp2[t_col],
        at_hp2[att_col]
    );
    let at_final = first_in(3.0);
    assert!(at_final[att_col] < 0.5, "final translation starts {}° from the docking attitude", at_final[att_col]);
    for f in ["trace.csv", "events.csv", "runs.csv"] {
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() > 0, "{f}");
    }
    for id in [
        "fig-timeline",
        "fig-dv",
        "fig7-far-lvlh",
        "fig7-far-mci",
        "fig9-close-lvlh",
        "fig11-final-lvlh",
        "fig12-range",
        "fig12-speed",
        "fig13-attitude",
        "fig13-rate",
        "fig14-nav-radiometricnavigation",
        "fig14-nav-visionnavigation",
        "nees-radiometricnavigation",
        "nees-visionnavigation",
        "fig-momentum",
        "fig-docking",
        "table-timeline",
        "table-phases",
        "table-docking",
        "table-criteria",
        "table-performance",
    ] {
        assert!(html.contains(&format!("id=\"{id}\"")), "report.html lacks {id}");
    }
    assert!(!html.contains("http://") && !html.contains("https://"), "report.html refers outside itself");
    assert!(html.matches("data:image/png;base64,").count() >= 16, "embedded figures");
}

/// `harness run --help` documents every option; a bad option value is refused naming the option, before any run.
#[test]
fn run_options_are_documented_and_bad_values_refused() {
    let help = Command::new(env!("CARGO_BIN_EXE_harness")).args(["run", "--help"]).output().unwrap();
    let help = String::from_utf8_lossy(&help.stdout);
    for opt in ["--name", "--system", "--runs", "--seed", "--only-run", "--threads", "--fmu-dir", "--runs-dir"] {
        assert!(help.contains(opt), "--help lacks {opt}:\n{help}");
    }
    let runs = tempfile::tempdir().unwrap();
    for (args, names) in [
        (vec!["--runs", "0"], "--runs"),
        (vec!["--threads", "0"], "--threads"),
        (vec!["--seed=abc"], "--seed"),
        (vec!["--only-run=abc"], "--only-run"),
        (vec!["--only-run", "3", "--runs", "5"], "--only-run"),
        (vec!["--system", "/nonexistent/mission.json"], "/nonexistent/mission.json"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_harness"))
            .arg("run")
            .args(&args)
            .arg("--runs-dir")
            .arg(runs.path())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(names), "{args:?}: {err}");
    }
}

/// Issue 10 item 4: the Monte Carlo is bit-identical on 1 and N threads. Two runs (run 1 draws other sensor noise,
/// markers, initial estimates and burn errors than run 0) on one thread and on two: every file equal byte for byte,
/// but for the wall times.
#[test]
fn the_monte_carlo_is_the_same_on_one_and_two_threads() {
    let runs = tempfile::tempdir().unwrap();
    let fly = |threads: &str| {
        let name = format!("mc-{threads}");
        let out = harness_run(&["--runs", "2", "--seed", "11", "--threads", threads, "--name", &name], runs.path());
        assert!(out.status.success(), "--threads {threads}: {}", String::from_utf8_lossy(&out.stderr));
        runs.path().join(name)
    };
    let (one, two) = (fly("1"), fly("2"));
    let read = |dir: &PathBuf, f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    for f in ["trace.csv", "events.csv"] {
        assert!(read(&one, f) == read(&two, f), "{f} differs between 1 and 2 threads");
    }
    // runs.csv without its wall_s column.
    let without_wall = |text: String| -> Vec<String> {
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = header.iter().position(|h| *h == "wall_s").expect("runs.csv has wall_s");
        std::iter::once(header.join(","))
            .chain(lines.map(|l| {
                l.split(',').enumerate().filter(|(k, _)| *k != col).map(|(_, v)| v).collect::<Vec<_>>().join(",")
            }))
            .collect()
    };
    let (a, b) = (without_wall(read(&one, "runs.csv")), without_wall(read(&two, "runs.csv")));
    assert_eq!(a.len(), 3, "header and two runs");
    assert_eq!(a, b, "runs.csv differs between 1 and 2 threads");
    assert_ne!(a[1].split_once(',').unwrap().1, a[2].split_once(',').unwrap().1, "runs 0 and 1 are dispersed");
    // summary.json: every run record but its wall time.
    let records = |dir: &PathBuf| -> Vec<serde_json::Value> {
        let s: serde_json::Value = serde_json::from_str(&read(dir, "summary.json")).unwrap();
        let mut r = s["runs"].as_array().unwrap().clone();
        for x in &mut r {
            x.as_object_mut().unwrap().remove("wall_s");
        }
        r
    };
    assert_eq!(records(&one), records(&two), "summary.json run records differ between 1 and 2 threads");
}
