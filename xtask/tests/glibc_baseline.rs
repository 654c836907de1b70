//! The glibc baseline of the packed FMU binaries (issue 11 item 5, acceptance 6; docs/fmi.md §Binary baseline):
//! every `binaries/linux64/*.so` in `target/fmu/*.fmu` may need no GLIBC symbol version newer than 2.17
//! (manylinux2014), so the FMUs load on RHEL 7/8, Ubuntu 20.04 and newer. Read from each library's ELF
//! version-needs table (`.gnu.version_r`), which lists every versioned symbol requirement the dynamic
//! loader checks. Run `cargo xtask fmus` first (`cargo xtask test` does).

use std::io::Read;
use std::path::PathBuf;

use object::read::elf::{ElfFile64, FileHeader};
use object::Endianness;

/// The baseline, as (major, minor).
const BASELINE: (u32, u32) = (2, 17);

/// `GLIBC_2.34` → (2, 34); `GLIBC_2.3.4` → (2, 3); other version names (`GLIBC_PRIVATE`, `GCC_3.0`) → None.
fn glibc_version(name: &str) -> Option<(u32, u32)> {
    let mut it = name.strip_prefix("GLIBC_")?.split('.');
    Some((it.next()?.parse().ok()?, it.next()?.parse().ok()?))
}

/// Every (library, version name) the ELF shared object `data` needs.
fn version_needs(data: &[u8]) -> Vec<(String, String)> {
    let elf = ElfFile64::<Endianness>::parse(data).expect("an ELF64 file");
    let endian = elf.endian();
    let sections = elf.elf_header().sections(endian, data).expect("section headers");
    let mut needs = Vec::new();
    if let Some((mut verneed, link)) = sections.gnu_verneed(endian, data).expect(".gnu.version_r") {
        let strings = sections.strings(endian, data, link).expect("its string table");
        while let Some((need, mut aux)) = verneed.next().expect("a version need") {
            let lib = String::from_utf8_lossy(need.file(endian, strings).expect("its file name")).into_owned();
            while let Some(a) = aux.next().expect("a version need entry") {
                let name = String::from_utf8_lossy(a.name(endian, strings).expect("its name")).into_owned();
                needs.push((lib.clone(), name));
            }
        }
    }
    needs
}

#[test]
fn version_names_parse() {
    assert_eq!(glibc_version("GLIBC_2.17"), Some((2, 17)));
    assert_eq!(glibc_version("GLIBC_2.3.4"), Some((2, 3)));
    assert_eq!(glibc_version("GLIBC_PRIVATE"), None);
    assert_eq!(glibc_version("GCC_3.0"), None);
    assert!(glibc_version("GLIBC_2.34").unwrap() > BASELINE && glibc_version("GLIBC_2.9").unwrap() < BASELINE);
}

#[test]
fn the_reader_sees_the_glibc_versions_of_a_host_library() {
    // The test binary itself is linked by the host toolchain against this machine's glibc: it needs GLIBC
    // versions, so an empty answer from `version_needs` would be a reader bug, not a clean library.
    let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
    let needs = version_needs(&exe);
    assert!(needs.iter().any(|(lib, v)| lib.starts_with("libc.so") && glibc_version(v).is_some()), "{needs:?}");
}

#[test]
fn packed_fmu_binaries_need_no_glibc_newer_than_2_17() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}: run `cargo xtask fmus` first", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(!fmus.is_empty(), "no FMUs in {}: run `cargo xtask fmus` first", dir.display());
    let mut too_new = Vec::new();
    let mut libs = 0;
    for path in &fmus {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
        let names: Vec<String> = zip
            .file_names()
            .map(|n| n.unwrap().into_owned())
            .filter(|n| n.starts_with("binaries/linux64/") && n.ends_with(".so"))
            .collect();
        assert!(!names.is_empty(), "{} has no binaries/linux64/*.so", path.display());
        for name in names {
            let mut data = Vec::new();
            zip.by_name(&name).unwrap().read_to_end(&mut data).unwrap();
            let needs = version_needs(&data);
            let glibc: Vec<((u32, u32), &str)> =
                needs.iter().filter_map(|(_, v)| glibc_version(v).map(|g| (g, v.as_str()))).collect();
            let max_name = glibc.iter().copied().max().map_or("none", |(_, v)| v);
            println!("{} {name}: highest {max_name} of {} version needs", path.display(), needs.len());
            too_new.extend(glibc.iter().filter(|(g, _)| *g > BASELINE).map(|(_, v)| format!("{name}: {v}")));
            libs += 1;
        }
    }
    too_new.sort();
    too_new.dedup();
    assert!(
        too_new.is_empty(),
        "FMU binaries need GLIBC symbols newer than {}.{}: {too_new:?} (built without cargo-zigbuild? see docs/fmi.md §Binary baseline)",
        BASELINE.0,
        BASELINE.1
    );
    println!("{libs} FMU binaries in {} FMUs need at most GLIBC_{}.{}", fmus.len(), BASELINE.0, BASELINE.1);
}
