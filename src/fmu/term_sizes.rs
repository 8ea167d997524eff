//! The size of what each signal is computed from (for [`crate::fmi2::Model::term_size_view`]). A signal is an affine
//! map `cx·x + du·u + dw·u̇ + d0` of the state and the road input, so its rounding error is a few dozen ulps of
//! `Σ|cx_j|·(|x_j| + e_j) + |du|·|u| + |dw|·|u̇| + |d0|`, whatever the sum cancels to, where `e_j` is the rounding
//! scale of state `j`: the state comes from solves and steps that mix the states of one kind (a static position is
//! solved from the stiffness matrix), so each carries ulps of the largest state of its kind, not of itself.

use std::ops::Range;

use crate::ride::{Matrices, Outputs, Signal, Simulation, State, StateSpace, NQ, NU, NX, OSC_COS, WE0, WK0};

/// The state's kinds: positions, velocities, the engine's oscillator, the Wk and the We filters.
const KINDS: [Range<usize>; 5] = [0..NQ, NQ..2 * NQ, OSC_COS..WK0, WK0..WE0, WE0..NX];

/// For every state: the largest magnitude among the states of its kind.
fn kind_scales(x: &State) -> [f64; NX] {
    let mut e = [0.0; NX];
    for kind in KINDS {
        let largest = x.as_slice()[kind.clone()].iter().fold(0.0, |m: f64, v| m.max(v.abs()));
        e[kind].fill(largest);
    }
    e
}

/// For every signal of `sim` in [`Signal::ALL`] order: the size of its terms now (at least the signal's own
/// magnitude, which a tyre-load floor can set).
pub fn signal_term_sizes(sim: &Simulation) -> [f64; Signal::ALL.len()] {
    let (p, mode) = (sim.params(), sim.mode());
    let outputs = Outputs::for_mode(&StateSpace::new(&Matrices::for_mode(p, mode), p), p, mode);
    let (x, u) = (sim.state(), sim.effective_heights());
    let e = kind_scales(x);
    // The road input's rate is what a rate view reads as its road height.
    let w = sim.rate_view().effective_heights();
    let values = sim.outputs();
    std::array::from_fn(|i| {
        let map = outputs.map(Signal::ALL[i].quantity());
        let states: f64 = (0..NX).map(|j| map.cx[j].abs() * (x[j].abs() + e[j])).sum();
        let inputs: f64 = (0..NU).map(|j| (map.du[j] * u[j]).abs() + (map.dw[j] * w[j]).abs()).sum();
        (states + inputs + map.d0.abs()).max(values[i].abs())
    })
}
