//! SQP against published optima. Hock–Schittkowski problems: W. Hock, K. Schittkowski, "Test
//! Examples for Nonlinear Programming Codes", LNEMS 187, Springer 1981 (problem statements,
//! starting points and optima as listed there). Cross-checked: HS071 optimum as in the Ipopt
//! documentation's hs071 example; HS035 (x*, λ* = 2/9) as in KNITRO.jl's hs035 test; HS006/HS039
//! statements as in JuliaSmoothOptimizers/OptimizationProblems.jl (src/hs6.jl, src/hs39.jl).

use cislunar_rendezvous::sqp::{solve, Eval, Options, Problem, Solution, Status};
use nalgebra::{DMatrix, DVector};

const INF: f64 = f64::INFINITY;

fn v(x: &[f64]) -> DVector<f64> {
    DVector::from_column_slice(x)
}

type EvalFn = fn(&DVector<f64>) -> Result<Eval, String>;

/// A test problem given by plain functions.
struct Fns {
    lo: DVector<f64>,
    hi: DVector<f64>,
    eval: EvalFn,
    h0: fn(&DVector<f64>) -> DMatrix<f64>,
}

impl Problem for Fns {
    type Error = String;

    fn n(&self) -> usize {
        self.lo.len()
    }
    fn bounds(&self) -> (DVector<f64>, DVector<f64>) {
        (self.lo.clone(), self.hi.clone())
    }
    fn eval(&mut self, x: &DVector<f64>) -> Result<Eval, String> {
        (self.eval)(x)
    }
    fn hessian0(&self, x: &DVector<f64>) -> DMatrix<f64> {
        (self.h0)(x)
    }
}

fn ev(f: f64, grad: DVector<f64>, c_eq: Vec<f64>, j_eq: Vec<Vec<f64>>, c_in: Vec<f64>, j_in: Vec<Vec<f64>>) -> Eval {
    let n = grad.len();
    let mat = |rows: Vec<Vec<f64>>| DMatrix::from_row_iterator(rows.len(), n, rows.into_iter().flatten());
    Eval { f, grad, c_eq: DVector::from_vec(c_eq), j_eq: mat(j_eq), c_in: DVector::from_vec(c_in), j_in: mat(j_in) }
}

fn run(p: &mut Fns, x0: DVector<f64>) -> Solution<String> {
    let opts = Options { verbose: std::env::var_os("SQP_VERBOSE").is_some(), ..Options::default() };
    let s = solve(p, &x0, &opts);
    eprintln!(
        "{:?} it {} ev {} f {:.12} viol {:.1e} kkt {:.1e} x {:?}",
        s.status,
        s.iterations,
        s.evaluations,
        s.f,
        s.con_violation,
        s.kkt,
        &s.x.as_slice()[..s.x.len().min(4)]
    );
    s
}

fn assert_opt(s: &Solution<String>, x: &[f64], f: f64, tol: f64) {
    assert_eq!(s.status, Status::Converged);
    assert!((s.f - f).abs() <= tol, "f = {} vs {f}", s.f);
    for (a, b) in s.x.iter().zip(x) {
        assert!((a - b).abs() <= tol, "x = {:?} vs {x:?}", s.x.as_slice());
    }
    assert!(s.con_violation <= 1e-8);
}

/// min x²+y² s.t. x+y = 1, x·y ≥ −2, −10 ≤ x,y ≤ 10 (docs/dependencies.md §SQP).
fn toy() -> Fns {
    Fns {
        lo: v(&[-10.0, -10.0]),
        hi: v(&[10.0, 10.0]),
        eval: |x| {
            let (a, b) = (x[0], x[1]);
            Ok(ev(
                a * a + b * b,
                v(&[2.0 * a, 2.0 * b]),
                vec![a + b - 1.0],
                vec![vec![1.0, 1.0]],
                vec![-2.0 - a * b],
                vec![vec![-b, -a]],
            ))
        },
        h0: |_| DMatrix::identity(2, 2) * 2.0,
    }
}

#[test]
fn toy_converges_in_few_evaluations() {
    let s = run(&mut toy(), v(&[5.0, -4.0]));
    assert_opt(&s, &[0.5, 0.5], 0.5, 1e-9);
    assert!(s.evaluations <= 3, "{} evaluations", s.evaluations); // brief: ≤ 10
    assert!((s.lambda_eq[0] + 1.0).abs() < 1e-6, "λ = {}", s.lambda_eq[0]); // ∇f = −λ∇c
}

/// HS071: min x1x4(x1+x2+x3)+x3 s.t. x1x2x3x4 ≥ 25, Σxᵢ² = 40, 1 ≤ x ≤ 5; x0 = (1,5,5,1).
#[test]
fn hs071() {
    let mut p = Fns {
        lo: DVector::from_element(4, 1.0),
        hi: DVector::from_element(4, 5.0),
        eval: |x| {
            let (a, b, c, d) = (x[0], x[1], x[2], x[3]);
            let s = a + b + c;
            Ok(ev(
                a * d * s + c,
                v(&[d * s + a * d, a * d, a * d + 1.0, a * s]),
                vec![a * a + b * b + c * c + d * d - 40.0],
                vec![vec![2.0 * a, 2.0 * b, 2.0 * c, 2.0 * d]],
                vec![25.0 - a * b * c * d],
                vec![vec![-b * c * d, -a * c * d, -a * b * d, -a * b * c]],
            ))
        },
        h0: |_| DMatrix::identity(4, 4),
    };
    let s = run(&mut p, v(&[1.0, 5.0, 5.0, 1.0]));
    assert_opt(&s, &[1.0, 4.7429994, 3.8211503, 1.3794082], 17.0140173, 1e-6);
}

/// HS035: min 9−8x1−6x2−4x3+2x1²+2x2²+x3²+2x1x2+2x1x3 s.t. x1+x2+2x3 ≤ 3, x ≥ 0; x* = (4/3, 7/9, 4/9), f* = 1/9.
#[test]
fn hs035() {
    let mut p = Fns {
        lo: DVector::zeros(3),
        hi: DVector::from_element(3, INF),
        eval: |x| {
            let (a, b, c) = (x[0], x[1], x[2]);
            Ok(ev(
                9.0 - 8.0 * a - 6.0 * b - 4.0 * c + 2.0 * a * a + 2.0 * b * b + c * c + 2.0 * a * b + 2.0 * a * c,
                v(&[-8.0 + 4.0 * a + 2.0 * b + 2.0 * c, -6.0 + 4.0 * b + 2.0 * a, -4.0 + 2.0 * c + 2.0 * a]),
                vec![],
                vec![],
                vec![a + b + 2.0 * c - 3.0],
                vec![vec![1.0, 1.0, 2.0]],
            ))
        },
        h0: |_| DMatrix::from_row_slice(3, 3, &[4.0, 2.0, 2.0, 2.0, 4.0, 0.0, 2.0, 0.0, 2.0]),
    };
    let s = run(&mut p, v(&[0.5, 0.5, 0.5]));
    assert_opt(&s, &[4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0], 1.0 / 9.0, 1e-7);
    assert!((s.lambda_in[0] - 2.0 / 9.0).abs() < 1e-6, "μ = {}", s.lambda_in[0]);
    assert!(s.evaluations <= 4, "quadratic problem: {} evaluations", s.evaluations);
}

/// HS006: min (1−x1)² s.t. 10(x2 − x1²) = 0; x0 = (−1.2, 1), x* = (1, 1), f* = 0.
#[test]
fn hs006() {
    let mut p = Fns {
        lo: DVector::from_element(2, -INF),
        hi: DVector::from_element(2, INF),
        eval: |x| {
            Ok(ev(
                (1.0 - x[0]).powi(2),
                v(&[2.0 * (x[0] - 1.0), 0.0]),
                vec![10.0 * (x[1] - x[0] * x[0])],
                vec![vec![-20.0 * x[0], 10.0]],
                vec![],
                vec![],
            ))
        },
        h0: |_| DMatrix::from_diagonal(&v(&[2.0, 0.0])),
    };
    let s = run(&mut p, v(&[-1.2, 1.0]));
    assert_opt(&s, &[1.0, 1.0], 0.0, 1e-6);
}

/// HS039: min −x1 s.t. x2 − x1³ − x3² = 0, x1² − x2 − x4² = 0; x0 = (2,2,2,2), x* = (1,1,0,0), f* = −1.
/// The objective is linear: hessian0 = 0 exercises the eigenvalue floor.
#[test]
fn hs039() {
    let mut p = Fns {
        lo: DVector::from_element(4, -INF),
        hi: DVector::from_element(4, INF),
        eval: |x| {
            let (a, b, c, d) = (x[0], x[1], x[2], x[3]);
            Ok(ev(
                -a,
                v(&[-1.0, 0.0, 0.0, 0.0]),
                vec![b - a.powi(3) - c * c, a * a - b - d * d],
                vec![vec![-3.0 * a * a, 1.0, -2.0 * c, 0.0], vec![2.0 * a, -1.0, 0.0, -2.0 * d]],
                vec![],
                vec![],
            ))
        },
        h0: |_| DMatrix::zeros(4, 4),
    };
    let s = run(&mut p, v(&[2.0, 2.0, 2.0, 2.0]));
    assert_opt(&s, &[1.0, 1.0, 0.0, 0.0], -1.0, 1e-6);
}

/// min (x−1)² s.t. x² − 4 = 0, x ≤ −1 from x = 0.1: the first linearisation (d = 19.95 and d ≤ −1.1)
/// is inconsistent, so only elastic mode can move. x* = −2, f* = 9.
#[test]
fn infeasible_linearisation_elastic_mode() {
    let mut p = Fns {
        lo: v(&[-INF]),
        hi: v(&[INF]),
        eval: |x| {
            Ok(ev(
                (x[0] - 1.0).powi(2),
                v(&[2.0 * (x[0] - 1.0)]),
                vec![x[0] * x[0] - 4.0],
                vec![vec![2.0 * x[0]]],
                vec![x[0] + 1.0],
                vec![vec![1.0]],
            ))
        },
        h0: |_| DMatrix::from_element(1, 1, 2.0),
    };
    let s = run(&mut p, v(&[0.1]));
    assert_opt(&s, &[-2.0], 9.0, 1e-7);
}

/// x ≥ 1 and x ≤ 0: no feasible point; the solver must stop without panicking or claiming success.
#[test]
fn truly_infeasible() {
    let mut p = Fns {
        lo: v(&[-10.0]),
        hi: v(&[10.0]),
        eval: |x| {
            Ok(ev(x[0] * x[0], v(&[2.0 * x[0]]), vec![], vec![], vec![1.0 - x[0], x[0]], vec![vec![-1.0], vec![1.0]]))
        },
        h0: |_| DMatrix::from_element(1, 1, 2.0),
    };
    let s = run(&mut p, v(&[3.0]));
    assert_eq!(s.status, Status::InfeasibleQp);
    assert!(s.evaluations <= 5, "{} evaluations", s.evaluations);
    assert!(s.con_violation > 0.1 && s.f.is_finite() && s.x[0].is_finite());
}

/// min (x1−2)² + (x2−1)² s.t. x1 + x2 ≤ 2.5 (x* = (1.75, 0.75), f* = 0.125); eval fails for x1 > 3
/// and hessian0 is too small by 20×, so the first full step lands in the failing region.
#[test]
fn eval_errors_shrink_the_step() {
    let mut p = Fns {
        lo: DVector::from_element(2, -INF),
        hi: DVector::from_element(2, INF),
        eval: |x| {
            if x[0] > 3.0 {
                return Err("integrator failed".into());
            }
            Ok(ev(
                (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2),
                v(&[2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0)]),
                vec![],
                vec![],
                vec![x[0] + x[1] - 2.5],
                vec![vec![1.0, 1.0]],
            ))
        },
        h0: |_| DMatrix::identity(2, 2) * 0.1,
    };
    let s = run(&mut p, v(&[0.0, 3.0]));
    assert_opt(&s, &[1.75, 0.75], 0.125, 1e-7);
    // An error at the starting point is reported, not panicked on.
    let s = run(&mut p, v(&[4.0, 0.0]));
    assert_eq!(s.status, Status::EvalFailed("integrator failed".into()));
}

/// Paper-sized convex QP (40 variables, 10 equalities, 200 inequalities, bounds): exact hessian0 →
/// one SQP step; checks the dense QP assembly at the guidance problem's size.
#[test]
fn paper_sized_qp() {
    let mut p = Fns {
        lo: DVector::from_element(40, -1.0),
        hi: DVector::from_element(40, 1.0),
        eval: |x| {
            let t = DVector::from_fn(40, |i, _| (i as f64).sin());
            let a = DMatrix::from_fn(10, 40, |i, j| ((i * j + 1) as f64).cos());
            let g = DMatrix::from_fn(200, 40, |k, j| (k as f64 + 0.3 * j as f64).sin());
            let r = x - &t;
            Ok(Eval {
                f: 0.5 * r.norm_squared(),
                grad: r,
                c_eq: &a * x - DVector::from_element(10, 0.1),
                j_eq: a,
                c_in: &g * x - DVector::from_element(200, 1.0),
                j_in: g,
            })
        },
        h0: |_| DMatrix::identity(40, 40),
    };
    let t0 = std::time::Instant::now();
    let s = run(&mut p, DVector::zeros(40));
    eprintln!("paper-sized QP: {:?}", t0.elapsed());
    assert_eq!(s.status, Status::Converged);
    assert!(s.evaluations <= 3 && s.kkt <= 1e-8 && s.con_violation <= 1e-8);
    assert!(s.lambda_in.iter().any(|&m| m > 1e-3), "some inequality should be active");
}

/// Maratos-prone example (Nocedal & Wright, Numerical Optimization, 2nd ed., Example 15.4):
/// min 2(x1² + x2² − 1) − x1 s.t. x1² + x2² = 1; x* = (1, 0), f* = −1, started on the circle.
#[test]
fn maratos_example() {
    let mut p = Fns {
        lo: DVector::from_element(2, -INF),
        hi: DVector::from_element(2, INF),
        eval: |x| {
            let c = x[0] * x[0] + x[1] * x[1] - 1.0;
            Ok(ev(
                2.0 * c - x[0],
                v(&[4.0 * x[0] - 1.0, 4.0 * x[1]]),
                vec![c],
                vec![vec![2.0 * x[0], 2.0 * x[1]]],
                vec![],
                vec![],
            ))
        },
        h0: |_| DMatrix::identity(2, 2) * 4.0,
    };
    let s = run(&mut p, v(&[0.5_f64.cos(), 0.5_f64.sin()]));
    assert_opt(&s, &[1.0, 0.0], -1.0, 1e-7);
    assert!(s.evaluations <= 10, "{} evaluations", s.evaluations); // 14 without the second-order correction
}

/// `Fns` with a budget of evaluations reported through [`Problem::exhausted`].
struct Budgeted {
    inner: Fns,
    left: usize,
}

impl Problem for Budgeted {
    type Error = String;

    fn n(&self) -> usize {
        self.inner.n()
    }
    fn bounds(&self) -> (DVector<f64>, DVector<f64>) {
        self.inner.bounds()
    }
    fn eval(&mut self, x: &DVector<f64>) -> Result<Eval, String> {
        self.left -= 1;
        self.inner.eval(x)
    }
    fn hessian0(&self, x: &DVector<f64>) -> DMatrix<f64> {
        self.inner.hessian0(x)
    }
    fn exhausted(&self) -> Option<String> {
        (self.left == 0).then(|| "budget spent".into())
    }
}

/// A problem's work budget stops the SQP before the evaluation it cannot pay for, with `Status::Exhausted`; a
/// budget that covers the whole solve leaves it bit for bit as without one.
#[test]
fn exhausted_budget_stops_the_solve_before_the_next_evaluation() {
    let rosen = || Fns {
        lo: DVector::from_element(2, -INF),
        hi: DVector::from_element(2, INF),
        // Rosenbrock from (−1.2, 1): many line-search evaluations before x* = (1, 1).
        eval: |x| {
            let (a, b) = (1.0 - x[0], x[1] - x[0] * x[0]);
            Ok(ev(a * a + 100.0 * b * b, v(&[-2.0 * a - 400.0 * x[0] * b, 200.0 * b]), vec![], vec![], vec![], vec![]))
        },
        h0: |_| DMatrix::identity(2, 2),
    };
    let free = run(&mut rosen(), v(&[-1.2, 1.0]));
    assert_eq!(free.status, Status::Converged);
    assert!(free.evaluations > 10, "{} evaluations", free.evaluations);
    let opts = Options::default();
    let mut p = Budgeted { inner: rosen(), left: free.evaluations };
    let full = solve(&mut p, &v(&[-1.2, 1.0]), &opts);
    assert_eq!((full.status, full.x, full.evaluations), (Status::Converged, free.x, free.evaluations));
    let mut p = Budgeted { inner: rosen(), left: 5 };
    let cut = solve(&mut p, &v(&[-1.2, 1.0]), &opts);
    assert_eq!((cut.status, cut.evaluations, p.left), (Status::Exhausted("budget spent".into()), 5, 0));
}
