//! Spectral estimation: Welch PSD (Hann, 50 % overlap, mean removed per segment) and 1/3-octave band averages.
mod welch;

pub use welch::{band_mean, third_octave_bands, welch};
