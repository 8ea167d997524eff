//! Every FMI 2.0 common and Co-Simulation function, generic over the model; [`export_fmi2!`](crate::export_fmi2)
//! (in `export_macro.rs`) exports them as C symbols for one model.
//!
//! Each function here is one call into a safe [`Instance`] method, with its pointer arguments converted by
//! the [`boundary`] helpers and its body run under `catch_unwind` ([`boundary::with_instance`] /
//! [`ffi_guard!`](crate::ffi_guard)). The functions know no model.

use libc::size_t;

use super::boundary::{self, ffi_guard, with_instance, StateSlot};
use super::fmu_state::FmuStateSlot;
use super::instance::{Instance, InstantiateArgs};
use super::model::Model;
use super::state_table::Func;
use super::types::*;

// -------------------------------------------------------------------------------------------------------------
// The generic implementations the macro's functions call. Safety contracts: those of the FMI 2.0 C API for the
// function of the same name (pointers NULL or valid as the standard describes; `c` from `fmi2Instantiate`
// for model `M`, not freed, used by one thread at a time).
// -------------------------------------------------------------------------------------------------------------

pub fn get_types_platform() -> fmi2String {
    fmi2TypesPlatform.as_ptr()
}

pub fn get_version() -> fmi2String {
    fmi2Version.as_ptr()
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetDebugLogging, |i| {
            i.set_debug_logging(logging_on != fmi2False, boundary::c_str_array(categories, n, "categories"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    ffi_guard!(|_message: String| std::ptr::null_mut(), {
        let args = unsafe {
            InstantiateArgs {
                instance_name: boundary::c_str(instance_name, "instanceName"),
                fmu_type,
                guid: boundary::c_str(guid, "fmuGUID"),
                resource_location: boundary::opt_c_string(resource_location),
                callbacks: boundary::Callbacks::sink_from_raw(functions),
                visible: visible != fmi2False,
                logging_on: logging_on != fmi2False,
            }
        };
        match Instance::<M>::instantiate(args) {
            Some(instance) => boundary::instance_into_raw(instance),
            None => std::ptr::null_mut(),
        }
    })
}

/// # Safety
/// See the section comment above.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    unsafe { boundary::free_instance::<M>(c) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let tolerance = (tolerance_defined != fmi2False).then_some(tolerance);
    let stop_time = (stop_time_defined != fmi2False).then_some(stop_time);
    unsafe { with_instance::<M>(c, Func::SetupExperiment, |i| i.setup_experiment(tolerance, start_time, stop_time)) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::EnterInitializationMode, |i| i.enter_initialization_mode()) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::ExitInitializationMode, |i| i.exit_initialization_mode()) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::Terminate, |i| i.terminate()) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::Reset, |i| i.reset()) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetReal, |i| {
            i.get_real(boundary::slice(vr, nvr, "vr"), boundary::slice_mut(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetInteger, |i| {
            i.get_integer(boundary::slice(vr, nvr, "vr"), boundary::slice_mut(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetBoolean, |i| {
            i.get_boolean(boundary::slice(vr, nvr, "vr"), boundary::slice_mut(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetString, |i| {
            i.get_string(boundary::slice(vr, nvr, "vr"), boundary::slice_mut(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetReal, |i| {
            i.set_real(boundary::slice(vr, nvr, "vr"), boundary::slice(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetInteger, |i| {
            i.set_integer(boundary::slice(vr, nvr, "vr"), boundary::slice(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetBoolean, |i| {
            i.set_boolean(boundary::slice(vr, nvr, "vr"), boundary::slice(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetString, |i| {
            i.set_string(boundary::slice(vr, nvr, "vr"), boundary::c_str_array(value, nvr, "value"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::GetFMUstate, |i| i.get_fmu_state(StateSlot::from_raw(state, "FMUstate"))) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetFMUstate, |i| i.set_fmu_state(boundary::fmu_state::<M>(state, "FMUstate")))
    }
}

/// With `c = NULL` the state is freed all the same (it does not reference any instance) and `fmi2OK` is
/// returned, so states can be freed after their instance.
///
/// # Safety
/// See the section comment above.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    if c.is_null() {
        return ffi_guard!(|_message: String| fmi2Status::fmi2Fatal, {
            match unsafe { StateSlot::<M>::from_raw(state, "FMUstate") } {
                Ok(mut slot) => {
                    slot.free();
                    fmi2Status::fmi2OK
                }
                Err(_) => fmi2Status::fmi2Error,
            }
        });
    }
    unsafe { with_instance::<M>(c, Func::FreeFMUstate, |i| i.free_fmu_state(StateSlot::from_raw(state, "FMUstate"))) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SerializedFMUstateSize, |i| {
            i.serialized_fmu_state_size(boundary::fmu_state::<M>(state, "FMUstate"), boundary::out(size, "size"))
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    buffer: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SerializeFMUstate, |i| {
            i.serialize_fmu_state(
                boundary::fmu_state::<M>(state, "FMUstate"),
                boundary::bytes_mut(buffer, size, "serializedState"),
            )
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    buffer: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::DeSerializeFMUstate, |i| {
            i.deserialize_fmu_state(
                boundary::bytes(buffer, size, "serializedState"),
                StateSlot::from_raw(state, "FMUstate"),
            )
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknown: size_t,
    knowns: *const fmi2ValueReference,
    n_known: size_t,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetDirectionalDerivative, |i| {
            i.get_directional_derivative(
                boundary::slice(unknowns, n_unknown, "vUnknown_ref"),
                boundary::slice(knowns, n_known, "vKnown_ref"),
                boundary::slice(dv_known, n_known, "dvKnown"),
                boundary::slice_mut(dv_unknown, n_unknown, "dvUnknown"),
            )
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::SetRealInputDerivatives, |i| {
            i.set_real_input_derivatives(
                boundary::slice(vr, nvr, "vr"),
                boundary::slice(order, nvr, "order"),
                boundary::slice(value, nvr, "value"),
            )
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetRealOutputDerivatives, |i| {
            i.get_real_output_derivatives(
                boundary::slice(vr, nvr, "vr"),
                boundary::slice(order, nvr, "order"),
                boundary::slice_mut(value, nvr, "value"),
            )
        })
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_time: fmi2Real,
    step: fmi2Real,
    no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::DoStep, |i| i.do_step(current_time, step, no_set_fmu_state_prior != fmi2False))
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::CancelStep, |i| i.cancel_step()) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::GetStatus, |i| i.get_status(kind, boundary::out(value, "value"))) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_real_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe { with_instance::<M>(c, Func::GetRealStatus, |i| i.get_real_status(kind, boundary::out(value, "value"))) }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetIntegerStatus, |i| i.get_integer_status(kind, boundary::out(value, "value")))
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetBooleanStatus, |i| i.get_boolean_status(kind, boundary::out(value, "value")))
    }
}

/// # Safety
/// See the section comment above.
pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, Func::GetStringStatus, |i| i.get_string_status(kind, boundary::out(value, "value")))
    }
}
