//! One sub-band of the spectral road: a wheel's lookup through its cursor and the cache of blended halves, and the
//! generation of segments (one inverse FFT each) with the band's window and line amplitudes computed once.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::FftPlannerScalar;

use super::super::params::{Generator, N0};
use super::super::rng::{stream_rng, uniform};
use super::super::segment_store::{SegmentKey, SEGMENTS};
use super::interpolation::{catmull_rom, cubic, cubic_coefficients, grid_split};
use super::{Band, Cursor, Half, Raw, Wheel, CACHE_HALVES, CELL_LIMIT, PENDING_HALVES};

impl Band {
    /// Samples per half-segment, `H = N/2`.
    #[inline]
    pub(super) fn half_len(&self) -> i64 {
        (self.n / 2) as i64
    }

    /// Catmull-Rom interpolation of the blended grid.
    pub(super) fn profile(&mut self, x: f64) -> f64 {
        let (i, t) = grid_split(x / self.dx);
        let p = self.stencil(i, None);
        catmull_rom(p, t)
    }

    /// [`Band::profile`] through the wheel's cursor: the same grid values (each is `B_j[t]`, whichever way it is
    /// fetched) and the same interpolation, so the same bits.
    #[inline(always)]
    pub(super) fn profile_at(&mut self, x: f64, wheel: Wheel) -> f64 {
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
    pub(super) fn profile_at_cell(&mut self, f: f64, wheel: Wheel) -> f64 {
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
    pub(super) fn stencil(&mut self, i: i64, wheel: Option<Wheel>) -> [f64; 4] {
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

    /// Blended values at grid indices `i0 ..= i1`, half by half.
    pub(super) fn grid_range(&mut self, i0: i64, i1: i64) -> Vec<f64> {
        let h = self.half_len();
        let mut out = Vec::with_capacity((i1 - i0 + 1).max(0) as usize);
        let mut i = i0;
        while i <= i1 {
            let j = i.div_euclid(h);
            let end = i1.min(j * h + h - 1);
            let start = self.half(j) * h as usize;
            let (a, b) = ((i - j * h) as usize, (end - j * h) as usize);
            out.extend_from_slice(&self.cache.blended[start + a..=start + b]);
            i = end + 1;
        }
        out
    }

    /// Blended value at grid index `i` (x = i dx).
    pub(super) fn grid(&mut self, i: i64) -> f64 {
        let h = self.half_len();
        let j = i.div_euclid(h);
        let s = self.half(j);
        self.cache.blended[s * h as usize + (i - j * h) as usize]
    }

    /// Slot of blended half `j`, blending it (into the slot of the least recently used half that no wheel's
    /// cursor holds) if needed: `B_j[t] = seg_j[t] + seg_{j−1}[t + H]`, the lower half of segment `j` plus the
    /// upper half of `j − 1`.
    pub(super) fn half(&mut self, j: i64) -> usize {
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
    pub(super) fn take_pending(&mut self, r: i64) -> Option<Raw> {
        let p = self.cache.pending.iter().position(|h| h.index == r)?;
        Some(Raw::Pending(self.cache.pending.swap_remove(p).data))
    }

    /// Raw half `r`, in its segment; the other half of the segment is kept pending (evicting the oldest pending
    /// one), copied, so that an instance's memory stays its own bound whatever the shared store keeps.
    pub(super) fn generate_raw(&mut self, r: i64) -> Raw {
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
    pub(super) fn segment(&mut self, j: i64) -> Arc<Vec<f64>> {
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
    pub(super) fn generate(&mut self, j: i64) -> Vec<f64> {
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
    pub(super) fn tables(&mut self) {
        let n = self.n;
        let len = n as f64 * self.dx;
        let dn = 1.0 / len;
        self.cache.amplitudes = (self.k_lo..=self.k_hi)
            .map(|k| {
                let nk = k as f64 * dn;
                let gd = self.roughness * (nk / N0).powf(-self.waviness);
                (2.0 * gd * dn).sqrt()
            })
            .collect();
        let w = std::f64::consts::PI / n as f64;
        self.cache.window = (0..n).map(|t| (w * t as f64).sin()).collect();
    }
}
