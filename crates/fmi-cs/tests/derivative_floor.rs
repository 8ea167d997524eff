//! The directional derivative's affinity test against rounding, with a toy model through the FMI 3.0 C functions:
//! an output that is exactly affine but computed as a difference of large terms (rounding noise about 0) is refused
//! on its values alone and answered once the model states the size of its terms (`Model::term_size_view`); an output
//! that is not affine is refused either way.

#![allow(clippy::unit_arg)] // the toy's one-line setters

use std::ffi::{c_char, c_void, CStr};
use std::ptr::null;

use fmi_cs::fmi2::{
    Capabilities, Causality, Experiment, Kind, Log, Model, ModelInfo, ModelResult, Variability, Variable,
};
use fmi_cs::fmi3::types::fmi3Status::{self, *};
use serde::{Deserialize, Serialize};

mod common;
use common::toy_info;

/// The large term the cancelling output adds and takes away again.
const BIG: f64 = 1e3;

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Toy {
    u: f64,
    /// Whether the model gives a term-size view.
    sized: bool,
    /// This is a view: the outputs read the size of their terms.
    view: bool,
}

/// `(BIG + u) − BIG − u`: 0 for every u, read as the rounding of `BIG + u`; its terms' size is `BIG + 2|u|`.
fn cancelling(m: &Toy) -> f64 {
    if m.view {
        BIG + 2.0 * m.u.abs()
    } else {
        (BIG + m.u) - BIG - m.u
    }
}

/// `u²/1e6`: small and not affine; its one term is itself, in a view too.
fn curved(m: &Toy) -> f64 {
    m.u * m.u / 1e6
}

const C: Variability = Variability::Continuous;

static VARIABLES: &[Variable<Toy>] = &[
    Variable::real("u", 0, "input", Causality::Input, C, |m| m.u, Some(|m, v| Ok(m.u = v))),
    Variable::real("cancelling", 1, "(1000 + u) - 1000 - u", Causality::Output, C, cancelling, None)
        .depending_on(&["u"]),
    Variable::real("curved", 2, "u^2 / 1e6", Causality::Output, C, curved, None).depending_on(&["u"]),
    Variable {
        name: "sized",
        value_reference: 0,
        description: "whether the model gives a term-size view",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Boolean { get: |m| m.sized, set: Some(|m, v| Ok(m.sized = v)) },
        initial_dependencies: None,
        dependencies: &[],
    },
];

static INFO: ModelInfo =
    toy_info("Floor", Capabilities { provides_directional_derivative: true, ..Capabilities::LAYER });

impl Model for Toy {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn guid() -> &'static str {
        "{3c5e7a9b-1d2f-4a6b-8c0d-2e4f6a8b0c1d}"
    }
    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }
    fn exit_initialization(&mut self, _: &Experiment, _: &mut dyn Log) -> ModelResult {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn Log) -> ModelResult {
        Ok(())
    }
    fn time(&self) -> f64 {
        0.0
    }
    fn term_size_view(&self) -> Option<Self> {
        self.sized.then(|| Toy { view: true, ..self.clone() })
    }
}

mod toy_fmu {
    fmi_cs::export_fmi3!(super::Toy, mangled);
}
use toy_fmu::*;

const VR_U: u32 = 0;
const VR_CANCELLING: u32 = 1;
const VR_CURVED: u32 = 2;
const VR_SIZED: u32 = 20_000;

unsafe extern "C" fn capture(env: *mut c_void, _: fmi3Status, _: *const c_char, message: *const c_char) {
    let log = unsafe { &mut *(env as *mut Vec<String>) };
    log.push(unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned());
}

/// `d output / du` along `seed` at `u` on a fresh instance in initialization mode, or the sentence it logged.
fn derivative(sized: bool, u: f64, output: u32, seed: f64) -> Result<f64, String> {
    let mut log = Box::new(Vec::<String>::new());
    let env = (&mut *log as *mut Vec<String>).cast::<c_void>();
    let token = std::ffi::CString::new(Toy::guid()).unwrap();
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            c"floor".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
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
    let mut d = f64::NAN;
    let status = unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), fmi3OK);
        assert_eq!(fmi3SetBoolean(c, &VR_SIZED, 1, &(sized as u8), 1), fmi3OK);
        assert_eq!(fmi3SetFloat64(c, &VR_U, 1, &u, 1), fmi3OK);
        fmi3GetDirectionalDerivative(c, &output, 1, &VR_U, 1, &seed, 1, &mut d, 1)
    };
    let result = match status {
        fmi3OK => Ok(d),
        _ => Err(log.last().cloned().unwrap_or_default()),
    };
    unsafe { fmi3FreeInstance(c) };
    result
}

/// Points u and seeds where `(BIG + u)` rounds: 0.1, 0.2, … 2.0 along seeds ±1, ±0.3.
fn points() -> impl Iterator<Item = (f64, f64)> {
    (1..=20).flat_map(|i| [1.0, -1.0, 0.3, -0.3].map(|s| (0.1 * i as f64, s)))
}

#[test]
fn a_cancelling_output_is_refused_on_its_values_alone() {
    let refused = points().filter(|&(u, s)| derivative(false, u, VR_CANCELLING, s).is_err()).count();
    assert!(refused > 0, "rounding noise about 0 fails a test relative to the values");
}

#[test]
fn a_cancelling_output_is_answered_once_the_model_sizes_its_terms() {
    for (u, s) in points() {
        // Its derivative is 0; each probe value is within an ulp of BIG, over a probe step of at least 1e-3 / |seed|.
        let d = derivative(true, u, VR_CANCELLING, s).unwrap_or_else(|e| panic!("u = {u}, seed {s}: {e}"));
        let step = 1e-3 / s.abs();
        assert!(d.abs() <= 2.0 * f64::EPSILON * BIG / step, "u = {u}, seed {s}: {d}");
    }
}

#[test]
fn an_output_that_is_not_affine_is_refused_with_or_without_sizes() {
    for sized in [false, true] {
        for (u, s) in points() {
            let r = derivative(sized, u, VR_CURVED, s);
            let says = "curved does not depend affinely on the knowns here";
            assert!(r.as_ref().is_err_and(|e| e.contains(says)), "sized {sized}, u = {u}, seed {s}: {r:?}");
        }
    }
}
