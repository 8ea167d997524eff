#!/usr/bin/env python3
"""Throughput of the studies: what one optimiser evaluation costs in the FMU and through the study runner, and what
Dask workers add. Prints figures and the targets beside them; asserts nothing about time.

    .venv/bin/python scripts/bench-study-throughput.py [--quick] [--fmu build/VehicleRide.fmu]

Runs are those of the default optimisation (`python -m study optimize`: 40 s drives, class C at 40/60/80 km/h, road
seeds 1 and 2, the FMU's default suspension), each one fmi2DoStep read through the run statistics.
  * the FMU's own compute: fmi2DoStep over the whole drive alone, and the instance's whole life (fmi2Instantiate to
    fmi2FreeInstance: start values, initialisation with the road's first segments, the step, the reads), called
    through fmpy's FMU2Slave with nothing else around it;
  * wall per run: `study.runner.run_one`, everything included (instantiation, start values, the step, the reads);
  * serial runs/s, and runs/s on a LocalCluster of 1 and 2 worker processes, tasks batched as the optimiser does
    (one task per design: its points × seeds), cluster start excluded; the speed-ups against serial.
--quick: 10 s drives and a few runs (the profile ./scripts/test runs, so the script cannot rot)."""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from study.optimize import build_problem  # noqa: E402
from study.runner import DEFAULT_FMU, Executor, run_one, uses_statistics  # noqa: E402

TARGET_OPTIMISE_S = 150.0  # the default optimisation, serial, on this 2-core machine
TARGET_WALL_RATIO = 1.5  # wall per run / the FMU's own compute
TARGET_SPEEDUP_2 = 1.7  # 2 workers against serial, on an idle machine


def fmu_compute(fmu: Path, spec, repeats: int) -> tuple:
    """Seconds of fmi2DoStep over the whole drive and of the instance's life, one instance per repeat."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(str(fmu), validate=False)
    unzip = fmpy.extract(str(fmu))
    refs = {v.name: v for v in md.modelVariables}
    values = {"solver.internalStep": 0.001, "comfort.startTime": spec.settle, **spec.values}
    steps, lives = [], []
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    for _ in range(repeats):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="bench")
        t_life = time.perf_counter()
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        for name, v in values.items():
            var = refs[name]
            if var.type == "Real":
                s.setReal([var.valueReference], [float(v)])
            elif var.type == "Boolean":
                s.setBoolean([var.valueReference], [bool(v)])
            else:
                s.setInteger([var.valueReference], [int(v)])
        s.exitInitializationMode()
        t0 = time.perf_counter()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=spec.duration)
        steps.append(time.perf_counter() - t0)
        s.getReal(outputs)
        s.terminate()
        s.freeInstance()
        lives.append(time.perf_counter() - t_life)
    shutil.rmtree(unzip, ignore_errors=True)
    return steps, lives


def runs_per_second(fmu: Path, specs, chunk: int, **executor) -> float:
    with Executor(fmu, progress=False, **executor) as ex:
        ex.map(specs[:chunk], chunk=chunk)  # warm: each worker has extracted the FMU and imported fmpy
        t0 = time.perf_counter()
        ex.map(specs, chunk=chunk)
        return len(specs) / (time.perf_counter() - t0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=DEFAULT_FMU)
    ap.add_argument("--quick", action="store_true", help="10 s drives, few runs (the test profile)")
    a = ap.parse_args(argv)
    import fmpy

    md = fmpy.read_model_description(str(a.fmu), validate=False)
    duration = 10.0 if a.quick else 40.0
    designs = 2 if a.quick else 8
    problem = build_problem(md, duration=duration)
    per_design = len(problem.points) * len(problem.seeds)
    specs = [s for d in range(designs)
             for s in problem.specs(f"b{d}", {"suspension.front.damping": 3000.0 + 100 * d}, problem.seeds)]
    names = {v.name for v in md.modelVariables}
    if not uses_statistics(specs[0], names):
        print("this FMU has no run statistics: each run is sampled at the output interval", file=sys.stderr)
    repeats = 3 if a.quick else 10
    steps, lives = fmu_compute(a.fmu, specs[0], repeats)
    step, own = statistics.median(steps), statistics.median(lives)
    walls = [run_one(s, a.fmu)["wall"] for s in specs[:repeats]]
    wall = statistics.median(walls)
    serial = runs_per_second(a.fmu, specs, per_design, serial=True)
    one = runs_per_second(a.fmu, specs, per_design, workers=1)
    two = runs_per_second(a.fmu, specs, per_design, workers=2)
    runs_default = 24 * 30 * 6  # pop × generations × (3 points × 2 seeds), before the final re-evaluation
    print(f"study throughput, {duration:g} s drives ({'quick' if a.quick else 'full'} profile), {len(specs)} runs")
    print(f"  the FMU's own compute, one fmi2DoStep per run:   {step * 1e3:8.2f} ms (median of {repeats})")
    print(f"  the FMU instance, fmi2Instantiate to FreeInstance: {own * 1e3:6.2f} ms (median of {repeats})")
    print(f"  wall per run through study.runner.run_one:       {wall * 1e3:8.2f} ms (median of {repeats}); "
          f"{wall / own:.2f} x the instance's life (target <= {TARGET_WALL_RATIO:g}: "
          f"{'met' if wall / own <= TARGET_WALL_RATIO else 'missed'})")
    print(f"  serial:    {serial:7.1f} runs/s")
    print(f"  1 worker:  {one:7.1f} runs/s  ({one / serial:.2f} x serial)")
    print(f"  2 workers: {two:7.1f} runs/s  ({two / serial:.2f} x serial; target >= {TARGET_SPEEDUP_2:g} on an idle "
          f"machine: {'met' if two / serial >= TARGET_SPEEDUP_2 else 'missed'})")
    if not a.quick:
        est = runs_default / serial
        print(f"  the default optimisation's {runs_default} runs serially at this rate: {est:6.1f} s "
              f"(target <= {TARGET_OPTIMISE_S:g} s for the whole optimisation: "
              f"{'met' if est <= TARGET_OPTIMISE_S else 'missed'}; time `python -m study optimize --serial` for it)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
