//! The nav system (harness/systems/nav.json) under the Jacobi master and with late-starting sensors, on the built
//! FMUs (target/fmu, `cargo xtask fmus`): VisionNavigation uses the camera's samples at their time tags
//! (docs/fmi.md §Master algorithms, §Time axis, §Time tags and latency).

mod common;

use harness::campaign::{self, NavCampaign, Point, PointSummary};
use harness::master::{Plan, SystemSpec};
use std::path::{Path, PathBuf};

/// nav.json with `edit` applied to its JSON, written into `dir`.
fn variant(dir: &Path, edit: impl FnOnce(&mut serde_json::Value)) -> PathBuf {
    let text = std::fs::read_to_string(campaign::default_system_file()).unwrap();
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap();
    edit(&mut json);
    let path = dir.join("nav_variant.json");
    std::fs::write(&path, serde_json::to_string_pretty(&json).unwrap()).unwrap();
    path
}

/// Under Jacobi every input holds the outputs at the step start, so the camera is told its inputs hold at t.
fn jacobi(json: &mut serde_json::Value) {
    json["algorithm"] = "jacobi".into();
    json["fmus"]["camera"]["parameters"]["sample.inputs_at_end"] = false.into();
}

/// The 50-run mean e_ρ (m) and e_θ (deg) at every step from `from` s on.
fn means_after(s: &PointSummary, from: usize) -> Vec<(f64, f64)> {
    let runs = s.series.len() as f64;
    (from..=s.steps)
        .map(|i| {
            let rho = s.series.iter().map(|r| r.e_rho[i]).sum::<f64>() / runs;
            let theta = s.series.iter().map(|r| r.e_theta[i]).sum::<f64>() / runs;
            (rho, theta.to_degrees())
        })
        .collect()
}

/// Issue 11 acceptance 2 with the bound of paper §5.2.6 (Fig. 14: e_ρ < 0.1 m, e_θ < 0.2° at steady state, read as
/// t ≥ 300 s on the 50-run mean, as `nav_master.rs` checks it under Gauss-Seidel): the same campaign under Jacobi.
/// Every filter step after the first uses camera markers (under Jacobi a sample reaches the filter two steps
/// after the instant it was taken).
#[test]
fn nav_under_jacobi_meets_the_paper_bound_and_uses_every_sample() {
    let dir = tempfile::tempdir().unwrap();
    let file = variant(dir.path(), jacobi);
    let cfg = NavCampaign { runs: 50, seed: 11, duration: Some(400.0), record: None };
    let s = &campaign::run(&file, &common::fmu_dir(), &cfg, &[Point::default()]).unwrap()[0];
    for (i, (rho, theta)) in means_after(s, 300).into_iter().enumerate() {
        assert!(rho < 0.1 && theta < 0.2, "t = {} s: mean e_rho {rho} m, mean e_theta {theta} deg", 300 + i);
    }
    // Step 1 uses the camera's start sample (tag 0); at step 2 the camera still holds it (its first step, 0 → 1,
    // samples at 1 s, the next instant), so the filter sees that tag again; from step 3 on every step has a fresh one.
    for (r, run) in s.series.iter().enumerate() {
        assert!(run.used[1] > 0, "run {r}: the start sample is not used");
        let idle: Vec<usize> = (3..=s.steps).filter(|&i| run.used[i] == 0).collect();
        assert!(idle.is_empty(), "run {r}: no marker used at steps {idle:?}");
    }
    assert!(means_after(s, 0)[0].0 > 0.1, "the window follows a real convergence");
}

/// Before the fix, a filter started on its own clock (local time 0 at its start) accepted no measurement from a
/// camera started later (issue 11: camera at 3700 s, filter at 3600 s). Here the filter starts at 100 s and the
/// camera at 105 s (at the campaign's 200 m range), under Gauss-Seidel and Jacobi: after 100 s of open-loop
/// prediction from the P0 draw (σ = 0.32 m/s) every marker would fail the gate, which is the filter's physics,
/// not the time axis under test.
#[test]
fn a_filter_started_before_its_camera_uses_its_measurements() {
    for jac in [false, true] {
        let dir = tempfile::tempdir().unwrap();
        let file = variant(dir.path(), |j| {
            if jac {
                jacobi(j);
            }
            j["stop"] = 160.0.into();
            j["fmus"]["camera"]["start"] = 105.0.into();
            j["fmus"]["navigation"]["start"] = 100.0.into();
        });
        let spec = SystemSpec::load(&file).unwrap();
        let plan = Plan::new(spec, "variant", dir.path(), &common::fmu_dir()).unwrap();
        let q_t0 = campaign::target_attitude(&plan).unwrap();
        let mut sys = campaign::start_run(&plan, q_t0, 3, 0).unwrap();
        let nav = plan.index("navigation").unwrap();
        let vrs = plan.fmus[nav].vrs(&["markers.used", "meas.dropped"]).unwrap();
        let mut used = Vec::new();
        while sys.advance().unwrap() {
            if sys.is_started(nav) {
                let c = sys.members[nav].inst.get_integer(&vrs).unwrap();
                used.push((sys.t, c[0]));
                assert_eq!(c[1], 0, "jacobi = {jac}: t = {} s: a sample dropped", sys.t);
            }
        }
        // Before the camera starts there is no sample; from its start on (its start sample reaches a Jacobi
        // filter one step later, and is held one more step) every step uses markers.
        let first = if jac { 108.0 } else { 106.0 };
        assert!(used.iter().filter(|u| u.0 <= 105.0).all(|u| u.1 == 0), "jacobi = {jac}: {used:?}");
        let idle: Vec<f64> = used.iter().filter(|u| u.0 >= first && u.1 == 0).map(|u| u.0).collect();
        assert!(idle.is_empty(), "jacobi = {jac}: no marker used at t = {idle:?}");
        assert_eq!(used.last().unwrap().0, 160.0);
    }
}

/// The camera's pixels (σ_pix = 0) by time tag over 20 s of nav.json after `edit`; the plant has no input from
/// the other FMUs, so its truth is the same under every algorithm.
fn camera_samples(edit: impl FnOnce(&mut serde_json::Value)) -> Vec<(f64, Vec<u64>)> {
    let dir = tempfile::tempdir().unwrap();
    let file = variant(dir.path(), |j| {
        j["stop"] = 20.0.into();
        j["fmus"]["camera"]["parameters"]["sigma_pix"] = 0.0.into();
        edit(j);
    });
    let plan = Plan::new(SystemSpec::load(&file).unwrap(), "variant", dir.path(), &common::fmu_dir()).unwrap();
    let q_t0 = campaign::target_attitude(&plan).unwrap();
    let mut sys = campaign::start_run(&plan, q_t0, 3, 0).unwrap();
    let cam = plan.index("camera").unwrap();
    let names: Vec<String> =
        std::iter::once("meas.t".to_string()).chain((1..=25).map(|i| format!("meas[{i}].uL"))).collect();
    let vrs = plan.fmus[cam].vrs(&names.iter().map(String::as_str).collect::<Vec<_>>()).unwrap();
    let mut out = Vec::new();
    while sys.advance().unwrap() {
        let x = sys.members[cam].inst.get_real(&vrs).unwrap();
        out.push((x[0], x[1..].iter().map(|p| p.to_bits()).collect()));
    }
    out
}

/// docs/fmi.md §Time tags and latency: a camera sample's tag is the instant of the truth it images. Under Jacobi
/// with `sample.inputs_at_end = false`, the sample tagged t equals, bit for bit, the Gauss-Seidel sample tagged t;
/// under Jacobi with the Gauss-Seidel setting it would image the truth one step before its tag.
#[test]
fn camera_tags_name_the_instant_of_their_truth_under_both_algorithms() {
    let gs = camera_samples(|_| {});
    let jac = camera_samples(jacobi);
    let wrong = camera_samples(|j| j["algorithm"] = "jacobi".into());
    assert_eq!(gs[0].0, 1.0, "Gauss-Seidel: the step into 1 s samples at 1 s");
    assert_eq!(jac[1].0, 1.0, "Jacobi: the step from 1 s samples at 1 s");
    let at = |s: &[(f64, Vec<u64>)], t: f64| s.iter().find(|x| x.0 == t).map(|x| x.1.clone());
    let seen = |s: &[u64]| s.iter().filter(|&&p| f64::from_bits(p) != -1.0).count();
    for t in 1..=19 {
        let t = t as f64;
        assert_eq!(seen(&at(&gs, t).unwrap()), 25, "t = {t} s: every marker in view");
        assert_eq!(at(&jac, t).unwrap(), at(&gs, t).unwrap(), "t = {t} s");
        assert_ne!(at(&wrong, t).unwrap(), at(&gs, t).unwrap(), "t = {t} s");
    }
}
