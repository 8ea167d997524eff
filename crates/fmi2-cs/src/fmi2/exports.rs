//! Every FMI 2.0 common and Co-Simulation function, generic over the model, and [`export_fmi2!`](crate::export_fmi2) which
//! exports them as C symbols for one model.
//!
//! Each function here is one call into a safe [`Instance`] method, with its pointer arguments converted by
//! the [`boundary`] helpers and its body run under `catch_unwind` ([`boundary::with_instance`] /
//! [`ffi_guard!`](crate::ffi_guard)). The functions know no model.

use libc::size_t;

use super::boundary::{self, ffi_guard, with_instance, StateSlot};
use super::instance::{Instance, InstantiateArgs};
use super::model::Model;
use super::state_table::Func;
use super::types::*;

/// Exports the FMI 2.0 Co-Simulation C API for one model type.
///
/// ```ignore
/// vehicle_ride::export_fmi2!(crate::ride_fmu::RideModel);
/// ```
/// defines `#[no_mangle] pub unsafe extern "C" fn fmi2GetVersion`, `fmi2Instantiate`, … `fmi2GetStringStatus`
/// at the invocation site (invoke it once per binary: the symbols are global).
///
/// ```ignore
/// mod toy_fmu { vehicle_ride::export_fmi2!(super::Toy, mangled); }
/// ```
/// defines the same functions without `#[no_mangle]` (ordinary Rust items with the C ABI), for tests
/// that call them directly, beside a library that exports another model under the real names.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::export_fmi2!(@impl [no_mangle] $model);
    };
    ($model:ty, mangled) => {
        $crate::export_fmi2!(@impl [] $model);
    };
    (@impl [$($attr:meta)?] $model:ty) => {
        /// `fmi2GetTypesPlatform`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetTypesPlatform() -> $crate::fmi2::types::fmi2String {
            $crate::fmi2::exports::get_types_platform()
        }

        /// `fmi2GetVersion`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub extern "C" fn fmi2GetVersion() -> $crate::fmi2::types::fmi2String {
            $crate::fmi2::exports::get_version()
        }

        /// `fmi2SetDebugLogging`.
        ///
        /// # Safety
        /// FMI 2.0 calling conventions: `c` from `fmi2Instantiate`, `categories` an array of `nCategories` C strings.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::fmi2::types::fmi2Component,
            loggingOn: $crate::fmi2::types::fmi2Boolean,
            nCategories: usize,
            categories: *const $crate::fmi2::types::fmi2String,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_debug_logging::<$model>(c, loggingOn, nCategories, categories) }
        }

        /// `fmi2Instantiate`.
        ///
        /// # Safety
        /// FMI 2.0 calling conventions: C strings or NULL; `functions` NULL or a valid callback struct.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instanceName: $crate::fmi2::types::fmi2String,
            fmuType: $crate::fmi2::types::fmi2Type,
            fmuGUID: $crate::fmi2::types::fmi2String,
            fmuResourceLocation: $crate::fmi2::types::fmi2String,
            functions: *const $crate::fmi2::types::fmi2CallbackFunctions,
            visible: $crate::fmi2::types::fmi2Boolean,
            loggingOn: $crate::fmi2::types::fmi2Boolean,
        ) -> $crate::fmi2::types::fmi2Component {
            unsafe {
                $crate::fmi2::exports::instantiate::<$model>(
                    instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible, loggingOn,
                )
            }
        }

        /// `fmi2FreeInstance`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate` (or NULL), not used afterwards.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi2::types::fmi2Component) {
            unsafe { $crate::fmi2::exports::free_instance::<$model>(c) }
        }

        /// `fmi2SetupExperiment`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::fmi2::types::fmi2Component,
            toleranceDefined: $crate::fmi2::types::fmi2Boolean,
            tolerance: $crate::fmi2::types::fmi2Real,
            startTime: $crate::fmi2::types::fmi2Real,
            stopTimeDefined: $crate::fmi2::types::fmi2Boolean,
            stopTime: $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe {
                $crate::fmi2::exports::setup_experiment::<$model>(
                    c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime,
                )
            }
        }

        /// `fmi2EnterInitializationMode`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::fmi2::types::fmi2Component,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::enter_initialization_mode::<$model>(c) }
        }

        /// `fmi2ExitInitializationMode`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::fmi2::types::fmi2Component,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::exit_initialization_mode::<$model>(c) }
        }

        /// `fmi2Terminate`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Terminate(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::terminate::<$model>(c) }
        }

        /// `fmi2Reset`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2Reset(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::reset::<$model>(c) }
        }

        /// `fmi2GetReal`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `vr` and `value` arrays of `nvr` elements (NULL allowed when `nvr = 0`).
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_real::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2GetInteger`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::types::fmi2Integer,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_integer::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2GetBoolean`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::types::fmi2Boolean,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_boolean::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2GetString`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi2::types::fmi2String,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_string::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2SetReal`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_real::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2SetInteger`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::types::fmi2Integer,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_integer::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2SetBoolean`.
        ///
        /// # Safety
        /// As `fmi2GetReal`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::types::fmi2Boolean,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_boolean::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2SetString`.
        ///
        /// # Safety
        /// As `fmi2GetReal`; each value a C string.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi2::types::fmi2String,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_string::<$model>(c, vr, nvr, value) }
        }

        /// `fmi2GetFMUstate`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `FMUstate` points to NULL or to a state returned earlier.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::fmi2::types::fmi2Component,
            FMUstate: *mut $crate::fmi2::types::fmi2FMUstate,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2SetFMUstate`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `FMUstate` a live state of this FMU.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::fmi2::types::fmi2Component,
            FMUstate: $crate::fmi2::types::fmi2FMUstate,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2FreeFMUstate` (`c` may be NULL: the state does not reference its instance).
        ///
        /// # Safety
        /// `c` NULL or from `fmi2Instantiate`; `FMUstate` points to NULL or a live state of this FMU.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::fmi2::types::fmi2Component,
            FMUstate: *mut $crate::fmi2::types::fmi2FMUstate,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::free_fmu_state::<$model>(c, FMUstate) }
        }

        /// `fmi2SerializedFMUstateSize`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `FMUstate` a live state; `size` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::fmi2::types::fmi2Component,
            FMUstate: $crate::fmi2::types::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::serialized_fmu_state_size::<$model>(c, FMUstate, size) }
        }

        /// `fmi2SerializeFMUstate`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `FMUstate` a live state; `serializedState` writable for `size` bytes.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::fmi2::types::fmi2Component,
            FMUstate: $crate::fmi2::types::fmi2FMUstate,
            serializedState: *mut $crate::fmi2::types::fmi2Byte,
            size: usize,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::serialize_fmu_state::<$model>(c, FMUstate, serializedState, size) }
        }

        /// `fmi2DeSerializeFMUstate`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `serializedState` readable for `size` bytes; `FMUstate` points to NULL or
        /// a live state.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::fmi2::types::fmi2Component,
            serializedState: *const $crate::fmi2::types::fmi2Byte,
            size: usize,
            FMUstate: *mut $crate::fmi2::types::fmi2FMUstate,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::deserialize_fmu_state::<$model>(c, serializedState, size, FMUstate) }
        }

        /// `fmi2GetDirectionalDerivative` (not supported: `fmi2Error`).
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::fmi2::types::fmi2Component,
            vUnknown_ref: *const $crate::fmi2::types::fmi2ValueReference,
            nUnknown: usize,
            vKnown_ref: *const $crate::fmi2::types::fmi2ValueReference,
            nKnown: usize,
            dvKnown: *const $crate::fmi2::types::fmi2Real,
            dvUnknown: *mut $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe {
                $crate::fmi2::exports::get_directional_derivative::<$model>(
                    c, vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown,
                )
            }
        }

        /// `fmi2SetRealInputDerivatives`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::types::fmi2Integer,
            value: *const $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::set_real_input_derivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2GetRealOutputDerivatives`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi2::types::fmi2Component,
            vr: *const $crate::fmi2::types::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi2::types::fmi2Integer,
            value: *mut $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_real_output_derivatives::<$model>(c, vr, nvr, order, value) }
        }

        /// `fmi2DoStep`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi2::types::fmi2Component,
            currentCommunicationPoint: $crate::fmi2::types::fmi2Real,
            communicationStepSize: $crate::fmi2::types::fmi2Real,
            noSetFMUStatePriorToCurrentPoint: $crate::fmi2::types::fmi2Boolean,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe {
                $crate::fmi2::exports::do_step::<$model>(
                    c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint,
                )
            }
        }

        /// `fmi2CancelStep` (there is never a pending step: `fmi2Error`).
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2CancelStep(c: $crate::fmi2::types::fmi2Component) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::cancel_step::<$model>(c) }
        }

        /// `fmi2GetStatus`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `value` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi2::types::fmi2Component,
            s: $crate::fmi2::types::fmi2StatusKind,
            value: *mut $crate::fmi2::types::fmi2Status,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_status::<$model>(c, s, value) }
        }

        /// `fmi2GetRealStatus`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `value` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi2::types::fmi2Component,
            s: $crate::fmi2::types::fmi2StatusKind,
            value: *mut $crate::fmi2::types::fmi2Real,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_real_status::<$model>(c, s, value) }
        }

        /// `fmi2GetIntegerStatus`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `value` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi2::types::fmi2Component,
            s: $crate::fmi2::types::fmi2StatusKind,
            value: *mut $crate::fmi2::types::fmi2Integer,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_integer_status::<$model>(c, s, value) }
        }

        /// `fmi2GetBooleanStatus`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `value` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi2::types::fmi2Component,
            s: $crate::fmi2::types::fmi2StatusKind,
            value: *mut $crate::fmi2::types::fmi2Boolean,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_boolean_status::<$model>(c, s, value) }
        }

        /// `fmi2GetStringStatus`.
        ///
        /// # Safety
        /// `c` from `fmi2Instantiate`; `value` writable.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi2::types::fmi2Component,
            s: $crate::fmi2::types::fmi2StatusKind,
            value: *mut $crate::fmi2::types::fmi2String,
        ) -> $crate::fmi2::types::fmi2Status {
            unsafe { $crate::fmi2::exports::get_string_status::<$model>(c, s, value) }
        }
    };
}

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
                callbacks: boundary::Callbacks::from_raw(functions),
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
