"""Illegal calls on build/fmi3/VehicleRide.fmu through fmpy's `FMU3Slave` (fmpy 0.3.32).

FMI 3.0 ("Status Returned by Functions"): "When detecting illegal arguments or a function call not allowed in the
current state according to the respective state machine, the FMU must return fmi3Error"; and ("State Machine and
Semantics") "If any function called in super state FMU State Setable returns fmi3Error, the FMU enters state
Terminated", from which fmi3Reset, or fmi3SetFMUState with a state got before, starts again. So each call here must
raise fmi3Error with exactly one logged error sentence naming the function (and the variable, for a value), after
which the instance refuses fmi3DoStep, and fmi3Reset or fmi3SetFMUState makes it usable again. Calls after
fmi3FreeInstance cannot be made: the instance pointer is gone.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from slave3 import ERROR, FMICallException

CLASS_E = 5  # RoadClass item E


def refused(s, call, *words: str) -> str:
    """`call` raises fmi3Error and the FMU logs exactly one error sentence that contains each of `words`."""
    before = len(s.messages)
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == ERROR, info.value
    errors = s.errors_since(before)
    assert len(errors) == 1, s.messages[before:]
    (error,) = errors
    for w in words:
        assert w in error, error
    assert error.endswith(".") and error.count(". ") == 0, f"not one sentence: {error}"
    return error


def fenced_then_reset(s, float_outputs):
    """After the error a step is refused; fmi3Reset returns to Instantiated and a new run steps again."""
    refused(s, lambda: s.fmu.doStep(s.time, 0.01), "fmi3DoStep", "not allowed in state")
    s.fmu.reset()
    s.initialize()
    before = len(s.messages)
    s.step(0.01)
    assert s.errors_since(before) == [] and np.all(np.isfinite(s.floats(float_outputs)))


def test_do_step_before_initialisation(slave3, float_outputs3):
    s = slave3()
    refused(s, lambda: s.fmu.doStep(0.0, 0.01), "fmi3DoStep", "Instantiated")
    fenced_then_reset(s, float_outputs3)


def test_setting_a_fixed_parameter_in_step_mode(slave3, float_outputs3):
    s = slave3()
    s.initialize()
    s.step(0.01)
    refused(s, lambda: s.set("road.class", CLASS_E), "fmi3SetInt64", "road.class", "StepMode")
    fenced_then_reset(s, float_outputs3)


@pytest.mark.parametrize("kind", ["get", "set"])
@pytest.mark.parametrize("which", ["unknown", "another type's"])
def test_an_unknown_value_reference(kind, which, slave3, model_description3, float_outputs3):
    """A reference no variable has, and an Int32's reference through the Float64 functions."""
    s = slave3()
    s.initialize()
    if which == "unknown":
        vr = max(v.valueReference for v in model_description3.modelVariables) + 7
    else:
        vr = s.vr("road.classCode")
    if kind == "get":
        refused(s, lambda: s.fmu.getFloat64([vr]), "fmi3GetFloat64", f"value reference {vr}")
    else:
        refused(s, lambda: s.fmu.setFloat64([vr], [1.0]), "fmi3SetFloat64", f"value reference {vr}")
    fenced_then_reset(s, float_outputs3)


@pytest.mark.parametrize("h", [-0.01, 0.0, math.nan, math.inf])
def test_a_step_size_that_is_not_positive_and_finite(h, slave3, float_outputs3):
    s = slave3()
    s.initialize()
    refused(s, lambda: s.fmu.doStep(0.0, h), "fmi3DoStep", "communicationStepSize")
    fenced_then_reset(s, float_outputs3)


def test_a_step_from_the_wrong_communication_point(slave3, float_outputs3):
    s = slave3()
    s.initialize()
    s.step(0.01)
    refused(s, lambda: s.fmu.doStep(0.5, 0.01), "fmi3DoStep", "currentCommunicationPoint = 0.5")
    fenced_then_reset(s, float_outputs3)


@pytest.mark.parametrize("value, rule", [(-1.0, "min = 0"), (150.5, "max = 150"), (math.nan, "NaN")])
def test_a_value_out_of_its_range(value, rule, slave3, float_outputs3):
    """vehicle.speed is declared min = 0, max = 150 (m/s)."""
    s = slave3()
    s.initialize()
    refused(s, lambda: s.set("vehicle.speed", value), "fmi3SetFloat64", "vehicle.speed", rule)
    fenced_then_reset(s, float_outputs3)


def test_a_damaged_serialized_state(slave3, float_outputs3):
    s = slave3()
    s.initialize()
    data = s.fmu.serializeFMUState(s.fmu.getFMUState())
    refused(s, lambda: s.fmu.deserializeFMUState(data[: len(data) // 2]), "fmi3DeserializeFMUState")
    fenced_then_reset(s, float_outputs3)


def test_terminate_twice(slave3, float_outputs3):
    s = slave3()
    s.initialize()
    s.step(0.01)
    s.fmu.terminate()
    refused(s, lambda: s.fmu.terminate(), "fmi3Terminate", "Terminated")
    fenced_then_reset(s, float_outputs3)


def _probe_terminated(s) -> list[str]:
    """The calls the standard's Terminated state allows (get, fmi3GetFMUState, fmi3Reset) and some it does not, each
    on its own copy of the instance's state; "ok" or "refused" for each."""
    state = s.fmu.getFMUState()
    probes = [lambda: s.floats(["body.heave"]), lambda: s.set("vehicle.speed", 20.0),
              lambda: s.fmu.doStep(s.time, 0.01), lambda: s.fmu.terminate(),
              lambda: s.fmu.freeFMUState(s.fmu.getFMUState()), lambda: s.fmu.enterInitializationMode(startTime=0.0),
              lambda: s.fmu.reset()]
    outcomes = []
    for probe in probes:
        s.fmu.setFMUState(state)
        try:
            probe()
            outcomes.append("ok")
        except FMICallException as e:
            assert e.status == ERROR
            outcomes.append("refused")
    s.fmu.setFMUState(state)
    s.fmu.freeFMUState(state)
    return outcomes


def test_after_an_error_the_instance_is_as_terminated(slave3):
    """The standard's Terminated state, whether reached by fmi3Terminate or by an fmi3Error."""
    terminated = slave3(name="terminated")
    terminated.initialize()
    terminated.step(0.01)
    terminated.fmu.terminate()
    failed = slave3(name="failed")
    failed.initialize()
    failed.step(0.01)
    refused(failed, lambda: failed.set("vehicle.speed", -1.0), "vehicle.speed")
    expected = ["ok", "refused", "refused", "refused", "ok", "refused", "ok"]
    assert _probe_terminated(terminated) == expected
    assert _probe_terminated(failed) == expected


def test_set_fmu_state_after_an_error_continues_the_run(slave3, float_outputs3):
    """The standard's other way out of fmi3Error: a state got before the error, set, continues as if no error."""
    s = slave3()
    s.initialize({"road.class": CLASS_E})
    for _ in range(20):
        s.step(0.01)
    state, mark = s.fmu.getFMUState(), s.time
    for _ in range(20):
        s.step(0.01)
    expected = s.floats(float_outputs3)
    s.fmu.setFMUState(state)
    s.time = mark
    refused(s, lambda: s.set("vehicle.speed", -1.0), "vehicle.speed")
    s.fmu.setFMUState(state)
    for _ in range(20):
        s.step(0.01)
    assert s.floats(float_outputs3).tobytes() == expected.tobytes()
    s.fmu.freeFMUState(state)


def test_an_enumeration_through_the_int32_functions(slave3, float_outputs3):
    """FMI 3.0 Enumerations are Int64 (fmi3SetInt64); road.class's reference through fmi3SetInt32 is refused."""
    s = slave3()
    refused(s, lambda: s.fmu.setInt32([s.vr("road.class")], [CLASS_E]), "fmi3SetInt32", "road.class",
            "fmi3SetInt64")
    fenced_then_reset(s, float_outputs3)


def test_more_values_than_value_references(slave3, float_outputs3):
    """This FMU has no arrays: nValues must equal nValueReferences."""
    s = slave3()
    s.initialize()
    refused(s, lambda: s.fmu.getFloat64([s.vr("body.heave")], nValues=2), "fmi3GetFloat64", "nValues = 2")
    fenced_then_reset(s, float_outputs3)


def test_a_wrong_instantiation_token_gives_no_instance(unzipdir3, model_description3):
    """fmi3InstantiateCoSimulation returns NULL, logging one sentence with both tokens."""
    from fmpy.fmi3 import FMU3Slave

    messages = []
    fmu = FMU3Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=str(unzipdir3),
                    modelIdentifier=model_description3.coSimulation.modelIdentifier, instanceName="wrong")
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(loggingOn=True, logMessage=lambda env, status, category, m: messages.append((status, m)))
    errors = [m.decode() for status, m in messages if status >= ERROR]
    assert len(errors) == 1, messages
    assert errors[0].startswith("fmi3InstantiateCoSimulation") and model_description3.guid in errors[0], errors
    assert "{00000000-0000-0000-0000-000000000000}" in errors[0]


# --- every variable ------------------------------------------------------------------------------------------------


def _beyond_range(v) -> list:
    """Values just outside v's declared range: the next double past a Float64 bound (and NaN), one past an Int32
    bound (within int32), one past the smallest and the largest item of an Enumeration."""
    if v.type == "Float64":
        out = [math.nan]
        if v.min is not None:
            out.append(float(np.nextafter(float(v.min), -math.inf)))
        if v.max is not None:
            out.append(float(np.nextafter(float(v.max), math.inf)))
        return out
    if v.type == "Int32":
        bounds = [(v.min, -1), (v.max, 1)]
        return [int(b) + d for b, d in bounds if b is not None and -2**31 <= int(b) + d < 2**31]
    if v.type == "Enumeration":
        items = [int(i.value) for i in v.declaredType.items]
        return [min(items) - 1, max(items) + 1]
    return []


def _restart(s, step_mode: bool):
    s.fmu.reset()
    s.fmu.enterInitializationMode(startTime=0.0)
    if step_mode:
        s.fmu.exitInitializationMode()
        s.time = 0.0


def test_every_value_beyond_its_declared_range(slave3, model_description3):
    """In initialisation mode, where every parameter and input may be set: each refused, naming the variable."""
    s = slave3(logging=False)  # errors are logged whatever the setting
    tried = 0
    for v in model_description3.modelVariables:
        if v.causality not in ("parameter", "input"):
            continue
        for x in _beyond_range(v):
            _restart(s, step_mode=False)
            refused(s, lambda: s.set(v.name, x), f"fmi3Set{'Int64' if v.type == 'Enumeration' else v.type}",
                    f"{v.name} = ")
            tried += 1
    print(f"\n{tried} values beyond a declared range refused")
    assert tried > 50


def test_every_variable_that_cannot_be_set_there(slave3, model_description3):
    """Outputs, calculated parameters and time in initialisation mode; fixed parameters in step mode. Tunable
    parameters and inputs set to their start values in step mode are accepted."""
    s = slave3(logging=False)
    example = {"Float64": 1.0, "Int32": 1, "Enumeration": 1, "Boolean": True, "String": "x", "Binary": b"x"}
    tried, accepted = 0, 0
    for v in model_description3.modelVariables:
        if v.causality in ("output", "calculatedParameter", "independent"):
            _restart(s, step_mode=False)
        elif v.variability == "fixed":
            _restart(s, step_mode=True)
        else:
            _restart(s, step_mode=True)
            before = len(s.messages)
            s.set(v.name, float(v.start))
            assert s.errors_since(before) == [], v.name
            accepted += 1
            continue
        refused(s, lambda: s.set(v.name, example[v.type]), v.name, "cannot be set")
        tried += 1
    print(f"\n{tried} variables refused where they cannot be set, {accepted} accepted in step mode")
    assert tried > 100 and accepted > 10
