//! Intermediate update and event mode (FMI 3.0) through the exported C API: one long fmi3DoStep with the
//! importer's callback reads, at every internal grid point, the values a run stepped at the grid (1 ms) has at the
//! same times, bit for bit; the road height set inside the callback acts as if set at a communication point there;
//! an early return the callback asks for stops at its grid point and the run continues exactly; and an importer in
//! event mode is told of the steps that hold a tyre or stop event, while the run stays that of one without it.

use std::ffi::{c_void, CString};
use std::ptr::null;

use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Model};
use fmi_cs::fmi3::types::fmi3Status::fmi3OK;
use fmi_cs::fmi3::types::*;
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;

const GRID: f64 = 0.001;
const EXTERNAL: i64 = 4;
const CLASS_E: i64 = 5;

fn vr(name: &str) -> u32 {
    fmi3_value_reference(RideModel::variable_named(name).unwrap())
}

fn real_outputs() -> Vec<u32> {
    RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .map(fmi3_value_reference)
        .collect()
}

fn read(c: fmi3Instance, vrs: &[u32]) -> Vec<f64> {
    let mut x = vec![f64::NAN; vrs.len()];
    assert_eq!(unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr(), x.len()) }, fmi3OK);
    x
}

/// The road height the tests drive the External road with, m; `bumpy`: 6 cm at 9 Hz, near wheel hop, where the
/// tyres leave the road.
fn height(bumpy: bool, t: f64) -> f64 {
    use std::f64::consts::PI;
    if bumpy {
        return 0.06 * (2.0 * PI * 9.0 * t).sin();
    }
    0.01 * (2.0 * PI * 1.3 * t).sin() + 0.004 * (2.0 * PI * 7.1 * t).cos()
}

/// What the importer's callback does, and what it saw.
#[derive(Default)]
struct Host {
    instance: fmi3Instance,
    outputs: Vec<u32>,
    /// (time, outputs, canReturnEarly) at each call.
    samples: Vec<(f64, Vec<f64>, bool)>,
    /// Set road.heightInput = height(t) at each call.
    drive_height: bool,
    bumpy: bool,
    /// Ask for an early return at the first call at or after this time.
    return_at: Option<f64>,
}

unsafe extern "C" fn on_update(
    env: fmi3InstanceEnvironment,
    time: f64,
    set_requested: bool,
    get_allowed: bool,
    finished: bool,
    can_return_early: bool,
    early_return_requested: *mut bool,
    early_return_time: *mut f64,
) {
    let host = unsafe { &mut *env.cast::<Host>() };
    assert!(get_allowed && set_requested && finished);
    let values = read(host.instance, &host.outputs);
    host.samples.push((time, values, can_return_early));
    // At grid points only, as the run stepped at the grid sets it (not at the event an early return stops at).
    if host.drive_height && (time / GRID - (time / GRID).round()).abs() < 1e-6 {
        let h = height(host.bumpy, time);
        assert_eq!(unsafe { fmi3SetFloat64(host.instance, &vr("road.heightInput"), 1, &h, 1) }, fmi3OK);
    }
    let ask = host.return_at.is_some_and(|t| time >= t - 1e-12);
    unsafe {
        *early_return_requested = ask;
        *early_return_time = time;
    }
    if ask {
        host.return_at = None;
    }
}

struct Setup {
    early_return: bool,
    event_mode: bool,
    external: bool,
    class_e: bool,
    bumpy: bool,
    stop: f64,
}

/// An instance in step mode (or, with event mode, after the event iteration after initialisation); with `host`, the
/// callback is given and every Real output is named in requiredIntermediateVariables.
fn instance(s: &Setup, host: Option<&mut Host>) -> fmi3Instance {
    let token = CString::new(RideModel::guid()).unwrap();
    let required: Vec<u32> = real_outputs().into_iter().chain([vr("road.heightInput")]).collect();
    let (env, callback, req): (*mut c_void, Option<fmi3IntermediateUpdateCallback>, &[u32]) = match host {
        Some(h) => ((h as *mut Host).cast(), Some(on_update), &required),
        None => (std::ptr::null_mut(), None, &[]),
    };
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            c"iu".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            s.event_mode,
            s.early_return,
            if req.is_empty() { null() } else { req.as_ptr() },
            req.len(),
            env,
            None,
            callback,
        );
        assert!(!c.is_null());
        if s.external {
            assert_eq!(fmi3SetInt64(c, &vr("road.generator"), 1, &EXTERNAL, 1), fmi3OK);
        }
        if s.class_e {
            assert_eq!(fmi3SetInt64(c, &vr("road.class"), 1, &CLASS_E, 1), fmi3OK);
        }
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, s.stop), fmi3OK);
        if s.class_e {
            assert_eq!(fmi3SetFloat64(c, &vr("vehicle.speed"), 1, &(80.0 / 3.6), 1), fmi3OK);
        }
        if s.external {
            assert_eq!(fmi3SetFloat64(c, &vr("road.heightInput"), 1, &height(s.bumpy, 0.0), 1), fmi3OK);
        }
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        if s.event_mode {
            event_iteration(c);
        }
        c
    }
}

/// fmusim's event iteration: fmi3UpdateDiscreteStates until nothing needs an update, then step mode.
fn event_iteration(c: fmi3Instance) {
    let (mut need, mut term, mut nominals, mut values, mut defined, mut next) = (9u8, 9u8, 9u8, 9u8, 9u8, f64::NAN);
    let status = unsafe {
        fmi3UpdateDiscreteStates(c, &mut need, &mut term, &mut nominals, &mut values, &mut defined, &mut next)
    };
    assert_eq!(status, fmi3OK);
    assert_eq!((need, term, nominals, values, defined), (0, 0, 0, 0, 0), "nothing changes at an event");
    assert_eq!(unsafe { fmi3EnterStepMode(c) }, fmi3OK);
}

/// (eventHandlingNeeded, earlyReturn, lastSuccessfulTime) of one fmi3DoStep.
fn step(c: fmi3Instance, t: f64, h: f64) -> (bool, bool, f64) {
    let (mut event, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
    assert_eq!(unsafe { fmi3DoStep(c, t, h, false, &mut event, &mut term, &mut early, &mut last) }, fmi3OK);
    assert_eq!(term, 0);
    (event == 1, early == 1, last)
}

/// A run stepped at the grid from 0 to `stop`: (time, outputs) after each step (and at each early return, where
/// the importer allows it, the rest of the cell stepped after it), the road height set before each grid step.
fn stepped_at_the_grid(s: &Setup) -> Vec<(f64, Vec<f64>)> {
    let c = instance(s, None);
    let outputs = real_outputs();
    let steps = (s.stop / GRID).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    let mut t = 0.0;
    for k in 0..steps {
        if s.external && k > 0 {
            let h = height(s.bumpy, t);
            assert_eq!(unsafe { fmi3SetFloat64(c, &vr("road.heightInput"), 1, &h, 1) }, fmi3OK);
        }
        loop {
            let (_, early, last) = step(c, t, (k + 1) as f64 * GRID - t);
            samples.push((last, read(c, &outputs)));
            t = last;
            if !early {
                break;
            }
        }
    }
    unsafe { fmi3FreeInstance(c) };
    samples
}

fn assert_same(what: &str, t: f64, a: &[f64], b: &[f64]) {
    let names: Vec<&str> = RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .map(|v| v.name)
        .collect();
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert_eq!(x.to_bits(), y.to_bits(), "{what}: {} at t = {t}: {x} vs {y}", names[k]);
    }
}

#[test]
fn one_40_s_step_with_the_callback_reads_the_1_ms_run_at_every_grid_point() {
    let setup =
        Setup { early_return: false, event_mode: false, external: false, class_e: false, bumpy: false, stop: 40.0 };
    let reference = stepped_at_the_grid(&setup);
    let mut host = Host { outputs: real_outputs(), ..Host::default() };
    let c = instance(&setup, Some(&mut host));
    host.instance = c;
    let (event, early, last) = step(c, 0.0, 40.0);
    assert!(!event && !early);
    assert_eq!(last.to_bits(), reference.last().unwrap().0.to_bits());
    // Every grid point inside the step, in order, none at the step's ends.
    assert_eq!(host.samples.len(), reference.len() - 1);
    for ((t, values, can_return_early), (t_ref, values_ref)) in host.samples.iter().zip(&reference) {
        assert_eq!(t.to_bits(), t_ref.to_bits(), "the callback's time is the grid's");
        assert!(!can_return_early, "early return was not allowed");
        assert_same("inside the 40 s step", *t, values, values_ref);
    }
    assert_same("at the 40 s step's end", last, &read(c, &host.outputs), &reference.last().unwrap().1);
    // Without the callback, the same step ends in the same bits.
    let plain = instance(&setup, None);
    step(plain, 0.0, 40.0);
    assert_same("without the callback", 40.0, &read(plain, &host.outputs), &reference.last().unwrap().1);
    unsafe {
        fmi3FreeInstance(c);
        fmi3FreeInstance(plain);
    }
}

#[test]
fn the_road_height_set_inside_the_callback_acts_as_at_a_communication_point() {
    let setup =
        Setup { early_return: false, event_mode: false, external: true, class_e: false, bumpy: false, stop: 5.0 };
    let reference = stepped_at_the_grid(&setup);
    let mut host = Host { outputs: real_outputs(), drive_height: true, ..Host::default() };
    let c = instance(&setup, Some(&mut host));
    host.instance = c;
    // Two steps of 2.5 s: the height at the communication point between them is the importer's to set.
    step(c, 0.0, 2.5);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("road.heightInput"), 1, &height(false, 2.5), 1) }, fmi3OK);
    step(c, 2.5, 2.5);
    assert_eq!(host.samples.len(), reference.len() - 2);
    let inside = reference.iter().filter(|(t, _)| (t - 2.5).abs() > 1e-9 && (t - 5.0).abs() > 1e-9);
    for ((t, values, _), (t_ref, values_ref)) in host.samples.iter().zip(inside) {
        assert_eq!(t.to_bits(), t_ref.to_bits());
        assert_same("road height set in the callback", *t, values, values_ref);
    }
    assert_same("at the end", 5.0, &read(c, &host.outputs), &reference.last().unwrap().1);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn an_early_return_the_callback_asks_for_stops_there_and_the_run_continues_exactly() {
    let setup =
        Setup { early_return: true, event_mode: false, external: false, class_e: true, bumpy: false, stop: 4.0 };
    let reference = stepped_at_the_grid(&setup);
    let at = |t: f64| &reference.iter().find(|r| r.0.to_bits() == t.to_bits()).unwrap_or_else(|| panic!("{t}")).1;
    let asked = 3.2105;
    let mut host = Host { outputs: real_outputs(), return_at: Some(asked), ..Host::default() };
    let c = instance(&setup, Some(&mut host));
    host.instance = c;
    let (mut t, mut returns) = (0.0, Vec::new());
    while setup.stop - t > 1e-9 {
        let (_, early, last) = step(c, t, setup.stop - t);
        assert_same("where the step ended", last, &read(c, &host.outputs), at(last));
        if early {
            returns.push(last);
        }
        t = last;
    }
    // The events of the drive, and the grid point at or after the asked time.
    let grid_point =
        reference.iter().map(|r| r.0).find(|&t| t >= asked && (t / GRID - (t / GRID).round()).abs() < 1e-6);
    assert!(returns.contains(&grid_point.unwrap()), "returned at the asked grid point: {returns:?}");
    assert!(returns.len() > 2, "and at the drive's events: {returns:?}");
    for (t, values, _) in &host.samples {
        assert_same("inside the steps", *t, values, at(*t));
    }
    assert!(host.samples.iter().filter(|s| s.2).count() > 3000, "canReturnEarly where early return is allowed");
    unsafe { fmi3FreeInstance(c) };
}

/// The communication points a run reaches from 0 to `stop` in steps of `h` (returning early where it does).
fn drive(c: fmi3Instance, s: &Setup, h: f64) -> Vec<(f64, bool, bool, Vec<f64>)> {
    let outputs = real_outputs();
    let (mut t, mut points) = (0.0, Vec::new());
    while s.stop - t > 1e-9 {
        let (event, early, last) = step(c, t, h.min(s.stop - t));
        if event {
            assert_eq!(unsafe { fmi3EnterEventMode(c) }, fmi3OK);
            event_iteration(c);
        }
        points.push((last, event, early, read(c, &outputs)));
        t = last;
    }
    points
}

#[test]
fn events_with_and_without_the_callback_and_event_mode_give_the_same_run() {
    let plain =
        Setup { early_return: true, event_mode: false, external: false, class_e: true, bumpy: false, stop: 10.0 };
    let c = instance(&plain, None);
    let reference = drive(c, &plain, 0.1);
    unsafe { fmi3FreeInstance(c) };
    let returns = reference.iter().filter(|p| p.2).count();
    assert!(returns > 5, "class E at 80 km/h has events: {returns} early returns");
    assert!(reference.iter().all(|p| !p.1), "no eventHandlingNeeded without event mode");
    for (event_mode, callback) in [(false, true), (true, false), (true, true)] {
        let setup = Setup { event_mode, ..plain };
        let mut host = Host { outputs: real_outputs(), ..Host::default() };
        let c = instance(&setup, callback.then_some(&mut host));
        host.instance = c;
        let run = drive(c, &setup, 0.1);
        assert_eq!(run.len(), reference.len(), "event mode {event_mode}, callback {callback}");
        for (p, r) in run.iter().zip(&reference) {
            assert_eq!(p.0.to_bits(), r.0.to_bits(), "the same communication points");
            assert_eq!(p.2, r.2, "the same early returns");
            // In event mode every early return at an event asks for event handling.
            assert_eq!(p.1, event_mode && r.2, "eventHandlingNeeded at t = {}", p.0);
            assert_same("with event mode or the callback", p.0, &p.3, &r.3);
        }
        unsafe { fmi3FreeInstance(c) };
    }
}

#[test]
fn without_early_return_event_mode_flags_the_steps_that_passed_an_event() {
    let plain =
        Setup { early_return: false, event_mode: false, external: false, class_e: true, bumpy: false, stop: 10.0 };
    let c = instance(&plain, None);
    let reference = drive(c, &plain, 0.1);
    unsafe { fmi3FreeInstance(c) };
    // The same drive allowed to return early: its returns mark the steps that hold events.
    let early = Setup { early_return: true, ..plain };
    let c = instance(&early, None);
    let located: Vec<f64> = drive(c, &early, 0.1).iter().filter(|p| p.2).map(|p| p.0).collect();
    unsafe { fmi3FreeInstance(c) };
    let setup = Setup { event_mode: true, ..plain };
    let c = instance(&setup, None);
    let run = drive(c, &setup, 0.1);
    let mut t = 0.0;
    for (p, r) in run.iter().zip(&reference) {
        let holds_event = located.iter().any(|&e| e > t + 1e-9 && e < p.0 - 1e-9);
        assert_eq!(p.1, holds_event, "eventHandlingNeeded for the step to t = {}", p.0);
        assert_same("in event mode", p.0, &p.3, &r.3);
        t = p.0;
    }
    assert!(run.iter().filter(|p| p.1).count() > 5);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn a_road_height_set_inside_the_callback_moves_the_events_an_early_return_stops_at() {
    let setup = Setup { early_return: true, event_mode: false, external: true, class_e: false, bumpy: true, stop: 3.0 };
    let reference = stepped_at_the_grid(&setup);
    let at = |t: f64| &reference.iter().find(|r| r.0.to_bits() == t.to_bits()).unwrap_or_else(|| panic!("{t}")).1;
    let mut host = Host { outputs: real_outputs(), drive_height: true, bumpy: true, ..Host::default() };
    let c = instance(&setup, Some(&mut host));
    host.instance = c;
    // Steps of 0.5 s: the importer sets the height at each communication point too.
    let (mut t, mut returns) = (0.0, 0);
    while setup.stop - t > 1e-9 {
        let next = ((t / 0.5 + 1e-9).floor() + 1.0) * 0.5;
        let (_, early, last) = step(c, t, next - t);
        assert_same("where the step ended", last, &read(c, &host.outputs), at(last));
        returns += usize::from(early);
        if !early {
            let h = height(true, last);
            assert_eq!(unsafe { fmi3SetFloat64(c, &vr("road.heightInput"), 1, &h, 1) }, fmi3OK);
        }
        t = last;
    }
    // Each return is where the run stepped at the grid stops (checked above): not where the step's first search,
    // which saw the height as set at the step's start, put an event.
    assert!(returns > 3, "the bumpy road's events: {returns} early returns");
    for (t, values, _) in &host.samples {
        assert_same("inside the steps", *t, values, at(*t));
    }
    unsafe { fmi3FreeInstance(c) };
}
