"""The study runner's kept instance: one FMU2Slave per process, thread and FMU, reset between runs. A sequence of
different runs (designs, road classes, generators, seeds, contact off, a run kept as series, a run the FMU refuses
in the middle) gives through the kept instance exactly what it gives through a fresh instance per run: every
summary figure, every series sample and every log message, bit for bit. The FMU's process-wide stores must not
change a result either: the fresh runs come after the kept ones, in the same process, so both read warm stores for
the repeated roads and cold ones for the others."""

from __future__ import annotations

import os
import struct
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import study.runner as runner  # noqa: E402
from study.runner import SERIES, RunSpec, run_one  # noqa: E402

COUNTERS = ("suspension.stopContactCount", "tire.liftOffCount", "tire.front.airborneTime", "tire.rear.airborneTime")


def _stats(key, values, **kw) -> RunSpec:
    return RunSpec.make(key, values, duration=kw.pop("duration", 4.0), settle=1.0, outputs=SERIES[:10],
                        keep_series=False, final=COUNTERS, **kw)


SEQUENCE = (
    _stats("class C, seed 1", {"vehicle.speed": 16.7, "road.seed": 1}),
    _stats("soft design, class E", {"road.class": 5, "vehicle.speed": 25.0, "road.seed": 2,
                                    "suspension.front.stiffness": 26000.0, "suspension.rear.damping": 1200.0,
                                    "tire.pressure": 180000.0}),
    _stats("refused: negative damping", {"suspension.front.damping": -100.0}),
    _stats("linear, Wiener road", {"tire.unilateralContact": False, "suspension.stops": False, "road.generator": 3,
                                   "road.seed": 3, "vehicle.speed": 22.2}),
    _stats("defaults", {}),
    _stats("OpenCRG Belgian block", {"road.generator": 5, "vehicle.speed": 8.0}, duration=3.0),
    RunSpec.make("series, class C seed 1", {"vehicle.speed": 16.7, "road.seed": 1}, duration=2.0, interval=0.01,
                 settle=0.5, outputs=SERIES[:4], keep_series=True),
    _stats("class C, seed 1 again", {"vehicle.speed": 16.7, "road.seed": 1}),
)
REFUSED = 2


def _bits(x) -> bytes:
    """The exact bits of a figure (so that NaN equals NaN and 0.0 differs from -0.0)."""
    return struct.pack("<d", x) if isinstance(x, float) else repr(x).encode()


def _same(a: dict, b: dict) -> list:
    """Every difference between two results of the same spec, named."""
    diffs = [k for k in ("ok", "error", "path", "log") if a.get(k) != b.get(k)]
    if a["summary"].keys() != b["summary"].keys():
        diffs.append("summary keys")
    diffs += [f"summary {k}" for k in a["summary"] if _bits(a["summary"][k]) != _bits(b["summary"].get(k))]
    sa, sb = a["series"] or {}, b["series"] or {}
    if sa.keys() != sb.keys():
        diffs.append("series keys")
    diffs += [f"series {k}" for k in sa if k in sb and sa[k].tobytes() != sb[k].tobytes()]
    return diffs


def test_kept_instance_gives_the_fresh_instances_results_bit_for_bit(fmu_path):
    runner._INSTANCES.clear()
    kept, slaves = [], []
    for spec in SEQUENCE:
        kept.append(run_one(spec, fmu_path))
        (inst,) = runner._INSTANCES.values()
        slaves.append(inst.slave)
    fresh = [run_one(spec, fmu_path, fresh_instance=True) for spec in SEQUENCE]

    for i, (spec, a, b) in enumerate(zip(SEQUENCE, kept, fresh)):
        assert a["ok"] == (i != REFUSED), (spec.key, a["error"])
        assert not (diffs := _same(a, b)), (spec.key, diffs)
    # premises: the runs differ from each other, and both paths ran
    rms = {r["summary"]["rms:seat.acceleration"] for r in kept if r["ok"]}
    assert len(rms) == len(SEQUENCE) - 2, "each run but the repeat has its own seat RMS"
    assert [r["path"] for r in kept if r["ok"]].count("samples") == 1
    assert kept[1]["summary"]["tire.liftOffCount"] > 0, "premise: a rough run with lift-offs"
    assert sum("left the road" in m for _, _, m in kept[1]["log"]) > 10, "premise: the run's own events are logged"
    assert "damping" in kept[REFUSED]["error"], kept[REFUSED]["error"]
    assert _bits(kept[0]["summary"]["rms:seat.acceleration"]) == _bits(kept[-1]["summary"]["rms:seat.acceleration"])

    # one instance until the refused run, freed by it; a new one from there on, kept to the end
    assert slaves[0] is not None and slaves[1] is slaves[0]
    assert slaves[REFUSED] is None
    assert all(s is slaves[REFUSED + 1] for s in slaves[REFUSED + 1:]) and slaves[-1] is not slaves[0]


def _worker_settings():
    """What a worker process runs with: its malloc trim setting and Dask's profiler switch."""
    import dask

    return os.environ.get("MALLOC_TRIM_THRESHOLD_"), dask.config.get("distributed.worker.profile.enabled")


def test_the_runners_own_cluster_keeps_glibcs_heap_and_gives_the_serial_results(fmu_path, monkeypatch):
    """The Executor's LocalCluster starts its workers without Dask's MALLOC_TRIM_THRESHOLD_ (a fixed threshold also
    fixes glibc's mmap threshold, and each run then took its road's half-segments in fresh pages again: 324 page
    faults and 9 % of a run's CPU, measured) and without the profiler; its runs equal the serial ones bit for bit.
    Also when a default cluster started earlier in the process has left the variable in its environment (a nanny
    writes it there), which is given back afterwards."""
    import dask
    import distributed  # noqa: F401  (its defaults join Dask's configuration on import)

    from study.runner import Executor

    assert "MALLOC_TRIM_THRESHOLD_" in dask.config.get("distributed.nanny.pre-spawn-environ"), "premise: Dask sets it"
    specs = [s for s in SEQUENCE if s.key != "refused: negative damping"][:3]
    with Executor(fmu_path, serial=True, progress=False) as ex:
        serial = ex.map(specs)
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")  # as a default LocalCluster's nanny leaves it
    with Executor(fmu_path, workers=1, progress=False) as ex:
        settings = ex.client.run(_worker_settings)
        cluster = ex.map(specs)
    assert list(settings.values()) == [(None, False)], settings
    assert os.environ["MALLOC_TRIM_THRESHOLD_"] == "65536", "this process's own environment is given back"
    for spec, a, b in zip(specs, serial, cluster):
        assert a["ok"] and not (diffs := _same(a, b)), (spec.key, a["error"], diffs)
    assert {r["worker"] for r in cluster} != {serial[0]["worker"]}, "premise: the runs ran in the worker"
