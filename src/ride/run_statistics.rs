//! Run statistics of the outputs a study scores: the RMS, least and greatest value of each over the comfort window,
//! one sample per internal grid point, so that a run stepped in one communication step reports what a run read at
//! every grid point would.
use serde::{Deserialize, Serialize};

use super::signal::Signal;

/// The signals with run statistics, in the order of [`RunStatistics`]'s lanes.
pub const STATISTICS_SIGNALS: [Signal; 14] = [
    Signal::SeatAcceleration,
    Signal::BodyHeaveAcceleration,
    Signal::PitchAcceleration,
    Signal::EngineAcceleration,
    Signal::FrontAxleAcceleration,
    Signal::RearAxleAcceleration,
    Signal::FrontTravel,
    Signal::RearTravel,
    Signal::FrontTireLoad,
    Signal::RearTireLoad,
    Signal::FrontDamperForce,
    Signal::RearDamperForce,
    Signal::FrontStopForce,
    Signal::RearStopForce,
];

/// Number of signals with run statistics.
pub const N_STATISTICS: usize = STATISTICS_SIGNALS.len();

/// Running RMS, minimum and maximum of [`STATISTICS_SIGNALS`]: per signal a Neumaier (two-sum) compensated Σy², so
/// the RMS is exact to rounding over any number of samples, and the extremes. Lanes side by side, so that a sample
/// of all the signals is a few vector operations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunStatistics {
    count: u64,
    sum2: [f64; N_STATISTICS],
    comp: [f64; N_STATISTICS],
    min: [f64; N_STATISTICS],
    max: [f64; N_STATISTICS],
}

impl Default for RunStatistics {
    fn default() -> Self {
        Self {
            count: 0,
            sum2: [0.0; N_STATISTICS],
            comp: [0.0; N_STATISTICS],
            min: [f64::INFINITY; N_STATISTICS],
            max: [f64::NEG_INFINITY; N_STATISTICS],
        }
    }
}

/// [`RunStatistics::push`]'s sums and extremes for the lanes `at …`, from the sample's part `y`: lane by lane in whole
/// arrays, so that each line is a few vector operations where the caller is compiled for them.
#[inline(always)]
fn push_lanes_at<const K: usize>(
    sum2: &mut [f64; N_STATISTICS],
    comp: &mut [f64; N_STATISTICS],
    min: &mut [f64; N_STATISTICS],
    max: &mut [f64; N_STATISTICS],
    at: usize,
    y: &[f64; K],
) {
    for (k, &yk) in y.iter().enumerate() {
        let i = at + k;
        let (s, x) = (sum2[i], yk * yk);
        // Knuth's two-sum: the rounding error of s + x, exactly, without a branch.
        let t = s + x;
        let x_part = t - s;
        comp[i] += (s - (t - x_part)) + (x - x_part);
        sum2[i] = t;
        min[i] = if yk < min[i] { yk } else { min[i] };
        max[i] = if yk > max[i] { yk } else { max[i] };
    }
}

/// One figure of a signal's run statistics.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    Rms,
    Min,
    Max,
}

impl RunStatistics {
    /// Take one sample of every signal, in [`STATISTICS_SIGNALS`] order.
    #[inline]
    pub fn push(&mut self, y: &[f64; N_STATISTICS]) {
        push_lanes_at(&mut self.sum2, &mut self.comp, &mut self.min, &mut self.max, 0, y);
        self.count += 1;
    }

    /// [`RunStatistics::push`] of the sample `first` followed by `second`, compiled into its caller: for a caller
    /// compiled for wider vector registers that has the two parts in them.
    #[inline(always)]
    pub fn push_parts<const A: usize, const B: usize>(&mut self, first: &[f64; A], second: &[f64; B]) {
        const { assert!(A + B == N_STATISTICS, "the parts make one sample") };
        let (sum2, comp) = (&mut self.sum2, &mut self.comp);
        let (min, max) = (&mut self.min, &mut self.max);
        push_lanes_at(sum2, comp, min, max, 0, first);
        push_lanes_at(sum2, comp, min, max, A, second);
        self.count += 1;
    }

    /// Samples taken.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// `figure` of signal `i` (of [`STATISTICS_SIGNALS`]); 0 before the first sample.
    pub fn figure(&self, i: usize, figure: Figure) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        match figure {
            Figure::Rms => ((self.sum2[i] + self.comp[i]).max(0.0) / self.count as f64).sqrt(),
            Figure::Min => self.min[i],
            Figure::Max => self.max[i],
        }
    }

    /// Whether every figure is a number (a deserialized state could hold anything).
    pub fn is_valid(&self) -> bool {
        let finite = self.sum2.iter().chain(&self.comp).all(|v| v.is_finite());
        let extremes = self.min.iter().zip(&self.max).all(|(lo, hi)| {
            if self.count == 0 {
                *lo == f64::INFINITY && *hi == f64::NEG_INFINITY
            } else {
                lo.is_finite() && hi.is_finite() && lo <= hi
            }
        });
        finite && extremes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The compensated RMS of a series whose plain sum loses the small terms: 1e8 and 10⁶ ones, RMS² exactly
    /// (1e16 + 10⁶)/(10⁶ + 1); the extremes exactly.
    #[test]
    fn rms_keeps_small_terms_and_extremes_are_exact() {
        let mut stats = RunStatistics::default();
        let mut y = [0.0; N_STATISTICS];
        y[3] = 1e8;
        y[5] = -2.5;
        stats.push(&y);
        for k in 0..1_000_000 {
            y[3] = 1.0;
            y[5] = if k == 500 { 7.25 } else { -1.0 };
            stats.push(&y);
        }
        let n: f64 = 1_000_001.0;
        let expected = ((1e16 + 1e6) / n).sqrt();
        let rms = stats.figure(3, Figure::Rms);
        assert!((rms - expected).abs() <= 2.0 * f64::EPSILON * expected, "{rms} against {expected}");
        assert_eq!((stats.figure(5, Figure::Min), stats.figure(5, Figure::Max)), (-2.5, 7.25));
        assert_eq!(
            (stats.figure(0, Figure::Min), stats.figure(0, Figure::Max), stats.figure(0, Figure::Rms)),
            (0.0, 0.0, 0.0)
        );
        assert!(stats.is_valid());
    }

    /// A sample pushed in two parts (as the step does, six lanes and eight) leaves every sum and extreme with the
    /// bits of the same sample pushed whole, for samples of every sign and size.
    #[test]
    fn a_sample_in_two_parts_is_the_sample_whole() {
        let (mut whole, mut parts) = (RunStatistics::default(), RunStatistics::default());
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..10_000 {
            let y: [f64; N_STATISTICS] = std::array::from_fn(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((seed % 13) as i32 - 6)
            });
            whole.push(&y);
            let (first, second) = y.split_at(6);
            parts.push_parts::<6, 8>(first.try_into().unwrap(), second.try_into().unwrap());
        }
        let bits = |s: &RunStatistics| {
            [s.sum2, s.comp, s.min, s.max].iter().flatten().map(|v| v.to_bits()).collect::<Vec<_>>()
        };
        assert_eq!((whole.count, bits(&whole)), (parts.count, bits(&parts)));
    }

    #[test]
    fn no_sample_reads_zero() {
        let stats = RunStatistics::default();
        assert!(stats.is_valid());
        for f in [Figure::Rms, Figure::Min, Figure::Max] {
            assert_eq!(stats.figure(0, f), 0.0);
        }
    }
}
