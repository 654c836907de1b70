//! Dense SQP for small nonlinear programs with expensive evaluations (paper §3.1):
//! min F(p) s.t. c_eq(p) = 0, c_in(p) ≤ 0, lo ≤ p ≤ hi.
//!
//! Each iteration solves the QP  min ½dᵀBd + gᵀd  s.t. c_eq + J_eq d = 0, c_in + J_in d ≤ 0,
//! lo − x ≤ d ≤ hi − x  with clarabel (interior point). If that QP is infeasible it is re-solved
//! in *elastic mode*: the linearised constraints get nonnegative slacks with an L1 penalty
//! (SNOPT/Sl1QP style), so the iterate keeps moving towards feasibility.
//! B is a Powell-damped BFGS approximation of the Lagrangian Hessian, started from
//! [`Problem::hessian0`] with its eigenvalues clipped from below so that it is positive definite.
//! The step length comes from an Armijo backtracking (quadratic interpolation) line search on the
//! L1 exact merit φ = f + ρ(‖c_eq‖₁ + ‖max(c_in, 0)‖₁), with the model's directional derivative and
//! ρ ≥ 1.1·max|λ| + margin (non-decreasing); a rejected full step first tries one second-order
//! correction (Maratos effect). A failed evaluation in the line search shrinks the step.
//!
//! Termination at the current point (no extra evaluation): violation ≤ `tol_con` and (scaled KKT ≤
//! `tol_kkt` or ‖d‖∞ ≤ `tol_step`·(1 + ‖x‖∞)). The scaled KKT residual is
//! max(‖∇f + J_eqᵀλ + J_inᵀμ + ν‖∞, max|μᵢ c_in,ᵢ|, max|νᵢ|·bound gap) / max(1, ‖∇f‖∞) with the QP multipliers.
//! Deterministic: no randomness, no threads. Scale variables to ~[−1, 1] and constraint rows to O(1).
//!
//! Bounded (docs/guidance_bounds.md): at most `max_iter` iterations and `max_eval` evaluations; each QP at most
//! [`QP_MAX_ITER`] interior-point iterations; each line search shrinks the step by ≥ 2 per trial, so it ends
//! within ~50 trials even before `max_eval`; and a problem with a work budget stops the solve through
//! [`Problem::exhausted`] before an evaluation it can no longer pay for.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Values and first derivatives at one point. `c_in ≤ 0` is feasible; Jacobian rows = constraints.
#[derive(Debug, Clone)]
pub struct Eval {
    pub f: f64,
    pub grad: DVector<f64>,
    pub c_eq: DVector<f64>,
    pub j_eq: DMatrix<f64>,
    pub c_in: DVector<f64>,
    pub j_in: DMatrix<f64>,
}

/// A nonlinear program.
pub trait Problem {
    /// Why an evaluation failed (carried to the caller in [`Status::EvalFailed`]).
    type Error;
    fn n(&self) -> usize;
    /// Variable bounds (may contain ±INFINITY).
    fn bounds(&self) -> (DVector<f64>, DVector<f64>);
    /// `Err` = evaluation failed (e.g. integrator); never return NaN.
    fn eval(&mut self, x: &DVector<f64>) -> Result<Eval, Self::Error>;
    /// Initial Lagrangian Hessian guess (e.g. the objective's exact Hessian), symmetric.
    fn hessian0(&self, x: &DVector<f64>) -> DMatrix<f64>;
    /// `Some(why)` once the problem's own work budget is spent: the solve then ends with
    /// [`Status::Exhausted`] instead of evaluating again. Checked before every evaluation after the first.
    fn exhausted(&self) -> Option<Self::Error> {
        None
    }
}

/// Interior-point iterations of one QP subproblem (clarabel's default, set here so that the bound is explicit).
pub const QP_MAX_ITER: u32 = 200;

#[derive(Debug, Clone)]
pub struct Options {
    pub max_iter: usize,
    pub tol_kkt: f64,
    pub tol_con: f64,
    pub tol_step: f64,
    pub max_eval: usize,
    /// Print one line per iteration to stderr.
    pub verbose: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { max_iter: 100, tol_kkt: 1e-8, tol_con: 1e-8, tol_step: 1e-10, max_eval: 500, verbose: false }
    }
}

/// How a solve ended; `E` is the problem's evaluation error ([`Problem::Error`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Status<E> {
    Converged,
    MaxIterations,
    MaxEvaluations,
    LineSearchFailed,
    /// The QP failed, or the elastic QP stalled at an infeasible point (locally infeasible NLP).
    InfeasibleQp,
    /// The evaluation at the start point failed (later failed evaluations only shrink the line-search step).
    EvalFailed(E),
    /// The evaluation at the start point returned a NaN or an infinity.
    NonFiniteEval,
    /// The problem's work budget was spent ([`Problem::exhausted`], which says why).
    Exhausted(E),
}

/// The variant's name, and the evaluation error's message in parentheses.
impl<E: std::fmt::Display> std::fmt::Display for Status<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Converged => write!(f, "Converged"),
            Self::MaxIterations => write!(f, "MaxIterations"),
            Self::MaxEvaluations => write!(f, "MaxEvaluations"),
            Self::LineSearchFailed => write!(f, "LineSearchFailed"),
            Self::InfeasibleQp => write!(f, "InfeasibleQp"),
            Self::EvalFailed(e) => write!(f, "EvalFailed({e})"),
            Self::NonFiniteEval => write!(f, "NonFiniteEval"),
            Self::Exhausted(e) => write!(f, "Exhausted({e})"),
        }
    }
}

#[derive(Debug, Clone)]
pub struct Solution<E> {
    pub x: DVector<f64>,
    pub f: f64,
    pub status: Status<E>,
    pub iterations: usize,
    pub evaluations: usize,
    /// max(‖c_eq‖∞, max(c_in, 0), bound violation).
    pub con_violation: f64,
    pub kkt: f64,
    pub lambda_eq: DVector<f64>,
    pub lambda_in: DVector<f64>,
}

/// QP step with its multipliers (ν = bound multipliers, upper minus lower).
struct Step {
    d: DVector<f64>,
    lam: DVector<f64>,
    mu: DVector<f64>,
    nu: DVector<f64>,
    elastic: bool,
}

/// Dense → CSC, dropping zeros; `triu` keeps the upper triangle only (clarabel's P).
fn csc(m: &DMatrix<f64>, triu: bool) -> CscMatrix<f64> {
    let (mut colptr, mut rowval, mut nzval) = (vec![0], vec![], vec![]);
    for j in 0..m.ncols() {
        for i in 0..if triu { j + 1 } else { m.nrows() } {
            if m[(i, j)] != 0.0 {
                rowval.push(i);
                nzval.push(m[(i, j)]);
            }
        }
        colptr.push(rowval.len());
    }
    CscMatrix::new(m.nrows(), m.ncols(), colptr, rowval, nzval)
}

/// Solves the QP subproblem; `penalty = Some(ρ)` for elastic mode. `None` if clarabel fails.
fn qp(
    b: &DMatrix<f64>,
    e: &Eval,
    x: &DVector<f64>,
    lo: &DVector<f64>,
    hi: &DVector<f64>,
    penalty: Option<f64>,
) -> Option<Step> {
    let (n, me, mi) = (x.len(), e.c_eq.len(), e.c_in.len());
    let ns = if penalty.is_some() { 2 * me + mi } else { 0 };
    let nv = n + ns;
    let fin_hi: Vec<usize> = (0..n).filter(|&i| hi[i].is_finite()).collect();
    let fin_lo: Vec<usize> = (0..n).filter(|&i| lo[i].is_finite()).collect();
    let m = me + mi + fin_hi.len() + fin_lo.len() + ns;
    let (mut a, mut rhs) = (DMatrix::zeros(m, nv), DVector::zeros(m));
    a.view_mut((0, 0), (me, n)).copy_from(&e.j_eq);
    a.view_mut((me, 0), (mi, n)).copy_from(&e.j_in);
    rhs.rows_mut(0, me).copy_from(&-&e.c_eq);
    rhs.rows_mut(me, mi).copy_from(&-&e.c_in);
    let mut r = me + mi;
    for (k, &i) in fin_hi.iter().enumerate() {
        a[(r + k, i)] = 1.0;
        rhs[r + k] = hi[i] - x[i];
    }
    r += fin_hi.len();
    for (k, &i) in fin_lo.iter().enumerate() {
        a[(r + k, i)] = -1.0;
        rhs[r + k] = x[i] - lo[i];
    }
    r += fin_lo.len();
    let mut q = DVector::zeros(nv);
    q.rows_mut(0, n).copy_from(&e.grad);
    if let Some(rho) = penalty {
        // c_eq + J_eq d = v⁺ − v⁻,  c_in + J_in d ≤ w,  v⁺, v⁻, w ≥ 0.
        for k in 0..me {
            (a[(k, n + k)], a[(k, n + me + k)]) = (-1.0, 1.0);
        }
        for k in 0..mi {
            a[(me + k, n + 2 * me + k)] = -1.0;
        }
        for k in 0..ns {
            a[(r + k, n + k)] = -1.0;
        }
        q.rows_mut(n, ns).fill(rho);
    }
    let mut p = DMatrix::zeros(nv, nv);
    p.view_mut((0, 0), (n, n)).copy_from(b);
    let cones = [SupportedConeT::ZeroConeT(me), SupportedConeT::NonnegativeConeT(m - me)];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_threads(1)
        .max_iter(QP_MAX_ITER)
        .tol_feas(1e-10)
        .tol_gap_abs(1e-10)
        .tol_gap_rel(1e-10)
        .build()
        .ok()?;
    let mut s =
        DefaultSolver::new(&csc(&p, true), q.as_slice(), &csc(&a, false), rhs.as_slice(), &cones, settings).ok()?;
    s.solve();
    if !matches!(s.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return None;
    }
    let (xs, z) = (&s.solution.x, &s.solution.z);
    let mut nu = DVector::zeros(n);
    for (k, &i) in fin_hi.iter().enumerate() {
        nu[i] += z[me + mi + k];
    }
    for (k, &i) in fin_lo.iter().enumerate() {
        nu[i] -= z[me + mi + fin_hi.len() + k];
    }
    Some(Step {
        d: DVector::from_column_slice(&xs[..n]),
        lam: DVector::from_column_slice(&z[..me]),
        mu: DVector::from_column_slice(&z[me..me + mi]),
        nu,
        elastic: penalty.is_some(),
    })
}

/// L1 norm of the violation of the constraints linearised along `d` (d = 0: of the constraints).
fn viol1(e: &Eval, d: &DVector<f64>) -> f64 {
    let ce = &e.c_eq + &e.j_eq * d;
    let ci = &e.c_in + &e.j_in * d;
    ce.abs().sum() + ci.map(|v| v.max(0.0)).sum()
}

/// max(‖c_eq‖∞, max(c_in, 0), bound violation).
fn viol_inf(e: &Eval, x: &DVector<f64>, lo: &DVector<f64>, hi: &DVector<f64>) -> f64 {
    let b = x.iter().zip(lo.iter().zip(hi.iter())).map(|(x, (l, h))| (l - x).max(x - h).max(0.0));
    e.c_eq.iter().map(|v| v.abs()).chain(e.c_in.iter().map(|v| v.max(0.0))).chain(b).fold(0.0, f64::max)
}

fn checked_eval<P: Problem>(p: &mut P, x: &DVector<f64>, count: &mut usize) -> Result<Eval, Status<P::Error>> {
    *count += 1;
    let e = p.eval(x).map_err(Status::EvalFailed)?;
    let finite = |v: &[f64]| v.iter().all(|v| v.is_finite());
    if e.f.is_finite()
        && [e.grad.as_slice(), e.c_eq.as_slice(), e.j_eq.as_slice(), e.c_in.as_slice(), e.j_in.as_slice()]
            .iter()
            .all(|s| finite(s))
    {
        Ok(e)
    } else {
        Err(Status::NonFiniteEval)
    }
}

/// Gradient of the Lagrangian without the (linear) bound term.
fn grad_lag(e: &Eval, lam: &DVector<f64>, mu: &DVector<f64>) -> DVector<f64> {
    &e.grad + e.j_eq.tr_mul(lam) + e.j_in.tr_mul(mu)
}

/// Runs the SQP from `x0` (projected onto the bounds).
pub fn solve<P: Problem>(p: &mut P, x0: &DVector<f64>, opts: &Options) -> Solution<P::Error> {
    let (lo, hi) = p.bounds();
    let mut x = x0.zip_zip_map(&lo, &hi, |x, l, h| x.max(l).min(h));
    let mut evals = 0;
    let mut e = match checked_eval(p, &x, &mut evals) {
        Ok(e) => e,
        Err(status) => {
            return Solution {
                f: f64::INFINITY,
                status,
                iterations: 0,
                evaluations: evals,
                con_violation: f64::INFINITY,
                kkt: f64::INFINITY,
                lambda_eq: DVector::zeros(0),
                lambda_in: DVector::zeros(0),
                x,
            }
        }
    };
    // B0: hessian0 with eigenvalues clipped to ≥ 1e-4·λ_max (identity if hessian0 ≤ 0).
    let h0 = p.hessian0(&x);
    let eig = ((&h0 + h0.transpose()) * 0.5).symmetric_eigen();
    let lmax = eig.eigenvalues.max();
    let floor = if lmax > 0.0 { 1e-4 * lmax } else { 1.0 };
    let mut b = &eig.eigenvectors
        * DMatrix::from_diagonal(&eig.eigenvalues.map(|v| v.max(floor)))
        * eig.eigenvectors.transpose();
    let (mut rho, mut kkt, mut iter) = (0.0_f64, f64::INFINITY, 0);
    let (mut lam, mut mu) = (DVector::zeros(e.c_eq.len()), DVector::zeros(e.c_in.len()));
    let status = loop {
        let viol = viol_inf(&e, &x, &lo, &hi);
        let elastic_rho = rho.max(1e3 * (1.0 + e.grad.amax()));
        let Some(st) = qp(&b, &e, &x, &lo, &hi, None).or_else(|| qp(&b, &e, &x, &lo, &hi, Some(elastic_rho))) else {
            break Status::InfeasibleQp;
        };
        (lam, mu) = (st.lam.clone(), st.mu.clone());
        let gl = grad_lag(&e, &lam, &mu) + &st.nu;
        let gap = |i: usize| if st.nu[i] > 0.0 { hi[i] - x[i] } else { x[i] - lo[i] };
        let compl_in = mu.zip_map(&e.c_in, |m, c| (m * c).abs()).iter().fold(0.0, |a: f64, &v| a.max(v));
        let compl = (0..x.len()).filter(|&i| st.nu[i] != 0.0).fold(compl_in, |a, i| a.max(st.nu[i].abs() * gap(i)));
        kkt = gl.amax().max(compl) / e.grad.amax().max(1.0);
        let (m0, md) = (viol1(&e, &DVector::zeros(x.len())), viol1(&e, &st.d));
        let small_step = st.d.amax() <= opts.tol_step * (1.0 + x.amax());
        if opts.verbose {
            eprintln!(
                "sqp {iter:3} f {:.10e} viol {viol:.2e} kkt {kkt:.2e} |d| {:.2e} rho {rho:.2e} elastic {}",
                e.f,
                st.d.amax(),
                st.elastic
            );
        }
        if viol <= opts.tol_con && (kkt <= opts.tol_kkt || small_step) {
            break Status::Converged;
        }
        // Elastic QP cannot reduce the linearised infeasibility: stationary point of the violation.
        if st.elastic && (small_step || m0 - md <= 1e-8 * (1.0 + m0)) {
            break Status::InfeasibleQp;
        }
        if iter >= opts.max_iter {
            break Status::MaxIterations;
        }
        iter += 1;
        // Penalty update, then make sure d is a descent direction of the merit.
        let bd = &b * &st.d;
        let (dbd, gd) = (st.d.dot(&bd), e.grad.dot(&st.d));
        rho = rho.max(1.1 * lam.amax().max(mu.amax()) + 1e-3);
        if gd + rho * (md - m0) > -0.5 * dbd && m0 > md {
            rho = (gd + 0.5 * dbd) / (m0 - md) + 1e-3;
        }
        let merit = |e: &Eval| e.f + rho * viol1(e, &DVector::zeros(x.len()));
        let (phi0, slope) = (merit(&e), (gd + rho * (md - m0)).min(0.0));
        // Armijo backtracking with quadratic interpolation; failed evaluations shrink the step.
        let mut alpha = 1.0;
        let accepted = loop {
            if alpha * st.d.amax() <= 1e-15 * (1.0 + x.amax()) {
                break Err(Status::LineSearchFailed);
            }
            if evals >= opts.max_eval {
                break Err(Status::MaxEvaluations);
            }
            if let Some(why) = p.exhausted() {
                break Err(Status::Exhausted(why));
            }
            let xt = (&x + &st.d * alpha).zip_zip_map(&lo, &hi, |x, l, h| x.max(l).min(h));
            match checked_eval(p, &xt, &mut evals) {
                Ok(et) => {
                    let phi = merit(&et);
                    if phi <= phi0 + 1e-4 * alpha * slope {
                        break Ok((xt, et));
                    }
                    // Second-order correction of a rejected full step (Maratos effect): re-solve the QP
                    // with the constraint values at x + d, i.e. constants c(x + d) − J(x)d.
                    if alpha == 1.0 && !st.elastic && evals < opts.max_eval && p.exhausted().is_none() {
                        let soc =
                            Eval { c_eq: &et.c_eq - &e.j_eq * &st.d, c_in: &et.c_in - &e.j_in * &st.d, ..e.clone() };
                        if let Some(d2) = qp(&b, &soc, &x, &lo, &hi, None) {
                            let x2 = (&x + &d2.d).zip_zip_map(&lo, &hi, |x, l, h| x.max(l).min(h));
                            if let Ok(e2) = checked_eval(p, &x2, &mut evals) {
                                if merit(&e2) <= phi0 + 1e-4 * slope {
                                    break Ok((x2, e2));
                                }
                            }
                        }
                    }
                    let quad = -slope * alpha * alpha / (2.0 * (phi - phi0 - slope * alpha));
                    alpha = quad.clamp(0.1 * alpha, 0.5 * alpha);
                }
                Err(_) => alpha *= 0.3,
            }
        };
        let (xn, en) = match accepted {
            Ok(v) => v,
            Err(status) => break status,
        };
        // Powell-damped BFGS update of the Lagrangian Hessian.
        let s = &xn - &x;
        let mut y = grad_lag(&en, &lam, &mu) - grad_lag(&e, &lam, &mu);
        let bs = &b * &s;
        let sbs = s.dot(&bs);
        if sbs > 1e-300 {
            let sy = s.dot(&y);
            if sy < 0.2 * sbs {
                let theta = 0.8 * sbs / (sbs - sy);
                y = &y * theta + &bs * (1.0 - theta);
            }
            b += &y * y.transpose() / s.dot(&y) - &bs * bs.transpose() / sbs;
            b = (&b + b.transpose()) * 0.5;
        }
        (x, e) = (xn, en);
    };
    Solution {
        f: e.f,
        status,
        iterations: iter,
        evaluations: evals,
        con_violation: viol_inf(&e, &x, &lo, &hi),
        kkt,
        lambda_eq: lam,
        lambda_in: mu,
        x,
    }
}
