//! Harmonic-superposition road (third source paper): one sine per 1/3-octave band.
//!
//! Centres `n_k = nl · 2^((k − 0.5)/3)`, k = 1 … N, `N = round(3 log2(nu / nl))` (at least 1; defaults
//! 0.011…2.83: 3 log2(257.3) = 24.02, so N = 24 and the top band ends at 0.011·2⁸ = 2.816 cycle/m); band k spans
//! [nl 2^((k−1)/3), nl 2^(k/3)], width `Δn_k = n_k (2^(1/6) − 2^(−1/6))`; amplitude `a_k = √(2 Gd(n_k) Δn_k)`, phase
//! `φ_k = 2π U_k` (key (seed, Harmonic), stream 0, k in order). `q(x) = Σ a_k sin(2π n_k x + φ_k)`, evaluated
//! directly. Quasi-periodic: its PSD matches the class band by band only (each band's power `a_k²/2 = Gd(n_k) Δn_k`).
use serde::{Deserialize, Serialize};

use super::params::{Generator, RoadParams};
use super::rng::{stream_rng, uniform};

/// One sine of the harmonic road.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HarmonicComponent {
    /// Centre frequency `n_k`, cycle/m.
    pub frequency: f64,
    /// Amplitude `a_k`, m.
    pub amplitude: f64,
    /// Band width `Δn_k`, cycle/m.
    pub bandwidth: f64,
    /// Phase `φ_k`, rad.
    pub phase: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub(super) struct Harmonic {
    pub components: Vec<HarmonicComponent>,
}

impl Harmonic {
    pub fn new(p: &RoadParams) -> Harmonic {
        let (nl, nu) = (p.min_frequency, p.max_frequency);
        let count = ((3.0 * (nu / nl).log2()).round() as usize).max(1);
        let mut rng = stream_rng(p.seed, Generator::Harmonic, 0);
        let width = 2f64.powf(1.0 / 6.0) - 2f64.powf(-1.0 / 6.0);
        let components = (1..=count)
            .map(|k| {
                let n = nl * 2f64.powf((k as f64 - 0.5) / 3.0);
                let dn = n * width;
                HarmonicComponent {
                    frequency: n,
                    amplitude: (2.0 * p.psd(n) * dn).sqrt(),
                    bandwidth: dn,
                    phase: std::f64::consts::TAU * uniform(&mut rng),
                }
            })
            .collect();
        Harmonic { components }
    }

    /// `(q(x), q'(x))`.
    pub fn value_and_slope(&self, x: f64) -> (f64, f64) {
        self.components.iter().fold((0.0, 0.0), |(q, s), c| {
            let k = std::f64::consts::TAU * c.frequency;
            let (sin, cos) = (k * x + c.phase).sin_cos();
            (q + c.amplitude * sin, s + c.amplitude * k * cos)
        })
    }

    /// Upper bounds of |q'| and |q''|: `Σ a_k·2πn_k` and `Σ a_k·(2πn_k)²`.
    pub fn slope_and_curvature_bounds(&self) -> (f64, f64) {
        self.components.iter().fold((0.0, 0.0), |(s, m), c| {
            let k = std::f64::consts::TAU * c.frequency;
            (s + c.amplitude * k, m + c.amplitude * k * k)
        })
    }

    pub fn profile(&self, x: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude * (std::f64::consts::TAU * c.frequency * x + c.phase).sin()).sum()
    }
}
