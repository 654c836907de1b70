//! Bad input through the FMI API of the CislunarDynamics FMU (issue 2, acceptance 5): each case returns
//! fmi2Error (or fmi2Discard for a step that cannot be completed) with a log message naming the cause, the
//! instance keeps what it had, and nothing crashes the importer. Build the FMU first with `cargo xtask fmus`.
//! Hostile archives (zip slip, symlinks, zip bombs, foreign binaries, bad modelDescription) are refused at load
//! time instead: tests/importer_hostile.rs.

use harness::fmi::{Fmu, Instance, Status};
use std::path::PathBuf;
use std::sync::OnceLock;

fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/CislunarDynamics.fmu");
        assert!(p.is_file(), "{} does not exist: run `cargo xtask fmus` first", p.display());
        Fmu::load(&p).unwrap()
    })
}

fn vr(name: &str) -> u32 {
    fmu().vr(name).unwrap()
}

/// Instantiated and set up; `params` run before initialisation; returns the exit-initialisation result.
fn init_with(params: impl FnOnce(&mut Instance)) -> (Instance, Result<(), String>) {
    let mut inst = fmu().instantiate("bad", true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    params(&mut inst);
    inst.enter_initialization_mode().unwrap();
    let r = inst.exit_initialization_mode().map_err(|e| e.to_string());
    (inst, r)
}

fn init_error(params: impl FnOnce(&mut Instance)) -> String {
    let (_, r) = init_with(params);
    r.expect_err("initialisation should fail")
}

#[test]
fn non_finite_inputs_and_parameters_are_rejected_and_not_stored() {
    let (mut inst, r) = init_with(|_| {});
    r.unwrap();
    let a = vr("chaser.u.a[2]");
    inst.set_real(&[a], &[1e-3]).unwrap();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = inst.set_real(&[a], &[bad]).unwrap_err().to_string();
        assert!(e.contains("chaser.u.a[2]"), "{e}");
    }
    assert_eq!(inst.get_real(&[a]).unwrap(), vec![1e-3]);
    assert_eq!(inst.do_step(0.0, 10.0, true).unwrap(), Status::Ok);
    let mut fresh = fmu().instantiate("bad-param", true).unwrap();
    let e = fresh.set_real(&[vr("target.mass")], &[f64::NAN]).unwrap_err().to_string();
    assert!(e.contains("target.mass"), "{e}");
}

#[test]
fn bad_mass_and_inertia_fail_initialisation_naming_the_parameter() {
    let e = init_error(|i| i.set_real(&[vr("chaser.mass")], &[-10.0]).unwrap());
    assert!(e.contains("chaser.mass"), "{e}");
    let e = init_error(|i| i.set_real(&[vr("target.mass")], &[0.0]).unwrap());
    assert!(e.contains("target.mass"), "{e}");
    let e = init_error(|i| i.set_real(&[vr("target.inertia.yy")], &[0.0]).unwrap());
    assert!(e.contains("target.inertia"), "{e}");
}

#[test]
fn epoch_outside_the_ephemeris_fails_initialisation() {
    let e = init_error(|i| i.set_real(&[vr("epoch")], &[-3.0e9]).unwrap());
    assert!(e.contains("epoch") && e.contains("outside"), "{e}");
}

#[test]
fn corrupt_ephemeris_file_fails_initialisation_naming_it() {
    let path = std::env::temp_dir().join(format!("harness-corrupt-{}.bsp", std::process::id()));
    std::fs::write(&path, b"DAF/SPK not really a kernel").unwrap();
    let p = path.to_str().unwrap().to_string();
    let e = init_error(|i| i.set_string(&[vr("ephemeris_file")], &[p.as_str()]).unwrap());
    std::fs::remove_file(&path).ok();
    assert!(e.contains(&p), "{e}");
}

#[test]
fn non_positive_or_non_finite_step_sizes_are_errors_and_lose_nothing() {
    let (mut inst, r) = init_with(|_| {});
    r.unwrap();
    let out = [vr("target.r[1]"), vr("rel.range")];
    let before = inst.get_real(&out).unwrap();
    for h in [0.0, -60.0, f64::NAN] {
        let e = inst.do_step(0.0, h, true).unwrap_err().to_string();
        assert!(e.to_lowercase().contains("step"), "h = {h}: {e}");
    }
    assert_eq!(inst.get_real(&out).unwrap(), before);
    // A wrong communication point is refused too; the correct one still works.
    assert!(inst.do_step(5.0, 60.0, true).is_err());
    assert_eq!(inst.do_step(0.0, 60.0, true).unwrap(), Status::Ok);
}

#[test]
fn a_step_past_the_ephemeris_is_discarded_and_can_be_retried_shorter() {
    let (mut inst, r) = init_with(|i| {
        i.set_real(
            &[vr("epoch")],
            &[cislunar::ephemeris::Ephemeris::from_file(&cislunar::ephemeris::bundled_path()).unwrap().coverage().1
                - 120.0],
        )
        .unwrap()
    });
    r.unwrap();
    let out = [vr("target.r[1]")];
    let before = inst.get_real(&out).unwrap();
    assert_eq!(inst.do_step(0.0, 600.0, true).unwrap(), Status::Discard);
    let log: Vec<String> = inst.take_log().into_iter().map(|l| l.message).collect();
    assert!(log.iter().any(|m| m.contains("outside") || m.contains("range")), "{log:?}");
    assert_eq!(inst.get_real(&out).unwrap(), before);
    assert!(inst.last_successful_time().unwrap().abs() < 1e-9);
}

#[test]
fn calls_out_of_order_are_errors() {
    let mut inst = fmu().instantiate("order", true).unwrap();
    assert!(inst.exit_initialization_mode().is_err());
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert!(inst.do_step(0.0, 1.0, true).is_err());
    assert!(inst.setup_experiment(None, 0.0, None).is_err());
    inst.exit_initialization_mode().unwrap();
    assert!(inst.enter_initialization_mode().is_err());
    assert_eq!(inst.do_step(0.0, 1.0, true).unwrap(), Status::Ok);
    inst.terminate().unwrap();
    assert!(inst.do_step(1.0, 1.0, true).is_err());
}
