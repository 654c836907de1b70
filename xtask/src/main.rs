//! `cargo xtask <command>` (alias in .cargo/config.toml): build helper for cislunar-gnc.
//!
//! - `fmus`   build every FMU library and package `target/fmu/<id>.fmu`; refresh `modelDescription/<id>.xml`
//!   and the interface table of each FMU's readme.md
//! - `test`   the gates `cargo fmt --all --check` and `cargo clippy --workspace --all-targets -- -D warnings`,
//!   then `fmus`, then `cargo test --release --workspace` (xtask's own tests included), then the
//!   `target/ssp/*.ssp` archives packed from the checked-in SSP files, then pytest on `python-check`
//! - `run`    `fmus`, then `cargo run --release -p harness -- run --name NAME [ARGS...]`
//! - `bench`  `cargo bench --workspace --exclude xtask [ARGS...]`
//! - `fuzz`   `fmus`, then the FMI API fuzzer `fmi-fuzz run --minutes N [--fmu ID] [--seed S]` (tests/fuzz)
//!
//! Child cargo commands always use the workspace's default target directory `<workspace>/target`
//! (an inherited `CARGO_TARGET_DIR` is overridden), because the FMUs are packaged from there.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// One FMU to build and package.
struct Fmu {
    /// Cargo package whose `cdylib`, built with its `export` feature, exports the fmi2* functions.
    package: &'static str,
    /// Folder with the FMU's `readme.md` (becomes `documentation/index.html`).
    dir: &'static str,
    model_identifier: &'static str,
    /// File name of the built library in `target/release/` (`target/<triple>/release/` with zig).
    lib: &'static str,
    /// The modelDescription.xml text.
    model_description: fn() -> String,
    /// The readme's interface table (`fmi2::interface_table`), generated from the same variable table.
    interface_table: fn() -> String,
    /// `(source path relative to the workspace root, file name under resources/)`.
    resources: &'static [(&'static str, &'static str)],
}

const FMUS: &[Fmu] = &[
    Fmu {
        package: "cislunar-dynamics",
        dir: "fmus/dynamics",
        model_identifier: "CislunarDynamics",
        lib: "libcislunar_dynamics.so",
        model_description: || fmi2::model_description::<cislunar_dynamics::DynamicsModel>(),
        interface_table: || fmi2::interface_table::<cislunar_dynamics::DynamicsModel>(),
        resources: &[("cislunar/data/de421_2026_2036.bsp", "de421_2026_2036.bsp")],
    },
    Fmu {
        package: "cislunar-camera",
        dir: "fmus/camera",
        model_identifier: "StereoCamera",
        lib: "libcislunar_camera.so",
        model_description: || fmi2::model_description::<cislunar_camera::CameraModel>(),
        interface_table: || fmi2::interface_table::<cislunar_camera::CameraModel>(),
        resources: &[],
    },
    Fmu {
        package: "cislunar-navigation",
        dir: "fmus/navigation",
        model_identifier: "VisionNavigation",
        lib: "libcislunar_navigation.so",
        model_description: || fmi2::model_description::<cislunar_navigation::NavigationModel>(),
        interface_table: || fmi2::interface_table::<cislunar_navigation::NavigationModel>(),
        resources: &[("cislunar/data/de421_2026_2036.bsp", "de421_2026_2036.bsp")],
    },
    Fmu {
        package: "cislunar-guidance",
        dir: "fmus/guidance",
        model_identifier: "RendezvousGuidance",
        lib: "libcislunar_guidance.so",
        model_description: || fmi2::model_description::<cislunar_guidance::GuidanceModel>(),
        interface_table: || fmi2::interface_table::<cislunar_guidance::GuidanceModel>(),
        resources: &[("cislunar/data/de421_2026_2036.bsp", "de421_2026_2036.bsp")],
    },
    Fmu {
        package: "cislunar-attitude-sensors",
        dir: "fmus/attitude",
        model_identifier: "AttitudeSensors",
        lib: "libcislunar_attitude_sensors.so",
        model_description: || fmi2::model_description::<cislunar_attitude_sensors::AttitudeModel>(),
        interface_table: || fmi2::interface_table::<cislunar_attitude_sensors::AttitudeModel>(),
        resources: &[],
    },
    Fmu {
        package: "cislunar-groundstations",
        dir: "fmus/groundstations",
        model_identifier: "GroundStations",
        lib: "libcislunar_groundstations.so",
        model_description: || fmi2::model_description::<cislunar_groundstations::GroundStationsModel>(),
        interface_table: || fmi2::interface_table::<cislunar_groundstations::GroundStationsModel>(),
        resources: &[("cislunar/data/de421_2026_2036.bsp", "de421_2026_2036.bsp")],
    },
    Fmu {
        package: "cislunar-faults",
        dir: "fmus/faults",
        model_identifier: "FaultInjection",
        lib: "libcislunar_faults.so",
        model_description: || fmi2::model_description::<cislunar_faults::FaultModel>(),
        interface_table: || fmi2::interface_table::<cislunar_faults::FaultModel>(),
        resources: &[],
    },
    Fmu {
        package: "cislunar-radionav",
        dir: "fmus/radionav",
        model_identifier: "RadiometricNavigation",
        lib: "libcislunar_radionav.so",
        model_description: || fmi2::model_description::<cislunar_radionav::RadioNavModel>(),
        interface_table: || fmi2::interface_table::<cislunar_radionav::RadioNavModel>(),
        resources: &[("cislunar/data/de421_2026_2036.bsp", "de421_2026_2036.bsp")],
    },
];

/// The 34 FMI 2.0 Co-Simulation functions every FMU library must export.
const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

const LICENSE_FILES: &[&str] = &["LICENSE-MIT", "LICENSE-APACHE"];

type Result<T> = std::result::Result<T, String>;

const USAGE: &str = "usage: cargo xtask <command>
  fmus                 build the FMU libraries, write target/fmu/<id>.fmu and modelDescription/<id>.xml,
                       refresh the interface table of each FMU readme
  test                 cargo fmt --check + cargo clippy -D warnings + fmus + cargo test --release --workspace
                       + pack target/ssp/*.ssp + pytest python-check
  run [--name NAME] [ARGS...]
                       fmus + cargo run --release -p harness -- run --name NAME [ARGS...] (NAME: default)
  ssp                  fmus + harness ssp: harness/systems/<name>/SystemStructure.ssd and .ssv from each
                       harness/systems/<name>.json (checked in), and target/ssp/<name>.ssp with resources/*.fmu
  bench [ARGS...]      cargo bench --workspace --exclude xtask [ARGS...]
  fuzz --minutes N [--fmu ID] [--seed S]
                       fmus + the FMI API fuzzer (tests/fuzz) for N minutes over every FMU (or ID): call counts per
                       FMU, failures with their seed, case and shrunk reproducer";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmus") if args.len() == 1 => fmus(CheckedIn::Refresh).map(|_| ExitCode::SUCCESS),
        Some("test") if args.len() == 1 => test(),
        Some("run") => run(&args[1..]),
        Some("ssp") if args.len() == 1 => ssp(),
        Some("bench") => bench(&args[1..]),
        Some("fuzz") => fuzz(&args[1..]),
        Some("help" | "--help" | "-h") => {
            println!("{USAGE}");
            Ok(ExitCode::SUCCESS)
        }
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask is inside the workspace").to_path_buf()
}

fn target_dir() -> PathBuf {
    workspace_root().join("target")
}

fn banner(stage: &str) {
    println!("\n==> [xtask] {stage}");
    let _ = std::io::stdout().flush();
}

/// A `cargo` command in the workspace root using `<workspace>/target`.
fn cargo(args: &[&str]) -> Command {
    let mut c = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    c.args(args).current_dir(workspace_root()).env("CARGO_TARGET_DIR", target_dir());
    c
}

/// Runs `cmd`, returning its exit code; `step` names it in errors.
fn status(step: &str, cmd: &mut Command) -> Result<Option<i32>> {
    let st = cmd.status().map_err(|e| format!("{step}: cannot start {:?}: {e}", cmd.get_program()))?;
    Ok(st.code())
}

/// Runs `cmd` and requires success.
fn checked(step: &str, cmd: &mut Command) -> Result<()> {
    match status(step, cmd)? {
        Some(0) => Ok(()),
        Some(c) => Err(format!("{step}: failed with exit code {c}")),
        None => Err(format!("{step}: killed by a signal")),
    }
}

// ---------------------------------------------------------------------------------------------
// fmus

/// What `fmus` does with the checked-in files it generates (`modelDescription/<id>.xml`, the readme tables).
#[derive(Clone, Copy, PartialEq)]
enum CheckedIn {
    /// Rewrite them when the variable table changed (`cargo xtask fmus`, `run`).
    Refresh,
    /// Require them to be current and fail otherwise (`test`): a stale file is a change nobody committed.
    Verify,
}

fn fmus(checked_in: CheckedIn) -> Result<()> {
    let linker = fmu_linker();
    for fmu in FMUS {
        build_fmu(fmu, checked_in, &linker)?;
    }
    Ok(())
}

/// The glibc baseline of the FMU binaries (docs/fmi.md §Binary baseline): manylinux2014's, so the FMUs load on
/// every Linux with glibc 2.17 or newer. `tests/glibc_baseline.rs` checks the packed binaries against it.
const GLIBC_BASELINE: &str = "2.17";
/// The Rust target the FMU libraries are built for, and the same with the glibc version cargo-zigbuild links against.
const FMU_TARGET: &str = "x86_64-unknown-linux-gnu";
/// Pinned versions of the PyPI packages xtask installs into [`tools_venv`] when cargo-zigbuild or zig is missing
/// (docs/dependencies.md §cargo-zigbuild and ziglang).
const CARGO_ZIGBUILD_VERSION: &str = "0.24.0";
const ZIGLANG_VERSION: &str = "0.17.0";

/// How the FMU libraries are linked.
enum Linker {
    /// `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`, with `PATH` giving cargo-zigbuild and zig.
    Zig { path: std::ffi::OsString },
    /// The host toolchain (`cargo build`): the binaries need the build machine's glibc.
    Host,
}

/// `target/tools/venv`: a Python venv holding the pinned cargo-zigbuild and ziglang wheels.
fn tools_venv() -> PathBuf {
    target_dir().join("tools/venv")
}

/// Whether `cmd` runs and exits 0 (its output is discarded).
fn succeeds(cmd: &mut Command) -> bool {
    cmd.stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null()).status().is_ok_and(|s| s.success())
}

/// Picks the FMU linker: zig when cargo-zigbuild and zig are found (in [`tools_venv`] or on `PATH`), after
/// installing them into [`tools_venv`] from PyPI if needed; otherwise the host toolchain, with a warning.
/// `XTASK_FMU_LINKER=host` forces the host toolchain.
fn fmu_linker() -> Linker {
    let host = |why: String| {
        eprintln!(
            "\n[xtask] WARNING: {why}.\n[xtask] WARNING: building the FMU binaries with the host toolchain: they need \
             this machine's glibc, not the glibc {GLIBC_BASELINE} baseline, and xtask's glibc_baseline test will fail."
        );
        Linker::Host
    };
    if std::env::var("XTASK_FMU_LINKER").is_ok_and(|v| v == "host") {
        return host("XTASK_FMU_LINKER=host is set".into());
    }
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return host(format!("the glibc {GLIBC_BASELINE} build is set up for x86_64 Linux hosts only"));
    }
    let venv_bin = tools_venv().join("bin");
    let mut dirs = vec![venv_bin.clone()];
    dirs.extend(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()));
    let path = std::env::join_paths(&dirs).expect("PATH entries are joinable");
    // cargo-zigbuild finds zig on PATH, or runs `python3 -m ziglang` (the venv's python3 comes first on PATH).
    let found = || {
        succeeds(Command::new("cargo-zigbuild").arg("--version").env("PATH", &path))
            && (succeeds(Command::new("zig").arg("version").env("PATH", &path))
                || succeeds(Command::new("python3").args(["-m", "ziglang", "version"]).env("PATH", &path)))
    };
    if !found() {
        banner(&format!(
            "fmus: installing cargo-zigbuild {CARGO_ZIGBUILD_VERSION} and ziglang {ZIGLANG_VERSION} from PyPI into {}",
            tools_venv().display()
        ));
        let python = venv_bin.join("python");
        let installed = (python.is_file() || succeeds(Command::new("python3").arg("-m").arg("venv").arg(tools_venv())))
            && checked(
                "fmus: pip install cargo-zigbuild ziglang",
                Command::new(&python).args([
                    "-m",
                    "pip",
                    "install",
                    "-q",
                    "--disable-pip-version-check",
                    &format!("cargo-zigbuild=={CARGO_ZIGBUILD_VERSION}"),
                    &format!("ziglang=={ZIGLANG_VERSION}"),
                ]),
            )
            .is_ok();
        if !installed || !found() {
            return host(format!(
                "cargo-zigbuild or zig is missing and could not be installed into {} (needs python3 -m venv and PyPI)",
                tools_venv().display()
            ));
        }
    }
    Linker::Zig { path }
}

/// Writes the generated checked-in file `path`, or with [`CheckedIn::Verify`] fails if it differs from `data`.
fn sync_checked_in(path: &Path, data: &[u8], checked_in: CheckedIn) -> Result<()> {
    match checked_in {
        CheckedIn::Refresh => write_if_changed(path, data).map(|_| ()),
        CheckedIn::Verify if std::fs::read(path).is_ok_and(|old| old == data) => Ok(()),
        CheckedIn::Verify => Err(format!(
            "{} is stale: it no longer matches the variable table; run `cargo xtask fmus` and commit the result",
            path.display()
        )),
    }
}

fn build_fmu(fmu: &Fmu, checked_in: CheckedIn, linker: &Linker) -> Result<()> {
    let id = fmu.model_identifier;
    let root = workspace_root();
    banner(&format!("fmus: build {} ({id})", fmu.package));
    let build = ["--release", "-p", fmu.package, "--lib", "--features", "export"];
    let lib_path = match linker {
        Linker::Zig { path } => {
            let target = format!("{FMU_TARGET}.{GLIBC_BASELINE}");
            let mut cmd = cargo(&["zigbuild"]);
            cmd.args(build).args(["--target", &target]).env("PATH", path);
            checked(&format!("fmus: cargo zigbuild {} --target {target}", build.join(" ")), &mut cmd)?;
            target_dir().join(FMU_TARGET).join("release").join(fmu.lib)
        }
        Linker::Host => {
            checked(&format!("fmus: cargo build {}", build.join(" ")), cargo(&["build"]).args(build))?;
            target_dir().join("release").join(fmu.lib)
        }
    };
    let lib = std::fs::read(&lib_path).map_err(|e| format!("fmus: {id}: cannot read {}: {e}", lib_path.display()))?;
    check_exports(&lib_path).map_err(|e| format!("fmus: {id}: {e}"))?;

    let xml = (fmu.model_description)();
    if !xml.contains(&format!("modelIdentifier=\"{id}\"")) {
        return Err(format!(
            "fmus: {id}: the generated modelDescription.xml does not declare modelIdentifier=\"{id}\""
        ));
    }
    let md_file = root.join("modelDescription").join(format!("{id}.xml"));
    sync_checked_in(&md_file, xml.as_bytes(), checked_in).map_err(|e| format!("fmus: {id}: {e}"))?;

    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("modelDescription.xml".into(), xml.into_bytes()), (format!("binaries/linux64/{id}.so"), lib)];
    for (src, name) in fmu.resources {
        let p = root.join(src);
        let data =
            std::fs::read(&p).map_err(|e| format!("fmus: {id}: resource {} cannot be read: {e}", p.display()))?;
        entries.push((format!("resources/{name}"), data));
    }
    let readme = root.join(fmu.dir).join("readme.md");
    let text =
        std::fs::read_to_string(&readme).map_err(|e| format!("fmus: {id}: cannot read {}: {e}", readme.display()))?;
    let text = fmi2::interface::splice(&text, &(fmu.interface_table)())
        .map_err(|e| format!("fmus: {id}: {}: {e}", readme.display()))?;
    sync_checked_in(&readme, text.as_bytes(), checked_in).map_err(|e| format!("fmus: {id}: {e}"))?;
    entries.push(("documentation/index.html".into(), readme_html(id, &text).into_bytes()));
    for lic in LICENSE_FILES {
        let p = root.join(lic);
        if p.is_file() {
            let data = std::fs::read(&p).map_err(|e| format!("fmus: {id}: cannot read {}: {e}", p.display()))?;
            entries.push((format!("documentation/licenses/{lic}"), data));
        }
    }

    let bytes = fmu_zip(entries).map_err(|e| format!("fmus: {id}: writing the zip: {e}"))?;
    let out = target_dir().join("fmu").join(format!("{id}.fmu"));
    let changed = write_if_changed(&out, &bytes).map_err(|e| format!("fmus: {id}: {e}"))?;
    println!(
        "[xtask] {} {} ({} bytes){}",
        if changed { "wrote" } else { "unchanged" },
        out.display(),
        bytes.len(),
        if changed { "" } else { ", identical to the existing file" }
    );
    Ok(())
}

/// Loads the library and checks that it exports all 34 FMI 2.0 CS functions.
fn check_exports(path: &Path) -> Result<()> {
    // SAFETY: loading our own freshly built FMU library; its initialisers are Rust std's only.
    let lib = unsafe { libloading::Library::new(path) }.map_err(|e| format!("cannot load {}: {e}", path.display()))?;
    let missing: Vec<&str> = FMI2_CS_FUNCTIONS
        .iter()
        .copied()
        // SAFETY: only the symbol's presence is checked; it is never called.
        .filter(|name| unsafe { lib.get::<*const ()>(name.as_bytes()) }.is_err())
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} does not export {} (was it built without its `export` feature?)",
            path.display(),
            missing.join(", ")
        ))
    }
}

/// Writes `data` to `path` (via a temporary file and rename) unless the file already holds
/// exactly these bytes. Returns whether it wrote.
fn write_if_changed(path: &Path, data: &[u8]) -> Result<bool> {
    if std::fs::read(path).is_ok_and(|old| old == data) {
        return Ok(false);
    }
    let dir = path.parent().expect("output paths have a parent");
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let tmp = dir.join(format!(".{}.tmp", path.file_name().unwrap().to_string_lossy()));
    std::fs::write(&tmp, data).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot rename {} to {}: {e}", tmp.display(), path.display()))?;
    Ok(true)
}

/// A deterministic zip: entries sorted by name, with their parent directories, fixed
/// timestamps (1980-01-01 00:00), fixed permissions, deflate level 9.
fn fmu_zip(mut entries: Vec<(String, Vec<u8>)>) -> zip::result::ZipResult<Vec<u8>> {
    use zip::write::SimpleFileOptions;
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    let mut dirs: Vec<String> = Vec::new();
    for (name, _) in &entries {
        let mut acc = String::new();
        let parts: Vec<&str> = name.split('/').collect();
        for part in &parts[..parts.len() - 1] {
            acc.push_str(part);
            acc.push('/');
            if !dirs.contains(&acc) {
                dirs.push(acc.clone());
            }
        }
    }
    let mut all: Vec<(String, Option<Vec<u8>>)> =
        dirs.into_iter().map(|d| (d, None)).chain(entries.into_iter().map(|(n, d)| (n, Some(d)))).collect();
    all.sort_by(|a, b| a.0.cmp(&b.0));

    let base = SimpleFileOptions::default().last_modified_time(zip::DateTime::default()).large_file(false);
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    for (name, data) in all {
        match data {
            None => w.add_directory(name.trim_end_matches('/'), base.unix_permissions(0o755))?,
            Some(data) => {
                let mode = if name.starts_with("binaries/") { 0o755 } else { 0o644 };
                let opts = base
                    .compression_method(zip::CompressionMethod::Deflated)
                    .compression_level(Some(9))
                    .unix_permissions(mode);
                w.start_file(name, opts)?;
                w.write_all(&data)?;
            }
        }
    }
    Ok(w.finish()?.into_inner())
}

/// `documentation/index.html`: the readme, HTML-escaped, in a `<pre>`.
fn readme_html(id: &str, markdown: &str) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{} FMU</title>\n</head>\n<body>\n<pre>\n",
        html_escape(id)
    );
    s.push_str(&html_escape(markdown));
    s.push_str("</pre>\n</body>\n</html>\n");
    s
}

fn html_escape(t: &str) -> String {
    let mut s = String::with_capacity(t.len());
    for c in t.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

// ---------------------------------------------------------------------------------------------
// test / run / bench

fn test() -> Result<ExitCode> {
    banner("test 1/6: cargo fmt --all --check");
    checked("test: cargo fmt --all --check (run `cargo fmt --all`)", &mut cargo(&["fmt", "--all", "--check"]))?;

    banner("test 2/6: cargo clippy --workspace --all-targets -- -D warnings");
    checked(
        "test: cargo clippy --workspace --all-targets -- -D warnings",
        &mut cargo(&["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]),
    )?;

    banner("test 3/6: fmus (checked-in modelDescription/*.xml and readme tables must be current)");
    fmus(CheckedIn::Verify)?;

    banner("test 4/6: cargo test --release --workspace");
    checked("test: cargo test --release --workspace", &mut cargo(&["test", "--release", "--workspace"]))?;
    // harness/tests/ssp.rs has just checked that the SSP files are current: pack them for python-check/test_ssp.py.
    banner("test: pack target/ssp/*.ssp from harness/systems/<name>/ (docs/ssp.md)");
    pack_ssp(&system_jsons()?)?;

    let root = workspace_root();
    let venv_python = root.join("python-check/.venv/bin/python");
    let python = if venv_python.is_file() { venv_python } else { PathBuf::from("python3") };
    banner(&format!("test 5/6: {} -m pytest -q python-check", python.display()));
    let step = "test: pytest python-check";
    let mut cmd = Command::new(&python);
    cmd.args(["-m", "pytest", "-q", "python-check"]).current_dir(&root);
    match status(step, &mut cmd)? {
        Some(0) => {}
        Some(5) => {
            return Err(format!("{step}: pytest collected no tests (exit code 5); python-check must have tests"))
        }
        Some(c) => return Err(format!("{step}: failed with exit code {c}")),
        None => return Err(format!("{step}: killed by a signal")),
    }

    // The Ray driver of the sharded campaigns (harness/ray), in its own venv (created by .ci/run): a one-node
    // Ray on 127.0.0.1 runs a 40-run approach campaign and must merge to the local run's files.
    let ray_python = root.join("harness/ray/.venv/bin/python");
    if ray_python.is_file() {
        banner(&format!("test 6/6: {} -m pytest -q harness/ray/tests", ray_python.display()));
        checked(
            "test: cargo build --release -p harness --bin harness",
            &mut cargo(&["build", "--release", "-p", "harness", "--bin", "harness"]),
        )?;
        let step = "test: pytest harness/ray/tests";
        let mut cmd = Command::new(&ray_python);
        cmd.args(["-m", "pytest", "-q", "harness/ray/tests"]).current_dir(&root);
        cmd.env("HARNESS_BIN", target_dir().join("release/harness")).env("FMU_DIR", target_dir().join("fmu"));
        match status(step, &mut cmd)? {
            Some(0) => {}
            Some(c) => return Err(format!("{step}: failed with exit code {c}")),
            None => return Err(format!("{step}: killed by a signal")),
        }
    } else {
        println!("[xtask] test 6/6 skipped: no harness/ray/.venv (python3 -m venv harness/ray/.venv && harness/ray/.venv/bin/pip install -r harness/ray/requirements.txt pytest)");
    }
    println!("\n[xtask] test: all 6 stages passed (fmt, clippy, fmus, cargo test, pytest, ray pytest)");
    Ok(ExitCode::SUCCESS)
}

fn run(args: &[String]) -> Result<ExitCode> {
    let mut name = "mission".to_string();
    let mut rest: Vec<String> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--name" {
            name = it.next().ok_or("run: --name needs a value")?.clone();
        } else if let Some(v) = a.strip_prefix("--name=") {
            name = v.to_string();
        } else {
            rest.push(a.clone());
        }
    }
    fmus(CheckedIn::Refresh)?;
    banner(&format!("run: cargo run --release -p harness -- run --name {name}"));
    let mut cmd = cargo(&["run", "--release", "-p", "harness", "--", "run", "--name", &name]);
    cmd.args(&rest);
    forward("run: cargo run --release -p harness", &mut cmd)
}

/// `ssp` (docs/ssp.md): the SSP files of every harness/systems/*.json, written by `harness ssp` into
/// harness/systems/<name>/ (checked in; harness/tests/ssp.rs fails when they are stale), then one self-contained
/// target/ssp/<name>.ssp each: SystemStructure.ssd and the .ssv files at the root, the FMUs under resources/.
fn ssp() -> Result<ExitCode> {
    fmus(CheckedIn::Refresh)?;
    let systems = workspace_root().join("harness/systems");
    let fmu_dir = target_dir().join("fmu");
    let jsons = system_jsons()?;
    banner("ssp: cargo run --release -p harness -- ssp write --out harness/systems harness/systems/*.json");
    let mut cmd = cargo(&["run", "--release", "-p", "harness", "--", "--fmu-dir"]);
    cmd.arg(&fmu_dir).args(["ssp", "write", "--out"]).arg(&systems).args(&jsons);
    checked("ssp: harness ssp", &mut cmd)?;
    pack_ssp(&jsons)?;
    Ok(ExitCode::SUCCESS)
}

/// The harness/systems/*.json files, sorted.
fn system_jsons() -> Result<Vec<PathBuf>> {
    let systems = workspace_root().join("harness/systems");
    let mut jsons: Vec<PathBuf> = std::fs::read_dir(&systems)
        .map_err(|e| format!("ssp: {}: {e}", systems.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    jsons.sort();
    Ok(jsons)
}

/// Packs target/ssp/<name>.ssp from the checked-in harness/systems/<name>/ files and the built FMUs.
fn pack_ssp(jsons: &[PathBuf]) -> Result<()> {
    let systems = workspace_root().join("harness/systems");
    let fmu_dir = target_dir().join("fmu");
    let out = target_dir().join("ssp");
    std::fs::create_dir_all(&out).map_err(|e| format!("ssp: cannot create {}: {e}", out.display()))?;
    for json in jsons {
        let name = json.file_stem().expect("a .json file has a stem").to_string_lossy().into_owned();
        let dir = systems.join(&name);
        let mut entries = Vec::new();
        for e in std::fs::read_dir(&dir).map_err(|e| format!("ssp: {}: {e}", dir.display()))? {
            let p = e.map_err(|e| format!("ssp: {}: {e}", dir.display()))?.path();
            if p.extension().is_some_and(|e| e == "ssd" || e == "ssv") {
                let data = std::fs::read(&p).map_err(|e| format!("ssp: {}: {e}", p.display()))?;
                entries.push((p.file_name().expect("a file").to_string_lossy().into_owned(), data));
            }
        }
        let ssd = String::from_utf8_lossy(&entries.iter().find(|e| e.0 == "SystemStructure.ssd").ok_or("no SSD")?.1)
            .into_owned();
        // The SSD names its FMUs `source="resources/<File>.fmu"` (harness/engine/src/master/ssp/write.rs).
        for source in ssd.split("source=\"resources/").skip(1).filter_map(|r| r.split('"').next()) {
            let fmu = fmu_dir.join(source);
            let data = std::fs::read(&fmu).map_err(|e| format!("ssp: {name}: {}: {e}", fmu.display()))?;
            entries.push((format!("resources/{source}"), data));
        }
        let zip = fmu_zip(entries).map_err(|e| format!("ssp: {name}.ssp: {e}"))?;
        let path = out.join(format!("{name}.ssp"));
        write_if_changed(&path, &zip)?;
        println!("[xtask] ssp: {}", path.display());
    }
    Ok(())
}

/// The FMUs (the doStep benchmark loads one), the criterion benchmarks, then the heyoka peer of the CR3BP
/// benchmark in the same run when its venv exists (BENCHMARKS.md).
fn bench(args: &[String]) -> Result<ExitCode> {
    fmus(CheckedIn::Refresh)?;
    banner("bench: cargo bench --workspace --exclude xtask");
    let mut cmd = cargo(&["bench", "--workspace", "--exclude", "xtask"]);
    cmd.args(args);
    let code = forward("bench: cargo bench", &mut cmd)?;
    let root = workspace_root();
    let python = root.join("bench/.venv/bin/python");
    if !python.is_file() {
        println!("[xtask] bench: no heyoka peer (create it: python3 -m venv bench/.venv && bench/.venv/bin/pip install -r bench/requirements.txt)");
        return Ok(code);
    }
    banner("bench: heyoka peer (bench/heyoka_cr3bp.py)");
    forward("bench: heyoka peer", Command::new(python).arg(root.join("bench/heyoka_cr3bp.py")).arg("1e-12"))?;
    Ok(code)
}

/// The FMUs, then `fmi-fuzz run` (tests/fuzz) with the time budget; only `--minutes`, `--fmu` and `--seed` are
/// passed on (docs/fmi.md §Fuzzing and soak).
fn fuzz(args: &[String]) -> Result<ExitCode> {
    let mut pass: Vec<String> = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--minutes" | "--fmu" | "--seed" => {
                let v = it.next().ok_or_else(|| format!("fuzz: {a} needs a value"))?;
                pass.extend([a.clone(), v.clone()]);
            }
            _ => return Err(format!("fuzz: unexpected argument {a} (usage: fuzz --minutes N [--fmu ID] [--seed S])")),
        }
    }
    if !pass.iter().any(|a| a == "--minutes") {
        return Err("fuzz: --minutes N is required".into());
    }
    fmus(CheckedIn::Refresh)?;
    banner("fuzz: cargo build --release -p cislunar-fmi-fuzz --bin fmi-fuzz");
    checked(
        "fuzz: cargo build --release -p cislunar-fmi-fuzz --bin fmi-fuzz",
        &mut cargo(&["build", "--release", "-p", "cislunar-fmi-fuzz", "--bin", "fmi-fuzz"]),
    )?;
    let exe = target_dir().join("release").join("fmi-fuzz");
    banner(&format!("fuzz: {} run {}", exe.display(), pass.join(" ")));
    let mut cmd = Command::new(&exe);
    cmd.arg("run").args(&pass).arg("--fmu-dir").arg(target_dir().join("fmu")).current_dir(workspace_root());
    forward("fuzz: fmi-fuzz run", &mut cmd)
}

/// Runs `cmd` and returns its exit status as ours.
fn forward(step: &str, cmd: &mut Command) -> Result<ExitCode> {
    match status(step, cmd)? {
        Some(0) => Ok(ExitCode::SUCCESS),
        Some(c) => {
            eprintln!("xtask: {step}: exit code {c}");
            Ok(ExitCode::from(u8::try_from(c).unwrap_or(1)))
        }
        None => Err(format!("{step}: killed by a signal")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zip_is_deterministic_and_sorted() {
        let e = || {
            vec![
                ("resources/b.bin".to_string(), vec![1u8, 2, 3]),
                ("modelDescription.xml".to_string(), b"<x/>".to_vec()),
                ("binaries/linux64/M.so".to_string(), vec![0u8; 100]),
            ]
        };
        let a = fmu_zip(e()).unwrap();
        let mut rev = e();
        rev.reverse();
        assert_eq!(a, fmu_zip(rev).unwrap());
        let z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
        let names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(names, sorted);
        assert!(["binaries/linux64/", "resources/"].iter().all(|d| names.iter().any(|n| n == d)));
    }

    #[test]
    fn escapes_html() {
        assert_eq!(html_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&#39;");
        assert!(readme_html("M", "x < y").contains("<pre>\nx &lt; y</pre>"));
    }
}
