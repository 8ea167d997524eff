//! The state a run starts from: static equilibrium on the first road heights plus the engine's periodic steady
//! response, so the run starts without a jolt.

use nalgebra::{DMatrix, DVector};

use crate::ride::half_car::{Input, Matrices, State, StateSpace, NQ, NX, OSC_COS, OSC_SIN};
use crate::ride::params::VehicleParams;

/// Static equilibrium on road heights `u0` plus the engine's periodic steady response at `t0`.
pub(super) fn initial_state(p: &VehicleParams, ss: &StateSpace, u0: &Input, t0: f64) -> State {
    let mats = Matrices::new(p);
    let q0 = mats.static_position(u0);
    let omega = p.engine.omega();
    let (c, s) = ((omega * t0).cos(), (omega * t0).sin());
    let mut x = State::zeros();
    x.fixed_rows_mut::<NQ>(0).copy_from(&q0);
    x[OSC_COS] = c;
    x[OSC_SIN] = s;
    if let Some(t) = engine_steady_state(ss) {
        for (i, [tc, ts]) in t {
            x[i] += tc * c + ts * s;
        }
    }
    x
}

/// `T` with `x_rest = T·[c, s]` the periodic response of every state but the oscillator's (vehicle and
/// weighting filters) to the engine: `A_r T − T Ω = −E`, solved in vectorised form
/// `(I ⊗ A_r − Ωᵀ ⊗ I) vec T = −vec E`. `None` if the system is singular (undamped resonance).
pub fn engine_steady_state(ss: &StateSpace) -> Option<Vec<(usize, [f64; 2])>> {
    let rest: Vec<usize> = (0..NX).filter(|i| *i != OSC_COS && *i != OSC_SIN).collect();
    let n = rest.len();
    let omega = ss.a[(OSC_SIN, OSC_COS)];
    let e = |r: usize, k: usize| ss.a[(rest[r], [OSC_COS, OSC_SIN][k])];
    if (0..n).all(|r| e(r, 0) == 0.0 && e(r, 1) == 0.0) {
        return Some(rest.iter().map(|i| (*i, [0.0, 0.0])).collect());
    }
    // Ω = [[0, −ω], [ω, 0]]; Ωᵀ ⊗ I has blocks Ωᵀ[i][j]·I.
    let omega_t = [[0.0, omega], [-omega, 0.0]];
    let mut big = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for bi in 0..2 {
        for bj in 0..2 {
            for r in 0..n {
                for c in 0..n {
                    let kron_a = if bi == bj { ss.a[(rest[r], rest[c])] } else { 0.0 };
                    let kron_o = if r == c { omega_t[bi][bj] } else { 0.0 };
                    big[(bi * n + r, bj * n + c)] = kron_a - kron_o;
                }
            }
        }
    }
    let rhs = DVector::from_iterator(2 * n, (0..2).flat_map(|k| (0..n).map(move |r| (r, k))).map(|(r, k)| -e(r, k)));
    let sol = big.lu().solve(&rhs)?;
    if sol.iter().any(|v| !v.is_finite()) {
        return None;
    }
    Some(rest.iter().enumerate().map(|(r, i)| (*i, [sol[r], sol[n + r]])).collect())
}
