"""Random sequences of FMI 3.0 calls, legal and not, on build/fmi3/VehicleRide.fmu through fmpy's `FMU3Slave`,
each status checked against a model of the standard's Co-Simulation state machine kept here (without event mode).

The model, from the FMI 3.0 text ("State Machine and Semantics", "Status Returned by Functions"):
* Instantiated --fmi3EnterInitializationMode--> Initialization Mode --fmi3ExitInitializationMode--> Step Mode
  --fmi3Terminate--> Terminated; fmi3Reset from any of them --> Instantiated;
* fmi3DoStep only in Step Mode, from the FMU's current time, with a finite step > 0 that ends by the stop time;
* values are read in Initialization Mode, Step Mode and Terminated (reads in Instantiated are left out: the
  standard's table and its list of allowed calls differ there); inputs are set in Instantiated, Initialization
  Mode and Step Mode, fixed parameters only before Step Mode, and a value outside its range is refused;
* FMU states are got, set, serialized and deserialized in any of these states, and setting one restores its state
  of the machine; damaged bytes are refused;
* any call that returns fmi3Error leaves the instance in Terminated, with exactly one logged error sentence.

The sequences run in a subprocess (this file run as a script), so a crash of the FMU fails the test instead of
killing pytest, and a hang is caught by the timeout. Reproducible: a fixed seed. The counts are printed.
"""

from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))

SEQUENCES = 200
CALLS_PER_SEQUENCE = 60
SEED = 20261225
TIMEOUT_S = 300
STOP = 10.0
LEGAL_SHARE = 0.95

INST, INIT, STEP, TERM = "Instantiated", "InitializationMode", "StepMode", "Terminated"


def test_random_fmi3_call_sequences(fmu3_path):
    env = dict(os.environ, PYTHONHASHSEED="0")
    try:
        r = subprocess.run([sys.executable, str(Path(__file__).resolve()), str(fmu3_path)], capture_output=True,
                           text=True, timeout=TIMEOUT_S, env=env)
    except subprocess.TimeoutExpired as e:  # a hang in the FMU
        raise AssertionError(f"the random call sequences did not finish within {TIMEOUT_S} s (hang?):\n"
                             f"{(e.stdout or b'')[-3000:]!r}")
    assert r.returncode == 0, (f"random call sequences failed (exit {r.returncode}; a negative code is a crash "
                               f"signal):\n{r.stdout[-6000:]}\n{r.stderr[-6000:]}")
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    print(f"\ntest_fmi3_random_calls: {stats}")
    assert stats["sequences"] == SEQUENCES and stats["refused"] > 200 and stats["steps"] > 500
    assert all(n > 0 for n in stats["by_call"].values()), stats["by_call"]


# ==============================================================================================================
# the machine (runs in the subprocess)
# ==============================================================================================================


class Machine:
    def __init__(self, unzipdir, md, rng: random.Random, stats: dict):
        from slave3 import Slave3

        self.s = Slave3(unzipdir, md, name="random", logging=False)
        self.rng, self.stats = rng, stats
        self.state, self.time = INST, 0.0
        self.held: list[tuple[object, str, float]] = []  # (FMU state, machine state, time)

    # --- the calls: each returns (the model's verdict: success?, the state on success, the call) or None --------

    def enter_init(self):
        return self.state == INST, INIT, lambda: self.s.fmu.enterInitializationMode(startTime=0.0, stopTime=STOP)

    def exit_init(self):
        return self.state == INIT, STEP, self.s.fmu.exitInitializationMode

    def do_step(self):
        kind = self.rng.choice(["good", "good", "good", "bad size", "wrong point", "past stop"])
        h = {"good": self.rng.choice([1e-3, 0.0137, 0.05]), "bad size": self.rng.choice([0.0, -0.01, math.nan]),
             "wrong point": 0.01, "past stop": STOP}[kind]
        t = self.time + 0.5 if kind == "wrong point" else self.time
        ok = self.state == STEP and kind not in ("bad size", "wrong point") and t + h <= STOP
        if ok:
            self.after = lambda: setattr(self, "time", t + h)
        return ok, STEP, lambda: self.s.fmu.doStep(t, h)

    def terminate(self):
        return self.state == STEP, TERM, self.s.fmu.terminate

    def reset(self):
        self.after = lambda: setattr(self, "time", 0.0)
        return True, INST, self.s.fmu.reset

    def get(self):
        if self.state == INST:
            return None

        def read():
            values = self.s.floats(["body.heave", "tire.front.load", "comfort.seat.aw"])
            assert all(math.isfinite(x) for x in values), values

        return True, self.state, read

    def set_input(self):
        good = self.rng.random() < 0.7
        x = self.rng.uniform(0.0, 40.0) if good else self.rng.choice([-1.0, 151.0])
        return good and self.state in (INST, INIT, STEP), self.state, lambda: self.s.set("vehicle.speed", x)

    def set_fixed(self):
        seed = self.rng.randint(1, 1000)
        return self.state in (INST, INIT), self.state, lambda: self.s.set("road.seed", seed)

    def get_state(self):
        machine, time = self.state, self.time
        return True, self.state, lambda: self.held.append((self.s.fmu.getFMUState(), machine, time))

    def set_state(self):
        if not self.held:
            return None
        state, machine, time = self.rng.choice(self.held)
        self.after = lambda: setattr(self, "time", time)
        return True, machine, lambda: self.s.fmu.setFMUState(state)

    def serialize_round_trip(self):
        if not self.held:
            return None
        state, machine, time = self.rng.choice(self.held)
        damaged = self.rng.random() < 0.3

        def round_trip():
            data = self.s.fmu.serializeFMUState(state)
            restored = self.s.fmu.deserializeFMUState(data[: len(data) // 2] if damaged else data)
            self.held.append((restored, machine, time))

        return not damaged, self.state, round_trip

    # Call → weight: steps most often, Reset and Terminate seldom, so sequences run a while in step mode.
    CALLS = {"enter_init": 2, "exit_init": 2, "do_step": 12, "terminate": 1, "reset": 1, "get": 3, "set_input": 3,
             "set_fixed": 2, "get_state": 1, "set_state": 1, "serialize_round_trip": 1}

    def run(self, n: int):
        from slave3 import ERROR, FMICallException

        for _ in range(n):
            # Mostly calls the model lets pass, so the sequences get far into step mode; the rest at random.
            legal_only = self.rng.random() < LEGAL_SHARE
            for _ in range(20):
                (name,) = self.rng.choices(list(self.CALLS), weights=list(self.CALLS.values()))
                self.after = None
                plan = getattr(self, name)()
                if plan is not None and (plan[0] or not legal_only):
                    break
            if plan is None:
                continue
            ok, to, call = plan
            before, where = len(self.s.messages), self.state
            try:
                call()
            except FMICallException as e:
                assert e.status == ERROR, f"{name} in {where}: {e}"
                assert not ok, f"{name} in {where} refused, the model expected success: {self.s.messages[before:]}"
                assert len(self.s.errors_since(before)) == 1, (name, where, self.s.messages[before:])
                self.state = TERM
                self.stats["refused"] += 1
            else:
                assert ok, f"{name} in {where} succeeded, the model expected fmi3Error"
                assert self.s.errors_since(before) == [], (name, where, self.s.messages[before:])
                self.state = to
                if self.after is not None:
                    self.after()
                self.stats["steps"] += name == "do_step"
            self.stats["by_call"][name] = self.stats["by_call"].get(name, 0) + 1
            self.stats["calls"] += 1

    def free(self):
        for state, _, _ in self.held:
            self.s.fmu.freeFMUState(state)
        self.s.free()


def main(fmu: str) -> None:
    import fmpy

    md = fmpy.read_model_description(fmu, validate=False)
    unzipdir = tempfile.mkdtemp(prefix="fmi3-random-")
    fmpy.extract(fmu, unzipdir)
    rng = random.Random(SEED)
    stats = {"sequences": 0, "calls": 0, "refused": 0, "steps": 0, "by_call": {}}
    for _ in range(SEQUENCES):
        m = Machine(unzipdir, md, rng, stats)
        try:
            m.run(CALLS_PER_SEQUENCE)
        finally:
            m.free()
        stats["sequences"] += 1
    print(json.dumps(stats))


if __name__ == "__main__":
    main(sys.argv[1])
