//! The safety monitor's thrust check (`Check::Thrust`, fmus/guidance/readme.md §Safety monitor, check 7): the
//! accelerometer's measured specific force against the commanded acceleration. Fed with an accelerometer of the
//! AttitudeSensors default error model (fmus/attitude/readme.md §Accelerometer: 30 µg class bias, velocity random
//! walk 0.03 m/s/√h, i.e. 5e-4 m/s² per axis on a 1 s mean), it trips on a thruster stuck on within the window
//! and not on the bias and noise alone, skips the steps with an impulse, and uses only samples of the step.

use cislunar_rendezvous::monitor::{Check, Health, ImuSample, Monitor, MonitorConfig, Step, Trip, COUNT_NAMES};
use cislunar_rendezvous::recovery::Sigma;
use nalgebra::{UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

const FAS: f64 = 200.0;
const CORRIDOR: f64 = 1.0;
const V_LIMIT: f64 = 0.15;
/// One standard gravity, m/s².
const G0: f64 = 9.806_65;
/// The AttitudeSensors defaults: `accel.bias` and the 1 s-mean noise of `accel.vrw` = 0.03 m/s/√h.
const BIAS: Vector3<f64> = Vector3::new(30e-6 * G0, -30e-6 * G0, 15e-6 * G0);
const SIGMA_1S: f64 = 0.03 / 60.0;

/// One step of the flight: the accelerometer reads `f` (body axes) with the chaser at attitude `q`, the guidance
/// commanded `a` (MCI) and held its impulse counter `impulses`; the sample's interval ends at `imu_t`.
struct Flown {
    f: Vector3<f64>,
    q: UnitQuaternion<f64>,
    a: Vector3<f64>,
    impulses: i32,
    imu_t: f64,
}

/// Runs the monitor over `n` 1 s steps, step k from `flown(k, noise)` with `noise` the accelerometer's white
/// noise of the step; returns the first trip. The estimate sits still 500 m out, with no navigation health, so
/// only the thrust check (and the predicted one, which it does not trip) applies.
fn run(cfg: &MonitorConfig, n: usize, flown: impl Fn(usize, Vector3<f64>) -> Flown) -> Option<(usize, Trip)> {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    let mut m = Monitor::default();
    let (x, v) = (Vector3::new(-500.0, 0.0, 0.0), Vector3::zeros());
    for k in 0..n {
        let noise = Vector3::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal)) * SIGMA_1S;
        let s = flown(k, noise);
        let imu = Some(ImuSample { f: s.f, q: s.q, t: s.imu_t, dt: 1.0 });
        let health = Health { source: 0, vision: None, radio: None, sigma: Sigma::UNKNOWN, imu, thrust_scale: None };
        let step = Step { t: k as f64, x: &x, xdot: &v, a: s.a, impulses: s.impulses, health: &health };
        if let Some(trip) = m.check(cfg, FAS, CORRIDOR, V_LIMIT, &step) {
            return Some((k, trip));
        }
    }
    None
}

/// A commanded acceleration that varies (1e-4 m/s², as the final translation's), applied as commanded plus
/// `extra` (body axes: a thruster is fixed on the body), read with the bias and `noise` by a chaser that turns
/// at 1e-3 rad/s about an oblique axis (one turn in 1.7 h: faster than its LVLH attitude turns in the mission,
/// so the bias and the stuck thrust, constant in body axes, turn in MCI).
fn nominal(k: usize, noise: Vector3<f64>, extra: Vector3<f64>) -> Flown {
    let t = k as f64;
    let a = Vector3::new((t / 50.0).sin(), (t / 80.0).cos(), 0.3) * 1e-4;
    let q = UnitQuaternion::from_scaled_axis(Vector3::new(1.0, -2.0, 2.0) / 3.0 * (1e-3 * t));
    Flown { f: q.inverse() * a + extra + BIAS + noise, q, a, impulses: 0, imu_t: k as f64 }
}

/// A thruster stuck on from step 400 (after the 300 s baseline) at 1e-3 and 2e-3 m/s² (the stuck_on cases of
/// `harness campaign faults`): the 2e-3 one trips within the 15-step window (its window mean passes 7.6e-4 m/s²
/// after 5.7 s), the 1e-3 one within 18 steps (after 11.4 s without noise; the window's 1.3e-4 m/s² noise moves
/// it by a few steps); the detail names the offset and the tolerance.
#[test]
fn trips_on_a_stuck_thruster_within_the_window() {
    let cfg = MonitorConfig::default();
    for (mag, within) in [(2e-3, cfg.thrust_count), (1e-3, cfg.thrust_count + 3)] {
        let stuck = Vector3::new(0.6, -0.8, 0.0) * mag;
        let (k, trip) = run(&cfg, 700, |k, n| nominal(k, n, if k > 400 { stuck } else { Vector3::zeros() }))
            .unwrap_or_else(|| panic!("{mag}: no trip"));
        assert_eq!(trip.check, Check::Thrust, "{trip:?}");
        assert!(k > 400 && k <= 400 + within, "{mag}: tripped at step {k}: {}", trip.detail);
        assert!(trip.detail.contains("monitor.thrust_tol = 0.00076"), "{}", trip.detail);
    }
}

/// 20 000 steps (5.6 h) of the bias and the noise at the specified level under a varying command: no trip. Nor
/// does a constant offset far above the tolerance (3e-3 m/s² in body axes, e.g. an uncalibrated bias) present
/// from the start, while the chaser turns by 2 rad: the baseline absorbs it; the same offset appearing at step 400
/// trips.
#[test]
fn no_trip_on_bias_and_noise_nor_on_a_constant_offset() {
    let cfg = MonitorConfig::default();
    assert_eq!(run(&cfg, 20_000, |k, n| nominal(k, n, Vector3::zeros())).map(|(k, t)| (k, t.detail)), None);
    let offset = Vector3::new(0.0, 0.0, 3e-3);
    assert!(run(&cfg, 2_000, |k, n| nominal(k, n, offset)).is_none());
    let appears = run(&cfg, 2_000, |k, n| nominal(k, n, if k >= 400 { offset } else { Vector3::zeros() }));
    assert!(matches!(appears, Some((k, Trip { check: Check::Thrust, .. })) if (400..405).contains(&k)), "{appears:?}");
}

/// A step in which the plant applied an impulse (the guidance's counter held over it changed: an arrival impulse
/// of 0.1 m/s read as 0.1 m/s² over the 1 s step) is not used; the same reading without the counter change trips.
#[test]
fn steps_with_an_impulse_are_skipped() {
    let cfg = MonitorConfig::default();
    let impulse = |counted: bool| {
        move |k: usize, n| {
            let mut s = nominal(k, n, if k == 400 { Vector3::new(0.1, 0.0, 0.0) } else { Vector3::zeros() });
            if counted && k >= 400 {
                s.impulses = 1;
            }
            s
        }
    };
    assert!(run(&cfg, 800, impulse(true)).is_none());
    assert!(matches!(run(&cfg, 800, impulse(false)), Some((400, Trip { check: Check::Thrust, .. }))));
}

/// A sample whose interval is not the step (a stale one, its imu.t one step behind) is not used, so a stuck
/// thruster seen only in stale samples does not trip, and the check never gets its baseline.
#[test]
fn only_samples_of_the_step_are_used() {
    let cfg = MonitorConfig::default();
    let stale = |k: usize, n| {
        let s = nominal(k, n, if k > 300 { Vector3::new(2e-3, 0.0, 0.0) } else { Vector3::zeros() });
        Flown { imu_t: k as f64 - 1.0, ..s }
    };
    assert!(run(&cfg, 600, stale).is_none());
}

/// The check is listed only with an accelerometer sample; its settings are validated with the parameter named.
#[test]
fn applies_with_an_accelerometer_and_validates_its_settings() {
    let imu = Some(ImuSample { f: Vector3::zeros(), q: UnitQuaternion::identity(), t: 0.0, dt: 1.0 });
    assert!(!Monitor::applies(&Health::UNKNOWN).contains(&Check::Thrust));
    assert!(Monitor::applies(&Health { imu, ..Health::UNKNOWN }).contains(&Check::Thrust));
    let bad = MonitorConfig { thrust_tol: 0.0, ..MonitorConfig::default() };
    assert!(bad.validate().unwrap_err().to_string().contains("monitor.thrust_tol"));
    let bad = MonitorConfig { thrust_count: 0, ..MonitorConfig::default() };
    assert!(bad.validate().unwrap_err().to_string().contains(COUNT_NAMES[2]));
}
