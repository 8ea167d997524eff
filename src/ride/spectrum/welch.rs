//! Welch PSD and 1/3-octave band averages.
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

/// One-sided Welch PSD.
///
/// Periodic Hann window `w[m] = ½(1 − cos 2πm/M)`, `M = segment` (any length ≥ 2; powers of two are fastest),
/// 50 % overlap (hop ⌊M/2⌋; segments that do not fit at the end are left out), the **mean of each segment is
/// removed** before windowing. Scaling: `psd[k] = c |X_k|² / (fs Σw²)`, `c = 2` except at 0 and Nyquist (`c = 1`),
/// averaged over segments, so that `Σ psd · fs/M` is the mean power. Returns `(frequencies k·fs/M, psd)` for
/// k = 0 … ⌊M/2⌋, psd in unit²/Hz (unit²/(cycle/m) when `sample_rate` is in samples/m). Empty vectors if the signal
/// is shorter than one segment or `segment < 2`.
pub fn welch(signal: &[f64], sample_rate: f64, segment: usize) -> (Vec<f64>, Vec<f64>) {
    let m = segment;
    if m < 2 || signal.len() < m {
        return (Vec::new(), Vec::new());
    }
    let hop = m / 2;
    let win: Vec<f64> = (0..m).map(|i| 0.5 * (1.0 - (std::f64::consts::TAU * i as f64 / m as f64).cos())).collect();
    let s2: f64 = win.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(m);
    let nf = m / 2 + 1;
    let mut acc = vec![0.0; nf];
    let mut buf = vec![Complex::new(0.0, 0.0); m];
    let mut count = 0usize;
    let mut start = 0;
    while start + m <= signal.len() {
        let seg = &signal[start..start + m];
        let mean = seg.iter().sum::<f64>() / m as f64;
        for ((b, &x), &w) in buf.iter_mut().zip(seg).zip(&win) {
            *b = Complex::new((x - mean) * w, 0.0);
        }
        fft.process(&mut buf);
        for (a, b) in acc.iter_mut().zip(&buf) {
            *a += b.norm_sqr();
        }
        count += 1;
        start += hop;
    }
    let scale = 1.0 / (sample_rate * s2 * count as f64);
    let psd = acc
        .iter()
        .enumerate()
        .map(|(k, a)| {
            let c = if k == 0 || (m % 2 == 0 && k == m / 2) { 1.0 } else { 2.0 };
            c * a * scale
        })
        .collect();
    let freqs = (0..nf).map(|k| k as f64 * sample_rate / m as f64).collect();
    (freqs, psd)
}

/// Mean PSD over the lines with `lo ≤ f < hi`, and their number (mean NaN when there are none).
pub fn band_mean(freqs: &[f64], psd: &[f64], lo: f64, hi: f64) -> (f64, usize) {
    let (mut s, mut n) = (0.0, 0usize);
    for (&f, &p) in freqs.iter().zip(psd) {
        if f >= lo && f < hi {
            s += p;
            n += 1;
        }
    }
    (if n == 0 { f64::NAN } else { s / n as f64 }, n)
}

/// Average a PSD over 1/3-octave bands: `(centre, mean PSD, lines in band)` per band.
///
/// **Exact base-10 centres** `f_c = 10^(j/10)` (IEC 61260; 0.1, 0.1259, 0.1585, …, 1, 1.259 …, not the rounded
/// nominal ones), edges `f_c·10^(∓1/20)`, lines with `lower ≤ f < upper`. Only bands lying entirely inside
/// `[f_lo, f_hi]` (relative slack 1e-9) and holding at least one line are returned, in increasing frequency.
pub fn third_octave_bands(freqs: &[f64], psd: &[f64], f_lo: f64, f_hi: f64) -> Vec<(f64, f64, usize)> {
    let mut out = Vec::new();
    if !(f_lo > 0.0 && f_hi > f_lo) {
        return out;
    }
    let half = 10f64.powf(0.05);
    let j0 = (10.0 * (f_lo * half).log10()).floor() as i32 - 1;
    let j1 = (10.0 * (f_hi / half).log10()).ceil() as i32 + 1;
    for j in j0..=j1 {
        let fc = 10f64.powf(j as f64 / 10.0);
        let (lo, hi) = (fc / half, fc * half);
        if lo < f_lo * (1.0 - 1e-9) || hi > f_hi * (1.0 + 1e-9) {
            continue;
        }
        let (mean, n) = band_mean(freqs, psd, lo, hi);
        if n > 0 {
            out.push((fc, mean, n));
        }
    }
    out
}
