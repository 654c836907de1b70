//! One FMU under test: the unpacked `.fmu` (through the harness importer, which also parses modelDescription.xml),
//! its shared library opened a second time with `libloading`, and every `fmi2*` symbol as a raw C function
//! pointer, so that the fuzzer can pass what an importer's own wrapper never would (NULL pointers, short
//! buffers, foreign handles).

use std::ffi::c_void;
use std::path::{Path, PathBuf};

use harness::fmi::{Causality, Fmu, ModelDescription, VarType};

/// The 34 FMI 2.0 Co-Simulation functions of one library, as raw C function pointers: the importer's own table.
pub use harness::fmi::ffi::Fmi2Functions as Api;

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
        let api = unsafe { Api::load(&lib, &so) }.map_err(|e| e.to_string())?;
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
