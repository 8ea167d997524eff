//! Exact steps of the dyadic lengths `h/2ᵏ`: how a run reaches a located switching instant inside a grid cell
//! with matrix exponentials built once per mode and level, and how the rest of the cell is cut into such steps.

use crate::ride::discretize::Discrete;
use crate::ride::half_car::{Input, State, StateSpace};

/// Finest dyadic step `h/2³⁶` (1.5e-14 s at 1 ms): switching instants are resolved to it.
pub(super) const DYADIC_LEVELS: u32 = 36;

/// The exact step of `h/2^level` (level 0: h).
pub(super) fn dyadic_discrete<'a>(
    ss: &StateSpace,
    dyadic: &'a mut [Option<Box<Discrete>>],
    h: f64,
    level: u32,
) -> &'a Discrete {
    dyadic[level as usize].get_or_insert_with(|| Box::new(Discrete::new(ss, h / (1u64 << level) as f64)))
}

/// Levels of the dyadic pieces that make up `len` (≤ h), longest first, none longer than `max_piece`; what is left
/// below the finest level is dropped (< 1.5e-14 h).
pub(super) fn dyadic_pieces(len: f64, h: f64, max_piece: f64) -> impl Iterator<Item = u32> {
    let quantum = h / (1u64 << DYADIC_LEVELS) as f64;
    let n = ((len / quantum).floor().max(0.0) as u64).min(1u64 << DYADIC_LEVELS);
    let mut coarsest = 0;
    while coarsest < DYADIC_LEVELS && h / (1u64 << coarsest) as f64 > max_piece {
        coarsest += 1;
    }
    (0..=DYADIC_LEVELS).flat_map(move |level| {
        let bit = 1u64 << (DYADIC_LEVELS - level);
        let pieces = if n & bit != 0 { 1u64 } else { 0 };
        // A piece longer than max_piece goes as 2^(coarsest − level) pieces of the coarsest level allowed.
        let (lv, count) = if level < coarsest { (coarsest, pieces << (coarsest - level)) } else { (level, pieces) };
        std::iter::repeat_n(lv, count as usize)
    })
}

/// The state after `tau` (rounded up to the finest dyadic level) from `x`, with the input `u0 + w·τ`, by exact
/// dyadic steps; and the time applied.
pub(super) fn dyadic_advance(
    ss: &StateSpace,
    dyadic: &mut [Option<Box<Discrete>>],
    h: f64,
    x: &State,
    u0: &Input,
    w: &Input,
    tau: f64,
) -> (State, f64) {
    let quantum = h / (1u64 << DYADIC_LEVELS) as f64;
    let tau = (tau / quantum).ceil() * quantum;
    let mut x = *x;
    let mut applied = 0.0;
    for level in dyadic_pieces(tau, h, f64::INFINITY) {
        let u = u0 + w * applied;
        x = dyadic_discrete(ss, dyadic, h, level).step(&x, &u, w);
        applied += h / (1u64 << level) as f64;
    }
    (x, applied)
}
