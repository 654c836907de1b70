//! The fault-injection model through its variable table: exact pass-through (random inputs, NaN payloads), the
//! activity window and its timing, each fault kind against a hand computation, the impulse rule of the plant,
//! state replay, bad parameters, and the reference result.

use cislunar_faults::schedule::Kind;
use cislunar_faults::FaultModel;
use fmi2::{Causality, Context, FmuModel, LogKind, Value};
use nalgebra::Vector3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

type Sim = fmi2::testing::Sim<FaultModel>;

/// One scheduled fault, as parameters.
#[derive(Clone, Copy)]
struct Spec {
    kind: Kind,
    start: f64,
    duration: f64,
    magnitude: f64,
    axis: [f64; 3],
    select: f64,
}

fn spec(kind: Kind, start: f64, duration: f64) -> Spec {
    Spec { kind, start, duration, magnitude: 0.0, axis: [0.0; 3], select: 1.0 }
}

/// Fault-injection readings and settings on top of the shared [`fmi2::testing::Sim`].
trait Faults {
    fn fault(&mut self, j: usize, f: Spec) -> &mut Self;
    fn cmd(&mut self, a: [f64; 3], dv: [f64; 3], count: i32) -> &mut Self;
    fn marker(&mut self, i: usize, z: [f64; 4], valid: bool) -> &mut Self;
    fn z(&self, i: usize) -> [f64; 4];
    fn valid(&self, i: usize) -> bool;
    /// One step of `h` with a detached context; returns the messages logged.
    fn step_log(&mut self, h: f64) -> Vec<(LogKind, String)>;
}

impl Faults for Sim {
    fn fault(&mut self, j: usize, f: Spec) -> &mut Self {
        self.set_int(&format!("fault[{j}].kind"), f.kind.code())
            .set(&format!("fault[{j}].start"), f.start)
            .set(&format!("fault[{j}].duration"), f.duration)
            .set(&format!("fault[{j}].magnitude"), f.magnitude)
            .set_vec(&format!("fault[{j}].axis"), &f.axis)
            .set(&format!("fault[{j}].select"), f.select)
    }
    fn cmd(&mut self, a: [f64; 3], dv: [f64; 3], count: i32) -> &mut Self {
        self.set_vec("cmd.u.a", &a).set_vec("cmd.u.dv", &dv).set_int("cmd.u.dv_count", count)
    }
    fn marker(&mut self, i: usize, z: [f64; 4], valid: bool) -> &mut Self {
        for (k, c) in ["uL", "vL", "uR", "vR"].iter().enumerate() {
            self.set(&format!("cam.meas[{i}].{c}"), z[k]);
        }
        self.set_bool(&format!("cam.meas[{i}].valid"), valid)
    }
    fn z(&self, i: usize) -> [f64; 4] {
        ["uL", "vL", "uR", "vR"].map(|c| self.get(&format!("meas[{i}].{c}")))
    }
    fn valid(&self, i: usize) -> bool {
        self.bool(&format!("meas[{i}].valid"))
    }
    fn step_log(&mut self, h: f64) -> Vec<(LogKind, String)> {
        let mut ctx = Context::new(None);
        self.m.do_step(&mut self.v, self.t, h, &mut ctx).unwrap();
        self.t += h;
        ctx.messages().to_vec()
    }
}

/// 25 valid markers with distinct pixels, slots 26..64 invalid.
fn camera_frame(s: &mut Sim, t: f64) {
    s.set("cam.meas.t", t);
    for i in 1..=64 {
        let x = i as f64;
        s.marker(i, [100.0 + 10.0 * x + t, 200.0 + 5.0 * x, 150.0 + 10.0 * x + t, 200.0 + 5.0 * x], i <= 25);
    }
}

/// Output name of input `name` (`cmd.u.a[1]` → `u.a[1]`, `cam.meas.t` → `meas.t`, `gs.xlink.t` → `xlink.t`).
fn output_of(name: &str) -> &str {
    ["cmd.", "cam.", "gs."].iter().find_map(|p| name.strip_prefix(p)).expect("every input has a path prefix")
}

/// Every input's value and its output's value, compared bit for bit; returns the first mismatch.
fn mismatch(s: &Sim) -> Option<String> {
    let bits = |v: &Value| match v {
        Value::Real(x) => x.to_bits(),
        Value::Integer(i) => *i as u64,
        Value::Boolean(b) => *b as u64,
        Value::String(_) => unreachable!("no string inputs"),
    };
    s.vars.iter().filter(|v| v.causality == Causality::Input).find_map(|v| {
        let (a, b) = (s.v.get(s.vr(&v.name)).unwrap(), s.v.get(s.vr(output_of(&v.name))).unwrap());
        (bits(a) != bits(b)).then(|| format!("{} = {a:?} but {} = {b:?}", v.name, output_of(&v.name)))
    })
}

/// A random Real: random bits (any NaN payload, infinities, subnormals) half of the time, else a special value.
fn random_real(rng: &mut ChaCha8Rng) -> f64 {
    const SPECIAL: [u64; 10] = [
        0x7ff0_0000_0000_0001, // signalling NaN, payload 1
        0x7ff8_0000_dead_beef, // quiet NaN with a payload
        0xfff4_0000_0000_0abc, // negative signalling NaN
        0x7ff0_0000_0000_0000, // +inf
        0xfff0_0000_0000_0000, // -inf
        0x8000_0000_0000_0000, // -0
        0x0000_0000_0000_0001, // smallest subnormal
        0x7fef_ffff_ffff_ffff, // f64::MAX
        0x3ff0_0000_0000_0000, // 1
        0x0000_0000_0000_0000, // +0
    ];
    if rng.random::<bool>() {
        f64::from_bits(rng.random::<u64>())
    } else {
        f64::from_bits(SPECIAL[rng.random_range(0..SPECIAL.len())])
    }
}

/// Sets every input to a random value.
fn randomise_inputs(s: &mut Sim, rng: &mut ChaCha8Rng) {
    let inputs: Vec<(String, fmi2::VarType)> =
        s.vars.iter().filter(|v| v.causality == Causality::Input).map(|v| (v.name.clone(), v.ty)).collect();
    for (name, ty) in inputs {
        match ty {
            fmi2::VarType::Real => s.set(&name, random_real(rng)),
            fmi2::VarType::Integer => s.set_int(&name, rng.random::<i32>()),
            fmi2::VarType::Boolean => s.set_bool(&name, rng.random::<bool>()),
            fmi2::VarType::String => unreachable!(),
        };
    }
}

#[test]
fn table_passes_the_layer_checks() {
    fmi2::check_model::<FaultModel>().unwrap();
}

#[test]
fn checked_in_model_description_is_current() {
    fmi2::testing::check_model_description::<FaultModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/FaultInjection.xml"
    )));
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<FaultModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/readme.md"
    )));
}

/// Every input has its output with the source FMU's name, of the same type, and every pass-through output has its
/// input: the destinations connect to FaultInjection exactly as to the source.
#[test]
fn every_input_has_the_output_of_the_source_name() {
    let s = Sim::default();
    let inputs: Vec<_> = s.vars.iter().filter(|v| v.causality == Causality::Input).collect();
    let outputs: Vec<_> = s.vars.iter().filter(|v| v.causality == Causality::Output).collect();
    for i in &inputs {
        let o = outputs.iter().find(|o| o.name == output_of(&i.name)).unwrap_or_else(|| panic!("{}", i.name));
        assert_eq!((o.ty, o.unit), (i.ty, i.unit), "{}", i.name);
    }
    assert_eq!(outputs.len(), inputs.len() + 2, "pass-through outputs plus faults.active and faults.started");
    // 10 actuator, 1 + 64·5 + 1 camera, 2·3·5 + 4 ground inputs.
    assert_eq!(inputs.len(), 10 + 322 + 34);
    for n in ["u.dv_count", "meas[64].vR", "markers.checksum", "chaser.meas[3].station", "xlink.rate"] {
        assert!(outputs.iter().any(|o| o.name == n), "{n}");
    }
}

/// No fault scheduled: every output equals its input bit for bit at initialisation and on each of 400 steps of
/// random inputs (random bit patterns, NaN payloads, infinities, subnormals, random integers and flags).
#[test]
fn no_fault_is_an_exact_pass_through_of_random_inputs() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut s = Sim::default();
    randomise_inputs(&mut s, &mut rng);
    s.init().unwrap();
    assert_eq!(mismatch(&s), None, "at initialisation");
    let mut nans = 0;
    for k in 0..400 {
        randomise_inputs(&mut s, &mut rng);
        nans += (1..=64).filter(|i| s.get(&format!("cam.meas[{i}].uL")).is_nan()).count();
        s.step(0.5).unwrap();
        assert_eq!(mismatch(&s), None, "step {k}");
        assert_eq!((s.int("faults.active"), s.int("faults.started")), (0, 0));
    }
    assert!(nans > 1000, "the draw exercised NaN inputs ({nans})");
    eprintln!("401 communication points x 366 inputs bit-identical; {nans} NaN uL inputs among them");
}

/// Faults of every kind, outside their window [3, 5) s: an exact pass-through before and after it (nothing leaks
/// before the window or stays after it; the random counter changes every step, so no impulse stays latched).
#[test]
fn faults_outside_their_window_leave_the_outputs_untouched() {
    for batch in Kind::ALL[1..].chunks(8) {
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let mut s = Sim::default();
        for (j, k) in batch.iter().enumerate() {
            s.fault(j + 1, Spec { magnitude: 0.1, axis: [1.0, 1.0, 0.0], select: 0.5, ..spec(*k, 3.0, 2.0) });
        }
        randomise_inputs(&mut s, &mut rng);
        s.init().unwrap();
        assert_eq!(mismatch(&s), None, "at initialisation");
        for k in 1..=100 {
            randomise_inputs(&mut s, &mut rng);
            s.step(1.0).unwrap();
            if !(3..5).contains(&k) {
                assert_eq!(mismatch(&s), None, "{batch:?} at t = {k} s");
            } else {
                assert_eq!(s.int("faults.active"), (1 << batch.len()) - 1);
            }
        }
    }
}

/// The window [start, start + duration) is evaluated at the communication point the outputs stand for: the step's
/// end time t + h (and 0 at initialisation). Start and end are logged with time, kind and slot, and counted.
#[test]
fn faults_are_active_on_their_window_at_the_step_end_time_and_logged() {
    let mut s = Sim::default();
    s.fault(2, spec(Kind::StuckOff, 3.0, 2.0)).fault(5, spec(Kind::CameraDropout, 0.0, 1.0));
    s.cmd([1e-3, 0.0, 0.0], [0.0; 3], 0);
    camera_frame(&mut s, 0.0);
    let mut ctx = Context::new(None);
    s.m.initialize(&mut s.v, &mut ctx).unwrap();
    assert_eq!((s.int("faults.active"), s.int("faults.started")), (0b1_0000, 1), "dropout active at t = 0");
    assert!(ctx.messages().iter().any(|(_, m)| m == "t = 0 s: fault[5] (camera_dropout) starts, window [0, 1) s"));
    let mut rows = vec![];
    let mut log = vec![];
    for _ in 0..6 {
        log.extend(s.step_log(1.0));
        rows.push((s.t, s.int("faults.active"), s.get("u.a[1]"), s.valid(1)));
    }
    // Step (t, t + 1] → outputs at t + 1: dropout inactive from 1, stuck-off active at 3 and 4, not at 5.
    assert_eq!(
        rows,
        vec![
            (1.0, 0, 1e-3, true),
            (2.0, 0, 1e-3, true),
            (3.0, 0b10, 0.0, true),
            (4.0, 0b10, 0.0, true),
            (5.0, 0, 1e-3, true),
            (6.0, 0, 1e-3, true),
        ]
    );
    assert_eq!(s.int("faults.started"), 2);
    let msgs: Vec<&str> = log.iter().map(|(_, m)| m.as_str()).collect();
    assert_eq!(
        msgs,
        vec![
            "t = 1 s: fault[5] (camera_dropout) ends",
            "t = 3 s: fault[2] (thruster_stuck_off) starts, window [3, 5) s",
            "t = 5 s: fault[2] (thruster_stuck_off) ends",
        ]
    );
}

/// A window between two communication points is never applied: warned once, not counted as begun.
#[test]
fn a_window_between_communication_points_is_warned_and_not_counted() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::StuckOff, 2.2, 0.5));
    s.init().unwrap();
    let mut warnings = vec![];
    for _ in 0..5 {
        warnings.extend(s.step_log(1.0).into_iter().filter(|(k, _)| *k == LogKind::Warning));
        assert_eq!(s.int("faults.active"), 0);
    }
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].1.contains("fault[1]") && warnings[0].1.contains("never applied"), "{warnings:?}");
    assert_eq!(s.int("faults.started"), 0);
}

/// The plant's rule (fmus/dynamics/src/lib.rs `do_step`): u.dv is applied when u.dv_count differs from the
/// count it last saw. Replayed on the outputs, a missed burn removes exactly the impulses whose counter changes
/// inside the window; the others arrive whole; the counter is always passed.
#[test]
fn missed_burn_removes_exactly_the_impulses_commanded_inside_the_window() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::MissedBurn, 10.0, 10.0));
    s.init().unwrap();
    // Impulse n (counter n) commanded at the step ending at t_n.
    let impulses = [
        (5.0, [0.1, 0.0, 0.0]),
        (10.0, [0.0, 0.2, 0.0]),
        (15.0, [0.0, 0.0, 0.3]),
        (19.0, [0.4, 0.0, 0.0]),
        (20.0, [0.0, 0.5, 0.0]),
    ];
    let (mut plant_count, mut applied) = (0, Vector3::zeros());
    let mut count = 0;
    let mut zero_after_window = false;
    for k in 1..=30 {
        let te = k as f64;
        if let Some(n) = impulses.iter().position(|(t, _)| *t == te) {
            count = n as i32 + 1;
            s.cmd([0.0; 3], impulses[n].1, count);
        }
        s.step(1.0).unwrap();
        assert_eq!(s.int("u.dv_count"), count, "the counter is passed");
        // Plant rule on the outputs (read at the next step under Gauss-Seidel feedback; same values).
        if s.int("u.dv_count") != plant_count {
            applied += Vector3::from(s.get_vec::<3>("u.dv"));
            plant_count = s.int("u.dv_count");
        }
        if te == 19.0 {
            zero_after_window = s.get_vec::<3>("u.dv") == [0.0; 3];
        }
    }
    // Impulses at 10, 15, 19 are missed; 5 and 20 (the window is open at 20) arrive.
    assert_eq!(applied, Vector3::new(0.1, 0.5, 0.0));
    assert!(zero_after_window);
    // The missed impulse stays zeroed while its counter holds, after the window: no consumer sees it late.
    let mut s = Sim::default();
    s.fault(1, spec(Kind::MissedBurn, 1.0, 1.0));
    s.init().unwrap();
    s.cmd([0.0; 3], [0.3, 0.0, 0.0], 1);
    s.step(1.0).unwrap();
    for _ in 0..3 {
        s.step(1.0).unwrap();
        assert_eq!((s.get_vec::<3>("u.dv"), s.int("u.dv_count")), ([0.0; 3], 1));
    }
    // No impulse during the window: the command passes unchanged, whatever u.dv holds.
    let mut s = Sim::default();
    s.fault(1, spec(Kind::MissedBurn, 0.0, 100.0));
    s.cmd([1e-3; 3], [0.3, 0.0, 0.0], 4);
    s.init().unwrap();
    s.step(1.0).unwrap();
    assert_eq!((s.get_vec::<3>("u.dv"), s.get_vec::<3>("u.a")), ([0.3, 0.0, 0.0], [1e-3; 3]));
}

/// Burn magnitude error: u.dv and u.a scaled by 1 + magnitude (10 % overburn).
#[test]
fn burn_magnitude_error_scales_impulse_and_acceleration() {
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: 0.1, ..spec(Kind::BurnMagnitude, 1.0, 5.0) });
    s.init().unwrap();
    let (a, dv) = ([1e-3, -2e-3, 3e-4], [0.05, 0.02, -0.01]);
    s.cmd(a, dv, 1);
    s.step(1.0).unwrap();
    assert_eq!(s.get_vec::<3>("u.dv"), dv.map(|x| x * 1.1));
    assert_eq!(s.get_vec::<3>("u.a"), a.map(|x| x * 1.1));
    assert_eq!(s.get_vec::<3>("u.alpha"), [0.0; 3]);
}

/// Burn pointing error: the vector keeps its norm and turns by `magnitude` about the unit part of `axis`
/// perpendicular to it (the cross product of input and output points along that axis).
#[test]
fn burn_pointing_error_rotates_by_the_angle_about_the_perpendicular_axis() {
    let angle = 0.05;
    let axis = [0.3, 1.0, 0.2];
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: angle, axis, ..spec(Kind::BurnPointing, 1.0, 5.0) });
    s.init().unwrap();
    let (a, dv) = (Vector3::new(1e-3, -2e-3, 3e-4), Vector3::new(0.05, 0.02, -0.01));
    s.cmd(a.into(), dv.into(), 1);
    s.step(1.0).unwrap();
    for (name, x) in [("u.dv", dv), ("u.a", a)] {
        let y = Vector3::from(s.get_vec::<3>(name));
        assert!((y.norm() - x.norm()).abs() <= 1e-15 * x.norm(), "{name}: norm {} vs {}", y.norm(), x.norm());
        let turned = x.cross(&y).norm().atan2(x.dot(&y));
        assert!((turned - angle).abs() < 1e-12, "{name}: turned {turned}");
        let ax = Vector3::from(axis);
        let n = (ax - x * ax.dot(&x) / x.norm_squared()).normalize();
        assert!((x.cross(&y).normalize() - n).norm() < 1e-12, "{name}: rotation axis");
    }
    // An axis parallel to the burn still gives a rotation by the angle (about some perpendicular).
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: angle, axis: [2.0, 0.0, 0.0], ..spec(Kind::BurnPointing, 0.0, 5.0) });
    s.cmd([0.0; 3], [0.1, 0.0, 0.0], 0);
    s.init().unwrap();
    s.cmd([0.0; 3], [0.1, 0.0, 0.0], 1);
    s.step(1.0).unwrap();
    let y = Vector3::from(s.get_vec::<3>("u.dv"));
    assert!((y.norm() - 0.1).abs() < 1e-15 && (y[0] / 0.1 - angle.cos()).abs() < 1e-14, "{y}");
}

/// Stuck-on adds magnitude · unit(axis) to u.a; stuck-off zeroes u.a; neither touches u.dv or u.alpha.
#[test]
fn stuck_thrusters_add_a_constant_acceleration_or_zero_it() {
    let (a, dv, alpha) = ([1e-3, -2e-3, 3e-4], [0.05, 0.0, 0.0], [1e-5, 2e-5, 3e-5]);
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: 2e-3, axis: [0.0, 3.0, 4.0], ..spec(Kind::StuckOn, 0.0, 5.0) });
    s.fault(2, spec(Kind::StuckOff, 5.0, 5.0));
    s.cmd(a, dv, 0).set_vec("cmd.u.alpha", &alpha);
    s.init().unwrap();
    assert_eq!(s.get_vec::<3>("u.a"), [a[0], a[1] + 2e-3 * 0.6, a[2] + 2e-3 * 0.8]);
    for _ in 0..5 {
        s.step(1.0).unwrap();
    }
    assert_eq!(s.int("faults.active"), 0b10);
    assert_eq!((s.get_vec::<3>("u.a"), s.get_vec::<3>("u.dv"), s.get_vec::<3>("u.alpha")), ([0.0; 3], dv, alpha));
}

/// Dropout: every marker invalid with the camera's fill −1; the time tag and checksum pass.
#[test]
fn camera_dropout_invalidates_every_marker() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::CameraDropout, 2.0, 60.0));
    camera_frame(&mut s, 0.0);
    s.set_int("cam.markers.checksum", 1234);
    s.init().unwrap();
    for k in 1..=3 {
        camera_frame(&mut s, k as f64);
        s.step(1.0).unwrap();
    }
    assert!((1..=64).all(|i| !s.valid(i) && s.z(i) == [-1.0; 4]));
    assert_eq!((s.get("meas.t"), s.int("markers.checksum")), (3.0, 1234));
}

/// Frozen frame: the pixels and flags of the last frame before the window repeat while the time tag advances.
#[test]
fn frozen_frame_repeats_the_last_pre_fault_pixels_with_advancing_tags() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::FrozenFrame, 3.0, 3.0));
    camera_frame(&mut s, 0.0);
    s.init().unwrap();
    let mut before = vec![];
    for k in 1..=7 {
        camera_frame(&mut s, k as f64);
        s.step(1.0).unwrap();
        if k == 2 {
            before = (1..=64).map(|i| (s.z(i), s.valid(i))).collect();
        }
        let now: Vec<_> = (1..=64).map(|i| (s.z(i), s.valid(i))).collect();
        assert_eq!(s.get("meas.t"), k as f64, "the tag advances");
        if (3..6).contains(&k) {
            assert_eq!(now, before, "frozen at {k}");
        } else {
            assert_eq!(s.z(1)[0], 110.0 + k as f64, "live at {k}");
        }
    }
}

/// Outliers: round(0.2 · 25) = 5 valid markers, the same over the window, each shifted by `magnitude` px in one
/// direction in both images (v_L = v_R kept); the others are untouched. The subset follows the seed.
#[test]
fn marker_outliers_shift_a_seeded_fifth_of_the_markers_by_the_magnitude() {
    let run = |seed: i32| {
        let mut s = Sim::default();
        s.set_int("seed", seed).fault(3, Spec { magnitude: 8.0, select: 0.2, ..spec(Kind::MarkerOutliers, 1.0, 10.0) });
        camera_frame(&mut s, 0.0);
        s.init().unwrap();
        let mut subsets = vec![];
        for k in 1..=4 {
            camera_frame(&mut s, k as f64);
            s.step(1.0).unwrap();
            let mut hit = vec![];
            for i in 1..=64 {
                let x = i as f64;
                let t = k as f64;
                let input = [100.0 + 10.0 * x + t, 200.0 + 5.0 * x, 150.0 + 10.0 * x + t, 200.0 + 5.0 * x];
                let z = s.z(i);
                if z != input {
                    let (du, dv) = (z[0] - input[0], z[1] - input[1]);
                    assert!(((du * du + dv * dv).sqrt() - 8.0).abs() < 1e-9, "marker {i}: shift ({du}, {dv})");
                    assert!((z[2] - input[2] - du).abs() < 1e-9 && (z[3] - input[3] - dv).abs() < 1e-9);
                    hit.push(i);
                }
                assert_eq!(s.valid(i), i <= 25);
            }
            subsets.push(hit);
        }
        assert_eq!(subsets[0].len(), 5, "{subsets:?}");
        assert!(subsets.iter().all(|h| *h == subsets[0]), "{subsets:?}");
        assert!(subsets[0].iter().all(|&i| i <= 25), "only valid markers");
        subsets[0].clone()
    };
    assert_eq!(run(1), run(1));
    assert_ne!(run(1), run(2));
}

/// Pixel bias: magnitude · unit(axis[1], axis[2]) on (u, v) of every valid marker in both images; invalid
/// markers keep their input.
#[test]
fn pixel_bias_shifts_every_valid_marker() {
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: 5.0, axis: [3.0, -4.0, 0.0], ..spec(Kind::PixelBias, 0.0, 10.0) });
    camera_frame(&mut s, 0.0);
    s.init().unwrap();
    for i in 1..=64 {
        let x = i as f64;
        let input = [100.0 + 10.0 * x, 200.0 + 5.0 * x, 150.0 + 10.0 * x, 200.0 + 5.0 * x];
        let expect = if i <= 25 { [input[0] + 3.0, input[1] - 4.0, input[2] + 3.0, input[3] - 4.0] } else { input };
        assert_eq!(s.z(i), expect, "marker {i}");
    }
}

/// Occlusion: round(0.4 · 25) = 10 markers invalid (fill −1), the same 10 over the window; then all back.
#[test]
fn occluded_markers_are_a_fixed_seeded_subset() {
    let mut s = Sim::default();
    s.fault(1, Spec { select: 0.4, ..spec(Kind::MarkersOccluded, 1.0, 3.0) });
    camera_frame(&mut s, 0.0);
    s.init().unwrap();
    let mut sets = vec![];
    for k in 1..=4 {
        camera_frame(&mut s, k as f64);
        s.step(1.0).unwrap();
        let lost: Vec<usize> = (1..=25).filter(|&i| !s.valid(i)).collect();
        assert!(lost.iter().all(|&i| s.z(i) == [-1.0; 4]));
        sets.push(lost);
    }
    assert_eq!(sets[0].len(), 10);
    assert!(sets[..3].iter().all(|x| *x == sets[0]), "{sets:?}");
    assert!(sets[3].is_empty(), "window over at 4");
}

/// Loss of ground contact: every station measurement invalid, the cross-link kept (kind 11) or lost (kind 12);
/// other fields pass; select = 1/3 loses exactly one station, for both spacecraft.
#[test]
fn ground_loss_invalidates_the_stations_and_optionally_the_crosslink() {
    let set_all = |s: &mut Sim| {
        for c in ["target", "chaser"] {
            for k in 1..=3 {
                s.set_bool(&format!("gs.{c}.meas[{k}].valid"), true)
                    .set(&format!("gs.{c}.meas[{k}].range"), 4e8 + k as f64);
            }
        }
        s.set_bool("gs.xlink.valid", true);
    };
    let lost = |s: &Sim| -> Vec<(usize, bool)> {
        (1..=3)
            .map(|k| (k, s.bool(&format!("target.meas[{k}].valid")) || s.bool(&format!("chaser.meas[{k}].valid"))))
            .collect()
    };
    for (kind, xlink) in [(Kind::GroundLoss, true), (Kind::GroundAndCrosslinkLoss, false)] {
        let mut s = Sim::default();
        s.fault(1, spec(kind, 0.0, 10.0));
        set_all(&mut s);
        s.init().unwrap();
        assert!(lost(&s).iter().all(|(_, v)| !v));
        assert_eq!(s.bool("xlink.valid"), xlink);
        assert_eq!(s.get("chaser.meas[2].range"), 4e8 + 2.0);
    }
    let mut s = Sim::default();
    s.fault(1, Spec { select: 1.0 / 3.0, ..spec(Kind::GroundLoss, 0.0, 10.0) });
    set_all(&mut s);
    s.init().unwrap();
    let down: Vec<usize> = (1..=3).filter(|&k| !s.bool(&format!("target.meas[{k}].valid"))).collect();
    assert_eq!(down.len(), 1);
    assert!(!s.bool(&format!("chaser.meas[{}].valid", down[0])));
    assert_eq!((1..=3).filter(|&k| s.bool(&format!("chaser.meas[{k}].valid"))).count(), 2);
}

/// A serialised and restored model (mid-window, with a latched impulse, a drawn subset and a held frame)
/// continues bit-identically.
#[test]
fn restored_state_replays_bit_identically() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::MissedBurn, 2.0, 6.0))
        .fault(2, Spec { magnitude: 3.0, select: 0.3, ..spec(Kind::MarkerOutliers, 1.0, 8.0) })
        .fault(3, spec(Kind::FrozenFrame, 3.0, 2.0))
        .fault(4, Spec { magnitude: 0.02, axis: [0.0, 0.0, 1.0], ..spec(Kind::BurnPointing, 0.0, 9.0) });
    camera_frame(&mut s, 0.0);
    s.init().unwrap();
    for k in 1..=3 {
        drive(&mut s, k);
    }
    let bytes = postcard::to_allocvec(&s.m).unwrap();
    let mut copy = s.clone();
    copy.m = postcard::from_bytes(&bytes).unwrap();
    for k in 4..=12 {
        drive(&mut s, k);
        drive(&mut copy, k);
        assert_eq!(format!("{:?}", s.v), format!("{:?}", copy.v), "step {k}");
    }
}

#[test]
fn bad_parameters_are_rejected_with_the_variable_value_and_reason() {
    type Setting = Box<dyn Fn(&mut Sim)>;
    let cases: [(Setting, &str); 10] = [
        (
            Box::new(|s| {
                s.set_int("fault[3].kind", 13);
            }),
            "fault[3].kind = 13: unknown fault kind",
        ),
        (
            Box::new(|s| {
                s.set_int("fault[1].kind", -1);
            }),
            "fault[1].kind = -1: unknown fault kind",
        ),
        (
            Box::new(|s| {
                s.fault(2, spec(Kind::StuckOff, 0.0, -1.0));
            }),
            "fault[2].duration = -1: must be finite and >= 0",
        ),
        (
            Box::new(|s| {
                s.fault(4, Spec { magnitude: f64::NAN, ..spec(Kind::CameraDropout, 0.0, 1.0) });
            }),
            "fault[4].magnitude = NaN: must be finite",
        ),
        (
            Box::new(|s| {
                s.fault(5, Spec { magnitude: 1e-3, ..spec(Kind::StuckOn, 0.0, 1.0) });
            }),
            "fault[5].axis = [0, 0, 0]: thruster_stuck_on needs a finite non-zero direction",
        ),
        (
            Box::new(|s| {
                s.fault(6, Spec { magnitude: 0.1, ..spec(Kind::BurnPointing, 0.0, 1.0) });
            }),
            "fault[6].axis = [0, 0, 0]: burn_pointing needs",
        ),
        (
            Box::new(|s| {
                s.fault(7, Spec { magnitude: 1.0, axis: [1.0, 0.0, 1.0], ..spec(Kind::PixelBias, 0.0, 1.0) });
            }),
            "fault[7].axis[3] = 1: pixel_bias is a (u, v) direction",
        ),
        (
            Box::new(|s| {
                s.fault(8, Spec { select: 1.5, ..spec(Kind::MarkersOccluded, 0.0, 1.0) });
            }),
            "fault[8].select = 1.5: markers_occluded needs a fraction in [0, 1]",
        ),
        (
            Box::new(|s| {
                s.set_int("seed", -2);
            }),
            "seed = -2: must be >= 0",
        ),
        (
            Box::new(|s| {
                s.fault(2, spec(Kind::GroundLoss, f64::INFINITY, 1.0));
            }),
            "fault[2].start = inf: must be finite",
        ),
    ];
    for (set, expect) in cases {
        let m = Sim::init_error(set);
        assert!(m.starts_with(expect), "{m}\n expected: {expect}");
    }
    for (kind, mag, why) in [
        (Kind::BurnMagnitude, -1.5, "scale factor"),
        (Kind::BurnPointing, 4.0, "[0, pi]"),
        (Kind::MarkerOutliers, -1.0, ">= 0"),
    ] {
        let m = Sim::init_error(|s| {
            s.fault(1, Spec { magnitude: mag, axis: [1.0, 0.0, 0.0], ..spec(kind, 0.0, 1.0) });
        });
        assert!(m.starts_with(&format!("fault[1].magnitude = {mag}")) && m.contains(why), "{m}");
    }
}

/// Regression against the committed reference result (fmus/faults/reference.csv): 30 one-second steps of a
/// scripted command (acceleration ramp, impulses at 4, 8, 12, 22 s) and camera frame, with two faults: a 0.1 rad
/// burn pointing error on [6, 14) s about z and 50 % marker outliers of 5 px on [10, 20) s. Regenerate
/// deliberately with `CISLUNAR_UPDATE_REFERENCE=1`.
#[test]
fn reference_result_regression() {
    let mut s = Sim::default();
    s.fault(1, Spec { magnitude: 0.1, axis: [0.0, 0.0, 1.0], ..spec(Kind::BurnPointing, 6.0, 8.0) })
        .fault(2, Spec { magnitude: 5.0, select: 0.5, ..spec(Kind::MarkerOutliers, 10.0, 10.0) });
    camera_frame(&mut s, 0.0);
    s.init().unwrap();
    let mut header = vec!["time".to_string()];
    header.extend(["u.a[1]", "u.a[2]", "u.dv[1]", "u.dv[2]", "u.dv_count", "meas.t"].map(String::from));
    for i in 1..=4 {
        header.extend(["uL", "vL"].map(|c| format!("meas[{i}].{c}")));
    }
    header.extend(["faults.active", "faults.started"].map(String::from));
    let mut rows = vec![];
    let mut count = 0;
    for k in 1..=30 {
        let t = k as f64;
        if [4, 8, 12, 22].contains(&k) {
            count += 1;
        }
        s.cmd([1e-4 * t, 5e-5, 0.0], [0.02 * count as f64, 0.01, 0.0], count);
        camera_frame(&mut s, t);
        s.step(1.0).unwrap();
        let mut row = vec![s.t];
        row.extend([s.get("u.a[1]"), s.get("u.a[2]"), s.get("u.dv[1]"), s.get("u.dv[2]")]);
        row.extend([s.int("u.dv_count") as f64, s.get("meas.t")]);
        for i in 1..=4 {
            row.extend(&s.z(i)[..2]);
        }
        row.extend([s.int("faults.active") as f64, s.int("faults.started") as f64]);
        rows.push(row);
    }
    fmi2::testing::check_reference(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference.csv")),
        &header,
        &rows,
        |_, _| 1e-12,
    );
}

/// Sets a camera frame and a command for step `k` and steps 1 s.
fn drive(s: &mut Sim, k: usize) {
    camera_frame(s, k as f64);
    s.cmd([1e-3 * k as f64, 2e-4, 0.0], [0.01 * k as f64, 0.0, 0.02], (k / 2) as i32);
    s.step(1.0).unwrap();
}

/// Every fault kind's parameters, windows opening at 6 s (after the tuning at 4 s).
fn tuned_schedule(s: &mut Sim) {
    s.set_int("seed", 7);
    s.fault(1, spec(Kind::MissedBurn, 6.0, 4.0))
        .fault(2, Spec { magnitude: 3.0, select: 0.3, ..spec(Kind::MarkerOutliers, 6.0, 8.0) })
        .fault(3, spec(Kind::FrozenFrame, 7.0, 2.0))
        .fault(4, Spec { magnitude: 0.02, axis: [0.0, 0.0, 1.0], ..spec(Kind::BurnPointing, 6.0, 9.0) })
        .fault(5, Spec { magnitude: 1e-3, axis: [1.0, 0.0, 0.0], ..spec(Kind::StuckOn, 8.0, 3.0) })
        .fault(6, Spec { select: 0.67, ..spec(Kind::GroundLoss, 6.0, 5.0) })
        .fault(7, Spec { select: 0.4, ..spec(Kind::MarkersOccluded, 9.0, 3.0) });
}

/// Every output, by its bits.
fn outputs(s: &Sim) -> Vec<(String, String)> {
    let vars = s.vars.iter().filter(|v| v.causality == Causality::Output);
    vars.map(|v| (v.name.clone(), format!("{:?}", s.v.get(s.vr(&v.name)).unwrap()))).collect()
}

#[test]
fn a_fault_tuned_before_its_window_equals_one_set_at_initialisation() {
    // At initialisation: the schedule from the start.
    let mut a = Sim::default();
    tuned_schedule(&mut a);
    camera_frame(&mut a, 0.0);
    a.init().unwrap();
    // No fault at initialisation, the same schedule set (tuned) after step 4, before any window opens.
    let mut b = Sim::default();
    b.set_int("seed", 7);
    camera_frame(&mut b, 0.0);
    b.init().unwrap();
    let mut faulted = 0;
    for k in 1..=16 {
        if k == 5 {
            tuned_schedule(&mut b);
        }
        drive(&mut a, k);
        drive(&mut b, k);
        assert_eq!(outputs(&a), outputs(&b), "step {k}");
        faulted += usize::from(mismatch(&a).is_some());
    }
    assert_eq!(a.int("faults.started"), 7, "every tuned fault was active at some point");
    assert!(faulted >= 8, "the faults changed the outputs at {faulted} steps only");
}

#[test]
fn a_retuned_slot_is_a_new_fault_and_a_bad_tuning_fails_the_step() {
    let mut s = Sim::default();
    s.fault(1, spec(Kind::StuckOff, 1.0, 2.0));
    s.init().unwrap();
    s.cmd([1e-3, 0.0, 0.0], [0.0; 3], 0);
    for _ in 0..3 {
        s.step(1.0).unwrap();
    }
    assert_eq!((s.int("faults.started"), s.get("u.a[1]")), (1, 1e-3), "the window [1, 3) s has passed");
    // Re-set to a window in the future: inactive until it opens, then active, and counted as begun again.
    s.fault(1, spec(Kind::StuckOff, 5.0, 2.0));
    s.step(1.0).unwrap();
    assert_eq!((s.int("faults.started"), s.get("u.a[1]")), (0, 1e-3), "t = 4 s");
    s.step(1.0).unwrap();
    assert_eq!((s.int("faults.started"), s.get("u.a[1]")), (1, 0.0), "t = 5 s");
    // An invalid tuning fails the step and names the variable.
    s.set("fault[1].duration", -1.0);
    let mut ctx = Context::new(None);
    let e = s.m.do_step(&mut s.v, s.t, 1.0, &mut ctx).unwrap_err();
    assert!(format!("{e:?}").contains("fault[1].duration = -1"), "{e:?}");
}
