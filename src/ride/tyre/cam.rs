//! One super-elliptical cam: half-length `a`, half-height `b`, exponent `c` (m, m, 1), lowest point at ξ = 0.

use serde::{Deserialize, Serialize};

/// A cam's contour relative to its lowest point: `e(ξ) = b·(1 − (1 − (|ξ|/a)^c)^(1/c))` for |ξ| ≤ a (m).
/// Convex for c > 1, with `e(0) = 0`, `e'(0) = 0`, `e(±a) = b` and `e'` → ±∞ at ±a.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cam {
    /// Half-length a_e, m.
    pub a: f64,
    /// Half-height b_e, m.
    pub b: f64,
    /// Exponent c_e (> 1).
    pub c: f64,
}

impl Cam {
    /// Rise of the contour at offset ξ (m) from the lowest point; `b` beyond |ξ| ≥ a.
    pub fn rise(&self, xi: f64) -> f64 {
        let u = (xi.abs() / self.a).min(1.0).powf(self.c);
        self.b * (1.0 - (1.0 - u).powf(1.0 / self.c))
    }

    /// Slope `e'(ξ) = sign(ξ)·(b/a)·(|ξ|/a)^(c−1)·(1 − (|ξ|/a)^c)^(1/c − 1)` (|ξ| < a).
    pub fn slope(&self, xi: f64) -> f64 {
        let r = xi.abs() / self.a;
        let u = r.powf(self.c);
        let s = self.b / self.a * r.powf(self.c - 1.0) * (1.0 - u).powf(1.0 / self.c - 1.0);
        s.copysign(xi)
    }

    /// The offset ξ* (|ξ*| < a) at which the contour's slope is `s`, so where the cam touches a line of slope `s`:
    /// with `r = (|s|·a/b)^(c/(c−1))`, `(|ξ*|/a)^c = r/(1 + r)`.
    pub fn tangency(&self, s: f64) -> f64 {
        if s == 0.0 {
            return 0.0;
        }
        let r = (s.abs() * self.a / self.b).powf(self.c / (self.c - 1.0));
        // r/(1 + r) written as 1/(1 + 1/r), so that a steep line (r → ∞) stays below 1
        let u = if r.is_finite() { r / (1.0 + r) } else { 1.0 };
        (self.a * u.powf(1.0 / self.c)).copysign(s)
    }

    /// [`Cam::tangency`] and the contour's rise there, `(ξ*, e(ξ*))`, in three powers instead of four: with
    /// `t = (|s|·a/b)^(1/(c−1))` and `g = (1 + t^c)^(−1/c)`, `|ξ*| = a·t·g` and `e(ξ*) = b·(1 − g)`.
    pub fn tangent_point(&self, s: f64) -> (f64, f64) {
        if s == 0.0 {
            return (0.0, 0.0);
        }
        let t = (s.abs() * self.a / self.b).powf(1.0 / (self.c - 1.0));
        let g = (1.0 + t.powf(self.c)).powf(-1.0 / self.c);
        if !(t * g).is_finite() {
            // a vertical line: the cam's edge
            return (self.a.copysign(s), self.b);
        }
        ((self.a * (t * g).min(1.0)).copysign(s), self.b * (1.0 - g))
    }

    /// The least curvature of the contour, `min e''(ξ)` over |ξ| < a (1/m): with
    /// `e''(ξ) = (b/a²)(c − 1)·u^(c−2)·(1 − u^c)^(1/c − 2)`, u = |ξ|/a, it is where `u^c = (2 − c)/(c + 1)` for
    /// 1 < c < 2, `b/a²` (at ξ = 0) for c = 2, and 0 (at ξ = 0) for c > 2.
    pub fn min_curvature(&self) -> f64 {
        let c = self.c;
        if c > 2.0 {
            return 0.0;
        }
        let uc = (2.0 - c) / (c + 1.0);
        let scale = self.b / (self.a * self.a) * (c - 1.0);
        if uc == 0.0 {
            return scale;
        }
        scale * uc.powf((c - 2.0) / c) * (1.0 - uc).powf(1.0 / c - 2.0)
    }

    /// The largest |ξ| at which the contour has risen by at most `h` ≥ 0 (`a` for h ≥ b): the inverse of
    /// [`Cam::rise`], `a·(1 − (1 − h/b)^c)^(1/c)`.
    pub fn reach(&self, h: f64) -> f64 {
        if h >= self.b {
            return self.a;
        }
        let u = 1.0 - (1.0 - h.max(0.0) / self.b).powf(self.c);
        self.a * u.powf(1.0 / self.c)
    }
}
