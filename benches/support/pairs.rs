//! `pairs/*`: the tandem cam's cost per internal step against the point contact's, as the ratio of two runs
//! taken in turn, many times (contact and stops off, Spectral and the Belgian block). The machine's drift moves both
//! runs of a pair alike, so the ratios' median holds where two benchmarks' medians, minutes apart, do not.
//! `pairs/cam_spectral_store`: the same for a second cam instance a run behind the first on the same road, which
//! reads w from the process's store (as a study's drives after the first on each road do) instead of making it.
use std::time::Instant;

use vehicle_ride::fmu::DEFAULT_SPEED;
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{RoadParams, Simulation, VehicleParams};

use super::step::belgian_block;
use super::{COMM, H, SAMPLES};

/// Communication steps per run of a pair: 10 s, 10 000 internal steps, 167 m of new road at the default speed (in
/// runs ten times shorter the other run's data evicts the cam's from the caches, and the Belgian block's ratio rises).
const RUN_STEPS: u64 = 1000;

pub(super) fn bench_pairs(pairs: usize) {
    let mut point = VehicleParams::default();
    point.limits.unilateral_contact = false;
    point.limits.stops = false;
    point.tire.enveloping = Enveloping::PointContact;
    let mut cam = point.clone();
    cam.tire.enveloping = Enveloping::TandemCam;
    let cases = [
        ("pairs/cam_spectral", RoadParams::default(), false),
        ("pairs/cam_spectral_store", RoadParams::default(), true),
        ("pairs/cam_opencrg", belgian_block(), false),
    ];
    for (id, road, from_store) in cases {
        let new = |v: &VehicleParams| Simulation::new(v, &road, H, 0.0, DEFAULT_SPEED, 0.0).unwrap();
        let mut runs = [(new(&point), 0u64), (new(&cam), 0u64)];
        // The instance that makes w, a run ahead of the timed one (which then finds every block in the store).
        let mut leader = from_store.then(|| (new(&cam), 0u64));
        for (sim, k) in runs.iter_mut().chain(leader.as_mut()) {
            run(sim, k, 2 * RUN_STEPS);
        }
        let mut ratios = Vec::with_capacity(pairs);
        for n in 0..pairs {
            if let Some((sim, k)) = leader.as_mut() {
                run(sim, k, RUN_STEPS);
            }
            // Each order half the time, so that what the first run leaves in the caches favours neither.
            let first = n % 2;
            let t_first = run(&mut runs[first].0, &mut runs[first].1, RUN_STEPS);
            let t_second = run(&mut runs[1 - first].0, &mut runs[1 - first].1, RUN_STEPS);
            let (t_point, t_cam) = if first == 0 { (t_first, t_second) } else { (t_second, t_first) };
            ratios.push(t_cam / t_point);
        }
        SAMPLES.lock().unwrap().insert(id, ratios);
    }
}

/// `steps` communication steps of `sim` from communication point `k` on (which it advances), in seconds.
fn run(sim: &mut Simulation, k: &mut u64, steps: u64) -> f64 {
    let start = Instant::now();
    for _ in 0..steps {
        *k += 1;
        std::hint::black_box(sim.advance_to(*k as f64 * COMM));
    }
    start.elapsed().as_secs_f64()
}
