//! The call-sequence generator: a case is a function of `(seed, case index)` through ChaCha8.
//!
//! Why not proptest: the oracle must survive a crashing or hanging FMU, so every case and every shrink
//! candidate has to run in a child process, and proptest's process isolation (`fork`, via rusty-fork) only
//! works inside the libtest harness of a `#[test]`, not in a long-running binary with a time budget. A seeded
//! generator keeps each case reproducible from two integers in any process, and `crate::shrink` removes calls
//! from a failing sequence (replayed in children) the way proptest's `Vec` shrinking would.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::call::*;
use crate::target::Target;
use harness::fmi::VarType;

/// Reals that break arithmetic: NaN, ±Inf, denormals, extremes, signed zeros.
const HOSTILE_REALS: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    5e-324,
    -5e-324,
    2.2250738585072e-308,
    f64::MAX,
    f64::MIN,
    1e300,
    -1e300,
    0.0,
    -0.0,
    1e-300,
    4.0e15,
];

/// Strings that break parsers, loggers and file lookups.
const HOSTILE_STRINGS: [&[u8]; 10] = [
    b"",
    b"%s%s%s%n%n%x",
    b"/nonexistent/file.bin",
    b"/",
    b"/dev/zero",
    b"file:///etc/passwd",
    b"..",
    b"\xff\xfe\xc0\x80",
    b"\xe2\x82",
    b"1e400",
];

/// The ChaCha8 stream of case `index` of run `seed`.
pub fn case_rng(seed: u64, index: u64) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&index.to_le_bytes());
    key[16..].copy_from_slice(b"cislunar-fmi-fuz");
    ChaCha8Rng::from_seed(key)
}

struct Gen<'a> {
    rng: ChaCha8Rng,
    target: &'a Target,
    /// Index into the nominal path instantiate → setup → enter → exit → step… → terminate.
    progress: usize,
}

/// Generates case `index` of run `seed` for `target`: 4–60 calls, starting with a valid `fmi2Instantiate`.
pub fn generate(target: &Target, seed: u64, index: u64) -> Vec<Call> {
    let mut g = Gen { rng: case_rng(seed, index), target, progress: 1 };
    let n = g.rng.random_range(4..=60);
    let mut calls = vec![Call::Instantiate {
        name: StrArg::Bytes(b"fuzz".to_vec()),
        fmu_type: 1,
        guid: GuidArg::Valid,
        resource: ResourceArg::Valid,
        callbacks: Callbacks::Full,
        visible: 0,
        logging: i32::from(g.rng.random_bool(0.5)),
    }];
    while calls.len() < n {
        let c = if g.rng.random_bool(0.45) { g.nominal() } else { g.any() };
        calls.push(c);
    }
    calls
}

impl Gen<'_> {
    fn chance(&mut self, p: f64) -> bool {
        self.rng.random_bool(p)
    }

    fn comp(&mut self) -> Comp {
        match self.rng.random_range(0..40) {
            0 => Comp::Null,
            1 => Comp::Foreign,
            _ => Comp::Live,
        }
    }

    fn arrays(&mut self) -> Arrays {
        match self.rng.random_range(0..30) {
            0 => Arrays::NullVr,
            1 => Arrays::NullValues,
            _ => Arrays::Valid,
        }
    }

    /// The next call of the nominal path (with plausible arguments), so that cases reach every state.
    fn nominal(&mut self) -> Call {
        let p = self.progress;
        self.progress += 1;
        match p {
            0 => {
                self.progress = 1;
                self.any_instantiate(true)
            }
            1 => {
                let (start, stop) = self.target.default_experiment.map_or((0.0, 100.0), |(a, b, _)| (a, b));
                Call::SetupExperiment {
                    comp: Comp::Live,
                    tol_defined: 0,
                    tol: 0.0,
                    start,
                    stop_defined: i32::from(self.chance(0.3)),
                    stop: stop.max(start + 1000.0),
                }
            }
            2 => {
                if self.chance(0.5) {
                    self.progress = 2;
                    self.set_call()
                } else {
                    Call::EnterInit { comp: Comp::Live }
                }
            }
            3 => Call::ExitInit { comp: Comp::Live },
            4..=12 => match self.rng.random_range(0..6) {
                0 => self.set_call(),
                1 => self.get_call(),
                2 => self.state_call(),
                _ => self.step(),
            },
            _ => {
                self.progress = if self.chance(0.5) { 0 } else { 4 };
                if self.chance(0.5) {
                    Call::Terminate { comp: Comp::Live }
                } else {
                    Call::Reset { comp: Comp::Live }
                }
            }
        }
    }

    fn step(&mut self) -> Call {
        let default_h = self.target.default_experiment.map_or(1.0, |(_, _, h)| h);
        let h = match self.rng.random_range(0..20) {
            0 => HOSTILE_REALS[self.rng.random_range(0..HOSTILE_REALS.len())],
            1 => -default_h,
            2 => default_h * 10.0,
            3 => default_h * 1e-6,
            _ => default_h,
        };
        let tc = match self.rng.random_range(0..20) {
            0 => TimeArg::Relative(1e-12),
            1 => TimeArg::Relative(1e-3),
            2 => TimeArg::Absolute(HOSTILE_REALS[self.rng.random_range(0..HOSTILE_REALS.len())]),
            _ => TimeArg::Current,
        };
        Call::DoStep { comp: self.comp(), tc, h, no_prior: self.rng.random_range(0..3) }
    }

    fn str_arg(&mut self) -> StrArg {
        match self.rng.random_range(0..12) {
            0 => StrArg::Null,
            1 => {
                StrArg::Bytes((0..self.rng.random_range(0..20_000)).map(|_| self.rng.random_range(1..=255u8)).collect())
            }
            2 | 3 => StrArg::Bytes((0..self.rng.random_range(0..64)).map(|_| self.rng.random()).collect()),
            _ => StrArg::Bytes(HOSTILE_STRINGS[self.rng.random_range(0..HOSTILE_STRINGS.len())].to_vec()),
        }
    }

    fn any_instantiate(&mut self, valid: bool) -> Call {
        let bad = !valid && self.chance(0.7);
        Call::Instantiate {
            name: if bad && self.chance(0.3) { self.str_arg() } else { StrArg::Bytes(b"fuzz".to_vec()) },
            fmu_type: if bad && self.chance(0.2) { self.rng.random_range(-2..4) } else { 1 },
            guid: if bad && self.chance(0.3) { GuidArg::Other(self.str_arg()) } else { GuidArg::Valid },
            resource: if bad && self.chance(0.4) { ResourceArg::Other(self.str_arg()) } else { ResourceArg::Valid },
            callbacks: match self.rng.random_range(0..10) {
                0 if bad => Callbacks::NullStruct,
                1 if bad => Callbacks::NullLogger,
                _ => Callbacks::Full,
            },
            visible: self.rng.random_range(-1..3),
            logging: self.rng.random_range(-1..3),
        }
    }

    /// Value references of type `ty`, sometimes of another type or out of range.
    fn vrs(&mut self, ty: VarType) -> Vec<u32> {
        let own = self.target.vrs_of(ty);
        let n_all = self.target.vars.len() as u32;
        let n = match self.rng.random_range(0..10) {
            0 => 0,
            1 => self.rng.random_range(10..200),
            _ => self.rng.random_range(1..6),
        };
        (0..n)
            .map(|_| match self.rng.random_range(0..25) {
                0 => u32::MAX,
                1 => n_all + self.rng.random_range(0..3),
                2 => self.rng.random(),
                3 | 4 if n_all > 0 => self.rng.random_range(0..n_all),
                _ if !own.is_empty() => own[self.rng.random_range(0..own.len())],
                _ => self.rng.random_range(0..n_all.max(1)),
            })
            .collect()
    }

    fn real_for(&mut self, vr: u32) -> f64 {
        let start = self.target.var(vr).and_then(|v| v.start.as_deref()).and_then(|s| s.parse::<f64>().ok());
        match (self.rng.random_range(0..10), start) {
            (0..=1, _) => HOSTILE_REALS[self.rng.random_range(0..HOSTILE_REALS.len())],
            (2, _) => f64::from_bits(self.rng.random()),
            (3..=5, Some(s)) => s,
            (6..=7, Some(s)) => s * (1.0 + self.rng.random_range(-0.5..0.5)),
            (_, Some(s)) if s != 0.0 => -s,
            _ => self.rng.random_range(-10.0..10.0),
        }
    }

    fn int_for(&mut self, vr: u32) -> i32 {
        let start = self.target.var(vr).and_then(|v| v.start.as_deref()).and_then(|s| s.parse::<i32>().ok());
        match (self.rng.random_range(0..8), start) {
            (0, _) => [i32::MIN, i32::MAX, -1, 0][self.rng.random_range(0..4)],
            (1, _) => self.rng.random(),
            (2..=4, Some(s)) => s,
            (5, Some(s)) => s.wrapping_add(self.rng.random_range(-3..4)),
            _ => self.rng.random_range(-5..100),
        }
    }

    fn string_for(&mut self, vr: u32) -> StrArg {
        let start = self.target.var(vr).and_then(|v| v.start.clone());
        match (self.rng.random_range(0..3), start) {
            (0, Some(s)) => StrArg::Bytes(s.into_bytes()),
            _ => self.str_arg(),
        }
    }

    fn set_call(&mut self) -> Call {
        let comp = self.comp();
        let arrays = self.arrays();
        match self.rng.random_range(0..6) {
            0..=2 => {
                let vrs = self.vrs(VarType::Real);
                let values = vrs.iter().map(|&v| self.real_for(v)).collect();
                Call::SetReal { comp, vrs, values, arrays }
            }
            3 => {
                let vrs = self.vrs(VarType::Integer);
                let values = vrs.iter().map(|&v| self.int_for(v)).collect();
                Call::SetInteger { comp, vrs, values, arrays }
            }
            4 => {
                let vrs = self.vrs(VarType::Boolean);
                let values = vrs.iter().map(|_| [0, 1, 1, 0, 2, -1, i32::MIN][self.rng.random_range(0..7)]).collect();
                Call::SetBoolean { comp, vrs, values, arrays }
            }
            _ => {
                let vrs = self.vrs(VarType::String);
                let values = vrs.iter().map(|&v| self.string_for(v)).collect();
                Call::SetString { comp, vrs, values, arrays }
            }
        }
    }

    fn get_call(&mut self) -> Call {
        let comp = self.comp();
        let arrays = self.arrays();
        match self.rng.random_range(0..4) {
            0 => Call::GetReal { comp, vrs: self.vrs(VarType::Real), arrays },
            1 => Call::GetInteger { comp, vrs: self.vrs(VarType::Integer), arrays },
            2 => Call::GetBoolean { comp, vrs: self.vrs(VarType::Boolean), arrays },
            _ => Call::GetString { comp, vrs: self.vrs(VarType::String), arrays },
        }
    }

    fn slot(&mut self) -> usize {
        self.rng.random_range(0..SLOTS)
    }

    fn random_bytes(&mut self, max: usize) -> Vec<u8> {
        (0..self.rng.random_range(0..max)).map(|_| self.rng.random()).collect()
    }

    fn state_call(&mut self) -> Call {
        let comp = self.comp();
        let slot = self.slot();
        match self.rng.random_range(0..12) {
            0..=2 => Call::GetState { comp, slot, null_ptr: self.chance(0.05) },
            3..=4 => Call::SetState { comp, slot },
            5 => Call::FreeState { comp, slot, null_ptr: self.chance(0.1) },
            6 => Call::SerializedSize { comp, slot, null_size: self.chance(0.1) },
            7..=8 => Call::Serialize {
                comp,
                slot,
                short_by: if self.chance(0.2) { self.rng.random_range(1..64) } else { 0 },
                null_buf: self.chance(0.05),
            },
            _ => {
                let bytes = match self.rng.random_range(0..10) {
                    0 | 1 => DeserBytes::LastSerialized,
                    2 => DeserBytes::Truncated(self.rng.random_range(0..4096)),
                    3 => DeserBytes::BitFlip(self.rng.random_range(0..1 << 20)),
                    4 => DeserBytes::Trailing(self.random_bytes(8).into_iter().chain([0]).collect()),
                    5 => DeserBytes::Null(self.rng.random_range(0..3)),
                    6 | 7 => DeserBytes::Resealed {
                        writes: (0..self.rng.random_range(1..6))
                            .map(|_| (self.rng.random_range(0..1 << 20), self.rng.random()))
                            .collect(),
                        keep: if self.chance(0.3) { self.rng.random_range(0..2048) } else { usize::MAX },
                    },
                    _ => DeserBytes::Random(self.random_bytes(300)),
                };
                Call::DeSerialize { comp, bytes, slot, null_ptr: self.chance(0.05) }
            }
        }
    }

    fn kind(&mut self) -> i32 {
        if self.chance(0.8) {
            self.rng.random_range(0..4)
        } else {
            self.rng.random()
        }
    }

    /// Any call, with hostile arguments.
    fn any(&mut self) -> Call {
        let comp = self.comp();
        match self.rng.random_range(0..30) {
            0 => Call::GetTypesPlatform,
            1 => Call::GetVersion,
            2 => self.any_instantiate(false),
            3 => Call::FreeInstance { comp },
            4 => Call::SetDebugLogging {
                comp,
                on: self.rng.random_range(-1..3),
                categories: (0..self.rng.random_range(0..4))
                    .map(|_| match self.rng.random_range(0..4) {
                        0 => self.str_arg(),
                        _ => StrArg::Bytes(
                            ["logAll", "logInfo", "logStatusError", "logStatusWarning"][self.rng.random_range(0..4)]
                                .as_bytes()
                                .to_vec(),
                        ),
                    })
                    .collect(),
                null_array: self.chance(0.1),
            },
            5 => {
                let pick = |g: &mut Self| {
                    if g.chance(0.3) {
                        HOSTILE_REALS[g.rng.random_range(0..HOSTILE_REALS.len())]
                    } else {
                        g.rng.random_range(-100.0..1e5)
                    }
                };
                Call::SetupExperiment {
                    comp,
                    tol_defined: self.rng.random_range(-1..3),
                    tol: pick(self),
                    start: pick(self),
                    stop_defined: self.rng.random_range(-1..3),
                    stop: pick(self),
                }
            }
            6 => Call::EnterInit { comp },
            7 => Call::ExitInit { comp },
            8 => Call::Terminate { comp },
            9 => Call::Reset { comp },
            10..=12 => self.get_call(),
            13..=16 => self.set_call(),
            17..=20 => self.state_call(),
            21 => Call::GetDirectionalDerivative { comp, n: self.rng.random_range(0..4) },
            22 => Call::SetRealInputDerivatives { comp, n: self.rng.random_range(0..4) },
            23 => Call::GetRealOutputDerivatives { comp, n: self.rng.random_range(0..4) },
            24 => self.step(),
            25 => Call::CancelStep { comp },
            26 => Call::GetStatus { comp, kind: self.kind(), null_out: self.chance(0.1) },
            27 => Call::GetRealStatus { comp, kind: self.kind(), null_out: self.chance(0.1) },
            28 => Call::GetBooleanStatus { comp, kind: self.kind(), null_out: self.chance(0.1) },
            _ => {
                if self.chance(0.5) {
                    Call::GetIntegerStatus { comp, kind: self.kind(), null_out: self.chance(0.1) }
                } else {
                    Call::GetStringStatus { comp, kind: self.kind(), null_out: self.chance(0.1) }
                }
            }
        }
    }
}
