"""A thin, name-based wrapper around fmpy.fmi3.FMU3Slave with a capturing logger (fmpy 0.3.32).

fmpy specifics this relies on (checked against fmpy 0.3.32's source):
* a failing FMI call raises `fmpy.fmi1.FMICallException` with `.function` and `.status` (3 = fmi3Error) for any
  status above fmi3Warning;
* `FMU3Slave.instantiate(loggingOn, earlyReturnAllowed, logMessage)` passes the Python callable as the
  `fmi3LogMessageCallback` (FMI 3.0 messages are formatted by the FMU: no varargs, no proxy) and the extracted
  FMU's `resources/` as the resource path;
* `doStep` returns (eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime).
"""

from __future__ import annotations

import numpy as np
from fmpy.fmi1 import FMICallException  # noqa: F401  (re-exported for the tests)
from fmpy.fmi3 import FMU3Slave

ERROR = 3  # fmi3Error


class Slave3:
    def __init__(self, unzipdir, model_description, name="inst", early_return=False, logging=True):
        self.vars = {v.name: v for v in model_description.modelVariables}
        self.messages: list[tuple[int, str, str]] = []  # (status, category, message)
        self.fmu = FMU3Slave(
            guid=model_description.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )

        def log(env, status, category, message):
            self.messages.append((int(status), (category or b"").decode(errors="replace"),
                                  (message or b"").decode(errors="replace")))

        self.fmu.instantiate(loggingOn=logging, earlyReturnAllowed=early_return, logMessage=log)
        self.time = 0.0
        self._freed = False

    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def initialize(self, start_values=None, speed=None, stop_time=None):
        """Start values (Enumerations and Int32 through their own setters) in Instantiated, then initialisation
        mode with `speed` set there, then step mode at t = 0."""
        for name, value in (start_values or {}).items():
            self.set(name, value)
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop_time)
        if speed is not None:
            self.set("vehicle.speed", speed)
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, name: str, value):
        v = self.vars[name]
        setter = {"Float64": self.fmu.setFloat64, "Int32": self.fmu.setInt32, "Enumeration": self.fmu.setInt64,
                  "Boolean": self.fmu.setBoolean, "String": self.fmu.setString, "Binary": self.fmu.setBinary}[v.type]
        setter([v.valueReference], [value])

    def step(self, h: float):
        """One fmi3DoStep from the current time; the time moves on to lastSuccessfulTime."""
        result = self.fmu.doStep(self.time, h)
        self.time = result[3]
        return result

    def floats(self, names) -> np.ndarray:
        return np.array(self.fmu.getFloat64([self.vr(n) for n in names]))

    def outputs(self) -> tuple:
        """Every output, by type (Float64 as bytes, so equal means bit for bit): counters and flags included."""
        by_type: dict[str, list[int]] = {}
        for v in self.vars.values():
            if v.causality == "output":
                by_type.setdefault(v.type, []).append(v.valueReference)
        getters = {"Float64": self.fmu.getFloat64, "Int32": self.fmu.getInt32, "Enumeration": self.fmu.getInt64,
                   "Boolean": self.fmu.getBoolean}
        values = {t: getters[t](vrs) for t, vrs in sorted(by_type.items())}
        values["Float64"] = np.array(values["Float64"]).tobytes()
        return tuple(values.items())

    def errors_since(self, start: int) -> list[str]:
        return [m for status, _, m in self.messages[start:] if status >= ERROR]

    def free(self):
        if not self._freed:
            self._freed = True
            self.fmu.freeInstance()
