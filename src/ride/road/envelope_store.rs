//! The tandem cam's w along a road, made once per process and shared by every instance on the same road with the
//! same cam (a second instance, a repeated set-up, a restored state find it here).
//!
//! Generated roads (Spectral, Harmonic, Wiener) are endless: their w is kept in blocks of
//! [`BLOCK`](super::enveloped::BLOCK) m of distance, each a pure function of its [`BlockKey`] (the road's
//! parameters, the cam, the block's index), so a block from the store has the bits its instance would compute. An
//! OpenCRG track is finite: its w is made for the whole track at once, and from it each axle's q_eff
//! ([`TrackProfile`]), kept beside the track (the key holds the track itself, so it lives while they do). Both
//! stores hold at most a quarter of [`DEFAULT_LIMIT_MIB`](super::DEFAULT_LIMIT_MIB) MiB each (8 MiB), or of what
//! [`LIMIT_VARIABLE`] says, and evict the least recently used entry: a quarter, because one drive fills them with
//! the road it drove (about 850 bytes a metre of the default road), which only another instance on that road reads
//! again.
use std::hash::{Hash, Hasher};
use std::sync::{Arc, LazyLock};

use crg::Track;

use super::segment_store::{DEFAULT_LIMIT_MIB, LIMIT_VARIABLE};
use super::track_effective::TrackProfile;
use super::w_block::WBlock;
use crate::ride::shared_lru::{SharedLru, StoreStats};
use crate::ride::tyre::Cam;

/// The cam's shape as bits (a, b, c).
pub(super) fn cam_bits(cam: &Cam) -> [u64; 3] {
    [cam.a.to_bits(), cam.b.to_bits(), cam.c.to_bits()]
}

/// Everything a block of a generated road's w depends on: the road's parameters (generator, seed, class and the
/// spectrum's f64 fields as bits), the cam and the block's index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) struct BlockKey {
    pub road: [u64; 8],
    pub cam: [u64; 3],
    pub block: i64,
}

/// The track a [`TrackProfile`] belongs to, by identity: every instance on one read of a CRG file shares its
/// `Arc<Track>`; holding it keeps its address from being reused while the entry lives.
#[derive(Clone, Debug)]
pub(super) struct TrackId(pub Arc<Track>);

impl PartialEq for TrackId {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}
impl Eq for TrackId {}
impl Hash for TrackId {
    fn hash<H: Hasher>(&self, state: &mut H) {
        (Arc::as_ptr(&self.0) as usize).hash(state);
    }
}

/// Everything a track's w depends on: the track, the border mode (its FMI value) and the cam; and an axle's q_eff
/// besides on its cams' spacing (`spacing`: its bits, those of 0.0 for w itself).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(super) struct TrackKey {
    pub track: TrackId,
    pub border: i32,
    pub cam: [u64; 3],
    pub spacing: u64,
}

fn limit() -> usize {
    let mib = std::env::var(LIMIT_VARIABLE).ok().and_then(|v| v.trim().parse::<usize>().ok());
    mib.unwrap_or(DEFAULT_LIMIT_MIB).saturating_mul(1 << 20) / 4
}

pub(super) static BLOCKS: LazyLock<SharedLru<BlockKey, WBlock>> = LazyLock::new(|| SharedLru::new(limit()));
pub(super) static TRACKS: LazyLock<SharedLru<TrackKey, TrackProfile>> = LazyLock::new(|| SharedLru::new(limit()));

/// What the shared envelope stores hold and have answered: [generated roads' blocks, OpenCRG tracks].
pub fn shared_envelopes() -> [StoreStats; 2] {
    [BLOCKS.stats(), TRACKS.stats()]
}

/// Sets both envelope stores' bound in bytes for the rest of the process (0: every instance makes its own w).
pub fn set_shared_envelope_limit(bytes: usize) {
    BLOCKS.set_limit(bytes);
    TRACKS.set_limit(bytes);
}

/// Empties both envelope stores (for benchmarks of a first instance).
pub fn clear_shared_envelopes() {
    BLOCKS.clear();
    TRACKS.clear();
}

/// Gives the stores' memory back (see `SharedLru::release`); `false` if another thread held one.
pub(crate) fn release_shared_envelopes() -> bool {
    let blocks = BLOCKS.release();
    let tracks = TRACKS.release();
    blocks && tracks
}
