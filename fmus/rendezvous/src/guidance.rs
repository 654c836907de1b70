//! The rendezvous sequencer (paper §5.1): phases, closed-loop shrinking-horizon replanning on the navigation
//! estimate, open-loop impulses, and the collision-avoidance manoeuvre (CAM).
//!
//! Phases (ids as on the FMU output `phase`):
//! 1. close range, continuous thrust: HP1 → HP2 (LVLH holding point), attitude free (Table 1: 8.74 m/s, 10 h);
//! 2. closing: → HP3, the chaser port on the docking axis `fas` from the target port, attitude aligned and
//!    synchronised with the target (Table 2: 0.81 m/s, 1 h);
//! 3. final translation: HP3 → docking (ports coincide, aligned), straight corridor along the docking axis and
//!    |v| ≤ `v_max` (Table 2: 0.16 m/s, 1 h);
//! 4. impulsive close range: two-impulse FER4BP transfer to HP2 (`cislunar::targeting`), executed as `u.dv`
//!    impulses at the start and the end of the arc, with TCMs at the fractions `tcm_close` of the TOF
//!    ([`crate::transfer`]; Table 1: 2.78 m/s, 20 h);
//! 7. far range: the same two-impulse transfer from HP0 to HP1 (`hp1`), TCMs at `tcm_far` (§5.1.1, 2.5 d);
//! 8. HP1 hold: coast on the centre manifold for the TOF (no translational command; readme §HP1 hold on why no
//!    station keeping is flown).
//!
//! In phases 7, 8 and 4 the attitude is held aligned and synchronised with the target ([`AttitudeHold`]).
//! Every phase change is an [`Event`] (time, reason, the estimate at the switch) and a log note.
//!
//! Closed loop: each continuous phase is solved at its start and again every `replan` seconds from the current
//! estimate over the remaining time (shrinking horizon), warm-started from the previous plan re-expanded on
//! the new horizon ([`shift`]), until less than `min_horizon` remains. Between replans the plan's profile is
//! applied. A failed replan keeps the last good plan (status [`Status::SolverFailed`]).
//!
//! Hold at HP3: the final translation starts only on a precise relative estimate (the caller's `precise` flag;
//! RendezvousGuidance sets it when it plans from the vision estimate and that is valid, paper §5.1.3: the FAS is
//! entered with < 1 m and 0.1 cm/s of navigation dispersion). When the closing ends without it, the guidance holds
//! HP3 (phase [`PHASE_HOLD`]): the closing problem re-solved every `replan` s over a rolling `hold_horizon`, to HP3
//! at rest and aligned. The final translation starts at the first step with a precise estimate; after
//! `hold_max` s without one the guidance backs off with a CAM.
//!
//! Safety monitor ([`crate::monitor`]): from the KOS inwards (estimated range < `monitor.kos`) in the continuous
//! phases and the HP3 hold, a predicted check (the estimated velocity must not carry the chaser into the FAS
//! faster than `cam_factor · v_max`) and the estimate-trust checks (markers, NIS, covariance, consistency with the
//! known controls); a trip is a CAM (reason [`Reason::Monitor`], logged with the check and its values), flown on
//! the fallback estimate ([`Knowledge::fallback`], the radiometric one) when the vision estimate is untrusted.
//!
//! CAM: in the final translation or inside the FAS sphere (|x| < `fas`; the closing keeps out of it by a path
//! constraint), if the estimated relative speed (target frame) exceeds `cam_factor · v_max`, or
//! in the final translation the lateral distance from the corridor axis exceeds `cam_factor · corridor`, or a
//! final-translation replan fails while the last plan's re-propagated terminal position misses the port by more
//! than `cam_miss`, or inside the docking gate (below): one impulse cancels the relative velocity and adds
//! `cam_dv` radially away from the target.
//!
//! Safe hold and retry ([`crate::recovery`], readme §Safe hold and retry): after the CAM impulse the guidance
//! retreats (phase [`PHASE_CAM`]) on the closing machinery — the energy-optimal NLP of the closing with its
//! terminal point moved to the safe hold point `retry.dist` out along the docking axis (default HP3) and its
//! keep-out radius no larger than the range at the CAM — over `retry.tof` s with shrinking-horizon replans, then
//! holds that point (phase [`PHASE_SAFE_HOLD`]) on rolling `hold_horizon` plans as the HP3 hold does. From the
//! hold the final translation starts again when the estimate is precise and the retry budget allows it
//! ([`RetryConfig::decide`]); otherwise the chaser stays in the safe hold, never uncontrolled. Each decision is
//! an event logged with its criterion values.
//!
//! Docking gate ([`DockGate`]): in the final translation, inside `dock.gate` m of estimated port distance, the
//! estimate's 1σ (position, velocity, attitude) times `dock.sigmas` must be within the docking tolerances, or the
//! guidance backs off with a CAM (reason [`Reason::DockGate`]) and recovers as above.

use crate::attitude_hold::AttitudeHold;
use crate::control::Parametrisation;
use crate::error::{GuidanceError, Value};
use crate::events::{Event, Reason};
use crate::monitor::{Health, Monitor, MonitorConfig, Step};
use crate::nlp::{
    self, AttitudeForm, Corridor, Frame, PathConstraints, PhaseProblem, Solution, SolveOptions, Terminal,
};
use crate::recovery::{Decision, DockGate, Recovery, RetryConfig, Sigma};
use crate::transfer::{self, Guess, Leg};
use cislunar::attitude::from_xyzw;
use cislunar::docking::{Docking, FAS_RADIUS};
use cislunar::plant::{idx, Plant, State};
use nalgebra::{DMatrix, DVector, UnitQuaternion, Vector3, Vector4};
use serde::{Deserialize, Serialize};

/// Phase ids.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    CloseRange = 1,
    Closing = 2,
    Final = 3,
    Impulsive = 4,
    FarRange = 7,
    Hp1Hold = 8,
}

impl Phase {
    /// The sequence phases, in the order of [`Config::tof`].
    pub const ALL: [Phase; 6] =
        [Self::CloseRange, Self::Closing, Self::Final, Self::Impulsive, Self::FarRange, Self::Hp1Hold];

    pub fn from_id(id: i64) -> Result<Self, GuidanceError> {
        Self::ALL.into_iter().find(|p| *p as i64 == id).ok_or(GuidanceError::UnknownPhase { id })
    }

    /// Index into [`Config::tof`].
    pub fn slot(self) -> usize {
        Self::ALL.iter().position(|p| *p == self).expect("every phase is in ALL")
    }

    /// The phases with the attitude hold ([`AttitudeHold`]).
    pub fn holds_attitude(self) -> bool {
        matches!(self, Self::FarRange | Self::Hp1Hold | Self::Impulsive)
    }
}

/// Phase output while idle (sequence finished).
pub const PHASE_DONE: i32 = 0;
/// Phase output at a CAM and during the retreat to the safe hold point that follows it.
pub const PHASE_CAM: i32 = 5;
/// Phase output while holding HP3 for a precise estimate (end of the closing, before the final translation).
pub const PHASE_HOLD: i32 = 6;
/// Phase output while holding the safe hold point after a CAM (waiting to retry, or for good).
pub const PHASE_SAFE_HOLD: i32 = 9;

/// Solver / guidance status (FMU output `status`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Status {
    Ok = 0,
    /// The last solve failed; the previous good plan (if any) is applied.
    SolverFailed = 1,
    /// A collision-avoidance manoeuvre was commanded.
    Cam = 2,
    /// The sequence is finished.
    Done = 3,
}

/// Guidance settings (the FMU's parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Config {
    pub par: Parametrisation,
    pub sequence: Vec<Phase>,
    /// TOF per phase, in the order of [`Phase::ALL`] (ids 1, 2, 3, 4, 7, 8), s.
    pub tof: [f64; 6],
    /// HP2 for phases 1 and 4: LVLH position and velocity seen in LVLH.
    pub hp2_x: Vector3<f64>,
    pub hp2_v: Vector3<f64>,
    /// HP1 for phase 7: LVLH position and velocity seen in LVLH.
    pub hp1_x: Vector3<f64>,
    pub hp1_v: Vector3<f64>,
    /// TCM times of phases 7 and 4 as fractions of the phase TOF ([`crate::transfer::check_fractions`]).
    pub tcm_far: Vec<f64>,
    pub tcm_close: Vec<f64>,
    /// Attitude hold of phases 7, 8 and 4.
    pub att_hold: AttitudeHold,
    pub docking: Docking,
    pub fas: f64,
    pub v_max: f64,
    pub corridor: f64,
    pub replan: f64,
    pub min_horizon: f64,
    pub cam_factor: f64,
    pub cam_dv: f64,
    pub cam_miss: f64,
    /// Rolling horizon of the HP3 hold plans and the longest hold before backing off, s.
    pub hold_horizon: f64,
    /// The closing's keep-out radius is `fas + fas_margin` (its path constraint holds at the nodes only).
    pub fas_margin: f64,
    pub hold_max: f64,
    pub form: AttitudeForm,
    pub bound_nodes: usize,
    pub path_nodes: usize,
    pub starts: usize,
    pub seed: u64,
    pub max_iter: usize,
    /// Safe hold and retry after a CAM.
    pub retry: RetryConfig,
    /// The check of the estimate before the last metres.
    pub gate: DockGate,
    /// The safety monitor on the estimate from the KOS inwards ([`crate::monitor`]).
    pub monitor: MonitorConfig,
}

/// Largest `bound_nodes` and `path_nodes` [`Config::validate`] accepts.
pub const MAX_NODES: usize = 2000;
/// Largest `starts` (multi-start solves per plan) [`Config::validate`] accepts.
pub const MAX_STARTS: usize = 300;
/// Largest `max_iter` (SQP iterations per solve) [`Config::validate`] accepts.
pub const MAX_ITER: usize = 10_000;

impl Default for Config {
    fn default() -> Self {
        Self {
            par: Parametrisation::default(),
            sequence: vec![Phase::Closing, Phase::Final],
            tof: [36_000.0, 3_600.0, 3_600.0, 72_000.0, 216_000.0, 57_600.0],
            hp2_x: Vector3::new(-1000.0, 0.0, 0.0),
            hp2_v: Vector3::zeros(),
            hp1_x: Vector3::new(-100_000.0, 0.0, 0.0),
            hp1_v: Vector3::zeros(),
            tcm_far: vec![0.5, 0.8],
            tcm_close: vec![0.5],
            att_hold: AttitudeHold::default(),
            docking: Docking::default(),
            fas: FAS_RADIUS,
            v_max: 0.1,
            corridor: 1.0,
            replan: 120.0,
            min_horizon: 30.0,
            cam_factor: 1.5,
            cam_dv: 0.2,
            cam_miss: 1.0,
            hold_horizon: 300.0,
            fas_margin: 10.0,
            hold_max: 1800.0,
            form: AttitudeForm::Scalar,
            bound_nodes: 11,
            path_nodes: 12,
            starts: 3,
            seed: 1,
            max_iter: 60,
            retry: RetryConfig::default(),
            gate: DockGate::default(),
            monitor: MonitorConfig::default(),
        }
    }
}

impl Config {
    /// Checks the settings; the error names the parameter.
    pub fn validate(&self) -> Result<(), GuidanceError> {
        self.par.validate()?;
        if self.sequence.is_empty() {
            return Err(GuidanceError::parameter(
                "phase.sequence",
                Value::Text(String::new()),
                "must list at least one phase",
            ));
        }
        for (p, t) in Phase::ALL.iter().zip(&self.tof) {
            if !(*t > 0.0 && t.is_finite()) {
                return Err(GuidanceError::parameter_in(
                    format!("tof.phase{}", *p as i32),
                    *t,
                    "s",
                    "must be finite and > 0",
                ));
            }
        }
        let pos = [
            ("fas", self.fas, Some("m")),
            ("v_max", self.v_max, Some("m/s")),
            ("corridor", self.corridor, Some("m")),
            ("replan", self.replan, Some("s")),
            ("cam.factor", self.cam_factor, None),
            ("cam.miss", self.cam_miss, Some("m")),
            ("hold.horizon", self.hold_horizon, Some("s")),
            ("fas.margin", self.fas_margin, Some("m")),
        ];
        for (name, v, unit) in pos {
            if !(v > 0.0 && v.is_finite()) {
                let unit = unit.map(String::from);
                let reason = "must be finite and > 0".into();
                return Err(GuidanceError::InvalidParameter { name: name.into(), value: v.into(), unit, reason });
            }
        }
        if !(self.min_horizon >= 0.0) {
            return Err(GuidanceError::parameter_in("min_horizon", self.min_horizon, "s", "must be ≥ 0"));
        }
        if !(self.hold_max >= 0.0) {
            return Err(GuidanceError::parameter_in("hold.max", self.hold_max, "s", "must be ≥ 0"));
        }
        if !(self.cam_dv >= 0.0) {
            return Err(GuidanceError::parameter_in("cam.dv", self.cam_dv, "m/s", "must be ≥ 0"));
        }
        // Upper bounds: each node adds rows to the NLP and each start a solve, so an unbounded count allocates or
        // runs without bound (bound_nodes = 2^31 - 1 aborted the FMU on a failed allocation; found by the FMI
        // fuzzer, tests/fuzz). The bounds are 100× the defaults or more.
        for (name, n, max) in [
            ("bound_nodes", self.bound_nodes, MAX_NODES),
            ("path_nodes", self.path_nodes, MAX_NODES),
            ("starts", self.starts, MAX_STARTS),
            ("max_iter", self.max_iter, MAX_ITER),
        ] {
            if n > max {
                return Err(GuidanceError::parameter(name, n, format!("must be ≤ {max}")));
            }
        }
        if !(self.docking.axis_t.norm() > 0.0) {
            return Err(GuidanceError::parameter("dock.axis", self.docking.axis_t, "must be non-zero"));
        }
        for (name, v) in [("dock.port_target", self.docking.port_t), ("dock.port_chaser", self.docking.port_c)] {
            if !v.iter().all(|c| c.is_finite()) {
                return Err(GuidanceError::parameter_in(name, v, "m", "must be finite"));
            }
        }
        for (name, v, unit) in [
            ("hp2.x_lvlh", self.hp2_x, "m"),
            ("hp2.v_lvlh", self.hp2_v, "m/s"),
            ("hp1.x_lvlh", self.hp1_x, "m"),
            ("hp1.v_lvlh", self.hp1_v, "m/s"),
        ] {
            if !v.iter().all(|c| c.is_finite()) {
                return Err(GuidanceError::parameter_in(name, v, unit, "must be finite"));
            }
        }
        transfer::check_fractions("tcm.far", &self.tcm_far)?;
        transfer::check_fractions("tcm.close", &self.tcm_close)?;
        self.retry.validate(self.fas)?;
        self.gate.validate()?;
        self.monitor.validate()?;
        self.att_hold.validate()
    }

    /// The TOF of `phase`, s.
    pub fn tof(&self, phase: Phase) -> f64 {
        self.tof[phase.slot()]
    }

    /// Terminal conditions and path constraints of a continuous phase.
    pub fn phase_problem(&self, phase: Phase, t0: f64, s0: &State, tof: f64) -> PhaseProblem {
        let aligned = Some((UnitQuaternion::identity(), Vector3::zeros()));
        let d = &self.docking;
        let none = PathConstraints { speed_max: None, corridor: None, keep_out: None, nodes: 0 };
        let (terminal, path) = match phase {
            Phase::CloseRange | Phase::Impulsive => {
                (Terminal { frame: Frame::Lvlh, x: self.hp2_x, v: self.hp2_v, attitude: None, form: self.form }, none)
            }
            Phase::FarRange | Phase::Hp1Hold => {
                (Terminal { frame: Frame::Lvlh, x: self.hp1_x, v: self.hp1_v, attitude: None, form: self.form }, none)
            }
            Phase::Closing => (
                Terminal {
                    frame: Frame::TargetBody,
                    x: d.on_axis(self.fas),
                    v: Vector3::zeros(),
                    attitude: aligned,
                    form: self.form,
                },
                // The path constraint holds at the nodes; between two nodes Δt apart an arc at speed v grazing the
                // sphere dips by about (v Δt)²/(8 r) (3.5 m at 0.25 m/s and 300 s), and the CAM arms at the FAS
                // sphere itself (`safety`): hence the margin.
                PathConstraints { keep_out: Some(self.fas + self.fas_margin), nodes: self.path_nodes, ..none },
            ),
            Phase::Final => (
                Terminal {
                    frame: Frame::TargetBody,
                    x: d.on_axis(0.0),
                    v: Vector3::zeros(),
                    attitude: aligned,
                    form: self.form,
                },
                PathConstraints {
                    speed_max: Some(self.v_max),
                    corridor: Some(Corridor { origin: d.on_axis(0.0), axis: d.axis_t, radius: self.corridor }),
                    keep_out: None,
                    nodes: self.path_nodes,
                },
            ),
        };
        PhaseProblem { par: self.par, t0, s0: *s0, tof, tof_free: false, terminal, path, bound_nodes: self.bound_nodes }
    }

    /// The retreat after a CAM and the safe hold: the closing problem from `s0` at `t0` over `tof` to the safe
    /// hold point `retry.dist` out along the docking axis, with the keep-out radius lowered to the current range
    /// when the chaser is inside it (a CAM inside the FAS), so that the plan never comes closer than that.
    pub fn safe_hold_problem(&self, t0: f64, s0: &State, tof: f64) -> PhaseProblem {
        let mut prob = self.phase_problem(Phase::Closing, t0, s0, tof);
        prob.terminal.x = self.docking.on_axis(self.retry.dist);
        let range = s0.fixed_rows::<3>(idx::X).norm();
        prob.path.keep_out = prob.path.keep_out.map(|r| r.min(range));
        prob
    }

    /// Port-to-port docking errors of the 26-state `s` ([`Docking::error`]): (distance m, relative speed m/s,
    /// attitude angle rad of δq from the aligned docking attitude).
    pub fn docking_error(&self, s: &State) -> (f64, f64, f64) {
        let q_t = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
        let q_c = from_xyzw(&s.fixed_rows::<4>(idx::Q_C).into_owned());
        let rows = |i: usize| s.fixed_rows::<3>(i).into_owned();
        let (d, v) = self.docking.error(&rows(idx::X), &rows(idx::XDOT), &q_t, &rows(idx::W_T), &q_c, &rows(idx::W_C));
        (d, v, cislunar::attitude::angle(&(q_t.inverse() * q_c)))
    }

    fn solve_options(&self) -> SolveOptions {
        let mut o = SolveOptions { starts: self.starts, seed: self.seed, ..SolveOptions::default() };
        o.sqp.max_iter = self.max_iter;
        o
    }
}

/// Re-expands the remaining part of plan `p` (from `sigma0`·t_f on) on a new horizon `tf_new`: the
/// translational polynomial exactly (a polynomial stays one of the same degree under an affine change of
/// time), the Fourier part by least squares at 8n samples with the old τ.
pub fn shift(par: &Parametrisation, p: &[f64], sigma0: f64, tf_new: f64) -> Vec<f64> {
    let (tfi, taui) = (par.tf_index(), par.tau_index());
    let tf_old = p[tfi];
    let mut q = p.to_vec();
    q[tfi] = tf_new;
    let lin: Vec<usize> = (0..taui).collect();
    let m = 8 * par.n();
    let mut a = DMatrix::zeros(6 * m, lin.len());
    let mut b = DVector::zeros(6 * m);
    for k in 0..m {
        let t = tf_new * (k as f64 + 0.5) / m as f64;
        let (ja, jr) = par.jacobian(&q, t);
        let (ua, ur) = par.eval(p, sigma0 * tf_old + t);
        for i in 0..3 {
            for (c, &j) in lin.iter().enumerate() {
                a[(6 * k + i, c)] = ja[(i, j)];
                a[(6 * k + 3 + i, c)] = jr[(i, j)];
            }
            b[6 * k + i] = ua[i];
            b[6 * k + 3 + i] = ur[i];
        }
    }
    if let Ok(x) = a.svd(true, true).solve(&b, 1e-14) {
        for (c, &j) in lin.iter().enumerate() {
            q[j] = x[c];
        }
    }
    q
}

/// [`crate::monitor::Health::source`] of the vision estimate.
pub const SOURCE_VISION: i32 = 1;
/// [`crate::monitor::Health::source`] of the radiometric estimate.
pub const SOURCE_RADIOMETRIC: i32 = 2;

/// What the guidance knows about the estimate it plans from at a step.
#[derive(Debug, Clone, Copy)]
pub struct Knowledge<'a> {
    /// The relative estimate is good enough to start the final translation (the HP3 hold).
    pub precise: bool,
    /// The 1σ the docking gate checks.
    pub sigma: Sigma,
    /// The navigation's health of the estimate, which the safety monitor checks.
    pub health: Health,
    /// The estimate a CAM after a trust failure of the vision estimate flies on (the radiometric one).
    pub fallback: Option<&'a State>,
}

/// Commands of one step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Command {
    pub a: Vector3<f64>,
    pub alpha: Vector3<f64>,
    /// Latest impulse and the impulse counter (the dynamics FMU applies `dv` when the counter changes).
    pub dv: Vector3<f64>,
    pub dv_count: i32,
}

/// A log note of one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Note {
    /// Something went wrong (a failed solve, a CAM): logged as a warning.
    pub warning: bool,
    pub text: String,
}

/// Guidance state (what FMU state get/set saves).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Guidance {
    pub cfg: Config,
    /// Index into `cfg.sequence` (== len when done).
    pub stage: usize,
    pub phase_start: f64,
    pub plan: Option<Solution>,
    pub last_solve: Option<f64>,
    pub status: Status,
    /// After a CAM: the retreat and the safe hold (phases 5 and 9).
    pub recovery: Option<Recovery>,
    /// Final translations started again from the safe hold (FMU output `retry.count`).
    pub retries: usize,
    /// [`Guidance::dv_commanded`] just before the first CAM (the retry budget counts from there).
    pub dv_at_cam: Option<f64>,
    pub cmd: Command,
    /// The impulsive transfer in flight (phases 7 and 4).
    pub leg: Option<Leg>,
    /// Start of the HP3 hold, while holding.
    pub hold_since: Option<f64>,
    pub solves: usize,
    pub failures: usize,
    /// Σ|Δv| of the commanded impulses (transfers, TCMs, CAM), m/s.
    pub dv_used: f64,
    /// ∫|a| dt of the commanded acceleration as held between steps, m/s.
    pub dv_continuous: f64,
    /// Time of the last step.
    pub last_t: Option<f64>,
    pub tcms: usize,
    /// Every phase change so far.
    pub events: Vec<Event>,
    /// The safety monitor's memory.
    pub monitor: Monitor,
    /// What happened in the last step (phase events, plans, TCMs, failed solves, CAM), in order.
    pub log: Vec<Note>,
}

impl Guidance {
    pub fn new(cfg: Config, t0: f64) -> Result<Self, GuidanceError> {
        cfg.validate()?;
        Ok(Self {
            cfg,
            stage: 0,
            phase_start: t0,
            plan: None,
            last_solve: None,
            status: Status::Ok,
            recovery: None,
            retries: 0,
            dv_at_cam: None,
            cmd: Command::default(),
            leg: None,
            hold_since: None,
            solves: 0,
            failures: 0,
            dv_used: 0.0,
            dv_continuous: 0.0,
            last_t: None,
            tcms: 0,
            events: Vec::new(),
            monitor: Monitor::default(),
            log: Vec::new(),
        })
    }

    /// Current phase id (0 done, 5 CAM and retreat, 6 HP3 hold, 9 safe hold).
    pub fn phase_id(&self) -> i32 {
        if let Some(r) = &self.recovery {
            if r.holding {
                PHASE_SAFE_HOLD
            } else {
                PHASE_CAM
            }
        } else if self.hold_since.is_some() {
            PHASE_HOLD
        } else {
            self.cfg.sequence.get(self.stage).map_or(PHASE_DONE, |p| *p as i32)
        }
    }

    /// Σ|Δv| commanded: the impulses and ∫|a| dt of the continuous commands, m/s.
    pub fn dv_commanded(&self) -> f64 {
        self.dv_used + self.dv_continuous
    }

    /// ΔV commanded since the first CAM (0 before it), m/s: what the retry budget `retry.dv_max` counts.
    pub fn dv_since_cam(&self) -> f64 {
        self.dv_at_cam.map_or(0.0, |d| self.dv_commanded() - d)
    }

    /// ΔV left of `retry.dv_max` (FMU output `retry.dv_left`): all of it before the first CAM, m/s.
    pub fn retry_dv_left(&self) -> f64 {
        self.cfg.retry.dv_max - self.dv_since_cam()
    }

    /// A closed-loop replan is due at `t`: none made yet in this phase, or `replan` s since the last one.
    fn replan_due(&self, t: f64) -> bool {
        self.last_solve.is_none_or(|l| t - l >= self.cfg.replan - 1e-9)
    }

    fn phase_end(&self) -> Option<f64> {
        self.cfg.sequence.get(self.stage).map(|p| self.phase_start + self.cfg.tof(*p))
    }

    fn info(&mut self, text: String) {
        self.log.push(Note { warning: false, text });
    }

    fn warn(&mut self, text: String) {
        self.log.push(Note { warning: true, text });
    }

    /// Records the change from phase `from` to the current phase at `t`, with the estimate `s` and a detail for
    /// the log.
    fn event(&mut self, t: f64, from: i32, reason: Reason, s: &State, detail: &str) {
        let e = Event {
            t,
            from,
            to: self.phase_id(),
            reason,
            x: s.fixed_rows::<3>(idx::X).into_owned(),
            xdot: s.fixed_rows::<3>(idx::XDOT).into_owned(),
        };
        self.events.push(e);
        let detail = if detail.is_empty() { String::new() } else { format!(": {detail}") };
        let text = format!(
            "t = {t} s: event {}: phase {from} -> {} ({}{detail}); estimate x = [{:.3}, {:.3}, {:.3}] m, \
             xdot = [{:.5}, {:.5}, {:.5}] m/s (MCI)",
            self.events.len(),
            e.to,
            reason.describe(),
            e.x[0],
            e.x[1],
            e.x[2],
            e.xdot[0],
            e.xdot[1],
            e.xdot[2]
        );
        if reason.is_warning() {
            self.warn(text);
        } else {
            self.info(text);
        }
    }

    /// One guidance step at FMU time `t` with the estimated 26-state `s` (target from its own knowledge, chaser
    /// relative state from navigation); `precise` says whether that relative estimate is good enough to start the
    /// final translation (see the HP3 hold in the module docs). Returns the commands to hold until the next step.
    /// `log` lists what happened (phase events, plans, TCMs, failed solves, CAM). The estimate is taken as exact
    /// for the docking gate ([`Guidance::step_with`]).
    pub fn step(&mut self, plant: &Plant, t: f64, s: &State, precise: bool) -> Command {
        self.step_with(plant, t, s, precise, &Sigma::EXACT)
    }

    /// [`Guidance::step`] with the 1σ `sigma` of the relative estimate, which the docking gate checks; no
    /// navigation health: the safety monitor applies its trajectory check only.
    pub fn step_with(&mut self, plant: &Plant, t: f64, s: &State, precise: bool, sigma: &Sigma) -> Command {
        let k = Knowledge { precise, sigma: *sigma, health: Health::UNKNOWN, fallback: None };
        self.step_monitored(plant, t, s, &k)
    }

    /// [`Guidance::step`] with what the navigation says about the estimate `s` ([`Knowledge`]): the docking gate
    /// and the safety monitor ([`crate::monitor`]) check it.
    pub fn step_monitored(&mut self, plant: &Plant, t: f64, s: &State, k: &Knowledge) -> Command {
        let precise = k.precise;
        self.log.clear();
        // The commands held since the last step: the monitor's consistency check propagates the acceleration, and
        // its thrust check compares it (and the impulse counter) with the accelerometer.
        let held = self.cmd;
        if let Some(t0) = self.last_t {
            self.dv_continuous += self.cmd.a.norm() * (t - t0).max(0.0);
        }
        self.last_t = Some(t);
        self.cmd.a = Vector3::zeros();
        self.cmd.alpha = Vector3::zeros();
        if self.stage >= self.cfg.sequence.len() || (self.recovery.is_some() && !self.recover(plant, t, s, k)) {
            self.disarm(t);
            return self.cmd;
        }
        // Phase change at the end of the arc (the arrival impulse of an impulsive phase fires first). The plant
        // applies it at t, at the start of its next step, so the rest of this step (the next phase's first plan)
        // starts from the state after it: planned from the state before, the closing's first plan cancelled the
        // arrival velocity a second time (2.3 m/s planned against 0.8 m/s, `harness run`).
        let mut after = *s;
        if let Some(leg) = self.leg.take_if(|l| t >= l.t1 - 1e-9) {
            self.impulse(leg.dv2);
            self.info(format!("t = {t} s: arrival impulse |Δv| {:.4} m/s", leg.dv2.norm()));
            let mut v = after.fixed_rows_mut::<3>(idx::XDOT);
            v += leg.dv2;
        }
        let s = &after;
        if self.phase_end().is_some_and(|e| t >= e - 1e-9) {
            if self.cfg.sequence.get(self.stage + 1) == Some(&Phase::Final) && !precise {
                return self.hold(plant, t, s, k, &held);
            }
            let from = self.phase_id();
            let (reason, detail) = match self.hold_since.take() {
                Some(t0) => (Reason::PreciseEstimate, format!("precise estimate after {} s holding HP3", t - t0)),
                None => (Reason::TofElapsed, String::new()),
            };
            self.stage += 1;
            self.phase_start = t;
            self.plan = None;
            self.last_solve = None;
            if self.stage >= self.cfg.sequence.len() {
                self.status = Status::Done;
                self.event(t, from, Reason::SequenceDone, s, &detail);
                return self.cmd;
            }
            self.event(t, from, reason, s, &detail);
        }
        let phase = self.cfg.sequence[self.stage];
        if phase.holds_attitude() {
            self.cmd.alpha = self.cfg.att_hold.command(s, self.cfg.par.alpha_max);
        }
        match phase {
            Phase::Impulsive | Phase::FarRange => {
                self.disarm(t);
                self.transfer(plant, t, s, phase);
                return self.cmd;
            }
            Phase::Hp1Hold => {
                self.disarm(t);
                return self.cmd;
            }
            _ => {}
        }
        if self.safety(t, s, phase, k, &held) || (phase == Phase::Final && self.dock_gate(t, s, &k.sigma)) {
            return self.cmd;
        }
        let end = self.phase_end().unwrap_or(t);
        let remaining = end - t;
        let due = self.replan_due(t) && (self.plan.is_none() || remaining >= self.cfg.min_horizon);
        if due && remaining > 0.0 {
            self.replan(plant, phase, t, s, remaining);
        }
        self.apply_plan(t);
        self.cmd
    }

    /// One step of the HP3 hold: the closing problem over the rolling `hold_horizon`, re-solved every `replan`
    /// s; a CAM after `hold_max` s.
    fn hold(&mut self, plant: &Plant, t: f64, s: &State, k: &Knowledge, held: &Command) -> Command {
        if self.hold_since.is_none() {
            let from = self.phase_id();
            self.hold_since = Some(t);
            // A fresh plan on the hold horizon.
            self.last_solve = None;
            let detail = format!(
                "holding HP3: the final translation waits for a precise relative estimate (at most {} s)",
                self.cfg.hold_max
            );
            self.event(t, from, Reason::TofElapsed, s, &detail);
        }
        let since = self.hold_since.unwrap_or(t);
        if t - since > self.cfg.hold_max {
            let why = format!("no precise relative estimate after {} s holding HP3", t - since);
            self.collision_avoidance(t, s, Reason::HoldTimeout, why);
            return self.cmd;
        }
        if self.safety(t, s, Phase::Closing, k, held) {
            return self.cmd;
        }
        if self.replan_due(t) {
            self.replan(plant, Phase::Closing, t, s, self.cfg.hold_horizon);
        }
        self.apply_plan(t);
        self.cmd
    }

    /// The current plan's commands at `t` (left at zero if they are not finite).
    fn apply_plan(&mut self, t: f64) {
        if let Some(plan) = &self.plan {
            let (a, alpha) = nlp::command(&self.cfg.par, plan, t);
            if a.iter().chain(alpha.iter()).all(|v| v.is_finite()) {
                self.cmd.a = a;
                self.cmd.alpha = alpha;
            }
        }
    }

    fn replan(&mut self, plant: &Plant, phase: Phase, t: f64, s: &State, remaining: f64) {
        let prob = self.cfg.phase_problem(phase, t, s, remaining);
        self.solve(plant, phase as i32, &prob, t, s);
    }

    /// Solves `prob` (of phase id `phase`) warm-started from the current plan, which it replaces when feasible.
    fn solve(&mut self, plant: &Plant, phase: i32, prob: &PhaseProblem, t: f64, s: &State) {
        let remaining = prob.tof;
        let warm = self.plan.as_ref().map(|p| {
            let tf_old = p.p[self.cfg.par.tf_index()];
            shift(&self.cfg.par, &p.p, (t - p.t0) / tf_old, remaining)
        });
        self.last_solve = Some(t);
        self.solves += 1;
        match nlp::solve(plant, prob, warm.as_deref(), &self.cfg.solve_options()) {
            Ok(sol) if sol.feasible => {
                self.status = Status::Ok;
                self.plan = Some(sol);
            }
            Ok(sol) => self.solve_failed(
                plant,
                phase,
                t,
                s,
                format!(
                    "{} ({:?} attitude constraint) after {} iterations, defects {:?}",
                    sol.status, sol.form, sol.iterations, sol.defects
                ),
            ),
            Err(e) => self.solve_failed(plant, phase, t, s, e.to_string()),
        }
    }

    fn solve_failed(&mut self, plant: &Plant, phase: i32, t: f64, s: &State, why: String) {
        self.failures += 1;
        self.status = Status::SolverFailed;
        self.warn(format!("t = {t} s: phase {phase} solve failed ({why}); keeping the last plan"));
        if phase != Phase::Final as i32 {
            return;
        }
        let phase = Phase::Final;
        // Would the last plan still dock from here?
        let miss = self.plan.as_ref().and_then(|p| {
            let tfi = self.cfg.par.tf_index();
            let q = shift(&self.cfg.par, &p.p, (t - p.t0) / p.p[tfi], p.t0 + p.p[tfi] - t);
            let prob = self.cfg.phase_problem(phase, t, s, q[tfi]);
            crate::shooting::propagate(plant, &self.cfg.par, &q, t, s, &[], &nlp::shot_tolerances()).ok().map(|shot| {
                let (x_d, _) = nlp::desired(plant, t + q[tfi], &shot.s_f, &prob.terminal);
                (shot.s_f.fixed_rows::<3>(idx::X) - x_d).norm()
            })
        });
        if miss.is_none_or(|m| m > self.cfg.cam_miss) {
            self.collision_avoidance(
                t,
                s,
                Reason::Cam,
                format!("final-translation replan failed and the last plan misses the port by {miss:?} m"),
            );
        }
    }

    /// CAM triggers: the safety monitor from the KOS inwards ([`Guidance::monitor`]), then the speed and
    /// corridor rules inside the FAS; returns true when a CAM was commanded. `held` are the commands held
    /// over the last step.
    fn safety(&mut self, t: f64, s: &State, phase: Phase, k: &Knowledge, held: &Command) -> bool {
        let x: Vector3<f64> = s.fixed_rows::<3>(idx::X).into_owned();
        if self.monitor(t, s, k, held) {
            return true;
        }
        if x.norm() > self.cfg.fas && phase != Phase::Final {
            return false;
        }
        let q_t = from_xyzw(&s.fixed_rows::<4>(idx::Q_T).into_owned());
        let w_i = q_t * s.fixed_rows::<3>(idx::W_T).into_owned();
        let xb = q_t.inverse() * x;
        let vb = q_t.inverse() * (s.fixed_rows::<3>(idx::XDOT) - w_i.cross(&x));
        let limit = self.cfg.cam_factor * self.cfg.v_max;
        if vb.norm() > limit {
            let why = format!("relative speed {:.4} m/s inside the FAS exceeds {limit} m/s", vb.norm());
            self.collision_avoidance(t, s, Reason::Cam, why);
            return true;
        }
        if phase == Phase::Final {
            let a = self.cfg.docking.axis_t.normalize();
            let e = xb - self.cfg.docking.on_axis(0.0);
            let lateral = (e - a * a.dot(&e)).norm();
            if lateral > self.cfg.cam_factor * self.cfg.corridor {
                let why = format!(
                    "lateral distance {lateral:.3} m from the docking axis exceeds {} m",
                    self.cfg.cam_factor * self.cfg.corridor
                );
                self.collision_avoidance(t, s, Reason::Cam, why);
                return true;
            }
        }
        false
    }

    /// The safety monitor ([`crate::monitor`]) when the estimated range is inside `monitor.kos`; returns true when
    /// it tripped and a CAM was commanded: on the fallback estimate (`k.fallback`, the radiometric one) when the
    /// vision estimate failed a trust check, else on the estimate.
    fn monitor(&mut self, t: f64, s: &State, k: &Knowledge, held: &Command) -> bool {
        let x: Vector3<f64> = s.fixed_rows::<3>(idx::X).into_owned();
        let xdot: Vector3<f64> = s.fixed_rows::<3>(idx::XDOT).into_owned();
        let range = x.norm();
        if !Monitor::arms(&self.cfg.monitor, range) {
            self.disarm(t);
            return false;
        }
        if !self.monitor.armed {
            self.monitor.armed = true;
            let checks: Vec<&str> = Monitor::applies(&k.health).iter().map(|c| c.name()).collect();
            self.info(format!(
                "t = {t} s: safety monitor armed at estimated range {range:.3} m < monitor.kos = {} m; checks: {}",
                self.cfg.monitor.kos,
                checks.join(", ")
            ));
        }
        let step = Step { t, x: &x, xdot: &xdot, a: held.a, impulses: held.dv_count, health: &k.health };
        let limit = self.cfg.cam_factor * self.cfg.v_max;
        let Some(trip) = self.monitor.check(&self.cfg.monitor, self.cfg.fas, self.cfg.corridor, limit, &step) else {
            return false;
        };
        let fallback = k.fallback.filter(|_| trip.check.is_trust() && k.health.source == SOURCE_VISION);
        let on = if fallback.is_some() { "the fallback (radiometric) estimate" } else { "the estimate" };
        let why = format!("safety monitor, {}: {}; CAM on {on}", trip.check.name(), trip.detail);
        self.collision_avoidance(t, fallback.unwrap_or(s), Reason::Monitor, why);
        true
    }

    /// The monitor is not armed at this step: its history restarts (logged when it was armed).
    fn disarm(&mut self, t: f64) {
        if self.monitor.armed {
            self.monitor.armed = false;
            self.info(format!("t = {t} s: safety monitor disarmed"));
        }
        self.monitor.reset();
    }

    /// The docking gate of the final translation ([`DockGate::check`]); returns true when it backed off.
    fn dock_gate(&mut self, t: f64, s: &State, sigma: &Sigma) -> bool {
        let Some(why) = self.cfg.gate.check(self.cfg.docking_error(s).0, sigma) else { return false };
        self.collision_avoidance(t, s, Reason::DockGate, why);
        true
    }

    /// The CAM impulse, then the retreat to the safe hold point (phase 5; [`Guidance::recover`]).
    fn collision_avoidance(&mut self, t: f64, s: &State, reason: Reason, why: String) {
        let x: Vector3<f64> = s.fixed_rows::<3>(idx::X).into_owned();
        let v: Vector3<f64> = s.fixed_rows::<3>(idx::XDOT).into_owned();
        let away = if x.norm() > 0.0 { x.normalize() } else { Vector3::z() };
        let from = self.phase_id();
        self.dv_at_cam.get_or_insert(self.dv_commanded());
        self.monitor.reset();
        self.impulse(-v + away * self.cfg.cam_dv);
        let retreat_tof = self.cfg.retry.retreat_tof(self.cfg.docking_error(s).0);
        self.recovery =
            Some(Recovery { cam_t: t, retreat_t0: t, retreat_tof, holding: false, exhausted: false, coasting: false });
        self.hold_since = None;
        self.status = Status::Cam;
        self.plan = None;
        self.last_solve = None;
        self.cmd.a = Vector3::zeros();
        self.cmd.alpha = Vector3::zeros();
        let detail = format!(
            "collision-avoidance manoeuvre: {why}; retreat to the safe hold point {} m out along the docking axis \
             by t = {} s",
            self.cfg.retry.dist,
            t + retreat_tof
        );
        self.event(t, from, reason, s, &detail);
    }

    /// One step after a CAM: the retreat (shrinking-horizon plans to the safe hold point until `retry.tof` has
    /// elapsed), then the safe hold (rolling `hold_horizon` plans) and its retry decision; both coast while the
    /// estimate's velocity 1σ is above `retry.sigma_v` ([`RetryConfig::coasts`]), and the retreat starts again
    /// with its full TOF when the flight resumes. Returns true when a retry
    /// starts: the caller then flies the final translation's first step.
    fn recover(&mut self, plant: &Plant, t: f64, s: &State, k: &Knowledge) -> bool {
        let Some(mut r) = self.recovery else { return false };
        let precise = k.precise;
        let sigma_v = k.health.sigma.vel;
        let coast = self.cfg.retry.coasts(sigma_v);
        if coast != r.coasting {
            r.coasting = coast;
            if !coast {
                // A short remaining TOF would plan a fast arc: the retreat starts again from here.
                r.retreat_t0 = t;
                r.retreat_tof = self.cfg.retry.retreat_tof(self.cfg.docking_error(s).0);
                r.holding = false;
            }
            self.recovery = Some(r);
            // A fresh plan from the re-converged estimate when the flight resumes.
            self.plan = None;
            self.last_solve = None;
            let limit = self.cfg.retry.sigma_v;
            if coast {
                self.warn(format!(
                    "t = {t} s: after the CAM the estimate's velocity 1σ {sigma_v:.3e} m/s > retry.sigma_v = {limit} \
                     m/s: coasting (no thrust) until it has re-converged"
                ));
            } else {
                self.info(format!(
                    "t = {t} s: estimate re-converged (velocity 1σ {sigma_v:.3e} m/s ≤ retry.sigma_v = {limit} m/s): \
                     the retreat and safe hold fly again"
                ));
            }
        }
        if coast {
            return false;
        }
        let remaining = r.retreat_t0 + r.retreat_tof - t;
        if !r.holding && remaining > 0.0 {
            let due = self.replan_due(t) && (self.plan.is_none() || remaining >= self.cfg.min_horizon);
            if due {
                let prob = self.cfg.safe_hold_problem(t, s, remaining);
                self.solve(plant, PHASE_CAM, &prob, t, s);
            }
            self.apply_plan(t);
            return false;
        }
        let spent = self.dv_since_cam();
        if !r.holding {
            r.holding = true;
            self.recovery = Some(r);
            self.last_solve = None;
            let (d, v, _) = self.cfg.docking_error(s);
            let detail = format!(
                "retreat over: estimated port distance {d:.3} m (hold point {} m, FAS {} m), speed {v:.4} m/s; \
                 {} retries made, ΔV since the first CAM {spent:.4} m/s; precise estimate: {precise}",
                self.cfg.retry.dist, self.cfg.fas, self.retries
            );
            self.event(t, PHASE_CAM, Reason::SafeHold, s, &detail);
        }
        let next_final = self.cfg.sequence[self.stage..].iter().position(|p| *p == Phase::Final);
        match (self.cfg.retry.decide(self.retries, spent, precise, next_final.is_some()), next_final) {
            (Decision::Retry(detail), Some(k)) => {
                self.stage += k;
                self.recovery = None;
                self.retries += 1;
                self.phase_start = t;
                self.plan = None;
                self.last_solve = None;
                self.event(t, PHASE_SAFE_HOLD, Reason::Retry, s, &detail);
                return true;
            }
            (Decision::Never(detail), _) if !r.exhausted => {
                r.exhausted = true;
                self.recovery = Some(r);
                let detail = format!("{detail}: keeping the safe hold for good");
                self.event(t, PHASE_SAFE_HOLD, Reason::RetryExhausted, s, &detail);
            }
            _ => {}
        }
        if self.replan_due(t) {
            let prob = self.cfg.safe_hold_problem(t, s, self.cfg.hold_horizon);
            self.solve(plant, PHASE_SAFE_HOLD, &prob, t, s);
        }
        self.apply_plan(t);
        false
    }

    fn impulse(&mut self, dv: Vector3<f64>) {
        self.cmd.dv = dv;
        self.cmd.dv_count += 1;
        self.dv_used += dv.norm();
    }

    /// One step of an impulsive phase ([`crate::transfer`]): the transfer at the phase start, then the TCMs.
    fn transfer(&mut self, plant: &Plant, t: f64, s: &State, phase: Phase) {
        if self.last_solve.is_none() {
            return self.plan_transfer(plant, t, s, phase);
        }
        let Some(leg) = self.leg.as_mut() else { return };
        if !leg.tcm.first().is_some_and(|tc| t >= tc - 1e-9) {
            return;
        }
        leg.tcm.remove(0);
        let (t1, aim) = (leg.t1, leg.aim);
        self.solves += 1;
        match transfer::solve(plant, t, s, t1, &aim, Guess::Zero) {
            Ok(tr) => {
                let (dv1, dv2) = (Vector3::from(tr.dv1), Vector3::from(tr.dv2));
                self.impulse(dv1);
                if let Some(leg) = self.leg.as_mut() {
                    leg.dv2 = dv2;
                }
                self.tcms += 1;
                self.status = Status::Ok;
                self.info(format!(
                    "t = {t} s: phase {} TCM {}: |Δv| {:.4e} m/s; arrival impulse now |Δv| {:.4} m/s at t = {t1} s",
                    phase as i32,
                    self.tcms,
                    dv1.norm(),
                    dv2.norm()
                ));
            }
            Err(why) => {
                self.failures += 1;
                self.status = Status::SolverFailed;
                self.warn(format!("t = {t} s: TCM failed ({why}); keeping the planned arrival impulse"));
            }
        }
    }

    /// The transfer of an impulsive phase from the estimate `s` at its start `t` to its aim point at t + TOF.
    fn plan_transfer(&mut self, plant: &Plant, t: f64, s: &State, phase: Phase) {
        self.last_solve = Some(t);
        self.solves += 1;
        let tof = self.cfg.tof(phase);
        let (x_l, v_l, fractions, guess) = match phase {
            Phase::FarRange => (self.cfg.hp1_x, self.cfg.hp1_v, &self.cfg.tcm_far, Guess::StraightLine),
            _ => (self.cfg.hp2_x, self.cfg.hp2_v, &self.cfg.tcm_close, Guess::Zero),
        };
        let tcm: Vec<f64> = fractions.iter().map(|f| t + f * tof).collect();
        let planned = transfer::aim(plant, t, s, t + tof, &x_l, &v_l)
            .and_then(|aim| transfer::solve(plant, t, s, t + tof, &aim, guess).map(|tr| (aim, tr)));
        match planned {
            Ok((aim, tr)) => {
                self.impulse(Vector3::from(tr.dv1));
                self.info(format!(
                    "t = {t} s: phase {} two-impulse transfer, ΔV {:.4} m/s (|Δv1| {:.4}, |Δv2| {:.4} m/s), \
                     arrival at t = {} s, TCMs at t = {tcm:?} s",
                    phase as i32,
                    tr.dv_total,
                    Vector3::from(tr.dv1).norm(),
                    Vector3::from(tr.dv2).norm(),
                    t + tof
                ));
                self.leg = Some(Leg { t1: t + tof, aim, dv2: Vector3::from(tr.dv2), tcm });
                self.status = Status::Ok;
            }
            Err(why) => {
                self.failures += 1;
                self.status = Status::SolverFailed;
                self.warn(format!("t = {t} s: impulsive transfer failed ({why}); no impulse commanded"));
            }
        }
    }
}

/// Chaser 26-state from the guidance inputs: target absolute state, navigation relative state
/// (x, ẋ in MCI, δq, δω in chaser axes); q_C = q_T ⊗ δq and ω_C = δω + R_TC ω_T (eqs. 7, 11).
pub fn estimated_state(
    target: &[f64; 13],
    x: &Vector3<f64>,
    xdot: &Vector3<f64>,
    dq: &Vector4<f64>,
    dw: &Vector3<f64>,
) -> State {
    let mut s = State::zeros();
    s.rows_mut(0, 13).copy_from_slice(target);
    let q_t = from_xyzw(&Vector4::new(target[6], target[7], target[8], target[9]));
    let dq = from_xyzw(dq);
    let q_c = q_t * dq;
    let w_t = Vector3::new(target[10], target[11], target[12]);
    let w_c = dw + cislunar::relative::target_to_chaser(&dq) * w_t;
    s.fixed_rows_mut::<3>(idx::X).copy_from(x);
    s.fixed_rows_mut::<3>(idx::XDOT).copy_from(xdot);
    s.fixed_rows_mut::<4>(idx::Q_C).copy_from(&cislunar::attitude::to_xyzw(&q_c));
    s.fixed_rows_mut::<3>(idx::W_C).copy_from(&w_c);
    s
}
