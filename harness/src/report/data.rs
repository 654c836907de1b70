//! What the mission report shows: the run's time series, the estimators' errors, the phase events and the
//! comparisons with the paper (§5.1, Tables 1–2) that the harness fills in.

/// One mission run's time series, sampled at the communication points (t strictly increasing).
#[derive(Clone, Debug, Default)]
pub struct Trace {
    /// System time from the scenario epoch, s.
    pub t: Vec<f64>,
    /// Guidance phase id (7 far range, 8 HP1 hold, 4 close range, 2 closing, 6 HP3 hold, 3 final translation,
    /// 5 CAM, 0 done).
    pub phase: Vec<i32>,
    /// True relative position chaser − target, LVLH (V-bar, H-bar, R-bar), m.
    pub x_lvlh: Vec<[f64; 3]>,
    /// True relative velocity seen in LVLH, m/s.
    pub v_lvlh: Vec<[f64; 3]>,
    /// Target position, Moon-centred inertial (MCI), m.
    pub r_target: Vec<[f64; 3]>,
    /// Chaser position, MCI, m.
    pub r_chaser: Vec<[f64; 3]>,
    /// Port-to-port distance, m.
    pub port_range: Vec<f64>,
    /// Port-to-port relative speed, m/s.
    pub port_speed: Vec<f64>,
    /// Relative attitude δq = q_T⁻¹ q_C as a rotation vector, deg (Fig. 13).
    pub dq_deg: Vec<[f64; 3]>,
    /// Relative angular velocity, chaser axes, rad/s (Fig. 13).
    pub dw: Vec<[f64; 3]>,
    /// Exchanged angular momentum so far, N m s (§5.1.3 limit 100).
    pub h_exchanged: Vec<f64>,
    /// Chaser ΔV so far, m/s.
    pub dv_total: Vec<f64>,
}

/// One estimator's error against the truth (computed by the harness), NaN where it is not running.
#[derive(Clone, Debug, Default)]
pub struct NavTrace {
    /// Estimator (FMU) name, e.g. "RadiometricNavigation".
    pub name: String,
    /// Time, s (strictly increasing).
    pub t: Vec<f64>,
    /// Position error norm, m.
    pub pos_err: Vec<f64>,
    /// 3σ of the position error from the filter covariance, m.
    pub pos_3sigma: Vec<f64>,
    /// Velocity error norm, m/s.
    pub vel_err: Vec<f64>,
    /// 3σ of the velocity error, m/s.
    pub vel_3sigma: Vec<f64>,
    /// Normalised estimation error squared (average over `runs` runs).
    pub nees: Vec<f64>,
    /// Degrees of freedom of the NEES (state dimension).
    pub nees_dof: usize,
    /// 95 % chi-square bounds of the *average* NEES over `runs` runs (for the linear NEES plot).
    pub nees_bounds: (f64, f64),
    /// Runs averaged in `nees`.
    pub runs: usize,
}

/// One guidance phase transition.
#[derive(Clone, Debug, Default)]
pub struct Event {
    /// Time of the switch, s.
    pub t: f64,
    /// Phase id before.
    pub from: i32,
    /// Phase id after.
    pub to: i32,
    /// Why the guidance switched.
    pub reason: String,
}

/// ΔV and TOF of one phase next to the paper's (Tables 1–2).
#[derive(Clone, Debug, Default)]
pub struct PhaseRow {
    pub name: String,
    /// ΔV of the phase, m/s.
    pub dv_mps: f64,
    /// Time of flight of the phase, s.
    pub tof_s: f64,
    /// Paper ΔV, m/s (Tables 1–2), if the paper gives one.
    pub paper_dv_mps: Option<f64>,
    /// Paper TOF, s (Tables 1–2), if the paper gives one.
    pub paper_tof_s: Option<f64>,
    /// Explanation of a difference, or anything else the reader should know.
    pub note: String,
}

/// A value against its limit (met when `value` ≤ `limit`).
#[derive(Clone, Debug, Default)]
pub struct Limit {
    pub name: String,
    pub value: f64,
    pub limit: f64,
    /// Unit of `value` and `limit` (SI).
    pub unit: String,
}

impl Limit {
    /// Whether the value meets the limit (a NaN value does not).
    pub fn met(&self) -> bool {
        self.value <= self.limit
    }
}

/// Everything `report.html` shows.
#[derive(Clone, Debug, Default)]
pub struct MissionReport {
    pub title: String,
    /// The nominal run, drawn bold.
    pub nominal: Trace,
    /// Monte Carlo runs, drawn thin (may be empty; never claim runs you don't draw).
    pub runs: Vec<Trace>,
    /// Per estimator (e.g. "RadiometricNavigation", "VisionNavigation").
    pub nav: Vec<NavTrace>,
    pub events: Vec<Event>,
    /// Tables 1–2 comparison.
    pub phases: Vec<PhaseRow>,
    /// Docking errors vs tolerances (5 cm, 1 cm/s, 0.5 deg).
    pub docking: Vec<Limit>,
    /// Max |v| in FAS vs 0.1 m/s, h vs 100 N m s, KOS entries, …
    pub criteria: Vec<Limit>,
    /// Keep-out sphere radius, m (§5.1.2: 1 km).
    pub kos_m: f64,
    /// Final-approach sphere radius, m (§5.1.3: 200 m).
    pub fas_m: f64,
    /// Largest relative speed allowed inside the FAS, m/s (§5.1.3: 0.1).
    pub v_max_fas: f64,
    /// Wall-clock time of the run, s.
    pub wall_s: f64,
    /// Simulated time, s.
    pub sim_s: f64,
    /// Printed as a collapsible block at the end.
    pub summary: serde_json::Value,
}
