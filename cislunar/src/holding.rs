//! Holding points of the rendezvous (paper §5.1): HP0 at 10 000 km and HP1 at 100 km on the centre direction,
//! HP2 at 1 km on the unstable direction on the side that drifts away; keep-out sphere (KOS) 1 km, approach
//! sphere (FAS) 200 m.
//!
//! The directions come from the eigen-structure of the one-revolution STM of the FER4BP target started at the
//! placement epoch (the quasi-periodic construction of [`crate::eigen`]): Φ(t_p + T, t_p) with T the CR3BP
//! period, expressed in the instantaneous Earth–Moon synodic frame ([`crate::eigen::synodic_to_mci`]); the
//! eigenvectors are mapped back to MCI at t_p. A holding state is the eigenvector scaled so that its position part has the holding distance.
//! Centre direction: the centre eigenspace is a plane of states; the holding state is the one in that plane
//! whose position part has the largest −V-bar component (the chaser holds behind the target and approaches from −V-bar,
//! paper §5.1.2, Fig. 9), see [`centre_towards`].

use crate::eigen::{synodic_to_mci, Spectrum};
use crate::frames::synodic_axes;
use crate::frames::Lvlh;
use crate::integrate::Dop853;
use crate::targeting::{self, Relative};
use crate::transition::NodeTrajectory;
use crate::variational::{self, Augmented, Fer4bp};
use nalgebra::{Matrix6, Vector3, Vector6};

/// Keep-out sphere radius, m (paper §5.1.2).
pub const KOS: f64 = 1_000.0;
/// Final approach sphere radius, m (paper §5.1.3).
pub const FAS: f64 = 200.0;

/// Eigen-direction a holding point sits on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum Direction {
    Centre,
    Unstable,
}

/// A holding point: relative state (MCI, m and m/s) at epoch `et`.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct HoldingPoint {
    pub et: f64,
    pub direction: Direction,
    pub distance: f64,
    pub rel: [f64; 6],
}

impl HoldingPoint {
    pub fn rel(&self) -> Vector6<f64> {
        Vector6::from(self.rel)
    }
}

/// Why a holding point could not be placed.
#[derive(Debug, Clone, PartialEq)]
pub enum HoldingError {
    InsideKos { distance: f64, kos: f64 },
    Trajectory(String),
    Eigen(String),
}

impl std::fmt::Display for HoldingError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::InsideKos { distance, kos } => {
                write!(f, "holding point at {distance} m is inside the {kos} m keep-out sphere")
            }
            Self::Trajectory(s) => write!(f, "holding point: target trajectory: {s}"),
            Self::Eigen(s) => write!(f, "holding point: eigen-structure: {s}"),
        }
    }
}

impl std::error::Error for HoldingError {}

/// Eigen-structure of the target's one-revolution STM at one epoch.
#[derive(Debug, Clone)]
pub struct LocalSpectrum {
    pub et: f64,
    pub target: Vector6<f64>,
    pub spectrum: Spectrum,
    /// Target's LVLH at `et`.
    pub lvlh: Lvlh,
}

/// One-revolution STM of the FER4BP target at `et` (revolution length `period` s) and its eigen-structure.
pub fn local_spectrum(traj: &NodeTrajectory, et: f64, period: f64) -> Result<LocalSpectrum, HoldingError> {
    let target = traj.state_at(et).map_err(HoldingError::Trajectory)?;
    let p = &traj.plant;
    let m = Fer4bp { plant: p };
    let f = |t: f64, y: &Augmented| m.rhs_stm(t, y);
    let tol = variational::tolerances::<42>(1e-12, [1e-4, 1e-9], 1e30);
    let (y, _) = Dop853::new(tol)
        .propagate(&f, et - p.epoch, variational::pack(&target, &Matrix6::identity()), et - p.epoch + period)
        .map_err(|e| HoldingError::Trajectory(e.to_string()))?;
    let (_, phi) = variational::unpack(&y);
    let axes = |t: f64| {
        p.ephemeris
            .states_from_moon(p.epoch + t)
            .map(|b| synodic_to_mci(&synodic_axes(&b.earth_r, &b.earth_v)))
            .map_err(|e| HoldingError::Trajectory(e.to_string()))
    };
    let (d0, d1) = (axes(et - p.epoch)?, axes(et - p.epoch + period)?);
    let d1_inv = d1.try_inverse().ok_or_else(|| HoldingError::Eigen("singular synodic map".into()))?;
    let mut spectrum = Spectrum::new(&(d1_inv * phi * d0)).map_err(|e| HoldingError::Eigen(e.to_string()))?;
    for v in [&mut spectrum.unstable, &mut spectrum.stable, &mut spectrum.centre_re, &mut spectrum.centre_im] {
        *v = d0 * *v;
    }
    let r = target.fixed_rows::<3>(0).into_owned();
    let a = p.acceleration(&r, &p.target, &p.bodies(et - p.epoch));
    let lvlh = Lvlh::new(&r, &target.fixed_rows::<3>(3).into_owned(), &a);
    Ok(LocalSpectrum { et, target, spectrum, lvlh })
}

/// The directions of `ls` carried by the STM to epoch `et` (`v(t) = Φ(t, t_ls) v(t_ls)`, paper §2.3): at
/// epochs where the one-revolution STM has lost its centre pair (the ephemeris orbit is only quasi-periodic)
/// the directions of a nearby apolune are carried instead of recomputed.
pub fn carry(traj: &NodeTrajectory, ls: &LocalSpectrum, et: f64) -> Result<LocalSpectrum, HoldingError> {
    let p = &traj.plant;
    let m = Fer4bp { plant: p };
    let f = |t: f64, y: &Augmented| m.rhs_stm(t, y);
    let tol = variational::tolerances::<42>(1e-12, [1e-4, 1e-9], 1e30);
    let (y, _) = Dop853::new(tol)
        .propagate(&f, ls.et - p.epoch, variational::pack(&ls.target, &Matrix6::identity()), et - p.epoch)
        .map_err(|e| HoldingError::Trajectory(e.to_string()))?;
    let (target, phi) = variational::unpack(&y);
    let mut spectrum = ls.spectrum.clone();
    for v in [&mut spectrum.unstable, &mut spectrum.stable, &mut spectrum.centre_re, &mut spectrum.centre_im] {
        *v = phi * *v;
    }
    let r = target.fixed_rows::<3>(0).into_owned();
    let a = p.acceleration(&r, &p.target, &p.bodies(et - p.epoch));
    Ok(LocalSpectrum { et, target, spectrum, lvlh: Lvlh::new(&r, &target.fixed_rows::<3>(3).into_owned(), &a) })
}

/// Places a holding point at `distance` (m) on `direction` with the sign `side` (±1; for the centre direction
/// `side` = +1 means −V-bar). Holding points inside the KOS are refused.
pub fn place(ls: &LocalSpectrum, direction: Direction, distance: f64, side: f64) -> Result<HoldingPoint, HoldingError> {
    if !(distance >= KOS) {
        return Err(HoldingError::InsideKos { distance, kos: KOS });
    }
    let vbar: Vector3<f64> = ls.lvlh.c.row(0).transpose();
    let v = match direction {
        Direction::Centre => centre_towards(&ls.spectrum.centre_re, &ls.spectrum.centre_im, &(-vbar)),
        Direction::Unstable => ls.spectrum.unstable,
    };
    let rel = v * (side.signum() * distance / v.fixed_rows::<3>(0).norm());
    Ok(HoldingPoint { et: ls.et, direction, distance, rel: rel.into() })
}

/// The state `cos φ re + sin φ im` of the (two-dimensional, real) centre eigenspace whose position part has the
/// largest component along `aim`: the centre direction is a plane of states (the pair e^{±iθ} rotates inside it
/// each revolution), so a holding point on it still has one free phase. The paper puts HP0/HP1 behind the target
/// and approaches from −V-bar (§5.1.2, Fig. 9), so `aim` = −V-bar. Maximising the component (not the direction
/// cosine) keeps away from phases where the position part is small, whose velocity would be large once scaled
/// to the holding distance. Closed form: `φ = atan2(aim · p_im, aim · p_re)`.
pub fn centre_towards(re: &Vector6<f64>, im: &Vector6<f64>, aim: &Vector3<f64>) -> Vector6<f64> {
    let phi = aim.dot(&im.fixed_rows::<3>(0)).atan2(aim.dot(&re.fixed_rows::<3>(0)));
    re * phi.cos() + im * phi.sin()
}

/// A holding point at `distance` on the centre direction at the phase of the centre plane whose natural relative
/// velocity is most nearly along its position (smallest transverse speed per unit distance, 3600 phases): the
/// chaser's natural motion there only opens or closes the range. `side` = +1 takes the sign whose position has a
/// non-negative −V-bar component. Used for HP0 of the far-range transfer (the paper leaves the phase free: "the
/// center eigenvector denotes infinite locations on the center manifold", §5.1.1).
pub fn place_centre_radial(ls: &LocalSpectrum, distance: f64, side: f64) -> Result<HoldingPoint, HoldingError> {
    if !(distance >= KOS) {
        return Err(HoldingError::InsideKos { distance, kos: KOS });
    }
    let (re, im) = (&ls.spectrum.centre_re, &ls.spectrum.centre_im);
    let transverse = |c: &Vector6<f64>| {
        let (x, v) = (c.fixed_rows::<3>(0).into_owned(), c.fixed_rows::<3>(3).into_owned());
        (v - x * (v.dot(&x) / x.norm_squared())).norm() / x.norm()
    };
    let at = |k: usize| {
        let p = k as f64 * std::f64::consts::PI / 3600.0;
        re * p.cos() + im * p.sin()
    };
    let v = (0..3600).map(at).min_by(|a, b| transverse(a).total_cmp(&transverse(b))).expect("3600 phases");
    let vbar: Vector3<f64> = ls.lvlh.c.row(0).transpose();
    let sign = if -vbar.dot(&v.fixed_rows::<3>(0)) >= 0.0 { 1.0 } else { -1.0 };
    let rel = v * (sign * side.signum() * distance / v.fixed_rows::<3>(0).norm());
    Ok(HoldingPoint { et: ls.et, direction: Direction::Centre, distance, rel: rel.into() })
}

/// Minimum and final distance (m) of a chaser left at `rel` at FMU time `t0` next to the target `target0`,
/// over `span` seconds, sampled every `dt`.
pub fn drift(
    m: &Relative,
    t0: f64,
    target0: &Vector6<f64>,
    rel: &Vector6<f64>,
    span: f64,
    dt: f64,
) -> Result<(f64, f64, crate::StateSamples), String> {
    let mut y = targeting::pack(target0, rel);
    let mut t = t0;
    let mut min = rel.fixed_rows::<3>(0).norm();
    let mut path = vec![(t0, *rel)];
    while t < t0 + span {
        let t1 = (t + dt).min(t0 + span);
        y = targeting::propagate(m, t, &y, t1).map_err(|e| e.to_string())?;
        t = t1;
        let x = y.fixed_rows::<6>(6).into_owned();
        min = min.min(x.fixed_rows::<3>(0).norm());
        path.push((t, x));
    }
    let fin = y.fixed_rows::<3>(6).norm();
    Ok((min, fin, path))
}

/// HP2: 1 km (or `distance`) on the unstable direction, on the side whose free drift over `period` s keeps the
/// larger minimum distance (the side that drifts away). Returns the point and (min, final) distances of the
/// chosen side.
pub fn place_unstable_drifting_away(
    ls: &LocalSpectrum,
    m: &Relative,
    distance: f64,
    period: f64,
) -> Result<(HoldingPoint, f64, f64), HoldingError> {
    let t0 = ls.et - m.target.epoch;
    let mut best: Option<(HoldingPoint, f64, f64)> = None;
    for side in [1.0, -1.0] {
        let hp = place(ls, Direction::Unstable, distance, side)?;
        let (min, fin, _) = drift(m, t0, &ls.target, &hp.rel(), period, 3600.0).map_err(HoldingError::Trajectory)?;
        if best.as_ref().is_none_or(|b| min > b.1 + 1.0 || ((min - b.1).abs() <= 1.0 && fin > b.2)) {
            best = Some((hp, min, fin));
        }
    }
    Ok(best.expect("two sides tried"))
}

/// The apolune epoch nearest to `et` on the trajectory.
pub fn nearest_apolune(traj: &NodeTrajectory, et: f64) -> Result<f64, HoldingError> {
    let (_, aps) = traj.sample(86_400.0).map_err(HoldingError::Trajectory)?;
    aps.iter()
        .filter(|a| !a.perilune)
        .min_by(|a, b| (a.et - et).abs().total_cmp(&(b.et - et).abs()))
        .map(|a| a.et)
        .ok_or_else(|| HoldingError::Trajectory("no apolune on the trajectory".into()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ephemeris::{bundled_path, Ephemeris};
    use crate::transition::{default_chaser, fer4bp_plant, transition, Config};
    use std::sync::Arc;

    #[test]
    fn holding_points_sit_on_their_directions_and_the_kos_is_enforced() {
        let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        let tr = transition(&Config { revolutions: 6, ..Config::default() }, eph.clone()).unwrap();
        let traj = NodeTrajectory::new(tr.nodes.clone(), eph.clone(), false).unwrap();
        let period = tr.config.orbit.period * crate::cr3bp::TU;
        let apo = nearest_apolune(&traj, traj.span().0 + 2.0 * period).unwrap();
        let ls = local_spectrum(&traj, apo, period).unwrap();
        // The ephemeris one-revolution spectrum stays close to the CR3BP one (λ_u = −2.19, docs/constants.md §NRHO).
        assert!(
            (ls.spectrum.lambda_u + 2.19).abs() < 0.6,
            "λ_u = {} {:?}",
            ls.spectrum.lambda_u,
            ls.spectrum.eigenvalues
        );
        // Exact beside it: the FER4BP flow is Hamiltonian (gravity only, inertial axes), so its one-revolution STM is
        // symplectic, Φ̃ᵀ J Φ̃ = J, in the conjugate scaling x̃ = (r, TU v) (any common scale of r and TU v keeps
        // J up to a factor). Re-propagated here as local_spectrum does; a gravity-gradient Jacobian that is not
        // symmetric, or a wrong Φ block, breaks it at O(1).
        let p = &traj.plant;
        let fm = Fer4bp { plant: p };
        let tol = variational::tolerances::<42>(1e-12, [1e-4, 1e-9], 1e30);
        let (y, _) = Dop853::new(tol)
            .propagate(
                &|t: f64, y: &Augmented| fm.rhs_stm(t, y),
                apo - p.epoch,
                variational::pack(&ls.target, &Matrix6::identity()),
                apo - p.epoch + period,
            )
            .unwrap();
        let (_, phi) = variational::unpack(&y);
        let d =
            Matrix6::from_diagonal(&Vector6::new(1.0, 1.0, 1.0, crate::cr3bp::TU, crate::cr3bp::TU, crate::cr3bp::TU));
        let phit = d * phi * d.try_inverse().unwrap();
        let mut j = Matrix6::zeros();
        j.fixed_view_mut::<3, 3>(0, 3).copy_from(&nalgebra::Matrix3::identity());
        j.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-nalgebra::Matrix3::identity()));
        let sym = (phit.transpose() * j * phit - j).amax() / phit.amax().powi(2);
        eprintln!("symplectic defect {sym:e}, |Φ̃| {:e}, det Φ − 1 = {:e}", phit.amax(), phi.determinant() - 1.0);
        assert!(sym < 1e-8, "one-revolution STM not symplectic: {sym:e}");
        assert!((phi.determinant() - 1.0).abs() < 1e-7, "det Φ = {}", phi.determinant());
        let hp1 = place(&ls, Direction::Centre, 100e3, 1.0).unwrap();
        let x = hp1.rel();
        assert!((x.fixed_rows::<3>(0).norm() - 100e3).abs() < 1e-6);
        let vbar: Vector3<f64> = ls.lvlh.c.row(0).transpose();
        assert!(vbar.dot(&x.fixed_rows::<3>(0)) <= 0.0, "HP1 on −V-bar side");
        // No other state of the centre plane (same ND norm basis) has a larger −V-bar position component
        // (brute force over 10 000 phases).
        let along = |v: &Vector6<f64>| -vbar.dot(&v.fixed_rows::<3>(0));
        let at = |p: f64| ls.spectrum.centre_re * p.cos() + ls.spectrum.centre_im * p.sin();
        let best = (0..10_000).map(|k| along(&at(k as f64 * std::f64::consts::TAU / 1e4))).fold(f64::MIN, f64::max);
        let chosen = centre_towards(&ls.spectrum.centre_re, &ls.spectrum.centre_im, &(-vbar));
        assert!(along(&chosen) >= best * (1.0 - 1e-9), "{} < {best}", along(&chosen));
        assert!((x.fixed_rows::<3>(0).normalize() - chosen.fixed_rows::<3>(0).normalize()).norm() < 1e-12);
        let err = place(&ls, Direction::Unstable, 500.0, 1.0).unwrap_err();
        assert!(err.to_string().contains("inside the 1000 m keep-out sphere"), "{err}");
        // Linear growth of the unstable direction: after one revolution the offset is ≈ |λ_u| times larger.
        let pc = fer4bp_plant(eph, traj.plant.epoch, default_chaser(), false).unwrap();
        let m = Relative { target: &traj.plant, chaser: &pc };
        let (hp2, min, fin) = place_unstable_drifting_away(&ls, &m, KOS, period).unwrap();
        assert!(min >= KOS * 0.999, "min distance {min}");
        let growth = fin / hp2.distance;
        assert!(
            (growth - ls.spectrum.lambda_u.abs()).abs() < 0.2 * ls.spectrum.lambda_u.abs(),
            "growth {growth} vs λ_u {}",
            ls.spectrum.lambda_u
        );
    }
}
