//! FMU states behind `fmi2FMUstate` pointers, and their byte format for (de)serialization.
//!
//! Byte format (version 1), all integers little-endian:
//!
//! | bytes | content |
//! |---|---|
//! | 0..8 | magic `CGFMI2ST` |
//! | 8..12 | format version (u32) |
//! | 12..20 | payload length (u64) |
//! | 20..28 | FNV-1a/64 of the payload |
//! | 28.. | payload: postcard of `(guid: String, Snapshot<M>)` |
//!
//! Deserialization checks every field, the GUID (same interface), that the values fit the table, and that no
//! bytes are left over; any mismatch is an `Err` with a message, never a panic.

use crate::guid::fnv1a64;
use crate::instance::{Instance, Snapshot};
use crate::FmuModel;

pub const MAGIC: &[u8; 8] = b"CGFMI2ST";
pub const FORMAT_VERSION: u32 = 1;
const HEADER: usize = 28;

pub(crate) const STATE_MAGIC: u64 = 0x4347_4e43_5354_4154; // "CGNCSTAT"

/// What an `fmi2FMUstate` points to. `#[repr(C)]`: `magic` and `tag` sit at offsets 0 and 8 for every `M`,
/// so a foreign pointer can be rejected before the snapshot is touched.
#[repr(C)]
pub struct StateBox<M> {
    pub(crate) magic: u64,
    /// FNV-1a/64 of the GUID: a state of another FMU model is rejected.
    pub(crate) tag: u64,
    pub(crate) snap: Snapshot<M>,
}

pub(crate) fn tag_of(guid: &str) -> u64 {
    fnv1a64(guid.as_bytes())
}

/// Serialize a snapshot of `inst` (see the module doc).
pub fn serialize<M: FmuModel>(inst: &Instance<M>, snap: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(&(inst.guid(), snap)).map_err(|e| format!("postcard: {e}"))?;
    let mut out = Vec::with_capacity(HEADER + payload.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

/// Parse and validate bytes produced by [`serialize`] for an instance of the same FMU.
pub fn deserialize<M: FmuModel>(inst: &Instance<M>, bytes: &[u8]) -> Result<Snapshot<M>, String> {
    if bytes.len() < HEADER {
        return Err(format!("{} bytes is shorter than the {HEADER}-byte header", bytes.len()));
    }
    if &bytes[0..8] != MAGIC {
        return Err("not a serialized state of this FMU layer (bad magic)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(format!("state format version {version}, expected {FORMAT_VERSION}"));
    }
    let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
    let payload = &bytes[HEADER..];
    if len != payload.len() as u64 {
        return Err(format!("size mismatch: header says {len} payload bytes, got {}", payload.len()));
    }
    let sum = u64::from_le_bytes(bytes[20..28].try_into().expect("8 bytes"));
    if sum != fnv1a64(payload) {
        return Err("checksum mismatch (corrupted state)".into());
    }
    let ((guid, snap), rest): ((String, Snapshot<M>), _) =
        postcard::take_from_bytes(payload).map_err(|e| format!("undecodable state: {e}"))?;
    if !rest.is_empty() {
        return Err(format!("{} trailing bytes after the state", rest.len()));
    }
    if guid != inst.guid() {
        return Err(format!("state was saved by an FMU with GUID {guid}, this FMU has {}", inst.guid()));
    }
    inst.validate_snapshot(&snap)?;
    Ok(snap)
}
