//! One block of a generated road's w, as its reader reads it: on a uniform grid (smooth roads, by the tangent
//! map) or as breakpoints (the general envelope).
use std::sync::Arc;

use crate::ride::tyre::Vertex;

#[derive(Debug)]
pub(super) enum WBlock {
    Grid(Grid),
    Breakpoints(Vec<Vertex>),
}

/// w at `y0 + i·(y1 − y0)/n`, i = 0 … n, read linearly. A clone shares the heights: a reader holds its own, so
/// that a read loads nothing but the interval it needs.
#[derive(Clone, Debug)]
pub(super) struct Grid {
    y0: f64,
    y1: f64,
    inv_h: f64,
    /// Interval i: `[w_i, w_{i+1} − w_i]` (one load and one bounds check per read).
    intervals: Arc<[[f64; 2]]>,
}

impl Default for Grid {
    /// A grid that holds no y.
    fn default() -> Grid {
        Grid { y0: f64::INFINITY, y1: f64::NEG_INFINITY, inv_h: 0.0, intervals: Arc::new([[f64::NAN; 2]]) }
    }
}

impl Grid {
    /// The grid of the heights `w` (n + 1 ≥ 2 of them) over `[y0, y1]`.
    pub fn new(y0: f64, y1: f64, w: Vec<f64>) -> Grid {
        let intervals = w.windows(2).map(|p| [p[0], p[1] - p[0]]).collect();
        Grid { y0, y1, inv_h: (w.len() - 1) as f64 / (y1 - y0), intervals }
    }

    /// Whether `y` is in `[y0, y1)`.
    #[inline(always)]
    pub fn holds(&self, y: f64) -> bool {
        y >= self.y0 && y < self.y1
    }

    /// w at `y` in `[y0, y1]`: a function of y alone, so every reader gets the same bits.
    #[inline(always)]
    pub fn at(&self, y: f64) -> f64 {
        let u = (y - self.y0) * self.inv_h;
        // `as i64` saturates (NaN to 0), the clamp takes y1 itself into the last interval.
        let i = (u as i64).clamp(0, self.intervals.len() as i64 - 1) as usize;
        let [w0, dw] = self.intervals[i];
        w0 + (u - i as f64) * dw
    }
}

impl WBlock {
    /// Values held (f64), for the memory bound.
    pub fn samples(&self) -> usize {
        match self {
            WBlock::Grid(g) => 2 * g.intervals.len(),
            WBlock::Breakpoints(p) => 2 * p.len(),
        }
    }

    pub fn bytes(&self) -> usize {
        8 * self.samples()
    }
}
