//! The master's communication-step schedule and per-FMU step multiples (docs/fmi.md §Communication-step schedule)
//! on the built FMUs (target/fmu, `cargo xtask fmus`): a schedule of equal steps is the fixed step bit for bit, a
//! two-window schedule and a step multiple step the FMU exactly as the same calls made by hand, outputs of a
//! decimated FMU hold between its steps, and a discarded step stops the run naming the FMU, the time and the step.

mod common;

use harness::campaign::{self, NavCampaign, Point};
use harness::fmi::{Causality, Fmu, Status, VarType};
use harness::master::{MasterError, Plan, System, SystemSpec};
use std::path::PathBuf;

fn plan(text: &str) -> Plan {
    let spec = SystemSpec::parse(text, "test.json").unwrap_or_else(|e| panic!("{e}"));
    Plan::new(spec, "test.json", &common::fmu_dir(), &common::fmu_dir()).unwrap_or_else(|e| panic!("{e}"))
}

/// nav.json's text with its stop time replaced by `stop` and its `"step": 1.0` by `step` (a `"step"` or
/// `"schedule"` key and value).
fn nav(stop: f64, step: &str) -> String {
    let text = std::fs::read_to_string(campaign::default_system_file()).unwrap();
    assert!(text.contains(r#""step": 1.0"#) && text.contains(r#""stop": 3800.0"#), "nav.json changed its step or stop");
    text.replace(r#""stop": 3800.0"#, &format!(r#""stop": {stop}"#)).replace(r#""step": 1.0"#, step)
}

/// The Real outputs of an FMU.
fn real_outputs(fmu: &Fmu) -> Vec<u32> {
    let md = fmu.model_description();
    let out = md.variables.iter().filter(|v| v.causality == Causality::Output && v.ty == VarType::Real);
    out.map(|v| v.value_reference).collect()
}

/// Runs a system from its initialisation (no campaign hook) to stop; per communication point, the time and the
/// bits of every Real output of every FMU (of the started ones; NaN for the others).
fn run(plan: &Plan) -> Vec<(f64, Vec<u64>)> {
    let mut sys = System::instantiate(plan, "s").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let outs: Vec<Vec<u32>> = plan.fmus.iter().map(real_outputs).collect();
    let sample = |sys: &mut System| {
        let mut bits = Vec::new();
        for (d, vrs) in outs.iter().enumerate() {
            let y =
                if sys.is_started(d) { sys.members[d].inst.get_real(vrs).unwrap() } else { vec![f64::NAN; vrs.len()] };
            bits.extend(y.iter().map(|x| x.to_bits()));
        }
        (sys.t, bits)
    };
    let mut rows = vec![sample(&mut sys)];
    while sys.advance().unwrap_or_else(|e| panic!("{e}")) {
        rows.push(sample(&mut sys));
    }
    sys.terminate().unwrap();
    rows
}

#[test]
fn a_schedule_of_equal_steps_is_the_fixed_step_bit_for_bit() {
    let fixed = run(&plan(&nav(30.0, r#""step": 1.0"#)));
    let windows = r#""schedule": [{"from": 0, "step": 1}, {"from": 10, "step": 1}, {"from": 20, "step": 1}]"#;
    let scheduled = run(&plan(&nav(30.0, windows)));
    assert_eq!(fixed.len(), 31);
    assert_eq!(fixed.iter().map(|r| r.0).collect::<Vec<_>>(), (0..=30).map(f64::from).collect::<Vec<_>>());
    assert!(fixed == scheduled, "a schedule of 1 s windows differs from \"step\": 1");
    // The comparison sees the schedule: 2 s steps after 10 s change the outputs at 30 s.
    let coarse = run(&plan(&nav(30.0, r#""schedule": [{"from": 0, "step": 1}, {"from": 10, "step": 2}]"#)));
    assert_eq!((coarse.len(), coarse[10].0, coarse[20].0), (21, 10.0, 30.0));
    assert_ne!(coarse[20].1, fixed[30].1);
}

/// The dynamics FMU alone (default parameters) up to `stop`, with `step` (a `"step"` or `"schedule"` key and
/// value) and its `"every"`.
fn dynamics(stop: f64, step: &str, every: usize) -> String {
    format!(
        r#"{{ {step}, "stop": {stop}, "order": ["dynamics"], "connections": [],
            "fmus": {{ "dynamics": {{ "path": "CislunarDynamics.fmu", "every": {every} }} }} }}"#
    )
}

/// The dynamics FMU driven by hand through `steps` (t, h) from 0 to `stop`: the bits of its Real outputs after
/// each step.
fn dynamics_by_hand(stop: f64, steps: &[(f64, f64)]) -> Vec<Vec<u64>> {
    let fmu = Fmu::load(&common::fmu_dir().join("CislunarDynamics.fmu")).unwrap();
    let mut inst = fmu.instantiate("by_hand", false).unwrap();
    inst.setup_experiment(None, 0.0, Some(stop)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let vrs = real_outputs(&fmu);
    let mut rows = Vec::new();
    for &(t, h) in steps {
        assert_eq!(inst.do_step(t, h, true).unwrap(), Status::Ok);
        rows.push(inst.get_real(&vrs).unwrap().iter().map(|x| x.to_bits()).collect());
    }
    rows
}

#[test]
fn two_windows_over_the_dynamics_fmu_are_the_same_windows_stepped_by_hand() {
    let windows = r#""schedule": [{"from": 0, "step": 60}, {"from": 600, "step": 10}]"#;
    let rows = run(&plan(&dynamics(900.0, windows, 1)));
    let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
    assert_eq!(times.len(), 1 + 10 + 30);
    assert_eq!((times[10], times[40]), (600.0, 900.0));
    let by_hand: Vec<(f64, f64)> =
        (0..10).map(|j| (j as f64 * 60.0, 60.0)).chain((0..30).map(|j| (600.0 + j as f64 * 10.0, 10.0))).collect();
    let hand = dynamics_by_hand(900.0, &by_hand);
    assert!(rows[1..].iter().map(|r| &r.1).eq(hand.iter()), "the master's steps differ from the same steps by hand");
    // The windows matter: all 60 s steps end elsewhere.
    let coarse = run(&plan(&dynamics(900.0, r#""step": 60"#, 1)));
    assert_ne!(coarse.last().unwrap().1, rows.last().unwrap().1);
}

#[test]
fn a_step_multiple_steps_the_fmu_every_n_points_and_holds_its_outputs() {
    // 30 s points up to 660 s, dynamics every 4: steps of 120 s ending at 120, …, 600 s, then 60 s to stop.
    let rows = run(&plan(&dynamics(660.0, r#""step": 30"#, 4)));
    assert_eq!((rows.len(), rows[22].0), (23, 660.0));
    let by_hand: Vec<(f64, f64)> = (0..5).map(|j| (j as f64 * 120.0, 120.0)).chain([(600.0, 60.0)]).collect();
    let hand = dynamics_by_hand(660.0, &by_hand);
    for (k, row) in rows.iter().enumerate().skip(1) {
        // At point k the outputs are those of the FMU's last step end: point 4·⌊k/4⌋, or stop.
        let expected = if k == 22 {
            &hand[5]
        } else if k >= 4 {
            &hand[k / 4 - 1]
        } else {
            &rows[0].1
        };
        assert!(&row.1 == expected, "point {k} (t = {} s): not the outputs of the last step of the FMU", row.0);
    }
    assert_ne!(rows[3].1, rows[4].1, "the FMU stepped at point 4");
}

#[test]
fn a_decimated_camera_feeds_the_filter_its_held_sample() {
    // The 1 Hz camera stepped every 2 s: its latest sample is tagged at its own last step end, held for 2 s.
    let text = nav(12.0, r#""step": 1.0"#)
        .replace(r#""path": "StereoCamera.fmu","#, r#""path": "StereoCamera.fmu", "every": 2,"#);
    let p = plan(&text);
    let (cam, navi) = (p.index("camera").unwrap(), p.index("navigation").unwrap());
    let mut sys = System::instantiate(&p, "d").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    let cam_t = p.fmus[cam].vrs(&["meas.t"]).unwrap();
    let nav_t = p.fmus[navi].vrs(&["meas.t"]).unwrap();
    while sys.advance().unwrap() {
        let k = sys.t as usize;
        let tag = sys.members[cam].inst.get_real(&cam_t).unwrap()[0];
        assert_eq!(tag, (2 * (k / 2)) as f64, "t = {} s", sys.t);
        // The filter (after the camera in the order) got the held sample as its input.
        assert_eq!(sys.members[navi].inst.get_real(&nav_t).unwrap()[0], tag, "t = {} s", sys.t);
    }
    assert_eq!(sys.t, 12.0);
}

#[test]
fn a_discarded_step_stops_the_run_naming_the_fmu_the_time_and_the_step() {
    let p = plan(
        r#"{ "step": 0.5, "stop": 10, "order": ["camera"], "connections": [],
            "fmus": { "camera": { "path": "StereoCamera.fmu" } } }"#,
    );
    let mut sys = System::instantiate(&p, "x").unwrap();
    sys.initialize(|_, _| Ok(Vec::new())).unwrap();
    assert!(sys.advance().unwrap() && sys.advance().unwrap() && sys.advance().unwrap());
    // Not a unit quaternion: the camera answers its next sample with fmi2Discard.
    let q = p.fmus[0].vrs(&["target.q[1]", "target.q[2]", "target.q[3]", "target.q[4]"]).unwrap();
    sys.members[0].inst.set_real(&q, &[0.0; 4]).unwrap();
    let e = sys.advance().unwrap_err();
    assert!(
        matches!(&e, MasterError::Step { fmu, t, h, status: Status::Discard, .. } if fmu == "camera" && *t == 1.5 && *h == 0.5),
        "{e:?}"
    );
    let s = e.to_string();
    assert!(s.contains("FMU 'camera' returned fmi2Discard from fmi2DoStep at t = 1.5 s with h = 0.5 s"), "{s}");
    assert!(s.contains("target.q"), "the FMU's reason is in the error: {s}");
}

#[test]
fn a_duration_off_the_grid_and_a_schedule_in_a_fixed_step_campaign_are_errors() {
    let cfg = NavCampaign { runs: 1, seed: 1, duration: Some(40.5), record: None };
    let e = campaign::run(&campaign::default_system_file(), &common::fmu_dir(), &cfg, &[Point::default()]).unwrap_err();
    let s = e.to_string();
    assert!(s.contains("nav.json: step: the window from 0 to stop (40.5) is 40.5 s long, not a whole number"), "{s}");
    let file = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("nav_scheduled.json");
    std::fs::write(&file, nav(3800.0, r#""schedule": [{"from": 0, "step": 1}, {"from": 100, "step": 2}]"#)).unwrap();
    let cfg = NavCampaign { duration: Some(10.0), ..cfg };
    let s = campaign::run(&file, &common::fmu_dir(), &cfg, &[Point::default()]).unwrap_err().to_string();
    assert!(s.contains("nav_scheduled.json: schedule: this runner samples its series at one fixed"), "{s}");
}
