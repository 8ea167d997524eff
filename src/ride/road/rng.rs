//! Seeding: the version-stability contract of every road.
//!
//! * Generator: ChaCha8 ([`rand_chacha::ChaCha8Rng`]), a named, portable cipher-based generator.
//! * Key (32 bytes): bytes 0..4 = `seed` (u32, little-endian), bytes 4..8 = generator id (u32 LE: Spectral 1,
//!   Harmonic 2, Wiener 3), bytes 8..32 = the ASCII tag `b"vehicle-ride road key v1"`.
//! * Independent blocks use ChaCha streams (`set_stream`), always from word position 0; see each generator.
//! * Uniform on [0, 1): `(u >> 11) as f64 * 2^-53` from one `next_u64` (53 random bits, exact in f64).
//! * Standard normal: Box–Muller on a pair of uniforms `(u1, u2)` drawn in that order:
//!   `r = sqrt(-2 ln(1 - u1))`, `z0 = r cos(2π u2)`, `z1 = r sin(2π u2)` (`1 - u1` is in (0, 1], so ln is finite);
//!   both are used, `z0` first.
//!
//! The uniforms are bit-identical on every platform; values derived through `ln`, `sin`, `cos` are bit-identical
//! on one build and agree to rounding elsewhere (platform libm).
use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

use super::params::Generator;

const KEY_TAG: &[u8; 24] = b"vehicle-ride road key v1";

/// The 32-byte ChaCha8 key of (seed, generator), layout in the module docs.
pub fn key(seed: u32, generator: Generator) -> [u8; 32] {
    let mut k = [0u8; 32];
    k[0..4].copy_from_slice(&seed.to_le_bytes());
    k[4..8].copy_from_slice(&(generator as u32).to_le_bytes());
    k[8..32].copy_from_slice(KEY_TAG);
    k
}

/// ChaCha8 keyed by (seed, generator), on `stream`, at word position 0.
pub fn stream_rng(seed: u32, generator: Generator, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::from_seed(key(seed, generator));
    r.set_stream(stream);
    r
}

/// Uniform on [0, 1) from one `next_u64`: `(u >> 11) as f64 * 2^-53`.
#[inline]
pub fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The first `count` uniforms of (seed, generator, stream): the stability contract, pinned by a test.
pub fn seed_uniforms(seed: u32, generator: Generator, stream: u64, count: usize) -> Vec<f64> {
    let mut r = stream_rng(seed, generator, stream);
    (0..count).map(|_| uniform(&mut r)).collect()
}

/// Box–Muller standard normals drawn in pairs from a ChaCha8 stream; the spare of a pair is kept (and serialized).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normals {
    rng: ChaCha8Rng,
    spare: Option<f64>,
}

impl Normals {
    pub fn new(seed: u32, generator: Generator, stream: u64) -> Self {
        Normals { rng: stream_rng(seed, generator, stream), spare: None }
    }

    #[inline]
    pub fn next(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let u1 = uniform(&mut self.rng);
        let u2 = uniform(&mut self.rng);
        let r = (-2.0 * (1.0 - u1).ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
}
