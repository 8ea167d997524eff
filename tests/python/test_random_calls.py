"""Random sequences of FMI calls with random (also bad) arguments on the real FMU, driven by a hypothesis
RuleBasedStateMachine over ctypes (capi.py).

The machine keeps its own model of the FMU — the state of the FMI 2.0 Co-Simulation state machine
(fmi2_states.py, written from the standard), the time, the stop time and the FMU states it holds — and after
every call checks the returned status against it. Invariants: no crash, no hang, statuses consistent with the
model, finite outputs after every successful step.

The whole machine runs in a subprocess (this file run as a script), so a crash of the FMU fails the test instead
of killing pytest, and a hang is caught by the timeout. Reproducible: derandomize=True, no example database.
The number of sequences and calls is printed ("test_random_calls: ...").
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

MAX_EXAMPLES = 300
STEPS_PER_SEQUENCE = 60
TIMEOUT_S = 150


# ==============================================================================================================
# the test (runs the machine below in a subprocess)
# ==============================================================================================================

def test_random_call_sequences(request, fmu_path, tmp_path, model_description):
    import capi

    so = capi.extract_so(fmu_path, tmp_path)
    env = dict(os.environ, PYTHONHASHSEED="0")
    try:
        r = subprocess.run([sys.executable, str(Path(__file__).resolve()), str(so), str(fmu_path)],
                           capture_output=True, text=True, timeout=TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired as e:  # a hang in the FMU
        raise AssertionError(f"the random call sequences did not finish within {TIMEOUT_S} s (hang?):\n"
                             f"{(e.stdout or b'')[-3000:]!r}")
    assert r.returncode == 0, (f"random call sequences failed (exit {r.returncode}; a negative code is a crash "
                               f"signal):\n{r.stdout[-6000:]}\n{r.stderr[-6000:]}")
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    line = (f"test_random_calls: {stats['sequences']} sequences, {stats['calls']} FMI calls "
            f"({stats['bad_calls']} refused as expected), {stats['steps']} successful steps")
    tr = request.config.pluginmanager.get_plugin("terminalreporter")
    capman = request.config.pluginmanager.get_plugin("capturemanager")
    print(line)
    if tr is not None and capman is not None:
        with capman.global_and_fixture_disabled():
            tr.write_line("")
            tr.write_line(line)
    assert stats["sequences"] >= MAX_EXAMPLES // 2 and stats["steps"] > 0


# ==============================================================================================================
# the machine (only imported when run as a script)
# ==============================================================================================================

def build_machine(so_path, fmu_path):
    import ctypes as C

    import fmpy
    from hypothesis import strategies as st
    from hypothesis.stateful import (RuleBasedStateMachine, invariant, precondition, rule)

    import capi
    import fmi2_states as S
    from capi import DISCARD, ERROR, OK, WARNING, Instance, reals, vrs

    md = fmpy.read_model_description(str(fmu_path), validate=False)
    lib = capi.load(so_path)
    stats = {"sequences": 0, "calls": 0, "bad_calls": 0, "steps": 0}

    variables = [v for v in md.modelVariables]
    real_settable = [v for v in variables if v.type == "Real" and v.causality in ("parameter", "input")]
    real_outputs = [v.valueReference for v in variables if v.type == "Real" and v.causality == "output"]
    all_real = sorted({v.valueReference for v in variables if v.type == "Real"})
    int_vars = [v for v in variables if v.type in ("Integer", "Enumeration") and v.causality == "parameter"]

    def settable(v, state):
        if v.causality not in ("parameter", "input"):
            return False
        if v.causality == "input":
            return state in (S.INSTANTIATED, S.INIT, S.STEP_COMPLETE)
        if state in (S.INSTANTIATED, S.INIT):
            return (v.initial or "exact") == "exact"
        return state == S.STEP_COMPLETE and v.variability == "tunable"

    def in_range(v, x):
        if math.isnan(x):
            return False
        # without min/max the bounds are the largest finite doubles (FMI 2.0, ScalarVariable attributes)
        lo = -sys.float_info.max if v.min is None else float(v.min)
        hi = sys.float_info.max if v.max is None else float(v.max)
        return lo <= x <= hi

    def tol(t):
        return 1e-9 * max(1.0, abs(t))

    class FMICalls(RuleBasedStateMachine):
        def __init__(self):
            super().__init__()
            stats["sequences"] += 1
            self.i = Instance(lib, md.guid, name="random", logging=False)
            self.state = S.INSTANTIATED
            self.time = 0.0
            self.start = 0.0
            self.stop = None
            self.pending_stop = None  # set by fmi2SetupExperiment, active from initialization
            self.held = []  # [c_void_p, (state, time, stop)]
            self.stepped = False

        # -- bookkeeping -------------------------------------------------------------------------------------

        def call(self, func, *args, expect, allowed_statuses=None):
            """Calls func; `expect` is the status when the state allows the call."""
            stats["calls"] += 1
            st = self.i.call(func, *args)
            want = expect if S.allowed(func, self.state) else ERROR
            ok = (st in allowed_statuses) if (allowed_statuses and want in allowed_statuses) else st == want
            assert ok, (f"{func} in model state {self.state}: got {capi.STATUS_NAMES[st]}, expected "
                        f"{capi.STATUS_NAMES[want]}; log {[m.text for m in self.i.last]}")
            if st == ERROR:
                stats["bad_calls"] += 1
                self.state = S.ERROR
            elif st == DISCARD:
                stats["bad_calls"] += 1
            return st, want

        def teardown(self):
            for s, _ in self.held:
                if s.value:
                    assert lib.fmi2FreeFMUstate(None, C.byref(s)) == OK
            self.i.free()

        # -- lifecycle ---------------------------------------------------------------------------------------

        @rule(start=st.sampled_from([0.0, 0.0, 0.5, math.nan]),
              stop=st.sampled_from([None, None, 0.05, 0.52, -1.0]),
              tolerance=st.sampled_from([None, 1e-6, -1.0]))
        def setup_experiment(self, start, stop, tolerance):
            good = (math.isfinite(start) and (stop is None or stop >= start)
                    and (tolerance is None or tolerance > 0))
            st, _ = self.call("fmi2SetupExperiment", tolerance is not None, tolerance or 0.0, start,
                              stop is not None, stop or 0.0, expect=OK if good else ERROR)
            if st == OK:
                self.start, self.pending_stop = start, stop

        @rule()
        def enter_initialization_mode(self):
            st, _ = self.call("fmi2EnterInitializationMode", expect=OK)
            if st == OK:
                self.state = S.INIT

        @rule()
        def exit_initialization_mode(self):
            st, _ = self.call("fmi2ExitInitializationMode", expect=OK)
            if st == OK:
                self.state = S.STEP_COMPLETE
                self.time = self.start
                self.stop = self.pending_stop

        @rule()
        def terminate(self):
            st, _ = self.call("fmi2Terminate", expect=OK)
            if st == OK:
                self.state = S.TERMINATED

        @rule()
        def reset(self):
            st, _ = self.call("fmi2Reset", expect=OK)
            if st == OK:
                self.state, self.time, self.start, self.stop, self.pending_stop = S.INSTANTIATED, 0.0, 0.0, None, None
                self.stepped = False

        @rule(h=st.sampled_from([0.001, 0.001, 0.002, 0.0005, 0.01, 0.0, -0.001, math.nan, math.inf]),
              offset=st.sampled_from([0.0, 0.0, 0.0, 0.0, 1e-12, 0.5, -0.001, math.nan]))
        def do_step(self, h, offset):
            t = self.time + offset
            good = (math.isfinite(h) and h > 0 and math.isfinite(offset) and abs(offset) <= tol(self.time)
                    and (self.stop is None or t + h <= self.stop + tol(self.stop)))
            st, want = self.call("fmi2DoStep", t, h, 1, expect=OK if good else ERROR,
                                 allowed_statuses=(OK, WARNING))
            if st in (OK, WARNING):
                self.time = t + h
                self.stepped = True
                stats["steps"] += 1
                s2, ys = self.i.get_real(*real_outputs)
                assert s2 == OK and capi.finite(ys), ("non-finite outputs after a step", ys)

        # -- the usual path (so that random sequences also get far into a run) -------------------------------

        @precondition(lambda self: self.state == S.INSTANTIATED)
        @rule(stop=st.sampled_from([None, None, 0.05]))
        def initialize(self, stop):
            self.setup_experiment(0.0, stop, None)
            self.enter_initialization_mode()
            self.exit_initialization_mode()

        @precondition(lambda self: self.state == S.STEP_COMPLETE)
        @rule(n=st.integers(1, 20))
        def good_steps(self, n):
            for _ in range(n):
                if self.stop is not None and self.time + 0.001 > self.stop + tol(self.stop):
                    break
                self.do_step(0.001, 0.0)

        @precondition(lambda self: self.state == S.ERROR)
        @rule()
        def recover(self):
            self.reset()

        # -- values ------------------------------------------------------------------------------------------

        @rule(v=st.sampled_from(real_settable),
              kind=st.sampled_from(["start", "start", "nan", "-inf", "+inf", "below", "above", "speed"]),
              u=st.floats(0.0, 50.0))
        def set_real(self, v, kind, u):
            if kind == "start":
                x = float(v.start)
            elif kind == "nan":
                x = math.nan
            elif kind == "-inf":
                x = -math.inf
            elif kind == "+inf":
                if v.max is None:
                    return  # FMU bug for some variables, see test_abuse.py: not generated here
                x = math.inf
            elif kind == "below":
                if v.min is None:
                    return
                x = math.nextafter(float(v.min), -math.inf)
            elif kind == "above":
                if v.max is None:
                    return
                x = math.nextafter(float(v.max), math.inf)
            else:
                if v.name != "vehicle.speed":
                    return
                x = u
            ok = settable(v, self.state) and in_range(v, x)
            self.call("fmi2SetReal", vrs(v.valueReference), 1, reals(x), expect=OK if ok else ERROR)

        @rule(v=st.sampled_from(int_vars), delta=st.sampled_from([0, 0, 1, -1, 1000, -(2**31)]))
        def set_integer(self, v, delta):
            x = max(-(2**31), min(2**31 - 1, int(v.start) + delta))
            if v.type == "Enumeration":
                valid = x in {int(it.value) for it in v.declaredType.items}
            else:
                valid = (v.min is None or x >= int(v.min)) and (v.max is None or x <= int(v.max))
            ok = settable(v, self.state) and valid
            self.call("fmi2SetInteger", vrs(v.valueReference), 1, capi.ints(x), expect=OK if ok else ERROR)

        @rule(refs=st.lists(st.sampled_from(all_real + [0, 99, 4242, 2**32 - 1]), min_size=0, max_size=6))
        def get_real(self, refs):
            known = all(r in all_real for r in refs)
            out = (C.c_double * max(1, len(refs)))()
            self.call("fmi2GetReal", vrs(*refs) if refs else None, len(refs), out if refs else None,
                      expect=OK if known else ERROR)

        @rule(func=st.sampled_from(list(capi.INSTANCE_FUNCTIONS)),
              array=st.sampled_from(["fmi2GetReal", "fmi2GetInteger", "fmi2SetReal", "fmi2SetBoolean"]),
              which=st.sampled_from(["NULL instance", "NULL array"]))
        def null_pointers(self, func, array, which):
            if which == "NULL array":
                self.call(array, None, 1, None, expect=ERROR)
                return
            stats["calls"] += 1
            stats["bad_calls"] += 1
            f = getattr(lib, func)
            args = [None if t in (capi.P, C.c_void_p) else 0.0 if t is C.c_double else 0
                    for t in f.argtypes[1:]]
            r = f(None, *args)
            if func != "fmi2FreeInstance":
                assert r == ERROR, (func, r)

        @rule(kind=st.sampled_from([0, 1, 2, 3, 17]))
        def get_real_status(self, kind):
            expect = OK if kind == capi.LAST_SUCCESSFUL_TIME else DISCARD
            st, _ = self.call("fmi2GetRealStatus", kind, C.byref(C.c_double()), expect=expect)

        # -- FMU states --------------------------------------------------------------------------------------

        @rule()
        def get_state(self):
            s = C.c_void_p()
            st, _ = self.call("fmi2GetFMUstate", C.byref(s), expect=OK)
            if st == OK:
                self.held.append((s, (self.state, self.time, self.stop, self.start, self.pending_stop)))
            else:
                assert not s.value

        @precondition(lambda self: self.held)
        @rule(k=st.integers(0, 1000))
        def set_state(self, k):
            s, snap = self.held[k % len(self.held)]
            st, _ = self.call("fmi2SetFMUstate", s, expect=OK)
            if st == OK:
                self.state, self.time, self.stop, self.start, self.pending_stop = snap

        @precondition(lambda self: self.held)
        @rule(k=st.integers(0, 1000))
        def free_state(self, k):
            s, _ = self.held.pop(k % len(self.held))
            st, _ = self.call("fmi2FreeFMUstate", C.byref(s), expect=OK)
            if st != OK:
                lib.fmi2FreeFMUstate(None, C.byref(s))
            assert not s.value

        @precondition(lambda self: self.held)
        @rule(k=st.integers(0, 1000), damage=st.sampled_from(["none", "none", "truncate", "flip", "junk"]),
              where=st.integers(0, 10**6))
        def serialize_roundtrip(self, k, damage, where):
            s, snap = self.held[k % len(self.held)]
            n = C.c_size_t()
            st, _ = self.call("fmi2SerializedFMUstateSize", s, C.byref(n), expect=OK)
            if st != OK:
                return
            buf = C.create_string_buffer(n.value)
            st, _ = self.call("fmi2SerializeFMUstate", s, buf, n.value, expect=OK)
            if st != OK:
                return
            data = bytearray(buf.raw)
            if damage == "truncate":
                data = data[:where % len(data)]
            elif damage == "flip":
                data[where % len(data)] ^= 1 << (where % 8)
            elif damage == "junk":
                data = bytearray((where * 7 + j) % 256 for j in range(len(data)))
            s2 = C.c_void_p()
            src = C.create_string_buffer(bytes(data), len(data)) if data else None
            st, _ = self.call("fmi2DeSerializeFMUstate", src, len(data), C.byref(s2),
                              expect=OK if damage == "none" else ERROR)
            if st == OK:
                self.held.append((s2, snap))
            else:
                assert not s2.value

        # -- invariants --------------------------------------------------------------------------------------

        @invariant()
        def time_is_what_the_model_says(self):
            if self.state in (S.STEP_COMPLETE, S.TERMINATED):
                t = C.c_double()
                stats["calls"] += 1
                assert self.i.call("fmi2GetRealStatus", capi.LAST_SUCCESSFUL_TIME, C.byref(t)) == OK
                assert abs(t.value - self.time) <= tol(self.time), (t.value, self.time)

    return FMICalls, stats


def main(argv):
    from hypothesis import HealthCheck, settings
    from hypothesis.stateful import run_state_machine_as_test

    Machine, stats = build_machine(argv[1], argv[2])
    run_state_machine_as_test(Machine, settings=settings(
        max_examples=MAX_EXAMPLES, stateful_step_count=STEPS_PER_SEQUENCE, derandomize=True, database=None,
        deadline=None, print_blob=False, suppress_health_check=list(HealthCheck)))
    print(json.dumps(stats))


if __name__ == "__main__":
    main(sys.argv)
