//! Controlled FER4BP 6-DOF shooting (eqs. 15–16): sensitivities against central differences of the shot itself,
//! the uncontrolled limit against the plant, and a constant-thrust sanity check.

use cislunar::attitude::{from_xyzw, to_xyzw};
use cislunar::integrate::{Dop853, Tolerances};
use cislunar::plant::{idx, tolerances, Control, State, Switches, N};
use cislunar_rendezvous::control::Parametrisation;
use cislunar_rendezvous::shooting::{propagate, Shot};
use nalgebra::{DMatrix, UnitQuaternion, Vector3};
#[path = "common/shot_scenario.rs"]
mod shot_scenario;

use shot_scenario::{plant, sample_p, start};

fn tight() -> Tolerances<N> {
    tolerances(1e-13, [1e-7, 1e-10, 1e-14, 1e-15])
}

/// Central-difference step of parameter `i`.
fn fd_step(par: &Parametrisation, i: usize) -> f64 {
    let alpha = 3 * (par.poly_degree + 1);
    match i {
        i if i == par.tf_index() => 0.3,
        i if i >= par.tau_index() => 1e-4,
        i if i >= alpha => 1e-9,
        _ => 1e-6,
    }
}

fn chaser13(s: &State) -> DMatrix<f64> {
    DMatrix::from_column_slice(13, 1, s.fixed_rows::<13>(idx::X).as_slice())
}

/// Row blocks x, ẋ, q, ω of a 13-row sensitivity, with the size of the integration noise in each (state units).
const BLOCKS: [(usize, usize, f64); 4] = [(0, 3, 1e-10), (3, 3, 1e-13), (6, 4, 1e-13), (10, 3, 1e-16)];

/// Compares analytic and central-difference sensitivities (FD steps `h`) block by block. Returns
/// (worst relative error |an − fd| / (|fd| + 1e-6·block max) over the blocks the analytic sensitivity reaches,
/// worst FD state difference 2h·|fd| / noise over the blocks that are exactly zero analytically — the attitude
/// does not act on the translation, so there the FD only reads integration noise).
fn compare(an: &DMatrix<f64>, fd: &DMatrix<f64>, h: &[f64]) -> (f64, f64) {
    let (mut rel, mut zero): (f64, f64) = (0.0, 0.0);
    for (r0, len, noise) in BLOCKS {
        let floor = 1e-6 * an.rows(r0, len).amax();
        for (k, hk) in h.iter().enumerate() {
            let (a, b) = (an.view((r0, k), (len, 1)), fd.view((r0, k), (len, 1)));
            if a.amax() == 0.0 {
                zero = zero.max(2.0 * hk * b.amax() / noise);
            } else {
                rel = rel.max((a - b).amax() / (b.amax() + floor));
            }
        }
    }
    (rel, zero)
}

#[test]
fn uncontrolled_shot_equals_plant_propagation() {
    let pl = plant(Switches::default());
    let par = Parametrisation::default();
    let mut p = vec![0.0; par.n()];
    p[par.tau_index()..par.tau_index() + 3].copy_from_slice(&[1.0, 2.0, 3.0]);
    p[par.tf_index()] = 3600.0;
    let s0 = start(&pl);
    let shot = propagate(&pl, &par, &p, 0.0, &s0, &[], &tight()).unwrap();
    let reference =
        pl.propagate(&mut Dop853::new(tight()), 0.0, &s0, 3600.0, &Control::default(), &Control::default()).unwrap();
    let dx = (shot.s_f.fixed_rows::<3>(idx::X) - reference.fixed_rows::<3>(idx::X)).norm();
    let dq = (shot.s_f.fixed_rows::<4>(idx::Q_C) - reference.fixed_rows::<4>(idx::Q_C)).amax();
    println!("p = 0 vs Plant::propagate: |Δx| = {dx:.2e} m, |Δq_C| = {dq:.2e}");
    assert!(dx < 1e-6, "{dx:e} m");
    assert!(dq < 1e-10);
    assert!((shot.s_f - reference).fixed_rows::<13>(0).amax() < 1e-3, "target unaffected");
}

#[test]
fn sensitivities_match_central_differences_of_the_shot() {
    let pl = plant(Switches::default());
    let par = Parametrisation::default();
    let p = sample_p(&par);
    let s0 = start(&pl);
    let samples = [0.5, 1.0];
    let run = |q: &[f64]| propagate(&pl, &par, q, 0.0, &s0, &samples, &tight()).unwrap();
    let shot: Shot = run(&p);
    let rel = shot.s_f.fixed_rows::<3>(idx::X).norm();
    assert!(rel > 100.0 && rel < 1e4, "the manoeuvre stays in the proximity range: {rel} m");
    let (mut fd_f, mut fd_half) = (DMatrix::zeros(13, par.n()), DMatrix::zeros(13, par.n()));
    let steps: Vec<f64> = (0..par.n()).map(|i| fd_step(&par, i)).collect();
    for (i, &h) in steps.iter().enumerate() {
        let (mut pp, mut pm) = (p.clone(), p.clone());
        pp[i] += h;
        pm[i] -= h;
        let (a, b) = (run(&pp), run(&pm));
        fd_f.set_column(i, &((chaser13(&a.s_f) - chaser13(&b.s_f)) / (2.0 * h)).column(0));
        fd_half.set_column(i, &((chaser13(&a.samples[0].1) - chaser13(&b.samples[0].1)) / (2.0 * h)).column(0));
    }
    let ((e_f, z_f), (e_half, z_half)) =
        (compare(&shot.sens_f, &fd_f, &steps), compare(&shot.samples[0].2, &fd_half, &steps));
    let tf = par.tf_index();
    let e_tf = (shot.sens_f.column(tf) - fd_f.column(tf)).amax() / fd_f.column(tf).amax();
    println!("sens_f vs FD: worst block-relative {e_f:.2e} (t_f column {e_tf:.2e}); sample at t_f/2: {e_half:.2e}");
    println!("FD state differences in analytically zero blocks: {z_f:.2} / {z_half:.2} of the noise level");
    assert!(e_f < 1e-5 && e_half < 1e-5 && e_tf < 1e-5);
    assert!(z_f < 1.0 && z_half < 1.0);
    assert_eq!(shot.samples[1].1, shot.s_f);
    assert_eq!(shot.samples[1].2, shot.sens_f);
    // Samples do not change the integration.
    let bare = propagate(&pl, &par, &p, 0.0, &s0, &[], &tight()).unwrap();
    assert_eq!(bare.s_f, shot.s_f);
    assert_eq!(bare.sens_f, shot.sens_f);
}

/// Chaser co-located with the target, SRP off: a constant a_0 gives ½ a t², a constant α_0 about a principal
/// axis spins the chaser up at α with rotation angle ½ α t².
#[test]
fn constant_controls_give_uniform_acceleration() {
    let pl = plant(Switches { srp: false, ..Switches::default() });
    let par = Parametrisation::default();
    let mut p = vec![0.0; par.n()];
    let a = Vector3::new(1e-3, -2e-3, 5e-4);
    p[0..3].copy_from_slice(a.as_slice());
    p[3 * (par.poly_degree + 1) + 2] = 2e-4; // α_0,z: α_C = α_0/2 = 1e-4 rad/s²
    let t = 100.0;
    p[par.tf_index()] = t;
    let mut s0 = start(&pl);
    s0.fixed_rows_mut::<6>(idx::X).fill(0.0);
    s0.fixed_rows_mut::<4>(idx::Q_C).copy_from(&to_xyzw(&UnitQuaternion::identity()));
    s0.fixed_rows_mut::<3>(idx::W_C).fill(0.0);
    let shot = propagate(&pl, &par, &p, 0.0, &s0, &[], &tight()).unwrap();
    let x = shot.s_f.fixed_rows::<3>(idx::X).into_owned();
    assert!((x - a * (0.5 * t * t)).norm() < 1e-6 * x.norm(), "{x}");
    assert!((shot.s_f[idx::W_C + 2] - 1e-2).abs() < 1e-8);
    let q = from_xyzw(&shot.s_f.fixed_rows::<4>(idx::Q_C).into_owned());
    let expected = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.5 * 1e-4 * t * t);
    assert!(q.angle_to(&expected) < 1e-7, "{}", q.angle_to(&expected));
}
