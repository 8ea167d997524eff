//! `road.crg.data` (FMI 3.0 Binary): the bytes of an OpenCRG file give the run the file gives, bit for bit, and
//! bytes that are no CRG file are refused at fmi3ExitInitializationMode with one sentence naming the variable.

use std::ffi::{c_void, CString};

#[path = "common/fmi3_calls.rs"]
mod fmi3_calls;
use fmi3_calls::{instantiate, vr};

use fmi_cs::fmi2::{fmi3_value_reference, BaseType, Causality, Model};
use fmi_cs::fmi3::types::fmi3Status::{self, fmi3Error, fmi3OK};
use vehicle_ride::exports::*;
use vehicle_ride::fmu::RideModel;

const OPENCRG: i64 = 5;

/// A 3.0 instance on the OpenCRG road, in initialization mode; `resources` is the resource path (or none).
fn crg_instance(resources: Option<&str>, log: &mut Vec<String>) -> *mut c_void {
    let path = resources.map(|r| CString::new(r).unwrap());
    let c = instantiate(c"crg", path.as_deref(), false, log);
    unsafe {
        assert_eq!(fmi3SetInt64(c, &vr("road.generator"), 1, &OPENCRG, 1), fmi3OK);
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), fmi3OK);
    }
    c
}

fn set_data(c: *mut c_void, bytes: &[u8]) -> fmi3Status {
    let (size, ptr) = (bytes.len(), bytes.as_ptr());
    unsafe { fmi3SetBinary(c, &vr("road.crg.data"), 1, &size, &ptr, 1) }
}

fn real_outputs(c: *mut c_void) -> Vec<u64> {
    let vrs: Vec<u32> = RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Real)
        .map(fmi3_value_reference)
        .collect();
    let mut x = vec![0.0; vrs.len()];
    assert_eq!(unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr(), x.len()) }, fmi3OK);
    x.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_bytes_of_the_shipped_file_give_the_run_of_the_file() {
    let resources = concat!(env!("CARGO_MANIFEST_DIR"), "/resources/");
    let bytes = std::fs::read(format!("{resources}opencrg/belgian_block.crg")).unwrap();
    let (mut log_file, mut log_data) = (Vec::new(), Vec::new());
    // road.crg.file = "" is the shipped Belgian block in resources/; the data instance has no resources at all.
    let by_file = crg_instance(Some(resources), &mut log_file);
    let by_data = crg_instance(None, &mut log_data);
    assert_eq!(set_data(by_data, &bytes), fmi3OK);
    unsafe {
        assert_eq!(fmi3ExitInitializationMode(by_file), fmi3OK, "{log_file:?}");
        assert_eq!(fmi3ExitInitializationMode(by_data), fmi3OK, "{log_data:?}");
    }
    let mut t = 0.0;
    for _ in 0..2000 {
        let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
        unsafe {
            assert_eq!(fmi3DoStep(by_file, t, 0.001, false, &mut a, &mut b, &mut e, &mut last), fmi3OK);
            assert_eq!(fmi3DoStep(by_data, t, 0.001, false, &mut a, &mut b, &mut e, &mut last), fmi3OK);
        }
        t += 0.001;
        assert_eq!(real_outputs(by_file), real_outputs(by_data), "t = {t}");
    }
    // The road did move the wheels (the comparison is not of two flat roads).
    let height = |c| {
        let mut h = 0.0;
        assert_eq!(unsafe { fmi3GetFloat64(c, &vr("road.front.height"), 1, &mut h, 1) }, fmi3OK);
        h
    };
    assert_ne!(height(by_data), 0.0);
    unsafe {
        fmi3FreeInstance(by_file);
        fmi3FreeInstance(by_data);
    }
}

#[test]
fn bytes_that_are_no_crg_file_are_refused_at_exit_initialization() {
    let mut log = Vec::new();
    let c = crg_instance(None, &mut log);
    assert_eq!(set_data(c, b"this is not an OpenCRG file"), fmi3OK);
    log.clear();
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, fmi3Error);
    assert_eq!(log.len(), 1, "{log:?}");
    assert!(
        log[0].starts_with("fmi3ExitInitializationMode: road.crg.data: OpenCRG file 'road.crg.data (27 bytes)'"),
        "{}",
        log[0]
    );
    unsafe { fmi3FreeInstance(c) };
}
