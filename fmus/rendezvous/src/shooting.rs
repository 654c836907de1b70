//! Controlled FER4BP 6-DOF propagation of target and chaser (eqs. 15–16) with the sensitivities of the chaser's
//! 13 states to the control parameters `p` of [`crate::control`].
//!
//! The chaser alone is controlled: `a_C` (MCI) is added to ẍ and `α_C` (body) to ω̇_C; the target coasts. The
//! sensitivity S = ∂[x, ẋ, q_C, ω_C]/∂p (13×n) obeys `Ṡ = A S + B` with S(t₀) = 0, A = ∂f_C/∂(chaser 13)
//! analytic ([`chaser_jacobian`]) and B = [0; ∂a_C/∂p; 0; ∂α_C/∂p] from [`Parametrisation::jacobian`].
//!
//! The augmented state is one fixed-size vector `[26-state, S column-major with N_MAX columns]`, N_MAX = 43
//! the largest [`Parametrisation::n`]: the hand DOP853 needs a compile-time size, and padding the unused
//! columns (zero forever) costs less than a generic dispatch over every (d, K). The target's 13 states are
//! carried along because the chaser's dynamics need them. Error control acts on the 26 physical states only
//! (sensitivity tolerances 1e30, as in `cislunar::targeting`); their tolerances are scaled by √(26/N_AUG) so
//! that the RMS error norm over N_AUG components accepts exactly the steps the 26-state norm would.
//! Shadow boundaries are not located as in `Plant::propagate` (the eclipse kink of SRP is left to the step
//! control). The quaternions are renormalised only in the returned states, never during integration.
//!
//! Every shot is bounded: at most [`MAX_SHOT_STEPS`] integrator steps (or fewer, [`propagate_within`]), else
//! `IntegrationError::TooManySteps` (docs/guidance_bounds.md).

use crate::control::Parametrisation;
use crate::error::GuidanceError;
use cislunar::attitude::from_xyzw;
use cislunar::integrate::{Control as Step, Dop853, Tolerances};
use cislunar::plant::{idx, Control, Model, Plant, State, N};
use cislunar::variational::Fer4bp;
use nalgebra::{DMatrix, Matrix3, Matrix3x4, Matrix4, SMatrix, SVector, Vector3, Vector4};
use std::cell::Cell;

/// Integrator steps (accepted + rejected) one shot may take. The step count grows with the chaser's rate times
/// t_f: a 1 h shot of the default closing takes ~40 steps, the largest shot of the nominal mission (`harness run`,
/// an SQP trial point that spins the chaser up) 31 812, a shot from a 2.15 rad/s tumble ~10 000 and one of the
/// 135° attitude error of docs/guidance_bounds.md grew past 110 000 (docs/guidance_bounds.md).
pub const MAX_SHOT_STEPS: usize = 100_000;
/// Largest number of parameters (d = 3, K = 4).
pub const N_MAX: usize = 43;
/// Chaser states whose sensitivities are carried: [x, ẋ, q_C, ω_C].
pub const NC: usize = 13;
/// Augmented state size.
pub const N_AUG: usize = N + NC * N_MAX;
type Aug = SVector<f64, N_AUG>;
type Sens = SMatrix<f64, NC, N_MAX>;

/// Result of one shot.
#[derive(Debug, Clone)]
pub struct Shot {
    /// 26-state at t₀ + t_f (quaternions renormalised).
    pub s_f: State,
    /// ∂[x, ẋ, q_C, ω_C](t₀ + t_f)/∂p (13×n); the t_f column includes the state derivative at the end.
    pub sens_f: DMatrix<f64>,
    /// (time, 26-state, 13×n sensitivity) at t₀ + frac·t_f for each requested fraction, in the given order;
    /// the t_f column includes frac·(chaser state derivative).
    pub samples: Vec<(f64, State, DMatrix<f64>)>,
    /// Right-hand-side evaluations, dense output included.
    pub rhs_evals: usize,
    /// Integrator steps, accepted and rejected.
    pub steps: usize,
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    v.cross_matrix()
}

/// ∂(Rᵀ d)/∂q for unit q = [v, s] (scalar-last) and a fixed inertial vector d, projected on the tangent space
/// of the unit sphere (the plant normalises q before rotating).
fn rotate_to_body_gradient(q: &Vector4<f64>, d: &Vector3<f64>) -> Matrix3x4<f64> {
    let v = q.xyz();
    let s = q[3];
    let dv =
        (v * d.transpose() - d * v.transpose()) * 2.0 + Matrix3::identity() * (2.0 * v.dot(d)) + skew(d) * (2.0 * s);
    let ds = d * (2.0 * s) - v.cross(d) * 2.0;
    let mut g = Matrix3x4::zeros();
    g.fixed_columns_mut::<3>(0).copy_from(&dv);
    g.set_column(3, &ds);
    g * (Matrix4::identity() - q * q.transpose())
}

/// ∂τ/∂ρ of the gravity-gradient torque τ = 3μ/|ρ|⁵ ρ × Jρ.
fn gravity_gradient_jacobian(mu: f64, rho: &Vector3<f64>, j: &Matrix3<f64>) -> Matrix3<f64> {
    let r2 = rho.norm_squared();
    let k = 3.0 * mu / (r2 * r2 * r2.sqrt());
    let jr = j * rho;
    (skew(rho) * j - skew(&jr)) * k - rho.cross(&jr) * rho.transpose() * (5.0 * k / r2)
}

/// A = ∂f_C/∂[x, ẋ, q_C, ω_C] (13×13) of the plant's chaser equations at FMU time `t`.
///
/// Translation: ∂ẍ/∂x = G(r_C) (gravity and SRP gradient, [`Fer4bp::accel_gradient`] of `chaser_plant`,
/// whose `target` is the chaser). Attitude: eq. (4) in q and ω, Euler's eq. (3) in ω, and the external torque in
/// q (gravity gradient of Moon, Earth, Sun and the SRP torque) and in x (gravity gradient; the SRP torque's
/// dependence on x, through a force that varies on the 1 AU scale, is left out).
pub fn chaser_jacobian(plant: &Plant, chaser_plant: &Plant, t: f64, s: &State) -> SMatrix<f64, NC, NC> {
    let b = plant.bodies(t);
    let r_c = s.fixed_rows::<3>(idx::R_T) + s.fixed_rows::<3>(idx::X);
    let q: Vector4<f64> = s.fixed_rows::<4>(idx::Q_C).into_owned();
    let w: Vector3<f64> = s.fixed_rows::<3>(idx::W_C).into_owned();
    let (qn, qnorm) = (q.normalize(), q.norm());
    let sc = &plant.chaser;
    let j = &sc.inertia;
    let j_inv = j.try_inverse().unwrap_or_else(Matrix3::zeros);
    let to_body = from_xyzw(&q).inverse().to_rotation_matrix().into_inner();
    let mut a = SMatrix::<f64, NC, NC>::zeros();
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
    a.fixed_view_mut::<3, 3>(3, 0).copy_from(&Fer4bp { plant: chaser_plant }.accel_gradient(&r_c, &b));
    // Eq. (4): q̇ = ½ [s ω + v × ω; −v·ω].
    let (v, qs) = (q.xyz(), q[3]);
    a.fixed_view_mut::<3, 3>(6, 6).copy_from(&(skew(&w) * -0.5));
    a.fixed_view_mut::<3, 1>(6, 9).copy_from(&(w * 0.5));
    a.fixed_view_mut::<1, 3>(9, 6).copy_from(&(w.transpose() * -0.5));
    a.fixed_view_mut::<3, 3>(6, 10).copy_from(&((Matrix3::identity() * qs + skew(&v)) * 0.5));
    a.fixed_view_mut::<1, 3>(9, 10).copy_from(&(v.transpose() * -0.5));
    // Eq. (3): ω̇ = J⁻¹(τ − ω × Jω).
    a.fixed_view_mut::<3, 3>(10, 10).copy_from(&(j_inv * (skew(&(j * w)) - skew(&w) * j)));
    let mut dtau_dq = Matrix3x4::zeros();
    let mut dtau_dx = Matrix3::zeros();
    if plant.switches.gravity_gradient {
        let (mu_e, mu_m) = plant.gm();
        let mut bodies = vec![(mu_m, r_c), (mu_e, r_c - b.earth)];
        if plant.switches.sun_gravity {
            bodies.push((cislunar::constants::GM_SUN, r_c - b.sun));
        }
        for (mu, d) in bodies {
            let g = gravity_gradient_jacobian(mu, &(to_body * d), j);
            dtau_dq += g * rotate_to_body_gradient(&qn, &d) / qnorm;
            dtau_dx += g * to_body;
        }
    }
    if plant.switches.srp_torque && plant.switches.srp {
        let a_srp = plant.srp(&r_c, sc, &b);
        dtau_dq += skew(&sc.cp) * rotate_to_body_gradient(&qn, &(a_srp * sc.mass)) / qnorm;
    }
    a.fixed_view_mut::<3, 4>(10, 6).copy_from(&(j_inv * dtau_dq));
    a.fixed_view_mut::<3, 3>(10, 0).copy_from(&(j_inv * dtau_dx));
    a
}

/// The chaser rows [x, ẋ, q_C, ω_C] of a 26-state (or of its derivative).
fn chaser_rows(s: &State) -> SVector<f64, NC> {
    s.fixed_rows::<NC>(idx::X).into_owned()
}

fn renormalised(mut s: State) -> State {
    for qi in [idx::Q_T, idx::Q_C] {
        let q = s.fixed_rows::<4>(qi).normalize();
        s.fixed_rows_mut::<4>(qi).copy_from(&q);
    }
    s
}

/// Propagates target and chaser from FMU time `t0` (state `s0`) to `t0 + t_f` under the chaser control
/// `par.eval(p, t − t0)`, with the sensitivities of the chaser's 13 states to `p`. `samples` are fractions of
/// t_f in [0, 1] where states and sensitivities are also returned (from the dense output: they do not alter the
/// integration). `tol` are the 26-state tolerances (e.g. `cislunar::plant::tolerances`). FER4BP only. At most
/// [`MAX_SHOT_STEPS`] integrator steps.
pub fn propagate(
    plant: &Plant,
    par: &Parametrisation,
    p: &[f64],
    t0: f64,
    s0: &State,
    samples: &[f64],
    tol: &Tolerances<N>,
) -> Result<Shot, GuidanceError> {
    propagate_within(plant, par, p, t0, s0, samples, tol, MAX_SHOT_STEPS)
}

/// [`propagate`] with at most `max_steps` integrator steps (accepted + rejected): a shot that needs more fails
/// with `GuidanceError::Propagation(IntegrationError::TooManySteps { t, max })` after that many steps.
#[allow(clippy::too_many_arguments)]
pub fn propagate_within(
    plant: &Plant,
    par: &Parametrisation,
    p: &[f64],
    t0: f64,
    s0: &State,
    samples: &[f64],
    tol: &Tolerances<N>,
    max_steps: usize,
) -> Result<Shot, GuidanceError> {
    par.validate()?;
    let n = par.n();
    if p.len() != n {
        return Err(GuidanceError::problem("p length", p.len(), format!("the parametrisation needs {n}")));
    }
    if plant.model != Model::Fer4bp {
        let model = crate::error::Value::Text(format!("{:?}", plant.model));
        return Err(GuidanceError::problem("plant model", model, "shooting needs the Fer4bp model"));
    }
    let tf = p[par.tf_index()];
    if !(tf > 0.0 && tf.is_finite()) {
        return Err(GuidanceError::problem_in("t_f", tf, "s", "must be finite and > 0"));
    }
    if let Some(f) = samples.iter().find(|f| !(**f >= 0.0 && **f <= 1.0)) {
        return Err(GuidanceError::problem("sample fraction", *f, "must be in [0, 1]"));
    }
    plant.check_span(t0, t0 + tf)?;
    let chaser_plant =
        Plant::new(plant.model, plant.epoch, plant.ephemeris.clone(), plant.chaser, plant.chaser, plant.switches)?;

    let evals = Cell::new(0usize);
    let control = |t: f64| {
        let (a, alpha) = par.eval(p, t - t0);
        Control { a, alpha }
    };
    let rhs = |t: f64, y: &Aug| -> Aug {
        evals.set(evals.get() + 1);
        let s: State = y.fixed_rows::<N>(0).into_owned();
        let mut out = Aug::zeros();
        out.fixed_rows_mut::<N>(0).copy_from(&plant.derivative(t, &s, &Control::default(), &control(t)));
        let sens = Sens::from_column_slice(&y.as_slice()[N..]);
        let mut ds = chaser_jacobian(plant, &chaser_plant, t, &s) * sens;
        let (ja, jw) = par.jacobian(p, t - t0);
        for c in 0..n {
            for i in 0..3 {
                ds[(3 + i, c)] += ja[(i, c)];
                ds[(10 + i, c)] += jw[(i, c)];
            }
        }
        out.as_mut_slice()[N..].copy_from_slice(ds.as_slice());
        out
    };
    // Sensitivity at time t of the state at t0 + frac·t_f: the t_f column picks up frac·ẏ_C.
    let sensitivity = |t: f64, y: &Aug, frac: f64| -> DMatrix<f64> {
        let s: State = y.fixed_rows::<N>(0).into_owned();
        let mut m = DMatrix::from_column_slice(NC, N_MAX, &y.as_slice()[N..]).columns(0, n).into_owned();
        let ydot = chaser_rows(&plant.derivative(t, &s, &Control::default(), &control(t)));
        let mut col = m.column_mut(par.tf_index());
        col += DMatrix::from_column_slice(NC, 1, ydot.as_slice()) * frac;
        m
    };

    let scale = (N as f64 / N_AUG as f64).sqrt();
    let mut atol = Aug::repeat(1e30);
    atol.fixed_rows_mut::<N>(0).copy_from(&(tol.atol * scale));
    let mut ode = Dop853::new(Tolerances { rtol: tol.rtol * scale, atol });
    ode.max_steps = max_steps;
    let mut y0 = Aug::zeros();
    y0.fixed_rows_mut::<N>(0).copy_from(s0);

    let t1 = t0 + tf;
    let mut order: Vec<usize> = (0..samples.len()).collect();
    order.sort_by(|&a, &b| samples[a].total_cmp(&samples[b]));
    let mut found: Vec<Option<(f64, State, DMatrix<f64>)>> = vec![None; samples.len()];
    let mut next = 0;
    while next < order.len() && samples[order[next]] == 0.0 {
        found[order[next]] = Some((t0, renormalised(*s0), sensitivity(t0, &y0, 0.0)));
        next += 1;
    }
    let (y1, stats) = ode
        .propagate_observed(&rhs, t0, y0, t1, |step| {
            if next < order.len() && t0 + samples[order[next]] * tf <= step.t1 {
                let dense = step.dense();
                while next < order.len() {
                    let frac = samples[order[next]];
                    let t = if frac == 1.0 { t1 } else { t0 + frac * tf };
                    if t > step.t1 {
                        break;
                    }
                    let y = if t == step.t1 { step.y1 } else { dense.eval(t) };
                    found[order[next]] =
                        Some((t, renormalised(y.fixed_rows::<N>(0).into_owned()), sensitivity(t, &y, frac)));
                    next += 1;
                }
            }
            Step::Continue
        })
        .map_err(GuidanceError::Propagation)?;
    let sens_f = sensitivity(t1, &y1, 1.0);
    Ok(Shot {
        s_f: renormalised(y1.fixed_rows::<N>(0).into_owned()),
        sens_f,
        samples: found.into_iter().map(|s| s.expect("every sample lies in [t0, t0 + t_f]")).collect(),
        rhs_evals: evals.get(),
        steps: stats.accepted + stats.rejected,
    })
}
