//! Control parametrisation (eqs. 17, 22, 23) and objective (eq. 21) against finite differences and brute force.

use cislunar_rendezvous::control::Parametrisation;
use cislunar_rendezvous::error::{GuidanceError, Value};
use nalgebra::{DMatrix, DVector};

/// A parameter vector with every block non-zero (τ, t_f realistic).
fn sample_p(par: &Parametrisation) -> Vec<f64> {
    let n = par.n();
    let mut p: Vec<f64> = (0..n).map(|i| 0.3 * ((i as f64 * 1.7 + 0.4).sin()) + 0.05).collect();
    let tau = par.tau_index();
    p[tau..tau + 3].copy_from_slice(&[6.3, -3.1, 9.4]);
    p[par.tf_index()] = 3600.0;
    p
}

/// Central-difference step for parameter `i`.
fn step(par: &Parametrisation, i: usize) -> f64 {
    if i == par.tf_index() {
        1e-2
    } else {
        1e-6
    }
}

fn fd<F: Fn(&[f64]) -> DVector<f64>>(f: F, p: &[f64], par: &Parametrisation) -> DMatrix<f64> {
    let m = f(p).len();
    let mut j = DMatrix::zeros(m, p.len());
    for i in 0..p.len() {
        let h = step(par, i);
        let (mut pp, mut pm) = (p.to_vec(), p.to_vec());
        pp[i] += h;
        pm[i] -= h;
        j.set_column(i, &((f(&pp) - f(&pm)) / (2.0 * h)));
    }
    j
}

/// Worst column-wise relative error max_k |a_k − b_k| / max(|b_k|, floor).
fn worst_rel(a: &DMatrix<f64>, b: &DMatrix<f64>, floor: f64) -> f64 {
    (0..a.ncols()).map(|k| (a.column(k) - b.column(k)).amax() / b.column(k).amax().max(floor)).fold(0.0, f64::max)
}

#[test]
fn default_layout_has_40_parameters_and_validation_names_fields() {
    let par = Parametrisation::default();
    assert_eq!(par.n(), 40);
    assert_eq!(par.tau_index(), 36);
    assert_eq!(par.tf_index(), 39);
    assert_eq!(Parametrisation { poly_degree: 3, fourier_order: 4, ..par }.n(), 43);
    assert_eq!(Parametrisation { poly_degree: 0, fourier_order: 0, ..par }.n(), 10);
    assert!(par.validate().is_ok());
    let refused = |p: Parametrisation, field: &str, value: Value, text: &str| {
        let e = p.validate().unwrap_err();
        assert!(
            matches!(&e, GuidanceError::InvalidParameter { name, value: v, .. } if name == field && *v == value),
            "{e:?}"
        );
        assert_eq!(e.to_string(), text);
    };
    refused(
        Parametrisation { poly_degree: 4, ..par },
        "poly_degree",
        Value::Integer(4),
        "poly_degree = 4: must be in 0..=3",
    );
    refused(
        Parametrisation { fourier_order: 5, ..par },
        "fourier_order",
        Value::Integer(5),
        "fourier_order = 5: must be in 0..=4",
    );
    refused(Parametrisation { a_max: 0.0, ..par }, "a_max", Value::Real(0.0), "a_max = 0: must be finite and > 0");
    // NaN ≠ NaN: the value is checked through the message.
    let e = Parametrisation { alpha_max: f64::NAN, ..par }.validate().unwrap_err();
    assert_eq!(e.to_string(), "alpha_max = NaN: must be finite and > 0");
}

#[test]
fn jacobian_matches_central_differences_at_fixed_time() {
    let mut worst: f64 = 0.0;
    for par in
        [Parametrisation::default(), Parametrisation { poly_degree: 3, fourier_order: 2, a_max: 0.5, alpha_max: 2.0 }]
    {
        let p = sample_p(&par);
        for t in [0.0, 700.0, 2345.6, 3600.0] {
            let eval = |q: &[f64]| {
                let (a, al) = par.eval(q, t);
                DVector::from_iterator(6, a.iter().chain(al.iter()).copied())
            };
            let (ja, jw) = par.jacobian(&p, t);
            let mut an = DMatrix::zeros(6, par.n());
            an.rows_mut(0, 3).copy_from(&ja);
            an.rows_mut(3, 3).copy_from(&jw);
            let num = fd(eval, &p, &par);
            let err = worst_rel(&an, &num, 1e-3);
            assert!(err < 1e-7, "t = {t}: worst relative error {err:e}");
            worst = worst.max(err);
        }
    }
    println!("control Jacobian FD agreement: {worst:.2e}");
}

#[test]
fn objective_gradient_and_hessian_match_central_differences() {
    let par = Parametrisation::default();
    let p = sample_p(&par);
    let (_, g, h) = par.objective(&p);
    let g_fd = fd(|q| DVector::from_element(1, par.objective(q).0), &p, &par);
    let eg = worst_rel(&DMatrix::from_row_slice(1, par.n(), g.as_slice()), &g_fd, 1.0);
    assert!(eg < 1e-7, "gradient: {eg:e}");
    let h_fd = fd(|q| par.objective(q).1, &p, &par);
    let eh = worst_rel(&h, &h_fd, 1.0);
    assert!(eh < 1e-6, "Hessian: {eh:e}");
    assert!((&h - h.transpose()).amax() < 1e-12 * h.amax(), "Hessian symmetric");
    println!("objective FD agreement: gradient {eg:.2e}, Hessian {eh:.2e}");
}

/// F against an independent trapezoid rule on `eval` (Richardson-extrapolated from 5·10⁵ and 10⁶ intervals,
/// which removes the trapezoid's own h² error of ~1e-10 relative).
#[test]
fn objective_matches_brute_force_trapezoid() {
    let par = Parametrisation { a_max: 0.7, alpha_max: 1.9, ..Parametrisation::default() };
    let p = sample_p(&par);
    let tf = p[par.tf_index()];
    let f = |t: f64| {
        let (a, al) = par.eval(&p, t);
        0.5 * ((a / par.a_max).norm_squared() + (al / par.alpha_max).norm_squared())
    };
    let trapezoid = |m: usize| {
        let h = tf / m as f64;
        h * ((1..m).map(|k| f(k as f64 * h)).sum::<f64>() + 0.5 * (f(0.0) + f(tf)))
    };
    let brute = (4.0 * trapezoid(1_000_000) - trapezoid(500_000)) / 3.0;
    let (obj, _, _) = par.objective(&p);
    let rel = ((obj - brute) / brute).abs();
    assert!(rel < 1e-12, "objective {obj} vs brute force {brute}: {rel:e}");
    println!("objective vs brute force: relative {rel:.2e}");
}

#[test]
fn legendre_orthogonality_gives_diagonal_objective() {
    let par = Parametrisation::default();
    let mut p = vec![0.0; par.n()];
    p[3..6].copy_from_slice(&[0.2, -0.5, 0.1]);
    p[par.tf_index()] = 1800.0;
    let (obj, _, _) = par.objective(&p);
    let expected = 0.5 * (0.04 + 0.25 + 0.01) * 1800.0 / 3.0;
    assert!((obj - expected).abs() < 1e-12 * expected, "{obj} vs {expected}");
    // Mixed a_0, a_2 terms add without cross terms.
    p[0..3].copy_from_slice(&[0.3, 0.0, 0.0]);
    p[6..9].copy_from_slice(&[0.0, 0.0, 0.4]);
    let (obj2, _, _) = par.objective(&p);
    let expected2 = expected + 0.5 * 1800.0 * (0.09 + 0.16 / 5.0);
    assert!((obj2 - expected2).abs() < 1e-12 * expected2);
}

#[test]
fn delta_v_max_u_and_bound_constraints() {
    let par = Parametrisation { a_max: 0.01, ..Parametrisation::default() };
    let mut p = vec![0.0; par.n()];
    p[0] = 0.5; // constant 0.005 m/s² along x
    p[par.tf_index()] = 1000.0;
    assert!((par.delta_v(&p) - 5.0).abs() < 1e-12);
    assert!((par.max_abs_u(&p, 11) - 0.5).abs() < 1e-15);
    let p = sample_p(&par);
    let nodes = 7;
    let (c, j) = par.bound_constraints(&p, nodes);
    assert_eq!((c.len(), j.nrows(), j.ncols()), (12 * nodes, 12 * nodes, par.n()));
    let num = fd(|q| par.bound_constraints(q, nodes).0, &p, &par);
    assert!(worst_rel(&j, &num, 1e-3) < 1e-7);
    assert!(j.column(par.tf_index()).amax() == 0.0);
    // Row pairs are u − 1 and −u − 1.
    for r in (0..c.len()).step_by(2) {
        assert!((c[r] + c[r + 1] + 2.0).abs() < 1e-14);
    }
    let umax = c
        .iter()
        .step_by(2)
        .map(|x| x + 1.0)
        .chain(c.iter().skip(1).step_by(2).map(|x| -(x + 1.0)))
        .fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(umax <= par.max_abs_u(&p, 7) + 1e-15);
}
