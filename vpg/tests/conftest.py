"""Fixtures for the virtual proving ground's API tests: the built FMU and a real server (python -m vpg) on
127.0.0.1, started once per session on a free port."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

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
    """Base URL of a server started as ./scripts/vpg starts it (the page bundle is not needed for the API); its
    output goes to a log file (a pipe nobody reads would fill up and stall it)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    log_path = tmp_path_factory.mktemp("vpg") / "server.log"
    log = open(log_path, "w")
    proc = subprocess.Popen([sys.executable, "-m", "vpg", "--port", "0", "--fmu", str(fmu_path)], cwd=ROOT, env=env,
                            stdout=log, stderr=subprocess.STDOUT, text=True)
    url = None
    for _ in range(400):
        text = log_path.read_text()
        if "http://" in text:
            url = text[text.index("http://"):].split()[0].rstrip("/")
            break
        if proc.poll() is not None:
            break
        time.sleep(0.025)
    if url is None:
        proc.kill()
        pytest.fail(f"server did not start:\n{log_path.read_text()}")
    yield url
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
    log.close()
    print(f"\nvpg server log ({log_path}):\n{log_path.read_text()[-3000:]}")
