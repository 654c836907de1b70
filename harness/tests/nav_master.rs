//! The Gauss-Seidel master and the navigation campaign on the built FMUs (target/fmu, `cargo xtask fmus`):
//! determinism across thread counts, and system-file errors that name the file, the key and the reason.

use harness::campaign::{self, NavCampaign, Point};
use harness::master::{Plan, SystemSpec};
use std::path::PathBuf;

fn fmu_dir() -> PathBuf {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    assert!(d.join("VisionNavigation.fmu").is_file(), "{} lacks the FMUs: run `cargo xtask fmus`", d.display());
    d
}

#[test]
fn campaign_is_bit_identical_on_one_and_two_threads() {
    let cfg = NavCampaign { runs: 3, seed: 7, duration: Some(40.0), record: None };
    let points = [Point::default()];
    let go = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| campaign::run(&campaign::default_system_file(), &fmu_dir(), &cfg, &points).unwrap())
    };
    let (a, b) = (go(1), go(2));
    let bits = |s: &[campaign::PointSummary]| s[0].curves.iter().flat_map(|c| c.map(f64::to_bits)).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(&b));
    // The filter converges from the P0 draw in 40 s at 200 m: mean e_rho falls below its initial value.
    let c = &a[0].curves;
    assert!(c.last().unwrap()[1] < c[0][1], "{:?} -> {:?}", c[0], c.last());
    assert_eq!(a[0].steps, 40);
}

#[test]
fn bad_connections_are_reported_with_file_key_and_reason() {
    let text = std::fs::read_to_string(campaign::default_system_file()).unwrap();
    let plan = |t: &str| {
        Plan::new(SystemSpec::parse(t, "nav.json").unwrap(), "nav.json", &fmu_dir(), &fmu_dir())
            .err()
            .map(|e| e.to_string())
    };
    let e = plan(&text.replace("\"camera.rel.x\"", "\"camera.rel.y\"")).expect("an error");
    assert!(e.contains("nav.json") && e.contains("connections[0]") && e.contains("rel.y"), "{e}");
    let e = plan(&text.replace("\"navigation.truth.dq\"", "\"navigation.truth.x\"")).expect("an error");
    assert!(e.contains("connections[11]"), "{e}");
    let e = plan(&text.replace(
        "\"sigma_pix\": 1.0, \"rate\": 1.0 } },\n    \"navigation\"",
        "\"sigma_pix\": true, \"rate\": 1.0 } },\n    \"navigation\"",
    ))
    .expect("an error");
    assert!(e.contains("fmus.camera.parameters.sigma_pix"), "{e}");
    assert!(plan(&text).is_none());
}
