"""Intermediate update and event mode of build/fmi3/VehicleRide.fmu through fmpy: an FMU3Slave with an
intermediate-update callback reads, inside one 1 s fmi3DoStep, the values 1 ms steps give at the same times (bit for
bit), and sets road.heightInput there as at a communication point; simulate_fmu with use_event_mode=True gives the
plain run's values at every output time."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi3 import FMU3Slave


@pytest.fixture(scope="module")
def fmu3(fmu_path):
    path = fmu_path.parent / "fmi3" / "VehicleRide.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: ./fmu-build writes it beside {fmu_path}")
    return path


@pytest.fixture(scope="module")
def unpacked(fmu3):
    md = read_model_description(str(fmu3))
    d = extract(str(fmu3))
    yield md, d
    shutil.rmtree(d, ignore_errors=True)


def outputs(md):
    return [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]


def vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def height(t):
    return 0.01 * math.sin(2 * math.pi * 1.3 * t)


def slave(md, d, name, **instantiate):
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate(**instantiate)
    return fmu


def start(fmu, md, external, stop):
    if external:
        fmu.setInt64([vr(md, "road.generator")], [4])
    fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
    if external:
        fmu.setFloat64([vr(md, "road.heightInput")], [height(0.0)])
    fmu.exitInitializationMode()


@pytest.mark.parametrize("external", [False, True], ids=["default road", "External road set in the callback"])
def test_the_callback_reads_the_1_ms_run_inside_one_step(unpacked, external):
    md, d = unpacked
    outs, height_vr = outputs(md), vr(md, "road.heightInput")
    reference = slave(md, d, "ref")
    start(reference, md, external, 1.0)
    expected = {}
    for k in range(1000):
        if external and k > 0:
            reference.setFloat64([height_vr], [height(k * 0.001)])
        reference.doStep(currentCommunicationPoint=k * 0.001, communicationStepSize=0.001)
        expected[(k + 1) * 0.001] = reference.getFloat64(outs)
    reference.terminate()
    reference.freeInstance()

    seen, holder = [], {}

    def on_update(_env, time, set_requested, get_allowed, finished, _can_return_early, requested, _early_time):
        assert set_requested and get_allowed and finished
        seen.append((time, holder["fmu"].getFloat64(outs)))
        if external:
            holder["fmu"].setFloat64([height_vr], [height(time)])
        requested[0] = False

    fmu = slave(md, d, "iu", intermediateUpdate=on_update, requiredIntermediateVariables=outs + [height_vr])
    holder["fmu"] = fmu
    start(fmu, md, external, 1.0)
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    assert len(seen) == 999
    for time, values in seen:
        assert values == expected[time], f"t = {time}"
    assert fmu.getFloat64(outs) == expected[1.0]
    fmu.terminate()
    fmu.freeInstance()


def test_simulate_fmu_in_event_mode_is_the_plain_run(fmu3):
    plain = simulate_fmu(str(fmu3), stop_time=5.0, output_interval=0.01)
    events = simulate_fmu(str(fmu3), stop_time=5.0, output_interval=0.01, use_event_mode=True)
    # fmpy records again after each event iteration: the last row at each time is the state it continues from.
    assert len(events) > len(plain), "the default road has events, each flagged with eventHandlingNeeded"
    last = {t: i for i, t in enumerate(events["time"])}
    assert sorted(last) == list(plain["time"])
    for name in plain.dtype.names:
        assert np.array_equal(events[name][[last[t] for t in plain["time"]]], plain[name]), name
