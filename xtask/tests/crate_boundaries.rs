//! Crate boundaries: the FMU crates build on library crates, never on each other; the libraries below them have
//! no FMI; the harness imports FMUs as FMUs, not their Rust internals (docs/dependencies.md). Read from
//! `cargo metadata` (normal dependencies, followed transitively through the workspace).

use serde_json::Value;
use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

/// The FMU crates (each a `cdylib` exporting the fmi2* functions).
const FMUS: [&str; 4] = ["cislunar-dynamics", "cislunar-camera", "cislunar-navigation", "cislunar-guidance"];
/// Library crates that must not depend on the FMI layer.
const NO_FMI: [&str; 3] = ["cislunar", "cislunar-vision", "cislunar-rendezvous"];
/// The FMI layer.
const FMI: &str = "fmi2";
/// Crates that may depend on FMU crates: they build the FMUs and write their modelDescription.xml.
const FMU_BUILDERS: [&str; 1] = ["xtask"];

/// Each workspace crate's normal dependencies on other workspace crates.
fn workspace_graph() -> BTreeMap<String, BTreeSet<String>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1", "--no-deps"])
        .current_dir(&root)
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "cargo metadata: {}", String::from_utf8_lossy(&out.stderr));
    let meta: Value = serde_json::from_slice(&out.stdout).expect("cargo metadata JSON");
    let packages = meta["packages"].as_array().expect("packages");
    let name = |v: &Value| v["name"].as_str().expect("name").to_string();
    let members: BTreeSet<String> = packages.iter().map(name).collect();
    packages
        .iter()
        .map(|p| {
            let deps = p["dependencies"].as_array().expect("dependencies");
            let normal = deps.iter().filter(|d| d["kind"].is_null()).map(name).filter(|d| members.contains(d));
            (name(p), normal.collect())
        })
        .collect()
}

/// Every workspace crate that `from` reaches by normal dependencies, each with the direct dependency it is
/// reached through.
fn reaches(g: &BTreeMap<String, BTreeSet<String>>, from: &str) -> BTreeMap<String, String> {
    let mut seen = BTreeMap::new();
    let mut stack: Vec<(String, String)> = g[from].iter().map(|d| (d.clone(), d.clone())).collect();
    while let Some((c, via)) = stack.pop() {
        if let Entry::Vacant(e) = seen.entry(c) {
            stack.extend(g[e.key()].iter().map(|d| (d.clone(), via.clone())));
            e.insert(via);
        }
    }
    seen
}

#[test]
fn crate_boundaries() {
    let g = workspace_graph();
    for c in FMUS.iter().chain(&NO_FMI).chain(&FMU_BUILDERS).chain([&FMI]) {
        assert!(g.contains_key(*c), "{c} is not a workspace crate: update this test");
    }
    let mut broken = Vec::new();
    for (from, direct) in &g {
        for (to, via) in reaches(&g, from) {
            let path = if via == to { format!("{from} -> {to}") } else { format!("{from} -> {via} -> … -> {to}") };
            if FMUS.contains(&to.as_str()) && !(direct.contains(&to) && FMU_BUILDERS.contains(&from.as_str())) {
                broken.push(format!("{path}: only {FMU_BUILDERS:?} depend on FMU crates"));
            }
            if to == FMI && NO_FMI.contains(&from.as_str()) {
                broken.push(format!("{path}: {from} is a library without FMI"));
            }
        }
    }
    assert!(broken.is_empty(), "crate boundaries broken:\n{}", broken.join("\n"));
}
