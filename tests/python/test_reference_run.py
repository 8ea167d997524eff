"""The FMU's results are pinned bit for bit to a reference run (issue #12: moving the FMI layer into its own
crate changes no result).

tests/python/data/reference_run.csv holds every Real output of two fixed fmpy runs (default Spectral road and
the Harmonic road at 90 km/h with a stiffer front spring, 5 s, 10 ms communication steps, every 50th point) as
the hex of their IEEE 754 bits. It was written from the FMU built before the move (commit fdd869d) with

    .venv/bin/python tests/python/test_reference_run.py --write build/VehicleRide.fmu

A deliberate change of the physics or of an output rewrites it the same way, and says so in its commit.
"""

from __future__ import annotations

import struct
import sys
from pathlib import Path

import numpy as np

DATA = Path(__file__).resolve().parent / "data" / "reference_run.csv"
RUNS = {
    "default": {},
    "harmonic": {"road.generator": 2, "vehicle.speed": 25.0, "suspension.front.stiffness": 30000.0},
}
STOP, STEP, EVERY = 5.0, 0.01, 50


def _hex(x: float) -> str:
    return struct.pack(">d", float(x)).hex()


def _runs(fmu: str, model_description) -> dict[str, tuple[list[str], np.ndarray]]:
    import fmpy

    names = [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    out = {}
    for label, start in RUNS.items():
        res = fmpy.simulate_fmu(fmu, model_description=model_description, fmi_type="CoSimulation",
                                start_values=start, output=names, stop_time=STOP, output_interval=STEP)
        out[label] = (names, res[::EVERY])
    return out


def _rows(runs) -> list[str]:
    rows = []
    for label, (names, res) in runs.items():
        for r in res:
            for n in names:
                rows.append(f"{label},{_hex(r['time'])},{n},{_hex(r[n])}")
    return rows


def test_results_are_bit_identical_to_the_reference_run(unzipdir, model_description):
    expected = DATA.read_text().splitlines()[1:]
    got = _rows(_runs(str(unzipdir), model_description))
    assert len(got) == len(expected), f"{len(got)} values, the reference has {len(expected)}"
    differ = [(e, g) for e, g in zip(expected, got) if e != g]
    assert not differ, f"{len(differ)} of {len(got)} values differ from the reference; first: {differ[0]}"


if __name__ == "__main__" and sys.argv[1:2] == ["--write"]:
    import fmpy

    fmu = sys.argv[2]
    rows = _rows(_runs(fmu, fmpy.read_model_description(fmu, validate=False)))
    DATA.write_text("run,time_bits,variable,value_bits\n" + "\n".join(rows) + "\n")
    print(f"wrote {len(rows)} values to {DATA}")
