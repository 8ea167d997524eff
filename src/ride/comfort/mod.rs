//! ISO 2631-1:1997 whole-body vibration: frequency weightings as exact state-space filters, the figures of a
//! weighted record (a_w, running RMS, MTVV, VDV, crest factor), the combined value a_v, the comfort scale, and the
//! PSD route (including the simplified GB/T 4970 weighting). docs/model/comfort.md. Plain Rust, SI units (m/s², rad/s², s, Hz).
//!
//! * [`Weighting`]: the analog weightings `H = Hh · Hl · Ht · Hs` as cascades of second-order sections in `s`
//!   ([`Biquad`]), their gain, and a minimal, well-scaled real realisation [`FilterStateSpace`] for exact
//!   discretisation together with the vehicle (matrix exponential, no bilinear transform, no pre-warping).
//! * [`RunningStatistics`]: a_w, running RMS (linear integration, τ = 1 s), MTVV, VDV, crest factor, advisories.
//! * [`WeightedRms`]: a_w alone, with the same bits.
//! * [`overall`], [`combined`]: `a_v = √(Σ k² a_w²)`.
//! * [`ComfortReaction`]: the comfort scale with the standard's overlapping bands resolved at geometric means.
//! * [`aw_from_psd`], [`gbt4970_weight`]: a_w from a one-sided PSD (e.g. [`crate::ride::spectrum::welch`]).
mod psd_eval;
mod reaction;
mod statistics;
mod weighting;

pub use psd_eval::{aw_from_psd, gbt4970_weight};
pub use reaction::{combined, overall, ComfortReaction, COMFORT_THRESHOLDS, PITCH_K};
pub use statistics::{Advisories, RunningStatistics, WeightedRms, DEFAULT_TAU};
pub use weighting::{frequency_response, Biquad, FilterStateSpace, Step, Transition, Weighting, WeightingParams};
