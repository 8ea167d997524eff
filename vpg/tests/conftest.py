"""Fixtures for the virtual proving ground's API tests: the built FMU and a real server (python -m vpg) on
127.0.0.1, started once per session on a free port."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
import urllib.request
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
def server(fmu_path):
    """Base URL of a server started as ./scripts/vpg starts it (the page bundle is not needed for the API)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-m", "vpg", "--port", "0", "--fmu", str(fmu_path)], cwd=ROOT, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = proc.stdout.readline()
    if "http://" not in line:
        proc.kill()
        pytest.fail(f"server did not start: {line}{proc.stdout.read()}")
    url = line[line.index("http://"):].strip().rstrip("/")
    for _ in range(100):
        try:
            urllib.request.urlopen(url + "/api/health", timeout=1).read()
            break
        except OSError:
            time.sleep(0.05)
    yield url
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()


def get_json(url):
    with urllib.request.urlopen(url, timeout=10) as r:
        return json.loads(r.read())
