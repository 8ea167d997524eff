//! One straight piece of a breakpoint list, kept by a reader that moves forward: while it stays on the piece a
//! read is a comparison and a multiply-add.
use super::Vertex;

/// The piece `[lo, hi)` of a breakpoint list, `w0 + slope·(y − lo)` on it; by default none (no y is on it or past it).
#[derive(Clone, Copy, Debug)]
pub struct LinearPiece {
    pub lo: f64,
    pub hi: f64,
    w0: f64,
    slope: f64,
}

impl Default for LinearPiece {
    fn default() -> LinearPiece {
        LinearPiece { lo: f64::INFINITY, hi: f64::INFINITY, w0: f64::NAN, slope: f64::NAN }
    }
}

impl LinearPiece {
    /// The piece before breakpoint `k` (1 ≤ k < len), from `points[k − 1]` to `points[k]`; a piece of no length
    /// reads as its end's height.
    #[inline]
    pub fn before(points: &[Vertex], k: usize) -> LinearPiece {
        let ((x0, w0), (x1, w1)) = (points[k - 1], points[k]);
        if x1 > x0 {
            LinearPiece { lo: x0, hi: x1, w0, slope: (w1 - w0) / (x1 - x0) }
        } else {
            LinearPiece { lo: x0, hi: x1, w0: w1, slope: 0.0 }
        }
    }

    #[inline]
    pub fn contains(&self, y: f64) -> bool {
        y >= self.lo && y < self.hi
    }

    /// Its height at `y` (m).
    #[inline]
    pub fn at(&self, y: f64) -> f64 {
        self.w0 + self.slope * (y - self.lo)
    }
}
