//! A piecewise-linear function of an OpenCRG track's u read in a few operations: the cam's rest height w
//! (spacing 0) and each axle's effective height `q_eff(X) = ½[w(X − l_s/2) + w(X + l_s/2)]`, made once from w
//! ([`TrackProfile::effective`]) so that a wheel reads its effective height with one lookup instead of two.
//!
//! q_eff is linear between w's breakpoints shifted by ±l_s/2, so its breakpoints are their union and its values
//! there w's (exact to rounding). Each breakpoint carries its piece's slope (no division per read), and a uniform
//! bucket index gives the first piece of each bucket, so a read is the period's reduction, a bucket, a scan over the
//! few breakpoints within the bucket and one multiply-add: the piece a binary search would find, bit for bit.
use crg::Cursor;

use crate::ride::tyre::Vertex;

/// One breakpoint: u (m), height (m), slope (1) of the piece that starts here.
#[derive(Clone, Copy, Debug)]
pub(super) struct Knot {
    pub u: f64,
    pub height: f64,
    pub slope: f64,
}

/// A piecewise-linear function of the track's u (m): breakpoints over `[lo, last]`; beyond them `period`-periodic
/// (Repeat, Reflect: `last = lo + period`) or constant, `outside` = [below lo, above last] (Keep, Zero: the road is
/// flat there).
#[derive(Debug)]
pub(super) struct TrackProfile {
    knots: Vec<Knot>,
    pub lo: f64,
    pub period: Option<f64>,
    pub outside: [f64; 2],
    /// The first piece of bucket b, which covers u from `lo + b / per_unit` on.
    buckets: Vec<u32>,
    per_unit: f64,
}

impl TrackProfile {
    /// The function through `points` (u increasing, at least two), periodic or flat outside as [`TrackProfile`] says.
    pub fn new(points: &[Vertex], period: Option<f64>, outside: [f64; 2]) -> TrackProfile {
        assert!(points.len() >= 2, "a profile needs two breakpoints");
        let mut knots: Vec<Knot> = points
            .windows(2)
            .map(|p| {
                let ((u0, h0), (u1, h1)) = (p[0], p[1]);
                Knot { u: u0, height: h0, slope: if u1 > u0 { (h1 - h0) / (u1 - u0) } else { 0.0 } }
            })
            .collect();
        let (u_last, h_last) = points[points.len() - 1];
        knots.push(Knot { u: u_last, height: h_last, slope: 0.0 });
        let lo = knots[0].u;
        let span = u_last - lo;
        // About one breakpoint per bucket.
        let count = knots.len() - 1;
        let per_unit = if span > 0.0 { count as f64 / span } else { 0.0 };
        // A u whose computed bucket is b lies above b's edge but for rounding: start a little below it.
        let guard = 1e-12 * (span + lo.abs());
        let mut buckets = Vec::with_capacity(count);
        let mut k = 0;
        for b in 0..count {
            let edge = lo + b as f64 / per_unit - guard;
            while k + 1 < knots.len() - 1 && knots[k + 1].u <= edge {
                k += 1;
            }
            buckets.push(k as u32);
        }
        TrackProfile { knots, lo, period, outside, buckets, per_unit }
    }

    /// The effective height of cams `spacing` apart on the w `self` is: a function of the same kind, its breakpoints
    /// w's shifted by ±spacing/2 (within one period where w is periodic).
    pub fn effective(&self, spacing: f64) -> TrackProfile {
        let half = 0.5 * spacing;
        let w = |u: f64, cursor: &mut Cursor| self.at(u, cursor);
        let mut u: Vec<f64> = Vec::with_capacity(2 * self.knots.len() + 2);
        match self.period {
            Some(p) => {
                let mut cursor = Cursor::default();
                let wrap = |u: f64, cursor: &mut Cursor| self.lo + crg::remainder_near(u - self.lo, p, cursor);
                u.extend(self.knots.iter().map(|k| wrap(k.u - half, &mut cursor)));
                u.extend(self.knots.iter().map(|k| wrap(k.u + half, &mut cursor)));
                u.extend([self.lo, self.lo + p]);
                u.retain(|&x| x <= self.lo + p);
            }
            None => {
                u.extend(self.knots.iter().map(|k| k.u - half));
                u.extend(self.knots.iter().map(|k| k.u + half));
            }
        }
        u.sort_unstable_by(f64::total_cmp);
        u.dedup();
        let (mut back, mut ahead) = (Cursor::default(), Cursor::default());
        let points: Vec<Vertex> =
            u.iter().map(|&x| (x, 0.5 * (w(x - half, &mut back) + w(x + half, &mut ahead)))).collect();
        TrackProfile::new(&points, self.period, self.outside)
    }

    /// The function at `u` (m), the period reduced from `cursor` (see [`crg::remainder_near`]).
    #[inline]
    pub fn at(&self, u: f64, cursor: &mut Cursor) -> f64 {
        let u = match self.period {
            Some(p) => self.lo + crg::remainder_near(u - self.lo, p, cursor),
            None if u < self.lo => return self.outside[0],
            None if u > self.knots[self.knots.len() - 1].u => return self.outside[1],
            None => u,
        };
        let last = self.buckets.len() - 1;
        // u ≥ lo here, so the cast floors (a NaN gives bucket 0)
        let bucket = (((u - self.lo) * self.per_unit) as usize).min(last);
        let mut k = self.buckets[bucket] as usize;
        let end = self.knots.len() - 2;
        while k < end && self.knots[k + 1].u <= u {
            k += 1;
        }
        let knot = self.knots[k];
        knot.height + knot.slope * (u - knot.u)
    }

    /// Bytes held.
    pub fn bytes(&self) -> usize {
        std::mem::size_of_val(self.knots.as_slice()) + std::mem::size_of_val(self.buckets.as_slice())
    }
}

#[cfg(test)]
mod tests;
