//! Cross-check with an independent importer: the `fmi` crate 0.8 (jondo2010/rust-fmi) loads the
//! same CislunarDynamics FMU, runs the same steps, and must give bit-identical outputs to the
//! harness importer.
//!
//! Known `fmi` 0.8 pitfalls avoided here (docs/dependencies.md §Second importer): only the
//! `Common` and `CoSimulation` traits are imported (with `traits::FmiInstance` in scope too the
//! calls are ambiguous), and the `Fmi2Import` (owner of the unzipped directory) lives longer
//! than its instance.

use std::path::{Path, PathBuf};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::traits::FmiImport as _;

const STEP: f64 = 60.0;
const N_STEPS: usize = 10;
const OUTPUTS: &[&str] = &["rel.range", "target.r[1]", "chaser.v[3]"];
const INPUT: &str = "chaser.u.a[2]";
const INPUT_VALUE: f64 = -3e-4;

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

/// Runs with the `fmi` crate; returns the outputs after the last step.
fn run_with_fmi_crate(path: &PathBuf) -> Vec<f64> {
    let import: Fmi2Import = fmi::import::from_path(path).expect("fmi 0.8: import");
    let md = import.model_description();
    let vr =
        |name: &str| md.model_variable_by_name(name).unwrap_or_else(|e| panic!("fmi 0.8: {name}: {e}")).value_reference;
    let outs: Vec<u32> = OUTPUTS.iter().map(|n| vr(n)).collect();
    let input = vr(INPUT);
    {
        let mut inst = import.instantiate_cs("fmi-crate", false, true).expect("fmi 0.8: instantiate_cs");
        inst.setup_experiment(None, 0.0, Some(3600.0)).expect("setup_experiment");
        inst.enter_initialization_mode().expect("enter_initialization_mode");
        inst.exit_initialization_mode().expect("exit_initialization_mode");
        for k in 0..N_STEPS {
            inst.set_real(&[input], &[INPUT_VALUE]).expect("set_real");
            inst.do_step(k as f64 * STEP, STEP, true).expect("do_step");
        }
        let mut y = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut y).expect("get_real");
        inst.terminate().expect("terminate");
        y
        // `inst` is dropped here, before `import`.
    }
}

/// The same run with the harness importer.
fn run_with_harness(path: &Path) -> Vec<f64> {
    let fmu = harness::fmi::Fmu::load(path).unwrap();
    let outs = fmu.vrs(OUTPUTS).unwrap();
    let input = fmu.vr(INPUT).unwrap();
    let mut inst = fmu.instantiate("harness", true).unwrap();
    inst.setup_experiment(None, 0.0, Some(3600.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    for k in 0..N_STEPS {
        inst.set_real(&[input], &[INPUT_VALUE]).unwrap();
        inst.do_step(k as f64 * STEP, STEP, true).unwrap();
    }
    let y = inst.get_real(&outs).unwrap();
    inst.terminate().unwrap();
    y
}

#[test]
fn fmi_crate_and_harness_importer_agree_bit_for_bit() {
    let path = fmu_path();
    let ours = run_with_harness(&path);
    let theirs = run_with_fmi_crate(&path);
    for ((name, a), b) in OUTPUTS.iter().zip(&ours).zip(&theirs) {
        assert!(a.is_finite(), "{name} = {a}");
        assert_eq!(a.to_bits(), b.to_bits(), "{name}: harness {a:e} vs fmi crate {b:e}");
    }
}

#[test]
fn fmi_crate_reads_the_same_value_references() {
    let path = fmu_path();
    let import: Fmi2Import = fmi::import::from_path(&path).expect("fmi 0.8: import");
    let ours = harness::fmi::Fmu::load(&path).unwrap();
    let md = import.model_description();
    assert_eq!(md.guid, ours.model_description().guid);
    for v in &ours.model_description().variables {
        let theirs = md.model_variable_by_name(&v.name).unwrap_or_else(|e| panic!("fmi 0.8: {}: {e}", v.name));
        assert_eq!(theirs.value_reference, v.value_reference, "{}", v.name);
    }
}
