"""Fixtures and helpers for the FMU tests (fmpy 0.3.32).

* `fmu_path`: runs `./fmu-build` once per session (writes build/VehicleRide.fmu) unless the environment variable
  VEHICLE_RIDE_FMU points at an already built FMU.
* `model_description`, `unzipdir`, `variables` (name → fmpy ScalarVariable).
* `simulate(...)`: fmpy.simulate_fmu in Co-Simulation on the extracted FMU.
* `slave(...)`: a low-level FMU2Slave wrapper (`Slave`) with name-based get/set and a captured logger.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

from checks import ROOT  # noqa: E402  (tests/python/checks.py)
from slave import Slave, instantiate_slave  # noqa: E402  (tests/python/slave.py)


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    env = os.environ.get("VEHICLE_RIDE_FMU")
    if env:
        p = Path(env).resolve()
        if not p.is_file():
            pytest.fail(f"VEHICLE_RIDE_FMU={env} is not a file")
        return p
    build = ROOT / "fmu-build"
    if not build.is_file():
        pytest.fail(f"{build} does not exist (and VEHICLE_RIDE_FMU is not set): cannot build the FMU")
    r = subprocess.run([str(build)], cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        pytest.fail(f"./fmu-build failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    p = ROOT / "build" / "VehicleRide.fmu"
    if not p.is_file():
        pytest.fail(f"./fmu-build succeeded but {p} is missing")
    return p


@pytest.fixture(scope="session")
def model_description(fmu_path):
    import fmpy

    return fmpy.read_model_description(str(fmu_path), validate=False)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    import fmpy

    d = tmp_path_factory.mktemp("fmu")
    fmpy.extract(str(fmu_path), str(d))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def variables(model_description):
    return {v.name: v for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def real_outputs(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


@pytest.fixture(scope="session")
def simulate(unzipdir, model_description):
    """simulate(start_values={}, output=None, stop_time=None, output_interval=None, **kw) → structured array."""
    import fmpy

    def run(start_values=None, output=None, stop_time=None, output_interval=None, **kw):
        return fmpy.simulate_fmu(
            str(unzipdir),
            model_description=model_description,
            fmi_type="CoSimulation",
            start_values=dict(start_values or {}),
            output=output,
            stop_time=stop_time,
            output_interval=output_interval,
            **kw,
        )

    return run


@pytest.fixture
def slave(unzipdir, model_description):
    """slave(start_values=None, name='inst', logging=True, initialize=True) → Slave; all freed after the test."""
    made: list[Slave] = []

    def make(start_values=None, name="inst", logging=True, initialize=True, start_time=0.0):
        s = instantiate_slave(unzipdir, model_description, name=name, logging=logging)
        made.append(s)
        if initialize:
            s.initialize(start_values or {}, start_time=start_time)
        return s

    yield make
    for s in made:
        s.free()
