//! The OpenCRG road in VehicleRide: the shipped Belgian block read through the FMU's resources, the wheels'
//! heights equal the reader's track at u = uStart + distance (rear a wheelbase behind; bit for bit, in every border
//! mode, whatever each wheel's cursor remembers), a copied or serialized run
//! continues bit for bit, and a CRG ride equals the same heights fed through the External road within rounding.
mod common;
use common::vr;

use std::path::PathBuf;

use vehicle_ride::fmi2::instance::InstantiateArgs;
use vehicle_ride::fmi2::types::fmi2Type;
use vehicle_ride::fmi2::{Instance, Model, NoLog, Status};
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::tyre::Enveloping;
use vehicle_ride::ride::{Generator, Road, RoadParams, Simulation, VehicleParams};

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("resources")
}

fn belgian_block() -> PathBuf {
    resources().join("opencrg/belgian_block.crg")
}

fn instance(resource_location: Option<String>) -> Box<Instance<RideModel>> {
    Instance::<RideModel>::instantiate(InstantiateArgs {
        instance_name: Ok("opencrg"),
        fmu_type: fmi2Type::fmi2CoSimulation,
        guid: Ok(RideModel::guid()),
        resource_location,
        callbacks: None,
        visible: false,
        logging_on: false,
    })
    .expect("instantiate")
}

fn start(i: &mut Instance<RideModel>) -> Status {
    assert_eq!(i.set_integer(Ok(&[vr("road.generator")]), Ok(&[5])), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    i.exit_initialization_mode()
}

fn get(i: &mut Instance<RideModel>, name: &str) -> f64 {
    let mut v = [0.0];
    assert_eq!(i.get_real(Ok(&[vr(name)]), Ok(&mut v)), Status::Ok);
    v[0]
}

/// The reader's own track, for the expected heights.
fn track(v: f64) -> crg::Track {
    crg::read_path(&belgian_block(), crg::Keep::Track(v)).unwrap().track(v).unwrap()
}

#[test]
fn the_wheels_drive_the_shipped_belgian_block() {
    let location = format!("file://{}", resources().display());
    let mut i = instance(Some(location));
    assert_eq!(i.set_real(Ok(&[vr("road.crg.v")]), Ok(&[0.5])), Status::Ok);
    assert_eq!(i.set_integer(Ok(&[vr("road.crg.borderModeCode")]), Ok(&[2])), Status::Ok);
    assert_eq!(start(&mut i), Status::Ok);
    let t = track(0.5);
    let wheelbase = VehicleParams::default().wheelbase();
    let speed = get(&mut i, "vehicle.speed");
    for k in 0..100 {
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01, true), Status::Ok);
        // distance = speed · t; the wheel is on the track at u = 730 m + distance, Repeat beyond 740 m
        let x = speed * (k + 1) as f64 * 0.01;
        if (x / 10.0 - (x / 10.0).round()).abs() < 1e-9 {
            continue; // the seam of the repeated block: which side is a matter of rounding
        }
        let front = t.height(730.0 + x, crg::BorderMode::Repeat);
        let rear = t.height(730.0 + x - wheelbase, crg::BorderMode::Repeat);
        assert!((get(&mut i, "road.front.height") - front).abs() < 1e-12, "step {k}");
        assert!((get(&mut i, "road.rear.height") - rear).abs() < 1e-12, "step {k}");
    }
}

/// Initialises `i` as [`start`] does, and returns the sentence the refused fmi2ExitInitializationMode logs: the
/// model's error (the layer logs it as `fmi2ExitInitializationMode: <sentence>`), read from a copy of the model.
fn refusal(i: &mut Instance<RideModel>) -> String {
    assert_eq!(i.set_integer(Ok(&[vr("road.generator")]), Ok(&[5])), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let experiment = *i.experiment().expect("set up");
    let sentence = i.model().clone().exit_initialization(&experiment, &mut NoLog).expect_err("refused").message;
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    sentence
}

#[test]
fn a_resources_name_without_a_resource_location_is_refused_and_an_absolute_path_works() {
    let mut i = instance(None);
    assert_eq!(
        refusal(&mut i),
        "road.crg.file = \"opencrg/belgian_block.crg\" names a file in the FMU's resources folder, but there is none: \
         the importer passed no resource location (fmuResourceLocation = NULL); give an absolute path instead."
    );
    let mut i = instance(None);
    let path = belgian_block().display().to_string();
    assert_eq!(i.set_string(Ok(&[vr("road.crg.file")]), Ok(vec![path.as_str()])), Status::Ok);
    assert_eq!(start(&mut i), Status::Ok);
    // a track outside the data in v, a uStart outside it and a missing file are refused at initialisation, each
    // in a sentence naming the file or the variable, the value and the data's range (from the reader's header)
    let header = crg::read_path(&belgian_block(), crg::Keep::Track(0.0)).unwrap().header;
    let (v0, v1) = (header.section_v[0], header.section_v[header.section_v.len() - 1]);
    assert!(v1 < 1.8, "the premise: v = 1.8 m lies beyond the data ({v0} … {v1} m)");
    let refused = [
        ("road.crg.v", 1.8, format!("road.crg.v = 1.8 m lies outside the data of {path} in v ({v0} … {v1} m).")),
        (
            "road.crg.uStart",
            740.5,
            format!("road.crg.uStart = 740.5 m lies outside the data of {path} (u 730 … 740 m)."),
        ),
    ];
    for (name, value, sentence) in refused {
        let mut i = instance(None);
        assert_eq!(i.set_string(Ok(&[vr("road.crg.file")]), Ok(vec![path.as_str()])), Status::Ok);
        assert_eq!(i.set_real(Ok(&[vr(name)]), Ok(&[value])), Status::Ok);
        assert_eq!(refusal(&mut i), sentence, "{name} = {value}");
    }
    let mut i = instance(None);
    assert_eq!(i.set_string(Ok(&[vr("road.crg.file")]), Ok(vec!["/nonexistent/road.crg"])), Status::Ok);
    assert_eq!(refusal(&mut i), "road.crg.file: OpenCRG file '/nonexistent/road.crg': does not exist.");
}

fn crg_params(border: crg::BorderMode) -> RoadParams {
    let mut p = RoadParams { generator: Generator::OpenCrg, ..RoadParams::default() };
    p.crg.border = border;
    p.crg.load(&belgian_block()).unwrap();
    p
}

#[test]
fn a_copied_or_serialized_run_continues_bit_for_bit() {
    let vehicle = VehicleParams::default();
    let mut sim =
        Simulation::new(&vehicle, &crg_params(crg::BorderMode::Reflect), 0.001, 0.0, 50.0 / 3.6, 0.0).unwrap();
    // Reflect by hand: the block (730 … 740 m) mirrored at its ends, period 20 m; inside it the reader's heights
    let block = track(0.0);
    let mirrored = |u: f64| {
        let x = (u - 730.0).rem_euclid(20.0);
        730.0 + if x > 10.0 { 20.0 - x } else { x }
    };
    let wheelbase = vehicle.wheelbase();
    let (mut mirrored_steps, mut off_repeat, mut off_keep) = (0, 0.0f64, 0.0f64);
    sim.advance_to(0.5);
    let mut copy = sim.clone();
    let bytes = postcard::to_allocvec(&sim).unwrap();
    let mut restored: Simulation = postcard::from_bytes(&bytes).unwrap();
    for k in 1..=1500 {
        let t = 0.5 + k as f64 * 0.001;
        sim.advance_to(t);
        copy.advance_to(t);
        restored.advance_to(t);
        let a = sim.outputs().map(f64::to_bits);
        assert_eq!(a, copy.outputs().map(f64::to_bits), "t = {t}");
        assert_eq!(a, restored.outputs().map(f64::to_bits), "t = {t}");
        // the road it drove is Reflect's: front at 730 m + distance, rear a wheelbase behind
        let front = 730.0 + sim.distance();
        let heights = sim.road_heights();
        for (wheel, u) in [(0, front), (1, front - wheelbase)] {
            let expected = block.height(mirrored(u), crg::BorderMode::Keep);
            assert!((heights[wheel] - expected).abs() < 1e-12, "wheel {wheel} at u = {u} m, t = {t}");
        }
        if (front - 730.0).rem_euclid(20.0) > 10.0 {
            mirrored_steps += 1;
        }
        off_repeat = off_repeat.max((heights[0] - block.height(front, crg::BorderMode::Repeat)).abs());
        off_keep = off_keep.max((heights[0] - block.height(front, crg::BorderMode::Keep)).abs());
    }
    // the premise: the run reached the mirrored half (740 … 750 m driven backwards), where Repeat and Keep differ
    assert!(mirrored_steps > 100 && off_repeat > 1e-3 && off_keep > 1e-3, "{mirrored_steps} {off_repeat} {off_keep}");
}

#[test]
fn a_crg_ride_equals_the_same_heights_through_external() {
    // 10 m/s and 1 ms steps: the front wheel moves one 1 cm grid spacing per step, the wheelbase (2.6 m) is 260
    // of them, so External's records lie on the grid; the input runs linearly (its derivative set) to the next
    // grid height, the same first-order hold in time as the CRG road. External's input is the height the tyre
    // sees, unfiltered: the CRG road's tyre is the point contact here.
    let mut vehicle = VehicleParams::default();
    vehicle.tire.enveloping = Enveloping::PointContact;
    let (h, speed) = (0.001, 10.0);
    // Keep: behind the start the rear wheel sees z(730 m), as External's rear sees its first record
    let border = crg::BorderMode::Keep;
    let t = track(0.0);
    let z = |k: usize| t.height(730.0 + k as f64 * speed * h, border);
    let mut crg_sim = Simulation::new(&vehicle, &crg_params(border), h, 0.0, speed, z(0)).unwrap();
    let external = RoadParams { generator: Generator::External, ..RoadParams::default() };
    let mut ext_sim = Simulation::new(&vehicle, &external, h, 0.0, speed, z(0)).unwrap();
    let (mut worst, mut worst_height) = (0.0f64, 0.0f64);
    assert_eq!(crg_sim.road_heights().map(f64::to_bits), ext_sim.road_heights().map(f64::to_bits));
    // 1.6 s: both wheels across the whole 10 m block
    for k in 0..1600 {
        ext_sim.set_height_input(z(k)).unwrap();
        ext_sim.set_height_rate((z(k + 1) - z(k)) / h).unwrap();
        let target = (k + 1) as f64 * h;
        crg_sim.advance_to(target);
        ext_sim.advance_to(target);
        let (a, b) = (crg_sim.outputs(), ext_sim.outputs());
        for (s, (x, y)) in a.iter().zip(&b).enumerate() {
            let d = (x - y).abs() / (1.0 + x.abs());
            worst = worst.max(d);
            assert!(d < 1e-8, "signal {s} at t = {target}: {x} vs {y}");
        }
        let (hc, he) = (crg_sim.road_heights(), ext_sim.road_heights());
        // the input's ramp over one step, (z₁ − z₀)/h · (t − t₀), rounds at about 1e-14 m
        worst_height = worst_height.max((hc[0] - he[0]).abs()).max((hc[1] - he[1]).abs());
        assert!(
            (hc[0] - he[0]).abs() < 1e-12 && (hc[1] - he[1]).abs() < 1e-12,
            "heights at step {k}: {hc:?} vs {he:?}"
        );
    }
    eprintln!("largest relative difference of any output: {worst:e}; of a wheel's height: {worst_height:e} m");
}

#[test]
fn both_wheels_see_the_tracks_heights_bit_for_bit() {
    // each wheel keeps its own place on the repeated block: the pair per step equals two lookups afresh
    let wheelbase = VehicleParams::default().wheelbase();
    let t = track(0.0);
    for border in [crg::BorderMode::Repeat, crg::BorderMode::Reflect, crg::BorderMode::Keep, crg::BorderMode::Zero] {
        let mut road = Road::new(&crg_params(border), wheelbase).unwrap();
        let mut fresh = road.clone();
        // 60 km/h at 1 ms for 1.2 km, then a restart 3 km on and a step back (the lookups never assume order)
        let dx = 60.0 / 3.6 * 0.001;
        let xs = (0..72_000).map(|k| k as f64 * dx).chain([3000.0, 2999.5, 10.0]);
        for x in xs {
            // the rear wheel at uStart + (x − wheelbase), rounded as the road rounds it
            let want = [t.height(730.0 + x, border), t.height(730.0 + (x - wheelbase), border)].map(f64::to_bits);
            assert_eq!(road.heights(x, 0.0).map(f64::to_bits), want, "{border:?} at x = {x}");
            assert_eq!([fresh.profile(x), fresh.profile(x - wheelbase)].map(f64::to_bits), want, "{border:?}");
        }
    }
}
