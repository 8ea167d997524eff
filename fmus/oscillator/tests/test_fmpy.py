"""build/Oscillator.fmu through fmpy (0.3.32) against its closed form: the fmi-cs layer is generic.

The FMU is build/Oscillator.fmu as written by ./fmu-build (OSCILLATOR_FMU overrides); the test builds it when
it is missing. Runs: fmpy's own validation, fmpy.simulate_fmu against the closed form, an FMU state saved and
serialized mid-run that continues bit for bit, and an overdamped parameter set refused with the rule.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="module")
def fmu() -> str:
    env = os.environ.get("OSCILLATOR_FMU")
    path = Path(env) if env else ROOT / "build" / "Oscillator.fmu"
    if not path.is_file():
        subprocess.run([str(ROOT / "fmu-build")], cwd=ROOT, check=True, capture_output=True)
    return str(path)


def closed_form(t, m, k, c, x0, v0, f):
    """x(t) of m x'' + c x' + k x = f (constant), underdamped."""
    sigma = c / (2 * m)
    wd = np.sqrt(k / m - sigma**2)
    a = x0 - f / k
    b = (v0 + sigma * a) / wd
    return f / k + np.exp(-sigma * t) * (a * np.cos(wd * t) + b * np.sin(wd * t))


def test_fmpy_validates_the_fmu(fmu):
    import fmpy.validation

    assert fmpy.validation.validate_fmu(fmu) == []


def test_simulation_is_the_closed_form(fmu):
    import fmpy

    p = {"mass": 0.5, "stiffness": 200.0, "damping": 1.5, "x0": -0.02, "v0": 0.3, "force": 4.0}
    res = fmpy.simulate_fmu(fmu, start_values=p, stop_time=3.0, output_interval=0.01, output=["x", "v", "a"])
    exact = closed_form(res["time"], p["mass"], p["stiffness"], p["damping"], p["x0"], p["v0"], p["force"])
    # fmpy's communication points are k * 0.01 and the FMU steps exactly, so only rounding separates the two:
    # amplitude ~0.03 m, 300 steps of ~1e-17 m each.
    assert np.max(np.abs(res["x"] - exact)) < 1e-13
    newton = (p["force"] - p["damping"] * res["v"] - p["stiffness"] * res["x"]) / p["mass"]
    assert np.array_equal(res["a"], newton)


def test_serialized_state_continues_bit_for_bit(fmu, tmp_path):
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(fmu)
    fmpy.extract(fmu, str(tmp_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=str(tmp_path), modelIdentifier="Oscillator", instanceName="osc")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    t = 0.0
    for _ in range(37):
        s.doStep(t, 0.013)
        t += 0.013
    blob = s.serializeFMUstate(s.getFMUstate())
    def run(t):
        out = []
        for _ in range(50):
            s.doStep(t, 0.02)
            t += 0.02
            out.append(s.getReal([vr["x"], vr["v"]]))
        return out
    first = run(t)
    state = s.deSerializeFMUstate(blob)
    s.setFMUstate(state)
    again = run(t)
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
    assert first == again


def test_overdamped_parameters_are_refused_with_the_rule(fmu):
    import fmpy
    from fmpy.fmi1 import FMICallException

    messages = []

    def logger(component, instance, status, category, message):
        messages.append(message.decode() if isinstance(message, bytes) else str(message))

    with pytest.raises(FMICallException):
        fmpy.simulate_fmu(fmu, start_values={"damping": 25.0}, stop_time=1.0, logger=logger)
    assert any("damping = 25 is invalid" in m and "critical damping" in m for m in messages), messages
