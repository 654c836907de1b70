//! The NLP of one rendezvous phase (paper §3.1, eqs. 17–24): energy objective of the parametrised controls,
//! terminal constraints on the error state of eq. (24) from shooting the controlled FER4BP 6-DOF dynamics,
//! control bounds and optional path constraints, solved by the SQP of [`crate::sqp`].
//!
//! Desired relative states are given in a frame attached to the target (its body axes, or LVLH) with constant
//! components, and mapped to MCI at t_f from the propagated target. Decision variables are the free entries of
//! the parameter vector p, each scaled to O(1); constraint rows are scaled to O(1) with the tolerances below
//! (docs/dependencies.md §SQP: SQP has no internal scaling).
//!
//! A phase solve is bounded in integrator steps over all its attempts and shots ([`SolveOptions::max_steps`],
//! docs/guidance_bounds.md), so that it returns in bounded time whatever the start state.

use crate::control::Parametrisation;
use crate::error::GuidanceError;
use crate::shooting::{self, Shot, MAX_SHOT_STEPS};
use crate::sqp::{self, Eval, Options, Problem, Status};
use cislunar::attitude::from_xyzw;
use cislunar::integrate::Tolerances;
use cislunar::plant::{idx, tolerances, Control, Plant, State, N};
use nalgebra::{DMatrix, DVector, Matrix3, Quaternion, UnitQuaternion, Vector3, Vector4};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Frame of a desired relative state; it moves with the target.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Frame {
    /// Target body axes (docking port and axis are target-fixed).
    TargetBody,
    /// LVLH of paper §2.2 (V-bar, H-bar, R-bar).
    Lvlh,
}

/// Form of the terminal attitude constraint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum AttitudeForm {
    /// Paper §3.1.4: `H = 1 − δq_ε4² = 0` (one row).
    Scalar,
    /// `δq_ε,1..3 = 0` (three rows, sign of δq_ε4 taken positive).
    Vector,
}

/// Desired final relative state of eq. (24).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Terminal {
    pub frame: Frame,
    /// Relative position x = r_C − r_T and its velocity as seen in `frame`, components in `frame`.
    pub x: Vector3<f64>,
    pub v: Vector3<f64>,
    /// Desired δq_d and δω_d (chaser axes); `None` leaves the attitude free (its controls are then not used).
    pub attitude: Option<(UnitQuaternion<f64>, Vector3<f64>)>,
    pub form: AttitudeForm,
}

/// Path constraints imposed at equally spaced nodes of the arc (both ends excluded).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PathConstraints {
    /// Speed limit on the relative velocity seen in the target body frame, m/s.
    pub speed_max: Option<f64>,
    /// Approach corridor: the relative position must stay within `radius` of the line through `origin` along
    /// `axis` (target body axes).
    pub corridor: Option<Corridor>,
    /// Keep-out sphere about the target's centre of mass: |x| ≥ radius (the closing stays outside the FAS).
    pub keep_out: Option<f64>,
    pub nodes: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Corridor {
    pub origin: Vector3<f64>,
    pub axis: Vector3<f64>,
    pub radius: f64,
}

/// One phase's problem data.
#[derive(Debug, Clone)]
pub struct PhaseProblem {
    pub par: Parametrisation,
    /// FMU time of the start and the initial 26-state.
    pub t0: f64,
    pub s0: State,
    /// Time of flight (initial guess when free).
    pub tof: f64,
    pub tof_free: bool,
    pub terminal: Terminal,
    pub path: PathConstraints,
    /// Nodes of the control bounds −1 ≤ u ≤ 1.
    pub bound_nodes: usize,
}

/// Scaled terminal rows are the defects divided by `TOL_* / ROW_TOL`, so that the SQP's `tol_con = ROW_TOL`
/// means the unscaled tolerances below and the rows stay O(1)–O(100) from typical starts.
pub const ROW_TOL: f64 = 1e-5;
/// Constraint tolerances (unscaled).
pub const TOL_POS: f64 = 1e-3;
pub const TOL_VEL: f64 = 1e-6;
pub const TOL_H: f64 = 1e-10;
pub const TOL_QV: f64 = 1e-6;
pub const TOL_W: f64 = 1e-7;
/// Scale of path-constraint rows: m² for the corridor, (m/s)² for the speed.
const SCALE_PATH_POS: f64 = 1e-2;
const SCALE_PATH_VEL: f64 = 1e-6;

/// Terminal defects at a solution, unscaled.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Defects {
    pub pos: f64,
    pub vel: f64,
    /// |H| (scalar form) or |δq_ε,v| (vector form); 0 without attitude constraint.
    pub att: f64,
    pub rate: f64,
    /// Largest path or bound violation (scaled rows, > 0 violated).
    pub path: f64,
}

/// A solved (or best-effort) plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Solution {
    pub p: Vec<f64>,
    pub t0: f64,
    pub cost: f64,
    pub dv: f64,
    /// The SQP met its KKT test.
    pub converged: bool,
    /// The re-shot defects pass [`accept`]: the plan reaches the terminal state within tolerance.
    pub feasible: bool,
    /// How the SQP of the returned attempt ended.
    pub status: Status<GuidanceError>,
    /// Form of the attitude constraint of the returned attempt (the configured one, or the vector form of the
    /// fallback of [`solve`]).
    pub form: AttitudeForm,
    pub iterations: usize,
    pub propagations: usize,
    pub defects: Defects,
    /// Predicted 26-state at t0 + t_f.
    pub s_f: Vec<f64>,
    pub starts: usize,
    /// Integrator steps of the solve, every attempt and check shot included (failed shots counted at their step
    /// limit); at most [`SolveOptions::max_steps`] + [`crate::shooting::MAX_SHOT_STEPS`].
    #[serde(default)]
    pub steps: usize,
}

/// Desired x, ẋ (MCI) of `term` for the target 26-state `s` (its target part) at FMU time `t`.
pub fn desired(plant: &Plant, t: f64, s: &State, term: &Terminal) -> (Vector3<f64>, Vector3<f64>) {
    let (m, w) = frame_motion(plant, t, s, term.frame);
    let x = m * term.x;
    (x, m * term.v + w.cross(&x))
}

/// Rotation frame → MCI and angular velocity (MCI components) of `frame` for the target in `s`.
fn frame_motion(plant: &Plant, t: f64, s: &State, frame: Frame) -> (Matrix3<f64>, Vector3<f64>) {
    match frame {
        Frame::TargetBody => {
            let q: Vector4<f64> = s.fixed_rows::<4>(idx::Q_T).into_owned();
            let r = from_xyzw(&q).to_rotation_matrix().into_inner();
            (r, r * s.fixed_rows::<3>(idx::W_T))
        }
        Frame::Lvlh => {
            let l = plant.lvlh(t, s, &Control::default());
            (l.c.transpose(), l.c.transpose() * l.omega)
        }
    }
}

/// Relative velocity seen in the target body frame as a linear map of (x, ẋ): `v_B = Aᵀ (ẋ − ω_I × x)`.
fn body_relative(s: &State) -> (Matrix3<f64>, Matrix3<f64>) {
    let q: Vector4<f64> = s.fixed_rows::<4>(idx::Q_T).into_owned();
    let at = from_xyzw(&q).to_rotation_matrix().into_inner().transpose();
    let w_i = at.transpose() * s.fixed_rows::<3>(idx::W_T);
    (-at * w_i.cross_matrix(), at)
}

/// `f(q) = R(q)ᵀ v` for a raw quaternion `[x,y,z,w]` in its homogeneous quadratic form, with ∂f/∂q (3×4).
fn rotate_back(q: &Vector4<f64>, v: &Vector3<f64>) -> (Vector3<f64>, nalgebra::Matrix3x4<f64>) {
    let qv = q.xyz();
    let qw = q[3];
    let f = v * (qw * qw - qv.dot(&qv)) + qv * (2.0 * qv.dot(v)) - qv.cross(v) * (2.0 * qw);
    let dqv = -v * qv.transpose() * 2.0
        + qv * v.transpose() * 2.0
        + Matrix3::identity() * (2.0 * qv.dot(v))
        + v.cross_matrix() * (2.0 * qw);
    let dqw = v * (2.0 * qw) - qv.cross(v) * 2.0;
    let mut j = nalgebra::Matrix3x4::zeros();
    j.fixed_columns_mut::<3>(0).copy_from(&dqv);
    j.set_column(3, &dqw);
    (f, j)
}

/// Row vector m with δq_ε = q_T⁻¹ ⊗ q_C ⊗ δq_d⁻¹ = M q_C (linear in the raw q_C), all scalar-last.
fn error_quaternion_map(q_t: &UnitQuaternion<f64>, dq_d: &UnitQuaternion<f64>) -> nalgebra::Matrix4<f64> {
    let (a, b) = (q_t.inverse().into_inner(), dq_d.inverse().into_inner());
    let mut m = nalgebra::Matrix4::zeros();
    for i in 0..4 {
        let mut e = Vector4::zeros();
        e[i] = 1.0;
        let qe = a * Quaternion::from(e) * b;
        m.set_column(i, &qe.coords);
    }
    m
}

/// Index ranges of the blocks of p (see [`crate::control`]).
struct Layout {
    trans: std::ops::Range<usize>,
    rot: std::ops::Range<usize>,
    tau: std::ops::Range<usize>,
    tf: usize,
}

fn layout(par: &Parametrisation) -> Layout {
    let (tau, tf) = (par.tau_index(), par.tf_index());
    let rot = 3 * (par.poly_degree + 1);
    Layout { trans: 0..rot, rot: rot..tau, tau: tau..tau + 3, tf }
}

/// Integration tolerances of the guidance shots: (m, m/s, quaternion, rad/s) absolute, 1e-10 relative.
pub fn shot_tolerances() -> Tolerances<N> {
    tolerances(1e-10, [1e-4, 1e-9, 1e-11, 1e-13])
}

/// Terminal attitude rows of eq. (24) (the H or vector rows, then δω_ε) at the 26-state `s`, with their
/// Jacobians w.r.t. p through the chaser sensitivities `sens`, and their tolerances.
fn attitude_rows(term: &Terminal, s: &State, sens: &DMatrix<f64>) -> (Vec<f64>, Vec<DVector<f64>>, Vec<f64>) {
    let (dq_d, dw_d) = term.attitude.expect("attitude rows need a terminal attitude");
    let (mut rows, mut jac, mut tols) = (Vec::new(), Vec::new(), Vec::new());
    let q_t = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
    let q_c: Vector4<f64> = s.fixed_rows::<4>(idx::Q_C).into_owned();
    let m = error_quaternion_map(&q_t, &dq_d);
    let qe = m * q_c;
    let dq_sens = sens.rows(6, 4).into_owned();
    match term.form {
        AttitudeForm::Scalar => {
            // H = 1 − δq_ε4² evaluated as |δq_ε,v|²/|δq_ε|² (equal on the unit sphere, free of the
            // cancellation of 1 − w² near the solution).
            let (v2, n2) = (qe.xyz().norm_squared(), qe.norm_squared());
            rows.push(v2 / n2);
            let mut dv2 = Vector4::zeros();
            dv2.fixed_rows_mut::<3>(0).copy_from(&(qe.xyz() * 2.0));
            let g = m.transpose() * (dv2 / n2 - qe * (2.0 * v2 / (n2 * n2)));
            jac.push(dq_sens.transpose() * DVector::from_column_slice(g.as_slice()));
            tols.push(TOL_H);
        }
        AttitudeForm::Vector => {
            let sign = if qe[3] < 0.0 { -1.0 } else { 1.0 };
            for k in 0..3 {
                rows.push(sign * qe[k]);
                let g = m.row(k).transpose() * sign;
                jac.push(dq_sens.transpose() * DVector::from_column_slice(g.as_slice()));
                tols.push(TOL_QV);
            }
        }
    }
    // δω = ω_C − R(q_C)ᵀ (R(q_T) ω_T).
    let w_ti = q_t.to_rotation_matrix() * s.fixed_rows::<3>(idx::W_T).into_owned();
    let (rot, d_rot) = rotate_back(&q_c, &w_ti);
    let dw = s.fixed_rows::<3>(idx::W_C).into_owned() - rot - dw_d;
    let d_rot_dp = DMatrix::from_column_slice(3, 4, d_rot.as_slice()) * &dq_sens;
    for k in 0..3 {
        rows.push(dw[k]);
        jac.push(sens.row(10 + k).transpose() - d_rot_dp.row(k).transpose());
        tols.push(TOL_W);
    }
    (rows, jac, tols)
}

/// The NLP of a phase, as an [`sqp::Problem`] over the scaled free parameters.
pub struct Nlp<'a> {
    pub plant: &'a Plant,
    pub prob: &'a PhaseProblem,
    /// Indices of the free entries of p, their scales, and the full p with the fixed entries.
    free: Vec<usize>,
    scale: Vec<f64>,
    base: Vec<f64>,
    cost_scale: f64,
    samples: Vec<f64>,
    pub propagations: usize,
    /// Integrator steps of the shots so far (a failed propagation counts its step limit) and their budget.
    pub steps: usize,
    budget: usize,
}

impl<'a> Nlp<'a> {
    pub fn new(plant: &'a Plant, prob: &'a PhaseProblem) -> Result<Self, GuidanceError> {
        prob.par.validate()?;
        if !(prob.tof > 0.0 && prob.tof.is_finite()) {
            return Err(GuidanceError::problem_in("time of flight", prob.tof, "s", "must be finite and > 0"));
        }
        if let Some(c) = prob.path.corridor {
            if !(c.radius > 0.0) {
                return Err(GuidanceError::problem_in("corridor radius", c.radius, "m", "must be > 0"));
            }
            if !(c.axis.norm() > 0.0) {
                return Err(GuidanceError::problem("corridor axis", c.axis, "must be non-zero"));
            }
        }
        if let Some(v) = prob.path.speed_max {
            if !(v > 0.0) {
                return Err(GuidanceError::problem_in("speed limit", v, "m/s", "must be > 0"));
            }
        }
        if let Some(k) = prob.s0.iter().position(|v| !v.is_finite()) {
            return Err(GuidanceError::problem(format!("initial state[{k}]"), prob.s0[k], "must be finite"));
        }
        let par = &prob.par;
        let n = par.n();
        let lay = layout(par);
        // Scales: the constant acceleration that covers the initial position error in t_f, and the angular
        // acceleration that turns 1 mrad (or the initial attitude error) in t_f.
        let (x_d, v_d) = desired(plant, prob.t0, &prob.s0, &prob.terminal);
        let dx = (prob.s0.fixed_rows::<3>(idx::X) - x_d).norm()
            + (prob.s0.fixed_rows::<3>(idx::XDOT) - v_d).norm() * prob.tof;
        let tf2 = prob.tof * prob.tof;
        let s_a = (4.0 * dx.max(1.0) / tf2 / par.a_max).max(1e-12);
        // Attitude to turn: the initial error from δq_d plus the relative rate over the arc (≥ 10 mrad).
        let dth = prob.terminal.attitude.map_or(0.0, |(dq_d, _)| {
            let q = |i| from_xyzw(&prob.s0.fixed_rows::<4>(i).into_owned());
            let dw = (prob.s0.fixed_rows::<3>(idx::W_C)
                - cislunar::relative::target_to_chaser(&(q(idx::Q_T).inverse() * q(idx::Q_C)))
                    * prob.s0.fixed_rows::<3>(idx::W_T))
            .norm();
            cislunar::attitude::angle(&(q(idx::Q_T).inverse() * q(idx::Q_C) * dq_d.inverse())) + dw * prob.tof
        });
        let s_r = (4.0 * dth.max(1e-2) / tf2 / par.alpha_max).max(1e-12);
        let mut free = Vec::new();
        let mut scale = Vec::new();
        for i in lay.trans.clone() {
            free.push(i);
            scale.push(s_a);
        }
        if prob.terminal.attitude.is_some() {
            for i in lay.rot.clone() {
                free.push(i);
                scale.push(s_r);
            }
            for i in lay.tau.clone() {
                free.push(i);
                scale.push(1.0);
            }
        }
        if prob.tof_free {
            free.push(lay.tf);
            scale.push(prob.tof);
        }
        let mut base = vec![0.0; n];
        for i in lay.tau.clone() {
            base[i] = std::f64::consts::PI;
        }
        base[lay.tf] = prob.tof;
        let cost_scale = 0.5 * 3.0 * s_a * s_a * prob.tof;
        let k = prob.path.nodes;
        if let Some(r) = prob.path.keep_out {
            if !(r > 0.0) {
                return Err(GuidanceError::problem_in("keep-out radius", r, "m", "must be > 0"));
            }
        }
        let samples = if prob.path.speed_max.is_some() || prob.path.corridor.is_some() || prob.path.keep_out.is_some() {
            (1..=k).map(|i| i as f64 / (k + 1) as f64).collect()
        } else {
            Vec::new()
        };
        Ok(Self { plant, prob, free, scale, base, cost_scale, samples, propagations: 0, steps: 0, budget: usize::MAX })
    }

    /// Limits the integrator steps of all shots of this NLP to `steps` (each shot also to
    /// [`MAX_SHOT_STEPS`]); once they are spent, [`Problem::exhausted`] stops the SQP.
    pub fn with_budget(mut self, steps: usize) -> Self {
        self.budget = steps;
        self
    }

    /// Full parameter vector of scaled free variables `y`.
    pub fn params(&self, y: &DVector<f64>) -> Vec<f64> {
        let mut p = self.base.clone();
        for (k, &i) in self.free.iter().enumerate() {
            p[i] = y[k] * self.scale[k];
        }
        p
    }

    /// Scaled free variables of a full parameter vector.
    pub fn scaled(&self, p: &[f64]) -> DVector<f64> {
        DVector::from_iterator(self.free.len(), self.free.iter().zip(&self.scale).map(|(&i, s)| p[i] / s))
    }

    fn shoot(&mut self, p: &[f64]) -> Result<Shot, GuidanceError> {
        self.propagations += 1;
        let max = MAX_SHOT_STEPS.min(self.budget.saturating_sub(self.steps));
        let shot = shooting::propagate_within(
            self.plant,
            &self.prob.par,
            p,
            self.prob.t0,
            &self.prob.s0,
            &self.samples,
            &shot_tolerances(),
            max,
        );
        self.steps += match &shot {
            Ok(s) => s.steps,
            // Where the integrator stopped is not reported: charge the limit, an upper bound.
            Err(GuidanceError::Propagation(_)) => max,
            Err(_) => 0,
        };
        shot
    }

    /// Terminal rows (unscaled) and their Jacobian w.r.t. the full p, from a shot.
    fn terminal(&self, p: &[f64], shot: &Shot) -> (DVector<f64>, DMatrix<f64>, Vec<f64>) {
        let term = &self.prob.terminal;
        let n = p.len();
        let tf = p[layout(&self.prob.par).tf];
        let t_f = self.prob.t0 + tf;
        let s = &shot.s_f;
        let sens = &shot.sens_f; // rows: x(3), ẋ(3), q_C(4), ω_C(3)
        let (x_d, v_d) = desired(self.plant, t_f, s, term);
        // ∂(x_d, ẋ_d)/∂t_f by a central difference along the target's own derivative.
        let ds = self.plant.derivative(t_f, s, &Control::default(), &Control::default());
        let h = 1.0;
        let (xp, vp) = desired(self.plant, t_f + h, &(s + ds * h), term);
        let (xm, vm) = desired(self.plant, t_f - h, &(s - ds * h), term);
        let (dxd, dvd) = ((xp - xm) / (2.0 * h), (vp - vm) / (2.0 * h));
        let mut rows: Vec<f64> = Vec::new();
        let mut jac: Vec<DVector<f64>> = Vec::new();
        let mut tols = Vec::new();
        let lay = layout(&self.prob.par);
        let tf_col = |d: f64, j: &mut DVector<f64>| {
            if self.prob.tof_free {
                j[lay.tf] -= d;
            }
        };
        for k in 0..3 {
            rows.push(s[idx::X + k] - x_d[k]);
            let mut j = sens.row(k).transpose();
            tf_col(dxd[k], &mut j);
            jac.push(j);
            tols.push(TOL_POS);
        }
        for k in 0..3 {
            rows.push(s[idx::XDOT + k] - v_d[k]);
            let mut j = sens.row(3 + k).transpose();
            tf_col(dvd[k], &mut j);
            jac.push(j);
            tols.push(TOL_VEL);
        }
        if term.attitude.is_some() {
            let (r, g, t) = attitude_rows(term, s, sens);
            let first = rows.len();
            rows.extend(&r);
            jac.extend(g);
            tols.extend(t);
            if self.prob.tof_free {
                // The target's attitude and rate move with t_f too (the chaser's motion is in sens_f already).
                let mut dt = ds;
                dt.rows_mut(idx::X, 13).fill(0.0);
                let (rp, _, _) = attitude_rows(term, &(s + dt * h), sens);
                let (rm, _, _) = attitude_rows(term, &(s - dt * h), sens);
                for k in 0..r.len() {
                    jac[first + k][lay.tf] += (rp[k] - rm[k]) / (2.0 * h);
                }
            }
        }
        let m = rows.len();
        let mut j = DMatrix::zeros(m, n);
        for (r, g) in jac.iter().enumerate() {
            j.set_row(r, &g.transpose());
        }
        (DVector::from_vec(rows), j, tols)
    }

    /// Path rows c ≤ 0 (scaled) with their Jacobian w.r.t. the full p.
    fn path(&self, shot: &Shot) -> (Vec<f64>, Vec<DVector<f64>>) {
        let pc = &self.prob.path;
        let (mut c, mut j) = (Vec::new(), Vec::new());
        for (_, s, sens) in &shot.samples {
            let x: Vector3<f64> = s.fixed_rows::<3>(idx::X).into_owned();
            let xd: Vector3<f64> = s.fixed_rows::<3>(idx::XDOT).into_owned();
            let (bx, bv) = body_relative(s);
            let sx = sens.rows(0, 3).into_owned();
            let sv = sens.rows(3, 3).into_owned();
            let to_d = |m: &Matrix3<f64>| DMatrix::from_column_slice(3, 3, m.as_slice());
            if let Some(vmax) = pc.speed_max {
                let v = bx * x + bv * xd;
                c.push((v.norm_squared() - vmax * vmax) / SCALE_PATH_VEL);
                let dv = to_d(&bx) * &sx + to_d(&bv) * &sv;
                j.push(dv.transpose() * DVector::from_column_slice(v.as_slice()) * (2.0 / SCALE_PATH_VEL));
            }
            if let Some(cor) = pc.corridor {
                let at = bv; // MCI → target body
                let a = cor.axis.normalize();
                let proj = Matrix3::identity() - a * a.transpose();
                let e = proj * (at * x - cor.origin);
                c.push((e.norm_squared() - cor.radius * cor.radius) / SCALE_PATH_POS);
                let de = to_d(&(proj * at)) * &sx;
                j.push(de.transpose() * DVector::from_column_slice(e.as_slice()) * (2.0 / SCALE_PATH_POS));
            }
            if let Some(r) = pc.keep_out {
                // R − |x| ≤ 0 in metres: the norm's linearisation is exact along the line of sight (that of
                // |x|² would forbid the first steps from far away from reaching the sphere).
                let xn = x.norm();
                c.push(r - xn);
                j.push(sx.transpose() * DVector::from_column_slice((x / xn).as_slice()) * -1.0);
            }
        }
        (c, j)
    }

    /// Evaluates everything at full p (unscaled defects and the scaled SQP data).
    fn evaluate(&mut self, p: &[f64]) -> Result<(Eval, Shot, Defects), GuidanceError> {
        let shot = self.shoot(p)?;
        let (f, g, _) = self.prob.par.objective(p);
        let (ce, je, tols) = self.terminal(p, &shot);
        let (mut ci, mut ji) = self.path(&shot);
        let (cb, jb) = self.prob.par.bound_constraints(p, self.prob.bound_nodes);
        ci.extend(cb.iter());
        for r in 0..jb.nrows() {
            ji.push(jb.row(r).transpose());
        }
        let nf = self.free.len();
        let sel = |row: &DVector<f64>| {
            DVector::from_iterator(nf, self.free.iter().zip(&self.scale).map(|(&i, s)| row[i] * s))
        };
        let grad = sel(&g) / self.cost_scale;
        let mut j_eq = DMatrix::zeros(ce.len(), nf);
        let mut c_eq = DVector::zeros(ce.len());
        for r in 0..ce.len() {
            let scale = tols[r] / ROW_TOL;
            c_eq[r] = ce[r] / scale;
            j_eq.set_row(r, &(sel(&je.row(r).transpose()) / scale).transpose());
        }
        let mut j_in = DMatrix::zeros(ci.len(), nf);
        for (r, row) in ji.iter().enumerate() {
            j_in.set_row(r, &sel(row).transpose());
        }
        let c_in = DVector::from_vec(ci);
        let mut d = Defects { path: c_in.iter().fold(0.0_f64, |a, b| a.max(*b)), ..Defects::default() };
        d.pos = ce.rows(0, 3).norm();
        d.vel = ce.rows(3, 3).norm();
        if self.prob.terminal.attitude.is_some() {
            let na = ce.len() - 9;
            d.att = ce.rows(6, na).norm();
            d.rate = ce.rows(6 + na, 3).norm();
        }
        Ok((Eval { f: f / self.cost_scale, grad, c_eq, j_eq, c_in, j_in }, shot, d))
    }
}

impl Problem for Nlp<'_> {
    type Error = GuidanceError;

    fn n(&self) -> usize {
        self.free.len()
    }

    fn bounds(&self) -> (DVector<f64>, DVector<f64>) {
        let lay = layout(&self.prob.par);
        let nf = self.free.len();
        let (mut lo, mut hi) = (DVector::zeros(nf), DVector::zeros(nf));
        for (k, &i) in self.free.iter().enumerate() {
            let (l, h) = if lay.tau.contains(&i) {
                (0.25, 4.0 * std::f64::consts::PI)
            } else if i == lay.tf {
                (0.1 * self.prob.tof, 10.0 * self.prob.tof)
            } else {
                // A coefficient beyond ±2 gives |u| > 1 somewhere for any basis used here.
                (-2.0, 2.0)
            };
            lo[k] = l / self.scale[k];
            hi[k] = h / self.scale[k];
        }
        (lo, hi)
    }

    fn eval(&mut self, y: &DVector<f64>) -> Result<Eval, GuidanceError> {
        let p = self.params(y);
        self.evaluate(&p).map(|e| e.0)
    }

    fn exhausted(&self) -> Option<GuidanceError> {
        (self.steps >= self.budget).then_some(GuidanceError::StepBudget { steps: self.steps, budget: self.budget })
    }

    fn hessian0(&self, y: &DVector<f64>) -> DMatrix<f64> {
        let p = self.params(y);
        let (_, _, h) = self.prob.par.objective(&p);
        let nf = self.free.len();
        let mut b = DMatrix::zeros(nf, nf);
        for (a, &i) in self.free.iter().enumerate() {
            for (c, &k) in self.free.iter().enumerate() {
                b[(a, c)] = h[(i, k)] * self.scale[a] * self.scale[c] / self.cost_scale;
            }
        }
        // The objective has no curvature in τ (and t_f) where the Fourier coefficients vanish: give those
        // directions the mean curvature of the others, so the first steps in them stay O(1).
        let lay = layout(&self.prob.par);
        let (mut sum, mut cnt) = (0.0, 0);
        for (a, &i) in self.free.iter().enumerate() {
            if i < lay.tau.start {
                sum += b[(a, a)];
                cnt += 1;
            }
        }
        let mean = if cnt > 0 { sum / cnt as f64 } else { 1.0 };
        for (a, &i) in self.free.iter().enumerate() {
            if i >= lay.tau.start {
                b[(a, a)] = b[(a, a)].max(mean);
            }
        }
        b
    }
}

/// Solver settings of a phase solve.
#[derive(Debug, Clone)]
pub struct SolveOptions {
    pub sqp: Options,
    /// Extra seeded random starts after the deterministic one fails (paper §3.1.2: random normal guesses).
    pub starts: usize,
    pub seed: u64,
    /// Integrator steps of the whole solve (all attempts and their shots); the attempt under way when they are
    /// spent ends with [`Status::Exhausted`], later ones are not started (docs/guidance_bounds.md).
    pub max_steps: usize,
}

/// Default [`SolveOptions::max_steps`]: ~5× the largest solve of the nominal mission (53 024 steps, three
/// attempts), about 40 s of shots on the 2-core development machine (docs/guidance_bounds.md).
pub const MAX_SOLVE_STEPS: usize = 250_000;

impl Default for SolveOptions {
    fn default() -> Self {
        // KKT 1e-6 (scaled): the integration noise floor of the gradients is ~1e-8, where BFGS then drifts.
        Self {
            sqp: Options { max_iter: 60, tol_con: ROW_TOL, tol_kkt: 1e-6, ..Options::default() },
            starts: 3,
            seed: 1,
            max_steps: MAX_SOLVE_STEPS,
        }
    }
}

/// Solves a phase from the warm start `p0` (or zeros) and, until an attempt both converges and is feasible:
/// with the scalar attitude constraint, the same start with the vector form (H = |δq_ε,v|² has a vanishing
/// gradient at the solution, so SQP converges only linearly on it and can stall from large attitude errors;
/// see BENCHMARKS.md), then seeded random guesses with the configured form (paper §3.1.2). Returns the first
/// converged feasible attempt, else the cheapest feasible one, else the least-violating one. Defects are those
/// of the configured problem from a fresh shot at the returned parameters (never the solver's word alone;
/// docs/dependencies.md §SQP). Bounded by `opts.max_steps` integrator steps (plus the check shot of the attempt
/// that spends them): no attempt starts once they are spent, and if none gave a plan by then the error is
/// [`GuidanceError::StepBudget`].
pub fn solve(
    plant: &Plant,
    prob: &PhaseProblem,
    p0: Option<&[f64]>,
    opts: &SolveOptions,
) -> Result<Solution, GuidanceError> {
    let mut check = Nlp::new(plant, prob)?;
    let first = match p0 {
        Some(p) if p.len() == prob.par.n() => check.scaled(p),
        Some(p) => {
            return Err(GuidanceError::problem(
                "warm start length",
                p.len(),
                format!("must be the parametrisation's {} parameters", prob.par.n()),
            ))
        }
        None => DVector::zeros(check.n()),
    };
    let mut vector = prob.clone();
    vector.terminal.form = AttitudeForm::Vector;
    let mut attempts: Vec<(&PhaseProblem, DVector<f64>)> = vec![(prob, first.clone())];
    if prob.terminal.form == AttitudeForm::Scalar && prob.terminal.attitude.is_some() {
        attempts.push((&vector, first));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    for _ in 0..opts.starts {
        let y = DVector::from_iterator(
            check.n(),
            (0..check.n()).map(|_| 0.3 * Distribution::<f64>::sample(&StandardNormal, &mut rng)),
        );
        attempts.push((prob, keep_tau(&check, y)));
    }
    let mut best: Option<Solution> = None;
    let (mut starts, mut propagations, mut steps) = (0, 0, 0);
    let mut last_error = None;
    for (pr, y0) in attempts {
        if steps + check.steps >= opts.max_steps {
            last_error = Some(GuidanceError::StepBudget { steps: steps + check.steps, budget: opts.max_steps });
            break;
        }
        let mut nlp = Nlp::new(plant, pr)?.with_budget(opts.max_steps - steps - check.steps);
        starts += 1;
        let r = sqp::solve(&mut nlp, &y0, &opts.sqp);
        propagations += nlp.propagations;
        steps += nlp.steps;
        let p = nlp.params(&r.x);
        let (shot, d) = match check.evaluate(&p) {
            Ok((_, shot, d)) => (shot, d),
            Err(e) => {
                last_error = Some(e);
                continue;
            }
        };
        let (f, _, _) = prob.par.objective(&p);
        let sol = Solution {
            dv: prob.par.delta_v(&p),
            p,
            t0: prob.t0,
            cost: f,
            converged: r.status == Status::Converged,
            feasible: accept(&d, &prob.terminal),
            status: r.status,
            form: pr.terminal.form,
            iterations: r.iterations,
            propagations: 0,
            defects: d,
            s_f: shot.s_f.as_slice().to_vec(),
            starts: 0,
            steps: 0,
        };
        let better = match &best {
            None => true,
            Some(b) if sol.feasible != b.feasible => sol.feasible,
            Some(b) if sol.feasible => (sol.converged, -sol.cost) > (b.converged, -b.cost),
            Some(b) => violation(&sol.defects) < violation(&b.defects),
        };
        if better {
            best = Some(sol);
        }
        if best.as_ref().is_some_and(|b| b.converged && b.feasible) {
            break;
        }
    }
    let mut b = match (best, last_error) {
        (Some(b), _) => b,
        (None, Some(e @ GuidanceError::StepBudget { .. })) => return Err(e),
        (None, Some(last)) => return Err(GuidanceError::NoEvaluableAttempt { attempts: starts, last: Box::new(last) }),
        (None, None) => unreachable!("every attempt either yields a solution or records its error"),
    };
    b.propagations = propagations + check.propagations;
    b.starts = starts;
    b.steps = steps + check.steps;
    Ok(b)
}

/// Random starts keep τ at its default (the Fourier frequencies are not sign-symmetric).
fn keep_tau(nlp: &Nlp, mut y: DVector<f64>) -> DVector<f64> {
    let lay = layout(&nlp.prob.par);
    for (k, &i) in nlp.free.iter().enumerate() {
        if lay.tau.contains(&i) || i == lay.tf {
            y[k] = nlp.base[i] / nlp.scale[k];
        }
    }
    y
}

fn violation(d: &Defects) -> f64 {
    d.pos / TOL_POS + d.vel / TOL_VEL + d.att / TOL_H.max(TOL_QV) + d.rate / TOL_W + d.path.max(0.0)
}

/// Acceptance of a solution on its unscaled defects: 10× the row tolerances (the SQP stops at `tol_con` of
/// the scaled rows) and no path or bound violation beyond 1 % of a row scale.
pub fn accept(d: &Defects, term: &Terminal) -> bool {
    let att_tol = match term.form {
        AttitudeForm::Scalar => TOL_H,
        AttitudeForm::Vector => TOL_QV,
    };
    d.pos <= 10.0 * TOL_POS
        && d.vel <= 10.0 * TOL_VEL
        && d.att <= 10.0 * att_tol
        && d.rate <= 10.0 * TOL_W
        && d.path <= 1e-2
}

/// Applies the plan's control at FMU time `t` (zero outside the arc).
pub fn command(par: &Parametrisation, sol: &Solution, t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let tf = sol.p[layout(par).tf];
    let tau = t - sol.t0;
    if !(0.0..=tf).contains(&tau) {
        return (Vector3::zeros(), Vector3::zeros());
    }
    par.eval(&sol.p, tau)
}
