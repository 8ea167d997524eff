"""Run statistics through fmpy and the study runner: a run without series is one fmi2DoStep read through the FMU's
`stats.X.rms|min|max`, and its figures equal those of the sampled path at 1 ms (the grid points themselves): the RMS
to rounding, the least and greatest values exactly; the comfort figures, counters and flags bit for bit."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from study.runner import FINAL, SERIES, RunSpec, run_one, uses_statistics  # noqa: E402

STATISTICS = ("seat.acceleration", "body.heaveAcceleration", "body.pitchAcceleration", "engine.acceleration",
              "axle.front.acceleration", "axle.rear.acceleration", "suspension.front.travel",
              "suspension.rear.travel", "tire.front.load", "tire.rear.load", "suspension.front.damperForce",
              "suspension.rear.damperForce", "suspension.front.stopForce", "suspension.rear.stopForce")
COUNTERS = ("suspension.stopContactCount", "tire.liftOffCount", "tire.front.airborneTime", "tire.rear.airborneTime")


def test_every_listed_output_has_its_three_figures(variables):
    missing = [f"stats.{x}.{f}" for x in STATISTICS for f in ("rms", "min", "max") if f"stats.{x}.{f}" not in variables]
    assert not missing, f"the FMU lacks {missing}"
    for x in STATISTICS:
        v = variables[f"stats.{x}.rms"]
        assert (v.causality, v.variability, v.unit) == ("output", "continuous", variables[x].unit), x


def test_one_step_figures_equal_the_1ms_samples(simulate):
    """fmpy, one communication step of 8 s against 1 ms steps of the same run, counted from comfort.startTime."""
    start = {"comfort.startTime": 1.5, "road.class": 5, "vehicle.speed": 22.0}
    names = [f"stats.{x}.{f}" for x in STATISTICS for f in ("rms", "min", "max")]
    whole = simulate(start_values=start, output=names, stop_time=8.0, output_interval=8.0)
    assert len(whole) == 2, "one communication step: the start and the stop"
    sampled = simulate(start_values=start, output=list(STATISTICS), stop_time=8.0, output_interval=0.001)
    after = sampled["time"] >= 1.5 - 1e-9
    n = int(after.sum())
    assert n == 6501
    for x in STATISTICS:
        y = np.asarray(sampled[x], float)[after]
        rms = float(np.sqrt(np.mean(y * y)))
        got = float(whole[f"stats.{x}.rms"][-1])
        assert abs(got - rms) <= (n * 0.5 + 4) * np.finfo(float).eps * max(abs(rms), abs(got)), (x, got, rms)
        assert float(whole[f"stats.{x}.min"][-1]) == float(y.min()), x
        assert float(whole[f"stats.{x}.max"][-1]) == float(y.max()), x


def _spec(statistics: bool, interval: float) -> RunSpec:
    return RunSpec.make("r", {"road.class": 5, "vehicle.speed": 25.0, "road.seed": 3}, duration=6.0,
                        interval=interval, settle=1.0, outputs=SERIES[:10], keep_series=False,
                        final=COUNTERS, statistics=statistics)


def test_runner_reads_the_statistics_and_equals_the_1ms_sampled_path(fmu_path, variables):
    fast, slow = _spec(True, 0.02), _spec(False, 0.001)
    assert uses_statistics(fast, variables) and not uses_statistics(slow, variables)
    a, b = run_one(fast, fmu_path), run_one(slow, fmu_path)
    assert a["ok"] and b["ok"], (a["error"], b["error"])
    assert (a["path"], b["path"]) == ("statistics", "samples")
    sa, sb = a["summary"], b["summary"]
    assert sa.keys() == sb.keys()
    n = 5001
    for k in sa:
        if k.startswith("rms:"):
            tol = (n * 0.5 + 4) * np.finfo(float).eps * abs(sb[k])
            assert abs(sa[k] - sb[k]) <= tol, (k, sa[k], sb[k])
        else:
            assert sa[k] == sb[k], (k, sa[k], sb[k])
    assert sa["suspension.stopContactCount"] > 0 and sa["tire.liftOff"], "premise: a rough run"
    for k in FINAL:
        assert k in sa


def test_runs_that_keep_series_are_sampled(fmu_path, variables):
    spec = RunSpec.make("s", {}, duration=2.0, interval=0.01, settle=0.5, outputs=SERIES[:2], keep_series=True)
    assert not uses_statistics(spec, variables)
    r = run_one(spec, fmu_path)
    assert r["ok"] and r["path"] == "samples" and len(r["series"]["time"]) == 201
