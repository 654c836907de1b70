//! Relative motion of a chaser about the FER4BP target and two-impulse transfers by single shooting with
//! STM-based Newton (paper §5.1.1–5.1.2).
//!
//! The chaser is propagated as the relative state x = r_C − r_T, ẋ together with the target (the exact
//! nonlinear difference of the FER4BP accelerations, as in the plant), and the STM of the relative state
//! (∂x(t)/∂x(t₀) = Φ of the chaser's absolute state, the target being independent of it).

use crate::integrate::{Dop853, IntegrationError, Tolerances};
use crate::plant::Plant;
use crate::variational::Fer4bp;
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

/// `[target (6), relative (6), Φ of the relative state (36)]`.
pub type RelAugmented = SVector<f64, 48>;

/// FER4BP relative dynamics: `plant.target` is the target spacecraft, `chaser` the chaser's plant (same epoch
/// and switches, its `target` being the chaser spacecraft, for the chaser's SRP).
pub struct Relative<'a> {
    pub target: &'a Plant,
    pub chaser: &'a Plant,
}

impl Relative<'_> {
    /// Right-hand side of `[target, relative]`.
    pub fn rhs(&self, t: f64, y: &SVector<f64, 12>) -> SVector<f64, 12> {
        let b = self.target.bodies(t);
        let rt = Vector3::new(y[0], y[1], y[2]);
        let x = Vector3::new(y[6], y[7], y[8]);
        let at = self.target.acceleration(&rt, &self.target.target, &b);
        let ac = self.chaser.acceleration(&(rt + x), &self.chaser.target, &b);
        let d = ac - at;
        SVector::<f64, 12>::from_column_slice(&[
            y[3], y[4], y[5], at[0], at[1], at[2], y[9], y[10], y[11], d[0], d[1], d[2],
        ])
    }

    /// Right-hand side with the relative STM (point-mass gravity gradient at the chaser).
    pub fn rhs_stm(&self, t: f64, y: &RelAugmented) -> RelAugmented {
        let base = self.rhs(t, &y.fixed_rows::<12>(0).into_owned());
        let rc = Vector3::new(y[0] + y[6], y[1] + y[7], y[2] + y[8]);
        let jac = Fer4bp { plant: self.chaser }.jacobian(t, &Vector6::new(rc[0], rc[1], rc[2], 0.0, 0.0, 0.0));
        let phi = Matrix6::from_column_slice(&y.as_slice()[12..48]);
        let mut out = RelAugmented::zeros();
        out.fixed_rows_mut::<12>(0).copy_from(&base);
        out.as_mut_slice()[12..48].copy_from_slice((jac * phi).as_slice());
        out
    }
}

/// Tolerances: absolute positions 1e-4 m, velocities 1e-9 m/s; relative 1e-6 m, 1e-11 m/s; STM not controlled.
pub fn tolerances<const M: usize>() -> Tolerances<M> {
    let mut atol = SVector::<f64, M>::repeat(1e30);
    for (i, v) in [1e-4, 1e-4, 1e-4, 1e-9, 1e-9, 1e-9, 1e-6, 1e-6, 1e-6, 1e-11, 1e-11, 1e-11].iter().enumerate() {
        atol[i] = *v;
    }
    Tolerances { rtol: 1e-12, atol }
}

/// Target and relative states packed for [`Relative::rhs`].
pub fn pack(target: &Vector6<f64>, rel: &Vector6<f64>) -> SVector<f64, 12> {
    let mut y = SVector::<f64, 12>::zeros();
    y.fixed_rows_mut::<6>(0).copy_from(target);
    y.fixed_rows_mut::<6>(6).copy_from(rel);
    y
}

/// Propagates `[target, relative]` from FMU time `t0` to `t1`.
pub fn propagate(m: &Relative, t0: f64, y0: &SVector<f64, 12>, t1: f64) -> Result<SVector<f64, 12>, IntegrationError> {
    Ok(Dop853::new(tolerances::<12>()).propagate(&|t, y| m.rhs(t, y), t0, *y0, t1)?.0)
}

/// Propagates with the relative STM; returns (final [target, relative], Φ).
pub fn propagate_stm(
    m: &Relative,
    t0: f64,
    y0: &SVector<f64, 12>,
    t1: f64,
) -> Result<(SVector<f64, 12>, Matrix6<f64>), IntegrationError> {
    let mut y = RelAugmented::zeros();
    y.fixed_rows_mut::<12>(0).copy_from(y0);
    y.as_mut_slice()[12..48].copy_from_slice(Matrix6::<f64>::identity().as_slice());
    let (y1, _) = Dop853::new(tolerances::<48>()).propagate(&|t, y| m.rhs_stm(t, y), t0, y, t1)?;
    Ok((y1.fixed_rows::<12>(0).into_owned(), Matrix6::from_column_slice(&y1.as_slice()[12..48])))
}

/// A two-impulse transfer.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Transfer {
    /// Impulses (MCI, m/s) at departure and arrival.
    pub dv1: [f64; 3],
    pub dv2: [f64; 3],
    pub dv_total: f64,
    pub iterations: usize,
    /// Final position miss at arrival, m.
    pub miss: f64,
}

/// Why targeting failed.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetingError {
    NotConverged { iterations: usize, miss: f64 },
    Integration { error: IntegrationError, miss: f64 },
}

impl std::fmt::Display for TargetingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotConverged { iterations, miss } => {
                write!(f, "two-impulse targeting did not converge in {iterations} iterations (last position miss {miss:.4e} m)")
            }
            Self::Integration { error, miss } => {
                write!(f, "two-impulse targeting: propagation failed: {error} (last miss {miss:.4e} m)")
            }
        }
    }
}

impl std::error::Error for TargetingError {}

/// Two-impulse transfer from the relative state `rel0` at FMU time `t0` (target state `target0`) to the relative
/// state `rel1` at `t1`: Newton on Δv₁ with `δx(t₁) = Φ_rv δΔv₁` until the position miss is < `tol` m; Δv₂
/// matches the arrival velocity.
pub fn two_impulse(
    m: &Relative,
    t0: f64,
    target0: &Vector6<f64>,
    rel0: &Vector6<f64>,
    t1: f64,
    rel1: &Vector6<f64>,
    tol: f64,
) -> Result<Transfer, TargetingError> {
    two_impulse_from(m, t0, target0, rel0, t1, rel1, tol, &Vector3::zeros())
}

/// [`two_impulse`] started from the initial guess `guess` for Δv₁ instead of zero. Long arcs across perilune have
/// several solutions; the zero guess (the linearisation about the natural drift) can land on a far branch, the
/// straight-line guess [`straight_line_guess`] picks the one that follows the target.
#[allow(clippy::too_many_arguments)]
pub fn two_impulse_from(
    m: &Relative,
    t0: f64,
    target0: &Vector6<f64>,
    rel0: &Vector6<f64>,
    t1: f64,
    rel1: &Vector6<f64>,
    tol: f64,
    guess: &Vector3<f64>,
) -> Result<Transfer, TargetingError> {
    let mut dv = *guess;
    let mut miss = f64::INFINITY;
    let shoot = |dv: &Vector3<f64>| {
        let mut start = *rel0;
        for i in 0..3 {
            start[3 + i] += dv[i];
        }
        propagate_stm(m, t0, &pack(target0, &start), t1)
    };
    let (mut y1, mut phi) = shoot(&dv).map_err(|error| TargetingError::Integration { error, miss })?;
    for it in 0..25 {
        let err = Vector3::new(y1[6], y1[7], y1[8]) - rel1.fixed_rows::<3>(0);
        miss = err.norm();
        if miss < tol {
            let dv2 = rel1.fixed_rows::<3>(3) - Vector3::new(y1[9], y1[10], y1[11]);
            return Ok(Transfer {
                dv1: dv.into(),
                dv2: dv2.into(),
                dv_total: dv.norm() + dv2.norm(),
                iterations: it,
                miss,
            });
        }
        let rv: Matrix3<f64> = phi.fixed_view::<3, 3>(0, 3).into_owned();
        let Some(inv) = rv.try_inverse() else { break };
        // Damped Newton: halve the step until the miss decreases.
        let step = inv * err;
        let mut k = 1.0;
        loop {
            let trial = dv - step * k;
            let (y, p) = shoot(&trial).map_err(|error| TargetingError::Integration { error, miss })?;
            let new_miss = (Vector3::new(y[6], y[7], y[8]) - rel1.fixed_rows::<3>(0)).norm();
            if new_miss < miss || k < 1e-3 {
                (dv, y1, phi) = (trial, y, p);
                break;
            }
            k *= 0.5;
        }
    }
    Err(TargetingError::NotConverged { iterations: 25, miss })
}

/// Δv₁ of the straight inertial line from `rel0` to `rel1` in `t1 − t0`: `(x₁ − x₀)/(t₁ − t₀) − ẋ₀`.
pub fn straight_line_guess(t0: f64, rel0: &Vector6<f64>, t1: f64, rel1: &Vector6<f64>) -> Vector3<f64> {
    (rel1.fixed_rows::<3>(0) - rel0.fixed_rows::<3>(0)) / (t1 - t0) - rel0.fixed_rows::<3>(3)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constants::DEFAULT_EPOCH;
    use crate::ephemeris::{bundled_path, Ephemeris};
    use crate::transition::{default_chaser, default_target, fer4bp_plant};
    use std::sync::Arc;

    fn plants(srp: bool) -> (Plant, Plant) {
        let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        (
            fer4bp_plant(eph.clone(), DEFAULT_EPOCH, default_target(), srp).unwrap(),
            fer4bp_plant(eph, DEFAULT_EPOCH, default_chaser(), srp).unwrap(),
        )
    }

    /// The relative propagation agrees with the difference of two absolute propagations, and the transfer
    /// reaches its aim point when re-propagated with the computed Δv₁ by the absolute propagator.
    #[test]
    fn two_impulse_transfer_hits_its_aim_point_checked_by_absolute_propagation() {
        let (pt, pc) = plants(false);
        let m = Relative { target: &pt, chaser: &pc };
        let target0 = Vector6::new(1.2e7, -3.0e7, -6.6e7, 35.0, 15.0, -12.0);
        let rel0 = Vector6::new(-100e3, 20e3, 5e3, 0.0, 0.0, 0.0);
        let rel1 = Vector6::new(-1e3, 0.0, 0.0, 0.0, 0.0, 0.0);
        let t1 = 20.0 * 3600.0;
        let tr = two_impulse(&m, 0.0, &target0, &rel0, t1, &rel1, 1e-3).unwrap();
        let abs = |x0: &Vector6<f64>| {
            crate::transition::propagate_state(
                &pc,
                &crate::transition::Node { et: DEFAULT_EPOCH, state: *x0 },
                DEFAULT_EPOCH + t1,
            )
            .unwrap()
        };
        let tgt = |x0: &Vector6<f64>| {
            crate::transition::propagate_state(
                &pt,
                &crate::transition::Node { et: DEFAULT_EPOCH, state: *x0 },
                DEFAULT_EPOCH + t1,
            )
            .unwrap()
        };
        let mut chaser0 = target0 + rel0;
        for i in 0..3 {
            chaser0[3 + i] += tr.dv1[i];
        }
        let rel_end = abs(&chaser0) - tgt(&target0);
        assert!((rel_end.fixed_rows::<3>(0) - rel1.fixed_rows::<3>(0)).norm() < 1e-2, "{rel_end}");
        assert!(tr.dv_total > 0.5 && tr.dv_total < 20.0, "{tr:?}");
    }

    #[test]
    fn relative_stm_matches_finite_differences() {
        let (pt, pc) = plants(true);
        let m = Relative { target: &pt, chaser: &pc };
        let target0 = Vector6::new(1.2e7, -3.0e7, -6.6e7, 35.0, 15.0, -12.0);
        let rel0 = Vector6::new(-10e3, 2e3, 5e2, 0.1, -0.2, 0.05);
        let t1 = 86_400.0;
        let (_, phi) = propagate_stm(&m, 0.0, &pack(&target0, &rel0), t1).unwrap();
        let h = [10.0, 10.0, 10.0, 1e-3, 1e-3, 1e-3];
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = h[k];
            let f =
                |x: Vector6<f64>| propagate(&m, 0.0, &pack(&target0, &x), t1).unwrap().fixed_rows::<6>(6).into_owned();
            let col = (f(rel0 + e) - f(rel0 - e)) / (2.0 * h[k]);
            assert!((phi.column(k) - col).norm() < 1e-5 * col.norm(), "column {k}: {} vs {col}", phi.column(k));
        }
    }
}
