//! Variational equations (state transition matrix Φ, dΦ/dt = A(t) Φ) with analytic Jacobians A = ∂f/∂x for
//! the three dynamical models of paper §2.1: CR3BP and ER3BP (non-dimensional, synodic / pulsating synodic
//! frame) and FER4BP (SI, Moon-centred J2000, point masses of Earth, Moon, Sun and optional cannonball SRP).
//! The FER4BP also has the sensitivity of the state to the epoch (∂x/∂t₀, needed by multiple shooting with
//! free epochs); the sensitivity to the time of flight is the right-hand side at the arc end.
//!
//! Augmented states are `[x (6), Φ column-major (36)]` and, with the epoch sensitivity, `[…, ∂x/∂t₀ (6)]`.

use crate::cr3bp::MU;
use crate::integrate::{Dop853, IntegrationError, Tolerances};
use crate::plant::Plant;
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

/// State plus STM.
pub type Augmented = SVector<f64, 42>;
/// State plus STM plus epoch sensitivity.
pub type AugmentedEpoch = SVector<f64, 48>;

/// Packs a state and an STM.
pub fn pack(x: &Vector6<f64>, phi: &Matrix6<f64>) -> Augmented {
    let mut y = Augmented::zeros();
    y.fixed_rows_mut::<6>(0).copy_from(x);
    y.fixed_rows_mut::<36>(6).copy_from_slice(phi.as_slice());
    y
}

/// Splits an augmented state (also the first 42 entries of an [`AugmentedEpoch`]).
pub fn unpack<const M: usize>(y: &SVector<f64, M>) -> (Vector6<f64>, Matrix6<f64>) {
    (y.fixed_rows::<6>(0).into_owned(), Matrix6::from_column_slice(&y.as_slice()[6..42]))
}

/// Gradient of a point-mass acceleration `g(d) = −μ d/|d|³`: `∂g/∂d = μ (3 d̂ d̂ᵀ − I)/|d|³`.
pub fn point_mass_gradient(mu: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    let r2 = d.norm_squared();
    let r = r2.sqrt();
    (d * d.transpose() * (3.0 / r2) - Matrix3::identity()) * (mu / (r2 * r))
}

/// Φ-part of the variational right-hand side: `A Φ`, written into `out[6..42]`.
fn stm_rate<const M: usize>(a: &Matrix6<f64>, y: &SVector<f64, M>, out: &mut SVector<f64, M>) {
    let phi = Matrix6::from_column_slice(&y.as_slice()[6..42]);
    out.as_mut_slice()[6..42].copy_from_slice((a * phi).as_slice());
}

/// Jacobian of a second-order system with acceleration gradient `g_r` (∂a/∂r) and velocity gradient `g_v`.
fn second_order_jacobian(g_r: &Matrix3<f64>, g_v: &Matrix3<f64>) -> Matrix6<f64> {
    let mut a = Matrix6::zeros();
    a.fixed_view_mut::<3, 3>(0, 3).copy_from(&Matrix3::identity());
    a.fixed_view_mut::<3, 3>(3, 0).copy_from(g_r);
    a.fixed_view_mut::<3, 3>(3, 3).copy_from(g_v);
    a
}

/// Coriolis block ∂a/∂v of a frame rotating about ẑ at unit rate.
fn coriolis() -> Matrix3<f64> {
    Matrix3::new(0.0, 2.0, 0.0, -2.0, 0.0, 0.0, 0.0, 0.0, 0.0)
}

/// Gradient of the gravitational part of the CR3BP pseudo-potential (primaries at (−μ,0,0), (1−μ,0,0)).
fn cr3bp_gravity_gradient(x: &Vector3<f64>) -> Matrix3<f64> {
    let d1 = x - Vector3::new(-MU, 0.0, 0.0);
    let d2 = x - Vector3::new(1.0 - MU, 0.0, 0.0);
    point_mass_gradient(1.0 - MU, &d1) + point_mass_gradient(MU, &d2)
}

/// CR3BP Jacobian ∂f/∂x of [`crate::cr3bp::rhs`].
pub fn cr3bp_jacobian(s: &Vector6<f64>) -> Matrix6<f64> {
    let g = cr3bp_gravity_gradient(&s.fixed_rows::<3>(0).into_owned())
        + Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 0.0));
    second_order_jacobian(&g, &coriolis())
}

/// CR3BP state + STM right-hand side.
pub fn cr3bp_rhs_stm(y: &Augmented) -> Augmented {
    let (x, _) = unpack(y);
    let mut out = Augmented::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(&crate::cr3bp::rhs(&x));
    stm_rate(&cr3bp_jacobian(&x), y, &mut out);
    out
}

/// ER3BP equations of motion in the pulsating synodic frame (Szebehely, *Theory of Orbits*, §10.3), true anomaly
/// `f` of the primaries as the independent variable, derivatives ′ = d/df:
/// `x″ − 2y′ = ω_x, y″ + 2x′ = ω_y, z″ = ω_z` with `ω = [(x² + y² − e z² cos f)/2 + (1−μ)/r₁ + μ/r₂]/(1 + e cos f)`.
/// For e = 0 this is [`crate::cr3bp::rhs`].
pub fn er3bp_rhs(f: f64, s: &Vector6<f64>, e: f64) -> Vector6<f64> {
    let k = 1.0 / (1.0 + e * f.cos());
    let mut d = crate::cr3bp::rhs(s);
    // cr3bp::rhs gives [v, 2ẏ + Ω_x, −2ẋ + Ω_y, Ω_z] with the circular Ω; scale the potential part by k and
    // add the pulsation term −e cos f z k on z (from the −e z² cos f/2 term).
    let coriolis = Vector3::new(2.0 * s[4], -2.0 * s[3], 0.0);
    let omega_grad = d.fixed_rows::<3>(3).into_owned() - coriolis;
    let z_term = Vector3::new(0.0, 0.0, -e * f.cos() * s[2]);
    d.fixed_rows_mut::<3>(3).copy_from(&(coriolis + (omega_grad + z_term) * k));
    d
}

/// ER3BP Jacobian ∂f/∂x of [`er3bp_rhs`].
pub fn er3bp_jacobian(f: f64, s: &Vector6<f64>, e: f64) -> Matrix6<f64> {
    let k = 1.0 / (1.0 + e * f.cos());
    let g = (cr3bp_gravity_gradient(&s.fixed_rows::<3>(0).into_owned())
        + Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -e * f.cos())))
        * k;
    second_order_jacobian(&g, &coriolis())
}

/// ER3BP state + STM right-hand side.
pub fn er3bp_rhs_stm(f: f64, y: &Augmented, e: f64) -> Augmented {
    let (x, _) = unpack(y);
    let mut out = Augmented::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(&er3bp_rhs(f, &x, e));
    stm_rate(&er3bp_jacobian(f, &x, e), y, &mut out);
    out
}

/// FER4BP single-spacecraft dynamics built on a [`Plant`] (model `Fer4bp`): the plant's gravity (Moon, Earth,
/// Sun with indirect terms) and SRP of `plant.target`; time is FMU time (s from `plant.epoch`).
///
/// The SRP Jacobian treats the sunlit fraction as constant (the shadow boundary is not differentiable); with
/// `switches.eclipse` off it is exact.
pub struct Fer4bp<'a> {
    pub plant: &'a Plant,
}

impl Fer4bp<'_> {
    /// Right-hand side of the 6-state at FMU time `t`.
    pub fn rhs(&self, t: f64, s: &Vector6<f64>) -> Vector6<f64> {
        let b = self.plant.bodies(t);
        let r = s.fixed_rows::<3>(0).into_owned();
        let a = self.plant.acceleration(&r, &self.plant.target, &b);
        Vector6::new(s[3], s[4], s[5], a[0], a[1], a[2])
    }

    fn uses_sun(&self) -> bool {
        self.plant.switches.sun_gravity
    }

    fn uses_srp(&self) -> bool {
        self.plant.switches.srp && self.plant.target.srp_area > 0.0
    }

    /// ∂a/∂r at `r` with the bodies `b`.
    pub fn accel_gradient(&self, r: &Vector3<f64>, b: &crate::plant::Bodies) -> Matrix3<f64> {
        use crate::constants::{AU, GM_EARTH, GM_MOON, GM_SUN, SRP_P0};
        let mut g = point_mass_gradient(GM_MOON, r) + point_mass_gradient(GM_EARTH, &(r - b.earth));
        if self.uses_sun() {
            g += point_mass_gradient(GM_SUN, &(r - b.sun));
        }
        if self.uses_srp() {
            // a = k d/|d|³ with d = r − r_sun, k = ν P₀ AU² C_R A/m  →  ∂a/∂r = −Γ(d)·k/1 (Γ of "μ" = −k).
            let sc = &self.plant.target;
            let k = self.plant.sunlit(r, b) * SRP_P0 * AU * AU * sc.srp_cr * sc.srp_area / sc.mass;
            g -= point_mass_gradient(k, &(r - b.sun));
        }
        g
    }

    /// Jacobian ∂f/∂x at FMU time `t`.
    pub fn jacobian(&self, t: f64, s: &Vector6<f64>) -> Matrix6<f64> {
        let b = self.plant.bodies(t);
        second_order_jacobian(&self.accel_gradient(&s.fixed_rows::<3>(0).into_owned(), &b), &Matrix3::zeros())
    }

    /// State + STM right-hand side.
    pub fn rhs_stm(&self, t: f64, y: &Augmented) -> Augmented {
        let (x, _) = unpack(y);
        let b = self.plant.bodies(t);
        let r = x.fixed_rows::<3>(0).into_owned();
        let a = self.plant.acceleration(&r, &self.plant.target, &b);
        let mut out = Augmented::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&Vector6::new(x[3], x[4], x[5], a[0], a[1], a[2]));
        stm_rate(&second_order_jacobian(&self.accel_gradient(&r, &b), &Matrix3::zeros()), y, &mut out);
        out
    }

    /// ∂f/∂t₀ at FMU time `t`: the explicit time dependence through the body positions,
    /// `Σ_b (∂a/∂r_b) ṙ_b` (gravity only; the SRP epoch term is left out — it is 10⁻⁴ of the solar one).
    pub fn epoch_partial(&self, t: f64, s: &Vector6<f64>) -> Result<Vector6<f64>, crate::ephemeris::EphemerisError> {
        use crate::constants::{GM_EARTH, GM_SUN};
        let bs = self.plant.ephemeris.states_from_moon(self.plant.epoch + t)?;
        let r = s.fixed_rows::<3>(0).into_owned();
        // Direct term g(r − r_b) and indirect term −g(−r_b): ∂/∂r_b = −Γ(r − r_b) + Γ(r_b).
        let grad = |mu: f64, rb: &Vector3<f64>| point_mass_gradient(mu, rb) - point_mass_gradient(mu, &(r - rb));
        let mut da = grad(GM_EARTH, &bs.earth_r) * bs.earth_v;
        if self.uses_sun() {
            da += grad(GM_SUN, &bs.sun_r) * bs.sun_v;
        }
        Ok(Vector6::new(0.0, 0.0, 0.0, da[0], da[1], da[2]))
    }

    /// State + STM + epoch-sensitivity right-hand side: `d/dt (∂x/∂t₀) = A ∂x/∂t₀ + ∂f/∂t₀`.
    pub fn rhs_stm_epoch(&self, t: f64, y: &AugmentedEpoch) -> AugmentedEpoch {
        let (x, _) = unpack(y);
        let b = self.plant.bodies(t);
        let r = x.fixed_rows::<3>(0).into_owned();
        let a = self.plant.acceleration(&r, &self.plant.target, &b);
        let jac = second_order_jacobian(&self.accel_gradient(&r, &b), &Matrix3::zeros());
        let mut out = AugmentedEpoch::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&Vector6::new(x[3], x[4], x[5], a[0], a[1], a[2]));
        stm_rate(&jac, y, &mut out);
        let dxdt0 = y.fixed_rows::<6>(42).into_owned();
        let forcing = self.epoch_partial(t, &x).unwrap_or_else(|_| Vector6::repeat(f64::NAN));
        out.fixed_rows_mut::<6>(42).copy_from(&(jac * dxdt0 + forcing));
        out
    }
}

/// Tolerances for an augmented state: `atol_state` on the 6-state and `atol_stm` on the STM entries.
pub fn tolerances<const M: usize>(rtol: f64, atol_state: [f64; 2], atol_stm: f64) -> Tolerances<M> {
    let mut atol = SVector::<f64, M>::repeat(atol_stm);
    atol.fixed_rows_mut::<3>(0).fill(atol_state[0]);
    atol.fixed_rows_mut::<3>(3).fill(atol_state[1]);
    Tolerances { rtol, atol }
}

/// Propagates a state and its STM (from Φ = I) with the right-hand side `f(t, y)` from `t0` to `t1`.
pub fn propagate_stm<F>(
    f: &F,
    tol: Tolerances<42>,
    t0: f64,
    x0: &Vector6<f64>,
    t1: f64,
) -> Result<(Vector6<f64>, Matrix6<f64>), IntegrationError>
where
    F: Fn(f64, &Augmented) -> Augmented,
{
    let mut ode = Dop853::new(tol);
    let (y, _) = ode.propagate(f, t0, pack(x0, &Matrix6::identity()), t1)?;
    Ok(unpack(&y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cr3bp::NRHO_9_2;
    use crate::ephemeris::{bundled_path, Ephemeris};
    use crate::plant::{Model, Spacecraft, Switches};
    use std::sync::Arc;

    /// Central finite-difference Jacobian of `f` at `x` with per-component steps `h`.
    fn fd_jacobian(f: impl Fn(&Vector6<f64>) -> Vector6<f64>, x: &Vector6<f64>, h: &Vector6<f64>) -> Matrix6<f64> {
        let mut j = Matrix6::zeros();
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = h[k];
            j.set_column(k, &((f(&(x + e)) - f(&(x - e))) / (2.0 * h[k])));
        }
        j
    }

    /// Relative agreement measured against the largest entry of each row block.
    fn close(a: &Matrix6<f64>, b: &Matrix6<f64>, rel: f64) -> bool {
        (a - b).amax() <= rel * b.amax()
    }

    #[test]
    fn cr3bp_jacobian_matches_finite_differences() {
        let x = NRHO_9_2.state() + Vector6::new(0.003, 0.01, -0.02, 0.01, 0.005, -0.02);
        let fd = fd_jacobian(crate::cr3bp::rhs, &x, &Vector6::repeat(1e-6));
        let an = cr3bp_jacobian(&x);
        assert!(close(&an, &fd, 1e-8), "{an}\n{fd}");
    }

    #[test]
    fn er3bp_jacobian_matches_finite_differences_and_reduces_to_cr3bp() {
        let x = NRHO_9_2.state() + Vector6::new(-0.004, 0.02, 0.01, 0.0, 0.01, 0.005);
        for f in [0.0, 1.1, 2.9, 4.4] {
            let fd = fd_jacobian(|s| er3bp_rhs(f, s, 0.0549), &x, &Vector6::repeat(1e-6));
            assert!(close(&er3bp_jacobian(f, &x, 0.0549), &fd, 1e-8));
            assert!((er3bp_rhs(f, &x, 0.0) - crate::cr3bp::rhs(&x)).amax() < 1e-15);
        }
    }

    /// The STM propagated with the variational equations against central differences of propagated states.
    #[test]
    fn cr3bp_stm_matches_finite_differences_over_half_period() {
        let tol = tolerances::<42>(1e-13, [1e-14, 1e-14], 1e-12);
        let t1 = 0.5 * NRHO_9_2.period;
        let f = |_t: f64, y: &Augmented| cr3bp_rhs_stm(y);
        let (_, phi) = propagate_stm(&f, tol, 0.0, &NRHO_9_2.state(), t1).unwrap();
        let prop = |x: &Vector6<f64>| propagate_stm(&f, tol, 0.0, x, t1).unwrap().0;
        let fd = fd_jacobian(prop, &NRHO_9_2.state(), &Vector6::repeat(1e-7));
        assert!(close(&phi, &fd, 1e-6), "{phi}\n{fd}");
        assert!((phi.determinant() - 1.0).abs() < 1e-8, "Liouville: det Φ = 1");
    }

    fn fer4bp_plant(srp: bool) -> Plant {
        let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        let sc = Spacecraft {
            mass: 40_000.0,
            inertia: Matrix3::identity() * 1e6,
            srp_area: 400.0,
            srp_cr: 1.3,
            cp: Vector3::zeros(),
        };
        let sw = Switches { srp, eclipse: false, ..Switches::default() };
        Plant::new(Model::Fer4bp, crate::constants::DEFAULT_EPOCH, eph, sc, sc, sw).unwrap()
    }

    #[test]
    fn fer4bp_jacobian_and_epoch_partial_match_finite_differences() {
        let plant = fer4bp_plant(true);
        let m = Fer4bp { plant: &plant };
        let x = Vector6::new(2.0e7, -1.5e7, -6.5e7, 40.0, 25.0, -10.0);
        let t = 3.0e5;
        let fd = fd_jacobian(|s| m.rhs(t, s), &x, &Vector6::repeat(10.0));
        let an = m.jacobian(t, &x);
        assert!((an - fd).amax() < 1e-7 * an.fixed_view::<3, 3>(3, 0).amax(), "{an}\n{fd}");
        // ∂f/∂t at fixed state = epoch partial (the plant has no other explicit time dependence).
        let dt = 30.0;
        let fd_t = (m.rhs(t + dt, &x) - m.rhs(t - dt, &x)) / (2.0 * dt);
        let an_t = m.epoch_partial(t, &x).unwrap();
        assert!((an_t - fd_t).amax() < 1e-4 * an_t.amax(), "{an_t} vs {fd_t}");
    }

    #[test]
    fn fer4bp_stm_and_epoch_sensitivity_match_finite_differences() {
        let plant = fer4bp_plant(false);
        let m = Fer4bp { plant: &plant };
        let x0 = Vector6::new(1.0e7, -2.0e7, -6.8e7, 30.0, 20.0, 5.0);
        let (t0, t1) = (0.0, 2.0 * 86_400.0);
        let tol = tolerances::<48>(1e-12, [1e-5, 1e-8], 1e-10);
        let run = |x: &Vector6<f64>, t0: f64| {
            let mut y = AugmentedEpoch::zeros();
            y.fixed_rows_mut::<42>(0).copy_from(&pack(x, &Matrix6::identity()));
            Dop853::new(tol).propagate(&|t, y| m.rhs_stm_epoch(t, y), t0, y, t1).unwrap().0
        };
        let y = run(&x0, t0);
        let (_, phi) = unpack(&y);
        let h = Vector6::new(100.0, 100.0, 100.0, 1e-3, 1e-3, 1e-3);
        let fd = fd_jacobian(|x| run(x, t0).fixed_rows::<6>(0).into_owned(), &x0, &h);
        for (rows, cols) in [(0, 0), (0, 3), (3, 0), (3, 3)] {
            let (a, b) = (phi.fixed_view::<3, 3>(rows, cols), fd.fixed_view::<3, 3>(rows, cols));
            assert!((a - b).amax() < 1e-5 * b.amax(), "block {rows},{cols}: {a} vs {b}");
        }
        // Shifting the epoch by dt with the same initial state: x(t1; t0 = 0, epoch + dt) is the plant at
        // epoch + dt, i.e. same FMU time axis with bodies shifted — emulate with a second plant.
        let dt = 60.0;
        let shifted = |d: f64| {
            let mut p = plant.clone();
            p.epoch += d;
            let m2 = Fer4bp { plant: &p };
            let tol6 = tolerances::<6>(1e-12, [1e-5, 1e-8], 0.0);
            Dop853::new(tol6).propagate(&|t, s| m2.rhs(t, s), t0, x0, t1).unwrap().0
        };
        let fd_e = (shifted(dt) - shifted(-dt)) / (2.0 * dt);
        let an_e = y.fixed_rows::<6>(42).into_owned();
        assert!((an_e - fd_e).amax() < 1e-4 * an_e.amax(), "{an_e} vs {fd_e}");
    }
}
