//! CR3BP symmetric periodic orbits (paper §2.3; docs/constants.md §NRHO): xz-plane single shooting and
//! natural-parameter continuation in z₀ to a prescribed period.
//!
//! An orbit symmetric about the xz-plane starts at `(x₀, 0, z₀, 0, ẏ₀, 0)` and is periodic when the next y = 0
//! crossing (at t = T/2) is perpendicular: ẋ = ż = 0. With z₀ fixed, `(x₀, ẏ₀)` are corrected by Newton with
//! the crossing-time variation included: `δ(ẋ, ż) = [Φ_{(3,5),(0,4)} − (ẍ, z̈)ᵀ Φ_{1,(0,4)}/ẏ] δ(x₀, ẏ₀)`.

use crate::cr3bp::{self, PeriodicOrbit, LU, MU};
use crate::integrate::{Control, Dop853, IntegrationError, Tolerances};
use crate::variational::{self, pack, unpack, Augmented};
use nalgebra::{Matrix2, Matrix6, Vector2, Vector6};

/// Why a correction or continuation failed; every variant carries the last residual.
#[derive(Debug, Clone, PartialEq)]
pub enum CorrectorError {
    /// Newton did not reach the tolerance within the iteration limit.
    NotConverged { iterations: usize, residual: f64 },
    /// No y = 0 crossing was found within the search span (the guess is not near a symmetric orbit).
    NoCrossing { t_max: f64, residual: f64 },
    /// The propagation failed.
    Integration { error: IntegrationError, residual: f64 },
    /// The continuation could not bracket or reach the requested period.
    Continuation { target_period: f64, last_period: f64, residual: f64 },
}

impl std::fmt::Display for CorrectorError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotConverged { iterations, residual } => {
                write!(f, "symmetric corrector did not converge in {iterations} iterations (last residual |(ẋ, ż)| = {residual:e})")
            }
            Self::NoCrossing { t_max, residual } => {
                write!(f, "no xz-plane crossing within t = {t_max} (last residual {residual:e}): guess too far from a symmetric orbit")
            }
            Self::Integration { error, residual } => write!(f, "propagation failed: {error} (last residual {residual:e})"),
            Self::Continuation { target_period, last_period, residual } => write!(
                f,
                "continuation did not reach period {target_period} (last period {last_period}, last residual {residual:e})"
            ),
        }
    }
}

impl std::error::Error for CorrectorError {}

/// Corrector settings.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Convergence tolerance on |(ẋ, ż)| at the crossing (non-dimensional).
    pub tol: f64,
    pub max_iterations: usize,
    /// Integrator relative tolerance.
    pub rtol: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self { tol: 1e-12, max_iterations: 30, rtol: 1e-13 }
    }
}

fn stm_tolerances(rtol: f64) -> Tolerances<42> {
    variational::tolerances(rtol, [1e-14, 1e-14], 1e-11)
}

/// The first crossing of the plane `y[axis] = 0` after `t_min`, located on the dense output (Newton on the
/// 7th-order interpolant, bisection fallback). Returns the crossing time and state.
pub fn first_crossing<const M: usize, F>(
    f: &F,
    tol: Tolerances<M>,
    t0: f64,
    y0: nalgebra::SVector<f64, M>,
    t_min: f64,
    t_max: f64,
    axis: usize,
) -> Result<Option<(f64, nalgebra::SVector<f64, M>)>, IntegrationError>
where
    F: Fn(f64, &nalgebra::SVector<f64, M>) -> nalgebra::SVector<f64, M>,
{
    let mut ode = Dop853::new(tol);
    let mut found = None;
    let res = ode.propagate_observed(f, t0, y0, t_max, |step| {
        if step.t1 <= t_min || (step.t0 >= t_min && step.y0[axis].signum() == step.y1[axis].signum()) {
            return Control::Continue;
        }
        let dense = step.dense();
        let (mut a, mut b) = (step.t0.max(t_min), step.t1);
        let ga = dense.eval(a)[axis];
        if ga.signum() == step.y1[axis].signum() {
            return Control::Continue; // no sign change after t_min in this step
        }
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if dense.eval(m)[axis].signum() == ga.signum() {
                a = m;
            } else {
                b = m;
            }
            if b - a < 1e-15 * b.abs().max(1.0) {
                break;
            }
        }
        let t = 0.5 * (a + b);
        found = Some((t, dense.eval(t)));
        Control::Stop("crossing found".into())
    });
    match res {
        Ok(_) => Ok(found),
        Err(IntegrationError::Stopped { .. }) => Ok(found),
        Err(e) => Err(e),
    }
}

/// Result of one correction.
#[derive(Debug, Clone, Copy)]
pub struct Corrected {
    pub orbit: PeriodicOrbit,
    pub iterations: usize,
    /// Final |(ẋ, ż)| at the half-period crossing.
    pub residual: f64,
    /// State at the half-period crossing.
    pub half_state: Vector6<f64>,
}

/// Corrects `(x₀, ẏ₀)` at fixed `z₀` so that the orbit through `(x₀, 0, z₀, 0, ẏ₀, 0)` is symmetric-periodic.
pub fn correct(guess: &PeriodicOrbit, set: &Settings) -> Result<Corrected, CorrectorError> {
    let f = |_t: f64, y: &Augmented| variational::cr3bp_rhs_stm(y);
    let (mut x0, mut vy0) = (guess.x0, guess.vy0);
    let mut residual = f64::INFINITY;
    let t_min = 0.25 * guess.period;
    let t_max = 0.75 * guess.period;
    for it in 0..=set.max_iterations {
        let s0 = Vector6::new(x0, 0.0, guess.z0, 0.0, vy0, 0.0);
        let crossing =
            first_crossing(&f, stm_tolerances(set.rtol), 0.0, pack(&s0, &Matrix6::identity()), t_min, t_max, 1)
                .map_err(|error| CorrectorError::Integration { error, residual })?;
        let Some((tc, y)) = crossing else {
            return Err(CorrectorError::NoCrossing { t_max, residual });
        };
        let (s, phi) = unpack(&y);
        residual = s[3].hypot(s[5]);
        if residual < set.tol {
            return Ok(Corrected {
                orbit: PeriodicOrbit { x0, z0: guess.z0, vy0, period: 2.0 * tc },
                iterations: it,
                residual,
                half_state: s,
            });
        }
        if it == set.max_iterations {
            break;
        }
        let acc = cr3bp::rhs(&s);
        let (i, j) = (0, 4);
        let m = Matrix2::new(
            phi[(3, i)] - acc[3] * phi[(1, i)] / s[4],
            phi[(3, j)] - acc[3] * phi[(1, j)] / s[4],
            phi[(5, i)] - acc[5] * phi[(1, i)] / s[4],
            phi[(5, j)] - acc[5] * phi[(1, j)] / s[4],
        );
        let Some(inv) = m.try_inverse() else {
            return Err(CorrectorError::NotConverged { iterations: it, residual });
        };
        let d = inv * Vector2::new(s[3], s[5]);
        x0 -= d[0];
        vy0 -= d[1];
    }
    Err(CorrectorError::NotConverged { iterations: set.max_iterations, residual })
}

/// Natural-parameter continuation in z₀ from a corrected orbit `start` to the family member of period
/// `target_period` (non-dimensional): steps of `dz` (signed) with secant prediction of (x₀, ẏ₀) until the
/// period is bracketed, then secant iteration on z₀. Returns the member and the number of corrections.
pub fn continue_to_period(
    start: &Corrected,
    target_period: f64,
    dz: f64,
    set: &Settings,
) -> Result<(Corrected, usize), CorrectorError> {
    let mut prev = *start;
    let mut cur = *start;
    let mut corrections = 0;
    let side = (target_period - start.orbit.period).signum();
    let fail = |c: &Corrected| CorrectorError::Continuation {
        target_period,
        last_period: c.orbit.period,
        residual: c.residual,
    };
    // Stepping until the period passes the target.
    let mut steps = 0;
    while (target_period - cur.orbit.period) * side > 0.0 {
        steps += 1;
        if steps > 200 {
            return Err(fail(&cur));
        }
        let guess = extrapolate(&prev, &cur, cur.orbit.z0 + dz);
        let next = correct(&guess, set)?;
        corrections += 1;
        if steps > 1 && (next.orbit.period - cur.orbit.period) * side <= 0.0 {
            return Err(fail(&next)); // the period no longer moves toward the target
        }
        prev = cur;
        cur = next;
    }
    // Secant on z₀ between the bracketing members.
    let (mut a, mut b) = (prev, cur);
    for _ in 0..40 {
        let (ta, tb) = (a.orbit.period - target_period, b.orbit.period - target_period);
        if tb.abs() < 1e-14 * target_period {
            return Ok((b, corrections));
        }
        let z = b.orbit.z0 - tb * (b.orbit.z0 - a.orbit.z0) / (tb - ta);
        let next = correct(&extrapolate(&a, &b, z), set)?;
        corrections += 1;
        a = b;
        b = next;
    }
    Err(fail(&b))
}

/// Linear prediction of (x₀, ẏ₀, T) at `z` from two family members.
fn extrapolate(a: &Corrected, b: &Corrected, z: f64) -> PeriodicOrbit {
    let (oa, ob) = (a.orbit, b.orbit);
    let dz = ob.z0 - oa.z0;
    if dz == 0.0 {
        return PeriodicOrbit { z0: z, ..ob };
    }
    let s = (z - ob.z0) / dz;
    PeriodicOrbit {
        x0: ob.x0 + s * (ob.x0 - oa.x0),
        z0: z,
        vy0: ob.vy0 + s * (ob.vy0 - oa.vy0),
        period: ob.period + s * (ob.period - oa.period),
    }
}

/// Characteristic numbers of a periodic orbit.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct OrbitSummary {
    pub x0: f64,
    pub z0: f64,
    pub vy0: f64,
    pub period: f64,
    pub period_days: f64,
    pub jacobi: f64,
    /// Perilune and apolune radii from the Moon centre, km.
    pub perilune_km: f64,
    pub apolune_km: f64,
}

/// Jacobi constant and perilune/apolune radii of a corrected symmetric orbit (apolune at t = 0 for NRHOs).
pub fn summary(c: &Corrected) -> OrbitSummary {
    let o = c.orbit;
    let moon_dist = |s: &Vector6<f64>| ((s[0] - 1.0 + MU).powi(2) + s[1] * s[1] + s[2] * s[2]).sqrt() * LU / 1e3;
    let (r0, rh) = (moon_dist(&o.state()), moon_dist(&c.half_state));
    OrbitSummary {
        x0: o.x0,
        z0: o.z0,
        vy0: o.vy0,
        period: o.period,
        period_days: o.period * cr3bp::TU / crate::constants::DAY,
        jacobi: cr3bp::jacobi(&o.state()),
        perilune_km: r0.min(rh),
        apolune_km: r0.max(rh),
    }
}

/// Monodromy matrix Φ(T, 0) of a periodic orbit.
pub fn monodromy(o: &PeriodicOrbit, rtol: f64) -> Result<Matrix6<f64>, IntegrationError> {
    let f = |_t: f64, y: &Augmented| variational::cr3bp_rhs_stm(y);
    Ok(variational::propagate_stm(&f, stm_tolerances(rtol), 0.0, &o.state(), o.period)?.1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cr3bp::{NRHO_7D, NRHO_9_2};

    /// The mean synodic month (docs/constants.md §CR3BP) gives the 9:2 period independently of the tabulated T.
    const SYNODIC_MONTH_DAYS: f64 = 29.530588853;

    fn seed() -> Corrected {
        // A rounded guess, not the tabulated orbit: the corrector has to do the work.
        correct(&PeriodicOrbit { x0: 1.02, z0: -0.18, vy0: -0.10, period: 1.5 }, &Settings::default()).unwrap()
    }

    #[test]
    fn corrector_and_continuation_reproduce_the_9_2_and_7_day_nrhos() {
        let set = Settings::default();
        let s = seed();
        assert!(s.residual < 1e-12);
        let t92 = 2.0 / 9.0 * SYNODIC_MONTH_DAYS * crate::constants::DAY / cr3bp::TU;
        let t7 = 7.0 * crate::constants::DAY / cr3bp::TU;
        for (target, reference, c_ref, rp, ra) in
            [(t92, NRHO_9_2, 3.046493752233, 3249.3, 71_222.1), (t7, NRHO_7D, 3.039465050421, 4521.6, 73_618.8)]
        {
            let (c, _) = continue_to_period(&s, target, -0.001, &set).unwrap();
            let o = c.orbit;
            // docs/constants.md §NRHO gives T to 16 digits; its T itself comes from the synodic month to ~1e-9.
            assert!(
                (o.period - reference.period).abs() < 1e-8 * reference.period,
                "T {} vs {}",
                o.period,
                reference.period
            );
            assert!(
                (o.x0 - reference.x0).abs() < 1e-8
                    && (o.z0 - reference.z0).abs() < 1e-8
                    && (o.vy0 - reference.vy0).abs() < 1e-8,
                "{o:?}"
            );
            let sm = summary(&c);
            assert!((sm.jacobi - c_ref).abs() < 1e-9, "C = {}", sm.jacobi);
            assert!((sm.perilune_km - rp).abs() < 0.05 && (sm.apolune_km - ra).abs() < 0.05, "{sm:?}");
        }
    }

    #[test]
    fn bad_guess_ends_with_an_error_naming_the_residual() {
        let err = correct(
            &PeriodicOrbit { x0: 0.6, z0: 0.0, vy0: 0.9, period: 1.5 },
            &Settings { max_iterations: 3, ..Settings::default() },
        )
        .unwrap_err();
        let msg = err.to_string();
        assert!(msg.contains("residual"), "{msg}");
    }
}
