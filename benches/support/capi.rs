//! A minimal FMI 2.0 Co-Simulation host over the C API (`vehicle_ride::exports::fmi2*`, the same functions the
//! cdylib exports), shared by `benches/fmu.rs` and `examples/hour_drive.rs` (`#[path]`-included, so no target of
//! its own). Like `tests/derivatives.rs`: no logger callbacks, every status checked.
#![allow(dead_code)]

use std::ffi::CString;
use std::ptr::null;

use vehicle_ride::exports::*;
use vehicle_ride::fmi2::types::{fmi2Component, fmi2Status, fmi2Type};
use vehicle_ride::fmi2::{Causality, Kind, Model};
use vehicle_ride::fmu::{RideModel, DEFAULT_SPEED};

pub const OK: fmi2Status = fmi2Status::fmi2OK;

/// Value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    RideModel::variable_named(name).unwrap_or_else(|| panic!("no variable {name}")).value_reference
}

/// Value references of every Real output, in table order.
pub fn real_output_vrs() -> Vec<u32> {
    RideModel::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. }))
        .map(|v| v.value_reference)
        .collect()
}

/// Stop time of a drive of `metres` at the default speed (60 km/h), s.
pub fn stop_time_for(metres: f64) -> f64 {
    metres / DEFAULT_SPEED
}

/// What a benchmark drives: road class (1 = A … 8 = H), speed, and the linear model (contact and stops off,
/// the model as it was before tyre contact and stops) or the default one.
#[derive(Clone, Copy, Debug)]
pub struct Setting {
    pub road_class: i32,
    pub speed: f64,
    pub linear: bool,
    /// `tire.enveloping` (1 PointContact, 2 TandemCam), or 0 for the model's default.
    pub enveloping: i32,
}

impl Setting {
    pub const DEFAULT: Setting = Setting { road_class: 3, speed: DEFAULT_SPEED, linear: false, enveloping: 0 };

    pub fn label(&self) -> String {
        let class = ["A", "B", "C", "D", "E", "F", "G", "H"].get(self.road_class as usize - 1).copied().unwrap_or("?");
        let tyre = match self.enveloping {
            1 => ", point-contact tyre",
            2 => ", enveloping tyre",
            _ => "",
        };
        format!(
            "class {class}, {:.0} km/h, {}{tyre}",
            self.speed * 3.6,
            if self.linear { "linear (contact and stops off)" } else { "contact and stops on" }
        )
    }
}

/// One instance, freed on drop.
pub struct Fmu(pub fmi2Component);

impl Fmu {
    /// Instantiated, experiment set up from t = 0 (to `stop` if given), in initialisation mode.
    pub fn initializing(stop: Option<f64>) -> Self {
        let guid = CString::new(RideModel::guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(c"bench".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 0)
        };
        assert!(!c.is_null(), "fmi2Instantiate failed");
        let f = Fmu(c);
        let (defined, stop) = match stop {
            Some(t) => (1, t),
            None => (0, 0.0),
        };
        assert_eq!(unsafe { fmi2SetupExperiment(c, 0, 0.0, 0.0, defined, stop) }, OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, OK);
        f
    }

    /// Default parameters, initialised (t = 0), ready to step.
    pub fn running(stop: Option<f64>) -> Self {
        let f = Self::initializing(stop);
        f.exit_init();
        f
    }

    pub fn exit_init(&self) {
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.0) }, OK);
    }

    /// Initialising, with the setting's parameters set; then initialised, ready to step.
    pub fn running_with(stop: Option<f64>, setting: &Setting) -> Self {
        let f = Self::initializing(stop);
        f.apply(setting);
        f.exit_init();
        f
    }

    /// Set the parameters of `setting` (in initialisation mode).
    pub fn apply(&self, setting: &Setting) {
        let flags = [vr("tire.unilateralContact"), vr("suspension.stops")];
        let on = if setting.linear { [0, 0] } else { [1, 1] };
        assert_eq!(unsafe { fmi2SetBoolean(self.0, flags.as_ptr(), 2, on.as_ptr()) }, OK);
        let class = setting.road_class;
        assert_eq!(unsafe { fmi2SetInteger(self.0, &vr("road.class"), 1, &class) }, OK);
        if setting.enveloping != 0 {
            assert_eq!(unsafe { fmi2SetInteger(self.0, &vr("tire.enveloping"), 1, &setting.enveloping) }, OK);
        }
        self.set_real(vr("vehicle.speed"), setting.speed);
    }

    /// `fmi2DoStep(t, h)`: it must return fmi2OK (physical events and advisories are not warnings).
    #[inline]
    pub fn step(&self, t: f64, h: f64) {
        let s = unsafe { fmi2DoStep(self.0, t, h, 1) };
        if s != OK {
            panic!("fmi2DoStep({t}, {h}): {s:?}");
        }
    }

    pub fn get_integer(&self, vr: u32) -> i32 {
        let mut v = 0;
        assert_eq!(unsafe { fmi2GetInteger(self.0, &vr, 1, &mut v) }, OK);
        v
    }

    #[inline]
    pub fn set_real(&self, vr: u32, v: f64) {
        assert_eq!(unsafe { fmi2SetReal(self.0, &vr, 1, &v) }, OK);
    }

    #[inline]
    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) {
        assert_eq!(unsafe { fmi2GetReal(self.0, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) }, OK);
    }

    pub fn get_real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.0, &vr, 1, &mut v) }, OK);
        v
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) };
    }
}
