//! Reading an input file named by a parameter: only a regular file is read, so that a device (`/dev/zero`,
//! `/dev/urandom`), a FIFO or a directory is refused at once instead of being read without end (found by the FMI
//! fuzzer, tests/fuzz, through the FMUs' file parameters).

use std::io;
use std::path::Path;

fn regular(path: &Path) -> io::Result<()> {
    if std::fs::metadata(path)?.is_file() {
        Ok(())
    } else {
        Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            "not a regular file (an input file cannot be a device, FIFO or directory)",
        ))
    }
}

/// `std::fs::read` of a regular file.
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    regular(path)?;
    std::fs::read(path)
}

/// `std::fs::read_to_string` of a regular file.
pub fn read_to_string(path: &Path) -> io::Result<String> {
    regular(path)?;
    std::fs::read_to_string(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_and_directories_are_refused() {
        for p in ["/dev/zero", "/dev/urandom", "/"] {
            let e = read(Path::new(p)).unwrap_err();
            assert!(e.to_string().contains("not a regular file"), "{p}: {e}");
            assert!(read_to_string(Path::new(p)).is_err(), "{p}");
        }
        let f = std::env::temp_dir().join(format!("cislunar-regular-file-{}", std::process::id()));
        std::fs::write(&f, "ok").unwrap();
        assert_eq!(read_to_string(&f).unwrap(), "ok");
        std::fs::remove_file(&f).unwrap();
    }
}
