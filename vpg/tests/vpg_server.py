"""A real server (python -m vpg) on 127.0.0.1 for the API tests, on a free port, with the given options."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


class Server:
    """A running python -m vpg: its URL, process and log file."""

    def __init__(self, url, proc, log_path):
        self.url, self.proc, self.log_path = url, proc, log_path

    def log(self) -> str:
        return self.log_path.read_text()


@contextlib.contextmanager
def run_server(fmu_path, log_dir: Path, *args):
    """A server started as ./scripts/vpg starts it (the page bundle is not needed for the API); its output goes to a
    log file (a pipe nobody reads would fill up and stall it)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    log_dir.mkdir(parents=True, exist_ok=True)
    log_path = log_dir / "server.log"
    log = open(log_path, "w")
    if "--data" not in args:  # never the user's own library
        args = (*args, "--data", str(log_dir / "data"))
    proc = subprocess.Popen([sys.executable, "-m", "vpg", "--port", "0", "--fmu", str(fmu_path), *args], cwd=ROOT,
                            env=env, stdout=log, stderr=subprocess.STDOUT, text=True)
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
        log.close()
        pytest.fail(f"server did not start:\n{log_path.read_text()}")
    try:
        yield Server(url, proc, log_path)
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()
        print(f"\nvpg server log ({log_path}):\n{log_path.read_text()[-3000:]}")
