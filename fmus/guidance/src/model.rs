//! RendezvousGuidance as an FMI 2.0 Co-Simulation model: parameters → [`Config`], inputs (target state,
//! navigation estimate or truth) → [`Guidance::step`] → commands. Interface in this folder's readme.md.
//!
//! Timing (Gauss-Seidel order dynamics → camera → navigation → guidance): a step t → t + h reads inputs that
//! already hold values at t + h, and writes the commands the plant holds over [t + h, t + 2h]; initialisation
//! plans from the inputs at t = 0.

use cislunar::constants::DEFAULT_EPOCH;
use cislunar::docking::{Docking, FAS_RADIUS};
use cislunar::ephemeris::Ephemeris;
use cislunar::plant::{idx, Model, Plant, State};
use cislunar_fmu_params::craft::CraftParams;
use cislunar_fmu_params::ephemeris_path;
use cislunar_rendezvous::guidance::{estimated_state, Config, Guidance, Phase, Status};
use cislunar_rendezvous::nlp::AttitudeForm;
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
    tof: [Real; 4],
    hp2_x: [Real; 3],
    hp2_v: [Real; 3],
    port_t: [Real; 3],
    port_c: [Real; 3],
    axis_t: [Real; 3],
    tuning: Tuning<Real>,
    form: Int,
    sizes: Sizes<Int>,
    a_max: Real,
    alpha_max: Real,
    nav_source: Int,
    nav_range: Real,
    target: [Real; 13],
    est: [[Real; 3]; 2],
    est_dq: [Real; 4],
    est_dw: [Real; 3],
    truth: [[Real; 3]; 2],
    truth_dq: [Real; 4],
    truth_dw: [Real; 3],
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
    using_estimate: Bool,
    pred_x: [Real; 3],
    pred_xdot: [Real; 3],
    pred_dq: [Real; 4],
    dock_err: [Real; 3],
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
    Tuning, 9 { fas, v_max, corridor, replan, min_horizon, cam_factor, cam_dv, cam_miss, seed }
);
named_array!(
    /// The integer settings, in the order of `INT_NAMES`.
    Sizes, 6 { poly_degree, fourier_order, bound_nodes, path_nodes, starts, max_iter }
);

/// Names and defaults of the real settings ([`Tuning`] field order).
const REAL_NAMES: [(&str, f64, Option<&str>, &str); 9] = [
    (
        "fas",
        FAS_RADIUS,
        Some("m"),
        "final-approach sphere: HP3 puts the chaser port this far from the target port along the docking axis",
    ),
    ("v_max", 0.1, Some("m/s"), "speed limit inside the FAS (final-translation path constraint)"),
    ("corridor", 1.0, Some("m"), "final-translation corridor radius about the docking axis"),
    ("replan", 120.0, Some("s"), "replanning interval of the closed loop"),
    ("min_horizon", 30.0, Some("s"), "no replanning when less than this remains of a phase"),
    ("cam.factor", 1.5, None, "CAM when the speed or corridor limit is exceeded by this factor"),
    ("cam.dv", 0.2, Some("m/s"), "CAM impulse away from the target (after cancelling the relative velocity)"),
    ("cam.miss", 1.0, Some("m"), "CAM when a final-translation replan fails and the last plan misses the port by more"),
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
        "phases in order: 1 close range continuous, 2 closing, 3 final translation, 4 impulsive close range",
    );
    let tof_default = Config::default().tof;
    let tof = std::array::from_fn(|k| {
        t.param_real(&format!("tof.phase{}", k + 1), tof_default[k], Some("s"), "time of flight of the phase")
    });
    let hp2_x =
        t.param_reals("hp2.x_lvlh", [-1000.0, 0.0, 0.0], Some("m"), "HP2 (end of phases 1 and 4), LVLH position");
    let hp2_v = t.param_reals("hp2.v_lvlh", [0.0; 3], Some("m/s"), "HP2 velocity seen in LVLH");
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
        2,
        "relative state used: 0 truth inputs, 1 navigation estimate, 2 estimate within nav.range else truth",
    );
    t.with_min_max(nav_source, 0.0, 2.0);
    let nav_range =
        t.param_real("nav.range", 250.0, Some("m"), "range below which nav.source = 2 uses the vision estimate");
    let tr = t.input_reals("target.r", [0.0, 0.0, -7.0e7], Some("m"), "target position, MCI");
    let tv = t.input_reals("target.v", [0.0; 3], Some("m/s"), "target velocity, MCI");
    let tq = t.input_reals("target.q", [0.0, 0.0, 0.0, 1.0], None, "target q_IB, scalar last");
    let tw = t.input_reals("target.w", [0.0; 3], Some("rad/s"), "target body rate");
    let target: [Real; 13] = [&tr[..], &tv, &tq, &tw].concat().try_into().expect("13 target inputs");
    let est = [
        t.input_reals("est.x", [0.0, 0.0, -200.0], Some("m"), "navigation estimate of x = r_C - r_T, MCI"),
        t.input_reals("est.xdot", [0.0; 3], Some("m/s"), "navigation estimate of xdot, MCI"),
    ];
    let est_dq =
        t.input_reals("est.dq", [0.0, 0.0, 0.0, 1.0], None, "navigation estimate of dq = q_T^-1 q_C, scalar last");
    let est_dw = t.input_reals("est.dw", [0.0; 3], Some("rad/s"), "navigation estimate of dw_C, chaser axes");
    let truth = [
        t.input_reals("truth.x", [0.0, 0.0, -200.0], Some("m"), "true x (guidance-only runs, nav.source 0/2)"),
        t.input_reals("truth.xdot", [0.0; 3], Some("m/s"), "true xdot"),
    ];
    let truth_dq = t.input_reals("truth.dq", [0.0, 0.0, 0.0, 1.0], None, "true dq");
    let truth_dw = t.input_reals("truth.dw", [0.0; 3], Some("rad/s"), "true dw_C");
    let layout = Layout {
        epoch,
        ephemeris_file,
        crafts,
        sequence,
        tof,
        hp2_x,
        hp2_v,
        port_t,
        port_c,
        axis_t,
        tuning,
        form,
        sizes,
        a_max,
        alpha_max,
        nav_source,
        nav_range,
        target,
        est,
        est_dq,
        est_dw,
        truth,
        truth_dq,
        truth_dw,
        u_a: t.output_reals("u.a", Some("m/s2"), "commanded chaser acceleration, MCI (held over the next step)"),
        u_alpha: t.output_reals("u.alpha", Some("rad/s2"), "commanded chaser angular acceleration, chaser body axes"),
        u_dv: t.output_reals("u.dv", Some("m/s"), "latest commanded impulse, MCI"),
        u_dv_count: t.output_integer("u.dv_count", "impulse counter (the plant applies u.dv when it changes)"),
        phase: t.output_integer("phase", "current phase: 1..4 as phase.sequence, 0 sequence done, 5 after a CAM"),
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
        using_estimate: t
            .output_boolean("nav.used", "the last step planned from the navigation estimate (false: truth)"),
        pred_x: t.output_reals("pred.x", Some("m"), "predicted x at the end of the current plan, MCI"),
        pred_xdot: t.output_reals("pred.xdot", Some("m/s"), "predicted xdot at the end of the current plan, MCI"),
        pred_dq: t.output_reals("pred.dq", None, "predicted dq at the end of the current plan"),
        dock_err: [
            t.output_real("dock.err_pos", Some("m"), "port-to-port distance from the relative state used"),
            t.output_real("dock.err_vel", Some("m/s"), "port-to-port relative speed"),
            t.output_real(
                "dock.err_att",
                Some("rad"),
                "attitude error angle of dq from the docking attitude (aligned)",
            ),
        ],
    };
    (layout, t.finish())
}

/// The layout and the table, built once per process.
fn table() -> &'static (Layout, Vec<Variable>) {
    static TABLE: std::sync::OnceLock<(Layout, Vec<Variable>)> = std::sync::OnceLock::new();
    TABLE.get_or_init(build_table)
}

fn layout() -> Layout {
    table().0.clone()
}

fn err(msg: String) -> FmuError {
    FmuError::Error(msg)
}

/// The guidance library's errors at the FMI boundary: fmi2Error with the error's message.
fn guidance_err(e: GuidanceError) -> FmuError {
    FmuError::Error(e.to_string())
}

/// The guidance model: the sequencer state and its internal FER4BP model (rebuilt after a state restore).
#[derive(Clone, Serialize, Deserialize)]
pub struct GuidanceModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    #[serde(skip)]
    plant: Option<Plant>,
    guidance: Option<Guidance>,
    nav_source: i32,
    nav_range: f64,
    using_estimate: bool,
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
            docking: Docking { port_t: v3(&l.port_t), port_c: v3(&l.port_c), axis_t: v3(&l.axis_t) },
            fas: r.fas,
            v_max: r.v_max,
            corridor: r.corridor,
            replan: r.replan,
            min_horizon: r.min_horizon,
            cam_factor: r.cam_factor,
            cam_dv: r.cam_dv,
            cam_miss: r.cam_miss,
            form,
            bound_nodes: n.bound_nodes,
            path_nodes: n.path_nodes,
            starts: n.starts,
            seed: r.seed as u64,
            max_iter: n.max_iter,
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

    /// The 26-state the guidance plans from, with the check that every input used is finite.
    fn inputs(&mut self, v: &Values) -> Result<State, FmuError> {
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
        let q = Vector4::new(target[6], target[7], target[8], target[9]);
        if !(q.norm() > 0.5) {
            return Err(FmuError::Discard(format!("input target.q = {q:?}: not a unit quaternion")));
        }
        let truth_x = Vector3::from_column_slice(&finite(&l.truth[0], "truth.x")?);
        let use_est = match self.nav_source {
            0 => false,
            1 => true,
            _ => truth_x.norm() <= self.nav_range,
        };
        let (pre, xs, dq, dw) =
            if use_est { ("est", &l.est, &l.est_dq, &l.est_dw) } else { ("truth", &l.truth, &l.truth_dq, &l.truth_dw) };
        let x = Vector3::from_column_slice(&finite(&xs[0], &format!("{pre}.x"))?);
        let xdot = Vector3::from_column_slice(&finite(&xs[1], &format!("{pre}.xdot"))?);
        let dq = Vector4::from_column_slice(&finite(dq, &format!("{pre}.dq"))?);
        if !(dq.norm() > 0.5) {
            return Err(FmuError::Discard(format!("input {pre}.dq = {dq:?}: not a unit quaternion")));
        }
        let dw = Vector3::from_column_slice(&finite(dw, &format!("{pre}.dw"))?);
        self.using_estimate = use_est;
        Ok(estimated_state(&target, &x, &xdot, &dq, &dw))
    }

    fn write(&self, v: &mut Values, s: &State) {
        let l = &self.layout;
        let g = self.guidance.as_ref().expect("guidance built at initialisation");
        v.set_reals(&l.u_a, g.cmd.a.into());
        v.set_reals(&l.u_alpha, g.cmd.alpha.into());
        v.set_reals(&l.u_dv, g.cmd.dv.into());
        v.set_integer(l.u_dv_count, g.cmd.dv_count);
        v.set_integer(l.phase, g.phase_id());
        v.set_integer(l.status, g.status as i32);
        v.set_integer(l.solves, g.solves as i32);
        v.set_integer(l.failures, g.failures as i32);
        v.set_real(l.dv_used, g.dv_used);
        v.set_boolean(l.using_estimate, self.using_estimate);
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
        let s = self.inputs(v)?;
        let plant = self.plant.as_ref().expect("plant built at initialisation");
        let g = self.guidance.as_mut().expect("guidance built at initialisation");
        g.step(plant, t, &s);
        if let Some(m) = &g.message {
            if g.status == Status::Ok || g.status == Status::Done {
                ctx.log_info(m);
            } else {
                ctx.log_warning(m);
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
        Self { layout: layout(), plant: None, guidance: None, nav_source: 2, nav_range: 250.0, using_estimate: false }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        let cfg = Self::config(v, &l)?;
        self.nav_source = v.integer(l.nav_source);
        if !(0..=2).contains(&self.nav_source) {
            return Err(err(format!("nav.source = {}: must be 0, 1 or 2", self.nav_source)));
        }
        self.nav_range = v.real(l.nav_range);
        if !(self.nav_range >= 0.0) {
            return Err(err(format!("nav.range = {}: must be ≥ 0", self.nav_range)));
        }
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
