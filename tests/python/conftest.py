"""Fixtures and helpers for the FMU tests (fmpy 0.3.32).

* `fmu_path`: runs `./fmu-build` once per session (writes build/VehicleRide.fmu) unless the environment variable
  VEHICLE_RIDE_FMU points at an already built FMU.
* `model_description`, `unzipdir`, `variables` (name → fmpy ScalarVariable).
* `simulate(...)`: fmpy.simulate_fmu in Co-Simulation on the extracted FMU.
* `slave(...)`: a low-level FMU2Slave wrapper (`Slave`) with name-based get/set and a captured logger.
* FMI 3.0: `fmu3_path` (build/fmi3/VehicleRide.fmu beside `fmu_path`, VEHICLE_RIDE_FMU3 overrides),
  `oscillator3_path` (build/fmi3/Oscillator.fmu, OSCILLATOR_FMU3 overrides), `model_description3`, `unzipdir3`,
  `float_outputs3` and `slave3(...)`, the FMU3Slave wrapper (`Slave3`). A missing 3.0 FMU fails, never skips.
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
from slave3 import Slave3  # noqa: E402  (tests/python/slave3.py)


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


def _fmi3_package(env: str, fmi2_path: Path) -> Path:
    """The FMI 3.0 FMU ./fmu-build writes to build/fmi3/ beside `fmi2_path` (the environment variable `env`
    overrides); missing, it fails the test."""
    value = os.environ.get(env)
    p = Path(value).resolve() if value else fmi2_path.parent / "fmi3" / fmi2_path.name
    if not p.is_file():
        pytest.fail(f"{p} is missing: ./fmu-build writes it beside {fmi2_path} ({env} overrides)")
    return p


@pytest.fixture(scope="session")
def fmu3_path(fmu_path) -> Path:
    return _fmi3_package("VEHICLE_RIDE_FMU3", fmu_path)


@pytest.fixture(scope="session")
def oscillator_path(fmu_path) -> Path:
    """build/Oscillator.fmu (OSCILLATOR_FMU overrides), written by the same ./fmu-build as `fmu_path`."""
    env = os.environ.get("OSCILLATOR_FMU")
    p = Path(env).resolve() if env else fmu_path.parent / "Oscillator.fmu"
    if not p.is_file():
        pytest.fail(f"{p} is missing: ./fmu-build writes it beside {fmu_path} (OSCILLATOR_FMU overrides)")
    return p


@pytest.fixture(scope="session")
def oscillator3_path(oscillator_path) -> Path:
    return _fmi3_package("OSCILLATOR_FMU3", oscillator_path)


@pytest.fixture(scope="session")
def model_description3(fmu3_path):
    import fmpy

    return fmpy.read_model_description(str(fmu3_path), validate=False)


@pytest.fixture(scope="session")
def unzipdir3(fmu3_path, tmp_path_factory):
    import fmpy

    d = tmp_path_factory.mktemp("fmu3")
    fmpy.extract(str(fmu3_path), str(d))
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def float_outputs3(model_description3):
    return [v.name for v in model_description3.modelVariables if v.causality == "output" and v.type == "Float64"]


@pytest.fixture
def slave3(unzipdir3, model_description3):
    """slave3(name='inst', early_return=False, logging=True) → Slave3 in Instantiated; all freed after the test."""
    made: list[Slave3] = []

    def make(name="inst", early_return=False, logging=True):
        s = Slave3(unzipdir3, model_description3, name=name, early_return=early_return, logging=logging)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()
