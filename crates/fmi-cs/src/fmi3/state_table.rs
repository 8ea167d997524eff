//! The FMI 3.0 Co-Simulation state machine (FMI 3.0.2, section 4.2, "State Machine for Co-Simulation"): for
//! every function that takes an instance the set of states in which it may be called, checked in one prologue
//! (`Instance::call`). `Fatal` allows only `fmi3FreeInstance`.
//!
//! Configuration mode is entered from `Instantiated` or from `StepMode` (the standard's Reconfiguration Mode,
//! one state here: the instance remembers where to return). Event mode exists only for a model with
//! `hasEventMode` whose importer asked for it (`eventModeUsed`).

/// A state of the Co-Simulation state machine (the "start and end" state is "no instance").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum State {
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    EventMode,
    StepMode,
    IntermediateUpdateMode,
    Terminated,
    Error,
    Fatal,
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::ConfigurationMode,
        State::InitializationMode,
        State::EventMode,
        State::StepMode,
        State::IntermediateUpdateMode,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    pub const fn bit(self) -> u16 {
        1 << self as u16
    }

    pub const fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::ConfigurationMode => "ConfigurationMode",
            State::InitializationMode => "InitializationMode",
            State::EventMode => "EventMode",
            State::StepMode => "StepMode",
            State::IntermediateUpdateMode => "IntermediateUpdateMode",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }
}

impl std::fmt::Display for State {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

const INST: u16 = State::Instantiated.bit();
const CONF: u16 = State::ConfigurationMode.bit();
const INIT: u16 = State::InitializationMode.bit();
const EVENT: u16 = State::EventMode.bit();
const STEP: u16 = State::StepMode.bit();
const IU: u16 = State::IntermediateUpdateMode.bit();
const TERM: u16 = State::Terminated.bit();
const ERR: u16 = State::Error.bit();
const FATAL: u16 = State::Fatal.bit();

/// Where the instance can be reset and its FMU state got, set or (de)serialized.
const SETTLED: u16 = INST | INIT | EVENT | STEP | TERM | ERR;
/// Where values can be read (in intermediate update mode only what the callback allows: checked there).
const READABLE: u16 = INIT | EVENT | STEP | IU | TERM | ERR;
/// Where values can be written (which variables: the settability rules).
const WRITABLE: u16 = INST | CONF | INIT | EVENT | STEP | IU;
/// Every state but `Fatal`.
const LIVE: u16 = SETTLED | CONF | IU;

macro_rules! functions {
    ($($variant:ident = $name:literal : $mask:expr,)*) => {
        /// An FMI 3.0 function that takes an instance.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Func { $($variant,)* }

        impl Func {
            pub const ALL: &'static [Func] = &[$(Func::$variant,)*];

            /// The C name, e.g. `"fmi3DoStep"`.
            pub const fn name(self) -> &'static str {
                match self { $(Func::$variant => $name,)* }
            }

            /// The states in which the function may be called.
            pub const fn allowed(self) -> u16 {
                match self { $(Func::$variant => $mask,)* }
            }
        }
    };
}

functions! {
    SetDebugLogging = "fmi3SetDebugLogging": LIVE,
    // Not from inside the intermediate-update callback: the step under way still uses the instance.
    FreeInstance = "fmi3FreeInstance": (LIVE & !IU) | FATAL,
    EnterInitializationMode = "fmi3EnterInitializationMode": INST,
    ExitInitializationMode = "fmi3ExitInitializationMode": INIT,
    EnterEventMode = "fmi3EnterEventMode": STEP,
    Terminate = "fmi3Terminate": EVENT | STEP,
    Reset = "fmi3Reset": SETTLED | CONF,
    GetFloat64 = "fmi3GetFloat64": READABLE,
    GetInt32 = "fmi3GetInt32": READABLE,
    GetInt64 = "fmi3GetInt64": READABLE,
    GetBoolean = "fmi3GetBoolean": READABLE,
    GetString = "fmi3GetString": READABLE,
    GetBinary = "fmi3GetBinary": READABLE,
    // Float32, Int8 … UInt64 but Int32 and Int64: the layer has no variables of these types.
    GetOther = "fmi3Get": READABLE,
    SetFloat64 = "fmi3SetFloat64": WRITABLE,
    SetInt32 = "fmi3SetInt32": WRITABLE,
    SetInt64 = "fmi3SetInt64": WRITABLE,
    SetBoolean = "fmi3SetBoolean": WRITABLE,
    SetString = "fmi3SetString": WRITABLE,
    SetBinary = "fmi3SetBinary": WRITABLE,
    SetOther = "fmi3Set": WRITABLE,
    GetNumberOfVariableDependencies = "fmi3GetNumberOfVariableDependencies": SETTLED | IU,
    GetVariableDependencies = "fmi3GetVariableDependencies": SETTLED | IU,
    GetFMUState = "fmi3GetFMUState": SETTLED,
    SetFMUState = "fmi3SetFMUState": SETTLED,
    FreeFMUState = "fmi3FreeFMUState": SETTLED,
    SerializedFMUStateSize = "fmi3SerializedFMUStateSize": SETTLED,
    SerializeFMUState = "fmi3SerializeFMUState": SETTLED,
    DeserializeFMUState = "fmi3DeserializeFMUState": SETTLED,
    GetDirectionalDerivative = "fmi3GetDirectionalDerivative": INIT | EVENT | STEP | TERM | ERR,
    GetAdjointDerivative = "fmi3GetAdjointDerivative": INIT | EVENT | STEP | TERM | ERR,
    EnterConfigurationMode = "fmi3EnterConfigurationMode": INST | STEP,
    ExitConfigurationMode = "fmi3ExitConfigurationMode": CONF,
    EvaluateDiscreteStates = "fmi3EvaluateDiscreteStates": EVENT | STEP,
    UpdateDiscreteStates = "fmi3UpdateDiscreteStates": EVENT,
    EnterStepMode = "fmi3EnterStepMode": EVENT,
    GetOutputDerivatives = "fmi3GetOutputDerivatives": STEP | IU | TERM | ERR,
    DoStep = "fmi3DoStep": STEP,
    // Model Exchange, Scheduled Execution and clock functions: never available (checked after the state).
    Unavailable = "fmi3": LIVE,
}

impl Func {
    /// The calls that read values through the model's getters (`Model::prepare_reads` runs before a run of them).
    pub const fn reads_values(self) -> bool {
        matches!(
            self,
            Func::GetFloat64 | Func::GetInt32 | Func::GetInt64 | Func::GetBoolean | Func::GetString | Func::GetBinary
        )
    }

    pub const fn allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

impl std::fmt::Display for Func {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
