//! The filter's measurement models: two-way ground range and range rate of one spacecraft from a DSN station
//! ([`cislunar::tracking::two_way`]) and the chaser–target cross-link ([`cislunar::tracking::crosslink`]), the
//! same models as the GroundStations FMU, evaluated on the estimate at the measurement's time tag, with their
//! partials mapped into the 12-state.

use crate::filter::{Estimate, Linearized, Scalar};
use crate::{CRAFT, SLOTS};
use cislunar::ephemeris::Ephemeris;
use cislunar::tracking::{crosslink, two_way, Station};
use cislunar_fmu_params::stations::NoiseSigmas;
use nalgebra::{Matrix3, Matrix6, SVector, Vector3};
use std::sync::Arc;

/// Source of a measurement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Two-way ground tracking of spacecraft `craft` (0 target, 1 chaser).
    Ground { craft: usize },
    /// Chaser–target cross-link.
    Crosslink,
}

/// One sample of an input slot: range and range rate with their time tag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement {
    pub kind: Kind,
    /// Input slot index (target slots, chaser slots, cross-link).
    pub slot: usize,
    /// Reception time, FMU time (s).
    pub tag: f64,
    /// Station id (ground tracking).
    pub station: i32,
    pub range: f64,
    pub rate: f64,
}

impl Measurement {
    /// The input names of the slot, the station and the time tag, for log messages.
    /// The chaser is measured: its ground tracking or the cross-link.
    pub fn involves_chaser(&self) -> bool {
        !matches!(self.kind, Kind::Ground { craft: 0 })
    }

    pub fn describe(&self) -> String {
        match self.kind {
            Kind::Ground { craft } => format!(
                "{}.meas[{}] (station {}, t = {} s)",
                CRAFT[craft],
                self.slot % SLOTS + 1,
                self.station,
                self.tag
            ),
            Kind::Crosslink => format!("xlink (t = {} s)", self.tag),
        }
    }
}

/// Why a measurement cannot be modelled.
#[derive(Debug, Clone, PartialEq)]
pub enum MeasureError {
    /// No station of this id in the filter's station list.
    UnknownStation(i32),
    /// The tracking model failed (ephemeris, Earth orientation).
    Tracking(String),
}

impl std::fmt::Display for MeasureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::UnknownStation(id) => write!(f, "station id {id} is not in the filter's station list"),
            Self::Tracking(e) => write!(f, "measurement model: {e}"),
        }
    }
}

impl std::error::Error for MeasureError {}

/// The measurement models of the filter.
#[derive(Clone)]
pub struct Models {
    pub ephemeris: Arc<Ephemeris>,
    /// TDB seconds past J2000 at FMU time 0.
    pub epoch: f64,
    pub stations: Vec<Station>,
    pub sigmas: NoiseSigmas,
}

/// A 12-row gradient from the 6 partials `d` of a spacecraft's (r, v), added with `sign` at each block offset.
fn gradient(blocks: &[(usize, f64)], d: &[f64; 6]) -> SVector<f64, 12> {
    let mut h = SVector::<f64, 12>::zeros();
    for (i, sign) in blocks {
        for k in 0..6 {
            h[i + k] += sign * d[k];
        }
    }
    h
}

/// Hessian of the cross-link range (`which` = 0) or range rate (1) w.r.t. the relative state (x, ẋ), ρ = |x| > 0:
/// ∇²ρ = [(I − x̂x̂ᵀ)/ρ, 0; 0, 0]; with ρ̇ = x̂·ẋ and g = ∇ₓρ̇ = (ẋ − ρ̇ x̂)/ρ,
/// ∇²ρ̇ = [−(x̂gᵀ + g x̂ᵀ)/ρ − ρ̇ (I − x̂x̂ᵀ)/ρ², (I − x̂x̂ᵀ)/ρ; (I − x̂x̂ᵀ)/ρ, 0].
fn hessian(x: &Vector3<f64>, xdot: &Vector3<f64>, which: usize) -> Matrix6<f64> {
    let rho = x.norm();
    let u = x / rho;
    let across = (Matrix3::identity() - u * u.transpose()) / rho;
    let mut h = Matrix6::zeros();
    if which == 0 {
        h.fixed_view_mut::<3, 3>(0, 0).copy_from(&across);
        return h;
    }
    let rate = u.dot(xdot);
    let g = (xdot - u * rate) / rho;
    h.fixed_view_mut::<3, 3>(0, 0).copy_from(&(-(u * g.transpose() + g * u.transpose()) / rho - across * (rate / rho)));
    h.fixed_view_mut::<3, 3>(0, 3).copy_from(&across);
    h.fixed_view_mut::<3, 3>(3, 0).copy_from(&across);
    h
}

/// Names of the two components of a sample, in [`Models::linearize`] order.
pub const COMPONENTS: [&str; 2] = ["range", "rate"];

impl Models {
    /// Component `which` (0 range, 1 range rate) of `m` as a scalar measurement with its noise variance.
    pub fn scalar(&self, m: &Measurement, which: usize) -> Scalar {
        let s = match m.kind {
            Kind::Ground { .. } => [self.sigmas.range, self.sigmas.rate],
            Kind::Crosslink => [self.sigmas.xlink_range, self.sigmas.xlink_rate],
        };
        Scalar { z: [m.range, m.rate][which], r: s[which] * s[which] }
    }

    /// Component `which` of the model of `m` about the estimate `e` (spacecraft states at `m.tag`). The
    /// cross-link range and range rate carry their second-order terms: with the Hessian [`hessian`] over the
    /// relative state and its covariance P_rel, mean `½ tr(∇² P_rel)` and variance `½ tr((∇² P_rel)²)`. At 1 km
    /// with 100 m of position uncertainty across the line of sight the range's are ~10 m, twenty times its noise.
    /// The ground measurements (4e8 m) are treated as linear.
    pub fn linearize(&self, m: &Measurement, which: usize, e: &Estimate) -> Result<Linearized, MeasureError> {
        let (mut curvature_mean, mut curvature_var) = (0.0, 0.0);
        let ((range, d_range), (rate, d_rate), blocks) = match m.kind {
            Kind::Ground { craft } => {
                let station =
                    self.stations.iter().find(|s| s.id == m.station).ok_or(MeasureError::UnknownStation(m.station))?;
                let (r, v) = e.craft(craft);
                let tw = two_way(&self.ephemeris, &station.site.itrs(), self.epoch + m.tag, &r, &v)
                    .map_err(|err| MeasureError::Tracking(err.to_string()))?;
                ((tw.range, tw.d_range), (tw.rate, tw.d_rate), vec![(6 * craft, 1.0)])
            }
            Kind::Crosslink => {
                let (dr, dv): (Vector3<f64>, Vector3<f64>) = e.relative();
                let c = crosslink(&dr, &dv);
                if c.range > 0.0 {
                    let a = hessian(&dr, &dv, which) * e.relative_covariance();
                    curvature_mean = 0.5 * a.trace();
                    curvature_var = 0.5 * (a * a).trace();
                }
                ((c.range, c.d_range), (c.rate, c.d_rate), vec![(6, 1.0), (0, -1.0)])
            }
        };
        let (predicted, d) = if which == 0 { (range, d_range) } else { (rate, d_rate) };
        Ok(Linearized { predicted, h: gradient(&blocks, &d), curvature_mean, curvature_var })
    }
}
