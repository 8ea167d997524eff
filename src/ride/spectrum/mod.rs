//! Spectral estimation (Welch) and related helpers.
