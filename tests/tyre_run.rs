//! The enveloping tyre in a run: the tyre spring sees q_eff (the cams on the road itself, rear a wheelbase behind),
//! the road outputs stay the raw road, a state copied or serialized mid-cleat continues bit for bit, and the
//! results do not depend on how the run is cut into communication steps.
use std::path::PathBuf;

use vehicle_ride::ride::road::{Generator, Road, RoadParams};
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{Simulation, VehicleParams};

fn belgian_block(border: crg::BorderMode) -> RoadParams {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = border;
    p.crg.load(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources/opencrg/belgian_block.crg")).unwrap();
    p
}

fn tandem() -> VehicleParams {
    let mut v = VehicleParams::default();
    v.tire.enveloping = Enveloping::TandemCam;
    v
}

/// The cam's contour, written out: b (1 − (1 − (|ξ|/a)^c)^(1/c)).
fn rise(a: f64, b: f64, c: f64, xi: f64) -> f64 {
    b * (1.0 - (1.0 - (xi.abs() / a).powf(c)).powf(1.0 / c))
}

#[test]
fn the_tyres_see_the_cams_on_the_road_and_the_road_outputs_stay_the_road() {
    let vehicle = tandem();
    let road = belgian_block(crg::BorderMode::Repeat);
    let track = road.crg.track.clone().unwrap();
    let mut sim = Simulation::new(&vehicle, &road, 0.001, 0.0, 30.0 / 3.6, 0.0).unwrap();
    let mut point = Simulation::new(&VehicleParams::default(), &road, 0.001, 0.0, 30.0 / 3.6, 0.0).unwrap();
    let cams = vehicle.tandem_cam();
    let (a, b, c) = (cams.cam.a, cams.cam.b, cams.cam.c);
    let wheelbase = vehicle.wheelbase();
    let mut differs: f64 = 0.0;
    for k in 1..=400 {
        let t = k as f64 * 0.005;
        sim.advance_to(t);
        point.advance_to(t);
        // The road outputs are the point-contact run's, to the bit.
        assert_eq!(sim.road_heights().map(f64::to_bits), point.road_heights().map(f64::to_bits), "t = {t}");
        let x = 730.0 + sim.distance();
        for (wheel, u) in [(0, x), (1, x - wheelbase)] {
            let q = |u: f64| track.height(u, crg::BorderMode::Repeat);
            // w by brute force: ξ on a 0.05 mm grid and at the track's cross sections (every 1 cm)
            let w = |y: f64| {
                let grid = (-6340..=6340).map(|i| i as f64 * 5e-5);
                let sections = ((y - a - 730.0) / 0.01).ceil() as i64..=((y + a - 730.0) / 0.01).floor() as i64;
                let vertices = sections.map(|m| 730.0 + m as f64 * 0.01 - y).filter(|xi| xi.abs() < a);
                grid.chain(vertices).map(|xi| q(y + xi) - rise(a, b, c, xi)).fold(f64::MIN, f64::max)
            };
            let half = cams.spacing[wheel] / 2.0;
            let expected = 0.5 * (w(u - half) + w(u + half));
            let got = sim.effective_heights()[wheel];
            assert!((got - expected).abs() < 1e-4, "wheel {wheel} at u = {u}: {got} vs {expected}");
            differs = differs.max((got - sim.road_heights()[wheel]).abs());
        }
    }
    // The premise: on the pavé the effective height is not the road's.
    assert!(differs > 2e-3, "{differs}");
}

#[test]
fn a_copied_or_serialized_run_continues_bit_for_bit_mid_cleat() {
    let mut sim =
        Simulation::new(&tandem(), &belgian_block(crg::BorderMode::Repeat), 0.001, 0.0, 40.0 / 3.6, 0.0).unwrap();
    sim.advance_to(0.7573);
    let mut copy = sim.clone();
    let bytes = postcard::to_allocvec(&sim).unwrap();
    let mut restored: Simulation = postcard::from_bytes(&bytes).unwrap();
    restored.validate().unwrap();
    for k in 1..=2000 {
        let t = 0.7573 + k as f64 * 0.001;
        sim.advance_to(t);
        copy.advance_to(t);
        restored.advance_to(t);
        let a = sim.outputs().map(f64::to_bits);
        assert_eq!(a, copy.outputs().map(f64::to_bits), "t = {t}");
        assert_eq!(a, restored.outputs().map(f64::to_bits), "t = {t}");
        assert_eq!(sim.effective_heights().map(f64::to_bits), restored.effective_heights().map(f64::to_bits));
        assert_eq!(sim.road_heights().map(f64::to_bits), restored.road_heights().map(f64::to_bits));
    }
    assert!(sim.lift_off_count() > 0 || sim.distance() > 20.0);
}

#[test]
fn the_communication_step_does_not_change_the_run() {
    for generator in [Generator::Spectral, Generator::OpenCrg] {
        let road = match generator {
            Generator::OpenCrg => belgian_block(crg::BorderMode::Repeat),
            g => RoadParams { generator: g, ..RoadParams::default() },
        };
        let make = || Simulation::new(&tandem(), &road, 0.001, 0.0, 60.0 / 3.6, 0.0).unwrap();
        let (mut fine, mut coarse) = (make(), make());
        let mut t = 0.0;
        // One run in 1 ms steps, the other in uneven steps that land between grid points; compared every 10 ms.
        for k in 1..=300 {
            let target = k as f64 * 0.01;
            while t < target - 1e-9 {
                t = (t + 0.00137).min(target);
                coarse.advance_to(t);
            }
            for j in 1..=10 {
                fine.advance_to((k - 1) as f64 * 0.01 + j as f64 * 0.001);
            }
            // To the rounding of the located switches (the point-contact run agrees to 1e-8 relative likewise).
            let (a, b) = (fine.outputs(), coarse.outputs());
            for (x, y) in a.iter().zip(b.iter()) {
                assert!((x - y).abs() <= 1e-6 * (1.0 + x.abs()), "{generator:?} t = {target}: {x} vs {y}");
            }
            // (the distance, summed over different steps, rounds differently: the road is sampled an ulp apart)
            for (x, y) in fine.effective_heights().iter().zip(coarse.effective_heights()) {
                assert!((x - y).abs() <= 1e-12, "{generator:?} t = {target}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn the_road_outputs_are_the_roads_own_heights_at_any_communication_point() {
    let (road_params, vehicle, h, v) = (RoadParams::default(), tandem(), 0.001, 60.0 / 3.6);
    let mut road = Road::new(&road_params, vehicle.wheelbase()).unwrap();
    let mut own = |x: f64| [road.profile(x), road.profile(x - vehicle.wheelbase())];
    let mut sim = Simulation::new(&vehicle, &road_params, h, 0.0, v, 0.0).unwrap();
    // Uneven steps of 1.37 ms on the 1 ms grid: most end inside a cell, every hundredth on a grid point.
    for k in 1..=3000 {
        let t = k as f64 * 0.00137;
        sim.advance_to(t);
        // On the straight line in time between the road's own heights at the cell's two grid points.
        let t0 = (t / h).floor() * h;
        let (before, after) = (own(sim.distance() - v * (t - t0)), own(sim.distance() + v * (t0 + h - t)));
        let got = sim.road_heights();
        for w in 0..2 {
            let line = before[w] + (after[w] - before[w]) * (t - t0) / h;
            assert!((got[w] - line).abs() <= 1e-12, "t = {t}, wheel {w}: {} m, the line {line} m", got[w]);
        }
    }
}
