//! `step/*`: the cost of one internal step through the C API, through `Simulation::advance_to` and of the road's
//! heights alone, on the default Spectral road and on the OpenCRG Belgian block.
use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, Throughput};

use vehicle_ride::fmu::DEFAULT_SPEED;
use vehicle_ride::ride::road::clear_shared_envelopes;
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{Generator, Road, RoadParams, Simulation, VehicleParams};

use super::capi::{Fmu, Setting};
use super::{record, COMM, H, SAMPLES, STEPS_PER_COMM};

pub(super) fn bench_step(c: &mut Criterion) {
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
        // The same run on the shipped Belgian block, repeated end to end (OpenCRG road).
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
    // The same two with the tandem-cam tyre: its cost per step against the point contact's.
    let mut linear = VehicleParams::default();
    linear.limits.unilateral_contact = false;
    linear.limits.stops = false;
    linear.tire.enveloping = Enveloping::PointContact; // the reference, whatever the default tyre
    let mut linear_cam = linear.clone();
    linear_cam.tire.enveloping = Enveloping::TandemCam;
    for (id, vehicle, road) in [
        ("step/simulation_10ms_linear", &linear, RoadParams::default()),
        ("step/simulation_10ms_opencrg_linear", &linear, belgian_block()),
        ("step/simulation_10ms_linear_cam", &linear_cam, RoadParams::default()),
        ("step/simulation_10ms_opencrg_linear_cam", &linear_cam, belgian_block()),
    ] {
        let mut sim = Simulation::new(vehicle, &road, H, 0.0, DEFAULT_SPEED, 0.0).unwrap();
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
    bench_envelope_generation(&mut g);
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
        // The heights as looked up before the stencils were advanced: every stencil afresh, at both wheels (bit-identical, tests/road.rs).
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

/// Metres driven by a first instance in `step/envelope_generation_*`.
const GENERATION_RUN: f64 = 100.0;

/// `step/envelope_generation_*`: a first instance (the shared envelope blocks emptied) drives
/// [`GENERATION_RUN`] m, its heights read every 0.5 m, so nearly all of its time makes the cam's w; per metre.
fn bench_envelope_generation(g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>) {
    let vehicle = VehicleParams::default();
    let cam = vehicle.tandem_cam();
    g.throughput(Throughput::Elements(GENERATION_RUN as u64));
    for (id, params) in [
        ("step/envelope_generation_spectral", RoadParams::default()),
        ("step/envelope_generation_opencrg", belgian_block()),
    ] {
        // The spectral segments warm (they are the point contact's cost too); only w is made afresh.
        Road::new(&params, vehicle.wheelbase()).unwrap().heights(GENERATION_RUN, 0.0);
        // What one instance holds for the cam then (its share of the store's w and the profile it sampled), bytes:
        // the road's samples with the cam less those without.
        let held = |envelope| {
            let mut road = Road::new(&params, vehicle.wheelbase()).unwrap();
            road.set_envelope(envelope);
            road.heights(GENERATION_RUN, 0.0);
            road.cached_samples()
        };
        let bytes = ((held(Some(cam)) - held(None)) * 8) as f64;
        SAMPLES
            .lock()
            .unwrap()
            .insert(if id.ends_with("spectral") { "memory/spectral" } else { "memory/opencrg" }, vec![bytes]);
        g.bench_function(&id[5..], |b| {
            b.iter_custom(|iters| {
                let mut total = std::time::Duration::ZERO;
                for _ in 0..iters {
                    clear_shared_envelopes();
                    let start = Instant::now();
                    let mut road = Road::new(&params, vehicle.wheelbase()).unwrap();
                    road.set_envelope(Some(cam));
                    let mut x = 0.0;
                    while x <= GENERATION_RUN {
                        black_box(road.heights(black_box(x), 0.0));
                        x += 0.5;
                    }
                    total += start.elapsed();
                }
                record(id, iters, GENERATION_RUN as u64, total)
            })
        });
    }
}

/// The OpenCRG road on the shipped Belgian block, track v = 0, repeated end to end.
pub(super) fn belgian_block() -> RoadParams {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = crg::BorderMode::Repeat;
    p.crg
        .load(std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/resources/opencrg/belgian_block.crg")))
        .unwrap();
    p
}
