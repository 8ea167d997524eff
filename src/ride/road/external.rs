//! External road: a distance-indexed record of the front height, replayed under the rear wheel.
//!
//! Each call records `(x_front, height)`. A record at the same distance as the last one replaces it (standstill:
//! the latest value wins). To bound memory at crawling speed, a record closer than [`MERGE_DISTANCE`] (0.1 mm) to
//! the one before the last replaces the last one, so kept records are ≥ 0.1 mm apart except the newest (≤ wheelbase
//! / 0.1 mm + 2 records; at 1 ms steps this only happens below 0.1 m/s). Records behind the rear wheel are dropped,
//! except the last one at or behind it. The rear height is linear interpolation in distance; before the first record
//! reaches the rear wheel it is the first recorded height (flat road behind the start), and past the newest record
//! (only possible through `profile`) the newest height.
use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

/// Records closer than this (m) are merged, see the module docs.
pub const MERGE_DISTANCE: f64 = 1e-4;

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub(super) struct External {
    rec: VecDeque<(f64, f64)>,
}

impl External {
    pub fn record(&mut self, x: f64, h: f64) {
        // A step back in distance (a restored state driven again) forgets the future it overwrites.
        while self.rec.back().is_some_and(|r| r.0 > x) {
            self.rec.pop_back();
        }
        let n = self.rec.len();
        if n >= 1 && self.rec[n - 1].0 == x {
            self.rec[n - 1].1 = h;
        } else if n >= 2 && x - self.rec[n - 2].0 < MERGE_DISTANCE {
            self.rec[n - 1] = (x, h);
        } else {
            self.rec.push_back((x, h));
        }
    }

    pub fn height(&self, x: f64) -> f64 {
        let r = &self.rec;
        match r.len() {
            0 => 0.0,
            _ if x <= r[0].0 => r[0].1,
            n if x >= r[n - 1].0 => r[n - 1].1,
            n => {
                // first record with position > x
                let k = r.partition_point(|p| p.0 <= x).min(n - 1);
                let (x0, h0) = r[k - 1];
                let (x1, h1) = r[k];
                h0 + (h1 - h0) * ((x - x0) / (x1 - x0))
            }
        }
    }

    pub fn release_before(&mut self, x: f64) {
        while self.rec.len() >= 2 && self.rec[1].0 <= x {
            self.rec.pop_front();
        }
    }

    pub fn cached_samples(&self) -> usize {
        self.rec.len()
    }
}

impl External {
    /// The newest record takes height `h` (the input changed at the distance it was recorded at).
    pub fn amend_last(&mut self, h: f64) {
        if let Some(last) = self.rec.back_mut() {
            last.1 = h;
        }
    }
}
