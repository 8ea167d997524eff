//! The cam's tangent point as a function of the slope it touches, `s ↦ (ξ*(s), e(ξ*(s)))`
//! ([`Cam::tangent_point`]), tabulated once per cam so that the tangent map ([`super::smooth`]) costs two
//! interpolations per point instead of three powers.
//!
//! The table holds `|s| = j·h`, j = 0 … n, over `|s| ≤` [`SLOPE_RANGE`] (ξ* is odd in s, e(ξ*) even), read by
//! linear interpolation; steeper slopes take the closed form. Its error is what it does to w: a point of the
//! tangent map placed at `Y = x − ξ̂` with height `q − ê` is off w there by at most `|ê − e*| + |s|·|ξ̂ − ξ*| +
//! κ·|ξ̂ − ξ*|²` (w' = s at Y; κ bounds |w''| where the map is used). That sum is checked at construction at four
//! points inside every interval, and h halved until it stays within [`TABLE_TOLERANCE`]; a cam for which even
//! the finest table does not ([`TangentTable::new`] gives `None`) is left to the general envelope.
use std::sync::{Arc, Mutex, TryLockError};

use super::Cam;

/// Largest error (m) the table adds to a point of w.
pub const TABLE_TOLERANCE: f64 = 1e-6;
/// Largest |slope| tabulated (1: 45°); roads steeper than this take the closed form.
pub const SLOPE_RANGE: f64 = 1.0;
/// Fewest and most intervals tried.
const INTERVALS: [usize; 2] = [1000, 64_000];

/// A cam's bits and its table (`None`: no table meets the tolerance).
type Shared = ([u64; 3], Option<Arc<TangentTable>>);

/// The tables made so far in the process (the last eight cams).
static TABLES: Mutex<Vec<Shared>> = Mutex::new(Vec::new());

/// Gives the shared tables' memory back, for the library's unload (an instance still holding one keeps it). Never
/// blocks and never panics; `false` if another thread held them.
pub(crate) fn release_shared_tables() -> bool {
    match TABLES.try_lock() {
        Ok(mut tables) => *tables = Vec::new(),
        Err(TryLockError::Poisoned(p)) => *p.into_inner() = Vec::new(),
        Err(TryLockError::WouldBlock) => return false,
    }
    true
}

/// `(ξ*, e(ξ*))` at `|s| = j·h` for one cam.
#[derive(Debug)]
pub struct TangentTable {
    cam: Cam,
    inv_step: f64,
    /// Interval j: `[ξ*(j h), ξ*((j + 1) h) − ξ*(j h), e(ξ*(j h)), its rise to j + 1]`.
    intervals: Vec<[f64; 4]>,
}

impl TangentTable {
    /// The table for `cam` at the coarsest spacing that meets [`TABLE_TOLERANCE`]; `None` if none does.
    pub fn new(cam: &Cam) -> Option<TangentTable> {
        let kappa = cam.min_curvature();
        let mut n = INTERVALS[0];
        while n <= INTERVALS[1] {
            let step = SLOPE_RANGE / n as f64;
            let points: Vec<(f64, f64)> = (0..=n).map(|j| cam.tangent_point(j as f64 * step)).collect();
            let intervals = points.windows(2).map(|p| [p[0].0, p[1].0 - p[0].0, p[0].1, p[1].1 - p[0].1]).collect();
            let table = TangentTable { cam: *cam, inv_step: 1.0 / step, intervals };
            if table.worst_error(kappa) <= TABLE_TOLERANCE {
                return Some(table);
            }
            n *= 2;
        }
        None
    }

    /// The table for `cam`, made once per process (a few cams at most: the store keeps the last eight).
    pub fn shared(cam: &Cam) -> Option<Arc<TangentTable>> {
        let key = [cam.a.to_bits(), cam.b.to_bits(), cam.c.to_bits()];
        let mut tables = TABLES.lock().unwrap_or_else(|p| p.into_inner());
        if let Some((_, t)) = tables.iter().find(|(k, _)| *k == key) {
            return t.clone();
        }
        let table = TangentTable::new(cam).map(Arc::new);
        if tables.len() == 8 {
            tables.remove(0);
        }
        tables.push((key, table.clone()));
        table
    }

    /// `(ξ*, e(ξ*))` for the slope `s`: [`Cam::tangent_point`] within [`TABLE_TOLERANCE`] (module docs).
    #[inline]
    pub fn at(&self, s: f64) -> (f64, f64) {
        let f = s.abs() * self.inv_step;
        // `as` saturates: a slope beyond the table (or NaN, which gives interval 0 and a NaN result) falls out.
        // (f ≥ 0, so the signed cast, one x86 instruction where the unsigned one takes a dozen, gives the same j.)
        let j = f as i64 as usize;
        match self.intervals.get(j) {
            Some(&[x0, dx, e0, de]) => {
                let u = f - j as f64;
                ((x0 + u * dx).copysign(s), e0 + u * de)
            }
            None => self.cam.tangent_point(s),
        }
    }

    /// The largest error bound (module docs) at four points inside each interval.
    fn worst_error(&self, kappa: f64) -> f64 {
        let step = 1.0 / self.inv_step;
        let mut worst: f64 = 0.0;
        for j in 0..self.intervals.len() {
            for u in [0.2, 0.4, 0.6, 0.8] {
                let s = (j as f64 + u) * step;
                let (xi, lift) = self.cam.tangent_point(s);
                let (xi_t, lift_t) = self.at(s);
                let d = (xi_t - xi).abs();
                let error = (lift_t - lift).abs() + s * d + kappa * d * d;
                worst = worst.max(if error.is_nan() { f64::INFINITY } else { error });
            }
        }
        worst
    }
}
