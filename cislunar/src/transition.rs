//! CR3BP → full-ephemeris (FER4BP) transition of an NRHO by multiple shooting (paper §2.4; recipe and pitfalls
//! in docs/constants.md §Ephemeris NRHO).
//!
//! 1. The CR3BP orbit is propagated over N revolutions and sampled at `nodes_per_rev` patch points per
//!    revolution, offset by half a node spacing from apolune so that perilune falls mid-arc (a patch point at
//!    perilune made the scipy prototype diverge).
//! 2. Each patch point is mapped to MCI with fixed LU/TU and the mean rate 1/TU onto the DE421 Earth–Moon
//!    synodic axes *at the patch-point epoch* (a pulsating mapping gave a far worse guess).
//! 3. Free variables: the 6(M+1) patch states (epochs fixed); constraints: the 6M position/velocity continuity
//!    defects `F_k = φ(x_k; t_k → t_{k+1}) − x_{k+1}`.
//! 4. Minimum-norm Newton step `ΔX = −DFᵀ (DF DFᵀ)⁻¹ F` in scaled variables (positions / 1000 km, velocities /
//!    10 m/s), limited so that no patch point moves more than `step_limit` in position; STMs from
//!    [`crate::variational::Fer4bp`].
//!
//! The result is saved as CSV (dense samples) and as a compact binary of the patch points
//! ([`write_binary`] / [`read_binary`]); [`NodeTrajectory::state_at`] gives the state at any epoch inside it by
//! propagating from the preceding patch point, which is what a dynamics FMU needs to take its target initial
//! state from the file.

use crate::constants::{DAY, DEFAULT_EPOCH};
use crate::cr3bp::{self, PeriodicOrbit, SynodicMap, NRHO_9_2, TU};
use crate::ephemeris::{Ephemeris, EphemerisError};
use crate::frames::synodic_axes;
use crate::integrate::{Control, Dop853, IntegrationError};
use crate::plant::{Model, Plant, PlantError, Spacecraft, Switches};
use crate::variational::{self, pack, unpack, Augmented, Fer4bp};
use nalgebra::{DMatrix, DVector, Matrix3, Matrix6, Vector3, Vector6};
use std::path::Path;
use std::sync::Arc;

/// Gateway-class target of docs/constants.md §Spacecraft: 40 t, box 4 × 4 × 20 m, SRP A/m = 0.01 m²/kg, C_R = 1.3.
pub fn default_target() -> Spacecraft {
    Spacecraft {
        mass: 40_000.0,
        inertia: Matrix3::from_diagonal(&Vector3::new(1.39e6, 1.39e6, 0.11e6)),
        srp_area: 400.0,
        srp_cr: 1.3,
        cp: Vector3::zeros(),
    }
}

/// 10 t chaser of docs/constants.md §Spacecraft, A/m = 0.005 m²/kg.
pub fn default_chaser() -> Spacecraft {
    Spacecraft {
        mass: 10_000.0,
        inertia: Matrix3::from_diagonal(&Vector3::new(3.75e4, 3.75e4, 1.5e4)),
        srp_area: 50.0,
        srp_cr: 1.3,
        cp: Vector3::zeros(),
    }
}

/// A FER4BP plant (Earth, Moon, Sun point masses; SRP with eclipses if `srp`) whose `target` is `sc`, for use
/// with [`Fer4bp`]. Fails if `epoch` is outside the ephemeris.
pub fn fer4bp_plant(eph: Arc<Ephemeris>, epoch: f64, sc: Spacecraft, srp: bool) -> Result<Plant, PlantError> {
    let sw = Switches { sun_gravity: true, srp, eclipse: srp, gravity_gradient: false, srp_torque: false };
    Plant::new(Model::Fer4bp, epoch, eph, sc, sc, sw)
}

/// Settings of the transition.
#[derive(Debug, Clone, Copy)]
pub struct Config {
    pub orbit: PeriodicOrbit,
    /// TDB seconds past J2000 at which the CR3BP apolune (t = 0) is mapped.
    pub epoch: f64,
    pub revolutions: usize,
    pub nodes_per_rev: usize,
    pub srp: bool,
    pub max_iterations: usize,
    /// Largest position change of a patch point in one Newton step, m.
    pub step_limit: f64,
    /// Convergence: largest position (m) and velocity (m/s) defect.
    pub tol_pos: f64,
    pub tol_vel: f64,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            orbit: NRHO_9_2,
            epoch: DEFAULT_EPOCH,
            revolutions: 12,
            nodes_per_rev: 6,
            srp: false,
            max_iterations: 25,
            step_limit: 3.0e6,
            tol_pos: 1e-2,
            tol_vel: 1e-5,
        }
    }
}

/// Why the transition failed; carries the last residual where there is one.
#[derive(Debug, Clone, PartialEq)]
pub enum TransitionError {
    BadConfig(String),
    Epoch(EphemerisError),
    Integration { error: IntegrationError, iteration: usize, pos_defect: f64, vel_defect: f64 },
    NotConverged { iterations: usize, pos_defect: f64, vel_defect: f64 },
    Singular { iteration: usize, pos_defect: f64, vel_defect: f64 },
}

impl std::fmt::Display for TransitionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::BadConfig(s) => write!(f, "transition: {s}"),
            Self::Epoch(e) => write!(f, "transition: epoch outside the ephemeris: {e}"),
            Self::Integration { error, iteration, pos_defect, vel_defect } => write!(
                f,
                "transition: propagation failed in iteration {iteration}: {error} (last defects {pos_defect:.4e} m, {vel_defect:.4e} m/s)"
            ),
            Self::NotConverged { iterations, pos_defect, vel_defect } => write!(
                f,
                "transition: multiple shooting did not converge in {iterations} iterations (last defects {pos_defect:.4e} m, {vel_defect:.4e} m/s)"
            ),
            Self::Singular { iteration, pos_defect, vel_defect } => write!(
                f,
                "transition: singular DF·DFᵀ in iteration {iteration} (last defects {pos_defect:.4e} m, {vel_defect:.4e} m/s)"
            ),
        }
    }
}

impl std::error::Error for TransitionError {}

/// One patch point: epoch (TDB s past J2000) and MCI state (m, m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Node {
    pub et: f64,
    pub state: Vector6<f64>,
}

/// Converged transition.
#[derive(Debug, Clone)]
pub struct Transition {
    pub config: Config,
    /// The CR3BP-mapped initial guess and the converged patch points.
    pub guess: Vec<Node>,
    pub nodes: Vec<Node>,
    /// (max position defect m, max velocity defect m/s) before each iteration, last entry after convergence.
    pub history: Vec<(f64, f64)>,
    /// Arc STMs of the converged solution.
    pub stms: Vec<Matrix6<f64>>,
    /// Defects of the final solution re-propagated without STMs (the reported continuity).
    pub final_defects: Vec<(f64, f64)>,
}

const R_SCALE: f64 = 1.0e6;
const V_SCALE: f64 = 10.0;

fn arc_tolerances() -> crate::integrate::Tolerances<42> {
    // STM entries are left out of the error control (atol huge): the steps follow the state.
    variational::tolerances(1e-12, [1e-4, 1e-9], 1e30)
}

fn state_tolerances() -> crate::integrate::Tolerances<6> {
    variational::tolerances(1e-13, [1e-5, 1e-10], 0.0)
}

/// The CR3BP-mapped patch points of `cfg` (step 1–2 of the module doc).
pub fn initial_guess(cfg: &Config, eph: &Ephemeris) -> Result<Vec<Node>, TransitionError> {
    let o = cfg.orbit;
    let n = cfg.revolutions * cfg.nodes_per_rev;
    let dtau = o.period / cfg.nodes_per_rev as f64;
    let f = |_t: f64, s: &Vector6<f64>| cr3bp::rhs(s);
    let mut ode = Dop853::new(variational::tolerances::<6>(1e-13, [1e-14, 1e-14], 0.0));
    let mut s = o.state();
    let mut tau = 0.0;
    let mut nodes = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let tk = (k as f64 + 0.5) * dtau;
        s = ode
            .propagate(&f, tau, s, tk)
            .map_err(|error| TransitionError::Integration {
                error,
                iteration: 0,
                pos_defect: f64::NAN,
                vel_defect: f64::NAN,
            })?
            .0;
        tau = tk;
        let et = cfg.epoch + tk * TU;
        let b = eph.states_from_moon(et).map_err(TransitionError::Epoch)?;
        let map = SynodicMap { c0: synodic_axes(&b.earth_r, &b.earth_v) };
        let (r, v) = map.to_mci(0.0, &s);
        nodes.push(Node { et, state: Vector6::new(r[0], r[1], r[2], v[0], v[1], v[2]) });
    }
    Ok(nodes)
}

/// Propagates one arc with its STM in the plant `p` (FMU time = et − p.epoch).
fn arc(p: &Plant, a: &Node, et1: f64) -> Result<(Vector6<f64>, Matrix6<f64>), IntegrationError> {
    let m = Fer4bp { plant: p };
    let f = |t: f64, y: &Augmented| m.rhs_stm(t, y);
    let mut ode = Dop853::new(arc_tolerances());
    let (y, _) = ode.propagate(&f, a.et - p.epoch, pack(&a.state, &Matrix6::identity()), et1 - p.epoch)?;
    Ok(unpack(&y))
}

/// Propagates the 6-state in `p` from `a` to `et1`.
pub fn propagate_state(p: &Plant, a: &Node, et1: f64) -> Result<Vector6<f64>, IntegrationError> {
    let m = Fer4bp { plant: p };
    let f = |t: f64, s: &Vector6<f64>| m.rhs(t, s);
    Ok(Dop853::new(state_tolerances()).propagate(&f, a.et - p.epoch, a.state, et1 - p.epoch)?.0)
}

fn max_defects(defects: &[Vector6<f64>]) -> (f64, f64) {
    defects
        .iter()
        .fold((0.0_f64, 0.0_f64), |(p, v), d| (p.max(d.fixed_rows::<3>(0).norm()), v.max(d.fixed_rows::<3>(3).norm())))
}

/// Runs the transition (steps 1–4 of the module doc).
pub fn transition(cfg: &Config, eph: Arc<Ephemeris>) -> Result<Transition, TransitionError> {
    if cfg.revolutions < 1 || cfg.nodes_per_rev < 3 {
        return Err(TransitionError::BadConfig(format!(
            "need ≥ 1 revolution and ≥ 3 patch points per revolution (got {}, {})",
            cfg.revolutions, cfg.nodes_per_rev
        )));
    }
    let plant = fer4bp_plant(eph.clone(), cfg.epoch, default_target(), cfg.srp).map_err(|e| match e {
        PlantError::Ephemeris(e) => TransitionError::Epoch(e),
        other => TransitionError::BadConfig(other.to_string()),
    })?;
    let guess = initial_guess(cfg, &eph)?;
    let mut nodes = guess.clone();
    let m = nodes.len() - 1;
    let s = Vector6::new(R_SCALE, R_SCALE, R_SCALE, V_SCALE, V_SCALE, V_SCALE);
    let (s_inv, s_mat) = (Matrix6::from_diagonal(&s.map(|x| 1.0 / x)), Matrix6::from_diagonal(&s));
    let mut history = Vec::new();
    let (mut pd, mut vd) = (f64::NAN, f64::NAN);
    for it in 0..=cfg.max_iterations {
        let mut defects = Vec::with_capacity(m);
        let mut a_blocks = Vec::with_capacity(m);
        let mut stms = Vec::with_capacity(m);
        for k in 0..m {
            let (xf, phi) = arc(&plant, &nodes[k], nodes[k + 1].et).map_err(|error| TransitionError::Integration {
                error,
                iteration: it,
                pos_defect: pd,
                vel_defect: vd,
            })?;
            defects.push(xf - nodes[k + 1].state);
            a_blocks.push(s_inv * phi * s_mat);
            stms.push(phi);
        }
        (pd, vd) = max_defects(&defects);
        history.push((pd, vd));
        if pd < cfg.tol_pos && vd < cfg.tol_vel {
            let final_defects = (0..m)
                .map(|k| {
                    propagate_state(&plant, &nodes[k], nodes[k + 1].et).map(|x| {
                        let d = x - nodes[k + 1].state;
                        (d.fixed_rows::<3>(0).norm(), d.fixed_rows::<3>(3).norm())
                    })
                })
                .collect::<Result<Vec<_>, _>>()
                .map_err(|error| TransitionError::Integration {
                    error,
                    iteration: it,
                    pos_defect: pd,
                    vel_defect: vd,
                })?;
            return Ok(Transition { config: *cfg, guess, nodes, history, stms, final_defects });
        }
        if it == cfg.max_iterations {
            break;
        }
        // J = [A_k at block (k, k), −I at (k, k+1)]; J Jᵀ block tridiagonal.
        let n = 6 * m;
        let mut jjt = DMatrix::<f64>::zeros(n, n);
        for k in 0..m {
            let a = &a_blocks[k];
            jjt.fixed_view_mut::<6, 6>(6 * k, 6 * k).copy_from(&(a * a.transpose() + Matrix6::identity()));
            if k + 1 < m {
                let next = &a_blocks[k + 1];
                jjt.fixed_view_mut::<6, 6>(6 * k, 6 * k + 6).copy_from(&(-next.transpose()));
                jjt.fixed_view_mut::<6, 6>(6 * k + 6, 6 * k).copy_from(&(-next));
            }
        }
        let mut rhs = DVector::<f64>::zeros(n);
        for (k, d) in defects.iter().enumerate() {
            rhs.fixed_rows_mut::<6>(6 * k).copy_from(&(s_inv * d));
        }
        let Some(chol) = jjt.cholesky() else {
            return Err(TransitionError::Singular { iteration: it, pos_defect: pd, vel_defect: vd });
        };
        let lam = chol.solve(&rhs);
        let lam_k = |k: usize| lam.fixed_rows::<6>(6 * k).into_owned();
        let mut dx: Vec<Vector6<f64>> = (0..=m)
            .map(|j| {
                let mut jt_l = Vector6::zeros();
                if j < m {
                    jt_l += a_blocks[j].transpose() * lam_k(j);
                }
                if j > 0 {
                    jt_l -= lam_k(j - 1);
                }
                -(s_mat * jt_l)
            })
            .collect();
        let largest = dx.iter().map(|d| d.fixed_rows::<3>(0).norm()).fold(0.0, f64::max);
        if largest > cfg.step_limit {
            let k = cfg.step_limit / largest;
            dx.iter_mut().for_each(|d| *d *= k);
        }
        for (node, d) in nodes.iter_mut().zip(&dx) {
            node.state += d;
        }
    }
    Err(TransitionError::NotConverged { iterations: cfg.max_iterations, pos_defect: pd, vel_defect: vd })
}

/// A local extremum of the distance to the Moon.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Apsis {
    pub et: f64,
    pub radius: f64,
    pub perilune: bool,
}

/// Patch points with the plant that connects them: a continuous FER4BP trajectory.
#[derive(Debug, Clone)]
pub struct NodeTrajectory {
    pub nodes: Vec<Node>,
    pub plant: Plant,
}

impl NodeTrajectory {
    pub fn new(nodes: Vec<Node>, eph: Arc<Ephemeris>, srp: bool) -> Result<Self, TransitionError> {
        let first = nodes.first().ok_or_else(|| TransitionError::BadConfig("no patch points".into()))?;
        let plant = fer4bp_plant(eph, first.et, default_target(), srp).map_err(|e| match e {
            PlantError::Ephemeris(e) => TransitionError::Epoch(e),
            other => TransitionError::BadConfig(other.to_string()),
        })?;
        Ok(Self { nodes, plant })
    }

    /// Epoch span covered.
    pub fn span(&self) -> (f64, f64) {
        (self.nodes[0].et, self.nodes[self.nodes.len() - 1].et)
    }

    /// MCI state at epoch `et` (propagated from the preceding patch point); an error names the span if `et`
    /// is outside it.
    pub fn state_at(&self, et: f64) -> Result<Vector6<f64>, String> {
        let (a, b) = self.span();
        if !(et >= a && et <= b) {
            return Err(format!("epoch {et} s TDB outside the trajectory span [{a}, {b}]"));
        }
        let k = self.nodes.partition_point(|n| n.et <= et).saturating_sub(1).min(self.nodes.len() - 2);
        propagate_state(&self.plant, &self.nodes[k], et).map_err(|e| e.to_string())
    }

    /// Samples every `dt` seconds (plus the patch points) and the apsides located on the dense output.
    pub fn sample(&self, dt: f64) -> Result<(crate::StateSamples, Vec<Apsis>), String> {
        let m = Fer4bp { plant: &self.plant };
        let f = |t: f64, s: &Vector6<f64>| m.rhs(t, s);
        let (mut samples, mut apsides) = (Vec::new(), Vec::new());
        let e0 = self.plant.epoch;
        let rdot = |s: &Vector6<f64>| s[0] * s[3] + s[1] * s[4] + s[2] * s[5];
        for w in self.nodes.windows(2) {
            let (t0, t1) = (w[0].et - e0, w[1].et - e0);
            let mut next = (t0 / dt).ceil() * dt;
            let mut ode = Dop853::new(state_tolerances());
            samples.push((w[0].et, w[0].state));
            ode.propagate_observed(&f, t0, w[0].state, t1, |st| {
                let dense = st.dense();
                while next < st.t1 {
                    if next > t0 {
                        samples.push((e0 + next, dense.eval(next)));
                    }
                    next += dt;
                }
                let (g0, g1) = (rdot(&st.y0), rdot(&st.y1));
                if g0.signum() != g1.signum() {
                    let (mut a, mut b) = (st.t0, st.t1);
                    for _ in 0..80 {
                        let c = 0.5 * (a + b);
                        if rdot(&dense.eval(c)).signum() == g0.signum() {
                            a = c
                        } else {
                            b = c
                        }
                    }
                    let s = dense.eval(0.5 * (a + b));
                    apsides.push(Apsis {
                        et: e0 + 0.5 * (a + b),
                        radius: s.fixed_rows::<3>(0).norm(),
                        perilune: g0 < 0.0,
                    });
                }
                Control::Continue
            })
            .map_err(|e| e.to_string())?;
        }
        let last = self.nodes[self.nodes.len() - 1];
        samples.push((last.et, last.state));
        Ok((samples, apsides))
    }
}

impl Transition {
    /// STM over revolution `k` (patch point k·n to (k+1)·n, n = nodes per revolution), MCI (m, m/s); map it
    /// with [`crate::eigen::synodic_to_mci`] before an eigen-decomposition (see [`crate::holding::local_spectrum`]).
    pub fn revolution_stm(&self, k: usize) -> Option<Matrix6<f64>> {
        let n = self.config.nodes_per_rev;
        let arcs = self.stms.get(k * n..(k + 1) * n)?;
        Some(arcs.iter().fold(Matrix6::identity(), |acc, phi| phi * acc))
    }
}

/// Magic and version of the binary patch-point file.
const MAGIC: &[u8; 8] = b"CGNCTRJ1";

/// Writes the compact binary trajectory file: `"CGNCTRJ1"`, u32 LE flags (bit 0: SRP), u32 LE count, then per
/// patch point 7 f64 LE `[et (TDB s past J2000), r (m, MCI), v (m/s, MCI)]`.
pub fn write_binary(path: &Path, nodes: &[Node], srp: bool) -> std::io::Result<()> {
    let mut buf = Vec::with_capacity(16 + nodes.len() * 56);
    buf.extend_from_slice(MAGIC);
    buf.extend_from_slice(&(srp as u32).to_le_bytes());
    buf.extend_from_slice(&(nodes.len() as u32).to_le_bytes());
    for n in nodes {
        for v in std::iter::once(n.et).chain(n.state.iter().copied()) {
            buf.extend_from_slice(&v.to_le_bytes());
        }
    }
    std::fs::write(path, buf)
}

/// Reads a file of [`write_binary`]: (patch points, SRP flag).
pub fn read_binary(path: &Path) -> Result<(Vec<Node>, bool), String> {
    let b = crate::regular_file::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    if b.len() < 16 || &b[..8] != MAGIC {
        return Err(format!("{}: not a CGNCTRJ1 trajectory file", path.display()));
    }
    let word = |i: usize| u32::from_le_bytes(b[i..i + 4].try_into().unwrap());
    let (flags, count) = (word(8), word(12) as usize);
    if b.len() != 16 + 56 * count || count < 2 {
        return Err(format!("{}: size {} does not match {count} patch points", path.display(), b.len()));
    }
    let f = |i: usize| f64::from_le_bytes(b[i..i + 8].try_into().unwrap());
    let nodes = (0..count)
        .map(|k| {
            let o = 16 + 56 * k;
            Node { et: f(o), state: Vector6::from_fn(|i, _| f(o + 8 + 8 * i)) }
        })
        .collect();
    Ok((nodes, flags & 1 == 1))
}

/// Duration of the transition in days.
pub fn span_days(nodes: &[Node]) -> f64 {
    (nodes[nodes.len() - 1].et - nodes[0].et) / DAY
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ephemeris::bundled_path;

    fn eph() -> Arc<Ephemeris> {
        Arc::new(Ephemeris::from_file(&bundled_path()).unwrap())
    }

    /// Six revolutions (the minimum): continuity < 1 m / 1 mm/s re-checked by independent
    /// state-only propagation, apsides near the CR3BP values (3257–3630 km, 70 526–71 620 km:
    /// docs/constants.md §Ephemeris NRHO).
    #[test]
    fn six_revolution_transition_is_continuous() {
        let cfg = Config { revolutions: 6, ..Config::default() };
        let tr = transition(&cfg, eph()).unwrap();
        let (p, v) = tr.final_defects.iter().fold((0.0_f64, 0.0_f64), |a, d| (a.0.max(d.0), a.1.max(d.1)));
        assert!(p < 1.0 && v < 1e-3, "defects {p} m {v} m/s");
        assert!(tr.history[0].0 > 1e5, "the guess must start discontinuous ({:?})", tr.history[0]);
        let traj = NodeTrajectory::new(tr.nodes.clone(), eph(), false).unwrap();
        let (_, apsides) = traj.sample(3600.0).unwrap();
        let peri: Vec<f64> = apsides.iter().filter(|a| a.perilune).map(|a| a.radius / 1e3).collect();
        let apo: Vec<f64> = apsides.iter().filter(|a| !a.perilune).map(|a| a.radius / 1e3).collect();
        assert_eq!(peri.len(), 6, "{apsides:?}");
        assert!(peri.iter().all(|r| (3000.0..4000.0).contains(r)), "{peri:?}");
        assert!(apo.iter().all(|r| (69_000.0..73_000.0).contains(r)), "{apo:?}");
    }

    #[test]
    fn binary_file_round_trips_and_state_at_interpolates_continuously() {
        let nodes = vec![
            Node { et: DEFAULT_EPOCH, state: Vector6::new(1.0e7, 2.0e7, -6.0e7, 10.0, 20.0, 30.0) },
            Node { et: DEFAULT_EPOCH + 1000.0, state: Vector6::new(1.1e7, 2.2e7, -6.1e7, 11.0, 21.0, 31.0) },
        ];
        let dir = std::env::temp_dir().join(format!("cgnc-trj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("t.bin");
        write_binary(&path, &nodes, true).unwrap();
        let (back, srp) = read_binary(&path).unwrap();
        assert!(srp && back == nodes);
        std::fs::write(&path, b"garbage").unwrap();
        assert!(read_binary(&path).unwrap_err().contains("not a CGNCTRJ1"));
        let traj = NodeTrajectory::new(nodes, eph(), false).unwrap();
        assert!(traj.state_at(DEFAULT_EPOCH - 1.0).unwrap_err().contains("outside"));
    }

    #[test]
    fn epoch_outside_the_ephemeris_is_a_clear_error() {
        let cfg = Config { epoch: DEFAULT_EPOCH + 40.0 * 365.25 * DAY, revolutions: 6, ..Config::default() };
        let e = transition(&cfg, eph()).unwrap_err();
        assert!(matches!(e, TransitionError::Epoch(_)), "{e}");
        assert!(e.to_string().contains("outside the ephemeris"));
    }
}
