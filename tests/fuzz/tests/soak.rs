//! Soak (issue 12 item 6, acceptance 6): 5,000 instantiate → setupExperiment → enterInitializationMode →
//! exitInitializationMode → terminate → freeInstance cycles per FMU in one process through the C API, after a
//! warm-up of 200, with resident memory growing by less than 1 MiB; and the same cycle on a fresh dlopen each
//! time, as fmpy runs it. Each FMU runs in its own `fmi-fuzz soak`
//! process, so that one FMU's memory does not hide in another's.

mod common;

use std::process::Command;

const LIMIT: i64 = 1 << 20;

#[test]
fn five_thousand_lifecycles_per_fmu_grow_resident_memory_by_less_than_1_mib() {
    soak_every_fmu(5000, false);
}

/// The cycle as fmpy runs it: a fresh dlopen of the library for every instance and a dlclose after
/// fmi2FreeInstance. Before the layer pinned its library (fmus/fmi2/src/pin.rs), every reload leaked the statics
/// of the unloaded image: 56 KB per cycle for RendezvousGuidance, 17 MB over these 300 cycles.
#[test]
fn three_hundred_lifecycles_each_on_a_fresh_dlopen_grow_resident_memory_by_less_than_1_mib() {
    soak_every_fmu(300, true);
}

fn soak_every_fmu(cycles: u64, reload: bool) {
    let mut bad = Vec::new();
    for fmu in common::fmus() {
        let out = Command::new(env!("CARGO_BIN_EXE_fmi-fuzz"))
            .args(["soak", "--fmu"])
            .arg(&fmu)
            .args(["--cycles", &cycles.to_string(), "--warmup", if reload { "20" } else { "200" }])
            .args(["--reload", if reload { "yes" } else { "no" }])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{}: {text}{}", fmu.display(), String::from_utf8_lossy(&out.stderr));
        println!("{}", text.trim());
        // "soak <id> cycles N rss_before B rss_after A growth G seconds S"
        let field = |k: &str| -> f64 {
            let w: Vec<&str> = text.split_whitespace().collect();
            let i = w.iter().position(|x| *x == k).unwrap_or_else(|| panic!("no {k} in {text}"));
            w[i + 1].parse().unwrap()
        };
        assert_eq!(field("cycles") as u64, cycles);
        let growth = field("growth") as i64;
        if growth >= LIMIT {
            bad.push(format!("{}: {growth} bytes over {cycles} cycles", fmu.display()));
        }
    }
    assert!(bad.is_empty(), "resident memory grew by 1 MiB or more: {bad:?}");
}
