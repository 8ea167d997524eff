//! What a curved damper (docs/model/dampers.md) costs on a rough drive: the default model (tyre contact, stops, linear damper)
//! against the same with r = 2.5, vk = 0.1 m/s, h = 0.4 on both axles, on the same road, printing wall time per
//! internal step, the modes built (each one matrix exponential and its caches), the damper switches and the
//! contact events. Figures are printed, never asserted.
//!
//!   cargo run --release --example damper_drive [-- --seconds S] [--class C] [--kmh V] [--repeat N]
//!
//! The machine may be shared: `--repeat N` runs each drive N times and prints the fastest.
use std::time::Instant;

use vehicle_ride::ride::{DamperCurve, RoadClass, RoadParams, Simulation, VehicleParams};

const H: f64 = 0.001;
const COMM: f64 = 0.01;

struct Drive {
    wall: f64,
    steps: u64,
    modes: usize,
    damper_switches: u64,
    lift_offs: u64,
    stop_contacts: u64,
    /// FNV-1a over the bits of all signals at every communication point: equal means bit-identical runs.
    fingerprint: u64,
}

fn drive(p: &VehicleParams, road: &RoadParams, kmh: f64, seconds: f64) -> Drive {
    let mut sim = Simulation::new(p, road, H, 0.0, kmh / 3.6, 0.0).expect("valid settings");
    let n = (seconds / COMM).round() as u64;
    let mut fingerprint = 0xcbf2_9ce4_8422_2325_u64;
    let start = Instant::now();
    for k in 1..=n {
        sim.advance_to(k as f64 * COMM);
        sim.take_events();
        for v in sim.outputs() {
            fingerprint = (fingerprint ^ v.to_bits()).wrapping_mul(0x100_0000_01b3);
        }
    }
    Drive {
        wall: start.elapsed().as_secs_f64(),
        steps: (seconds / H).round() as u64,
        modes: sim.modes_built(),
        damper_switches: sim.damper_switch_count(),
        lift_offs: sim.lift_off_count(),
        stop_contacts: sim.stop_contact_count(),
        fingerprint,
    }
}

fn main() {
    let (mut seconds, mut kmh, mut repeat) = (600.0, 60.0, 1);
    let mut class = RoadClass::C;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--seconds" => seconds = value().parse().expect("--seconds S"),
            "--kmh" => kmh = value().parse().expect("--kmh V"),
            "--repeat" => repeat = value().parse().expect("--repeat N"),
            "--class" => {
                let c = value();
                class = [RoadClass::A, RoadClass::B, RoadClass::C, RoadClass::D, RoadClass::E]
                    ["ABCDE".find(c.as_str()).expect("--class A … E")];
            }
            _ => panic!("usage: damper_drive [--seconds S] [--class A…E] [--kmh V] [--repeat N]"),
        }
    }
    let road = RoadParams { class, ..RoadParams::default() };
    let linear = VehicleParams::default();
    let curve = DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 };
    let curved = VehicleParams { dampers: [curve; 2], ..VehicleParams::default() };
    println!("{seconds} s on class {class:?} at {kmh} km/h, 1 ms internal step, {COMM} s communication step");
    let mut base_ns = f64::NAN;
    for (name, p) in [("linear damper", &linear), ("r 2.5, vk 0.1, h 0.4", &curved)] {
        let runs: Vec<Drive> = (0..repeat).map(|_| drive(p, &road, kmh, seconds)).collect();
        let d = runs.into_iter().min_by(|a, b| a.wall.total_cmp(&b.wall)).expect("at least one run");
        let ns = d.wall / d.steps as f64 * 1e9;
        if base_ns.is_nan() {
            base_ns = ns;
        }
        let per_switch = if d.damper_switches > 0 {
            format!(
                ", {:.0} ns per damper switch over the linear damper",
                (ns - base_ns) * d.steps as f64 / d.damper_switches as f64
            )
        } else {
            String::new()
        };
        println!(
            "{name:>22}: {:.3} s wall, {ns:.0} ns/step, {} modes built, {} damper switches ({:.1}/s), {} lift-offs, \
             {} stop contacts{per_switch}; fingerprint {:016x}",
            d.wall,
            d.modes,
            d.damper_switches,
            d.damper_switches as f64 / seconds,
            d.lift_offs,
            d.stop_contacts,
            d.fingerprint
        );
    }
}
