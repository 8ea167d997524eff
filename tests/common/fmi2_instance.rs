//! An FMI 2.0 Co-Simulation instance of the vehicle FMU through the exported C API, without logger callbacks,
//! freed on drop, for the derivative tests (`#[path = "common/fmi2_instance.rs"] mod fmi2_instance;`).

use std::ffi::{CStr, CString};
use std::ptr::null;

use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::{fmi2Component, fmi2Status, fmi2Type};
use vehicle_ride::fmi2::Model;
use vehicle_ride::fmu::RideModel;

const OK: fmi2Status = fmi2Status::fmi2OK;

pub struct Instance(pub fmi2Component);

impl Instance {
    /// An instance named `name`, its experiment set up from t = 0 (no tolerance, no stop time), in initialization
    /// mode.
    pub fn initializing(name: &CStr) -> Self {
        let guid = CString::new(RideModel::guid()).unwrap();
        let c =
            unsafe { fmi2Instantiate(name.as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0) };
        assert!(!c.is_null());
        let f = Instance(c);
        assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, OK);
        f
    }
    /// `J · seed` for the value references `unknowns` and `knowns`, or the failed call's status.
    pub fn directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, fmi2Status> {
        let (u, k) = (unknowns, knowns);
        let mut out = vec![f64::NAN; u.len()];
        let s = unsafe {
            fmi2GetDirectionalDerivative(
                self.0,
                u.as_ptr(),
                u.len(),
                k.as_ptr(),
                k.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        if s == OK {
            Ok(out)
        } else {
            Err(s)
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}
