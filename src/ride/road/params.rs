//! Road parameters (ISO 8608 classes, generator choice), defaults and validation.
use serde::{Deserialize, Serialize};

use super::opencrg::CrgParams;
use crate::ride::InvalidParameter;

/// Reference spatial frequency of ISO 8608, `n0 = 0.1` cycle/m.
pub const N0: f64 = 0.1;

/// Lowest accepted `road.minFrequency`, cycle/m (10 km wavelength). Below that the "roughness" is road grade,
/// and the spectral generator's segments (≥ 16 wavelengths of the lowest frequency) would exceed 160 km.
pub const MIN_FREQUENCY_LIMIT: f64 = 1e-4;

/// Highest accepted `road.maxFrequency` and `road.cutoffFrequency`, cycle/m (1 cm wavelength). ISO 8608 calls about
/// 10 cycle/m the general upper limit for roads and the tyre contact patch (~0.1–0.2 m long) filters out shorter
/// waves; 100 leaves a decade of headroom and keeps the spectral grid spacing at ≥ 1 mm.
pub const MAX_FREQUENCY_LIMIT: f64 = 100.0;

/// Highest accepted `road.waviness`. ISO 8608 uses 2; measured roads lie roughly within 1.5…3.5.
pub const MAX_WAVINESS: f64 = 10.0;

/// ISO 8608 road class. `Custom` uses [`RoadParams::roughness`]. FMI enumeration values A = 1 … H = 8, Custom = 9.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RoadClass {
    A = 1,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
    Custom = 9,
}

impl RoadClass {
    /// From the FMI enumeration value (1 … 9); `None` for anything else.
    pub fn from_i32(v: i32) -> Option<RoadClass> {
        use RoadClass::*;
        Some(match v {
            1 => A,
            2 => B,
            3 => C,
            4 => D,
            5 => E,
            6 => F,
            7 => G,
            8 => H,
            9 => Custom,
            _ => return None,
        })
    }

    /// ISO 8608 geometric-mean displacement PSD `Gd(n0)` of the class, m³ (A = 16e-6, each class ×4, C = 256e-6);
    /// `None` for `Custom`.
    pub fn roughness(self) -> Option<f64> {
        match self {
            RoadClass::Custom => None,
            c => Some(16e-6 * 4f64.powi(c as i32 - 1)),
        }
    }
}

/// Which road generator runs. FMI enumeration values Spectral = 1, Harmonic = 2, Wiener = 3, External = 4,
/// OpenCRG = 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Generator {
    /// Random-phase cosine sum on an equally spaced frequency grid (inverse FFT), hard band
    /// [`min_frequency`, `max_frequency`]. The default.
    Spectral = 1,
    /// One sine per 1/3-octave band (third source paper).
    Harmonic = 2,
    /// Wiener process (white slope), with the optional low-frequency cut-off `cutoff_frequency` (first source paper).
    Wiener = 3,
    /// The front height comes from outside (`road.heightInput`); the rear wheel replays it one wheelbase later.
    External = 4,
    /// A wheel track of an ASAM OpenCRG surface (`road.crg.*`).
    OpenCrg = 5,
}

impl Generator {
    /// From the FMI enumeration value (1 … 5); `None` for anything else.
    pub fn from_i32(v: i32) -> Option<Generator> {
        Some(match v {
            1 => Generator::Spectral,
            2 => Generator::Harmonic,
            3 => Generator::Wiener,
            4 => Generator::External,
            5 => Generator::OpenCrg,
            _ => return None,
        })
    }
}

/// Road parameters, SI units (frequencies are spatial, cycle/m). FMI names in brackets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RoadParams {
    /// ISO 8608 class (`road.class`). Default C.
    pub class: RoadClass,
    /// `Gd(n0)`, m³, used when `class` is `Custom` (`road.roughness`). Default 256e-6 (class C).
    pub roughness: f64,
    /// Waviness `w` of `Gd(n) = Gd(n0) (n/n0)^-w`, dimensionless (`road.waviness`). Default 2.
    pub waviness: f64,
    /// Lower band edge, cycle/m (`road.minFrequency`). Default 0.011. Spectral and Harmonic only.
    pub min_frequency: f64,
    /// Upper band edge, cycle/m (`road.maxFrequency`). Default 2.83. Spectral and Harmonic only.
    pub max_frequency: f64,
    /// Generator (`road.generator`). Default Spectral.
    pub generator: Generator,
    /// Low-frequency cut-off `n_c` of the Wiener road, cycle/m (`road.cutoffFrequency`); 0 = pure (drifting) Wiener
    /// process. Default 0.011. Wiener only.
    pub cutoff_frequency: f64,
    /// Seed (`road.seed`). Default 1. Same seed, same road, at any speed.
    pub seed: u32,
    /// The OpenCRG surface and track (`road.crg.*`). OpenCRG only.
    pub crg: CrgParams,
}

impl Default for RoadParams {
    fn default() -> Self {
        RoadParams {
            class: RoadClass::C,
            roughness: 256e-6,
            waviness: 2.0,
            min_frequency: 0.011,
            max_frequency: 2.83,
            generator: Generator::Spectral,
            cutoff_frequency: 0.011,
            seed: 1,
            crg: CrgParams::default(),
        }
    }
}

impl RoadParams {
    /// `Gd(n0)` in force, m³: the class mean, or `roughness` for `Custom` (`road.effectiveRoughness`).
    pub fn effective_roughness(&self) -> f64 {
        self.class.roughness().unwrap_or(self.roughness)
    }

    /// One-sided target displacement PSD `Gd(n) = Gd(n0) (n/n0)^-w`, m³ (m²/(cycle/m)), at `n` cycle/m: the pure
    /// power law, not band-limited (see [`RoadParams::band_psd`]).
    pub fn psd(&self, n: f64) -> f64 {
        self.effective_roughness() * (n / N0).powf(-self.waviness)
    }

    /// [`RoadParams::psd`] inside [`min_frequency`, `max_frequency`], 0 outside: the Spectral generator's target.
    pub fn band_psd(&self, n: f64) -> f64 {
        if n >= self.min_frequency && n <= self.max_frequency {
            self.psd(n)
        } else {
            0.0
        }
    }

    /// `∫ Gd(n) dn` over [`min_frequency`, `max_frequency`], m²: the variance of the band-limited profile.
    pub fn band_variance(&self) -> f64 {
        let (g, w, lo, hi) = (self.effective_roughness(), self.waviness, self.min_frequency, self.max_frequency);
        if (w - 1.0).abs() < 1e-12 {
            g * N0 * (hi / lo).ln()
        } else {
            g * N0.powf(w) * (lo.powf(1.0 - w) - hi.powf(1.0 - w)) / (w - 1.0)
        }
    }

    /// Check every rule; the first broken one is returned, named by its FMI variable.
    ///
    /// Rules (all parameters are checked whatever the generator, so a value is never silently accepted):
    /// `road.roughness` finite and > 0; `road.waviness` finite, > 0 and ≤ [`MAX_WAVINESS`];
    /// `road.minFrequency` finite and ≥ [`MIN_FREQUENCY_LIMIT`]; `road.maxFrequency` finite and
    /// ≤ [`MAX_FREQUENCY_LIMIT`]; `road.minFrequency` < `road.maxFrequency`; `road.cutoffFrequency` finite,
    /// ≥ 0 and ≤ [`MAX_FREQUENCY_LIMIT`]. Class, generator and seed are enums/integers and always valid.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        let r = self.roughness;
        if !r.is_finite() || r <= 0.0 {
            return Err(InvalidParameter::new("road.roughness", r, "must be finite and greater than 0"));
        }
        let w = self.waviness;
        if !w.is_finite() || w <= 0.0 || w > MAX_WAVINESS {
            return Err(InvalidParameter::new(
                "road.waviness",
                w,
                format!("must be finite, greater than 0 and at most {MAX_WAVINESS}"),
            ));
        }
        let lo = self.min_frequency;
        if !lo.is_finite() || lo < MIN_FREQUENCY_LIMIT {
            return Err(InvalidParameter::new(
                "road.minFrequency",
                lo,
                format!("must be finite and at least {MIN_FREQUENCY_LIMIT}"),
            ));
        }
        let hi = self.max_frequency;
        if !hi.is_finite() || hi > MAX_FREQUENCY_LIMIT {
            return Err(InvalidParameter::new(
                "road.maxFrequency",
                hi,
                format!("must be finite and at most {MAX_FREQUENCY_LIMIT}"),
            ));
        }
        if lo >= hi {
            return Err(InvalidParameter::new(
                "road.minFrequency",
                lo,
                format!("must be less than road.maxFrequency ({hi})"),
            ));
        }
        let c = self.cutoff_frequency;
        if !c.is_finite() || !(0.0..=MAX_FREQUENCY_LIMIT).contains(&c) {
            return Err(InvalidParameter::new(
                "road.cutoffFrequency",
                c,
                format!("must be finite, at least 0 and at most {MAX_FREQUENCY_LIMIT}"),
            ));
        }
        if !self.crg.v.is_finite() {
            return Err(InvalidParameter::new("road.crg.v", self.crg.v, "must be finite"));
        }
        if self.crg.u_start.is_infinite() {
            return Err(InvalidParameter::new("road.crg.uStart", self.crg.u_start, "must be finite"));
        }
        Ok(())
    }
}
