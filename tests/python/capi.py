"""ctypes straight on the FMU's shared library: no fmpy in the call path, so every argument (NULL pointers, NaN,
unknown value references, foreign bytes) reaches the FMU exactly as written.

Used by test_abuse.py, test_conformance.py and random_calls_machine.py.

The logger. fmi2CallbackLogger is variadic: `void logger(env, instanceName, status, category, message, ...)`.
ctypes cannot define a variadic callback, so `LOGGER` declares the fixed part plus ONE extra `char*` parameter.
On x86_64 System V (the only platform the FMU is built for, binaries/linux64) the first six integer/pointer
arguments of any call, variadic or not, travel in rdi, rsi, rdx, rcx, r8, r9: the FMU calls
`logger(env, name, status, category, "%s", message)` (crates/fmi-cs/src/fmi2/boundary.rs, `Callbacks::log`), so the 6th
parameter receives the first vararg, the message. `Message.fmt` keeps the format so tests can assert it is "%s"
(if it were anything else the 6th parameter would not be the message and the capture would be meaningless).
"""

from __future__ import annotations

import ctypes as C
import math
import os
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

# fmi2Status
OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
# fmi2Type
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

fmi2Component = C.c_void_p
fmi2FMUstate = C.c_void_p
fmi2Status = C.c_int
VR = C.c_uint
REAL = C.c_double
INT = C.c_int
BOOL = C.c_int
STR = C.c_char_p
P = C.c_void_p  # any pointer, so that tests can pass None (NULL) or a raw address anywhere
SIZE = C.c_size_t

LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, C.c_char_p)
ALLOCATE = C.CFUNCTYPE(C.c_void_p, C.c_size_t, C.c_size_t)
FREE = C.CFUNCTYPE(None, C.c_void_p)
STEP_FINISHED = C.CFUNCTYPE(None, C.c_void_p, C.c_int)


class CallbackFunctions(C.Structure):
    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", ALLOCATE),
        ("freeMemory", FREE),
        ("stepFinished", STEP_FINISHED),
        ("componentEnvironment", C.c_void_p),
    ]


# Every function of the FMI 2.0 common and Co-Simulation API: name → (restype, argtypes). Written from the
# standard's fmi2FunctionTypes.h, not from this project's source. Pointer arguments are `P` (void*) so that a
# test can pass NULL, a ctypes array or an arbitrary address.
SIGNATURES: dict[str, tuple] = {
    # common
    "fmi2GetTypesPlatform": (C.c_char_p, []),
    "fmi2GetVersion": (C.c_char_p, []),
    "fmi2SetDebugLogging": (fmi2Status, [fmi2Component, BOOL, SIZE, P]),
    "fmi2Instantiate": (fmi2Component, [P, INT, P, P, P, BOOL, BOOL]),
    "fmi2FreeInstance": (None, [fmi2Component]),
    "fmi2SetupExperiment": (fmi2Status, [fmi2Component, BOOL, REAL, REAL, BOOL, REAL]),
    "fmi2EnterInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2ExitInitializationMode": (fmi2Status, [fmi2Component]),
    "fmi2Terminate": (fmi2Status, [fmi2Component]),
    "fmi2Reset": (fmi2Status, [fmi2Component]),
    "fmi2GetReal": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2GetInteger": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2GetBoolean": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2GetString": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2SetReal": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2SetInteger": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2SetBoolean": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2SetString": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2GetFMUstate": (fmi2Status, [fmi2Component, P]),
    "fmi2SetFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate]),
    "fmi2FreeFMUstate": (fmi2Status, [fmi2Component, P]),
    "fmi2SerializedFMUstateSize": (fmi2Status, [fmi2Component, fmi2FMUstate, P]),
    "fmi2SerializeFMUstate": (fmi2Status, [fmi2Component, fmi2FMUstate, P, SIZE]),
    "fmi2DeSerializeFMUstate": (fmi2Status, [fmi2Component, P, SIZE, P]),
    "fmi2GetDirectionalDerivative": (fmi2Status, [fmi2Component, P, SIZE, P, SIZE, P, P]),
    # Co-Simulation
    "fmi2SetRealInputDerivatives": (fmi2Status, [fmi2Component, P, SIZE, P, P]),
    "fmi2GetRealOutputDerivatives": (fmi2Status, [fmi2Component, P, SIZE, P, P]),
    "fmi2DoStep": (fmi2Status, [fmi2Component, REAL, REAL, BOOL]),
    "fmi2CancelStep": (fmi2Status, [fmi2Component]),
    "fmi2GetStatus": (fmi2Status, [fmi2Component, INT, P]),
    "fmi2GetRealStatus": (fmi2Status, [fmi2Component, INT, P]),
    "fmi2GetIntegerStatus": (fmi2Status, [fmi2Component, INT, P]),
    "fmi2GetBooleanStatus": (fmi2Status, [fmi2Component, INT, P]),
    "fmi2GetStringStatus": (fmi2Status, [fmi2Component, INT, P]),
}
COMMON = [n for n in SIGNATURES if n not in (
    "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep", "fmi2CancelStep",
    "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus", "fmi2GetBooleanStatus", "fmi2GetStringStatus")]
# Functions that take an instance as first argument.
INSTANCE_FUNCTIONS = [n for n in SIGNATURES if n not in ("fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate")]


def so_path_in(unzipdir) -> Path:
    return Path(unzipdir) / "binaries" / "linux64" / "VehicleRide.so"


def extract_so(fmu_path, dest) -> Path:
    """Extracts binaries/linux64/VehicleRide.so from the FMU into `dest`."""
    dest = Path(dest)
    with zipfile.ZipFile(fmu_path) as z:
        z.extract("binaries/linux64/VehicleRide.so", dest)
    return so_path_in(dest)


def load(so_path) -> C.CDLL:
    lib = C.CDLL(str(so_path), mode=os.RTLD_NOW | os.RTLD_LOCAL)
    for name, (res, args) in SIGNATURES.items():
        f = getattr(lib, name)
        f.restype = res
        f.argtypes = args
    return lib


@dataclass
class Message:
    status: int
    category: str
    text: str
    fmt: str
    instance: str


def one_sentence(text: str) -> bool:
    """One sentence: ends with '.', and no '. X' (a full stop followed by a capital) inside."""
    import re

    return text.endswith(".") and re.search(r"[.!?]\s+[A-Z]", text[:-1]) is None


def reals(*xs):
    return (C.c_double * len(xs))(*xs)


def vrs(*xs):
    return (C.c_uint * len(xs))(*xs)


def ints(*xs):
    return (C.c_int * len(xs))(*xs)


@dataclass
class Instance:
    """One FMU instance with a capturing logger. `call(name, *args)` records the messages logged during the call
    in `last` (and all of them in `messages`)."""

    lib: C.CDLL
    guid: str
    name: str = "abuse"
    logging: bool = True
    messages: list = field(default_factory=list)
    last: list = field(default_factory=list)

    def __post_init__(self):
        def log(env, instance, status, category, fmt, message):
            m = Message(int(status), (category or b"").decode(errors="replace"),
                        (message or b"").decode(errors="replace"), (fmt or b"").decode(errors="replace"),
                        (instance or b"").decode(errors="replace"))
            self.messages.append(m)
            self.last.append(m)

        self._logger = LOGGER(log)
        self.callbacks = CallbackFunctions(self._logger, ALLOCATE(), FREE(), STEP_FINISHED(), None)
        self.c = self.lib.fmi2Instantiate(self.name.encode(), CO_SIMULATION, self.guid.encode(), None,
                                          C.byref(self.callbacks), 0, 1 if self.logging else 0)
        if not self.c:
            raise RuntimeError(f"fmi2Instantiate returned NULL: {[m.text for m in self.messages]}")
        self.time = 0.0

    def call(self, fname, *args):
        self.last = []
        f = getattr(self.lib, fname)
        if fname in INSTANCE_FUNCTIONS:
            return f(self.c, *args)
        return f(*args)

    def problems(self):
        """The messages of the last call whose status is not fmi2OK."""
        return [m for m in self.last if m.status != OK]

    def free(self):
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    # --- convenience --------------------------------------------------------------------------------------------

    def setup(self, start=0.0, stop=None, tolerance=None):
        return self.call("fmi2SetupExperiment", tolerance is not None, tolerance or 0.0, start,
                         stop is not None, 0.0 if stop is None else stop)

    def to_step_mode(self, start=0.0, stop=None):
        for st in (self.setup(start, stop), self.call("fmi2EnterInitializationMode"),
                   self.call("fmi2ExitInitializationMode")):
            if st != OK:
                raise RuntimeError(f"initialization failed: {[m.text for m in self.messages]}")
        self.time = start

    def step(self, h):
        st = self.call("fmi2DoStep", self.time, h, 1)
        if st in (OK, WARNING):
            self.time += h
        return st

    def get_real(self, *refs):
        out = (C.c_double * len(refs))()
        st = self.call("fmi2GetReal", vrs(*refs), len(refs), out)
        return st, list(out)

    def get_integer(self, *refs):
        out = (C.c_int * len(refs))()
        st = self.call("fmi2GetInteger", vrs(*refs), len(refs), out)
        return st, list(out)

    def get_boolean(self, *refs):
        out = (C.c_int * len(refs))()
        st = self.call("fmi2GetBoolean", vrs(*refs), len(refs), out)
        return st, list(out)

    def set_real(self, ref, x):
        return self.call("fmi2SetReal", vrs(ref), 1, reals(x))

    def set_integer(self, ref, x):
        return self.call("fmi2SetInteger", vrs(ref), 1, ints(x))

    def set_boolean(self, ref, x):
        return self.call("fmi2SetBoolean", vrs(ref), 1, ints(x))

    def get_state(self):
        s = C.c_void_p()
        st = self.call("fmi2GetFMUstate", C.byref(s))
        return st, s

    def free_state(self, s):
        return self.call("fmi2FreeFMUstate", C.byref(s))

    def serialize(self, s):
        n = C.c_size_t()
        st = self.call("fmi2SerializedFMUstateSize", s, C.byref(n))
        if st != OK:
            return st, b""
        buf = C.create_string_buffer(n.value)
        st = self.call("fmi2SerializeFMUstate", s, buf, n.value)
        return st, buf.raw

    def deserialize(self, data: bytes):
        s = C.c_void_p()
        buf = C.create_string_buffer(data, len(data)) if data else None
        st = self.call("fmi2DeSerializeFMUstate", buf, len(data), C.byref(s))
        return st, s


def finite(xs) -> bool:
    return all(math.isfinite(x) for x in xs)
