//! ISO 2631-1 comfort: weightings against the standard's table, the state-space realisation, its exact
//! discretisation, the running statistics, the comfort scale, the PSD route (docs/model/comfort.md).
use std::f64::consts::{PI, SQRT_2, TAU};

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};
use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use vehicle_ride::ride::comfort::{
    aw_from_psd, combined, frequency_response, gbt4970_weight, overall, ComfortReaction, FilterStateSpace,
    RunningStatistics, Weighting, COMFORT_THRESHOLDS, PITCH_K,
};
use vehicle_ride::ride::spectrum::welch;

const ALL: [Weighting; 6] = [Weighting::Wk, Weighting::Wd, Weighting::We, Weighting::Wc, Weighting::Wj, Weighting::Wf];

const NOMINAL: [f64; 37] = [
    0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0,
    12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0, 100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0,
];
const WK_TABLE: [f64; 37] = [
    31.2, 48.6, 79.0, 121.0, 182.0, 263.0, 352.0, 418.0, 459.0, 477.0, 482.0, 484.0, 494.0, 531.0, 631.0, 804.0, 967.0,
    1039.0, 1054.0, 1036.0, 988.0, 902.0, 768.0, 636.0, 513.0, 405.0, 314.0, 246.0, 186.0, 132.0, 88.7, 54.0, 28.5,
    15.2, 7.90, 3.98, 1.95,
];
const WD_TABLE: [f64; 37] = [
    62.4, 97.3, 158.0, 243.0, 365.0, 530.0, 713.0, 853.0, 944.0, 992.0, 1011.0, 1008.0, 968.0, 890.0, 776.0, 642.0,
    512.0, 409.0, 323.0, 253.0, 202.0, 161.0, 125.0, 100.0, 80.0, 63.2, 49.4, 38.8, 29.5, 21.1, 14.1, 8.63, 4.55, 2.43,
    1.26, 0.64, 0.31,
];

fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n).map(|i| lo * (hi / lo).powf(i as f64 / n as f64)).collect()
}

/// Worst |dB| deviation of the analog gain from the table, at the nominal and at the exact (10^(n/10)) centres.
fn table_deviation(w: Weighting, table: &[f64; 37]) -> (f64, f64, f64) {
    let (mut worst_nom, mut at, mut worst_exact) = (0.0f64, 0.0, 0.0f64);
    for (i, (&f, &t)) in NOMINAL.iter().zip(table).enumerate() {
        let d = db(w.gain(f) / (t / 1000.0));
        if d.abs() > worst_nom.abs() {
            worst_nom = d;
            at = f;
        }
        let fx = 10f64.powf((i as f64 - 10.0) / 10.0);
        worst_exact = worst_exact.max(db(w.gain(fx) / (t / 1000.0)).abs());
    }
    (worst_nom, at, worst_exact)
}

#[test]
fn wk_wd_gain_matches_the_standard_table_within_0_1_db() {
    for (w, table) in [(Weighting::Wk, &WK_TABLE), (Weighting::Wd, &WD_TABLE)] {
        let (nom, at, exact) = table_deviation(w, table);
        println!(
            "{}: worst deviation from the table {:+.4} dB at nominal {} Hz ({:.4} dB at exact 10^(n/10) centres)",
            w.name(),
            nom,
            at,
            exact
        );
        assert!(nom.abs() < 0.1, "{}: {nom} dB at {at} Hz", w.name());
    }
}

#[test]
fn sections_and_orders() {
    let orders: Vec<usize> = ALL.iter().map(|w| w.order()).collect();
    assert_eq!(orders, [8, 6, 6, 6, 6, 8]);
    for w in ALL {
        assert_eq!(w.order(), 2 * w.sections().len());
        assert_eq!(w.state_space().order(), w.order());
        // Upward step and transition: Wk at DC of the step = (f5/f6)², high frequency 1.
        let s = w.sections();
        let hs = s.last().unwrap();
        if let Some(st) = w.params().step {
            assert!((hs.response(1e-9).norm() - (st.f5 / st.f6).powi(2)).abs() < 1e-12);
            assert!((hs.response(1e9).norm() - 1.0).abs() < 1e-9);
        }
    }
    // Gains at 1 Hz vs the table's Wd = 1.011, Wk = 0.482 (sanity of the step).
    assert!((Weighting::Wk.gain(1.0) - 0.482).abs() < 0.003);
    assert!((Weighting::Wd.gain(1.0) - 1.011).abs() < 0.006);
}

#[test]
fn state_space_response_equals_product_of_sections() {
    for w in ALL {
        let ss = w.state_space();
        let wmax = w.sections().iter().map(|s| (s.a[0] / s.a[2]).sqrt()).fold(0.0, f64::max);
        let amax = ss.a.iter().chain(ss.b.iter()).fold(0.0f64, |m, v| m.max(v.abs()));
        let cmax = ss.c.iter().fold(ss.d.abs(), |m, v| m.max(v.abs()));
        println!(
            "{}: order {}, max |A|,|B| = {amax:.1} (max ω {wmax:.1}), max |c|,|d| = {cmax:.3}",
            w.name(),
            ss.order()
        );
        assert!(amax <= 1.5 * wmax, "{}: coefficients not scaled", w.name());
        assert!(cmax < 10.0);
        let mut worst = 0.0f64;
        for f in log_grid(0.01, 400.0, 2000) {
            let a = frequency_response(&ss, f);
            let b = w.response(f);
            worst = worst.max((a - b).norm() / b.norm());
        }
        println!("{}: state space vs sections, worst relative difference {worst:.2e}", w.name());
        assert!(worst < 1e-9, "{}: {worst}", w.name());
    }
}

/// `exp(M)` of a dense matrix, as a row-major flat vector.
fn flat(m: &DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    (0..n * n).map(|k| m[(k / n, k % n)]).collect()
}

fn matvec(phi: &[f64], x: &[f64], y: &mut [f64]) {
    let n = x.len();
    for (i, yi) in y.iter_mut().enumerate() {
        let row = &phi[i * n..(i + 1) * n];
        *yi = row.iter().zip(x).map(|(a, b)| a * b).sum();
    }
}

/// Block system [oscillator (c, s) at ω; filter driven by u = s = sin ωt], discretised by the matrix exponential at
/// step h, run from a given filter state for `settle` s (Φ^N by squaring), then the output amplitude fitted by least squares
/// against the (exact) oscillator states over `measure` s.
fn discrete_amplitude(ss: &FilterStateSpace, f: f64, h: f64, x0: &[f64], settle: f64, measure: f64) -> (f64, f64) {
    let n = ss.order();
    let w = TAU * f;
    let mut m = DMatrix::zeros(n + 2, n + 2);
    m[(0, 1)] = -w;
    m[(1, 0)] = w;
    for i in 0..n {
        m[(2 + i, 1)] = ss.b[i];
        for j in 0..n {
            m[(2 + i, 2 + j)] = ss.a[(i, j)];
        }
    }
    let phi_m = (m * h).exp();
    let phi = flat(&phi_m);
    let mut xv = DVector::zeros(n + 2);
    xv[0] = 1.0; // c = cos 0, s = sin 0
    xv.rows_mut(2, n).copy_from_slice(x0);
    // Settling: x(ns h) = Φ^ns x(0), the same steps taken at once by repeated squaring.
    let ns = (settle / h).round() as usize;
    let (mut p, mut e) = (phi_m, ns);
    while e > 0 {
        if e & 1 == 1 {
            xv = &p * xv;
        }
        p = &p * &p;
        e >>= 1;
    }
    let mut x: Vec<f64> = xv.iter().copied().collect();
    let mut y = vec![0.0; n + 2];
    let nm = (measure / h).round() as usize;
    let (mut sss, mut scc, mut ssc, mut sys, mut syc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..nm {
        {
            let (c, s) = (x[0], x[1]);
            let out: f64 = ss.c.iter().zip(&x[2..]).map(|(a, b)| a * b).sum::<f64>() + ss.d * s;
            sss += s * s;
            scc += c * c;
            ssc += s * c;
            sys += out * s;
            syc += out * c;
        }
        matvec(&phi, &x, &mut y);
        std::mem::swap(&mut x, &mut y);
    }
    let det = sss * scc - ssc * ssc;
    let alpha = (sys * scc - syc * ssc) / det; // coefficient of sin
    let beta = (syc * sss - sys * ssc) / det; // coefficient of cos
                                              // y = α sin + β cos = |H| sin(ωt + φ): α = |H| cos φ, β = |H| sin φ.
    (alpha.hypot(beta), beta.atan2(alpha))
}

#[test]
fn exact_discretisation_has_the_analog_gain() {
    let h = 1e-3;
    for w in ALL {
        let ss = w.state_space();
        let n = ss.order();
        // From rest, settled long enough that the transient is below rounding: the 0.4 Hz high-pass decays as
        // e^(−1.78 t) (25 s); Wf (0.08–0.63 Hz, tested on its own band) as e^(−0.36 t) (150 s).
        let (grid, settle) = match w {
            Weighting::Wf => (log_grid(0.05, 2.0, 60), 150.0),
            _ => (log_grid(0.5, 80.0, 120), 25.0),
        };
        let (mut worst, mut worst_jump, mut worst_phase) = (0.0f64, 0.0f64, 0.0f64);
        let mut prev: Option<f64> = None;
        for &f in &grid {
            let x0 = vec![0.0; n];
            let measure = if w == Weighting::Wf { 20.0 } else { 2.0 };
            let (amp, phase) = discrete_amplitude(&ss, f, h, &x0, settle, measure);
            let an = w.response(f);
            let d = db(amp / an.norm());
            let dphi = (phase - an.arg() + PI).rem_euclid(TAU) - PI;
            worst = worst.max(d.abs());
            worst_phase = worst_phase.max(dphi.abs());
            if let Some(p) = prev {
                worst_jump = worst_jump.max((d - p).abs());
            }
            prev = Some(d);
        }
        println!(
            "{}: exact discretisation at 1 ms vs analog: worst gain {worst:.2e} dB, phase {worst_phase:.2e} rad, \
             worst step between neighbours {worst_jump:.2e} dB ({} points)",
            w.name(),
            grid.len()
        );
        assert!(worst < 0.1, "{}: {worst} dB", w.name());
        assert!(worst < 1e-6, "{}: exact discretisation should be exact, {worst} dB", w.name());
        assert!(worst_jump < 1e-6, "{}: gain not continuous", w.name());
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Running statistics

fn sine_stats(amp: f64, f: f64, h: f64, n: usize) -> RunningStatistics {
    let mut st = RunningStatistics::new(h);
    for k in 0..n {
        st.push(amp * (TAU * f * k as f64 * h).sin());
    }
    st
}

#[test]
fn running_statistics_of_a_sine() {
    let (amp, f, h) = (1.7, 2.0, 1e-3);
    for n in [10_000usize, 10_334, 61_001] {
        let t = n as f64 * h;
        let mut st = RunningStatistics::new(h);
        assert_eq!(st.window_len(), 1000);
        let rms = amp / SQRT_2;
        let mut worst_rr = 0.0f64;
        for k in 0..n {
            st.push(amp * (TAU * f * k as f64 * h).sin());
            if k + 1 >= st.window_len() {
                // f τ = 2 is an integer: every full window holds whole periods, Σ cos 2θ over it is 0 exactly.
                worst_rr = worst_rr.max((st.running_rms() - rms).abs());
            }
        }
        assert!((st.duration() - t).abs() < 1e-12);
        // |Σ_{k<N} cos(kα)| ≤ |sin(Nα/2)/sin(α/2)| (Dirichlet kernel; 0 for whole periods, ≤ 1/|sin(α/2)| always),
        // α = 4πfh, so |a_w² − A²/2| ≤ A²/(2N) · D(α), plus rounding.
        let dk = |al: f64| ((n as f64 * al / 2.0).sin() / (al / 2.0).sin()).abs();
        let tol_aw2 = amp * amp / (2.0 * n as f64) * dk(2.0 * TAU * f * h) + 1e-12;
        assert!((st.aw().powi(2) - rms * rms).abs() <= tol_aw2, "N {n}: aw {}", st.aw());
        // sin⁴ = 3/8 − ½ cos 2θ + ⅛ cos 4θ.
        let tol_v4 = amp.powi(4) * h * (0.5 * dk(2.0 * TAU * f * h) + 0.125 * dk(4.0 * TAU * f * h)) + 1e-12;
        let vdv4 = amp.powi(4) * 3.0 * t / 8.0;
        assert!((st.vdv().powi(4) - vdv4).abs() <= tol_v4);
        // Within 0.1 % where the bound allows it (whole periods or long records; not for T = 10.334 s).
        if tol_v4 / vdv4 < 4e-3 {
            assert!((st.vdv() / (amp * (3.0 * t / 8.0).powf(0.25)) - 1.0).abs() < 1e-3, "N {n}: vdv {}", st.vdv());
        }
        // Crest: sampled peak within A (1 − (πfh)²/2) … A, a_w within its bound above.
        let rel_aw = tol_aw2 / (2.0 * rms * rms);
        let tol_crest = SQRT_2 * (rel_aw + 0.5 * (PI * f * h).powi(2)) * 1.01 + 1e-12;
        assert!((st.crest_factor() - SQRT_2).abs() <= tol_crest, "N {n}: crest {}", st.crest_factor());
        println!("N {n}: derived tolerances aw² {tol_aw2:.1e}, VDV⁴ {tol_v4:.1e}, crest {tol_crest:.1e}");
        if tol_crest < 1e-3 {
            assert!((st.crest_factor() - SQRT_2).abs() < 1e-3, "crest {}", st.crest_factor());
        }
        assert!(worst_rr < 1e-10, "running RMS off by {worst_rr}");
        assert!((st.mtvv() - rms).abs() < 1e-10, "mtvv {}", st.mtvv());
        assert!(!st.advisories().crest_factor_above_9);
        assert!(!st.advisories().mtvv_ratio_above_1_5);
        assert!(!st.advisories().vdv_ratio_above_1_75);
    }
    // Filling phase: the partial integral is divided by τ, so half a second of the sine gives √(½)·A/√2.
    let st = sine_stats(amp, f, h, 500);
    assert!((st.running_rms() - amp / SQRT_2 * 0.5f64.sqrt()).abs() < 1e-12);
}

#[test]
fn advisories_for_rare_spikes() {
    // 2 Hz sine of amplitude 1 with a single 30 m/s² sample every 100 s, 300 s at 1 kHz:
    // a_w = √(0.5 + 3·900/3e5) = 0.713, crest 42; MTVV = √(0.5 + 900/1000) = 1.18 (ratio 1.66);
    // VDV⁴ = 0.375·300 + 3·30⁴·1e-3, ratio 2.39.
    let h = 1e-3;
    let mut st = RunningStatistics::new(h);
    for k in 0..300_000usize {
        let base = (TAU * 2.0 * k as f64 * h).sin();
        st.push(if k % 100_000 == 50_000 { 30.0 } else { base });
    }
    let a = st.advisories();
    println!(
        "spikes: aw {:.4}, crest {:.2}, MTVV/aw {:.3}, VDV/(aw T^1/4) {:.3}",
        st.aw(),
        st.crest_factor(),
        st.mtvv() / st.aw(),
        st.vdv() / (st.aw() * st.duration().powf(0.25))
    );
    assert!(a.crest_factor_above_9 && a.mtvv_ratio_above_1_5 && a.vdv_ratio_above_1_75, "{a:?}");
    assert!((st.mtvv() - (0.5f64 + 0.9).sqrt()).abs() < 2e-3);
}

#[test]
fn running_sums_do_not_drift() {
    // Levels changing by up to 6 decades in blocks not aligned with the ring; the last 5000 samples at 1e-3.
    let n: usize = if cfg!(debug_assertions) { 1_000_000 } else { 10_000_000 };
    let h = 1e-3;
    let levels = [1e3, 1e-3, 1.0, 1e-2, 1e2];
    let sample = |k: usize| -> f64 {
        let l = if k + 5000 >= n { 1e-3 } else { levels[(k / 1234) % levels.len()] };
        l * (TAU * 7.0 * k as f64 * h + 0.3).sin()
    };
    let mut st = RunningStatistics::new(h);
    let (mut block, mut total) = (0.0f64, 0.0f64);
    let mut worst = 0.0f64;
    for k in 0..n {
        let a = sample(k);
        st.push(a);
        block += a * a;
        if k % 1000 == 999 {
            total += block;
            block = 0.0;
        }
        if k % 99_991 == 12_345 && k >= 1000 {
            let brute: f64 = (k + 1 - 1000..=k).map(|j| sample(j).powi(2)).sum::<f64>();
            let exact = (brute / 1000.0).sqrt();
            worst = worst.max((st.running_rms() / exact - 1.0).abs());
        }
    }
    total += block;
    // 7 Hz over a 1 s window: whole periods, so the running RMS is exactly 1e-3/√2.
    let end = st.running_rms() / (1e-3 / SQRT_2) - 1.0;
    println!("{n} samples: running RMS at checkpoints worst rel. error {worst:.1e}, at the end {end:.1e}");
    assert!(worst < 1e-10);
    assert!(end.abs() < 1e-9, "{end}");
    assert!((st.aw() / (total / n as f64).sqrt() - 1.0).abs() < 1e-10);
    assert!(st.mtvv() > 1e3 / SQRT_2 * 0.99);
}

#[test]
fn statistics_serialize_round_trip() {
    let st = sine_stats(1.0, 3.0, 1e-3, 1234);
    let bytes = postcard::to_allocvec(&st).unwrap();
    let back: RunningStatistics = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, st);
}

// ---------------------------------------------------------------------------------------------------------------
// Combined value and comfort scale

#[test]
fn overall_value() {
    assert!((overall(0.3, 0.5) - (0.09f64 + 0.04).sqrt()).abs() < 1e-15);
    assert_eq!(PITCH_K, 0.4);
    assert!((combined(&[(1.0, 0.3), (1.0, 0.4)]) - 0.5).abs() < 1e-15);
}

#[test]
fn comfort_reaction_thresholds() {
    let expect = [0.315, (0.5f64 * 0.63).sqrt(), 0.8f64.sqrt(), (1.25f64 * 1.6).sqrt(), 5f64.sqrt()];
    for (t, e) in COMFORT_THRESHOLDS.iter().zip(expect) {
        assert!((t - e).abs() < 1e-15, "{t} vs {e}");
    }
    for (i, &t) in COMFORT_THRESHOLDS.iter().enumerate() {
        let below = ComfortReaction::from_aw(t * (1.0 - 1e-12)).value();
        let at = ComfortReaction::from_aw(t).value();
        let above = ComfortReaction::from_aw(t * (1.0 + 1e-12)).value();
        assert_eq!((below, at, above), (i as i32 + 1, i as i32 + 2, i as i32 + 2), "threshold {t}");
    }
    assert_eq!(ComfortReaction::from_aw(0.0), ComfortReaction::NotUncomfortable);
    assert_eq!(ComfortReaction::from_aw(100.0), ComfortReaction::ExtremelyUncomfortable);
    assert_eq!(ComfortReaction::from_aw(0.6), ComfortReaction::FairlyUncomfortable);
    assert_eq!(ComfortReaction::from_aw(f64::NAN), ComfortReaction::NotUncomfortable);
}

// ---------------------------------------------------------------------------------------------------------------
// PSD route

#[test]
fn gbt4970_weight_pieces() {
    let eps = 1e-9;
    for f in [2.0, 4.0, 12.5] {
        let (l, r) = (gbt4970_weight(f - eps), gbt4970_weight(f + eps));
        assert!((l - r).abs() < 1e-8, "jump at {f}: {l} {r}");
        assert!((gbt4970_weight(f) - l).abs() < 1e-8);
    }
    assert_eq!(gbt4970_weight(1.0), 0.5);
    assert_eq!(gbt4970_weight(3.0), 0.75);
    assert_eq!(gbt4970_weight(8.0), 1.0);
    assert_eq!(gbt4970_weight(25.0), 0.5);
    assert_eq!(gbt4970_weight(80.0), 12.5 / 80.0);
    assert_eq!(gbt4970_weight(0.49), 0.0);
    assert_eq!(gbt4970_weight(80.1), 0.0);
}

#[test]
fn psd_route_multisine_matches_time_domain() {
    // Sines on Welch lines (fs/M spacing); weighted in the time domain with the exact analog steady state
    // (amplitude |Wk|, phase arg Wk), weighted in the frequency domain by the adapter |f| Wk.gain(f).
    let (fs, m) = (1000.0, 4096usize);
    let df = fs / m as f64;
    let comps: Vec<(f64, f64, f64)> = [0.8, 1.6, 3.15, 5.0, 8.0, 12.5, 20.0, 31.5, 50.0]
        .iter()
        .enumerate()
        .map(|(i, &f)| ((f / df).round() * df, 1.0 / (1.0 + i as f64), 0.7 * i as f64))
        .collect();
    let n = 120_000;
    let h = 1.0 / fs;
    let mut u = Vec::with_capacity(n);
    let mut st = RunningStatistics::new(h);
    let wk = Weighting::Wk;
    let hs: Vec<Complex<f64>> = comps.iter().map(|c| wk.response(c.0)).collect();
    for k in 0..n {
        let t = k as f64 * h;
        let (mut a, mut y) = (0.0, 0.0);
        for ((f, amp, ph), hf) in comps.iter().zip(&hs) {
            a += amp * (TAU * f * t + ph).sin();
            y += amp * hf.norm() * (TAU * f * t + ph + hf.arg()).sin();
        }
        u.push(a);
        st.push(y);
    }
    let (freqs, psd) = welch(&u, fs, m);
    let aw_psd = aw_from_psd(&freqs, &psd, |f| Weighting::Wk.gain(f));
    let rel = aw_psd / st.aw() - 1.0;
    println!("multisine: a_w PSD route {aw_psd:.5}, time domain {:.5} ({:+.3} %)", st.aw(), 100.0 * rel);
    assert!(rel.abs() < 0.02);
    // Unweighted: Parseval of the Welch estimate.
    let rms: f64 = (u.iter().map(|a| a * a).sum::<f64>() / n as f64).sqrt();
    assert!((aw_from_psd(&freqs, &psd, |_| 1.0) / rms - 1.0).abs() < 0.01);
}

struct Normal(ChaCha8Rng, Option<f64>);
impl Normal {
    fn next(&mut self) -> f64 {
        if let Some(z) = self.1.take() {
            return z;
        }
        let u1 = (self.0.next_u64() >> 11) as f64 * 2f64.powi(-53);
        let u2 = (self.0.next_u64() >> 11) as f64 * 2f64.powi(-53);
        let r = (-2.0 * (1.0 - u1).ln()).sqrt();
        self.1 = Some(r * (TAU * u2).sin());
        r * (TAU * u2).cos()
    }
}

/// Simpson-like trapezoid on a log grid of ∫ g(f) df.
fn integrate(lo: f64, hi: f64, n: usize, g: impl Fn(f64) -> f64) -> f64 {
    let fs = log_grid(lo, hi, n);
    fs.windows(2).map(|w| 0.5 * (g(w[0]) + g(w[1])) * (w[1] - w[0])).sum()
}

#[test]
fn psd_route_white_noise_through_wk() {
    // Continuous white noise of one-sided PSD G0 through Wk, sampled exactly: x(k+1) = Φ x(k) + w(k),
    // w ~ N(0, Qd), Qd by Van Loan; y = cᵀx (d = 0). Then E[y²] = G0 ∫ |Wk|² df.
    let g0 = 0.04; // (m/s²)²/Hz
    let h = 1e-3;
    let wk = Weighting::Wk;
    let ss = wk.state_space();
    assert_eq!(ss.d, 0.0);
    let n = ss.order();
    let q = g0 / 2.0; // two-sided intensity
    let mut vl = DMatrix::zeros(2 * n, 2 * n);
    let bbt = &ss.b * ss.b.transpose() * q;
    for i in 0..n {
        for j in 0..n {
            vl[(i, j)] = -ss.a[(i, j)] * h;
            vl[(i, n + j)] = bbt[(i, j)] * h;
            vl[(n + i, n + j)] = ss.a[(j, i)] * h;
        }
    }
    let e = vl.exp();
    let phi = e.view((n, n), (n, n)).transpose();
    let qd = &phi * e.view((0, n), (n, n));
    let qd = (&qd + qd.transpose()) * 0.5;
    let eig = SymmetricEigen::new(qd);
    let l = &eig.eigenvectors * DMatrix::from_diagonal(&eig.eigenvalues.map(|v| v.max(0.0).sqrt()));
    let (phi_f, l_f) = (flat(&phi.into_owned()), flat(&l));

    let t_rec = 400.0;
    let nsamp = (t_rec / h) as usize;
    let mut rng = Normal(ChaCha8Rng::seed_from_u64(2631), None);
    let mut x = vec![0.0; n];
    let (mut y1, mut z, mut lz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    // Start in the stationary distribution's neighbourhood: 30 s of settling is discarded.
    let nset = (30.0 / h) as usize;
    let mut ys = Vec::with_capacity(nsamp);
    let mut st = RunningStatistics::new(h);
    for k in 0..nset + nsamp {
        matvec(&phi_f, &x, &mut y1);
        for zi in z.iter_mut() {
            *zi = rng.next();
        }
        matvec(&l_f, &z, &mut lz);
        for i in 0..n {
            x[i] = y1[i] + lz[i];
        }
        if k >= nset {
            let y: f64 = ss.c.iter().zip(&x).map(|(a, b)| a * b).sum();
            ys.push(y);
            st.push(y);
        }
    }
    let int_h2 = integrate(1e-4, 1e5, 200_000, |f| wk.gain(f).powi(2));
    let int_h4 = integrate(1e-4, 1e5, 200_000, |f| wk.gain(f).powi(4));
    let var = g0 * int_h2;
    // Var(σ̂²) ≈ (1/T) ∫₀^∞ G_y² df for a Gaussian record of length T.
    let rel_sd = (g0 * g0 * int_h4 / t_rec).sqrt() / var;
    let rel = st.aw().powi(2) / var - 1.0;
    println!(
        "white noise through Wk: a_w² {:.6} vs G0∫|Wk|² {:.6} ({:+.3} %, 1σ scatter {:.3} %)",
        st.aw().powi(2),
        var,
        100.0 * rel,
        100.0 * rel_sd
    );
    assert!(rel.abs() < 4.0 * rel_sd, "{rel} vs σ {rel_sd}");

    // Welch PSD of the weighted random record, integrated, vs its time-domain a_w.
    let (freqs, psd) = welch(&ys, 1.0 / h, 8192);
    let aw_psd = aw_from_psd(&freqs, &psd, |_| 1.0);
    let r2 = aw_psd / st.aw() - 1.0;
    println!(
        "white noise through Wk: a_w from Welch PSD {aw_psd:.5} vs time domain {:.5} ({:+.3} %)",
        st.aw(),
        100.0 * r2
    );
    assert!(r2.abs() < 0.02);
    // And the Welch PSD of the weighted record against G0 |Wk|² in the 4–8 Hz band (band mean, loose).
    let band: Vec<(f64, f64)> =
        freqs.iter().zip(&psd).filter(|(f, _)| **f >= 4.0 && **f < 8.0).map(|(f, p)| (*f, *p)).collect();
    let ratio = band.iter().map(|(f, p)| p / (g0 * wk.gain(*f).powi(2))).sum::<f64>() / band.len() as f64;
    assert!((ratio - 1.0).abs() < 0.1, "{ratio}");
}
