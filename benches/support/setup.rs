//! `init/*` and `setup/*`: the cost of getting a run going (`fmi2ExitInitializationMode`, the whole lifecycle, a
//! first and a repeated instance with and without a 40 s step).
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::Criterion;

use vehicle_ride::ride::road::{clear_shared_envelopes, clear_shared_segments, shared_segments};
use vehicle_ride::ride::{clear_shared_discretizations, shared_discretizations};

use super::capi::{stop_time_for, Fmu};
use super::{record, RUN};

pub(super) fn bench_init(c: &mut Criterion) {
    let mut g = c.benchmark_group("init");
    g.sample_size(20);
    for (id, metres) in [("init/exit_60m", 60.0), ("init/exit_60km", 60_000.0)] {
        let stop = stop_time_for(metres);
        g.bench_function(&id[5..], |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let fmu = Fmu::initializing(Some(stop));
                    let start = Instant::now();
                    fmu.exit_init();
                    total += start.elapsed();
                    drop(fmu);
                }
                record(id, iters, 1, total)
            })
        });
    }
    let stop = stop_time_for(60_000.0);
    g.bench_function("whole_60km", |b| {
        b.iter_custom(|iters| {
            let start = Instant::now();
            for _ in 0..iters {
                let fmu = Fmu::initializing(Some(stop));
                fmu.exit_init();
                drop(black_box(fmu));
            }
            record("init/whole_60km", iters, 1, start.elapsed())
        })
    });
    g.finish();
}

/// Empties the process's shared road segments, tyre envelopes and discretisations: the next instance is a first one.
fn clear_shared() {
    clear_shared_segments();
    clear_shared_envelopes();
    clear_shared_discretizations();
}

/// Set-up and a whole short run, for a first instance (shared stores emptied before each) and a repeated one
/// (another instance on the same parameters ran before): instantiate → `fmi2ExitInitializationMode`, the same
/// followed by one `fmi2DoStep` of 40 s, and that step alone.
pub(super) fn bench_setup(c: &mut Criterion) {
    let mut g = c.benchmark_group("setup");
    g.sample_size(20);
    for first in [true, false] {
        let which = if first { "first" } else { "repeated" };
        let id_exit: &'static str = if first { "setup/first_exit" } else { "setup/repeated_exit" };
        let id_run: &'static str = if first { "setup/first_run_40s" } else { "setup/repeated_run_40s" };
        let id_step: &'static str = if first { "setup/first_step_40s" } else { "setup/repeated_step_40s" };
        // One run ahead, so that a repeated instance has one before it.
        Fmu::running(Some(RUN)).step(0.0, RUN);
        g.bench_function(format!("{which}_exit"), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    if first {
                        clear_shared();
                    }
                    let start = Instant::now();
                    let fmu = Fmu::initializing(Some(RUN));
                    fmu.exit_init();
                    total += start.elapsed();
                    drop(fmu);
                }
                record(id_exit, iters, 1, total)
            })
        });
        g.bench_function(format!("{which}_run_40s"), |b| {
            b.iter_custom(|iters| {
                let (mut total, mut stepping) = (Duration::ZERO, Duration::ZERO);
                for _ in 0..iters {
                    if first {
                        clear_shared();
                    }
                    let start = Instant::now();
                    let fmu = Fmu::running(Some(RUN));
                    let before_step = Instant::now();
                    fmu.step(0.0, RUN);
                    stepping += before_step.elapsed();
                    total += start.elapsed();
                    drop(fmu);
                }
                record(id_step, iters, 1, stepping);
                record(id_run, iters, 1, total)
            })
        });
    }
    g.finish();
    let (segments, discretizations) = (shared_segments(), shared_discretizations());
    println!(
        "shared stores after the set-up benchmarks: {} road segments ({:.1} MiB of {:.0}), {} discretisations \
         ({:.1} MiB of {:.0})",
        segments.entries,
        segments.bytes as f64 / 1048576.0,
        segments.limit as f64 / 1048576.0,
        discretizations.entries,
        discretizations.bytes as f64 / 1048576.0,
        discretizations.limit as f64 / 1048576.0
    );
}
