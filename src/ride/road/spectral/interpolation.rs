//! From a road position in grid units to the profile between grid samples: the exact floor-and-fraction split
//! and the Catmull-Rom cubic, kept as the coefficients a wheel's cursor reuses within one cell.

/// `(fl as i64, f − fl)` with `fl = f.floor()` for a grid coordinate `f` (|f| < 2⁶³, as a road position in grid
/// units always is; beyond, the saturated ends, as before), bit for bit, without the libm call that the baseline
/// x86-64 target makes of `floor` (no SSE4.1 `roundsd`) and with one float-to-integer conversion. `t = ti as f64`
/// is `f` rounded toward 0. At or below `f`, it is the floor, and `f − t` the fraction (`+ 0.0` makes it +0 for
/// `f = −0`, as `−0 − floor(−0)` is); above, the floor is `ti − 1` and `t − 1.0` (exact).
#[inline]
pub(super) fn grid_split(f: f64) -> (i64, f64) {
    let ti = f as i64;
    let t = ti as f64;
    if t > f {
        (ti.saturating_sub(1), f - (t - 1.0))
    } else {
        (ti, (f - t) + 0.0)
    }
}

/// Catmull-Rom (Keys a = −½) cubic through `p` at `t` ∈ [0, 1) between `p[1]` and `p[2]`:
/// `0.5 (2 p1 + t ((p2 − p0) + t ((2 p0 − 5 p1 + 4 p2 − p3) + t (3 (p1 − p2) + p3 − p0))))`, evaluated as
/// [`cubic`] of [`cubic_coefficients`] (the same operations in the same order).
#[inline]
pub(super) fn catmull_rom(p: [f64; 4], t: f64) -> f64 {
    cubic(cubic_coefficients(p), t)
}

/// The bracketed coefficients of [`catmull_rom`]: `[2 p1, p2 − p0, 2 p0 − 5 p1 + 4 p2 − p3, 3 (p1 − p2) + p3 − p0]`.
#[inline]
pub(super) fn cubic_coefficients([p0, p1, p2, p3]: [f64; 4]) -> [f64; 4] {
    [2.0 * p1, p2 - p0, 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3, 3.0 * (p1 - p2) + p3 - p0]
}

/// `0.5 (a + t (b + t (c + t d)))`.
#[inline]
pub(super) fn cubic([a, b, c, d]: [f64; 4], t: f64) -> f64 {
    0.5 * (a + t * (b + t * (c + t * d)))
}

/// `max |c + 3 d t|` over t ∈ [0, 1] for the coefficients of [`cubic_coefficients`]: the cell's |q''|·dx² (q'' is
/// `(c + 3 d t)/dx²`, linear in the cell).
#[inline]
pub(super) fn cell_bend([_, _, c, d]: [f64; 4]) -> f64 {
    c.abs().max((c + 3.0 * d).abs())
}

/// The Catmull-Rom cubics of consecutive cells of one sub-band: cell `first + n` spans
/// `[(first + n)·dx, (first + n + 1)·dx]`, its profile `cubic(cubics[n], t)` at `t = x/dx − (first + n)`.
pub struct Cells {
    pub dx: f64,
    pub first: i64,
    pub cubics: Vec<[f64; 4]>,
}

impl Cells {
    /// An upper bound of |q''| (1/m) over the cells: q'' = (c + 3 d t)/dx² is linear in each.
    pub fn curvature_bound(&self) -> f64 {
        let m = self.cubics.iter().fold(0.0f64, |m, &p| m.max(cell_bend(p)));
        m / (self.dx * self.dx)
    }

    /// An upper bound of |q'| (1): q' = ½ (b + 2 c t + 3 d t²)/dx.
    pub fn slope_bound(&self) -> f64 {
        let m = self.cubics.iter().fold(0.0f64, |m, &[_, b, c, d]| m.max(b.abs() + 2.0 * c.abs() + 3.0 * d.abs()));
        0.5 * m / self.dx
    }

    /// Feeds `(x, q(x), q'(x))` at `k` evenly spaced points per cell, `x = (i + j/k)·dx`, over the cells `i`
    /// holding `lo … hi` (which must lie within them), to `sink` until it returns true; `k = points(m)` for the
    /// cell's bound m of |q''| (1/m).
    #[inline]
    pub fn feed(&self, lo: f64, hi: f64, points: impl Fn(f64) -> usize, mut sink: impl FnMut(f64, f64, f64) -> bool) {
        let (i0, _) = grid_split(lo / self.dx);
        let (i1, _) = grid_split(hi / self.dx);
        let (n0, n1) = ((i0 - self.first) as usize, (i1 - self.first) as usize);
        let (dx, inv_dx, inv_dx2) = (self.dx, 1.0 / self.dx, 1.0 / (self.dx * self.dx));
        let cells = &self.cubics[n0..=n1];
        // Every cell's count first: its chain of divisions and a root then overlaps the others', where inside the
        // loop each cell's points waited for it.
        let counts: Vec<(usize, f64)> = cells
            .iter()
            .map(|&p| {
                let k = points(cell_bend(p) * inv_dx2);
                (k, 1.0 / k as f64)
            })
            .collect();
        for (n, (&p, &(k, inv_k))) in cells.iter().zip(&counts).enumerate() {
            let i = (self.first + (n0 + n) as i64) as f64;
            let [_, b, c, d] = p;
            for j in 0..k {
                let t = j as f64 * inv_k;
                let slope = 0.5 * (b + t * (2.0 * c + 3.0 * d * t)) * inv_dx;
                if sink((i + t) * dx, cubic(p, t), slope) {
                    return;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::grid_split;

    /// The floor the lookup used before [`grid_split`]: `f.floor()` for |f| < 2⁶³ (tested below), the
    /// saturated ends beyond.
    fn grid_floor(f: f64) -> f64 {
        let t = f as i64 as f64;
        if t > f {
            t - 1.0
        } else if t == f {
            f // keeps −0
        } else {
            t
        }
    }

    /// `grid_split(f)` is `(fl as i64, f − fl)` with `fl = grid_floor(f)`, as the lookup computed it before, for
    /// every f64 class (and `grid_floor` is `floor` below 2⁶³).
    #[test]
    fn grid_split_is_floor_and_fraction() {
        let edges = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.0,
            -1.0,
            1.0 - f64::EPSILON / 2.0,
            -(1.0 - f64::EPSILON / 2.0),
            4.5e15,
            -4.5e15 - 0.5,
            9.3e18,
            -9.3e18,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut s = 0x2545f4914f6cdd1du64;
        let samples = (0..100_000).map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi(i % 16)
        });
        for f in edges.into_iter().chain(samples) {
            let (i, t) = grid_split(f);
            let fl = grid_floor(f);
            assert_eq!((i, t.to_bits()), (fl as i64, (f - fl).to_bits()), "{f}");
            if f.abs() < 9.2e18 {
                assert_eq!(fl.to_bits(), f.floor().to_bits(), "{f}");
            }
        }
    }
}
