//! ISO 2631-1:1997 frequency weightings (docs/model/comfort.md; the standard's Table 3 parameters) as cascades of analog
//! second-order sections, and their minimal, well-scaled state-space realisation.
use std::f64::consts::{SQRT_2, TAU};

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// A second-order section in `s`: `(b[2] s² + b[1] s + b[0]) / (a[2] s² + a[1] s + a[0])` (coefficients in SI
/// units: s in rad/s, so `b[k]`, `a[k]` carry (rad/s)^−k relative to the constant term).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Biquad {
    /// Numerator `[b0, b1, b2]` (ascending powers of s).
    pub b: [f64; 3],
    /// Denominator `[a0, a1, a2]` (ascending powers of s).
    pub a: [f64; 3],
}

impl Biquad {
    /// The section at complex `s` (rad/s).
    pub fn eval(&self, s: Complex<f64>) -> Complex<f64> {
        let [b0, b1, b2] = self.b;
        let [a0, a1, a2] = self.a;
        (s * (s * b2 + b1) + b0) / (s * (s * a2 + a1) + a0)
    }

    /// The section at `s = j2πf`, `f` in Hz.
    pub fn response(&self, f: f64) -> Complex<f64> {
        self.eval(Complex::new(0.0, TAU * f))
    }

    /// Realisation in states of the signal's unit, scaled by `ω = √(a0/a2)`, `1/Q = a1/(a2 ω)`:
    /// `x1 = ω²/(s² + (ω/Q) s + ω²) · u`, `x2 = ẋ1/ω`, so `ẋ1 = ω x2`, `ẋ2 = ω (u − x1 − x2/Q)`, and
    /// `y = c1 x1 + c2 x2 + d u` with `d = b2/a2`, `c1 = (b0/a2 − d ω²)/ω²`, `c2 = (b1/a2 − d ω/Q)/ω`.
    /// Returns `(A (row-major 2×2), B, C, D)`. Panics unless `a2 ≠ 0`, `a0/a2 > 0` and `a1/a2 ≥ 0` (a stable,
    /// genuinely second-order denominator, which every ISO section has).
    fn realise(&self) -> ([[f64; 2]; 2], [f64; 2], [f64; 2], f64) {
        let [a0, a1, a2] = self.a;
        assert!(a2 != 0.0 && a0 / a2 > 0.0 && a1 / a2 >= 0.0, "section {self:?} is not a stable second-order one");
        let (b0, b1, b2) = (self.b[0] / a2, self.b[1] / a2, self.b[2] / a2);
        let w2 = a0 / a2;
        let w = w2.sqrt();
        let w_q = a1 / a2; // ω/Q
        let d = b2;
        let c1 = (b0 - d * w2) / w2;
        let c2 = (b1 - d * w_q) / w;
        ([[0.0, w], [-w, -w_q]], [0.0, w], [c1, c2], d)
    }
}

/// Acceleration–velocity transition `Ht = (1 + p/ω3)/(1 + p/(Q4 ω4) + (p/ω4)²)`, frequencies in Hz.
/// `f3 = f64::INFINITY` means no zero (Wf).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Transition {
    pub f3: f64,
    pub f4: f64,
    pub q4: f64,
}

/// Upward step `Hs = (ω5/ω6)² (1 + p/(Q5 ω5) + (p/ω5)²)/(1 + p/(Q6 ω6) + (p/ω6)²)`, frequencies in Hz
/// (gain 1 at high frequency, `(f5/f6)²` at low frequency).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    pub f5: f64,
    pub q5: f64,
    pub f6: f64,
    pub q6: f64,
}

/// Analog parameters of a weighting (ISO 2631-1 Table 3): band limiting high-pass `f1` and low-pass `f2`
/// (Butterworth, Q = 1/√2), optional transition and step. Frequencies in Hz.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WeightingParams {
    pub f1: f64,
    pub f2: f64,
    pub transition: Option<Transition>,
    pub step: Option<Step>,
}

/// The ISO 2631-1:1997 frequency weightings (Table 3), or custom parameters.
///
/// | | f1 | f2 | f3 | f4 | Q4 | f5 | Q5 | f6 | Q6 | use |
/// |---|---|---|---|---|---|---|---|---|---|---|
/// | Wk | 0.4 | 100 | 12.5 | 12.5 | 0.63 | 2.37 | 0.91 | 3.35 | 0.91 | vertical (z) |
/// | Wd | 0.4 | 100 | 2 | 2 | 0.63 | – | | | | horizontal (x, y) |
/// | We | 0.4 | 100 | 1 | 1 | 0.63 | – | | | | rotational (rx, ry, rz) |
/// | Wc | 0.4 | 100 | 8 | 8 | 0.63 | – | | | | seat back (x) |
/// | Wj | 0.4 | 100 | – | – | – | 3.75 | 0.91 | 5.32 | 0.91 | head (recumbent, x) |
/// | Wf | 0.08 | 0.63 | ∞ | 0.25 | 0.86 | 0.0625 | 0.80 | 0.1 | 0.80 | motion sickness (z) |
///
/// Wk, Wd are checked against the standard's gain table (tests/comfort.rs); Wc, Wj, Wf are the Table 3
/// parameters without a table check here. The 1997 standard's We has no upward step; its gain is that of the
/// formula (velocity-proportional above 1 Hz).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Weighting {
    Wk,
    Wd,
    We,
    Wc,
    Wj,
    Wf,
    Custom(WeightingParams),
}

const fn tr(f3: f64, f4: f64, q4: f64) -> Option<Transition> {
    Some(Transition { f3, f4, q4 })
}

impl Weighting {
    /// The standard's parameters (or the custom ones).
    pub fn params(&self) -> WeightingParams {
        let band = |transition, step| WeightingParams { f1: 0.4, f2: 100.0, transition, step };
        match *self {
            Weighting::Wk => band(tr(12.5, 12.5, 0.63), Some(Step { f5: 2.37, q5: 0.91, f6: 3.35, q6: 0.91 })),
            Weighting::Wd => band(tr(2.0, 2.0, 0.63), None),
            Weighting::We => band(tr(1.0, 1.0, 0.63), None),
            Weighting::Wc => band(tr(8.0, 8.0, 0.63), None),
            Weighting::Wj => band(None, Some(Step { f5: 3.75, q5: 0.91, f6: 5.32, q6: 0.91 })),
            Weighting::Wf => WeightingParams {
                f1: 0.08,
                f2: 0.63,
                transition: tr(f64::INFINITY, 0.25, 0.86),
                step: Some(Step { f5: 0.0625, q5: 0.80, f6: 0.1, q6: 0.80 }),
            },
            Weighting::Custom(p) => p,
        }
    }

    /// Short name: `"Wk"`, `"Wd"`, …, `"custom"`.
    pub fn name(&self) -> &'static str {
        match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::We => "We",
            Weighting::Wc => "Wc",
            Weighting::Wj => "Wj",
            Weighting::Wf => "Wf",
            Weighting::Custom(_) => "custom",
        }
    }

    /// The cascade in this order: `Hh` (high-pass), `Hl` (low-pass), `Ht` (transition, where present),
    /// `Hs` (upward step, where present). Coefficients in SI (s in rad/s), see [`Biquad`].
    pub fn sections(&self) -> Vec<Biquad> {
        let p = self.params();
        let (w1, w2) = (TAU * p.f1, TAU * p.f2);
        let mut s = vec![
            Biquad { b: [0.0, 0.0, 1.0], a: [w1 * w1, SQRT_2 * w1, 1.0] },
            Biquad { b: [w2 * w2, 0.0, 0.0], a: [w2 * w2, SQRT_2 * w2, 1.0] },
        ];
        if let Some(t) = p.transition {
            let (w3, w4) = (TAU * t.f3, TAU * t.f4);
            // ω4² (1 + s/ω3) / (s² + (ω4/Q4) s + ω4²); 1/ω3 = 0 for f3 = ∞.
            s.push(Biquad { b: [w4 * w4, w4 * w4 / w3, 0.0], a: [w4 * w4, w4 / t.q4, 1.0] });
        }
        if let Some(st) = p.step {
            let (w5, w6) = (TAU * st.f5, TAU * st.f6);
            s.push(Biquad { b: [w5 * w5, w5 / st.q5, 1.0], a: [w6 * w6, w6 / st.q6, 1.0] });
        }
        s
    }

    /// Number of states of [`Weighting::state_space`]: 2 per section (Wk 8, Wd/We/Wc/Wj 6, Wf 8).
    pub fn order(&self) -> usize {
        2 * self.sections().len()
    }

    /// Complex analog response `H(j2πf)`, product of the sections; `f` in Hz.
    pub fn response(&self, f: f64) -> Complex<f64> {
        self.sections().iter().map(|s| s.response(f)).product()
    }

    /// Analog gain `|H(j2πf)|` (dimensionless), `f` in Hz.
    pub fn gain(&self, f: f64) -> f64 {
        self.response(f).norm()
    }

    /// Minimal real realisation of the cascade (see [`FilterStateSpace`]).
    pub fn state_space(&self) -> FilterStateSpace {
        FilterStateSpace::cascade(&self.sections())
    }
}

/// `ẋ = A x + B u`, `y = cᵀ x + d u`: single input (the unweighted signal), single output (the weighted one).
///
/// Built by [`FilterStateSpace::cascade`]: each section is realised in the scaled canonical form of
/// `Biquad::realise` (states `x1` = the section's low-pass-filtered input and `x2 = ẋ1/ω`, both in the unit of
/// the signal, entries of `A`, `B` at most ~ω), and the output of section i (including its `d` term) is the input
/// of section i + 1. States are ordered section by section, 2 each. `c` is the output row stored as a column.
#[derive(Clone, Debug, PartialEq)]
pub struct FilterStateSpace {
    pub a: DMatrix<f64>,
    pub b: DVector<f64>,
    pub c: DVector<f64>,
    pub d: f64,
}

impl FilterStateSpace {
    /// Series connection of the sections (first section sees the input).
    pub fn cascade(sections: &[Biquad]) -> Self {
        let n = 2 * sections.len();
        let mut a = DMatrix::zeros(n, n);
        let mut b = DVector::zeros(n);
        let mut c = DVector::zeros(n);
        let mut d = 1.0;
        for (i, s) in sections.iter().enumerate() {
            let (sa, sb, sc, sd) = s.realise();
            let k = 2 * i;
            // Section input u_i = cᵀ x + d u (the cascade so far): A gets sb·cᵀ in rows k, k+1; B gets sb·d.
            for r in 0..2 {
                for j in 0..k {
                    a[(k + r, j)] = sb[r] * c[j];
                }
                a[(k + r, k)] = sa[r][0];
                a[(k + r, k + 1)] = sa[r][1];
                b[k + r] = sb[r] * d;
            }
            // New output y_i = sc·x_i + sd·u_i.
            for j in 0..k {
                c[j] *= sd;
            }
            c[k] = sc[0];
            c[k + 1] = sc[1];
            d *= sd;
        }
        FilterStateSpace { a, b, c, d }
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.b.len()
    }
}

/// `H(j2πf) = cᵀ (j2πf I − A)⁻¹ B + d` by a complex LU solve; `f` in Hz. NaN if the matrix is singular.
pub fn frequency_response(ss: &FilterStateSpace, f: f64) -> Complex<f64> {
    let n = ss.order();
    let jw = Complex::new(0.0, TAU * f);
    let m = DMatrix::from_fn(n, n, |i, j| {
        let v = Complex::new(-ss.a[(i, j)], 0.0);
        if i == j {
            v + jw
        } else {
            v
        }
    });
    let rhs = ss.b.map(|v| Complex::new(v, 0.0));
    match m.lu().solve(&rhs) {
        Some(x) => x.iter().zip(ss.c.iter()).map(|(xi, &ci)| xi * ci).sum::<Complex<f64>>() + ss.d,
        None => Complex::new(f64::NAN, f64::NAN),
    }
}
