//! The radiometric navigation model through its variable table: layer checks, the default initial state, a
//! Monte Carlo consistency test against a truth propagated with `cislunar::plant` and measurements generated with
//! `cislunar::tracking` (seeded noise drawn here), bad input, state replay and the reference result.

use cislunar::constants::DEFAULT_EPOCH;
use cislunar::ephemeris::{bundled_path, Ephemeris};
use cislunar::frames::Lvlh;
use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, Control, Model, Plant, State, Switches};
use cislunar::spacecraft::default_spacecraft;
use cislunar::tracking::{crosslink, dsn, two_way, Station};
use cislunar_radionav::{RadioNavModel, CRAFT, DEFAULT_CHASER, DEFAULT_TARGET};
use nalgebra::{DMatrix, DVector, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::sync::Arc;

type Sim = fmi2::testing::Sim<RadioNavModel>;

/// Noise 1σ of the generated measurements: the FMU defaults (`sigma.range`, `sigma.rate`, `sigma.xlink_*`).
const SIGMA: [f64; 4] = [1.0, 1e-4, 0.5, 1e-3];
/// Elevation mask of the generated ground measurements.
const MASK: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// The truth: the project's plant (FER4BP, default spacecraft) from the 9:2 NRHO apolune with the chaser at
/// `x_lvlh` (at rest in LVLH).
struct Truth {
    plant: Plant,
    ode: Dop853<{ cislunar::plant::N }>,
    s: State,
    t: f64,
}

impl Truth {
    fn new(x_lvlh: [f64; 3]) -> Self {
        let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        let plant = Plant::new(
            Model::Fer4bp,
            DEFAULT_EPOCH,
            eph,
            default_spacecraft(0),
            default_spacecraft(1),
            Switches::default(),
        )
        .unwrap();
        let (r, v) = plant.synodic.to_mci(0.0, &cislunar::cr3bp::NRHO_9_2.state());
        let mut s = State::zeros();
        s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
        s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
        s[idx::Q_T + 3] = 1.0;
        s[idx::Q_C + 3] = 1.0;
        let (x, xdot) = plant.lvlh(0.0, &s, &Control::default()).from_lvlh(&Vector3::from(x_lvlh), &Vector3::zeros());
        s.fixed_rows_mut::<3>(idx::X).copy_from(&x);
        s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&xdot);
        let ode = Dop853::new(tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]));
        Self { plant, ode, s, t: 0.0 }
    }

    fn step(&mut self, h: f64) {
        let c = Control::default();
        self.s = self.plant.propagate(&mut self.ode, self.t, &self.s, self.t + h, &c, &c).unwrap();
        self.t += h;
    }

    /// (r, v) of spacecraft k.
    fn craft(&self, k: usize) -> (Vector3<f64>, Vector3<f64>) {
        let r = self.s.fixed_rows::<3>(idx::R_T).into_owned();
        let v = self.s.fixed_rows::<3>(idx::V_T).into_owned();
        if k == 0 {
            return (r, v);
        }
        (r + self.s.fixed_rows::<3>(idx::X), v + self.s.fixed_rows::<3>(idx::XDOT))
    }

    /// The 12-state [r_T, v_T, r_C, v_C].
    fn x12(&self) -> DVector<f64> {
        let mut x = DVector::zeros(12);
        for k in 0..2 {
            let (r, v) = self.craft(k);
            x.rows_mut(6 * k, 3).copy_from(&r);
            x.rows_mut(6 * k + 3, 3).copy_from(&v);
        }
        x
    }
}

/// Writes the measurements of the truth at its current time into the filter's inputs, tagged with that time:
/// ground slot k = station k when above the mask and not occulted, the cross-link always; noise from `rng`.
/// `ground` false leaves every ground slot invalid (a gap).
fn measure(s: &mut Sim, truth: &Truth, stations: &[Station], rng: &mut ChaCha8Rng, ground: bool) {
    let mut n = || <StandardNormal as Distribution<f64>>::sample(&StandardNormal, rng);
    let t = truth.t;
    for (k, who) in CRAFT.iter().enumerate() {
        let (r, v) = truth.craft(k);
        for (j, st) in stations.iter().enumerate() {
            let p = format!("{who}.meas[{}]", j + 1);
            // A sample the tracking model cannot compute (light-time iteration) is simply not delivered.
            let m = two_way(&truth.plant.ephemeris, &st.site.itrs(), DEFAULT_EPOCH + t, &r, &v).ok();
            let visible = ground && m.is_some_and(|m| m.elevation > MASK && !m.occulted);
            let (zr, zv) = m.map_or((0.0, 0.0), |m| (m.range + SIGMA[0] * n(), m.rate + SIGMA[1] * n()));
            s.set(&format!("{p}.t"), t)
                .set_int(&format!("{p}.station"), st.id)
                .set_bool(&format!("{p}.valid"), visible);
            s.set(&format!("{p}.range"), zr).set(&format!("{p}.rate"), zv);
        }
    }
    let (rt, vt) = truth.craft(0);
    let (rc, vc) = truth.craft(1);
    let c = crosslink(&(rc - rt), &(vc - vt));
    let (zr, zv) = (c.range + SIGMA[2] * n(), c.rate + SIGMA[3] * n());
    s.set("xlink.t", t).set_bool("xlink.valid", true).set("xlink.range", zr).set("xlink.rate", zv);
}

/// The filter's 12 × 12 covariance from its `cov[i,j]` outputs.
fn covariance(s: &Sim) -> DMatrix<f64> {
    DMatrix::from_fn(12, 12, |i, j| {
        let (a, b) = (i.min(j), i.max(j));
        s.get(&format!("cov[{},{}]", a + 1, b + 1))
    })
}

/// The filter's 12-state estimate from its outputs.
fn estimate(s: &Sim) -> DVector<f64> {
    let mut x = DVector::zeros(12);
    for (k, who) in CRAFT.iter().enumerate() {
        x.rows_mut(6 * k, 3).copy_from_slice(&s.get_vec::<3>(&format!("{who}.r")));
        x.rows_mut(6 * k + 3, 3).copy_from_slice(&s.get_vec::<3>(&format!("{who}.v")));
    }
    x
}

/// Absolute (12-dof) and relative (6-dof) NEES of the filter against the truth.
fn nees(s: &Sim, truth: &Truth) -> (f64, f64) {
    let e = truth.x12() - estimate(s);
    let p = covariance(s);
    let abs = e.dot(&(p.clone().cholesky().unwrap().solve(&e)));
    let d = DMatrix::from_fn(6, 12, |i, j| {
        if j == i {
            -1.0
        } else if j == i + 6 {
            1.0
        } else {
            0.0
        }
    });
    let er = &d * &e;
    let pr = &d * p * d.transpose();
    let rel = er.dot(&pr.cholesky().unwrap().solve(&er));
    (abs, rel)
}

/// A filter started from truth + a draw from its P0 (defaults), chaser at `x_lvlh`.
fn start(x_lvlh: [f64; 3], rng: &mut ChaCha8Rng) -> (Sim, Truth) {
    let truth = Truth::new(x_lvlh);
    let mut s = Sim::default();
    let sd = [s.get("P0.var_r").sqrt(), s.get("P0.var_v").sqrt()];
    for (k, who) in CRAFT.iter().enumerate() {
        let (r, v) = truth.craft(k);
        let draw = |rng: &mut ChaCha8Rng, sd: f64| {
            Vector3::from_fn(|_, _| sd * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, rng))
        };
        let (dr, dv) = (draw(rng, sd[0]), draw(rng, sd[1]));
        s.set_vec(&format!("init.{who}.r"), (r + dr).as_slice()).set_vec(&format!("init.{who}.v"), (v + dv).as_slice());
    }
    s.init().unwrap();
    (s, truth)
}

/// Wilson–Hilferty χ² quantile for k dof at the standard normal quantile z.
fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

fn all_outputs_finite(s: &Sim) -> bool {
    s.vars
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output && v.ty == fmi2::VarType::Real)
        .all(|v| s.get(&v.name).is_finite())
}

#[test]
fn table_passes_the_layer_checks() {
    fmi2::check_model::<RadioNavModel>().unwrap();
}

#[test]
fn checked_in_model_description_is_current() {
    fmi2::testing::check_model_description::<RadioNavModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/RadiometricNavigation.xml"
    )));
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<RadioNavModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/readme.md"
    )));
}

/// The default initial estimate is CislunarDynamics' default scene: the 9:2 NRHO apolune at the default epoch
/// and the chaser 100 km behind on V-bar at rest in LVLH, to the rounding of the constants (1 m, 1 mm/s).
#[test]
fn default_initial_state_is_the_nrho_apolune_with_the_chaser_100_km_on_v_bar() {
    let truth = Truth::new([-100_000.0, 0.0, 0.0]);
    for (k, (r, v)) in [DEFAULT_TARGET, DEFAULT_CHASER].iter().enumerate() {
        let (tr, tv) = truth.craft(k);
        assert!((Vector3::from(*r) - tr).amax() <= 0.5 + 1e-6, "{} r: {tr:?}", CRAFT[k]);
        assert!((Vector3::from(*v) - tv).amax() <= 0.5e-3 + 1e-9, "{} v: {tv:?}", CRAFT[k]);
    }
    // Relative state in LVLH of the defaults, from the frame of the default target.
    let (x, xdot) = (
        Vector3::from(DEFAULT_CHASER.0) - Vector3::from(DEFAULT_TARGET.0),
        Vector3::from(DEFAULT_CHASER.1) - Vector3::from(DEFAULT_TARGET.1),
    );
    let l = Lvlh::new(&Vector3::from(DEFAULT_TARGET.0), &Vector3::from(DEFAULT_TARGET.1), &Vector3::zeros());
    let (xl, _) = l.to_lvlh(&x, &xdot);
    assert!((xl - Vector3::new(-100_000.0, 0.0, 0.0)).amax() < 2.0, "{xl:?}");
}

/// Consistency (the test that can fail): 16 runs of one day at the HP2-like geometry (1 km behind on V-bar),
/// truth from the plant, measurements every 300 s from the three DSN stations above 10° and the cross-link with
/// the filter's noise. At 6, 12, 18 and 24 h the run-averaged NEES of the absolute 12-state and of the relative
/// 6-state must lie inside the two-sided χ²(dof·N)/N band at the family-wise 5 % level (8 tests: z = 2.73).
#[test]
fn monte_carlo_nees_is_inside_the_two_sided_chi_square_bounds() {
    const RUNS: usize = 16;
    const H: f64 = 300.0;
    const EPOCHS: [usize; 4] = [72, 144, 216, 288];
    let stations = dsn();
    let mut sums = [[0.0; 2]; EPOCHS.len()];
    let mut rel_err = Vec::new();
    for run in 0..RUNS {
        let mut rng = ChaCha8Rng::seed_from_u64(2026);
        rng.set_stream(run as u64);
        let (mut s, mut truth) = start([-1000.0, 0.0, 0.0], &mut rng);
        for k in 1..=EPOCHS[EPOCHS.len() - 1] {
            truth.step(H);
            measure(&mut s, &truth, &stations, &mut rng, true);
            s.step(H).unwrap();
            if let Some(e) = EPOCHS.iter().position(|&x| x == k) {
                let (a, r) = nees(&s, &truth);
                sums[e][0] += a;
                sums[e][1] += r;
            }
        }
        // A consistent filter never takes its gates for a lock-out (readme §Recovery from a gate lock-out).
        assert_eq!(s.int("recoveries"), 0, "run {run}");
        let x = Vector3::from(s.get_vec::<3>("est.x")) - truth.s.fixed_rows::<3>(idx::X);
        rel_err.push(x.norm());
    }
    let n = RUNS as f64;
    let z = 2.73;
    for (e, &k) in EPOCHS.iter().enumerate() {
        for (b, dof) in [12.0, 6.0].iter().enumerate() {
            let mean = sums[e][b] / n;
            let (lo, hi) = (chi2_quantile(dof * n, -z) / n, chi2_quantile(dof * n, z) / n);
            println!(
                "t = {:5.1} h, {} NEES {mean:.2} in [{lo:.2}, {hi:.2}]",
                k as f64 * H / 3600.0,
                ["absolute", "relative"][b]
            );
            assert!(
                mean > lo && mean < hi,
                "t = {} s: {} NEES {mean} outside [{lo}, {hi}]",
                k as f64 * H,
                ["absolute", "relative"][b]
            );
        }
    }
    println!("relative position error after 1 day: {rel_err:.2?} m");
}

/// A NaN range flagged valid is counted as rejected and ignored (the rate of the same sample is used); the
/// outputs stay finite. 12 h without a station (cross-link only, then nothing for 1 h) only grows the absolute
/// covariance, outputs stay finite, and the first measurements after the gap pass the gate.
#[test]
fn nan_measurement_and_a_12_hour_gap_are_survived() {
    let stations = dsn();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut s, mut truth) = start([-1000.0, 0.0, 0.0], &mut rng);
    const H: f64 = 300.0;
    for _ in 0..24 {
        truth.step(H);
        measure(&mut s, &truth, &stations, &mut rng, true);
        s.step(H).unwrap();
    }
    // A NaN range on the first visible ground slot.
    truth.step(H);
    measure(&mut s, &truth, &stations, &mut rng, true);
    let slot = (1..=3)
        .map(|j| format!("target.meas[{j}]"))
        .find(|p| s.bool(&format!("{p}.valid")))
        .expect("a station in view");
    s.set(&format!("{slot}.range"), f64::NAN);
    let before = s.int("meas.rejected_total");
    s.step(H).unwrap();
    assert!(s.int("meas.rejected") >= 1 && s.int("meas.rejected_total") > before);
    assert!(s.int("meas.used") >= 1);
    assert!(all_outputs_finite(&s));
    // The gap: ground slots invalid for 12 h, the cross-link still there.
    let sig = |s: &Sim, who: &str| Vector3::from(s.get_vec::<3>(&format!("sigma.{who}_r"))).norm();
    let (t0, c0) = (sig(&s, "target"), sig(&s, "chaser"));
    let mut last = t0;
    for _ in 0..144 {
        truth.step(H);
        measure(&mut s, &truth, &stations, &mut rng, false);
        s.step(H).unwrap();
        assert!(all_outputs_finite(&s), "t = {}", s.t);
        assert!(!s.bool("target.meas[1].valid"));
        last = sig(&s, "target");
    }
    assert!(last > t0 && sig(&s, "chaser") > c0, "sigma_r target {t0} -> {last}, chaser {c0} -> {}", sig(&s, "chaser"));
    // Then one hour with no measurement at all: outputs keep finite, used = 0.
    s.set_bool("xlink.valid", false);
    for _ in 0..12 {
        truth.step(H);
        s.step(H).unwrap();
        assert_eq!(s.int("meas.used"), 0);
        assert!(all_outputs_finite(&s));
    }
    // Tracking resumes: the grown covariance admits the measurements.
    truth.step(H);
    measure(&mut s, &truth, &stations, &mut rng, true);
    s.step(H).unwrap();
    assert!(
        s.int("meas.used") >= 2 && s.int("meas.rejected") == 0,
        "used {} rejected {}",
        s.int("meas.used"),
        s.int("meas.rejected")
    );
}

/// A serialised and restored state steps bit-identically with the original (ephemeris rebuilt on first use).
#[test]
fn restored_state_replays_bit_identically() {
    let stations = dsn();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let (mut s, mut truth) = start([-1000.0, 0.0, 0.0], &mut rng);
    truth.step(300.0);
    measure(&mut s, &truth, &stations, &mut rng, true);
    s.step(300.0).unwrap();
    let bytes = postcard::to_allocvec(&s.m).unwrap();
    let mut copy = s.clone();
    copy.m = postcard::from_bytes(&bytes).unwrap();
    for _ in 0..5 {
        truth.step(300.0);
        measure(&mut s, &truth, &stations, &mut rng, true);
        copy.v = s.v.clone();
        s.step(300.0).unwrap();
        copy.step(300.0).unwrap();
        for v in s.vars.iter().filter(|v| v.causality == fmi2::Causality::Output && v.ty == fmi2::VarType::Real) {
            assert_eq!(s.get(&v.name).to_bits(), copy.get(&v.name).to_bits(), "{}", v.name);
        }
    }
}

#[test]
fn bad_parameters_are_rejected_with_the_variable_named() {
    assert!(Sim::init_error(|s| {
        s.set("P0.var_r", 0.0);
    })
    .contains("P0.var_r"));
    assert!(Sim::init_error(|s| {
        s.set("Q.chaser_acc", -1.0);
    })
    .contains("Q.chaser_acc"));
    assert!(Sim::init_error(|s| {
        s.set("gate.chi2", f64::NAN);
    })
    .contains("gate.chi2"));
    assert!(Sim::init_error(|s| {
        s.set_vec("init.target.r", &[1.0, 0.0, 0.0]);
    })
    .contains("init.target.r"));
    assert!(Sim::init_error(|s| {
        s.set("init.chaser.v[2]", f64::INFINITY);
    })
    .contains("init.chaser.v[2]"));
    assert!(Sim::init_error(|s| {
        s.set_int("recover.count", -1);
    })
    .contains("recover.count"));
    assert!(Sim::init_error(|s| {
        s.set("recover.var_v", -1e-4);
    })
    .contains("recover.var_v"));
    assert!(Sim::init_error(|s| {
        s.set("recover.factor", 0.5);
    })
    .contains("recover.factor"));
    for (name, x) in [("burn.gate", -1.0), ("burn.sigma_f", 0.0), ("burn.vrw", f64::NAN)] {
        assert!(Sim::init_error(|s| {
            s.set(name, x);
        })
        .contains(name));
    }
}

/// The regression result: 12 steps of 300 s at the default scene (target and chaser at the defaults, no draw),
/// seeded measurements.
#[test]
fn reference_result() {
    let stations = dsn();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut truth = Truth::new([-100_000.0, 0.0, 0.0]);
    let mut s = Sim::default();
    s.init().unwrap();
    let cols = ["target.r", "chaser.r", "est.x", "est.x_lvlh", "sigma.x", "sigma.xdot"];
    let mut header = vec!["time".to_string()];
    for c in cols {
        header.extend((1..=3).map(|k| format!("{c}[{k}]")));
    }
    header.extend(["nis".to_string(), "meas.used".to_string()]);
    let mut rows = Vec::new();
    for _ in 0..12 {
        truth.step(300.0);
        measure(&mut s, &truth, &stations, &mut rng, true);
        s.step(300.0).unwrap();
        let mut row = vec![s.t];
        for c in cols {
            row.extend(s.get_vec::<3>(c));
        }
        row.extend([s.get("nis"), s.int("meas.used") as f64]);
        rows.push(row);
    }
    // Relative 1e-11 (positions 7e7 m: 0.7 mm), absolute 1e-9: above floating-point noise, far below the errors.
    fmi2::testing::check_reference(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference.csv")),
        &header,
        &rows,
        |_, y| 1e-9 + 1e-11 * y.abs(),
    );
}

#[test]
fn a_step_past_the_ephemeris_is_discarded_at_once() {
    // Found by the FMI fuzzer (tests/fuzz): h = 1e300 never returned from fmi2DoStep.
    let mut s = Sim::default();
    s.init().unwrap();
    let e = s.step(1e300).unwrap_err();
    assert!(matches!(e, fmi2::FmuError::Discard(_)), "{e:?}");
    assert!(format!("{e:?}").contains("after the ephemeris coverage"), "{e:?}");
    s.step(60.0).unwrap();
    assert!(all_outputs_finite(&s));
}

/// docs/fmi.md §Time axis: a filter that joins at system time T (the `time` it is initialised at) holds its
/// initial estimate at T, not at 0: with its `epoch` moved back by T (the same ephemeris instants), a minute's
/// prediction from T equals the one from 0 to round-off (before the fix it predicted from 0 to T + 60 s).
#[test]
fn a_filter_started_late_predicts_from_its_start_time() {
    let run = |t0: f64| {
        let mut s = Sim::default();
        let epoch = s.get("epoch");
        s.set("epoch", epoch - t0).set("time", t0);
        s.t = t0;
        s.init().unwrap();
        s.step(60.0).unwrap();
        estimate(&s)
    };
    let (a, b) = (run(0.0), run(86400.0));
    let rel = (&a - &b).norm() / a.norm();
    assert!(rel < 1e-12, "relative difference {rel}");
}

/// The relative estimate's error against the truth, each axis within `k` of its 1σ (`sigma.x`, `sigma.xdot`).
fn relative_within(s: &Sim, truth: &Truth, k: f64) -> bool {
    let ex = Vector3::from(s.get_vec::<3>("est.x")) - truth.s.fixed_rows::<3>(idx::X);
    let ev = Vector3::from(s.get_vec::<3>("est.xdot")) - truth.s.fixed_rows::<3>(idx::XDOT);
    let (sx, sv) = (Vector3::from(s.get_vec::<3>("sigma.x")), Vector3::from(s.get_vec::<3>("sigma.xdot")));
    (0..3).all(|a| ex[a].abs() <= k * sx[a] && ev[a].abs() <= k * sv[a])
}

/// A filter pushed off by an impulse it does not know (5 cm/s towards the target at 1 km, as a thruster stuck on
/// for 50 s at 1e-3 m/s²) is locked out by its χ² gates; the recovery (readme §Recovery from a gate lock-out)
/// re-opens the chaser's covariance and, 3 h later, the relative estimate is back within its 3σ of the truth
/// on every axis. With `recover.count` = 0 (no recovery) the same run stays locked out and outside its 3σ.
#[test]
fn an_unknown_impulse_is_recovered_after_a_gate_lock_out() {
    let stations = dsn();
    let run = |count: i32| {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let truth = Truth::new([-1000.0, 0.0, 0.0]);
        let mut s = Sim::default();
        for (k, who) in CRAFT.iter().enumerate() {
            let (r, v) = truth.craft(k);
            s.set_vec(&format!("init.{who}.r"), r.as_slice()).set_vec(&format!("init.{who}.v"), v.as_slice());
        }
        s.set_int("recover.count", count);
        s.init().unwrap();
        let mut truth = truth;
        for _ in 0..72 {
            truth.step(300.0);
            measure(&mut s, &truth, &stations, &mut rng, true);
            s.step(300.0).unwrap();
        }
        assert!(relative_within(&s, &truth, 3.0), "converged before the impulse");
        let x = truth.s.fixed_rows::<3>(idx::X).into_owned();
        let mut v = truth.s.fixed_rows_mut::<3>(idx::XDOT);
        v -= x.normalize() * 0.05;
        for _ in 0..180 {
            truth.step(60.0);
            measure(&mut s, &truth, &stations, &mut rng, true);
            s.step(60.0).unwrap();
        }
        (s.int("recoveries"), relative_within(&s, &truth, 3.0))
    };
    let (recoveries, recovered) = run(5);
    assert!(recoveries >= 1 && recovered, "recoveries {recoveries}, within 3 sigma: {recovered}");
    assert_eq!(run(0), (0, false), "without the recovery the filter stays locked out");
}

/// Where the accelerometer sample of a step reaches the filter (readme §Burn check).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Imu {
    /// Not connected: `imu.t` stays −1.
    None,
    /// In the step it covers, as when AttitudeSensors steps first (Gauss-Seidel).
    SameStep,
    /// In the step after (Jacobi).
    NextStep,
}

/// A filter converged on a chaser 1 km behind the target is told of a 0.5 m/s impulse towards the target
/// (`u.dv`, `u.dv_count`) at step 0; the truth applies it (`executed`) or not (a missed burn). The accelerometer
/// (`imu.*`, chaser axes = MCI with the default identity `chaser.q`) measures the truth's non-gravitational
/// velocity change of each 60 s step: the impulse, or nothing. Returns the filter after `steps` steps.
fn burn_run(executed: bool, imu: Imu, steps: usize) -> (Sim, Truth) {
    let stations = dsn();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut truth = Truth::new([-1000.0, 0.0, 0.0]);
    let mut s = Sim::default();
    for (k, who) in CRAFT.iter().enumerate() {
        let (r, v) = truth.craft(k);
        s.set_vec(&format!("init.{who}.r"), r.as_slice()).set_vec(&format!("init.{who}.v"), v.as_slice());
    }
    s.init().unwrap();
    for _ in 0..24 {
        truth.step(300.0);
        measure(&mut s, &truth, &stations, &mut rng, true);
        s.step(300.0).unwrap();
    }
    let h = 60.0;
    let x = truth.s.fixed_rows::<3>(idx::X).into_owned();
    let dv = -x.normalize() * 0.5;
    s.set_vec("u.dv", dv.as_slice()).set_int("u.dv_count", 1);
    if executed {
        let mut v = truth.s.fixed_rows_mut::<3>(idx::XDOT);
        v += dv;
    }
    // Mean specific force of step k (the impulse over its step), as the accelerometer reports it.
    let f = |k: usize| if executed && k == 0 { dv / h } else { Vector3::zeros() };
    for k in 0..steps {
        let t0 = truth.t;
        truth.step(h);
        measure(&mut s, &truth, &stations, &mut rng, true);
        let sample = match imu {
            Imu::None => None,
            Imu::SameStep => Some((t0 + h, f(k))),
            Imu::NextStep => Some((t0, if k == 0 { Vector3::zeros() } else { f(k - 1) })),
        };
        if let Some((t, f)) = sample {
            s.set_vec("imu.f", f.as_slice()).set("imu.t", t).set("imu.dt", h);
        }
        s.step(h).unwrap();
    }
    (s, truth)
}

/// The burn check (readme §Burn check). A missed burn the accelerometer shows is corrected at once, whichever
/// step its sample arrives in: `burns.corrected` 1 and the relative estimate within 3σ of the truth two steps
/// later, where without the accelerometer the impulse stays as commanded (`burns.unchecked` 1) and the estimate is
/// many σ off. An executed burn agrees (`burns.checked` 1, none corrected) and leaves every other output
/// bit-identical to the run without the accelerometer.
#[test]
fn a_missed_impulse_is_found_by_the_burn_check() {
    for imu in [Imu::SameStep, Imu::NextStep] {
        let (s, truth) = burn_run(false, imu, 2);
        assert_eq!([s.int("burns.checked"), s.int("burns.corrected"), s.int("burns.unchecked")], [1, 1, 0], "{imu:?}");
        assert!(relative_within(&s, &truth, 3.0), "{imu:?}: not within 3 sigma after the correction");
    }
    let (blind, truth) = burn_run(false, Imu::None, 2);
    assert_eq!([blind.int("burns.checked"), blind.int("burns.unchecked")], [0, 1]);
    assert!(!relative_within(&blind, &truth, 3.0), "a missed 0.5 m/s impulse must be many sigma off unchecked");

    let (plain, _) = burn_run(true, Imu::None, 5);
    for imu in [Imu::SameStep, Imu::NextStep] {
        let (s, truth) = burn_run(true, imu, 5);
        assert_eq!([s.int("burns.checked"), s.int("burns.corrected")], [1, 0], "{imu:?}");
        assert!(relative_within(&s, &truth, 3.0), "{imu:?}");
        for v in s.vars.iter().filter(|v| v.causality == fmi2::Causality::Output && !v.name.starts_with("burns.")) {
            let (a, b) = match v.ty {
                fmi2::VarType::Real => (s.get(&v.name).to_bits(), plain.get(&v.name).to_bits()),
                fmi2::VarType::Integer => (s.int(&v.name) as u64, plain.int(&v.name) as u64),
                _ => (s.bool(&v.name) as u64, plain.bool(&v.name) as u64),
            };
            assert_eq!(a, b, "{imu:?}: output {} differs from the run without the accelerometer", v.name);
        }
    }
}
