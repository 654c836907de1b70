//! `GuidanceError`: the named quantity, its value and the reason in the variant and the message; wrapped
//! lower-layer errors reachable through `source()`.

use cislunar_rendezvous::error::{GuidanceError, Value};
use cislunar_rendezvous::guidance::{Config, Phase};
use cislunar_rendezvous::{scenario, shooting};
use std::error::Error;

#[test]
fn settings_are_refused_by_name_value_and_reason() {
    let mut cfg = Config::default();
    cfg.tof[Phase::Closing.slot()] = -1.0;
    let e = cfg.validate().unwrap_err();
    assert_eq!(
        e,
        GuidanceError::InvalidParameter {
            name: "tof.phase2".into(),
            value: Value::Real(-1.0),
            unit: Some("s".into()),
            reason: "must be finite and > 0".into()
        }
    );
    assert_eq!(e.to_string(), "tof.phase2 = -1 s: must be finite and > 0");
    assert!(e.source().is_none());
    let e = Config { cam_dv: -0.5, ..Config::default() }.validate().unwrap_err();
    assert_eq!(e.to_string(), "cam.dv = -0.5 m/s: must be ≥ 0");
    let e = Phase::from_id(9).unwrap_err();
    assert_eq!(e, GuidanceError::UnknownPhase { id: 9 });
    assert!(e.to_string().starts_with("phase id 9: must be 1 (close range)"), "{e}");
    assert!(e.to_string().ends_with("7 (far range), 8 (HP1 hold)"), "{e}");
    let mut cfg = Config::default();
    cfg.tof[Phase::FarRange.slot()] = f64::NAN;
    assert_eq!(cfg.validate().unwrap_err().to_string(), "tof.phase7 = NaN s: must be finite and > 0");
}

#[test]
fn plant_errors_are_wrapped_with_their_source() {
    let plant = scenario::default_plant();
    let cfg = Config::default();
    let mut p = vec![0.0; cfg.par.n()];
    p[cfg.par.tf_index()] = 3600.0;
    let s0 = scenario::state(
        &plant,
        nalgebra::Vector3::new(-1000.0, 0.0, 0.0),
        nalgebra::Vector3::zeros(),
        Default::default(),
    );
    // 1000 years on: outside the bundled ephemeris.
    let e = shooting::propagate(&plant, &cfg.par, &p, 3.2e10, &s0, &[], &cislunar_rendezvous::nlp::shot_tolerances())
        .unwrap_err();
    assert!(matches!(e, GuidanceError::Plant(_)), "{e:?}");
    let source = e.source().expect("the plant error");
    assert_eq!(source.to_string(), e.to_string());
    // A bad shot length names the quantity.
    p[cfg.par.tf_index()] = f64::INFINITY;
    let e = shooting::propagate(&plant, &cfg.par, &p, 0.0, &s0, &[], &cislunar_rendezvous::nlp::shot_tolerances())
        .unwrap_err();
    assert_eq!(e.to_string(), "t_f = inf s: must be finite and > 0");
}

#[test]
fn counts_are_bounded_so_that_a_huge_one_is_refused_not_allocated() {
    // Found by the FMI fuzzer (tests/fuzz): bound_nodes = i32::MAX aborted the RendezvousGuidance FMU.
    let e = Config { bound_nodes: i32::MAX as usize, ..Config::default() }.validate().unwrap_err();
    assert_eq!(e.to_string(), format!("bound_nodes = {}: must be ≤ 2000", i32::MAX));
    for cfg in [
        Config { path_nodes: 2001, ..Config::default() },
        Config { starts: 301, ..Config::default() },
        Config { max_iter: 10_001, ..Config::default() },
    ] {
        assert!(cfg.validate().is_err());
    }
    assert!(Config { bound_nodes: 2000, path_nodes: 2000, starts: 300, max_iter: 10_000, ..Config::default() }
        .validate()
        .is_ok());
}
