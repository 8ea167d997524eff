"""The FMI 2.0 Co-Simulation calling-sequence table, written from the standard (FMI 2.0.4, section 4.2.4, table
"State machine of calling sequence from master to slave"), deliberately NOT from crates/fmi-cs/src/fmi2/state_table.rs: the
tests compare the FMU's behaviour against this independent copy.

Columns of the standard: start/end, instantiated, initializationMode, stepComplete, stepInProgress, stepFailed,
stepCanceled, terminated, error, fatal. Footnoted cells ("7": always, values for debugging only; "8": always,
values usable only if the status is fmi2Terminated; "1", "2", "3", "6": setting restricted by causality and
variability) count as allowed. Fatal is left out: nothing but fmi2FreeInstance makes sense there, and the FMU can
only reach it through an internal panic.
"""

INSTANTIATED = "Instantiated"
INIT = "InitializationMode"
STEP_COMPLETE = "StepComplete"
IN_PROGRESS = "StepInProgress"
FAILED = "StepFailed"
CANCELED = "StepCanceled"
TERMINATED = "Terminated"
ERROR = "Error"

ALL = (INSTANTIATED, INIT, STEP_COMPLETE, IN_PROGRESS, FAILED, CANCELED, TERMINATED, ERROR)
# The states an importer can bring this FMU into from outside (fmi2DoStep is synchronous and never returns
# fmi2Discard or fmi2Pending, so StepInProgress, StepFailed and StepCanceled cannot be reached).
REACHABLE = (INSTANTIATED, INIT, STEP_COMPLETE, TERMINATED, ERROR)

_STATE_FNS = {INSTANTIATED, INIT, STEP_COMPLETE, FAILED, CANCELED, TERMINATED, ERROR}
_GET = {INIT, STEP_COMPLETE, FAILED, CANCELED, TERMINATED, ERROR}
_SET = {INSTANTIATED, INIT, STEP_COMPLETE}
_STATUS = {STEP_COMPLETE, IN_PROGRESS, FAILED, TERMINATED}

ALLOWED: dict[str, set[str]] = {
    "fmi2SetDebugLogging": set(ALL),
    "fmi2FreeInstance": {INSTANTIATED, INIT, STEP_COMPLETE, FAILED, CANCELED, TERMINATED, ERROR},
    "fmi2SetupExperiment": {INSTANTIATED},
    "fmi2EnterInitializationMode": {INSTANTIATED},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {STEP_COMPLETE, FAILED},
    "fmi2Reset": set(_STATE_FNS),
    "fmi2GetReal": set(_GET),
    "fmi2GetInteger": set(_GET),
    "fmi2GetBoolean": set(_GET),
    "fmi2GetString": set(_GET),
    "fmi2SetReal": set(_SET),
    "fmi2SetInteger": set(_SET),
    "fmi2SetBoolean": set(_SET),
    "fmi2SetString": set(_SET),
    "fmi2GetFMUstate": set(_STATE_FNS),
    "fmi2SetFMUstate": set(_STATE_FNS),
    "fmi2FreeFMUstate": set(_STATE_FNS),
    "fmi2SerializedFMUstateSize": set(_STATE_FNS),
    "fmi2SerializeFMUstate": set(_STATE_FNS),
    "fmi2DeSerializeFMUstate": set(_STATE_FNS),
    "fmi2GetDirectionalDerivative": set(_GET),
    "fmi2SetRealInputDerivatives": {INSTANTIATED, INIT, STEP_COMPLETE},
    "fmi2GetRealOutputDerivatives": {STEP_COMPLETE, FAILED, CANCELED, TERMINATED, ERROR},
    "fmi2DoStep": {STEP_COMPLETE},
    "fmi2CancelStep": {IN_PROGRESS},
    "fmi2GetStatus": set(_STATUS),
    "fmi2GetRealStatus": set(_STATUS),
    "fmi2GetIntegerStatus": set(_STATUS),
    "fmi2GetBooleanStatus": set(_STATUS),
    "fmi2GetStringStatus": set(_STATUS),
}


def allowed(func: str, state: str) -> bool:
    return state in ALLOWED[func]


# Where a successful call leaves the instance (calls not listed keep the state).
TRANSITIONS = {
    "fmi2EnterInitializationMode": INIT,
    "fmi2ExitInitializationMode": STEP_COMPLETE,
    "fmi2Terminate": TERMINATED,
    "fmi2Reset": INSTANTIATED,
}
