//! The engine stands alone (issue 11 acceptance 7): it depends on no cislunar-gnc physics or FMU crate, only on
//! the generic FMI 2.0 layer `fmi2` (its C types and XML escaping) and crates from crates.io; and its example runs
//! a system of FMUs that are not cislunar-gnc's.

use std::process::Command;

/// `cargo tree` of the engine's normal and build dependencies.
fn tree() -> String {
    let out = Command::new(env!("CARGO"))
        .args(["tree", "-p", "cosim", "-e", "normal,build", "--prefix", "none", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "cargo tree failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn the_engine_depends_on_no_cislunar_or_fmu_crate() {
    let tree = tree();
    // Every path dependency of the workspace shows its path in `cargo tree`: only the engine and fmi2 may.
    let local: Vec<&str> = tree.lines().filter(|l| l.contains("(/")).collect();
    let allowed = |l: &&str| l.starts_with("cosim ") || l.starts_with("fmi2 ");
    assert!(local.iter().all(allowed), "workspace crates in the engine's tree: {local:?}");
    assert!(local.iter().any(|l| l.starts_with("fmi2 ")), "the tree lists path crates with their path:\n{tree}");
    for name in ["cislunar", "harness", "dahlquist"] {
        assert!(!tree.lines().any(|l| l.starts_with(name)), "{name} in the engine's tree:\n{tree}");
    }
}

#[test]
fn the_example_runs_the_dahlquist_fmus_with_step_rejection() {
    let out = Command::new(env!("CARGO"))
        .args(["run", "-p", "cosim", "--example", "coupled", "--offline"])
        .env("CARGO_TARGET_DIR", concat!(env!("CARGO_TARGET_TMPDIR"), "/example"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "the example failed:\n{text}\n{}", String::from_utf8_lossy(&out.stderr));
    // 6 steps of 1 s, each refused once by `a` (h_max 0.5 s) and retried as two halves.
    assert!(text.contains("6 step attempts refused and retried in halves"), "{text}");
    // The same scheme by hand: Jacobi at the accepted h = 0.5 s, each FMU's exact step with its input held,
    // x(t + h) = x e^(−k h) + u (1 − e^(−k h)) / k, for a' = −0.5 a + b, b' = −3 b + a from (1, −1).
    let step = |x: f64, u: f64, k: f64| x * (-k * 0.5f64).exp() + u * (1.0 - (-k * 0.5f64).exp()) / k;
    let (mut a, mut b) = (1.0, -1.0);
    for _ in 0..12 {
        (a, b) = (step(a, b, 0.5), step(b, a, 3.0));
    }
    let last = text.lines().find(|l| l.trim_start().starts_with("6 ")).unwrap_or_else(|| panic!("{text}"));
    let v: Vec<f64> = last.split_whitespace().map(|x| x.parse().unwrap()).collect();
    assert!((v[1] - a).abs() < 1e-6 && (v[2] - b).abs() < 1e-6, "{last}: by hand a = {a:.6}, b = {b:.6}");
}
