"""A thin, name-based wrapper around fmpy.fmi2.FMU2Slave with a capturing logger (fmpy 0.3.32).

fmpy specifics this relies on (checked against fmpy 0.3.32's source):
* a failing FMI call raises `fmpy.fmi1.FMICallException` with `.function` and `.status` (3 = fmi2Error) for any
  status above fmi2Warning;
* `FMU2Slave.instantiate(visible, callbacks, loggingOn)` takes an `fmi2CallbackFunctions` struct; the Python logger
  cannot take C varargs, so `fmpy.logging.addLoggerProxy` installs fmpy's C proxy that formats the message first
  (this is what `fmpy.simulation.instantiate_fmu(logger=...)` does).
"""

from __future__ import annotations

from ctypes import byref

import numpy as np
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException  # noqa: F401  (re-exported for the tests)
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]


class Slave:
    def __init__(self, unzipdir, model_description, name="inst", logging=True):
        self.md = model_description
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []  # (status, category, message)
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )

        def log(env, instance, status, category, message):
            self.messages.append((int(status), (category or b"").decode(errors="replace"),
                                  (message or b"").decode(errors="replace")))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(log)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(cb))
        except Exception:  # pragma: no cover - proxy missing: messages with % arguments stay unformatted
            pass
        self._log = log  # keep the Python callable alive
        self._callbacks = cb
        self.fmu.instantiate(callbacks=cb, loggingOn=logging)
        self.time = 0.0
        self._freed = False

    # --- lifecycle ----------------------------------------------------------------------------------------------------

    def initialize(self, start_values=None, start_time=0.0, stop_time=None, inputs=None):
        """setupExperiment → set start values → enter init → set inputs → exit init."""
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        for k, v in (start_values or {}).items():
            self.set(k, v)
        self.fmu.enterInitializationMode()
        for k, v in (inputs or {}).items():
            self.set(k, v)
        self.fmu.exitInitializationMode()
        self.time = start_time

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def reset(self):
        self.fmu.reset()
        self.time = 0.0

    def free(self):
        if not self._freed:
            self._freed = True
            try:
                self.fmu.terminate()
            except Exception:
                pass
            self.fmu.freeInstance()

    # --- variables ----------------------------------------------------------------------------------------------------

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, name, value):
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        elif v.type == "String":
            self.fmu.setString([v.valueReference], [str(value)])
        else:  # pragma: no cover
            raise TypeError(v.type)

    def get(self, name):
        v = self.vars[name]
        if v.type == "Real":
            return self.fmu.getReal([v.valueReference])[0]
        if v.type in ("Integer", "Enumeration"):
            return self.fmu.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(self.fmu.getBoolean([v.valueReference])[0])
        return self.fmu.getString([v.valueReference])[0]

    def reals(self, names) -> np.ndarray:
        """Real values of `names` (one getReal call)."""
        return np.array(self.fmu.getReal([self.vars[n].valueReference for n in names]))

    def run(self, steps, names, inputs=None):
        """Step through `steps` (communication step sizes), recording `names` at the start point and after every
        step. `inputs(slave, k)` may set inputs before step k. Returns (times, values[n_points, n_names])."""
        names = list(names)
        vrs = [self.vars[n].valueReference for n in names]
        t = [self.time]
        rows = [self.fmu.getReal(vrs)]
        for k, h in enumerate(steps):
            if inputs is not None:
                inputs(self, k)
            self.step(h)
            t.append(self.time)
            rows.append(self.fmu.getReal(vrs))
        return np.array(t), np.array(rows)

    def error_messages(self):
        return [m for s, _, m in self.messages if s >= 3]


def instantiate_slave(unzipdir, model_description, name="inst", logging=True) -> Slave:
    return Slave(unzipdir, model_description, name=name, logging=logging)
