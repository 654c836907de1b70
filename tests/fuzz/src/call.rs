//! One generated FMI call with all its arguments, as data: a case is a `Vec<Call>`, written to JSON as the
//! reproducer of a failure and replayed by `fmi-fuzz replay`.

use serde::{Deserialize, Serialize};

/// Reals as their Rust `Debug` text ("NaN", "inf", "5e-324"), which parses back to the same value: JSON has no
/// NaN or infinities.
mod real {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&format!("{x:?}"))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        let t = String::deserialize(d)?;
        t.parse().map_err(|_| serde::de::Error::custom(format!("not a real: {t:?}")))
    }
}

/// [`real`] for a `Vec<f64>`.
mod reals {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(x: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(x.iter().map(|v| format!("{v:?}")))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let t = Vec::<String>::deserialize(d)?;
        t.iter().map(|v| v.parse().map_err(|_| serde::de::Error::custom(format!("not a real: {v:?}")))).collect()
    }
}

/// A string argument.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum StrArg {
    /// A NULL pointer.
    Null,
    /// These bytes, NUL-terminated (interior NULs end the C string early; bytes need not be UTF-8).
    Bytes(Vec<u8>),
}

/// The GUID passed to `fmi2Instantiate`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum GuidArg {
    /// The model description's GUID.
    Valid,
    Other(StrArg),
}

/// The `fmuResourceLocation` passed to `fmi2Instantiate`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum ResourceArg {
    /// The `file://` URI of the unpacked `resources/` folder.
    Valid,
    Other(StrArg),
}

/// The `fmi2CallbackFunctions` passed to `fmi2Instantiate`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub enum Callbacks {
    /// Logger, calloc, free, no stepFinished, our environment.
    Full,
    /// The struct with a NULL logger.
    NullLogger,
    /// A NULL `functions` pointer.
    NullStruct,
}

/// Which component pointer a call passes.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub enum Comp {
    /// The live instance (NULL when there is none).
    Live,
    Null,
    /// A pointer to memory that is not an instance.
    Foreign,
}

/// A value-array shape for Get/Set: the arrays have `nvr` elements unless a pointer is NULL.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub enum Arrays {
    Valid,
    NullVr,
    NullValues,
}

/// The communication point passed to `fmi2DoStep`, relative to the FMU's last successful time (read with
/// `fmi2GetRealStatus` just before the step).
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub enum TimeArg {
    Current,
    /// Current time × (1 + rel), e.g. 1e-12 (within the layer's tolerance) or 1e-3 (not).
    Relative(#[serde(with = "real")] f64),
    Absolute(#[serde(with = "real")] f64),
}

/// The bytes passed to `fmi2DeSerializeFMUstate`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum DeserBytes {
    /// The last blob a successful `fmi2SerializeFMUstate` produced in this case (random bytes if none).
    LastSerialized,
    /// That blob cut to `len` bytes.
    Truncated(usize),
    /// That blob with the bit `bit` (modulo its length × 8) flipped.
    BitFlip(usize),
    /// That blob followed by these bytes.
    Trailing(Vec<u8>),
    Random(Vec<u8>),
    /// A NULL pointer with this size.
    Null(usize),
    /// That blob with these `(offset, byte)` writes into its payload (offsets modulo the payload length), the
    /// payload cut to `keep` bytes if shorter, and the header's length and checksum recomputed
    /// (docs/fmi.md §FMU state): reaches the decoder behind the checksum.
    Resealed {
        writes: Vec<(usize, u8)>,
        keep: usize,
    },
}

/// One FMI call.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub enum Call {
    GetTypesPlatform,
    GetVersion,
    Instantiate {
        name: StrArg,
        fmu_type: i32,
        guid: GuidArg,
        resource: ResourceArg,
        callbacks: Callbacks,
        visible: i32,
        logging: i32,
    },
    FreeInstance {
        comp: Comp,
    },
    SetDebugLogging {
        comp: Comp,
        on: i32,
        categories: Vec<StrArg>,
        null_array: bool,
    },
    SetupExperiment {
        comp: Comp,
        tol_defined: i32,
        #[serde(with = "real")]
        tol: f64,
        #[serde(with = "real")]
        start: f64,
        stop_defined: i32,
        #[serde(with = "real")]
        stop: f64,
    },
    EnterInit {
        comp: Comp,
    },
    ExitInit {
        comp: Comp,
    },
    Terminate {
        comp: Comp,
    },
    Reset {
        comp: Comp,
    },
    GetReal {
        comp: Comp,
        vrs: Vec<u32>,
        arrays: Arrays,
    },
    GetInteger {
        comp: Comp,
        vrs: Vec<u32>,
        arrays: Arrays,
    },
    GetBoolean {
        comp: Comp,
        vrs: Vec<u32>,
        arrays: Arrays,
    },
    GetString {
        comp: Comp,
        vrs: Vec<u32>,
        arrays: Arrays,
    },
    SetReal {
        comp: Comp,
        vrs: Vec<u32>,
        #[serde(with = "reals")]
        values: Vec<f64>,
        arrays: Arrays,
    },
    SetInteger {
        comp: Comp,
        vrs: Vec<u32>,
        values: Vec<i32>,
        arrays: Arrays,
    },
    SetBoolean {
        comp: Comp,
        vrs: Vec<u32>,
        values: Vec<i32>,
        arrays: Arrays,
    },
    SetString {
        comp: Comp,
        vrs: Vec<u32>,
        values: Vec<StrArg>,
        arrays: Arrays,
    },
    /// `fmi2GetFMUstate` into slot `slot` (NULL `FMUstate*` with `null_ptr`).
    GetState {
        comp: Comp,
        slot: usize,
        null_ptr: bool,
    },
    SetState {
        comp: Comp,
        slot: usize,
    },
    FreeState {
        comp: Comp,
        slot: usize,
        null_ptr: bool,
    },
    SerializedSize {
        comp: Comp,
        slot: usize,
        null_size: bool,
    },
    /// `fmi2SerializeFMUstate` with a buffer `short_by` bytes shorter than the size the FMU reported (or NULL).
    Serialize {
        comp: Comp,
        slot: usize,
        short_by: usize,
        null_buf: bool,
    },
    DeSerialize {
        comp: Comp,
        bytes: DeserBytes,
        slot: usize,
        null_ptr: bool,
    },
    GetDirectionalDerivative {
        comp: Comp,
        n: usize,
    },
    SetRealInputDerivatives {
        comp: Comp,
        n: usize,
    },
    GetRealOutputDerivatives {
        comp: Comp,
        n: usize,
    },
    DoStep {
        comp: Comp,
        tc: TimeArg,
        #[serde(with = "real")]
        h: f64,
        no_prior: i32,
    },
    CancelStep {
        comp: Comp,
    },
    GetStatus {
        comp: Comp,
        kind: i32,
        null_out: bool,
    },
    GetRealStatus {
        comp: Comp,
        kind: i32,
        null_out: bool,
    },
    GetIntegerStatus {
        comp: Comp,
        kind: i32,
        null_out: bool,
    },
    GetBooleanStatus {
        comp: Comp,
        kind: i32,
        null_out: bool,
    },
    GetStringStatus {
        comp: Comp,
        kind: i32,
        null_out: bool,
    },
}

/// Number of FMU-state slots a case uses.
pub const SLOTS: usize = 3;

impl Call {
    /// A well-formed co-simulation `fmi2Instantiate` named `name` (valid GUID, resource URI and callbacks), as the
    /// executor's follow-up and cleanup sequences start an instance.
    pub fn instantiate_valid(name: &[u8]) -> Self {
        Call::Instantiate {
            name: StrArg::Bytes(name.to_vec()),
            fmu_type: 1,
            guid: GuidArg::Valid,
            resource: ResourceArg::Valid,
            callbacks: Callbacks::Full,
            visible: 0,
            logging: 0,
        }
    }

    /// The C function name.
    pub fn name(&self) -> &'static str {
        match self {
            Call::GetTypesPlatform => "fmi2GetTypesPlatform",
            Call::GetVersion => "fmi2GetVersion",
            Call::Instantiate { .. } => "fmi2Instantiate",
            Call::FreeInstance { .. } => "fmi2FreeInstance",
            Call::SetDebugLogging { .. } => "fmi2SetDebugLogging",
            Call::SetupExperiment { .. } => "fmi2SetupExperiment",
            Call::EnterInit { .. } => "fmi2EnterInitializationMode",
            Call::ExitInit { .. } => "fmi2ExitInitializationMode",
            Call::Terminate { .. } => "fmi2Terminate",
            Call::Reset { .. } => "fmi2Reset",
            Call::GetReal { .. } => "fmi2GetReal",
            Call::GetInteger { .. } => "fmi2GetInteger",
            Call::GetBoolean { .. } => "fmi2GetBoolean",
            Call::GetString { .. } => "fmi2GetString",
            Call::SetReal { .. } => "fmi2SetReal",
            Call::SetInteger { .. } => "fmi2SetInteger",
            Call::SetBoolean { .. } => "fmi2SetBoolean",
            Call::SetString { .. } => "fmi2SetString",
            Call::GetState { .. } => "fmi2GetFMUstate",
            Call::SetState { .. } => "fmi2SetFMUstate",
            Call::FreeState { .. } => "fmi2FreeFMUstate",
            Call::SerializedSize { .. } => "fmi2SerializedFMUstateSize",
            Call::Serialize { .. } => "fmi2SerializeFMUstate",
            Call::DeSerialize { .. } => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative { .. } => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives { .. } => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives { .. } => "fmi2GetRealOutputDerivatives",
            Call::DoStep { .. } => "fmi2DoStep",
            Call::CancelStep { .. } => "fmi2CancelStep",
            Call::GetStatus { .. } => "fmi2GetStatus",
            Call::GetRealStatus { .. } => "fmi2GetRealStatus",
            Call::GetIntegerStatus { .. } => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus { .. } => "fmi2GetBooleanStatus",
            Call::GetStringStatus { .. } => "fmi2GetStringStatus",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hostile_reals_survive_the_json_reproducer() {
        let xs = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 5e-324, -0.0, f64::MAX, 0.1];
        let c = vec![
            Call::SetReal { comp: Comp::Live, vrs: vec![1; 7], values: xs.clone(), arrays: Arrays::Valid },
            Call::DoStep { comp: Comp::Live, tc: TimeArg::Absolute(f64::NAN), h: f64::NEG_INFINITY, no_prior: 0 },
        ];
        let back: Vec<Call> = serde_json::from_str(&serde_json::to_string(&c).unwrap()).unwrap();
        let Call::SetReal { values, .. } = &back[0] else { panic!("{back:?}") };
        assert!(values.iter().zip(&xs).all(|(a, b)| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())));
        let Call::DoStep { tc: TimeArg::Absolute(t), h, .. } = back[1] else { panic!("{back:?}") };
        assert!(t.is_nan() && h == f64::NEG_INFINITY);
    }
}
