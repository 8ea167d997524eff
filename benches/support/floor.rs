//! `floor/*`: the bare exact-step update the step is held against (nalgebra, the real `Discrete::step`, hand-written
//! loops for all 26 states and for the vehicle's own 12).
use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, Throughput};

use vehicle_ride::ride::{Discrete, Input, Matrices, State, StateSpace, VehicleParams, NU, NX};

use super::{record, H};

/// Φ, Γu, Γw of the default vehicle at 1 ms.
fn default_discrete() -> Discrete {
    let p = VehicleParams::default();
    Discrete::new(&StateSpace::new(&Matrices::new(&p), &p), H)
}

// `&d.phi * x` is the point of `floor/nalgebra_by_ref`: clippy's op_ref would have Φ copied again.
#[allow(clippy::op_ref, clippy::needless_range_loop)]
pub(super) fn bench_floor(c: &mut Criterion) {
    let d = default_discrete();
    let mut g = c.benchmark_group("floor");
    g.throughput(Throughput::Elements(1));
    {
        let mut x = State::from_element(1e-3);
        let u = Input::new(1e-3, -2e-3);
        let w = Input::new(0.1, -0.05);
        g.bench_function("nalgebra", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x = d.phi * x + d.gamma_u * black_box(u) + d.gamma_w * black_box(w);
                }
                black_box(&x);
                record("floor/nalgebra", iters, 1, start.elapsed())
            })
        });
    }
    {
        // `Discrete::step` itself, behind an opaque reference. Its `self.phi * x` moves a copy of the 5.4 kB Φ (SMatrix
        // is Copy) into the by-value `Mul`; inlined into `Simulation::advance_to` that copy is a real 0x1520-byte
        // memcpy per internal step (objdump, callgrind); here LLVM removes it, so both variants time the same.
        let mut x = State::from_element(1e-3);
        let u = Input::new(1e-3, -2e-3);
        let w = Input::new(0.1, -0.05);
        g.bench_function("discrete_step", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x = black_box(&d).step(&x, &black_box(u), &black_box(w));
                }
                black_box(&x);
                record("floor/discrete_step", iters, 1, start.elapsed())
            })
        });
    }
    {
        // The dense step that `Discrete::step` replaced by its blocked kernel, side by side with it.
        let mut x = State::from_element(1e-3);
        let u = Input::new(1e-3, -2e-3);
        let w = Input::new(0.1, -0.05);
        g.bench_function("discrete_step_dense", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x = black_box(&d).step_dense(&x, &black_box(u), &black_box(w));
                }
                black_box(&x);
                record("floor/discrete_step_dense", iters, 1, start.elapsed())
            })
        });
    }
    {
        // The proposed `Discrete::step`: the same products through references, `&self.phi * x` (no copy of Φ).
        let mut x = State::from_element(1e-3);
        let u = Input::new(1e-3, -2e-3);
        let w = Input::new(0.1, -0.05);
        g.bench_function("nalgebra_by_ref", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    let d = black_box(&d);
                    x = &d.phi * x + &d.gamma_u * black_box(u) + &d.gamma_w * black_box(w);
                }
                black_box(&x);
                record("floor/nalgebra_by_ref", iters, 1, start.elapsed())
            })
        });
    }
    {
        // [Φ | Γu | Γw] as 30 columns of 26, times [x; u; w].
        const NC: usize = NX + 2 * NU;
        let mut m = [[0.0f64; NX]; NC];
        for j in 0..NX {
            for i in 0..NX {
                m[j][i] = d.phi[(i, j)];
            }
        }
        for j in 0..NU {
            for i in 0..NX {
                m[NX + j][i] = d.gamma_u[(i, j)];
                m[NX + NU + j][i] = d.gamma_w[(i, j)];
            }
        }
        let mut x = [1e-3f64; NX];
        let uw = [1e-3, -2e-3, 0.1, -0.05];
        g.bench_function("hand_loop", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    let uw = black_box(uw);
                    let mut y = [0.0f64; NX];
                    for (j, col) in m.iter().enumerate() {
                        let s = if j < NX { x[j] } else { uw[j - NX] };
                        for i in 0..NX {
                            y[i] += col[i] * s;
                        }
                    }
                    x = y;
                }
                black_box(&x);
                record("floor/hand_loop", iters, 1, start.elapsed())
            })
        });
    }
    {
        // The vehicle's own 12 states (Φ's upper-left block, the first 12 rows of Γu, Γw) as a 12×16 column loop:
        // the physical minimum of a dense exact step, which the per-step target is stated against.
        const N12: usize = 12;
        const NC: usize = N12 + 2 * NU;
        let mut m = [[0.0f64; N12]; NC];
        for (j, col) in m.iter_mut().enumerate() {
            for (i, v) in col.iter_mut().enumerate() {
                *v = match j {
                    j if j < N12 => d.phi[(i, j)],
                    j if j < N12 + NU => d.gamma_u[(i, j - N12)],
                    j => d.gamma_w[(i, j - N12 - NU)],
                };
            }
        }
        let mut x = [1e-3f64; N12];
        let uw = [1e-3, -2e-3, 0.1, -0.05];
        g.bench_function("hand_loop_12", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    let uw = black_box(uw);
                    let mut y = [0.0f64; N12];
                    for (j, col) in m.iter().enumerate() {
                        let s = if j < N12 { x[j] } else { uw[j - N12] };
                        for i in 0..N12 {
                            y[i] += col[i] * s;
                        }
                    }
                    x = y;
                }
                black_box(&x);
                record("floor/hand_loop_12", iters, 1, start.elapsed())
            })
        });
    }
    g.finish();
}
