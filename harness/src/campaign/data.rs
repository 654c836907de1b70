//! The data the campaigns produce and their figures and statistics read: per-run series, point settings and
//! summaries, and the overrides a campaign applies over its system file.

use serde::{Deserialize, Serialize};

/// A Monte Carlo point of the navigation campaign: parameters of the camera and the navigation overridden over
/// the system file (`None`: as the file sets them, or the FMU's default). `Point::default()` is the nominal case.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Point {
    /// `sigma_pix` of both the camera (pixel noise) and the navigation (measurement model), px.
    pub sigma_pix: Option<f64>,
    /// `markers.count` of both the camera and the navigation.
    pub markers: Option<i32>,
}

/// The σ_pix and marker count a point ran with (the camera's and the navigation's agree).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Setting {
    pub sigma_pix: f64,
    pub markers: i32,
}

/// A value of the system file that a campaign replaced on purpose (a `--sweep` point, `--duration`): printed with
/// the campaign's text and recorded in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Override {
    /// JSON path of the key in the system file, e.g. `fmus.camera.parameters.sigma_pix` or `stop`.
    pub key: String,
    /// What the run would have used without the override: the file's value, else the FMU's default.
    pub system_file: serde_json::Value,
    /// What the campaign used instead.
    pub value: serde_json::Value,
}

impl std::fmt::Display for Override {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} = {} (system file: {})", self.key, self.value, self.system_file)
    }
}

/// Per-step series of one navigation run.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct RunSeries {
    pub e_rho: Vec<f64>,
    pub e_theta: Vec<f64>,
    pub nees: Vec<f64>,
    pub used: Vec<i32>,
    pub gated: Vec<i32>,
    pub range: Vec<f64>,
    pub lateral: Vec<f64>,
}

/// Summary of one Monte Carlo point.
#[derive(Debug, Clone, Serialize)]
pub struct PointSummary {
    pub point: Setting,
    /// The system-file values this point replaced.
    pub overrides: Vec<Override>,
    pub runs: usize,
    pub steps: usize,
    pub initial_range_m: f64,
    pub final_range_m: f64,
    pub max_lateral_m: f64,
    /// Mean over runs, then over time for t ≥ 300 s, and its maximum over t ≥ 300 s.
    pub mean_e_rho_after_300s_m: f64,
    pub max_mean_e_rho_after_300s_m: f64,
    pub mean_e_theta_after_300s_deg: f64,
    pub max_mean_e_theta_after_300s_deg: f64,
    /// First time after which the run-mean e_ρ stays below 0.1 m (and e_θ below 0.2°), if it does.
    pub e_rho_below_0_1m_from_s: Option<f64>,
    pub e_theta_below_0_2deg_from_s: Option<f64>,
    pub final_mean_e_rho_m: f64,
    pub final_mean_e_theta_deg: f64,
    /// Fraction of steps whose run-averaged NEES lies in the two-sided 95 % χ² bounds (12 × runs dof / runs).
    pub nees_bounds: (f64, f64),
    pub nees_fraction_inside: f64,
    pub nees_fraction_inside_after_300s: f64,
    pub mean_markers_used: f64,
    pub min_markers_used: i32,
    pub total_gated: i64,
    /// Time, mean e_ρ (m), mean e_θ (deg), mean NEES: the Fig. 14 curves.
    #[serde(skip)]
    pub curves: Vec<[f64; 4]>,
    #[serde(skip)]
    pub series: Vec<RunSeries>,
}

/// Per-step series of one closed-loop approach run (one sample after initialisation and one after each step).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ApproachSeries {
    pub range: Vec<f64>,
    pub x_lvlh: Vec<[f64; 3]>,
    pub v_lvlh: Vec<[f64; 3]>,
    pub phase: Vec<i32>,
    pub status: Vec<i32>,
    pub e_rho: Vec<f64>,
    pub e_theta: Vec<f64>,
    pub u_a: Vec<f64>,
}
