//! Drives the CislunarDynamics FMU (interface: fmus/dynamics/readme.md) through the harness
//! importer. Build the FMU first with `cargo xtask fmus`; `HARNESS_DYNAMICS_FMU=<path>`
//! points the tests at another build of it.

use std::path::PathBuf;
use std::sync::OnceLock;

use harness::fmi::{Causality, Fmu, Instance, Status, VarType};

const STEP: f64 = 60.0;
const N_STEPS: usize = 10;

fn fmu_path() -> PathBuf {
    if let Some(p) = std::env::var_os("HARNESS_DYNAMICS_FMU") {
        return PathBuf::from(p);
    }
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/CislunarDynamics.fmu");
    if !p.is_file() {
        panic!("{} does not exist: run `cargo xtask fmus` first", p.display());
    }
    p
}

/// One loaded FMU shared by the tests (an `Fmu` is `Sync`).
fn fmu() -> &'static Fmu {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    FMU.get_or_init(|| Fmu::load(&fmu_path()).unwrap_or_else(|e| panic!("loading the dynamics FMU: {e}")))
}

/// Instantiated, set up for [0, 3600] s and initialized with default parameters.
fn initialized(name: &str) -> Instance {
    let mut inst = fmu().instantiate(name, true).unwrap();
    inst.setup_experiment(None, 0.0, Some(3600.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Value references of all Real outputs.
fn real_outputs(fmu: &Fmu) -> Vec<u32> {
    let md = fmu.model_description();
    let vrs: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    assert!(!vrs.is_empty(), "the FMU has no Real outputs");
    vrs
}

/// Steps `n` times from `t0`, applying a small chaser acceleration, and returns the bit
/// patterns of all Real outputs after each step.
fn run_steps(inst: &mut Instance, t0: f64, n: usize) -> Vec<Vec<u64>> {
    let outs = real_outputs(fmu());
    let ua = fmu().vrs(&["chaser.u.a[1]", "chaser.u.a[2]", "chaser.u.a[3]"]).unwrap();
    let mut rows = Vec::with_capacity(n);
    for k in 0..n {
        let t = t0 + k as f64 * STEP;
        inst.set_real(&ua, &[1e-4, -2e-4, 5e-5]).unwrap();
        assert_eq!(inst.do_step(t, STEP, true).unwrap(), Status::Ok);
        let y = inst.get_real(&outs).unwrap();
        rows.push(y.iter().map(|v| v.to_bits()).collect());
    }
    rows
}

#[test]
fn load_describes_the_fmu() {
    let fmu = fmu();
    let md = fmu.model_description();
    assert_eq!(md.model_identifier, "CislunarDynamics");
    assert!(md.can_get_and_set_fmu_state && md.can_serialize_fmu_state);
    assert!(!md.can_be_instantiated_only_once_per_process);
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
    assert!(fmu.resource_uri().starts_with("file:///"), "{}", fmu.resource_uri());
    assert!(fmu.resource_uri().ends_with("/resources"), "{}", fmu.resource_uri());
    for name in ["target.r[1]", "chaser.u.a[1]", "rel.range", "model", "epoch", "ephemeris_file"] {
        fmu.vr(name).unwrap_or_else(|e| panic!("{e}"));
    }
    assert_eq!(fmu.variable("model").unwrap().ty, VarType::Integer);
    assert_eq!(fmu.variable("ephemeris_file").unwrap().ty, VarType::String);
    assert_eq!(fmu.variable("rel.range").unwrap().causality, Causality::Output);
    assert_eq!(fmu.variable("chaser.u.a[1]").unwrap().causality, Causality::Input);
    let e = fmu.vr("no.such.variable").unwrap_err();
    assert!(e.to_string().contains("no.such.variable"), "{e}");
}

#[test]
fn initialize_and_step() {
    let fmu = fmu();
    let mut inst = initialized("step");
    let range = fmu.vr("rel.range").unwrap();
    let r0 = inst.get_real(&[range]).unwrap()[0];
    assert!((r0 - 1000.0).abs() < 1e-3, "initial rel.range = {r0} m, expected 1000 m (chaser 1 km on -V-bar)");
    let model = inst.get_integer(&[fmu.vr("model").unwrap()]).unwrap()[0];
    assert_eq!(model, 3);
    let eph = inst.get_string(&[fmu.vr("ephemeris_file").unwrap()]).unwrap();
    assert_eq!(eph, vec![String::new()]);

    let outs = real_outputs(fmu);
    for k in 0..N_STEPS {
        let status = inst.do_step(k as f64 * STEP, STEP, true).unwrap();
        assert_eq!(status, Status::Ok);
        let y = inst.get_real(&outs).unwrap();
        for (vr, v) in outs.iter().zip(&y) {
            assert!(v.is_finite(), "output vr {vr} = {v} after step {k}");
        }
    }
    let r = inst.get_real(&[range]).unwrap()[0];
    assert!(r > 0.0 && r < 1.0e5, "rel.range after {} s = {r} m", N_STEPS as f64 * STEP);
    inst.terminate().unwrap();
    // Log records (if any) are plain formatted strings.
    for rec in inst.take_log() {
        assert!(!rec.message.contains("%s"), "unformatted log message: {rec}");
    }
}

#[test]
fn wrong_guid_is_rejected() {
    let e = fmu().instantiate_with_guid("bad-guid", "{00000000-0000-0000-0000-000000000000}").unwrap_err();
    assert_eq!(e.call, "fmi2Instantiate");
}

#[test]
fn do_step_before_initialization_fails_with_the_fmu_log() {
    let mut inst = fmu().instantiate("early", true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let e = inst.do_step(0.0, STEP, true).unwrap_err();
    assert_eq!(e.call, "fmi2DoStep");
    assert!(matches!(e.status, Some(Status::Error)), "{e}");
    let log = inst.take_log();
    assert!(!log.is_empty(), "the FMU logged nothing for an illegal fmi2DoStep");
    let last = log.last().unwrap();
    assert!(e.message.contains(&last.message), "error `{e}` lacks the FMU's log message `{}`", last.message);
    // After fmi2Error only reset/free (and debugging gets) are legal; reset, then run normally.
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, STEP, true).unwrap();
}

#[test]
fn unknown_value_reference_is_an_error() {
    let mut inst = initialized("unknown-vr");
    let e = inst.get_real(&[987_654_321]).unwrap_err();
    assert_eq!(e.call, "fmi2GetReal");
    let e = inst.set_real(&[987_654_321], &[1.0]).unwrap_err();
    assert_eq!(e.call, "fmi2SetReal");
    // A length mismatch is caught before the FMU is called.
    let ua = fmu().vr("chaser.u.a[1]").unwrap();
    assert!(inst.set_real(&[ua], &[1.0, 2.0]).is_err());
}

#[test]
fn nan_input_is_rejected_and_the_next_step_works() {
    let fmu = fmu();
    let mut inst = initialized("nan");
    let ua = fmu.vr("chaser.u.a[1]").unwrap();
    let e = inst.set_real(&[ua], &[f64::NAN]).unwrap_err();
    assert_eq!(e.call, "fmi2SetReal");
    assert_eq!(inst.do_step(0.0, STEP, true).unwrap(), Status::Ok);
    let y = inst.get_real(&real_outputs(fmu)).unwrap();
    assert!(y.iter().all(|v| v.is_finite()), "outputs after a rejected NaN input: {y:?}");
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    let mut inst = initialized("state");
    run_steps(&mut inst, 0.0, 2);
    let t1 = 2.0 * STEP;
    let s = inst.get_fmu_state().unwrap();
    let reference = run_steps(&mut inst, t1, 3);

    // Restore in the same instance.
    inst.set_fmu_state(&s).unwrap();
    assert_eq!(run_steps(&mut inst, t1, 3), reference, "re-stepping after fmi2SetFMUstate differs");

    // Serialize, deserialize into a fresh instance, restore there.
    let bytes = inst.serialize_fmu_state(&s).unwrap();
    assert!(!bytes.is_empty());
    let mut other = fmu().instantiate("state-copy", true).unwrap();
    let s2 = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&s2).unwrap();
    assert_eq!(run_steps(&mut other, t1, 3), reference, "re-stepping a deserialized state differs");
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(other.serialize_fmu_state(&s2).unwrap(), bytes);

    // A state handle only works with the instance that made it.
    assert!(other.set_fmu_state(&s).is_err());
    // Overwrite in place, free explicitly; freed handles are refused.
    let mut s = s;
    inst.update_fmu_state(&mut s).unwrap();
    inst.free_fmu_state(s).unwrap();
    other.free_fmu_state(s2).unwrap();
    let s3 = inst.get_fmu_state().unwrap(); // left for Drop to free
    let _ = s3;
}

#[test]
fn two_instances_in_two_threads_match_a_sequential_run() {
    let sequential = run_steps(&mut initialized("seq"), 0.0, N_STEPS);
    // One instance made in this thread and moved (Send), one made in the worker (Fmu: Sync).
    let moved = initialized("moved");
    let (a, b) = std::thread::scope(|scope| {
        let ha = scope.spawn(move || {
            let mut inst = moved;
            run_steps(&mut inst, 0.0, N_STEPS)
        });
        let hb = scope.spawn(|| run_steps(&mut initialized("made-in-thread"), 0.0, N_STEPS));
        (ha.join().unwrap(), hb.join().unwrap())
    });
    assert_eq!(a, sequential, "thread A differs from the sequential run");
    assert_eq!(b, sequential, "thread B differs from the sequential run");
}

#[test]
fn missing_ephemeris_file_fails_initialization_naming_the_file() {
    let fmu = fmu();
    let missing = "/nonexistent/dir/de999_missing.bsp";
    let mut inst = fmu.instantiate("no-ephemeris", true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_string(&[fmu.vr("ephemeris_file").unwrap()], &[missing]).unwrap();
    inst.enter_initialization_mode().unwrap();
    let e = inst.exit_initialization_mode().unwrap_err();
    assert_eq!(e.call, "fmi2ExitInitializationMode");
    assert!(e.message.contains("de999_missing.bsp"), "error does not name the file: {e}");
}

#[test]
fn instances_outlive_their_fmu_handle() {
    // The unzipped directory and the library stay alive until the last instance is gone.
    let fmu = Fmu::load(&fmu_path()).unwrap();
    let dir = fmu.unzip_dir().to_path_buf();
    let mut inst = fmu.instantiate("orphan", false).unwrap();
    drop(fmu);
    assert!(dir.is_dir());
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, STEP, true).unwrap();
    drop(inst);
    assert!(!dir.exists(), "{} was not removed", dir.display());
}
