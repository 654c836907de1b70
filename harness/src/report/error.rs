//! Why a mission report could not be written.

use std::path::PathBuf;

/// A report that could not be written: the bad input (which trace, which field) or the file and its cause.
#[derive(Debug)]
pub enum ReportError {
    /// A series of `trace` whose length is not that of the trace's time vector.
    Length { trace: String, field: &'static str, len: usize, expected: usize },
    /// The time vector of `trace` is not finite and strictly increasing at `index`.
    Time { trace: String, index: usize },
    /// Drawing figure `id` failed.
    Figure { id: String, reason: String },
    /// Writing `path` failed.
    Io { path: PathBuf, source: std::io::Error },
}

impl std::fmt::Display for ReportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Length { trace, field, len, expected } => {
                write!(f, "mission report: {trace}.{field} has {len} samples, its time vector has {expected}")
            }
            Self::Time { trace, index } => {
                write!(f, "mission report: {trace}.t is not finite and strictly increasing at sample {index}")
            }
            Self::Figure { id, reason } => write!(f, "mission report: cannot draw figure {id}: {reason}"),
            Self::Io { path, source } => write!(f, "mission report: cannot write {}: {source}", path.display()),
        }
    }
}

impl std::error::Error for ReportError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}
