//! RendezvousGuidance through its variable table, alone (the closed loop with the CislunarDynamics model, which
//! also checks the reference result `reference.csv`, is a system test: tests/tests/guidance_closed_loop.rs):
//! the checked-in modelDescription.xml and readme interface table are current; bad parameters are refused.

use cislunar_guidance::GuidanceModel;
use fmi2::testing::Sim;
use fmi2::FmuError;
use std::path::Path;

/// The guidance on the radiometric inputs (`nav.source` 2), inputs left at their start values: the parameter
/// checks of initialisation come before the inputs are read.
fn guidance() -> Sim<GuidanceModel> {
    let mut g = Sim::<GuidanceModel>::default();
    g.set_int("nav.source", 2);
    g
}

#[test]
fn model_description_is_current() {
    fmi2::testing::check_model_description::<GuidanceModel>(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/RendezvousGuidance.xml"),
    );
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<GuidanceModel>(&Path::new(env!("CARGO_MANIFEST_DIR")).join("readme.md"));
}

fn init_error(g: &mut Sim<GuidanceModel>) -> String {
    match g.init() {
        Err(FmuError::Error(m)) => m,
        other => panic!("expected an initialisation error, got {other:?}"),
    }
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let mut g = guidance();
    g.set("tof.phase2", 0.0);
    assert!(init_error(&mut g).contains("tof.phase2"));
    let mut g = guidance();
    g.set_str("phase.sequence", "2,9");
    assert!(init_error(&mut g).contains("phase id 9"));
    let mut g = guidance();
    g.set_str("tcm.far", "0.5,abc");
    let m = init_error(&mut g);
    assert!(m.starts_with("tcm.far = '0.5,abc': entry 2 'abc'"), "{m}");
    let mut g = guidance();
    g.set_str("tcm.close", "0.7,0.3");
    let m = init_error(&mut g);
    assert!(m.starts_with("tcm.close = [0.7, 0.3]: entry 2 = 0.3 after 0.7"), "{m}");
    let mut g = guidance();
    g.set("att.hold.zeta", -1.0);
    assert!(init_error(&mut g).starts_with("att.hold.zeta = -1"));
    let mut g = guidance();
    g.set("tof.phase8", 0.0);
    assert!(init_error(&mut g).contains("tof.phase8"));
    let mut g = guidance();
    g.set_int("poly_degree", 5);
    assert!(init_error(&mut g).contains("poly_degree"));
    let mut g = guidance();
    g.set("v_max", -1.0);
    assert!(init_error(&mut g).contains("v_max"));
    let mut g = guidance();
    g.set("chaser.mass", f64::NAN);
    assert!(init_error(&mut g).contains("chaser.mass"));
    let mut g = guidance();
    g.set_int("nav.source", 0);
    assert!(init_error(&mut g).contains("nav.source = 0"));
    let mut g = guidance();
    g.set("nav.range_in", 400.0);
    let m = init_error(&mut g);
    assert!(m.contains("nav.range_out = 300") && m.contains("nav.range_in = 400"), "{m}");
}

/// The phase events through the outputs: a HP1 hold (phase 8) of 120 s stepped at 60 s ends the sequence at
/// t = 120 s (event.* before it: count 0, t = -1); the attitude hold commands u.alpha towards the target's
/// attitude from a chaser turned about its z axis, and no translational command.
#[test]
fn events_and_the_attitude_hold_through_the_outputs() {
    let mut g = guidance();
    g.set_str("phase.sequence", "8").set("tof.phase8", 120.0);
    let z = 0.5 * 10f64.to_radians();
    g.set_vec("chaser.q", &[0.0, 0.0, z.sin(), z.cos()]);
    g.init().unwrap();
    assert_eq!((g.int("phase"), g.int("event.count"), g.get("event.t")), (8, 0, -1.0));
    let alpha = g.get_vec::<3>("u.alpha");
    assert!(alpha[2] < 0.0 && alpha[0] == 0.0 && alpha[1] == 0.0, "u.alpha {alpha:?}");
    assert_eq!(g.get_vec::<3>("u.a"), [0.0; 3]);
    g.step(60.0).unwrap();
    assert_eq!(g.int("event.count"), 0);
    g.step(60.0).unwrap();
    let ids = (g.int("event.count"), g.get("event.t"), g.int("event.from"), g.int("event.to"), g.int("event.reason"));
    assert_eq!(ids, (1, 120.0, 8, 0, 5));
    assert_eq!(g.get_vec::<3>("event.x"), g.get_vec::<3>("rad.x"));
    assert_eq!((g.int("phase"), g.int("tcm.count"), g.get("dv.commanded")), (0, 0, 0.0));
}

/// The safe-hold, retry and docking-gate settings are checked by name (fmus/rendezvous `recovery`), and so are the
/// gate's 1σ inputs; before any CAM the retry outputs show the whole budget.
#[test]
fn retry_and_gate_settings_and_sigma_inputs_are_checked_by_name() {
    for (name, value, needle) in [
        ("retry.dist", 150.0, "retry.dist = 150 m: must be finite and ≥ fas = 200 m"),
        ("retry.tof", 0.0, "retry.tof"),
        ("retry.dv_max", f64::NAN, "retry.dv_max"),
        ("dock.gate", -1.0, "dock.gate"),
        ("dock.sigmas", 0.0, "dock.sigmas"),
        ("dock.tol_att", 0.0, "dock.tol_att"),
    ] {
        let mut g = guidance();
        g.set(name, value);
        let m = init_error(&mut g);
        assert!(m.contains(needle), "{name}: {m}");
    }
    let mut g = guidance();
    g.set_int("retry.max", -1);
    assert!(init_error(&mut g).contains("retry.max = -1"));
    // A negative 1σ on the vision source is refused with its input's name.
    let mut g = guidance();
    g.set_int("nav.source", 1).set_str("phase.sequence", "8").set("vis.sigma_xdot[2]", -1e-3);
    let m = init_error(&mut g);
    assert!(m.contains("input vis.sigma_xdot[2] = -0.001: must be finite and ≥ 0"), "{m}");
    let mut g = guidance();
    g.set_str("phase.sequence", "8").set("retry.dv_max", 0.7);
    g.init().unwrap();
    assert_eq!((g.int("retry.count"), g.get("retry.dv_left"), g.bool("retry.exhausted")), (0, 0.7, false));
}

/// Thrust calibration (readme §Thrust calibration): while planning on the vision estimate the output `u.a` is the
/// wanted acceleration over 1 + `vis.thrust_scale`, so an actuator that executes (1 + k) `u.a` delivers it; on the
/// radiometric estimate the scale is not applied; beyond `thrust.scale_max` the correction is clipped and, with
/// the monitor armed, check 8 fires a CAM; a non-finite scale discards the step naming it.
#[test]
fn the_commanded_acceleration_is_corrected_by_the_vision_thrust_scale() {
    // The closing from 210 m on R-bar at rest (solved on the estimate): some thrust is always commanded against
    // the relative gravity. `kos` 0 keeps the safety monitor disarmed.
    let run = |source: i32, k: f64, kos: Option<f64>| {
        let mut g = Sim::<GuidanceModel>::default();
        g.set_int("nav.source", source).set_str("phase.sequence", "2").set("tof.phase2", 600.0);
        g.set_vec("vis.x", &[0.0, 0.0, -210.0]).set_vec("rad.x", &[0.0, 0.0, -210.0]);
        g.set_bool("vis.valid", true).set_bool("rad.valid", true);
        if let Some(kos) = kos {
            g.set("monitor.kos", kos);
        }
        g.init().unwrap();
        g.set("vis.thrust_scale", k);
        g.step(1.0).map(|_| (g.get_vec::<3>("u.a"), g.int("phase"), g.int("monitor.check")))
    };
    let (plain, phase, _) = run(1, 0.0, None).unwrap();
    assert!(plain.iter().any(|a| *a != 0.0) && phase == 2, "u.a {plain:?}, phase {phase}");
    let (scaled, _, check) = run(1, 0.3, None).unwrap();
    assert_eq!(check, 0, "a 30 % scale is a calibration");
    for i in 0..3 {
        assert!((scaled[i] * 1.3 - plain[i]).abs() <= 1e-12 * plain[i].abs(), "{scaled:?} vs {plain:?}");
    }
    assert_eq!(run(2, 0.3, None).unwrap(), run(2, 0.0, None).unwrap(), "the radiometric source is not scaled");
    // Thrust all but stopped (the filter tracking dead thrusters, k → −1): armed, check 8 fires the CAM (phase 5);
    // disarmed, the correction is clipped at −0.5 and the command is not blown up.
    assert_eq!(run(1, -0.9, None).map(|r| (r.1, r.2)).unwrap(), (5, 8));
    let (free, _, _) = run(1, 0.0, Some(0.0)).unwrap();
    let (clipped, _, _) = run(1, -0.9, Some(0.0)).unwrap();
    for i in 0..3 {
        assert!((clipped[i] * 0.5 - free[i]).abs() <= 1e-12 * free[i].abs(), "{clipped:?} vs {free:?}");
    }
    match run(1, f64::NAN, None) {
        Err(FmuError::Discard(m)) => assert!(m.contains("vis.thrust_scale"), "{m}"),
        other => panic!("expected a discard, got {other:?}"),
    }
    for bad in [0.0, 1.0] {
        let mut g = guidance();
        g.set("thrust.scale_max", bad);
        assert!(init_error(&mut g).contains(&format!("thrust.scale_max = {bad}")));
    }
}
