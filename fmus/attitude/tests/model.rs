//! The attitude-sensor model through its variable table: raw star-tracker and telemetry noise against the set
//! σ (chi-square bounds), MEKF consistency (NEES over a Monte Carlo), bias convergence, noise-free tracking
//! against the analytic rotation, outages, bad input, reproducibility and state restore.

use cislunar_attitude_sensors::{AttitudeModel, ARCSEC, DEG_PER_HOUR};
use fmi2::{Context, FmuModel};
use nalgebra::{Matrix3, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

type Sim = fmi2::testing::Sim<AttitudeModel>;

/// Wilson–Hilferty χ²(k) quantile at the standard normal quantile z (relative error < 1e-4 for k ≥ 100).
fn chi2_quantile(k: f64, z: f64) -> f64 {
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + z * a.sqrt()).powi(3)
}

/// Two-sided 99.9 % bounds of χ²(k).
fn chi2_999(k: f64) -> (f64, f64) {
    (chi2_quantile(k, -3.2905), chi2_quantile(k, 3.2905))
}

fn unit(c: [f64; 4]) -> UnitQuaternion<f64> {
    cislunar::attitude::from_xyzw(&c.into())
}

/// Attitude-sensor readings on top of the shared [`fmi2::testing::Sim`].
trait Att {
    fn chaser(&mut self, q: &UnitQuaternion<f64>, w: &Vector3<f64>) -> &mut Self;
    fn target(&mut self, q: &UnitQuaternion<f64>, w: &Vector3<f64>) -> &mut Self;
    fn q(&self, name: &str) -> UnitQuaternion<f64>;
    fn v3(&self, name: &str) -> Vector3<f64>;
}

impl Att for Sim {
    fn chaser(&mut self, q: &UnitQuaternion<f64>, w: &Vector3<f64>) -> &mut Self {
        self.set_vec("chaser.q", q.as_ref().coords.as_slice());
        self.set_vec("chaser.w", w.as_slice())
    }
    fn target(&mut self, q: &UnitQuaternion<f64>, w: &Vector3<f64>) -> &mut Self {
        self.set_vec("target.q", q.as_ref().coords.as_slice());
        self.set_vec("target.w", w.as_slice())
    }
    fn q(&self, name: &str) -> UnitQuaternion<f64> {
        unit(self.get_vec(name))
    }
    fn v3(&self, name: &str) -> Vector3<f64> {
        Vector3::from(self.get_vec::<3>(name))
    }
}

/// A body turning at the constant body rate ω: q(t) = q₀ ⊗ exp(ω t) exactly (torque-free about a
/// principal axis, or any controlled constant-rate slew).
struct Turn {
    q0: UnitQuaternion<f64>,
    w: Vector3<f64>,
}

impl Turn {
    fn chaser() -> Self {
        // 1e-3 rad/s about a generic axis.
        Turn { q0: UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0), w: Vector3::new(2.0, -1.0, 2.0) * (1e-3 / 3.0) }
    }
    fn q(&self, t: f64) -> UnitQuaternion<f64> {
        self.q0 * UnitQuaternion::from_scaled_axis(self.w * t)
    }
}

/// The body-frame error rotation vector of `est` with respect to `truth`: `truth = est ⊗ exp(e)`.
fn error(est: &UnitQuaternion<f64>, truth: &UnitQuaternion<f64>) -> Vector3<f64> {
    (est.inverse() * truth).scaled_axis()
}

/// A model initialised on the turning chaser (target at rest) after `f` set parameters.
fn started(turn: &Turn, f: impl FnOnce(&mut Sim)) -> Sim {
    let mut s = Sim::default();
    f(&mut s);
    s.chaser(&turn.q(0.0), &turn.w);
    s.init().unwrap();
    s
}

/// One step of `h` with the chaser truth at the end of it.
fn step(s: &mut Sim, turn: &Turn, h: f64) {
    let t1 = s.t + h;
    s.chaser(&turn.q(t1), &turn.w);
    s.step(h).unwrap();
}

#[test]
fn table_passes_the_layer_checks() {
    fmi2::check_model::<AttitudeModel>().unwrap();
}

#[test]
fn checked_in_model_description_is_current() {
    fmi2::testing::check_model_description::<AttitudeModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/AttitudeSensors.xml"
    )));
}

#[test]
fn readme_interface_table_is_current() {
    fmi2::testing::check_interface_table::<AttitudeModel>(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/readme.md"
    )));
}

/// Raw star tracker (`st.q`): the error about the generic boresight (1, 2, −2)/3 has σ_about, the error across
/// it σ_cross per axis: Σ e_about²/σa² ~ χ²(N), Σ |e_across|²/σc² ~ χ²(2N), checked at 99.9 %; swapped or
/// mis-rotated axes would miss by a factor 36.
#[test]
fn star_tracker_noise_about_and_across_the_boresight_has_the_set_sigma() {
    let turn = Turn::chaser();
    let b = Vector3::new(1.0, 2.0, -2.0) / 3.0;
    let mut s = started(&turn, |s| {
        s.set_vec("st.boresight", (b * 3.0).as_slice());
    });
    let (sc, sa) = (5.0 * ARCSEC, 30.0 * ARCSEC);
    let n = 4000;
    let (mut about2, mut across2, mut about_sum) = (0.0, 0.0, 0.0);
    for _ in 0..n {
        step(&mut s, &turn, 1.0);
        assert!(s.bool("st.valid") && s.get("st.t") == s.t);
        let e = error(&turn.q(s.t), &s.q("st.q"));
        let a = e.dot(&b);
        about_sum += a;
        about2 += a * a;
        across2 += (e - b * a).norm_squared();
    }
    let (x_about, x_across) = (about2 / (sa * sa), across2 / (sc * sc));
    println!(
        "star tracker over {n} samples: rms about {:.2}\" (set 30\"), rms across per axis {:.3}\" (set 5\")",
        (about2 / n as f64).sqrt() / ARCSEC,
        (across2 / (2.0 * n as f64)).sqrt() / ARCSEC
    );
    let (lo, hi) = chi2_999(n as f64);
    assert!(x_about > lo && x_about < hi, "about: {x_about} outside [{lo}, {hi}]");
    let (lo, hi) = chi2_999(2.0 * n as f64);
    assert!(x_across > lo && x_across < hi, "across: {x_across} outside [{lo}, {hi}]");
    // Zero mean: 4 standard errors.
    assert!((about_sum / n as f64).abs() < 4.0 * sa / (n as f64).sqrt());
}

/// With every noise source off (star tracker σ 1e-12 rad, as the filter needs a positive one) and the bias known
/// to be zero, the estimate follows the analytic rotation q₀ ⊗ exp(ωt) on uneven steps, the rate equals ω,
/// and the telemetry equals the target truth.
#[test]
fn noise_free_sensors_reproduce_the_analytic_rotation() {
    let turn = Turn::chaser();
    let (qt, wt) = (UnitQuaternion::from_euler_angles(-0.4, 0.2, 0.9), Vector3::new(1e-4, 2e-4, -3e-4));
    let mut s = started(&turn, |s| {
        s.target(&qt, &wt);
        s.set("st.sigma_cross", 1e-12).set("st.sigma_about", 1e-12).set("gyro.arw", 0.0).set("gyro.rrw", 0.0);
        s.set("filter.sigma_bias0", 0.0);
        s.set_vec("gyro.bias0", &[0.0; 3]).set("tlm.sigma_q", 0.0).set("tlm.sigma_w", 0.0);
    });
    let mut worst: f64 = 0.0;
    for k in 0..900 {
        step(&mut s, &turn, [0.5, 1.0, 0.25][k % 3]);
        worst = worst.max(error(&s.q("chaser.q_est"), &turn.q(s.t)).norm());
        assert!((s.v3("chaser.w_est") - turn.w).amax() < 1e-12, "{}", s.v3("chaser.w_est") - turn.w);
        assert!(s.bool("chaser.valid"));
        assert_eq!(s.q("target.q_tlm"), qt);
        assert_eq!(s.v3("target.w_tlm"), wt);
    }
    println!("noise-free: worst attitude error {worst:.2e} rad over 562 s");
    assert!(worst < 1e-10, "{worst}");
}

/// NEES of the attitude estimate over a 25-run Monte Carlo (chaser turning at 1e-3 rad/s, default tactical
/// gyro and 5″/30″ tracker, true initial bias drawn from the filter's prior per run): at each second the
/// run-average NEES times 25 is χ²(75); it must lie inside the two-sided 95 % bounds for at least 90 % of the
/// 1800 s, and the all-time mean NEES must be 3 within 10 %. The attitude error stays at the arc-second level.
#[test]
fn mekf_attitude_error_is_consistent_with_its_covariance() {
    let turn = Turn::chaser();
    let (runs, steps) = (25usize, 1800usize);
    let mut draw = ChaCha8Rng::seed_from_u64(2026);
    let mut nees = vec![0.0; steps];
    let mut err2 = Vector3::zeros();
    let mut sig2 = Vector3::zeros();
    for run in 0..runs {
        let bias0: Vector3<f64> = Vector3::from_fn(|_, _| draw.sample::<f64, _>(StandardNormal) * 3.0 * DEG_PER_HOUR);
        let mut s = started(&turn, |s| {
            s.set_int("noise.stream", run as i32).set_vec("gyro.bias0", bias0.as_slice());
        });
        for (k, nees_k) in nees.iter_mut().enumerate() {
            step(&mut s, &turn, 1.0);
            let e = error(&s.q("chaser.q_est"), &turn.q(s.t));
            let p = s.m.covariance().unwrap();
            let pt: Matrix3<f64> = p.fixed_view::<3, 3>(0, 0).into_owned();
            *nees_k += (e.transpose() * pt.try_inverse().unwrap() * e)[0] / runs as f64;
            let sig = s.v3("sigma.theta");
            assert_eq!(sig, Vector3::from_fn(|i, _| pt[(i, i)].sqrt()));
            if k >= steps / 2 {
                err2 += e.component_mul(&e);
                sig2 += sig.component_mul(&sig);
            }
        }
    }
    let z975 = 1.959964;
    let dof = 3.0 * runs as f64;
    let (lo, hi) = (chi2_quantile(dof, -z975) / runs as f64, chi2_quantile(dof, z975) / runs as f64);
    let inside = nees.iter().filter(|&&x| x >= lo && x <= hi).count() as f64 / steps as f64;
    let mean = nees.iter().sum::<f64>() / steps as f64;
    let m = (runs * steps / 2) as f64;
    let rms = (err2 / m).map(|x| x.sqrt() / ARCSEC);
    let sig = (sig2 / m).map(|x| x.sqrt() / ARCSEC);
    println!(
        "MEKF NEES over {runs} runs x {steps} s: {:.1} % of the time inside [{lo:.3}, {hi:.3}], mean {mean:.3}; \
         second half rms error per axis {:.2} {:.2} {:.2} arcsec, rms sigma.theta {:.2} {:.2} {:.2} arcsec",
        100.0 * inside,
        rms[0],
        rms[1],
        rms[2],
        sig[0],
        sig[1],
        sig[2]
    );
    assert!(inside >= 0.9, "{inside}");
    assert!((mean - 3.0).abs() < 0.3, "{mean}");
    // Arc-second level, far below the 1 mrad (206″) the vision navigation and the docking need.
    assert!(rms.max() < 30.0, "{rms}");
}

/// Without bias drift (σ_u = 0) the bias estimate converges on the true initial bias within 3σ on every axis
/// after 3 h, and its σ falls below a tenth of the prior; with the default drift it follows the drifting true
/// bias within 3σ.
#[test]
fn gyro_bias_estimate_converges_on_the_true_bias() {
    let turn = Turn::chaser();
    for rrw in [0.0, DEG_PER_HOUR / 60.0] {
        let mut s = started(&turn, |s| {
            s.set("gyro.rrw", rrw);
        });
        let bias0 = Vector3::new(1.0, -1.0, 0.5) * DEG_PER_HOUR;
        assert_eq!(s.m.true_bias(), bias0);
        for _ in 0..10_800 {
            step(&mut s, &turn, 1.0);
        }
        let (est, sig) = (s.v3("gyro.bias_est"), s.v3("sigma.bias"));
        let truth = s.m.true_bias();
        if rrw == 0.0 {
            assert_eq!(truth, bias0);
        }
        let z = (est - truth).component_div(&sig);
        println!(
            "rrw {rrw:.2e}: bias est {:.4?} deg/h, true {:.4?} deg/h, sigma {:.4?} deg/h, |z| max {:.2}",
            (est / DEG_PER_HOUR).as_slice(),
            (truth / DEG_PER_HOUR).as_slice(),
            (sig / DEG_PER_HOUR).as_slice(),
            z.amax()
        );
        assert!(z.amax() < 3.0, "{z}");
        if rrw == 0.0 {
            assert!(sig.max() < 0.3 * DEG_PER_HOUR, "{sig}");
        }
    }
}

/// Raw gyro (`gyro.w`) without bias drift: the mean-rate error minus the constant bias has σ_v/√Δt per axis, for
/// 1 s and 4 s steps (χ²(3N) at 99.9 %; a rate noise that did not scale with the step would miss by a factor 4).
#[test]
fn gyro_rate_noise_scales_with_the_angle_random_walk() {
    let turn = Turn::chaser();
    let arw = 0.1 * DEG_PER_HOUR * 60.0;
    for h in [1.0, 4.0] {
        let mut s = started(&turn, |s| {
            s.set("gyro.rrw", 0.0).set_int("noise.stream", h as i32);
        });
        let bias = s.m.true_bias();
        let n = 3000;
        let mut x = 0.0;
        for _ in 0..n {
            step(&mut s, &turn, h);
            x += (s.v3("gyro.w") - turn.w - bias).norm_squared() / (arw * arw / h);
        }
        let (lo, hi) = chi2_999(3.0 * n as f64);
        println!("gyro, {h} s steps: chi2/dof {:.4}", x / (3.0 * n as f64));
        assert!(x > lo && x < hi, "{h} s: {x} outside [{lo}, {hi}]");
    }
}

/// At `st.rate` = 0.25 Hz with 1 s steps the tracker samples every fourth step (tag `st.t`); in between the
/// filter only propagates, so σ grows for three steps and falls at each sample.
#[test]
fn star_tracker_samples_at_its_rate() {
    let turn = Turn::chaser();
    let mut s = started(&turn, |s| {
        s.set("st.rate", 0.25);
    });
    let mut last = s.v3("sigma.theta").norm();
    for k in 1..=40 {
        step(&mut s, &turn, 1.0);
        let sig = s.v3("sigma.theta").norm();
        if k % 4 == 0 {
            assert_eq!(s.get("st.t"), s.t);
            assert!(sig < last, "update at {k} s");
        } else {
            assert_eq!(s.get("st.t"), (k / 4 * 4) as f64);
            assert!(sig > last, "propagation at {k} s");
        }
        last = sig;
    }
}

/// Target telemetry: attitude error per target axis with σ_q, rate error with σ_w (χ²(3N) at 99.9 %), frames
/// at the telemetry rate with their time tags, values held in between.
#[test]
fn target_telemetry_has_the_set_noise_and_rate() {
    let turn = Turn::chaser();
    let (sq, sw) = (10.0 * ARCSEC, 3e-5);
    let mut s = started(&turn, |s| {
        s.set("tlm.rate", 0.5);
        s.set("tlm.sigma_q", sq);
        s.set("tlm.sigma_w", sw);
    });
    let tt = Turn { q0: UnitQuaternion::from_euler_angles(1.0, 0.2, -0.7), w: Vector3::new(1e-4, -3e-4, 2e-4) };
    let (mut xq, mut xw, mut frames) = (0.0, 0.0, 0usize);
    let mut prev = s.q("target.q_tlm");
    for k in 1..=4000 {
        s.target(&tt.q(k as f64), &tt.w);
        step(&mut s, &turn, 1.0);
        let q = s.q("target.q_tlm");
        assert!(s.bool("target.valid"));
        if k % 2 == 0 {
            assert_eq!(s.get("tlm.t"), s.t);
            xq += error(&tt.q(s.t), &q).norm_squared() / (sq * sq);
            xw += (s.v3("target.w_tlm") - tt.w).norm_squared() / (sw * sw);
            frames += 1;
        } else {
            assert_eq!((s.get("tlm.t"), q), (s.t - 1.0, prev), "held between frames");
        }
        prev = q;
    }
    let (lo, hi) = chi2_999(3.0 * frames as f64);
    println!(
        "telemetry over {frames} frames: chi2/dof attitude {:.4}, rate {:.4}",
        xq / (3.0 * frames as f64),
        xw / (3.0 * frames as f64)
    );
    assert!(xq > lo && xq < hi, "attitude {xq} outside [{lo}, {hi}]");
    assert!(xw > lo && xw < hi, "rate {xw} outside [{lo}, {hi}]");
}

/// Above `st.max_rate` the tracker gives no solution: the filter runs on the gyro alone, σ grows every step
/// (by the angle random walk and the bias uncertainty) until `chaser.valid` drops at `filter.max_sigma` (1 mrad); back
/// below the limit the first sample restores it.
#[test]
fn star_tracker_outage_grows_the_covariance_until_invalid() {
    let slow = Turn::chaser();
    let mut s = started(&slow, |_| {});
    for _ in 0..600 {
        step(&mut s, &slow, 1.0);
    }
    assert!(s.bool("chaser.valid"));
    let fast = Turn { q0: slow.q(600.0), w: slow.w * 50.0 }; // 0.05 rad/s > 0.035
    let t_switch = s.t;
    let mut last = s.v3("sigma.theta").max();
    let mut dropped = None;
    for _ in 0..2000 {
        let t1 = s.t + 1.0 - t_switch;
        s.chaser(&fast.q(t1), &fast.w);
        s.step(1.0).unwrap();
        assert!(!s.bool("st.valid"));
        let sig = s.v3("sigma.theta").max();
        assert!(sig > last, "sigma must grow during the outage");
        last = sig;
        if dropped.is_none() && !s.bool("chaser.valid") {
            dropped = Some(s.t - t_switch);
            assert!(sig > 1e-3);
        }
        if dropped.is_none() {
            assert!(sig <= 1e-3);
        }
        // The gyro-only estimate still tracks the truth within its own 4σ.
        let e = error(&s.q("chaser.q_est"), &fast.q(t1));
        assert!(e.norm() < 4.0 * s.v3("sigma.theta").norm(), "{e} vs {}", s.v3("sigma.theta"));
    }
    let dropped = dropped.expect("chaser.valid dropped during the outage");
    println!("outage: chaser.valid dropped {dropped} s after the tracker stopped, sigma after 2000 s {last:.2e} rad");
    let back = Turn { q0: fast.q(s.t - t_switch), w: slow.w };
    let t_back = s.t;
    s.chaser(&back.q(1.0), &back.w);
    s.step(1.0).unwrap();
    assert!(s.bool("st.valid") && s.bool("chaser.valid"));
    assert!(error(&s.q("chaser.q_est"), &back.q(s.t - t_back)).norm() < 1e-4);
}

/// Non-finite and non-unit inputs: flagged, counted, logged with the variable named, never a NaN output; the
/// estimate is predicted on the held rate meanwhile and the filter resumes on the next good sample.
#[test]
fn bad_inputs_are_flagged_counted_and_logged_never_nan() {
    let turn = Turn::chaser();
    let mut s = started(&turn, |_| {});
    for _ in 0..100 {
        step(&mut s, &turn, 1.0);
    }
    let finite_outputs = |s: &Sim| {
        s.vars.iter().enumerate().all(|(i, var)| {
            var.causality != fmi2::Causality::Output
                || s.v.get(fmi2::ValueRef(i as u32)).is_none_or(|x| match x {
                    fmi2::Value::Real(r) => r.is_finite(),
                    _ => true,
                })
        })
    };
    let sig0 = s.v3("sigma.theta").max();
    let bad: [(&str, f64, &str); 3] = [
        ("chaser.q[2]", f64::NAN, "chaser.q[2]"),
        ("chaser.q[4]", 2.0, "chaser.q = ["),
        ("chaser.w[3]", f64::INFINITY, "chaser.w[3]"),
    ];
    for (k, (name, x, needle)) in bad.iter().enumerate() {
        let t1 = s.t + 1.0;
        s.chaser(&turn.q(t1), &turn.w);
        s.set(name, *x);
        let mut ctx = Context::new(None);
        s.m.do_step(&mut s.v, s.t, 1.0, &mut ctx).unwrap();
        s.t = t1;
        assert!(ctx.warned());
        let msg = &ctx.messages()[0].1;
        assert!(msg.contains(needle) && msg.contains("ignored"), "{msg}");
        assert_eq!(s.int("chaser.bad_inputs"), k as i32 + 1);
        assert!(!s.bool("chaser.valid") && !s.bool("st.valid"));
        assert!(finite_outputs(&s));
        assert!(s.v3("sigma.theta").max() > sig0, "predicted sigma grows");
        let e = error(&s.q("chaser.q_est"), &turn.q(t1)).norm();
        let bound = 4.0 * s.v3("sigma.theta").norm();
        assert!(e < bound, "{name}: predicted on the held rate, error {e} vs 4 sigma {bound}");
    }
    step(&mut s, &turn, 1.0);
    assert!(s.bool("chaser.valid") && s.bool("st.valid"));
    assert_eq!(s.int("chaser.bad_inputs"), 3);
    assert!(error(&s.q("chaser.q_est"), &turn.q(s.t)).norm() < 1e-4);
    // The target telemetry: a NaN rate invalidates the frame, counted, previous values held.
    let held = s.q("target.q_tlm");
    s.set("target.w[1]", f64::NAN);
    step(&mut s, &turn, 1.0);
    assert!(!s.bool("target.valid") && s.int("target.bad_inputs") == 1 && s.bool("chaser.valid"));
    assert_eq!(s.q("target.q_tlm"), held);
    assert!(finite_outputs(&s));
    s.set("target.w[1]", 0.0);
    step(&mut s, &turn, 1.0);
    assert!(s.bool("target.valid"));
    // A bad chaser input at initialisation: no estimate, finite outputs, σ = π, not valid.
    let mut s = Sim::default();
    s.set("chaser.q[1]", f64::NAN);
    s.init().unwrap();
    assert!(!s.bool("chaser.valid") && s.int("chaser.bad_inputs") == 1 && finite_outputs(&s));
    assert_eq!(s.v3("sigma.theta"), Vector3::repeat(std::f64::consts::PI));
    s.set("chaser.q[1]", 0.0);
    s.step(1.0).unwrap();
    assert!(s.bool("chaser.valid"));
}

#[test]
fn bad_parameters_are_rejected_with_the_variable_named() {
    for (name, x) in [
        ("st.sigma_cross", 0.0),
        ("st.sigma_about", f64::NAN),
        ("st.rate", 0.0),
        ("st.max_rate", -1.0),
        ("gyro.arw", -1e-6),
        ("gyro.rrw", f64::INFINITY),
        ("filter.sigma_bias0", -1.0),
        ("filter.max_sigma", 0.0),
        ("tlm.rate", -1.0),
        ("tlm.sigma_q", -1.0),
        ("tlm.sigma_w", f64::NAN),
        ("gyro.bias0[2]", f64::NAN),
    ] {
        let m = Sim::init_error(|s| {
            s.set(name, x);
        });
        assert!(m.contains(name), "{name}: {m}");
    }
    assert!(Sim::init_error(|s| {
        s.set_vec("st.boresight", &[0.0; 3]);
    })
    .contains("st.boresight"));
    assert!(Sim::init_error(|s| {
        s.set_int("noise.stream", -1);
    })
    .contains("noise.stream"));
}

/// Same parameters and seed: bit-identical; another stream: different noise.
#[test]
fn noise_is_seeded() {
    let turn = Turn::chaser();
    let run = |stream: i32| {
        let mut s = started(&turn, |s| {
            s.set_int("noise.stream", stream);
        });
        let mut out = Vec::new();
        for _ in 0..50 {
            step(&mut s, &turn, 1.0);
            out.extend(s.get_vec::<4>("chaser.q_est").map(f64::to_bits));
            out.extend(s.get_vec::<3>("target.w_tlm").map(f64::to_bits));
        }
        out
    };
    assert_eq!(run(0), run(0));
    assert_ne!(run(0), run(1));
}

#[test]
fn restored_state_replays_bit_identically() {
    let turn = Turn::chaser();
    let mut s = started(&turn, |_| {});
    for _ in 0..3 {
        step(&mut s, &turn, 1.0);
    }
    let bytes = postcard::to_allocvec(&s.m).unwrap();
    let mut copy = s.clone();
    copy.m = postcard::from_bytes(&bytes).unwrap();
    let names = ["chaser.q_est", "chaser.w_est", "sigma.theta", "gyro.bias_est", "target.q_tlm", "target.w_tlm"];
    for _ in 0..20 {
        step(&mut s, &turn, 1.0);
        step(&mut copy, &turn, 1.0);
        for n in names {
            let (a, b) = (s.get_vec::<3>(n), copy.get_vec::<3>(n));
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{n}");
        }
        assert_eq!(s.get("chaser.q_est[4]").to_bits(), copy.get("chaser.q_est[4]").to_bits());
    }
}

/// Regression against the committed reference result (fmus/attitude/reference.csv): 20 s of the turning
/// chaser and a turning target, default parameters and seeds. Regenerate deliberately with
/// `CISLUNAR_UPDATE_REFERENCE=1`.
#[test]
fn reference_result_regression() {
    let turn = Turn::chaser();
    let tt = Turn { q0: UnitQuaternion::from_euler_angles(1.0, 0.2, -0.7), w: Vector3::new(1e-4, -3e-4, 2e-4) };
    let mut s = started(&turn, |_| {});
    let cols: [(&str, usize); 5] =
        [("chaser.q_est", 4), ("chaser.w_est", 3), ("sigma.theta", 3), ("target.q_tlm", 4), ("target.w_tlm", 3)];
    let mut header = vec!["time".to_string()];
    for (n, k) in cols {
        header.extend((1..=k).map(|i| format!("{n}[{i}]")));
    }
    let mut rows = Vec::new();
    for k in 1..=20 {
        s.target(&tt.q(k as f64), &tt.w);
        step(&mut s, &turn, 1.0);
        let mut row = vec![s.t];
        for h in &header[1..] {
            row.push(s.get(h));
        }
        rows.push(row);
    }
    // 1e-12: far below every noise level here (≥ 1e-6 in rad or rad/s), above floating-point noise.
    fmi2::testing::check_reference(
        std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/reference.csv")),
        &header,
        &rows,
        |_, _| 1e-12,
    );
}
