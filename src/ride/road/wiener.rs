//! Wiener road (first source paper) on a fixed distance grid, linear interpolation in between.
//!
//! Grid `x_i = i Δx`, `Δx = `[`WIENER_DX`]` = 0.01 m`, i ∈ ℤ (anchored at x = 0, so the road does not depend on the
//! wheelbase). `q_{i+1} = φ q_i + g ξ_i` forward (i ≥ 0) and `q_{i−1} = φ q_i + g ξ'_i` backward (i ≤ 0):
//! * pure (cut-off 0): `φ = 1`, `g² = 2π² Gd(n0) n0² Δx`, `q_0 = 0`, so `Var[q(x) − q(0)] = 2π² Gd n0² |x|`;
//! * with cut-off n_c: `φ = exp(−2π n_c Δx)`, `σ² = π n0² Gd(n0) / (2 n_c)`, `g = σ √(1 − φ²)`, `q_0 ~ N(0, σ²)`:
//!   the chain starts from the stationary distribution, and a stationary Gaussian AR(1) is time-reversible, so the
//!   two-sided chain is stationary AR(1) everywhere.
//!
//! On the grid the one-sided PSD is `2 Δx g² / (1 − 2φ cos 2πnΔx + φ²)`, the continuous
//! `Gd n0² / (n² + n_c²)` times ≈ `(πnΔx / sin πnΔx)²`; linear interpolation multiplies by `sinc⁴(nΔx)`: net
//! ≈ `sinc²(nΔx)`, −0.26 % at 2.83 cycle/m, −3.3 % at 10 cycle/m (plus images above 1/(2Δx) = 50 cycle/m).
//! `road.minFrequency` and `road.maxFrequency` do not apply.
//!
//! Seeding: key (seed, Wiener); ξ from stream 0, ξ' from stream 1, the standard normal of `q_0` from stream 2
//! (Box–Muller, see the rng module).
//!
//! Memory: samples are generated forward on demand and those behind the lowest position still needed are dropped
//! (see [`Wiener::release_before`]); a request behind the buffer regenerates the chain from x = 0 (same values,
//! O(|x|/Δx) time).
use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use super::params::{Generator, RoadParams, N0};
use super::rng::Normals;

/// Grid spacing of the Wiener road, m.
pub const WIENER_DX: f64 = 0.01;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct Wiener {
    seed: u32,
    phi: f64,
    gain: f64,
    q0: f64,
    /// Grid index of `buf[0]`.
    start: i64,
    buf: VecDeque<f64>,
    fwd: Normals,
}

impl Wiener {
    pub fn new(p: &RoadParams) -> Wiener {
        let gd = p.effective_roughness();
        let nc = p.cutoff_frequency;
        let (phi, gain, q0) = if nc == 0.0 {
            (1.0, (2.0 * std::f64::consts::PI.powi(2) * gd * N0 * N0 * WIENER_DX).sqrt(), 0.0)
        } else {
            let phi = (-std::f64::consts::TAU * nc * WIENER_DX).exp();
            let sigma = (std::f64::consts::PI * N0 * N0 * gd / (2.0 * nc)).sqrt();
            let q0 = sigma * Normals::new(p.seed, Generator::Wiener, 2).next();
            (phi, sigma * (1.0 - phi * phi).sqrt(), q0)
        };
        let mut w = Wiener {
            seed: p.seed,
            phi,
            gain,
            q0,
            start: 0,
            buf: VecDeque::new(),
            fwd: Normals::new(p.seed, Generator::Wiener, 0),
        };
        w.rebuild(0);
        w
    }

    /// Stationary standard deviation σ (m), or `None` for the pure Wiener process.
    pub fn sigma(&self) -> Option<f64> {
        (self.phi < 1.0).then(|| self.gain / (1.0 - self.phi * self.phi).sqrt())
    }

    /// Restart the chain so that `buf[0]` is index `lo`.
    fn rebuild(&mut self, lo: i64) {
        self.buf.clear();
        self.fwd = Normals::new(self.seed, Generator::Wiener, 0);
        if lo < 0 {
            let mut back = Normals::new(self.seed, Generator::Wiener, 1);
            let mut q = self.q0;
            let mut v = Vec::with_capacity((-lo) as usize + 1);
            v.push(q);
            for _ in lo..0 {
                q = self.phi * q + self.gain * back.next();
                v.push(q);
            }
            self.buf.extend(v.into_iter().rev());
            self.start = lo;
        } else {
            let mut q = self.q0;
            for _ in 0..lo {
                q = self.phi * q + self.gain * self.fwd.next();
            }
            self.buf.push_back(q);
            self.start = lo;
        }
    }

    fn sample(&mut self, i: i64) -> f64 {
        if i < self.start {
            self.rebuild(i);
        }
        while self.start + self.buf.len() as i64 <= i {
            let last = *self.buf.back().expect("buffer never empty");
            let q = self.phi * last + self.gain * self.fwd.next();
            self.buf.push_back(q);
        }
        self.buf[(i - self.start) as usize]
    }

    pub fn profile(&mut self, x: f64) -> f64 {
        let f = x / WIENER_DX;
        let fl = f.floor();
        let t = f - fl;
        let i = fl as i64;
        let a = self.sample(i);
        let b = self.sample(i + 1);
        a + t * (b - a)
    }

    /// Drop samples no longer needed for positions ≥ `x`.
    pub fn release_before(&mut self, x: f64) {
        let keep = (x / WIENER_DX).floor() as i64 - 1;
        while self.start < keep && self.buf.len() > 1 {
            self.buf.pop_front();
            self.start += 1;
        }
    }

    pub fn cached_samples(&self) -> usize {
        self.buf.len()
    }
}
