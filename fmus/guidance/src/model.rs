//! RendezvousGuidance as an FMI 2.0 Co-Simulation model: parameters → [`Config`], inputs (target state and
//! attitude telemetry, the chaser's attitude solution, the vision and radiometric navigation estimates; no truth)
//! → [`Guidance::step`] → commands. Interface in this folder's readme.md.
//!
//! Navigation source (readme §Navigation source): `nav.source` 1 plans on VisionNavigation (`vis.*`), 2 on
//! RadiometricNavigation (`rad.x`, `rad.xdot` with the relative attitude built from `target.q/w` and
//! `chaser.q/w`), 3 (default) chooses between them with a hysteretic handover on the validity flags and the
//! *estimated* range; each handover is logged and counted.
//!
//! Timing (Gauss-Seidel order dynamics → camera → navigation → guidance): a step t → t + h reads inputs that
//! already hold values at t + h, and writes the commands the plant holds over [t + h, t + 2h]; initialisation
//! plans from the inputs at t = 0.

use cislunar::attitude::{from_xyzw, to_xyzw};
use cislunar::constants::DEFAULT_EPOCH;
use cislunar::docking::{Docking, FAS_RADIUS};
use cislunar::ephemeris::Ephemeris;
use cislunar::plant::{idx, Model, Plant, State};
use cislunar::relative::{delta_omega, delta_q};
use cislunar_fmu_params::craft::CraftParams;
use cislunar_fmu_params::ephemeris_path;
use cislunar_rendezvous::attitude_hold::AttitudeHold;
use cislunar_rendezvous::guidance::{estimated_state, Config, Guidance, Knowledge, Phase};
use cislunar_rendezvous::monitor::{Health, ThrustScale};
use cislunar_rendezvous::nlp::AttitudeForm;
use cislunar_rendezvous::recovery::Sigma;
use cislunar_rendezvous::transfer::parse_fractions;
use cislunar_rendezvous::GuidanceError;
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, Str, TableBuilder, Values, Variable};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

#[derive(Debug, Clone)]
struct Layout {
    epoch: Real,
    ephemeris_file: Str,
    crafts: [CraftParams; 2],
    sequence: Str,
    tof: [Real; 6],
    hp2_x: [Real; 3],
    hp2_v: [Real; 3],
    hp1_x: [Real; 3],
    hp1_v: [Real; 3],
    tcm_far: Str,
    tcm_close: Str,
    att_hold: [Real; 2],
    att_hold_dq: [Real; 4],
    port_t: [Real; 3],
    port_c: [Real; 3],
    axis_t: [Real; 3],
    tuning: Tuning<Real>,
    form: Int,
    sizes: Sizes<Int>,
    a_max: Real,
    alpha_max: Real,
    nav_source: Int,
    range_in: Real,
    range_out: Real,
    rate_tau: Real,
    target: [Real; 13],
    vis: [[Real; 3]; 2],
    vis_dq: [Real; 4],
    vis_dw: [Real; 3],
    vis_valid: Bool,
    vis_thrust_scale: Real,
    thrust_scale_max: Real,
    rad: [[Real; 3]; 2],
    rad_valid: Bool,
    chaser_q: [Real; 4],
    chaser_w: [Real; 3],
    u_a: [Real; 3],
    u_alpha: [Real; 3],
    u_dv: [Real; 3],
    u_dv_count: Int,
    phase: Int,
    status: Int,
    iterations: Int,
    solves: Int,
    failures: Int,
    cost: Real,
    plan_dv: Real,
    dv_used: Real,
    nav_used: Int,
    handovers: Int,
    handover_t: Real,
    degraded: Int,
    pred_x: [Real; 3],
    pred_xdot: [Real; 3],
    pred_dq: [Real; 4],
    dock_err: [Real; 3],
    event_count: Int,
    event_t: Real,
    event_ids: [Int; 3],
    event_x: [Real; 3],
    event_xdot: [Real; 3],
    tcm_count: Int,
    dv_commanded: Real,
    recovery: crate::recovery::Vars,
    monitor: crate::monitor::Vars,
}

/// A struct of named fields of one type, built from and read as an array in field order.
macro_rules! named_array {
    ($(#[$m:meta])* $name:ident, $n:literal { $($f:ident),+ }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy)]
        struct $name<T> {
            $($f: T),+
        }

        impl<T> $name<T> {
            fn from_array([$($f),+]: [T; $n]) -> Self {
                Self { $($f),+ }
            }
            fn into_array(self) -> [T; $n] {
                [$(self.$f),+]
            }
            fn map<U>(self, f: impl FnMut(T) -> U) -> $name<U> {
                $name::from_array(self.into_array().map(f))
            }
        }
    };
}

named_array!(
    /// The real settings, in the order of `REAL_NAMES`.
    Tuning, 12 { fas, fas_margin, v_max, corridor, replan, min_horizon, cam_factor, cam_dv, cam_miss, hold_horizon, hold_max, seed }
);
named_array!(
    /// The integer settings, in the order of `INT_NAMES`.
    Sizes, 6 { poly_degree, fourier_order, bound_nodes, path_nodes, starts, max_iter }
);

/// Names and defaults of the real settings ([`Tuning`] field order).
const REAL_NAMES: [(&str, f64, Option<&str>, &str); 12] = [
    (
        "fas",
        FAS_RADIUS,
        Some("m"),
        "final-approach sphere: HP3 puts the chaser port this far from the target port along the docking axis",
    ),
    (
        "fas.margin",
        10.0,
        Some("m"),
        "the closing keeps |x| >= fas + this at its path nodes, so that its arc between nodes stays out of the FAS sphere",
    ),
    ("v_max", 0.1, Some("m/s"), "speed limit inside the FAS (final-translation path constraint)"),
    ("corridor", 1.0, Some("m"), "final-translation corridor radius about the docking axis"),
    ("replan", 120.0, Some("s"), "replanning interval of the closed loop"),
    ("min_horizon", 30.0, Some("s"), "no replanning when less than this remains of a phase"),
    ("cam.factor", 1.5, None, "CAM when the speed or corridor limit is exceeded by this factor"),
    ("cam.dv", 0.2, Some("m/s"), "CAM impulse away from the target (after cancelling the relative velocity)"),
    ("cam.miss", 1.0, Some("m"), "CAM when a final-translation replan fails and the last plan misses the port by more"),
    (
        "hold.horizon",
        300.0,
        Some("s"),
        "rolling horizon of the HP3 hold plans (final translation waits for a precise estimate)",
    ),
    ("hold.max", 1800.0, Some("s"), "longest HP3 hold for a precise estimate before backing off with a CAM"),
    ("seed", 1.0, None, "seed of the random multi-start guesses"),
];
/// Names and defaults of the integer settings ([`Sizes`] field order).
const INT_NAMES: [(&str, i32, &str); 6] = [
    ("poly_degree", 2, "degree of the translational polynomial (eq. 22), 0..3"),
    ("fourier_order", 4, "order of the rotational Fourier series (eq. 23), 0..4"),
    ("bound_nodes", 11, "nodes of the control bounds -1 <= u <= 1"),
    ("path_nodes", 12, "nodes of the path constraints (speed, corridor)"),
    ("starts", 3, "extra seeded random starts when a solve fails"),
    ("max_iter", 60, "SQP iteration limit per start"),
];

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let epoch = t.param_real("epoch", DEFAULT_EPOCH, Some("s"), "scenario epoch at t = 0, TDB seconds past J2000");
    let ephemeris_file = t.param_string("ephemeris_file", "", "SPK type-2 kernel path; empty = bundled DE421 excerpt");
    let crafts = [CraftParams::declare(&mut t, 0), CraftParams::declare(&mut t, 1)];
    let sequence = t.param_string(
        "phase.sequence",
        "2,3",
        "phases in order: 1 close range continuous, 2 closing, 3 final translation, 4 impulsive close range, \
         7 far range (HP0 to HP1), 8 HP1 hold",
    );
    let defaults = Config::default();
    let tof = Phase::ALL.map(|p| {
        let id = p as i32;
        t.param_real(&format!("tof.phase{id}"), defaults.tof(p), Some("s"), "time of flight of the phase")
    });
    let hp2_x =
        t.param_reals("hp2.x_lvlh", [-1000.0, 0.0, 0.0], Some("m"), "HP2 (end of phases 1 and 4), LVLH position");
    let hp2_v = t.param_reals("hp2.v_lvlh", [0.0; 3], Some("m/s"), "HP2 velocity seen in LVLH");
    let hp1_x = t.param_reals("hp1.x_lvlh", defaults.hp1_x.into(), Some("m"), "HP1 (end of phase 7), LVLH position");
    let hp1_v = t.param_reals("hp1.v_lvlh", defaults.hp1_v.into(), Some("m/s"), "HP1 velocity seen in LVLH");
    let tcm_far = t.param_string(
        "tcm.far",
        "0.5,0.8",
        "phase 7 TCM times, fractions of tof.phase7 in (0,1), ascending, comma-separated; empty = none",
    );
    let tcm_close = t.param_string(
        "tcm.close",
        "0.5",
        "phase 4 TCM times, fractions of tof.phase4 in (0,1), ascending, comma-separated; empty = none",
    );
    let att_hold = [
        t.param_real(
            "att.hold.omega",
            defaults.att_hold.omega,
            Some("rad/s"),
            "natural frequency of the attitude hold of phases 7, 8, 4",
        ),
        t.param_real("att.hold.zeta", defaults.att_hold.zeta, None, "damping ratio of the attitude hold"),
    ];
    let att_hold_dq = t.param_reals(
        "att.hold.dq",
        defaults.att_hold.dq,
        None,
        "close-range attitude held in phases 7, 8, 4: relative attitude q_T^-1 q_C, scalar last (identity: aligned); \
         the closing acquires the docking attitude from it",
    );
    let d = Config::default().docking;
    let port_t =
        t.param_reals("dock.port_target", d.port_t.into(), Some("m"), "docking port on the target, target body axes");
    let port_c =
        t.param_reals("dock.port_chaser", d.port_c.into(), Some("m"), "docking port on the chaser, chaser body axes");
    let axis_t = t.param_reals(
        "dock.axis",
        d.axis_t.into(),
        None,
        "docking axis, target body axes, from the target port towards the chaser",
    );
    let tuning = Tuning::from_array(REAL_NAMES.map(|(n, v, u, desc)| t.param_real(n, v, u, desc)));
    let form = t.param_integer(
        "attitude_constraint",
        0,
        "terminal attitude constraint: 0 scalar H = 1 - dq_e4^2 (paper 3.1.4), 1 vector dq_e,v = 0",
    );
    t.with_min_max(form, 0.0, 1.0);
    let sizes = Sizes::from_array(INT_NAMES.map(|(n, v, desc)| t.param_integer(n, v, desc)));
    let a_max = t.param_real("a_max", 1.0, Some("m/s2"), "translational control scale (eq. 17)");
    let alpha_max = t.param_real("alpha_max", 1.0, Some("rad/s2"), "rotational control scale (eq. 17)");
    let nav_source = t.param_integer(
        "nav.source",
        3,
        "relative state used: 1 vision navigation (vis.*), 2 radiometric navigation (rad.*), 3 automatic handover",
    );
    t.with_min_max(nav_source, 1.0, 3.0);
    let range_in = t.param_real(
        "nav.range_in",
        250.0,
        Some("m"),
        "nav.source 3: hand over to vision when vis.valid and the estimated range |vis.x| is below this",
    );
    let rate_tau = t.param_real(
        "rate.tau",
        100.0,
        Some("s"),
        "time constant of the smoothing of chaser.w and target.w with the known commanded rate change (0: raw)",
    );
    let range_out = t.param_real(
        "nav.range_out",
        300.0,
        Some("m"),
        "nav.source 3: back to radiometric when vis.valid is false, or |vis.x| exceeds this and rad.valid",
    );
    let tr = t.input_reals(
        "target.r",
        [0.0, 0.0, -7.0e7],
        Some("m"),
        "target position, MCI (RadiometricNavigation target.r)",
    );
    let tv = t.input_reals("target.v", [0.0; 3], Some("m/s"), "target velocity, MCI (RadiometricNavigation target.v)");
    let tq = t.input_reals(
        "target.q",
        [0.0, 0.0, 0.0, 1.0],
        None,
        "target q_IB, scalar last (AttitudeSensors target.q_tlm)",
    );
    let tw = t.input_reals("target.w", [0.0; 3], Some("rad/s"), "target body rate (AttitudeSensors target.w_tlm)");
    let target: [Real; 13] = [&tr[..], &tv, &tq, &tw].concat().try_into().expect("13 target inputs");
    let vis = [
        t.input_reals(
            "vis.x",
            [0.0, 0.0, -200.0],
            Some("m"),
            "vision estimate of x = r_C - r_T, MCI (VisionNavigation est.x)",
        ),
        t.input_reals("vis.xdot", [0.0; 3], Some("m/s"), "vision estimate of xdot, MCI (VisionNavigation est.xdot)"),
    ];
    let vis_dq = t.input_reals(
        "vis.dq",
        [0.0, 0.0, 0.0, 1.0],
        None,
        "vision estimate of dq = q_T^-1 q_C, scalar last (VisionNavigation est.dq)",
    );
    let vis_dw = t.input_reals(
        "vis.dw",
        [0.0; 3],
        Some("rad/s"),
        "vision estimate of dw_C, chaser axes (VisionNavigation est.dw)",
    );
    let vis_valid = t.input_boolean("vis.valid", false, "the vision estimate is usable (VisionNavigation valid)");
    let vis_thrust_scale = t.input_real(
        "vis.thrust_scale",
        0.0,
        None,
        "thrust scale factor k estimated by VisionNavigation (est.thrust_scale): while planning on the vision \
         estimate, u.a is the wanted acceleration over 1 + k (readme: Thrust calibration)",
    );
    let thrust_scale_max = t.param_real(
        "thrust.scale_max",
        0.5,
        None,
        "vis.thrust_scale is applied clipped to +-this; beyond it the safety monitor's check 8 fires a CAM (a \
         thruster that far off its command is a fault, not a calibration)",
    );
    let rad = [
        t.input_reals(
            "rad.x",
            [0.0, 0.0, -200.0],
            Some("m"),
            "radiometric estimate of x = r_C - r_T, MCI (RadiometricNavigation est.x)",
        ),
        t.input_reals(
            "rad.xdot",
            [0.0; 3],
            Some("m/s"),
            "radiometric estimate of xdot, MCI (RadiometricNavigation est.xdot)",
        ),
    ];
    let rad_valid =
        t.input_boolean("rad.valid", false, "the radiometric estimate is usable (RadiometricNavigation valid)");
    let chaser_q = t.input_reals(
        "chaser.q",
        [0.0, 0.0, 0.0, 1.0],
        None,
        "chaser q_IC, scalar last, for nav.source 2 (AttitudeSensors chaser.q_est)",
    );
    let chaser_w = t.input_reals(
        "chaser.w",
        [0.0; 3],
        Some("rad/s"),
        "chaser body rate, for nav.source 2 (AttitudeSensors chaser.w_est)",
    );
    let recovery = crate::recovery::Vars::declare(&mut t);
    let layout = Layout {
        epoch,
        ephemeris_file,
        crafts,
        sequence,
        tof,
        hp2_x,
        hp2_v,
        hp1_x,
        hp1_v,
        tcm_far,
        tcm_close,
        att_hold,
        att_hold_dq,
        port_t,
        port_c,
        axis_t,
        tuning,
        form,
        sizes,
        a_max,
        alpha_max,
        nav_source,
        range_in,
        range_out,
        rate_tau,
        target,
        vis,
        vis_dq,
        vis_dw,
        vis_valid,
        vis_thrust_scale,
        thrust_scale_max,
        rad,
        rad_valid,
        chaser_q,
        chaser_w,
        recovery,
        u_a: t.output_reals("u.a", Some("m/s2"), "commanded chaser acceleration, MCI (held over the next step)"),
        u_alpha: t.output_reals("u.alpha", Some("rad/s2"), "commanded chaser angular acceleration, chaser body axes"),
        u_dv: t.output_reals("u.dv", Some("m/s"), "latest commanded impulse, MCI"),
        u_dv_count: t.output_integer("u.dv_count", "impulse counter (the plant applies u.dv when it changes)"),
        phase: t.output_integer(
            "phase",
            "current phase: 1..4, 7, 8 as phase.sequence, 0 sequence done, 5 CAM and retreat, 6 holding HP3 for a \
             precise estimate, 9 safe hold after a CAM",
        ),
        status: t.output_integer("status", "0 ok, 1 last solve failed (last good plan kept), 2 CAM commanded, 3 done"),
        iterations: t.output_integer("solver.iterations", "SQP iterations of the last solve"),
        solves: t.output_integer("solver.solves", "solves so far"),
        failures: t.output_integer("solver.failures", "failed solves so far"),
        cost: t.output_real(
            "plan.cost",
            Some("s"),
            "energy cost 1/2 int u^T u dt of the current plan (eq. 21, normalised u)",
        ),
        plan_dv: t.output_real("plan.dv", Some("m/s"), "delta-v int |a| dt of the current plan"),
        dv_used: t.output_real("dv.impulses", Some("m/s"), "sum of the commanded impulse magnitudes"),
        dv_commanded: t.output_real(
            "dv.commanded",
            Some("m/s"),
            "sum of the commanded impulse magnitudes plus int |u.a| dt of the commanded acceleration",
        ),
        tcm_count: t.output_integer("tcm.count", "trajectory-correction manoeuvres fired so far (phases 7 and 4)"),
        event_count: t.output_integer("event.count", "phase changes so far (incl. HP3 hold, CAM, done; each logged)"),
        event_t: t.output_real("event.t", Some("s"), "time of the last phase change (-1 before the first)"),
        event_ids: [
            t.output_integer("event.from", "phase id before the last phase change (0 before the first)"),
            t.output_integer("event.to", "phase id after the last phase change (0 before the first)"),
            t.output_integer(
                "event.reason",
                "reason of the last phase change: 1 TOF elapsed, 2 precise estimate, 3 CAM, 4 hold timeout, \
                 5 sequence done, 6 safe hold reached, 7 retry, 8 retry budget exhausted, 9 docking gate CAM \
                 (0 before the first)",
            ),
        ],
        event_x: t.output_reals("event.x", Some("m"), "estimate of x = r_C - r_T used at the last phase change, MCI"),
        event_xdot: t.output_reals("event.xdot", Some("m/s"), "estimate of xdot used at the last phase change, MCI"),
        nav_used: t.output_integer("nav.used", "navigation source the last step planned from: 1 vision, 2 radiometric"),
        handovers: t.output_integer("nav.handovers", "handovers between the navigation sources so far (each logged)"),
        handover_t: t.output_real("nav.handover_t", Some("s"), "time of the last handover (-1 before the first)"),
        degraded: t.output_integer(
            "nav.degraded",
            "steps planned on a source whose valid flag was false (logged when it starts)",
        ),
        pred_x: t.output_reals("pred.x", Some("m"), "predicted x at the end of the current plan, MCI"),
        pred_xdot: t.output_reals("pred.xdot", Some("m/s"), "predicted xdot at the end of the current plan, MCI"),
        pred_dq: t.output_reals("pred.dq", None, "predicted dq at the end of the current plan"),
        dock_err: [
            t.output_real(
                "dock.err_pos",
                Some("m"),
                "estimated port-to-port distance, from the relative state used (the harness computes the true one)",
            ),
            t.output_real("dock.err_vel", Some("m/s"), "estimated port-to-port relative speed, from the state used"),
            t.output_real(
                "dock.err_att",
                Some("rad"),
                "estimated attitude error angle of dq from the docking attitude (aligned), from the state used",
            ),
        ],
        // Declared last: the value references of the variables above stay as they were.
        monitor: crate::monitor::Vars::declare(&mut t),
    };
    (layout, t.finish())
}

fmi2::variable_table!(Layout, build_table);

fn err(msg: String) -> FmuError {
    FmuError::Error(msg)
}

/// The guidance library's errors at the FMI boundary: fmi2Error with the error's message.
fn guidance_err(e: GuidanceError) -> FmuError {
    FmuError::Error(e.to_string())
}

/// What [`GuidanceModel::inputs`] reads for a step: the 26-state planned from, whether it is precise enough for
/// the final translation, its 1σ for the docking gate, its health for the safety monitor and the fallback.
struct Read {
    s: State,
    precise: bool,
    sigma: Sigma,
    health: Health,
    fallback: Option<State>,
}

/// A navigation source of the guidance (`nav.used`, `nav.source` 1 and 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Source {
    /// VisionNavigation: `vis.*`.
    Vision = 1,
    /// RadiometricNavigation: `rad.x`, `rad.xdot`, relative attitude from `target.q/w`, `chaser.q/w`.
    Radiometric = 2,
}

impl Source {
    fn name(self) -> &'static str {
        match self {
            Source::Vision => "vision",
            Source::Radiometric => "radiometric",
        }
    }
}

/// The automatic handover of `nav.source` 3 (readme §Navigation source): from radiometric to vision when
/// `vis.valid` and the estimated range |vis.x| < `range_in`, or when vision is valid and radiometric is not; back
/// to radiometric when `vis.valid` is false, or when |vis.x| > `range_out` and `rad.valid`. With
/// `range_in` ≤ `range_out` the band between them is the hysteresis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Handover {
    pub range_in: f64,
    pub range_out: f64,
}

impl Handover {
    /// The source to use after `current`, and why it changed (`None`: no change), from the validity flags and
    /// the vision estimate's range (read only when vision is valid).
    pub fn next(&self, current: Source, vis_valid: bool, rad_valid: bool, vis_range: f64) -> (Source, Option<String>) {
        match current {
            Source::Radiometric if vis_valid && vis_range < self.range_in => (
                Source::Vision,
                Some(format!(
                    "vis.valid and estimated range |vis.x| {vis_range:.3} m < nav.range_in {} m",
                    self.range_in
                )),
            ),
            Source::Radiometric if vis_valid && !rad_valid => {
                (Source::Vision, Some("rad.valid is false and vis.valid is true".into()))
            }
            Source::Vision if !vis_valid => (Source::Radiometric, Some("vis.valid is false".into())),
            Source::Vision if rad_valid && vis_range > self.range_out => (
                Source::Radiometric,
                Some(format!(
                    "estimated range |vis.x| {vis_range:.3} m > nav.range_out {} m and rad.valid",
                    self.range_out
                )),
            ),
            _ => (current, None),
        }
    }
}

/// The navigation source bookkeeping: current source, handovers, steps on a not-valid source.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct NavState {
    /// `nav.source`: 1, 2 or 3.
    mode: i32,
    handover: Handover,
    used: Source,
    handovers: i32,
    handover_t: f64,
    degraded: i32,
    /// The last step planned on a not-valid source (its start is logged once).
    was_degraded: bool,
    /// `thrust.scale_max`, and the thrust scale factor the output `u.a` is corrected by (`vis.thrust_scale`
    /// clipped to ± it while on the vision estimate, else 0); whether the last estimate was clipped (logged per
    /// change).
    scale_max: f64,
    thrust_scale: f64,
    clipped: bool,
}

impl Default for NavState {
    fn default() -> Self {
        Self {
            mode: 3,
            handover: Handover { range_in: 250.0, range_out: 300.0 },
            used: Source::Radiometric,
            handovers: 0,
            handover_t: -1.0,
            degraded: 0,
            was_degraded: false,
            scale_max: 0.5,
            thrust_scale: 0.0,
            clipped: false,
        }
    }
}

/// Smoothing of a measured body rate (readme §Rates): ω̂ ← ω̂ + α Δt with the known angular acceleration α held
/// over Δt, then ω̂ ← ω̂ + k (ω_m − ω̂) with k = min(Δt/τ, 1); the first sample initialises ω̂, and τ = 0 passes
/// ω_m through. On white measurement noise σ the output noise is σ √(k/(2 − k)) (0.07 σ at k = 0.01), with no
/// lag on the known part of the motion.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct RateSmoother {
    /// The smoothed rate and its time.
    last: Option<(Vector3<f64>, f64)>,
}

impl RateSmoother {
    /// The smoothed rate at time `t` from the measurement `w_m`, with `alpha` held since the last call.
    pub fn update(&mut self, t: f64, w_m: &Vector3<f64>, alpha: &Vector3<f64>, tau: f64) -> Vector3<f64> {
        let w = match self.last {
            Some((w0, t0)) if tau > 0.0 => {
                let dt = t - t0;
                let predicted = w0 + alpha * dt;
                predicted + (w_m - predicted) * (dt / tau).min(1.0)
            }
            _ => *w_m,
        };
        self.last = Some((w, t));
        w
    }
}

/// The smoothed chaser and target rates the guidance plans from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
struct Rates {
    tau: f64,
    chaser: RateSmoother,
    target: RateSmoother,
}

/// The guidance model: the sequencer state and its internal FER4BP model (rebuilt after a state restore).
#[derive(Clone, Serialize, Deserialize)]
pub struct GuidanceModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    #[serde(skip)]
    plant: Option<Plant>,
    guidance: Option<Guidance>,
    nav: NavState,
    rates: Rates,
}

/// The 26-state from the target's absolute state and a relative state whose attitude part comes from the absolute
/// attitudes: δq = q_T⁻¹ ⊗ q_C (eq. 7) and δω = ω_C − R_TC ω_T (eq. 11) by [`cislunar::relative`], then
/// [`estimated_state`] (the form both sources go through).
pub fn radiometric_state(
    target: &[f64; 13],
    x: &Vector3<f64>,
    xdot: &Vector3<f64>,
    q_c: &Vector4<f64>,
    w_c: &Vector3<f64>,
) -> State {
    let q_t = from_xyzw(&Vector4::new(target[6], target[7], target[8], target[9]));
    let w_t = Vector3::new(target[10], target[11], target[12]);
    let dq = delta_q(&q_t, &from_xyzw(q_c));
    let dw = delta_omega(&dq, &w_t, w_c);
    estimated_state(target, x, xdot, &to_xyzw(&dq), &dw)
}

impl GuidanceModel {
    fn config(v: &Values, l: &Layout) -> Result<Config, FmuError> {
        let sequence = v
            .string(l.sequence)
            .split(',')
            .map(|p| {
                let id = p
                    .trim()
                    .parse::<i64>()
                    .map_err(|e| err(format!("phase.sequence '{}': {e}", v.string(l.sequence))))?;
                Phase::from_id(id).map_err(guidance_err)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let r = l.tuning.map(|vr| v.real(vr));
        let n = l.sizes.map(|vr| v.integer(vr));
        if let Some((k, x)) = n.into_array().into_iter().enumerate().find(|(_, x)| *x < 0) {
            return Err(err(format!("{} = {x}: must be ≥ 0", INT_NAMES[k].0)));
        }
        let n = n.map(|x| x as usize);
        let form = match v.integer(l.form) {
            0 => AttitudeForm::Scalar,
            1 => AttitudeForm::Vector,
            f => return Err(err(format!("attitude_constraint = {f}: must be 0 (scalar) or 1 (vector)"))),
        };
        let v3 = |vrs: &[Real; 3]| Vector3::from(v.reals(vrs));
        let (retry, gate) = l.recovery.config(v)?;
        let monitor = l.monitor.config(v)?;
        let cfg = Config {
            par: cislunar_rendezvous::control::Parametrisation {
                poly_degree: n.poly_degree,
                fourier_order: n.fourier_order,
                a_max: v.real(l.a_max),
                alpha_max: v.real(l.alpha_max),
            },
            sequence,
            tof: l.tof.map(|vr| v.real(vr)),
            hp2_x: v3(&l.hp2_x),
            hp2_v: v3(&l.hp2_v),
            hp1_x: v3(&l.hp1_x),
            hp1_v: v3(&l.hp1_v),
            tcm_far: parse_fractions("tcm.far", v.string(l.tcm_far)).map_err(guidance_err)?,
            tcm_close: parse_fractions("tcm.close", v.string(l.tcm_close)).map_err(guidance_err)?,
            att_hold: AttitudeHold {
                omega: v.real(l.att_hold[0]),
                zeta: v.real(l.att_hold[1]),
                dq: v.reals(&l.att_hold_dq),
            },
            docking: Docking { port_t: v3(&l.port_t), port_c: v3(&l.port_c), axis_t: v3(&l.axis_t) },
            fas: r.fas,
            fas_margin: r.fas_margin,
            v_max: r.v_max,
            corridor: r.corridor,
            replan: r.replan,
            min_horizon: r.min_horizon,
            cam_factor: r.cam_factor,
            cam_dv: r.cam_dv,
            cam_miss: r.cam_miss,
            hold_horizon: r.hold_horizon,
            hold_max: r.hold_max,
            form,
            bound_nodes: n.bound_nodes,
            path_nodes: n.path_nodes,
            starts: n.starts,
            seed: r.seed as u64,
            max_iter: n.max_iter,
            retry,
            gate,
            monitor,
        };
        cfg.validate().map_err(guidance_err)?;
        Ok(cfg)
    }

    /// The guidance's model: FER4BP with Sun and SRP, gravity gradient; no eclipses and no SRP torque (their
    /// effect is left to the closed loop).
    fn build_plant(v: &Values, l: &Layout, ctx: &Context) -> Result<Plant, FmuError> {
        let path = ephemeris_path(v.string(l.ephemeris_file), ctx.resources());
        let eph = Ephemeris::from_file(&path).map_err(|e| err(format!("ephemeris_file '{}': {e}", path.display())))?;
        let target = l.crafts[0].read(v, "target")?;
        let chaser = l.crafts[1].read(v, "chaser")?;
        let sw = cislunar_rendezvous::scenario::switches();
        let epoch = v.real(l.epoch);
        Plant::new(Model::Fer4bp, epoch, Arc::new(eph), target, chaser, sw)
            .map_err(|e| err(format!("epoch = {epoch} s TDB: {e}")))
    }

    /// The 26-state the guidance plans from at time `t` (source chosen by `nav.source`), with the check that
    /// every input used is finite, and whether it is precise enough for the final translation (the HP3 hold,
    /// `cislunar_rendezvous::guidance`): the valid flag of the one source with `nav.source` 1 or 2, a valid
    /// vision estimate with the automatic handover 3; and the estimate's 1σ for the docking gate
    /// ([`crate::recovery::Vars::sigma`]). Handover and degraded-source messages are pushed to `events`.
    fn inputs(&mut self, v: &Values, t: f64, events: &mut Vec<String>) -> Result<Read, FmuError> {
        let l = &self.layout;
        let finite = |vrs: &[Real], name: &str| -> Result<Vec<f64>, FmuError> {
            let x: Vec<f64> = vrs.iter().map(|vr| v.real(*vr)).collect();
            match x.iter().position(|c| !c.is_finite()) {
                Some(k) => Err(FmuError::Discard(format!(
                    "input {name}[{}] = {}: must be finite; holding the last command",
                    k + 1,
                    x[k]
                ))),
                None => Ok(x),
            }
        };
        let mut target = [0.0; 13];
        for (name, r) in [("target.r", 0..3), ("target.v", 3..6), ("target.q", 6..10), ("target.w", 10..13)] {
            target[r.clone()].copy_from_slice(&finite(&l.target[r], name)?);
        }
        // The chaser's known rate change over the last step is the angular acceleration commanded then (held by
        // the plant over it); the target's is taken as zero (no disturbance torque model).
        let alpha = self.guidance.as_ref().map_or(Vector3::zeros(), |g| g.cmd.alpha);
        let w_t = Vector3::new(target[10], target[11], target[12]);
        // On a copy: a step that fails below leaves the smoothers as they were.
        let mut rates = self.rates;
        let w_t = rates.target.update(t, &w_t, &Vector3::zeros(), rates.tau);
        target[10..13].copy_from_slice(w_t.as_slice());
        let w_c = Vector3::from_column_slice(&finite(&l.chaser_w, "chaser.w")?);
        let w_c = rates.chaser.update(t, &w_c, &alpha, rates.tau);
        let q = Vector4::new(target[6], target[7], target[8], target[9]);
        if !(q.norm() > 0.5) {
            return Err(FmuError::Discard(format!("input target.q = {q:?}: not a unit quaternion")));
        }
        let unit = |x: Vec<f64>, name: &str| -> Result<Vector4<f64>, FmuError> {
            let q = Vector4::from_column_slice(&x);
            if q.norm() > 0.5 {
                Ok(q)
            } else {
                Err(FmuError::Discard(format!("input {name} = {q:?}: not a unit quaternion")))
            }
        };
        let (vis_valid, rad_valid) = (v.boolean(l.vis_valid), v.boolean(l.rad_valid));
        let used = match self.nav.mode {
            1 => Source::Vision,
            2 => Source::Radiometric,
            _ => {
                let range =
                    if vis_valid { Vector3::from_column_slice(&finite(&l.vis[0], "vis.x")?).norm() } else { f64::NAN };
                let (next, why) = self.nav.handover.next(self.nav.used, vis_valid, rad_valid, range);
                if let Some(why) = why {
                    events.push(format!(
                        "t = {t} s: navigation handover {} -> {}: {why}",
                        self.nav.used.name(),
                        next.name()
                    ));
                }
                next
            }
        };
        // The estimated chaser attitude (AttitudeSensors chaser.q_est), read where it is used.
        let chaser_q = || unit(finite(&l.chaser_q, "chaser.q")?, "chaser.q");
        let radiometric = |w_c: &Vector3<f64>| -> Result<State, FmuError> {
            let x = Vector3::from_column_slice(&finite(&l.rad[0], "rad.x")?);
            let xdot = Vector3::from_column_slice(&finite(&l.rad[1], "rad.xdot")?);
            Ok(radiometric_state(&target, &x, &xdot, &chaser_q()?, w_c))
        };
        let state = match used {
            Source::Vision => {
                let x = Vector3::from_column_slice(&finite(&l.vis[0], "vis.x")?);
                let xdot = Vector3::from_column_slice(&finite(&l.vis[1], "vis.xdot")?);
                let dq = unit(finite(&l.vis_dq, "vis.dq")?, "vis.dq")?;
                let dw = Vector3::from_column_slice(&finite(&l.vis_dw, "vis.dw")?);
                estimated_state(&target, &x, &xdot, &dq, &dw)
            }
            Source::Radiometric => radiometric(&w_c)?,
        };
        let sigma = l.recovery.sigma(v, used == Source::Vision)?;
        let k = match used {
            Source::Vision => v.real(l.vis_thrust_scale),
            Source::Radiometric => 0.0,
        };
        if !k.is_finite() {
            return Err(FmuError::Discard(format!(
                "input vis.thrust_scale = {k}: must be finite; holding the last command"
            )));
        }
        let max = self.nav.scale_max;
        let thrust_scale = k.clamp(-max, max);
        let clipped = thrust_scale != k;
        if clipped != self.nav.clipped {
            events.push(if clipped {
                format!(
                    "t = {t} s: vis.thrust_scale = {k:.4} outside thrust.scale_max = {max}: u.a corrected by {thrust_scale} \
                     only"
                )
            } else {
                format!("t = {t} s: vis.thrust_scale = {k:.4} within thrust.scale_max again")
            });
        }
        // The safety monitor's view of the estimate, and the radiometric estimate as the fallback of a CAM when the
        // vision estimate is untrusted (when it is valid and finite).
        // The vision filter's health is checked with either source: a camera lost in the final translation stays
        // a reason for a CAM after the handover to the radiometric estimate.
        let vision = l.monitor.vision(v)?;
        // The accelerometer sample, with the estimated chaser attitude.
        let imu = l.monitor.imu(v, || chaser_q().map(|q| from_xyzw(&q)))?;
        let health = match used {
            Source::Vision => Health {
                source: used as i32,
                vision,
                radio: None,
                sigma,
                imu,
                thrust_scale: Some(ThrustScale { k, max }),
            },
            Source::Radiometric => Health {
                source: used as i32,
                vision,
                radio: Some(l.monitor.radio(v)?),
                sigma: l.monitor.rad_sigma(v)?,
                imu,
                thrust_scale: None,
            },
        };
        let fallback = (used == Source::Vision && rad_valid).then(|| radiometric(&w_c).ok()).flatten();
        // Every input read: commit the bookkeeping.
        self.rates = rates;
        if used != self.nav.used {
            self.nav.handovers += 1;
            self.nav.handover_t = t;
        }
        self.nav.used = used;
        self.nav.thrust_scale = thrust_scale;
        self.nav.clipped = clipped;
        let valid = match used {
            Source::Vision => vis_valid,
            Source::Radiometric => rad_valid,
        };
        if !valid {
            self.nav.degraded += 1;
            if !self.nav.was_degraded {
                events.push(format!(
                    "t = {t} s: planning on the {} estimate although its valid flag is false (nav.source = {})",
                    used.name(),
                    self.nav.mode
                ));
            }
        }
        self.nav.was_degraded = !valid;
        let precise = valid && (self.nav.mode != 3 || used == Source::Vision);
        Ok(Read { s: state, precise, sigma, health, fallback })
    }

    fn write(&self, v: &mut Values, s: &State) {
        let l = &self.layout;
        let g = self.guidance.as_ref().expect("guidance built at initialisation");
        v.set_reals(&l.u_a, (g.cmd.a / (1.0 + self.nav.thrust_scale)).into());
        v.set_reals(&l.u_alpha, g.cmd.alpha.into());
        v.set_reals(&l.u_dv, g.cmd.dv.into());
        v.set_integer(l.u_dv_count, g.cmd.dv_count);
        v.set_integer(l.phase, g.phase_id());
        v.set_integer(l.status, g.status as i32);
        v.set_integer(l.solves, g.solves as i32);
        v.set_integer(l.failures, g.failures as i32);
        v.set_real(l.dv_used, g.dv_used);
        v.set_real(l.dv_commanded, g.dv_commanded());
        v.set_integer(l.tcm_count, g.tcms as i32);
        v.set_integer(l.event_count, g.events.len() as i32);
        v.set_real(l.event_t, g.events.last().map_or(-1.0, |e| e.t));
        if let Some(e) = g.events.last() {
            v.set_integer(l.event_ids[0], e.from);
            v.set_integer(l.event_ids[1], e.to);
            v.set_integer(l.event_ids[2], e.reason as i32);
            v.set_reals(&l.event_x, e.x.into());
            v.set_reals(&l.event_xdot, e.xdot.into());
        }
        v.set_integer(l.nav_used, self.nav.used as i32);
        v.set_integer(l.handovers, self.nav.handovers);
        v.set_real(l.handover_t, self.nav.handover_t);
        v.set_integer(l.degraded, self.nav.degraded);
        l.recovery.write(v, g);
        l.monitor.write(v, g);
        if let Some(p) = &g.plan {
            v.set_integer(l.iterations, p.iterations as i32);
            v.set_real(l.cost, p.cost);
            v.set_real(l.plan_dv, p.dv);
            let sf = State::from_column_slice(&p.s_f);
            let rel = self.plant.as_ref().expect("plant").relative(0.0, &sf, &Default::default());
            v.set_reals(&l.pred_x, sf.fixed_rows::<3>(idx::X).into_owned().into());
            v.set_reals(&l.pred_xdot, sf.fixed_rows::<3>(idx::XDOT).into_owned().into());
            v.set_reals(&l.pred_dq, rel.dq.as_ref().coords.into());
        }
        let e = g.cfg.docking_error(s);
        v.set_real(l.dock_err[0], e.0);
        v.set_real(l.dock_err[1], e.1);
        v.set_real(l.dock_err[2], e.2);
    }

    fn advance(&mut self, v: &mut Values, t: f64, ctx: &mut Context) -> Result<(), FmuError> {
        let mut events = Vec::new();
        let r = self.inputs(v, t, &mut events)?;
        for e in &events {
            ctx.log_info(e);
        }
        let plant = self.plant.as_ref().expect("plant built at initialisation");
        let g = self.guidance.as_mut().expect("guidance built at initialisation");
        let k = Knowledge { precise: r.precise, sigma: r.sigma, health: r.health, fallback: r.fallback.as_ref() };
        let s = r.s;
        g.step_monitored(plant, t, &s, &k);
        for note in &g.log {
            if note.warning {
                ctx.log_warning(&note.text);
            } else {
                ctx.log_info(&note.text);
            }
        }
        self.write(v, &s);
        Ok(())
    }
}

impl FmuModel for GuidanceModel {
    const MODEL_IDENTIFIER: &'static str = "RendezvousGuidance";
    const MODEL_NAME: &'static str = "RendezvousGuidance";
    const DESCRIPTION: &'static str = "Energy-optimal 6-DOF direct guidance and control (SQP, FER4BP shooting), closed loop on navigation estimates, Colagrossi et al. 2021 sections 3 and 5.1";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 7200.0, 1.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Self { layout: layout(), plant: None, guidance: None, nav: NavState::default(), rates: Rates::default() }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        let cfg = Self::config(v, &l)?;
        let mode = v.integer(l.nav_source);
        if !(1..=3).contains(&mode) {
            return Err(err(format!("nav.source = {mode}: must be 1 (vision), 2 (radiometric) or 3 (automatic)")));
        }
        let (range_in, range_out) = (v.real(l.range_in), v.real(l.range_out));
        if !(range_in >= 0.0 && range_in.is_finite()) {
            return Err(err(format!("nav.range_in = {range_in}: must be finite and ≥ 0")));
        }
        if !(range_out >= range_in && range_out.is_finite()) {
            return Err(err(format!(
                "nav.range_out = {range_out}: must be finite and ≥ nav.range_in = {range_in} (the hysteresis band)"
            )));
        }
        let tau = v.real(l.rate_tau);
        if !(tau >= 0.0 && tau.is_finite()) {
            return Err(err(format!("rate.tau = {tau} s: must be finite and ≥ 0")));
        }
        self.rates = Rates { tau, ..Rates::default() };
        // Automatic mode starts on the radiometric estimate (far range); the handover rule applies from t = 0.
        let used = if mode == 1 { Source::Vision } else { Source::Radiometric };
        let scale_max = v.real(l.thrust_scale_max);
        if !(scale_max > 0.0 && scale_max < 1.0) {
            return Err(err(format!("thrust.scale_max = {scale_max}: must be in (0, 1)")));
        }
        self.nav =
            NavState { mode, handover: Handover { range_in, range_out }, used, scale_max, ..NavState::default() };
        self.plant = Some(Self::build_plant(v, &l, ctx)?);
        self.guidance = Some(Guidance::new(cfg, 0.0).map_err(guidance_err)?);
        self.advance(v, 0.0, ctx).map_err(|e| match e {
            FmuError::Discard(m) | FmuError::Error(m) => err(format!("initial inputs: {m}")),
        })
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        self.advance(v, t + h, ctx)
    }

    fn restored(&mut self, v: &Values, ctx: &mut Context) -> Result<(), FmuError> {
        if self.plant.is_none() && self.guidance.is_some() {
            self.plant = Some(Self::build_plant(v, &self.layout, ctx)?);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rate that changes only by the known angular acceleration is followed exactly (no lag), whatever τ.
    #[test]
    fn rate_smoother_follows_the_known_rate_change_without_lag() {
        let (w0, alpha) = (Vector3::new(1e-3, -2e-4, 5e-4), Vector3::new(2e-6, 1e-6, -3e-6));
        let mut s = RateSmoother::default();
        let mut worst: f64 = 0.0;
        for k in 0..=2000 {
            let t = k as f64;
            let truth = w0 + alpha * t;
            let a = if k == 0 { Vector3::zeros() } else { alpha };
            worst = worst.max((s.update(t, &truth, &a, 100.0) - truth).amax());
        }
        assert!(worst < 1e-15, "lag {worst} rad/s");
    }

    /// On white noise σ, the output noise is σ √(k/(2 − k)) at k = Δt/τ (first-order filter), here k = 0.01:
    /// 20 000 samples give the standard deviation to ~1 % (10 % allowed); τ = 0 passes the samples through.
    #[test]
    fn rate_smoother_reduces_white_noise_as_a_first_order_filter() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, StandardNormal};
        let sigma = 2.9e-5;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let (mut s, mut raw) = (RateSmoother::default(), RateSmoother::default());
        let (mut sum2, mut n) = (0.0, 0usize);
        for k in 0..21_000 {
            let m = Vector3::from_fn(|_, _| {
                sigma * <StandardNormal as Distribution<f64>>::sample(&StandardNormal, &mut rng)
            });
            let w = s.update(k as f64, &m, &Vector3::zeros(), 100.0);
            assert_eq!(raw.update(k as f64, &m, &Vector3::zeros(), 0.0), m);
            if k >= 1000 {
                sum2 += w.norm_squared();
                n += 3;
            }
        }
        let (got, want) = ((sum2 / n as f64).sqrt(), sigma * (0.01f64 / 1.99).sqrt());
        assert!((got / want - 1.0).abs() < 0.1, "output sigma {got:e} vs {want:e}");
    }
    use cislunar::ephemeris::bundled_path;
    use nalgebra::UnitQuaternion;

    /// Composes absolute attitudes, builds the 26-state the radiometric source plans from, and checks it against
    /// the plant's own `relative` (the δq, δω the dynamics FMU outputs as rel.dq, rel.dw) and against the
    /// absolute state it came from; the vision path fed the plant's relative attitude gives the same state.
    #[test]
    fn radiometric_state_matches_the_plants_relative_attitude() {
        let q_t = UnitQuaternion::from_euler_angles(0.3, -0.7, 1.9);
        let q_c = UnitQuaternion::from_euler_angles(-1.1, 0.4, 0.25);
        let (w_t, w_c) = (Vector3::new(1e-3, -2e-3, 4e-4), Vector3::new(-3e-3, 5e-4, 2e-3));
        let (x, xdot) = (Vector3::new(120.0, -40.0, 75.0), Vector3::new(0.02, 0.01, -0.05));
        let mut target = [0.0; 13];
        target[..3].copy_from_slice(&[1.0e6, -2.0e6, -6.9e7]);
        target[3..6].copy_from_slice(&[30.0, 10.0, -5.0]);
        target[6..10].copy_from_slice(to_xyzw(&q_t).as_slice());
        target[10..13].copy_from_slice(w_t.as_slice());
        let mut truth = State::zeros();
        truth.rows_mut(0, 13).copy_from_slice(&target);
        truth.fixed_rows_mut::<3>(idx::X).copy_from(&x);
        truth.fixed_rows_mut::<3>(idx::XDOT).copy_from(&xdot);
        truth.fixed_rows_mut::<4>(idx::Q_C).copy_from(&to_xyzw(&q_c));
        truth.fixed_rows_mut::<3>(idx::W_C).copy_from(&w_c);

        let eph = Arc::new(Ephemeris::from_file(&bundled_path()).unwrap());
        let plant = Plant::new(
            Model::Fer4bp,
            DEFAULT_EPOCH,
            eph,
            cislunar::spacecraft::default_spacecraft(0),
            cislunar::spacecraft::default_spacecraft(1),
            cislunar_rendezvous::scenario::switches(),
        )
        .unwrap();
        let rel = plant.relative(0.0, &truth, &Default::default());

        let built = radiometric_state(&target, &x, &xdot, &to_xyzw(&q_c), &w_c);
        let rel_built = plant.relative(0.0, &built, &Default::default());
        assert!(rel_built.dq.angle_to(&rel.dq) < 1e-15, "dq {:?} vs plant {:?}", rel_built.dq, rel.dq);
        assert!((rel_built.dw - rel.dw).amax() < 1e-17, "dw {:?} vs plant {:?}", rel_built.dw, rel.dw);
        assert!((built - truth).amax() < 1e-15, "built state {built:?} vs {truth:?}");
        // The vision path with the plant's relative attitude reaches the same absolute state.
        let via_vision = estimated_state(&target, &x, &xdot, &to_xyzw(&rel.dq), &rel.dw);
        assert!((via_vision - truth).amax() < 1e-15);
    }

    #[test]
    fn handover_is_hysteretic_on_the_estimated_range_and_the_validity_flags() {
        let h = Handover { range_in: 250.0, range_out: 300.0 };
        let (v, r) = (Source::Vision, Source::Radiometric);
        // Radiometric → vision only below range_in with vision valid (or radiometric not valid).
        assert_eq!(h.next(r, true, true, 260.0).0, r);
        assert_eq!(h.next(r, false, true, 100.0).0, r);
        let (to, why) = h.next(r, true, true, 249.0);
        assert_eq!(to, v);
        assert!(why.unwrap().contains("249.000 m < nav.range_in 250"));
        assert_eq!(h.next(r, true, false, 1000.0).0, v);
        // Vision → radiometric: vision invalid, or beyond range_out with radiometric valid; not inside the band.
        assert_eq!(h.next(v, true, true, 280.0).0, v);
        assert_eq!(h.next(v, true, false, 400.0).0, v);
        let (to, why) = h.next(v, true, true, 301.0);
        assert_eq!(to, r);
        assert!(why.unwrap().contains("301.000 m > nav.range_out 300"));
        assert_eq!(h.next(v, false, false, f64::NAN), (r, Some("vis.valid is false".into())));
        // A range crossing back and forth inside the band changes nothing.
        let mut s = r;
        let mut n = 0;
        for range in [320.0, 260.0, 240.0, 260.0, 290.0, 260.0, 240.0, 310.0, 290.0] {
            let (next, why) = h.next(s, true, true, range);
            n += why.is_some() as usize;
            s = next;
        }
        assert_eq!((s, n), (r, 2), "one handover in at 240 m, one out at 310 m");
    }
}
