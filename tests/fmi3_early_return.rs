//! Early return (FMI 3.0): on a class E road at 80 km/h, where tyres lift off and stops are hit, an importer that
//! allows it gets fmi3DoStep back at each event with earlyReturn and lastSuccessfulTime = the event's time; the
//! values there are a 2.0 run's stepped to the same times, and the times are the events a run without early
//! return locates (from its event log).

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::null;

use fmi_cs::fmi2::types::{fmi2Status, fmi2Type};
use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Model};
use fmi_cs::fmi3::types::fmi3Status::{self, fmi3OK};
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;

const STOP: f64 = 10.0;
const H: f64 = 0.1;
const SPEED: f64 = 80.0 / 3.6;
const CLASS_E: i64 = 5;

unsafe extern "C" fn capture(env: *mut c_void, _status: fmi3Status, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &mut *(env as *mut Vec<String>) };
    log.push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

fn var(name: &str) -> &'static fmi_cs::fmi2::Variable<RideModel> {
    RideModel::variable_named(name).unwrap()
}

fn fmi3(early: bool, log: &mut Vec<String>) -> *mut c_void {
    let token = CString::new(RideModel::guid()).unwrap();
    let env = (log as *mut Vec<String>).cast::<c_void>();
    unsafe {
        let c = fmi3InstantiateCoSimulation(
            c"e".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
            false,
            early,
            null(),
            0,
            env,
            Some(capture),
            None,
        );
        assert!(!c.is_null());
        assert_eq!(fmi3SetInt64(c, &fmi3_value_reference(var("road.class")), 1, &CLASS_E, 1), fmi3OK);
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, STOP), fmi3OK);
        assert_eq!(fmi3SetFloat64(c, &fmi3_value_reference(var("vehicle.speed")), 1, &SPEED, 1), fmi3OK);
        assert_eq!(fmi3ExitInitializationMode(c), fmi3OK);
        c
    }
}

fn fmi2() -> *mut c_void {
    let guid = CString::new(RideModel::guid()).unwrap();
    unsafe {
        let c = fmi2Instantiate(c"r".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0);
        let class = CLASS_E as i32;
        assert_eq!(fmi2SetInteger(c, &var("road.class").value_reference, 1, &class), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, STOP), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetReal(c, &var("vehicle.speed").value_reference, 1, &SPEED), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        c
    }
}

fn reals() -> Vec<&'static fmi_cs::fmi2::Variable<RideModel>> {
    RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .collect()
}

fn outputs3(c: *mut c_void) -> Vec<f64> {
    let vrs: Vec<u32> = reals().into_iter().map(fmi3_value_reference).collect();
    let mut x = vec![0.0; vrs.len()];
    assert_eq!(unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr(), x.len()) }, fmi3OK);
    x
}

fn outputs2(c: *mut c_void) -> Vec<f64> {
    let vrs: Vec<u32> = reals().into_iter().map(|v| v.value_reference).collect();
    let mut x = vec![0.0; vrs.len()];
    assert_eq!(unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) }, fmi2Status::fmi2OK);
    x
}

/// The event times a run logs ("t = … s: the front tyre left the road.").
fn logged_event_times(log: &[String]) -> Vec<f64> {
    log.iter().filter_map(|m| m.strip_prefix("t = ")?.split_once(" s: ")?.0.parse().ok()).collect()
}

#[test]
fn each_step_returns_at_the_next_event_and_the_values_there_are_the_fmi2_runs() {
    let (mut log_early, mut log_plain) = (Vec::new(), Vec::new());
    let early = fmi3(true, &mut log_early);
    let reference = fmi2();
    let mut returns = Vec::new();
    let mut t = 0.0;
    while STOP - t > 1e-9 {
        let h = H.min(STOP - t);
        let (mut event, mut term, mut returned, mut last) = (9, 9, 9, f64::NAN);
        let status = unsafe { fmi3DoStep(early, t, h, false, &mut event, &mut term, &mut returned, &mut last) };
        assert_eq!(status, fmi3OK, "events are never an error status");
        assert_eq!((event, term), (0, 0));
        assert!(last > t && last <= t + h * (1.0 + 1e-12));
        if returned == 1 {
            returns.push(last);
        } else {
            assert!((last - (t + h)).abs() < 1e-9, "a whole step ends at its end");
        }
        // The 2.0 run stepped to the same time.
        assert_eq!(unsafe { fmi2DoStep(reference, t, last - t, 1) }, fmi2Status::fmi2OK);
        for (v, (a, b)) in reals().iter().zip(outputs3(early).iter().zip(outputs2(reference))) {
            assert_eq!(a.to_bits(), b.to_bits(), "{} at t = {last}: {a} (early return) vs {b} (2.0)", v.name);
        }
        t = last;
    }
    assert!(returns.len() > 5, "class E at 80 km/h has events: {returns:?}");
    // The same drive without early return: its located events are the times the early returns stopped at.
    let plain = fmi3(false, &mut log_plain);
    let mut t = 0.0;
    while STOP - t > 1e-9 {
        let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
        assert_eq!(unsafe { fmi3DoStep(plain, t, H.min(STOP - t), false, &mut a, &mut b, &mut e, &mut last) }, fmi3OK);
        assert_eq!(e, 0, "no early return when the importer does not allow it");
        t = last;
    }
    let located = logged_event_times(&log_plain);
    assert!(located.len() >= returns.len(), "{} events, {} returns", located.len(), returns.len());
    for r in &returns {
        assert!(located.iter().any(|e| (e - r).abs() <= 1e-9 * r.max(1.0)), "early return at {r} is no located event");
    }
    // Every located event was returned at (one per step at most; a step ending exactly at one needs no return).
    let returned_or_step_end =
        |e: &f64| returns.iter().any(|r| (e - r).abs() <= 1e-9) || (e / H - (e / H).round()).abs() < 1e-6;
    let missed: Vec<&f64> = located.iter().filter(|e| !returned_or_step_end(e)).collect();
    assert!(missed.is_empty(), "located events with no early return: {missed:?}");
    unsafe {
        fmi3FreeInstance(early);
        fmi3FreeInstance(plain);
        fmi2FreeInstance(reference);
    }
}
