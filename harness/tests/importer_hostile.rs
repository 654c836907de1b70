//! Hostile FMU archives (issue 12 item 4, acceptance 5; docs/fmi.md §Hostile FMUs): each test crafts an
//! `.fmu` with the zip crate, loads it with [`Fmu::load_in`] into a scratch folder and checks that it is
//! refused with the [`Refusal`] for its cause, that the message names the cause, that nothing was written
//! outside the unpack folder and that the unpack folder is gone. The API-level bad input (values, steps,
//! call order) is in tests/importer_bad_input.rs.

use std::io::Write;
use std::path::{Path, PathBuf};

use harness::fmi::{FmiError, Fmu, Limits, Refusal, VarType, MAX_MODEL_DESCRIPTION_BYTES, MAX_XML_DEPTH};
use zip::write::SimpleFileOptions;

/// One entry of a crafted archive.
enum E<'a> {
    /// A deflated file.
    File(&'a str, Vec<u8>),
    /// A stored (uncompressed) file.
    Stored(&'a str, Vec<u8>),
    /// A symbolic link to the given target.
    Symlink(&'a str, &'a str),
}

/// A scratch folder holding `hostile.fmu` and the (initially empty) parent folder `unpack/` the importer
/// unpacks into. Everything a test finds in it besides those two is something the importer wrote outside.
struct Scratch {
    dir: tempfile::TempDir,
}

impl Scratch {
    fn new() -> Scratch {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("unpack")).unwrap();
        Scratch { dir }
    }

    fn fmu(&self) -> PathBuf {
        self.dir.path().join("hostile.fmu")
    }

    fn unpack(&self) -> PathBuf {
        self.dir.path().join("unpack")
    }

    /// Writes `hostile.fmu` with `entries` and returns its bytes.
    fn write(&self, entries: &[E]) -> Vec<u8> {
        let mut z = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
        let deflated = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        let stored = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
        for e in entries {
            match e {
                E::File(name, data) | E::Stored(name, data) => {
                    z.start_file(*name, if matches!(e, E::File(..)) { deflated } else { stored }).unwrap();
                    z.write_all(data).unwrap();
                }
                E::Symlink(name, target) => z.add_symlink(*name, *target, deflated).unwrap(),
            }
        }
        let bytes = z.finish().unwrap().into_inner();
        std::fs::write(self.fmu(), &bytes).unwrap();
        bytes
    }

    /// Every path under the scratch folder, relative to it, sorted.
    fn contents(&self) -> Vec<String> {
        fn walk(dir: &Path, base: &Path, out: &mut Vec<String>) {
            for e in std::fs::read_dir(dir).unwrap() {
                let p = e.unwrap().path();
                out.push(p.strip_prefix(base).unwrap().display().to_string());
                if p.is_dir() && !p.is_symlink() {
                    walk(&p, base, out);
                }
            }
        }
        let mut out = Vec::new();
        walk(self.dir.path(), self.dir.path(), &mut out);
        out.sort();
        out
    }

    /// Loads `hostile.fmu` under `limits`, requires a refusal, and checks that nothing is left but the
    /// archive and the empty unpack parent: no file escaped, and the unpack folder was removed.
    fn refuse(&self, limits: &Limits) -> FmiError {
        let e = Fmu::load_in(&self.fmu(), &self.unpack(), limits).expect_err("the hostile FMU must be refused");
        assert_eq!(self.contents(), ["hostile.fmu", "unpack"], "left behind or written outside: {e}");
        assert!(e.message.contains("hostile.fmu"), "the message names the archive: {e}");
        println!("refused: {e}");
        e
    }
}

/// A minimal FMI 2.0 CS modelDescription with model identifier `Hostile` and the given variables.
fn md(version: &str, variables: &str) -> Vec<u8> {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="{version}" modelName="Hostile" guid="{{0}}">
  <CoSimulation modelIdentifier="Hostile"/>
  <ModelVariables>{variables}</ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#
    )
    .into_bytes()
}

fn md2() -> Vec<u8> {
    md("2.0", "")
}

/// Sets the uncompressed size recorded for entry `name` in its local and central headers to `claim`, so
/// the headers understate what the entry inflates to.
fn understate_size(bytes: &mut [u8], name: &str, claim: u32) {
    let mut patched = 0;
    for i in 0..bytes.len().saturating_sub(46) {
        let (size_at, len_at, name_at) = match &bytes[i..i + 4] {
            b"PK\x03\x04" => (22, 26, 30),
            b"PK\x01\x02" => (24, 28, 46),
            _ => continue,
        };
        let n = u16::from_le_bytes([bytes[i + len_at], bytes[i + len_at + 1]]) as usize;
        if bytes.get(i + name_at..i + name_at + n) == Some(name.as_bytes()) {
            bytes[i + size_at..i + size_at + 4].copy_from_slice(&claim.to_le_bytes());
            patched += 1;
        }
    }
    assert_eq!(patched, 2, "entry {name} has one local and one central header");
}

#[test]
fn zip_slip_with_parent_components_is_refused() {
    let s = Scratch::new();
    // From unpack/fmu-XXXX/, "../../escaped.txt" would land in the scratch folder itself.
    s.write(&[E::File("modelDescription.xml", md2()), E::File("resources/../../../escaped.txt", b"pwned".to_vec())]);
    let e = s.refuse(&Limits::DEFAULT);
    assert!(matches!(e.refusal(), Some(Refusal::UnsafeEntryPath { entry, .. }) if entry.ends_with("escaped.txt")));
    assert!(e.message.contains("zip slip") && e.message.contains("`..`"), "{e}");
}

#[test]
fn zip_slip_with_an_absolute_path_is_refused() {
    let s = Scratch::new();
    let target = format!("{}/escaped.txt", s.dir.path().display());
    s.write(&[E::File("modelDescription.xml", md2()), E::File(&target, b"pwned".to_vec())]);
    let e = s.refuse(&Limits::DEFAULT);
    assert!(matches!(e.refusal(), Some(Refusal::UnsafeEntryPath { entry, .. }) if *entry == target));
    assert!(e.message.contains("absolute path"), "{e}");
}

#[test]
fn symlinks_are_refused_before_anything_is_written() {
    let s = Scratch::new();
    // The classic pair: a link out of the folder, then a file written through it.
    let outside = s.dir.path().display().to_string();
    s.write(&[
        E::File("modelDescription.xml", md2()),
        E::Symlink("resources/out", &outside),
        E::File("resources/out/escaped.txt", b"pwned".to_vec()),
    ]);
    let e = s.refuse(&Limits::DEFAULT);
    assert_eq!(e.refusal(), Some(&Refusal::Symlink { entry: "resources/out".into() }));
    assert!(e.message.contains("symbolic link"), "{e}");
}

#[test]
fn an_entry_declaring_more_than_the_per_entry_limit_is_refused_before_inflating() {
    let s = Scratch::new();
    let mut bytes = s.write(&[E::File("modelDescription.xml", md2()), E::File("resources/big.bin", vec![0; 1000])]);
    // Claims 4 GiB: over the default 256 MiB per-entry limit.
    understate_size(&mut bytes, "resources/big.bin", 0xFFFF_0000);
    std::fs::write(s.fmu(), &bytes).unwrap();
    let e = s.refuse(&Limits::DEFAULT);
    assert_eq!(
        e.refusal(),
        Some(&Refusal::EntryTooLarge {
            entry: "resources/big.bin".into(),
            bytes: 0xFFFF_0000,
            limit: harness::fmi::MAX_ENTRY_BYTES
        })
    );
    assert!(e.message.contains("zip bomb") && e.message.contains("per-entry limit"), "{e}");
}

#[test]
fn a_bomb_whose_header_understates_its_size_is_stopped_by_the_bytes_read() {
    let s = Scratch::new();
    // 8 MiB of zeros deflate to a few kB; the headers claim 100 bytes, well within every limit.
    let mut bytes = s.write(&[E::File("modelDescription.xml", md2()), E::File("resources/bomb.bin", vec![0; 8 << 20])]);
    assert!(bytes.len() < 100_000, "the bomb is small: {} bytes", bytes.len());
    understate_size(&mut bytes, "resources/bomb.bin", 100);
    std::fs::write(s.fmu(), &bytes).unwrap();
    let e = s.refuse(&Limits::DEFAULT);
    match e.refusal() {
        Some(Refusal::UnderstatedSize { entry, declared: 100, written }) => {
            assert_eq!(entry, "resources/bomb.bin");
            assert!(*written <= 100, "no more than the declared size was written: {written}");
        }
        r => panic!("expected UnderstatedSize, got {r:?}: {e}"),
    }
    assert!(e.message.contains("zip bomb") && e.message.contains("more than the 100 bytes its header declares"), "{e}");
}

#[test]
fn entries_declaring_more_than_the_total_limit_are_refused() {
    let s = Scratch::new();
    let limits = Limits { max_entry_bytes: 1 << 20, max_total_bytes: 1 << 20, ..Limits::DEFAULT };
    s.write(&[
        E::File("modelDescription.xml", md2()),
        E::File("a.bin", vec![0; 600 << 10]),
        E::File("b.bin", vec![0; 600 << 10]),
    ]);
    let e = s.refuse(&limits);
    assert!(matches!(e.refusal(), Some(Refusal::ArchiveTooLarge { limit: 1048576, bytes }) if *bytes > 1 << 20), "{e}");
    assert!(e.message.contains("zip bomb") && e.message.contains("total limit"), "{e}");
}

#[test]
fn more_entries_than_the_limit_are_refused() {
    let s = Scratch::new();
    let names: Vec<String> = (0..=harness::fmi::MAX_ENTRIES).map(|i| format!("resources/{i}")).collect();
    let mut entries = vec![E::File("modelDescription.xml", md2())];
    entries.extend(names.iter().map(|n| E::Stored(n, Vec::new())));
    s.write(&entries);
    let e = s.refuse(&Limits::DEFAULT);
    assert_eq!(
        e.refusal(),
        Some(&Refusal::TooManyEntries { count: harness::fmi::MAX_ENTRIES + 2, limit: harness::fmi::MAX_ENTRIES })
    );
    assert!(e.message.contains("4098 entries"), "{e}");
}

#[test]
fn a_binary_only_for_another_platform_is_missing() {
    let s = Scratch::new();
    s.write(&[E::File("modelDescription.xml", md2()), E::File("binaries/win64/Hostile.dll", b"MZ\x90\0".to_vec())]);
    let e = s.refuse(&Limits::DEFAULT);
    assert_eq!(
        e.refusal(),
        Some(&Refusal::MissingBinary {
            expected: "binaries/linux64/Hostile.so".into(),
            platforms: vec!["win64".into()]
        })
    );
    assert!(e.message.contains("binaries/linux64/Hostile.so") && e.message.contains("only for win64"), "{e}");
}

#[test]
fn a_non_elf_or_foreign_architecture_library_is_refused_before_dlopen() {
    // An ELF64 little-endian shared-object header for AArch64 (e_machine 183), or x86-64 when running on AArch64.
    let foreign = if cfg!(target_arch = "aarch64") { 62u16 } else { 183 };
    let mut elf = vec![0u8; 64];
    elf[..7].copy_from_slice(b"\x7fELF\x02\x01\x01");
    elf[16..18].copy_from_slice(&3u16.to_le_bytes());
    elf[18..20].copy_from_slice(&foreign.to_le_bytes());
    for (lib, cause) in [
        (b"MZ\x90\0 a Windows DLL renamed".to_vec(), "Windows PE".to_string()),
        (b"#!/bin/sh\necho not a library\n".to_vec(), "not an ELF file".to_string()),
        (elf, format!("e_machine {foreign}")),
    ] {
        let s = Scratch::new();
        s.write(&[E::File("modelDescription.xml", md2()), E::File("binaries/linux64/Hostile.so", lib)]);
        let e = s.refuse(&Limits::DEFAULT);
        assert!(
            matches!(e.refusal(), Some(Refusal::WrongBinary { path, .. }) if path == "binaries/linux64/Hostile.so"),
            "{e}"
        );
        assert!(e.message.contains("wrong binary") && e.message.contains(&cause), "{cause}: {e}");
    }
}

#[test]
fn a_missing_or_malformed_model_description_is_refused() {
    let s = Scratch::new();
    s.write(&[E::File("binaries/linux64/Hostile.so", b"x".to_vec())]);
    assert_eq!(s.refuse(&Limits::DEFAULT).refusal(), Some(&Refusal::NoModelDescription));

    let truncated = md2()[..120].to_vec();
    // A DTD with the "billion laughs" entity expansion: refused as a DTD, never expanded.
    let laughs =
        br#"<?xml version="1.0"?><!DOCTYPE l [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">]>
<fmiModelDescription fmiVersion="2.0" modelName="&b;" guid="g"/>"#
            .to_vec();
    for (xml, cause) in [(truncated, "not well-formed"), (laughs, "DTD"), (vec![0xff, 0xfe, b'<'], "not UTF-8")] {
        s.write(&[E::File("modelDescription.xml", xml)]);
        let e = s.refuse(&Limits::DEFAULT);
        assert!(matches!(e.refusal(), Some(Refusal::MalformedModelDescription { .. })), "{e}");
        assert!(e.message.contains("malformed") && e.message.contains(cause), "{cause}: {e}");
    }
}

#[test]
fn a_huge_model_description_is_refused_by_size() {
    let s = Scratch::new();
    // Well-formed, but a description attribute pads it past the limit.
    let pad = "x".repeat(MAX_MODEL_DESCRIPTION_BYTES as usize);
    let xml = md2();
    let xml = String::from_utf8(xml).unwrap().replace("guid=", &format!("description=\"{pad}\" guid="));
    let size = xml.len() as u64;
    s.write(&[E::File("modelDescription.xml", xml.into_bytes())]);
    let e = s.refuse(&Limits::DEFAULT);
    assert_eq!(
        e.refusal(),
        Some(&Refusal::ModelDescriptionTooLarge { bytes: size, limit: MAX_MODEL_DESCRIPTION_BYTES })
    );
    assert!(e.message.contains("too large"), "{e}");
}

#[test]
fn a_deeply_nested_model_description_is_refused() {
    let s = Scratch::new();
    let n = 100_000;
    let nest = format!("{}{}", "<a>".repeat(n), "</a>".repeat(n));
    let xml = String::from_utf8(md2()).unwrap().replace(
        "<ModelStructure/>",
        &format!("<ModelStructure/><VendorAnnotations><Tool name=\"t\">{nest}</Tool></VendorAnnotations>"),
    );
    s.write(&[E::File("modelDescription.xml", xml.into_bytes())]);
    let e = s.refuse(&Limits::DEFAULT);
    // fmiModelDescription / VendorAnnotations / Tool / n × a
    assert_eq!(e.refusal(), Some(&Refusal::ModelDescriptionTooDeep { depth: n + 3, limit: MAX_XML_DEPTH }));
    assert!(e.message.contains("nested too deeply"), "{e}");
}

#[test]
fn conflicting_duplicate_value_references_are_refused() {
    let var = |name: &str, vr: u32, causality: &str, ty: &str| {
        format!(
            r#"<ScalarVariable name="{name}" valueReference="{vr}" causality="{causality}"><{ty}/></ScalarVariable>"#
        )
    };
    for (vars, names, ty) in [
        // Two inputs on one Real value reference.
        (var("u1", 7, "input", "Real") + &var("u2", 7, "input", "Real"), vec!["u1", "u2"], VarType::Real),
        // A parameter and an input; Enumerations share the Integer value references.
        (
            var("mode", 3, "parameter", "Integer start=\"1\"")
                + &var("kind", 3, "input", "Enumeration declaredType=\"K\""),
            vec!["mode", "kind"],
            VarType::Integer,
        ),
    ] {
        let s = Scratch::new();
        s.write(&[E::File("modelDescription.xml", md("2.0", &vars))]);
        let e = s.refuse(&Limits::DEFAULT);
        match e.refusal() {
            Some(Refusal::DuplicateValueReference { names: got, ty: t, .. }) => {
                assert_eq!((got.iter().map(String::as_str).collect::<Vec<_>>(), *t), (names.clone(), ty))
            }
            r => panic!("expected DuplicateValueReference, got {r:?}: {e}"),
        }
        assert!(e.message.contains("duplicate value reference") && e.message.contains("parameter or an input"), "{e}");
    }
}

#[test]
fn an_unknown_fmi_version_is_refused() {
    for version in ["3.0", "1.0", "2.0.4"] {
        let s = Scratch::new();
        s.write(&[E::File("modelDescription.xml", md(version, ""))]);
        let e = s.refuse(&Limits::DEFAULT);
        assert_eq!(e.refusal(), Some(&Refusal::UnknownFmiVersion { version: version.into() }));
        assert!(e.message.contains(&format!("unknown fmiVersion \"{version}\"")), "{e}");
    }
}

/// The control: every FMU the project packs is accepted under the default limits, unpacks inside the given
/// parent only, and its unpack folder is removed when the last handle is dropped.
#[test]
fn the_projects_fmus_load_and_leave_nothing_behind() {
    let fmu_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu");
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&fmu_dir)
        .unwrap_or_else(|e| panic!("{}: {e}: run `cargo xtask fmus` first", fmu_dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    fmus.sort();
    assert!(fmus.len() >= 8, "expected the project's FMUs in {}: {fmus:?}", fmu_dir.display());
    let parent = tempfile::tempdir().unwrap();
    for p in &fmus {
        let fmu = Fmu::load_in(p, parent.path(), &Limits::DEFAULT).unwrap_or_else(|e| panic!("{e}"));
        assert!(fmu.unzip_dir().starts_with(parent.path()) && fmu.unzip_dir().join("modelDescription.xml").is_file());
        let inst = fmu.instantiate("control", false).unwrap();
        drop(fmu);
        assert_eq!(std::fs::read_dir(parent.path()).unwrap().count(), 1, "kept while an instance lives");
        drop(inst);
        assert_eq!(std::fs::read_dir(parent.path()).unwrap().count(), 0, "{}: unpack folder left behind", p.display());
    }
    println!("{} FMUs loaded and cleaned up", fmus.len());
}
