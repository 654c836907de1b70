//! One FMU under test: the unpacked `.fmu` (through the harness importer, which also parses modelDescription.xml),
//! its shared library opened a second time with `libloading`, and every `fmi2*` symbol as a raw C function
//! pointer, so that the fuzzer can pass what an importer's own wrapper never would (NULL pointers, short
//! buffers, foreign handles).

use std::ffi::{c_char, c_void};
use std::path::{Path, PathBuf};

use fmi2::ffi::{
    Fmi2Boolean, Fmi2Byte, Fmi2CallbackFunctions, Fmi2Component, Fmi2FmuState, Fmi2Integer, Fmi2Real, Fmi2Status,
    Fmi2StatusKind, Fmi2String, Fmi2Type, Fmi2ValueReference,
};
use harness::fmi::{Causality, Fmu, ModelDescription, VarType};

type C = Fmi2Component;
type Vr = *const Fmi2ValueReference;
type St = Fmi2Status;

/// Declares [`Api`], the table of the 34 FMI 2.0 CS functions, and its loader.
macro_rules! api {
    ($($field:ident : $sym:literal : $ty:ty,)*) => {
        /// The 34 FMI 2.0 Co-Simulation functions of one library, as raw C function pointers.
        pub struct Api { $(pub $field: $ty,)* }

        impl Api {
            /// # Safety
            /// The pointers must not outlive `lib`, and `lib` must implement the FMI 2.0 signatures.
            pub(crate) unsafe fn load(lib: &libloading::Library) -> Result<Api, String> {
                Ok(Api { $($field: unsafe {
                    *lib.get::<$ty>(concat!($sym, "\0").as_bytes())
                        .map_err(|e| format!("symbol {} not found: {e}", $sym))?
                },)* })
            }
        }
    };
}

api! {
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

/// What the generator and the oracle need to know of one scalar variable.
#[derive(Clone, Debug)]
pub struct Var {
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub start: Option<String>,
}

/// A loaded FMU. Field order is drop order: the function pointers, then our library handle, then the harness
/// `Fmu` (its own handle and the unpacked directory).
pub struct Target {
    pub api: Api,
    _lib: libloading::Library,
    fmu: Fmu,
    pub id: String,
    pub guid: String,
    /// `fmuResourceLocation` of the unpacked folder.
    pub resource_uri: String,
    pub vars: Vec<Var>,
    /// `binaries/linux64/<id>.so` in the unpacked folder.
    pub library: PathBuf,
    /// DefaultExperiment `(start, stop, step)` when declared.
    pub default_experiment: Option<(f64, f64, f64)>,
}

impl Target {
    /// Unpacks and loads `path` (a `.fmu`).
    pub fn load(path: &Path) -> Result<Target, String> {
        let fmu = Fmu::load(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let md: &ModelDescription = fmu.model_description();
        let so: PathBuf = fmu.unzip_dir().join("binaries").join("linux64").join(format!("{}.so", md.model_identifier));
        // SAFETY: the FMU's library, already loaded once by the harness importer; dlopen only adds a reference.
        let lib = unsafe { libloading::Library::new(&so) }.map_err(|e| format!("cannot load {}: {e}", so.display()))?;
        // SAFETY: `api` is dropped before `_lib` (field order).
        let api = unsafe { Api::load(&lib) }.map_err(|e| format!("{}: {e}", so.display()))?;
        let so = so.clone();
        let vars = md
            .variables
            .iter()
            .map(|v| Var { vr: v.value_reference, ty: v.ty, causality: v.causality, start: v.start.clone() })
            .collect();
        Ok(Target {
            api,
            _lib: lib,
            id: md.model_identifier.clone(),
            guid: md.guid.clone(),
            resource_uri: fmu.resource_uri().to_string(),
            default_experiment: md.default_experiment,
            vars,
            library: so,
            fmu,
        })
    }

    /// The unpacked folder (removed when the target is dropped).
    pub fn unzip_dir(&self) -> &Path {
        self.fmu.unzip_dir()
    }

    /// The variable with value reference `vr`, if any.
    pub fn var(&self, vr: u32) -> Option<&Var> {
        self.vars.iter().find(|v| v.vr == vr)
    }

    /// Value references of the variables of type `ty`.
    pub fn vrs_of(&self, ty: VarType) -> Vec<u32> {
        self.vars.iter().filter(|v| same_base(v.ty, ty)).map(|v| v.vr).collect()
    }
}

/// Whether a variable of type `var` is accessed with the functions of type `call` (enumerations use Integer).
pub fn same_base(var: VarType, call: VarType) -> bool {
    let base = |t| if t == VarType::Enumeration { VarType::Integer } else { t };
    base(var) == base(call)
}

/// The `.fmu` files in `dir`, sorted by name; `only` keeps the one with that model identifier.
pub fn fmu_files(dir: &Path, only: Option<&str>) -> Result<Vec<PathBuf>, String> {
    let rd = std::fs::read_dir(dir).map_err(|e| {
        format!("cannot read the FMU folder {}: {e} (build the FMUs first: `cargo xtask fmus`)", dir.display())
    })?;
    let mut v: Vec<PathBuf> = rd
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .filter(|p| only.is_none_or(|id| p.file_stem().is_some_and(|s| s == id)))
        .collect();
    v.sort();
    if v.is_empty() {
        return Err(match only {
            Some(id) => format!("no {id}.fmu in {} (build the FMUs first: `cargo xtask fmus`)", dir.display()),
            None => format!("no .fmu files in {} (build the FMUs first: `cargo xtask fmus`)", dir.display()),
        });
    }
    Ok(v)
}

/// A `void*` that is not NULL and not anything the FMU made: a zeroed, 8-aligned block of 256 bytes, so that an
/// FMU which checks a magic number at the start of its handles reads valid memory.
pub fn foreign_handle() -> *mut c_void {
    static BLOCK: [u64; 32] = [0; 32];
    BLOCK.as_ptr() as *mut c_void
}
