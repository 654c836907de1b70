//! Generic bodies of the 34 FMI 2.0 CS functions, one per C function, with the C signatures.
//! [`crate::export_fmi2_cs!`] defines the `#[no_mangle]` symbols that call these with the model type.
//!
//! Every function catches panics (a panic becomes `fmi2Error` plus a log line, never an unwind across FFI),
//! returns `fmi2Error` for a NULL or foreign component pointer, and returns `fmi2OK` for `nvr == 0` in the
//! Get*/Set* functions; NULL arrays with `nvr > 0` are errors.
//!
//! # Safety
//! All functions take raw pointers from the master and are `unsafe`: the pointers must be what the FMI 2.0
//! standard says (NULL is tolerated and reported).
#![allow(clippy::missing_safety_doc)] // shared contract stated above

use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi::*;
use crate::instance::{Instance, INSTANCE_MAGIC};
use crate::logger::Logger;
use crate::state::{self, StateBox, STATE_MAGIC};
use crate::values::Scalar;
use crate::variables::ValueRef;
use crate::FmuModel;

const ERROR: Fmi2Status = Status::Error as Fmi2Status;

fn panic_message(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".into()
    }
}

/// The instance behind `c`, or None for NULL / a pointer that is not an instance.
unsafe fn instance<'a, M: FmuModel>(c: Fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    let p = c as *mut Instance<M>;
    // `Instance` is repr(C) with `magic: u64` first.
    if unsafe { *(p as *const u64) } != INSTANCE_MAGIC {
        return None;
    }
    Some(unsafe { &mut *p })
}

/// Run `f` on the instance behind `c` with panic protection.
unsafe fn with<M: FmuModel>(c: Fmi2Component, func: &str, f: impl FnOnce(&mut Instance<M>) -> Status) -> Fmi2Status {
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        eprintln!("{func}: invalid (NULL or foreign) fmi2Component");
        return ERROR;
    };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s.raw(),
        Err(p) => {
            let msg = panic_message(&*p);
            // The closure's borrow ended with the unwind; take a fresh one.
            match unsafe { instance::<M>(c) } {
                Some(inst) => {
                    let _ = catch_unwind(AssertUnwindSafe(|| inst.on_panic(func, &msg)));
                }
                None => eprintln!("{func}: internal panic: {msg}"),
            }
            ERROR
        }
    }
}

/// A slice from a C array; `Err` for NULL with `n > 0`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Result<&'a [T], ()> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(())
    } else {
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Result<&'a mut [T], ()> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(())
    } else {
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

unsafe fn cstr<'a>(p: *const c_char) -> Option<&'a CStr> {
    if p.is_null() {
        None
    } else {
        Some(unsafe { CStr::from_ptr(p) })
    }
}

// ---------------------------------------------------------------- common functions

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetDebugLogging", |inst| {
            let Ok(ptrs) = slice(categories, n) else {
                return inst.fail("fmi2SetDebugLogging", "categories is NULL with nCategories > 0");
            };
            let mut names = Vec::with_capacity(n);
            for &p in ptrs {
                match cstr(p).map(|s| s.to_str()) {
                    Some(Ok(s)) => names.push(s),
                    _ => return inst.fail("fmi2SetDebugLogging", "a category is NULL or not UTF-8"),
                }
            }
            inst.set_debug_logging(logging_on != 0, &names)
        })
    }
}

/// `fmi2Instantiate`: checks fmuType and GUID (log + NULL on mismatch), copies the callbacks by value,
/// decodes the resource URI leniently ([`crate::uri::resource_path`]).
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    crate::pin::pin_library();
    let callbacks = if functions.is_null() { None } else { Some(unsafe { *functions }) };
    let name = unsafe { cstr(instance_name) }.map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let boot = Logger::new(callbacks, &name, logging_on != 0);
    let fail = |m: String| {
        boot.log(Status::Error, &format!("fmi2Instantiate: {m}"));
        std::ptr::null_mut()
    };
    let r = catch_unwind(AssertUnwindSafe(|| unsafe {
        if fmu_type != FMI2_COSIMULATION {
            return fail(format!(
                "fmuType {fmu_type} is not supported: {} is a Co-Simulation FMU (fmi2CoSimulation = 1)",
                M::MODEL_IDENTIFIER
            ));
        }
        let expected = crate::guid::<M>();
        let given = cstr(guid).map(|s| s.to_string_lossy().into_owned());
        if given.as_deref() != Some(expected.as_str()) {
            return fail(format!(
                "GUID {} does not match {expected} (modelDescription.xml and binary are from different builds)",
                given.as_deref().unwrap_or("NULL")
            ));
        }
        let uri = cstr(resource_location).map(|s| s.to_string_lossy().into_owned());
        let resources = uri.as_deref().and_then(crate::uri::resource_path);
        if let (Some(u), None) = (&uri, &resources) {
            boot.log(
                Status::Warning,
                &format!(
                    "fmi2Instantiate: resource location \"{u}\" is not a usable file URI; continuing without resources"
                ),
            );
        }
        match Instance::<M>::new(&name, resources, callbacks, logging_on != 0) {
            Ok(inst) => Box::into_raw(Box::new(inst)) as Fmi2Component,
            Err(e) => fail(e),
        }
    }));
    r.unwrap_or_else(|p| fail(format!("internal panic: {}", panic_message(&*p))))
}

pub unsafe fn free_instance<M: FmuModel>(c: Fmi2Component) {
    unsafe {
        if instance::<M>(c).is_none() {
            if !c.is_null() {
                eprintln!("fmi2FreeInstance: not an instance of {}", M::MODEL_IDENTIFIER);
            }
            return;
        }
        let p = c as *mut Instance<M>;
        (*p).magic = 0;
        let b = Box::from_raw(p);
        let _ = catch_unwind(AssertUnwindSafe(move || drop(b)));
    }
}

pub unsafe fn setup_experiment<M: FmuModel>(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        })
    }
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    unsafe { with::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode()) }
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    unsafe { with::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode()) }
}

pub unsafe fn terminate<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    unsafe { with::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe fn reset<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    unsafe { with::<M>(c, "fmi2Reset", |i| i.reset()) }
}

// ---------------------------------------------------------------- get / set

/// Why a value from the master is refused before any state or table check (only strings can be).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CValueError {
    Null,
    NotUtf8,
}

impl std::fmt::Display for CValueError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            CValueError::Null => "is NULL",
            CValueError::NotUtf8 => "is not valid UTF-8",
        })
    }
}

/// The C side of one base type, for the one generic Get/Set path below (the Rust counterpart of the Reference
/// FMUs' GET_VARIABLES/SET_VARIABLES macros; FMI 2.0 spec §2.1.7): the C element, the function names, and the
/// conversions.
trait CValue: Scalar {
    /// Element of the C value array.
    type C: Copy;
    /// `fmi2Get<Type>`.
    const GET: &'static str;
    /// `fmi2Set<Type>`.
    const SET: &'static str;
    /// Write the values of a successful Get into the master's array. `buf` backs the `fmi2GetString` pointers.
    fn write_out<'a>(vals: impl Iterator<Item = &'a Self>, buf: &mut Vec<CString>, out: &mut [Self::C]);
    /// The model-side value of a master's C value.
    unsafe fn from_c(c: Self::C) -> Result<Self, CValueError>;
}

macro_rules! same_repr {
    ($t:ty, $get:literal, $set:literal) => {
        impl CValue for $t {
            type C = $t;
            const GET: &'static str = $get;
            const SET: &'static str = $set;
            fn write_out<'a>(vals: impl Iterator<Item = &'a Self>, _: &mut Vec<CString>, out: &mut [$t]) {
                for (o, x) in out.iter_mut().zip(vals) {
                    *o = *x;
                }
            }
            unsafe fn from_c(c: $t) -> Result<Self, CValueError> {
                Ok(c)
            }
        }
    };
}

same_repr!(f64, "fmi2GetReal", "fmi2SetReal");
same_repr!(i32, "fmi2GetInteger", "fmi2SetInteger");

impl CValue for bool {
    type C = Fmi2Boolean;
    const GET: &'static str = "fmi2GetBoolean";
    const SET: &'static str = "fmi2SetBoolean";
    fn write_out<'a>(vals: impl Iterator<Item = &'a Self>, _: &mut Vec<CString>, out: &mut [Fmi2Boolean]) {
        for (o, &b) in out.iter_mut().zip(vals) {
            *o = if b { FMI2_TRUE } else { FMI2_FALSE };
        }
    }
    unsafe fn from_c(c: Fmi2Boolean) -> Result<Self, CValueError> {
        Ok(c != 0)
    }
}

impl CValue for String {
    type C = Fmi2String;
    const GET: &'static str = "fmi2GetString";
    const SET: &'static str = "fmi2SetString";
    fn write_out<'a>(vals: impl Iterator<Item = &'a Self>, buf: &mut Vec<CString>, out: &mut [Fmi2String]) {
        buf.clear();
        for t in vals {
            buf.push(CString::new(t.replace('\0', " ")).expect("NULs replaced"));
        }
        for (o, t) in out.iter_mut().zip(buf.iter()) {
            *o = t.as_ptr();
        }
    }
    unsafe fn from_c(p: Fmi2String) -> Result<Self, CValueError> {
        match unsafe { cstr(p) }.map(|s| s.to_str()) {
            Some(Ok(s)) => Ok(s.to_owned()),
            Some(Err(_)) => Err(CValueError::NotUtf8),
            None => Err(CValueError::Null),
        }
    }
}

const NULL_ARRAY: &str = "vr or value array is NULL with nvr > 0";

/// `fmi2Get<Type>` for every type: state and vr checks in [`Instance::get`], then [`CValue::write_out`].
unsafe fn get<M: FmuModel, T: CValue>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, T::GET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let (Ok(vrs), Ok(out)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return inst.fail(T::GET, NULL_ARRAY);
            };
            match inst.get::<T>(T::GET, vrs) {
                Ok((s, values, buf)) => {
                    T::write_out(vrs.iter().map(|&r| values.scalar::<T>(ValueRef(r))), buf, out);
                    s
                }
                Err(s) => s,
            }
        })
    }
}

/// `fmi2Set<Type>` for every type: [`CValue::from_c`] of every value first, then [`Instance::set`].
unsafe fn set<M: FmuModel, T: CValue>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, T::SET, |inst| {
            if nvr == 0 {
                return Status::Ok;
            }
            let (Ok(vrs), Ok(vals)) = (slice(vr, nvr), slice(value, nvr)) else {
                return inst.fail(T::SET, NULL_ARRAY);
            };
            let mut xs = Vec::with_capacity(nvr);
            for (&r, &p) in vrs.iter().zip(vals) {
                match T::from_c(p) {
                    Ok(x) => xs.push(x),
                    Err(e) => return inst.fail(T::SET, &format!("value for vr {r} {e}")),
                }
            }
            inst.set(T::SET, vrs, &xs)
        })
    }
}

pub unsafe fn get_real<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe { get::<M, f64>(c, vr, nvr, value) }
}

pub unsafe fn get_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe { get::<M, i32>(c, vr, nvr, value) }
}

pub unsafe fn get_boolean<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe { get::<M, bool>(c, vr, nvr, value) }
}

/// The returned pointers stay valid until the next `fmi2GetString` on this instance (or its free/reset).
pub unsafe fn get_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe { get::<M, String>(c, vr, nvr, value) }
}

/// Non-finite values are refused (nothing stored).
pub unsafe fn set_real<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe { set::<M, f64>(c, vr, nvr, value) }
}

pub unsafe fn set_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    unsafe { set::<M, i32>(c, vr, nvr, value) }
}

pub unsafe fn set_boolean<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe { set::<M, bool>(c, vr, nvr, value) }
}

/// Strings are copied in; NULL or non-UTF-8 strings are rejected.
pub unsafe fn set_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    unsafe { set::<M, String>(c, vr, nvr, value) }
}

// ---------------------------------------------------------------- FMU state

/// The snapshot behind an `fmi2FMUstate`, if it is one of ours for this model.
unsafe fn state_box<'a, M: FmuModel>(inst: &Instance<M>, s: Fmi2FmuState) -> Option<&'a mut StateBox<M>> {
    if s.is_null() {
        return None;
    }
    let p = s as *mut StateBox<M>;
    unsafe {
        // repr(C): magic at 0, tag at 8, independent of M.
        let head = p as *const u64;
        if *head != STATE_MAGIC || *head.add(1) != state::tag_of(inst.guid()) {
            return None;
        }
        Some(&mut *p)
    }
}

/// Store `snap` into `*slot`: overwrite the state it points to, or allocate a new one.
unsafe fn store_state<M: FmuModel>(
    inst: &Instance<M>,
    slot: *mut Fmi2FmuState,
    snap: crate::instance::Snapshot<M>,
) -> Status {
    unsafe {
        if (*slot).is_null() {
            let b = Box::new(StateBox { magic: STATE_MAGIC, tag: state::tag_of(inst.guid()), snap });
            *slot = Box::into_raw(b) as Fmi2FmuState;
            return Status::Ok;
        }
        match state_box(inst, *slot) {
            Some(b) => {
                b.snap = snap;
                Status::Ok
            }
            None => inst.fail("fmi2GetFMUstate", "*FMUstate is neither NULL nor a state of this FMU"),
        }
    }
}

pub unsafe fn get_fmu_state<M: FmuModel>(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe {
        with::<M>(c, F, |inst| {
            if fmu_state.is_null() {
                return inst.fail(F, "FMUstate pointer is NULL");
            }
            let snap = inst.get_state();
            store_state(inst, fmu_state, snap)
        })
    }
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: Fmi2Component, fmu_state: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    unsafe {
        with::<M>(c, F, |inst| match state_box(inst, fmu_state) {
            Some(b) => {
                let snap = b.snap.clone();
                inst.set_state(&snap)
            }
            None => inst.fail(F, "FMUstate is NULL or not a state of this FMU"),
        })
    }
}

pub unsafe fn free_fmu_state<M: FmuModel>(c: Fmi2Component, fmu_state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    unsafe {
        with::<M>(c, F, |inst| {
            if fmu_state.is_null() || (*fmu_state).is_null() {
                return Status::Ok; // nothing to free
            }
            match state_box(inst, *fmu_state) {
                Some(b) => {
                    b.magic = 0;
                    drop(Box::from_raw(b as *mut StateBox<M>));
                    *fmu_state = std::ptr::null_mut();
                    Status::Ok
                }
                None => inst.fail(F, "FMUstate is not a state of this FMU"),
            }
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    unsafe {
        with::<M>(c, F, |inst| {
            if size.is_null() {
                return inst.fail(F, "size pointer is NULL");
            }
            let Some(b) = state_box(inst, fmu_state) else {
                return inst.fail(F, "FMUstate is NULL or not a state of this FMU");
            };
            match state::serialize(inst, &b.snap) {
                Ok(v) => {
                    *size = v.len();
                    Status::Ok
                }
                Err(e) => inst.fail(F, &e),
            }
        })
    }
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    fmu_state: Fmi2FmuState,
    serialized: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    unsafe {
        with::<M>(c, F, |inst| {
            let Some(b) = state_box(inst, fmu_state) else {
                return inst.fail(F, "FMUstate is NULL or not a state of this FMU");
            };
            let bytes = match state::serialize(inst, &b.snap) {
                Ok(v) => v,
                Err(e) => return inst.fail(F, &e),
            };
            if size < bytes.len() || serialized.is_null() {
                return inst.fail(F, &format!("buffer of {size} bytes is too small or NULL; need {}", bytes.len()));
            }
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), serialized as *mut u8, bytes.len());
            Status::Ok
        })
    }
}

pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    serialized: *const Fmi2Byte,
    size: usize,
    fmu_state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    unsafe {
        with::<M>(c, F, |inst| {
            if fmu_state.is_null() {
                return inst.fail(F, "FMUstate pointer is NULL");
            }
            let Ok(bytes) = slice(serialized as *const u8, size) else {
                return inst.fail(F, "serializedState is NULL");
            };
            match state::deserialize(inst, bytes) {
                Ok(snap) => store_state(inst, fmu_state, snap),
                Err(e) => inst.fail(F, &format!("rejected: {e}")),
            }
        })
    }
}

// ---------------------------------------------------------------- unsupported

unsafe fn unsupported<M: FmuModel>(c: Fmi2Component, func: &str, why: &'static str) -> Fmi2Status {
    unsafe { with::<M>(c, func, |inst| inst.fail(func, &format!("not supported ({why})"))) }
}

pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe { unsupported::<M>(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"") }
}

pub unsafe fn set_real_input_derivatives<M: FmuModel>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe { unsupported::<M>(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"") }
}

pub unsafe fn get_real_output_derivatives<M: FmuModel>(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: usize,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe { unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"") }
}

// ---------------------------------------------------------------- co-simulation

pub unsafe fn do_step<M: FmuModel>(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior: Fmi2Boolean,
) -> Fmi2Status {
    unsafe { with::<M>(c, "fmi2DoStep", |i| i.do_step(current_communication_point, communication_step_size)) }
}

pub unsafe fn cancel_step<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    unsafe { unsupported::<M>(c, "fmi2CancelStep", "fmi2DoStep is synchronous; there is never a step in progress") }
}

macro_rules! status_query {
    ($c:ident, $s:ident, $f:literal, $value:ident, $call:ident, $conv:expr) => {
        unsafe {
            with::<M>($c, $f, |inst| {
                if $value.is_null() {
                    return inst.fail($f, "value pointer is NULL");
                }
                match inst.$call($s) {
                    Ok(v) => {
                        *$value = $conv(v);
                        Status::Ok
                    }
                    Err(e) => e,
                }
            })
        }
    };
}

/// `fmi2DoStepStatus` → status of the last `fmi2DoStep`; other kinds → fmi2Error.
pub unsafe fn get_status<M: FmuModel>(c: Fmi2Component, s: Fmi2StatusKind, value: *mut Fmi2Status) -> Fmi2Status {
    status_query!(c, s, "fmi2GetStatus", value, get_status, |v: Status| v.raw())
}

/// `fmi2LastSuccessfulTime` → current time (end of the last successful step).
pub unsafe fn get_real_status<M: FmuModel>(c: Fmi2Component, s: Fmi2StatusKind, value: *mut Fmi2Real) -> Fmi2Status {
    status_query!(c, s, "fmi2GetRealStatus", value, get_real_status, |v: f64| v)
}

/// No integer status kinds exist in FMI 2.0: always fmi2Error.
pub unsafe fn get_integer_status<M: FmuModel>(
    c: Fmi2Component,
    s: Fmi2StatusKind,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetIntegerStatus", |inst| {
            inst.fail("fmi2GetIntegerStatus", &format!("status kind {s} is not provided (FMI 2.0 defines none)"))
        })
    }
}

/// `fmi2Terminated` → whether the instance can no longer continue.
pub unsafe fn get_boolean_status<M: FmuModel>(
    c: Fmi2Component,
    s: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    status_query!(c, s, "fmi2GetBooleanStatus", value, get_boolean_status, |v: bool| if v {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    })
}

/// `fmi2PendingStatus` is only meaningful for asynchronous FMUs: always fmi2Error.
pub unsafe fn get_string_status<M: FmuModel>(
    c: Fmi2Component,
    s: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe {
        with::<M>(c, "fmi2GetStringStatus", |inst| {
            inst.fail(
                "fmi2GetStringStatus",
                &format!("status kind {s} is not provided (synchronous FMU, nothing pending)"),
            )
        })
    }
}
