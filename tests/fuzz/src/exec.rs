//! Runs a call sequence against a [`Target`] through the raw C API and checks every call with the oracle:
//! a valid status the state machine allows (`crate::oracle`), no write past the end of a buffer the FMU was
//! given (canaries), valid strings and handles out, no NaN output, and log callbacks with a declared category
//! and no "internal panic" (a panic caught at the FFI boundary is still a bug in the FMU).

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr;

use fmi2::ffi::{Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState, Fmi2String};
use harness::fmi::{Causality, VarType};

use crate::call::*;
use crate::oracle::{advance, status_name, Kind, Mode, Modes, ERROR, OK};
use crate::target::{foreign_handle, same_base, Target};

extern "C" {
    fn fuzz_fmi2_logger(env: *mut c_void, name: Fmi2String, status: c_int, category: Fmi2String, msg: Fmi2String, ...);
    fn fuzz_fmi2_calloc(nobj: usize, size: usize) -> *mut c_void;
    fn fuzz_fmi2_free(obj: *mut c_void);
}

/// The log categories the layer declares (docs/fmi.md §Logging).
const CATEGORIES: [&str; 6] =
    ["logInfo", "logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal", "logAll"];

/// Elements (or bytes) of canary after every output buffer.
const CANARY: usize = 8;
const CANARY_BYTE: u8 = 0xA5;

/// What the logger callback saw: a violation of the logging contract, and the last messages (for reports).
#[derive(Default)]
struct LogEnv {
    violation: RefCell<Option<String>>,
    last: RefCell<Vec<String>>,
    count: RefCell<u64>,
}

/// The Rust side of `logger.c`.
#[no_mangle]
extern "C" fn fuzz_log_sink(env: *mut c_void, _name: Fmi2String, status: c_int, category: Fmi2String, msg: Fmi2String) {
    let _ = std::panic::catch_unwind(|| {
        if env.is_null() {
            eprintln!("fmi-fuzz: the logger was called with a NULL componentEnvironment");
            std::process::abort();
        }
        // SAFETY: `env` is the `LogEnv` we passed as componentEnvironment; it lives as long as the executor.
        let env = unsafe { &*(env as *const LogEnv) };
        // SAFETY: NULL or NUL-terminated strings from the FMU / the C shim.
        let text = |p: Fmi2String| (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        let (cat, msg) = (text(category), text(msg));
        *env.count.borrow_mut() += 1;
        let bad = if !(0..=5).contains(&status) {
            Some(format!("logger called with status {status}"))
        } else if !cat.as_deref().is_some_and(|c| CATEGORIES.contains(&c)) {
            Some(format!("logger called with undeclared category {cat:?}"))
        } else if msg.is_none() {
            Some("logger called with a NULL message".to_string())
        } else if msg.as_deref().is_some_and(|m| m.contains("internal panic")) {
            Some(format!("the FMU panicked: {}", msg.as_deref().unwrap_or_default()))
        } else {
            None
        };
        if let Some(b) = bad {
            env.violation.borrow_mut().get_or_insert(b);
        }
        let mut last = env.last.borrow_mut();
        if last.len() == 4 {
            last.remove(0);
        }
        let mut m = msg.unwrap_or_default();
        m.truncate(400);
        last.push(format!("[{}] {m}", status_name(status)));
    });
}

/// Why a call sequence failed.
#[derive(Debug, Clone, PartialEq)]
pub struct Violation {
    /// Index of the failing call in the sequence.
    pub index: usize,
    pub call: &'static str,
    pub message: String,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "call {} ({}): {}", self.index, self.call, self.message)
    }
}

/// One FMU's executor: the live instance, its FMU-state slots and the oracle's mode set.
pub struct Exec<'t> {
    t: &'t Target,
    log: Box<LogEnv>,
    inst: Option<Fmi2Component>,
    modes: Modes,
    slots: [Fmi2FmuState; SLOTS],
    slot_modes: [Modes; SLOTS],
    /// The last blob `fmi2SerializeFMUstate` wrote, and the modes of its snapshot.
    blob: Option<(Vec<u8>, Modes)>,
    /// FFI calls made.
    pub calls: u64,
}

fn c_string(s: &StrArg) -> Option<CString> {
    match s {
        StrArg::Null => None,
        StrArg::Bytes(b) => {
            let end = b.iter().position(|&x| x == 0).unwrap_or(b.len());
            Some(CString::new(&b[..end]).expect("cut at the first NUL"))
        }
    }
}

fn ptr_of(c: &Option<CString>) -> Fmi2String {
    c.as_ref().map_or(ptr::null(), |c| c.as_ptr())
}

/// FNV-1a/64, the checksum of the serialized-state header (docs/fmi.md §FMU state).
fn fnv1a64(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The layer's tolerance on `tc` (docs/fmi.md §Time and stop time).
fn time_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-10 * 1f64.max(a.abs()).max(b.abs())
}

impl<'t> Exec<'t> {
    pub fn new(t: &'t Target) -> Exec<'t> {
        Exec {
            t,
            log: Box::default(),
            inst: None,
            modes: Modes::EMPTY,
            slots: [ptr::null_mut(); SLOTS],
            slot_modes: [Modes::EMPTY; SLOTS],
            blob: None,
            calls: 0,
        }
    }

    /// Runs `calls`, then the follow-up (docs/fmi.md §State machine: after anything, `fmi2Reset` gives a usable
    /// instance that initializes, steps and terminates), then frees every state and the instance.
    pub fn run_case(&mut self, calls: &[Call]) -> Result<(), Violation> {
        let r = self.run(calls, 0).and_then(|()| {
            let follow = self.follow_up();
            self.run(&follow, calls.len())
        });
        self.cleanup();
        r
    }

    fn run(&mut self, calls: &[Call], offset: usize) -> Result<(), Violation> {
        for (i, c) in calls.iter().enumerate() {
            self.log.violation.borrow_mut().take();
            let r = self.call(c);
            if std::env::var_os("FMI_FUZZ_TRACE").is_some() {
                let mut d = format!("{c:?}");
                d.truncate(160);
                eprintln!("[{}] {d} -> {:?}; log: {:?}", offset + i, r, self.log.last.borrow().last());
            }
            let logged = self.log.violation.borrow_mut().take();
            let r = r.and_then(|()| logged.map_or(Ok(()), Err));
            if let Err(message) = r {
                let last = self.log.last.borrow().join(" | ");
                let message = if last.is_empty() { message } else { format!("{message} (last log: {last})") };
                return Err(Violation { index: offset + i, call: c.name(), message });
            }
        }
        Ok(())
    }

    /// The calls that check the instance is still usable: reset, a nominal initialization, a step, terminate.
    fn follow_up(&self) -> Vec<Call> {
        let (start, _, h) = self.t.default_experiment.unwrap_or((0.0, 1.0, 1.0));
        let live = Comp::Live;
        let mut v = Vec::new();
        if self.inst.is_none() {
            v.push(Call::instantiate_valid(b"follow-up"));
        }
        v.extend([
            Call::Reset { comp: live },
            Call::SetupExperiment { comp: live, tol_defined: 0, tol: 0.0, start, stop_defined: 0, stop: 0.0 },
            Call::EnterInit { comp: live },
            Call::ExitInit { comp: live },
            Call::GetReal { comp: live, vrs: self.t.vrs_of(VarType::Real), arrays: Arrays::Valid },
            Call::DoStep { comp: live, tc: TimeArg::Current, h, no_prior: 0 },
            Call::GetBooleanStatus { comp: live, kind: 3, null_out: false },
            Call::Terminate { comp: live },
        ]);
        v
    }

    /// Frees the states (with the live instance, or a fresh one) and the instance.
    fn cleanup(&mut self) {
        let api = &self.t.api;
        if self.slots.iter().any(|s| !s.is_null()) && self.inst.is_none() {
            let _ = self.call(&Call::instantiate_valid(b"cleanup"));
        }
        if let Some(c) = self.inst.take() {
            for s in &mut self.slots {
                if !s.is_null() {
                    // SAFETY: `s` is a state this FMU made; `c` is a live instance of it.
                    unsafe { (api.free_fmu_state)(c, s) };
                }
                *s = ptr::null_mut();
            }
            // SAFETY: `c` is live and freed once.
            unsafe { (api.free_instance)(c) };
            self.calls += 1;
        }
        self.modes = Modes::EMPTY;
        self.blob = None;
    }

    /// The component pointer of `comp`, and whether it is the live instance.
    fn comp(&self, comp: Comp) -> (Fmi2Component, bool) {
        match (comp, self.inst) {
            (Comp::Live, Some(c)) => (c, true),
            (Comp::Live, None) | (Comp::Null, _) => (ptr::null_mut(), false),
            (Comp::Foreign, _) => (foreign_handle(), false),
        }
    }

    /// Applies the oracle to a status from a call on `comp`.
    fn judge(&mut self, live: bool, kind: Kind, status: i32, args_ok: bool, empty: bool) -> Result<(), String> {
        if !live {
            return if status == ERROR {
                Ok(())
            } else {
                Err(format!("returned {} for a NULL or foreign fmi2Component", status_name(status)))
            };
        }
        self.modes = advance(self.modes, kind, status, args_ok, empty)?;
        Ok(())
    }

    fn vrs_ok(&self, vrs: &[u32], ty: VarType) -> bool {
        vrs.iter().all(|&vr| self.t.var(vr).is_some_and(|v| same_base(v.ty, ty)))
    }

    fn callbacks(&self, cb: Callbacks) -> Fmi2CallbackFunctions {
        Fmi2CallbackFunctions {
            // SAFETY: the C shim has the fmi2CallbackLogger signature.
            logger: (cb == Callbacks::Full).then_some(fuzz_fmi2_logger as fmi2::ffi::Fmi2CallbackLogger),
            allocate_memory: Some(fuzz_fmi2_calloc),
            free_memory: Some(fuzz_fmi2_free),
            step_finished: None,
            component_environment: &*self.log as *const LogEnv as *mut c_void,
        }
    }

    /// One call: make it, check it. `Err` is the violation.
    fn call(&mut self, c: &Call) -> Result<(), String> {
        let api = &self.t.api;
        self.calls += 1;
        // SAFETY (all FFI calls below): every pointer passed is NULL, the foreign block, the live instance, a
        // state this FMU made, or a buffer we own of the length the call is told.
        unsafe {
            match c {
                Call::GetTypesPlatform | Call::GetVersion => {
                    let (p, want) = if *c == Call::GetTypesPlatform {
                        ((api.get_types_platform)(), "default")
                    } else {
                        ((api.get_version)(), "2.0")
                    };
                    if p.is_null() || CStr::from_ptr(p).to_bytes() != want.as_bytes() {
                        return Err(format!("did not return \"{want}\""));
                    }
                    Ok(())
                }
                Call::Instantiate { name, fmu_type, guid, resource, callbacks, visible, logging } => {
                    let name = c_string(name);
                    let guid_c = match guid {
                        GuidArg::Valid => Some(CString::new(self.t.guid.clone()).expect("GUID has no NUL")),
                        GuidArg::Other(s) => c_string(s),
                    };
                    let res = match resource {
                        ResourceArg::Valid => Some(CString::new(self.t.resource_uri.clone()).expect("URI has no NUL")),
                        ResourceArg::Other(s) => c_string(s),
                    };
                    let cbs = self.callbacks(*callbacks);
                    let cb_ptr = if *callbacks == Callbacks::NullStruct { ptr::null() } else { &cbs as *const _ };
                    let new = (api.instantiate)(
                        ptr_of(&name),
                        *fmu_type,
                        ptr_of(&guid_c),
                        ptr_of(&res),
                        cb_ptr,
                        *visible,
                        *logging,
                    );
                    let should = *fmu_type == 1 && matches!(guid, GuidArg::Valid);
                    match (new.is_null(), should) {
                        (false, false) => {
                            (api.free_instance)(new);
                            Err("returned an instance for a wrong fmuType or GUID".into())
                        }
                        (true, true) => Err("returned NULL for a valid fmuType and GUID".into()),
                        (true, false) => Ok(()),
                        (false, true) => {
                            if let Some(old) = self.inst.replace(new) {
                                (api.free_instance)(old);
                                self.calls += 1;
                            }
                            self.modes = Modes::one(Mode::Instantiated);
                            Ok(())
                        }
                    }
                }
                Call::FreeInstance { comp } => {
                    let (p, live) = self.comp(*comp);
                    (api.free_instance)(p);
                    if live {
                        self.inst = None;
                        self.modes = Modes::EMPTY;
                    }
                    Ok(())
                }
                Call::SetDebugLogging { comp, on, categories, null_array } => {
                    let (p, live) = self.comp(*comp);
                    let cs: Vec<Option<CString>> = categories.iter().map(c_string).collect();
                    let ptrs: Vec<Fmi2String> = cs.iter().map(ptr_of).collect();
                    let arr = if *null_array { ptr::null() } else { ptrs.as_ptr() };
                    let s = (api.set_debug_logging)(p, *on, ptrs.len(), arr);
                    let known = cs
                        .iter()
                        .all(|c| c.as_ref().and_then(|c| c.to_str().ok()).is_some_and(|c| CATEGORIES.contains(&c)));
                    let ok = known && (!*null_array || ptrs.is_empty());
                    self.judge(live, Kind::StateQuery, s, ok, false)
                }
                Call::SetupExperiment { comp, tol_defined, tol, start, stop_defined, stop } => {
                    let (p, live) = self.comp(*comp);
                    let s = (api.setup_experiment)(p, *tol_defined, *tol, *start, *stop_defined, *stop);
                    let ok = start.is_finite() && (*stop_defined == 0 || (stop.is_finite() && stop >= start));
                    self.judge(live, Kind::SetupExperiment, s, ok, false)
                }
                Call::EnterInit { comp }
                | Call::ExitInit { comp }
                | Call::Terminate { comp }
                | Call::Reset { comp } => {
                    let (p, live) = self.comp(*comp);
                    let (f, kind) = match c {
                        Call::EnterInit { .. } => (api.enter_initialization_mode, Kind::EnterInit),
                        Call::ExitInit { .. } => (api.exit_initialization_mode, Kind::ExitInit),
                        Call::Terminate { .. } => (api.terminate, Kind::Terminate),
                        _ => (api.reset, Kind::Reset),
                    };
                    let s = f(p);
                    self.judge(live, kind, s, true, false)
                }
                Call::GetReal { comp, vrs, arrays } => {
                    let (s, out) =
                        self.get(*comp, vrs, *arrays, VarType::Real, -1.234_567_890_123e300, api.get_real)?;
                    if s == OK {
                        for (&vr, x) in vrs.iter().zip(&out) {
                            let v = self.t.var(vr).expect("valid after fmi2OK");
                            if x.is_nan() && v.causality == Causality::Output {
                                return Err(format!("output vr {vr} is NaN"));
                            }
                        }
                    }
                    Ok(())
                }
                Call::GetInteger { comp, vrs, arrays } => {
                    self.get(*comp, vrs, *arrays, VarType::Integer, 0x5a5a_5a5a, api.get_integer).map(|_| ())
                }
                Call::GetBoolean { comp, vrs, arrays } => {
                    let (s, out) = self.get(*comp, vrs, *arrays, VarType::Boolean, 0x5a5a_5a5a, api.get_boolean)?;
                    match out.iter().find(|&&b| s == OK && b != 0 && b != 1) {
                        Some(b) => Err(format!("returned the fmi2Boolean {b}, neither fmi2True nor fmi2False")),
                        None => Ok(()),
                    }
                }
                Call::GetString { comp, vrs, arrays } => {
                    let (s, out) = self.get(*comp, vrs, *arrays, VarType::String, ptr::null(), api.get_string)?;
                    if s == OK {
                        if let Some(i) = out.iter().position(|p| p.is_null()) {
                            return Err(format!("returned a NULL string for vr {}", vrs[i]));
                        }
                        for p in &out {
                            let _ = CStr::from_ptr(*p).to_bytes().len();
                        }
                    }
                    Ok(())
                }
                Call::SetReal { comp, vrs, values, arrays } => {
                    let ok = values.iter().all(|x| x.is_finite());
                    self.set(*comp, vrs, values, *arrays, VarType::Real, ok, api.set_real)
                }
                Call::SetInteger { comp, vrs, values, arrays } => {
                    self.set(*comp, vrs, values, *arrays, VarType::Integer, true, api.set_integer)
                }
                Call::SetBoolean { comp, vrs, values, arrays } => {
                    self.set(*comp, vrs, values, *arrays, VarType::Boolean, true, api.set_boolean)
                }
                Call::SetString { comp, vrs, values, arrays } => {
                    let cs: Vec<Option<CString>> = values.iter().map(c_string).collect();
                    let ok = cs.iter().all(|c| c.as_ref().is_some_and(|c| c.to_str().is_ok()));
                    let ptrs: Vec<Fmi2String> = cs.iter().map(ptr_of).collect();
                    self.set(*comp, vrs, &ptrs, *arrays, VarType::String, ok, api.set_string)
                }
                Call::GetState { comp, slot, null_ptr } => {
                    let (p, live) = self.comp(*comp);
                    let slot_ptr: *mut Fmi2FmuState = if *null_ptr { ptr::null_mut() } else { &mut self.slots[*slot] };
                    let s = (api.get_fmu_state)(p, slot_ptr);
                    if live && s == OK {
                        if self.slots[*slot].is_null() {
                            return Err("returned fmi2OK but left FMUstate NULL".into());
                        }
                        self.slot_modes[*slot] = self.modes;
                    }
                    self.judge(live, Kind::StateQuery, s, !*null_ptr, false)
                }
                Call::SetState { comp, slot } => {
                    let (p, live) = self.comp(*comp);
                    let st = self.slots[*slot];
                    let s = (api.set_fmu_state)(p, st);
                    self.judge(live, Kind::SetState(self.slot_modes[*slot]), s, !st.is_null(), false)
                }
                Call::FreeState { comp, slot, null_ptr } => {
                    let (p, live) = self.comp(*comp);
                    let slot_ptr: *mut Fmi2FmuState = if *null_ptr { ptr::null_mut() } else { &mut self.slots[*slot] };
                    let s = (api.free_fmu_state)(p, slot_ptr);
                    if live && s == OK && !self.slots[*slot].is_null() && !*null_ptr {
                        return Err("returned fmi2OK but did not set *FMUstate to NULL".into());
                    }
                    self.judge(live, Kind::StateQuery, s, true, false)
                }
                Call::SerializedSize { comp, slot, null_size } => {
                    let (p, live) = self.comp(*comp);
                    let mut size = 0usize;
                    let sp: *mut usize = if *null_size { ptr::null_mut() } else { &mut size };
                    let s = (api.serialized_fmu_state_size)(p, self.slots[*slot], sp);
                    if live && s == OK && size == 0 {
                        return Err("reported a serialized size of 0".into());
                    }
                    self.judge(live, Kind::StateQuery, s, !*null_size && !self.slots[*slot].is_null(), false)
                }
                Call::Serialize { comp, slot, short_by, null_buf } => {
                    self.serialize(*comp, *slot, *short_by, *null_buf)
                }
                Call::DeSerialize { comp, bytes, slot, null_ptr } => self.deserialize(*comp, bytes, *slot, *null_ptr),
                Call::GetDirectionalDerivative { comp, n } => {
                    let (p, live) = self.comp(*comp);
                    let vr = vec![0u32; *n];
                    let mut x = vec![0.0; *n];
                    let s = (api.get_directional_derivative)(
                        p,
                        vr.as_ptr(),
                        *n,
                        vr.as_ptr(),
                        *n,
                        x.as_ptr(),
                        x.as_mut_ptr(),
                    );
                    self.judge(live, Kind::Unsupported, s, true, false)
                }
                Call::SetRealInputDerivatives { comp, n } | Call::GetRealOutputDerivatives { comp, n } => {
                    let (p, live) = self.comp(*comp);
                    let vr = vec![0u32; *n];
                    let order = vec![1i32; *n];
                    let mut x = vec![0.0; *n];
                    let s = if matches!(c, Call::SetRealInputDerivatives { .. }) {
                        (api.set_real_input_derivatives)(p, vr.as_ptr(), *n, order.as_ptr(), x.as_ptr())
                    } else {
                        (api.get_real_output_derivatives)(p, vr.as_ptr(), *n, order.as_ptr(), x.as_mut_ptr())
                    };
                    self.judge(live, Kind::Unsupported, s, true, false)
                }
                Call::DoStep { comp, tc, h, no_prior } => self.do_step(*comp, *tc, *h, *no_prior),
                Call::CancelStep { comp } => {
                    let (p, live) = self.comp(*comp);
                    let s = (api.cancel_step)(p);
                    self.judge(live, Kind::Unsupported, s, true, false)
                }
                Call::GetStatus { comp, kind, null_out } => {
                    let (p, live) = self.comp(*comp);
                    let mut v: i32 = -7;
                    let vp: *mut i32 = if *null_out { ptr::null_mut() } else { &mut v };
                    let s = (api.get_status)(p, *kind, vp);
                    if live && s == OK && !(0..=3).contains(&v) {
                        return Err(format!("fmi2DoStepStatus is {v}, not a status a step can end with"));
                    }
                    self.judge(live, Kind::Status, s, *kind == 0 && !*null_out, false)
                }
                Call::GetRealStatus { comp, kind, null_out } => self.real_status(*comp, *kind, *null_out).map(|_| ()),
                Call::GetBooleanStatus { comp, kind, null_out } => {
                    let (p, live) = self.comp(*comp);
                    let mut v: i32 = -7;
                    let vp: *mut i32 = if *null_out { ptr::null_mut() } else { &mut v };
                    let s = (api.get_boolean_status)(p, *kind, vp);
                    self.judge(live, Kind::Status, s, *kind == 3 && !*null_out, false)?;
                    if live && s == OK {
                        if v != 0 && v != 1 {
                            return Err(format!("fmi2Terminated is {v}, neither fmi2True nor fmi2False"));
                        }
                        // fmi2Terminated is true exactly in error and terminated: it narrows the mode set.
                        let done = |m: Mode| matches!(m, Mode::Error | Mode::Terminated);
                        let narrowed = self.modes.filter(|m| done(m) == (v == 1));
                        if narrowed.is_empty() {
                            return Err(format!("fmi2Terminated is {v} in states {:?}", self.modes));
                        }
                        self.modes = narrowed;
                    }
                    Ok(())
                }
                Call::GetIntegerStatus { comp, kind, null_out } | Call::GetStringStatus { comp, kind, null_out } => {
                    let (p, live) = self.comp(*comp);
                    let s = if matches!(c, Call::GetIntegerStatus { .. }) {
                        let mut v = 0i32;
                        (api.get_integer_status)(p, *kind, if *null_out { ptr::null_mut() } else { &mut v })
                    } else {
                        let mut v: Fmi2String = ptr::null();
                        (api.get_string_status)(p, *kind, if *null_out { ptr::null_mut() } else { &mut v })
                    };
                    self.judge(live, Kind::Unsupported, s, true, false)
                }
            }
        }
    }

    /// fmi2GetRealStatus; the value (fmi2LastSuccessfulTime) when it returned fmi2OK.
    unsafe fn real_status(&mut self, comp: Comp, kind: i32, null_out: bool) -> Result<Option<f64>, String> {
        let (p, live) = self.comp(comp);
        let mut v = f64::NAN;
        let vp: *mut f64 = if null_out { ptr::null_mut() } else { &mut v };
        // SAFETY: as in `call`.
        let s = unsafe { (self.t.api.get_real_status)(p, kind, vp) };
        self.judge(live, Kind::Status, s, kind == 2 && !null_out, false)?;
        if live && s == OK {
            if !v.is_finite() {
                return Err(format!("fmi2LastSuccessfulTime is {v}"));
            }
            return Ok(Some(v));
        }
        Ok(None)
    }

    unsafe fn do_step(&mut self, comp: Comp, tc: TimeArg, h: f64, no_prior: i32) -> Result<(), String> {
        self.calls += 1;
        let now = unsafe { self.real_status(Comp::Live, 2, false) }?;
        let t = now.unwrap_or(0.0);
        let tc = match tc {
            TimeArg::Current => t,
            TimeArg::Relative(r) if t == 0.0 => r,
            TimeArg::Relative(r) => t * (1.0 + r),
            TimeArg::Absolute(x) => x,
        };
        let (p, live) = self.comp(comp);
        // SAFETY: as in `call`.
        let s = unsafe { (self.t.api.do_step)(p, tc, h, no_prior) };
        let ok = h.is_finite() && h > 0.0 && tc.is_finite() && time_close(tc, t);
        self.judge(live, Kind::DoStep, s, ok, false)
    }

    #[allow(clippy::too_many_arguments)]
    unsafe fn get<T: Copy + PartialEq + std::fmt::Debug>(
        &mut self,
        comp: Comp,
        vrs: &[u32],
        arrays: Arrays,
        ty: VarType,
        fill: T,
        f: unsafe extern "C" fn(Fmi2Component, *const u32, usize, *mut T) -> i32,
    ) -> Result<(i32, Vec<T>), String> {
        let (p, live) = self.comp(comp);
        let mut out = vec![fill; vrs.len() + CANARY];
        let vp = if arrays == Arrays::NullVr { ptr::null() } else { vrs.as_ptr() };
        let op = if arrays == Arrays::NullValues { ptr::null_mut() } else { out.as_mut_ptr() };
        // SAFETY: `out` holds nvr + CANARY elements.
        let s = unsafe { f(p, vp, vrs.len(), op) };
        if out[vrs.len()..].iter().any(|&x| x != fill) {
            return Err(format!("wrote past the {} elements of the value array", vrs.len()));
        }
        let ok = arrays == Arrays::Valid && self.vrs_ok(vrs, ty);
        self.judge(live, Kind::Get, s, ok, vrs.is_empty())?;
        out.truncate(vrs.len());
        Ok((s, out))
    }

    #[allow(clippy::too_many_arguments)]
    unsafe fn set<T>(
        &mut self,
        comp: Comp,
        vrs: &[u32],
        values: &[T],
        arrays: Arrays,
        ty: VarType,
        values_ok: bool,
        f: unsafe extern "C" fn(Fmi2Component, *const u32, usize, *const T) -> i32,
    ) -> Result<(), String> {
        let (p, live) = self.comp(comp);
        let n = vrs.len().min(values.len());
        let vp = if arrays == Arrays::NullVr { ptr::null() } else { vrs.as_ptr() };
        let xp = if arrays == Arrays::NullValues { ptr::null() } else { values.as_ptr() };
        // SAFETY: both arrays hold at least n elements.
        let s = unsafe { f(p, vp, n, xp) };
        let ok = arrays == Arrays::Valid && values_ok && self.vrs_ok(&vrs[..n], ty);
        self.judge(live, Kind::Set, s, ok, n == 0)
    }

    unsafe fn serialize(&mut self, comp: Comp, slot: usize, short_by: usize, null_buf: bool) -> Result<(), String> {
        let api = &self.t.api;
        let (p, live) = self.comp(comp);
        let state = self.slots[slot];
        let mut size = 0usize;
        // SAFETY: as in `call`.
        let s0 = unsafe { (api.serialized_fmu_state_size)(p, state, &mut size) };
        self.calls += 1;
        self.judge(live, Kind::StateQuery, s0, !state.is_null(), false)?;
        let given = if s0 == OK { size.saturating_sub(short_by) } else { 64 };
        let mut buf = vec![CANARY_BYTE; given + CANARY];
        let bp = if null_buf { ptr::null_mut() } else { buf.as_mut_ptr() as *mut c_char };
        // SAFETY: `buf` holds `given` + CANARY bytes.
        let s = unsafe { (api.serialize_fmu_state)(p, state, bp, given) };
        if buf[given..].iter().any(|&b| b != CANARY_BYTE) {
            return Err(format!("wrote past the {given}-byte buffer it was given"));
        }
        let ok = s0 == OK && !null_buf && short_by == 0;
        self.judge(live, Kind::StateQuery, s, ok, false)?;
        if live && s == OK {
            buf.truncate(given);
            self.blob = Some((buf, self.slot_modes[slot]));
        }
        Ok(())
    }

    unsafe fn deserialize(
        &mut self,
        comp: Comp,
        bytes: &DeserBytes,
        slot: usize,
        null_ptr: bool,
    ) -> Result<(), String> {
        let (p, live) = self.comp(comp);
        let (blob, blob_modes) = self.blob.clone().unwrap_or_default();
        // (bytes, NULL data pointer, Some(modes) if the bytes are a valid state, None if they may or may not be)
        let (data, null_data, valid): (Vec<u8>, bool, Option<bool>) = match bytes {
            DeserBytes::LastSerialized => {
                let v = !blob.is_empty();
                (blob, false, Some(v))
            }
            DeserBytes::Truncated(n) if *n >= blob.len() => {
                let v = !blob.is_empty();
                (blob, false, Some(v))
            }
            DeserBytes::Truncated(n) => (blob[..*n].to_vec(), false, Some(false)),
            DeserBytes::BitFlip(bit) => {
                let mut b = blob;
                if !b.is_empty() {
                    let i = bit % (b.len() * 8);
                    b[i / 8] ^= 1 << (i % 8);
                }
                (b, false, Some(false))
            }
            DeserBytes::Trailing(extra) => {
                (blob.into_iter().chain(extra.iter().copied()).collect(), false, Some(false))
            }
            DeserBytes::Random(r) => (r.clone(), false, Some(false)),
            DeserBytes::Null(n) => (vec![0; *n], true, Some(false)),
            DeserBytes::Resealed { writes, keep } => {
                const HEADER: usize = 28;
                if blob.len() <= HEADER {
                    (blob, false, Some(false))
                } else {
                    let mut payload = blob[HEADER..].to_vec();
                    payload.truncate(*keep);
                    if !payload.is_empty() {
                        let n = payload.len();
                        for &(at, b) in writes {
                            payload[at % n] = b;
                        }
                    }
                    let mut b = blob[..12].to_vec();
                    b.extend((payload.len() as u64).to_le_bytes());
                    b.extend(fnv1a64(&payload).to_le_bytes());
                    b.extend(payload);
                    (b, false, None)
                }
            }
        };
        let dp = if null_data { ptr::null() } else { data.as_ptr() as *const c_char };
        let slot_ptr: *mut Fmi2FmuState = if null_ptr { ptr::null_mut() } else { &mut self.slots[slot] };
        // SAFETY: `data` holds `data.len()` bytes.
        let s = unsafe { (self.t.api.deserialize_fmu_state)(p, dp, data.len(), slot_ptr) };
        match valid.map(|v| v && !null_ptr) {
            Some(ok) => self.judge(live, Kind::StateQuery, s, ok, false)?,
            // A resealed payload may decode: either answer is allowed, the mode does not change.
            None if live && !null_ptr && (s == OK || s == ERROR) => {}
            None => self.judge(live, Kind::StateQuery, s, false, false)?,
        }
        if live && s == OK && !null_ptr {
            if self.slots[slot].is_null() {
                return Err("returned fmi2OK but left FMUstate NULL".into());
            }
            self.slot_modes[slot] = if valid.is_some() { blob_modes } else { Modes::all() };
        }
        Ok(())
    }
}

impl Drop for Exec<'_> {
    fn drop(&mut self) {
        self.cleanup();
    }
}
