//! Every FMI 3.0 function, generic over the model; [`export_fmi3!`](crate::export_fmi3) exports them as C symbols.
//!
//! Each is one call into a safe [`Instance`] method, its pointer arguments converted by the boundary helpers and
//! its body under `catch_unwind` ([`with_instance`], [`ffi_guard!`](crate::ffi_guard)). Safety contract of every
//! `unsafe fn` here: that of the FMI 3.0 C API for the function of the same name (pointers NULL or valid for the
//! lengths passed, C strings NUL-terminated, `instance` from `fmi3InstantiateCoSimulation` for model `M`, not
//! freed, used by one thread at a time).
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use super::boundary::{self as b3, with_instance};
use super::instance::{DiscreteStatesUpdate, Instance, InstantiateArgs, StepOutcome};
use super::types::*;
use crate::ffi_guard;
use crate::fmi2::boundary::{self as b, StateSlot};
use crate::fmi2::status::Status;
use crate::fmi2::Model;

const WHY_ME: &str = "this FMU is a Co-Simulation FMU only: Model Exchange functions are not available.";
const WHY_SE: &str = "this FMU is a Co-Simulation FMU only: Scheduled Execution functions are not available.";
const WHY_CLOCK: &str = "this FMU has no clocks.";

pub fn get_version<M: Model>() -> fmi3String {
    fmi3Version.as_ptr()
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: bool,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SetDebugLogging", |i| {
            i.set_debug_logging(on, b::c_str_array(categories, n, "categories"))
        })
    }
}

/// Logs through `log_message` (if any) why an interface type other than Co-Simulation cannot be instantiated.
unsafe fn refuse_instantiation<M: Model>(
    name: &str,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    ffi_guard!(|_message: String| std::ptr::null_mut(), {
        // SAFETY: the importer's logger, by the FMI 3.0 contract.
        if let Some(sink) = unsafe { b3::Callbacks::sink(log_message, env) } {
            let message = format!(
                "{name}: {} is a Co-Simulation FMU only; instantiate it with fmi3InstantiateCoSimulation.",
                M::info().model_identifier
            );
            let message = crate::fmi2::logger::to_cstring(&message);
            sink.log(c"", crate::fmi2::types::fmi2Status::fmi2Error, c"logStatusError", &message);
        }
        std::ptr::null_mut()
    })
}

pub unsafe fn instantiate_model_exchange<M: Model>(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: bool,
    _logging_on: bool,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    unsafe { refuse_instantiation::<M>("fmi3InstantiateModelExchange", env, log_message) }
}

pub unsafe fn instantiate_co_simulation<M: Model>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    visible: bool,
    logging_on: bool,
    event_mode_used: bool,
    early_return_allowed: bool,
    required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    ffi_guard!(|_message: String| std::ptr::null_mut(), {
        let args = unsafe {
            InstantiateArgs {
                instance_name: b::c_str(name, "instanceName"),
                instantiation_token: b::c_str(token, "instantiationToken"),
                resource_path: b::opt_c_string(resource_path),
                logger: b3::Callbacks::sink(log_message, env),
                visible,
                logging_on,
                event_mode_used,
                early_return_allowed,
                required_intermediate: b::slice(
                    required_intermediate,
                    n_required_intermediate,
                    "requiredIntermediateVariables",
                )
                .map(<[u32]>::to_vec),
                intermediate_update: b3::UpdateCallback::new(intermediate_update, env),
            }
        };
        match Instance::<M>::instantiate(args) {
            Some(instance) => b3::instance_into_raw(instance),
            None => std::ptr::null_mut(),
        }
    })
}

pub unsafe fn instantiate_scheduled_execution<M: Model>(
    _name: fmi3String,
    _token: fmi3String,
    _resource_path: fmi3String,
    _visible: bool,
    _logging_on: bool,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _clock_update: Option<fmi3ClockUpdateCallback>,
    _lock: Option<fmi3LockPreemptionCallback>,
    _unlock: Option<fmi3UnlockPreemptionCallback>,
) -> fmi3Instance {
    unsafe { refuse_instantiation::<M>("fmi3InstantiateScheduledExecution", env, log_message) }
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    unsafe { b3::free_instance::<M>(c) }
}

pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: bool,
    tolerance: f64,
    start_time: f64,
    stop_time_defined: bool,
    stop_time: f64,
) -> fmi3Status {
    let tolerance = tolerance_defined.then_some(tolerance);
    let stop = stop_time_defined.then_some(stop_time);
    unsafe {
        with_instance::<M>(c, "fmi3EnterInitializationMode", |i| {
            i.enter_initialization_mode(tolerance, start_time, stop)
        })
    }
}

macro_rules! simple {
    ($($f:ident => $name:literal, |$i:ident| $body:expr;)*) => {$(
        pub unsafe fn $f<M: Model>(c: fmi3Instance) -> fmi3Status {
            unsafe { with_instance::<M>(c, $name, |$i| $body) }
        }
    )*};
}

simple! {
    exit_initialization_mode => "fmi3ExitInitializationMode", |i| i.exit_initialization_mode();
    enter_event_mode => "fmi3EnterEventMode", |i| i.enter_event_mode();
    terminate => "fmi3Terminate", |i| i.terminate();
    reset => "fmi3Reset", |i| i.reset();
    enter_configuration_mode => "fmi3EnterConfigurationMode", |i| i.enter_configuration_mode();
    exit_configuration_mode => "fmi3ExitConfigurationMode", |i| i.exit_configuration_mode();
    evaluate_discrete_states => "fmi3EvaluateDiscreteStates", |i| i.evaluate_discrete_states();
    enter_step_mode => "fmi3EnterStepMode", |i| i.enter_step_mode();
    enter_continuous_time_mode => "fmi3EnterContinuousTimeMode", |i| i.unavailable("fmi3EnterContinuousTimeMode", WHY_ME);
}

/// Getters and setters of the types the layer has.
macro_rules! values {
    ($($get:ident, $set:ident, $t:ty, $tin:ty, $gname:literal, $sname:literal, $gm:ident, $sm:ident;)*) => {$(
        pub unsafe fn $get<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut $t, n: usize) -> fmi3Status {
            unsafe { with_instance::<M>(c, $gname, |i| i.$gm(b::slice(vr, nvr, "valueReferences"), b::slice_mut(values, n, "values"))) }
        }
        pub unsafe fn $set<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const $tin, n: usize) -> fmi3Status {
            unsafe { with_instance::<M>(c, $sname, |i| i.$sm(b::slice(vr, nvr, "valueReferences"), b::slice(values, n, "values"))) }
        }
    )*};
}

values! {
    get_float64, set_float64, f64, f64, "fmi3GetFloat64", "fmi3SetFloat64", get_float64, set_float64;
    get_int32, set_int32, i32, i32, "fmi3GetInt32", "fmi3SetInt32", get_int32, set_int32;
    get_int64, set_int64, i64, i64, "fmi3GetInt64", "fmi3SetInt64", get_int64, set_int64;
    get_boolean, set_boolean, fmi3BooleanByte, fmi3BooleanByte, "fmi3GetBoolean", "fmi3SetBoolean", get_boolean, set_boolean;
}

/// Getters and setters of types without variables here.
macro_rules! absent {
    ($($get:ident, $set:ident, $t:ty, $gname:literal, $sname:literal, $tname:literal;)*) => {$(
        pub unsafe fn $get<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _values: *mut $t, _n: usize) -> fmi3Status {
            unsafe { with_instance::<M>(c, $gname, |i| i.get_absent($gname, $tname, b::slice(vr, nvr, "valueReferences"))) }
        }
        pub unsafe fn $set<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, _values: *const $t, _n: usize) -> fmi3Status {
            unsafe { with_instance::<M>(c, $sname, |i| i.set_absent($sname, $tname, b::slice(vr, nvr, "valueReferences"))) }
        }
    )*};
}

absent! {
    get_float32, set_float32, f32, "fmi3GetFloat32", "fmi3SetFloat32", "Float32";
    get_int8, set_int8, i8, "fmi3GetInt8", "fmi3SetInt8", "Int8";
    get_uint8, set_uint8, u8, "fmi3GetUInt8", "fmi3SetUInt8", "UInt8";
    get_int16, set_int16, i16, "fmi3GetInt16", "fmi3SetInt16", "Int16";
    get_uint16, set_uint16, u16, "fmi3GetUInt16", "fmi3SetUInt16", "UInt16";
    get_uint32, set_uint32, u32, "fmi3GetUInt32", "fmi3SetUInt32", "UInt32";
    get_uint64, set_uint64, u64, "fmi3GetUInt64", "fmi3SetUInt64", "UInt64";
}

pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetString", |i| {
            i.get_string(b::slice(vr, nvr, "valueReferences"), b::slice_mut(values, n, "values"))
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SetString", |i| {
            i.set_string(b::slice(vr, nvr, "valueReferences"), b::c_str_array(values, n, "values"))
        })
    }
}

pub unsafe fn get_binary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    sizes: *mut usize,
    values: *mut fmi3Binary,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetBinary", |i| {
            i.get_binary(
                b::slice(vr, nvr, "valueReferences"),
                b::slice_mut(sizes, n, "valueSizes"),
                b::slice_mut(values, n, "values"),
            )
        })
    }
}

pub unsafe fn set_binary<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    sizes: *const usize,
    values: *const fmi3Binary,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SetBinary", |i| {
            i.set_binary(b::slice(vr, nvr, "valueReferences"), b3::binary_array(sizes, values, n))
        })
    }
}

pub unsafe fn get_clock<M: Model>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    unsafe { with_instance::<M>(c, "fmi3GetClock", |i| i.unavailable("fmi3GetClock", WHY_CLOCK)) }
}

pub unsafe fn set_clock<M: Model>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _nvr: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    unsafe { with_instance::<M>(c, "fmi3SetClock", |i| i.unavailable("fmi3SetClock", WHY_CLOCK)) }
}

pub unsafe fn get_number_of_variable_dependencies<M: Model>(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetNumberOfVariableDependencies", |i| {
            i.get_number_of_variable_dependencies(vr, b::out(n, "nDependencies"))
        })
    }
}

pub unsafe fn get_variable_dependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_of_independents: *mut usize,
    kinds: *mut fmi3DependencyKind,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetVariableDependencies", |i| {
            i.get_variable_dependencies(
                dependent,
                b::slice_mut(element_of_dependent, n, "elementIndicesOfDependent"),
                b::slice_mut(independents, n, "independents"),
                b::slice_mut(element_of_independents, n, "elementIndicesOfIndependents"),
                b::slice_mut(kinds, n, "dependencyKinds"),
            )
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetFMUState", |i| i.get_fmu_state(StateSlot::<M>::from_raw(state, "FMUState")))
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    unsafe { with_instance::<M>(c, "fmi3SetFMUState", |i| i.set_fmu_state(b::fmu_state::<M>(state, "FMUState"))) }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3FreeFMUState", |i| i.free_fmu_state(StateSlot::<M>::from_raw(state, "FMUState")))
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SerializedFMUStateSize", |i| {
            i.serialized_fmu_state_size(b::fmu_state::<M>(state, "FMUState"), b::out(size, "size"))
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SerializeFMUState", |i| {
            i.serialize_fmu_state(b::fmu_state::<M>(state, "FMUState"), b::slice_mut(bytes, size, "serializedState"))
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3DeserializeFMUState", |i| {
            i.deserialize_fmu_state(
                b::slice(bytes, size, "serializedState"),
                StateSlot::<M>::from_raw(state, "FMUState"),
            )
        })
    }
}

macro_rules! derivative {
    ($($f:ident => $name:literal;)*) => {$(
        pub unsafe fn $f<M: Model>(
            c: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const fmi3ValueReference,
            n_knowns: usize,
            seed: *const f64,
            n_seed: usize,
            sensitivity: *mut f64,
            n_sensitivity: usize,
        ) -> fmi3Status {
            unsafe {
                with_instance::<M>(c, $name, |i| {
                    i.$f(
                        b::slice(unknowns, n_unknowns, "unknowns"),
                        b::slice(knowns, n_knowns, "knowns"),
                        b::slice(seed, n_seed, "seed"),
                        b::slice_mut(sensitivity, n_sensitivity, "sensitivity"),
                    )
                })
            }
        }
    )*};
}

derivative! {
    get_directional_derivative => "fmi3GetDirectionalDerivative";
    get_adjoint_derivative => "fmi3GetAdjointDerivative";
}

pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    orders: *const i32,
    values: *mut f64,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3GetOutputDerivatives", |i| {
            i.get_output_derivatives(
                b::slice(vr, nvr, "valueReferences"),
                b::slice(orders, nvr, "orders"),
                b::slice_mut(values, n, "values"),
            )
        })
    }
}

/// `fmi3DoStep`: begun, advanced from grid point to grid point with the importer's intermediate-update callback
/// called between the pieces (each piece its own borrow of the instance under `catch_unwind`, none held while the
/// importer runs and calls back into the instance), and finished. Without a callback, one piece.
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_time: f64,
    step: f64,
    _no_set_fmu_state_prior: bool,
    event_handling_needed: *mut fmi3BooleanByte,
    terminate_simulation: *mut fmi3BooleanByte,
    early_return: *mut fmi3BooleanByte,
    last_successful_time: *mut f64,
) -> fmi3Status {
    const NAME: &str = "fmi3DoStep";
    // SAFETY: (for every block below) by the FMI 3.0 contract of fmi3DoStep.
    let outs = unsafe {
        b::out(event_handling_needed, "eventHandlingNeeded")
            .and(b::out(terminate_simulation, "terminateSimulation"))
            .and(b::out(early_return, "earlyReturn"))
            .and(b::out(last_successful_time, "lastSuccessfulTime"))
            .map(|_| ())
    };
    let present = outs.is_ok();
    let mut callback = None;
    let mut status = unsafe {
        with_instance::<M>(c, NAME, |i| {
            callback = i.intermediate_update();
            i.step_begin(current_time, step, outs)
        })
    };
    if status == fmi3Status::fmi3OK {
        loop {
            let mut point = None;
            status = unsafe { with_instance::<M>(c, NAME, |i| i.step_advance(callback.is_some(), &mut point)) };
            let (Some(point), Some(callback), fmi3Status::fmi3OK) = (point, callback, status) else { break };
            // No reference to the instance is alive here: the importer calls back into it.
            let request = callback.call(&point);
            status = unsafe { with_instance::<M>(c, NAME, |i| i.step_resume(request)) };
            if status != fmi3Status::fmi3OK {
                break;
            }
        }
    }
    if status == fmi3Status::fmi3Fatal || !present {
        return status;
    }
    let mut outcome = StepOutcome::default();
    let prior = status;
    let status = unsafe { with_instance::<M>(c, NAME, |i| i.step_finish(b3::to_status(prior), &mut outcome)) };
    unsafe {
        *event_handling_needed = u8::from(outcome.event_handling_needed);
        *terminate_simulation = u8::from(outcome.terminate_simulation);
        *early_return = u8::from(outcome.early_return);
        *last_successful_time = outcome.last_successful_time;
    }
    status
}

pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3BooleanByte,
    terminate_simulation: *mut fmi3BooleanByte,
    nominals_changed: *mut fmi3BooleanByte,
    values_changed: *mut fmi3BooleanByte,
    next_event_time_defined: *mut fmi3BooleanByte,
    next_event_time: *mut f64,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3UpdateDiscreteStates", |i| {
            let outs = b::out(discrete_states_need_update, "discreteStatesNeedUpdate")
                .and(b::out(terminate_simulation, "terminateSimulation"))
                .and(b::out(nominals_changed, "nominalsOfContinuousStatesChanged"))
                .and(b::out(values_changed, "valuesOfContinuousStatesChanged"))
                .and(b::out(next_event_time_defined, "nextEventTimeDefined"))
                .and(b::out(next_event_time, "nextEventTime"));
            let mut update = DiscreteStatesUpdate::default();
            let status = i.update_discrete_states(outs.map(|_| &mut update));
            if status == Status::Ok {
                *discrete_states_need_update = u8::from(update.discrete_states_need_update);
                *terminate_simulation = u8::from(update.terminate_simulation);
                *nominals_changed = u8::from(update.nominals_of_continuous_states_changed);
                *values_changed = u8::from(update.values_of_continuous_states_changed);
                *next_event_time_defined = u8::from(update.next_event_time.is_some());
                *next_event_time = update.next_event_time.unwrap_or(0.0);
            }
            status
        })
    }
}

/// Functions this FMU does not provide: `fmi3Error` with the reason, whatever the arguments.
macro_rules! unavailable {
    ($($f:ident ($($arg:ident : $t:ty),*) => $name:literal, $why:expr;)*) => {$(
        pub unsafe fn $f<M: Model>(c: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            let _ = ($($arg,)*);
            unsafe { with_instance::<M>(c, $name, |i| i.unavailable($name, $why)) }
        }
    )*};
}

unavailable! {
    get_interval_decimal(vr: *const u32, nvr: usize, intervals: *mut f64, qualifiers: *mut fmi3IntervalQualifier) => "fmi3GetIntervalDecimal", WHY_CLOCK;
    get_interval_fraction(vr: *const u32, nvr: usize, counters: *mut u64, resolutions: *mut u64, qualifiers: *mut fmi3IntervalQualifier) => "fmi3GetIntervalFraction", WHY_CLOCK;
    get_shift_decimal(vr: *const u32, nvr: usize, shifts: *mut f64) => "fmi3GetShiftDecimal", WHY_CLOCK;
    get_shift_fraction(vr: *const u32, nvr: usize, counters: *mut u64, resolutions: *mut u64) => "fmi3GetShiftFraction", WHY_CLOCK;
    set_interval_decimal(vr: *const u32, nvr: usize, intervals: *const f64) => "fmi3SetIntervalDecimal", WHY_CLOCK;
    set_interval_fraction(vr: *const u32, nvr: usize, counters: *const u64, resolutions: *const u64) => "fmi3SetIntervalFraction", WHY_CLOCK;
    set_shift_decimal(vr: *const u32, nvr: usize, shifts: *const f64) => "fmi3SetShiftDecimal", WHY_CLOCK;
    set_shift_fraction(vr: *const u32, nvr: usize, counters: *const u64, resolutions: *const u64) => "fmi3SetShiftFraction", WHY_CLOCK;
    completed_integrator_step(no_set: bool, enter_event_mode: *mut u8, terminate: *mut u8) => "fmi3CompletedIntegratorStep", WHY_ME;
    set_time(time: f64) => "fmi3SetTime", WHY_ME;
    set_continuous_states(x: *const f64, n: usize) => "fmi3SetContinuousStates", WHY_ME;
    get_continuous_state_derivatives(dx: *mut f64, n: usize) => "fmi3GetContinuousStateDerivatives", WHY_ME;
    get_event_indicators(z: *mut f64, n: usize) => "fmi3GetEventIndicators", WHY_ME;
    get_continuous_states(x: *mut f64, n: usize) => "fmi3GetContinuousStates", WHY_ME;
    get_nominals_of_continuous_states(nominals: *mut f64, n: usize) => "fmi3GetNominalsOfContinuousStates", WHY_ME;
    get_number_of_event_indicators(n: *mut usize) => "fmi3GetNumberOfEventIndicators", WHY_ME;
    get_number_of_continuous_states(n: *mut usize) => "fmi3GetNumberOfContinuousStates", WHY_ME;
    activate_model_partition(clock: u32, time: f64) => "fmi3ActivateModelPartition", WHY_SE;
}
