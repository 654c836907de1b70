//! The Gauss-Seidel master and the navigation campaign on the built FMUs (target/fmu, `cargo xtask fmus`):
//! determinism across thread counts, and system-file errors that name the file, the key and the reason.

mod common;

use harness::campaign::{self, NavCampaign, Point};
use harness::master::{Plan, SystemSpec};

#[test]
fn campaign_is_bit_identical_on_one_and_two_threads() {
    let cfg = NavCampaign { runs: 3, seed: 7, duration: Some(40.0), record: None };
    let points = [Point::default()];
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| campaign::run(&campaign::default_system_file(), &common::fmu_dir(), &cfg, &points).unwrap())
    };
    let (a, b) = (go(1), go(2));
    let bits = |s: &[campaign::PointSummary]| s[0].curves.iter().flat_map(|c| c.map(f64::to_bits)).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    // The filter converges from the P0 draw in 40 s at 200 m: mean e_rho falls below its initial value.
    let c = &a[0].curves;
    assert!(c.last().unwrap()[1] < c[0][1], "{:?} -> {:?}", c[0], c.last());
    assert_eq!(a[0].steps, 40);
}

/// Paper §5.2.6 (Fig. 14, 25 markers, σ_pix = 1 px, 1 Hz): "the error in the estimation of the relative position is
/// lower than 0.1 m and the relative attitude error is always lower than 0.2° at steady state". The project's
/// acceptance reads steady state as t ≥ 300 s; the bound is checked on the 50-run mean errors (the paper's run count,
/// the curve Fig. 14 plots) at every step of that window, recomputed here from the per-run series, over 400 s.
#[test]
fn converged_errors_meet_the_paper_bound_after_300_s() {
    let cfg = NavCampaign { runs: 50, seed: 11, duration: Some(400.0), record: None };
    let s = &campaign::run(&campaign::default_system_file(), &common::fmu_dir(), &cfg, &[Point::default()]).unwrap()[0];
    assert_eq!(s.steps, 400);
    let runs = s.series.len() as f64;
    let mean_at = |f: &dyn Fn(&campaign::RunSeries) -> f64| s.series.iter().map(f).sum::<f64>() / runs;
    let (mut worst_rho, mut worst_theta, mut sum_rho, mut sum_theta, mut n) = (0.0f64, 0.0f64, 0.0, 0.0, 0);
    for i in 300..=400 {
        let rho = mean_at(&|r| r.e_rho[i]);
        let theta = mean_at(&|r| r.e_theta[i]).to_degrees();
        assert!(
            rho < 0.1 && theta < 0.2,
            "t = {i} s: mean e_rho {rho} m, mean e_theta {theta} deg (§5.2.6: 0.1 m, 0.2°)"
        );
        (worst_rho, worst_theta) = (worst_rho.max(rho), worst_theta.max(theta));
        (sum_rho, sum_theta, n) = (sum_rho + rho, sum_theta + theta, n + 1);
    }
    eprintln!(
        "t >= 300 s: mean e_rho {:.4} m (max {worst_rho:.4}), mean e_theta {:.4} deg (max {worst_theta:.4})",
        sum_rho / n as f64,
        sum_theta / n as f64
    );
    // The initial error is the P0 draw, far above the bound, so the window is after a real convergence.
    assert!(mean_at(&|r| r.e_rho[0]) > 0.1, "initial mean e_rho {}", mean_at(&|r| r.e_rho[0]));
}

#[test]
fn bad_connections_are_reported_with_file_key_and_reason() {
    let text = std::fs::read_to_string(campaign::default_system_file()).unwrap();
    let plan = |t: &str| {
        Plan::new(SystemSpec::parse(t, "nav.json").unwrap(), "nav.json", &common::fmu_dir(), &common::fmu_dir())
            .err()
            .map(|e| e.to_string())
    };
    // The key names the connection by its index in the file.
    let json: serde_json::Value = serde_json::from_str(&text).unwrap();
    let index_of = |to: &str| {
        let c = json["connections"].as_array().unwrap();
        format!("connections[{}]", c.iter().position(|c| c["to"] == to).unwrap_or_else(|| panic!("no {to}")))
    };
    let e = plan(&text.replace("\"camera.rel.x\"", "\"camera.rel.y\"")).expect("an error");
    assert!(e.contains("nav.json") && e.contains(&index_of("camera.rel.x")) && e.contains("rel.y"), "{e}");
    let e = plan(&text.replace("\"navigation.target.r\"", "\"navigation.target.x\"")).expect("an error");
    assert!(e.contains(&index_of("navigation.target.r")) && e.contains("target.x"), "{e}");
    let e = plan(&text.replace(
        "\"sigma_pix\": 1.0, \"rate\": 1.0 } },\n    \"navigation\"",
        "\"sigma_pix\": true, \"rate\": 1.0 } },\n    \"navigation\"",
    ))
    .expect("an error");
    assert!(e.contains("fmus.camera.parameters.sigma_pix"), "{e}");
    assert!(plan(&text).is_none());
}
