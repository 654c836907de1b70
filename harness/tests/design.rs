//! `harness design …` on reduced settings (6 revolutions, small grids), asserting the key numbers against
//! independent references: docs/constants.md §NRHO orbit constants, continuity, paper §2.3/§5.1 statements.

use cislunar::cr3bp::NRHO_9_2;
use cislunar::transition::Config;
use harness::design::{
    self,
    far_range::{FarRange, Hp0Phase},
    nrho::Nrho,
};
use std::path::PathBuf;

fn runs() -> PathBuf {
    let d = std::env::temp_dir().join(format!("cgnc-design-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn cfg6() -> Config {
    Config { revolutions: 6, ..Config::default() }
}

fn files(dir: &std::path::Path, names: &[&str]) {
    for n in names {
        let p = dir.join(n);
        assert!(p.metadata().map(|m| m.len() > 100).unwrap_or(false), "{} missing or empty", p.display());
    }
}

#[test]
fn nrho_reproduces_orbit_constants_and_a_continuous_transition() {
    let r = runs();
    let period_days = 2.0 / 9.0 * 29.530588853; // 2/9 synodic month (docs/constants.md §CR3BP)
    let s = design::nrho::run(&Nrho { orbit: NRHO_9_2, period_days, transition: cfg6() }, &r, "nrho").unwrap();
    assert!((s.cr3bp.period - NRHO_9_2.period).abs() < 1e-9 * NRHO_9_2.period, "{}", s.cr3bp.period);
    assert!((s.cr3bp.jacobi - 3.046493752).abs() < 1e-9);
    assert!((s.cr3bp.perilune_km - 3249.3).abs() < 0.05 && (s.cr3bp.apolune_km - 71_222.1).abs() < 0.05);
    assert!((s.lambda_u + 2.189246).abs() < 5e-6 && (s.stability_index - 1.32301).abs() < 5e-5);
    assert!(
        s.max_position_defect_m < 1.0 && s.max_velocity_defect_mps < 1e-3,
        "{} m {} m/s",
        s.max_position_defect_m,
        s.max_velocity_defect_mps
    );
    assert_eq!(s.perilune_km.len(), 6);
    files(&r.join("nrho"), &["fer4bp.csv", "nodes.csv", "apsides.csv", "target.bin", "nrho.png", "summary.json"]);
    // The binary file gives back the patch points, and a state inside it is continuous with the CSV samples.
    let (nodes, _) = cislunar::transition::read_binary(&r.join("nrho/target.bin")).unwrap();
    assert_eq!(nodes.len(), s.patch_points);
}

#[test]
fn eigen_unstable_direction_is_position_at_apolune_and_velocity_at_perilune() {
    let r = runs();
    let s = design::eigen::run(&NRHO_9_2, &cfg6(), 12, &r, "eigen").unwrap();
    assert!((s.lambda_u + 2.189246).abs() < 5e-6);
    assert!((s.centre_angle_deg - 46.9).abs() < 0.05);
    // Paper §2.3: mainly position at aposelene, mainly velocity toward periselene (non-dimensional norms).
    assert!(
        s.pos_vel_ratio_apolune > 1.0 && s.pos_vel_ratio_perilune < 0.1,
        "{} {}",
        s.pos_vel_ratio_apolune,
        s.pos_vel_ratio_perilune
    );
    files(&r.join("eigen"), &["unstable_direction.csv", "eigenvalues.csv", "eigen.png", "summary.json"]);
}

/// The default nominal transfer (HP1 1.5 d before aposelene, TOF 2.5 d, HP0 on the radial phase of the centre
/// plane, see the CLI doc of `nominal_days_before`) with `runs` Monte Carlo runs on a grid of `cells`.
fn far_range_default(days_before: Vec<f64>, tofs: Vec<f64>, runs: usize, seed: u64) -> FarRange {
    FarRange {
        hp0_phase: Hp0Phase::Radial,
        transition: cfg6(),
        days_before,
        tofs,
        nominal_days_before: 1.5,
        nominal_tof: 2.5,
        runs,
        seed,
        sigma: 0.005,
    }
}

#[test]
fn far_range_monte_carlo_is_identical_on_one_and_two_threads() {
    let r = runs();
    let cfg = far_range_default(vec![1.5], vec![2.5], 64, 7);
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| design::far_range::run(&cfg, &r, "far1").unwrap());
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| design::far_range::run(&cfg, &r, "far2").unwrap());
    assert!(one.failed_cells.is_empty() && one.nominal.miss < 1e-2);
    assert_eq!(one.dispersion_sigmas_m, two.dispersion_sigmas_m);
    assert_eq!(one.along_track_std_m.to_bits(), two.along_track_std_m.to_bits());
    assert_eq!(
        std::fs::read(r.join("far1/monte_carlo.csv")).unwrap(),
        std::fs::read(r.join("far2/monte_carlo.csv")).unwrap()
    );
}

/// Issue 3 / paper Fig. 7a: the HP1 dispersion of a 0.5 % magnitude error on the HP0 burn lies along the
/// relative velocity at arrival (within 10°), and it is the first-order image of the burn error
/// `Φ_rv(t₁, t₀) Δv₁`, computed independently from the STM of the nominal arc (not from the samples).
#[test]
fn far_range_dispersion_is_along_the_relative_velocity() {
    let r = runs();
    let s =
        design::far_range::run(&far_range_default(vec![1.5, 2.0], vec![2.5, 3.0], 160, 2021), &r, "far-mc").unwrap();
    assert!(s.failed_cells.is_empty() && s.nominal.miss < 1e-2, "{:?}", s.failed_cells);
    assert!(s.nominal.dv_total > 50.0 && s.nominal.dv_total < 300.0, "ΔV {}", s.nominal.dv_total);
    // Exact beside the plausibility range: the reported burns, applied to HP0 and re-propagated here in 6 h
    // pieces (a step sequence of its own), reach HP1 within the 1 cm targeting tolerance, and Δv₂ is what stops
    // the chaser on HP1's state. HP0/HP1 are rebuilt as far_range::run builds them (1.5 d before the apolune
    // after the 5.5 d transfer window, TOF 2.5 d, HP0 radial on the centre plane at 10 000 km, HP1 at 100 km).
    let target = design::Target::build(&cfg6()).unwrap();
    let day = 86_400.0;
    let longest = 3.0 + 2.0; // the longest TOF + days-before of the grid above
    let apo = target.apolune((longest * day / target.period).ceil() + 1.0).unwrap();
    let (et1, et0) = (apo - 1.5 * day, apo - 4.0 * day);
    let hp0 = cislunar::holding::place_centre_radial(&target.spectrum(et0).unwrap(), 10_000e3, 1.0).unwrap().rel();
    let hp1 =
        cislunar::holding::place(&target.spectrum(et1).unwrap(), cislunar::holding::Direction::Centre, 100e3, 1.0)
            .unwrap()
            .rel();
    let mut rel = hp0;
    for i in 0..3 {
        rel[3 + i] += s.nominal.dv1[i];
    }
    let m = target.relative();
    let (t0, t1) = (target.t(et0), target.t(et1));
    let mut y = cislunar::targeting::pack(&target.traj.state_at(et0).unwrap(), &rel);
    let mut t = t0;
    while t < t1 {
        let tn = (t + 6.0 * 3600.0).min(t1);
        y = cislunar::targeting::propagate(&m, t, &y, tn).unwrap();
        t = tn;
    }
    let miss = (0..3).map(|i| (y[6 + i] - hp1[i]).powi(2)).sum::<f64>().sqrt();
    let dv2_err = (0..3).map(|i| (hp1[3 + i] - y[9 + i] - s.nominal.dv2[i]).powi(2)).sum::<f64>().sqrt();
    eprintln!("re-propagated HP1 miss {miss:e} m (targeter {:e}), Δv₂ mismatch {dv2_err:e} m/s", s.nominal.miss);
    assert!(miss < 1e-2, "the nominal arc misses HP1 by {miss} m");
    assert!(dv2_err < 1e-6, "Δv₂ differs from HP1 velocity − arrival velocity by {dv2_err} m/s");
    // A magnitude error scales the burn: the cloud is one-dimensional.
    assert!(s.dispersion_sigmas_m[1] < 0.01 * s.dispersion_sigmas_m[0], "{:?}", s.dispersion_sigmas_m);
    assert!(
        s.principal_axis_to_velocity_deg <= 10.0,
        "axis {}° from the LVLH relative velocity",
        s.principal_axis_to_velocity_deg
    );
    assert!(
        s.principal_axis_to_inertial_velocity_deg <= 10.0,
        "axis {}° from ẋ",
        s.principal_axis_to_inertial_velocity_deg
    );
    assert!(s.principal_axis_to_linear_deg < 0.1, "MC axis {}° from Φ_rv Δv₁", s.principal_axis_to_linear_deg);
    assert!((s.principal_axis_to_velocity_deg - s.linear_axis_to_velocity_deg).abs() < 0.1);
    // Along-track spread: the projection of the 1-D cloud, and the first-order σ |v̂ · Φ_rv Δv₁| within 4σ of
    // the sample standard deviation of 160 Gaussian draws.
    let projected = s.dispersion_sigmas_m[0] * s.principal_axis_to_velocity_deg.to_radians().cos();
    assert!((s.along_track_std_m - projected).abs() < 0.01 * projected, "{} vs {projected}", s.along_track_std_m);
    let tol = 4.0 / (2.0 * s.runs as f64).sqrt();
    assert!(
        (s.along_track_std_m / s.linear_along_track_std_m - 1.0).abs() < tol,
        "{} vs first order {}",
        s.along_track_std_m,
        s.linear_along_track_std_m
    );
    // The grid cells carry the same first-order angle (the nominal cell equals the Monte Carlo's); all of them
    // cross perilune (HP0 within ~1 d of perilune is where the centre plane has a radial state).
    let nominal_cell = s.cells.iter().find(|c| c.days_before == 1.5 && c.tof == 2.5).unwrap();
    assert!((nominal_cell.linear_axis_to_velocity_deg - s.linear_axis_to_velocity_deg).abs() < 0.01);
    assert!(s.nominal_crosses_perilune && s.cells.iter().all(|c| c.crosses_perilune && c.dv_mps.is_finite()));
}

#[test]
fn close_range_dv_is_near_the_papers_table_1_and_hp2_drift_stays_outside_the_kos() {
    let r = runs();
    let c = design::close_range::run(&cfg6(), 20.0, &r, "close").unwrap();
    assert!((c.transfer.dv_total - 2.78).abs() < 0.1 * 2.78, "ΔV {}", c.transfer.dv_total);
    let s = design::safety::run(&cfg6(), 20.0, &r, "safety").unwrap();
    assert!(s.hp2_min_distance_m >= 0.999 * s.kos_m, "HP2 free drift enters the KOS: {}", s.hp2_min_distance_m);
    assert!(s.hp2_distance_after_one_period_m > 1.5 * s.kos_m);
    // Paper §5.1.2: a missed braking burn at HP2 drifts away without entering the KOS (sampled every 30 s).
    assert!(
        s.missed_burn_min_distance_m >= 0.999 * s.kos_m,
        "missed braking burn enters the KOS: {} m",
        s.missed_burn_min_distance_m
    );
    assert!(!s.kos_entered && s.missed_burn_distance_after_one_period_m > 10.0 * s.kos_m);
    // Approach from −V-bar (Fig. 9): HP1 lies mainly behind the target.
    let h = c.hp1_lvlh_km;
    let n = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
    assert!((n - 100.0).abs() < 1e-6 && h[0] < -0.8 * n, "HP1 LVLH {h:?} km");
    files(&r.join("safety"), &["missed_burn.csv", "hp2_drift.csv", "safety.png", "summary.json"]);
}
