//! Campaigns obey their system file (issue 14, item 10): an edited `sigma_pix` changes the navigation campaign's
//! result, `--sweep` points and `--duration` are overrides recorded in `summary.json`, and a parameter the campaign
//! sets per run may not be set in the file. Short: navigation runs of 30 s and one closed-loop approach run per
//! system file, on the built FMUs (target/fmu, `cargo xtask fmus`).

mod common;

use harness::campaign::approach::{self, ApproachCampaign};
use harness::campaign::{self, NavCampaign, Point, Sweep};
use std::path::{Path, PathBuf};

const CFG: NavCampaign = NavCampaign { runs: 2, seed: 3, duration: Some(30.0), record: None };

/// nav.json with `edit` applied, written into `dir`.
fn edited(dir: &Path, edit: impl Fn(&str) -> String) -> PathBuf {
    edited_copy(&campaign::default_system_file(), dir, edit)
}

/// System file `file` with `edit` applied, written into `dir`.
fn edited_copy(file: &Path, dir: &Path, edit: impl Fn(&str) -> String) -> PathBuf {
    let text = std::fs::read_to_string(file).unwrap();
    let path = dir.join("edited.json");
    std::fs::write(&path, edit(&text)).unwrap();
    path
}

#[test]
fn sigma_pix_of_the_system_file_changes_the_result() {
    let tmp = tempfile::tempdir().unwrap();
    let file = edited(tmp.path(), |t| t.replace("\"sigma_pix\": 1.0", "\"sigma_pix\": 2.5"));
    let go = |f: &Path| campaign::run(f, &common::fmu_dir(), &CFG, &[Point::default()]).unwrap().remove(0);
    let (default, edited) = (go(&campaign::default_system_file()), go(&file));
    assert_eq!((default.point.sigma_pix, edited.point.sigma_pix), (1.0, 2.5));
    assert_ne!(default.curves, edited.curves, "sigma_pix 2.5 in the system file gave the default result");
    // The nominal point overrides nothing but the stop time of --duration.
    let keys: Vec<&str> = edited.overrides.iter().map(|o| o.key.as_str()).collect();
    assert_eq!(keys, ["stop"]);
}

#[test]
fn sweep_points_are_overrides_recorded_in_the_summary() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = NavCampaign { runs: 1, duration: Some(5.0), ..CFG };
    let out = tmp.path().join("sigma");
    campaign::nav_command(&campaign::default_system_file(), &common::fmu_dir(), &out, &cfg, Some(Sweep::Sigma))
        .unwrap();
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let points = s["points"].as_array().unwrap();
    assert_eq!(points.len(), 5);
    for p in points {
        let sigma = p["point"]["sigma_pix"].clone();
        let o = p["overrides"].as_array().unwrap();
        let find = |key: &str| o.iter().find(|x| x["key"] == key).unwrap_or_else(|| panic!("no {key} in {o:?}"));
        for fmu in ["camera", "navigation"] {
            let x = find(&format!("fmus.{fmu}.parameters.sigma_pix"));
            assert_eq!((&x["value"], &x["system_file"]), (&sigma, &serde_json::json!(1.0)), "{x}");
        }
        assert_eq!(find("stop")["value"], 5.0);
        assert!(o.iter().all(|x| !x["key"].as_str().unwrap().ends_with("markers.count")), "{o:?}");
    }
}

#[test]
fn conflicts_with_the_system_file_are_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let run = |f: &Path| campaign::run(f, &common::fmu_dir(), &CFG, &[Point::default()]).unwrap_err().to_string();
    // A seed the campaign draws per run.
    let seeded = edited(tmp.path(), |t| t.replacen("\"rate\": 1.0", "\"rate\": 1.0, \"markers.seed\": 5", 1));
    let e = run(&seeded);
    assert!(e.contains("fmus.camera.parameters.markers.seed") && e.contains("remove it"), "{e}");
    // Camera and navigation disagreeing on the point's σ_pix.
    let split = edited(tmp.path(), |t| t.replacen("\"sigma_pix\": 1.0", "\"sigma_pix\": 2.0", 1));
    let e = run(&split);
    assert!(e.contains("fmus.navigation.parameters.sigma_pix") && e.contains("camera"), "{e}");
}

#[test]
fn approach_takes_sigma_pix_from_the_system_file() {
    let tmp = tempfile::tempdir().unwrap();
    let file = edited_copy(&approach::default_system_file(), tmp.path(), |t| {
        t.replace("\"sigma_pix\": 1.0", "\"sigma_pix\": 2.5")
    });
    let cfg = ApproachCampaign { runs: 1, seed: 1, record: None };
    let go = |f: &Path, name: &str| {
        let out = tmp.path().join(name);
        approach::approach_command(f, &common::fmu_dir(), &out, &cfg).unwrap();
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
        (std::fs::read_to_string(out.join("runs.csv")).unwrap(), s)
    };
    let ((a, sa), (b, sb)) = (go(&approach::default_system_file(), "default"), go(&file, "edited"));
    assert_ne!(a, b, "sigma_pix 2.5 in approach.json gave the default runs.csv");
    for fmu in ["camera", "navigation"] {
        let key = format!("{fmu}.sigma_pix");
        assert_eq!((&sa["vision_parameters"][&key], &sb["vision_parameters"][&key]), (&1.0.into(), &2.5.into()));
    }
    assert_eq!(sb["system_file"], file.display().to_string());
}
