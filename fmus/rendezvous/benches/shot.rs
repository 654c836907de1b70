//! Cost of one controlled 1 h shot with sensitivities (`shooting::propagate`, 40 parameters, three dense-output
//! samples): wall time per shot, and the right-hand-side evaluations of each (printed once before the timing),
//! at the guidance NLP's tolerances ([`shot_tolerances`]), at 10× tighter ones and at tight ones. The scenario
//! (tests/common/shot_scenario.rs, shared with tests/shooting.rs): a Gateway-like target on the 9:2 NRHO and a
//! 10 t chaser ~200 m away, both slowly tumbling, all perturbations on.

use cislunar::plant::{tolerances, Switches};
use cislunar_rendezvous::control::Parametrisation;
use cislunar_rendezvous::nlp::shot_tolerances;
use cislunar_rendezvous::shooting::propagate;
use criterion::{criterion_group, criterion_main, Criterion};
#[path = "../tests/common/shot_scenario.rs"]
mod shot_scenario;

use shot_scenario::{plant, sample_p, start};

fn bench(c: &mut Criterion) {
    let pl = plant(Switches::default());
    let par = Parametrisation::default();
    let p = sample_p(&par);
    let s0 = start(&pl);
    let samples = [0.25, 0.5, 0.75];
    let mut g = c.benchmark_group("shooting");
    g.sample_size(10);
    for (name, tol) in [
        ("nlp::shot_tolerances (rtol 1e-10; 1e-4 m, 1e-9 m/s)", shot_tolerances()),
        ("rtol 1e-11; 1e-5 m, 1e-8 m/s", tolerances(1e-11, [1e-5, 1e-8, 1e-12, 1e-13])),
        ("tight, rtol 1e-13; 1e-7 m, 1e-10 m/s", tolerances(1e-13, [1e-7, 1e-10, 1e-14, 1e-15])),
    ] {
        let shot = propagate(&pl, &par, &p, 0.0, &s0, &samples, &tol).expect("shot");
        eprintln!("1 h shot with {} parameters, {name}: {} rhs evaluations", par.n(), shot.rhs_evals);
        g.bench_function(format!("1 h shot, {name}"), |b| {
            b.iter(|| propagate(&pl, &par, &p, 0.0, &s0, &samples, &tol).expect("shot"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
