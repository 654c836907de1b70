//! `Context`: what a model call may use besides its values (resources directory, logging).

use std::path::Path;

use crate::ffi::Status;
use crate::logger::Logger;

/// Severity of a model message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogKind {
    Info,
    Warning,
}

/// Passed to every model call. Inside an FMU, messages go to the FMI logger (categories `logInfo` /
/// `logStatusWarning`); a model warning makes the call return `fmi2Warning` instead of `fmi2OK`.
/// A detached context ([`Context::new`], for model unit tests) keeps the messages instead.
pub struct Context<'a> {
    resources: Option<&'a Path>,
    logger: Option<&'a Logger>,
    messages: Vec<(LogKind, String)>,
    warned: bool,
}

impl<'a> Context<'a> {
    /// A context not attached to an FMU instance: messages are kept, see [`Context::messages`].
    pub fn new(resources: Option<&'a Path>) -> Self {
        Context { resources, logger: None, messages: Vec::new(), warned: false }
    }

    pub(crate) fn attached(resources: Option<&'a Path>, logger: &'a Logger) -> Self {
        Context { resources, logger: Some(logger), messages: Vec::new(), warned: false }
    }

    /// The FMU's `resources` directory, if the master passed a usable URI.
    pub fn resources(&self) -> Option<&Path> {
        self.resources
    }

    pub fn log_info(&mut self, msg: &str) {
        match self.logger {
            Some(l) => l.log(Status::Ok, msg),
            None => self.messages.push((LogKind::Info, msg.to_string())),
        }
    }

    pub fn log_warning(&mut self, msg: &str) {
        self.warned = true;
        match self.logger {
            Some(l) => l.log(Status::Warning, msg),
            None => self.messages.push((LogKind::Warning, msg.to_string())),
        }
    }

    /// Messages logged on a detached context (empty when attached to an FMU).
    pub fn messages(&self) -> &[(LogKind, String)] {
        &self.messages
    }

    /// Did the model log a warning through this context?
    pub fn warned(&self) -> bool {
        self.warned
    }
}
