//! The mission system with FaultInjection instances in its connections (fmus/faults/readme.md §Wiring and
//! timing): `act_faults` between the guidance and the plant's actuator inputs, `cam_faults` between the camera
//! and the vision navigation, `gs_faults` between the ground stations and the radiometric navigation. Each is
//! stepped right after its source, so under the Gauss-Seidel master it adds no delay, and with no fault
//! scheduled it passes everything bit for bit: the faulted system's nominal run is the mission's nominal run
//! (tests/faults_campaign.rs checks it). The flight software's own copy of the command (the estimators' `u.*`)
//! stays connected to the guidance: an actuator fault is what the software does not know.

use crate::master::{ConnectionSpec, FmuSpec, SystemSpec};
use std::collections::BTreeMap;

/// A FaultInjection path: its instance name, the source FMU, how a source variable is prefixed on the
/// instance's input side, and which destinations it serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub enum FaultPath {
    Actuator,
    Camera,
    Ground,
}

impl FaultPath {
    pub const ALL: [FaultPath; 3] = [FaultPath::Actuator, FaultPath::Camera, FaultPath::Ground];

    /// Instance name in the system.
    pub fn instance(self) -> &'static str {
        match self {
            FaultPath::Actuator => "act_faults",
            FaultPath::Camera => "cam_faults",
            FaultPath::Ground => "gs_faults",
        }
    }

    /// (source FMU, the instance's input prefix for the source's outputs, destination FMU).
    fn route(self) -> (&'static str, &'static str, &'static str) {
        match self {
            FaultPath::Actuator => ("guidance", "cmd.", "dynamics"),
            FaultPath::Camera => ("camera", "cam.", "navigation"),
            FaultPath::Ground => ("ground", "gs.", "radionav"),
        }
    }
}

/// Why a system cannot take the fault instances.
#[derive(Debug, Clone, PartialEq)]
pub enum InsertError {
    /// The system has no FMU of this name (the route's source or destination).
    Missing(&'static str),
    /// The system already has an FMU of the instance's name.
    Taken(&'static str),
    /// No connection goes from the source to the destination.
    Unrouted(FaultPath),
}

impl std::fmt::Display for InsertError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            InsertError::Missing(n) => write!(f, "the system has no FMU `{n}`, which the fault paths need"),
            InsertError::Taken(n) => write!(f, "the system already has an FMU named `{n}`"),
            InsertError::Unrouted(p) => {
                let (src, _, dst) = p.route();
                write!(f, "no connection from `{src}` to `{dst}` to route through `{}`", p.instance())
            }
        }
    }
}

impl std::error::Error for InsertError {}

/// `spec` with one FaultInjection instance (no fault scheduled) per path, each right after its source in the
/// order, every connection source → destination of the path routed through it.
pub fn with_fault_instances(mut spec: SystemSpec) -> Result<SystemSpec, InsertError> {
    for path in FaultPath::ALL {
        let (src, prefix, dst) = path.route();
        let name = path.instance();
        for n in [src, dst] {
            if !spec.fmus.contains_key(n) {
                return Err(InsertError::Missing(n));
            }
        }
        if spec.fmus.contains_key(name) {
            return Err(InsertError::Taken(name));
        }
        let mut routed = Vec::with_capacity(spec.connections.len());
        let mut inputs = Vec::new();
        for c in spec.connections {
            let var = c.from.strip_prefix(src).and_then(|v| v.strip_prefix('.'));
            match var {
                Some(var) if c.to.strip_prefix(dst).is_some_and(|v| v.starts_with('.')) => {
                    let input = format!("{name}.{prefix}{var}");
                    if !inputs.contains(&input) {
                        routed.push(ConnectionSpec { from: c.from.clone(), to: input.clone() });
                        inputs.push(input);
                    }
                    routed.push(ConnectionSpec { from: format!("{name}.{var}"), to: c.to });
                }
                _ => routed.push(c),
            }
        }
        if inputs.is_empty() {
            return Err(InsertError::Unrouted(path));
        }
        spec.connections = routed;
        let k = spec.order.iter().position(|n| n == src).expect("every FMU is in the order");
        spec.order.insert(k + 1, name.to_string());
        let fmu = FmuSpec { path: "FaultInjection.fmu".into(), start: 0.0, every: 1, parameters: BTreeMap::new() };
        spec.fmus.insert(name.to_string(), fmu);
    }
    Ok(spec)
}
