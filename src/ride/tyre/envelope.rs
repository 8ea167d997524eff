//! The exact rest height of one cam on a piecewise-linear profile, `w(Y) = max_{|ξ|≤a} q(Y + ξ) − e(ξ)`, as a
//! piecewise-linear function of the cam's centre Y given by its breakpoints.
//!
//! For a profile piece of slope s, `q(Y + ξ) − e(ξ)` is concave in ξ (e is convex), so on that piece the cam rests
//! either where it is tangent to it, at `ξ*(s)` ([`Cam::tangency`]), or on one of its ends. Tangent, the cam's
//! height is the piece lifted by `−e(ξ*)` and shifted by `−ξ*`: an exact straight segment of w over
//! `Y ∈ [x_i − ξ*, x_{i+1} − ξ*]`. On an end, only a convex vertex (slope falling, `s_{i−1} > s_i`) can carry the
//! cam, and it does for `ξ ∈ [ξ*(s_i), ξ*(s_{i−1})]`: a cap `q_i − e(x_i − Y)`, concave in Y, replaced here by
//! chords that lie below it by at most [`CHORD_TOLERANCE`] (the chord of a convex e over `[ξ₀, ξ₁]` departs from it
//! by at most `(ξ₁ − ξ₀)·(e'(ξ₁) − e'(ξ₀))/4`). w is the upper envelope of those segments (it folds where the cam
//! bridges a valley), computed by a sweep over the intervals between their ends; within one interval the upper
//! envelope of the segments alive there is convex and found by walking to ever steeper lines.
//!
//! A cap or line lower than the profile's minimum is never the maximum (ξ = 0 gives w ≥ q(Y)), so caps are cut to
//! `|ξ| ≤` [`Cam::reach`]`(q_i − min q)`. The window's edges `ξ = ±a` (where e = b) are not candidates: a profile
//! rising by b_e or more within a_e of the cam's centre would need them, and no road here does (b_e ≈ 0.3 m).
use super::Cam;

/// Largest amount (m) by which a chord of a cap lies below it.
pub const CHORD_TOLERANCE: f64 = 1e-5;

/// One vertex of a piecewise-linear profile: distance x (m), height q (m).
pub type Vertex = (f64, f64);

/// A straight piece of w: over `[x0, x1]`, `v0 + slope·(Y − x0)`.
#[derive(Clone, Copy, Debug)]
struct Piece {
    x0: f64,
    x1: f64,
    v0: f64,
    slope: f64,
}

impl Piece {
    fn between(p: Vertex, q: Vertex) -> Piece {
        Piece { x0: p.0, x1: q.0, v0: p.1, slope: (q.1 - p.1) / (q.0 - p.0) }
    }

    #[inline]
    fn at(&self, y: f64) -> f64 {
        self.v0 + self.slope * (y - self.x0)
    }
}

/// The breakpoints (Y, w) of the cam's rest height on the profile through `vertices` (x strictly increasing),
/// over `[y0, y1]`, which must lie at least `cam.a` inside the vertices' span. Exact up to rounding but for the
/// caps' chords (below w by ≤ [`CHORD_TOLERANCE`]); Y increasing, the first at y0 and the last at y1.
pub fn cam_envelope(vertices: &[Vertex], y0: f64, y1: f64, cam: &Cam) -> Vec<Vertex> {
    let pieces = candidate_pieces(vertices, y0, y1, cam);
    upper_envelope(pieces, y0, y1)
}

fn candidate_pieces(vertices: &[Vertex], y0: f64, y1: f64, cam: &Cam) -> Vec<Piece> {
    let q_min = vertices.iter().map(|v| v.1).fold(f64::INFINITY, f64::min);
    let mut pieces = Vec::with_capacity(vertices.len() * 4);
    let overlaps = |a: f64, b: f64| b >= y0 && a <= y1 && b > a;
    // The piece before's slope and tangent point (ξ*, e(ξ*)).
    let mut before = (f64::NAN, (f64::NAN, f64::NAN));
    for (i, pair) in vertices.windows(2).enumerate() {
        let ((xa, qa), (xb, qb)) = (pair[0], pair[1]);
        let s = (qb - qa) / (xb - xa);
        let (xi, lift) = cam.tangent_point(s);
        if qa.max(qb) - lift >= q_min && overlaps(xa - xi, xb - xi) {
            pieces.push(Piece { x0: xa - xi, x1: xb - xi, v0: qa - lift, slope: s });
        }
        if i > 0 && before.0 > s {
            let ends = [(s, (xi, lift)), before];
            push_cap(&mut pieces, (xa, qa), ends, q_min, (y0, y1), cam);
        }
        before = (s, (xi, lift));
    }
    pieces
}

/// The chords of the cap on the convex vertex `(x, q)` between its pieces' `[after, before]` slopes and tangent
/// points `(slope, (ξ*, e(ξ*)))`.
fn push_cap(
    pieces: &mut Vec<Piece>,
    (x, q): Vertex,
    [(after, low), (before, high)]: [(f64, (f64, f64)); 2],
    q_min: f64,
    span: (f64, f64),
    cam: &Cam,
) {
    // The cut to Cam::reach(q − q_min) only saves work; where both ends rise by less than q − q_min it cuts
    // nothing (e rises with |ξ|), and its two powers are saved.
    let (h, edge) = (q - q_min, cam.a * (1.0 - 1e-9));
    let within = low.1.max(high.1) <= h && low.0.abs().max(high.0.abs()) <= edge;
    let reach = if within { edge } else { cam.reach(h).min(edge) };
    let lo = low.0.max(-reach);
    let hi = high.0.min(reach);
    // The cap covers Y = x − ξ: only the part inside the span is needed.
    let (lo, hi) = (lo.max(x - span.1), hi.min(x - span.0));
    if hi <= lo || hi.is_nan() || lo.is_nan() {
        return;
    }
    // A cap within one chord between its two tangent points (most on a finely sampled smooth road): that chord,
    // from the ends already known (e' is `after` and `before` there, so the chord's bound above holds).
    let whole = lo == low.0 && hi == high.0;
    if whole && (hi - lo) * (before - after) <= 4.0 * CHORD_TOLERANCE {
        pieces.push(Piece::between((x - hi, q - high.1), (x - lo, q - low.1)));
        return;
    }
    let mut xi = lo;
    let mut slope = cam.slope(xi);
    let mut step = (hi - lo).min(cam.a * 1e-2);
    while xi < hi {
        let mut next = (xi + step).min(hi);
        let mut next_slope = cam.slope(next);
        while (next - xi) * (next_slope - slope) > 4.0 * CHORD_TOLERANCE && next - xi > 1e-9 {
            step *= 0.5;
            next = xi + step;
            next_slope = cam.slope(next);
        }
        // Y runs against ξ: the chord from (x − next, q − e(next)) to (x − xi, q − e(xi)).
        let ends = [(x - next, q - cam.rise(next)), (x - xi, q - cam.rise(xi))];
        pieces.push(Piece::between(ends[0], ends[1]));
        if (next - xi) * (next_slope - slope) < CHORD_TOLERANCE {
            step *= 2.0;
        }
        xi = next;
        slope = next_slope;
    }
}

/// Upper envelope of `pieces` over `[y0, y1]` as breakpoints (see the module docs).
fn upper_envelope(mut pieces: Vec<Piece>, y0: f64, y1: f64) -> Vec<Vertex> {
    let mut events: Vec<f64> = Vec::with_capacity(2 * pieces.len() + 2);
    events.extend([y0, y1]);
    for p in &pieces {
        events.extend([p.x0.clamp(y0, y1), p.x1.clamp(y0, y1)]);
    }
    events.sort_unstable_by(f64::total_cmp);
    events.dedup();
    pieces.sort_unstable_by(|a, b| a.x0.total_cmp(&b.x0));
    let mut out: Vec<Vertex> = Vec::with_capacity(pieces.len());
    let mut active: Vec<usize> = Vec::new();
    let (mut next, mut last) = (0, usize::MAX);
    for span in events.windows(2) {
        let (u, v) = (span[0], span[1]);
        while next < pieces.len() && pieces[next].x0 <= u {
            active.push(next);
            next += 1;
        }
        active.retain(|&j| pieces[j].x1 >= v);
        let Some(mut cur) = highest_at(&pieces, &active, u) else { continue };
        if cur != last {
            out.push((u, pieces[cur].at(u)));
        }
        let mut pos = u;
        // Within [u, v] the envelope is convex: from the highest piece, on to the first steeper one that overtakes.
        loop {
            let c = pieces[cur];
            let mut best: Option<(f64, usize)> = None;
            for &j in &active {
                let p = pieces[j];
                if p.slope > c.slope {
                    let t = (pos + (c.at(pos) - p.at(pos)) / (p.slope - c.slope)).max(pos);
                    if t < v && best.is_none_or(|(bt, _)| t < bt) {
                        best = Some((t, j));
                    }
                }
            }
            let Some((t, j)) = best else { break };
            out.push((t, c.at(t)));
            cur = j;
            pos = t;
        }
        last = cur;
    }
    if last != usize::MAX {
        out.push((y1, pieces[last].at(y1)));
    }
    out
}

/// The piece highest at `y` among `active` (ties: the steeper).
fn highest_at(pieces: &[Piece], active: &[usize], y: f64) -> Option<usize> {
    active.iter().copied().max_by(|&i, &j| {
        let (a, b) = (pieces[i], pieces[j]);
        a.at(y).total_cmp(&b.at(y)).then(a.slope.total_cmp(&b.slope))
    })
}

/// w at `y` from breakpoints (Y increasing, y inside their span): linear interpolation.
pub fn interpolate(points: &[Vertex], y: f64) -> f64 {
    let k = points.partition_point(|p| p.0 <= y).clamp(1, points.len() - 1);
    let ((x0, w0), (x1, w1)) = (points[k - 1], points[k]);
    if x1 > x0 {
        w0 + (w1 - w0) * ((y - x0) / (x1 - x0))
    } else {
        w1
    }
}

/// [`interpolate`] bit for bit, its piece found from `*hint` (the index found last, which it updates): a wheel
/// moving forward finds its piece by galloping ahead from there (steps 1, 2, 4, … then a search within the last),
/// in a few comparisons however many breakpoints it passed; one that moved back is searched for afresh.
#[inline]
pub fn interpolate_near(points: &[Vertex], y: f64, hint: &mut usize) -> f64 {
    let n = points.len();
    let mut k = (*hint).clamp(1, n - 1);
    if points[k - 1].0 <= y {
        // Every point before k is ≤ y, so the first one above y (interpolate's) is at k or after.
        let mut step = 1;
        let mut lo = k;
        while k < n - 1 && points[k].0 <= y {
            lo = k + 1;
            k = (k + step).min(n - 1);
            step *= 2;
        }
        // The first point above y lies in lo ..= k (or k is the last).
        k = (lo + points[lo..k].partition_point(|p| p.0 <= y)).min(n - 1);
    } else {
        k = points.partition_point(|p| p.0 <= y).clamp(1, n - 1);
    }
    *hint = k;
    let ((x0, w0), (x1, w1)) = (points[k - 1], points[k]);
    if x1 > x0 {
        w0 + (w1 - w0) * ((y - x0) / (x1 - x0))
    } else {
        w1
    }
}
