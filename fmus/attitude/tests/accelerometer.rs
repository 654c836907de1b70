//! The chaser accelerometer of AttitudeSensors through its variable table (readme.md §Accelerometer): the
//! rotation of a known force into body axes plus the bias, the noise against the specified velocity random walk,
//! its own noise stream (every other output unchanged), and a bad `chaser.f_ng` sample.

use cislunar_attitude_sensors::accel::G0;
use cislunar_attitude_sensors::AttitudeModel;
use fmi2::{Context, FmuModel};
use nalgebra::{UnitQuaternion, Vector3};

type Sim = fmi2::testing::Sim<AttitudeModel>;

/// The chaser turning at 1e-3 rad/s about a generic axis: q(t) = q₀ ⊗ exp(ω t).
fn q_at(t: f64) -> UnitQuaternion<f64> {
    let w = Vector3::new(2.0, -1.0, 2.0) * (1e-3 / 3.0);
    UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0) * UnitQuaternion::from_scaled_axis(w * t)
}

fn set_chaser(s: &mut Sim, t: f64) {
    s.set_vec("chaser.q", cislunar::attitude::to_xyzw(&q_at(t)).as_slice());
    s.set_vec("chaser.w", (Vector3::new(2.0, -1.0, 2.0) * (1e-3 / 3.0)).as_slice());
}

/// A model on the turning chaser after `f` set parameters.
fn started(f: impl FnOnce(&mut Sim)) -> Sim {
    let mut s = Sim::default();
    f(&mut s);
    set_chaser(&mut s, 0.0);
    s.init().unwrap();
    s
}

/// One step of `h` with the chaser truth at its end and the true mean force `f_ng` (MCI) over it.
fn step(s: &mut Sim, h: f64, f_ng: &Vector3<f64>) {
    let t1 = s.t + h;
    set_chaser(s, t1);
    s.set_vec("chaser.f_ng", f_ng.as_slice());
    s.step(h).unwrap();
}

fn v3(s: &Sim, name: &str) -> Vector3<f64> {
    Vector3::from(s.get_vec::<3>(name))
}

/// Without noise, `imu.f` is the MCI force turned into body axes at the mid-step attitude (the body turns in
/// the step, the rotation is q₀ ⊗ exp(ω (t₀ + Δt/2))), plus `accel.bias`; `imu.t`, `imu.dt` give the interval
/// (−1, 0 before the first).
#[test]
fn noise_free_sample_is_the_rotated_force_plus_bias() {
    let bias = [1e-4, -2e-4, 5e-5];
    let mut s = started(|s| {
        s.set("accel.vrw", 0.0);
        s.set_vec("accel.bias", &bias);
    });
    assert_eq!((s.get("imu.t"), s.get("imu.dt")), (-1.0, 0.0));
    let f = Vector3::new(1e-3, -4e-4, 2.5e-3);
    for (k, h) in [1.0, 1.0, 4.0, 0.5, 60.0].into_iter().enumerate() {
        let t0 = s.t;
        step(&mut s, h, &(f * (k + 1) as f64));
        let expected = q_at(t0 + 0.5 * h).inverse() * (f * (k + 1) as f64) + Vector3::from(bias);
        // 1e-9 relative: the round-off of the slerp of nearby quaternions, far below the 5e-4 m/s² noise.
        let err = (v3(&s, "imu.f") - expected).norm();
        assert!(err < 1e-9 * expected.norm(), "step {k}: {err}");
        assert_eq!((s.get("imu.t"), s.get("imu.dt")), (t0 + h, h));
    }
}

/// The defaults: n = 4000 samples of a zero force per step length; per axis the sample mean is the bias
/// (30, −30, 15) µg within 5 σ/√n and the sample variance σ² = vrw²/Δt within the 99.9 % χ²(n − 1) bounds
/// (Wilson–Hilferty), vrw = 0.03 m/s/√h.
#[test]
fn noise_has_the_default_bias_and_velocity_random_walk() {
    let n = 4000;
    for h in [1.0, 4.0] {
        let mut s = started(|_| {});
        let samples: Vec<Vector3<f64>> = (0..n)
            .map(|_| {
                step(&mut s, h, &Vector3::zeros());
                v3(&s, "imu.f")
            })
            .collect();
        let sigma = 0.03 / 60.0 / f64::sqrt(h);
        let nf = n as f64;
        let mean = samples.iter().sum::<Vector3<f64>>() / nf;
        let bias = Vector3::new(30e-6, -30e-6, 15e-6) * G0;
        let k = nf - 1.0;
        let a = 2.0 / (9.0 * k);
        let (lo, hi) = (k * (1.0 - a - 3.2905 * a.sqrt()).powi(3), k * (1.0 - a + 3.2905 * a.sqrt()).powi(3));
        for i in 0..3 {
            assert!((mean[i] - bias[i]).abs() < 5.0 * sigma / nf.sqrt(), "h {h}: mean {mean} vs bias {bias}");
            let chi2 = samples.iter().map(|x| (x[i] - mean[i]).powi(2)).sum::<f64>() / (sigma * sigma);
            assert!(chi2 > lo && chi2 < hi, "h {h}, axis {i}: chi2 {chi2} outside ({lo}, {hi})");
        }
    }
}

/// The accelerometer draws from its own stream (4 stream + 3): with another force, bias and noise level every
/// other output is bit-identical, and the accelerometer itself differs.
#[test]
fn other_outputs_do_not_depend_on_the_accelerometer() {
    let run = |f: Vector3<f64>, vrw: f64| {
        let mut s = started(|s| {
            s.set("accel.vrw", vrw);
        });
        let mut out = Vec::new();
        for _ in 0..50 {
            step(&mut s, 1.0, &f);
            for name in ["chaser.q_est", "target.q_tlm"] {
                out.extend(s.get_vec::<4>(name).map(f64::to_bits));
            }
            for name in ["chaser.w_est", "sigma.theta", "gyro.bias_est", "gyro.w", "target.w_tlm"] {
                out.extend(s.get_vec::<3>(name).map(f64::to_bits));
            }
        }
        (out, v3(&s, "imu.f"))
    };
    let (a, fa) = run(Vector3::zeros(), 5e-4);
    let (b, fb) = run(Vector3::new(0.1, -0.2, 0.3), 1e-2);
    assert_eq!(a, b);
    assert_ne!(fa, fb);
}

/// A non-finite `chaser.f_ng` is logged naming the variable; the last sample is kept (so `imu.t` tells that it is
/// not of this step), the gyro and star tracker go on (`chaser.valid`, not counted as a bad chaser input), and the
/// next good sample covers its own step. A bad `accel.*` parameter fails initialisation naming it.
#[test]
fn bad_force_input_keeps_the_last_sample_and_bad_parameters_are_named() {
    let mut s = started(|_| {});
    step(&mut s, 1.0, &Vector3::zeros());
    let (f1, t1) = (v3(&s, "imu.f"), s.get("imu.t"));
    let t2 = s.t + 1.0;
    set_chaser(&mut s, t2);
    s.set("chaser.f_ng[2]", f64::NAN);
    let mut ctx = Context::new(None);
    s.m.do_step(&mut s.v, s.t, 1.0, &mut ctx).unwrap();
    s.t += 1.0;
    assert!(ctx.warned());
    let msg = &ctx.messages()[0].1;
    assert!(msg.contains("chaser.f_ng[2]") && msg.contains("accelerometer sample ignored"), "{msg}");
    assert_eq!((v3(&s, "imu.f"), s.get("imu.t")), (f1, t1));
    assert!(s.bool("chaser.valid") && s.int("chaser.bad_inputs") == 0);
    step(&mut s, 1.0, &Vector3::zeros());
    assert_eq!((s.get("imu.t"), s.get("imu.dt")), (s.t, 1.0));
    for (name, x) in [("accel.vrw", -1.0), ("accel.vrw", f64::INFINITY), ("accel.bias[3]", f64::NAN)] {
        let m = Sim::init_error(|s| {
            s.set(name, x);
        });
        assert!(m.contains(name), "{name}: {m}");
    }
}
