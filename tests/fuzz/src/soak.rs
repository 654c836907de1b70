//! The soak of issue 12 item 6: instantiate → setupExperiment → enterInitializationMode →
//! exitInitializationMode → terminate → freeInstance, many times in one process through the C API, with the
//! resident set size (`/proc/self/statm`) before and after.

use std::ffi::CString;
use std::ptr;

use fmi2::ffi::Fmi2CallbackFunctions;

use crate::target::Target;

/// Resident memory of this process in bytes (`/proc/self/statm`, second field, in pages).
pub fn resident_bytes() -> Result<u64, String> {
    let s = std::fs::read_to_string("/proc/self/statm").map_err(|e| format!("cannot read /proc/self/statm: {e}"))?;
    let pages: u64 = s
        .split_whitespace()
        .nth(1)
        .and_then(|x| x.parse().ok())
        .ok_or_else(|| format!("unexpected /proc/self/statm: {s:?}"))?;
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { libc_page_size() };
    Ok(pages * page)
}

extern "C" {
    fn sysconf(name: i32) -> i64;
}

/// `sysconf(_SC_PAGESIZE)` (30 on Linux).
unsafe fn libc_page_size() -> u64 {
    // SAFETY: sysconf has no preconditions.
    u64::try_from(unsafe { sysconf(30) }).unwrap_or(4096)
}

/// One cycle with the logger off and no callbacks beyond the struct (the layer copies it). `Err` names the call
/// that did not return fmi2OK/fmi2Warning.
pub fn cycle(t: &Target) -> Result<(), String> {
    cycle_with(t, &t.api)
}

/// [`cycle`] on a fresh `dlopen` of a copy of the library (`<id>.reload.so` next to it, so that `t`'s own handle
/// does not keep it loaded), closed afterwards, as fmpy's `FMU2Slave` does for every instance (it loads the
/// library in its constructor and unloads it in `freeInstance`).
pub fn cycle_reloading(t: &Target) -> Result<(), String> {
    let copy = t.library.with_extension("reload.so");
    if !copy.is_file() {
        std::fs::copy(&t.library, &copy).map_err(|e| format!("cannot copy the library to {}: {e}", copy.display()))?;
    }
    // SAFETY: a copy of the FMU's own library.
    let lib = unsafe { libloading::Library::new(&copy) }.map_err(|e| format!("dlopen: {e}"))?;
    // SAFETY: the table is dropped before `lib`.
    let api = unsafe { crate::target::Api::load(&lib, &copy) }.map_err(|e| e.to_string())?;
    let r = cycle_with(t, &api);
    lib.close().map_err(|e| format!("dlclose: {e}"))?;
    r
}

fn cycle_with(t: &Target, api: &crate::target::Api) -> Result<(), String> {
    let name = c"soak";
    let guid = CString::new(t.guid.clone()).map_err(|e| e.to_string())?;
    let res = CString::new(t.resource_uri.clone()).map_err(|e| e.to_string())?;
    let cbs = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: ptr::null_mut(),
    };
    let start = t.default_experiment.map_or(0.0, |d| d.0);
    // SAFETY: valid arguments per FMI 2.0; the component is freed exactly once.
    unsafe {
        let c = (api.instantiate)(name.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), &cbs, 0, 0);
        if c.is_null() {
            return Err("fmi2Instantiate returned NULL".into());
        }
        let steps: [(&str, i32); 4] = [
            ("fmi2SetupExperiment", (api.setup_experiment)(c, 0, 0.0, start, 0, 0.0)),
            ("fmi2EnterInitializationMode", (api.enter_initialization_mode)(c)),
            ("fmi2ExitInitializationMode", (api.exit_initialization_mode)(c)),
            ("fmi2Terminate", (api.terminate)(c)),
        ];
        (api.free_instance)(c);
        match steps.iter().find(|(_, s)| *s > 1) {
            Some((f, s)) => Err(format!("{f} returned {s}")),
            None => Ok(()),
        }
    }
}

/// Resident memory before and after `cycles` cycles that follow `warmup` cycles.
#[derive(Debug, Clone, Copy)]
pub struct Soak {
    pub cycles: u64,
    pub before: u64,
    pub after: u64,
    pub seconds: f64,
}

impl Soak {
    pub fn growth(&self) -> i64 {
        self.after as i64 - self.before as i64
    }
}

/// `reload`: every cycle on a fresh `dlopen` of the library ([`cycle_reloading`]).
pub fn soak(t: &Target, warmup: u64, cycles: u64, reload: bool) -> Result<Soak, String> {
    let one = if reload { cycle_reloading } else { cycle };
    for i in 0..warmup {
        one(t).map_err(|e| format!("{}: warm-up cycle {i}: {e}", t.id))?;
    }
    let before = resident_bytes()?;
    let t0 = std::time::Instant::now();
    for i in 0..cycles {
        one(t).map_err(|e| format!("{}: cycle {i}: {e}", t.id))?;
    }
    let seconds = t0.elapsed().as_secs_f64();
    Ok(Soak { cycles, before, after: resident_bytes()?, seconds })
}
