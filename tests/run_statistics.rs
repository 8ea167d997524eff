//! Run statistics (`stats.X.rms|min|max`): the figures the FMU takes at every internal grid point of the comfort
//! window equal those of the same run's 1 ms samples read one by one (RMS to rounding, least and greatest value
//! exactly), whether the run is taken in one communication step, in 1 ms steps or in odd steps; and through the C API
//! they are carried by FMU states (set and serialized), reset by `fmi2Reset`, and read 0 as a rate.

mod common;
use common::vr;

use std::ffi::CString;
use std::ptr::{null, null_mut};

use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::{fmi2Component, fmi2FMUstate, fmi2Status, fmi2Type};
use vehicle_ride::fmi2::Model;
use vehicle_ride::fmu::RideModel;
use vehicle_ride::ride::{Figure, RoadClass, RoadParams, Signal, Simulation, VehicleParams, STATISTICS_SIGNALS};

const H: f64 = 0.001;
const FIGURES: [Figure; 3] = [Figure::Rms, Figure::Min, Figure::Max];

/// The figures of each signal from the samples, as `[rms, min, max]`, and the number of samples.
fn figures_of(samples: &[Vec<f64>]) -> (Vec<[f64; 3]>, usize) {
    let n = samples.first().map_or(0, Vec::len);
    let figures = samples
        .iter()
        .map(|s| {
            let sum2: f64 = s.iter().map(|y| y * y).sum();
            let min = s.iter().copied().fold(f64::INFINITY, f64::min);
            let max = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            [(sum2 / n as f64).sqrt(), min, max]
        })
        .collect();
    (figures, n)
}

/// A run of `seconds` read at every grid point: the samples of the statistics' signals from `comfort_start` on.
fn sampled_run(p: &VehicleParams, road: &RoadParams, speed: f64, comfort_start: f64, seconds: f64) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(p, road, H, 0.0, speed, 0.0).unwrap();
    sim.set_comfort_start(comfort_start).unwrap();
    let mut samples = vec![Vec::new(); STATISTICS_SIGNALS.len()];
    let steps = (seconds / H).round() as u64;
    for k in 1..=steps {
        sim.advance_to(k as f64 * H);
        if sim.time() >= comfort_start - 1e-9 {
            for (s, signal) in samples.iter_mut().zip(STATISTICS_SIGNALS) {
                s.push(sim.output(signal));
            }
        }
    }
    samples
}

/// The run's own figures after reaching `seconds` through the communication points `points` (then `seconds`).
fn run_figures(
    p: &VehicleParams,
    road: &RoadParams,
    speed: f64,
    comfort_start: f64,
    seconds: f64,
    points: impl Iterator<Item = f64>,
) -> (Vec<[f64; 3]>, u64, Simulation) {
    let mut sim = Simulation::new(p, road, H, 0.0, speed, 0.0).unwrap();
    sim.set_comfort_start(comfort_start).unwrap();
    for t in points.take_while(|t| *t < seconds) {
        sim.advance_to(t);
    }
    sim.advance_to(seconds);
    let stats = sim.run_statistics();
    let figures = (0..STATISTICS_SIGNALS.len()).map(|i| FIGURES.map(|f| stats.figure(i, f))).collect();
    (figures, stats.count(), sim)
}

/// The sum of n squares in f64 is within n·ε of the exact one (the run's compensated sum within 2ε), so the RMS
/// within n·ε/2 + a few ε of each other.
fn assert_rms_close(a: f64, b: f64, n: usize, what: &str) {
    let tol = (n as f64 * 0.5 + 4.0) * f64::EPSILON * a.abs().max(b.abs());
    assert!((a - b).abs() <= tol, "{what}: RMS {a} against {b} (tolerance {tol:e})");
}

fn check_case(
    name: &str,
    p: &VehicleParams,
    road: &RoadParams,
    speed: f64,
    comfort_start: f64,
    seconds: f64,
) -> Simulation {
    let (expected, n) = figures_of(&sampled_run(p, road, speed, comfort_start, seconds));
    let expected_count = ((seconds - comfort_start) / H).round() as usize + usize::from(comfort_start > 0.0);
    assert_eq!(n, expected_count, "{name}: samples from {comfort_start} s on");
    // One communication step for the whole run: the same grid points, so the extremes are the same bits.
    let (one, count, sim) = run_figures(p, road, speed, comfort_start, seconds, std::iter::empty());
    assert_eq!(count as usize, n, "{name}: one step takes every grid point");
    for (i, signal) in STATISTICS_SIGNALS.iter().enumerate() {
        let what = format!("{name}, {signal:?}, one step");
        assert_rms_close(one[i][0], expected[i][0], n, &what);
        assert_eq!(one[i][1].to_bits(), expected[i][1].to_bits(), "{what}: min");
        assert_eq!(one[i][2].to_bits(), expected[i][2].to_bits(), "{what}: max");
    }
    // Odd communication steps (17.3 ms, between grid points): a grid point reached through a partial step is the
    // same exact solution, rounded along another path, so within rounding of the signal's range: a few ε per step
    // (measured: at most 4.1e-12 of the range over 9501 steps, 2·n·ε).
    let tol = 16.0 * n as f64 * f64::EPSILON;
    let odd = (1..).map(|k| k as f64 * 0.0173);
    let (split, count, _) = run_figures(p, road, speed, comfort_start, seconds, odd);
    assert_eq!(count as usize, n, "{name}: odd steps take every grid point once");
    for (i, signal) in STATISTICS_SIGNALS.iter().enumerate() {
        let scale = expected[i][1].abs().max(expected[i][2].abs()).max(f64::MIN_POSITIVE);
        for (k, f) in FIGURES.iter().enumerate() {
            let (a, b) = (split[i][k], expected[i][k]);
            assert!((a - b).abs() <= tol * scale, "{name}, {signal:?}, odd steps, {f:?}: {a} against {b}");
        }
    }
    sim
}

#[test]
fn statistics_equal_those_of_the_1ms_samples_on_the_default_road() {
    let sim = check_case("default", &VehicleParams::default(), &RoadParams::default(), 60.0 / 3.6, 0.0, 20.0);
    let stats = sim.run_statistics();
    // Premise: every signal moves (a figure that stayed 0 would prove nothing).
    for (i, signal) in STATISTICS_SIGNALS.iter().enumerate().take(STATISTICS_SIGNALS.len() - 2) {
        assert!(stats.figure(i, Figure::Max) > stats.figure(i, Figure::Min), "{signal:?} moves");
    }
}

/// A rough road at speed: tyres leave the road (the tyre loads are floored at minus the static loads, as their
/// outputs are) and the stops engage, so the stop forces have figures too; counted from 2.5 s.
#[test]
fn statistics_equal_those_of_the_1ms_samples_with_lift_off_and_stops() {
    let road = RoadParams { class: RoadClass::E, ..RoadParams::default() };
    let p = VehicleParams::default();
    let sim = check_case("rough", &p, &road, 25.0, 2.5, 12.0);
    assert!(sim.lift_off_count() > 0 && sim.stop_contact_count() > 0, "premise: lift-off and stops");
    let stats = sim.run_statistics();
    let statics = p.static_axle_loads();
    let front_load = STATISTICS_SIGNALS.iter().position(|s| *s == Signal::FrontTireLoad).unwrap();
    assert_eq!(stats.figure(front_load, Figure::Min), -statics[0], "a tyre in the air carries no load");
    let stop = STATISTICS_SIGNALS.iter().position(|s| *s == Signal::FrontStopForce).unwrap();
    assert!(stats.figure(stop, Figure::Rms) > 0.0, "premise: the front stop engaged in the window");
}

// -------------------------------------------------------------------------------------------------------------
// Through the C API
// -------------------------------------------------------------------------------------------------------------

const OK: fmi2Status = fmi2Status::fmi2OK;

/// Every `stats.*` name, in the order of [`STATISTICS_SIGNALS`] and rms, min, max.
fn statistics_names() -> Vec<String> {
    let names: Vec<String> =
        RideModel::variables().iter().map(|v| v.name.to_string()).filter(|n| n.starts_with("stats.")).collect();
    assert_eq!(names.len(), 3 * STATISTICS_SIGNALS.len(), "three figures per signal: {names:?}");
    names
}

struct Fmu(fmi2Component);

impl Fmu {
    fn new() -> Self {
        let guid = CString::new(RideModel::guid()).unwrap();
        let c =
            unsafe { fmi2Instantiate(c"s".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0) };
        assert!(!c.is_null());
        let f = Fmu(c);
        f.init();
        f
    }

    fn init(&self) {
        assert_eq!(unsafe { fmi2SetupExperiment(self.0, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.0) }, OK);
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.0) }, OK);
    }

    fn step(&self, t: f64, h: f64) {
        let s = unsafe { fmi2DoStep(self.0, t, h, 1) };
        assert!(s == OK || s == fmi2Status::fmi2Warning, "{s:?}");
    }

    fn reals(&self, names: &[String]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let mut v = vec![0.0; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.0, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) }, OK);
        v
    }

    fn statistics(&self) -> Vec<u64> {
        self.reals(&statistics_names()).iter().map(|v| v.to_bits()).collect()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}

/// Through the C API: one fmi2DoStep over 5 s gives the figures of the outputs read after each of 5000 steps of 1 ms.
#[test]
fn one_do_step_gives_the_figures_of_the_1ms_outputs() {
    let names = statistics_names();
    let outputs: Vec<String> =
        names.iter().step_by(3).map(|n| n["stats.".len()..n.len() - ".rms".len()].to_string()).collect();
    let stepped = Fmu::new();
    let mut samples = vec![Vec::new(); outputs.len()];
    for k in 0..5000 {
        stepped.step(k as f64 * H, H);
        for (s, y) in samples.iter_mut().zip(stepped.reals(&outputs)) {
            s.push(y);
        }
    }
    let (expected, n) = figures_of(&samples);
    let whole = Fmu::new();
    whole.step(0.0, 5.0);
    let got = whole.reals(&names);
    for (i, output) in outputs.iter().enumerate() {
        assert_rms_close(got[3 * i], expected[i][0], n, output);
        assert_eq!(got[3 * i + 1], expected[i][1], "{output}: min");
        assert_eq!(got[3 * i + 2], expected[i][2], "{output}: max");
    }
    assert_eq!(stepped.statistics(), whole.statistics(), "the figures do not depend on the communication step");
}

/// A state taken mid-run, set back (and through its serialized bytes) continues to the same figures, bit for bit.
#[test]
fn statistics_are_carried_by_fmu_states() {
    let a = Fmu::new();
    a.step(0.0, 3.0);
    let at_saved = a.statistics();
    let mut saved: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(a.0, &mut saved) }, OK);
    a.step(3.0, 3.0);
    let later = a.statistics();
    assert_ne!(later, at_saved, "premise: the figures change after the saved point");
    assert_eq!(unsafe { fmi2SetFMUstate(a.0, saved) }, OK);
    assert_eq!(a.statistics(), at_saved);
    a.step(3.0, 3.0);
    assert_eq!(a.statistics(), later);
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(a.0, saved, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(a.0, saved, bytes.as_mut_ptr().cast(), size) }, OK);
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(a.0, bytes.as_ptr().cast(), size, &mut restored) }, OK);
    let b = Fmu::new();
    assert_eq!(unsafe { fmi2SetFMUstate(b.0, restored) }, OK);
    assert_eq!(b.statistics(), at_saved);
    b.step(3.0, 3.0);
    assert_eq!(b.statistics(), later);
    unsafe {
        assert_eq!(fmi2FreeFMUstate(a.0, &mut saved), OK);
        assert_eq!(fmi2FreeFMUstate(a.0, &mut restored), OK);
    }
}

/// fmi2Reset forgets the figures: 0 before the first grid point, then those of a fresh instance.
#[test]
fn reset_starts_the_statistics_afresh() {
    let a = Fmu::new();
    a.step(0.0, 2.0);
    assert!(a.reals(&statistics_names()).iter().any(|v| *v != 0.0), "premise: figures after a run");
    assert_eq!(unsafe { fmi2Reset(a.0) }, OK);
    a.init();
    assert!(a.reals(&statistics_names()).iter().all(|v| *v == 0.0), "no samples yet");
    let b = Fmu::new();
    a.step(0.0, 1.5);
    b.step(0.0, 1.5);
    assert_eq!(a.statistics(), b.statistics());
}

/// The figures change only at grid points: their output derivatives are 0.
#[test]
fn statistics_read_zero_as_rates() {
    let a = Fmu::new();
    a.step(0.0, 1.0);
    let vrs: Vec<u32> = statistics_names().iter().map(|n| vr(n)).collect();
    let orders = vec![1; vrs.len()];
    let mut d = vec![1.0; vrs.len()];
    let s = unsafe { fmi2GetRealOutputDerivatives(a.0, vrs.as_ptr(), vrs.len(), orders.as_ptr(), d.as_mut_ptr()) };
    assert_eq!(s, OK);
    assert!(d.iter().all(|v| *v == 0.0), "{d:?}");
}
