"""Direct fmpy answers for the browser tests (no server involved): reads one JSON request on stdin, prints JSON.

{"startValues": {...}, "stopTime": s, "outputInterval": s}  → the last row of every output of fmpy.simulate_fmu
{"refuse": {name: value}}                                      → the sentences the FMU logs when refusing it
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path

import fmpy

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "python"))
from slave import FMICallException, instantiate_slave  # noqa: E402


def main():
    req = json.load(sys.stdin)
    fmu = os.environ.get("VEHICLE_RIDE_FMU") or str(ROOT / "build" / "VehicleRide.fmu")
    md = fmpy.read_model_description(fmu, validate=False)
    if "refuse" in req:
        with tempfile.TemporaryDirectory() as d:
            fmpy.extract(fmu, d)
            s = instantiate_slave(d, md, name="reference")
            try:
                s.initialize(req["refuse"])
            except FMICallException:
                pass
            msgs = s.error_messages()
            s.free()
        print(json.dumps({"messages": msgs}))
        return
    outs = [v.name for v in md.modelVariables if v.causality == "output"]
    r = fmpy.simulate_fmu(fmu, fmi_type="CoSimulation", start_values=req["startValues"], stop_time=req["stopTime"],
                          output_interval=req["outputInterval"], output=outs)
    print(json.dumps({"rows": len(r), "last": {n: float(r[n][-1]) for n in outs},
                      "reaction": [i.name for i in next(v for v in md.modelVariables
                                                         if v.name == "comfort.reaction").declaredType.items]}))


if __name__ == "__main__":
    main()
