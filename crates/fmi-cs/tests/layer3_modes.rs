//! Intermediate update and event mode of the generic FMI 3.0 face, through its exported C functions, with a toy on
//! a 0.1 s internal grid (x' = -k·x exact per step, y = x + u): every function called from inside the
//! intermediate-update callback is allowed there or refused by the state table with one sentence (and the step
//! then fails cleanly); only intermediate inputs named by the importer can be set there; a panic inside a step's
//! piece is fenced; every function in event mode, and event mode only for an importer that asked for it.

#![allow(clippy::unit_arg)]

use std::ffi::{c_char, c_void, CStr};
use std::ptr::{null, null_mut};

use fmi_cs::fmi2::{Capabilities, Causality, Experiment, Log, Model, ModelInfo, ModelResult};
use fmi_cs::fmi2::{Variability, Variable};
use fmi_cs::fmi3::boundary::instance_mut;
use fmi_cs::fmi3::types::fmi3Status::{self, *};
use fmi_cs::fmi3::types::*;
use fmi_cs::fmi3::{Func, State};
use serde::{Deserialize, Serialize};

mod common;
use common::toy_info;

const H: f64 = 0.1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Grid {
    k: f64,
    u: f64,
    x: f64,
    t: f64,
    crash_at: f64,
}

impl Default for Grid {
    fn default() -> Self {
        Grid { k: 2.0, u: 0.0, x: 1.0, t: 0.0, crash_at: f64::INFINITY }
    }
}

static VARIABLES: &[Variable<Grid>] = &[
    Variable::real("k", 0, "rate", Causality::Parameter, Variability::Tunable, |m| m.k, Some(|m, v| Ok(m.k = v))),
    Variable::real("u", 1, "input", Causality::Input, Variability::Continuous, |m| m.u, Some(|m, v| Ok(m.u = v))),
    Variable::real("y", 2, "x + u", Causality::Output, Variability::Continuous, |m: &Grid| m.x + m.u, None)
        .depending_on(&["u"]),
    Variable::real(
        "v",
        3,
        "second input",
        Causality::Input,
        Variability::Continuous,
        |m| m.u,
        Some(|m, v| Ok(m.u = v)),
    ),
    Variable::real(
        "crashAt",
        4,
        "",
        Causality::Parameter,
        Variability::Fixed,
        |m| m.crash_at,
        Some(|m, v| Ok(m.crash_at = v)),
    ),
];

static INFO: ModelInfo = ModelInfo {
    version: "",
    ..toy_info(
        "Grid",
        Capabilities {
            might_return_early_from_do_step: true,
            provides_intermediate_update: true,
            can_return_early_after_intermediate_update: true,
            has_event_mode: true,
            ..Capabilities::LAYER
        },
    )
};

impl Model for Grid {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn guid() -> &'static str {
        "{1b2c3d4e-5f60-5172-8394-a5b6c7d8e9f0}"
    }
    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }
    fn exit_initialization(&mut self, e: &Experiment, _: &mut dyn Log) -> ModelResult {
        self.t = e.start_time;
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, _: &mut dyn Log) -> ModelResult {
        assert!(t + h <= self.crash_at, "the toy was told to crash");
        self.x *= (-self.k * h).exp();
        self.t = t + h;
        Ok(())
    }
    fn time(&self) -> f64 {
        self.t
    }
    fn next_grid_point(&self, end: f64) -> Option<f64> {
        let next = ((self.t / H + 1e-9).floor() + 1.0) * H;
        (next < end - 1e-9).then_some(next)
    }
}

mod grid_fmu {
    fmi_cs::export_fmi3!(super::Grid, mangled);
}
use grid_fmu::*;

const VR_K: u32 = 0;
const VR_U: u32 = 1;
const VR_Y: u32 = 2;
const VR_V: u32 = 3;
const VR_CRASH: u32 = 4;

/// The importer: its log, what its callback does at the first point, and what it saw.
struct Host {
    c: fmi3Instance,
    log: Vec<(fmi3Status, String)>,
    /// Called once, at the first intermediate point.
    action: Option<fn(fmi3Instance) -> fmi3Status>,
    /// (time, status of the action, state after it) at each point.
    seen: Vec<(f64, Option<fmi3Status>, State)>,
}

unsafe extern "C" fn capture(env: *mut c_void, status: fmi3Status, _category: *const c_char, message: *const c_char) {
    let host = unsafe { &mut *env.cast::<Host>() };
    host.log.push((status, unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()));
}

unsafe extern "C" fn on_update(
    env: fmi3InstanceEnvironment,
    time: f64,
    _set: bool,
    _get: bool,
    _finished: bool,
    _can_return_early: bool,
    requested: *mut bool,
    _early_time: *mut f64,
) {
    let host = unsafe { &mut *env.cast::<Host>() };
    let state = |c| unsafe { instance_mut::<Grid>(c) }.unwrap().state();
    assert_eq!(state(host.c), State::IntermediateUpdateMode);
    let status = host.action.take().map(|act| act(host.c));
    host.seen.push((time, status, state(host.c)));
    unsafe { *requested = false };
}

fn new_host(event_mode: bool, action: Option<fn(fmi3Instance) -> fmi3Status>) -> Box<Host> {
    let mut host = Box::new(Host { c: null_mut(), log: Vec::new(), action, seen: Vec::new() });
    let env = (&mut *host as *mut Host).cast::<c_void>();
    let token = std::ffi::CString::new(Grid::guid()).unwrap();
    let required = [VR_U, VR_Y];
    host.c = unsafe {
        fmi3InstantiateCoSimulation(
            c"grid".as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            event_mode,
            true,
            required.as_ptr(),
            required.len(),
            env,
            Some(capture),
            Some(on_update),
        )
    };
    assert!(!host.c.is_null());
    host
}

impl Host {
    fn state(&self) -> State {
        unsafe { instance_mut::<Grid>(self.c) }.unwrap().state()
    }
    fn init(&self) {
        assert_eq!(unsafe { fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0) }, fmi3OK);
        assert_eq!(unsafe { fmi3ExitInitializationMode(self.c) }, fmi3OK);
    }
    fn step(&self, t: f64, h: f64) -> (fmi3Status, bool, bool, f64) {
        let (mut event, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let s = unsafe { fmi3DoStep(self.c, t, h, false, &mut event, &mut term, &mut early, &mut last) };
        (s, event == 1, early == 1, last)
    }
    fn errors(&self) -> Vec<&str> {
        self.log.iter().filter(|r| r.0 == fmi3Error || r.0 == fmi3Fatal).map(|r| r.1.as_str()).collect()
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) };
    }
}

/// `func` with harmless arguments (what a state allows succeeds).
fn call(c: fmi3Instance, func: Func) -> fmi3Status {
    let (mut x, mut n, mut b) = (0.0f64, 0usize, 0u8);
    let mut st: fmi3FMUState = null_mut();
    let (mut t, mut last) = (0u8, 0.0);
    unsafe {
        match func {
            Func::SetDebugLogging => fmi3SetDebugLogging(c, false, 0, null()),
            // Only ever called where it is refused (the instance lives on, in Error).
            Func::FreeInstance => {
                fmi3FreeInstance(c);
                match instance_mut::<Grid>(c).unwrap().state() {
                    State::Error => fmi3Error,
                    _ => fmi3OK,
                }
            }
            Func::EnterInitializationMode => fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Func::ExitInitializationMode => fmi3ExitInitializationMode(c),
            Func::EnterEventMode => fmi3EnterEventMode(c),
            Func::Terminate => fmi3Terminate(c),
            Func::Reset => fmi3Reset(c),
            Func::GetFloat64 => fmi3GetFloat64(c, &VR_Y, 1, &mut x, 1),
            Func::SetFloat64 => fmi3SetFloat64(c, &VR_U, 1, &0.5, 1),
            Func::GetNumberOfVariableDependencies => fmi3GetNumberOfVariableDependencies(c, VR_Y, &mut n),
            Func::GetFMUState => {
                let r = fmi3GetFMUState(c, &mut st);
                if !st.is_null() {
                    fmi3FreeFMUState(c, &mut st);
                }
                r
            }
            Func::SetFMUState => {
                let r = fmi3GetFMUState(c, &mut st);
                if r != fmi3OK {
                    return r;
                }
                let r = fmi3SetFMUState(c, st);
                fmi3FreeFMUState(c, &mut st);
                r
            }
            Func::FreeFMUState => fmi3FreeFMUState(c, &mut st),
            Func::EnterConfigurationMode => fmi3EnterConfigurationMode(c),
            Func::ExitConfigurationMode => fmi3ExitConfigurationMode(c),
            Func::EvaluateDiscreteStates => fmi3EvaluateDiscreteStates(c),
            Func::UpdateDiscreteStates => {
                let (mut a, mut d, mut e, mut f, mut g) = (0, 0, 0, 0, 0);
                fmi3UpdateDiscreteStates(c, &mut a, &mut d, &mut e, &mut f, &mut g, &mut x)
            }
            Func::EnterStepMode => fmi3EnterStepMode(c),
            Func::DoStep => fmi3DoStep(c, 0.1, 0.1, false, &mut b, &mut t, &mut b, &mut last),
            _ => fmi3OK,
        }
    }
}

/// The functions with a meaning for this test (the rest are getters and setters of other types, alike).
const CALLED: &[Func] = &[
    Func::SetDebugLogging,
    Func::FreeInstance,
    Func::EnterInitializationMode,
    Func::ExitInitializationMode,
    Func::EnterEventMode,
    Func::Terminate,
    Func::Reset,
    Func::GetFloat64,
    Func::SetFloat64,
    Func::GetNumberOfVariableDependencies,
    Func::GetFMUState,
    Func::SetFMUState,
    Func::FreeFMUState,
    Func::EnterConfigurationMode,
    Func::ExitConfigurationMode,
    Func::EvaluateDiscreteStates,
    Func::UpdateDiscreteStates,
    Func::EnterStepMode,
    Func::DoStep,
];

/// Run one step of 0.5 s (points at 0.1 … 0.4) whose callback calls `func` at the first point.
fn from_inside(func: Func) -> Box<Host> {
    static FUNCS: std::sync::Mutex<Option<Func>> = std::sync::Mutex::new(None);
    *FUNCS.lock().unwrap() = Some(func);
    fn act(c: fmi3Instance) -> fmi3Status {
        let func = FUNCS.lock().unwrap().unwrap();
        call(c, func)
    }
    let host = new_host(false, Some(act));
    host.init();
    host
}

#[test]
fn every_function_from_inside_the_callback_is_allowed_there_or_refused_and_fails_the_step() {
    for &func in CALLED {
        let mut host = from_inside(func);
        let (status, _, _, last) = host.step(0.0, 0.5);
        let (time, inside, state) = host.seen[0];
        assert!((time - 0.1).abs() < 1e-12, "the first point is the first grid point");
        if func.allowed_in(State::IntermediateUpdateMode) {
            assert_eq!(inside, Some(fmi3OK), "{func} inside the callback: {:?}", host.log);
            assert_eq!(state, State::IntermediateUpdateMode);
            assert_eq!(status, fmi3OK, "{func}");
            assert_eq!(host.seen.len(), 4, "points at 0.1, 0.2, 0.3, 0.4");
            assert!((last - 0.5).abs() < 1e-12);
        } else {
            assert_eq!(inside, Some(fmi3Error), "{func} inside the callback");
            let errors = host.errors();
            assert_eq!(errors.len(), 1, "{func}: one sentence: {errors:?}");
            assert!(errors[0].contains("not allowed in state IntermediateUpdateMode"), "{}", errors[0]);
            assert!(errors[0].ends_with('.'));
            // The step stops there, with the instance in Error (where Reset brings it back) and its time reached.
            assert_eq!(status, fmi3Error, "{func}: the step fails");
            assert_eq!(host.seen.len(), 1, "{func}: no further points");
            assert!((last - 0.1).abs() < 1e-12, "{func}: lastSuccessfulTime {last}");
            assert_eq!(host.state(), State::Error);
            assert_eq!(unsafe { fmi3Reset(host.c) }, fmi3OK);
        }
        host.log.clear();
    }
}

#[test]
fn inside_the_callback_only_named_intermediate_inputs_can_be_set() {
    fn set(vr: u32) -> fmi3Status {
        unsafe { fmi3SetFloat64(CURRENT.with(|c| c.get()), &vr, 1, &0.25, 1) }
    }
    thread_local!(static CURRENT: std::cell::Cell<fmi3Instance> = const { std::cell::Cell::new(null_mut()) });
    for (vr, allowed) in [(VR_U, true), (VR_V, false), (VR_K, false)] {
        static VR: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);
        VR.store(vr, std::sync::atomic::Ordering::SeqCst);
        fn act(c: fmi3Instance) -> fmi3Status {
            CURRENT.with(|cell| cell.set(c));
            set(VR.load(std::sync::atomic::Ordering::SeqCst))
        }
        let host = new_host(false, Some(act));
        host.init();
        let (status, ..) = host.step(0.0, 0.5);
        assert_eq!(host.seen[0].1, Some(if allowed { fmi3OK } else { fmi3Error }), "value reference {vr}");
        assert_eq!(status, if allowed { fmi3OK } else { fmi3Error });
        if allowed {
            // y = x + u with x = e^(-k t): the input set at 0.1 s is what the output reads at the step's end.
            let mut y = 0.0;
            assert_eq!(unsafe { fmi3GetFloat64(host.c, &VR_Y, 1, &mut y, 1) }, fmi3OK);
            assert!((y - ((-2.0f64 * 0.5).exp() + 0.25)).abs() < 1e-14, "y = {y}");
        } else {
            let errors = host.errors();
            assert_eq!(errors.len(), 1);
            assert!(errors[0].contains("requiredIntermediateVariables"), "{}", errors[0]);
        }
    }
}

#[test]
fn a_panic_in_a_piece_of_the_step_is_fatal_and_the_callback_stops() {
    let host = new_host(false, None);
    assert_eq!(unsafe { fmi3EnterInitializationMode(host.c, false, 0.0, 0.0, false, 0.0) }, fmi3OK);
    assert_eq!(unsafe { fmi3SetFloat64(host.c, &VR_CRASH, 1, &0.25, 1) }, fmi3OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(host.c) }, fmi3OK);
    let (status, ..) = host.step(0.0, 0.5);
    assert_eq!(status, fmi3Fatal);
    assert_eq!(host.seen.len(), 2, "points at 0.1 and 0.2, then the piece to 0.3 panicked");
    assert_eq!(host.state(), State::Fatal);
}

#[test]
fn every_function_in_event_mode_is_allowed_or_a_clean_error() {
    for &func in CALLED {
        if func == Func::FreeInstance {
            continue;
        }
        let mut host = new_host(true, None);
        host.init();
        assert_eq!(host.state(), State::EventMode, "initialization ends in event mode when the importer uses it");
        host.log.clear();
        let status = call(host.c, func);
        if func.allowed_in(State::EventMode) {
            assert_eq!(status, fmi3OK, "{func} in EventMode: {:?}", host.log);
        } else {
            assert_eq!(status, fmi3Error, "{func} in EventMode");
            let errors = host.errors();
            assert_eq!(errors.len(), 1, "{func}");
            assert!(errors[0].contains("not allowed in state EventMode"), "{}", errors[0]);
        }
    }
}

#[test]
fn event_mode_round_trip_and_only_for_an_importer_that_asked() {
    let host = new_host(true, None);
    host.init();
    let (mut need, mut term, mut nom, mut val, mut defined, mut next) = (9u8, 9u8, 9u8, 9u8, 9u8, f64::NAN);
    let s =
        unsafe { fmi3UpdateDiscreteStates(host.c, &mut need, &mut term, &mut nom, &mut val, &mut defined, &mut next) };
    assert_eq!(s, fmi3OK);
    assert_eq!((need, term, nom, val, defined), (0, 0, 0, 0, 0));
    // An input set in event mode acts from there on.
    assert_eq!(unsafe { fmi3SetFloat64(host.c, &VR_U, 1, &0.5, 1) }, fmi3OK);
    assert_eq!(host.step(0.0, 0.1).0, fmi3Error, "no step in event mode");
    assert_eq!(unsafe { fmi3Reset(host.c) }, fmi3OK);
    host.init();
    assert_eq!(unsafe { fmi3EnterStepMode(host.c) }, fmi3OK);
    assert_eq!(host.step(0.0, 0.1).0, fmi3OK);
    assert_eq!(unsafe { fmi3EnterEventMode(host.c) }, fmi3OK);
    assert_eq!(host.state(), State::EventMode);
    assert_eq!(unsafe { fmi3EnterStepMode(host.c) }, fmi3OK);
    assert_eq!(unsafe { fmi3Terminate(host.c) }, fmi3OK);
    // NULL out-arguments are named.
    let mut host = new_host(true, None);
    host.init();
    host.log.clear();
    let s =
        unsafe { fmi3UpdateDiscreteStates(host.c, &mut need, &mut term, &mut nom, &mut val, &mut defined, null_mut()) };
    assert_eq!(s, fmi3Error);
    assert!(host.errors()[0].contains("nextEventTime is NULL"), "{:?}", host.errors());
    // Without eventModeUsed: step mode after initialization, and event mode refused with the reason.
    let mut plain = new_host(false, None);
    plain.init();
    assert_eq!(plain.state(), State::StepMode);
    plain.log.clear();
    assert_eq!(unsafe { fmi3EnterEventMode(plain.c) }, fmi3Error);
    assert!(plain.errors()[0].contains("eventModeUsed = false"), "{:?}", plain.errors());
}
