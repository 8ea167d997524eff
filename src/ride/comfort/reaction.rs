//! Combined value a_v and the comfort scale (ISO 2631-1:1997 Annex C).

/// Comfort multiplying factor for pitch (ry) on the seat: 0.4 m/rad (ISO 2631-1 §8.2.3).
pub const PITCH_K: f64 = 0.4;

/// Combined (vibration total) value `a_v = √(Σ (kᵢ a_wᵢ)²)` of `(k, a_w)` pairs; k dimensionless for
/// translations (1 for the seat), in m/rad for rotations.
pub fn combined(terms: &[(f64, f64)]) -> f64 {
    terms.iter().map(|&(k, aw)| (k * aw) * (k * aw)).sum::<f64>().sqrt()
}

/// Seat comfort value `√(a_wz² + (0.4 m/rad · a_w,pitch)²)`, m/s²: seat vertical a_w (Wk, m/s², k = 1) and pitch
/// a_w (We, rad/s², k = [`PITCH_K`]).
pub fn overall(seat_aw_z: f64, pitch_aw: f64) -> f64 {
    combined(&[(1.0, seat_aw_z), (PITCH_K, pitch_aw)])
}

/// Lower bounds (m/s²) of [`ComfortReaction`] 2 … 6, ascending:
/// `[0.315, √(0.5·0.63), √(0.8·1), √(1.25·1.6) = √2, √(2·2.5)]` = `[0.315, 0.5612, 0.8944, 1.4142, 2.2361]`.
pub const COMFORT_THRESHOLDS: [f64; 5] =
    [0.315, 0.561_248_608_016_091_2, 0.894_427_190_999_915_9, std::f64::consts::SQRT_2, 2.236_067_977_499_79];

/// Likely reaction to the overall vibration total value in public transport (ISO 2631-1 Annex C.2.3).
///
/// The standard's bands overlap: < 0.315 not uncomfortable; 0.315–0.63 a little; 0.5–1 fairly; 0.8–1.6
/// uncomfortable; 1.25–2.5 very; > 2 extremely uncomfortable (m/s²). Here each overlap is resolved at its geometric
/// mean (the midpoint on the standard's logarithmic scale): a value at or above a threshold of
/// [`COMFORT_THRESHOLDS`] belongs to the higher band. Integer values 1 … 6 for the FMU.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(i32)]
pub enum ComfortReaction {
    NotUncomfortable = 1,
    ALittleUncomfortable = 2,
    FairlyUncomfortable = 3,
    Uncomfortable = 4,
    VeryUncomfortable = 5,
    ExtremelyUncomfortable = 6,
}

impl ComfortReaction {
    /// The band of `a` (m/s²): `a < 0.315` → NotUncomfortable, `[0.315, 0.561)` → ALittleUncomfortable,
    /// `[0.561, 0.894)` → FairlyUncomfortable, `[0.894, 1.414)` → Uncomfortable, `[1.414, 2.236)` →
    /// VeryUncomfortable, `≥ 2.236` → ExtremelyUncomfortable. NaN (and negative values) → NotUncomfortable.
    pub fn from_aw(a: f64) -> ComfortReaction {
        use ComfortReaction::*;
        const BANDS: [ComfortReaction; 5] =
            [ALittleUncomfortable, FairlyUncomfortable, Uncomfortable, VeryUncomfortable, ExtremelyUncomfortable];
        let mut r = NotUncomfortable;
        for (t, band) in COMFORT_THRESHOLDS.iter().zip(BANDS) {
            if a >= *t {
                r = band;
            }
        }
        r
    }

    /// The integer 1 … 6.
    pub fn value(self) -> i32 {
        self as i32
    }

    /// Label as in the standard, e.g. `"a little uncomfortable"`.
    pub fn label(self) -> &'static str {
        match self {
            ComfortReaction::NotUncomfortable => "not uncomfortable",
            ComfortReaction::ALittleUncomfortable => "a little uncomfortable",
            ComfortReaction::FairlyUncomfortable => "fairly uncomfortable",
            ComfortReaction::Uncomfortable => "uncomfortable",
            ComfortReaction::VeryUncomfortable => "very uncomfortable",
            ComfortReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}
