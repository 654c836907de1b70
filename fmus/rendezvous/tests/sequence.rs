//! The impulsive and hold phases in sequence (7 → 8 → 4, as the mission's "7,8,4,2,3" starts) on short TOFs,
//! flown on the plant (`common::fly`): the phase events (count, ids, reasons, times, the estimate at the switch),
//! the TCM count, the ΔV bookkeeping, and the attitude hold from a 10° offset under a 60 s and a 1 s step.

mod common;

use cislunar::plant::idx;
use cislunar_rendezvous::attitude_hold::AttitudeHold;
use cislunar_rendezvous::events::Reason;
use cislunar_rendezvous::guidance::{Config, Phase, PHASE_DONE};
use cislunar_rendezvous::transfer::parse_fractions;
use common::fly::{attitude_error, fly, lvlh};
use nalgebra::{UnitQuaternion, Vector3};

#[test]
fn events_of_a_scripted_sequence() {
    let p = common::plant();
    let mut cfg = Config {
        sequence: vec![Phase::FarRange, Phase::Hp1Hold, Phase::Impulsive],
        hp1_x: Vector3::new(-5_000.0, 0.0, 0.0),
        tcm_far: vec![0.5],
        tcm_close: vec![0.25, 0.75],
        ..Config::default()
    };
    for (phase, tof) in [(Phase::FarRange, 7200.0), (Phase::Hp1Hold, 3600.0), (Phase::Impulsive, 7200.0)] {
        cfg.tof[phase.slot()] = tof;
    }
    let tilt = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 10f64.to_radians());
    let s0 = common::state(&p, Vector3::new(-10_000.0, 0.0, 0.0), Vector3::zeros(), tilt);
    let f = fly(&p, cfg.clone(), &s0, 18_000.0, 60.0, |_| 1.0);
    for n in &f.notes {
        eprintln!("{n}");
    }
    let got: Vec<(f64, i32, i32, Reason)> = f.g.events.iter().map(|e| (e.t, e.from, e.to, e.reason)).collect();
    assert_eq!(
        got,
        vec![
            (7200.0, 7, 8, Reason::TofElapsed),
            (10_800.0, 8, 4, Reason::TofElapsed),
            (18_000.0, 4, PHASE_DONE, Reason::SequenceDone)
        ]
    );
    // 3 TCMs; impulses: 2 per transfer + the TCMs.
    assert_eq!((f.g.tcms, f.g.cmd.dv_count), (3, 7));
    // No continuous command in these phases: all the commanded ΔV is impulses.
    assert_eq!(f.g.dv_commanded(), f.g.dv_used);
    // The last event carries the estimate of that step: the truth state here (perfect estimate), after the
    // arrival impulse at HP2.
    let e = f.g.events.last().unwrap();
    assert_eq!(e.x, f.s.fixed_rows::<3>(idx::X).into_owned());
    let (x, _) = lvlh(&p, 18_000.0, &f.s);
    assert!((x - cfg.hp2_x).norm() < 1.0, "HP2 miss {} m", (x - cfg.hp2_x).norm());
    // Each event is logged once: the last step's log has the final one.
    assert_eq!(f.g.log.iter().filter(|n| n.text.contains("event 3: phase 4 -> 0 (sequence done")).count(), 1);
}

/// The hold (phase 8) from a 10° offset and a 1 mrad/s tumble, with a 60 s and a 1 s step: converged within 30
/// min, then held below 0.01° and 1e-6 rad/s; the commands stay within alpha_max.
#[test]
fn attitude_hold_converges_from_a_10_degree_offset_and_holds() {
    let p = common::plant();
    for h in [60.0, 1.0] {
        let mut cfg = Config { sequence: vec![Phase::Hp1Hold], ..Config::default() };
        cfg.tof[Phase::Hp1Hold.slot()] = 7200.0;
        let tilt = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 10f64.to_radians());
        let mut s0 = common::state(&p, Vector3::new(-100e3, 0.0, 0.0), Vector3::zeros(), tilt);
        s0.fixed_rows_mut::<3>(idx::W_C).copy_from(&Vector3::new(1e-3, -5e-4, 0.0));
        let mut worst_late: (f64, f64) = (0.0, 0.0);
        for t_end in [1800.0, 3600.0, 5400.0, 7140.0] {
            let f = fly(&p, cfg.clone(), &s0, t_end, h, |_| 1.0);
            let (att, rate) = attitude_error(&f.s);
            eprintln!("step {h} s, t = {t_end} s: attitude error {:.5}°, |δω| {rate:.2e} rad/s", att.to_degrees());
            assert!(f.g.cmd.alpha.norm() <= cfg.par.alpha_max);
            worst_late = (worst_late.0.max(att), worst_late.1.max(rate));
        }
        assert!(worst_late.0 < 0.01f64.to_radians(), "step {h} s: attitude error {}°", worst_late.0.to_degrees());
        assert!(worst_late.1 < 1e-6, "step {h} s: relative rate {} rad/s", worst_late.1);
    }
}

/// The close-range attitude (issue 10 item 6): with `att.hold.dq` a 60° rotation about (1, 1, 1)/√3, the hold
/// turns the chaser from alignment to that relative attitude and keeps it there, synchronised with the target.
/// Checked against the composition of the absolute attitudes: q_C = q_T ⊗ δq_ref (eq. 7).
#[test]
fn attitude_hold_acquires_and_holds_a_close_range_attitude() {
    let p = common::plant();
    let axis = nalgebra::Unit::new_normalize(Vector3::new(1.0, 1.0, 1.0));
    let r = UnitQuaternion::from_axis_angle(&axis, 60f64.to_radians());
    let mut cfg = Config { sequence: vec![Phase::Hp1Hold], ..Config::default() };
    cfg.att_hold.dq = [r.i, r.j, r.k, r.w];
    cfg.tof[Phase::Hp1Hold.slot()] = 7200.0;
    let s0 = common::state(&p, Vector3::new(-100e3, 0.0, 0.0), Vector3::zeros(), UnitQuaternion::identity());
    let q = |s: &cislunar::plant::State, i: usize| cislunar::attitude::from_xyzw(&s.fixed_rows::<4>(i).into_owned());
    for (t_end, below_deg) in [(3600.0, 0.01), (7140.0, 0.01)] {
        let f = fly(&p, cfg.clone(), &s0, t_end, 60.0, |_| 1.0);
        let wanted = q(&f.s, idx::Q_T) * r;
        let off = cislunar::attitude::angle(&(wanted.inverse() * q(&f.s, idx::Q_C))).to_degrees();
        let (from_aligned, rate) = attitude_error(&f.s);
        eprintln!(
            "t = {t_end} s: {off:.5}° from q_T ⊗ δq_ref, {:.3}° from aligned, |δω| {rate:.2e}",
            from_aligned.to_degrees()
        );
        assert!(off < below_deg, "t = {t_end} s: {off}° from the close-range attitude");
        assert!((from_aligned.to_degrees() - 60.0).abs() < 0.02 && rate < 1e-6);
    }
    // Not a unit quaternion: refused by name.
    let e = AttitudeHold { dq: [0.0, 0.0, 0.0, 2.0], ..AttitudeHold::default() }.validate().unwrap_err().to_string();
    assert!(e.starts_with("att.hold.dq = [0, 0, 0, 2]") && e.contains("unit quaternion"), "{e}");
}

#[test]
fn attitude_hold_gains_are_checked_for_the_60_s_step() {
    let d = AttitudeHold::default();
    assert!(d.validate().is_ok());
    let rho = d.zoh_spectral_radius(60.0);
    eprintln!("default hold: spectral radius {rho:.4} per 60 s step");
    assert!(rho < 0.8);
    // Too fast for a 60 s zero-order hold: refused by name.
    let e = AttitudeHold { omega: 0.05, ..AttitudeHold::default() }.validate().unwrap_err().to_string();
    assert!(e.starts_with("att.hold.omega = 0.05 rad/s") && e.contains("unstable"), "{e}");
    let e = AttitudeHold { zeta: f64::NAN, ..AttitudeHold::default() }.validate().unwrap_err().to_string();
    assert!(e.starts_with("att.hold.zeta = NaN"), "{e}");
}

#[test]
fn bad_tcm_lists_are_refused_by_name() {
    assert_eq!(parse_fractions("tcm.far", "0.5, 0.8").unwrap(), vec![0.5, 0.8]);
    assert_eq!(parse_fractions("tcm.far", " ").unwrap(), Vec::<f64>::new());
    for (text, why) in [
        ("0.8,0.5", "entry 2 = 0.5 after 0.8: the fractions must be strictly ascending"),
        ("0.5,0.5", "strictly ascending"),
        ("0.5,x", "entry 2 'x': invalid float literal"),
        ("0.5,", "entry 2 '': cannot parse float from empty string"),
        ("1", "entry 1 = 1: a TCM time is a fraction of the phase TOF, finite and in (0, 1)"),
        ("0", "entry 1 = 0"),
        ("NaN", "entry 1 = NaN"),
    ] {
        let e = parse_fractions("tcm.close", text).unwrap_err().to_string();
        assert!(e.starts_with("tcm.close = ") && e.contains(why), "{text}: {e}");
    }
    let e = Config { tcm_far: vec![0.2, 1.5], ..Config::default() }.validate().unwrap_err().to_string();
    assert!(e.starts_with("tcm.far = [0.2, 1.5]: entry 2 = 1.5"), "{e}");
}

/// The hold through perilune, where the gravity-gradient torque is largest (the default scenario starts at
/// aposelene; the 9:2 NRHO's perilune is ≈ 3.3 d later): coasting 4 d at HP1 with 60 s steps, the attitude error
/// sampled every 6 h and hourly around perilune stays inside the 0.5° docking attitude tolerance (measured: 0.12°
/// at perilune, < 0.02° elsewhere; the law has no feedforward of the target's own gravity-gradient
/// angular acceleration).
#[test]
fn attitude_hold_holds_through_perilune() {
    let p = common::plant();
    let mut cfg = Config { sequence: vec![Phase::Hp1Hold], ..Config::default() };
    let span = 4.0 * 86_400.0;
    cfg.tof[Phase::Hp1Hold.slot()] = span;
    let s0 = common::state(&p, Vector3::new(-100e3, 0.0, 0.0), Vector3::zeros(), UnitQuaternion::identity());
    let mut samples: Vec<f64> = (1..16).map(|k| k as f64 * 21_600.0).collect();
    samples.extend((0..12).map(|k| 270_000.0 + k as f64 * 3_600.0));
    let (mut worst, mut closest) = (0.0_f64, f64::INFINITY);
    for t in samples {
        let f = fly(&p, cfg.clone(), &s0, t, 60.0, |_| 1.0);
        let (att, _) = attitude_error(&f.s);
        let r = f.s.fixed_rows::<3>(idx::R_T).norm();
        eprintln!("t = {t} s: target at {:.0} km from the Moon, attitude error {:.4}°", r / 1e3, att.to_degrees());
        worst = worst.max(att);
        closest = closest.min(r);
    }
    assert!(closest < 5_000e3, "the samples miss perilune: closest {closest} m");
    assert!(worst < 0.5f64.to_radians(), "attitude error {}°", worst.to_degrees());
}

/// A transfer whose arrival lies outside the ephemeris coverage is refused with a warning naming the arrival
/// time; nothing is commanded.
#[test]
fn a_transfer_beyond_the_ephemeris_is_refused() {
    let p = common::plant();
    let mut cfg = Config { sequence: vec![Phase::FarRange], ..Config::default() };
    cfg.tof[Phase::FarRange.slot()] = 1e12;
    let s0 = common::state(&p, Vector3::new(-10e6, 0.0, 0.0), Vector3::zeros(), UnitQuaternion::identity());
    let mut g = cislunar_rendezvous::guidance::Guidance::new(cfg, 0.0).unwrap();
    let cmd = g.step(&p, 0.0, &s0, false);
    assert_eq!((cmd.dv_count, g.failures, g.status), (0, 1, cislunar_rendezvous::guidance::Status::SolverFailed));
    let n = &g.log[0];
    assert!(n.warning && n.text.contains("impulsive transfer failed (arrival at t = 1000000000000 s"), "{n:?}");
}
