//! Unpacking an `.fmu` archive without trusting it (docs/fmi.md §Hostile FMUs).
//!
//! Every entry is checked before a byte is written: its name must stay inside the unpack folder,
//! it must be a regular file or a directory (no symlinks, devices, FIFOs), and the entry count and
//! declared sizes must be within [`Limits`]. Then the entries are inflated one by one into new
//! files (`create_new`, so nothing existing is overwritten or followed). The bytes actually
//! inflated are held to the declared size (the zip reader stops with an error at one byte more,
//! which is refused as [`Refusal::UnderstatedSize`]), so a header that understates a size does
//! not get a zip bomb past the limits. The caller owns the folder and deletes it on any error.

use std::fs::{File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use super::{FmiError, Refusal};

/// Size limits on an archive: on the sizes the headers declare, to which the bytes actually
/// inflated are then held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Most entries (files and directories) an archive may have.
    pub max_entries: usize,
    /// Most uncompressed bytes of one entry.
    pub max_entry_bytes: u64,
    /// Most uncompressed bytes of all entries together.
    pub max_total_bytes: u64,
}

/// [`Limits::max_entries`] of [`Limits::DEFAULT`]: 4096 (the project's FMUs have 11 entries).
pub const MAX_ENTRIES: usize = 4096;
/// [`Limits::max_entry_bytes`] of [`Limits::DEFAULT`]: 256 MiB (the largest entry of the
/// project's FMUs, a shared library, is under 2 MiB).
pub const MAX_ENTRY_BYTES: u64 = 256 << 20;
/// [`Limits::max_total_bytes`] of [`Limits::DEFAULT`]: 1 GiB.
pub const MAX_TOTAL_BYTES: u64 = 1 << 30;

impl Limits {
    /// The limits [`Fmu::load`](super::Fmu::load) applies.
    pub const DEFAULT: Limits =
        Limits { max_entries: MAX_ENTRIES, max_entry_bytes: MAX_ENTRY_BYTES, max_total_bytes: MAX_TOTAL_BYTES };
}

impl Default for Limits {
    fn default() -> Self {
        Limits::DEFAULT
    }
}

/// `S_IFMT` and the file types of a Unix mode.
const S_IFMT: u32 = 0o170_000;
const S_IFREG: u32 = 0o100_000;
const S_IFDIR: u32 = 0o040_000;
const S_IFLNK: u32 = 0o120_000;

fn refused(refusal: Refusal) -> FmiError {
    FmiError::refused("load", refusal)
}

/// The entry's path relative to the unpack folder, or why it is unsafe. `.` and empty components
/// are dropped; anything that could leave the folder is refused rather than rewritten.
fn safe_relative_path(name: &str) -> Result<PathBuf, Refusal> {
    let unsafe_path = |reason| Refusal::UnsafeEntryPath { entry: name.to_owned(), reason };
    if name.contains('\0') {
        return Err(unsafe_path("a NUL byte"));
    }
    if name.contains('\\') {
        return Err(unsafe_path("a backslash (a path separator on Windows)"));
    }
    if name.starts_with('/') {
        return Err(unsafe_path("an absolute path"));
    }
    let bytes = name.as_bytes();
    if bytes.len() >= 2 && bytes[0].is_ascii_alphabetic() && bytes[1] == b':' {
        return Err(unsafe_path("a drive letter"));
    }
    let mut rel = PathBuf::new();
    for part in name.split('/') {
        match part {
            ".." => return Err(unsafe_path("a `..` component")),
            "" | "." => {}
            p => rel.push(p),
        }
    }
    if rel.as_os_str().is_empty() {
        return Err(unsafe_path("no file name"));
    }
    Ok(rel)
}

/// One entry, checked from its central-directory header.
struct Entry {
    index: usize,
    rel: PathBuf,
    is_dir: bool,
    name: String,
    /// Uncompressed size from the header.
    declared: u64,
}

/// Checks every header (names, types, count, declared sizes) without inflating anything.
fn check_headers(archive: &mut zip::ZipArchive<File>, limits: &Limits) -> Result<Vec<Entry>, FmiError> {
    if archive.len() > limits.max_entries {
        return Err(refused(Refusal::TooManyEntries { count: archive.len(), limit: limits.max_entries }));
    }
    let mut entries = Vec::with_capacity(archive.len());
    let mut declared_total = 0u64;
    for index in 0..archive.len() {
        let e = archive
            .by_index_raw(index)
            .map_err(|e| FmiError::new("load", None, format!("cannot read entry {index}: {e}")))?;
        let name = e
            .name()
            .map_err(|err| FmiError::new("load", None, format!("entry {index} has no valid name: {err}")))?
            .into_owned();
        let rel = safe_relative_path(&name).map_err(refused)?;
        let file_type = e.unix_mode().map(|m| m & S_IFMT).unwrap_or(0);
        if e.is_symlink() || file_type == S_IFLNK {
            return Err(refused(Refusal::Symlink { entry: name }));
        }
        if ![0, S_IFREG, S_IFDIR].contains(&file_type) {
            return Err(refused(Refusal::SpecialFile { entry: name, mode: e.unix_mode().unwrap_or(0) }));
        }
        if e.size() > limits.max_entry_bytes {
            return Err(refused(Refusal::EntryTooLarge {
                entry: name,
                bytes: e.size(),
                limit: limits.max_entry_bytes,
            }));
        }
        declared_total = declared_total.saturating_add(e.size());
        if declared_total > limits.max_total_bytes {
            return Err(refused(Refusal::ArchiveTooLarge { bytes: declared_total, limit: limits.max_total_bytes }));
        }
        entries.push(Entry { index, rel, is_dir: e.is_dir(), name, declared: e.size() });
    }
    Ok(entries)
}

/// Unpacks the archive at `src` into the empty folder `dir` under `limits`.
pub(crate) fn unpack(src: &Path, dir: &Path, limits: &Limits) -> Result<(), FmiError> {
    let lerr = |m: String| FmiError::new("load", None, m);
    let file = File::open(src).map_err(|e| lerr(format!("cannot open the archive: {e}")))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| lerr(format!("not a zip archive: {e}")))?;
    let entries = check_headers(&mut archive, limits)?;

    let mut buf = vec![0u8; 64 << 10];
    for entry in entries {
        let out = dir.join(&entry.rel);
        let parent = if entry.is_dir { out.as_path() } else { out.parent().expect("joined onto dir") };
        std::fs::create_dir_all(parent)
            .map_err(|e| lerr(format!("cannot create {} for entry \"{}\": {e}", parent.display(), entry.name)))?;
        if entry.is_dir {
            continue;
        }
        let mut reader =
            archive.by_index(entry.index).map_err(|e| lerr(format!("cannot read entry \"{}\": {e}", entry.name)))?;
        // `create_new` fails on anything already there (a duplicate entry name), and never follows a link.
        let mut w = OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&out)
            .map_err(|e| lerr(format!("cannot create {} for entry \"{}\": {e}", out.display(), entry.name)))?;
        let mut written = 0u64;
        loop {
            let n = match reader.read(&mut buf) {
                Ok(0) => break,
                Ok(n) => n,
                // The reader holds the entry to its declared size and fails at the first byte more.
                Err(e) if e.kind() == std::io::ErrorKind::InvalidData && e.to_string().contains("declared") => {
                    return Err(refused(Refusal::UnderstatedSize {
                        entry: entry.name,
                        declared: entry.declared,
                        written,
                    }))
                }
                Err(e) => return Err(lerr(format!("cannot inflate entry \"{}\": {e}", entry.name))),
            };
            w.write_all(&buf[..n]).map_err(|e| lerr(format!("cannot write {}: {e}", out.display())))?;
            written += n as u64;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_paths() {
        assert_eq!(safe_relative_path("binaries/linux64/M.so").unwrap(), Path::new("binaries/linux64/M.so"));
        assert_eq!(safe_relative_path("./resources//a.bsp").unwrap(), Path::new("resources/a.bsp"));
        assert_eq!(safe_relative_path("resources/").unwrap(), Path::new("resources"));
        for (name, why) in [
            ("../x", "`..`"),
            ("resources/../../x", "`..`"),
            ("/etc/passwd", "absolute"),
            ("C:/x.dll", "drive letter"),
            ("..\\x", "backslash"),
            ("a\0b", "NUL"),
            ("./", "no file name"),
        ] {
            let e = safe_relative_path(name).unwrap_err();
            assert!(e.to_string().contains(why), "{name:?}: {e}");
        }
    }
}
