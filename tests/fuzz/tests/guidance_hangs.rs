//! Regression cases of the two RendezvousGuidance hangs the fuzzer found in `fmi2ExitInitializationMode`
//! (docs/fmi.md §Fuzzing and soak; issue 12 item 2): `cases/guidance_tumbling_chaser.json` (seed 1812 case 266,
//! shrunk by hand to the call that matters: `chaser.w[3]` = −2.1486 rad/s) and
//! `cases/guidance_large_attitude_error.json` (`chaser.q` = (0, 2.43, 0, 1), from seed 20261218 case 19 of the
//! generator of that time). Each is replayed under the fuzzer's oracle in a `fmi-fuzz replay` child, as the
//! fuzzer's supervisor runs a case: it must pass (every call returns an allowed status, then the follow-up), and it
//! must end at all. The timeout below only detects a hang (before the bounds these calls ran for an hour); it is
//! 10× the ~60 s a budget-limited solve takes on the loaded 2-core machine, so that load cannot fail the test. The
//! deterministic bounds themselves (step counts) are asserted in fmus/rendezvous/tests/bounded.rs.

mod common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const CASE_TIMEOUT: Duration = Duration::from_secs(600);

/// Replays `case` on the packed RendezvousGuidance with the call trace on; returns (stdout, stderr).
fn replay(case: &str) -> (String, String) {
    let fmu = common::fmus()
        .into_iter()
        .find(|f| f.file_stem().is_some_and(|s| s == "RendezvousGuidance"))
        .expect("RendezvousGuidance.fmu among the packed FMUs: run `cargo xtask fmus`");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("cases").join(case);
    let out_dir = std::env::temp_dir().join(format!("fmi-fuzz-hang-{}-{case}", std::process::id()));
    std::fs::create_dir_all(&out_dir).unwrap();
    let (out, err) = (out_dir.join("stdout"), out_dir.join("stderr"));
    let mut child = Command::new(env!("CARGO_BIN_EXE_fmi-fuzz"))
        .args(["replay", "--fmu"])
        .arg(&fmu)
        .arg("--file")
        .arg(&file)
        .env("FMI_FUZZ_TRACE", "1")
        .stdout(Stdio::from(std::fs::File::create(&out).unwrap()))
        .stderr(Stdio::from(std::fs::File::create(&err).unwrap()))
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if t0.elapsed() > CASE_TIMEOUT {
            child.kill().unwrap();
            child.wait().unwrap();
            panic!("{case}: no result within {CASE_TIMEOUT:?} (a hang)");
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let text = |p: &Path| std::fs::read_to_string(p).unwrap();
    let (stdout, stderr) = (text(&out), text(&err));
    let _ = std::fs::remove_dir_all(&out_dir);
    assert!(status.success() && stdout.starts_with("ok"), "{case}: {stdout}\n{stderr}");
    (stdout, stderr)
}

/// A case sets its variable by value reference: check that `vr` is still `name` in the FMU's modelDescription (a
/// new variable declared before it shifts the references, and the case would silently set another input).
fn assert_vr(name: &str, vr: u32) {
    let md = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/RendezvousGuidance.xml");
    let xml = std::fs::read_to_string(&md).unwrap();
    let entry = format!("name=\"{name}\" valueReference=\"{vr}\"");
    assert!(xml.contains(&entry), "{}: {name} is no longer value reference {vr}: update the case", md.display());
}

/// The line of the trace for the call `[index]`.
fn trace_line(stderr: &str, index: usize) -> &str {
    let tag = format!("[{index}] ");
    stderr.lines().find(|l| l.starts_with(&tag)).unwrap_or_else(|| panic!("no call {index} in the trace:\n{stderr}"))
}

#[test]
fn tumbling_chaser_exit_initialization_returns() {
    // Call 4 is fmi2ExitInitializationMode: its solve stops at the integrator step budget (with a plan that
    // passes the defect acceptance, fmus/rendezvous/tests/bounded.rs), and the call returns.
    assert_vr("chaser.w[3]", 129);
    let (_, stderr) = replay("guidance_tumbling_chaser.json");
    let exit = trace_line(&stderr, 4);
    assert!(exit.contains("ExitInit") && exit.contains("Ok(())"), "{exit}");
}

#[test]
fn large_attitude_error_exit_initialization_returns_and_logs_the_step_budget() {
    // The solve stops at the step budget without a plan: a warning names the bound, the command stays zero.
    assert_vr("chaser.q[2]", 124);
    let (_, stderr) = replay("guidance_large_attitude_error.json");
    let exit = trace_line(&stderr, 4);
    assert!(exit.contains("ExitInit") && exit.contains("step budget of the solve spent"), "{exit}");
}
