//! Road generators against their targets: statistics with bounds derived from the record, not tuned.
use std::sync::OnceLock;
use std::time::Instant;

use vehicle_ride::ride::road::{
    seed_uniforms, Generator, Road, RoadClass, RoadParams, CACHE_HALVES, N0, PENDING_HALVES, WIENER_DX,
};
use vehicle_ride::ride::spectrum::{band_mean, third_octave_bands, welch};

const WHEELBASE: f64 = 2.6;
/// Sampling distance of the long records, m (Nyquist 5 cycle/m > 2.83).
const DS: f64 = 0.1;
/// Samples in a long record (100 km).
const RECORD: usize = 1_000_000;
/// Welch segment (1638.4 m, line spacing 6.1e-4 cycle/m).
const SEG: usize = 1 << 14;

fn params(generator: Generator) -> RoadParams {
    RoadParams { generator, ..RoadParams::default() }
}

fn record(p: &RoadParams, ds: f64, n: usize) -> Vec<f64> {
    let mut r = Road::new(p, WHEELBASE).unwrap();
    (0..n).map(|i| r.profile(i as f64 * ds)).collect()
}

fn spectral_record() -> &'static Vec<f64> {
    static R: OnceLock<Vec<f64>> = OnceLock::new();
    R.get_or_init(|| record(&params(Generator::Spectral), DS, RECORD))
}
fn wiener_record(cutoff: f64) -> &'static Vec<f64> {
    static A: OnceLock<Vec<f64>> = OnceLock::new();
    static B: OnceLock<Vec<f64>> = OnceLock::new();
    let cell = if cutoff > 0.0 { &A } else { &B };
    cell.get_or_init(|| {
        let p = RoadParams { generator: Generator::Wiener, cutoff_frequency: cutoff, ..RoadParams::default() };
        record(&p, DS, RECORD)
    })
}

/// Standard normal quantile-free chi-square bounds (Wilson–Hilferty) for a ratio estimate/expectation with
/// `nu` degrees of freedom at ±z sigma.
fn chi2_ratio_bounds(nu: f64, z: f64) -> (f64, f64) {
    let a = 2.0 / (9.0 * nu);
    ((1.0 - a - z * a.sqrt()).powi(3), (1.0 - a + z * a.sqrt()).powi(3))
}

/// Degrees of freedom of a Welch band mean over `lines` lines and `segments` segments (Hann, 50 % overlap).
/// Adjacent Hann lines: |ρ|² = (2/3)² and (1/6)² at one and two lines apart, so the band mean's variance is that of
/// lines / (1 + 2·4/9 + 2/36) independent lines; overlapping segments: |ρ|² = (1/3)², factor 1 + 2/9.
/// Each line of one periodogram is χ²₂/2. Gaussian assumption: conservative for the random-phase (fixed amplitude)
/// spectral road.
fn welch_dof(lines: usize, segments: usize) -> f64 {
    let cf = 1.0 + 2.0 * 4.0 / 9.0 + 2.0 / 36.0;
    let ct = 1.0 + 2.0 / 9.0;
    2.0 * lines as f64 * segments as f64 / (cf * ct)
}

/// Per-band z: 4σ (two-sided p ≈ 6e-5 per band; over the ~80 bands of this file the family-wise rate is < 0.5 %).
const Z: f64 = 4.0;

fn check_bands(label: &str, x: &[f64], ds: f64, seg: usize, f_lo: f64, f_hi: f64, target: impl Fn(f64) -> f64) {
    let (f, p) = welch(x, 1.0 / ds, seg);
    let segments = (x.len() - seg) / (seg / 2) + 1;
    let expected: Vec<f64> = f.iter().map(|&n| target(n)).collect();
    let bands = third_octave_bands(&f, &p, f_lo, f_hi);
    let ebands = third_octave_bands(&f, &expected, f_lo, f_hi);
    assert!(bands.len() >= 5, "{label}: too few bands");
    for ((fc, m, lines), (_, e, _)) in bands.iter().zip(&ebands) {
        let (lo, hi) = chi2_ratio_bounds(welch_dof(*lines, segments), Z);
        let r = m / e;
        eprintln!("{label}: band {fc:8.4} lines {lines:5} ratio {r:.4} bounds [{lo:.3}, {hi:.3}]");
        assert!(r > lo && r < hi, "{label}: band {fc} ratio {r} outside [{lo}, {hi}]");
    }
}

#[test]
fn seed_uniforms_are_pinned() {
    // Stability contract: if these change, every user's road changes.
    let u = seed_uniforms(1, Generator::Spectral, 0, 4);
    eprintln!("{u:?}");
    let pinned = PINNED;
    assert_eq!(u, pinned);
}
const PINNED: [f64; 4] = [0.9726511888993815, 0.41672168875128823, 0.3491277357767416, 0.6785600253308829];

#[test]
fn seeds_differ_by_seed_generator_and_stream() {
    let a = seed_uniforms(1, Generator::Spectral, 0, 4);
    assert_ne!(a, seed_uniforms(2, Generator::Spectral, 0, 4));
    assert_ne!(a, seed_uniforms(1, Generator::Harmonic, 0, 4));
    assert_ne!(a, seed_uniforms(1, Generator::Spectral, 1, 4));
    assert!(a.iter().all(|&u| (0.0..1.0).contains(&u)));
}

#[test]
fn classes_and_enums() {
    assert_eq!(RoadClass::C.roughness(), Some(256e-6));
    assert_eq!(RoadClass::A.roughness(), Some(16e-6));
    assert_eq!(RoadClass::H.roughness(), Some(262144e-6));
    assert_eq!(RoadClass::Custom.roughness(), None);
    for i in 1..=9 {
        assert_eq!(RoadClass::from_i32(i).unwrap() as i32, i);
    }
    assert_eq!(RoadClass::from_i32(0), None);
    assert_eq!(RoadClass::from_i32(10), None);
    for i in 1..=5 {
        assert_eq!(Generator::from_i32(i).unwrap() as i32, i);
    }
    assert_eq!(Generator::from_i32(6), None);
    let p = RoadParams { class: RoadClass::Custom, roughness: 1e-5, ..RoadParams::default() };
    assert_eq!(p.effective_roughness(), 1e-5);
    assert_eq!(RoadParams::default().effective_roughness(), 256e-6);
    assert!((RoadParams::default().psd(0.2) - 64e-6).abs() < 1e-18);
}

#[test]
fn validate_names_each_rule() {
    let ok = RoadParams::default();
    assert_eq!(ok.validate(), Ok(()));
    let cases: Vec<(RoadParams, &str)> = vec![
        (RoadParams { roughness: 0.0, ..ok.clone() }, "road.roughness"),
        (RoadParams { roughness: -1.0, ..ok.clone() }, "road.roughness"),
        (RoadParams { roughness: f64::NAN, ..ok.clone() }, "road.roughness"),
        (RoadParams { roughness: f64::INFINITY, ..ok.clone() }, "road.roughness"),
        (RoadParams { waviness: 0.0, ..ok.clone() }, "road.waviness"),
        (RoadParams { waviness: f64::NAN, ..ok.clone() }, "road.waviness"),
        (RoadParams { waviness: 11.0, ..ok.clone() }, "road.waviness"),
        (RoadParams { min_frequency: 0.0, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { min_frequency: -0.01, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { min_frequency: 5e-5, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { min_frequency: f64::NAN, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { min_frequency: 3.0, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { min_frequency: 2.83, ..ok.clone() }, "road.minFrequency"),
        (RoadParams { max_frequency: f64::INFINITY, ..ok.clone() }, "road.maxFrequency"),
        (RoadParams { max_frequency: 101.0, ..ok.clone() }, "road.maxFrequency"),
        (RoadParams { max_frequency: f64::NAN, ..ok.clone() }, "road.maxFrequency"),
        (RoadParams { cutoff_frequency: -1e-3, ..ok.clone() }, "road.cutoffFrequency"),
        (RoadParams { cutoff_frequency: f64::NAN, ..ok.clone() }, "road.cutoffFrequency"),
        (RoadParams { cutoff_frequency: 1000.0, ..ok.clone() }, "road.cutoffFrequency"),
    ];
    for (p, name) in cases {
        let e = p.validate().unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(Road::new(&p, WHEELBASE).is_err());
    }
    let e = RoadParams { min_frequency: 3.0, ..ok.clone() }.validate().unwrap_err();
    assert_eq!(e.to_string(), "road.minFrequency = 3 is invalid: must be less than road.maxFrequency (2.83).");
    assert_eq!(Road::new(&ok, -1.0).unwrap_err().name, "geometry.wheelbase");
    assert!(RoadParams { cutoff_frequency: 0.0, ..ok.clone() }.validate().is_ok());
    assert!(RoadParams { min_frequency: 1e-4, max_frequency: 100.0, ..ok }.validate().is_ok());
}

#[test]
fn spectral_psd_in_third_octaves() {
    let x = spectral_record();
    let p = params(Generator::Spectral);
    let df = 1.0 / (SEG as f64 * DS);
    // Bands clear of the hard edges by 4 Welch lines (the Hann main lobe is ±2 lines).
    check_bands("spectral", x, DS, SEG, p.min_frequency + 4.0 * df, p.max_frequency - 4.0 * df, |n| p.band_psd(n));
}

#[test]
fn spectral_variance_is_band_integral() {
    let x = spectral_record();
    let p = params(Generator::Spectral);
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let expected = p.band_variance();
    // Var(sample variance) ≈ (1/X) ∫ G² dn for a Gaussian record of length X (conservative for random phase).
    let xlen = n * DS;
    let (g, lo, hi) = (p.effective_roughness(), p.min_frequency, p.max_frequency);
    let int_g2 = g * g * N0.powi(4) * (lo.powi(-3) - hi.powi(-3)) / 3.0;
    let rel_sd = (int_g2 / xlen).sqrt() / expected;
    let r = var / expected;
    eprintln!("spectral variance ratio {r:.4} (σ = {:.2} mm), 1σ = {rel_sd:.4}", expected.sqrt() * 1e3);
    assert!((r - 1.0).abs() < Z * rel_sd, "variance ratio {r}, 1σ {rel_sd}");
}

#[test]
fn harmonic_band_by_band() {
    let p = params(Generator::Harmonic);
    let road = Road::new(&p, WHEELBASE).unwrap();
    let comps = road.harmonic_components().to_vec();
    assert_eq!(comps.len(), 24); // round(3 log2(2.83/0.011)) = round(24.02)
    let x = record(&p, DS, RECORD);
    let seg = 1 << 15; // 3277 m: ≥ 4 lines between each sine and its band's edges
    let (f, psd) = welch(&x, 1.0 / DS, seg);
    let df = f[1];
    for c in &comps {
        let lo = c.frequency * 2f64.powf(-1.0 / 6.0);
        let hi = c.frequency * 2f64.powf(1.0 / 6.0);
        assert!((hi - lo - c.bandwidth).abs() < 1e-12);
        // Its own discrete spectrum: the band's power (Σ psd·df) is the sine's a²/2 = Gd(n_k) Δn_k.
        let (mean, lines) = band_mean(&f, &psd, lo, hi);
        let power = mean * lines as f64 * df;
        let r = power / (c.amplitude * c.amplitude / 2.0);
        let r_class = power / c.bandwidth / p.psd(c.frequency);
        eprintln!("harmonic: n {:.4} lines {lines} power ratio {r:.5} band-mean/Gd {r_class:.4}", c.frequency);
        // Deterministic: the only error is Hann leakage beyond ≥ 4 lines (< 1e-4 of the power) and the other sines'
        // sidelobes; 1 % is far outside both.
        assert!((r - 1.0).abs() < 0.01, "band {} ratio {r}", c.frequency);
        assert!((r_class - 1.0).abs() < 0.01);
    }
}

#[test]
fn wiener_cutoff_psd_and_variance() {
    let p = RoadParams { generator: Generator::Wiener, ..RoadParams::default() };
    let x = wiener_record(p.cutoff_frequency);
    let road = Road::new(&p, WHEELBASE).unwrap();
    let sigma = road.wiener_sigma().unwrap();
    assert!((sigma - 0.01912).abs() < 5e-5, "σ = {sigma}"); // class C, n_c = 0.011: 19.1 mm
                                                            // Every (DS/Δx)-th grid point is exactly AR(1) with φ_s = φ^(DS/Δx), variance σ²; its one-sided PSD:
    let m = (DS / WIENER_DX).round() as i32;
    let phi = (-std::f64::consts::TAU * p.cutoff_frequency * WIENER_DX).exp().powi(m);
    let s2 = sigma * sigma;
    let ar = move |n: f64| {
        2.0 * DS * s2 * (1.0 - phi * phi) / (1.0 - 2.0 * phi * (std::f64::consts::TAU * n * DS).cos() + phi * phi)
    };
    // … which is the Lorentzian-type Gd n0²/(n² + n_c²) times ≈ 1/sinc²(n DS) (aliasing of the sampled record):
    let lorentz = |n: f64| p.effective_roughness() * N0 * N0 / (n * n + p.cutoff_frequency.powi(2));
    for n in [0.001, 0.011, 0.1, 1.0, 2.0] {
        let u = std::f64::consts::PI * n * DS;
        let sinc2 = (u.sin() / u).powi(2);
        assert!((ar(n) * sinc2 / lorentz(n) - 1.0).abs() < 0.005, "n {n}: {}", ar(n) * sinc2 / lorentz(n));
    }
    let df = 1.0 / (SEG as f64 * DS);
    check_bands("wiener n_c", x, DS, SEG, 4.0 * df, 4.0, ar);
    // Stationary variance σ²: Var(ŝ²)/σ⁴ ≈ 1/(π n_c X) for R(τ) = σ² e^(−2π n_c |τ|).
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let rel_sd = (1.0 / (std::f64::consts::PI * p.cutoff_frequency * n * DS)).sqrt();
    let r = var / s2;
    eprintln!("wiener stationary variance ratio {r:.4}, 1σ {rel_sd:.4}");
    assert!((r - 1.0).abs() < Z * rel_sd);
}

#[test]
fn wiener_pure_psd_and_variance_law() {
    let p = RoadParams { generator: Generator::Wiener, cutoff_frequency: 0.0, ..RoadParams::default() };
    let x = wiener_record(0.0);
    let g = p.effective_roughness();
    // Grid points DS apart: a random walk with increment variance s² = 2π² Gd n0² DS; one-sided PSD
    // 2 DS s² / (2 − 2 cos 2πnDS) → Gd n0²/n² for small n.
    let s2 = 2.0 * std::f64::consts::PI.powi(2) * g * N0 * N0 * DS;
    let rw = |n: f64| 2.0 * DS * s2 / (2.0 - 2.0 * (std::f64::consts::TAU * n * DS).cos());
    // The finite record: per-segment mean removal and Hann leakage of the 1/n² spectrum matter only within a few
    // lines of 0; start 16 lines up.
    let df = 1.0 / (SEG as f64 * DS);
    check_bands("wiener pure", x, DS, SEG, 16.0 * df, 4.0, rw);
    // Variance law: Var[q(x0 + X) − q(x0)] = 2π² Gd n0² X, from disjoint (independent) increments.
    for len in [1.0, 10.0, 100.0] {
        let step = (len / DS).round() as usize;
        let incs: Vec<f64> = x.chunks_exact(step).zip(x.chunks_exact(step).skip(1)).map(|(a, b)| b[0] - a[0]).collect();
        let m = incs.len() as f64;
        let var = incs.iter().map(|d| d * d).sum::<f64>() / m; // known zero mean
        let expected = 2.0 * std::f64::consts::PI.powi(2) * g * N0 * N0 * len;
        let (lo, hi) = chi2_ratio_bounds(m, Z);
        let r = var / expected;
        eprintln!("wiener pure: X {len} m, {m} increments, ratio {r:.4} bounds [{lo:.3}, {hi:.3}]");
        assert!(r > lo && r < hi);
    }
    assert_eq!(Road::new(&p, WHEELBASE).unwrap().profile(0.0), 0.0);
}

fn all_generators() -> [RoadParams; 4] {
    [
        params(Generator::Spectral),
        params(Generator::Harmonic),
        params(Generator::Wiener),
        RoadParams { generator: Generator::Wiener, cutoff_frequency: 0.0, ..RoadParams::default() },
    ]
}

#[test]
fn same_seed_same_road_other_seed_other_road() {
    for p in all_generators() {
        let a = record(&p, 0.37, 3000);
        let b = record(&p, 0.37, 3000);
        assert!(a.iter().zip(&b).all(|(u, v)| u.to_bits() == v.to_bits()), "{:?}", p.generator);
        let q = RoadParams { seed: 2, ..p.clone() };
        let c = record(&q, 0.37, 3000);
        let differ = a.iter().zip(&c).filter(|(u, v)| u != v).count();
        assert!(differ > 2990, "{:?}: {differ}", p.generator);
    }
}

#[test]
fn profile_independent_of_speed_and_call_order() {
    for p in all_generators() {
        // Drive at 0.0167 m and at 0.0733 m per call; evaluate each road at the other's positions.
        let mut slow = Road::new(&p, WHEELBASE).unwrap();
        let mut fast = Road::new(&p, WHEELBASE).unwrap();
        let xs: Vec<f64> = (0..12000).map(|i| i as f64 * 0.0167).collect();
        let xf: Vec<f64> = (0..2800).map(|i| i as f64 * 0.0733).collect();
        let hs: Vec<[f64; 2]> = xs.iter().map(|&x| slow.heights(x, 0.0)).collect();
        let hf: Vec<[f64; 2]> = xf.iter().map(|&x| fast.heights(x, 0.0)).collect();
        let mut fresh = Road::new(&p, WHEELBASE).unwrap();
        // shuffled order (a fixed permutation), front and rear positions
        // (400 of them: for Wiener each backward jump regenerates the chain from 0, correct but O(x))
        for k in 0..400 {
            let i = (k * 1237) % xf.len();
            assert_eq!(fresh.profile(xf[i]).to_bits(), hf[i][0].to_bits(), "{:?}", p.generator);
            assert_eq!(fresh.profile(xf[i] - WHEELBASE).to_bits(), hf[i][1].to_bits());
        }
        for (i, &x) in xs.iter().enumerate().step_by(7) {
            assert_eq!(fast.profile(x).to_bits(), hs[i][0].to_bits(), "{:?}", p.generator);
        }
    }
}

#[test]
fn rear_wheel_replays_front_one_wheelbase_later() {
    let wb = 2.5; // exactly representable, as is the step 0.125 below
    for p in all_generators() {
        // Constant speed: the rear at step i is the front at step i − 20, bitwise.
        let mut r = Road::new(&p, wb).unwrap();
        let h: Vec<[f64; 2]> = (0..4000).map(|i| r.heights(i as f64 * 0.125, 0.0)).collect();
        for i in 20..h.len() {
            assert_eq!(h[i][1].to_bits(), h[i - 20][0].to_bits(), "{:?}", p.generator);
        }
        // Varying speed: the rear is the profile at x − L, bitwise.
        let mut r = Road::new(&p, wb).unwrap();
        let mut check = Road::new(&p, wb).unwrap();
        let mut x = 0.0;
        for i in 0..20000 {
            let v = 16.67 * (1.0 + 0.9 * (i as f64 * 0.003).sin()); // 1.7 … 31.7 m/s
            x += v * 1e-3;
            let [f, rear] = r.heights(x, 0.0);
            assert_eq!(f.to_bits(), check.profile(x).to_bits());
            assert_eq!(rear.to_bits(), check.profile(x - wb).to_bits());
        }
    }
}

#[test]
fn external_replays_front_one_wheelbase_later() {
    let p = params(Generator::External);
    let wb = 2.5;
    let f = |x: f64| 0.01 * (0.7 * x).sin() + 0.004 * (3.1 * x).cos();
    let f2max = 0.01 * 0.49 + 0.004 * 3.1 * 3.1; // max |f''|
                                                 // Constant speed, L a multiple of the step: exact replay.
    let mut r = Road::new(&p, wb).unwrap();
    let h: Vec<[f64; 2]> = (0..4000).map(|i| r.heights(i as f64 * 0.125, f(i as f64 * 0.125))).collect();
    for (i, hi) in h.iter().enumerate() {
        assert_eq!(hi[0], f(i as f64 * 0.125));
        let expect = if i >= 20 { h[i - 20][0] } else { h[0][0] }; // flat road behind the start
        assert_eq!(hi[1].to_bits(), expect.to_bits(), "step {i}");
    }
    // Varying speed: linear interpolation between records, error ≤ max|f''| h²/8 with h the record spacing.
    let mut r = Road::new(&p, wb).unwrap();
    let mut x = 0.0;
    let mut hmax: f64 = 0.0;
    for i in 0..50000 {
        let v = 16.67 * (1.0 + 0.9 * (i as f64 * 0.003).sin());
        let dx = v * 1e-3;
        hmax = hmax.max(dx);
        x += dx;
        let [fr, rear] = r.heights(x, f(x));
        assert_eq!(fr, f(x));
        if x > wb + 0.1 {
            let bound = f2max * hmax * hmax / 8.0 + 1e-15;
            assert!((rear - f(x - wb)).abs() <= bound, "x {x}: {} > {bound}", (rear - f(x - wb)).abs());
        }
        assert!(r.cached_samples() <= (wb / 1.67e-3) as usize + 3, "{}", r.cached_samples());
    }
}

/// Analytic E[(q(x+Δ) − q(x))²] = ∫ G(n) 2(1 − cos 2πnΔ) dn for the band (midpoint rule, 20000 log steps).
fn increment_variance(p: &RoadParams, delta: f64) -> f64 {
    let (lo, hi) = (p.min_frequency.ln(), p.max_frequency.ln());
    let k = 20000;
    (0..k)
        .map(|i| {
            let n = (lo + (i as f64 + 0.5) * (hi - lo) / k as f64).exp();
            p.psd(n) * 2.0 * (1.0 - (std::f64::consts::TAU * n * delta).cos()) * n * (hi - lo) / k as f64
        })
        .sum()
}

#[test]
fn no_seam_at_segment_boundaries() {
    let delta = 0.1;
    // Short segments (36 m) for many boundaries; then the default layout.
    for (p, count) in
        [(RoadParams { min_frequency: 0.5, ..RoadParams::default() }, 2000usize), (RoadParams::default(), 60)]
    {
        let mut road = Road::new(&p, WHEELBASE).unwrap();
        let lay = road.segment_layout();
        assert_eq!(lay.len(), 1);
        let hop = lay[0].length / 2.0;
        let e = increment_variance(&p, delta);
        let mut at_b = Vec::new();
        let mut mid = Vec::new();
        for j in 1..=count {
            let xb = j as f64 * hop;
            at_b.push(road.profile(xb + delta / 2.0) - road.profile(xb - delta / 2.0));
            let xm = xb + hop / 2.0;
            mid.push(road.profile(xm + delta / 2.0) - road.profile(xm - delta / 2.0));
        }
        let ms = |v: &[f64]| v.iter().map(|d| d * d).sum::<f64>() / v.len() as f64;
        let (rb, rm) = (ms(&at_b) / e, ms(&mid) / e);
        // Gaussian increments, independent across boundaries: mean square ~ χ²_M / M.
        let (lo, hi) = chi2_ratio_bounds(count as f64, Z);
        let worst = at_b.iter().fold(0.0f64, |a, d| a.max(d.abs())) / e.sqrt();
        eprintln!(
            "seam: hop {hop:.1} m, {count} boundaries, E d² ratio boundary {rb:.3} interior {rm:.3} \
             bounds [{lo:.3}, {hi:.3}], max |d|/σ_d {worst:.2}"
        );
        assert!(rb > lo && rb < hi && rm > lo && rm < hi);
        // A seam between independent segments would jump by ~σ√2 (≈ 12 σ_d by default); Gaussian max of M: < 4.5 σ_d.
        assert!(worst < 4.5);
    }
}

#[test]
fn memory_bounded_after_100_km() {
    for p in all_generators() {
        let mut road = Road::new(&p, WHEELBASE).unwrap();
        let mut peak = 0;
        let step = 0.2; // the bound does not depend on the step (Wiener: by one step's samples)
        for i in 0..(100_000.0 / step) as usize {
            road.heights(i as f64 * step, 0.0);
            peak = peak.max(road.cached_samples());
        }
        let bound = match p.generator {
            // ≤ CACHE_HALVES + PENDING_HALVES half-segments of 32768 samples, the window (65536) and the line
            // amplitudes (6550) per sub-band: 2.55 MiB, within the 6 segments (3 MiB) of the older cache
            Generator::Spectral => (CACHE_HALVES + PENDING_HALVES) * 32768 + 65536 + 6550,
            Generator::Harmonic => 0,
            // a wheelbase of 0.01 m samples plus the stencil and one step
            _ => (WHEELBASE / WIENER_DX) as usize + (step / WIENER_DX) as usize + 4,
        };
        eprintln!("{:?}: peak cached samples {peak} ({} KiB), bound {bound}", p.generator, peak * 8 / 1024);
        assert!(peak <= bound);
    }
    // External at 1 ms steps, 16.67 m/s: ≈ wheelbase / step records.
    let mut road = Road::new(&params(Generator::External), WHEELBASE).unwrap();
    let mut peak = 0;
    for i in 0..1_000_000 {
        road.heights(i as f64 * 0.01667, 0.0);
        peak = peak.max(road.cached_samples());
    }
    eprintln!("External: peak records {peak} (16.7 km)");
    assert!(peak <= (WHEELBASE / 0.01667) as usize + 2);
}

#[test]
fn clone_and_postcard_round_trip_continue_bitwise() {
    let mut gens = all_generators().to_vec();
    gens.push(params(Generator::External));
    for p in gens {
        let mut road = Road::new(&p, WHEELBASE).unwrap();
        let ext = |x: f64| (0.3 * x).sin() * 0.01;
        let mut x = 0.0;
        for _ in 0..5000 {
            x += 0.0173;
            road.heights(x, ext(x));
        }
        let mut cloned = road.clone();
        let bytes = postcard::to_allocvec(&road).unwrap();
        let mut restored: Road = postcard::from_bytes(&bytes).unwrap();
        for _ in 0..20000 {
            x += 0.0731;
            let a = road.heights(x, ext(x));
            let b = cloned.heights(x, ext(x));
            let c = restored.heights(x, ext(x));
            for k in 0..2 {
                assert_eq!(a[k].to_bits(), b[k].to_bits(), "{:?}", p.generator);
                assert_eq!(a[k].to_bits(), c[k].to_bits(), "{:?}", p.generator);
            }
        }
        eprintln!("{:?}: serialized state {} bytes", p.generator, bytes.len());
    }
}

#[test]
fn timing_first_heights_and_60_km() {
    // No assertion: the figures go into the docs (run with --release for them).
    for p in all_generators() {
        let t0 = Instant::now();
        let mut road = Road::new(&p, WHEELBASE).unwrap();
        road.heights(0.0, 0.0);
        let first = t0.elapsed();
        // 60 km at 1 ms steps, 16.67 m/s; a tenth of it (6 km) in debug builds to keep `cargo test` short.
        let calls = if cfg!(debug_assertions) { 360_000usize } else { 3_600_000 };
        let t1 = Instant::now();
        let mut acc = 0.0;
        for i in 1..calls {
            let h = road.heights(i as f64 * 0.0166667, 0.0);
            acc += h[0] - h[1];
        }
        eprintln!(
            "{:?}: new + first heights {:.2} ms; {:.0} km at 1 ms ({calls} calls) {:.3} s ({:.0} ns/call) [{acc:.3e}]",
            p.generator,
            first.as_secs_f64() * 1e3,
            calls as f64 * 0.0166667 / 1000.0,
            t1.elapsed().as_secs_f64(),
            t1.elapsed().as_secs_f64() * 1e9 / calls as f64
        );
    }
}

/// `Road::heights` advances each wheel's Catmull-Rom stencil along the grid; `Road::profile` looks every value up
/// afresh. Both must give the same bits over long drives: across many spectral segment boundaries (a narrow
/// band has short segments, a wide one several sub-bands), at speeds from a crawl to 150 m/s (where the stencil
/// moves more than its width per call) and at a speed that varies and stops.
#[test]
fn stencil_advanced_along_the_grid_equals_fresh_lookup() {
    let short_segments = RoadParams { min_frequency: 0.05, ..RoadParams::default() };
    let sub_bands = RoadParams { min_frequency: 0.002, max_frequency: 10.0, seed: 7, ..RoadParams::default() };
    assert!(Road::new(&short_segments, WHEELBASE).unwrap().segment_layout()[0].length < 600.0);
    assert!(Road::new(&sub_bands, WHEELBASE).unwrap().segment_layout().len() >= 2);
    let mut cases = vec![params(Generator::Spectral), short_segments, sub_bands];
    cases.extend(all_generators().into_iter().skip(1));
    let h = 1e-3;
    for p in &cases {
        let speeds: [&dyn Fn(usize) -> f64; 5] = [
            &|_| 16.67,
            &|_| 0.3,
            &|_| 150.0,
            &|i| 40.0 * (1.0 + (i as f64 * 1e-4).sin()), // 0 … 80 m/s, stopping at the troughs
            &|i| if (i / 5000) % 3 == 0 { 0.0 } else { 27.0 + 20.0 * (i as f64 * 7e-3).cos() },
        ];
        for (k, v) in speeds.iter().enumerate() {
            let steps = if p.generator == Generator::Spectral { 150_000 } else { 30_000 };
            let mut road = Road::new(p, WHEELBASE).unwrap();
            let mut fresh = Road::new(p, WHEELBASE).unwrap();
            let mut x = 0.0;
            for i in 0..steps {
                let [front, rear] = road.heights(x, 0.0);
                assert_eq!(front.to_bits(), fresh.profile(x).to_bits(), "{p:?} speed {k} step {i}");
                assert_eq!(rear.to_bits(), fresh.profile(x - WHEELBASE).to_bits(), "{p:?} speed {k} step {i}");
                x += v(i) * h;
            }
            if p.generator == Generator::Spectral && k == 2 {
                // Of the band with the shortest segments: boundaries crossed in that band are what is tested.
                let seg = road.segment_layout().iter().map(|s| s.length).fold(f64::INFINITY, f64::min);
                assert!(x > 4.0 * seg, "{p:?}: the drive crosses only {:.1} segments", x / seg);
            }
        }
    }
}
