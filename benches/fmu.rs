//! Criterion benchmarks of the FMU through its C API, beside the floor they are held against (issue #6).
//!
//! * `step/capi_10ms`: `fmi2DoStep` with 10 ms communication steps (10 internal steps of 1 ms), default road,
//!   engine and comfort filters on; reported per internal step (throughput 10 elements).
//! * `step/capi_10ms_linear`: the same with tyre contact and stops off (the model as before issue 9), and
//!   `step/calm_contact`, `step/calm_linear`: both on a class-A road, where no tyre lifts and no stop is reached, so
//!   the two must cost the same (issue 9: a run with no events must not get slower).
//! * `step/simulation_10ms`: the same through `Simulation::advance_to` directly (no FMI layer).
//! * `step/simulation_10ms_linear`, `step/simulation_10ms_opencrg_linear`: Spectral and OpenCRG (Belgian block,
//!   Repeat) with contact and stops off, same speed: the CRG road's cost per step against the spectral one's.
//! * `step/road_heights`: `Road::heights` alone, once per internal step at 60 km/h (the default Spectral road).
//! * `floor/nalgebra`: the bare update `x = Φx + Γu u + Γw w` (SMatrix 26×26, 26×2, 26×2), the real Φ.
//! * `floor/hand_loop`: the same as one hand-written 26×30 column-axpy loop on arrays (auto-vectorised).
//! * `floor/hand_loop_12`: the same loop for the vehicle's own 12 states (12×16), the issue-13 floor.
//! * `floor/discrete_step_dense`: the dense step `Discrete::step` ran before its blocked kernel (issue 13).
//! * `step/road_fresh_lookup`: `Road::heights`'s values by `Road::profile`, each stencil looked up afresh (before
//!   issue 13; bit-identical, tests/road.rs).
//! * `floor/discrete_step`, `floor/nalgebra_by_ref`: the real `Discrete::step` behind an opaque reference, and the
//!   proposed form (products through references, no copy of Φ).
//! * `init/exit_60m`, `init/exit_60km`: `fmi2ExitInitializationMode` with the stop time of a 60 m and a 60 km drive
//!   (road generation included: it is lazy, so both cost the same); `init/whole_60km`: instantiate to free.
//! * `setup/first_*`, `setup/repeated_*`: instantiate → `fmi2ExitInitializationMode` (`_exit`), and the same
//!   followed by one `fmi2DoStep` of 40 s (`_run_40s`, its step alone `_step_40s`), for a first instance (the
//!   process's shared road segments and discretisations emptied before each) and a repeated one.
//! * `param/set_stiffness`: `fmi2SetReal(suspension.front.stiffness)` after initialisation (rebuilds the
//!   discretisation: a new value each time, never in the shared store), alone and followed by one 1 ms
//!   `fmi2DoStep`; `param/step_1ms` beside it.
//! * `io/get_all_outputs`: one `fmi2GetReal` of every Real output; `io/set_inputs`: `fmi2SetReal` of both Real inputs.
//!
//! After the run it prints the targets against the medians it measured (never asserted). Run:
//!   cargo bench --bench fmu                 # full (≈ 1.5 min after the build)
//!   cargo bench --bench fmu -- --quick      # short profile for CI (figures rougher)
//!   cargo bench --bench fmu -- step/        # a subset by name
//! `cargo test --all-targets` runs every benchmark once in criterion's test mode (no timing).
use std::collections::BTreeMap;
use std::hint::black_box;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput};

use vehicle_ride::fmu::{DEFAULT_INTERNAL_STEP, DEFAULT_SPEED};
use vehicle_ride::ride::road::{clear_shared_segments, shared_segments};
use vehicle_ride::ride::{
    clear_shared_discretizations, shared_discretizations, Discrete, Generator, Input, Matrices, Road, RoadParams,
    Simulation, State, StateSpace, VehicleParams, NU, NX,
};

#[path = "support/capi.rs"]
mod capi;
use capi::{real_output_vrs, stop_time_for, vr, Fmu, Setting};

/// Internal steps per communication step in `step/*`.
const STEPS_PER_COMM: u64 = 10;
const H: f64 = DEFAULT_INTERNAL_STEP;
const COMM: f64 = STEPS_PER_COMM as f64 * H;
/// The short run of `setup/*`, s.
const RUN: f64 = 40.0;

/// ns per element of every sample criterion took, by benchmark id (for the target summary).
static SAMPLES: Mutex<BTreeMap<&'static str, Vec<f64>>> = Mutex::new(BTreeMap::new());

fn record(id: &'static str, iters: u64, elements: u64, d: Duration) -> Duration {
    let per = d.as_nanos() as f64 / (iters * elements).max(1) as f64;
    SAMPLES.lock().unwrap().entry(id).or_default().push(per);
    d
}

fn median(id: &str) -> Option<f64> {
    let map = SAMPLES.lock().unwrap();
    let mut v = map.get(id)?.clone();
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied()
}

fn bench_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    g.throughput(Throughput::Elements(STEPS_PER_COMM));
    let calm = Setting { road_class: 1, ..Setting::DEFAULT };
    for (id, setting) in [
        ("step/capi_10ms", Setting::DEFAULT),
        ("step/capi_10ms_linear", Setting { linear: true, ..Setting::DEFAULT }),
        ("step/calm_contact", calm),
        ("step/calm_linear", Setting { linear: true, ..calm }),
    ] {
        let fmu = Fmu::running_with(None, &setting);
        // Communication points k·COMM, as fmpy passes them: a host that accumulates t += COMM drifts off the
        // internal grid on long runs and pays a matrix exponential per step (examples/hour_drive.rs --accumulate).
        let mut k = 0u64;
        // Past the start (statistics window filled, road cache warm).
        for _ in 0..200 {
            fmu.step(k as f64 * COMM, COMM);
            k += 1;
        }
        g.bench_function(&id[5..], |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    fmu.step(k as f64 * COMM, COMM);
                    k += 1;
                }
                record(id, iters, STEPS_PER_COMM, start.elapsed())
            })
        });
    }
    {
        let mut sim =
            Simulation::new(&VehicleParams::default(), &RoadParams::default(), H, 0.0, DEFAULT_SPEED, 0.0).unwrap();
        let mut k = 0u64;
        for _ in 0..200 {
            k += 1;
            sim.advance_to(k as f64 * COMM);
        }
        g.bench_function("simulation_10ms", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    k += 1;
                    black_box(sim.advance_to(k as f64 * COMM));
                }
                record("step/simulation_10ms", iters, STEPS_PER_COMM, start.elapsed())
            })
        });
    }
    {
        // The same run on the shipped Belgian block, repeated end to end (OpenCRG road, issue 24).
        let mut sim = Simulation::new(&VehicleParams::default(), &belgian_block(), H, 0.0, DEFAULT_SPEED, 0.0).unwrap();
        let mut k = 0u64;
        for _ in 0..200 {
            k += 1;
            sim.advance_to(k as f64 * COMM);
        }
        g.bench_function("simulation_10ms_opencrg", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    k += 1;
                    black_box(sim.advance_to(k as f64 * COMM));
                }
                record("step/simulation_10ms_opencrg", iters, STEPS_PER_COMM, start.elapsed())
            })
        });
    }
    // Spectral against OpenCRG with contact and stops off, same speed, same process: the roads' own cost, no events.
    let mut linear = VehicleParams::default();
    linear.limits.unilateral_contact = false;
    linear.limits.stops = false;
    for (id, road) in [
        ("step/simulation_10ms_linear", RoadParams::default()),
        ("step/simulation_10ms_opencrg_linear", belgian_block()),
    ] {
        let mut sim = Simulation::new(&linear, &road, H, 0.0, DEFAULT_SPEED, 0.0).unwrap();
        let mut k = 0u64;
        for _ in 0..200 {
            k += 1;
            sim.advance_to(k as f64 * COMM);
        }
        g.bench_function(&id[5..], |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    k += 1;
                    black_box(sim.advance_to(k as f64 * COMM));
                }
                record(id, iters, STEPS_PER_COMM, start.elapsed())
            })
        });
    }
    g.throughput(Throughput::Elements(1));
    {
        let mut road = Road::new(&belgian_block(), VehicleParams::default().wheelbase()).unwrap();
        let dx = DEFAULT_SPEED * H;
        let mut x = 0.0;
        g.bench_function("road_heights_opencrg", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x += dx;
                    black_box(road.heights(black_box(x), 0.0));
                }
                record("step/road_heights_opencrg", iters, 1, start.elapsed())
            })
        });
    }
    {
        let p = VehicleParams::default();
        let mut road = Road::new(&RoadParams::default(), p.wheelbase()).unwrap();
        let dx = DEFAULT_SPEED * H;
        let mut x = 0.0;
        g.bench_function("road_heights", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x += dx;
                    black_box(road.heights(black_box(x), 0.0));
                }
                record("step/road_heights", iters, 1, start.elapsed())
            })
        });
    }
    {
        // The heights as looked up before issue 13: every stencil afresh, at both wheels (bit-identical, tests/road.rs).
        let p = VehicleParams::default();
        let wb = p.wheelbase();
        let mut road = Road::new(&RoadParams::default(), wb).unwrap();
        let dx = DEFAULT_SPEED * H;
        let mut x = 0.0;
        g.bench_function("road_fresh_lookup", |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    x += dx;
                    let x = black_box(x);
                    black_box([road.profile(x), road.profile(x - wb)]);
                }
                record("step/road_fresh_lookup", iters, 1, start.elapsed())
            })
        });
    }
    g.finish();
}

/// The OpenCRG road on the shipped Belgian block, track v = 0, repeated end to end.
fn belgian_block() -> RoadParams {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = crg::BorderMode::Repeat;
    p.crg
        .load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg")))
        .unwrap();
    p
}

/// Φ, Γu, Γw of the default vehicle at 1 ms.
fn default_discrete() -> Discrete {
    let p = VehicleParams::default();
    Discrete::new(&StateSpace::new(&Matrices::new(&p), &p), H)
}

// `&d.phi * x` is the point of `floor/nalgebra_by_ref`: clippy's op_ref would have Φ copied again.
#[allow(clippy::op_ref, clippy::needless_range_loop)]
fn bench_floor(c: &mut Criterion) {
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
        // The dense step that `Discrete::step` replaced by its blocked kernel (issue 13), side by side with it.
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
        // the physical minimum of a dense exact step, which issue 13's per-step target is stated against.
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

fn bench_init(c: &mut Criterion) {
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

/// Empties the process's shared road segments and discretisations: the next instance is a first one.
fn clear_shared() {
    clear_shared_segments();
    clear_shared_discretizations();
}

/// Set-up and a whole short run, for a first instance (shared stores emptied before each) and a repeated one
/// (another instance on the same parameters ran before): instantiate → `fmi2ExitInitializationMode`, the same
/// followed by one `fmi2DoStep` of 40 s, and that step alone.
fn bench_setup(c: &mut Criterion) {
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

fn bench_param(c: &mut Criterion) {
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

fn bench_io(c: &mut Criterion) {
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

fn verdict(ok: bool) -> &'static str {
    if ok {
        "met"
    } else {
        "MISSED"
    }
}

fn summary(test_mode: bool) {
    let m = |id: &str| median(id).unwrap_or(f64::NAN);
    let step = m("step/capi_10ms");
    let sim = m("step/simulation_10ms");
    let road = m("step/road_heights");
    let floor = m("floor/nalgebra");
    let hand = m("floor/hand_loop");
    let init60m = m("init/exit_60m") / 1e6;
    let init = m("init/exit_60km") / 1e6;
    let whole = m("init/whole_60km") / 1e6;
    let set = m("param/set_stiffness") / 1e3;
    let set_step = m("param/set_stiffness_and_step_1ms") / 1e3;
    let step1 = m("param/step_1ms");
    let get = m("io/get_all_outputs");
    let n_out = real_output_vrs().len();
    let hour = step * 3.6e6 / 1e9;
    let sim_crg = m("step/simulation_10ms_opencrg");
    let road_crg = m("step/road_heights_opencrg");
    println!();
    println!(
        "OpenCRG road (Belgian block, Repeat) per internal step: {sim_crg:.1} ns vs {sim:.1} ns Spectral ({:+.1} %); \
         road heights alone {road_crg:.1} ns vs {road:.1} ns",
        100.0 * (sim_crg / sim - 1.0)
    );
    let (lin, lin_crg) = (m("step/simulation_10ms_linear"), m("step/simulation_10ms_opencrg_linear"));
    println!(
        "   contact and stops off (no events on either road): OpenCRG {lin_crg:.1} ns vs Spectral {lin:.1} ns, \
         ratio {:.3} (issue 24: within 10 %: {})",
        lin_crg / lin,
        verdict(lin_crg <= 1.1 * lin)
    );
    println!("== targets (issue #6), medians of the samples above; printed, never asserted ==");
    if test_mode {
        println!(
            "   (criterion test mode: each benchmark ran once, nothing was measured; run `cargo bench --bench fmu`)"
        );
        return;
    }
    println!("per internal step through the C API (10 ms comm steps): {step:8.1} ns  (class C, contact and stops on)");
    println!("   same, linear model (contact and stops off, as before):  {:8.1} ns", m("step/capi_10ms_linear"));
    println!(
        "   class A, no events: contact and stops on {:8.1} ns, linear {:8.1} ns",
        m("step/calm_contact"),
        m("step/calm_linear")
    );
    println!("   Simulation::advance_to, no FMI layer:                   {sim:8.1} ns");
    println!(
        "   Road::heights alone:                                    {road:8.1} ns  (stencils advanced along the grid)"
    );
    println!("   same heights looked up afresh (before issue 13):        {:8.1} ns", m("step/road_fresh_lookup"));
    println!("   floor, nalgebra x = Φx + Γu u + Γw w:                    {floor:8.1} ns");
    println!("   floor, hand-written 26×30 loop:                         {hand:8.1} ns");
    let floor12 = m("floor/hand_loop_12");
    println!("   floor, the vehicle's own 12 states, 12×16 loop:         {floor12:8.1} ns");
    let dense = m("floor/discrete_step_dense");
    println!("   Discrete::step_dense (the step before issue 13):        {dense:8.1} ns");
    let by_ref = m("floor/nalgebra_by_ref");
    let dstep = m("floor/discrete_step");
    println!("   Discrete::step (blocked kernel) behind an opaque ref.:  {dstep:8.1} ns");
    println!("   proposed Discrete::step through references:             {by_ref:8.1} ns");
    let ratio = step / floor;
    println!("   ratio C API / nalgebra floor = {ratio:.2} (target ≤ 2): {}", verdict(ratio <= 2.0));
    println!("   ratio C API / hand-loop floor = {:.2}", step / hand);
    let r12 = m("step/capi_10ms_linear") / floor12;
    println!("   ratio C API (linear) / 12-state floor = {r12:.2} (issue 13 target ≤ 3): {}", verdict(r12 <= 3.0));
    // What issue 13's targets leave for everything but the exact step's own products (road, screen, statistics,
    // FMI calls, reads): the kernel alone, which every exact step of the 26 states must run.
    println!(
        "   the exact kernel alone (Discrete::step) = {:.2} × the 12-state floor; an hour of it alone {:.3} s \
         (the hour target < 0.36 s allows {:.0} ns per step in all)",
        dstep / floor12,
        dstep * 3.6e6 / 1e9,
        0.36e9 / 3.6e6
    );
    // The C-host hour (benches/c/hour_host.c) per internal step: the step, and every 10 steps a first read of all
    // Real outputs after fmi2DoStep; against the kernel that every exact step of the 26 states runs.
    let first_read = m("io/set_inputs_then_get_all_outputs") - m("io/set_inputs");
    let hour_step = step + first_read / 10.0;
    println!(
        "   per internal step of the C-host hour (fmi2DoStep, all {n_out} Real outputs read every 10 ms) = {hour_step:.1} \
         ns = {:.2} × the exact kernel alone (issue 25 target ≤ 2, printed only): {}",
        hour_step / dstep,
        verdict(hour_step / dstep <= 2.0)
    );
    println!(
        "one simulated hour at 1 ms, extrapolated: {hour:.3} s (target < 0.5 s): {}  [measure: examples/hour_drive.rs]",
        verdict(hour < 0.5)
    );
    println!("fmi2ExitInitializationMode, 60 km drive: {init:.3} ms (60 m: {init60m:.3} ms; whole lifecycle {whole:.3} ms) (target < 50 ms): {}", verdict(init < 50.0));
    let ms = |id: &str| m(id) / 1e6;
    let (first_exit, repeated_exit) = (ms("setup/first_exit"), ms("setup/repeated_exit"));
    println!(
        "instantiate → fmi2ExitInitializationMode: first instance {first_exit:.3} ms, repeated {repeated_exit:.3} ms \
         (target ≤ 2 ms): {}",
        verdict(repeated_exit <= 2.0)
    );
    let (first_run, run) = (ms("setup/first_run_40s"), ms("setup/repeated_run_40s"));
    let (first_step, step40) = (ms("setup/first_step_40s"), ms("setup/repeated_step_40s"));
    let floor40 = m("step/capi_10ms") * RUN / H / 1e6;
    println!(
        "a {RUN:.0} s run (instantiate → one fmi2DoStep → before free): first {first_run:.2} ms (its step \
         {first_step:.2} ms), repeated {run:.2} ms (its step {step40:.2} ms) = {:.2} × the repeated step alone, \
         {:.2} × {:.0} steady internal steps ({floor40:.2} ms) (target ≤ 1.2): {}",
        run / step40,
        run / floor40,
        RUN / H,
        verdict(run <= 1.2 * step40)
    );
    println!("parameter change (fmi2SetReal stiffness → rebuild): {set:.2} µs; with one 1 ms step {set_step:.2} µs (step alone {step1:.0} ns)");
    let first = m("io/set_inputs_then_get_all_outputs") - m("io/set_inputs");
    println!(
        "fmi2GetReal of all {n_out} Real outputs after another call (every value evaluated): {first:.0} ns \
         ({:.1} ns per value); again, from the stored values: {get:.0} ns",
        first / n_out as f64
    );
}

fn main() {
    let test_mode = !std::env::args().any(|a| a == "--bench");
    let mut c = Criterion::default().configure_from_args();
    bench_step(&mut c);
    bench_floor(&mut c);
    bench_init(&mut c);
    bench_setup(&mut c);
    bench_param(&mut c);
    bench_io(&mut c);
    c.final_summary();
    summary(test_mode);
}
