//! Figures of a frequency-weighted record (ISO 2631-1:1997 §6): a_w, running RMS, MTVV, VDV, crest factor.
use serde::{Deserialize, Serialize};

/// Integration time of the running RMS, τ = 1 s (ISO 2631-1 eq. 2, linear integration).
pub const DEFAULT_TAU: f64 = 1.0;

/// Neumaier (improved Kahan) compensated sum: error bounded by ~2ε Σ|xᵢ| + ε|S| for any number of terms, in O(1)
/// per term, so sums of 10⁸ and more samples neither drift nor lose small terms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Compensated {
    sum: f64,
    comp: f64,
}

impl Compensated {
    /// Knuth's branch-free two-sum: the rounding error of `sum + x`, exactly, as Neumaier's ordered form gives it
    /// (so the same bits) without a branch that the sign and size of each sample make unpredictable.
    #[inline]
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        let x_part = t - self.sum;
        self.comp += (self.sum - (t - x_part)) + (x - x_part);
        self.sum = t;
    }
    #[inline]
    fn value(&self) -> f64 {
        self.sum + self.comp
    }
}

/// a_w alone of a weighted signal: the count and the compensated Σa², which [`RunningStatistics`] keeps beside its
/// window, fourth powers and peak (the pitch's comfort figure is its a_w, so it pays for that only).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WeightedRms {
    count: u64,
    sum2: Compensated,
}

impl WeightedRms {
    /// Push the next sample `a`.
    #[inline]
    pub fn push(&mut self, a: f64) {
        self.count += 1;
        self.sum2.add(a * a);
    }

    /// Number of samples pushed.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// RMS of all pushed samples (0 before the first); [`RunningStatistics::aw`] is this.
    pub fn aw(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.sum2.value().max(0.0) / self.count as f64).sqrt()
        }
    }
}

/// The standard's criteria for the additional evaluation methods (ISO 2631-1 §6.2, §6.3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Advisories {
    /// Crest factor (peak / a_w) > 9: the basic method may underestimate.
    pub crest_factor_above_9: bool,
    /// MTVV / a_w > 1.5.
    pub mtvv_ratio_above_1_5: bool,
    /// VDV / (a_w T^¼) > 1.75.
    pub vdv_ratio_above_1_75: bool,
}

/// Running figures of a weighted signal sampled at a fixed step `h` (s); the caller pushes the samples it wants
/// evaluated (e.g. from `comfort.startTime` on), in m/s² (or rad/s² for rotations).
///
/// * a_w: RMS of all pushed samples, `√(Σa²/N)` (= `√(∫a² dt / T)` with `T = N h`).
/// * Running RMS (ISO 2631-1 eq. 2, **linear** integration): `√(h Σ a² / (n h))` over the last
///   `n = ⌈τ/h⌉` samples (so over exactly τ when τ/h is an integer, which is the intended use; a ratio within
///   1e-9 of an integer is taken as that integer). Before n samples have been pushed, the sum of what is there is
///   still divided by `n h` (the integral over the first τ with the signal zero before the start), so the value
///   rises from 0 and is continuous when the window fills.
/// * MTVV: maximum of the running RMS over all samples pushed so far (including the filling phase).
/// * VDV: `(Σ a⁴ h)^¼` (m/s^1.75). Crest factor: `max |a| / a_w`.
///
/// Numerics: every sum (Σa², Σa⁴, the window sum) is a Neumaier compensated sum. The window sum adds the new and
/// subtracts the leaving squared sample in compensated form, and is recomputed exactly from the ring (compensated)
/// once per revolution of the ring, so its error never accumulates beyond one window, even after 10⁸ samples or a
/// drop of many decades in level; cost O(1) per sample on average (two passes' worth of additions). Memory: the
/// ring of n squared samples plus a few scalars.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunningStatistics {
    h: f64,
    tau: f64,
    ring: Vec<f64>,
    /// Next slot of the ring to write.
    pos: usize,
    /// The count and the compensated Σa², a_w's sums (the pitch keeps these alone).
    rms: WeightedRms,
    window: Compensated,
    sum4: Compensated,
    peak: f64,
    /// Largest window sum so far (MTVV = its running RMS).
    max_window: f64,
}

impl RunningStatistics {
    /// Statistics for samples at step `h` (s), running RMS over τ = [`DEFAULT_TAU`] = 1 s.
    /// Panics unless `h` is finite and positive.
    pub fn new(h: f64) -> Self {
        Self::with_tau(h, DEFAULT_TAU)
    }

    /// Statistics for samples at step `h` (s), running RMS over `tau` (s). Panics unless both are finite and
    /// positive (the caller validates parameters; the ring holds `⌈tau/h⌉` values).
    pub fn with_tau(h: f64, tau: f64) -> Self {
        assert!(h.is_finite() && h > 0.0, "sample step must be finite and positive, got {h}");
        assert!(tau.is_finite() && tau > 0.0, "running RMS time must be finite and positive, got {tau}");
        let r = tau / h;
        let n = if (r - r.round()).abs() <= 1e-9 * r { r.round() } else { r.ceil() };
        let n = (n as usize).max(1);
        RunningStatistics {
            h,
            tau,
            ring: vec![0.0; n],
            pos: 0,
            rms: WeightedRms::default(),
            window: Compensated::default(),
            sum4: Compensated::default(),
            peak: 0.0,
            max_window: 0.0,
        }
    }

    /// Push the next sample `a`.
    pub fn push(&mut self, a: f64) {
        let a2 = a * a;
        let old = self.ring[self.pos];
        self.ring[self.pos] = a2;
        self.pos += 1;
        if self.pos == self.ring.len() {
            self.pos = 0;
            // Exact recomputation once per revolution.
            let mut w = Compensated::default();
            for &v in &self.ring {
                w.add(v);
            }
            self.window = w;
        } else {
            self.window.add(a2);
            self.window.add(-old);
        }
        self.rms.push(a);
        self.sum4.add(a2 * a2);
        self.peak = self.peak.max(a.abs());
        self.max_window = self.max_window.max(self.window.value());
    }

    /// Sample step h (s).
    pub fn step(&self) -> f64 {
        self.h
    }

    /// Running RMS integration time τ (s).
    pub fn tau(&self) -> f64 {
        self.tau
    }

    /// Samples in the running-RMS window, `n = ⌈τ/h⌉`.
    pub fn window_len(&self) -> usize {
        self.ring.len()
    }

    /// Number of samples pushed.
    pub fn count(&self) -> u64 {
        self.rms.count()
    }

    /// Duration `T = N h` of the pushed record (s).
    pub fn duration(&self) -> f64 {
        self.count() as f64 * self.h
    }

    /// a_w: RMS of all pushed samples (0 before the first).
    pub fn aw(&self) -> f64 {
        self.rms.aw()
    }

    /// Running RMS at the last sample, linear integration over τ (see the type's docs for the filling phase).
    pub fn running_rms(&self) -> f64 {
        (self.window.value().max(0.0) / self.ring.len() as f64).sqrt()
    }

    /// MTVV: maximum running RMS so far.
    pub fn mtvv(&self) -> f64 {
        (self.max_window.max(0.0) / self.ring.len() as f64).sqrt()
    }

    /// VDV = (Σ a⁴ h)^¼ (m/s^1.75).
    pub fn vdv(&self) -> f64 {
        (self.sum4.value().max(0.0) * self.h).powf(0.25)
    }

    /// Peak |a| so far.
    pub fn peak(&self) -> f64 {
        self.peak
    }

    /// Crest factor = peak |a| / a_w (0 while a_w = 0).
    pub fn crest_factor(&self) -> f64 {
        let aw = self.aw();
        if aw > 0.0 {
            self.peak / aw
        } else {
            0.0
        }
    }

    /// The standard's criteria for the additional methods (all false while a_w = 0).
    pub fn advisories(&self) -> Advisories {
        let aw = self.aw();
        if aw <= 0.0 {
            return Advisories::default();
        }
        Advisories {
            crest_factor_above_9: self.crest_factor() > 9.0,
            mtvv_ratio_above_1_5: self.mtvv() / aw > 1.5,
            vdv_ratio_above_1_75: self.vdv() / (aw * self.duration().powf(0.25)) > 1.75,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Compensated, RunningStatistics, WeightedRms};

    /// Reproducible values in [−0.5, 0.5) from `seed` (xorshift64).
    fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    }

    /// The pitch's a_w alone has the bits of the full statistics' a_w after every sample, for samples of every size
    /// and sign, zeros included (it replaced them for the pitch).
    #[test]
    fn weighted_rms_has_the_bits_of_the_full_statistics() {
        let (mut full, mut alone) = (RunningStatistics::new(1e-3), WeightedRms::default());
        assert_eq!(alone.aw().to_bits(), full.aw().to_bits());
        let mut next = uniform(0x2545f4914f6cdd1d);
        for i in 0..200_000 {
            let m = next();
            let a = if i % 97 == 0 { 0.0 } else { m * 10f64.powi((i % 23) - 11) };
            full.push(a);
            alone.push(a);
            assert_eq!(alone.count(), full.count());
            assert_eq!(alone.aw().to_bits(), full.aw().to_bits(), "sample {i}");
        }
    }

    /// The branch-free two-sum keeps the same error term, bit for bit, as Neumaier's ordered form it replaced,
    /// over samples of every size and sign (each form's error term is the exact rounding error of the sum).
    #[test]
    fn two_sum_equals_neumaier() {
        let mut neumaier = (0.0f64, 0.0f64);
        let mut two_sum = Compensated::default();
        let mut next = uniform(0x9e3779b97f4a7c15);
        for i in 0..1_000_000 {
            let m = next();
            let x = m * 10f64.powi((i % 31) - 15);
            let t = neumaier.0 + x;
            neumaier.1 += if neumaier.0.abs() >= x.abs() { (neumaier.0 - t) + x } else { (x - t) + neumaier.0 };
            neumaier.0 = t;
            two_sum.add(x);
            assert_eq!((two_sum.sum.to_bits(), two_sum.comp.to_bits()), (neumaier.0.to_bits(), neumaier.1.to_bits()));
        }
    }
}
