//! The FMI 2.0 state machine the oracle holds each call to (docs/fmi.md §State machine, the layer's exact rules),
//! as a nondeterministic automaton: the fuzzer cannot always tell which of two transitions the FMU took (an
//! `fmi2Error` from `fmi2DoStep` may be a refused argument, which leaves the state, or a model failure, which
//! enters `error`), so it tracks the set of states consistent with every status seen so far. A status that no
//! state in the set allows, for the arguments given, is a violation.

use std::fmt;

/// A co-simulation state of docs/fmi.md §State machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

use Mode::*;

const ALL: [Mode; 6] = [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error];

/// A set of [`Mode`]s.
#[derive(Clone, Copy, PartialEq, Eq, Default)]
pub struct Modes(u8);

impl Modes {
    pub const EMPTY: Modes = Modes(0);

    /// Every mode (the snapshot in a decoded state of unknown content may hold any).
    pub fn all() -> Modes {
        Modes(0b11_1111)
    }

    pub fn one(m: Mode) -> Modes {
        Modes(1 << m as u8)
    }

    pub fn contains(self, m: Mode) -> bool {
        self.0 & (1 << m as u8) != 0
    }

    pub fn insert(&mut self, m: Mode) {
        self.0 |= 1 << m as u8;
    }

    pub fn union(self, o: Modes) -> Modes {
        Modes(self.0 | o.0)
    }

    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    pub fn iter(self) -> impl Iterator<Item = Mode> {
        ALL.into_iter().filter(move |&m| self.contains(m))
    }

    /// Keeps the modes for which `f` holds.
    pub fn filter(self, f: impl Fn(Mode) -> bool) -> Modes {
        let mut r = Modes::EMPTY;
        for m in self.iter().filter(|&m| f(m)) {
            r.insert(m);
        }
        r
    }

    /// What a restored snapshot of these modes gives: `stepFailed` restores as `stepComplete` (docs/fmi.md §FMU
    /// state).
    pub fn restored(self) -> Modes {
        let mut r = Modes::EMPTY;
        for m in self.iter() {
            r.insert(if m == StepFailed { StepComplete } else { m });
        }
        r
    }
}

impl fmt::Debug for Modes {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_set().entries(self.iter()).finish()
    }
}

pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;

/// The kind of call, as far as the state machine is concerned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    SetupExperiment,
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    Get,
    Set,
    /// GetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate, DeSerializeFMUstate, SetDebugLogging:
    /// legal in every state, never change it.
    StateQuery,
    /// `fmi2SetFMUstate` of a snapshot taken in one of these modes.
    SetState(Modes),
    DoStep,
    /// fmi2GetStatus / GetRealStatus / GetBooleanStatus.
    Status,
    /// The functions the layer does not support: always fmi2Error.
    Unsupported,
}

/// The `(status, next mode)` pairs the layer allows for `kind` in `m`. `args_ok`: the arguments are valid (a
/// refused argument gives fmi2Error and leaves the mode); `empty`: a Get/Set with `nvr == 0` (fmi2OK in every
/// state).
fn outcomes(kind: Kind, m: Mode, args_ok: bool, empty: bool) -> Vec<(i32, Mode)> {
    let refuse = vec![(ERROR, m)];
    match kind {
        Kind::SetupExperiment if m == Instantiated && args_ok => vec![(OK, m)],
        Kind::EnterInit if m == Instantiated => vec![(OK, InitializationMode)],
        Kind::ExitInit if m == InitializationMode => vec![(OK, StepComplete), (WARNING, StepComplete), (ERROR, Error)],
        Kind::Terminate if matches!(m, StepComplete | StepFailed) => vec![(OK, Terminated)],
        Kind::Reset => vec![(OK, Instantiated)],
        Kind::Get | Kind::Set if empty => vec![(OK, m)],
        Kind::Get if args_ok && m == InitializationMode => vec![(OK, m), (WARNING, m), (ERROR, m)],
        Kind::Get if args_ok && matches!(m, StepComplete | StepFailed | Terminated | Error) => vec![(OK, m)],
        // Whether a variable may be set in a mode depends on its causality, variability and initial.
        Kind::Set if args_ok && matches!(m, Instantiated | InitializationMode | StepComplete) => {
            vec![(OK, m), (ERROR, m)]
        }
        Kind::StateQuery if args_ok => vec![(OK, m)],
        Kind::SetState(saved) if args_ok => {
            let mut v: Vec<(i32, Mode)> = saved.restored().iter().flat_map(|s| [(OK, s), (WARNING, s)]).collect();
            v.push((ERROR, Error));
            v
        }
        // A refused stop time leaves stepComplete with fmi2Error, a model failure enters error.
        Kind::DoStep if m == StepComplete && args_ok => {
            vec![(OK, m), (WARNING, m), (DISCARD, StepFailed), (ERROR, Error), (ERROR, m)]
        }
        Kind::Status if args_ok && matches!(m, StepComplete | StepFailed | Terminated | Error) => vec![(OK, m)],
        _ => refuse,
    }
}

/// The modes after a call of `kind` returned `status` from any of `modes`, or a violation naming what the
/// state machine allows.
pub fn advance(modes: Modes, kind: Kind, status: i32, args_ok: bool, empty: bool) -> Result<Modes, String> {
    if !(0..=5).contains(&status) {
        return Err(format!("returned {status}, which is not an fmi2Status"));
    }
    if status > ERROR {
        return Err(format!(
            "returned {} (docs/fmi.md §Status codes: the layer never returns fmi2Fatal or fmi2Pending)",
            status_name(status)
        ));
    }
    let mut next = Modes::EMPTY;
    let mut allowed = Vec::new();
    for m in modes.iter() {
        for (s, n) in outcomes(kind, m, args_ok, empty) {
            if s == status {
                next.insert(n);
            }
            allowed.push(format!("{} in {m:?}", status_name(s)));
        }
    }
    if next.is_empty() {
        allowed.dedup();
        return Err(format!(
            "returned {} from states {modes:?} with {} arguments; the state machine allows: {}",
            status_name(status),
            if args_ok { "valid" } else { "invalid" },
            allowed.join(", ")
        ));
    }
    Ok(next)
}

pub fn status_name(s: i32) -> &'static str {
    match s {
        0 => "fmi2OK",
        1 => "fmi2Warning",
        2 => "fmi2Discard",
        3 => "fmi2Error",
        4 => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "an invalid status",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_order_calls_must_fail_and_keep_the_state() {
        let m = Modes::one(Instantiated);
        assert_eq!(advance(m, Kind::DoStep, ERROR, true, false), Ok(m));
        assert!(advance(m, Kind::DoStep, OK, true, false).is_err());
        assert!(advance(m, Kind::ExitInit, OK, true, false).is_err());
        assert_eq!(advance(m, Kind::EnterInit, OK, true, false), Ok(Modes::one(InitializationMode)));
    }

    #[test]
    fn an_ambiguous_error_keeps_both_states_until_a_later_call_decides() {
        let sc = Modes::one(StepComplete);
        let both = advance(sc, Kind::DoStep, ERROR, true, false).unwrap();
        assert!(both.contains(StepComplete) && both.contains(Error));
        // Terminate succeeds only from stepComplete, so fmi2OK resolves the ambiguity…
        assert_eq!(advance(both, Kind::Terminate, OK, true, false), Ok(Modes::one(Terminated)));
        // …and a failed valid setupExperiment is a violation in either state.
        assert!(advance(both, Kind::SetupExperiment, ERROR, true, false).is_ok());
        assert!(advance(both, Kind::SetupExperiment, OK, true, false).is_err());
    }

    #[test]
    fn fatal_pending_and_garbage_statuses_are_violations() {
        let m = Modes::one(StepComplete);
        for s in [4, 5, 6, -1] {
            assert!(advance(m, Kind::Reset, s, true, false).is_err());
        }
    }

    #[test]
    fn restoring_a_state_saved_in_step_failed_gives_step_complete() {
        let saved = Modes::one(StepFailed);
        let r = advance(Modes::one(Terminated), Kind::SetState(saved), OK, true, false);
        assert_eq!(r, Ok(Modes::one(StepComplete)));
    }
}
