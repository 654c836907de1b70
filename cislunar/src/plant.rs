//! The coupled 6-DOF plant of target T and chaser C (paper §2, eqs. 1–12) in the Moon-centred inertial frame
//! (MCI: Moon centre, J2000 axes).
//!
//! State (26): `[r_T, v_T, q_T, ω_T, x, ẋ, q_C, ω_C]`. The chaser's translation is carried as the relative
//! state x = r_C − r_T, ẋ (eqs. 5–6) with the exact nonlinear difference of the absolute accelerations, so that
//! the relative motion keeps its own error control instead of being the difference of two 7·10⁷ m positions.
//! Quaternions are scalar-last Hamilton `q_IB`; rates are body components.

use crate::attitude::{euler_rate, from_xyzw, gravity_gradient, quaternion_rate};
use crate::constants::{GM_EARTH, GM_MOON, GM_SUN, R_EARTH, R_MOON};
use crate::cr3bp::{SynodicMap, ER3BP_ECCENTRICITY, GM_TOTAL, MU};
use crate::ephemeris::{Ephemeris, EphemerisError};
use crate::forces::{point_mass, shadow_boundaries, srp, sunlit_fraction};
use crate::frames::{body_to_lvlh, lvlh_flipped, synodic_axes, Lvlh};
use crate::integrate::{Control as Step, Dop853, IntegrationError, StepView, Tolerances};
use crate::relative::{delta_omega, delta_q};
use nalgebra::{Matrix3, SVector, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Number of plant states.
pub const N: usize = 26;
/// Plant state vector.
pub type State = SVector<f64, N>;

/// Offsets of the state blocks.
pub mod idx {
    pub const R_T: usize = 0;
    pub const V_T: usize = 3;
    pub const Q_T: usize = 6;
    pub const W_T: usize = 10;
    pub const X: usize = 13;
    pub const XDOT: usize = 16;
    pub const Q_C: usize = 19;
    pub const W_C: usize = 23;
}

/// Dynamical model of the primaries (FMU parameter `model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Model {
    /// Earth on a circle about the Moon, CR3BP constants; no Sun, no SRP.
    Cr3bp,
    /// Earth on a Kepler ellipse (e = 0.0549) about the Moon, CR3BP constants; no Sun, no SRP.
    Er3bp,
    /// Full-ephemeris restricted 4-body problem: Earth, Moon, Sun from the ephemeris, SRP.
    Fer4bp,
}

/// Mass properties and SRP data of one spacecraft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spacecraft {
    pub mass: f64,
    /// Inertia tensor in body axes, kg m².
    pub inertia: Matrix3<f64>,
    pub srp_area: f64,
    pub srp_cr: f64,
    /// Centre of pressure relative to the centre of mass, body axes, m.
    pub cp: Vector3<f64>,
}

impl Spacecraft {
    /// Checks the physical validity of the data; the error names the field (prefixed with `name`).
    pub fn validate(&self, name: &str) -> Result<(), String> {
        if !(self.mass > 0.0 && self.mass.is_finite()) {
            return Err(format!("{name}.mass = {}: must be finite and > 0", self.mass));
        }
        let j = &self.inertia;
        if (j - j.transpose()).amax() > 1e-12 * j.amax() {
            return Err(format!("{name}.inertia is not symmetric"));
        }
        let eig = j.symmetric_eigenvalues();
        let (lo, hi) = (eig.min(), eig.max());
        if !(lo > 0.0 && hi.is_finite()) {
            return Err(format!("{name}.inertia must be positive definite (smallest principal moment {lo})"));
        }
        let mut sorted = [eig[0], eig[1], eig[2]];
        sorted.sort_by(f64::total_cmp);
        if sorted[2] > (sorted[0] + sorted[1]) * (1.0 + 1e-12) {
            return Err(format!("{name}.inertia violates the triangle inequality of principal moments {sorted:?}"));
        }
        if !(self.srp_area >= 0.0 && self.srp_area.is_finite()) {
            return Err(format!("{name}.srp.area = {}: must be finite and ≥ 0", self.srp_area));
        }
        if !(self.srp_cr >= 0.0 && self.srp_cr <= 2.0) {
            return Err(format!("{name}.srp.cr = {}: must be in [0, 2]", self.srp_cr));
        }
        Ok(())
    }
}

/// Perturbations that can be switched off (FMU parameters `enable.*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Switches {
    pub sun_gravity: bool,
    pub srp: bool,
    pub eclipse: bool,
    pub gravity_gradient: bool,
    pub srp_torque: bool,
}

impl Default for Switches {
    fn default() -> Self {
        Self { sun_gravity: true, srp: true, eclipse: true, gravity_gradient: true, srp_torque: true }
    }
}

/// Control of one spacecraft over a step: acceleration (MCI) and angular acceleration (body axes).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Control {
    pub a: Vector3<f64>,
    pub alpha: Vector3<f64>,
}

/// The target's own attitude control (a cooperative station's ACS on the plant side, not the flight software):
/// it holds the LVLH frame turned 180° about V-bar ([`lvlh_flipped`], frame R) with a PD law on the true state,
/// the reference motion and the gyroscopic term fed forward (fmus/dynamics/readme.md §Target attitude control):
///
/// `α = J⁻¹(ω × Jω) + δqᵀ ω̇_R − δω × ω_R^B − ω_n² e − 2 ζ ω_n δω`,
///
/// with δq = q_R⁻¹ ⊗ q (body → R), e = 2 sgn(δq_w) δq_xyz (the small-angle rotation vector), ω_R^B = δqᵀ ω_R,
/// δω = ω − ω_R^B. With eq. (3) this leaves the error dynamics `δω̇ = J⁻¹τ − ω_n² e − 2 ζ ω_n δω` (linearised
/// `ë + 2ζω_n ė + ω_n² e = J⁻¹τ`): the environmental torque τ is the disturbance, rejected to |J⁻¹τ|/ω_n².
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AttitudeHold {
    /// Closed-loop natural frequency ω_n, rad/s.
    pub omega: f64,
    /// Closed-loop damping ratio ζ.
    pub zeta: f64,
}

impl AttitudeHold {
    /// Control angular acceleration (body axes) of a body with inertia `j` (inverse `j_inv`), attitude `q` and
    /// body rate `w`, whose reference is the LVLH frame `l` turned 180° about V-bar, `dw_l` the time derivative of
    /// `l.omega` ([`lvlh_rate_derivative`]).
    pub fn alpha(
        &self,
        j: &Matrix3<f64>,
        j_inv: &Matrix3<f64>,
        q: &UnitQuaternion<f64>,
        w: &Vector3<f64>,
        l: &Lvlh,
        dw_l: &Vector3<f64>,
    ) -> Vector3<f64> {
        // R's axes are LVLH's with y and z reversed, so [`body_to_lvlh`] also maps LVLH components to R's.
        let w_ref = body_to_lvlh(&l.omega);
        let dw_ref = body_to_lvlh(dw_l);
        let dq = lvlh_flipped(l).inverse() * q;
        let sign = if dq.w < 0.0 { -1.0 } else { 1.0 };
        let e = dq.as_ref().coords.xyz() * (2.0 * sign);
        let w_ref_b = dq.inverse() * w_ref;
        let dw = w - w_ref_b;
        j_inv * w.cross(&(j * w)) + dq.inverse() * dw_ref
            - dw.cross(&w_ref_b)
            - e * (self.omega * self.omega)
            - dw * (2.0 * self.zeta * self.omega)
    }
}

/// Time derivative of the LVLH angular velocity's H-bar component `−|h|/|r|²` (LVLH components; [`Lvlh::new`]),
/// from `ḣ = r × a`: `d/dt(−|h|/r²) = −ĥ·(r × a)/r² + 2|h|(r·v)/r⁴`. The R-bar component's derivative needs the
/// jerk; it is left to the feedback of [`AttitudeHold`] (it is ~|a_pert|/|v| smaller).
pub fn lvlh_rate_derivative(r: &Vector3<f64>, v: &Vector3<f64>, a: &Vector3<f64>) -> Vector3<f64> {
    let h = r.cross(v);
    let (r2, hn) = (r.norm_squared(), h.norm());
    Vector3::new(0.0, -h.dot(&r.cross(a)) / (hn * r2) + 2.0 * hn * r.dot(v) / (r2 * r2), 0.0)
}

/// Positions relative to the Moon (MCI, m) of the bodies the model uses at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bodies {
    pub earth: Vector3<f64>,
    /// From the ephemeris in every model (CR3BP/ER3BP do not use it).
    pub sun: Vector3<f64>,
    /// Acceleration of the Moon caused by the Earth (and the Sun in FER4BP): the indirect term of the
    /// Moon-centred frame, the same for every spacecraft.
    pub moon_accel: Vector3<f64>,
}

/// Errors of the plant.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantError {
    Ephemeris(EphemerisError),
    Integration(IntegrationError),
}

impl std::fmt::Display for PlantError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Ephemeris(e) => write!(f, "ephemeris: {e}"),
            Self::Integration(e) => write!(f, "integration: {e}"),
        }
    }
}

impl std::error::Error for PlantError {}

impl From<EphemerisError> for PlantError {
    fn from(e: EphemerisError) -> Self {
        Self::Ephemeris(e)
    }
}

/// Derived relative quantities of eqs. (5)–(11) and the LVLH frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relative {
    pub x_lvlh: Vector3<f64>,
    pub v_lvlh: Vector3<f64>,
    pub dq: UnitQuaternion<f64>,
    pub dw: Vector3<f64>,
    pub range: f64,
    pub range_rate: f64,
}

/// The plant: environment, spacecraft and model choice.
#[derive(Debug, Clone)]
pub struct Plant {
    pub model: Model,
    /// TDB seconds past J2000 at FMU time 0.
    pub epoch: f64,
    pub ephemeris: Arc<Ephemeris>,
    /// Synodic axes anchored at the epoch (CR3BP/ER3BP primaries and NRHO mapping).
    pub synodic: SynodicMap,
    pub target: Spacecraft,
    pub chaser: Spacecraft,
    pub switches: Switches,
    /// The target's own attitude control, evaluated inside the integration (None: the target is free).
    pub target_acs: Option<AttitudeHold>,
    j_inv: [Matrix3<f64>; 2],
}

impl Plant {
    /// Builds the plant; fails if the epoch is not covered by the ephemeris.
    pub fn new(
        model: Model,
        epoch: f64,
        ephemeris: Arc<Ephemeris>,
        target: Spacecraft,
        chaser: Spacecraft,
        switches: Switches,
    ) -> Result<Self, PlantError> {
        let b = ephemeris.states_from_moon(epoch)?;
        let synodic = SynodicMap { c0: synodic_axes(&b.earth_r, &b.earth_v) };
        let inv = |s: &Spacecraft| s.inertia.try_inverse().unwrap_or_else(Matrix3::zeros);
        let j_inv = [inv(&target), inv(&chaser)];
        Ok(Self { model, epoch, ephemeris, synodic, target, chaser, switches, target_acs: None, j_inv })
    }

    /// (GM_Earth, GM_Moon): DE421 values in FER4BP, the CR3BP-consistent split of LU³/TU² otherwise.
    pub fn gm(&self) -> (f64, f64) {
        match self.model {
            Model::Fer4bp => (GM_EARTH, GM_MOON),
            Model::Cr3bp | Model::Er3bp => ((1.0 - MU) * GM_TOTAL, MU * GM_TOTAL),
        }
    }

    fn fer4bp(&self) -> bool {
        self.model == Model::Fer4bp
    }

    /// Checks that the ephemeris covers FMU times [t0, t1].
    pub fn check_span(&self, t0: f64, t1: f64) -> Result<(), PlantError> {
        let (a, b) = self.ephemeris.coverage();
        for t in [t0, t1] {
            let et = self.epoch + t;
            if !(et >= a && et <= b) {
                return Err(EphemerisError::OutOfRange { et, start: a, end: b }.into());
            }
        }
        Ok(())
    }

    /// Earth and Sun relative to the Moon at FMU time `t`, as the model sees them. Outside the ephemeris
    /// coverage the positions are NaN (the integrator then stops with `NonFinite`; [`Self::check_span`] first).
    pub fn bodies(&self, t: f64) -> Bodies {
        let [earth_eph, sun] =
            self.ephemeris.earth_sun_from_moon(self.epoch + t).unwrap_or([Vector3::repeat(f64::NAN); 2]);
        let earth = match self.model {
            Model::Fer4bp => earth_eph,
            Model::Cr3bp => self.synodic.earth_circular(t),
            Model::Er3bp => self.synodic.earth_elliptic(t, ER3BP_ECCENTRICITY),
        };
        let (mu_e, _) = self.gm();
        let mut moon_accel = point_mass(mu_e, &(-earth));
        if self.fer4bp() && self.switches.sun_gravity {
            moon_accel += point_mass(GM_SUN, &(-sun));
        }
        Bodies { earth, sun, moon_accel }
    }

    /// Sunlit fraction at MCI position `r` (1 when eclipses are off).
    pub fn sunlit(&self, r: &Vector3<f64>, b: &Bodies) -> f64 {
        if !self.switches.eclipse {
            return 1.0;
        }
        sunlit_fraction(r, &b.sun, &b.earth, R_EARTH) * sunlit_fraction(r, &b.sun, &Vector3::zeros(), R_MOON)
    }

    /// Gravitational acceleration at MCI position `r` (eq. 2 with the indirect terms of the Moon-centred frame).
    /// Each third body contributes its direct term at `r − r_b` here; `b.moon_accel` holds the indirect terms
    /// (see [`crate::forces::third_body`] for the one-body form).
    pub fn gravity(&self, r: &Vector3<f64>, b: &Bodies) -> Vector3<f64> {
        let (mu_e, mu_m) = self.gm();
        let mut a = point_mass(mu_m, r) + point_mass(mu_e, &(r - b.earth)) - b.moon_accel;
        if self.fer4bp() && self.switches.sun_gravity {
            a += point_mass(GM_SUN, &(r - b.sun));
        }
        a
    }

    /// SRP acceleration of `sc` at `r` (zero outside FER4BP or when switched off).
    pub fn srp(&self, r: &Vector3<f64>, sc: &Spacecraft, b: &Bodies) -> Vector3<f64> {
        if !(self.fer4bp() && self.switches.srp) {
            return Vector3::zeros();
        }
        srp(r, &b.sun, sc.srp_cr, sc.srp_area / sc.mass, self.sunlit(r, b))
    }

    /// External torque on `sc` (body axes) at `r` with attitude `q`: gravity gradient of Earth, Moon (and Sun in
    /// FER4BP), and the SRP force acting at the centre of pressure (eq. 3's α terms times J).
    pub fn torque(
        &self,
        r: &Vector3<f64>,
        q: &UnitQuaternion<f64>,
        sc: &Spacecraft,
        b: &Bodies,
        a_srp: &Vector3<f64>,
    ) -> Vector3<f64> {
        let mut tau = Vector3::zeros();
        if self.switches.gravity_gradient {
            let (mu_e, mu_m) = self.gm();
            let to_body = q.inverse().to_rotation_matrix();
            tau += gravity_gradient(mu_m, &(to_body * r), &sc.inertia);
            tau += gravity_gradient(mu_e, &(to_body * (r - b.earth)), &sc.inertia);
            if self.fer4bp() && self.switches.sun_gravity {
                tau += gravity_gradient(GM_SUN, &(to_body * (r - b.sun)), &sc.inertia);
            }
        }
        if self.switches.srp_torque && self.fer4bp() && self.switches.srp {
            tau += sc.cp.cross(&(q.inverse() * (a_srp * sc.mass)));
        }
        tau
    }

    /// Total (non-control) acceleration of `sc` at `r`.
    pub fn acceleration(&self, r: &Vector3<f64>, sc: &Spacecraft, b: &Bodies) -> Vector3<f64> {
        self.gravity(r, b) + self.srp(r, sc, b)
    }

    /// Time derivative of the 26-state (eqs. 1–6 and 3–4 for both spacecraft), with controls held constant.
    pub fn derivative(&self, t: f64, s: &State, u_t: &Control, u_c: &Control) -> State {
        let b = self.bodies(t);
        let r_t = s.fixed_rows::<3>(idx::R_T).into_owned();
        let x = s.fixed_rows::<3>(idx::X).into_owned();
        let r_c = r_t + x;
        let srp_t = self.srp(&r_t, &self.target, &b);
        let srp_c = self.srp(&r_c, &self.chaser, &b);
        let a_t = self.gravity(&r_t, &b) + srp_t + u_t.a;
        let a_c = self.gravity(&r_c, &b) + srp_c + u_c.a;
        let mut d = State::zeros();
        d.fixed_rows_mut::<3>(idx::R_T).copy_from(&s.fixed_rows::<3>(idx::V_T));
        d.fixed_rows_mut::<3>(idx::V_T).copy_from(&a_t);
        d.fixed_rows_mut::<3>(idx::X).copy_from(&s.fixed_rows::<3>(idx::XDOT));
        d.fixed_rows_mut::<3>(idx::XDOT).copy_from(&(a_c - a_t));
        for (sc, j_inv, r, a_srp, u, qi, wi) in [
            (&self.target, &self.j_inv[0], &r_t, &srp_t, u_t, idx::Q_T, idx::W_T),
            (&self.chaser, &self.j_inv[1], &r_c, &srp_c, u_c, idx::Q_C, idx::W_C),
        ] {
            let q4: Vector4<f64> = s.fixed_rows::<4>(qi).into_owned();
            let w = s.fixed_rows::<3>(wi).into_owned();
            let tau = self.torque(r, &from_xyzw(&q4), sc, &b, a_srp);
            d.fixed_rows_mut::<4>(qi).copy_from(&quaternion_rate(&q4, &w));
            d.fixed_rows_mut::<3>(wi).copy_from(&(euler_rate(&sc.inertia, j_inv, &w, &tau) + u.alpha));
        }
        if let Some(alpha) = self.acs_alpha(s, &a_t) {
            let w_dot = d.fixed_rows::<3>(idx::W_T) + alpha;
            d.fixed_rows_mut::<3>(idx::W_T).copy_from(&w_dot);
        }
        d
    }

    /// The target ACS's angular acceleration (body axes) in state `s` with total target acceleration `a_t`.
    fn acs_alpha(&self, s: &State, a_t: &Vector3<f64>) -> Option<Vector3<f64>> {
        self.target_acs.map(|acs| {
            let q = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
            let r = s.fixed_rows::<3>(idx::R_T).into_owned();
            let v = s.fixed_rows::<3>(idx::V_T).into_owned();
            let w = s.fixed_rows::<3>(idx::W_T).into_owned();
            let l = Lvlh::new(&r, &v, a_t);
            acs.alpha(&self.target.inertia, &self.j_inv[0], &q, &w, &l, &lvlh_rate_derivative(&r, &v, a_t))
        })
    }

    /// The target ACS's angular acceleration (body axes) at time `t` in state `s` (None when the target is free).
    pub fn target_acs_alpha(&self, t: f64, s: &State, u_t: &Control) -> Option<Vector3<f64>> {
        self.target_acs?;
        let b = self.bodies(t);
        let r = s.fixed_rows::<3>(idx::R_T).into_owned();
        self.acs_alpha(s, &(self.acceleration(&r, &self.target, &b) + u_t.a))
    }

    /// Integrates the plant from `t0` to `t1` with constant controls; checks the ephemeris span first and
    /// renormalises the quaternions at the end. When eclipses are modelled, the integration is restarted at
    /// every shadow boundary (located on the dense output), where the SRP force has a kink the error
    /// estimator would otherwise step across.
    pub fn propagate(
        &self,
        ode: &mut Dop853<N>,
        t0: f64,
        s0: &State,
        t1: f64,
        u_t: &Control,
        u_c: &Control,
    ) -> Result<State, PlantError> {
        self.check_span(t0, t1)?;
        let f = |t: f64, s: &State| self.derivative(t, s, u_t, u_c);
        let (mut t, mut s) = (t0, *s0);
        loop {
            let mut restart = None;
            let result = ode.propagate_observed(&f, t, s, t1, |step| match self.shadow_event(step) {
                Some(event) => {
                    restart = Some(event);
                    Step::Stop("shadow boundary".into())
                }
                None => Step::Continue,
            });
            match (result, restart) {
                (Ok((y, _)), _) => {
                    s = y;
                    break;
                }
                (Err(IntegrationError::Stopped { .. }), Some((te, ye))) => (t, s) = (te, ye),
                (Err(e), _) => return Err(PlantError::Integration(e)),
            }
        }
        for qi in [idx::Q_T, idx::Q_C] {
            let q = s.fixed_rows::<4>(qi).normalize();
            s.fixed_rows_mut::<4>(qi).copy_from(&q);
        }
        Ok(s)
    }

    /// Shadow-boundary functions of both spacecraft for the Earth and the Moon
    /// ([`crate::forces::shadow_boundaries`]).
    fn shadow_functions(&self, t: f64, s: &State) -> [f64; 8] {
        let b = self.bodies(t);
        let r_t = s.fixed_rows::<3>(idx::R_T).into_owned();
        let r_c = r_t + s.fixed_rows::<3>(idx::X);
        let mut g = [0.0; 8];
        for (k, (r, (body, radius))) in
            [r_t, r_c].iter().flat_map(|r| [(b.earth, R_EARTH), (Vector3::zeros(), R_MOON)].map(|o| (r, o))).enumerate()
        {
            let [pen, umb] = shadow_boundaries(r, &b.sun, &body, radius);
            g[2 * k] = pen;
            g[2 * k + 1] = umb;
        }
        g
    }

    /// The first shadow boundary crossed inside an accepted step (by bisection on its dense output), unless the
    /// SRP force is not modelled or the crossing is the step's own start (a restart point).
    fn shadow_event<F: Fn(f64, &State) -> State>(&self, step: &StepView<'_, N, F>) -> Option<(f64, State)> {
        if !(self.fer4bp() && self.switches.srp && self.switches.eclipse) {
            return None;
        }
        let (g0, g1) = (self.shadow_functions(step.t0, &step.y0), self.shadow_functions(step.t1, &step.y1));
        let crossed: Vec<usize> = (0..8).filter(|&i| (g0[i] > 0.0) != (g1[i] > 0.0)).collect();
        if crossed.is_empty() {
            return None;
        }
        let dense = step.dense();
        let mut first = step.t1;
        for i in crossed {
            let (mut lo, mut hi) = (step.t0, step.t1);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if (self.shadow_functions(mid, &dense.eval(mid))[i] > 0.0) == (g0[i] > 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            first = if (hi - step.t0).abs() < (first - step.t0).abs() { hi } else { first };
        }
        let span = (step.t1 - step.t0).abs();
        if (first - step.t0).abs() <= 1e-9 * span || (first - step.t1).abs() <= 1e-9 * span {
            return None;
        }
        Some((first, dense.eval(first)))
    }

    /// The LVLH frame of the target in state `s` at time `t` (uses the target's total acceleration, control
    /// included, for the out-of-plane rate term).
    pub fn lvlh(&self, t: f64, s: &State, u_t: &Control) -> Lvlh {
        let b = self.bodies(t);
        let r = s.fixed_rows::<3>(idx::R_T).into_owned();
        let v = s.fixed_rows::<3>(idx::V_T).into_owned();
        Lvlh::new(&r, &v, &(self.acceleration(&r, &self.target, &b) + u_t.a))
    }

    /// Relative quantities of eqs. (5)–(11) in state `s` at time `t`.
    pub fn relative(&self, t: f64, s: &State, u_t: &Control) -> Relative {
        let x = s.fixed_rows::<3>(idx::X).into_owned();
        let xdot = s.fixed_rows::<3>(idx::XDOT).into_owned();
        let (x_lvlh, v_lvlh) = self.lvlh(t, s, u_t).to_lvlh(&x, &xdot);
        let q_t = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
        let q_c = from_xyzw(&s.fixed_rows::<4>(idx::Q_C).into_owned());
        let dq = delta_q(&q_t, &q_c);
        let dw = delta_omega(&dq, &s.fixed_rows::<3>(idx::W_T).into_owned(), &s.fixed_rows::<3>(idx::W_C).into_owned());
        let range = x.norm();
        let range_rate = if range > 0.0 { x.dot(&xdot) / range } else { xdot.norm() };
        Relative { x_lvlh, v_lvlh, dq, dw, range, range_rate }
    }
}

/// Per-component tolerances of the 26-state: `atol` = (position m, velocity m/s, quaternion, rate rad/s).
pub fn tolerances(rtol: f64, atol: [f64; 4]) -> Tolerances<N> {
    let [r, v, q, w] = atol;
    let mut a = State::zeros();
    for (start, len, val) in [
        (idx::R_T, 3, r),
        (idx::V_T, 3, v),
        (idx::Q_T, 4, q),
        (idx::W_T, 3, w),
        (idx::X, 3, r),
        (idx::XDOT, 3, v),
        (idx::Q_C, 4, q),
        (idx::W_C, 3, w),
    ] {
        a.rows_mut(start, len).fill(val);
    }
    Tolerances { rtol, atol: a }
}
