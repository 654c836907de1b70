//! Why the importer refused an FMU archive it judged unsafe or unusable (docs/fmi.md §Hostile FMUs).
//!
//! A refusal travels inside an [`FmiError`](super::FmiError) (`refusal: Some(..)`), whose message is
//! the refusal's `Display` prefixed with the archive path, so callers that only print errors need no
//! change and callers that branch on the cause can match on the variant.

use std::fmt;

use super::VarType;

/// The cause of a refused load. Every variant names the archive entry, file or variable concerned.
#[derive(Clone, Debug, PartialEq)]
pub enum Refusal {
    /// An entry name that would resolve outside the unpack folder ("zip slip"): a `..` component,
    /// an absolute path, a drive letter, a backslash or a NUL byte.
    UnsafeEntryPath { entry: String, reason: &'static str },
    /// An entry stored as a symbolic link (Unix mode `S_IFLNK`).
    Symlink { entry: String },
    /// An entry whose Unix mode is neither a regular file nor a directory (device, FIFO, socket).
    SpecialFile { entry: String, mode: u32 },
    /// More entries than [`Limits::max_entries`](super::Limits::max_entries).
    TooManyEntries { count: usize, limit: usize },
    /// An entry whose header declares more than [`Limits::max_entry_bytes`](super::Limits::max_entry_bytes)
    /// uncompressed bytes (refused before inflating anything).
    EntryTooLarge { entry: String, bytes: u64, limit: u64 },
    /// Entries whose headers declare more than [`Limits::max_total_bytes`](super::Limits::max_total_bytes)
    /// uncompressed bytes in all.
    ArchiveTooLarge { bytes: u64, limit: u64 },
    /// An entry that inflates to more bytes than its header declares: inflating stopped at the
    /// declared size (`written` bytes were written before the excess was seen).
    UnderstatedSize { entry: String, declared: u64, written: u64 },
    /// No shared library for this platform; `platforms` lists the `binaries/` folders the archive has.
    MissingBinary { expected: String, platforms: Vec<String> },
    /// The shared library is not a loadable ELF object for this machine (checked before `dlopen`).
    WrongBinary { path: String, reason: String },
    /// No `modelDescription.xml` at the archive root.
    NoModelDescription,
    /// `modelDescription.xml` larger than [`MAX_MODEL_DESCRIPTION_BYTES`](super::MAX_MODEL_DESCRIPTION_BYTES).
    ModelDescriptionTooLarge { bytes: u64, limit: u64 },
    /// `modelDescription.xml` is not well-formed XML (or not UTF-8, or has a DTD).
    MalformedModelDescription { reason: String },
    /// Elements nested deeper than [`MAX_XML_DEPTH`](super::MAX_XML_DEPTH).
    ModelDescriptionTooDeep { depth: usize, limit: usize },
    /// `fmiVersion` other than "2.0".
    UnknownFmiVersion { version: String },
    /// Variables of one base type sharing a value reference in a way FMI 2.0 §2.2.7 does not allow.
    DuplicateValueReference { value_reference: u32, ty: VarType, names: Vec<String>, reason: &'static str },
}

impl fmt::Display for Refusal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Refusal::UnsafeEntryPath { entry, reason } => {
                write!(f, "zip slip: entry \"{entry}\" has {reason}, it would be written outside the unpack folder")
            }
            Refusal::Symlink { entry } => write!(f, "entry \"{entry}\" is a symbolic link; symlinks are not unpacked"),
            Refusal::SpecialFile { entry, mode } => {
                write!(f, "entry \"{entry}\" is not a regular file or directory (Unix mode {mode:o})")
            }
            Refusal::TooManyEntries { count, limit } => {
                write!(f, "zip bomb: {count} entries, more than the limit of {limit}")
            }
            Refusal::EntryTooLarge { entry, bytes, limit } => write!(
                f,
                "zip bomb: entry \"{entry}\" declares {bytes} uncompressed bytes, more than the per-entry limit of {limit}"
            ),
            Refusal::ArchiveTooLarge { bytes, limit } => write!(
                f,
                "zip bomb: the entries declare {bytes} uncompressed bytes in all, more than the total limit of {limit}"
            ),
            Refusal::UnderstatedSize { entry, declared, written } => write!(
                f,
                "zip bomb: entry \"{entry}\" inflates to more than the {declared} bytes its header declares \
                 (stopped after writing {written})"
            ),
            Refusal::MissingBinary { expected, platforms } if platforms.is_empty() => {
                write!(f, "missing binary: no {expected} and no binaries/ folder at all")
            }
            Refusal::MissingBinary { expected, platforms } => write!(
                f,
                "missing binary: no {expected}; the archive has binaries only for {}",
                platforms.join(", ")
            ),
            Refusal::WrongBinary { path, reason } => write!(f, "wrong binary: {path} {reason}"),
            Refusal::NoModelDescription => f.write_str("no modelDescription.xml at the archive root"),
            Refusal::ModelDescriptionTooLarge { bytes, limit } => {
                write!(f, "modelDescription.xml is too large: {bytes} bytes, more than the limit of {limit}")
            }
            Refusal::MalformedModelDescription { reason } => {
                write!(f, "modelDescription.xml is malformed: {reason}")
            }
            Refusal::ModelDescriptionTooDeep { depth, limit } => write!(
                f,
                "modelDescription.xml is nested too deeply: elements {depth} levels deep, more than the limit of {limit}"
            ),
            Refusal::UnknownFmiVersion { version } => {
                write!(f, "unknown fmiVersion \"{version}\": this importer handles \"2.0\" only")
            }
            Refusal::DuplicateValueReference { value_reference, ty, names, reason } => write!(
                f,
                "duplicate value reference: {ty:?} variables {} share valueReference {value_reference}, but {reason}",
                names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
            ),
        }
    }
}
