//! State machine, Get/Set rules, stepping, Discard/Error handling, logging, instantiate checks, status queries,
//! driven through the generic `fmi2::export` functions.

mod common;

use std::ffi::CString;

use common::*;
use fmi2::export as e;
use fmi2::ffi::*;
use fmi2::{Mode, ValueRef};

#[test]
fn full_run_with_fmpy_jittered_steps_matches_the_analytic_solution() {
    let f = Fmu::new("toy");
    let v = vr();
    f.init(Some(1.0));
    assert_eq!(f.real(v.x), 1.0);
    assert_eq!(f.set_reals(&[v.u], &[2.0]), OK);
    let (k, u) = (1.0, 2.0);
    let mut x = 1.0;
    for n in 0..10 {
        // fmpy: next = start + (n+1)*interval; h = next - time
        let tc = n as f64 * 0.1;
        let h = (n + 1) as f64 * 0.1 - tc;
        assert_eq!(f.step(tc, h), OK, "{}", f.logs.text());
        x = exact(x, k, u, h);
    }
    assert!((f.real(v.x) - x).abs() < 1e-12);
    assert!((f.real(v.y) - (x + 0.5 * 2.0)).abs() < 1e-12);
    let (_, r) = f.get_reals(&v.r);
    assert!((r[2] - 3.0 * x).abs() < 1e-12);
    assert_eq!(f.get_int(v.steps), (OK, 10));
    assert_eq!(f.get_bool(v.positive), (OK, FMI2_TRUE));
    assert!((f.real(v.time) - 1.0).abs() < 1e-12);
    let mut t = 0.0;
    assert_eq!(unsafe { e::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) }, OK);
    assert!((t - 1.0).abs() < 1e-12);
    assert_eq!(f.terminate(), OK);
    assert_eq!(f.mode(), Mode::Terminated);
    assert!((f.real(v.x) - x).abs() < 1e-12, "Get* legal in terminated");
}

#[test]
fn initialization_mode_outputs_are_computed_lazily_after_changes() {
    let f = Fmu::new("toy");
    let v = vr();
    // Get in instantiated is illegal
    let (s, _) = f.get_reals(&[v.x]);
    assert_eq!(s, ERROR);
    assert!(f.logs.text().contains("fmi2GetReal") && f.logs.text().contains("instantiated"), "{}", f.logs.text());
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.real(v.x), 1.0);
    assert_eq!(f.real(v.x_init), 1.0);
    assert_eq!(f.set_reals(&[v.x0], &[3.0]), OK);
    assert_eq!(f.real(v.x), 3.0, "recomputed after x0 changed");
    assert_eq!(f.real(v.x_init), 3.0);
    assert_eq!(f.real(v.k), 1.0);
    assert_eq!(f.exit(), OK);
    assert_eq!(f.real(v.x), 3.0);
    assert_eq!(f.mode(), Mode::StepComplete);
}

#[test]
fn settability_follows_the_state() {
    let f = Fmu::new("toy");
    let v = vr();
    // instantiated: parameters and inputs
    assert_eq!(f.set_reals(&[v.u, v.k, v.g], &[1.0, 2.0, 0.25]), OK);
    assert_eq!(f.set_int(v.n, 4), OK);
    assert_eq!(f.set_reals(&[v.x], &[5.0]), ERROR, "output not settable");
    assert!(f.logs.text().contains("\"x\""), "{}", f.logs.text());
    assert_eq!(f.set_reals(&[v.x_init], &[5.0]), ERROR, "calculatedParameter not settable");
    assert_eq!(f.set_reals(&[v.time], &[5.0]), ERROR, "independent not settable");
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    // initialization mode: parameters and inputs again
    assert_eq!(f.set_reals(&[v.u, v.k], &[1.5, 2.5]), OK);
    assert_eq!(f.set_string(v.label, "init"), OK);
    assert_eq!(f.set_reals(&[v.x], &[5.0]), ERROR);
    assert_eq!(f.exit(), OK);
    // stepComplete: inputs and tunable parameters only
    f.logs.clear();
    assert_eq!(f.set_reals(&[v.u], &[0.5]), OK);
    assert_eq!(f.set_reals(&[v.g], &[0.75]), OK, "tunable");
    assert_eq!(f.set_reals(&[v.k], &[3.0]), ERROR, "fixed after init");
    let log = f.logs.text();
    assert!(log.contains("\"k\"") && log.contains("stepComplete") && log.contains("fixed"), "{log}");
    assert_eq!(f.set_string(v.label, "late"), ERROR);
    assert_eq!(f.set_bool(v.enabled, false), ERROR);
    assert_eq!(f.real(v.k), 2.5, "rejected value not stored");
    assert_eq!(f.real(v.g), 0.75);
    assert_eq!(f.step(0.0, 0.1), OK);
    assert!((f.real(v.y) - (f.real(v.x) + 0.75 * 0.5)).abs() < 1e-15);
    assert_eq!(f.terminate(), OK);
    assert_eq!(f.set_reals(&[v.u], &[0.5]), ERROR, "nothing settable in terminated");
}

#[test]
fn set_rejects_bad_vr_wrong_type_and_non_finite_values_and_stores_nothing() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_reals(&[9999u32], &[1.0]), ERROR);
    assert!(f.logs.text().contains("9999"), "{}", f.logs.text());
    assert_eq!(f.set_reals(&[v.fail_mode.vr()], &[1.0]), ERROR);
    assert!(f.logs.text().contains("\"failMode\"") && f.logs.text().contains("Integer"), "{}", f.logs.text());
    assert_eq!(f.set_int(v.k, 1), ERROR);
    assert_eq!(f.set_bool(v.u, true), ERROR);
    assert_eq!(f.set_string(v.k, "1"), ERROR);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        f.logs.clear();
        assert_eq!(f.set_reals(&[v.u], &[bad]), ERROR);
        let log = f.logs.text();
        assert!(log.contains("\"u\"") && log.contains(&format!("{bad}")), "{log}");
    }
    // all-or-nothing: the good first element is not stored either
    assert_eq!(f.set_reals(&[v.k, v.u], &[7.0, f64::NAN]), ERROR);
    assert_eq!(f.set_reals(&[v.k.vr(), ValueRef(9999)], &[7.0, 1.0]), ERROR);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.real(v.k), 1.0);
    assert_eq!(f.real(v.u), 0.0);
    let (s, _) = f.get_reals(&[v.x.vr(), ValueRef(4242)]);
    assert_eq!(s, ERROR);
    assert!(f.logs.text().contains("4242"));
    assert_eq!(f.get_int(v.k).0, ERROR);
    assert_eq!(f.get_bool(v.k).0, ERROR);
    assert_eq!(f.get_string(v.k).0, ERROR);
}

#[test]
fn nvr_zero_is_ok_and_null_arrays_are_errors() {
    use std::ptr::{null, null_mut};
    let f = Fmu::new("toy");
    let label = vr().label.raw();
    let u = [vr().u.raw()];
    unsafe {
        assert_eq!(e::get_real::<Toy>(f.c, null(), 0, null_mut()), OK);
        assert_eq!(e::get_integer::<Toy>(f.c, null(), 0, null_mut()), OK);
        assert_eq!(e::get_boolean::<Toy>(f.c, null(), 0, null_mut()), OK);
        assert_eq!(e::get_string::<Toy>(f.c, null(), 0, null_mut()), OK);
        assert_eq!(e::set_real::<Toy>(f.c, null(), 0, null()), OK);
        assert_eq!(e::set_integer::<Toy>(f.c, null(), 0, null()), OK);
        assert_eq!(e::set_boolean::<Toy>(f.c, null(), 0, null()), OK);
        assert_eq!(e::set_string::<Toy>(f.c, null(), 0, null()), OK);
        assert_eq!(e::set_real::<Toy>(f.c, u.as_ptr(), 1, null()), ERROR);
        assert_eq!(e::set_real::<Toy>(f.c, null(), 1, [1.0].as_ptr()), ERROR);
        assert_eq!(e::get_real::<Toy>(f.c, u.as_ptr(), 1, null_mut()), ERROR);
        assert_eq!(e::set_string::<Toy>(f.c, &label, 1, [null()].as_ptr()), ERROR);
        assert!(f.logs.text().contains("NULL"));
    }
}

#[test]
fn null_or_foreign_component_is_an_error_not_a_crash() {
    let n = std::ptr::null_mut();
    let mut junk = [0u64; 64];
    let foreign = junk.as_mut_ptr() as Fmi2Component;
    for c in [n, foreign] {
        unsafe {
            assert_eq!(e::setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
            assert_eq!(e::enter_initialization_mode::<Toy>(c), ERROR);
            assert_eq!(e::exit_initialization_mode::<Toy>(c), ERROR);
            assert_eq!(e::do_step::<Toy>(c, 0.0, 0.1, 1), ERROR);
            assert_eq!(e::terminate::<Toy>(c), ERROR);
            assert_eq!(e::reset::<Toy>(c), ERROR);
            assert_eq!(e::get_real::<Toy>(c, std::ptr::null(), 0, std::ptr::null_mut()), ERROR);
            assert_eq!(e::set_debug_logging::<Toy>(c, 1, 0, std::ptr::null()), ERROR);
            let mut st = std::ptr::null_mut();
            assert_eq!(e::get_fmu_state::<Toy>(c, &mut st), ERROR);
            assert_eq!(e::cancel_step::<Toy>(c), ERROR);
            let mut s = 0;
            assert_eq!(e::get_status::<Toy>(c, FMI2_DO_STEP_STATUS, &mut s), ERROR);
            e::free_instance::<Toy>(c); // no crash
        }
    }
    assert!(junk.iter().all(|&x| x == 0));
}

#[test]
fn strings_are_copied_in_and_returned_from_a_per_instance_buffer() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_string(v.label, "héllo % %s"), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.get_string(v.label), (OK, Some("héllo % %s".to_string())));
    // two pointers from one call both stay valid until the next call
    let vrs = [v.label.raw(), v.label.raw()];
    let mut ps: [Fmi2String; 2] = [std::ptr::null(); 2];
    assert_eq!(unsafe { e::get_string::<Toy>(f.c, vrs.as_ptr(), 2, ps.as_mut_ptr()) }, OK);
    let a = unsafe { std::ffi::CStr::from_ptr(ps[0]) }.to_str().unwrap().to_string();
    let b = unsafe { std::ffi::CStr::from_ptr(ps[1]) }.to_str().unwrap().to_string();
    assert_eq!((a.as_str(), b.as_str()), ("héllo % %s", "héllo % %s"));
    // the caller's buffer may die right after SetString
    {
        let tmp = CString::new("temporary").unwrap();
        let p = tmp.as_ptr();
        assert_eq!(unsafe { e::set_string::<Toy>(f.c, &(v.label.raw()), 1, &p) }, OK);
    }
    assert_eq!(f.get_string(v.label).1.as_deref(), Some("temporary"));
    // non-UTF-8
    let bad = [0xffu8, 0xfe, 0];
    let p = bad.as_ptr() as Fmi2String;
    assert_eq!(unsafe { e::set_string::<Toy>(f.c, &(v.label.raw()), 1, &p) }, ERROR);
    assert_eq!(f.exit(), OK);
    assert_eq!(f.get_int(v.label_len), (OK, "temporary".len() as i32));
}

#[test]
fn booleans_and_integers_round_trip() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_bool(v.enabled, false), OK);
    assert_eq!(f.set_int(v.n, -3), OK);
    f.init(None);
    assert_eq!(f.get_bool(v.enabled), (OK, FMI2_FALSE));
    assert_eq!(f.get_int(v.n), (OK, -3));
    assert_eq!(f.set_reals(&[v.u], &[5.0]), OK);
    assert_eq!(f.step(0.0, 0.5), OK);
    assert_eq!(f.real(v.x), 1.0, "enabled=false freezes x");
    assert_eq!(f.get_int(v.steps), (OK, 1));
}

#[test]
fn out_of_order_calls_are_errors_naming_function_and_state() {
    let f = Fmu::new("toy");
    let check = |s: Fmi2Status, func: &str, state: &str, mode: Mode| {
        assert_eq!(s, ERROR);
        let log = f.logs.text();
        assert!(log.contains(func) && log.contains(state), "{func}/{state}: {log}");
        assert_eq!(f.mode(), mode, "state unchanged");
        f.logs.clear();
    };
    check(f.step(0.0, 0.1), "fmi2DoStep", "instantiated", Mode::Instantiated);
    check(f.exit(), "fmi2ExitInitializationMode", "instantiated", Mode::Instantiated);
    check(f.terminate(), "fmi2Terminate", "instantiated", Mode::Instantiated);
    assert_eq!(f.enter(), OK);
    check(f.enter(), "fmi2EnterInitializationMode", "initializationMode", Mode::InitializationMode);
    check(f.setup(0.0, None), "fmi2SetupExperiment", "initializationMode", Mode::InitializationMode);
    check(f.step(0.0, 0.1), "fmi2DoStep", "initializationMode", Mode::InitializationMode);
    check(f.terminate(), "fmi2Terminate", "initializationMode", Mode::InitializationMode);
    assert_eq!(f.exit(), OK);
    check(f.enter(), "fmi2EnterInitializationMode", "stepComplete", Mode::StepComplete);
    check(f.exit(), "fmi2ExitInitializationMode", "stepComplete", Mode::StepComplete);
    assert_eq!(f.terminate(), OK);
    check(f.step(0.0, 0.1), "fmi2DoStep", "terminated", Mode::Terminated);
    check(f.terminate(), "fmi2Terminate", "terminated", Mode::Terminated);
    assert_eq!(f.reset(), OK);
    assert_eq!(f.mode(), Mode::Instantiated);
}

#[test]
fn do_step_checks_h_and_tc_with_a_relative_tolerance() {
    let f = Fmu::new("toy");
    f.init(None);
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        f.logs.clear();
        assert_eq!(f.step(0.0, h), ERROR, "h = {h}");
        assert!(f.logs.text().contains("step size"), "{}", f.logs.text());
    }
    assert_eq!(f.step(0.5, 0.1), ERROR, "tc ahead of time");
    assert!(f.logs.text().contains("does not match"));
    assert_eq!(f.step(f64::NAN, 0.1), ERROR);
    assert_eq!(f.mode(), Mode::StepComplete);
    assert_eq!(f.inst().time(), 0.0);
    assert_eq!(f.step(0.0, 0.1), OK);
    // jitter of a few ulps is accepted; time becomes tc + h
    assert_eq!(f.step(0.1 + 2e-17, 0.1), OK);
    assert_eq!(f.step(0.2 + 3e-17, 0.1), OK);
    assert_eq!(f.step(0.30000000000000004, 0.1), OK);
    assert!((f.inst().time() - 0.4).abs() < 1e-15);
    assert_eq!(f.step(0.4 + 1e-6, 0.1), ERROR, "1e-6 off is not jitter");
    // large times: relative tolerance
    let g = Fmu::new("big");
    assert_eq!(g.set_reals(&[vr().h_max], &[100.0]), OK);
    assert_eq!(g.setup(1e6, None), OK);
    assert_eq!(g.enter(), OK);
    assert_eq!(g.exit(), OK);
    assert_eq!(g.step(1e6, 60.0), OK);
    assert_eq!(g.step(1e6 + 60.0 + 1e-9, 60.0), OK);
    assert_eq!(g.step(1e6 + 120.0 + 1e-3, 60.0), ERROR);
}

#[test]
fn stop_time_policy_rejects_steps_beyond_stop_time() {
    let f = Fmu::new("toy");
    f.init(Some(0.3));
    assert_eq!(f.step(0.0, 0.1), OK);
    assert_eq!(f.step(0.1, 0.1), OK);
    // 0.2 + 0.10000000000000003 > 0.3 by an ulp: accepted
    assert_eq!(f.step(0.2, 0.10000000000000003), OK);
    f.logs.clear();
    assert_eq!(f.step(f.inst().time(), 0.1), ERROR);
    let log = f.logs.text();
    assert!(log.contains("stopTime") && log.contains("fmi2DoStep"), "{log}");
    assert_eq!(f.mode(), Mode::StepComplete);
    // without a stop time, stepping past the DefaultExperiment stop is fine
    let g = Fmu::new("nostop");
    assert_eq!(g.set_reals(&[vr().h_max], &[100.0]), OK);
    g.init(None);
    assert_eq!(g.step(0.0, 11.0), OK);
}

#[test]
fn setup_experiment_validates_times() {
    let f = Fmu::new("toy");
    assert_eq!(f.setup(f64::NAN, None), ERROR);
    assert_eq!(f.setup(1.0, Some(0.5)), ERROR);
    assert_eq!(f.setup(1.0, Some(f64::INFINITY)), ERROR);
    assert_eq!(unsafe { e::setup_experiment::<Toy>(f.c, 1, 1e-6, 2.0, 1, 3.0) }, OK);
    assert_eq!(f.inst().tolerance(), Some(1e-6));
    assert_eq!(f.inst().stop_time(), Some(3.0));
    assert_eq!(f.enter(), OK);
    assert_eq!(f.real(vr().time), 2.0);
    assert_eq!(f.exit(), OK);
    assert_eq!(f.step(0.0, 0.1), ERROR, "first tc must be startTime");
    assert_eq!(f.step(2.0, 0.1), OK);
}

#[test]
fn discard_rolls_back_model_and_values_and_enters_step_failed() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_reals(&[v.h_max], &[0.5]), OK);
    f.init(None);
    assert_eq!(f.set_reals(&[v.u], &[1.0]), OK);
    assert_eq!(f.step(0.0, 0.1), OK);
    let (st_ok, saved) = f.get_state();
    assert_eq!(st_ok, OK);
    let x1 = f.real(v.x);
    f.logs.clear();
    assert_eq!(f.step(0.1, 1.0), DISCARD);
    assert_eq!(f.mode(), Mode::StepFailed);
    let log = f.logs.take();
    let d = log.iter().find(|m| m.status == DISCARD).expect("discard logged");
    assert_eq!(d.category, "logStatusDiscard");
    assert!(d.message.contains("hMax") && d.message.contains("fmi2DoStep"), "{}", d.message);
    // rolled back: no NaN, same step count, time still tc
    assert_eq!(f.real(v.x).to_bits(), x1.to_bits());
    assert_eq!(f.get_int(v.steps), (OK, 1));
    assert_eq!(f.inst().model().steps, 1);
    assert_eq!(f.inst().model().x.to_bits(), x1.to_bits());
    let mut t = -1.0;
    assert_eq!(unsafe { e::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) }, OK);
    assert!((t - 0.1).abs() < 1e-15);
    let mut term = -1;
    assert_eq!(unsafe { e::get_boolean_status::<Toy>(f.c, FMI2_TERMINATED, &mut term) }, OK);
    assert_eq!(term, FMI2_FALSE);
    let mut ds = -1;
    assert_eq!(unsafe { e::get_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, &mut ds) }, OK);
    assert_eq!(ds, DISCARD);
    // stepFailed: no DoStep, no Set
    assert_eq!(f.step(0.1, 0.1), ERROR);
    assert_eq!(f.set_reals(&[v.u], &[1.0]), ERROR);
    // SetFMUstate returns to stepComplete; retry with a smaller step
    assert_eq!(f.set_state(saved), OK);
    assert_eq!(f.mode(), Mode::StepComplete);
    assert_eq!(f.step(0.1, 0.25), OK);
    assert!((f.real(v.x) - exact(x1, 1.0, 1.0, 0.25)).abs() < 1e-14);
    // Terminate is legal in stepFailed
    assert_eq!(f.step(0.35, 0.9), DISCARD);
    assert_eq!(f.terminate(), OK);
    let mut s = saved;
    assert_eq!(f.free_state(&mut s), OK);
}

#[test]
fn model_error_enters_error_state_and_reset_recovers() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_int(v.fail_mode, FAIL_STEP_ERROR), OK);
    f.init(None);
    assert_eq!(f.step(0.0, 0.1), ERROR);
    assert_eq!(f.mode(), Mode::Error);
    assert!(f.logs.text().contains("failMode = 1"));
    assert_eq!(f.step(0.0, 0.1), ERROR);
    assert_eq!(f.set_reals(&[v.u], &[1.0]), ERROR);
    assert_eq!(f.terminate(), ERROR, "terminate not legal in error");
    assert_eq!(f.get_reals(&[v.x]).0, OK, "Get* for debugging");
    let mut term = 0;
    assert_eq!(unsafe { e::get_boolean_status::<Toy>(f.c, FMI2_TERMINATED, &mut term) }, OK);
    assert_eq!(term, FMI2_TRUE);
    let (s, mut st) = f.get_state();
    assert_eq!(s, OK, "GetFMUstate legal in error");
    assert_eq!(f.free_state(&mut st), OK);
    assert_eq!(f.reset(), OK);
    assert_eq!(f.mode(), Mode::Instantiated);
    f.init(None);
    assert_eq!(f.get_int(v.fail_mode), (OK, 0), "start values after reset");
    assert_eq!(f.step(0.0, 0.1), OK);
}

#[test]
fn initialize_errors_and_lazy_initialize_errors() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.set_reals(&[v.k], &[-1.0]), OK);
    // lazy: error but stay in initialization mode
    assert_eq!(f.get_reals(&[v.x]).0, ERROR);
    assert!(f.logs.text().contains("\"k\" = -1"), "{}", f.logs.text());
    assert_eq!(f.mode(), Mode::InitializationMode);
    assert_eq!(f.get_reals(&[v.k]), (OK, vec![-1.0]), "knowns need no initialize");
    assert_eq!(f.set_reals(&[v.k], &[2.0]), OK);
    assert_eq!(f.get_reals(&[v.x]).0, OK);
    assert_eq!(f.set_reals(&[v.k], &[0.0]), OK);
    f.logs.clear();
    assert_eq!(f.exit(), ERROR);
    assert_eq!(f.mode(), Mode::Error);
    assert!(f.logs.text().contains("\"k\""), "{}", f.logs.text());
}

#[test]
fn a_panic_in_the_model_becomes_fmi2error_and_the_error_state() {
    let f = Fmu::new("toy");
    assert_eq!(f.set_int(vr().fail_mode, FAIL_STEP_PANIC), OK);
    f.init(None);
    assert_eq!(f.step(0.0, 0.1), ERROR);
    assert_eq!(f.mode(), Mode::Error);
    let log = f.logs.text();
    assert!(log.contains("panic") && log.contains("failMode = 2") && log.contains("fmi2DoStep"), "{log}");
    assert_eq!(f.reset(), OK);
    f.init(None);
    assert_eq!(f.step(0.0, 0.1), OK);
}

#[test]
fn model_warnings_make_the_call_return_warning() {
    let f = Fmu::new("toy");
    assert_eq!(f.set_int(vr().fail_mode, FAIL_STEP_WARN), OK);
    f.init(None);
    f.logs.clear();
    assert_eq!(f.step(0.0, 0.1), WARNING);
    let log = f.logs.take();
    assert!(log.iter().any(|m| m.category == "logStatusWarning" && m.message.contains("failMode = 3")), "{log:?}");
}

#[test]
fn logger_is_called_with_percent_s_declared_categories_and_honours_debug_logging() {
    let logs = Logs::new();
    let c = instantiate(&logs, "quiet one", FMI2_COSIMULATION, &fmi2::guid::<Toy>(), None, false);
    assert!(!c.is_null());
    let cats: Vec<&str> = fmi2::logger::CATEGORIES.iter().map(|c| c.0).collect();
    let xml = fmi2::model_description::<Toy>();
    for c in &cats {
        assert!(xml.contains(&format!("<Category name=\"{c}\"")), "{c} declared");
    }
    unsafe {
        // logging off: the info message of initialize is suppressed, errors still come through
        assert_eq!(e::enter_initialization_mode::<Toy>(c), OK);
        assert_eq!(e::exit_initialization_mode::<Toy>(c), OK);
        assert!(logs.take().is_empty());
        assert_eq!(e::do_step::<Toy>(c, 5.0, 0.1, 1), ERROR);
        let m = logs.take();
        assert_eq!(m.len(), 1);
        assert_eq!((m[0].status, m[0].category.as_str(), m[0].format.as_str()), (ERROR, "logStatusError", "%s"));
        assert_eq!(m[0].instance, "quiet one");
        // enable only logInfo
        let cat = [c"logInfo".as_ptr()];
        assert_eq!(e::set_debug_logging::<Toy>(c, 1, 1, cat.as_ptr()), OK);
        assert_eq!(e::reset::<Toy>(c), OK);
        assert_eq!(e::enter_initialization_mode::<Toy>(c), OK);
        assert_eq!(e::exit_initialization_mode::<Toy>(c), OK);
        let m = logs.take();
        assert!(m.iter().any(|m| m.category == "logInfo" && m.message == "initialized" && m.status == OK), "{m:?}");
        // all off
        assert_eq!(e::set_debug_logging::<Toy>(c, 0, 0, std::ptr::null()), OK);
        assert_eq!(e::reset::<Toy>(c), OK);
        assert_eq!(e::enter_initialization_mode::<Toy>(c), OK);
        assert_eq!(e::exit_initialization_mode::<Toy>(c), OK);
        assert!(logs.take().is_empty());
        // logAll on
        let cat = [c"logAll".as_ptr()];
        assert_eq!(e::set_debug_logging::<Toy>(c, 1, 1, cat.as_ptr()), OK);
        assert_eq!(e::reset::<Toy>(c), OK);
        assert_eq!(e::enter_initialization_mode::<Toy>(c), OK);
        assert_eq!(e::exit_initialization_mode::<Toy>(c), OK);
        assert!(!logs.take().is_empty());
        // unknown category
        let cat = [c"logBogus".as_ptr()];
        assert_eq!(e::set_debug_logging::<Toy>(c, 1, 1, cat.as_ptr()), ERROR);
        assert!(logs.text().contains("logBogus"));
        assert_eq!(e::set_debug_logging::<Toy>(c, 1, 1, std::ptr::null()), ERROR);
        // every message so far used a declared category and "%s"
        e::free_instance::<Toy>(c);
    }
    let f = Fmu::new("all");
    f.init(None);
    let _ = f.step(3.0, 0.1);
    let _ = f.set_reals(&[12345u32], &[1.0]);
    for m in f.logs.take() {
        assert!(cats.contains(&m.category.as_str()) && m.format == "%s", "{m:?}");
    }
}

#[test]
fn instantiate_checks_type_guid_and_copies_callbacks() {
    let logs = Logs::new();
    let g = fmi2::guid::<Toy>();
    assert!(instantiate(&logs, "me", FMI2_MODEL_EXCHANGE, &g, None, true).is_null());
    assert!(logs.text().contains("fmuType"), "{}", logs.text());
    logs.clear();
    assert!(
        instantiate(&logs, "bad", FMI2_COSIMULATION, "{00000000-0000-0000-0000-000000000000}", None, false).is_null()
    );
    let m = logs.take();
    assert!(m.len() == 1 && m[0].message.contains("GUID") && m[0].instance == "bad" && m[0].status == ERROR, "{m:?}");
    // NULL GUID
    let cb = logs.callbacks();
    let name = CString::new("n").unwrap();
    let c = unsafe {
        e::instantiate::<Toy>(name.as_ptr(), FMI2_COSIMULATION, std::ptr::null(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    // callbacks struct copied by value: the master's struct dies right after the call
    let c = {
        let cb = Box::new(logs.callbacks());
        let gc = CString::new(g.clone()).unwrap();
        let c = unsafe {
            e::instantiate::<Toy>(name.as_ptr(), FMI2_COSIMULATION, gc.as_ptr(), std::ptr::null(), &*cb, 0, 1)
        };
        drop(cb);
        c
    };
    assert!(!c.is_null());
    logs.clear();
    unsafe {
        assert_eq!(e::do_step::<Toy>(c, 0.0, 0.1, 1), ERROR);
        assert_eq!(logs.take().len(), 1, "logger still reachable");
        assert!((*(c as *const fmi2::Instance<Toy>)).resources().is_none(), "NULL URI -> no resources");
        e::free_instance::<Toy>(c);
    }
    // NULL callbacks pointer: works, just silent
    let gc = CString::new(g).unwrap();
    let c = unsafe {
        e::instantiate::<Toy>(
            std::ptr::null(),
            FMI2_COSIMULATION,
            gc.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            1,
        )
    };
    assert!(!c.is_null());
    unsafe {
        assert_eq!(e::do_step::<Toy>(c, 0.0, 0.1, 1), ERROR);
        e::free_instance::<Toy>(c);
    }
}

#[test]
fn resource_uri_reaches_the_model() {
    let f = Fmu::with_uri("r", Some("file:///tmp/my%20fmu/resources/"));
    assert_eq!(f.inst().resources(), Some(std::path::Path::new("/tmp/my fmu/resources")));
    assert_eq!(f.inst().model().resources.as_deref(), Some(std::path::Path::new("/tmp/my fmu/resources")));
    let f = Fmu::with_uri("r", Some("http://example.invalid/x"));
    assert_eq!(f.inst().resources(), None);
    assert!(f.logs.text().contains("not a usable file URI"));
}

#[test]
fn reset_returns_to_instantiated_with_start_values() {
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_reals(&[v.k, v.x0], &[3.0, 2.0]), OK);
    assert_eq!(f.set_string(v.label, "changed"), OK);
    f.init(Some(5.0));
    assert_eq!(f.set_reals(&[v.u], &[1.0]), OK);
    assert_eq!(f.step(0.0, 0.5), OK);
    assert_eq!(f.reset(), OK);
    assert_eq!(f.mode(), Mode::Instantiated);
    assert_eq!(f.inst().time(), 0.0);
    assert_eq!(f.inst().stop_time(), None);
    assert_eq!(f.inst().model().steps, 0);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.get_reals(&[v.k, v.x0, v.u, v.x]), (OK, vec![1.0, 1.0, 0.0, 1.0]));
    assert_eq!(f.get_string(v.label).1.as_deref(), Some("toy & \"friends\""));
    assert_eq!(f.get_int(v.steps), (OK, 0));
}

#[test]
fn status_queries() {
    let f = Fmu::new("toy");
    let mut st = 0;
    let mut r = 0.0;
    let mut i = 0;
    let mut b = 0;
    let mut s: Fmi2String = std::ptr::null();
    unsafe {
        assert_eq!(e::get_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, &mut st), ERROR, "not in instantiated");
        f.init(None);
        assert_eq!(e::get_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, &mut st), OK);
        assert_eq!(st, OK);
        assert_eq!(e::get_status::<Toy>(f.c, FMI2_PENDING_STATUS, &mut st), ERROR);
        assert_eq!(e::get_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, std::ptr::null_mut()), ERROR);
        assert_eq!(f.step(0.0, 0.25), OK);
        assert_eq!(e::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut r), OK);
        assert_eq!(r, 0.25);
        assert_eq!(e::get_real_status::<Toy>(f.c, FMI2_TERMINATED, &mut r), ERROR);
        assert_eq!(e::get_integer_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, &mut i), ERROR);
        assert_eq!(e::get_boolean_status::<Toy>(f.c, FMI2_TERMINATED, &mut b), OK);
        assert_eq!(b, FMI2_FALSE);
        assert_eq!(e::get_boolean_status::<Toy>(f.c, FMI2_DO_STEP_STATUS, &mut b), ERROR);
        assert_eq!(e::get_string_status::<Toy>(f.c, FMI2_PENDING_STATUS, &mut s), ERROR);
        assert!(f.logs.text().contains("fmi2GetStringStatus"));
        assert_eq!(f.terminate(), OK);
        assert_eq!(e::get_boolean_status::<Toy>(f.c, FMI2_TERMINATED, &mut b), OK);
        assert_eq!(b, FMI2_TRUE);
    }
}

#[test]
fn unsupported_functions_return_error_with_a_log_line() {
    let f = Fmu::new("toy");
    f.init(None);
    let vr = [vr().x.raw()];
    let mut out = [0.0];
    let order = [1];
    unsafe {
        for (s, name) in [
            (
                e::get_directional_derivative::<Toy>(
                    f.c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    out.as_mut_ptr(),
                ),
                "fmi2GetDirectionalDerivative",
            ),
            (
                e::set_real_input_derivatives::<Toy>(f.c, vr.as_ptr(), 1, order.as_ptr(), [1.0].as_ptr()),
                "fmi2SetRealInputDerivatives",
            ),
            (
                e::get_real_output_derivatives::<Toy>(f.c, vr.as_ptr(), 1, order.as_ptr(), out.as_mut_ptr()),
                "fmi2GetRealOutputDerivatives",
            ),
            (e::cancel_step::<Toy>(f.c), "fmi2CancelStep"),
        ] {
            assert_eq!(s, ERROR, "{name}");
            assert!(f.logs.text().contains(name) && f.logs.text().contains("not supported"), "{name}");
        }
    }
    assert_eq!(f.mode(), Mode::StepComplete, "unsupported calls do not break the instance");
    assert_eq!(f.step(0.0, 0.1), OK);
}

#[test]
fn a_panic_in_initialize_is_caught_too() {
    let f = Fmu::new("toy");
    assert_eq!(f.set_int(vr().fail_mode, FAIL_INIT_PANIC), OK);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.exit(), ERROR);
    assert_eq!(f.mode(), Mode::Error);
    assert!(f.logs.text().contains("failMode = 5"), "{}", f.logs.text());
}

/// A model whose table fails `check_table`: instantiate refuses it with a log line.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
struct BadUnits;

impl fmi2::FmuModel for BadUnits {
    const MODEL_IDENTIFIER: &'static str = "BadUnits";
    const MODEL_NAME: &'static str = "BadUnits";
    const DESCRIPTION: &'static str = "";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 1.0, 0.1);
    fn variables() -> Vec<fmi2::Variable> {
        let mut b = fmi2::TableBuilder::new();
        b.param_real("p", 1.0, Some("parsec/fortnight"), "");
        b.finish()
    }
    fn new(_: Option<std::path::PathBuf>) -> Self {
        BadUnits
    }
    fn initialize(&mut self, _: &mut fmi2::Values, _: &mut fmi2::Context) -> Result<(), fmi2::FmuError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut fmi2::Values, _: f64, _: f64, _: &mut fmi2::Context) -> Result<(), fmi2::FmuError> {
        Ok(())
    }
}

#[test]
fn an_invalid_table_is_refused_at_instantiate_and_by_check_model() {
    let e = fmi2::check_model::<BadUnits>().unwrap_err();
    assert!(e.contains("parsec/fortnight"), "{e}");
    assert!(!fmi2::model_description::<BadUnits>().contains("parsec"), "writer emits only known units");
    let logs = Logs::new();
    let cb = logs.callbacks();
    let g = CString::new(fmi2::guid::<BadUnits>()).unwrap();
    let c = unsafe {
        e::instantiate::<BadUnits>(c"bad".as_ptr(), FMI2_COSIMULATION, g.as_ptr(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(logs.text().contains("parsec/fortnight"), "{}", logs.text());
}

#[test]
fn a_nan_output_discards_the_step_and_rolls_it_back() {
    // Found by the FMI fuzzer (tests/fuzz): h = 1e300 gave NaN outputs in AttitudeSensors. Here u/k overflows to
    // inf and (1 - e^{-kh}) rounds to 0, so x = NaN.
    let f = Fmu::new("toy");
    let v = vr();
    assert_eq!(f.set_reals(&[v.k], &[1e-300]), OK);
    f.init(None);
    let x0 = f.real(v.x);
    assert_eq!(f.set_reals(&[v.u], &[1e308]), OK);
    f.logs.clear();
    assert_eq!(f.step(0.0, 0.1), DISCARD);
    assert_eq!(f.mode(), Mode::StepFailed);
    assert_eq!(f.real(v.x).to_bits(), x0.to_bits(), "rolled back");
    let text = f.logs.text();
    assert!(text.contains("output \"x\" (vr") && text.contains("is NaN"), "{text}");
}
