//! The target's own attitude control (`target.acs.*`, readme §Target attitude control) and `target.att_init`.

use cislunar::frames::{lvlh_flipped, Lvlh};
use cislunar_dynamics::DynamicsModel;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

type Sim = fmi2::testing::Sim<DynamicsModel>;

fn quat(s: &Sim, name: &str) -> UnitQuaternion<f64> {
    let c = s.get_vec::<4>(name);
    UnitQuaternion::from_quaternion(Quaternion::new(c[3], c[0], c[1], c[2]))
}

/// The target's attitude relative to LVLH turned 180° about V-bar (the ACS reference), body → reference.
fn error_to_reference(s: &Sim) -> UnitQuaternion<f64> {
    let (r, v) = (Vector3::from(s.get_vec::<3>("target.r")), Vector3::from(s.get_vec::<3>("target.v")));
    // The axes of LVLH depend on r and v only (the acceleration enters its rate alone).
    lvlh_flipped(&Lvlh::new(&r, &v, &Vector3::zeros())).inverse() * quat(s, "target.q")
}

/// `target.att_init = 1`: the initial attitude is LVLH turned about V-bar and the rate is LVLH's (the reference
/// of the ACS), so the ACS starts with zero error and a torque-free target rotates with LVLH at first: with the
/// gravity-gradient and SRP torques off, the error after 10 min is the reference's own angular acceleration
/// (the change of the LVLH rate, ~5e-12 rad/s² at apolune) × t²/2 ≈ 1e-6 rad, where an initial rate error of
/// 1e-8 rad/s alone would give 6e-6 rad.
#[test]
fn att_init_lvlh_flipped_starts_on_the_reference() {
    let mut s = Sim::default();
    s.set_int("target.att_init", 1);
    s.set_bool("enable.gravity_gradient", false).set_bool("enable.srp_torque", false);
    s.init().unwrap();
    assert!(error_to_reference(&s).angle() < 1e-12, "{}", error_to_reference(&s).angle());
    // Body z = −R-bar points away from the Moon.
    let r = Vector3::from(s.get_vec::<3>("target.r"));
    assert!((quat(&s, "target.q") * Vector3::z() - r.normalize()).norm() < 1e-12);
    for _ in 0..10 {
        s.step(60.0).unwrap();
    }
    assert!(error_to_reference(&s).angle() < 2e-6, "{}", error_to_reference(&s).angle());
    assert_eq!(s.get_vec::<3>("target.acs.torque"), [0.0; 3], "mode 0 applies no torque");
}

/// Step response: started 1° off the reference about body x with the reference rate, the error follows the
/// linear closed loop of the PD law, `ë + 2ζω_n ė + ω_n² e = 0`, e(0) = θ₀, ė(0) = 0:
/// `θ(t) = θ₀ e^{−ζω_n t} (cos ω_d t + ζω_n/ω_d sin ω_d t)`, ω_d = ω_n √(1 − ζ²). The nonlinearity of
/// e = 2 sin(θ/2) is θ₀²/24 ≈ 1.3e-5 relative, the disturbance torques |J⁻¹τ|/ω_n² < 1e-5 rad (readme), so the
/// response matches within 1e-3 θ₀ + 1e-5 rad at every 60 s communication point — the law is evaluated inside the
/// integration, so the 60 s step changes nothing.
#[test]
fn pd_hold_step_response_matches_the_linear_closed_loop() {
    let mut probe = Sim::default();
    probe.set_int("target.att_init", 1);
    probe.init().unwrap();
    let (q_ref, w_ref) = (quat(&probe, "target.q"), Vector3::from(probe.get_vec::<3>("target.w")));
    let theta0 = 1f64.to_radians();
    let tilt = UnitQuaternion::from_scaled_axis(Vector3::x() * theta0);
    let (omega, zeta) = (0.01, 0.7);
    let mut s = Sim::default();
    s.set_int("target.acs.mode", 1).set("target.acs.omega", omega).set("target.acs.zeta", zeta);
    s.set_vec("target.q0", (q_ref * tilt).as_ref().coords.as_slice());
    s.set_vec("target.w0", (tilt.inverse() * w_ref).as_slice());
    s.init().unwrap();
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    for k in 1..=20 {
        s.step(60.0).unwrap();
        let t = s.t;
        let expected = theta0 * (-zeta * omega * t).exp() * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin());
        let e = error_to_reference(&s).scaled_axis();
        assert!((e[0] - expected).abs() < 1e-3 * theta0 + 1e-5, "t = {t} s: θ_x = {} vs {expected}", e[0]);
        assert!(e[1].abs() < 1e-5 && e[2].abs() < 1e-5, "step {k}: off-axis error {e:?}");
    }
    assert!(s.get("target.acs.h_total") > 0.0);
}

/// `target.u.alpha` adds to the ACS's angular acceleration and acts on the loop as a disturbance d: the settled
/// error is d/ω_n² (the static gain of `ë + 2ζω_n ė + ω_n² e = d`), here 1e-7 / 1e-4 = 1e-3 rad about x, after
/// 20 min ≫ 1/(ζω_n) = 143 s; the environmental torques add < 1e-5 rad (see the NRHO-period test).
#[test]
fn target_control_input_adds_and_is_rejected_to_the_static_gain() {
    let mut s = Sim::default();
    s.set_int("target.att_init", 1).set_int("target.acs.mode", 1);
    s.init().unwrap();
    s.set("target.u.alpha[1]", 1e-7);
    for _ in 0..20 {
        s.step(60.0).unwrap();
    }
    let e = error_to_reference(&s).scaled_axis();
    assert!((e[0] - 1e-3).abs() < 1e-5, "{e:?}");
    assert!(e[1].abs() < 1e-5 && e[2].abs() < 1e-5, "{e:?}");
}

/// The law is evaluated inside the integration, so the communication step does not enter the loop: 1 h of the
/// 1° step response at 60 s steps and at 1 s steps agree to the integrator's tolerance.
#[test]
fn pd_hold_does_not_depend_on_the_communication_step() {
    let mut probe = Sim::default();
    probe.set_int("target.att_init", 1);
    probe.init().unwrap();
    let (q_ref, w_ref) = (quat(&probe, "target.q"), Vector3::from(probe.get_vec::<3>("target.w")));
    let tilt = UnitQuaternion::from_scaled_axis(Vector3::new(1.0, -0.5, 0.3).normalize() * 1f64.to_radians());
    let run = |h: f64| {
        let mut s = Sim::default();
        s.set_int("target.acs.mode", 1);
        s.set_vec("target.q0", (q_ref * tilt).as_ref().coords.as_slice());
        s.set_vec("target.w0", (tilt.inverse() * w_ref).as_slice());
        s.init().unwrap();
        for _ in 0..(3600.0 / h) as usize {
            s.step(h).unwrap();
        }
        (quat(&s, "target.q"), Vector3::from(s.get_vec::<3>("target.w")))
    };
    let ((q60, w60), (q1, w1)) = (run(60.0), run(1.0));
    assert!(q60.angle_to(&q1) < 1e-12, "{}", q60.angle_to(&q1));
    assert!((w60 - w1).amax() < 1e-14, "{}", (w60 - w1).amax());
}

/// Over a full 9:2 NRHO period (6.56 d, perilune included) at 60 s steps, mode 1 from `att_init = 1` holds the
/// reference within the disturbance bound |J⁻¹τ|/ω_n²: the torques left to the feedback are the SRP torque
/// (|F| ≤ P₀ C_R A = 2.4e-3 N at 0.1 m: 1.7e-10 rad/s²), the Earth's and the Sun's gravity gradient (≤ 3e-11
/// rad/s²) and the R-bar component of the LVLH rate's derivative not fed forward (≤ 1e-10 rad/s², plant.rs
/// `lvlh_rate_derivative`); the Moon's gradient vanishes on the reference (J_xx = J_yy, body z radial) and adds
/// stiffness off it. With D = 1e-9 rad/s² (3× their sum) the bound is D/ω_n² = 1e-5 rad at ω_n = 0.01 rad/s.
/// The free target (mode 0) from the same start leaves the reference by far more than the bound by perilune
/// (half a period from the apolune start).
#[test]
fn pd_hold_keeps_the_reference_over_an_nrho_period() {
    let period = cislunar::cr3bp::NRHO_9_2.period * cislunar::cr3bp::TU;
    let run = |mode: i32, span: f64| {
        let mut s = Sim::default();
        s.set_int("target.att_init", 1).set_int("target.acs.mode", mode);
        s.init().unwrap();
        let (mut worst, mut r_min) = (0.0f64, f64::INFINITY);
        while s.t < span {
            s.step(60.0).unwrap();
            worst = worst.max(error_to_reference(&s).angle());
            r_min = r_min.min(Vector3::from(s.get_vec::<3>("target.r")).norm());
        }
        (worst, r_min, s.get("target.acs.h_total"))
    };
    let (held, r_min, h_total) = run(1, period);
    eprintln!("mode 1: worst error {held:.3e} rad, perilune {:.0} km, |h| used {h_total:.1} N m s", r_min / 1e3);
    assert!(r_min < 4.0e6, "the run must pass perilune (r_p ≈ 3 200 km): {r_min} m");
    assert!(held < 1e-5, "held target: worst error {held} rad");
    let (free, _, h_free) = run(0, 0.5 * period);
    eprintln!("mode 0: worst error {:.2} deg", free.to_degrees());
    assert!(free > 100.0 * held && free > 1e-3, "free target: worst error {free} rad");
    assert_eq!(h_free, 0.0);
}

/// The control torque output is J α_acs: with a target off the reference and no rate error, the PD's
/// proportional term dominates and the torque about x is ≈ −J_xx ω_n² θ₀.
#[test]
fn torque_output_is_the_inertia_times_the_control_acceleration() {
    let mut probe = Sim::default();
    probe.set_int("target.att_init", 1);
    probe.init().unwrap();
    let (q_ref, w_ref) = (quat(&probe, "target.q"), Vector3::from(probe.get_vec::<3>("target.w")));
    let theta0 = 0.5f64.to_radians();
    let tilt = UnitQuaternion::from_scaled_axis(Vector3::x() * theta0);
    let mut s = Sim::default();
    s.set_int("target.acs.mode", 1);
    s.set_vec("target.q0", (q_ref * tilt).as_ref().coords.as_slice());
    s.set_vec("target.w0", (tilt.inverse() * w_ref).as_slice());
    s.init().unwrap();
    let jxx = s.get("target.inertia.xx");
    let expected = -jxx * 0.01f64.powi(2) * 2.0 * (theta0 / 2.0).sin();
    let tau = s.get_vec::<3>("target.acs.torque");
    // The remaining terms (gyroscopic and reference feedforward, ~J |ω_R|² ≈ 1.4e6 × 1e-12) are far smaller.
    assert!((tau[0] - expected).abs() < 1e-3 * expected.abs(), "{tau:?} vs {expected}");
}

#[test]
fn bad_acs_parameters_are_rejected_with_the_variable_named() {
    for (name, x) in [("target.acs.omega", 0.0), ("target.acs.omega", f64::NAN), ("target.acs.zeta", -0.1)] {
        let m = Sim::init_error(|s| {
            s.set(name, x);
        });
        assert!(m.contains(name), "{name} = {x}: {m}");
    }
    for name in ["target.acs.mode", "target.att_init"] {
        let m = Sim::init_error(|s| {
            s.set_int(name, 2);
        });
        assert!(m.contains(name), "{name}: {m}");
    }
}
