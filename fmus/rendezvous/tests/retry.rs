//! After a CAM: the retreat to the safe hold point, the safe hold, and the retry of the final translation
//! (`cislunar_rendezvous::recovery`, fmus/guidance/readme.md §Safe hold and retry; paper §5.1.3: the FAS and
//! the 10 cm/s limit exist so that a CAM can be performed in time). Flown in closed loop on the plant with the
//! truth as the estimate; only the estimate's quality (the `precise` flag and its 1σ) is scripted.

mod common;

use cislunar::plant::{idx, Plant, State};
use cislunar_rendezvous::events::Reason;
use cislunar_rendezvous::guidance::{Config, Guidance, Phase, PHASE_CAM, PHASE_DONE, PHASE_SAFE_HOLD};
use cislunar_rendezvous::recovery::{RetryConfig, Sigma};
use common::fly::fly_from;
use nalgebra::{UnitQuaternion, Vector3};

/// The chaser at HP3 (its port `fas` out along the docking axis), at rest in LVLH and aligned with the target.
fn at_hp3(p: &Plant, cfg: &Config) -> State {
    let hp3 = cfg.docking.on_axis(cfg.fas);
    common::state(p, cislunar::frames::body_to_lvlh(&hp3), Vector3::zeros(), UnitQuaternion::identity())
}

/// Centre-of-mass range |x|, m.
fn range(s: &State) -> f64 {
    s.fixed_rows::<3>(idx::X).norm()
}

/// (from, to, reason) of every event.
fn events(g: &Guidance) -> Vec<(i32, i32, Reason)> {
    g.events.iter().map(|e| (e.from, e.to, e.reason)).collect()
}

/// A vision-like 1σ at docking (the mission's VisionNavigation near contact: 3σ of 1 mm and 1.3e-5 m/s,
/// runs/…/trace.csv) and one too poor for the 5 cm docking tolerance (3σ = 30 cm).
const GOOD: Sigma = Sigma { pos: 3.5e-4, vel: 4.4e-6, att: 1e-4 };
const POOR: Sigma = Sigma { pos: 0.1, vel: 4.4e-6, att: 1e-4 };

/// (a) The final translation from HP3 on an estimate whose covariance cannot meet the docking tolerance: the
/// docking gate backs off with a CAM a few metres from the port, the retreat reaches the safe hold point at
/// HP3 outside the FAS, the estimate stays imprecise for 300 s of hold, then is precise and good: the retry
/// docks within the tolerances (5 cm, 1 cm/s, 0.5°), on the truth.
#[test]
fn a_poor_estimate_at_the_gate_backs_off_holds_outside_the_fas_and_the_retry_docks() {
    let p = common::plant();
    let cfg = Config { sequence: vec![Phase::Final], ..Config::default() };
    let s0 = at_hp3(&p, &cfg);
    let (retreat, tof) = (cfg.retry.tof, cfg.tof(Phase::Final));
    let mut min_range_in_hold = f64::INFINITY;
    let mut worst_speed_in_retreat: f64 = 0.0;
    let mut planned_in_retreat = 0;
    let knowledge = |t: f64, g: &Guidance| match (g.retries, g.recovery) {
        (0, None) => (true, POOR),
        (_, Some(r)) => (t >= r.cam_t + retreat + 300.0, GOOD),
        _ => (true, GOOD),
    };
    let g0 = Guidance::new(cfg.clone(), 0.0).unwrap();
    let f = fly_from(
        &p,
        g0,
        &s0,
        tof + retreat + 300.0 + tof + 60.0,
        10.0,
        |_| 1.0,
        knowledge,
        |_, s, g| match g.phase_id() {
            PHASE_SAFE_HOLD => min_range_in_hold = min_range_in_hold.min(range(s)),
            PHASE_CAM => {
                planned_in_retreat += g.plan.is_some() as usize;
                worst_speed_in_retreat = worst_speed_in_retreat.max(s.fixed_rows::<3>(idx::XDOT).norm());
            }
            _ => {}
        },
    );
    let g = &f.g;
    let seq = events(g);
    assert_eq!(
        seq,
        vec![
            (Phase::Final as i32, PHASE_CAM, Reason::DockGate),
            (PHASE_CAM, PHASE_SAFE_HOLD, Reason::SafeHold),
            (PHASE_SAFE_HOLD, Phase::Final as i32, Reason::Retry),
            (Phase::Final as i32, PHASE_DONE, Reason::SequenceDone),
        ],
        "{:#?}",
        f.notes
    );
    // The gate fired inside dock.gate on the position criterion, and says so with the values.
    let gate = &g.events[0];
    let gate_note = f.notes.iter().find(|n| n.contains("docking gate")).expect("the gate's event note");
    assert!(gate_note.contains("3σ = 3.0000e-1 m > dock.tol_pos"), "{gate_note}");
    let (cam_t, hold_t, retry_t) = (gate.t, g.events[1].t, g.events[2].t);
    eprintln!("gate CAM at {cam_t} s, |x| {:.2} m; safe hold at {hold_t} s; retry at {retry_t} s", gate.x.norm());
    assert!(gate.x.norm() < 30.0, "the gate is a few metres from the port: |x| = {}", gate.x.norm());
    assert_eq!(hold_t, cam_t + retreat);
    assert_eq!(retry_t, hold_t + 300.0, "the retry waits for the precise estimate");
    // Controlled after the CAM (a plan at every retreat step but the CAM's own), out of the FAS in the hold.
    assert!(planned_in_retreat as f64 >= retreat / 10.0 - 1.0, "{planned_in_retreat} retreat steps with a plan");
    assert!(min_range_in_hold > cfg.fas, "closest approach in the safe hold {min_range_in_hold} m");
    let at_hold = g.events[1].x.norm();
    let hp3 = cfg.docking.on_axis(cfg.fas).norm();
    assert!((at_hold - hp3).abs() < 2.0, "safe hold reached at |x| = {at_hold} m, HP3 at {hp3} m");
    eprintln!("worst |xdot| in the retreat {worst_speed_in_retreat:.4} m/s");
    // Docked on the retry, within the tolerances, on the truth.
    let (d, v, a) = cfg.docking_error(&f.s);
    eprintln!("docking errors {d:.2e} m, {v:.2e} m/s, {:.4}°; ΔV {:.4} m/s", a.to_degrees(), g.dv_commanded());
    assert!(d < 0.05 && v < 0.01 && a.to_degrees() < 0.5, "{d} m, {v} m/s, {a} rad");
    assert_eq!(g.retries, 1);
    let spent = cfg.retry.dv_max - g.retry_dv_left();
    eprintln!("ΔV from the CAM on (CAM, retreat, hold, retry) {spent:.4} m/s");
    assert!(spent > cfg.cam_dv && spent < cfg.retry.dv_max, "{spent} m/s");
}

/// (b) A CAM (HP3 hold timeout) with a retry ΔV budget below the CAM impulse: the retreat returns to the safe
/// hold point, the budget is reported spent once, and the chaser stays in the controlled safe hold outside the
/// FAS for the rest of the run although the estimate turns precise.
#[test]
fn with_the_budget_spent_the_safe_hold_is_kept_for_good_outside_the_fas() {
    let p = common::plant();
    let retry = RetryConfig { dv_max: 0.1, ..RetryConfig::default() };
    let cfg = Config { hold_max: 60.0, retry, ..Config::default() };
    let s0 = at_hp3(&p, &cfg);
    let retreat = cfg.retry.tof;
    let mut min_range: f64 = f64::INFINITY;
    let mut hold_steps = (0, 0);
    let t_end = 70.0 + retreat + 1800.0;
    let knowledge = |_t: f64, g: &Guidance| (g.recovery.is_some_and(|r| r.holding), GOOD);
    // The closing ends at t = 0 (as in tests/hold.rs): the HP3 hold starts at once.
    let mut g0 = Guidance::new(cfg.clone(), 0.0).unwrap();
    g0.phase_start = -cfg.tof(Phase::Closing);
    let f = fly_from(
        &p,
        g0,
        &s0,
        t_end,
        10.0,
        |_| 1.0,
        knowledge,
        |_, s, g| {
            min_range = min_range.min(range(s));
            if g.phase_id() == PHASE_SAFE_HOLD {
                hold_steps.0 += 1;
                hold_steps.1 += (g.cmd.a.norm() > 0.0) as usize;
            }
        },
    );
    let g = &f.g;
    assert_eq!(
        events(g),
        vec![
            (Phase::Closing as i32, 6, Reason::TofElapsed),
            (6, PHASE_CAM, Reason::HoldTimeout),
            (PHASE_CAM, PHASE_SAFE_HOLD, Reason::SafeHold),
            (PHASE_SAFE_HOLD, PHASE_SAFE_HOLD, Reason::RetryExhausted),
        ],
        "{:#?}",
        f.notes
    );
    let note = f.notes.iter().find(|n| n.contains("retry budget exhausted")).expect("the exhaustion note");
    assert!(note.contains("≥ retry.dv_max = 0.1 m/s") && note.contains("for good"), "{note}");
    assert_eq!((g.phase_id(), g.retries), (PHASE_SAFE_HOLD, 0));
    assert!(g.retry_dv_left() < 0.0);
    assert!(min_range > cfg.fas, "closest approach {min_range} m");
    // Controlled: every hold step commands an acceleration, and the chaser is back at the hold point.
    assert!(hold_steps.0 >= 170 && hold_steps.1 == hold_steps.0, "{hold_steps:?}");
    let q_t = cislunar::attitude::from_xyzw(&f.s.fixed_rows::<4>(idx::Q_T).into_owned());
    let xb = q_t.inverse() * f.s.fixed_rows::<3>(idx::X).into_owned();
    let off = (xb - cfg.docking.on_axis(cfg.retry.dist)).norm();
    eprintln!("closest approach {min_range:.2} m; {off:.3} m from the hold point at the end");
    assert!(off < 5.0, "{off} m from the safe hold point at the end");
}
