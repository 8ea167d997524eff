//! FMI 3.0 Co-Simulation instantiation through the exported C API with a logger that keeps each message, for the
//! tests that read what an instance logged (`#[path = "common/fmi3_calls.rs"] mod fmi3_calls;`).

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::null;

use fmi_cs::fmi2::{fmi3_value_reference, Model};
use fmi_cs::fmi3::types::{fmi3Instance, fmi3Status};
use vehicle_ride::exports::fmi3InstantiateCoSimulation;
use vehicle_ride::fmu::RideModel;

/// The FMI 3.0 value reference of the variable `name` in the FMU's table.
pub fn vr(name: &str) -> u32 {
    fmi3_value_reference(RideModel::variable_named(name).unwrap_or_else(|| panic!("no variable {name}")))
}

/// The logger: appends each message to the `Vec<String>` the instance environment points at.
unsafe extern "C" fn capture(env: *mut c_void, _status: fmi3Status, _category: *const c_char, message: *const c_char) {
    let log = unsafe { &mut *(env as *mut Vec<String>) };
    log.push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

/// A Co-Simulation instance of the vehicle FMU named `name` (not visible, no event mode, no early return, no
/// intermediate update), its messages appended to `log`, which must outlive it at the same address.
pub fn instantiate(name: &CStr, resources: Option<&CStr>, logging_on: bool, log: &mut Vec<String>) -> fmi3Instance {
    let token = CString::new(RideModel::guid()).unwrap();
    let env = (log as *mut Vec<String>).cast::<c_void>();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            resources.map_or(null(), CStr::as_ptr),
            false,
            logging_on,
            false,
            false,
            null(),
            0,
            env,
            Some(capture),
            None,
        )
    };
    assert!(!c.is_null());
    c
}
