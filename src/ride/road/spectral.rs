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
use std::fmt;
use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};
use serde::{Deserialize, Serialize};

use super::params::{Generator, RoadParams};
use super::rng::{stream_rng, uniform};
use super::segment_store::{SegmentKey, SEGMENTS};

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

/// `(fl as i64, f − fl)` with `fl = f.floor()` for a grid coordinate `f` (|f| < 2⁶³, as a road position in grid
/// units always is; beyond, the saturated ends, as before), bit for bit, without the libm call that the baseline
/// x86-64 target makes of `floor` (no SSE4.1 `roundsd`) and with one float-to-integer conversion. `t = ti as f64`
/// is `f` rounded toward 0. At or below `f`, it is the floor, and `f − t` the fraction (`+ 0.0` makes it +0 for
/// `f = −0`, as `−0 − floor(−0)` is); above, the floor is `ti − 1` and `t − 1.0` (exact).
#[inline]
fn grid_split(f: f64) -> (i64, f64) {
    let ti = f as i64;
    let t = ti as f64;
    if t > f {
        (ti.saturating_sub(1), f - (t - 1.0))
    } else {
        (ti, (f - t) + 0.0)
    }
}

/// Catmull-Rom (Keys a = −½) cubic through `p` at `t` ∈ [0, 1) between `p[1]` and `p[2]`:
/// `0.5 (2 p1 + t ((p2 − p0) + t ((2 p0 − 5 p1 + 4 p2 − p3) + t (3 (p1 − p2) + p3 − p0))))`, evaluated as
/// [`cubic`] of [`cubic_coefficients`] (the same operations in the same order).
#[inline]
fn catmull_rom(p: [f64; 4], t: f64) -> f64 {
    cubic(cubic_coefficients(p), t)
}

/// The bracketed coefficients of [`catmull_rom`]: `[2 p1, p2 − p0, 2 p0 − 5 p1 + 4 p2 − p3, 3 (p1 − p2) + p3 − p0]`.
#[inline]
fn cubic_coefficients([p0, p1, p2, p3]: [f64; 4]) -> [f64; 4] {
    [2.0 * p1, p2 - p0, 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3, 3.0 * (p1 - p2) + p3 - p0]
}

/// `0.5 (a + t (b + t (c + t d)))`.
#[inline]
fn cubic([a, b, c, d]: [f64; 4], t: f64) -> f64 {
    0.5 * (a + t * (b + t * (c + t * d)))
}

impl Band {
    /// Samples per half-segment, `H = N/2`.
    #[inline]
    fn half_len(&self) -> i64 {
        (self.n / 2) as i64
    }

    /// Catmull-Rom interpolation of the blended grid.
    fn profile(&mut self, x: f64) -> f64 {
        let (i, t) = grid_split(x / self.dx);
        let p = self.stencil(i, None);
        catmull_rom(p, t)
    }

    /// [`Band::profile`] through the wheel's cursor: the same grid values (each is `B_j[t]`, whichever way it is
    /// fetched) and the same interpolation, so the same bits.
    #[inline(always)]
    fn profile_at(&mut self, x: f64, wheel: Wheel) -> f64 {
        let f = x / self.dx;
        let cache = &mut self.cache;
        let c = &mut cache.cursors[wheel as usize];
        // In the last cell or the next (floor(f) is `lo` or `hi`; `t` is what [`grid_split`] gives).
        if f >= c.lo && f < c.hi {
            return cubic(c.cubic, (f - c.lo) + 0.0);
        }
        if f >= c.hi && f < c.next && c.at + 1 < c.end {
            let a = c.at + 1;
            if let Some(&p) = cache.blended.get(a..).and_then(|s| s.first_chunk::<4>()) {
                let t = (f - c.hi) + 0.0;
                (c.lo, c.hi, c.next, c.at) = (c.hi, c.next, c.next + 1.0, a);
                c.cubic = cubic_coefficients(p);
                return cubic(c.cubic, t);
            }
        }
        self.profile_at_cell(f, wheel)
    }

    /// [`Band::profile_at`] in another cell than the last or the next: the stencil from the wheel's half, or
    /// looked up (and the half moved).
    #[inline(never)]
    fn profile_at_cell(&mut self, f: f64, wheel: Wheel) -> f64 {
        let (i, t) = grid_split(f);
        let cache = &mut self.cache;
        let c = &mut cache.cursors[wheel as usize];
        let k = i.wrapping_sub(c.origin) as u64;
        let a = c.start.wrapping_add(k as usize);
        let p = match cache.blended.get(a..).and_then(|s| s.first_chunk::<4>()) {
            Some(&p) if k < c.room => {
                (c.at, c.end) = (a, c.start + c.room as usize);
                p
            }
            _ => self.stencil(i, Some(wheel)),
        };
        let c = &mut self.cache.cursors[wheel as usize];
        // The cell and the next ([`CELL_LIMIT`]: always on a road; else none).
        let lo = i as f64;
        (c.lo, c.hi, c.next) = if i.unsigned_abs() < CELL_LIMIT {
            (lo, lo + 1.0, lo + 2.0)
        } else {
            (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY)
        };
        c.cubic = cubic_coefficients(p);
        cubic(c.cubic, t)
    }

    /// Blended grid values at indices `i − 1 … i + 2`. With `wheel`, its cursor follows: to their half (and
    /// `at`) if they lie in one, else `end` 0.
    fn stencil(&mut self, i: i64, wheel: Option<Wheel>) -> [f64; 4] {
        let h = self.half_len();
        let j = (i - 1).div_euclid(h);
        if (i + 2).div_euclid(h) == j {
            let s = self.half(j);
            let start = s * h as usize;
            let (room, a) = (h as usize - 3, start + (i - 1 - j * h) as usize);
            if let Some(w) = wheel {
                let c = &mut self.cache.cursors[w as usize];
                *c = Cursor { origin: j * h + 1, start, slot: s, room: room as u64, at: a, end: start + room, ..*c };
            }
            let d = &self.cache.blended[a..a + 4];
            [d[0], d[1], d[2], d[3]]
        } else {
            if let Some(w) = wheel {
                self.cache.cursors[w as usize].end = 0;
            }
            // Across two halves (3 of every H positions).
            [self.grid(i - 1), self.grid(i), self.grid(i + 1), self.grid(i + 2)]
        }
    }

    /// Blended value at grid index `i` (x = i dx).
    fn grid(&mut self, i: i64) -> f64 {
        let h = self.half_len();
        let j = i.div_euclid(h);
        let s = self.half(j);
        self.cache.blended[s * h as usize + (i - j * h) as usize]
    }

    /// Slot of blended half `j`, blending it (into the slot of the least recently used half that no wheel's
    /// cursor holds) if needed: `B_j[t] = seg_j[t] + seg_{j−1}[t + H]`, the lower half of segment `j` plus the
    /// upper half of `j − 1`.
    fn half(&mut self, j: i64) -> usize {
        self.cache.clock += 1;
        let clock = self.cache.clock;
        if let Some(s) = self.cache.halves.iter().position(|h| h.0 == j) {
            self.cache.halves[s].1 = clock;
            return s;
        }
        // Both pending halves taken before a segment is generated, whose other half might evict one.
        let (lower, upper) = (self.take_pending(2 * j), self.take_pending(2 * j - 1));
        let lower = lower.unwrap_or_else(|| self.generate_raw(2 * j));
        let upper = upper.unwrap_or_else(|| self.generate_raw(2 * j - 1));
        let h = self.n / 2;
        let c = &mut self.cache;
        let blend = lower.iter().zip(upper.iter()).map(|(a, b)| a + b);
        if c.halves.len() < CACHE_HALVES {
            c.halves.push((j, clock));
            c.blended.extend(blend);
            return c.halves.len() - 1;
        }
        let held = |s: usize| c.cursors.iter().any(|k| k.room > 0 && k.slot == s);
        let s = (0..c.halves.len()).filter(|&s| !held(s)).min_by_key(|&s| c.halves[s].1).unwrap();
        c.halves[s] = (j, clock);
        for (v, b) in c.blended[s * h..(s + 1) * h].iter_mut().zip(blend) {
            *v = b;
        }
        s
    }

    /// Raw half `r` (`seg_{r/2}`, lower half if r is even, upper if odd) if it is pending, taken out.
    fn take_pending(&mut self, r: i64) -> Option<Raw> {
        let p = self.cache.pending.iter().position(|h| h.index == r)?;
        Some(Raw::Pending(self.cache.pending.swap_remove(p).data))
    }

    /// Raw half `r`, in its segment; the other half of the segment is kept pending (evicting the oldest pending
    /// one), copied, so that an instance's memory stays its own bound whatever the shared store keeps.
    fn generate_raw(&mut self, r: i64) -> Raw {
        let segment = self.segment(r.div_euclid(2));
        let h = self.n / 2;
        let (want, other) = if r.rem_euclid(2) == 0 { (0, h) } else { (h, 0) };
        let c = &mut self.cache;
        c.clock += 1;
        let keep = Half { index: r ^ 1, used: c.clock, data: segment[other..other + h].to_vec() };
        if c.pending.len() < PENDING_HALVES {
            c.pending.push(keep);
        } else {
            let s = (0..c.pending.len()).min_by_key(|&s| c.pending[s].used).unwrap();
            c.pending[s] = keep;
        }
        Raw::InSegment(segment, want)
    }

    /// Segment `j` from the process's shared store (`segment_store`), generated and kept there if missing.
    fn segment(&mut self, j: i64) -> Arc<Vec<f64>> {
        self.cache.fetched += 1;
        let key = SegmentKey {
            seed: self.seed,
            band: self.index,
            roughness: self.roughness.to_bits(),
            waviness: self.waviness.to_bits(),
            dx: self.dx.to_bits(),
            n: self.n,
            k_lo: self.k_lo,
            k_hi: self.k_hi,
            segment: j,
        };
        SEGMENTS.get_or_insert_with(key, || self.generate(j), |s| std::mem::size_of_val(&s[..]))
    }

    /// Segment `j`: windowed real part of one inverse FFT.
    #[inline(never)]
    fn generate(&mut self, j: i64) -> Vec<f64> {
        let n = self.n;
        if self.cache.window.len() != n {
            self.tables();
        }
        self.cache.generated += 1;
        let stream = (self.index << 56) | (j as u64 & ((1u64 << 56) - 1));
        let mut rng = stream_rng(self.seed, Generator::Spectral, stream);
        let mut buf = vec![Complex::new(0.0, 0.0); n];
        for (c, &a) in buf.iter_mut().skip(self.k_lo).zip(&self.cache.amplitudes) {
            let (s, co) = (std::f64::consts::TAU * uniform(&mut rng)).sin_cos();
            *c = Complex::new(a * co, a * s);
        }
        let plan = self.cache.plan.get_or_insert_with(|| FftPlannerScalar::new().plan_fft_inverse(n)).clone();
        plan.process(&mut buf);
        buf.iter().zip(&self.cache.window).map(|(c, w)| c.re * w).collect()
    }

    /// The band's window and line amplitudes ([`Cache::window`], [`Cache::amplitudes`]).
    #[cold]
    fn tables(&mut self) {
        let n = self.n;
        let len = n as f64 * self.dx;
        let dn = 1.0 / len;
        self.cache.amplitudes = (self.k_lo..=self.k_hi)
            .map(|k| {
                let nk = k as f64 * dn;
                let gd = self.roughness * (nk / super::params::N0).powf(-self.waviness);
                (2.0 * gd * dn).sqrt()
            })
            .collect();
        let w = std::f64::consts::PI / n as f64;
        self.cache.window = (0..n).map(|t| (w * t as f64).sin()).collect();
    }
}

#[cfg(test)]
mod tests {
    use std::collections::HashMap;

    use rustfft::num_complex::Complex;
    use rustfft::FftPlannerScalar;

    use std::sync::Mutex;

    use super::super::params::{Generator, RoadClass, RoadParams, N0};
    use super::super::rng::{stream_rng, uniform};
    use super::super::segment_store::{set_shared_segment_limit, shared_segments, DEFAULT_LIMIT_MIB};
    use super::{grid_split, Band, Spectral, Wheel, CACHE_HALVES, PENDING_HALVES};

    const WHEELBASE: f64 = 2.6;

    /// The tests that fill or bound the process's shared segment store, one at a time.
    static STORE_TESTS: Mutex<()> = Mutex::new(());

    /// Segment `j` as the generator computed it before the window and the amplitudes were tables (the window
    /// `sin` and the line amplitudes per sample and line of every segment).
    fn reference_segment(b: &Band, j: i64) -> Vec<f64> {
        let n = b.n;
        let len = n as f64 * b.dx;
        let dn = 1.0 / len;
        let stream = (b.index << 56) | (j as u64 & ((1u64 << 56) - 1));
        let mut rng = stream_rng(b.seed, Generator::Spectral, stream);
        let mut buf = vec![Complex::new(0.0, 0.0); n];
        for (k, c) in buf.iter_mut().enumerate().take(b.k_hi + 1).skip(b.k_lo) {
            let nk = k as f64 * dn;
            let gd = b.roughness * (nk / N0).powf(-b.waviness);
            let a = (2.0 * gd * dn).sqrt();
            let (s, co) = (std::f64::consts::TAU * uniform(&mut rng)).sin_cos();
            *c = Complex::new(a * co, a * s);
        }
        FftPlannerScalar::new().plan_fft_inverse(n).process(&mut buf);
        let w = std::f64::consts::PI / n as f64;
        buf.iter().enumerate().map(|(t, c)| c.re * (w * t as f64).sin()).collect()
    }

    /// The road as it was computed before the blended halves: every grid value `seg_j[t] + seg_{j−1}[t + H]`
    /// from freshly generated raw segments ([`reference_segment`]), `floor`, the Catmull-Rom cubic in one
    /// expression, the sum over sub-bands.
    struct Reference {
        bands: Vec<Band>,
        segments: HashMap<(usize, i64), Vec<f64>>,
    }

    impl Reference {
        fn new(p: &RoadParams) -> Reference {
            Reference { bands: Spectral::new(p).bands, segments: HashMap::new() }
        }

        fn segment(&mut self, b: usize, j: i64) -> &[f64] {
            let band = &self.bands[b];
            self.segments.entry((b, j)).or_insert_with(|| reference_segment(band, j))
        }

        fn grid(&mut self, b: usize, i: i64) -> f64 {
            let h = (self.bands[b].n / 2) as i64;
            let j = i.div_euclid(h);
            let t = (i - j * h) as usize;
            let va = self.segment(b, j)[t];
            va + self.segment(b, j - 1)[t + h as usize]
        }

        fn band_profile(&mut self, b: usize, x: f64) -> f64 {
            let f = x / self.bands[b].dx;
            let fl = f.floor();
            let t = f - fl;
            let i = fl as i64;
            let [p0, p1, p2, p3] = [self.grid(b, i - 1), self.grid(b, i), self.grid(b, i + 1), self.grid(b, i + 2)];
            0.5 * (2.0 * p1
                + t * ((p2 - p0) + t * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + t * (3.0 * (p1 - p2) + p3 - p0))))
        }

        fn profile(&mut self, x: f64) -> f64 {
            (0..self.bands.len()).map(|b| self.band_profile(b, x)).sum()
        }
    }

    fn cases() -> Vec<(&'static str, RoadParams)> {
        let p = RoadParams::default();
        vec![
            ("default", p.clone()),
            ("short segments", RoadParams { min_frequency: 0.5, ..p.clone() }),
            ("sub-bands", RoadParams { min_frequency: 0.002, max_frequency: 10.0, seed: 7, ..p.clone() }),
            // Half-segments of 0.5 m, shorter than the wheelbase: the wheels never share one.
            ("halves under the wheelbase", RoadParams { min_frequency: 20.0, max_frequency: 25.0, seed: 3, ..p }),
        ]
    }

    /// Half-segment length of the longest sub-band, m.
    fn longest_half(s: &Spectral) -> f64 {
        s.bands.iter().map(|b| (b.n / 2) as f64 * b.dx).fold(0.0, f64::max)
    }

    #[test]
    fn segments_from_the_tables_equal_the_per_segment_computation() {
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for (name, p) in cases() {
            let mut s = Spectral::new(&p);
            for b in &mut s.bands {
                for j in [-3, -1, 0, 1, 7] {
                    let reference = reference_segment(b, j);
                    assert_eq!(bits(&b.generate(j)), bits(&reference), "{name}: band {} seg {j}", b.index);
                    assert_eq!(bits(&b.segment(j)), bits(&reference), "{name}: band {} seg {j}, shared", b.index);
                }
            }
        }
    }

    /// The lookups (`profile_at` for each wheel, the front at `x` and the rear a wheelbase behind, and the fresh
    /// `profile`) equal [`Reference`] bit for bit, over drives that cross several half-segment boundaries of every
    /// sub-band from negative x: forward at a speed that varies, crawls and stops; backward; jumps back and
    /// forth; and sweeps of a few grid cells around every boundary. Forward, each segment is fetched once
    /// (once per wheel where the halves are shorter than the wheelbase), and the cache stays within its bound.
    #[test]
    fn lookups_equal_the_blend_of_fresh_raw_segments() {
        // Its sub-bands would fill the shared store with hundreds of segments.
        let _alone = STORE_TESTS.lock().unwrap_or_else(|e| e.into_inner());
        for (name, p) in cases() {
            let mut road = Spectral::new(&p);
            let mut fresh = Spectral::new(&p);
            let mut reference = Reference::new(&p);
            let half = longest_half(&road);
            let (x0, x1) = (-1.2 * half, 3.3 * half);
            let mut check = |road: &mut Spectral, fresh: &mut Spectral, x: f64, what: &str| {
                let [front, rear] = road.heights(x, x - WHEELBASE);
                let (rf, rr) = (reference.profile(x), reference.profile(x - WHEELBASE));
                assert_eq!(front.to_bits(), rf.to_bits(), "{name}: {what}: front at {x}");
                assert_eq!(rear.to_bits(), rr.to_bits(), "{name}: {what}: rear at {}", x - WHEELBASE);
                assert_eq!(road.profile_at(x, Wheel::Front).to_bits(), rf.to_bits(), "{name}: {what}: again at {x}");
                assert_eq!(fresh.profile(x).to_bits(), rf.to_bits(), "{name}: {what}: fresh at {x}");
            };
            // Forward: 300 000 steps (60 000 in debug builds), 0.1 … 1.9 × the mean step, stopped for 500 steps
            // every 40 000.
            let steps = if cfg!(debug_assertions) { 60_000 } else { 300_000 };
            let mean = (x1 - x0) / steps as f64;
            let (mut x, mut i) = (x0, 0);
            while x < x1 {
                check(&mut road, &mut fresh, x, "forward");
                if i % 40_000 >= 500 {
                    x += mean * (1.0 + 0.9 * (i as f64 * 3e-4).sin());
                }
                i += 1;
            }
            let bound = |s: &Spectral| {
                s.bands.iter().map(|b| (CACHE_HALVES + PENDING_HALVES) * b.n / 2 + b.n + b.n / 10).sum::<usize>()
            };
            assert!(road.cached_samples() <= bound(&road), "{name}: {} cached", road.cached_samples());
            // Each segment the wheels' stencils need is fetched once; once per wheel where the wheels are in
            // different halves (a half one wheel blended, evicted before the other wheel comes, is blended anew).
            let generated_once = |s: &Spectral, (a, b): (f64, f64), what: &str| {
                for band in &s.bands {
                    let h = (band.n / 2) as i64;
                    let grid = |x: f64| (x / band.dx).floor() as i64;
                    // Halves j_lo … j_hi of the stencils of a wheel driving over [a, b], of segments j − 1 and j.
                    let segments = |a: f64, b: f64| ((grid(a) - 1).div_euclid(h) - 1)..=(grid(b) + 2).div_euclid(h);
                    let (front, rear) = (segments(a, b), segments(a - WHEELBASE, b - WHEELBASE));
                    let per_wheel = front.clone().count() + rear.clone().count();
                    let mut both: Vec<i64> = front.chain(rear).collect();
                    both.sort();
                    both.dedup();
                    let n = band.cache.fetched as usize;
                    eprintln!("{name}: {what}: band {}: {n} segments fetched, {} needed", band.index, both.len());
                    if h as f64 * band.dx > 2.0 * WHEELBASE {
                        assert_eq!(n, both.len(), "{name}: {what}: band {}", band.index);
                    } else {
                        assert!(n >= both.len() && n <= per_wheel, "{name}: {what}: band {}", band.index);
                    }
                }
            };
            generated_once(&road, (x0, x1), "forward");
            // Backward over the first boundaries, on a new road.
            let mut back = Spectral::new(&p);
            let mut x = 1.1 * half;
            while x > -0.6 * half {
                check(&mut back, &mut fresh, x, "backward");
                x -= 0.37 * mean;
            }
            generated_once(&back, (x, 1.1 * half), "backward");
            assert!(back.cached_samples() <= bound(&back), "{name}: {} cached", back.cached_samples());
            let mut u = 0x9e3779b97f4a7c15u64;
            for _ in 0..500 {
                u ^= u << 13;
                u ^= u >> 7;
                u ^= u << 17;
                let x = x0 + (x1 - x0) * ((u >> 11) as f64 / (1u64 << 53) as f64);
                check(&mut road, &mut fresh, x, "jump");
            }
            // Around every boundary of every sub-band, forward then backward, by a quarter cell.
            for b in 0..road.bands.len() {
                let (dx, h) = (road.bands[b].dx, (road.bands[b].n / 2) as i64);
                for j in (x0 / (h as f64 * dx)).ceil() as i64..=(x1 / (h as f64 * dx)) as i64 {
                    let sweep: Vec<f64> = (-24..24).map(|q| (j * h) as f64 * dx + q as f64 * 0.25 * dx).collect();
                    for &x in sweep.iter().chain(sweep.iter().rev()) {
                        check(&mut road, &mut fresh, x, "boundary");
                        check(&mut road, &mut fresh, x + WHEELBASE, "boundary, rear");
                    }
                }
            }
            assert!(road.cached_samples() <= bound(&road), "{name}: {} cached", road.cached_samples());
        }
    }

    /// Roads that differ in one thing each that their segments depend on (seed, class, waviness, band, grid).
    fn shared_cases() -> Vec<(&'static str, RoadParams)> {
        let p = RoadParams::default();
        let mut all = cases();
        all.push(("other seed", RoadParams { seed: 2, ..p.clone() }));
        all.push(("class E", RoadParams { class: RoadClass::E, ..p.clone() }));
        all.push(("waviness 2.5", RoadParams { waviness: 2.5, ..p.clone() }));
        all.push(("same grid, other lowest line", RoadParams { min_frequency: 0.012, ..p }));
        all
    }

    /// Steps of one drive: both wheels over 2.5 of the shortest half-segments of the road, from behind x = 0.
    const SHARED_STEPS: usize = 1500;

    fn drive_length(s: &Spectral) -> f64 {
        2.5 * s.bands.iter().map(|b| (b.n / 2) as f64 * b.dx).fold(f64::INFINITY, f64::min)
    }

    /// Step `k` of the drive on `road` compared with `reference` bit for bit.
    fn check_step(road: &mut Spectral, reference: &mut Reference, k: usize, what: &str) {
        let x = -WHEELBASE + drive_length(road) * k as f64 / SHARED_STEPS as f64;
        let [front, rear] = road.heights(x, x - WHEELBASE);
        assert_eq!(front.to_bits(), reference.profile(x).to_bits(), "{what}: front at {x}");
        assert_eq!(rear.to_bits(), reference.profile(x - WHEELBASE).to_bits(), "{what}: rear at {x}");
    }

    fn generated(s: &Spectral) -> u64 {
        s.bands.iter().map(|b| b.cache.generated).sum()
    }

    /// Threads each drive every road at once, one step on each in turn (interleaved instances on different roads);
    /// every height equals [`Reference`] (its own generator, no store). Returns the segments the instances generated.
    fn drive_interleaved(threads: usize, what: &str) -> u64 {
        std::thread::scope(|scope| {
            let drives: Vec<_> = (0..threads)
                .map(|t| {
                    scope.spawn(move || {
                        let mut roads: Vec<_> = shared_cases()
                            .into_iter()
                            .map(|(name, p)| (name, Spectral::new(&p), Reference::new(&p)))
                            .collect();
                        let n = roads.len();
                        roads.rotate_left(t % n);
                        for k in 0..=SHARED_STEPS {
                            for (name, road, reference) in &mut roads {
                                check_step(road, reference, k, &format!("{what}, thread {t}, {name}"));
                            }
                        }
                        roads.iter().map(|(_, road, _)| generated(road)).sum::<u64>()
                    })
                })
                .collect();
            drives.into_iter().map(|d| d.join().expect("a drive failed")).sum()
        })
    }

    /// The process's segment store: instances on one road generate its segments once, a restored (deserialized)
    /// instance finds them, and every height, in threads, interleaved, with room for all or for two segments (so
    /// that the store evicts all the time), is the reference generator's, bit for bit.
    #[test]
    fn shared_segments_give_the_bits_of_fresh_generation() {
        let _alone = STORE_TESTS.lock().unwrap_or_else(|e| e.into_inner());
        // Room for everything, so that no other test's roads evict these while the counts are checked.
        set_shared_segment_limit(1 << 30);
        let first = drive_interleaved(1, "first");
        assert!(first > 0, "the first instances generate their segments");
        assert_eq!(drive_interleaved(3, "repeated"), 0, "repeated instances generate nothing");

        let p = RoadParams::default();
        let (mut road, mut reference) = (Spectral::new(&p), Reference::new(&p));
        for k in 0..SHARED_STEPS / 2 {
            check_step(&mut road, &mut reference, k, "before the round trip");
        }
        let bytes = postcard::to_allocvec(&road).expect("serializes");
        let mut restored: Spectral = postcard::from_bytes(&bytes).expect("deserializes");
        assert_eq!(restored.cached_samples(), 0, "the state holds no segment");
        for k in SHARED_STEPS / 2..=SHARED_STEPS {
            check_step(&mut restored, &mut reference, k, "restored");
        }
        assert_eq!(generated(&restored), 0, "the restored instance found its segments");

        let default_segment = 65536 * 8 + 96;
        set_shared_segment_limit(2 * default_segment);
        let evicting = drive_interleaved(2, "evicting");
        assert!(evicting > first, "with room for two segments, instances generate again: {evicting}");
        let stats = shared_segments();
        assert!(stats.bytes <= 2 * default_segment, "{stats:?}");
        set_shared_segment_limit(DEFAULT_LIMIT_MIB << 20);
    }

    /// The floor the lookup used before [`grid_split`]: `f.floor()` for |f| < 2⁶³ (tested below), the
    /// saturated ends beyond.
    fn grid_floor(f: f64) -> f64 {
        let t = f as i64 as f64;
        if t > f {
            t - 1.0
        } else if t == f {
            f // keeps −0
        } else {
            t
        }
    }

    /// `grid_split(f)` is `(fl as i64, f − fl)` with `fl = grid_floor(f)`, as the lookup computed it before, for
    /// every f64 class (and `grid_floor` is `floor` below 2⁶³).
    #[test]
    fn grid_split_is_floor_and_fraction() {
        let edges = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.0 - f64::EPSILON / 2.0,
            -(1.0 - f64::EPSILON / 2.0),
            4.5e15,
            -4.5e15 - 0.5,
            9.3e18,
            -9.3e18,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut s = 0x2545f4914f6cdd1du64;
        let samples = (0..100_000).map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi(i % 16)
        });
        for f in edges.into_iter().chain(samples) {
            let (i, t) = grid_split(f);
            let fl = grid_floor(f);
            assert_eq!((i, t.to_bits()), (fl as i64, (f - fl).to_bits()), "{f}");
            if f.abs() < 9.2e18 {
                assert_eq!(fl.to_bits(), f.floor().to_bits(), "{f}");
            }
        }
    }
}
