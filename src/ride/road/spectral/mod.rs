//! Spectral (random-phase) road: independent inverse-FFT segments blended with power-complementary windows.
//!
//! **Lines.** A segment of `N` samples at spacing `dx` (length `L = N dx`) is one period of
//! `s(x) = Σ_k A_k cos(2π n_k x + φ_k)`, `n_k = k / L`, `A_k = √(2 Gd(n_k) / L)`, `φ_k = 2π U_k`, for every line
//! in the band (two-sided PSD `Gd/2` on the FFT's grid, one complex inverse FFT, real part).
//!
//! **Blending.** Segment `j` starts at grid index `j H` (`H = N/2`) and is multiplied by `w(t) = sin(π t / N)`,
//! `t = 0 … N−1`. Every grid point is covered by exactly two segments whose windows satisfy `w₁² + w₂² = 1`, so the
//! variance is exactly stationary, and since the segments are independent the autocorrelation is `R(τ) cos(π τ / L)`
//! at every position: the PSD is the line spectrum smeared by ±1/(2L) (half a line), with no seam and no repeat.
//!
//! **Grid and interpolation.** `dx = 0.1 / n_hi` (10 samples per shortest wave); between samples the profile is
//! Catmull-Rom (Keys a = −½) cubic. Its power gain at `n dx = 0.1` is 0.99624: the PSD loss at the band's upper edge
//! is 0.38 %; image power (aliases above the band) is 1.0e-5 of the in-band power there.
//!
//! **Segment length.** `N` is the power of two ≥ 16 (n_hi/n_lo)/0.1, so `L ≥ 16 / n_lo` (the lowest line sits at
//! ≥ 16 lines; a 1/3 octave at n_lo holds ≥ 3.7 lines). Defaults (0.011…2.83): `dx = 35.3 mm`, `N = 65536`,
//! `L = 2316 m` (25.5 / n_lo), line spacing 4.3e-4 cycle/m, 6528 lines (k = 26 … 6553).
//!
//! **Sub-bands.** If n_hi/n_lo exceeds 409.6 (so that `N` would exceed 65536), the band is split geometrically into
//! the fewest sub-bands with ratio ≤ 409.6, each its own independent generator with its own grid; the profile is
//! their sum (independent parts: the PSDs add). Lines of a sub-band are `lo ≤ n < hi` (the top one `≤ hi`).
//!
//! **Seeding.** Key (seed, Spectral); segment `j` of sub-band `b` uses stream `(b << 56) | (j mod 2^56)` (j two's
//! complement, so negative x works), one uniform per line in increasing frequency.
//!
//! **Lookup.** The grid is cached as blended half-segments `B_j` (grid indices `j H … j H + H − 1`,
//! `B_j[t] = seg_j[t] + seg_{j−1}[t + H]`, each sum computed once, so a grid value is one load). Each wheel keeps
//! a cursor: the half its last stencil lay in, that stencil's place in it and its cubic's coefficients. A call in
//! the same grid cell only evaluates the cubic (about every second call at 60 km/h and 1 ms); in the next cell
//! its stencil is the next slice of the half (all but 3 of every H cells); anything else (a jump, backwards, the
//! 3 cells whose stencil straddles two halves) is looked up. Every path reads the same grid values and evaluates
//! the same operations as a fresh lookup, so the bits are the same ([`Spectral::profile`], tested).
//!
//! **Memory.** At most [`CACHE_HALVES`] blended halves per sub-band (enough for two wheels whose stencils each
//! straddle two halves; the least recently used is evicted, never one a wheel's cursor holds). A generated
//! segment gives two raw halves; the one not blended yet waits among at most [`PENDING_HALVES`] (driving forward,
//! the upper half of `seg_j` for `B_{j+1}`; backward, the lower one for `B_j`) and is dropped once blended, so a
//! drive in one direction generates each segment once (once per wheel where the wheelbase exceeds a half-segment
//! and a half is evicted before the rear wheel reaches it). With the band's window (N values) and line amplitudes
//! (≤ N/10), computed once, that is ≤ 4 H + 4 H + N + N/10 = 5.1 N values: 2.55 MiB per sub-band for N = 65536,
//! whatever the distance (the cache fills up to that and stays; the complex FFT buffer and rustfft's scratch,
//! 1 MiB each, are allocated transiently per new segment). The cache is not serialized: it regenerates
//! bit-identically. Callgrind of the default hour host (60 km/h, 1 ms): `Road::heights` 106 instructions per call
//! for the lookup (both wheels), a segment 13.3 M (10.8 M of them the FFT; one per 1158 m, 192 per step over an
//! hour), plus once per sub-band the FFT plan (9.7 M) and the window and amplitudes (6.8 M).
//!
//! This file holds the generator's types and the [`Spectral`] API; one sub-band's lookup and generation are in
//! [`band`], the grid split and the cubic in [`interpolation`].

mod band;
mod interpolation;
#[cfg(test)]
mod tests;

use std::fmt;
use std::sync::Arc;

use rustfft::Fft;
use serde::{Deserialize, Serialize};

use super::params::RoadParams;

/// Samples per shortest wave is 1 / SAMPLE_FRACTION: `dx = SAMPLE_FRACTION / n_hi`.
pub const SAMPLE_FRACTION: f64 = 0.1;
/// Minimum segment length in wavelengths of the lowest frequency.
pub const MIN_WAVES: f64 = 16.0;
/// Largest segment, samples.
pub const MAX_SEGMENT: usize = 65536;
/// Smallest segment, samples.
pub const MIN_SEGMENT: usize = 256;
/// Blended half-segments cached per sub-band.
pub const CACHE_HALVES: usize = 4;
/// Raw half-segments waiting to be blended, per sub-band.
pub const PENDING_HALVES: usize = 4;
// Each wheel's cursor keeps its half from eviction: at least one must remain evictable.
const _: () = assert!(CACHE_HALVES > 2 && PENDING_HALVES >= 1);

/// Layout of one spectral sub-band, for documentation and tests.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentLayout {
    /// Lowest line included, cycle/m (≥ the sub-band's lower edge).
    pub min_frequency: f64,
    /// Highest line included, cycle/m.
    pub max_frequency: f64,
    /// Grid spacing, m.
    pub dx: f64,
    /// Samples per segment.
    pub samples: usize,
    /// Segment length `samples · dx`, m; segment `j` spans [j·length/2, j·length/2 + length).
    pub length: f64,
    /// Number of random-phase lines per segment.
    pub lines: usize,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct Spectral {
    bands: Vec<Band>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
struct Band {
    index: u64,
    seed: u32,
    roughness: f64,
    waviness: f64,
    dx: f64,
    n: usize,
    k_lo: usize,
    k_hi: usize,
    #[serde(skip)]
    cache: Cache,
}

#[derive(Clone, Default)]
struct Cache {
    clock: u64,
    /// Blended half-segments `B_j` (grid indices `j H … j H + H − 1`, `B_j[t] = seg_j[t] + seg_{j−1}[t + H]`),
    /// one per slot `s` at `blended[s H .. s H + H]`; `halves[s]` = (j, last use).
    blended: Vec<f64>,
    halves: Vec<(i64, u64)>,
    /// Raw windowed half-segments not blended yet, `index` r: `seg_{r/2}[0..H]` if r is even, `[H..N]` if odd.
    pending: Vec<Half>,
    plan: Option<Arc<dyn Fft<f64>>>,
    /// The window `sin(π t / N)`, `t = 0 … N−1`, and the line amplitudes `√(2 Gd(n_k) dn)`, `k = k_lo … k_hi`:
    /// the same for every segment of the band, so computed once (by the same expressions, so the same bits).
    window: Vec<f64>,
    amplitudes: Vec<f64>,
    /// Each wheel's ([`Wheel`]) half.
    cursors: [Cursor; 2],
    /// Segments fetched (from the shared store or generated) and generated here, so far (for tests).
    fetched: u64,
    generated: u64,
}

/// A raw half-segment waiting to be blended.
#[derive(Clone)]
struct Half {
    index: i64,
    /// Clock of the insertion.
    used: u64,
    data: Vec<f64>,
}

/// A raw half-segment for a blend: taken from the pending ones, or in place in its segment from its start.
enum Raw {
    Pending(Vec<f64>),
    InSegment(Arc<Vec<f64>>, usize),
}

impl std::ops::Deref for Raw {
    type Target = [f64];

    fn deref(&self) -> &[f64] {
        match self {
            Raw::Pending(v) => v,
            Raw::InSegment(segment, start) => &segment[*start..*start + segment.len() / 2],
        }
    }
}

/// Which wheel a lookup is for: each keeps its own cursor, since the two are a wheelbase apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Wheel {
    Front = 0,
    Rear = 1,
}

/// A wheel's last lookup, so that the next is cheap: the grid cell `[lo, hi)` of its grid index `i = lo`
/// (grid units; empty for none) and its cubic ([`cubic_coefficients`]), so that a call in the same cell (about
/// every second one at 60 km/h and 1 ms) only evaluates the cubic; `next = hi + 1` and, if the stencil lay in a
/// blended half, its position `at` in [`Cache::blended`] and `end` (the stencil of the next cell `[hi, next)` is
/// `blended[at + 1 ..]` if `at + 1 < end`; `end` 0 otherwise).
///
/// And the blended half the wheel's last stencil lay in, `B_j` in slot `slot` (`blended[start ..]`,
/// `start = slot H`): the stencil `i − 1 … i + 2` is `blended[start + k .. start + k + 4]` with `k = i − origin`,
/// `origin = j H + 1`, if `k < room` (`H − 3`; 0: no half).
#[derive(Clone, Copy)]
struct Cursor {
    lo: f64,
    hi: f64,
    next: f64,
    cubic: [f64; 4],
    at: usize,
    end: usize,
    origin: i64,
    start: usize,
    slot: usize,
    room: u64,
}

impl Default for Cursor {
    fn default() -> Cursor {
        let (lo, hi, next) = (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        Cursor { lo, hi, next, cubic: [0.0; 4], at: 0, end: 0, origin: 0, start: 0, slot: 0, room: 0 }
    }
}

/// Cells are kept for |i| below this, so that `lo`, `hi`, `next` stay exact in f64 over the (< H) cells a wheel
/// advances through in one half.
const CELL_LIMIT: u64 = (1 << 53) - MAX_SEGMENT as u64;

impl fmt::Debug for Cache {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let halves: Vec<i64> = self.halves.iter().map(|h| h.0).collect();
        let pending: Vec<i64> = self.pending.iter().map(|h| h.index).collect();
        f.debug_struct("Cache").field("halves", &halves).field("pending", &pending).finish()
    }
}

impl Spectral {
    pub fn new(p: &RoadParams) -> Spectral {
        let (lo, hi) = (p.min_frequency, p.max_frequency);
        let ratio = hi / lo;
        let r_max = MAX_SEGMENT as f64 * SAMPLE_FRACTION / MIN_WAVES;
        let nb = ((ratio.ln() / r_max.ln()) - 1e-12).ceil().max(1.0) as usize;
        let edge = |b: usize| {
            if b == 0 {
                lo
            } else if b == nb {
                hi
            } else {
                lo * ratio.powf(b as f64 / nb as f64)
            }
        };
        let bands = (0..nb)
            .map(|b| {
                let (e0, e1) = (edge(b), edge(b + 1));
                let dx = SAMPLE_FRACTION / e1;
                let need = (MIN_WAVES * (e1 / e0) / SAMPLE_FRACTION).ceil() as usize;
                let n = need.next_power_of_two().clamp(MIN_SEGMENT, MAX_SEGMENT);
                let len = n as f64 * dx;
                let k_lo = ((e0 * len).ceil() as usize).max(1);
                let k_hi = if b + 1 == nb { (e1 * len).floor() as usize } else { (e1 * len).ceil() as usize - 1 };
                Band {
                    index: b as u64,
                    seed: p.seed,
                    roughness: p.effective_roughness(),
                    waviness: p.waviness,
                    dx,
                    n,
                    k_lo,
                    k_hi: k_hi.min(n / 2 - 1),
                    cache: Cache::default(),
                }
            })
            .collect();
        Spectral { bands }
    }

    /// Height at `x`, looked up afresh (random access).
    pub fn profile(&mut self, x: f64) -> f64 {
        self.bands.iter_mut().map(|b| b.profile(x)).sum()
    }

    /// Height at `x` for `wheel`, bit-identical to [`Spectral::profile`], through the wheel's cursor (module docs,
    /// **Lookup**).
    pub fn profile_at(&mut self, x: f64, wheel: Wheel) -> f64 {
        self.bands.iter_mut().map(|b| b.profile_at(x, wheel)).sum()
    }

    /// `[profile_at(x_front, Front), profile_at(x_rear, Rear)]`; with one band (the sum `-0.0 + v` is `v`) without
    /// the loop, and inlined into the caller.
    #[inline(always)]
    pub fn heights(&mut self, x_front: f64, x_rear: f64) -> [f64; 2] {
        if let [b] = &mut self.bands[..] {
            return [b.profile_at(x_front, Wheel::Front), b.profile_at(x_rear, Wheel::Rear)];
        }
        self.heights_bands(x_front, x_rear)
    }

    #[inline(never)]
    fn heights_bands(&mut self, x_front: f64, x_rear: f64) -> [f64; 2] {
        [self.profile_at(x_front, Wheel::Front), self.profile_at(x_rear, Wheel::Rear)]
    }

    /// An upper bound of |q''| (1/m) over `[x0, x1]`: per sub-band the largest second derivative of the cubic
    /// on each cell there, `max(|c|, |c + 3d|)/dx²` from its coefficients [`interpolation::cubic_coefficients`]
    /// (q'' is linear in each cell), summed over the sub-bands.
    pub fn curvature_bound(&mut self, x0: f64, x1: f64) -> f64 {
        let mut bound = 0.0;
        for b in &mut self.bands {
            let (i0, _) = interpolation::grid_split(x0 / b.dx);
            let (i1, _) = interpolation::grid_split(x1 / b.dx);
            let mut m: f64 = 0.0;
            for i in i0..=i1 {
                m = m.max(interpolation::cell_bend(interpolation::cubic_coefficients(b.stencil(i, None))));
            }
            bound += m / (b.dx * b.dx);
        }
        bound
    }

    /// The grid spacing of a road of one sub-band (m); `None` with several.
    pub fn single_band_dx(&self) -> Option<f64> {
        match &self.bands[..] {
            [b] => Some(b.dx),
            _ => None,
        }
    }

    /// The cubics of the cells holding `[x0, x1]` on a road of one sub-band; `None` with several.
    pub fn cells(&mut self, x0: f64, x1: f64) -> Option<interpolation::Cells> {
        let [b] = &mut self.bands[..] else { return None };
        let (i0, _) = interpolation::grid_split(x0 / b.dx);
        let (i1, _) = interpolation::grid_split(x1 / b.dx);
        let grid = b.grid_range(i0 - 1, i1 + 2);
        let cubics = grid.windows(4).map(|p| interpolation::cubic_coefficients([p[0], p[1], p[2], p[3]])).collect();
        Some(interpolation::Cells { dx: b.dx, first: i0, cubics })
    }

    pub fn cached_samples(&self) -> usize {
        let band = |b: &Band| {
            let c = &b.cache;
            c.blended.len() + c.pending.len() * (b.n / 2) + c.window.len() + c.amplitudes.len()
        };
        self.bands.iter().map(band).sum()
    }

    pub fn layout(&self) -> Vec<SegmentLayout> {
        self.bands
            .iter()
            .map(|b| {
                let len = b.n as f64 * b.dx;
                SegmentLayout {
                    min_frequency: b.k_lo as f64 / len,
                    max_frequency: b.k_hi as f64 / len,
                    dx: b.dx,
                    samples: b.n,
                    length: len,
                    lines: b.k_hi + 1 - b.k_lo,
                }
            })
            .collect()
    }
}
