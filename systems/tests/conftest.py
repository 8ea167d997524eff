"""Fixtures for the system tests: the built FMUs and SSP (./fmu-build once, when missing), and a
small fmpy co-simulation slave with name-based get/set."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SYSTEMS = ROOT / "systems"
if str(SYSTEMS) not in sys.path:
    sys.path.insert(0, str(SYSTEMS))

BUILD = ROOT / "build"
ARTIFACTS = [
    "VehicleRide.fmu",
    "RoadProfile.fmu",
    "DriveCycle.fmu",
    "ride-on-measured-road.ssp",
    "ride-on-belgian-block.ssp",
]


@pytest.fixture(scope="session")
def build() -> Path:
    """build/ with the three FMUs and the SSP (SYSTEM_BUILD overrides the folder)."""
    folder = Path(os.environ.get("SYSTEM_BUILD", BUILD))
    if not all((folder / a).is_file() for a in ARTIFACTS):
        r = subprocess.run([str(ROOT / "fmu-build")], cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            pytest.fail(f"./fmu-build failed:\n{r.stderr[-3000:]}")
    return folder


class Slave:
    """One fmpy FMU2Slave, by variable name; the log is kept in `messages`."""

    def __init__(self, fmu: Path, unzip: Path, name: str, resource_location: bool = True):
        import fmpy
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )

        self.md = fmpy.read_model_description(str(fmu))
        fmpy.extract(str(fmu), str(unzip))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.messages: list[str] = []
        self.freed = False

        def log(_env, _inst, _status, _cat, message):
            self.messages.append(message.decode(errors="replace"))

        self._logger = fmi2CallbackLoggerTYPE(log)
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = self._logger
        self._cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        from ctypes import byref

        from fmpy.logging import addLoggerProxy

        addLoggerProxy(byref(self._cb))  # formats the "%s" argument of the messages
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=str(unzip),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        if resource_location:
            self.fmu.instantiate(callbacks=self._cb, loggingOn=False)
        else:
            # As fmusim does: fmuResourceLocation = NULL.
            self.fmu.callbacks = self._cb
            self.fmu.component = self.fmu.fmi2Instantiate(
                name.encode(), 1, self.md.guid.encode(), None, byref(self._cb), 0, 0
            )
            assert self.fmu.component, self.messages

    def set(self, **values):
        for name, value in values.items():
            self.set_one(name, value)

    def set_one(self, name, value):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type == "Real":
            self.fmu.setReal(vr, [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger(vr, [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean(vr, [bool(value)])
        else:
            self.fmu.setString(vr, [str(value)])

    def get(self, name):
        v = self.vars[name]
        vr = [v.valueReference]
        if v.type == "Real":
            return self.fmu.getReal(vr)[0]
        if v.type in ("Integer", "Enumeration"):
            return self.fmu.getInteger(vr)[0]
        if v.type == "Boolean":
            return self.fmu.getBoolean(vr)[0]
        return self.fmu.getString(vr)[0].decode()

    def vr(self, name):
        return self.vars[name].valueReference

    def start(self, stop=None, **params):
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.set(**params)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def close(self, terminate=True):
        if self.freed:
            return
        self.freed = True
        try:
            if terminate:
                self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


@pytest.fixture(scope="session")
def ssp_schema_errors():
    """errors(ssp) -> the SSP 1.0 schema's complaints about the package's .ssd and each .ssv (empty: valid); the
    schemas are the standard's XSD files (systems/schema/ssp-1.0.1), applied with lxml."""
    import zipfile

    from lxml import etree

    schema_dir = SYSTEMS / "schema" / "ssp-1.0.1"
    ssd_schema = etree.XMLSchema(file=str(schema_dir / "SystemStructureDescription.xsd"))
    ssv_schema = etree.XMLSchema(file=str(schema_dir / "SystemStructureParameterValues.xsd"))

    def errors(ssp: Path) -> list[str]:
        found = []
        with zipfile.ZipFile(ssp) as z:
            for name in z.namelist():
                schema = ssd_schema if name.endswith(".ssd") else ssv_schema if name.endswith(".ssv") else None
                if schema is not None and not schema.validate(etree.fromstring(z.read(name))):
                    found.append(f"{name}: {schema.error_log}")
        return found

    return errors


@pytest.fixture
def slave(tmp_path):
    made = []

    def make(fmu: Path, resource_location: bool = True) -> Slave:
        s = Slave(fmu, tmp_path / f"unzip{len(made)}", f"inst{len(made)}", resource_location)
        made.append(s)
        return s

    yield make
    for s in made:
        s.close(terminate=False)
