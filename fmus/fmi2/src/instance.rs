//! One FMU instance and its FMI 2.0 Co-Simulation state machine (spec §4.2.4; docs/fmi.md §State machine).
//!
//! States: `instantiated` → `initializationMode` → `stepComplete` ⇄ (`stepFailed`) → `terminated`, plus `error`.
//! `stepInProgress`/`stepCanceled` never occur (synchronous FMU); there is no `fatal` state (a panic is reported
//! as `fmi2Error` and leaves the instance in `error`, from which `fmi2Reset` recovers).
//!
//! * Calls out of order, and bad arguments (unknown vr, wrong type, NaN, bad `tc`/`h`, step past stopTime), are
//!   answered with `fmi2Error` and a log line naming the function and state, **without** changing the state
//!   (like the Reference FMUs).
//! * `FmuError::Error` from the model, or a panic, moves the instance to `error`: only Get*, Get/Set/Free/
//!   (De)Serialize FMUstate, status queries, `fmi2SetDebugLogging`, `fmi2Reset` and `fmi2FreeInstance` remain.
//! * `FmuError::Discard` from `do_step`: model and values are rolled back to their pre-step copies, time stays at
//!   `tc`, the call returns `fmi2Discard` and the state becomes `stepFailed` (Get*, status queries, Get/Set FMUstate,
//!   Reset, Terminate allowed). `fmi2SetFMUstate` returns to the saved state; a state saved in `stepFailed`
//!   restores as `stepComplete` (it holds the rolled-back, consistent pre-step values).
//! * Leniencies: inputs and parameters may be set in `instantiated` and `initializationMode`; without
//!   `fmi2SetupExperiment` the start time is `DEFAULT_EXPERIMENT.0` and there is no stop time; Get* in
//!   `stepComplete` after a Set* returns the stored values (no re-evaluation), where the spec calls it illegal.
//! * Time: `tc` must match the current time within [`TIME_RTOL`] (relative, floor 1 s scale); after a step the
//!   time is `tc + h`. Stop-time policy: with `stopTimeDefined`, a step ending after `stopTime` (beyond the same
//!   tolerance) is rejected with `fmi2Error` and a log line; the instance stays in `stepComplete`.

use std::ffi::CString;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::context::Context;
use crate::ffi::{self, Fmi2CallbackFunctions, Status};
use crate::logger::Logger;
use crate::values::{Scalar, Values};
use crate::variables::{check_table, Causality, Initial, ValueRef, VarType, Variability, Variable};
use crate::{guid, FmuError, FmuModel};

/// Relative tolerance for comparing communication points (`tc` vs current time, step end vs stopTime).
pub const TIME_RTOL: f64 = 1e-10;

/// Reference-FMUs-style closeness of two time instants: `|a-b| <= TIME_RTOL * max(1, |a|, |b|)`.
pub fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= TIME_RTOL * 1f64.max(a.abs()).max(b.abs())
}

/// The state-machine state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl Mode {
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "instantiated",
            Mode::InitializationMode => "initializationMode",
            Mode::StepComplete => "stepComplete",
            Mode::StepFailed => "stepFailed",
            Mode::Terminated => "terminated",
            Mode::Error => "error",
        }
    }
}

use Mode::*;

const GET_MODES: &[Mode] = &[InitializationMode, StepComplete, StepFailed, Terminated, Error];
const SET_MODES: &[Mode] = &[Instantiated, InitializationMode, StepComplete];
const STATUS_MODES: &[Mode] = &[StepComplete, StepFailed, Terminated, Error];

/// A saved FMU state (`fmi2GetFMUstate`): time, mode data, values and the model.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    pub mode: Mode,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub dirty: bool,
    pub values: Values,
    pub model: M,
}

pub(crate) const INSTANCE_MAGIC: u64 = 0x4347_4e43_464d_4932; // "CGNCFMI2"

/// One instance: everything `fmi2Component` points to. `#[repr(C)]` keeps `magic` at offset 0.
#[repr(C)]
pub struct Instance<M: FmuModel> {
    pub(crate) magic: u64,
    pub(crate) logger: Logger,
    resources: Option<PathBuf>,
    vars: Vec<Variable>,
    guid: String,
    mode: Mode,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    /// Values changed since the last `initialize` (Initialization Mode: outputs need recomputing).
    dirty: bool,
    last_step: Status,
    values: Values,
    model: M,
    time_vr: Option<ValueRef>,
    /// Backing store of the pointers returned by the last `fmi2GetString`.
    pub(crate) str_buf: Vec<CString>,
}

fn split_err(e: FmuError) -> (Status, String) {
    match e {
        FmuError::Discard(m) => (Status::Discard, m),
        FmuError::Error(m) => (Status::Error, m),
    }
}

impl<M: FmuModel> Instance<M> {
    /// Build an instance (after `fmi2Instantiate`'s argument checks). Err: the table is invalid.
    pub fn new(
        instance_name: &str,
        resources: Option<PathBuf>,
        callbacks: Option<Fmi2CallbackFunctions>,
        logging_on: bool,
    ) -> Result<Self, String> {
        let vars = M::variables();
        check_table(&vars).map_err(|e| format!("invalid variable table of {}:\n{e}", M::MODEL_IDENTIFIER))?;
        let guid = guid::guid_of(M::MODEL_IDENTIFIER, M::MODEL_NAME, M::DEFAULT_EXPERIMENT, &vars);
        let time_vr = vars.iter().position(|v| v.causality == Causality::Independent).map(|i| ValueRef(i as u32));
        let values = Values::from_table(&vars);
        let model = M::new(resources.clone());
        let mut inst = Instance {
            magic: INSTANCE_MAGIC,
            logger: Logger::new(callbacks, instance_name, logging_on),
            resources,
            vars,
            guid,
            mode: Instantiated,
            time: M::DEFAULT_EXPERIMENT.0,
            start_time: M::DEFAULT_EXPERIMENT.0,
            stop_time: None,
            tolerance: None,
            dirty: true,
            last_step: Status::Ok,
            values,
            model,
            time_vr,
            str_buf: Vec::new(),
        };
        inst.sync_time();
        Ok(inst)
    }

    // ---- accessors (tests, debugging) ----

    pub fn mode(&self) -> Mode {
        self.mode
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }
    pub fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }
    pub fn values(&self) -> &Values {
        &self.values
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }
    pub fn guid(&self) -> &str {
        &self.guid
    }
    pub fn resources(&self) -> Option<&std::path::Path> {
        self.resources.as_deref()
    }
    pub fn logger_mut(&mut self) -> &mut Logger {
        &mut self.logger
    }

    // ---- helpers ----

    fn sync_time(&mut self) {
        if let Some(vr) = self.time_vr {
            *self.values.scalar_mut::<f64>(vr) = self.time;
        }
    }

    /// Log `msg` as an error of `func` and return `Status::Error` (state unchanged).
    pub fn fail(&self, func: &str, msg: &str) -> Status {
        self.logger.log(Status::Error, &format!("{func}: {msg}"));
        Status::Error
    }

    /// Log and enter the `error` state.
    fn enter_error(&mut self, func: &str, msg: &str) -> Status {
        self.mode = Error;
        self.logger.log(Status::Error, &format!("{func}: {msg} (instance is now in state error)"));
        Status::Error
    }

    /// Check that `func` is legal in the current state.
    pub fn require(&self, func: &str, allowed: &[Mode]) -> Result<(), Status> {
        if allowed.contains(&self.mode) {
            Ok(())
        } else {
            let names: Vec<_> = allowed.iter().map(|m| m.name()).collect();
            Err(self
                .fail(func, &format!("illegal call in state {} (allowed in: {})", self.mode.name(), names.join(", "))))
        }
    }

    /// Called by the export wrapper after a panic in `func` was caught.
    pub fn on_panic(&mut self, func: &str, msg: &str) -> Status {
        self.enter_error(func, &format!("internal panic: {msg}"))
    }

    fn run_initialize(&mut self) -> Result<bool, FmuError> {
        let Instance { model, values, logger, resources, .. } = self;
        let mut ctx = Context::attached(resources.as_deref(), logger);
        model.initialize(values, &mut ctx)?;
        Ok(ctx.warned())
    }

    // ---- lifecycle ----

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        const F: &str = "fmi2SetDebugLogging";
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, &e),
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.require(F, &[Instantiated]) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(F, &format!("startTime {start} is not finite"));
        }
        if let Some(t) = stop {
            if !t.is_finite() || t < start {
                return self.fail(F, &format!("stopTime {t} must be finite and >= startTime {start}"));
            }
        }
        self.tolerance = tolerance;
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.sync_time();
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2EnterInitializationMode";
        if let Err(s) = self.require(F, &[Instantiated]) {
            return s;
        }
        self.mode = InitializationMode;
        self.time = self.start_time;
        self.sync_time();
        self.dirty = true;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.require(F, &[InitializationMode]) {
            return s;
        }
        match self.run_initialize().and_then(|w| self.no_nan_output().map(|()| w)) {
            Ok(warned) => {
                self.dirty = false;
                self.mode = StepComplete;
                self.last_step = Status::Ok;
                if warned {
                    Status::Warning
                } else {
                    Status::Ok
                }
            }
            Err(e) => {
                let (_, m) = split_err(e);
                self.enter_error(F, &format!("initialization failed: {m}"))
            }
        }
    }

    pub fn terminate(&mut self) -> Status {
        const F: &str = "fmi2Terminate";
        if let Err(s) = self.require(F, &[StepComplete, StepFailed]) {
            return s;
        }
        self.mode = Terminated;
        Status::Ok
    }

    /// Back to `instantiated` with start values and a fresh model (debug-logging settings are kept).
    pub fn reset(&mut self) -> Status {
        self.model = M::new(self.resources.clone());
        self.values = Values::from_table(&self.vars);
        self.mode = Instantiated;
        self.start_time = M::DEFAULT_EXPERIMENT.0;
        self.time = self.start_time;
        self.stop_time = None;
        self.tolerance = None;
        self.dirty = true;
        self.last_step = Status::Ok;
        self.str_buf.clear();
        self.sync_time();
        Status::Ok
    }

    // ---- values ----

    fn lookup(&self, func: &str, vr: u32, ty: VarType) -> Result<usize, Status> {
        let i = vr as usize;
        let Some(v) = self.vars.get(i) else {
            return Err(
                self.fail(func, &format!("unknown value reference {vr} (the FMU has {} variables)", self.vars.len()))
            );
        };
        if v.ty != ty {
            return Err(self.fail(
                func,
                &format!("variable \"{}\" (vr {vr}) is of type {}, not {}", v.name, v.ty.xml_name(), ty.xml_name()),
            ));
        }
        Ok(i)
    }

    fn settable(&self, v: &Variable) -> bool {
        let exact = v.effective_initial() == Some(Initial::Exact);
        let approx = v.effective_initial() == Some(Initial::Approx);
        match self.mode {
            Instantiated => {
                v.variability != Variability::Constant && (v.causality == Causality::Input || exact || approx)
            }
            InitializationMode => v.variability != Variability::Constant && (v.causality == Causality::Input || exact),
            StepComplete => {
                v.causality == Causality::Input
                    || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
            }
            _ => false,
        }
    }

    /// Validate a Get* request; in Initialization Mode recompute outputs first if values changed.
    fn prepare_get(&mut self, func: &str, vrs: &[u32], ty: VarType) -> Result<Status, Status> {
        self.require(func, GET_MODES)?;
        let mut computed = false;
        for &vr in vrs {
            let i = self.lookup(func, vr, ty)?;
            computed |= !self.vars[i].is_initial_known();
        }
        if self.mode == InitializationMode && self.dirty && computed {
            // Lazy initialize; on failure stay in Initialization Mode so the master can correct parameters.
            match self.run_initialize() {
                Ok(w) => {
                    self.dirty = false;
                    return Ok(if w { Status::Warning } else { Status::Ok });
                }
                Err(e) => {
                    let (_, m) = split_err(e);
                    return Err(self.fail(func, &format!("computing initial values failed: {m}")));
                }
            }
        }
        Ok(Status::Ok)
    }

    /// Validate a Set* request (all-or-nothing: nothing is stored if any element is rejected).
    fn prepare_set(&self, func: &str, vrs: &[u32], ty: VarType) -> Result<(), Status> {
        self.require(func, SET_MODES)?;
        for &vr in vrs {
            let i = self.lookup(func, vr, ty)?;
            let v = &self.vars[i];
            if !self.settable(v) {
                return Err(self.fail(
                    func,
                    &format!(
                        "variable \"{}\" (vr {vr}, causality={}, variability={}) cannot be set in state {}",
                        v.name,
                        v.causality.xml_name(),
                        v.variability.xml_name(),
                        self.mode.name()
                    ),
                ));
            }
        }
        Ok(())
    }

    fn after_set(&mut self) -> Status {
        if matches!(self.mode, Instantiated | InitializationMode) {
            self.dirty = true;
        }
        Status::Ok
    }

    /// A Get* request for variables of type `T` (`func` names the C function in log lines): validates the state
    /// and every vr, in Initialization Mode recomputes outputs first if values changed, and returns the status
    /// with the values to read and the string buffer that backs `fmi2GetString` pointers. Err: nothing to read.
    pub(crate) fn get<T: Scalar>(
        &mut self,
        func: &str,
        vrs: &[u32],
    ) -> Result<(Status, &Values, &mut Vec<CString>), Status> {
        let s = self.prepare_get(func, vrs, T::TYPE)?;
        Ok((s, &self.values, &mut self.str_buf))
    }

    /// A Set* request for variables of type `T`: all-or-nothing, nothing is stored if the state, a vr, or a
    /// value ([`Scalar::refusal`]: a non-finite Real) is rejected.
    pub(crate) fn set<T: Scalar>(&mut self, func: &str, vrs: &[u32], vals: &[T]) -> Status {
        if let Err(s) = self.prepare_set(func, vrs, T::TYPE) {
            return s;
        }
        for (&vr, x) in vrs.iter().zip(vals) {
            if let Some(why) = x.refusal() {
                let n = &self.vars[vr as usize].name;
                return self.fail(func, &format!("value {x} for variable \"{n}\" (vr {vr}) {why}; nothing stored"));
            }
        }
        for (&vr, x) in vrs.iter().zip(vals) {
            x.clone_into(self.values.scalar_mut::<T>(ValueRef(vr)));
        }
        self.after_set()
    }

    // ---- stepping ----

    pub fn do_step(&mut self, tc: f64, h: f64) -> Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.require(F, &[StepComplete]) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.fail(F, &format!("communication step size h = {h:?} must be finite and > 0"));
        }
        if !(tc.is_finite() && is_close(tc, self.time)) {
            return self
                .fail(F, &format!("currentCommunicationPoint {tc:?} does not match the FMU time {:?}", self.time));
        }
        let end = tc + h;
        if let Some(stop) = self.stop_time {
            if end > stop && !is_close(end, stop) {
                return self.fail(
                    F,
                    &format!("step from {tc:?} with h = {h:?} would end at {end:?}, after stopTime {stop:?}"),
                );
            }
        }
        let backup = (self.model.clone(), self.values.clone());
        let result = {
            let Instance { model, values, logger, resources, .. } = self;
            let mut ctx = Context::attached(resources.as_deref(), logger);
            model.do_step(values, tc, h, &mut ctx).map(|()| ctx.warned())
        };
        // A NaN output is never passed on: the step is discarded and rolled back, as the model's own Discard.
        let result =
            result.and_then(|w| self.no_nan_output().map_err(|e| FmuError::Discard(split_err(e).1)).map(|()| w));
        match result {
            Ok(warned) => {
                self.time = end;
                self.sync_time();
                self.last_step = if warned { Status::Warning } else { Status::Ok };
                self.last_step
            }
            Err(FmuError::Discard(m)) => {
                (self.model, self.values) = backup;
                self.mode = StepFailed;
                self.last_step = Status::Discard;
                self.logger.log(
                    Status::Discard,
                    &format!("{F}: step from {tc:?} with h = {h:?} discarded: {m} (rolled back to t = {tc:?}; state stepFailed)"),
                );
                Status::Discard
            }
            Err(FmuError::Error(m)) => {
                self.last_step = Status::Error;
                self.enter_error(F, &format!("step from {tc:?} with h = {h:?} failed: {m}"))
            }
        }
    }

    /// `Err` naming the first Real output that is NaN (docs/fmi.md §Fuzzing and soak: a huge step size gave
    /// NaN gyro outputs in AttitudeSensors; the layer now refuses such a result for every model).
    fn no_nan_output(&self) -> Result<(), FmuError> {
        let bad = self.vars.iter().enumerate().find(|(i, v)| {
            v.causality == Causality::Output
                && v.ty == VarType::Real
                && self.values.scalar::<f64>(ValueRef(*i as u32)).is_nan()
        });
        match bad {
            Some((i, v)) => Err(FmuError::Error(format!("output \"{}\" (vr {i}) is NaN", v.name))),
            None => Ok(()),
        }
    }

    // ---- status queries ----

    pub fn get_status(&self, kind: ffi::Fmi2StatusKind) -> Result<Status, Status> {
        const F: &str = "fmi2GetStatus";
        self.require(F, STATUS_MODES)?;
        if kind == ffi::FMI2_DO_STEP_STATUS {
            Ok(self.last_step)
        } else {
            Err(self.fail(F, &format!("status kind {kind} is not provided (only fmi2DoStepStatus)")))
        }
    }

    pub fn get_real_status(&self, kind: ffi::Fmi2StatusKind) -> Result<f64, Status> {
        const F: &str = "fmi2GetRealStatus";
        self.require(F, STATUS_MODES)?;
        if kind == ffi::FMI2_LAST_SUCCESSFUL_TIME {
            Ok(self.time)
        } else {
            Err(self.fail(F, &format!("status kind {kind} is not provided (only fmi2LastSuccessfulTime)")))
        }
    }

    /// `fmi2Terminated`: true once the instance cannot continue (state `error` or `terminated`); false after a
    /// Discard, since the rolled-back instance can retry from `tc`.
    pub fn get_boolean_status(&self, kind: ffi::Fmi2StatusKind) -> Result<bool, Status> {
        const F: &str = "fmi2GetBooleanStatus";
        self.require(F, STATUS_MODES)?;
        if kind == ffi::FMI2_TERMINATED {
            Ok(matches!(self.mode, Error | Terminated))
        } else {
            Err(self.fail(F, &format!("status kind {kind} is not provided (only fmi2Terminated)")))
        }
    }

    // ---- FMU state ----

    pub fn get_state(&self) -> Snapshot<M> {
        Snapshot {
            mode: self.mode,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            dirty: self.dirty,
            values: self.values.clone(),
            model: self.model.clone(),
        }
    }

    /// Restore a snapshot, then let the model re-attach resources (`FmuModel::restored`).
    pub fn set_state(&mut self, s: &Snapshot<M>) -> Status {
        const F: &str = "fmi2SetFMUstate";
        self.mode = if s.mode == StepFailed { StepComplete } else { s.mode };
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.dirty = s.dirty;
        self.values = s.values.clone();
        self.model = s.model.clone();
        self.last_step = Status::Ok;
        let r = {
            let Instance { model, values, logger, resources, .. } = self;
            let mut ctx = Context::attached(resources.as_deref(), logger);
            model.restored(values, &mut ctx).map(|()| ctx.warned())
        };
        match r {
            Ok(true) => Status::Warning,
            Ok(false) => Status::Ok,
            Err(e) => {
                let (_, m) = split_err(e);
                self.enter_error(F, &format!("re-attaching the restored state failed: {m}"))
            }
        }
    }

    /// Check a deserialized snapshot against this instance's table.
    pub(crate) fn validate_snapshot(&self, s: &Snapshot<M>) -> Result<(), String> {
        if !s.values.matches(&self.vars) {
            return Err("the values do not match this FMU's variable table".into());
        }
        if !s.time.is_finite() || !s.start_time.is_finite() || s.stop_time.is_some_and(|t| !t.is_finite()) {
            return Err("non-finite time in the state".into());
        }
        Ok(())
    }
}
