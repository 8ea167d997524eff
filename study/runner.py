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

The instance: each process (and each thread in it) keeps, per FMU, one loaded library and one `FMU2Slave`, reset
with `fmi2Reset` between runs and reused, so that the FMU's process-wide stores (road segments, discretisations)
serve every run after the first; a run that raised or logged an Error or Fatal frees its instance, and the next run
instantiates a new one. `fmi2Reset` gives the model its defaults back, so a reused instance gives the numbers of a
fresh one, bit for bit (`run_one(..., fresh_instance=True)` runs one fresh instance, as before).

The FMU: workers receive its path and read the same file (extracted once per worker process, cached by path, size
and modification time). For a cluster whose workers do not share this file system, pass `send_fmu=True`
(`--send-fmu`): the FMU's bytes are scattered to every worker once and extracted there, cached by SHA-256. Workers of
an existing cluster must be able to import this package (`pip install -e .` in their environment).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import sys
import tempfile
import threading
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
    """Extract the FMU once per process; return (identity, unzipdir, model_description)."""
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
        return (ident, *_CACHE[ident])
    p = Path(fmu).resolve()
    st = p.stat()
    ident = ("path", str(p), st.st_size, st.st_mtime_ns)
    if ident not in _CACHE:
        unzip = tempfile.mkdtemp(prefix="vehicleride-fmu-")
        fmpy.extract(str(p), unzip)
        _CACHE[ident] = (unzip, fmpy.read_model_description(str(p), validate=False))
    return (ident, *_CACHE[ident])


def _log_entry(status, category, message) -> tuple:
    dec = lambda b: b.decode(errors="replace") if isinstance(b, bytes) else str(b or "")
    return (STATUS[int(status)] if 0 <= int(status) < len(STATUS) else str(status), dec(category), dec(message))


# fmpy formats the FMU's variadic messages in a native proxy that holds ONE Python logger per process, replaced by
# every instantiation that brings a logger: so every instance here logs through the one dispatcher below, made
# once and never freed, which writes to the list of the run under way on the calling thread.
_RUN_LOG = threading.local()
_DISPATCHER = None


def _dispatch(component_environment, instance_name, status, category, message):
    log = getattr(_RUN_LOG, "log", None)
    if log is not None:
        log.append(_log_entry(status, category, message))


def _callbacks():
    """FMI callbacks whose logger is fmpy's formatting proxy in front of `_dispatch`; making them also points the
    proxy back at `_dispatch` (other fmpy users in this process may have pointed it elsewhere since)."""
    global _DISPATCHER
    from ctypes import byref

    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                           fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    if _DISPATCHER is None:
        _DISPATCHER = fmi2CallbackLoggerTYPE(_dispatch)
    cb = fmi2CallbackFunctions()
    cb.logger = _DISPATCHER
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    return cb


def _instantiate(unzip, md):
    """A Co-Simulation instance with logging on (this FMU sends warnings only then), logging through `_dispatch`.
    What fmi2Instantiate logs stays out of the run's log (so that a run's log does not depend on whether its
    instance was new), unless it fails: then it is the error."""
    from fmpy.fmi2 import FMU2Slave

    run_log, _RUN_LOG.log = getattr(_RUN_LOG, "log", None), []
    try:
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier)
        slave.instantiate(callbacks=_callbacks(), loggingOn=True)  # the slave keeps the callbacks alive
    except Exception as e:
        said = " / ".join(m for _, _, m in _RUN_LOG.log)
        raise RuntimeError(f"fmi2Instantiate failed: {e}" + (f" | FMU: {said}" if said else "")) from e
    finally:
        _RUN_LOG.log = run_log
    return slave


def _free(slave):
    try:
        slave.freeInstance()
    except Exception:  # noqa: BLE001 - an instance past Fatal may refuse even this; it is dropped anyway
        pass


class _Instance:
    """One FMU2Slave kept for run after run, reset between runs, and made anew after a failed run."""

    def __init__(self, unzip, md):
        self.unzip, self.md = unzip, md
        self.slave = None
        self.ready = False  # reset since its last run (a run cut short by an interrupt leaves it not ready)
        self.pin = None  # a second handle on the library: freeing a failed instance must not unload the stores

    def acquire(self):
        """The instance, in the Instantiated state."""
        if self.slave is not None and not self.ready:
            self.release(failed=True)
        if self.slave is None:
            self.slave = _instantiate(self.unzip, self.md)
            if self.pin is None:
                self.pin = ctypes.CDLL(self.slave.dll._name)
        else:
            _callbacks()
        self.ready = False
        return self.slave

    def release(self, failed: bool):
        """After a run: reset for the next one, or free the instance after a failure (the next run makes a new one)."""
        if self.slave is None:
            return
        if not failed:
            try:
                self.slave.reset()
                self.ready = True
                return
            except Exception:  # noqa: BLE001 - a reset that fails: start afresh
                pass
        _free(self.slave)
        self.slave = None


_INSTANCES: dict = {}  # (thread id, FMU identity) → _Instance, for this process


def _clear_instances_in_child():  # a forked child must not drive its parent's instances
    _INSTANCES.clear()


os.register_at_fork(after_in_child=_clear_instances_in_child)


def _instance(ident, unzip, md) -> _Instance:
    key = (threading.get_ident(), ident)
    if key not in _INSTANCES:
        _INSTANCES[key] = _Instance(unzip, md)
    return _INSTANCES[key]


def uses_statistics(spec: RunSpec, names) -> bool:
    """Whether the run is one communication step read through the FMU's run statistics: no series kept, a window
    inside the run, and a `stats.X.rms` in the FMU (`names`) for every output."""
    return (spec.statistics and not spec.keep_series and spec.settle < spec.duration
            and all(f"stats.{n}.rms" in names for n in spec.outputs))


def run_one(spec: RunSpec, fmu=DEFAULT_FMU, fresh_instance=False) -> dict:
    """Simulate one spec. Never raises: failures come back with ok=False, the error and the FMU's messages.
    fresh_instance: instantiate and free an instance for this run alone instead of reusing this thread's."""
    import fmpy

    t0, c0 = time.perf_counter(), time.thread_time()
    log: list = []
    out = {"key": spec.key, "ok": False, "error": None, "log": log, "series": None, "summary": {},
           "worker": f"{os.uname().nodename}:{os.getpid()}", "wall": 0.0, "cpu": 0.0}
    kept = instance = None
    _RUN_LOG.log = log
    try:
        ident, unzip, md = _prepared(fmu)
        names = {v.name for v in md.modelVariables}
        one_step = uses_statistics(spec, names)
        series = tuple(f"stats.{n}.rms" for n in spec.outputs) if one_step else tuple(spec.outputs)
        want = [n for n in dict.fromkeys(series + FINAL + FLAGS + tuple(spec.final)) if n in names]
        sv = {"solver.internalStep": 0.001, "comfort.startTime": spec.settle}
        sv.update(spec.values)
        interval = spec.duration if one_step else spec.interval
        out["path"] = "statistics" if one_step else "samples"
        kept = None if fresh_instance else _instance(ident, unzip, md)
        instance = kept.acquire() if kept is not None else _instantiate(unzip, md)
        res = fmpy.simulate_fmu(unzip, model_description=md, fmi_type="CoSimulation", start_time=0.0,
                                stop_time=spec.duration, output_interval=interval, start_values=sv,
                                output=want, validate=False, fmu_instance=instance)
    except Exception as e:  # noqa: BLE001 - reported, not raised
        errors = [m for s, _, m in log if s in ("Error", "Fatal", "Discard")]
        out["error"] = f"{type(e).__name__}: {e}" + (f" | FMU: {' / '.join(errors)}" if errors else "")
        return out
    finally:
        _RUN_LOG.log = None
        failed = out["error"] is not None or any(s in ("Error", "Fatal") for s, _, _ in log)
        if kept is not None:
            kept.release(failed)
        elif instance is not None:
            _free(instance)
        out["wall"], out["cpu"] = time.perf_counter() - t0, time.thread_time() - c0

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
    out["wall"], out["cpu"] = time.perf_counter() - t0, time.thread_time() - c0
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
    def threads(self) -> int:
        """Runs at once: the worker threads the cluster has now (workers of an existing one may come and go)."""
        return 1 if self.client is None else max(1, sum(self.client.nthreads().values()))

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
        import dask
        from distributed import Client, LocalCluster

        t0 = time.perf_counter()
        if self.scheduler:
            self.client = Client(self.scheduler)
        else:
            # workers import this package: make it importable there even when it is not installed
            pp = os.pathsep.join([str(ROOT)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])
            # no dashboard, so no use for Dask's statistical profiler, which samples every task thread 100 times a
            # second: about 1 ms of a worker's CPU per 12 ms run (the nannies hand the setting to their workers)
            # Dask's nannies start workers with MALLOC_TRIM_THRESHOLD_=65536, which also fixes glibc's mmap threshold:
            # each run then took its road's 256 KiB half-segments in fresh pages (324 page faults, 9 % of its CPU,
            # measured), so the workers keep glibc's own adaptive thresholds instead
            # (a nanny also writes its variables into this process's environment, which every later spawn inherits,
            # so the variable is kept out of that too while these workers start)
            environ = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ", {}).items()
                       if k != "MALLOC_TRIM_THRESHOLD_"}
            inherited = os.environ.pop("MALLOC_TRIM_THRESHOLD_", None)
            try:
                with dask.config.set({"distributed.worker.profile.enabled": False,
                                      "distributed.nanny.pre-spawn-environ": environ}):
                    self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                                host="127.0.0.1", dashboard_address=None, env={"PYTHONPATH": pp})
            finally:
                if inherited is not None:
                    os.environ["MALLOC_TRIM_THRESHOLD_"] = inherited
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
