"""One drive: one FMU instance, in a worker thread, through fmpy.simulate_fmu, streamed in chunks as it runs.

The numbers are fmpy's own: the run is `fmpy.simulate_fmu` on the extracted FMU with the given start values,
stop time and output interval; `step_finished` only hands the rows recorded so far to the server (and stops the
loop when asked), so a drive equals a direct fmpy run with the same arguments bit for bit.

Nothing is kept: `step_finished` empties fmpy's recorder once its rows are handed over, and a drive may have at most
QUEUE_CHUNKS chunks handed over but not yet sent (the server gives one back per chunk written to the socket). A
client that stops reading therefore pauses its drive; one that reads nothing for `stall_seconds` ends it.
"""

from __future__ import annotations

import ctypes as C
import threading
import time
from typing import Callable

import numpy as np
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.simulation import simulate_fmu

from .model import SCENE_PARAMETERS, Model
from .roads import FILE_FIELD, RoadCatalog, RoadRefused

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
FLUSH_SECONDS = 0.05  # a chunk at least this often, so the page sees the drive move at once
FLUSH_ROWS = 2000  # and at most this many rows per chunk
MAX_STOP_TIME = 3600.0
QUEUE_CHUNKS = 4  # chunks handed to the server but not yet written to the socket, per drive
STALL_SECONDS = 30.0  # a client that takes no chunk for this long has its drive ended


class Stalled(Exception):
    """The client stopped reading: its drive is ended rather than kept waiting for ever."""


class BadRequest(Exception):
    """A drive request the server refuses before the FMU sees it (unknown name, not a number)."""

    def __init__(self, field: str | None, message: str):
        super().__init__(message)
        self.field = field
        self.message = message


def coerce_start_values(model: Model, raw: dict, roads: RoadCatalog | None = None) -> dict:
    """JSON values → the Python types fmpy sets, by the variable's type; the FMU judges the values themselves.
    The road file is taken only as a name from the server's road list, which the server resolves itself."""
    if not isinstance(raw, dict):
        raise BadRequest(None, f"startValues must be an object of names and values, got {type(raw).__name__}.")
    vs = model.variables
    out = {}
    for name, value in raw.items():
        v = vs.get(name)
        if v is None or v.causality not in ("parameter", "input") or v.variability == "constant":
            raise BadRequest(name, f"{name} is not a parameter or input of {model.md.modelName}.")
        if name == FILE_FIELD and v.type == "String" and roads is not None:
            try:
                roads.resolve(value)
                out[name] = value  # the name, kept as the client sent it; Drive resolves it again when it starts
            except RoadRefused as e:
                raise BadRequest(name, str(e)) from None
            continue
        if v.type == "String":  # file names among them: never a client's to choose
            raise BadRequest(name, f"{name} is a text parameter the form does not offer: the server does not set "
                                   "it from a request.")
        if isinstance(value, bool) or value is None or not isinstance(value, (int, float, str)):
            if v.type == "Boolean" and isinstance(value, bool):
                out[name] = value
                continue
            raise BadRequest(name, f"{name}: a number is needed, got {value!r}.")
        try:
            x = float(value)
        except ValueError:
            raise BadRequest(name, f"{name}: a number is needed, got {value!r}.") from None
        if v.type == "Real":
            out[name] = x  # NaN and infinities are the FMU's to refuse
        elif v.type in ("Integer", "Enumeration"):
            if not x.is_integer():
                raise BadRequest(name, f"{name} is an integer, got {value!r}.")
            out[name] = int(x)
        elif v.type == "Boolean":
            out[name] = bool(x)
        else:
            raise BadRequest(name, f"{name} has type {v.type}, which the form does not set.")
    return out


def check_experiment(stop_time, output_interval) -> tuple[float, float]:
    try:
        t, h = float(stop_time), float(output_interval)
    except (TypeError, ValueError):
        raise BadRequest("stopTime", "Drive time and output interval must be numbers.") from None
    if not (0 < t <= MAX_STOP_TIME):
        raise BadRequest("stopTime", f"Drive time {t:g} s: must be more than 0 and at most {MAX_STOP_TIME:g} s.")
    if not (0.001 <= h <= 0.1) or h > t:
        raise BadRequest("outputInterval", f"Output interval {h:g} s: must be between 0.001 and 0.1 s "
                                           "and at most the drive time.")
    return t, h


def _libc_malloc_trim():
    try:
        return C.CDLL(None).malloc_trim  # glibc's; absent elsewhere (musl, macOS), where there is nothing to do
    except (OSError, AttributeError):
        return None


MALLOC_TRIM = _libc_malloc_trim()


def release_memory():
    """Give freed heap back to the system. Each drive's thread allocates in its own glibc arena; once the thread
    has ended, the rows it freed stay mapped in that arena (the process never shrank) until trimmed."""
    if MALLOC_TRIM is not None:
        MALLOC_TRIM(0)


def field_of(message: str, names) -> str | None:
    """The variable a logged sentence names: the longest of `names` that occurs in it."""
    hits = [n for n in names if n in message]
    return max(hits, key=len) if hits else None


# The FMU logs as logger(env, name, status, category, "%s", message) (src/fmi2/boundary.rs); on x86_64 the first
# vararg arrives as a 6th pointer argument, so a fixed 6-argument callback reads it (as tests/python/capi.py does).
# fmpy's own C proxy (fmpy.logging.addLoggerProxy) keeps ONE logger for the whole process: with drives in several
# threads, messages went to the wrong drive and a finished drive's freed callback was called (a segfault).
LOGGER6 = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, C.c_char_p)


def instantiate(model: Model, name: str, log: Callable[[int, bytes, bytes], None]):
    """An FMU2Slave with its own logger; returns (fmu, keep), `keep` to be held as long as the instance lives."""

    def logger(env, instance, status, category, fmt, arg):
        log(status, category, arg if fmt == b"%s" else fmt)

    c_logger = LOGGER6(logger)
    cb = fmi2CallbackFunctions()
    cb.logger = C.cast(c_logger, fmi2CallbackLoggerTYPE)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    fmu = FMU2Slave(guid=model.md.guid, unzipDirectory=str(model.unzipdir),
                    modelIdentifier=model.md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate(callbacks=cb, loggingOn=True)
    return fmu, (c_logger, cb)


OPENCRG_CODE = 5  # road.generatorCode of the OpenCRG road


def check_road_file(model: Model, path: str) -> str | None:
    """None if the FMU initialises with the CRG file at `path` as its road, else the FMU's own sentence."""
    vs = model.variables
    messages: list[str] = []
    fmu = None
    try:
        fmu, keep = instantiate(model, "road-check", lambda status, category, msg: messages.append(
            (msg or b"").decode(errors="replace")) if status >= 3 else None)
        fmu.setupExperiment(startTime=0.0)
        fmu.setInteger([vs["road.generatorCode"].valueReference], [OPENCRG_CODE])
        fmu.setString([vs[FILE_FIELD].valueReference], [path])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return None
    except FMICallException as e:
        found = messages[-1] if messages else f"{e.function} returned {STATUS[e.status] if e.status < 6 else e.status}"
        return f"The uploaded file is not a road the model can read: {found.replace(path, 'the upload')}"
    finally:
        if fmu is not None:
            try:
                fmu.freeInstance()
            except Exception:
                pass


class Drive:
    """A drive in a worker thread. `on_start(columns, meta)`, `on_chunk(rows)` and `on_end(summary)` are called
    from the worker thread (the server forwards them to its event loop)."""

    def __init__(self, model: Model, start_values: dict, stop_time: float, output_interval: float,
                 on_start: Callable, on_chunk: Callable, on_end: Callable, stall_seconds: float = STALL_SECONDS,
                 roads: RoadCatalog | None = None):
        self.model = model
        self.roads = roads
        self._paths: dict[str, str] = {}  # resolved road path → the name the client knows it by
        self.start_values = start_values
        self.stop_time = stop_time
        self.output_interval = output_interval
        self.on_start, self.on_chunk, self.on_end = on_start, on_chunk, on_end
        self.messages: list[dict] = []
        self._stop = threading.Event()
        self._window = threading.Semaphore(QUEUE_CHUNKS)  # one taken per chunk handed over, given back when sent
        self.stall_seconds = stall_seconds
        self.paused = False  # waiting for the client to take a chunk
        self.thread = threading.Thread(target=self._run, name="vpg-drive", daemon=True)

    def start(self):
        self.thread.start()
        return self

    def stop(self):
        self._stop.set()

    def chunk_sent(self):
        """The server wrote one of this drive's chunks to its socket: room for the next."""
        self._window.release()

    def _wait_for_room(self, t: float):
        """Block the simulation until the client has taken a chunk; end the drive if it takes none for too long."""
        if self._window.acquire(blocking=False):
            return
        self.paused = True
        waited = time.perf_counter()
        try:
            while not self._window.acquire(timeout=0.05):
                if self._stop.is_set():
                    return  # the last chunk of a stopped drive goes without waiting (one chunk at most)
                if time.perf_counter() - waited > self.stall_seconds:
                    raise Stalled(f"The page took no rows for {self.stall_seconds:g} s, so the drive was ended at "
                                  f"{t:g} s of simulated time (the server keeps no rows it has not sent).")
        finally:
            self.paused = False

    def _fmu_start_values(self) -> dict:
        """The start values as the FMU gets them: a road name from the list becomes the path the server found."""
        sv = dict(self.start_values)
        if FILE_FIELD in sv:
            if self.roads is None:
                raise RoadRefused(f"{FILE_FIELD}: this server has no road list.")
            path = self.roads.resolve(sv[FILE_FIELD])
            self._paths[path] = sv[FILE_FIELD]
            sv[FILE_FIELD] = path
        return sv

    def _log(self, status, category, message):
        message = (message or b"").decode(errors="replace")
        for path, name in self._paths.items():  # the page knows the road by its name, never by a server path
            message = message.replace(path, name)
        self.messages.append({"status": STATUS[status] if 0 <= status < len(STATUS) else str(status),
                              "category": (category or b"").decode(errors="replace"),
                              "message": message})

    def _run(self):
        t0 = time.perf_counter()
        sent = 0
        last_flush = 0.0
        started = False
        fmu = None
        status = "completed"

        def flush(recorder):
            nonlocal sent, last_flush
            rows = recorder.rows
            if rows:
                self._wait_for_room(rows[-1][0])
                self.on_chunk(np.array(rows, dtype=np.float64))
                sent += len(rows)
                rows.clear()  # fmpy's recorder would otherwise keep every row of the drive
            last_flush = time.perf_counter()

        recorder_ref = {}  # fmpy's recorder, for the last flush after its loop

        def step_finished(t, recorder):
            nonlocal started
            recorder_ref["r"] = recorder
            if not started:
                started = True
                vs = self.model.variables
                names = [n for n in SCENE_PARAMETERS if n in vs]
                values = fmu.getReal([vs[n].valueReference for n in names])
                self.on_start([c[0] for c in recorder.cols], dict(zip(names, values)))
                flush(recorder)
            elif len(recorder.rows) >= FLUSH_ROWS or time.perf_counter() - last_flush >= FLUSH_SECONDS:
                flush(recorder)
            return not self._stop.is_set()

        try:
            start_values = self._fmu_start_values()
            fmu, self._keep = instantiate(self.model, "drive", self._log)
            simulate_fmu(str(self.model.unzipdir), model_description=self.model.md, fmu_instance=fmu,
                         fmi_type="CoSimulation", validate=False, start_values=start_values,
                         stop_time=self.stop_time, output_interval=self.output_interval,
                         output=self.model.outputs(), step_finished=step_finished)
            if "r" in recorder_ref:
                flush(recorder_ref["r"])
            if self._stop.is_set():
                status = "stopped"
        except Stalled as e:
            status = "stalled"
            self.messages.append({"status": "Error", "category": "server", "message": str(e)})
        except FMICallException as e:
            status = "error"
            self.messages.append({"status": "Error", "category": "fmpy",
                                  "message": f"{e.function} returned {STATUS[e.status] if e.status < 6 else e.status}"})
        except Exception as e:  # fmpy's own checks raise plain exceptions; the server keeps serving
            status = "error"
            self.messages.append({"status": "Error", "category": "server", "message": str(e)})
        finally:
            if fmu is not None:
                try:
                    fmu.freeInstance()
                except Exception:
                    pass
        errors = {}
        for m in self.messages:
            if m["status"] in ("Error", "Fatal", "Discard"):
                f = field_of(m["message"], self.start_values.keys())
                if f and f not in errors:
                    errors[f] = m["message"]
        self._keep = None
        release_memory()
        self.on_end({"status": status, "rows": sent, "wall": time.perf_counter() - t0,
                     "messages": self.messages, "fieldErrors": errors})
