//! The search for the first switching instant inside a piece of a step: the cheap screen of both ends first, then,
//! only for a piece near a boundary, each switching function on the exact solution (the Taylor series of the
//! vehicle and engine block), its first crossing bracketed by samples and located by safeguarded Newton steps.

use nalgebra::{SMatrix, SVector};

use super::switching::{AxleSignals, Limits, Screen};
use crate::ride::half_car::{Input, State, NQ, NU};
use crate::ride::mode::{Mode, Watch};

/// States of the vehicle and the engine oscillator.
pub(super) const NB: usize = 2 * NQ + 2;
pub(super) type BlockMatrix = SMatrix<f64, NB, NB>;
pub(super) type BlockVector = SVector<f64, NB>;

#[derive(Clone, Debug)]
pub(super) struct Block {
    pub(super) a: BlockMatrix,
    pub(super) b: SMatrix<f64, NB, NU>,
    pub(super) bw: SMatrix<f64, NB, NU>,
    pub(super) c0: BlockVector,
}

/// What the switch search of one mode reads.
#[derive(Clone, Debug)]
pub(super) struct Switching {
    /// The vehicle and engine-oscillator block (the first 12 states, on which no filter state acts): its Taylor
    /// series gives the exact solution anywhere inside a step, for locating switches.
    pub(super) block: Block,
    /// The boundaries this mode can cross ([`Limits::watches`]), listed once: the search checks them.
    pub(super) watches: Vec<Watch>,
    /// Their switching functions as the screen of every piece reads them.
    pub(super) screen: Screen,
}

/// Terms of the Taylor series of the block's solution; with ρ·T ≤ 1/2 the remainder is below 0.5²¹/21! ≈ 1e-25.
pub(super) const SERIES_TERMS: usize = 21;

impl Block {
    /// Derivatives `x⁽ᵏ⁾(0)` of the block's exact solution from `x`, with the input `u + w·τ`.
    pub(super) fn series(&self, x: &State, u: &Input, w: &Input) -> [BlockVector; SERIES_TERMS + 1] {
        let b = self;
        let mut d = [BlockVector::zeros(); SERIES_TERMS + 1];
        d[0] = x.fixed_rows::<NB>(0).into_owned();
        d[1] = b.a * d[0] + b.b * u + b.bw * w + b.c0;
        d[2] = b.a * d[1] + b.b * w;
        for k in 3..=SERIES_TERMS {
            d[k] = b.a * d[k - 1];
        }
        d
    }
}

/// The block state and its rate at `τ` from the series.
pub(super) fn series_at(d: &[BlockVector; SERIES_TERMS + 1], tau: f64) -> (BlockVector, BlockVector) {
    let mut y = d[SERIES_TERMS];
    let mut dy = d[SERIES_TERMS];
    for k in (0..SERIES_TERMS).rev() {
        y = d[k] + y * (tau / (k + 1) as f64);
    }
    // ẏ(τ) = Σ d[k+1] τᵏ/k!
    for k in (0..SERIES_TERMS - 1).rev() {
        dy = d[k + 1] + dy * (tau / (k + 1) as f64);
    }
    (y, dy)
}

/// Accelerations of the coordinates (needed only with tyre damping or a curved damper, where the switching
/// functions' rates depend on them; else zeros).
#[inline]
pub(super) fn accelerations(b: &Block, x: &State, u: &Input, w: &Input, limits: &Limits) -> [f64; NQ] {
    if !limits.needs_accelerations() {
        return [0.0; NQ];
    }
    block_accelerations(b, x, u, w)
}

#[inline(never)]
pub(super) fn block_accelerations(b: &Block, x: &State, u: &Input, w: &Input) -> [f64; NQ] {
    let y = x.fixed_rows::<NB>(0);
    std::array::from_fn(|i| {
        let r = NQ + i;
        (b.a.row(r) * y)[0] + (b.b.row(r) * u)[0] + (b.bw.row(r) * w)[0] + b.c0[r]
    })
}

/// The first switch inside the piece `[0, T]` from `x` (reaching `x1`) in `mode`, as `(τ, boundary)`.
///
/// Each boundary's function φ is sampled at both ends with its rate; only if it is across, or near enough that
/// it could dip across in between (min φ ≤ 2·max|φ'|·T), is the exact solution searched, on its Taylor series.
#[allow(clippy::too_many_arguments)]
pub(super) fn find_switch(
    limits: &Limits,
    mode: Mode,
    sw: &Switching,
    x: &State,
    x1: &State,
    u0: &Input,
    w: &Input,
    t_piece: f64,
    just_switched: Option<Watch>,
) -> Option<(f64, Watch)> {
    if just_switched.is_none() && screen_clear(limits, sw, x, x1, u0, w, t_piece) {
        return None;
    }
    let block = &sw.block;
    let u1 = u0 + w * t_piece;
    let acc0 = accelerations(block, x, u0, w, limits);
    let acc1 = accelerations(block, x1, &u1, w, limits);
    let sig0 = [0, 1].map(|a| limits.axle(a, x.as_slice(), &acc0, u0, w));
    let sig1 = [0, 1].map(|a| limits.axle(a, x1.as_slice(), &acc1, &u1, w));
    search_switch(limits, mode, &sw.watches, block, x, u0, w, t_piece, just_switched, &sig0, &sig1)
}

/// Whether the piece `[0, T]` from `x` (reaching `x1`) is far from every boundary of its mode: [`Screen::clear`] of
/// the switching quantities at both ends. Almost every piece is: that answer stays in this small function, and the
/// search with its Taylor series (kilobytes of stack) is entered only for a piece that needs it (a boundary just
/// crossed is always searched; it is on the mode's list, docs/model/contact.md/docs/model/dampers.md).
/// Compiled also for AVX-512 and AVX2 (no FMA: the same values on every path), with the screen's lanes built in
/// registers: stored as scalars and loaded as vectors, they would wait for store forwarding.
#[multiversion::multiversion(targets("x86_64+avx512f+avx2", "x86_64+avx2"))]
pub(super) fn screen_clear(
    limits: &Limits,
    sw: &Switching,
    x: &State,
    x1: &State,
    u0: &Input,
    w: &Input,
    t_piece: f64,
) -> bool {
    let u1 = u0 + w * t_piece;
    let acc0 = accelerations(&sw.block, x, u0, w, limits);
    let acc1 = accelerations(&sw.block, x1, &u1, w, limits);
    let s0 = [0, 1].map(|a| limits.axle(a, x.as_slice(), &acc0, u0, w).values());
    let s1 = [0, 1].map(|a| limits.axle(a, x1.as_slice(), &acc1, &u1, w).values());
    sw.screen.clear(&s0, &s1, t_piece)
}

/// [`find_switch`]'s search on the exact solution, for a piece near or across a boundary.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
pub(super) fn search_switch(
    limits: &Limits,
    mode: Mode,
    watches: &[Watch],
    block: &Block,
    x: &State,
    u0: &Input,
    w: &Input,
    t_piece: f64,
    just_switched: Option<Watch>,
    sig0: &[AxleSignals; 2],
    sig1: &[AxleSignals; 2],
) -> Option<(f64, Watch)> {
    let mut series = None;
    let mut best: Option<(f64, Watch)> = None;
    for &watch in watches {
        let (f0, d0) = limits.phi(watch, mode, &sig0[watch.axle]);
        let (f1, d1) = limits.phi(watch, mode, &sig1[watch.axle]);
        let entered = just_switched == Some(watch);
        let near = f0.min(f1) <= 2.0 * d0.abs().max(d1.abs()) * t_piece;
        if !(entered || near) {
            continue;
        }
        let d = series.get_or_insert_with(|| block.series(x, u0, w));
        let f = |tau: f64| {
            let (y, dy) = series_at(d, tau);
            let u = u0 + w * tau;
            let acc = std::array::from_fn(|i| dy[NQ + i]);
            let sig = limits.axle(watch.axle, y.as_slice(), &acc, &u, w);
            limits.phi(watch, mode, &sig)
        };
        let limit = best.map_or(t_piece, |b| b.0);
        if let Some(tau) = first_crossing(&f, limit, entered) {
            if best.is_none_or(|b| tau < b.0) {
                best = Some((tau, watch));
            }
        }
    }
    best
}

/// Samples per piece in [`first_crossing`].
pub(super) const SCAN: usize = 8;

/// The first τ in `[0, T]` where `f` (value, rate) falls to 0 or below from above. `entered`: the run has just
/// crossed this boundary the other way (f ≈ 0 at 0), so only a crossing after f has been positive counts.
pub(super) fn first_crossing(f: &impl Fn(f64) -> (f64, f64), t_end: f64, entered: bool) -> Option<f64> {
    let (mut a, (mut fa, mut da)) = (0.0, f(0.0));
    if fa <= 0.0 && !entered {
        return Some(0.0);
    }
    let mut inside = !entered;
    for i in 1..=SCAN {
        let b = t_end * i as f64 / SCAN as f64;
        let (fb, db) = f(b);
        if !inside {
            // Just switched: wait for f to be clearly on this side, at a sample or at a maximum in between.
            if da > 0.0 && db < 0.0 {
                let m = extremum(f, a, b);
                if f(m).0 > 0.0 && fb <= 0.0 {
                    return Some(bisect(f, m, b));
                }
            }
            inside = fb > 0.0;
        } else if fb <= 0.0 {
            return Some(bisect(f, a, b));
        } else if da < 0.0 && db > 0.0 {
            let m = extremum(f, a, b);
            if f(m).0 <= 0.0 {
                return Some(bisect(f, a, m));
            }
        }
        (a, fa, da) = (b, fb, db);
    }
    let _ = fa;
    None
}

/// Where the rate of `f` changes sign in `[a, b]` (its sign differs at the ends), by bisection.
pub(super) fn extremum(f: &impl Fn(f64) -> (f64, f64), mut a: f64, mut b: f64) -> f64 {
    let sa = f(a).1 > 0.0;
    // Only where the minimum is (for the sign of f there), not to the last bit.
    for _ in 0..24 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if (f(m).1 > 0.0) == sa {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The crossing in `[a, b]` with f(a) > 0 ≥ f(b), located to [`CROSSING_TOLERANCE`] (below the finest dyadic step)
/// by Newton steps on f's exact rate, kept inside the bracket (a bisection where a step leaves it): a handful of
/// series evaluations per switch instead of fifty. The returned τ has f(τ) ≤ 0, so the new mode starts on its own
/// side.
pub(super) fn bisect(f: &impl Fn(f64) -> (f64, f64), mut a: f64, mut b: f64) -> f64 {
    let tol = CROSSING_TOLERANCE * b.abs().max(f64::MIN_POSITIVE);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..200 {
        let width = b - a;
        if width <= tol {
            break;
        }
        // Newton from the end nearer the root; a step of less than tol is made tol long so the bracket closes.
        let (x0, (f0, d0)) = if fa.0.abs() < fb.0.abs() { (a, fa) } else { (b, fb) };
        let mut x = x0 - f0 / d0;
        if !(x > a && x < b && x.is_finite()) {
            x = 0.5 * (a + b);
        } else if x - a < 0.5 * tol {
            x = a + 0.5 * tol;
        } else if b - x < 0.5 * tol {
            x = b - 0.5 * tol;
        }
        if x <= a || x >= b {
            break;
        }
        let fx = f(x);
        if fx.0 > 0.0 {
            (a, fa) = (x, fx);
        } else {
            (b, fb) = (x, fx);
        }
        // A Newton step that did not halve the bracket: halve it, so the worst case stays a bisection.
        if b - a > 0.5 * width {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            let fm = f(m);
            if fm.0 > 0.0 {
                (a, fa) = (m, fm);
            } else {
                (b, fb) = (m, fm);
            }
        }
    }
    b
}

/// Relative width (of the piece's time) to which a crossing is located: 2⁻⁴⁴, finer than the dyadic quantum 2⁻³⁶·h.
pub(super) const CROSSING_TOLERANCE: f64 = 1.0 / (1u64 << 44) as f64;
