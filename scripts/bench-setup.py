#!/usr/bin/env python3
"""Set-up through fmpy: a first and repeated instances of the FMU in one process.

  .venv/bin/python scripts/bench-setup.py [--repeat N] [--fmu build/VehicleRide.fmu]

The process shares the spectral road's segments and the discretisations between the instances of one loaded
library, so a repeated instance on the same parameters skips both. Printed (never asserted), median of N:
1. One FMU2Slave (the library loaded once; instances freed with fmi2FreeInstance, not fmpy's freeInstance, which
   also unloads the library): instantiate → fmi2ExitInitializationMode, and a 40 s run as one fmi2DoStep, for the
   first instance and for repeated ones. Targets: repeated set-up ≤ 2 ms; a 40 s run ≤ 1.2 × its step alone.
2. fmpy.simulate_fmu of 40 s (output every 1 s) on the extracted FMU, run after run: fmpy loads and unloads the
   library around each run; whether the stores survive that is what the times show.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import fmpy
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]
RUN = 40.0


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fmu", default=str(ROOT / "build" / "VehicleRide.fmu"))
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    md = fmpy.read_model_description(args.fmu)
    unzipdir = fmpy.extract(args.fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="setup")

    def new_instance():
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=RUN)
        slave.enterInitializationMode()
        slave.exitInitializationMode()

    def free():
        slave.fmi2FreeInstance(slave.component)

    rows = []
    for i in range(args.repeat + 1):
        setup = timed(new_instance)
        step = timed(lambda: slave.doStep(0.0, RUN))
        free()
        rows.append((setup, step))
    first, repeated = rows[0], rows[1:]
    med = lambda k: statistics.median(r[k] for r in repeated)  # noqa: E731
    setup_ms, step_ms = 1e3 * med(0), 1e3 * med(1)
    run_ms = statistics.median(1e3 * (s + d) for s, d in repeated)
    print(f"fmpy {fmpy.__version__}, {args.fmu}; medians of {args.repeat} repeated instances")
    print(f"instantiate → exitInitializationMode: first {1e3 * first[0]:.3f} ms, repeated {setup_ms:.3f} ms "
          f"(target ≤ 2 ms): {'met' if setup_ms <= 2.0 else 'MISSED'}")
    print(f"a {RUN:.0f} s run as one doStep: first {1e3 * sum(first):.2f} ms (step {1e3 * first[1]:.2f} ms), "
          f"repeated {run_ms:.2f} ms (step {step_ms:.2f} ms) = {run_ms / step_ms:.3f} × its step alone "
          f"(target ≤ 1.2): {'met' if run_ms <= 1.2 * step_ms else 'MISSED'}")
    slave.freeLibrary()

    runs = [timed(lambda: fmpy.simulate_fmu(unzipdir, stop_time=RUN, output_interval=1.0, model_description=md))
            for _ in range(min(args.repeat, 4))]
    print("fmpy.simulate_fmu, 40 s, run after run (library loaded per run): "
          + ", ".join(f"{1e3 * t:.1f} ms" for t in runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
