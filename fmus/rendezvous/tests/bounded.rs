//! Every guidance solve is bounded (issue 12 item 2, docs/guidance_bounds.md): the RendezvousGuidance hangs the
//! FMI fuzzer found (docs/fmi.md §Fuzzing and soak) and the slow solve of issue 12 return within the step
//! bounds, with a plan or a typed error naming the bound. The counts asserted are the integrator's own.

mod common;

use cislunar::integrate::IntegrationError;
use cislunar::plant::{idx, Plant, State};
use cislunar_rendezvous::guidance::{estimated_state, Config, Phase};
use cislunar_rendezvous::nlp::{self, SolveOptions, MAX_SOLVE_STEPS};
use cislunar_rendezvous::shooting::{self, MAX_SHOT_STEPS};
use cislunar_rendezvous::sqp::Status;
use cislunar_rendezvous::GuidanceError;
use nalgebra::{UnitQuaternion, Vector3, Vector4};

/// The 26-state RendezvousGuidance plans from at its `fmi2ExitInitializationMode` with its default inputs
/// (target at (0, 0, −70 000 km) at rest, radiometric chaser 200 m below it at rest, body axes MCI) but the
/// chaser attitude `q_c` (unnormalised, scalar-last, as set on `chaser.q`) and rate `w_c` (`chaser.w`).
fn fmu_default_state(q_c: Vector4<f64>, w_c: Vector3<f64>) -> State {
    let mut target = [0.0; 13];
    target[2] = -7e7;
    target[9] = 1.0;
    // With the target at the identity attitude and at rest, δq = q_C and δω = ω_C (the FMU's radiometric_state).
    let dq = cislunar::attitude::to_xyzw(&cislunar::attitude::from_xyzw(&q_c));
    estimated_state(&target, &Vector3::new(0.0, 0.0, -200.0), &Vector3::zeros(), &dq, &w_c)
}

/// The FMU's options for `cfg` (as `Guidance` builds them).
fn options(cfg: &Config) -> SolveOptions {
    let mut o = SolveOptions { starts: cfg.starts, seed: cfg.seed, ..SolveOptions::default() };
    o.sqp.max_iter = cfg.max_iter;
    o
}

/// Solves the closing (the first phase of the default sequence) from `s0` over `tof` and checks the bounds:
/// either a plan whose step count is within the budget (feasible, or ended by the budget with its typed status),
/// or the typed budget error. Returns the steps taken.
fn closing_is_bounded(p: &Plant, s0: &State, tof: f64) -> usize {
    let cfg = Config::default();
    let prob = cfg.phase_problem(Phase::Closing, 0.0, s0, tof);
    let opts = options(&cfg);
    match nlp::solve(p, &prob, None, &opts) {
        Ok(sol) => {
            eprintln!(
                "status {} feasible {} iterations {} propagations {} starts {} steps {}",
                sol.status, sol.feasible, sol.iterations, sol.propagations, sol.starts, sol.steps
            );
            assert!(sol.steps <= MAX_SOLVE_STEPS + MAX_SHOT_STEPS, "{} steps", sol.steps);
            assert!(sol.p.iter().all(|v| v.is_finite()), "{:?}", sol.p);
            let (a, alpha) = nlp::command(&prob.par, &sol, 0.0);
            assert!(a.iter().chain(alpha.iter()).all(|v| v.is_finite()));
            if !sol.feasible {
                // Not a plan: either the budget stopped the solve (said so by the status) or every attempt
                // ended within the budget by its own test.
                let spent = sol.steps >= opts.max_steps;
                assert_eq!(matches!(sol.status, Status::Exhausted(GuidanceError::StepBudget { .. })), spent, "{sol:?}");
            }
            sol.steps
        }
        Err(e @ GuidanceError::StepBudget { steps, budget }) => {
            eprintln!("{e}");
            assert_eq!(budget, MAX_SOLVE_STEPS);
            assert!((budget..=budget + MAX_SHOT_STEPS).contains(&steps), "{e}");
            steps
        }
        Err(e) => panic!("neither a plan nor the step-budget error: {e}"),
    }
}

/// Fuzzer reproducer seed 1812 case 266: `chaser.w[3]` = −2.1486 rad/s. Each 1 h shot of the tumbling chaser
/// takes ~10 000 steps, so the unbounded solve (up to 5 attempts × 500 shots) ran for about an hour.
#[test]
fn fuzzer_tumbling_chaser_solve_stops_at_its_step_budget() {
    let p = common::plant();
    let s0 = fmu_default_state(Vector4::new(0.0, 0.0, 0.0, 1.0), Vector3::new(0.0, 0.0, -2.148608098059581));
    let steps = closing_is_bounded(&p, &s0, 3600.0);
    // Spinning 1 200 turns in an hour cannot be planned in the budget: the budget, not convergence, ended it.
    assert!(steps >= MAX_SOLVE_STEPS, "{steps} steps");
}

/// Fuzzer reproducer `chaser.q` = (0, 2.43, 0, 1) (a 135° attitude error about y): the SQP's full steps spin the
/// chaser up, and their shots grew from ~4 000 to > 110 000 steps, iteration after iteration.
#[test]
fn fuzzer_large_attitude_error_solve_returns_within_the_step_bounds() {
    let p = common::plant();
    let s0 = fmu_default_state(Vector4::new(0.0, 2.43, 0.0, 1.0), Vector3::zeros());
    closing_is_bounded(&p, &s0, 3600.0);
}

/// Issue 12: a closing from HP2 with an initial chaser rate of 1e-3 rad/s about each body axis (inside the P0
/// σ_ω of 5.5e-3 rad/s) ends within the bounds with a plan or the typed error.
#[test]
fn closing_from_a_1e_3_rad_s_chaser_rate_ends_within_the_step_bounds() {
    let p = common::plant();
    let tilt = UnitQuaternion::from_euler_angles(0.05, -0.03, 0.08);
    let mut s0 = common::state(&p, Vector3::new(-1000.0, 0.0, 0.0), Vector3::zeros(), tilt);
    s0.fixed_rows_mut::<3>(idx::W_C).copy_from(&Vector3::new(1e-3, 1e-3, 1e-3));
    closing_is_bounded(&p, &s0, 3600.0);
}

/// The shot's step count is the integrator's: capped one step short of what the shot takes it fails with
/// `TooManySteps` at that cap, and capped at exactly that count it gives the unbounded shot bit for bit.
#[test]
fn shot_step_limit_is_exact() {
    let p = common::plant();
    let cfg = Config::default();
    let s0 = fmu_default_state(Vector4::new(0.0, 0.0, 0.0, 1.0), Vector3::new(0.0, 0.0, -0.05));
    let prob = cfg.phase_problem(Phase::Closing, 0.0, &s0, 3600.0);
    let mut par_p = vec![0.0; prob.par.n()];
    par_p[prob.par.tau_index()..prob.par.tau_index() + 3].fill(std::f64::consts::PI);
    par_p[prob.par.tf_index()] = 3600.0;
    let tol = nlp::shot_tolerances();
    let free = shooting::propagate(&p, &prob.par, &par_p, 0.0, &s0, &[0.5], &tol).unwrap();
    assert!(free.steps > 10, "{} steps", free.steps);
    let exact = shooting::propagate_within(&p, &prob.par, &par_p, 0.0, &s0, &[0.5], &tol, free.steps).unwrap();
    assert_eq!((exact.s_f, exact.steps), (free.s_f, free.steps));
    let short = shooting::propagate_within(&p, &prob.par, &par_p, 0.0, &s0, &[0.5], &tol, free.steps - 1);
    match short {
        Err(GuidanceError::Propagation(IntegrationError::TooManySteps { max, t })) => {
            assert_eq!(max, free.steps - 1);
            assert!(t > 0.0 && t < 3600.0, "stopped at t = {t} s");
        }
        other => panic!("expected TooManySteps, got {other:?}"),
    }
}
