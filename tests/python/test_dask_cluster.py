"""A real distributed cluster started with Dask's own command line (`dask scheduler`, two `dask worker` processes on
127.0.0.1): a small optimisation through `python -m study optimize --scheduler tcp://…` records the serial history
bit for bit, and one with a worker killed while it holds tasks loses no evaluation and records none twice: those tasks
are computed again on the other worker.

Bounded: every wait has a deadline, and every process started here is ended (its process group) when the test ends."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from contextlib import contextmanager
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

BIN = Path(sys.executable).parent
SMALL = ["--var", "suspension.front.damping=1500:6000", "--var", "tire.pressure=180000:320000", "--speeds", "60",
         "--no-constraints", "--seeds", "1", "--fresh-seeds", "2", "--duration", "20", "--pop", "6",
         "--max-pareto", "3", "--no-progress"]
GENERATIONS = 5  # 30 designs
DEADLINE = 240.0  # s for any one optimisation on a busy 2-core machine


def _env():
    pp = os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
    return dict(os.environ, PYTHONPATH=pp)


# How docs/studies-performance.md has workers started: without the nanny's MALLOC_TRIM_THRESHOLD_ (None unsets it).
WORKER_ENV = {"DASK_DISTRIBUTED__NANNY__PRE_SPAWN_ENVIRON": "{'MALLOC_TRIM_THRESHOLD_': None}"}


def _start(args, log: Path, extra_env=None):
    env = dict(_env(), **(extra_env or {}))
    return subprocess.Popen(args, stdout=log.open("w"), stderr=subprocess.STDOUT, env=env, cwd=ROOT,
                            start_new_session=True)


def _end(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


def _until(what, ready, timeout=60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if ready():
            return
        time.sleep(0.1)
    pytest.fail(f"{what} not within {timeout:g} s")


@contextmanager
def cluster(tmp: Path, workers=2):
    """`dask scheduler` and `workers` × `dask worker` (one process, one thread each); yields (address, workers)."""
    procs = []
    try:
        sched_file = tmp / "scheduler.json"
        procs.append(_start([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0",
                             "--no-dashboard", "--scheduler-file", str(sched_file)], tmp / "scheduler.log"))
        _until("the scheduler's file", sched_file.is_file)
        _until("the scheduler's address", lambda: "address" in json.loads(sched_file.read_text() or "{}"))
        address = json.loads(sched_file.read_text())["address"]
        ws = []
        for i in range(workers):
            ws.append(_start([str(BIN / "dask"), "worker", address, "--nworkers", "1", "--nthreads", "1",
                              "--no-dashboard", "--name", f"w{i}", "--host", "127.0.0.1"], tmp / f"worker{i}.log",
                             WORKER_ENV))
        procs += ws
        from distributed import Client

        with Client(address, timeout=30) as c:
            c.wait_for_workers(workers, timeout=60)
        yield address, ws
    finally:
        for p in reversed(procs):
            _end(p)


def _optimize(out: Path, fmu: Path, extra, generations: int):
    args = [sys.executable, "-m", "study", "optimize", "--out", str(out), "--fmu", str(fmu),
            "--generations", str(generations), *SMALL, *extra]
    return subprocess.Popen(args, stdout=(out.parent / f"{out.name}.log").open("w"), stderr=subprocess.STDOUT,
                            env=_env(), cwd=ROOT, start_new_session=True)


def _finish(proc, what):
    try:
        rc = proc.wait(DEADLINE)
    except subprocess.TimeoutExpired:
        _end(proc)
        pytest.fail(f"{what}: not done within {DEADLINE:g} s")
    assert rc == 0, f"{what}: exit {rc}"


def _history(out: Path):
    lines = (out / "history" / "evaluations.jsonl").read_text().splitlines()
    recs = [json.loads(x) for x in lines]
    return sorted(json.dumps({k: v for k, v in r.items() if k not in ("wall", "id")}, sort_keys=True) for r in recs)


def _designs(out: Path):
    lines = (out / "history" / "evaluations.jsonl").read_text().splitlines()
    return [json.dumps(json.loads(x)["x"]) for x in lines]


@pytest.fixture(scope="module")
def serial_history(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial") / "opt"
    _finish(_optimize(out, fmu_path, ["--serial"], GENERATIONS), "serial optimisation")
    history = _history(out)
    assert len(history) >= 6, "premise: the serial run recorded at least its first generation"  # else equal empties pass
    return history


def test_dask_command_line_cluster_gives_the_serial_history(fmu_path, tmp_path, serial_history):
    from distributed import Client

    with cluster(tmp_path) as (address, _):
        assert address.startswith("tcp://127.0.0.1:")
        with Client(address, timeout=30) as c:  # the documented way to start workers keeps glibc's adaptive heap
            # a lambda travels by value: the command-line workers cannot import this module
            trim = c.run(lambda: __import__("os").environ.get("MALLOC_TRIM_THRESHOLD_"))
            assert list(trim.values()) == [None, None], trim
        out = tmp_path / "dist"
        _finish(_optimize(out, fmu_path, ["--scheduler", address], GENERATIONS), "optimisation on the cluster")
    assert _history(out) == serial_history


def _kill_holding_a_task(client, worker, name: str, deadline: float):
    """SIGKILLs `worker` (the `dask worker` process group named `name`) at a moment the scheduler has tasks
    processing on it; returns their keys. The group is stopped (SIGSTOP) before the scheduler is asked, so no task
    can finish between the question and the kill; when it holds none, it is continued and asked again."""
    addresses = [a for a, w in client.scheduler_info()["workers"].items() if str(w.get("name")) == name]
    assert len(addresses) == 1, f"worker {name} not among {client.scheduler_info()['workers']}"
    address = addresses[0]
    end = time.monotonic() + deadline
    while time.monotonic() < end:
        os.killpg(worker.pid, signal.SIGSTOP)
        time.sleep(0.3)  # messages sent before the stop reach the scheduler
        held = list(client.processing([address]).get(address, ()))
        if held:
            os.killpg(worker.pid, signal.SIGKILL)
            worker.wait(10)
            return address, held
        os.killpg(worker.pid, signal.SIGCONT)
        time.sleep(0.1)
    pytest.fail(f"worker {name} held no task within {deadline:g} s")


def test_a_worker_killed_mid_run_loses_no_evaluation(fmu_path, tmp_path, serial_history):
    from distributed import Client

    with cluster(tmp_path) as (address, workers):
        out = tmp_path / "killed"
        proc = _optimize(out, fmu_path, ["--scheduler", address], GENERATIONS)
        ev = out / "history" / "evaluations.jsonl"
        _until("the first recorded design", lambda: ev.is_file() and ev.read_text().count("\n") >= 1, DEADLINE)
        with Client(address, timeout=30) as c:
            survivor = [a for a, w in c.scheduler_info()["workers"].items() if str(w.get("name")) == "w1"]
            killed, held = _kill_holding_a_task(c, workers[0], "w0", 60.0)
            assert proc.poll() is None and ev.read_text().count("\n") < 6 * GENERATIONS, "premise: killed mid-run"
            _finish(proc, "optimisation after a worker was killed")
            # the tasks the killed worker held were computed again on the other one (its own story of each key)
            story = c.story(*held, on_error="ignore")
        redone = {e[1] for e in story if e[0] in survivor and "memory" in e[2:4]}
        assert held and survivor and set(held) <= redone, f"held by {killed}: {held}; computed on {survivor}: {redone}"
    designs = _designs(out)
    assert len(designs) == len(set(designs)), "a design recorded twice"
    assert _history(out) == serial_history
