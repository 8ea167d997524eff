"""Fixtures for the virtual proving ground's API tests: the built FMU and a real server (python -m vpg) on
127.0.0.1, started once per session on a free port."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from vpg_server import run_server

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    env = os.environ.get("VEHICLE_RIDE_FMU")
    p = Path(env).resolve() if env else ROOT / "build" / "VehicleRide.fmu"
    if not p.is_file():
        r = subprocess.run([str(ROOT / "fmu-build")], cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            pytest.fail(f"./fmu-build failed:\n{r.stderr[-3000:]}")
    return p


@pytest.fixture(scope="session")
def model_description(fmu_path):
    import fmpy

    return fmpy.read_model_description(str(fmu_path), validate=False)


@pytest.fixture(scope="session")
def server(fmu_path, tmp_path_factory):
    """Base URL of the shared server; it takes 8 drives at once, as many as the concurrency tests start."""
    with run_server(fmu_path, tmp_path_factory.mktemp("vpg"), "--max-drives", "8") as s:
        yield s.url
