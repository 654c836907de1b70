//! A thin FMI 2.0 Co-Simulation importer.
//!
//! [`Fmu::load`] unzips an `.fmu` into a private temporary directory, parses
//! `modelDescription.xml`, `dlopen`s `binaries/linux64/<modelIdentifier>.so` and resolves all
//! 34 `fmi2*` functions (a missing one is an error that names it). [`Fmu::instantiate`] gives
//! an [`Instance`] whose methods map one-to-one onto the FMI calls.
//!
//! The archive is not trusted (docs/fmi.md §Hostile FMUs): entries that would land outside the
//! unpack folder, symlinks, zip bombs ([`Limits`]), a missing or foreign binary (its ELF header
//! is checked before `dlopen`), an oversized, malformed or too deeply nested modelDescription,
//! conflicting value references and an unknown `fmiVersion` are refused with a [`Refusal`]
//! naming the cause. The unpack folder is removed on every error, and after the last user.
//!
//! The importer does **not** enforce the FMI state machine itself: calls are passed straight
//! to the FMU, so tests can check that the FMU rejects calls made in the wrong state
//! (e.g. `do_step` before initialization returns `Err` carrying the FMU's log message).
//!
//! Log messages the FMU sends through the `fmi2CallbackLogger` are formatted by a small C
//! shim (`logger.c`, printf-style and variadic) and stored per instance; read them with
//! [`Instance::take_log`]. Every [`FmiError`] from an FMU call also carries the messages the
//! FMU logged during that call (or, if it logged none, its last few messages).
//!
//! Lifetimes: instances and the [`Fmu`] share the unzipped directory and the loaded library
//! through an `Arc`, so the directory (and `resources/`) stays alive until the last instance
//! is dropped, whatever the drop order.

mod elf;
pub mod ffi;
mod instance;
mod model_description;
mod refusal;
pub(crate) mod unpack;

use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use instance::{FmuState, Instance};
pub use model_description::{
    Causality, ModelDescription, ScalarVariable, VarType, MAX_MODEL_DESCRIPTION_BYTES, MAX_XML_DEPTH,
};
pub use refusal::Refusal;
pub use unpack::{Limits, MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_TOTAL_BYTES};

/// `fmi2Status`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

impl Status {
    pub(crate) fn from_raw(s: ffi::Fmi2Status) -> Option<Status> {
        Some(match s {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => return None,
        })
    }

    /// The C enumerator name, e.g. `fmi2Discard`.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One message the FMU sent through `fmi2CallbackLogger` (already printf-formatted).
#[derive(Clone, Debug, PartialEq)]
pub struct LogRecord {
    pub status: Status,
    pub category: String,
    pub message: String,
}

impl fmt::Display for LogRecord {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{}] [{}] {}", self.status, self.category, self.message)
    }
}

/// An error from loading an FMU or from an FMI call.
#[derive(Clone, Debug, PartialEq)]
pub struct FmiError {
    /// The FMI function (e.g. `fmi2DoStep`) or importer step (`load`, `lookup`, ...) that failed.
    pub call: String,
    /// The status the FMU returned, if the failure was a returned status.
    pub status: Option<Status>,
    /// What went wrong, including the FMU's log lines for the failing call.
    pub message: String,
    /// Why the importer refused the archive, when it did (boxed: errors stay small on the happy path).
    refusal: Option<Box<Refusal>>,
}

impl FmiError {
    pub(crate) fn new(call: impl Into<String>, status: Option<Status>, message: impl Into<String>) -> FmiError {
        FmiError { call: call.into(), status, message: message.into(), refusal: None }
    }

    /// The importer refused the archive: the message is the refusal's text.
    pub(crate) fn refused(call: impl Into<String>, refusal: Refusal) -> FmiError {
        FmiError { call: call.into(), status: None, message: refusal.to_string(), refusal: Some(Box::new(refusal)) }
    }

    /// Why the importer refused the archive, if it did; the message then holds the refusal's text.
    pub fn refusal(&self) -> Option<&Refusal> {
        self.refusal.as_deref()
    }
}

impl fmt::Display for FmiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.status {
            Some(s) => write!(f, "{} returned {}: {}", self.call, s, self.message),
            None => write!(f, "{}: {}", self.call, self.message),
        }
    }
}

impl std::error::Error for FmiError {}

/// Platform folder and shared-library suffix under `binaries/`.
#[cfg(all(target_os = "linux", target_pointer_width = "64"))]
const PLATFORM: (&str, &str) = ("linux64", "so");
#[cfg(all(target_os = "macos", target_pointer_width = "64"))]
const PLATFORM: (&str, &str) = ("darwin64", "dylib");
#[cfg(all(target_os = "windows", target_pointer_width = "64"))]
const PLATFORM: (&str, &str) = ("win64", "dll");

/// Shared by an [`Fmu`] and all its instances. Field order matters for drop order: the
/// function table is dropped before the library, the library before the directory.
pub(crate) struct FmuInner {
    pub(crate) fns: ffi::Fmi2Functions,
    pub(crate) md: ModelDescription,
    pub(crate) resource_uri: String,
    _lib: libloading::Library,
    dir: tempfile::TempDir,
}

/// A loaded FMU: the unzipped directory, the loaded library and the parsed model description.
///
/// `Send + Sync`: it is immutable after loading and holds only plain data, function pointers
/// and a `libloading::Library` (itself `Send + Sync`).
#[derive(Clone)]
pub struct Fmu {
    inner: Arc<FmuInner>,
}

impl Fmu {
    /// Unzips `path` into a new temporary directory, parses `modelDescription.xml`, loads
    /// `binaries/linux64/<modelIdentifier>.so` and resolves all 34 FMI 2.0 CS functions, under the
    /// default [`Limits`] and in the system temporary directory.
    pub fn load(path: &Path) -> Result<Fmu, FmiError> {
        Fmu::load_in(path, &std::env::temp_dir(), &Limits::DEFAULT)
    }

    /// [`Fmu::load`] with the unpack folder created inside `parent` and the given archive limits.
    /// On any error the unpack folder is removed before returning, and the message starts with
    /// the archive path.
    pub fn load_in(path: &Path, parent: &Path, limits: &Limits) -> Result<Fmu, FmiError> {
        let dir = tempfile::Builder::new().prefix("fmu-").tempdir_in(parent).map_err(|e| {
            FmiError::new("load", None, format!("cannot create a temporary directory in {}: {e}", parent.display()))
        })?;
        // `dir` is a `TempDir`: returning early drops it, which deletes the folder and all it holds.
        Fmu::load_from(path, dir, limits).map_err(|mut e| {
            e.message = format!("{}: {}", path.display(), e.message);
            e
        })
    }

    fn load_from(path: &Path, dir: tempfile::TempDir, limits: &Limits) -> Result<Fmu, FmiError> {
        let lerr = |m: String| FmiError::new("load", None, m);
        unpack::unpack(path, dir.path(), limits)?;
        let md = ModelDescription::read(&dir.path().join("modelDescription.xml"))?;

        let (plat, ext) = PLATFORM;
        let rel = format!("binaries/{plat}/{}.{ext}", md.model_identifier);
        let lib_path: PathBuf = dir.path().join(&rel);
        if !lib_path.is_file() {
            let mut platforms: Vec<String> = std::fs::read_dir(dir.path().join("binaries"))
                .map(|d| d.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().into_owned()).collect())
                .unwrap_or_default();
            platforms.sort();
            return Err(FmiError::refused("load", Refusal::MissingBinary { expected: rel, platforms }));
        }
        elf::check_shared_library(&lib_path)
            .map_err(|reason| FmiError::refused("load", Refusal::WrongBinary { path: rel, reason }))?;
        // SAFETY: loading a library runs its initialisers; an FMU's shared library is trusted
        // code by the nature of co-simulation (the checks above only make sure it is one).
        let lib = unsafe { libloading::Library::new(&lib_path) }
            .map_err(|e| lerr(format!("cannot load {}: {e}", lib_path.display())))?;
        // SAFETY: the pointers are stored next to `lib` in `FmuInner`, which drops them first.
        let fns = unsafe { ffi::Fmi2Functions::load(&lib, &lib_path) }?;

        let resources = dir.path().join("resources");
        let resource_uri = file_uri(&resources);
        Ok(Fmu { inner: Arc::new(FmuInner { fns, md, resource_uri, _lib: lib, dir }) })
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.inner.md
    }

    /// Value reference of the variable `name`; the error names the variable.
    pub fn vr(&self, name: &str) -> Result<u32, FmiError> {
        self.inner.md.variable(name).map(|v| v.value_reference)
    }

    /// Value references of several variables, in order.
    pub fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, FmiError> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    /// The variable `name`; the error names it.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, FmiError> {
        self.inner.md.variable(name)
    }

    /// The directory the FMU was unzipped to (deleted when the last `Fmu`/`Instance` is dropped).
    pub fn unzip_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    /// The `fmuResourceLocation` passed to `fmi2Instantiate`: `file:///<dir>/resources`.
    pub fn resource_uri(&self) -> &str {
        &self.inner.resource_uri
    }

    /// `fmi2GetVersion()` (should be "2.0").
    pub fn version(&self) -> String {
        // SAFETY: no arguments; the FMU returns a static string (or NULL).
        unsafe { ffi_str((self.inner.fns.get_version)()) }
    }

    /// `fmi2GetTypesPlatform()` (should be "default").
    pub fn types_platform(&self) -> String {
        // SAFETY: as for `version`.
        unsafe { ffi_str((self.inner.fns.get_types_platform)()) }
    }

    /// `fmi2Instantiate` as Co-Simulation, not visible, with the model description's GUID.
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Result<Instance, FmiError> {
        Instance::new(self.inner.clone(), instance_name, &self.inner.md.guid, logging_on)
    }

    /// `fmi2Instantiate` with an explicit GUID (logging on), e.g. to check that the FMU
    /// rejects a wrong one.
    pub fn instantiate_with_guid(&self, instance_name: &str, guid: &str) -> Result<Instance, FmiError> {
        Instance::new(self.inner.clone(), instance_name, guid, true)
    }
}

impl fmt::Debug for Fmu {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Fmu")
            .field("model_identifier", &self.inner.md.model_identifier)
            .field("dir", &self.inner.dir.path())
            .finish()
    }
}

/// Copies a C string (NULL → "").
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string.
pub(crate) unsafe fn ffi_str(p: *const std::ffi::c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// `file://` URI of an absolute path, percent-encoding everything but RFC 3986 unreserved
/// characters, sub-delimiters, ':' '@' and '/'.
pub(crate) fn file_uri(path: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_bytes() {
        let keep = b.is_ascii_alphanumeric() || b"-._~/!$&'()*+,;=:@".contains(&b);
        if keep {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::fs::File;

    #[test]
    fn file_uri_encodes() {
        assert_eq!(
            file_uri(Path::new("/tmp/a b/résumé%/resources")),
            "file:///tmp/a%20b/r%C3%A9sum%C3%A9%25/resources"
        );
        assert_eq!(file_uri(Path::new("/x/y_z-1.2~")), "file:///x/y_z-1.2~");
    }

    #[test]
    fn send_sync() {
        fn is_send_sync<T: Send + Sync>() {}
        fn is_send<T: Send>() {}
        is_send_sync::<Fmu>();
        is_send::<Instance>();
        is_send_sync::<FmuState>();
        is_send_sync::<FmiError>();
    }

    #[test]
    fn ffi_table_has_34_symbols() {
        assert_eq!(ffi::N_SYMBOLS, 34);
    }

    #[test]
    fn load_errors_name_the_problem() {
        let e = Fmu::load(Path::new("/nonexistent/x.fmu")).unwrap_err();
        assert_eq!(e.call, "load");
        assert!(e.message.contains("/nonexistent/x.fmu"), "{e}");
    }

    fn write_fmu(path: &Path, files: &[(&str, &[u8])]) {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(File::create(path).unwrap());
        for (name, data) in files {
            z.start_file(*name, zip::write::SimpleFileOptions::default()).unwrap();
            z.write_all(data).unwrap();
        }
        z.finish().unwrap();
    }

    const MD: &str = r#"<fmiModelDescription fmiVersion="2.0" modelName="N" guid="g">
        <CoSimulation modelIdentifier="NotAnFmu"/><ModelVariables/><ModelStructure/></fmiModelDescription>"#;

    #[test]
    fn missing_binary_and_missing_symbol_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("n.fmu");
        write_fmu(&p, &[("modelDescription.xml", MD.as_bytes())]);
        let e = Fmu::load(&p).unwrap_err();
        assert!(e.message.contains("binaries/linux64/NotAnFmu.so"), "{e}");
        assert_eq!(
            e.refusal(),
            Some(&Refusal::MissingBinary { expected: "binaries/linux64/NotAnFmu.so".into(), platforms: vec![] })
        );

        // A real shared library without fmi2 symbols: a copy of libm.
        let paths = ["/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/x86_64-linux-gnu/libm.so.6", "/lib64/libm.so.6"];
        let libm = paths.iter().map(Path::new).find(|p| p.is_file()).unwrap_or_else(|| {
            panic!("libm (part of glibc, always present on Linux) not found at any of {paths:?}: the missing-symbol check needs it")
        });
        let so = std::fs::read(libm).unwrap();
        write_fmu(&p, &[("modelDescription.xml", MD.as_bytes()), ("binaries/linux64/NotAnFmu.so", &so)]);
        let e = Fmu::load(&p).unwrap_err();
        assert!(e.message.contains("symbol `fmi2GetTypesPlatform` not found"), "{e}");
    }

    #[test]
    fn not_a_zip() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.fmu");
        std::fs::write(&p, b"not a zip").unwrap();
        let e = Fmu::load(&p).unwrap_err();
        assert!(e.message.contains("not a zip"), "{e}");
    }
}
