"""Independent importers agree with fmpy on one run of the FMU.

Scenario (the same for every importer): default parameters except road.seed = 7 and engine.speed = 1500 rpm,
set before initialisation; start 0, stop 20 s, communication step 10 ms; SIGNALS recorded at t = 0 (after
fmi2ExitInitializationMode) and after every one of the 2000 steps.

Importers:
* fmpy 0.3.32 (`fmpy.simulate_fmu`, the reference): t_k = k * 0.01 (a double product), step size
  t_{k+1} - t_k (so the step passed differs from 0.01 in the last bits at many points), stop time set.
* libcosim through libcosimpy 0.0.6 (`CosimExecution.from_step_size(10 ms)`, one local slave, a last-value
  observer read after every `step()`, a time-series observer for t = 0 and the time points). libcosim keeps
  time as integer nanoseconds: it calls fmi2DoStep(k*10_000_000 / 1e9, ...), the double nearest to k/100,
  which is not k * 0.01 for 263 of the 2000 points (1 ulp, |diff| <= 3.6e-15), with a step size
  t_{k+1} - t_k of its own. It sets the start values in Instantiated *and* again in InitializationMode, calls
  fmi2SetupExperiment without a stop time, reads all Real/Integer/Boolean variables after every step, and
  ignores FMI 2.0 Enumeration variables (road.class, road.generator cannot be set from libcosim).
* The `fmu-runner` crate (Rust, crates.io, a dev-dependency) in `examples/import_fmu.rs`, built
  with the benchmarks' release build in scripts/test (this test only runs `cargo build --release --example
  import_fmu`, a no-op when it is current): a constant communicationStepSize 0.01 with t_k = k * 0.01, and (a separate,
  check) with t accumulated as t += 0.01, drifting up to 3.3e-13 s from k/100 by t = 20 s.

Agreement: per signal, max |x - x_fmpy| <= 1e-12 * max(1, RMS(x_fmpy)) (the issue's bound), the time points agree
within 1e-12 s, and in fact every value is bit-identical: a communication point within 1e-6 * h of the FMU's
internal grid (t0 + n * solver.internalStep) is that grid point, and the run keeps the grid time, so the
importers' different roundings of time (k * 0.01, whole nanoseconds, t += 0.01) reach nothing. The figures are
printed (pytest -s).

An importer that cannot be installed or loaded here is skipped with its error text, not failed.
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from checks import ROOT

SEED = 7
ENGINE_SPEED = 1500.0
STOP = 20.0
STEP = 0.01
STEP_NS = 10_000_000
N_STEPS = 2000
SIGNALS = ["seat.acceleration", "body.heave", "axle.front.acceleration", "tire.rear.load", "vehicle.distance"]
START_VALUES = {"road.seed": SEED, "engine.speed": ENGINE_SPEED}
REL_TOL = 1e-12
TIME_TOL = 1e-12


def _rms(x):
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x * x)))


def _agreement(ref: np.ndarray, other: np.ndarray) -> dict[str, dict]:
    """Per signal: max abs diff, max abs diff / max(1, RMS(ref)), number of values whose bits differ."""
    out = {}
    for j, name in enumerate(SIGNALS):
        a, b = ref[:, j], other[:, j]
        d = float(np.max(np.abs(a - b)))
        scale = max(1.0, _rms(a))
        out[name] = {
            "max_abs": d,
            "max_rel": d / scale,
            "bits_differ": int(np.count_nonzero(a.view(np.uint64) != b.view(np.uint64))),
            "scale": scale,
        }
    return out


def _report(label: str, stats: dict[str, dict], time_diff: float) -> str:
    lines = [f"{label} vs fmpy ({N_STEPS + 1} points, max |t - t_fmpy| = {time_diff:.3g} s):"]
    for name, s in stats.items():
        bits = "bit-identical" if s["bits_differ"] == 0 else f"{s['bits_differ']} values differ in bits"
        lines.append(f"  {name:26s} max|diff| = {s['max_abs']:.3g}  rel = {s['max_rel']:.3g}  ({bits})")
    return "\n".join(lines)


def _check(label: str, t_ref, y_ref, t, y):
    assert y.shape == y_ref.shape, f"{label}: {y.shape} values, fmpy has {y_ref.shape}"
    assert np.all(np.isfinite(y)), f"{label}: non-finite values"
    time_diff = float(np.max(np.abs(np.asarray(t) - t_ref)))
    stats = _agreement(y_ref, y)
    print("\n" + _report(label, stats, time_diff))
    assert time_diff <= TIME_TOL, f"{label}: time points differ from fmpy's by up to {time_diff} s"
    bad = {n: s for n, s in stats.items() if not s["max_rel"] <= REL_TOL}
    assert not bad, f"{label} disagrees with fmpy beyond {REL_TOL} x max(1, RMS):\n" + _report(label, stats, time_diff)
    differ = {n: s for n, s in stats.items() if s["bits_differ"]}
    assert not differ, f"{label} is not bit-identical to fmpy:\n" + _report(label, stats, time_diff)


# --- fmpy (reference) ---------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def fmpy_run(simulate):
    r = simulate(start_values=START_VALUES, output=SIGNALS, stop_time=STOP, output_interval=STEP)
    t = np.asarray(r["time"], dtype=float)
    y = np.column_stack([np.asarray(r[n], dtype=float) for n in SIGNALS])
    return t, y


def test_fmpy_time_points(fmpy_run):
    """fmpy records t = 0 and every communication point t_k = k * 0.01 (its own arithmetic), 2001 rows."""
    t, y = fmpy_run
    assert len(t) == N_STEPS + 1
    assert np.array_equal(t, np.arange(N_STEPS + 1) * STEP)
    assert np.all(np.isfinite(y))


# --- libcosim (libcosimpy) ----------------------------------------------------------------------------------------


def _libcosimpy():
    """The libcosimpy modules, or pytest.skip with the exact reason (not installed, native library unloadable)."""
    try:
        from libcosimpy.CosimEnums import CosimVariableType
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimObserver import CosimObserver
        from libcosimpy.CosimSlave import CosimLocalSlave

        log_output_level(CosimLogLevel.ERROR)  # loads the bundled libcosimc.so
    except (ImportError, OSError, AttributeError) as e:
        pytest.skip(f"libcosimpy unusable here: {type(e).__name__}: {e}")
    return CosimExecution, CosimLocalSlave, CosimObserver, CosimVariableType


@pytest.fixture(scope="module")
def libcosim_run(fmu_path, variables):
    CosimExecution, CosimLocalSlave, CosimObserver, CosimVariableType = _libcosimpy()
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="vehicle")
    idx = ex.add_local_slave(local_slave=slave)
    assert idx >= 0, "libcosim could not add the FMU as a slave"

    # libcosim's own reading of the model description: same value references as fmpy's.
    cosim_vrs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    for name in SIGNALS + list(START_VALUES):
        assert cosim_vrs.get(name) == variables[name].valueReference, f"libcosim: value reference of {name}"

    vr_seed, vr_speed = variables["road.seed"].valueReference, variables["engine.speed"].valueReference
    assert ex.integer_initial_value(idx, vr_seed, SEED)
    assert ex.real_initial_value(idx, vr_speed, ENGINE_SPEED)

    vrs = [variables[n].valueReference for n in SIGNALS]
    last = CosimObserver.create_last_value()
    series = CosimObserver.create_time_series(buffer_size=N_STEPS + 16)
    assert ex.add_observer(last) and ex.add_observer(series)
    for vr in vrs:
        assert series.start_time_series(idx, vr, CosimVariableType.REAL)

    rows = []
    for k in range(N_STEPS):
        assert ex.step(1), f"libcosim step {k} failed: {ex.status()}"
        rows.append(last.last_real_values(idx, vrs))
    end_ns = ex.status().current_time

    # libcosimpy 0.0.6 trims the samples it returns by counting the zero step numbers, so a request from step 0
    # loses its last sample (steps 0..1999 of 0..2000 come back): fetch step 0 onwards and then step 2000 alone.
    cols, times, steps = [], None, None
    for vr in vrs:
        t_ns, step_no, values = series.time_series_real_samples(idx, vr, from_step=0, sample_count=N_STEPS + 1)
        t_end, step_end, value_end = series.time_series_real_samples(idx, vr, from_step=N_STEPS, sample_count=1)
        t_ns, step_no, values = list(t_ns) + list(t_end), list(step_no) + list(step_end), list(values) + list(value_end)
        cols.append(values)
        if times is None:
            times, steps = t_ns, step_no
        assert t_ns == times, "libcosim time series: time points differ between variables"
    series_y = np.array(cols, dtype=float).T
    del ex  # frees the slave (libcosim removes its unpacked copy of the FMU)
    return {"end_ns": end_ns, "times_ns": times, "steps": steps, "series": series_y,
            "last": np.array(rows, dtype=float)}


def test_libcosim_time_points(libcosim_run):
    """libcosim keeps time as integer nanoseconds: 0, 10 ms, ..., 20 s exactly; step numbers 0..2000."""
    r = libcosim_run
    assert r["end_ns"] == N_STEPS * STEP_NS
    assert r["times_ns"] == [k * STEP_NS for k in range(N_STEPS + 1)]
    assert r["steps"] == list(range(N_STEPS + 1))
    # its last-value observer (read after every step) and its time-series observer saw the same values
    assert np.array_equal(r["series"][1:].view(np.uint64), r["last"].view(np.uint64))


def test_libcosim_agrees_with_fmpy(fmpy_run, libcosim_run):
    t_ref, y_ref = fmpy_run
    t = np.array(libcosim_run["times_ns"], dtype=np.int64) / 1e9  # what libcosim passes as currentCommunicationPoint
    _check("libcosim", t_ref, y_ref, t, libcosim_run["series"])


# --- Rust: fmu-runner (examples/import_fmu.rs) --------------------------------------------------------------------


def _rust_importer() -> Path:
    """target/release/examples/import_fmu, built (cargo build --release --example import_fmu) when cargo is there.
    scripts/test builds it already (with the benchmarks), so this is a no-op check there."""
    cargo = shutil.which("cargo")
    exe = ROOT / "target" / "release" / "examples" / "import_fmu"
    if cargo is None:
        if exe.is_file():
            return exe
        pytest.skip("cargo not found and target/release/examples/import_fmu not built")
    r = subprocess.run([cargo, "build", "--release", "--quiet", "--example", "import_fmu"], cwd=ROOT,
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.fail(f"cargo build --release --example import_fmu failed ({r.returncode}):\n{r.stderr[-4000:]}")
    assert exe.is_file(), f"{exe} missing after cargo build"
    return exe


def _run_rust(fmu_path, tmp_path_factory, time_scheme):
    exe = _rust_importer()
    out = tmp_path_factory.mktemp("rust-importer") / f"{time_scheme}.csv"
    args = [str(exe), str(fmu_path), str(out), "--seed", str(SEED), "--engine-speed", repr(ENGINE_SPEED),
            "--stop", repr(STOP), "--step", repr(STEP), "--signals", ",".join(SIGNALS), "--time", time_scheme]
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, f"import_fmu failed ({r.returncode}):\n{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
    with open(out) as f:
        header = f.readline().strip().split(",")
        assert header == ["time"] + SIGNALS, header
        data = np.array([[float(x) for x in line.split(",")] for line in f if line.strip()], dtype=float)
    return data[:, 0], data[:, 1:]


@pytest.fixture(scope="module")
def rust_run(fmu_path, tmp_path_factory):
    """currentCommunicationPoint t_k = k * 0.01 (as fmpy), communicationStepSize 0.01 always (fmpy: t_{k+1} - t_k)."""
    return _run_rust(fmu_path, tmp_path_factory, "product")


@pytest.fixture(scope="module")
def rust_run_accumulated(fmu_path, tmp_path_factory):
    """currentCommunicationPoint accumulated, t += 0.01: 3.3e-13 s ahead of k/100 at 20 s."""
    return _run_rust(fmu_path, tmp_path_factory, "accumulate")


def test_rust_importer_time_points(rust_run, rust_run_accumulated):
    k = np.arange(N_STEPS + 1)
    t, _ = rust_run
    assert np.array_equal(t, k * STEP)
    t, _ = rust_run_accumulated
    assert len(t) == N_STEPS + 1
    assert 0 < np.max(np.abs(t - k / 100)) <= TIME_TOL
    assert math.isclose(t[-1], STOP, abs_tol=TIME_TOL)


def test_rust_importer_agrees_with_fmpy(fmpy_run, rust_run):
    t_ref, y_ref = fmpy_run
    t, y = rust_run
    _check("fmu-runner (Rust, t = k*h)", t_ref, y_ref, t, y)


def test_rust_importer_accumulated_time_agrees_with_fmpy(fmpy_run, rust_run_accumulated):
    t_ref, y_ref = fmpy_run
    t, y = rust_run_accumulated
    _check("fmu-runner (Rust, t += h)", t_ref, y_ref, t, y)
