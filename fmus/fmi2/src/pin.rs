//! Keeping the FMU library loaded for the rest of the process once an instance was made (docs/fmi.md §Fuzzing
//! and soak).
//!
//! Rust never frees what its statics own (the variable table built once, the GUID, the layouts). A master that
//! `dlopen`s the library for every instance and `dlclose`s it after `fmi2FreeInstance`, as fmpy's `FMU2Slave`
//! does, unloads and reloads the image each time, and every load leaked those statics: 56 KB per cycle for
//! RendezvousGuidance, found with the `fmi-fuzz soak --reload yes` cycle (tests/fuzz). Promoting the library's own
//! handle to `RTLD_NODELETE` in the first `fmi2Instantiate` keeps one image, so a reload is the same image with
//! the statics already built, as for a master that keeps the library open.

/// Pins the library that holds this code (once per process; later calls do nothing).
pub fn pin_library() {
    #[cfg(target_os = "linux")]
    {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(linux::pin);
    }
}

#[cfg(target_os = "linux")]
mod linux {
    use std::ffi::{c_char, c_int, c_void};

    /// `Dl_info` of `<dlfcn.h>`.
    #[repr(C)]
    struct DlInfo {
        fname: *const c_char,
        fbase: *mut c_void,
        sname: *const c_char,
        saddr: *mut c_void,
    }

    extern "C" {
        fn dladdr(addr: *const c_void, info: *mut DlInfo) -> c_int;
        fn dlopen(filename: *const c_char, flag: c_int) -> *mut c_void;
    }

    // glibc's values (<bits/dlfcn.h>).
    const RTLD_LAZY: c_int = 0x0001;
    const RTLD_NOLOAD: c_int = 0x0004;
    const RTLD_NODELETE: c_int = 0x1000;

    pub(super) fn pin() {
        let mut info = DlInfo {
            fname: std::ptr::null(),
            fbase: std::ptr::null_mut(),
            sname: std::ptr::null(),
            saddr: std::ptr::null_mut(),
        };
        // SAFETY: `dladdr` fills `info` for an address inside a loaded object; `pin` is such an address. The
        // `dlopen` with RTLD_NOLOAD only changes the flags of the already loaded object (its reference is never
        // released, which is the point).
        unsafe {
            if dladdr(pin as *const c_void, &mut info) != 0 && !info.fname.is_null() {
                let _ = dlopen(info.fname, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
            }
        }
    }
}
