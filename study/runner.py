"""One FMU run, and many of them: serially, on a local Dask cluster, or on an existing one.

A run is a `RunSpec` (start values, duration, output interval, outputs): plain data, so it pickles to any worker and
the same spec gives the same numbers wherever it runs (the FMU is deterministic: same parameters and seed, same
road, same result, bit for bit). `run_one` simulates it with `fmpy.simulate_fmu` (Co-Simulation, the communication
step = the output interval, `solver.internalStep` = 1 ms inside the FMU) and returns a plain dict: the recorded series
(optional), a summary over the part after `settle` seconds, the FMU's log messages, and on failure the error with the
FMU's own message. A failing run never raises out of `run_one`.

A run that keeps no series is one communication step from start to stop: the RMS of each output comes from the FMU's
own `stats.X.rms`, taken at every 1 ms grid point from `comfort.startTime` (= `settle`) on, so it is the RMS of 1 ms
samples without fmpy's loop per sample (`statistics=False` keeps the sampled path).

The FMU: workers receive its path and read the same file (extracted once per worker process, cached by path, size
and modification time). For a cluster whose workers do not share this file system, pass `send_fmu=True`
(`--send-fmu`): the FMU's bytes are scattered to every worker once and extracted there, cached by SHA-256. Workers of
an existing cluster must be able to import this package (`pip install -e .` in their environment).
"""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "build" / "VehicleRide.fmu"

SERIES = (
    "seat.acceleration", "body.heaveAcceleration", "body.pitchAcceleration", "engine.acceleration",
    "axle.front.acceleration", "axle.rear.acceleration", "suspension.front.travel", "suspension.rear.travel",
    "tire.front.load", "tire.rear.load", "comfort.seat.weightedAcceleration",
)
FINAL = ("comfort.seat.aw", "comfort.seat.mtvv", "comfort.seat.vdv", "comfort.seat.crestFactor", "comfort.pitch.aw",
         "comfort.overall")
FLAGS = ("tire.liftOff",)
STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


@dataclass(frozen=True)
class RunSpec:
    """One FMU run. `start_values`: FMU variable name → value (parameters and the `vehicle.speed` input)."""

    key: str
    start_values: tuple = ()  # sorted ((name, value), ...): hashable and order-independent
    duration: float = 60.0
    interval: float = 0.005
    settle: float = 3.0  # s: comfort.startTime and the start of every summary / PSD
    outputs: tuple = SERIES
    keep_series: bool = True
    meta: tuple = ()  # ((name, value), ...) free tags: factor, level, seed, speed …
    final: tuple = ()  # more outputs whose value at the end goes into the summary (counters, airborne times)
    statistics: bool = True  # without series: one fmi2DoStep, RMS from the FMU's stats.X.rms

    @staticmethod
    def make(key, start_values=None, meta=None, **kw) -> "RunSpec":
        return RunSpec(key=key, start_values=tuple(sorted((start_values or {}).items())),
                       meta=tuple((meta or {}).items()), **kw)

    @property
    def values(self) -> dict:
        return dict(self.start_values)

    @property
    def tags(self) -> dict:
        return dict(self.meta)


@dataclass(frozen=True)
class FmuBytes:
    """An FMU sent by value (for workers that cannot read the client's file)."""

    sha256: str
    data: bytes = field(repr=False)

    @staticmethod
    def read(path) -> "FmuBytes":
        data = Path(path).read_bytes()
        return FmuBytes(hashlib.sha256(data).hexdigest(), data)


_CACHE: dict = {}  # per process: FMU identity → (unzipdir, model_description)


def _prepared(fmu):
    """Extract the FMU once per process; return (unzipdir, model_description)."""
    import fmpy

    if isinstance(fmu, FmuBytes):
        ident = ("sha256", fmu.sha256)
        if ident not in _CACHE:
            d = Path(tempfile.mkdtemp(prefix="vehicleride-fmu-"))
            src = d / "VehicleRide.fmu"
            src.write_bytes(fmu.data)
            unzip = d / "x"
            fmpy.extract(str(src), str(unzip))
            _CACHE[ident] = (str(unzip), fmpy.read_model_description(str(src), validate=False))
        return _CACHE[ident]
    p = Path(fmu).resolve()
    st = p.stat()
    ident = ("path", str(p), st.st_size, st.st_mtime_ns)
    if ident not in _CACHE:
        unzip = tempfile.mkdtemp(prefix="vehicleride-fmu-")
        fmpy.extract(str(p), unzip)
        _CACHE[ident] = (unzip, fmpy.read_model_description(str(p), validate=False))
    return _CACHE[ident]


def uses_statistics(spec: RunSpec, names) -> bool:
    """Whether the run is one communication step read through the FMU's run statistics: no series kept, a window
    inside the run, and a `stats.X.rms` in the FMU (`names`) for every output."""
    return (spec.statistics and not spec.keep_series and spec.settle < spec.duration
            and all(f"stats.{n}.rms" in names for n in spec.outputs))


def run_one(spec: RunSpec, fmu=DEFAULT_FMU) -> dict:
    """Simulate one spec. Never raises: failures come back with ok=False, the error and the FMU's messages."""
    import fmpy

    t0 = time.perf_counter()
    log: list = []

    def logger(component, instance, status, category, message):
        dec = lambda b: b.decode(errors="replace") if isinstance(b, bytes) else str(b or "")
        log.append((STATUS[int(status)] if 0 <= int(status) < len(STATUS) else str(status), dec(category), dec(message)))

    # debug_logging=True: this FMU sends warnings (tyre lift-off, ISO 2631 advisories) only with logging on
    out = {"key": spec.key, "ok": False, "error": None, "log": log, "series": None, "summary": {},
           "worker": f"{os.uname().nodename}:{os.getpid()}", "wall": 0.0}
    try:
        unzip, md = _prepared(fmu)
        names = {v.name for v in md.modelVariables}
        one_step = uses_statistics(spec, names)
        series = tuple(f"stats.{n}.rms" for n in spec.outputs) if one_step else tuple(spec.outputs)
        want = [n for n in dict.fromkeys(series + FINAL + FLAGS + tuple(spec.final)) if n in names]
        sv = {"solver.internalStep": 0.001, "comfort.startTime": spec.settle}
        sv.update(spec.values)
        interval = spec.duration if one_step else spec.interval
        out["path"] = "statistics" if one_step else "samples"
        res = fmpy.simulate_fmu(unzip, model_description=md, fmi_type="CoSimulation", start_time=0.0,
                                stop_time=spec.duration, output_interval=interval, start_values=sv,
                                output=want, logger=logger, debug_logging=True, validate=False)
    except Exception as e:  # noqa: BLE001 - reported, not raised
        errors = [m for s, _, m in log if s in ("Error", "Fatal", "Discard")]
        out["error"] = f"{type(e).__name__}: {e}" + (f" | FMU: {' / '.join(errors)}" if errors else "")
        out["wall"] = time.perf_counter() - t0
        return out

    t = np.array(res["time"], dtype=float, order="C")
    after = t >= spec.settle - 1e-9
    summ = {}
    for n in spec.outputs:
        if one_step:
            summ[f"rms:{n}"] = float(res[f"stats.{n}.rms"][-1])
        elif n in res.dtype.names:
            x = np.asarray(res[n], float)[after]
            summ[f"rms:{n}"] = float(np.sqrt(np.mean(x * x))) if len(x) else float("nan")
    for n in FINAL + tuple(spec.final):
        if n in res.dtype.names:
            summ[n] = float(res[n][-1])
    for n in FLAGS:
        if n in res.dtype.names:
            summ[n] = bool(np.any(res[n]))
    out["summary"] = summ
    if spec.keep_series:
        # contiguous, aligned copies: fmpy's record is a packed structured array (a bool field misaligns the floats)
        out["series"] = {"time": t, **{n: np.array(res[n], dtype=float, order="C") for n in spec.outputs
                                       if n in res.dtype.names}}
    out["ok"] = True
    out["wall"] = time.perf_counter() - t0
    return out


def _run_remote(spec, fmu):  # module-level so that it pickles by reference
    return run_one(spec, fmu)


def _run_chunk(specs, fmu):  # several short runs per task: Dask's per-task cost stays small beside them
    return [run_one(s, fmu) for s in specs]


class Executor:
    """Runs specs serially, on a LocalCluster (default: 2 worker processes on 127.0.0.1) or on `scheduler`.

    Use as a context manager; `map(specs)` returns the results in spec order, with a progress bar."""

    def __init__(self, fmu=DEFAULT_FMU, serial=False, scheduler=None, workers=2, send_fmu=False, progress=True):
        self.fmu_path = Path(fmu)
        self.serial, self.scheduler, self.workers = serial, scheduler, workers
        self.send_fmu, self.progress = send_fmu, progress
        self.client = self.cluster = None
        self._fmu_arg = None
        self.timings: list[tuple[str, int, float]] = []  # (desc, runs, wall s of the runs) per map call
        self.startup = 0.0  # s to start (or connect to) the cluster

    @property
    def where(self) -> str:
        if self.serial:
            return "serial (this process)"
        if self.scheduler:
            return f"Dask scheduler {self.scheduler}"
        return f"Dask LocalCluster, {self.workers} worker processes on 127.0.0.1"

    def __enter__(self):
        if not self.fmu_path.is_file():
            raise FileNotFoundError(f"{self.fmu_path} not found: run ./fmu-build first")
        if self.serial:
            self._fmu_arg = self.fmu_path
            return self
        from distributed import Client, LocalCluster

        t0 = time.perf_counter()
        if self.scheduler:
            self.client = Client(self.scheduler)
        else:
            # workers import this package: make it importable there even when it is not installed
            pp = os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
            self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                        host="127.0.0.1", dashboard_address=None, env={"PYTHONPATH": pp})
            self.client = Client(self.cluster)
        if self.send_fmu:
            self._fmu_arg = self.client.scatter(FmuBytes.read(self.fmu_path), broadcast=True)
        else:
            self._fmu_arg = str(self.fmu_path.resolve())
        self.startup = time.perf_counter() - t0
        return self

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()
        self.client = self.cluster = None

    def map(self, specs, desc="FMU runs", on_result=None, progress=None, chunk=1) -> list[dict]:
        """on_result(i, result) is called as each run finishes (in completion order); progress=False hides the bar.
        chunk: runs per Dask task (for runs of a fraction of a second, where the task's own cost would show)."""
        from tqdm import tqdm

        specs = list(specs)
        keys = [s.key for s in specs]
        if len(set(keys)) != len(keys):
            raise ValueError("run keys must be unique")
        bar = tqdm(total=len(specs), desc=desc, unit="run", delay=1.0, file=sys.stderr,
                   disable=not (self.progress if progress is None else progress), leave=False)
        t0 = time.perf_counter()
        try:
            if self.client is None:
                out = []
                for i, s in enumerate(specs):
                    out.append(run_one(s, self._fmu_arg))
                    if on_result is not None:
                        on_result(i, out[-1])
                    bar.update()
                return out
            from distributed import as_completed

            out = [None] * len(specs)
            if chunk > 1:
                groups = [list(range(j, min(j + chunk, len(specs)))) for j in range(0, len(specs), chunk)]
                futs = self.client.map(_run_chunk, [[specs[i] for i in g] for g in groups], fmu=self._fmu_arg,
                                       pure=False, key=[f"runs-{keys[g[0]]}-{os.urandom(4).hex()}" for g in groups])
            else:
                groups = [[i] for i in range(len(specs))]
                futs = self.client.map(_run_remote, specs, fmu=self._fmu_arg, pure=False,
                                       key=[f"run-{k}-{os.urandom(4).hex()}" for k in keys])
            index = {f.key: gi for gi, f in enumerate(futs)}
            for fut in as_completed(futs):
                res = fut.result()
                for i, r in zip(groups[index[fut.key]], res if chunk > 1 else [res]):
                    out[i] = r
                    if on_result is not None:
                        on_result(i, r)
                    bar.update()
                fut.release()
            return out
        finally:
            bar.close()
            self.timings.append((desc, len(specs), time.perf_counter() - t0))
