//! System snapshots and step rejection with rollback (docs/fmi.md §System snapshots, §Step rejection), on the
//! built FMUs (target/fmu, `cargo xtask fmus`): a restored system replays its run bit for bit, in itself and in
//! another system of the same plan (FMUs started after the snapshot are reset and started again), and a snapshot
//! of another plan or damaged bytes are refused with the reason.

mod common;

use harness::campaign;
use harness::fmi::{Causality, FmiError, Fmu, VarType};
use harness::master::{ConnectionDelay, Delay, MasterError, Member, Plan, Snapshot, System, SystemSpec, Value};
use std::path::PathBuf;
use std::sync::OnceLock;

fn plan(text: &str) -> Plan {
    let spec = SystemSpec::parse(text, "test.json").unwrap_or_else(|e| panic!("{e}"));
    Plan::new(spec, "test.json", &common::fmu_dir(), &common::fmu_dir()).unwrap_or_else(|e| panic!("{e}"))
}

/// nav.json up to `stop`, with the camera and the filter joining at `start` s.
fn nav(stop: f64, start: f64) -> Plan {
    plan(&common::late_nav(stop, start).to_string())
}

/// The Real outputs of an FMU.
fn real_outputs(fmu: &Fmu) -> Vec<u32> {
    let md = fmu.model_description();
    let out = md.variables.iter().filter(|v| v.causality == Causality::Output && v.ty == VarType::Real);
    out.map(|v| v.value_reference).collect()
}

/// The filter's initial estimate, set when it starts: the plant's relative position then, offset by 0.5 m (as the
/// campaigns draw it from truth), so a system that started the filter without this hook would differ.
fn hook(plan: &Plan) -> impl FnMut(usize, &mut [Member]) -> Result<Vec<(String, Value)>, FmiError> + use<> {
    let (dyn_i, nav_i) = (plan.index("dynamics").unwrap(), plan.index("navigation").unwrap());
    let rel_x = plan.fmus[dyn_i].vrs(&["rel.x[1]", "rel.x[2]", "rel.x[3]"]).unwrap();
    move |d, done| {
        if d != nav_i {
            return Ok(Vec::new());
        }
        let x = done[dyn_i].inst.get_real(&rel_x)?;
        Ok((0..3).map(|i| (format!("init.x[{}]", i + 1), Value::Real(x[i] + 0.5))).collect())
    }
}

/// Per communication point from the system's current one to stop: the time and the bits of every Real output of
/// every started FMU (NaN for the others).
fn record(sys: &mut System) -> Vec<(f64, Vec<u64>)> {
    let outs: Vec<Vec<u32>> = sys.plan.fmus.iter().map(real_outputs).collect();
    let sample = |sys: &mut System| {
        let mut bits = Vec::new();
        for (d, vrs) in outs.iter().enumerate() {
            let y =
                if sys.is_started(d) { sys.members[d].inst.get_real(vrs).unwrap() } else { vec![f64::NAN; vrs.len()] };
            bits.extend(y.iter().map(|x| x.to_bits()));
        }
        (sys.t, bits)
    };
    let mut rows = vec![sample(sys)];
    while sys.advance().unwrap_or_else(|e| panic!("{e}")) {
        rows.push(sample(sys));
    }
    rows
}

/// The number of FMU states instance `m` holds (its debug form, the importer's registry of live states).
fn states_held(m: &Member) -> usize {
    let d = format!("{:?}", m.inst);
    let n = d.split("states: ").nth(1).and_then(|r| r.split(|c: char| !c.is_ascii_digit()).next());
    n.and_then(|n| n.parse().ok()).unwrap_or_else(|| panic!("no state count in {d}"))
}

/// A system of `plan` initialised with [`hook`] and advanced to `t1`.
fn run_to<'p>(plan: &'p Plan, tag: &str, t1: f64) -> System<'p> {
    let mut sys = System::instantiate(plan, tag).unwrap();
    sys.initialize(hook(plan)).unwrap();
    while sys.t < t1 {
        assert!(sys.advance().unwrap());
    }
    sys
}

/// A snapshot is plain data: it can go to other threads.
const _: () = {
    const fn plain<T: Send + Sync + Clone + 'static>() {}
    plain::<Snapshot>()
};

#[test]
fn a_restored_system_replays_its_run_bit_for_bit_here_and_in_another_system() {
    let p = nav(40.0, 20.0);
    let (cam, navi) = (p.index("camera").unwrap(), p.index("navigation").unwrap());
    // Saved before the camera and the filter start (they are reset, then started again at 20 s), and after.
    for t1 in [10.0, 25.0] {
        let mut a = run_to(&p, "a", t1);
        let snap = a.save().unwrap();
        assert_eq!((snap.t(), snap.is_started(cam), snap.is_started(0)), (t1, t1 > 20.0, true));
        let first = record(&mut a);
        assert_eq!(first.len(), 41 - t1 as usize);
        // The run moves (the comparison can fail): the plant's outputs change from step to step.
        assert_ne!(first[0].1, first[1].1);
        a.restore(&snap).unwrap();
        assert_eq!((a.t, a.is_started(navi)), (t1, t1 > 20.0), "t1 = {t1}");
        let again = record(&mut a);
        assert!(first == again, "t1 = {t1} s: the restored system's run differs from the first");
        // Save and restore free every FMU state they make: the instances hold none.
        assert!(
            a.members.iter().all(|m| states_held(m) == 0),
            "{:?}",
            a.members.iter().map(|m| &m.inst).collect::<Vec<_>>()
        );
        // Bytes into a fresh system of the same plan, never initialised, with the same hook for the late FMUs.
        let bytes = snap.to_bytes();
        let mut b = System::instantiate(&p, "b").unwrap();
        b.set_hook(hook(&p));
        b.restore_bytes(&bytes).unwrap();
        assert!(first == record(&mut b), "t1 = {t1} s: the system restored from bytes differs");
        // And into an initialised system of the same plan that ran elsewhere: restored as well.
        let mut c = run_to(&p, "c", 30.0);
        c.restore_bytes(&bytes).unwrap();
        assert!(first == record(&mut c), "t1 = {t1} s: the system restored after 30 s differs");
        for s in [&mut a, &mut b, &mut c] {
            s.terminate().unwrap();
        }
    }
}

#[test]
fn without_the_hook_a_late_filter_starts_differently_so_the_hook_is_what_restore_needs() {
    let p = nav(30.0, 20.0);
    let mut a = run_to(&p, "a", 10.0);
    let snap = a.save().unwrap();
    let first = record(&mut a);
    let mut b = System::instantiate(&p, "b").unwrap();
    b.restore(&snap).unwrap();
    let plain = record(&mut b);
    assert_eq!(first[..10], plain[..10], "before the filter starts, the hook plays no part");
    assert_ne!(first[10..], plain[10..], "the filter's initial estimate comes from the hook");
}

#[test]
fn snapshots_of_another_plan_and_damaged_bytes_are_refused_with_the_reason() {
    let p = nav(20.0, 0.0);
    let mut a = run_to(&p, "a", 5.0);
    let bytes = a.save().unwrap().to_bytes();
    let mut other_text: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(campaign::default_system_file()).unwrap()).unwrap();
    other_text["order"].as_array_mut().unwrap().swap(1, 2);
    other_text["stop"] = 20.0.into();
    let q = plan(&other_text.to_string());
    let mut b = System::instantiate(&q, "b").unwrap();
    let e = b.restore_bytes(&bytes).unwrap_err();
    assert!(matches!(e, MasterError::Snapshot { .. }), "{e:?}");
    let s = e.to_string();
    assert!(s.contains("FMU 1 is 'ground'") && s.contains("but 'attitude'") && s.contains("not the same plan"), "{s}");
    // Another grid: the snapshot's point (5 s) is not one of 2 s steps.
    other_text = serde_json::from_str(&std::fs::read_to_string(campaign::default_system_file()).unwrap()).unwrap();
    other_text["step"] = 2.0.into();
    other_text["stop"] = 20.0.into();
    let g = plan(&other_text.to_string());
    let s = System::instantiate(&g, "g").unwrap().restore_bytes(&bytes).unwrap_err().to_string();
    assert!(s.contains("point 5 at t = 5 s is not a point of this system's grid"), "{s}");
    // The same FMUs with other start points: the camera, started at 0 in the snapshot at 5 s, starts at 10 s in
    // `early`; and in `early`'s snapshot at 5 s it is not started, where `p` starts it at 0.
    let early = nav(20.0, 10.0);
    let s = System::instantiate(&early, "e").unwrap().restore_bytes(&bytes).unwrap_err().to_string();
    assert!(
        s.contains("FMU 'camera' is started in the snapshot at point 5, which does not fit its start point"),
        "{s}"
    );
    let mut late = run_to(&early, "l", 5.0);
    let s = System::instantiate(&p, "q").unwrap().restore(&late.save().unwrap()).unwrap_err().to_string();
    assert!(s.contains("FMU 'camera' is not started in the snapshot at point 5"), "{s}");
    late.terminate().unwrap();
    let s = b.restore_bytes(&bytes[..6]).unwrap_err().to_string();
    assert!(s.contains("snapshot (test.json): not a system snapshot"), "{s}");
    let s = b.restore_bytes(&bytes[..bytes.len() / 2]).unwrap_err().to_string();
    assert!(s.contains("undecodable snapshot"), "{s}");
    let mut v2 = bytes.clone();
    v2[8] = 2;
    let s = b.restore_bytes(&v2).unwrap_err().to_string();
    assert!(s.contains("snapshot format version 2"), "{s}");
    // A damaged FMU state inside the snapshot: the FMU's own check names it.
    let mut flipped = bytes.clone();
    let n = flipped.len();
    flipped[n - 10] ^= 0xff;
    let s = a.restore_bytes(&flipped).unwrap_err().to_string();
    assert!(s.contains("fmi2DeSerializeFMUstate") && s.contains("checksum"), "{s}");
}

/// The Dahlquist test FMU (harness/testfmus/dahlquist, built and packed once per test run).
fn dahlquist_fmu() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| testfmu_pack::dahlquist(&PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("testfmus"))).clone()
}

/// Two Dahlquist FMUs coupled both ways (a' = −0.5·a + b, b' = −3·b + a; with `b_to_a_only`, b' = −3·b), `b`
/// stepped first: `a` refuses steps over 0.5 s, `b` over 2 s. `algorithm`, `step` and `b_keys` (e.g. `, "every":
/// 2`) as in a system file.
fn coupled(algorithm: &str, step: f64, b_keys: &str, b_to_a_only: bool) -> Plan {
    let fmu = dahlquist_fmu();
    let back = if b_to_a_only { "" } else { r#", { "from": "a.x", "to": "b.u" }"# };
    plan(&format!(
        r#"{{ "algorithm": "{algorithm}", "step": {step}, "stop": 8.0,
            "fmus": {{ "a": {{ "path": "{f}", "parameters": {{ "k": 0.5, "x0": 1.0, "h_max": 0.5 }} }},
                       "b": {{ "path": "{f}", "parameters": {{ "k": 3.0, "x0": -1.0, "h_max": 2.0 }}{b_keys} }} }},
            "order": ["b", "a"],
            "connections": [ {{ "from": "b.x", "to": "a.u" }}{back} ] }}"#,
        f = fmu.display()
    ))
}

/// The rows of a whole run of `plan` and the number of rejected step attempts.
fn run(plan: &Plan) -> (Vec<(f64, Vec<u64>)>, usize) {
    let mut sys = System::instantiate(plan, "r").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let rows = record(&mut sys);
    sys.terminate().unwrap();
    // With rollback each instance keeps one state, overwritten at every step; without, none.
    let kept = usize::from(plan.rollback().is_some());
    assert!(sys.members.iter().all(|m| states_held(m) == kept), "FMU states are not reused");
    (rows, sys.rejections())
}

/// Issue 11 acceptance 3: with steps of 2h or 4h that `a` refuses, the master rolls both FMUs back and retries in
/// halves until `a` accepts (h = 0.5 s), exchanging the connections at every sub-step by the system's algorithm;
/// every output at every communication point equals, bit for bit, the run with h from the start.
#[test]
fn a_discarded_step_is_retried_in_halves_and_equals_the_smaller_step_from_the_start() {
    let mut by_algorithm = Vec::new();
    for algorithm in ["gauss-seidel", "jacobi"] {
        let (fine, none) = run(&coupled(algorithm, 0.5, "", false));
        assert_eq!((fine.len(), none), (17, 0));
        for (coarse, halvings) in [(1.0, 1), (2.0, 2)] {
            let mut p = coupled(algorithm, coarse, "", false);
            // Without rollback the coarse run stops at its first step, refused by `a`.
            let mut sys = System::instantiate(&p, "off").unwrap();
            sys.initialize(|_, _| Ok(Vec::new())).unwrap();
            let e = sys.advance().unwrap_err();
            assert!(matches!(&e, MasterError::Step { fmu, floor: None, .. } if fmu == "a"), "{e:?}");
            drop(sys);
            p.set_rollback(Some(0.25)).unwrap();
            let (rows, rejected) = run(&p);
            let every = (coarse / 0.5) as usize;
            assert_eq!(rows.len(), 16 / every + 1);
            assert_eq!(rejected, (rows.len() - 1) * halvings, "{algorithm}, step {coarse}: one retry per halving");
            for (j, row) in rows.iter().enumerate() {
                assert!(
                    row == &fine[j * every],
                    "{algorithm}, step {coarse}: t = {} s differs from the 0.5 s run",
                    row.0
                );
            }
        }
        by_algorithm.push(fine);
    }
    // The algorithm shows in the results, so each rollback exchanged by its own one.
    assert_ne!(by_algorithm[0], by_algorithm[1]);
}

#[test]
fn the_floor_reached_names_the_fmu_the_time_the_step_and_the_reason() {
    let mut p = coupled("gauss-seidel", 2.0, "", false);
    p.set_rollback(Some(0.75)).unwrap();
    let mut sys = System::instantiate(&p, "f").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let e = sys.advance().unwrap_err();
    // 2 s and 1 s refused; 0.5 s would be below the floor.
    assert!(
        matches!(&e, MasterError::Step { fmu, t, h, floor: Some(f), .. } if fmu == "a" && *t == 0.0 && *h == 1.0 && *f == 0.75),
        "{e:?}"
    );
    assert_eq!(sys.rejections(), 1);
    drop(sys);
    let s = e.to_string();
    assert!(s.contains("FMU 'a' returned fmi2Discard from fmi2DoStep at t = 0 s with h = 1 s"), "{s}");
    assert!(s.contains("halved down to the floor min_step = 0.75 s"), "{s}");
    assert!(s.contains("h = 1 s is longer than h_max = 0.5 s"), "the FMU's reason is in the error: {s}");
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let s = p.set_rollback(Some(bad)).unwrap_err().to_string();
        assert!(s.contains("test.json: rollback.min_step") && s.contains("must be finite and > 0"), "{s}");
    }
}

/// docs/fmi.md §Step rejection, step multiples: an FMU with `"every"` > 1 due in a rejected step steps from its
/// last point to the first sub-step's end, then by the sub-steps (here `b`, every 2 at 1 s points, while `a`
/// refuses 1 s): the same calls made by hand give its outputs bit for bit, and they hold between its steps.
#[test]
fn a_multi_rate_fmu_in_a_rejected_step_takes_the_sub_steps_of_its_last_base_step() {
    let mut p = coupled("gauss-seidel", 1.0, r#", "every": 2"#, true);
    p.set_rollback(Some(0.5)).unwrap();
    let (rows, rejected) = run(&p);
    assert_eq!((rows.len(), rejected), (9, 8));
    let fmu = Fmu::load(&dahlquist_fmu()).unwrap();
    let mut b = fmu.instantiate("b_by_hand", false).unwrap();
    let vrs = fmu.vrs(&["k", "x0", "h_max", "x"]).unwrap();
    b.setup_experiment(None, 0.0, Some(8.0)).unwrap();
    b.enter_initialization_mode().unwrap();
    b.set_real(&vrs[..3], &[3.0, -1.0, 2.0]).unwrap();
    b.exit_initialization_mode().unwrap();
    // One Real output per FMU (x), so b's column in a row is its index in the order.
    let order_b = p.index("b").unwrap();
    let mut held = b.get_real(&vrs[3..]).unwrap()[0];
    for (k, row) in rows.iter().enumerate().skip(1) {
        if k % 2 == 0 {
            // At even points b steps: 1.5 s from its last point to the first half-step's end, then 0.5 s.
            let t0 = (k - 2) as f64;
            assert_eq!(b.do_step(t0, 1.5, true).unwrap(), harness::fmi::Status::Ok);
            assert_eq!(b.do_step(t0 + 1.5, 0.5, true).unwrap(), harness::fmi::Status::Ok);
            held = b.get_real(&vrs[3..]).unwrap()[0];
        }
        assert_eq!(row.1[order_b], held.to_bits(), "t = {} s: b.x", row.0);
    }
}

/// docs/fmi.md §Connection delays: the report of the coupled pair (order b, a) states, and one step of each
/// algorithm shows, which input holds the source's output at t + h and which at t.
#[test]
fn the_delay_report_says_which_input_sees_t_plus_h_and_the_master_does_so() {
    for (algorithm, b_to_a) in [("gauss-seidel", Delay::EndOfStep), ("jacobi", Delay::StartOfStep)] {
        let p = coupled(algorithm, 0.5, "", false);
        let report = p.delay_report();
        let lines: Vec<String> = report.iter().map(|c| c.to_string()).collect();
        let expected = [
            ConnectionDelay { from: "b.x".into(), to: "a.u".into(), delay: b_to_a },
            ConnectionDelay { from: "a.x".into(), to: "b.u".into(), delay: Delay::StartOfStep },
        ];
        assert_eq!(report, expected, "{algorithm}: {lines:?}");
        // One step: each input holds the value the report names (the FMUs' x at 0 differ from those at 0.5 s).
        let mut sys = System::instantiate(&p, "d").unwrap();
        sys.initialize(|_, _| Ok(Vec::new())).unwrap();
        let (a, b) = (p.index("a").unwrap(), p.index("b").unwrap());
        let (x, u) = (p.fmus[a].vr("x").unwrap(), p.fmus[a].vr("u").unwrap());
        let x0 = [a, b].map(|d| sys.members[d].inst.get_real(&[x]).unwrap()[0]);
        assert!(sys.advance().unwrap());
        let x1 = [a, b].map(|d| sys.members[d].inst.get_real(&[x]).unwrap()[0]);
        assert!(x0[0] != x1[0] && x0[1] != x1[1]);
        for c in &expected {
            let (src, dst) = if c.to == "a.u" { (1, a) } else { (0, b) };
            let seen = sys.members[dst].inst.get_real(&[u]).unwrap()[0];
            let want = if c.delay == Delay::EndOfStep { x1[src] } else { x0[src] };
            assert_eq!(seen, want, "{algorithm}: {c}");
        }
    }
    assert!(ConnectionDelay { from: "b.x".into(), to: "a.u".into(), delay: Delay::EndOfStep }
        .to_string()
        .contains("b.x -> a.u: t + h"));
}

/// Rollback on, no FMU refusing: the states saved every step change nothing, the nav run is the run without.
#[test]
fn rollback_without_a_refusal_leaves_the_nav_run_unchanged() {
    let off = nav(40.0, 20.0);
    let mut on = off.clone();
    on.set_rollback(Some(0.125)).unwrap();
    let mut a = run_to(&off, "off", 0.0);
    let mut b = run_to(&on, "on", 0.0);
    assert!(record(&mut a) == record(&mut b), "saving FMU states every step changed the run");
    assert_eq!((a.rejections(), b.rejections()), (0, 0));
    assert!(b.members.iter().all(|m| states_held(m) == 1) && a.members.iter().all(|m| states_held(m) == 0));
}
