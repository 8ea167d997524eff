"""Memory: the FMU's shared library driven by a small C host (tests/c/lifecycle.c, compiled here with cc) —
not by Python, whose interpreter would drown a leak checker in noise.

* test_memcheck_lifecycle: scripts/memcheck runs a full lifecycle (instantiate, set up, initialize, 1000 steps,
  get/set, get/set/serialize/deserialize/free FMU states, a refused call, reset, second run, free) under valgrind
  memcheck with --errors-for-leak-kinds=definite,indirect: zero invalid accesses, zero leaks.
* test_memcheck_reload: scripts/memcheck --reload loads the library, drives it and unloads it, three times, under
  valgrind: what the library kept past its unload (its process-wide stores, any heap a static owns) would then be
  unreachable, a definite or indirect leak; there must be none. test_host_reload_without_valgrind: the unload
  really happens (no pinning), and each load's outputs equal the first load's bit for bit.
  test_memcheck_unload_system_fmus: the same load/instantiate/free/unload cycles for the workspace's other FMUs
  (Oscillator, RoadProfile, DriveCycle, built beside the vehicle by ./fmu-build).
* test_rss_is_flat: 10 000 instantiate/free cycles and 10 000 get/free FMU-state cycles, RSS from
  /proc/self/statm before and after (after a warm-up of 1 000 cycles). Bound: growth < 1 MiB for each. Why that
  bound: one instance (model with its defaults, logger, variable index) or one FMU state (a clone of the model;
  its serialized form alone has ~750 bytes) is far more than 105 bytes, so leaking any of them, or even a
  ~105-byte part of one, per cycle would add >= 1 MiB over 10 000 cycles, while a leak-free loop is flat once the
  allocator has its free lists (observed: 64 KiB and 0 KiB).
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

import capi

ROOT = Path(__file__).resolve().parents[2]
HOST = ROOT / "tests" / "c" / "lifecycle.c"
CYCLES = 10_000
BOUND = 1 << 20


def report(request, line):
    tr = request.config.pluginmanager.get_plugin("terminalreporter")
    capman = request.config.pluginmanager.get_plugin("capturemanager")
    print(line)
    if tr is not None and capman is not None:
        with capman.global_and_fixture_disabled():
            tr.write_line("")
            tr.write_line(line)


@pytest.fixture(scope="module")
def host(tmp_path_factory, fmu_path, model_description):
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler (cc) on this machine")
    d = tmp_path_factory.mktemp("memhost")
    exe = d / "lifecycle"
    subprocess.run([cc, "-std=c11", "-D_GNU_SOURCE", "-O1", "-g", "-Wall", "-Wextra", "-Werror", "-o", str(exe),
                    str(HOST), "-ldl"], check=True, capture_output=True, text=True)
    so = capi.extract_so(fmu_path, d)
    return exe, so, model_description.guid


def test_host_value_references_match_the_description(variables):
    """lifecycle.c hard-codes a few value references; they must be those of modelDescription.xml."""
    src = HOST.read_text()
    assert variables["vehicle.speed"].valueReference == 60 and "VR_SPEED = 60" in src
    assert variables["suspension.front.damping"].valueReference == 12 and "VR_DAMPING_FRONT = 12" in src
    assert variables["road.seed"].valueReference == 4 and variables["road.seed"].type == "Integer"
    reals = [v.valueReference for v in variables.values() if v.type == "Real"]
    assert all(r in reals for r in range(100, 122))


def test_host_lifecycle_without_valgrind(host):
    exe, so, guid = host
    r = subprocess.run([str(exe), str(so), guid, "lifecycle"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]
    assert "lifecycle: 0 failures" in r.stdout


def test_host_reload_without_valgrind(host):
    exe, so, guid = host
    r = subprocess.run([str(exe), str(so), guid, "reload", "5"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]
    assert "reload: 5 loads, 0 failures, 0 loads with outputs other than the first's" in r.stdout


def test_memcheck_reload(request, fmu_path):
    r = subprocess.run([str(ROOT / "scripts" / "memcheck"), "--reload", str(fmu_path)], capture_output=True,
                       text=True, timeout=600)
    if r.returncode == 77:
        pytest.skip(f"valgrind is not installed and could not be installed: {r.stderr.strip()}")
    assert r.returncode == 0, r.stdout + r.stderr[-6000:]
    assert "reload: 3 loads, 0 failures, 0 loads with outputs other than the first's" in r.stdout
    assert "ERROR SUMMARY: 0 errors" in r.stdout
    assert "definitely lost: 0 bytes" in r.stdout and "indirectly lost: 0 bytes" in r.stdout
    for line in r.stdout.splitlines():
        if "reload:" in line or "definitely lost" in line or "indirectly lost" in line:
            report(request, f"test_memory: {line}")


@pytest.mark.parametrize("name", ["Oscillator", "RoadProfile", "DriveCycle"])
def test_memcheck_unload_system_fmus(request, fmu_path, name):
    fmu = ROOT / "build" / f"{name}.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} does not exist: ./fmu-build builds it beside {fmu_path.name}")
    r = subprocess.run([str(ROOT / "scripts" / "memcheck"), "--unload", str(fmu)], capture_output=True, text=True,
                       timeout=600)
    if r.returncode == 77:
        pytest.skip(f"valgrind is not installed and could not be installed: {r.stderr.strip()}")
    assert r.returncode == 0, r.stdout + r.stderr[-6000:]
    assert "unload: 3 loads, 0 failures" in r.stdout
    assert "ERROR SUMMARY: 0 errors" in r.stdout
    # valgrind prints no loss lines when every block was freed
    assert ("definitely lost: 0 bytes" in r.stdout and "indirectly lost: 0 bytes" in r.stdout
            or "All heap blocks were freed" in r.stdout), r.stdout
    report(request, f"test_memory: {name}: " + " / ".join(
        line.removeprefix("memcheck: ") for line in r.stdout.splitlines() if "unload:" in line or "lost:" in line
        or "All heap" in line))


def test_memcheck_lifecycle(request, fmu_path):
    r = subprocess.run([str(ROOT / "scripts" / "memcheck"), str(fmu_path)], capture_output=True, text=True,
                       timeout=600)
    if r.returncode == 77:
        pytest.skip(f"valgrind is not installed and could not be installed: {r.stderr.strip()}")
    assert r.returncode == 0, r.stdout + r.stderr[-6000:]
    assert "ERROR SUMMARY: 0 errors" in r.stdout
    assert "definitely lost: 0 bytes" in r.stdout and "indirectly lost: 0 bytes" in r.stdout
    for line in r.stdout.splitlines():
        if "lifecycle:" in line or "ERROR SUMMARY" in line or "definitely lost" in line:
            report(request, f"test_memory: {line}")


def test_rss_is_flat(request, host):
    exe, so, guid = host
    r = subprocess.run([str(exe), str(so), guid, "rss", str(CYCLES)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    m = json.loads(r.stdout.strip().splitlines()[-1])
    inst = m["instance_rss_after"] - m["instance_rss_before"]
    state = m["state_rss_after"] - m["state_rss_before"]
    report(request, f"test_memory: {CYCLES} instantiate/free cycles: RSS {m['instance_rss_before'] / 1024:.0f} -> "
                    f"{m['instance_rss_after'] / 1024:.0f} KiB (+{inst / 1024:.0f} KiB); {CYCLES} get/free "
                    f"FMU-state cycles: RSS {m['state_rss_before'] / 1024:.0f} -> {m['state_rss_after'] / 1024:.0f} "
                    f"KiB (+{state / 1024:.0f} KiB); bound {BOUND // 1024} KiB each")
    assert m["failures"] == 0
    assert inst < BOUND, m
    assert state < BOUND, m
