#!/usr/bin/env python3
"""Memory over many fmpy runs in one process: fmpy's simulate_fmu loads the FMU's library before each run and
unloads it after, so whatever the library kept past its unload would add up run after run.

  .venv/bin/python scripts/bench-unload.py [--runs 200] [--fmu build/VehicleRide.fmu] [--generator Spectral]

`study.runner.run_one` (the FMU extracted once; a 40 s drive at 60 km/h, seat acceleration through the run
statistics), RUNS times; printed (never asserted): the resident set after the first run and every 50th, and the
growth per run after the first. The segment store's bound is whatever VEHICLE_RIDE_ROAD_CACHE_MIB says.
"""

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from study.runner import RunSpec, run_one  # noqa: E402

MIB = 1 << 20


def rss_mib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096 / MIB


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", default=str(ROOT / "build" / "VehicleRide.fmu"))
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--generator", default="Spectral", choices=["Spectral", "Harmonic"])
    args = ap.parse_args()
    values = {"vehicle.speed": 60 / 3.6, "road.seed": 1, "road.generator": {"Spectral": 1, "Harmonic": 2}[args.generator]}
    spec = RunSpec.make("unload", values, duration=40.0, settle=5.0, outputs=("seat.acceleration",),
                        keep_series=False)
    first = None
    for i in range(1, args.runs + 1):
        r = run_one(spec, args.fmu)
        if not r["ok"]:
            sys.exit(f"run {i} failed: {r['error']}")
        if i == 1:
            first = rss_mib()
        if i == 1 or i % 50 == 0 or i == args.runs:
            print(f"run {i:4d}: RSS {rss_mib():7.1f} MiB", flush=True)
    per_run = (rss_mib() - first) / max(args.runs - 1, 1)
    print(f"{args.runs} runs of {Path(args.fmu).name} on the {args.generator} road: RSS {first:.1f} -> "
          f"{rss_mib():.1f} MiB, {per_run:.3f} MiB per run after the first")


if __name__ == "__main__":
    main()
