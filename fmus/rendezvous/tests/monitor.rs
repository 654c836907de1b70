//! The safety monitor on the estimate (`cislunar_rendezvous::monitor`; paper §5.1.2–5.1.3, fmus/guidance/readme.md
//! §Safety monitor): each check trips on a constructed estimate history that violates it, with its criterion
//! values, and not on the same history without the violation; and in closed loop a trust failure of the vision
//! estimate in the final translation is a CAM flown on the fallback (radiometric) estimate, followed by the
//! retreat and the safe hold outside the FAS.

mod common;

use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, Control, State};
use cislunar_rendezvous::events::Reason;
use cislunar_rendezvous::guidance::{
    Config, Guidance, Knowledge, Phase, PHASE_CAM, PHASE_SAFE_HOLD, SOURCE_RADIOMETRIC, SOURCE_VISION,
};
use cislunar_rendezvous::monitor::{
    Check, Health, Monitor, MonitorConfig, RadioHealth, Step, ThrustScale, Trip, VisionHealth,
};
use cislunar_rendezvous::recovery::Sigma;
use nalgebra::{UnitQuaternion, Vector3};

const FAS: f64 = 200.0;
const CORRIDOR: f64 = 1.0;
/// cam.factor · v_max of the defaults.
const V_LIMIT: f64 = 0.15;

/// A vision-like 1σ near HP3 (VisionNavigation at 200 m in the mission: about 0.2 m, 1e-4 m/s).
const SIGMA: Sigma = Sigma { pos: 0.2, vel: 1e-4, att: 1e-3 };

/// A healthy vision update at `t`: 25 markers used, none gated, NIS/dof 1.
fn healthy(t: f64) -> VisionHealth {
    VisionHealth { used: 25, gated: 0, nis: 100.0, nis_dof: 100, update_t: t }
}

/// The vision estimate of a chaser at `x0` moving at `v0` under the known acceleration `a` (exactly what the
/// monitor's propagation predicts), sampled every second for `n` s; `vision(k)` and `sigma(k)` give its health at
/// step k, `bump(k)` an extra velocity change the controls do not explain. Returns the first trip.
fn run(
    cfg: &MonitorConfig,
    (x0, v0, a): (Vector3<f64>, Vector3<f64>, Vector3<f64>),
    n: usize,
    vision: impl Fn(usize) -> VisionHealth,
    sigma: impl Fn(usize) -> Sigma,
    bump: impl Fn(usize) -> Vector3<f64>,
) -> Option<(usize, Trip)> {
    let mut m = Monitor::default();
    let (mut x, mut v) = (x0, v0);
    for k in 0..n {
        let t = k as f64;
        if k > 0 {
            x += v + a * 0.5;
            v += a + bump(k);
        }
        let health = Health {
            source: SOURCE_VISION,
            vision: Some(vision(k)),
            radio: None,
            sigma: sigma(k),
            imu: None,
            thrust_scale: None,
        };
        let step = Step { t, x: &x, xdot: &v, a, impulses: 0, health: &health };
        if let Some(trip) = m.check(cfg, FAS, CORRIDOR, V_LIMIT, &step) {
            assert_eq!((m.trips, m.tripped), (1, Some(trip.check)));
            return Some((k, trip));
        }
    }
    None
}

/// The nominal history: 260 m out, approaching at 5 cm/s while braking at 1e-4 m/s² (stops short of the FAS).
fn nominal() -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let dir = Vector3::new(0.3, -0.4, 0.866).normalize();
    (dir * 260.0, -dir * 0.05, dir * 1e-4)
}

fn clean(k: usize) -> VisionHealth {
    healthy(k as f64)
}

fn no_bump(_: usize) -> Vector3<f64> {
    Vector3::zeros()
}

#[test]
fn the_nominal_history_trips_nothing() {
    let cfg = MonitorConfig::default();
    assert_eq!(run(&cfg, nominal(), 300, clean, |_| SIGMA, no_bump), None);
}

/// (a) Predicted: 0.2 m/s towards the target 220 m out reaches 196 m < 200 m within the 120 s look-ahead, faster
/// than 0.15 m/s; the same speed 230 m out (206 m at 120 s) and 0.1 m/s at 205 m do not trip.
#[test]
fn a_fast_approach_predicted_into_the_fas_trips() {
    let cfg = MonitorConfig::default();
    let dir = Vector3::z();
    let (_, trip) =
        run(&cfg, (dir * 220.0, -dir * 0.2, Vector3::zeros()), 2, clean, |_| SIGMA, no_bump).expect("trips");
    assert_eq!(trip.check, Check::Predicted);
    assert!(
        trip.detail.contains("0.2000 m/s > 0.15 m/s") && trip.detail.contains("196.000 m < fas"),
        "{}",
        trip.detail
    );
    assert_eq!(run(&cfg, (dir * 230.0, -dir * 0.2, Vector3::zeros()), 2, clean, |_| SIGMA, no_bump), None);
    assert_eq!(run(&cfg, (dir * 205.0, -dir * 0.1, Vector3::zeros()), 2, clean, |_| SIGMA, no_bump), None);
}

/// (b) Blind: every marker gated from step 50 on trips once more than `blind_max` = 10 s have passed since the
/// last update that used one (step 49): at step 60; a 10 s gap does not.
#[test]
fn all_markers_gated_longer_than_blind_max_trips() {
    let cfg = MonitorConfig::default();
    let gated = |from: usize, to: usize| {
        move |k: usize| {
            let v = healthy(k as f64);
            if (from..to).contains(&k) {
                VisionHealth { used: 0, gated: 25, ..v }
            } else {
                v
            }
        }
    };
    let (k, trip) = run(&cfg, nominal(), 300, gated(50, 300), |_| SIGMA, no_bump).expect("trips");
    assert_eq!((k, trip.check), (60, Check::Blind));
    assert!(
        trip.detail.contains("11.0 s > monitor.blind_max = 10 s") && trip.detail.contains("25 gated"),
        "{}",
        trip.detail
    );
    assert_eq!(run(&cfg, nominal(), 300, gated(50, 60), |_| SIGMA, no_bump), None);
    // Most markers gated (13 of 25): blind too; a few gated (12 of 25, fewer than the 13 used) is not.
    let some = |n: i32| {
        move |k: usize| {
            let v = healthy(k as f64);
            if k >= 50 {
                VisionHealth { used: 25 - n, gated: n, ..v }
            } else {
                v
            }
        }
    };
    assert_eq!(
        run(&cfg, nominal(), 300, some(13), |_| SIGMA, no_bump).map(|(k, t)| (k, t.check)),
        Some((60, Check::Blind))
    );
    assert_eq!(run(&cfg, nominal(), 300, some(12), |_| SIGMA, no_bump), None);
    // No update at all (a camera dropout: the last update's counts stay): the update time stops.
    let stale = |k: usize| if k >= 50 { healthy(49.0) } else { healthy(k as f64) };
    let (k, trip) = run(&cfg, nominal(), 300, stale, |_| SIGMA, no_bump).expect("trips");
    assert_eq!((k, trip.check), (60, Check::Blind));
}

/// (b) Blind applies once the vision filter has seen the target: a filter running with its camera still
/// pointed away (updates that use no marker, as with every component started at once, docs/ssp.md) is not yet
/// acquired and trips nothing; once it has seen the target at step 100, losing it trips 11 s later, at step 111.
#[test]
fn blind_applies_once_the_vision_filter_has_seen_the_target() {
    let cfg = MonitorConfig::default();
    let not_yet = |k: usize| VisionHealth { used: 0, gated: 0, ..healthy(k as f64) };
    assert_eq!(run(&cfg, nominal(), 300, not_yet, |_| SIGMA, no_bump), None);
    let once = |k: usize| if k == 100 { healthy(k as f64) } else { not_yet(k) };
    let (k, trip) = run(&cfg, nominal(), 300, once, |_| SIGMA, no_bump).expect("trips");
    assert_eq!((k, trip.check), (111, Check::Blind), "{}", trip.detail);
}

/// (b) NIS: NIS/dof 5 > 4 in 10 consecutive updates trips at the 10th; 9 in a row, then a consistent one, do not.
#[test]
fn a_persistently_high_nis_trips() {
    let cfg = MonitorConfig::default();
    let high = |from: usize, to: usize| {
        move |k: usize| {
            let v = healthy(k as f64);
            if (from..to).contains(&k) {
                VisionHealth { nis: 500.0, ..v }
            } else {
                v
            }
        }
    };
    let (k, trip) = run(&cfg, nominal(), 300, high(100, 300), |_| SIGMA, no_bump).expect("trips");
    assert_eq!((k, trip.check), (109, Check::Nis));
    assert!(trip.detail.contains("10 consecutive updates (last 5.000"), "{}", trip.detail);
    assert_eq!(run(&cfg, nominal(), 300, high(100, 109), |_| SIGMA, no_bump), None);
    // The same high NIS repeated without a new update counts once.
    let held = |k: usize| if k >= 100 { VisionHealth { nis: 500.0, ..healthy(100.0) } } else { healthy(k as f64) };
    let cfg_long = MonitorConfig { blind_max: 1e3, ..cfg };
    assert_eq!(run(&cfg_long, nominal(), 300, held, |_| SIGMA, no_bump), None);
}

/// (b) Covariance: 3σ must stay within half the range (260 m → 130 m): σ 45 m trips, 40 m does not; near the port
/// the corridor radius (1 m) is the room: 3 × 0.34 m trips at 1.2 m, 3 × 0.3 m does not.
#[test]
fn a_covariance_over_its_bound_trips() {
    let cfg = MonitorConfig::default();
    let grow = |s: f64| move |k: usize| if k >= 20 { Sigma { pos: s, ..SIGMA } } else { SIGMA };
    let (k, trip) = run(&cfg, nominal(), 100, clean, grow(45.0), no_bump).expect("trips");
    assert_eq!((k, trip.check), (20, Check::Covariance));
    assert!(trip.detail.contains("3σ position = 135.0000 m >"), "{}", trip.detail);
    // A growing σ also loosens the consistency bound, so no other check trips on it.
    assert_eq!(run(&cfg, nominal(), 100, clean, grow(40.0), no_bump), None);
    let near = (Vector3::new(0.0, 0.0, 1.2), Vector3::new(0.0, 0.0, -1e-3), Vector3::zeros());
    let sig = |s: f64| move |_| Sigma { pos: s, ..SIGMA };
    assert_eq!(run(&cfg, near, 2, clean, sig(0.34), no_bump).map(|(_, t)| t.check), Some(Check::Covariance));
    assert_eq!(run(&cfg, near, 2, clean, sig(0.3), no_bump), None);
}

/// (b) Consistency with the known controls: an unexplained velocity change of 2 cm/s in one step (a stuck thruster
/// the filter follows) trips; the same change explained by the commanded acceleration does not (`nominal` brakes
/// under its known `a` throughout); and half the bound (3σ + floor = 3e-4 + 5e-3 m/s) does not.
#[test]
fn an_estimate_jump_the_controls_do_not_explain_trips() {
    let cfg = MonitorConfig::default();
    let kick = |dv: f64| move |k: usize| if k == 40 { Vector3::new(dv, 0.0, 0.0) } else { Vector3::zeros() };
    let (k, trip) = run(&cfg, nominal(), 100, clean, |_| SIGMA, kick(0.02)).expect("trips");
    assert_eq!((k, trip.check), (40, Check::Jump));
    assert!(trip.detail.contains("0.02000 m/s off the propagation"), "{}", trip.detail);
    assert_eq!(run(&cfg, nominal(), 100, clean, |_| SIGMA, kick(0.5 * (3.0 * SIGMA.vel + 5e-3))), None);
    let (x0, v0, _) = nominal();
    assert_eq!(run(&cfg, (x0, v0, Vector3::new(0.02, 0.0, 0.0)), 100, clean, |_| SIGMA, no_bump), None);
}

/// A filter update moves the estimate by up to its prior uncertainty and then shrinks it: a correction of
/// 9.5 mm/s at the step where the velocity 1σ falls from 7 mm/s to 1.2 mm/s (the radiometric filter's first tracking
/// sample after the HP2 arrival impulse, mission run 6 of seed 1) is inside 3 × the prior 1σ + the floor, so it
/// does not trip, although it is outside 3 × the posterior's; a correction of 3 × 7 mm/s + the floor + 1 mm/s
/// at the same step trips.
#[test]
fn a_correction_within_the_prior_sigma_does_not_trip_the_jump_check() {
    let cfg = MonitorConfig::default();
    let (prior, post) = (Sigma { pos: 0.31, vel: 7e-3, att: 0.0 }, Sigma { pos: 0.31, vel: 1.2e-3, att: 0.0 });
    let sigma = move |k: usize| if k < 40 { prior } else { post };
    let kick = |dv: f64| move |k: usize| if k == 40 { Vector3::new(dv, 0.0, 0.0) } else { Vector3::zeros() };
    assert!(9.5e-3 > 3.0 * post.vel + 5e-3);
    assert_eq!(run(&cfg, nominal(), 100, clean, sigma, kick(9.5e-3)), None);
    let (k, trip) = run(&cfg, nominal(), 100, clean, sigma, kick(3.0 * prior.vel + 5e-3 + 1e-3)).expect("trips");
    assert_eq!((k, trip.check), (40, Check::Jump), "{}", trip.detail);
}

/// The radiometric estimate of a closing 500 m out at 5 cm/s (exactly as propagated, 1σ 1 m and 1 mm/s), planned
/// from for `n` s, with the radiometric filter's step `radio(k)`. Returns the first trip.
fn run_radiometric(n: usize, radio: impl Fn(usize) -> RadioHealth) -> Option<(usize, Trip)> {
    let cfg = MonitorConfig::default();
    let sigma = Sigma { pos: 1.0, vel: 1e-3, att: f64::NAN };
    let dir = Vector3::new(0.3, -0.4, 0.866).normalize();
    let mut m = Monitor::default();
    (0..n).find_map(|k| {
        let (x, v) = (dir * (500.0 - 0.05 * k as f64), -dir * 0.05);
        let health = Health {
            source: SOURCE_RADIOMETRIC,
            vision: None,
            radio: Some(radio(k)),
            sigma,
            imu: None,
            thrust_scale: None,
        };
        let step = Step { t: k as f64, x: &x, xdot: &v, a: Vector3::zeros(), impulses: 0, health: &health };
        m.check(&cfg, FAS, CORRIDOR, V_LIMIT, &step).map(|trip| (k, trip))
    })
}

/// A consistent radiometric step: 6 measurements used, NIS/dof 1, none rejected.
const RADIO_OK: RadioHealth = RadioHealth { nis: 6.0, nis_dof: 6, rejected: 0 };

/// (b) Radiometric measurements: a measurement rejected by the χ² gate (the cross-link range of an estimate many σ
/// off) in `rad_count` = 3 consecutive steps with measurements trips at the 3rd; 2 in a row, then a consistent step,
/// do not;
/// steps without measurements neither count nor reset; NIS/dof 5 > 4 trips as a rejection does, 3 does not; and
/// the check applies only with the radiometric health known.
#[test]
fn radiometric_measurements_inconsistent_with_the_estimate_trip() {
    let rejected = RadioHealth { rejected: 1, nis: 5.0, nis_dof: 5 };
    let (k, trip) = run_radiometric(300, |k| if k >= 100 { rejected } else { RADIO_OK }).expect("trips");
    assert_eq!((k, trip.check), (102, Check::Ranging));
    assert!(trip.detail.contains("in 3 consecutive steps (last: 1 rejected"), "{}", trip.detail);
    assert_eq!(run_radiometric(300, |k| if (100..102).contains(&k) { rejected } else { RADIO_OK }), None);
    let silent = RadioHealth { nis: 0.0, nis_dof: 0, rejected: 0 };
    let every_other = |k: usize| {
        if k < 100 {
            RADIO_OK
        } else if k.is_multiple_of(2) {
            rejected
        } else {
            silent
        }
    };
    assert_eq!(run_radiometric(300, every_other).map(|(k, t)| (k, t.check)), Some((104, Check::Ranging)));
    let nis =
        |per_dof: f64| move |k: usize| if k >= 100 { RadioHealth { nis: 6.0 * per_dof, ..RADIO_OK } } else { RADIO_OK };
    assert_eq!(run_radiometric(300, nis(5.0)).map(|(k, t)| (k, t.check)), Some((102, Check::Ranging)));
    assert_eq!(run_radiometric(300, nis(3.0)), None);
    let radiometric = Health {
        source: SOURCE_RADIOMETRIC,
        vision: None,
        radio: Some(RADIO_OK),
        sigma: SIGMA,
        imu: None,
        thrust_scale: None,
    };
    assert!(Monitor::applies(&radiometric).contains(&Check::Ranging));
    assert!(!Monitor::applies(&Health { radio: None, ..radiometric }).contains(&Check::Ranging));
}

#[test]
fn bad_settings_are_refused_by_name() {
    let d = MonitorConfig::default();
    for (cfg, name) in [
        (MonitorConfig { horizon: 0.0, ..d }, "monitor.horizon"),
        (MonitorConfig { kos: f64::NAN, ..d }, "monitor.kos"),
        (MonitorConfig { blind_max: -1.0, ..d }, "monitor.blind_max"),
        (MonitorConfig { sigma_frac: 0.0, ..d }, "monitor.sigma_frac"),
        (MonitorConfig { jump_floor: [0.0, f64::INFINITY], ..d }, "monitor.jump_xdot"),
        (MonitorConfig { nis_count: 0, ..d }, "monitor.nis_count"),
        (MonitorConfig { rad_count: 0, ..d }, "monitor.rad_count"),
    ] {
        let e = cfg.validate().unwrap_err().to_string();
        assert!(e.starts_with(name), "{e}");
        let e = Config { monitor: cfg, ..Config::default() }.validate().unwrap_err().to_string();
        assert!(e.starts_with(name), "{e}");
    }
    assert!(MonitorConfig { kos: 0.0, jump_floor: [0.0, 0.0], ..d }.validate().is_ok(), "0 disables");
}

/// The thrust-scale check: on the nominal history with a healthy vision filter, a thrust scale factor within
/// `thrust.scale_max` (a 30 % overburn the guidance corrects) never trips; one beyond it (thrusters all but dead,
/// k → −1) trips at its first step, naming the value; without the input it does not apply.
#[test]
fn a_thrust_scale_beyond_its_bound_trips_check_8() {
    let cfg = MonitorConfig::default();
    let (x0, v0, a) = nominal();
    let fly = |k: f64| {
        let mut m = Monitor::default();
        let (mut x, mut v) = (x0, v0);
        for n in 0..100 {
            if n > 0 {
                x += v + a * 0.5;
                v += a;
            }
            let health = Health {
                source: SOURCE_VISION,
                vision: Some(healthy(n as f64)),
                radio: None,
                sigma: SIGMA,
                imu: None,
                thrust_scale: Some(ThrustScale { k, max: 0.5 }),
            };
            assert!(Monitor::applies(&health).contains(&Check::Scale));
            let step = Step { t: n as f64, x: &x, xdot: &v, a, impulses: 0, health: &health };
            if let Some(trip) = m.check(&cfg, FAS, CORRIDOR, V_LIMIT, &step) {
                return Some((n, trip));
            }
        }
        None
    };
    assert!(fly(0.3).is_none() && fly(-0.5).is_none());
    let (n, trip) = fly(-0.6).unwrap();
    assert_eq!((n, trip.check), (0, Check::Scale));
    assert!(trip.detail.contains("-0.6000") && trip.detail.contains("thrust.scale_max"), "{}", trip.detail);
    assert!(!Check::Scale.is_trust());
    assert!(!Monitor::applies(&Health { thrust_scale: None, ..Health::UNKNOWN }).contains(&Check::Scale));
}

/// In closed loop on the plant (the truth is the vision estimate, as the other sequencer tests): the final
/// translation from HP3; from 600 s on the camera is blind (no marker used). The monitor trips 10 s later with a CAM
/// flown on the fallback estimate — a radiometric estimate 5 m off the truth —, the retreat ends in the safe hold
/// outside the FAS, and no other CAM fires.
#[test]
fn a_blind_camera_in_the_final_translation_is_a_cam_on_the_fallback_then_the_safe_hold() {
    let p = common::plant();
    let cfg = Config { sequence: vec![Phase::Final], ..Config::default() };
    let hp3 = cfg.docking.on_axis(cfg.fas);
    let mut s = common::state(&p, cislunar::frames::body_to_lvlh(&hp3), Vector3::zeros(), UnitQuaternion::identity());
    let mut g = Guidance::new(cfg.clone(), 0.0).unwrap();
    let mut ode = Dop853::new(tolerances(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]));
    let (h, blind_from, t_end) = (1.0, 600.0, 600.0 + 20.0 + cfg.retry.tof + 120.0);
    let (mut t, mut count, mut cam) = (0.0, 0, None);
    let mut min_range_in_hold = f64::INFINITY;
    loop {
        let vision = if t < blind_from { healthy(t) } else { healthy(blind_from - 1.0) };
        let health = Health {
            source: SOURCE_VISION,
            vision: Some(vision),
            radio: None,
            sigma: Sigma::EXACT,
            imu: None,
            thrust_scale: None,
        };
        let mut fallback: State = s;
        let off = fallback.fixed_rows::<3>(idx::X) + Vector3::new(3.0, 4.0, 0.0);
        fallback.fixed_rows_mut::<3>(idx::X).copy_from(&off);
        let k = Knowledge { precise: t < blind_from, sigma: Sigma::EXACT, health, fallback: Some(&fallback) };
        let cmd = g.step_monitored(&p, t, &s, &k);
        if cmd.dv_count != count {
            count = cmd.dv_count;
            if g.phase_id() == PHASE_CAM && cam.is_none() {
                cam = Some((t, cmd.dv, fallback));
            }
            let v = s.fixed_rows::<3>(idx::XDOT) + cmd.dv;
            s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&v);
        }
        if g.phase_id() == PHASE_SAFE_HOLD {
            min_range_in_hold = min_range_in_hold.min(s.fixed_rows::<3>(idx::X).norm());
        }
        if t >= t_end {
            break;
        }
        s = p.propagate(&mut ode, t, &s, t + h, &Control::default(), &Control { a: cmd.a, alpha: cmd.alpha }).unwrap();
        t += h;
    }
    let reasons: Vec<Reason> = g.events.iter().map(|e| e.reason).collect();
    assert_eq!(reasons, vec![Reason::Monitor, Reason::SafeHold], "{:?}", g.events);
    assert_eq!((g.monitor.trips, g.monitor.tripped), (1, Some(Check::Blind)));
    let (t_cam, dv, on) = cam.expect("a CAM");
    assert_eq!(t_cam, blind_from + 10.0, "10 s after the last used marker (monitor.blind_max)");
    // The CAM is the fallback estimate's: −ẋ + cam.dv along its x̂ (x is 3, 4 m off the truth).
    let x_fb = on.fixed_rows::<3>(idx::X).into_owned();
    let want = -on.fixed_rows::<3>(idx::XDOT).into_owned() + x_fb.normalize() * cfg.cam_dv;
    assert!((dv - want).norm() < 1e-15, "CAM Δv {dv:?}, on the fallback {want:?}");
    assert!(g.events[0].x == x_fb, "the event records the estimate the CAM used");
    assert_eq!(g.phase_id(), PHASE_SAFE_HOLD);
    assert!(min_range_in_hold > cfg.fas, "safe hold {min_range_in_hold} m inside the FAS");
}
