//! Far range HP0 → HP1 (phase 7, paper §5.1.1) with TCMs, flown on the plant (`common::fly`): on a perfect
//! estimate it arrives at HP1; a dispersed first burn (+0.5 % magnitude, the Fig. 7 Monte Carlo's 1σ) is
//! corrected by the TCMs; the attitude hold keeps the chaser aligned with the target over the 2.5 d.

mod common;

use cislunar_rendezvous::guidance::{Config, Phase, PHASE_DONE};
use common::fly::{attitude_error, fly, lvlh, Flight};
use nalgebra::{UnitQuaternion, Vector3};

const TOF: f64 = 216_000.0;
const H: f64 = 60.0;

/// Far range alone: HP0 10 000 km on −V-bar at rest in LVLH, HP1 100 km on −V-bar, TOF 2.5 d; the chaser
/// starts turned 10° from the target's attitude.
fn far(tcm: &[f64], scale_first: f64) -> (Flight, Config) {
    let p = common::plant();
    let mut cfg = Config { sequence: vec![Phase::FarRange], tcm_far: tcm.to_vec(), ..Config::default() };
    cfg.tof[Phase::FarRange.slot()] = TOF;
    let s0 = common::state(
        &p,
        Vector3::new(-10_000e3, 0.0, 0.0),
        Vector3::zeros(),
        UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 10f64.to_radians()),
    );
    let f = fly(&p, cfg.clone(), &s0, TOF, H, |k| if k == 0 { scale_first } else { 1.0 });
    (f, cfg)
}

/// Position miss at HP1 (LVLH, m) and velocity miss (seen in LVLH, m/s) at the arrival.
fn miss(f: &Flight, cfg: &Config) -> (f64, f64) {
    let (x, v) = lvlh(&common::plant(), TOF, &f.s);
    ((x - cfg.hp1_x).norm(), (v - cfg.hp1_v).norm())
}

#[test]
fn far_range_with_tcms_on_a_perfect_estimate_arrives_at_hp1_aligned() {
    let (f, cfg) = far(&[0.5, 0.8], 1.0);
    let (dx, dv) = miss(&f, &cfg);
    for n in &f.notes {
        eprintln!("{n}");
    }
    let (att, rate) = attitude_error(&f.s);
    eprintln!(
        "far range: ΔV {:.4} m/s in {} impulses, {} TCMs; HP1 miss {dx:.3} m, {dv:.2e} m/s; attitude error {:.4}°, \
         |δω| {rate:.2e} rad/s",
        f.g.dv_used,
        f.g.cmd.dv_count,
        f.g.tcms,
        att.to_degrees()
    );
    assert_eq!((f.g.phase_id(), f.g.tcms, f.g.cmd.dv_count), (PHASE_DONE, 2, 4));
    // The guidance's targeting and the plant's propagation are two implementations of the FER4BP relative motion:
    // the arrival is within 10 m of HP1 (1e-4 of its 100 km) and the TCMs on a perfect estimate are tiny.
    assert!(dx < 10.0, "HP1 position miss {dx} m");
    assert!(dv < 1e-3, "HP1 velocity miss {dv} m/s");
    assert!(f.g.dv_used > 10.0 && f.g.dv_used < 1000.0, "far-range ΔV {} m/s", f.g.dv_used);
    // The attitude hold: from 10° to aligned and synchronised over 2.5 d of gravity-gradient torques.
    assert!(att < 0.05f64.to_radians(), "attitude error {}°", att.to_degrees());
    assert!(rate < 1e-5, "relative rate {rate} rad/s");
}

#[test]
fn tcms_correct_a_dispersed_first_burn() {
    let (with, cfg) = far(&[0.5, 0.8], 1.005);
    let (without, _) = far(&[], 1.005);
    let ((dx_with, dv_with), (dx_without, dv_without)) = (miss(&with, &cfg), miss(&without, &cfg));
    eprintln!(
        "first burn +0.5 %: HP1 miss {dx_without:.1} m, {dv_without:.3e} m/s without TCMs; {dx_with:.3} m, \
         {dv_with:.3e} m/s with 2 TCMs (ΔV {:.4} m/s with, {:.4} m/s without)",
        with.g.dv_used, without.g.dv_used
    );
    for n in with.notes.iter().chain(&without.notes) {
        eprintln!("{n}");
    }
    assert_eq!((with.g.tcms, without.g.tcms), (2, 0));
    assert!(dx_without > 1000.0, "the dispersion itself is not negligible: {dx_without} m");
    assert!(dx_with < 1e-3 * dx_without && dx_with < 10.0, "miss {dx_with} m with TCMs vs {dx_without} m without");
}
