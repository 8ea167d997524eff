//! The generic FMI 2.0 layer driven through its exported C functions with a toy model.
//!
//! Toy model: x' = -k·x (k a fixed parameter), x(t0) = x0, exact solution x(t) = x0·exp(-k (t - t0)) per step;
//! output y = gain·x + u with a tunable gain and an input u; an enumeration parameter, a boolean parameter,
//! an integer parameter with min/max, a calculated parameter tau = 1/k.
//!
//! The test logger: defining a C-variadic function in Rust is unstable, so the logger is a non-variadic
//! `extern "C" fn(env, instanceName, status, category, fmt, arg)` transmuted to `fmi2CallbackLogger`.
//! The layer always calls the logger with exactly one variadic argument (the message, for the format "%s").
//! On x86_64 (System V and Windows) and on non-Apple aarch64, the first variadic pointer argument is passed
//! exactly like a sixth fixed pointer argument, so reading it as `arg` is ABI-compatible there; the file is
//! compiled for those targets only.
#![cfg(any(target_arch = "x86_64", all(target_arch = "aarch64", not(target_vendor = "apple"))))]
#![allow(non_snake_case)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi_cs::fmi2::boundary::instance_mut;
use fmi_cs::fmi2::fmu_state::{self, Snapshot, FORMAT_VERSION};
use fmi_cs::fmi2::types::*;
use fmi_cs::fmi2::*;
use serde::{Deserialize, Serialize};

// -------------------------------------------------------------------------------------------------------------
// The toy model
// -------------------------------------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Toy {
    k: f64,
    gain: f64,
    u: f64,
    x0: f64,
    mode: i32,
    flag: bool,
    count: i32,
    crash: bool,
    x: f64,
    t: f64,
    steps: u64,
    #[serde(skip)]
    cache_rebuilt: bool,
}

impl Default for Toy {
    fn default() -> Self {
        Toy {
            k: 2.0,
            gain: 1.0,
            u: 0.0,
            x0: 1.0,
            mode: 1,
            flag: false,
            count: 3,
            crash: false,
            x: 0.0,
            t: 0.0,
            steps: 0,
            cache_rebuilt: false,
        }
    }
}

const VR_K: u32 = 0;
const VR_GAIN: u32 = 1;
const VR_U: u32 = 2;
const VR_Y: u32 = 3;
const VR_TAU: u32 = 4;
const VR_X0: u32 = 5;
const VR_X: u32 = 6;
const VR_MODE: u32 = 0;
const VR_COUNT: u32 = 1;
const VR_STEPS: u32 = 2;
const VR_FLAG: u32 = 0;
const VR_CRASH: u32 = 1;

const GUID: &str = "{8c4e810f-3df3-4a00-8276-176fa3c9f000}";

static VARIABLES: &[Variable<Toy>] = &[
    Variable {
        name: "k",
        value_reference: VR_K,
        description: "decay rate",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Real {
            unit: Some("1/s"),
            display_unit: None,
            min: None,
            max: Some(1000.0),
            get: |m| m.k,
            set: Some(|m, v| {
                if v <= 0.0 {
                    return Err(ModelError::invalid("k", v, "it must be positive"));
                }
                m.k = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "gain",
        value_reference: VR_GAIN,
        description: "output gain",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Real {
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            get: |m| m.gain,
            set: Some(|m, v| {
                m.gain = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "u",
        value_reference: VR_U,
        description: "input",
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            get: |m| m.u,
            set: Some(|m, v| {
                m.u = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "y",
        value_reference: VR_Y,
        description: "output",
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            get: |m| m.gain * m.x + m.u,
            set: None,
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "tau",
        value_reference: VR_TAU,
        description: "time constant",
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Real {
            unit: Some("s"),
            display_unit: None,
            min: None,
            max: None,
            get: |m| 1.0 / m.k,
            set: Some(|_, _| Ok(())),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "x0",
        value_reference: VR_X0,
        description: "initial state",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::Real {
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            get: |m| m.x0,
            set: Some(|m, v| {
                m.x0 = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "x",
        value_reference: VR_X,
        description: "state",
        causality: Causality::Local,
        variability: Variability::Continuous,
        initial: None,
        kind: Kind::Real {
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            get: |m| m.x,
            set: Some(|m, v| {
                m.x = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "mode",
        value_reference: VR_MODE,
        description: "an enumeration parameter",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Enumeration {
            type_name: "Mode",
            get: |m| m.mode,
            set: Some(|m, v| {
                m.mode = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "count",
        value_reference: VR_COUNT,
        description: "an integer parameter",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Integer {
            min: Some(0),
            max: Some(10),
            get: |m| m.count,
            set: Some(|m, v| {
                m.count = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "steps",
        value_reference: VR_STEPS,
        description: "steps done",
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: None,
        kind: Kind::Integer { min: None, max: None, get: |m| m.steps as i32, set: None },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "flag",
        value_reference: VR_FLAG,
        description: "a boolean parameter",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.flag,
            set: Some(|m, v| {
                m.flag = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
    Variable {
        name: "crash",
        value_reference: VR_CRASH,
        description: "panic in the next step",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.crash,
            set: Some(|m, v| {
                m.crash = v;
                Ok(())
            }),
        },
        initial_dependencies: None,
        dependencies: &[],
    },
];

static INFO: ModelInfo = ModelInfo {
    model_name: "Toy",
    model_identifier: "Toy",
    description: "x' = -k x",
    author: "",
    version: "1",
    license: "",
    capabilities: Capabilities::LAYER,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 0.1 },
    units: &[],
    enum_types: &[EnumType {
        name: "Mode",
        description: "",
        items: &[
            EnumItem { name: "A", value: 1, description: "" },
            EnumItem { name: "B", value: 2, description: "" },
            EnumItem { name: "C", value: 3, description: "" },
        ],
    }],
    generation_tool: fmi_cs::description::GENERATION_TOOL,
    log_categories: &[("logToy", "the toy's messages")],
};

impl Model for Toy {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn guid() -> &'static str {
        GUID
    }
    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }
    fn exit_initialization(&mut self, experiment: &Experiment, log: &mut dyn Log) -> ModelResult {
        self.t = experiment.start_time;
        self.x = self.x0;
        log.info("logToy", "initialized");
        Ok(())
    }
    fn do_step(&mut self, current_time: f64, step: f64, log: &mut dyn Log) -> ModelResult {
        if self.crash {
            panic!("the toy was told to crash");
        }
        if self.u > 100.0 {
            log.warning("logToy", &format!("u = {} is 100% too large for %s and %d and %n", self.u));
        }
        if self.u < -100.0 {
            return Err(ModelError::invalid("u", self.u, "it must be at least -100"));
        }
        self.x *= (-self.k * step).exp();
        self.t = current_time + step;
        self.steps += 1;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn after_deserialize(&mut self) -> ModelResult {
        self.cache_rebuilt = true;
        Ok(())
    }
}

mod toy_fmu {
    fmi_cs::export_fmi2!(super::Toy, mangled);
}
use toy_fmu::*;

// -------------------------------------------------------------------------------------------------------------
// Test harness: a capturing logger and an owned instance
// -------------------------------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct Record {
    instance: String,
    status: fmi2Status,
    category: String,
    format: String,
    message: String,
}

#[derive(Default)]
struct Sink {
    records: Mutex<Vec<Record>>,
}

type FixedLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_owned()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn capture(
    env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let sink = unsafe { &*(env as *const Sink) };
    let record = unsafe {
        Record { instance: text(instance), status, category: text(category), format: text(format), message: text(arg) }
    };
    sink.records.lock().unwrap().push(record);
}

fn logger() -> fmi2CallbackLogger {
    // SAFETY: see the module docs: the layer passes exactly one variadic pointer argument.
    unsafe { std::mem::transmute::<FixedLogger, fmi2CallbackLogger>(capture as FixedLogger) }
}

struct Fmu {
    c: fmi2Component,
    sink: Box<Sink>,
}

impl Fmu {
    fn with(name: &str, guid: &str, logging_on: bool) -> (fmi2Component, Box<Sink>) {
        let sink = Box::<Sink>::default();
        let callbacks = fmi2CallbackFunctions {
            logger: Some(logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const Sink as *mut c_void,
        };
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &callbacks,
                fmi2False,
                if logging_on { fmi2True } else { fmi2False },
            )
        };
        (c, sink)
    }

    fn new(name: &str) -> Fmu {
        let (c, sink) = Fmu::with(name, GUID, false);
        assert!(!c.is_null());
        Fmu { c, sink }
    }

    fn logging(name: &str) -> Fmu {
        let (c, sink) = Fmu::with(name, GUID, true);
        assert!(!c.is_null());
        Fmu { c, sink }
    }

    fn state(&self) -> State {
        unsafe { instance_mut::<Toy>(self.c) }.unwrap().state()
    }

    fn take(&self) -> Vec<Record> {
        std::mem::take(&mut *self.sink.records.lock().unwrap())
    }

    /// Takes the log and checks it is exactly one error sentence; returns it.
    fn one_error(&self) -> String {
        let records = self.take();
        assert_eq!(records.len(), 1, "expected one message, got {records:#?}");
        let r = &records[0];
        assert_eq!(r.status, fmi2Status::fmi2Error, "{r:?}");
        assert_eq!(r.category, "logStatusError");
        assert_eq!(r.format, "%s");
        r.message.clone()
    }

    fn setup(&self, start: f64, stop: Option<f64>) {
        let st =
            unsafe { fmi2SetupExperiment(self.c, fmi2False, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) };
        assert_eq!(st, fmi2Status::fmi2OK);
    }

    fn enter(&self) {
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, fmi2Status::fmi2OK);
    }

    fn exit(&self) {
        assert_eq!(unsafe { fmi2ExitInitializationMode(self.c) }, fmi2Status::fmi2OK);
    }

    fn init(&self, start: f64, stop: Option<f64>) {
        self.setup(start, stop);
        self.enter();
        self.exit();
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }

    fn real(&self, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) }, fmi2Status::fmi2OK);
        v
    }

    fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
    }

    fn set_int(&self, vr: u32, v: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
    }

    fn set_bool(&self, vr: u32, v: bool) -> fmi2Status {
        let v = v as fmi2Boolean;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &v) }
    }

    fn get_state(&self, state: &mut fmi2FMUstate) {
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, state) }, fmi2Status::fmi2OK);
    }

    fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, state, &mut size) }, fmi2Status::fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr().cast(), size) },
            fmi2Status::fmi2OK
        );
        bytes
    }

    fn deserialize(&self, bytes: &[u8], state: &mut fmi2FMUstate) -> fmi2Status {
        unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), state) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

const OK: fmi2Status = fmi2Status::fmi2OK;
const ERROR: fmi2Status = fmi2Status::fmi2Error;
const DISCARD: fmi2Status = fmi2Status::fmi2Discard;

/// Calls `func` with harmless arguments (no values, output slots that exist).
fn invoke(c: fmi2Component, func: Func) -> fmi2Status {
    let mut real = 0.0;
    let mut int = 0;
    let mut status = OK;
    let mut string: fmi2String = null();
    let mut size = 0usize;
    let mut slot: fmi2FMUstate = null_mut();
    let mut buf = [0u8; 4];
    unsafe {
        match func {
            Func::SetDebugLogging => fmi2SetDebugLogging(c, fmi2False, 0, null()),
            Func::FreeInstance => unreachable!("fmi2FreeInstance is allowed in every reachable state"),
            Func::SetupExperiment => fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            Func::EnterInitializationMode => fmi2EnterInitializationMode(c),
            Func::ExitInitializationMode => fmi2ExitInitializationMode(c),
            Func::Terminate => fmi2Terminate(c),
            Func::Reset => fmi2Reset(c),
            Func::GetReal => fmi2GetReal(c, null(), 0, null_mut()),
            Func::GetInteger => fmi2GetInteger(c, null(), 0, null_mut()),
            Func::GetBoolean => fmi2GetBoolean(c, null(), 0, null_mut()),
            Func::GetString => fmi2GetString(c, null(), 0, null_mut()),
            Func::SetReal => fmi2SetReal(c, null(), 0, null()),
            Func::SetInteger => fmi2SetInteger(c, null(), 0, null()),
            Func::SetBoolean => fmi2SetBoolean(c, null(), 0, null()),
            Func::SetString => fmi2SetString(c, null(), 0, null()),
            Func::GetFMUstate => {
                let s = fmi2GetFMUstate(c, &mut slot);
                fmi2FreeFMUstate(null_mut(), &mut slot);
                s
            }
            Func::SetFMUstate => fmi2SetFMUstate(c, null_mut()),
            Func::FreeFMUstate => fmi2FreeFMUstate(c, &mut slot),
            Func::SerializedFMUstateSize => fmi2SerializedFMUstateSize(c, null_mut(), &mut size),
            Func::SerializeFMUstate => fmi2SerializeFMUstate(c, null_mut(), buf.as_mut_ptr().cast(), 4),
            Func::DeSerializeFMUstate => fmi2DeSerializeFMUstate(c, buf.as_ptr().cast(), 4, &mut slot),
            Func::GetDirectionalDerivative => fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            Func::SetRealInputDerivatives => fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            Func::GetRealOutputDerivatives => fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            Func::DoStep => fmi2DoStep(c, 0.0, 0.1, fmi2False),
            Func::CancelStep => fmi2CancelStep(c),
            Func::GetStatus => fmi2GetStatus(c, fmi2StatusKind::fmi2DoStepStatus, &mut status),
            Func::GetRealStatus => fmi2GetRealStatus(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut real),
            Func::GetIntegerStatus => fmi2GetIntegerStatus(c, fmi2StatusKind::fmi2DoStepStatus, &mut int),
            Func::GetBooleanStatus => fmi2GetBooleanStatus(c, fmi2StatusKind::fmi2Terminated, &mut int),
            Func::GetStringStatus => fmi2GetStringStatus(c, fmi2StatusKind::fmi2PendingStatus, &mut string),
        }
    }
}

/// A fresh instance brought into `state`.
fn in_state(state: State) -> Fmu {
    let fmu = Fmu::new("probe");
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            fmu.setup(0.0, None);
            fmu.enter();
        }
        State::StepComplete => fmu.init(0.0, None),
        State::Terminated => {
            fmu.init(0.0, None);
            assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
        }
        State::Error => {
            fmu.init(0.0, None);
            assert_eq!(fmu.set_real(VR_Y, 1.0), ERROR);
        }
        State::Fatal => {
            fmu.init(0.0, None);
            assert_eq!(fmu.set_bool(VR_CRASH, true), OK);
            assert_eq!(fmu.step(0.0, 0.1), fmi2Status::fmi2Fatal);
        }
        other => panic!("{other} cannot be reached"),
    }
    assert_eq!(fmu.state(), state);
    fmu.take();
    fmu
}

const REACHABLE: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
    State::Fatal,
];

// -------------------------------------------------------------------------------------------------------------
// Tests
// -------------------------------------------------------------------------------------------------------------

#[test]
fn instance_is_send() {
    fn send<T: Send>() {}
    send::<Instance<Toy>>();
    send::<FmuState<Toy>>();
}

#[test]
fn version_and_platform() {
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetVersion()) }.to_str().unwrap(), "2.0");
    assert_eq!(unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }.to_str().unwrap(), "default");
}

#[test]
fn lifecycle_follows_the_exact_solution() {
    let fmu = Fmu::new("life");
    assert_eq!(fmu.state(), State::Instantiated);
    assert_eq!(unsafe { instance_mut::<Toy>(fmu.c) }.unwrap().resource_location(), Some("file:///tmp/resources"));
    // Before initialization: parameters with a start value and inputs.
    assert_eq!(fmu.set_real(VR_K, 0.5), OK);
    assert_eq!(fmu.set_real(VR_X0, 2.0), OK);
    assert_eq!(fmu.set_real(VR_U, 0.25), OK);
    assert_eq!(fmu.set_int(VR_MODE, 2), OK);
    fmu.setup(1.0, Some(3.0));
    fmu.enter();
    assert_eq!(fmu.state(), State::InitializationMode);
    assert_eq!(fmu.set_real(VR_GAIN, 3.0), OK);
    assert_eq!(fmu.real(VR_K), 0.5);
    fmu.exit();
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(fmu.real(VR_Y), 3.0 * 2.0 + 0.25);
    assert_eq!(fmu.real(VR_TAU), 2.0);

    let h = 0.125; // exact in binary: t hits 3.0 exactly
    let mut t = 1.0;
    let mut x = 2.0f64;
    for n in 0..16 {
        if n == 8 {
            assert_eq!(fmu.set_real(VR_GAIN, -1.0), OK, "tunable after initialization");
            assert_eq!(fmu.set_real(VR_U, 4.0), OK, "input after initialization");
        }
        assert_eq!(fmu.step(t, h), OK);
        t += h;
        x *= (-0.5 * h).exp();
        let (gain, u) = if n >= 8 { (-1.0, 4.0) } else { (3.0, 0.25) };
        assert_eq!(fmu.real(VR_X), x);
        assert_eq!(fmu.real(VR_Y), gain * x + u);
        assert!((fmu.real(VR_X) - 2.0 * (-0.5 * (t - 1.0)).exp()).abs() < 1e-14);
    }
    let mut steps = 0;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &VR_STEPS, 1, &mut steps) }, OK);
    assert_eq!(steps, 16);
    let mut last = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut last) }, OK);
    assert_eq!(last, 3.0);
    assert_eq!(fmu.step(3.0, h), ERROR, "beyond the stop time");
    assert!(fmu.one_error().contains("after the stop time 3"));
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.init(0.0, None);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert_eq!(fmu.state(), State::Terminated);
    assert_eq!(fmu.real(VR_X), 1.0, "values can be read after fmi2Terminate");
    assert!(fmu.take().is_empty(), "nothing is logged with logging off and no errors");
}

#[test]
fn every_state_table_violation_is_an_error_with_one_sentence() {
    let mut checked = 0;
    for state in REACHABLE {
        for &func in Func::ALL {
            if func == Func::FreeInstance || func.allowed_in(state) {
                continue;
            }
            let fmu = in_state(state);
            assert_eq!(invoke(fmu.c, func), ERROR, "{func} in {state}");
            let message = fmu.one_error();
            assert_eq!(message, format!("{} is not allowed in state {}.", func.name(), state.name()));
            let expected = if state == State::Fatal { State::Fatal } else { State::Error };
            assert_eq!(fmu.state(), expected, "{func} in {state}");
            checked += 1;
        }
    }
    eprintln!("{checked} state-table violations checked");
    assert!(checked > 80, "{checked} violations checked");
}

#[test]
fn calls_allowed_by_the_table_are_accepted_in_each_state() {
    // The harmless calls that must succeed where the table allows them.
    let ok_when_allowed =
        [Func::SetDebugLogging, Func::GetReal, Func::SetReal, Func::GetFMUstate, Func::FreeFMUstate, Func::Reset];
    for state in REACHABLE {
        for func in ok_when_allowed {
            if func.allowed_in(state) {
                let fmu = in_state(state);
                assert_eq!(invoke(fmu.c, func), OK, "{func} in {state}");
                assert!(fmu.take().is_empty());
            }
        }
    }
}

#[test]
fn examples_from_the_state_machine() {
    let fmu = in_state(State::InitializationMode);
    assert_eq!(fmu.step(0.0, 0.1), ERROR);
    assert_eq!(fmu.one_error(), "fmi2DoStep is not allowed in state InitializationMode.");
    let fmu = in_state(State::Instantiated);
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &VR_K, 1, &mut v) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetReal is not allowed in state Instantiated.");
    let fmu = in_state(State::StepComplete);
    assert_eq!(unsafe { fmi2CancelStep(fmu.c) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2CancelStep is not allowed in state StepComplete.");
    // In the Error state: get and reset work, stepping does not.
    let fmu = in_state(State::Error);
    assert_eq!(fmu.real(VR_X), 1.0);
    assert_eq!(fmu.step(0.0, 0.1), ERROR);
    assert_eq!(fmu.one_error(), "fmi2DoStep is not allowed in state Error.");
}

#[test]
fn null_instance_is_an_error_everywhere() {
    for &func in Func::ALL {
        if func == Func::FreeInstance {
            continue;
        }
        let expected = if func == Func::FreeFMUstate { OK } else { ERROR };
        assert_eq!(invoke(null_mut(), func), expected, "{func}");
    }
    unsafe { fmi2FreeInstance(null_mut()) };
}

#[test]
fn null_arrays_and_strings() {
    let fmu = in_state(State::StepComplete);
    // nvr = 0 with NULL arrays is fine.
    assert_eq!(unsafe { fmi2GetReal(fmu.c, null(), 0, null_mut()) }, OK);
    assert_eq!(unsafe { fmi2SetBoolean(fmu.c, null(), 0, null()) }, OK);
    // nvr > 0 with a NULL array is not.
    let mut v = 0.0;
    assert_eq!(unsafe { fmi2GetReal(fmu.c, null(), 1, &mut v) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetReal: argument vr is NULL although its length is 1.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.init(0.0, None);
    assert_eq!(unsafe { fmi2GetReal(fmu.c, &VR_K, 1, null_mut()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetReal: argument value is NULL although its length is 1.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2SetInteger(fmu.c, &VR_MODE, 1, null()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetInteger: argument value is NULL although its length is 1.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    // Strings.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, null()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetDebugLogging: argument categories is NULL although its length is 1.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    let cats = [c"logEvents".as_ptr(), null()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 2, cats.as_ptr()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetDebugLogging: argument categories[1] is NULL.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    let strings = [null::<c_char>()];
    assert_eq!(unsafe { fmi2SetString(fmu.c, &0, 1, strings.as_ptr()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetString: argument value[0] is NULL.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    // Out-parameters.
    fmu.init(0.0, None);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind::fmi2LastSuccessfulTime, null_mut()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetRealStatus: argument value is NULL.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, null_mut()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetFMUstate: argument FMUstate is NULL.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, null_mut()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetFMUstate: argument FMUstate is NULL.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    let mut slot: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut slot) }, OK, "freeing a NULL state is a no-op");
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, null_mut()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2FreeFMUstate: argument FMUstate is NULL.");
}

#[test]
fn instantiate_rejects_bad_arguments() {
    // Wrong GUID: NULL and one logged sentence.
    let (c, sink) = Fmu::with("wrong", "{not-the-guid}", false);
    assert!(c.is_null());
    let records = sink.records.lock().unwrap().clone();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].status, ERROR);
    assert_eq!(records[0].instance, "wrong");
    assert!(
        records[0].message.starts_with("fmi2Instantiate: the GUID \"{not-the-guid}\" does not match"),
        "{:?}",
        records[0]
    );
    assert!(records[0].message.contains(GUID));

    let sink = Box::<Sink>::default();
    let callbacks = fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: &*sink as *const Sink as *mut c_void,
    };
    let guid = CString::new(GUID).unwrap();
    let me = unsafe {
        fmi2Instantiate(c"me".as_ptr(), fmi2Type::fmi2ModelExchange, guid.as_ptr(), null(), &callbacks, 0, 0)
    };
    assert!(me.is_null());
    let odd = unsafe { fmi2Instantiate(c"odd".as_ptr(), fmi2Type(7), guid.as_ptr(), null(), &callbacks, 0, 0) };
    assert!(odd.is_null());
    let no_name =
        unsafe { fmi2Instantiate(null(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), &callbacks, 0, 0) };
    assert!(no_name.is_null());
    let no_guid =
        unsafe { fmi2Instantiate(c"g".as_ptr(), fmi2Type::fmi2CoSimulation, null(), null(), &callbacks, 0, 0) };
    assert!(no_guid.is_null());
    let messages: Vec<String> = sink.records.lock().unwrap().iter().map(|r| r.message.clone()).collect();
    assert_eq!(
        messages,
        [
            "fmi2Instantiate: fmuType is fmi2ModelExchange; Toy supports fmi2CoSimulation only.",
            "fmi2Instantiate: fmuType is the unknown value 7; Toy supports fmi2CoSimulation only.",
            "fmi2Instantiate: argument instanceName is NULL.",
            "fmi2Instantiate: argument fmuGUID is NULL.",
        ]
    );

    // NULL callbacks, NULL logger, NULL resource location: works, logs nothing, crashes nothing.
    let c =
        unsafe { fmi2Instantiate(c"quiet".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), null(), 0, 1) };
    assert!(!c.is_null());
    assert_eq!(unsafe { fmi2DoStep(c, 0.0, 1.0, 0) }, ERROR);
    unsafe { fmi2FreeInstance(c) };
    let no_logger = fmi2CallbackFunctions { logger: None, ..callbacks };
    let c = unsafe {
        fmi2Instantiate(c"quiet".as_ptr(), fmi2Type::fmi2CoSimulation, guid.as_ptr(), null(), &no_logger, 0, 1)
    };
    assert!(!c.is_null());
    let bad = unsafe {
        fmi2Instantiate(c"bad".as_ptr(), fmi2Type::fmi2CoSimulation, c"x".as_ptr(), null(), &no_logger, 0, 1)
    };
    assert!(bad.is_null());
    unsafe { fmi2FreeInstance(c) };
    // A NULL componentEnvironment is passed back as is.
    unsafe extern "C" fn null_env(
        env: fmi2ComponentEnvironment,
        _: fmi2String,
        _: fmi2Status,
        _: fmi2String,
        _: fmi2String,
        _: *const c_char,
    ) {
        assert!(env.is_null());
        NULL_ENV_CALLS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    }
    static NULL_ENV_CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let cb = fmi2CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<FixedLogger, fmi2CallbackLogger>(null_env as FixedLogger) }),
        componentEnvironment: null_mut(),
        ..callbacks
    };
    let bad = unsafe { fmi2Instantiate(c"bad".as_ptr(), fmi2Type::fmi2CoSimulation, c"x".as_ptr(), null(), &cb, 0, 1) };
    assert!(bad.is_null());
    assert_eq!(NULL_ENV_CALLS.load(std::sync::atomic::Ordering::SeqCst), 1);
}

#[test]
fn unknown_value_references_are_named() {
    let fmu = in_state(State::StepComplete);
    let vr = [VR_K, 99];
    let mut v = [0.0; 2];
    assert_eq!(unsafe { fmi2GetReal(fmu.c, vr.as_ptr(), 2, v.as_mut_ptr()) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetReal: value reference 99 is unknown: no Real variable has it.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.init(0.0, None);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetInteger(fmu.c, &77, 1, &mut i) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetInteger: value reference 77 is unknown: no Integer variable has it.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.init(0.0, None);
    assert_eq!(unsafe { fmi2GetBoolean(fmu.c, &5, 1, &mut i) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetBoolean: value reference 5 is unknown: no Boolean variable has it.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    fmu.init(0.0, None);
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(fmu.c, &0, 1, &mut s) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2GetString: value reference 0 is unknown: no String variable has it.");
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(fmu.set_real(42, 1.0), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetReal: value reference 42 is unknown: no Real variable has it.");
    // Nothing was set before the unknown reference was found.
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    let vr = [VR_GAIN, 42];
    let vals = [7.0, 8.0];
    assert_eq!(unsafe { fmi2SetReal(fmu.c, vr.as_ptr(), 2, vals.as_ptr()) }, ERROR);
    fmu.take();
    assert_eq!(unsafe { instance_mut::<Toy>(fmu.c) }.unwrap().model().gain, 1.0);
}

#[test]
fn settability_follows_causality_variability_and_state() {
    // Instantiated.
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_Y, 1.0), ERROR);
    assert_eq!(
        fmu.one_error(),
        "fmi2SetReal: y (value reference 3) cannot be set in state Instantiated: outputs cannot be set."
    );
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_TAU, 1.0), ERROR);
    assert_eq!(
        fmu.one_error(),
        "fmi2SetReal: tau (value reference 4) cannot be set in state Instantiated: calculated parameters cannot be set."
    );
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_X, 1.0), ERROR, "a local with initial = calculated");
    assert!(fmu.one_error().contains("initial = exact or approx"));
    // Initialization mode.
    let fmu = in_state(State::InitializationMode);
    assert_eq!(fmu.set_real(VR_K, 3.0), OK);
    assert_eq!(fmu.set_real(VR_U, 3.0), OK);
    assert_eq!(fmu.set_bool(VR_FLAG, true), OK);
    assert_eq!(fmu.set_int(VR_COUNT, 10), OK);
    // After initialization.
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_real(VR_GAIN, 2.0), OK);
    assert_eq!(fmu.set_bool(VR_FLAG, true), OK);
    assert_eq!(fmu.set_int(VR_COUNT, 0), OK);
    assert_eq!(fmu.set_real(VR_K, 3.0), ERROR);
    assert_eq!(
        fmu.one_error(),
        "fmi2SetReal: k (value reference 0) cannot be set in state StepComplete: after initialization only inputs and tunable parameters can be set."
    );
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_int(VR_MODE, 2), ERROR, "a fixed enumeration");
    assert!(fmu.one_error().contains("mode (value reference 0) cannot be set in state StepComplete"));
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_int(VR_STEPS, 2), ERROR);
    assert!(fmu.one_error().contains("outputs cannot be set"));
    // Model setter errors and layer range checks.
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_K, -1.0), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetReal: k = -1 is invalid: it must be positive.");
    assert_eq!(fmu.state(), State::Error);
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_K, 1e6), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetReal: k = 1000000 is invalid: it is above its max = 1000.");
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_real(VR_GAIN, f64::NAN), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetReal: gain = NaN is invalid: a value must be a number.");
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_int(VR_COUNT, 11), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetInteger: count = 11 is invalid: it is above its max = 10.");
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_int(VR_COUNT, -1), ERROR);
    assert_eq!(fmu.one_error(), "fmi2SetInteger: count = -1 is invalid: it is below its min = 0.");
    let fmu = in_state(State::Instantiated);
    assert_eq!(fmu.set_int(VR_MODE, 4), ERROR);
    assert_eq!(
        fmu.one_error(),
        "fmi2SetInteger: mode = 4 is invalid: it is no item of the enumeration Mode (A=1, B=2, C=3)."
    );
}

#[test]
fn do_step_checks_time_and_step() {
    let cases: [(f64, f64, &str); 6] = [
        (0.5, 0.1, "currentCommunicationPoint = 0.5 is invalid: it must equal the FMU's current time 0"),
        (f64::NAN, 0.1, "currentCommunicationPoint = NaN is invalid: it must be finite."),
        (0.0, 0.0, "communicationStepSize = 0 is invalid: it must be finite and greater than 0."),
        (0.0, -0.1, "communicationStepSize = -0.1 is invalid"),
        (0.0, f64::INFINITY, "communicationStepSize = inf is invalid"),
        (0.0, 2.5, "the step from 0 ends at 2.5, after the stop time 2 set by fmi2SetupExperiment."),
    ];
    for (t, h, expected) in cases {
        let fmu = Fmu::new("steps");
        fmu.init(0.0, Some(2.0));
        fmu.take();
        assert_eq!(fmu.step(t, h), ERROR, "{t} {h}");
        let message = fmu.one_error();
        assert!(message.starts_with("fmi2DoStep: "), "{message}");
        assert!(message.contains(expected), "{message}");
    }
    // Within the tolerance is fine; the model then continues from the importer's time.
    let fmu = Fmu::new("tolerance");
    fmu.init(0.0, Some(2.0));
    assert_eq!(fmu.step(0.0, 1.0), OK);
    assert_eq!(fmu.step(1.0 + 5e-10, 1.0), OK);
    assert_eq!(fmu.step(2.0, 1e-10), OK, "within the tolerance of the stop time");
    assert!(fmu.take().is_empty());
    // A model error in a step.
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_real(VR_U, -200.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), ERROR);
    assert_eq!(fmu.one_error(), "fmi2DoStep: u = -200 is invalid: it must be at least -100.");
    assert_eq!(fmu.state(), State::Error);
}

#[test]
fn reset_after_error_returns_to_instantiated_with_defaults() {
    let fmu = Fmu::new("reset");
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, [c"logToy".as_ptr()].as_ptr()) }, OK);
    assert_eq!(fmu.set_real(VR_X0, 5.0), OK);
    fmu.init(0.0, Some(1.0));
    assert_eq!(fmu.step(0.0, 0.5), OK);
    assert_eq!(fmu.real(VR_X0), 5.0);
    fmu.take();
    assert_eq!(fmu.set_real(99, 0.0), ERROR);
    fmu.one_error();
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, OK);
    assert_eq!(fmu.state(), State::Instantiated);
    let instance = unsafe { instance_mut::<Toy>(fmu.c) }.unwrap();
    assert_eq!(*instance.model(), Toy::default());
    assert!(instance.experiment().is_none());
    assert!(instance.logger().logging_on() && instance.logger().category_enabled("logToy"));
    assert!(!instance.logger().category_enabled("logEvents"));
    // A full run again, and the logging settings were kept (the toy's info message arrives).
    fmu.init(0.0, Some(1.0));
    let records = fmu.take();
    assert_eq!(records.len(), 1);
    assert_eq!(
        (records[0].instance.as_str(), records[0].category.as_str(), records[0].message.as_str()),
        ("reset", "logToy", "initialized")
    );
    assert_eq!(fmu.step(0.0, 1.0), OK);
    assert_eq!(fmu.real(VR_X), (-2.0f64).exp());
}

/// Steps `n` times by `h` from the instance's current time, returning the bits of (x, y) after each step.
fn trajectory(fmu: &Fmu, n: usize, h: f64) -> Vec<(u64, u64)> {
    let mut out = Vec::new();
    let mut t = unsafe { instance_mut::<Toy>(fmu.c) }.unwrap().model().t;
    for i in 0..n {
        if i == n / 2 {
            assert_eq!(fmu.set_real(VR_U, 0.5 + i as f64), OK);
        }
        assert_eq!(fmu.step(t, h), OK);
        t += h;
        out.push((fmu.real(VR_X).to_bits(), fmu.real(VR_Y).to_bits()));
    }
    out
}

#[test]
fn get_set_fmu_state_continues_bit_identically() {
    let fmu = in_state(State::StepComplete);
    let h = 0.1; // not exact in binary: time accumulates rounding, which the state must carry
    trajectory(&fmu, 7, h);
    let mut state: fmi2FMUstate = null_mut();
    fmu.get_state(&mut state);
    assert!(!state.is_null());
    let first = trajectory(&fmu, 20, h);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    let second = trajectory(&fmu, 20, h);
    assert_eq!(first, second);

    // Passing the same pointer again overwrites it in place.
    let before = state;
    fmu.get_state(&mut state);
    assert_eq!(state, before);
    let third = trajectory(&fmu, 5, h);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(trajectory(&fmu, 5, h), third);

    // Restoring after an error brings back the state machine's state.
    assert_eq!(fmu.set_real(VR_K, 1.0), ERROR);
    fmu.take();
    assert_eq!(fmu.state(), State::Error);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(fmu.state(), State::StepComplete);
    assert_eq!(trajectory(&fmu, 5, h), third);

    // A state taken in Instantiated takes the instance back there.
    let other = in_state(State::Instantiated);
    let mut early: fmi2FMUstate = null_mut();
    other.get_state(&mut early);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, early) }, OK);
    assert_eq!(fmu.state(), State::Instantiated);

    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut state) }, OK);
    assert!(state.is_null());
    assert_eq!(unsafe { fmi2FreeFMUstate(other.c, &mut early) }, OK);
    assert!(early.is_null());
    assert!(fmu.take().is_empty());
}

#[test]
fn serialized_state_continues_bit_identically_in_another_instance() {
    let a = in_state(State::StepComplete);
    assert_eq!(a.set_real(VR_GAIN, 1.5), OK);
    trajectory(&a, 9, 0.1);
    let mut state: fmi2FMUstate = null_mut();
    a.get_state(&mut state);
    let bytes = a.serialize(state);
    assert_eq!(bytes[..4], fmu_state::MAGIC);
    assert_eq!(bytes, a.serialize(state), "serialization is deterministic");
    // A buffer that is too small.
    let mut small = vec![0u8; bytes.len() - 1];
    assert_eq!(unsafe { fmi2SerializeFMUstate(a.c, state, small.as_mut_ptr().cast(), small.len()) }, ERROR);
    assert!(a.one_error().contains("is too small"));
    assert_eq!(unsafe { fmi2Reset(a.c) }, OK);
    assert_eq!(unsafe { fmi2SetFMUstate(a.c, state) }, OK);
    let first = trajectory(&a, 20, 0.1);

    let b = in_state(State::Instantiated);
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(b.deserialize(&bytes, &mut restored), OK);
    assert!(!restored.is_null());
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, OK);
    assert_eq!(b.state(), State::StepComplete);
    assert!(unsafe { instance_mut::<Toy>(b.c) }.unwrap().model().cache_rebuilt, "after_deserialize was called");
    assert_eq!(trajectory(&b, 20, 0.1), first);
    // Deserializing into an existing state overwrites it.
    let before = restored;
    assert_eq!(b.deserialize(&bytes, &mut restored), OK);
    assert_eq!(restored, before);

    // States outlive their instance and can be freed afterwards (c = NULL or another instance).
    drop(a);
    assert_eq!(unsafe { fmi2FreeFMUstate(null_mut(), &mut state) }, OK);
    assert!(state.is_null());
    assert_eq!(unsafe { fmi2FreeFMUstate(b.c, &mut restored) }, OK);
    assert!(restored.is_null());
}

#[test]
fn corrupted_truncated_and_foreign_blobs_are_rejected() {
    let a = in_state(State::StepComplete);
    trajectory(&a, 3, 0.1);
    let mut state: fmi2FMUstate = null_mut();
    a.get_state(&mut state);
    let bytes = a.serialize(state);
    assert_eq!(unsafe { fmi2FreeFMUstate(a.c, &mut state) }, OK);

    // Every single-bit flip.
    let mut flips = 0;
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut bad = bytes.clone();
            bad[i] ^= 1 << bit;
            assert!(fmu_state::deserialize::<Toy>(&bad).is_err(), "flip of bit {bit} in byte {i} accepted");
            flips += 1;
        }
    }
    assert!(flips > 400);
    // Every truncation, and trailing bytes.
    for n in 0..bytes.len() {
        assert!(fmu_state::deserialize::<Toy>(&bytes[..n]).is_err(), "truncation to {n} accepted");
    }
    let mut long = bytes.clone();
    long.push(0);
    let message = fmu_state::deserialize::<Toy>(&long).unwrap_err();
    assert!(message.contains("1 trailing bytes"), "{message}");

    // Through the C API: each rejection is an error with a clear sentence, and the slot stays NULL.
    let b = in_state(State::Instantiated);
    let check = |blob: &[u8], expected: &str| {
        let mut slot: fmi2FMUstate = null_mut();
        assert_eq!(b.deserialize(blob, &mut slot), ERROR);
        assert!(slot.is_null());
        let message = b.one_error();
        assert!(message.starts_with("fmi2DeSerializeFMUstate: the "), "{message}");
        assert!(message.contains(expected), "{message} lacks {expected}");
    };
    let mut flipped = bytes.clone();
    let mid = bytes.len() / 2;
    flipped[mid] ^= 0x10;
    check(&flipped, "is corrupted: its CRC-32");
    check(&bytes[..bytes.len() - 3], "is truncated");
    check(&bytes[..6], "is truncated");
    check(b"PK\x03\x04 this is a zip file, not a state", "do not start with the magic bytes \"F2CS\"");
    check(&[], "the 0 bytes are not a serialized FMU state");

    // Version and GUID with a valid checksum.
    let reseal = |mut blob: Vec<u8>| {
        let n = blob.len() - 4;
        let crc = crc32fast::hash(&blob[..n]);
        blob[n..].copy_from_slice(&crc.to_le_bytes());
        blob
    };
    // An older and a future layout are both refused, and so is another version of the model's own encoding.
    for other in [FORMAT_VERSION - 1, FORMAT_VERSION + 1] {
        let mut v = bytes.clone();
        v[4..8].copy_from_slice(&other.to_le_bytes());
        check(&reseal(v), &format!("has format version {other}; this FMU reads version {FORMAT_VERSION} only."));
    }
    for other in [0, Toy::STATE_VERSION + 1] {
        let mut v = bytes.clone();
        v[8..12].copy_from_slice(&other.to_le_bytes());
        let expected =
            format!("holds the model's state in version {other}; this FMU reads version {} only.", Toy::STATE_VERSION);
        check(&reseal(v), &expected);
    }
    let mut foreign = bytes.clone();
    let g = 16 + 1; // a character inside the GUID
    foreign[g] = b'X';
    check(&reseal(foreign), "belongs to the FMU with GUID");
    // A valid frame around a payload that postcard cannot decode.
    let guid = GUID.as_bytes();
    let mut junk = Vec::new();
    junk.extend_from_slice(&fmu_state::MAGIC);
    junk.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    junk.extend_from_slice(&Toy::STATE_VERSION.to_le_bytes());
    junk.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    junk.extend_from_slice(guid);
    junk.extend_from_slice(&3u64.to_le_bytes());
    junk.extend_from_slice(&[0xff, 0xff, 0xff]);
    junk.extend_from_slice(&[0; 4]);
    check(&reseal(junk), "could not be decoded");
    // A valid frame around a valid payload with a byte left over.
    let snapshot = Snapshot { state: State::StepComplete, experiment: None, model: Toy::default() };
    let mut payload = postcard::to_allocvec(&snapshot).unwrap();
    payload.push(0);
    let mut extra = Vec::new();
    extra.extend_from_slice(&fmu_state::MAGIC);
    extra.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    extra.extend_from_slice(&Toy::STATE_VERSION.to_le_bytes());
    extra.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    extra.extend_from_slice(guid);
    extra.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    extra.extend_from_slice(&payload);
    extra.extend_from_slice(&[0; 4]);
    check(&reseal(extra), "1 bytes of its payload are left over");
    // The layer's own encoding of the snapshot round-trips.
    let snapshot = Snapshot { state: State::StepComplete, experiment: None, model: Toy::default() };
    let encoded = fmu_state::serialize(&snapshot).unwrap();
    assert_eq!(fmu_state::deserialize::<Toy>(&encoded).unwrap(), snapshot);
}

#[test]
fn two_instances_are_independent() {
    let a = Fmu::new("a");
    let b = Fmu::new("b");
    assert_eq!(a.set_real(VR_K, 1.0), OK);
    assert_eq!(b.set_real(VR_K, 3.0), OK);
    a.init(0.0, None);
    b.init(10.0, None);
    let (mut xa, mut xb) = (1.0f64, 1.0f64);
    for n in 0..10 {
        assert_eq!(a.step(n as f64 * 0.25, 0.25), OK);
        assert_eq!(b.step(10.0 + n as f64 * 0.5, 0.5), OK);
        xa *= (-0.25f64).exp();
        xb *= (-1.5f64).exp();
        assert_eq!(a.real(VR_X), xa);
        assert_eq!(b.real(VR_X), xb);
    }
    // An error in one leaves the other alone, and goes to its own logger.
    assert_eq!(a.step(99.0, 1.0), ERROR);
    assert!(a.one_error().contains("99"));
    assert!(b.take().is_empty());
    assert_eq!(b.state(), State::StepComplete);
    assert_eq!(b.step(15.0, 0.5), OK);
    // Instances on different threads at the same time.
    let handles: Vec<_> = (0..4)
        .map(|i| {
            std::thread::spawn(move || {
                let fmu = Fmu::new(&format!("thread{i}"));
                assert_eq!(fmu.set_real(VR_K, 1.0 + i as f64), OK);
                fmu.init(0.0, None);
                for n in 0..100 {
                    assert_eq!(fmu.step(n as f64 * 0.01, 0.01), OK);
                }
                fmu.real(VR_X)
            })
        })
        .collect();
    for (i, h) in handles.into_iter().enumerate() {
        let x = h.join().unwrap();
        assert!((x - (-(1.0 + i as f64)).exp()).abs() < 1e-12);
    }
}

#[test]
fn percent_signs_arrive_intact_and_warnings_are_warnings() {
    let fmu = Fmu::logging("100%s%n");
    fmu.init(0.0, None);
    fmu.take();
    assert_eq!(fmu.set_real(VR_U, 150.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::fmi2Warning);
    let records = fmu.take();
    assert_eq!(records.len(), 1, "{records:#?}");
    let r = &records[0];
    assert_eq!(r.instance, "100%s%n");
    assert_eq!(r.status, fmi2Status::fmi2Warning);
    assert_eq!(r.category, "logToy");
    assert_eq!(r.format, "%s");
    assert_eq!(r.message, "u = 150 is 100% too large for %s and %d and %n");
    // An error message with a % in it (the unknown category's name).
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, [c"log%s%n".as_ptr()].as_ptr()) }, ERROR);
    let message = fmu.one_error();
    assert!(
        message.starts_with(
            "fmi2SetDebugLogging: the log category \"log%s%n\" is unknown; known categories are logEvents,"
        ),
        "{message}"
    );
    assert!(message.contains("logToy"));
}

#[test]
fn debug_logging_filters_everything_but_errors() {
    let fmu = Fmu::new("filter");
    fmu.init(0.0, None);
    assert_eq!(fmu.set_real(VR_U, 150.0), OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::fmi2Warning, "the status is a warning even when not logged");
    assert!(fmu.take().is_empty());
    // Only logStatusWarning: the warning, not the toy's info.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 1, [c"logStatusWarning".as_ptr()].as_ptr()) }, OK);
    assert_eq!(fmu.step(0.1, 0.1), fmi2Status::fmi2Warning);
    assert_eq!(fmu.take().len(), 1);
    // nCategories = 0: all categories.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2False, 0, null()) }, OK);
    assert_eq!(fmu.step(0.2, 0.1), fmi2Status::fmi2Warning);
    assert!(fmu.take().is_empty());
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 0, null()) }, OK);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    let records = fmu.take();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].category, "logEvents");
    assert_eq!(records[0].message, "fmi2Terminate: StepComplete -> Terminated.");
    // Errors are logged with logging off.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2False, 0, null()) }, OK);
    assert_eq!(fmu.step(0.3, 0.1), ERROR);
    assert_eq!(fmu.one_error(), "fmi2DoStep is not allowed in state Terminated.");
    // An unknown category changes nothing.
    let fmu = Fmu::new("unknown");
    let cats = [c"logToy".as_ptr(), c"logNothing".as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 2, cats.as_ptr()) }, ERROR);
    assert!(fmu.one_error().contains("\"logNothing\" is unknown"));
    let instance = unsafe { instance_mut::<Toy>(fmu.c) }.unwrap();
    assert!(!instance.logger().logging_on() && !instance.logger().category_enabled("logToy"));
}

#[test]
fn status_queries() {
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.step(0.0, 0.5), OK);
    let mut status = OK;
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, fmi2StatusKind::fmi2DoStepStatus, &mut status) }, DISCARD);
    let records = fmu.take();
    assert!(records.is_empty(), "discard messages are debug messages: {records:?}");
    assert_eq!(fmu.state(), State::StepComplete, "fmi2Discard leaves the state alone");
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t) }, OK);
    assert_eq!(t, 0.5);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind::fmi2Terminated, &mut t) }, DISCARD);
    let mut b = fmi2True;
    assert_eq!(unsafe { fmi2GetBooleanStatus(fmu.c, fmi2StatusKind::fmi2Terminated, &mut b) }, OK);
    assert_eq!(b, fmi2False);
    let mut i = 0;
    assert_eq!(unsafe { fmi2GetIntegerStatus(fmu.c, fmi2StatusKind::fmi2DoStepStatus, &mut i) }, DISCARD);
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetStringStatus(fmu.c, fmi2StatusKind::fmi2PendingStatus, &mut s) }, DISCARD);
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, fmi2StatusKind(42), &mut status) }, DISCARD);
    // With logging on the discard is explained.
    assert_eq!(unsafe { fmi2SetDebugLogging(fmu.c, fmi2True, 0, null()) }, OK);
    assert_eq!(unsafe { fmi2GetStatus(fmu.c, fmi2StatusKind::fmi2PendingStatus, &mut status) }, DISCARD);
    let records = fmu.take();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].status, DISCARD);
    assert_eq!(records[0].category, "logStatusDiscard");
    assert!(records[0].message.starts_with("fmi2GetStatus: the status kind fmi2PendingStatus is not provided"));
    // Also in Terminated.
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, OK);
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t) }, OK);
}

#[test]
fn unsupported_functions_are_errors_with_a_sentence() {
    let expected = [
        (
            Func::GetDirectionalDerivative,
            "fmi2GetDirectionalDerivative: this FMU does not support it (providesDirectionalDerivative is false).",
        ),
        (
            Func::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives: this FMU does not support it (canInterpolateInputs is false).",
        ),
        (
            Func::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives: this FMU does not support it (maxOutputDerivativeOrder > 0 is false).",
        ),
    ];
    for (func, message) in expected {
        let fmu = in_state(State::StepComplete);
        assert_eq!(invoke(fmu.c, func), ERROR);
        assert_eq!(fmu.one_error(), message);
    }
}

#[test]
fn a_panic_is_fatal_and_only_free_works() {
    let fmu = in_state(State::StepComplete);
    assert_eq!(fmu.set_bool(VR_CRASH, true), OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Status::fmi2Fatal);
    let records = fmu.take();
    assert_eq!(records.len(), 1);
    assert_eq!(records[0].status, fmi2Status::fmi2Fatal);
    assert_eq!(records[0].category, "logStatusFatal");
    assert_eq!(
        records[0].message,
        "fmi2DoStep: internal error (panic): the toy was told to crash; the instance can only be freed."
    );
    assert_eq!(fmu.state(), State::Fatal);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, ERROR);
    assert_eq!(fmu.one_error(), "fmi2Reset is not allowed in state Fatal.");
    assert_eq!(fmu.state(), State::Fatal);
    // Dropping the Fmu frees it.
}

#[test]
fn the_state_table_matches_the_standard_for_key_functions() {
    use State::*;
    let allowed = |f: Func| -> Vec<State> { State::ALL.into_iter().filter(|s| f.allowed_in(*s)).collect() };
    assert_eq!(allowed(Func::DoStep), [StepComplete]);
    assert_eq!(allowed(Func::SetupExperiment), [Instantiated]);
    assert_eq!(allowed(Func::ExitInitializationMode), [InitializationMode]);
    assert_eq!(allowed(Func::Terminate), [StepComplete, StepFailed]);
    assert_eq!(allowed(Func::GetReal), [InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    assert_eq!(allowed(Func::SetReal), [Instantiated, InitializationMode, StepComplete]);
    assert_eq!(
        allowed(Func::Reset),
        [Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]
    );
    assert_eq!(allowed(Func::GetStatus), [StepComplete, StepInProgress, StepFailed, Terminated]);
    assert_eq!(allowed(Func::CancelStep), [StepInProgress]);
    assert_eq!(allowed(Func::FreeInstance).last(), Some(&Fatal));
    for &f in Func::ALL {
        assert_eq!(f.allowed_in(Fatal), f == Func::FreeInstance, "{f}");
    }
}

#[test]
fn the_description_writes_the_categories_the_layer_accepts() {
    assert_eq!(fmi_cs::description::STANDARD_LOG_CATEGORIES, fmi_cs::fmi2::STANDARD_LOG_CATEGORIES);
}
