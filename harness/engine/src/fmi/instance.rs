//! One FMI 2.0 Co-Simulation instance (`fmi2Component`) and its saved states.

use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{self, NonNull};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

use super::ffi::{self, Fmi2Component, Fmi2Functions, FMI2_FALSE, FMI2_TRUE};
use super::{ffi_str, FmiError, FmuInner, LogRecord, ModelDescription, Status};

/// Records kept per instance before the oldest are dropped (read them with `take_log`).
const LOG_CAPACITY: usize = 4096;
/// FMU log lines appended to an error message at most.
const ERROR_LOG_LINES: usize = 12;
/// Lines shown when the failing call itself logged nothing.
const ERROR_LOG_FALLBACK_LINES: usize = 3;

static NEXT_INSTANCE_ID: AtomicU64 = AtomicU64::new(1);

/// Per-instance logger environment, handed to the FMU as `componentEnvironment`.
/// `#[repr(C)]` with the sink first: `logger.c` reads that field (see `harness_fmi2_env_head`).
#[repr(C)]
struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    log: Mutex<LogBuf>,
    /// Also print every record to stderr (env var `HARNESS_FMI_LOG` set and not "0", which also instantiates
    /// the FMU with logging on).
    echo: bool,
    instance_name: String,
}

#[derive(Default)]
struct LogBuf {
    records: VecDeque<LogRecord>,
    /// Number of records ever received (records[i] has sequence number total - len + i).
    total: u64,
}

impl LogEnv {
    fn lock(&self) -> std::sync::MutexGuard<'_, LogBuf> {
        self.log.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// The Rust side of the C logger shim: stores one formatted record.
unsafe extern "C" fn log_sink(
    env: *mut c_void,
    _instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // Never unwind into the FMU.
    let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: `env` is the `LogEnv` we passed as componentEnvironment; it outlives the
        // FMU instance (freed only after fmi2FreeInstance) and is only accessed through `&`.
        let env = unsafe { &*(env as *const LogEnv) };
        let rec = LogRecord {
            status: Status::from_raw(status).unwrap_or(Status::Error),
            // SAFETY: NULL or NUL-terminated strings from the FMU / the C shim.
            category: unsafe { ffi_str(category) },
            message: unsafe { ffi_str(message) },
        };
        if env.echo {
            eprintln!("[fmi:{}] {rec}", env.instance_name);
        }
        let mut buf = env.lock();
        if buf.records.len() == LOG_CAPACITY {
            buf.records.pop_front();
        }
        buf.records.push_back(rec);
        buf.total += 1;
    }));
}

/// A saved FMU state (`fmi2FMUstate`), obtained from [`Instance::get_fmu_state`] or
/// [`Instance::deserialize_fmu_state`].
///
/// It is only a handle: the state itself belongs to the instance that made it, which frees it
/// in [`Instance::free_fmu_state`] or, at the latest, when the instance is dropped. Using a
/// handle with another instance, or after it was freed, is an `Err`, never undefined
/// behaviour, because the instance checks that it issued the handle and still holds the
/// state. Not `Clone`, so it cannot be freed twice.
#[derive(Debug, PartialEq, Eq)]
pub struct FmuState {
    ptr: usize,
    owner: u64,
}

/// An instantiated FMI 2.0 Co-Simulation slave.
///
/// The methods map one-to-one onto the `fmi2*` functions and do not check the FMI state
/// machine themselves (the FMU must). Status mapping: `fmi2OK`/`fmi2Warning` are success
/// (warnings stay in the log); `fmi2Error`/`fmi2Fatal` are `Err`; `fmi2Discard` and
/// `fmi2Pending` are returned as `Ok` by [`Instance::do_step`] and are `Err` elsewhere. After
/// `fmi2Fatal` the instance refuses all further calls, and dropping it does not call the FMU
/// any more (the FMI standard allows no call after `fmi2Fatal`).
///
/// `Drop` frees the saved states (`fmi2FreeFMUstate`) and then calls `fmi2FreeInstance`.
pub struct Instance {
    comp: Fmi2Component,
    fmu: Arc<FmuInner>,
    env: NonNull<LogEnv>,
    callbacks: NonNull<ffi::Fmi2CallbackFunctions>,
    name: String,
    id: u64,
    /// Live states issued by this instance (raw `fmi2FMUstate` addresses).
    states: Vec<usize>,
    fatal: bool,
}

// SAFETY: an `Instance` exclusively owns its `fmi2Component`, and every call goes through
// `&mut self`, so the FMU never sees concurrent calls on one instance. Moving the instance to
// another thread is allowed for FMUs that declare canBeInstantiatedOnlyOncePerProcess="false":
// such FMUs keep no process-global mutable state, so different instances are independent and
// each one may be driven from any (single) thread at a time. The logger environment is only
// reached through a `Mutex`. `Instance` is deliberately not `Sync`.
unsafe impl Send for Instance {}

impl Instance {
    pub(crate) fn new(fmu: Arc<FmuInner>, name: &str, guid: &str, logging_on: bool) -> Result<Instance, FmiError> {
        let call = "fmi2Instantiate";
        let c_name = CString::new(name).map_err(|_| FmiError::new(call, None, "instance name contains a NUL byte"))?;
        let c_guid = CString::new(guid).map_err(|_| FmiError::new(call, None, "GUID contains a NUL byte"))?;
        let c_uri = CString::new(fmu.resource_uri.as_str())
            .map_err(|_| FmiError::new(call, None, "resource URI contains a NUL byte"))?;
        let echo = std::env::var_os("HARNESS_FMI_LOG").is_some_and(|v| v != "0");
        // Echoing asks for the records, so the FMU is instantiated with logging on.
        let logging_on = logging_on || echo;
        let env = Box::new(LogEnv { sink: log_sink, log: Mutex::default(), echo, instance_name: name.to_owned() });
        let env = NonNull::from(Box::leak(env));
        let callbacks = Box::new(ffi::Fmi2CallbackFunctions {
            logger: Some(ffi::harness_fmi2_logger),
            allocate_memory: Some(ffi::harness_fmi2_calloc),
            free_memory: Some(ffi::harness_fmi2_free),
            step_finished: None,
            component_environment: env.as_ptr() as *mut c_void,
        });
        // Kept alive for the whole instance although FMUs should copy it, since some keep the pointer.
        let callbacks = NonNull::from(Box::leak(callbacks));
        let mut inst = Instance {
            comp: ptr::null_mut(),
            fmu,
            env,
            callbacks,
            name: name.to_owned(),
            id: NEXT_INSTANCE_ID.fetch_add(1, Ordering::Relaxed),
            states: Vec::new(),
            fatal: false,
        };
        // SAFETY: all pointers are valid NUL-terminated strings / a valid callbacks struct.
        let comp = unsafe {
            (inst.fmu.fns.instantiate)(
                c_name.as_ptr(),
                ffi::FMI2_COSIMULATION,
                c_guid.as_ptr(),
                c_uri.as_ptr(),
                inst.callbacks.as_ptr(),
                FMI2_FALSE,
                if logging_on { FMI2_TRUE } else { FMI2_FALSE },
            )
        };
        if comp.is_null() {
            let msg = inst.with_log(format!("instance `{name}`: returned NULL"), 0);
            return Err(FmiError::new(call, None, msg));
        }
        inst.comp = comp;
        Ok(inst)
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.fmu.md
    }

    /// Removes and returns the log records received so far.
    pub fn take_log(&mut self) -> Vec<LogRecord> {
        self.env().lock().records.drain(..).collect()
    }

    fn env(&self) -> &LogEnv {
        // SAFETY: allocated in `new`, freed only in `drop`; only shared access.
        unsafe { self.env.as_ref() }
    }

    fn log_total(&self) -> u64 {
        self.env().lock().total
    }

    /// `base` plus the records logged since sequence number `since` (or the last few).
    fn with_log(&self, base: String, since: u64) -> String {
        let buf = self.env().lock();
        let new = (buf.total.saturating_sub(since) as usize).min(buf.records.len());
        let n = if new == 0 { ERROR_LOG_FALLBACK_LINES.min(buf.records.len()) } else { new.min(ERROR_LOG_LINES) };
        if n == 0 {
            return format!("{base} (the FMU logged nothing)");
        }
        let mut s = base;
        s.push_str(if new == 0 { ". Earlier FMU log:" } else { ". FMU log:" });
        for r in buf.records.iter().skip(buf.records.len() - n) {
            s.push_str("\n  ");
            s.push_str(&r.to_string());
        }
        s
    }

    fn err(&self, call: &str, status: Option<Status>, base: String, since: u64) -> FmiError {
        FmiError::new(call, status, self.with_log(base, since))
    }

    /// Calls `f` with the function table and component and maps the returned status:
    /// OK/Warning/Discard/Pending are returned, Error/Fatal and unknown codes are `Err`.
    fn call(
        &mut self,
        call: &str,
        f: impl FnOnce(&Fmi2Functions, Fmi2Component) -> ffi::Fmi2Status,
    ) -> Result<Status, FmiError> {
        if self.fatal {
            return Err(FmiError::new(
                call,
                Some(Status::Fatal),
                format!("instance `{}` returned fmi2Fatal earlier; no further calls are allowed", self.name),
            ));
        }
        let since = self.log_total();
        let raw = f(&self.fmu.fns, self.comp);
        match Status::from_raw(raw) {
            Some(s @ (Status::Ok | Status::Warning | Status::Discard | Status::Pending)) => Ok(s),
            Some(s) => {
                if s == Status::Fatal {
                    self.fatal = true;
                }
                Err(self.err(call, Some(s), format!("instance `{}`", self.name), since))
            }
            None => Err(self.err(call, None, format!("instance `{}`: invalid status code {raw}", self.name), since)),
        }
    }

    /// Like `call`, but Discard and Pending are errors too.
    fn call_ok(
        &mut self,
        call: &str,
        f: impl FnOnce(&Fmi2Functions, Fmi2Component) -> ffi::Fmi2Status,
    ) -> Result<(), FmiError> {
        let since = self.log_total();
        match self.call(call, f)? {
            Status::Ok | Status::Warning => Ok(()),
            s => Err(self.err(call, Some(s), format!("instance `{}`", self.name), since)),
        }
    }

    fn check_len(&self, call: &str, nvr: usize, nval: usize) -> Result<(), FmiError> {
        if nvr == nval {
            Ok(())
        } else {
            Err(FmiError::new(call, None, format!("{nvr} value references but {nval} values")))
        }
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Result<(), FmiError> {
        let cats = categories
            .iter()
            .map(|c| CString::new(*c))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| FmiError::new("fmi2SetDebugLogging", None, "category contains a NUL byte"))?;
        let ptrs: Vec<ffi::Fmi2String> = cats.iter().map(|c| c.as_ptr()).collect();
        let on = if logging_on { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: valid component, `ptrs` holds `len` valid strings.
        self.call_ok("fmi2SetDebugLogging", |f, c| unsafe { (f.set_debug_logging)(c, on, ptrs.len(), ptrs.as_ptr()) })
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), FmiError> {
        let (td, tol) = tolerance.map_or((FMI2_FALSE, 0.0), |t| (FMI2_TRUE, t));
        let (sd, stp) = stop.map_or((FMI2_FALSE, 0.0), |t| (FMI2_TRUE, t));
        // SAFETY: valid component.
        self.call_ok("fmi2SetupExperiment", |f, c| unsafe { (f.setup_experiment)(c, td, tol, start, sd, stp) })
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: valid component.
        self.call_ok("fmi2EnterInitializationMode", |f, c| unsafe { (f.enter_initialization_mode)(c) })
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiError> {
        // SAFETY: valid component.
        self.call_ok("fmi2ExitInitializationMode", |f, c| unsafe { (f.exit_initialization_mode)(c) })
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        // SAFETY: valid component.
        self.call_ok("fmi2Terminate", |f, c| unsafe { (f.terminate)(c) })
    }

    /// `fmi2Reset`: back to the instantiated state (saved states stay valid handles).
    pub fn reset(&mut self) -> Result<(), FmiError> {
        // SAFETY: valid component.
        self.call_ok("fmi2Reset", |f, c| unsafe { (f.reset)(c) })
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32]) -> Result<Vec<f64>, FmiError> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: `out` has room for `vrs.len()` values.
        self.call_ok("fmi2GetReal", |f, c| unsafe { (f.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) })?;
        Ok(out)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32]) -> Result<Vec<i32>, FmiError> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: `out` has room for `vrs.len()` values.
        self.call_ok("fmi2GetInteger", |f, c| unsafe {
            (f.get_integer)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })?;
        Ok(out)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32]) -> Result<Vec<bool>, FmiError> {
        let mut out = vec![FMI2_FALSE; vrs.len()];
        // SAFETY: `out` has room for `vrs.len()` values.
        self.call_ok("fmi2GetBoolean", |f, c| unsafe {
            (f.get_boolean)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })?;
        Ok(out.into_iter().map(|b| b != FMI2_FALSE).collect())
    }

    /// `fmi2GetString` (the strings are copied at once; NULL reads as "").
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, FmiError> {
        let mut out: Vec<ffi::Fmi2String> = vec![ptr::null(); vrs.len()];
        // SAFETY: `out` has room for `vrs.len()` pointers.
        self.call_ok("fmi2GetString", |f, c| unsafe { (f.get_string)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) })?;
        // SAFETY: the FMU returns NULL or valid strings, valid until the next call on it.
        Ok(out.into_iter().map(|p| unsafe { ffi_str(p) }).collect())
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmiError> {
        self.check_len("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: both arrays have `vrs.len()` elements.
        self.call_ok("fmi2SetReal", |f, c| unsafe { (f.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiError> {
        self.check_len("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: both arrays have `vrs.len()` elements.
        self.call_ok("fmi2SetInteger", |f, c| unsafe { (f.set_integer)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmiError> {
        self.check_len("fmi2SetBoolean", vrs.len(), values.len())?;
        let raw: Vec<ffi::Fmi2Boolean> = values.iter().map(|&b| if b { FMI2_TRUE } else { FMI2_FALSE }).collect();
        // SAFETY: both arrays have `vrs.len()` elements.
        self.call_ok("fmi2SetBoolean", |f, c| unsafe { (f.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr()) })
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmiError> {
        self.check_len("fmi2SetString", vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|s| CString::new(*s))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| FmiError::new("fmi2SetString", None, "value contains a NUL byte"))?;
        let ptrs: Vec<ffi::Fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: both arrays have `vrs.len()` elements; the strings outlive the call.
        self.call_ok("fmi2SetString", |f, c| unsafe { (f.set_string)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) })
    }

    /// `fmi2DoStep`: `Ok(Status::Ok | Warning | Discard | Pending)`; Error and Fatal are `Err`.
    pub fn do_step(&mut self, t: f64, h: f64, no_set_prior: bool) -> Result<Status, FmiError> {
        let nsp = if no_set_prior { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: valid component.
        self.call("fmi2DoStep", |f, c| unsafe { (f.do_step)(c, t, h, nsp) })
    }

    /// `fmi2CancelStep`.
    pub fn cancel_step(&mut self) -> Result<(), FmiError> {
        // SAFETY: valid component.
        self.call_ok("fmi2CancelStep", |f, c| unsafe { (f.cancel_step)(c) })
    }

    /// `fmi2GetStatus(fmi2DoStepStatus)`.
    pub fn do_step_status(&mut self) -> Result<Status, FmiError> {
        let mut v: ffi::Fmi2Status = 0;
        // SAFETY: valid out pointer.
        self.call_ok("fmi2GetStatus", |f, c| unsafe { (f.get_status)(c, 0, &mut v) })?;
        Status::from_raw(v).ok_or_else(|| FmiError::new("fmi2GetStatus", None, format!("invalid status code {v}")))
    }

    /// `fmi2GetStringStatus(fmi2PendingStatus)`.
    pub fn pending_status(&mut self) -> Result<String, FmiError> {
        let mut v: ffi::Fmi2String = ptr::null();
        // SAFETY: valid out pointer; the string is copied at once.
        self.call_ok("fmi2GetStringStatus", |f, c| unsafe { (f.get_string_status)(c, 1, &mut v) })?;
        // SAFETY: NULL or a valid string.
        Ok(unsafe { ffi_str(v) })
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Result<f64, FmiError> {
        let mut v = 0.0;
        // SAFETY: valid out pointer.
        self.call_ok("fmi2GetRealStatus", |f, c| unsafe { (f.get_real_status)(c, 2, &mut v) })?;
        Ok(v)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&mut self) -> Result<bool, FmiError> {
        let mut v = FMI2_FALSE;
        // SAFETY: valid out pointer.
        self.call_ok("fmi2GetBooleanStatus", |f, c| unsafe { (f.get_boolean_status)(c, 3, &mut v) })?;
        Ok(v != FMI2_FALSE)
    }

    /// `fmi2GetIntegerStatus(kind)` (FMI 2.0 defines no integer status; for completeness).
    pub fn integer_status(&mut self, kind: i32) -> Result<i32, FmiError> {
        let mut v = 0;
        // SAFETY: valid out pointer.
        self.call_ok("fmi2GetIntegerStatus", |f, c| unsafe { (f.get_integer_status)(c, kind, &mut v) })?;
        Ok(v)
    }

    /// `fmi2SetRealInputDerivatives`.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Result<(), FmiError> {
        let call = "fmi2SetRealInputDerivatives";
        self.check_len(call, vrs.len(), orders.len())?;
        self.check_len(call, vrs.len(), values.len())?;
        // SAFETY: all arrays have `vrs.len()` elements.
        self.call_ok(call, |f, c| unsafe {
            (f.set_real_input_derivatives)(c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), values.as_ptr())
        })
    }

    /// `fmi2GetRealOutputDerivatives`.
    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32]) -> Result<Vec<f64>, FmiError> {
        let call = "fmi2GetRealOutputDerivatives";
        self.check_len(call, vrs.len(), orders.len())?;
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: all arrays have `vrs.len()` elements.
        self.call_ok(call, |f, c| unsafe {
            (f.get_real_output_derivatives)(c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), out.as_mut_ptr())
        })?;
        Ok(out)
    }

    /// `fmi2GetDirectionalDerivative`: d(unknowns) for a seed `dv_known` on `known`.
    pub fn get_directional_derivative(
        &mut self,
        unknown: &[u32],
        known: &[u32],
        dv_known: &[f64],
    ) -> Result<Vec<f64>, FmiError> {
        let call = "fmi2GetDirectionalDerivative";
        self.check_len(call, known.len(), dv_known.len())?;
        let mut out = vec![0.0; unknown.len()];
        // SAFETY: array lengths as passed.
        self.call_ok(call, |f, c| unsafe {
            (f.get_directional_derivative)(
                c,
                unknown.as_ptr(),
                unknown.len(),
                known.as_ptr(),
                known.len(),
                dv_known.as_ptr(),
                out.as_mut_ptr(),
            )
        })?;
        Ok(out)
    }

    fn require(&self, call: &str, flag: bool, what: &str) -> Result<(), FmiError> {
        if flag {
            Ok(())
        } else {
            Err(FmiError::new(call, None, format!("FMU `{}` does not declare {what}=\"true\"", self.fmu.md.model_name)))
        }
    }

    fn check_state(&self, call: &str, s: &FmuState) -> Result<(), FmiError> {
        if s.owner != self.id {
            return Err(FmiError::new(call, None, format!("the FMU state was not made by instance `{}`", self.name)));
        }
        if !self.states.contains(&s.ptr) {
            return Err(FmiError::new(call, None, "the FMU state was already freed"));
        }
        Ok(())
    }

    fn register_state(&mut self, call: &str, p: ffi::Fmi2FmuState) -> Result<FmuState, FmiError> {
        if p.is_null() {
            return Err(FmiError::new(call, None, format!("instance `{}` returned a NULL FMU state", self.name)));
        }
        self.states.push(p as usize);
        Ok(FmuState { ptr: p as usize, owner: self.id })
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_fmu_state(&mut self) -> Result<FmuState, FmiError> {
        let call = "fmi2GetFMUstate";
        self.require(call, self.fmu.md.can_get_and_set_fmu_state, "canGetAndSetFMUstate")?;
        let mut p: ffi::Fmi2FmuState = ptr::null_mut();
        // SAFETY: NULL on entry asks the FMU for a new state.
        self.call_ok(call, |f, c| unsafe { (f.get_fmu_state)(c, &mut p) })?;
        self.register_state(call, p)
    }

    /// `fmi2GetFMUstate` overwriting the existing state `s` (no new allocation in most FMUs).
    pub fn update_fmu_state(&mut self, s: &mut FmuState) -> Result<(), FmiError> {
        let call = "fmi2GetFMUstate";
        self.check_state(call, s)?;
        let mut p = s.ptr as ffi::Fmi2FmuState;
        // SAFETY: `p` is a live state of this instance.
        let r = self.call_ok(call, |f, c| unsafe { (f.get_fmu_state)(c, &mut p) });
        if !p.is_null() && p as usize != s.ptr {
            let i = self.states.iter().position(|&q| q == s.ptr).expect("checked above");
            self.states[i] = p as usize;
            s.ptr = p as usize;
        }
        r
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, s: &FmuState) -> Result<(), FmiError> {
        let call = "fmi2SetFMUstate";
        self.check_state(call, s)?;
        let p = s.ptr as ffi::Fmi2FmuState;
        // SAFETY: `p` is a live state of this instance.
        self.call_ok(call, |f, c| unsafe { (f.set_fmu_state)(c, p) })
    }

    /// `fmi2FreeFMUstate`. (States not freed explicitly are freed when the instance is dropped.)
    pub fn free_fmu_state(&mut self, s: FmuState) -> Result<(), FmiError> {
        let call = "fmi2FreeFMUstate";
        self.check_state(call, &s)?;
        let mut p = s.ptr as ffi::Fmi2FmuState;
        self.states.retain(|&q| q != s.ptr);
        // SAFETY: `p` is a live state of this instance, removed from the registry above.
        self.call_ok(call, |f, c| unsafe { (f.free_fmu_state)(c, &mut p) })
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_fmu_state(&mut self, s: &FmuState) -> Result<Vec<u8>, FmiError> {
        let call = "fmi2SerializeFMUstate";
        self.require(call, self.fmu.md.can_serialize_fmu_state, "canSerializeFMUstate")?;
        self.check_state(call, s)?;
        let p = s.ptr as ffi::Fmi2FmuState;
        let mut size = 0usize;
        // SAFETY: valid state and out pointer.
        self.call_ok("fmi2SerializedFMUstateSize", |f, c| unsafe { (f.serialized_fmu_state_size)(c, p, &mut size) })?;
        let mut buf = vec![0u8; size];
        // SAFETY: `buf` has `size` bytes.
        self.call_ok(call, |f, c| unsafe {
            (f.serialize_fmu_state)(c, p, buf.as_mut_ptr() as *mut ffi::Fmi2Byte, size)
        })?;
        Ok(buf)
    }

    /// `fmi2DeSerializeFMUstate` into a new state of this instance.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState, FmiError> {
        let call = "fmi2DeSerializeFMUstate";
        self.require(call, self.fmu.md.can_serialize_fmu_state, "canSerializeFMUstate")?;
        let mut p: ffi::Fmi2FmuState = ptr::null_mut();
        // SAFETY: `bytes` is valid for its length; NULL on entry asks for a new state.
        self.call_ok(call, |f, c| unsafe {
            (f.deserialize_fmu_state)(c, bytes.as_ptr() as *const ffi::Fmi2Byte, bytes.len(), &mut p)
        })?;
        self.register_state(call, p)
    }
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("model", &self.fmu.md.model_identifier)
            .field("states", &self.states.len())
            .field("fatal", &self.fatal)
            .finish()
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.fatal {
            // No FMI call is allowed after fmi2Fatal; the FMU may still hold the environment
            // and callback pointers, so they are leaked rather than freed.
            return;
        }
        if !self.comp.is_null() {
            let fns = &self.fmu.fns;
            for p in std::mem::take(&mut self.states) {
                let mut p = p as ffi::Fmi2FmuState;
                // SAFETY: live state of this instance; errors cannot be reported from drop.
                unsafe { (fns.free_fmu_state)(self.comp, &mut p) };
            }
            // SAFETY: valid component, freed exactly once.
            unsafe { (fns.free_instance)(self.comp) };
        }
        // SAFETY: allocated with Box in `new`; the FMU instance that used them is gone.
        unsafe {
            drop(Box::from_raw(self.callbacks.as_ptr()));
            drop(Box::from_raw(self.env.as_ptr()));
        }
    }
}
