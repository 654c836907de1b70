//! `chaser.f_ng`, the accelerometer truth (readme §Accelerometer truth): the chaser's mean non-gravitational
//! acceleration over the last step is the held `chaser.u.a`, plus the step's applied impulse over h, plus the SRP
//! of the cannonball model (paper eq. 2) at the chaser, here recomputed from the outputs `chaser.r`, `sun.r`,
//! `chaser.shadow` and the chaser's SRP parameters.

use cislunar::constants::{AU, SRP_P0};
use cislunar_dynamics::DynamicsModel;
use nalgebra::Vector3;

type Sim = fmi2::testing::Sim<DynamicsModel>;

fn v3(s: &Sim, name: &str) -> Vector3<f64> {
    Vector3::from(s.get_vec::<3>(name))
}

/// Without SRP: 0 at t = 0, then exactly `u.a` on a step without an impulse, and `u.a` + `chaser.dv_applied` / h
/// on the step an impulse is applied (with its execution errors), bit for bit.
#[test]
fn control_and_impulse_without_srp() {
    let mut s = Sim::default();
    s.set_bool("enable.srp", false);
    s.init().unwrap();
    assert_eq!(v3(&s, "chaser.f_ng"), Vector3::zeros());
    let a = Vector3::new(2e-4, -1e-3, 5e-5);
    s.set_vec("chaser.u.a", a.as_slice());
    s.step(10.0).unwrap();
    assert_eq!(v3(&s, "chaser.f_ng"), a);
    s.set_vec("chaser.u.dv", &[0.05, 0.0, -0.02]).set_int("chaser.u.dv_count", 1);
    s.step(4.0).unwrap();
    let dv = v3(&s, "chaser.dv_applied");
    assert!((dv - Vector3::new(0.05, 0.0, -0.02)).norm() < 0.05 * 0.06, "0.5 % execution error: {dv}");
    assert_eq!(v3(&s, "chaser.f_ng"), a + dv / 4.0);
    s.step(4.0).unwrap();
    assert_eq!(v3(&s, "chaser.f_ng"), a, "the impulse is in one step only");
}

/// With SRP (FER4BP defaults, chaser in sunlight): `chaser.f_ng` − `u.a` is the mean of the cannonball SRP
/// ν P₀ (AU/d)² C_R (A/m) d̂, d = r_C − r_Sun, at the two ends of the step (from the outputs there; the Sun moves
/// by 1e-5 rad in MCI over the 60 s step), within 1e-9 relative; and zero in CR3BP (no SRP in that model).
#[test]
fn srp_is_sensed() {
    let (area, mass, cr) = (50.0, 10_000.0, 1.3);
    let srp = |s: &Sim| {
        let d = v3(s, "chaser.r") - v3(s, "sun.r");
        let nu = s.get("chaser.shadow");
        assert!(nu > 0.99, "sunlit at the default epoch: {nu}");
        d.normalize() * (nu * SRP_P0 * (AU / d.norm()).powi(2) * cr * area / mass)
    };
    let mut s = Sim::default();
    s.set("chaser.srp.area", area).set("chaser.mass", mass).set("chaser.srp.cr", cr);
    s.init().unwrap();
    let a = Vector3::new(1e-4, 0.0, 0.0);
    s.set_vec("chaser.u.a", a.as_slice());
    let srp0 = srp(&s);
    s.step(60.0).unwrap();
    let mean = (srp0 + srp(&s)) * 0.5;
    let sensed = v3(&s, "chaser.f_ng") - a;
    assert!((sensed - mean).norm() < 1e-9 * mean.norm(), "sensed {sensed} vs SRP {mean}");
    let mut s = Sim::default();
    s.set_int("model", 1);
    s.init().unwrap();
    s.set_vec("chaser.u.a", a.as_slice());
    s.step(60.0).unwrap();
    assert_eq!(v3(&s, "chaser.f_ng"), a);
}
