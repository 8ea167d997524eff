//! [`export_fmi2!`](crate::export_fmi2): the 34 `fmi2*` C symbols for one model, each a one-line call of the
//! generic function of the same name in [`super::exports`].

/// Exports the FMI 2.0 Co-Simulation C API for one model type.
///
/// ```ignore
/// fmi_cs::export_fmi2!(crate::MyModel);
/// ```
/// defines `#[no_mangle] pub unsafe extern "C" fn fmi2GetVersion`, `fmi2Instantiate`, … `fmi2GetStringStatus`
/// at the invocation site (invoke it once per binary: the symbols are global).
///
/// ```ignore
/// mod toy_fmu { fmi_cs::export_fmi2!(super::Toy, mangled); }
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
