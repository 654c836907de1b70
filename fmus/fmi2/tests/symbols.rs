//! `export_fmi2_cs!` in a crate: the 34 C symbols exist with the FMI 2.0 signatures and behave; instances run
//! in parallel threads (no global state).

mod common;

use std::ffi::{c_char, CStr, CString};

use common::*;
use fmi2::ffi::*;

fmi2::export_fmi2_cs!(common::Toy);

type C = Fmi2Component;
type Vr = *const Fmi2ValueReference;
type St = Fmi2Status;

/// Taking each symbol as a fn pointer of the header's type proves name and signature at compile time.
#[test]
fn all_34_functions_are_exported_with_header_signatures() {
    let fns: [(&str, usize); 34] = [
        ("fmi2GetTypesPlatform", fmi2GetTypesPlatform as extern "C" fn() -> *const c_char as usize),
        ("fmi2GetVersion", fmi2GetVersion as extern "C" fn() -> *const c_char as usize),
        (
            "fmi2SetDebugLogging",
            fmi2SetDebugLogging as unsafe extern "C" fn(C, Fmi2Boolean, usize, *const Fmi2String) -> St as usize,
        ),
        (
            "fmi2Instantiate",
            fmi2Instantiate
                as unsafe extern "C" fn(
                    Fmi2String,
                    Fmi2Type,
                    Fmi2String,
                    Fmi2String,
                    *const Fmi2CallbackFunctions,
                    Fmi2Boolean,
                    Fmi2Boolean,
                ) -> C as usize,
        ),
        ("fmi2FreeInstance", fmi2FreeInstance as unsafe extern "C" fn(C) as usize),
        (
            "fmi2SetupExperiment",
            fmi2SetupExperiment as unsafe extern "C" fn(C, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> St as usize,
        ),
        ("fmi2EnterInitializationMode", fmi2EnterInitializationMode as unsafe extern "C" fn(C) -> St as usize),
        ("fmi2ExitInitializationMode", fmi2ExitInitializationMode as unsafe extern "C" fn(C) -> St as usize),
        ("fmi2Terminate", fmi2Terminate as unsafe extern "C" fn(C) -> St as usize),
        ("fmi2Reset", fmi2Reset as unsafe extern "C" fn(C) -> St as usize),
        ("fmi2GetReal", fmi2GetReal as unsafe extern "C" fn(C, Vr, usize, *mut f64) -> St as usize),
        ("fmi2GetInteger", fmi2GetInteger as unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Integer) -> St as usize),
        ("fmi2GetBoolean", fmi2GetBoolean as unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Boolean) -> St as usize),
        ("fmi2GetString", fmi2GetString as unsafe extern "C" fn(C, Vr, usize, *mut Fmi2String) -> St as usize),
        ("fmi2SetReal", fmi2SetReal as unsafe extern "C" fn(C, Vr, usize, *const f64) -> St as usize),
        ("fmi2SetInteger", fmi2SetInteger as unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer) -> St as usize),
        ("fmi2SetBoolean", fmi2SetBoolean as unsafe extern "C" fn(C, Vr, usize, *const Fmi2Boolean) -> St as usize),
        ("fmi2SetString", fmi2SetString as unsafe extern "C" fn(C, Vr, usize, *const Fmi2String) -> St as usize),
        ("fmi2GetFMUstate", fmi2GetFMUstate as unsafe extern "C" fn(C, *mut Fmi2FmuState) -> St as usize),
        ("fmi2SetFMUstate", fmi2SetFMUstate as unsafe extern "C" fn(C, Fmi2FmuState) -> St as usize),
        ("fmi2FreeFMUstate", fmi2FreeFMUstate as unsafe extern "C" fn(C, *mut Fmi2FmuState) -> St as usize),
        (
            "fmi2SerializedFMUstateSize",
            fmi2SerializedFMUstateSize as unsafe extern "C" fn(C, Fmi2FmuState, *mut usize) -> St as usize,
        ),
        (
            "fmi2SerializeFMUstate",
            fmi2SerializeFMUstate as unsafe extern "C" fn(C, Fmi2FmuState, *mut Fmi2Byte, usize) -> St as usize,
        ),
        (
            "fmi2DeSerializeFMUstate",
            fmi2DeSerializeFMUstate as unsafe extern "C" fn(C, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> St
                as usize,
        ),
        (
            "fmi2GetDirectionalDerivative",
            fmi2GetDirectionalDerivative as unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> St
                as usize,
        ),
        (
            "fmi2SetRealInputDerivatives",
            fmi2SetRealInputDerivatives as unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer, *const f64) -> St
                as usize,
        ),
        (
            "fmi2GetRealOutputDerivatives",
            fmi2GetRealOutputDerivatives as unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer, *mut f64) -> St
                as usize,
        ),
        ("fmi2DoStep", fmi2DoStep as unsafe extern "C" fn(C, f64, f64, Fmi2Boolean) -> St as usize),
        ("fmi2CancelStep", fmi2CancelStep as unsafe extern "C" fn(C) -> St as usize),
        ("fmi2GetStatus", fmi2GetStatus as unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Status) -> St as usize),
        ("fmi2GetRealStatus", fmi2GetRealStatus as unsafe extern "C" fn(C, Fmi2StatusKind, *mut f64) -> St as usize),
        (
            "fmi2GetIntegerStatus",
            fmi2GetIntegerStatus as unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Integer) -> St as usize,
        ),
        (
            "fmi2GetBooleanStatus",
            fmi2GetBooleanStatus as unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Boolean) -> St as usize,
        ),
        (
            "fmi2GetStringStatus",
            fmi2GetStringStatus as unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2String) -> St as usize,
        ),
    ];
    let mut names: Vec<_> = fns.iter().map(|f| f.0).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), 34);
    assert!(fns.iter().all(|f| f.1 != 0));
}

#[test]
fn platform_version_and_model_description() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
    assert_eq!(model_description_xml(), fmi2::model_description::<Toy>());
}

/// Run one instance through the C symbols; returns x after `n` steps with input `u`.
fn run_c(name: &str, u: f64, n: usize) -> (f64, Vec<LogMsg>) {
    let logs = Logs::new();
    let cb = logs.callbacks();
    let v = vr();
    let name = CString::new(name).unwrap();
    let guid = guid_c();
    let uri = c"file:///tmp/toy/resources";
    let mut x = 0.0;
    unsafe {
        let c = fmi2Instantiate(name.as_ptr(), FMI2_COSIMULATION, guid.as_ptr(), uri.as_ptr(), &cb, 0, 1);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 1, n as f64 * 0.01), OK);
        let vrs = [v.u.vr().0];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 1, &u), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        for i in 0..n {
            let tc = i as f64 * 0.01;
            assert_eq!(fmi2DoStep(c, tc, (i + 1) as f64 * 0.01 - tc, 1), OK);
        }
        let xv = [v.x.vr().0];
        assert_eq!(fmi2GetReal(c, xv.as_ptr(), 1, &mut x), OK);
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), OK);
        let mut buf = vec![0 as Fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, st, buf.as_mut_ptr(), size), OK);
        let mut st2: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, buf.as_ptr(), size, &mut st2), OK);
        assert_eq!(fmi2SetFMUstate(c, st2), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut st2), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), ERROR, "tc mismatch after restore");
        assert_eq!(fmi2CancelStep(c), ERROR);
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
    }
    (x, logs.take())
}

#[test]
fn extern_functions_drive_an_instance() {
    let (x, logs) = run_c("c-api", 2.0, 100);
    let mut want = 1.0;
    for i in 0..100 {
        let tc = i as f64 * 0.01;
        want = exact(want, 1.0, 2.0, (i + 1) as f64 * 0.01 - tc);
    }
    assert_eq!(x.to_bits(), want.to_bits());
    assert!(logs.iter().all(|m| m.instance == "c-api" && m.format == "%s"));
    assert!(logs.iter().any(|m| m.message.contains("fmi2CancelStep")));
}

#[test]
fn parallel_instances_in_threads_are_independent() {
    let n = 2000;
    let seq: Vec<f64> = (0..4).map(|k| run_c(&format!("seq{k}"), k as f64, n).0).collect();
    let handles: Vec<_> = (0..4).map(|k| std::thread::spawn(move || run_c(&format!("thr{k}"), k as f64, n))).collect();
    for (k, h) in handles.into_iter().enumerate() {
        let (x, logs) = h.join().unwrap();
        assert_eq!(x.to_bits(), seq[k].to_bits(), "thread {k}");
        assert!(logs.iter().all(|m| m.instance == format!("thr{k}")), "logs routed to their own instance");
    }
}
