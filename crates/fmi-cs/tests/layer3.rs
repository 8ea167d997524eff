//! The generic FMI 3.0 face driven through its exported C functions with a toy model: x' = -k·x exact per step,
//! output y = x + u (u an input it depends on directly), a Binary and a String parameter, an enumeration, and a
//! Boolean that makes the next step panic. Every function in every state, NULL and out-of-range arguments, FMU
//! state round trips, panics fenced as fmi3Fatal, one logged sentence per error.

#![allow(clippy::unit_arg)] // the toy's one-line setters

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};

use fmi_cs::fmi2::{
    fmi3_value_reference, Capabilities, Causality, EnumItem, EnumType, Experiment, Kind, Log, Model, ModelInfo,
    ModelResult, Variability, Variable, FMI3_TIME_VALUE_REFERENCE,
};
use fmi_cs::fmi3::boundary::instance_mut;
use fmi_cs::fmi3::types::fmi3Status::{self, *};
use fmi_cs::fmi3::types::*;
use fmi_cs::fmi3::{Func, State};
use serde::{Deserialize, Serialize};

mod common;
use common::toy_info;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Toy {
    k: f64,
    u: f64,
    x: f64,
    t: f64,
    mode: i32,
    crash: bool,
    name: String,
    blob: Vec<u8>,
}

impl Default for Toy {
    fn default() -> Self {
        Toy { k: 2.0, u: 0.0, x: 1.0, t: 0.0, mode: 1, crash: false, name: "toy".into(), blob: vec![1, 2, 3] }
    }
}

const P: Causality = Causality::Parameter;
const F: Variability = Variability::Fixed;

static VARIABLES: &[Variable<Toy>] = &[
    Variable::real("k", 0, "rate", P, F, |m| m.k, Some(|m, v| Ok(m.k = v))),
    Variable::real("u", 1, "input", Causality::Input, Variability::Continuous, |m| m.u, Some(|m, v| Ok(m.u = v))),
    Variable::real("y", 2, "x + u", Causality::Output, Variability::Continuous, |m: &Toy| m.x + m.u, None)
        .depending_on(&["u"]),
    Variable {
        name: "mode",
        value_reference: 0,
        description: "",
        causality: P,
        variability: F,
        initial: None,
        kind: Kind::Enumeration { type_name: "Mode", get: |m| m.mode, set: Some(|m, v| Ok(m.mode = v)) },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "crash",
        value_reference: 0,
        description: "",
        causality: P,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Boolean { get: |m| m.crash, set: Some(|m, v| Ok(m.crash = v)) },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "name",
        value_reference: 0,
        description: "",
        causality: P,
        variability: F,
        initial: None,
        kind: Kind::String { get: |m| &m.name, set: Some(|m, v| Ok(m.name = v.to_owned())) },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "blob",
        value_reference: 0,
        description: "",
        causality: P,
        variability: F,
        initial: None,
        kind: Kind::Binary { get: |m| &m.blob, set: Some(|m, v| Ok(m.blob = v.to_vec())) },
        initial_dependencies: None,
        dependencies: &[],
    },
];

static INFO: ModelInfo = ModelInfo {
    enum_types: &[EnumType {
        name: "Mode",
        description: "",
        items: &[EnumItem { name: "a", value: 1, description: "" }, EnumItem { name: "b", value: 2, description: "" }],
    }],
    ..toy_info(
        "Toy3",
        Capabilities {
            provides_directional_derivative: true,
            provides_adjoint_derivatives: true,
            ..Capabilities::LAYER
        },
    )
};

impl Model for Toy {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn guid() -> &'static str {
        "{7f0c2a4e-3b1d-5e6f-8a9b-0c1d2e3f4a5b}"
    }
    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }
    fn exit_initialization(&mut self, e: &Experiment, _: &mut dyn Log) -> ModelResult {
        self.t = e.start_time;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _: &mut dyn Log) -> ModelResult {
        assert!(!self.crash, "the toy was told to crash");
        self.x *= (-self.k * h).exp();
        self.t = t + h;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.t
    }
}

mod toy_fmu {
    fmi_cs::export_fmi3!(super::Toy, mangled);
}
use toy_fmu::*;

const VR_K: u32 = 0;
const VR_U: u32 = 1;
const VR_Y: u32 = 2;
const VR_MODE: u32 = 10_000;
const VR_CRASH: u32 = 20_000;
const VR_NAME: u32 = 30_000;
const VR_BLOB: u32 = 40_000;

unsafe extern "C" fn capture(env: *mut c_void, status: fmi3Status, category: *const c_char, message: *const c_char) {
    let log = unsafe { &mut *(env as *mut Vec<(fmi3Status, String, String)>) };
    let text = |p| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
    log.push((status, text(category), text(message)));
}

struct Fmu {
    c: fmi3Instance,
    /// Boxed so that its address, the instance environment, survives moves of the `Fmu`.
    #[allow(clippy::box_collection)]
    log: Box<Vec<(fmi3Status, String, String)>>,
}

impl Fmu {
    fn new() -> Fmu {
        let mut log = Box::new(Vec::new());
        let env = (&mut *log as *mut Vec<_>).cast::<c_void>();
        let token = std::ffi::CString::new(Toy::guid()).unwrap();
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"toy".as_ptr(),
                token.as_ptr(),
                null(),
                false,
                false,
                false,
                true,
                null(),
                0,
                env,
                Some(capture),
                None,
            )
        };
        assert!(!c.is_null());
        Fmu { c, log }
    }
    fn state(&self) -> State {
        unsafe { instance_mut::<Toy>(self.c) }.unwrap().state()
    }
    fn init(&self) {
        assert_eq!(unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0) }, fmi3OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(self.c) }, fmi3OK);
    }
    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
        unsafe { fmi3DoStep(self.c, t, h, false, &mut a, &mut b, &mut e, &mut last) }
    }
    fn real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut v, 1) }, fmi3OK);
        v
    }
    /// The one error message logged since the last call, which must name `name`.
    fn one_error(&mut self, name: &str) -> String {
        let errors: Vec<_> = self.log.drain(..).filter(|r| r.0 == fmi3Error || r.0 == fmi3Fatal).collect();
        assert_eq!(errors.len(), 1, "one error message: {errors:?}");
        assert!(errors[0].2.starts_with(name), "{:?} names {name}", errors[0].2);
        assert!(errors[0].2.ends_with('.'), "one sentence: {:?}", errors[0].2);
        errors[0].2.clone()
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// A fresh instance brought into `state` (every state but IntermediateUpdateMode and EventMode, which need a
/// callback or event mode).
fn in_state(state: State) -> Fmu {
    let f = Fmu::new();
    match state {
        State::Instantiated => {}
        State::ConfigurationMode => assert_eq!(unsafe { fmi3EnterConfigurationMode(f.c) }, fmi3OK),
        State::InitializationMode => {
            assert_eq!(unsafe { fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0) }, fmi3OK)
        }
        State::StepMode => f.init(),
        State::Terminated => {
            f.init();
            assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
        }
        State::Error => assert_eq!(f.step(0.0, 0.1), fmi3Error),
        State::Fatal => {
            f.init();
            assert_eq!(unsafe { fmi3SetBoolean(f.c, &VR_CRASH, 1, &1, 1) }, fmi3OK);
            assert_eq!(f.step(0.0, 0.1), fmi3Fatal);
        }
        State::EventMode | State::IntermediateUpdateMode => unreachable!("not reachable without a callback"),
    }
    assert_eq!(f.state(), state);
    f
}

/// Calls `func` with harmless arguments (valid pointers, nothing a state allows rejected).
fn invoke(f: &Fmu, func: Func) -> fmi3Status {
    let c = f.c;
    let (mut x, mut i, mut l, mut b, mut n) = (0.0f64, 0i32, 0i64, 0u8, 0usize);
    let mut s: fmi3String = null();
    let mut p: fmi3Binary = null();
    let mut st: fmi3FMUState = null_mut();
    unsafe {
        match func {
            Func::SetDebugLogging => fmi3SetDebugLogging(c, false, 0, null()),
            Func::FreeInstance => fmi3OK,
            Func::EnterInitializationMode => fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Func::ExitInitializationMode => fmi3ExitInitializationMode(c),
            Func::EnterEventMode => fmi3EnterEventMode(c),
            Func::Terminate => fmi3Terminate(c),
            Func::Reset => fmi3Reset(c),
            Func::GetFloat64 => fmi3GetFloat64(c, &VR_Y, 1, &mut x, 1),
            Func::GetInt32 => fmi3GetInt32(c, null(), 0, &mut i, 0),
            Func::GetInt64 => fmi3GetInt64(c, &VR_MODE, 1, &mut l, 1),
            Func::GetBoolean => fmi3GetBoolean(c, &VR_CRASH, 1, &mut b, 1),
            Func::GetString => fmi3GetString(c, &VR_NAME, 1, &mut s, 1),
            Func::GetBinary => fmi3GetBinary(c, &VR_BLOB, 1, &mut n, &mut p, 1),
            Func::GetOther => fmi3GetFloat32(c, null(), 0, null_mut(), 0),
            Func::SetFloat64 => fmi3SetFloat64(c, &VR_U, 1, &0.5, 1),
            Func::SetInt32 => fmi3SetInt32(c, null(), 0, null(), 0),
            Func::SetInt64 => fmi3SetInt64(c, null(), 0, null(), 0),
            Func::SetBoolean => fmi3SetBoolean(c, null(), 0, null(), 0),
            Func::SetString => fmi3SetString(c, null(), 0, null(), 0),
            Func::SetBinary => fmi3SetBinary(c, null(), 0, null(), null(), 0),
            Func::SetOther => fmi3SetUInt64(c, null(), 0, null(), 0),
            Func::GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c, VR_Y, &mut n),
            Func::GetVariableDependencies => {
                let (mut e, mut ind, mut ei, mut k) = (9, 9, 9, fmi3DependencyKind::fmi3Constant);
                fmi3GetVariableDependencies(c, VR_Y, &mut e, &mut ind, &mut ei, &mut k, 1)
            }
            Func::GetFMUState => {
                let r = fmi3GetFMUState(c, &mut st);
                if !st.is_null() {
                    // Freed through another instance: states do not belong to the instance that made them.
                    let other = Fmu::new();
                    assert_eq!(fmi3FreeFMUState(other.c, &mut st), fmi3OK);
                }
                r
            }
            Func::SetFMUState => {
                let other = Fmu::new();
                assert_eq!(fmi3GetFMUState(other.c, &mut st), fmi3OK);
                let r = fmi3SetFMUState(c, st);
                assert_eq!(fmi3FreeFMUState(other.c, &mut st), fmi3OK);
                r
            }
            Func::FreeFMUState => fmi3FreeFMUState(c, &mut st),
            Func::SerializedFMUStateSize | Func::SerializeFMUState | Func::DeserializeFMUState => {
                let other = Fmu::new();
                assert_eq!(fmi3GetFMUState(other.c, &mut st), fmi3OK);
                let mut bytes = vec![0u8; 4096];
                let r = match func {
                    Func::SerializedFMUStateSize => fmi3SerializedFMUStateSize(c, st, &mut n),
                    Func::SerializeFMUState => fmi3SerializeFMUState(c, st, bytes.as_mut_ptr(), bytes.len()),
                    _ => {
                        assert_eq!(fmi3SerializedFMUStateSize(other.c, st, &mut n), fmi3OK);
                        assert_eq!(fmi3SerializeFMUState(other.c, st, bytes.as_mut_ptr(), n), fmi3OK);
                        let mut back: fmi3FMUState = null_mut();
                        let r = fmi3DeserializeFMUState(c, bytes.as_ptr(), n, &mut back);
                        if !back.is_null() {
                            assert_eq!(fmi3FreeFMUState(other.c, &mut back), fmi3OK);
                        }
                        r
                    }
                };
                assert_eq!(fmi3FreeFMUState(other.c, &mut st), fmi3OK);
                r
            }
            Func::GetDirectionalDerivative => fmi3GetDirectionalDerivative(c, &VR_Y, 1, &VR_U, 1, &1.0, 1, &mut x, 1),
            Func::GetAdjointDerivative => fmi3GetAdjointDerivative(c, &VR_Y, 1, &VR_U, 1, &1.0, 1, &mut x, 1),
            Func::EnterConfigurationMode => fmi3EnterConfigurationMode(c),
            Func::ExitConfigurationMode => fmi3ExitConfigurationMode(c),
            Func::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c),
            Func::UpdateDiscreteStates => {
                let (mut a, mut b2, mut d, mut e, mut g, mut t) = (0, 0, 0, 0, 0, 0.0);
                fmi3UpdateDiscreteStates(c, &mut a, &mut b2, &mut d, &mut e, &mut g, &mut t)
            }
            Func::EnterStepMode => fmi3EnterStepMode(c),
            Func::GetOutputDerivatives => fmi3GetOutputDerivatives(c, null(), 0, null(), null_mut(), 0),
            Func::DoStep => f.step(0.0, 0.1),
            Func::Unavailable => fmi3SetTime(c, 0.0),
        }
    }
}

/// Functions whose body refuses in every state for this toy (no event mode, no output derivatives, no ME).
fn never_available(func: Func) -> bool {
    matches!(
        func,
        Func::EnterEventMode
            | Func::EvaluateDiscreteStates
            | Func::UpdateDiscreteStates
            | Func::EnterStepMode
            | Func::GetOutputDerivatives
            | Func::Unavailable
    )
}

#[test]
fn every_function_in_every_state_is_allowed_or_a_clean_error() {
    let states = [
        State::Instantiated,
        State::ConfigurationMode,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];
    for state in states {
        for &func in Func::ALL {
            if func == Func::FreeInstance {
                continue;
            }
            let mut f = in_state(state);
            f.log.clear();
            let status = invoke(&f, func);
            if !func.allowed_in(state) {
                assert_eq!(status, fmi3Error, "{func} in {state}");
                let message = f.one_error("fmi3");
                assert!(message.contains("is not allowed in state"), "{message}");
                if state != State::Fatal {
                    assert_eq!(f.state(), State::Error, "{func} out of turn in {state}");
                }
            } else if func == Func::SetFloat64 && state == State::ConfigurationMode {
                // Allowed by the table, but the toy has no structural parameter to set there.
                assert_eq!(status, fmi3Error);
                assert!(f.one_error("fmi3SetFloat64").contains("structural parameters"));
            } else if never_available(func) {
                assert_eq!(status, fmi3Error, "{func} in {state}");
                f.one_error("fmi3");
            } else {
                assert_eq!(status, fmi3OK, "{func} in {state}: {:?}", f.log);
            }
        }
    }
}

#[test]
fn lifecycle_follows_the_exact_solution_and_time_has_its_own_reference() {
    let f = Fmu::new();
    assert_eq!(unsafe { fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, true, 1.0) }, fmi3OK);
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &VR_K, 1, &3.0, 1) }, fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3OK);
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(f.step(t, 0.1), fmi3OK);
        t += 0.1;
        assert!((f.real(VR_Y) - (-3.0 * t).exp()).abs() < 1e-15);
        assert_eq!(f.real(FMI3_TIME_VALUE_REFERENCE), f.real(FMI3_TIME_VALUE_REFERENCE));
        assert!((f.real(FMI3_TIME_VALUE_REFERENCE) - t).abs() < 1e-12);
    }
    // Past the stop time set by fmi3EnterInitializationMode.
    let mut f = f;
    assert_eq!(f.step(t, 0.1), fmi3Error);
    assert!(f.one_error("fmi3DoStep").contains("after the stop time 1"));
}

#[test]
fn value_references_are_unique_across_types() {
    let vrs: Vec<u32> = VARIABLES.iter().map(fmi3_value_reference).collect();
    assert_eq!(vrs, [VR_K, VR_U, VR_Y, VR_MODE, VR_CRASH, VR_NAME, VR_BLOB]);
    let mut f = in_state(State::StepMode);
    // A Real reference read as Int64, an Enumeration read as Int32, time set: clean errors naming the rule.
    let (mut l, mut i) = (0i64, 0i32);
    assert_eq!(unsafe { fmi3GetInt64(f.c, &VR_Y, 1, &mut l, 1) }, fmi3Error);
    assert!(f.one_error("fmi3GetInt64").contains("value reference 2 is unknown"));
    let f = in_state(State::StepMode);
    assert_eq!(unsafe { fmi3GetInt32(f.c, &VR_MODE, 1, &mut i, 1) }, fmi3Error);
    let mut f = in_state(State::StepMode);
    assert_eq!(unsafe { fmi3SetFloat64(f.c, &FMI3_TIME_VALUE_REFERENCE, 1, &1.0, 1) }, fmi3Error);
    assert!(f.one_error("fmi3SetFloat64").contains("independent variable"));
}

/// `fmi3DoStep` with every out-argument present.
fn do_step_outs(c: fmi3Instance, t: f64, h: f64) -> fmi3Status {
    let (mut a, mut b, mut e, mut last) = (0, 0, 0, 0.0);
    unsafe { fmi3DoStep(c, t, h, false, &mut a, &mut b, &mut e, &mut last) }
}

#[test]
fn null_and_out_of_range_arguments_are_errors_with_one_sentence() {
    type Call = fn(fmi3Instance) -> fmi3Status;
    let cases: &[(&str, Call, &str)] = &[
        ("fmi3GetFloat64", |c| unsafe { fmi3GetFloat64(c, null(), 1, null_mut(), 1) }, "is NULL"),
        ("fmi3GetFloat64", |c| unsafe { fmi3GetFloat64(c, &VR_Y, 1, &mut 0.0, 2) }, "nValues = 2"),
        ("fmi3SetFloat64", |c| unsafe { fmi3SetFloat64(c, &VR_U, 1, &f64::NAN, 1) }, "NaN"),
        ("fmi3SetFloat64", |c| unsafe { fmi3SetFloat64(c, &VR_K, 1, &1.0, 1) }, "cannot be set in state StepMode"),
        ("fmi3SetInt64", |c| unsafe { fmi3SetInt64(c, &VR_MODE, 1, &7, 1) }, "cannot be set in state StepMode"),
        ("fmi3GetFloat64", |c| unsafe { fmi3GetFloat64(c, &99, 1, &mut 0.0, 1) }, "value reference 99 is unknown"),
        ("fmi3SetBinary", |c| unsafe { fmi3SetBinary(c, &VR_BLOB, 1, &4, &null(), 1) }, "values[0] is NULL"),
        ("fmi3GetString", |c| unsafe { fmi3GetString(c, &VR_NAME, 1, null_mut(), 1) }, "is NULL"),
        ("fmi3DoStep", |c| do_step_outs(c, 0.5, 0.1), "must equal the FMU's current time"),
        ("fmi3DoStep", |c| do_step_outs(c, 0.0, -1.0), "greater than 0"),
        (
            "fmi3DoStep",
            |c| unsafe { fmi3DoStep(c, 0.0, 0.1, false, null_mut(), null_mut(), null_mut(), null_mut()) },
            "argument eventHandlingNeeded is NULL",
        ),
        (
            "fmi3DoStep",
            |c| unsafe { fmi3DoStep(c, 0.0, 0.1, false, &mut 0, &mut 0, &mut 0, null_mut()) },
            "argument lastSuccessfulTime is NULL",
        ),
        (
            "fmi3DoStep",
            |c| unsafe { fmi3DoStep(c, 0.0, 0.1, false, &mut 0, &mut 0, null_mut(), &mut 0.0) },
            "argument earlyReturn is NULL",
        ),
        ("fmi3SetFMUState", |c| unsafe { fmi3SetFMUState(c, null_mut()) }, "is NULL"),
        (
            "fmi3DeserializeFMUState",
            |c| unsafe { fmi3DeserializeFMUState(c, [1u8, 2, 3].as_ptr(), 3, &mut null_mut()) },
            "magic",
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            |c| unsafe { fmi3GetNumberOfVariableDependencies(c, VR_Y, null_mut()) },
            "is NULL",
        ),
        ("fmi3GetFloat32", |c| unsafe { fmi3GetFloat32(c, &0, 1, &mut 0.0, 1) }, "no Float32 variable"),
        ("fmi3GetClock", |c| unsafe { fmi3GetClock(c, &0, 1, &mut 0) }, "no clocks"),
    ];
    for (name, call, expected) in cases {
        let mut f = in_state(State::StepMode);
        assert_eq!(call(f.c), fmi3Error, "{name}");
        let message = f.one_error(name);
        assert!(message.contains(expected), "{name}: {message:?} should say {expected:?}");
        assert_eq!(f.state(), State::Error);
    }
    // A NULL instance: fmi3Error, nothing to log to, no crash.
    assert_eq!(
        unsafe { fmi3DoStep(null_mut(), 0.0, 0.1, false, null_mut(), null_mut(), null_mut(), null_mut()) },
        fmi3Error
    );
    unsafe { fmi3FreeInstance(null_mut()) };
}

#[test]
fn string_binary_and_enumeration_round_trip() {
    let f = Fmu::new();
    let blob = [0u8, 255, 7, 0];
    let (size, ptr) = (blob.len(), blob.as_ptr());
    unsafe {
        assert_eq!(fmi3SetBinary(f.c, &VR_BLOB, 1, &size, &ptr, 1), fmi3OK);
        assert_eq!(fmi3SetString(f.c, &VR_NAME, 1, &c"zwei".as_ptr(), 1), fmi3OK);
        assert_eq!(fmi3SetInt64(f.c, &VR_MODE, 1, &2, 1), fmi3OK);
        assert_eq!(fmi3SetInt64(f.c, &VR_MODE, 1, &3, 1), fmi3Error, "3 is no item");
    }
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi3SetBinary(f.c, &VR_BLOB, 1, &size, &ptr, 1), fmi3OK);
        assert_eq!(fmi3SetString(f.c, &VR_NAME, 1, &c"zwei".as_ptr(), 1), fmi3OK);
        assert_eq!(fmi3EnterInitializationMode(f.c, false, 0.0, 0.0, false, 0.0), fmi3OK);
        let (mut n, mut p, mut s, mut l) = (0usize, null(), null(), 0i64);
        assert_eq!(fmi3GetBinary(f.c, &VR_BLOB, 1, &mut n, &mut p, 1), fmi3OK);
        assert_eq!(std::slice::from_raw_parts(p, n), blob);
        assert_eq!(fmi3GetString(f.c, &VR_NAME, 1, &mut s, 1), fmi3OK);
        assert_eq!(CStr::from_ptr(s), c"zwei");
        assert_eq!(fmi3GetInt64(f.c, &VR_MODE, 1, &mut l, 1), fmi3OK);
        assert_eq!(l, 1);
    }
}

#[test]
fn fmu_states_continue_a_run_bit_for_bit_here_and_in_another_instance() {
    let a = in_state(State::StepMode);
    assert_eq!(a.step(0.0, 0.1), fmi3OK);
    let mut st: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(a.c, &mut st) }, fmi3OK);
    assert_eq!(a.step(0.1, 0.2), fmi3OK);
    let y = a.real(VR_Y);
    assert_eq!(unsafe { fmi3SetFMUState(a.c, st) }, fmi3OK);
    assert_eq!(a.step(0.1, 0.2), fmi3OK);
    assert_eq!(a.real(VR_Y).to_bits(), y.to_bits());
    let mut n = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(a.c, st, &mut n) }, fmi3OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(unsafe { fmi3SerializeFMUState(a.c, st, bytes.as_mut_ptr(), n) }, fmi3OK);
    let b = Fmu::new();
    let mut back: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3DeserializeFMUState(b.c, bytes.as_ptr(), n, &mut back) }, fmi3OK);
    assert_eq!(unsafe { fmi3SetFMUState(b.c, back) }, fmi3OK);
    assert_eq!(b.state(), State::StepMode);
    assert_eq!(b.step(0.1, 0.2), fmi3OK);
    assert_eq!(b.real(VR_Y).to_bits(), y.to_bits());
    assert_eq!(unsafe { fmi3FreeFMUState(a.c, &mut st) }, fmi3OK);
    assert_eq!(unsafe { fmi3FreeFMUState(b.c, &mut back) }, fmi3OK);
    assert!(st.is_null() && back.is_null());
}

#[test]
fn a_panic_is_fenced_as_fatal_and_only_free_works_after_it() {
    let mut f = in_state(State::Fatal);
    let message = f.one_error("fmi3DoStep");
    assert!(message.contains("panic") && message.contains("told to crash"), "{message}");
    assert_eq!(invoke(&f, Func::Reset), fmi3Error);
    assert_eq!(f.state(), State::Fatal);
}

#[test]
fn derivatives_and_dependencies_come_from_the_table() {
    let f = in_state(State::StepMode);
    let (mut d, mut a) = (0.0, 0.0);
    unsafe {
        assert_eq!(fmi3GetDirectionalDerivative(f.c, &VR_Y, 1, &VR_U, 1, &2.0, 1, &mut d, 1), fmi3OK);
        assert_eq!(fmi3GetAdjointDerivative(f.c, &VR_Y, 1, &VR_U, 1, &3.0, 1, &mut a, 1), fmi3OK);
    }
    // y = x + u: dy/du = 1, so J·2 = 2 and 3ᵀ·J = 3 (to the rounding of the affine probe's difference).
    assert!((d - 2.0).abs() < 1e-12 && (a - 3.0).abs() < 1e-12, "{d} {a}");
    let mut n = 9;
    assert_eq!(unsafe { fmi3GetNumberOfVariableDependencies(f.c, VR_Y, &mut n) }, fmi3OK);
    assert_eq!(n, 1);
    let (mut e, mut ind, mut ei, mut k) = (9, 9, 9, fmi3DependencyKind::fmi3Constant);
    assert_eq!(unsafe { fmi3GetVariableDependencies(f.c, VR_Y, &mut e, &mut ind, &mut ei, &mut k, 1) }, fmi3OK);
    assert_eq!((e, ind, ei, k), (0, VR_U, 0, fmi3DependencyKind::fmi3Dependent));
    assert_eq!(unsafe { fmi3GetNumberOfVariableDependencies(f.c, VR_K, &mut n) }, fmi3OK);
    assert_eq!(n, 0);
}
