//! The HP3 hold of the sequencer (`cislunar_rendezvous::guidance` module docs; paper §5.1.3: the FAS is entered
//! on a precise relative estimate). At the end of the closing without one, the guidance holds HP3 (phase 6) on
//! plans that keep it there for almost no ΔV; the final translation starts at the first step with a precise
//! estimate; after `hold_max` without one it backs off with a CAM.

mod common;

use cislunar::plant::{Plant, State};
use cislunar_rendezvous::events::Reason;
use cislunar_rendezvous::guidance::{Config, Guidance, Phase, Status, PHASE_CAM, PHASE_HOLD};
use nalgebra::{UnitQuaternion, Vector3};

/// The chaser at HP3 (its port `fas` out along the docking axis), at rest in LVLH and aligned with the target.
fn at_hp3(p: &Plant, cfg: &Config) -> State {
    let hp3 = cfg.docking.on_axis(cfg.fas);
    common::state(p, cislunar::frames::body_to_lvlh(&hp3), Vector3::zeros(), UnitQuaternion::identity())
}

/// A guidance whose closing (the default sequence closing → final translation) ends at t = 0.
fn closing_ended(cfg: Config) -> Guidance {
    let tof = cfg.tof(Phase::Closing);
    let mut g = Guidance::new(cfg, 0.0).unwrap();
    g.phase_start = -tof;
    g
}

/// The last step's log has a note containing `needle`.
fn logged(g: &Guidance, needle: &str) -> bool {
    g.log.iter().any(|n| n.text.contains(needle))
}

/// (event count, and the last event's time, from, to, reason).
fn last_event(g: &Guidance) -> (usize, f64, i32, i32, Reason) {
    let e = g.events.last().expect("an event");
    (g.events.len(), e.t, e.from, e.to, e.reason)
}

#[test]
fn the_final_translation_waits_at_hp3_for_a_precise_estimate() {
    let p = common::plant();
    let cfg = Config::default();
    let s = at_hp3(&p, &cfg);
    let mut g = closing_ended(cfg.clone());
    let cmd = g.step(&p, 0.0, &s, false);
    assert_eq!(g.phase_id(), PHASE_HOLD);
    assert!(logged(&g, "holding HP3"), "{:?}", g.log);
    assert_eq!(last_event(&g), (1, 0.0, Phase::Closing as i32, PHASE_HOLD, Reason::TofElapsed));
    assert_eq!((g.solves, g.status), (1, Status::Ok));
    assert!(cmd.a.iter().chain(cmd.alpha.iter()).all(|c| c.is_finite()));
    // Keeping HP3 for the hold horizon costs next to nothing against the closing's 0.81 m/s (Table 2): below
    // 1 mm/s (the plan also synchronises the chaser with the target's frame, in which HP3 is at rest).
    let plan = g.plan.as_ref().expect("a hold plan");
    assert!(plan.feasible, "{plan:?}");
    assert!((plan.p[cfg.par.tf_index()] - cfg.hold_horizon).abs() < 1e-9);
    eprintln!("hold plan over {} s: ΔV {:.3e} m/s", cfg.hold_horizon, plan.dv);
    assert!(plan.dv < 1e-3, "hold ΔV {} m/s", plan.dv);
    // Still imprecise: no new solve before `replan`, still holding. The commanded ΔV counts the acceleration held
    // over the step (1 s).
    let a0 = cmd.a.norm();
    assert!(a0 > 0.0);
    g.step(&p, 1.0, &s, false);
    assert_eq!((g.phase_id(), g.solves), (PHASE_HOLD, 1));
    assert_eq!((g.dv_used, g.dv_commanded()), (0.0, a0));
    // Precise: the final translation starts now, and the hold's length is logged.
    g.step(&p, 2.0, &s, true);
    assert_eq!(g.phase_id(), Phase::Final as i32);
    assert!(logged(&g, "after 2 s holding HP3"), "{:?}", g.log);
    assert_eq!(last_event(&g), (2, 2.0, PHASE_HOLD, Phase::Final as i32, Reason::PreciseEstimate));
    assert_eq!((g.phase_start, g.hold_since), (2.0, None));
}

#[test]
fn a_hold_longer_than_hold_max_backs_off_with_a_cam() {
    let p = common::plant();
    let cfg = Config { hold_max: 10.0, ..Config::default() };
    let s = at_hp3(&p, &cfg);
    let mut g = closing_ended(cfg.clone());
    g.step(&p, 0.0, &s, false);
    g.step(&p, 10.0, &s, false);
    assert_eq!(g.phase_id(), PHASE_HOLD, "hold_max itself is still a hold");
    let cmd = g.step(&p, 11.0, &s, false);
    assert_eq!((g.phase_id(), g.status), (PHASE_CAM, Status::Cam));
    assert!(logged(&g, "no precise relative estimate"), "{:?}", g.log);
    assert_eq!(last_event(&g), (2, 11.0, PHASE_HOLD, PHASE_CAM, Reason::HoldTimeout));
    assert!(g.log.iter().any(|n| n.warning && n.text.contains("event 2: phase 6 -> 5 (hold timeout")), "{:?}", g.log);
    // The CAM cancels the relative velocity (MCI) and adds `cam_dv` radially away from the target.
    let x = s.fixed_rows::<3>(cislunar::plant::idx::X).into_owned();
    let v = s.fixed_rows::<3>(cislunar::plant::idx::XDOT).into_owned();
    assert_eq!(cmd.dv_count, 1);
    assert!((cmd.dv - (x.normalize() * cfg.cam_dv - v)).norm() < 1e-12, "{:?}", cmd.dv);
}
