//! [`export_fmi3!`](crate::export_fmi3): every `fmi3*` C symbol for one model, each a one-line call of the generic
//! function in [`super::exports`] (the safety contract is the FMI 3.0 C API's, stated there).

/// Exports the FMI 3.0 C API (Co-Simulation working; Model Exchange, Scheduled Execution and clock functions
/// answering `fmi3Error` with the reason) for one model type; beside `export_fmi2!` the two sets of names differ.
///
/// ```ignore
/// fmi_cs::export_fmi3!(crate::MyModel);
/// mod toy_fmu { fmi_cs::export_fmi3!(super::Toy, mangled); } // without #[no_mangle], for tests
/// ```
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::export_fmi3!(@impl [no_mangle] $model);
    };
    ($model:ty, mangled) => {
        $crate::export_fmi3!(@impl [] $model);
    };
    (@impl [$($attr:meta)?] $model:ty) => {
        $crate::export_fmi3!(@fns [$($attr)?] $model;
            fmi3SetDebugLogging = set_debug_logging(c: $crate::fmi3::types::fmi3Instance, loggingOn: bool, n: usize, categories: *const $crate::fmi3::types::fmi3String) -> $crate::fmi3::types::fmi3Status;
            fmi3InstantiateModelExchange = instantiate_model_exchange(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String, visible: bool,
                loggingOn: bool, env: $crate::fmi3::types::fmi3InstanceEnvironment, log: Option<$crate::fmi3::types::fmi3LogMessageCallback>) -> $crate::fmi3::types::fmi3Instance;
            fmi3InstantiateCoSimulation = instantiate_co_simulation(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String, visible: bool,
                loggingOn: bool, eventModeUsed: bool, earlyReturnAllowed: bool, required: *const u32, nRequired: usize,
                env: $crate::fmi3::types::fmi3InstanceEnvironment, log: Option<$crate::fmi3::types::fmi3LogMessageCallback>,
                update: Option<$crate::fmi3::types::fmi3IntermediateUpdateCallback>) -> $crate::fmi3::types::fmi3Instance;
            fmi3InstantiateScheduledExecution = instantiate_scheduled_execution(name: $crate::fmi3::types::fmi3String, token: $crate::fmi3::types::fmi3String, resources: $crate::fmi3::types::fmi3String,
                visible: bool, loggingOn: bool, env: $crate::fmi3::types::fmi3InstanceEnvironment, log: Option<$crate::fmi3::types::fmi3LogMessageCallback>,
                clock: Option<$crate::fmi3::types::fmi3ClockUpdateCallback>,
                lock: Option<$crate::fmi3::types::fmi3LockPreemptionCallback>,
                unlock: Option<$crate::fmi3::types::fmi3UnlockPreemptionCallback>) -> $crate::fmi3::types::fmi3Instance;
            fmi3FreeInstance = free_instance(c: $crate::fmi3::types::fmi3Instance) -> ();
            fmi3EnterInitializationMode = enter_initialization_mode(c: $crate::fmi3::types::fmi3Instance, tolDefined: bool, tol: f64, start: f64,
                stopDefined: bool, stop: f64) -> $crate::fmi3::types::fmi3Status;
            fmi3ExitInitializationMode = exit_initialization_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterEventMode = enter_event_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3Terminate = terminate(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3Reset = reset(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFloat32 = get_float32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut f32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFloat64 = get_float64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt8 = get_int8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut i8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt8 = get_uint8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt16 = get_int16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut i16, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt16 = get_uint16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u16, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt32 = get_int32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut i32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt32 = get_uint32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetInt64 = get_int64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut i64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetUInt64 = get_uint64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetBoolean = get_boolean(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetString = get_string(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut $crate::fmi3::types::fmi3String, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetBinary = get_binary(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, sizes: *mut usize, v: *mut *const u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetClock = get_clock(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *mut u8) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFloat32 = set_float32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const f32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFloat64 = set_float64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt8 = set_int8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const i8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt8 = set_uint8(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt16 = set_int16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const i16, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt16 = set_uint16(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u16, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt32 = set_int32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const i32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt32 = set_uint32(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u32, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetInt64 = set_int64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const i64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetUInt64 = set_uint64(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetBoolean = set_boolean(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetString = set_string(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const $crate::fmi3::types::fmi3String, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetBinary = set_binary(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, sizes: *const usize, v: *const *const u8, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SetClock = set_clock(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, v: *const u8) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfVariableDependencies = get_number_of_variable_dependencies(c: $crate::fmi3::types::fmi3Instance, vr: u32, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetVariableDependencies = get_variable_dependencies(c: $crate::fmi3::types::fmi3Instance, vr: u32, e: *mut usize, ind: *mut u32,
                ei: *mut usize, kinds: *mut $crate::fmi3::types::fmi3DependencyKind, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetFMUState = get_fmu_state(c: $crate::fmi3::types::fmi3Instance, s: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3SetFMUState = set_fmu_state(c: $crate::fmi3::types::fmi3Instance, s: $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3FreeFMUState = free_fmu_state(c: $crate::fmi3::types::fmi3Instance, s: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3SerializedFMUStateSize = serialized_fmu_state_size(c: $crate::fmi3::types::fmi3Instance, s: $crate::fmi3::types::fmi3FMUState, size: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3SerializeFMUState = serialize_fmu_state(c: $crate::fmi3::types::fmi3Instance, s: $crate::fmi3::types::fmi3FMUState, bytes: *mut u8, size: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3DeserializeFMUState = deserialize_fmu_state(c: $crate::fmi3::types::fmi3Instance, bytes: *const u8, size: usize, s: *mut $crate::fmi3::types::fmi3FMUState) -> $crate::fmi3::types::fmi3Status;
            fmi3GetDirectionalDerivative = get_directional_derivative(c: $crate::fmi3::types::fmi3Instance, u: *const u32, nu: usize, k: *const u32,
                nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetAdjointDerivative = get_adjoint_derivative(c: $crate::fmi3::types::fmi3Instance, u: *const u32, nu: usize, k: *const u32,
                nk: usize, seed: *const f64, ns: usize, sens: *mut f64, nsens: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterConfigurationMode = enter_configuration_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3ExitConfigurationMode = exit_configuration_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetIntervalDecimal = get_interval_decimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, x: *mut f64,
                q: *mut $crate::fmi3::types::fmi3IntervalQualifier) -> $crate::fmi3::types::fmi3Status;
            fmi3GetIntervalFraction = get_interval_fraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, k: *mut u64, r: *mut u64,
                q: *mut $crate::fmi3::types::fmi3IntervalQualifier) -> $crate::fmi3::types::fmi3Status;
            fmi3GetShiftDecimal = get_shift_decimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, x: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3GetShiftFraction = get_shift_fraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, k: *mut u64, r: *mut u64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetIntervalDecimal = set_interval_decimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, x: *const f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetIntervalFraction = set_interval_fraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, k: *const u64,
                r: *const u64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetShiftDecimal = set_shift_decimal(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, x: *const f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetShiftFraction = set_shift_fraction(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, k: *const u64, r: *const u64) -> $crate::fmi3::types::fmi3Status;
            fmi3EvaluateDiscreteStates = evaluate_discrete_states(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3UpdateDiscreteStates = update_discrete_states(c: $crate::fmi3::types::fmi3Instance, a: *mut u8, b: *mut u8, d: *mut u8, e: *mut u8,
                f: *mut u8, t: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterContinuousTimeMode = enter_continuous_time_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3CompletedIntegratorStep = completed_integrator_step(c: $crate::fmi3::types::fmi3Instance, noSet: bool, enter: *mut u8, term: *mut u8) -> $crate::fmi3::types::fmi3Status;
            fmi3SetTime = set_time(c: $crate::fmi3::types::fmi3Instance, t: f64) -> $crate::fmi3::types::fmi3Status;
            fmi3SetContinuousStates = set_continuous_states(c: $crate::fmi3::types::fmi3Instance, x: *const f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetContinuousStateDerivatives = get_continuous_state_derivatives(c: $crate::fmi3::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetEventIndicators = get_event_indicators(c: $crate::fmi3::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetContinuousStates = get_continuous_states(c: $crate::fmi3::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNominalsOfContinuousStates = get_nominals_of_continuous_states(c: $crate::fmi3::types::fmi3Instance, x: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfEventIndicators = get_number_of_event_indicators(c: $crate::fmi3::types::fmi3Instance, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3GetNumberOfContinuousStates = get_number_of_continuous_states(c: $crate::fmi3::types::fmi3Instance, n: *mut usize) -> $crate::fmi3::types::fmi3Status;
            fmi3EnterStepMode = enter_step_mode(c: $crate::fmi3::types::fmi3Instance) -> $crate::fmi3::types::fmi3Status;
            fmi3GetOutputDerivatives = get_output_derivatives(c: $crate::fmi3::types::fmi3Instance, vr: *const u32, nvr: usize, orders: *const i32,
                v: *mut f64, n: usize) -> $crate::fmi3::types::fmi3Status;
            fmi3DoStep = do_step(c: $crate::fmi3::types::fmi3Instance, t: f64, h: f64, noSet: bool, event: *mut u8, term: *mut u8, early: *mut u8,
                last: *mut f64) -> $crate::fmi3::types::fmi3Status;
            fmi3ActivateModelPartition = activate_model_partition(c: $crate::fmi3::types::fmi3Instance, clock: u32, t: f64) -> $crate::fmi3::types::fmi3Status;
        );

        /// `fmi3GetVersion`.
        $(#[$attr])?
        #[allow(non_snake_case)]
        pub extern "C" fn fmi3GetVersion() -> $crate::fmi3::types::fmi3String {
            $crate::fmi3::exports::get_version::<$model>()
        }
    };
    (@fns $attrs:tt $model:ty; $($name:ident = $imp:ident ($($arg:ident : $t:ty),*) -> $ret:ty;)*) => {$(
        $crate::export_fmi3!(@fn $attrs $model; $name = $imp ($($arg : $t),*) -> $ret);
    )*};
    (@fn [$($attr:meta)?] $model:ty; $name:ident = $imp:ident ($($arg:ident : $t:ty),*) -> $ret:ty) => {
        #[doc = concat!("`", stringify!($name), "`.")]
        ///
        /// # Safety
        /// FMI 3.0 calling conventions (see `fmi_cs::fmi3::exports`).
        $(#[$attr])?
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $t),*) -> $ret {
            unsafe { $crate::fmi3::exports::$imp::<$model>($($arg),*) }
        }
    };
}
