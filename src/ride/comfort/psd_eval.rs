//! a_w from a one-sided PSD, and the simplified GB/T 4970 weighting (docs/model/comfort.md).

/// `a_w = √(Σ W(fᵢ)² G(fᵢ) Δf)` over the PSD lines: `freqs` equally spaced (Hz, as from
/// [`crate::ride::spectrum::welch`]), `psd` one-sided (unit²/Hz), `weight` the gain |W(f)| (e.g.
/// `|f| Weighting::Wk.gain(f)` or [`gbt4970_weight`]). Every line counts with the full spacing `Δf` (the rule for
/// which `Σ psd Δf` of a Welch PSD is the mean power). 0 for fewer than two lines.
pub fn aw_from_psd(freqs: &[f64], psd: &[f64], weight: impl Fn(f64) -> f64) -> f64 {
    let n = freqs.len().min(psd.len());
    if n < 2 {
        return 0.0;
    }
    let df = (freqs[n - 1] - freqs[0]) / (n - 1) as f64;
    let s: f64 = freqs[..n]
        .iter()
        .zip(&psd[..n])
        .map(|(&f, &g)| {
            let w = weight(f);
            w * w * g
        })
        .sum();
    (s * df).max(0.0).sqrt()
}

/// Simplified vertical weighting of GB/T 4970 for the PSD route: 0.5 on 0.5–2 Hz, f/4 on 2–4 Hz, 1 on
/// 4–12.5 Hz, 12.5/f on 12.5–80 Hz, 0 outside 0.5–80 Hz (continuous at 2, 4, 12.5 Hz; both ends included).
pub fn gbt4970_weight(f: f64) -> f64 {
    if !(0.5..=80.0).contains(&f) {
        0.0
    } else if f <= 2.0 {
        0.5
    } else if f <= 4.0 {
        f / 4.0
    } else if f <= 12.5 {
        1.0
    } else {
        12.5 / f
    }
}
