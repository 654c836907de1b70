//! Co-simulation master over FMI 2.0 CS FMUs (Gauss-Seidel or Jacobi), with a fixed communication step or a
//! schedule of steps, and per-FMU step multiples (docs/fmi.md §Communication-step schedule, §Master algorithms,
//! §Time axis). It runs one system model, an SSP 1.0 system structure ([`ssp::Ssd`], docs/ssp.md): read from
//! `.ssd`/`.ssp` files, or converted from a JSON system file ([`ssp::convert`]); [`Plan::build`] is the one plan
//! builder. [`load_system`] loads any of the three.
//!
//! JSON system file (paths relative to the file's folder, or to `--fmu-dir` for bare file names):
//! ```json
//! { "algorithm": "gauss-seidel", "step": 1.0, "stop": 3800.0,
//!   "fmus": { "dynamics": { "path": "CislunarDynamics.fmu", "parameters": { "chaser.x0_lvlh": [0, 0, 200] } }, … },
//!   "order": ["dynamics", "camera", "navigation"],
//!   "connections": [ { "from": "dynamics.rel.x", "to": "camera.rel.x" }, … ] }
//! ```
//! A connection end is `<fmu>.<variable>`. If no variable has that exact name, the source name may hold one `*`
//! (any non-empty text, put in place of the `*` of the destination: `camera.meas[*` → `navigation.meas[*` wires
//! the 320 per-marker variables), or, without `*`, stands for its array elements (`dynamics.rel.x` →
//! `camera.rel.x` wires `rel.x[1..3]`). Every matched output needs its destination input, of the same type.
//! Parameter arrays `[a, b, c]` set `name[1]`, `name[2]`, `name[3]`.
//!
//! Communication points: `"step": h` gives 0, h, 2h, …, stop; instead of it, `"schedule": [{"from": 0, "step":
//! 60}, {"from": 345600, "step": 1}, …]` gives windows of steps ([`Grid`]; giving both is an error). Every window
//! and the stop time must be a whole number of its steps, and every point is computed as from + k·step, so the
//! boundaries and stop are hit exactly. An FMU with `"every": n` is stepped at every n-th point from its start
//! (and at stop), from its last point, with the step to the current one; its outputs hold in between.
//!
//! Gauss-Seidel (`"algorithm": "gauss-seidel"`, the default): in each step t → t + h, the FMUs are stepped in
//! `order`; before its step an FMU's inputs are set from the current outputs of their sources, so an FMU earlier
//! in the order supplies values at t + h and a later one values at t. A connection from a later FMU to an earlier
//! one (feedback, e.g. guidance → dynamics commands) therefore delivers the value of the previous step. Jacobi
//! (`"jacobi"`, as libcosim and ecos): every input of the step is set from the outputs at t, then every FMU steps,
//! so every connection delivers values at t.
//!
//! Initialisation is the same under both: the FMUs are initialised in order, each after its inputs were set from
//! the already initialised (earlier) sources; feedback inputs keep their start values until the first step. All
//! FMUs run on system time: an FMU is set up with `fmi2SetupExperiment(startTime = t)` at the communication point
//! t at which it joins (0, or its `"start"`, e.g. a filter started when its sensor sees the target), before any
//! FMU steps from t, and is then stepped with system time. A step an FMU answers with fmi2Discard (or
//! fmi2Pending) stops the run with [`MasterError::Step`], unless the plan rolls back rejected steps
//! ([`Plan::set_rollback`], docs/fmi.md §Step rejection): then the step is retried in halved sub-steps down to a
//! floor. [`System::save`] and [`System::restore`] snapshot a running system ([`Snapshot`], docs/fmi.md §System
//! snapshots).

mod delay;
mod schedule;
mod snapshot;
pub mod ssp;

pub use delay::{ConnectionDelay, Delay};
pub use schedule::{Grid, GridError, Window};
pub use snapshot::Snapshot;
pub use ssp::{load_system, Ssd, SspError};

use crate::fmi::{Causality, FmiError, Fmu, FmuState, Instance, Status, VarType};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A problem with the system file or the co-simulation: which file, which key or FMU, and why.
#[derive(Debug, Clone)]
pub enum MasterError {
    /// The system file cannot be read.
    Read { file: String, reason: String },
    /// The system file is not a JSON system (serde's reason names the key and position).
    Json { file: String, reason: String },
    /// A key of the system file has a bad value (`key` is its JSON path, e.g. `order[1]`).
    Key { file: String, key: String, reason: String },
    /// Connection `index` of the system file cannot be made.
    Connection { file: String, index: usize, from: String, to: String, reason: String },
    /// The system file has no FMU called `name`.
    NoFmu { file: String, name: String },
    /// An FMI call of FMU `fmu` failed (at system time `t`, once the system runs).
    Fmu { fmu: String, t: Option<f64>, source: FmiError },
    /// An SSD, SSV or SSP file is not a system the master runs, or a system does not fit its FMUs.
    Ssp(SspError),
    /// FMU `fmu` did not complete its step from system time `t` by `h` (fmi2Discard or fmi2Pending); `log` holds
    /// its last log lines (the reason it gave). `floor`: the system's rollback floor ([`Plan::set_rollback`]), if
    /// it rolls back rejected steps: then `h` is the last sub-step tried, and halving it again would go below it.
    Step { fmu: String, t: f64, h: f64, status: Status, log: Vec<String>, floor: Option<f64> },
    /// A system snapshot (`origin`: the bytes' source, or the plan's system file) cannot be read or does not fit
    /// the system it is restored into ([`Snapshot`]).
    Snapshot { origin: String, reason: String },
}

impl std::fmt::Display for MasterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MasterError::Read { file, reason } => write!(f, "system file {file}: cannot be read: {reason}"),
            MasterError::Json { file, reason } => write!(f, "system file {file}: {reason}"),
            MasterError::Key { file, key, reason } => write!(f, "system file {file}: {key}: {reason}"),
            MasterError::Connection { file, index, from, to, reason } => {
                write!(f, "system file {file}: connections[{index}] ({from} -> {to}): {reason}")
            }
            MasterError::NoFmu { file, name } => write!(f, "system file {file}: no FMU '{name}'"),
            MasterError::Ssp(e) => write!(f, "system file {e}"),
            MasterError::Fmu { fmu, t: Some(t), source } => write!(f, "FMU '{fmu}' at t = {t} s: {source}"),
            MasterError::Fmu { fmu, t: None, source } => write!(f, "FMU '{fmu}': {source}"),
            MasterError::Snapshot { origin, reason } => write!(f, "snapshot ({origin}): {reason}"),
            MasterError::Step { fmu, t, h, status, log, floor } => {
                write!(f, "FMU '{fmu}' returned {status} from fmi2DoStep at t = {t} s with h = {h} s")?;
                match floor {
                    None => write!(f, " (this system does not roll back rejected steps; the run stops here)")?,
                    Some(m) => write!(
                        f,
                        " (rolled back and retried with the step halved down to the floor min_step = {m} s; the run \
                         stops here)"
                    )?,
                }
                match log.is_empty() {
                    true => write!(f, "; the FMU logged nothing"),
                    false => write!(f, ". FMU log:\n  {}", log.join("\n  ")),
                }
            }
        }
    }
}

impl std::error::Error for MasterError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MasterError::Fmu { source, .. } => Some(source),
            MasterError::Ssp(e) => Some(e),
            _ => None,
        }
    }
}

/// One FMU of the system file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuSpec {
    /// The `.fmu` file: absolute, relative to the system file's folder, or a bare name in `--fmu-dir`.
    pub path: String,
    /// System time (s) at which the FMU is initialised (default 0), a communication point: its
    /// `fmi2SetupExperiment` start time. Before it, it is not stepped and its outputs are not read (their
    /// destinations keep their values).
    #[serde(default)]
    pub start: f64,
    /// Step multiple (default 1): the FMU is stepped at every `every`-th communication point from its start, and
    /// at stop; its outputs hold in between.
    #[serde(default = "one")]
    pub every: usize,
    /// Parameter settings by variable name (an array sets `name[1]`, `name[2]`, …).
    #[serde(default)]
    pub parameters: BTreeMap<String, serde_json::Value>,
}

fn one() -> usize {
    1
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    /// Source `<fmu>.<output>` (or an array name, or a pattern with one `*`).
    pub from: String,
    /// Destination `<fmu>.<input>`.
    pub to: String,
}

/// The master algorithm of a system (docs/fmi.md §Master algorithms).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// FMUs stepped one after the other in `order`, each with inputs from the outputs as they are then.
    #[default]
    GaussSeidel,
    /// Every input of the step t → t + h set from the outputs at t, then every FMU stepped.
    Jacobi,
}

/// The system file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemSpec {
    /// The master algorithm (default Gauss-Seidel).
    #[serde(default)]
    pub algorithm: Algorithm,
    /// Fixed communication step, s (or `schedule`).
    pub step: Option<f64>,
    /// Communication-step schedule (or `step`).
    pub schedule: Option<Vec<Window>>,
    /// Stop time, s.
    pub stop: f64,
    /// The FMUs by name.
    pub fmus: BTreeMap<String, FmuSpec>,
    /// The order: every FMU once (the Gauss-Seidel order; under Jacobi the order of initialisation).
    pub order: Vec<String>,
    /// Output → input connections.
    pub connections: Vec<ConnectionSpec>,
}

/// A scalar start value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl SystemSpec {
    /// Reads and checks a system file (every FMU named in `order` exactly once; `step` or `schedule` with a
    /// [`Grid`] up to `stop`; FMU starts on communication points, step multiples ≥ 1).
    pub fn load(path: &Path) -> Result<SystemSpec, MasterError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| MasterError::Read { file: path.display().to_string(), reason: e.to_string() })?;
        Self::parse(&text, &path.display().to_string())
    }

    /// Parses a system file's text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<SystemSpec, MasterError> {
        let spec: SystemSpec = serde_json::from_str(text)
            .map_err(|e| MasterError::Json { file: origin.to_string(), reason: e.to_string() })?;
        let bad = |key: &str, why: String| MasterError::Key { file: origin.to_string(), key: key.into(), reason: why };
        if !(spec.stop > 0.0 && spec.stop.is_finite()) {
            return Err(bad("stop", format!("{} must be finite and > 0", spec.stop)));
        }
        if let Some((i, w)) = spec.schedule.iter().flatten().enumerate().find(|(_, w)| w.from >= spec.stop) {
            return Err(bad(&format!("schedule[{i}].from"), format!("{} must be < stop ({})", w.from, spec.stop)));
        }
        let grid = spec.grid(origin)?;
        for (i, name) in spec.order.iter().enumerate() {
            if !spec.fmus.contains_key(name) {
                return Err(bad(&format!("order[{i}]"), format!("'{name}' is not a key of \"fmus\"")));
            }
            if spec.order[..i].contains(name) {
                return Err(bad(&format!("order[{i}]"), format!("'{name}' appears twice")));
            }
        }
        if let Some((name, f)) = spec.fmus.iter().find(|(_, f)| !(f.start >= 0.0 && f.start < spec.stop)) {
            return Err(bad(&format!("fmus.{name}.start"), format!("{} must be >= 0 and < stop", f.start)));
        }
        for name in spec.fmus.keys() {
            spec.start_point(name, &grid, origin)?;
        }
        if let Some((name, _)) = spec.fmus.iter().find(|(_, f)| f.every == 0) {
            return Err(bad(&format!("fmus.{name}.every"), "0 must be >= 1".into()));
        }
        if let Some(name) = spec.fmus.keys().find(|n| !spec.order.contains(n)) {
            return Err(bad("order", format!("FMU '{name}' is missing")));
        }
        for (i, c) in spec.connections.iter().enumerate() {
            for (end, s) in [("from", &c.from), ("to", &c.to)] {
                match s.split_once('.') {
                    Some((fmu, var)) if spec.fmus.contains_key(fmu) && !var.is_empty() => {}
                    _ => {
                        return Err(bad(
                            &format!("connections[{i}].{end}"),
                            format!("'{s}' must be <fmu>.<variable> with <fmu> a key of \"fmus\""),
                        ))
                    }
                }
            }
        }
        Ok(spec)
    }

    /// The communication points up to `stop`: the `schedule`'s windows, or one window of `step`; `origin` names
    /// the file in errors.
    pub fn grid(&self, origin: &str) -> Result<Grid, MasterError> {
        let grid = match (self.step, &self.schedule) {
            (Some(step), None) => Grid::new(&[Window { from: 0.0, step }], self.stop, |_| "step".into()),
            (None, Some(windows)) => Grid::new(windows, self.stop, |i| format!("schedule[{i}]")),
            (Some(_), Some(_)) => {
                Err(GridError { key: "step".into(), reason: "give either \"step\" or \"schedule\", not both".into() })
            }
            (None, None) => {
                Err(GridError { key: "step".into(), reason: "missing: give \"step\" or \"schedule\"".into() })
            }
        };
        // A fixed step's window is keyed `step`: its `.step` suffix is the key itself.
        grid.map_err(|GridError { key, reason }| MasterError::Key {
            file: origin.to_string(),
            key: if self.step.is_some() { "step".into() } else { key },
            reason,
        })
    }

    /// The index on `grid` of the point at which FMU `name` starts, `None` if it starts at or after stop (a stop
    /// time a campaign shortened); an error if its start is not a communication point.
    fn start_point(&self, name: &str, grid: &Grid, origin: &str) -> Result<Option<usize>, MasterError> {
        let start = self.fmus[name].start;
        if start >= self.stop {
            return Ok(None);
        }
        grid.index(start).map(Some).ok_or_else(|| MasterError::Key {
            file: origin.to_string(),
            key: format!("fmus.{name}.start"),
            reason: format!("{start} is not a communication point of the step or schedule"),
        })
    }

    /// The `.fmu` file FMU `name` loads: its `path` if absolute, else relative to `base_dir` (the system file's
    /// folder) if that file exists, else in `fmu_dir`.
    pub fn fmu_path(&self, name: &str, base_dir: &Path, fmu_dir: &Path) -> PathBuf {
        let p = PathBuf::from(&self.fmus[name].path);
        if p.is_absolute() {
            p
        } else if base_dir.join(&p).is_file() {
            base_dir.join(&p)
        } else {
            fmu_dir.join(&p)
        }
    }

    /// Expands a JSON parameter into scalar settings (arrays → `name[k]`).
    fn expand(name: &str, v: &serde_json::Value) -> Result<Vec<(String, serde_json::Value)>, String> {
        match v {
            serde_json::Value::Array(a) => {
                Ok(a.iter().enumerate().map(|(k, x)| (format!("{name}[{}]", k + 1), x.clone())).collect())
            }
            serde_json::Value::Null | serde_json::Value::Object(_) => {
                Err("must be a number, boolean, string or array".into())
            }
            x => Ok(vec![(name.to_string(), x.clone())]),
        }
    }
}

/// Converts a JSON value to the variable's type.
fn typed(ty: VarType, v: &serde_json::Value) -> Option<Value> {
    match (ty, v) {
        (VarType::Real, serde_json::Value::Number(n)) => n.as_f64().map(Value::Real),
        (VarType::Integer, serde_json::Value::Number(n)) => {
            n.as_i64().and_then(|i| i32::try_from(i).ok()).map(Value::Integer)
        }
        (VarType::Boolean, serde_json::Value::Bool(b)) => Some(Value::Boolean(*b)),
        (VarType::String, serde_json::Value::String(s)) => Some(Value::String(s.clone())),
        _ => None,
    }
}

/// Sets one scalar value `v` at value reference `vr` of `inst`, by its type.
pub fn set_value(inst: &mut Instance, vr: u32, v: &Value) -> Result<(), FmiError> {
    match v {
        Value::Real(x) => inst.set_real(&[vr], &[*x]),
        Value::Integer(x) => inst.set_integer(&[vr], &[*x]),
        Value::Boolean(x) => inst.set_boolean(&[vr], &[*x]),
        Value::String(x) => inst.set_string(&[vr], &[x.as_str()]),
    }
}

/// Value references copied from one FMU to another, by type.
#[derive(Debug, Clone, Default)]
struct Link {
    from: usize,
    real: (Vec<u32>, Vec<u32>),
    integer: (Vec<u32>, Vec<u32>),
    boolean: (Vec<u32>, Vec<u32>),
}

/// The loaded FMUs of a system (shareable between threads and runs) and its resolved connections.
#[derive(Clone)]
pub struct Plan {
    /// The system as loaded (with the stop time a campaign may replace).
    pub spec: Ssd,
    /// The communication points up to the spec's stop.
    pub grid: Grid,
    /// Per FMU: the point at which it is initialised (`None`: after stop).
    starts: Vec<Option<usize>>,
    /// Per FMU: its step multiple (`"every"`).
    every: Vec<usize>,
    /// The system file's name in errors.
    pub origin: String,
    /// FMU names in Gauss-Seidel order.
    pub names: Vec<String>,
    /// The loaded FMUs, in the same order.
    pub fmus: Vec<Fmu>,
    /// Parameters per FMU (the system file's, with the overrides of [`Plan::set_parameter`]), resolved to value
    /// references.
    params: Vec<Vec<(String, u32, Value)>>,
    /// Per destination FMU: its incoming links.
    links: Vec<Vec<Link>>,
    /// Step rejection with rollback: the smallest sub-step, s ([`Plan::set_rollback`]; `None`: off).
    min_step: Option<f64>,
}

/// One member of a running system.
pub struct Member {
    /// The FMU's name in the system file.
    pub name: String,
    /// The loaded FMU.
    pub fmu: Fmu,
    /// Its instance in this system.
    pub inst: Instance,
}

impl Plan {
    /// Loads the FMUs of JSON system `spec` (bare file names are looked up in `fmu_dir`), converts it to an
    /// [`Ssd`] ([`ssp::convert`]) and builds its plan ([`Plan::build`]).
    pub fn new(spec: SystemSpec, origin: &str, base_dir: &Path, fmu_dir: &Path) -> Result<Plan, MasterError> {
        let (ssd, fmus) = ssp::from_json(&spec, origin, base_dir, fmu_dir)?;
        Plan::build(ssd, fmus)
    }

    /// The plan of system `ssd` with `fmus` its loaded FMUs, in its order: the one plan builder, whatever file
    /// the system came from. Checks the grid, the components' start points and step multiples, every connector
    /// against its FMU's variable (kind and type), every parameter against its variable's type, and every
    /// connection (an output to an input of the same type), and resolves them to value references.
    pub fn build(ssd: Ssd, fmus: Vec<Fmu>) -> Result<Plan, MasterError> {
        let origin = ssd.file.clone();
        let key = |key: String, reason: String| MasterError::Key { file: origin.clone(), key, reason };
        let fixed = ssd.fixed_step;
        let grid = Grid::new(&ssd.windows, ssd.stop, |i| if fixed { "step".into() } else { format!("schedule[{i}]") })
            .map_err(|GridError { key: k, reason }| key(if fixed { "step".into() } else { k }, reason))?;
        let names: Vec<String> = ssd.components.iter().map(|c| c.name.clone()).collect();
        if let Some((i, n)) = names.iter().enumerate().find(|(i, n)| names[..*i].contains(n)) {
            return Err(key(format!("components[{i}]"), format!("'{n}' appears twice")));
        }
        let mut starts = Vec::new();
        for c in &ssd.components {
            if !(c.start >= 0.0 && c.start.is_finite()) || c.every == 0 {
                let why = format!("start {} must be >= 0 and every {} >= 1", c.start, c.every);
                return Err(key(format!("fmus.{}", c.name), why));
            }
            starts.push(match c.start < ssd.stop {
                false => None,
                true => Some(grid.index(c.start).ok_or_else(|| {
                    let why = format!("{} is not a communication point of the step or schedule", c.start);
                    key(format!("fmus.{}.start", c.name), why)
                })?),
            });
        }
        let every = ssd.components.iter().map(|c| c.every).collect();
        let mismatch = |file: &str, element: &str, reason: String| {
            MasterError::Ssp(SspError::Mismatch { file: file.into(), element: element.into(), reason })
        };
        let mut params = Vec::new();
        for (c, fmu) in ssd.components.iter().zip(&fmus) {
            let model = &fmu.model_description().model_name;
            for k in &c.connectors {
                let element = format!("ssd:Component '{}' ssd:Connector '{}'", c.name, k.name);
                let var = fmu
                    .variable(&k.name)
                    .map_err(|_| mismatch(&origin, &element, format!("no variable in {model}")))?;
                if (var.causality, var.ty) != (k.kind, k.ty) {
                    let why = format!("{} {:?} but the FMU's variable is {} {:?}", k.kind, k.ty, var.causality, var.ty);
                    return Err(mismatch(&origin, &element, why));
                }
            }
            let mut list = Vec::new();
            for p in &c.parameters {
                let var = fmu
                    .variable(&p.name)
                    .map_err(|_| mismatch(&p.file, &p.element, format!("no variable '{}' in {model}", p.name)))?;
                let fits = matches!(
                    (var.ty, &p.value),
                    (VarType::Real, Value::Real(_))
                        | (VarType::Integer, Value::Integer(_))
                        | (VarType::Boolean, Value::Boolean(_))
                        | (VarType::String, Value::String(_))
                );
                if !fits {
                    let why = format!("{:?} does not fit the {:?} variable '{}'", p.value, var.ty, p.name);
                    return Err(mismatch(&p.file, &p.element, why));
                }
                list.push((p.name.clone(), var.value_reference, p.value.clone()));
            }
            params.push(list);
        }
        let mut links: Vec<Vec<Link>> = vec![Vec::new(); names.len()];
        for k in &ssd.connections {
            let end = |(comp, conn): &(String, String)| {
                let i = ssd.index(comp).ok_or_else(|| {
                    MasterError::Ssp(SspError::UnknownComponent {
                        file: origin.clone(),
                        element: k.element.clone(),
                        name: comp.clone(),
                    })
                })?;
                let var = fmus[i].variable(conn).map_err(|_| {
                    MasterError::Ssp(SspError::UnknownConnector {
                        file: origin.clone(),
                        element: k.element.clone(),
                        component: comp.clone(),
                        connector: conn.clone(),
                    })
                })?;
                Ok::<_, MasterError>((i, var))
            };
            let ((s, va), (d, vb)) = (end(&k.from)?, end(&k.to)?);
            let (a, b) = (&k.from.1, &k.to.1);
            if va.causality != Causality::Output || vb.causality != Causality::Input {
                let why = format!("'{a}' must be an output ({}) and '{b}' an input ({})", va.causality, vb.causality);
                return Err(mismatch(&origin, &k.element, why));
            }
            if va.ty != vb.ty {
                return Err(mismatch(&origin, &k.element, format!("'{a}' is {:?} but '{b}' is {:?}", va.ty, vb.ty)));
            }
            let pos = match links[d].iter().position(|l| l.from == s) {
                Some(p) => p,
                None => {
                    links[d].push(Link { from: s, ..Default::default() });
                    links[d].len() - 1
                }
            };
            let l = &mut links[d][pos];
            let slot = match va.ty {
                VarType::Real => &mut l.real,
                VarType::Integer => &mut l.integer,
                VarType::Boolean => &mut l.boolean,
                other => return Err(mismatch(&origin, &k.element, format!("{other:?} connections are not supported"))),
            };
            slot.0.push(va.value_reference);
            slot.1.push(vb.value_reference);
        }
        Ok(Plan { spec: ssd, grid, starts, every, origin, names, fmus, params, links, min_step: None })
    }

    /// Step rejection with rollback (docs/fmi.md §Step rejection): with `Some(min_step)`, a communication step
    /// that an FMU answers with fmi2Discard is undone (every FMU stepping in it is set back to its FMU state at
    /// the step's start) and retried as 2, 4, 8, … equal sub-steps, down to sub-steps of `min_step` s; `None`
    /// (the default) stops the run at the first discarded step. An error naming `rollback.min_step` unless it
    /// is finite and > 0.
    pub fn set_rollback(&mut self, min_step: Option<f64>) -> Result<(), MasterError> {
        if let Some(m) = min_step.filter(|m| !(m.is_finite() && *m > 0.0)) {
            let reason = format!("{m} must be finite and > 0");
            return Err(MasterError::Key { file: self.origin.clone(), key: "rollback.min_step".into(), reason });
        }
        self.min_step = min_step;
        Ok(())
    }

    /// The rollback floor of [`Plan::set_rollback`].
    pub fn rollback(&self) -> Option<f64> {
        self.min_step
    }

    /// The fixed communication step, for a runner whose series are sampled at one step; an error naming
    /// `schedule` if the system file has a schedule instead.
    pub fn fixed_step(&self) -> Result<f64, MasterError> {
        let step = self.spec.windows.first().filter(|_| self.spec.fixed_step).map(|w| w.step);
        step.ok_or_else(|| MasterError::Key {
            file: self.origin.clone(),
            key: "schedule".into(),
            reason: "this runner samples its series at one fixed communication step: give \"step\"".into(),
        })
    }

    /// The parameter settings of FMU `i`: the system file's (arrays expanded) with any [`Plan::set_parameter`].
    pub fn parameters(&self, i: usize) -> Vec<(String, Value)> {
        self.params[i].iter().map(|(n, _, v)| (n.clone(), v.clone())).collect()
    }

    /// Index of an FMU by name.
    pub fn index(&self, name: &str) -> Result<usize, MasterError> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| MasterError::NoFmu { file: self.origin.clone(), name: name.to_string() })
    }

    /// The error about parameter `name` of FMU `i`.
    fn parameter_error(&self, i: usize, name: &str, reason: String) -> MasterError {
        MasterError::Key { file: self.origin.clone(), key: format!("fmus.{}.parameters.{name}", self.names[i]), reason }
    }

    /// The value scalar parameter `name` of FMU `i` starts with: the system file's setting, else the `start`
    /// attribute of its modelDescription.xml.
    pub fn value(&self, i: usize, name: &str) -> Result<Value, MasterError> {
        if let Some((_, _, v)) = self.params[i].iter().find(|p| p.0 == name) {
            return Ok(v.clone());
        }
        let var = self.fmus[i].variable(name).map_err(|e| self.parameter_error(i, name, e.to_string()))?;
        let start = var.start.as_deref().ok_or_else(|| {
            self.parameter_error(i, name, "not in the system file, and modelDescription.xml gives no start".into())
        })?;
        let parsed = match var.ty {
            VarType::Real => start.trim().parse().ok().map(Value::Real),
            VarType::Integer | VarType::Enumeration => start.trim().parse().ok().map(Value::Integer),
            VarType::Boolean => match start.trim() {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
            VarType::String => Some(Value::String(start.to_string())),
        };
        parsed.ok_or_else(|| {
            self.parameter_error(i, name, format!("modelDescription.xml start \"{start}\" is not a {:?}", var.ty))
        })
    }

    /// [`Plan::value`] of a Real parameter.
    pub fn real(&self, i: usize, name: &str) -> Result<f64, MasterError> {
        match self.value(i, name)? {
            Value::Real(x) => Ok(x),
            other => Err(self.parameter_error(i, name, format!("{other:?} is not a Real"))),
        }
    }

    /// [`Plan::value`] of an Integer parameter.
    pub fn integer(&self, i: usize, name: &str) -> Result<i32, MasterError> {
        match self.value(i, name)? {
            Value::Integer(x) => Ok(x),
            other => Err(self.parameter_error(i, name, format!("{other:?} is not an Integer"))),
        }
    }

    /// Overrides scalar parameter `name` of FMU `i` (the system file's setting, if any, is replaced in place);
    /// the caller records the override.
    pub fn set_parameter(&mut self, i: usize, name: &str, v: Value) -> Result<(), MasterError> {
        let var = self.fmus[i].variable(name).map_err(|e| self.parameter_error(i, name, e.to_string()))?;
        let fits = matches!(
            (var.ty, &v),
            (VarType::Real, Value::Real(_))
                | (VarType::Integer | VarType::Enumeration, Value::Integer(_))
                | (VarType::Boolean, Value::Boolean(_))
                | (VarType::String, Value::String(_))
        );
        if !fits {
            return Err(self.parameter_error(i, name, format!("{v:?} does not fit the {:?} variable", var.ty)));
        }
        let vr = var.value_reference;
        match self.params[i].iter_mut().find(|p| p.0 == name) {
            Some(p) => p.2 = v,
            None => self.params[i].push((name.to_string(), vr, v)),
        }
        Ok(())
    }
}

/// Extra parameter settings of FMU `d` at its initialisation, given the members before it in the order (e.g. an
/// initial estimate drawn from already initialised truth, read through FMI calls, hence the error type). A hook
/// sets only parameters the system file leaves alone: one the file sets too is an error, not an override.
pub type Hook<'p> = dyn FnMut(usize, &mut [Member]) -> Result<Vec<(String, Value)>, FmiError> + 'p;

/// A running system: one instance per FMU.
pub struct System<'p> {
    /// The loaded system.
    pub plan: &'p Plan,
    /// One instance per FMU, in order.
    pub members: Vec<Member>,
    /// System time, s: the communication point `k` of the plan's grid.
    pub t: f64,
    /// The index of the current communication point.
    k: usize,
    /// Per FMU: the point its own time is at (its start, then its last step's end).
    since: Vec<usize>,
    /// Per FMU: the parameters set at its initialisation (system file and hook), empty until it is started.
    pub parameters: Vec<Vec<(String, Value)>>,
    /// Per FMU: initialised.
    live: Vec<bool>,
    hook: Box<Hook<'p>>,
    /// Per FMU: its FMU state at the start of the current communication step, kept (and overwritten in place)
    /// only when the plan rolls back rejected steps; freed with the instance.
    saved: Vec<Option<FmuState>>,
    /// Step attempts rejected and retried with smaller sub-steps so far.
    rejected: usize,
}

impl<'p> System<'p> {
    /// Instantiates every FMU (instance names `<name>_<tag>`).
    pub fn instantiate(plan: &'p Plan, tag: &str) -> Result<System<'p>, MasterError> {
        let members = plan
            .names
            .iter()
            .zip(&plan.fmus)
            .map(|(n, f)| {
                let inst = f.instantiate(&format!("{n}_{tag}"), false).map_err(|source| MasterError::Fmu {
                    fmu: n.clone(),
                    t: None,
                    source,
                })?;
                Ok(Member { name: n.clone(), fmu: f.clone(), inst })
            })
            .collect::<Result<Vec<_>, MasterError>>()?;
        Ok(System {
            plan,
            members,
            t: 0.0,
            k: 0,
            since: vec![0; plan.names.len()],
            parameters: vec![Vec::new(); plan.names.len()],
            live: vec![false; plan.names.len()],
            hook: Box::new(|_, _| Ok(Vec::new())),
            saved: plan.names.iter().map(|_| None).collect(),
            rejected: 0,
        })
    }

    /// Replaces the hook that sets extra parameters of the FMUs initialised from now on ([`System::initialize`]
    /// sets it too): for a system restored from a snapshot ([`System::restore`]) instead of initialised.
    pub fn set_hook(&mut self, hook: impl FnMut(usize, &mut [Member]) -> Result<Vec<(String, Value)>, FmiError> + 'p) {
        self.hook = Box::new(hook);
    }

    /// Whether FMU `d` is initialised (its start time reached).
    pub fn is_started(&self, d: usize) -> bool {
        self.live[d]
    }

    /// Copies the connected outputs of the started FMUs into FMU `d`'s inputs.
    fn pull(&mut self, d: usize) -> Result<(), FmiError> {
        for l in self.plan.links[d].iter().filter(|l| self.live[l.from]) {
            let r = self.members[l.from].inst.get_real(&l.real.0)?;
            let i = self.members[l.from].inst.get_integer(&l.integer.0)?;
            let b = self.members[l.from].inst.get_boolean(&l.boolean.0)?;
            let dst = &mut self.members[d].inst;
            dst.set_real(&l.real.1, &r)?;
            dst.set_integer(&l.integer.1, &i)?;
            dst.set_boolean(&l.boolean.1, &b)?;
        }
        Ok(())
    }

    /// Initialises FMU `d` at the current system time (`fmi2SetupExperiment(startTime = t)`, docs/fmi.md §Time
    /// axis): system-file parameters, the hook's, inputs from the started FMUs.
    fn start(&mut self, d: usize) -> Result<(), MasterError> {
        let (plan, t, stop) = (self.plan, self.t, self.plan.spec.stop);
        let ctx = |source: FmiError| MasterError::Fmu { fmu: plan.names[d].clone(), t: Some(t), source };
        let mut set = plan.parameters(d);
        {
            let inst = &mut self.members[d].inst;
            inst.setup_experiment(None, t, Some(stop)).map_err(ctx)?;
            inst.enter_initialization_mode().map_err(ctx)?;
            for (_, vr, v) in &self.plan.params[d] {
                set_value(inst, *vr, v).map_err(ctx)?;
            }
        }
        let extra = (self.hook)(d, &mut self.members[..d]).map_err(ctx)?;
        for (name, v) in &extra {
            if self.plan.params[d].iter().any(|p| &p.0 == name) {
                let why = "set by the campaign at initialisation (the run's seeds, initial state or estimate): \
                           remove it from the system file";
                return Err(plan.parameter_error(d, name, why.into()));
            }
            let vr = self.members[d].fmu.vr(name).map_err(ctx)?;
            set_value(&mut self.members[d].inst, vr, v).map_err(ctx)?;
        }
        self.pull(d).map_err(ctx)?;
        self.members[d].inst.exit_initialization_mode().map_err(ctx)?;
        set.extend(extra);
        self.parameters[d] = set;
        self.live[d] = true;
        self.since[d] = self.k;
        Ok(())
    }

    /// Initialises the FMUs that start at 0, in order; `hook` also serves the FMUs started later.
    pub fn initialize(
        &mut self,
        hook: impl FnMut(usize, &mut [Member]) -> Result<Vec<(String, Value)>, FmiError> + 'p,
    ) -> Result<(), MasterError> {
        self.set_hook(hook);
        (self.t, self.k) = (0.0, 0);
        for d in 0..self.members.len() {
            if self.plan.starts[d] == Some(0) {
                self.start(d)?;
            }
        }
        Ok(())
    }

    /// One communication step t_k → t_k+1 of the plan's grid, by the system's [`Algorithm`]; `false`, doing
    /// nothing, at stop. The FMUs whose start point is t_k are initialised first, in order; an FMU with `"every":
    /// n` steps only when n points have passed since its last step (or at stop), from that point to t_k+1
    /// ([`Grid::span`]). Gauss-Seidel sets each FMU's inputs just before its step; Jacobi sets every stepping
    /// FMU's inputs from the outputs at t_k, then steps them all. With rollback ([`Plan::set_rollback`]) a
    /// discarded step is retried in sub-steps ([`System::rejections`] counts the retries).
    pub fn advance(&mut self) -> Result<bool, MasterError> {
        let (plan, k) = (self.plan, self.k);
        let last = plan.grid.steps();
        if k == last {
            return Ok(false);
        }
        for d in 0..self.members.len() {
            if !self.live[d] && plan.starts[d] == Some(k) {
                self.start(d)?;
            }
        }
        let due: Vec<usize> = (0..self.members.len())
            .filter(|&d| self.live[d] && (k + 1 - self.since[d] >= plan.every[d] || k + 1 == last))
            .collect();
        match plan.min_step {
            None => self.sub_step(&due, 0, 1)?,
            Some(min_step) => self.with_rollback(&due, min_step)?,
        }
        self.k = k + 1;
        self.t = plan.grid.t(self.k);
        Ok(true)
    }

    /// The communication step of the `due` FMUs from t_k, with rollback (docs/fmi.md §Step rejection): their FMU
    /// states at t_k are saved, and while an FMU discards, all of them are set back to t_k and the step is
    /// tried again as twice as many equal sub-steps, as long as the sub-step stays ≥ `min_step`.
    fn with_rollback(&mut self, due: &[usize], min_step: f64) -> Result<(), MasterError> {
        let t = self.t;
        for &d in due {
            let m = &mut self.members[d];
            let ctx = |source: FmiError| MasterError::Fmu { fmu: m.name.clone(), t: Some(t), source };
            match &mut self.saved[d] {
                Some(s) => m.inst.update_fmu_state(s).map_err(ctx)?,
                None => self.saved[d] = Some(m.inst.get_fmu_state().map_err(ctx)?),
            }
        }
        let since = self.since.clone();
        let h = self.plan.grid.span(self.k, self.k + 1);
        let mut n = 1;
        loop {
            match (0..n).try_for_each(|j| self.sub_step(due, j, n)) {
                Err(MasterError::Step { status: Status::Discard, fmu, t, h: hs, log, .. }) => {
                    if h / ((2 * n) as f64) < min_step {
                        let floor = Some(min_step);
                        return Err(MasterError::Step { fmu, t, h: hs, status: Status::Discard, log, floor });
                    }
                }
                done => return done,
            }
            for &d in due {
                let m = &mut self.members[d];
                let saved = self.saved[d].as_ref().expect("saved above");
                m.inst.set_fmu_state(saved).map_err(|source| MasterError::Fmu {
                    fmu: m.name.clone(),
                    t: Some(t),
                    source,
                })?;
            }
            self.since.clone_from(&since);
            self.rejected += 1;
            n *= 2;
        }
    }

    /// Sub-step `j` of `n` of the communication step from t_k of the `due` FMUs, by the system's algorithm
    /// (`n` = 1: the whole step).
    fn sub_step(&mut self, due: &[usize], j: usize, n: usize) -> Result<(), MasterError> {
        let jacobi = self.plan.spec.algorithm == Algorithm::Jacobi;
        if jacobi {
            for &d in due {
                self.pull_at(d)?;
            }
        }
        for &d in due {
            if !jacobi {
                self.pull_at(d)?;
            }
            self.step(d, j, n)?;
        }
        Ok(())
    }

    /// Step attempts rejected (an FMU answered fmi2Discard) and retried with smaller sub-steps so far.
    pub fn rejections(&self) -> usize {
        self.rejected
    }

    /// [`System::pull`] before FMU `d`'s step, errors naming it and its step's start time.
    fn pull_at(&mut self, d: usize) -> Result<(), MasterError> {
        let t = self.plan.grid.t(self.since[d]);
        self.pull(d).map_err(|source| MasterError::Fmu { fmu: self.plan.names[d].clone(), t: Some(t), source })
    }

    /// Steps FMU `d` through sub-step `j` of `n` of the communication step from point k: from its own time to
    /// t_k + (j + 1)·H/n, H = t_k+1 − t_k. With `n` = 1, from its last point to point k + 1 ([`Grid::span`]);
    /// else sub-step j ≥ 1 is `fmi2DoStep(t_k + j·H/n, H/n)`, and sub-step 0 starts at the FMU's last point
    /// (t_k, or earlier for an FMU with `"every"` > 1, whose step is then `span + H/n`).
    fn step(&mut self, d: usize, j: usize, n: usize) -> Result<(), MasterError> {
        let (plan, k, a) = (self.plan, self.k, self.since[d]);
        let g = &plan.grid;
        let hs = g.span(k, k + 1) / n as f64;
        let (t, h) = match (n, j) {
            (1, _) => (g.t(a), g.span(a, k + 1)),
            (_, 0) if a < k => (g.t(a), g.span(a, k) + hs),
            (_, 0) => (g.t(k), hs),
            _ => (g.t(k) + j as f64 * hs, hs),
        };
        let inst = &mut self.members[d].inst;
        let status = inst.do_step(t, h, true).map_err(|source| MasterError::Fmu {
            fmu: plan.names[d].clone(),
            t: Some(t),
            source,
        })?;
        if matches!(status, Status::Discard | Status::Pending) {
            let log = inst.take_log().iter().rev().take(5).rev().map(|r| r.to_string()).collect();
            return Err(MasterError::Step { fmu: plan.names[d].clone(), t, h, status, log, floor: None });
        }
        if j + 1 == n {
            self.since[d] = k + 1;
        }
        Ok(())
    }

    /// Number of communication steps from 0 to `stop`.
    pub fn steps(&self) -> usize {
        self.plan.grid.steps()
    }

    /// Terminates the started FMUs.
    pub fn terminate(&mut self) -> Result<(), MasterError> {
        let t = self.t;
        for m in self.members.iter_mut().zip(&self.live).filter(|m| *m.1).map(|m| m.0) {
            m.inst.terminate().map_err(|source| MasterError::Fmu { fmu: m.name.clone(), t: Some(t), source })?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = r#"{ "step": 1, "stop": 10, "fmus": { "a": { "path": "A.fmu" }, "b": { "path": "B.fmu" } },
        "order": ["a", "b"], "connections": [ { "from": "a.y", "to": "b.u" } ] }"#;

    #[test]
    fn parses_a_valid_file() {
        let s = SystemSpec::parse(OK, "t.json").unwrap();
        assert_eq!(s.order, ["a", "b"]);
        assert_eq!(s.connections[0].to, "b.u");
    }

    #[test]
    fn errors_name_the_file_the_key_and_the_reason() {
        let e = SystemSpec::parse(&OK.replace(r#""order": ["a", "b"]"#, r#""order": ["a", "c"]"#), "t.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.json") && e.contains("order[1]") && e.contains("'c'"), "{e}");
        let e = SystemSpec::parse(&OK.replace(r#""order": ["a", "b"]"#, r#""order": ["a"]"#), "t.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("order") && e.contains("'b' is missing"), "{e}");
        let e = SystemSpec::parse(&OK.replace("b.u", "x.u"), "t.json").unwrap_err().to_string();
        assert!(e.contains("connections[0].to") && e.contains("'x.u'"), "{e}");
        let e = SystemSpec::parse(&OK.replace(r#""step": 1"#, r#""step": 0"#), "t.json").unwrap_err().to_string();
        assert!(e.contains("step"), "{e}");
        let e = SystemSpec::parse(&OK.replace(r#""stop": 10"#, r#""stop": 10, "extra": 1"#), "t.json")
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.json") && e.contains("extra"), "{e}");
    }

    #[test]
    fn the_algorithm_defaults_to_gauss_seidel_and_a_bad_one_is_named() {
        assert_eq!(SystemSpec::parse(OK, "t.json").unwrap().algorithm, Algorithm::GaussSeidel);
        let j = SystemSpec::parse(&OK.replace(r#""step": 1"#, r#""algorithm": "jacobi", "step": 1"#), "t.json");
        assert_eq!(j.unwrap().algorithm, Algorithm::Jacobi);
        let e = err(&OK.replace(r#""step": 1"#, r#""algorithm": "jakobi", "step": 1"#));
        assert!(e.contains("t.json") && e.contains("jakobi") && e.contains("gauss-seidel"), "{e}");
    }

    /// `OK` with its `"step"` replaced by `schedule` and FMU `b` given `b_keys` (e.g. `, "start": 3`).
    fn scheduled(schedule: &str, b_keys: &str) -> String {
        OK.replace(r#""step": 1"#, &format!(r#""schedule": {schedule}"#))
            .replace(r#""B.fmu" }"#, &format!(r#""B.fmu"{b_keys} }}"#))
    }

    fn err(text: &str) -> String {
        SystemSpec::parse(text, "t.json").unwrap_err().to_string()
    }

    #[test]
    fn a_schedule_replaces_the_step() {
        let s = SystemSpec::parse(&scheduled(r#"[{"from": 0, "step": 2}, {"from": 4, "step": 0.5}]"#, ""), "t.json")
            .unwrap();
        let g = s.grid("t.json").unwrap();
        assert_eq!(
            g.points().collect::<Vec<_>>(),
            [0.0, 2.0, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0]
        );
        let s = SystemSpec::parse(&scheduled(r#"[{"from": 0, "step": 2}]"#, r#", "start": 4, "every": 3"#), "t.json")
            .unwrap();
        assert_eq!((s.fmus["b"].start, s.fmus["b"].every, s.fmus["a"].every), (4.0, 3, 1));
    }

    #[test]
    fn bad_schedules_name_the_file_the_key_and_the_reason() {
        let e = err(&scheduled(r#"[{"from": 1, "step": 1}]"#, ""));
        assert!(e.contains("t.json: schedule[0].from: 1 must be 0"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 1}, {"from": 4, "step": -1}]"#, ""));
        assert!(e.contains("t.json: schedule[1].step: -1 must be finite and > 0"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 1}, {"from": 6, "step": 1}, {"from": 4, "step": 1}]"#, ""));
        assert!(
            e.contains("t.json: schedule[2].from: 4 must be finite and after the previous window's from (6)"),
            "{e}"
        );
        let e = err(&scheduled(r#"[{"from": 0, "step": 1}, {"from": 4, "step": 4}]"#, ""));
        assert!(e.contains("t.json: schedule[1].step: the window from 4 to stop (10) is 6 s long"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 1}, {"from": 12, "step": 1}]"#, ""));
        assert!(e.contains("t.json: schedule[1].from: 12 must be < stop (10)"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 1, "to": 3}]"#, ""));
        assert!(e.contains("t.json") && e.contains("unknown field `to`"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 2}]"#, r#", "start": 3"#));
        assert!(e.contains("t.json: fmus.b.start: 3 is not a communication point"), "{e}");
        let e = err(&scheduled(r#"[{"from": 0, "step": 1}]"#, r#", "every": 0"#));
        assert!(e.contains("t.json: fmus.b.every: 0 must be >= 1"), "{e}");
        let e = err(&OK.replace(r#""step": 1"#, r#""step": 1, "schedule": [{"from": 0, "step": 1}]"#));
        assert!(e.contains("t.json: step: give either \"step\" or \"schedule\", not both"), "{e}");
        let e = err(&OK.replace(r#""step": 1,"#, ""));
        assert!(e.contains("t.json: step: missing"), "{e}");
        let e = err(&OK.replace(r#""step": 1"#, r#""step": 3"#));
        assert!(e.contains("t.json: step: the window from 0 to stop (10) is 10 s long, not a whole number"), "{e}");
        let e = err(&OK.replace(r#""B.fmu" }"#, r#""B.fmu", "start": 2.5 }"#));
        assert!(e.contains("t.json: fmus.b.start: 2.5 is not a communication point"), "{e}");
    }
}
