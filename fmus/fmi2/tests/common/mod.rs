//! Shared test fixtures: a toy model (Dahlquist with input, `x' = -k x + u`, exact over each step) with
//! deliberate failure modes, and a capturing logger.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use fmi2::ffi::*;
use fmi2::{Bool, Context, FmuError, FmuModel, Handle, Int, Real, Str, TableBuilder, ValueRef, Values, Variable};
use serde::{Deserialize, Serialize};

/// Value references of the toy table.
#[derive(Debug, Clone, Copy)]
pub struct Vr {
    pub time: Real,
    pub k: Real,
    pub x0: Real,
    pub g: Real,
    pub h_max: Real,
    pub fail_mode: Int,
    pub label: Str,
    pub enabled: Bool,
    pub u: Real,
    pub n: Int,
    pub x: Real,
    pub y: Real,
    pub r: [Real; 3],
    pub steps: Int,
    pub positive: Bool,
    pub label_len: Int,
    pub x_init: Real,
}

/// A raw value reference for the C-level driver below, which also sends wrong ones on purpose.
pub trait Raw: Copy {
    fn raw(self) -> u32;
}
impl<T> Raw for Handle<T> {
    fn raw(self) -> u32 {
        self.vr().0
    }
}
impl Raw for ValueRef {
    fn raw(self) -> u32 {
        self.0
    }
}
impl Raw for u32 {
    fn raw(self) -> u32 {
        self
    }
}

/// failMode values.
pub const FAIL_NONE: i32 = 0;
pub const FAIL_STEP_ERROR: i32 = 1;
pub const FAIL_STEP_PANIC: i32 = 2;
pub const FAIL_STEP_WARN: i32 = 3;
pub const FAIL_RESTORE_ERROR: i32 = 4;
pub const FAIL_INIT_PANIC: i32 = 5;

pub fn table() -> (Vec<Variable>, Vr) {
    let mut b = TableBuilder::new();
    let time = b.time();
    let k = b.param_real("k", 1.0, Some("1/s"), "Decay rate (> 0)");
    b.with_min_max(k, 0.0, 1e3);
    let x0 = b.param_real("x0", 1.0, Some("m"), "Initial state");
    let g = b.param_real("g", 0.5, Some("1"), "Feedthrough gain <y = x + g*u>");
    b.tunable(g);
    let h_max = b.param_real("hMax", 1.0, Some("s"), "Largest accepted step; larger steps are discarded");
    let fail_mode = b.param_integer(
        "failMode",
        0,
        "0 none, 1 step error, 2 step panic, 3 step warning, 4 restore error, 5 initialize panic",
    );
    let label = b.param_string("label", "toy & \"friends\"", "A string parameter");
    let enabled = b.param_boolean("enabled", true, "Integrate x");
    let u = b.input_real("u", 0.0, Some("m/s"), "Input rate");
    let n = b.input_integer("n", 1, "An integer input (echoed nowhere)");
    let x = b.output_real("x", Some("m"), "State");
    let y = b.output_real("y", Some("m"), "x + g*u (direct feedthrough of u)");
    b.feedthrough(y, &[u.vr()]);
    let r = b.output_reals::<3>("r", Some("m"), "(x, 2x, 3x)");
    let steps = b.output_integer("steps", "Number of steps taken");
    let positive = b.output_boolean("positive", "x > 0");
    let label_len = b.output_integer("labelLen", "Length of the label cache (-1 if not attached)");
    let x_init = b.calculated_param_real("xInit", Some("m"), "x at start (calculated parameter)");
    let vr = Vr { time, k, x0, g, h_max, fail_mode, label, enabled, u, n, x, y, r, steps, positive, label_len, x_init };
    (b.finish(), vr)
}

pub fn vr() -> Vr {
    table().1
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Toy {
    pub x: f64,
    pub steps: i32,
    /// Not serialized: re-attached by `restored` (stands for a loaded resource file).
    #[serde(skip)]
    pub label_cache: Option<String>,
    #[serde(skip)]
    pub resources: Option<PathBuf>,
}

impl Toy {
    fn write_outputs(&self, v: &mut Values) {
        let r = vr();
        v.set_real(r.x, self.x);
        v.set_real(r.y, self.x + v.real(r.g) * v.real(r.u));
        v.set_reals(&r.r, [self.x, 2.0 * self.x, 3.0 * self.x]);
        v.set_integer(r.steps, self.steps);
        v.set_boolean(r.positive, self.x > 0.0);
        v.set_integer(r.label_len, self.label_cache.as_ref().map_or(-1, |s| s.len() as i32));
    }
}

impl FmuModel for Toy {
    const MODEL_IDENTIFIER: &'static str = "ToyDahlquist";
    const MODEL_NAME: &'static str = "Toy Dahlquist <test>";
    const DESCRIPTION: &'static str = "x' = -k x + u; test model of the fmi2 layer";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 10.0, 0.1);

    fn variables() -> Vec<Variable> {
        table().0
    }

    fn new(resources: Option<PathBuf>) -> Self {
        Toy { x: 0.0, steps: 0, label_cache: None, resources }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let r = vr();
        if v.integer(r.fail_mode) == FAIL_INIT_PANIC {
            panic!("failMode = 5 asks initialize to panic");
        }
        let k = v.real(r.k);
        if k <= 0.0 {
            return Err(FmuError::Error(format!("parameter \"k\" = {k} must be > 0")));
        }
        if v.real(r.h_max) <= 0.0 {
            return Err(FmuError::Error(format!("parameter \"hMax\" = {} must be > 0", v.real(r.h_max))));
        }
        self.x = v.real(r.x0);
        self.steps = 0;
        self.label_cache = Some(v.string(r.label).to_string());
        v.set_real(r.x_init, self.x);
        self.write_outputs(v);
        ctx.log_info("initialized");
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        let r = vr();
        match v.integer(r.fail_mode) {
            FAIL_STEP_ERROR => return Err(FmuError::Error("failMode = 1 asks for an error".into())),
            FAIL_STEP_PANIC => panic!("failMode = 2 asks for a panic"),
            FAIL_STEP_WARN => ctx.log_warning("failMode = 3 asks for a warning"),
            _ => {}
        }
        let h_max = v.real(r.h_max);
        if h > h_max {
            // Scribble over model and values first: the layer must roll both back.
            self.x = f64::NAN;
            self.steps = -999;
            v.set_real(r.x, f64::NAN);
            return Err(FmuError::Discard(format!("h = {h} exceeds parameter \"hMax\" = {h_max}")));
        }
        if v.boolean(r.enabled) {
            let k = v.real(r.k);
            let u = v.real(r.u);
            let e = (-k * h).exp();
            self.x = self.x * e + u / k * (1.0 - e);
        }
        self.steps += 1;
        self.write_outputs(v);
        Ok(())
    }

    fn restored(&mut self, v: &Values, _ctx: &mut Context) -> Result<(), FmuError> {
        if v.integer(vr().fail_mode) == FAIL_RESTORE_ERROR {
            return Err(FmuError::Error("failMode = 4 asks restore to fail".into()));
        }
        self.label_cache = Some(v.string(vr().label).to_string());
        Ok(())
    }
}

// ------------------------------------------------------------------ logger capture

#[derive(Debug, Clone)]
pub struct LogMsg {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub format: String,
    pub message: String,
}

unsafe fn s(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Non-variadic receiver for the layer's `logger(env, name, status, category, "%s", msg)` calls.
/// On x86_64 SysV and AArch64 Linux, a variadic call whose arguments are all pointers/ints is ABI-compatible
/// with this fixed-arity callee (fmpy's ctypes logger relies on the same), so the test can capture messages
/// without a C shim.
unsafe extern "C" fn capture(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let log = unsafe { &*(env as *const Mutex<Vec<LogMsg>>) };
    let m =
        unsafe { LogMsg { instance: s(name), status, category: s(category), format: s(format), message: s(message) } };
    log.lock().unwrap().push(m);
}

/// Callbacks with a capturing logger; keep it alive as long as its instances.
pub struct Logs {
    pub log: Box<Mutex<Vec<LogMsg>>>,
}

impl Logs {
    pub fn new() -> Self {
        Logs { log: Box::new(Mutex::new(Vec::new())) }
    }

    pub fn callbacks(&self) -> Fmi2CallbackFunctions {
        // SAFETY: see `capture`.
        let logger: Fmi2CallbackLogger = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char),
                Fmi2CallbackLogger,
            >(capture)
        };
        Fmi2CallbackFunctions {
            logger: Some(logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: &*self.log as *const Mutex<Vec<LogMsg>> as *mut c_void,
        }
    }

    pub fn take(&self) -> Vec<LogMsg> {
        std::mem::take(&mut *self.log.lock().unwrap())
    }

    /// All messages so far, joined (for `contains` checks).
    pub fn text(&self) -> String {
        self.log.lock().unwrap().iter().map(|m| format!("[{}|{}] {}\n", m.status, m.category, m.message)).collect()
    }

    pub fn clear(&self) {
        self.log.lock().unwrap().clear();
    }
}

pub fn guid_c() -> CString {
    CString::new(fmi2::guid::<Toy>()).unwrap()
}

pub const OK: Fmi2Status = 0;
pub const WARNING: Fmi2Status = 1;
pub const DISCARD: Fmi2Status = 2;
pub const ERROR: Fmi2Status = 3;
pub const FATAL: Fmi2Status = 4;

// ------------------------------------------------------------------ safe driver over `fmi2::export`

use fmi2::export as e;

/// One instance of `Toy` driven through the generic export functions, with its own captured log.
pub struct Fmu {
    pub c: Fmi2Component,
    pub logs: Logs,
}

impl Fmu {
    pub fn new(name: &str) -> Fmu {
        Self::with_uri(name, Some("file:///tmp/toy/resources/"))
    }

    pub fn with_uri(name: &str, uri: Option<&str>) -> Fmu {
        let logs = Logs::new();
        let c = instantiate(&logs, name, FMI2_COSIMULATION, &fmi2::guid::<Toy>(), uri, true);
        assert!(!c.is_null(), "instantiate failed: {}", logs.text());
        Fmu { c, logs }
    }

    pub fn inst(&self) -> &fmi2::Instance<Toy> {
        unsafe { &*(self.c as *const fmi2::Instance<Toy>) }
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Fmi2Status {
        unsafe { e::setup_experiment::<Toy>(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub fn enter(&self) -> Fmi2Status {
        unsafe { e::enter_initialization_mode::<Toy>(self.c) }
    }
    pub fn exit(&self) -> Fmi2Status {
        unsafe { e::exit_initialization_mode::<Toy>(self.c) }
    }
    /// setup(0, stop) + enter + exit, all OK.
    pub fn init(&self, stop: Option<f64>) {
        assert_eq!(self.setup(0.0, stop), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{}", self.logs.text());
    }
    pub fn step(&self, tc: f64, h: f64) -> Fmi2Status {
        unsafe { e::do_step::<Toy>(self.c, tc, h, 1) }
    }
    pub fn terminate(&self) -> Fmi2Status {
        unsafe { e::terminate::<Toy>(self.c) }
    }
    pub fn reset(&self) -> Fmi2Status {
        unsafe { e::reset::<Toy>(self.c) }
    }
    pub fn get_reals(&self, vrs: &[impl Raw]) -> (Fmi2Status, Vec<f64>) {
        let v: Vec<u32> = vrs.iter().map(|x| x.raw()).collect();
        let mut out = vec![f64::NAN; v.len()];
        let s = unsafe { e::get_real::<Toy>(self.c, v.as_ptr(), v.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn real(&self, vr: impl Raw) -> f64 {
        let (s, v) = self.get_reals(&[vr]);
        assert!(s <= WARNING, "get_real({}) -> {s}: {}", vr.raw(), self.logs.text());
        v[0]
    }
    pub fn set_reals(&self, vrs: &[impl Raw], vals: &[f64]) -> Fmi2Status {
        let v: Vec<u32> = vrs.iter().map(|x| x.raw()).collect();
        unsafe { e::set_real::<Toy>(self.c, v.as_ptr(), v.len(), vals.as_ptr()) }
    }
    pub fn get_int(&self, vr: impl Raw) -> (Fmi2Status, i32) {
        let mut out = -12345;
        let s = unsafe { e::get_integer::<Toy>(self.c, &vr.raw(), 1, &mut out) };
        (s, out)
    }
    pub fn set_int(&self, vr: impl Raw, x: i32) -> Fmi2Status {
        unsafe { e::set_integer::<Toy>(self.c, &vr.raw(), 1, &x) }
    }
    pub fn get_bool(&self, vr: impl Raw) -> (Fmi2Status, Fmi2Boolean) {
        let mut out = -7;
        let s = unsafe { e::get_boolean::<Toy>(self.c, &vr.raw(), 1, &mut out) };
        (s, out)
    }
    pub fn set_bool(&self, vr: impl Raw, x: bool) -> Fmi2Status {
        unsafe { e::set_boolean::<Toy>(self.c, &vr.raw(), 1, &(x as i32)) }
    }
    pub fn get_string(&self, vr: impl Raw) -> (Fmi2Status, Option<String>) {
        let mut p: Fmi2String = std::ptr::null();
        let s = unsafe { e::get_string::<Toy>(self.c, &vr.raw(), 1, &mut p) };
        let t = (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        (s, t)
    }
    pub fn set_string(&self, vr: impl Raw, x: &str) -> Fmi2Status {
        let cs = CString::new(x).unwrap();
        let p = cs.as_ptr();
        unsafe { e::set_string::<Toy>(self.c, &vr.raw(), 1, &p) }
    }
    pub fn get_state(&self) -> (Fmi2Status, Fmi2FmuState) {
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        let s = unsafe { e::get_fmu_state::<Toy>(self.c, &mut st) };
        (s, st)
    }
    pub fn set_state(&self, st: Fmi2FmuState) -> Fmi2Status {
        unsafe { e::set_fmu_state::<Toy>(self.c, st) }
    }
    pub fn free_state(&self, st: &mut Fmi2FmuState) -> Fmi2Status {
        unsafe { e::free_fmu_state::<Toy>(self.c, st) }
    }
    pub fn serialize(&self, st: Fmi2FmuState) -> (Fmi2Status, Vec<u8>) {
        let mut n = 0usize;
        let s = unsafe { e::serialized_fmu_state_size::<Toy>(self.c, st, &mut n) };
        if s != OK {
            return (s, vec![]);
        }
        let mut buf = vec![0u8; n];
        let s = unsafe { e::serialize_fmu_state::<Toy>(self.c, st, buf.as_mut_ptr() as *mut Fmi2Byte, n) };
        (s, buf)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (Fmi2Status, Fmi2FmuState) {
        let mut st: Fmi2FmuState = std::ptr::null_mut();
        let s = unsafe {
            e::de_serialize_fmu_state::<Toy>(self.c, bytes.as_ptr() as *const Fmi2Byte, bytes.len(), &mut st)
        };
        (s, st)
    }
    pub fn mode(&self) -> fmi2::Mode {
        self.inst().mode()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { e::free_instance::<Toy>(self.c) }
    }
}

pub fn instantiate(
    logs: &Logs,
    name: &str,
    ty: Fmi2Type,
    guid: &str,
    uri: Option<&str>,
    logging_on: bool,
) -> Fmi2Component {
    let name = CString::new(name).unwrap();
    let guid = CString::new(guid).unwrap();
    let uri = uri.map(|u| CString::new(u).unwrap());
    let cb = logs.callbacks();
    unsafe {
        e::instantiate::<Toy>(
            name.as_ptr(),
            ty,
            guid.as_ptr(),
            uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
            &cb,
            0,
            logging_on as i32,
        )
    }
}

/// Analytic solution of the toy for constant u from x(t0) over h.
pub fn exact(x: f64, k: f64, u: f64, h: f64) -> f64 {
    let e = (-k * h).exp();
    x * e + u / k * (1.0 - e)
}
