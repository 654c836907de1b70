//! Burn execution errors of the chaser impulses through the FMU interface (`exec.*`, readme §Burn execution
//! errors); the error statistics themselves are tested on the model in src/execution.rs.

use cislunar_dynamics::execution::Execution;
use cislunar_dynamics::DynamicsModel;
use fmi2::{Context, FmuModel};
use nalgebra::Vector3;

type Sim = fmi2::testing::Sim<DynamicsModel>;

fn bits(v: Vector3<f64>) -> [u64; 3] {
    [v[0], v[1], v[2]].map(f64::to_bits)
}

/// The commanded impulse k of the tests (varied directions and sizes, m/s).
fn commanded(k: i32) -> Vector3<f64> {
    let a = f64::from(k);
    Vector3::new(0.05 * (0.9 * a).cos(), -0.03 + 0.01 * a.sin(), 0.02 * (1.7 * a).sin())
}

/// One impulse per `every` steps of 10 s, counter k, for `steps` steps.
fn fly(s: &mut Sim, first: i32, steps: i32, every: i32) {
    for n in first..first + steps {
        if n % every == 0 {
            let k = n / every + 1;
            s.set_vec("chaser.u.dv", commanded(k).as_slice()).set_int("chaser.u.dv_count", k);
        }
        s.step(10.0).unwrap();
    }
}

/// Every Real and Integer output, bit for bit.
fn outputs(s: &Sim) -> Vec<(String, u64)> {
    s.vars
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output)
        .map(|v| {
            let bits = match v.ty {
                fmi2::VarType::Integer => s.int(&v.name) as u64,
                _ => s.get(&v.name).to_bits(),
            };
            (v.name.clone(), bits)
        })
        .collect()
}

/// The FMU applies exactly the draws of [`Execution`] with `seed_from_u64(exec.seed)`, `set_stream(exec.stream)`,
/// impulse by impulse: `chaser.dv_applied` is the model's output for each commanded impulse, `chaser.burns` counts
/// them, `chaser.dv_total` sums the applied magnitudes, and the velocity jump is the applied impulse.
#[test]
fn applied_impulses_are_the_seeded_draws_of_the_model() {
    let (mag, point, seed, stream) = (0.005, 0.01, 3, 4);
    let mut s = Sim::default();
    s.set("exec.sigma_mag", mag).set("exec.sigma_point", point);
    s.set_int("exec.seed", seed).set_int("exec.stream", stream);
    s.init().unwrap();
    let mut reference = Execution::new(mag, point, seed as u64, stream as u64);
    let mut total = 0.0;
    for k in 1..=25 {
        let mut twin = s.clone();
        s.set_vec("chaser.u.dv", commanded(k).as_slice()).set_int("chaser.u.dv_count", k);
        s.step(10.0).unwrap();
        twin.step(10.0).unwrap();
        let applied = reference.apply(&commanded(k));
        total += applied.norm();
        assert_eq!(s.get_vec::<3>("chaser.dv_applied").map(f64::to_bits), bits(applied));
        assert_eq!(s.int("chaser.burns"), k);
        assert!((s.get("chaser.dv_total") - total).abs() < 1e-15, "impulse {k}");
        // Over 10 s the two trajectories' gravity difference is ~n² Δx ≈ 1e-12 m/s (model.rs latch test).
        let jump = Vector3::from(s.get_vec::<3>("rel.xdot")) - Vector3::from(twin.get_vec::<3>("rel.xdot"));
        assert!((jump - applied).amax() < 1e-9, "impulse {k}: {jump} vs {applied}");
        assert!(applied != commanded(k), "σ > 0 perturbs impulse {k}");
    }
}

/// σ = 0 is the plant without execution errors: each applied impulse is the commanded one bit for bit, and the
/// whole run equals a run whose errors are drawn from another seed (the draws are then never used).
#[test]
fn zero_sigma_applies_the_commanded_impulses_exactly() {
    let run = |seed: i32| {
        let mut s = Sim::default();
        s.set("exec.sigma_mag", 0.0).set("exec.sigma_point", 0.0).set_int("exec.seed", seed);
        s.init().unwrap();
        let mut applied = vec![];
        for n in 0..12 {
            if n % 3 == 0 {
                let k = n / 3 + 1;
                s.set_vec("chaser.u.dv", commanded(k).as_slice()).set_int("chaser.u.dv_count", k);
            }
            s.step(10.0).unwrap();
            applied.push(s.get_vec::<3>("chaser.dv_applied").map(f64::to_bits));
        }
        (outputs(&s), applied)
    };
    let (a, applied) = run(1);
    assert_eq!(a, run(99).0);
    for k in 1..=4 {
        assert_eq!(applied[3 * (k as usize - 1)], bits(commanded(k)), "impulse {k}");
    }
}

/// The default magnitude error is the paper's 0.5 % (§5.1.1) and perturbs the impulse; the pointing error is off.
#[test]
fn default_errors_are_the_papers_magnitude_error_only() {
    let mut s = Sim::default();
    s.init().unwrap();
    assert_eq!(s.get("exec.sigma_mag"), 0.005);
    let dv = commanded(1);
    s.set_vec("chaser.u.dv", dv.as_slice()).set_int("chaser.u.dv_count", 1);
    s.step(10.0).unwrap();
    let applied = Vector3::from(s.get_vec::<3>("chaser.dv_applied"));
    assert!(applied.cross(&dv).norm() < 1e-15 * applied.norm() * dv.norm(), "no pointing error by default");
    let ratio = applied.norm() / dv.norm();
    assert!(ratio != 1.0 && (ratio - 1.0).abs() < 5.0 * 0.005, "|Δv| ratio {ratio}");
}

/// FMU state serialised mid-run (fmi2SerializeFMUstate: the model's serde form) and restored into a fresh
/// instance continues bit-identically: the generator's position is part of the state, so the following impulses
/// draw the same errors. The target's attitude control is on, so its state is covered too.
#[test]
fn restored_state_replays_the_draws_bit_identically() {
    let mut s = Sim::default();
    s.set("exec.sigma_point", 0.01).set_int("exec.stream", 2).set_int("target.acs.mode", 1);
    s.set_int("target.att_init", 1);
    s.init().unwrap();
    fly(&mut s, 0, 7, 2);
    let bytes = postcard::to_allocvec(&s.m).unwrap();
    let mut copy = Sim { v: s.v.clone(), t: s.t, m: postcard::from_bytes(&bytes).unwrap(), ..Sim::default() };
    copy.m.restored(&copy.v, &mut Context::new(None)).unwrap();
    fly(&mut s, 7, 12, 2);
    fly(&mut copy, 7, 12, 2);
    assert_eq!(s.int("chaser.burns"), 10);
    assert_eq!(outputs(&s), outputs(&copy));
}

#[test]
fn bad_execution_parameters_are_rejected_with_the_variable_named() {
    for (name, x) in [
        ("exec.sigma_mag", -0.01),
        ("exec.sigma_mag", f64::NAN),
        ("exec.sigma_mag", 1.5),
        ("exec.sigma_point", -1e-3),
        ("exec.sigma_point", f64::NAN),
        ("exec.sigma_point", 2.0),
    ] {
        let m = Sim::init_error(|s| {
            s.set(name, x);
        });
        assert!(m.contains(name), "{name} = {x}: {m}");
    }
    for name in ["exec.seed", "exec.stream"] {
        let m = Sim::init_error(|s| {
            s.set_int(name, -1);
        });
        assert!(m.contains(name), "{name}: {m}");
    }
}

/// A counter change with a zero `u.dv` (a burn missed upstream) applies nothing and is not counted as a burn,
/// but it takes its draws: the next impulse gets the errors of the third counter change.
#[test]
fn zero_impulse_is_not_a_burn_but_keeps_the_draws_aligned() {
    let mut s = Sim::default();
    s.set("exec.sigma_point", 0.01);
    s.init().unwrap();
    let mut reference = Execution::new(0.005, 0.01, 1, 0);
    let mut total = 0.0;
    for (k, dv, burns) in [(1, commanded(1), 1), (2, Vector3::zeros(), 1), (3, commanded(3), 2)] {
        s.set_vec("chaser.u.dv", dv.as_slice()).set_int("chaser.u.dv_count", k);
        s.step(10.0).unwrap();
        let applied = reference.apply(&dv);
        total += applied.norm();
        assert_eq!(s.int("chaser.burns"), burns, "counter {k}");
        assert!((s.get("chaser.dv_total") - total).abs() < 1e-15, "counter {k}");
        if k != 2 {
            assert_eq!(s.get_vec::<3>("chaser.dv_applied").map(f64::to_bits), bits(applied), "counter {k}");
        }
    }
}
