//! The variables of the safety monitor ([`cislunar_rendezvous::monitor`]; readme §Safety monitor): the
//! `monitor.*` parameters, the navigation-health inputs it checks (VisionNavigation's marker counts, NIS and
//! update time; RadiometricNavigation's 1σ, NIS and rejected measurements; AttitudeSensors' accelerometer
//! sample) and the `monitor.*` outputs.

use cislunar_fmu_params::imu::ImuVars;
use cislunar_rendezvous::guidance::Guidance;
use cislunar_rendezvous::monitor::{
    Check, ImuSample, MonitorConfig, RadioHealth, VisionHealth, COUNT_NAMES, REAL_NAMES,
};
use cislunar_rendezvous::recovery::Sigma;
use fmi2::{Bool, FmuError, Int, Real, TableBuilder, Values};
use nalgebra::UnitQuaternion;

/// Value references of the monitor variables.
#[derive(Debug, Clone)]
pub struct Vars {
    /// The real settings, in the order of [`REAL_NAMES`].
    reals: [Real; 10],
    /// The count settings, in the order of [`COUNT_NAMES`].
    counts: [Int; 3],
    /// `vis.markers_used`, `vis.markers_gated`, `vis.nis_dof`.
    vis_counts: [Int; 3],
    /// `vis.nis`, `vis.update_t`.
    vis_reals: [Real; 2],
    /// `rad.sigma_x`, `rad.sigma_xdot`.
    rad_sigma: [[Real; 3]; 2],
    /// `rad.nis`; `rad.nis_dof`, `rad.meas_rejected`.
    rad_nis: Real,
    rad_counts: [Int; 2],
    /// `imu.f`, `imu.t`, `imu.dt`.
    imu: ImuVars,
    armed: Bool,
    trips: Int,
    check: Int,
}

/// Descriptions of the real settings, in the order of [`REAL_NAMES`].
const REAL_DESCRIPTIONS: [&str; 10] = [
    "the safety monitor is armed when the estimated range |x| is below this (paper 5.1.2: the 1 km KOS; 0: never)",
    "look-ahead of the predicted check: the estimated velocity held this long must not enter the FAS faster than \
     cam.factor * v_max",
    "vision estimate untrusted when no marker was used (all gated, or none valid) for longer than this",
    "an update counts as inconsistent when the vision NIS per degree of freedom exceeds this (a radiometric step: \
     when its NIS per degree of freedom exceeds this or a measurement was rejected)",
    "sigma multiple of the covariance and the consistency checks",
    "covariance check: monitor.sigmas times the position 1-sigma must stay within this fraction of the estimated \
     range (or the corridor radius, whichever is larger)",
    "consistency check: floor added to monitor.sigmas times the position 1-sigma on the one-step change of the \
     estimate against its propagation with the commanded u.a",
    "consistency check: the same floor on the velocity change",
    "thrust check: the accelerometer's measured minus the commanded acceleration, mean over monitor.thrust_count \
     steps, must stay within this of its baseline (the mean over the earlier armed steps)",
    "thrust check: applies once its baseline covers at least this long",
];

/// Names of the navigation-health inputs, in the order of the fields of [`Vars`].
const VIS_COUNT_NAMES: [&str; 3] = ["vis.markers_used", "vis.markers_gated", "vis.nis_dof"];
const REAL_INPUT_NAMES: [&str; 2] = ["vis.nis", "vis.update_t"];
const RAD_SIGMA_NAMES: [&str; 2] = ["rad.sigma_x", "rad.sigma_xdot"];
const RAD_NIS_NAME: &str = "rad.nis";
const RAD_COUNT_NAMES: [&str; 2] = ["rad.nis_dof", "rad.meas_rejected"];

impl Vars {
    pub fn declare(t: &mut TableBuilder) -> Self {
        let d = MonitorConfig::default();
        let units = REAL_NAMES.map(|(_, u)| if u.is_empty() { None } else { Some(u) });
        let reals =
            std::array::from_fn(|k| t.param_real(REAL_NAMES[k].0, d.reals()[k], units[k], REAL_DESCRIPTIONS[k]));
        let nis_count = t.param_integer(
            "monitor.nis_count",
            d.nis_count as i32,
            "consecutive inconsistent vision updates (NIS per dof over monitor.nis_max) that make the estimate untrusted",
        );
        let rad_count = t.param_integer(
            "monitor.rad_count",
            d.rad_count as i32,
            "consecutive radiometric steps with measurements, each with one rejected or NIS per dof over \
             monitor.nis_max, that make the radiometric estimate untrusted",
        );
        let thrust_count = t.param_integer(
            "monitor.thrust_count",
            d.thrust_count as i32,
            "usable steps (the accelerometer interval is the step, no impulse in it) averaged by the thrust check",
        );
        let counts = [nis_count, rad_count, thrust_count];
        for c in counts {
            t.with_min(c, 1.0);
        }
        let vis_counts = [
            t.input_integer(
                VIS_COUNT_NAMES[0],
                0,
                "markers used in the last vision update (VisionNavigation markers.used)",
            ),
            t.input_integer(
                VIS_COUNT_NAMES[1],
                0,
                "markers rejected by the chi-square gate in the last vision update (VisionNavigation markers.gated)",
            ),
            t.input_integer(VIS_COUNT_NAMES[2], 0, "degrees of freedom of vis.nis (VisionNavigation nis.dof)"),
        ];
        let vis_reals = [
            t.input_real(REAL_INPUT_NAMES[0], 0.0, None, "NIS of the last vision update (VisionNavigation nis)"),
            t.input_real(
                REAL_INPUT_NAMES[1],
                -1.0,
                Some("s"),
                "time of the last vision filter step with a measurement (VisionNavigation update.t; -1 before the first)",
            ),
        ];
        let rad_sigma = [
            t.input_reals(
                RAD_SIGMA_NAMES[0],
                [0.0; 3],
                Some("m"),
                "1-sigma of the radiometric estimate of x per MCI axis (RadiometricNavigation sigma.x; 0 = exact)",
            ),
            t.input_reals(
                RAD_SIGMA_NAMES[1],
                [0.0; 3],
                Some("m/s"),
                "1-sigma of the radiometric estimate of xdot (RadiometricNavigation sigma.xdot; 0 = exact)",
            ),
        ];
        let rad_nis = t.input_real(
            RAD_NIS_NAME,
            0.0,
            None,
            "NIS of the radiometric measurements used in the last step (RadiometricNavigation nis)",
        );
        let rad_counts = [
            t.input_integer(RAD_COUNT_NAMES[0], 0, "degrees of freedom of rad.nis (RadiometricNavigation nis.dof)"),
            t.input_integer(
                RAD_COUNT_NAMES[1],
                0,
                "radiometric measurements rejected in the last step (RadiometricNavigation meas.rejected)",
            ),
        ];
        let imu = ImuVars::declare(t, "the thrust check does not apply");
        Self {
            reals,
            counts,
            vis_counts,
            vis_reals,
            rad_sigma,
            rad_nis,
            rad_counts,
            imu,
            armed: t.output_boolean("monitor.armed", "the safety monitor was armed at the last step (inside monitor.kos)"),
            trips: t.output_integer("monitor.trips", "safety-monitor trips so far (each a CAM, logged with its values)"),
            check: t.output_integer(
                "monitor.check",
                "last tripped monitor check: 0 none, 1 predicted FAS entry speed, 2 markers not seen, 3 NIS persistently \
                 high, 4 covariance over its bound, 5 estimate inconsistent with the known controls, 6 radiometric \
                 measurements inconsistent, 7 measured acceleration off the commanded one, 8 thrust scale factor \
                 beyond thrust.scale_max",
            ),
        }
    }

    /// The monitor settings (checked with the rest of the configuration, `Config::validate`).
    pub fn config(&self, v: &Values) -> Result<MonitorConfig, FmuError> {
        let mut counts = [0; 3];
        for ((c, vr), name) in counts.iter_mut().zip(self.counts).zip(COUNT_NAMES) {
            let n = v.integer(vr);
            *c = usize::try_from(n).map_err(|_| FmuError::Error(format!("{name} = {n}: must be ≥ 1")))?;
        }
        Ok(MonitorConfig::from_reals(v.reals(&self.reals), counts))
    }

    /// The vision filter's health (`vis.markers_*`, `vis.nis*`, `vis.update_t`); none while `vis.update_t` < 0
    /// (no vision update yet, or the inputs not connected).
    pub fn vision(&self, v: &Values) -> Result<Option<VisionHealth>, FmuError> {
        let [nis, update_t] = v.reals(&self.vis_reals);
        for (x, name) in [nis, update_t].into_iter().zip(REAL_INPUT_NAMES) {
            if !x.is_finite() {
                return Err(FmuError::Discard(format!("input {name} = {x}: must be finite; holding the last command")));
            }
        }
        let [used, gated, nis_dof] = self.vis_counts.map(|c| v.integer(c));
        Ok((update_t >= 0.0).then_some(VisionHealth { used, gated, nis, nis_dof, update_t }))
    }

    /// The 1σ of the radiometric estimate (`rad.sigma_*`, √ of the sum of squares; attitude not known).
    pub fn rad_sigma(&self, v: &Values) -> Result<Sigma, FmuError> {
        let mut norms = [0.0; 2];
        for ((n, vrs), name) in norms.iter_mut().zip(&self.rad_sigma).zip(RAD_SIGMA_NAMES) {
            let x = v.reals(vrs);
            if let Some(k) = x.iter().position(|c| !(c.is_finite() && *c >= 0.0)) {
                return Err(FmuError::Discard(format!(
                    "input {name}[{}] = {}: must be finite and ≥ 0; holding the last command",
                    k + 1,
                    x[k]
                )));
            }
            *n = x.iter().map(|c| c * c).sum::<f64>().sqrt();
        }
        Ok(Sigma { pos: norms[0], vel: norms[1], att: f64::NAN })
    }

    /// The radiometric filter's last step (`rad.nis`, `rad.nis_dof`, `rad.meas_rejected`).
    pub fn radio(&self, v: &Values) -> Result<RadioHealth, FmuError> {
        let nis = v.real(self.rad_nis);
        if !nis.is_finite() {
            return Err(FmuError::Discard(format!(
                "input {RAD_NIS_NAME} = {nis}: must be finite; holding the last command"
            )));
        }
        let [nis_dof, rejected] = self.rad_counts.map(|c| v.integer(c));
        Ok(RadioHealth { nis, nis_dof, rejected })
    }

    /// The accelerometer sample (`imu.*`) with the estimated chaser attitude `q_ib` (read only when there is a
    /// sample); none while `imu.t` < 0 (no sample yet, or the inputs not connected).
    pub fn imu(
        &self,
        v: &Values,
        q_ib: impl FnOnce() -> Result<UnitQuaternion<f64>, FmuError>,
    ) -> Result<Option<ImuSample>, FmuError> {
        let sample = self.imu.read(v).map_err(|why| FmuError::Discard(format!("{why}; holding the last command")))?;
        let Some(s) = sample else {
            return Ok(None);
        };
        Ok(Some(ImuSample { f: s.f, q: q_ib()?, t: s.t, dt: s.dt }))
    }

    pub fn write(&self, v: &mut Values, g: &Guidance) {
        v.set_boolean(self.armed, g.monitor.armed);
        v.set_integer(self.trips, g.monitor.trips as i32);
        v.set_integer(self.check, g.monitor.tripped.map_or(0, check_id));
    }
}

/// The id of a check on the output `monitor.check`.
fn check_id(c: Check) -> i32 {
    match c {
        Check::Predicted => 1,
        Check::Blind => 2,
        Check::Nis => 3,
        Check::Covariance => 4,
        Check::Jump => 5,
        Check::Ranging => 6,
        Check::Thrust => 7,
        Check::Scale => 8,
    }
}
