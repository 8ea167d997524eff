//! The output maps of one mode as one matrix, evaluated a row at a time or every row in one vectorised pass with
//! each row's own bits.

use super::half_car::{Input, OutputMap, State, NU, NX};

/// The output maps of one mode as one matrix, a row `[cx | du | dw | d0]` per output: [`OutputMatrix::eval`] evaluates
/// one row by [`OutputMap::eval`]; [`OutputMatrix::eval_all`] evaluates every row in one pass, [`LANES`] rows at a time
/// in the lanes of vector registers (rows interleaved in memory), each lane with the arithmetic of
/// [`OutputMap::eval_linear`] in the same order, so a value read alone and read with the others has the same bits.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputMatrix {
    rows: Vec<OutputMap>,
    /// Rows `LANES·i …` interleaved (the last group filled up with zero rows).
    groups: Vec<RowGroup>,
}

/// Rows evaluated side by side by [`OutputMatrix::eval_all`]: one AVX-512 register, two AVX2 or four SSE2.
pub const LANES: usize = 8;

/// [`LANES`] output rows, element by element side by side.
#[derive(Clone, Debug, PartialEq)]
struct RowGroup {
    cx: [[f64; LANES]; NX],
    du: [[f64; LANES]; NU],
    dw: [[f64; LANES]; NU],
    d0: [f64; LANES],
    /// Bit `j` < [`DOT_BLOCKS`]: some row reads one of the states `4j … 4j+3`; bit [`DOT_BLOCKS`]: the last two.
    /// A block no row reads adds exact zeros to every lane, so [`eval_groups`] skips it (the statistics' rows read
    /// the vehicle's 12 states, not the filters' 14).
    live: u8,
    /// Some row has a constant term.
    has_d0: bool,
}

/// Groups of four states in the lanes of `OutputMap::eval_linear`'s dot product; the state's last two are its tail.
const DOT_BLOCKS: usize = NX / 4;
/// Every block and the tail read, for a state that is not finite (where 0·∞ would be NaN, not 0).
const ALL_LIVE: u8 = (1 << (DOT_BLOCKS + 1)) - 1;

impl RowGroup {
    /// The group's linear parts `v` with their constant terms, as `OutputMap::eval` adds them: d0 only where there is
    /// one, and none with `linear_only`.
    #[inline(always)]
    fn with_constants(&self, v: &[f64; LANES], linear_only: bool) -> [f64; LANES] {
        if linear_only || !self.has_d0 {
            return *v;
        }
        std::array::from_fn(|r| if self.d0[r] == 0.0 { v[r] } else { v[r] + self.d0[r] })
    }

    fn new(rows: &[OutputMap]) -> Self {
        let zero = OutputMap::constant(0.0);
        let row = |r: usize| rows.get(r).unwrap_or(&zero);
        let cx: [[f64; LANES]; NX] = std::array::from_fn(|j| std::array::from_fn(|r| row(r).cx[j]));
        let reads = |columns: std::ops::Range<usize>| cx[columns].iter().flatten().any(|&c| c != 0.0);
        let live = (0..=DOT_BLOCKS).filter(|&b| reads(4 * b..(4 * b + 4).min(NX))).fold(0u8, |m, b| m | 1 << b);
        let d0: [f64; LANES] = std::array::from_fn(|r| row(r).d0);
        Self {
            cx,
            du: std::array::from_fn(|j| std::array::from_fn(|r| row(r).du[j])),
            dw: std::array::from_fn(|j| std::array::from_fn(|r| row(r).dw[j])),
            d0,
            live,
            has_d0: d0.iter().any(|&d| d != 0.0),
        }
    }
}

/// [`OutputMap::eval_linear`] of every row of `g`: lane `r` adds the same products in the same order as
/// `eval_linear` does for row `r`. Compiled also for AVX-512 and AVX2, chosen at run time; no FMA, so every path gives
/// the same bits.
#[multiversion::multiversion(targets("x86_64+avx512f+avx2", "x86_64+avx2"))]
fn eval_groups(groups: &[RowGroup], x: &[f64; NX], u: &Input, w: &Input, out: &mut [[f64; LANES]]) {
    eval_groups_inline(groups, x, u, w, out);
}

/// [`eval_groups`]' body, compiled into its caller (for a caller compiled for the same vector registers).
#[inline(always)]
fn eval_groups_inline(groups: &[RowGroup], x: &[f64; NX], u: &Input, w: &Input, out: &mut [[f64; LANES]]) {
    const GROUPS: usize = DOT_BLOCKS;
    // Skipping a block is exact: a lane starts at +0 and is never −0, so adding ±0 (zero times a finite state)
    // leaves its bits; with a state not finite every block is read, as the single row reads them.
    let finite = all_finite(x);
    for (g, y) in groups.iter().zip(out) {
        let live = if finite { g.live } else { ALL_LIVE };
        let mut s = [[0.0; LANES]; 4];
        for j in 0..GROUPS {
            if live & 1 << j == 0 {
                continue;
            }
            for (k, sk) in s.iter_mut().enumerate() {
                for (acc, c) in sk.iter_mut().zip(&g.cx[4 * j + k]) {
                    *acc += c * x[4 * j + k];
                }
            }
        }
        let (c, du, dw) = (&g.cx, &g.du, &g.dw);
        // Lane by lane in whole arrays, so that each line is one vector operation: the same sums in the same order.
        let mut tail = [0.0; LANES];
        if live & 1 << GROUPS != 0 {
            tail = std::array::from_fn(|r| c[4 * GROUPS][r] * x[4 * GROUPS] + c[4 * GROUPS + 1][r] * x[4 * GROUPS + 1]);
        }
        let inputs: [f64; LANES] = std::array::from_fn(|r| du[0][r] * u[0] + du[1][r] * u[1]);
        let rates: [f64; LANES] = std::array::from_fn(|r| dw[0][r] * w[0] + dw[1][r] * w[1]);
        let lanes: [f64; LANES] = std::array::from_fn(|r| (s[0][r] + s[1][r]) + (s[2][r] + s[3][r]));
        *y = std::array::from_fn(|r| lanes[r] + tail[r] + inputs[r] + rates[r]);
    }
}

impl OutputMatrix {
    pub fn new(rows: Vec<OutputMap>) -> Self {
        let groups: Vec<RowGroup> = rows.chunks(LANES).map(RowGroup::new).collect();
        assert!(groups.len() <= MAX_GROUPS, "at most {} output rows", MAX_GROUPS * LANES);
        Self { rows, groups }
    }

    /// Output `i`: [`OutputMap::eval`], or with `linear_only` [`OutputMap::eval_linear`].
    #[inline]
    pub fn eval(&self, i: usize, x: &State, u: &Input, w: &Input, linear_only: bool) -> f64 {
        let map = &self.rows[i];
        if linear_only {
            map.eval_linear(x, u, w)
        } else {
            map.eval(x, u, w)
        }
    }

    /// [`OutputMatrix::eval_all`] of a matrix of `G` whole groups (`G·LANES` rows), compiled into its caller, as
    /// the groups' vectors: a caller compiled for the same vector registers keeps them there, where values stored
    /// as vectors and read back another way would wait for store forwarding.
    #[inline(always)]
    pub fn eval_whole_groups<const G: usize>(
        &self,
        x: &State,
        u: &Input,
        w: &Input,
        linear_only: bool,
    ) -> [[f64; LANES]; G] {
        assert!(self.groups.len() == G && self.rows.len() == G * LANES, "{G} whole groups of {LANES} rows");
        let mut lanes = [[0.0; LANES]; G];
        eval_groups_inline(&self.groups[..G], &x.data.0[0], u, w, &mut lanes);
        for (v, g) in lanes.iter_mut().zip(&self.groups[..G]) {
            // Only a group with constants is written again.
            if !linear_only && g.has_d0 {
                *v = g.with_constants(v, linear_only);
            }
        }
        lanes
    }

    /// Every output into `out` (as long as the matrix), each with the bits [`OutputMatrix::eval`] gives it.
    pub fn eval_all(&self, x: &State, u: &Input, w: &Input, linear_only: bool, out: &mut [f64]) {
        assert_eq!(out.len(), self.rows.len(), "one value per output row");
        let mut lanes = [[0.0; LANES]; MAX_GROUPS];
        let lanes = &mut lanes[..self.groups.len()];
        eval_groups(&self.groups, &x.data.0[0], u, w, lanes);
        for ((y, v), g) in out.chunks_mut(LANES).zip(lanes.iter()).zip(&self.groups) {
            let v = g.with_constants(v, linear_only);
            match <&mut [f64; LANES]>::try_from(&mut *y) {
                // A whole group as one fixed-size copy, not a call to `memcpy`.
                Ok(whole) => *whole = v,
                Err(_) => y.copy_from_slice(&v[..y.len()]),
            }
        }
    }
}

/// Whether every state is finite: an exponent of all ones marks ∞ and NaN, and adding one at the exponent's last
/// place carries into the sign bit exactly then. An OR of integer sums over the states, which vectorises without
/// the per-lane mask moves a comparison per state costs, and without `all(is_finite)`'s early exit.
#[inline(always)]
fn all_finite(x: &[f64; NX]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    const EXPONENT_ONE: u64 = 1 << 52;
    let carries = x.iter().fold(0u64, |m, v| m | ((v.to_bits() & EXPONENT) + EXPONENT_ONE));
    carries >> 63 == 0
}

/// Row groups an [`OutputMatrix`] may have (the run's 25 signals need 4).
const MAX_GROUPS: usize = 4;

#[cfg(test)]
mod tests {
    use super::*;

    /// The carry test agrees with `is_finite` at every edge of the exponent: zeros, subnormals, the largest finite
    /// values, both infinities and NaNs of either sign and any payload, in every position of the state.
    #[test]
    fn all_finite_is_is_finite_for_every_kind_of_number() {
        let edges = [
            0.0,
            -0.0,
            f64::from_bits(1),
            -f64::MIN_POSITIVE / 2.0,
            f64::MIN_POSITIVE,
            1.0,
            -3.5e300,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            f64::from_bits(0x7ff0_0000_0000_0001),
            f64::from_bits(0xfff8_dead_beef_0001),
        ];
        let (mut finite_seen, mut other_seen) = (0, 0);
        for (i, &e) in edges.iter().enumerate() {
            for at in 0..NX {
                let mut x: [f64; NX] = std::array::from_fn(|j| edges[(i + j) % 9]);
                x[at] = e;
                let expected = x.iter().all(|v| v.is_finite());
                assert_eq!(all_finite(&x), expected, "{e:e} at {at}");
                if expected {
                    finite_seen += 1;
                } else {
                    other_seen += 1;
                }
            }
        }
        assert!(finite_seen > 0 && other_seen > 0);
    }
}
