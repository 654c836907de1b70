//! Issue 5 acceptance 6: one cold NLP solve of the closing phase (target ≤ 1 s on one core) and one warm replan
//! (target ≤ 200 ms), from the default scenario. Issue 10 item 6: the cold closing solve that acquires the docking
//! attitude from the mission's close-range attitude (60° about (1, 1, 1)/√3), with the scalar and the vector
//! attitude end constraint (fmus/guidance/readme.md §Attitude acquisition). The solver figures (iterations,
//! propagations, defects) are printed once before the timing.

use cislunar::plant::{idx, State};
use cislunar_rendezvous::guidance::{shift, Config, Phase};
use cislunar_rendezvous::nlp::{self, AttitudeForm, Solution, SolveOptions};
use cislunar_rendezvous::{scenario, shooting};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Unit, UnitQuaternion, Vector3};

fn report(what: &str, s: &Solution) {
    eprintln!(
        "{what}: converged {} feasible {} ({} ({:?} attitude constraint)), {} iterations, {} propagations, {} attempts, ΔV {:.4} m/s; defects |x| {:.2e} m, |ẋ| {:.2e} m/s, H {:.2e}, |δω| {:.2e} rad/s",
        s.converged, s.feasible, s.status, s.form, s.iterations, s.propagations, s.starts, s.dv, s.defects.pos, s.defects.vel, s.defects.att, s.defects.rate
    );
}

fn bench(c: &mut Criterion) {
    let plant = scenario::default_plant();
    let cfg = Config::default();
    let mut opts = SolveOptions { starts: cfg.starts, seed: cfg.seed, ..SolveOptions::default() };
    opts.sqp.verbose = std::env::var("SQP_VERBOSE").is_ok();
    let mut g = c.benchmark_group("guidance");
    g.sample_size(10);
    for tilt_deg in [1.0_f64, 5.0] {
        let t = tilt_deg.to_radians();
        let s0 = scenario::state(
            &plant,
            Vector3::new(-1000.0, 0.0, 0.0),
            Vector3::zeros(),
            UnitQuaternion::from_euler_angles(t, -t, t),
        );
        let prob = cfg.phase_problem(Phase::Closing, 0.0, &s0, 3600.0);
        report(
            &format!("closing cold, attitude error {tilt_deg}° per axis"),
            &nlp::solve(&plant, &prob, None, &opts).unwrap(),
        );
        g.bench_function(format!("closing cold solve (tilt {tilt_deg} deg)"), |b| {
            b.iter(|| nlp::solve(&plant, &prob, None, &opts).unwrap())
        });
    }
    let close_range =
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0, 1.0, 1.0)), 60f64.to_radians());
    let s0 = scenario::state(&plant, Vector3::new(-1000.0, 0.0, 0.0), Vector3::zeros(), close_range);
    for form in [AttitudeForm::Vector, AttitudeForm::Scalar] {
        let mut prob = cfg.phase_problem(Phase::Closing, 0.0, &s0, 3600.0);
        prob.terminal.form = form;
        report(
            &format!("closing cold, 60° acquisition, {form:?} form"),
            &nlp::solve(&plant, &prob, None, &opts).unwrap(),
        );
        g.bench_function(format!("closing cold solve (60 deg acquisition, {form:?})"), |b| {
            b.iter(|| nlp::solve(&plant, &prob, None, &opts).unwrap())
        });
    }
    // Warm replan 600 s into the closing: the state reached by the cold plan with a 5 mm/s velocity error.
    let s0 = scenario::state(
        &plant,
        Vector3::new(-1000.0, 0.0, 0.0),
        Vector3::zeros(),
        UnitQuaternion::from_euler_angles(0.0175, -0.0175, 0.0175),
    );
    let prob = cfg.phase_problem(Phase::Closing, 0.0, &s0, 3600.0);
    let cold = nlp::solve(&plant, &prob, None, &opts).unwrap();
    let shot =
        shooting::propagate(&plant, &cfg.par, &cold.p, 0.0, &s0, &[600.0 / 3600.0], &nlp::shot_tolerances()).unwrap();
    let mut s1: State = shot.samples[0].1;
    s1[idx::XDOT] += 0.005;
    let warm = shift(&cfg.par, &cold.p, 600.0 / 3600.0, 3000.0);
    let replan = cfg.phase_problem(Phase::Closing, 600.0, &s1, 3000.0);
    report("closing warm replan at 600 s", &nlp::solve(&plant, &replan, Some(&warm), &opts).unwrap());
    g.bench_function("closing warm replan", |b| b.iter(|| nlp::solve(&plant, &replan, Some(&warm), &opts).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
