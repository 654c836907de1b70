//! The HP1 hold decision (readme §HP1 hold): does the 16 h coast at HP1 (phase 8) need station keeping?
//! Measured on the plant (`common::fly`): the chaser left at HP1 (100 km on −V-bar, at rest in LVLH, at the
//! default scenario's aposelene) drifts for 16 h; the impulsive close range (phase 4, 20 h to HP2) then planned
//! from wherever it is costs within 1 % of station keeping at HP1 (the two-impulse HP1 → HP1 transfer over the
//! hold) plus the close range from HP1 itself: station keeping, two more burns, would save next to nothing.

mod common;

use cislunar::holding::KOS;
use cislunar::plant::idx;
use cislunar_rendezvous::guidance::{Config, Phase};
use cislunar_rendezvous::transfer::{aim, solve, Guess};
use common::fly::{fly, lvlh};
use nalgebra::{UnitQuaternion, Vector3};

#[test]
fn the_hp1_hold_needs_no_station_keeping() {
    let p = common::plant();
    let cfg = Config { sequence: vec![Phase::Hp1Hold], ..Config::default() };
    let (hold, close) = (cfg.tof(Phase::Hp1Hold), cfg.tof(Phase::Impulsive));
    let hp1 = Vector3::new(-100e3, 0.0, 0.0);
    let s0 = common::state(&p, hp1, Vector3::zeros(), UnitQuaternion::identity());
    let f = fly(&p, cfg.clone(), &s0, hold, 60.0, |_| 1.0);
    let (x, v) = lvlh(&p, hold, &f.s);
    let drift = (x - hp1).norm();
    // Phase 4 from the drifted state, and from HP1 itself (station keeping HP1 → HP1 over the hold first).
    let to_hp2 = aim(&p, hold, &f.s, hold + close, &cfg.hp2_x, &cfg.hp2_v).unwrap();
    let from_drift = solve(&p, hold, &f.s, hold + close, &to_hp2, Guess::Zero).unwrap();
    let at_hp1 = aim(&p, 0.0, &s0, hold, &hp1, &Vector3::zeros()).unwrap();
    let keeping = solve(&p, 0.0, &s0, hold, &at_hp1, Guess::Zero).unwrap();
    let mut kept = f.s;
    kept.rows_mut(idx::X, 6).copy_from(&at_hp1);
    let from_hp1 = solve(&p, hold, &kept, hold + close, &to_hp2, Guess::Zero).unwrap();
    eprintln!(
        "HP1 hold {hold} s: drift {drift:.0} m to LVLH {x:.0?} m, {v:.4?} m/s (range {:.0} m); phase 4 from there \
         {:.4} m/s; station keeping {:.4} m/s + phase 4 from HP1 {:.4} m/s",
        x.norm(),
        from_drift.dv_total,
        keeping.dv_total,
        from_hp1.dv_total
    );
    assert!(x.norm() > 10.0 * KOS, "the hold drifted to {} m of the target", x.norm());
    assert!(drift < 0.05 * hp1.norm(), "drift {drift} m over the hold");
    // Station keeping (two more burns) would save less than 1 % of the close range's ΔV.
    let saving = from_drift.dv_total - (keeping.dv_total + from_hp1.dv_total);
    assert!(saving < 0.01 * from_drift.dv_total, "station keeping would save {saving} m/s");
}
