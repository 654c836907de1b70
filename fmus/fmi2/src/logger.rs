//! Forwarding messages to the master's `fmi2CallbackLogger`, filtered by `fmi2SetDebugLogging`.
//!
//! Every message carries a category declared in `<LogCategories>` ([`CATEGORIES`]) and is passed as
//! `logger(env, instanceName, status, category, "%s", message)`, so `%` in a message is never interpreted.
//! Discard, Error and Fatal messages are always forwarded; Info and Warning only when their category is enabled.

use std::ffi::{c_char, CString};

use crate::ffi::{Fmi2CallbackFunctions, Status};

/// The declared log categories: (name, description). `logAll` enables/disables all of them at once.
pub const CATEGORIES: &[(&str, &str)] = &[
    ("logInfo", "Informational messages from the model and the FMI layer"),
    ("logStatusWarning", "Messages reported with fmi2Warning"),
    ("logStatusDiscard", "Messages reported with fmi2Discard (always logged)"),
    ("logStatusError", "Messages reported with fmi2Error (always logged)"),
    ("logStatusFatal", "Messages reported with fmi2Fatal (always logged)"),
    ("logAll", "All categories above"),
];

const N: usize = 5; // categories that messages use (all but logAll)

/// Category index used for a message of status `s`.
pub fn category_of(s: Status) -> usize {
    match s {
        Status::Ok | Status::Pending => 0,
        Status::Warning => 1,
        Status::Discard => 2,
        Status::Error => 3,
        Status::Fatal => 4,
    }
}

/// Per-instance logger: a by-value copy of the callbacks plus the debug-logging switches.
#[derive(Clone)]
pub struct Logger {
    callbacks: Option<Fmi2CallbackFunctions>,
    instance_name: CString,
    enabled: [bool; N],
    cat_names: [CString; N],
}

fn cstring_lossy(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs replaced")
}

impl Logger {
    /// `callbacks` is copied by value (the master's struct may die after `fmi2Instantiate`).
    pub fn new(callbacks: Option<Fmi2CallbackFunctions>, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callbacks,
            instance_name: cstring_lossy(instance_name),
            enabled: [logging_on; N],
            cat_names: std::array::from_fn(|i| cstring_lossy(CATEGORIES[i].0)),
        }
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    /// Would a message of this status be forwarded?
    pub fn is_enabled(&self, s: Status) -> bool {
        s >= Status::Discard || self.enabled[category_of(s)]
    }

    /// `fmi2SetDebugLogging`: no categories = all; `logAll` = all; unknown names → Err (nothing changed).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut idx = Vec::new();
        for c in categories {
            match CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) if i < N => idx.push(i),
                Some(_) => idx.extend(0..N),
                None => return Err(format!("unknown log category \"{c}\"")),
            }
        }
        if categories.is_empty() {
            idx.extend(0..N);
        }
        for i in idx {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Forward `msg` with `status` if enabled (see the module doc).
    pub fn log(&self, status: Status, msg: &str) {
        if !self.is_enabled(status) {
            return;
        }
        let Some(cb) = self.callbacks else { return };
        let Some(f) = cb.logger else { return };
        let m = cstring_lossy(msg);
        let cat = &self.cat_names[category_of(status)];
        // SAFETY: the master promised a valid logger for the instance's lifetime; all strings are NUL-terminated
        // and outlive the call. The message is passed as the argument of a fixed "%s" format.
        unsafe {
            f(
                cb.component_environment,
                self.instance_name.as_ptr(),
                status.raw(),
                cat.as_ptr(),
                c"%s".as_ptr(),
                m.as_ptr() as *const c_char,
            )
        }
    }
}
