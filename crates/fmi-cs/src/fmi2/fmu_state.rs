//! FMU states (`fmi2GetFMUstate` & co.) and their versioned, checksummed serialization.
//!
//! An [`FmuState`] is a self-contained copy: a clone of the model plus what the instance restores besides
//! it (the state-machine state and the experiment). It does not reference the instance that made it, so it
//! can be set into another instance of the same model and freed after its instance was freed.
//!
//! Serialized layout (all integers little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 4 | magic `b"F2CS"` |
//! | 4 | format version of this layout, `u32` ([`FORMAT_VERSION`]) |
//! | 4 | version of the model's own encoding, `u32` ([`Model::STATE_VERSION`]) |
//! | 4 + n | GUID of the model: length `u32`, then its UTF-8 bytes |
//! | 8 | payload length `u64` |
//! | payload | `postcard` encoding of [`Snapshot`] (state-machine state, experiment, model) |
//! | 4 | CRC-32 (IEEE, `crc32fast`) of all bytes before it |

use serde::{de::DeserializeOwned, Deserialize, Serialize};

use super::model::{Experiment, Model};
use super::state_table::State;

/// First four bytes of every serialized FMU state ("fmi-cs state").
pub const MAGIC: [u8; 4] = *b"F2CS";
/// Version of the layout above and of [`Snapshot`]'s own fields; a model's changes are its
/// [`Model::STATE_VERSION`]'s (4: the model's version has its own field; 1 to 3 also counted VehicleRide's
/// changes, with the magic `b"VRFS"`).
pub const FORMAT_VERSION: u32 = 4;
/// Marks a live [`FmuState`] (a best-effort check of pointers handed back by the importer).
pub(crate) const LIVE_TAG: u64 = 0x4652_4553_5441_5445; // "FRESTATE"

/// The importer's `fmi2FMUstate*` in/out parameter as the instance uses it: a slot that is empty or holds one
/// live state. The C boundary implements it over the raw pointer, so the instance stores and frees states
/// without touching one.
pub trait FmuStateSlot<M> {
    /// Whether the slot holds no state.
    fn is_empty(&self) -> bool;
    /// Stores `state`: overwrites the state already in the slot (the standard's reuse of a previously returned
    /// `fmi2FMUstate`), or allocates a new one.
    fn store(&mut self, state: FmuState<M>);
    /// Frees the state in the slot (if any) and empties the slot.
    fn free(&mut self);
}

/// Everything an FMU state restores.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "M: Serialize + DeserializeOwned")]
pub struct Snapshot<M> {
    /// The state-machine state when the FMU state was taken.
    pub state: State,
    /// The experiment set by `fmi2SetupExperiment` (`None`: not set yet).
    pub experiment: Option<Experiment>,
    pub model: M,
}

/// The object behind an `fmi2FMUstate` pointer.
pub struct FmuState<M> {
    pub(crate) tag: u64,
    /// GUID of the model that made it (refuses states of another FMU).
    pub(crate) guid: &'static str,
    pub snapshot: Snapshot<M>,
}

impl<M: Model> FmuState<M> {
    pub fn new(snapshot: Snapshot<M>) -> Self {
        Self { tag: LIVE_TAG, guid: M::guid(), snapshot }
    }

    /// Whether this looks like a live state of model `M`.
    pub fn is_valid(&self) -> bool {
        self.tag == LIVE_TAG && self.guid == M::guid()
    }
}

impl<M> Drop for FmuState<M> {
    fn drop(&mut self) {
        // A use after free then fails the tag check more often than not.
        self.tag = 0;
    }
}

const HEADER_FIXED: usize = 4 + 4 + 4 + 4; // magic, layout version, model version, GUID length
const TRAILER: usize = 4; // CRC-32

/// Serializes a snapshot of model `M` (layout in the module docs).
pub fn serialize<M: Model>(snapshot: &Snapshot<M>) -> Result<Vec<u8>, String> {
    let payload = postcard::to_allocvec(snapshot).map_err(|e| format!("the FMU state could not be encoded: {e}."))?;
    let guid = M::guid().as_bytes();
    let mut out = Vec::with_capacity(HEADER_FIXED + guid.len() + 8 + payload.len() + TRAILER);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&M::STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// Reads bytes written by [`serialize`] for model `M`; every rejection is one sentence.
/// Does not call [`Model::after_deserialize`] (the instance does).
pub fn deserialize<M: Model>(bytes: &[u8]) -> Result<Snapshot<M>, String> {
    let n = bytes.len();
    if n < MAGIC.len() || bytes[..4] != MAGIC {
        return Err(format!(
            "the {n} bytes are not a serialized FMU state of this FMU (they do not start with the magic bytes \"F2CS\")."
        ));
    }
    if n < HEADER_FIXED {
        return Err(format!("the serialized FMU state is truncated: {n} bytes are too few for its header."));
    }
    let version = u32::from_le_bytes(bytes[4..8].try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(format!(
            "the serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION} only."
        ));
    }
    let model_version = u32::from_le_bytes(bytes[8..12].try_into().unwrap());
    if model_version != M::STATE_VERSION {
        return Err(format!(
            "the serialized FMU state holds the model's state in version {model_version}; this FMU reads version {} \
             only.",
            M::STATE_VERSION
        ));
    }
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let guid_end = HEADER_FIXED.checked_add(guid_len).filter(|&e| e.checked_add(8).is_some_and(|e8| e8 <= n));
    let Some(guid_end) = guid_end else {
        return Err(format!(
            "the serialized FMU state is truncated: {n} bytes cannot hold its header with a GUID of {guid_len} bytes."
        ));
    };
    let guid = &bytes[HEADER_FIXED..guid_end];
    if guid != M::guid().as_bytes() {
        return Err(format!(
            "the serialized FMU state belongs to the FMU with GUID \"{}\", not to this one (GUID \"{}\").",
            String::from_utf8_lossy(guid),
            M::guid()
        ));
    }
    let payload_len = u64::from_le_bytes(bytes[guid_end..guid_end + 8].try_into().unwrap());
    let payload_start = guid_end + 8;
    let expected = usize::try_from(payload_len)
        .ok()
        .and_then(|p| payload_start.checked_add(p))
        .and_then(|e| e.checked_add(TRAILER));
    match expected {
        Some(e) if e == n => {}
        Some(e) if e > n => {
            return Err(format!(
                "the serialized FMU state is truncated: it has {n} bytes, its header announces {e}."
            ))
        }
        Some(e) => {
            return Err(format!(
                "the serialized FMU state has {} trailing bytes: it has {n} bytes, its header announces {e}.",
                n - e
            ))
        }
        None => {
            return Err(format!(
                "the serialized FMU state is truncated: its header announces a payload of {payload_len} bytes, it has {n} bytes in all."
            ))
        }
    }
    let crc_at = n - TRAILER;
    let stored = u32::from_le_bytes(bytes[crc_at..].try_into().unwrap());
    let computed = crc32fast::hash(&bytes[..crc_at]);
    if stored != computed {
        return Err(format!(
            "the serialized FMU state is corrupted: its CRC-32 is {stored:#010x}, its content gives {computed:#010x}."
        ));
    }
    let (snapshot, rest) = postcard::take_from_bytes(&bytes[payload_start..crc_at])
        .map_err(|e| format!("the serialized FMU state could not be decoded: {e}."))?;
    if !rest.is_empty() {
        return Err(format!(
            "the serialized FMU state could not be decoded: {} bytes of its payload are left over.",
            rest.len()
        ));
    }
    Ok(snapshot)
}
