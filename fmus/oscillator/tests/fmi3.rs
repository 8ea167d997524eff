//! The Oscillator through its exported FMI 3.0 C functions against the closed form, and its 3.0 face's value
//! references (offset by base type) and lifecycle.

use oscillator::exports::*;
use std::ptr::{null, null_mut};

use fmi_cs::fmi2::Model;
use fmi_cs::fmi3::types::fmi3Status::{self, fmi3Error, fmi3OK};
use oscillator::Oscillator;

fn closed_form(m: f64, k: f64, c: f64, x0: f64, v0: f64, f: f64, t: f64) -> f64 {
    let sigma = c / (2.0 * m);
    let wd = (k / m - sigma * sigma).sqrt();
    let a = x0 - f / k;
    let b = (v0 + sigma * a) / wd;
    f / k + (-sigma * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
}

fn instantiate() -> *mut std::ffi::c_void {
    let token = std::ffi::CString::new(Oscillator::guid()).unwrap();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"osc".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(!c.is_null());
    c
}

fn set(c: *mut std::ffi::c_void, vr: u32, v: f64) -> fmi3Status {
    unsafe { fmi3SetFloat64(c, &vr, 1, &v, 1) }
}

fn get(c: *mut std::ffi::c_void, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(unsafe { fmi3GetFloat64(c, &vr, 1, &mut v, 1) }, fmi3OK);
    v
}

#[test]
fn uneven_3_0_steps_follow_the_closed_form() {
    let (m, k, c_, x0, v0, f) = (2.0, 300.0, 3.0, 0.05, -0.4, 12.0);
    let c = instantiate();
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) }, fmi3OK);
    // Real value references are the 2.0 ones (offset 0).
    for (vr, v) in [(0, m), (1, k), (2, c_), (3, x0), (4, v0), (5, f)] {
        assert_eq!(set(c, vr, v), fmi3OK);
    }
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, fmi3OK);
    let (mut t, mut worst) = (0.0_f64, 0.0_f64);
    for n in 0..3000 {
        let h = [0.001, 0.0037, 0.01, 0.0004][n % 4];
        let (mut event, mut term, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
        let s = unsafe { fmi3DoStep(c, t, h, true, &mut event, &mut term, &mut early, &mut last) };
        assert_eq!(s, fmi3OK);
        assert_eq!((event, term, early), (0, 0, 0));
        t += h;
        assert_eq!(last, t, "lastSuccessfulTime is the step's end");
        assert_eq!(get(c, fmi_cs::fmi2::FMI3_TIME_VALUE_REFERENCE), t, "time through its value reference");
        worst = worst.max((get(c, 6) - closed_form(m, k, c_, x0, v0, f, t)).abs());
    }
    // As the 2.0 test: exact steps, rounding only.
    assert!(worst < 1e-13, "largest deviation {worst:e} m over {t} s");
    assert_eq!(unsafe { fmi3Terminate(c) }, fmi3OK);
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn a_wrong_token_or_interface_instantiates_nothing_and_bad_calls_are_errors() {
    let wrong = unsafe {
        fmi3InstantiateCoSimulation(
            c"osc".as_ptr(),
            c"{0}".as_ptr(),
            null(),
            false,
            false,
            false,
            false,
            null(),
            0,
            null_mut(),
            None,
            None,
        )
    };
    assert!(wrong.is_null());
    let me = unsafe {
        fmi3InstantiateModelExchange(c"osc".as_ptr(), c"{0}".as_ptr(), null(), false, false, null_mut(), None)
    };
    assert!(me.is_null());
    let c = instantiate();
    // Stepping before initialization is out of turn; the instance is then in Error, where it can be reset.
    let s = unsafe { fmi3DoStep(c, 0.0, 0.1, true, null_mut(), null_mut(), null_mut(), null_mut()) };
    assert_eq!(s, fmi3Error);
    assert_eq!(unsafe { fmi3Reset(c) }, fmi3OK);
    // The Integer offset: Real VR 6 read as Int32 is unknown.
    assert_eq!(unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) }, fmi3OK);
    let mut i = 0;
    assert_eq!(unsafe { fmi3GetInt32(c, &6, 1, &mut i, 1) }, fmi3Error);
    assert_eq!(unsafe { fmi3SetTime(c, 1.0) }, fmi3Error, "Model Exchange is not available");
    unsafe { fmi3FreeInstance(c) };
}
