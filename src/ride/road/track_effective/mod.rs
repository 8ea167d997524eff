//! A piecewise-linear function of an OpenCRG track's u read in a few operations: the cam's rest height w
//! (spacing 0) and each axle's effective height `q_eff(X) = ½[w(X − l_s/2) + w(X + l_s/2)]`, made once from w
//! ([`TrackProfile::effective`]) so that a wheel reads its effective height with one lookup instead of two.
//!
//! q_eff is linear between w's breakpoints shifted by ±l_s/2, so its breakpoints are their union and its values
//! there w's (exact to rounding). Each breakpoint carries its piece's slope (no division per read), and a uniform
//! bucket index gives the first piece of each bucket, so a read is the period's reduction, a bucket, a comparison
//! with the next few breakpoints (without branches: most buckets hold no more) and one multiply-add: the piece a
//! binary search would find, bit for bit.
use std::sync::Arc;

use crg::Cursor;

use crate::ride::tyre::Vertex;

/// One breakpoint: u (m), height (m), slope (1) of the piece that starts here.
#[derive(Clone, Copy, Debug)]
struct Knot {
    u: f64,
    height: f64,
    slope: f64,
}

/// A piecewise-linear function of the track's u (m): breakpoints over `[lo, hi]`; beyond them `period`-periodic
/// (Repeat, Reflect: `hi = lo + period`) or constant, `outside` = [below lo, above hi] (Keep, Zero: the road is
/// flat there). A clone shares the breakpoints: a reader holds its own, so that a read starts from its own fields.
#[derive(Clone, Debug)]
pub(super) struct TrackProfile {
    /// The breakpoints, then [`PAST`] ones at u = +∞ (a scan stops on them).
    knots: Arc<[Knot]>,
    pub lo: f64,
    hi: f64,
    pub period: Option<f64>,
    pub outside: [f64; 2],
    /// The first piece of bucket b, which covers u from `lo + b / per_unit` on.
    buckets: Arc<[u32]>,
    per_unit: f64,
}

/// Breakpoints a read compares without a branch beyond its bucket's first.
const PAST: usize = 3;
/// Buckets per piece: most then hold at most [`PAST`] breakpoints.
const BUCKETS_PER_PIECE: usize = 2;
/// More than the rounding of `(u − lo)·per_unit`, in buckets.
const DRIFT: f64 = 1e-6;

impl TrackProfile {
    /// The function through `points` (u increasing, at least two), periodic or flat outside as [`TrackProfile`]
    /// says. The piece at u is the last breakpoint's at or before it (the last breakpoint's is flat).
    pub fn new(points: &[Vertex], period: Option<f64>, outside: [f64; 2]) -> TrackProfile {
        assert!(
            points.len() >= 2 && points.len() < u32::MAX as usize,
            "a profile needs from two to u32::MAX breakpoints"
        );
        let slope = |(u0, h0): Vertex, (u1, h1): Vertex| if u1 > u0 { (h1 - h0) / (u1 - u0) } else { 0.0 };
        let (hi, h_last) = points[points.len() - 1];
        // Collected straight into the shared slice (an iterator of known length: one allocation, no copy of a Vec,
        // which on a long track would double the memory for a moment).
        let knots: Arc<[Knot]> = points
            .windows(2)
            .map(|p| Knot { u: p[0].0, height: p[0].1, slope: slope(p[0], p[1]) })
            .chain(std::iter::once(Knot { u: hi, height: h_last, slope: 0.0 }))
            .chain(std::iter::repeat_n(Knot { u: f64::INFINITY, height: f64::NAN, slope: 0.0 }, PAST))
            .collect();
        let lo = points[0].0;
        let span = hi - lo;
        let count = BUCKETS_PER_PIECE * (points.len() - 1);
        let per_unit = if span > 0.0 { count as f64 / span } else { 0.0 };
        // Bucket b starts at the last breakpoint whose own bucket, reckoned a little high (DRIFT covers the
        // rounding), is before b: below any u whose computed bucket is b. Counted then summed, without branches.
        // (bucket `count` holds u = hi alone; the one after it only the count of every breakpoint)
        let mut buckets = vec![0_u32; count + 2];
        for k in &knots[1..points.len()] {
            let own = ((k.u - lo) * per_unit + DRIFT) as usize;
            buckets[(own + 1).min(count + 1)] += 1;
        }
        let mut before = 0;
        for b in buckets.iter_mut() {
            before += *b;
            *b = before;
        }
        TrackProfile { knots, lo, hi, period, outside, buckets: buckets.into(), per_unit }
    }

    /// The effective height of cams `spacing` apart on the w `self` is: a function of the same kind, its breakpoints
    /// w's shifted by ±spacing/2 (within one period where w is periodic).
    pub fn effective(&self, spacing: f64) -> TrackProfile {
        let half = 0.5 * spacing;
        let w = |u: f64, cursor: &mut Cursor| self.at(u, cursor);
        let knots = self.breakpoints();
        let mut u: Vec<f64> = Vec::with_capacity(2 * knots.len() + 2);
        match self.period {
            Some(p) => {
                let mut cursor = Cursor::default();
                let wrap = |u: f64, cursor: &mut Cursor| self.lo + crg::remainder_near(u - self.lo, p, cursor);
                u.extend(knots.iter().map(|k| wrap(k.u - half, &mut cursor)));
                u.extend(knots.iter().map(|k| wrap(k.u + half, &mut cursor)));
                u.extend([self.lo, self.lo + p]);
                u.retain(|&x| x <= self.lo + p);
            }
            None => {
                u.extend(knots.iter().map(|k| k.u - half));
                u.extend(knots.iter().map(|k| k.u + half));
            }
        }
        // A few sorted runs (each shifted list, rotated where it wraps): the stable sort merges them in O(n).
        u.sort_by(f64::total_cmp);
        u.dedup();
        let (mut back, mut ahead) = (Cursor::default(), Cursor::default());
        let points: Vec<Vertex> =
            u.iter().map(|&x| (x, 0.5 * (w(x - half, &mut back) + w(x + half, &mut ahead)))).collect();
        TrackProfile::new(&points, self.period, self.outside)
    }

    /// The function at `u` (m), the period reduced from `cursor` (see [`crg::remainder_near`]).
    #[inline]
    pub fn at(&self, u: f64, cursor: &mut Cursor) -> f64 {
        let (u, from_lo) = match self.period {
            Some(p) => {
                let r = crg::remainder_near(u - self.lo, p, cursor);
                (self.lo + r, r)
            }
            None if u < self.lo => return self.outside[0],
            None if u > self.hi => return self.outside[1],
            None => (u, u - self.lo),
        };
        // from_lo ≥ 0, so the cast floors (a NaN gives bucket 0); to i64, which x86 converts in one instruction
        let bucket = ((from_lo * self.per_unit) as i64).clamp(0, self.buckets.len() as i64 - 1) as usize;
        let first = self.buckets[bucket] as usize;
        // The breakpoints are sorted: those at or before u among the next PAST are the first few.
        let next = &self.knots[first + 1..=first + PAST];
        let mut k = first + next.iter().map(|n| usize::from(n.u <= u)).sum::<usize>();
        // A bucket holding more (where breakpoints crowd): on, one by one.
        while self.knots[k + 1].u <= u {
            k += 1;
        }
        let knot = self.knots[k];
        knot.height + knot.slope * (u - knot.u)
    }

    /// The breakpoints, without those past the end.
    fn breakpoints(&self) -> &[Knot] {
        &self.knots[..self.knots.len() - PAST]
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        std::mem::size_of_val(&*self.knots) + std::mem::size_of_val(&*self.buckets)
    }
}

#[cfg(test)]
mod tests;
