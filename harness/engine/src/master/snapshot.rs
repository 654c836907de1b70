//! Snapshots of a running [`System`] (docs/fmi.md §System snapshots): every started FMU's state, serialized
//! (`fmi2GetFMUstate` + `fmi2SerializeFMUstate`, the state freed at once with `fmi2FreeFMUstate`), and the
//! master's own state (communication point, each FMU's own point, which FMUs are started and their parameters).
//!
//! A [`Snapshot`] holds bytes only, no instance handle: it outlives the system it was taken from, can be cloned
//! and sent to other threads, and [`System::restore`] puts it back into the same system or into another system of
//! the same plan ([`Snapshot::to_bytes`], [`Snapshot::from_bytes`]).
//!
//! Byte form: magic `CGNCSNAP`, format version (u32, little-endian), then the postcard encoding of the snapshot
//! (its header first: the plan's FMU names and GUIDs, in order).

use super::{MasterError, System, Value};
use crate::fmi::FmiError;
use serde::{Deserialize, Serialize};

const MAGIC: &[u8; 8] = b"CGNCSNAP";
const FORMAT_VERSION: u32 = 1;

/// The state of a [`System`] at a communication point ([`System::save`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// Per FMU, in the plan's order: its name and GUID (a restore into another plan is refused).
    fmus: Vec<(String, String)>,
    /// The communication point and its system time.
    k: usize,
    t: f64,
    /// Per FMU: the point its own time is at.
    since: Vec<usize>,
    /// Per FMU: the parameters set at its initialisation (empty if not started).
    parameters: Vec<Vec<(String, Value)>>,
    /// Per FMU: its serialized FMU state if it is started, `None` if it is not.
    states: Vec<Option<Vec<u8>>>,
}

impl Snapshot {
    /// System time of the snapshot, s.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Whether FMU `d` was started when the snapshot was taken.
    pub fn is_started(&self, d: usize) -> bool {
        self.states.get(d).is_some_and(Option::is_some)
    }

    /// The byte form (module doc), for [`Snapshot::from_bytes`] in another system of the same plan.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        // Encoding into a Vec cannot fail: every field is a plain serde type.
        postcard::to_extend(self, out).expect("postcard encodes a Snapshot into a Vec")
    }

    /// Parses [`Snapshot::to_bytes`]; `origin` names the bytes (a file, a run) in the error.
    pub fn from_bytes(bytes: &[u8], origin: &str) -> Result<Snapshot, MasterError> {
        let bad = |reason: String| MasterError::Snapshot { origin: origin.to_string(), reason };
        let version = match (bytes.get(..8), bytes.get(8..12)) {
            (Some(m), Some(v)) if m == MAGIC => u32::from_le_bytes(v.try_into().expect("4 bytes")),
            _ => return Err(bad("not a system snapshot (no CGNCSNAP header)".into())),
        };
        if version != FORMAT_VERSION {
            return Err(bad(format!("snapshot format version {version}, this master reads {FORMAT_VERSION}")));
        }
        let (s, rest): (Snapshot, _) =
            postcard::take_from_bytes(&bytes[12..]).map_err(|e| bad(format!("undecodable snapshot: {e}")))?;
        if !rest.is_empty() {
            return Err(bad(format!("{} trailing bytes after the snapshot", rest.len())));
        }
        let n = s.fmus.len();
        if [s.since.len(), s.parameters.len(), s.states.len()] != [n; 3] {
            return Err(bad(format!("inconsistent snapshot: {n} FMUs but per-FMU lists of other lengths")));
        }
        Ok(s)
    }
}

impl System<'_> {
    /// The plan's FMU names and GUIDs, in order: a snapshot's header.
    fn identity(&self) -> Vec<(String, String)> {
        let guids = self.plan.fmus.iter().map(|f| f.model_description().guid.clone());
        self.plan.names.iter().cloned().zip(guids).collect()
    }

    /// Saves the system at its current communication point: `fmi2GetFMUstate` and `fmi2SerializeFMUstate` of
    /// every started FMU (the state is freed at once), and the master's state. Unstarted FMUs are recorded as
    /// such. Needs `canGetAndSetFMUstate` and `canSerializeFMUstate` of every started FMU.
    pub fn save(&mut self) -> Result<Snapshot, MasterError> {
        let t = self.t;
        let mut states = Vec::with_capacity(self.members.len());
        for (m, live) in self.members.iter_mut().zip(&self.live) {
            let ctx = |source: FmiError| MasterError::Fmu { fmu: m.name.clone(), t: Some(t), source };
            states.push(match live {
                false => None,
                true => {
                    let s = m.inst.get_fmu_state().map_err(ctx)?;
                    let bytes = m.inst.serialize_fmu_state(&s);
                    m.inst.free_fmu_state(s).map_err(ctx)?;
                    Some(bytes.map_err(ctx)?)
                }
            });
        }
        let parameters = self.parameters.clone();
        Ok(Snapshot { fmus: self.identity(), k: self.k, t, since: self.since.clone(), parameters, states })
    }

    /// Puts the system back into snapshot `s`, taken from this system or another one of the same plan (same FMU
    /// names and GUIDs in the same order, `s`'s point on this plan's grid at the same time, each FMU started or
    /// not as its start point allows; else an error naming the difference, before any FMU is touched). Per FMU:
    /// - started in `s`: `fmi2DeSerializeFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate`; this works whatever
    ///   state the instance is in, also a fresh one that was never initialised (the FMI 2.0 state table allows
    ///   `fmi2SetFMUstate` from `instantiated` on, docs/fmi.md §FMU state);
    /// - not started in `s` but started now: `fmi2Reset`, so it is "not started" again and [`System::advance`]
    ///   initialises it anew at its start point, with the hook ([`System::set_hook`]);
    /// - started in neither: untouched.
    ///
    /// The master's point, each FMU's own point and the recorded parameters are those of `s`. The hook is not part
    /// of a snapshot: a system restored from bytes needs [`System::set_hook`] for the FMUs that start later.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), MasterError> {
        self.check(s)?;
        for (d, state) in s.states.iter().enumerate() {
            let m = &mut self.members[d];
            let ctx = |source: FmiError| MasterError::Fmu { fmu: m.name.clone(), t: Some(s.t), source };
            match state {
                Some(bytes) => {
                    let st = m.inst.deserialize_fmu_state(bytes).map_err(ctx)?;
                    let set = m.inst.set_fmu_state(&st);
                    m.inst.free_fmu_state(st).map_err(ctx)?;
                    set.map_err(ctx)?;
                }
                None if self.live[d] => m.inst.reset().map_err(ctx)?,
                None => {}
            }
            self.live[d] = state.is_some();
        }
        (self.k, self.t) = (s.k, s.t);
        self.since.clone_from(&s.since);
        self.parameters.clone_from(&s.parameters);
        Ok(())
    }

    /// [`Snapshot::from_bytes`] then [`System::restore`].
    pub fn restore_bytes(&mut self, bytes: &[u8]) -> Result<(), MasterError> {
        let s = Snapshot::from_bytes(bytes, &self.plan.origin)?;
        self.restore(&s)
    }

    /// `s` fits this system's plan: the same FMUs and GUIDs in order, a point of this grid at the same time.
    fn check(&self, s: &Snapshot) -> Result<(), MasterError> {
        let bad = |reason: String| MasterError::Snapshot { origin: self.plan.origin.clone(), reason };
        let here = self.identity();
        if s.fmus.len() != here.len() {
            let why = format!("the snapshot has {} FMUs, this system {}", s.fmus.len(), here.len());
            return Err(bad(why));
        }
        if let Some((d, (a, b))) = s.fmus.iter().zip(&here).enumerate().find(|(_, (a, b))| a != b) {
            let why = format!(
                "FMU {d} is '{}' (GUID {}) in the snapshot but '{}' (GUID {}) in this system: not the same plan",
                a.0, a.1, b.0, b.1
            );
            return Err(bad(why));
        }
        let grid = &self.plan.grid;
        if s.k > grid.steps() || grid.t(s.k).to_bits() != s.t.to_bits() {
            let why = format!("the snapshot's point {} at t = {} s is not a point of this system's grid", s.k, s.t);
            return Err(bad(why));
        }
        // Each FMU as the master leaves it at point k: started (at a point up to k, its own point not after k), or
        // not yet started (starting at k or later).
        for (d, state) in s.states.iter().enumerate() {
            let start = self.plan.starts[d];
            let fits = match state {
                Some(_) => start.is_some_and(|p| p <= s.k) && s.since[d] <= s.k,
                None => start.is_none_or(|p| p >= s.k),
            };
            if !fits {
                let (name, now) = (&self.plan.names[d], if state.is_some() { "started" } else { "not started" });
                let why = format!(
                    "FMU '{name}' is {now} in the snapshot at point {}, which does not fit its start point {start:?} \
                     or its own point {}",
                    s.k, s.since[d]
                );
                return Err(bad(why));
            }
        }
        Ok(())
    }
}
