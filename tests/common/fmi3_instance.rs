//! An FMI 3.0 instance of the vehicle FMU for the derivative tests: in initialization mode at t = 0 with logging
//! on, its messages kept; values got and set, directional and adjoint derivatives asked through the C API.
//! Include it beside `fmi3_calls.rs`: `#[path = "common/fmi3_instance.rs"] mod fmi3_instance;`.

use fmi_cs::fmi3::types::{fmi3Instance, fmi3Status};
use vehicle_ride::exports::*;

use crate::fmi3_calls::instantiate;

const OK: fmi3Status = fmi3Status::fmi3OK;

/// An instance and the messages it logged (the Vec boxed: the instance holds the address of the Vec itself).
#[allow(clippy::box_collection)]
pub struct Instance(pub fmi3Instance, pub Box<Vec<String>>);

impl Instance {
    /// An instance named `name` in initialization mode at t = 0 (no tolerance, no stop time).
    pub fn initializing(name: &std::ffi::CStr) -> Self {
        let mut log = Box::new(Vec::new());
        let c = instantiate(name, None, true, &mut log);
        let f = Instance(c, log);
        assert_eq!(unsafe { fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) }, OK);
        f
    }
    /// Stays in initialization mode for `steps` = 0; else leaves it and takes `steps` steps of 0.25 s from t = 0
    /// (warnings accepted).
    pub fn advance(&self, steps: usize) {
        if steps > 0 {
            assert_eq!(unsafe { fmi3ExitInitializationMode(self.0) }, OK);
        }
        for k in 0..steps {
            let (mut a, mut b, mut e, mut last) = (0u8, 0u8, 0u8, 0.0);
            let s = unsafe { fmi3DoStep(self.0, 0.25 * k as f64, 0.25, true, &mut a, &mut b, &mut e, &mut last) };
            assert!(s == OK || s == fmi3Status::fmi3Warning, "{s:?}");
        }
    }
    pub fn get(&self, vrs: &[u32]) -> Vec<f64> {
        let mut y = vec![f64::NAN; vrs.len()];
        assert_eq!(unsafe { fmi3GetFloat64(self.0, vrs.as_ptr(), vrs.len(), y.as_mut_ptr(), y.len()) }, OK);
        y
    }
    pub fn set(&self, vr: u32, x: f64) {
        assert_eq!(unsafe { fmi3SetFloat64(self.0, &vr, 1, &x, 1) }, OK, "set {vr} = {x}");
    }
    /// `J · seed` (`adjoint` false) or `seedᵀ · J` (true), with nSeed = `seed.len()` and nSensitivity =
    /// `n_sensitivity`.
    pub fn derivative(
        &self,
        adjoint: bool,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        n_sensitivity: usize,
    ) -> Result<Vec<f64>, fmi3Status> {
        let mut out = vec![f64::NAN; n_sensitivity];
        let f = if adjoint { fmi3GetAdjointDerivative } else { fmi3GetDirectionalDerivative };
        let (u, k) = (unknowns, knowns);
        let s = unsafe {
            f(self.0, u.as_ptr(), u.len(), k.as_ptr(), k.len(), seed.as_ptr(), seed.len(), out.as_mut_ptr(), out.len())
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
        unsafe { fmi3FreeInstance(self.0) };
    }
}
