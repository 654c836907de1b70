//! `harness design compare-models` (paper Fig. 3, §2.4) on the 6-revolution target orbit: the gravity-model
//! difference with SRP off, SRP's share against the analytic differential-SRP drift, and the initial-state
//! mapping.

use cislunar::constants::{AU, GM_EARTH, GM_MOON, GM_SUN, SRP_P0};
use cislunar::plant::{idx, Model, Plant, State, Switches};
use cislunar::spacecraft::{default_spacecraft, DEFAULT_CRAFT, DEFAULT_SRP_CR};
use cislunar::transition::Config;
use harness::design::compare_models::{self, differences, initial_state, propagate, Case, Summary};
use harness::design::Target;
use nalgebra::Vector3;
use std::sync::OnceLock;

/// The comparison's hour, s.
const HOUR: f64 = 3600.0;

fn cfg6() -> Config {
    Config { revolutions: 6, ..Config::default() }
}

/// One run of the subcommand and its target orbit, shared by the tests.
fn fixture() -> &'static (Summary, Target, std::path::PathBuf) {
    static F: OnceLock<(Summary, Target, std::path::PathBuf)> = OnceLock::new();
    F.get_or_init(|| {
        let runs = std::env::temp_dir().join(format!("cgnc-compare-{}", std::process::id()));
        let s = compare_models::run(&cfg6(), &runs, "cmp").unwrap();
        (s, Target::build(&cfg6()).unwrap(), runs.join("cmp"))
    })
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(0.0, f64::max)
}

fn r(s: &State, offset: usize) -> Vector3<f64> {
    s.fixed_rows::<3>(offset).into_owned()
}

#[test]
fn gravity_difference_is_bit_identical_whatever_the_srp_switch_and_srp_is_reported_apart() {
    let (summary, target, _) = fixture();
    assert_eq!(summary.cases.len(), 2);
    for c in &summary.cases {
        let s0 = initial_state(target, c.epoch_tdb_s).unwrap();
        let leg = |m, srp| propagate(m, srp, c.epoch_tdb_s, target, &s0).unwrap();
        let fer4bp = leg(Model::Fer4bp, false);
        for (m, reported) in [
            (Model::Cr3bp, c.gravity_relative_difference_m.cr3bp),
            (Model::Er3bp, c.gravity_relative_difference_m.er3bp),
        ] {
            // SRP toggled in the three-body leg: every state bit-identical, and so the reported gravity line.
            let (on, off) = (leg(m, true), leg(m, false));
            assert!(
                on.iter().zip(&off).all(|(a, b)| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())),
                "{m:?}"
            );
            assert_eq!(max(&differences(&on, &fer4bp, idx::X)).to_bits(), reported.to_bits(), "{m:?} {c:?}");
        }
        // SRP is its own line: FER4BP with − without, and it does change the FER4BP leg.
        let with_srp = leg(Model::Fer4bp, true);
        assert_eq!(max(&differences(&with_srp, &fer4bp, idx::X)).to_bits(), c.srp_relative_difference_m.to_bits());
        assert!(c.srp_relative_difference_m > 0.0 && c.srp_absolute_divergence_m > 0.0, "{c:?}");
    }
}

/// Largest spectral norm over the hour of the gravity-gradient tensors acting on the relative motion in the
/// FER4BP leg: a point mass μ at distance ρ has the tidal tensor μ (3 ρ̂ρ̂ᵀ − I)/ρ³ of norm 2μ/ρ³.
fn max_gradient_norm(target: &Target, c: &Case, leg: &[State]) -> f64 {
    leg.iter()
        .enumerate()
        .map(|(k, s)| {
            let [earth, sun] = target.eph.earth_sun_from_moon(c.epoch_tdb_s + k as f64 * 60.0).unwrap();
            let rt = r(s, idx::R_T);
            [(GM_MOON, rt), (GM_EARTH, rt - earth), (GM_SUN, rt - sun)]
                .iter()
                .map(|(mu, d)| 2.0 * mu / d.norm().powi(3))
                .sum()
        })
        .fold(0.0, f64::max)
}

#[test]
fn srp_share_matches_half_delta_a_t_squared_of_the_default_spacecraft() {
    let (summary, target, _) = fixture();
    let am = |k: usize| DEFAULT_CRAFT[k].3 / DEFAULT_CRAFT[k].1;
    for c in &summary.cases {
        let s0 = initial_state(target, c.epoch_tdb_s).unwrap();
        let leg = propagate(Model::Fer4bp, true, c.epoch_tdb_s, target, &s0).unwrap();
        // The estimate holds in sunlight: both spacecraft are lit during the whole hour.
        let p = Plant::new(
            Model::Fer4bp,
            c.epoch_tdb_s,
            target.eph.clone(),
            default_spacecraft(0),
            default_spacecraft(1),
            Switches::default(),
        )
        .unwrap();
        for (k, s) in leg.iter().enumerate() {
            let b = p.bodies(k as f64 * 60.0);
            let (rt, rc) = (r(s, idx::R_T), r(s, idx::R_T) + r(s, idx::X));
            assert_eq!((p.sunlit(&rt, &b), p.sunlit(&rc, &b)), (1.0, 1.0), "{} sample {k}", c.apse);
        }
        // Δa = P·C_R·(A/m_c − A/m_t)·(AU/d)², d the Sun distance at the start.
        let [_, sun] = target.eph.earth_sun_from_moon(c.epoch_tdb_s).unwrap();
        let d = (r(&s0, idx::R_T) - sun).norm();
        let da = SRP_P0 * DEFAULT_SRP_CR * (am(1) - am(0)).abs() * (AU / d).powi(2);
        let estimate = 0.5 * da * HOUR * HOUR;
        // Bound: the linearised relative motion under a constant Δa is ½ Δa t² plus the gravity-gradient response;
        // with ‖Γ(t)‖ ≤ G over the hour the response is majorised by the constant-coefficient solution, so
        // |δx − ½Δa t²| ≤ Δa ((cosh(√G t) − 1)/G − t²/2): 5e-5 relative near aposelene, 27 % near periselene
        // (r 3500 → 5250 km). 1 % more covers what the majorant leaves out, each ≤ 0.3 %: the Sun's direction and
        // distance over the hour (3e-5), and the target's own SRP displacement δr ≤ 0.4 m changing the gradient
        // across the 1 km offset x₀ (3 δr/r · G |x₀| / Δa relative, ≤ 3e-3 at periselene).
        let g = max_gradient_norm(target, c, &leg);
        let majorant = ((g.sqrt() * HOUR).cosh() - 1.0) / g / (0.5 * HOUR * HOUR) - 1.0;
        let bound = majorant + 0.01;
        let rel = (c.srp_relative_difference_m - estimate).abs() / estimate;
        eprintln!(
            "{}: SRP share {:.4} m, ½Δa t² {:.4} m, relative difference {rel:.2e} (bound {bound:.2e})",
            c.apse, c.srp_relative_difference_m, estimate
        );
        assert!(
            rel <= bound,
            "{} share {} m vs estimate {estimate} m: {rel} > {bound}",
            c.apse,
            c.srp_relative_difference_m
        );
    }
}

#[test]
fn gravity_difference_is_of_the_order_of_the_initial_tidal_difference() {
    let (summary, target, _) = fixture();
    for c in &summary.cases {
        let s0 = initial_state(target, c.epoch_tdb_s).unwrap();
        let (rt, x) = (r(&s0, idx::R_T), r(&s0, idx::X));
        // Relative acceleration at the start (ẋ = 0) in each model, SRP off.
        let accel = |m| {
            let sw = Switches { srp: false, ..Switches::default() };
            let p = Plant::new(m, c.epoch_tdb_s, target.eph.clone(), default_spacecraft(0), default_spacecraft(1), sw)
                .unwrap();
            let b = p.bodies(0.0);
            p.gravity(&(rt + x), &b) - p.gravity(&rt, &b)
        };
        let reference = accel(Model::Fer4bp);
        for (m, got) in [
            (Model::Cr3bp, c.gravity_relative_difference_m.cr3bp),
            (Model::Er3bp, c.gravity_relative_difference_m.er3bp),
        ] {
            // First Taylor term of the difference of the relative trajectories: ½ |Δ(Γ x₀)| t². The next terms are
            // of relative size ‖Γ‖t²/12 (1e-5 near aposelene, ~0.3 near periselene), and near periselene the
            // tidal terms fall to (3500/5250)³ ≈ 0.3 of their start over the hour; so the propagated difference is
            // of the same order as the first term: within a factor 10 either way (an order of magnitude, not a
            // fit: an SRP-contaminated comparison would be 0.19 m, 10–50× the first term).
            let first = 0.5 * (accel(m) - reference).norm() * HOUR * HOUR;
            eprintln!(
                "{} {m:?}: gravity difference {:.2} mm, first Taylor term {:.2} mm",
                c.apse,
                got * 1e3,
                first * 1e3
            );
            assert!(got > 0.1 * first && got < 10.0 * first, "{} {m:?}: {got} m vs {first} m", c.apse);
        }
        // docs/conventions.md §Paper readings: consistently mapped relative motion differs far less than the
        // absolute paths.
        let (rel, abs) = (&c.gravity_relative_difference_m, &c.gravity_absolute_divergence_m);
        assert!(rel.cr3bp < 0.1 * abs.cr3bp && rel.er3bp < 0.1 * abs.er3bp, "{c:?}");
    }
    let cases = &summary.cases;
    assert!(cases[0].moon_distance_km > 6.0e4 && cases[1].moon_distance_km < 5.0e3);
}

#[test]
fn summary_and_files_state_the_mapping_and_the_srp_line() {
    let (summary, _, dir) = fixture();
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for model in ["initial_state", "cr3bp", "er3bp", "fer4bp"] {
        assert!(json["mapping"][model].as_str().is_some_and(|s| s.contains("MCI")), "mapping.{model}: {json}");
    }
    for (k, c) in summary.cases.iter().enumerate() {
        let j = &json["cases"][k];
        assert_eq!(j["srp_relative_difference_m"].as_f64(), Some(c.srp_relative_difference_m));
        assert_eq!(j["gravity_relative_difference_m"]["cr3bp"].as_f64(), Some(c.gravity_relative_difference_m.cr3bp));
        let csv = std::fs::read_to_string(dir.join(format!("{}.csv", c.apse))).unwrap();
        let header = csv.lines().next().unwrap();
        assert!(header.contains("gravity_rel_diff_cr3bp_m") && header.contains("srp_rel_diff_fer4bp_m"), "{header}");
        assert_eq!(csv.lines().count(), 62, "header + 61 samples");
    }
    for png in ["compare_models.png", "absolute_divergence.png"] {
        assert!(dir.join(png).metadata().map(|m| m.len() > 1000).unwrap_or(false), "{png}");
    }
}
