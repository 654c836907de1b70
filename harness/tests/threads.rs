//! The README's claim that Monte Carlo results are bit-identical on any number of threads, checked on 1, 2, 3
//! and 8 rayon threads (3 does not divide the run count; 8 exceeds it and the 2 cores of the CI machine):
//! `campaign nav` on the built FMUs (target/fmu, `cargo xtask fmus`), reduced to a few short runs, and the
//! far-range design Monte Carlo (`design far-range`) on a small run count. The reference of each comparison is
//! the single-threaded result.

mod common;

use harness::campaign::{self, NavCampaign, Point};
use harness::design::{
    self,
    far_range::{FarRange, Hp0Phase},
};

const THREADS: [usize; 4] = [1, 2, 3, 8];

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap()
}

/// Serialised summary without the machine-dependent fields. serde_json writes the shortest representation that
/// round-trips, so equal text means equal bits for every finite number.
fn json_without(v: &impl serde::Serialize, drop: &[&str]) -> serde_json::Value {
    let mut s = serde_json::to_value(v).unwrap();
    if let Some(o) = s.as_object_mut() {
        for k in drop {
            o.remove(*k);
        }
    }
    s
}

#[test]
fn nav_campaign_is_bit_identical_on_1_2_3_and_8_threads() {
    // 5 runs: not a multiple of 2, 3 or 8, so the work splits differently on every pool.
    let cfg = NavCampaign { runs: 5, seed: 11, duration: Some(20.0), record: None };
    let points = [Point::default()];
    let go = |threads: usize| {
        pool(threads)
            .install(|| campaign::run(&campaign::default_system_file(), &common::fmu_dir(), &cfg, &points).unwrap())
    };
    let curve_bits =
        |s: &[campaign::PointSummary]| s[0].curves.iter().flat_map(|c| c.map(f64::to_bits)).collect::<Vec<_>>();
    let series_bits = |s: &[campaign::PointSummary]| format!("{:?}", s[0].series);
    let reference = go(1);
    assert_eq!(reference[0].runs, 5);
    assert_eq!(reference[0].steps, 20);
    assert_eq!(reference[0].curves.len(), 21, "one sample after initialisation and one per step");
    for threads in &THREADS[1..] {
        let other = go(*threads);
        assert_eq!(curve_bits(&reference), curve_bits(&other), "Fig. 14 curves differ: 1 vs {threads} threads");
        assert_eq!(series_bits(&reference), series_bits(&other), "per-run series differ: 1 vs {threads} threads");
        assert_eq!(
            json_without(&reference[0], &[]),
            json_without(&other[0], &[]),
            "point summary differs: 1 vs {threads} threads"
        );
    }
}

#[test]
fn far_range_monte_carlo_is_bit_identical_on_1_2_3_and_8_threads() {
    let dir = std::env::temp_dir().join(format!("cgnc-threads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = FarRange {
        hp0_phase: Hp0Phase::Radial,
        transition: cislunar::transition::Config { revolutions: 6, ..Default::default() },
        days_before: vec![1.5],
        tofs: vec![2.5],
        nominal_days_before: 1.5,
        nominal_tof: 2.5,
        runs: 21,
        seed: 5,
        sigma: 0.005,
    };
    let go = |threads: usize| {
        let name = format!("far{threads}");
        let s = pool(threads).install(|| design::far_range::run(&cfg, &dir, &name).unwrap());
        let csv = std::fs::read(dir.join(&name).join("monte_carlo.csv")).unwrap();
        (s, csv)
    };
    let (reference, csv1) = go(1);
    assert!(reference.failed_cells.is_empty() && reference.nominal.miss < 1e-2, "{:?}", reference.failed_cells);
    assert_eq!(reference.runs, 21);
    // header + one row per run
    assert_eq!(csv1.iter().filter(|&&b| b == b'\n').count(), 22);
    for threads in &THREADS[1..] {
        let (other, csv) = go(*threads);
        assert!(csv1 == csv, "monte_carlo.csv differs: 1 vs {threads} threads");
        assert_eq!(
            reference.dispersion_sigmas_m.map(f64::to_bits),
            other.dispersion_sigmas_m.map(f64::to_bits),
            "1 vs {threads} threads"
        );
        assert_eq!(reference.along_track_std_m.to_bits(), other.along_track_std_m.to_bits());
        assert_eq!(
            json_without(&reference, &["wall_time_s"]),
            json_without(&other, &["wall_time_s"]),
            "far-range summary differs: 1 vs {threads} threads"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
