//! The ELF header check made before `dlopen` (docs/fmi.md §Hostile FMUs): the FMU's library must be
//! a 64-bit little-endian ELF shared object for this machine, so that a Windows DLL, a macOS dylib,
//! a text file or a library for another architecture renamed to `.so` is refused with its cause
//! instead of failing inside the dynamic loader.

use std::io::Read;
use std::path::Path;

/// `e_machine` of this build's architecture.
#[cfg(target_arch = "x86_64")]
const HOST_MACHINE: u16 = 62;
#[cfg(target_arch = "aarch64")]
const HOST_MACHINE: u16 = 183;
#[cfg(target_arch = "riscv64")]
const HOST_MACHINE: u16 = 243;

/// `e_type` of a shared object.
const ET_DYN: u16 = 3;

/// A readable name for an `e_machine` value.
fn machine_name(m: u16) -> String {
    let name = match m {
        3 => "x86 (i386)",
        8 => "MIPS",
        20 => "PowerPC",
        21 => "PowerPC64",
        40 => "ARM (32-bit)",
        62 => "x86-64",
        183 => "AArch64",
        243 => "RISC-V",
        _ => return format!("e_machine {m}"),
    };
    format!("{name} (e_machine {m})")
}

/// What a file that is not ELF most likely is, from its first bytes.
fn not_elf(head: &[u8]) -> String {
    let kind = if head.starts_with(b"MZ") {
        "a Windows PE file (DLL)"
    } else if [[0xcf, 0xfa, 0xed, 0xfe], [0xce, 0xfa, 0xed, 0xfe], [0xca, 0xfe, 0xba, 0xbe]]
        .iter()
        .any(|m| head.starts_with(m))
    {
        "a macOS Mach-O file"
    } else {
        "not an ELF file"
    };
    let hex: Vec<String> = head.iter().take(4).map(|b| format!("{b:02x}")).collect();
    format!("is {kind} (first bytes {}), not an ELF shared library", hex.join(" "))
}

/// Checks the ELF header of the library at `path`; the error completes "<path> …".
pub(crate) fn check_shared_library(path: &Path) -> Result<(), String> {
    let mut head = Vec::with_capacity(64);
    std::fs::File::open(path)
        .and_then(|f| f.take(64).read_to_end(&mut head))
        .map_err(|e| format!("cannot be read: {e}"))?;
    if !head.starts_with(b"\x7fELF") {
        return Err(not_elf(&head));
    }
    if head.len() < 64 {
        return Err(format!("is truncated: {} bytes, shorter than an ELF header", head.len()));
    }
    match head[4] {
        2 => {}
        1 => return Err("is a 32-bit ELF object; this importer loads 64-bit libraries".into()),
        c => return Err(format!("has an invalid ELF class {c}")),
    }
    if head[5] != 1 {
        return Err("is a big-endian ELF object; this machine is little-endian".into());
    }
    let e_type = u16::from_le_bytes([head[16], head[17]]);
    if e_type != ET_DYN {
        return Err(format!("is an ELF object of type {e_type}, not a shared library (ET_DYN = {ET_DYN})"));
    }
    let machine = u16::from_le_bytes([head[18], head[19]]);
    if machine != HOST_MACHINE {
        return Err(format!(
            "is built for {}, but this machine is {}",
            machine_name(machine),
            machine_name(HOST_MACHINE)
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64-byte ELF64 little-endian header with the given type and machine.
    fn header(e_type: u16, machine: u16) -> Vec<u8> {
        let mut h = vec![0u8; 64];
        h[..4].copy_from_slice(b"\x7fELF");
        h[4] = 2;
        h[5] = 1;
        h[6] = 1;
        h[16..18].copy_from_slice(&e_type.to_le_bytes());
        h[18..20].copy_from_slice(&machine.to_le_bytes());
        h
    }

    fn check(bytes: &[u8]) -> Result<(), String> {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x.so");
        std::fs::write(&p, bytes).unwrap();
        check_shared_library(&p)
    }

    #[test]
    fn accepts_this_machine_and_names_what_is_wrong() {
        assert_eq!(check(&header(ET_DYN, HOST_MACHINE)), Ok(()));
        let other = if HOST_MACHINE == 62 { 183 } else { 62 };
        assert!(check(&header(ET_DYN, other)).unwrap_err().contains(&format!("e_machine {other}")));
        assert!(check(&header(2, HOST_MACHINE)).unwrap_err().contains("not a shared library"));
        let mut h32 = header(ET_DYN, HOST_MACHINE);
        h32[4] = 1;
        assert!(check(&h32).unwrap_err().contains("32-bit"));
        let mut be = header(ET_DYN, HOST_MACHINE);
        be[5] = 2;
        assert!(check(&be).unwrap_err().contains("big-endian"));
        assert!(check(b"MZ\x90\x00rest").unwrap_err().contains("Windows PE"));
        assert!(check(&[0xcf, 0xfa, 0xed, 0xfe, 7]).unwrap_err().contains("Mach-O"));
        assert!(check(b"\x7fELF\x02").unwrap_err().contains("truncated"));
        assert!(check(b"").unwrap_err().contains("not an ELF file"));
    }
}
