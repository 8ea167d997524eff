//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, section 4.2.4, "Calling sequence"): for every FMI
//! function the set of states in which it may be called. [`Func::allowed_in`] is checked in one prologue
//! (`Instance::call`) used by every instance method.
//!
//! `StepInProgress` exists for completeness: this layer's `fmi2DoStep` is synchronous and never returns
//! `fmi2Pending`, so the instance never enters it (and `fmi2CancelStep` is therefore never allowed).
//! `Fatal` allows only `fmi2FreeInstance`, so an importer can still release the memory.

use serde::{Deserialize, Serialize};

/// A state of the Co-Simulation state machine (the "start and end" state is "no instance").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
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
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepInProgress => "StepInProgress",
            State::StepFailed => "StepFailed",
            State::StepCanceled => "StepCanceled",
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

/// A set of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(pub u16);

impl States {
    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

const INST: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const DONE: u16 = State::StepComplete.bit();
const PROG: u16 = State::StepInProgress.bit();
const FAIL: u16 = State::StepFailed.bit();
const CANC: u16 = State::StepCanceled.bit();
const TERM: u16 = State::Terminated.bit();
const ERR: u16 = State::Error.bit();
const FATAL: u16 = State::Fatal.bit();

/// Every state in which the instance can be reset, freed, and its FMU state got, set or (de)serialized.
const RESETTABLE: u16 = INST | INIT | DONE | FAIL | CANC | TERM | ERR;
/// Where values can be read (not before initialization mode).
const READABLE: u16 = INIT | DONE | FAIL | CANC | TERM | ERR;
/// Where values can be written (which variables: see `Instance::check_settable`).
const WRITABLE: u16 = INST | INIT | DONE;

macro_rules! functions {
    ($($variant:ident = $name:literal : $mask:expr,)*) => {
        /// An FMI 2.0 function that takes an instance.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Func { $($variant,)* }

        impl Func {
            pub const ALL: &'static [Func] = &[$(Func::$variant,)*];

            /// The C name, e.g. `"fmi2DoStep"`.
            pub const fn name(self) -> &'static str {
                match self { $(Func::$variant => $name,)* }
            }

            /// The states in which the function may be called.
            pub const fn allowed(self) -> States {
                match self { $(Func::$variant => States($mask),)* }
            }
        }
    };
}

functions! {
    SetDebugLogging = "fmi2SetDebugLogging": RESETTABLE | PROG,
    FreeInstance = "fmi2FreeInstance": RESETTABLE | FATAL,
    SetupExperiment = "fmi2SetupExperiment": INST,
    EnterInitializationMode = "fmi2EnterInitializationMode": INST,
    ExitInitializationMode = "fmi2ExitInitializationMode": INIT,
    Terminate = "fmi2Terminate": DONE | FAIL,
    Reset = "fmi2Reset": RESETTABLE,
    GetReal = "fmi2GetReal": READABLE,
    GetInteger = "fmi2GetInteger": READABLE,
    GetBoolean = "fmi2GetBoolean": READABLE,
    GetString = "fmi2GetString": READABLE,
    SetReal = "fmi2SetReal": WRITABLE,
    SetInteger = "fmi2SetInteger": WRITABLE,
    SetBoolean = "fmi2SetBoolean": WRITABLE,
    SetString = "fmi2SetString": WRITABLE,
    GetFMUstate = "fmi2GetFMUstate": RESETTABLE,
    SetFMUstate = "fmi2SetFMUstate": RESETTABLE,
    FreeFMUstate = "fmi2FreeFMUstate": RESETTABLE,
    SerializedFMUstateSize = "fmi2SerializedFMUstateSize": RESETTABLE,
    SerializeFMUstate = "fmi2SerializeFMUstate": RESETTABLE,
    DeSerializeFMUstate = "fmi2DeSerializeFMUstate": RESETTABLE,
    GetDirectionalDerivative = "fmi2GetDirectionalDerivative": READABLE,
    SetRealInputDerivatives = "fmi2SetRealInputDerivatives": INST | INIT | DONE,
    GetRealOutputDerivatives = "fmi2GetRealOutputDerivatives": DONE | FAIL | CANC | TERM | ERR,
    DoStep = "fmi2DoStep": DONE,
    CancelStep = "fmi2CancelStep": PROG,
    GetStatus = "fmi2GetStatus": DONE | PROG | FAIL | TERM,
    GetRealStatus = "fmi2GetRealStatus": DONE | PROG | FAIL | TERM,
    GetIntegerStatus = "fmi2GetIntegerStatus": DONE | PROG | FAIL | TERM,
    GetBooleanStatus = "fmi2GetBooleanStatus": DONE | PROG | FAIL | TERM,
    GetStringStatus = "fmi2GetStringStatus": DONE | PROG | FAIL | TERM,
}

impl Func {
    /// `fmi2GetReal`, `fmi2GetInteger`, `fmi2GetBoolean`, `fmi2GetString`: the calls that read values through the
    /// model's getters (before the first of a run of them the layer calls `Model::prepare_reads`).
    pub const fn reads_values(self) -> bool {
        matches!(self, Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString)
    }

    pub const fn allowed_in(self, state: State) -> bool {
        self.allowed().contains(state)
    }

    /// "fmi2DoStep is not allowed in state InitializationMode."
    pub fn not_allowed_message(self, state: State) -> String {
        format!("{} is not allowed in state {}.", self.name(), state.name())
    }
}

impl std::fmt::Display for Func {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
