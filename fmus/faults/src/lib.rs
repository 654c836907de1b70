//! FaultInjection: scheduled faults inserted in the connections of a co-simulation, as an FMI 2.0 Co-Simulation
//! model. It passes the actuator command (RendezvousGuidance → CislunarDynamics), the camera measurement
//! (StereoCamera → VisionNavigation) and the ground measurements (GroundStations → RadiometricNavigation) through,
//! bit for bit while no fault is active, and alters them as the scheduled faults say while one is. It needs no
//! master feature, so it works in any master. Kinds, timing and interface: this folder's readme.md.

pub mod actuator;
pub mod camera;
pub mod ground;
pub mod schedule;

use actuator::{Command, ImpulseLatch};
use camera::{Frame, Pick};
use cislunar_vision::{MAX_MARKERS, PIXEL_NAMES};
use fmi2::{Bool, Context, FmuError, FmuModel, Int, Real, TableBuilder, ValueRef, Values, Variable};
use ground::{Ground, Link, Track, STATIONS};
use schedule::{Fault, Kind, SlotParams, SLOTS};
use serde::{Deserialize, Serialize};

#[cfg(feature = "export")]
mod fmu;

/// Parameters of one fault slot.
#[derive(Debug, Clone)]
struct SlotVars {
    kind: Int,
    start: Real,
    duration: Real,
    magnitude: Real,
    axis: [Real; 3],
    select: Real,
}

impl SlotVars {
    fn read(&self, v: &Values) -> SlotParams {
        SlotParams {
            kind: v.integer(self.kind),
            start: v.real(self.start),
            duration: v.real(self.duration),
            magnitude: v.real(self.magnitude),
            axis: v.reals(&self.axis),
            select: v.real(self.select),
        }
    }
}

/// The actuator command variables (inputs `cmd.u.*` or outputs `u.*`).
#[derive(Debug, Clone)]
struct CmdVars {
    a: [Real; 3],
    alpha: [Real; 3],
    dv: [Real; 3],
    dv_count: Int,
}

impl CmdVars {
    fn declare_inputs(t: &mut TableBuilder) -> Self {
        CmdVars {
            a: t.input_reals("cmd.u.a", [0.0; 3], Some("m/s2"), "commanded acceleration, MCI axes (guidance u.a)"),
            alpha: t.input_reals(
                "cmd.u.alpha",
                [0.0; 3],
                Some("rad/s2"),
                "commanded angular acceleration, chaser body axes (guidance u.alpha)",
            ),
            dv: t.input_reals("cmd.u.dv", [0.0; 3], Some("m/s"), "commanded impulse, MCI axes (guidance u.dv)"),
            dv_count: t.input_integer("cmd.u.dv_count", 0, "impulse counter (guidance u.dv_count)"),
        }
    }

    /// Outputs, each with its direct feedthrough from `inp`.
    fn declare_outputs(t: &mut TableBuilder, inp: &CmdVars) -> Self {
        let vrs = |h: &[Real]| h.iter().map(|x| x.vr()).collect::<Vec<ValueRef>>();
        let o = CmdVars {
            a: t.output_reals("u.a", Some("m/s2"), "acceleration passed to the plant, MCI axes (faulted: see readme)"),
            alpha: t.output_reals(
                "u.alpha",
                Some("rad/s2"),
                "angular acceleration passed to the plant (never faulted)",
            ),
            dv: t.output_reals("u.dv", Some("m/s"), "impulse passed to the plant, MCI axes (faulted: see readme)"),
            dv_count: t.output_integer("u.dv_count", "impulse counter passed to the plant (always cmd.u.dv_count)"),
        };
        for k in 0..3 {
            t.feedthrough(o.a[k], &vrs(&inp.a));
            t.feedthrough(o.alpha[k], &[inp.alpha[k].vr()]);
            let mut dv = vrs(&inp.dv);
            dv.push(inp.dv_count.vr());
            t.feedthrough(o.dv[k], &dv);
        }
        t.feedthrough(o.dv_count, &[inp.dv_count.vr()]);
        o
    }

    fn read(&self, v: &Values) -> Command {
        Command {
            a: v.reals(&self.a),
            alpha: v.reals(&self.alpha),
            dv: v.reals(&self.dv),
            dv_count: v.integer(self.dv_count),
        }
    }

    fn write(&self, v: &mut Values, c: &Command) {
        v.set_reals(&self.a, c.a);
        v.set_reals(&self.alpha, c.alpha);
        v.set_reals(&self.dv, c.dv);
        v.set_integer(self.dv_count, c.dv_count);
    }
}

/// The camera measurement variables (inputs `cam.*` or outputs with the camera's names).
#[derive(Debug, Clone)]
struct CamVars {
    t: Real,
    z: Vec<[Real; 4]>,
    valid: Vec<Bool>,
    checksum: Int,
}

impl CamVars {
    fn declare(t: &mut TableBuilder, inp: Option<&CamVars>) -> Self {
        let prefix = if inp.is_some() { "" } else { "cam." };
        let tag = match inp {
            None => t.input_real("cam.meas.t", -1.0, Some("s"), "time tag of the camera measurement (camera meas.t)"),
            Some(_) => t.output_real("meas.t", Some("s"), "time tag of the measurement (always cam.meas.t)"),
        };
        let mut z = Vec::with_capacity(MAX_MARKERS);
        let mut valid = Vec::with_capacity(MAX_MARKERS);
        for i in 1..=MAX_MARKERS {
            let zi: [Real; 4] = std::array::from_fn(|k| {
                let name = format!("{prefix}meas[{i}].{}", PIXEL_NAMES[k]);
                match inp {
                    None => t.input_real(&name, 0.0, Some("px"), "camera pixel coordinate of the marker"),
                    Some(_) => {
                        t.output_real(&name, Some("px"), "pixel coordinate of the marker (-1 when made invalid)")
                    }
                }
            });
            let name = format!("{prefix}meas[{i}].valid");
            let vi = match inp {
                None => t.input_boolean(&name, false, "the camera reports the marker as valid"),
                Some(_) => t.output_boolean(&name, "the marker is valid (after the active faults)"),
            };
            z.push(zi);
            valid.push(vi);
        }
        let checksum = match inp {
            None => {
                t.input_integer("cam.markers.checksum", 0, "the camera's marker-map fingerprint (markers.checksum)")
            }
            Some(_) => t.output_integer(
                "markers.checksum",
                "the camera's marker-map fingerprint (always cam.markers.checksum)",
            ),
        };
        let o = CamVars { t: tag, z, valid, checksum };
        if let Some(inp) = inp {
            t.feedthrough(o.t, &[inp.t.vr()]);
            t.feedthrough(o.checksum, &[inp.checksum.vr()]);
            for i in 0..MAX_MARKERS {
                let mut slot: Vec<ValueRef> = inp.z[i].iter().map(|h| h.vr()).collect();
                slot.push(inp.valid[i].vr());
                for &h in &o.z[i] {
                    t.feedthrough(h, &slot);
                }
                t.feedthrough(o.valid[i], &slot);
            }
        }
        o
    }

    fn read(&self, v: &Values) -> Frame {
        Frame {
            t: v.real(self.t),
            z: self.z.iter().map(|h| v.reals(h)).collect(),
            valid: self.valid.iter().map(|h| v.boolean(*h)).collect(),
            checksum: v.integer(self.checksum),
        }
    }

    fn write(&self, v: &mut Values, f: &Frame) {
        v.set_real(self.t, f.t);
        for i in 0..MAX_MARKERS {
            v.set_reals(&self.z[i], f.z[i]);
            v.set_boolean(self.valid[i], f.valid[i]);
        }
        v.set_integer(self.checksum, f.checksum);
    }
}

/// One station slot's measurement variables.
#[derive(Debug, Clone)]
struct TrackVars {
    t: Real,
    station: Int,
    valid: Bool,
    range: Real,
    rate: Real,
}

/// The cross-link measurement variables.
#[derive(Debug, Clone)]
struct LinkVars {
    t: Real,
    valid: Bool,
    range: Real,
    rate: Real,
}

/// The ground measurement variables (inputs `gs.*` or outputs with the GroundStations names).
#[derive(Debug, Clone)]
struct GroundVars {
    tracks: [[TrackVars; STATIONS]; 2],
    xlink: LinkVars,
}

const CRAFTS: [&str; 2] = ["target", "chaser"];

impl GroundVars {
    fn declare(t: &mut TableBuilder, inp: Option<&GroundVars>) -> Self {
        let real = |t: &mut TableBuilder, name: &str, start: f64, unit: &'static str, what: &str| match inp {
            None => t.input_real(&format!("gs.{name}"), start, Some(unit), &format!("{what} (GroundStations output)")),
            Some(_) => t.output_real(name, Some(unit), &format!("{what} (always the gs. input)")),
        };
        let boolean = |t: &mut TableBuilder, name: &str, what: &str| match inp {
            None => t.input_boolean(&format!("gs.{name}"), false, &format!("{what} (GroundStations output)")),
            Some(_) => t.output_boolean(name, &format!("{what} (after the active faults)")),
        };
        let tracks = CRAFTS.map(|s| {
            std::array::from_fn(|k| {
                let n = |f: &str| format!("{s}.meas[{}].{f}", k + 1);
                TrackVars {
                    t: real(t, &n("t"), -1.0, "s", "time tag of the measurement"),
                    station: match inp {
                        None => {
                            t.input_integer(&format!("gs.{}", n("station")), 0, "station id (GroundStations output)")
                        }
                        Some(_) => t.output_integer(&n("station"), "station id (always the gs. input)"),
                    },
                    valid: boolean(t, &n("valid"), "the measurement is valid"),
                    range: real(t, &n("range"), 0.0, "m", "two-way range / 2"),
                    rate: real(t, &n("rate"), 0.0, "m/s", "range rate"),
                }
            })
        });
        let xlink = LinkVars {
            t: real(t, "xlink.t", -1.0, "s", "time tag of the cross-link measurement"),
            valid: boolean(t, "xlink.valid", "the cross-link measurement is valid"),
            range: real(t, "xlink.range", 0.0, "m", "chaser-target range"),
            rate: real(t, "xlink.rate", 0.0, "m/s", "chaser-target range rate"),
        };
        let o = GroundVars { tracks, xlink };
        if let Some(inp) = inp {
            for (oc, ic) in o.tracks.iter().zip(&inp.tracks) {
                for (ot, it) in oc.iter().zip(ic) {
                    t.feedthrough(ot.t, &[it.t.vr()]);
                    t.feedthrough(ot.station, &[it.station.vr()]);
                    t.feedthrough(ot.valid, &[it.valid.vr()]);
                    t.feedthrough(ot.range, &[it.range.vr()]);
                    t.feedthrough(ot.rate, &[it.rate.vr()]);
                }
            }
            t.feedthrough(o.xlink.t, &[inp.xlink.t.vr()]);
            t.feedthrough(o.xlink.valid, &[inp.xlink.valid.vr()]);
            t.feedthrough(o.xlink.range, &[inp.xlink.range.vr()]);
            t.feedthrough(o.xlink.rate, &[inp.xlink.rate.vr()]);
        }
        o
    }

    fn read(&self, v: &Values) -> Ground {
        let track = |h: &TrackVars| Track {
            t: v.real(h.t),
            station: v.integer(h.station),
            valid: v.boolean(h.valid),
            range: v.real(h.range),
            rate: v.real(h.rate),
        };
        let x = &self.xlink;
        Ground {
            tracks: std::array::from_fn(|c| std::array::from_fn(|k| track(&self.tracks[c][k]))),
            xlink: Link { t: v.real(x.t), valid: v.boolean(x.valid), range: v.real(x.range), rate: v.real(x.rate) },
        }
    }

    fn write(&self, v: &mut Values, g: &Ground) {
        for (hc, gc) in self.tracks.iter().zip(&g.tracks) {
            for (h, tr) in hc.iter().zip(gc) {
                v.set_real(h.t, tr.t);
                v.set_integer(h.station, tr.station);
                v.set_boolean(h.valid, tr.valid);
                v.set_real(h.range, tr.range);
                v.set_real(h.rate, tr.rate);
            }
        }
        let x = &self.xlink;
        v.set_real(x.t, g.xlink.t);
        v.set_boolean(x.valid, g.xlink.valid);
        v.set_real(x.range, g.xlink.range);
        v.set_real(x.rate, g.xlink.rate);
    }
}

#[derive(Debug, Clone)]
struct Layout {
    seed: Int,
    slots: Vec<SlotVars>,
    cmd_in: CmdVars,
    cam_in: CamVars,
    gs_in: GroundVars,
    cmd_out: CmdVars,
    cam_out: CamVars,
    gs_out: GroundVars,
    active: Int,
    started: Int,
}

/// Description of `fault[j].kind`: the enumeration.
fn kind_description() -> String {
    let codes: Vec<String> = Kind::ALL.iter().map(|k| format!("{} {}", k.code(), k.name())).collect();
    format!("fault kind: {}", codes.join(", "))
}

fn build_table() -> (Layout, Vec<Variable>) {
    let mut t = TableBuilder::new();
    let seed =
        t.param_integer("seed", 1, "seed of the ChaCha8 draws of the marker and station subsets (stream = slot j)");
    let kind_desc = kind_description();
    let slots = (1..=SLOTS)
        .map(|j| {
            let n = |f: &str| format!("fault[{j}].{f}");
            SlotVars {
                kind: t.param_integer(&n("kind"), 0, &kind_desc),
                start: t.param_real(
                    &n("start"),
                    0.0,
                    Some("s"),
                    "start of the fault window [start, start + duration), FMU time",
                ),
                duration: t.param_real(&n("duration"), 0.0, Some("s"), "length of the fault window (>= 0)"),
                magnitude: t.param_real(
                    &n("magnitude"),
                    0.0,
                    None,
                    "per kind: burn_magnitude relative error (1, scale 1 + magnitude); burn_pointing angle (rad); \
                     thruster_stuck_on acceleration (m/s2); marker_outliers, pixel_bias shift (px); else unused",
                ),
                axis: t.param_reals(
                    &n("axis"),
                    [0.0; 3],
                    None,
                    "direction: burn_pointing rotation axis (its part perpendicular to the burn), thruster_stuck_on \
                     acceleration (MCI), pixel_bias (u, v, 0); else unused",
                ),
                select: t.param_real(
                    &n("select"),
                    1.0,
                    None,
                    "fraction in [0, 1] of the valid markers (marker_outliers, markers_occluded) or of the 3 stations \
                     (ground_loss, ground_and_crosslink_loss) picked by a seeded draw",
                ),
            }
        })
        .collect::<Vec<SlotVars>>();
    for s in &slots {
        t.tunable(s.kind).tunable(s.start).tunable(s.duration).tunable(s.magnitude).tunable(s.select);
        for &a in &s.axis {
            t.tunable(a);
        }
    }
    let cmd_in = CmdVars::declare_inputs(&mut t);
    let cam_in = CamVars::declare(&mut t, None);
    let gs_in = GroundVars::declare(&mut t, None);
    let cmd_out = CmdVars::declare_outputs(&mut t, &cmd_in);
    let cam_out = CamVars::declare(&mut t, Some(&cam_in));
    let gs_out = GroundVars::declare(&mut t, Some(&gs_in));
    let active = t.output_integer("faults.active", "bitmask of the active fault slots (bit j-1 for fault[j])");
    let started =
        t.output_integer("faults.started", "number of faults that have begun (been active at a communication point)");
    (Layout { seed, slots, cmd_in, cam_in, gs_in, cmd_out, cam_out, gs_out, active, started }, t.finish())
}

fmi2::variable_table!(Layout, build_table);

/// Bitmask of the faults in `faults` for which `f` holds.
fn mask(faults: &[Fault], f: impl Fn(&Fault) -> bool) -> u8 {
    faults.iter().filter(|x| f(x)).fold(0, |m, x| m | x.bit())
}

/// The fault-injection model. Everything that decides a later output is in the (serialised) state: the
/// schedule, the activity masks, the impulse latch, the held frame and the drawn subsets.
#[derive(Clone, Serialize, Deserialize)]
pub struct FaultModel {
    #[serde(skip, default = "layout")]
    layout: Layout,
    /// The slot parameters the schedule was built from ([`FaultModel::reschedule`]).
    params: Vec<SlotParams>,
    faults: Vec<Fault>,
    seed: u64,
    /// Slots active at the last communication point.
    active: u8,
    /// Slots that have been active at some communication point.
    begun: u8,
    /// Slots whose window passed without being active at any communication point (warned once).
    skipped: u8,
    latch: ImpulseLatch,
    /// Last camera frame before a frozen-frame window (the last frame while none is active).
    held: Option<Frame>,
    /// Per fault (same order as `faults`): the marker subset, drawn at its first active step with a valid marker.
    marker_picks: Vec<Option<Vec<Pick>>>,
    /// Per fault: the stations lost (subset kinds), drawn at initialisation.
    station_picks: Vec<[bool; STATIONS]>,
}

impl FaultModel {
    /// Reads the slot parameters and rebuilds the schedule where they differ from the ones in use: at
    /// initialisation every slot, in a step the slots the master re-set (the slot parameters are tunable, readme
    /// §Tuning). A changed slot is a new fault: its activity, its marker subset and its station subset start afresh
    /// (the station subset drawn now, as at initialisation); an unchanged slot keeps its state. Nothing of the
    /// schedule is read outside this function, so a schedule set at initialisation and the same schedule set in a
    /// step before its window give the same outputs.
    fn reschedule(&mut self, v: &Values, ctx: &mut Context) -> Result<(), FmuError> {
        let params: Vec<SlotParams> = self.layout.slots.iter().map(|s| s.read(v)).collect();
        if params == self.params {
            return Ok(());
        }
        let mut faults = Vec::new();
        for (j, p) in params.iter().enumerate() {
            if let Some(f) = schedule::validate(j + 1, p).map_err(|e| FmuError::Error(e.to_string()))? {
                faults.push(f);
            }
        }
        let changed = |slot: usize| self.params.get(slot - 1) != Some(&params[slot - 1]);
        let mut marker_picks = Vec::with_capacity(faults.len());
        let mut station_picks = Vec::with_capacity(faults.len());
        for f in &faults {
            let kept = self.faults.iter().position(|g| g.slot == f.slot).filter(|_| !changed(f.slot));
            marker_picks.push(kept.and_then(|k| self.marker_picks[k].clone()));
            station_picks.push(match kept {
                Some(k) => self.station_picks[k],
                None if f.kind.picks_stations() => {
                    let lost = ground::pick_stations(f.select, self.seed, f.slot);
                    let list: Vec<String> = (0..STATIONS).filter(|&k| lost[k]).map(|k| (k + 1).to_string()).collect();
                    ctx.log_info(&format!(
                        "fault[{}] ({}) loses station slots [{}]",
                        f.slot,
                        f.kind.name(),
                        list.join(", ")
                    ));
                    lost
                }
                None => [false; STATIONS],
            });
        }
        let fresh = (1..=SLOTS).filter(|&j| changed(j)).fold(0u8, |m, j| m | 1 << (j - 1));
        (self.active, self.begun, self.skipped) = (self.active & !fresh, self.begun & !fresh, self.skipped & !fresh);
        (self.faults, self.marker_picks, self.station_picks, self.params) =
            (faults, marker_picks, station_picks, params);
        Ok(())
    }

    /// Recomputes every output for the communication point `te` (initialisation: 0; step t → t + h: t + h).
    fn advance(&mut self, v: &mut Values, te: f64, ctx: &mut Context) {
        let l = &self.layout;
        let now = mask(&self.faults, |f| f.active_at(te));
        for f in &self.faults {
            let (b, name, j) = (f.bit(), f.kind.name(), f.slot);
            if now & b != 0 && self.active & b == 0 {
                ctx.log_info(&format!("t = {te} s: fault[{j}] ({name}) starts, window [{}, {}) s", f.start, f.end));
            }
            if now & b == 0 && self.active & b != 0 {
                ctx.log_info(&format!("t = {te} s: fault[{j}] ({name}) ends"));
            }
            if (self.begun | now | self.skipped) & b == 0 && f.end <= te {
                self.skipped |= b;
                ctx.log_warning(&format!(
                    "t = {te} s: fault[{j}] ({name}) window [{}, {}) s contained no communication point: never applied",
                    f.start, f.end
                ));
            }
        }
        self.active = now;
        self.begun |= now;

        // Actuator path.
        let mut cmd = l.cmd_in.read(v);
        let impulse_now = now & mask(&self.faults, |f| f.kind.acts_on_impulse());
        if let Some(m) = self.latch.update(cmd.dv_count, impulse_now) {
            for f in self.faults.iter().filter(|f| f.bit() & m != 0) {
                ctx.log_info(&format!(
                    "t = {te} s: impulse u.dv_count = {} faulted by fault[{}] ({})",
                    cmd.dv_count,
                    f.slot,
                    f.kind.name()
                ));
            }
        }
        let on_impulse = self.latch.mask(cmd.dv_count);
        for f in &self.faults {
            if on_impulse & f.bit() != 0 {
                cmd.dv = actuator::impulse(f, cmd.dv);
            }
            if now & f.bit() != 0 {
                cmd.a = actuator::acceleration(f, cmd.a);
            }
        }
        l.cmd_out.write(v, &cmd);

        // Camera path.
        let mut frame = l.cam_in.read(v);
        let freezing = now & mask(&self.faults, |f| f.kind == Kind::FrozenFrame) != 0;
        // Kept whether or not a frozen frame is scheduled, so that one scheduled later in a step (tuning) holds the
        // same frame as one scheduled at initialisation.
        if !freezing || self.held.is_none() {
            self.held = Some(frame.clone());
        }
        let seed = self.seed;
        for (f, pick) in self.faults.iter().zip(self.marker_picks.iter_mut()) {
            if now & f.bit() != 0 && f.kind.picks_markers() && pick.is_none() && frame.valid.contains(&true) {
                let p = camera::pick_markers(&frame.valid, f.select, seed, f.slot);
                let list: Vec<String> = p.iter().map(|x| (x.marker + 1).to_string()).collect();
                ctx.log_info(&format!(
                    "t = {te} s: fault[{}] ({}) picks markers [{}]",
                    f.slot,
                    f.kind.name(),
                    list.join(", ")
                ));
                *pick = Some(p);
            }
        }
        for (f, pick) in self.faults.iter().zip(&self.marker_picks) {
            if now & f.bit() != 0 {
                camera::apply(f, pick.as_deref().unwrap_or(&[]), self.held.as_ref(), &mut frame);
            }
        }
        l.cam_out.write(v, &frame);

        // Ground path.
        let mut g = l.gs_in.read(v);
        for (f, lost) in self.faults.iter().zip(&self.station_picks) {
            if now & f.bit() != 0 {
                ground::apply(f, lost, &mut g);
            }
        }
        l.gs_out.write(v, &g);

        v.set_integer(l.active, i32::from(now));
        v.set_integer(l.started, self.begun.count_ones() as i32);
    }
}

impl FmuModel for FaultModel {
    const MODEL_IDENTIFIER: &'static str = "FaultInjection";
    const MODEL_NAME: &'static str = "FaultInjection";
    const DESCRIPTION: &'static str = "Scheduled actuator, camera and ground-tracking faults inserted in the connections; exact pass-through when no fault is active";
    const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 100.0, 1.0);

    fn variables() -> Vec<Variable> {
        table().1.clone()
    }

    fn new(_resources: Option<std::path::PathBuf>) -> Self {
        Self {
            layout: layout(),
            params: Vec::new(),
            faults: Vec::new(),
            seed: 0,
            active: 0,
            begun: 0,
            skipped: 0,
            latch: ImpulseLatch::default(),
            held: None,
            marker_picks: Vec::new(),
            station_picks: Vec::new(),
        }
    }

    fn initialize(&mut self, v: &mut Values, ctx: &mut Context) -> Result<(), FmuError> {
        let l = self.layout.clone();
        let seed = v.integer(l.seed);
        if seed < 0 {
            return Err(FmuError::Error(schedule::ParamError::Seed(seed).to_string()));
        }
        self.seed = seed as u64;
        self.params = Vec::new();
        self.faults = Vec::new();
        self.marker_picks = Vec::new();
        self.station_picks = Vec::new();
        self.active = 0;
        self.begun = 0;
        self.skipped = 0;
        self.latch = ImpulseLatch::new(v.integer(l.cmd_in.dv_count));
        self.held = None;
        self.reschedule(v, ctx)?;
        self.advance(v, 0.0, ctx);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, ctx: &mut Context) -> Result<(), FmuError> {
        self.reschedule(v, ctx)?;
        self.advance(v, t + h, ctx);
        Ok(())
    }
}
