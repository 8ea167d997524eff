//! `param/*` and `io/*`: a tunable parameter change (a rebuild of the discretisation) and the reads and writes a
//! host makes around every step.
use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;

use vehicle_ride::fmu::DEFAULT_SPEED;
use vehicle_ride::ride::VehicleParams;

use super::capi::{self, real_output_vrs, vr, Fmu};
use super::{record, COMM, H};

pub(super) fn bench_param(c: &mut Criterion) {
    let mut g = c.benchmark_group("param");
    let k_vr = vr("suspension.front.stiffness");
    let k0 = VehicleParams::default().front_stiffness;
    let fmu = Fmu::running(None);
    // Time as a count of internal steps (exact grid points).
    let mut n = 0u64;
    for _ in 0..1000 {
        fmu.step(n as f64 * H, H);
        n += 1;
    }
    // A new value each time, so every set really changes the parameter (an unchanged value rebuilds nothing) and
    // finds no discretisation of it in the shared store: the figure is a rebuild.
    let mut count = 0u32;
    let mut next_k = move || {
        count = count.wrapping_add(1);
        k0 * (1.0 + 1e-9 * f64::from(count))
    };
    g.bench_function("set_stiffness", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                fmu.set_real(k_vr, next_k());
            }
            record("param/set_stiffness", iters, 1, start.elapsed())
        })
    });
    g.bench_function("set_stiffness_and_step_1ms", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                fmu.set_real(k_vr, next_k());
                fmu.step(n as f64 * H, H);
                n += 1;
            }
            record("param/set_stiffness_and_step_1ms", iters, 1, start.elapsed())
        })
    });
    g.bench_function("step_1ms", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                fmu.step(n as f64 * H, H);
                n += 1;
            }
            record("param/step_1ms", iters, 1, start.elapsed())
        })
    });
    g.finish();
}

pub(super) fn bench_io(c: &mut Criterion) {
    let mut g = c.benchmark_group("io");
    let fmu = Fmu::running(None);
    for k in 0..200 {
        fmu.step(k as f64 * COMM, COMM);
    }
    let vrs = real_output_vrs();
    let mut out = vec![0.0; vrs.len()];
    g.bench_function("get_all_outputs", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                fmu.get_reals(black_box(&vrs), &mut out);
            }
            black_box(&out);
            record("io/get_all_outputs", iters, 1, start.elapsed())
        })
    });
    let in_vrs = [vr("vehicle.speed"), vr("road.heightInput")];
    let in_vals = [DEFAULT_SPEED, 0.0];
    let set_inputs = || {
        let s = unsafe {
            vehicle_ride::exports::fmi2SetReal(fmu.0, in_vrs.as_ptr(), in_vrs.len(), black_box(in_vals.as_ptr()))
        };
        assert_eq!(s, capi::OK);
    };
    g.bench_function("set_inputs", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                set_inputs();
            }
            record("io/set_inputs", iters, 1, start.elapsed())
        })
    });
    // What a libcosim-like host pays: the first get after another call evaluates every output (Model::prepare_reads);
    // repeated gets above answer from what it stored.
    g.bench_function("set_inputs_then_get_all_outputs", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                set_inputs();
                fmu.get_reals(black_box(&vrs), &mut out);
            }
            black_box(&out);
            record("io/set_inputs_then_get_all_outputs", iters, 1, start.elapsed())
        })
    });
    g.finish();
    println!("io/get_all_outputs reads {} Real outputs per call", vrs.len());
}
