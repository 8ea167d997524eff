"""Abuse of the FMI 2.0 C API, straight through ctypes on binaries/linux64/VehicleRide.so (no fmpy in the call path).

Every bad call must
* return the status the FMI 2.0 standard gives it (illegal argument or call in the wrong state: fmi2Error,
  section 2.1.3; status information the FMU cannot provide: fmi2Discard),
* log exactly one message with that status, passed as the argument of the format "%s", that is one sentence and
  names the function and the variable or value,
* leave the instance in the state the standard says: after fmi2Error only the functions of the table's "error"
  column work (get values, FMU states, reset, free), fmi2Reset brings it back to Instantiated and a full run then
  works; after fmi2Discard nothing changed.

The number of bad calls tried is printed at the end of the session ("test_abuse: N bad calls tried").
The expected calling-sequence table is fmi2_states.py, written from the standard, not from crates/fmi-cs/src/fmi2/state_table.rs.
"""

from __future__ import annotations

import ctypes as C
import json
import math
import re
import struct
import subprocess
import sys
import textwrap
import zlib
from collections import Counter
from pathlib import Path

import pytest

import capi
import fmi2_states as S
from capi import DISCARD, ERROR, OK, WARNING, Instance, ints, reals, vrs

HERE = Path(__file__).resolve().parent
BAD = Counter()  # kind → number of bad calls tried


@pytest.fixture(scope="module", autouse=True)
def _report_count(request):
    yield
    total = sum(BAD.values())
    line = f"test_abuse: {total} bad calls tried (" + ", ".join(f"{k} {v}" for k, v in sorted(BAD.items())) + ")"
    report_line(request, line)


def report_line(request, line):
    """Writes `line` to the terminal even when pytest captures output (also without -s)."""
    tr = request.config.pluginmanager.get_plugin("terminalreporter")
    capman = request.config.pluginmanager.get_plugin("capturemanager")
    if tr is None or capman is None:
        print(line)
        return
    with capman.global_and_fixture_disabled():
        tr.write_line("")
        tr.write_line(line)


@pytest.fixture(scope="module")
def so_path(fmu_path, tmp_path_factory):
    return capi.extract_so(fmu_path, tmp_path_factory.mktemp("abuse_so"))


@pytest.fixture(scope="module")
def lib(so_path):
    return capi.load(so_path)


@pytest.fixture(scope="module")
def md(model_description):
    return model_description


@pytest.fixture
def new(lib, md):
    """new(state=Instantiated, name=..., logging=True) → Instance brought into `state`; all freed afterwards."""
    made = []

    def make(state=S.INSTANTIATED, **kw):
        i = Instance(lib, md.guid, **kw)
        made.append(i)
        bring_to(i, state)
        i.last = []
        return i

    yield make
    for i in made:
        i.free()


# --------------------------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------------------------

SPEED_VR = 60  # vehicle.speed (input: settable in Instantiated, InitializationMode and StepComplete)
OUTPUT_VR = 106  # seat.acceleration


def bring_to(i: Instance, state: str):
    if state == S.INSTANTIATED:
        return
    if state == S.ERROR:
        st = i.call("fmi2SetReal", vrs(99999), 1, reals(1.0))
        assert st == ERROR
        return
    assert i.setup() == OK
    assert i.call("fmi2EnterInitializationMode") == OK
    if state == S.INIT:
        return
    assert i.call("fmi2ExitInitializationMode") == OK
    assert i.step(0.001) == OK
    if state == S.STEP_COMPLETE:
        return
    assert i.call("fmi2Terminate") == OK
    assert state == S.TERMINATED, state


def expect(i: Instance, got: int, status: int, kind: str, *needles: str, count=True):
    """`got` is `status`, and the call logged exactly one problem: that status, format "%s", one sentence
    containing every needle. `count`: add the call to the bad-call count under `kind`."""
    if count:
        BAD[kind] += 1
    msgs = [(m.status, m.text) for m in i.last]
    assert got == status, f"{kind}: got {capi.STATUS_NAMES[got]}, expected {capi.STATUS_NAMES[status]}; log {msgs}"
    problems = i.problems()
    assert len(problems) == 1, f"{kind}: expected exactly one logged problem, got {msgs}"
    p = problems[0]
    assert p.status == status, f"{kind}: logged with status {p.status}: {p.text}"
    assert p.fmt == "%s", f"{kind}: the message must be passed as the argument of \"%s\", format was {p.fmt!r}"
    assert p.instance == i.name
    assert capi.one_sentence(p.text), f"{kind}: not one sentence: {p.text!r}"
    for n in needles:
        assert n in p.text, f"{kind}: {n!r} not named in {p.text!r}"
    return p


def assert_in_error_state(i: Instance):
    """The standard's "error" column: values can be read, nothing can be set or stepped, reset works; then a
    full run works."""
    st, _ = i.get_real(OUTPUT_VR)
    assert st == OK, f"fmi2GetReal must work in state Error: {[m.text for m in i.last]}"
    assert i.call("fmi2GetRealStatus", capi.LAST_SUCCESSFUL_TIME, C.byref(C.c_double())) == ERROR
    assert i.set_real(SPEED_VR, 10.0) == ERROR
    assert i.call("fmi2DoStep", i.time, 0.001, 1) == ERROR
    assert_reset_and_run(i)


def assert_reset_and_run(i: Instance, steps=5):
    assert i.call("fmi2Reset") == OK, [m.text for m in i.last]
    i.to_step_mode()
    for _ in range(steps):
        assert i.step(0.001) == OK, [m.text for m in i.last]
    st, vals = i.get_real(*range(100, 122))
    assert st == OK and capi.finite(vals)


def run_isolated(code: str, so: Path, guid: str, timeout: float):
    """Runs `code` (with `lib`, `guid`, `capi`, `Instance` defined) in a fresh interpreter; returns
    (returncode or 'timeout', stdout)."""
    prelude = textwrap.dedent(f"""
        import sys, json, ctypes as C, struct, zlib
        sys.path.insert(0, {str(HERE)!r})
        import capi
        from capi import Instance
        lib = capi.load({str(so)!r})
        guid = {guid!r}
    """)
    try:
        r = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)], capture_output=True, text=True,
                           timeout=timeout)
        return r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        return "timeout", ""


def real_vars(md, causalities=("parameter", "input")):
    return [v for v in md.modelVariables if v.type == "Real" and v.causality in causalities]


def f(x):
    return None if x is None else float(x)


# --------------------------------------------------------------------------------------------------------------
# NULL instance, NULL arrays, nvr = 0
# --------------------------------------------------------------------------------------------------------------

NULL_ARGS = {
    "fmi2SetDebugLogging": (1, 0, None),
    "fmi2SetupExperiment": (0, 0.0, 0.0, 0, 0.0),
    "fmi2EnterInitializationMode": (),
    "fmi2ExitInitializationMode": (),
    "fmi2Terminate": (),
    "fmi2Reset": (),
    "fmi2GetReal": (None, 0, None),
    "fmi2GetInteger": (None, 0, None),
    "fmi2GetBoolean": (None, 0, None),
    "fmi2GetString": (None, 0, None),
    "fmi2SetReal": (None, 0, None),
    "fmi2SetInteger": (None, 0, None),
    "fmi2SetBoolean": (None, 0, None),
    "fmi2SetString": (None, 0, None),
    "fmi2GetFMUstate": (None,),
    "fmi2SetFMUstate": (None,),
    "fmi2FreeFMUstate": (None,),
    "fmi2SerializedFMUstateSize": (None, None),
    "fmi2SerializeFMUstate": (None, None, 0),
    "fmi2DeSerializeFMUstate": (None, 0, None),
    "fmi2GetDirectionalDerivative": (None, 0, None, 0, None, None),
    "fmi2SetRealInputDerivatives": (None, 0, None, None),
    "fmi2GetRealOutputDerivatives": (None, 0, None, None),
    "fmi2DoStep": (0.0, 0.001, 1),
    "fmi2CancelStep": (),
    "fmi2GetStatus": (0, None),
    "fmi2GetRealStatus": (2, None),
    "fmi2GetIntegerStatus": (0, None),
    "fmi2GetBooleanStatus": (3, None),
    "fmi2GetStringStatus": (1, None),
}


def test_every_function_with_a_null_instance(lib, new):
    """NULL fmi2Component: fmi2Error from every function (fmi2FreeInstance(NULL) is a no-op); nothing logged (there
    is no instance whose logger could be used), no crash, and other instances are unaffected."""
    witness = new(S.STEP_COMPLETE)
    assert set(NULL_ARGS) | {"fmi2FreeInstance"} == set(capi.INSTANCE_FUNCTIONS)
    for name, args in NULL_ARGS.items():
        BAD["NULL instance"] += 1
        st = getattr(lib, name)(None, *args)
        assert st == ERROR, f"{name}(NULL, ...) returned {capi.STATUS_NAMES[st]}"
    BAD["NULL instance"] += 1
    lib.fmi2FreeInstance(None)
    assert witness.messages == [] or all(m.status == OK for m in witness.messages)
    assert witness.step(0.001) == OK


def test_free_fmu_state_with_null_instance_frees_the_state(new, lib):
    """Documented deviation (crates/fmi-cs/src/fmi2/exports.rs): fmi2FreeFMUstate(NULL, &s) frees s and returns fmi2OK, so FMU
    states can be freed after their instance. fmi2FreeFMUstate(NULL, NULL) is fmi2Error."""
    i = new(S.STEP_COMPLETE)
    st, s = i.get_state()
    assert st == OK and s.value
    assert lib.fmi2FreeFMUstate(None, C.byref(s)) == OK
    assert not s.value
    BAD["NULL instance"] += 1
    assert lib.fmi2FreeFMUstate(None, None) == ERROR


ARRAY_FUNCS = {
    "fmi2GetReal": (OUTPUT_VR, C.c_double),
    "fmi2GetInteger": (1, C.c_int),
    "fmi2GetBoolean": (1, C.c_int),
    "fmi2SetReal": (SPEED_VR, C.c_double),
    "fmi2SetInteger": (1, C.c_int),
    "fmi2SetBoolean": (1, C.c_int),
    "fmi2GetString": (0, C.c_char_p),
    "fmi2SetString": (0, C.c_char_p),
}


@pytest.mark.parametrize("func", list(ARRAY_FUNCS))
@pytest.mark.parametrize("which", ["vr", "value"])
def test_null_array_with_nvr_1(new, func, which):
    """vr or value NULL with nvr = 1: fmi2Error naming the argument; the instance is then in state Error."""
    i = new(S.STEP_COMPLETE)
    ref, ctype = ARRAY_FUNCS[func]
    vr = None if which == "vr" else vrs(ref)
    value = None if which == "value" else (ctype * 1)()
    if func == "fmi2SetString" and value is not None:
        value[0] = b"x"
    st = i.call(func, vr, 1, value)
    expect(i, st, ERROR, f"NULL {which}", func, which, "NULL")
    assert_in_error_state(i)


@pytest.mark.parametrize("state", [S.INSTANTIATED, S.INIT, S.STEP_COMPLETE])
def test_nvr_0_with_null_arrays_is_ok(new, state):
    """nvr = 0 with NULL arrays is fine wherever the function is allowed (a no-op)."""
    i = new(state)
    for func in ARRAY_FUNCS:
        if S.allowed(func, state):
            st = i.call(func, None, 0, None)
            assert st == OK, f"{func}(c, NULL, 0, NULL) in {state}: {[m.text for m in i.last]}"
            assert i.problems() == []
    assert i.call("fmi2SetDebugLogging", 1, 0, None) == OK


def test_other_null_pointers(new):
    """NULL out-parameters and NULL FMU-state arguments: fmi2Error naming the argument."""
    cases = [
        ("fmi2GetFMUstate", lambda i, s: (None,), "FMUstate"),
        ("fmi2SetFMUstate", lambda i, s: (None,), "FMUstate"),
        ("fmi2FreeFMUstate", lambda i, s: (None,), "FMUstate"),
        ("fmi2SerializedFMUstateSize", lambda i, s: (s, None), "size"),
        ("fmi2SerializedFMUstateSize", lambda i, s: (None, C.byref(C.c_size_t())), "FMUstate"),
        ("fmi2SerializeFMUstate", lambda i, s: (s, None, 100), "serializedState"),
        ("fmi2SerializeFMUstate", lambda i, s: (None, C.create_string_buffer(100), 100), "FMUstate"),
        ("fmi2DeSerializeFMUstate", lambda i, s: (None, 100, C.byref(C.c_void_p())), "serializedState"),
        ("fmi2DeSerializeFMUstate", lambda i, s: (C.create_string_buffer(100), 100, None), "FMUstate"),
        ("fmi2GetRealStatus", lambda i, s: (capi.LAST_SUCCESSFUL_TIME, None), "value"),
        ("fmi2GetBooleanStatus", lambda i, s: (capi.TERMINATED, None), "value"),
        ("fmi2GetStatus", lambda i, s: (capi.DO_STEP_STATUS, None), "value"),
        ("fmi2GetIntegerStatus", lambda i, s: (capi.DO_STEP_STATUS, None), "value"),
        ("fmi2GetStringStatus", lambda i, s: (capi.PENDING_STATUS, None), "value"),
        ("fmi2SetDebugLogging", lambda i, s: (1, 2, None), "categories"),
        ("fmi2SetString", lambda i, s: (vrs(0), 1, (C.c_char_p * 1)(None)), "value"),
    ]
    for func, args, needle in cases:
        i = new(S.STEP_COMPLETE)
        st0, s = i.get_state()
        assert st0 == OK
        st = i.call(func, *args(i, s))
        expect(i, st, ERROR, "NULL pointer", func, needle)
        i.free_state(s)
        assert_in_error_state(i)


# --------------------------------------------------------------------------------------------------------------
# value references
# --------------------------------------------------------------------------------------------------------------

def vr_sets(md):
    by = {"Real": set(), "Integer": set(), "Boolean": set(), "String": set()}
    for v in md.modelVariables:
        by["Integer" if v.type == "Enumeration" else v.type].add(v.valueReference)
    return by


GET = {"Real": ("fmi2GetReal", C.c_double), "Integer": ("fmi2GetInteger", C.c_int),
       "Boolean": ("fmi2GetBoolean", C.c_int), "String": ("fmi2GetString", C.c_char_p)}
SET = {"Real": ("fmi2SetReal", C.c_double, 1.0), "Integer": ("fmi2SetInteger", C.c_int, 1),
       "Boolean": ("fmi2SetBoolean", C.c_int, 1), "String": ("fmi2SetString", C.c_char_p, b"x")}


@pytest.mark.parametrize("base", ["Real", "Integer", "Boolean", "String"])
@pytest.mark.parametrize("direction", ["get", "set"])
def test_unknown_value_reference(new, md, base, direction):
    """A value reference no variable of that base type has: fmi2Error naming the reference."""
    known = vr_sets(md)[base]
    unknown = [r for r in (0, 7, 99, 4242, 2**31, 2**32 - 1) if r not in known]
    for r in unknown:
        i = new(S.INSTANTIATED if direction == "set" else S.STEP_COMPLETE)
        if direction == "get":
            func, ctype = GET[base]
            st = i.call(func, vrs(r), 1, (ctype * 1)())
        else:
            func, ctype, x = SET[base]
            st = i.call(func, vrs(r), 1, (ctype * 1)(x))
        expect(i, st, ERROR, "unknown value reference", func, str(r))
        assert_in_error_state(i)


def test_unknown_reference_among_known_ones_sets_nothing(new, md):
    """fmi2SetReal([speed, unknown]) is fmi2Error and (the layer checks all references first) speed is unchanged."""
    i = new(S.INSTANTIATED)
    st = i.call("fmi2SetReal", vrs(SPEED_VR, 99999), 2, reals(3.0, 1.0))
    expect(i, st, ERROR, "unknown value reference", "fmi2SetReal", "99999")
    assert i.get_real(SPEED_VR)[1][0] != 3.0


@pytest.mark.parametrize("base", ["Real", "Integer", "Boolean"])
def test_wrong_type(new, md, base):
    """A value reference of one base type through another type's get/set, where no variable of that other type
    has it (e.g. a Real output through fmi2GetInteger): fmi2Error naming the reference."""
    sets = vr_sets(md)
    for other, (func, ctype) in GET.items():
        if other == base:
            continue
        refs = sorted(sets[base] - sets["Integer" if other == "Enumeration" else other])
        assert refs or base != "Real"
        for r in refs[:3]:
            i = new(S.STEP_COMPLETE)
            st = i.call(func, vrs(r), 1, (ctype * 1)())
            expect(i, st, ERROR, "wrong type", func, str(r))
            assert_in_error_state(i)
    for other, (func, ctype, x) in SET.items():
        if other == base:
            continue
        refs = sorted(sets[base] - sets[other])
        for r in refs[:2]:
            i = new(S.INSTANTIATED)
            st = i.call(func, vrs(r), 1, (ctype * 1)(x))
            expect(i, st, ERROR, "wrong type", func, str(r))


# --------------------------------------------------------------------------------------------------------------
# the calling sequence
# --------------------------------------------------------------------------------------------------------------

def valid_args(i: Instance, func: str):
    """Arguments that are valid for `func` on this instance (so that only the state decides); plus a cleanup."""
    holder = {}

    def state():
        st, s = i.get_state()
        assert st == OK
        holder["s"] = s
        return s

    def blob():
        s = state()
        st, b = i.serialize(s)
        assert st == OK
        holder["buf"] = C.create_string_buffer(b, len(b))
        return holder["buf"], len(b)

    a = {
        "fmi2SetDebugLogging": lambda: (1, 0, None),
        "fmi2SetupExperiment": lambda: (0, 0.0, 0.0, 0, 0.0),
        "fmi2GetReal": lambda: (vrs(OUTPUT_VR), 1, (C.c_double * 1)()),
        "fmi2GetInteger": lambda: (vrs(1), 1, (C.c_int * 1)()),
        "fmi2GetBoolean": lambda: (vrs(1), 1, (C.c_int * 1)()),
        "fmi2GetString": lambda: (None, 0, None),
        "fmi2SetReal": lambda: (vrs(SPEED_VR), 1, reals(12.0)),
        "fmi2SetInteger": lambda: (None, 0, None),
        "fmi2SetBoolean": lambda: (None, 0, None),
        "fmi2SetString": lambda: (None, 0, None),
        "fmi2GetFMUstate": lambda: (C.byref(holder.setdefault("g", C.c_void_p())),),
        "fmi2SetFMUstate": lambda: (state(),),
        "fmi2FreeFMUstate": lambda: (C.byref(state()),),
        "fmi2SerializedFMUstateSize": lambda: (state(), C.byref(C.c_size_t())),
        "fmi2SerializeFMUstate": lambda: (state(), C.create_string_buffer(1 << 16), 1 << 16),
        "fmi2DeSerializeFMUstate": lambda: (*blob(), C.byref(holder.setdefault("d", C.c_void_p()))),
        "fmi2GetDirectionalDerivative": lambda: (vrs(OUTPUT_VR), 1, vrs(SPEED_VR), 1, reals(1.0), reals(0.0)),
        "fmi2SetRealInputDerivatives": lambda: (vrs(SPEED_VR), 1, ints(1), reals(0.0)),
        "fmi2GetRealOutputDerivatives": lambda: (vrs(OUTPUT_VR), 1, ints(1), reals(0.0)),
        "fmi2DoStep": lambda: (i.time, 0.001, 1),
        "fmi2GetStatus": lambda: (capi.DO_STEP_STATUS, C.byref(C.c_int())),
        "fmi2GetRealStatus": lambda: (capi.LAST_SUCCESSFUL_TIME, C.byref(C.c_double())),
        "fmi2GetIntegerStatus": lambda: (capi.DO_STEP_STATUS, C.byref(C.c_int())),
        "fmi2GetBooleanStatus": lambda: (capi.TERMINATED, C.byref(C.c_int())),
        "fmi2GetStringStatus": lambda: (capi.PENDING_STATUS, C.byref(C.c_char_p())),
    }.get(func, lambda: ())()

    def cleanup():
        for k in ("s", "g", "d"):
            if k in holder and holder[k].value:
                i.lib.fmi2FreeFMUstate(None, C.byref(holder[k]))

    return a, cleanup


# Allowed calls whose status is not fmi2OK by design: status kinds this FMU cannot report because fmi2DoStep
# never returns fmi2Pending (fmi2Discard, section 4.2.3 of the standard).
UNSUPPORTED = {"fmi2GetStatus": DISCARD, "fmi2GetIntegerStatus": DISCARD, "fmi2GetStringStatus": DISCARD}


def test_every_call_in_every_reachable_state(new):
    """Each instance function in each state an importer can reach (Instantiated, InitializationMode,
    StepComplete, Terminated, Error) with valid arguments: where the standard's table forbids it, fmi2Error with
    one sentence naming the function and the state, and the instance is then in state Error; where it allows it,
    the call succeeds (or gives the documented status of an unsupported optional function)."""
    mismatches = []
    tried = 0
    for func in capi.INSTANCE_FUNCTIONS:
        if func == "fmi2FreeInstance":
            continue
        for state in S.REACHABLE:
            i = new(state)
            args, cleanup = valid_args(i, func)
            i.last = []
            st = i.call(func, *args)
            tried += 1
            problems = [m.text for m in i.problems()]
            if S.allowed(func, state):
                want = UNSUPPORTED.get(func, OK)
                if st != want or any("not allowed" in p for p in problems):
                    mismatches.append(f"{func} in {state}: allowed by the standard, got "
                                      f"{capi.STATUS_NAMES[st]} {problems}")
            else:
                BAD["wrong state"] += 1
                if st != ERROR:
                    mismatches.append(f"{func} in {state}: not allowed, got {capi.STATUS_NAMES[st]}")
                else:
                    try:
                        expect(i, st, ERROR, "wrong state", func, state, count=False)
                        assert_in_error_state(i)
                    except AssertionError as e:
                        mismatches.append(f"{func} in {state}: {e}")
            cleanup()
    assert tried == 30 * len(S.REACHABLE)
    assert not mismatches, "\n".join(mismatches)


def test_free_instance_in_every_reachable_state(lib, md):
    for state in S.REACHABLE:
        i = Instance(lib, md.guid)
        bring_to(i, state)
        i.free()


def test_lifecycle_transitions(new):
    """The transitions of the table: Instantiated → InitializationMode → StepComplete → Terminated → (reset)
    Instantiated, and a second full run after the reset gives the same outputs as the first."""
    i = new()
    runs = []
    for _ in range(2):
        i.to_step_mode()
        for _ in range(20):
            assert i.step(0.001) == OK
        runs.append(i.get_real(*range(100, 122))[1])
        assert i.call("fmi2Terminate") == OK
        assert i.call("fmi2DoStep", i.time, 0.001, 1) == ERROR  # Terminated: no step
        assert i.call("fmi2Reset") == OK
    assert runs[0] == runs[1]


# --------------------------------------------------------------------------------------------------------------
# values
# --------------------------------------------------------------------------------------------------------------

def bad_reals(v):
    """(label, value) the FMU must refuse for Real variable v: NaN, -inf (below any min, also the implicit one),
    +inf where a max is declared, the next double below min and above max."""
    lo, hi = f(v.min), f(v.max)
    out = [("NaN", math.nan), ("-inf", -math.inf)]
    if hi is not None:
        out.append(("+inf", math.inf))
        out.append(("above max", math.nextafter(hi, math.inf)))
    if lo is not None:
        out.append(("below min", math.nextafter(lo, -math.inf)))
    return out


def _check_bad_real(new, v, label, x, state):
    i = new(state)
    st = i.set_real(v.valueReference, x)
    p = expect(i, st, ERROR, f"Real {label}", "fmi2SetReal", v.name)
    assert_names_value(p.text, v.name, x)
    assert_in_error_state(i)


def assert_names_value(text, name, x):
    """The sentence contains "<name> = <x>" with the number as written by the FMU (any format float() reads)."""
    key = f"{name} = "
    assert key in text, f"{key!r} not in {text!r}"
    token = text.split(key, 1)[1].split(" ", 1)[0].rstrip(".,:;")
    y = float(token)
    assert (math.isnan(x) and math.isnan(y)) or y == x, f"value {token!r} in {text!r} is not {x!r}"


def test_bad_real_parameters_and_inputs_before_initialization(new, md):
    """For EVERY Real parameter and input of the model description, in state Instantiated: NaN, -inf, +inf
    (where a max is declared), below min and above max are fmi2Error naming the variable and the value."""
    n = 0
    for v in real_vars(md):
        for label, x in bad_reals(v):
            _check_bad_real(new, v, label, x, S.INSTANTIATED)
            n += 1
    # NaN and -inf for every one; below min and above max where declared (no min where 0 is refused too)
    assert n >= 2 * len(real_vars(md))


def test_bad_tunable_parameters_and_inputs_during_the_run(new, md):
    """The same for tunable parameters and inputs in StepComplete (the model rebuilds its discretisation)."""
    vs = [v for v in real_vars(md) if v.causality == "input" or v.variability == "tunable"]
    assert vs
    for v in vs:
        for label, x in bad_reals(v) + ([("+inf", math.inf)] if v.max is None else []):
            _check_bad_real(new, v, label, x, S.STEP_COMPLETE)


def test_plus_inf_without_declared_max_is_refused_at_set(new, md):
    """+inf for every Real parameter/input without a declared max: above the implicit max (the largest double),
    so fmi2SetReal itself must return fmi2Error naming the variable, not a later call."""
    accepted = []
    for v in real_vars(md):
        if v.max is not None:
            continue
        i = new(S.INSTANTIATED)
        st = i.set_real(v.valueReference, math.inf)
        BAD["Real +inf without max"] += 1
        if st != ERROR:
            accepted.append(f"{v.name}: fmi2SetReal(+inf) returned {capi.STATUS_NAMES[st]}")
        else:
            expect(i, st, ERROR, "Real +inf without max", "fmi2SetReal", v.name, "inf", count=False)
    assert not accepted, "\n".join(accepted)


def enum_items(md, v):
    t = v.declaredType
    return sorted(int(it.value) for it in t.items)


def test_bad_integers_and_enumerations(new, md):
    """Every Integer and Enumeration parameter: below min, above max (declared or, for enumerations, no item),
    INT_MIN and INT_MAX where outside the range: fmi2Error naming the variable and the value."""
    n = 0
    for v in md.modelVariables:
        if v.type not in ("Integer", "Enumeration") or v.causality not in ("parameter", "input"):
            continue
        if v.type == "Enumeration":
            items = enum_items(md, v)
            bad = sorted({min(items) - 1, max(items) + 1, 0, -1, -2**31, 2**31 - 1} - set(items))
        else:
            lo = int(v.min) if v.min is not None else None
            hi = int(v.max) if v.max is not None else None
            bad = []
            if lo is not None and lo > -2**31:
                bad += [lo - 1, -2**31]
            if hi is not None and hi < 2**31 - 1:
                bad += [hi + 1, 2**31 - 1]
        assert bad, v.name
        for x in bad:
            i = new(S.INSTANTIATED)
            st = i.set_integer(v.valueReference, x)
            expect(i, st, ERROR, f"{v.type} out of range", "fmi2SetInteger", v.name, str(x))
            assert_in_error_state(i)
            n += 1
    assert n >= 8


def test_setting_what_cannot_be_set(new, md):
    """Outputs and calculated parameters never; fixed parameters not after initialization: fmi2Error naming the
    variable."""
    by = {v.name: v for v in md.modelVariables}
    cases = [(S.INSTANTIATED, "seat.acceleration"), (S.STEP_COMPLETE, "body.heave"),
             (S.INSTANTIATED, "tire.stiffness"), (S.STEP_COMPLETE, "body.mass"), (S.INIT, "vehicle.distance")]
    for state, name in cases:
        i = new(state)
        st = i.set_real(by[name].valueReference, 1.0)
        expect(i, st, ERROR, "not settable", "fmi2SetReal", name)
        assert_in_error_state(i)
    i = new(S.STEP_COMPLETE)
    st = i.set_integer(by["road.class"].valueReference, 2)
    expect(i, st, ERROR, "not settable", "fmi2SetInteger", "road.class")
    i = new(S.STEP_COMPLETE)
    st = i.set_boolean(by["tire.liftOff"].valueReference, 1)
    expect(i, st, ERROR, "not settable", "fmi2SetBoolean", "tire.liftOff")


# --------------------------------------------------------------------------------------------------------------
# stepping and experiment
# --------------------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("h,label", [(0.0, "0"), (-0.001, "-0.001"), (math.nan, "NaN"), (math.inf, "inf"),
                                     (-math.inf, "-inf"), (-5e-324, "-5e-324")])
def test_bad_step_sizes(new, h, label):
    i = new(S.STEP_COMPLETE)
    st = i.call("fmi2DoStep", i.time, h, 1)
    p = expect(i, st, ERROR, "bad step size", "fmi2DoStep")
    assert_names_value(p.text, "communicationStepSize", h)
    assert_in_error_state(i)


def test_huge_step_past_the_stop_time(new):
    """With a stop time, a step that ends after it is fmi2Error (fmi2SetupExperiment: "If the environment tries
    to compute past stopTime the FMU has to return fmi2Error"), promptly, also for a huge step."""
    for h in (1.5, 1e300, 1.0 + 1e-6):
        i = new()
        i.to_step_mode(stop=1.0)
        st = i.call("fmi2DoStep", 0.0, h, 1)
        expect(i, st, ERROR, "step past stop time", "fmi2DoStep", "stop time")
        assert_in_error_state(i)
    i = new()
    i.to_step_mode(stop=0.002)
    assert i.step(0.001) == OK and i.step(0.001) == OK  # exactly up to the stop time is fine


def test_huge_step_without_stop_time_returns(so_path, md):
    """A huge finite step (1e300 s) without a stop time: the FMU must return within seconds (fmi2Error or
    fmi2Discard with a message), not loop forever."""
    BAD["huge step"] += 1
    rc, out = run_isolated("""
        i = Instance(lib, guid); i.to_step_mode()
        st = i.call("fmi2DoStep", 0.0, 1e300, 1)
        print(json.dumps([st, [m.text for m in i.last]]))
    """, so_path, md.guid, timeout=5)
    assert rc != "timeout", "fmi2DoStep with a step of 1e300 s did not return within 5 s"
    st, msgs = json.loads(out.splitlines()[-1])
    assert st in (ERROR, DISCARD) and len(msgs) == 1


def test_communication_point_mismatch(new):
    for dt in (0.5, -0.001, 1e-6, math.nan, math.inf):
        i = new(S.STEP_COMPLETE)
        st = i.call("fmi2DoStep", i.time + dt, 0.001, 1)
        expect(i, st, ERROR, "currentCommunicationPoint mismatch", "fmi2DoStep", "currentCommunicationPoint")
        assert_in_error_state(i)


def test_bad_setup_experiment(new):
    cases = [((0, 0.0, math.nan, 0, 0.0), "startTime"), ((0, 0.0, math.inf, 0, 0.0), "startTime"),
             ((0, 0.0, 1.0, 1, 0.5), "stopTime"), ((0, 0.0, 0.0, 1, math.nan), "stopTime"),
             ((1, -1e-6, 0.0, 0, 0.0), "tolerance"), ((1, math.nan, 0.0, 0, 0.0), "tolerance")]
    for args, needle in cases:
        i = new()
        st = i.call("fmi2SetupExperiment", *args)
        expect(i, st, ERROR, "bad experiment", "fmi2SetupExperiment", needle)
        assert_in_error_state(i)


def test_unknown_log_category(new):
    i = new()
    st = i.call("fmi2SetDebugLogging", 1, 1, (C.c_char_p * 1)(b"logNoSuchThing"))
    expect(i, st, ERROR, "unknown log category", "fmi2SetDebugLogging", "logNoSuchThing")
    assert_in_error_state(i)


def test_status_the_fmu_cannot_provide_is_discard(new):
    """fmi2Get*Status for kinds that only make sense after fmi2Pending, and unknown kinds: fmi2Discard with one
    message; the instance state does not change (a step still works)."""
    cases = [("fmi2GetStatus", capi.DO_STEP_STATUS, C.c_int), ("fmi2GetStatus", capi.PENDING_STATUS, C.c_int),
             ("fmi2GetRealStatus", capi.DO_STEP_STATUS, C.c_double), ("fmi2GetRealStatus", 99, C.c_double),
             ("fmi2GetIntegerStatus", capi.DO_STEP_STATUS, C.c_int), ("fmi2GetBooleanStatus", -1, C.c_int),
             ("fmi2GetStringStatus", capi.PENDING_STATUS, C.c_char_p)]
    i = new(S.STEP_COMPLETE)
    for func, kind, ctype in cases:
        st = i.call(func, kind, C.byref(ctype()))
        expect(i, st, DISCARD, "status not provided", func)
        assert i.step(0.001) == OK
    t = C.c_double()
    assert i.call("fmi2GetRealStatus", capi.LAST_SUCCESSFUL_TIME, C.byref(t)) == OK
    assert t.value == pytest.approx(i.time, abs=1e-12)


def test_disabling_one_category_keeps_the_others(new):
    """FMI 2.0 fmi2SetDebugLogging: loggingOn applies to the categories listed; the others keep their setting."""
    i = new(S.STEP_COMPLETE)
    assert i.call("fmi2SetDebugLogging", 0, 1, (C.c_char_p * 1)(b"logEvents")) == OK
    st = i.call("fmi2GetStatus", capi.DO_STEP_STATUS, C.byref(C.c_int()))
    expect(i, st, DISCARD, "status not provided", "fmi2GetStatus")


# --------------------------------------------------------------------------------------------------------------
# instantiation
# --------------------------------------------------------------------------------------------------------------

def instantiate_raw(lib, name, guid, fmu_type=capi.CO_SIMULATION, callbacks="log", logging=1):
    msgs = []

    def log(env, inst, status, cat, fmt, msg):
        msgs.append((status, fmt.decode(), msg.decode()))

    keep = capi.LOGGER(log)
    if callbacks == "log":
        cb = capi.CallbackFunctions(keep, capi.ALLOCATE(), capi.FREE(), capi.STEP_FINISHED(), None)
        ptr = C.byref(cb)
    elif callbacks == "null logger":
        cb = capi.CallbackFunctions(capi.LOGGER(), capi.ALLOCATE(), capi.FREE(), capi.STEP_FINISHED(), None)
        ptr = C.byref(cb)
    else:
        cb, ptr = None, None
    c = lib.fmi2Instantiate(name, fmu_type, guid, None, ptr, 0, logging)
    return c, msgs, (keep, cb)


def test_instantiate_refusals(lib, md):
    """Wrong GUID, NULL GUID, NULL name, Model Exchange or an unknown fmuType: NULL, with one fmi2Error message
    naming the problem (when there is a logger)."""
    g = md.guid.encode()
    cases = [(b"i", b"{00000000-0000-0000-0000-000000000000}", capi.CO_SIMULATION, ["GUID", "{00000000"]),
             (b"i", g[:-1], capi.CO_SIMULATION, ["GUID"]),
             (b"i", None, capi.CO_SIMULATION, ["fmuGUID"]),
             (None, g, capi.CO_SIMULATION, ["instanceName"]),
             (b"i", g, capi.MODEL_EXCHANGE, ["fmi2ModelExchange"]),
             (b"i", g, 7, ["7"])]
    for name, guid, t, needles in cases:
        BAD["instantiate"] += 1
        c, msgs, _keep = instantiate_raw(lib, name, guid, t)
        assert not c, f"fmi2Instantiate({name}, {guid}, {t}) must return NULL"
        problems = [m for m in msgs if m[0] != OK]
        assert len(problems) == 1 and problems[0][0] == ERROR and problems[0][1] == "%s", msgs
        assert "fmi2Instantiate" in problems[0][2] and capi.one_sentence(problems[0][2]), problems
        for n in needles:
            assert n in problems[0][2], (n, problems)


def test_empty_instance_name_is_refused(lib, md):
    accepted = []
    for name in (b"", b"   ", b"\t"):
        BAD["instantiate"] += 1
        c, msgs, _keep = instantiate_raw(lib, name, md.guid.encode())
        if c:
            accepted.append(name)
            lib.fmi2FreeInstance(c)
        else:
            assert [m[0] for m in msgs if m[0] != OK] == [ERROR]
    assert not accepted, f"instantiated with instanceName {accepted}"


@pytest.mark.parametrize("callbacks", ["null logger", "null struct"])
def test_without_logger(lib, md, callbacks):
    """A NULL logger or a NULL callback struct (the FMU declares canNotUseMemoryManagementFunctions and needs no
    allocator): the FMU works, bad calls still return fmi2Error, and nothing crashes (there is nothing to log to)."""
    BAD["no logger"] += 1
    c, msgs, _keep = instantiate_raw(lib, b"silent", md.guid.encode(), callbacks=callbacks)
    assert c
    try:
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert lib.fmi2EnterInitializationMode(c) == OK
        assert lib.fmi2ExitInitializationMode(c) == OK
        assert lib.fmi2DoStep(c, 0.0, 0.001, 1) == OK
        BAD["no logger"] += 2
        assert lib.fmi2DoStep(c, 5.0, 0.001, 1) == ERROR
        assert lib.fmi2DoStep(c, 0.001, 0.001, 1) == ERROR  # state Error
        assert lib.fmi2Reset(c) == OK
    finally:
        lib.fmi2FreeInstance(c)


# --------------------------------------------------------------------------------------------------------------
# FMU states
# --------------------------------------------------------------------------------------------------------------

@pytest.fixture
def blob(new):
    i = new(S.STEP_COMPLETE)
    for _ in range(10):
        i.step(0.001)
    st, s = i.get_state()
    st2, b = i.serialize(s)
    assert st == OK and st2 == OK and b[:4] == b"F2CS"
    i.free_state(s)
    return b


def fix_crc(b: bytes) -> bytes:
    return b[:-4] + struct.pack("<I", zlib.crc32(b[:-4]) & 0xFFFFFFFF)


def _deserialize_bad(i, data, kind, *needles, full=True):
    """Refused with fmi2Error; `full`: then the whole Error-state check and a run, else just fmi2Reset."""
    st, s = i.deserialize(data)
    assert not s.value, "a refused deserialization must not hand out a state"
    expect(i, st, ERROR, kind, "fmi2DeSerializeFMUstate", *needles)
    if full:
        assert_in_error_state(i)
    else:
        assert i.call("fmi2DoStep", 0.0, 0.001, 1) == ERROR
        assert i.call("fmi2Reset") == OK


def test_deserialize_truncated(new, blob):
    n = len(blob)
    lengths = sorted({0, 1, 3, 4, 5, 8, 11, 12, 13, 15, 16, 17, 20, 40, 53, 54, 61, n // 2, n - 5, n - 4, n - 1})
    i = new()
    for k in lengths:
        _deserialize_bad(i, blob[:k], "deserialize truncated", str(k))


def test_deserialize_bit_flips(new, blob):
    """Single-bit flips across the whole blob (every bit of the header and the CRC, every 7th bit of the payload):
    all refused (magic, versions, GUID, length or CRC check)."""
    n = len(blob)
    glen = struct.unpack_from("<I", blob, 12)[0]
    header = 16 + glen + 8
    positions = [(p, b) for p in range(header) for b in range(8)]
    positions += [(p, (p * 3) % 8) for p in range(header, n - 4, 7)]
    positions += [(p, b) for p in range(n - 4, n) for b in range(8)]
    i = new()
    for k, (p, bit) in enumerate(positions):
        data = bytearray(blob)
        data[p] ^= 1 << bit
        _deserialize_bad(i, bytes(data), "deserialize bit flip", full=k % 100 == 0)
    assert len(positions) > 400


def test_deserialize_foreign_bytes(new, blob, fmu_path, md):
    import random

    r = random.Random(8608)
    xml = Path(fmu_path).read_bytes()[:2000]
    foreign = [bytes(len(blob)), b"\xff" * len(blob), bytes(r.randrange(256) for _ in range(len(blob))), xml,
               b"F2CS", b"F2CS" + bytes(200), b"F2CT" + blob[4:], blob + b"\x00", fix_crc(blob + b"\x00" * 4)]
    i = new()
    for data in foreign:
        _deserialize_bad(i, data, "deserialize foreign bytes")


def test_deserialize_other_version_and_other_fmu(new, blob):
    """A blob with another layout version, another version of the model's state, or of another FMU (another
    GUID), with a consistent CRC: refused with a sentence naming the version / the GUID."""
    i = new()
    assert struct.unpack_from("<II", blob, 4) == (4, 10)  # the layout's version; the model's (10: the run alone holds the raw heights)
    for v in (0, 1, 2, 3, 5, 0xFFFFFFFF):
        data = fix_crc(blob[:4] + struct.pack("<I", v) + blob[8:])
        _deserialize_bad(i, data, "deserialize other version", "format version", str(v))
    for v in (0, 1, 2, 3, 4, 5, 7, 9, 0xFFFFFFFF):
        data = fix_crc(blob[:8] + struct.pack("<I", v) + blob[12:])
        _deserialize_bad(i, data, "deserialize other model version", "the model's state in version", str(v))
    glen = struct.unpack_from("<I", blob, 12)[0]
    other = b"{11111111-2222-3333-4444-555555555555}"
    assert len(other) == glen
    data = fix_crc(blob[:16] + other + blob[16 + glen:])
    _deserialize_bad(i, data, "deserialize other FMU", "GUID", other.decode())
    # announced payload length larger / smaller than what is there
    for delta in (1, -1, 2**40):
        pl = struct.unpack_from("<Q", blob, 16 + glen)[0] + delta
        data = fix_crc(blob[:16 + glen] + struct.pack("<Q", pl) + blob[16 + glen + 8:])
        _deserialize_bad(i, data, "deserialize wrong length")


def test_a_good_blob_still_works_after_all_that(new, blob):
    i = new()
    st, s = i.deserialize(blob)
    assert st == OK and s.value
    assert i.call("fmi2SetFMUstate", s) == OK
    t = C.c_double()
    assert i.call("fmi2GetRealStatus", capi.LAST_SUCCESSFUL_TIME, C.byref(t)) == OK
    assert t.value == pytest.approx(0.011, abs=1e-12)
    i.time = t.value
    assert i.step(0.001) == OK
    assert i.free_state(s) == OK and not s.value


def test_serialize_into_a_too_small_buffer(new):
    i = new(S.STEP_COMPLETE)
    st, s = i.get_state()
    n = C.c_size_t()
    assert i.call("fmi2SerializedFMUstateSize", s, C.byref(n)) == OK
    buf = C.create_string_buffer(n.value)
    st = i.call("fmi2SerializeFMUstate", s, buf, n.value - 1)
    expect(i, st, ERROR, "serialize buffer too small", "fmi2SerializeFMUstate", str(n.value - 1), str(n.value))
    i.free_state(s)
    assert_in_error_state(i)


def test_freed_or_foreign_state_pointers(new):
    """A state freed through fmi2FreeFMUstate sets the caller's pointer to NULL; setting NULL is fmi2Error.
    (Dangling pointers are not passed: that would be undefined behaviour in any FMU.)"""
    i = new(S.STEP_COMPLETE)
    st, s = i.get_state()
    assert i.free_state(s) == OK and not s.value
    assert i.free_state(s) == OK  # freeing an already NULL state: nothing to do
    st = i.call("fmi2SetFMUstate", s)
    expect(i, st, ERROR, "NULL state", "fmi2SetFMUstate", "FMUstate")


def test_crc_consistent_state_with_invalid_parameters_is_refused(so_path, md):
    """What a buggy or hostile writer produces: a serialized state whose framing and CRC-32 are right but whose
    parameters break the model's rules (every copy of the value replaced). fmi2DeSerializeFMUstate must refuse it
    with fmi2Error (as fmi2SetReal refuses the same values), promptly. Run in a subprocess with a timeout (one
    case hangs the FMU today)."""
    by = {v.name: v for v in md.modelVariables}
    cases = [(n, float(by[n].start), x) for n, xs in (("body.mass", (math.nan, -1.0, 0.0)),
                                                       ("suspension.front.damping", (math.nan, -1.0)),
                                                       ("solver.internalStep", (-1.0, 0.0))) for x in xs]
    BAD["deserialize CRC-consistent invalid state"] += len(cases)
    rc, out = run_isolated(f"""
        import math
        i = Instance(lib, guid); i.to_step_mode()
        for _ in range(10): i.step(0.001)
        st, s = i.get_state(); st, blob = i.serialize(s)
        for name, old, new in {cases!r}:
            o = struct.pack('<d', old)
            assert blob.count(o) >= 1, name
            b = blob[:12] + blob[12:].replace(o, struct.pack('<d', new))
            b = b[:-4] + struct.pack('<I', zlib.crc32(b[:-4]))
            i.call("fmi2Reset")
            st, s2 = i.deserialize(b)
            res = [name, new, st, [m.text for m in i.last]]
            if st == 0:
                res.append(i.call("fmi2SetFMUstate", s2))
                print(json.dumps(res), flush=True)
                res.append(i.call("fmi2DoStep", 0.01, 0.001, 1))
                res.append(i.get_real(106)[1][0])
            print(json.dumps(res), flush=True)
    """.replace("nan", "float('nan')"), so_path, md.guid, timeout=10)
    assert rc != "timeout", "a CRC-consistent FMU state with an invalid parameter made the FMU hang (> 10 s)"
    assert rc == 0, out[-2000:]
    results = [json.loads(line) for line in out.splitlines() if line.startswith("[")]
    accepted = [r for r in results if r[2] != ERROR]
    assert not accepted, "\n".join(map(str, accepted))


def test_source_state_table_matches_the_standard_in_unreachable_states_too():
    """The states StepInProgress, StepFailed and StepCanceled cannot be reached from outside, so the calls above
    cannot test them: compare the layer's table (crates/fmi-cs/src/fmi2/state_table.rs, parsed) with fmi2_states.py for every
    state but Fatal."""
    src = (HERE.parents[1] / "crates" / "fmi-cs" / "src" / "fmi2" / "state_table.rs").read_text()
    consts = {"INST": S.INSTANTIATED, "INIT": S.INIT, "DONE": S.STEP_COMPLETE, "PROG": S.IN_PROGRESS,
              "FAIL": S.FAILED, "CANC": S.CANCELED, "TERM": S.TERMINATED, "ERR": S.ERROR, "FATAL": "Fatal"}
    groups = {}
    for name, expr in re.findall(r"const (\w+): u16 = ([A-Z_ |]+);", src):
        groups[name] = set().union(*({consts[t]} if t in consts else groups[t] for t in expr.replace(" ", "").split("|")))
    table = {}
    for func, expr in re.findall(r'\w+ = "(fmi2\w+)": ([A-Z_ |]+),', src):
        table[func] = set().union(*({consts[t]} if t in consts else groups[t] for t in expr.replace(" ", "").split("|")))
    assert set(table) == set(S.ALLOWED), set(table) ^ set(S.ALLOWED)
    diffs = [f"{f}: source {sorted(table[f] - {'Fatal'})}, standard {sorted(S.ALLOWED[f])}"
             for f in S.ALLOWED if table[f] - {"Fatal"} != S.ALLOWED[f]]
    assert not diffs, "\n".join(diffs)
