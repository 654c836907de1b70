//! Raw FMI 2.0 C types (from `fmi2TypesPlatform.h` / `fmi2FunctionTypes.h`, "default" platform)
//! and the table of all 34 Co-Simulation entry points, resolved once at load time. Public for tools that must call
//! the C API past the [`super::Instance`] wrapper (the workspace's FMI fuzzer, tests/fuzz).

use std::ffi::{c_char, c_void};

use super::FmiError;

// The C types of the FMI 2.0 ABI have one definition in the workspace, in the export layer.
pub use fmi2::ffi::{
    Fmi2Boolean, Fmi2Byte, Fmi2CallbackFunctions, Fmi2Component, Fmi2ComponentEnvironment, Fmi2FmuState, Fmi2Integer,
    Fmi2Real, Fmi2Status, Fmi2StatusKind, Fmi2String, Fmi2Type, Fmi2ValueReference, FMI2_COSIMULATION, FMI2_FALSE,
    FMI2_TRUE,
};

extern "C" {
    // src/fmi/logger.c
    pub fn harness_fmi2_logger(
        env: Fmi2ComponentEnvironment,
        instance_name: Fmi2String,
        status: Fmi2Status,
        category: Fmi2String,
        message: Fmi2String,
        ...
    );
    pub fn harness_fmi2_calloc(nobj: usize, size: usize) -> *mut c_void;
    pub fn harness_fmi2_free(obj: *mut c_void);
}

type C = Fmi2Component;
type Vr = *const Fmi2ValueReference;
type St = Fmi2Status;

macro_rules! fmi2_functions {
    ($($field:ident : $sym:literal : $ty:ty,)*) => {
        /// Every FMI 2.0 CS function, as plain function pointers copied out of the loaded
        /// library. Valid as long as the `libloading::Library` they came from is loaded
        /// (`FmuInner` keeps both together and drops the library last).
        pub struct Fmi2Functions { $(pub $field: $ty,)* }

        /// Number of symbols resolved (34 for FMI 2.0 CS).
        #[allow(dead_code)]
        pub const N_SYMBOLS: usize = [$($sym),*].len();

        impl Fmi2Functions {
            /// Resolves all symbols; the first missing one gives an error naming it.
            ///
            /// # Safety
            /// The returned pointers must not be used after `lib` is unloaded, and the library
            /// must really implement these symbols with the FMI 2.0 signatures.
            pub unsafe fn load(lib: &libloading::Library, lib_path: &std::path::Path) -> Result<Self, FmiError> {
                Ok(Fmi2Functions {
                    $($field: {
                        let sym: libloading::Symbol<$ty> = lib
                            .get(concat!($sym, "\0").as_bytes())
                            .map_err(|e| FmiError::new(
                                "load",
                                None,
                                format!("symbol `{}` not found in {}: {e}", $sym, lib_path.display()),
                            ))?;
                        *sym
                    },)*
                })
            }
        }
    };
}

fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform": unsafe extern "C" fn() -> *const c_char,
    get_version: "fmi2GetVersion": unsafe extern "C" fn() -> *const c_char,
    set_debug_logging: "fmi2SetDebugLogging": unsafe extern "C" fn(C, Fmi2Boolean, usize, *const Fmi2String) -> St,
    instantiate: "fmi2Instantiate": unsafe extern "C" fn(
        Fmi2String, Fmi2Type, Fmi2String, Fmi2String, *const Fmi2CallbackFunctions, Fmi2Boolean, Fmi2Boolean,
    ) -> C,
    free_instance: "fmi2FreeInstance": unsafe extern "C" fn(C),
    setup_experiment: "fmi2SetupExperiment": unsafe extern "C" fn(
        C, Fmi2Boolean, Fmi2Real, Fmi2Real, Fmi2Boolean, Fmi2Real,
    ) -> St,
    enter_initialization_mode: "fmi2EnterInitializationMode": unsafe extern "C" fn(C) -> St,
    exit_initialization_mode: "fmi2ExitInitializationMode": unsafe extern "C" fn(C) -> St,
    terminate: "fmi2Terminate": unsafe extern "C" fn(C) -> St,
    reset: "fmi2Reset": unsafe extern "C" fn(C) -> St,
    get_real: "fmi2GetReal": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Real) -> St,
    get_integer: "fmi2GetInteger": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Integer) -> St,
    get_boolean: "fmi2GetBoolean": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Boolean) -> St,
    get_string: "fmi2GetString": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2String) -> St,
    set_real: "fmi2SetReal": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Real) -> St,
    set_integer: "fmi2SetInteger": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer) -> St,
    set_boolean: "fmi2SetBoolean": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Boolean) -> St,
    set_string: "fmi2SetString": unsafe extern "C" fn(C, Vr, usize, *const Fmi2String) -> St,
    get_fmu_state: "fmi2GetFMUstate": unsafe extern "C" fn(C, *mut Fmi2FmuState) -> St,
    set_fmu_state: "fmi2SetFMUstate": unsafe extern "C" fn(C, Fmi2FmuState) -> St,
    free_fmu_state: "fmi2FreeFMUstate": unsafe extern "C" fn(C, *mut Fmi2FmuState) -> St,
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize": unsafe extern "C" fn(C, Fmi2FmuState, *mut usize) -> St,
    serialize_fmu_state: "fmi2SerializeFMUstate": unsafe extern "C" fn(C, Fmi2FmuState, *mut Fmi2Byte, usize) -> St,
    deserialize_fmu_state: "fmi2DeSerializeFMUstate": unsafe extern "C" fn(
        C, *const Fmi2Byte, usize, *mut Fmi2FmuState,
    ) -> St,
    get_directional_derivative: "fmi2GetDirectionalDerivative": unsafe extern "C" fn(
        C, Vr, usize, Vr, usize, *const Fmi2Real, *mut Fmi2Real,
    ) -> St,
    set_real_input_derivatives: "fmi2SetRealInputDerivatives": unsafe extern "C" fn(
        C, Vr, usize, *const Fmi2Integer, *const Fmi2Real,
    ) -> St,
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives": unsafe extern "C" fn(
        C, Vr, usize, *const Fmi2Integer, *mut Fmi2Real,
    ) -> St,
    do_step: "fmi2DoStep": unsafe extern "C" fn(C, Fmi2Real, Fmi2Real, Fmi2Boolean) -> St,
    cancel_step: "fmi2CancelStep": unsafe extern "C" fn(C) -> St,
    get_status: "fmi2GetStatus": unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Status) -> St,
    get_real_status: "fmi2GetRealStatus": unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Real) -> St,
    get_integer_status: "fmi2GetIntegerStatus": unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Integer) -> St,
    get_boolean_status: "fmi2GetBooleanStatus": unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2Boolean) -> St,
    get_string_status: "fmi2GetStringStatus": unsafe extern "C" fn(C, Fmi2StatusKind, *mut Fmi2String) -> St,
}
