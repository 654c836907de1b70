//! Deterministic GUID of a model interface, and the hashes behind it.
//!
//! The GUID is FNV-1a/128 over a canonical text of the model constants and every attribute of every variable,
//! formatted as a UUID (version 8, RFC 9562 variant) in braces. Any interface change gives a new GUID, so an
//! FMU binary never accepts a stale modelDescription.xml.

use std::fmt::Write as _;

use crate::variables::{Start, Variable};
use crate::FmuModel;

/// FNV-1a, 128 bit.
pub fn fnv1a128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes.iter().fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

/// FNV-1a, 64 bit (checksum of serialized FMU states).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    const OFFSET: u64 = 0xcbf29ce484222325;
    const PRIME: u64 = 0x100000001b3;
    bytes.iter().fold(OFFSET, |h, &b| (h ^ b as u64).wrapping_mul(PRIME))
}

/// Canonical text of the interface (identifier, experiment, table) that the GUID hashes.
pub fn canonical_interface(
    identifier: &str,
    model_name: &str,
    experiment: (f64, f64, f64),
    vars: &[Variable],
) -> String {
    let f = |x: f64| format!("{:016x}", x.to_bits());
    let of = |x: Option<f64>| x.map_or("-".to_string(), f);
    let mut s = String::new();
    let _ =
        writeln!(s, "fmi2-cs|{identifier}|{model_name}|{}|{}|{}", f(experiment.0), f(experiment.1), f(experiment.2));
    for (vr, v) in vars.iter().enumerate() {
        let start = match &v.start {
            None => "-".to_string(),
            Some(Start::Real(x)) => format!("r{}", f(*x)),
            Some(Start::Integer(i)) => format!("i{i}"),
            Some(Start::Boolean(b)) => format!("b{b}"),
            Some(Start::String(t)) => format!("s{}:{t}", t.len()),
        };
        let _ = writeln!(
            s,
            "{vr}|{}:{}|{:?}|{:?}|{:?}|{:?}|{start}|{}|{}|{}|{:?}|{}:{}",
            v.name.len(),
            v.name,
            v.ty,
            v.causality,
            v.variability,
            v.initial,
            v.unit.unwrap_or("-"),
            of(v.min),
            of(v.max),
            v.feedthrough,
            v.description.len(),
            v.description
        );
    }
    s
}

/// Format 128 bits as `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}` (UUIDv8 version and variant bits set).
pub fn format_guid(h: u128) -> String {
    let h = (h & !(0xF << 76)) | (0x8 << 76); // version 8
    let h = (h & !(0x3 << 62)) | (0x2 << 62); // variant 10
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (h >> 96) as u32,
        (h >> 80) as u16,
        (h >> 64) as u16,
        (h >> 48) as u16,
        h & 0xFFFF_FFFF_FFFF
    )
}

/// GUID of a variable table (see the module doc).
pub fn guid_of(identifier: &str, model_name: &str, experiment: (f64, f64, f64), vars: &[Variable]) -> String {
    format_guid(fnv1a128(canonical_interface(identifier, model_name, experiment, vars).as_bytes()))
}

/// The GUID of model `M`, as written to modelDescription.xml and checked by `fmi2Instantiate`.
pub fn guid<M: FmuModel>() -> String {
    guid_of(M::MODEL_IDENTIFIER, M::MODEL_NAME, M::DEFAULT_EXPERIMENT, &M::variables())
}
