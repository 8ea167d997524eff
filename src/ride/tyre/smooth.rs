//! The cam's rest height on a smooth profile by the tangent map, on a uniform grid.
//!
//! Where the profile's curvature stays below the cam's least curvature κ ([`Cam::min_curvature`]) across the
//! cam's window, `q(Y + ξ) − e(ξ)` is strictly concave in ξ, so the cam touches the road at one point x, where
//! the slopes agree: `q'(x) = e'(ξ*)`. Each contact point x then gives a point of w exactly,
//! `Y = x − ξ*(q'(x))`, `w(Y) = q(x) − e(ξ*)`, with `w'(Y) = q'(x)`; and as x grows Y grows
//! (`dY/dx = 1 − q''/e'' > 0`), so contact points in order give w's points in order.
//!
//! With `|q''| ≤ m ≤ κ/2`, `|w''| ≤ mκ/(κ − m)` (`w'' = 1/(1/q'' − 1/e'')`), and `ΔY ≤ (1 + m/κ)·Δx`. So contact
//! points Δx apart ([`contact_spacing`]) make a polyline within [`CONTACT_TOLERANCE`] of w; its heights at the
//! nodes of a uniform grid h apart ([`grid_spacing`]) are read back linearly, within [`GRID_TOLERANCE`] more
//! (the chord of w between two nodes departs from it by at most `|w''|·h²/8`). A uniform grid is read without a
//! search.
use super::{Cam, TangentTable, Vertex};

/// Largest distance (m) of the polyline through the tangent map's points from w.
pub const CONTACT_TOLERANCE: f64 = 3e-5;
/// Largest distance (m) of the grid's chords of w from w.
pub const GRID_TOLERANCE: f64 = 3e-5;

/// The widest spacing (m) of contact points on a profile whose |q''| is at most `curvature` (1/m) across the
/// cam's window, or `None` where the tangent map does not hold there (`curvature` above κ/2, or κ = 0: c > 2).
pub fn contact_spacing(curvature: f64, cam: &Cam) -> Option<f64> {
    contact_spacing_below(curvature, cam.min_curvature())
}

/// [`contact_spacing`] for a cam of least curvature `kappa` (1/m).
#[inline]
pub fn contact_spacing_below(curvature: f64, kappa: f64) -> Option<f64> {
    let bend = w_curvature_bound(curvature, kappa)?;
    Some((8.0 * CONTACT_TOLERANCE / bend).sqrt() / (1.0 + curvature / kappa))
}

/// The widest spacing (m) of the grid of w on a profile whose |q''| is at most `curvature` across the cam's
/// window (`None` as [`contact_spacing`]).
pub fn grid_spacing(curvature: f64, cam: &Cam) -> Option<f64> {
    let bend = w_curvature_bound(curvature, cam.min_curvature())?;
    Some((8.0 * GRID_TOLERANCE / bend).sqrt())
}

/// `mκ/(κ − m)`, the bound of |w''| (module docs), if `m ≤ κ/2`.
#[inline]
fn w_curvature_bound(curvature: f64, kappa: f64) -> Option<f64> {
    if curvature.is_nan() || curvature > 0.5 * kappa || kappa <= 0.0 {
        return None;
    }
    Some(curvature * kappa / (kappa - curvature))
}

/// w at the `n + 1` nodes `y0 + i·(y1 − y0)/n` from contact points `(x, q(x), q'(x))` in increasing x whose
/// images `Y = x − ξ*` start at or below y0 and reach y1; `None` if they do not, or if the images do not
/// increase (the caller then uses the general envelope).
pub fn tangent_map(
    contacts: impl IntoIterator<Item = (f64, f64, f64)>,
    y0: f64,
    y1: f64,
    n: usize,
    table: &TangentTable,
) -> Option<Vec<f64>> {
    let mut map = TangentMap::new(table, y0, y1, n);
    for (x, q, s) in contacts {
        if map.push(x, q, s) {
            break;
        }
    }
    map.finish()
}

/// [`tangent_map`] fed one contact point at a time.
pub struct TangentMap<'a> {
    table: &'a TangentTable,
    y0: f64,
    /// The nodes' spacing, (y1 − y0)/n.
    step: f64,
    n: usize,
    /// The next node's distance.
    next: f64,
    prev: Vertex,
    out: Vec<f64>,
    failed: bool,
}

impl<'a> TangentMap<'a> {
    /// A map onto the `n + 1` nodes over `[y0, y1]`.
    pub fn new(table: &'a TangentTable, y0: f64, y1: f64, n: usize) -> TangentMap<'a> {
        let out = Vec::with_capacity(n + 1);
        let step = (y1 - y0) / n as f64;
        TangentMap { table, y0, step, n, next: y0, prev: (f64::NAN, f64::NAN), out, failed: false }
    }

    /// Takes the contact point `(x, q(x), q'(x))`; `true` once no more are needed (or the map failed).
    #[inline(always)]
    pub fn push(&mut self, x: f64, q: f64, s: f64) -> bool {
        let (xi, lift) = self.table.at(s);
        let p = (x - xi, q - lift);
        let a = std::mem::replace(&mut self.prev, p);
        if a.0.is_nan() {
            // The first point must not be past y0.
            self.failed = p.0 > self.y0;
            return self.failed;
        }
        if p.0 <= a.0 || p.0.is_nan() {
            self.failed = true;
            return true;
        }
        if self.next > p.0 {
            return false;
        }
        let slope = (p.1 - a.1) / (p.0 - a.0);
        while self.next <= p.0 {
            self.out.push(a.1 + slope * (self.next - a.0));
            if self.out.len() > self.n {
                return true;
            }
            self.next = self.y0 + self.step * self.out.len() as f64;
        }
        false
    }

    /// The heights at the nodes, if the map reached the last.
    pub fn finish(self) -> Option<Vec<f64>> {
        (!self.failed && self.out.len() == self.n + 1).then_some(self.out)
    }
}
