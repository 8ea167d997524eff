//! Criterion benchmarks of the FMU through its C API, beside the floor they are held against.
//!
//! * `step/capi_10ms`: `fmi2DoStep` with 10 ms communication steps (10 internal steps of 1 ms), default road,
//!   engine and comfort filters on; reported per internal step (throughput 10 elements).
//! * `step/capi_10ms_linear`: the same with tyre contact and stops off (the model before tyre contact and stops), and
//!   `step/calm_contact`, `step/calm_linear`: both on a class-A road, where no tyre lifts and no stop is reached, so
//!   the two must cost the same (a run with no events must not get slower).
//! * `step/simulation_10ms`: the same through `Simulation::advance_to` directly (no FMI layer).
//! * `step/simulation_10ms_linear`, `step/simulation_10ms_opencrg_linear`: Spectral and OpenCRG (Belgian block,
//!   Repeat) with contact and stops off, same speed: the CRG road's cost per step against the spectral one's;
//!   `_linear_cam`, `_opencrg_linear_cam`: the same two with `tire.enveloping = TandemCam`, against them.
//! * `pairs/cam_spectral`, `pairs/cam_opencrg`: the same two ratios again, from pairs of 10 s runs taken in turn
//!   (benches/support/pairs.rs): their median and quartiles, which a drifting machine moves less;
//!   `pairs/cam_spectral_store` for a second cam instance on the Spectral road, reading w from the store.
//! * `step/envelope_generation_spectral`, `_opencrg`: a first instance making the tandem cam's w along 100 m of
//!   each road (the shared envelope blocks emptied before each), per metre.
//! * `step/road_heights`: `Road::heights` alone, once per internal step at 60 km/h (the default Spectral road).
//! * `floor/nalgebra`: the bare update `x = Φx + Γu u + Γw w` (SMatrix 26×26, 26×2, 26×2), the real Φ.
//! * `floor/hand_loop`: the same as one hand-written 26×30 column-axpy loop on arrays (auto-vectorised).
//! * `floor/hand_loop_12`: the same loop for the vehicle's own 12 states (12×16), the floor of the per-step target.
//! * `floor/discrete_step_dense`: the dense step `Discrete::step` ran before its blocked kernel.
//! * `step/road_fresh_lookup`: `Road::heights`'s values by `Road::profile`, each stencil looked up afresh (before
//!   the stencils were advanced along the grid; bit-identical, tests/road.rs).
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
use std::sync::Mutex;
use std::time::Duration;

use criterion::Criterion;

use vehicle_ride::fmu::DEFAULT_INTERNAL_STEP;

#[path = "support/capi.rs"]
mod capi;
#[path = "support/floor.rs"]
mod floor;
#[path = "support/pairs.rs"]
mod pairs;
#[path = "support/param_io.rs"]
mod param_io;
#[path = "support/setup.rs"]
mod setup;
#[path = "support/step.rs"]
mod step;
#[path = "support/summary.rs"]
mod summary;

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

fn main() {
    let test_mode = !std::env::args().any(|a| a == "--bench");
    let mut c = Criterion::default().configure_from_args();
    step::bench_step(&mut c);
    floor::bench_floor(&mut c);
    setup::bench_init(&mut c);
    setup::bench_setup(&mut c);
    param_io::bench_param(&mut c);
    param_io::bench_io(&mut c);
    c.final_summary();
    // Pairs of runs in turn: one pair in criterion's test mode, 400 in the short profile, 2000 in the full one.
    let quick = std::env::args().any(|a| a == "--quick");
    pairs::bench_pairs(if test_mode {
        1
    } else if quick {
        400
    } else {
        2000
    });
    summary::summary(test_mode);
}
