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
//! `L = 2316 m` (25.5 / n_lo), line spacing 4.3e-4 cycle/m, 6550 lines.
//!
//! **Sub-bands.** If n_hi/n_lo exceeds 409.6 (so that `N` would exceed 65536), the band is split geometrically into
//! the fewest sub-bands with ratio ≤ 409.6, each its own independent generator with its own grid; the profile is
//! their sum (independent parts: the PSDs add). Lines of a sub-band are `lo ≤ n < hi` (the top one `≤ hi`).
//!
//! **Seeding.** Key (seed, Spectral); segment `j` of sub-band `b` uses stream `(b << 56) | (j mod 2^56)` (j two's
//! complement, so negative x works), one uniform per line in increasing frequency.
//!
//! **Memory.** At most [`CACHE_SEGMENTS`] segments per sub-band are cached (enough for two wheels whose cubic
//! stencils each straddle a segment boundary; least recently used is evicted), so ≤ 6 × 65536 × 8 B = 3 MiB per
//! sub-band whatever the distance (the cache fills up to that and stays; a 1 MiB complex FFT buffer is allocated
//! transiently per new segment), plus the band's window and line amplitudes (N + lines values, computed once). The cache is not serialized: it regenerates bit-identically. Measured (release,
//! defaults): `Road::new` + first heights 4.8 ms (two FFTs of 65536), 60 km at 1 ms steps (3.6e6 `heights` calls)
//! 0.52 s, 144 ns per call.
use std::fmt;
use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlannerScalar};
use serde::{Deserialize, Serialize};

use super::params::{Generator, RoadParams};
use super::rng::{stream_rng, uniform};

/// Samples per shortest wave is 1 / SAMPLE_FRACTION: `dx = SAMPLE_FRACTION / n_hi`.
pub const SAMPLE_FRACTION: f64 = 0.1;
/// Minimum segment length in wavelengths of the lowest frequency.
pub const MIN_WAVES: f64 = 16.0;
/// Largest segment, samples.
pub const MAX_SEGMENT: usize = 65536;
/// Smallest segment, samples.
pub const MIN_SEGMENT: usize = 256;
/// Segments cached per sub-band.
pub const CACHE_SEGMENTS: usize = 6;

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
    /// (segment index, last use, windowed samples)
    segs: Vec<(i64, u64, Vec<f64>)>,
    plan: Option<Arc<dyn Fft<f64>>>,
    /// The window `sin(π t / N)`, `t = 0 … N−1`, and the line amplitudes `√(2 Gd(n_k) dn)`, `k = k_lo … k_hi`:
    /// the same for every segment of the band, so computed once (by the same expressions, so the same bits).
    window: Vec<f64>,
    amplitudes: Vec<f64>,
    /// The last stencil of each wheel ([`Wheel`]), advanced along the grid instead of looked up again.
    stencils: [Stencil; 2],
    /// The two slots [`Band::slot`] returned last, most recent first.
    recent: [usize; 2],
}

/// Which wheel a lookup is for: each keeps its own stencil, since the two are a wheelbase apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Wheel {
    Front = 0,
    Rear = 1,
}

/// The four blended grid values `p[k]` at indices `i − 1 + k` around the last lookup.
#[derive(Clone, Copy, Default)]
struct Stencil {
    i: i64,
    p: [f64; 4],
    valid: bool,
}

impl fmt::Debug for Cache {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let idx: Vec<i64> = self.segs.iter().map(|s| s.0).collect();
        f.debug_struct("Cache").field("segments", &idx).finish()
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

    /// Height at `x` for `wheel`, bit-identical to [`Spectral::profile`]: the wheel's last stencil is shifted
    /// along the grid and only the grid values it has not seen yet are looked up (about one per two calls at
    /// 60 km/h and 1 ms), instead of four values through two cache searches on every call.
    pub fn profile_at(&mut self, x: f64, wheel: Wheel) -> f64 {
        self.bands.iter_mut().map(|b| b.profile_at(x, wheel)).sum()
    }

    pub fn cached_samples(&self) -> usize {
        self.bands.iter().map(|b| b.cache.segs.len() * b.n).sum()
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

/// `f.floor()` for a grid coordinate, without the libm call that the baseline x86-64 target makes of it (no
/// SSE4.1 `roundsd`): the same value for every |f| < 2⁶³, which a road position in grid units always is.
#[inline]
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

/// Catmull-Rom (Keys a = −½) cubic through `p` at `t` ∈ [0, 1) between `p[1]` and `p[2]`.
#[inline]
fn catmull_rom([p0, p1, p2, p3]: [f64; 4], t: f64) -> f64 {
    0.5 * (2.0 * p1 + t * ((p2 - p0) + t * ((2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) + t * (3.0 * (p1 - p2) + p3 - p0))))
}

impl Band {
    /// Catmull-Rom interpolation of the blended grid.
    fn profile(&mut self, x: f64) -> f64 {
        let f = x / self.dx;
        let fl = grid_floor(f);
        let t = f - fl;
        let p = self.stencil(fl as i64);
        catmull_rom(p, t)
    }

    /// [`Band::profile`] through the wheel's stencil: the same grid values (each is `grid(k)`, whichever way
    /// it is fetched) and the same interpolation, so the same bits.
    fn profile_at(&mut self, x: f64, wheel: Wheel) -> f64 {
        let f = x / self.dx;
        let fl = grid_floor(f);
        let t = f - fl;
        let i = fl as i64;
        let last = self.cache.stencils[wheel as usize];
        let p = match i.checked_sub(last.i) {
            Some(0) if last.valid => last.p,
            Some(d @ 1..=3) if last.valid => {
                let d = d as usize;
                let mut p = [0.0; 4];
                p[..4 - d].copy_from_slice(&last.p[d..]);
                for (k, v) in p.iter_mut().enumerate().skip(4 - d) {
                    *v = self.grid(i - 1 + k as i64);
                }
                p
            }
            _ => self.stencil(i),
        };
        self.cache.stencils[wheel as usize] = Stencil { i, p, valid: true };
        catmull_rom(p, t)
    }

    /// Blended grid values at indices `i − 1 … i + 2`.
    fn stencil(&mut self, i: i64) -> [f64; 4] {
        let h = (self.n / 2) as i64;
        let j = (i - 1).div_euclid(h);
        if (i + 2).div_euclid(h) == j {
            // The whole stencil lies in one half-segment (all but 3 in 32768 calls): two cache look-ups.
            let t0 = (i - 1 - j * h) as usize;
            let a = self.slot(j);
            let b = self.slot(j - 1);
            let (sa, sb) =
                (&self.cache.segs[a].2[t0..t0 + 4], &self.cache.segs[b].2[t0 + h as usize..t0 + h as usize + 4]);
            [sa[0] + sb[0], sa[1] + sb[1], sa[2] + sb[2], sa[3] + sb[3]]
        } else {
            [self.grid(i - 1), self.grid(i), self.grid(i + 1), self.grid(i + 2)]
        }
    }

    /// Blended value at grid index `i` (x = i dx).
    fn grid(&mut self, i: i64) -> f64 {
        let h = (self.n / 2) as i64;
        let j = i.div_euclid(h);
        let t = (i - j * h) as usize;
        let a = self.slot(j);
        let va = self.cache.segs[a].2[t];
        let b = self.slot(j - 1);
        va + self.cache.segs[b].2[t + h as usize]
    }

    /// Cache slot of segment `j`, generating it (and evicting the least recently used) if needed.
    fn slot(&mut self, j: i64) -> usize {
        self.cache.clock += 1;
        let clock = self.cache.clock;
        // The last two slots found first: a lookup asks for a segment and the one before it, again and again.
        let recent = self.cache.recent;
        let hit = recent.into_iter().find(|&s| self.cache.segs.get(s).is_some_and(|seg| seg.0 == j));
        if let Some(s) = hit.or_else(|| self.cache.segs.iter().position(|s| s.0 == j)) {
            self.cache.segs[s].1 = clock;
            if recent[0] != s {
                self.cache.recent = [s, recent[0]];
            }
            return s;
        }
        let data = self.generate(j);
        if self.cache.segs.len() < CACHE_SEGMENTS {
            self.cache.segs.push((j, clock, data));
            self.cache.segs.len() - 1
        } else {
            let s = (0..self.cache.segs.len()).min_by_key(|&s| self.cache.segs[s].1).unwrap();
            self.cache.segs[s] = (j, clock, data);
            s
        }
    }

    /// Segment `j`: windowed real part of one inverse FFT.
    #[inline(never)]
    fn generate(&mut self, j: i64) -> Vec<f64> {
        let n = self.n;
        if self.cache.window.len() != n {
            self.tables();
        }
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
    use super::grid_floor;

    #[test]
    fn grid_floor_is_floor() {
        let edges = [0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1.0 - f64::EPSILON / 2.0, -(1.0 - f64::EPSILON / 2.0), 4.5e15];
        let mut s = 0x2545f4914f6cdd1du64;
        let samples = (0..100_000).map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi(i % 16)
        });
        for f in edges.into_iter().chain(samples) {
            assert_eq!(grid_floor(f).to_bits(), f.floor().to_bits(), "{f}");
        }
    }
}
