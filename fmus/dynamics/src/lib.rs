//! CislunarDynamics: the 6-DOF cislunar plant of target and chaser (paper §2, eqs. 1–12) as an FMI 2.0
//! Co-Simulation model. The physics is [`cislunar::plant`]; this crate maps it to the FMU's variables
//! (interface and conventions in this folder's readme.md) and the thin FMI adapter is `fmu.rs`.

use cislunar::attitude::{from_xyzw, to_xyzw};
use cislunar::constants::DEFAULT_EPOCH;
use cislunar::cr3bp::{NRHO_7D, NRHO_9_2};
use cislunar::ephemeris::Ephemeris;
use cislunar::frames::{body_to_lvlh, lvlh_flipped};
use cislunar::integrate::Dop853;
use cislunar::plant::{idx, tolerances, AttitudeHold, Control, Model, Plant, State, Switches, N};
use cislunar::transition::{read_binary, NodeTrajectory};
use cislunar_fmu_params::craft::CraftParams;
use cislunar_fmu_params::ephemeris_path;
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, Str, TableBuilder, Values, Variable};
use nalgebra::{Vector3, Vector4};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub mod execution;
#[cfg(feature = "export")]
mod fmu;

use execution::Execution;

/// Value references of one spacecraft's parameters, inputs and outputs.
#[derive(Debug, Clone, Copy)]
struct CraftVars {
    params: CraftParams,
    u_a: [Real; 3],
    u_alpha: [Real; 3],
    u_dv: [Real; 3],
    u_dv_count: Int,
    r: [Real; 3],
    v: [Real; 3],
    q: [Real; 4],
    w: [Real; 3],
    dv_total: Real,
    shadow: Real,
}

/// Value references of the whole interface (positions in the variable table).
#[derive(Debug, Clone, Copy)]
struct Layout {
    epoch: Real,
    model: Int,
    ephemeris_file: Str,
    enable: [Bool; 5],
    rtol: Real,
    atol: [Real; 4],
    target_orbit: Int,
    target_trajectory_file: Str,
    target_r0: [Real; 3],
    target_v0: [Real; 3],
    target_q0: [Real; 4],
    target_w0: [Real; 3],
    target_att_init: Int,
    acs_mode: Int,
    acs_omega: Real,
    acs_zeta: Real,
    chaser_init_frame: Int,
    chaser_x0_lvlh: [Real; 3],
    chaser_v0_lvlh: [Real; 3],
    chaser_r0: [Real; 3],
    chaser_v0: [Real; 3],
    chaser_att_init: Int,
    chaser_q0: [Real; 4],
    chaser_w0: [Real; 3],
    exec_sigma_mag: Real,
    exec_sigma_point: Real,
    exec_seed: Int,
    exec_stream: Int,
    crafts: [CraftVars; 2],
    rel_x: [Real; 3],
    rel_xdot: [Real; 3],
    rel_x_lvlh: [Real; 3],
    rel_v_lvlh: [Real; 3],
    rel_dq: [Real; 4],
    rel_dw: [Real; 3],
    rel_range: Real,
    rel_range_rate: Real,
    h_ctrl: [Real; 3],
    h_ctrl_total: Real,
    dv_applied: [Real; 3],
    f_ng: [Real; 3],
    burns: Int,
    acs_torque: [Real; 3],
    acs_h_total: Real,
    earth_r: [Real; 3],
    sun_r: [Real; 3],
}

const TARGET: usize = 0;
const CHASER: usize = 1;

fn craft_io(t: &mut TableBuilder, name: &str) -> ([Real; 3], [Real; 3], [Real; 3], Int) {
    let a = t.input_reals(
        &format!("{name}.u.a"),
        [0.0; 3],
        Some("m/s2"),
        "control acceleration, MCI axes (held over the step)",
    );
    let alpha = t.input_reals(
        &format!("{name}.u.alpha"),
        [0.0; 3],
        Some("rad/s2"),
        "control angular acceleration, body axes (held over the step)",
    );
    let dv = t.input_reals(
        &format!("{name}.u.dv"),
        [0.0; 3],
        Some("m/s"),
        "impulsive velocity change, MCI axes, applied when u.dv_count changes",
    );
    let count = t.input_integer(
        &format!("{name}.u.dv_count"),
        0,
        "impulse counter: each change applies u.dv at the start of the next step",
    );
    (a, alpha, dv, count)
}

fn craft_outputs(t: &mut TableBuilder, name: &str) -> ([Real; 3], [Real; 3], [Real; 4], [Real; 3], Real, Real) {
    (
        t.output_reals(&format!("{name}.r"), Some("m"), "position, Moon-centred J2000"),
        t.output_reals(&format!("{name}.v"), Some("m/s"), "velocity, Moon-centred J2000"),
        t.output_reals(&format!("{name}.q"), None, "attitude quaternion q_IB (body to inertial), scalar last"),
        t.output_reals(&format!("{name}.w"), Some("rad/s"), "angular velocity, body axes"),
        t.output_real(
            &format!("{name}.dv_total"),
            Some("m/s"),
            "accumulated delta-v: integral of |u.a| plus the sum of the applied impulses' magnitudes",
        ),
        t.output_real(&format!("{name}.shadow"), None, "sunlit fraction (1 = full Sun, 0 = umbra)"),
    )
}

/// Builds the variable table and the layout from one description, so the two cannot drift.
fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let epoch = t.param_real("epoch", DEFAULT_EPOCH, Some("s"), "scenario epoch at t = 0, TDB seconds past J2000");
    let model = t.param_integer("model", 3, "dynamical model: 1 CR3BP, 2 ER3BP, 3 FER4BP");
    t.with_min_max(model, 1.0, 3.0);
    let ephemeris_file = t.param_string("ephemeris_file", "", "SPK type-2 kernel path; empty = bundled DE421 excerpt");
    let enable = [
        t.param_boolean("enable.sun_gravity", true, "Sun third-body gravity (FER4BP)"),
        t.param_boolean("enable.srp", true, "solar radiation pressure force (FER4BP)"),
        t.param_boolean("enable.eclipse", true, "Earth and Moon shadow on SRP"),
        t.param_boolean("enable.gravity_gradient", true, "gravity-gradient torques"),
        t.param_boolean("enable.srp_torque", true, "SRP torque from the centre-of-pressure offset"),
    ];
    let rtol = t.param_real("rtol", 1e-12, None, "integrator relative tolerance");
    let atol = [
        t.param_real("atol.r", 1e-6, Some("m"), "integrator absolute tolerance, positions"),
        t.param_real("atol.v", 1e-9, Some("m/s"), "integrator absolute tolerance, velocities"),
        t.param_real("atol.q", 1e-13, None, "integrator absolute tolerance, quaternions"),
        t.param_real("atol.w", 1e-14, Some("rad/s"), "integrator absolute tolerance, body rates"),
    ];
    let target_orbit = t.param_integer(
        "target.orbit",
        1,
        "initial target state: 1 = 9:2 NRHO apolune, 2 = 7.0 d NRHO apolune, 3 = FER4BP trajectory file at the epoch, 0 = target.r0/target.v0",
    );
    t.with_min_max(target_orbit, 0.0, 3.0);
    let target_trajectory_file = t.param_string(
        "target.trajectory_file",
        "",
        "patch-point file of an ephemeris NRHO (harness design nrho: target.bin), used when target.orbit = 3",
    );
    let target_r0 = t.param_reals("target.r0", [0.0; 3], Some("m"), "initial target position, MCI (target.orbit = 0)");
    let target_v0 =
        t.param_reals("target.v0", [0.0; 3], Some("m/s"), "initial target velocity, MCI (target.orbit = 0)");
    let target_q0 =
        t.param_reals("target.q0", [0.0, 0.0, 0.0, 1.0], None, "initial target q_IB, scalar last (att_init = 0)");
    let target_w0 = t.param_reals("target.w0", [0.0; 3], Some("rad/s"), "initial target body rate (att_init = 0)");
    let target_att_init = t.param_integer(
        "target.att_init",
        0,
        "initial target attitude: 0 = target.q0/target.w0, 1 = LVLH turned 180 deg about V-bar, with the LVLH angular velocity",
    );
    t.with_min_max(target_att_init, 0.0, 1.0);
    let acs_mode = t.param_integer(
        "target.acs.mode",
        0,
        "target attitude control: 0 = free, 1 = PD hold of LVLH turned 180 deg about V-bar",
    );
    t.with_min_max(acs_mode, 0.0, 1.0);
    let acs_omega =
        t.param_real("target.acs.omega", 0.01, Some("rad/s"), "target attitude control closed-loop natural frequency");
    let acs_zeta = t.param_real("target.acs.zeta", 0.7, None, "target attitude control closed-loop damping ratio");
    let tp = CraftParams::declare(&mut t, TARGET);
    let chaser_init_frame =
        t.param_integer("chaser.init_frame", 0, "chaser initial state: 0 = relative in LVLH, 1 = MCI");
    t.with_min_max(chaser_init_frame, 0.0, 1.0);
    let chaser_x0_lvlh = t.param_reals(
        "chaser.x0_lvlh",
        [-1000.0, 0.0, 0.0],
        Some("m"),
        "initial relative position in LVLH (V-bar, H-bar, R-bar)",
    );
    let chaser_v0_lvlh = t.param_reals(
        "chaser.v0_lvlh",
        [0.0; 3],
        Some("m/s"),
        "initial relative velocity seen in the rotating LVLH frame",
    );
    let chaser_r0 =
        t.param_reals("chaser.r0", [0.0; 3], Some("m"), "initial chaser position, MCI (chaser.init_frame = 1)");
    let chaser_v0 =
        t.param_reals("chaser.v0", [0.0; 3], Some("m/s"), "initial chaser velocity, MCI (chaser.init_frame = 1)");
    let chaser_att_init = t.param_integer(
        "chaser.att_init",
        0,
        "chaser initial attitude: 0 = aligned and synchronised with the target, 1 = chaser.q0/chaser.w0",
    );
    t.with_min_max(chaser_att_init, 0.0, 1.0);
    let chaser_q0 =
        t.param_reals("chaser.q0", [0.0, 0.0, 0.0, 1.0], None, "initial chaser q_IB, scalar last (att_init = 1)");
    let chaser_w0 = t.param_reals("chaser.w0", [0.0; 3], Some("rad/s"), "initial chaser body rate (att_init = 1)");
    let cp = CraftParams::declare(&mut t, CHASER);
    let exec_sigma_mag = t.param_real(
        "exec.sigma_mag",
        0.005,
        None,
        "chaser impulse magnitude error, relative, 1 sigma (paper section 5.1.1: 0.5 %)",
    );
    let exec_sigma_point = t.param_real(
        "exec.sigma_point",
        0.0,
        Some("rad"),
        "chaser impulse pointing error per axis perpendicular to the impulse, 1 sigma",
    );
    let exec_seed = t.param_integer("exec.seed", 1, "seed of the ChaCha8 generator of the impulse execution errors");
    let exec_stream =
        t.param_integer("exec.stream", 0, "ChaCha8 stream of the impulse execution errors (one per Monte Carlo run)");
    let tio = craft_io(&mut t, "target");
    let cio = craft_io(&mut t, "chaser");
    let to = craft_outputs(&mut t, "target");
    let co = craft_outputs(&mut t, "chaser");
    let craft = |params: CraftParams,
                 io: ([Real; 3], [Real; 3], [Real; 3], Int),
                 o: ([Real; 3], [Real; 3], [Real; 4], [Real; 3], Real, Real)| CraftVars {
        params,
        u_a: io.0,
        u_alpha: io.1,
        u_dv: io.2,
        u_dv_count: io.3,
        r: o.0,
        v: o.1,
        q: o.2,
        w: o.3,
        dv_total: o.4,
        shadow: o.5,
    };
    let layout = Layout {
        epoch,
        model,
        ephemeris_file,
        enable,
        rtol,
        atol,
        target_orbit,
        target_trajectory_file,
        target_r0,
        target_v0,
        target_q0,
        target_w0,
        target_att_init,
        acs_mode,
        acs_omega,
        acs_zeta,
        chaser_init_frame,
        chaser_x0_lvlh,
        chaser_v0_lvlh,
        chaser_r0,
        chaser_v0,
        chaser_att_init,
        chaser_q0,
        chaser_w0,
        exec_sigma_mag,
        exec_sigma_point,
        exec_seed,
        exec_stream,
        crafts: [craft(tp, tio, to), craft(cp, cio, co)],
        rel_x: t.output_reals("rel.x", Some("m"), "relative position chaser - target, MCI axes (eq. 5)"),
        rel_xdot: t.output_reals("rel.xdot", Some("m/s"), "relative velocity, MCI axes and derivative"),
        rel_x_lvlh: t.output_reals("rel.x_lvlh", Some("m"), "relative position in LVLH (V-bar, H-bar, R-bar)"),
        rel_v_lvlh: t.output_reals("rel.v_lvlh", Some("m/s"), "relative velocity seen in the rotating LVLH frame"),
        rel_dq: t.output_reals("rel.dq", None, "relative quaternion q_T^-1 q_C, scalar last (eq. 7)"),
        rel_dw: t.output_reals("rel.dw", Some("rad/s"), "relative angular velocity in chaser axes (eq. 11)"),
        rel_range: t.output_real("rel.range", Some("m"), "chaser-target distance"),
        rel_range_rate: t.output_real("rel.range_rate", Some("m/s"), "time derivative of the range"),
        h_ctrl: t.output_reals("chaser.h_ctrl", Some("N.m.s"), "integral of J u.alpha, chaser body axes"),
        h_ctrl_total: t.output_real(
            "chaser.h_ctrl_total",
            Some("N.m.s"),
            "angular momentum exchanged by attitude control: integral of |J u.alpha|",
        ),
        dv_applied: t.output_reals(
            "chaser.dv_applied",
            Some("m/s"),
            "last nonzero impulse applied, with its execution errors, MCI axes",
        ),
        f_ng: t.output_reals(
            "chaser.f_ng",
            Some("m/s2"),
            "chaser non-gravitational acceleration, mean over the last step, MCI: u.a as applied plus the step's \
             impulse / h plus SRP (trapezoidal); what an accelerometer senses (readme section Accelerometer truth)",
        ),
        burns: t
            .output_integer("chaser.burns", "number of chaser impulses applied (counter changes with a nonzero u.dv)"),
        acs_torque: t.output_reals(
            "target.acs.torque",
            Some("N.m"),
            "target attitude control torque J alpha_acs, body axes (0 when target.acs.mode = 0)",
        ),
        acs_h_total: t.output_real(
            "target.acs.h_total",
            Some("N.m.s"),
            "angular momentum used by the target attitude control: integral of |J alpha_acs| (trapezoidal over steps)",
        ),
        earth_r: t.output_reals("earth.r", Some("m"), "Earth position relative to the Moon, MCI, as used by the model"),
        sun_r: t.output_reals("sun.r", Some("m"), "Sun position relative to the Moon, MCI (from the ephemeris)"),
    };
    (layout, t.finish())
}

fmi2::variable_table!(Layout, build_table);

/// The dynamics FMU model: parameters are read at initialisation; the state is integrated over each step with
/// inputs held constant (zero-order hold).
#[derive(Clone, Serialize, Deserialize)]
pub struct DynamicsModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    /// Rebuilt from the parameters after deserialisation (holds the loaded ephemeris).
    #[serde(skip)]
    plant: Option<Plant>,
    state: State,
    /// Integrator settings and carried step size (part of the FMU state, so restores step identically).
    ode: Option<Dop853<N>>,
    dv_count: [i32; 2],
    dv_total: [f64; 2],
    h_ctrl: Vector3<f64>,
    h_ctrl_total: f64,
    /// Execution errors of the chaser impulses, with the generator's position.
    exec: Execution,
    burns: i32,
    dv_applied: Vector3<f64>,
    /// `chaser.f_ng`: the chaser's mean non-gravitational acceleration over the last step, MCI.
    f_ng: Vector3<f64>,
    acs_h_total: f64,
}

fn vec3(v: &Values, vrs: &[Real; 3]) -> Vector3<f64> {
    Vector3::from(v.reals(vrs))
}

fn err(msg: impl Into<String>) -> FmuError {
    FmuError::Error(msg.into())
}

impl DynamicsModel {
    fn build_plant(v: &Values, l: &Layout, resources: Option<&Path>) -> Result<Plant, FmuError> {
        let model = match v.integer(l.model) {
            1 => Model::Cr3bp,
            2 => Model::Er3bp,
            3 => Model::Fer4bp,
            m => return Err(err(format!("model = {m}: must be 1 (CR3BP), 2 (ER3BP) or 3 (FER4BP)"))),
        };
        let path = ephemeris_path(v.string(l.ephemeris_file), resources);
        let eph = Ephemeris::from_file(&path).map_err(|e| err(format!("ephemeris_file '{}': {e}", path.display())))?;
        let [sun_gravity, srp, eclipse, gravity_gradient, srp_torque] = l.enable.map(|vr| v.boolean(vr));
        let switches = Switches { sun_gravity, srp, eclipse, gravity_gradient, srp_torque };
        let target = l.crafts[TARGET].params.read(v, "target")?;
        let chaser = l.crafts[CHASER].params.read(v, "chaser")?;
        let epoch = v.real(l.epoch);
        let mut plant = Plant::new(model, epoch, Arc::new(eph), target, chaser, switches)
            .map_err(|e| err(format!("epoch = {epoch} s TDB: {e} (ephemeris_file '{}')", path.display())))?;
        plant.target_acs = Self::target_acs(v, l)?;
        Ok(plant)
    }

    /// The target's attitude control from `target.acs.*` (readme §Target attitude control).
    fn target_acs(v: &Values, l: &Layout) -> Result<Option<AttitudeHold>, FmuError> {
        let (omega, zeta) = (v.real(l.acs_omega), v.real(l.acs_zeta));
        if !(omega > 0.0 && omega.is_finite()) {
            return Err(err(format!("target.acs.omega = {omega} rad/s: must be finite and > 0")));
        }
        if !(zeta > 0.0 && zeta.is_finite()) {
            return Err(err(format!("target.acs.zeta = {zeta}: must be finite and > 0")));
        }
        match v.integer(l.acs_mode) {
            0 => Ok(None),
            1 => Ok(Some(AttitudeHold { omega, zeta })),
            m => Err(err(format!("target.acs.mode = {m}: must be 0 (free) or 1 (hold LVLH turned about V-bar)"))),
        }
    }

    /// The impulse execution-error model from `exec.*` (readme §Burn execution errors).
    fn execution(v: &Values, l: &Layout) -> Result<Execution, FmuError> {
        let (mag, point) = (v.real(l.exec_sigma_mag), v.real(l.exec_sigma_point));
        if !(0.0..1.0).contains(&mag) {
            return Err(err(format!("exec.sigma_mag = {mag}: must be in [0, 1) (relative 1-sigma error)")));
        }
        if !(0.0..std::f64::consts::FRAC_PI_2).contains(&point) {
            return Err(err(format!("exec.sigma_point = {point} rad: must be in [0, pi/2)")));
        }
        let (seed, stream) = (v.integer(l.exec_seed), v.integer(l.exec_stream));
        if seed < 0 || stream < 0 {
            return Err(err(format!("exec.seed = {seed}, exec.stream = {stream}: must be >= 0")));
        }
        Ok(Execution::new(mag, point, seed as u64, stream as u64))
    }

    fn integrator(v: &Values, l: &Layout) -> Result<Dop853<N>, FmuError> {
        let rtol = v.real(l.rtol);
        if !(rtol > 0.0 && rtol < 1e-2) {
            return Err(err(format!("rtol = {rtol}: must be in (0, 1e-2)")));
        }
        let names = ["atol.r", "atol.v", "atol.q", "atol.w"];
        let atol = l.atol.map(|vr| v.real(vr));
        if let Some(i) = atol.iter().position(|a| !(*a > 0.0)) {
            return Err(err(format!("{} = {}: must be > 0", names[i], atol[i])));
        }
        Ok(Dop853::new(tolerances(rtol, atol)))
    }

    fn unit_quaternion(v: &Values, vrs: &[Real; 4], name: &str) -> Result<Vector4<f64>, FmuError> {
        let q = Vector4::from(v.reals(vrs));
        if !(q.norm() > 1e-6) {
            return Err(err(format!("{name} = {q:?}: quaternion norm must be > 0")));
        }
        Ok(to_xyzw(&from_xyzw(&q)))
    }

    /// Initial 26-state from the parameters (readme: `target.orbit`, `chaser.init_frame`, `chaser.att_init`).
    fn initial_state(v: &Values, l: &Layout, p: &Plant) -> Result<State, FmuError> {
        let (r_t, v_t) = match v.integer(l.target_orbit) {
            1 => p.synodic.to_mci(0.0, &NRHO_9_2.state()),
            2 => p.synodic.to_mci(0.0, &NRHO_7D.state()),
            3 => Self::trajectory_state(v.string(l.target_trajectory_file), p)?,
            0 => {
                let r = vec3(v, &l.target_r0);
                if !(r.norm() > cislunar::constants::R_MOON) {
                    return Err(err(format!(
                        "target.r0 = {r:?}: must lie outside the Moon (|r| > 1737.4 km) when target.orbit = 0"
                    )));
                }
                (r, vec3(v, &l.target_v0))
            }
            o => return Err(err(format!("target.orbit = {o}: must be 0, 1, 2 or 3"))),
        };
        let mut s = State::zeros();
        s.fixed_rows_mut::<3>(idx::R_T).copy_from(&r_t);
        s.fixed_rows_mut::<3>(idx::V_T).copy_from(&v_t);
        let u_t = Control { a: vec3(v, &l.crafts[TARGET].u_a), alpha: Vector3::zeros() };
        let (q_t, w_t) = match v.integer(l.target_att_init) {
            0 => (Self::unit_quaternion(v, &l.target_q0, "target.q0")?, vec3(v, &l.target_w0)),
            1 => {
                // The body axes are LVLH's with y and z reversed, so body_to_lvlh maps the LVLH rate to body axes.
                let lvlh = p.lvlh(0.0, &s, &u_t);
                (to_xyzw(&lvlh_flipped(&lvlh)), body_to_lvlh(&lvlh.omega))
            }
            a => return Err(err(format!("target.att_init = {a}: must be 0 (target.q0/w0) or 1 (LVLH flipped)"))),
        };
        s.fixed_rows_mut::<4>(idx::Q_T).copy_from(&q_t);
        s.fixed_rows_mut::<3>(idx::W_T).copy_from(&w_t);
        let (x, xdot) = match v.integer(l.chaser_init_frame) {
            0 => p.lvlh(0.0, &s, &u_t).from_lvlh(&vec3(v, &l.chaser_x0_lvlh), &vec3(v, &l.chaser_v0_lvlh)),
            1 => (vec3(v, &l.chaser_r0) - r_t, vec3(v, &l.chaser_v0) - v_t),
            f => return Err(err(format!("chaser.init_frame = {f}: must be 0 (LVLH) or 1 (MCI)"))),
        };
        s.fixed_rows_mut::<3>(idx::X).copy_from(&x);
        s.fixed_rows_mut::<3>(idx::XDOT).copy_from(&xdot);
        let (q_c, w_c) = match v.integer(l.chaser_att_init) {
            0 => (q_t, w_t),
            1 => (Self::unit_quaternion(v, &l.chaser_q0, "chaser.q0")?, vec3(v, &l.chaser_w0)),
            a => return Err(err(format!("chaser.att_init = {a}: must be 0 (aligned) or 1 (chaser.q0/w0)"))),
        };
        s.fixed_rows_mut::<4>(idx::Q_C).copy_from(&q_c);
        s.fixed_rows_mut::<3>(idx::W_C).copy_from(&w_c);
        Ok(s)
    }

    /// Target MCI state at the epoch on a continuous FER4BP trajectory (the ephemeris transition of the NRHO,
    /// issue 3), propagated from the patch point before the epoch.
    fn trajectory_state(file: &str, p: &Plant) -> Result<(Vector3<f64>, Vector3<f64>), FmuError> {
        let named = |e: String| err(format!("target.trajectory_file '{file}': {e}"));
        if file.is_empty() {
            return Err(err("target.orbit = 3 needs target.trajectory_file"));
        }
        let (nodes, srp) = read_binary(Path::new(file)).map_err(named)?;
        let trajectory = NodeTrajectory::new(nodes, p.ephemeris.clone(), srp).map_err(|e| named(e.to_string()))?;
        let s = trajectory.state_at(p.epoch).map_err(named)?;
        Ok((s.fixed_rows::<3>(0).into_owned(), s.fixed_rows::<3>(3).into_owned()))
    }

    fn controls(&self, v: &Values) -> [Control; 2] {
        self.layout.crafts.map(|c| Control { a: vec3(v, &c.u_a), alpha: vec3(v, &c.u_alpha) })
    }

    /// The target ACS torque J α_acs (body axes) in the current state at time `t` (zero when the target is free).
    fn acs_torque(&self, t: f64, u_t: &Control) -> Vector3<f64> {
        let p = self.plant.as_ref().expect("plant built at initialisation");
        p.target_acs_alpha(t, &self.state, u_t).map_or_else(Vector3::zeros, |a| p.target.inertia * a)
    }

    /// The chaser's SRP acceleration in the current state at time `t` (MCI; zero when the model has none).
    fn chaser_srp(&self, t: f64) -> Vector3<f64> {
        let p = self.plant.as_ref().expect("plant built at initialisation");
        let s = &self.state;
        let r_c = s.fixed_rows::<3>(idx::R_T) + s.fixed_rows::<3>(idx::X);
        p.srp(&r_c, &p.chaser, &p.bodies(t))
    }

    fn write_outputs(&self, v: &mut Values, t: f64) {
        let (l, p, s) = (&self.layout, self.plant.as_ref().expect("plant built at initialisation"), &self.state);
        let [u_t, _] = self.controls(v);
        let r_t = s.fixed_rows::<3>(idx::R_T).into_owned();
        let x = s.fixed_rows::<3>(idx::X).into_owned();
        let xdot = s.fixed_rows::<3>(idx::XDOT).into_owned();
        let r_c = r_t + x;
        let v_c = s.fixed_rows::<3>(idx::V_T) + xdot;
        let b = p.bodies(t);
        let rows = |i: usize| -> [f64; 3] { s.fixed_rows::<3>(i).into_owned().into() };
        let rows4 = |i: usize| -> [f64; 4] { s.fixed_rows::<4>(i).into_owned().into() };
        for (c, r, vel, q, w, dv) in [
            (
                &l.crafts[TARGET],
                r_t,
                s.fixed_rows::<3>(idx::V_T).into_owned(),
                idx::Q_T,
                idx::W_T,
                self.dv_total[TARGET],
            ),
            (&l.crafts[CHASER], r_c, v_c, idx::Q_C, idx::W_C, self.dv_total[CHASER]),
        ] {
            v.set_reals(&c.r, r.into());
            v.set_reals(&c.v, vel.into());
            v.set_reals(&c.q, rows4(q));
            v.set_reals(&c.w, rows(w));
            v.set_real(c.dv_total, dv);
            v.set_real(c.shadow, p.sunlit(&r, &b));
        }
        let rel = p.relative(t, s, &u_t);
        v.set_reals(&l.rel_x, x.into());
        v.set_reals(&l.rel_xdot, xdot.into());
        v.set_reals(&l.rel_x_lvlh, rel.x_lvlh.into());
        v.set_reals(&l.rel_v_lvlh, rel.v_lvlh.into());
        v.set_reals(&l.rel_dq, to_xyzw(&rel.dq).into());
        v.set_reals(&l.rel_dw, rel.dw.into());
        v.set_real(l.rel_range, rel.range);
        v.set_real(l.rel_range_rate, rel.range_rate);
        v.set_reals(&l.h_ctrl, self.h_ctrl.into());
        v.set_real(l.h_ctrl_total, self.h_ctrl_total);
        v.set_reals(&l.dv_applied, self.dv_applied.into());
        v.set_reals(&l.f_ng, self.f_ng.into());
        v.set_integer(l.burns, self.burns);
        v.set_reals(&l.acs_torque, self.acs_torque(t, &u_t).into());
        v.set_real(l.acs_h_total, self.acs_h_total);
        v.set_reals(&l.earth_r, b.earth.into());
        v.set_reals(&l.sun_r, b.sun.into());
    }
}

impl FmuModel for DynamicsModel {
    const MODEL_IDENTIFIER: &'static str = "CislunarDynamics";
    const MODEL_NAME: &'static str = "CislunarDynamics";
    const DESCRIPTION: &'static str =
        "6-DOF coupled orbit-attitude dynamics of a target on a lunar NRHO and a chaser (CR3BP, ER3BP, FER4BP with SRP and gravity gradient), Colagrossi et al. 2021 section 2";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 86_400.0, 60.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        Self {
            layout: layout(),
            plant: None,
            state: State::zeros(),
            ode: None,
            dv_count: [0; 2],
            dv_total: [0.0; 2],
            h_ctrl: Vector3::zeros(),
            h_ctrl_total: 0.0,
            exec: Execution::new(0.0, 0.0, 0, 0),
            burns: 0,
            dv_applied: Vector3::zeros(),
            f_ng: Vector3::zeros(),
            acs_h_total: 0.0,
        }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = &self.layout;
        let plant = Self::build_plant(v, l, ctx.resources())?;
        self.ode = Some(Self::integrator(v, l)?);
        self.exec = Self::execution(v, l)?;
        self.state = Self::initial_state(v, l, &plant)?;
        self.dv_count = l.crafts.map(|c| v.integer(c.u_dv_count));
        self.dv_total = [0.0; 2];
        self.h_ctrl = Vector3::zeros();
        self.h_ctrl_total = 0.0;
        self.burns = 0;
        self.dv_applied = Vector3::zeros();
        self.f_ng = Vector3::zeros();
        self.acs_h_total = 0.0;
        self.plant = Some(plant);
        self.write_outputs(v, 0.0);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout;
        let mut dv_chaser = Vector3::zeros();
        for (k, c) in l.crafts.iter().enumerate() {
            let count = v.integer(c.u_dv_count);
            if count != self.dv_count[k] {
                let commanded = vec3(v, &c.u_dv);
                // x = r_C − r_T: a target impulse changes the target velocity and the relative velocity.
                let mut add = |i: usize, d: Vector3<f64>| {
                    let new = self.state.fixed_rows::<3>(i) + d;
                    self.state.fixed_rows_mut::<3>(i).copy_from(&new);
                };
                let dv = if k == TARGET {
                    add(idx::V_T, commanded);
                    add(idx::XDOT, -commanded);
                    commanded
                } else {
                    let dv = self.exec.apply(&commanded);
                    add(idx::XDOT, dv);
                    dv_chaser = dv;
                    if commanded != Vector3::zeros() {
                        self.burns += 1;
                        self.dv_applied = dv;
                    }
                    dv
                };
                self.dv_total[k] += dv.norm();
                self.dv_count[k] = count;
            }
        }
        let [u_t, u_c] = self.controls(v);
        let torque0 = self.acs_torque(t, &u_t).norm();
        let plant = self.plant.as_ref().expect("plant built at initialisation");
        let srp0 = self.chaser_srp(t);
        let ode = self.ode.as_mut().expect("integrator built at initialisation");
        self.state = plant
            .propagate(ode, t, &self.state, t + h, &u_t, &u_c)
            .map_err(|e| FmuError::Discard(format!("step from t = {t} s by h = {h} s failed: {e}")))?;
        self.f_ng = u_c.a + dv_chaser / h + (srp0 + self.chaser_srp(t + h)) * 0.5;
        self.dv_total[TARGET] += u_t.a.norm() * h;
        self.dv_total[CHASER] += u_c.a.norm() * h;
        let dh = plant.chaser.inertia * u_c.alpha * h;
        self.h_ctrl += dh;
        self.h_ctrl_total += dh.norm();
        self.acs_h_total += 0.5 * (torque0 + self.acs_torque(t + h, &u_t).norm()) * h;
        self.write_outputs(v, t + h);
        Ok(())
    }

    fn restored(&mut self, v: &Values, ctx: &mut Context) -> Result<(), FmuError> {
        if self.plant.is_none() && self.ode.is_some() {
            self.plant = Some(Self::build_plant(v, &self.layout, ctx.resources())?);
        }
        Ok(())
    }
}
