//! The 12-state extended Kalman filter of the target's and the chaser's absolute states (paper §5.2.1), state
//! order `[r_T, v_T, r_C, v_C]` (MCI, m and m/s): FER4BP prediction with the state transition matrix of each
//! spacecraft, white-acceleration process noise, and sequential scalar measurement updates in Joseph form with
//! a χ² gate. No FMI here; the FMU adapter is the crate root.

use cislunar::integrate::{IntegrationError, Tolerances};
use cislunar::plant::Plant;
use cislunar::variational::{propagate_stm, tolerances, Augmented, Fer4bp};
use nalgebra::{Matrix3, Matrix6, SMatrix, SVector, Vector3, Vector6};
use serde::{Deserialize, Serialize};

/// Filter state vector `[r_T, v_T, r_C, v_C]`.
pub type Vec12 = SVector<f64, 12>;
/// Filter covariance.
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Offsets of the blocks of the state.
pub const IRT: usize = 0;
pub const IVT: usize = 3;
pub const IRC: usize = 6;
pub const IVC: usize = 9;

/// Estimate at filter time `t` (FMU time, s).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    pub t: f64,
    pub x: Vec12,
    pub p: Mat12,
}

/// Position and velocity of spacecraft `k` (0 target, 1 chaser) in the state `x`.
pub fn craft(x: &Vec12, k: usize) -> (Vector3<f64>, Vector3<f64>) {
    let i = 6 * k;
    (x.fixed_rows::<3>(i).into_owned(), x.fixed_rows::<3>(i + 3).into_owned())
}

/// Relative state `(r_C − r_T, v_C − v_T)` of the state `x`.
pub fn relative(x: &Vec12) -> (Vector3<f64>, Vector3<f64>) {
    let (rt, vt) = craft(x, 0);
    let (rc, vc) = craft(x, 1);
    (rc - rt, vc - vt)
}

impl Estimate {
    /// Position and velocity of spacecraft `k` (0 target, 1 chaser).
    pub fn craft(&self, k: usize) -> (Vector3<f64>, Vector3<f64>) {
        craft(&self.x, k)
    }

    /// Relative state `(r_C − r_T, v_C − v_T)`.
    pub fn relative(&self) -> (Vector3<f64>, Vector3<f64>) {
        relative(&self.x)
    }

    /// Covariance of the relative state `(x, ẋ)`: `D P Dᵀ` with `D = [−I, I]` per 6-state.
    pub fn relative_covariance(&self) -> Matrix6<f64> {
        let mut d = SMatrix::<f64, 6, 12>::zeros();
        for k in 0..6 {
            d[(k, k)] = -1.0;
            d[(k, 6 + k)] = 1.0;
        }
        d * self.p * d.transpose()
    }
}

/// Errors of the prediction.
#[derive(Debug, Clone, PartialEq)]
pub enum FilterError {
    /// The integration of spacecraft `craft` (0 target, 1 chaser) failed.
    Integration { craft: usize, t0: f64, t1: f64, error: IntegrationError },
}

impl std::fmt::Display for FilterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Integration { craft, t0, t1, error } => {
                let who = ["target", "chaser"][*craft];
                write!(f, "prediction of the {who} from t = {t0} s to {t1} s: {error}")
            }
        }
    }
}

impl std::error::Error for FilterError {}

/// The prediction model: one FER4BP plant per spacecraft (its `target` field carries that spacecraft's SRP
/// data, as [`Fer4bp`] reads it), process-noise PSDs and the longest single prediction interval.
#[derive(Debug, Clone)]
pub struct Dynamics {
    plants: [Plant; 2],
    tol: Tolerances<42>,
    /// White acceleration PSD per spacecraft (m²/s³).
    pub q_acc: [f64; 2],
    /// Longest interval over which the discrete process noise of one prediction is formed (s).
    pub max_dt: f64,
}

impl Dynamics {
    /// From the plant (FER4BP, its `target` and `chaser` spacecraft), the process-noise PSDs and `max_dt`.
    pub fn new(plant: &Plant, q_acc: [f64; 2], max_dt: f64) -> Self {
        let mut chaser = plant.clone();
        chaser.target = plant.chaser;
        Self { plants: [plant.clone(), chaser], tol: tolerances(1e-12, [1e-6, 1e-9], 1e-9), q_acc, max_dt }
    }

    /// Total modelled acceleration (gravity and SRP, no control) of spacecraft `craft` at `r`, FMU time `t`.
    pub fn acceleration(&self, craft: usize, t: f64, r: &Vector3<f64>) -> Vector3<f64> {
        let p = &self.plants[craft];
        p.acceleration(r, &p.target, &p.bodies(t))
    }

    /// One spacecraft's state and STM from `t0` to `t1` under the FER4BP field plus the constant control `u`.
    pub fn arc(
        &self,
        craft: usize,
        t0: f64,
        x0: &Vector6<f64>,
        t1: f64,
        u: &Vector3<f64>,
    ) -> Result<(Vector6<f64>, Matrix6<f64>), FilterError> {
        let f = Fer4bp { plant: &self.plants[craft] };
        let rhs = |t: f64, y: &Augmented| {
            let mut d = f.rhs_stm(t, y);
            for k in 0..3 {
                d[3 + k] += u[k];
            }
            d
        };
        propagate_stm(&rhs, self.tol, t0, x0, t1).map_err(|error| FilterError::Integration { craft, t0, t1, error })
    }

    /// Predicts `e` to `t1` (≥ `e.t`) with the chaser's commanded acceleration `u_c` held constant: in pieces of
    /// at most `max_dt`, each `P ← Φ P Φᵀ + Q_d` with Φ block-diagonal (the two spacecraft do not interact) and
    /// the white-acceleration `Q_d = q [dt³/3 I, dt²/2 I; dt²/2 I, dt I]` per spacecraft.
    pub fn predict(&self, e: &mut Estimate, t1: f64, u_c: &Vector3<f64>) -> Result<(), FilterError> {
        let pieces = ((t1 - e.t) / self.max_dt).ceil().max(1.0);
        let (t0, span) = (e.t, t1 - e.t);
        let mut k = 1.0;
        while e.t < t1 {
            let tk = if k >= pieces { t1 } else { t0 + span * k / pieces };
            self.predict_piece(e, tk, u_c)?;
            k += 1.0;
        }
        Ok(())
    }

    fn predict_piece(&self, e: &mut Estimate, t1: f64, u_c: &Vector3<f64>) -> Result<(), FilterError> {
        let dt = t1 - e.t;
        let mut phi = Mat12::zeros();
        for (craft, u) in [(0, Vector3::zeros()), (1, *u_c)] {
            let i = 6 * craft;
            let x0 = e.x.fixed_rows::<6>(i).into_owned();
            let (x1, phi_k) = self.arc(craft, e.t, &x0, t1, &u)?;
            e.x.fixed_rows_mut::<6>(i).copy_from(&x1);
            phi.fixed_view_mut::<6, 6>(i, i).copy_from(&phi_k);
        }
        let mut p = phi * e.p * phi.transpose();
        for (craft, q) in self.q_acc.iter().enumerate() {
            let (i, j) = (6 * craft, 6 * craft + 3);
            for a in 0..3 {
                p[(i + a, i + a)] += q * dt.powi(3) / 3.0;
                p[(i + a, j + a)] += q * dt * dt / 2.0;
                p[(j + a, i + a)] += q * dt * dt / 2.0;
                p[(j + a, j + a)] += q * dt;
            }
        }
        e.p = symmetric(&p);
        e.t = t1;
        Ok(())
    }
}

/// `(P + Pᵀ)/2`.
fn symmetric(p: &Mat12) -> Mat12 {
    (p + p.transpose()) * 0.5
}

/// A known chaser impulse `dv` applied to the estimate: `v̂_C ← v̂_C + Δv`, and its execution error added to the
/// chaser velocity covariance, `P_vv ← P_vv + σ_m² Δv Δvᵀ + σ_p² (|Δv|² I − Δv Δvᵀ)`: a relative magnitude error
/// of 1σ `sigma[0]` along Δv and a pointing error of 1σ `sigma[1]` rad about each perpendicular axis (to first
/// order a velocity error of |Δv| σ_p across Δv), the model CislunarDynamics executes (its readme, §Burn execution
/// errors). Without it a 0.5 % error of a 66 m/s far-range burn (0.33 m/s) is outside a covariance of ~1 mm/s,
/// and the tracking cannot pull the estimate back.
pub fn impulse(e: &mut Estimate, dv: &Vector3<f64>, sigma: [f64; 2]) {
    for a in 0..3 {
        e.x[IVC + a] += dv[a];
    }
    let mut block = e.p.fixed_view_mut::<3, 3>(IVC, IVC);
    block += execution_covariance(dv, sigma);
}

/// The covariance of the execution error of an impulse `dv` ([`impulse`]): `σ_m² Δv Δvᵀ + σ_p² (|Δv|² I − Δv Δvᵀ)`.
pub fn execution_covariance(dv: &Vector3<f64>, sigma: [f64; 2]) -> Matrix3<f64> {
    let outer = dv * dv.transpose();
    outer * sigma[0].powi(2) + (Matrix3::identity() * dv.norm_squared() - outer) * sigma[1].powi(2)
}

/// The burn check's correction (readme §Burn check): the chaser's velocity change at `lead` s before the
/// estimate's time differed from the one applied by `delta` (MCI), so `v̂_C ← v̂_C + δ` and `r̂_C ← r̂_C + δ·lead`
/// (first order over the step: the change happened at its start), and the accelerometer's error, white of
/// variance `var` per axis on δ, is added through the same map, `P ← P + G var Gᵀ` with `G = [lead·I; I]` on the
/// chaser's position and velocity.
pub fn correct_burn(e: &mut Estimate, delta: &Vector3<f64>, lead: f64, var: f64) {
    for a in 0..3 {
        e.x[IRC + a] += delta[a] * lead;
        e.x[IVC + a] += delta[a];
        e.p[(IRC + a, IRC + a)] += lead * lead * var;
        e.p[(IRC + a, IVC + a)] += lead * var;
        e.p[(IVC + a, IRC + a)] += lead * var;
        e.p[(IVC + a, IVC + a)] += var;
    }
}

/// Re-opens the chaser's covariance after a gate lock-out (readme §Recovery from a gate lock-out): the per-axis
/// variances `var = [var_r, var_v]` (m², m²/s²) are added to the diagonal of the chaser's position and velocity
/// blocks, the covariance of an unknown impulse of 1σ √var_v per axis and of the position error √var_r it has
/// built up. The estimate and every other element of P (the target and the correlations) are kept, so P stays
/// positive definite and the target's knowledge is not lost.
pub fn reopen(e: &mut Estimate, var: [f64; 2]) {
    for a in 0..3 {
        e.p[(IRC + a, IRC + a)] += var[0];
        e.p[(IVC + a, IVC + a)] += var[1];
    }
}

/// A measurement function expanded about the estimate: its value `h(x̂)`, gradient `H` (row over the 12 states),
/// and the second-order terms of the Gaussian second-order filter (Jazwinski, *Stochastic Processes and
/// Filtering Theory*, 1970, §9.3; Gelb, *Applied Optimal Estimation*, 1974, §6.1): the mean shift
/// `½ tr(∇²h P)` and the variance `½ tr(∇²h P ∇²h P)` (zero for a measurement treated as linear).
#[derive(Debug, Clone, Copy)]
pub struct Linearized {
    pub predicted: f64,
    pub h: SVector<f64, 12>,
    pub curvature_mean: f64,
    pub curvature_var: f64,
}

/// One scalar measurement: value `z`, noise variance `r`.
#[derive(Debug, Clone, Copy)]
pub struct Scalar {
    pub z: f64,
    pub r: f64,
}

/// What an update did with one scalar measurement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Applied; normalised innovation squared ν²/S.
    Used { nis: f64 },
    /// Rejected by the χ² gate (`nis` > gate).
    Gated { nis: f64 },
    /// Not finite (measurement, prediction, gradient or innovation variance), not applied.
    Invalid,
}

/// Scalar update of `e` with `m` and its model `l` behind the 1-dof χ² gate `gate` on ν²/S:
/// `ν = z − h(x̂) − ½ tr(∇²h P)`, `S = H P Hᵀ + ½ tr(∇²h P ∇²h P) + r`, `K = P Hᵀ / S`, `x̂ ← x̂ + K ν`, and the
/// Joseph form `P ← (I − K H) P (I − K H)ᵀ + K (S − H P Hᵀ) Kᵀ` (then symmetrised), which with no curvature term
/// is the usual `K r Kᵀ`.
pub fn update(e: &mut Estimate, m: &Scalar, l: &Linearized, gate: f64) -> Outcome {
    let ph = e.p * l.h;
    let noise = l.curvature_var + m.r;
    let s = l.h.dot(&ph) + noise;
    let nu = m.z - l.predicted - l.curvature_mean;
    let finite = nu.is_finite() && s.is_finite() && s > 0.0 && l.h.iter().all(|c| c.is_finite());
    if !finite {
        return Outcome::Invalid;
    }
    let nis = nu * nu / s;
    if nis > gate {
        return Outcome::Gated { nis };
    }
    let k = ph / s;
    e.x += k * nu;
    let a = Mat12::identity() - k * l.h.transpose();
    e.p = symmetric(&(a * e.p * a.transpose() + k * k.transpose() * noise));
    Outcome::Used { nis }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A known impulse moves v̂_C by Δv and adds σ_m²|Δv|² along Δv and σ_p²|Δv|² across it, nothing elsewhere.
    #[test]
    fn an_impulse_adds_its_execution_error_to_the_chaser_velocity_covariance() {
        let mut e = Estimate { t: 0.0, x: Vec12::zeros(), p: Mat12::identity() * 1e-6 };
        let dv = Vector3::new(0.0, 30.0, 40.0);
        impulse(&mut e, &dv, [0.005, 0.002]);
        assert_eq!(e.x.fixed_rows::<3>(IVC).into_owned(), dv);
        let b = e.p.fixed_view::<3, 3>(IVC, IVC).into_owned();
        let along = dv.normalize();
        let across = Vector3::new(1.0, 0.0, 0.0);
        let var = |u: &Vector3<f64>| (u.transpose() * b * u)[0] - 1e-6;
        assert!((var(&along) - (0.005f64 * 50.0).powi(2)).abs() < 1e-15);
        assert!((var(&across) - (0.002f64 * 50.0).powi(2)).abs() < 1e-15);
        assert!((along.transpose() * b * across)[0].abs() < 1e-15);
        let mut rest = e.p;
        rest.fixed_view_mut::<3, 3>(IVC, IVC).fill(0.0);
        assert_eq!(
            rest,
            Mat12::identity() * 1e-6
                - Mat12::from_fn(|i, j| if i == j && (IVC..IVC + 3).contains(&i) { 1e-6 } else { 0.0 })
        );
    }

    /// The Joseph update of a linear measurement of one component equals the scalar Kalman formulae.
    #[test]
    fn scalar_update_matches_the_textbook_gain() {
        let mut p = Mat12::identity() * 4.0;
        p[(0, 3)] = 1.0;
        p[(3, 0)] = 1.0;
        let mut e = Estimate { t: 0.0, x: Vec12::zeros(), p };
        let mut h = SVector::<f64, 12>::zeros();
        h[0] = 1.0;
        let linear = |x: &Vec12| Linearized { predicted: x[0], h, curvature_mean: 0.0, curvature_var: 0.0 };
        let l = linear(&e.x);
        let out = update(&mut e, &Scalar { z: 2.0, r: 1.0 }, &l, 100.0);
        // S = 5, K = [4/5 at 0, 1/5 at 3], ν = 2.
        assert!(matches!(out, Outcome::Used { nis } if (nis - 0.8).abs() < 1e-15), "{out:?}");
        assert!((e.x[0] - 1.6).abs() < 1e-15 && (e.x[3] - 0.4).abs() < 1e-15);
        assert!((e.p[(0, 0)] - 0.8).abs() < 1e-14, "{}", e.p[(0, 0)]);
        assert!((e.p[(3, 3)] - (4.0 - 1.0 / 5.0)).abs() < 1e-14);
        assert!((e.p[(0, 3)] - 0.2).abs() < 1e-14);
        // Gated: state untouched.
        let before = e.clone();
        let l = linear(&e.x);
        let out = update(&mut e, &Scalar { z: 100.0, r: 1.0 }, &l, 9.0);
        assert!(matches!(out, Outcome::Gated { nis } if (nis - 98.4f64.powi(2) / 1.8).abs() < 1e-9), "{out:?}");
        assert_eq!(e, before);
        assert_eq!(update(&mut e, &Scalar { z: f64::NAN, r: 1.0 }, &l, 9.0), Outcome::Invalid);
        assert_eq!(e, before);
    }

    /// The prediction of both spacecraft equals the project's plant (chaser thrusting with u), and P propagated
    /// with q = 0 equals Φ P Φᵀ with Φ from central finite differences of the prediction.
    #[test]
    fn prediction_matches_the_plant_and_finite_difference_stm() {
        use cislunar::ephemeris::{bundled_path, Ephemeris};
        use cislunar::plant::{idx, tolerances as plant_tol, Control, Model, State, Switches};
        use cislunar::spacecraft::default_spacecraft;
        let eph = std::sync::Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        let plant = Plant::new(
            Model::Fer4bp,
            cislunar::constants::DEFAULT_EPOCH,
            eph,
            default_spacecraft(0),
            default_spacecraft(1),
            Switches::default(),
        )
        .unwrap();
        let (r, v) = plant.synodic.to_mci(0.0, &cislunar::cr3bp::NRHO_9_2.state());
        let (dx, dxdot) = (Vector3::new(-700.0, 300.0, 500.0), Vector3::new(0.01, -0.02, 0.005));
        let u = Vector3::new(1e-5, -2e-5, 3e-6);
        let mut s = State::zeros();
        s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r);
        s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v);
        s[idx::Q_T + 3] = 1.0;
        s[idx::Q_C + 3] = 1.0;
        s.fixed_rows_mut::<3>(idx::X).copy_from(&dx);
        s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&dxdot);
        let t1 = 6.0 * 3600.0;
        let mut ode = cislunar::integrate::Dop853::new(plant_tol(1e-12, [1e-6, 1e-9, 1e-13, 1e-14]));
        let uc = Control { a: u, alpha: Vector3::zeros() };
        let s1 = plant.propagate(&mut ode, 0.0, &s, t1, &Control::default(), &uc).unwrap();
        let dynamics = Dynamics::new(&plant, [0.0; 2], 600.0);
        let mut x0 = Vec12::zeros();
        x0.fixed_rows_mut::<3>(IRT).copy_from(&r);
        x0.fixed_rows_mut::<3>(IVT).copy_from(&v);
        x0.fixed_rows_mut::<3>(IRC).copy_from(&(r + dx));
        x0.fixed_rows_mut::<3>(IVC).copy_from(&(v + dxdot));
        let mut p0 = Mat12::identity();
        for i in 0..12 {
            p0[(i, i)] = if i % 6 < 3 { 1e4 } else { 1e-6 };
        }
        p0[(0, 6)] = 5e3;
        p0[(6, 0)] = 5e3;
        let mut e = Estimate { t: 0.0, x: x0, p: p0 };
        dynamics.predict(&mut e, t1, &u).unwrap();
        let (xr, xv) = e.relative();
        let plant_x = s1.fixed_rows::<3>(idx::X).into_owned();
        let plant_v = s1.fixed_rows::<3>(idx::XDOT).into_owned();
        assert!((e.craft(0).0 - s1.fixed_rows::<3>(idx::R_T)).amax() < 1e-3, "target");
        assert!((xr - plant_x).amax() < 1e-3, "relative position {:?} vs {plant_x:?}", xr);
        assert!((xv - plant_v).amax() < 1e-7, "relative velocity {:?} vs {plant_v:?}", xv);
        // Φ by central differences of the prediction (steps 1 m, 1 mm/s).
        let mut phi = Mat12::zeros();
        for j in 0..12 {
            let step = if j % 6 < 3 { 1.0 } else { 1e-3 };
            let go = |sign: f64| {
                let mut x = x0;
                x[j] += sign * step;
                let mut e = Estimate { t: 0.0, x, p: Mat12::zeros() };
                dynamics.predict(&mut e, t1, &u).unwrap();
                e.x
            };
            phi.set_column(j, &((go(1.0) - go(-1.0)) / (2.0 * step)));
        }
        let expect = phi * p0 * phi.transpose();
        let rel = (e.p - expect).amax() / expect.amax();
        assert!(rel < 1e-5, "P vs finite-difference Phi P Phi^T: {rel:e}");
    }
}
