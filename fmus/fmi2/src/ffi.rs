//! Raw FMI 2.0 C types of the "default" platform (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Char = c_char;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;
/// `fmi2Status`: OK=0, Warning=1, Discard=2, Error=3, Fatal=4, Pending=5.
pub type Fmi2Status = c_int;
/// `fmi2Type`: ModelExchange=0, CoSimulation=1.
pub type Fmi2Type = c_int;
/// `fmi2StatusKind`: DoStepStatus=0, PendingStatus=1, LastSuccessfulTime=2, Terminated=3.
pub type Fmi2StatusKind = c_int;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
pub const FMI2_COSIMULATION: Fmi2Type = 1;

pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// Typed `fmi2Status`; `as Fmi2Status` gives the C value.
#[repr(i32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The C value.
    pub fn raw(self) -> Fmi2Status {
        self as Fmi2Status
    }
}

/// `fmi2CallbackLogger`: printf-like and variadic. The layer always calls it as
/// `logger(env, instanceName, status, category, "%s", message)`.
pub type Fmi2CallbackLogger =
    unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, ...);
pub type Fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type Fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type Fmi2StepFinished = unsafe extern "C" fn(Fmi2ComponentEnvironment, Fmi2Status);

/// `fmi2CallbackFunctions`; copied by value in `fmi2Instantiate` (the master's struct may not outlive the call).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Option<Fmi2CallbackLogger>,
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<Fmi2StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}
