"""Run one bad-parameter case in its own process (called by test_fmu.py::test_bad_parameter_gives_error).

argv[1]: JSON {"unzipdir", "start": {name: value} before initialization, "step_inputs": {name: value} in step mode}.
Prints one JSON line: {"error": {"function", "status"} | null, "messages": [[status, category, message]...],
"after": "ok" | description}. "after" checks that the instance can still be freed and that a fresh instance in the
same process still simulates.
"""

import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import fmpy  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402

from slave import Slave  # noqa: E402


def main():
    case = json.loads(sys.argv[1])
    md = fmpy.read_model_description(case["unzipdir"], validate=False)
    s = Slave(case["unzipdir"], md, name="abuse", logging=True)
    error = None
    try:
        s.initialize(case["start"])
        for _ in range(10):
            s.step(0.001)
        for k, v in case["step_inputs"].items():
            s.set(k, v)
        for _ in range(10):
            s.step(0.001)
    except FMICallException as e:
        error = {"function": e.function, "status": e.status}
    after = "ok"
    try:
        s.fmu.freeInstance()  # allowed in every state, also after fmi2Error
    except Exception as e:  # pragma: no cover
        after = f"freeInstance failed: {e!r}"
    if after == "ok":
        try:
            t = Slave(case["unzipdir"], md, name="fresh", logging=False)
            t.initialize({})
            for _ in range(10):
                t.step(0.001)
            if not math.isfinite(t.get("seat.acceleration")):
                after = "fresh instance gives non-finite output"
            t.free()
        except Exception as e:
            after = f"fresh instance failed: {e!r}"
    print(json.dumps({"error": error, "messages": s.messages, "after": after}))


if __name__ == "__main__":
    main()
